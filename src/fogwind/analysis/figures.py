"""Figures of a record analysis (matplotlib, Agg): the thesis's two-panel view, spectra,
per-layer statistics and the state timeline. Each returns a matplotlib Figure."""

from __future__ import annotations

import numpy as np

from fogwind.analysis.analyze import ChannelAnalysis, RecordAnalysis
from fogwind.vocabulary import UNIT_NAMES


def _plt():
    from fogwind.cli_support import use_agg

    use_agg()
    import matplotlib.pyplot as plt

    return plt


def two_panel(ch: ChannelAnalysis, set_point: float, band: float, title: str, window_s: float | None = None,
              thesis: dict | None = None):
    """Top: raw samples with set point +- band; bottom: 50 ms block averages (thesis Fig. 4.19 style)."""
    plt = _plt()
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(9, 5.5), sharex=True)
    t, x = ch.plot_t, ch.plot_x
    t_end = t[-1] if t.size else 0.0
    if window_s is not None:
        t_end = min(t_end, (t[0] if t.size else 0.0) + window_s)
    ax1.plot(t, x, lw=0.5, color="tab:blue")
    t_start = t[0] if t.size else 0.0
    sel = (ch.block_t >= t_start - 1e-9) & (ch.block_t <= t_end + 1e-9)
    ax2.plot(ch.block_t[sel], ch.block_mean[sel], lw=1.0, color="tab:green", marker=".", ms=2)
    for ax in (ax1, ax2):
        ax.axhline(set_point, color="k", lw=0.6)
        for s in (-band, band):
            ax.axhline(set_point + s, color="tab:red", lw=0.8, ls="--")
        ax.set_ylabel("tension [g]")
        ax.grid(alpha=0.3)
    raw_std, avg_std = ch.raw["std_g"], ch.averaged["std_g"]
    note1 = f"raw 500 Hz: std {raw_std:.3f} g"
    note2 = f"50 ms averages: std {avg_std:.3f} g"
    if thesis:
        if thesis.get("raw") is not None:
            note1 += f"  (thesis {thesis['raw']:.3g} g)"
        if thesis.get("avg") is not None:
            note2 += f"  (thesis {thesis['avg']:.3g} g)"
    ax1.set_title(f"{title}\n{note1}", fontsize=9)
    ax2.set_title(note2, fontsize=9)
    ax2.set_xlabel("time [s]")
    fig.tight_layout()
    return fig


def whole_record(ch: ChannelAnalysis, set_point: float, band: float, title: str):
    """50 ms block averages over the whole record (for records longer than the raw window)."""
    plt = _plt()
    fig, ax = plt.subplots(figsize=(9, 3))
    ax.plot(ch.block_t, ch.block_mean, lw=0.4, color="tab:green")
    ax.axhline(set_point, color="k", lw=0.6)
    for s in (-band, band):
        ax.axhline(set_point + s, color="tab:red", lw=0.8, ls="--")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("tension [g]")
    ax.set_title(f"{title}: 50 ms averages, whole record", fontsize=9)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    return fig


def spectra(ch: ChannelAnalysis, title: str):
    """Welch PSD and the high-resolution amplitude spectrum, main peaks labelled."""
    plt = _plt()
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(9, 6))
    if ch.spectrum is not None:
        s = ch.spectrum
        ax1.plot(s.freq_hz, s.amplitude_g, lw=0.6)
        for p in s.peaks:
            ax1.annotate(f"{p.freq_hz:.2f} Hz\n{p.label if p.label != 'unlabelled' else ''}".strip(),
                         (p.freq_hz, p.amplitude_g), textcoords="offset points", xytext=(4, 4), fontsize=7)
            ax1.plot([p.freq_hz], [p.amplitude_g], "rv", ms=4)
        ax1.set_title(f"{title}: amplitude spectrum, {s.duration_s:.1f} s from {s.start_s:.1f} s "
                      f"(Hann, zero-padded, peaks interpolated)", fontsize=9)
    ax1.set_ylabel("amplitude [g]")
    ax1.set_xlabel("frequency [Hz]")
    ax1.grid(alpha=0.3)
    psd = ch.welch_psd
    if psd is not None and np.isfinite(psd).any():
        ax2.semilogy(ch.welch_f[1:], psd[1:], lw=0.6, color="tab:purple")
        for p in ch.welch["peaks"]:
            k = int(np.argmin(np.abs(ch.welch_f - p["freq_hz"])))
            ax2.annotate(f"{p['freq_hz']:.2f}", (p["freq_hz"], psd[k]), textcoords="offset points",
                         xytext=(3, 3), fontsize=7)
    ax2.set_title(f"Welch PSD, {ch.welch['segments']} segments of {ch.welch['segment_samples']} samples", fontsize=9)
    ax2.set_ylabel("PSD [g²/Hz]")
    ax2.set_xlabel("frequency [Hz]")
    ax2.grid(alpha=0.3)
    fig.tight_layout()
    return fig


def per_layer(analysis: RecordAnalysis):
    """Mean +- std of tension per layer, one series per unit."""
    plt = _plt()
    fig, ax = plt.subplots(figsize=(9, 3.2))
    for ch in analysis.channels:
        if not ch.per_layer:
            continue
        ks = sorted(ch.per_layer)
        ax.errorbar(ks, [ch.per_layer[k]["mean_g"] for k in ks], yerr=[ch.per_layer[k]["std_g"] for k in ks],
                    fmt="o", ms=3, capsize=2, label=ch.name)
    ax.axhline(analysis.set_point_g, color="k", lw=0.6)
    ax.set_xlabel("layer")
    ax.set_ylabel("tension [g] (mean ± std)")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    return fig


def state_timeline(analysis: RecordAnalysis):
    """Tension state of each supply unit over time (thesis 3.4 states)."""
    plt = _plt()
    names = sorted({s["state"] for s in analysis.state_timeline})
    colors = {n: plt.cm.tab10(i % 10) for i, n in enumerate(names)}
    fig, ax = plt.subplots(figsize=(9, 2.2))
    for row, unit in enumerate(UNIT_NAMES):
        for s in analysis.state_timeline:
            if s["unit"] == unit:
                ax.broken_barh([(s["start_s"], max(s["end_s"] - s["start_s"], 1e-3))], (row - 0.4, 0.8),
                               color=colors[s["state"]])
    ax.set_yticks([0, 1], ["unit A", "unit B"])
    ax.set_xlabel("time [s]")
    handles = [plt.Rectangle((0, 0), 1, 1, color=colors[n]) for n in names]
    ax.legend(handles, names, fontsize=7, ncol=len(names), loc="upper center", bbox_to_anchor=(0.5, 1.35))
    fig.tight_layout()
    return fig


def to_png_base64(fig) -> str:
    """``fig`` as a base64 PNG (90 dpi) for an ``<img src='data:...'>``; closes the figure."""
    import base64
    import io

    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=90)
    _plt().close(fig)
    return base64.b64encode(buf.getvalue()).decode("ascii")

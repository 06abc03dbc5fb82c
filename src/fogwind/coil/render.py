"""Coil cross-section (thesis Fig. 1.7): every turn a circle in the (x, r) half-plane.

The two halves of the fiber are drawn in two shades (A light, B dark; a single-ended
coil in one). Optionally each turn carries its number of turns from the fiber
midpoint, or is coloured by its Shupe weight 2 s l or by its placement defect. A
window of layers and axial turn positions zooms into a large coil. The file format
follows the suffix: ``.svg`` or ``.png``.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from fogwind.errors import InputError

SHADE = {"A": "#f0f0f0", "B": "#505050"}
TEXT = {"A": "black", "B": "white"}
DEFECT_COLOUR = {"climb": "#d62728", "gap": "#ff7f0e", "fall": "#9467bd", "wedge": "#8c564b"}
COLOURINGS = ("half", "shupe", "defects")
NUMBERINGS = ("none", "midpoint")


@dataclass(frozen=True)
class Window:
    """Layers ``layers[0]..layers[1]`` and axial turn positions ``turns[0]..turns[1]`` (1-based, inclusive)."""

    layers: tuple[int, int] | None = None
    turns: tuple[int, int] | None = None


def parse_range(text: str | None, key: str) -> tuple[int, int] | None:
    """``"3:10"`` -> (3, 10); ``"5"`` -> (5, 5); None stays None."""
    if text is None:
        return None
    try:
        parts = [int(p) for p in text.split(":")]
    except ValueError:
        raise InputError(f"{key}: expected FIRST:LAST (1-based), got {text!r}") from None
    if len(parts) == 1:
        parts = parts * 2
    if len(parts) != 2 or parts[0] < 1 or parts[1] < parts[0]:
        raise InputError(f"{key}: expected FIRST:LAST with 1 <= FIRST <= LAST, got {text!r}")
    return parts[0], parts[1]


def turns_from_midpoint(plan) -> np.ndarray:
    """Number of each turn counted from the fiber midpoint along its half (1 = nearest)."""
    s = plan.turns.s_m
    out = np.empty(s.size, dtype=np.int64)
    for mask in (s < 0, s >= 0):
        idx = np.flatnonzero(mask)
        out[idx[np.argsort(np.abs(s[idx]))]] = np.arange(1, idx.size + 1)
    return out


def render_cross_section(
    spec,
    plan,
    outputs: list[Path],
    colour: str = "half",
    numbering: str = "none",
    window: Window = Window(),
    placement=None,
    subtitle: str | None = None,
    layer_numbers: bool = False,
) -> dict:
    """Draw the cross-section into each of ``outputs``; returns what was drawn.

    ``layer_numbers``: write each layer's number (from 1 at the mandrel) and half beside its
    last turn at the right (every k-th layer when they would overlap).

    ``placement`` (a PlacementResult) is required for ``colour="defects"``; the turns are
    then drawn where the placement model put them, at their real diameter. ``subtitle``,
    if given, is a second title line (such as what of the plan is drawn).
    """
    from fogwind.cli_support import use_agg

    use_agg()
    import matplotlib.pyplot as plt
    from matplotlib.collections import PatchCollection
    from matplotlib.patches import Circle, Rectangle

    if colour not in COLOURINGS:
        raise InputError(f"--color: use one of {', '.join(COLOURINGS)}, got {colour!r}")
    if numbering not in NUMBERINGS:
        raise InputError(f"--number: use one of {', '.join(NUMBERINGS)}, got {numbering!r}")
    for out in outputs:
        if Path(out).suffix.lower() not in (".svg", ".png"):
            raise InputError(f"--out: {out}: use a .svg or .png file name")
    d0 = spec.fiber_diameter_m
    half_of_layer = {seg.index: seg.half for seg in plan.layers}
    if placement is not None:  # the placement's layers, rest layers beyond the plan included
        half_of_layer.update({pl.level: pl.half for pl in placement.layers})
    if colour == "defects":
        if placement is None:
            raise InputError("--color defects needs a placement run")
        layer, x, r, dia = placement.layer, placement.x_m, placement.r_m, placement.diameter_m
        kinds = placement.kind
        numbers = None
    else:
        t = plan.turns
        layer, x, r, dia = t.layer, t.x_m, t.r_m, np.full(t.x_m.size, d0)
        kinds = None
        numbers = turns_from_midpoint(plan)
    keep = np.ones(x.size, dtype=bool)
    if window.layers:
        keep &= (layer >= window.layers[0]) & (layer <= window.layers[1])
    if window.turns:
        lo, hi = (window.turns[0] - 1) * d0, window.turns[1] * d0
        keep &= (x >= lo) & (x < hi)
    if not keep.any():
        raise InputError("--layers/--turns: the window contains no turns")
    idx = np.flatnonzero(keep)
    r0 = spec.inner_radius_m
    xs, ys = x[idx] * 1e3, (r[idx] - r0) * 1e3  # mm; height above the winding surface
    radii = dia[idx] / 2.0 * 1e3
    x_lo, x_hi = xs.min() - radii.max() * 1.5, xs.max() + radii.max() * 1.5
    label_x = x_hi
    if layer_numbers:   # room for the numbers right of the flange
        x_hi += max(0.08 * (x_hi - x_lo), 6 * radii.max())
    y_lo, y_hi = ys.min() - radii.max() * 1.5, ys.max() + radii.max() * 1.5
    span = max(x_hi - x_lo, 1e-9)
    fig_w = 12.0
    fig_h = float(np.clip(fig_w * (y_hi - y_lo) / span, 2.0, 14.0)) + 1.2
    fig, ax = plt.subplots(figsize=(fig_w, fig_h))
    halves = np.array([half_of_layer[int(l)] for l in layer[idx]])
    circles = [Circle((cx, cy), cr) for cx, cy, cr in zip(xs, ys, radii)]
    coll = PatchCollection(circles, edgecolor="black", linewidth=0.3)
    if colour == "half":
        coll.set_facecolor([SHADE[h] for h in halves])
    elif colour == "shupe":
        from fogwind.coil.thermal import shupe_weights

        w = shupe_weights(plan)[idx]
        lim = float(np.max(np.abs(w))) or 1.0
        coll.set_array(w)
        coll.set_cmap("RdBu_r")
        coll.set_clim(-lim, lim)
    else:
        faces = [DEFECT_COLOUR.get(k, SHADE[h]) for k, h in zip(kinds[idx], halves)]
        coll.set_facecolor(faces)
    ax.add_collection(coll)
    if colour == "shupe":
        fig.colorbar(coll, ax=ax, label="Shupe weight 2 s l (m$^2$)")
    if colour == "defects":
        from matplotlib.patches import Patch

        handles = [Patch(facecolor=SHADE["A"], edgecolor="k", label="seated A"),
                   Patch(facecolor=SHADE["B"], edgecolor="k", label="seated B")]
        handles += [Patch(facecolor=c, edgecolor="k", label=k) for k, c in DEFECT_COLOUR.items()]
        ax.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, -0.12), fontsize=7, ncol=6)
    # mandrel surface and flanges
    ax.add_patch(Rectangle((x_lo, y_lo), x_hi - x_lo, -y_lo, color="#c8b48c", zorder=0))
    for fx in (0.0, spec.width_m * 1e3):
        if x_lo <= fx <= x_hi:
            ax.axvline(fx, color="#8c7b5a", linewidth=3)
    points_per_mm = fig_w * 72.0 / span
    circle_pt = 2 * radii.mean() * points_per_mm
    labelled = 0
    if numbering == "midpoint" and numbers is not None and circle_pt >= 8:
        size = max(circle_pt * 0.35, 3.0)
        for cx, cy, n, h in zip(xs, ys, numbers[idx], halves):
            ax.text(cx, cy, str(n), ha="center", va="center", fontsize=size, color=TEXT[h])
        labelled = int(idx.size)
    if layer_numbers:
        levels = np.unique(layer[idx])
        fig_h_pt = fig_h * 72.0
        step = max(1, int(np.ceil(levels.size * 9.0 / max(fig_h_pt * 0.8, 1.0))))
        for n in levels[::step]:
            sel = layer[idx] == n
            ax.text(label_x, float(np.mean(ys[sel])), f" {int(n)} {half_of_layer.get(int(n), '')}", ha="left",
                    va="center", fontsize=7)
    ax.set_xlim(x_lo, x_hi)
    ax.set_ylim(y_lo, y_hi)
    ax.set_aspect("equal")
    ax.set_xlabel("x along the axis from flange 0 (mm)")
    ax.set_ylabel("height above the mandrel (mm)")
    label = {"half": "halves A (light) / B (dark)", "shupe": "Shupe weight", "defects": f"placement ({placement.strategy if placement else ''})"}[colour]
    title = f"{spec.name}: {plan.layer_string[:16]}{'...' if len(plan.layer_string) > 16 else ''} - {label}"
    ax.set_title(title + (f"\n{subtitle}" if subtitle else ""))
    fig.tight_layout()
    written = []
    for out in outputs:
        from fogwind.outputs import save_figure

        out = save_figure(fig, out, "--out", dpi=200)
        written.append(str(out))
    plt.close(fig)
    return {"files": written, "turns_drawn": int(idx.size), "numbers_drawn": labelled, "colour": colour}

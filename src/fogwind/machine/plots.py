"""Figures of the machine area (matplotlib, Agg backend)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from fogwind import units
from fogwind.machine.params import MachineParams


def plot_ride_calibration(report, params: MachineParams, path: Path) -> Path:
    """Three panels: repeatability trials (cf. Fig. 3.7), accuracy (Fig. 3.8), and the
    ride load-cell residual after eq. 4 / eq. 5 at 60 and 270 dps (Fig. 3.5 / 3.6)."""
    from fogwind.cli_support import ensure_dir, use_agg
    from fogwind.outputs import save_figure

    use_agg()
    import matplotlib.pyplot as plt

    from fogwind.machine.ride import compensation_eq4, compensation_eq5, guide_wheel_load_g

    path = Path(path)
    ensure_dir(path.parent if str(path.parent) else ".")
    fig, ax = plt.subplots(1, 3, figsize=(14, 4))
    rep = np.asarray(report.repeat_values_g)
    ax[0].plot(np.arange(1, rep.size + 1), rep, "o-")
    ax[0].axhline(report.repeat_set_point_g, color="k", lw=0.8)
    for s in (-0.1, 0.1):
        ax[0].axhline(np.mean(rep) + s, color="r", ls="--", lw=0.8)
    ax[0].set(xlabel="trial", ylabel="tension [g]", title=f"repeatability +-{report.repeatability_g:.3f} g")
    sp = np.asarray(report.set_points_g)
    ax[1].plot(sp, report.accuracy_values_g, "o", label="open loop")
    ax[1].plot(sp, sp, "k-", lw=0.8, label="desired")
    for s in (-0.4, 0.4):
        ax[1].plot(sp, sp + s, "r--", lw=0.8, label="thesis +-0.4 g" if s > 0 else None)
    ax[1].set(xlabel="desired tension [g]", ylabel="tension [g]", title=f"accuracy max error {report.accuracy_g:.3f} g")
    ax[1].legend()
    rp = params.ride_load_cell
    rng = np.random.default_rng(params.ride_calibration.seed)
    for w in (60.0, 270.0):
        t = np.arange(0.0, 3 * 360.0 / w, 1.0 / rp.sample_rate_hz)
        th = units.deg_to_rad(w * t)
        reading = guide_wheel_load_g(th, w, rp, rng)
        ax[2].plot(units.rad_to_deg(th) % 360, reading - compensation_eq4(th, w, rp), ",", label=f"eq. 4, {w:g} dps")
        ax[2].plot(units.rad_to_deg(th) % 360, reading - compensation_eq5(th, w, rp), ",", label=f"eq. 5, {w:g} dps")
    ax[2].set(xlabel="orientation [deg]", ylabel="residual [g]", title="ride load cell, no fiber")
    ax[2].legend(markerscale=20, fontsize=7)
    fig.suptitle(f"ride calibration, unit {report.unit} (channel {report.channel}, {report.plant} plant, "
                 f"{report.approach} approach)", fontsize=10)
    fig.tight_layout()
    save_figure(fig, path, dpi=110)
    plt.close(fig)
    return path

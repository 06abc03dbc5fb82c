"""Calibrate the thesis supply-unit model by ABC-SMC and predict the conditions it never saw (a study).

Uses fogwind's public API: the priors of ``tension/models/thesis.toml`` ([priors]), the
conditions and figures of :func:`fogwind.tension.calibration_targets.thesis_targets`, the
ABC-SMC of :mod:`fogwind.tension.calibration` (pyabc on a dask cluster).

1. main: calibrated on the ``fit`` conditions (chapter 4's PID cases, section 4.3's noise
   records, PID at constant speed and in the slow zone); its posterior predictive on every
   condition, the feedforward ones (chapter 4 Figs 4.13-4.15, 4.3 Figs 4.22, 4.23) held out;
   (the analog feedforward's potentiometer is never fitted: it is commissioned per draw by
   the thesis's rule, least tension transients on ff_slowzone);
2. leave-one-condition-out: for each condition, a calibration on every other condition (ABC
   rejection on one shared table of prior draws: a reduced calibration, stated in the
   output), its accepted draws re-run on fresh noise.

    .venv/bin/python studies/calibrate_thesis.py --population 300 --generations 8 --workers 2 \\
        --out studies/calibration [--ship]

Writes ``OUT/posterior.csv`` (>= 200 equally weighted draws), ``OUT/predictive.csv`` (per
calibration and draw, every condition's figures) and ``OUT/calibration.json`` (generations,
epsilons, wall times, load). ``--ship`` also copies both CSVs beside the model file and
writes the posterior medians into the model's values (``tools/apply_posterior.py``), so
``fogwind reproduce validation --json`` and ``tools/gen_validation.py`` read them.
pyabc's SQLite history goes to ``OUT/history/``.
"""

from __future__ import annotations

import argparse
import datetime as dt
import importlib.util
import json
import os
import shutil
import sys
import time
from importlib.metadata import version
from pathlib import Path

import numpy as np

from fogwind.tension.calibration import (
    MIN_DRAWS, Settings, calibrate, cluster, from_history, parameter_free, predictive, prior_draws, reject,
)
from fogwind.tension.calibration_targets import ANALOG_GAIN_KEY, commissioned_gain, distance_for, thesis_targets
from fogwind.tension.predictive import LOCO_PREFIX, MAIN, PredictiveDraws, predictive_path, provenance_json, write_predictive
from fogwind.tension.uncertainty import posterior_path, write_posterior
from fogwind.tension.unit_model import model_path, model_priors

ROOT = Path(__file__).resolve().parents[1]
MODEL = "thesis"
FOGWIND_VERSION = version("fogwind")


def _say(line: str) -> None:
    print(line, file=sys.stderr, flush=True)


def _predict_progress(label: str):
    t0 = time.perf_counter()
    marks = set()

    def report(done: int, total: int) -> None:
        q = int(4 * done / total)
        if q not in marks and q > 0:
            marks.add(q)
            el = time.perf_counter() - t0
            _say(f"{label}: predictive {done}/{total} draws  elapsed {el:.0f} s  ETA {el / done * (total - done):.0f} s")
    return report


def run(args: argparse.Namespace) -> dict:
    """The whole study; returns the calibration record written to OUT/calibration.json."""
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    targets = thesis_targets()
    priors = model_priors(MODEL)
    every = targets.condition_names()
    settings = Settings(population=args.population, generations=args.generations, workers=args.workers,
                        scheduler=args.scheduler, seed=args.seed, history_dir=out / "history",
                        min_acceptance=args.min_acceptance, proposal=args.proposal,
                        max_wall_s=None if args.max_minutes is None else 60.0 * args.max_minutes)
    load0 = os.getloadavg()
    t0 = time.perf_counter()
    record: dict = {"command": " ".join(["studies/calibrate_thesis.py", *sys.argv[1:]]),
                    "date": dt.datetime.now(dt.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
                    "fogwind": FOGWIND_VERSION, "load_start": [round(x, 2) for x in load0]}
    free = parameter_free(priors, every, targets)
    _say(f"conditions no calibrated parameter changes (run for the predictive only): {', '.join(free) or 'none'}")
    fit = [c for c in targets.condition_names("fit") if c not in free]
    live = [c for c in every if c not in free]
    loco = [] if args.no_loco else [c for c in live if c in (args.loco or live)]
    calibrations: dict[str, dict[str, np.ndarray]] = {}
    with cluster(settings) as client:
        main_distance = distance_for(targets, exclude=frozenset(free))
        if args.from_history:
            main = from_history(Path(args.from_history), priors, main_distance, fit, label=MAIN,
                                draws=max(args.draws, args.population), seed=args.seed)
            _say(f"main: from {args.from_history}: {len(main.generations)} generations, final epsilon "
                 f"{main.generations[-1]['epsilon']:.3g}, ESS {main.generations[-1]['ess']:.0f}")
        else:
            main = calibrate(priors, targets, main_distance, fit, settings, client=client, label=MAIN,
                             draws=max(args.draws, args.population), progress=_say)
        # the analog potentiometer is commissioned per draw by the thesis's rule (never fitted)
        calibrations[MAIN] = predictive(main.posterior, every, targets, client=client, analog_gain="tune",
                                        progress=_predict_progress(MAIN))
        median_gain = commissioned_gain(main.posterior.median(), 0)
        _say(f"analog feedforward commissioned at the posterior median: gain {median_gain:.3f}")
        record["main"] = {"conditions": main.conditions, "figures": main.figures, "generations": main.generations,
                          "simulations": main.simulations, "wall_s": round(main.wall_s, 1),
                          "draws": len(main.posterior)}
        record["main"]["analog_gain_at_median"] = round(median_gain, 4)
        record["loco"] = {"method": f"ABC rejection: the {args.loco_keep} nearest of {args.loco_table} prior draws "
                                    "by the distance over every other condition, re-run on fresh noise (analog "
                                    f"feedforward gain {median_gain:.3f}, commissioned at the main posterior median)",
                          "parameter_free": free, "conditions": {}}
        if loco:
            table = prior_draws(priors, args.loco_table, args.seed)
            t1 = time.perf_counter()
            stats = predictive(table, live, targets, client=client, salt="table", analog_gain=median_gain,
                               progress=_predict_progress("leave-one-out reference table"))
            record["loco"]["table_wall_s"] = round(time.perf_counter() - t1, 1)
            for k, cond in enumerate(loco, start=1):
                dist = distance_for(targets, exclude=frozenset({cond, *free}), roles=("fit", "predict"))
                rej = reject(table, stats, dist, args.loco_keep, f"{LOCO_PREFIX}{cond}")
                calibrations[rej.label] = predictive(rej.posterior, every, targets, client=client, salt=rej.label,
                                                     analog_gain=median_gain)
                record["loco"]["conditions"][cond] = {"figures": rej.figures, "epsilon": round(rej.epsilon, 4),
                                                      "draws": len(rej.posterior)}
                _say(f"{rej.label} ({k}/{len(loco)}): epsilon {rej.epsilon:.3g}, "
                     f"{time.perf_counter() - t0:.0f} s elapsed in all")
    for cond in free:
        calibrations[f"{LOCO_PREFIX}{cond}"] = calibrations[MAIN]   # the main calibration did not see it
    record["wall_s"] = round(time.perf_counter() - t0, 1)
    record["load_end"] = [round(x, 2) for x in os.getloadavg()]
    posterior = main.posterior
    posterior.provenance.update({"date": record["date"], "fogwind": FOGWIND_VERSION, "command": record["command"],
                                 "draws": str(len(posterior))})
    write_posterior(out / "posterior.csv", posterior)
    prov = {"calibration": f"ABC-SMC (pyabc), {args.proposal} proposal, population {args.population}, "
                           f"{len(main.generations)} generations, "
                           f"final epsilon {main.generations[-1]['epsilon']:.3g}",
            "leave_one_out": record["loco"]["method"],
            "parameter_free": provenance_json(free),
            "command": record["command"], "date": record["date"], "fogwind": FOGWIND_VERSION,
            "wall_s": str(record["wall_s"]),
            "load": f"{load0[0]:.2f} at start, {record['load_end'][0]:.2f} at end (1-min load average)",
            "main": provenance_json({k: v for k, v in record["main"].items() if k != "figures"}),
            "loco": provenance_json(record["loco"]["conditions"])}
    write_predictive(out / "predictive.csv", PredictiveDraws(calibrations, prov))
    (out / "calibration.json").write_text(json.dumps(record, indent=1) + "\n", encoding="utf-8")
    if args.ship:
        model_file = model_path(MODEL)
        shutil.copyfile(out / "posterior.csv", posterior_path(model_file))
        shutil.copyfile(out / "predictive.csv", predictive_path(model_file))
        spec = importlib.util.spec_from_file_location("apply_posterior", ROOT / "tools" / "apply_posterior.py")
        tool = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(tool)
        for path in tool.apply(model_file, posterior, extra={ANALOG_GAIN_KEY: median_gain}):
            _say(f"medians written: {path}")
    _say(f"done in {record['wall_s']:.0f} s: {out}")
    return record


def parser() -> argparse.ArgumentParser:
    """The study's command line."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--population", type=int, default=300, help="particles per generation (main calibration)")
    ap.add_argument("--generations", type=int, default=8, help="ABC-SMC generations (main calibration)")
    ap.add_argument("--draws", type=int, default=MIN_DRAWS, help="posterior draws to resample (at least the population)")
    ap.add_argument("--loco-table", type=int, default=400, help="prior draws of the leave-one-out reference table")
    ap.add_argument("--loco-keep", type=int, default=40, help="draws each leave-one-out calibration accepts")
    ap.add_argument("--loco", nargs="*", metavar="CONDITION", help="leave out only these conditions (default all)")
    ap.add_argument("--no-loco", action="store_true", help="skip the leave-one-condition-out calibrations")
    ap.add_argument("--from-history", metavar="DB", help="take the main calibration from a pyabc history (its last "
                    "complete generation) instead of running it; predictive and leave-one-out run as usual")
    ap.add_argument("--proposal", choices=("prior", "gaussian"), default="prior",
                    help="prior: every generation from the prior (equal weights; the thesis's 20 parameters); "
                         "gaussian: one Gaussian fitted to the last generation (importance weights)")
    ap.add_argument("--min-acceptance", type=float, default=0.05,
                    help="stop when a generation accepts fewer than this share (it simulates at most population / this)")
    ap.add_argument("--max-minutes", type=float, help="stop the main calibration's generations before this wall time")
    ap.add_argument("--workers", type=int, default=2, help="local dask workers (0: in this process)")
    ap.add_argument("--scheduler", help="an existing dask scheduler, tcp://HOST:PORT (--workers unused)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--out", default="studies/calibration", help="output folder (posterior, predictive, history)")
    ap.add_argument("--ship", action="store_true", help="copy the results beside the model file and write its medians")
    return ap


def main() -> None:
    from fogwind.errors import FogwindError

    args = parser().parse_args()
    if args.draws < MIN_DRAWS and args.ship:
        print(f"--draws {args.draws}: a shipped posterior holds at least {MIN_DRAWS} draws", file=sys.stderr)
        raise SystemExit(2)
    try:
        run(args)
    except FogwindError as exc:
        print(str(exc), file=sys.stderr)
        raise SystemExit(2) from None


if __name__ == "__main__":
    main()

"""The whole record of a wind as an interactive chart in its report: zoom and pan, self-contained.

:func:`record_series` streams a run folder's load-cell columns once (through
:func:`fogwind.runlog.layer_stats.tension_column`, the accessor the statistics use) and
decimates them into at most ``max_points`` buckets of equal time (never shorter than the
50 ms averages): per bucket and unit the mean, min and max [gf]. A 4 h record at 500 Hz
(7.2 million rows a unit) becomes 4,000 buckets of 3.6 s, about 200 kB of JSON.

:func:`chart_html` draws them with Chart.js, the chart library the console vendors
(``fogwind/server/static/vendor/chart.umd.min.js``, MIT), inlined into the page so the
report opens from a file with no request: mean line and min..max band per unit, the
layer starts as numbered lines, the mouse wheel zooms the time axis about the pointer, a
drag pans it, a double click shows the whole record again.
"""

from __future__ import annotations

import json
import math
from importlib import resources
from pathlib import Path

import numpy as np

from fogwind.runlog.layer_stats import AVERAGE_S, tension_column
from fogwind.vocabulary import UNIT_NAMES

MAX_POINTS = 4000
CHART_LIBRARY = ("fogwind.server", "static/vendor/chart.umd.min.js")
COLOURS = {"A": "#1f77b4", "B": "#ff7f0e"}


def record_series(folder: str | Path, max_points: int = MAX_POINTS) -> dict:
    """``{"bucket_s", "t_s": [...], "units": {U: {"mean_g", "min_g", "max_g"}}}`` of a run folder:
    its load-cell tension decimated into at most ``max_points`` time buckets (empty buckets left
    out; values rounded to 1 mg)."""
    from fogwind.runlog import RunReader

    reader = RunReader(folder)
    outcome = reader.meta.get("outcome") or {}
    rows = outcome.get("rows")
    duration = float(outcome.get("t_end_s") or (rows or 0) / reader.sample_rate_hz or 1.0)
    bucket_s = max(AVERAGE_S, duration / max_points)
    n = int(math.ceil(duration / bucket_s)) + 1
    acc = {u: {"n": np.zeros(n), "s": np.zeros(n), "lo": np.full(n, np.inf), "hi": np.full(n, -np.inf)}
           for u in UNIT_NAMES}
    for block in reader.iter_blocks(["t_s", *(tension_column(u) for u in UNIT_NAMES)]):
        k = np.clip((np.asarray(block["t_s"]) / bucket_s).astype(np.int64), 0, None)
        if k.size and k.max() >= n:   # a record longer than its outcome says
            extra = int(k.max()) + 1 - n
            for a in acc.values():
                for key, init in (("n", 0.0), ("s", 0.0), ("lo", np.inf), ("hi", -np.inf)):
                    a[key] = np.concatenate((a[key], np.full(extra, init)))
            n += extra
        for u in UNIT_NAMES:
            x = np.asarray(block[tension_column(u)], dtype=float)
            ok = np.isfinite(x)
            a = acc[u]
            a["n"] += np.bincount(k[ok], minlength=n)
            a["s"] += np.bincount(k[ok], x[ok], minlength=n)
            np.minimum.at(a["lo"], k[ok], x[ok])
            np.maximum.at(a["hi"], k[ok], x[ok])
    has = np.zeros(n, dtype=bool)
    for a in acc.values():
        has |= a["n"] > 0
    idx = np.flatnonzero(has)

    def col(values: np.ndarray, present: np.ndarray) -> list:
        return [round(float(v), 3) if p else None for v, p in zip(values[idx], present[idx])]

    units = {}
    for u, a in acc.items():
        present = a["n"] > 0
        mean = np.divide(a["s"], a["n"], out=np.zeros(n), where=present)
        units[u] = {"mean_g": col(mean, present), "min_g": col(a["lo"], present), "max_g": col(a["hi"], present)}
    return {"bucket_s": bucket_s, "t_s": [round(float((k + 0.5) * bucket_s), 3) for k in idx], "units": units}


def chart_library() -> str:
    """The vendored Chart.js source (inlined into the page)."""
    package, name = CHART_LIBRARY
    return (resources.files(package) / name).read_text(encoding="utf-8")


def chart_html(series: dict, layer_starts: list[tuple[int, float]], set_point_g: float | None = None) -> str:
    """The chart section: a canvas, the data, the inlined library and the zoom/pan handlers.

    ``layer_starts``: (layer, machine time [s]) of each layer's first winding sample."""
    data = {"t": series["t_s"], "units": series["units"], "layers": layer_starts, "set_point": set_point_g,
            "colours": COLOURS}
    payload = json.dumps(data, separators=(",", ":")).replace("</", "<\\/")
    return (f"<h2>The whole record</h2><p>Load-cell tension of both units over the whole run (every phase), "
            f"decimated to {series['bucket_s']:.3g} s buckets: the line is each bucket's mean, the band its "
            f"min..max. Wheel: zoom the time axis; drag: pan; double click: the whole record.</p>"
            f"<div style='position:relative;height:360px;width:100%'><canvas id='record-chart'></canvas></div>"
            f"<script>{chart_library()}</script>"
            f"<script id='record-data' type='application/json'>{payload}</script>"
            f"<script>{_CHART_JS}</script>")


_CHART_JS = r"""
(function () {
  const d = JSON.parse(document.getElementById('record-data').textContent);
  const sets = [];
  for (const [u, c] of Object.entries(d.units)) {
    const pts = k => d.t.map((t, i) => ({x: t, y: c[k][i]}));
    const colour = d.colours[u] || '#444';
    sets.push({label: 'unit ' + u + ' max', data: pts('max_g'), borderWidth: 0, pointRadius: 0,
               backgroundColor: colour + '33', fill: '+1'});
    sets.push({label: 'unit ' + u + ' min', data: pts('min_g'), borderWidth: 0, pointRadius: 0, fill: false});
    sets.push({label: 'unit ' + u + ' mean (g)', data: pts('mean_g'), borderColor: colour, borderWidth: 1,
               pointRadius: 0, fill: false});
  }
  const full = {min: d.t.length ? d.t[0] : 0, max: d.t.length ? d.t[d.t.length - 1] : 1};
  const layerLines = {id: 'layerLines', afterDatasetsDraw(chart) {
    const {ctx, chartArea: a, scales: {x}} = chart;
    ctx.save(); ctx.strokeStyle = '#999'; ctx.fillStyle = '#555'; ctx.font = '10px sans-serif';
    for (const [n, t] of d.layers) {
      if (t < x.min || t > x.max) continue;
      const px = x.getPixelForValue(t);
      ctx.beginPath(); ctx.moveTo(px, a.top); ctx.lineTo(px, a.bottom); ctx.stroke();
      ctx.fillText(String(n), px + 2, a.top + 10);
    }
    ctx.restore();
  }};
  const canvas = document.getElementById('record-chart');
  const chart = new Chart(canvas, {type: 'line', data: {datasets: sets}, plugins: [layerLines],
    options: {animation: false, parsing: false, normalized: true, spanGaps: false, maintainAspectRatio: false,
      interaction: {mode: 'nearest', intersect: false},
      plugins: {legend: {labels: {filter: i => i.text.indexOf('mean') >= 0}}},
      scales: {x: {type: 'linear', min: full.min, max: full.max, title: {display: true, text: 'machine time (s); numbered lines: layer starts'}},
               y: {title: {display: true, text: 'load-cell tension (g)'}}}}});
  window.fogwindRecordChart = chart;
  const clamp = (lo, hi) => {
    const span = Math.min(hi - lo, full.max - full.min);
    lo = Math.max(full.min, Math.min(lo, full.max - span));
    return [lo, lo + span];
  };
  const setRange = (lo, hi) => {
    [lo, hi] = clamp(lo, hi);
    chart.options.scales.x.min = lo; chart.options.scales.x.max = hi; chart.update('none');
  };
  canvas.addEventListener('wheel', e => {
    e.preventDefault();
    const x = chart.scales.x, at = x.getValueForPixel(e.offsetX), f = e.deltaY < 0 ? 0.8 : 1.25;
    setRange(at - (at - x.min) * f, at + (x.max - at) * f);
  }, {passive: false});
  let drag = null;
  canvas.addEventListener('mousedown', e => { drag = {px: e.offsetX, min: chart.scales.x.min, max: chart.scales.x.max}; });
  window.addEventListener('mouseup', () => { drag = null; });
  canvas.addEventListener('mousemove', e => {
    if (!drag) return;
    const x = chart.scales.x, per = (drag.max - drag.min) / Math.max(1, x.right - x.left);
    const shift = (drag.px - e.offsetX) * per;
    setRange(drag.min + shift, drag.max + shift);
  });
  canvas.addEventListener('dblclick', () => setRange(full.min, full.max));
})();
"""

"""Production questions on the twin: coil yield (``fogwind yield``) and design sweeps (``fogwind sweep``).

- :mod:`~fogwind.production.variation`: what varies from coil to coil and how one coil's
  values are drawn from a seed and its run number;
- :mod:`~fogwind.production.fast_wind`: one coil on the fast path (placement model +
  per-layer tension windows on the unit model + Shupe sensitivity of the as-wound turns);
- :mod:`~fogwind.production.engine`: many coils on dask.distributed (or in-process);
- :mod:`~fogwind.production.limits`: the user's acceptance limits and the yield;
- :mod:`~fogwind.production.sweep`: design points (tension, speed, pattern, slow zone, gains);
- :mod:`~fogwind.production.results`: the Parquet table, summary, plot and HTML report;
- :mod:`~fogwind.production.study_plan`: a study planned from its options (inputs read, designs built);
- :mod:`~fogwind.production.cli`: the two commands.
"""

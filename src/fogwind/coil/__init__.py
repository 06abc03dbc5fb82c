"""fogwind.coil: what the machine winds.

Data flow: ``spec`` (CoilSpec from TOML) -> ``geometry`` (packing) -> ``patterns``
(layer strings) -> ``plan`` (WindPlan: layers, swaps, crossovers, turn arrays) ->
``thermal`` (Shupe error, with ``fields``), ``placement`` (per-turn landing model on a
``profile`` of fiber diameters), ``render`` (cross-sections); ``design`` gathers them
and ``cli`` exposes ``fogwind coil design|plan|thermal|place|render``.
"""

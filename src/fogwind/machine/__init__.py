"""fogwind.machine: the winder of thesis chapter 3 as a digital twin.

Modules: ``params`` (machine.toml), ``axes`` (positioning system), ``shaft``,
``ride_clamp``, ``wiring`` (relay board, slip rings, detection, start-up/clean-up),
``tension_states`` (the six states' transitions), ``unit_settings`` (a unit's controller
settings and phases), ``tension_link`` (states -> tension-kernel settings),
``supply_unit``, ``ride`` (ride load cell, eq. 4/5), ``dancer_motor`` and
``ride_calibration`` (open-loop ride control), ``geometry`` and ``interlocks``
(swept-path interference), ``faults``, ``events``, ``refusals``, ``sequences`` (swap and
friends), ``backend`` (the one machine interface, SI: the Backend protocol programs run
on), ``twin`` (the digital twin: a facade over ``twin_state``, ``twin_geometry``,
``twin_checks``, ``twin_motion``, ``twin_units``, ``twin_shaft``, ``twin_stepper``,
``twin_monitors``), ``cli`` (``fogwind calibrate ride``), ``plots``.
"""

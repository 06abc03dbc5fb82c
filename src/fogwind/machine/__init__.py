"""fogwind.machine: the winder of thesis chapter 3 as a digital twin.

Modules: ``params`` (machine.toml), ``axes`` (positioning system), ``shaft``,
``ride_clamp``, ``wiring`` (relay board, slip rings, detection, start-up/clean-up),
``tension_states`` (the six states and their transitions), ``tension_link`` (states ->
tension-kernel settings), ``supply_unit``, ``ride`` (ride load cell, eq. 4/5),
``dancer_motor`` and ``ride_calibration`` (open-loop ride control), ``geometry`` and
``interlocks`` (swept-path interference), ``faults``, ``events``, ``refusals``,
``sequences`` (swap and friends), ``backend`` (the one machine interface, SI: the
Backend protocol programs run on), ``twin`` (the digital twin), ``cli`` (``fogwind calibrate ride``), ``plots``.
"""

"""The measurement notch of a tension loop: why a notch, and its coefficients.

The lines the thesis found on its machine's load cell (section 4.3.1) are the main
shaft's resonance at 59.62 Hz, which grows with the shaft speed and reaches the load
cell through the fiber (about 1.5 g std at 90 dps), and the positioning system's
17.03 Hz line (jogs ring it). In the unit model they are *measurement* disturbances
(:mod:`fogwind.tension.machine_disturbances`): they add to what the load cell reads,
not to the tension the coil gets. No controller can take them out of the reading;
what a controller can do is not act on them, because every gram of a line that the
tension loop passes to the dancer motor becomes a true tension oscillation.

A notch is the right tool here rather than an observer: the lines sit at fixed,
measured frequencies (they do not move with the winding speed: the resonance is the
shaft's, the speed only drives it), they are far from the loop's crossover (a few hertz),
and nothing has to be estimated or cancelled, only ignored. A second-order notch of
quality ``q`` removes the line completely at its centre, costs a phase lag of only
``atan((f / f0) / (q (1 - (f / f0)^2)))`` below it (1.0 deg at 5 Hz for 59.62 Hz, ``q = 5``),
and needs no model of the line's dynamics. An observer (a disturbance model with the
line's frequency and damping, estimated and subtracted) would do the same at best, with
more parameters to get wrong. The notch is wide enough (``q = 5``: 12 Hz at -3 dB) for the
band the shaft mode occupies (damping ratio 0.02, quality 25: 2.4 Hz).

The notch is the second biquad of a loop's measurement filter
(:class:`~fogwind.tension.control.PIDGains` ``notch_hz``, ``notch_q``), after the
low-pass; the compiled kernel runs both in cascade.
"""

from __future__ import annotations


def notch_biquad(notch_hz: float, q: float, dt: float) -> tuple[float, float, float, float, float]:
    """Second-order notch at ``notch_hz`` [Hz] with quality ``q`` sampled every ``dt`` [s],
    as ``(b0, b1, b2, a1, a2)`` (the :func:`~fogwind.tension.control.lowpass_biquad` form;
    unit gain at DC and far from the centre, zero at the centre). ``notch_hz = 0`` is the
    identity ``(1, 0, 0, 0, 0)``."""
    if notch_hz <= 0.0:
        return 1.0, 0.0, 0.0, 0.0, 0.0
    if not q > 0.0:
        raise ValueError(f"notch_q must be positive (got {q:g})")
    from scipy import signal

    b, a = signal.iirnotch(notch_hz, q, fs=1.0 / dt)
    return float(b[0]), float(b[1]), float(b[2]), float(a[1]), float(a[2])

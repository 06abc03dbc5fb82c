"""Reference (peer) simulations of the sampled tension loop: scipy and python-control.

These are the yardsticks the compiled kernel is checked and timed against. They
integrate exactly the plant of :mod:`fogwind.tension.plant` (its numba ``plant_rhs``)
with general-purpose adaptive solvers, the controller held constant between samples
(zero-order hold), as a Simulink model with a discrete controller does:

* :func:`simulate` with ``solver="scipy"`` (:data:`simulate_scipy`): one
  ``scipy.integrate.solve_ivp`` call per sample interval;
* ``solver="python-control"`` (:data:`simulate_control`): one
  ``control.input_output_response`` call per sample interval on :func:`plant_iosys`.

The controller is a callable ``law(k, t, x) -> (E_s, E_d, brake)`` evaluated at each
sample ``t = k dt`` on the plant state at that instant; it owns its own state (PID
integrators, noise generator). :func:`command_replay` turns a recorded command
sequence into such a law, so a reference can be driven with exactly the inputs the
kernel used, and :func:`kernel_controller` evaluates the stepping kernel's own
controller (sensors, loop 1, loop 2, feedforward) at each sample, so a reference run is
the same closed loop as a kernel run by construction. The product-spool fiber speed
``F_p`` [m/s] is either a function of time or an array of one value per sample period
held over it (what the kernel does).

Units SI; sign conventions as in :mod:`fogwind.tension.plant`.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from typing import Callable

import numpy as np

from fogwind.tension.plant import (
    N_STATES, P_C1, P_C2, P_FPROBE, P_K1, P_K2, P_KSTOP, P_XMAX, P_XMIN, P_XPROBE, S_PLD, S_XD, S_XK1, S_XK2,
    STATE_NAMES, PlantParams, linear_matrices, load_cell_tension, plant_rhs, stretch_rates,
)

ControlLaw = Callable[[int, float, np.ndarray], tuple[float, float, float]]
FiberSpeed = Callable[[float], float] | np.ndarray

#: Absolute tolerances per state [P_rs, P_rd, P_ld, X_k1, X_k2, x_d] used by default:
#: about 1e-8 of each state's typical magnitude in a 6 g, 90 dps wind.
DEFAULT_ATOL = np.array([1e-13, 1e-15, 1e-14, 1e-12, 1e-12, 1e-12])

PLANT_INPUTS = ("E_s", "E_d", "F_p")
PLANT_OUTPUTS = ("T_f", "V_d", "x_d")


@dataclass
class ReferenceResult:
    """Sampled record of a reference run.

    Attributes
    ----------
    t : (n+1,) sample times [s], ``t[k] = k dt``.
    x : (n+1, 6) plant state at the sample times.
    u : (n, 3) commands ``(E_s [N m], E_d [N], brake)`` held over ``[t[k], t[k+1])``.
    """

    t: np.ndarray
    x: np.ndarray
    u: np.ndarray

    def tension(self, params: PlantParams, fiber_speed: np.ndarray | float = 0.0) -> np.ndarray:
        """True load-cell (segment 2) tension at the sample times [N] (``fiber_speed``: the
        product fiber speed at those instants, for the segment's damping term)."""
        p = params.to_array()
        v = np.broadcast_to(np.asarray(fiber_speed, dtype=float), (self.x.shape[0],))
        return np.array([load_cell_tension(xk, p, float(vk)) for xk, vk in zip(self.x, v)])


def command_replay(commands: np.ndarray) -> ControlLaw:
    """A control law that replays a recorded ``(n, 2)`` or ``(n, 3)`` command array.

    Columns ``E_s`` [N m], ``E_d`` [N] and optionally ``brake``; row ``k`` is held over
    sample interval ``k``.
    """
    cmd = np.asarray(commands, dtype=float)

    def law(k: int, t: float, x: np.ndarray) -> tuple[float, float, float]:
        row = cmd[k]
        return float(row[0]), float(row[1]), float(row[2]) if row.size > 2 else 0.0

    return law


def kernel_controller(p: np.ndarray, c: np.ndarray, flags: np.ndarray, x0: np.ndarray,
                      f_p: np.ndarray, ff: np.ndarray, noise: np.ndarray) -> ControlLaw:
    """The stepping kernel's controller as a control law for the reference solvers.

    At sample ``k`` the plant part of a private kernel state is overwritten with the
    reference's state and the kernel is stepped once
    (:func:`fogwind.tension.kernel.step_closed_loop`): it samples the sensors (noise
    ``noise[k]``, quantization), updates the PIDs and feedforward (``ff[k]``) and stores
    the commands it applies, which are returned. The kernel's own plant advance in that
    step is discarded. Costs one kernel step per sample, negligible next to the solvers.

    Parameters
    ----------
    p, c, flags : kernel arrays (plant parameters, controller array, settings).
    x0 : (N_KSTATE,) initial kernel state (controller memory), copied.
    f_p, ff, noise : per-step kernel inputs (the same arrays a kernel run gets).
    """
    from fogwind.tension import kernel as kn

    xk = np.array(x0, dtype=float)
    out = np.empty((2, kn.N_OUT))
    brake = 1.0 if flags[kn.F_BRAKE] >= 0.5 else 0.0

    def law(k: int, t: float, x: np.ndarray) -> tuple[float, float, float]:
        xk[:N_STATES] = x
        kn.step_closed_loop(xk, p, c, flags, f_p[k:k + 1], ff[k:k + 1], noise[k:k + 1], out)
        return float(xk[kn.K_ES]), float(xk[kn.K_ED]), brake

    return law


def _speed_on_interval(fiber_speed: FiberSpeed, k: int) -> Callable[[float], float]:
    if callable(fiber_speed):
        return fiber_speed
    v = float(fiber_speed[k])
    return lambda t: v


def _kink_events(p: np.ndarray, speed: Callable[[float], float], brake: float) -> list:
    """solve_ivp event functions at the plant's kinks: each segment's stretch crossing zero
    and its Kelvin-Voigt force ``k x + c x'`` crossing zero (slack/taut: the tension is
    ``max(k x + c x', 0)`` while stretched, so it has a kink at either; both are smooth in
    the state, so the solver lands on them), the end stops, the probe contact and the
    probe lift-off (see :func:`fogwind.tension.plant.dancer_contact_force`)."""
    lift = p[P_XPROBE] - p[P_FPROBE] / p[P_KSTOP]  # the probe lifts off its own stop
    levels = ((S_XK1, 0.0), (S_XK2, 0.0), (S_XD, p[P_XMIN]), (S_XD, p[P_XMAX]), (S_XD, p[P_XPROBE]), (S_XD, lift))

    def make(i: int, level: float):
        def event(t, x):
            return x[i] - level

        event.terminal = True
        return event

    def make_force(i: int):
        k, c = (p[P_K1], p[P_C1]) if i == 0 else (p[P_K2], p[P_C2])

        def event(t, x):
            return k * x[S_XK1 + i] + c * stretch_rates(x, speed(t), brake, p)[i]

        event.terminal = True
        return event

    forces = [make_force(i) for i in (0, 1) if (p[P_C1] if i == 0 else p[P_C2]) > 0.0]
    return [make(i, level) for i, level in levels] + forces


def _check_horizon(t_end: float, dt: float) -> int:
    if not dt > 0:
        raise ValueError(f"sample period must be positive, got {dt}")
    n = int(round(t_end / dt))
    if n < 1 or abs(n * dt - t_end) > 1e-9 * max(1.0, t_end):
        raise ValueError(f"horizon {t_end} s is not a whole number of samples of {dt} s")
    return n


#: Solver settings per peer when not given: scipy tight (the accuracy reference),
#: python-control at its RK45 with a tight relative tolerance.
SOLVER_DEFAULTS = {
    "scipy": {"method": "DOP853", "rtol": 1e-10, "atol": DEFAULT_ATOL},
    "python-control": {"method": "RK45", "rtol": 1e-8, "atol": 1e-12},
}


def simulate(
    params: PlantParams,
    x0: np.ndarray,
    t_end: float,
    dt: float,
    law: ControlLaw,
    fiber_speed: FiberSpeed,
    *,
    solver: str = "scipy",
    method: str | None = None,
    rtol: float | None = None,
    atol: np.ndarray | float | None = None,
    locate_kinks: bool = True,
) -> ReferenceResult:
    """The sampled closed loop integrated by a peer solver between samples (commands held).

    Parameters
    ----------
    params : plant parameters.
    x0 : (6,) initial state.
    t_end, dt : horizon and controller sample period [s]; ``t_end`` a multiple of ``dt``.
    law : controller, called once per sample (see module docstring).
    fiber_speed : product-spool fiber speed [m/s]: ``F_p(t)``, or (n,) held per sample.
    solver : ``"scipy"`` (``solve_ivp`` per sample period) or ``"python-control"``
        (``input_output_response`` of :func:`plant_iosys` per sample period; python-control
        cannot interconnect a continuous plant with a discrete controller; it interpolates
        ``F_p`` linearly between the period's ends; no brake input).
    method, rtol, atol : solver settings (defaults :data:`SOLVER_DEFAULTS`).
    locate_kinks : scipy only: stop and restart the integrator where a fiber segment goes
        slack or taut and where the dancer meets an end stop, the spring probe or its
        lift-off (the forces have a kink there), so tight tolerances hold across them.

    Returns
    -------
    ReferenceResult
    """
    if solver not in SOLVER_DEFAULTS:
        raise ValueError(f"solver must be one of {', '.join(SOLVER_DEFAULTS)}, got {solver!r}")
    opts = dict(SOLVER_DEFAULTS[solver])
    opts.update({k: v for k, v in (("method", method), ("rtol", rtol), ("atol", atol)) if v is not None})
    n = _check_horizon(t_end, dt)
    if solver == "scipy":
        advance = _scipy_advance(params, fiber_speed, dt, opts, locate_kinks)
    else:
        advance = _control_advance(params, fiber_speed, opts)
    return _sampled_loop(x0, n, dt, law, advance)


simulate_scipy = functools.partial(simulate, solver="scipy")
simulate_scipy.__doc__ = "``simulate(..., solver='scipy')``: solve_ivp between samples."
simulate_control = functools.partial(simulate, solver="python-control")
simulate_control.__doc__ = "``simulate(..., solver='python-control')``: input_output_response between samples."


def _scipy_advance(params: PlantParams, fiber_speed: FiberSpeed, dt: float, opts: dict, locate_kinks: bool):
    """``advance(k, t0, t1, x, E_s, E_d, brake)`` with ``solve_ivp`` (see :func:`simulate`)."""
    from scipy.integrate import solve_ivp

    p = params.to_array()
    dx = np.empty(N_STATES)

    def advance(k: int, t0: float, t1: float, x: np.ndarray, e_s: float, e_d: float, brake: float) -> np.ndarray:
        speed = _speed_on_interval(fiber_speed, k)
        kinks = _kink_events(p, speed, brake) if locate_kinks else []

        def f(t, y):
            plant_rhs(y, e_s, e_d, speed(t), brake, p, dx)
            return dx.copy()

        while True:
            # a kink the state sits on now is behind us: watch only the others
            events = [e for e in kinks if abs(e(t0, x)) > 1e-15] or None
            sol = solve_ivp(f, (t0, t1), x, events=events, **opts)
            if not sol.success:
                raise RuntimeError(f"solve_ivp failed at t = {t0:.6f} s: {sol.message}")
            x = sol.y[:, -1].copy()
            if sol.status == 1 and t1 - sol.t[-1] > 1e-12 * dt:  # stopped at a kink: restart there
                t0 = sol.t[-1]
                continue
            return x

    return advance


def _control_advance(params: PlantParams, fiber_speed: FiberSpeed, opts: dict):
    """``advance(k, t0, t1, x, E_s, E_d, brake)`` with ``input_output_response``."""
    import control

    sys = plant_iosys(params)
    u = np.empty((3, 2))

    def advance(k: int, t0: float, t1: float, x: np.ndarray, e_s: float, e_d: float, brake: float) -> np.ndarray:
        if brake >= 0.5:
            raise ValueError("the python-control plant has no brake input")
        speed = _speed_on_interval(fiber_speed, k)
        u[0, :] = e_s
        u[1, :] = e_d
        u[2, 0], u[2, 1] = speed(t0), speed(t1)
        resp = control.input_output_response(sys, [t0, t1], u, x, solve_ivp_kwargs=opts, return_states=True)
        return np.asarray(resp.states)[:, -1].copy()

    return advance


def _sampled_loop(x0: np.ndarray, n: int, dt: float, law: ControlLaw, advance) -> ReferenceResult:
    """Zero-order-hold loop: at each sample ask ``law`` for the commands, then
    ``advance(k, t_k, t_k+1, x, E_s, E_d, brake)`` the plant over the sample period."""
    ts = np.arange(n + 1) * dt
    xs = np.empty((n + 1, N_STATES))
    us = np.empty((n, 3))
    xs[0] = np.asarray(x0, dtype=float)
    for k in range(n):
        us[k] = law(k, ts[k], xs[k])
        xs[k + 1] = advance(k, ts[k], ts[k + 1], xs[k].copy(), *us[k])
    return ReferenceResult(ts, xs, us)


def plant_iosys(params: PlantParams, name: str = "supply_unit"):
    """The nonlinear plant as a python-control ``NonlinearIOSystem``.

    Inputs ``[E_s, E_d, F_p]`` (brake released), states as in
    :mod:`fogwind.tension.plant`, outputs ``[T_f, V_d, x_d]`` (load-cell tension [N],
    dancer velocity [m/s] and position [m], down positive). Built on ``plant_rhs``.
    """
    import control

    p = params.to_array()

    def updfcn(t, x, u, _params):
        dx = np.empty(N_STATES)
        plant_rhs(np.asarray(x, dtype=float), float(u[0]), float(u[1]), float(u[2]), 0.0, p, dx)
        return dx

    def outfcn(t, x, u, _params):
        t2 = load_cell_tension(np.asarray(x, dtype=float), p, float(u[2]))
        return np.array([t2, x[S_PLD] / params.M_d, x[S_XD]])

    return control.nlsys(
        updfcn, outfcn, states=list(STATE_NAMES), inputs=list(PLANT_INPUTS),
        outputs=list(PLANT_OUTPUTS), name=name,
    )


def linear_iosys(params: PlantParams, name: str = "supply_unit_linear"):
    """The linearized taut, friction-free plant as a python-control ``StateSpace``.

    Same inputs, states and outputs as :func:`plant_iosys` (from
    :func:`fogwind.tension.plant.linear_matrices` with the dancer position).
    """
    import control

    A, B, C, D = linear_matrices(params, with_position=True)
    return control.ss(A, B, C, D, states=list(STATE_NAMES), inputs=list(PLANT_INPUTS),
                      outputs=list(PLANT_OUTPUTS), name=name)

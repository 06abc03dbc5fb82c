"""The compiled closed-loop stepping kernel of one supply unit (numba, plain arrays).

:func:`step_closed_loop` advances plant + loop 1 + loop 2 + feedforward + sensors by
``N`` control periods. Everything it needs is in plain float64 arrays, so it can be
called block after block (the state array carries plant and controller memory), from
the machine twin, the scenario runner and the batch runner alike.

Arrays (index constants below; all SI: N, m, s, rad)
------------------------------------------------------
``x``  (N_KSTATE,) state, mutated in place: plant ``x[:6]`` (see
       :mod:`fogwind.tension.plant`), fiber paid out / wound on [m], friction mode,
       PID memories, the commands last applied, the global step counter.
``p``  (plant.N_PARAMS,) plant parameters (``PlantParams.to_array()``).
``c``  (N_CTRL,) controller configuration: loop gains (``control.G_*`` blocks at
       ``C_L1`` and ``C_L2``), Gain 1, feedforward torque per acceleration, control
       period, plant substeps, DAQ/encoder quantization, divergence limits, output
       decimation, and the exact-step tables (``C_AFF*``, see below) with the plant
       parameters and step length they were built for.
``flags`` (N_FLAGS,) settings the machine may change between blocks: loop 1 on, loop 2
       on, brake, supply bias torque, dancer bias force, set tension, feedforward on,
       dancer set point.
``f_p, ff, noise`` (N,) per-step inputs: product fiber velocity [m/s], feedforward
       signal (estimated product-fiber acceleration [m/s^2]), additive load-cell noise [N].
``out`` (>= rows, N_OUT) decimated record, one row every ``c[C_DECIM]`` steps (global
       step counter multiple), sampled at the control instant before the step.

Returns ``(rows_written, diverged_step)``; ``diverged_step`` is -1, or the index within
this block of the step after which the state left its physical range (non-finite,
tension above ``C_T_LIMIT``, spool faster than ``C_WS_LIMIT``, dancer beyond its end
stops by ``C_X_LIMIT``). The kernel then stops; ``x`` holds the diverged state.

Integration: classic RK4 with ``c[C_NSUB]`` substeps per control period
(``CONTACT_SUBSTEPS`` times more while the stiff end-stop or probe contact is engaged),
commands and ``F_p`` held (zero-order hold). Substeps are split at events so that no
kink or switch is stepped over: a fiber segment going slack or taut, end-stop and
spring-probe contact and release, probe lift-off, and the coulomb-friction stick/slip
switches. Friction is an explicit mode: a stuck dancer has exactly zero velocity; it
breaks away when the applied force exceeds the friction level and sticks when its
velocity reaches zero with the applied force within it. Event instants are found by
Illinois regula falsi on RK4 steps from the substep start.

Exact step: where the plant is affine (both segments taut, dancer clear of the end stops
and the probe, one substep per period, friction mode fixed; brake on or off: the braked
spool is one more linear case, its momentum held at zero) a period is the
exact ``y+ = Phi y + Gamma u`` with the tables of :func:`affine_step_tables` (stored in
``c`` by :func:`controller_array`; used only if ``c`` holds them for the same plant
parameters and step, else everything goes through RK4). If the end state leaves the
region the step is redone with RK4 and events; a stick/slip switch inside the step is
located on the step's cubic Hermite interpolant (also for RK4 trial steps) and landed on
with one RK4 step.
"""

from __future__ import annotations

import hashlib
from pathlib import Path

import numpy as np
from numba import njit

from fogwind.tension import control as ctl
from fogwind.tension import plant as pl
from fogwind.tension.plant import FAST


def _invalidate_stale_cache() -> None:
    """Drop this module's numba cache when the inlined physics changed.

    numba keys a cached function on its own source file only; the kernel inlines code
    from ``plant.py`` and ``control.py``, so a change there alone would leave a stale
    compiled kernel. A hash of the three sources is kept beside the cache.
    """
    here = Path(__file__).resolve().parent
    digest = hashlib.sha256()
    for name in ("plant.py", "control.py", "kernel.py"):
        digest.update((here / name).read_bytes())
    cache = here / "__pycache__"
    stamp = cache / "kernel.deps.sha256"
    try:
        if stamp.is_file() and stamp.read_text() == digest.hexdigest():
            return
        for f in list(cache.glob("kernel.*.nbi")) + list(cache.glob("kernel.*.nbc")):
            f.unlink()
        cache.mkdir(exist_ok=True)
        stamp.write_text(digest.hexdigest())
    except OSError:  # read-only install: numba then caches elsewhere or not at all
        pass


_invalidate_stale_cache()

# --- kernel state layout -------------------------------------------------------------
K_PRS, K_PRD, K_PLD, K_XK1, K_XK2, K_XD = range(6)  # plant states (plant.S_*)
K_LPAID = 6  # fiber paid out by the supply spool since start [m]
K_LWOUND = 7  # fiber wound onto the product spool since start [m]
N_INTEGRATED = 8
K_FMODE = 8  # friction mode (plant.FRICTION_*), 0 = not yet initialised
K_PID1 = 9  # loop-1 PID state (control.PS_* block, control.N_PID_STATE)
K_PID2 = K_PID1 + ctl.N_PID_STATE  # loop-2 PID state
K_ES = K_PID2 + ctl.N_PID_STATE  # supply torque applied in the last step [N m]
K_ED = K_ES + 1  # dancer force applied in the last step [N]
K_STEP = K_ES + 2  # global step counter (float)
K_TMEAS = K_ES + 3  # last measured tension [N]
K_FFRIC = K_ES + 4  # last coulomb friction force on the dancer [N], positive up
K_VG = K_ES + 5  # guide wheel rim speed [m/s] (the far end of segment 2; product speed without the wheel)
K_XK3 = K_ES + 6  # segment 3 (guide wheel -> product spool) stretch [m]
N_KSTATE = K_ES + 7

# --- controller configuration layout ----------------------------------------------------
C_L1 = 0  # loop-1 gains (control.G_* block, control.N_GAINS)
C_L2 = C_L1 + ctl.N_GAINS  # loop-2 gains
C_GAIN1 = C_L2 + ctl.N_GAINS  # open-loop dancer force per set tension
C_FF_TORQUE = C_GAIN1 + 1  # feedforward supply torque per fiber acceleration [N m s^2/m] (gain included)
C_DT = C_GAIN1 + 2  # control period [s]
C_NSUB = C_GAIN1 + 3  # RK4 substeps per control period
C_DAQ_LSB = C_GAIN1 + 4  # load-cell quantization step [N] (0: none)
C_DAQ_RANGE = C_GAIN1 + 5  # load-cell full scale, measurement clipped to +-range [N] (0: none)
C_ENC_LSB = C_GAIN1 + 6  # dancer encoder quantization step [m] (0: none)
C_T_LIMIT = C_GAIN1 + 7  # divergence: tension above this [N]
C_WS_LIMIT = C_GAIN1 + 8  # divergence: supply spool faster than this [rad/s]
C_X_LIMIT = C_GAIN1 + 9  # divergence: dancer beyond its end stops by more than this [m]
C_DECIM = C_GAIN1 + 10  # output decimation: one row every this many steps
# exact affine step of the plant where it is linear (see affine_step_tables): the step
# length and the plant parameters the tables were built for, then the two tables
C_AFF_H = C_GAIN1 + 11  # step length of the tables [s] (0: no tables)
C_AFF_P = C_GAIN1 + 12  # the plant parameters the tables were built from (all of them)
N_AFF_PARAMS = pl.N_PARAMS
C_AFF = C_AFF_P + N_AFF_PARAMS  # tables: [brake (off, on)][mode (free/slip, stick)][row 8][8 state + 4 input]
N_AFF_COLS = 12
N_AFF_TABLES = 4  # table index: 2 * brake + stuck
# the guide wheel and segment 3 (linear, exact per period): z = [v_g, X_k3], inputs held
# over the period u = [F_end, T2]; z+ = Phi z + Gamma u (see guide_wheel_tables)
C_GW_ON = C_AFF + N_AFF_TABLES * 8 * N_AFF_COLS  # 1: the wheel is integrated (plant guide_wheel_inertia > 0)
C_GW = C_GW_ON + 1  # Phi (2x2) then Gamma (2x2), row-major
N_CTRL = C_GW + 8

# --- settings (flags) layout --------------------------------------------------------------
F_LOOP1 = 0  # 1: loop 1 (dancer position -> supply torque) on
F_LOOP2 = 1  # 1: loop 2 (tension -> dancer force) on
F_BRAKE = 2  # 1: supply-spool brake engaged
F_BIAS_S = 3  # supply-motor bias torque [N m] (added always)
F_BIAS_D = 4  # dancer-motor bias force [N] (added always)
F_TSET = 5  # set tension [N]
F_FF = 6  # 1: feedforward on
F_XSET = 7  # dancer set point [m], down positive (0: horizontal)
N_FLAGS = 8

# --- output channels -----------------------------------------------------------------------
O_T, O_TMEAS, O_TTRUE, O_T1, O_XD, O_VD, O_WS, O_ES, O_ED, O_FFRIC, O_FP, O_TCOIL = range(12)
N_OUT = 12
OUT_NAMES = ("t", "tension_meas_N", "tension_N", "tension1_N", "dancer_pos_m", "dancer_vel_mps",
             "spool_speed_radps", "supply_torque_Nm", "dancer_force_N", "friction_N", "fiber_speed_mps",
             "tension_coil_N")

# stretch 1, stretch 2, upper stop, lower stop, probe contact, stick/slip, probe lift-off, stop
# release, force law 1, force law 2 (the damped segments' slack/taut kinks), the supply
# friction's band edges (its torque kinks where the spool speed crosses +-w_cs)
N_EVENTS = 12
FRICTION_EVENT = 5
RELEASE_EVENT = 7
_MAX_SPLITS = 6  # per substep; beyond that the rest of the substep is stepped over
CONTACT_SUBSTEPS = 4  # finer RK4 steps while an end stop or the probe is engaged
_ROOT_ITERATIONS = 30  # Illinois iterations locating one event
_ROOT_TOL = 1e-7  # event time tolerance, fraction of the substep
# stick/slip switches: landing 1e-4 of a substep off leaves a velocity of ~1e-7 m/s to zero
_ROOT_TOL_FRICTION = 1e-4
# stick/slip switches located on the RK4 step's cubic Hermite interpolant to this fraction
# of the substep (its O(h^4) interpolation error is far below it)
_HERMITE_TOL = 1e-6


@njit(cache=True, inline="always", error_model="numpy", fastmath=FAST)
def _deriv(y, e_s, e_d, f_p, brake, fmode, q):
    """Derivative of the integrated tuple ``y`` (8,) and the friction force."""
    d = pl.plant_derivatives(y, e_s, e_d, f_p, brake, fmode, q)
    paid = 0.0 if brake >= 0.5 else q[pl.P_RS] * y[K_PRS] / q[pl.P_JS]
    return (d[0], d[1], d[2], d[3], d[4], d[5], paid, f_p), d[6]


@njit(cache=True, inline="always", error_model="numpy", fastmath=FAST)
def _axpy(y, a, k):
    return (y[0] + a * k[0], y[1] + a * k[1], y[2] + a * k[2], y[3] + a * k[3],
            y[4] + a * k[4], y[5] + a * k[5], y[6] + a * k[6], y[7] + a * k[7])


def _rk4_step(y, h, e_s, e_d, f_p, brake, fmode, q):
    """One classic Runge-Kutta step of length ``h`` (inputs held)."""
    k1 = _deriv(y, e_s, e_d, f_p, brake, fmode, q)[0]
    k2 = _deriv(_axpy(y, 0.5 * h, k1), e_s, e_d, f_p, brake, fmode, q)[0]
    k3 = _deriv(_axpy(y, 0.5 * h, k2), e_s, e_d, f_p, brake, fmode, q)[0]
    k4 = _deriv(_axpy(y, h, k3), e_s, e_d, f_p, brake, fmode, q)[0]
    s = h / 6.0
    return (y[0] + s * (k1[0] + 2.0 * k2[0] + 2.0 * k3[0] + k4[0]),
            y[1] + s * (k1[1] + 2.0 * k2[1] + 2.0 * k3[1] + k4[1]),
            y[2] + s * (k1[2] + 2.0 * k2[2] + 2.0 * k3[2] + k4[2]),
            y[3] + s * (k1[3] + 2.0 * k2[3] + 2.0 * k3[3] + k4[3]),
            y[4] + s * (k1[4] + 2.0 * k2[4] + 2.0 * k3[4] + k4[4]),
            y[5] + s * (k1[5] + 2.0 * k2[5] + 2.0 * k3[5] + k4[5]),
            y[6] + s * (k1[6] + 2.0 * k2[6] + 2.0 * k3[6] + k4[6]),
            y[7] + s * (k1[7] + 2.0 * k2[7] + 2.0 * k3[7] + k4[7]))


# The common path (the trial step of every substep) is inlined into the kernel; the
# event-refinement paths call the compiled function (inlining every call site would
# quadruple the compile time for no speed).
_rk4_inline = njit(inline="always", error_model="numpy", fastmath=FAST)(_rk4_step)
_rk4 = njit(cache=True, error_model="numpy", fastmath=FAST)(_rk4_step)


def _event_functions(y, e_d, f_p, brake, fmode, q):
    """Event functions: a sign change inside a step marks a kink to land on."""
    if q[pl.P_FC] <= 0.0:
        g5 = 1.0
    elif fmode == pl.FRICTION_STICK:
        g5 = q[pl.P_FS] - abs(pl.dancer_applied_force(y, e_d, f_p, brake, q))
    else:
        g5 = fmode * y[K_PLD]  # slip: velocity in the slip direction
    # end-stop release: the clipped spring-damper force reaching zero inside a stop
    v = y[K_PLD] / q[pl.P_MD]
    if y[K_XD] > q[pl.P_XMAX]:
        g7 = q[pl.P_KSTOP] + q[pl.P_CSTOP] * v
    elif y[K_XD] < q[pl.P_XMIN]:
        g7 = q[pl.P_KSTOP] - q[pl.P_CSTOP] * v
    else:
        g7 = 1.0
    # a damped segment's tension max(k x + c x', 0) (while stretched) kinks where the stretch
    # crosses zero and where its force law does: two events, each continuous in the state
    # (one discontinuous function would stall the root finder at the jump c x')
    r1, r2 = pl.stretch_rates(y, f_p, brake, q)
    # (watched only while stretched: a slack segment's rate crossing zero is no kink)
    f1 = q[pl.P_K1] * y[K_XK1] + q[pl.P_C1] * r1 if (q[pl.P_C1] > 0.0 and y[K_XK1] > 0.0) else 1.0
    f2 = q[pl.P_K2] * y[K_XK2] + q[pl.P_C2] * r2 if (q[pl.P_C2] > 0.0 and y[K_XK2] > 0.0) else 1.0
    if q[pl.P_TCS] > 0.0 and brake < 0.5:
        w_s = y[K_PRS] / q[pl.P_JS]
        s1, s2 = w_s - q[pl.P_WCS], w_s + q[pl.P_WCS]
    else:
        s1, s2 = 1.0, 1.0
    return (y[K_XK1], y[K_XK2], y[K_XD] - q[pl.P_XMIN], y[K_XD] - q[pl.P_XMAX],
            y[K_XD] - q[pl.P_XPROBE], g5, y[K_XD] - q[pl.P_XPROBE] + q[pl.P_FPROBE] / q[pl.P_KSTOP], g7, f1, f2,
            s1, s2)


# inlined on the common path, called (compiled once) on the rare event paths
_events = njit(inline="always", error_model="numpy", fastmath=FAST)(_event_functions)
_events_call = njit(cache=True, error_model="numpy", fastmath=FAST)(_event_functions)


@njit(cache=True, inline="always", error_model="numpy", fastmath=FAST)
def _crossed(ga, gb, i):
    if i == FRICTION_EVENT or i == RELEASE_EVENT:  # only a fall to zero counts
        return (ga > 0.0 and gb <= 0.0) or (ga == 0.0 and gb < 0.0)
    # strictly past zero: the contact laws switch on strict inequalities (x > x_max ...)
    return (ga > 0.0 and gb < 0.0) or (ga < 0.0 and gb > 0.0)


@njit(cache=True, error_model="numpy", fastmath=FAST)
def _friction_mode_at_rest(y, e_d, f_p, brake, q):
    """Stick if the applied force is within the static (breakaway) level, else slip its way."""
    fa = pl.dancer_applied_force(y, e_d, f_p, brake, q)
    if abs(fa) <= q[pl.P_FS]:
        return pl.FRICTION_STICK
    return pl.FRICTION_SLIP_POS if fa > 0.0 else pl.FRICTION_SLIP_NEG


@njit(cache=True, inline="always", error_model="numpy", fastmath=FAST)
def _friction_force(y, e_d, f_p, brake, fmode, q):
    """Coulomb friction on the dancer in the current mode [N], positive up."""
    fc = q[pl.P_FC]
    if fc <= 0.0:
        return 0.0
    if fmode == pl.FRICTION_STICK:
        return pl.dancer_applied_force(y, e_d, f_p, brake, q)
    if fmode == pl.FRICTION_SLIP_POS:
        return fc
    if fmode == pl.FRICTION_SLIP_NEG:
        return -fc
    return pl.coulomb_friction(y[K_PLD] / q[pl.P_MD], pl.dancer_applied_force(y, e_d, f_p, brake, q), fc, q[pl.P_VSTICK],
                               q[pl.P_FS])




#: momenta below this are zero [SI]: a decaying momentum (the braked pulley, a stuck
#: dancer's neighbours) would otherwise end on a subnormal fixed point of the RK4 step
#: (e.g. 2e-323), and every flop on a subnormal costs ~100 cycles (1.2 us a step)
TINY_MOMENTUM = 1e-300


@njit(cache=True, inline="always", error_model="numpy", fastmath=FAST)
def _flush_tiny(y):
    """``y`` with the three momenta below :data:`TINY_MOMENTUM` set to exactly zero."""
    return (y[0] if abs(y[0]) >= TINY_MOMENTUM else 0.0, y[1] if abs(y[1]) >= TINY_MOMENTUM else 0.0,
            y[2] if abs(y[2]) >= TINY_MOMENTUM else 0.0, y[3], y[4], y[5], y[6], y[7])


@njit(cache=True, inline="always", error_model="numpy", fastmath=FAST)
def _stopped(y):
    return (y[0], y[1], 0.0, y[3], y[4], y[5], y[6], y[7])


@njit(cache=True, inline="always", error_model="numpy", fastmath=FAST)
def _first_event(ga, gb):
    """Index of the earliest event function crossing between ``ga`` and ``gb`` (-1: none)
    and its linear-interpolation fraction of the step."""
    first = -1
    theta = 2.0
    for i in range(N_EVENTS):
        if _crossed(ga[i], gb[i], i):
            th = ga[i] / (ga[i] - gb[i])
            if th < theta:
                theta = th
                first = i
    return first, theta


@njit(cache=True, error_model="numpy", fastmath=FAST)
def _advance(y, ga, h_total, e_s, e_d, f_p, brake, fmode, q):
    """Advance ``y`` by ``h_total``; returns ``(y, friction_mode, events at the new y)``.

    ``ga`` are the event functions at ``y`` for the current command. The common case
    (no event inside the substep) is inlined into the kernel; a substep with an event
    goes to :func:`_advance_split`.
    """
    if fmode == pl.FRICTION_STICK and abs(pl.dancer_applied_force(y, e_d, f_p, brake, q)) > q[pl.P_FS]:
        fmode = _friction_mode_at_rest(y, e_d, f_p, brake, q)  # the new command breaks it away
        ga = _events_call(y, e_d, f_p, brake, fmode, q)
    y1 = _rk4(y, h_total, e_s, e_d, f_p, brake, fmode, q)
    gb = _events_call(y1, e_d, f_p, brake, fmode, q)
    if _first_event(ga, gb)[0] < 0:
        return y1, fmode, gb
    y1, fmode = _advance_split(y, ga, y1, gb, h_total, e_s, e_d, f_p, brake, fmode, q)
    return y1, fmode, _events_call(y1, e_d, f_p, brake, fmode, q)


@njit(cache=True, inline="always", error_model="numpy", fastmath=FAST)
def _illinois(crossed, t, g, lo, glo, hi, ghi, side):
    """One Illinois (modified regula falsi) update of the root bracket ``[lo, hi]`` with
    the iterate ``t`` (event value ``g``, ``crossed``: the event lies before it).
    Returns ``(lo, glo, hi, ghi, side)``; ``side`` is the end moved last (+1 hi, -1 lo)."""
    if crossed:
        if side == 1:
            glo *= 0.5
        return lo, glo, t, g, 1
    if side == -1:
        ghi *= 0.5
    return t, g, hi, ghi, -1


@njit(cache=True, error_model="numpy", fastmath=FAST)
def _hermite_root(y0, y1, g0, g1, h, e_s, e_d, f_p, brake, fmode, q):
    """Fraction of the step ``h`` (from ``y0`` to ``y1``) just past the first fall of the
    friction event function to zero, located on the step's cubic Hermite interpolant.

    ``g0 > 0 >= g1`` are the event values at the step ends. Illinois iteration on the
    interpolant to ``_HERMITE_TOL`` of the step; returns the upper bracket end.
    """
    f0 = _deriv(y0, e_s, e_d, f_p, brake, fmode, q)[0]
    f1 = _deriv(y1, e_s, e_d, f_p, brake, fmode, q)[0]
    lo, glo, hi, ghi = 0.0, g0, 1.0, g1
    side = 0
    for _ in range(_ROOT_ITERATIONS):
        if hi - lo < _HERMITE_TOL or glo == ghi:
            break
        th = lo + glo / (glo - ghi) * (hi - lo)
        t2 = th * th
        t3 = t2 * th
        a0 = 2.0 * t3 - 3.0 * t2 + 1.0
        a1 = 1.0 - a0
        b0 = (t3 - 2.0 * t2 + th) * h
        b1 = (t3 - t2) * h
        ym = (a0 * y0[0] + a1 * y1[0] + b0 * f0[0] + b1 * f1[0], a0 * y0[1] + a1 * y1[1] + b0 * f0[1] + b1 * f1[1],
              a0 * y0[2] + a1 * y1[2] + b0 * f0[2] + b1 * f1[2], a0 * y0[3] + a1 * y1[3] + b0 * f0[3] + b1 * f1[3],
              a0 * y0[4] + a1 * y1[4] + b0 * f0[4] + b1 * f1[4], a0 * y0[5] + a1 * y1[5] + b0 * f0[5] + b1 * f1[5],
              a0 * y0[6] + a1 * y1[6] + b0 * f0[6] + b1 * f1[6], a0 * y0[7] + a1 * y1[7] + b0 * f0[7] + b1 * f1[7])
        gm = _events_call(ym, e_d, f_p, brake, fmode, q)[FRICTION_EVENT]
        lo, glo, hi, ghi, side = _illinois(_crossed(g0, gm, FRICTION_EVENT), th, gm, lo, glo, hi, ghi, side)
    return hi


@njit(cache=True, error_model="numpy", fastmath=FAST)
def _advance_split(y, ga, y1, gb, h_total, e_s, e_d, f_p, brake, fmode, q):
    """Advance ``y`` by ``h_total``, splitting the substep at each event it contains.

    ``ga``: events at ``y``; ``y1``, ``gb``: the trial step over the whole substep and its
    events (already computed by :func:`_advance`). Returns ``(y, friction_mode)``.
    """
    remaining = h_total
    splits = 0
    while True:
        first, theta = _first_event(ga, gb) if splits < _MAX_SPLITS else (-1, 2.0)
        if first < 0:
            return y1, fmode
        g0 = ga[first]
        if first == FRICTION_EVENT and g0 == 0.0:
            if fmode == pl.FRICTION_STICK:
                # stuck with the applied force exactly at the friction level (a landing on
                # the switch) and rising past it: it breaks away
                fa = pl.dancer_applied_force(y, e_d, f_p, brake, q)
                fmode = pl.FRICTION_SLIP_POS if fa > 0.0 else pl.FRICTION_SLIP_NEG
            else:
                # just broke away but the force falls back at once: it stays stuck
                fmode = pl.FRICTION_STICK
            splits += 1
            ga = _events_call(y, e_d, f_p, brake, fmode, q)
            y1 = _rk4(y, remaining, e_s, e_d, f_p, brake, fmode, q)
            gb = _events_call(y1, e_d, f_p, brake, fmode, q)
            continue
        # Illinois regula falsi on [0, remaining] for the earliest event function
        lo, glo = 0.0, g0
        hi, ghi, yhi = remaining, gb[first], y1
        tland = theta * remaining
        side = 0
        tol = (_ROOT_TOL_FRICTION if first == FRICTION_EVENT else _ROOT_TOL) * h_total
        if first == FRICTION_EVENT:
            # locate the stick/slip switch on the cubic Hermite interpolant of the trial
            # step (no RK4 re-integration per iterate); accept it if one RK4 step to just
            # past the root confirms the crossing, else fall back to the RK4 iteration
            th = _hermite_root(y, y1, ga[first], gb[first], remaining, e_s, e_d, f_p, brake, fmode, q)
            t_try = th * remaining
            y_try = _rk4(y, t_try, e_s, e_d, f_p, brake, fmode, q)
            g_try = _events_call(y_try, e_d, f_p, brake, fmode, q)[first]
            if _crossed(g0, g_try, first):
                hi, ghi, yhi = t_try, g_try, y_try
                if th < 1.0:
                    lo = max(0.0, t_try - _HERMITE_TOL * h_total)
                tland = hi
        for _ in range(_ROOT_ITERATIONS if hi > lo + tol else 0):
            ym = _rk4(y, tland, e_s, e_d, f_p, brake, fmode, q)
            gm = _events_call(ym, e_d, f_p, brake, fmode, q)[first]
            crossed = _crossed(g0, gm, first)
            if crossed:
                yhi = ym
            lo, glo, hi, ghi, side = _illinois(crossed, tland, gm, lo, glo, hi, ghi, side)
            if hi - lo < tol or glo == ghi:
                break
            tland = lo + glo / (glo - ghi) * (hi - lo)
        tland = max(hi, 1e-15 * h_total)  # end just past the kink: the event has happened
        if first == FRICTION_EVENT or lo <= 0.0:
            y = yhi if hi > 0.0 else _rk4(y, tland, e_s, e_d, f_p, brake, fmode, q)
        else:
            # integrate up to the kink on its near side (no RK4 stage sees the other side),
            # then cross it with a step of at most the root tolerance
            y = _rk4(_rk4(y, lo, e_s, e_d, f_p, brake, fmode, q), tland - lo, e_s, e_d, f_p, brake, fmode, q)
        remaining -= tland
        splits += 1
        if first == FRICTION_EVENT:
            # slip reached zero velocity, or a stuck dancer's force exceeded the level
            y = _stopped(y)
            fmode = _friction_mode_at_rest(y, e_d, f_p, brake, q)
        ga = _events_call(y, e_d, f_p, brake, fmode, q)
        if remaining < 1e-12 * h_total:
            return y, fmode
        y1 = _rk4(y, remaining, e_s, e_d, f_p, brake, fmode, q)
        gb = _events_call(y1, e_d, f_p, brake, fmode, q)


@njit(cache=True, error_model="numpy", fastmath=FAST)
def _affine_friction_split(y, yn, g0, g1, h, e_s, e_d, f_p, brake, fmode, q):
    """Advance ``y`` by ``h`` when the exact affine step ``y -> yn`` crosses a stick/slip
    switch (friction event ``g0 > 0 >= g1``) and nothing else (``brake``: 0 or 1).

    The switch is located on the step's cubic Hermite interpolant and landed on with one
    RK4 step; the rest of the step goes through :func:`_advance` in the new mode.
    Returns ``(y, friction_mode, ok)``; ``ok`` is False (nothing advanced) when the RK4
    landing does not confirm the crossing (the caller then takes the general path).
    """
    if g0 <= 0.0:
        return y, fmode, False
    th = _hermite_root(y, yn, g0, g1, h, e_s, e_d, f_p, brake, fmode, q)
    t_land = th * h
    y_land = _rk4(y, t_land, e_s, e_d, f_p, brake, fmode, q)
    if _crossed(g0, _events_call(y_land, e_d, f_p, brake, fmode, q)[FRICTION_EVENT], FRICTION_EVENT):
        y_land = _stopped(y_land)
        fmode = _friction_mode_at_rest(y_land, e_d, f_p, brake, q)
        remaining = h - t_land
        if remaining > 1e-12 * h:
            ga = _events_call(y_land, e_d, f_p, brake, fmode, q)
            y_land, fmode, _ = _advance(y_land, ga, remaining, e_s, e_d, f_p, brake, fmode, q)
        return y_land, fmode, True
    return y, fmode, False


@njit(cache=True, inline="always", error_model="numpy", fastmath=FAST)
def _free_applied_force(y, e_d, f_p, brake, q):
    """:func:`plant.dancer_applied_force` where both segments are taut and the dancer is
    clear of the stops and the probe (the affine region)."""
    r1, r2 = pl.stretch_rates(y, f_p, brake, q)
    return (e_d - q[pl.P_K1] * y[K_XK1] - q[pl.P_C1] * r1 - q[pl.P_K2] * y[K_XK2] - q[pl.P_C2] * r2
            - q[pl.P_BLD] * (y[K_PLD] / q[pl.P_MD]) - q[pl.P_WEIGHT])


@njit(cache=True, inline="always", error_model="numpy", fastmath=FAST)
def _both_taut(y, f_p, brake, q):
    """Both segments carry tension (their force laws positive): the affine region's fiber part."""
    r1, r2 = pl.stretch_rates(y, f_p, brake, q)
    return (pl.segment_force(y[K_XK1], r1, q[pl.P_K1], q[pl.P_C1]) > 0.0
            and pl.segment_force(y[K_XK2], r2, q[pl.P_K2], q[pl.P_C2]) > 0.0)


@njit(cache=True, inline="always", error_model="numpy", fastmath=FAST)
def _affine_row(c, base, y, u0, u1, u2, u3):
    return (c[base] * y[0] + c[base + 1] * y[1] + c[base + 2] * y[2] + c[base + 3] * y[3]
            + c[base + 4] * y[4] + c[base + 5] * y[5] + c[base + 6] * y[6] + c[base + 7] * y[7]
            + c[base + 8] * u0 + c[base + 9] * u1 + c[base + 10] * u2 + c[base + 11] * u3)


@njit(cache=True, inline="always", error_model="numpy", fastmath=FAST)
def _affine_step(c, table, y, u0, u1, u2, u3):
    """``Phi y + Gamma u`` with table ``table`` = 2 * brake + stuck (see :func:`affine_step_tables`)."""
    b = C_AFF + table * 8 * N_AFF_COLS
    return (_affine_row(c, b, y, u0, u1, u2, u3), _affine_row(c, b + N_AFF_COLS, y, u0, u1, u2, u3),
            _affine_row(c, b + 2 * N_AFF_COLS, y, u0, u1, u2, u3), _affine_row(c, b + 3 * N_AFF_COLS, y, u0, u1, u2, u3),
            _affine_row(c, b + 4 * N_AFF_COLS, y, u0, u1, u2, u3), _affine_row(c, b + 5 * N_AFF_COLS, y, u0, u1, u2, u3),
            _affine_row(c, b + 6 * N_AFF_COLS, y, u0, u1, u2, u3), _affine_row(c, b + 7 * N_AFF_COLS, y, u0, u1, u2, u3))


@njit(cache=True, error_model="numpy", fastmath=FAST)
def _affine_tables_valid(c, p):
    """The tables in ``c`` were built for this plant and this step length."""
    if not c[C_AFF_H] > 0.0 or c[C_NSUB] != 1.0 or c[C_AFF_H] != c[C_DT]:
        return False
    for i in range(N_AFF_PARAMS):
        if c[C_AFF_P + i] != p[i]:
            return False
    return True


@njit(cache=True, inline="always", error_model="numpy", fastmath=FAST)
def _quantize(v, lsb):
    if lsb > 0.0:
        return lsb * np.floor(v / lsb + 0.5)
    return v


@njit(cache=True, error_model="numpy", fastmath=FAST)
def step_closed_loop(x, p, c, flags, f_p, ff, noise, out):
    """Advance the closed loop ``len(f_p)`` control periods. See the module docstring.

    Parameters
    ----------
    x : (N_KSTATE,) float64, mutated. p : plant parameters. c : (N_CTRL,) controller
    configuration. flags : (N_FLAGS,) settings. f_p, ff, noise : (N,) per-step inputs
    [m/s], [m/s^2], [N]. out : (rows, N_OUT) decimated record (rows >= N / decim + 1).

    Returns
    -------
    (rows_written, diverged_step) : int, int (-1: no divergence).
    """
    n = f_p.shape[0]
    q = pl.params_tuple(p)
    dt = c[C_DT]
    nsub = max(1, int(c[C_NSUB]))
    decim = max(1, int(c[C_DECIM]))
    g1 = (c[C_L1 + ctl.G_KP], c[C_L1 + ctl.G_KI], c[C_L1 + ctl.G_KD], c[C_L1 + ctl.G_TF],
          c[C_L1 + ctl.G_UMIN], c[C_L1 + ctl.G_UMAX], c[C_L1 + ctl.G_TT])
    g2 = (c[C_L2 + ctl.G_KP], c[C_L2 + ctl.G_KI], c[C_L2 + ctl.G_KD], c[C_L2 + ctl.G_TF],
          c[C_L2 + ctl.G_UMIN], c[C_L2 + ctl.G_UMAX], c[C_L2 + ctl.G_TT])
    # measurement filters (biquads; the identity when a loop has none)
    fb1 = (c[C_L1 + ctl.G_FB0], c[C_L1 + ctl.G_FB1], c[C_L1 + ctl.G_FB2], c[C_L1 + ctl.G_FA1], c[C_L1 + ctl.G_FA2])
    fb2 = (c[C_L2 + ctl.G_FB0], c[C_L2 + ctl.G_FB1], c[C_L2 + ctl.G_FB2], c[C_L2 + ctl.G_FA1], c[C_L2 + ctl.G_FA2])
    # the notches after them (the identity when a loop has none)
    nb1 = (c[C_L1 + ctl.G_NB0], c[C_L1 + ctl.G_NB1], c[C_L1 + ctl.G_NB2], c[C_L1 + ctl.G_NA1], c[C_L1 + ctl.G_NA2])
    nb2 = (c[C_L2 + ctl.G_NB0], c[C_L2 + ctl.G_NB1], c[C_L2 + ctl.G_NB2], c[C_L2 + ctl.G_NA1], c[C_L2 + ctl.G_NA2])
    gain1, ff_torque = c[C_GAIN1], c[C_FF_TORQUE]
    daq_lsb, daq_range, enc_lsb = c[C_DAQ_LSB], c[C_DAQ_RANGE], c[C_ENC_LSB]
    t_limit, ws_limit, x_limit = c[C_T_LIMIT], c[C_WS_LIMIT], c[C_X_LIMIT]
    loop1 = flags[F_LOOP1] >= 0.5
    loop2 = flags[F_LOOP2] >= 0.5
    brake = 1.0 if flags[F_BRAKE] >= 0.5 else 0.0
    ff_on = flags[F_FF] >= 0.5
    t_set, x_set = flags[F_TSET], flags[F_XSET]
    bias_s, bias_d = flags[F_BIAS_S], flags[F_BIAS_D]
    fc = q[pl.P_FC]
    fs_static = q[pl.P_FS]
    tcs, wcs = q[pl.P_TCS], q[pl.P_WCS]
    # the guide wheel and segment 3 (exact per period, inputs held: F_end, T2)
    gw_on = c[C_GW_ON] > 0.5
    gp00, gp01, gp10, gp11 = c[C_GW], c[C_GW + 1], c[C_GW + 2], c[C_GW + 3]
    gg00, gg01, gg10, gg11 = c[C_GW + 4], c[C_GW + 5], c[C_GW + 6], c[C_GW + 7]
    k3, c3, w3 = q[pl.P_K3], q[pl.P_C3], q[pl.P_W3]
    v_g, x3 = x[K_VG], x[K_XK3]
    t_coil = 0.0
    probe_on = q[pl.P_KPROBE] + q[pl.P_FPROBE] > 0.0
    # exact affine step: both segments taut, dancer strictly inside its free travel (no
    # stop, no probe contact), one plant step per period, friction mode known; the
    # braked spool (momentum held at zero) has tables of its own
    affine = _affine_tables_valid(c, p)
    braked_tables = 2 if brake > 0.0 else 0
    x_lo = max(q[pl.P_XMIN], q[pl.P_XPROBE]) if probe_on else q[pl.P_XMIN]
    x_hi = q[pl.P_XMAX]
    ga_stale = True
    y = (x[0], x[1], x[2], x[3], x[4], x[5], x[6], x[7])
    fmode = int(x[K_FMODE])
    i1, d1, yp1, init1 = x[K_PID1 + ctl.PS_I], x[K_PID1 + ctl.PS_D], x[K_PID1 + ctl.PS_YPREV], x[K_PID1 + ctl.PS_INIT]
    i2, d2, yp2, init2 = x[K_PID2 + ctl.PS_I], x[K_PID2 + ctl.PS_D], x[K_PID2 + ctl.PS_YPREV], x[K_PID2 + ctl.PS_INIT]
    s11, s12 = x[K_PID1 + ctl.PS_F1], x[K_PID1 + ctl.PS_F2]
    s21, s22 = x[K_PID2 + ctl.PS_F1], x[K_PID2 + ctl.PS_F2]
    n11, n12 = x[K_PID1 + ctl.PS_N1], x[K_PID1 + ctl.PS_N2]
    n21, n22 = x[K_PID2 + ctl.PS_N1], x[K_PID2 + ctl.PS_N2]
    e_s, e_d, t_meas, f_fric = x[K_ES], x[K_ED], x[K_TMEAS], x[K_FFRIC]
    rows = 0
    diverged = -1
    step = int(x[K_STEP])
    phase = step % decim  # steps since the last record row (no division in the loop)
    for k in range(n):
        f_end = f_p[k]  # the product spool's surface speed along the fiber
        fpk = v_g if gw_on else f_end  # segment 2's far end: the guide wheel's rim
        if brake > 0.0:
            y = (0.0, y[1], y[2], y[3], y[4], y[5], y[6], y[7])  # the ideal brake holds the spool
        if fc > 0.0 and fmode == pl.FRICTION_KARNOPP:
            if y[K_PLD] == 0.0:
                fmode = _friction_mode_at_rest(y, e_d, fpk, brake, q)
            else:
                fmode = pl.FRICTION_SLIP_POS if y[K_PLD] > 0.0 else pl.FRICTION_SLIP_NEG
        # sensors at the sampling instant
        t1_true, t_true = pl.segment_tensions(y, fpk, brake, q)
        if gw_on:
            t_coil = k3 * x3 + c3 * (f_end - v_g)
            if t_coil < 0.0:
                t_coil = 0.0
            t_read = (1.0 - w3) * t_true + w3 * t_coil
        else:
            t_coil = t_true
            t_read = t_true
        t_meas = _quantize(t_read + noise[k], daq_lsb)
        if daq_range > 0.0:
            t_meas = min(max(t_meas, -daq_range), daq_range)
        x_meas = _quantize(y[K_XD], enc_lsb)
        # loop 1: dancer position -> supply torque (+ bias + feedforward)
        off1 = bias_s + (ff_torque * ff[k] if ff_on else 0.0)
        if loop1:
            if init1 < 0.5:
                yp1, init1 = x_meas, 1.0
                s11, s12 = ctl.biquad_rest(fb1[0], fb1[1], fb1[2], fb1[3], fb1[4], x_meas)
                n11, n12 = ctl.biquad_rest(nb1[0], nb1[1], nb1[2], nb1[3], nb1[4], x_meas)
            x_filt, s11, s12 = ctl.biquad_step(fb1[0], fb1[1], fb1[2], fb1[3], fb1[4], s11, s12, x_meas)
            x_filt, n11, n12 = ctl.biquad_step(nb1[0], nb1[1], nb1[2], nb1[3], nb1[4], n11, n12, x_filt)
            e_s, i1, d1, yp1 = ctl.pid_step(g1[0], g1[1], g1[2], g1[3], g1[4], g1[5], g1[6],
                                            i1, d1, yp1, x_set, x_filt, off1, dt)
        else:
            i1, d1, yp1, init1, s11, s12, n11, n12 = 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
            e_s = min(max(bias_s, g1[4]), g1[5])
        # loop 2: load-cell tension -> dancer force, on top of Gain 1 * T_set (+ bias)
        if loop2:
            if init2 < 0.5:
                yp2, init2 = t_meas, 1.0
                s21, s22 = ctl.biquad_rest(fb2[0], fb2[1], fb2[2], fb2[3], fb2[4], t_meas)
                n21, n22 = ctl.biquad_rest(nb2[0], nb2[1], nb2[2], nb2[3], nb2[4], t_meas)
            t_filt, s21, s22 = ctl.biquad_step(fb2[0], fb2[1], fb2[2], fb2[3], fb2[4], s21, s22, t_meas)
            t_filt, n21, n22 = ctl.biquad_step(nb2[0], nb2[1], nb2[2], nb2[3], nb2[4], n21, n22, t_filt)
            e_d, i2, d2, yp2 = ctl.pid_step(g2[0], g2[1], g2[2], g2[3], g2[4], g2[5], g2[6],
                                            i2, d2, yp2, t_set, t_filt, bias_d + gain1 * t_set, dt)
        else:
            i2, d2, yp2, init2, s21, s22, n21, n22 = 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
            e_d = min(max(bias_d, g2[4]), g2[5])
        if fmode == pl.FRICTION_STICK:
            f_app = pl.dancer_applied_force(y, e_d, fpk, brake, q)
            if abs(f_app) > fs_static:  # the new command breaks it away
                fmode = pl.FRICTION_SLIP_POS if f_app > 0.0 else pl.FRICTION_SLIP_NEG
        if phase == 0:
            f_fric = _friction_force(y, e_d, fpk, brake, fmode, q)
            out[rows, O_T] = step * dt
            out[rows, O_TMEAS] = t_meas
            out[rows, O_TTRUE] = t_true
            out[rows, O_T1] = t1_true
            out[rows, O_XD] = y[K_XD]
            out[rows, O_VD] = y[K_PLD] / q[pl.P_MD]
            out[rows, O_WS] = y[K_PRS] / q[pl.P_JS]
            out[rows, O_ES] = e_s
            out[rows, O_ED] = e_d
            out[rows, O_FFRIC] = f_fric
            out[rows, O_FP] = f_end
            out[rows, O_TCOIL] = t_coil
            rows += 1
        phase += 1
        if phase == decim:
            phase = 0
        # plant over one control period; the stiff stop/probe contact (about 300 rad/s)
        # gets CONTACT_SUBSTEPS times finer steps while it is, or may become, engaged
        x_next = y[K_XD] + y[K_PLD] / q[pl.P_MD] * dt
        if (max(y[K_XD], x_next) > q[pl.P_XMAX] or min(y[K_XD], x_next) < q[pl.P_XMIN]
                or (probe_on and min(y[K_XD], x_next) < q[pl.P_XPROBE])):
            m = nsub * CONTACT_SUBSTEPS
        else:
            m = nsub
        done = False
        # the supply spool's coulomb torque is a constant input where the spool turns
        # beyond its band (winding), folded into E_s; inside the band: the general path
        es_aff = e_s
        supply_ok = True
        if tcs > 0.0 and brake <= 0.0:
            w0 = y[K_PRS] / q[pl.P_JS]
            if w0 >= wcs:
                es_aff = e_s - tcs
            elif w0 <= -wcs:
                es_aff = e_s + tcs
            else:
                supply_ok = False
        if (supply_ok and affine and m == 1 and y[K_XD] > x_lo and y[K_XD] < x_hi and _both_taut(y, fpk, brake, q)
                and (fc <= 0.0 or fmode != pl.FRICTION_KARNOPP)):
            stuck = fc > 0.0 and fmode == pl.FRICTION_STICK
            u3 = -q[pl.P_WEIGHT] - (fmode * fc if (fc > 0.0 and not stuck) else 0.0)
            yn = _affine_step(c, braked_tables + (1 if stuck else 0), y, es_aff, e_d, fpk, u3)
            done = yn[K_XD] > x_lo and yn[K_XD] < x_hi and _both_taut(yn, fpk, brake, q)
            if done and es_aff != e_s:  # still beyond the band, the same way
                w1 = yn[K_PRS] / q[pl.P_JS]
                done = (w1 >= wcs) if es_aff < e_s else (w1 <= -wcs)
            if done and fc > 0.0:  # no stick/slip switch inside the step
                g_end = fs_static - abs(_free_applied_force(yn, e_d, fpk, brake, q)) if stuck else fmode * yn[K_PLD]
                if g_end <= 0.0:
                    # a stick/slip switch inside an otherwise linear step: locate it on the
                    # exact step (no trial RK4), then RK4 with events for the rest
                    g_start = fs_static - abs(_free_applied_force(y, e_d, fpk, brake, q)) if stuck else fmode * y[K_PLD]
                    yn, fmode, done = _affine_friction_split(y, yn, g_start, g_end, dt, e_s, e_d, fpk,
                                                             brake, fmode, q)
            if done:
                y = yn
                ga_stale = True
        if not done:
            hm = dt / m
            if ga_stale or fmode == pl.FRICTION_STICK or brake > 0.0:
                ga = _events_call(y, e_d, fpk, brake, fmode, q)  # the stick margin depends on the new command
            for _ in range(m):
                y, fmode, ga = _advance(y, ga, hm, e_s, e_d, fpk, brake, fmode, q)
            y_flushed = _flush_tiny(y)
            ga_stale = y_flushed[0] != y[0] or y_flushed[1] != y[1] or y_flushed[2] != y[2]
            y = y_flushed
        step += 1
        if gw_on:  # the guide wheel and segment 3 over the same period (T2 held at its start value)
            v_g, x3 = (gp00 * v_g + gp01 * x3 + gg00 * f_end + gg01 * t_true,
                       gp10 * v_g + gp11 * x3 + gg10 * f_end + gg11 * t_true)
        # divergence detection
        bad = not np.isfinite(y[0] + y[1] + y[2] + y[3] + y[4] + y[5] + y[6] + y[7])  # NaN/inf propagate
        if not bad:
            t1_end, t2_end = pl.segment_tensions(y, fpk, brake, q)
            if (t1_end > t_limit or t2_end > t_limit or (gw_on and abs(k3 * x3) > t_limit)
                    or abs(y[K_PRS] / q[pl.P_JS]) > ws_limit
                    or y[K_XD] < q[pl.P_XMIN] - x_limit or y[K_XD] > q[pl.P_XMAX] + x_limit):
                bad = True
        if bad:
            diverged = k
            break
    for i in range(N_INTEGRATED):
        x[i] = y[i]
    x[K_FMODE] = fmode
    x[K_PID1 + ctl.PS_I], x[K_PID1 + ctl.PS_D], x[K_PID1 + ctl.PS_YPREV], x[K_PID1 + ctl.PS_INIT] = i1, d1, yp1, init1
    x[K_PID2 + ctl.PS_I], x[K_PID2 + ctl.PS_D], x[K_PID2 + ctl.PS_YPREV], x[K_PID2 + ctl.PS_INIT] = i2, d2, yp2, init2
    x[K_PID1 + ctl.PS_F1], x[K_PID1 + ctl.PS_F2], x[K_PID2 + ctl.PS_F1], x[K_PID2 + ctl.PS_F2] = s11, s12, s21, s22
    x[K_PID1 + ctl.PS_N1], x[K_PID1 + ctl.PS_N2], x[K_PID2 + ctl.PS_N1], x[K_PID2 + ctl.PS_N2] = n11, n12, n21, n22
    x[K_ES], x[K_ED], x[K_TMEAS], x[K_FFRIC] = e_s, e_d, t_meas, f_fric
    x[K_VG], x[K_XK3] = v_g, x3
    x[K_STEP] = step
    return rows, diverged


# --- building the arrays (plain Python) -----------------------------------------------------


def controller_array(cfg: "ctl.ControllerConfig", params: "pl.PlantParams", *, substeps: int | None = None,
                     daq_lsb_N: float = 0.0, daq_range_N: float = 0.0, encoder_lsb_m: float = 0.0,
                     tension_limit_N: float = 1.0, spool_speed_limit_radps: float = 500.0,
                     overtravel_limit_m: float = 5e-3, decimation: int = 2) -> np.ndarray:
    """The ``c`` array for :func:`step_closed_loop` from validated configuration objects.

    ``substeps`` defaults to the smallest count with an RK4 step of at most 1 ms (the
    fastest plant pole is about 100 1/s; 1 ms steps agree with 1/8 ms steps to 1e-9 g
    without friction).
    """
    if substeps is None:
        substeps = max(1, int(np.ceil(cfg.dt / 1e-3 - 1e-9)))
    c = np.zeros(N_CTRL)
    c[C_L1:C_L1 + ctl.N_GAINS] = cfg.loop1.to_array(cfg.dt)
    c[C_L2:C_L2 + ctl.N_GAINS] = cfg.loop2.to_array(cfg.dt)
    c[C_GAIN1] = cfg.gain1
    c[C_FF_TORQUE] = cfg.feedforward.gain * ctl.feedforward_torque_per_accel(params.J_s, params.r_s, params.J_d, params.r_d)
    c[C_DT] = cfg.dt
    c[C_NSUB] = substeps
    c[C_DAQ_LSB] = daq_lsb_N
    c[C_DAQ_RANGE] = daq_range_N
    c[C_ENC_LSB] = encoder_lsb_m
    c[C_T_LIMIT] = tension_limit_N
    c[C_WS_LIMIT] = spool_speed_limit_radps
    c[C_X_LIMIT] = overtravel_limit_m
    c[C_DECIM] = decimation
    if substeps == 1:
        c[C_AFF_H] = cfg.dt
        c[C_AFF_P:C_AFF_P + N_AFF_PARAMS] = params.to_array()[:N_AFF_PARAMS]
        key = (cfg.dt, *c[C_AFF_P:C_AFF_P + N_AFF_PARAMS])
        if key not in _TABLE_CACHE:  # a gain grid shares one plant: one expm for all points
            if len(_TABLE_CACHE) > 256:
                _TABLE_CACHE.clear()
            _TABLE_CACHE[key] = affine_step_tables(params, cfg.dt).ravel()
        c[C_AFF:C_GW_ON] = _TABLE_CACHE[key]
    if params.guide_wheel_dynamic:
        c[C_GW_ON] = 1.0
        c[C_GW:C_GW + 8] = guide_wheel_tables(params, cfg.dt).ravel()
    return c


def guide_wheel_tables(params: "pl.PlantParams", h: float) -> np.ndarray:
    """Exact step of the guide wheel and segment 3 over ``h`` [s]: ``(2, 2, 2)`` = ``[Phi, Gamma]``.

    State ``z = [v_g, X_k3]`` (the wheel's rim speed [m/s], positive with the fiber, and
    segment 3's stretch [m]), inputs held ``u = [F_end, T2]`` (the product spool's surface
    speed [m/s], segment 2's tension [N]); with ``m_g = J_g / r_g^2`` and ``b_g = B_g / r_g^2``::

        m_g dv_g/dt = T3 - T2 - b_g v_g,    T3 = k3 X_k3 + c3 (F_end - v_g)
        dX_k3/dt    = F_end - v_g

    Segment 3 is stiff against the 6 g it carries (never slack while winding), so it is
    linear here; the kernel clips the reported ``T3`` at zero.
    """
    from scipy.linalg import expm

    m = params.guide_wheel_inertia / params.guide_wheel_radius ** 2
    b = params.guide_wheel_drag_Nms / params.guide_wheel_radius ** 2
    a = np.array([[-(params.c3 + b) / m, params.k3 / m], [-1.0, 0.0]])
    bu = np.array([[params.c3 / m, -1.0 / m], [1.0, 0.0]])
    big = np.zeros((4, 4))
    big[:2, :2] = a
    big[:2, 2:] = bu
    e = expm(big * h)
    return np.stack([e[:2, :2], e[:2, 2:]])


_TABLE_CACHE: dict[tuple, np.ndarray] = {}


def affine_step_tables(params: "pl.PlantParams", h: float) -> np.ndarray:
    """Exact step of the plant where it is affine, for held inputs: ``(2, 2, 8, 12)``.

    Where both fiber segments are taut, the dancer is in its free travel and the friction
    mode does not change, the integrated state ``y = [plant x (6), fiber paid out, fiber
    wound on]`` obeys ``y' = A y + B u`` with ``u = [E_s, E_d, F_p, F_const]`` (``F_const``:
    the constant dancer force, ``-W - s F_c`` while slipping in direction ``s``). Table
    ``[brake, mode]`` is ``[Phi | Gamma]`` with ``Phi = expm(A h)``, ``Gamma = int_0^h expm(A t) dt B``
    (mode 0: free or slipping; mode 1: stuck, the dancer-arm momentum held at zero;
    brake 1: the spool held, its momentum and speed zero and ``E_s`` without effect, as
    :func:`plant.plant_derivatives` has it). Flattened, table ``2 * brake + mode`` is at
    ``C_AFF + (2 * brake + mode) * 96`` in the controller array.
    """
    from scipy.linalg import expm

    a6, b6, _, _ = pl.linear_matrices(params, with_position=True)
    tables = np.zeros((2, 2, 8, N_AFF_COLS))
    for brake in (0, 1):
        for mode in (0, 1):
            a = np.zeros((8, 8))
            a[:6, :6] = a6
            a[K_LPAID, K_PRS] = params.r_s / params.J_s
            b = np.zeros((8, 4))
            b[:6, :3] = b6
            b[K_PLD, 3] = 1.0
            b[K_LWOUND, 2] = 1.0
            for held, is_held in ((K_PLD, mode == 1), (K_PRS, brake == 1)):
                if is_held:
                    a[:, held] = 0.0
                    a[held, :] = 0.0
                    b[held, :] = 0.0
            m = np.zeros((12, 12))
            m[:8, :8] = a
            m[:8, 8:] = b
            tables[brake, mode] = expm(m * h)[:8, :]
    return tables


def settings_array(*, loop1: bool = True, loop2: bool = True, brake: bool = False, supply_bias_Nm: float = 0.0,
                   dancer_bias_N: float = 0.0, tension_set_N: float = 0.0, feedforward: bool = False,
                   dancer_set_m: float = 0.0) -> np.ndarray:
    """The ``flags`` array for :func:`step_closed_loop` (change it between blocks)."""
    f = np.zeros(N_FLAGS)
    f[F_LOOP1], f[F_LOOP2], f[F_BRAKE] = float(loop1), float(loop2), float(brake)
    f[F_BIAS_S], f[F_BIAS_D], f[F_TSET] = supply_bias_Nm, dancer_bias_N, tension_set_N
    f[F_FF], f[F_XSET] = float(feedforward), dancer_set_m
    return f


def initial_state(params: "pl.PlantParams", tension_N: float, fiber_speed: float = 0.0,
                  gain1: float = 2.0) -> np.ndarray:
    """Kernel state at steady winding: plant at :func:`plant.steady_state`, loops primed.

    The integrators hold the steady commands (loop 1: the supply holding torque; loop 2:
    the steady dancer force minus ``gain1 * tension_N``), so a run with zero biases starts
    without a kick.
    """
    xs, e_s, e_d = pl.steady_state(params, tension_N, fiber_speed)
    x = np.zeros(N_KSTATE)
    x[:pl.N_STATES] = xs
    x[K_PID1 + ctl.PS_I] = e_s
    x[K_PID2 + ctl.PS_I] = e_d - gain1 * tension_N
    x[K_ES] = e_s
    x[K_ED] = e_d
    x[K_VG] = fiber_speed
    x[K_XK3] = (tension_N + params.guide_wheel_drag_Nms * fiber_speed / params.guide_wheel_radius ** 2) / params.k3
    return x


def output_buffer(n_steps: int, decimation: int) -> np.ndarray:
    """An output array large enough for ``n_steps`` steps at ``decimation``."""
    return np.zeros((n_steps // max(1, decimation) + 1, N_OUT))

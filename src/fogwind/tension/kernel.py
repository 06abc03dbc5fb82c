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
       decimation.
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

Integration: classic RK4 with ``c[C_NSUB]`` substeps per control period, commands and
``F_p`` held (zero-order hold). Steps are split at events so no kink is stepped over:
a fiber segment going slack or taut, end-stop and spring-probe contact, and the
coulomb-friction stick/slip switches (explicit modes: a stuck dancer has exactly zero
velocity; it breaks away when the applied force exceeds the friction level and sticks
when its velocity reaches zero with the applied force within it). The event instant
is found by regula falsi on the RK4 interpolant of the event function.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from fogwind.tension import control as ctl
from fogwind.tension import plant as pl

# --- kernel state layout -------------------------------------------------------------
K_PRS, K_PRD, K_PLD, K_XK1, K_XK2, K_XD = range(6)  # plant states (plant.S_*)
K_LPAID = 6  # fiber paid out by the supply spool since start [m]
K_LWOUND = 7  # fiber wound onto the product spool since start [m]
N_INTEGRATED = 8
K_FMODE = 8  # friction mode (plant.FRICTION_*), 0 = not yet initialised
K_PID1 = 9  # loop-1 PID state (control.PS_* block, 4)
K_PID2 = 13  # loop-2 PID state (4)
K_ES = 17  # supply torque applied in the last step [N m]
K_ED = 18  # dancer force applied in the last step [N]
K_STEP = 19  # global step counter (float)
K_TMEAS = 20  # last measured tension [N]
K_FFRIC = 21  # last coulomb friction force on the dancer [N], positive up
N_KSTATE = 22

# --- controller configuration layout ----------------------------------------------------
C_L1 = 0  # loop-1 gains (control.G_* block, 7)
C_L2 = 7  # loop-2 gains (7)
C_GAIN1 = 14  # open-loop dancer force per set tension
C_FF_TORQUE = 15  # feedforward supply torque per fiber acceleration [N m s^2/m] (gain included)
C_DT = 16  # control period [s]
C_NSUB = 17  # RK4 substeps per control period
C_DAQ_LSB = 18  # load-cell quantization step [N] (0: none)
C_DAQ_RANGE = 19  # load-cell full scale, measurement clipped to +-range [N] (0: none)
C_ENC_LSB = 20  # dancer encoder quantization step [m] (0: none)
C_T_LIMIT = 21  # divergence: tension above this [N]
C_WS_LIMIT = 22  # divergence: supply spool faster than this [rad/s]
C_X_LIMIT = 23  # divergence: dancer beyond its end stops by more than this [m]
C_DECIM = 24  # output decimation: one row every this many steps
N_CTRL = 25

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
O_T, O_TMEAS, O_TTRUE, O_T1, O_XD, O_VD, O_WS, O_ES, O_ED, O_FFRIC, O_FP = range(11)
N_OUT = 11
OUT_NAMES = ("t", "tension_meas_N", "tension_N", "tension1_N", "dancer_pos_m", "dancer_vel_mps",
             "spool_speed_radps", "supply_torque_Nm", "dancer_force_N", "friction_N", "fiber_speed_mps")

N_EVENTS = 6  # slack 1, slack 2, upper stop, lower stop, spring probe, stick/slip
_MAX_SPLITS = 6  # per substep; beyond that the rest of the substep is stepped over


@njit(cache=True, inline="always")
def _deriv(y, e_s, e_d, f_p, brake, fmode, q):
    """Derivative of the integrated tuple ``y`` (8,) and the friction force."""
    d = pl.plant_derivatives(y, e_s, e_d, f_p, brake, fmode, q)
    paid = 0.0 if brake >= 0.5 else q[pl.P_RS] * y[K_PRS] / q[pl.P_JS]
    return (d[0], d[1], d[2], d[3], d[4], d[5], paid, f_p), d[6]


@njit(cache=True, inline="always")
def _axpy(y, a, k):
    return (y[0] + a * k[0], y[1] + a * k[1], y[2] + a * k[2], y[3] + a * k[3],
            y[4] + a * k[4], y[5] + a * k[5], y[6] + a * k[6], y[7] + a * k[7])


@njit(cache=True)
def _rk4(y, h, e_s, e_d, f_p, brake, fmode, q):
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


@njit(cache=True, inline="always")
def _events(y, e_d, fmode, q):
    """Event functions: a sign change inside a step marks a kink to land on."""
    if q[pl.P_FC] <= 0.0:
        g5 = 1.0
    elif fmode == pl.FRICTION_STICK:
        g5 = q[pl.P_FC] - abs(pl.dancer_applied_force(y, e_d, q))
    else:
        g5 = fmode * y[K_PLD]  # slip: velocity in the slip direction
    return (y[K_XK1], y[K_XK2], y[K_XD] - q[pl.P_XMIN], y[K_XD] - q[pl.P_XMAX],
            y[K_XD] - q[pl.P_XPROBE], g5)


@njit(cache=True, inline="always")
def _crossed(ga, gb, i):
    if i == 5:  # friction: only a fall to zero (slip velocity, stick margin) counts
        return (ga > 0.0 and gb <= 0.0) or (ga == 0.0 and gb < 0.0)
    return (ga > 0.0 and gb <= 0.0) or (ga < 0.0 and gb >= 0.0)


@njit(cache=True, inline="always")
def _friction_mode_at_rest(y, e_d, q):
    """Stick if the applied force is within the friction level, else slip its way."""
    fa = pl.dancer_applied_force(y, e_d, q)
    if abs(fa) <= q[pl.P_FC]:
        return pl.FRICTION_STICK
    return pl.FRICTION_SLIP_POS if fa > 0.0 else pl.FRICTION_SLIP_NEG


@njit(cache=True, inline="always")
def _stopped(y):
    return (y[0], y[1], 0.0, y[3], y[4], y[5], y[6], y[7])


@njit(cache=True)
def _advance(y, h_total, e_s, e_d, f_p, brake, fmode, q):
    """Advance ``y`` by ``h_total`` with event splitting; returns ``(y, friction_mode)``."""
    remaining = h_total
    splits = 0
    if fmode == pl.FRICTION_STICK and abs(pl.dancer_applied_force(y, e_d, q)) > q[pl.P_FC]:
        fmode = _friction_mode_at_rest(y, e_d, q)  # the new command breaks it away
    ga = _events(y, e_d, fmode, q)
    while remaining > 0.0:
        y1 = _rk4(y, remaining, e_s, e_d, f_p, brake, fmode, q)
        gb = _events(y1, e_d, fmode, q)
        first = -1
        theta = 2.0
        if splits < _MAX_SPLITS:
            for i in range(N_EVENTS):
                if _crossed(ga[i], gb[i], i):
                    th = ga[i] / (ga[i] - gb[i])
                    if th < theta:
                        theta = th
                        first = i
        if first < 0:
            return y1, fmode
        g0 = ga[first]
        if first == 5 and g0 == 0.0:
            # just broke away but the force falls back at once: it stays stuck
            fmode = pl.FRICTION_STICK
            splits += 1
            ga = _events(y, e_d, fmode, q)
            continue
        # regula falsi on [0, remaining] for the earliest event function
        lo, glo = 0.0, g0
        hi, ghi = remaining, gb[first]
        tland = theta * remaining
        for _ in range(3):
            gm = _events(_rk4(y, tland, e_s, e_d, f_p, brake, fmode, q), e_d, fmode, q)[first]
            if _crossed(g0, gm, first):
                hi, ghi = tland, gm
            else:
                lo, glo = tland, gm
            if hi - lo < 1e-12 * h_total or glo == ghi:
                break
            tland = lo + glo / (glo - ghi) * (hi - lo)
        tland = max(hi, 1e-15 * h_total)  # land just past the kink: the event has happened
        y = _rk4(y, tland, e_s, e_d, f_p, brake, fmode, q)
        remaining -= tland
        splits += 1
        if first == 5:
            # slip reached zero velocity, or a stuck dancer's force exceeded the level
            y = _stopped(y)
            fmode = _friction_mode_at_rest(y, e_d, q)
        ga = _events(y, e_d, fmode, q)
        if remaining < 1e-12 * h_total:
            break
    return y, fmode


@njit(cache=True, inline="always")
def _quantize(v, lsb):
    if lsb > 0.0:
        return lsb * np.floor(v / lsb + 0.5)
    return v


@njit(cache=True)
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
    h = dt / nsub
    decim = max(1, int(c[C_DECIM]))
    g1 = (c[C_L1 + ctl.G_KP], c[C_L1 + ctl.G_KI], c[C_L1 + ctl.G_KD], c[C_L1 + ctl.G_TF],
          c[C_L1 + ctl.G_UMIN], c[C_L1 + ctl.G_UMAX], c[C_L1 + ctl.G_TT])
    g2 = (c[C_L2 + ctl.G_KP], c[C_L2 + ctl.G_KI], c[C_L2 + ctl.G_KD], c[C_L2 + ctl.G_TF],
          c[C_L2 + ctl.G_UMIN], c[C_L2 + ctl.G_UMAX], c[C_L2 + ctl.G_TT])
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
    y = (x[0], x[1], x[2], x[3], x[4], x[5], x[6], x[7])
    fmode = int(x[K_FMODE])
    i1, d1, yp1, init1 = x[K_PID1 + ctl.PS_I], x[K_PID1 + ctl.PS_D], x[K_PID1 + ctl.PS_YPREV], x[K_PID1 + ctl.PS_INIT]
    i2, d2, yp2, init2 = x[K_PID2 + ctl.PS_I], x[K_PID2 + ctl.PS_D], x[K_PID2 + ctl.PS_YPREV], x[K_PID2 + ctl.PS_INIT]
    e_s, e_d, t_meas, f_fric = x[K_ES], x[K_ED], x[K_TMEAS], x[K_FFRIC]
    rows = 0
    diverged = -1
    step = int(x[K_STEP])
    for k in range(n):
        if brake > 0.0:
            y = (0.0, y[1], y[2], y[3], y[4], y[5], y[6], y[7])  # the ideal brake holds the spool
        if fc > 0.0 and fmode == pl.FRICTION_KARNOPP:
            if y[K_PLD] == 0.0:
                fmode = _friction_mode_at_rest(y, e_d, q)
            else:
                fmode = pl.FRICTION_SLIP_POS if y[K_PLD] > 0.0 else pl.FRICTION_SLIP_NEG
        # sensors at the sampling instant
        t_true = pl.segment_tension(y[K_XK2], q[pl.P_K2])
        t_meas = _quantize(t_true + noise[k], daq_lsb)
        if daq_range > 0.0:
            t_meas = min(max(t_meas, -daq_range), daq_range)
        x_meas = _quantize(y[K_XD], enc_lsb)
        # loop 1: dancer position -> supply torque (+ bias + feedforward)
        off1 = bias_s + (ff_torque * ff[k] if ff_on else 0.0)
        if loop1:
            if init1 < 0.5:
                yp1, init1 = x_meas, 1.0
            e_s, i1, d1, yp1 = ctl.pid_step(g1[0], g1[1], g1[2], g1[3], g1[4], g1[5], g1[6],
                                            i1, d1, yp1, x_set, x_meas, off1, dt)
        else:
            i1, d1, yp1, init1 = 0.0, 0.0, 0.0, 0.0
            e_s = min(max(bias_s, g1[4]), g1[5])
        # loop 2: load-cell tension -> dancer force, on top of Gain 1 * T_set (+ bias)
        if loop2:
            if init2 < 0.5:
                yp2, init2 = t_meas, 1.0
            e_d, i2, d2, yp2 = ctl.pid_step(g2[0], g2[1], g2[2], g2[3], g2[4], g2[5], g2[6],
                                            i2, d2, yp2, t_set, t_meas, bias_d + gain1 * t_set, dt)
        else:
            i2, d2, yp2, init2 = 0.0, 0.0, 0.0, 0.0
            e_d = min(max(bias_d, g2[4]), g2[5])
        if step % decim == 0:
            f_fric = _deriv(y, e_s, e_d, f_p[k], brake, fmode, q)[1]
            out[rows, O_T] = step * dt
            out[rows, O_TMEAS] = t_meas
            out[rows, O_TTRUE] = t_true
            out[rows, O_T1] = pl.segment_tension(y[K_XK1], q[pl.P_K1])
            out[rows, O_XD] = y[K_XD]
            out[rows, O_VD] = y[K_PLD] / q[pl.P_MD]
            out[rows, O_WS] = y[K_PRS] / q[pl.P_JS]
            out[rows, O_ES] = e_s
            out[rows, O_ED] = e_d
            out[rows, O_FFRIC] = f_fric
            out[rows, O_FP] = f_p[k]
            rows += 1
        # plant over one control period
        for _ in range(nsub):
            y, fmode = _advance(y, h, e_s, e_d, f_p[k], brake, fmode, q)
        step += 1
        # divergence detection
        bad = False
        for i in range(N_INTEGRATED):
            if not np.isfinite(y[i]):
                bad = True
        if not bad:
            if (pl.segment_tension(y[K_XK1], q[pl.P_K1]) > t_limit
                    or pl.segment_tension(y[K_XK2], q[pl.P_K2]) > t_limit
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
    x[K_ES], x[K_ED], x[K_TMEAS], x[K_FFRIC] = e_s, e_d, t_meas, f_fric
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
    c[C_L1:C_L1 + ctl.N_GAINS] = cfg.loop1.to_array()
    c[C_L2:C_L2 + ctl.N_GAINS] = cfg.loop2.to_array()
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
    return c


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
    return x


def output_buffer(n_steps: int, decimation: int) -> np.ndarray:
    """An output array large enough for ``n_steps`` steps at ``decimation``."""
    return np.zeros((n_steps // max(1, decimation) + 1, N_OUT))

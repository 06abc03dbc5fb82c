"""The active-dancer supply unit: the 5th-order lumped model of thesis Fig. 4.1.

Derived from the lumped-parameter model (the A matrix printed in the thesis text is
garbled). Fiber path: supply spool -> fiber segment 1 (spring K1) -> under the dancer
pulley (180 deg wrap) -> fiber segment 2 (spring K2) -> guide wheel on the load cell
-> product spool (velocity source). The fiber springs stand for bending compliance.

States (SI), thesis order plus the dancer position the first loop's encoder reads::

    x = [P_rs, P_rd, P_ld, X_k1, X_k2, x_d]

Inputs: ``E_s`` supply-motor torque [N m], ``E_d`` dancer-motor force at the pulley
[N], ``F_p`` fiber velocity taken up by the product spool [m/s], ``brake`` (0/1).

Sign conventions
----------------
* ``P_rs = J_s w_s``: ``w_s > 0`` pays fiber out of the supply spool; ``E_s > 0``
  drives the spool in the payout direction (in steady winding the motor holds back,
  ``E_s < 0``).
* ``P_rd = J_d w_d``: ``w_d > 0`` moves fiber from segment 1 towards segment 2.
* ``P_ld = M_d v_d`` and ``x_d``: positive DOWN, i.e. lengthening the fiber loop;
  ``x_d = 0`` is the dancer horizontal. ``E_d > 0`` pushes the dancer down (more
  tension).
* ``X_k1``, ``X_k2``: stretch of the two segments. A segment is a Kelvin-Voigt element
  that cannot push: tension ``T_i = max(k_i X_ki + c_i dX_ki/dt, 0)`` (a negative stretch
  at rest is slack; a segment unloading faster than its damper allows goes slack too).
  ``c_i`` is the fiber path's structural damping.
* ``F_p > 0`` winds fiber onto the product spool.

Equations (taut, away from the end stops)::

    dP_rs/dt = E_s + r_s T1 - B_rs w_s - tau_cs(w_s)      (spool; brake: w_s held at 0)
    dP_rd/dt = r_d (T2 - T1) - B_rd w_d                   (dancer pulley)
    dP_ld/dt = E_d - T1 - T2 - B_ld v_d - F_c + F_stop + F_probe - W   (dancer arm)
    dX_k1/dt = r_d w_d + v_d - r_s w_s                    (segment 1 stretch rate; w_s = 0 braked)
    dX_k2/dt = F_p + v_d - r_d w_d                        (segment 2 stretch rate)
    T_i = max(k_i X_ki + c_i dX_ki/dt, 0)
    dx_d/dt  = v_d

``F_c`` is the dry friction of the dancer motor (stick/slip with breakaway: it sticks
until the applied force exceeds the static level ``F_s = static_friction_ratio F_c``,
then slides against the kinetic level ``F_c``; see :func:`coulomb_friction`),
``tau_cs`` the supply spool's coulomb friction (:func:`supply_friction`), ``F_stop`` the travel end stops, ``F_probe`` the passive
spring probe at the top of the travel (pushes down on the dancer when it rises above
``probe_position``; the probe is preloaded against its own stop, so the contact force
rises continuously at the contact stiffness to the preload, then follows the probe
spring), ``W`` a residual dancer weight (0 for the counterbalanced arm).
The load cell's guide wheel passes the fiber on to the product spool through segment 3
(stiffness ``k3``, damping ``c3``); with a guide wheel inertia (``guide_wheel_inertia > 0``)
the kernel integrates the wheel and segment 3 (:mod:`fogwind.tension.kernel`), segment 2's
far end then moves with the wheel's rim and the coil receives ``T3``; the load cell
reads ``(1 - w) T2 + w T3`` (``w = load_cell_coil_weight``). Without it (the thesis's
assumptions: segment 3 stiff, the guide wheel's inertia negligible) ``T3 = T2`` and the
load cell reads ``T2``. At rest ``E_d = T1 + T2 = 2 T2`` (half the dancer force).

The right-hand side is a numba-compiled function on plain floats and a parameter
array (indices ``P_*`` below), so the stepping kernel and the reference solvers share
exactly one model.
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path

import numpy as np
from numba import njit

FAST = {"arcp", "contract", "nsz"}  # reciprocal and FMA contraction; NaN/inf checks stay valid
from pydantic import Field

from fogwind import units
from fogwind.config import StrictModel, load_model, read_toml, validate

# --- state indices ---------------------------------------------------------------
S_PRS, S_PRD, S_PLD, S_XK1, S_XK2, S_XD = range(6)
N_STATES = 6
STATE_NAMES = ("P_rs", "P_rd", "P_ld", "X_k1", "X_k2", "x_d")

# --- parameter-array indices ---------------------------------------------------------
(
    P_JS, P_JD, P_MD, P_BRS, P_BRD, P_BLD, P_RS, P_RD, P_K1, P_K2,
    P_FC, P_VSTICK, P_XMIN, P_XMAX, P_KSTOP, P_CSTOP,
    P_XPROBE, P_KPROBE, P_FPROBE, P_WEIGHT, P_C1, P_C2,
    P_FS, P_TCS, P_WCS, P_JG, P_RG, P_BG, P_K3, P_C3, P_W3,
) = range(31)
N_PARAMS = 31
#: the thesis's assumption (4.1: segment 3 stiff, the guide wheel's inertia negligible) as a
#: PlantParams update: the plant the reference solvers of :mod:`fogwind.tension.reference` integrate
NO_GUIDE_WHEEL = {"guide_wheel_inertia": 0.0}


class PlantParams(StrictModel):
    """Physical parameters of one supply unit, SI. Defaults: thesis section 4.1.2.

    The thesis gives ``r_s = 0.81 in``, ``r_d = 0.5 in``, ``L = 1.375 in``; they are
    stored here in metres. Coulomb friction, fiber damping, travel and spring-probe values
    are not in the thesis; the machine's are in the supply-unit model file
    (``tension/models/thesis.toml``, where each value's source is noted).
    """

    J_s: float = Field(9e-5, gt=0, description="supply spool inertia [kg m^2]")
    J_d: float = Field(1.6e-6, gt=0, description="dancer pulley inertia [kg m^2]")
    M_d: float = Field(0.024, gt=0, description="dancer arm effective mass [kg]")
    B_rs: float = Field(2e-4, ge=0, description="supply spool viscous friction [N m s]")
    B_rd: float = Field(2e-4, ge=0, description="dancer pulley viscous friction [N m s]")
    B_ld: float = Field(1e-3, ge=0, description="dancer motor viscous friction [N s/m]")
    r_s: float = Field(units.in_to_m(0.81), gt=0, description="supply spool radius [m]")
    r_d: float = Field(units.in_to_m(0.5), gt=0, description="dancer pulley radius [m]")
    k1: float = Field(12.57, gt=0, description="fiber segment 1 bending stiffness [N/m]")
    k2: float = Field(12.57, gt=0, description="fiber segment 2 bending stiffness [N/m]")
    c1: float = Field(0.0, ge=0, description="fiber segment 1 structural damping (Kelvin-Voigt) [N s/m]")
    c2: float = Field(0.0, ge=0, description="fiber segment 2 structural damping (Kelvin-Voigt) [N s/m]")
    arm_length: float = Field(units.in_to_m(1.375), gt=0, description="dancer arm lever L [m]")
    coulomb_friction_N: float = Field(0.0, ge=0, description="dancer motor kinetic (sliding) coulomb friction [N]")
    static_friction_ratio: float = Field(1.0, ge=1.0, description="dancer motor breakaway (static) friction over "
                                         "the kinetic level [-] (1: plain coulomb)")
    supply_coulomb_Nm: float = Field(0.0, ge=0, description="supply spool coulomb friction torque (bearings, "
                                     "motor brushes) [N m]")
    supply_coulomb_band_radps: float = Field(0.2, gt=0, description="supply friction's linear band around zero "
                                             "speed (regularization; the spool turns >= 1 rad/s winding) [rad/s]")
    guide_wheel_inertia: float = Field(0.0, ge=0, description="guide wheel inertia [kg m^2] (0: the thesis's "
                                       "assumption: negligible, and the segment to the product spool stiff)")
    guide_wheel_radius: float = Field(units.in_to_m(0.5), gt=0, description="guide wheel radius [m]")
    guide_wheel_drag_Nms: float = Field(0.0, ge=0, description="guide wheel bearing viscous drag [N m s]")
    k3: float = Field(780.0, gt=0, description="stiffness of fiber segment 3, guide wheel -> product spool [N/m]")
    c3: float = Field(0.0, ge=0, description="segment 3 structural damping (Kelvin-Voigt) [N s/m]")
    load_cell_coil_weight: float = Field(0.5, ge=0, le=1, description="share of segment 3 (coil side) in the "
                                         "load cell's reading [-]; the rest is segment 2's (0.5: the cell on "
                                         "the bisector of the guide wheel's wrap)")
    stick_velocity: float = Field(1e-4, gt=0, description="stick band of the friction model [m/s]")
    travel_min: float = Field(-8e-3, lt=0, description="upper end stop (dancer up) [m]")
    travel_max: float = Field(8e-3, gt=0, description="lower end stop (dancer down) [m]")
    stop_stiffness: float = Field(2000.0, gt=0, description="end-stop contact stiffness [N/m]")
    stop_damping: float = Field(4000.0, ge=0, description="end-stop Hunt-Crossley damping: force = pen (k + c dpen/dt) [N s/m^2]")
    probe_position: float = Field(-6e-3, description="spring-probe contact position (up is negative) [m]")
    probe_stiffness: float = Field(50.0, ge=0, description="spring-probe stiffness [N/m]")
    probe_preload_N: float = Field(units.gf_to_n(20.0), ge=0, description="spring-probe preload: the 20 g passive spring [N]")
    dancer_weight_N: float = Field(0.0, description="residual dancer weight, down positive (0: counterbalanced) [N]")

    def to_array(self) -> np.ndarray:
        """Parameters as the float64 array the compiled kernels read (``P_*`` indices)."""
        p = np.empty(N_PARAMS)
        p[P_JS], p[P_JD], p[P_MD] = self.J_s, self.J_d, self.M_d
        p[P_BRS], p[P_BRD], p[P_BLD] = self.B_rs, self.B_rd, self.B_ld
        p[P_RS], p[P_RD], p[P_K1], p[P_K2] = self.r_s, self.r_d, self.k1, self.k2
        p[P_FC], p[P_VSTICK] = self.coulomb_friction_N, self.stick_velocity
        p[P_XMIN], p[P_XMAX] = self.travel_min, self.travel_max
        p[P_KSTOP], p[P_CSTOP] = self.stop_stiffness, self.stop_damping
        p[P_XPROBE], p[P_KPROBE], p[P_FPROBE] = self.probe_position, self.probe_stiffness, self.probe_preload_N
        p[P_WEIGHT] = self.dancer_weight_N
        p[P_C1], p[P_C2] = self.c1, self.c2
        p[P_FS] = self.coulomb_friction_N * self.static_friction_ratio
        p[P_TCS], p[P_WCS] = self.supply_coulomb_Nm, self.supply_coulomb_band_radps
        p[P_JG], p[P_RG], p[P_BG] = self.guide_wheel_inertia, self.guide_wheel_radius, self.guide_wheel_drag_Nms
        p[P_K3], p[P_C3], p[P_W3] = self.k3, self.c3, self.load_cell_coil_weight
        return p

    @property
    def guide_wheel_dynamic(self) -> bool:
        """The guide wheel has inertia: segment 3 and the wheel are integrated (else the
        thesis's assumption: stiff segment 3, the coil receives the load-cell segment's tension)."""
        return self.guide_wheel_inertia > 0.0


def default_params_path() -> Path:
    """The shipped supply-unit model file (its ``[plant]`` table is the thesis machine's)."""
    return Path(str(resources.files("fogwind.tension") / "models" / "thesis.toml"))


def load_plant_params(path: str | Path | None = None) -> PlantParams:
    """Load the ``[plant]`` table of a TOML file (default: the shipped supply-unit model's)."""
    path = Path(path) if path is not None else default_params_path()
    data = read_toml(path)
    return validate(PlantParams, data.get("plant", {}), f"{path} [plant]")


# --- the model ---------------------------------------------------------------------


@njit(cache=True, inline="always", error_model="numpy", fastmath=FAST)
def segment_force(stretch: float, rate: float, k: float, c: float) -> float:
    """Force law of a fiber segment before the slack clip [N]: ``k * stretch + c * rate``.

    The segment carries ``max(segment_force, 0)``: it cannot push, and it goes slack where
    it unloads faster than its damper allows. The law is continuous in the state (a taut
    segment's tension builds up from zero, also when it tightens at speed: the damper
    acts from the first contact, as the bent fiber's boundary layers do), so its sign
    change is one smooth event the kernel and the reference solvers land on.
    """
    return k * stretch + c * rate


@njit(cache=True, inline="always", error_model="numpy", fastmath=FAST)
def segment_tension(stretch: float, rate: float, k: float, c: float) -> float:
    """Tension of a fiber segment [N]: ``max(k stretch + c rate, 0)``."""
    f = segment_force(stretch, rate, k, c)
    return f if f > 0.0 else 0.0


@njit(cache=True, inline="always", error_model="numpy", fastmath=FAST)
def stretch_rates(x, f_p: float, brake: float, p):
    """Stretch rates ``(dX_k1/dt, dX_k2/dt)`` [m/s] of the two segments (braked: ``w_s = 0``)."""
    w_s = 0.0 if brake >= 0.5 else x[S_PRS] / p[P_JS]
    w_d = x[S_PRD] / p[P_JD]
    v_d = x[S_PLD] / p[P_MD]
    return p[P_RD] * w_d + v_d - p[P_RS] * w_s, f_p + v_d - p[P_RD] * w_d


@njit(cache=True, inline="always", error_model="numpy", fastmath=FAST)
def segment_tensions(x, f_p: float, brake: float, p):
    """``(T1, T2)`` [N]: spool-side and load-cell-side segment tensions."""
    r1, r2 = stretch_rates(x, f_p, brake, p)
    return (segment_tension(x[S_XK1], r1, p[P_K1], p[P_C1]),
            segment_tension(x[S_XK2], r2, p[P_K2], p[P_C2]))


@njit(cache=True, inline="always", error_model="numpy", fastmath=FAST)
def coulomb_friction(v: float, f_applied: float, f_c: float, v_stick: float, f_s: float) -> float:
    """Dry friction force [N] on the dancer (Karnopp stick/slip model with breakaway).

    Inside the stick band ``|v| <= v_stick`` the friction cancels the applied force up
    to the static level ``f_s`` (the dancer sticks: no chattering sign function); an
    applied force beyond ``f_s`` breaks it away against the kinetic level ``f_c``;
    outside the band it opposes the motion with magnitude ``f_c`` (``f_s >= f_c``).
    Returns the force to SUBTRACT from ``f_applied``.
    """
    if f_c <= 0.0:
        return 0.0
    if abs(v) <= v_stick:
        if abs(f_applied) <= f_s:
            return f_applied
        return f_c if f_applied > 0.0 else -f_c
    return f_c if v > 0.0 else -f_c


@njit(cache=True, inline="always", error_model="numpy", fastmath=FAST)
def supply_friction(w_s: float, p) -> float:
    """Coulomb friction torque on the supply spool [N m], opposing its rotation: ``t_cs``
    beyond the band ``|w_s| >= w_cs``, linear inside it (a regularization: while winding
    the spool turns faster than the band, where the torque is the constant ``t_cs``)."""
    tcs = p[P_TCS]
    if tcs <= 0.0:
        return 0.0
    r = w_s / p[P_WCS]
    if r > 1.0:
        return tcs
    if r < -1.0:
        return -tcs
    return tcs * r


@njit(cache=True, inline="always", error_model="numpy", fastmath=FAST)
def dancer_contact_force(x: float, v: float, p) -> float:
    """End-stop and spring-probe force on the dancer [N], positive down.

    End stops: Hunt-Crossley contact, ``pen * (stop_stiffness + stop_damping * dpen/dt)``,
    clipped at zero (a stop pushes, never pulls). The force is continuous in position and
    velocity (no jump on impact), so the fixed-step integrator only meets kinks, which
    the kernel locates as events.
    """
    f = 0.0
    if x < p[P_XMIN]:
        pen = p[P_XMIN] - x
        f += max(pen * (p[P_KSTOP] - p[P_CSTOP] * v), 0.0)
    elif x > p[P_XMAX]:
        pen = x - p[P_XMAX]
        f -= max(pen * (p[P_KSTOP] + p[P_CSTOP] * v), 0.0)
    if x < p[P_XPROBE] and p[P_KPROBE] + p[P_FPROBE] > 0.0:
        # the preloaded probe rests on its own stop: contact builds up at the contact
        # stiffness until it lifts the probe off (at the preload), then the probe spring
        pen = p[P_XPROBE] - x
        pen_lift = p[P_FPROBE] / p[P_KSTOP]
        if pen <= pen_lift:
            f += p[P_KSTOP] * pen
        else:
            f += p[P_FPROBE] + p[P_KPROBE] * (pen - pen_lift)
    return f


@njit(cache=True, inline="always", error_model="numpy", fastmath=FAST)
def dancer_applied_force(x, e_d: float, f_p: float, brake: float, p) -> float:
    """Net downward force on the dancer arm before coulomb friction [N] (arrays or tuples)."""
    v_d = x[S_PLD] / p[P_MD]
    t1, t2 = segment_tensions(x, f_p, brake, p)
    return e_d - t1 - t2 - p[P_BLD] * v_d + dancer_contact_force(x[S_XD], v_d, p) - p[P_WEIGHT]


# --- friction modes of :func:`plant_derivatives` ---------------------------------------
FRICTION_KARNOPP = 0  # stick band |v| <= v_stick (for variable-step reference solvers)
FRICTION_SLIP_POS = 1  # sliding down (v > 0): friction f_c up
FRICTION_SLIP_NEG = -1  # sliding up (v < 0): friction f_c down
FRICTION_STICK = 2  # stuck: v = 0 held exactly, friction cancels the applied force


@njit(cache=True, error_model="numpy", fastmath=FAST)
def plant_derivatives(x, e_s: float, e_d: float, f_p: float, brake: float, friction_mode: int, p):
    """Time derivative of the plant state for a given friction mode.

    ``x`` (>= 6 entries) and ``p`` (``P_*`` layout) may be arrays or tuples: the
    stepping kernel passes tuples, which numba keeps in registers (no reference
    counting in the hot loop). Returns ``(dP_rs, dP_rd, dP_ld, dX_k1, dX_k2, dx_d,
    f_fric)``, the last being the coulomb friction force on the dancer [N] (positive =
    up, i.e. subtracted from the downward applied force). ``friction_mode`` is one of
    the ``FRICTION_*`` constants: the kernel tracks stick and slip as explicit modes
    (with event location at the switching instants) so that a stuck dancer has exactly
    zero velocity; :data:`FRICTION_KARNOPP` is the variant for smooth reference solvers.
    ``brake`` >= 0.5 holds the supply spool (ideal brake, stronger than the motor).
    """
    w_s = x[S_PRS] / p[P_JS]
    w_d = x[S_PRD] / p[P_JD]
    v_d = x[S_PLD] / p[P_MD]
    t1, t2 = segment_tensions(x, f_p, brake, p)
    if brake >= 0.5:
        d_prs = 0.0
        w_s = 0.0
    else:
        d_prs = e_s + p[P_RS] * t1 - p[P_BRS] * w_s - supply_friction(w_s, p)
    d_prd = p[P_RD] * (t2 - t1) - p[P_BRD] * w_d
    f_applied = dancer_applied_force(x, e_d, f_p, brake, p)
    if p[P_FC] <= 0.0:
        f_fric = 0.0
    elif friction_mode == FRICTION_STICK:
        f_fric = f_applied
        v_d = 0.0
    elif friction_mode == FRICTION_SLIP_POS:
        f_fric = p[P_FC]
    elif friction_mode == FRICTION_SLIP_NEG:
        f_fric = -p[P_FC]
    else:
        f_fric = coulomb_friction(v_d, f_applied, p[P_FC], p[P_VSTICK], p[P_FS])
    return (d_prs, d_prd, f_applied - f_fric, p[P_RD] * w_d + v_d - p[P_RS] * w_s,
            f_p + v_d - p[P_RD] * w_d, v_d, f_fric)


@njit(cache=True, error_model="numpy", fastmath=FAST)
def params_tuple(p: np.ndarray):
    """The parameter array as a tuple (what the stepping kernel passes around)."""
    return (p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[7], p[8], p[9],
            p[10], p[11], p[12], p[13], p[14], p[15], p[16], p[17], p[18], p[19], p[20], p[21],
            p[22], p[23], p[24], p[25], p[26], p[27], p[28], p[29], p[30])


@njit(cache=True, error_model="numpy", fastmath=FAST)
def plant_rhs(x: np.ndarray, e_s: float, e_d: float, f_p: float, brake: float,
              p: np.ndarray, dx: np.ndarray) -> None:
    """Time derivative of the state ``x`` (6,) into ``dx`` (6,). See module docstring.

    Coulomb friction uses the Karnopp stick band (:data:`FRICTION_KARNOPP`).
    ``brake`` >= 0.5 holds the supply spool (its velocity is taken as zero; the
    stepping kernel also zeroes its momentum while the brake is on).
    """
    d = plant_derivatives(x, e_s, e_d, f_p, brake, FRICTION_KARNOPP, p)
    for i in range(N_STATES):
        dx[i] = d[i]


@njit(cache=True, error_model="numpy", fastmath=FAST)
def load_cell_tension(x: np.ndarray, p: np.ndarray, f_p: float = 0.0, brake: float = 0.0) -> float:
    """True fiber tension at the load cell (segment 2) [N] at product fiber speed ``f_p``."""
    return segment_tensions(x, f_p, brake, p)[1]


def rhs(x: np.ndarray, e_s: float, e_d: float, f_p: float, p: np.ndarray, brake: float = 0.0) -> np.ndarray:
    """Convenience (uncompiled call path) wrapper returning ``dx`` as a new array."""
    dx = np.empty(N_STATES)
    plant_rhs(np.asarray(x, dtype=float), float(e_s), float(e_d), float(f_p), float(brake), p, dx)
    return dx


def steady_state(params: PlantParams, tension_N: float, fiber_speed: float = 0.0) -> tuple[np.ndarray, float, float]:
    """Steady winding state at load-cell tension ``tension_N`` and fiber speed [m/s].

    Returns ``(x, E_s, E_d)``: all velocities at their constant values, dancer at
    ``x_d = 0``, segment 1 tension reduced by the pulley's viscous drag.
    """
    w_d = fiber_speed / params.r_d
    w_s = fiber_speed / params.r_s
    t2 = tension_N
    t1 = t2 - params.B_rd * w_d / params.r_d
    x = np.zeros(N_STATES)
    x[S_PRS] = params.J_s * w_s
    x[S_PRD] = params.J_d * w_d
    x[S_XK1] = t1 / params.k1
    x[S_XK2] = t2 / params.k2
    e_s = params.B_rs * w_s - params.r_s * t1 + supply_friction(w_s, params.to_array())
    e_d = t1 + t2 + params.dancer_weight_N
    return x, e_s, e_d


def linear_matrices(params: PlantParams, with_position: bool = False):
    """Linearized state space (A, B, C, D) of the taut, friction-free plant.

    Thesis form: states ``[P_rs, P_rd, P_ld, X_k1, X_k2]``, inputs ``[E_s, E_d, F_p]``,
    outputs ``[T_f, V_d]`` (load-cell tension [N], dancer velocity [m/s], down positive).
    With ``with_position=True`` the dancer position ``x_d`` is the 6th state and the
    3rd output. Hand the result to ``control.ss(A, B, C, D)`` for Bode plots and margins.
    The segments' damping ``c_i`` makes each tension depend on the velocities (and
    ``T2`` on ``F_p`` directly: a ``D`` term).
    """
    Js, Jd, Md = params.J_s, params.J_d, params.M_d
    rs, rd, k1, k2 = params.r_s, params.r_d, params.k1, params.k2
    c1, c2 = params.c1, params.c2
    # stretch rates as rows over the states, and the F_p column
    rate1 = np.array([-rs / Js, rd / Jd, 1.0 / Md, 0.0, 0.0])
    rate2 = np.array([0.0, -rd / Jd, 1.0 / Md, 0.0, 0.0])
    t1 = np.array([0.0, 0.0, 0.0, k1, 0.0]) + c1 * rate1
    t2 = np.array([0.0, 0.0, 0.0, 0.0, k2]) + c2 * rate2
    A = np.array([
        rs * t1 - np.array([params.B_rs / Js, 0.0, 0.0, 0.0, 0.0]),
        rd * (t2 - t1) - np.array([0.0, params.B_rd / Jd, 0.0, 0.0, 0.0]),
        -(t1 + t2) - np.array([0.0, 0.0, params.B_ld / Md, 0.0, 0.0]),
        rate1,
        rate2,
    ])
    B = np.array([
        [1.0, 0.0, 0.0],
        [0.0, 0.0, rd * c2],
        [0.0, 1.0, -c2],
        [0.0, 0.0, 0.0],
        [0.0, 0.0, 1.0],
    ])
    C = np.array([t2, [0.0, 0.0, 1.0 / Md, 0.0, 0.0]])
    D = np.array([[0.0, 0.0, c2], [0.0, 0.0, 0.0]])
    if not with_position:
        return A, B, C, D
    A6 = np.zeros((6, 6))
    A6[:5, :5] = A
    A6[5, 2] = 1.0 / Md
    B6 = np.vstack([B, np.zeros((1, 3))])
    C6 = np.zeros((3, 6))
    C6[:2, :5] = C
    C6[2, 5] = 1.0
    D6 = np.zeros((3, 3))
    D6[:2] = D
    return A6, B6, C6, D6

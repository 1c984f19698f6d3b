"""Trim of the JSBSim wing: steady level flight, steady climbs and steady level turns.

Owns the trim problem only: it drives the JSBSim state derivatives to zero with
``scipy.optimize.least_squares``. It talks to JSBSim exclusively through ``JSBSimWing``
(never a property name, never an imperial unit); of the battery it only reads the loaded
voltage (for the ESC duty) and, between passes, loads the pack with the trimmed current.

Why not JSBSim's own trim: ``simulation/do_simple_trim`` raises ``TrimFailureError`` on this
model (measured; the cause was not chased).

Method. For a candidate (alpha, beta, controls, turn rate) the airframe is put at the exact
flight condition (airspeed, flight-path angle, bank, body rates of a steady turn), the
integrators are frozen while the servos and the propeller settle to the controls (the
propeller rpm is the one dynamic state left free), and JSBSim's body-axis derivatives
(udot, vdot, wdot, pdot, qdot, rdot) are the residuals.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np

# scipy.optimize (0.3-0.6 s to import) is imported where a trim is solved: a run whose trim comes from
# the design cache only needs TrimPoint and wing_init from here

from fdm.earth import G0_MPS2
from fdm.jsbsim_wing import JSBSimWing, WingInit, pitch_for_flight_path

# Residual scaling: accelerations in m/s^2; angular ones times a 0.3 m arm (about one chord)
# so a pitch acceleration counts like the linear acceleration it causes at the elevons.
ARM_M = 0.3
_ALPHA_MAX_RAD = math.radians(13.0)  # below CLmax of the model's lift table (13.8 deg at 11 m/s, aircraft/README.md)
SETTLE_STEPS = 90  # 0.75 s frozen: about 9 propeller time constants


class TrimError(RuntimeError):
    """No steady solution within the control limits."""


@dataclass(frozen=True)
class TrimPoint:
    airspeed_mps: float
    flight_path_rad: float
    bank_rad: float
    alpha_rad: float
    beta_rad: float
    pitch_rad: float
    turn_rate_radps: float  # heading rate, > 0 turning right (clockwise seen from above)
    elevator: float  # normalised, > 0 trailing edge up
    aileron: float  # normalised, > 0 roll right
    throttle: float  # ESC duty 0..1
    elevator_rad: float
    aileron_rad: float
    rpm: float
    thrust_n: float
    drag_n: float
    lift_n: float
    shaft_power_w: float
    motor_current_a: float
    motor_power_w: float  # electrical power into the motor
    battery_current_a: float
    power_w: float  # drawn from the pack: motor / ESC efficiency + avionics
    battery_voltage_v: float
    residual: float  # norm of the scaled residual at the solution

    @property
    def climb_rate_mps(self) -> float:
        return self.airspeed_mps * math.sin(self.flight_path_rad)

    @property
    def turn_radius_m(self) -> float:
        if self.turn_rate_radps == 0.0:
            return math.inf
        return self.airspeed_mps * math.cos(self.flight_path_rad) / abs(self.turn_rate_radps)

    def to_dict(self) -> dict:
        return asdict(self)


def _turn_rates(psidot: float, phi: float, theta: float) -> tuple[float, float, float]:
    # Body rates of a steady turn about the vertical at heading rate psidot (NED Euler rates).
    return (-psidot * math.sin(theta), psidot * math.sin(phi) * math.cos(theta),
            psidot * math.cos(phi) * math.cos(theta))


def evaluate(wing: JSBSimWing, airspeed_mps: float, flight_path_rad: float, bank_rad: float,
             alpha_rad: float, beta_rad: float, elevator: float, aileron: float, throttle: float,
             turn_rate_radps: float, settle_steps: int = SETTLE_STEPS) -> np.ndarray:
    """Scaled residual [udot, vdot, wdot, L pdot, L qdot, L rdot] at a candidate trim."""
    theta = pitch_for_flight_path(alpha_rad, beta_rad, bank_rad, flight_path_rad)
    p, q, r = _turn_rates(turn_rate_radps, bank_rad, theta)
    wing.set_controls(elevator, aileron, throttle)
    wing.set_flight_condition(airspeed_mps, alpha_rad, beta_rad, bank_rad, theta, p, q, r,
                              settle_steps=settle_steps)
    a = wing.accelerations()
    return np.array([a.udot, a.vdot, a.wdot, ARM_M * a.pdot, ARM_M * a.qdot, ARM_M * a.rdot])


def _solve(fun, x0, lb, ub, tol: float):
    from scipy.optimize import least_squares

    sol = least_squares(fun, x0, bounds=(lb, ub), x_scale="jac", diff_step=1e-4,
                        xtol=1e-10, ftol=1e-12, gtol=1e-12, max_nfev=200)
    res = float(np.linalg.norm(sol.fun))
    if res > tol:
        raise TrimError(f"trim residual {res:.2e} > {tol:.1e} at x = {np.round(sol.x, 5)}")
    return sol.x, res


def _trim(wing: JSBSimWing, unpack, x0, lb, ub, tol: float, rows=None) -> TrimPoint:
    """Solve, load the pack with the resulting current, solve again from there.

    The ESC duty that gives a motor voltage depends on the loaded pack voltage, and the load
    is a result of the trim: two more passes with the pack carrying the trimmed current (its
    RC pair settled) make the duty consistent.
    """
    def fun(x):
        r = evaluate(wing, *unpack(x))
        return r if rows is None else r[rows]

    x, res = _first_solution(fun, np.asarray(x0, dtype=float), lb, ub, tol)
    for _ in range(2):
        pt = _point(wing, *unpack(x), res)
        wing.battery.prime(pt.battery_current_a)
        # a pass that stalls short of the tolerance (the heavy member of the wing family, issue 18, at
        # 1.8e-4 on a fresh pack) is retried as the first solution is: the same start first
        x, res = _first_solution(fun, x, lb, ub, tol)
    return _point(wing, *unpack(x), res)


def _first_solution(fun, x0, lb, ub, tol):
    # The residual is not smooth where the propeller crosses into windmilling (the ESC does
    # not brake): a start on the wrong side can stall the solver. Retry from starts pulled
    # towards points spread between the bounds before giving up.
    try:
        return _solve(fun, x0, lb, ub, tol)
    except TrimError as first:
        lb, ub = np.asarray(lb, float), np.asarray(ub, float)
        for frac in (0.5, 0.7, 0.3, 0.85):
            x = 0.5 * (np.clip(x0, lb, ub) + lb + frac * (ub - lb))
            try:
                return _solve(fun, x, lb, ub, tol)
            except TrimError:
                continue
        raise first


def _point(wing: JSBSimWing, v, gamma, phi, alpha, beta, de, da, thr, psidot, res) -> TrimPoint:
    # Re-evaluate at the solution with a long settle so the reported rpm/current are steady.
    evaluate(wing, v, gamma, phi, alpha, beta, de, da, thr, psidot, settle_steps=4 * SETTLE_STEPS)
    s = wing.state()
    drag, lift = wing.aero_drag_lift_n()
    # The pack and the ESC are in the model: its current already holds the ESC's efficiency
    # at this duty and the avionics load.
    v_batt = s.voltage_v
    motor_power = s.motor_voltage_v * s.motor_current_a
    power = s.current_a * v_batt
    f = float
    return TrimPoint(
        airspeed_mps=f(v), flight_path_rad=f(gamma), bank_rad=f(phi), alpha_rad=f(alpha),
        beta_rad=f(beta), pitch_rad=s.pitch_rad, turn_rate_radps=f(psidot), elevator=f(de),
        aileron=f(da), throttle=f(thr), elevator_rad=f(de) * wing.elevon_max_rad,
        aileron_rad=f(da) * wing.elevon_max_rad, rpm=s.rpm, thrust_n=s.thrust_n, drag_n=drag,
        lift_n=lift, shaft_power_w=s.shaft_power_w, motor_current_a=s.motor_current_a,
        motor_power_w=motor_power, battery_current_a=power / v_batt, power_w=power,
        battery_voltage_v=v_batt, residual=res)


_LB_AB = [-0.2, -0.3]  # alpha, beta lower bounds (rad)
_UB_AB = [_ALPHA_MAX_RAD, 0.3]
_BANK = 0.3  # bound on the bank of a straight trim (rad): it only offsets the propeller torque


def trim_level(wing: JSBSimWing, airspeed_mps: float, flight_path_rad: float = 0.0,
               tol: float = 1e-5, x0=(0.06, 0.0, 0.3, 0.0, 0.3, 0.0)) -> TrimPoint:
    """Straight steady flight at ``airspeed_mps`` and flight-path angle.

    Unknowns alpha, beta, elevator, aileron, throttle and bank: all six derivatives go to
    zero. With no rudder, the propeller torque is held by aileron, the aileron's yaw by a
    little sideslip, and that sideslip's side force by a small bank.
    """
    def unpack(x):
        return (airspeed_mps, flight_path_rad, x[5], x[0], x[1], x[2], x[3], x[4], 0.0)

    return _trim(wing, unpack, x0, _LB_AB + [-1.0, -1.0, 0.0, -_BANK],
                 _UB_AB + [1.0, 1.0, 1.0, _BANK], tol)


def trim_turn(wing: JSBSimWing, airspeed_mps: float, bank_rad: float, tol: float = 1e-5,
              x0=None) -> TrimPoint:
    """Steady level turn at ``airspeed_mps`` and bank: alpha, beta, elevator, aileron, throttle
    and the turn rate. With no rudder the sideslip is whatever the yaw balance needs; the
    turn rate is solved, not imposed, so the radius is a result of the model."""
    if x0 is None:
        lvl = trim_level(wing, airspeed_mps)
        x0 = (lvl.alpha_rad, lvl.beta_rad, lvl.elevator, lvl.aileron, lvl.throttle,
              G0_MPS2 * math.tan(bank_rad) / airspeed_mps)

    def unpack(x):
        return (airspeed_mps, 0.0, bank_rad, x[0], x[1], x[2], x[3], x[4], x[5])

    return _trim(wing, unpack, x0, _LB_AB + [-1.0, -1.0, 0.0, -2.0], _UB_AB + [1.0, 1.0, 1.0, 2.0], tol)


def level_at_alpha(wing: JSBSimWing, alpha_rad: float, tol: float = 1e-5, x0=None) -> TrimPoint:
    """Straight level flight at a given angle of attack: airspeed, beta, controls and bank solved."""
    def unpack(x):
        return (x[0], 0.0, x[5], alpha_rad, x[1], x[2], x[3], x[4], 0.0)

    return _trim(wing, unpack, x0 if x0 is not None else (8.0, 0.0, 0.3, 0.0, 0.4, 0.0),
                 [3.0, -0.3, -1.0, -1.0, 0.0, -_BANK], [25.0, 0.3, 1.0, 1.0, 1.0, _BANK], tol)


# Upper end of the lift-limit search: past it the derived tables (aircraft/wing15/aero.xml)
# blend into a flat plate. The solver bounds of the other trims keep _ALPHA_MAX_RAD.
_ALPHA_SEARCH_MAX_RAD = math.radians(24.0)


def min_level_speed(wing: JSBSimWing, tol: float = 1e-5,
                    search_wing: JSBSimWing | None = None) -> tuple[TrimPoint, str]:
    """Minimum steady level speed: the lift limit (trimmed CLmax) or full-up elevator, whichever
    comes first.

    The lift limit is the angle of attack at which the level-flight speed is least (there the
    trimmed lift, elevon's share included, peaks); it is searched over alpha, each point a full
    trim. If the elevator reaches its stop at a smaller angle, that is the limit. Returns the
    limiting trim point and which limit it is ("lift" or "elevator"). The search's trims run on
    ``search_wing`` if given (a second instance of the same model), so that ``wing`` sees only the
    full-up trim: a JSBSim instance carries round-off from one trim to the next.
    """
    def unpack_de(x):
        return (x[0], 0.0, x[5], x[1], x[2], 1.0, x[3], x[4], 0.0)

    try:
        pt_e = _trim(wing, unpack_de, (8.0, 0.15, 0.0, 0.0, 0.4, 0.0),
                     [3.0, -0.2, -0.3, -1.0, 0.0, -_BANK], [15.0, math.radians(30), 0.3, 1.0, 1.0, _BANK], tol)
    except TrimError:
        pt_e = None  # full-up elevator holds no level flight inside the tables: the lift limit comes first
    hi = min(pt_e.alpha_rad, _ALPHA_SEARCH_MAX_RAD) if pt_e is not None else _ALPHA_SEARCH_MAX_RAD
    lo = math.radians(4.0)
    ws = search_wing if search_wing is not None else wing

    def speed(alpha):
        try:
            return level_at_alpha(ws, float(alpha), tol).airspeed_mps
        except TrimError:
            return 1e3

    from scipy.optimize import minimize_scalar

    best = minimize_scalar(speed, bounds=(lo, hi), method="bounded", options={"xatol": math.radians(0.05)})
    alpha = float(best.x)
    if pt_e is not None and pt_e.alpha_rad - alpha < math.radians(0.1):
        return pt_e, "elevator"
    return level_at_alpha(ws, alpha, tol), "lift"


def max_level_speed(wing: JSBSimWing, tol: float = 1e-5) -> TrimPoint:
    """Fastest steady level flight at full throttle: airspeed, alpha, beta, elevator, aileron, bank."""
    def unpack(x):
        return (x[0], 0.0, x[5], x[1], x[2], x[3], x[4], 1.0, 0.0)

    return _trim(wing, unpack, (16.0, 0.02, 0.0, 0.1, 0.0, 0.0),
                 [8.0] + _LB_AB + [-1.0, -1.0, -_BANK], [40.0] + _UB_AB + [1.0, 1.0, _BANK], tol)


def climb_at(wing: JSBSimWing, airspeed_mps: float, throttle: float = 1.0,
             tol: float = 1e-5) -> TrimPoint:
    """Steady straight climb at ``airspeed_mps`` and fixed throttle: flight-path angle solved."""
    def unpack(x):
        return (airspeed_mps, x[4], x[5], x[0], x[1], x[2], x[3], throttle, 0.0)

    return _trim(wing, unpack, (0.06, 0.0, 0.3, 0.0, 0.2, 0.0),
                 _LB_AB + [-1.0, -1.0, -0.5, -_BANK], _UB_AB + [1.0, 1.0, 1.2, _BANK], tol)


def max_climb(wing: JSBSimWing, v_lo: float, v_hi: float) -> TrimPoint:
    """Best steady climb rate at full throttle over airspeeds in [v_lo, v_hi]."""
    from scipy.optimize import minimize_scalar

    best = minimize_scalar(lambda v: -climb_at(wing, v).climb_rate_mps, bounds=(v_lo, v_hi),
                           method="bounded", options={"xatol": 0.05})
    return climb_at(wing, float(best.x))


def wing_init(tp: TrimPoint, east_m: float = 0.0, north_m: float = 0.0, up_m: float = 100.0,
              course_rad: float = 0.0, soc: float | None = None, settle_s: float = 0.5) -> WingInit:
    """A ``WingInit`` that starts a run on the trim point ``tp`` (straight, climb or turn).

    ``soc`` None keeps the pack loaded as in the trim (0.5 in the report) with its RC pair at
    the trimmed current, so the first seconds are steady.
    """
    th, psid = tp.pitch_rad, tp.turn_rate_radps
    return WingInit(east_m=east_m, north_m=north_m, up_m=up_m, course_rad=course_rad,
                    airspeed_mps=tp.airspeed_mps, alpha_rad=tp.alpha_rad, beta_rad=tp.beta_rad,
                    flight_path_rad=tp.flight_path_rad, roll_rad=tp.bank_rad,
                    p_radps=-psid * math.sin(th), q_radps=psid * math.sin(tp.bank_rad) * math.cos(th),
                    r_radps=psid * math.cos(tp.bank_rad) * math.cos(th), elevator=tp.elevator,
                    aileron=tp.aileron, throttle=tp.throttle,
                    soc=0.5 if soc is None else soc, battery_current_a=tp.battery_current_a,
                    settle_s=settle_s)

"""Numerical linearisation of the trimmed JSBSim wing and its dynamic modes.

Owns the small-perturbation model about a wings-level trim: central finite differences of
JSBSim's body-axis derivatives (through ``JSBSimWing``, never a property name) plus the
attitude kinematics, split into the longitudinal (u, w, q, theta) and lateral
(v, p, r, phi) sets, and the naming of their eigenvalues. Controls are held at trim and the
servos sit at their trimmed positions; the propeller rpm is settled at every perturbed
state (quasi-steady propulsion: its own time constant, about 0.08 s, is far faster than
every rigid-body mode named here).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from fdm.jsbsim_wing import JSBSimWing
from fdm.trim import SETTLE_STEPS, TrimPoint

STATE_NAMES = ("u", "v", "w", "p", "q", "r", "phi", "theta")
_STEPS = np.array([0.05, 0.05, 0.05, 2e-3, 2e-3, 2e-3, 2e-3, 2e-3])  # m/s and rad(/s)


@dataclass(frozen=True)
class Mode:
    name: str
    real: float
    imag: float

    @property
    def time_constant_s(self) -> float:
        return math.inf if self.real == 0.0 else -1.0 / self.real

    @property
    def damping_ratio(self) -> float:
        wn = math.hypot(self.real, self.imag)
        return -self.real / wn if wn > 0 else 0.0


def _derivative(wing: JSBSimWing, x: np.ndarray, yaw: float) -> np.ndarray:
    u, v, w, p, q, r, phi, theta = x
    va = math.sqrt(u * u + v * v + w * w)
    alpha, beta = math.atan2(w, u), math.asin(v / va)
    wing.set_flight_condition(va, alpha, beta, phi, theta, p, q, r, yaw_rad=yaw,
                              settle_steps=SETTLE_STEPS)
    a = wing.accelerations()
    phidot = p + (q * math.sin(phi) + r * math.cos(phi)) * math.tan(theta)
    thetadot = q * math.cos(phi) - r * math.sin(phi)
    return np.array([a.udot, a.vdot, a.wdot, a.pdot, a.qdot, a.rdot, phidot, thetadot])


def state_matrix(wing: JSBSimWing, trim: TrimPoint) -> np.ndarray:
    """A = df/dx at a wings-level trim, x = (u, v, w, p, q, r, phi, theta), SI."""
    wing.set_controls(trim.elevator, trim.aileron, trim.throttle)
    va, al, be = trim.airspeed_mps, trim.alpha_rad, trim.beta_rad
    x0 = np.array([va * math.cos(al) * math.cos(be), va * math.sin(be),
                   va * math.sin(al) * math.cos(be), 0.0, 0.0, 0.0, trim.bank_rad, trim.pitch_rad])
    a = np.zeros((8, 8))
    for j in range(8):
        dx = np.zeros(8)
        dx[j] = _STEPS[j]
        a[:, j] = (_derivative(wing, x0 + dx, 0.0) - _derivative(wing, x0 - dx, 0.0)) / (2 * _STEPS[j])
    return a


def modes(a: np.ndarray) -> list[Mode]:
    """Name the eigenvalues: short period, phugoid, dutch roll, roll, spiral.

    Longitudinal (u, w, q, theta) and lateral (v, p, r, phi) are taken apart (a symmetric
    trim couples them only through numerical noise). A complex pair is reported once, with
    its positive imaginary part; an overdamped short period is reported by its slower root.
    """
    lon = [0, 2, 4, 7]
    lat = [1, 3, 5, 6]
    ev_lon = np.linalg.eigvals(a[np.ix_(lon, lon)])
    ev_lat = np.linalg.eigvals(a[np.ix_(lat, lat)])
    out: list[Mode] = []

    ev = sorted(ev_lon, key=abs)
    slow, fast = ev[:2], ev[2:]
    ph = max(slow, key=lambda z: z.imag)
    sp = max(fast, key=lambda z: z.imag) if abs(fast[0].imag) > 1e-9 else max(fast, key=lambda z: z.real)
    out.append(Mode("short_period", float(sp.real), float(abs(sp.imag))))
    out.append(Mode("phugoid", float(ph.real), float(abs(ph.imag))))

    cplx = [z for z in ev_lat if abs(z.imag) > 1e-9]
    real = sorted([z for z in ev_lat if abs(z.imag) <= 1e-9], key=lambda z: abs(z.real))
    if len(cplx) == 2 and len(real) == 2:
        dr = max(cplx, key=lambda z: z.imag)
        out.append(Mode("dutch_roll", float(dr.real), float(dr.imag)))
        out.append(Mode("roll", float(real[1].real), 0.0))
        out.append(Mode("spiral", float(real[0].real), 0.0))
    else:
        # Roll and spiral coalesced (a lateral phugoid) or an overdamped dutch roll: name by speed.
        ev = sorted(ev_lat, key=lambda z: abs(z))
        for name, z in zip(("spiral", "dutch_roll", "dutch_roll_2", "roll"), ev):
            out.append(Mode(name, float(z.real), float(abs(z.imag))))
    return out


CONTROL_NAMES = ("elevator", "aileron", "throttle")
_CONTROL_STEPS = np.array([0.02, 0.02, 0.02])


def control_matrix(wing: JSBSimWing, trim: TrimPoint) -> np.ndarray:
    """B = df/du at the trim, u = (elevator, aileron, throttle) normalised, x as in state_matrix.

    Central differences with the servos and the propeller settled at each perturbed command
    (quasi-steady actuators, as for A).
    """
    va, al, be = trim.airspeed_mps, trim.alpha_rad, trim.beta_rad
    x0 = np.array([va * math.cos(al) * math.cos(be), va * math.sin(be),
                   va * math.sin(al) * math.cos(be), 0.0, 0.0, 0.0, trim.bank_rad, trim.pitch_rad])
    u0 = np.array([trim.elevator, trim.aileron, trim.throttle])
    b = np.zeros((8, 3))
    for j in range(3):
        du = np.zeros(3)
        du[j] = _CONTROL_STEPS[j]
        wing.set_controls(*(u0 + du))
        plus = _derivative(wing, x0, 0.0)
        wing.set_controls(*(u0 - du))
        minus = _derivative(wing, x0, 0.0)
        b[:, j] = (plus - minus) / (2 * _CONTROL_STEPS[j])
    wing.set_controls(*u0)
    return b


def elevon_effectiveness(wing: JSBSimWing, trim: TrimPoint, points: int = 41) -> tuple[np.ndarray, np.ndarray]:
    """Each elevon's effective deflection against its command, both in normalised travel (1 =
    ``elevon_max_rad``), as the flown aerodynamics take it: (commands, effective), odd and increasing.

    Both elevons at each command of an even grid over [-1, 1], the servos settled at the trim's flight
    condition, then the settled ``fcs/elevon-left-pos-rad`` and the aerodynamics' ``aero/elevon-left-eff-rad``
    (the large-throw loss, DATCOM K', of a model derived by aircraft/derive_wing15.py) read back. A model
    without that property takes the deflection as it is: the identity.
    """
    cmd = np.linspace(-1.0, 1.0, points)
    if wing.property_value("aero/elevon-left-eff-rad") is None:
        return cmd, cmd.copy()
    lim = wing.elevon_max_rad
    pos, eff = np.empty(points), np.empty(points)
    for i, c in enumerate(cmd):
        wing.set_elevons(c, c)
        wing.set_flight_condition(trim.airspeed_mps, trim.alpha_rad, trim.beta_rad, trim.bank_rad, trim.pitch_rad,
                                  settle_steps=SETTLE_STEPS)
        pos[i] = wing.property_value("fcs/elevon-left-pos-rad") / lim
        eff[i] = wing.property_value("aero/elevon-left-eff-rad") / lim
    wing.set_controls(trim.elevator, trim.aileron, trim.throttle)
    return pos, eff


# --- non-dimensional derivatives, read back from the flown model ------------------------------------

_DERIV_STEP_RAD = math.radians(0.5)  # alpha, beta
_RATE_STEP = 0.01  # non-dimensional p b/2V, q c/2V, r b/2V
_CONTROL_STEP = 0.02  # normalised elevator, aileron (0.5 deg of elevon)


def _coefficients(wing: JSBSimWing, va: float, alpha: float, beta: float, theta: float,
                  p: float = 0.0, q: float = 0.0, r: float = 0.0) -> np.ndarray:
    """(CL, CY, Cl, Cm, Cn) of the flown model at a frozen flight condition, controls as set.

    Lift from JSBSim's wind-axis aerodynamic force; side force from the body-axis acceleration (wings
    level, no rates: m vdot is the aerodynamic side force, the thrust acting along x); moments from the
    angular accelerations and the inertia (I omega_dot: omega x I omega and the rotor's gyroscopic moment
    are second order or act on another axis at a single rate, and vanish in the central differences).
    """
    wing.set_flight_condition(va, alpha, beta, 0.0, theta, p, q, r, settle_steps=SETTLE_STEPS)
    m = wing.mass_properties()
    qs = 0.5 * wing.air_density() * va * va * m["wing_area_m2"]
    a = wing.accelerations()
    inertia = np.array([[m["ixx"], 0.0, -m["ixz"]], [0.0, m["iyy"], 0.0], [-m["ixz"], 0.0, m["izz"]]])
    mom = inertia @ np.array([a.pdot, a.qdot, a.rdot])
    lift = wing.aero_drag_lift_n()[1]
    return np.array([lift / qs, m["mass_kg"] * a.vdot / qs, mom[0] / (qs * m["span_m"]),
                     mom[1] / (qs * m["chord_m"]), mom[2] / (qs * m["span_m"])])


def stability_derivatives(wing: JSBSimWing, trim: TrimPoint) -> dict:
    """Stability and control derivatives (per rad, body axes) of the flown model at a wings-level trim.

    Central differences of the coefficients JSBSim flies (``_coefficients``) about the trim: alpha and
    beta at the trimmed airspeed, the non-dimensional rates (p b/2V, q c/2V, r b/2V), and the elevon
    deflections as the aerodynamics define them (de > 0 trailing edge down, da > 0 right elevon up,
    rolling right), each elevon settled by its servo. Also CLmax and its alpha with the elevons neutral
    (0.5 deg steps from 8 to 20 deg at the trimmed airspeed).
    """
    va, al, th = trim.airspeed_mps, trim.alpha_rad, trim.pitch_rad
    m = wing.mass_properties()
    b2v, c2v = m["span_m"] / (2 * va), m["chord_m"] / (2 * va)
    u0 = (trim.elevator, trim.aileron, trim.throttle)

    def diff(plus: dict, minus: dict, step: float) -> np.ndarray:
        return (_coefficients(wing, va, theta=th, **plus) - _coefficients(wing, va, theta=th, **minus)) / (2 * step)

    wing.set_controls(*u0)
    base = dict(alpha=al, beta=0.0)
    d_a = diff({**base, "alpha": al + _DERIV_STEP_RAD}, {**base, "alpha": al - _DERIV_STEP_RAD}, _DERIV_STEP_RAD)
    d_b = diff({**base, "beta": _DERIV_STEP_RAD}, {**base, "beta": -_DERIV_STEP_RAD}, _DERIV_STEP_RAD)
    d_p = diff({**base, "p": _RATE_STEP / b2v}, {**base, "p": -_RATE_STEP / b2v}, _RATE_STEP)
    d_q = diff({**base, "q": _RATE_STEP / c2v}, {**base, "q": -_RATE_STEP / c2v}, _RATE_STEP)
    d_r = diff({**base, "r": _RATE_STEP / b2v}, {**base, "r": -_RATE_STEP / b2v}, _RATE_STEP)
    lim = wing.elevon_max_rad
    ctrl = []
    for de, da in ((1, 0), (0, 1)):  # elevator > 0 is trailing edge up (de < 0); aileron > 0 is da > 0
        out = []
        for s in (1, -1):
            wing.set_controls(u0[0] + s * de * _CONTROL_STEP, u0[1] + s * da * _CONTROL_STEP, u0[2])
            out.append(_coefficients(wing, va, al, 0.0, th))
        ctrl.append((out[0] - out[1]) / (2 * _CONTROL_STEP * lim) * (-1 if de else 1))
    d_de, d_da = ctrl
    wing.set_controls(0.0, 0.0, u0[2])
    alphas = np.radians(np.arange(8.0, 20.01, 0.5))
    cl = np.array([_coefficients(wing, va, a, 0.0, th)[0] for a in alphas])
    wing.set_controls(*u0)
    j = int(np.argmax(cl))
    return {"airspeed_mps": va, "alpha_deg": math.degrees(al),
            "CL_alpha": float(d_a[0]), "CL_de": float(d_de[0]), "CLmax": float(cl[j]),
            "alpha_stall_deg": float(math.degrees(alphas[j])),
            "Cm_alpha": float(d_a[3]), "Cm_de": float(d_de[3]), "Cm_q": float(d_q[3]),
            "CY_beta": float(d_b[1]), "Cl_beta": float(d_b[2]), "Cl_p": float(d_p[2]), "Cl_r": float(d_r[2]),
            "Cl_da": float(d_da[2]), "Cn_beta": float(d_b[4]), "Cn_p": float(d_p[4]), "Cn_r": float(d_r[4]),
            "Cn_da": float(d_da[4])}

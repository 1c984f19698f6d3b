"""The singularity-free guiding vector field of a parametric path (Yao, de Marina, Lin, Cao, IEEE T-RO 2021,
arXiv 2012.01826), its course-rate, bank and vertical commands, vectorised over aircraft.

The path p = f(w) is lifted to one more dimension: with phi_i = p_i - f_i(w) (i = 1..n, n = 2 or 3) the
field in (p, l w) (l a length, ``scale_m``, so that every coordinate is in metres) is

    chi_i     = s f_i'(w) / l - k_i phi_i                      (i = 1..n)
    chi_{n+1} = s + sum_i k_i phi_i f_i'(w) / l - c             (c: the coordination term, 0 alone)

the paper's  wedge(grad phi_1 .. grad phi_n) - sum k_i phi_i grad phi_i  with its sign (-1)^n taken into
the direction s (+1: along increasing w). Its last component never vanishes together with the others
(chi_{1..n} = 0 forces phi_i = s f_i' / (k_i l), and then chi_{n+1} = s (1 + |f'|^2 / l^2) - c, which is not
0 while |c| < 1: the law's saturation), so the field has no singular point. The aircraft flies its horizontal direction at its ground speed V: w
moves at  w_dot = V chi_{n+1} / (l |chi_h|)  (chi_h = (chi_1, chi_2)), and the course at the rate of the
direction of chi_h along the motion (feed-forward, from the Jacobian of chi) plus kd times the sine of the
course error, the same law as the implicit field's (``autopilot.gvf``). The coordination term c of
distributed coordinated path following (Yao, de Marina, Sun, Cao, arXiv 2103.12372) is the formation law's
(``formation.laws.CoordinatedPathLaw``).

Vertical (3-D paths): the aircraft's climb is the field's vertical component V chi_3 / |chi_h|, handed to the
altitude hold as an altitude setpoint  h_sp = f_3(w) + V s f_3'(w) / (l |chi_h| k_h)  (k_h the hold's
altitude gain, 1/s): the hold then asks for  k_h (h_sp - h) = V chi_3 / |chi_h|  with the vertical gain
k_3 = k_h |chi_h| / V, which is the k_3 the w dynamics use. Conventions as ``autopilot.gvf``: ENU, the course
rate counter-clockwise positive, bank positive right wing down.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from autopilot.gvf import bank_command


@dataclass(frozen=True)
class ParametricParams:
    k_per_m: float  # k_1 = k_2, 1/m
    scale_m: float  # l: metres per unit of w in the extended coordinate
    kd: float  # 1/s, course-error feedback
    max_bank_rad: float
    direction: int  # s: +1 along increasing w, -1 along decreasing w
    altitude_gain: float = 0.6  # k_h of the altitude hold, 1/s (3-D paths)


def field(path, w, east_m, north_m, up_m, p: ParametricParams, c=0.0, k3=None):
    """The field (chi_e, chi_n, chi_u, chi_w) at the points (east, north, up) with their w; chi_u is 0 on a
    2-D path; k3: the vertical gain (default k)."""
    f0, f1, _ = path.evaluate(w)
    s, k, l = p.direction, p.k_per_m, p.scale_m
    k3 = k if k3 is None else k3
    phi_e, phi_n = east_m - f0[0], north_m - f0[1]
    chi_e = s * f1[0] / l - k * phi_e
    chi_n = s * f1[1] / l - k * phi_n
    dot = k * (phi_e * f1[0] + phi_n * f1[1])
    chi_u = np.zeros_like(chi_e)
    if path.dims == 3:
        phi_u = up_m - f0[2]
        chi_u = s * f1[2] / l - k3 * phi_u
        dot = dot + k3 * phi_u * f1[2]
    return chi_e, chi_n, chi_u, s + dot / l - c


@dataclass
class Commands:
    bank_rad: np.ndarray
    w_rate: np.ndarray  # dw/dt, 1/s
    alt_sp_m: np.ndarray | None  # 3-D paths: the altitude setpoint for the hold
    climb_mps: np.ndarray | None  # 3-D paths: the field's climb rate


def speed_ratio(c, direction: int, authority: float, up: float | None = None):
    """The airspeed factor of the coordination term: 1 - s c within [1 - authority, 1 + up] (up None: the
    authority; an aircraft ahead of its offsets, c s > 0, slows down)."""
    up = authority if up is None else up
    return np.clip(1.0 - direction * np.asarray(c, dtype=float), 1.0 - authority, 1.0 + up)


def commands(path, w, east_m, north_m, up_m, vel_e, vel_n, p: ParametricParams, c=0.0, ratio=1.0) -> Commands:
    """Bank, w rate and (3-D) altitude setpoint of aircraft at (east, north, up) with ground velocity
    (vel_e, vel_n) and virtual coordinate w, under the coordination term c; ratio: the airspeed factor the
    coordination set (``speed_ratio``), w moves at the ground speed without it, V / ratio: on the path
    w_dot = (V / ratio)(s - c) / |f'|, which is V / |f'| while 1 - s c is within the authority."""
    f0, f1, f2 = path.evaluate(w)
    dims = path.dims
    s, k, l = p.direction, p.k_per_m, p.scale_m
    v = np.sqrt(vel_e * vel_e + vel_n * vel_n)
    phi_e, phi_n = east_m - f0[0], north_m - f0[1]
    chi_e = s * f1[0] / l - k * phi_e
    chi_n = s * f1[1] / l - k * phi_n
    nh2 = chi_e * chi_e + chi_n * chi_n
    nh = np.sqrt(nh2)
    dot = k * (phi_e * f1[0] + phi_n * f1[1])
    alt_sp = climb = None
    if dims == 3:
        k3 = p.altitude_gain * nh / np.maximum(v, 1e-6)
        phi_u = up_m - f0[2]
        dot = dot + k3 * phi_u * f1[2]
        climb = v * (s * f1[2] / l - k3 * phi_u) / nh
        alt_sp = f0[2] + v * s * f1[2] / (l * nh * p.altitude_gain)
    chi_w = s + dot / l - c
    lw_dot = (v / ratio) * chi_w / nh  # d(l w)/dt
    # d chi_h / dt along the motion: -k p_dot + (s f'' / l^2 + k f' / l) d(l w)/dt
    a_e = s * f2[0] / (l * l) + k * f1[0] / l
    a_n = s * f2[1] / (l * l) + k * f1[1] / l
    dchi_e = -k * vel_e + a_e * lw_dot
    dchi_n = -k * vel_n + a_n * lw_dot
    feed_forward = (chi_e * dchi_n - chi_n * dchi_e) / nh2
    feedback = p.kd * (vel_e * chi_n - vel_n * chi_e) / (np.maximum(v, 1e-6) * nh)
    omega = feed_forward + feedback
    return Commands(bank_command(omega, v, p.max_bank_rad), lw_dot / l, alt_sp, climb)

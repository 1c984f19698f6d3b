"""Matching the kinematic model to the 6-DOF aircraft: the roll lag of the closed-loop wing.

Owns the identification of the first-order roll time constant tau that makes the kinematic
model's bank response look like the 6-DOF autopilot's: a bank step flown on the JSBSim wing, and a
least-squares fit of phi(t) = phi_c (1 - exp(-(t - t0) / tau)) (with a pure delay t0 for the servo).
"""

from __future__ import annotations

import math

import numpy as np
from scipy.optimize import least_squares

from experiments.simulation.config import Config


def bank_step_response(cfg: Config, bank_deg: float = 20.0, seconds: float = 3.0) -> tuple[np.ndarray, np.ndarray]:
    """Time (s) and bank (rad) of aircraft 0 of the 6-DOF fleet after a bank step at t = 0."""
    from experiments.simulation.vehicles import SixDofVehicles

    v = SixDofVehicles(cfg.model_copy(update={"model": "jsbsim"}))
    alt = np.array([a.alt_m for a in cfg.aircraft])
    speed = np.array([a.airspeed_mps for a in cfg.aircraft])
    n = v.n
    t, phi = [], []
    lead = int(round(0.5 / v.dt_s))  # half a second of level flight first
    for k in range(lead + int(round(seconds / v.dt_s))):
        cmd = math.radians(bank_deg) if k >= lead else 0.0
        v.step(np.full(n, cmd), alt, speed)
        if k >= lead:
            t.append((k + 1 - lead) * v.dt_s)
            phi.append(v.wings[0].sense()[6])  # roll, sampled at the control rate
    return np.array(t), np.array(phi)


def fit_roll_lag(cfg: Config, bank_deg: float = 20.0) -> float:
    """First-order time constant (s) of the 6-DOF bank response (delay included in the fit, then added)."""
    t, phi = bank_step_response(cfg, bank_deg)
    return fit_lag(t, phi, math.radians(bank_deg))


def fit_lag(t: np.ndarray, phi: np.ndarray, target: float) -> float:
    """First-order lag plus pure delay fitted to a bank step response, returned as their sum (s)."""

    def resid(x):
        tau, t0 = x
        return np.where(t > t0, target * (1.0 - np.exp(-(t - t0) / tau)), 0.0) - phi

    sol = least_squares(resid, x0=(0.2, 0.02), bounds=([0.01, 0.0], [2.0, 0.5]))
    tau, t0 = sol.x
    return float(tau + t0)  # a first-order lag with the same mean delay

"""A vehicle kind from outside the project: the kinematic model with a second-order roll response."""

import math

import numpy as np

from experiments.runfile import WIND_VARS
from experiments.simulation.vehicles import KinematicVehicles

ROLL_WN_RADPS, ROLL_ZETA = 8.0, 0.7


class SecondOrderRollVehicles(KinematicVehicles):
    """The unicycle fleet, its bank following the command through wn^2 / (s^2 + 2 zeta wn s + wn^2)
    (exact discretisation of the held command over each step), clipped to the bank limit."""

    kind = "kinematic_roll2"
    log_vars = {**WIND_VARS, "roll_rate_radps": ("rad s-1", "roll rate of the second-order bank response")}

    def __init__(self, cfg) -> None:
        super().__init__(cfg)
        self.max_bank_rad = math.radians(cfg.guidance.max_bank_deg)
        self.phi = np.zeros(self.n)
        self.p = np.zeros(self.n)
        a = np.array([[0.0, 1.0], [-ROLL_WN_RADPS**2, -2.0 * ROLL_ZETA * ROLL_WN_RADPS]])
        from scipy.linalg import expm

        big = np.zeros((3, 3))
        big[:2, :2], big[1, 2] = a * self.dt_s, ROLL_WN_RADPS**2 * self.dt_s
        e = expm(big)
        self._ad, self._bd = e[:2, :2], e[:2, 2]

    def step(self, bank_cmd_rad, alt_sp_m, airspeed_sp_mps) -> None:
        cmd = np.clip(bank_cmd_rad, -self.max_bank_rad, self.max_bank_rad)
        ad, bd = self._ad, self._bd
        self.phi, self.p = ad[0, 0] * self.phi + ad[0, 1] * self.p + bd[0] * cmd, \
            ad[1, 0] * self.phi + ad[1, 1] * self.p + bd[1] * cmd
        super().step(self.phi, alt_sp_m, airspeed_sp_mps)  # roll_tau_s 0: the fleet flies this bank

    def extras(self):
        return {**super().extras(), "roll_rate_radps": self.p}

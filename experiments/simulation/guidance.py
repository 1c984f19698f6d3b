"""The guidance block of the run: navigation estimate -> GVF -> bank command, on its own ticks.

Owns the GVF's settings from the config and which curve each aircraft tracks: the run's curve grown
by its u_r, or, on a circle, each aircraft's own centre and radius from the formation (R + u_r, or a
holding circle while it is away).

``guidance.phi: paparazzi`` flies each aircraft's circle as Paparazzi's ellipse with a = b = R + u_r (its
normalised function, its dimensionless gain ``ellipse_ke`` and its safe mode), ``paper`` the paper's circle.
"""

from __future__ import annotations

import numpy as np

from autopilot.curves import Circle
from autopilot.gvf import GVFParams, gvf_bank_on, paparazzi_circle_bank
from autopilot.navigation import Navigator
from experiments.simulation.config import Config


class Guidance:
    def __init__(self, cfg: Config, curve, navigator: Navigator) -> None:
        self.params = GVFParams(
            ke=cfg.guidance.ke,
            kd=cfg.guidance.kd,
            max_bank_rad=np.radians(cfg.guidance.max_bank_deg),
            direction=cfg.trajectory.direction_sign,
        )
        self.curve = curve
        self.per_aircraft_circle = isinstance(curve, Circle)
        self.navigator = navigator
        self.dt_s = cfg.step_s
        self.phi = cfg.guidance_phi
        ke_p = cfg.guidance.ellipse_ke
        self.ellipse_ke = cfg.guidance.ke * cfg.trajectory.reference_radius_m**2 if ke_p is None else ke_p

    def bank_command(self, tick: int, st, formation, last_bank_cmd_rad: np.ndarray) -> np.ndarray:
        """The bank each aircraft's GVF commands now, from its navigation estimate (which propagates its
        last fix along the turn it last commanded)."""
        e, n, ve, vn = self.navigator.estimate(tick * self.dt_s, last_bank_cmd_rad, st)
        if self.per_aircraft_circle:
            if self.phi == "paparazzi":
                return paparazzi_circle_bank(formation.target_e, formation.target_n, formation.target_r, e, n, ve, vn,
                                             self.ellipse_ke, self.params)
            target = Circle((formation.target_e, formation.target_n), formation.target_r)
            return gvf_bank_on(target, e, n, 0.0, ve, vn, self.params)
        return gvf_bank_on(self.curve, e, n, formation.u_r, ve, vn, self.params)

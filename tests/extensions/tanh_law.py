"""A formation law from outside the project: the consensus law with a smooth saturation."""

import numpy as np

from formation.laws import ConsensusLaw


class TanhLaw(ConsensusLaw):
    """u_i = -M tanh(s k sum_j wrap(theta_i - theta_j - delta_ij) / M): the paper's law for small errors,
    bounded by M = max_radius_change_m without a corner (it never reaches M)."""

    name = "tanh"
    predictions_apply = False  # the staleness model and the rates are linearised about the clipped law

    def radius_correction(self, theta_i, theta_j, offset_rad, owner, n):
        total = np.bincount(owner, self.errors(theta_i, theta_j, offset_rad), n) if len(owner) else np.zeros(n)
        m = self.settings.max_radius_change_m
        return -m * np.tanh(self.settings.direction * self.settings.gain_m_per_rad * total / m)

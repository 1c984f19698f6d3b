"""Formation laws: the rule that turns the phase errors an aircraft sees into its radius correction u_r.

Owns the ``FormationLaw`` contract, the paper's law (``ConsensusLaw``, eq. 10 with the sign of the
direction of travel) and the registry ``LAWS`` that a config's ``formation.law`` names. One law object
serves both forms of the formation: the on-board node (``formation.node``) hands it the rows of its own
neighbour table, the matrix form (``formation.consensus``) every aircraft's rows at once; the same
inputs give the same u_r, bit for bit, in both.

A new law is one class and one line: implement ``radius_correction`` (and say whether the linear
predictions hold for it), then ``LAWS["name"] = MyLaw``; ``formation.law: name`` selects it.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar, Protocol

import numpy as np

from fdm.earth import wrap_pi


@dataclass(frozen=True)
class LawSettings:
    direction: int  # s: +1 clockwise, -1 counter-clockwise (the direction of travel)
    gain_m_per_rad: float  # k, metres of radius per radian (of the equal-length circle on other curves)
    max_radius_change_m: float  # the saturation |u_r| <= this


class FormationLaw(Protocol):
    """The radius correction of aircraft from the phases they hold of themselves and their neighbours.

    ``radius_correction(theta_i, theta_j, offset_rad, owner, n)`` takes one row per (aircraft,
    neighbour) pair: the aircraft's own phase theta_i (rad), the neighbour's phase as that aircraft
    holds it theta_j (rad), the desired offset theta_i - theta_j (rad, from the aircraft's side), and the
    index 0..n-1 of the aircraft the row belongs to (``owner``, ascending is not required). It returns
    u_r (m) for each of the n aircraft; an aircraft with no row gets what the law gives an empty sum.
    Rows of one aircraft are combined in the order given (the node gives its table's order).

    ``predictions_apply``: True when the linearised rates V k lambda(B^T B) / R^2 and the staleness
    bias (``formation.staleness``) describe this law near the formation; metrics skip them otherwise.
    """

    name: ClassVar[str]
    predictions_apply: ClassVar[bool]

    def __init__(self, settings: LawSettings) -> None: ...

    def radius_correction(self, theta_i, theta_j, offset_rad, owner, n: int) -> np.ndarray: ...


class ConsensusLaw:
    """The paper's law: u_i = sat(-s k sum_j wrap(theta_i - theta_j - delta_ij)), saturated at max_radius_change_m.

    Eq. 10 as printed (u = k B z) is this law for counter-clockwise travel only (s = -1); with s the
    direction of travel an aircraft ahead gets a larger radius and falls back either way."""

    name: ClassVar[str] = "paper"
    predictions_apply: ClassVar[bool] = True

    def __init__(self, settings: LawSettings) -> None:
        self.settings = settings
        self._minus_sk = -settings.direction * settings.gain_m_per_rad

    def errors(self, theta_i, theta_j, offset_rad) -> np.ndarray:
        """The phase error of each row (rad): wrap(theta_i - theta_j - delta_ij)."""
        return wrap_pi(np.asarray(theta_i) - theta_j - offset_rad)

    def saturate(self, u) -> np.ndarray:
        m = self.settings.max_radius_change_m
        return np.clip(u, -m, m)

    def radius_correction(self, theta_i, theta_j, offset_rad, owner, n: int) -> np.ndarray:
        total = np.bincount(owner, self.errors(theta_i, theta_j, offset_rad), n) if len(owner) else np.zeros(n)
        return self.saturate(self._minus_sk * total)


# config name -> law class; formation.law's allowed values are these keys
LAWS: dict[str, type[FormationLaw]] = {ConsensusLaw.name: ConsensusLaw}

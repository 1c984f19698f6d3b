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
    ``saturates``: True when |u_r| <= max_radius_change_m always. ``node``: the on-board node that flies
    the law, ``"standard"`` (``formation.node.FormationNode``, the paper's Algorithm 1) or ``"paparazzi"``
    (``formation.paparazzi.PaparazziNode``, the dcf module's table, clock and broadcast).
    """

    name: ClassVar[str]
    predictions_apply: ClassVar[bool]
    saturates: ClassVar[bool]
    node: ClassVar[str]

    def __init__(self, settings: LawSettings) -> None: ...

    def radius_correction(self, theta_i, theta_j, offset_rad, owner, n: int) -> np.ndarray: ...


class ConsensusLaw:
    """The paper's law: u_i = sat(-s k sum_j wrap(theta_i - theta_j - delta_ij)), saturated at max_radius_change_m.

    Eq. 10 as printed (u = k B z) is this law for counter-clockwise travel only (s = -1); with s the
    direction of travel an aircraft ahead gets a larger radius and falls back either way."""

    name: ClassVar[str] = "paper"
    predictions_apply: ClassVar[bool] = True
    saturates: ClassVar[bool] = True
    node: ClassVar[str] = "standard"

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
        # one node's rows as floats: the same sums, without arrays; only for the paper's own row error
        # (a subclass that changes ``errors`` alone must fly its errors on board too)
        if n == 1 and isinstance(theta_j, list) and type(self).errors is ConsensusLaw.errors:
            total = 0.0
            for ti, tj, d in zip(theta_i, theta_j, offset_rad):
                total += wrap_pi(ti - tj - d)
            m, u = self.settings.max_radius_change_m, self._minus_sk * total
            return [min(max(u, -m), m)]
        total = np.bincount(owner, self.errors(theta_i, theta_j, offset_rad), n) if len(owner) else np.zeros(n)
        return self.saturate(self._minus_sk * total)


# config name -> law class; formation.law's allowed values are these keys
LAWS: dict[str, type[FormationLaw]] = {ConsensusLaw.name: ConsensusLaw}


class PaparazziLaw:
    """Paparazzi's on-board law (its airborne dcf module), as the module computes it.

    Per row, in single precision: e = atan2f(sin(theta_i - theta_j), cos(theta_i - theta_j)) - delta,
    the angle difference wrapped from the sines and cosines of both phases and the desired offset
    subtracted after the wrap (e is not wrapped again: beyond pi the aircraft goes the long way round);
    u = -s k sum_j e, summed in float32 in the rows' order, with no clip (max_radius_change_m is not used;
    the only bound is the GVF's safe mode). delta here is the module's s sigma.

    What the module does on the air and in its table (int16 phases truncated toward zero, the
    receiver-clock timeout in integer ms, the four slots, the boot window, the ground's registrations,
    the broadcast schedule) is the node's: ``formation.paparazzi.PaparazziNode``, named by ``node``.
    """

    name: ClassVar[str] = "paparazzi"
    # near the formation (no row's e beyond pi, u_r within the paper's clip) this is the paper's law without
    # phase prediction: its linear rates hold, and the staleness bias of unpredicted phases (the node predicts
    # nothing); far from it (the long way round, u_r past the clip, safe mode) neither describes it
    predictions_apply: ClassVar[bool] = True
    saturates: ClassVar[bool] = False  # |u_r| is not bounded by max_radius_change_m
    node: ClassVar[str] = "paparazzi"  # the on-board node that flies it (formation.paparazzi)

    def __init__(self, settings: LawSettings) -> None:
        self.settings = settings
        self._factor = np.float32(-settings.direction) * np.float32(settings.gain_m_per_rad)

    def errors(self, theta_i, theta_j, offset_rad) -> np.ndarray:
        """The module's phase error of each row (rad, float32): not wrapped after the offset."""
        t1 = np.asarray(theta_i, dtype=np.float32)
        t2 = np.asarray(theta_j, dtype=np.float32)
        c1, s1, c2, s2 = np.cos(t1), np.sin(t1), np.cos(t2), np.sin(t2)
        return np.arctan2(c2 * s1 - s2 * c1, c1 * c2 + s1 * s2) - np.asarray(offset_rad, dtype=np.float32)

    def radius_correction(self, theta_i, theta_j, offset_rad, owner, n: int) -> np.ndarray:
        total = np.zeros(n, dtype=np.float32)
        if len(owner):
            np.add.at(total, np.asarray(owner, dtype=np.intp), self.errors(theta_i, theta_j, offset_rad))
        return (total * self._factor).astype(np.float64)


LAWS[PaparazziLaw.name] = PaparazziLaw


class CoordinatedPathLaw(ConsensusLaw):
    """Distributed coordinated path following (Yao, de Marina, Sun, Cao, arXiv 2103.12372) on the virtual
    coordinate w of the parametric field (guidance.field: parametric):

        c_i = sat(k_c sum_j wrap(w_i - w_j - delta_ij)),  |c_i| <= max_coordination (< 1)

    the coordination term the field subtracts from its last component (``autopilot.gvf_parametric``): an
    aircraft ahead of its offsets (c_i > 0, either direction of travel) slows its w, and the field then
    takes it off the path to the inside or the outside until it has fallen back. The paper's law is the
    unsaturated, unwrapped sum; here the error is wrapped to (-pi, pi] (every path of autopilot.paths
    closes after 2 pi of w: an offset of a whole lap is no offset) and saturated so that the field keeps
    no singular point. The rows are the node's own w, its neighbours' as it holds them and the offsets,
    as for the phase law; ``settings.gain_m_per_rad`` is k_c (per radian of w) and
    ``settings.max_radius_change_m`` the saturation: the output is c_i (dimensionless), not metres.

    The paper's rate k_c lambda(L) is that of robots whose speed follows the field; a fixed wing holds its
    airspeed, w's consensus acts through the path deviation it causes, and the paper gives no rate for
    that: ``predictions_apply`` is False (summary.json reports the measured rates only).
    """

    name: ClassVar[str] = "cpf"
    predictions_apply: ClassVar[bool] = False
    saturates: ClassVar[bool] = True
    node: ClassVar[str] = "standard"
    acts_on: ClassVar[str] = "w"  # the virtual coordinate (other laws: "radius", u_r in metres)

    def __init__(self, settings: LawSettings) -> None:
        super().__init__(settings)
        self._minus_sk = settings.gain_m_per_rad  # + k_c whatever the direction: the field's sign carries s


LAWS[CoordinatedPathLaw.name] = CoordinatedPathLaw

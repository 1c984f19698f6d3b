"""The on-board formation node of one aircraft (paper Section 4, Table 1, Algorithm 1).

Owns one aircraft's neighbour table {neighbour id -> last theta_j, desired offset, time received},
the periodic task that turns it into the radius correction u_r, and the messages the aircraft sends
(its phase, join and leave requests). A node knows its own id, its settings, its own sensed state
and what arrives in its inbox: no fleet, no runner, no true state. Never imports ``fdm`` or
``experiments``; the radio (``formation.radio``) is its only link to other aircraft.

The law, per aircraft: u_i = -s k sum_j wrap(theta_i - theta_j - delta_ij), saturated, where delta_ij
is z* of the edge (i, j) seen from i (z*_k if i is the tail of edge k, -z*_k if it is the head). Summed
over the aircraft this is the matrix form -s k B wrap(B^T theta - z*).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from enum import Enum


class Kind(str, Enum):
    THETA = "theta"  # "my phase is theta, measured at stamp_s"
    JOIN = "join"  # "register me in your table, with this offset (from my side)"
    LEAVE = "leave"  # "delete me from your table"


@dataclass(frozen=True, slots=True)
class Message:
    src: int
    dst: int
    kind: Kind
    stamp_s: float  # GPS time of the measurement (THETA) or of sending
    theta_rad: float = 0.0
    offset_rad: float = 0.0  # JOIN: desired theta_src - theta_dst


@dataclass(frozen=True)
class NodeSettings:
    center_en_m: tuple[float, float]
    radius_m: float  # nominal R
    direction: int  # s: +1 clockwise, -1 counter-clockwise
    gain_m_per_rad: float
    max_radius_change_m: float
    timeout_s: float = 2.0  # the paper's 2 s
    send_requires_fix: bool = True  # the paper: transmit only with a 3D fix
    predict_phase: bool = True  # advance a neighbour's phase by its age at the nominal orbital rate
    # a closed curve (autopilot.curves: phase_rad, orbital_rate_rps) whose arc-length phase replaces the
    # polar angle; None: the circle of center_en_m and radius_m
    curve: object = None


@dataclass
class NeighbourEntry:
    """A row of Table 1."""

    offset_rad: float  # delta_ij: desired theta_i - theta_j
    theta_rad: float | None = None
    stamp_s: float = -math.inf  # GPS time of theta_j
    received_s: float = -math.inf  # local time the row was last refreshed


@dataclass(frozen=True)
class OwnSense:
    """What the aircraft senses of itself at the task: its latest GPS fix and airspeed."""

    east_m: float
    north_m: float
    fix_time_s: float  # GPS time at which that position was valid
    fix: bool
    airspeed_mps: float


@dataclass
class TaskOutput:
    u_r_m: float
    radius_m: float
    used: int  # neighbours heard within the timeout
    outbox: list[Message] = field(default_factory=list)


def _wrap(a: float) -> float:
    return (a + math.pi) % (2.0 * math.pi) - math.pi


class FormationNode:
    def __init__(self, node_id: int, settings: NodeSettings, neighbours: dict[int, float]) -> None:
        """neighbours: the configured neighbour ids with the desired offset theta_i - theta_j of each."""
        self.id = int(node_id)
        self.settings = settings
        self.table: dict[int, NeighbourEntry] = {j: NeighbourEntry(float(d)) for j, d in neighbours.items()}
        self.neighbour_ids = tuple(sorted(neighbours))  # who this aircraft sends its phase to
        self._offsets = dict(neighbours)
        self.u_r_m = 0.0
        self.theta_rad: float | None = None

    # --- first process: keep the table updated as messages arrive ---
    def receive(self, msg: Message, now_s: float) -> None:
        if msg.dst != self.id:
            return
        if msg.kind is Kind.THETA:
            row = self.table.get(msg.src)
            if row is None or msg.stamp_s < row.stamp_s:
                return  # not a registered neighbour, or older than what we hold (reordered)
            row.theta_rad, row.stamp_s, row.received_s = msg.theta_rad, msg.stamp_s, now_s
        elif msg.kind is Kind.JOIN:
            # the sender's offset is theta_src - theta_self; ours is the opposite
            self.table[msg.src] = NeighbourEntry(-msg.offset_rad)
            if msg.src not in self.neighbour_ids:
                self.neighbour_ids = tuple(sorted((*self.neighbour_ids, msg.src)))
                self._offsets[msg.src] = -msg.offset_rad
        elif msg.kind is Kind.LEAVE:
            self.table.pop(msg.src, None)
            if msg.src in self.neighbour_ids:
                self.neighbour_ids = tuple(j for j in self.neighbour_ids if j != msg.src)
                self._offsets.pop(msg.src, None)

    def fresh(self, now_s: float) -> list[int]:
        """Neighbours whose phase arrived within the timeout."""
        limit = self.settings.timeout_s
        return [j for j, row in self.table.items() if row.theta_rad is not None and now_s - row.received_s <= limit]

    # --- second process: the periodic task of Algorithm 1 ---
    def periodic(self, now_s: float, own: OwnSense) -> TaskOutput:
        st = self.settings
        if st.curve is None:
            theta_i = math.atan2(own.north_m - st.center_en_m[1], own.east_m - st.center_en_m[0])
            # nominal orbital rate: theta decreases when circling clockwise
            rate = -st.direction * own.airspeed_mps / st.radius_m
        else:  # arc-length phase on the curve, 2 pi V / L
            theta_i = float(st.curve.phase_rad(own.east_m, own.north_m))
            rate = -st.direction * st.curve.orbital_rate_rps(own.airspeed_mps)
        self.theta_rad = theta_i
        theta_now = theta_i + rate * (now_s - own.fix_time_s) if st.predict_phase else theta_i
        total, used = 0.0, 0
        for j in self.fresh(now_s):
            row = self.table[j]
            theta_j = row.theta_rad
            if st.predict_phase:
                theta_j += rate * (now_s - row.stamp_s)
            total += _wrap(theta_now - theta_j - row.offset_rad)
            used += 1
        u = -st.direction * st.gain_m_per_rad * total
        u = min(max(u, -st.max_radius_change_m), st.max_radius_change_m)
        self.u_r_m = u
        out = TaskOutput(u, st.radius_m + u, used)
        if own.fix or not st.send_requires_fix:
            out.outbox = [Message(self.id, j, Kind.THETA, own.fix_time_s, theta_i) for j in self.neighbour_ids]
        return out

    def join_messages(self, now_s: float) -> list[Message]:
        """Ask each configured neighbour to (re-)register this aircraft."""
        return [Message(self.id, j, Kind.JOIN, now_s, offset_rad=self._offsets[j]) for j in self.neighbour_ids]

    def leave_messages(self, now_s: float) -> list[Message]:
        return [Message(self.id, j, Kind.LEAVE, now_s) for j in self.neighbour_ids]

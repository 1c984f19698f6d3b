"""The on-board formation node of one aircraft (paper Section 4, Table 1, Algorithm 1).

Owns one aircraft's neighbour table {neighbour id -> last theta_j, desired offset, time received},
the periodic task that turns it into the radius correction u_r, and the messages the aircraft sends
(its phase, join and leave requests). A node knows its own id, its settings, its own sensed state
and what arrives in its inbox: no fleet, no runner, no true state. Never imports ``fdm`` or
``experiments``; the radio (``formation.radio``) is its only link to other aircraft.

The law is an object (``formation.laws``; the paper's by default: u_i = -s k sum_j wrap(theta_i -
theta_j - delta_ij), saturated, where delta_ij is z* of the edge (i, j) seen from i, z*_k if i is the
tail of edge k and -z*_k if it is the head). The node hands it the rows of its table; the matrix form
(``formation.consensus``) hands the same law every aircraft's rows, and gets the same u_r.

What the node knows of time and phase: its own GPS fix (position, ground velocity, GPS time of the
fix), its sensed airspeed, and the messages, which carry the GPS time of the fix they report. With
``predict_phase`` the node advances its own phase and each neighbour's to the task time, at the
sender's phase rate (``phase_rate: sender``, carried in the THETA message and computed by the sender
from its own GPS ground velocity) or at the still-air rate -s V / R from its own sensed airspeed
(``still_air``). The phase is computed from a position and the curve in one place (``phase_of``,
``phase_rate_of``), so another curve changes only those two.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from enum import Enum


from formation.laws import ConsensusLaw, FormationLaw, LawSettings, wrap_pi


class Kind(str, Enum):
    THETA = "theta"  # "my phase is theta (and it moves at rate), measured at stamp_s"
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
    rate_radps: float = 0.0  # THETA: the sender's phase rate, from its own GPS ground velocity


@dataclass(frozen=True)
class NodeSettings:
    center_en_m: tuple[float, float]
    radius_m: float  # nominal R
    direction: int  # s: +1 clockwise, -1 counter-clockwise
    gain_m_per_rad: float
    max_radius_change_m: float
    timeout_s: float = 2.0  # the paper's 2 s; also how old the node's own fix may be
    send_requires_fix: bool = True  # the paper: transmit only with a 3D fix
    predict_phase: bool = True  # advance phases by their age (own fix and neighbours') to the task time
    phase_rate: str = "sender"  # sender: each neighbour at the rate it sent; still_air: -s V_sensed / R
    phase_quantum_rad: float = 0.0  # resolution of theta on the air (Paparazzi: int16 tenths of a degree)
    # a closed curve (autopilot.curves: phase_rad, orbital_rate_rps) whose arc-length phase replaces the
    # polar angle; None: the circle of center_en_m and radius_m
    curve: object = None
    law: FormationLaw | None = None  # None: the paper's law (formation.laws.ConsensusLaw) with these settings


@dataclass
class NeighbourEntry:
    """A row of Table 1."""

    offset_rad: float  # delta_ij: desired theta_i - theta_j
    theta_rad: float | None = None
    stamp_s: float = -math.inf  # GPS time of theta_j
    received_s: float = -math.inf  # local time the row was last refreshed
    rate_radps: float = 0.0  # the neighbour's phase rate, as it sent it


@dataclass(frozen=True)
class OwnSense:
    """What the aircraft senses of itself at the task: its latest GPS fix and its airspeed."""

    east_m: float
    north_m: float
    fix_time_s: float  # GPS time at which that position was valid
    fix: bool
    airspeed_mps: float  # sensed (pitot)
    vel_e_mps: float = 0.0  # GPS ground velocity of the fix
    vel_n_mps: float = 0.0
    # law cpf (guidance.field parametric): the aircraft's own virtual coordinate w and its rate, valid at
    # fix_time_s (its guidance's last tick); they replace the phase of the position and its rate
    w: float | None = None
    w_rate: float = 0.0


@dataclass
class TaskOutput:
    u_r_m: float
    radius_m: float
    used: int  # neighbours heard within the timeout
    outbox: list[Message] = field(default_factory=list)


_RATE_STEP_S = 0.1  # a tenth of a second of the motion: well inside any curve's radius at 11 m/s


def _wrap(a: float) -> float:
    return float(wrap_pi(a))


def quantise(theta_rad: float, quantum_rad: float) -> float:
    """theta as it goes on the air: wrapped, rounded to the quantum (0: exact)."""
    if quantum_rad <= 0.0:
        return theta_rad
    return round(_wrap(theta_rad) / quantum_rad) * quantum_rad


class FormationNode:
    def __init__(self, node_id: int, settings: NodeSettings, neighbours: dict[int, float]) -> None:
        """neighbours: the configured neighbour ids with the desired offset theta_i - theta_j of each."""
        if settings.phase_rate not in ("sender", "still_air"):
            raise ValueError(f"phase_rate: sender or still_air, got {settings.phase_rate!r}")
        self.id = int(node_id)
        self.settings = settings
        self.table: dict[int, NeighbourEntry] = {j: NeighbourEntry(float(d)) for j, d in neighbours.items()}
        self.neighbour_ids = tuple(sorted(neighbours))  # who this aircraft sends its phase to
        self._offsets = dict(neighbours)
        self.u_r_m = 0.0
        self.theta_rad: float | None = None
        self._joining: set[int] = set()  # neighbours asked to register us whose phase we have not heard since
        self._join_since_s = -math.inf
        self.law = settings.law if settings.law is not None else ConsensusLaw(
            LawSettings(settings.direction, settings.gain_m_per_rad, settings.max_radius_change_m))

    # --- the phase from the aircraft's own position and the curve (a circle here) ---
    def phase_of(self, east_m: float, north_m: float) -> float:
        curve = self.settings.curve
        if curve is not None:  # arc-length phase 2 pi s / L on the curve
            return float(curve.phase_rad(east_m, north_m))
        c = self.settings.center_en_m
        return math.atan2(north_m - c[1], east_m - c[0])

    def still_air_rate(self, airspeed_mps: float) -> float:
        """The nominal orbital rate at this airspeed: theta decreases when circling clockwise (rad/s)."""
        st = self.settings
        if st.curve is not None:
            return -st.direction * st.curve.orbital_rate_rps(airspeed_mps)
        return -st.direction * airspeed_mps / st.radius_m

    def phase_rate_of(self, east_m: float, north_m: float, vel_e_mps: float, vel_n_mps: float) -> float:
        """d theta / dt of a point moving at this ground velocity (rad/s)."""
        if self.settings.curve is not None:  # along a curve: the phase change over a short step of the motion
            h = _RATE_STEP_S
            ahead = self.phase_of(east_m + vel_e_mps * h, north_m + vel_n_mps * h)
            return _wrap(ahead - self.phase_of(east_m, north_m)) / h
        c = self.settings.center_en_m
        de, dn = east_m - c[0], north_m - c[1]
        r2 = de * de + dn * dn
        return (de * vel_n_mps - dn * vel_e_mps) / r2 if r2 > 0.0 else 0.0

    # --- first process: keep the table updated as messages arrive ---
    def receive(self, msg: Message, now_s: float) -> None:
        if msg.dst != self.id:
            return
        if msg.kind is Kind.THETA:
            row = self.table.get(msg.src)
            if row is None or msg.stamp_s < row.stamp_s:
                return  # not a registered neighbour, or older than what we hold (reordered)
            row.theta_rad, row.stamp_s, row.received_s = msg.theta_rad, msg.stamp_s, now_s
            row.rate_radps = msg.rate_radps
        elif msg.kind is Kind.JOIN:
            # the sender's offset is theta_src - theta_self; ours is the opposite. A repeated JOIN
            # (its first one arrived, our answer was lost) keeps the row it already has.
            row = self.table.get(msg.src)
            if row is None:
                self.table[msg.src] = NeighbourEntry(-msg.offset_rad)
            else:
                row.offset_rad = -msg.offset_rad
            if msg.src not in self.neighbour_ids:
                self.neighbour_ids = tuple(sorted((*self.neighbour_ids, msg.src)))
            self._offsets[msg.src] = -msg.offset_rad
        elif msg.kind is Kind.LEAVE:
            self.table.pop(msg.src, None)
            self._joining.discard(msg.src)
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
        joins = self._pending_joins(now_s)
        if not now_s - own.fix_time_s <= st.timeout_s:  # no fix, or too old: no phase of our own to compare
            self.u_r_m = 0.0
            return TaskOutput(0.0, st.radius_m, 0, joins)
        if own.w is None:
            theta_i = self.phase_of(own.east_m, own.north_m)
            rate_i = self.phase_rate_of(own.east_m, own.north_m, own.vel_e_mps, own.vel_n_mps)
            still_air = self.still_air_rate(own.airspeed_mps)
        else:  # the virtual coordinate: its own rate either way (no still-air rate of w)
            theta_i, rate_i = own.w, own.w_rate
            still_air = rate_i
        self.theta_rad = theta_i
        sender = st.phase_rate == "sender"
        theta_now = theta_i
        if st.predict_phase:
            theta_now += (rate_i if sender else still_air) * (now_s - own.fix_time_s)
        theta_js, offsets = [], []
        for j in self.fresh(now_s):
            row = self.table[j]
            theta_j = row.theta_rad
            if st.predict_phase:
                theta_j += (row.rate_radps if sender else still_air) * (now_s - row.stamp_s)
            theta_js.append(theta_j)
            offsets.append(row.offset_rad)
        used = len(theta_js)
        u = float(self.law.radius_correction([theta_now] * used, theta_js, offsets, [0] * used, 1)[0])
        self.u_r_m = u
        out = TaskOutput(u, st.radius_m + u, used, joins)
        if own.fix or not st.send_requires_fix:
            on_air = quantise(theta_i, st.phase_quantum_rad)
            out.outbox += [Message(self.id, j, Kind.THETA, own.fix_time_s, on_air, rate_radps=rate_i)
                           for j in self.neighbour_ids]
        return out

    def join_messages(self, now_s: float) -> list[Message]:
        """Ask each configured neighbour to (re-)register this aircraft; the periodic task repeats the
        request to each neighbour until a phase from it arrives (the neighbour's answer)."""
        self._joining = set(self.neighbour_ids)
        self._join_since_s = now_s
        return [Message(self.id, j, Kind.JOIN, now_s, offset_rad=self._offsets[j]) for j in self.neighbour_ids]

    def _pending_joins(self, now_s: float) -> list[Message]:
        heard = {j for j in self._joining if j in self.table and self.table[j].received_s >= self._join_since_s}
        self._joining -= heard
        return [Message(self.id, j, Kind.JOIN, now_s, offset_rad=self._offsets[j])
                for j in sorted(self._joining) if j in self._offsets]

    def leave_messages(self, now_s: float) -> list[Message]:
        self._joining.clear()
        return [Message(self.id, j, Kind.LEAVE, now_s) for j in self.neighbour_ids]

"""The on-board node of Paparazzi's airborne dcf module, as it behaves (formation law ``paparazzi``).

Our own statement of what the module does, written from reading it; the law's arithmetic is
``formation.laws.PaparazziLaw``. The node owns what the module does around the law:

- a table of ``max_neighbors`` slots (4), each an id (-1: empty), the neighbour's phase and the desired
  offset sigma as int16 tenths of a degree, and the receiver's clock (ms) at the last receipt. The
  slots start zeroed (phase 0, receipt time 0) with every id -1;
- the table is set from the ground (``RegTable``, the DCF_REG_TABLE message): a known id gets the new
  sigma; a new id takes the first empty slot and keeps that slot's old phase and receipt time; with no
  empty slot the registration is dropped without a word; ``nei_id`` 0 sets every id to -1 and leaves
  the phases, offsets and times in the slots;
- a received phase goes to the first slot with the sender's id, whatever its age or order (the last
  to arrive wins): stored as int16(theta 1800 / pi), truncated toward zero, and the slot's time is
  the receiver's clock at arrival;
- the periodic task: the own phase atan2f(y - yc, x - xc) from the position estimate (single
  precision, not quantised, no fix condition); every slot with an id whose age now - last receipt
  (integer ms, the receiver's clock since boot) is at most ``timeout_ms`` is a row of the law. A
  registered row never heard counts, with phase 0, while the clock is within the timeout of boot;
- after the law, when now - last transmission > ``broadtime_ms`` (strictly), the own phase (float32)
  goes to every slot's id and the transmission time is now (the module sends only in AUTO2: here,
  whenever the formation task runs).

The radius flown is R + u in float32 (``TaskOutput.radius_m``); the safe mode (a radius under 1 m
flies 60 m) is the guidance's (``autopilot.gvf.paparazzi_circle_eval``). The module has no join or
leave messages: ``join_messages`` and ``leave_messages`` send nothing.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from formation.laws import FormationLaw, LawSettings, PaparazziLaw
from formation.node import Kind, Message, OwnSense, TaskOutput

EMPTY = -1  # a slot's id when it holds no neighbour
_UINT32 = 0xFFFFFFFF
_F1800 = np.float32(1800.0)


def to_int16(value: float) -> int:
    """C's conversion of a double to int16: truncation toward zero (the values here are within range)."""
    v = math.trunc(value)
    if not -32768 <= v <= 32767:
        raise OverflowError(f"{value} does not fit an int16")
    return v


def phase_to_table(theta_f32: float) -> int:
    """A received phase (the float32 on the air) as the table stores it: int16 of theta * 1800 / pi,
    the product in float32 and the quotient in double, truncated toward zero."""
    return to_int16(float(np.float32(theta_f32) * _F1800) / math.pi)


def table_to_rad(tenths: int) -> float:
    """An int16 tenth of a degree as the task reads it: the double tenths * pi / 1800 rounded to float32."""
    return float(np.float32(tenths * math.pi / 1800.0))


def sigma_of_degrees(sigma_deg: float) -> int:
    """The desired offset as the ground station puts it in DCF_REG_TABLE (int16 tenths of a degree)."""
    return to_int16(round(sigma_deg * 10.0))


@dataclass(frozen=True)
class RegTable:
    """DCF_REG_TABLE from the ground: for aircraft ``ac_id``, register ``nei_id`` with ``desired_sigma``
    (int16 tenths of a degree); ``nei_id`` 0 clears the ids of the whole table."""

    ac_id: int
    nei_id: int
    desired_sigma: int = 0


@dataclass(frozen=True)
class PaparazziSettings:
    center_en_m: tuple[float, float]  # the circle's waypoint
    radius_m: float  # DCF_RADIUS: the nominal R
    direction: int  # gvf s: +1 clockwise, -1 counter-clockwise
    gain_m_per_rad: float = 10.0  # DCF_GAIN_K
    timeout_ms: int = 1500  # DCF_TIMEOUT
    broadtime_ms: int = 200  # DCF_BROADTIME
    max_neighbors: int = 4  # DCF_MAX_NEIGHBORS
    boot_s: float = 0.0  # the time (in the caller's clock) at which the autopilot powered up: its clock's zero
    law: FormationLaw | None = None  # None: PaparazziLaw with these settings


@dataclass
class Slot:
    id: int = EMPTY
    theta: int = 0  # int16 tenths of a degree
    sigma: int = 0  # int16 tenths of a degree
    last_ms: int = 0  # the receiver's clock at the last receipt (uint32 ms)


@dataclass
class PaparazziNode:
    """One aircraft's dcf module: ``register`` (from the ground), ``receive`` (THETA from the radio),
    ``periodic`` (the task), all with the caller's time in seconds; the node reads its own clock from it."""

    node_id: int
    settings: PaparazziSettings
    slots: list[Slot] = field(init=False)
    last_transmission_ms: int = field(init=False, default=0)
    theta_rad: float | None = field(init=False, default=None)
    u_r_m: float = field(init=False, default=0.0)

    def __post_init__(self) -> None:
        st = self.settings
        self.id = int(self.node_id)
        self.slots = [Slot() for _ in range(st.max_neighbors)]
        self.law = st.law if st.law is not None else PaparazziLaw(
            LawSettings(st.direction, st.gain_m_per_rad, math.inf))

    # --- the clock: ms since boot, as get_sys_time_msec ---
    def clock_ms(self, now_s: float) -> int:
        return int(math.floor((now_s - self.settings.boot_s) * 1000.0 + 1e-6)) & _UINT32

    @property
    def neighbour_ids(self) -> tuple[int, ...]:
        """The ids in the table, in slot order (who this aircraft sends its phase to)."""
        return tuple(s.id for s in self.slots if s.id != EMPTY)

    # --- the ground's registrations ---
    def register(self, msg: RegTable) -> None:
        if msg.ac_id != self.id:
            return
        if msg.nei_id == 0:
            for s in self.slots:
                s.id = EMPTY
            return
        for s in self.slots:
            if s.id == msg.nei_id:
                s.sigma = msg.desired_sigma
                return
        for s in self.slots:
            if s.id == EMPTY:
                s.id, s.sigma = msg.nei_id, msg.desired_sigma
                return
        # no empty slot: dropped

    # --- the radio ---
    def receive(self, msg: Message, now_s: float) -> None:
        if msg.dst != self.id or msg.kind is not Kind.THETA:
            return  # the module has no join or leave messages
        for s in self.slots:
            if s.id == msg.src:
                s.last_ms = self.clock_ms(now_s)
                s.theta = phase_to_table(msg.theta_rad)
                return

    def rows(self, now_ms: int) -> list[Slot]:
        """The slots the task uses now: an id, and heard within the timeout (receiver's clock, ms)."""
        limit = self.settings.timeout_ms
        return [s for s in self.slots if s.id != EMPTY and ((now_ms - s.last_ms) & _UINT32) <= limit]

    def fresh(self, now_s: float) -> list[int]:
        return [s.id for s in self.rows(self.clock_ms(now_s))]

    # --- the periodic task ---
    def periodic(self, now_s: float, own: OwnSense) -> TaskOutput:
        st = self.settings
        f32 = np.float32
        theta = np.arctan2(f32(own.north_m) - f32(st.center_en_m[1]), f32(own.east_m) - f32(st.center_en_m[0]))
        self.theta_rad = float(theta)
        now = self.clock_ms(now_s)
        used = self.rows(now)
        theta_j = np.array([table_to_rad(s.theta) for s in used], dtype=float)
        offsets = np.array([st.direction * table_to_rad(s.sigma) for s in used], dtype=float)  # s sigma
        n = len(used)
        u = float(self.law.radius_correction(np.full(n, self.theta_rad), theta_j, offsets, np.zeros(n, dtype=np.intp), 1)[0])
        self.u_r_m = u
        out = TaskOutput(u, float(f32(st.radius_m) + f32(u)), n)
        if ((now - self.last_transmission_ms) & _UINT32) > st.broadtime_ms:
            out.outbox += [Message(self.id, j, Kind.THETA, own.fix_time_s, self.theta_rad) for j in self.neighbour_ids]
            self.last_transmission_ms = now
        return out

    def join_messages(self, now_s: float) -> list[Message]:
        return []

    def leave_messages(self, now_s: float) -> list[Message]:
        return []

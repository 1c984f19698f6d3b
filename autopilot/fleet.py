"""The autopilot of every wing of a run in one call per control tick: ``autopilot.loops`` over the fleet.

Owns the fleet form of ``Autopilot``: the designed gains of each wing as one row of constants, the loops'
state as one row per wing, and the calls of the compiled loop code (``autopilot.kernels``, the one array
implementation of the loops and of ``mix_elevons``). Works on sensed values only (``FleetSense``: what
``autopilot.sensors.AttitudeSensors`` hands out), or on the truth and this tick's noise draws
(``sense_update``: the sensors' arithmetic in the same compiled call).

Every result equals, bit for bit, what one ``Autopilot`` per wing returns for the same inputs
(autopilot/kernels.py says how; tests/test_fleet_autopilot.py checks it against autopilot/loops.py).

Two forms of the same call: ``update`` (arrays in, ``FleetCommand`` out) and ``update_rows`` (plain-float
rows in and out, for callers that hold rows: ``AttitudeSensors.sense_rows``, ``WingFleet.fly_rows``).
``backend`` is kept for the callers that pick their I/O form by it: ``scalar`` (the default below
``SCALAR_BELOW`` wings) says the vehicle's tick is cheaper in plain floats around the call, ``numpy`` in
arrays; the loops themselves run in the same compiled code either way.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from autopilot.loops import TECS, Autopilot, Gains
from fdm.earth import G0_MPS2

# autopilot.kernels (numba, its compiled code from the on-disk cache) is imported on first use: every run
# imports this module (autopilot.sensors does), only the 6-DOF models fly the loops

# below this many wings a vehicle keeps its tick in plain floats around the compiled loops (the array
# conversions' fixed cost loses on a few wings; bench/bench_fleet_autopilot.py)
SCALAR_BELOW = 56


@dataclass(frozen=True)
class TecsSettings:
    """What ``TECS`` is built from besides the gains (autopilot/loops.py)."""

    a_v2: float  # m/s^2 of airspeed rate per unit throttle (PlantCoefficients.a_v2)
    altitude_wn: float  # 1/s: the height error closes at this rate (k_h)
    speed_wn: float  # 1/s (k_v)
    max_climb_mps: float = 2.5


@dataclass(frozen=True)
class FleetSense:
    """The sensed values the autopilot flies on, one element per wing (noise and biases included)."""

    phi_rad: np.ndarray  # bank, positive right wing down
    theta_rad: np.ndarray  # pitch, positive nose up
    p_radps: np.ndarray  # body rates
    q_radps: np.ndarray
    r_radps: np.ndarray
    alt_m: np.ndarray  # height (baro)
    airspeed_mps: np.ndarray
    climb_rate_mps: np.ndarray  # vertical speed, positive up


@dataclass(frozen=True)
class FleetCommand:
    """One tick's commands, one element per wing: the loops' outputs and their elevon mix."""

    elevator: np.ndarray  # normalised, positive pitches up
    aileron: np.ndarray  # normalised, positive rolls right
    throttle: np.ndarray  # 0..1
    elevon_left: np.ndarray  # mix_elevons(elevator, aileron), aileron priority
    elevon_right: np.ndarray


def mix_elevons_fleet(elevator, aileron) -> tuple[np.ndarray, np.ndarray]:
    """``loops.mix_elevons`` elementwise: left = e - a, right = e + a, the aileron first (compiled)."""
    from autopilot.kernels import mix_elevons_fleet as mix

    return mix(elevator, aileron)


def _vec(x, n: int) -> np.ndarray:
    """x as a contiguous float64 array of n (a scalar broadcast)."""
    a = np.asarray(x, dtype=np.float64)
    if a.shape != (n,):
        a = np.broadcast_to(a, (n,))
    return np.ascontiguousarray(a)


class FleetAutopilot:
    """``Autopilot`` over n wings: bank, altitude and airspeed setpoints -> elevator, aileron, throttle.

    gains: one ``Gains`` per wing; max_bank_rad: one for all or one per wing; tecs: None (classic
    altitude and airspeed loops for every wing) or one ``TecsSettings`` per wing (or a built ``TECS``,
    whose loop constants are taken as they are).
    """

    def __init__(self, gains: Sequence[Gains], max_bank_rad: float | Sequence[float],
                 tecs: Sequence[TecsSettings | TECS] | None = None, backend: str = "auto") -> None:
        gains = list(gains)
        n = self.n = len(gains)
        if n == 0:
            raise ValueError("gains: need one per wing, got none")
        mb = [float(max_bank_rad)] * n if np.ndim(max_bank_rad) == 0 else [float(b) for b in max_bank_rad]
        if len(mb) != n:
            raise ValueError(f"max_bank_rad: one for all or one per wing ({n}), got {len(mb)}")
        if tecs is not None:
            tecs = list(tecs)
            if len(tecs) != n:
                raise ValueError(f"tecs: one TecsSettings per wing ({n}), got {len(tecs)}")
        if backend not in ("auto", "numpy", "scalar"):
            raise ValueError(f"backend: auto, numpy or scalar, got {backend!r}")
        self.backend = ("scalar" if n < SCALAR_BELOW else "numpy") if backend == "auto" else backend
        self.gains, self.max_bank_rad, self.tecs = tuple(gains), tuple(mb), None if tecs is None else tuple(tecs)
        self._is_tecs = tecs is not None
        from autopilot import kernels

        self._fleet_update, self._sense_update = kernels.fleet_update, kernels.sense_update
        self._nstate = kernels.NSTATE
        # every constant as the scalar loops compute it, per wing in Python floats, one row per wing
        self._consts = [self._wing_constants(x, b, None if tecs is None else tecs[k])
                        for k, (x, b) in enumerate(zip(gains, mb))]
        c = np.zeros((n, kernels.NCONST))
        for k, row in enumerate(self._consts):
            c[k, :len(row)] = row
        self._c = c
        self._out = np.empty((5, n))
        self.reset()

    @staticmethod
    def _wing_constants(x: Gains, mb: float, t: "TecsSettings | TECS | None") -> tuple[float, ...]:
        """One wing's constants, computed as Autopilot and TECS compute them."""
        if t is None:
            outer = (x.alt_kp, x.alt_ki, x.alt_kd, x.min_pitch_rad - x.pitch_trim_rad,
                     x.max_pitch_rad - x.pitch_trim_rad, x.speed_kp, x.speed_ki, -x.throttle_trim,
                     1.0 - x.throttle_trim)
        elif isinstance(t, TECS):  # the loops' own values
            outer = (t.total.kp, t.total.ki, t.total.lo, t.total.hi, t.balance.kp, t.balance.ki, t.balance.lo,
                     t.balance.hi, t.k_h, t.k_v, t.max_climb)
        else:
            thr = G0_MPS2 / t.a_v2
            outer = (thr, 0.5 * t.speed_wn * thr, -x.throttle_trim, 1.0 - x.throttle_trim,
                     x.tecs_balance_kp, 0.5 * t.speed_wn, x.min_pitch_rad - x.pitch_trim_rad,
                     x.max_pitch_rad - x.pitch_trim_rad, t.altitude_wn, t.speed_wn, t.max_climb_mps)
        return tuple(float(v) for v in (
            mb, x.roll_kp, x.roll_ki, x.roll_kd, x.roll_kr, x.yaw_washout_s, x.pitch_kp, x.pitch_ki, x.pitch_kd,
            x.pitch_trim_rad, x.elevator_trim, x.throttle_trim, x.pitch_ff_per_rad_bank, x.min_pitch_rad,
            x.max_pitch_rad, x.max_elevator) + outer)

    @classmethod
    def from_autopilots(cls, autopilots: Sequence[Autopilot], backend: str = "auto") -> "FleetAutopilot":
        """The fleet of these per-wing autopilots' gains and settings (their state is not copied)."""
        aps = list(autopilots)
        kinds = {ap.tecs is None for ap in aps}
        if len(kinds) > 1:
            raise ValueError("autopilots: all classic or all TECS")
        tecs = None if not aps or aps[0].tecs is None else [ap.tecs for ap in aps]
        return cls([ap.g for ap in aps], [ap.max_bank_rad for ap in aps], tecs, backend)

    def reset(self) -> None:
        """Integrals to zero, filters re-initialised on the next call (a fresh ``Autopilot``)."""
        self._first = True
        # per wing: [roll i, outer 1 i, outer 2 i, pitch i, washout xf, climb f, v_f, v_prev, v_dot]
        self._st = np.zeros((self.n, self._nstate))

    # ------------------------------------------------------------------ state views (for tests, inspection)
    def integrals(self) -> dict[str, np.ndarray]:
        """The integrators' values by loop name (copies)."""
        s = self._st.T
        names = ("total", "balance") if self.tecs is not None else ("alt", "speed")
        return {"roll": s[0].copy(), names[0]: s[1].copy(), names[1]: s[2].copy(), "pitch": s[3].copy()}

    # ------------------------------------------------------------------ the tick
    def _take_first(self) -> bool:
        first = self._first
        self._first = False
        return first

    def update(self, dt: float, bank_sp, alt_sp, speed_sp, sense: FleetSense) -> FleetCommand:
        """One control tick of every wing (the setpoints: one element per wing, radians, m, m/s)."""
        n = self.n
        x = np.empty((8, n))
        x[0], x[1], x[2], x[3] = sense.phi_rad, sense.theta_rad, sense.p_radps, sense.q_radps
        x[4], x[5], x[6], x[7] = sense.r_radps, sense.alt_m, sense.airspeed_mps, sense.climb_rate_mps
        out = np.empty((5, n))
        self._fleet_update(float(dt), self._take_first(), self._is_tecs, self._c, self._st, _vec(bank_sp, n),
                           _vec(alt_sp, n), _vec(speed_sp, n), x, out)
        return FleetCommand(out[0], out[1], out[2], out[3], out[4])

    def update_rows(self, dt: float, bank_sp: Sequence[float], alt_sp: Sequence[float], speed_sp: Sequence[float],
                    sensed) -> list[tuple[float, float, float, float, float]]:
        """``update`` on plain floats in and out, for callers that hold rows.

        sensed: one row per wing, (phi, theta, p, q, r, alt, airspeed, climb_rate) in ``FleetSense``'s
        order (``AttitudeSensors.sense_rows``); -> one row per wing, (elevator, aileron, throttle,
        elevon_left, elevon_right). Same state, same numbers as ``update``.
        """
        n = self.n
        x = np.array(sensed, dtype=np.float64).reshape(n, 8).T.copy()
        sp = np.array((bank_sp, alt_sp, speed_sp), dtype=np.float64).reshape(3, n)
        out = self._out
        self._fleet_update(float(dt), self._take_first(), self._is_tecs, self._c, self._st, sp[0], sp[1], sp[2], x,
                           out)
        return list(zip(*out.tolist()))

    def kernel_state(self) -> tuple:
        """For a caller that runs ``kernels.sense_update`` inside its own compiled tick: (TECS or not, the
        constants (n, NCONST), the state (n, NSTATE), updated in place by the kernel, whether this is the
        first tick), the first-tick flag consumed as ``update`` consumes it."""
        return self._is_tecs, self._c, self._st, self._take_first()

    def sense_update(self, dt: float, bank_sp, alt_sp, speed_sp, truth: np.ndarray, cols: np.ndarray,
                     bias: np.ndarray, std: np.ndarray, draws: np.ndarray, out: np.ndarray) -> np.ndarray:
        """The sensors' arithmetic and ``update`` in one compiled call (``kernels.sense_update``).

        truth: (13, n) float64 rows in ``JSBSimWing.sense()``'s order; cols: the 8 sensed rows (int64);
        bias (n, 3), std (8,), draws (n, 8): ``AttitudeSensors``'s (``.bias``, ``.std``, ``draws()``); out: (5, n),
        filled with elevator, aileron, throttle, elevon_left, elevon_right, and returned. The setpoints:
        contiguous float64 arrays of n.
        """
        self._sense_update(float(dt), self._take_first(), self._is_tecs, self._c, self._st, bank_sp, alt_sp,
                           speed_sp, truth, cols, bias, std, draws, out)
        return out


__all__ = ["FleetAutopilot", "FleetCommand", "FleetSense", "TecsSettings", "mix_elevons_fleet", "SCALAR_BELOW"]

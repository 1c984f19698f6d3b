"""The autopilot of every wing of a run in one call per control tick: ``autopilot.loops`` over the fleet.

Owns the fleet form of ``Autopilot`` (bank loop with rate damping and the yaw damper's washout, the
pitch loop on the travel the aileron leaves, the classic altitude and airspeed loops or the TECS, the
integrators' anti-windup and clamps, the first call's filter initialisation) and of ``mix_elevons``.
The designed gains of each wing become arrays, one element per wing. Works on sensed values only
(``FleetSense``: what ``autopilot.sensors.AttitudeSensors`` hands out).

Every result equals, bit for bit, what one ``Autopilot`` per wing returns for the same inputs: the
same float64 operations in the same order, element by element. Three details keep it so: a clamp is
two selects (``lo if x < lo else hi if x > hi else x``, whose NaN and signed-zero behaviour np.clip
does not share), ``min``/``max`` are selects in Python's argument order, and the cosine and sine of
the bank come from ``math`` (NumPy's vectorised float64 trigonometry may differ by an ulp).

Two backends with the same arrays in and out: ``numpy`` (array operations: a fixed cost of some 50
NumPy calls a tick, then a fraction of a microsecond per wing) and ``scalar`` (the loops inlined into one
plain-float pass over the wings, a few microseconds per wing); ``auto`` takes the scalar pass below
``SCALAR_BELOW`` wings, where NumPy's per-call overhead costs more than it saves. ``update_rows`` is
the scalar pass on plain floats in and out (no array conversions), for the smallest fleets, whose
whole tick can stay in plain floats (``AttitudeSensors.sense_rows``, ``WingFleet.fly_rows``).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from autopilot.loops import TECS, Autopilot, Gains
from fdm.earth import G0_MPS2



# below this many wings the plain-float pass is cheaper than the array operations: measured by
# bench/bench_fleet_autopilot.py, the array API's numpy backend passes the scalar one between 48 and 64
# wings (TECS; NumPy's fixed cost per tick is some 50 ufunc calls)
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


def _clamp(x, lo, hi):
    """``loops.clamp`` elementwise: lo if x < lo else hi if x > hi else x (NaN passes, -0.0 stays)."""
    return np.where(x < lo, lo, np.where(x > hi, hi, x))


def mix_elevons_fleet(elevator, aileron) -> tuple[np.ndarray, np.ndarray]:
    """``loops.mix_elevons`` elementwise: left = e - a, right = e + a, the aileron first."""
    aileron = _clamp(np.asarray(aileron, dtype=float), -1.0, 1.0)
    room = 1.0 - np.abs(aileron)
    elevator = _clamp(np.asarray(elevator, dtype=float), -room, room)
    return elevator - aileron, elevator + aileron


def _pi(ff, e, kp, ki, lo, hi, i, dt):
    """``loops.PI.update`` elementwise -> (clamped output, new integral)."""
    fk = ff + kp * e
    u = fk + i
    go = ((lo < u) & (u < hi)) | ((u >= hi) & (e < 0.0)) | ((u <= lo) & (e > 0.0))
    i = np.where(go, i + ki * e * dt, i)
    u = np.where(go, fk + i, u)
    return _clamp(u, lo, hi), i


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

        # every constant as the scalar loops compute it, per wing in Python floats (one tuple per wing,
        # the scalar pass's), then the arrays from those same values
        self._consts = [self._wing_constants(x, b, None if tecs is None else tecs[k])
                        for k, (x, b) in enumerate(zip(gains, mb))]
        cols = [np.array(c, dtype=float) for c in zip(*self._consts)]
        (self._max_bank, rkp, rki, rkd, self._kr, self._wash_tau, pkp, pki, pkd, self._pitch_trim, self._elev_trim,
         self._thr_trim, self._pitch_ff, self._min_pitch, self._max_pitch, self._max_elev) = cols[:16]
        self._neg_max_bank = np.array([-b for b in mb])
        self._roll, self._pitch = (rkp, rki, rkd), (pkp, pki, pkd)
        self._any_kr = bool(np.any(self._kr != 0.0))
        one = np.ones(n)
        if tecs is None:
            # stacked outer loops: altitude (PIDRate on the low-passed climb rate) and airspeed (PI)
            akp, aki, self._alt_kd, alo, ahi, skp, ski, slo, shi = cols[16:]
            kp2, ki2, lo2, hi2 = (akp, skp), (aki, ski), (alo, slo), (ahi, shi)
        else:
            (tkp, tki, tlo, thi, bkp, bki, blo, bhi, self._k_h, self._k_v, self._max_climb) = cols[16:]
            self._neg_max_climb = np.array([-c[-1] for c in self._consts])
            kp2, ki2, lo2, hi2 = (tkp, bkp), (tki, bki), (tlo, blo), (thi, bhi)
        # rows: 0 roll, 1 and 2 the outer loops (classic: altitude, airspeed; TECS: total, balance)
        self._kp3 = np.array([rkp, kp2[0], kp2[1]])
        self._ki3 = np.array([rki, ki2[0], ki2[1]])
        self._lo3 = np.array([-one, lo2[0], lo2[1]])
        self._hi3 = np.array([one, hi2[0], hi2[1]])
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
        n = self.n
        self._first = True
        self._i3 = np.zeros((3, n))  # roll, outer loop 1, outer loop 2 integrals
        self._i_pitch = np.zeros(n)
        self._wash = np.zeros(n)  # washout low-pass of r
        self._climb_f = np.zeros(n)  # classic: low-passed climb rate; TECS: _h_dot
        self._v_f = np.zeros(n)  # TECS
        self._v_dot = np.zeros(n)
        self._v_prev = np.zeros(n)
        # the scalar pass's state, per wing: [roll i, outer 1 i, outer 2 i, pitch i, washout xf, climb f,
        # v_f, v_prev, v_dot]
        self._s = [[0.0] * 9 for _ in range(n)]

    # ------------------------------------------------------------------ state views (for tests, inspection)
    def integrals(self) -> dict[str, np.ndarray]:
        """The integrators' values by loop name (copies)."""
        if self.backend == "scalar":
            s = np.array(self._s).T
            i3, ip = s[:3], s[3]
        else:
            i3, ip = self._i3, self._i_pitch
        names = ("total", "balance") if self.tecs is not None else ("alt", "speed")
        return {"roll": i3[0].copy(), names[0]: i3[1].copy(), names[1]: i3[2].copy(), "pitch": ip.copy()}

    # ------------------------------------------------------------------ the tick
    def update(self, dt: float, bank_sp, alt_sp, speed_sp, sense: FleetSense) -> FleetCommand:
        """One control tick of every wing (the setpoints: one element per wing, radians, m, m/s)."""
        if self.backend == "scalar":
            return self._update_scalar(dt, bank_sp, alt_sp, speed_sp, sense)
        return self._update_numpy(dt, bank_sp, alt_sp, speed_sp, sense)

    def _update_numpy(self, dt, bank_sp, alt_sp, speed_sp, s: FleetSense) -> FleetCommand:
        dt = float(dt)
        bank_sp = np.asarray(bank_sp, dtype=float)
        alt_sp = np.asarray(alt_sp, dtype=float)
        speed_sp = np.asarray(speed_sp, dtype=float)
        phi, theta, p, q, r = s.phi_rad, s.theta_rad, s.p_radps, s.q_radps, s.r_radps
        alt, airspeed, climb = s.alt_m, s.airspeed_mps, s.climb_rate_mps
        first = self._first
        self._first = False
        bank_sp = _clamp(bank_sp, self._neg_max_bank, self._max_bank)
        roll_ff = 0.0 - self._roll[2] * p  # PIDRate: feed_forward - kd rate, feed_forward 0.0 without the damper
        if self._any_kr:
            if first:
                self._wash = np.array(r, dtype=float)
            self._wash = self._wash + dt / (self._wash_tau + dt) * (r - self._wash)
            yaw_ff = -self._kr * (r - self._wash)
            roll_ff = np.where(self._kr != 0.0, yaw_ff - self._roll[2] * p, roll_ff)
        # cos and sin of the bank from math, as the scalar loops take them
        phil = phi.tolist()
        cos_phi = np.array([math.cos(x) for x in phil])
        sin_phi = np.array([math.sin(x) for x in phil])
        cphi = np.where(0.5 > cos_phi, 0.5, cos_phi)  # max(cos, 0.5)
        bank_ff = self._pitch_ff * (1.0 / cphi - 1.0)
        if self.tecs is None:
            if first:
                self._climb_f = np.array(climb, dtype=float)
            self._climb_f = self._climb_f + dt / (0.5 + dt) * (climb - self._climb_f)
            ff1, e1 = 0.0 - self._alt_kd * self._climb_f, alt_sp - alt
            ff2, e2 = 0.0, speed_sp - airspeed
        else:
            if first:
                self._v_f = np.array(airspeed, dtype=float)
            self._v_f = self._v_f + dt / (0.5 + dt) * (airspeed - self._v_f)
            v_f = self._v_f
            if not first:
                a = dt / (1.0 + dt)
                self._v_dot = self._v_dot + a * ((v_f - self._v_prev) / dt - self._v_dot)
            self._v_prev = v_f
            if first:
                self._climb_f = np.array(climb, dtype=float)
            self._climb_f = self._climb_f + dt / (0.5 + dt) * (climb - self._climb_f)
            v = np.where(1.0 > v_f, 1.0, v_f)
            h_dot_sp = _clamp(self._k_h * (alt_sp - alt), self._neg_max_climb, self._max_climb)
            v_dot_sp = self._k_v * (speed_sp - v_f)
            e_h, e_v = (h_dot_sp - self._climb_f) / v, (v_dot_sp - self._v_dot) / G0_MPS2
            ff1, e1 = 0.0, e_h + e_v
            ff2, e2 = 0.0, e_h - e_v
        ff3 = np.empty((3, self.n))
        ff3[0], ff3[1], ff3[2] = roll_ff, ff1, ff2
        e3 = np.empty((3, self.n))
        e3[0], e3[1], e3[2] = bank_sp - phi, e1, e2
        u3, self._i3 = _pi(ff3, e3, self._kp3, self._ki3, self._lo3, self._hi3, self._i3, dt)
        aileron = u3[0]
        if self.tecs is None:
            theta_sp = _clamp((self._pitch_trim + bank_ff) + u3[1], self._min_pitch, self._max_pitch)
            throttle = self._thr_trim + u3[2]
        else:
            throttle = _clamp(self._thr_trim + u3[1], 0.0, 1.0)
            theta_sp = _clamp((self._pitch_trim + bank_ff) + u3[2], self._min_pitch, self._max_pitch)
        # the pitch loop's range: the travel the aileron leaves, capped nose-up at max_elevator
        room = 1.0 - np.abs(aileron)
        lo = -room
        hi = np.where(self._max_elev < room, self._max_elev, room)  # min(room, max_elevator)
        theta_dot = q * cos_phi - r * sin_phi
        kp, ki, kd = self._pitch
        elevator, self._i_pitch = _pi(self._elev_trim - kd * theta_dot, theta_sp - theta, kp, ki, lo, hi,
                                      self._i_pitch, dt)
        throttle = _clamp(throttle, 0.0, 1.0)
        left, right = mix_elevons_fleet(elevator, aileron)
        return FleetCommand(elevator, aileron, throttle, left, right)

    def _sync_to_scalar(self) -> None:
        """The array state into the scalar pass's per-wing lists (same floats)."""
        cols = np.vstack([self._i3, self._i_pitch, self._wash, self._climb_f, self._v_f, self._v_prev, self._v_dot])
        self._s = cols.T.tolist()

    def _sync_from_scalar(self) -> None:
        a = np.array(self._s, dtype=float).reshape(self.n, 9).T
        self._i3 = a[:3].copy()
        self._i_pitch, self._wash, self._climb_f, self._v_f, self._v_prev, self._v_dot = (a[k].copy() for k in range(3, 9))

    def _update_scalar(self, dt, bank_sp, alt_sp, speed_sp, s: FleetSense) -> FleetCommand:
        sensed = zip(s.phi_rad.tolist(), s.theta_rad.tolist(), s.p_radps.tolist(), s.q_radps.tolist(),
                     s.r_radps.tolist(), s.alt_m.tolist(), s.airspeed_mps.tolist(), s.climb_rate_mps.tolist())
        out = np.array(self.update_rows(dt, np.asarray(bank_sp, dtype=float).tolist(),
                                        np.asarray(alt_sp, dtype=float).tolist(),
                                        np.asarray(speed_sp, dtype=float).tolist(), sensed), dtype=float)
        out = out.reshape(self.n, 5).T
        return FleetCommand(out[0], out[1], out[2], out[3], out[4])

    def update_rows(self, dt: float, bank_sp: Sequence[float], alt_sp: Sequence[float], speed_sp: Sequence[float],
                    sensed) -> list[tuple[float, float, float, float, float]]:
        """``update`` on plain floats, for small fleets where array conversions cost more than the loops.

        sensed: one row per wing, (phi, theta, p, q, r, alt, airspeed, climb_rate) in ``FleetSense``'s
        order (``AttitudeSensors.sense_rows``); -> one row per wing, (elevator, aileron, throttle,
        elevon_left, elevon_right). Same state, same numbers as ``update`` with either backend.
        """
        dt = float(dt)
        first = self._first
        self._first = False
        if self.backend != "scalar":
            self._sync_to_scalar()
        tecs = self.tecs is not None
        a05 = dt / (0.5 + dt)
        a1 = dt / (1.0 + dt)
        out = []
        append = out.append
        cos, sin = math.cos, math.sin
        rows = zip(self._consts, self._s, bank_sp, alt_sp, speed_sp, sensed)
        for c, st, bank, alt_set, v_set, (phi, theta, p, q, r, alt, airspeed, climb) in rows:
            (mb, rkp, rki, rkd, kr, wtau, pkp, pki, pkd, pt, et, tt, pff, minp, maxp, maxe) = c[:16]
            # bank setpoint clamp
            bank = -mb if bank < -mb else mb if bank > mb else bank
            # roll: PIDRate(bank - phi, p) with the yaw damper's washout as feed-forward
            if kr:
                if first:
                    st[4] = r
                st[4] += dt / (wtau + dt) * (r - st[4])
                yff = -kr * (r - st[4])
            else:
                yff = 0.0
            e = bank - phi
            ff = yff - rkd * p
            i = st[0]
            fk = ff + rkp * e
            u = fk + i
            if -1.0 < u < 1.0 or (u >= 1.0 and e < 0.0) or (u <= -1.0 and e > 0.0):
                i += rki * e * dt
                st[0] = i
                u = fk + i
            aileron = -1.0 if u < -1.0 else 1.0 if u > 1.0 else u
            room = 1.0 - abs(aileron)
            plo, phi_lim = -room, (maxe if maxe < room else room)
            cp = cos(phi)
            cphi = 0.5 if 0.5 > cp else cp
            if tecs:
                (thr_kp, thr_ki, thr_lo, thr_hi, bal_kp, bal_ki, bal_lo, bal_hi, k_h, k_v, mc) = c[16:]
                if first:
                    st[6] = airspeed
                st[6] += a05 * (airspeed - st[6])
                vf = st[6]
                if not first:
                    st[8] += a1 * ((vf - st[7]) / dt - st[8])
                st[7] = vf
                if first:
                    st[5] = climb
                st[5] += a05 * (climb - st[5])
                hd = st[5]
                v = 1.0 if 1.0 > vf else vf
                h_dot_sp = k_h * (alt_set - alt)
                h_dot_sp = -mc if h_dot_sp < -mc else mc if h_dot_sp > mc else h_dot_sp
                v_dot_sp = k_v * (v_set - vf)
                e_h, e_v = (h_dot_sp - hd) / v, (v_dot_sp - st[8]) / G0_MPS2
                # total energy -> throttle
                e = e_h + e_v
                i = st[1]
                fk = 0.0 + thr_kp * e
                u = fk + i
                if thr_lo < u < thr_hi or (u >= thr_hi and e < 0.0) or (u <= thr_lo and e > 0.0):
                    i += thr_ki * e * dt
                    st[1] = i
                    u = fk + i
                u = thr_lo if u < thr_lo else thr_hi if u > thr_hi else u
                throttle = tt + u
                throttle = 0.0 if throttle < 0.0 else 1.0 if throttle > 1.0 else throttle
                # energy balance -> pitch
                e = e_h - e_v
                i = st[2]
                fk = 0.0 + bal_kp * e
                u = fk + i
                if bal_lo < u < bal_hi or (u >= bal_hi and e < 0.0) or (u <= bal_lo and e > 0.0):
                    i += bal_ki * e * dt
                    st[2] = i
                    u = fk + i
                u = bal_lo if u < bal_lo else bal_hi if u > bal_hi else u
                theta_sp = pt + pff * (1.0 / cphi - 1.0) + u
            else:
                (akp, aki, akd, alo, ahi, skp, ski, slo, shi) = c[16:]
                theta_sp = pt + pff * (1.0 / cphi - 1.0)
                if first:
                    st[5] = climb
                st[5] += a05 * (climb - st[5])
                # altitude: PIDRate(alt error, low-passed climb rate)
                e = alt_set - alt
                i = st[1]
                fk = (0.0 - akd * st[5]) + akp * e
                u = fk + i
                if alo < u < ahi or (u >= ahi and e < 0.0) or (u <= alo and e > 0.0):
                    i += aki * e * dt
                    st[1] = i
                    u = fk + i
                u = alo if u < alo else ahi if u > ahi else u
                theta_sp += u
                # airspeed: PI
                e = v_set - airspeed
                i = st[2]
                fk = 0.0 + skp * e
                u = fk + i
                if slo < u < shi or (u >= shi and e < 0.0) or (u <= slo and e > 0.0):
                    i += ski * e * dt
                    st[2] = i
                    u = fk + i
                u = slo if u < slo else shi if u > shi else u
                throttle = tt + u
            theta_sp = minp if theta_sp < minp else maxp if theta_sp > maxp else theta_sp
            # pitch: PIDRate(theta error, Euler pitch rate), trim as feed-forward, range from the mix
            theta_dot = q * cp - r * sin(phi)
            e = theta_sp - theta
            i = st[3]
            fk = (et - pkd * theta_dot) + pkp * e
            u = fk + i
            if plo < u < phi_lim or (u >= phi_lim and e < 0.0) or (u <= plo and e > 0.0):
                i += pki * e * dt
                st[3] = i
                u = fk + i
            elevator = plo if u < plo else phi_lim if u > phi_lim else u
            throttle = 0.0 if throttle < 0.0 else 1.0 if throttle > 1.0 else throttle
            # mix_elevons (aileron already within +-1; its clamp is the identity there, NaN included)
            ail = -1.0 if aileron < -1.0 else 1.0 if aileron > 1.0 else aileron
            room = 1.0 - abs(ail)
            el = -room if elevator < -room else room if elevator > room else elevator
            append((elevator, aileron, throttle, el - ail, el + ail))
        if self.backend != "scalar":
            self._sync_from_scalar()
        return out


__all__ = ["FleetAutopilot", "FleetCommand", "FleetSense", "TecsSettings", "mix_elevons_fleet", "SCALAR_BELOW"]

"""Sensors of the aircraft, vectorised over the fleet: the GPS (rate, noise, latency, 3D-fix flag) and
the airspeed the formation node reads.

Owns what an aircraft knows of its own position, ground velocity and airspeed. Reads the true state it
is handed by the runner and returns the sensed one; it never reaches into a model. Every aircraft has
its own generator (spawned from the run's seed by its id, by the caller), and draws the same numbers
whatever the rest of the fleet does: adding an aircraft or a fault leaves everybody else's noise alone.
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from autopilot.fleet import FleetSense
from fdm.earth import G0_MPS2

_DRAWS_PER_FIX = 4  # east, north, velocity east, velocity north: drawn always, so streams stay aligned


@dataclass(frozen=True)
class GpsSettings:
    rate_hz: float = 4.0  # u-blox M8 navigation rate as flown on Paparazzi
    noise_m: float = 0.5  # white noise per horizontal axis (std); relative, not absolute, error matters here
    latency_s: float = 0.05
    velocity_noise_mps: float = 0.1  # per horizontal axis (Doppler velocity is far better than position)


class _Blocks:
    """Standard normals pre-drawn in blocks, one generator per aircraft: row m is draw m of every aircraft.

    Chunked draws from a numpy Generator continue one sequence, so the block length (chosen from the
    fleet size to bound memory, 32 MB) does not change any aircraft's numbers. Each aircraft's block is
    contiguous and filled in place: a refill costs one generator call per aircraft."""

    def __init__(self, rngs: Sequence[np.random.Generator], width: int) -> None:
        self.rngs, self.width = list(rngs), width
        self.block = max(1, min(1024, 2**22 // max(1, len(self.rngs) * width)))
        self._buf = np.empty((len(self.rngs), self.block, width))
        self._i = self.block

    def next(self) -> np.ndarray:
        if self._i == self.block:
            for k, rng in enumerate(self.rngs):
                rng.standard_normal(out=self._buf[k])
            self._i = 0
        row = self._buf[:, self._i, :]
        self._i += 1
        return row


class Gps:
    """Fix m is measured at the first tick at or after m / rate_hz (so 4 Hz holds on average when 1/rate
    is not a whole number of ticks) and published latency_s later; an outage clears the fix flag and
    keeps the last fix (position, velocity, time)."""

    def __init__(self, settings: GpsSettings, n: int, dt_s: float, rngs: Sequence[np.random.Generator]) -> None:
        if len(rngs) != n:
            raise ValueError(f"rngs: need one generator per aircraft ({n}), got {len(rngs)}")
        self.s = settings
        self.dt_s = dt_s
        self.ticks_per_fix = max(1.0, 1.0 / (settings.rate_hz * dt_s))
        self._next_fix = 0
        self._next_tick = 0  # tick of fix number _next_fix
        self.delay_ticks = int(round(settings.latency_s / dt_s))
        self._noise = _Blocks(rngs, _DRAWS_PER_FIX)
        self.east_m = np.full(n, np.nan)
        self.north_m = np.full(n, np.nan)
        self.up_m = np.full(n, np.nan)
        self.vel_e_mps = np.zeros(n)
        self.vel_n_mps = np.zeros(n)
        self.fix_time_s = np.full(n, -np.inf)
        self.fix = np.zeros(n, dtype=bool)
        self.course_rate_radps = np.zeros(n)  # from the last two fixes' velocities
        self._line: deque = deque()

    def fix_ticks(self, n_steps: int) -> np.ndarray:
        """Ticks at which fixes are measured up to n_steps (the schedule update() follows)."""
        m = np.arange(int(n_steps / self.ticks_per_fix) + 2)
        ticks = np.unique(np.ceil(m * self.ticks_per_fix - 1e-9).astype(np.int64))
        return ticks[ticks <= n_steps]

    def dead_reckoned(self, now_s: float, turn_rate_radps=None) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Position and ground velocity now: the last fix propagated with its velocity, the velocity
        turning at turn_rate_radps (ENU, counter-clockwise positive; the runner passes the commanded turn,
        ``coordinated_turn_rate``) or, without
        one, at the course rate of the last two fixes. On a circle the GPS velocity of a fix 0.05-0.3 s
        old lags the course by the turn made since, which the guidance would otherwise fly as a steady
        error inward (1.8 m on the 30 m circle at 11 m/s). During an outage the last fix keeps being
        propagated; before the first fix the position is NaN."""
        age = now_s - self.fix_time_s
        age = np.where(np.isfinite(age), age, 0.0)
        w = self.course_rate_radps if turn_rate_radps is None else np.asarray(turn_rate_radps, dtype=float)
        wa = w * age
        # integral of R(w t) v dt over [0, age] = [[f1, -f2], [f2, f1]] v; sinc form has no 0/0 at w = 0
        f1 = age * np.sinc(wa / np.pi)
        f2 = age * 0.5 * wa * np.sinc(wa / (2.0 * np.pi)) ** 2
        s_, c_ = np.sin(wa), np.cos(wa)
        ve, vn = self.vel_e_mps, self.vel_n_mps
        east = self.east_m + f1 * ve - f2 * vn
        north = self.north_m + f2 * ve + f1 * vn
        return east, north, c_ * ve - s_ * vn, s_ * ve + c_ * vn

    def update(self, tick: int, east_m, north_m, up_m, available, vel_e_mps=None, vel_n_mps=None) -> None:
        """Measure on the GPS's own ticks, then publish the fixes whose latency has passed.

        available: per aircraft, False during an outage (no 3D fix).
        """
        if tick >= self._next_tick:
            self._next_fix += 1
            self._next_tick = math.ceil(self._next_fix * self.ticks_per_fix - 1e-9)
            w = self._noise.next()  # (n, 4): every aircraft draws its four numbers, outage or not
            e, n = np.array(east_m, dtype=float), np.array(north_m, dtype=float)
            ve = np.zeros(e.size) if vel_e_mps is None else np.array(vel_e_mps, dtype=float)
            vn = np.zeros(e.size) if vel_n_mps is None else np.array(vel_n_mps, dtype=float)
            if self.s.noise_m > 0.0:
                e += self.s.noise_m * w[:, 0]
                n += self.s.noise_m * w[:, 1]
            if self.s.velocity_noise_mps > 0.0 and vel_e_mps is not None:
                ve += self.s.velocity_noise_mps * w[:, 2]
                vn += self.s.velocity_noise_mps * w[:, 3]
            self._line.append((tick + self.delay_ticks, e, n, np.array(up_m, dtype=float), tick * self.dt_s,
                               np.array(available, dtype=bool), ve, vn))
        line = self._line
        while line and line[0][0] <= tick:
            _, e, n, u, t, ok, ve, vn = line.popleft()
            dt_fix = t - self.fix_time_s[ok]
            # the course change wrapped to (-pi, pi] (the complex form, not fdm.earth.wrap_pi: its last bit
            # differs, and the shipped runs' results are pinned to it, tests/test_results_unchanged.py)
            turn = np.angle(np.exp(1j * (np.arctan2(vn[ok], ve[ok]) - np.arctan2(self.vel_n_mps[ok], self.vel_e_mps[ok]))))
            self.course_rate_radps[ok] = np.where(np.isfinite(dt_fix) & (dt_fix > 0), turn / np.where(dt_fix > 0, dt_fix, 1.0), 0.0)
            self.east_m[ok], self.north_m[ok], self.up_m[ok] = e[ok], n[ok], u[ok]
            self.vel_e_mps[ok], self.vel_n_mps[ok] = ve[ok], vn[ok]
            self.fix_time_s[ok] = t
            self.fix = ok.copy()




def coordinated_turn_rate(bank_rad, airspeed_mps) -> np.ndarray:
    """psi_dot = -g tan(bank) / V (rad/s, ENU: positive bank turns clockwise). The navigation propagates
    the last fix with the turn the autopilot itself commands (its own output: no sensor, no true state)."""
    return -G0_MPS2 * np.tan(np.asarray(bank_rad, dtype=float)) / np.maximum(np.asarray(airspeed_mps, dtype=float), 1.0)


class Airspeed:
    """The pitot airspeed a node reads at its task: truth plus white noise, one generator per aircraft."""

    def __init__(self, noise_mps: float, rngs: Sequence[np.random.Generator]) -> None:
        self.noise_mps = float(noise_mps)
        self.rngs = list(rngs)

    def read(self, k: int, true_mps: float) -> float:
        w = float(self.rngs[k].standard_normal())  # drawn always: the stream does not depend on the noise level
        return float(true_mps) + self.noise_mps * w


# the columns of JSBSimWing.sense() the autopilot reads, in FleetSense's order (phi, theta, p, q, r, up,
# airspeed, vertical speed): the fdm module's layout, restated here since autopilot must not import fdm
SENSE_COLUMNS = (6, 7, 9, 10, 11, 2, 5, 12)
_DRAWS_PER_TICK = 8  # one standard normal per sensed value, drawn always, so the streams stay aligned


class AttitudeSensors:
    """What the autopilot senses of every aircraft: attitude, body rates (plus a constant bias per axis),
    baro height, airspeed and vertical speed, each the truth plus white noise.

    One generator per aircraft (spawned by the caller from the run's seed and the aircraft's id): it
    first draws the three rate biases (std rate_bias_radps), then eight standard normals a tick, one per
    sensed value. ``sense`` takes the rows of the wings' ``sense()`` tuples, (n, 13), and returns the
    autopilot's ``FleetSense``: value = truth (+ bias) + std * draw, in that order of operations.
    """

    def __init__(self, rngs: Sequence[np.random.Generator], attitude_noise_rad: float, rate_noise_radps: float,
                 rate_bias_radps: float, altitude_noise_m: float, airspeed_noise_mps: float,
                 climb_rate_noise_mps: float) -> None:
        self.rngs = list(rngs)
        self.std = np.array([attitude_noise_rad, attitude_noise_rad, rate_noise_radps, rate_noise_radps,
                             rate_noise_radps, altitude_noise_m, airspeed_noise_mps, climb_rate_noise_mps], dtype=float)
        # per aircraft (p, q, r) bias, rad/s
        self.bias = np.array([[rate_bias_radps * b for b in rng.standard_normal(3).tolist()] for rng in self.rngs],
                             dtype=float).reshape(len(self.rngs), 3)
        self._noise = _Blocks(self.rngs, _DRAWS_PER_TICK)
        self._cols = np.array(SENSE_COLUMNS)
        self._std_list = self.std.tolist()
        self._bias_list = [tuple(b) for b in self.bias.tolist()]

    def draws(self) -> np.ndarray:
        """This tick's standard normals, (n, 8) (a view valid until the next call)."""
        return self._noise.next()

    def sense(self, truth: np.ndarray):
        """FleetSense of the truth rows (n, 13, JSBSimWing.sense() order), drawing this tick's noise."""
        x = np.asarray(truth, dtype=float)[:, self._cols]  # a copy: (n, 8) in FleetSense order
        x[:, 2:5] += self.bias
        x += self.std * self._noise.next()
        return FleetSense(*x.T)

    def sense_rows(self, truth) -> list[tuple[float, ...]]:
        """``sense`` on plain floats, for small fleets: truth, one 13-value row per wing (the wings'
        ``sense()`` tuples) -> one row per wing in FleetSense's order (``FleetAutopilot.update_rows``)."""
        sd0, sd1, sd2, sd3, sd4, sd5, sd6, sd7 = self._std_list
        out = []
        append = out.append
        for s, e, (bp, bq, br) in zip(truth, self._noise.next().tolist(), self._bias_list):
            append((s[6] + sd0 * e[0], s[7] + sd1 * e[1], s[9] + bp + sd2 * e[2], s[10] + bq + sd3 * e[3],
                    s[11] + br + sd4 * e[4], s[2] + sd5 * e[5], s[5] + sd6 * e[6], s[12] + sd7 * e[7]))
        return out

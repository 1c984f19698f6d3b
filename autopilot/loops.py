"""Inner loops of the fixed-wing autopilot, as small scalar classes with limits and anti-windup.

Owns: the PI and PID-with-measured-rate building blocks, the roll, pitch, altitude, airspeed and
TECS loops built from them, and elevon mixing. Plain float math: these run once per aircraft per
control tick, hundreds of thousands of times in a study, where NumPy on scalars is slower.
Works on sensed values only; gains come from ``autopilot.design``.

Sign conventions (JSBSim's): bank positive right wing down, pitch positive nose up; aileron command
positive rolls right, elevator command positive pitches nose up; both normalised to [-1, 1].
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from fdm.earth import G0_MPS2


def clamp(x: float, lo: float, hi: float) -> float:
    return lo if x < lo else hi if x > hi else x


class PI:
    """u = kp e + ki int(e), clamped to [lo, hi]; the integral stops when the output saturates."""

    __slots__ = ("kp", "ki", "lo", "hi", "i")

    def __init__(self, kp: float, ki: float, lo: float, hi: float) -> None:
        self.kp, self.ki, self.lo, self.hi = kp, ki, lo, hi
        self.i = 0.0

    def reset(self, integral: float = 0.0) -> None:
        self.i = integral

    def update(self, error: float, dt: float, feed_forward: float = 0.0) -> float:
        u = feed_forward + self.kp * error + self.i
        if self.lo < u < self.hi or (u >= self.hi and error < 0.0) or (u <= self.lo and error > 0.0):
            # integrate only while unsaturated, or when the error drives out of saturation
            self.i += self.ki * error * dt
            u = feed_forward + self.kp * error + self.i
        return clamp(u, self.lo, self.hi)


class PIDRate:
    """u = kp e - kd rate + ki int(e): the derivative acts on the measured rate (no setpoint kick)."""

    __slots__ = ("pi", "kd")

    def __init__(self, kp: float, ki: float, kd: float, lo: float, hi: float) -> None:
        self.pi = PI(kp, ki, lo, hi)
        self.kd = kd

    def reset(self, integral: float = 0.0) -> None:
        self.pi.reset(integral)

    def update(self, error: float, rate: float, dt: float, feed_forward: float = 0.0) -> float:
        return self.pi.update(error, dt, feed_forward - self.kd * rate)


class Washout:
    """First-order high-pass: x - lowpass(x), the low-pass x_f += dt / (tau + dt) (x - x_f), starting on x."""

    __slots__ = ("tau", "xf")

    def __init__(self, tau_s: float) -> None:
        self.tau, self.xf = tau_s, None

    def update(self, x: float, dt: float) -> float:
        if self.xf is None:
            self.xf = x
        self.xf += dt / (self.tau + dt) * (x - self.xf)
        return x - self.xf


@dataclass(frozen=True)
class Gains:
    """Gains of every loop, from autopilot.design (units: SI, radians, normalised surfaces)."""

    roll_kp: float  # 1/rad
    roll_ki: float
    roll_kd: float  # s/rad on p
    pitch_kp: float
    pitch_ki: float
    pitch_kd: float  # s/rad on q
    alt_kp: float  # rad pitch per m (altitude -> pitch setpoint)
    alt_ki: float
    speed_kp: float  # throttle per m/s
    speed_ki: float
    pitch_trim_rad: float  # trimmed pitch attitude at the design speed
    elevator_trim: float
    throttle_trim: float
    pitch_ff_per_rad_bank: float  # extra pitch per unit (1/cos(phi) - 1): lift lost in a bank
    max_pitch_rad: float = math.radians(20.0)
    min_pitch_rad: float = math.radians(-15.0)
    # nose-up elevator authority (normalised): 1 = the stop
    max_elevator: float = 1.0
    alt_kd: float = 0.0  # rad pitch per m/s of sensed climb rate (the classic altitude loop's damping)
    tecs_balance_kp: float = 1.0  # TECS pitch per unit energy-balance error (the same damping: kd V)
    roll_kr: float = 0.0  # aileron per rad/s of washed-out yaw rate (yaw damping through the roll)
    yaw_washout_s: float = 0.5


def mix_elevons(elevator: float, aileron: float) -> tuple[float, float]:
    """left = elevator - aileron, right = elevator + aileron, in [-1, 1], roll authority first.

    When the sum exceeds the travel, the elevator gives way (not the aileron): the aircraft keeps its
    bank, and the pitch loop sees the shortfall and integrates it back later.
    """
    aileron = clamp(aileron, -1.0, 1.0)
    room = 1.0 - abs(aileron)
    elevator = clamp(elevator, -room, room)
    return elevator - aileron, elevator + aileron


class Autopilot:
    """Bank, altitude and airspeed setpoints -> elevator, aileron, throttle (one aircraft).

    roll:     aileron = PID(phi_sp - phi) with roll-rate damping, - kr washout(r): the dutch roll damped
              through the roll it couples to (no rudder)
    pitch:    elevator = trim + PID(theta_sp - theta) with Euler pitch-rate damping
    altitude: theta_sp = theta_trim + ff (1/cos(phi) - 1) + PI(h_sp - h) - kd h_dot, clamped
    airspeed: throttle = trim + PI(V_sp - V)
    or, with a TECS, pitch setpoint and throttle from the energy controller.
    """

    def __init__(self, g: Gains, max_bank_rad: float, tecs: "TECS | None" = None) -> None:
        self.g = g
        self.max_bank_rad = max_bank_rad
        self.tecs = tecs
        self.roll = PIDRate(g.roll_kp, g.roll_ki, g.roll_kd, -1.0, 1.0)
        self.yaw_washout = Washout(g.yaw_washout_s)
        self.pitch = PIDRate(g.pitch_kp, g.pitch_ki, g.pitch_kd, -1.0, 1.0)
        self.alt = PIDRate(g.alt_kp, g.alt_ki, g.alt_kd, g.min_pitch_rad - g.pitch_trim_rad,
                           g.max_pitch_rad - g.pitch_trim_rad)
        self._climb_f: float | None = None  # the sensed climb rate, low-passed
        self.speed = PI(g.speed_kp, g.speed_ki, -g.throttle_trim, 1.0 - g.throttle_trim)

    def update(self, dt: float, bank_sp: float, alt_sp: float, speed_sp: float, phi: float, theta: float,
               p: float, q: float, r: float, alt: float, airspeed: float, climb_rate: float = 0.0
               ) -> tuple[float, float, float]:
        g = self.g
        bank_sp = clamp(bank_sp, -self.max_bank_rad, self.max_bank_rad)
        yaw_ff = -g.roll_kr * self.yaw_washout.update(r, dt) if g.roll_kr else 0.0
        aileron = self.roll.update(bank_sp - phi, p, dt, yaw_ff)
        # the elevator travel the aileron leaves (mix_elevons gives roll priority) is the pitch loop's
        # range, so that its integral stops when the mix, not its own clamp, takes the elevator away
        room = 1.0 - abs(aileron)
        self.pitch.pi.lo, self.pitch.pi.hi = -room, min(room, g.max_elevator)
        cphi = max(math.cos(phi), 0.5)
        if self.tecs is not None:
            theta_sp, throttle = self.tecs.update(dt, alt_sp, speed_sp, alt, climb_rate, airspeed, cphi)
        else:
            theta_sp = g.pitch_trim_rad + g.pitch_ff_per_rad_bank * (1.0 / cphi - 1.0)
            # the sensed climb rate, low-passed (0.5 s, as the TECS does), damps the altitude loop
            if self._climb_f is None:
                self._climb_f = climb_rate
            self._climb_f += dt / (0.5 + dt) * (climb_rate - self._climb_f)
            theta_sp = clamp(theta_sp + self.alt.update(alt_sp - alt, self._climb_f, dt), g.min_pitch_rad,
                             g.max_pitch_rad)
            throttle = g.throttle_trim + self.speed.update(speed_sp - airspeed, dt)
        # damp the Euler pitch rate theta_dot = q cos(phi) - r sin(phi), not q: in a bank q also carries
        # the turn (and the dutch roll's yaw rate), which the pitch loop must leave alone
        theta_dot = q * math.cos(phi) - r * math.sin(phi)
        elevator = self.pitch.update(theta_sp - theta, theta_dot, dt, g.elevator_trim)
        return elevator, aileron, clamp(throttle, 0.0, 1.0)


class TECS:
    """Total-energy control (Lambregts): throttle on the total energy rate, pitch on its distribution.

    With specific energy rates normalised by g (dimensionless, like flight-path angles):
        total        STE = h_dot / V + V_dot / g     -> throttle (thrust changes total energy)
        distribution SEB = h_dot / V - V_dot / g     -> pitch (pitch trades height for speed)
    and rate setpoints h_dot_sp = k_h (h_sp - h) (clamped to the climb limit), V_dot_sp = k_v (V_sp - V).
    Gains come from the same plant coefficients: a unit of throttle gives a_v2 m/s^2, so
    throttle = trim + (g / a_v2) PI(STE error); pitch = trim + ff + PI(SEB error) / 2.
    """

    def __init__(self, g: Gains, a_v2: float, altitude_wn: float, speed_wn: float,
                 max_climb_mps: float = 2.5) -> None:
        self.g = g
        self.k_h = altitude_wn  # 1/s: the height error closes at the altitude bandwidth
        self.k_v = speed_wn
        self.max_climb = max_climb_mps
        thr_per_ste = G0_MPS2 / a_v2
        # throttle: unit proportional gain (an energy-rate error of 0.1 asks for the thrust that makes it
        # up); pitch: the classic loop's climb-rate damping (kp / V rad a m/s of climb-rate error);
        # integrals at half the speed bandwidth; no faster: V_dot comes from a noisy airspeed
        self.total = PI(thr_per_ste, 0.5 * speed_wn * thr_per_ste, -g.throttle_trim, 1.0 - g.throttle_trim)
        self.balance = PI(g.tecs_balance_kp, 0.5 * speed_wn, g.min_pitch_rad - g.pitch_trim_rad,
                          g.max_pitch_rad - g.pitch_trim_rad)
        self._v_prev: float | None = None
        self._v_dot = 0.0
        self._h_dot: float | None = None

    def update(self, dt: float, alt_sp: float, speed_sp: float, alt: float, climb_rate: float, airspeed: float,
               cos_phi: float) -> tuple[float, float]:
        """-> (pitch setpoint rad, throttle)."""
        g = self.g
        # airspeed: low-passed (0.5 s) before use, and its rate a filtered difference of that (1 s): a
        # 0.2 m/s sensor at 60 Hz differentiates to 12 m/s^2 of noise, the noisiest signal here
        if self._v_prev is None:
            self._v_f = airspeed
        self._v_f += dt / (0.5 + dt) * (airspeed - self._v_f)
        airspeed = self._v_f
        if self._v_prev is not None:
            a = dt / (1.0 + dt)
            self._v_dot += a * ((airspeed - self._v_prev) / dt - self._v_dot)
        self._v_prev = airspeed
        # climb rate: first-order filtered (0.5 s); the energy errors drive the surfaces directly
        if self._h_dot is None:
            self._h_dot = climb_rate
        self._h_dot += dt / (0.5 + dt) * (climb_rate - self._h_dot)
        climb_rate = self._h_dot
        v = max(airspeed, 1.0)
        h_dot_sp = clamp(self.k_h * (alt_sp - alt), -self.max_climb, self.max_climb)
        v_dot_sp = self.k_v * (speed_sp - airspeed)
        e_h, e_v = (h_dot_sp - climb_rate) / v, (v_dot_sp - self._v_dot) / G0_MPS2
        throttle = g.throttle_trim + self.total.update(e_h + e_v, dt)
        theta_sp = g.pitch_trim_rad + g.pitch_ff_per_rad_bank * (1.0 / cos_phi - 1.0) + self.balance.update(e_h - e_v, dt)
        return clamp(theta_sp, g.min_pitch_rad, g.max_pitch_rad), clamp(throttle, 0.0, 1.0)

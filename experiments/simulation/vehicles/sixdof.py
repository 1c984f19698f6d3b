"""One vehicle interface over both aircraft models, so the runner, guidance and formation never know which runs.

Owns the wiring of an aircraft model to what flies it: ``KinematicVehicles`` (the unicycle fleet,
which holds altitude and airspeed exactly) and ``SixDofVehicles`` (one JSBSim wing per aircraft,
each with its sensors and its autopilot: bank, altitude and airspeed setpoints -> elevons and
throttle at the control rate). Both take ``step(bank_cmd, alt_sp, speed_sp)`` once per integration
step and give ``state()`` (true ``FleetState``, for the logs, the GPS and the radio) and ``extras()``
(model-specific logs, and the total wind at each aircraft for both). ``failure()`` says why a run must
stop (ground strike, empty battery). With turbulence from the shared field (``fdm.turbulence``) both
models sample the same air at every tick: the kinematic model adds the gust to its wind triangle, the
6-DOF model hands it to JSBSim's gust vector.
"""

from __future__ import annotations

import functools
import math

import numpy as np

from autopilot.design import DesignTargets, coefficients_from_linear_model, design_gains
from autopilot.loops import TECS, Autopilot, mix_elevons
from experiments.simulation.config import Config
from fdm.kinematic import FleetState, KinematicFleet, KinematicParams
from fdm.turbulence import FleetAir, milspec_low_altitude

STREAM_WING, STREAM_SENSORS, STREAM_AIR = 3, 4, 11

WIND_VARS = {
    "wind_e_mps": ("m s-1", "total wind at the aircraft (steady + gust), east"),
    "wind_n_mps": ("m s-1", "total wind at the aircraft (steady + gust), north"),
    "wind_u_mps": ("m s-1", "total wind at the aircraft (steady + gust), up"),
}


def build_air(cfg: Config) -> FleetAir | None:
    """The shared turbulence field of the run (None without turbulence or with JSBSim's own)."""
    t = cfg.wind.turbulence
    if t is None or t.source != "field":
        return None
    scales = milspec_low_altitude(t.windspeed_20ft_mps, cfg.turbulence_height_m)
    return FleetAir(scales, cfg.wind.en_mps, t.correlation, len(cfg.aircraft),
                    np.random.SeedSequence(cfg.seed, spawn_key=(STREAM_AIR,)), t.modes)


def initial_heading(course_rad: float, airspeed_mps: float, wind_en: tuple[float, float]) -> float:
    """Heading whose wind triangle gives the ground track `course_rad` (course itself if infeasible)."""
    cross = math.cos(course_rad) * wind_en[1] - math.sin(course_rad) * wind_en[0]
    if abs(cross) >= airspeed_mps:
        return course_rad
    return course_rad - math.asin(cross / airspeed_mps)


class KinematicVehicles:
    def __init__(self, cfg: Config) -> None:
        wind = cfg.wind.en_mps
        ac = cfg.aircraft
        self.fleet = KinematicFleet(
            KinematicParams(max_bank_rad=math.radians(cfg.guidance.max_bank_deg), roll_tau_s=cfg.kinematic.roll_tau_s,
                            wind_en_mps=wind),
            east_m=[a.east_m for a in ac], north_m=[a.north_m for a in ac], up_m=[a.alt_m for a in ac],
            heading_rad=[initial_heading(a.heading_rad, a.airspeed_mps, wind) for a in ac],
            airspeed_mps=[a.airspeed_mps for a in ac],
        )
        self.n = self.fleet.n
        self.dt_s = cfg.step_s
        self._steady = wind
        self._wind = {"wind_e_mps": np.full(self.n, wind[0]), "wind_n_mps": np.full(self.n, wind[1]),
                      "wind_u_mps": np.zeros(self.n)}
        self.air = build_air(cfg)
        self._tick = 0
        if self.air is not None:
            self._v_set = self.fleet.airspeed_mps.copy()
            self._dv = np.zeros(self.n)
            self._gust_h = None
            self._lag = math.exp(-self.dt_s / cfg.kinematic.airspeed_tau_s)
            self._fly_air()

    def _fly_air(self) -> None:
        """Sample the field at every aircraft and fly it: the gust enters the wind triangle; the
        air-relative speed takes a change of wind along the heading at once (the aircraft's inertia)
        and returns to the setpoint with airspeed_tau_s (the airspeed hold). A steady wind changes nothing."""
        f = self.fleet
        g = self.air.gust(self._tick * self.dt_s, f.east_m, f.north_m, f.up_m)
        if self._gust_h is not None:
            de, dn = g[0] - self._gust_h[0], g[1] - self._gust_h[1]
            self._dv = self._dv * self._lag - (de * f.heading_e + dn * f.heading_n)
        self._gust_h = g[:2]
        w = self._wind
        w["wind_e_mps"][:] = self._steady[0] + g[0]
        w["wind_n_mps"][:] = self._steady[1] + g[1]
        w["wind_u_mps"][:] = g[2]
        f.set_air(w["wind_e_mps"], w["wind_n_mps"], np.maximum(self._v_set + self._dv, 0.3 * self._v_set))

    def state(self) -> FleetState:
        return self.fleet.state()

    def step(self, bank_cmd, alt_sp, speed_sp) -> None:
        self.fleet.step(bank_cmd, self.dt_s)  # holds altitude and airspeed: perfect hold by construction
        self._tick += 1
        if self.air is not None:
            self._fly_air()

    def extras(self) -> dict[str, np.ndarray]:
        return self._wind

    def failure(self) -> str | None:
        return None


SIXDOF_VARS = {
    "pitch_rad": ("rad", "pitch attitude, positive nose up"),
    "yaw_rad": ("rad", "nose direction, ENU angle counter-clockwise from east"),
    "alpha_rad": ("rad", "angle of attack"),
    "elevon_left_rad": ("rad", "left elevon, positive trailing edge up"),
    "elevon_right_rad": ("rad", "right elevon, positive trailing edge up"),
    "throttle": ("1", "ESC duty command"),
    "rpm": ("rpm", "propeller speed"),
    "current_a": ("A", "battery current"),
    "voltage_v": ("V", "battery terminal voltage"),
    "soc": ("1", "battery state of charge"),
    "energy_used_j": ("J", "energy drawn from the battery"),
    "esc_limit": ("1", "ESC soft current/voltage limit on the duty (1: not limiting)"),
    "alt_sp_m": ("m", "altitude setpoint"),
    "airspeed_sp_mps": ("m s-1", "airspeed setpoint"),
}


@functools.cache
def trimmed_design(model: str, pack: str, airspeed_mps: float, origin: tuple[float, float, float],
                   targets: DesignTargets = DesignTargets()):
    """Level trim, linear model and designed gains at one airspeed (once per process)."""
    from fdm.jsbsim_wing import GeodeticOrigin, JSBSimWing, WingInit, WingParams
    from fdm.linmodel import control_matrix, state_matrix
    from fdm.trim import trim_level

    wing = JSBSimWing(WingParams(model=model, pack=pack, origin=GeodeticOrigin(*origin)), WingInit(), seed=1)
    tp = trim_level(wing, airspeed_mps)
    A, B = state_matrix(wing, tp), control_matrix(wing, tp)
    coeffs = coefficients_from_linear_model(A, B, airspeed_mps, tp.pitch_rad, tp.elevator, tp.throttle, tp.alpha_rad)
    return tp, coeffs, design_gains(coeffs, targets)


class _Noise:
    """Pre-drawn standard normals in blocks: one generator per aircraft, same draws whatever the rate."""

    def __init__(self, rng: np.random.Generator, width: int, block: int = 4096) -> None:
        self.rng, self.width, self.block = rng, width, block
        self._buf = rng.standard_normal((block, width)).tolist()
        self._i = 0

    def next(self) -> list[float]:
        if self._i == self.block:
            self._buf = self.rng.standard_normal((self.block, self.width)).tolist()
            self._i = 0
        row = self._buf[self._i]
        self._i += 1
        return row


class SixDofVehicles:
    """JSBSim wings flown by the Python autopilot on sensed attitude, rates, altitude and airspeed."""

    def __init__(self, cfg: Config) -> None:
        from fdm.jsbsim_wing import GeodeticOrigin, JSBSimWing, Turbulence, WingParams
        from fdm.trim import wing_init

        j = cfg.jsbsim
        self.cfg = cfg
        self.n = len(cfg.aircraft)
        self.dt_s = cfg.step_s  # one tick: the control period
        self.fdm_dt_s = 1.0 / j.fdm_rate_hz
        self.substeps = int(round(j.fdm_rate_hz / j.control_rate_hz))  # FDM steps per control tick
        origin = (cfg.origin.lat_deg, cfg.origin.lon_deg, cfg.origin.alt_m)
        params = WingParams(model=j.aircraft, pack=j.pack, dt_s=self.fdm_dt_s, origin=GeodeticOrigin(*origin),
                            esc_brake=j.esc_brake)
        we, wn = cfg.wind.en_mps
        t = cfg.wind.turbulence
        self.air = build_air(cfg)  # the shared field; JSBSim's own turbulence is off with it
        turb = None if t is None or self.air is not None else Turbulence(t.windspeed_20ft_mps, t.severity_index, t.form)
        max_bank = math.radians(cfg.guidance.max_bank_deg)
        targets = DesignTargets(**cfg.autopilot.design_targets(), control_period_s=1.0 / j.control_rate_hz)
        self.wings, self.autopilots, self.noise, self.bias, self.gains = [], [], [], [], []  # gains: for inspection
        s = cfg.sensors
        self._sd = (math.radians(s.attitude_noise_deg), math.radians(s.attitude_noise_deg),
                    math.radians(s.rate_noise_dps), math.radians(s.rate_noise_dps), math.radians(s.rate_noise_dps),
                    s.altitude_noise_m, s.airspeed_noise_mps, s.climb_rate_noise_mps)
        for a in cfg.aircraft:
            tp, coeffs, gains = trimmed_design(j.aircraft, j.pack, a.airspeed_mps, origin, targets)
            # one JSBSim seed per aircraft id (paired across fleets, as the sensors' streams are), or one for
            # all when JSBSim's own turbulence is identical (same gusts in time)
            identical = t is not None and t.correlation == "identical"
            seq = np.random.SeedSequence(cfg.seed, spawn_key=(STREAM_WING,) if identical else (STREAM_WING, a.id))
            wing = JSBSimWing(params, wing_init(tp, a.east_m, a.north_m, a.alt_m, a.heading_rad, soc=j.initial_soc),
                              seed=int(seq.generate_state(1)[0] % 2**31), wind_enu_mps=(we, wn, 0.0), turbulence=turb)
            self.wings.append(wing)
            self.gains.append(gains)
            tecs = None
            if cfg.autopilot.vertical == "tecs":
                tecs = TECS(gains, coeffs.a_v2, targets.altitude_wn, targets.speed_wn)
            self.autopilots.append(Autopilot(gains, max_bank, tecs))
            rng = np.random.default_rng(np.random.SeedSequence(cfg.seed, spawn_key=(STREAM_SENSORS, a.id)))  # by id: paired
            self.bias.append(tuple(math.radians(s.rate_bias_dps) * b for b in rng.standard_normal(3)))
            self.noise.append(_Noise(rng, 8))
        n = self.n
        self._arr = {k: np.zeros(n) for k in ("east_m", "north_m", "up_m", "vel_e_mps", "vel_n_mps", "airspeed_mps",
                                              "heading_e", "heading_n", "bank_rad")}
        self._extra = {k: np.zeros(n) for k in {**SIXDOF_VARS, **WIND_VARS}}
        self._tick = 0
        self._failure: str | None = None
        a = self._arr
        self._fleet_state = FleetState(a["east_m"], a["north_m"], a["up_m"], a["vel_e_mps"], a["vel_n_mps"],
                                       a["airspeed_mps"], a["heading_e"], a["heading_n"], a["bank_rad"])
        self._extra["alt_sp_m"][:] = [a.alt_m for a in cfg.aircraft]
        self._extra["airspeed_sp_mps"][:] = [a.airspeed_mps for a in cfg.aircraft]
        self._per_aircraft = list(zip(self.autopilots, self.wings, [nz.next for nz in self.noise], self.bias))
        self._read_all([w.sense() for w in self.wings])

    def _read_all(self, states: list[tuple[float, ...]]) -> None:
        """The autopilot's view of every aircraft (plain tuples), and the fleet arrays from it."""
        self._states = states
        cols = np.array(states).T  # one conversion, then row views: cheaper than per-column lists
        a = self._arr
        a["east_m"][:], a["north_m"][:], a["up_m"][:] = cols[0], cols[1], cols[2]
        a["vel_e_mps"][:], a["vel_n_mps"][:], a["airspeed_mps"][:] = cols[3], cols[4], cols[5]
        np.cos(cols[8], out=a["heading_e"])
        np.sin(cols[8], out=a["heading_n"])
        a["bank_rad"][:] = cols[6]
        self._extras_tick = -1

    _EXTRA_COLS = ("pitch_rad", "yaw_rad", "alpha_rad", "elevon_left_rad", "elevon_right_rad", "throttle", "rpm",
                   "current_a", "voltage_v", "soc", "energy_used_j", "esc_limit")

    def _read_extras(self) -> None:
        """The logged extras (servos, propeller, battery) and the failure checks, at the log rate.

        A ground strike is latched inside JSBSim at every FDM step (contact/strike), so checking it
        here misses none; the time reported is the check's.
        """
        if self._extras_tick == self._tick:
            return
        self._extras_tick = self._tick
        rows = [w.log_values() for w in self.wings]
        cols = np.array([r[:12] for r in rows]).T
        x = self._extra
        for name, col in zip(self._EXTRA_COLS, cols):
            x[name][:] = col
        for i, w in enumerate(self.wings):
            x["wind_e_mps"][i], x["wind_n_mps"][i], x["wind_u_mps"][i] = w.wind_enu()
        if self._failure is None:
            t = self._tick * self.dt_s
            for i, (r, s) in enumerate(zip(rows, self._states)):
                ac = self.cfg.aircraft[i].id
                if r[12]:
                    self._failure = f"ground strike: aircraft {ac} at t={t:.2f} s"
                elif r[9] <= 0.0:
                    self._failure = f"battery empty: aircraft {ac} at t={t:.2f} s"
                elif not all(math.isfinite(v) for v in (s[0], s[1], s[2], s[6], s[5])):
                    self._failure = f"diverged: non-finite state of aircraft {ac} at t={t:.2f} s"
                else:
                    continue
                break

    def state(self) -> FleetState:
        return self._fleet_state  # its arrays are refreshed in place at every tick

    def extras(self) -> dict[str, np.ndarray]:
        """Read at the log rate: the full state of each wing is dearer than the autopilot's view."""
        self._read_extras()
        return self._extra

    def failure(self) -> str | None:
        self._read_extras()
        return self._failure

    def step(self, bank_cmd, alt_sp, speed_sp) -> None:
        """One control tick: the autopilots act on the state read at its start, then the FDM runs
        its substeps (120 Hz under a 60 Hz autopilot by default)."""
        dt = self.dt_s
        sd0, sd1, sd2, sd3, sd4, sd5, sd6, sd7 = self._sd
        n_sub = self.substeps
        banks, alts, speeds = np.asarray(bank_cmd).tolist(), np.asarray(alt_sp).tolist(), np.asarray(speed_sp).tolist()
        if self.air is not None:  # the air at each aircraft now, held over the tick's FDM steps
            a = self._arr
            g = self.air.gust(self._tick * dt, a["east_m"], a["north_m"], a["up_m"]).T.tolist()
            for w, (ge, gn, gu) in zip(self.wings, g):
                w.set_gust_enu(ge, gn, gu)
        states = []
        for s, bank, alt, speed, (ap, w, noise, (bp, bq, br)) in zip(self._states, banks, alts, speeds,
                                                                   self._per_aircraft):
            e = noise()
            # s = (east, north, up, ve, vn, airspeed, roll, pitch, yaw, p, q, r, vu)
            elevator, aileron, throttle = ap.update(
                dt, bank, alt, speed,
                s[6] + sd0 * e[0], s[7] + sd1 * e[1], s[9] + bp + sd2 * e[2],
                s[10] + bq + sd3 * e[3], s[11] + br + sd4 * e[4], s[2] + sd5 * e[5], s[5] + sd6 * e[6],
                s[12] + sd7 * e[7],  # climb rate (GPS/baro vertical velocity)
            )
            left, right = mix_elevons(elevator, aileron)
            states.append(w.fly(left, right, throttle, n_sub))
        x = self._extra
        x["alt_sp_m"][:], x["airspeed_sp_mps"][:] = alts, speeds
        self._tick += 1
        self._read_all(states)


def build_vehicles(cfg: Config):
    return KinematicVehicles(cfg) if cfg.model == "kinematic" else SixDofVehicles(cfg)


__all__ = ["build_vehicles", "build_air", "KinematicVehicles", "SixDofVehicles", "SIXDOF_VARS", "WIND_VARS",
           "initial_heading"]

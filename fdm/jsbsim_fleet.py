"""The JSBSim wings of a run read and written in one pass per control tick, through their bound nodes.

Owns the fleet's hot path over ``fdm.jsbsim_wing.JSBSimWing``: the elevon and throttle commands of
every wing written, its FDM steps run, and the autopilot's view of every wing read back, as one loop
over the wings that calls the property nodes' bound ``set_double_value`` / ``get_double_value`` (the
cheapest access the JSBSim Python API offers: ``bench/bench_wing_io.py`` measures it against
``fdm[name]`` and ``get_property_value``) and hands the rows out as one array. The numbers are
``JSBSimWing.fly()``, ``sense()`` and ``log_values()``'s, bit for bit: the same reads and the same
float operations, in the same order. Like the wing, it never imports ``autopilot``, ``formation`` or
``experiments``.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from fdm.jsbsim_wing import _A, _E2, _HALF_PI, _TWO_PI, FT, JSBSimWing

# the columns of sense() (and of WingFleet.fly/sense rows)
SENSE_FIELDS = ("east_m", "north_m", "up_m", "vel_e_mps", "vel_n_mps", "airspeed_mps", "roll_rad", "pitch_rad",
                "yaw_rad", "p_radps", "q_radps", "r_radps", "vel_u_mps")
# the columns of log_values() (ground_strike as 1.0 / 0.0 here)
LOG_FIELDS = ("pitch_rad", "yaw_rad", "alpha_rad", "elevon_left_rad", "elevon_right_rad", "throttle", "rpm",
              "current_a", "voltage_v", "soc", "energy_used_j", "esc_limit", "ground_strike")


# from this many wings on, "auto" converts the reads to SI/ENU as arrays rather than wing by wing in plain
# floats. Measured (bench/bench_sixdof_parts.py, bench/bench_wing_io.py) the array form never won by
# more than the noise: at 100 wings the I/O is bound by the property reads themselves (each wing's
# nodes are cold after the other wings' run()), not by the conversion. So "auto" stays wing by wing.
ARRAYS_FROM = 10**9


class WingFleet:
    """n ``JSBSimWing`` driven together: ``fly`` = every wing's ``fly()``, rows of an (n, 13) array.

    convert: "python" (wing by wing), "numpy" (the fleet's reads as arrays; the sines and cosines of
    latitude and longitude still from ``math``, as sense() takes them) or "auto" (by ``ARRAYS_FROM``).
    """

    def __init__(self, wings: Sequence[JSBSimWing], convert: str = "auto") -> None:
        if convert not in ("auto", "python", "numpy"):
            raise ValueError(f"convert: auto, python or numpy, got {convert!r}")
        self.wings = list(wings)
        self.n = len(self.wings)
        self.convert = ("numpy" if self.n >= ARRAYS_FROM else "python") if convert == "auto" else convert
        w = self.wings
        self._x0 = np.array([x._enu.x0 for x in w])
        self._y0 = np.array([x._enu.y0 for x in w])
        self._z0 = np.array([x._enu.z0 for x in w])
        self._rot = [np.array([x._enu.r[i][j] for x in w]) for i in range(3) for j in range(3)]
        self._steps = [(x, x._set_el, x._set_er, x._set_thr, x._run) for x in w]
        # per wing: its bound setters, its run, its sense getters and its frame constants
        self._io = [(x, x._set_el, x._set_er, x._set_thr, x._run, x._sense_getters, x._enu.x0, x._enu.y0,
                     x._enu.z0, x._enu.r) for x in w]
        self._log_getters = [g for x in w for g in x._log_getters]
        self._sense_getters = [g for x in w for g in x._sense_getters]

    def fly(self, elevon_left, elevon_right, throttle, n_steps: int) -> np.ndarray:
        """Every wing's ``fly(left, right, throttle, n_steps)`` (inputs: one element per wing), in one
        pass: -> the rows of their ``sense()``, (n, 13) in ``SENSE_FIELDS`` order."""
        if self.convert == "numpy":
            return self._fly_numpy(elevon_left, elevon_right, throttle, n_steps)
        rows = self.fly_rows(np.asarray(elevon_left, dtype=float).tolist(), np.asarray(elevon_right, dtype=float).tolist(),
                             np.asarray(throttle, dtype=float).tolist(), n_steps)
        return np.array(rows, dtype=float).reshape(self.n, 13)

    def fly_rows(self, elevon_left: Sequence[float], elevon_right: Sequence[float], throttle: Sequence[float],
                 n_steps: int) -> list[tuple[float, ...]]:
        """``fly`` on plain floats, for small fleets: -> each wing's ``sense()`` tuple (a list)."""
        rows = []
        append = rows.append
        sin, cos, sqrt = math.sin, math.cos, math.sqrt
        pi = math.pi
        for (w, set_el, set_er, set_thr, run, g, x0, y0, z0, rot), left, right, thr in zip(
                self._io, elevon_left, elevon_right, throttle):
            set_el(-1.0 if left < -1.0 else 1.0 if left > 1.0 else left)
            set_er(-1.0 if right < -1.0 else 1.0 if right > 1.0 else right)
            d = 0.0 if thr < 0.0 else 1.0 if thr > 1.0 else thr
            w._duty = d
            set_thr(d)
            if w._fresh:
                w.step(n_steps)
            else:
                for _ in range(n_steps):
                    run()
                w._tick += n_steps
            # JSBSimWing.sense(), inlined
            lat, lon, h, vn, ve, vd, psi, vt, phi, theta, p, q, r = (
                g[0](), g[1](), g[2](), g[3](), g[4](), g[5](), g[6](), g[7](), g[8](), g[9](), g[10](), g[11](),
                g[12]())
            sl, cl = sin(lat), cos(lat)
            nn = _A / sqrt(1.0 - _E2 * sl * sl)
            h *= FT
            dx = (nn + h) * cl * cos(lon) - x0
            dy = (nn + h) * cl * sin(lon) - y0
            dz = (nn * (1.0 - _E2) + h) * sl - z0
            (r00, r01, _), (r10, r11, r12), (r20, r21, r22) = rot
            yaw = _HALF_PI - psi
            if yaw > pi:
                yaw -= _TWO_PI
            elif yaw <= -pi:
                yaw += _TWO_PI
            append((r00 * dx + r01 * dy, r10 * dx + r11 * dy + r12 * dz, r20 * dx + r21 * dy + r22 * dz,
                    ve * FT, vn * FT, vt * FT, phi, theta, yaw, p, q, r, -vd * FT))
        return rows

    def _fly_numpy(self, elevon_left, elevon_right, throttle, n_steps: int) -> np.ndarray:
        for (w, set_el, set_er, set_thr, run), left, right, thr in zip(
                self._steps, np.asarray(elevon_left, dtype=float).tolist(), np.asarray(elevon_right, dtype=float).tolist(),
                np.asarray(throttle, dtype=float).tolist()):
            set_el(-1.0 if left < -1.0 else 1.0 if left > 1.0 else left)
            set_er(-1.0 if right < -1.0 else 1.0 if right > 1.0 else right)
            d = 0.0 if thr < 0.0 else 1.0 if thr > 1.0 else thr
            w._duty = d
            set_thr(d)
            if w._fresh:
                w.step(n_steps)
            else:
                for _ in range(n_steps):
                    run()
                w._tick += n_steps
        return self._sense_numpy()

    def _sense_numpy(self) -> np.ndarray:
        """JSBSimWing.sense() of every wing, the same operations on arrays (trigonometry from math)."""
        raw = np.array([g() for g in self._sense_getters], dtype=float).reshape(self.n, 13)
        lat, lon = raw[:, 0].tolist(), raw[:, 1].tolist()
        sin, cos = math.sin, math.cos
        sl, cl = np.array([sin(x) for x in lat]), np.array([cos(x) for x in lat])
        slon, clon = np.array([sin(x) for x in lon]), np.array([cos(x) for x in lon])
        nn = _A / np.sqrt(1.0 - _E2 * sl * sl)
        h = raw[:, 2] * FT
        nh = nn + h
        dx = nh * cl * clon - self._x0
        dy = nh * cl * slon - self._y0
        dz = (nn * (1.0 - _E2) + h) * sl - self._z0
        r00, r01, _, r10, r11, r12, r20, r21, r22 = self._rot
        out = np.empty((self.n, 13))
        out[:, 0] = r00 * dx + r01 * dy
        out[:, 1] = r10 * dx + r11 * dy + r12 * dz
        out[:, 2] = r20 * dx + r21 * dy + r22 * dz
        out[:, 3] = raw[:, 4] * FT
        out[:, 4] = raw[:, 3] * FT
        out[:, 5] = raw[:, 7] * FT
        out[:, 6:8] = raw[:, 8:10]
        yaw = _HALF_PI - raw[:, 6]
        out[:, 8] = np.where(yaw > math.pi, yaw - _TWO_PI, np.where(yaw <= -math.pi, yaw + _TWO_PI, yaw))
        out[:, 9:12] = raw[:, 10:13]
        out[:, 12] = -raw[:, 5] * FT
        return out

    def sense(self) -> np.ndarray:
        """Every wing's ``sense()``, (n, 13) in ``SENSE_FIELDS`` order."""
        if self.convert == "numpy":
            return self._sense_numpy()
        return np.array([w.sense() for w in self.wings], dtype=float).reshape(self.n, 13)

    def log_values(self) -> np.ndarray:
        """Every wing's ``log_values()``, (n, 13) in ``LOG_FIELDS`` order, ground_strike 1.0 or 0.0."""
        if self.convert == "python":
            return np.array([w.log_values() for w in self.wings], dtype=float).reshape(self.n, 13)
        raw = np.array([g() for g in self._log_getters], dtype=float).reshape(self.n, 12)
        out = np.empty((self.n, 13))
        yaw = _HALF_PI - raw[:, 1]
        out[:, 0] = raw[:, 0]
        out[:, 1] = np.where(yaw > math.pi, yaw - _TWO_PI, np.where(yaw <= -math.pi, yaw + _TWO_PI, yaw))
        out[:, 2:5] = raw[:, 2:5]
        out[:, 5] = [w._duty for w in self.wings]
        out[:, 6:12] = raw[:, 5:11]
        out[:, 12] = raw[:, 11] > 0.5
        return out

    def set_gust_enu(self, east_mps, north_mps, up_mps) -> None:
        """Every wing's ``set_gust_enu`` (one element per wing)."""
        for w, e, n, u in zip(self.wings, np.asarray(east_mps, dtype=float).tolist(),
                              np.asarray(north_mps, dtype=float).tolist(), np.asarray(up_mps, dtype=float).tolist()):
            w.set_gust_enu(e, n, u)

    def wind_enu(self) -> np.ndarray:
        """Every wing's ``wind_enu()``, (n, 3) east, north, up (m/s)."""
        return np.array([w.wind_enu() for w in self.wings], dtype=float).reshape(self.n, 3)


__all__ = ["WingFleet", "SENSE_FIELDS", "LOG_FIELDS"]

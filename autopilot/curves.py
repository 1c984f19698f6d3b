"""Closed planar curves phi(p) = 0 for the guidance vector field, and the arc-length phase along them.

Owns each curve's implicit function with its gradient and Hessian (for the GVF), the family of level
sets that the formation's control input u shifts the curve along, the length L(u) of those level sets,
the orbital phase of a position (the normalised arc length of its projection on the curve) and the
signed distance to a shifted curve. Pure geometry in SI units, vectorised over aircraft; it never
reads a config, a dataset or true state (the caller passes whatever position the aircraft senses).

Scaling: the circle is phi = (x - c_e)^2 + (y - c_n)^2 - R^2 (m^2), the form the paper's gain ke
(1/m^2) is written for. The ellipse is scaled by a*b so that it reduces to the same circle when
a = b; the racetrack is phi = D^2 - r^2 with D the distance to its centre segment, which is the
circle's phi on each half circle. ke means the same thing on the three.

Phase: theta = 2 pi sigma / L, sigma the arc length of the nearest point of the nominal curve
(u = 0), counted counter-clockwise from the curve's origin: the point on its own +x axis (east
for a circle, the end of the semi-axis a of an ellipse, the middle of the racetrack's +x half
circle). Counter-clockwise like the circle's polar angle, so the consensus law with its s (+1
clockwise) is unchanged, and for a circle theta is exactly atan2(dy, dx). At constant ground speed V
on the curve theta changes at the uniform rate -s 2 pi V / L.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import ClassVar, NamedTuple, Protocol

import numpy as np

# scipy.special (0.3 s to import) only where an ellipse's arc length is needed: a circle run never needs it

from fdm.earth import wrap_pi

TWO_PI = 2.0 * math.pi


class CurveEval(NamedTuple):
    """phi, gradient (gx, gy) and Hessian (hxx, hxy, hyy); arrays or scalars that broadcast."""

    phi: np.ndarray
    gx: np.ndarray
    gy: np.ndarray
    hxx: np.ndarray | float
    hxy: np.ndarray | float
    hyy: np.ndarray | float


class Curve(Protocol):
    center_en_m: tuple[float, float]

    def evaluate(self, east_m: np.ndarray, north_m: np.ndarray, scale_m=0.0) -> CurveEval:
        """Evaluate at the positions; scale_m shifts the level set by that many metres (u_r)."""
        ...

    def length_m(self, scale_m=0.0) -> float:
        """Length L(u) of the level set shifted by scale_m."""
        ...

    def length_rate(self) -> float:
        """dL/du at u = 0 (dimensionless): 2 pi for a circle and a racetrack."""
        ...

    def phase_rad(self, east_m, north_m):
        """Arc-length phase 2 pi sigma / L of the positions' projections on the nominal curve."""
        ...

    def distance_m(self, east_m, north_m, scale_m=0.0):
        """Signed distance (positive outside) to the level set shifted by scale_m."""
        ...

    def points(self, n: int = 361, scale_m: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
        """A closed polyline (first point repeated) along the shifted curve, for drawing."""
        ...

    def params(self) -> dict:
        """The curve as a JSON-able dict (curve_from_params reads it back)."""
        ...

    def smallest_size_m(self) -> float:
        """How far the level set can shrink (m) before the curve degenerates: the bound on |u_r|."""
        ...


class CurveKind(Protocol):
    """A curve class as the registry ``CURVES`` holds it: the config builds it from the trajectory keys
    it names (``config_keys``: ``trajectory.radius_m``, ``semi_axes_m``, ``straight_m``, or any key of
    ``trajectory.params``), its centre and its rotation (rad, counter-clockwise from east)."""

    config_keys: ClassVar[tuple[str, ...]]

    @classmethod
    def from_config(cls, center_en_m: tuple[float, float], rotation_rad: float, **keys) -> Curve: ...


# --- what every closed curve derives from its length ---
class _ClosedCurve:
    def equivalent_radius_m(self) -> float:
        """R = L / 2 pi, the radius of the circle of the same length (a circle's own radius)."""
        return self.length_m() / TWO_PI

    def gain_scale(self) -> float:
        """2 pi / (dL/du): multiplies the formation gain k so that a phase error of one radian changes
        the lap length by 2 pi k metres, as k metres of radius do on a circle. 1 for circles and racetracks."""
        return TWO_PI / self.length_rate()

    def orbital_rate_rps(self, speed_mps):
        """|theta_dot| at the ground speed speed_mps on the nominal curve: 2 pi V / L."""
        return speed_mps * (TWO_PI / self.length_m())


def _to_local(curve, east_m, north_m):
    """Positions in the curve's own frame (x along rotation_rad)."""
    c, s = math.cos(curve.rotation_rad), math.sin(curve.rotation_rad)
    dx = np.asarray(east_m, dtype=float) - curve.center_en_m[0]
    dy = np.asarray(north_m, dtype=float) - curve.center_en_m[1]
    return c * dx + s * dy, -s * dx + c * dy


def _to_enu(curve, xr, yr):
    c, s = math.cos(curve.rotation_rad), math.sin(curve.rotation_rad)
    return curve.center_en_m[0] + c * xr - s * yr, curve.center_en_m[1] + s * xr + c * yr


@dataclass(frozen=True)
class Circle(_ClosedCurve):
    center_en_m: tuple[float, float]
    radius_m: float

    config_keys: ClassVar[tuple[str, ...]] = ("radius_m",)

    @classmethod
    def from_config(cls, center_en_m, rotation_rad, radius_m):
        return cls(center_en_m, radius_m)

    def smallest_size_m(self) -> float:
        return self.radius_m

    def evaluate(self, east_m, north_m, scale_m=0.0) -> CurveEval:
        dx = east_m - self.center_en_m[0]
        dy = north_m - self.center_en_m[1]
        r = self.radius_m + scale_m
        return CurveEval(dx * dx + dy * dy - r * r, 2.0 * dx, 2.0 * dy, 2.0, 0.0, 2.0)

    def length_m(self, scale_m=0.0):
        return TWO_PI * (self.radius_m + scale_m)

    def length_rate(self) -> float:
        return TWO_PI

    def equivalent_radius_m(self) -> float:
        return self.radius_m

    def orbital_rate_rps(self, speed_mps):
        return speed_mps / self.radius_m

    def phase_rad(self, east_m, north_m):
        # the same operations as the circle-only code had, so that circle runs stay bit-identical
        return np.arctan2(north_m - self.center_en_m[1], east_m - self.center_en_m[0])

    def distance_m(self, east_m, north_m, scale_m=0.0):
        return np.hypot(east_m - self.center_en_m[0], north_m - self.center_en_m[1]) - (self.radius_m + scale_m)

    def points(self, n: int = 361, scale_m: float = 0.0):
        th = np.linspace(0.0, TWO_PI, n)
        r = self.radius_m + scale_m
        return self.center_en_m[0] + r * np.cos(th), self.center_en_m[1] + r * np.sin(th)

    def params(self) -> dict:
        return {"type": "circle", "center_en_m": list(self.center_en_m), "radius_m": self.radius_m}


def _ellipse_foot(x, y, a, b, iterations: int = 36, newton: int = 3):
    """Nearest point (xf, yf) of the ellipse (x/a)^2 + (y/b)^2 = 1 to (x, y), vectorised.

    D. Eberly's robust method ("Distance from a point to an ellipse, an ellipsoid, or a
    hyperellipsoid", Geometric Tools, 2013): in the first quadrant with e0 >= e1 the foot is
    x_i = r_i y_i / (s + r_i) for the unique root s of F(s) = sum (r_i z_i / (s + r_i))^2 - 1 on a
    bracket found in closed form, located here by 36 bisections (the bracket shrinks by 7e-11) and
    finished by 3 Newton steps kept inside the bracket (quadratic: to rounding; ~1e-15 relative, down
    to ~1e-6 m within 1e-7 m of the major axis inside the evolute, where the root nears the pole at
    s = -1). Points on (or within 1e-9 e1 of) the major axis are handled apart.
    """
    x, y, a, b = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (x, y, a, b)))
    swap = b > a  # work with e0 >= e1
    e0, e1 = np.where(swap, b, a), np.where(swap, a, b)
    y0, y1 = np.abs(np.where(swap, y, x)), np.abs(np.where(swap, x, y))
    z0, z1 = y0 / e0, y1 / e1
    g = z0 * z0 + z1 * z1 - 1.0
    r0 = (e0 / e1) ** 2
    n0 = r0 * z0
    lo = z1 - 1.0
    hi = np.where(g < 0.0, 0.0, np.hypot(n0, z1) - 1.0)
    with np.errstate(divide="ignore", invalid="ignore"):  # y1 = 0 puts a pole at the bracket's end
        for _ in range(iterations):
            mid = 0.5 * (lo + hi)
            f = (n0 / (mid + r0)) ** 2 + (z1 / (mid + 1.0)) ** 2 - 1.0
            pos = f > 0.0
            lo = np.where(pos, mid, lo)
            hi = np.where(pos, hi, mid)
        s = 0.5 * (lo + hi)
        # F is convex and decreasing on the bracket: Newton steps, kept inside it, finish the job
        for _ in range(newton):
            q0, q1 = n0 / (s + r0), z1 / (s + 1.0)
            f = q0 * q0 + q1 * q1 - 1.0
            df = -2.0 * (q0 * q0 / (s + r0) + q1 * q1 / (s + 1.0))
            s = np.clip(s - f / df, lo, hi)
        f0, f1 = r0 * y0 / (s + r0), y1 / (s + 1.0)
        # on the major axis (y1 = 0): the foot leaves the axis when the point is inside the evolute
        denom = e0 * e0 - e1 * e1
        xde = np.where(denom > 0.0, e0 * y0 / np.where(denom > 0.0, denom, 1.0), np.inf)
        inside = xde < 1.0
        a0 = np.where(inside, e0 * xde, e0)
        a1 = np.where(inside, e1 * np.sqrt(np.maximum(0.0, 1.0 - xde * xde)), 0.0)
    # within 1e-9 e1 of the major axis the root s -> -1 is lost to rounding in s + 1; the on-axis foot
    # is then exact to ~1e-9 e1
    on_axis = z1 < 1e-9
    f0, f1 = np.where(on_axis, a0, f0), np.where(on_axis, a1, f1)
    f0 = np.where(g == 0.0, y0, f0)
    f1 = np.where(g == 0.0, y1, f1)
    # back to the signs and the order of the input
    f0, f1 = np.copysign(f0, np.where(swap, y, x)), np.copysign(f1, np.where(swap, x, y))
    return np.where(swap, f1, f0), np.where(swap, f0, f1)


@dataclass(frozen=True)
class Ellipse(_ClosedCurve):
    """Ellipse with semi-axes a (along the rotated x axis) and b, rotated by rotation_rad (CCW).

    The control input u shifts it to the ellipse of semi-axes a + u, b + u (the same distance u at
    its four vertices; the circle's R + u when a = b).
    """

    center_en_m: tuple[float, float]
    a_m: float
    b_m: float
    rotation_rad: float = 0.0

    config_keys: ClassVar[tuple[str, ...]] = ("semi_axes_m",)

    @classmethod
    def from_config(cls, center_en_m, rotation_rad, semi_axes_m):
        return cls(center_en_m, *semi_axes_m, rotation_rad)

    def smallest_size_m(self) -> float:
        return min(self.a_m, self.b_m)

    def evaluate(self, east_m, north_m, scale_m=0.0) -> CurveEval:
        c, s = np.cos(self.rotation_rad), np.sin(self.rotation_rad)
        dx = east_m - self.center_en_m[0]
        dy = north_m - self.center_en_m[1]
        xr = c * dx + s * dy
        yr = -s * dx + c * dy
        a = self.a_m + scale_m
        b = self.b_m + scale_m
        ka, kb = b / a, a / b  # phi = (b/a) xr^2 + (a/b) yr^2 - a b
        phi = ka * xr * xr + kb * yr * yr - a * b
        gxr, gyr = 2.0 * ka * xr, 2.0 * kb * yr
        gx = c * gxr - s * gyr
        gy = s * gxr + c * gyr
        # H = R^T diag(2ka, 2kb) R
        hxx = 2.0 * (ka * c * c + kb * s * s)
        hyy = 2.0 * (ka * s * s + kb * c * c)
        hxy = 2.0 * (ka - kb) * c * s
        return CurveEval(phi, gx, gy, hxx, hxy, hyy)

    def _arc(self, t, a, b):
        """Arc length from the +x vertex to the parametric angle t of (a cos t, b sin t):
        the integral of sqrt(a^2 sin^2 + b^2 cos^2) = b E(t | 1 - a^2/b^2) (scipy takes m < 0)."""
        from scipy.special import ellipeinc

        return b * ellipeinc(t, 1.0 - (a / b) ** 2)

    def length_m(self, scale_m=0.0):
        from scipy.special import ellipe

        a, b = self.a_m + scale_m, self.b_m + scale_m
        return 4.0 * b * ellipe(1.0 - (a / b) ** 2)

    def length_rate(self) -> float:
        # dL/du by a central difference of the exact length (L is smooth; error ~ h^2 L''' / 6)
        h = 1e-4 * min(self.a_m, self.b_m)
        return float((self.length_m(h) - self.length_m(-h)) / (2.0 * h))

    def phase_rad(self, east_m, north_m):
        xr, yr = _to_local(self, east_m, north_m)
        xf, yf = _ellipse_foot(xr, yr, self.a_m, self.b_m)
        t = np.arctan2(yf / self.b_m, xf / self.a_m)
        return wrap_pi(TWO_PI * self._arc(t, self.a_m, self.b_m) / self.length_m())

    def distance_m(self, east_m, north_m, scale_m=0.0):
        xr, yr = _to_local(self, east_m, north_m)
        a, b = self.a_m + scale_m, self.b_m + scale_m
        xf, yf = _ellipse_foot(xr, yr, a, b)
        d = np.hypot(xr - xf, yr - yf)
        return np.where((xr / a) ** 2 + (yr / b) ** 2 < 1.0, -d, d)

    def points(self, n: int = 361, scale_m: float = 0.0):
        t = np.linspace(0.0, TWO_PI, n)
        return _to_enu(self, (self.a_m + scale_m) * np.cos(t), (self.b_m + scale_m) * np.sin(t))

    def params(self) -> dict:
        return {"type": "ellipse", "center_en_m": list(self.center_en_m), "semi_axes_m": [self.a_m, self.b_m],
                "rotation_rad": self.rotation_rad}


@dataclass(frozen=True)
class Racetrack(_ClosedCurve):
    """Two straights of length straight_m joined by half circles of radius radius_m (a stadium), the
    straights along the direction rotation_rad (CCW from east), centred on center_en_m.

    phi = D^2 - (r + u)^2 with D the distance to the centre segment (|x| <= straight_m / 2 on the
    local x axis). Its level sets are the racetracks of radius r + u: parallel to the nominal one,
    u metres away everywhere, so L(u) = L + 2 pi u. D^2 is C1 everywhere (its gradient 2 (p - q), q the
    nearest point of the segment, is continuous) and C2 except on the lines through the joins, where
    the Hessian steps from 2 n n^T (straights) to 2 I (half circles): the curve itself steps from zero
    curvature to 1/r there, and no phi with this zero set can do better. The GVF's feed-forward is
    defined on both sides and bounded, stepping with the curve's own curvature; the field is singular
    only on the centre segment (like a circle's centre).
    """

    center_en_m: tuple[float, float]
    radius_m: float
    straight_m: float
    rotation_rad: float = 0.0

    config_keys: ClassVar[tuple[str, ...]] = ("radius_m", "straight_m")

    @classmethod
    def from_config(cls, center_en_m, rotation_rad, radius_m, straight_m):
        return cls(center_en_m, radius_m, straight_m, rotation_rad)

    def smallest_size_m(self) -> float:
        return self.radius_m

    @property
    def half_m(self) -> float:
        return 0.5 * self.straight_m

    def evaluate(self, east_m, north_m, scale_m=0.0) -> CurveEval:
        c, s = math.cos(self.rotation_rad), math.sin(self.rotation_rad)
        xr, yr = _to_local(self, east_m, north_m)
        wx = xr - np.clip(xr, -self.half_m, self.half_m)
        r = self.radius_m + scale_m
        phi = wx * wx + yr * yr - r * r
        gxr, gyr = 2.0 * wx, 2.0 * yr
        cap = np.abs(xr) > self.half_m
        return CurveEval(
            phi,
            c * gxr - s * gyr,
            s * gxr + c * gyr,
            np.where(cap, 2.0, 2.0 * s * s),
            np.where(cap, 0.0, -2.0 * s * c),
            np.where(cap, 2.0, 2.0 * c * c),
        )

    def length_m(self, scale_m=0.0):
        return TWO_PI * (self.radius_m + scale_m) + 2.0 * self.straight_m

    def length_rate(self) -> float:
        return TWO_PI

    def phase_rad(self, east_m, north_m):
        xr, yr = _to_local(self, east_m, north_m)
        l, r = self.half_m, self.radius_m
        wx = xr - np.clip(xr, -l, l)
        alpha = np.arctan2(yr, wx)  # direction of the nearest point seen from the segment
        quarter = 0.5 * math.pi * r
        sigma = np.where(
            xr > l,
            r * alpha,  # +x half circle, alpha in (-pi/2, pi/2)
            np.where(
                xr < -l,
                quarter + 2.0 * l + r * (np.mod(alpha, TWO_PI) - 0.5 * math.pi),  # -x half circle
                np.where(yr >= 0.0, quarter + (l - xr), quarter + 2.0 * l + math.pi * r + (xr + l)),
            ),
        )
        return wrap_pi(TWO_PI * sigma / self.length_m())

    def distance_m(self, east_m, north_m, scale_m=0.0):
        xr, yr = _to_local(self, east_m, north_m)
        wx = xr - np.clip(xr, -self.half_m, self.half_m)
        return np.hypot(wx, yr) - (self.radius_m + scale_m)

    def points(self, n: int = 361, scale_m: float = 0.0):
        l, r = self.half_m, self.radius_m + scale_m
        # arc length along the shifted racetrack from the middle of the +x half circle; the pieces in
        # order: a quarter circle, the +y straight, the -x half circle, the -y straight, a quarter circle
        sig = np.linspace(0.0, self.length_m(scale_m), n)
        b1 = 0.5 * math.pi * r
        b2 = b1 + 2.0 * l
        b3 = b2 + math.pi * r
        b4 = b3 + 2.0 * l
        alpha = np.where(sig <= b1, sig / r,
                         np.where(sig <= b3, 0.5 * math.pi + (sig - b2) / r, -0.5 * math.pi + (sig - b4) / r))
        on_arc = (sig <= b1) | ((sig > b2) & (sig <= b3)) | (sig > b4)
        end = np.where((sig > b2) & (sig <= b3), -l, l)
        xr = np.where(on_arc, end + r * np.cos(alpha), np.where(sig <= b2, l - (sig - b1), -l + (sig - b3)))
        yr = np.where(on_arc, r * np.sin(alpha), np.where(sig <= b2, r, -r))
        return _to_enu(self, xr, yr)

    def params(self) -> dict:
        return {"type": "racetrack", "center_en_m": list(self.center_en_m), "radius_m": self.radius_m,
                "straight_m": self.straight_m, "rotation_rad": self.rotation_rad}


# config name (trajectory.type) -> curve class; a new curve is a class following Curve and CurveKind
# and one line here (or CURVES["name"] = MyCurve from the user's own module)
CURVES: dict[str, type] = {"circle": Circle, "ellipse": Ellipse, "racetrack": Racetrack}


def curve_from_params(p: dict):
    """The inverse of Curve.params(): the params' own keys, as from_config takes them."""
    if p["type"] == "path":  # a parametric path as the run's nominal curve (autopilot.paths.PathCurve)
        from autopilot.paths import PathCurve, path_from_params
        return PathCurve(path_from_params(p["path"]))
    kind = CURVES.get(p["type"])
    if kind is None:
        raise ValueError(f"unknown curve type {p['type']!r}")
    c = tuple(float(v) for v in p["center_en_m"])
    keys = {k: p[k] for k in kind.config_keys}
    return kind.from_config(c, float(p.get("rotation_rad", 0.0)), **keys)

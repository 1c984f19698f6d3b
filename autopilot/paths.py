"""Parametric paths p = f(w) for the singularity-free guiding vector field (``autopilot.gvf_parametric``).

Owns the ``Path`` contract, the paths of the registry ``PATHS`` (a config's ``trajectory.type`` under
``guidance.field: parametric``), their placement (centre, rotation about the vertical, centre altitude)
and their arc-length reparametrisation. Pure and vectorised over aircraft: ``evaluate(w)`` gives f, f' and
f'' (3 x n arrays, ENU metres and metres per unit of w) at every aircraft's own w.

Every path here closes after w = 2 pi. The shapes (local frame x, y, z before placement):

- circle:  r (cos w, sin w)
- ellipse: (a cos w, b sin w)
- figure8 (Lissajous 1:2): (a sin w, b sin 2w); it crosses itself at its centre (w = 0 and w = pi)
- trefoil: (R0 + r cos 3w)(cos 2w, sin 2w); three lobes, three self-crossings
- lissajous3d: (a cos(nx w + px), b cos(ny w + py), c cos(nz w + pz)) about the centre altitude
- ellipse3d: the ellipse (a cos w, b sin w, 0) tilted by ``tilt`` about its a axis (z = b sin(tilt) sin w)

Placement: x along ``rotation`` (counter-clockwise from east), centre ``center_en_m``, z about ``alt_m``
(3-D paths). ``arc_length``: the same path with w proportional to its arc length (|f'| = L / 2 pi
everywhere), so that equal offsets in w are equal distances along the path and a constant-speed aircraft
has a constant w rate: f(w) = g(u(w)) with S(u(w)) = w L / 2 pi, f' = g' u', f'' = g'' u'^2 + g' u'',
u' = (L / 2 pi) / |g'(u)|, u'' = -u'^2 (g' . g'') / |g'|^2. u(w) is found by Newton's method on the
arc length, integrated with Gauss-Legendre quadrature from a table of 1024 nodes.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import ClassVar, Protocol

import numpy as np

TWO_PI = 2.0 * math.pi


class Path(Protocol):
    """A closed parametric path f(w), w in radians, period 2 pi, placed in local ENU.

    ``evaluate(w)`` -> (f, f1, f2): arrays of shape (3, n) with f(w), f'(w), f''(w) at each w (ENU m, m per
    unit w); ``dims``: 2 (horizontal path flown at each aircraft's own altitude, row 2 unused) or 3;
    ``length_m()`` its length; ``params()`` a JSON-able dict (``path_from_params`` reads it back).
    """

    dims: int

    def evaluate(self, w) -> tuple[np.ndarray, np.ndarray, np.ndarray]: ...

    def length_m(self) -> float: ...

    def params(self) -> dict: ...


@dataclass(frozen=True)
class Placement:
    center_en_m: tuple[float, float] = (0.0, 0.0)
    rotation_rad: float = 0.0
    alt_m: float = 0.0

    def place(self, x, y, z, offset: bool):
        c, s = math.cos(self.rotation_rad), math.sin(self.rotation_rad)
        e, n = c * x - s * y, s * x + c * y
        if offset:
            return np.stack([e + self.center_en_m[0], n + self.center_en_m[1], z + self.alt_m])
        return np.stack([e, n, z])


class _Shape:
    """A path from its local shape g(w) = (x, y, z) and its two derivatives (subclasses: ``local``)."""

    name: ClassVar[str]
    dims: ClassVar[int] = 2
    config_keys: ClassVar[tuple[str, ...]]

    def __init__(self, placement: Placement, **keys) -> None:
        self.placement = placement
        self.keys = {k: float(v) for k, v in keys.items()}
        for k in self.config_keys:
            setattr(self, k, self.keys[k])
        self._length = None

    @classmethod
    def from_config(cls, center_en_m, rotation_rad, alt_m=0.0, **keys):
        return cls(Placement(tuple(center_en_m), float(rotation_rad), float(alt_m)), **keys)

    def local(self, w):  # -> 9 arrays: x, y, z, x', y', z', x'', y'', z''
        raise NotImplementedError

    def evaluate(self, w):
        w = np.asarray(w, dtype=float)
        x, y, z, x1, y1, z1, x2, y2, z2 = (np.broadcast_to(v, w.shape) for v in self.local(w))
        p = self.placement
        return p.place(x, y, z, True), p.place(x1, y1, z1, False), p.place(x2, y2, z2, False)

    def length_m(self) -> float:
        if self._length is None:
            self._length = float(_arc_table(self)[1][-1])
        return self._length

    def smallest_size_m(self) -> float:
        return min(v for k, v in self.keys.items() if k.endswith("_m") and v > 0.0)

    def params(self) -> dict:
        p = self.placement
        return {"type": self.name, "center_en_m": list(p.center_en_m), "rotation_rad": p.rotation_rad,
                "alt_m": p.alt_m, **self.keys}


_Z = 0.0


class CirclePath(_Shape):
    name = "circle"
    config_keys = ("radius_m",)

    def local(self, w):
        r = self.radius_m
        c, s = np.cos(w), np.sin(w)
        return r * c, r * s, _Z, -r * s, r * c, _Z, -r * c, -r * s, _Z


class EllipsePath(_Shape):
    name = "ellipse"
    config_keys = ("a_m", "b_m")

    def local(self, w):
        a, b = self.a_m, self.b_m
        c, s = np.cos(w), np.sin(w)
        return a * c, b * s, _Z, -a * s, b * c, _Z, -a * c, -b * s, _Z


class Figure8Path(_Shape):
    name = "figure8"
    config_keys = ("a_m", "b_m")

    def local(self, w):
        a, b = self.a_m, self.b_m
        s1, c1, s2, c2 = np.sin(w), np.cos(w), np.sin(2 * w), np.cos(2 * w)
        return a * s1, b * s2, _Z, a * c1, 2 * b * c2, _Z, -a * s1, -4 * b * s2, _Z


class TrefoilPath(_Shape):
    name = "trefoil"
    config_keys = ("ring_m", "lobe_m")

    def local(self, w):
        r0, r = self.ring_m, self.lobe_m
        rho = r0 + r * np.cos(3 * w)
        rho1 = -3 * r * np.sin(3 * w)
        rho2 = -9 * r * np.cos(3 * w)
        c, s = np.cos(2 * w), np.sin(2 * w)
        x, y = rho * c, rho * s
        x1, y1 = rho1 * c - 2 * rho * s, rho1 * s + 2 * rho * c
        x2 = rho2 * c - 4 * rho1 * s - 4 * rho * c
        y2 = rho2 * s + 4 * rho1 * c - 4 * rho * s
        return x, y, _Z, x1, y1, _Z, x2, y2, _Z


class Lissajous3dPath(_Shape):
    name = "lissajous3d"
    dims = 3
    config_keys = ("a_m", "b_m", "c_m", "nx", "ny", "nz", "phase_x_deg", "phase_y_deg", "phase_z_deg")

    def __init__(self, placement, **keys):
        super().__init__(placement, **keys)
        for k in ("nx", "ny", "nz"):
            if self.keys[k] != round(self.keys[k]) or self.keys[k] < 1:
                raise ValueError(f"params.{k}: a whole number >= 1 (the path closes after w = 2 pi), got {self.keys[k]:g}")

    def smallest_size_m(self) -> float:
        return min(self.a_m, self.b_m)

    def local(self, w):
        out = []
        for amp, nk, ph in ((self.a_m, self.nx, self.phase_x_deg), (self.b_m, self.ny, self.phase_y_deg),
                            (self.c_m, self.nz, self.phase_z_deg)):
            arg = nk * w + math.radians(ph)
            c, s = np.cos(arg), np.sin(arg)
            out.append((amp * c, -amp * nk * s, -amp * nk * nk * c))
        (x, x1, x2), (y, y1, y2), (z, z1, z2) = out
        return x, y, z, x1, y1, z1, x2, y2, z2


class Ellipse3dPath(_Shape):
    name = "ellipse3d"
    dims = 3
    config_keys = ("a_m", "b_m", "tilt_deg")

    def smallest_size_m(self) -> float:
        return min(self.a_m, self.b_m * math.cos(math.radians(self.tilt_deg)))

    def local(self, w):
        a, b, t = self.a_m, self.b_m, math.radians(self.tilt_deg)
        c, s = np.cos(w), np.sin(w)
        ct, st = math.cos(t), math.sin(t)
        return a * c, b * ct * s, b * st * s, -a * s, b * ct * c, b * st * c, -a * c, -b * ct * s, -b * st * s


# --- arc length ---------------------------------------------------------------------------------------
_GL_X, _GL_W = np.polynomial.legendre.leggauss(8)
_TABLE_NODES = 1024


def _speed(path, u):
    """|g'(u)| (the placement rotates, it does not stretch: the local shape's derivative)."""
    _, _, _, x1, y1, z1, _, _, _ = path.local(u)
    s2 = x1 * x1 + y1 * y1
    return np.sqrt(s2 + z1 * z1) if path.dims == 3 else np.sqrt(s2)


def _integral(path, lo, hi):
    """int_lo^hi |g'(u)| du per element, 8-point Gauss-Legendre (lo, hi arrays of one shape)."""
    mid, half = 0.5 * (hi + lo), 0.5 * (hi - lo)
    u = mid[..., None] + half[..., None] * _GL_X
    return half * np.sum(_speed(path, u.ravel()).reshape(u.shape) * _GL_W, axis=-1)


def _arc_table(path):
    """(u nodes over [0, 2 pi], arc length S at each node)."""
    cached = getattr(path, "_arc_cache", None)
    if cached is None:
        u = np.linspace(0.0, TWO_PI, _TABLE_NODES + 1)
        s = np.concatenate([[0.0], np.cumsum(_integral(path, u[:-1], u[1:]))])
        cached = (u, s)
        object.__setattr__(path, "_arc_cache", cached)
    return cached


class ArcLengthPath:
    """``base`` reparametrised by arc length: w = 2 pi S(u) / L."""

    def __init__(self, base) -> None:
        self.base = base
        self.dims = base.dims
        self.name = base.name
        self._u, self._s = _arc_table(base)
        self._L = float(self._s[-1])
        self._rate = self._L / TWO_PI  # |f'(w)|

    def length_m(self) -> float:
        return self._L

    def smallest_size_m(self) -> float:
        return self.base.smallest_size_m()

    def params(self) -> dict:
        return {**self.base.params(), "arc_length": True}

    def u_of(self, w):
        """The base parameter at w (Newton on the arc length; laps carried over)."""
        w = np.asarray(w, dtype=float)
        laps = np.floor(w / TWO_PI)
        target = (w - laps * TWO_PI) * self._rate
        k = np.clip(np.searchsorted(self._s, target, side="right") - 1, 0, _TABLE_NODES - 1)
        s0, s1, u0 = self._s[k], self._s[k + 1], self._u[k]
        du = self._u[1] - self._u[0]
        u = u0 + du * (target - s0) / (s1 - s0)
        for _ in range(3):
            u = u - (s0 + _integral(self.base, u0, u) - target) / _speed(self.base, u)
        return u + laps * TWO_PI

    def evaluate(self, w):
        u = self.u_of(w)
        g0, g1, g2 = self.base.evaluate(u)
        d = self.dims
        speed2 = np.sum(g1[:d] ** 2, axis=0)
        up = self._rate / np.sqrt(speed2)
        upp = -up * up * np.sum(g1[:d] * g2[:d], axis=0) / speed2
        return g0, g1 * up, g2 * (up * up) + g1 * upp


PATHS: dict[str, type] = {c.name: c for c in (CirclePath, EllipsePath, Figure8Path, TrefoilPath, Lissajous3dPath,
                                               Ellipse3dPath)}


_BUILT: dict = {}


def build_path(kind: str, center_en_m, rotation_rad: float, alt_m: float, keys: dict, arc_length: bool):
    """The path (paths are immutable: one object per set of arguments, its arc-length table built once)."""
    key = (kind, tuple(float(v) for v in center_en_m), float(rotation_rad), float(alt_m),
           tuple(sorted((k, float(v)) for k, v in keys.items())), bool(arc_length))
    path = _BUILT.get(key)
    if path is None:
        base = PATHS[kind].from_config(center_en_m, rotation_rad, alt_m, **keys)
        path = _BUILT[key] = ArcLengthPath(base) if arc_length else base
    return path


def path_from_params(p: dict):
    keys = {k: v for k, v in p.items() if k not in ("type", "center_en_m", "rotation_rad", "alt_m", "arc_length")}
    return build_path(p["type"], p["center_en_m"], p["rotation_rad"], p["alt_m"], keys, bool(p.get("arc_length")))


def samples(path, n: int = 2048):
    """(w, f(w)) at n points of one period, for nearest-point searches and drawing."""
    w = np.linspace(0.0, TWO_PI, n, endpoint=False)
    return w, path.evaluate(w)[0]


def nearest_w(path, east_m, north_m, up_m=None, n: int = 2048, refine: int = 3):
    """The w of the point of the path nearest to each position (3-D distance for a 3-D path given up_m, the
    horizontal one otherwise): the nearest of n samples, refined by Newton on (f(w) - p) . f'(w) = 0."""
    ws, fs = samples(path, n)
    d = path.dims if up_m is not None else 2  # no altitude given: the horizontal nearest point
    pos = [np.atleast_1d(np.asarray(v, dtype=float)) for v in (east_m, north_m, up_m if up_m is not None else 0.0)]
    pos = np.broadcast_arrays(*pos)
    w = np.empty(pos[0].shape)
    for a in range(0, w.size, 1024):  # in chunks: 1024 x n distances at a time
        b = slice(a, a + 1024)
        d2 = sum((fs[i][None, :] - pos[i][b, None]) ** 2 for i in range(d))
        w[b] = ws[np.argmin(d2, axis=1)]
    h = ws[1] - ws[0]
    for _ in range(refine):
        f0, f1, f2 = path.evaluate(w)
        r = [f0[i] - pos[i] for i in range(d)]
        g = sum(r[i] * f1[i] for i in range(d))
        gp = sum(f1[i] * f1[i] + r[i] * f2[i] for i in range(d))
        step = np.where(gp > 0, -g / np.where(gp > 0, gp, 1.0), 0.0)
        w = w + np.clip(step, -h, h)
    return w


def distance_m(path, east_m, north_m, up_m=None):
    """(distance to the path, its horizontal part, its vertical part) of each position (m)."""
    w = nearest_w(path, east_m, north_m, up_m)
    f0 = path.evaluate(w)[0]
    de, dn = np.asarray(east_m) - f0[0], np.asarray(north_m) - f0[1]
    du = (np.asarray(up_m) - f0[2]) if (up_m is not None and path.dims == 3) else np.zeros_like(de)
    return np.sqrt(de * de + dn * dn + du * du), np.hypot(de, dn), du


class PathCurve:
    """A parametric path seen as the run's nominal curve (``autopilot.curves.Curve``) by the recorder, the
    metrics and the exports: the arc-length phase 2 pi S / L and the horizontal distance of the nearest point
    of the path (a path has no level sets: ``scale_m`` is ignored), its polyline, its length.
    ``evaluate`` (the implicit field's) is not defined: the parametric field flies it (``gvf_parametric``)."""

    def __init__(self, path) -> None:
        self.path = path
        self.center_en_m = tuple(path.base.placement.center_en_m if isinstance(path, ArcLengthPath)
                                 else path.placement.center_en_m)
        base = path.base if isinstance(path, ArcLengthPath) else path
        self._base = base
        self._u, self._s = _arc_table(base)

    def evaluate(self, east_m, north_m, scale_m=0.0):
        raise TypeError("a parametric path has no implicit function: fly it with guidance.field parametric")

    def length_m(self, scale_m=0.0) -> float:
        return float(self._s[-1])

    def length_rate(self) -> float:
        return TWO_PI

    def equivalent_radius_m(self) -> float:
        return self.length_m() / TWO_PI

    def gain_scale(self) -> float:
        return 1.0

    def orbital_rate_rps(self, speed_mps):
        return speed_mps * (TWO_PI / self.length_m())

    def smallest_size_m(self) -> float:
        return self.path.smallest_size_m()

    def arc_phase_of_u(self, u):
        """2 pi S(u) / L of the base parameter u (wrapped to (-pi, pi])."""
        u = np.asarray(u, dtype=float)
        lap = np.floor(u / TWO_PI)
        r = u - lap * TWO_PI
        k = np.clip(np.searchsorted(self._u, r, side="right") - 1, 0, _TABLE_NODES - 1)
        s = self._s[k] + _integral(self._base, self._u[k], r)
        ph = TWO_PI * s / self._s[-1]
        return np.angle(np.exp(1j * ph))

    def phase_rad(self, east_m, north_m):
        u = nearest_w(self._base, east_m, north_m)
        out = self.arc_phase_of_u(u)
        return out if np.ndim(east_m) else float(out[0])

    def distance_m(self, east_m, north_m, scale_m=0.0):
        e = np.asarray(east_m, dtype=float)
        d = distance_m(self._base, e.ravel(), np.asarray(north_m, dtype=float).ravel())[1]
        return d.reshape(e.shape)

    def points(self, n: int = 361, scale_m: float = 0.0):
        w = np.linspace(0.0, TWO_PI, n)
        f0 = self._base.evaluate(w)[0]
        return f0[0], f0[1]

    def params(self) -> dict:
        return {"type": "path", "path": self.path.params(), "center_en_m": list(self.center_en_m)}

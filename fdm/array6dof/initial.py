"""FGInitialCondition over arrays: the ic/ properties of a fleet, with JSBSim 1.3's setters and getters.

JSBSim keeps a minimal IC state per aircraft (src/initialization/FGInitialCondition.cpp, the 2010
revision by B. Coconnier): the position, the body orientation (a quaternion, read back as Euler
angles), the ground velocity in the local NED frame ``vUVW_NED``, the true airspeed ``vt`` with
the wind-to-body matrix ``Tw2b`` (alpha, beta; the wind is ``Tb2l Tw2b (vt,0,0) - vUVW_NED``), the
body rates and ``lastSpeedSet``. Every ic/ setter moves that state the way JSBSim's does and
every getter derives its value from it, so that e.g. ``ic/alpha-deg`` after ``ic/u-fps``.. is
atan2(w, u), ``ic/vc-kts`` is the calibrated airspeed of ``vt`` at the IC altitude, and a later
``ic/theta-deg`` keeps the body velocity (SetEulerAngleRadIC) while ``ic/alpha-deg`` moves theta
(calcThetaBeta). Followed (read, not copied): SetVtrueFpsIC, SetVcalibratedKtsIC, calcAeroAngles,
SetAlphaRadIC, calcThetaBeta, SetBetaRadIC, SetEulerAngleRadIC, SetBodyVelFpsIC,
SetAltitudeASLFtIC (the speed it keeps), GetVcalibratedKtsIC, GetBodyVelFpsIC;
src/math/FGQuaternion.cpp (Euler constructor, GetT), src/math/FGMatrix33.cpp (GetEuler),
src/FGJSBBase.cpp (VcalibratedFromMach, MachFromVcalibrated).

The position itself (geodetic latitude, longitude, height above sea level, terrain) is stored as set
(the ECEF location is built from it at run_ic, as fdm/array6dof/propagate.py's initialize does); no
IC wind is modelled (FGInitialCondition's wind setters are not part of the interface), so the wind
the state implies is zero up to rounding, as in JSBSim without wind.

Units: JSBSim's (ft, ft/s, rad, kts), since the interface is JSBSim's property tree.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from fdm.array6dof.atmosphere import STD_SL_PRESSURE_PSF, STD_SL_SOUNDSPEED_FPS, std_atmosphere
from fdm.array6dof.earth import geodetic_alt_for_asl
from fdm.array6dof.propagate import FPSTOKTS, KTSTOFPS, _mach_from_qc, _mtv, _mv, _pitot_total, _quat_from_euler, \
    _quat_t

# layout of one wing's IC row
EUL, TL2B, VNED, VT, ALPHA, BETA, CA, SA, CB, SB = 0, 3, 12, 15, 16, 17, 18, 19, 20, 21
NIC = 22
# FGInitialCondition's speedset
SET_VT, SET_VC, SET_UVW, SET_NED, SET_VG, SET_MACH, SET_VE = range(7)


@nb.njit(cache=True, inline="always")
def _orient(s, i, phi, tht, psi):
    """orientation = FGQuaternion(phi, tht, psi); Euler angles read back as FGMatrix33::GetEuler."""
    q0, q1, q2, q3 = _quat_from_euler(phi, tht, psi)
    t = _quat_t(q0, q1, q2, q3)
    for k in range(9):
        s[i, TL2B + k] = t[k]
    if t[2] <= -1.0:
        th, lock = 0.5 * math.pi, True
    elif t[2] >= 1.0:
        th, lock = -0.5 * math.pi, True
    else:
        th, lock = math.asin(-t[2]), False
    if lock:
        ph = math.atan2(-t[7], t[4])
        ps = 0.0
    else:
        ph = math.atan2(t[5], t[8])
        ps = math.atan2(t[1], t[0])
        if ps < 0.0:
            ps += 2.0 * math.pi
    s[i, EUL], s[i, EUL + 1], s[i, EUL + 2] = ph, th, ps


@nb.njit(cache=True, inline="always")
def _tl2b(s, i):
    return (s[i, TL2B], s[i, TL2B + 1], s[i, TL2B + 2], s[i, TL2B + 3], s[i, TL2B + 4], s[i, TL2B + 5],
            s[i, TL2B + 6], s[i, TL2B + 7], s[i, TL2B + 8])


@nb.njit(cache=True, inline="always")
def _vt_ned(s, i, vt):
    # Tb2l * Tw2b * (vt, 0, 0)
    ca, sa, cb, sb = s[i, CA], s[i, SA], s[i, CB], s[i, SB]
    return _mtv(_tl2b(s, i), vt * ca * cb, vt * sb, vt * sa * cb)


@nb.njit(cache=True, inline="always")
def _aero_angles(s, i, vx, vy, vz):
    """calcAeroAngles: alpha, beta and Tw2b from the true airspeed in NED (vt already set)."""
    ua, va, wa = _mv(_tl2b(s, i), vx, vy, vz)
    uwa = math.sqrt(ua * ua + wa * wa)
    s[i, ALPHA] = math.atan2(wa, ua) if wa != 0.0 else 0.0
    s[i, BETA] = math.atan2(va, uwa) if va != 0.0 else 0.0
    s[i, CA], s[i, SA] = (ua / uwa, wa / uwa) if uwa != 0.0 else (1.0, 0.0)
    vt = s[i, VT]
    s[i, CB], s[i, SB] = (uwa / vt, va / vt) if vt != 0.0 else (1.0, 0.0)


@nb.njit(cache=True)
def k_reset(s):
    """InitializeIC: level, at rest, no alpha/beta."""
    for i in range(s.shape[0]):
        for k in range(NIC):
            s[i, k] = 0.0
        s[i, CA] = 1.0
        s[i, CB] = 1.0
        _orient(s, i, 0.0, 0.0, 0.0)


@nb.njit(cache=True)
def k_set_vtrue(s, vtrue):
    """SetVtrueFpsIC: the airspeed's magnitude changes, its direction is kept."""
    for i in range(s.shape[0]):
        vt = s[i, VT]
        tx, ty, tz = _vt_ned(s, i, vt)
        wx, wy, wz = tx - s[i, VNED], ty - s[i, VNED + 1], tz - s[i, VNED + 2]
        if vt > 0.1:
            f = vtrue[i] / vt
            tx, ty, tz = tx * f, ty * f, tz * f
        else:
            tx, ty, tz = _vt_ned(s, i, vtrue[i])
        s[i, VT] = vtrue[i]
        s[i, VNED], s[i, VNED + 1], s[i, VNED + 2] = tx - wx, ty - wy, tz - wz
        _aero_angles(s, i, tx, ty, tz)


@nb.njit(cache=True)
def k_set_body_vel(s, idx, vel):
    """SetBodyVelFpsIC: one body component of the ground velocity; vt follows (the wind is kept)."""
    for i in range(s.shape[0]):
        tx, ty, tz = _vt_ned(s, i, s[i, VT])
        wx, wy, wz = tx - s[i, VNED], ty - s[i, VNED + 1], tz - s[i, VNED + 2]
        t = _tl2b(s, i)
        b0, b1, b2 = _mv(t, s[i, VNED], s[i, VNED + 1], s[i, VNED + 2])
        if idx == 0:
            b0 = vel[i]
        elif idx == 1:
            b1 = vel[i]
        else:
            b2 = vel[i]
        nx, ny, nz = _mtv(t, b0, b1, b2)
        s[i, VNED], s[i, VNED + 1], s[i, VNED + 2] = nx, ny, nz
        tx, ty, tz = nx + wx, ny + wy, nz + wz
        s[i, VT] = math.sqrt(tx * tx + ty * ty + tz * tz)
        _aero_angles(s, i, tx, ty, tz)


@nb.njit(cache=True)
def k_set_euler(s, idx, angle, keep_body):
    """SetEulerAngleRadIC: the body velocity is kept (unless the speed was last set in NED/ground)."""
    for i in range(s.shape[0]):
        t = _tl2b(s, i)
        tx, ty, tz = _vt_ned(s, i, s[i, VT])
        wx, wy, wz = tx - s[i, VNED], ty - s[i, VNED + 1], tz - s[i, VNED + 2]
        bx, by, bz = _mv(t, s[i, VNED], s[i, VNED + 1], s[i, VNED + 2])
        e0, e1, e2 = s[i, EUL], s[i, EUL + 1], s[i, EUL + 2]
        if idx == 0:
            e0 = angle[i]
        elif idx == 1:
            e1 = angle[i]
        else:
            e2 = angle[i]
        _orient(s, i, e0, e1, e2)
        if keep_body:
            nx, ny, nz = _mtv(_tl2b(s, i), bx, by, bz)
            s[i, VNED], s[i, VNED + 1], s[i, VNED + 2] = nx, ny, nz
            tx, ty, tz = nx + wx, ny + wy, nz + wz
            s[i, VT] = math.sqrt(tx * tx + ty * ty + tz * tz)
        _aero_angles(s, i, tx, ty, tz)


@nb.njit(cache=True, inline="always")
def _unit(x, y, z):
    # FGColumnVector3::Normalize
    m = math.sqrt(x * x + y * y + z * z)
    if m != 0.0:
        r = 1.0 / m
        return x * r, y * r, z * r
    return x, y, z


@nb.njit(cache=True)
def k_set_alpha(s, alfa, ok):
    """SetAlphaRadIC + calcThetaBeta: theta (and beta when rolled) move so that the airspeed's magnitude,
    climb rate and heading are kept; ok[i] = False where JSBSim finds no solution (state unchanged)."""
    for i in range(s.shape[0]):
        vt = s[i, VT]
        tx, ty, tz = _vt_ned(s, i, vt)
        phi, psi = s[i, EUL], s[i, EUL + 2]
        ca, sa = math.cos(alfa[i]), math.sin(alfa[i])
        cps, sps = math.cos(psi), math.sin(psi)
        cph, sph = math.cos(phi), math.sin(phi)
        # v0 = Tpsi * vt_NED
        v0x, v0y, v0z = cps * tx + sps * ty, -sps * tx + cps * ty, tz
        # n = (Talpha Tphi)^T (0,0,1): the third row of Talpha * Tphi
        nx, ny, nz = -sa, -ca * sph, ca * cph
        d = ny  # y . n
        ux, uy, uz = -d * nx, 1.0 - d * ny, -d * nz
        # p = y x n
        px, py, pz = nz, 0.0, -nx
        if px * v0x + py * v0y + pz * v0z < 0.0:
            px, py, pz = -px, -py, -pz
        px, py, pz = _unit(px, py, pz)
        f = v0y / uy
        ux, uy, uz = ux * f, uy * f, uz * f
        vv = v0x * v0x + v0y * v0y + v0z * v0z
        uu = ux * ux + uy * uy + uz * uz
        if vv < uu:
            ok[i] = False
            continue
        ok[i] = True
        r = math.sqrt(vv - uu)
        v1x, v1z = ux + r * px, uz + r * pz
        ax, ay, az = _unit(v0x, 0.0, v0z)
        bx, by, bz = _unit(v1x, 0.0, v1z)
        sin_t = bz * ax - bx * az  # (v1xz x v0xz)_y
        _orient(s, i, phi, math.asin(sin_t), psi)
        lx, ly, lz = _mv(_tl2b(s, i), tx, ty, tz)
        v2x, v2y = ca * lx + sa * lz, ly  # Talpha * Tl2b * vt_NED (x, y)
        s[i, ALPHA] = alfa[i]
        s[i, BETA] = math.atan2(v2y, v2x)
        s[i, CA], s[i, SA] = ca, sa
        s[i, CB], s[i, SB] = (v2x / vt, v2y / vt) if vt != 0.0 else (1.0, 0.0)


@nb.njit(cache=True)
def k_set_beta(s, bta):
    """SetBetaRadIC: theta and psi move so that the airspeed (magnitude and direction) and alpha are kept."""
    for i in range(s.shape[0]):
        vt = s[i, VT]
        tx, ty, tz = _vt_ned(s, i, vt)
        phi = s[i, EUL]
        ca, sa = math.cos(s[i, ALPHA]), math.sin(s[i, ALPHA])
        cb, sb = math.cos(bta[i]), math.sin(bta[i])
        s[i, BETA] = bta[i]
        s[i, CA], s[i, SA], s[i, CB], s[i, SB] = ca, sa, cb, sb
        cph, sph = math.cos(phi), math.sin(phi)
        # vf = TphiInv * Tw2b * (vt,0,0)
        wx, wy, wz = vt * ca * cb, vt * sb, vt * sa * cb
        fx, fy, fz = wx, cph * wy - sph * wz, sph * wy + cph * wz
        ax, ay, az = tx, ty, 0.0
        bx, by, bz = math.sqrt(ax * ax + ay * ay - fy * fy), fy, 0.0
        ax, ay, az = _unit(ax, ay, az)
        bx, by, bz = _unit(bx, by, bz)
        if fx < 0.0:
            ax = -ax
        sin_p = bx * ay - by * ax  # (v1xy x v0xy)_z
        cos_p = ax * bx + ay * by
        psi = math.atan2(sin_p, cos_p)
        # v2xz = Tpsi * vt_NED, y zeroed; vfxz = vf, y zeroed
        cx, _, cz = _unit(cos_p * tx + sin_p * ty, 0.0, tz)
        dx, _, dz = _unit(fx, 0.0, fz)
        sin_t = cz * dx - cx * dz  # (v2xz x vfxz)_y
        _orient(s, i, phi, -math.asin(sin_t), psi)


@nb.njit(cache=True)
def k_vc_kts(s, hsl, out):
    """GetVcalibratedKtsIC: VcalibratedFromMach(vt / a(h), P(h)) in kts."""
    for i in range(s.shape[0]):
        t, p, rho, a, nu = std_atmosphere(hsl[i])
        mach = s[i, VT] / a
        qc = _pitot_total(mach, p) - p
        out[i] = FPSTOKTS * STD_SL_SOUNDSPEED_FPS * _mach_from_qc(qc, STD_SL_PRESSURE_PSF)


@nb.njit(cache=True)
def k_vt_for_vc(vc_fps, h, out):
    """MachFromVcalibrated(vc, P(h)) * a(h): the true airspeed of a calibrated one at altitude h."""
    for i in range(vc_fps.shape[0]):
        t, p, rho, a, nu = std_atmosphere(h[i])
        qc = _pitot_total(abs(vc_fps[i]) / STD_SL_SOUNDSPEED_FPS, STD_SL_PRESSURE_PSF) - STD_SL_PRESSURE_PSF
        out[i] = _mach_from_qc(qc, p) * a


@nb.njit(cache=True)
def k_geod_alt(lat, hsl, out):
    for i in range(lat.shape[0]):
        out[i] = geodetic_alt_for_asl(lat[i], hsl[i])


@nb.njit(cache=True)
def k_body_vel(s, out):
    for i in range(s.shape[0]):
        out[i, 0], out[i, 1], out[i, 2] = _mv(_tl2b(s, i), s[i, VNED], s[i, VNED + 1], s[i, VNED + 2])


RADTODEG = 57.295779513082320876798154814105
# writable ic/ names -> (setter, factor: the property = internal value x factor)
_POSITION = ("ic/lat-geod-rad", "ic/long-gc-rad", "ic/h-sl-ft", "ic/terrain-elevation-ft")
_RATES = ("ic/p-rad_sec", "ic/q-rad_sec", "ic/r-rad_sec")
NAMES = {"ic/lat-geod-rad": 1.0, "ic/lat-geod-deg": RADTODEG, "ic/long-gc-rad": 1.0, "ic/long-gc-deg": RADTODEG,
         "ic/h-sl-ft": 1.0, "ic/terrain-elevation-ft": 1.0,
         "ic/u-fps": 1.0, "ic/v-fps": 1.0, "ic/w-fps": 1.0,
         "ic/p-rad_sec": 1.0, "ic/q-rad_sec": 1.0, "ic/r-rad_sec": 1.0,
         "ic/phi-rad": 1.0, "ic/phi-deg": RADTODEG, "ic/theta-rad": 1.0, "ic/theta-deg": RADTODEG,
         "ic/psi-true-rad": 1.0, "ic/psi-true-deg": RADTODEG,
         "ic/alpha-rad": 1.0, "ic/alpha-deg": RADTODEG, "ic/beta-rad": 1.0, "ic/beta-deg": RADTODEG,
         "ic/vt-fps": 1.0, "ic/vc-kts": 1.0}
_BASE = {"deg": "rad"}


def _base(name):
    stem, _, unit = name.rpartition("-")
    return f"{stem}-{_BASE.get(unit, unit)}"


class InitialConditions:
    """The ic/ state of n wings (FGInitialCondition per wing, as arrays)."""

    def __init__(self, n: int):
        self.n = int(n)
        self.s = np.zeros((self.n, NIC))
        k_reset(self.s)
        self.pos = {k: np.zeros(self.n) for k in _POSITION}
        self.pqr = np.zeros((self.n, 3))
        self.last_speed = SET_VT
        self.warnings: list[str] = []

    # ------------------------------------------------------------------ interface
    def __contains__(self, name):
        return name in NAMES

    def get(self, name: str) -> np.ndarray:
        f = NAMES[name]
        base = _base(name)
        s = self.s
        if base in self.pos:
            v = self.pos[base]
        elif base in _RATES:
            v = self.pqr[:, _RATES.index(base)]
        elif base in ("ic/u-fps", "ic/v-fps", "ic/w-fps"):
            v = self.body_velocity()[:, "uvw".index(base[3])]
        elif base in ("ic/phi-rad", "ic/theta-rad", "ic/psi-true-rad"):
            v = s[:, EUL + ("ic/phi-rad", "ic/theta-rad", "ic/psi-true-rad").index(base)]
        elif base == "ic/alpha-rad":
            v = s[:, ALPHA]
        elif base == "ic/beta-rad":
            v = s[:, BETA]
        elif base == "ic/vt-fps":
            v = s[:, VT]
        elif base == "ic/vc-kts":
            v = np.empty(self.n)
            k_vc_kts(s, self.pos["ic/h-sl-ft"], v)
        else:  # pragma: no cover - NAMES and this dispatch are kept together
            raise KeyError(name)
        return v * f if f != 1.0 else v.copy()

    def set(self, name: str, value) -> None:
        v = np.ascontiguousarray(np.broadcast_to(np.asarray(value, dtype=np.float64), (self.n,)))
        f = NAMES[name]
        if f != 1.0:
            v = v / f
        base = _base(name)
        s = self.s
        if base == "ic/h-sl-ft":
            self._set_altitude(v)
        elif base in self.pos:
            # SetGeodLatitudeRadIC / SetLongitudeRadIC / SetTerrainElevationFtIC with an ASL altitude: the
            # height above sea level is kept; a new geodetic latitude goes through SetAltitudeASLFtIC again
            self.pos[base][:] = v
            if base == "ic/lat-geod-rad":
                self._set_altitude(self.pos["ic/h-sl-ft"].copy())
        elif base in _RATES:
            self.pqr[:, _RATES.index(base)] = v
        elif base in ("ic/u-fps", "ic/v-fps", "ic/w-fps"):
            k_set_body_vel(s, "uvw".index(base[3]), v)
            self.last_speed = SET_UVW
        elif base in ("ic/phi-rad", "ic/theta-rad", "ic/psi-true-rad"):
            idx = ("ic/phi-rad", "ic/theta-rad", "ic/psi-true-rad").index(base)
            k_set_euler(s, idx, v, self.last_speed not in (SET_NED, SET_VG))
        elif base == "ic/vt-fps":
            k_set_vtrue(s, v)
            self.last_speed = SET_VT
        elif base == "ic/vc-kts":
            vt = np.empty(self.n)
            k_vt_for_vc(v * KTSTOFPS, self.pos["ic/h-sl-ft"], vt)
            k_set_vtrue(s, vt)
            self.last_speed = SET_VC
        elif base == "ic/alpha-rad":
            ok = np.ones(self.n, dtype=np.bool_)
            k_set_alpha(s, v, ok)
            if not ok.all():
                # JSBSim prints "Cannot modify angle 'alpha'" and leaves the IC as it was
                self.warnings.append(f"{name}: no attitude gives this alpha for wings {np.flatnonzero(~ok).tolist()}")
        elif base == "ic/beta-rad":
            k_set_beta(s, v)
        else:  # pragma: no cover
            raise KeyError(name)

    def _set_altitude(self, h):
        """SetAltitudeASLFtIC: a speed last set as calibrated is kept calibrated (vt re-solved at the new
        altitude, JSBSim's atmosphere there being taken at the geodetic altitude), and the speed is
        then marked as a true airspeed (SetVtrueFpsIC's lastSpeedSet), as JSBSim does."""
        old = self.pos["ic/h-sl-ft"].copy()
        self.pos["ic/h-sl-ft"][:] = h
        if self.last_speed == SET_VC:
            vc = np.empty(self.n)
            k_vc_kts(self.s, old, vc)
            hg = np.empty(self.n)
            k_geod_alt(np.ascontiguousarray(self.pos["ic/lat-geod-rad"]), np.ascontiguousarray(h), hg)
            vt = np.empty(self.n)
            k_vt_for_vc(vc * KTSTOFPS, hg, vt)
            k_set_vtrue(self.s, vt)
            self.last_speed = SET_VT

    # ------------------------------------------------------------------ for FGPropagate::SetInitialState
    def body_velocity(self) -> np.ndarray:
        out = np.empty((self.n, 3))
        k_body_vel(self.s, out)
        return out

    def euler(self) -> np.ndarray:
        return self.s[:, EUL:EUL + 3].copy()

    def snapshot(self) -> dict:
        """The ic values FGPropagate::SetInitialState reads, as propagate.initialize takes them."""
        uvw = self.body_velocity()
        e = self.euler()
        d = {k: v.copy() for k, v in self.pos.items()}
        d.update({"ic/phi-rad": e[:, 0], "ic/theta-rad": e[:, 1], "ic/psi-true-rad": e[:, 2],
                  "ic/u-fps": uvw[:, 0], "ic/v-fps": uvw[:, 1], "ic/w-fps": uvw[:, 2],
                  "ic/p-rad_sec": self.pqr[:, 0].copy(), "ic/q-rad_sec": self.pqr[:, 1].copy(),
                  "ic/r-rad_sec": self.pqr[:, 2].copy()})
        return d

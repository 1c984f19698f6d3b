"""FGAtmosphere + FGAuxiliary + FGPropagate's reported values for the array twin (JSBSim 1.3,
src/models/FGAuxiliary.cpp: Run, PitotTotalPressure, MachFromImpactPressure; read, not copied): from a
fleet's state (fdm/array6dof/state.py's layout) and the wind, the values of ``HOT_NAMES`` (what the force
models read every frame), ``COLD_NAMES`` (reported values only, computed when read) and ``WARM_NAMES``
(the few reported values a force model may read each frame) into an ``Out`` block. The Python API that
calls these kernels (``auxiliary``, ``step_aux``, ``propagate_aux``) is in ``propagate``.
"""

from __future__ import annotations

import math

import numba as nb

from fdm.array6dof.atmosphere import (SHRATIO, STD_SL_DENSITY, STD_SL_PRESSURE_PSF, STD_SL_SOUNDSPEED_FPS,
                                      STD_SL_TEMPERATURE_R, kinematic_viscosity, std_atmosphere_tpra)
from fdm.array6dof.earth import STANDARD_GRAVITY_FPS2, ecef_geocentric, ecef_geodetic, sea_level_radius
from fdm.array6dof.rotation import _get9, _mtv, _mv
from fdm.array6dof.state import (BODYACC, COLD_NAMES, EPA, FPSTOKTS, HOT_NAMES, NHOT, PQR, PQRI, R_EC, R_I,
                                 RADTODEG, TERRAIN, TL2B, UVW, UVWDOT, V_I)


@nb.njit(cache=True, inline="always")
def _pitot_total(mach, p):
    # FGAuxiliary::PitotTotalPressure
    if mach < 0.0:
        return p
    if mach < 1.0:
        return p * math.pow(1.0 + 0.2 * mach * mach, 3.5)
    coeff = math.pow(1.2, 3.5) * math.pow(6.0, 2.5)
    return p * coeff * math.pow(mach, 7.0) / math.pow(7.0 * mach * mach - 1.0, 2.5)


_B_IMPACT = (SHRATIO - 1.0) / SHRATIO


@nb.njit(cache=True, inline="always")
def _mach_from_qc(qc, p):
    # FGAuxiliary::MachFromImpactPressure
    aa = qc / p + 1.0
    mach = math.sqrt(5.0 * (math.pow(aa, _B_IMPACT) - 1.0))
    if mach > 1.0:
        coeff = math.pow(1.2, -1.75) * math.pow(1.2 / 1.4, -1.25)
        for _ in range(10):
            mach = coeff * math.sqrt(aa * math.pow(1.0 - 1.0 / (7.0 * mach * mach), 2.5))
    return mach


@nb.njit(cache=True)
def _aux_hot(x, i, wind, o):
    """FGAtmosphere::Calculate + the part of FGAuxiliary::Run the force models read."""
    ex, ey, ez = x[i, R_EC], x[i, R_EC + 1], x[i, R_EC + 2]
    rxy2 = ex * ex + ey * ey
    rad = math.sqrt(rxy2 + ez * ez)
    hsl = rad - sea_level_radius(math.sqrt(rxy2) / rad)
    t, pr, rho, a = std_atmosphere_tpra(hsl)
    tl2b = _get9(x, i, TL2B)
    u, v, w = x[i, UVW], x[i, UVW + 1], x[i, UVW + 2]
    p, q, r = x[i, PQR], x[i, PQR + 1], x[i, PQR + 2]
    wn, we, wd = wind[i, 0], wind[i, 1], wind[i, 2]
    wbx, wby, wbz = _mv(tl2b, wn, we, wd)
    ua, va, wa = u - wbx, v - wby, w - wbz
    u2, v2, w2 = ua * ua, va * va, wa * wa
    muw = u2 + w2
    vt2 = muw + v2
    vt = math.sqrt(vt2)
    alpha = 0.0
    beta = 0.0
    adot = 0.0
    bdot = 0.0
    if vt > 0.001:
        smuw = math.sqrt(muw)
        beta = math.atan2(va, smuw)
        if muw >= 1e-6:
            alpha = math.atan2(wa, ua)
            ud, vd_, wd_ = x[i, UVWDOT], x[i, UVWDOT + 1], x[i, UVWDOT + 2]
            vtdot = (ua * ud + va * vd_ + wa * wd_) / vt
            adot = (ua * wd_ - wa * ud) / muw
            bdot = (vd_ * vt - va * vtdot) / (vt * smuw)
    d2 = 0.5 * rho
    g = STANDARD_GRAVITY_FPS2
    # one store per value (a loop over a tuple of them costs more than the arithmetic)
    o[i, 0] = alpha
    o[i, 1] = beta
    o[i, 2] = adot
    o[i, 3] = bdot
    o[i, 4] = d2 * vt2
    o[i, 5] = d2 * muw
    o[i, 6] = d2 * (u2 + v2)
    o[i, 7] = abs(beta)
    o[i, 8] = alpha * RADTODEG
    o[i, 9] = beta * RADTODEG
    o[i, 10] = vt
    o[i, 11] = vt / a
    o[i, 12] = ua / a
    o[i, 13] = ua
    o[i, 14] = va
    o[i, 15] = wa
    o[i, 16] = p
    o[i, 17] = q
    o[i, 18] = r
    o[i, 19] = u
    o[i, 20] = v
    o[i, 21] = w
    o[i, 22] = p
    o[i, 23] = q
    o[i, 24] = r
    o[i, 25] = x[i, PQRI]
    o[i, 26] = x[i, PQRI + 1]
    o[i, 27] = x[i, PQRI + 2]
    o[i, 28] = hsl
    o[i, 29] = t
    o[i, 30] = pr
    o[i, 31] = rho
    o[i, 32] = a
    o[i, 33] = t / STD_SL_TEMPERATURE_R
    o[i, 34] = pr / STD_SL_PRESSURE_PSF
    o[i, 35] = rho / STD_SL_DENSITY
    o[i, 36] = a / STD_SL_SOUNDSPEED_FPS
    o[i, 37] = STD_SL_TEMPERATURE_R
    o[i, 38] = STD_SL_PRESSURE_PSF
    o[i, 39] = STD_SL_DENSITY
    o[i, 40] = STD_SL_SOUNDSPEED_FPS
    o[i, 41] = wn
    o[i, 42] = we
    o[i, 43] = wd
    o[i, 44] = x[i, BODYACC] / g
    o[i, 45] = x[i, BODYACC + 1] / g
    o[i, 46] = -x[i, BODYACC + 2] / g
    return t, pr, rho


@nb.njit(cache=True, inline="always")
def _euler(tl2b):
    """The Euler angles of qAttitudeLocal from its matrix Tl2b (row-major 9): phi, theta, psi in [0, 2 pi)."""
    if tl2b[8] == 0.0:
        phi = 0.5 * math.pi
    else:
        phi = math.atan2(tl2b[5], tl2b[8])
    if tl2b[2] < -1.0:
        tht = 0.5 * math.pi
    elif tl2b[2] > 1.0:
        tht = -0.5 * math.pi
    else:
        tht = math.asin(-tl2b[2])
    if tl2b[0] == 0.0:
        psi = 0.5 * math.pi
    else:
        psi = math.atan2(tl2b[1], tl2b[0])
        if psi < 0.0:
            psi += 2.0 * math.pi
    return phi, tht, psi


@nb.njit(cache=True)
def _aux_cold(x, i, o, t, pr, rho):
    """The rest of FGAuxiliary::Run and FGPropagate's / FGInertial's reported values."""
    ex, ey, ez = x[i, R_EC], x[i, R_EC + 1], x[i, R_EC + 2]
    rad, lon, latc, slon, clon, slat, clat = ecef_geocentric(ex, ey, ez)
    slr = sea_level_radius(clat)
    latg, altg = ecef_geodetic(ex, ey, ez)
    tl2b = _get9(x, i, TL2B)
    u, v, w = x[i, UVW], x[i, UVW + 1], x[i, UVW + 2]
    p, q, r = x[i, PQR], x[i, PQR + 1], x[i, PQR + 2]
    # Euler angles of qAttitudeLocal (= Tl2b) and their rates
    phi, tht, psi = _euler(tl2b)
    sphi, cphi = math.sin(phi), math.cos(phi)
    stht, ctht = -tl2b[2], math.cos(tht)
    thtd = q * cphi - r * sphi
    psid = 0.0
    phid = 0.0
    if ctht != 0.0:
        psid = (q * sphi + r * cphi) / ctht
        phid = p + psid * stht
    vt = o[i, 10]
    mach = o[i, 11]
    qbar = o[i, 4]
    vn, ve, vdn = _mtv(tl2b, u, v, w)
    vg = math.sqrt(vn * vn + ve * ve)
    psigt = math.atan2(ve, vn)
    if psigt < 0.0:
        psigt += 2.0 * math.pi
    gamma = math.atan2(-vdn, vg)
    pt = _pitot_total(mach, pr)
    if abs(mach) > 0.0:
        vcas = STD_SL_SOUNDSPEED_FPS * _mach_from_qc(pt - pr, STD_SL_PRESSURE_PSF)
        veas = math.sqrt(2.0 * qbar / STD_SL_DENSITY)
    else:
        vcas = 0.0
        veas = 0.0
    # one store per value (a loop over a tuple of them costs more than the arithmetic)
    o[i, NHOT + 0] = vcas
    o[i, NHOT + 1] = vcas * FPSTOKTS
    o[i, NHOT + 2] = veas
    o[i, NHOT + 3] = veas * FPSTOKTS
    o[i, NHOT + 4] = vt * FPSTOKTS
    o[i, NHOT + 5] = vn
    o[i, NHOT + 6] = ve
    o[i, NHOT + 7] = vdn
    o[i, NHOT + 8] = -vdn
    o[i, NHOT + 9] = vg
    o[i, NHOT + 10] = gamma
    o[i, NHOT + 11] = psigt
    o[i, NHOT + 12] = phid
    o[i, NHOT + 13] = thtd
    o[i, NHOT + 14] = psid
    o[i, NHOT + 15] = x[i, V_I]
    o[i, NHOT + 16] = x[i, V_I + 1]
    o[i, NHOT + 17] = x[i, V_I + 2]
    o[i, NHOT + 18] = phi
    o[i, NHOT + 19] = tht
    o[i, NHOT + 20] = psi
    o[i, NHOT + 21] = latg
    o[i, NHOT + 22] = latc
    o[i, NHOT + 23] = lon
    o[i, NHOT + 24] = altg - x[i, TERRAIN]
    o[i, NHOT + 25] = altg
    o[i, NHOT + 26] = rad
    o[i, NHOT + 27] = x[i, TERRAIN]
    o[i, NHOT + 28] = slr
    o[i, NHOT + 29] = ex
    o[i, NHOT + 30] = ey
    o[i, NHOT + 31] = ez
    o[i, NHOT + 32] = x[i, R_I]
    o[i, NHOT + 33] = x[i, R_I + 1]
    o[i, NHOT + 34] = x[i, R_I + 2]
    o[i, NHOT + 35] = x[i, EPA]
    o[i, NHOT + 36] = t * (1.0 + 0.2 * mach * mach)
    o[i, NHOT + 37] = pt
    o[i, NHOT + 38] = kinematic_viscosity(t, rho)


_I_PHI = NHOT + COLD_NAMES.index("attitude/phi-rad")
_I_HAGL = NHOT + COLD_NAMES.index("position/h-agl-ft")
_I_T, _I_P, _I_RHO = HOT_NAMES.index("atmosphere/T-R"), HOT_NAMES.index("atmosphere/P-psf"), \
    HOT_NAMES.index("atmosphere/rho-slugs_ft3")
# the reported values the force side of a model may read every frame (fleet.py imports them always)
WARM_NAMES = ("attitude/phi-rad", "attitude/theta-rad", "attitude/psi-rad", "position/h-agl-ft")


@nb.njit(cache=True)
def _aux_warm(x, i, o, euler):
    """Of _aux_cold, only the height above the terrain and (``euler``) the Euler angles (same formulas)."""
    latg, altg = ecef_geodetic(x[i, R_EC], x[i, R_EC + 1], x[i, R_EC + 2])
    o[i, _I_HAGL] = altg - x[i, TERRAIN]
    if not euler:
        return
    tl2b = _get9(x, i, TL2B)
    phi, tht, psi = _euler(tl2b)
    o[i, _I_PHI], o[i, _I_PHI + 1], o[i, _I_PHI + 2] = phi, tht, psi


@nb.njit(cache=True)
def _k_aux_cold(x, o):
    """The reported values (COLD_NAMES) from the state and the hot values already in ``o``: what
    auxiliary(..., full=True) adds, computed when they are read."""
    for i in range(x.shape[0]):
        _aux_cold(x, i, o, o[i, _I_T], o[i, _I_P], o[i, _I_RHO])


@nb.njit(cache=True)
def _k_aux_warm(x, wind, o, euler):
    for i in range(x.shape[0]):
        _aux_hot(x, i, wind, o)
        _aux_warm(x, i, o, euler)


@nb.njit(cache=True)
def _k_auxiliary(x, wind, o, full):
    for i in range(x.shape[0]):
        t, pr, rho = _aux_hot(x, i, wind, o)
        if full:
            _aux_cold(x, i, o, t, pr, rho)

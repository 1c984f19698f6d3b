"""The Earth as JSBSim 1.3 models it, as array functions: WGS84 ellipsoid and rotation, J2 gravity,
geodetic <-> ECEF, the local (NED) frame, terrain elevation and height above ground.

Follows JSBSim's source (read, not copied):

* ``src/models/FGInertial.cpp``: the planet constants (semimajor/semiminor axes in ft, rotation rate,
  GM, J2), the default gravity model ``gtWGS84`` (``simulation/gravity-model`` = 1: J2 gravitation,
  ``GetGravityJ2``), ``GetAltitudeAGL`` through the default ground callback;
* ``src/math/FGLocation.cpp``: ``SetPositionGeodetic``, ``ComputeDerivedUnconditional`` (geocentric
  latitude/longitude, the geodetic latitude and altitude by Fukushima's one-iteration Halley method;
  the local frame ``Tec2l``/``Tl2ec``: JSBSim 1.3.3 as installed builds it on the *geodetic* latitude
  (found by measurement, see ``tec2l``; the older FGLocation sources in the reference corpus use the
  geocentric one)), ``GetSeaLevelRadius``
  (JSBSim 1.3: the ellipsoid radius at the geocentric latitude, so ``position/h-sl-ft`` is the radial
  distance above the ellipsoid, not the geodetic altitude);
* ``src/input_output/FGGroundCallback.cpp`` (``FGDefaultGroundCallback::GetAGLevel``): ``h-agl`` is
  the geodetic altitude minus the terrain elevation (a terrain of constant geodetic height);
* ``src/initialization/FGInitialCondition.cpp`` (``SetAltitudeASLFtIC``, geodetic-latitude branch): the
  geodetic altitude that puts a position ``h-sl-ft`` above sea level at a given geodetic latitude.

Units are JSBSim's: ft, s, rad. The ellipsoid is the project's WGS84 (``fdm/earth.py``); JSBSim writes its
axes as rounded literals in feet (the semiminor axis differs from WGS84's by 2e-4 ft, 1e-11 relative),
and parity with JSBSim needs its exact numbers, so these are kept here as JSBSim's, and
``tests/test_array6dof_eom.py`` checks they are fdm.earth's WGS84 to 1e-10.

All scalar helpers are numba ``njit`` (nopython, cache) functions of floats returning tuples, inlined
into the kernels of ``propagate.py``; the array functions loop over the batch.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from fdm.earth import G0_MPS2, WGS84_A_M, WGS84_F  # noqa: F401  (the project's definition; see tests)

FT_M = 0.3048  # JSBSim fttom

# FGInertial's defaults (JSBSim 1.3: "Earth defaults", the WGS84 values it writes in feet)
SEMIMAJOR_FT = 20925646.32546  # a
SEMIMINOR_FT = 20855486.5951  # b
OMEGA_EARTH = 0.00007292115  # rotation rate (rad/s), about the ECEF/ECI z axis
GM_FT3_S2 = 14.0764417572e15  # WGS84 GM
J2 = 1.08262982e-03  # WGS84 J2
GRAVITY_MODEL_WGS84 = 1  # simulation/gravity-model default (gtWGS84); 0 = gtStandard (GM/r^2)
STANDARD_GRAVITY_FPS2 = G0_MPS2 / FT_M  # FGInertial::GetStandardGravity (for the load factors)

# FGLocation::SetEllipse
_A = SEMIMAJOR_FT
_EC = SEMIMINOR_FT / SEMIMAJOR_FT
_EC2 = _EC * _EC
_E2 = 1.0 - _EC2
_C = _A * _E2


@nb.njit(cache=True, inline="always")
def geodetic_to_ecef(lon, lat_geod, h_geod):
    """FGLocation::SetPositionGeodetic: ECEF position (ft) of (longitude, geodetic latitude, height
    above the ellipsoid)."""
    slat = math.sin(lat_geod)
    clat = math.cos(lat_geod)
    rn = _A / math.sqrt(1.0 - _E2 * slat * slat)
    return ((rn + h_geod) * clat * math.cos(lon), (rn + h_geod) * clat * math.sin(lon),
            ((1.0 - _E2) * rn + h_geod) * slat)


@nb.njit(cache=True, inline="always")
def ecef_geodetic(x, y, z):
    """FGLocation::ComputeDerivedUnconditional's geodetic part (Fukushima 2006, one Halley iteration):
    (geodetic latitude, geodetic altitude ft)."""
    rxy = math.sqrt(x * x + y * y)
    s0 = abs(z)
    zc = _EC * s0
    c0 = _EC * rxy
    c02 = c0 * c0
    s02 = s0 * s0
    a02 = c02 + s02
    a0 = math.sqrt(a02)
    a03 = a02 * a0
    s1 = zc * a03 + _C * s02 * s0
    c1 = rxy * a03 - _C * c02 * c0
    cs0c0 = _C * c0 * s0
    b0 = 1.5 * cs0c0 * ((rxy * s0 - zc * c0) * a0 - cs0c0)
    s1 = s1 * a03 - b0 * s0
    cc = _EC * (c1 * a03 - b0 * c0)
    sgn = 1.0 if z > 0.0 else (-1.0 if z < 0.0 else 0.0)
    lat = sgn * math.atan(s1 / cc)
    s12 = s1 * s1
    cc2 = cc * cc
    alt = (rxy * cc + s0 * s1 - _A * math.sqrt(_EC2 * s12 + cc2)) / math.sqrt(s12 + cc2)
    return lat, alt


@nb.njit(cache=True, inline="always")
def ecef_geodetic_sc(x, y, z):
    """sin and cos of the geodetic latitude (the same Fukushima step, without the arctangent): what the
    local frame of JSBSim 1.3 is built on."""
    rxy = math.sqrt(x * x + y * y)
    s0 = abs(z)
    zc = _EC * s0
    c0 = _EC * rxy
    c02 = c0 * c0
    s02 = s0 * s0
    a02 = c02 + s02
    a0 = math.sqrt(a02)
    a03 = a02 * a0
    s1 = zc * a03 + _C * s02 * s0
    c1 = rxy * a03 - _C * c02 * c0
    cs0c0 = _C * c0 * s0
    b0 = 1.5 * cs0c0 * ((rxy * s0 - zc * c0) * a0 - cs0c0)
    s1 = s1 * a03 - b0 * s0
    cc = _EC * (c1 * a03 - b0 * c0)
    sgn = 1.0 if z > 0.0 else (-1.0 if z < 0.0 else 0.0)
    h = math.sqrt(s1 * s1 + cc * cc)
    return sgn * s1 / h, cc / h


@nb.njit(cache=True, inline="always")
def ecef_geocentric(x, y, z):
    """FGLocation's geocentric quantities: (radius, longitude, geocentric latitude, sin lon, cos lon,
    sin lat, cos lat)."""
    r = math.sqrt(x * x + y * y + z * z)
    rxy = math.sqrt(x * x + y * y)
    if rxy == 0.0:
        slon, clon = 0.0, 1.0
    else:
        slon, clon = y / rxy, x / rxy
    if r == 0.0:
        slat, clat = 0.0, 1.0
    else:
        slat, clat = z / r, rxy / r
    lon = 0.0 if (x == 0.0 and y == 0.0) else math.atan2(y, x)
    lat = 0.0 if (rxy == 0.0 and z == 0.0) else math.atan2(z, rxy)
    return r, lon, lat, slon, clon, slat, clat


@nb.njit(cache=True, inline="always")
def ecef_lon_sc(x, y):
    """sin and cos of the longitude (no arctangent), as FGLocation computes them."""
    rxy = math.sqrt(x * x + y * y)
    if rxy == 0.0:
        return 0.0, 1.0
    return y / rxy, x / rxy


@nb.njit(cache=True, inline="always")
def tec2l(slon, clon, slat, clat):
    """ECEF -> local (North, East, Down) matrix, row-major. JSBSim 1.3 builds it on the GEODETIC latitude
    (measured: the body rates relative to ECI and the ECI velocity agree with it to 1e-13, and disagree
    with the geocentric frame of older FGLocation sources by the 3e-3 rad between the two latitudes)."""
    return (-clon * slat, -slon * slat, clat,
            -slon, clon, 0.0,
            -clon * clat, -slon * clat, -slat)


@nb.njit(cache=True, inline="always")
def sea_level_radius(clat_gc):
    """FGLocation::GetSeaLevelRadius (JSBSim 1.3): the ellipsoid radius a*ec/sqrt(1 - e2 cos^2) at the
    geocentric latitude (cos = rxy/r)."""
    return _A * _EC / math.sqrt(1.0 - _E2 * clat_gc * clat_gc)


@nb.njit(cache=True, inline="always")
def gravity_j2(x, y, z):
    """FGInertial::GetGravityJ2: J2 gravitation (ft/s^2) in ECEF at the ECEF position."""
    r = math.sqrt(x * x + y * y + z * z)
    slat = z / r  # sin(GetLatitude()) of the geocentric latitude (equal to 1 ulp)
    adivr = SEMIMAJOR_FT / r
    pre = 1.5 * J2 * adivr * adivr
    xy = 1.0 - 5.0 * (slat * slat)
    zz = 3.0 - 5.0 * (slat * slat)
    g = GM_FT3_S2 / (r * r)
    return (-g * ((1.0 + pre * xy) * x / r), -g * ((1.0 + pre * xy) * y / r), -g * ((1.0 + pre * zz) * z / r))


@nb.njit(cache=True, inline="always")
def gravity_standard(x, y, z):
    """FGInertial gtStandard: -GM/r^2 along the radius (ECEF)."""
    r = math.sqrt(x * x + y * y + z * z)
    k = -(GM_FT3_S2 / (r * r)) / r
    return k * x, k * y, k * z


@nb.njit(cache=True, inline="always")
def geodetic_alt_for_asl(lat_geod, h_sl):
    """FGInitialCondition::SetAltitudeASLFtIC (geodetic latitude set): the geodetic altitude at which a
    position at this geodetic latitude is ``h_sl`` ft above the sea-level radius (the ellipsoid radius
    at its geocentric latitude). Same fixed-point iteration on n = e2 N/(N+h) as JSBSim."""
    a = SEMIMAJOR_FT
    b = SEMIMINOR_FT
    e2 = 1.0 - b * b / (a * a)
    cg = math.cos(lat_geod)
    sg = math.sin(lat_geod)
    nn = a / math.sqrt(1.0 - e2 * sg * sg)
    n = e2
    prev = 1.0
    it = 0
    if cg > abs(sg):
        tg = sg / cg
        x0 = nn * e2 * cg
        x = 0.0
        while abs(n - prev) > 1e-15 and it < 10:
            tl = (1.0 - n) * tg
            c2 = 1.0 / (1.0 + tl * tl)
            slr = b / math.sqrt(1.0 - e2 * c2)
            x = (slr + h_sl) * math.sqrt(c2)
            prev = n
            n = x0 / x
            it += 1
        return x / cg - nn
    ctg = cg / sg
    z0 = nn * e2 * sg
    zz = 0.0
    while abs(n - prev) > 1e-15 and it < 10:
        ctl = ctg / (1.0 - n)
        s2 = 1.0 / (1.0 + ctl * ctl)
        c2 = 1.0 - s2
        slr = b / math.sqrt(1.0 - e2 * c2)
        sgn = 1.0 if ctl > 0.0 else (-1.0 if ctl < 0.0 else 0.0)
        zz = (slr + h_sl) * sgn * math.sqrt(s2)
        prev = n
        n = z0 / (z0 + zz)
        it += 1
    return zz / sg - nn * (1.0 - e2)


# ------------------------------------------------------------------------------------ array functions
@nb.njit(cache=True)
def geodetic_to_ecef_arrays(lon, lat_geod, h_geod, out):
    """Batch SetPositionGeodetic: out (n, 3) ECEF ft."""
    for i in range(lon.shape[0]):
        out[i, 0], out[i, 1], out[i, 2] = geodetic_to_ecef(lon[i], lat_geod[i], h_geod[i])


@nb.njit(cache=True)
def ecef_to_geodetic_arrays(ecef, out):
    """Batch FGLocation derived values: out (n, 5) = geodetic latitude, geodetic altitude ft,
    geocentric latitude, longitude, h-sl-ft (radius minus sea-level radius)."""
    for i in range(ecef.shape[0]):
        x, y, z = ecef[i, 0], ecef[i, 1], ecef[i, 2]
        lat, alt = ecef_geodetic(x, y, z)
        r, lon, latc, slon, clon, slat, clat = ecef_geocentric(x, y, z)
        out[i, 0] = lat
        out[i, 1] = alt
        out[i, 2] = latc
        out[i, 3] = lon
        out[i, 4] = r - sea_level_radius(clat)


@nb.njit(cache=True)
def gravity_arrays(ecef, model, out):
    """Batch FGInertial::Run: gravitation (ft/s^2, ECEF) at the ECEF positions; model 1 = WGS84 J2
    (JSBSim's default), 0 = standard GM/r^2."""
    for i in range(ecef.shape[0]):
        if model == GRAVITY_MODEL_WGS84:
            out[i, 0], out[i, 1], out[i, 2] = gravity_j2(ecef[i, 0], ecef[i, 1], ecef[i, 2])
        else:
            out[i, 0], out[i, 1], out[i, 2] = gravity_standard(ecef[i, 0], ecef[i, 1], ecef[i, 2])


@nb.njit(cache=True)
def local_frames(ecef, tec2l_out):
    """Batch ECEF -> local NED (n, 3, 3) as JSBSim 1.3 builds it (geodetic latitude); Tl2ec is its
    transpose."""
    for i in range(ecef.shape[0]):
        r, lon, latc, slon, clon, slat, clat = ecef_geocentric(ecef[i, 0], ecef[i, 1], ecef[i, 2])
        sg, cg = ecef_geodetic_sc(ecef[i, 0], ecef[i, 1], ecef[i, 2])
        m = tec2l(slon, clon, sg, cg)
        for k in range(9):
            tec2l_out[i, k // 3, k % 3] = m[k]


@nb.njit(cache=True)
def h_agl_arrays(ecef, terrain_elevation_ft, out):
    """Batch FGInertial::GetAltitudeAGL with the default ground callback: geodetic altitude minus the
    terrain elevation (ft)."""
    for i in range(ecef.shape[0]):
        lat, alt = ecef_geodetic(ecef[i, 0], ecef[i, 1], ecef[i, 2])
        out[i] = alt - terrain_elevation_ft[i]


def ecef_from_ic(lat_geod_rad, lon_rad, h_sl_ft):
    """The ECEF position (n, 3) FGInitialCondition builds from ic/lat-geod-rad, ic/long-gc-rad and
    ic/h-sl-ft (set in that order, as fdm/jsbsim_wing.py does)."""
    lat = np.ascontiguousarray(lat_geod_rad, dtype=np.float64)
    lon = np.ascontiguousarray(lon_rad, dtype=np.float64)
    h = np.ascontiguousarray(h_sl_ft, dtype=np.float64)
    hg = np.empty_like(h)
    _geod_alt_arrays(lat, h, hg)
    out = np.empty((lat.shape[0], 3), dtype=np.float64)
    geodetic_to_ecef_arrays(lon, lat, hg, out)
    return out


@nb.njit(cache=True)
def _geod_alt_arrays(lat, h_sl, out):
    for i in range(lat.shape[0]):
        out[i] = geodetic_alt_for_asl(lat[i], h_sl[i])

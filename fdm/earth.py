"""The Earth the aircraft fly over and its frame: standard gravity, the WGS84 ellipsoid and the wrap of
ENU angles, defined once.

Every module that needs g, the ellipsoid (the flight models, the autopilot's turn geometry, the geodetic
exports) or the wrap of an angle to [-pi, pi) (phases, courses, phase errors: the curves, the formation
node and laws, the analysis) takes it from here, and so does every output that shows the local ENU frame
on the globe (the flat-earth conversion around an origin, the compass heading). Pure constants and
functions; no state.
"""

from __future__ import annotations

import math

import numpy as np

G0_MPS2 = 9.80665  # standard gravity (m s-2), as JSBSim and the ISA use it

# WGS84 (NIMA TR8350.2): semi-major axis, flattening, first eccentricity squared
WGS84_A_M = 6378137.0
WGS84_F = 1.0 / 298.257223563
WGS84_E2 = WGS84_F * (2.0 - WGS84_F)


def wrap_pi(angle):
    """Wrap angles (arrays or floats) to [-pi, pi). A Python float stays one (the same arithmetic: a node's
    few rows a task are cheaper in floats than in arrays)."""
    if type(angle) is float:
        return (angle + math.pi) % (2.0 * math.pi) - math.pi
    return (np.asarray(angle) + np.pi) % (2.0 * np.pi) - np.pi


def radii_of_curvature(lat_deg: float) -> tuple[float, float]:
    """Meridian (north-south) and prime-vertical (east-west) radii of curvature at this latitude (m)."""
    s2 = math.sin(math.radians(lat_deg)) ** 2
    w = math.sqrt(1.0 - WGS84_E2 * s2)
    return WGS84_A_M * (1.0 - WGS84_E2) / w**3, WGS84_A_M / w


def enu_to_geodetic(east_m, north_m, up_m, origin: tuple[float, float, float]):
    """Flat-earth conversion around `origin`: (lat_deg, lon_deg, alt_m) arrays."""
    lat0, lon0, alt0 = origin
    r_m, r_n = radii_of_curvature(lat0)
    lat = lat0 + np.degrees(np.asarray(north_m, dtype=float) / r_m)
    lon = lon0 + np.degrees(np.asarray(east_m, dtype=float) / (r_n * math.cos(math.radians(lat0))))
    return lat, lon, alt0 + np.asarray(up_m, dtype=float)


def compass_deg(enu_rad):
    """ENU angle (counter-clockwise from east) -> compass heading in [0, 360) degrees."""
    return np.mod(90.0 - np.degrees(enu_rad), 360.0)

"""JSBSim 1.3's standard atmosphere (1976 U.S. Standard Atmosphere, ``FGStandardAtmosphere``) as array
functions, in JSBSim's units: ft, deg Rankine, psf (lbf/ft^2), slug/ft^3, ft/s.

Follows (read, not copied) ``src/models/atmosphere/FGStandardAtmosphere.cpp/.h`` and
``src/models/FGAtmosphere.cpp/.h``:

* the temperature table is in *geopotential* altitude; the input (``position/h-sl-ft``, what
  FGFDMExec::LoadInputs gives the atmosphere) is geometric and converted with the ISA Earth radius
  (6356766 m): ``H = h R / (R + h)``;
* temperature: linear interpolation in the table (FGTable clamps outside it); below sea level, the
  first lapse rate extended;
* pressure: the layer's base pressure (breakpoints computed once from 2116.228 psf down the table, as
  ``CalculatePressureBreakpoints``) times the barometric law of the layer (power law for a lapse rate,
  exponential for an isothermal layer), with the layer's base temperature read back through the table
  as JSBSim does;
* density P / (R T) with R = R*/M_air (dry air: JSBSim's vapour fraction is 0 unless set), speed of
  sound sqrt(1.4 R T), Sutherland viscosity and the kinematic viscosity.

No temperature bias, graded delta, pressure override or humidity (JSBSim's defaults); Fleet does not
expose them.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

# FGJSBBase / FGAtmosphere constants
FTTOM = 0.3048
KGTOSLUG = 0.06852168
RSTAR = 8.31432 * KGTOSLUG / ((FTTOM * FTTOM) * 1.8)  # ft lbf / R / mol (KelvinToRankine(fttom^2))
MAIR = 28.9645 * KGTOSLUG / 1000.0  # slug/mol
G0 = 9.80665 / FTTOM  # ft/s^2, ISA sea-level gravity
RDRY = RSTAR / MAIR  # ft lbf / slug / R
SHRATIO = 1.4
SUTHERLAND = 198.72  # R
BETA_VISC = 2.269690e-08  # slug/(s ft R^0.5)
EARTH_RADIUS_ISA_FT = 6356766.0 / FTTOM

STD_SL_TEMPERATURE_R = 518.67
STD_SL_PRESSURE_PSF = 2116.228
STD_SL_DENSITY = STD_SL_PRESSURE_PSF / (RDRY * STD_SL_TEMPERATURE_R)  # slug/ft^3
STD_SL_SOUNDSPEED_FPS = math.sqrt(SHRATIO * RDRY * STD_SL_TEMPERATURE_R)

# StdAtmosTemperatureTable: geopotential altitude (ft) -> temperature (R)
TABLE_H = np.array([0.0000, 36089.2388, 65616.7979, 104986.8766, 154199.4751, 167322.8346,
                    232939.6325, 278385.8268, 298556.4304], dtype=np.float64)
TABLE_T = np.array([518.67, 389.97, 389.97, 411.57, 487.17, 487.17, 386.37, 336.5028, 336.5028],
                   dtype=np.float64)
_NROWS = TABLE_H.shape[0]
LAPSE = np.array([(TABLE_T[b + 1] - TABLE_T[b]) / (TABLE_H[b + 1] - TABLE_H[b]) for b in range(_NROWS - 1)],
                 dtype=np.float64)


def _pressure_breakpoints() -> np.ndarray:
    pb = np.empty(_NROWS, dtype=np.float64)
    pb[0] = STD_SL_PRESSURE_PSF
    for b in range(_NROWS - 1):
        tmb = TABLE_T[b]
        dh = TABLE_H[b + 1] - TABLE_H[b]
        if LAPSE[b] != 0.0:
            pb[b + 1] = pb[b] * math.pow(tmb / (tmb + LAPSE[b] * dh), G0 / (RDRY * LAPSE[b]))
        else:
            pb[b + 1] = pb[b] * math.exp(-G0 * dh / (RDRY * tmb))
    return pb


PRESSURE_BREAKPOINTS = _pressure_breakpoints()


@nb.njit(cache=True, inline="always")
def geopotential_ft(h):
    """FGStandardAtmosphere::GeopotentialAltitude."""
    return (h * EARTH_RADIUS_ISA_FT) / (EARTH_RADIUS_ISA_FT + h)


@nb.njit(cache=True, inline="always")
def geometric_ft(hp):
    """FGStandardAtmosphere::GeometricAltitude."""
    return (hp * EARTH_RADIUS_ISA_FT) / (EARTH_RADIUS_ISA_FT - hp)


@nb.njit(cache=True, inline="always")
def _table_t(hp):
    # FGTable 1-D lookup: clamped at both ends, linear inside
    if hp <= TABLE_H[0]:
        return TABLE_T[0]
    if hp >= TABLE_H[_NROWS - 1]:
        return TABLE_T[_NROWS - 1]
    r = 1
    while r < _NROWS - 1 and TABLE_H[r] < hp:
        r += 1
    h0 = TABLE_H[r - 1]
    f = (hp - h0) / (TABLE_H[r] - h0)
    return f * (TABLE_T[r] - TABLE_T[r - 1]) + TABLE_T[r - 1]


@nb.njit(cache=True, inline="always")
def temperature_r(h):
    """FGStandardAtmosphere::GetTemperature at geometric altitude h (ft), deg R."""
    hp = geopotential_ft(h)
    if hp >= 0.0:
        return _table_t(hp)
    return TABLE_T[0] + hp * LAPSE[0]


# the temperature at each layer's base and each layer's barometric exponent: GetPressure recomputes both
# on every call from the table alone; computed once here by the same operations (the same numbers)
BASE_T = np.array([temperature_r.py_func(geometric_ft.py_func(TABLE_H[b])) for b in range(_NROWS - 1)],
                  dtype=np.float64)
EXPONENT = np.array([G0 / (RDRY * LAPSE[b]) if LAPSE[b] != 0.0 else 0.0 for b in range(_NROWS - 1)],
                    dtype=np.float64)


@nb.njit(cache=True, inline="always")
def pressure_psf(h):
    """FGStandardAtmosphere::GetPressure at geometric altitude h (ft), psf."""
    hp = geopotential_ft(h)
    base = TABLE_H[0]
    b = 0
    while b < _NROWS - 2:
        test = TABLE_H[b + 1]
        if hp < test:
            break
        base = test
        b += 1
    tmb = BASE_T[b]  # temperature_r(geometric_ft(base))
    dh = hp - base
    lmb = LAPSE[b]
    if lmb != 0.0:
        return PRESSURE_BREAKPOINTS[b] * math.pow(tmb / (tmb + lmb * dh), EXPONENT[b])  # G0 / (RDRY lmb)
    return PRESSURE_BREAKPOINTS[b] * math.exp(-G0 * dh / (RDRY * tmb))


@nb.njit(cache=True, inline="always")
def std_atmosphere(h):
    """FGAtmosphere::Calculate at geometric altitude h (ft ASL): (T R, P psf, rho slug/ft^3, a ft/s,
    kinematic viscosity ft^2/s)."""
    t = temperature_r(h)
    p = pressure_psf(h)
    rho = p / (RDRY * t)
    a = math.sqrt(SHRATIO * RDRY * t)
    visc = BETA_VISC * math.pow(t, 1.5) / (SUTHERLAND + t)
    return t, p, rho, a, visc / rho


@nb.njit(cache=True, inline="always")
def std_atmosphere_tpra(h):
    """(T, P, rho, a) at geometric altitude h (ft ASL), without the viscosity."""
    t = temperature_r(h)
    p = pressure_psf(h)
    return t, p, p / (RDRY * t), math.sqrt(SHRATIO * RDRY * t)


@nb.njit(cache=True, inline="always")
def kinematic_viscosity(t, rho):
    """FGAtmosphere: Sutherland's viscosity over the density (ft^2/s)."""
    return BETA_VISC * math.pow(t, 1.5) / (SUTHERLAND + t) / rho


@nb.njit(cache=True)
def atmosphere_arrays(h_sl_ft, out):
    """Batch FGAtmosphere::Calculate: out (n, 5) = T (R), P (psf), rho (slug/ft^3), a (ft/s),
    kinematic viscosity (ft^2/s) at each geometric altitude (ft ASL)."""
    for i in range(h_sl_ft.shape[0]):
        out[i, 0], out[i, 1], out[i, 2], out[i, 3], out[i, 4] = std_atmosphere(h_sl_ft[i])


def atmosphere(h_sl_ft) -> dict[str, np.ndarray]:
    """Convenience: JSBSim-named atmosphere properties at altitudes ``h_sl_ft`` (ft ASL)."""
    h = np.ascontiguousarray(np.atleast_1d(h_sl_ft), dtype=np.float64)
    out = np.empty((h.shape[0], 5), dtype=np.float64)
    atmosphere_arrays(h, out)
    return {"atmosphere/T-R": out[:, 0], "atmosphere/P-psf": out[:, 1],
            "atmosphere/rho-slugs_ft3": out[:, 2], "atmosphere/a-fps": out[:, 3],
            "atmosphere/kinematic-viscosity-ft2_sec": out[:, 4],
            "atmosphere/T-sl-R": np.full_like(h, STD_SL_TEMPERATURE_R),
            "atmosphere/P-sl-psf": np.full_like(h, STD_SL_PRESSURE_PSF),
            "atmosphere/rho-sl-slugs_ft3": np.full_like(h, STD_SL_DENSITY),
            "atmosphere/a-sl-fps": np.full_like(h, STD_SL_SOUNDSPEED_FPS)}

"""Shared air: one frozen, spatially correlated Dryden turbulence field that every aircraft flies through.

Owns the turbulence field (a sum of random Fourier modes of an isotropic, incompressible Dryden
field), the MIL-F-8785C low-altitude intensities and length scales it is scaled to (the ones JSBSim's
own Dryden uses below 1000 ft), and the theory the tests hold it to: the one-point Dryden spectra and
the longitudinal and lateral correlation functions. It knows positions in local ENU metres and time
in seconds, nothing of aircraft, guidance or the runner.

The field. MIL-F-8785C's Dryden spectra at low altitude are those of an isotropic field along any
horizontal line: u (longitudinal) and v (lateral) share sigma_u and L_u, w has its own sigma_w and
L_w = h. So the field is two independent isotropic Dryden fields: one with (sigma_u, L_u) gives the
east and north components, one with (sigma_w, L_w) the up component. Each is a sum of N Fourier modes
u(x) = sum_n A_n cos(k_n . x) + B_n sin(k_n . x): |k_n| on a log grid over 0.1/L .. 2 pi / 1 m
(cell weights exact integrals of the energy spectrum E(k)), directions uniform on the sphere, each
mode a circularly polarised wave normal to k_n (incompressible) carrying its cell's energy (the
stochastic-noise-generation form of Bechara et al. 1994, AIAA J. 32(3), with quasi-random directions:
see _Modes). The ensemble statistics are the isotropic Dryden ones up to the |k| quadrature, and the
sum of 1000 modes is Gaussian to a good approximation; there is no box: nothing is periodic, nothing is interpolated, any point of space can be sampled (memory O(N), set
up in milliseconds). Taylor's hypothesis: the field is frozen and carried by the mean wind,
gust(x, t) = U(x - W t).

Why not a turbulence box. hipersim's Mann boxes (MIT, DTU) were the first choice; a Mann box has one
length scale and, with Gamma = 0, sigma_u = sigma_v = sigma_w, whereas the low-altitude model at 50 m
has sigma_u / sigma_w = 1.6 and L_u / L_w = 4, and with shear (Gamma > 0) sigma_v < sigma_u, which the
model does not have: one box cannot reproduce it. And a uniform box cannot span both scales the study
needs: L_u ~ 200 m wants a box of a few km, the 2 Hz the tests check at 11 m/s wants metre cells
(a 2 km box at 2 m is 10^9 cells). Random modes need neither.

Rotary gusts (p_g, q_g, r_g) are not modelled: JSBSim's atmosphere/p-turb-rad_sec etc. are read-only
and its aerodynamics read p - p_turb, so only its own turbulence models can set them; the gust goes in
through the linear gust vector at the centre of gravity (atmosphere/gust-*-fps, see fdm.jsbsim_wing).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

FT = 0.3048

# The field's |k| range, relative to L below and absolute above: below 0.1 / L the Dryden energy
# spectrum holds < 4e-6 of the variance; above 2 pi / 1 m, 0.5 % of sigma_w^2 (L_w = 50 m) and 0.1 % of
# sigma_u^2, in wavelengths shorter than the 1.5 m wing, which it averages out.
K_LOW_PER_L = 0.1
K_HIGH_RAD_PER_M = 2.0 * math.pi / 1.0
DEFAULT_MODES = 1000


@dataclass(frozen=True)
class DrydenScales:
    """Intensities (m/s) and length scales (m) of MIL-F-8785C's low-altitude model at one height."""

    sigma_u_mps: float  # = sigma_v
    sigma_w_mps: float
    length_u_m: float  # = L_v (MIL-F-8785C form of the v spectrum)
    length_w_m: float
    height_m: float


def milspec_low_altitude(windspeed_20ft_mps: float, height_m: float) -> DrydenScales:
    """MIL-F-8785C low-altitude (below 1000 ft) sigma and L, as JSBSim's FGWinds computes them.

    sigma_w = 0.1 W20, sigma_u = sigma_v = sigma_w / (0.177 + 0.000823 h)^0.4,
    L_w = h, L_u = L_v = h / (0.177 + 0.000823 h)^1.2, h in feet, clipped below at 10 ft.
    """
    h_ft = max(height_m / FT, 10.0)
    if h_ft > 1000.0:
        raise ValueError(f"the low-altitude model holds below 1000 ft (305 m), got {height_m:g} m")
    c = 0.177 + 0.000823 * h_ft
    sigma_w = 0.1 * windspeed_20ft_mps
    return DrydenScales(sigma_u_mps=sigma_w / c**0.4, sigma_w_mps=sigma_w, length_u_m=h_ft / c**1.2 * FT,
                        length_w_m=h_ft * FT, height_m=height_m)


# ---------------------------------------------------------------------------- theory
def dryden_energy_spectrum(k, sigma: float, length: float):
    """E(k) of the isotropic field whose longitudinal correlation is exp(-r / L): ∫E dk = 3 sigma^2 / 2."""
    x = np.asarray(k) * length
    return 8.0 / math.pi * sigma**2 * length * x**4 / (1.0 + x * x) ** 3


def _energy_integral(x):
    """∫_0^x t^4 / (1 + t^2)^3 dt (closed form; tends to 3 pi / 16)."""
    x = np.asarray(x, dtype=float)
    return (3.0 * np.arctan(x) - x * (3.0 + 5.0 * x * x) / (1.0 + x * x) ** 2) / 8.0


def correlation_longitudinal(r, length: float):
    """f(r): correlation of the velocity component along the separation."""
    return np.exp(-np.asarray(r) / length)


def correlation_lateral(r, length: float):
    """g(r) = f + r f' / 2: correlation of a component normal to the separation."""
    r = np.asarray(r)
    return (1.0 - r / (2.0 * length)) * np.exp(-r / length)


def dryden_psd_longitudinal(f_hz, sigma: float, length: float, speed_mps: float):
    """One-sided PSD (m^2 s^-2 / Hz) of the along-track component flown through at speed_mps."""
    w = 2.0 * math.pi * np.asarray(f_hz) * length / speed_mps
    return 4.0 * sigma**2 * length / speed_mps / (1.0 + w * w)


def dryden_psd_lateral(f_hz, sigma: float, length: float, speed_mps: float):
    """One-sided PSD of a component normal to the track (v, and w with its own sigma and L)."""
    w = 2.0 * math.pi * np.asarray(f_hz) * length / speed_mps
    return 2.0 * sigma**2 * length / speed_mps * (1.0 + 3.0 * w * w) / (1.0 + w * w) ** 2


# ---------------------------------------------------------------------------- the field
# R2 low-discrepancy sequence (Roberts 2018): frac(u + i / phi2, u' + i / phi2^2), phi2 the plastic number
_PHI2 = 1.324717957244746


class _Modes:
    """One isotropic Dryden field as N Fourier modes; keeps the components asked for.

    Mode n is a circularly polarised wave a_n (e1 cos(k_n . x + psi_n) + e2 sin(k_n . x + psi_n)) with
    e1, e2 = +-k_n x e1 unit vectors normal to k_n (divergence-free; the handedness drawn per mode, so
    the field has no mean helicity) and a_n^2 = 2 ∫_cell E dk: each mode carries its cell's energy
    exactly, shared between the components as (1 - k_i^2 / k^2) (the isotropic tensor), so a draw's
    variance does not scatter with the amplitudes. The directions run through the R2 sequence from a
    random start: uniform on the sphere one by one (the ensemble is exactly isotropic), and spread over
    it in every run of consecutive |k| cells (a draw's spectrum along any line is smooth: with
    independent directions, 1000 modes leave +-30 % lumps in a fifth of a decade).
    """

    def __init__(self, sigma: float, length: float, n_modes: int, rng: np.random.Generator, components):
        edges = np.geomspace(K_LOW_PER_L / length, max(K_HIGH_RAD_PER_M, 10.0 / length), n_modes + 1)
        weight = 8.0 / math.pi * sigma**2 * np.diff(_energy_integral(edges * length))  # ∫_cell E dk
        k = np.sqrt(edges[:-1] * edges[1:])
        k *= np.exp(rng.uniform(-0.5, 0.5, n_modes) * np.diff(np.log(edges)))  # jitter within its cell
        i = np.arange(n_modes)
        start = rng.uniform(0.0, 1.0, 2)
        z = 2.0 * np.mod(start[0] + i / _PHI2, 1.0) - 1.0
        az = 2.0 * math.pi * np.mod(start[1] + i / _PHI2**2, 1.0)
        rho = np.sqrt(1.0 - z * z)
        d = np.stack([rho * np.cos(az), rho * np.sin(az), z], axis=1)
        # e1: a random direction normal to k; e2 = +-k x e1
        g = rng.standard_normal((n_modes, 3))
        g -= np.sum(g * d, axis=1, keepdims=True) * d
        e1 = g / np.linalg.norm(g, axis=1, keepdims=True)
        e2 = np.cross(d, e1) * rng.choice([-1.0, 1.0], n_modes)[:, None]
        psi = rng.uniform(0.0, 2.0 * math.pi, n_modes)[:, None]
        amp = np.sqrt(2.0 * weight)[:, None]
        a = amp * (e1 * np.cos(psi) + e2 * np.sin(psi))  # multiplies cos(k . x)
        b = amp * (e2 * np.cos(psi) - e1 * np.sin(psi))  # multiplies sin(k . x)
        self.k = d * k[:, None]  # (N, 3): east, north, up
        self.a = np.ascontiguousarray(a[:, components].T)  # (components, N)
        self.b = np.ascontiguousarray(b[:, components].T)

    def at(self, xyz: np.ndarray) -> np.ndarray:
        """Field at points xyz (3, n): (components, n); in blocks of points to bound the memory."""
        n = xyz.shape[1]
        out = np.empty((self.a.shape[0], n))
        for i in range(0, n, _BLOCK):
            ph = self.k @ xyz[:, i:i + _BLOCK]
            ph -= _TWO_PI * np.rint(ph * (1.0 / _TWO_PI))  # reduced in float64 to [-pi, pi]
            # cos and sin in float32 (SIMD: 5x faster than float64; 1e-7 of each mode), summed in float64
            p32 = ph.astype(np.float32)
            out[:, i:i + _BLOCK] = self.a @ np.cos(p32).astype(np.float64) + self.b @ np.sin(p32).astype(np.float64)
        return out


_BLOCK = 512  # points per block: (N modes x 512) phases, 4 MB at N = 1000
_TWO_PI = 2.0 * math.pi


class TurbulenceField:
    """MIL-F-8785C low-altitude Dryden turbulence, frozen, carried by the mean wind (ENU, SI).

    ``gust(t, east, north, up)`` returns the gust (east, north, up) in m/s at those points at time t:
    the horizontal components from the (sigma_u, L_u) field, the vertical one from the (sigma_w, L_w)
    field, both evaluated at x - W t.
    """

    def __init__(self, scales: DrydenScales, wind_en_mps, rng: np.random.Generator, n_modes: int = DEFAULT_MODES):
        self.scales = scales
        self.wind_en_mps = (float(wind_en_mps[0]), float(wind_en_mps[1]))
        rng_uv, rng_w = rng.spawn(2)
        self._uv = _Modes(scales.sigma_u_mps, scales.length_u_m, n_modes, rng_uv, [0, 1])
        self._w = _Modes(scales.sigma_w_mps, scales.length_w_m, n_modes, rng_w, [2])
        self.n_modes = n_modes

    @property
    def nbytes(self) -> int:
        return sum(a.nbytes for m in (self._uv, self._w) for a in (m.k, m.a, m.b))

    def gust(self, t_s: float, east_m, north_m, up_m) -> np.ndarray:
        """(3, n) gust east, north, up at the points at time t_s."""
        we, wn = self.wind_en_mps
        xyz = np.array([np.asarray(east_m, dtype=float) - we * t_s, np.asarray(north_m, dtype=float) - wn * t_s,
                        np.asarray(up_m, dtype=float)], ndmin=2)
        return np.concatenate([self._uv.at(xyz), self._w.at(xyz)])


class FleetAir:
    """The gust each aircraft of a fleet meets, in one of three correlations.

    - ``spatial``: one field; each aircraft samples it at its own position (real air).
    - ``independent``: one field per aircraft, each sampled at its own position (the uncorrelated bound).
    - ``identical``: one field, sampled at the first aircraft's position, that gust given to all
      (the fully correlated bound: the same gust sequence in time).
    """

    def __init__(self, scales: DrydenScales, wind_en_mps, correlation: str, n_aircraft: int,
                 seed_sequence: np.random.SeedSequence, n_modes: int = DEFAULT_MODES):
        if correlation not in ("spatial", "independent", "identical"):
            raise ValueError(f"correlation {correlation!r}; expected spatial, independent or identical")
        self.correlation = correlation
        self.n = n_aircraft
        n_fields = n_aircraft if correlation == "independent" else 1
        seqs = seed_sequence.spawn(n_fields)
        self.fields = [TurbulenceField(scales, wind_en_mps, np.random.default_rng(s), n_modes) for s in seqs]

    def gust(self, t_s: float, east_m, north_m, up_m) -> np.ndarray:
        """(3, n_aircraft) gust east, north, up at each aircraft."""
        e, n, u = (np.asarray(a, dtype=float).reshape(self.n) for a in (east_m, north_m, up_m))
        if self.correlation == "spatial":
            return self.fields[0].gust(t_s, e, n, u)
        if self.correlation == "identical":
            return np.repeat(self.fields[0].gust(t_s, e[:1], n[:1], u[:1]), self.n, axis=1)
        return np.concatenate([f.gust(t_s, e[i:i + 1], n[i:i + 1], u[i:i + 1]) for i, f in enumerate(self.fields)],
                              axis=1)


__all__ = ["DrydenScales", "milspec_low_altitude", "dryden_energy_spectrum", "correlation_longitudinal",
           "correlation_lateral", "dryden_psd_longitudinal", "dryden_psd_lateral", "TurbulenceField", "FleetAir",
           "DEFAULT_MODES"]

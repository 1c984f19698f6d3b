"""What one block of a flight flew: the law, the path, the gains, the wind and the airspeed, with uncertainties.

- The law: Paparazzi's GVF logs t_norm = |E grad phi| = |grad phi| (about 2/a on its normalised ellipse, well
  under 1 per metre) and n_norm = ke |phi| |grad phi|; the IK-GVF logs t_norm = alpha, the tangential speed
  (about the ground speed, m/s), and an error = phi + gamma that differs from phi by its reference gamma.
  ``law`` is "gvf" when t_norm is under 1 and "ik-gvf" otherwise.
- The path: Paparazzi's normalised ellipse phi = (x'/a)^2 + (y'/b)^2 - 1 (x', y' the position about the centre,
  rotated by the ellipse's angle) fitted by least squares to the logged GVF:phi at the logged positions; the
  circle (a = b) unless the ellipse's axes differ by more than 3 % and 5 standard errors. On the GVF the radius
  also follows from the logged values alone, a = 2 sqrt(1 + phi) / t_norm, the flight plan's own radius.
- ke and s: as logged (the block's most common value; ke changes a few rows into a block as the flight plan's
  settings arrive); on the GVF checked against n_norm / (t_norm |phi|). kd (Paparazzi's kn, not logged): the
  least-squares gain of omega - omega_d on the replayed feedback term (``replay.py``).
- Wind and airspeed: the ground velocity around the orbit lies on a circle in the velocity plane centred on
  the wind with the airspeed as radius (steady wind, constant airspeed); fitted to the fresh GPS fixes.

Uncertainties are moving-block bootstrap standard deviations (blocks of ``BOOT_BLOCK_S`` seconds, so that the
autocorrelated residuals of an orbit are resampled together), ``BOOT_N`` resamples with a fixed seed.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.optimize import least_squares

BOOT_N = 200
BOOT_BLOCK_S = 10.0
BOOT_SEED = 2025
GVF_TNORM_MAX = 1.0  # t_norm above this: the IK-GVF's tangential speed, not a gradient norm
ROBUST_PHI = 0.05  # phi residuals beyond this count linearly (soft L1): a transient from far away does not pull the fit
SETTLE_S = 5.0  # rows this long after a block starts are left out of the fits (gains and path arriving)


def _mode(v: np.ndarray) -> float:
    v = v[np.isfinite(v)]
    vals, counts = np.unique(v, return_counts=True)
    return float(vals[np.argmax(counts)])


def block_indices(n: int, dt: float, rng: np.random.Generator, block_s: float = BOOT_BLOCK_S) -> np.ndarray:
    """Row indices of one moving-block bootstrap resample of n rows."""
    L = max(1, min(n, int(round(block_s / dt))))
    starts = rng.integers(0, n - L + 1, size=int(math.ceil(n / L)))
    return (starts[:, None] + np.arange(L)[None, :]).ravel()[:n]


def bootstrap(fn, n: int, dt: float, n_boot: int = BOOT_N, seed: int = BOOT_SEED) -> np.ndarray:
    """Standard deviation over moving-block resamples of fn(idx) (a vector)."""
    rng = np.random.default_rng(seed)
    reps = np.array([fn(block_indices(n, dt, rng)) for _ in range(n_boot)])
    return np.nanstd(reps, axis=0, ddof=1)


# --- the path -------------------------------------------------------------------------------------------

def ellipse_phi(p, east, north):
    """Paparazzi's normalised ellipse function at (east, north) for p = (cx, cy, a, b, alpha)."""
    cx, cy, a, b, al = p
    dx, dy = east - cx, north - cy
    c, s = math.cos(al), math.sin(al)
    xr, yr = c * dx + s * dy, -s * dx + c * dy
    return (xr / a) ** 2 + (yr / b) ** 2 - 1.0


def _fit_circle_phi(east, north, phi, x0):
    def res(p):
        return ((east - p[0]) ** 2 + (north - p[1]) ** 2) / (p[2] * p[2]) - 1.0 - phi
    return least_squares(res, x0, loss="soft_l1", f_scale=ROBUST_PHI).x


def _fit_ellipse_phi(east, north, phi, x0):
    return least_squares(lambda p: ellipse_phi(p, east, north) - phi, x0, loss="soft_l1", f_scale=ROBUST_PHI).x


def kasa(x, y):
    """Algebraic (Kasa) circle fit: centre and radius."""
    A = np.c_[2.0 * x, 2.0 * y, np.ones_like(x)]
    sol = np.linalg.lstsq(A, x * x + y * y, rcond=None)[0]
    return sol[0], sol[1], math.sqrt(max(sol[2] + sol[0] ** 2 + sol[1] ** 2, 0.0))


def geometric_circle(x, y):
    """Least-squares geometric circle fit (distances), started from Kasa's."""
    cx, cy, r = kasa(x, y)
    sol = least_squares(lambda p: np.hypot(x - p[0], y - p[1]) - p[2], [cx, cy, r], method="lm").x
    return float(sol[0]), float(sol[1]), float(abs(sol[2]))


def fit_path(east, north, phi, dt: float, n_boot: int = BOOT_N) -> dict:
    """The path's implicit function fitted to the logged phi; circle unless an ellipse is clearly better."""
    ok = np.isfinite(phi) & (phi > -1.0)
    e, n, f = east[ok], north[ok], phi[ok]
    cx, cy, _ = kasa(e, n)
    rho = np.hypot(e - cx, n - cy)
    r0 = float(np.median(rho / np.sqrt(1.0 + f)))
    circ = _fit_circle_phi(e, n, f, [cx, cy, r0])
    circ_res = ((e - circ[0]) ** 2 + (n - circ[1]) ** 2) / circ[2] ** 2 - 1.0 - f
    circ_sd = bootstrap(lambda i: _fit_circle_phi(e[i], n[i], f[i], circ), len(e), dt, n_boot)
    ell = _fit_ellipse_phi(e, n, f, [circ[0], circ[1], abs(circ[2]) * 1.01, abs(circ[2]) * 0.99, 0.3])
    a, b = abs(ell[2]), abs(ell[3])
    ell_sd = bootstrap(lambda i: _fit_ellipse_phi(e[i], n[i], f[i], ell), len(e), dt, min(n_boot, 100))
    diff, diff_sd = abs(a - b), math.hypot(ell_sd[2], ell_sd[3])
    is_ellipse = diff > 0.03 * max(a, b) and diff > 5.0 * diff_sd
    out = {"rms_phi_residual": float(np.sqrt(np.mean(circ_res ** 2))), "rows": int(ok.sum()),
           "p90_abs_phi_residual": float(np.percentile(np.abs(circ_res), 90))}
    if is_ellipse:
        if a < b:  # a the major axis, its angle counter-clockwise from east
            a, b, ang = b, a, ell[4] + math.pi / 2
            sa, sb = ell_sd[3], ell_sd[2]
        else:
            ang, sa, sb = ell[4], ell_sd[2], ell_sd[3]
        res = ellipse_phi(ell, e, n) - f
        out.update({"type": "ellipse", "center_m": [float(ell[0]), float(ell[1])], "semi_axes_m": [a, b],
                    "rotation_deg": float(math.degrees(ang) % 180.0),
                    "center_sd_m": [float(ell_sd[0]), float(ell_sd[1])], "semi_axes_sd_m": [float(sa), float(sb)],
                    "rms_phi_residual": float(np.sqrt(np.mean(res ** 2))),
                    "p90_abs_phi_residual": float(np.percentile(np.abs(res), 90))})
    else:
        out.update({"type": "circle", "center_m": [float(circ[0]), float(circ[1])], "radius_m": float(abs(circ[2])),
                    "center_sd_m": [float(circ_sd[0]), float(circ_sd[1])], "radius_sd_m": float(circ_sd[2])})
    out["ellipse_fit_semi_axes_m"] = [float(max(a, b)), float(min(a, b))]
    return out


def path_error_m(path: dict, east, north) -> np.ndarray:
    """Signed distance-like error to the path: for a circle rho - R (m, outside positive); for an ellipse
    the scaled radial distance (sqrt(1 + phi) - 1) times the mean semi-axis."""
    cx, cy = path["center_m"]
    if path["type"] == "circle":
        return np.hypot(east - cx, north - cy) - path["radius_m"]
    a, b = path["semi_axes_m"]
    ph = ellipse_phi((cx, cy, a, b, math.radians(path["rotation_deg"])), east, north)
    return (np.sqrt(np.maximum(1.0 + ph, 0.0)) - 1.0) * 0.5 * (a + b)


# --- wind and airspeed ----------------------------------------------------------------------------------

def fit_wind(vel_e, vel_n, dt: float, n_boot: int = BOOT_N) -> dict:
    """Wind (centre) and airspeed (radius) of the circle the ground velocity draws around the orbit."""
    ok = np.isfinite(vel_e) & np.isfinite(vel_n)
    ve, vn = vel_e[ok], vel_n[ok]
    we, wn, va = geometric_circle(ve, vn)
    sd = bootstrap(lambda i: np.array(geometric_circle(ve[i], vn[i])), len(ve), dt, n_boot)
    speed = math.hypot(we, wn)
    # the compass direction the wind blows from; its sd from the centre's sd across the wind direction
    from_deg = math.degrees(math.atan2(-we, -wn)) % 360.0
    speed_sd = math.hypot(sd[0] * we, sd[1] * wn) / speed if speed > 0 else math.hypot(sd[0], sd[1])
    from_sd = math.degrees(math.hypot(sd[0] * wn, sd[1] * we) / speed ** 2) if speed > 0 else 180.0
    course_span = float(np.ptp(np.unwrap(np.arctan2(vn, ve))))
    resid = np.hypot(ve - we, vn - wn) - va
    return {"wind_en_mps": [we, wn], "wind_en_sd_mps": [float(sd[0]), float(sd[1])], "wind_mps": speed,
            "wind_sd_mps": float(speed_sd), "wind_from_deg": from_deg, "wind_from_sd_deg": float(min(from_sd, 180.0)),
            "airspeed_mps": va, "airspeed_sd_mps": float(sd[2]), "airspeed_residual_rms_mps": float(np.sqrt(np.mean(resid ** 2))),
            "course_span_deg": math.degrees(course_span), "full_orbit": course_span >= 2.0 * math.pi}


# --- one block ------------------------------------------------------------------------------------------

def law_of(seg) -> str:
    tn = seg["gvf_t_norm"].values
    tn = tn[np.isfinite(tn)]
    return "gvf" if tn.size and np.median(tn) < GVF_TNORM_MAX else "ik-gvf"


AIRBORNE_MPS = 6.0  # rows slower than this (a landing at the block's end) are left out of the fits


def airborne(seg) -> np.ndarray:
    gs = seg["groundspeed_mps"].values
    return np.isfinite(gs) & (gs > AIRBORNE_MPS)


def settled(seg, settle_s: float = SETTLE_S):
    t = seg["time"].values
    return seg.isel(time=t >= t[0] + settle_s)


def identify_block(seg, n_boot: int = BOOT_N) -> dict:
    """Law, path, gains, wind and airspeed of one segment (``reader.split_blocks``)."""
    t = seg["time"].values
    dt = float(np.median(np.diff(t)))
    law = law_of(seg)
    body = settled(seg)
    fresh = body["gps_fresh"].values.astype(bool) & airborne(body)
    e, n = body["east_m"].values, body["north_m"].values
    phi = body["gvf_phi"].values
    path = fit_path(e[fresh], n[fresh], phi[fresh], dt * fresh.size / max(fresh.sum(), 1), n_boot)
    ke, s = _mode(body["gvf_ke"].values), _mode(body["gvf_s"].values)
    out = {"law": law, "path": path, "ke": ke, "s": int(s), "duration_s": float(t[-1] - t[0] + dt)}
    if law == "gvf":
        tn, nn = body["gvf_t_norm"].values, body["gvf_n_norm"].values
        good = np.isfinite(tn) & (tn > 0) & np.isfinite(phi) & (phi > -1.0)
        a_logged = 2.0 * np.sqrt(1.0 + phi[good]) / tn[good]
        out["logged_radius_m"] = float(np.median(a_logged))
        big = good & (np.abs(phi) > 0.02)
        out["logged_ke_check"] = float(np.median(np.abs(nn[big]) / (tn[big] * np.abs(phi[big])))) if big.any() else None
    else:
        gamma = body["gvf_error"].values - phi
        out["ik_reference_amplitude"] = float(np.nanpercentile(np.abs(gamma), 99))
    out["wind"] = fit_wind(body["vel_e_mps"].values[fresh], body["vel_n_mps"].values[fresh],
                           dt * fresh.size / max(fresh.sum(), 1), n_boot)
    return out

"""The guidance law a block flew, evaluated on its logged states against its logged command.

GVF blocks: the project's own law (``autopilot.gvf.turn_rate`` on ``autopilot.gvf.paparazzi_circle_eval``,
the normalised circle Paparazzi flies, or the normalised ellipse for an ellipse) at the logged GPS position
and ground velocity, with the identified path, the logged ke and s per row. Paparazzi logs the two parts of
its command: omega_d (the feed-forward, no gain in it) and omega = omega_d + kn (feedback). The feed-forward
is compared as it is; kn, not logged, is the least-squares gain of omega - omega_d on the feedback term (with
a bootstrap standard deviation), and the whole command is then compared with omega. Rows are the fresh GPS
fixes after the block's first seconds, airborne, where the logged phi is the path's (``PHI_MATCH``).

IK-GVF blocks (Zhou, Bautista, Yao, Garcia de Marina, ICRA 2025, arXiv 2502.17313), evaluated here from the
paper's construction, not from any code of theirs: e = phi + gamma(t), the desired velocity
pd = alpha t_hat + u_n with u_n = n (-ke e - gamma_dot) / |n|^2, t_hat = s E n / |n|, alpha =
sqrt(V^2 - |u_n|^2) (V the ground speed); omega_d = (pd x d(pd)/dt) / V^2 with the derivative taken along
pd (the paper's ideal-tracking form), omega = omega_d + kn (v x pd) / V^2. gamma is the logged error - phi
(a sinusoid switched on and off, its phase reset, in these flights), gamma_dot and gamma_ddot from a cubic
Savitzky-Golay fit over ``IK_SMOOTH_S`` (a switch-on is a step in gamma_dot: the replay spikes there).
Derivatives of pd are central finite differences (step 1 ms), so the replay carries their error (well
under 1e-4 rad/s).
"""

from __future__ import annotations

import math

import numpy as np

from autopilot.curves import CurveEval
from autopilot.gvf import paparazzi_circle_eval, turn_rate
from experiments.flightlog.identify import BOOT_N, airborne, bootstrap, settled


def path_eval(path: dict, east, north) -> CurveEval:
    """Paparazzi's normalised implicit function of the path (circle or ellipse), gradient and Hessian."""
    cx, cy = path["center_m"]
    dx, dy = east - cx, north - cy
    if path["type"] == "circle":
        return paparazzi_circle_eval(dx, dy, path["radius_m"])
    a, b = path["semi_axes_m"]
    al = math.radians(path["rotation_deg"])
    c, s = math.cos(al), math.sin(al)
    xr, yr = c * dx + s * dy, -s * dx + c * dy
    ia, ib = 1.0 / (a * a), 1.0 / (b * b)
    phi = xr * xr * ia + yr * yr * ib - 1.0
    gxr, gyr = 2.0 * xr * ia, 2.0 * yr * ib
    gx, gy = c * gxr - s * gyr, s * gxr + c * gyr
    hxx = 2.0 * (c * c * ia + s * s * ib)
    hyy = 2.0 * (s * s * ia + c * c * ib)
    hxy = 2.0 * c * s * (ia - ib)
    return CurveEval(phi, gx, gy, hxx, hxy, hyy)


PHI_MATCH = 0.2  # rows whose logged phi the path misses by more than this flew another path (the next block's)


def _rows(seg, path):
    body = settled(seg)
    keep = body["gps_fresh"].values.astype(bool) & airborne(body)
    for v in ("gvf_omega_radps", "gvf_omega_d_radps", "gvf_ke", "gvf_s", "gvf_phi"):
        keep &= np.isfinite(body[v].values)
    ev = path_eval(path, body["east_m"].values, body["north_m"].values)
    keep &= np.abs(ev.phi - body["gvf_phi"].values) < PHI_MATCH
    return body.isel(time=keep)


def _rms(x) -> float:
    return float(np.sqrt(np.mean(np.square(x)))) if np.size(x) else math.nan


def _median_abs(x) -> float:
    return float(np.median(np.abs(x))) if np.size(x) else math.nan


def _kn_fit(y, fb, dt, n_boot):
    def fit(i):
        d = float(np.dot(fb[i], fb[i]))
        return np.array([np.dot(fb[i], y[i]) / d if d > 0 else math.nan])
    kn = float(fit(np.arange(len(y)))[0])
    return kn, float(bootstrap(fit, len(y), dt, n_boot)[0])


def replay_gvf(seg, path: dict, n_boot: int = BOOT_N) -> dict:
    """The project's GVF on the logged states of a GVF block against its logged omega_d and omega."""
    r = _rows(seg, path)
    t = r["time"].values
    e, n = r["east_m"].values, r["north_m"].values
    ve, vn = r["vel_e_mps"].values, r["vel_n_mps"].values
    ke, s = r["gvf_ke"].values, r["gvf_s"].values
    ev = path_eval(path, e, n)
    ff = turn_rate(ev, ve, vn, s, ke, 0.0)
    fb = turn_rate(ev, ve, vn, s, ke, 1.0) - ff
    om, omd = r["gvf_omega_radps"].values, r["gvf_omega_d_radps"].values
    dt = float(np.median(np.diff(t)))
    kn, kn_sd = _kn_fit(om - omd, fb, dt, n_boot)
    rep = ff + kn * fb
    return {"law": "gvf", "kn": kn, "kn_sd": kn_sd, "rows": int(t.size),
            "replay_rms": _rms(rep - om), "replay_median_abs": _median_abs(rep - om),
            "feed_forward_rms": _rms(ff - omd),
            "command_rms": _rms(om), "phi_model_rms": _rms(ev.phi - r["gvf_phi"].values),
            "series": {"time_s": t, "logged": om, "replayed": rep, "logged_ff": omd, "replayed_ff": ff}}


# --- IK-GVF ---------------------------------------------------------------------------------------------

def _ik_pd(path, east, north, e_val, gdot, V, s, ke):
    ev = path_eval(path, east, north)
    nn2 = ev.gx * ev.gx + ev.gy * ev.gy
    k = (-ke * e_val - gdot) / nn2
    unx, uny = k * ev.gx, k * ev.gy
    un2 = unx * unx + uny * uny
    alpha = np.sqrt(np.maximum(V * V - un2, 0.0))
    nnorm = np.sqrt(nn2)
    tx, ty = s * ev.gy / nnorm, -s * ev.gx / nnorm
    return alpha * tx + unx, alpha * ty + uny, alpha, np.sqrt(un2), ev.phi


def _rates(t, g, smooth_s: float):
    """First and second time derivatives of g: central differences, or (smooth_s > 0) a cubic Savitzky-Golay
    fit over smooth_s seconds (the logged reference carries 1e-6 rounding and phase resets)."""
    if smooth_s <= 0.0:
        d1 = np.gradient(g, t)
        return d1, np.gradient(d1, t)
    from scipy.signal import savgol_filter

    dt = float(np.median(np.diff(t)))
    win = max(5, int(round(smooth_s / dt)) | 1)
    if win > len(g):
        win = len(g) if len(g) % 2 else len(g) - 1
    return (savgol_filter(g, win, 3, deriv=1, delta=dt, mode="interp"),
            savgol_filter(g, win, 3, deriv=2, delta=dt, mode="interp"))


IK_SMOOTH_S = 4.0  # the Savitzky-Golay window of gamma's rates (on the flights: feed-forward rms 0.03-0.09 rad/s
# where gamma runs, against 0.14-0.48 from plain central differences)


def replay_ik(seg, path: dict, n_boot: int = BOOT_N, h: float = 1e-3, smooth_s: float = IK_SMOOTH_S) -> dict:
    """IK-GVF on the logged states of an IK-GVF block against its logged omega_d and omega."""
    r = _rows(seg, path)
    t = r["time"].values
    e, n = r["east_m"].values, r["north_m"].values
    ve, vn = r["vel_e_mps"].values, r["vel_n_mps"].values
    V = np.hypot(ve, vn)
    ke, s = r["gvf_ke"].values, r["gvf_s"].values
    gamma_logged = r["gvf_error"].values - r["gvf_phi"].values
    gamma_dot, gamma_ddot = _rates(t, gamma_logged, smooth_s)

    def gam(tt):  # the logged reference and its rate, carried over the finite-difference step
        d = tt - t
        return gamma_logged + gamma_dot * d + 0.5 * gamma_ddot * d * d, gamma_dot + gamma_ddot * d

    def pd_at(tt, ee, nn):
        g, gd = gam(tt)
        ev = path_eval(path, ee, nn)
        return _ik_pd(path, ee, nn, ev.phi + g, gd, V, s, ke)

    pdx, pdy, alpha, un, _ = pd_at(t, e, n)
    # derivative of pd along pd itself (ideal tracking), central differences in time and space
    ux, uy = pdx / np.maximum(V, 1e-6), pdy / np.maximum(V, 1e-6)
    fx, fy = pd_at(t + h, e + h * pdx, n + h * pdy)[:2]
    bx, by = pd_at(t - h, e - h * pdx, n - h * pdy)[:2]
    dpx, dpy = (fx - bx) / (2 * h), (fy - by) / (2 * h)
    V2 = np.maximum(V * V, 1e-9)
    ff = (pdx * dpy - pdy * dpx) / V2
    fb = (ve * pdy - vn * pdx) / V2
    om, omd = r["gvf_omega_radps"].values, r["gvf_omega_d_radps"].values
    dt = float(np.median(np.diff(t)))
    kn, kn_sd = _kn_fit(om - omd, fb, dt, n_boot)
    rep = ff + kn * fb
    return {"law": "ik-gvf", "kn": kn, "kn_sd": kn_sd, "rows": int(t.size),
            "replay_rms": _rms(rep - om), "replay_median_abs": _median_abs(rep - om),
            "feed_forward_rms": _rms(ff - omd), "command_rms": _rms(om),
            "t_norm_rms": _rms(alpha - r["gvf_t_norm"].values), "n_norm_rms": _rms(un - r["gvf_n_norm"].values),
            "reference_amplitude": float(np.max(np.abs(gamma_logged))),
            "series": {"time_s": t, "logged": om, "replayed": rep, "logged_ff": omd, "replayed_ff": ff}}


def replay_block(seg, ident: dict, n_boot: int = BOOT_N) -> dict:
    if ident["law"] == "gvf":
        return replay_gvf(seg, ident["path"], n_boot)
    return replay_ik(seg, ident["path"], n_boot)

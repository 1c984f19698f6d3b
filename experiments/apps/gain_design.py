"""The guidance gain designed per airframe: ``guidance.kd: auto`` (docs/gain_design.md).

Owns the rule and its resolution before a run, as ``experiments.apps.compare.resolve_roll_tau`` resolves
``kinematic.roll_tau_s: auto``: the number that flies is in the config the run is given, so config.yaml,
the dataset's config_yaml and a sweep's run hash hold it, and summary.json reports it as ``kd_used`` (experiments/analysis/metrics.py).

The rule. Near its curve the GVF is a course loop: omega = omega_ff + kd sin(chi_d - chi), and
chi_d = chi_t - atan(ke |grad phi| d) adds the cross-track d (on the circle ke |grad phi| = 2 R ke = k_y).
The bank command is phi_c = atan(V omega / g). Linearised about wings-level flight, broken at phi_c, with
kd a pure gain in front of the whole of it:

    L(s) = kd Z(s) (V/g) [ H(s) P_chi(s) + (g/V) a exp(-s T_g) + k_y V P_chi(s) / s ]

- P_chi(s) = chi / phi_c of the airframe's identified lateral model (the design's linear model: v, p, r,
  phi and the aileron column, ``PlantCoefficients.lateral_a/_b``) with its designed roll loop closed
  (``Gains.roll_kp/ki/kd``, and the yaw damper ``roll_kr`` on the washed-out yaw rate when it is on), the
  elevon servo's lag and one control tick (first-order Pade), as ``autopilot.design.lateral_closed_loop``
  closes it; the course chi = psi + v/V, psi' = r. It holds the dutch roll the roll loop leaves (zeta
  0.15-0.25 over the family), excited by the ailerons' adverse yaw.
- H(s) = exp(-s T_lat) (1 - exp(-s T_fix)) / (s T_fix): the GPS course the guidance flies on, a fix
  T_fix = 1/gps.rate_hz apart, T_lat old when it arrives, averaged over its age; the navigator turns the
  fix's velocity by the previous guidance tick's commanded turn rate times the fix's age, of mean
  a = T_lat + T_fix / 2: the (g/V) a exp(-s T_g) term (``autopilot.navigation``). Truth navigation: H = 1, a = 0.
- Z(s) = (1 - exp(-s T_g)) / (s T_g): the GVF's task period T_g = 1/guidance.rate_hz holding the command.

At low frequency L ~ kd (s + k_y V) / s^2 (the path loop: s^2 + kd s + kd k_y V, stable for any kd);
above it the phase falls through -180 deg at w_180, near the closed-loop dutch roll, where the lightly
damped pair lifts |L|. kd_max = 1 / |L_1(j w_180)| (L_1: L at kd = 1) puts that pair on the imaginary axis.

The rule follows the dutch-roll pair of the closed course loop, the root of 1 + kd L(s) = 0 that starts at
the closed roll loop's dutch roll at kd = 0 (exact delays: L is analytic off its poles), and reads its
damping zeta_cl(kd). The 6-DOF wing leaves the paper's circle in a large-amplitude limit cycle at the
dutch-roll frequency (stall, saturated elevons) once zeta_cl falls to about ZETA_ONSET; the rule keeps a
margin in gain below that onset:

    kd_onset = the largest kd with zeta_cl(kd) >= ZETA_ONSET,   kd_auto = kd_onset / ONSET_MARGIN

Both figures come from the reference wing (wing15 flies at kd 0.8 and breaks at 0.9: zeta_cl 0.224 at 0.85;
its shipped, flight-tested kd 0.6 is 0.85 / 1.42). Where zeta_cl stays below ZETA_ONSET at every kd (the
two members with the weakest dutch roll), no course gain keeps the pair damped enough: ``resolve_kd`` then
turns the yaw damper on (``autopilot.yaw_damper_fraction`` YAW_DAMPER_FRACTION, unless the config sets the
fraction itself) and designs kd with it. Where it still cannot, kd_auto = kd_peak / ONSET_MARGIN, kd_peak
the gain of the best-damped pair (docs/gain_design.md).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from fdm.earth import G0_MPS2

AUTO = "auto"
# the closed-loop dutch roll's damping at which the 6-DOF reference wing's limit cycle sets in: wing15 on
# imav2017 flies at kd 0.8 and breaks at 0.9 (150 s on jsbsim); zeta_cl at the bracket's middle, 0.85
ZETA_ONSET = 0.224
# the shipped, flight-tested kd 0.6 on the reference wing against that onset (0.85 / 0.6), to two figures
ONSET_MARGIN = 1.42
# the yaw damper the rule turns on where no kd keeps the dutch roll above ZETA_ONSET: the design's fraction
# of the damping-optimal gain (autopilot.design.DesignTargets.yaw_damper_fraction: a gain margin of 2)
YAW_DAMPER_FRACTION = 0.5


@dataclass(frozen=True)
class CourseLoop:
    """What the course loop is built from (SI, radians): the design's lateral model and roll gains, the
    airspeed, the path loop's k_y (rad/m), the navigation's fix period and latency, the guidance period."""

    lateral_a: tuple[tuple[float, ...], ...]  # (v, p, r, phi) rows, as PlantCoefficients.lateral_a
    lateral_b: tuple[float, ...]  # its aileron column
    roll_kp: float
    roll_ki: float
    roll_kd: float
    roll_kr: float  # the yaw damper through the ailerons (0: off), on the washed-out yaw rate
    yaw_washout_s: float
    airspeed_mps: float
    k_y_per_m: float  # ke |grad phi| on the curve (circle: 2 R ke)
    fix_period_s: float  # 0: truth navigation (H = 1)
    fix_latency_s: float
    guidance_period_s: float
    servo_lag_s: float
    control_period_s: float


@dataclass(frozen=True)
class KdDesign:
    kd: float  # kd_auto, 1/s
    kd_onset: float  # the largest kd with zeta_cl >= ZETA_ONSET, 1/s (nan: none)
    kd_peak: float  # the kd of the best-damped closed-loop dutch roll, 1/s
    zeta_peak: float  # its damping
    zeta_at_kd: float  # zeta_cl at kd_auto
    kd_max: float  # the gain at which the loop goes unstable, 1/s
    w180_rps: float  # the phase crossover, rad/s
    dutch_roll_wn_rps: float  # the closed roll loop's dutch roll (kd = 0)
    dutch_roll_zeta: float
    phase_margin_deg: float  # at kd_auto
    yaw_damper: bool  # the roll loop it was designed with has the yaw damper on

    @property
    def feasible(self) -> bool:
        """Some kd keeps the closed-loop dutch roll's damping at ZETA_ONSET."""
        return math.isfinite(self.kd_onset)

    def as_dict(self) -> dict:
        return {k: float(getattr(self, k)) for k in self.__dataclass_fields__}


def inner_state_space(c: CourseLoop):
    """(A, B, C) of chi / phi_c: states v, p, r, phi, roll integral, Pade delay state, servo, psi, yaw-rate
    low-pass (the washout's); input the bank command; output chi = psi + v / V."""
    a = np.array(c.lateral_a, dtype=float)
    b = np.array(c.lateral_b, dtype=float)
    V, P, R, PHI, I, D, S, PSI, W = range(9)
    m = np.zeros((9, 9))
    bu = np.zeros(9)
    m[:4, :4] = a
    m[:4, S] = b
    # aileron command = kp (phi_c - phi) + I - kd p - kr (r - w) ; I' = ki (phi_c - phi) ; w' = (r - w) / washout
    cmd, cmd_u = np.zeros(9), c.roll_kp
    cmd[PHI], cmd[I], cmd[P] = -c.roll_kp, 1.0, -c.roll_kd
    cmd[R], cmd[W] = -c.roll_kr, c.roll_kr
    m[W, R], m[W, W] = 1.0 / c.yaw_washout_s, -1.0 / c.yaw_washout_s
    m[I, PHI], bu[I] = -c.roll_ki, c.roll_ki
    # one control tick, first-order Pade: d' = (2/T)(cmd - d), y = 2 d - cmd
    two_t = 2.0 / c.control_period_s
    m[D] += two_t * cmd
    bu[D] += two_t * cmd_u
    m[D, D] -= two_t
    y, y_u = -cmd, -cmd_u
    y[D] += 2.0
    m[S] += y / c.servo_lag_s
    bu[S] += y_u / c.servo_lag_s
    m[S, S] -= 1.0 / c.servo_lag_s
    m[PSI, R] = 1.0
    out = np.zeros(9)
    out[PSI], out[V] = 1.0, 1.0 / c.airspeed_mps
    return m, bu, out


def _hold(s, period_s: float):
    """(1 - exp(-s T)) / (s T), 1 at T = 0."""
    if period_s <= 0.0:
        return np.ones_like(s)
    return (1.0 - np.exp(-s * period_s)) / (s * period_s)


def loop_at(c: CourseLoop, s) -> np.ndarray:
    """L_1(s): the course loop's return ratio at kd = 1 (module docstring), at complex s (any shape)."""
    A, B, C = inner_state_space(c)
    s = np.atleast_1d(np.asarray(s, dtype=complex))
    eye = np.eye(A.shape[0])
    p_chi = np.array([C @ np.linalg.solve(si * eye - A, B) for si in s.ravel()]).reshape(s.shape)
    vg = c.airspeed_mps / G0_MPS2
    zoh = _hold(s, c.guidance_period_s)
    if c.fix_period_s > 0.0:
        # the fix's course, its age a uniform in [latency, latency + period], turned by the last command's
        # turn rate times the age: E[exp(-s a)] chi + (g/V) E[a] phi_c(previous guidance tick)
        h = np.exp(-s * c.fix_latency_s) * _hold(s, c.fix_period_s)
        predicted = (c.fix_latency_s + 0.5 * c.fix_period_s) * np.exp(-s * c.guidance_period_s)
    else:
        h, predicted = np.ones_like(s), 0.0
    return zoh * (vg * h * p_chi + predicted + vg * c.k_y_per_m * c.airspeed_mps * p_chi / s)


def loop_response(c: CourseLoop, w_rps) -> np.ndarray:
    """L_1(j w) at real frequencies w (rad/s)."""
    return loop_at(c, 1j * np.atleast_1d(np.asarray(w_rps, dtype=float)))


def closed_loop_pole(c: CourseLoop, kd: float, s0: complex) -> complex:
    """The root of 1 + kd L_1(s) = 0 nearest s0 (Newton on 1 / L_1(s) + kd, which is analytic there)."""
    s = complex(s0)
    for _ in range(50):
        h = 1e-7 * (1.0 + abs(s))
        f0 = 1.0 / loop_at(c, s)[0] + kd
        df = (1.0 / loop_at(c, s + h)[0] - 1.0 / loop_at(c, s - h)[0]) / (2.0 * h)
        step = f0 / df
        s -= step
        if abs(step) < 1e-11 * (1.0 + abs(s)):
            return s
    raise ArithmeticError(f"the closed-loop dutch roll at kd {kd:g} did not converge")


def _zeta(s: complex) -> float:
    return float(-s.real / abs(s))


def dutch_roll_branch(c: CourseLoop, kd_to: float, steps: int = 240) -> tuple[np.ndarray, np.ndarray]:
    """(kd, pole): the closed-loop dutch roll followed from the closed roll loop's (kd = 0) up to kd_to in
    equal steps, each Newton started from the last pole (the branch is continuous in kd)."""
    wn, zeta = dutch_roll(c)
    if not math.isfinite(wn):
        raise ValueError("the closed roll loop has no dutch-roll pair to follow")
    s = complex(-zeta * wn, wn * math.sqrt(max(0.0, 1.0 - zeta * zeta)))
    kds = np.linspace(0.0, kd_to, steps + 1)
    poles = [s]
    for kd in kds[1:]:
        s = closed_loop_pole(c, float(kd), s)
        poles.append(s)
    return kds, np.array(poles)


def design_kd(c: CourseLoop, zeta_onset: float = ZETA_ONSET, margin: float = ONSET_MARGIN) -> KdDesign:
    """kd_auto = kd_onset / margin: kd_onset the largest kd at which the closed-loop dutch roll is still damped
    at zeta_onset (module docstring); where none is, kd_peak / margin (``KdDesign.feasible`` False)."""
    from scipy.optimize import brentq, minimize_scalar

    w180, kd_max = gain_limit(c)
    kds, poles = dutch_roll_branch(c, kd_max)
    zetas = np.array([_zeta(p) for p in poles])
    i = int(np.argmax(zetas))  # the best-damped pair: refined between its neighbours on the branch
    lo, hi = kds[max(i - 1, 0)], kds[min(i + 1, len(kds) - 1)]
    start = poles[max(i - 1, 0)]
    peak = minimize_scalar(lambda k: -_zeta(closed_loop_pole(c, k, start)), bounds=(lo, hi), method="bounded",
                           options={"xatol": 1e-6})
    kd_peak, zeta_peak = float(peak.x), float(-peak.fun)
    above = np.nonzero(zetas >= zeta_onset)[0]
    if above.size and above[-1] + 1 < len(kds):
        j = int(above[-1])
        kd_onset = float(brentq(lambda k: _zeta(closed_loop_pole(c, k, poles[j])) - zeta_onset, kds[j], kds[j + 1],
                                xtol=1e-9))
        kd = kd_onset / margin
    else:
        kd_onset, kd = math.nan, kd_peak / margin
    near = int(np.argmin(np.abs(kds - kd)))
    zeta_at = _zeta(closed_loop_pole(c, kd, poles[near]))
    # phase margin at kd: the highest crossover of |kd L_1| = 1 below w_180
    w = np.geomspace(0.02, w180, 3000)
    L = loop_response(c, w)
    ph = np.unwrap(np.angle(L))
    ph -= 2.0 * math.pi * round(ph[0] / (2.0 * math.pi) + 0.5)
    m = kd * np.abs(L)
    cross = np.nonzero((m[:-1] >= 1.0) & (m[1:] < 1.0))[0]
    pm = float(math.degrees(math.pi + ph[cross[-1]])) if cross.size else float("nan")
    wn, zeta = dutch_roll(c)
    return KdDesign(kd=kd, kd_onset=kd_onset, kd_peak=kd_peak, zeta_peak=zeta_peak, zeta_at_kd=zeta_at,
                    kd_max=kd_max, w180_rps=w180, dutch_roll_wn_rps=wn, dutch_roll_zeta=zeta,
                    phase_margin_deg=pm, yaw_damper=c.roll_kr > 0.0)


def gain_limit(c: CourseLoop) -> tuple[float, float]:
    """(w_180, kd_max): the phase crossover above the path loop and kd_max = 1 / |L_1(j w_180)|, the gain
    at which the dutch-roll pair reaches the imaginary axis."""
    w = np.geomspace(0.02, 60.0, 6000)
    L = loop_response(c, w)
    ph = np.unwrap(np.angle(L))
    ph -= 2.0 * math.pi * round(ph[0] / (2.0 * math.pi) + 0.5)  # the double integrator's -180 deg at w -> 0
    top = int(np.argmax(ph))  # the path loop's phase lead peaks; the crossover is the first -180 above it
    below = np.nonzero(ph[top:] <= -math.pi)[0]
    if not below.size:
        raise ValueError("the course loop's phase never reaches -180 deg: no gain limit")
    k = top + int(below[0])
    # interpolate the crossing in log w
    f = (ph[k - 1] + math.pi) / (ph[k - 1] - ph[k])
    lw = math.log(w[k - 1]) + f * (math.log(w[k]) - math.log(w[k - 1]))
    w180 = math.exp(lw)
    return w180, 1.0 / float(abs(loop_response(c, w180)[0]))


def dutch_roll(c: CourseLoop) -> tuple[float, float]:
    """Natural frequency and damping of the least damped oscillatory pair below 8 rad/s of the closed roll
    loop (kd = 0): the dutch roll the course loop is closed around."""
    A, _, _ = inner_state_space(c)
    ev = [e for e in np.linalg.eigvals(A) if e.imag > 1e-6 and abs(e) < 8.0]
    if not ev:
        return float("nan"), 1.0
    e = min(ev, key=lambda e: -e.real / abs(e))
    return float(abs(e)), float(-e.real / abs(e))


# --- from a config ------------------------------------------------------------------------------

def _k_y(cfg) -> float:
    """ke |grad phi| on the curve (rad/m): 2 R ke on the paper's circle, 2 ellipse_ke / R on Paparazzi's
    (R: the trajectory's reference radius, a circle's own, L / 2 pi for another curve)."""
    r = cfg.trajectory.reference_radius_m
    if cfg.guidance_phi == "paparazzi":
        ke_p = cfg.guidance.ellipse_ke if cfg.guidance.ellipse_ke is not None else cfg.guidance.ke * r * r
        return 2.0 * ke_p / r
    return 2.0 * r * cfg.guidance.ke


def course_loop(cfg, airspeed_mps: float | None = None) -> CourseLoop:
    """The course loop of cfg's airframe (jsbsim.aircraft, whatever cfg.model is) at an aircraft's airspeed
    (default: the slowest of the fleet), from the design the 6-DOF vehicles fly (the design cache)."""
    from autopilot.design import DesignTargets
    from experiments.simulation.vehicles.design_cache import trimmed_design

    j = cfg.jsbsim
    v = airspeed_mps if airspeed_mps is not None else min(a.airspeed_mps for a in cfg.aircraft)
    origin = (cfg.origin.lat_deg, cfg.origin.lon_deg, cfg.origin.alt_m)
    targets = DesignTargets(**cfg.autopilot.design_targets(), control_period_s=1.0 / j.control_rate_hz)
    _, coeffs, gains = trimmed_design(j.aircraft_model, j.pack, v, origin, targets, j.aircraft_root)
    gps = cfg.sensors.navigation == "gps"
    return CourseLoop(lateral_a=coeffs.lateral_a, lateral_b=coeffs.lateral_b, roll_kp=gains.roll_kp,
                      roll_ki=gains.roll_ki, roll_kd=gains.roll_kd, roll_kr=gains.roll_kr,
                      yaw_washout_s=gains.yaw_washout_s, airspeed_mps=v, k_y_per_m=_k_y(cfg),
                      fix_period_s=1.0 / cfg.gps.rate_hz if gps else 0.0,
                      fix_latency_s=cfg.gps.latency_s if gps else 0.0,
                      guidance_period_s=1.0 / cfg.guidance.rate_hz, servo_lag_s=targets.servo_lag_s,
                      control_period_s=targets.control_period_s)


_memo: dict = {}


def _designs(cfg) -> list[KdDesign]:
    designs = []
    for v in sorted({a.airspeed_mps for a in cfg.aircraft}):
        c = course_loop(cfg, v)
        if c not in _memo:
            _memo[c] = design_kd(c)
        designs.append(_memo[c])
    return designs


def auto_kd(cfg) -> KdDesign:
    """The design for cfg's airframe and roll loop as cfg sets it, over the fleet's airspeeds: the one with
    the smallest kd_auto (memoised). ``lateral_design`` is what ``guidance.kd: auto`` flies."""
    return min(_designs(cfg), key=lambda d: d.kd)


def lateral_design(cfg, allow_damper: bool | None = None):
    """(design, cfg'): what ``guidance.kd: auto`` flies. cfg' is cfg, or, where no kd keeps the closed-loop
    dutch roll at ZETA_ONSET at some airspeed of the fleet and the damper may be turned on, cfg with
    ``autopilot.yaw_damper_fraction`` YAW_DAMPER_FRACTION; the design is ``auto_kd(cfg')``. allow_damper
    None: only when the config leaves the fraction at its default (off, not written in the config)."""
    designs = _designs(cfg)
    ap = cfg.autopilot
    if allow_damper is None:
        allow_damper = "yaw_damper_fraction" not in ap.model_fields_set
    if all(d.feasible for d in designs) or not allow_damper or ap.yaw_damper_fraction > 0.0:
        return min(designs, key=lambda d: d.kd), cfg
    damped = cfg.model_copy(update={"autopilot": ap.model_copy(update={"yaw_damper_fraction": YAW_DAMPER_FRACTION})})
    return auto_kd(damped), damped


def resolve_kd(cfg):
    """cfg with ``guidance.kd: auto`` replaced by ``lateral_design``'s gain, and the yaw damper turned on
    where it turns it on (every model: the kinematic one takes the airframe named by jsbsim.aircraft; its
    6-DOF counterpart flies the damper); cfg itself when kd is a number. Where no kd keeps the dutch roll
    damped and the config's damper setting stands, a warning says so."""
    if cfg.guidance.kd != AUTO:
        return cfg
    if cfg.guidance.field != "implicit":
        from experiments.simulation.config import ConfigError

        raise ConfigError("guidance.kd: auto is designed for the implicit field (guidance.field implicit)")
    try:
        design, cfg = lateral_design(cfg)
    except (ArithmeticError, ValueError, np.linalg.LinAlgError) as err:  # a loop the rule cannot follow
        from experiments.simulation.config import ConfigError

        raise ConfigError(f"guidance.kd: auto: no design for {cfg.jsbsim.aircraft}: {err}") from None
    if not design.feasible:
        import warnings

        warnings.warn(f"guidance.kd: auto: {cfg.jsbsim.aircraft}'s closed-loop dutch roll stays below damping "
                      f"{ZETA_ONSET} at every kd with autopilot.yaw_damper_fraction {cfg.autopilot.yaw_damper_fraction:g};"
                      f" kd {design.kd:.3g} is its best-damped gain over {ONSET_MARGIN} (docs/gain_design.md)",
                      stacklevel=2)
    return cfg.model_copy(update={"guidance": cfg.guidance.model_copy(update={"kd": design.kd})})


__all__ = ["AUTO", "ONSET_MARGIN", "YAW_DAMPER_FRACTION", "ZETA_ONSET", "CourseLoop", "KdDesign", "auto_kd",
           "closed_loop_pole", "course_loop", "design_kd", "dutch_roll", "dutch_roll_branch", "gain_limit",
           "inner_state_space", "lateral_design", "loop_at", "loop_response", "resolve_kd"]

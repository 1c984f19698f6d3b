"""guidance.kd: auto (experiments.apps.gain_design, docs/gain_design.md): the rule against its closed form,
recomputed here from the design's own coefficients with code of the test's own; the gain limit against the
closed-loop eigenvalues; the config's refusal; the resolution into config.yaml and summary.json; and (slow)
imav2017 on every member of the wing family converging on the 6-DOF wing with the designed gain."""

from __future__ import annotations

import cmath
import json
import math
from pathlib import Path

import numpy as np
import pytest
import yaml
from scipy.optimize import brentq

from experiments.apps import gain_design
from experiments.apps.cli import main
from experiments.simulation.config import ConfigError, load_config

REPO = Path(__file__).resolve().parents[1]
IMAV = REPO / "experiments" / "configs" / "imav2017.yaml"
ZAGI = REPO / "experiments" / "configs" / "imav2017_zagi.yaml"
G = 9.80665
# every member under aircraft/ that flies imav2017.yaml's gains; wing15_zagi has its own config
# (configs/imav2017_zagi.yaml: its roll loop and elevon travel differ, the Zagi-based set it flew before), and is
# flown on that one
FAMILY = ("wing15", "wing15_wl08", "wing15_wl20", "wing15_elsmall", "wing15_ellarge", "wing15_light",
          "wing15_heavy", "wing15_sm05", "wing15_sm10")


def test_family_is_every_member_but_the_zagi():
    members = {d.name for d in (REPO / "aircraft").iterdir() if (d / f"{d.name}.xml").is_file()}
    assert members == set(FAMILY) | {"wing15_zagi"}


def member(name: str, *overrides: str):
    return load_config(IMAV, [f"jsbsim.aircraft={name}", *overrides])


def design_of(cfg):
    """The trim, coefficients and gains the 6-DOF vehicles fly (the design cache), at the fleet's airspeed."""
    from autopilot.design import DesignTargets
    from experiments.simulation.vehicles.design_cache import trimmed_design

    j = cfg.jsbsim
    targets = DesignTargets(**cfg.autopilot.design_targets(), control_period_s=1.0 / j.control_rate_hz)
    v = cfg.aircraft[0].airspeed_mps
    _, c, g = trimmed_design(j.aircraft, j.pack, v, (cfg.origin.lat_deg, cfg.origin.lon_deg, cfg.origin.alt_m),
                             targets)
    return c, g, targets, v


def p_chi(c, g, targets, v, s: complex) -> complex:
    """chi / phi_c at s, solved here from the lateral model as equations (not the module's state space):
    the roll PID (integral on the error) and the yaw damper on the washed-out yaw rate, a one-tick Pade
    delay and the servo lag on the aileron, psi' = r, chi = psi + v / V."""
    a = np.array(c.lateral_a, dtype=complex)
    b = np.array(c.lateral_b, dtype=complex)
    T, tau = targets.control_period_s, targets.servo_lag_s
    delay = (1 - s * T / 2) / (1 + s * T / 2)
    servo = 1 / (1 + tau * s)
    # aileron = servo * delay * (kp (phi_c - phi) + ki (phi_c - phi) / s - kd p), with phi_c = 1
    k_e = (g.roll_kp + g.roll_ki / s) * servo * delay
    k_p = g.roll_kd * servo * delay
    k_r = g.roll_kr * servo * delay * g.yaw_washout_s * s / (1 + g.yaw_washout_s * s)
    # x = (v, p, r, phi): (s I - a) x = b * (k_e (1 - phi) - k_p p - k_r r)
    m = s * np.eye(4) - a
    m[:, 3] += b * k_e
    m[:, 1] += b * k_p
    m[:, 2] += b * k_r
    x = np.linalg.solve(m, b * k_e)
    vv, _, r, _ = x
    return r / s + vv / v


def own_loop(cfg):
    """L_1(s) (kd = 1) by docs/gain_design.md's formula, with this file's own P_chi, at complex s."""
    c, g, targets, v = design_of(cfg)
    k_y = 2.0 * cfg.trajectory.radius_m * cfg.guidance.ke
    t_fix, t_lat, t_g = 1.0 / cfg.gps.rate_hz, cfg.gps.latency_s, 1.0 / cfg.guidance.rate_hz
    age = t_lat + t_fix / 2

    def loop(s: complex) -> complex:
        h = cmath.exp(-s * t_lat) * (1 - cmath.exp(-s * t_fix)) / (s * t_fix)
        zoh = (1 - cmath.exp(-s * t_g)) / (s * t_g)
        pc = p_chi(c, g, targets, v, s)
        return zoh * (v / G * h * pc + age * cmath.exp(-s * t_g) + v / G * k_y * v * pc / s)

    return loop


def closed_form_limit(cfg) -> tuple[float, float]:
    """(kd_max, w_180) by docs/gain_design.md's formula, evaluated with this file's own P_chi."""
    loop = own_loop(cfg)
    ws = np.geomspace(0.05, 30.0, 3000)
    ph = np.unwrap([cmath.phase(loop(1j * w)) for w in ws])
    ph -= 2 * math.pi * round(ph[0] / (2 * math.pi) + 0.5)
    top = int(np.argmax(ph))
    k = top + int(np.nonzero(ph[top:] <= -math.pi)[0][0])
    # the crossing to the root: L is real and negative there, its imaginary part changes sign
    w180 = brentq(lambda w: loop(1j * w).imag, ws[k - 1], ws[k], xtol=1e-12)
    assert loop(1j * w180).real < 0.0
    return 1.0 / abs(loop(1j * w180)), w180


CASES = ([(m, ()) for m in FAMILY + ("wing15_zagi",)]
         + [("wing15_heavy", ("autopilot.yaw_damper_fraction=0.5",)),
            ("wing15_wl08", ("autopilot.yaw_damper_fraction=0.5",)),
            ("wing15", ("gps.rate_hz=10", "trajectory.radius_m=45"))])


def case(name, extra):
    if name == "wing15_zagi":
        return load_config(ZAGI, list(extra))
    return member(name, *extra)


@pytest.mark.parametrize("name, extra", CASES)
def test_gain_limit_is_its_closed_form_on_every_member(name, extra):
    cfg = case(name, extra)
    d = gain_design.auto_kd(cfg)
    kd_max, w180 = closed_form_limit(cfg)
    assert d.w180_rps == pytest.approx(w180, rel=2e-3)
    assert d.kd_max == pytest.approx(kd_max, rel=2e-3)


class OwnDutchRoll:
    """The closed-loop dutch roll found here: at a small kd, started from the eigenvalue of this file's
    state-space model (truth navigation, Pade hold) between 1 and 6 rad/s, the least damped; solved on the
    whole loop (1 / L_1(s) + kd = 0, secant iterations) and followed in kd steps of STEP from there."""

    STEP = 0.02

    def __init__(self, cfg):
        self.loop = own_loop(cfg)
        kd0 = self.STEP
        ev = [z for z in closed_loop_eigenvalues(cfg, kd0) if 1.0 < z.imag < 6.0]
        self.kds, self.poles = [kd0], [self.solve(kd0, min(ev, key=lambda z: -z.real / abs(z)))]

    def solve(self, kd: float, start: complex) -> complex:
        from scipy.optimize import newton

        s = newton(lambda s: 1.0 / self.loop(s) + kd, start, tol=1e-12, maxiter=100)
        assert abs(1.0 / self.loop(s) + kd) < 1e-9 * kd and abs(s - start) < 0.5
        return s

    def __call__(self, kd: float) -> complex:
        while self.kds[-1] < kd:  # extend the branch
            self.kds.append(self.kds[-1] + self.STEP)
            self.poles.append(self.solve(self.kds[-1], self.poles[-1]))
        i = max(0, int(np.searchsorted(self.kds, kd)) - 1)
        return self.solve(kd, self.poles[i])


def zeta(s: complex) -> float:
    return -s.real / abs(s)


@pytest.mark.parametrize("name, extra", CASES)
def test_rule_is_the_onset_of_the_closed_loop_dutch_roll_found_here(name, extra):
    """kd_auto = kd_onset / ONSET_MARGIN, kd_onset the gain at which the closed-loop dutch roll's damping
    falls to ZETA_ONSET (from above), recomputed with this file's P_chi, eigenvalues and root finder; where
    no kd reaches it, the best-damped gain over the margin."""
    from scipy.optimize import minimize_scalar

    cfg = case(name, extra)
    d = gain_design.auto_kd(cfg)
    branch = OwnDutchRoll(cfg)
    z = lambda kd: zeta(branch(kd))  # noqa: E731
    # the branch that goes unstable at kd_max is the dutch roll's (its damping 0 there)
    assert abs(z(d.kd_max)) < 2e-3
    peak = minimize_scalar(lambda kd: -z(kd), bounds=(0.02, 0.9 * d.kd_max), method="bounded",
                           options={"xatol": 1e-5})
    assert -peak.fun == pytest.approx(d.zeta_peak, abs=1e-4)
    if d.feasible:
        onset = brentq(lambda kd: z(kd) - gain_design.ZETA_ONSET, peak.x, d.kd_max, xtol=1e-9)
        assert d.kd_onset == pytest.approx(onset, rel=1e-4)
        assert d.kd == pytest.approx(onset / gain_design.ONSET_MARGIN, rel=1e-4)
        assert z(d.kd) >= gain_design.ZETA_ONSET
    else:
        assert -peak.fun < gain_design.ZETA_ONSET
        assert d.kd_peak == pytest.approx(peak.x, rel=2e-2)  # a flat maximum: its place to 2 %
        assert d.kd == pytest.approx(d.kd_peak / gain_design.ONSET_MARGIN, rel=1e-12)


def test_rule_gives_the_shipped_gain_on_the_reference_wing_and_the_damper_where_the_dutch_roll_is_weak():
    designs = {m: gain_design.lateral_design(member(m)) for m in FAMILY}
    kd = {m: d.kd for m, (d, _) in designs.items()}
    # the margin is the shipped gain's on wing15 (0.6) to two figures
    assert kd["wing15"] == pytest.approx(0.6, abs=0.01)
    # the two members whose closed roll loop leaves the least damped dutch roll are the two on which no kd
    # keeps it at the onset's damping, and the two the rule gives the yaw damper
    zeta0 = {m: gain_design.auto_kd(member(m)).dutch_roll_zeta for m in FAMILY}
    weak = {m for m in FAMILY if not gain_design.auto_kd(member(m)).feasible}
    assert weak == {"wing15_wl08", "wing15_heavy"} == set(sorted(zeta0, key=zeta0.get)[:2])
    for m, (d, cfg) in designs.items():
        assert cfg.autopilot.yaw_damper_fraction == (gain_design.YAW_DAMPER_FRACTION if m in weak else 0.0), m
        assert d.feasible and d.yaw_damper == (m in weak), m
    # with it, both get a gain at which the path loop converges in the paper's time (0.4 and up: 42 s or less)
    assert min(kd["wing15_wl08"], kd["wing15_heavy"]) > 0.45
    assert kd["wing15_wl20"] > kd["wing15"]  # the large winglets: the best damped dutch roll


def test_the_configs_own_damper_setting_stands_and_a_warning_says_no_kd_keeps_the_dutch_roll_damped():
    cfg = member("wing15_heavy", "autopilot.yaw_damper_fraction=0.0")
    with pytest.warns(UserWarning, match="guidance.kd: auto: wing15_heavy's closed-loop dutch roll stays below"):
        out = gain_design.resolve_kd(member("wing15_heavy", "autopilot.yaw_damper_fraction=0.0", "guidance.kd=auto"))
    d = gain_design.auto_kd(cfg)
    assert out.autopilot.yaw_damper_fraction == 0.0 and out.guidance.kd == d.kd
    assert not d.feasible and d.kd == pytest.approx(d.kd_peak / gain_design.ONSET_MARGIN)
    # a fraction the config sets is flown as it is, and the design is made with it
    cfg = member("wing15_heavy", "autopilot.yaw_damper_fraction=0.3", "guidance.kd=auto")
    out = gain_design.resolve_kd(cfg)
    assert out.autopilot.yaw_damper_fraction == 0.3
    assert out.guidance.kd == gain_design.auto_kd(member("wing15_heavy", "autopilot.yaw_damper_fraction=0.3")).kd


def closed_loop_eigenvalues(cfg, kd: float) -> np.ndarray:
    """Eigenvalues of the course loop closed at kd on the truth-navigation GVF: the lateral model, the roll
    PID, one tick (Pade) and the servo lag, psi, the cross-track d, the guidance hold as a first-order Pade of
    half its period. Built here, state by state."""
    c, g, targets, v = design_of(cfg)
    k_y = 2.0 * cfg.trajectory.radius_m * cfg.guidance.ke
    T, tau, hg = targets.control_period_s, targets.servo_lag_s, 0.5 / cfg.guidance.rate_hz
    # x = v p r phi | I (roll integral) | q (tick Pade) | sv (servo) | psi | d | zg (guidance Pade)
    n = 10
    A = np.zeros((n, n))
    A[:4, :4] = c.lateral_a
    A[:4, 6] = c.lateral_b
    # phi_c = 2 zg - y, y = -(V/g) kd (psi + v/V + k_y d); zg' = (2/hg)(y - zg)   (Pade of exp(-s hg))
    y = np.zeros(n)
    y[7], y[0], y[8] = 1.0, 1.0 / v, k_y
    y *= -(v / G) * kd
    phi_c = -y.copy()
    phi_c[9] += 2.0
    A[9] = (2.0 / hg) * y
    A[9, 9] -= 2.0 / hg
    e = phi_c.copy()
    e[3] -= 1.0  # bank error
    A[4] = g.roll_ki * e
    cmd = g.roll_kp * e
    cmd[4] += 1.0
    cmd[1] -= g.roll_kd
    A[5] = (2.0 / T) * cmd
    A[5, 5] -= 2.0 / T
    out = -cmd.copy()
    out[5] += 2.0
    A[6] = out / tau
    A[6, 6] -= 1.0 / tau
    A[7, 2] = 1.0  # psi' = r
    A[8, 0], A[8, 7] = 1.0, v  # d' = V (psi + v / V)
    return np.linalg.eigvals(A)


@pytest.mark.parametrize("name", ("wing15", "wing15_wl08", "wing15_heavy"))
def test_gain_limit_is_where_the_closed_loop_goes_unstable(name):
    cfg = member(name, "sensors.navigation=truth")
    d = gain_design.auto_kd(cfg)

    def unstable(kd):
        return max(closed_loop_eigenvalues(cfg, kd).real) > 0.0

    assert not unstable(0.97 * d.kd_max) and unstable(1.03 * d.kd_max)
    kd_crit = brentq(lambda kd: max(closed_loop_eigenvalues(cfg, kd).real), 0.5 * d.kd_max, 2.0 * d.kd_max)
    assert d.kd_max == pytest.approx(kd_crit, rel=0.01)
    # the pair that crosses is the dutch roll's, near w_180
    ev = closed_loop_eigenvalues(cfg, kd_crit)
    crossing = max(ev, key=lambda z: z.real)
    assert abs(crossing.imag) == pytest.approx(d.w180_rps, rel=0.02)
    assert not unstable(d.kd)


@pytest.mark.parametrize("value", ["-0.5", "0", "fast", "true", ".nan", "[0.6]"])
def test_config_refuses_anything_but_a_positive_gain_or_auto(value):
    with pytest.raises(ConfigError) as err:
        load_config(IMAV, [f"guidance.kd={value}"])
    msg = str(err.value)
    assert msg.startswith("guidance.kd: expected a gain > 0 (1/s) or auto") and "\n" not in msg


def test_cli_exits_2_with_one_line_naming_guidance_kd(tmp_path, capsys):
    out = tmp_path / "run"
    assert main(["run", str(IMAV), "--out", str(out), "--set", "guidance.kd=-1", "--quiet"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "guidance.kd" in err[0]
    assert not out.exists()


def test_auto_is_refused_on_the_parametric_field(tmp_path, capsys):
    cfg = REPO / "experiments" / "configs" / "figure8.yaml"
    assert main(["run", str(cfg), "--out", str(tmp_path / "r"), "--set", "guidance.kd=auto", "--quiet"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "guidance.kd: auto" in err[0]


def test_numbers_are_left_alone():
    cfg = member("wing15_wl08", "guidance.kd=0.45")
    assert gain_design.resolve_kd(cfg) is cfg


def test_kinematic_run_flies_the_airframes_gain_and_records_it(tmp_path):
    """The kinematic model flying kd auto takes jsbsim.aircraft's gain; config.yaml and summary.json hold it."""
    out = tmp_path / "run"
    assert main(["run", str(IMAV), "--out", str(out), "--quiet", "--no-plots", "--set", "guidance.kd=auto",
                 "--set", "jsbsim.aircraft=wing15_heavy", "--set", "duration_s=25"]) == 0
    design, flown = gain_design.lateral_design(member("wing15_heavy"))
    want = design.kd
    written = yaml.safe_load((out / "config.yaml").read_text())
    assert written["guidance"]["kd"] == want
    # the design's yaw damper is in the config too (the kinematic model has no autopilot; its 6-DOF twin flies it)
    assert written["autopilot"]["yaw_damper_fraction"] == flown.autopilot.yaw_damper_fraction == 0.5
    s = json.loads((out / "summary.json").read_text())
    assert s["kd_used"] == want and s["model"] == "kinematic"
    assert want != gain_design.auto_kd(member("wing15")).kd


def test_sweep_resolves_auto_per_airframe(tmp_path):
    from experiments.apps.sweep import load_sweep

    spec = tmp_path / "s.yaml"
    spec.write_text(yaml.safe_dump({"base": str(IMAV), "mode": "grid",
                                    "parameters": {"jsbsim.aircraft": ["wing15", "wing15_wl08"],
                                                   "guidance.kd": ["auto"]}}))
    sw = load_sweep(spec)
    got = {}
    for r in sw.runs:
        c = yaml.safe_load(r.config_yaml)
        got[c["jsbsim"]["aircraft"]] = (c["guidance"]["kd"], c["autopilot"]["yaw_damper_fraction"])
    want = {}
    for m in ("wing15", "wing15_wl08"):
        d, flown = gain_design.lateral_design(member(m))
        want[m] = (d.kd, flown.autopilot.yaw_damper_fraction)
    assert got == want and got["wing15_wl08"][1] == 0.5 and got["wing15"][1] == 0.0


# --- the target: every member converges on the 6-DOF wing with the designed gain -------------------

SLOW_DURATION_S = 90.0  # engage at 20 s (the config's): 70 s after it, 25 s beyond the 45 s target
TARGET_S = 45.0
# measured (150 s, seeds 1-11 and 2017; docs/gain_design.md): wl08 and heavy, with the damper the rule gives
# them, converge in 37-41 s; the others in 27.5-38.3 s


@pytest.mark.slow
@pytest.mark.parametrize("name", [*FAMILY, "wing15_zagi"])
def test_imav2017_with_kd_auto_converges_within_45_s_on_jsbsim(tmp_path, name):
    """Every member under aircraft/: the family on imav2017.yaml, the Zagi-based set on its own gains'
    config (imav2017_zagi.yaml: roll loop 10 rad/s, the full elevon travel), each with kd auto."""
    out = tmp_path / name
    config = ZAGI if name == "wing15_zagi" else IMAV
    code = main(["run", str(config), "--out", str(out), "--quiet", "--no-plots", "--set", "model=jsbsim",
                 "--set", f"jsbsim.aircraft={name}", "--set", "guidance.kd=auto",
                 "--set", f"duration_s={SLOW_DURATION_S}"])
    s = json.loads((out / "summary.json").read_text())
    design, flown = gain_design.lateral_design(load_config(config, [f"jsbsim.aircraft={name}"]))
    written = yaml.safe_load((out / "config.yaml").read_text())
    assert s["kd_used"] == design.kd == written["guidance"]["kd"]
    assert written["autopilot"]["yaw_damper_fraction"] == flown.autopilot.yaw_damper_fraction
    assert code == 0 and s["status"] == "ok" and s["model"] == "jsbsim"
    assert s["convergence_time_s"] is not None and s["convergence_time_s"] <= TARGET_S, (s["convergence_time_s"],
                                                                                           s["convergence_note"])


def test_the_aircraft_report_gives_the_design_of_the_airframe(tmp_path):
    """aircraft-report's guidance_design is the rule's on imav2017 (with the damper it turns on for the heavy
    wing), for a shipped airframe and for a user's folder anywhere (a copy of wing15: wing15's design)."""
    from experiments.apps.aircraft_report import guidance_design, guidance_line

    from .test_own_aircraft import _own_aircraft

    g = guidance_design("wing15_heavy")
    d, flown = gain_design.lateral_design(member("wing15_heavy"))
    assert g["kd"] == d.kd and g["yaw_damper_fraction"] == flown.autopilot.yaw_damper_fraction == 0.5
    assert g["zeta_peak_without_damper"] < gain_design.ZETA_ONSET <= g["zeta_at_kd"]
    assert f"kd {d.kd:.3f} 1/s, yaw damper 0.5" in guidance_line(g)
    plane = _own_aircraft(tmp_path)
    mine = guidance_design(plane.name, plane.parent)
    assert "error" not in mine and mine["yaw_damper_fraction"] == 0.0
    assert mine["kd"] == pytest.approx(gain_design.auto_kd(member("wing15")).kd, rel=1e-9)


def test_a_design_that_cannot_be_made_is_one_config_line(tmp_path, capsys, monkeypatch):
    """A course loop the rule cannot follow (here: the root never converging) is a config error naming
    guidance.kd and the aircraft, exit 2, not a traceback."""
    def lost(c, kd, s0):
        raise ArithmeticError(f"the closed-loop dutch roll at kd {kd:g} did not converge")

    monkeypatch.setattr(gain_design, "closed_loop_pole", lost)
    monkeypatch.setattr(gain_design, "_memo", {})
    out = tmp_path / "run"
    assert main(["run", str(IMAV), "--out", str(out), "--set", "guidance.kd=auto", "--set",
                 "jsbsim.aircraft=wing15_sm05", "--quiet"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("config error: guidance.kd: auto: no design for wing15_sm05: the"
                                                " closed-loop dutch roll at kd") and err[0].endswith("did not converge")
    assert not out.exists()

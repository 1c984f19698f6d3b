"""Autopilot building blocks (pure) and the closed loop on the JSBSim wing (slow)."""

import math

import numpy as np
import pytest
import yaml

from autopilot.design import DesignTargets, PlantCoefficients, closed_loop_poles, design_gains
from autopilot.loops import PI, mix_elevons

from .conftest import CONFIGS

# coefficients of the form the wing's linear model gives (11 m/s trim); only their role matters here
COEFFS = PlantCoefficients(11.0, 9.4, 31.5, 2.4, 94.7, 23.8, 0.47, 10.5, 0.083, 0.50, 0.46, 0.083)


def test_design_places_the_stated_poles():
    t = DesignTargets()
    g = design_gains(COEFFS, t)
    poles = closed_loop_poles(COEFFS, g)
    assert abs(poles["roll"][0]) == pytest.approx(t.roll_wn, rel=1e-9)
    assert -poles["roll"][0].real / abs(poles["roll"][0]) == pytest.approx(t.roll_zeta, rel=1e-9)
    assert abs(poles["pitch"][0]) == pytest.approx(t.pitch_wn, rel=1e-9)
    assert -poles["pitch"][0].real / abs(poles["pitch"][0]) == pytest.approx(t.pitch_zeta, rel=1e-9)
    assert abs(poles["speed"][0]) == pytest.approx(t.speed_wn, rel=1e-6)
    with pytest.raises(ValueError):
        design_gains(COEFFS, DesignTargets(pitch_wn=5.0))  # below the airframe's own stiffness


def test_pi_anti_windup_stops_integrating_in_saturation():
    pi = PI(kp=1.0, ki=10.0, lo=-1.0, hi=1.0)
    for _ in range(1000):
        assert pi.update(5.0, 0.01) == 1.0
    assert pi.i < 1.0  # did not wind up while saturated
    # and leaves saturation as soon as the error changes sign
    assert pi.update(-0.5, 0.01) < 1.0


def test_pitch_loop_does_not_wind_up_while_the_mix_gives_its_travel_to_the_aileron():
    from autopilot.loops import Autopilot

    g = design_gains(COEFFS)
    ap = Autopilot(g, max_bank_rad=math.radians(40.0))
    # a large bank error saturates the aileron (room 0 for the elevator) while the nose is 10 deg low
    for _ in range(120):
        elevator, aileron, _ = ap.update(1 / 60, math.radians(40.0), 100.0, 11.0, 0.0, g.pitch_trim_rad - 0.17,
                                         0.0, 0.0, 0.0, 100.0, 11.0)
        left, right = mix_elevons(elevator, aileron)
        assert aileron == 1.0 and elevator == 0.0 and (left, right) == (-1.0, 1.0)
    assert ap.pitch.pi.i <= 1e-12  # nothing integrated for the travel the mix took away
    # the default design is capped (0.35) and never passes its cap, however large the pitch error; a
    # design with the stop (wing15_zagi: 1.0) reaches it
    assert DesignTargets().max_elevator == 0.35 and g.max_elevator == 0.35
    for cap in (0.35, 1.0):
        g = design_gains(COEFFS, DesignTargets(max_elevator=cap))
        ap = Autopilot(g, max_bank_rad=math.radians(40.0))
        for _ in range(300):
            elevator, aileron, _ = ap.update(1 / 60, 0.0, 150.0, 11.0, 0.0, -0.5, 0.0, 0.0, 0.0, 100.0, 11.0)
            assert elevator <= cap + 1e-12
        assert elevator == pytest.approx(cap) and g.max_elevator == cap


def test_elevon_mixing_keeps_roll_authority():
    assert mix_elevons(0.2, 0.1) == pytest.approx((0.1, 0.3))
    left, right = mix_elevons(0.9, 0.4)  # would need 1.3 on the right: the elevator gives way
    assert right == pytest.approx(1.0) and right - left == pytest.approx(0.8)
    left, right = mix_elevons(-0.2, -1.5)
    assert (left, right) == pytest.approx((1.0, -1.0))


# --- closed loop on the JSBSim wing ----------------------------------------------------------

def _vehicles(vertical="tecs", **changes):
    from experiments.simulation.config import parse_config
    from experiments.simulation.vehicles import SixDofVehicles

    d = yaml.safe_load((CONFIGS / "imav2017.yaml").read_text())
    d["model"] = "jsbsim"
    d["autopilot"] = {"vertical": vertical}
    d.update(changes)
    return SixDofVehicles(parse_config(d))


def _respond(bank_deg=0.0, dalt_m=0.0, speed=11.0, seconds=10.0, vertical="tecs"):
    v = _vehicles(vertical)
    alt0 = np.array([a.alt_m for a in v.cfg.aircraft])
    rows = []
    for k in range(int(60 * (seconds + 1))):
        on = k >= 60
        v.step(np.full(3, math.radians(bank_deg) if on else 0.0), alt0 + (dalt_m if on else 0.0),
               np.full(3, speed if on else 11.0))
        s = v.wings[0].state()
        rows.append(((k + 1) / 60 - 1.0, math.degrees(s.roll_rad), s.up_m - alt0[0], s.airspeed_mps))
    return np.array(rows)


def _settling_time(t, x, target, band):
    bad = np.flatnonzero(np.abs(x - target) > band)
    return t[bad[-1] + 1] if bad.size else 0.0


@pytest.mark.slow
def test_bank_step_settles_within_2_s_to_2_deg():
    r = _respond(bank_deg=30.0, seconds=8.0)
    assert _settling_time(r[:, 0], r[:, 1], 30.0, 2.0) <= 2.0


VERTICAL = ["tecs", "classic"]


@pytest.mark.slow
@pytest.mark.parametrize("vertical", VERTICAL)
def test_altitude_step_of_10_m_within_10_s(vertical):
    r = _respond(dalt_m=10.0, seconds=20.0, vertical=vertical)
    assert _settling_time(r[:, 0], r[:, 2], 10.0, 1.0) <= 10.0
    assert r[:, 2].max() < 12.0  # no large overshoot
    assert np.max(np.abs(r[r[:, 0] > 0, 1])) < 3.0  # wings stay level


@pytest.mark.slow
@pytest.mark.parametrize("vertical", VERTICAL)
def test_airspeed_step_11_to_13(vertical):
    r = _respond(speed=13.0, seconds=20.0, vertical=vertical)
    assert _settling_time(r[:, 0], r[:, 3], 13.0, 0.5) <= 5.0
    assert np.max(np.abs(r[:, 2])) < 1.0  # holds its altitude meanwhile


@pytest.mark.slow
def test_circle_tracking_in_6dof_without_wind():
    from experiments.simulation.runner import simulate
    from experiments.simulation.config import parse_config

    d = yaml.safe_load((CONFIGS / "imav2017.yaml").read_text())
    d.update(model="jsbsim", duration_s=90.0)
    d["formation"]["enabled"] = False
    ds = simulate(parse_config(d)).dataset
    t = ds.time.values
    r = np.hypot(ds.east_m.values, ds.north_m.values)[t > 30.0]
    rms = float(np.sqrt(np.mean((r - 30.0) ** 2)))
    assert rms <= 1.5


@pytest.mark.slow
@pytest.mark.parametrize("vertical", VERTICAL)
def test_imav2017_in_6dof_holds_altitude_and_airspeed_and_converges(tmp_path, vertical):
    import json

    from experiments.apps.cli import main

    out = tmp_path / "run"
    assert main(["run", str(CONFIGS / "imav2017.yaml"), "--set", "model=jsbsim", "--set", f"autopilot.vertical={vertical}",
                 "--out", str(out), "--quiet"]) == 0
    s = json.loads((out / "summary.json").read_text())
    assert s["status"] == "ok" and s["model"] == "jsbsim"
    assert s["convergence_time_s"] is not None and s["convergence_time_s"] <= 75.0
    assert s["max_altitude_error_m"] <= 3.0
    assert s["max_airspeed_error_mps"] <= 1.0
    assert s["final_phase_error_max_rad"] <= 0.05
    assert not s["left_area"]
    # energy per aircraft: measured on issue 18's corrected wing, seed 2017 x the three aircraft and the
    # family study's seeds 1 / 2 (fleet means): TECS 1.101-1.104 Wh (mean 1.103), classic 1.115-1.119 Wh
    # (mean 1.117): about 26.5 W for 150 s (before issue 18: 1.131 and 1.146). Bound: the mean +-0.015 Wh
    # (as before; 1.4 % of the energy), each vertical its own
    lo, hi = ENERGY_WH_BOUNDS[vertical]
    assert all(lo < e < hi for e in s["energy_used_wh"].values()), s["energy_used_wh"]
    assert (out / "plots" / "sixdof.png").stat().st_size > 0


ENERGY_WH_BOUNDS = {"tecs": (1.103 - 0.015, 1.103 + 0.015), "classic": (1.117 - 0.015, 1.117 + 0.015)}


def test_autopilot_config_defaults_are_the_design_defaults():
    from dataclasses import fields

    from experiments.simulation.config import AutopilotConfig

    cfg = AutopilotConfig()
    t = DesignTargets()
    for f in fields(DesignTargets):
        if hasattr(cfg, f.name):
            assert getattr(cfg, f.name) == getattr(t, f.name), f.name


@pytest.mark.slow
def test_roll_lag_of_the_zagi_wing_is_its_designed_bandwidth():
    """On wing15_zagi (stiff in yaw, Cn_beta 0.026) the fitted first-order lag is close to 2 zeta / wn
    of the designed roll loop (0.16 s at 10 rad/s). The default wing's sideslip makes that no truth:
    its lag is held to the closed-loop linear model (tests/test_wing_aero.py)."""
    from experiments.simulation.config import load_config
    from experiments.apps.matching import fit_roll_lag

    cfg = load_config(CONFIGS / "imav2017_zagi.yaml")
    tau = fit_roll_lag(cfg)
    t = DesignTargets(**cfg.autopilot.design_targets())
    # measured over seeds 2017 / 1 / 2 / 3: tau / (2 zeta / wn) = 1.105 / 1.110 / 1.120 / 1.162 (mean 1.124,
    # std 0.025): the servo lag, the tick and the sideslip add ~12 % to the reduced design's lag. Bound:
    # mean + 3 std = 1.2, i.e. within 20 % (was 25 %); the fast tests/test_sixdof_smoke.py holds the loop
    # to the design itself
    assert tau == pytest.approx(2 * t.roll_zeta / t.roll_wn, rel=0.20)


# Tolerances of the 6-DOF against the kinematic baseline (no wind): convergence time within 6 % (was the
# issue's 25 % bar; re-measured on this release over seeds 2017 / 1 / 2, 6-DOF over kinematic: imav2017
# 1.020 / 1.014 / 1.029, imav2017_spread 1.014 / 0.755 / 1.005. The 0.755 is one threshold crossing: on
# seed 1 the kinematic run's worst edge re-crosses the 0.05 rad tolerance at 31.0 s against 23.4 s; this
# test flies the config's seed, 2017, where the ratios are 1.020 and 1.014. 6 % is twice the largest
# deviation of the other draws, 0.029); phase-error histories after engage within 0.1 rad everywhere and 0.03 rad RMS. Measured
# here (TECS): 28.7 s against 28.7 s and 22.9 s against 22.7 s; 0.024-0.029 rad max and 0.005 rad RMS
# (the two models share the seed, so the GPS noise and the radio draws; what differs is the airframe:
# bank dynamics beyond a first-order lag, altitude and airspeed excursions of 0.5 m and 0.5 m/s). The
# classic altitude/airspeed loops turn 0.3 m of baro noise into pitch and airspeed jitter, the phases
# jitter near the 0.05 rad tolerance and the convergence time then moves with the noise draw (28-35 s).
@pytest.mark.slow
@pytest.mark.parametrize("name", ["imav2017", "imav2017_spread"])
def test_6dof_matches_the_kinematic_baseline_with_matched_roll_lag(name):
    from experiments.simulation.config import load_config
    from experiments.apps.matching import fit_roll_lag
    from experiments.analysis.metrics import summarize
    from experiments.simulation.runner import simulate

    cfg = load_config(CONFIGS / f"{name}.yaml")
    tau = fit_roll_lag(cfg)
    kin = simulate(cfg.model_copy(update={"kinematic": cfg.kinematic.model_copy(update={"roll_tau_s": tau})})).dataset
    six = simulate(cfg.model_copy(update={"model": "jsbsim"})).dataset
    f = cfg.formation
    sk = summarize(kin, f.max_radius_change_m, f.gain_m_per_rad)
    sj = summarize(six, f.max_radius_change_m, f.gain_m_per_rad)
    assert sk["status"] == sj["status"] == "ok"
    assert sj["convergence_time_s"] == pytest.approx(sk["convergence_time_s"], rel=0.06)
    after = kin.time.values >= f.engage_s
    diff = np.abs(kin.edge_error_rad.values - six.edge_error_rad.values)[after]
    assert diff.max() < 0.1
    assert np.sqrt(np.mean(diff**2)) < 0.03


@pytest.mark.parametrize("correlation", ["independent", "identical"])
def test_jsbsim_turbulence_seeds_are_shared_only_when_asked(correlation):
    v = _vehicles(wind={"speed_mps": 3.0, "from_deg": 270.0,
                        "turbulence": {"severity": "light", "source": "jsbsim", "correlation": correlation}})
    seeds = {w.seed for w in v.wings}
    assert len(seeds) == (1 if correlation == "identical" else 3)


def _log_decrement_zeta(x, skip=20):
    """Damping ratio from successive peaks of |x - x_end| one period apart (half-period peaks)."""
    d = x - x[-1]
    a = np.abs(d)
    peaks = [a[i] for i in range(skip, len(a) - 1) if a[i] > a[i - 1] and a[i] >= a[i + 1] and a[i] > 1e-5]
    dl = math.log(peaks[0] / peaks[2])
    return dl / math.sqrt(4 * math.pi**2 + dl**2)


@pytest.mark.slow
def test_yaw_damper_damps_the_dutch_roll_as_its_linear_design_says():
    """The yaw damper (aileron -= kr washout(r)) is half the gain of best dutch-roll damping on the lateral
    model with the roll loop, servo lag and tick (autopilot.design.lateral_closed_loop). Truth: the
    sideslip after a 10 deg bank step, flown on the full 8-state linear model with the loops as the
    autopilot runs them (closed_loop_bank_step: discrete ticks, servo lag and rate limit, mixer); its
    logarithmic decrement gives the damping the design predicts (20 %), with and without the damper."""
    from dataclasses import replace

    from autopilot.design import (closed_loop_bank_step, coefficients_from_linear_model, dutch_roll_damping,
                                  lateral_closed_loop, yaw_damper_optimum)
    from fdm.jsbsim_wing import JSBSimWing, WingInit, WingParams
    from fdm.linmodel import control_matrix, state_matrix
    from fdm.trim import trim_level

    t = DesignTargets(yaw_damper_fraction=0.5)  # as configs/imav2017_racetrack.yaml flies it
    wing = JSBSimWing(WingParams(), WingInit(), seed=1)
    tp = trim_level(wing, 11.0)
    A, B = state_matrix(wing, tp), control_matrix(wing, tp)
    c = coefficients_from_linear_model(A, B, 11.0, tp.pitch_rad, tp.elevator, tp.throttle, tp.alpha_rad)
    g = design_gains(c, t)
    kr_opt, z_opt, z0 = yaw_damper_optimum(c, g.roll_kp, g.roll_kd, t)
    # an interior optimum that damps better than no damper; how much better depends on the wing's guessed
    # winglets (0.210 -> 0.314 on the derived wing; whether the damper is needed over the family: README,
    # "The wing's unknowns")
    assert 0.0 < kr_opt < 3.0 and z_opt > z0
    assert g.roll_kr == pytest.approx(t.yaw_damper_fraction * kr_opt)
    zetas = {}
    for kr in (0.0, g.roll_kr):  # without, and as flown (half the optimum)
        x = closed_loop_bank_step(A, B, replace(g, roll_kr=kr), math.radians(10.0), 1 / 60, 600, states=True)
        flown = _log_decrement_zeta(x[:, 1])  # v: the sideslip
        designed = dutch_roll_damping(lateral_closed_loop(c, g.roll_kp, g.roll_kd, kr, t))
        assert flown == pytest.approx(designed, rel=0.2)
        zetas[kr] = flown
    assert zetas[g.roll_kr] > 1.4 * zetas[0.0]  # the half-optimum damper as flown: worth having

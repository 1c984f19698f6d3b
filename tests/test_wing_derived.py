"""The second aircraft, aircraft/wing15_derived: the wing15 airframe with the aerodynamics derived from
its geometry (aircraft/derive_wing15.py -> aero.xml, AeroSandbox). It loads with the default's power
system and engine, its moments are about the CG they were derived for, and JSBSim flies its tables."""

import math
import re
import warnings
import xml.etree.ElementTree as ET

import pytest

from fdm.jsbsim_wing import DEFAULT_AIRCRAFT_DIR, JSBSimWing, WingInit, WingParams

from .aero_tables import aero_tables
from .test_wing_model import _build_up

MODEL = "wing15_derived"
XML = DEFAULT_AIRCRAFT_DIR / MODEL / f"{MODEL}.xml"
PACK_X_M = -0.0501  # 3S1P pack (aircraft/README.md): placed so that the CG lands on the derived design CG


def _design_cg_x_m() -> float:
    """The CG the aerodynamics were derived about, as aero.xml states it (its moment reference)."""
    text = (DEFAULT_AIRCRAFT_DIR / MODEL / "aero.xml").read_text()
    return float(re.search(r"CG at x ([0-9.]+) m", text).group(1))


def test_loads_quietly_with_the_default_power_system(capfd):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        w = JSBSimWing(WingParams(model=MODEL), WingInit(), seed=1)
        w.set_controls(0.0, 0.0, 0.5)
        w.step(240)
    out, err = capfd.readouterr()
    assert out == "" and err == ""
    # the power <system> shared with wing15 (aircraft/wing15/Systems/power.xml) runs: the pack drains
    s = w.state()
    assert s.energy_drawn_j > 1.0 and s.soc < 1.0
    root = ET.parse(XML).getroot()
    assert root.find("system").get("file") == "../wing15/Systems/power"
    assert root.find("propulsion/engine").get("file") == ET.parse(
        DEFAULT_AIRCRAFT_DIR / "wing15" / "wing15.xml").getroot().find("propulsion/engine").get("file")


def test_cg_and_moment_reference_are_the_derivation_cg():
    # aero.xml's moments are about the CG it was derived for: JSBSim's CG, AERORP and the 3S2P
    # string's point mass must all sit there, or every moment table is off by an arm.
    root = ET.parse(XML).getroot()
    x = _design_cg_x_m()
    assert float(root.find("metrics/location[@name='AERORP']/x").text) == pytest.approx(x, abs=1e-6)
    assert float(root.find("mass_balance/location[@name='CG']/x").text) == pytest.approx(x, abs=1e-6)
    assert float(root.find("mass_balance/pointmass/location/x").text) == pytest.approx(x, abs=1e-6)
    assert root.find("aerodynamics").get("file") == "aero" and len(root.find("aerodynamics")) == 0


def test_inertia_is_the_component_build_up_with_the_pack_moved():
    m, x_cg, ixx, iyy, izz = _build_up(PACK_X_M)
    w = JSBSimWing(WingParams(model=MODEL), WingInit(), seed=0)
    mp = w.mass_properties()
    assert mp["mass_kg"] == pytest.approx(m, abs=1e-4)
    assert x_cg == pytest.approx(_design_cg_x_m(), abs=5e-4)  # the pack position balances it on the design CG
    assert (mp["ixx"], mp["iyy"], mp["izz"]) == pytest.approx((ixx, iyy, izz), rel=0.01)


def test_jsbsim_lift_and_drag_are_the_included_tables():
    # JSBSim's wind-axis forces at a frozen state (elevons neutral, no rates) are q S CL and q S CD
    # of the included tables, read independently with ElementTree.
    w = JSBSimWing(WingParams(model=MODEL), WingInit(), seed=0)
    w.set_controls(0.0, 0.0, 0.0)
    t = aero_tables(MODEL)
    for alpha_deg, v in ((3.0, 11.0), (7.0, 9.5), (14.0, 12.0)):
        w.set_flight_condition(v, math.radians(alpha_deg), 0.0, 0.0, math.radians(alpha_deg), 0.0, 0.0, 0.0,
                               settle_steps=5)
        drag, lift = w.aero_drag_lift_n()
        qs = 0.5 * w.air_density() * v * v * 0.33
        assert lift == pytest.approx(qs * t.lift(alpha_deg, v), rel=2e-3)
        assert drag == pytest.approx(qs * t.drag(alpha_deg, v), rel=2e-3)


# --- the aircraft report on the derived wing: issue 10's item 5 figures ---

@pytest.fixture(scope="module")
def report(tmp_path_factory):
    import json

    from experiments.aircraft_report import write_aircraft_report

    out = tmp_path_factory.mktemp("aircraft_report_derived")
    rep = write_aircraft_report(out, model=MODEL, quiet=True)
    assert json.loads((out / "aircraft_report.json").read_text())["static_margin"] == rep["static_margin"]
    return rep


@pytest.mark.slow
def test_elevon_trim_and_roll_reserve(report):
    # Issue 10: cruise trims within 5 deg of neutral; at 9 m/s the up-going elevon keeps at least
    # 10 deg of its 25 deg throw for roll (elevator_deg is trailing edge up).
    rows = {round(r["airspeed_mps"]): r for r in report["trim"]}
    assert abs(rows[11]["elevator_deg"]) <= 5.0
    assert 25.0 - abs(rows[9]["elevator_deg"]) >= 10.0
    # faster needs less trailing-edge-up elevon (positive static margin)
    assert rows[9]["elevator_deg"] > rows[11]["elevator_deg"] > rows[13]["elevator_deg"] > rows[15]["elevator_deg"]


@pytest.mark.slow
def test_stall_is_the_lift_limit(report):
    assert report["stall_limit"] == "lift"
    assert report["stall_elevator_deg"] < 25.0 - 10.0  # elevon still free for roll at the stall
    # level flight at the stall: the weight is carried by CL at that speed (thrust's share aside)
    m = report["mass_properties_3s1p"]
    rho = report["conditions"]["air_density_kg_m3"]
    cl_weight = m["mass_kg"] * 9.80665 / (0.5 * rho * report["stall_speed_mps"] ** 2 * m["wing_area_m2"])
    assert report["stall_cl"] == pytest.approx(cl_weight, rel=0.05)


@pytest.mark.slow
def test_static_margin_is_what_the_aero_tables_give(report):
    # -dCm/dalpha over dCL/dalpha read off aero.xml at the cruise alpha (linear range, 11 m/s
    # column), with the elevon terms at the trimmed deflection: the report measures the same margin
    # on the flown JSBSim model; and it is the 7 % the CG was placed for (5-10 %, issue 10).
    cruise = {round(r["airspeed_mps"]): r for r in report["trim"]}[11]
    t = aero_tables(MODEL)
    a = cruise["alpha_deg"]
    de = -math.radians(cruise["elevator_deg"])  # aero file: de > 0 trailing edge down
    cl_a = (t.lift(a + 1, 11.0) - t.lift(a - 1, 11.0)) / math.radians(2) + de * t.slope("CLde", a)
    cm_a = (t.moment(a + 1, 11.0) - t.moment(a - 1, 11.0)) / math.radians(2) + de * t.slope("Cmde", a)
    assert 0.05 <= report["static_margin"] <= 0.10
    assert report["static_margin"] == pytest.approx(-cm_a / cl_a, rel=0.02)


@pytest.mark.slow
def test_stall_is_the_least_level_speed_over_alpha():
    # The lift limit is a minimum of the level-flight speed over alpha (the trimmed CL peaks):
    # either side of it the wing flies level only faster; the elevator is not at its stop.
    from fdm.trim import level_at_alpha, min_level_speed

    wing = JSBSimWing(WingParams(model=MODEL), WingInit(), seed=0)
    stall, limit = min_level_speed(wing)
    assert limit == "lift"
    assert stall.residual < 1e-8 and abs(stall.elevator) < 1.0
    for d in (-1.5, 1.5):
        other = level_at_alpha(wing, stall.alpha_rad + math.radians(d))
        assert other.airspeed_mps > stall.airspeed_mps + 0.005
    # and the weight is carried at that speed: L + T sin(alpha) = m g
    w = 0.799 * 9.80665
    assert stall.lift_n + stall.thrust_n * math.sin(stall.alpha_rad) == pytest.approx(w, rel=2e-3)


@pytest.mark.slow
def test_imav2017_derived_converges_and_holds_altitude_and_airspeed(tmp_path):
    # Issue 10's acceptance figures, on the derived wing (configs/imav2017_derived.yaml: the 6-DOF
    # model, jsbsim.aircraft wing15_derived, its gains): converged within 60 s of engage, altitude
    # within 3 m and airspeed within 1 m/s of their setpoints from engage on.
    import json

    import yaml

    from experiments.cli import main

    from .conftest import CONFIGS

    out = tmp_path / "run"
    assert main(["run", str(CONFIGS / "imav2017_derived.yaml"), "--out", str(out), "--quiet", "--no-plots"]) == 0
    s = json.loads((out / "summary.json").read_text())
    cfg = yaml.safe_load((out / "config.yaml").read_text())
    assert cfg["model"] == "jsbsim" and cfg["jsbsim"]["aircraft"] == MODEL
    assert s["status"] == "ok" and s["model"] == "jsbsim"
    assert s["convergence_time_s"] is not None and s["convergence_time_s"] <= 60.0
    assert s["max_altitude_error_m"] <= 3.0
    assert s["max_airspeed_error_mps"] <= 1.0
    assert s["final_phase_error_max_rad"] <= 0.05
    assert not s["left_area"]


@pytest.mark.slow
@pytest.mark.parametrize("name", ["imav2017_derived", "imav2017"])
def test_roll_lag_of_the_6dof_wing_is_its_closed_loop_linear_model(name):
    """The 6-DOF wing's fitted roll lag against the same fit of the full linear model's bank step with the
    designed loops closed (autopilot.design.closed_loop_bank_step: sideslip, servos, the tick's delay).

    On the derived wing 2 zeta / wn of the reduced roll loop (0.10 s at 16 rad/s) is not the truth: its
    adverse yaw throws 20 deg of sideslip in the step and its dihedral effect rolls it back. The default
    wing (imav2017) is held to the same truth here; its test against 2 zeta / wn stays in test_autopilot.
    """
    import numpy as np

    from autopilot.design import (DesignTargets, closed_loop_bank_step, coefficients_from_linear_model,
                                  design_gains)
    from experiments.config import load_config
    from experiments.matching import fit_lag, fit_roll_lag
    from fdm.jsbsim_wing import GeodeticOrigin
    from fdm.linmodel import control_matrix, state_matrix
    from fdm.trim import trim_level

    from .conftest import CONFIGS

    cfg = load_config(CONFIGS / f"{name}.yaml")
    a, o = cfg.aircraft[0], cfg.origin
    wing = JSBSimWing(WingParams(model=cfg.jsbsim.aircraft, pack=cfg.jsbsim.pack,
                                 origin=GeodeticOrigin(o.lat_deg, o.lon_deg, o.alt_m)), WingInit(), seed=1)
    tp = trim_level(wing, a.airspeed_mps)
    A, B = state_matrix(wing, tp), control_matrix(wing, tp)
    c = coefficients_from_linear_model(A, B, a.airspeed_mps, tp.pitch_rad, tp.elevator, tp.throttle, tp.alpha_rad)
    g = design_gains(c, DesignTargets(**cfg.autopilot.design_targets()))
    dt = cfg.step_s
    substeps = int(round(cfg.jsbsim.fdm_rate_hz / cfg.jsbsim.control_rate_hz))
    n = int(round(3.0 / dt))
    bank = math.radians(20.0)
    phi = closed_loop_bank_step(A, B, g, bank, dt, n, substeps)
    tau_lin = fit_lag(dt * np.arange(1, n + 1), phi, bank)
    tau = fit_roll_lag(cfg)
    assert tau == pytest.approx(tau_lin, rel=0.15)
    # and the linear model's own step settles on the setpoint
    assert abs(phi[-1] - bank) < math.radians(1.0)

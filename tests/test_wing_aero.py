"""The default aircraft, aircraft/wing15, on the aerodynamics derived from its geometry
(aircraft/derive_wing15.py -> aero.xml, AeroSandbox). It loads quietly with its power system and the
engine it shares with wing15_zagi, its moments are about the CG they were derived for, and JSBSim
flies its tables; the aircraft report gives issue 10's figures."""

import math
import re
import warnings
import xml.etree.ElementTree as ET

import pytest

from fdm.jsbsim_wing import DEFAULT_AIRCRAFT_DIR, JSBSimWing, WingInit, WingParams

from .aero_tables import aero_tables

MODEL = "wing15"
XML = DEFAULT_AIRCRAFT_DIR / MODEL / f"{MODEL}.xml"


def _design_cg_x_m() -> float:
    """The CG the aerodynamics were derived about, as aero.xml states it (its moment reference)."""
    text = (DEFAULT_AIRCRAFT_DIR / MODEL / "aero.xml").read_text()
    return float(re.search(r"CG at x ([0-9.]+) m", text).group(1))


def test_committed_aero_xml_is_the_file_the_derive_script_recorded():
    """aero.xml is written only by aircraft/derive_wing15.py, which records its SHA-256 beside it: a hand
    edit (or a merge that touched it) without re-deriving fails here in milliseconds. Regenerate with
    ``python aircraft/derive_wing15.py`` (the slow tests/test_derive_wing15.py checks the script's output
    and this record agree)."""
    import hashlib

    aero = DEFAULT_AIRCRAFT_DIR / MODEL / "aero.xml"
    digest, name = (DEFAULT_AIRCRAFT_DIR / MODEL / "aero.xml.sha256").read_text().split()
    assert name == "aero.xml"
    assert hashlib.sha256(aero.read_bytes()).hexdigest() == digest, (
        "aircraft/wing15/aero.xml is not what aircraft/derive_wing15.py wrote: regenerate it with the script")


def test_loads_quietly_with_the_default_power_system(capfd):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        w = JSBSimWing(WingParams(model=MODEL), WingInit(), seed=1)
        w.set_controls(0.0, 0.0, 0.5)
        w.step(240)
    out, err = capfd.readouterr()
    assert out == "" and err == ""
    # the power <system> (aircraft/wing15/Systems/power.xml, shared with wing15_zagi) runs: the pack drains
    s = w.state()
    assert s.energy_drawn_j > 1.0 and s.soc < 1.0
    root = ET.parse(XML).getroot()
    assert root.find("system").get("file") == "power"
    zagi = ET.parse(DEFAULT_AIRCRAFT_DIR / "wing15_zagi" / "wing15_zagi.xml").getroot()
    assert zagi.find("system").get("file") == "../wing15/Systems/power"
    assert root.find("propulsion/engine").get("file") == zagi.find("propulsion/engine").get("file")


def test_cg_and_moment_reference_are_the_derivation_cg():
    # aero.xml's moments are about the CG it was derived for: JSBSim's CG, AERORP and the 3S2P
    # string's point mass must all sit there, or every moment table is off by an arm.
    root = ET.parse(XML).getroot()
    x = _design_cg_x_m()
    assert float(root.find("metrics/location[@name='AERORP']/x").text) == pytest.approx(x, abs=1e-6)
    assert float(root.find("mass_balance/location[@name='CG']/x").text) == pytest.approx(x, abs=1e-6)
    assert float(root.find("mass_balance/pointmass/location/x").text) == pytest.approx(x, abs=1e-6)
    assert root.find("aerodynamics").get("file") == "aero" and len(root.find("aerodynamics")) == 0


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
@pytest.mark.parametrize("vertical", ["tecs", "classic"])
def test_imav2017_sixdof_converges_and_holds_altitude_and_airspeed(tmp_path, vertical):
    # Issue 10's acceptance figures: imav2017 --set model=jsbsim (the default wing and gains) converges
    # within 60 s of engage, altitude within 3 m and airspeed within 1 m/s of their setpoints from
    # engage on; with either vertical controller.
    import json

    import yaml

    from experiments.apps.cli import main

    from .conftest import CONFIGS

    out = tmp_path / "run"
    assert main(["run", str(CONFIGS / "imav2017.yaml"), "--set", "model=jsbsim", "--set",
                 f"autopilot.vertical={vertical}", "--out", str(out), "--quiet", "--no-plots"]) == 0
    s = json.loads((out / "summary.json").read_text())
    cfg = yaml.safe_load((out / "config.yaml").read_text())
    assert cfg["model"] == "jsbsim" and cfg["jsbsim"]["aircraft"] == MODEL and cfg["autopilot"]["vertical"] == vertical
    assert s["status"] == "ok" and s["model"] == "jsbsim"
    assert s["convergence_time_s"] is not None and s["convergence_time_s"] <= 60.0  # counted from engage
    assert s["max_altitude_error_m"] <= 3.0
    assert s["max_airspeed_error_mps"] <= 1.0
    assert s["final_phase_error_max_rad"] <= 0.05
    assert not s["left_area"]


@pytest.mark.slow
@pytest.mark.parametrize("name", ["imav2017", "imav2017_zagi"])
def test_roll_lag_of_the_6dof_wing_is_its_closed_loop_linear_model(name):
    """The 6-DOF wing's fitted roll lag against the same fit of the full linear model's bank step with the
    designed loops closed (autopilot.design.closed_loop_bank_step: sideslip, servos, the tick's delay).

    On the default wing 2 zeta / wn of the reduced roll loop (0.10 s at 16 rad/s) is not the truth: its
    adverse yaw throws 20 deg of sideslip in the step and its dihedral effect rolls it back. wing15_zagi
    (imav2017_zagi) is held to the same truth here.

    The step throws the elevons past 10 deg, where the derived wing's large-throw loss (DATCOM K') begins:
    the prediction takes each elevon's effective deflection as the model flies it. Measured: the derived
    wing 0.142 s flown against 0.135 predicted (0.121 without the loss); at a 5 deg step, within the
    linear range, 0.104 against 0.103. wing15_zagi has no such loss: 0.177 against 0.179.
    """
    import numpy as np

    from autopilot.design import (DesignTargets, closed_loop_bank_step, coefficients_from_linear_model,
                                  design_gains)
    from experiments.simulation.config import load_config
    from experiments.apps.matching import fit_lag, fit_roll_lag
    from fdm.jsbsim_wing import GeodeticOrigin
    from fdm.linmodel import control_matrix, elevon_effectiveness, state_matrix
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
    phi = closed_loop_bank_step(A, B, g, bank, dt, n, substeps, effectiveness=elevon_effectiveness(wing, tp))
    tau_lin = fit_lag(dt * np.arange(1, n + 1), phi, bank)
    tau = fit_roll_lag(cfg)
    assert tau == pytest.approx(tau_lin, rel=0.15)
    # and the linear model's own step settles on the setpoint
    assert abs(phi[-1] - bank) < math.radians(1.0)

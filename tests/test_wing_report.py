"""The aircraft report: every figure the issue names, in its range, written atomically."""

import json
import math

import pytest

from experiments.apps.aircraft_report import write_aircraft_report

from .aero_tables import aero_tables
from .test_wing_flight import _banked_lift_radius

MODEL = "wing15"

# the report fixture (about a minute of trims) is built once, on one worker
pytestmark = [pytest.mark.slow, pytest.mark.xdist_group("aircraft_report")]


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    out = tmp_path_factory.mktemp("aircraft_report")
    rep = write_aircraft_report(out, quiet=True)
    assert rep["model"] == MODEL  # the default
    return out, rep


def test_json_and_plots_written(report):
    out, rep = report
    on_disk = json.loads((out / "aircraft_report.json").read_text())
    assert on_disk["endurance_min_3s1p"] == rep["endurance_min_3s1p"]
    assert not list(out.glob(".aircraft_report.*"))  # no temp file left behind
    for name in rep["plots"]:
        assert (out / name).stat().st_size > 10_000


def test_trim_table(report):
    _, rep = report
    rows = {round(r["airspeed_mps"]): r for r in rep["trim"]}
    assert set(rows) == {9, 11, 13, 15}
    for r in rows.values():
        for key in ("alpha_deg", "elevator_deg", "throttle", "rpm", "current_a", "power_w"):
            assert math.isfinite(r[key])
        assert 0.0 < r["throttle"] < 1.0
    # faster needs less alpha and more power
    assert rows[9]["alpha_deg"] > rows[11]["alpha_deg"] > rows[13]["alpha_deg"] > rows[15]["alpha_deg"]
    assert rows[9]["power_w"] < rows[11]["power_w"] < rows[13]["power_w"] < rows[15]["power_w"]
    cruise = rows[11]
    assert 22.0 <= cruise["power_w"] <= 50.0
    implied = (cruise["drag_n"] * 11.0 / (cruise["propeller_efficiency"] * cruise["motor_efficiency"]
               * rep["conditions"]["esc_efficiency"]) + rep["conditions"]["avionics_power_w"])
    assert cruise["power_w"] == pytest.approx(implied, rel=0.10)


def test_performance_figures_in_range(report):
    _, rep = report
    assert 6.0 <= rep["stall_speed_mps"] <= 9.0
    assert rep["max_level_speed_mps"] > 15.0
    assert rep["max_climb_rate_mps"] > 1.0
    # the flown turn is the trim's V / psi_dot and the banked-lift geometry (tests/test_wing_flight.py)
    cw = rep["turn_cw"]
    assert rep["turn_radius_m"] == pytest.approx(cw["trim_radius_m"], rel=0.005)
    assert rep["turn_radius_m"] == pytest.approx(_banked_lift_radius(
        cw["mean_speed_mps"], math.radians(cw["mean_bank_deg"]), math.radians(cw["pitch_deg"]),
        math.radians(cw["alpha_deg"]), cw["thrust_n"]), rel=0.02)
    assert 4.0 <= rep["static_thrust_n"] <= 8.0


# --- issue 10's item 5 figures ---

def test_elevon_trim_and_roll_reserve(report):
    _, report = report
    # Issue 10: cruise trims within 5 deg of neutral; at 9 m/s the up-going elevon keeps at least
    # 10 deg of its 25 deg throw for roll (elevator_deg is trailing edge up).
    rows = {round(r["airspeed_mps"]): r for r in report["trim"]}
    assert abs(rows[11]["elevator_deg"]) <= 5.0
    assert 25.0 - abs(rows[9]["elevator_deg"]) >= 10.0
    # faster needs less trailing-edge-up elevon (positive static margin)
    assert rows[9]["elevator_deg"] > rows[11]["elevator_deg"] > rows[13]["elevator_deg"] > rows[15]["elevator_deg"]


def test_stall_is_the_lift_limit(report):
    _, report = report
    assert report["stall_limit"] == "lift"
    assert report["stall_elevator_deg"] < 25.0 - 10.0  # elevon still free for roll at the stall
    # level flight at the stall: the weight is carried by CL at that speed (thrust's share aside)
    m = report["mass_properties_3s1p"]
    rho = report["conditions"]["air_density_kg_m3"]
    cl_weight = m["mass_kg"] * 9.80665 / (0.5 * rho * report["stall_speed_mps"] ** 2 * m["wing_area_m2"])
    assert report["stall_cl"] == pytest.approx(cl_weight, rel=0.05)


def test_static_margin_is_what_the_aero_tables_give(report):
    _, report = report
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


def test_zagi_wing_stall_is_the_elevator_and_its_margin_its_linear_tables():
    # wing15_zagi (the Zagi's pitch data the wing flew on before issue 10) runs out of elevon before
    # CLmax; its static margin measured on the flown model is -Cm_alpha / CL_alpha of its linear
    # tables, 0.5675 / 3.5016: the independent truth for the report's static_margin.
    from experiments.apps.aircraft_report import static_margin
    from fdm.jsbsim_wing import JSBSimWing, WingInit, WingParams
    from fdm.trim import min_level_speed, trim_level

    wing = JSBSimWing(WingParams(model="wing15_zagi"), WingInit(), seed=0)
    stall, limit = min_level_speed(wing)
    assert limit == "elevator"
    assert math.degrees(stall.elevator_rad) == pytest.approx(25.0, abs=0.05)
    assert static_margin(wing, trim_level(wing, 11.0)) == pytest.approx(0.5675 / 3.5016, rel=0.01)


def test_endurance_in_range(report):
    _, rep = report
    e1, e2 = rep["endurance_min_3s1p"], rep["endurance_min_3s2p"]
    # the reference's check: 55-70 min on 3S1P at ~31 W (28 W cruise + 3 W avionics), i.e. 28.4-36.2 Wh
    # usable from the pack; at this model's own cruise power from the pack (avionics included)
    p_cruise = {round(r["airspeed_mps"]): r for r in rep["trim"]}[11]["power_w"]
    assert 28.4 / p_cruise * 60.0 <= e1 <= 36.2 / p_cruise * 60.0
    assert e1 >= 40.0  # the paper's "up to 40 min" is a field figure: a floor
    # 3S2P: twice the pack's usable energy at the heavier wing's own cruise power; the paper's "2 h+" a floor
    p2 = rep["cruise_power_w_3s2p"]
    assert 2 * 28.4 / p2 * 60.0 <= e2 <= 2 * 36.2 / p2 * 60.0
    assert e2 >= 120.0
    assert 1.7 <= e2 / e1 <= 2.1


def test_shaft_power_is_cp_rho_n3_d5(report):
    _, rep = report
    for c in rep["shaft_power_check"]:
        assert c["shaft_power_w"] == pytest.approx(c["cp_rho_n3_d5_w"], rel=1e-3)
        assert c["thrust_n"] == pytest.approx(c["ct_rho_n2_d4_n"], rel=1e-3)


def test_modes(report):
    _, rep = report
    ms = {m["name"]: m for m in rep["modes"]}
    assert set(ms) == {"short_period", "phugoid", "dutch_roll", "roll", "spiral"}
    for name in ("short_period", "phugoid", "dutch_roll", "roll"):
        assert ms[name]["real"] < 0.0
    assert ms["spiral"]["real"] < math.log(2) / 4.0  # MIL-F-8785C Level 3 at worst

"""The aircraft report: every figure the issue names, in its range, written atomically."""

import json
import math

import pytest

from experiments.aircraft_report import write_aircraft_report

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    out = tmp_path_factory.mktemp("aircraft_report")
    rep = write_aircraft_report(out, quiet=True)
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
    assert rep["turn_radius_m"] == pytest.approx(30.0, rel=0.02)
    assert rep["turn_radius_m"] == pytest.approx(11.0**2 / (9.80665 * math.tan(math.radians(22.3))), rel=0.02)
    assert 4.0 <= rep["static_thrust_n"] <= 8.0


def test_default_wing_stall_is_the_elevator_and_its_margin_the_zagi_tables(report):
    # The default wing (Zagi pitch data) runs out of elevon before CLmax (issue 10); its static margin
    # measured on the flown model is -Cm_alpha / CL_alpha of its linear tables, 0.5675 / 3.5016.
    _, rep = report
    assert rep["stall_limit"] == "elevator"
    assert rep["stall_elevator_deg"] == pytest.approx(25.0, abs=0.05)
    assert rep["static_margin"] == pytest.approx(0.5675 / 3.5016, rel=0.01)


def test_endurance_in_range(report):
    _, rep = report
    e1, e2 = rep["endurance_min_3s1p"], rep["endurance_min_3s2p"]
    assert 40.0 <= e1 <= 70.0
    assert 75.0 <= e2 <= 150.0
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

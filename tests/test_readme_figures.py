"""The README's headline figures are the code's: each is parsed from the sentence that states it and
recomputed, and docs/manual.md states the same figures where it states them.

A figure stated with d decimals holds when |measured - stated| <= 0.5 10^-d + the cross-machine spread:
convergence times are multiples of the 0.1 s log step and within 1e-3 s across CPUs and library builds; the
6-DOF run's other figures (altitude and airspeed errors, energy) differ across the machines of
tests/data/results_spread.json by under 1e-4, so 1e-3 is allowed; the trim figures move by the trim solver's
tolerance (1e-5 on the residual), allowed 1e-4, far below any stated digit. Editing a figure in the text
without the code (or the code without the text) fails here.

The aircraft figures take the aircraft report's own functions (experiments/apps/aircraft_report.py,
`dcfsim aircraft-report`) without its turn flights, static-thrust run and plots: about 5 s. The demo's
convergence takes one kinematic and one 6-DOF run of `imav2017` (`dcfsim run`, as the README says): slow.
"""

from __future__ import annotations

import json
import math
import re

import pytest

from .conftest import REPO

SPREAD_S = 1e-3  # convergence times, 6-DOF across machines (kinematic: ~1e-13)
SPREAD_TRIM = 1e-4  # degrees, m/s, W, min: the trim solver's residual tolerance is 1e-5


def _text(name: str) -> str:
    """The file's text with every run of whitespace one space (a sentence may break across lines)."""
    return " ".join((REPO / name).read_text().split())


def _find(pattern: str, text: str, what: str) -> re.Match:
    m = re.search(pattern, text)
    assert m, f"the sentence stating {what} is not found (pattern {pattern!r}): was it reworded?"
    return m


def _holds(measured: float, stated: str, spread: float) -> bool:
    decimals = len(stated.split(".")[1]) if "." in stated else 0
    return abs(measured - float(stated)) <= 0.5 * 10.0 ** -decimals + spread


def _agree(a: str, b: str) -> bool:
    """Two statements of one figure agree: the more precise one rounds to the less precise one."""
    da = len(a.split(".")[1]) if "." in a else 0
    db = len(b.split(".")[1]) if "." in b else 0
    (coarse, dc), (fine, _) = sorted([(a, da), (b, db)], key=lambda x: x[1])
    return abs(float(fine) - float(coarse)) <= 0.5 * 10.0 ** -dc + 1e-9


NUM = r"(\d+(?:\.\d+)?)"


def readme_aircraft() -> dict:
    t = _text("README.md")
    m = _find(rf"trim elevon {NUM} degrees at 11 m/s, stall {NUM} m/s at CLmax", t, "trim and stall")
    e = _find(rf"static margin {NUM}, cruise {NUM} W, {NUM} min on 3S1P and {NUM} min on 3S2P at cruise", t,
              "the cruise endurance")
    return {"trim_elevon_deg": m.group(1), "stall_mps": m.group(2), "static_margin": e.group(1),
            "cruise_w": e.group(2), "endurance_3s1p_min": e.group(3), "endurance_3s2p_min": e.group(4)}


def manual_aircraft() -> dict:
    t = _text("docs/manual.md")
    m = _find(rf"Measured on `wing15`: trim elevon {NUM} degrees trailing edge up at 11 m/s, cruise {NUM} W, "
              rf"endurance {NUM} min \(3S1P\) and {NUM} min \(3S2P\), stall {NUM} m/s at the lift limit "
              rf"\(CL {NUM}, {NUM} degrees of elevon\), static margin {NUM}", t, "the manual's aircraft figures")
    return {"trim_elevon_deg": m.group(1), "cruise_w": m.group(2), "endurance_3s1p_min": m.group(3),
            "endurance_3s2p_min": m.group(4), "stall_mps": m.group(5), "stall_cl": m.group(6),
            "stall_elevon_deg": m.group(7), "static_margin": m.group(8)}


def readme_demo() -> dict:
    t = _text("README.md")
    m = _find(rf"radio \({NUM} of {NUM} messages lost\) with 0.5 m GPS noise; rendezvous \(phase errors below "
              rf"0.05 rad\) {NUM} s later on the 30 m circle, never further than {NUM} m from its centre", t,
              "the demo's convergence")
    row = _find(rf"\| `imav2017` \(rendezvous\) \| {NUM} s \| never \([^)]*\) \| {NUM} s \| never \([^)]*\) \| "
                rf"{NUM} \({NUM}\) m / {NUM} \({NUM}\) m/s \| {NUM} Wh in 150 s \|", t, "the imav2017 row")
    return {"lost": m.group(1), "sent": m.group(2), "convergence_s": m.group(3), "max_distance_m": m.group(4),
            "table_kinematic_s": row.group(1), "table_6dof_s": row.group(2),
            "alt_max_m": row.group(3), "alt_rms_m": row.group(4), "airspeed_max_mps": row.group(5),
            "airspeed_rms_mps": row.group(6), "energy_wh": row.group(7)}


def manual_compare() -> dict:
    t = _text("docs/manual.md")
    m = _find(rf"measures here: convergence {NUM} s \(kinematic\) and {NUM} s \(6-DOF\)", t,
              "the manual's compare figures")
    return {"kinematic_s": m.group(1), "6dof_s": m.group(2)}


@pytest.fixture(scope="module")
def aircraft() -> dict:
    """The report's figures, by the report's own functions (compute_report without turns and plots)."""
    from experiments.apps.aircraft_report import CRUISE_MPS, _new_wing, static_margin
    from fdm.battery import endurance_s
    from fdm.jsbsim_wing import DEFAULT_AIRCRAFT_DIR
    from fdm.trim import min_level_speed, trim_level

    w = _new_wing("wing15", "3S1P", DEFAULT_AIRCRAFT_DIR)
    cruise = trim_level(w, CRUISE_MPS)
    stall, limit = min_level_speed(w, search_wing=_new_wing("wing15", "3S1P", DEFAULT_AIRCRAFT_DIR))
    w2 = _new_wing("wing15", "3S2P", DEFAULT_AIRCRAFT_DIR)
    cruise_2p = trim_level(w2, CRUISE_MPS)
    mass = w.mass_properties()
    return {
        "trim_elevon_deg": math.degrees(cruise.elevator_rad),
        "cruise_w": cruise.power_w,
        "endurance_3s1p_min": endurance_s(w.battery.params, cruise.power_w) / 60.0,
        "endurance_3s2p_min": endurance_s(w2.battery.params, cruise_2p.power_w) / 60.0,
        "stall_mps": stall.airspeed_mps,
        "stall_limit": limit,
        "stall_cl": stall.lift_n / (0.5 * w.air_density() * stall.airspeed_mps ** 2 * mass["wing_area_m2"]),
        "stall_elevon_deg": math.degrees(stall.elevator_rad),
        "static_margin": static_margin(w, cruise),
    }


def test_readme_aircraft_figures_are_the_aircraft_reports(aircraft):
    stated = readme_aircraft()
    bad = {k: (v, round(aircraft[k], 4)) for k, v in stated.items() if not _holds(aircraft[k], v, SPREAD_TRIM)}
    assert not bad, f"README states, the code gives: {bad}"


def test_manual_aircraft_figures_are_the_aircraft_reports_and_the_readmes(aircraft):
    stated = manual_aircraft()
    assert aircraft["stall_limit"] == "lift"  # the manual says "at the lift limit"
    bad = {k: (v, round(aircraft[k], 4)) for k, v in stated.items() if not _holds(aircraft[k], v, SPREAD_TRIM)}
    assert not bad, f"docs/manual.md states, the code gives: {bad}"
    readme = readme_aircraft()
    differ = {k: (readme[k], stated[k]) for k in readme if k in stated and not _agree(readme[k], stated[k])}
    assert not differ, f"README and docs/manual.md differ (README, manual): {differ}"


def test_the_manuals_compare_convergence_is_the_readmes():
    """Both models converge at the same 0.1 s sample with and without the compare's fitted roll lag (the
    kinematic run of the README's table flies without it); the figures are recomputed in the slow test."""
    demo, cmp_ = readme_demo(), manual_compare()
    assert _agree(demo["table_kinematic_s"], cmp_["kinematic_s"]), (demo["table_kinematic_s"], cmp_)
    assert _agree(demo["table_6dof_s"], cmp_["6dof_s"]), (demo["table_6dof_s"], cmp_)
    assert _agree(demo["convergence_s"], demo["table_kinematic_s"])


def _run(tmp_path_factory, name: str, *sets: str) -> dict:
    from experiments.apps.cli import main

    out = tmp_path_factory.mktemp(name) / "run"
    args = ["run", str(REPO / "experiments" / "configs" / "imav2017.yaml"), "--out", str(out), "--quiet",
            "--no-plots"]
    for s in sets:
        args += ["--set", s]
    assert main(args) == 0
    return json.loads((out / "summary.json").read_text())


def _largest(v):
    """A summary figure given for the fleet (a number) or per aircraft (a dict): its largest."""
    return max(v.values()) if isinstance(v, dict) else v


@pytest.mark.slow
def test_readme_demo_figures_are_the_runs(tmp_path_factory):
    """`dcfsim run experiments/configs/imav2017.yaml` (the demo, kinematic) and `--set model=jsbsim`: the
    demo's sentence, the table's imav2017 row and the manual's compare convergence, from one run each."""
    stated = readme_demo()
    kin = _run(tmp_path_factory, "kinematic")
    six = _run(tmp_path_factory, "sixdof", "model=jsbsim")
    assert kin["model"] == "kinematic" and six["model"] == "jsbsim"
    assert kin["status"] == six["status"] == "ok"

    measured = {
        "convergence_s": (kin["convergence_time_s"], SPREAD_S),
        "table_kinematic_s": (kin["convergence_time_s"], SPREAD_S),
        "max_distance_m": (kin["max_distance_from_center_m"], 1e-6),
        "lost": (kin["messages"]["dropped"], 0.0),
        "sent": (kin["messages"]["sent"], 0.0),
        "table_6dof_s": (six["convergence_time_s"], SPREAD_S),
        "alt_max_m": (_largest(six["max_altitude_error_m"]), 1e-3),
        "alt_rms_m": (_largest(six["rms_altitude_error_m"]), 1e-3),
        "airspeed_max_mps": (_largest(six["max_airspeed_error_mps"]), 1e-3),
        "airspeed_rms_mps": (_largest(six["rms_airspeed_error_mps"]), 1e-3),
    }
    bad = {k: (stated[k], v) for k, (v, spread) in measured.items()
           if v is None or not _holds(v, stated[k], spread)}
    energy = list(six["energy_used_wh"].values())
    if not all(_holds(e, stated["energy_wh"], 1e-3) for e in energy):
        bad["energy_wh"] = (stated["energy_wh"], energy)
    assert not bad, f"README states, the runs give: {bad}"

    cmp_ = manual_compare()
    assert _holds(kin["convergence_time_s"], cmp_["kinematic_s"], SPREAD_S), cmp_
    assert _holds(six["convergence_time_s"], cmp_["6dof_s"], SPREAD_S), cmp_

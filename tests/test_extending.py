"""Proof by extension: a formation law, a vehicle kind, a curve and an exporter, each written outside
the project (tests/extensions/, one file each) and added by one registration, run end to end through
``dcfsim run``'s own code path. Without its registration each run is refused with one line (exit 2).
"""

import math

import numpy as np
import pytest
import yaml

from experiments.analysis.export import EXPORTERS
from experiments.analysis.outputs import read_dataset
from experiments.apps.cli import main
from experiments.simulation.vehicles import VEHICLES
from autopilot.curves import CURVES
from formation.laws import LAWS
from tests.extensions.csv_positions import CSV_POSITIONS
from tests.extensions.oval_curve import Oval
from tests.extensions.roll2_vehicles import SecondOrderRollVehicles
from tests.extensions.tanh_law import TanhLaw

AIRCRAFT = [
    {"id": 1, "east_m": -60.0, "north_m": 35.0, "alt_m": 40.0, "course_deg": 120.0, "airspeed_mps": 11.0},
    {"id": 2, "east_m": 45.0, "north_m": -50.0, "alt_m": 50.0, "course_deg": 300.0, "airspeed_mps": 11.0},
    {"id": 3, "east_m": 15.0, "north_m": 70.0, "alt_m": 60.0, "course_deg": 200.0, "airspeed_mps": 11.0},
]


def _config(tmp_path, name="ext", **changes):
    """imav2017's scenario, 100 s, with the given top-level or section changes."""
    cfg = {
        "name": name, "seed": 7, "duration_s": 100.0,
        "trajectory": {"type": "circle", "radius_m": 30.0, "direction": "cw"},
        "formation": {"engage_s": 20.0, "gain_m_per_rad": 10.0, "max_radius_change_m": 10.0,
                      "graph": {"edges": [[1, 2], [2, 3]]}},
        "aircraft": AIRCRAFT,
    }
    for key, value in changes.items():
        if isinstance(value, dict) and isinstance(cfg.get(key), dict):
            cfg[key] = {**cfg[key], **value}
        else:
            cfg[key] = value
    path = tmp_path / f"{name}.yaml"
    path.write_text(yaml.safe_dump(cfg))
    return path


def _run(path, out, *extra):
    return main(["run", str(path), "--out", str(out), "--quiet", "--no-plots", *extra])


def _summary(out):
    import json

    return json.loads((out / "summary.json").read_text())


def test_a_formation_law_is_one_file_and_one_registration(tmp_path, monkeypatch, capsys):
    path = _config(tmp_path, formation={"law": "tanh"})
    assert _run(path, tmp_path / "missing") == 2  # not registered: refused, one line naming the field
    assert "formation.law: unknown formation law 'tanh'" in capsys.readouterr().err
    monkeypatch.setitem(LAWS, "tanh", TanhLaw)
    assert _run(path, tmp_path / "tanh") == 0
    assert _run(_config(tmp_path, name="clip"), tmp_path / "clip") == 0
    tanh, clip = read_dataset(tmp_path / "tanh" / "timeseries.nc"), read_dataset(tmp_path / "clip" / "timeseries.nc")
    u_tanh = np.abs(tanh.radius_cmd_m.values - 30.0)
    u_clip = np.abs(clip.radius_cmd_m.values - 30.0)
    # the paper's law saturates at exactly 10 m; the smooth one never reaches it, so it is the one that flew
    assert u_clip.max() == pytest.approx(10.0, abs=1e-12)
    assert 9.0 < u_tanh.max() < 10.0
    assert tanh.attrs["formation_law"] == "tanh"
    s = _summary(tmp_path / "tanh")
    assert s["status"] == "ok" and s["convergence_time_s"] is not None  # the smooth law converges too
    # the linear predictions are of the paper's law: skipped with a note, not reported as if they held
    assert s["predicted_rates"] is None and "tanh" in s["predicted_rates_note"]
    assert s["predicted_phase_bias_rad"] is None and "tanh" in s["predicted_phase_bias_note"]
    assert _summary(tmp_path / "clip")["predicted_rates"]


def test_a_vehicle_kind_is_one_file_and_one_registration(tmp_path, monkeypatch, capsys):
    path = _config(tmp_path, model="kinematic_roll2")
    assert _run(path, tmp_path / "missing") == 2
    assert "model: unknown vehicle model 'kinematic_roll2'" in capsys.readouterr().err
    monkeypatch.setitem(VEHICLES, SecondOrderRollVehicles.kind, SecondOrderRollVehicles)
    assert _run(path, tmp_path / "roll2") == 0
    ds = read_dataset(tmp_path / "roll2" / "timeseries.nc")
    assert ds.roll_rate_radps.attrs["units"] == "rad s-1"  # the kind's own log variable, with its units
    # the bank is the second-order response to the command: its rate is bounded by what wn and the
    # command allow (wn * 40 deg), and it lags the command instead of jumping to it
    assert np.max(np.abs(ds.roll_rate_radps.values)) < 8.0 * math.radians(40.0)
    assert np.max(np.abs(ds.roll_rate_radps.values)) > 0.1
    lag = np.abs(ds.bank_rad.values[1:] - ds.bank_cmd_rad.values[1:])
    assert lag.max() > math.radians(1.0)
    assert _summary(tmp_path / "roll2")["convergence_time_s"] is not None


def test_a_curve_is_one_file_and_one_registration(tmp_path, monkeypatch, capsys):
    area, aspect = math.pi * 40.0 * 25.0, 1.6
    path = _config(tmp_path, trajectory={"type": "oval", "radius_m": None, "params": {"area_m2": area, "aspect": aspect}},
                   duration_s=150.0, formation={"max_radius_change_m": 8.0})
    cfg = yaml.safe_load(path.read_text())
    cfg["trajectory"].pop("radius_m")
    path.write_text(yaml.safe_dump(cfg))
    assert _run(path, tmp_path / "missing") == 2
    assert "trajectory.type: unknown curve 'oval'" in capsys.readouterr().err
    monkeypatch.setitem(CURVES, "oval", Oval)
    assert _run(path, tmp_path / "oval") == 0
    s = _summary(tmp_path / "oval")
    # the ellipse of semi-axes 40 and 25 m (area pi a b, a = 1.6 b): Ramanujan's perimeter
    a, b = 40.0, 25.0
    h = ((a - b) / (a + b)) ** 2
    assert s["curve_length_m"] == pytest.approx(math.pi * (a + b) * (1 + 3 * h / (10 + math.sqrt(4 - 3 * h))), rel=1e-6)
    assert s["status"] == "ok" and s["final_curve_error_max_m"] < 2.0


def test_an_exporter_is_one_file_and_one_registration(tmp_path, monkeypatch, capsys):
    path = _config(tmp_path, duration_s=30.0, formation={"engage_s": 0.0})
    assert _run(path, tmp_path / "missing", "--export", "csv") == 2
    assert "--export format: unknown export format 'csv'" in capsys.readouterr().err
    monkeypatch.setitem(EXPORTERS, "csv", CSV_POSITIONS)
    assert _run(path, tmp_path / "run", "--export", "csv") == 0
    ds = read_dataset(tmp_path / "run" / "timeseries.nc")
    rows = (tmp_path / "run" / "ext.csv").read_text().splitlines()
    assert rows[0] == "time_s,aircraft,east_m,north_m,up_m"
    values = np.array([[float(x) for x in r.split(",")] for r in rows[1:]])
    assert values.shape == (ds.sizes["time"] * 3, 5)
    np.testing.assert_array_equal(values[:, 2].reshape(-1, 3), ds.east_m.values)  # repr round-trips exactly
    np.testing.assert_array_equal(values[:, 4].reshape(-1, 3), ds.up_m.values)
    # the same format through `dcfsim export`
    assert main(["export", str(tmp_path / "run"), "--format", "csv", "--output", str(tmp_path / "again.csv")]) == 0
    assert (tmp_path / "again.csv").read_text() == (tmp_path / "run" / "ext.csv").read_text()


def test_the_examples_in_docs_extending_run_and_register():
    """Each code block of docs/extending.md (under 40 lines) runs as written and registers its extension."""
    import re
    from pathlib import Path

    text = (Path(__file__).resolve().parents[1] / "docs" / "extending.md").read_text()
    blocks = re.findall(r"```python\n(.*?)```", text, flags=re.S)
    from autopilot.paths import PATHS

    before = {id(r): set(r) for r in (LAWS, VEHICLES, CURVES, EXPORTERS, PATHS)}
    try:
        for block in blocks[1:]:  # the first is how to call main() after registering
            assert len(block.splitlines()) < 40
            exec(compile(block, "docs/extending.md", "exec"), {})
        assert "tanh" in LAWS and "kinematic_roll2" in VEHICLES and "oval" in CURVES and "csv" in EXPORTERS
        assert "limacon" in PATHS
        from autopilot.paths import build_path
        lim = build_path("limacon", (0.0, 0.0), 0.0, 0.0, {"a_m": 60.0, "b_m": 30.0}, False)
        w, h = np.linspace(0.0, 6.0, 25), 1e-5  # the example's derivatives are the shape's
        np.testing.assert_allclose((lim.evaluate(w + h)[0] - lim.evaluate(w - h)[0]) / (2 * h), lim.evaluate(w)[1], atol=1e-5)
        cfg = _config_obj(model="kinematic_roll2", trajectory={"type": "oval", "params": {"area_m2": 3140.0, "aspect": 1.5}},
                          formation={"law": "tanh", "max_radius_change_m": 8.0})
        from experiments.simulation.runner import simulate

        ds = simulate(cfg).dataset
        assert "roll_rate_radps" in ds and ds.attrs["formation_law"] == "tanh" and ds.attrs["status"] == "ok"
    finally:
        for r in (LAWS, VEHICLES, CURVES, EXPORTERS, PATHS):
            for key in set(r) - before[id(r)]:
                del r[key]


def _config_obj(**changes):
    from experiments.simulation.config import parse_config

    cfg = {
        "name": "doc", "seed": 1, "duration_s": 30.0,
        "trajectory": {"type": "circle", "radius_m": 30.0, "direction": "cw"},
        "formation": {"engage_s": 0.0, "graph": {"edges": [[1, 2], [2, 3]]}},
        "aircraft": AIRCRAFT,
    }
    for key, value in changes.items():
        cfg[key] = {**cfg.get(key, {}), **value} if isinstance(value, dict) else value
    if cfg["trajectory"]["type"] != "circle":
        cfg["trajectory"].pop("radius_m")
    return parse_config(cfg)

"""Bad input exits with status 2 and one line naming the field, never a traceback."""

import subprocess
import sys

import pytest
import yaml

from .conftest import CONFIGS

GOOD = yaml.safe_load((CONFIGS / "imav2017.yaml").read_text())


def _run(tmp_path, text, *extra):
    cfg = tmp_path / "c.yaml"
    cfg.write_text(text)
    return subprocess.run(
        [sys.executable, "-m", "experiments.apps.cli", "run", str(cfg), "--out", str(tmp_path / "o"), "--quiet", *extra],
        capture_output=True, text=True, timeout=120,
    )


def _with(path, value):
    data = yaml.safe_load(yaml.safe_dump(GOOD))
    node = data
    *parents, last = path
    for p in parents:
        node = node[p]
    if value is _DELETE:
        del node[last]
    else:
        node[last] = value
    return yaml.safe_dump(data)


_DELETE = object()

CASES = [
    ("broken yaml", "name: x\nduration_s: [1, 2\n", "invalid YAML"),
    ("unknown key", _with(["formation", "gian_m_per_rad"], 3.0), "formation.gian_m_per_rad: unknown key"),
    ("wrong type", _with(["duration_s"], "long"), "duration_s:"),
    ("missing field", _with(["trajectory", "radius_m"], _DELETE), "trajectory.radius_m: required field is missing"),
    ("out of range", _with(["guidance", "max_bank_deg"], 120.0), "guidance.max_bank_deg:"),
    ("negative gain", _with(["formation", "gain_m_per_rad"], -1.0), "formation.gain_m_per_rad:"),
    ("bad aircraft entry", _with(["aircraft", 1, "airspeed_mps"], 0.0), "aircraft[1].airspeed_mps:"),
    ("edge to unknown id", _with(["formation", "graph", "edges"], [[1, 9], [2, 3]]), "formation.graph.edges[0]: aircraft id 9"),
    ("offsets per edge", _with(["formation", "graph", "desired_phase_deg"], [0.0]),
     "formation.graph.desired_phase_deg: has 1 entries"),
    ("period not a multiple of dt", _with(["formation", "period_s"], 0.55555), "formation.period_s:"),
    ("not a mapping", "- 1\n- 2\n", "top level must be a mapping"),
    ("unknown aircraft model", _with(["jsbsim"], {"aircraft": "nope"}), "jsbsim.aircraft: no JSBSim model 'nope'"),
    ("roll lag neither seconds nor auto", _with(["kinematic", "roll_tau_s"], "autoo"),
     'kinematic.roll_tau_s: expected seconds >= 0 or auto, got "autoo"'),
    ("negative roll lag", _with(["kinematic", "roll_tau_s"], -0.5),
     "kinematic.roll_tau_s: expected seconds >= 0 or auto, got -0.5"),
    ("roll lag as a boolean", _with(["kinematic", "roll_tau_s"], True), "kinematic.roll_tau_s: expected"),
]


@pytest.mark.parametrize("label,text,needle", CASES, ids=[c[0] for c in CASES])
def test_bad_config_exits_2_with_one_line(tmp_path, label, text, needle):
    r = _run(tmp_path, text)
    assert r.returncode == 2, r.stderr
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1, r.stderr
    assert needle in lines[0]
    assert "Traceback" not in r.stderr
    assert not (tmp_path / "o").exists()  # nothing written for a config that never ran


def test_bad_override_exits_2(tmp_path):
    r = _run(tmp_path, yaml.safe_dump(GOOD), "--set", "guidance.kd=-3")
    assert r.returncode == 2 and r.stderr.count("\n") == 1 and "guidance.kd" in r.stderr
    r = _run(tmp_path, yaml.safe_dump(GOOD), "--set", "aircraft.7.alt_m=3")
    assert r.returncode == 2 and r.stderr.count("\n") == 1 and "aircraft.7" in r.stderr


def test_bad_roll_lag_override_exits_2(tmp_path):
    r = _run(tmp_path, yaml.safe_dump(GOOD), "--set", "kinematic.roll_tau_s=Auto")
    assert r.returncode == 2 and r.stderr.count("\n") == 1
    assert 'kinematic.roll_tau_s: expected seconds >= 0 or auto, got "Auto"' in r.stderr


def test_missing_file_exits_2(tmp_path):
    r = subprocess.run([sys.executable, "-m", "experiments.apps.cli", "run", str(tmp_path / "nope.yaml"), "--out", str(tmp_path)],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and r.stderr.count("\n") == 1 and "cannot read" in r.stderr

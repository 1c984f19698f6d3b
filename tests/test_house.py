"""The house: arrows run down only. apps -> simulation and analysis -> runfile -> fdm, autopilot, formation;
the simulation never imports the analysis or the applications, the analysis never imports the simulation
or the applications, the saved run's format (runfile) imports no room, and the domain floor imports
nothing of experiments (autopilot and formation take only g, WGS84 and the wrap from fdm.earth)."""

import ast
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]


def _imports(path: Path) -> set[str]:
    tree = ast.parse(path.read_text())
    mods = {n.module for n in ast.walk(tree) if isinstance(n, ast.ImportFrom) and n.module and n.level == 0}
    return mods | {a.name for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names}


def _files(folder: str):
    return sorted((REPO / folder).rglob("*.py"))


NEVER = {
    "experiments/simulation": ("experiments.analysis", "experiments.apps"),
    "experiments/analysis": ("experiments.simulation", "experiments.apps"),
    "experiments/runfile.py": ("experiments.simulation", "experiments.analysis", "experiments.apps"),
    "fdm": ("experiments", "autopilot", "formation"),
    "autopilot": ("experiments", "formation"),
    "formation": ("experiments", "autopilot"),
}


@pytest.mark.parametrize("room", sorted(NEVER))
def test_no_arrow_runs_back_up(room):
    files = [REPO / room] if room.endswith(".py") else _files(room)
    assert files
    for f in files:
        bad = {m for m in _imports(f) if any(m == b or m.startswith(b + ".") for b in NEVER[room])}
        assert not bad, (str(f.relative_to(REPO)), bad)


@pytest.mark.parametrize("room", ["autopilot", "formation"])
def test_the_domain_floor_takes_only_the_earth_from_fdm(room):
    for f in _files(room):
        fdm = {m for m in _imports(f) if m.split(".")[0] == "fdm"}
        assert fdm <= {"fdm.earth"}, (str(f.relative_to(REPO)), fdm)

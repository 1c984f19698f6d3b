"""The fleet pieces wired around the wings as SixDofVehicles.step wires the per-aircraft ones (the driver of
bench/bench_sixdof_parts.py): the same states, bit for bit, on shipped 6-DOF configs."""

import sys

import numpy as np
import pytest

from experiments.config import load_config
from experiments.vehicles import SixDofVehicles

from .conftest import CONFIGS, REPO

pytestmark = pytest.mark.slow

sys.path.insert(0, str(REPO / "bench"))
from bench_sixdof_parts import FleetDriver, setpoints  # noqa: E402


@pytest.mark.parametrize("name,overrides", [
    ("imav2017.yaml", []),  # TECS
    ("imav2017.yaml", ["autopilot.vertical=classic"]),
    ("imav2017_racetrack.yaml", []),  # yaw damper on
])
@pytest.mark.parametrize("driver", [{}, {"rows": False, "backend": "numpy"}])
def test_fleet_pieces_fly_as_sixdof_vehicles(name, overrides, driver):
    cfg = load_config(CONFIGS / name, ["model=jsbsim", *overrides])
    old, new = SixDofVehicles(cfg), FleetDriver(SixDofVehicles(cfg), **driver)
    banks = []
    for t in range(240):
        b, a, s = setpoints(old, t)
        old.step(b, a, s)
        rows = new.step(b, a, s)
        assert np.array(old._states).tobytes() == rows.tobytes(), t
        banks.append(rows[:, 6].copy())
    assert np.ptp(np.array(banks)) > 0.3  # the loops flew the setpoints' turn (0.35 rad) in and out

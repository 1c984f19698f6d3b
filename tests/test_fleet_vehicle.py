"""The 6-DOF vehicle's two paths through the fleet pieces, plain-float rows (small fleets, the default
below autopilot.fleet.SCALAR_BELOW wings) and arrays (big fleets), fly the same states bit for bit on
shipped configs. (Against the per-aircraft code they replaced: tests/test_results_unchanged.py.)"""

import math

import numpy as np
import pytest

from autopilot.fleet import FleetAutopilot
from experiments.simulation.config import load_config
from experiments.simulation.vehicles import SixDofVehicles

from .conftest import CONFIGS

pytestmark = pytest.mark.slow


@pytest.mark.parametrize("name,overrides", [
    ("imav2017.yaml", []),  # TECS
    ("imav2017.yaml", ["autopilot.vertical=classic"]),
    ("imav2017_racetrack.yaml", []),  # yaw damper on
])
def test_rows_and_arrays_fly_the_same_wings(name, overrides):
    cfg = load_config(CONFIGS / name, ["model=jsbsim", *overrides])
    rows, arrays = SixDofVehicles(cfg), SixDofVehicles(cfg)
    assert rows._rows
    arrays.autopilot = FleetAutopilot.from_autopilots(arrays.autopilots, backend="numpy")
    arrays._rows = False
    banks = []
    alt, speed = np.array([a.alt_m for a in cfg.aircraft]), np.array([a.airspeed_mps for a in cfg.aircraft])
    for t in range(240):
        bank = np.full(rows.n, 0.35 * math.sin(2 * math.pi * t / 900.0)) + 0.02 * np.arange(rows.n)
        rows.step(bank, alt, speed)
        arrays.step(bank, alt, speed)
        assert np.array(rows._states).tobytes() == np.array(arrays._states).tobytes(), t
        banks.append(rows.state().bank_rad.copy())
    assert np.ptp(np.array(banks)) > 0.3  # the loops flew the setpoints' turn (0.35 rad) in and out

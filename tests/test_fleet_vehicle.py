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


@pytest.mark.parametrize("name,overrides", [
    ("imav2017.yaml", []),
    ("imav2017_racetrack.yaml", ["autopilot.vertical=classic"]),  # yaw damper on, classic loops
    ("turbulence_light.yaml", []),  # gusts written every tick
    ("imav2017.yaml", ["aircraft.0.alt_m=0.12"]),  # a ground strike at 0.2 s, then a held wing
])
def test_array6dofs_compiled_tick_is_the_per_call_path(name, overrides):
    """model array6dof's one compiled call per control tick (sensors, loops, mixing, commands, the twin's
    frames and reads: ArraySixDofVehicles.step) against the same tick made of separate calls through the
    twin's public interface (SixDofVehicles.step: AttitudeSensors.sense_rows, FleetAutopilot.update_rows,
    ArrayWings.fly_rows with Fleet.run() per frame; the logged reads through log_values() and wind_enu()): the
    same states, logged extras and failure, bit for bit."""
    from experiments.simulation.vehicles import ArraySixDofVehicles

    cfg = load_config(CONFIGS / name, ["model=array6dof", *overrides])
    fast, ref = ArraySixDofVehicles(cfg), ArraySixDofVehicles(cfg)
    assert ref._rows
    strike = "aircraft.0.alt_m=0.12" in overrides
    alt, speed = np.array([a.alt_m for a in cfg.aircraft]), np.array([a.airspeed_mps for a in cfg.aircraft])
    for t in range(240):
        bank = np.full(fast.n, 0.35 * math.sin(2 * math.pi * t / 900.0)) + 0.02 * np.arange(fast.n)
        alt_sp = alt - 30.0 if strike else alt + 0.01 * t  # the strike case dives its low wing into the ground
        fast.step(bank, alt_sp, speed)
        SixDofVehicles.step(ref, bank, alt_sp, speed)
        assert fast._sensed.tobytes() == ref._sensed.tobytes(), t
        assert fast.state().heading_e.tobytes() == ref.state().heading_e.tobytes(), t
        if t % 20 == 0 or t == 239:
            SixDofVehicles._read_extras(ref)  # the logged reads through log_values() and wind_enu()
            xf, xr = fast.extras(), ref.extras()
            assert all(xf[k].tobytes() == xr[k].tobytes() for k in xr), t
            assert fast.failure() == ref.failure(), t
    if strike:
        assert fast.failure() is not None and fast.fleet.fleet._held is not None


def test_array_wings_fly_into_is_fly():
    """ArrayWings.fly_into (commands, frames and reads in one compiled call) against fly (writers,
    Fleet.run() per frame, the reader), open loop: the same sense rows and log values, bit for bit."""
    from experiments.simulation.vehicles import ArraySixDofVehicles

    cfg = load_config(CONFIGS / "wind_5.yaml", ["model=array6dof"])
    a, b = ArraySixDofVehicles(cfg).fleet, ArraySixDofVehicles(cfg).fleet
    n = a.n
    out = np.zeros((13, n))
    for k in range(120):
        d = 0.05 * np.sin(k / 30 * np.arange(1, n + 1))
        cmd = np.array([0.1 + d, 0.1 - d, np.full(n, 0.45 + 0.6 * math.sin(k / 20))])  # duty clipped at 1 now and then
        a.fly_into(cmd, 2, out)
        assert out.T.tobytes() == b.fly(cmd[0], cmd[1], cmd[2], 2).tobytes(), k
    assert a.log_values().tobytes() == b.log_values().tobytes()
    assert a.time_s == b.time_s


def test_a_changed_callee_drops_the_callers_compiled_cache(tmp_path):
    """numba checks only a cached function's own file: the compiled ticks (array6dof's _control_tick,
    array6dof_wings's _tick_kernel) drop their cache when a module they call into changes."""
    from fdm.array6dof_wings import drop_stale_cache

    mod, dep = tmp_path / "m.py", tmp_path / "dep.py"
    mod.write_text("")
    dep.write_text("x = 1\n")
    cache = tmp_path / "__pycache__"
    cache.mkdir()
    files = [cache / "m.f-12.py311.nbi", cache / "m.f-12.py311.1.nbc", cache / "m.g-30.py311.nbi"]

    def write():
        for f in files:
            f.write_bytes(b"compiled")

    write()
    drop_stale_cache(str(mod), ["f"], [dep])  # no stamp yet: dropped, stamped
    assert [f.exists() for f in files] == [False, False, True]
    write()
    drop_stale_cache(str(mod), ["f"], [dep])  # unchanged: kept
    assert all(f.exists() for f in files)
    dep.write_text("x = 2\n")
    drop_stale_cache(str(mod), ["f"], [dep])  # changed: dropped
    assert [f.exists() for f in files] == [False, False, True]

"""The disk cache of the trim and gain design (experiments/simulation/vehicles/design_cache.py): cached equals fresh, bit for bit."""

import dataclasses
import shutil

import numpy as np
import pytest

from experiments.simulation.vehicles import design_cache
from autopilot.design import DesignTargets
from fdm.jsbsim_wing import DEFAULT_AIRCRAFT_DIR

pytestmark = pytest.mark.slow  # JSBSim trims (about a second each)

ORIGIN = (43.5649, 1.4816, 150.0)


def assert_identical(a, b):
    """Field by field: the same type and the same bits (nested tuples included)."""
    assert type(a) is type(b)
    if dataclasses.is_dataclass(a):
        for f in dataclasses.fields(a):
            assert_identical(getattr(a, f.name), getattr(b, f.name))
    elif isinstance(a, tuple):
        assert len(a) == len(b)
        for x, y in zip(a, b):
            assert_identical(x, y)
    elif isinstance(a, float):
        assert np.float64(a).tobytes() == np.float64(b).tobytes(), (a, b)
    else:
        assert a == b


@pytest.fixture
def cache(tmp_path, monkeypatch):
    monkeypatch.setenv(design_cache.ENV, str(tmp_path / "cache"))
    design_cache.clear_memo()
    yield tmp_path / "cache"
    design_cache.clear_memo()


def test_cached_design_equals_the_fresh_one(cache):
    def in_process(model, pack, airspeed_mps, origin, targets):  # the vehicle's design before the cache, restated
        from autopilot.design import coefficients_from_linear_model, design_gains
        from fdm.jsbsim_wing import GeodeticOrigin, JSBSimWing, WingInit, WingParams
        from fdm.linmodel import control_matrix, state_matrix
        from fdm.trim import trim_level

        wing = JSBSimWing(WingParams(model=model, pack=pack, origin=GeodeticOrigin(*origin)), WingInit(), seed=1)
        tp = trim_level(wing, airspeed_mps)
        A, B = state_matrix(wing, tp), control_matrix(wing, tp)
        coeffs = coefficients_from_linear_model(A, B, airspeed_mps, tp.pitch_rad, tp.elevator, tp.throttle, tp.alpha_rad)
        return tp, coeffs, design_gains(coeffs, targets)

    targets = DesignTargets(control_period_s=1.0 / 60.0, yaw_damper_fraction=0.5)
    fresh = design_cache.compute_design("wing15", "3S1P", 11.0, ORIGIN, targets)
    first = design_cache.trimmed_design("wing15", "3S1P", 11.0, ORIGIN, targets)  # computes, writes
    files = list(cache.glob("design-*.json"))
    assert len(files) == 1 and not list(cache.glob("*.tmp"))
    design_cache.clear_memo()
    from_disk = design_cache.trimmed_design("wing15", "3S1P", 11.0, ORIGIN, targets)  # reads
    assert from_disk is not first
    for x in (first, from_disk, in_process("wing15", "3S1P", 11.0, ORIGIN, targets)):
        assert_identical(x, fresh)
    assert from_disk[2].roll_kr > 0.0  # the yaw damper was designed, and came back
    # the file is what was read: a changed digit in it changes the design handed out (no silent recompute)
    text = files[0].read_text()
    tp = fresh[0].pitch_rad.hex()
    assert tp in text
    files[0].write_text(text.replace(tp, (fresh[0].pitch_rad * 2.0).hex()))
    design_cache.clear_memo()
    assert design_cache.trimmed_design("wing15", "3S1P", 11.0, ORIGIN, targets)[0].pitch_rad == 2.0 * fresh[0].pitch_rad
    # a damaged file is computed afresh and replaced
    files[0].write_text("{not json")
    design_cache.clear_memo()
    assert_identical(design_cache.trimmed_design("wing15", "3S1P", 11.0, ORIGIN, targets), fresh)
    assert design_cache.trimmed_design.__module__ == "experiments.simulation.vehicles.design_cache"


def test_key_follows_settings_and_aircraft_files(tmp_path):
    key = design_cache.design_key("wing15", "3S1P", 11.0, ORIGIN)
    assert key == design_cache.design_key("wing15", "3S1P", 11.0, ORIGIN)
    others = {design_cache.design_key("wing15", "3S2P", 11.0, ORIGIN),
              design_cache.design_key("wing15", "3S1P", 12.0, ORIGIN),
              design_cache.design_key("wing15", "3S1P", 11.0, (43.0, 1.4816, 150.0)),
              design_cache.design_key("wing15", "3S1P", 11.0, ORIGIN, DesignTargets(roll_wn=15.0)),
              design_cache.design_key("wing15_zagi", "3S1P", 11.0, ORIGIN)}
    assert key not in others and len(others) == 5
    # a copy of the aircraft files has the key of the original; one changed byte (model or engine) a new one
    copy = tmp_path / "aircraft"
    shutil.copytree(DEFAULT_AIRCRAFT_DIR, copy)
    assert design_cache.design_key("wing15", "3S1P", 11.0, ORIGIN, aircraft_dir=copy) == key
    for f in (copy / "wing15" / "aero.xml", copy / "engine" / "APC_8x6E.xml"):
        f.write_bytes(f.read_bytes() + b" ")
        k2 = design_cache.design_key("wing15", "3S1P", 11.0, ORIGIN, aircraft_dir=copy)
        assert k2 != key
        key = k2
    # a model that loads a system file from another folder (wing15_zagi and the family members share
    # wing15/Systems/power.xml) follows that file too
    zagi = design_cache.design_key("wing15_zagi", "3S1P", 11.0, ORIGIN, aircraft_dir=copy)
    power = copy / "wing15" / "Systems" / "power.xml"
    power.write_bytes(power.read_bytes() + b" ")
    assert design_cache.design_key("wing15_zagi", "3S1P", 11.0, ORIGIN, aircraft_dir=copy) != zagi


def test_cache_dir_is_never_the_repository(monkeypatch, tmp_path):
    monkeypatch.setenv(design_cache.ENV, str(DEFAULT_AIRCRAFT_DIR / "cache"))
    with pytest.raises(ValueError):
        design_cache.cache_dir()
    monkeypatch.setenv(design_cache.ENV, "off")
    assert design_cache.cache_dir() is None
    monkeypatch.delenv(design_cache.ENV)
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    assert design_cache.cache_dir() == (tmp_path / "dcfsim").resolve()


def test_same_arguments_reuse_the_design_in_the_process(cache):
    a = design_cache.trimmed_design("wing15", "3S1P", 11.0, ORIGIN)
    assert design_cache.trimmed_design("wing15", "3S1P", 11, list(ORIGIN)) is a  # the same values, other types
    assert design_cache.trimmed_design("wing15", "3S1P", 11.5, ORIGIN) is not a


def test_a_cache_that_cannot_be_written_costs_nothing_but_time(tmp_path, monkeypatch):
    blocked = tmp_path / "file"
    blocked.write_text("not a directory")
    monkeypatch.setenv(design_cache.ENV, str(blocked / "cache"))  # under a file: every write fails (ENOTDIR)
    design_cache.clear_memo()
    targets = DesignTargets(control_period_s=1.0 / 60.0)
    assert_identical(design_cache.trimmed_design("wing15", "3S1P", 11.0, ORIGIN, targets),
                     design_cache.compute_design("wing15", "3S1P", 11.0, ORIGIN, targets))
    design_cache.clear_memo()

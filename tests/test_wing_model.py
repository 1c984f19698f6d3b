"""The wing15 JSBSim model loads cleanly, refuses missing properties, and carries the
mass properties of the component build-up in aircraft/README.md (wing15 and wing15_zagi: the same
parts, the pack placed for each one's CG)."""

import math
import shutil
import warnings

import pytest

from fdm.jsbsim_wing import (DEFAULT_AIRCRAFT_DIR, JSBSimWing, PropertyError, WingInit,
                             WingParams)


def test_loads_without_warnings_or_console_output(capfd):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        w = JSBSimWing(WingParams(), WingInit(), seed=1)
        w.step(10)
    out, err = capfd.readouterr()
    assert out == "" and err == ""
    s = w.state()
    assert math.isclose(s.airspeed_mps, 11.0, rel_tol=0.02)


# model: (3S1P pack x, CG x, inertia as aircraft/README.md states them)
MODELS = {"wing15": (-0.0507, 0.2026, (0.0835, 0.0193, 0.1028)),
          "wing15_zagi": (-0.1925, 0.176, (0.0835, 0.0325, 0.116))}


@pytest.mark.parametrize("model", list(MODELS))
def test_mass_properties_match_build_up(model):
    # Component build-up (README): 0.799 kg; the 3S2P variant carries three more cells.
    w1 = JSBSimWing(WingParams(model=model, pack="3S1P"), WingInit(), seed=0)
    w2 = JSBSimWing(WingParams(model=model, pack="3S2P"), WingInit(), seed=0)
    m1, m2 = w1.mass_properties(), w2.mass_properties()
    assert m1["mass_kg"] == pytest.approx(0.799, abs=1e-4)
    assert m2["mass_kg"] - m1["mass_kg"] == pytest.approx(3 * 0.0475, abs=1e-4)
    assert (m1["ixx"], m1["iyy"], m1["izz"]) == pytest.approx(MODELS[model][2], rel=1e-3)
    assert m1["span_m"] == pytest.approx(1.5, rel=1e-6)
    assert m1["wing_area_m2"] == pytest.approx(0.33, rel=1e-6)


def test_missing_written_property_is_an_error(tmp_path):
    # JSBSim would silently create fcs/elevon-left-cmd-norm on write; the adapter must refuse.
    ac = tmp_path / "aircraft"
    shutil.copytree(DEFAULT_AIRCRAFT_DIR, ac)
    xml = ac / "wing15" / "wing15.xml"
    text = xml.read_text().replace("fcs/elevon-left-cmd-norm", "fcs/elevon-l-cmd-norm")
    xml.write_text(text)
    with pytest.raises(PropertyError, match="elevon-left-cmd-norm"):
        JSBSimWing(WingParams(), WingInit(), seed=0, aircraft_dir=ac)


def test_elevon_mixing_and_servo_rate_limit():
    w = JSBSimWing(WingParams(), WingInit(settle_s=0.5), seed=0)
    lim = w.elevon_max_rad
    w.set_controls(elevator=0.2, aileron=0.1, throttle=0.0)  # left = e - a, right = e + a
    w.settle(120)
    s = w.state()
    assert s.elevon_left_rad == pytest.approx(0.1 * lim, abs=1e-6)
    assert s.elevon_right_rad == pytest.approx(0.3 * lim, abs=1e-6)
    # Full-throw step: the SH-0257MG rate limit (6.98 rad/s) bounds the first steps.
    w.set_elevons(1.0, 1.0)
    w.step(3)
    moved = w.state().elevon_left_rad - 0.1 * lim
    assert 0.0 < moved <= 6.98 * 3 * w.dt_s + 1e-9


def test_initial_state_in_enu():
    init = WingInit(east_m=120.0, north_m=-45.0, up_m=80.0, course_rad=math.radians(30.0),
                    airspeed_mps=12.0, alpha_rad=0.04)
    w = JSBSimWing(WingParams(), init, seed=0)
    s = w.state()
    assert (s.east_m, s.north_m, s.up_m) == pytest.approx((120.0, -45.0, 80.0), abs=1e-6)
    assert s.course_rad == pytest.approx(math.radians(30.0), abs=1e-9)
    assert s.yaw_rad == pytest.approx(math.radians(30.0), abs=1e-9)
    assert s.vel_e_mps == pytest.approx(12.0 * math.cos(math.radians(30.0)), rel=1e-9)
    assert s.time_s == 0.0 and not s.ground_contact


def _build_up(pack_x_m: float = -0.1925):
    """Component build-up of aircraft/README.md: returns mass (kg), CG x (m), inertia about it."""
    import numpy as np

    b, s, lam, sweep = 1.5, 0.33, 0.5, math.radians(25.0)
    cr = 2 * s / (b * (1 + lam))
    ny, nx = 300, 60
    ys = (np.arange(ny) + 0.5) / ny * b - b / 2
    pts, ws = [], []
    for y in ys:
        c = cr * (1 - (1 - lam) * abs(y) / (b / 2))
        for x in abs(y) * math.tan(sweep) + (np.arange(nx) + 0.5) / nx * c:
            pts.append((x, y, 0.0))
            ws.append(c)
    pts, ws = np.array(pts), np.array(ws)
    ws = ws / ws.sum() * 0.520  # airframe spread uniformly over the planform
    servo_x = 0.30 * math.tan(sweep) + 0.6 * cr * (1 - (1 - lam) * 0.4)
    parts = [(0.040, (cr + 0.03, 0, 0)), (0.014, (cr + 0.05, 0, 0)), (0.005, (cr - 0.04, 0, 0)),
             (0.0125, (servo_x, -0.30, 0)), (0.0125, (servo_x, 0.30, 0)), (0.035, (0.06, 0, 0.01)),
             (0.010, (0.12, 0, 0)), (0.150, (pack_x_m, 0, 0))]
    pts = np.vstack([pts] + [np.array(p)[None] for _, p in parts])
    ws = np.concatenate([ws, [m for m, _ in parts]])
    cg = (ws[:, None] * pts).sum(0) / ws.sum()
    r = pts - cg
    return (ws.sum(), cg[0], (ws * (r[:, 1] ** 2 + r[:, 2] ** 2)).sum(),
            (ws * (r[:, 0] ** 2 + r[:, 2] ** 2)).sum(), (ws * (r[:, 0] ** 2 + r[:, 1] ** 2)).sum())


@pytest.mark.parametrize("model", list(MODELS))
def test_inertia_is_the_component_build_up(model):
    pack_x, design_cg_x, _ = MODELS[model]
    m, x_cg, ixx, iyy, izz = _build_up(pack_x)
    w = JSBSimWing(WingParams(model=model), WingInit(), seed=0)
    mp = w.mass_properties()
    assert mp["mass_kg"] == pytest.approx(m, abs=1e-4)
    assert x_cg == pytest.approx(design_cg_x, abs=2e-3)  # the pack position balances it on the design CG
    assert (mp["ixx"], mp["iyy"], mp["izz"]) == pytest.approx((ixx, iyy, izz), rel=0.01)


def test_cannot_be_pickled_with_a_clear_message():
    import pickle

    w = JSBSimWing(WingParams(), WingInit(), seed=0)
    with pytest.raises(TypeError, match="one per"):
        pickle.dumps(w)

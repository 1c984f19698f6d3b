"""fdm/jsbsim_fleet.py WingFleet against the wings' own fly(), sense() and log_values(): bit for bit."""

import math

import numpy as np
import pytest

from fdm.jsbsim_fleet import WingFleet
from fdm.jsbsim_wing import JSBSimWing, WingInit, WingParams

INITS = [WingInit(east_m=-60.0, north_m=35.0, up_m=40.0, course_rad=0.3, elevator=0.05, throttle=0.45),
         WingInit(east_m=45.0, north_m=-50.0, up_m=50.0, course_rad=2.9, elevator=0.04, throttle=0.5),
         WingInit(east_m=15.0, north_m=70.0, up_m=60.0, course_rad=-2.0, elevator=0.06, throttle=0.4)]


def wings():
    return [JSBSimWing(WingParams(), init, seed=11 + k, wind_enu_mps=(1.0, -2.0, 0.0)) for k, init in enumerate(INITS)]


@pytest.mark.parametrize("convert", ["python", "numpy"])
def test_fleet_fly_sense_and_log_equal_the_wings_own(convert):
    one, many = wings(), wings()
    fleet = WingFleet(many, convert=convert)
    assert np.array_equal(fleet.sense(), np.array([w.sense() for w in one]))
    rng = np.random.default_rng(4)
    for t in range(240):
        # commands beyond the travel now and then: the clamps are part of fly()
        left, right = rng.normal(0.05, 0.3 if t % 40 else 1.5, (2, 3))
        thr = rng.uniform(-0.2, 1.2, 3)
        ref = np.array([w.fly(a, b, c, 2) for w, a, b, c in zip(one, left, right, thr)])
        if t % 2 and convert == "python":
            got = np.array(fleet.fly_rows(left.tolist(), right.tolist(), thr.tolist(), 2))
        else:
            got = fleet.fly(left, right, thr, 2)
        assert got.tobytes() == ref.tobytes(), t
        if t % 20 == 0:
            ref_log = np.array([w.log_values() for w in one], dtype=float)
            assert fleet.log_values().tobytes() == ref_log.tobytes(), t
            assert np.array_equal(fleet.wind_enu(), np.array([w.wind_enu() for w in one]))
    assert [w._tick for w in many] == [w._tick for w in one] == [480] * 3
    # the wings flew (not a frozen state compared with itself): they moved and turned
    assert np.all(np.hypot(got[:, 0] - [i.east_m for i in INITS], got[:, 1] - [i.north_m for i in INITS]) > 30.0)
    assert np.ptp(got[:, 6]) > math.radians(1.0)


@pytest.mark.parametrize("convert", ["python", "numpy"])
def test_fleet_gusts_go_to_every_wing(convert):
    one, many = wings(), wings()
    fleet = WingFleet(many, convert=convert)
    g = np.array([[0.5, -0.3, 0.2], [1.0, 0.0, -0.4], [-0.7, 0.9, 0.0]])
    for w, (e, n, u) in zip(one, g):
        w.set_gust_enu(e, n, u)
    fleet.set_gust_enu(g[:, 0], g[:, 1], g[:, 2])
    for _ in range(30):
        ref = np.array([w.fly(0.05, 0.05, 0.5, 2) for w in one])
        got = fleet.fly(np.full(3, 0.05), np.full(3, 0.05), np.full(3, 0.5), 2)
    assert got.tobytes() == ref.tobytes()
    assert np.array_equal(fleet.wind_enu(), np.array([w.wind_enu() for w in one]))

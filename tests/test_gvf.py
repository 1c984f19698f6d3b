"""GVF (eqs. 4-5) against geometry and finite differences, and closed-loop tracking on the unicycle."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from autopilot.curves import Circle, Ellipse, Racetrack
from autopilot.gvf import GVFParams, desired_velocity, gvf_bank, turn_rate
from fdm.kinematic import KinematicFleet, KinematicParams

CURVES = [Circle((5.0, -3.0), 30.0), Ellipse((-2.0, 4.0), 45.0, 25.0, 0.6), Racetrack((1.0, -2.0), 25.0, 40.0, 0.5)]


def points_on(curve, t):
    if isinstance(curve, Circle):
        return curve.center_en_m[0] + curve.radius_m * np.cos(t), curve.center_en_m[1] + curve.radius_m * np.sin(t)
    if isinstance(curve, Racetrack):
        return curve.points(t.size + 1)[0][:-1], curve.points(t.size + 1)[1][:-1]
    c, s = math.cos(curve.rotation_rad), math.sin(curve.rotation_rad)
    xr, yr = curve.a_m * np.cos(t), curve.b_m * np.sin(t)
    return curve.center_en_m[0] + c * xr - s * yr, curve.center_en_m[1] + s * xr + c * yr


@pytest.mark.parametrize("curve", CURVES)
@pytest.mark.parametrize("s", [+1, -1])
def test_field_is_tangent_on_the_curve_and_circulates_as_s_says(curve, s):
    t = np.linspace(0, 2 * np.pi, 73)
    x, y = points_on(curve, t)
    ev = curve.evaluate(x, y)
    np.testing.assert_allclose(ev.phi, 0.0, atol=1e-9)
    pdx, pdy = desired_velocity(ev, s, 1e-3)
    np.testing.assert_allclose(pdx * ev.gx + pdy * ev.gy, 0.0, atol=1e-9)
    # s = +1 clockwise: the angular momentum about the centre is negative
    rx, ry = x - curve.center_en_m[0], y - curve.center_en_m[1]
    assert np.all(np.sign(rx * pdy - ry * pdx) == -s)


@settings(max_examples=40, deadline=None)
@given(
    st.floats(-80, 80), st.floats(-80, 80), st.sampled_from([+1, -1]), st.sampled_from([0, 1, 2])
)
def test_error_decays_along_the_field(x0, y0, s, which):
    curve = CURVES[which]
    ke = 2e-3
    x, y = np.array([x0 + 0.01]), np.array([y0])
    if curve.evaluate(x, y).gx[0] ** 2 + curve.evaluate(x, y).gy[0] ** 2 < 1.0:
        return  # the field is singular at the centre
    errs = []
    for _ in range(3000):  # 30 s at 11 m/s along the unit field
        ev = curve.evaluate(x, y)
        errs.append(abs(ev.phi[0]))
        pdx, pdy = desired_velocity(ev, s, ke)
        norm = math.hypot(pdx[0], pdy[0])
        x = x + 0.01 * 11.0 * pdx / norm
        y = y + 0.01 * 11.0 * pdy / norm
    errs = np.array(errs)
    floor = 5.0  # m^2, ~0.08 m from the circle: below it the 0.11 m Euler step chatters across the curve
    above = errs[:-1] > floor
    assert np.all(np.diff(errs)[above] < 0.0)
    assert errs[-1] < floor


def desired_course(curve, x, y, s, ke):
    pdx, pdy = desired_velocity(curve.evaluate(x, y), s, ke)
    return np.arctan2(pdy, pdx)


@pytest.mark.parametrize("curve", CURVES)
@pytest.mark.parametrize("s", [+1, -1])
def test_feed_forward_is_the_rate_of_the_desired_course(curve, s):
    rng = np.random.default_rng(7)
    x, y = rng.uniform(-60, 60, 50), rng.uniform(-60, 60, 50)
    ve, vn = rng.uniform(-12, 12, 50), rng.uniform(-12, 12, 50)
    ke, h = 1.3e-3, 1e-5
    ff = turn_rate(curve.evaluate(x, y), ve, vn, s, ke, kd=0.0)
    fd = (desired_course(curve, x + ve * h, y + vn * h, s, ke) - desired_course(curve, x - ve * h, y - vn * h, s, ke)) / (2 * h)
    fd = (fd + np.pi / h) % (2 * np.pi / h) - np.pi / h
    np.testing.assert_allclose(ff, fd, rtol=1e-5, atol=1e-7)


def test_feedback_turns_towards_the_field():
    c = Circle((0.0, 0.0), 30.0)
    ev = c.evaluate(np.array([30.0]), np.array([0.0]))
    # on the circle, ccw field points north; flying north-east must give a left (positive) turn
    w = turn_rate(ev, np.array([8.0]), np.array([8.0]), -1, 1e-3, 1.0) - turn_rate(
        ev, np.array([8.0]), np.array([8.0]), -1, 1e-3, 0.0
    )
    assert w[0] == pytest.approx(math.sin(math.pi / 4))


def fly(curve, s, wind=(0.0, 0.0), T=120.0, dt=0.02, V=11.0, ke=1e-3, kd=1.0, starts=None):
    starts = starts or [(-60.0, 35.0, 0.5), (45.0, -50.0, 2.0), (0.0, 5.0, -1.0), (90.0, 0.0, 3.0)]
    x0, y0, h0 = (np.array(v) for v in zip(*starts))
    fleet = KinematicFleet(KinematicParams(max_bank_rad=math.radians(45), wind_en_mps=wind), x0, y0, np.zeros(len(x0)), h0, V)
    p = GVFParams(ke=ke, kd=kd, max_bank_rad=math.radians(45), direction=s)
    track = []
    for k in range(int(T / dt)):
        st_ = fleet.state()
        fleet.step(gvf_bank(curve.evaluate(st_.east_m, st_.north_m), st_.vel_e_mps, st_.vel_n_mps, p), dt)
        track.append((fleet.east_m.copy(), fleet.north_m.copy()))
    return np.array(track)


@pytest.mark.parametrize("s", [+1, -1])
def test_unicycle_settles_on_the_circle_both_directions(s):
    """Regression: with eq. 5's printed feed-forward sign the unicycle settles on r = 39.6 m, not 30 m."""
    track = fly(Circle((0.0, 0.0), 30.0), s)
    r = np.hypot(track[-500:, 0], track[-500:, 1])  # last 10 s
    np.testing.assert_allclose(r, 30.0, atol=0.05)
    # and it circulates the right way
    th = np.unwrap(np.arctan2(track[-500:, 1], track[-500:, 0]), axis=0)
    assert np.all(np.sign(th[-1] - th[0]) == -s)


def test_tracks_the_circle_in_wind():
    """Course and ground speed make the field work in a 4 m/s wind (36 % of the airspeed)."""
    track = fly(Circle((0.0, 0.0), 30.0), +1, wind=(0.0, -4.0), T=150.0)
    r = np.hypot(track[-1500:, 0], track[-1500:, 1])
    assert np.max(np.abs(r - 30.0)) < 1.0


def test_tracks_an_ellipse():
    e = Ellipse((10.0, -5.0), 50.0, 30.0, 0.4)
    track = fly(e, -1, T=150.0)
    ev = e.evaluate(track[-1000:, 0], track[-1000:, 1])
    # phi ~ 2 sqrt(a b) * distance near the curve: require ~0.2 m
    dist = np.abs(ev.phi) / np.hypot(ev.gx, ev.gy)
    assert np.max(dist) < 0.3


@pytest.mark.parametrize("s", [+1, -1])
def test_tracks_a_racetrack_through_the_curvature_steps(s):
    """The feed-forward steps with the curvature at the joins (0 -> 1/r); an instant-bank unicycle
    follows it within centimetres, both ways round."""
    rt = Racetrack((10.0, -5.0), 25.0, 50.0, 0.4)
    track = fly(rt, s, T=150.0)
    d = rt.distance_m(track[-1000:, 0], track[-1000:, 1])
    assert np.max(np.abs(d)) < 0.1
    th = np.unwrap(rt.phase_rad(track[-1000:, 0], track[-1000:, 1]), axis=0)
    assert np.all(np.sign(th[-1] - th[0]) == -s)


@pytest.mark.parametrize("s", [+1, -1])
def test_circle_fast_path_equals_the_generic_law(s):
    from autopilot.gvf import circle_turn_rate

    rng = np.random.default_rng(3)
    n = 2000
    x, y = rng.uniform(-90, 90, n), rng.uniform(-90, 90, n)
    ve, vn, u = rng.uniform(-14, 14, n), rng.uniform(-14, 14, n), rng.uniform(-8, 8, n)
    c = Circle((3.0, -2.0), 30.0)
    g = np.sqrt(ve * ve + vn * vn)
    generic = turn_rate(c.evaluate(x, y, u), ve, vn, s, 1.3e-3, 0.8, g)
    fast = circle_turn_rate(x - 3.0, y + 2.0, 30.0 + u, ve, vn, s, 1.3e-3, 0.8, g)
    np.testing.assert_allclose(fast, generic, rtol=1e-12, atol=1e-14)

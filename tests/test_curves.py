"""Closed curves against independent geometry: finite differences, dense polylines, closed forms."""

import math

import numpy as np
import pytest
from scipy.spatial import cKDTree

from autopilot.curves import Circle, Ellipse, Racetrack, curve_from_params

CURVES = [
    Circle((5.0, -3.0), 30.0),
    Ellipse((-2.0, 4.0), 45.0, 25.0, 0.6),
    Ellipse((1.0, 2.0), 20.0, 35.0, -0.3),  # b > a
    Racetrack((3.0, -2.0), 25.0, 50.0, 0.4),
]
IDS = ["circle", "ellipse", "ellipse_b_gt_a", "racetrack"]


def polyline(curve, scale_m=0.0, n=200_001):
    """A dense polyline of the curve and the arc length at each vertex (chords: ~1 mm apart)."""
    e, n_ = curve.points(n, scale_m)
    s = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(e), np.diff(n_)))])
    return e, n_, s


def near_points(curve, rng, k=400, spread=6.0):
    """Random points within `spread` m of the curve (inside its evolute's reach on every curve here)."""
    e, n, _ = polyline(curve, n=4001)
    i = rng.integers(0, e.size - 1, k)
    off = rng.uniform(-spread, spread, (2, k))
    return e[i] + off[0], n[i] + off[1]


def wrap(a):
    return (a + np.pi) % (2 * np.pi) - np.pi


@pytest.mark.parametrize("curve", CURVES, ids=IDS)
def test_gradient_and_hessian_match_finite_differences(curve):
    rng = np.random.default_rng(11)
    x, y = rng.uniform(-70, 70, 300), rng.uniform(-70, 70, 300)
    u = rng.uniform(-6, 6, 300)
    if isinstance(curve, Racetrack):  # keep the central differences on one side of the joins
        c, s = math.cos(curve.rotation_rad), math.sin(curve.rotation_rad)
        xr = c * (x - curve.center_en_m[0]) + s * (y - curve.center_en_m[1])
        keep = np.abs(np.abs(xr) - curve.half_m) > 1e-2
        x, y, u = x[keep], y[keep], u[keep]
    h = 1e-4
    ev = curve.evaluate(x, y, u)

    def phi(xx, yy):
        return curve.evaluate(xx, yy, u).phi

    np.testing.assert_allclose(ev.gx, (phi(x + h, y) - phi(x - h, y)) / (2 * h), rtol=1e-7, atol=1e-6)
    np.testing.assert_allclose(ev.gy, (phi(x, y + h) - phi(x, y - h)) / (2 * h), rtol=1e-7, atol=1e-6)
    ex, ey = curve.evaluate(x + h, y, u), curve.evaluate(x - h, y, u)
    fx, fy = curve.evaluate(x, y + h, u), curve.evaluate(x, y - h, u)
    hxx = np.broadcast_to(ev.hxx, x.shape)
    np.testing.assert_allclose(hxx, (ex.gx - ey.gx) / (2 * h), atol=1e-6)
    np.testing.assert_allclose(np.broadcast_to(ev.hxy, x.shape), (ex.gy - ey.gy) / (2 * h), atol=1e-6)
    np.testing.assert_allclose(np.broadcast_to(ev.hxy, x.shape), (fx.gx - fy.gx) / (2 * h), atol=1e-6)
    np.testing.assert_allclose(np.broadcast_to(ev.hyy, x.shape), (fx.gy - fy.gy) / (2 * h), atol=1e-6)


def test_racetrack_phi_is_c1_at_the_joins_and_its_hessian_steps_with_the_curvature():
    rt = Racetrack((0.0, 0.0), 20.0, 40.0, 0.0)
    y = np.array([-26.0, -20.0, 3.0, 20.0, 25.0])
    for x_join in (20.0, -20.0):
        step = 1e-9 * np.sign(x_join)
        inner, outer = rt.evaluate(np.full(5, x_join - step), y), rt.evaluate(np.full(5, x_join + step), y)
        np.testing.assert_allclose([inner.phi, inner.gx, inner.gy], [outer.phi, outer.gx, outer.gy], atol=1e-7)
        # straights: 2 n n^T with n north; half circles: 2 I (the circle's)
        np.testing.assert_array_equal([inner.hxx, inner.hxy, inner.hyy], [np.zeros(5), np.zeros(5), np.full(5, 2.0)])
        np.testing.assert_array_equal([outer.hxx, outer.hxy, outer.hyy],
                                      [np.full(5, 2.0), np.zeros(5), np.full(5, 2.0)])
    # with no straights it is the circle, value for value
    circle, disc = Circle((1.0, -2.0), 30.0), Racetrack((1.0, -2.0), 30.0, 0.0, 0.7)
    x, yy = np.random.default_rng(2).uniform(-60, 60, (2, 50))
    np.testing.assert_allclose(disc.evaluate(x, yy, 3.0).phi, circle.evaluate(x, yy, 3.0).phi, rtol=1e-12, atol=1e-9)


@pytest.mark.parametrize("curve", CURVES, ids=IDS)
@pytest.mark.parametrize("u", [-5.0, 0.0, 4.0])
def test_points_lie_on_the_shifted_level_set(curve, u):
    e, n = curve.points(721, u)
    np.testing.assert_allclose(curve.evaluate(e, n, u).phi, 0.0, atol=1e-8)
    np.testing.assert_allclose(curve.distance_m(e, n, u), 0.0, atol=1e-9)
    assert e[0] == pytest.approx(e[-1]) and n[0] == pytest.approx(n[-1])


@pytest.mark.parametrize("curve", CURVES, ids=IDS)
def test_length_and_its_rate_match_the_polyline(curve):
    for u in (-5.0, 0.0, 5.0):
        assert curve.length_m(u) == pytest.approx(polyline(curve, u)[2][-1], rel=1e-9)
    rate = (polyline(curve, 0.1)[2][-1] - polyline(curve, -0.1)[2][-1]) / 0.2  # error L"' h^2 / 6 ~ 1e-8
    assert curve.length_rate() == pytest.approx(rate, rel=1e-6)
    assert curve.gain_scale() == pytest.approx(2 * math.pi / rate, rel=1e-6)
    assert curve.equivalent_radius_m() == pytest.approx(curve.length_m() / (2 * math.pi), rel=1e-12)


def test_ellipse_length_against_ramanujan_and_parallel_curves_gain_nothing():
    # Ramanujan's second approximation: relative error ~3e-10 at b/a = 0.5
    a, b = 40.0, 20.0
    hh = ((a - b) / (a + b)) ** 2
    ram = math.pi * (a + b) * (1 + 3 * hh / (10 + math.sqrt(4 - 3 * hh)))
    assert Ellipse((0.0, 0.0), a, b).length_m() == pytest.approx(ram, rel=1e-8)
    # circles and racetracks shift by parallel curves: L(u) = L + 2 pi u, the gain is k itself
    assert Circle((0.0, 0.0), 30.0).gain_scale() == 1.0
    assert Racetrack((0.0, 0.0), 25.0, 50.0, 0.3).gain_scale() == 1.0
    assert Ellipse((0.0, 0.0), 30.0, 30.0).gain_scale() == pytest.approx(1.0, abs=1e-9)


@pytest.mark.parametrize("curve", CURVES, ids=IDS)
def test_phase_and_distance_are_those_of_the_nearest_point(curve):
    """2 pi s / L and the signed distance, against a brute-force nearest vertex of a 1 mm polyline."""
    rng = np.random.default_rng(5)
    x, y = near_points(curve, rng)
    e, n, s = polyline(curve)
    d, k = cKDTree(np.column_stack([e, n])).query(np.column_stack([x, y]))
    L = s[-1]
    np.testing.assert_allclose(wrap(curve.phase_rad(x, y) - 2 * np.pi * s[k] / L), 0.0, atol=2e-4)
    sign = np.sign(curve.evaluate(x, y).phi)
    np.testing.assert_allclose(curve.distance_m(x, y), sign * d, atol=1e-3)
    # the phase is wrapped to one turn
    assert np.all(np.abs(curve.phase_rad(x, y)) <= np.pi + 1e-12)


@pytest.mark.parametrize("curve", CURVES[1:], ids=IDS[1:])
def test_distance_deep_inside_and_far_outside(curve):
    """Points on the axes inside the evolute and far out: the nearest point is still found."""
    c, s = math.cos(curve.rotation_rad), math.sin(curve.rotation_rad)
    local = np.array([[0.0, 0.0], [3.0, 0.0], [-4.0, 0.0], [0.0, 2.0], [150.0, 0.0], [0.0, -120.0], [80.0, 90.0]])
    x = curve.center_en_m[0] + c * local[:, 0] - s * local[:, 1]
    y = curve.center_en_m[1] + s * local[:, 0] + c * local[:, 1]
    e, n, _ = polyline(curve)
    d, _ = cKDTree(np.column_stack([e, n])).query(np.column_stack([x, y]))
    np.testing.assert_allclose(np.abs(curve.distance_m(x, y)), d, atol=1e-3)


def test_circle_phase_is_the_polar_angle_exactly():
    c = Circle((5.0, -3.0), 30.0)
    x, y = np.random.default_rng(1).uniform(-80, 80, (2, 1000))
    np.testing.assert_array_equal(c.phase_rad(x, y), np.arctan2(y + 3.0, x - 5.0))


@pytest.mark.parametrize("curve", CURVES, ids=IDS)
def test_phase_origin_is_on_the_local_x_axis_and_grows_counter_clockwise(curve):
    e, n = curve.points(3601)
    th = curve.phase_rad(e, n)
    assert th[0] == pytest.approx(0.0, abs=1e-9)
    step = wrap(np.diff(th))
    assert np.all(step > 0.0)  # points() runs counter-clockwise; so does the phase
    assert np.sum(step) == pytest.approx(2 * np.pi, rel=1e-9)


@pytest.mark.parametrize("curve", CURVES, ids=IDS)
def test_params_round_trip(curve):
    assert curve_from_params(curve.params()) == curve

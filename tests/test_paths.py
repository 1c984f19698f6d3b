"""Parametric paths and the singularity-free field (autopilot.paths, autopilot.gvf_parametric)."""

import math

import numpy as np
import pytest

from autopilot.gvf_parametric import ParametricParams, field
from autopilot.paths import PATHS, build_path, distance_m, nearest_w, path_from_params

KEYS = {
    "circle": {"radius_m": 30.0},
    "ellipse": {"a_m": 45.0, "b_m": 32.0},
    "figure8": {"a_m": 80.0, "b_m": 40.0},
    "trefoil": {"ring_m": 50.0, "lobe_m": 30.0},
    "lissajous3d": {"a_m": 70.0, "b_m": 40.0, "c_m": 10.0, "nx": 1, "ny": 2, "nz": 1, "phase_x_deg": 90.0,
                    "phase_y_deg": 90.0, "phase_z_deg": 0.0},
    "ellipse3d": {"a_m": 60.0, "b_m": 40.0, "tilt_deg": 15.0},
}


def all_paths():
    for name in PATHS:
        for arc in (False, True):
            yield name, arc, build_path(name, (12.0, -7.0), math.radians(30.0), 80.0, KEYS[name], arc)


@pytest.mark.parametrize("name,arc,path", list(all_paths()), ids=lambda x: str(x) if not hasattr(x, "evaluate") else "")
def test_derivatives_match_finite_differences(name, arc, path):
    w = np.linspace(-7.0, 7.0, 41)
    h = 1e-5
    f0, f1, f2 = path.evaluate(w)
    fp, fm = path.evaluate(w + h)[0], path.evaluate(w - h)[0]
    np.testing.assert_allclose((fp - fm) / (2 * h), f1, atol=2e-5 * np.abs(f1).max())
    d1p, d1m = path.evaluate(w + h)[1], path.evaluate(w - h)[1]
    np.testing.assert_allclose((d1p - d1m) / (2 * h), f2, atol=2e-5 * np.abs(f2).max())
    np.testing.assert_allclose(path.evaluate(w + 2 * math.pi)[0], f0, atol=1e-9)  # closes after 2 pi


def test_arc_length_has_constant_speed_and_known_lengths():
    circle = build_path("circle", (0.0, 0.0), 0.0, 0.0, {"radius_m": 30.0}, True)
    assert circle.length_m() == pytest.approx(2 * math.pi * 30.0, rel=1e-12)
    # the ellipse's perimeter by Ramanujan's second formula (error ~ 1e-9 relative at this aspect)
    a, b = 45.0, 32.0
    hh = ((a - b) / (a + b)) ** 2
    ram = math.pi * (a + b) * (1 + 3 * hh / (10 + math.sqrt(4 - 3 * hh)))
    ell = build_path("ellipse", (0.0, 0.0), 0.3, 0.0, {"a_m": a, "b_m": b}, True)
    assert ell.length_m() == pytest.approx(ram, rel=1e-8)
    for name, arc, path in all_paths():
        if arc:
            w = np.linspace(0, 2 * math.pi, 301)
            speed = np.sqrt(np.sum(path.evaluate(w)[1][: path.dims] ** 2, axis=0))
            np.testing.assert_allclose(speed, path.length_m() / (2 * math.pi), rtol=1e-9)


def test_params_round_trip():
    for name, arc, path in all_paths():
        again = path_from_params(path.params())
        w = np.linspace(0, 6, 7)
        np.testing.assert_array_equal(again.evaluate(w)[0], path.evaluate(w)[0])


def test_nearest_point_and_distance():
    path = build_path("circle", (5.0, 5.0), 0.0, 0.0, {"radius_m": 30.0}, False)
    d, dh, du = distance_m(path, np.array([5.0 + 40.0, 5.0]), np.array([5.0, 5.0 + 10.0]))
    np.testing.assert_allclose(d, [10.0, 20.0], atol=1e-9)
    w = nearest_w(path, np.array([5.0 + 40.0 * math.cos(1.0)]), np.array([5.0 + 40.0 * math.sin(1.0)]))
    assert w[0] == pytest.approx(1.0, abs=1e-9)


@pytest.mark.parametrize("name", list(PATHS))
def test_field_has_no_singular_point_on_a_dense_grid(name):
    """|chi| is bounded away from zero on a grid around the path and over w (the paper's Theorem: chi_w
    alone is s (1 + |f'|^2 / l^2) where the other components vanish)."""
    path = build_path(name, (0.0, 0.0), 0.4, 50.0, KEYS[name], False)
    p = ParametricParams(k_per_m=0.05, scale_m=path.length_m() / (2 * math.pi), kd=0.6, max_bank_rad=0.7, direction=1)
    g = np.linspace(-150.0, 150.0, 41)
    ws = np.linspace(0.0, 2 * math.pi, 37)
    e, n, w = (a.ravel() for a in np.meshgrid(g, g, ws))
    up = np.full(e.shape, 50.0) + 10.0 * np.sin(3 * w)
    chi = np.stack(field(path, w, e, n, up, p))
    # the lower bound from the components: where chi_h is small, chi_w is near s (1 + |f'|^2 / l^2) >= 1
    assert np.min(np.linalg.norm(chi, axis=0)) > 0.5

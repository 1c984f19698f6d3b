"""The unicycle fleet against analytic truth: turn radius, wind drift, roll lag, bank clamp."""

import math

import numpy as np
import pytest

from fdm.earth import G0_MPS2 as G_MPS2
from fdm.kinematic import KinematicFleet, KinematicParams


def fit_circle(x, y):
    """Least-squares circle (algebraic fit): centre and radius."""
    A = np.column_stack([x, y, np.ones_like(x)])
    b = x * x + y * y
    c = np.linalg.lstsq(A, b, rcond=None)[0]
    xc, yc = c[0] / 2, c[1] / 2
    return xc, yc, math.sqrt(c[2] + xc * xc + yc * yc)


@pytest.mark.parametrize("bank_deg", [10.0, 22.3, 35.0, -30.0])
@pytest.mark.parametrize("dt", [0.01, 0.1, 0.5])
def test_steady_turn_radius_is_v2_over_g_tan_phi(bank_deg, dt):
    V = 11.0
    phi = math.radians(bank_deg)
    fleet = KinematicFleet(KinematicParams(max_bank_rad=math.radians(60)), [0.0], [0.0], [50.0], [0.3], V)
    xs, ys = [], []
    for _ in range(int(40 / dt)):
        fleet.step(np.array([phi]), dt)
        xs.append(fleet.east_m[0])
        ys.append(fleet.north_m[0])
    _, _, r = fit_circle(np.array(xs), np.array(ys))
    assert r == pytest.approx(V**2 / (G_MPS2 * math.tan(abs(phi))), rel=1e-9)


@pytest.mark.parametrize("bank_deg", [20.0, -20.0])
def test_right_bank_turns_clockwise(bank_deg):
    phi, V, dt = math.radians(bank_deg), 11.0, 0.1
    fleet = KinematicFleet(KinematicParams(max_bank_rad=1.0), [0.0], [0.0], [0.0], [0.3], V)
    fleet.step(np.array([phi]), dt)
    assert fleet.heading_rad[0] - 0.3 == pytest.approx(-9.80665 * math.tan(phi) / V * dt, rel=1e-12)


def test_straight_flight_drifts_with_the_wind():
    V, w = 11.0, (2.5, -4.0)
    heading = np.array([0.0, 1.0, 2.5, -2.0])
    fleet = KinematicFleet(
        KinematicParams(max_bank_rad=0.7, wind_en_mps=w), np.zeros(4), np.zeros(4), np.full(4, 30.0), heading, V
    )
    T, dt = 37.0, 0.05
    for _ in range(int(round(T / dt))):
        fleet.step(np.zeros(4), dt)
    np.testing.assert_allclose(fleet.east_m, (V * np.cos(heading) + w[0]) * T, rtol=0, atol=1e-9)
    np.testing.assert_allclose(fleet.north_m, (V * np.sin(heading) + w[1]) * T, rtol=0, atol=1e-9)
    st = fleet.state()
    np.testing.assert_allclose(st.groundspeed_mps, np.hypot(V * np.cos(heading) + w[0], V * np.sin(heading) + w[1]))
    np.testing.assert_allclose(st.up_m, 30.0)


def test_roll_lag_is_first_order_and_bank_is_clamped():
    tau, dt = 0.4, 0.01
    fleet = KinematicFleet(KinematicParams(max_bank_rad=math.radians(40), roll_tau_s=tau), [0.0], [0.0], [0.0], [0.0], 11.0)
    cmd = np.array([math.radians(70)])  # beyond the clamp
    for k in range(1, 201):
        fleet.step(cmd, dt)
        expected = math.radians(40) * (1 - math.exp(-k * dt / tau))
        assert fleet.bank_rad[0] == pytest.approx(expected, rel=1e-12)


def test_rejects_nonpositive_airspeed():
    with pytest.raises(ValueError):
        KinematicFleet(KinematicParams(max_bank_rad=0.7), [0.0], [0.0], [0.0], [0.0], 0.0)

"""Trim of the JSBSim wing against physics: flying a trim stays steady, the power drawn is
what the model's drag implies through independently computed efficiencies, the propeller
obeys its UIUC coefficients, and the linear model predicts the nonlinear motion."""

import math

import numpy as np
import pytest
from scipy.linalg import expm

from fdm.battery import esc_efficiency
from fdm.jsbsim_wing import JSBSimWing, WingInit, WingParams
from fdm.linmodel import modes, state_matrix
from fdm.trim import trim_level, wing_init

# APC 8x6E, UIUC Propeller Data Site (aircraft/SOURCES.md), typed here as the truth the JSBSim
# propeller file must reproduce.
J = [0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.55, 0.6, 0.65, 0.7, 0.75, 0.8, 0.85, 0.9, 0.95]
CT = [0.116, 0.1167, 0.1154, 0.1079, 0.0995, 0.0901, 0.0794, 0.0647, 0.055, 0.045, 0.0387,
      0.0301, 0.0187, 0.0092, -0.0009]
CP = [0.0755, 0.074, 0.0706, 0.0703, 0.0696, 0.069, 0.0655, 0.0582, 0.0527, 0.0468, 0.0427,
      0.0374, 0.0302, 0.0239, 0.0164]
D = 8 * 0.0254
KV_RAD = 1100 * 2 * math.pi / 60  # rad/s per V
RM, I0 = 0.16, 0.4


@pytest.fixture(scope="module")
def wing():
    return JSBSimWing(WingParams(), WingInit(soc=0.5), seed=0)


@pytest.fixture(scope="module")
def cruise(wing):
    return trim_level(wing, 11.0)


@pytest.mark.parametrize("v", [9.0, 11.0, 13.0, 15.0])
def test_trim_converges_and_balances_forces(wing, v):
    tp = trim_level(wing, v)
    assert tp.residual < 1e-8
    w = 0.799 * 9.80665
    # Level flight: lift + thrust's vertical part carry the weight; thrust balances drag.
    assert tp.lift_n + tp.thrust_n * math.sin(tp.alpha_rad) == pytest.approx(w, rel=2e-3)
    assert tp.thrust_n * math.cos(tp.alpha_rad) == pytest.approx(tp.drag_n, rel=2e-3)
    assert 0.0 < tp.throttle < 1.0 and abs(tp.elevator) < 1.0


def test_flying_the_trim_is_steady(cruise):
    w = JSBSimWing(WingParams(), wing_init(cruise, soc=0.5), seed=0)
    w.step(int(10.0 / w.dt_s))
    s = w.state()
    # 10 s is long enough to show a bad trim (the spiral, doubling in 30 s, moves the bank 0.1 deg).
    assert abs(s.up_m - 100.0) < 0.1
    assert abs(s.airspeed_mps - 11.0) < 0.02
    assert abs(s.roll_rad - cruise.bank_rad) < math.radians(0.1)
    assert s.current_a == pytest.approx(cruise.battery_current_a, rel=0.01)


def test_power_is_what_the_drag_implies(cruise):
    # Efficiencies computed here from the UIUC table and the 3-constant motor equations, not
    # read from JSBSim: drag x V / (eta_prop eta_motor eta_esc) + avionics = power drawn.
    n = cruise.rpm / 60.0
    j = 11.0 * math.cos(cruise.alpha_rad) / (n * D)
    eta_p = j * np.interp(j, J, CT) / np.interp(j, J, CP)
    omega = cruise.rpm * 2 * math.pi / 60
    q_shaft = cruise.shaft_power_w / omega  # shaft torque
    i_m = q_shaft * KV_RAD + I0
    eta_m = q_shaft * omega / (i_m * (i_m * RM + omega / KV_RAD))
    p = WingParams()
    implied = cruise.drag_n * 11.0 / (eta_p * eta_m * esc_efficiency(cruise.throttle)) + p.avionics_power_w
    assert cruise.power_w == pytest.approx(implied, rel=0.02)
    assert 22.0 <= cruise.power_w <= 50.0


def test_shaft_power_and_thrust_follow_uiuc(wing, cruise):
    rho = wing.air_density()
    n = cruise.rpm / 60.0
    j = 11.0 * math.cos(cruise.alpha_rad) * math.cos(cruise.beta_rad) / (n * D)
    assert cruise.shaft_power_w == pytest.approx(np.interp(j, J, CP) * rho * n**3 * D**5, rel=1e-3)
    assert cruise.thrust_n == pytest.approx(np.interp(j, J, CT) * rho * n**2 * D**4, rel=1e-3)


def test_modes_stable_but_slow_spiral(wing, cruise):
    ms = {m.name: m for m in modes(state_matrix(wing, cruise))}
    assert set(ms) == {"short_period", "phugoid", "dutch_roll", "roll", "spiral"}
    for name in ("short_period", "phugoid", "dutch_roll", "roll"):
        assert ms[name].real < 0.0, name
    # Spiral: stable, or divergent no faster than MIL-F-8785C Level 3 (time to double >= 4 s).
    assert ms["spiral"].real < math.log(2) / 4.0
    assert ms["short_period"].imag > ms["phugoid"].imag > 0.0


def test_linear_model_predicts_spiral_divergence(wing, cruise):
    a = state_matrix(wing, cruise)
    x0 = np.zeros(8)
    x0[6] = math.radians(1.0)
    # over the spiral's doubling time (13.4 s on the derived wing, 30 s on the Zagi-data wing it flew
    # before), far longer than the dutch roll's transient takes to decay. Measured: the flown bank
    # 1.58 deg against 1.60 predicted; the error grows with the bank (3 % at 2.3 deg after 21 s, 5 % at
    # 3.4 deg after 30 s) as the motion leaves the trim the model is linear about.
    spiral = {m.name: m for m in modes(a)}["spiral"].real
    assert spiral > 0.0  # divergent, so the comparison is not between two decays to zero
    horizon = math.log(2.0) / spiral
    pred = expm(a * horizon) @ x0
    init = WingInit(airspeed_mps=11.0, alpha_rad=cruise.alpha_rad, beta_rad=cruise.beta_rad,
                    roll_rad=cruise.bank_rad + math.radians(1.0), elevator=cruise.elevator,
                    aileron=cruise.aileron, throttle=cruise.throttle, soc=0.5,
                    battery_current_a=cruise.battery_current_a)
    w = JSBSimWing(WingParams(), init, seed=0)
    w.step(int(round(horizon / w.dt_s)))
    dphi = w.state().roll_rad - cruise.bank_rad
    assert dphi == pytest.approx(pred[6], rel=0.05)
    assert dphi > math.radians(1.3)  # it did diverge (1 deg -> 1.58): the comparison is not between two zeros


def test_flown_cruise_draws_the_trimmed_power(cruise):
    # The report's endurance integrates the pack at the trimmed power; pinned here: a 60 s
    # JSBSim cruise on the trim draws that energy (current integrated step by step).
    w = JSBSimWing(WingParams(), wing_init(cruise, soc=0.5), seed=0)
    w.step(int(60.0 / w.dt_s))
    s = w.state()
    assert s.energy_drawn_j == pytest.approx(cruise.power_w * 60.0, rel=0.01)
    assert s.charge_drawn_c == pytest.approx(cruise.battery_current_a * 60.0, rel=0.01)

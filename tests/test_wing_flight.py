"""Closed-form checks of the JSBSim wing in flight: the IMAV circle's radius, drift in a
steady wind, reproducible turbulence, and ground-strike detection."""

import math
from dataclasses import replace

import numpy as np
import pytest

from pathlib import Path

from experiments.apps.aircraft_report import fly_turn
from fdm.earth import G0_MPS2 as G0
from fdm.jsbsim_wing import DEFAULT_AIRCRAFT_DIR, JSBSimWing, Turbulence, WingInit, WingParams
from fdm.trim import trim_level, trim_turn, wing_init

CONFIGS = Path(__file__).resolve().parents[1] / "experiments" / "configs"


@pytest.fixture(scope="module")
def cruise():
    return trim_level(JSBSimWing(WingParams(), WingInit(soc=0.5), seed=0), 11.0)


def _cruise_init(tp, **kw):
    return replace(wing_init(tp, soc=0.5), **kw)


def _banked_lift_radius(v, bank_rad, pitch_rad, alpha_rad, thrust_n, mass_kg=0.799):
    """Radius of a level turn without a rudder: the lift banks by mu, sin(mu) = sin(phi) cos(theta), and
    the inclined thrust carries T sin(alpha) of the weight, R = V^2 / (g tan mu) W / (W - T sin alpha)."""
    mu = math.asin(math.sin(bank_rad) * math.cos(pitch_rad))
    w = mass_kg * G0
    return v * v / (G0 * math.tan(mu)) * w / (w - thrust_n * math.sin(alpha_rad))


@pytest.mark.parametrize("model", ["wing15", "wing15_zagi"])
def test_imav_circle_radius_clockwise(model):
    # 11 m/s at 22.3 deg bank (V^2 / (g tan phi) = 30 m), flown for one revolution in JSBSim on the
    # trimmed controls: the trim's own radius V / psi_dot within 0.5 %, the banked-lift geometry within
    # 2 % (the side force of the sideslip aside), level.
    t = fly_turn(model, DEFAULT_AIRCRAFT_DIR, math.radians(22.3))
    assert t["radius_m"] == pytest.approx(t["trim_radius_m"], rel=0.005)
    assert t["radius_m"] == pytest.approx(_banked_lift_radius(
        t["mean_speed_mps"], math.radians(t["mean_bank_deg"]), math.radians(t["pitch_deg"]),
        math.radians(t["alpha_deg"]), t["thrust_n"]), rel=0.02)
    assert t["mean_bank_deg"] == pytest.approx(22.3, abs=0.2)
    assert abs(t["height_change_m"]) < 0.5


@pytest.mark.parametrize("model", ["wing15", "wing15_zagi"])
def test_turn_trim_radius_is_the_banked_lift_one(model):
    # The trim solves the turn rate; the radius V / psidot must match the banked-lift geometry up to the
    # side force of the (small) sideslip.
    tt = trim_turn(JSBSimWing(WingParams(model=model), WingInit(soc=0.5), seed=0), 11.0, math.radians(22.3))
    assert tt.turn_radius_m == pytest.approx(
        _banked_lift_radius(11.0, tt.bank_rad, tt.pitch_rad, tt.alpha_rad, tt.thrust_n), rel=0.02)
    assert abs(tt.beta_rad) < math.radians(1.0)


@pytest.mark.parametrize("wind", [(3.0, -2.0, 0.0), (-4.0, 0.0, 0.0), (0.0, 5.0, 0.0)])
def test_drift_in_steady_wind_is_wind_times_time(cruise, wind):
    # Same air-relative start (same heading); a uniform wind only adds wind x t to the track.
    # JSBSim's Earth rotates: the Coriolis acceleration of the extra ground speed, 2 Omega |w|,
    # displaces the track by at most Omega |w| t^2 (1 cm for 3.6 m/s over 10 s): the bound.
    init = _cruise_init(cruise, heading_rad=0.3)
    calm = JSBSimWing(WingParams(), init, seed=0)
    windy = JSBSimWing(WingParams(), init, seed=0, wind_enu_mps=wind)
    n = int(10.0 / calm.dt_s)
    calm.step(n)
    windy.step(n)
    a, b = calm.state(), windy.state()
    t = a.time_s
    assert t == pytest.approx(10.0)
    d = np.array([b.east_m - a.east_m, b.north_m - a.north_m, b.up_m - a.up_m])
    bound = 7.292115e-5 * np.linalg.norm(wind) * t**2
    assert np.abs(d - np.array(wind) * t).max() < bound
    assert b.airspeed_mps == pytest.approx(a.airspeed_mps, abs=2e-3)


def test_updraft_lifts_the_track(cruise):
    # ENU sign check: wind_u > 0 is an updraft and carries the aircraft up by w t. The rise
    # takes it into thinner air (ISA: -0.01 % density per metre), which changes the trim a
    # little: 1 % of the rise covers that; the horizontal track is unchanged.
    init = _cruise_init(cruise, heading_rad=0.3)
    calm = JSBSimWing(WingParams(), init, seed=0)
    up = JSBSimWing(WingParams(), init, seed=0, wind_enu_mps=(0.0, 0.0, 0.5))
    calm.step(1200)
    up.step(1200)
    a, b = calm.state(), up.state()
    assert b.up_m - a.up_m == pytest.approx(0.5 * a.time_s, rel=0.01)
    assert math.hypot(b.east_m - a.east_m, b.north_m - a.north_m) < 0.05


def test_course_is_held_in_crosswind_at_start(cruise):
    # The initial heading is solved from the wind triangle so the ground track is the course.
    w = JSBSimWing(WingParams(), _cruise_init(cruise, course_rad=math.radians(60.0)), seed=0,
                   wind_enu_mps=(0.0, -4.0, 0.0))
    s = w.state()
    assert s.course_rad == pytest.approx(math.radians(60.0), abs=1e-6)
    assert s.airspeed_mps == pytest.approx(11.0, rel=1e-6)


def _turbulent_track(seed, cruise, n=1200):
    w = JSBSimWing(WingParams(), _cruise_init(cruise), seed=seed,
                   turbulence=Turbulence(windspeed_20ft_mps=6.0, severity=4))
    out = []
    for _ in range(n // 60):
        w.step(60)
        s = w.state()
        out.append((s.east_m, s.north_m, s.up_m, s.roll_rad))
    return np.array(out)


def test_same_seed_same_turbulent_trajectory(cruise):
    a = _turbulent_track(7, cruise)
    b = _turbulent_track(7, cruise)
    c = _turbulent_track(8, cruise)
    assert np.array_equal(a, b)
    assert np.max(np.abs(a - c)[:, :3]) > 0.05
    calm = JSBSimWing(WingParams(), _cruise_init(cruise), seed=7)
    calm.step(1200)
    s = calm.state()
    # turbulence does something: the turbulent run leaves the calm track
    assert np.hypot(a[-1, 0] - s.east_m, a[-1, 2] - s.up_m) > 0.05


def test_ground_strike_is_detected():
    w = JSBSimWing(WingParams(), WingInit(up_m=3.0, alpha_rad=0.05, flight_path_rad=-0.35,
                                          throttle=0.0), seed=0)
    assert not w.state().ground_strike
    hit_at = None
    for k in range(240):
        w.step(1)
        s = w.state()
        if s.ground_strike:
            hit_at = s
            break
    assert hit_at is not None
    # Contact when the lowest point, the nose skid 0.376 m ahead of and 0.03 m under the CG,
    # reaches the ground: its height from the state is zero within one step of descent.
    th = hit_at.pitch_rad
    nose_up_m = hit_at.up_m + 0.376 * math.sin(th) - 0.03 * math.cos(th)
    assert nose_up_m == pytest.approx(0.0, abs=abs(hit_at.vel_u_mps) * w.dt_s + 0.01)
    assert hit_at.ground_contact


def test_regression_run_ic_wind_history(cruise):
    # run_ic evaluates without the wind and seeds JSBSim's Adams-Bashforth history with that
    # derivative; the adapter re-evaluates and Euler-steps first. Pinned: after one step the
    # air-relative state in a 4 m/s crosswind equals the calm one (it was off by 4e-3 rad alpha).
    init = _cruise_init(cruise, heading_rad=0.0)
    calm = JSBSimWing(WingParams(), init, seed=0)
    windy = JSBSimWing(WingParams(), init, seed=0, wind_enu_mps=(0.0, 4.0, 1.0))
    for w in (calm, windy):
        assert w.state().airspeed_mps == pytest.approx(11.0, abs=1e-9)  # t = 0 is fresh too
        w.step(1)
    a, b = calm.state(), windy.state()
    assert b.alpha_rad == pytest.approx(a.alpha_rad, abs=1e-6)
    assert b.airspeed_mps == pytest.approx(a.airspeed_mps, abs=1e-5)
    assert b.q_radps == pytest.approx(a.q_radps, abs=1e-6)


def test_regression_no_throttle_step_spike():
    # The simple <electric_engine> gives an unbounded torque at zero rpm on a throttle step
    # (JSBSim #333, #1269). The brushless motor must not: from rest, full throttle, the thrust
    # rises without overshooting its settled value.
    w = JSBSimWing(WingParams(), WingInit(airspeed_mps=0.0, alpha_rad=0.0, up_m=0.5, soc=1.0,
                                          settle_s=0.0), seed=0)
    w.hold_down(True)
    w.set_controls(0.0, 0.0, 1.0)
    thrust = []
    for _ in range(240):
        w.step(1)
        thrust.append(w.state().thrust_n)
    assert max(thrust) <= thrust[-1] * 1.02
    assert thrust[0] < 0.1 * thrust[-1]


def test_jsbsim_seed_follows_the_aircraft_id_not_its_place_in_the_list():
    # JSBSim's own turbulence draws from each wing's seed: aircraft 1 keeps its gusts when the
    # fleet is listed in another order (as its GPS, airspeed and sensor-noise streams do).
    from experiments.simulation.config import load_config
    from experiments.simulation.vehicles import SixDofVehicles

    over = ["model=jsbsim", "wind.turbulence.source=jsbsim", "wind.turbulence.correlation=independent"]
    seeds = []
    for order in ("1,2,3", "3,1,2"):
        cfg = load_config(CONFIGS / "imav2017.yaml", over)
        by_id = {a.id: a for a in cfg.aircraft}
        cfg = cfg.model_copy(update={"aircraft": [by_id[int(k)] for k in order.split(",")]})
        veh = SixDofVehicles(cfg)
        seeds.append({a.id: w.seed for a, w in zip(cfg.aircraft, veh.wings)})
    assert seeds[0] == seeds[1]
    assert len(set(seeds[0].values())) == 3

"""Fast 6-DOF checks (a few seconds, not marked slow): control polarity of the JSBSim wing flown by the
Python autopilot, the designed gains reaching the loops they were designed for, and the bank step's
overshoot and settling against the design.

Sign conventions (fdm/jsbsim_wing.py, autopilot/loops.py): bank and roll rate p positive right wing
down, pitch and q positive nose up; elevon positions positive trailing edge up. mix_elevons gives
left = elevator - aileron, right = elevator + aileron: a positive aileron raises the right elevon's
trailing edge (less lift on the right wing) and lowers the left one's, so the aircraft rolls right.
"""

import math
from dataclasses import fields

import numpy as np
import pytest

from autopilot.design import DesignTargets, PlantCoefficients, closed_loop_bank_step, design_gains
from autopilot.loops import Autopilot, Gains
from experiments.simulation.config import load_config

from .conftest import CONFIGS

# coefficients of the form the wing's linear model gives (11 m/s trim), as in tests/test_autopilot.py
COEFFS = PlantCoefficients(11.0, 9.4, 31.5, 2.4, 94.7, 23.8, 0.47, 10.5, 0.083, 0.50, 0.46, 0.083)


@pytest.fixture(scope="module")
def cfg():
    return load_config(CONFIGS / "imav2017.yaml", ["model=jsbsim"])


def _fly(cfg, bank_rad, seconds, dalt_m=0.0):
    """A fresh 6-DOF fleet (the trim and design are cached per process) flown for `seconds` with a bank
    command and an altitude setpoint `dalt_m` above the start: per control tick, (p, q, roll, pitch,
    left elevon, right elevon) of every aircraft (ticks x aircraft x 6)."""
    from experiments.simulation.vehicles import SixDofVehicles

    v = SixDofVehicles(cfg)
    alt = np.array([a.alt_m for a in cfg.aircraft]) + dalt_m
    speed = np.array([a.airspeed_mps for a in cfg.aircraft])
    out = []
    for _ in range(int(round(seconds / v.dt_s))):
        v.step(np.full(v.n, bank_rad), alt, speed)
        row = []
        for w in v.wings:
            s = w.state()
            row.append((s.p_radps, s.q_radps, s.roll_rad, s.pitch_rad, s.elevon_left_rad, s.elevon_right_rad))
        out.append(row)
    return v, np.array(out)


# --- polarity ----------------------------------------------------------------------------------

def _trim_and_design(cfg):
    """(trim, coefficients, gains, targets) of aircraft 0 as SixDofVehicles gets them (cached per process)."""
    from experiments.simulation.vehicles.design_cache import trimmed_design

    a, o, j = cfg.aircraft[0], cfg.origin, cfg.jsbsim
    targets = DesignTargets(**cfg.autopilot.design_targets(), control_period_s=1.0 / j.control_rate_hz)
    return (*trimmed_design(j.aircraft, j.pack, a.airspeed_mps, (o.lat_deg, o.lon_deg, o.alt_m), targets), targets)


def test_bare_wing_elevon_polarity(cfg):
    """Without the autopilot: right elevon trailing edge up, left down rolls right (p > 0); both up
    pitches nose up (q > 0). 0.25 s from a trimmed start, against the same start with the trim held."""
    from fdm.jsbsim_wing import GeodeticOrigin, JSBSimWing, WingParams
    from fdm.trim import wing_init

    tp = _trim_and_design(cfg)[0]
    o = cfg.origin
    params = WingParams(model=cfg.jsbsim.aircraft, pack=cfg.jsbsim.pack, origin=GeodeticOrigin(o.lat_deg, o.lon_deg,
                                                                                                 o.alt_m))

    def fly(d_elevator, d_aileron):
        w = JSBSimWing(params, wing_init(tp), seed=0)
        w.set_controls(tp.elevator + d_elevator, tp.aileron + d_aileron, tp.throttle)
        w.step(int(round(0.25 / w.dt_s)))
        return w.state()

    ref, roll, pitch = fly(0.0, 0.0), fly(0.0, 0.1), fly(0.1, 0.0)
    assert roll.p_radps - ref.p_radps > 0.3 and roll.roll_rad > ref.roll_rad  # rolls right
    assert roll.elevon_right_rad > roll.elevon_left_rad  # right trailing edge up
    assert pitch.q_radps - ref.q_radps > 0.3 and pitch.pitch_rad > ref.pitch_rad  # nose up
    assert min(pitch.elevon_left_rad, pitch.elevon_right_rad) > max(ref.elevon_left_rad, ref.elevon_right_rad)


@pytest.mark.parametrize("sign", [1.0, -1.0])
def test_bank_command_rolls_the_6dof_wing_its_way(cfg, sign):
    """One second of the fleet under the autopilot after a 20 deg bank command: every aircraft rolls
    the commanded way from the first tenths of a second (p of that sign, the elevon on the raised side
    of the roll below the other), and is near the commanded bank at 1 s."""
    _, x = _fly(cfg, sign * math.radians(20.0), 1.0)
    early = x[3:12]  # 0.05-0.2 s: the roll-in, before any overshoot comes back
    assert np.all(sign * early[:, :, 0].mean(axis=0) > 1.0)  # rad/s: a brisk roll the commanded way
    assert np.all(sign * (early[:, :, 5] - early[:, :, 4]).mean(axis=0) > 0.0)  # right minus left elevon
    assert np.all(np.abs(x[-1, :, 2] - sign * math.radians(20.0)) < math.radians(3.0))


def test_climb_command_pitches_the_6dof_wing_nose_up(cfg):
    """One second after a 10 m altitude step, paired with a run holding the altitude (same seed, so the
    same sensor noise): the nose comes up (q, pitch above the reference) on both elevons raised."""
    _, ref = _fly(cfg, 0.0, 1.0)
    _, up = _fly(cfg, 0.0, 1.0, dalt_m=10.0)
    d = up - ref
    assert np.all(d[6:30, :, 1].mean(axis=0) > 0.02)  # q, rad/s, over 0.1-0.5 s
    assert np.all(d[-1, :, 3] > math.radians(1.0))  # pitch, 1 s after the step
    assert np.all(d[2:12, :, 4].mean(axis=0) > 0.0) and np.all(d[2:12, :, 5].mean(axis=0) > 0.0)


# --- the designed gains reach their loops --------------------------------------------------------

def _loop_gains(ap: Autopilot) -> dict:
    out = {"roll_kp": ap.roll.pi.kp, "roll_ki": ap.roll.pi.ki, "roll_kd": ap.roll.kd,
           "pitch_kp": ap.pitch.pi.kp, "pitch_ki": ap.pitch.pi.ki, "pitch_kd": ap.pitch.kd,
           "alt_kp": ap.alt.pi.kp, "alt_ki": ap.alt.pi.ki, "alt_kd": ap.alt.kd,
           "speed_kp": ap.speed.kp, "speed_ki": ap.speed.ki}
    if ap.tecs is not None:
        out["tecs_balance_kp"] = ap.tecs.balance.kp
    return out


def test_autopilot_loops_fly_the_gains_they_are_given():
    # every gain a distinct number, so that a gain scaled, or landing in another loop, shows
    base = design_gains(COEFFS)
    names = [f.name for f in fields(Gains) if f.name.endswith(("_kp", "_ki", "_kd"))]
    g = Gains(**{**{f.name: getattr(base, f.name) for f in fields(Gains)},
                 **{n: 0.1 + 0.37 * k for k, n in enumerate(names)}})
    ap = Autopilot(g, math.radians(30.0))
    assert _loop_gains(ap) == {n: getattr(g, n) for n in _loop_gains(ap)}
    assert ap.g is g and ap.yaw_washout.tau == g.yaw_washout_s


@pytest.mark.parametrize("vertical", ["tecs", "classic"])
def test_6dof_autopilots_fly_the_design_of_their_wing(cfg, vertical):
    """The gains in each aircraft's loops are the design's for its trimmed linear model, recomputed here
    from the coefficients with the configured targets (not read back from the vehicles)."""
    from experiments.simulation.vehicles import SixDofVehicles

    cfg = cfg.model_copy(update={"autopilot": cfg.autopilot.model_copy(update={"vertical": vertical})})
    v = SixDofVehicles(cfg)
    assert len({a.airspeed_mps for a in cfg.aircraft}) == 1  # one trim for the fleet
    _, coeffs, _, targets = _trim_and_design(cfg)
    g = design_gains(coeffs, targets)
    for ap in v.autopilots:
        flown = _loop_gains(ap)
        assert flown == {n: getattr(g, n) for n in flown}
        assert (ap.tecs is not None) == (vertical == "tecs")
        if ap.tecs is not None:
            assert ap.tecs.k_h == targets.altitude_wn and ap.tecs.k_v == targets.speed_wn
        # and the design is the one stated: the reduced roll loop at roll_wn, roll_zeta
        assert coeffs.a_phi2 * g.roll_kp == pytest.approx(targets.roll_wn**2, rel=1e-12)
        assert coeffs.a_phi1 + coeffs.a_phi2 * g.roll_kd == pytest.approx(2 * targets.roll_zeta * targets.roll_wn,
                                                                          rel=1e-12)


# --- the bank step against the design ------------------------------------------------------------

def _step_metrics(t, phi, target, band):
    """(overshoot as a fraction of the step, settling time into +-band of target, None if never)."""
    bad = np.flatnonzero(np.abs(phi - target) > band)
    settle = 0.0 if bad.size == 0 else (t[bad[-1] + 1] if bad[-1] + 1 < t.size else None)
    return (phi.max() - target) / target, settle


def test_reduced_roll_loop_step_is_the_designed_damping_and_bandwidth():
    """The Autopilot's roll loop on the plant it was designed for, phi / da = a2 / (s (s + a1)), ticking
    at 5 kHz (the tick's delay 0.1 ms, negligible at 16 rad/s): its 2 deg bank step is the closed loop
    that the targets alone define, wn^2 s + f wn^3 over s^3 + 2 zeta wn s^2 + wn^2 s + f wn^3 (f the
    integral fraction; derivative on the measured rate, so no zero from it). That truth overshoots by
    15.6 % (the integral's zero at -f wn) and settles into +-2 % in 1.34 s. Bounds: overshoot within 0.2 %
    of the step, settling within 2 %, the history within 0.5 % of the step (the 5 kHz tick's residue is
    far below them); the same loop at 1.5x its roll gain overshoots 14.2 % and settles in 1.26 s."""
    from scipy.linalg import expm
    from scipy.signal import lti

    t_ = DesignTargets()
    g = design_gains(COEFFS, t_)
    a1, a2 = COEFFS.a_phi1, COEFFS.a_phi2
    dt, seconds, step = 2e-4, 1.5, math.radians(2.0)
    n = int(round(seconds / dt))
    # exact zero-order-hold plant over a tick: x = (phi, p)
    m = np.zeros((3, 3))
    m[0, 1], m[1, 1], m[1, 2] = 1.0, -a1, a2
    e = expm(m * dt)
    ad, bd = e[:2, :2], e[:2, 2]
    ap = Autopilot(g, math.radians(30.0))
    x = np.zeros(2)
    phi = np.empty(n)
    for k in range(n):
        _, aileron, _ = ap.update(dt, step, 100.0, 11.0, x[0], g.pitch_trim_rad, x[1], 0.0, 0.0, 100.0, 11.0)
        assert abs(aileron) < 1.0  # linear: never saturated
        x = ad @ x + bd * aileron
        phi[k] = x[0]
    t = dt * np.arange(1, n + 1)
    wn, z, f = t_.roll_wn, t_.roll_zeta, t_.roll_ki_fraction
    _, truth = lti([wn**2, f * wn**3], [1.0, 2 * z * wn, wn**2, f * wn**3]).step(T=t)
    truth *= step
    os, settle = _step_metrics(t, phi, step, 0.02 * step)
    os_true, settle_true = _step_metrics(t, truth, step, 0.02 * step)
    assert os == pytest.approx(os_true, abs=0.002)
    assert settle == pytest.approx(settle_true, rel=0.02)
    assert np.max(np.abs(phi - truth)) < 0.005 * step


@pytest.fixture(scope="module")
def linear_bank_step(cfg):
    """The design's prediction of the 6-DOF bank step: the full linear model of the trimmed wing with the
    designed roll and pitch loops closed as the autopilot runs them (autopilot.design.closed_loop_bank_step),
    each elevon's large-throw loss read back from the model (fdm.linmodel.elevon_effectiveness)."""
    from fdm.jsbsim_wing import GeodeticOrigin, JSBSimWing, WingInit, WingParams
    from fdm.linmodel import control_matrix, elevon_effectiveness, state_matrix
    from fdm.trim import trim_level

    a, o, j = cfg.aircraft[0], cfg.origin, cfg.jsbsim
    origin = (o.lat_deg, o.lon_deg, o.alt_m)
    g = _trim_and_design(cfg)[2]
    wing = JSBSimWing(WingParams(model=j.aircraft, pack=j.pack, origin=GeodeticOrigin(*origin)), WingInit(), seed=1)
    tp = trim_level(wing, a.airspeed_mps)
    A, B = state_matrix(wing, tp), control_matrix(wing, tp)
    dt = cfg.step_s
    n = int(round(2.0 / dt))
    substeps = int(round(j.fdm_rate_hz / j.control_rate_hz))
    return dt * np.arange(1, n + 1), closed_loop_bank_step(A, B, g, math.radians(20.0), dt, n, substeps,
                                                           effectiveness=elevon_effectiveness(wing, tp))


def test_6dof_bank_step_is_the_designed_closed_loop(cfg, linear_bank_step):
    """20 deg bank step, 2 s, the three aircraft of imav2017 (their own sensor noise each), against the
    design's prediction (the fixture: 3.07 deg overshoot, into +-2 deg by 0.35 s).

    Measured on the derived wing (5 seeds x 3 aircraft, 15 steps, designed gains): the 6-DOF overshoots
    the prediction by 1.85 deg (std 0.18, range 1.34-2.06: the sideslip of a 20 deg step is not small),
    that excess is its largest departure from the predicted history, and the three aircraft's mean
    settles into +-2 deg in 0.416 s (std 0.002). With the roll loop at 1.5x its gain (the prediction
    kept at the designed gains) the excess is 1.13-1.43 deg and the departure 2.46-2.77 deg (6 steps).
    Without the large-throw loss in the prediction the departure is 3.49-3.64 deg. Bounds: the excess
    within 3 std of its mean, the departure below 2.3 deg (between the designed gains' largest and the
    1.5x gains' smallest), the mean settling below 0.45 s (four ticks above the measured mean)."""
    t, lin = linear_bank_step
    bank = math.radians(20.0)
    _, x = _fly(cfg, bank, 2.0)
    phi = x[:, :, 2]
    os_lin = math.degrees(lin.max() - bank)
    settles = []
    for i in range(phi.shape[1]):
        excess = math.degrees(phi[:, i].max() - bank) - os_lin
        assert abs(excess - 1.85) < 3 * 0.18, (i, excess)
        assert math.degrees(np.max(np.abs(phi[:, i] - lin))) < 2.3, i
        _, settle = _step_metrics(t, phi[:, i], bank, math.radians(2.0))
        assert settle is not None, i
        settles.append(settle)
    assert np.mean(settles) < 0.45, settles

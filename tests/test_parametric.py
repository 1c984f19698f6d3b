"""The parametric field flown (autopilot.gvf_parametric on the unicycle of fdm.kinematic), the kinematic
vertical channel, the coordination on w (law cpf) on board and in the runs (issue 19)."""

import math

import numpy as np
import pytest

from autopilot.gvf_parametric import ParametricParams, commands, speed_ratio
from autopilot.paths import build_path, distance_m
from experiments.simulation.config import ConfigError, parse_config
from experiments.simulation.vehicles.kinematic import VerticalChannel
from fdm.kinematic import KinematicFleet, KinematicParams
from formation.consensus import RadiusConsensus
from formation.laws import LAWS, LawSettings
from formation.node import FormationNode, NodeSettings, OwnSense
from tests.test_paths import KEYS

V = 11.0


def fly(path, starts, seconds=100.0, dt=0.05):
    """Unicycles on the field of `path` from starts [(east, north, up, heading)]: final (3-D) distances."""
    e, nn, up, hd = (np.array(c, dtype=float) for c in zip(*starts))
    fleet = KinematicFleet(KinematicParams(max_bank_rad=math.radians(40.0)), e, nn, up, hd, V)
    vertical = VerticalChannel(fleet.up_m, 0.6, 2.5, 1.0, dt) if path.dims == 3 else None
    p = ParametricParams(k_per_m=0.05, scale_m=path.length_m() / (2 * math.pi), kd=0.6,
                         max_bank_rad=math.radians(40.0), direction=1, altitude_gain=0.6)
    from autopilot.paths import nearest_w
    w = nearest_w(path, fleet.east_m, fleet.north_m, fleet.up_m)
    for _ in range(int(seconds / dt)):
        st = fleet.state()
        cmd = commands(path, w, st.east_m, st.north_m, st.up_m, st.vel_e_mps, st.vel_n_mps, p)
        w = w + cmd.w_rate * dt
        fleet.step(cmd.bank_rad, dt)
        if vertical is not None:
            vertical.step(cmd.alt_sp_m)
    return distance_m(path, fleet.east_m, fleet.north_m, fleet.up_m if path.dims == 3 else None)


@pytest.mark.parametrize("name", list(KEYS))
def test_every_path_is_reached_from_the_crossing_the_centre_and_far_outside(name):
    """From the path's self-intersection (or a point on it), its centre and 300 m out, every aircraft ends on
    the path (within 1 m; 3-D: with its altitude)."""
    path = build_path(name, (20.0, -10.0), 0.3, 50.0, KEYS[name], False)
    on = path.evaluate(np.array([0.0]))[0][:, 0]  # figure8: f(0) is its crossing
    if name == "trefoil":  # a crossing of the trefoil: the w pair of equal points, found on a grid
        w = np.linspace(0, 2 * math.pi, 4001)[:-1]
        f = path.evaluate(w)[0]
        d = np.hypot(f[0][:, None] - f[0][None, :], f[1][:, None] - f[1][None, :])
        far = np.abs(((w[:, None] - w[None, :]) + math.pi) % (2 * math.pi) - math.pi) > 0.5
        i, _ = np.unravel_index(np.argmin(np.where(far, d, np.inf)), d.shape)
        on = f[:, i]
    starts = [(on[0], on[1], 50.0 if path.dims == 2 else on[2], 1.0), (20.0, -10.0, 45.0, 2.5),
              (320.0, -10.0, 70.0, 0.0), (20.0, 290.0, 30.0, -2.0)]
    d, dh, dv = fly(path, starts)
    assert np.all(d < 1.0), d


def test_vertical_channel_is_the_exact_first_order_climb():
    """Saturated climb command c from rest: h(t) = h0 + c t - c tau (1 - e^(-t/tau)), h_dot = c (1 - e^(-t/tau))."""
    up = np.array([50.0, 50.0])
    ch = VerticalChannel(up, 0.6, 2.5, 1.0, 0.02)
    for _ in range(150):
        ch.step(np.array([500.0, -500.0]))
    t = 3.0
    expect = 2.5 * t - 2.5 * (1.0 - math.exp(-t))
    np.testing.assert_allclose(up, [50.0 + expect, 50.0 - expect], rtol=1e-12)
    np.testing.assert_allclose(ch.climb_mps, [2.5 * (1 - math.exp(-t)), -2.5 * (1 - math.exp(-t))], rtol=1e-12)
    # unsaturated: h_sp - h decays as the second-order step of k_h and tau (poles of tau s^2 + s + k_h)
    up[:] = 0.0
    ch.climb_mps[:] = 0.0
    for _ in range(1500):
        ch.step(np.array([1.0, 1.0]))
    assert abs(up[0] - 1.0) < 1e-3


def test_speed_ratio_slows_the_aircraft_ahead_in_either_direction():
    assert speed_ratio(0.1, 1, 0.2) == pytest.approx(0.9) and speed_ratio(-0.1, -1, 0.2) == pytest.approx(0.9)
    assert speed_ratio(0.5, 1, 0.2) == pytest.approx(0.8) and speed_ratio(-0.5, 1, 0.2) == pytest.approx(1.2)


def test_cpf_node_sends_its_w_and_gets_the_matrix_forms_term():
    """Three nodes with their own w: each one's coordination term is the matrix form's, and what it sends is
    its own w (on the air: wrapped and quantised)."""
    law = LAWS["cpf"](LawSettings(1, 1.0, 0.5))
    edges, z = [(0, 1), (1, 2)], [2 * math.pi / 3, 2 * math.pi / 3]
    matrix = RadiusConsensus(edges, 3, z, 1.0, 0.5, 1, law=law)
    w = np.array([7.0, 4.95, 2.80])  # unwrapped, more than a lap: the law wraps each edge's error
    settings = NodeSettings((0.0, 0.0), 30.0, 1, 1.0, 0.5, predict_phase=False, law=law)
    neighbours = {0: {1: z[0]}, 1: {0: -z[0], 2: z[1]}, 2: {1: -z[1]}}
    for k in range(3):
        node = FormationNode(k, settings, neighbours[k])
        for j in neighbours[k]:
            row = node.table[j]
            row.theta_rad, row.stamp_s, row.received_s = float(w[j]), 0.0, 0.0
        out = node.periodic(0.0, OwnSense(1e3, -1e3, 0.0, True, 11.0, w=float(w[k]), w_rate=0.14))
        assert out.u_r_m == matrix.radius_correction(w)[k]
        assert [m.theta_rad for m in out.outbox] == [float(w[k])] * len(neighbours[k])
    e = w[0] - w[1] - z[0]
    assert matrix.radius_correction(w)[0] == pytest.approx(max(-0.5, min(0.5, e)))


BASE = {"name": "p", "duration_s": 10.0, "aircraft": [{"id": 1, "east_m": 0, "north_m": 0, "alt_m": 50,
                                                         "course_deg": 0, "airspeed_mps": 11}]}


@pytest.mark.parametrize("changes,message", [
    ({"trajectory": {"type": "figure8", "params": {"a_m": 80, "b_m": 40}}},
     "trajectory.type: figure8 is a parametric path: set guidance.field parametric"),
    ({"trajectory": {"type": "racetrack", "radius_m": 20, "straight_m": 30}, "guidance": {"field": "parametric"}},
     "trajectory.type: racetrack has no parametric form"),
    ({"trajectory": {"type": "lissajous3d", "params": dict(KEYS["lissajous3d"])}, "guidance": {"field": "parametric"}},
     "trajectory.alt_m: required field is missing (type lissajous3d is a 3-D path)"),
    ({"trajectory": {"type": "lissajous3d", "alt_m": 50, "params": {**KEYS["lissajous3d"], "nz": 1.5}},
      "guidance": {"field": "parametric"}}, "trajectory.params.nz: a whole number >= 1"),
    ({"trajectory": {"type": "figure8", "params": {"a_m": 80}}, "guidance": {"field": "parametric"}},
     "trajectory.b_m: required field is missing (type figure8)"),
    ({"trajectory": {"type": "circle", "radius_m": 30}, "guidance": {"field": "parametric"},
      "formation": {"law": "paper", "graph": {"edges": [[1, 2]]}}}, "formation.law: paper corrects a radius"),
    ({"trajectory": {"type": "circle", "radius_m": 30}, "formation": {"law": "cpf", "graph": {"edges": [[1, 2]]}}},
     "formation.law: cpf coordinates the virtual coordinate w: set guidance.field parametric"),
])
def test_bad_parametric_configs_are_one_line(changes, message):
    data = {**BASE, **changes}
    if "formation" in changes:
        data["aircraft"] = BASE["aircraft"] + [{**BASE["aircraft"][0], "id": 2, "east_m": 20}]
    with pytest.raises(ConfigError) as err:
        parse_config(data)
    assert str(err.value).startswith(message) and "\n" not in str(err.value)


def _summary(config, *overrides):
    from experiments.analysis.metrics import summarize
    from experiments.simulation import load_config, simulate
    from tests.results_digest import CONFIGS

    cfg = load_config(CONFIGS / f"{config}.yaml", list(overrides))
    return summarize(simulate(cfg).dataset, cfg.formation.max_radius_change_m, cfg.formation.gain_m_per_rad)


def test_figure8_reaches_the_path_and_its_spacing_within_90_s_on_the_kinematic_model():
    """Issue 19's target: 3 aircraft on the figure of eight, path error <= 2 m and every edge's w error
    <= 0.05 rad within 90 s of engage, to the end of the run (measured: 39.4 s, docs/paths.md)."""
    s = _summary("figure8")
    assert s["path_and_coordination_time_s"] is not None and s["path_and_coordination_time_s"] <= 90.0
    assert s["path_error_max_last_third_m"] <= 2.0 and max(map(abs, s["coordination_error_final_rad"])) <= 0.05
    assert s["crossings_en_m"] and math.hypot(*s["crossings_en_m"][0]) < 1e-6  # the crossing is the centre


@pytest.mark.slow
def test_lissajous3d_holds_the_paths_altitude_on_the_6dof_wing():
    """Issue 19's target: the wing holds the 3-D Lissajous path's altitude within 3 m (from engage on, here over
    the first 60 s after it; measured 0.8 m over the last third of the full run, docs/paths.md)."""
    s = _summary("lissajous3d", "model=jsbsim", "duration_s=80")
    assert s["status"] == "ok" and s["vertical_within_3m_time_s"] is not None and s["vertical_within_3m_time_s"] <= 0.0 + 1e-9
    assert s["path_error_vertical_max_after_engage_m"] <= 3.0

"""The formation on an ellipse and a racetrack: arc-length phases, spacing by arc length, rates, metrics."""

import json
import math

import numpy as np
import pytest
from scipy.spatial import cKDTree

from autopilot.curves import Ellipse, Racetrack
from autopilot.gvf import GVFParams, gvf_bank
from experiments.apps.cli import main
from experiments.simulation.config import ConfigError, TrajectoryConfig, load_config, parse_config
from experiments.analysis.export import kml_text
from experiments.analysis.metrics import summarize
from experiments.analysis.outputs import read_dataset
from experiments.simulation.runner import simulate
from fdm.kinematic import KinematicFleet, KinematicParams
from formation.node import FormationNode, Kind, Message, NodeSettings, OwnSense

from .conftest import CONFIGS

SCENARIOS = ["imav2017_ellipse", "imav2017_racetrack"]
OFFSETS = {"rendezvous": [0.0, 0.0], "splay": [120.0, 120.0]}


def arc_positions(curve, east, north):
    """Arc length (m, counter-clockwise from the curve's origin) of the nearest point of a 1 mm polyline:
    an implementation of the projection independent of the curve's own phase_rad."""
    e, n = curve.points(200_001)
    s = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(e), np.diff(n)))])
    d, k = cKDTree(np.column_stack([e, n])).query(np.column_stack([east, north]))
    return s[k], d, s[-1]


def _check_formation(cfg, ds, s, z_deg):
    curve = cfg.trajectory.curve()
    assert s["status"] == "ok"
    assert s["convergence_time_s"] is not None and s["convergence_time_s"] <= 90.0
    assert s["final_phase_error_max_rad"] <= cfg.formation.convergence_tol_rad
    assert not s["left_area"]
    # within 3 m of the commanded curve, and of the nominal one (u_r has gone back to ~0)
    assert s["final_curve_error_max_m"] < 3.0
    sigma, dist, L = arc_positions(curve, ds.east_m.values[-1], ds.north_m.values[-1])
    assert np.max(dist) < 3.0
    assert L == pytest.approx(s["curve_length_m"], rel=1e-8)
    # spaced by arc length: sigma_i - sigma_j = z* L / 2 pi within 2 % of the lap (edges 1-2, 2-3)
    for (i, j), z in zip([(0, 1), (1, 2)], z_deg):
        gap = (sigma[i] - sigma[j] - z / 360.0 * L + L / 2) % L - L / 2
        assert abs(gap) < 0.02 * L, (i, j, gap)
    # the logged phase is the curve's arc-length phase of the true position
    np.testing.assert_allclose(ds.phase_rad.values, curve.phase_rad(ds.east_m.values, ds.north_m.values))
    assert s["final_radius_error_max_m"] is None  # no radius on these curves


@pytest.mark.parametrize("offsets", list(OFFSETS))
@pytest.mark.parametrize("name", SCENARIOS)
def test_curve_scenarios_converge_spaced_by_arc_length_kinematic(name, offsets):
    cfg = load_config(CONFIGS / f"{name}.yaml", [f"formation.graph.desired_phase_deg={OFFSETS[offsets]}"])
    ds = simulate(cfg).dataset
    s = summarize(ds, cfg.formation.max_radius_change_m, cfg.formation.gain_m_per_rad)
    _check_formation(cfg, ds, s, OFFSETS[offsets])


# wing15_zagi with the gains it flew with (configs/imav2017_zagi.yaml)
ZAGI = ["jsbsim.aircraft=wing15_zagi", "autopilot.roll_wn=10", "autopilot.max_elevator=1", "guidance.kd=0.8",
        "autopilot.yaw_damper_fraction=0"]
# The racetrack config flies the yaw damper (autopilot.yaw_damper_fraction 0.5): without it the default
# wing missed the 90 s bar, 95-112 s rendezvous and 109-128 s splay over seeds 2017, 1, 2 (each of the four
# curvature steps a lap threw the rudderless wing into its lightly damped dutch roll, and the edge error
# rippled at the tolerance); with it 73.5-79.7 s and 56.2-62.2 s over seeds 2017, 1, 2, 3. wing15_zagi, as
# it flew (no damper), is held to the same bar.
SIXDOF_CASES = [
    pytest.param("imav2017_ellipse", [], id="ellipse"),
    pytest.param("imav2017_racetrack", [], id="racetrack"),
    pytest.param("imav2017_racetrack", ZAGI, id="racetrack-wing15_zagi"),
]


@pytest.mark.slow
@pytest.mark.parametrize("offsets", list(OFFSETS))
@pytest.mark.parametrize("name, wing", SIXDOF_CASES)
def test_curve_scenarios_converge_spaced_by_arc_length_sixdof(name, wing, offsets):
    cfg = load_config(CONFIGS / f"{name}.yaml",
                      [f"formation.graph.desired_phase_deg={OFFSETS[offsets]}", "model=jsbsim", *wing])
    ds = simulate(cfg).dataset
    s = summarize(ds, cfg.formation.max_radius_change_m, cfg.formation.gain_m_per_rad)
    _check_formation(cfg, ds, s, OFFSETS[offsets])


def _on_curve(curve, aircraft_id, theta, direction, alt_m):
    """A config entry on the curve at the arc-length phase theta, flying along it."""
    e, n = curve.points(40_001)
    s = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(e), np.diff(n)))])
    k = min(max(int(np.searchsorted(s, (theta % (2 * math.pi)) / (2 * math.pi) * s[-1])), 1), s.size - 1)
    te, tn = e[k] - e[k - 1], n[k] - n[k - 1]
    if direction == "cw":
        te, tn = -te, -tn
    return {"id": aircraft_id, "east_m": float(e[k]), "north_m": float(n[k]), "alt_m": alt_m,
            "course_deg": 90.0 - math.degrees(math.atan2(tn, te)), "airspeed_mps": 11.0}


TRAJECTORIES = {
    "ellipse": {"type": "ellipse", "semi_axes_m": [45.0, 30.0], "rotation_deg": 30.0},
    "racetrack": {"type": "racetrack", "radius_m": 25.0, "straight_m": 50.0, "rotation_deg": 30.0},
}


@pytest.mark.parametrize("kind", list(TRAJECTORIES))
@pytest.mark.parametrize("direction", ["cw", "ccw"])
def test_measured_rates_match_the_linearisation_on_curves(kind, direction):
    """z~_dot = -(V k / R^2) B^T B z~ with R = L / 2 pi, once k is scaled by 2 pi / (dL/du).

    Slow formation (k = 2 m/rad), matrix form, aircraft on the curve. As on the circle, the guidance's lag
    (tau ~ 2.5 s) speeds the loop up by ~(1 + tau rate): +4 % and +11 % on the ellipse (measured +3 % and
    +11-16 %). On the racetrack u changes the phase rate on the half circles only (the straights of a
    parallel curve are as long as the nominal ones), so each aircraft's coupling comes in steps twice a lap
    (23 s) and, the aircraft being at different places, the steps mix the two modes: the slow mode keeps the
    linear rate on average (measured -5 to +2 %; sampled once a lap, -4 to +7 % over two sets of starts),
    the fast one is fed by the slow one and scatters (-16 to +19 % here; down to -46 % from other starts).
    """
    traj = {**TRAJECTORIES[kind], "direction": direction}
    curve = TrajectoryConfig(**traj).curve()
    cfg = parse_config({
        "name": "linear", "duration_s": 150.0, "dt_s": 0.02, "log_dt_s": 0.1, "trajectory": traj,
        "guidance": {"ke": 1e-3, "kd": 1.0, "max_bank_deg": 40},
        "formation": {"mode": "matrix", "engage_s": 0.0, "gain_m_per_rad": 2.0, "max_radius_change_m": 8.0,
                      "period_s": 0.1, "graph": {"edges": [[1, 2], [2, 3]]}},
        "sensors": {"navigation": "truth"},  # the law's linearisation, on ideal navigation (as on the circle)
        "aircraft": [_on_curve(curve, i + 1, th, direction, 40.0 + 10 * i) for i, th in enumerate([0.3, 0.0, -0.1])],
    })
    s = summarize(simulate(cfg).dataset, 8.0, 2.0)
    R = curve.length_m() / (2 * math.pi)
    pred, meas = np.array(s["predicted_rates"]), np.array(s["measured_rates"], dtype=float)
    np.testing.assert_allclose(pred, [11.0 * 2.0 / R**2, 3 * 11.0 * 2.0 / R**2])
    if kind == "ellipse":
        assert meas[0] == pytest.approx(pred[0], rel=0.06)
        assert meas[1] == pytest.approx(pred[1], rel=0.2)
        assert np.all(meas >= pred)
    else:
        assert meas[0] == pytest.approx(pred[0], rel=0.08)
        assert meas[1] == pytest.approx(pred[1], rel=0.25)


def test_arc_length_phase_advances_uniformly_where_the_polar_angle_does_not():
    """At constant speed on the ellipse theta = 2 pi s / L moves at -s 2 pi V / L; atan2 does not."""
    ell = Ellipse((4.0, -3.0), 45.0, 25.0, 0.5)
    s_dir = 1
    e0, n0 = ell.points(5)
    fleet = KinematicFleet(KinematicParams(max_bank_rad=math.radians(45)), [e0[0]], [n0[0]], [0.0],
                           [0.5 - math.pi / 2], 11.0)
    p = GVFParams(ke=1e-3, kd=1.0, max_bank_rad=math.radians(45), direction=s_dir)
    dt, phase, polar, t = 0.02, [], [], []
    for k in range(int(60 / dt)):
        st = fleet.state()
        if k * dt >= 20.0:
            phase.append(ell.phase_rad(st.east_m, st.north_m)[0])
            polar.append(math.atan2(st.north_m[0] + 3.0, st.east_m[0] - 4.0))
            t.append(k * dt)
        fleet.step(gvf_bank(ell.evaluate(st.east_m, st.north_m), st.vel_e_mps, st.vel_n_mps, p), dt)
    t = np.array(t)
    for series, uniform in ((phase, True), (polar, False)):
        y = np.unwrap(series)
        slope, icpt = np.polyfit(t, y, 1)
        resid = np.max(np.abs(y - (slope * t + icpt)))
        if uniform:
            assert slope == pytest.approx(-s_dir * 2 * math.pi * 11.0 / ell.length_m(), rel=2e-3)
            assert resid < 0.01
        else:
            assert resid > 0.1


def test_node_on_a_curve_takes_its_phase_from_its_fix_and_predicts_at_2_pi_v_over_l():
    rt = Racetrack((0.0, 0.0), 25.0, 50.0, 0.3)
    s_dir, k, V = 1, 10.0, 11.0
    st = NodeSettings(center_en_m=(0.0, 0.0), radius_m=rt.equivalent_radius_m(), direction=s_dir, gain_m_per_rad=k,
                      max_radius_change_m=50.0, curve=rt, phase_rate="still_air")
    node = FormationNode(1, st, {2: 0.0})
    e, n = rt.points(9)
    node.receive(Message(2, 1, Kind.THETA, stamp_s=9.5, theta_rad=0.4), now_s=9.6)
    out = node.periodic(10.0, OwnSense(float(e[2]), float(n[2]), fix_time_s=9.8, fix=True, airspeed_mps=V))
    theta_i = float(rt.phase_rad(e[2], n[2]))
    assert node.theta_rad == pytest.approx(theta_i, abs=1e-12)
    rate = -s_dir * 2 * math.pi * V / rt.length_m()
    err = (theta_i + rate * 0.2 - (0.4 + rate * 0.5) + math.pi) % (2 * math.pi) - math.pi
    assert out.u_r_m == pytest.approx(-s_dir * k * err, rel=1e-12)
    assert out.outbox[0].theta_rad == pytest.approx(theta_i, abs=1e-12)


def test_a_curve_run_writes_curve_metrics_plots_and_exports(tmp_path):
    out = tmp_path / "run"
    assert main(["run", str(CONFIGS / "imav2017_racetrack.yaml"), "--out", str(out), "--quiet",
                 "--set", "duration_s=40"]) == 0
    s = json.loads((out / "summary.json").read_text())
    assert s["curve_type"] == "racetrack" and s["curve_length_m"] == pytest.approx(2 * math.pi * 25 + 100)
    assert s["final_radius_error_max_m"] is None and s["final_curve_error_max_m"] is not None
    arc = s["final_phase_error_max_rad"] * s["curve_length_m"] / (2 * math.pi)
    assert s["final_phase_error_max_m"] == pytest.approx(arc)
    assert (out / "plots" / "curve_error.png").stat().st_size > 0
    assert "<name>target racetrack</name>" in kml_text(read_dataset(out / "timeseries.nc"))


@pytest.mark.parametrize("override, needle", [
    (["trajectory.type=ellipse", "trajectory.semi_axes_m=[40,25]"], "trajectory.radius_m: not used by type ellipse"),
    (["trajectory.type=racetrack"], "trajectory.straight_m: required field is missing (type racetrack)"),
    (["trajectory.type=racetrack", "trajectory.straight_m=40", "formation.max_radius_change_m=30"],
     "formation.max_radius_change_m: must be under 30 m"),
])
def test_curve_config_errors_name_the_field(override, needle):
    with pytest.raises(ConfigError) as err:
        load_config(CONFIGS / "imav2017.yaml", override)
    assert str(err.value).startswith(needle)
    assert "\n" not in str(err.value)


@pytest.mark.parametrize("name", SCENARIOS)
def test_ideal_radio_matches_the_matrix_form_on_curves(name):
    """As on the circle: no loss, no latency, exact GPS every tick, one-tick task and guidance; the nodes'
    arc-length phases from their fixes (and their 2 pi V / L prediction) reproduce the oracle's.

    What remains is the one tick a message takes. The prediction advances it at the nominal 2 pi V / L,
    but on a shifted level set the projection moves faster or slower where the curve bends (r / (r + u)
    on the racetrack's half circles: 1.47 on the innermost, u = -8 m). Measured: ellipse 1.4e-3 rad and
    0.04 m; racetrack 7.1e-3 rad and 0.24 m, which shrink to 8e-4 rad and 0.06 m with max_radius_change_m
    = 4 m and grow to 9e-3 rad and 1.9 m without the prediction.
    """
    ideal = ["formation.period_s=0.02", "guidance.rate_hz=50.0", "duration_s=100",
             "network={latency_s: 0.0, jitter_s: 0.0, loss: 0.0, max_rate_hz: 1000.0}",
             "gps={rate_hz: 50.0, noise_m: 0.0, latency_s: 0.0, velocity_noise_mps: 0.0}",
             "formation.graph.desired_phase_deg=[120,120]"]
    dist = simulate(load_config(CONFIGS / f"{name}.yaml", [*ideal, "formation.mode=distributed"])).dataset
    mat = simulate(load_config(CONFIGS / f"{name}.yaml", [*ideal, "formation.mode=matrix"])).dataset
    assert np.max(np.abs(dist.edge_error_rad.values - mat.edge_error_rad.values)) < 1e-2
    assert np.max(np.hypot(dist.east_m - mat.east_m, dist.north_m - mat.north_m)) < 0.4
    assert np.max(np.abs(dist.edge_error_rad.values[-1])) < 1e-3


def test_node_on_a_curve_measures_its_own_phase_rate_from_its_gps_velocity():
    """The sender-rate prediction on a curve: a fix moving along the racetrack at V advances at 2 pi V / L."""
    rt = Racetrack((0.0, 0.0), 25.0, 50.0, 0.3)
    V = 11.0
    e, n = rt.points(3600)
    for s_dir in (1, -1):
        st = NodeSettings(center_en_m=(0.0, 0.0), radius_m=rt.equivalent_radius_m(), direction=s_dir,
                          gain_m_per_rad=10.0, max_radius_change_m=8.0, curve=rt)
        node = FormationNode(1, st, {})
        for i in (100, 700, 1300, 2500):  # on the half circles and on the straights
            te, tn = e[i + 1] - e[i - 1], n[i + 1] - n[i - 1]  # counter-clockwise tangent
            norm = math.hypot(te, tn)
            ve, vn = -s_dir * V * te / norm, -s_dir * V * tn / norm
            rate = node.phase_rate_of(float(e[i]), float(n[i]), ve, vn)
            assert rate == pytest.approx(-s_dir * 2 * math.pi * V / rt.length_m(), rel=2e-3)

"""End-to-end runs: the paper's scenarios converge, both directions, outputs complete, determinism."""

import json
import math

import numpy as np
import pytest
import yaml

from autopilot.curves import Circle
from autopilot.gvf import GVFParams, gvf_bank
from experiments.apps.cli import main
from experiments.simulation.config import load_config, parse_config
from experiments.analysis.metrics import summarize
from experiments.analysis.outputs import read_dataset
from experiments.simulation.runner import simulate
from fdm.kinematic import KinematicFleet, KinematicParams
from formation.consensus import RadiusConsensus

from .conftest import CONFIGS, on_circle


# radius error at the end: exact in matrix form; on board, 0.5 m GPS noise makes u_r jitter by
# k * sqrt(2) * 0.5 m / R ~ 0.25 m per edge (0.35 m for the middle aircraft), ~1 m peaks
RADIUS_ERROR_M = {"matrix": 0.1, "distributed": 1.0}


@pytest.mark.parametrize("mode", ["distributed", "matrix"])
@pytest.mark.parametrize("name", ["imav2017", "imav2017_spread"])
@pytest.mark.parametrize("direction", ["cw", "ccw"])
def test_paper_scenarios_converge_inside_the_area(tmp_path, name, direction, mode):
    out = tmp_path / "run"
    # the matrix form is the oracle: true phases, and true navigation (its radius is then exact)
    nav = "truth" if mode == "matrix" else "gps"
    code = main(["run", str(CONFIGS / f"{name}.yaml"), "--out", str(out), "--quiet", "--no-plots",
                 "--set", f"trajectory.direction={direction}", "--set", f"formation.mode={mode}",
                 "--set", f"sensors.navigation={nav}"])
    assert code == 0
    s = json.loads((out / "summary.json").read_text())
    assert s["status"] == "ok"
    assert s["convergence_time_s"] is not None and s["convergence_time_s"] <= 60.0
    assert s["final_phase_error_max_rad"] <= 0.05
    assert not s["left_area"]
    assert s["final_radius_error_max_m"] < RADIUS_ERROR_M[mode]
    # stacked 10 m apart in altitude: a rendezvous never brings them closer than that
    assert s["min_separation_m"] >= 10.0 - 1e-6
    ds = read_dataset(out / "timeseries.nc")
    z_star = np.radians(yaml.safe_load((CONFIGS / f"{name}.yaml").read_text())["formation"]["graph"]["desired_phase_deg"])
    theta = ds.phase_rad.values[-1]
    # the offsets are the configured ones, measured on the raw phases
    np.testing.assert_allclose(np.angle(np.exp(1j * (theta[:-1] - theta[1:] - z_star))), 0.0, atol=0.05)


def test_imav2017_outputs_are_complete(tmp_path):
    out = tmp_path / "run"
    assert main(["run", str(CONFIGS / "imav2017.yaml"), "--out", str(out), "--quiet"]) == 0
    for f in ["config.yaml", "timeseries.nc", "summary.json", "plots/trajectories.png", "plots/phase_errors.png",
              "plots/radius_cmd.png", "plots/bank.png"]:
        assert (out / f).stat().st_size > 0, f
    assert not list(out.rglob(".*.tmp"))  # no temporary files left behind
    ds = read_dataset(out / "timeseries.nc")
    for v in ["east_m", "north_m", "up_m", "course_rad", "bank_rad", "radius_cmd_m", "phase_rad"]:
        assert ds[v].dims == ("time", "aircraft") and "units" in ds[v].attrs
    assert ds.edge_error_rad.dims == ("time", "edge")
    assert ds.attrs["seed"] == 2017 and "git_commit" in ds.attrs and "version_numpy" in ds.attrs
    s = json.loads((out / "summary.json").read_text())
    for key in ["status", "model", "n_aircraft", "duration_s", "convergence_time_s", "final_phase_error_max_rad",
                "final_radius_error_max_m", "max_distance_from_center_m", "left_area", "min_separation_m",
                "predicted_rates", "measured_rates", "wall_time_s", "realtime_factor"]:
        assert key in s, key
    # the resolved config round-trips
    cfg_back = load_config(out / "config.yaml")
    assert cfg_back == load_config(CONFIGS / "imav2017.yaml")
    # phase is atan2(north - c_n, east - c_e)
    np.testing.assert_allclose(ds.phase_rad, np.arctan2(ds.north_m, ds.east_m))


def test_same_config_and_seed_give_identical_results():
    cfg = load_config(CONFIGS / "imav2017.yaml", ["duration_s=40"])
    a, b = simulate(cfg).dataset, simulate(cfg).dataset
    for v in a.data_vars:
        np.testing.assert_array_equal(a[v].values, b[v].values)


def _base(direction, gain, engage=0.0, duration=150.0, period=0.02):
    return {
        "name": "linear", "duration_s": duration, "dt_s": 0.02, "log_dt_s": 0.1,
        "trajectory": {"radius_m": 30.0, "direction": direction},
        "guidance": {"ke": 1e-3, "kd": 1.0, "max_bank_deg": 40},
        "sensors": {"navigation": "truth"},  # the law's linearisation, on ideal navigation (no GPS noise)
        "formation": {"mode": "matrix", "engage_s": engage, "gain_m_per_rad": gain, "max_radius_change_m": 20.0, "period_s": period,
                      "graph": {"edges": [[1, 2], [2, 3]]}},
        "aircraft": [on_circle(1, 0.3, 30.0, direction, alt_m=40), on_circle(2, 0.0, 30.0, direction, alt_m=50),
                     on_circle(3, -0.1, 30.0, direction, alt_m=60)],
    }


@pytest.mark.parametrize("direction", ["cw", "ccw"])
def test_measured_rates_match_the_linearisation_when_the_formation_is_slow(direction):
    """z~_dot = -(V k / R^2) B^T B z~: rates 0.0122 and 0.0367 1/s at k = 1 m/rad.

    The guidance lags the radius command by a few seconds (tau ~ 2.5 s), which speeds the closed loop up
    to first order by a factor (1 + tau rate): ~3 % on the slow mode, ~10 % on the fast one.
    """
    cfg = parse_config(_base(direction, gain=1.0, duration=150.0))
    ds = simulate(cfg).dataset
    s = summarize(ds, 20.0, 1.0)
    pred, meas = np.array(s["predicted_rates"]), np.array(s["measured_rates"], dtype=float)
    np.testing.assert_allclose(pred, [11 / 900, 33 / 900])
    assert meas[0] == pytest.approx(pred[0], rel=0.06)
    assert meas[1] == pytest.approx(pred[1], rel=0.15)
    assert np.all(meas >= pred)  # the lag speeds it up, never slows it


@pytest.mark.parametrize("s", [+1, -1])
def test_eq10_as_printed_only_stabilises_counter_clockwise(s):
    """Regression for the paper's sign slip: u_r = k B z (eq. 10) is our law with s = -1 whatever the travel."""
    R, V, dt = 30.0, 11.0, 0.02
    direction = "cw" if s == 1 else "ccw"
    acs = [on_circle(i, th, R, direction) for i, th in enumerate([0.4, 0.0, -0.3])]
    fleet = KinematicFleet(
        KinematicParams(max_bank_rad=math.radians(40)),
        [a["east_m"] for a in acs], [a["north_m"] for a in acs], [0, 0, 0],
        [math.radians(90 - a["course_deg"]) for a in acs], V,
    )
    gp = GVFParams(ke=1e-3, kd=1.0, max_bank_rad=math.radians(40), direction=s)
    printed = RadiusConsensus([(0, 1), (1, 2)], 3, 0.0, 3.0, 10.0, direction=-1)
    circle = Circle((0.0, 0.0), R)
    err0 = None
    for k in range(int(60 / dt)):
        st = fleet.state()
        theta = np.arctan2(st.north_m, st.east_m)
        if err0 is None:
            err0 = np.max(np.abs(printed.edge_errors(theta)))
        u = printed.radius_correction(theta)
        fleet.step(gvf_bank(circle.evaluate(st.east_m, st.north_m, u), st.vel_e_mps, st.vel_n_mps, gp), dt)
    err = np.max(np.abs(printed.edge_errors(np.arctan2(fleet.north_m, fleet.east_m))))
    if s == -1:
        assert err < 0.2 * err0
    else:
        assert err > 2 * err0


def test_a_diverging_run_stops_with_a_status_and_keeps_its_log(tmp_path, monkeypatch):
    from fdm import kinematic

    real_step = kinematic.KinematicFleet.step
    calls = {"n": 0}

    def failing_step(self, bank, dt):
        calls["n"] += 1
        real_step(self, bank, dt)
        if calls["n"] == 1000:  # t = 20 s
            self.east_m[1] = np.nan

    monkeypatch.setattr(kinematic.KinematicFleet, "step", failing_step)
    out = tmp_path / "run"
    assert main(["run", str(CONFIGS / "imav2017.yaml"), "--out", str(out), "--quiet", "--no-plots"]) == 1
    s = json.loads((out / "summary.json").read_text())
    assert s["status"].startswith("diverged")
    ds = read_dataset(out / "timeseries.nc")
    assert 19.9 < float(ds.time[-1]) <= 20.0 + 1e-9
    assert np.all(np.isfinite(ds.east_m.values[:-1]))

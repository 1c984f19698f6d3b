"""Scale and run control: timing in summary.json, Ctrl-C keeps the log, sizes that cannot run,
names of misspelt keys, runs without a graph, big-fleet rates and plots."""

import json
import shutil
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

from experiments.analysis.outputs import read_dataset

from .conftest import CONFIGS, signal_long_run


def _cli(*args, timeout=120):
    return subprocess.run([sys.executable, "-m", "experiments.apps.cli", *map(str, args)],
                          capture_output=True, text=True, timeout=timeout)


def test_summary_timing_adds_up(tmp_path):
    t0 = time.perf_counter()
    r = _cli("run", CONFIGS / "imav2017.yaml", "--out", tmp_path, "--quiet", "--set", "duration_s=20")
    wall = time.perf_counter() - t0
    assert r.returncode == 0, r.stderr
    s = json.loads((tmp_path / "summary.json").read_text())
    t = s["timing"]
    assert all(t[k] >= 0.0 for k in ("setup_s", "loop_s", "output_s", "netcdf_s", "metrics_s", "plots_s"))
    assert t["setup_s"] + t["loop_s"] == pytest.approx(s["wall_time_s"], rel=1e-9)
    parts = t["dataset_s"] + t["netcdf_s"] + t["metrics_s"] + t["plots_s"]
    assert parts <= t["output_s"]  # output_s is the parts plus the summary writes
    assert t["config_dump_s"] + s["wall_time_s"] + t["output_s"] < wall  # all inside the process's lifetime
    # plots_s times the writing of the figures: the first and the last figure files were completed inside
    # it, so it is at least the spread of their modification times (ns clock; a few tenths of a second
    # for these figures), a bound a zero or misplaced timer fails
    stamps = sorted(p.stat().st_mtime_ns for p in (tmp_path / "plots").glob("*.png"))
    assert len(stamps) >= 5
    assert t["plots_s"] >= (stamps[-1] - stamps[0]) * 1e-9


def test_sigint_keeps_the_log_and_an_interrupted_summary(tmp_path):
    # 1.5 s into the loop an idle machine has flown a few hundred seconds; a loaded one may not have reached
    # the 10 s the log must hold, so the interrupt is tried again later (a fresh run each time)
    for wait_s in (1.5, 5.0, 15.0):
        shutil.rmtree(tmp_path, ignore_errors=True)
        tmp_path.mkdir()
        code, err, out = signal_long_run(tmp_path, signal.SIGINT, wait_s)
        assert code == 130, err
        assert len(err.strip().splitlines()) == 1 and "interrupted" in err
        s = json.loads((out / "summary.json").read_text())
        assert s["status"] == "interrupted"
        ds = read_dataset(out / "timeseries.nc")
        assert ds.attrs["status"] == "interrupted"
        if float(ds.time[-1]) > 10.0:
            break
    # the log so far: whole rows, every sample finite, up to the time the summary reports
    assert 10.0 < float(ds.time[-1]) < 20000.0 and float(ds.time[-1]) == s["duration_s"]
    assert np.all(np.isfinite(ds.east_m.values)) and np.all(np.isfinite(ds.edge_error_rad.values))
    np.testing.assert_array_equal(np.diff(ds.time.values), 1.0)
    assert not list(out.rglob(".*.tmp")) and not (out / "plots").exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["o"]  # moved into place: no staged folder left


def test_a_run_too_big_for_memory_is_one_config_error(tmp_path):
    r = _cli("run", CONFIGS / "imav2017.yaml", "--out", tmp_path / "o", "--set", "duration_s=1e9")
    assert r.returncode == 2, r.stderr
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in r.stderr
    assert lines[0].startswith("config error: duration_s, log_dt_s, aircraft:") and "GiB" in lines[0]
    assert not (tmp_path / "o").exists()


def test_run_size_estimate_covers_what_the_run_allocates():
    from experiments.simulation.config import ConfigError, load_config
    from experiments.simulation.runner import simulate
    from experiments.simulation.sizing import check_run_size, run_size_bytes

    cfg = load_config(CONFIGS / "imav2017.yaml", ["duration_s=30"])
    ds = simulate(cfg).dataset
    logged = sum(v.nbytes for v in ds.data_vars.values())
    size = run_size_bytes(cfg)
    assert logged <= size["logs"] <= 2.5 * logged  # the logs plus the metrics' working copies
    check_run_size(cfg, available_bytes=2**30)
    with pytest.raises(ConfigError, match="duration_s, log_dt_s, aircraft"):
        check_run_size(cfg, available_bytes=size["logs"])


@pytest.mark.parametrize("mutate,needle", [
    (lambda d: d.__setitem__("formaton", d.pop("formation")), "formaton: unknown key (did you mean formation?)"),
    (lambda d: d["aircraft"][1].__setitem__("airsped_mps", d["aircraft"][1].pop("airspeed_mps")),
     "aircraft[1].airsped_mps: unknown key (did you mean airspeed_mps?)"),
    (lambda d: d["formation"]["graph"].__setitem__("edgs", d["formation"]["graph"].pop("edges")),
     "formation.graph.edgs: unknown key (did you mean edges?)"),
    (lambda d: d.__setitem__("wind", {"turbulence": {"sevrity": "light"}}),
     "wind.turbulence.sevrity: unknown key (did you mean severity?)"),
    (lambda d: d["trajectory"].__setitem__("radius", d["trajectory"].pop("radius_m")),
     "trajectory.radius: unknown key (did you mean radius_m?)"),  # not "trajectory.radius_m: required field ..."
    (lambda d: d.__setitem__("zzz", 1), "zzz: unknown key"),
], ids=["top level", "list item", "nested", "optional section", "required field", "no close name"])
def test_a_misspelt_key_is_named_with_the_closest_valid_one_before_what_it_leaves_missing(tmp_path, mutate, needle):
    import yaml

    d = yaml.safe_load((CONFIGS / "imav2017.yaml").read_text())
    mutate(d)
    (tmp_path / "c.yaml").write_text(yaml.safe_dump(d))
    r = _cli("run", tmp_path / "c.yaml", "--out", tmp_path / "o", "--quiet")
    assert r.returncode == 2
    assert r.stderr.strip().splitlines() == [f"config error: {needle}"]


def test_without_a_graph_the_aircraft_fly_gvf_alone(tmp_path):
    """formation.enabled false runs without a graph, flying exactly as with a graph that is disabled;
    a lone aircraft needs no formation section and settles on the circle."""
    from experiments.simulation.config import load_config, parse_config
    from experiments.simulation.runner import simulate

    with_graph = simulate(load_config(CONFIGS / "imav2017.yaml", ["duration_s=60", "formation.enabled=false"])).dataset
    no_graph = simulate(load_config(CONFIGS / "imav2017.yaml", ["duration_s=60", "formation.enabled=false",
                                                                "formation.graph=null"])).dataset
    for v in ("east_m", "north_m", "bank_rad", "radius_cmd_m"):
        np.testing.assert_array_equal(with_graph[v].values, no_graph[v].values)
    assert no_graph.sizes["edge"] == 0
    with pytest.raises(Exception, match="formation.graph: required field is missing"):
        load_config(CONFIGS / "imav2017.yaml", ["formation.graph=null"])
    lone = {"name": "lone", "duration_s": 90.0, "trajectory": {"radius_m": 30.0},
            "aircraft": [{"id": 4, "east_m": 0.0, "north_m": -60.0, "alt_m": 50.0, "course_deg": 90.0, "airspeed_mps": 11.0}]}
    (tmp_path / "lone.yaml").write_text(json.dumps(lone))
    r = _cli("run", tmp_path / "lone.yaml", "--out", tmp_path / "o", "--no-plots")
    assert r.returncode == 0, r.stderr
    assert "no graph" in r.stdout
    s = json.loads((tmp_path / "o" / "summary.json").read_text())
    assert s["n_aircraft"] == 1 and s["convergence_time_s"] is None and s["predicted_rates"] == []
    ds = read_dataset(tmp_path / "o" / "timeseries.nc")
    r_end = np.hypot(ds.east_m.values[-100:, 0], ds.north_m.values[-100:, 0])
    assert np.max(np.abs(r_end - 30.0)) < 0.2  # on the 30 m circle after the capture
    assert parse_config(lone).formation.graph is None


def _chain(n):
    return [(i, i + 1) for i in range(n - 1)]


def test_sparse_slowest_modes_match_the_chain_spectrum():
    """Beyond the dense cut-off: the slowest modes of a 3001-aircraft chain against the path graph's
    closed form lambda_k = 2 - 2 cos(pi k / n), and the same bits on a second call."""
    from formation.consensus import DENSE_RATE_MAX_EDGES, SPARSE_RATE_MODES, edge_modes

    n = 3001
    assert n - 1 > DENSE_RATE_MAX_EDGES
    lam, vecs, note = edge_modes(_chain(n), n)
    k = np.arange(1, SPARSE_RATE_MODES + 1)
    np.testing.assert_allclose(lam, 2 - 2 * np.cos(np.pi * k / n), rtol=1e-8)
    assert note == f"slowest {SPARSE_RATE_MODES} of {n - 1}" and vecs.shape == (n - 1, SPARSE_RATE_MODES)
    lam2, vecs2, _ = edge_modes(_chain(n), n)
    np.testing.assert_array_equal(lam, lam2)
    np.testing.assert_array_equal(vecs, vecs2)


@pytest.mark.parametrize("graph", ["tree", "ring"])
def test_sparse_modes_agree_with_the_dense_ones(graph):
    from formation.consensus import edge_modes

    n = 300
    edges = [((i - 1) // 2, i) for i in range(1, n)] if graph == "tree" else _chain(n) + [(n - 1, 0)]
    dense, dvec, note_d = edge_modes(edges, n)
    sparse, svec, note_s = edge_modes(edges, n, dense_max=50, k_sparse=6)
    assert note_d == "all" and note_s == f"slowest 6 of {len(edges)}"
    np.testing.assert_allclose(sparse, dense[:6], rtol=1e-7, atol=1e-10)
    # each sparse vector is an eigenvector of B^T B for its value
    from formation.consensus import incidence_matrix

    B = incidence_matrix(edges, n)
    L = B.T @ B
    np.testing.assert_allclose(L @ svec, svec * sparse, atol=1e-8)
    np.testing.assert_allclose(np.linalg.norm(svec, axis=0), 1.0)


def _big_dataset(n, duration=6.0):
    from experiments.simulation.runner import simulate

    sys.path.insert(0, str(CONFIGS.parents[1] / "bench"))
    from make_fleet import fleet_config

    from experiments.simulation.config import parse_config

    return simulate(parse_config(fleet_config(n, duration))).dataset


def test_big_fleet_plots_have_no_per_aircraft_legend_and_summarise_the_phase_errors(tmp_path):
    import matplotlib.pyplot as plt

    from experiments.analysis import plots

    ds = _big_dataset(plots.BIG_FLEET + 16)
    fig = plots.plot_trajectories(ds)
    texts = [t.get_text() for t in fig.axes[0].get_legend().get_texts()]
    assert len(texts) <= 5 and not any(t.startswith("aircraft ") for t in texts)
    plt.close(fig)
    fig = plots.plot_phase_errors(ds)
    ax = fig.axes[0]
    assert ax.get_yscale() == "log" and len(ax.get_lines()) <= 3  # median, tolerance, engage: not one per edge
    # the median line is the median over the edges of |error|, in degrees
    med = ax.get_lines()[0].get_ydata()
    want = np.maximum(np.median(np.abs(np.degrees(ds.edge_error_rad.values)), axis=1), 1e-3)
    np.testing.assert_allclose(med, want)
    plt.close(fig)
    for plot in (plots.plot_radius, plots.plot_curve_error):  # bands over the fleet, not a line per aircraft
        fig = plot(ds)
        assert not any(t.get_text().startswith("aircraft ") for t in fig.axes[0].get_legend().get_texts())
        assert len(fig.axes[0].get_lines()) <= 3
        plt.close(fig)
    assert len(plots.write_plots(ds, tmp_path)) == 6  # with curve_error.png
    small = _big_dataset(3)
    fig = plots.plot_trajectories(small)
    assert sum(t.get_text().startswith("aircraft ") for t in fig.axes[0].get_legend().get_texts()) == 3
    plt.close(fig)

"""Scale and run control: timing in summary.json, Ctrl-C keeps the log, sizes that cannot run,
names of misspelt keys, runs without a graph, big-fleet rates and plots."""

import json
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

from experiments.outputs import read_dataset

from .conftest import CONFIGS


def _cli(*args, timeout=120):
    return subprocess.run([sys.executable, "-m", "experiments.cli", *map(str, args)],
                          capture_output=True, text=True, timeout=timeout)


def test_summary_timing_adds_up(tmp_path):
    r = _cli("run", CONFIGS / "imav2017.yaml", "--out", tmp_path, "--quiet", "--set", "duration_s=20")
    assert r.returncode == 0, r.stderr
    s = json.loads((tmp_path / "summary.json").read_text())
    t = s["timing"]
    assert all(t[k] >= 0.0 for k in ("setup_s", "loop_s", "output_s", "netcdf_s", "metrics_s", "plots_s"))
    assert t["setup_s"] + t["loop_s"] == pytest.approx(s["wall_time_s"], rel=1e-9)
    parts = t["dataset_s"] + t["netcdf_s"] + t["metrics_s"] + t["plots_s"]
    assert parts <= t["output_s"] < parts + 0.5  # output_s is the parts plus the summary writes
    assert t["plots_s"] > 0.0


def test_sigint_keeps_the_log_and_an_interrupted_summary(tmp_path):
    out = tmp_path / "o"
    p = subprocess.Popen([sys.executable, "-m", "experiments.cli", "run", str(CONFIGS / "imav2017.yaml"), "--out", str(out),
                          "--set", "duration_s=20000", "--set", "log_dt_s=1.0"],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 60
    while not (out / "config.yaml").exists() and time.monotonic() < deadline:  # written just before the loop
        time.sleep(0.05)
    time.sleep(1.5)
    p.send_signal(signal.SIGINT)
    _, err = p.communicate(timeout=60)
    assert p.returncode == 130, err
    assert len(err.strip().splitlines()) == 1 and "interrupted" in err
    s = json.loads((out / "summary.json").read_text())
    assert s["status"] == "interrupted"
    ds = read_dataset(out / "timeseries.nc")
    assert ds.attrs["status"] == "interrupted"
    # the log so far: whole rows, every sample finite, up to the time the summary reports
    assert 10.0 < float(ds.time[-1]) < 20000.0 and float(ds.time[-1]) == s["duration_s"]
    assert np.all(np.isfinite(ds.east_m.values)) and np.all(np.isfinite(ds.edge_error_rad.values))
    np.testing.assert_array_equal(np.diff(ds.time.values), 1.0)
    assert not list(out.rglob(".*.tmp")) and not (out / "plots").exists()


def test_a_run_too_big_for_memory_is_one_config_error(tmp_path):
    r = _cli("run", CONFIGS / "imav2017.yaml", "--out", tmp_path / "o", "--set", "duration_s=1e9")
    assert r.returncode == 2, r.stderr
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in r.stderr
    assert lines[0].startswith("config error: duration_s, log_dt_s, aircraft:") and "GiB" in lines[0]
    assert not (tmp_path / "o").exists()


def test_run_size_estimate_covers_what_the_run_allocates():
    from experiments.config import ConfigError, load_config
    from experiments.runner import check_run_size, run_size_bytes, simulate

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
    (lambda d: d.__setitem__("zzz", 1), "zzz: unknown key"),
], ids=["top level", "list item", "nested", "optional section", "no close name"])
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
    from experiments.config import load_config, parse_config
    from experiments.runner import simulate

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

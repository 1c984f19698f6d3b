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

"""The memory guard: the cgroup headroom it honours (v1 and v2, nested, a container's own mount) and its
estimate against the peak of a real run (bench/bench_memory.py measures 10^3 and 10^5 aircraft)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from experiments.simulation import sizing

ROOT = Path(__file__).resolve().parents[1]
MIB = 2.0**20


def _write(path: Path, **files) -> None:
    path.mkdir(parents=True, exist_ok=True)
    for name, text in files.items():
        (path / name.replace("_", ".", 1)).write_text(text)


def test_cgroup_v2_headroom_is_the_tightest_limit_on_the_way_up(tmp_path):
    root = tmp_path / "cg"
    _write(root / "user.slice", memory_max=str(8 * 2**30), memory_current=str(2 * 2**30))
    _write(root / "user.slice" / "job", memory_max=str(3 * 2**30), memory_current=str(2**30))
    (tmp_path / "self").write_text("0::/user.slice/job\n")
    assert sizing.cgroup_headroom_bytes(root, tmp_path / "self") == 2 * 2**30
    _write(root / "user.slice" / "job", memory_max="max", memory_current=str(2**30))
    assert sizing.cgroup_headroom_bytes(root, tmp_path / "self") == 6 * 2**30  # the parent's


def test_cgroup_v1_memory_controller_and_no_limit(tmp_path):
    root = tmp_path / "cg"
    unlimited = str(9223372036854771712)  # the kernel's page-rounded LONG_MAX: no limit
    _write(root / "memory", memory_limit_in_bytes=unlimited, memory_usage_in_bytes="5000")
    _write(root / "memory" / "batch", memory_limit_in_bytes=str(10**9), memory_usage_in_bytes=str(4 * 10**8))
    (tmp_path / "self").write_text("9:name=systemd:/\n4:memory:/batch\n3:cpuset:/\n")
    assert sizing.cgroup_headroom_bytes(root, tmp_path / "self") == 6 * 10**8
    (tmp_path / "self").write_text("4:memory:/\n")
    assert sizing.cgroup_headroom_bytes(root, tmp_path / "self") is None


def test_a_container_that_mounts_its_own_cgroup_at_the_root(tmp_path):
    """/proc/self/cgroup names the host's path, which does not exist inside: the mount's root is ours."""
    root = tmp_path / "cg"
    _write(root, memory_max=str(2**30), memory_current=str(2**28))
    (tmp_path / "self").write_text("0::/docker/0123abcd\n")
    assert sizing.cgroup_headroom_bytes(root, tmp_path / "self") == 2**30 - 2**28


def test_no_cgroup_information_means_no_cgroup_limit(tmp_path):
    assert sizing.cgroup_headroom_bytes(tmp_path / "none", tmp_path / "missing") is None


def test_the_guard_refuses_a_run_that_fits_the_machine_but_not_its_cgroup(monkeypatch):
    from experiments.simulation.config import ConfigError, load_config

    cfg = load_config(ROOT / "experiments/configs/imav2017.yaml", ["duration_s=3000"])
    adds = sum(v for k, v in sizing.run_size_bytes(cfg).items() if k != "resident")
    monkeypatch.setattr(sizing, "_meminfo_available_bytes", lambda: 64.0 * 2**30)
    monkeypatch.setattr(sizing, "cgroup_headroom_bytes", lambda: 2.0 * adds)
    sizing.check_run_size(cfg)
    monkeypatch.setattr(sizing, "cgroup_headroom_bytes", lambda: 0.5 * adds)
    with pytest.raises(ConfigError, match=r"duration_s, log_dt_s, aircraft: .* GiB more memory .* GiB available"):
        sizing.check_run_size(cfg)


@pytest.mark.slow
def test_the_estimate_is_within_one_and_a_half_times_the_peak_of_a_thousand_aircraft(tmp_path):
    """The whole `dcfsim run` (config load, loop, metrics, NetCDF in memory, plots) in a child process."""
    r = subprocess.run([sys.executable, str(ROOT / "bench/bench_memory.py"), "--sizes", "1000", "--duration", "10"],
                       check=False, capture_output=True, text=True, cwd=ROOT, timeout=600)
    assert r.returncode in (0, 1), r.stderr
    row = next(line for line in r.stdout.splitlines() if line.startswith("| 1000 |"))
    ratio = float(row.strip("|").split("|")[-1])
    assert 1 / 1.5 <= ratio <= 1.5, r.stdout

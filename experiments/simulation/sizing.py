"""Run sizing: what a run takes in memory, checked against what the process may still use before it starts.

Owns the estimate of the run's peak resident memory (what the process holds already, config included; the
modules the run still imports; the logs with the metrics' working copies; the NetCDF made in memory; the
per-tick schedules; the vehicle model's memory per aircraft; the plots) and the check that turns an
impossible run into a config error naming the keys that size it. What may still be used is the smaller of
the machine's MemAvailable and the headroom of every memory cgroup (v1 or v2) the process is in.
bench/bench_memory.py measures the estimate against the peak at 10^3 and 10^5 aircraft.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

from experiments.runfile import AIRCRAFT_VARS
from experiments.simulation.config import Config, ConfigError
from experiments.simulation.vehicles import VEHICLES

_GIB = 2.0**30
_MIB = 2.0**20
# Resident memory of what a run imports after its config is read (jsbsim, xarray, h5py/h5netcdf,
# matplotlib, scipy's sparse and optimize): 52 MiB measured on Linux x86-64, Python 3.11; counted
# only while those are not imported yet.
RUN_IMPORTS_BYTES = 64.0 * _MIB
_RUN_MODULES = ("jsbsim", "h5py", "matplotlib.pyplot")
# The plots of a run (matplotlib's figures and their rendering buffers): 30-50 MiB measured.
PLOTS_BYTES = 48.0 * _MIB
# A cgroup v1 limit this large means "no limit" (the kernel's page-rounded LONG_MAX).
_NO_LIMIT = 2.0**62


def resident_bytes() -> float:
    """Resident memory of this process now (Linux /proc/self/statm); 0 where it cannot be read."""
    try:
        with open("/proc/self/statm") as f:
            return float(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")
    except (OSError, ValueError, IndexError):
        return 0.0


def run_size_bytes(cfg: Config, resident: float | None = None, plots: bool = True) -> dict[str, float]:
    """Peak memory the run adds to what the process holds (bytes), by part: the logs (time x aircraft per
    variable, time x edge) with the metrics' working copies of a few of them, the NetCDF of the logs made
    in memory before it is written, the per-tick schedules (the GVF's ticks), the vehicle models, the
    modules still to import and the plots; ``resident`` is what the process holds already (its config
    objects included), measured now unless given; ``plots`` False leaves the plots out."""
    kind = VEHICLES[cfg.model]
    n_ac, n_edges = len(cfg.aircraft), len(cfg.graph_edges)
    n_steps = cfg.ticks(cfg.duration_s)
    n_log = n_steps // max(1, cfg.ticks(cfg.log_dt_s)) + 1
    n_vars = len(AIRCRAFT_VARS) + len(kind.log_vars)
    logs = 8.0 * n_log * ((n_vars + 6) * n_ac + 2 * n_edges)  # + distances, errors, masks in the metrics
    netcdf = 8.0 * n_log * (n_vars * n_ac + 2 * n_edges)
    n_guidance = n_steps * cfg.step_s * cfg.guidance.rate_hz + 2
    schedules = (n_steps + 1.0) + 3 * 8.0 * n_guidance  # tick flags; multiples, ceil, unique (int64)
    models = kind.memory_per_aircraft_bytes * n_ac
    imports = 0.0 if all(m in sys.modules for m in _RUN_MODULES) else RUN_IMPORTS_BYTES
    return {"logs": logs, "netcdf": netcdf, "schedules": schedules, "models": models, "imports": imports,
            "plots": PLOTS_BYTES if plots else 0.0,
            "resident": resident_bytes() if resident is None else float(resident)}


def _meminfo_available_bytes() -> float:
    """MemAvailable of /proc/meminfo (Linux); the physical memory elsewhere."""
    try:
        with open("/proc/meminfo") as f:
            for line in f:
                if line.startswith("MemAvailable:"):
                    return float(line.split()[1]) * 1024.0
    except OSError:
        pass
    return float(os.sysconf("SC_PHYS_PAGES") * os.sysconf("SC_PAGE_SIZE"))


def _read_number(path: Path) -> float | None:
    try:
        text = path.read_text().strip()
    except OSError:
        return None
    if text == "max":
        return None
    try:
        return float(text)
    except ValueError:
        return None


def cgroup_headroom_bytes(root: Path | str = "/sys/fs/cgroup", self_cgroup: Path | str = "/proc/self/cgroup") -> float | None:
    """The least (limit - usage) over the memory cgroups this process is in and their ancestors, v2
    (memory.max, memory.current) or v1 (memory.limit_in_bytes, memory.usage_in_bytes); None without a limit.

    A container often mounts its own cgroup at the root while /proc/self/cgroup names the host's path:
    the walk up from a path that does not exist under the mount ends at the mount's root, the container's
    own cgroup."""
    root = Path(root)
    try:
        lines = Path(self_cgroup).read_text().splitlines()
    except OSError:
        return None
    places = []
    for line in lines:
        parts = line.split(":", 2)
        if len(parts) != 3:
            continue
        _, controllers, path = parts
        if controllers == "":
            places.append((root, path, "memory.max", "memory.current"))
        elif "memory" in controllers.split(","):
            places.append((root / "memory", path, "memory.limit_in_bytes", "memory.usage_in_bytes"))
    best = None
    for mount, path, limit_file, usage_file in places:
        here = mount / path.lstrip("/")
        while True:
            limit, usage = _read_number(here / limit_file), _read_number(here / usage_file)
            if limit is not None and limit < _NO_LIMIT and usage is not None:
                room = max(0.0, limit - usage)
                best = room if best is None else min(best, room)
            if here == mount or mount not in here.parents:
                break
            here = here.parent
    return best


def available_memory_bytes() -> float:
    """What this process may still allocate: MemAvailable, or less where a memory cgroup limits it."""
    avail = _meminfo_available_bytes()
    room = cgroup_headroom_bytes()
    return avail if room is None else min(avail, room)


def check_run_size(cfg: Config, available_bytes: float | None = None) -> None:
    """ConfigError (one line naming duration_s, log_dt_s, aircraft) if what the run adds cannot fit."""
    size = run_size_bytes(cfg)
    adds = sum(v for k, v in size.items() if k != "resident")
    avail = available_memory_bytes() if available_bytes is None else available_bytes
    if adds > avail:
        raise ConfigError(
            f"duration_s, log_dt_s, aircraft: {cfg.duration_s:g} s logged every {cfg.log_dt_s:g} s for"
            f" {len(cfg.aircraft)} aircraft would need {adds / _GIB:.3g} GiB more memory (logs {size['logs'] / _GIB:.3g} GiB,"
            f" their NetCDF {size['netcdf'] / _GIB:.3g} GiB, schedules {size['schedules'] / _GIB:.3g} GiB"
            + (f", aircraft models {size['models'] / _GIB:.3g} GiB" if size["models"] else "")
            + f"); {avail / _GIB:.3g} GiB available"
        )

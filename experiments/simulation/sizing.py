"""Run sizing: what a run's arrays take in memory, checked against what the machine has before it starts.

Owns the estimate (logs, per-tick schedules, the vehicle model's own memory per aircraft) and the
check that turns an impossible run into a config error naming the keys that size it.
"""

from __future__ import annotations

import os

from experiments.runfile import AIRCRAFT_VARS
from experiments.simulation.config import Config, ConfigError
from experiments.simulation.vehicles import VEHICLES

_GIB = 2.0**30


def run_size_bytes(cfg: Config) -> dict[str, float]:
    """Memory the run's arrays take (bytes): the logs (time x aircraft per variable, time x edge) with
    the metrics' working copies of a few of them, and the per-tick schedules (the GVF's ticks)."""
    kind = VEHICLES[cfg.model]
    n_ac, n_edges = len(cfg.aircraft), len(cfg.graph_edges)
    n_steps = cfg.ticks(cfg.duration_s)
    n_log = n_steps // max(1, cfg.ticks(cfg.log_dt_s)) + 1
    n_vars = len(AIRCRAFT_VARS) + len(kind.log_vars)
    logs = 8.0 * n_log * ((n_vars + 6) * n_ac + 2 * n_edges)  # + distances, errors, masks in the metrics
    n_guidance = n_steps * cfg.step_s * cfg.guidance.rate_hz + 2
    schedules = (n_steps + 1.0) + 3 * 8.0 * n_guidance  # tick flags; multiples, ceil, unique (int64)
    models = kind.memory_per_aircraft_bytes * n_ac
    return {"logs": logs, "schedules": schedules, "models": models}


def available_memory_bytes() -> float:
    """MemAvailable of /proc/meminfo (Linux); the physical memory elsewhere."""
    try:
        with open("/proc/meminfo") as f:
            for line in f:
                if line.startswith("MemAvailable:"):
                    return float(line.split()[1]) * 1024.0
    except OSError:
        pass
    return float(os.sysconf("SC_PHYS_PAGES") * os.sysconf("SC_PAGE_SIZE"))


def check_run_size(cfg: Config, available_bytes: float | None = None) -> None:
    """ConfigError (one line naming duration_s, log_dt_s, aircraft) if the run's arrays cannot fit."""
    size = run_size_bytes(cfg)
    need = size["logs"] + size["schedules"] + size["models"]
    avail = available_memory_bytes() if available_bytes is None else available_bytes
    if need > avail:
        raise ConfigError(
            f"duration_s, log_dt_s, aircraft: {cfg.duration_s:g} s logged every {cfg.log_dt_s:g} s for"
            f" {len(cfg.aircraft)} aircraft would need {need / _GIB:.3g} GiB of memory (logs {size['logs'] / _GIB:.3g} GiB,"
            f" schedules {size['schedules'] / _GIB:.3g} GiB"
            + (f", aircraft models {size['models'] / _GIB:.3g} GiB" if size["models"] else "")
            + f"); {avail / _GIB:.3g} GiB available"
        )

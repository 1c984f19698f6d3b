"""Digests of every shipped config's results, on both models: the proof that a refactor moved nothing.

For each config in experiments/configs and each model (kinematic, jsbsim), the run's timeseries
variables and coordinates (sha256 of their bytes, dtype and shape) and its summary values (sha256 of
their JSON, wall-clock timing left out). ``--duration S`` shortens every run (the test does, to keep
CI quick); ``--record FILE`` writes the digests, ``--check FILE`` compares and lists what moved.

    .venv/bin/python tests/results_digest.py --record before.json          # full runs, before a change
    .venv/bin/python tests/results_digest.py --check before.json           # after it
"""

from __future__ import annotations

import argparse
import hashlib
import json
import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
CONFIGS = REPO / "experiments" / "configs"
MODELS = ("kinematic", "jsbsim")
_SUMMARY_SKIP = ("wall_time_s", "realtime_factor", "timing")


def _array_digest(values: np.ndarray) -> str:
    a = np.ascontiguousarray(values)
    h = hashlib.sha256(f"{a.dtype.str}{a.shape}".encode())
    h.update(a.tobytes())
    return h.hexdigest()[:16]


def run_digest(config: Path, model: str, duration_s: float | None = None) -> dict:
    from experiments.simulation import load_config, simulate
    from experiments.analysis.metrics import summarize

    overrides = [f"model={model}"] + ([] if duration_s is None else [f"duration_s={duration_s}"])
    cfg = load_config(config, overrides)
    ds = simulate(cfg).dataset
    out = {name: _array_digest(ds[name].values) for name in sorted({*ds.data_vars, *ds.coords})}
    summary = summarize(ds, cfg.formation.max_radius_change_m, cfg.formation.gain_m_per_rad)
    summary = {k: v for k, v in summary.items() if k not in _SUMMARY_SKIP}
    for key, value in summary.items():
        out[f"summary.{key}"] = hashlib.sha256(json.dumps(value, sort_keys=True).encode()).hexdigest()[:16]
    out["status"] = ds.attrs["status"]
    return out


def all_digests(duration_s: float | None = None, configs=None) -> dict:
    configs = sorted(CONFIGS.glob("*.yaml")) if configs is None else configs
    return {f"{c.stem}/{m}": run_digest(c, m, duration_s) for c in configs for m in MODELS}


def differences(before: dict, after: dict) -> list[str]:
    out = []
    for run, old in before.items():
        new = after.get(run)
        if new is None:
            out.append(f"{run}: missing")
            continue
        # a key the change added is shown, not counted as a move
        out += [f"{run}: {k} {old.get(k)} -> {new.get(k)}" for k in sorted(old) if old.get(k) != new.get(k)]
    return out


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--duration", type=float, default=None, help="shorten every run to this (s)")
    g = p.add_mutually_exclusive_group(required=True)
    g.add_argument("--record", type=Path)
    g.add_argument("--check", type=Path)
    args = p.parse_args(argv)
    digests = all_digests(args.duration)
    if args.record:
        args.record.write_text(json.dumps({"duration_s": args.duration, "runs": digests}, indent=1, sort_keys=True) + "\n")
        return 0
    before = json.loads(args.check.read_text())
    diff = differences(before["runs"], digests)
    print("\n".join(diff) if diff else f"all {len(digests)} runs identical")
    return 1 if diff else 0


if __name__ == "__main__":
    sys.exit(main())

"""Sweep speed-up: the same 8-run sweep on 1 worker and on 2, measured in one run (not a timed test).

The sweep: imav2017 on the 6-DOF wing (150 s each), seeds 1-8. "1 worker" is ``dcfsim sweep
--workers 1`` (runs one after the other in this process); "2 workers" is ``--workers 2`` (a local
process pool; the pool's start and each worker's first trim of the wing are part of its time).
Each side writes a fresh folder; the two summary tables must be identical. Printed: the speed-up and
the sweep's throughput, 6-DOF runs per minute (each run is the whole ``dcfsim run`` of one config: set-up,
the fleet's tick loop, NetCDF and summary; no plots), on 1 and on 2 workers.

    python bench/bench_sweep.py [--runs 8] [--model jsbsim] [--repeat 1]
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time
from pathlib import Path

import yaml

REPO = Path(__file__).resolve().parents[1]


def sweep_duration(sweep) -> float:
    """The simulated length of the sweep's runs (all the same here: only the seed moves)."""
    return float(yaml.safe_load(sweep.runs[0].config_yaml)["duration_s"])


def main() -> None:
    from experiments.apps.sweep import load_sweep, run_sweep

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=8)
    ap.add_argument("--model", default="jsbsim", choices=["jsbsim", "kinematic"])
    ap.add_argument("--repeat", type=int, default=1, help="alternate 1 and 2 workers this many times")
    args = ap.parse_args()
    print(f"cores: {os.cpu_count()}, load average before: {os.getloadavg()[0]:.2f}")
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        path = tmp / "bench.yaml"
        path.write_text(yaml.safe_dump({"base": str(REPO / "experiments" / "configs" / "imav2017.yaml"),
                                        "parameters": {"model": [args.model], "seed": list(range(1, args.runs + 1))}},
                                       sort_keys=False))
        sweep = load_sweep(path)
        times: dict[int, list[float]] = {1: [], 2: []}
        tables = {}
        for rep in range(args.repeat):
            for workers in (1, 2):
                out = tmp / f"w{workers}-{rep}"
                t0 = time.perf_counter()
                res = run_sweep(sweep, out, workers=workers, plots=False)
                times[workers].append(time.perf_counter() - t0)
                assert res.ran == args.runs and not res.errors, res.errors
                tables[workers] = (out / "summary.csv").read_text()
                print(f"  {args.runs} {args.model} runs on {workers} worker(s): {times[workers][-1]:.1f} s")
        same = tables[1] == tables[2]
        best1, best2 = min(times[1]), min(times[2])
        print(f"speed-up 2 workers / 1 worker: {best1 / best2:.2f}x (best of {args.repeat}; target 1.8x)")
        print(f"throughput: {60.0 * args.runs / best2:.1f} {args.model} runs per minute on 2 workers, "
              f"{60.0 * args.runs / best1:.1f} on 1 (imav2017, {sweep_duration(sweep):g} s each)")
        print(f"summary tables identical: {same}; load average after: {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()

"""A big kinematic fleet end to end, as `dcfsim run` does it: config load, set-up, loop, metrics, NetCDF, plots.

Writes the config of N aircraft on a binary tree (bench/make_fleet.py; matrix form by default), then in
one run: `dcfsim run` in a subprocess, timed from outside (the figure against the target, Python
start-up and imports included), and the same steps in this process, each timed, for the split.

    python bench/bench_large_fleet.py [--n 10000] [--duration 10] [--mode matrix|distributed] [--keep DIR]
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from make_fleet import fleet_config, fleet_yaml  # noqa: E402

from experiments.simulation.config import load_config  # noqa: E402
from experiments.apps.run import run_experiment  # noqa: E402
from experiments.simulation.sizing import check_run_size  # noqa: E402

TARGET_S = 30.0


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--n", type=int, default=10_000)
    ap.add_argument("--duration", type=float, default=10.0)
    ap.add_argument("--mode", choices=("matrix", "distributed"), default="matrix")
    ap.add_argument("--keep", type=Path, default=None, help="keep the config and both run folders here")
    args = ap.parse_args()
    work = Path(args.keep or tempfile.mkdtemp(prefix="dcfsim_fleet_"))
    work.mkdir(parents=True, exist_ok=True)
    path = work / f"fleet{args.n}.yaml"
    path.write_text(fleet_yaml(fleet_config(args.n, args.duration, "tree", args.mode)))
    print(f"{args.n} aircraft ({args.mode}, binary tree), {args.duration:g} s; config {path.stat().st_size / 1e6:.1f} MB")

    t0 = time.perf_counter()
    r = subprocess.run([sys.executable, "-m", "experiments.apps.cli", "run", str(path), "--out", str(work / "cli"), "--quiet", "--overwrite"],
                       capture_output=True, text=True)
    e2e = time.perf_counter() - t0
    if r.returncode != 0:
        print(r.stderr)
        raise SystemExit(r.returncode)

    t0 = time.perf_counter()
    cfg = load_config(path)
    check_run_size(cfg)
    config_s = time.perf_counter() - t0
    t0 = time.perf_counter()
    s = run_experiment(cfg, work / "inproc", overwrite=True)  # --keep: a rerun replaces the folders
    run_s = time.perf_counter() - t0
    t = s["timing"]
    steps = cfg.ticks(cfg.duration_s) * args.n
    rows = [("config load + validation", config_s), ("resolved config dump (once)", t["config_dump_s"]),
            ("set-up", t["setup_s"]), ("loop", t["loop_s"]), ("dataset", t["dataset_s"]), ("NetCDF", t["netcdf_s"]),
            ("metrics", t["metrics_s"]), ("plots", t["plots_s"])]
    print(f"\nin this process ({run_s + config_s:.2f} s):")
    for label, v in rows:
        print(f"  {label:<30} {v:7.2f} s  {100 * v / (run_s + config_s):5.1f} %")
    print(f"  loop per aircraft-step        {t['loop_s'] / steps * 1e6:.4f} us")
    print(f"  rates: {s['rates_computed']}; predicted slowest {s['predicted_rates'][:1]} 1/s")
    cli_timing = json.loads((work / "cli" / "summary.json").read_text())["timing"]
    print(f"\n`dcfsim run` end to end: {e2e:.2f} s wall (target <= {TARGET_S:.0f} s: {'met' if e2e <= TARGET_S else 'NOT met'});"
          f" Python start-up, imports and config load {e2e - cli_timing['setup_s'] - cli_timing['loop_s'] - cli_timing['output_s'] - cli_timing['config_dump_s']:.2f} s of it")
    print(f"per aircraft-step end to end: {e2e / steps * 1e6:.2f} us")


if __name__ == "__main__":
    main()

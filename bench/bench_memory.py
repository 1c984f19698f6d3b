"""The memory guard's estimate against the peak resident memory of `dcfsim run`, at 10^3 and 10^5 aircraft.

Each run is its own child process running `dcfsim run` (bench/make_fleet.py's fleet, kinematic): the child
records the guard's estimate (experiments/simulation/sizing.py: what the process holds when the config is
read, plus what the run adds) when the CLI calls it, and its own peak (getrusage ru_maxrss) at exit. The
target is an estimate within 1.5x of the peak either way (issue: the guard used to leave out the config
objects and the NetCDF made in memory).

    python bench/bench_memory.py [--sizes 1000 100000] [--duration 20 5] [--no-plots]
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from make_fleet import fleet_config, fleet_yaml

CHILD = r"""
import json, resource, sys
import experiments.simulation.sizing as sizing
from experiments.apps import cli
seen = {}
_check = sizing.check_run_size
def check(cfg, available_bytes=None):
    seen.update(sizing.run_size_bytes(cfg, plots="--no-plots" not in sys.argv))
    return _check(cfg, available_bytes)
sizing.check_run_size = check
status = cli.main(sys.argv[2:])
seen["peak"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024.0
seen["status"] = status
open(sys.argv[1], "w").write(json.dumps(seen))
"""


def measure(n: int, duration_s: float, plots: bool, work: Path) -> dict:
    cfg_path, out, record = work / f"fleet{n}.yaml", work / f"run{n}", work / f"mem{n}.json"
    cfg_path.write_text(fleet_yaml(fleet_config(n, duration_s)))
    args = ["run", str(cfg_path), "--out", str(out)] + ([] if plots else ["--no-plots"])
    subprocess.run([sys.executable, "-c", CHILD, str(record), *args], check=True, stdout=subprocess.DEVNULL)
    return json.loads(record.read_text())


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", type=int, nargs="+", default=[1000, 100000])
    ap.add_argument("--duration", type=float, nargs="+", default=[20.0, 5.0], help="run length (s) per size")
    ap.add_argument("--no-plots", action="store_true")
    args = ap.parse_args(argv)
    durations = args.duration + [args.duration[-1]] * (len(args.sizes) - len(args.duration))
    mib = 2.0**20
    print("| aircraft | duration s | held at check MiB | estimate MiB | peak MiB | estimate / peak |")
    print("|---|---|---|---|---|---|")
    worst = 1.0
    with tempfile.TemporaryDirectory() as tmp:
        for n, d in zip(args.sizes, durations):
            m = measure(n, d, not args.no_plots, Path(tmp))
            est = sum(v for k, v in m.items() if k not in ("peak", "status"))
            ratio = est / m["peak"]
            worst = max(worst, ratio, 1.0 / ratio)
            print(f"| {n} | {d:g} | {m['resident'] / mib:.0f} | {est / mib:.0f} | {m['peak'] / mib:.0f} | {ratio:.2f} |",
                  flush=True)
    print(f"worst factor {worst:.2f} (target <= 1.5)")
    return 0 if worst <= 1.5 else 1


if __name__ == "__main__":
    raise SystemExit(main())

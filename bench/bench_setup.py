"""Set-up of a 6-DOF imav2017 run in a fresh process: the trim and gain design computed in the process
(DCFSIM_CACHE_DIR=off) against the disk cache (experiments/simulation/vehicles/design_cache.py).

Each figure is a new Python process that imports the runner and builds ``SixDofVehicles`` (trim and gain
design, one JSBSim wing per aircraft); the two kinds alternate, best of --repeats each; the cache lives in a
temporary directory, filled by one run before the timed ones.

    python bench/bench_setup.py [--repeats 3]
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]

CHILD = r"""
import sys, time
t0 = time.perf_counter()
import experiments.simulation.runner  # what a run imports
from experiments.simulation.config import load_config
import experiments.simulation.vehicles as v
t1 = time.perf_counter()
cfg = load_config(sys.argv[2], ["model=jsbsim"])
v.SixDofVehicles(cfg)
t2 = time.perf_counter()
print(t1 - t0, t2 - t1, "scipy.optimize" in sys.modules)
"""


def child(kind: str, cache: str) -> tuple[float, float, bool]:
    env = {**os.environ, "DCFSIM_CACHE_DIR": cache if kind == "disk" else "off"}
    out = subprocess.run([sys.executable, "-c", CHILD, kind, str(REPO / "experiments" / "configs" / "imav2017.yaml")],
                         env=env, cwd=REPO, check=True, capture_output=True, text=True).stdout.split()
    return float(out[0]), float(out[1]), out[2] == "True"


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as cache:
        child("disk", cache)  # fills the cache
        rows = {"memory": [], "disk": []}
        for _ in range(args.repeats):
            for kind in rows:
                rows[kind].append(child(kind, cache))
    for kind, label in (("memory", "in-process design (cache off)"), ("disk", "disk-cached design")):
        imp, build, opt = min(rows[kind], key=lambda r: r[0] + r[1])
        print(f"{label:26s}: imports {imp:.2f} s, vehicles (design + wings) {build:.2f} s, total {imp + build:.2f} s"
              f"{'' if opt else '; scipy.optimize not imported'}")
    m = min(sum(r[:2]) for r in rows["memory"])
    d = min(sum(r[:2]) for r in rows["disk"])
    print(f"ratio disk / today: {d / m:.2f} (vehicles alone: "
          f"{min(r[1] for r in rows['disk']) / min(r[1] for r in rows['memory']):.2f})")


if __name__ == "__main__":
    main()

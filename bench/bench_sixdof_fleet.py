"""100 wings in one run: a 100-aircraft binary tree on the 6-DOF model, on-board nodes, radio, GPS, 60 s, one core.

Prints the real-time factor of the run (target >= 5x on one core: the process is pinned to one CPU),
its set-up (trim and gain design, once; a JSBSim instance per aircraft) and loop, the memory (resident
set before and after the set-up, per aircraft, and the peak), then where the loop's time goes: a
cProfile of a shorter run of the same fleet, by function (own time; the profiler inflates Python-heavy
parts, so read it as shares, not as absolute costs).

    python bench/bench_sixdof_fleet.py [--n 100] [--duration 60] [--profile-s 10] [--mode distributed|matrix]
"""

from __future__ import annotations

import argparse
import cProfile
import os
import pstats
import resource
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from bench_sixdof import bare_fleet_us  # noqa: E402
from make_fleet import fleet_config  # noqa: E402

from experiments.simulation.config import parse_config  # noqa: E402
from experiments.simulation.runner import simulate  # noqa: E402

TARGET_X = 5.0


def rss_mib() -> float:
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return float(line.split()[1]) / 1024.0
    return float("nan")


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--n", type=int, default=100)
    ap.add_argument("--duration", type=float, default=60.0)
    ap.add_argument("--profile-s", type=float, default=10.0, help="length of the profiled run (0: none)")
    ap.add_argument("--mode", choices=("distributed", "matrix"), default="distributed")
    args = ap.parse_args()
    if hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {sorted(os.sched_getaffinity(0))[0]})
    cfg = parse_config(fleet_config(args.n, args.duration, "tree", args.mode, "jsbsim"))
    simulate(parse_config(fleet_config(2, 1.0, "tree", args.mode, "jsbsim")))  # warm-up: trim and design cached
    bare0 = bare_fleet_us(cfg, 2.0)  # the same wings' bare run(), round-robin as the loop steps them
    rss0 = rss_mib()
    r = simulate(cfg)
    rss1 = rss_mib()
    bare = 0.5 * (bare0 + bare_fleet_us(cfg, 2.0))
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
    steps = cfg.ticks(cfg.duration_s) * int(round(cfg.jsbsim.fdm_rate_hz / cfg.jsbsim.control_rate_hz)) * args.n
    print(f"{args.n} wings ({args.mode}, binary tree), {args.duration:g} s, one core: status {r.status}")
    print(f"  set-up {r.setup_s:.2f} s ({r.setup_s / args.n * 1e3:.1f} ms per aircraft), loop {r.loop_s:.2f} s,"
          f" dataset {r.output_s:.2f} s")
    print(f"  real time: {args.duration / r.wall_time_s:.2f}x with set-up, {args.duration / r.loop_s:.2f}x loop alone"
          f" (target >= {TARGET_X:g}x: {'met' if args.duration / r.wall_time_s >= TARGET_X else 'NOT met'})")
    per = r.loop_s / steps * 1e6
    print(f"  loop per aircraft FDM step: {per:.1f} us against {bare:.1f} us for a bare JSBSim run() here"
          f" (ratio {per / bare:.2f})")
    need = (cfg.duration_s / TARGET_X - r.setup_s) / steps * 1e6
    print(f"  {TARGET_X:g}x with this set-up needs {need:.1f} us per aircraft FDM step: ratio {need / bare:.2f} to run()")
    print(f"  memory: resident {rss0:.0f} MiB before the run, {rss1:.0f} MiB after it"
          f" ({(rss1 - rss0) / args.n:.2f} MiB per aircraft, its logs included); peak {peak:.0f} MiB")
    if args.profile_s > 0:
        short = cfg.model_copy(update={"duration_s": args.profile_s})
        prof = cProfile.Profile()
        prof.enable()
        rp = simulate(short)
        prof.disable()
        st = pstats.Stats(prof)
        total = sum(v[2] for v in st.stats.values())
        print(f"\nwhere the loop goes ({args.profile_s:g} s run under cProfile, {rp.loop_s:.1f} s loop): own time by function")
        rows = sorted(st.stats.items(), key=lambda kv: -kv[1][2])[:14]
        for (file, line, fn), (cc, nc, tt, ct, _) in rows:
            where = f"{Path(file).parent.name}/{Path(file).name}:{line}" if file != "~" else ""
            print(f"  {100 * tt / total:5.1f} %  {tt:6.2f} s  {nc:>9} calls  {fn} {where}")


if __name__ == "__main__":
    main()

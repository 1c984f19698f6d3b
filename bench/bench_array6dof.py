"""Cost of the compiled array twin's Fleet.run() per aircraft-frame against a bare round-robin JSBSim run().

Fleet = ``fdm.array6dof.Fleet(aircraft/, wing15, n)``: one ``run()`` is one frame (dt = 1/120 s) of all n
wings (flight controls and systems, mass balance, atmosphere, auxiliary, motor and propeller, pack,
aerodynamics, contact points, equations of motion), in one compiled call. Bare JSBSim = 100
``FGFDMExec`` instances of the same model (built as tests/test_array6dof_forces.py builds them), each
``run()`` in turn, nothing else: one instance's cost when a crowd of them takes turns and misses the
caches. Both fly the same random ICs (3000-4500 ft, 11-14 m/s, throttle 0.6) and are reset with
``run_ic()`` before each sample (the Fleet every 10 s of flight), so no wing reaches the ground.

Each Fleet figure is paired with bare figures taken just before and after it; the ratio printed is
the median of 5 such pairs (a busy machine slows both sides of a ratio alike). Wall-clock and
thread-CPU figures are both printed: on a shared machine the CPU ones move less. Issue 39's target:
<= 0.03x at 1000 wings. The numba kernels are compiled (or loaded from the disk cache) before timing.

    python bench/bench_array6dof.py [--sizes 1 3 100 1000 10000] [--pairs 5] [--sample-s 0.3]
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import jsbsim  # noqa: E402  (the oracle: the bench compares against it)

from fdm.array6dof import Fleet  # noqa: E402

AIRCRAFT = ROOT / "aircraft"
MODEL = "wing15"
N_JSBSIM = 100
TARGET = 0.03
FT = 0.3048


def build_jsbsim():
    """As tests/test_array6dof_forces.py's build_jsbsim (JSBSim's banner goes to the C stdout: muted)."""
    sys.stdout.flush()
    fd = os.dup(1)
    with open(os.devnull, "w") as null:
        os.dup2(null.fileno(), 1)
        try:
            fdm = jsbsim.FGFDMExec(str(AIRCRAFT), None)
            fdm.set_debug_level(0)
            fdm.set_aircraft_path(".")
            fdm.set_engine_path("engine")
            fdm.set_systems_path("systems")
            ok = fdm.load_model(MODEL)
        finally:
            os.dup2(fd, 1)
            os.close(fd)
    if not ok:
        raise RuntimeError(f"JSBSim could not load {MODEL}")
    return fdm


def random_ics(n, seed=1):
    rng = np.random.default_rng(seed)
    vt = rng.uniform(11, 14, n) / FT
    al = np.radians(rng.uniform(2, 5, n))
    return {"ic/h-sl-ft": rng.uniform(3000, 4500, n), "ic/terrain-elevation-ft": np.full(n, 150.0),
            "ic/lat-geod-deg": rng.uniform(43.5, 43.6, n), "ic/long-gc-deg": rng.uniform(1.4, 1.5, n),
            "ic/psi-true-deg": rng.uniform(0, 360, n), "ic/phi-deg": rng.uniform(-10, 10, n),
            "ic/theta-deg": rng.uniform(0, 5, n), "ic/u-fps": vt * np.cos(al), "ic/v-fps": np.zeros(n),
            "ic/w-fps": vt * np.sin(al), "fcs/throttle-cmd-norm": np.full(n, 0.6),
            "fcs/elevon-left-cmd-norm": rng.uniform(-0.05, 0.05, n),
            "fcs/elevon-right-cmd-norm": rng.uniform(-0.05, 0.05, n)}


def make_fleet(n):
    f = Fleet(AIRCRAFT, MODEL, n)
    for k, v in random_ics(n).items():
        f[k] = v
    f.run_ic()
    return f


def make_jsbsim():
    ic = random_ics(N_JSBSIM)
    fdms = [build_jsbsim() for _ in range(N_JSBSIM)]
    for i, f in enumerate(fdms):
        for k, v in ic.items():
            f[k] = float(v[i])
        f.run_ic()
    return fdms


def jsbsim_us(fdms, frames):
    """(wall, CPU) us per aircraft-frame of a bare round-robin run() over the instances."""
    for f in fdms:
        f.run_ic()
    runs = [f.run for f in fdms]
    t0, c0 = time.perf_counter(), time.thread_time()
    for _ in range(frames):
        for run in runs:
            run()
    k = 1e6 / (frames * len(runs))
    return (time.perf_counter() - t0) * k, (time.thread_time() - c0) * k


def fleet_us(fleet, frames, chunk=1200):
    """(wall, CPU) us per aircraft-frame of Fleet.run(), timed in flights of at most ``chunk`` frames (10 s), each
    from run_ic (untimed) so that the wings are still flying."""
    run = fleet.run
    total = cpu = 0.0
    done = 0
    while done < frames:
        k = min(chunk, frames - done)
        fleet.run_ic()
        t0, c0 = time.perf_counter(), time.thread_time()
        for _ in range(k):
            run()
        total += time.perf_counter() - t0
        cpu += time.thread_time() - c0
        done += k
        if (fleet.status != 0).any():
            raise RuntimeError("a wing struck or diverged during a sample: not a flying fleet's figure")
    return total / (frames * fleet.n) * 1e6, cpu / (frames * fleet.n) * 1e6


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--sizes", type=int, nargs="+", default=[1, 3, 100, 1000, 10_000])
    ap.add_argument("--pairs", type=int, default=5)
    ap.add_argument("--sample-s", type=float, default=0.3, help="approximate length of one timed sample")
    args = ap.parse_args()

    t0 = time.perf_counter()
    fdms = make_jsbsim()
    jsbsim_us(fdms, 5)
    j_est = jsbsim_us(fdms, 20)[0]
    j_frames = max(5, int(args.sample_s / (j_est * 1e-6 * N_JSBSIM)))
    print(f"bare JSBSim: {N_JSBSIM} instances of {MODEL} (jsbsim {jsbsim.__version__}), round-robin run(), "
          f"{j_frames} frames a sample; set-up {time.perf_counter() - t0:.1f} s")
    print(f"Fleet: {MODEL}, dt = 1/120 s; {args.pairs} pairs (bare, Fleet, bare) per size, medians")
    print("us per aircraft-frame, wall clock and (cpu) this thread's CPU time; ratio = Fleet / bare JSBSim")
    print(f"{'wings':>6} {'Fleet us':>11} {'(cpu)':>7} {'us/frame':>10} {'JSBSim us':>9} {'(cpu)':>7} {'ratio':>8} "
          f"{'(cpu)':>8}  {'set-up s':>8}")
    at_1000 = None
    for n in args.sizes:
        t1 = time.perf_counter()
        fleet = make_fleet(n)
        setup = time.perf_counter() - t1
        fleet_us(fleet, 3)
        est = fleet_us(fleet, max(3, int(2000 / n)))[0]
        frames = max(3, int(args.sample_s / (est * 1e-6 * n)))
        ratios, cpu_ratios, f_us, f_cpu, j_us, j_cpu = [], [], [], [], [], []
        for _ in range(args.pairs):
            before = jsbsim_us(fdms, j_frames)
            us, cpu = fleet_us(fleet, frames)
            after = jsbsim_us(fdms, j_frames)
            ratios.append(us / (0.5 * (before[0] + after[0])))
            cpu_ratios.append(cpu / (0.5 * (before[1] + after[1])))
            f_us.append(us)
            f_cpu.append(cpu)
            j_us.extend((before[0], after[0]))
            j_cpu.extend((before[1], after[1]))
        r = statistics.median(ratios)
        fu = statistics.median(f_us)
        print(f"{n:>6} {fu:>11.3f} {statistics.median(f_cpu):>7.3f} {fu * n:>10.1f} "
              f"{statistics.median(j_us):>9.2f} {statistics.median(j_cpu):>7.2f} {r:>7.4f}x "
              f"{statistics.median(cpu_ratios):>7.4f}x  {setup:>8.2f}")
        if n == 1000:
            at_1000 = r
    if at_1000 is not None:
        verdict = "meets" if at_1000 <= TARGET else "MISSES"
        print(f"at 1000 wings: {at_1000:.4f}x the bare round-robin JSBSim cost per aircraft-frame "
              f"({verdict} the <= {TARGET}x target; {TARGET / at_1000:.1f}x margin)" if at_1000 > 0 else "")
    return 0 if at_1000 is None or at_1000 <= TARGET else 1


if __name__ == "__main__":
    raise SystemExit(main())

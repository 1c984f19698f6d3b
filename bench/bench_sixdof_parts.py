"""Where a 6-DOF tick goes: the runner's blocks timed one by one over a run of imav2017 (model: jsbsim).

The loop below is ``experiments.simulation.runner.fly`` with a clock around each block (sense and
faults, GPS, formation, guidance, log and failure checks; the vehicle's step split into sensors +
autopilot, the wings' FDM steps with their property reads and writes, and the sensed rows into the
fleet arrays); its log is checked equal to ``simulate``'s, so the timed loop is the real one. Printed:
each part per tick and its share of the loop, and the bare ``run()`` of the same wings round-robin.

Then the cache experiment: the same wings' bare ``run()`` timed alone (round-robin, nothing between
ticks) and with some Python and NumPy work between ticks (1 MiB summed, 3000 floats built): only the
``run()`` calls are inside the clock both times, so the difference is JSBSim's own slowdown when the
caches hold something else between its steps, as they do in the closed loop.

    python bench/bench_sixdof_parts.py [--duration 60] [--config experiments/configs/imav2017.yaml]
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

from experiments.simulation.config import load_config
from experiments.simulation.runner import build_run, simulate

CONFIG = Path(__file__).resolve().parents[1] / "experiments" / "configs" / "imav2017.yaml"
PARTS = ("sense + faults", "GPS", "formation", "guidance", "log + failure checks", "sensors + autopilot",
         "FDM steps + property I/O", "rows -> fleet arrays")


def timed_loop(run) -> tuple[dict[str, float], float]:
    vehicles, formation, gps, guidance, recorder = run.vehicles, run.formation, run.gps, run.guidance, run.recorder
    v = vehicles
    if not v._rows:
        raise SystemExit("this bench times the small-fleet path (plain floats); use a config under SCALAR_BELOW wings")
    n_steps, log_every = run.n_steps, run.log_every
    bank_cmd = np.zeros(v.n)
    t = dict.fromkeys(PARTS, 0.0)
    pc = time.perf_counter
    loop0 = pc()
    for k in range(n_steps + 1):
        t0 = pc()
        st = vehicles.state()
        formation.apply_events(k, st)
        t1 = pc()
        if run.use_gps:
            gps.update(k, st.east_m, st.north_m, st.up_m, formation.gps_ok, st.vel_e_mps, st.vel_n_mps)
        t2 = pc()
        formation.update(k, st)
        t3 = pc()
        if run.is_guidance[k] and k < n_steps:
            bank_cmd = guidance.bank_command(k, st, formation, bank_cmd)
        t4 = pc()
        if k % log_every == 0:
            recorder.record(st, bank_cmd, formation, k, vehicles.extras())
            if vehicles.failure() is not None:
                raise SystemExit(f"the run failed: {vehicles.failure()}")
        t5 = pc()
        for name, a, b in zip(PARTS, (t0, t1, t2, t3, t4), (t1, t2, t3, t4, t5)):
            t[name] += b - a
        if k == n_steps:
            break
        # SixDofVehicles.step (no air field in this config), its three parts timed
        s0 = pc()
        banks = np.asarray(bank_cmd).tolist()
        alts, speeds = run.alt_sp_m.tolist(), run.airspeed_sp_mps.tolist()
        cmds = v.autopilot.update_rows(v.dt_s, banks, alts, speeds, v.sensors.sense_rows(v._states))
        _, _, throttle, left, right = zip(*cmds)
        s1 = pc()
        states = v.fleet.fly_rows(left, right, throttle, v.substeps)
        s2 = pc()
        x = v._extra
        x["alt_sp_m"][:], x["airspeed_sp_mps"][:] = run.alt_sp_m, run.airspeed_sp_mps
        v._tick += 1
        v._read_all(states)
        s3 = pc()
        t["sensors + autopilot"] += s1 - s0
        t["FDM steps + property I/O"] += s2 - s1
        t["rows -> fleet arrays"] += s3 - s2
    return t, pc() - loop0


def bare_us(runs, substeps: int, ticks: int, touch: bool) -> float:
    """run() of every wing round-robin, only the run() calls on the clock; touch: work between ticks."""
    junk = np.random.default_rng(0).random(1 << 17)  # 1 MiB
    total = 0.0
    pc = time.perf_counter
    for _ in range(ticks):
        if touch:
            junk.sum()
            _ = [float(i) for i in range(3000)]
        t0 = pc()
        for r in runs:
            for _ in range(substeps):
                r()
        total += pc() - t0
    return total / (ticks * substeps * len(runs)) * 1e6


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--duration", type=float, default=60.0)
    ap.add_argument("--config", type=Path, default=CONFIG)
    args = ap.parse_args()
    cfg = load_config(args.config, ["model=jsbsim", f"duration_s={args.duration:g}"])
    simulate(cfg.model_copy(update={"duration_s": 2.0}))  # warm: the design cache, imports
    run = build_run(cfg)
    parts, loop_s = timed_loop(run)
    ref = simulate(cfg).dataset
    same = all(np.array_equal(run.recorder.logs[name][:run.recorder.rows], ref[name].values, equal_nan=True)
               for name in ("east_m", "north_m", "up_m", "bank_rad", "bank_cmd_rad", "throttle"))
    v = run.vehicles
    runs = [w._fdm.run for w in v.wings]
    steps = run.n_steps * v.substeps * v.n
    bare = bare_us(runs, v.substeps, 600, touch=False)
    print(f"{cfg.name}, {v.n} wings, {args.duration:g} s: loop {loop_s:.2f} s, {loop_s / steps * 1e6:.1f} us per "
          f"aircraft-step (bare run() of these wings round-robin: {bare:.1f} us; ratio {loop_s / steps * 1e6 / bare:.2f});"
          f" log equal to simulate()'s: {same}")
    for name, s in sorted(parts.items(), key=lambda kv: -kv[1]):
        print(f"  {name:26s} {s / run.n_steps * 1e6:7.1f} us per tick  {100 * s / loop_s:5.1f} %")
    rest = loop_s - sum(parts.values())
    print(f"  {'(the loop itself)':26s} {rest / run.n_steps * 1e6:7.1f} us per tick  {100 * rest / loop_s:5.1f} %")
    print("cache experiment, the same wings' run() only on the clock (us per aircraft-step), 3 pairs:")
    for _ in range(3):
        a, b = bare_us(runs, v.substeps, 600, touch=False), bare_us(runs, v.substeps, 600, touch=True)
        print(f"  alone {a:.2f}, with work between ticks {b:.2f}: x{b / a:.2f}")


if __name__ == "__main__":
    main()

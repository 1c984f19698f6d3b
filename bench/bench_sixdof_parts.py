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

Then the budget: the closed loop's own elevon and throttle commands replayed into fresh wings through
``WingFleet.fly_rows`` (the same flight: JSBSim is deterministic), first with nothing between ticks (the
floor: what the loop would cost if everything but the wings were free), then with growing pure-Python
work between ticks. It prints the ratio to the bare ``run()`` against the work per aircraft-step, and the
closed loop's own work outside ``fly_rows`` beside it, so what a ratio of 2 leaves for the rest of the
tick can be read off. Last, the vehicle alone: the same loop with the GPS, the formation, the guidance
and the log switched off (a cost figure only: it flies another flight), against the bare ``run()``.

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


def timed_loop(run, sent: list | None = None) -> tuple[dict[str, float], float]:
    """The runner's loop with a clock around each block; sent: gets each tick's (left, right, throttle)."""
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
        if sent is not None:
            sent.append((left, right, throttle))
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


def _work(n: int) -> float:
    """Pure Python float work between ticks, about 30-60 ns an iteration (the budget experiment's load)."""
    acc = 0.0
    for i in range(n):
        acc += i * 1.5
    return acc


def replay_us(cfg, sent, substeps: int, work: int) -> tuple[float, float]:
    """The closed loop's own commands replayed into fresh wings through ``WingFleet.fly_rows`` (the same
    flight, bit for bit: JSBSim is deterministic), with ``_work(work)`` between ticks and nothing else:
    -> (us per aircraft-step of the whole replay, of which the work)."""
    from experiments.simulation.vehicles import SixDofVehicles

    fly = SixDofVehicles(cfg).fleet.fly_rows
    n = len(sent[0][0])
    pc = time.perf_counter
    w = 0.0
    t0 = pc()
    for left, right, throttle in sent:
        fly(left, right, throttle, substeps)
        a = pc()
        _work(work)
        w += pc() - a
    total = pc() - t0
    steps = len(sent) * substeps * n
    return total / steps * 1e6, w / steps * 1e6


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--duration", type=float, default=60.0)
    ap.add_argument("--config", type=Path, default=CONFIG)
    args = ap.parse_args()
    cfg = load_config(args.config, ["model=jsbsim", f"duration_s={args.duration:g}"])
    simulate(cfg.model_copy(update={"duration_s": 2.0}))  # warm: the design cache, imports
    run = build_run(cfg)
    sent: list = []
    parts, loop_s = timed_loop(run, sent)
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
    # the budget: the loop with everything but the wings' fly_rows taken away (its commands replayed),
    # then with growing Python work between ticks in its place; each row's ratio is to a bare run() taken
    # just before it. The first row is the floor of the ratio; the row where the ratio crosses 2 gives
    # the Python work per tick the closed loop may spend and still meet issue 21's target.
    print("budget: the closed loop's commands replayed through fly_rows, Python work between ticks "
          "(us per aircraft-step):")
    nonwing = (loop_s - parts["FDM steps + property I/O"]) / steps * 1e6
    for work in (0, 100, 300, 1000, 3000):
        b = bare_us(runs, v.substeps, 600, touch=False)
        tot, w = replay_us(cfg, sent, v.substeps, work)
        print(f"  work {w:6.2f}: replay {tot:6.2f}, ratio {tot / b:.2f} to bare {b:.2f} "
              f"(fly_rows in it {tot - w:.2f}, {(tot - w) / b:.2f}x bare)")
    print(f"  the closed loop's own work outside fly_rows: {nonwing:.2f} us per aircraft-step")
    # the vehicle alone: the same loop with the GPS, the formation, the guidance and the log switched off
    # (the bank command stays 0, so this flies another flight: a cost figure only, no result), each ratio
    # to a bare run() taken just after it: what the autopilot, sensors and the wings' I/O cost by themselves
    print("the vehicle alone (sensors, autopilot, FDM steps, rows; no GPS, formation, guidance or log), 2 runs:")
    for _ in range(2):
        alone = build_run(cfg)
        alone.use_gps = False
        alone.formation.update = lambda k, st: None
        alone.is_guidance[:] = False
        alone.recorder.record = lambda *a, **k: None
        alone.vehicles.extras = dict
        alone.vehicles.failure = lambda: None
        p_alone, s_alone = timed_loop(alone)
        b = bare_us([w._fdm.run for w in alone.vehicles.wings], v.substeps, 600, touch=False)
        fr = p_alone["FDM steps + property I/O"] / steps * 1e6
        print(f"  loop {s_alone / steps * 1e6:.2f} us per aircraft-step, ratio {s_alone / steps * 1e6 / b:.2f} to bare "
              f"{b:.2f} (fly_rows in it {fr:.2f}, {fr / b:.2f}x bare)")


if __name__ == "__main__":
    main()

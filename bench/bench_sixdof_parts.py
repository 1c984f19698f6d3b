"""Where a 6-DOF control tick goes, per part: today's SixDofVehicles.step against the fleet pieces.

Before: ``experiments.vehicles.SixDofVehicles.step`` (per aircraft: noise row, ``Autopilot.update``,
``mix_elevons``, ``JSBSimWing.fly``; then the fleet arrays). After: ``FleetDriver`` below, the same
tick from the fleet pieces (``autopilot.sensors.AttitudeSensors``, ``autopilot.fleet.FleetAutopilot``,
``fdm.jsbsim_fleet.WingFleet``) driving the wings of a second ``SixDofVehicles`` built from the same
config, without the runner (no guidance, formation, GPS or logging: setpoints held). Both trajectories
are checked equal bit for bit first. Each part is then timed alone, interleaved with the bare
round-robin ``run()`` of the same wings, and printed as a ratio to it (per aircraft FDM step).

    python bench/bench_sixdof_parts.py [--n 3] [--ticks 600]     # n != 3: a generated tree fleet
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from autopilot.fleet import FleetAutopilot  # noqa: E402
from autopilot.loops import mix_elevons  # noqa: E402
from autopilot.sensors import AttitudeSensors  # noqa: E402
from experiments.config import load_config, parse_config  # noqa: E402
from experiments.vehicles import STREAM_SENSORS, SixDofVehicles  # noqa: E402
from fdm.jsbsim_fleet import WingFleet  # noqa: E402

CONFIG = HERE.parent / "experiments" / "configs" / "imav2017.yaml"


class FleetDriver:
    """SixDofVehicles.step's tick from the fleet pieces, on the wings of ``v`` (which it then owns)."""

    def __init__(self, v: SixDofVehicles, backend: str = "auto", rows: bool | None = None) -> None:
        cfg, s = v.cfg, v.cfg.sensors
        self.v, self.dt, self.sub = v, v.dt_s, v.substeps
        self.autopilot = FleetAutopilot.from_autopilots(v.autopilots, backend)
        rngs = [np.random.default_rng(np.random.SeedSequence(cfg.seed, spawn_key=(STREAM_SENSORS, a.id)))
                for a in cfg.aircraft]
        self.sensors = AttitudeSensors(rngs, math.radians(s.attitude_noise_deg), math.radians(s.rate_noise_dps),
                                       math.radians(s.rate_bias_dps), s.altitude_noise_m, s.airspeed_noise_mps,
                                       s.climb_rate_noise_mps)
        self.wings = WingFleet(v.wings)
        # small fleets: the plain-float rows APIs end to end (one array of the states a tick, for the runner)
        self.use_rows = self.autopilot.backend == "scalar" if rows is None else rows
        self.rows = self.wings.sense()
        self._tuples = [w.sense() for w in v.wings]

    def step(self, bank, alt, speed) -> np.ndarray:
        if self.use_rows:
            cmds = self.autopilot.update_rows(self.dt, bank.tolist(), alt.tolist(), speed.tolist(),
                                              self.sensors.sense_rows(self._tuples))
            _, _, thr, left, right = zip(*cmds)
            self._tuples = self.wings.fly_rows(left, right, thr, self.sub)
            self.rows = np.array(self._tuples)
            return self.rows
        c = self.autopilot.update(self.dt, bank, alt, speed, self.sensors.sense(self.rows))
        self.rows = self.wings.fly(c.elevon_left, c.elevon_right, c.throttle, self.sub)
        return self.rows


def setpoints(v: SixDofVehicles, tick: int):
    """Held altitude and airspeed, a slowly varying bank (a turn, then its reversal)."""
    n = v.n
    bank = np.full(n, 0.35 * math.sin(2 * math.pi * tick / 900.0)) + 0.02 * np.arange(n)
    return bank, np.array([a.alt_m for a in v.cfg.aircraft]), np.array([a.airspeed_mps for a in v.cfg.aircraft])


def check_equal(cfg, ticks: int, **driver) -> None:
    old, new = SixDofVehicles(cfg), FleetDriver(SixDofVehicles(cfg), **driver)
    for t in range(ticks):
        b, a, s = setpoints(old, t)
        old.step(b, a, s)
        rows = new.step(b, a, s)
        if np.array(old._states).tobytes() != rows.tobytes():
            raise SystemExit(f"fleet pieces and SixDofVehicles.step differ at tick {t}")
    print(f"check: {ticks} ticks of {old.n} wings ({new.autopilot.backend} autopilot, "
          f"{'rows' if new.use_rows else 'arrays'}), the fleet pieces' states equal SixDofVehicles.step's bit for bit")


CHUNK = 20  # ticks: the parts take turns in chunks this long, so a change of the machine's load hits all


def interleaved(parts, ticks: int) -> dict[str, float]:
    """Seconds per tick of each part, the parts run in turns of CHUNK ticks over the same ticks."""
    acc = dict.fromkeys((name for name, _ in parts), 0.0)
    clock = time.perf_counter
    for start in range(0, ticks, CHUNK):
        span = range(start, min(ticks, start + CHUNK))
        for name, fn in parts:
            t0 = clock()
            for t in span:
                fn(t)
            acc[name] += clock() - t0
    return {k: v / ticks for k, v in acc.items()}


def measure(cfg, ticks: int) -> dict[str, float]:
    """Seconds per tick of each part, before and after, and of the bare run(): each on its own wings."""
    v_old = SixDofVehicles(cfg)
    drv = FleetDriver(SixDofVehicles(cfg))
    n, sub = v_old.n, v_old.substeps
    runs_bare = [w._fdm.run for w in SixDofVehicles(cfg).wings]
    sp = [setpoints(v_old, t) for t in range(ticks)]
    spl = [tuple(x.tolist() for x in p) for p in sp]

    def bare(runs):
        def f(t):
            for run in runs:
                for _ in range(sub):
                    run()
        return f

    def old_step(t):
        v_old.step(*sp[t])

    el, th = np.full(n, 0.05), np.full(n, 0.5)

    # the parts, each alone, on their own wings (their side effects must not touch the flying ones)
    v_parts, dp = SixDofVehicles(cfg), FleetDriver(SixDofVehicles(cfg))
    drv_arrays = FleetDriver(SixDofVehicles(cfg), rows=False)
    noises = [nz.next for nz in v_parts.noise]

    def old_noise(t):
        for nz in noises:
            nz()

    sd = v_parts._sd

    def old_autopilot(t):
        banks, alts, speeds = spl[t]
        for s, ap, bank, alt, speed, (bp, bq, br) in zip(v_parts._states, v_parts.autopilots, banks, alts, speeds,
                                                        v_parts.bias):
            e, a = ap.update(v_parts.dt_s, bank, alt, speed, s[6] + sd[0] * 0.1, s[7] + sd[1] * 0.1,
                             s[9] + bp + sd[2] * 0.1, s[10] + bq + sd[3] * 0.1, s[11] + br + sd[4] * 0.1,
                             s[2] + sd[5] * 0.1, s[5] + sd[6] * 0.1, s[12] + sd[7] * 0.1)[:2]
            mix_elevons(e, a)

    def old_io(t):  # fly() without FDM steps, and the fleet arrays from the tuples
        v_parts._read_all([w.fly(0.05, 0.05, 0.5, 0) for w in v_parts.wings])

    def new_step(t):
        drv.step(*sp[t])


    def new_step_arrays(t):
        drv_arrays.step(*sp[t])

    tuples = [w.sense() for w in dp.v.wings]

    def new_sensors_rows(t):
        dp.sensors.sense_rows(tuples)

    sensed_rows = dp.sensors.sense_rows(tuples)

    def new_autopilot_rows(t):
        b, a, s = spl[t]
        dp.autopilot.update_rows(dp.dt, b, a, s, sensed_rows)

    ell, thl = [0.05] * n, [0.5] * n

    def new_io_rows(t):
        np.array(dp.wings.fly_rows(ell, ell, thl, 0))

    def new_sensors(t):
        dp.sensors.sense(dp.rows)

    sense = dp.sensors.sense(dp.rows)

    def new_autopilot(t):
        b, a, s = sp[t]
        dp.autopilot.update(dp.dt, b, a, s, sense)

    def new_io(t):
        dp.wings.fly(el, el, th, 0)

    parts = [("bare", bare(runs_bare)), ("old_step", old_step), ("new_step", new_step),
             ("new_step_arrays", new_step_arrays), ("new_sensors_rows", new_sensors_rows),
             ("new_autopilot_rows", new_autopilot_rows), ("new_io_rows", new_io_rows),
             ("old_noise", old_noise), ("old_autopilot", old_autopilot), ("old_io", old_io),
             ("new_sensors", new_sensors), ("new_autopilot", new_autopilot), ("new_io", new_io)]
    return interleaved(parts, ticks)


def run_in_loop(cfg, ticks: int) -> dict[str, float]:
    """The FDM's run() as timed inside each closed loop (a timer around every call), against bare."""
    acc = {"old": 0.0, "new": 0.0}

    def wrap(w, key):
        run = w._fdm.run
        clock = time.perf_counter

        def timed_run():
            t0 = clock()
            r = run()
            acc[key] += clock() - t0
            return r
        w._run = timed_run

    v_old = SixDofVehicles(cfg)
    v_new = SixDofVehicles(cfg)
    v_bare = SixDofVehicles(cfg)
    for w in v_old.wings:
        wrap(w, "old")
    for w in v_new.wings:
        wrap(w, "new")
    drv = FleetDriver(v_new)
    sp = [setpoints(v_old, t) for t in range(ticks)]
    sub = v_old.substeps
    runs = [w._fdm.run for w in v_bare.wings]

    def bare(t):
        for run in runs:
            for _ in range(sub):
                run()
    acc0 = dict(acc)
    t = interleaved([("old", lambda t: v_old.step(*sp[t])), ("new", lambda t: drv.step(*sp[t])), ("bare", bare)], ticks)
    t_old, t_new, t_bare = t["old"], t["new"], t["bare"]
    acc = {k: (acc[k] - acc0[k]) / ticks for k in acc}
    return {"old_total": t_old / t_bare, "old_run": acc["old"] / t_bare, "new_total": t_new / t_bare,
            "new_run": acc["new"] / t_bare}


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--n", type=int, default=3, help="3: imav2017; otherwise a generated tree fleet")
    ap.add_argument("--ticks", type=int, default=600)
    ap.add_argument("--repeats", type=int, default=5)
    args = ap.parse_args()
    if args.n == 3:
        cfg = load_config(CONFIG, ["model=jsbsim"])
    else:
        from make_fleet import fleet_config

        cfg = parse_config(fleet_config(args.n, 10.0, "tree", "distributed", "jsbsim"))
    check_equal(cfg, min(args.ticks, 300))
    check_equal(cfg, min(args.ticks, 300), rows=False, backend="numpy")
    rows = [measure(cfg, args.ticks) for _ in range(args.repeats)]
    n, sub = len(cfg.aircraft), int(round(cfg.jsbsim.fdm_rate_hz / cfg.jsbsim.control_rate_hz))
    med = {k: float(np.median([r[k] for r in rows])) for k in rows[0]}
    # ratios to the bare run() taken in the same repeat, then the median over repeats
    bare = {k: float(np.median([r[k] / (r["bare"]) for r in rows])) for k in rows[0]}
    per_step = med["bare"] / (n * sub) * 1e6
    print(f"{n} wings, {sub} FDM steps a tick; bare round-robin run(): {per_step:.2f} us per aircraft-step "
          f"(median of {args.repeats})")
    print("per tick, as a multiple of the bare run() of the same tick (median of the per-repeat ratios):")
    print(f"  before  SixDofVehicles.step     {bare['old_step']:5.2f}   (overhead {bare['old_step'] - 1:.2f})")
    for k, label in (("old_noise", "noise rows"), ("old_autopilot", "Autopilot.update + mix"),
                     ("old_io", "fly()/sense() I/O + arrays")):
        print(f"          {label:26s} {bare[k]:5.2f}   ({med[k] / n * 1e6:.2f} us per aircraft-tick)")
    mode = "rows" if FleetDriver(SixDofVehicles(cfg)).use_rows else "arrays"
    print(f"  after   fleet pieces, {mode + ' (auto)':14s} {bare['new_step']:5.2f}   (overhead {bare['new_step'] - 1:.2f})")
    print(f"          fleet pieces, arrays        {bare['new_step_arrays']:5.2f}   (overhead {bare['new_step_arrays'] - 1:.2f})")
    for k, label in (("new_sensors", "AttitudeSensors.sense"), ("new_autopilot", "FleetAutopilot.update"),
                     ("new_io", "WingFleet.fly I/O"), ("new_sensors_rows", "AttitudeSensors.sense_rows"),
                     ("new_autopilot_rows", "FleetAutopilot.update_rows"), ("new_io_rows", "WingFleet.fly_rows I/O")):
        print(f"          {label:26s} {bare[k]:5.2f}   ({med[k] / n * 1e6:.2f} us per aircraft-tick)")
    loop = [run_in_loop(cfg, args.ticks) for _ in range(args.repeats)]
    lm = {k: float(np.median([r[k] for r in loop])) for k in loop[0]}
    print("run() timed inside the loop (a timer around each call; ratio to the bare run() of the same ticks):")
    print(f"  before: step {lm['old_total']:.2f} = run() {lm['old_run']:.2f} + the rest {lm['old_total'] - lm['old_run']:.2f}")
    print(f"  after:  step {lm['new_total']:.2f} = run() {lm['new_run']:.2f} + the rest {lm['new_total'] - lm['new_run']:.2f}")
    print(f"  overhead after / before: {(bare['new_step'] - 1) / (bare['old_step'] - 1):.2f} (auto), "
          f"{(bare['new_step_arrays'] - 1) / (bare['old_step'] - 1):.2f} (arrays)")


if __name__ == "__main__":
    main()

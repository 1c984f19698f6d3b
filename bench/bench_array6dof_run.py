"""imav2017 on model array6dof against model jsbsim and a bare round-robin FGFDMExec.run() (issue 40, item 3).

Measured in one run, on the same machine state: the 150 s imav2017 run's loop and setup + loop wall time
on ``model: array6dof`` and on ``model: jsbsim``, and the bare JSBSim baseline: ``FGFDMExec.run()`` of the
same 3 wings (built from the same config: same trim, same places), round-robin as the loop steps them,
for the same number of frames (150 s x fdm_rate_hz per wing), nothing else. Issue 40's first target:
array6dof loop <= 0.5x the bare run(), setup + loop <= 1.0x. The rounds interleave the three (bare,
jsbsim, array6dof, bare) and the ratios printed are the medians over the rounds, each against the mean
of the bare figures taken just before and after it, so a busy machine slows both sides alike.

The first array6dof set-up in a process (the twin's XML model read and its compiled kernels loaded from
numba's on-disk cache) is reported on its own, not judged; the judged set-ups are the later ones.

Then where the array6dof loop's time goes, per part (a second, instrumented run of the same config): the
vehicle's one compiled call per control tick (sensors, autopilot, mixing, commands, the twin's frames and
reads), the Python of the vehicle's step around it, the logged reads (log values, wind), and the rest of
the run loop (guidance, formation nodes and radio, GPS, recorder); the twin's frames inside the compiled
call timed apart (its frame kernel run k frames in one compiled call, from a flying state), the whole
compiled tick's work made inside compiled code against the same call made from Python (what no Python
at all would leave), the ticks at which some Python block has work due (what compiled stepping between
them would leave), and ``Fleet.run()`` by cProfile on a bare fleet (the frame kernel's call from Python,
as the jsbsim-style path makes it).

    python bench/bench_array6dof_run.py [--rounds 3]
"""

from __future__ import annotations

import argparse
import cProfile
import math
import pstats
import statistics
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

from experiments.simulation.config import load_config
from experiments.simulation.runner import simulate

CONFIG = Path(__file__).resolve().parents[1] / "experiments" / "configs" / "imav2017.yaml"


def bare_s(cfg, frames_per_wing: int) -> float:
    """Wall time of FGFDMExec.run() of the config's wings, round-robin per control tick (controls at trim)."""
    from experiments.simulation.vehicles import SixDofVehicles

    v = SixDofVehicles(cfg.model_copy(update={"model": "jsbsim"}))
    runs = [w._fdm.run for w in v.wings]  # the benchmark times raw JSBSim
    sub = v.substeps
    t0 = time.perf_counter()
    for _ in range(frames_per_wing // sub):
        for run in runs:
            for _ in range(sub):
                run()
    return time.perf_counter() - t0


class Timer:
    """Accumulated wall time of wrapped callables, by part."""

    def __init__(self):
        self.s: dict[str, float] = {}
        self.calls: dict[str, int] = {}

    def wrap(self, obj, name: str, part: str):
        f = getattr(obj, name)
        acc = self

        def timed(*a, **k):
            t0 = time.perf_counter()
            try:
                return f(*a, **k)
            finally:
                acc.s[part] = acc.s.get(part, 0.0) + time.perf_counter() - t0
                acc.calls[part] = acc.calls.get(part, 0) + 1

        setattr(obj, name, timed)
        return f


def parts(cfg) -> tuple[dict, dict, float]:
    """One instrumented array6dof run: seconds per part of the loop, calls, and the loop's wall time.

    The vehicle's control tick is one compiled call (experiments/simulation/vehicles/array6dof.py's
    ``_control_tick``: sensors, autopilot, mixing, commands, the twin's frames and its reads) inside
    ``ArraySixDofVehicles.step``, whose Python around it (gusts, setpoints, the noise draws, the twin's
    bookkeeping, the heading) is the step less the call."""
    import experiments.simulation.vehicles.array6dof as A6
    import fdm.array6dof_wings as AW

    t = Timer()
    build = A6._control_tick_kernel

    class Holder:  # the compiled call, wrapped where the vehicle takes it
        pass

    def timed_build():
        h = Holder()
        h.call = build()
        t.wrap(h, "call", "compiled tick")
        return h.call

    saved = [(A6.ArraySixDofVehicles, "step", t.wrap(A6.ArraySixDofVehicles, "step", "vehicle step")),
             (AW.ArrayWings, "log_into", t.wrap(AW.ArrayWings, "log_into", "wing I/O (log, wind)")),
             (AW.ArrayWings, "log_values", t.wrap(AW.ArrayWings, "log_values", "wing I/O (log, wind)")),
             (AW.ArrayWings, "wind_enu", t.wrap(AW.ArrayWings, "wind_enu", "wing I/O (log, wind)")),
             (AW.ArrayWings, "set_gust_enu", t.wrap(AW.ArrayWings, "set_gust_enu", "wing I/O (log, wind)")),
             (A6, "_control_tick_kernel", build)]
    A6._control_tick_kernel = timed_build
    try:
        r = simulate(cfg)
    finally:
        for obj, name, f in saved:
            setattr(obj, name, f)
    s = dict(t.s)
    step = s.pop("vehicle step", 0.0)
    gust = s.get("wing I/O (log, wind)", 0.0)  # (the gusts are written inside the step: none in imav2017)
    out = {"compiled tick: sensors, autopilot, mixing, commands, twin frames, reads": s.pop("compiled tick", 0.0)}
    out["vehicle step's Python around it (setpoints, draws, bookkeeping, heading)"] = \
        step - out["compiled tick: sensors, autopilot, mixing, commands, twin frames, reads"]
    out["wing I/O (log, wind)"] = gust
    out["rest of the loop (guidance, formation, GPS, log, runner)"] = r.loop_s - step - gust
    return out, t.calls, r.loop_s


def compiled_frame_us(cfg, k: int = 200) -> float:
    """Microseconds per frame of the twin's frame kernel run inside compiled code (no call overhead):
    ``_tick_kernel`` with k frames in one call, from the wings as they fly after 30 s of the run (closed
    loop), the last commands held. Held much longer than k frames the open-loop wing leaves its trim and
    the frames grow costlier (2000 frames from the initial conditions with the elevons at 0: 8.6 us against
    3.6 us for the first 200), so the figure is the best of 3 short stretches."""
    from fdm.array6dof_wings import _tick_kernel

    v = _flown(cfg, 30.0).vehicles
    w = v.fleet
    cmd = np.ascontiguousarray(v._cmd3.copy())
    out = np.zeros((13, w.n))
    w.tick_done(_tick_kernel(cmd, *w.tick_args(1), out), 1, out)  # compiled for these types, off the clock
    best = math.inf
    for _ in range(3):
        t0 = time.perf_counter()
        w.tick_done(_tick_kernel(cmd, *w.tick_args(k), out), k, out)
        best = min(best, (time.perf_counter() - t0) / k * 1e6)
    return best


class _NoBar:
    n = 0

    def update(self, k):
        pass


def _flown(cfg, duration_s: float):
    """The run's parts after flying duration_s of it (closed loop)."""
    from experiments.simulation.runner import build_run, fly

    run = build_run(cfg.model_copy(update={"duration_s": duration_s}))
    fly(run, _NoBar())
    return run


def control_tick_us(cfg, k: int = 300) -> tuple[float, float]:
    """(us per control tick of the vehicle's compiled call made from Python, as ``step`` makes it, with the
    twin's bookkeeping around it; us per tick of the same compiled call made k times inside compiled code):
    the difference is the call's cost from Python (its 38 arguments unboxed), not work. From the wings as
    they fly after 30 s, the last setpoints and noise draws held."""
    from numba import njit

    import experiments.simulation.vehicles.array6dof as A6

    v = _flown(cfg, 30.0).vehicles
    w, ap = v.fleet, v.autopilot
    tecs, consts, state, first = ap.kernel_state()
    draws = v.sensors.draws()
    head = (v.dt_s, first, tecs, consts, state, v._sp, v._sensed, v._cols, v._bias, v._std, draws, v._cmd5, v._cmd3)
    n_sub = v.substeps
    tick = A6._CONTROL_TICK
    best_py = math.inf
    for _ in range(3):
        t0 = time.perf_counter()
        for _ in range(k):
            w.tick_done(tick(*head, *w.tick_args(n_sub), v._sensed), n_sub, v._sensed)
        best_py = min(best_py, (time.perf_counter() - t0) / k * 1e6)

    @njit
    def many(n, args):
        r = tick(*args)
        for _ in range(n - 1):
            r = tick(*args)
        return r

    args = (*head, *w.tick_args(n_sub), v._sensed)
    many(1, args)  # compiled, off the clock
    t0 = time.perf_counter()
    many(k, args)
    return best_py, (time.perf_counter() - t0) / k * 1e6


def event_ticks(cfg) -> tuple[int, int, int]:
    """(control ticks, ticks at which a Python block has work: the GVF, the log, a radio delivery, a formation
    task or a new GPS fix, of which not GVF ticks): a run loop that stepped the wings in compiled code from one
    such tick to the next would still run Python at these."""
    from experiments.simulation.runner import build_run, fly

    run = build_run(cfg)
    f, g = run.formation, run.gps
    hit: set[int] = set()
    deliver, due, update = f.radio.deliver, f.clock.due, g.update

    def deliver_(tick):
        out = deliver(tick)
        if out:
            hit.add(tick)
        return out

    def due_(tick):
        out = due(tick)
        if len(out):
            hit.add(tick)
        return out

    last = [None]

    def update_(k, *a):
        r = update(k, *a)
        now = np.nan_to_num(np.asarray(g.fix_time_s, dtype=float), nan=-1.0)
        if last[0] is not None and not np.array_equal(now, last[0]):
            hit.add(k)
        last[0] = now
        return r

    f.radio.deliver, f.clock.due, g.update = deliver_, due_, update_
    fly(run, _NoBar())
    n = run.n_steps
    gvf = set(np.nonzero(run.is_guidance[:n])[0].tolist())
    every = gvf | set(range(0, n + 1, run.log_every)) | hit
    return n, len(every), len(every - gvf)


def fleet_profile(cfg, frames: int = 6000) -> list[tuple[str, float, int]]:
    """cProfile of Fleet.run() alone (3 wings at their trimmed start): per function, us per frame."""
    from experiments.simulation.vehicles import VEHICLES

    v = VEHICLES["array6dof"](cfg)
    fleet = v.fleet.fleet
    for _ in range(200):
        fleet.run()
    pr = cProfile.Profile()
    pr.enable()
    for _ in range(frames):
        fleet.run()
    pr.disable()
    st = pstats.Stats(pr)
    rows = []
    for (file, line, fn), (cc, nc, tt, ct, callers) in st.stats.items():
        rows.append((f"{Path(file).name}:{fn}", tt / frames * 1e6, nc // frames))
    rows.sort(key=lambda r: -r[1])
    return rows


def fresh_process(model: str) -> tuple[float, float]:
    """setup_s and loop_s of the 150 s imav2017 run in a new interpreter (the design and kernel caches on disk)."""
    code = ("from experiments.simulation.config import load_config\n"
            "from experiments.simulation.runner import simulate\n"
            f"r = simulate(load_config({str(CONFIG)!r}, ['model={model}'])); print(r.setup_s, r.loop_s)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True,
                         cwd=CONFIG.parents[2]).stdout.split()
    return float(out[-2]), float(out[-1])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--rounds", type=int, default=3)
    args = ap.parse_args()
    cfg_j = load_config(CONFIG, ["model=jsbsim"])
    cfg_a = load_config(CONFIG, ["model=array6dof"])
    frames = cfg_j.ticks(cfg_j.duration_s) * int(round(cfg_j.jsbsim.fdm_rate_hz / cfg_j.jsbsim.control_rate_hz))
    n = len(cfg_j.aircraft)
    t0 = time.perf_counter()
    first = simulate(cfg_a.model_copy(update={"duration_s": 5.0}))
    first_s = time.perf_counter() - t0
    simulate(cfg_j.model_copy(update={"duration_s": 5.0}))  # trim and gain design: cached per process
    rows = []
    for _ in range(args.rounds):
        b0 = bare_s(cfg_j, frames)
        j = simulate(cfg_j)
        a = simulate(cfg_a)
        b1 = bare_s(cfg_j, frames)
        bare = 0.5 * (b0 + b1)
        rows.append(dict(bare=bare, j_setup=j.setup_s, j_loop=j.loop_s, a_setup=a.setup_s, a_loop=a.loop_s,
                         ok=(j.status, a.status)))
    med = {k: statistics.median(r[k] for r in rows) for k in ("bare", "j_setup", "j_loop", "a_setup", "a_loop")}

    def ratio(num):
        return statistics.median(num(r) / r["bare"] for r in rows)

    def vs_jsbsim(num, den):
        return statistics.median(num(r) / den(r) for r in rows)

    hz = cfg_j.jsbsim.fdm_rate_hz
    print(f"imav2017, {n} wings, {cfg_j.duration_s:g} s = {frames} frames per wing at {hz:g} Hz "
          f"(median of {args.rounds} interleaved rounds; statuses {rows[0]['ok']})")
    per = med["bare"] / (frames * n) * 1e6
    print(f"  bare FGFDMExec.run() round-robin:  {med['bare']:.3f} s  ({per:.2f} us per aircraft-frame)")
    j_loop, j_all = ratio(lambda r: r["j_loop"]), ratio(lambda r: r["j_setup"] + r["j_loop"])
    print(f"  jsbsim:     setup {med['j_setup']:.3f} s  loop {med['j_loop']:.3f} s  ->  loop {j_loop:.2f}x, "
          f"setup + loop {j_all:.2f}x bare")
    a_loop, a_all = ratio(lambda r: r["a_loop"]), ratio(lambda r: r["a_setup"] + r["a_loop"])
    print(f"  array6dof:  setup {med['a_setup']:.3f} s  loop {med['a_loop']:.3f} s  ->  loop {a_loop:.2f}x "
          f"(target <= 0.5: {'met' if a_loop <= 0.5 else 'NOT met'}), setup + loop {a_all:.2f}x "
          f"(target <= 1.0: {'met' if a_all <= 1.0 else 'NOT met'}) bare")
    loop_r = vs_jsbsim(lambda r: r["a_loop"], lambda r: r["j_loop"])
    all_r = vs_jsbsim(lambda r: r["a_setup"] + r["a_loop"], lambda r: r["j_setup"] + r["j_loop"])
    print(f"  array6dof / jsbsim:  loop {loop_r:.2f}x, setup + loop {all_r:.2f}x")
    print(f"  first array6dof run in this process (5 s): setup {first.setup_s:.3f} s (twin model read, kernels "
          f"from the disk cache; reported, not judged), wall with the run's imports {first_s:.3f} s")
    for model in ("jsbsim", "array6dof"):  # a fresh process each, as `dcfsim run` is
        setup, loop = fresh_process(model)
        print(f"  fresh process, model {model}: setup {setup:.3f} s, loop {loop:.3f} s (setup + loop "
              f"{(setup + loop) / med['bare']:.2f}x bare; reported, not judged)")
    s, calls, loop = parts(cfg_a)
    ticks = cfg_a.ticks(cfg_a.duration_s)
    print(f"array6dof loop by part (instrumented run, loop {loop:.3f} s, {ticks} control ticks):")
    for k, v in s.items():
        print(f"  {k:74s} {v:7.3f} s  {v / loop * 100:5.1f} %  {v / ticks * 1e6:7.1f} us per tick")
    us = compiled_frame_us(cfg_a)
    fr = us * frames * 1e-6
    print(f"  of the compiled tick, the twin's frames (kernel alone, {us:.2f} us per frame of {n} wings, best of 3):"
          f" {fr:.3f} s  {fr / loop * 100:5.1f} %  {fr / ticks * 1e6:7.1f} us per tick")
    py_us, work_us = control_tick_us(cfg_a)
    print(f"  the compiled tick's work (made inside compiled code): {work_us:.1f} us per tick, {work_us * ticks * 1e-6:.3f} s"
          f" = {work_us * ticks * 1e-6 / med['bare']:.2f}x bare; made from Python with the twin's bookkeeping:"
          f" {py_us:.1f} us per tick (the call's {py_us - work_us:.1f} us: 38 arguments unboxed)")
    n_t, n_ev, n_other = event_ticks(cfg_a)
    print(f"  ticks with Python work due (the GVF, the log, a radio delivery, a formation task, a GPS fix): {n_ev} of"
          f" {n_t} ({100 * n_ev / n_t:.0f} %; {n_other} besides the GVF's): stepping the wings in compiled code"
          f" between them would leave {100 * (n_t - n_ev) / n_t:.0f} % of the ticks without Python")
    prof = fleet_profile(cfg_a)
    total = sum(r[1] for r in prof)
    print(f"Fleet.run() alone, cProfile ({n} wings; {total:.1f} us per frame under the profiler), top parts:")
    for name, us, nc in prof[:12]:
        print(f"  {name:58s} {us:6.2f} us per frame  ({nc} calls)")


if __name__ == "__main__":
    main()

"""Cost of the full 6-DOF closed loop per aircraft-step against the bare JSBSim run() of the same model.

Closed loop = the JSBSim wings (pack, ESC and avionics inside the model), sensors, autopilot (60 Hz),
GVF guidance (20 Hz), on-board formation nodes and radio, GPS, logging: the marginal cost of one more
FDM step of one aircraft, from the difference of two runs of imav2017 (model: jsbsim) of different
lengths (set-up, trim and gain design cancel). Bare = ``FGFDMExec.run()`` of the same wings, built
from the same config (same trim, same places), stepped as the loop steps them: round-robin over the
fleet, ``fdm_rate_hz / control_rate_hz`` steps each per tick, nothing else. Also printed: one wing
run alone in a tight loop (hot caches, the lower bound), and setup + loop of the whole imav2017
150 s run. Blocks are interleaved and repeated; each figure is the best of its repeats, so a busy
machine slows both sides of a ratio alike rather than one of them.

    python bench/bench_sixdof.py
"""

from __future__ import annotations

import time
from pathlib import Path

from experiments.config import load_config
from experiments.runner import simulate
from experiments.vehicles import SixDofVehicles

CONFIG = Path(__file__).resolve().parents[1] / "experiments" / "configs" / "imav2017.yaml"


def bare_fleet_us(cfg, seconds: float = 10.0) -> float:
    """run() of the config's wings, round-robin as the loop steps them, controls at their trim."""
    v = SixDofVehicles(cfg)
    runs = [w._fdm.run for w in v.wings]  # the benchmark times raw JSBSim
    n_ticks = int(seconds * cfg.jsbsim.control_rate_hz)
    sub = v.substeps
    t0 = time.perf_counter()
    for _ in range(n_ticks):
        for run in runs:
            for _ in range(sub):
                run()
    return (time.perf_counter() - t0) / (n_ticks * sub * len(runs)) * 1e6


def bare_single_us(cfg, n: int = 6000) -> float:
    run = SixDofVehicles(cfg).wings[0]._fdm.run
    t0 = time.perf_counter()
    for _ in range(n):
        run()
    return (time.perf_counter() - t0) / n * 1e6


def main() -> None:
    cfg = load_config(CONFIG, ["model=jsbsim"])
    fdm_hz = cfg.jsbsim.fdm_rate_hz
    n_ac = len(cfg.aircraft)
    simulate(cfg.model_copy(update={"duration_s": 5.0}))  # warm-up: trim and gain design are cached
    short, long_ = 30.0, 150.0
    fleet, single, marginal, walls = [], [], [], []
    for _ in range(3):
        fleet.append(bare_fleet_us(cfg))
        single.append(bare_single_us(cfg))
        w_short = simulate(cfg.model_copy(update={"duration_s": short})).wall_time_s
        w_long = simulate(cfg.model_copy(update={"duration_s": long_})).wall_time_s
        marginal.append((w_long - w_short) / ((long_ - short) * fdm_hz * n_ac) * 1e6)
        walls.append(w_long)
    b_fleet, b_single, m = min(fleet), min(single), min(marginal)
    print(f"bare JSBSim run(), fleet round-robin: {b_fleet:.2f} us per aircraft-step "
          f"(repeats {', '.join(f'{x:.2f}' for x in fleet)})")
    print(f"bare JSBSim run(), one wing alone:    {b_single:.2f} us per step")
    print(f"closed loop, marginal:                {m:.2f} us per aircraft-step "
          f"(repeats {', '.join(f'{x:.2f}' for x in marginal)})")
    print(f"ratio closed loop / bare fleet run(): {m / b_fleet:.2f} (target <= 2)")
    print(f"ratio closed loop / bare single run(): {m / b_single:.2f}")
    print(f"imav2017 model=jsbsim, {n_ac} aircraft, {long_:.0f} s: setup + loop {min(walls):.2f} s wall "
          f"({long_ / min(walls):.0f}x real time; target 1 s)")


if __name__ == "__main__":
    main()

"""Cost of the full 6-DOF closed loop per aircraft-step against the bare JSBSim run() of the same model.

Closed loop = the JSBSim wings (pack, ESC and avionics inside the model), sensors, autopilot (60 Hz),
GVF guidance (20 Hz), on-board formation nodes and radio, GPS, logging: the marginal cost of one more
FDM step of one aircraft, from the difference of a 20 s and a 60 s run of imav2017 (model: jsbsim)
(set-up, trim and gain design cancel). Bare = ``FGFDMExec.run()`` of the same wings, built
from the same config (same trim, same places), stepped as the loop steps them: round-robin over the
fleet, ``fdm_rate_hz / control_rate_hz`` steps each per tick, nothing else. Also printed: one wing
run alone in a tight loop (hot caches), and setup + loop of the whole imav2017 150 s run (best of
2) against the bare run() of its aircraft-steps (issue 21's target: <= 3x). Each closed-loop figure
is paired with bare figures taken just before and after it; the ratio printed is the median of 5 such
pairs, so a busy machine slows both sides of a ratio alike.

    python bench/bench_sixdof.py
"""

from __future__ import annotations

import time
from pathlib import Path

from experiments.simulation.config import load_config
from experiments.simulation.runner import simulate
from experiments.simulation.vehicles import SixDofVehicles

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
    short, long_ = 20.0, 60.0
    rows = []
    for _ in range(5):
        # each closed-loop figure is paired with bare figures taken just before and after it, so a
        # change of the machine's load between blocks does not land on one side of the ratio only
        before = bare_fleet_us(cfg, 3.0)
        w_short = simulate(cfg.model_copy(update={"duration_s": short})).wall_time_s
        w_long = simulate(cfg.model_copy(update={"duration_s": long_})).wall_time_s
        after = bare_fleet_us(cfg, 3.0)
        marginal = (w_long - w_short) / ((long_ - short) * fdm_hz * n_ac) * 1e6
        bare = 0.5 * (before + after)
        rows.append((marginal / bare, marginal, bare))
    rows.sort()
    ratio, marginal, bare = rows[len(rows) // 2]
    single = bare_single_us(cfg)
    full = min(simulate(cfg.model_copy(update={"duration_s": 150.0})).wall_time_s for _ in range(2))
    print(f"bare JSBSim run(), fleet round-robin: {bare:.2f} us per aircraft-step (one wing alone: {single:.2f} us)")
    print(f"closed loop, marginal:                {marginal:.2f} us per aircraft-step")
    print(f"ratio closed loop / bare run():       {ratio:.2f} (target <= 2; median of 5 paired repeats, "
          f"all: {', '.join(f'{r[0]:.2f}' for r in rows)})")
    steps = cfg.ticks(150.0) * int(round(fdm_hz / cfg.jsbsim.control_rate_hz)) * n_ac
    bare_full = steps * bare * 1e-6  # the bare run() of the same aircraft-steps, at the paired bare figure
    print(f"imav2017 model=jsbsim, {n_ac} aircraft, 150 s: setup + loop {full:.2f} s wall "
          f"({150.0 / full:.0f}x real time); {full / bare_full:.2f}x the bare run() of its {steps} aircraft-steps "
          f"({bare_full:.2f} s; target <= 3x)")


if __name__ == "__main__":
    main()

"""Cost per aircraft-step of the kinematic fleet with formation in matrix form (chain graph), N = 3, 100, 10 000.

GPS navigation (the default) at every size, and truth navigation (an ideal INS) at 10 000 beside it.

Measures the runner's own loop (GVF, fleet step, matrix consensus at 2 Hz, logging at 10 Hz) and,
in the same run, a per-aircraft loop written the way single-aircraft demo scripts are (one small
NumPy computation per aircraft per step) for the ratio. Prints microseconds per aircraft-step:
"whole run" divides the wall time of a run by its aircraft-steps (set-up included); "marginal" is
the cost of one more step, from the difference of the loop times of a run and one twice as long.

    python bench/bench_kinematic.py [--quick]
"""

from __future__ import annotations

import argparse
import math
import time

import numpy as np

from experiments.simulation.config import parse_config
from experiments.simulation.runner import simulate


def fleet_config(n: int, duration_s: float, log_dt_s: float = 0.1, navigation: str = "gps") -> dict:
    rng = np.random.default_rng(n)
    th = rng.uniform(-math.pi, math.pi, n)
    r = rng.uniform(20.0, 90.0, n)
    return {
        "name": f"bench{n}", "seed": 1, "duration_s": duration_s, "dt_s": 0.02, "log_dt_s": log_dt_s,
        "trajectory": {"radius_m": 60.0, "direction": "cw"},
        "formation": {"mode": "matrix", "engage_s": 0.0, "gain_m_per_rad": 5.0, "max_radius_change_m": 12.0, "period_s": 0.5,
                      "graph": {"edges": [[i, i + 1] for i in range(n - 1)] or [[0, 0]]}},
        "area": {"radius_m": 1000.0},
        "sensors": {"navigation": navigation},
        "aircraft": [
            {"id": i, "east_m": float(r[i] * math.cos(th[i])), "north_m": float(r[i] * math.sin(th[i])),
             "alt_m": 50.0, "course_deg": float(rng.uniform(0, 360)), "airspeed_mps": 11.0}
            for i in range(n)
        ],
    }


def per_aircraft_loop(n: int, steps: int) -> float:
    """Reference: each aircraft its own small NumPy GVF + unicycle update, as a single-UAV script does."""
    rng = np.random.default_rng(0)
    p = [rng.uniform(-80, 80, 2) for _ in range(n)]
    psi = list(rng.uniform(-math.pi, math.pi, n))
    E = np.array([[0.0, 1.0], [-1.0, 0.0]])
    H = 2 * np.eye(2)
    ke, kd, V, R, dt = 1e-3, 1.0, 11.0, 60.0, 0.02
    t0 = time.perf_counter()
    for _ in range(steps):
        for i in range(n):
            pv = p[i]
            e = pv @ pv - R * R
            nv = 2 * pv
            tau = E @ nv
            pd = tau - ke * e * nv
            m = np.array([math.cos(psi[i]), math.sin(psi[i])]) * V
            pdd = (E - ke * e * np.eye(2)) @ H @ m - ke * (nv @ m) * nv
            md = pd / np.linalg.norm(pd)
            ff = (pd[0] * pdd[1] - pd[1] * pdd[0]) / (pd @ pd)
            u = ff + kd * (m[0] * md[1] - m[1] * md[0]) / V
            phi = np.clip(np.arctan(V * u / 9.81), -0.7, 0.7)
            psi[i] += 9.81 * np.tan(phi) / V * dt
            p[i] = pv + V * np.array([math.cos(psi[i]), math.sin(psi[i])]) * dt
    return time.perf_counter() - t0


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="shorter runs (for a smoke check)")
    args = ap.parse_args()
    sizes = {3: 200.0, 100: 100.0, 10_000: 10.0}
    if args.quick:
        sizes = {k: v / 10 for k, v in sizes.items()}
    print(f"{'N':>7} {'nav':>6} {'steps':>7} {'wall s':>8} {'us/ac-step whole run':>21} {'marginal':>9} {'x real time':>12}")
    results = {}
    runs = [(n, d, "gps") for n, d in sizes.items()] + [(10_000, sizes[10_000], "truth")]
    for n, duration, nav in runs:
        cfg = parse_config(fleet_config(n, duration, navigation=nav))
        simulate(cfg.model_copy(update={"duration_s": 1.0}))  # warm-up
        r = simulate(cfg)
        r2 = simulate(cfg.model_copy(update={"duration_s": 2 * duration}))
        steps = cfg.ticks(duration)
        us = r.wall_time_s / (steps * n) * 1e6
        # the loop's own time (summary timing.loop_s): the set-up, which varies by tenths of a second from run to
        # run at 10 000 aircraft (config dump, per-aircraft streams), would otherwise swamp the difference
        marginal = (r2.loop_s - r.loop_s) / (steps * n) * 1e6
        results[(n, nav)] = marginal
        print(f"{n:>7} {nav:>6} {steps:>7} {r.wall_time_s:>8.3f} {us:>21.4f} {marginal:>9.4f} {duration / r.wall_time_s:>12.1f}")
    n_ref, steps_ref = 100, 200 if not args.quick else 50
    ref_us = per_aircraft_loop(n_ref, steps_ref) / (n_ref * steps_ref) * 1e6
    print(f"\nper-aircraft loop reference (N={n_ref}): {ref_us:.2f} us/aircraft-step")
    for (n, nav), us in results.items():
        print(f"ratio per-aircraft loop / dcfsim (marginal) at N={n}, {nav} navigation: {ref_us / us:.0f}x")
    print(f"target at N=10000: <= 0.1 us/aircraft-step -> marginal {results[(10_000, 'gps')]:.4f} with GPS navigation"
          f" (the default: a fix per aircraft at 4 Hz, dead-reckoned at the guidance rate), "
          f"{results[(10_000, 'truth')]:.4f} with truth navigation")


if __name__ == "__main__":
    main()

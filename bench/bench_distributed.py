"""100 aircraft on a tree with on-board formation nodes, the radio and the GPS, kinematic model.

Prints the real-time factor of the distributed run (target >= 50x) and, in the same run, the matrix
form on the same fleet for the ratio of what the on-board nodes and the radio cost.

    python bench/bench_distributed.py [--n 100] [--duration 120]
"""

from __future__ import annotations

import argparse
import math

import numpy as np

from experiments.simulation.config import parse_config
from experiments.simulation.runner import simulate


def tree_fleet(n: int, duration_s: float, mode: str) -> dict:
    rng = np.random.default_rng(n)
    R = 150.0
    th = rng.uniform(-math.pi, math.pi, n)
    r = rng.uniform(0.5 * R, 1.5 * R, n)
    edges = [[(i - 1) // 2, i] for i in range(1, n)]  # binary tree
    return {
        "name": f"tree{n}", "seed": 1, "duration_s": duration_s, "dt_s": 0.02, "log_dt_s": 0.1,
        "trajectory": {"radius_m": R, "direction": "cw"},
        "guidance": {"ke": 1.0 / R**2},
        "formation": {"mode": mode, "engage_s": 10.0, "gain_m_per_rad": 10.0, "max_radius_change_m": 0.2 * R,
                      "period_s": 0.5, "graph": {"edges": edges, "desired_phase_deg": [360.0 / n] * (n - 1)}},
        "area": {"radius_m": 3 * R},
        "aircraft": [
            {"id": i, "east_m": float(r[i] * math.cos(th[i])), "north_m": float(r[i] * math.sin(th[i])),
             "alt_m": 50.0 + 3.0 * i, "course_deg": float(rng.uniform(0, 360)), "airspeed_mps": 11.0}
            for i in range(n)
        ],
    }


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--n", type=int, default=100)
    ap.add_argument("--duration", type=float, default=120.0)
    args = ap.parse_args()
    walls = {}
    for mode in ("distributed", "matrix"):
        cfg = parse_config(tree_fleet(args.n, args.duration, mode))
        simulate(cfg.model_copy(update={"duration_s": 2.0}))  # warm-up
        r = simulate(cfg)
        walls[mode] = r.wall_time_s
        msgs = r.dataset.attrs["messages_json"]
        print(f"{mode:>12}: {args.n} aircraft, {args.duration:.0f} s simulated in {r.wall_time_s:.2f} s wall"
              f" -> {args.duration / r.wall_time_s:.0f}x real time  {msgs[:120] if mode == 'distributed' else ''}")
    print(f"distributed / matrix wall-time ratio: {walls['distributed'] / walls['matrix']:.2f}")
    print(f"target: >= 50x real time distributed -> {args.duration / walls['distributed']:.0f}x")


if __name__ == "__main__":
    main()

"""Write the config of a generated fleet: N kinematic aircraft on a tree (or chain) around one circle.

The aircraft start at seeded random places in a ring around the circle (radius R = 150 m by default,
scaled up with N so that the fleet has room), with random courses, 11 m/s, staggered altitudes; the
formation graph is a binary tree (edge k joins aircraft (k - 1) // 2 and k) or a chain, with the
desired phase offsets spread evenly (360 / N degrees per edge). Used by the large-fleet benches and
for any big study:

    python bench/make_fleet.py --n 10000 --duration 10 --out runs/fleet10000.yaml
    dcfsim run runs/fleet10000.yaml --out runs/fleet10000
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import numpy as np
import yaml


def fleet_config(n: int, duration_s: float, graph: str = "tree", mode: str = "matrix", model: str = "kinematic",
                 radius_m: float = 150.0, seed: int = 1) -> dict:
    """The config (a plain dict, as read from YAML) of an n-aircraft fleet."""
    rng = np.random.default_rng(n)
    R = float(radius_m)
    th = rng.uniform(-math.pi, math.pi, n)
    r = rng.uniform(0.5 * R, 1.5 * R, n)
    if graph == "tree":
        edges = [[(i - 1) // 2, i] for i in range(1, n)]
    elif graph == "chain":
        edges = [[i, i + 1] for i in range(n - 1)]
    else:
        raise ValueError(f"graph: tree or chain, got {graph!r}")
    cfg = {
        "name": f"fleet{n}", "seed": seed, "model": model, "duration_s": float(duration_s), "dt_s": 0.02, "log_dt_s": 0.1,
        "trajectory": {"radius_m": R, "direction": "cw"},
        "guidance": {"ke": 1.0 / R**2},
        "formation": {"mode": mode, "engage_s": min(10.0, duration_s / 2), "gain_m_per_rad": 10.0,
                      "max_radius_change_m": 0.2 * R, "period_s": 0.5},
        "area": {"radius_m": 3 * R},
        "aircraft": [
            {"id": i, "east_m": round(float(r[i] * math.cos(th[i])), 3), "north_m": round(float(r[i] * math.sin(th[i])), 3),
             "alt_m": 50.0 + 3.0 * (i % 100), "course_deg": round(float(rng.uniform(0, 360)), 3), "airspeed_mps": 11.0}
            for i in range(n)
        ],
    }
    if edges:
        cfg["formation"]["graph"] = {"edges": edges, "desired_phase_deg": [round(360.0 / n, 9)] * len(edges)}
    return cfg


def fleet_yaml(cfg: dict) -> str:
    dumper = getattr(yaml, "CSafeDumper", yaml.SafeDumper)
    return yaml.dump(cfg, Dumper=dumper, sort_keys=False, default_flow_style=None, width=200)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, required=True, help="number of aircraft")
    ap.add_argument("--duration", type=float, default=10.0, help="run length (s)")
    ap.add_argument("--graph", choices=("tree", "chain"), default="tree")
    ap.add_argument("--mode", choices=("matrix", "distributed"), default="matrix")
    ap.add_argument("--model", choices=("kinematic", "jsbsim"), default="kinematic")
    ap.add_argument("--radius", type=float, default=150.0, help="circle radius R (m)")
    ap.add_argument("--out", type=Path, required=True, help="YAML file to write")
    args = ap.parse_args()
    cfg = fleet_config(args.n, args.duration, args.graph, args.mode, args.model, args.radius)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(fleet_yaml(cfg))
    print(f"{args.n} aircraft, {args.graph} graph, {args.mode}, {args.model}, {args.duration:g} s -> {args.out}")


if __name__ == "__main__":
    main()

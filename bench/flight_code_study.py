"""The flight-code study (docs/flight-code.md): the paper's law and Paparazzi's dcf module, over random draws.

Scenarios (kinematic model unless --model): ``imav2017`` (3 aircraft, rendezvous), ``spread`` (3, 120 deg
offsets) and ``splay`` (3-5 aircraft in a chain, 360/N offsets), each from random initial phases on the
circle (draw d: seed d). Variants: ``paper`` and ``paparazzi`` (the law with its node and its guidance),
and the paper's law with one of the module's differences at a time:

    no_predict   formation.predict_phase false (the module predicts nothing)
    timeout_1.5  formation.timeout_s 1.5
    truncate     phases on the air truncated toward zero instead of rounded
    wrap_first   e = wrap(theta_i - theta_j) - delta, not wrapped again (registered here as a law)
    no_clip      max_radius_change_m 1000 m
    phi_pprz     guidance.phi paparazzi (normalised ellipse, safe mode)

Per run: convergence time at the config's tolerance (0.05 rad) and at 0.1 rad, final and steady edge
errors, whether any row entered the long-way region (|wrap(theta_i - theta_j) - delta| > pi, from the true
phases after engage), whether any commanded radius fell under 1 m (the module's safe mode), and max |u_r|.

    .venv/bin/python bench/flight_code_study.py --draws 50 --workers 2 --out runs/flight_code/flight_code.json
    .venv/bin/python bench/flight_code_study.py --report runs/flight_code/flight_code.json   # the tables
"""

from __future__ import annotations

import argparse
import json
import math
import time
from multiprocessing import Pool
from pathlib import Path

import numpy as np

SCENARIOS = ("imav2017", "spread", "splay")
MAIN = ("paper", "paparazzi")
ABLATIONS = ("no_predict", "timeout_1.5", "truncate", "wrap_first", "no_clip", "phi_pprz")
R, V, DURATION, ENGAGE = 30.0, 11.0, 150.0, 20.0


def _register_variants():
    """The study's own variants, in the worker: a law and a quantiser (never shipped)."""
    import formation.node as node
    from fdm.earth import wrap_pi
    from formation.laws import LAWS, ConsensusLaw

    class WrapFirstLaw(ConsensusLaw):
        name = "wrap_first"
        predictions_apply = False

        def errors(self, theta_i, theta_j, offset_rad):
            return wrap_pi(np.asarray(theta_i) - theta_j) - offset_rad

    LAWS["wrap_first"] = WrapFirstLaw
    if not hasattr(node, "_rounding_quantise"):
        node._rounding_quantise = node.quantise


def _truncating(theta_rad, quantum_rad):
    from fdm.earth import wrap_pi

    if quantum_rad <= 0.0:
        return theta_rad
    return math.trunc(float(wrap_pi(theta_rad)) / quantum_rad) * quantum_rad


def scenario_config(scenario: str, draw: int, model: str = "kinematic") -> dict:
    rng = np.random.default_rng(np.random.SeedSequence(24, spawn_key=(SCENARIOS.index(scenario), draw)))
    n = {"imav2017": 3, "spread": 3}.get(scenario) or int(rng.integers(3, 6))
    offset = {"imav2017": 0.0, "spread": 120.0}.get(scenario, 360.0 / n)
    phases = rng.uniform(-math.pi, math.pi, n)
    aircraft = []
    for k, th in enumerate(phases):  # on the circle, flying clockwise along it
        heading = th - math.pi / 2
        aircraft.append({"id": k + 1, "east_m": R * math.cos(th), "north_m": R * math.sin(th), "alt_m": 40.0 + 10.0 * k,
                         "course_deg": (90.0 - math.degrees(heading)) % 360.0, "airspeed_mps": V})
    return {
        "name": f"{scenario}_{draw}", "seed": draw, "model": model, "duration_s": DURATION,
        "trajectory": {"type": "circle", "radius_m": R, "direction": "cw"},
        "guidance": {"ke": 1.0e-3, "kd": 0.6, "max_bank_deg": 40.0},
        "formation": {"engage_s": ENGAGE, "gain_m_per_rad": 10.0, "max_radius_change_m": 10.0, "period_s": 0.5,
                      "graph": {"edges": [[k + 1, k + 2] for k in range(n - 1)],
                                "desired_phase_deg": [offset] * (n - 1)}},
        "aircraft": aircraft,
    }


def variant(data: dict, name: str) -> dict:
    f, g = data["formation"], data["guidance"]
    if name == "paparazzi":
        f["law"] = "paparazzi"
    elif name == "no_predict":
        f["predict_phase"] = False
    elif name == "timeout_1.5":
        f["timeout_s"] = 1.5
    elif name == "wrap_first":
        f["law"] = "wrap_first"
    elif name == "no_clip":
        f["max_radius_change_m"] = 1000.0
    elif name == "phi_pprz":
        g["phi"] = "paparazzi"
    return data


def measure(ds) -> dict:
    from experiments.analysis.metrics import convergence_time
    from fdm.earth import wrap_pi

    t = ds.time.values
    err = ds.edge_error_rad.values
    after = t >= ENGAGE - 1e-9
    theta = np.arctan2(ds.north_m.values, ds.east_m.values)
    ids = [int(a) for a in ds.aircraft.values]
    long_way = False
    for tail, head, z in zip(ds.edge_tail.values, ds.edge_head.values, ds.edge_desired_rad.values):
        i, j = ids.index(int(tail)), ids.index(int(head))
        d = wrap_pi(theta[after, i] - theta[after, j])
        long_way |= bool(np.any(np.abs(d - z) > math.pi) or np.any(np.abs(-d + z) > math.pi))
    u = ds.radius_cmd_m.values[after] - R
    steady = t >= t[-1] - (t[-1] - ENGAGE) / 3.0
    return {
        "conv_s": convergence_time(t, err, ENGAGE, 0.05),
        "conv_0.1_s": convergence_time(t, err, ENGAGE, 0.1),
        "final_err_rad": float(np.max(np.abs(err[-1]))),
        "steady_abs_bias_rad": float(np.max(np.abs(np.mean(err[steady], axis=0)))),
        "long_way": long_way,
        "safe_mode": bool(np.any(ds.radius_cmd_m.values[after] < 1.0)),
        "max_abs_u_m": float(np.max(np.abs(u))),
        "status": ds.attrs["status"],
    }


def run_one(job) -> dict:
    scenario, draw, name, model = job
    import formation.node as node
    from experiments.simulation.config import parse_config
    from experiments.simulation.runner import simulate

    _register_variants()
    node.quantise = _truncating if name == "truncate" else node._rounding_quantise
    cfg = parse_config(variant(scenario_config(scenario, draw, model), name))
    t0 = time.perf_counter()
    ds = simulate(cfg).dataset
    return {"scenario": scenario, "draw": draw, "variant": name, "model": model,
            "n_aircraft": len(cfg.aircraft), "wall_s": time.perf_counter() - t0, **measure(ds)}


def _pct(values, q):
    return float(np.percentile(values, q)) if values else None


def table(rows: list[dict]) -> str:
    out = ["| model | scenario | variant | draws | converged (0.05 rad) | t_conv median [p10, p90] s | "
           "converged (0.1 rad) | t_0.1 median [p10, p90] s | final err median / max rad | long-way region | safe mode | max abs u_r median m |",
           "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    keys = sorted({(r["model"], r["scenario"], r["variant"]) for r in rows},
                  key=lambda k: (k[0], SCENARIOS.index(k[1]), (MAIN + ABLATIONS).index(k[2])))
    for model, sc, var in keys:
        rs = [r for r in rows if (r["model"], r["scenario"], r["variant"]) == (model, sc, var)]
        n = len(rs)

        def conv(key):
            c = [r[key] for r in rs if r[key] is not None]
            return (f"{len(c)}/{n}", f"{_pct(c, 50):.1f} [{_pct(c, 10):.1f}, {_pct(c, 90):.1f}]" if c else "-")

        c5, c10 = conv("conv_s"), conv("conv_0.1_s")
        fe = [r["final_err_rad"] for r in rs]
        out.append(f"| {model} | {sc} | {var} | {n} | {c5[0]} | {c5[1]} | {c10[0]} | {c10[1]} | "
                   f"{np.median(fe):.3f} / {np.max(fe):.3f} | {sum(r['long_way'] for r in rs)}/{n} | "
                   f"{sum(r['safe_mode'] for r in rs)}/{n} | {np.median([r['max_abs_u_m'] for r in rs]):.1f} |")
    return "\n".join(out)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--draws", type=int, default=50)
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--model", default="kinematic")
    p.add_argument("--scenarios", nargs="*", default=list(SCENARIOS))
    p.add_argument("--variants", nargs="*", default=list(MAIN))
    p.add_argument("--out", type=Path)
    p.add_argument("--report", type=Path, nargs="*", help="print the tables of saved results and stop")
    args = p.parse_args(argv)
    if args.report:
        rows = [r for f in args.report for r in (json.loads(f.read_text())["runs"] if f.suffix == ".json" else
                                                 [json.loads(x) for x in f.read_text().splitlines()])]
        print(table(rows))
        return 0
    # draw by draw, every scenario and variant of a draw together: a study cut short stays balanced
    jobs = [(s, d, v, args.model) for d in range(args.draws) for s in args.scenarios for v in args.variants]
    rows = []
    partial = None if args.out is None else args.out.with_suffix(".partial.jsonl")
    if partial is not None:
        partial.parent.mkdir(parents=True, exist_ok=True)
        rows = [json.loads(line) for line in partial.read_text().splitlines()] if partial.exists() else []
    done = {(r["scenario"], r["draw"], r["variant"], r["model"]) for r in rows}
    with Pool(args.workers) as pool:
        for row in pool.imap(run_one, [j for j in jobs if j not in done], chunksize=1):
            rows.append(row)
            if partial is not None:
                with partial.open("a") as fh:
                    fh.write(json.dumps(row) + "\n")
    if args.out:
        args.out.write_text(json.dumps({"draws": args.draws, "model": args.model, "runs": rows}, indent=0) + "\n")
        partial.unlink()
    print(table(rows))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

"""The fleet autopilot's compiled loops against one Autopilot.update per wing, by fleet size, in one run.

Per control tick of n wings: the per-wing ``autopilot.loops.Autopilot.update`` + ``mix_elevons`` (the
readable reference), ``FleetAutopilot.update`` (arrays in, ``FleetCommand`` out), ``FleetAutopilot.update_rows``
(plain floats in and out) and ``FleetAutopilot.sense_update`` (the sensors' arithmetic and the loops in one
compiled call, buffers given: what model array6dof's tick runs). All three are the same compiled code
(autopilot/kernels.py); they differ by their conversions. Interleaved in short turns so that a noisy machine
slows all alike; prints microseconds per wing-tick and the ratios to the per-wing loop.

    python bench/bench_fleet_autopilot.py [--n 3 8 16 32 100] [--vertical tecs|classic]
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from autopilot.design import PlantCoefficients, design_gains
from autopilot.fleet import FleetAutopilot, FleetSense, TecsSettings
from autopilot.loops import TECS, Autopilot, mix_elevons
from autopilot.sensors import SENSE_COLUMNS

COEFFS = PlantCoefficients(11.0, 9.4, 31.5, 2.4, 94.7, 23.8, 0.47, 10.5, 0.083, 0.50, 0.46, 0.083)
DT = 1.0 / 60.0


def one_size(n: int, vertical: str, ticks: int = 400, turns: int = 10) -> dict[str, float]:
    g = design_gains(COEFFS)
    ts = TecsSettings(10.5, 0.6, 0.8) if vertical == "tecs" else None
    aps = [Autopilot(g, 0.7, TECS(g, 10.5, 0.6, 0.8) if ts else None) for _ in range(n)]
    fleet = FleetAutopilot([g] * n, 0.7, [ts] * n if ts else None)
    rows_fleet = FleetAutopilot([g] * n, 0.7, [ts] * n if ts else None)
    buf_fleet = FleetAutopilot([g] * n, 0.7, [ts] * n if ts else None)
    rng = np.random.default_rng(n)
    x = np.array([0.0, 0.05, 0.0, 0.0, 0.0, 100.0, 11.0, 0.0]) + rng.normal(size=(ticks, n, 8)) * 0.05
    sp = np.array([0.2, 100.0, 11.0])[None, :, None] + rng.normal(size=(ticks, 3, n)) * 0.1
    xl, spl = x.tolist(), sp.tolist()
    senses = [FleetSense(*(x[t][:, j].copy() for j in range(8))) for t in range(ticks)]
    truth = np.zeros((ticks, 13, n))
    truth[:, list(SENSE_COLUMNS), :] = x.transpose(0, 2, 1)
    cols = np.array(SENSE_COLUMNS, dtype=np.int64)
    bias, std, draws = np.zeros((n, 3)), np.zeros(8), np.zeros((n, 8))
    out = np.empty((5, n))

    def per_wing(t):
        b, a, s = spl[t]
        for k, ap in enumerate(aps):
            e, ail, _ = ap.update(DT, b[k], a[k], s[k], *xl[t][k])
            mix_elevons(e, ail)

    def arrays(t):
        fleet.update(DT, sp[t][0], sp[t][1], sp[t][2], senses[t])

    def rows(t):
        b, a, s = spl[t]
        rows_fleet.update_rows(DT, b, a, s, xl[t])

    def compiled(t):
        buf_fleet.sense_update(DT, sp[t][0], sp[t][1], sp[t][2], truth[t], cols, bias, std, draws, out)

    parts = {"per_wing": per_wing, "update": arrays, "rows": rows, "sense_update": compiled}
    for fn in parts.values():  # compiled code loaded (numba's disk cache) before timing
        fn(0)
    acc = dict.fromkeys(parts, 0.0)
    chunk = ticks // turns
    for c in range(turns):
        for name, fn in parts.items():
            t0 = time.perf_counter()
            for t in range(c * chunk, (c + 1) * chunk):
                fn(t)
            acc[name] += time.perf_counter() - t0
    return {k: v / (turns * chunk * n) * 1e6 for k, v in acc.items()}


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--n", type=int, nargs="*", default=[3, 8, 16, 32, 100])
    ap.add_argument("--vertical", choices=("tecs", "classic"), default="tecs")
    args = ap.parse_args()
    print(f"us per wing-tick ({args.vertical}); ratio to Autopilot.update per wing in brackets")
    for n in args.n:
        r = one_size(n, args.vertical)
        base = r["per_wing"]
        print(f"  n={n:4d}: per wing {base:6.2f}   update {r['update']:6.2f} ({r['update'] / base:4.2f})   "
              f"rows {r['rows']:6.2f} ({r['rows'] / base:4.2f})   sense_update {r['sense_update']:6.2f} "
              f"({r['sense_update'] / base:4.2f})")


if __name__ == "__main__":
    main()

"""Cost of the shared turbulence field, measured in one run (2-core VM: read the ratios, not the times).

- set-up: building the field of a run (two groups of Fourier modes per field; one field, or one per
  aircraft with correlation: independent) and its memory, which grow with the mode count only, not
  with the flying area or the duration;
- sampling: one call per control tick for the fleet, per aircraft-sample, at 3 and 100 aircraft;
- in a run: turbulence_light.yaml (3 aircraft, 150 s) on both models with the spatial field against
  the same run in the steady wind only (wall time of simulate(), trim included for the 6-DOF model).

    python bench/bench_turbulence.py
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from experiments.simulation.config import load_config  # noqa: E402
from experiments.simulation.runner import simulate  # noqa: E402
from fdm.turbulence import FleetAir, milspec_low_altitude  # noqa: E402

CONFIG = Path(__file__).resolve().parents[1] / "experiments" / "configs" / "turbulence_light.yaml"


def _best(f, repeat=5):
    best = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        f()
        best = min(best, time.perf_counter() - t0)
    return best


def main() -> None:
    scales = milspec_low_altitude(7.7, 50.0)
    seq = np.random.SeedSequence(2017)
    for modes in (500, 1000, 2000):
        setup = _best(lambda: FleetAir(scales, (3.0, 0.0), "spatial", 3, seq, modes))
        air = FleetAir(scales, (3.0, 0.0), "spatial", 3, seq, modes)
        print(f"modes {modes:5d}: set-up {setup * 1e3:6.2f} ms, memory {air.fields[0].nbytes / 1e3:6.1f} kB per field")
    for n in (3, 100):
        air = FleetAir(scales, (3.0, 0.0), "spatial", n, seq)
        p = np.random.default_rng(0).uniform(-100, 100, (3, n))
        calls = 200
        t = _best(lambda: [air.gust(0.1 * i, *p) for i in range(calls)]) / calls
        print(f"sampling, {n:3d} aircraft, 1000 modes: {t * 1e6:7.1f} us per tick, {t / n * 1e6:6.2f} us per aircraft-sample")
    cfg = load_config(CONFIG)
    calm = cfg.model_copy(update={"wind": cfg.wind.model_copy(update={"turbulence": None})})
    for model in ("kinematic", "jsbsim"):
        walls = {}
        for label, c in (("steady wind", calm), ("spatial field", cfg)):
            c = c.model_copy(update={"model": model})
            simulate(c)  # warm-up (trim cache for the 6-DOF model)
            walls[label] = min(simulate(c).wall_time_s for _ in range(2))
        print(f"{model:9s} turbulence_light, 150 s: steady wind {walls['steady wind']:.2f} s, spatial field "
              f"{walls['spatial field']:.2f} s wall: ratio {walls['spatial field'] / walls['steady wind']:.2f}")


if __name__ == "__main__":
    main()

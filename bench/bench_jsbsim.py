"""Benchmark of the JSBSim wing adapter: property access paths and per-step overhead.

Prints ratios measured in one run (absolute times depend on the machine and its load). Not a
timed test. Run: python bench/bench_jsbsim.py
"""

from __future__ import annotations

import time

from fdm.jsbsim_wing import JSBSimWing, WingInit, WingParams


def _per_call_us(fn, n: int) -> float:
    t = time.perf_counter()
    for _ in range(n):
        fn()
    return (time.perf_counter() - t) / n * 1e6


def main() -> int:
    w = JSBSimWing(WingParams(), WingInit(alpha_rad=0.08, elevator=0.5, throttle=0.5), seed=1)
    fdm = w._fdm  # the benchmark compares raw JSBSim access paths against the adapter's
    name = "velocities/vt-fps"
    node = fdm.get_property_manager().get_node(name)
    bound = node.get_double_value
    n = 200_000
    access = {
        "fdm[name]": _per_call_us(lambda: fdm[name], n),
        "fdm.get_property_value(name)": _per_call_us(lambda: fdm.get_property_value(name), n),
        "node.get_double_value()": _per_call_us(lambda: node.get_double_value(), n),
        "bound get_double_value": _per_call_us(bound, n),
    }
    base = access["bound get_double_value"]
    print("property read (us, ratio to the bound node getter the adapter uses):")
    for k, v in access.items():
        print(f"  {k:32s} {v:7.3f}  x{v / base:5.2f}")

    m = 12_000
    raw = _per_call_us(fdm.run, m)
    step = _per_call_us(lambda: w.step(1), m)
    fly = _per_call_us(lambda: w.fly(0.1, 0.1, 0.5, 2), m // 2) / 2
    sense = _per_call_us(w.sense, 20_000)
    log = _per_call_us(w.log_values, 20_000)
    state = _per_call_us(w.state, 20_000)
    print(f"JSBSim run() {raw:.2f} us (the pack and ESC run inside it); adapter step {step:.2f} us (x{step / raw:.2f}); "
          f"fly (controls, 2 steps, sense) {fly:.2f} us per step (x{fly / raw:.2f})")
    print(f"sense() {sense:.2f} us (x{sense / raw:.2f} of a run), log_values() {log:.2f} us (x{log / raw:.2f}), "
          f"state() {state:.2f} us (x{state / raw:.2f})")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

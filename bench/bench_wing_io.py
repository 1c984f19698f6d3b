"""Per-tick cost of reading and writing the JSBSim wings: the property access routes the JSBSim Python API
offers, and one pass over the fleet (fdm/jsbsim_fleet.py WingFleet.fly) against a fly() call per wing.

Times the I/O alone (fly with no FDM step: the commands written, the autopilot's view read and
converted to SI/ENU, the rows gathered into one array), interleaved in one run so a noisy machine
slows both sides alike; prints ratios new / old.

    python bench/bench_wing_io.py [--n 3 30]
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from fdm.jsbsim_fleet import WingFleet
from fdm.jsbsim_wing import JSBSimWing, WingInit, WingParams


def per_call_ns(fn, number: int, repeat: int = 5) -> float:
    best = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        for _ in range(number):
            fn()
        best = min(best, time.perf_counter() - t0)
    return best / number * 1e9


def access_routes() -> None:
    w = JSBSimWing(WingParams(), WingInit(throttle=0.5), seed=0)
    fdm = w._fdm
    name = "attitude/phi-rad"
    node = fdm.get_property_manager().get_node(name)
    bound = node.get_double_value
    rows = [("fdm[name]", lambda: fdm[name]), ("fdm.get_property_value(name)", lambda: fdm.get_property_value(name)),
            ("node.get_double_value()", lambda: node.get_double_value()), ("bound get_double_value", bound)]
    base = None
    print("one property read, by route (ns per read; ratio to the bound node's):")
    times = [(label, per_call_ns(f, 50000)) for label, f in rows]
    base = times[-1][1]
    for label, t in times:
        print(f"  {label:30s} {t:7.0f} ns  {t / base:5.2f}")
    setter = node.set_double_value
    tw = [("fdm[name] = x", lambda: fdm.__setitem__("fcs/throttle-cmd-norm", 0.5)),
          ("fdm.set_property_value", lambda: fdm.set_property_value("fcs/throttle-cmd-norm", 0.5)),
          ("bound set_double_value", lambda: setter(0.0))]
    times = [(label, per_call_ns(f, 50000)) for label, f in tw]
    print("one property write, by route:")
    for label, t in times:
        print(f"  {label:30s} {t:7.0f} ns  {t / times[-1][1]:5.2f}")


def fleet_io(n: int) -> None:
    wings = [JSBSimWing(WingParams(), WingInit(east_m=10.0 * k, throttle=0.5), seed=k) for k in range(n)]
    for w in wings:
        w.step(1)  # out of the fresh state: fly() takes its hot path
    fleet = WingFleet(wings)  # convert="auto": wing by wing below fdm.jsbsim_fleet.ARRAYS_FROM, arrays from it
    left, right, thr = np.full(n, 0.05), np.full(n, 0.04), np.full(n, 0.5)

    def old():  # what SixDofVehicles.step does today: a fly() per wing, then one array of the tuples
        ll, rr, tt = left.tolist(), right.tolist(), thr.tolist()
        np.array([w.fly(a, b, c, 0) for w, a, b, c in zip(wings, ll, rr, tt)])

    def new():
        fleet.fly(left, right, thr, 0)

    def old_log():
        np.array([w.log_values() for w in wings], dtype=float)

    ratios, logs = [], []
    for _ in range(5):  # interleaved pairs
        to, tn = per_call_ns(old, 2000, 3), per_call_ns(new, 2000, 3)
        ratios.append((tn / to, to, tn))
        lo, ln = per_call_ns(old_log, 2000, 3), per_call_ns(fleet.log_values, 2000, 3)
        logs.append((ln / lo, lo, ln))
    ratios.sort()
    logs.sort()
    r, to, tn = ratios[2]
    print(f"{n} wings ({fleet.convert} conversion), per tick, FDM steps excluded: fly() per wing {to / 1e3:.2f} us, WingFleet.fly {tn / 1e3:.2f} us"
          f" ({to / n:.0f} -> {tn / n:.0f} ns per wing); ratio new/old {r:.2f} (median of 5: "
          f"{', '.join(f'{x[0]:.2f}' for x in ratios)})")
    r, lo, ln = logs[2]
    print(f"{n} wings, log read: log_values() per wing {lo / 1e3:.2f} us, WingFleet.log_values {ln / 1e3:.2f} us;"
          f" ratio new/old {r:.2f}")
    t0 = time.perf_counter()
    runs = [w._fdm.run for w in wings]
    for _ in range(200):
        for run in runs:
            run()
    bare = (time.perf_counter() - t0) / (200 * n) * 1e6
    print(f"   (a bare run() here: {bare:.2f} us per wing-step; the old I/O is {to / n / 1e3 / (2 * bare):.1%} of "
          f"a tick's two steps, the new {tn / n / 1e3 / (2 * bare):.1%})")


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--n", type=int, nargs="*", default=[3, 30])
    args = ap.parse_args()
    access_routes()
    for n in args.n:
        fleet_io(n)


if __name__ == "__main__":
    main()

"""Cost of the live outputs, and the pacing error.

1. Cost at --speed 0 on a 100-aircraft kinematic run (the chain of bench_kinematic.py): the run's loop
   time per logged frame (what producing a frame costs) against the time the live outputs take per
   frame when the saved run is streamed to them as fast as possible, with one Tacview client reading
   (our own, in another process) and MAVLink going to a UDP port that nobody reads. Ratio in one run.
2. Pacing at --speed 1: a shortened run replayed at wall-clock pace (through the outputs); the
   error is (wall elapsed - simulated elapsed) / simulated elapsed.

    python bench/bench_live.py [--quick] [--pace-s 30]
"""

from __future__ import annotations

import argparse
import socket
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import numpy as np  # noqa: E402

from bench_kinematic import fleet_config  # noqa: E402
from experiments.simulation.config import parse_config  # noqa: E402
from experiments.analysis.live import Pacer, meta_of  # noqa: E402
from experiments.analysis.live.mavlink import MavlinkOutput  # noqa: E402
from experiments.analysis.live.replay import row_variables  # noqa: E402
from experiments.analysis.live.tacview import TacviewOutput  # noqa: E402
from experiments.simulation.runner import simulate  # noqa: E402


def _free_udp_port() -> int:
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def _free_tcp_port() -> int:
    s = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def stream_cost(ds, outputs, reader: bool) -> tuple[float, dict]:
    """Seconds spent in the outputs' frame() over the whole dataset (and per output)."""
    names = row_variables(ds)
    cols = {n: np.asarray(ds[n].values, dtype=float) for n in names}
    err = np.asarray(ds.edge_error_rad.values, dtype=float)
    proc = None
    tv = [o for o in outputs if isinstance(o, TacviewOutput)]
    if reader and tv:  # the client in a process of its own: it must not share the interpreter's lock
        import subprocess

        port = _free_tcp_port()
        tv[0].port = port
        code = ("import sys; from experiments.analysis.live.tacview import TacviewClient; import time\n"
                "while True:\n    try:\n        c = TacviewClient('127.0.0.1', %d); break\n"
                "    except OSError: time.sleep(0.05)\n"
                "c.read(timeout_s=300); print(len(c.frames))" % port)
        proc = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True)
    meta = meta_of(ds)
    for o in outputs:
        o.open(meta)
    per = {type(o).__name__: 0.0 for o in outputs}
    total = 0.0
    for i, t in enumerate(ds.time.values):
        rows = {n: c[i] for n, c in cols.items()}
        for o in outputs:
            t0 = time.perf_counter()
            o.frame(float(t), rows, err[i])
            dt = time.perf_counter() - t0
            per[type(o).__name__] += dt
            total += dt
    for o in outputs:
        o.close()
    if proc is not None:
        per["tacview frames read by the client"] = int(proc.communicate(timeout=120)[0].strip() or 0)
    return total, per


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="30 s run instead of 150 s; 10 s of pacing")
    ap.add_argument("--pace-s", type=float, default=None, help="simulated seconds of the pacing check")
    ap.add_argument("--aircraft", type=int, default=100)
    args = ap.parse_args()
    duration = 30.0 if args.quick else 150.0
    n = args.aircraft

    res = simulate(parse_config(fleet_config(n, duration)))
    ds = res.dataset
    frames = ds.sizes["time"]
    produce = res.loop_s / frames
    print(f"{n}-aircraft kinematic run, {duration:g} s, {frames} logged frames: loop {res.loop_s:.3f} s, "
          f"{produce * 1e3:.3f} ms per frame")
    for label, reader, rate in (("one Tacview client reading, MAVLink positions at 10 Hz", True, 10.0),
                                ("no Tacview client, MAVLink positions at 10 Hz", False, 10.0),
                                ("no Tacview client, MAVLink positions at 5 Hz", False, 5.0)):
        outs = [TacviewOutput(port=0, wait_for_clients=1 if reader else 0, wait_timeout_s=30),
                MavlinkOutput(port=_free_udp_port(), rate_hz=rate)]
        total, per = stream_cost(ds, outs, reader)
        parts = ", ".join(f"{k} {v / frames * 1e3:.3f} ms" if isinstance(v, float) else f"{k} {v}" for k, v in per.items())
        print(f"  live outputs at speed 0, {label}: {total / frames * 1e3:.3f} ms per frame ({parts}); "
              f"cost ratio {total / res.loop_s:.3f} of the loop")

    pace_s = args.pace_s if args.pace_s is not None else (10.0 if args.quick else 30.0)
    small = simulate(parse_config(fleet_config(3, max(pace_s, 1.0)))).dataset
    pacer = Pacer(1.0)
    outs = [TacviewOutput(port=0), MavlinkOutput(port=_free_udp_port())]
    meta = meta_of(small)
    cols = {k: np.asarray(small[k].values, dtype=float) for k in row_variables(small)}
    err = small.edge_error_rad.values
    for o in outs:
        o.open(meta)
    for i, t in enumerate(small.time.values):
        pacer.wait(float(t))
        for o in outs:
            o.frame(float(t), {k: c[i] for k, c in cols.items()}, err[i])
    sim_s, wall_s = pacer.elapsed()
    for o in outs:
        o.close()
    print(f"pacing at speed 1 over {sim_s:.1f} s of simulated time: wall {wall_s:.4f} s, error "
          f"{(wall_s - sim_s) / sim_s * 100:+.3f} %, largest lateness {pacer.max_lag_s * 1e3:.2f} ms")


if __name__ == "__main__":
    main()

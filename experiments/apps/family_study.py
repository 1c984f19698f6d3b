"""The family of plausible wings (issue 18): each member's aircraft figures, and every 6-DOF finding as a
band over the family.

Two reports, both read-only on what they are given:

- ``python -m experiments.apps.family_study aircraft [--out DIR]``: for every member of
  ``aircraft/derive_wing15.py``'s FAMILY (its committed JSBSim files), the 11 m/s trim, the derivatives
  read back from the flown model (``fdm.linmodel.stability_derivatives``), the stall, the cruise
  endurance and the lateral modes; ``aircraft_family.json`` and a Markdown table.
- ``python -m experiments.apps.family_study runs RUN_DIR``: the family study's sweep folder
  (``experiments/sweeps/wing_family_study.yaml``): per scenario and member the seeds' mean of the study
  metrics (each finished run's ``row.json``) and the bank's standard deviation over the last 50 s (read
  from its ``timeseries.nc``), then per scenario the band over the family and the member at each end;
  ``family_bands.json`` and Markdown tables into RUN_DIR.
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import numpy as np

from experiments.analysis.outputs import read_dataset, write_json

FAMILY = ("wing15", "wing15_wl08", "wing15_wl20", "wing15_elsmall", "wing15_ellarge", "wing15_light",
          "wing15_heavy", "wing15_sm05", "wing15_sm10")
DERIVATIVES = ("CL_alpha", "CL_de", "CLmax", "alpha_stall_deg", "Cm_alpha", "Cm_de", "Cm_q", "CY_beta", "Cl_beta",
               "Cl_p", "Cl_r", "Cl_da", "Cn_beta", "Cn_p", "Cn_r", "Cn_da")
# the run metrics the bands are given for (summary.csv columns), and the bank's std (from the runs)
RUN_METRICS = ("convergence_time_s", "phase_error_band_rad", "radius_error_band_m", "bank_saturated_s",
               "energy_used_wh", "bank_std_deg")
BANK_STD_WINDOW_S = 50.0


def member_figures(model: str) -> dict:
    """The aircraft figures of one member (its committed JSBSim files), at the report's conditions."""
    from experiments.apps.aircraft_report import CRUISE_MPS, TRIM_SOC, static_margin
    from fdm.battery import endurance_s
    from fdm.jsbsim_wing import JSBSimWing, WingInit, WingParams
    from fdm.linmodel import modes, stability_derivatives, state_matrix
    from fdm.trim import min_level_speed, trim_level

    w = JSBSimWing(WingParams(model=model), WingInit(soc=TRIM_SOC), seed=0)
    cruise = trim_level(w, CRUISE_MPS)
    der = stability_derivatives(w, cruise)
    mode_list = {m.name: m for m in modes(state_matrix(w, trim_level(w, CRUISE_MPS)))}
    stall, limit = min_level_speed(w, search_wing=JSBSimWing(WingParams(model=model), WingInit(soc=TRIM_SOC), seed=0))
    dr, sp = mode_list.get("dutch_roll"), mode_list.get("spiral")
    return {"model": model, "mass_kg": w.mass_properties()["mass_kg"], "static_margin": static_margin(w, cruise),
            "cruise_alpha_deg": math.degrees(cruise.alpha_rad), "cruise_elevator_deg": math.degrees(cruise.elevator_rad),
            "cruise_power_w": cruise.power_w, "endurance_min_3s1p": endurance_s(w.battery.params, cruise.power_w) / 60,
            "stall_speed_mps": stall.airspeed_mps, "stall_limit": limit, "stall_alpha_deg": math.degrees(stall.alpha_rad),
            "dutch_roll": None if dr is None else {"real": dr.real, "imag": dr.imag, "damping_ratio": dr.damping_ratio},
            "spiral": None if sp is None else sp.real, "derivatives": der}


def aircraft_table(rows: list[dict]) -> str:
    head = ("member", "margin", "cruise elev. (deg)", "cruise W", "endurance 3S1P (min)", "stall (m/s)",
            "CLmax / alpha", "Cm_de", "Cn_beta", "Cn_p", "Cl_beta", "Cl_da", "dutch roll zeta", "spiral (1/s)")
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r in rows:
        d = r["derivatives"]
        lines.append("| " + " | ".join([
            r["model"], f"{r['static_margin']:.3f}", f"{r['cruise_elevator_deg']:.2f}", f"{r['cruise_power_w']:.1f}",
            f"{r['endurance_min_3s1p']:.1f}", f"{r['stall_speed_mps']:.2f} ({r['stall_limit']})",
            f"{d['CLmax']:.3f} / {d['alpha_stall_deg']:.1f}", f"{d['Cm_de']:.3f}", f"{d['Cn_beta']:.4f}",
            f"{d['Cn_p']:.4f}", f"{d['Cl_beta']:.3f}", f"{d['Cl_da']:.3f}",
            "-" if r["dutch_roll"] is None else f"{r['dutch_roll']['damping_ratio']:.3f}",
            "-" if r["spiral"] is None else f"{r['spiral']:+.3f}"]) + " |")
    return "\n".join(lines)


def bank_std_deg(run_dir: Path, window_s: float = BANK_STD_WINDOW_S) -> float:
    """Largest over the fleet of the bank's standard deviation over the run's last ``window_s``."""
    ds = read_dataset(run_dir / "timeseries.nc")
    t = ds.time.values
    last = t >= t[-1] - window_s - 1e-9
    bank = np.asarray(ds.bank_rad.values)[last]
    return float(np.degrees(np.nanmax(np.nanstd(bank, axis=0))))


SWEEP = Path(__file__).resolve().parents[1] / "sweeps" / "wing_family_study.yaml"


def run_bands(run_dir: Path, sweep_file: Path = SWEEP) -> dict:
    """Per scenario and member, the seeds' mean of each metric; per scenario, the band over the family.

    The runs are the sweep file's (known by their config hash); those with a finished row in RUN_DIR count,
    so a study stopped part way gives the bands of what it flew (``runs`` says how many).
    """
    import json

    from experiments.apps.sweep import ROW_FILE, load_sweep

    cells: dict = {}
    for run in load_sweep(sweep_file).runs:
        folder = run_dir / "runs" / run.run_id
        try:
            r = json.loads((folder / ROW_FILE).read_text())
        except (OSError, ValueError):
            continue
        if r.get("config_hash") != run.config_hash:
            continue
        key = (run.parameters["scenario"], run.parameters["jsbsim.aircraft"])
        vals = {m: r.get(m) for m in RUN_METRICS if m != "bank_std_deg"}
        vals["bank_std_deg"] = bank_std_deg(folder)
        vals["ok"] = r.get("status") == "ok"
        vals["status"] = r.get("status")
        vals["seed"] = run.parameters["seed"]
        cells.setdefault(key, []).append(vals)
    out: dict = {}
    for (scenario, member), runs in cells.items():
        mean = {}
        ok = [v for v in runs if v["ok"]]  # a run that stopped (ground strike, ...) gives no metric: it failed
        for m in RUN_METRICS:
            xs = [v[m] for v in ok if v[m] is not None and not (isinstance(v[m], float) and math.isnan(v[m]))]
            mean[m] = float(np.mean(xs)) if xs else None
            mean[m + "_max"] = float(np.max(xs)) if xs else None
        mean["runs"], mean["converged"] = len(runs), sum(v["convergence_time_s"] is not None for v in ok)
        mean["failed"] = {str(v["seed"]): v["status"] for v in runs if not v["ok"]}
        mean["seeds"] = sorted(v["seed"] for v in runs)
        out.setdefault(scenario, {})[member] = mean
    bands = {}
    for scenario, members in out.items():
        b = {}
        for m in RUN_METRICS:
            have = {k: v[m] for k, v in members.items() if v[m] is not None}
            if have:
                lo, hi = min(have, key=have.get), max(have, key=have.get)
                b[m] = {"low": have[lo], "low_member": lo, "high": have[hi], "high_member": hi,
                        "central": members.get("wing15", {}).get(m)}
        b["runs"] = sum(v["runs"] for v in members.values())
        b["converged"] = sum(v["converged"] for v in members.values())
        b["failed"] = sum(len(v["failed"]) for v in members.values())
        # the members where a seed did not converge (or failed): converged / runs
        b["short"] = {k: f"{v['converged']}/{v['runs']}" for k, v in members.items() if v["converged"] < v["runs"]}
        bands[scenario] = b
    return {"per_member": out, "bands": bands}


def bands_table(bands: dict) -> str:
    lines = ["| scenario | runs (converged, failed) | members not converged in every seed | "
             "convergence (s): central, band [member] | bank std (deg) | phase-error band (rad) | energy (Wh) |",
             "|---|---|---|---|---|---|---|"]

    def cell(b, m, fmt):
        if m not in b:
            return "-"
        x = b[m]
        c = "-" if x["central"] is None else format(x["central"], fmt)
        return (f"{c}; {format(x['low'], fmt)} [{x['low_member'].removeprefix('wing15_') or 'central'}] - "
                f"{format(x['high'], fmt)} [{x['high_member'].removeprefix('wing15_') or 'central'}]")

    for scenario, b in bands.items():
        short = ", ".join(f"{k.removeprefix('wing15_') or 'central'} {v}" for k, v in b["short"].items()) or "none"
        lines.append(f"| {scenario} | {b['runs']} ({b['converged']}, {b['failed']}) | {short} | "
                     f"{cell(b, 'convergence_time_s', '.1f')} | "
                     f"{cell(b, 'bank_std_deg', '.2f')} | {cell(b, 'phase_error_band_rad', '.3f')} | "
                     f"{cell(b, 'energy_used_wh', '.2f')} |")
    return "\n".join(lines)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="what", required=True)
    a = sub.add_parser("aircraft", help="each member's aircraft figures")
    a.add_argument("--out", type=Path, default=Path("runs") / "aircraft-family")
    a.add_argument("--member", action="append", choices=FAMILY)
    r = sub.add_parser("runs", help="the family study's bands, from its sweep folder")
    r.add_argument("run_dir", type=Path)
    r.add_argument("--sweep", type=Path, default=SWEEP, help="the sweep file (default: the family study's)")
    args = ap.parse_args(argv)
    if args.what == "aircraft":
        rows = [member_figures(m) for m in (args.member or FAMILY)]
        args.out.mkdir(parents=True, exist_ok=True)
        write_json(args.out / "aircraft_family.json", rows)
        print(aircraft_table(rows))
        return 0
    res = run_bands(args.run_dir, args.sweep)
    write_json(args.run_dir / "family_bands.json", res)
    print(bands_table(res["bands"]))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

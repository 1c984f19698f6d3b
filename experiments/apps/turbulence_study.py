"""The turbulence study's picture and table, read from a finished sweep's summary.csv.

Owns the figure of ``experiments/sweeps/turbulence_study.yaml`` (the study metrics against the
turbulence intensity, one line per correlation of the shared field, kinematic beside 6-DOF) and the
markdown table of ranges over the seeds. It reads saved results only.

    python -m experiments.apps.turbulence_study SWEEP_OUT_DIR OUT.png [--table]
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import numpy as np

from experiments.apps.sweep import read_summary

KEY_W20 = "wind.turbulence.windspeed_20ft_mps"
KEY_CORR = "wind.turbulence.correlation"
CORRELATIONS = ("spatial", "independent", "identical")
CORR_STYLE = {"spatial": ("-", "o"), "independent": (":", "v"), "identical": ("--", "s")}
METRICS = {
    "phase_error_band_rad": ("steady-state phase-error band (rad)", 1.0),
    "radius_error_band_m": ("steady-state radius-error band (m)", 1.0),
    "convergence_time_2tol_s": ("convergence to 0.1 rad (s)", 1.0),
    "bank_saturated_s": ("time at the bank limit after engage (s)", 1.0),
}


def plot_study(rows: list[dict]):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from experiments.apps.compare import MODEL_COLOURS, MODEL_LABELS

    xs = sorted({r[KEY_W20] for r in rows})
    fig, axes = plt.subplots(2, 2, figsize=(11, 8))
    for ax, (metric, (label, scale)) in zip(axes.flat, METRICS.items()):
        finite = [r[metric] for r in rows if isinstance(r.get(metric), (int, float))]
        top = (max(finite) if finite else 1.0) * 1.1
        for model in ("kinematic", "jsbsim"):
            for j, corr in enumerate(CORRELATIONS):
                line, marker = CORR_STYLE[corr]
                off = (0.06 * (j - 1) + (0.02 if model == "jsbsim" else -0.02)) * (max(xs) - min(xs))
                mx, my = [], []
                for x in xs:
                    vals = [r.get(metric) for r in rows if r[KEY_W20] == x and r[KEY_CORR] == corr and r["model"] == model]
                    got = [v * scale for v in vals if isinstance(v, (int, float)) and not isinstance(v, bool)]
                    ax.plot([x + off] * len(got), got, marker, color=MODEL_COLOURS[model], ms=4, alpha=0.5)
                    if len(got) < len(vals):  # never converged: open marker on the top edge
                        ax.plot([x + off], [top], marker, mfc="none", color=MODEL_COLOURS[model], ms=6)
                    if got:
                        mx.append(x + off)
                        my.append(float(np.mean(got)))
                ax.plot(mx, my, line, color=MODEL_COLOURS[model], lw=1.2,
                        label=f"{MODEL_LABELS[model]}, {corr}")
        if metric == "phase_error_band_rad":
            ax.set_yscale("log")
        ax.set_xlabel("W20 (m/s): 7.7 light, 15.4 moderate")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axes[0][0].legend(fontsize=7, title="points: seeds; line: mean; open at the top: never", title_fontsize=7)
    fig.suptitle("turbulence_light.yaml (3 m/s steady wind) in the shared Dryden field: spatial vs the two bounds")
    fig.tight_layout()
    return fig


def _range(vals, spec):
    got = [v for v in vals if isinstance(v, (int, float)) and not isinstance(v, bool)]
    never = len(vals) - len(got)
    if not got:
        return "never"
    lo, hi = min(got), max(got)
    text = f"{lo:{spec}}" if math.isclose(lo, hi) else f"{lo:{spec}}-{hi:{spec}}"
    return text + (f" ({never} of {len(vals)} never)" if never else "")


def table_markdown(rows: list[dict]) -> str:
    lines = ["| W20 (m/s) | correlation | model | phase band (rad) | radius band (m) | to 0.1 rad (s) | "
             "at bank limit (s) | energy (Wh) |", "|---|---|---|---|---|---|---|---|"]
    for x in sorted({r[KEY_W20] for r in rows}):
        for corr in CORRELATIONS:
            for model in ("kinematic", "jsbsim"):
                sel = [r for r in rows if r[KEY_W20] == x and r[KEY_CORR] == corr and r["model"] == model]
                if not sel:
                    continue
                energy = _range([r.get("energy_used_wh") for r in sel], ".2f") if model == "jsbsim" else "-"
                lines.append(f"| {x:g} | {corr} | {'6-DOF' if model == 'jsbsim' else model} | "
                             f"{_range([r['phase_error_band_rad'] for r in sel], '.3f')} | "
                             f"{_range([r['radius_error_band_m'] for r in sel], '.1f')} | "
                             f"{_range([r['convergence_time_2tol_s'] for r in sel], '.1f')} | "
                             f"{_range([r['bank_saturated_s'] for r in sel], '.1f')} | {energy} |")
    return "\n".join(lines)


def main(argv=None) -> int:
    from experiments.analysis.outputs import save_figure

    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("sweep_dir")
    p.add_argument("out_png")
    p.add_argument("--table", action="store_true", help="print the markdown table of ranges over the seeds")
    a = p.parse_args(argv)
    rows = read_summary(Path(a.sweep_dir) / "summary.csv")
    save_figure(plot_study(rows), Path(a.out_png))
    if a.table:
        print(table_markdown(rows))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

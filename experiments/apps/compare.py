"""Kinematic against 6-DOF on one scenario, and the study yardstick both are judged by.

Owns ``compare`` (one config flown by both models: two run folders, compare.json, overlay plots and
report.md) and the overlay plots. It runs experiments through ``experiments.apps.run.run_experiment``;
every figure it reports is computed from what a run wrote (``experiments.analysis.study``).
"""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import xarray as xr  # noqa: E402

from experiments.simulation.config import Config, WindConfig  # noqa: E402
from experiments.apps.gain_design import resolve_kd  # noqa: E402
from experiments.analysis.metrics import curve_of  # noqa: E402
from experiments.analysis.study import history_difference, study_metrics  # noqa: E402
from experiments.analysis.outputs import check_out, read_dataset, save_figure, staged_dir, write_json, write_text  # noqa: E402
from experiments.runfile import reference_radius_m, saved_config  # noqa: E402

MODELS = ("kinematic", "jsbsim")
# every model a sweep's plots can show (compare flies MODELS)
MODEL_LABELS = {"kinematic": "kinematic", "jsbsim": "6-DOF (JSBSim)", "array6dof": "6-DOF (array twin)"}
MODEL_COLOURS = {"kinematic": "tab:blue", "jsbsim": "tab:orange", "array6dof": "tab:green"}

def _difference(a: dict, b: dict) -> dict:
    """b - a for each metric that is a number in either; None where one of them is missing."""
    def num(v):
        return isinstance(v, (int, float)) and not isinstance(v, bool)

    out = {}
    for k in a:
        if k in ("seed", "wind_speed_mps") or not (num(a[k]) or num(b.get(k))):
            continue
        out[k] = b[k] - a[k] if num(a[k]) and num(b.get(k)) else None
    return out


def matched_roll_lag(cfg: Config) -> float:
    """The kinematic roll lag that matches the 6-DOF wing (experiments.apps.matching), fitted in still air:
    the fit is of the closed-loop roll response, and gusts would only add noise to it."""
    from experiments.apps.matching import fit_roll_lag

    return fit_roll_lag(cfg.model_copy(update={"wind": WindConfig()}))


# --- the kinematic baseline's roll lag: kinematic.roll_tau_s: auto -------------------------------

AUTO = "auto"
_QUIET_SENSORS = ("attitude_noise_deg", "rate_noise_dps", "rate_bias_dps", "airspeed_noise_mps", "altitude_noise_m",
                  "climb_rate_noise_mps")
_auto_memo: dict[str, float] = {}


def _fit_setting(cfg: Config) -> Config:
    """The 6-DOF wing the auto lag is fitted on: cfg's airframe, autopilot and fleet in still air with
    noise-free sensors. Without noise the fit does not depend on the seed (the noisy fit moves by +-0.002 s
    from seed to seed), so every seed and wind of a study flies one baseline."""
    from experiments.simulation.config import KinematicConfig

    quiet = cfg.sensors.model_copy(update=dict.fromkeys(_QUIET_SENSORS, 0.0))
    gps = cfg.gps.model_copy(update={"noise_m": 0.0, "velocity_noise_mps": 0.0})
    return cfg.model_copy(update={"model": "jsbsim", "wind": WindConfig(), "seed": 0, "sensors": quiet, "gps": gps,
                                  "kinematic": KinematicConfig()})


def auto_roll_tau(cfg: Config) -> float:
    """The lag ``kinematic.roll_tau_s: auto`` stands for (s): the first-order lag fitted to the bank step of
    cfg's 6-DOF wing (experiments.apps.matching) in the setting of ``_fit_setting``. Memoised per process on
    that setting: a sweep fits once per airframe. No disk cache: the fit is 3.5 s of flight, about 0.05 s
    once the wing's design is in the design cache, less than reading a file would save."""
    from experiments.apps.matching import fit_roll_lag
    from experiments.simulation.config import config_to_yaml

    setting = _fit_setting(cfg)
    key = config_to_yaml(setting)
    if key not in _auto_memo:
        _auto_memo[key] = fit_roll_lag(setting)
    return _auto_memo[key]


def resolve_roll_tau(cfg: Config) -> Config:
    """cfg with ``kinematic.roll_tau_s: auto`` replaced by the fitted lag when the kinematic model flies it;
    cfg itself otherwise (a number, or another model, which never reads the key). The resolved number is
    what config.yaml, the dataset's config_yaml and summary.json's kinematic_roll_tau_s then record."""
    if cfg.kinematic.roll_tau_s != AUTO or cfg.model != "kinematic":
        return cfg
    return cfg.model_copy(update={"kinematic": cfg.kinematic.model_copy(update={"roll_tau_s": auto_roll_tau(cfg)})})


def model_configs(cfg: Config, roll_tau_s: float | None) -> dict[str, Config]:
    """The scenario as each model flies it: the same seed, the kinematic one with the given roll lag."""
    kin = cfg.model_copy(update={"model": "kinematic"})
    if roll_tau_s is not None:
        kin = kin.model_copy(update={"kinematic": cfg.kinematic.model_copy(update={"roll_tau_s": roll_tau_s})})
    # revalidate: the tick (and so the whole-multiple checks) depends on the model
    return {m: Config.model_validate(c.model_dump()) for m, c in (("kinematic", kin),
                                                                 ("jsbsim", cfg.model_copy(update={"model": "jsbsim"})))}


# --- overlay plots ------------------------------------------------------------------------------

def _style(model):
    return {"color": MODEL_COLOURS[model]}


_LINESTYLES = ("-", "--", ":", "-.")


def overlay_trajectories(runs: dict[str, xr.Dataset]):
    fig, ax = plt.subplots(figsize=(6.6, 6.6))
    any_ds = next(iter(runs.values()))
    a = any_ds.attrs
    th = np.linspace(0, 2 * np.pi, 361)
    ax.plot(a["area_center_e_m"] + a["area_radius_m"] * np.cos(th), a["area_center_n_m"] + a["area_radius_m"] * np.sin(th),
            color="tab:red", lw=1.0, ls="--", label="allowed area")
    ax.plot(*curve_of(any_ds).points(361), color="k", lw=0.8, label=f"target {type(curve_of(any_ds)).__name__.lower()}")
    for model, ds in runs.items():
        for k, ac in enumerate(ds.aircraft.values):
            ax.plot(ds.east_m.values[:, k], ds.north_m.values[:, k], lw=0.7, ls=_LINESTYLES[k % 4],
                    label=f"{MODEL_LABELS[model]}: aircraft {ac}", **_style(model))
    ax.set_aspect("equal")
    ax.set_xlabel("east (m)")
    ax.set_ylabel("north (m)")
    ax.set_title(f"{a['name']}: trajectories, both models")
    ax.legend(fontsize=7, loc="upper right")
    ax.grid(alpha=0.3)
    return fig


def _overlay_series(runs, var, dim, scale, ylabel, title, ref=None):
    fig, ax = plt.subplots(figsize=(8.5, 4))
    for model, ds in runs.items():
        names = ds[dim].values
        for k in range(ds.sizes[dim]):
            lab = (f"edge {int(ds.edge_tail[k])}-{int(ds.edge_head[k])}" if dim == "edge" else f"aircraft {names[k]}")
            ax.plot(ds.time.values, scale(ds[var].values[:, k]), lw=0.8, ls=_LINESTYLES[k % 4],
                    label=f"{MODEL_LABELS[model]}: {lab}", **_style(model))
    ds = next(iter(runs.values()))
    if ref is not None:
        ax.axhline(ref, color="k", lw=0.8, ls="--")
    ax.axvline(ds.attrs["engage_s"], color="0.5", ls=":", lw=1)
    ax.set_xlabel("time (s)")
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.legend(fontsize=7, ncol=2)
    ax.grid(alpha=0.3)
    return fig


def overlay_phase_errors(runs):
    fig = _overlay_series(runs, "edge_error_rad", "edge", np.degrees, "phase error (deg)", "phase error per edge")
    ds = next(iter(runs.values()))
    tol = math.degrees(ds.attrs["convergence_tol_rad"])
    fig.axes[0].axhspan(-tol, tol, color="tab:green", alpha=0.15)
    return fig


def overlay_radius(runs):
    return _overlay_series(runs, "radius_cmd_m", "aircraft", lambda x: x, "commanded radius R + u_r (m)",
                           "commanded radius", reference_radius_m(next(iter(runs.values())).attrs))


def overlay_bank(runs):
    fig = _overlay_series(runs, "bank_rad", "aircraft", np.degrees, "bank (deg)", "bank angle (dotted: the limit)")
    limit = saved_config(next(iter(runs.values())).attrs)["guidance"]["max_bank_deg"]
    for s in (-1, 1):
        fig.axes[0].axhline(s * limit, color="tab:red", lw=0.8, ls=":")
    return fig


OVERLAYS = {
    "compare_trajectories.png": overlay_trajectories,
    "compare_phase_errors.png": overlay_phase_errors,
    "compare_radius.png": overlay_radius,
    "compare_bank.png": overlay_bank,
}


def write_overlays(runs: dict[str, xr.Dataset], plot_dir: Path) -> list[Path]:
    written = []
    for name, fn in OVERLAYS.items():
        fig = fn(runs)
        fig.tight_layout()
        save_figure(fig, Path(plot_dir) / name)
        plt.close(fig)
        written.append(Path(plot_dir) / name)
    return written


def _fmt(v, spec=".3f"):
    if v is None:
        return "-"
    if isinstance(v, bool):
        return str(v).lower()
    if isinstance(v, float):
        return f"{v:{spec}}"
    return str(v)


_REPORT_ROWS = [
    ("status", "status", None),
    ("convergence_time_s", "convergence time after engage (s)", ".1f"),
    ("convergence_time_2tol_s", "convergence to twice the tolerance (s)", ".1f"),
    ("final_phase_error_max_rad", "final phase error (rad)", ".4f"),
    ("phase_error_band_rad", "steady-state phase-error band (rad)", ".4f"),
    ("radius_error_band_m", "steady-state radius-error band (m)", ".2f"),
    ("curve_error_band_m", "steady-state distance to the curve (m)", ".2f"),
    ("bank_saturated_s", "time at the bank limit after engage (s)", ".1f"),
    ("max_distance_from_center_m", "max distance from the centre (m)", ".1f"),
    ("energy_used_wh", "energy per aircraft (Wh)", ".3f"),
]


def _turbulence_air(cfg: Config) -> str | None:
    t = cfg.wind.turbulence
    if t is None:
        return None
    if t.source == "jsbsim":
        return f"JSBSim's own Dryden, {t.correlation}, 6-DOF only"
    return f"one field, {t.correlation}, both models"


def report_markdown(name: str, result: dict, plots: list[str]) -> str:
    k, j, d = result["kinematic"], result["jsbsim"], result["difference"]
    lines = [
        f"# {name}: kinematic against 6-DOF",
        "",
        f"Same config and seed; the kinematic model flies with a roll lag of {result['roll_tau_s']:.3f} s "
        f"({result['roll_tau_source']}). Steady wind {k['wind_speed_mps']:g} m/s"
        + (f" from {result['wind_from_deg']:g} deg" if k["wind_speed_mps"] else "")
        + (f", {k['turbulence']} turbulence ({result.get('turbulence_air', '6-DOF only')})." if k["turbulence"] else "."),
        "",
        "| metric | kinematic | 6-DOF | 6-DOF - kinematic |",
        "|---|---|---|---|",
    ]
    for key, label, spec in _REPORT_ROWS:
        lines.append(f"| {label} | {_fmt(k.get(key), spec)} | {_fmt(j.get(key), spec)} | {_fmt(d.get(key), spec)} |")
    h = result["histories"]
    lines += [
        "",
        f"Phase-error histories after engage: the models differ by at most {_fmt(h['phase_error_gap_max_rad'], '.4f')} rad"
        f" (RMS {_fmt(h['phase_error_gap_rms_rad'], '.4f')} rad).",
        "",
    ]
    for p in plots:
        lines += [f"![{Path(p).stem}]({p})", ""]
    lines.append("Run folders: `kinematic/` and `jsbsim/` (config.yaml, timeseries.nc, summary.json, plots/).")
    return "\n".join(lines) + "\n"


def compare(cfg: Config, out_dir, roll_tau_s: float | str | None = AUTO, progress: bool = False,
            run_plots: bool = True, overwrite: bool = False) -> dict:
    """Fly `cfg` with both models and write compare.json, the overlay plots and report.md to out_dir.

    roll_tau_s: "auto" (the default, as a sweep's) flies the kinematic model with ``auto_roll_tau``, the
    lag fitted to the 6-DOF wing once per airframe; "match" fits it on this very config (its seed and
    sensor noise, in still air: the rule before auto, kept to reproduce earlier comparisons); None keeps
    the config's ``kinematic.roll_tau_s`` (resolved if it is auto); a number sets it.

    The whole folder (both run folders, kinematic/ and jsbsim/, and the comparison) is built aside and
    moved into place when complete; out_dir must be new, empty, or (overwrite) hold an earlier
    comparison, replaced whole.
    """
    check_out(out_dir, overwrite)
    cfg = resolve_kd(cfg)  # guidance.kd: auto -> the gain designed for jsbsim.aircraft, both models fly it
    with staged_dir(out_dir, overwrite) as staged:
        return _compare(cfg, staged, roll_tau_s, progress, run_plots)


def _compare(cfg: Config, out: Path, roll_tau_s, progress: bool, run_plots: bool) -> dict:
    from experiments.apps.run import run_experiment

    if roll_tau_s == AUTO or (roll_tau_s is None and cfg.kinematic.roll_tau_s == AUTO):
        tau, source = auto_roll_tau(cfg), "auto: fitted to the 6-DOF wing's bank step, still air, noise-free sensors"
    elif roll_tau_s == "match":
        tau, source = matched_roll_lag(cfg), "match: fitted to the 6-DOF wing's bank step with this config's seed"
    elif roll_tau_s is None:
        tau, source = cfg.kinematic.roll_tau_s, "from the config"
    else:
        tau, source = float(roll_tau_s), "given"
    cfgs = model_configs(cfg, tau)
    summaries, runs = {}, {}
    for model, c in cfgs.items():
        summaries[model] = run_experiment(c, out / model, progress=progress, plots=run_plots)
        runs[model] = read_dataset(out / model / "timeseries.nc")  # judged by what was written
    metrics = {m: study_metrics(ds) for m, ds in runs.items()}
    result = {
        "name": cfg.name,
        "roll_tau_s": tau,
        "roll_tau_source": source,
        "wind_from_deg": cfg.wind.from_deg,
        "turbulence_air": _turbulence_air(cfg),
        "kinematic": metrics["kinematic"],
        "jsbsim": metrics["jsbsim"],
        "difference": _difference(metrics["kinematic"], metrics["jsbsim"]),
        "histories": history_difference(runs["kinematic"], runs["jsbsim"]),
        "summaries": {m: {k: v for k, v in s.items() if k not in ("links",)} for m, s in summaries.items()},
    }
    plots = write_overlays(runs, out / "plots")
    write_json(out / "compare.json", result)
    write_text(out / "report.md", report_markdown(cfg.name, result, [str(p.relative_to(out)) for p in plots]))
    return result

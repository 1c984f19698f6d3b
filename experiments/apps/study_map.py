"""The study's answer as a map: where the kinematic prediction holds over wind, guidance gain and airframe.

Owns the map file (experiments/sweeps/study_map.yaml: a base config, the axes, the seeds, the draws per seed,
the jsbsim check), its expansion into runs, and the three outputs beside the sweep's own (runs/, summary.csv,
stats.csv, which ``experiments.apps.sweep.run_sweep`` writes, so a map resumes as a sweep does):

- ``map.nc``: an xarray Dataset over (wind_mps, kd, airframe, model, seed) with every run's
  convergence_time_s, final_phase_error_max_rad, steady_phase_bias_rad, max_bank_deg, status and run_id
  (NaN and "" where a model did not fly the cell: jsbsim flies a subsample only);
- ``map.png``: per wind speed, airframe x kd heat maps of the kinematic model's convergence-time error
  against the 6-DOF wing (array6dof), the cells where some 6-DOF draw fails to converge marked, and the
  6-DOF convergence time itself, the airframe's designed gain (``guidance.kd: auto``) drawn on each row;
- ``map.md``: per cell the medians and 90 % intervals over the seeds, the verdict (the kinematic
  prediction within 10 % of the 6-DOF wing, or not, or the 6-DOF wing fails to converge), and the
  jsbsim check beside array6dof where both flew.

What each seed draws (paired: the same draws in every cell and on every model, so that a cell-to-cell or
model-to-model difference is never a different draw): the direction the wind comes from, each aircraft's
initial position (bearing and distance from the circle's centre) and course, and through the run's seed the
formation tasks' phases, the radio, the sensors and the turbulence field (experiments.simulation.streams).

The kinematic runs fly the roll lag fitted to the cell's airframe (``kinematic.roll_tau_s: auto``, as the
sweeps and compare do): the kinematic model knows the airframe by that lag only.
"""

from __future__ import annotations

import copy
import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Literal

import numpy as np
import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

from experiments.apps.sweep import (Sweep, SweepError, SweepFile, SweepRun, _batch_of, _sweep_error, config_hash, read_mapping,
                                    run_sweep)
from experiments.simulation.config import ConfigError, apply_override, config_to_yaml, parse_config
from experiments.simulation.preflight import check_trimmable

MAP_KEYS = ("wind_mps", "kd", "airframe", "model", "seed")  # map.nc's dims, in this order
VARIABLES = ("convergence_time_s", "final_phase_error_max_rad", "phase_error_band_rad", "steady_phase_bias_rad",
             "max_bank_deg")
SIX = "array6dof"  # the 6-DOF wing the map judges the kinematic prediction against
CHECK = "jsbsim"  # the reference it is checked against on the subsample
WITHIN = 0.10  # the kinematic prediction holds in a cell where its median error is within this fraction


class _Initial(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)
    # each aircraft starts this far from the circle's centre (uniform), at a uniform bearing and course
    distance_m: tuple[Annotated[float, Field(ge=0.0)], Annotated[float, Field(ge=0.0)]] = (40.0, 80.0)

    @model_validator(mode="after")
    def _order(self):
        if self.distance_m[1] < self.distance_m[0]:
            raise ValueError(f"distance_m: high below low ({self.distance_m[0]})")
        return self


class _Check(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)
    seeds: Annotated[int, Field(ge=1)] = 2  # the first seeds of the map
    wind_mps: list[float] | None = None  # the cells it covers (None: every value of the axis)
    kd: list[float] | None = None


class MapFile(BaseModel):
    """experiments/sweeps/study_map.yaml."""

    model_config = ConfigDict(extra="forbid", frozen=True)
    base: str = Field(min_length=1)  # a config, relative to the map file
    set: dict[str, object] = Field(default_factory=dict)  # keys applied like --set to every run first
    # keys applied to every run of one airframe after set (the autopilot settings an airframe needs to fly)
    airframe_set: dict[str, dict[str, object]] = Field(default_factory=dict)
    wind_mps: list[Annotated[float, Field(ge=0.0, allow_inf_nan=False)]] = Field(min_length=1)
    kd: list[Annotated[float, Field(gt=0.0, allow_inf_nan=False)]] = Field(min_length=1)
    airframes: list[str] | Literal["all"] = "all"  # "all": every aircraft folder under aircraft/
    models: list[Literal["kinematic", "array6dof", "jsbsim"]] = ["kinematic", "array6dof"]
    seeds: Annotated[int, Field(ge=1)] = 20
    draw_seed: Annotated[int, Field(ge=0)] = 0  # of the per-seed draws (wind direction, initial states)
    initial: _Initial = Field(default_factory=_Initial)
    check: _Check | None = None  # the jsbsim subsample

    @model_validator(mode="after")
    def _shape(self):
        for key in ("wind_mps", "kd"):
            values = getattr(self, key)
            if len(set(values)) != len(values):
                raise ValueError(f"{key}: a value twice")
        if self.check is not None:
            for key in ("wind_mps", "kd"):
                sub = getattr(self.check, key)
                if sub is not None and not set(sub) <= set(getattr(self, key)):
                    raise ValueError(f"check.{key}: {sorted(set(sub) - set(getattr(self, key)))} not on the map's axis")
        if SIX not in self.models or "kinematic" not in self.models:
            raise ValueError("models: the map compares kinematic with array6dof: both are needed")
        return self


def every_airframe() -> list[str]:
    """The aircraft folders under aircraft/ (a folder holding <name>/<name>.xml), sorted."""
    from fdm.jsbsim_wing import DEFAULT_AIRCRAFT_DIR

    return sorted(p.name for p in DEFAULT_AIRCRAFT_DIR.iterdir() if (p / f"{p.name}.xml").is_file())


@dataclass
class StudyMap:
    path: Path
    spec: MapFile
    airframes: list[str]
    seeds: list[int]
    sweep: Sweep  # the runs, as a sweep (resume, workers, Dask, summary.csv)


def draws(draw_seed: int, seed: int, n_aircraft: int, distance_m) -> dict:
    """What a seed draws beside the run's own streams: the wind's direction (deg, from) and each aircraft's
    initial bearing from the centre (rad), distance (m) and course (deg); the same for every cell."""
    rng = np.random.default_rng(np.random.SeedSequence(draw_seed, spawn_key=(int(seed),)))
    from_deg = float(rng.uniform(0.0, 360.0))
    bearing = rng.uniform(0.0, 2.0 * math.pi, n_aircraft)
    dist = rng.uniform(distance_m[0], distance_m[1], n_aircraft)
    course = rng.uniform(0.0, 360.0, n_aircraft)
    return {"from_deg": from_deg, "bearing_rad": bearing.tolist(), "distance_m": dist.tolist(),
            "course_deg": course.tolist()}


def _config(base: dict, spec: MapFile, cell: dict, d: dict):
    data = copy.deepcopy(base)
    for key, value in [*spec.set.items(), *spec.airframe_set.get(cell["airframe"], {}).items()]:
        apply_override(data, f"{key}={json.dumps(value)}")
    for key, value in (("model", cell["model"]), ("jsbsim.aircraft", cell["airframe"]), ("seed", cell["seed"]),
                       ("guidance.kd", cell["kd"]), ("wind.speed_mps", cell["wind_mps"]),
                       ("wind.from_deg", round(d["from_deg"], 6))):
        apply_override(data, f"{key}={json.dumps(value)}")
    centre = data.get("trajectory", {}).get("center_en_m", [0.0, 0.0])
    for a, b, r, c in zip(data["aircraft"], d["bearing_rad"], d["distance_m"], d["course_deg"]):
        a["east_m"] = round(centre[0] + r * math.cos(b), 6)
        a["north_m"] = round(centre[1] + r * math.sin(b), 6)
        a["course_deg"] = round(c, 6)
    if cell["model"] == "kinematic":
        data.setdefault("kinematic", {})["roll_tau_s"] = "auto"
    cfg = parse_config(data)
    check_trimmable(cfg)  # the airframe trims at the fleet's airspeeds, before any run starts (as a sweep checks)
    if cell["model"] == "kinematic":
        from experiments.apps.compare import resolve_roll_tau

        cfg = resolve_roll_tau(cfg)  # the lag fitted to this airframe, once per airframe in a process
    return cfg


def load_map(path, seeds: int | None = None) -> StudyMap:
    """Read and expand a map file; every config is resolved and validated before anything runs."""
    path = Path(path)
    data = read_mapping(path, "base, wind_mps, kd, ...")
    try:
        spec = MapFile.model_validate(data)
    except ValidationError as err:
        raise SweepError(_sweep_error(path, err)) from None
    if seeds is not None:
        if seeds < 1:
            raise SweepError(f"--seeds: must be at least 1, got {seeds}")
        spec = spec.model_copy(update={"seeds": seeds})
    known = every_airframe()
    airframes = known if spec.airframes == "all" else list(spec.airframes)
    for a in [*airframes, *spec.airframe_set]:
        if a not in known:
            where = "airframes" if a in airframes else "airframe_set"
            raise SweepError(f"{path}: {where}: {a!r} is not an aircraft under aircraft/ (have: {', '.join(known)})")
    try:
        base = yaml.safe_load((path.parent / spec.base).resolve().read_text())
    except OSError as err:
        raise SweepError(f"{path}: base: cannot read {spec.base} ({err.strerror})") from None
    if not isinstance(base, dict) or not isinstance(base.get("aircraft"), list):
        raise SweepError(f"{path}: base: {spec.base} is not a config with an aircraft list")
    seed_list = list(range(1, spec.seeds + 1))
    per_seed = {s: draws(spec.draw_seed, s, len(base["aircraft"]), spec.initial.distance_m) for s in seed_list}
    check = spec.check
    cells = []
    for model in dict.fromkeys([*spec.models, *([CHECK] if check is not None else [])]):
        for airframe in airframes:
            for wind in spec.wind_mps:
                for kd in spec.kd:
                    for s in seed_list:
                        if model == CHECK and model not in spec.models and not (
                                s <= check.seeds and (check.wind_mps is None or wind in check.wind_mps)
                                and (check.kd is None or kd in check.kd)):
                            continue
                        cells.append({"wind_mps": wind, "kd": kd, "airframe": airframe, "model": model, "seed": s})
    # the sweep's view: its keys label summary.csv's columns, its runs are the cells
    sweep = Sweep(path, SweepFile.model_construct(base=spec.base, scenarios=None, mode="grid", n=None, seed=0,
                                                  parameters={k: [] for k in MAP_KEYS}, roll_tau="auto"))
    for i, cell in enumerate(cells):
        try:
            cfg = _config(base, spec, cell, per_seed[cell["seed"]])
        except ConfigError as err:
            shown = ", ".join(f"{k}={v}" for k, v in cell.items())
            raise SweepError(f"{path}: ({shown}): {str(err).removeprefix('--set ')}") from None
        text = config_to_yaml(cfg)
        sweep.runs.append(SweepRun(i, dict(cell), text, config_hash(text), _batch_of(cfg)))
    return StudyMap(path, spec, airframes, seed_list, sweep)


# --- the outputs -------------------------------------------------------------------------------------

def map_dataset(study: StudyMap, rows: list[dict]):
    """map.nc: every run's figures over (wind_mps, kd, airframe, model, seed)."""
    import xarray as xr

    spec = study.spec
    models = list(dict.fromkeys([*spec.models, *([CHECK] if spec.check is not None else [])]))
    coords = {"wind_mps": np.array(spec.wind_mps, dtype=float), "kd": np.array(spec.kd, dtype=float),
              "airframe": np.array(study.airframes, dtype=object), "model": np.array(models, dtype=object),
              "seed": np.array(study.seeds, dtype=np.int64)}
    shape = tuple(len(coords[k]) for k in MAP_KEYS)
    values = {v: np.full(shape, np.nan) for v in VARIABLES}
    status = np.full(shape, "", dtype=object)
    run_id = np.full(shape, "", dtype=object)
    where = {k: {(float(x) if k in ("wind_mps", "kd") else x): i for i, x in enumerate(coords[k].tolist())}
             for k in MAP_KEYS}
    for row in rows:
        idx = tuple(where[k][float(row[k]) if k in ("wind_mps", "kd") else row[k]] for k in MAP_KEYS)
        status[idx] = str(row.get("status"))
        run_id[idx] = row["run_id"]
        for v in VARIABLES:
            x = row.get("max_bank_rad") if v == "max_bank_deg" else row.get(v)
            if x is not None:
                values[v][idx] = math.degrees(x) if v == "max_bank_deg" else float(x)
    units = {"convergence_time_s": ("s", "time after engage until every edge stays within the tolerance (NaN: never)"),
             "final_phase_error_max_rad": ("rad", "largest |edge phase error| at the end of the run"),
             "phase_error_band_rad": ("rad", "largest |edge phase error| over the steady window"),
             "steady_phase_bias_rad": ("rad", "signed mean edge phase error over the steady window, the largest"),
             "max_bank_deg": ("deg", "largest |bank| of any aircraft after engage")}
    data = {v: (MAP_KEYS, values[v], {"units": units[v][0], "long_name": units[v][1]}) for v in VARIABLES}
    data["status"] = (MAP_KEYS, status.astype(str), {"long_name": "summary.json's status ('' where not flown)"})
    data["run_id"] = (MAP_KEYS, run_id.astype(str), {"long_name": "the run's folder under runs/"})
    ds = xr.Dataset(data, coords={k: (k, v.astype(str) if v.dtype == object else v) for k, v in coords.items()})
    plain, damped = kd_auto(study)
    ds.attrs.update({"map_file": study.path.read_text(), "six_dof_model": SIX, "within_fraction": WITHIN,
                     "kd_auto_json": json.dumps(plain), "kd_auto_damper_json": json.dumps(damped)})
    return ds


def kd_auto(study: StudyMap) -> tuple[dict[str, float | None], dict[str, float | None]]:
    """Per airframe in the map's base scenario, the gain ``guidance.kd: auto`` designs on the map's own
    autopilot (None where the design cannot be made), and, where the map flies the airframe without the yaw
    damper and no kd keeps its dutch roll damped, the gain the rule flies with the damper it turns on (off
    this map's autopilot; None elsewhere). The first is the one the map's own rows can be read against."""
    from experiments.apps.gain_design import auto_kd, lateral_design

    plain, damped = {}, {}
    for a in study.airframes:
        run = next(r for r in study.sweep.runs if r.parameters["airframe"] == a and r.parameters["model"] == SIX)
        cfg = parse_config(yaml.safe_load(run.config_yaml))
        try:
            plain[a] = round(float(auto_kd(cfg).kd), 4)
            d, flown = lateral_design(cfg, allow_damper=cfg.autopilot.yaw_damper_fraction == 0.0)
        except Exception:  # noqa: BLE001 - a design that does not close: the map says so, it still draws
            plain.setdefault(a, None)
            damped[a] = None
            continue
        damped[a] = round(float(d.kd), 4) if flown is not cfg else None
    return plain, damped


def _quantiles(x: np.ndarray) -> tuple[float, float, float]:
    """Median and the 90 % interval of the seeds (5th and 95th percentiles of the draws, inverted CDF: with
    fewer than 20 seeds these are the smallest and largest); inf stands for a draw that never converged."""
    if not x.size:
        return (math.nan,) * 3
    return tuple(float(np.quantile(x, q, method="inverted_cdf")) for q in (0.5, 0.05, 0.95))


@dataclass
class Cell:
    """One (wind, kd, airframe) cell over its seeds: the 6-DOF wing (array6dof) and the kinematic model, paired
    by seed. Times are convergence times after engage (inf: never within the run); intervals are
    ``_quantiles``' (median, 5 %, 95 %)."""

    wind_mps: float
    kd: float
    airframe: str
    n: int  # seeds
    six_converged: int
    kin_converged: int
    outcome_mismatch: int  # seeds where one model converged and the other did not
    six: tuple[float, float, float]  # array6dof convergence time
    kin: tuple[float, float, float]
    error: tuple[float, float, float]  # paired (kin - six) / six over the seeds both converged (NaN: none)
    band_six_rad: tuple[float, float, float]  # steady phase-error band
    band_kin_rad: tuple[float, float, float]
    band_error: tuple[float, float, float]  # paired (kin - six) / six of the band
    bias_six_rad: float  # median steady phase bias
    bias_kin_rad: float
    bank_six_deg: float  # median max bank
    check_gap_s: float | None  # jsbsim against array6dof, paired by seed: the largest |difference| (inf: one
    check_n: int  # converged, the other not; 0 where both never did); None where jsbsim did not fly the cell

    @property
    def verdict(self) -> str:
        """holds: on every seed both models converge or neither does, and the medians of the paired errors of
        the convergence time (where both converged) and of the steady band are within WITHIN."""
        e, b = self.error[0], self.band_error[0]
        shown = (f"time {100 * e:+.0f} %, " if math.isfinite(e) else "") + f"band {100 * b:+.0f} %"
        if self.outcome_mismatch:
            return f"differs: converges on one model only in {self.outcome_mismatch}/{self.n} draws ({shown})"
        ok = (not math.isfinite(e) or abs(e) <= WITHIN) and abs(b) <= WITHIN
        return ("holds" if ok else "differs") + f" ({shown})"

    @property
    def holds(self) -> bool:
        return self.verdict.startswith("holds")

    def check_agrees(self) -> bool | None:
        """The jsbsim check within the seeds' spread: its largest paired gap to array6dof no wider than
        array6dof's 90 % interval over the cell's seeds (at least one log interval, CHECK_FLOOR_S); None where
        jsbsim did not fly the cell."""
        if self.check_gap_s is None:
            return None
        spread = self.six[2] - self.six[1] if all(math.isfinite(v) for v in self.six[1:]) else math.inf
        return self.check_gap_s <= max(spread, CHECK_FLOOR_S)


CHECK_FLOOR_S = 0.1  # the logs' interval: two runs one log row apart converged together


def _median(x: np.ndarray) -> float:
    """The median of the finite values, NaN (no warning) where there is none (every run of the cell failed)."""
    x = np.asarray(x, dtype=float)
    x = x[np.isfinite(x)]
    return float(np.median(x)) if x.size else math.nan


def _paired_error(kin: np.ndarray, six: np.ndarray) -> np.ndarray:
    both = np.isfinite(kin) & np.isfinite(six) & (six > 0)
    return (kin[both] - six[both]) / six[both]


def cells(ds) -> list[Cell]:
    """Per (wind, kd, airframe) the figures map.md and map.png show."""
    out = []
    for w in ds.wind_mps.values:
        for kd in ds.kd.values:
            for a in ds.airframe.values:
                sel = dict(wind_mps=w, kd=kd, airframe=a)

                def of(var, m):
                    return ds[var].sel({**sel, "model": m}).values

                def times(m):  # over every seed (inf where the run did not converge or stopped early)
                    st, t = of("status", m), of("convergence_time_s", m)
                    return np.where((st == "ok") & np.isfinite(t), t, np.inf), st != ""

                six, flown = times(SIX)
                kin, _ = times("kinematic")
                six, kin = six[flown], kin[flown]
                def band(m):  # a run that stopped early measured a truncated log: no band from it
                    return np.where(of("status", m) == "ok", of("phase_error_band_rad", m), np.nan)[flown]

                band_six, band_kin = band(SIX), band("kinematic")
                gap, n_check = None, 0
                if CHECK in ds.model.values:
                    ct, cf = times(CHECK)
                    six_all, _ = times(SIX)
                    n_check = int(cf.sum())
                    if n_check:
                        a_, b_ = ct[cf], six_all[cf]
                        with np.errstate(invalid="ignore"):  # inf - inf: both never converged, a gap of 0
                            d = np.where(np.isinf(a_) & np.isinf(b_), 0.0, np.abs(a_ - b_))
                        gap = float(np.max(np.nan_to_num(d, nan=math.inf, posinf=math.inf)))
                fin = np.isfinite
                out.append(Cell(float(w), float(kd), str(a), int(flown.sum()), int(fin(six).sum()), int(fin(kin).sum()),
                                int(np.sum(fin(six) != fin(kin))), _quantiles(six), _quantiles(kin),
                                _quantiles(_paired_error(kin, six)), _quantiles(band_six[fin(band_six)]),
                                _quantiles(band_kin[fin(band_kin)]), _quantiles(_paired_error(band_kin, band_six)),
                                _median(of("steady_phase_bias_rad", SIX)), _median(of("steady_phase_bias_rad", "kinematic")),
                                _median(of("max_bank_deg", SIX)), gap, n_check))
    return out


def _fmt_t(q, scale: float = 1.0, spec: str = ".1f") -> str:
    m, lo, hi = q
    if math.isnan(m):
        return "-"
    show = (lambda v: "never" if math.isinf(v) else f"{v * scale:{spec}}")
    return f"{show(m)} [{show(lo)}, {show(hi)}]"


def _fmt_pct(q) -> str:
    return "-" if math.isnan(q[0]) else f"{100 * q[0]:+.0f} % [{100 * q[1]:+.0f}, {100 * q[2]:+.0f}]"


def map_markdown(study: StudyMap, ds, cs: list[Cell], wall_s: float | None = None) -> str:
    spec = study.spec
    kd_auto_ = json.loads(ds.attrs["kd_auto_json"])
    damped = json.loads(ds.attrs.get("kd_auto_damper_json", "{}"))
    n_hold = sum(c.holds for c in cs)
    fails = [c for c in cs if c.six_converged < c.n]
    models = ", ".join(str(m) for m in ds.model.values)
    lines = [f"# Study map: {study.path.name}", "",
             f"{len(cs)} cells (wind {', '.join(f'{w:g}' for w in spec.wind_mps)} m/s x kd"
             f" {', '.join(f'{k:g}' for k in spec.kd)} 1/s x {len(study.airframes)} airframes) x {len(study.seeds)}"
             f" seeds on {models}" + (f"; {wall_s / 60:.1f} min on this machine" if wall_s is not None else "") + ".",
             "Convergence time after engage and the steady phase-error band: median [90 % interval of the seeds]. The"
             " kinematic errors are paired by seed, (kinematic - 6-DOF) / 6-DOF. The kinematic prediction holds in a"
             " cell where on every seed both models converge or neither does, and the medians of both errors are"
             f" within {100 * WITHIN:.0f} % (the time's over the seeds where both converged).", "",
             f"- the kinematic prediction holds in {n_hold} of {len(cs)} cells;",
             f"- the 6-DOF wing ({SIX}) fails to converge in some draw in {len(fails)} cells"
             + (f" (of which {sum(c.six_converged == 0 for c in fails)} in every draw)" if fails else "") + ";"]
    checked = [c for c in cs if c.check_agrees() is not None]
    if checked:
        agree = sum(bool(c.check_agrees()) for c in checked)
        finite = [c.check_gap_s for c in checked if math.isfinite(c.check_gap_s)]
        split = sum(not math.isfinite(c.check_gap_s) for c in checked)
        lines.append(f"- {CHECK} re-flew {len(checked)} cells ({checked[0].check_n} seeds each): paired by seed, its"
                     f" convergence time within the seeds' spread of {SIX} in {agree} of them (largest gap"
                     f" {max(finite, default=0.0):.2f} s" + (f"; in {split} cells one of the two converged and the"
                     " other not" if split else "") + ").")
    lines += ["", "## Per airframe", "",
              "| airframe | kd auto (1/s) | cells that hold | kd of the holding cells, per wind (m/s) |",
              "|---|---|---|---|"]
    for a in study.airframes:
        mine = [c for c in cs if c.airframe == a]
        per_wind = "; ".join(f"{w:g}: " + (",".join(f"{c.kd:g}" for c in mine if c.wind_mps == w and c.holds) or "none")
                             for w in spec.wind_mps)
        k, kdd = kd_auto_.get(a), damped.get(a)
        shown = "-" if k is None else f"{k:.3f}"
        if kdd is not None:  # the rule flies this airframe with the yaw damper, which the map does not
            shown = f"{kdd:.3f} with the yaw damper (off this map; without it no kd keeps the dutch roll damped: {shown})"
        lines.append(f"| {a} | {shown} | {sum(c.holds for c in mine)}/{len(mine)} | {per_wind} |")
    lines += ["", "## Every cell", "",
              f"| airframe | wind (m/s) | kd (1/s) | {SIX} time (s) | kinematic time (s) | time error | {SIX} band (deg)"
              f" | kinematic band (deg) | band error | steady bias 6-DOF / kin (deg) | max bank 6-DOF (deg) |"
              f" {CHECK} - {SIX} | verdict |", "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    deg = 180.0 / math.pi
    for c in sorted(cs, key=lambda c: (c.airframe, c.wind_mps, c.kd)):
        chk = ("-" if c.check_gap_s is None else
               ("never, as 6-DOF" if c.check_gap_s == 0.0 and math.isinf(c.six[0]) else
                "converged on one only" if math.isinf(c.check_gap_s) else f"gap {c.check_gap_s:.2f} s")
               + (" ok" if c.check_agrees() else " outside"))
        lines.append(f"| {c.airframe} | {c.wind_mps:g} | {c.kd:g} | {_fmt_t(c.six)} | {_fmt_t(c.kin)} | {_fmt_pct(c.error)}"
                     f" | {_fmt_t(c.band_six_rad, deg)} | {_fmt_t(c.band_kin_rad, deg)} | {_fmt_pct(c.band_error)} |"
                     f" {c.bias_six_rad * deg:+.2f} / {c.bias_kin_rad * deg:+.2f} | {c.bank_six_deg:.1f} | {chk} | {c.verdict} |")
    return "\n".join(lines) + "\n"


def map_figure(study: StudyMap, ds, cs: list[Cell]):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    spec = study.spec
    winds, kds, frames = list(spec.wind_mps), list(spec.kd), study.airframes
    kd_auto_ = json.loads(ds.attrs["kd_auto_json"])
    by = {(c.wind_mps, c.kd, c.airframe): c for c in cs}
    rows = (("kinematic error in\nconvergence time (%)", lambda c: 100 * c.error[0], "RdBu_r"),
            ("kinematic error in the\nsteady phase band (%)", lambda c: 100 * c.band_error[0], "RdBu_r"),
            (f"{SIX} convergence\ntime, median (s)", lambda c: c.six[0] if math.isfinite(c.six[0]) else np.nan, "viridis"))
    fig, axes = plt.subplots(len(rows), len(winds), figsize=(2.9 * len(winds) + 2.0, 0.3 * len(frames) * len(rows) + 2.2),
                             squeeze=False, sharey=True, constrained_layout=True)
    err_norm = matplotlib.colors.TwoSlopeNorm(vcenter=0.0, vmin=-50.0, vmax=50.0)
    tmax = max([c.six[0] for c in cs if math.isfinite(c.six[0])] or [1.0])
    for r, (label, value, cmap) in enumerate(rows):
        for j, w in enumerate(winds):
            ax = axes[r, j]
            z = np.array([[value(by[(w, k, a)]) for k in kds] for a in frames], dtype=float)
            kw = {"norm": err_norm} if cmap == "RdBu_r" else {"vmin": 0.0, "vmax": tmax}
            im = ax.imshow(z, cmap=cmap, aspect="auto", **kw)
            for ia, a in enumerate(frames):
                for ik, k in enumerate(kds):
                    c = by[(w, k, a)]
                    if c.six_converged < c.n:
                        ax.text(ik, ia, f"x{c.n - c.six_converged}", ha="center", va="center", fontsize=6,
                                color="black", fontweight="bold")
                    elif r < 2 and c.holds:
                        ax.text(ik, ia, "o", ha="center", va="center", fontsize=7, color="black")
                ka = kd_auto_.get(a)
                if ka is not None:  # the designed gain, placed on the kd axis between its neighbours
                    ax.plot(np.interp(ka, kds, np.arange(len(kds))), ia, marker="|", color="magenta", ms=8, mew=2)
            ax.set_xticks(range(len(kds)), [f"{k:g}" for k in kds], fontsize=7)
            ax.set_yticks(range(len(frames)), [f.removeprefix("wing15_") for f in frames], fontsize=7)
            if r == 0:
                ax.set_title(f"wind {w:g} m/s", fontsize=9)
            if r == len(rows) - 1:
                ax.set_xlabel("kd (1/s)", fontsize=8)
        fig.colorbar(im, ax=axes[r].tolist(), label=label, shrink=0.95)
    fig.suptitle(f"Where the kinematic prediction holds ({len(study.seeds)} seeds a cell; o: holds within"
                 f" {100 * WITHIN:.0f} %, xN: N draws of the 6-DOF wing never converge, |: kd auto)", fontsize=9)
    return fig


def run_map(study: StudyMap, out_dir, workers: int = 1, dask: str | None = None, progress: bool = False,
            progress_lines: bool = False):
    """Run the map's missing runs (a sweep into out_dir) and write map.nc, map.png and map.md."""
    import time

    from experiments.analysis.outputs import save_figure, write_dataset, write_text

    out = Path(out_dir)
    started = time.monotonic()
    result = run_sweep(study.sweep, out, workers=workers, dask=dask, progress=progress, plots=False,
                       progress_lines=progress_lines)
    ds = map_dataset(study, result.rows)
    cs = cells(ds)
    write_dataset(out / "map.nc", ds)
    fig = map_figure(study, ds, cs)
    save_figure(fig, out / "map.png")
    import matplotlib.pyplot as plt

    plt.close(fig)
    wall = time.monotonic() - started if result.ran == len(study.sweep.runs) else None  # a resumed map: no figure
    write_text(out / "map.md", map_markdown(study, ds, cs, wall))
    return result, ds, cs


# --- the command: dcfsim study map MAP --out DIR (its arguments: experiments.apps.cli) --------------------

def cmd_study(args) -> int:
    """exit 0: every run ok; 1: some run stopped early (the map marks it); 2: bad input or a failed write."""
    import sys

    if args.workers is not None and args.workers < 1:
        print(f"dcfsim: error: --workers: must be at least 1, got {args.workers}", file=sys.stderr)
        return 2
    if args.dask is not None:  # as dcfsim sweep checks it
        if args.dask != "local" and "://" not in args.dask:
            print(f"dcfsim: error: --dask: expected tcp://HOST:PORT or local, got {args.dask!r}", file=sys.stderr)
            return 2
        try:
            import distributed  # noqa: F401
        except ImportError:
            print("dcfsim: error: --dask: needs dask[distributed] (pip install -e '.[dask]')", file=sys.stderr)
            return 2
    try:
        study = load_map(args.map_file, args.seeds)
    except SweepError as err:
        print(f"map error: {err}", file=sys.stderr)
        return 2
    workers = args.workers or (2 if args.dask == "local" else 1)
    tty = sys.stderr.isatty()
    try:
        result, ds, cs = run_map(study, args.out, workers=workers, dask=args.dask, progress=not args.quiet and tty,
                                 progress_lines=not args.quiet and not tty)
    except SweepError as err:
        print(f"map error: {err}", file=sys.stderr)
        return 2
    bad = [r for r in result.rows if r.get("status") != "ok"]
    if not args.quiet:
        print(f"{len(cs)} cells, {sum(c.holds for c in cs)} where the kinematic prediction holds;"
              f" {len(result.rows)} runs ({result.ran} run now, {result.skipped} already done), {len(bad)} not ok"
              f" -> {args.out / 'map.md'}, {args.out / 'map.nc'}, {args.out / 'map.png'}")
    return 0 if not bad else 1


__all__ = ["MapFile", "StudyMap", "load_map", "run_map", "map_dataset", "cells", "map_markdown", "map_figure",
           "every_airframe", "draws", "kd_auto", "cmd_study"]

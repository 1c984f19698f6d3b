"""The run loop: config -> vehicles, guidance, formation -> one labelled dataset.

Owns the integer-tick schedule (the vehicles step every tick; the GPS, the GVF, the formation task
and the logging fire on their own ticks), the divergence checks and the preallocated logs. A tick is
dt_s for the kinematic model and the control period for JSBSim (whose vehicles sub-step the FDM). It wires blocks together and
holds no physics of its own: the aircraft are in ``fdm``, guidance in ``autopilot``, the
consensus in ``formation``.
"""

from __future__ import annotations

import json
import os
import sys
import time
from dataclasses import dataclass

import numpy as np
import xarray as xr
from tqdm import tqdm

from autopilot.curves import Circle
from autopilot.gvf import GVFParams, gvf_bank_on
from autopilot.sensors import coordinated_turn_rate
from experiments.simulation.config import Config, ConfigError, config_to_yaml
from experiments.simulation.formation import DistributedFormation, MatrixFormation, build_gps, faults_json
from experiments.simulation.vehicles import SIXDOF_VARS, WIND_VARS, build_vehicles
from experiments.simulation.provenance import provenance_attrs
from experiments.simulation.tuning import keep_heap_memory
from formation.consensus import RadiusConsensus

STATUS_OK = "ok"
STATUS_INTERRUPTED = "interrupted"  # Ctrl-C in the loop (keep_on_interrupt): the log up to it is kept


@dataclass
class RunResult:
    dataset: xr.Dataset
    status: str
    wall_time_s: float  # setup_s + loop_s
    setup_s: float = 0.0  # vehicles (trim, gain design, JSBSim loads), formation, schedules, logs
    loop_s: float = 0.0
    output_s: float = 0.0  # building the dataset after the loop


def build_curve(cfg: Config):
    return cfg.trajectory.curve()


def build_consensus(cfg: Config) -> RadiusConsensus:
    f = cfg.formation
    return RadiusConsensus(
        cfg.edge_indices(),
        len(cfg.aircraft),
        cfg.desired_phase_rad(),
        f.gain_m_per_rad * build_curve(cfg).gain_scale(),  # k in metres of radius of the equal-length circle
        f.max_radius_change_m,
        cfg.trajectory.direction_sign,
    )


AIRCRAFT_VARS = {
    # name: (units, long name)
    "east_m": ("m", "east position (local ENU)"),
    "north_m": ("m", "north position (local ENU)"),
    "up_m": ("m", "altitude above the local origin"),
    "course_rad": ("rad", "course, ENU angle counter-clockwise from east"),
    "heading_rad": ("rad", "heading, ENU angle counter-clockwise from east"),
    "groundspeed_mps": ("m s-1", "ground speed"),
    "airspeed_mps": ("m s-1", "true airspeed"),
    "bank_rad": ("rad", "bank angle, positive right wing down"),
    "bank_cmd_rad": ("rad", "bank-angle command from the GVF"),
    "radius_cmd_m": ("m", "commanded radius R + u_r (R = L / 2 pi for a curve other than a circle)"),
    "phase_rad": ("rad", "phase 2 pi s / L, s the arc length counter-clockwise from the curve's origin (a circle's atan2)"),
    "table_size": ("1", "neighbours heard within the timeout (on-board table rows in use; NaN in matrix mode)"),
    "away": ("1", "1 while the aircraft has left the formation (leave fault)"),
}


def build_formation(cfg: Config, consensus: RadiusConsensus, gps):
    if cfg.formation.mode == "matrix":
        return MatrixFormation(cfg, consensus)
    return DistributedFormation(cfg, gps)


def schedule(period_s: float, step_s: float, n_steps: int) -> np.ndarray:
    """Ticks of a task of this period: the first tick at or after each multiple of the period."""
    per = period_s / step_s
    m = np.arange(int(n_steps / per) + 2)
    ticks = np.unique(np.ceil(m * per - 1e-9).astype(np.int64))
    return ticks[ticks <= n_steps]


_GIB = 2.0**30


def run_size_bytes(cfg: Config) -> dict[str, float]:
    """Memory the run's arrays take (bytes): the logs (time x aircraft per variable, time x edge) with
    the metrics' working copies of a few of them, and the per-tick schedules (the GVF's ticks)."""
    n_ac, n_edges = len(cfg.aircraft), len(cfg.graph_edges)
    n_steps = cfg.ticks(cfg.duration_s)
    n_log = n_steps // max(1, cfg.ticks(cfg.log_dt_s)) + 1
    n_vars = len(AIRCRAFT_VARS) + (len(SIXDOF_VARS) if cfg.model == "jsbsim" else 0)
    logs = 8.0 * n_log * ((n_vars + 6) * n_ac + 2 * n_edges)  # + distances, errors, masks in the metrics
    n_guidance = n_steps * cfg.step_s * cfg.guidance.rate_hz + 2
    schedules = (n_steps + 1.0) + 3 * 8.0 * n_guidance  # tick flags; multiples, ceil, unique (int64)
    # a JSBSim wing with its autopilot and sensors: 1.35-1.5 MiB resident each (bench/bench_sixdof_fleet.py)
    models = 2.0 * 2**20 * n_ac if cfg.model == "jsbsim" else 0.0
    return {"logs": logs, "schedules": schedules, "models": models}


def available_memory_bytes() -> float:
    """MemAvailable of /proc/meminfo (Linux); the physical memory elsewhere."""
    try:
        with open("/proc/meminfo") as f:
            for line in f:
                if line.startswith("MemAvailable:"):
                    return float(line.split()[1]) * 1024.0
    except OSError:
        pass
    return float(os.sysconf("SC_PHYS_PAGES") * os.sysconf("SC_PAGE_SIZE"))


def check_run_size(cfg: Config, available_bytes: float | None = None) -> None:
    """ConfigError (one line naming duration_s, log_dt_s, aircraft) if the run's arrays cannot fit."""
    size = run_size_bytes(cfg)
    need = size["logs"] + size["schedules"] + size["models"]
    avail = available_memory_bytes() if available_bytes is None else available_bytes
    if need > avail:
        raise ConfigError(
            f"duration_s, log_dt_s, aircraft: {cfg.duration_s:g} s logged every {cfg.log_dt_s:g} s for"
            f" {len(cfg.aircraft)} aircraft would need {need / _GIB:.3g} GiB of memory (logs {size['logs'] / _GIB:.3g} GiB,"
            f" schedules {size['schedules'] / _GIB:.3g} GiB"
            + (f", 6-DOF aircraft {size['models'] / _GIB:.3g} GiB" if size["models"] else "")
            + f"); {avail / _GIB:.3g} GiB available"
        )


def simulate(cfg: Config, progress: bool = False, keep_on_interrupt: bool = False,
             config_yaml: str | None = None) -> RunResult:
    """Run one experiment; never raises on divergence: the status says why it stopped.

    keep_on_interrupt: a KeyboardInterrupt in the loop ends the run with status "interrupted" and
    the log so far, instead of propagating (the CLI's Ctrl-C; a sweep worker lets it propagate, so
    that an interrupted run is never recorded as done). config_yaml: the resolved config as text, when
    the caller has it already (it is dumped once per run: 10 000 aircraft take a while).
    """
    keep_heap_memory()
    wall0 = time.perf_counter()
    fleet = build_vehicles(cfg)
    curve = build_curve(cfg)
    consensus = build_consensus(cfg)
    gps = build_gps(cfg)
    formation = build_formation(cfg, consensus, gps)
    gp = GVFParams(
        ke=cfg.guidance.ke,
        kd=cfg.guidance.kd,
        max_bank_rad=np.radians(cfg.guidance.max_bank_deg),
        direction=cfg.trajectory.direction_sign,
    )
    circle = isinstance(curve, Circle)
    ce, cn = cfg.trajectory.center_en_m
    r_ref = cfg.trajectory.reference_radius_m
    n_ac = fleet.n
    n_edges = len(consensus.tail)
    dt = cfg.step_s
    n_steps = cfg.ticks(cfg.duration_s)
    log_every = cfg.ticks(cfg.log_dt_s)
    n_log = n_steps // log_every + 1
    guidance_ticks = schedule(1.0 / cfg.guidance.rate_hz, dt, n_steps)
    is_guidance = np.zeros(n_steps + 1, dtype=bool)
    is_guidance[guidance_ticks] = True
    use_gps_nav = cfg.sensors.navigation == "gps"
    need_gps = use_gps_nav or cfg.formation.mode == "distributed"  # the matrix form reads true phases
    alt_sp = np.array([a.alt_m for a in cfg.aircraft])
    speed_sp = np.array([a.airspeed_mps for a in cfg.aircraft])

    extra_vars = {**WIND_VARS, **(SIXDOF_VARS if cfg.model == "jsbsim" else {})}
    logs = {name: np.full((n_log, n_ac), np.nan) for name in {**AIRCRAFT_VARS, **extra_vars}}
    edge_log = np.full((n_log, n_edges), np.nan)
    bank_cmd = np.zeros(n_ac)
    status = STATUS_OK
    i_log = 0

    bar = tqdm(
        total=n_steps,
        disable=not progress,
        delay=2.0,
        unit="step",
        desc=cfg.name,
        leave=False,
        file=sys.stderr,
    )
    loop0 = time.perf_counter()
    try:
        for k in range(n_steps + 1):
            st = fleet.state()
            formation.apply_events(k, st)
            if need_gps:
                gps.update(k, st.east_m, st.north_m, st.up_m, formation.gps_ok, st.vel_e_mps, st.vel_n_mps)
            formation.update(k, st)
            if is_guidance[k] and k < n_steps:
                if use_gps_nav:  # what the aircraft knows: its last fix, dead-reckoned to now
                    turn = coordinated_turn_rate(bank_cmd, speed_sp)  # the turn it commands: propagates the fix
                    nav_e, nav_n, nav_ve, nav_vn = gps.dead_reckoned(k * dt, turn)
                    if not np.all(np.isfinite(nav_e)):  # no fix yet: fly on truth until the first fix
                        ok = np.isfinite(nav_e)
                        nav_e, nav_n = np.where(ok, nav_e, st.east_m), np.where(ok, nav_n, st.north_m)
                        nav_ve, nav_vn = np.where(ok, nav_ve, st.vel_e_mps), np.where(ok, nav_vn, st.vel_n_mps)
                else:
                    nav_e, nav_n, nav_ve, nav_vn = st.east_m, st.north_m, st.vel_e_mps, st.vel_n_mps
                if circle:  # per-aircraft centre and radius: R + u_r, or a holding circle
                    target = Circle((formation.target_e, formation.target_n), formation.target_r)
                    bank_cmd = gvf_bank_on(target, nav_e, nav_n, 0.0, nav_ve, nav_vn, gp)
                else:
                    bank_cmd = gvf_bank_on(curve, nav_e, nav_n, formation.u_r, nav_ve, nav_vn, gp)
            if k % log_every == 0:
                theta = curve.phase_rad(st.east_m, st.north_m)
                row = logs
                row["east_m"][i_log] = st.east_m
                row["north_m"][i_log] = st.north_m
                row["up_m"][i_log] = st.up_m
                row["course_rad"][i_log] = st.course_rad
                row["heading_rad"][i_log] = st.heading_rad
                row["groundspeed_mps"][i_log] = st.groundspeed_mps
                row["airspeed_mps"][i_log] = st.airspeed_mps
                row["bank_rad"][i_log] = st.bank_rad
                row["bank_cmd_rad"][i_log] = bank_cmd
                row["radius_cmd_m"][i_log] = r_ref + formation.u_r
                row["phase_rad"][i_log] = theta
                row["table_size"][i_log] = formation.table_sizes(k)
                row["away"][i_log] = formation.away
                for name, arr in fleet.extras().items():
                    row[name][i_log] = arr
                edge_log[i_log] = consensus.edge_errors(theta)
                i_log += 1
                failure = fleet.failure()
                if failure is None and not (np.all(np.isfinite(st.east_m)) and np.all(np.isfinite(st.north_m))):
                    failure = f"diverged: non-finite position at t={k * dt:.3f} s"
                if failure is not None:
                    status = failure
                    break
                bar.update(min(log_every, n_steps - bar.n))
            if k == n_steps:
                break
            fleet.step(bank_cmd, alt_sp, speed_sp)
    except KeyboardInterrupt:
        if not keep_on_interrupt:
            raise
        status = STATUS_INTERRUPTED  # rows up to i_log are whole: a row counts once i_log moved past it
    finally:
        bar.close()
    loop_end = time.perf_counter()
    wall = loop_end - wall0

    # whole ticks times dt, rounded to the nanosecond so that 288 * 0.1 reads 28.8
    time_s = np.round(np.arange(i_log) * log_every * dt, 9)
    meta = {**AIRCRAFT_VARS, **extra_vars}
    data_vars = {
        name: (("time", "aircraft"), logs[name][:i_log], {"units": units, "long_name": long})
        for name, (units, long) in meta.items()
    }
    data_vars["edge_error_rad"] = (
        ("time", "edge"),
        edge_log[:i_log],
        {"units": "rad", "long_name": "wrap(B^T theta - z*) per edge"},
    )
    ds = xr.Dataset(
        data_vars,
        coords={
            "time": ("time", time_s, {"units": "s"}),
            "aircraft": ("aircraft", np.array(cfg.ids, dtype=np.int32), {"long_name": "aircraft id"}),
            "edge": ("edge", np.arange(n_edges, dtype=np.int32)),
            "edge_tail": ("edge", np.array([e[0] for e in cfg.graph_edges], dtype=np.int32)),
            "edge_head": ("edge", np.array([e[1] for e in cfg.graph_edges], dtype=np.int32)),
            "edge_desired_rad": ("edge", consensus.desired_rad, {"units": "rad"}),
        },
        attrs={
            "name": cfg.name,
            "model": cfg.model,
            "seed": cfg.seed,
            "status": status,
            "dt_s": dt,
            "log_dt_s": cfg.log_dt_s,
            "engage_s": cfg.formation.engage_s,
            "circle_center_e_m": ce,
            "circle_center_n_m": cn,
            "circle_radius_m": r_ref,  # the circle's, or L / 2 pi of another curve
            "curve_json": json.dumps(curve.params()),
            "curve_length_m": float(curve.length_m()),
            "direction": cfg.trajectory.direction,
            "area_center_e_m": cfg.area.center_en_m[0],
            "area_center_n_m": cfg.area.center_en_m[1],
            "area_radius_m": cfg.area.radius_m,
            "convergence_tol_rad": cfg.formation.convergence_tol_rad,
            "formation_mode": cfg.formation.mode,
            "faults_json": faults_json(cfg),
            "messages_json": json.dumps(formation.message_summary()),
            "staleness_json": json.dumps(formation.staleness()),
            "frame": "local ENU (east, north, up), metres; angles counter-clockwise from east",
            "config_yaml": config_to_yaml(cfg) if config_yaml is None else config_yaml,
            **provenance_attrs(),
        },
    )
    return RunResult(ds, status, wall, setup_s=loop0 - wall0, loop_s=loop_end - loop0,
                     output_s=time.perf_counter() - loop_end)



"""``model: array6dof`` against ``model: jsbsim`` (the oracle): the same configs, the same outcome.

The array6dof kind flies the jsbsim kind's aircraft, autopilot, sensors and air with the JSBSim wings
replaced by one array twin (fdm/array6dof_wings.py over fdm/array6dof). The twin matches JSBSim to
about 1e-9 m a frame, so a run on it must not only end as the jsbsim run does (status, convergence time
within 1 s, 2 s with wind or turbulence: issue 40) but follow the same trajectory to within nanometres.
The bounds below are about 3x the gaps measured on this machine (written next to each); a fault in the
wing I/O is far above them (measured on wind_5 over 30 s: without the zero-length frame after run_ic,
which puts the wind into the accelerations, positions part by 8.7 m; without the rectangular-Euler
first step, by 18 mm).
"""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest
import yaml

from experiments.simulation.config import ConfigError, load_config
from experiments.simulation.runner import simulate

from .conftest import CONFIGS, REPO

# one worker compiles the twin's kernels (on a cold numba cache, about 40 s of CPU) and flies every array6dof test
pytestmark = pytest.mark.xdist_group("array6dof")

pytest.importorskip("jsbsim")

POS = ("east_m", "north_m", "up_m")


def _pos_gap(a, b) -> float:
    """Largest distance (m) between the two runs' logged positions of one aircraft at one time."""
    assert a.east_m.shape == b.east_m.shape
    return float(np.sqrt(sum((a[v].values - b[v].values) ** 2 for v in POS)).max())


def _both(path, overrides):
    return {m: simulate(load_config(path, [f"model={m}", *overrides])) for m in ("jsbsim", "array6dof")}


# config: (convergence tolerance s, position bound m, bank bound rad). Measured over the full 150 s
# (positions; bank): imav2017 4.9e-9 m, 1.4e-10 rad; wind_5 4.3e-9, 1.4e-10; turbulence_light 1.4e-8,
# 1.2e-9; figure8 4.7e-9, 2.0e-10. Convergence times were equal to the log step (29.8, 22.8, 129.5, 47.0 s).
FULL_RUNS = {
    "imav2017": (1.0, 1.5e-8, 5e-10),
    "wind_5": (2.0, 1.5e-8, 5e-10),
    "turbulence_light": (2.0, 4.5e-8, 4e-9),
    "figure8": (1.0, 1.5e-8, 6e-10),
}


@pytest.mark.slow
@pytest.mark.parametrize("name", list(FULL_RUNS))
def test_a_full_run_on_array6dof_is_the_jsbsim_run(name):
    from experiments.analysis.metrics import summarize

    tol_s, pos_m, bank_rad = FULL_RUNS[name]
    path = CONFIGS / f"{name}.yaml"
    runs = _both(path, [])
    cfg = load_config(path, [])
    j, a = runs["jsbsim"], runs["array6dof"]
    assert a.dataset.attrs["model"] == "array6dof"
    assert a.status == j.status == "ok"
    sj, sa = (summarize(r.dataset, cfg.formation.max_radius_change_m, cfg.formation.gain_m_per_rad) for r in (j, a))
    assert sj["convergence_time_s"] is not None
    assert abs(sa["convergence_time_s"] - sj["convergence_time_s"]) <= tol_s
    gap = _pos_gap(j.dataset, a.dataset)
    assert gap <= pos_m, gap
    bank = float(np.abs(j.dataset.bank_rad.values - a.dataset.bank_rad.values).max())
    assert bank <= bank_rad, bank


def _short_overrides(path) -> list[str]:
    """5 s of flight: the formation engaged and any fault started within them."""
    raw = yaml.safe_load(path.read_text())
    sets = ["duration_s=5"]
    if raw.get("formation", {}).get("engage_s", 0.0) > 5.0:
        sets.append("formation.engage_s=5")
    for k, f in enumerate(raw.get("faults") or []):
        sets.append(f"faults.{k}.start_s=2")
        if "end_s" in f:
            sets.append(f"faults.{k}.end_s=4")
    return sets


SHIPPED = sorted(p.stem for p in CONFIGS.glob("*.yaml"))


@pytest.mark.parametrize("name", SHIPPED)
def test_every_shipped_config_flies_on_array6dof(name):
    # measured over the 5 s: at most 3.9e-9 m between the two models' positions, every config
    path = CONFIGS / f"{name}.yaml"
    runs = _both(path, _short_overrides(path))
    j, a = runs["jsbsim"], runs["array6dof"]
    assert a.status == j.status == "ok"
    assert a.dataset.time.values[-1] == pytest.approx(5.0)
    assert _pos_gap(j.dataset, a.dataset) <= 1.2e-8
    # measured: bank and pitch 8.3e-10 rad, airspeed and the sampled turbulence 2.4e-8 m/s (turbulence_moderate:
    # the field sampled 1e-9 m apart), soc 3e-13
    for v, bound in (("bank_rad", 3e-9), ("pitch_rad", 3e-9), ("airspeed_mps", 7.5e-8), ("soc", 1e-12),
                     ("wind_e_mps", 7.5e-8), ("wind_n_mps", 7.5e-8), ("wind_u_mps", 7.5e-8)):
        assert np.abs(j.dataset[v].values - a.dataset[v].values).max() <= bound, v


@pytest.mark.parametrize("overrides", [
    ["jsbsim.pack=3S2P"], ["jsbsim.esc_brake=true"], ["jsbsim.initial_soc=0.3", "autopilot.vertical=classic"],
    ["jsbsim.fdm_rate_hz=240"], ["jsbsim.fdm_rate_hz=120", "jsbsim.control_rate_hz=120"],
], ids=["3S2P", "esc_brake", "classic_soc", "fdm_240", "control_120"])
def test_the_jsbsim_section_means_the_same_on_array6dof(overrides):
    # measured over the 10 s: 2.6e-9 to 4.0e-9 m (one bound for the five, 3x the largest). At fdm_rate_hz
    # 240 the flight controls' filters keep the coefficients of the dt the model was loaded at (JSBSim's
    # default 1/120 s, as JSBSimWing loads it): a twin built at 1/240 s flew 7 cm off within 20 s
    runs = _both(CONFIGS / "imav2017.yaml", [*overrides, "duration_s=10", "formation.engage_s=5"])
    assert runs["jsbsim"].status == runs["array6dof"].status == "ok"
    assert _pos_gap(runs["jsbsim"].dataset, runs["array6dof"].dataset) <= 1.2e-8


# (overrides, status, position bound m). Measured: the strike 2.6e-9 m before the last log row (on it, the
# struck wing is 0.63 m off: the twin holds a wing from the frame it strikes, JSBSim flies it on to the log
# tick); the empty pack 5.2e-6 m (1e-9 until the pack reaches its cutoff at about 10 s, then the gliding
# wings part to 4e-6 m: the twin's windmilling propeller, not the wing I/O, whose rows agree to 1e-12)
FAILURES = [
    (["aircraft.0.alt_m=0.12", "duration_s=20"], "ground strike: aircraft 1 at t=0.20 s", 1e-8),
    (["jsbsim.initial_soc=0.0005", "duration_s=30"], "battery empty: aircraft 1 at t=14.20 s", 1.5e-5),
]


@pytest.mark.parametrize("overrides, status, bound_m", FAILURES)
def test_a_failure_ends_the_run_as_on_jsbsim(overrides, status, bound_m):
    runs = _both(CONFIGS / "imav2017.yaml", overrides)
    assert runs["jsbsim"].status == status
    assert runs["array6dof"].status == status
    j, a = runs["jsbsim"].dataset, runs["array6dof"].dataset
    assert _pos_gap(j.isel(time=slice(0, -1)), a.isel(time=slice(0, -1))) <= bound_m
    assert _pos_gap(j.isel(time=[-1], aircraft=[1, 2]), a.isel(time=[-1], aircraft=[1, 2])) <= bound_m


def test_the_wings_io_is_jsbsimwings():
    """ArrayWings against WingFleet of JSBSimWings, open loop with gusts: sense, log and wind rows."""
    from autopilot.design import DesignTargets
    from experiments.simulation.vehicles.design_cache import trimmed_design
    from fdm.array6dof_wings import ArrayWings
    from fdm.jsbsim_fleet import WingFleet
    from fdm.jsbsim_wing import GeodeticOrigin, JSBSimWing, WingParams
    from fdm.trim import wing_init

    cfg = load_config(CONFIGS / "wind_5.yaml", ["model=jsbsim"])
    j, o = cfg.jsbsim, cfg.origin
    origin = (o.lat_deg, o.lon_deg, o.alt_m)
    params = WingParams(model=j.aircraft, pack=j.pack, dt_s=1 / j.fdm_rate_hz, origin=GeodeticOrigin(*origin))
    targets = DesignTargets(**cfg.autopilot.design_targets(), control_period_s=1.0 / j.control_rate_hz)
    inits = [wing_init(trimmed_design(j.aircraft, j.pack, a.airspeed_mps, origin, targets)[0], a.east_m, a.north_m,
                       a.alt_m, a.heading_rad, soc=j.initial_soc) for a in cfg.aircraft]
    wind = (*cfg.wind.en_mps, 0.0)
    jsb = WingFleet([JSBSimWing(params, i, seed=1, wind_enu_mps=wind) for i in inits])
    arr = ArrayWings(params, inits, wind_enu_mps=wind)
    n = len(inits)
    el = np.array([i.elevator - i.aileron for i in inits])
    er = np.array([i.elevator + i.aileron for i in inits])
    thr = np.array([i.throttle for i in inits])
    rng = np.random.default_rng(0)
    worst = np.abs(jsb.sense() - arr.sense()).max(axis=0)
    for k in range(300):
        if k % 6 == 0 and k > 60:
            g = rng.normal(0.0, 1.0, (3, n))
            jsb.set_gust_enu(*g)
            arr.set_gust_enu(*g)
        d = 0.05 * np.sin(k / 60 * np.arange(1, n + 1))
        worst = np.maximum(worst, np.abs(jsb.fly(el + d, er - d, thr, 2) - arr.fly(el + d, er - d, thr, 2)).max(axis=0))
    # measured: positions 3e-9 m, velocities 1e-12 m/s, angles 3e-11 rad
    assert (worst[:3] <= 1e-8).all() and (worst[3:] <= 1e-10).all(), worst
    lj, la = jsb.log_values(), arr.log_values()
    assert np.abs(lj - la).max() <= 1e-8, np.abs(lj - la).max(axis=0)  # measured: rpm 1e-10, the rest below
    assert np.array_equal(jsb.wind_enu(), arr.wind_enu())  # the gust added to the wind as FGWinds adds it
    assert not arr.settle_extra.any()
    # big fleets convert their reads as arrays: the same operations as the plain-float rows
    import fdm.array6dof_wings as W

    rows = arr.sense()
    saved, W.ROWS_BELOW = W.ROWS_BELOW, 0
    try:
        assert np.array_equal(arr.sense(), rows)
    finally:
        W.ROWS_BELOW = saved


def test_a_big_fleet_on_array6dof_is_the_jsbsim_fleet():
    """60 wings: the autopilot's array backend and the twin's reads converted as arrays."""
    sys.path.insert(0, str(REPO / "bench"))
    try:
        from make_fleet import fleet_config
    finally:
        sys.path.remove(str(REPO / "bench"))
    from experiments.simulation.config import parse_config

    runs = {m: simulate(parse_config(fleet_config(60, 2.0, model=m))) for m in ("jsbsim", "array6dof")}
    assert runs["jsbsim"].status == runs["array6dof"].status == "ok"
    # measured: 3e-9 m over the 2 s (6.0e-9 m over 10 s)
    assert _pos_gap(runs["jsbsim"].dataset, runs["array6dof"].dataset) <= 1e-8


SOURCE_JSBSIM = ["model=array6dof", "wind.turbulence.source=jsbsim", "wind.turbulence.correlation=independent"]
REFUSAL = ("wind.turbulence.source: jsbsim (JSBSim's own Dryden filters) is not modelled by model array6dof; "
           "use source: field (the shared turbulence field) or model: jsbsim")


def test_jsbsims_own_turbulence_is_refused_in_one_line():
    path = CONFIGS / "turbulence_light.yaml"
    with pytest.raises(ConfigError) as err:
        load_config(path, SOURCE_JSBSIM)
    assert str(err.value) == REFUSAL
    # the jsbsim model flies it
    assert load_config(path, ["model=jsbsim", *SOURCE_JSBSIM[1:]]).wind.turbulence.source == "jsbsim"
    # a config built without validation is refused when its vehicles are built
    from experiments.simulation.vehicles import ArraySixDofVehicles
    from fdm.array6dof_wings import TwinTurbulenceError

    cfg = load_config(path, ["model=jsbsim", *SOURCE_JSBSIM[1:]]).model_copy(update={"model": "array6dof"})
    with pytest.raises(TwinTurbulenceError, match="not modelled by model array6dof"):
        ArraySixDofVehicles(cfg)
    # through the CLI: the line on stderr, exit status 2
    p = subprocess.run([sys.executable, "-m", "experiments.apps.cli", "run", str(path), "--out", "/tmp/a6_refused",
                        *[x for s in SOURCE_JSBSIM for x in ("--set", s)]], capture_output=True, text=True, cwd=REPO,
                       timeout=120)
    assert p.returncode == 2
    assert p.stderr.strip() == f"config error: {REFUSAL}"

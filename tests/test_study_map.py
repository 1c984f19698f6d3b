"""The study map (issue 34): its file and expansion, the verdict per cell on numbers built by hand, and a small
map flown on the three models, read back against the runs' own summaries, with the jsbsim check (item 4)."""

import json
import math

import numpy as np
import pytest
import xarray as xr
import yaml

from experiments.apps.study_map import (CHECK, SIX, MAP_KEYS, WITHIN, _quantiles, cells, draws, every_airframe,
                                        load_map, run_map)
from experiments.analysis.outputs import read_dataset
from experiments.apps.sweep import SweepError

from .conftest import CONFIGS, REPO


def _map_file(tmp_path, **over):
    spec = {"base": str(CONFIGS / "turbulence_light.yaml"), "set": {"duration_s": 60.0}, "wind_mps": [0.0, 4.0],
            "kd": [0.5, 0.7], "airframes": ["wing15"], "seeds": 2, **over}
    path = tmp_path / "map.yaml"
    path.write_text(yaml.safe_dump(spec, sort_keys=False))
    return path


def test_expansion_pairs_the_draws_across_cells_and_models(tmp_path):
    study = load_map(_map_file(tmp_path, airframes=["wing15", "wing15_heavy"],
                               airframe_set={"wing15_heavy": {"autopilot.yaw_damper_fraction": 0.25}}))
    assert len(study.sweep.runs) == 2 * 2 * 2 * 2 * 2  # models x airframes x wind x kd x seeds
    by_seed = {}
    for r in study.sweep.runs:
        cfg = yaml.safe_load(r.config_yaml)
        p = r.parameters
        assert (cfg["model"], cfg["jsbsim"]["aircraft"], cfg["seed"]) == (p["model"], p["airframe"], p["seed"])
        assert cfg["guidance"]["kd"] == p["kd"] and cfg["wind"]["speed_mps"] == p["wind_mps"]
        assert cfg["duration_s"] == 60.0  # set, to every run
        assert cfg["autopilot"]["yaw_damper_fraction"] == (0.25 if p["airframe"] == "wing15_heavy" else 0.0)
        places = [(a["east_m"], a["north_m"], a["course_deg"]) for a in cfg["aircraft"]]
        by_seed.setdefault(p["seed"], set()).add((json.dumps(places), cfg["wind"]["from_deg"]))
        if p["model"] == "kinematic":  # the roll lag fitted to the cell's airframe, resolved before hashing
            assert isinstance(cfg["kinematic"]["roll_tau_s"], float) and cfg["kinematic"]["roll_tau_s"] > 0
    # one draw per seed, whatever the cell and the model; two seeds draw differently
    assert all(len(v) == 1 for v in by_seed.values()) and len({next(iter(v)) for v in by_seed.values()}) == 2
    d = draws(0, 1, 3, (40.0, 80.0))
    assert all(40.0 <= r <= 80.0 for r in d["distance_m"]) and 0.0 <= d["from_deg"] < 360.0
    assert "wing15" in every_airframe() and "engine" not in every_airframe()


@pytest.mark.parametrize("over, line", [
    ({"kd": [0.5, 0.5]}, "kd: a value twice"),
    ({"airframes": ["wing99"]}, "airframes: 'wing99' is not an aircraft under aircraft/"),
    ({"airframe_set": {"wing99": {"guidance.kd": 0.4}}}, "airframe_set: 'wing99' is not an aircraft under aircraft/"),
    ({"check": {"kd": [0.9]}}, "check.kd: [0.9] not on the map's axis"),
    ({"models": ["kinematic"]}, "models: the map compares kinematic with array6dof"),
    ({"speed": 3}, "speed: unknown key"),
])
def test_a_bad_map_file_is_one_line(tmp_path, over, line):
    with pytest.raises(SweepError) as err:
        load_map(_map_file(tmp_path, **over))
    assert line in str(err.value) and "\n" not in str(err.value)


def test_the_command_exits_2_on_a_bad_map(tmp_path, capsys):
    from experiments.apps.cli import main

    assert main(["study", "map", str(_map_file(tmp_path, kd=[])), "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("map error:") and "kd" in err[0]


def test_the_command_refuses_a_bad_dask_address_in_one_line(tmp_path, capsys):
    from experiments.apps.cli import main

    assert main(["study", "map", str(_map_file(tmp_path)), "--out", str(tmp_path / "o"), "--dask", "nowhere"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err == ["dcfsim: error: --dask: expected tcp://HOST:PORT or local, got 'nowhere'"]
    assert not (tmp_path / "o").exists()


def test_quantiles_of_the_seeds():
    assert _quantiles(np.array([3.0, 1.0, 2.0, 5.0, 4.0])) == (3.0, 1.0, 5.0)  # 5 seeds: the ends
    assert _quantiles(np.array([1.0, np.inf, 2.0])) == (2.0, 1.0, np.inf)  # a draw that never converged
    assert all(math.isnan(v) for v in _quantiles(np.array([])))


def _hand_map(six_t, kin_t, six_band, kin_band, check_t=None):
    """A one-cell map.nc with the given per-seed convergence times (None: never) and bands."""
    n = len(six_t)
    models = ["kinematic", SIX] + ([CHECK] if check_t is not None else [])
    shape = (1, 1, 1, len(models), n)
    conv = np.full(shape, np.nan)
    band = np.full(shape, np.nan)
    status = np.full(shape, "", dtype=object)
    for m, (t, b) in enumerate([(kin_t, kin_band), (six_t, six_band)] + ([(check_t, six_band)] if check_t else [])):
        conv[0, 0, 0, m] = [np.nan if v is None else v for v in t]
        band[0, 0, 0, m] = b
        status[0, 0, 0, m] = "ok"
    zero = np.zeros(shape)
    return xr.Dataset({"convergence_time_s": (MAP_KEYS, conv), "phase_error_band_rad": (MAP_KEYS, band),
                       "steady_phase_bias_rad": (MAP_KEYS, zero), "max_bank_deg": (MAP_KEYS, zero),
                       "final_phase_error_max_rad": (MAP_KEYS, zero), "status": (MAP_KEYS, status.astype(str))},
                      coords={"wind_mps": [3.0], "kd": [0.6], "airframe": ["wing15"], "model": models,
                              "seed": np.arange(1, n + 1)})


def test_the_verdict_of_a_cell():
    # kinematic 5 % late on every seed, the band 5 % narrow: holds
    c, = cells(_hand_map([40.0, 50.0, 60.0], [42.0, 52.5, 63.0], [0.1, 0.2, 0.1], [0.095, 0.19, 0.095]))
    assert c.holds and c.error[0] == pytest.approx(0.05) and c.band_error[0] == pytest.approx(-0.05)
    # 15 % late: differs
    c, = cells(_hand_map([40.0, 50.0, 60.0], [46.0, 57.5, 69.0], [0.1] * 3, [0.1] * 3))
    assert not c.holds and c.verdict.startswith("differs") and c.error[0] == pytest.approx(0.15)
    assert 0.15 > WITHIN
    # one draw converges on the kinematic model only: differs, whatever the others do; the 6-DOF failure counted
    c, = cells(_hand_map([40.0, None, 60.0], [40.0, 50.0, 60.0], [0.1] * 3, [0.1] * 3))
    assert not c.holds and c.outcome_mismatch == 1 and c.six_converged == 2 and "1/3" in c.verdict
    # neither converges on any seed, the bands agree: the steady state decides, and it holds
    c, = cells(_hand_map([None] * 3, [None] * 3, [0.2, 0.3, 0.25], [0.21, 0.29, 0.26]))
    assert c.holds and math.isnan(c.error[0]) and c.six_converged == 0


def test_a_run_that_stopped_early_gives_no_figure_to_the_cell():
    ds = _hand_map([40.0, 50.0, 60.0], [40.0, 50.0, 60.0], [0.1, 0.2, 9.0], [0.1, 0.2, 0.3])
    ds.status.loc[dict(model=SIX, seed=3)] = "ground strike: aircraft 1 at t=12.00 s"
    c, = cells(ds)
    # the strike counts as not converged (its 60 s is not taken), and its band (9 rad) is not in the cell's
    assert c.six_converged == 2 and c.outcome_mismatch == 1 and not c.holds
    assert c.band_six_rad == pytest.approx((0.1, 0.1, 0.2)) and c.band_error == pytest.approx((0.0, 0.0, 0.0))


def test_the_jsbsim_check_against_the_seeds_spread():
    c, = cells(_hand_map([40.0, 50.0, 60.0], [40.0] * 3, [0.1] * 3, [0.1] * 3, check_t=[41.0, 55.0, 62.0]))
    assert c.check_gap_s == pytest.approx(5.0) and c.check_agrees()  # 5 s inside a 20 s spread
    c, = cells(_hand_map([40.0, 41.0, 40.5], [40.0] * 3, [0.1] * 3, [0.1] * 3, check_t=[40.0, 47.0, 40.5]))
    assert c.check_gap_s == pytest.approx(6.0) and not c.check_agrees()  # 6 s outside a 1 s spread
    c, = cells(_hand_map([40.0, None, 40.5], [40.0] * 3, [0.1] * 3, [0.1] * 3, check_t=[40.0, None, 40.5]))
    assert c.check_gap_s == 0.0 and c.check_agrees()  # never on both in the same draw


@pytest.mark.slow
@pytest.mark.xdist_group("array6dof")
def test_a_small_map_on_the_three_models_reads_back_its_runs(tmp_path):
    path = _map_file(tmp_path, wind_mps=[3.0], kd=[0.6], seeds=2, check={"seeds": 2})
    study = load_map(path)
    out = tmp_path / "out"
    result, ds, cs = run_map(study, out)
    assert result.ran == 6 and not result.errors
    saved = read_dataset(out / "map.nc")
    assert dict(saved.sizes) == {"wind_mps": 1, "kd": 1, "airframe": 1, "model": 3, "seed": 2}
    for row in result.rows:  # every figure of map.nc is its run's own summary.json's
        summary = json.loads((out / "runs" / row["run_id"] / "summary.json").read_text())
        sel = {k: row[k] for k in MAP_KEYS}
        assert str(saved.status.sel(sel).values) == summary["status"] == "ok"
        t = float(saved.convergence_time_s.sel(sel).values)
        assert (math.isnan(t) and summary["convergence_time_s"] is None) or t == summary["convergence_time_s"]
        assert float(saved.final_phase_error_max_rad.sel(sel).values) == summary["final_phase_error_max_rad"]
        assert 0.0 < float(saved.max_bank_deg.sel(sel).values) <= 90.0
    # item 4: the jsbsim re-flight agrees with the twin, seed by seed, within the seeds' spread (here: the same
    # convergence, the twin follows JSBSim to 1e-8 m)
    c, = cs
    assert c.check_n == 2 and c.check_agrees()
    six = saved.sel(model=SIX, wind_mps=3.0, kd=0.6, airframe="wing15")
    jsb = saved.sel(model=CHECK, wind_mps=3.0, kd=0.6, airframe="wing15")
    np.testing.assert_allclose(jsb.final_phase_error_max_rad.values, six.final_phase_error_max_rad.values, atol=1e-6)
    text = (out / "map.md").read_text()
    assert f"{CHECK} re-flew 1 cells (2 seeds each)" in text and (out / "map.png").stat().st_size > 10_000
    # resumable as a sweep: nothing runs again, the same map
    again, ds2, _ = run_map(load_map(path), out)
    assert again.ran == 0 and again.skipped == 6
    xr.testing.assert_identical(ds2.drop_attrs(), ds.drop_attrs())


@pytest.mark.slow
@pytest.mark.xdist_group("array6dof")
def test_the_cell_docs_study_states_is_re_flown(tmp_path):
    """docs/study.md states one cell of the shipped map (wing15, calm mean wind, kd 0.55); the shipped map file
    cut to that cell flies the same runs (the same draws: they depend on the seed alone), and its figures are
    the docs'. Convergence times are multiples of the 0.1 s log step (one step allowed across machines), the
    bands 0.05 deg."""
    import re

    text = (REPO / "docs" / "study.md").read_text()
    m = re.search(r"wing15 at 0 m/s and\s+kd 0\.55, array6dof ([\d.]+) s \[([\d.]+), ([\d.]+)\], kinematic ([\d.]+) s"
                  r" \[([\d.]+), ([\d.]+)\], paired time error \+(\d+) %, band ([\d.]+) deg on\s+the wing and ([\d.]+) deg",
                  text)
    assert m, "docs/study.md no longer states its example cell"
    six, kin = tuple(map(float, m.group(1, 2, 3))), tuple(map(float, m.group(4, 5, 6)))
    err, band_six, band_kin = int(m.group(7)), float(m.group(8)), float(m.group(9))
    spec = yaml.safe_load((REPO / "experiments" / "sweeps" / "study_map.yaml").read_text())
    spec.update({"base": str(REPO / "experiments" / "configs" / "turbulence_light.yaml"), "airframes": ["wing15"],
                 "wind_mps": [0.0], "kd": [0.55]})
    spec.pop("check")
    path = tmp_path / "cell.yaml"
    path.write_text(yaml.safe_dump(spec, sort_keys=False))
    _, ds, (c,) = run_map(load_map(path), tmp_path / "out", workers=1)
    assert c.n == 5 and c.holds
    np.testing.assert_allclose(c.six, six, atol=0.1 + 1e-9)
    np.testing.assert_allclose(c.kin, kin, atol=0.1 + 1e-9)
    assert round(100 * c.error[0]) == err
    assert abs(math.degrees(c.band_six_rad[0]) - band_six) <= 0.05 + 1e-9
    assert abs(math.degrees(c.band_kin_rad[0]) - band_kin) <= 0.05 + 1e-9


def test_the_kd_auto_map_flies_the_rules_designs():
    """experiments/sweeps/study_map_kd_auto.yaml writes out the gains and yaw dampers guidance.kd: auto designs
    for its airframes on the map's base scenario: if the rule changes, so must the file (and docs/study.md)."""
    from experiments.apps.gain_design import lateral_design
    from experiments.simulation.config import load_config

    spec = yaml.safe_load((REPO / "experiments" / "sweeps" / "study_map_kd_auto.yaml").read_text())
    base = REPO / "experiments" / "configs" / "turbulence_light.yaml"
    designed = set()
    for a in spec["airframes"]:
        design, flown = lateral_design(load_config(base, [f"jsbsim.aircraft={a}"]))
        designed.add(round(design.kd, 3))
        damper = spec.get("airframe_set", {}).get(a, {}).get("autopilot.yaw_damper_fraction", 0.0)
        assert damper == flown.autopilot.yaw_damper_fraction, a
    assert designed == set(spec["kd"])


def test_the_damped_cell_docs_study_states_is_re_flown(tmp_path):
    """docs/study.md's row for the heavy wing flown as kd auto flies it (the yaw damper, kd 0.527), calm mean
    wind: its 6-DOF and kinematic medians and the paired time error, re-flown on the kd-auto map's file."""
    import re

    text = (REPO / "docs" / "study.md").read_text()
    m = re.search(r"\| wing15_heavy \+ damper, 0\.527 \| ([\d.]+) / ([\d.]+), ([+-]\d+) %, ([+-]\d+) % \|", text)
    assert m, "docs/study.md no longer states the damped heavy wing's calm-air cell"
    six, kin, err, band_err = float(m.group(1)), float(m.group(2)), int(m.group(3)), int(m.group(4))
    spec = yaml.safe_load((REPO / "experiments" / "sweeps" / "study_map_kd_auto.yaml").read_text())
    spec.update({"base": str(REPO / "experiments" / "configs" / "turbulence_light.yaml"),
                 "airframes": ["wing15_heavy"], "wind_mps": [0.0], "kd": [0.527]})
    path = tmp_path / "cell.yaml"
    path.write_text(yaml.safe_dump(spec, sort_keys=False))
    _, ds, (c,) = run_map(load_map(path), tmp_path / "out", workers=1)
    assert c.n == 5 and c.six_converged == c.kin_converged == 5
    assert abs(c.six[0] - six) <= 0.1 + 1e-9 and abs(c.kin[0] - kin) <= 0.1 + 1e-9
    assert round(100 * c.error[0]) == err and round(100 * c.band_error[0]) == band_err
    # the run flew the damper (the map's airframe_set), as the rule designs it
    cfg = yaml.safe_load(ds.attrs["map_file"])
    assert cfg["airframe_set"]["wing15_heavy"]["autopilot.yaw_damper_fraction"] == 0.5

"""Kinematic against 6-DOF: the study metrics against constructed truth, the compare command, and the
design card's tolerance checks of the 6-DOF wing against the kinematic baseline in wind."""

import json
import math
from pathlib import Path

import numpy as np
import pytest

from experiments.apps.cli import main
from experiments.analysis.study import history_difference, study_metrics
from experiments.simulation.config import load_config
from experiments.analysis.metrics import convergence_time
from experiments.simulation.runner import simulate

from .conftest import CONFIGS
from .png_checks import assert_png_figure


@pytest.fixture(scope="module")
def short_run():
    """A 40 s kinematic imav2017 run: engage at 20 s, logged every 0.1 s (401 samples)."""
    return simulate(load_config(CONFIGS / "imav2017.yaml", ["duration_s=40"])).dataset


def test_bank_saturation_counts_the_time_at_the_limit_after_engage(short_run):
    ds = short_run.copy(deep=True)
    limit = math.radians(40.0)  # guidance.max_bank_deg of imav2017
    cmd = np.zeros_like(ds.bank_cmd_rad.values)
    t = ds.time.values
    cmd[(t >= 10.0) & (t < 15.0), 0] = limit  # before engage: capture, not counted
    cmd[(t >= 25.0) & (t < 28.0), 1] = -limit  # 3.0 s at the (negative) limit
    cmd[(t >= 30.0) & (t < 31.0), 2] = limit  # 1.0 s
    cmd[(t >= 32.0) & (t < 39.0), 2] = 0.99 * limit  # near, not at, the limit
    ds["bank_cmd_rad"].values[:] = cmd
    assert study_metrics(ds)["bank_saturated_s"] == pytest.approx(3.0)  # the worst aircraft


def test_steady_state_bands_look_at_the_last_third_after_engage(short_run):
    ds = short_run.copy(deep=True)
    t = ds.time.values
    err = np.full_like(ds.edge_error_rad.values, 0.01)
    err[t < 33.0, 0] = 0.5  # outside the window (t >= 40 - 20 / 3 = 33.33 s)
    err[t == 35.0, 1] = -0.07  # inside it
    ds["edge_error_rad"].values[:] = err
    radius = np.hypot(ds.east_m.values, ds.north_m.values)
    ds["radius_cmd_m"].values[:] = radius - 0.25
    ds["radius_cmd_m"].values[t == 36.0, 2] = radius[t == 36.0, 2] + 1.5
    m = study_metrics(ds)
    assert m["phase_error_band_rad"] == pytest.approx(0.07)
    assert m["radius_error_band_m"] == pytest.approx(1.5)
    assert m["energy_used_wh"] is None and m["model"] == "kinematic"


def test_history_difference_of_a_run_with_itself_is_zero(short_run):
    h = history_difference(short_run, short_run)
    assert h == {"phase_error_gap_max_rad": 0.0, "phase_error_gap_rms_rad": 0.0}


@pytest.mark.slow
def test_compare_command_writes_compare_json_overlays_and_report(tmp_path):
    out = tmp_path / "cmp"
    assert main(["compare", str(CONFIGS / "imav2017.yaml"), "--out", str(out), "--set", "duration_s=60",
                 "--roll-tau", "0.175", "--quiet"]) == 0
    r = json.loads((out / "compare.json").read_text())
    assert r["roll_tau_s"] == 0.175 and r["kinematic"]["model"] == "kinematic" and r["jsbsim"]["model"] == "jsbsim"
    for key, d in r["difference"].items():  # the differences are 6-DOF minus kinematic
        if d is not None:
            assert d == pytest.approx(r["jsbsim"][key] - r["kinematic"][key])
    assert r["difference"]["energy_used_wh"] is None and r["jsbsim"]["energy_used_wh"] > 0
    # the two runs are kept in full, and the kinematic one flew the roll lag it was given
    for model in ("kinematic", "jsbsim"):
        assert (out / model / "timeseries.nc").is_file() and (out / model / "summary.json").is_file()
    assert "roll_tau_s: 0.175" in (out / "kinematic" / "config.yaml").read_text()
    report = (out / "report.md").read_text()
    images = [line[line.index("(") + 1:-1] for line in report.splitlines() if line.startswith("![")]
    assert {Path(p).name for p in images} == {"compare_trajectories.png", "compare_phase_errors.png",
                                              "compare_radius.png", "compare_bank.png"}
    # each overlay at its figsize (experiments/apps/compare.py) x 110 dpi, with both models' lines on it
    # (kinematic tab:blue, 6-DOF tab:orange), the area (tab:red) and the circle (black) on the map
    sizes = {"compare_trajectories.png": (6.6, 6.6)}
    for p in images:
        extra = ["tab:red", "k"] if Path(p).name == "compare_trajectories.png" else []
        assert_png_figure(out / p, sizes.get(Path(p).name, (8.5, 4)), ["tab:blue", "tab:orange"] + extra)


def test_compare_rejects_a_bad_roll_lag(tmp_path, capsys):
    assert main(["compare", str(CONFIGS / "imav2017.yaml"), "--out", str(tmp_path), "--roll-tau", "-1"]) == 2
    err = capsys.readouterr().err
    assert "--roll-tau" in err and len(err.strip().splitlines()) == 1


def test_compare_rejects_a_misspelt_auto(tmp_path, capsys):
    assert main(["compare", str(CONFIGS / "imav2017.yaml"), "--out", str(tmp_path / "o"), "--roll-tau", "autoo"]) == 2
    err = capsys.readouterr().err
    assert "--roll-tau: expected auto, match, config or seconds" in err and len(err.strip().splitlines()) == 1
    assert not (tmp_path / "o").exists()


@pytest.mark.slow
def test_compare_and_sweep_fly_one_kinematic_baseline(tmp_path):
    """compare's default roll lag is a sweep's: the same number in compare.json, in the kinematic run's
    config.yaml and summary.json, and in the config of a sweep's kinematic run of the same scenario."""
    import yaml

    from experiments.apps.sweep import load_sweep

    out = tmp_path / "cmp"
    assert main(["compare", str(CONFIGS / "imav2017.yaml"), "--out", str(out), "--set", "duration_s=30", "--quiet"]) == 0
    r = json.loads((out / "compare.json").read_text())
    sweep = tmp_path / "sweep.yaml"
    sweep.write_text(yaml.safe_dump({"base": str(CONFIGS / "imav2017.yaml"), "parameters": {"model": ["kinematic"]}}))
    swept = yaml.safe_load(load_sweep(sweep).runs[0].config_yaml)["kinematic"]["roll_tau_s"]
    assert r["roll_tau_s"] == swept and 0.1 < swept < 0.2 and r["roll_tau_source"].startswith("auto")
    assert yaml.safe_load((out / "kinematic" / "config.yaml").read_text())["kinematic"]["roll_tau_s"] == swept
    assert json.loads((out / "kinematic" / "summary.json").read_text())["kinematic_roll_tau_s"] == swept
    assert json.loads((out / "jsbsim" / "summary.json").read_text())["kinematic_roll_tau_s"] is None


def test_run_with_auto_flies_and_records_the_fitted_lag(tmp_path):
    """`dcfsim run` resolves auto before the run: the run is the run of the fitted number given by hand, bit for
    bit, and its config.yaml and summary.json say which lag flew; a shipped config keeps its own (0)."""
    import yaml

    from experiments.apps.compare import auto_roll_tau
    from experiments.analysis.outputs import read_dataset

    tau = auto_roll_tau(load_config(CONFIGS / "imav2017.yaml"))
    base = ["run", str(CONFIGS / "imav2017.yaml"), "--set", "duration_s=25", "--quiet", "--no-plots"]
    assert main([*base, "--out", str(tmp_path / "auto"), "--set", "kinematic.roll_tau_s=auto"]) == 0
    assert main([*base, "--out", str(tmp_path / "given"), "--set", f"kinematic.roll_tau_s={tau!r}"]) == 0
    assert main([*base, "--out", str(tmp_path / "shipped")]) == 0
    a, g = (read_dataset(tmp_path / d / "timeseries.nc") for d in ("auto", "given"))
    for name in a.data_vars:
        np.testing.assert_array_equal(a[name].values, g[name].values, err_msg=name)
    assert yaml.safe_load((tmp_path / "auto" / "config.yaml").read_text())["kinematic"]["roll_tau_s"] == tau
    summaries = {d: json.loads((tmp_path / d / "summary.json").read_text()) for d in ("auto", "shipped")}
    assert summaries["auto"]["kinematic_roll_tau_s"] == tau and summaries["shipped"]["kinematic_roll_tau_s"] == 0.0
    # the two time names say what they measure, in the summary itself
    d = summaries["auto"]["descriptions"]
    assert "time to converge" in d["convergence_time_s"] and "not a time to converge" in d["time_synchronised_s"]


# --- the design card's tolerances in wind ---------------------------------------------------------
#
# Without wind (tests/test_autopilot.py) the 6-DOF wing must converge within 25 % of the kinematic
# baseline at the 0.05 rad tolerance and follow its phase-error history within 0.1 rad max, 0.03 rad RMS.
# In a steady wind those checks are loosened where the physics, not the model, makes them fragile;
# measured here on the previous release's Zagi-based wing (imav2017, 150 s, wind from the west, seed 2017,
# roll lag fitted in still air: 0.176 s):
#
#                                    3 m/s: kin / 6-DOF     5 m/s: kin / 6-DOF   (TECS; classic loops in brackets)
#   steady phase-error band (rad)        0.046 / 0.047 (0.059)   0.082 / 0.078 (0.094)
#   convergence to 0.05 rad (s)          56.5 / 49.9 (129.8)     never / never
#   convergence to 0.10 rad (s)          32.0 / 30.4 (30.5)      21.6 / 20.9 (19.1)
#   steady radius-error band (m)         2.28 / 2.35 (2.27)      3.56 / 3.45 (3.75)
#   gap after engage, max / RMS (rad)    0.46 / 0.094 (0.098)    0.061 / 0.014 (0.015)
#   gap in the steady state (rad)        0.010 / 0.003 (0.008)   0.018 / 0.007 (0.008)
#
# and on this release's derived wing (kd 0.6, the sender-rate prediction, roll lag 0.127 s), TECS, seed 2017:
#   3 m/s: to 0.1 rad 21.6 / 21.8 s, bands 0.034 / 0.034 rad and 2.03 / 2.17 m, history RMS 0.012,
#          steady gap 0.013 / RMS 0.006;
#   5 m/s: to 0.1 rad 22.0 / 14.7 s (seeds 1-3: ratios 0.89-0.92), bands 0.032 / 0.028 rad and
#          3.45 / 3.40 m, history RMS 0.039, steady gap 0.012 / RMS 0.004.
#
# - Convergence is judged at 0.1 rad, twice the nominal tolerance: in wind the ground speed, and so the
#   phase rate, changes around the circle, and the consensus leaves a steady oscillation of 0.05-0.09
#   rad that straddles 0.05; the 0.05 rad time then measures when that oscillation happens to dip under
#   the line (56 s against 50-130 s for nearly identical histories), not how fast the formation converges.
#   The median ratio 6-DOF / kinematic over the four draws, re-measured on this release: wind_3 1.009 /
#   1.009 / 0.976 / 1.000 (median 1.005), wind_5 0.668 / 0.919 / 0.893 / 0.892 (median 0.893: the 6-DOF
#   comes down faster in 5 m/s, a bias, not scatter). Held within 15 % of 1 (was 25 %): the largest
#   median offset, 0.107, plus three times the scatter of a median of four draws (robust std of one draw
#   about 0.02, of the median 1.25 x 0.02 / 2 = 0.0125).
# - The whole history after engage is held to RMS 0.15 rad (no wind: 0.03): at 3 m/s edge 1-2 engages
#   near 180 degrees, where the wrap makes the first seconds of the transient sensitive, and the 6-DOF
#   transient comes down 2-3 s earlier (compare_phase_errors.png of `dcfsim compare`); the gap peaks at
#   0.46-0.49 rad during it, so the transient gets no max bound.
# - The steady state (last third of the run) is held tight: gap max 0.06 rad and RMS 0.02 rad, and both
#   bands within 0.03 rad and 0.5 m of the kinematic ones. Here the models must agree: the same
#   wind triangle, the same GVF, the same consensus.
WIND_SEEDS = (2017, 1, 2, 3)
WIND_TOLERANCES = {"conv_tol_rad": 0.1, "conv_rel": 0.15, "gap_rms_rad": 0.15, "steady_gap_max_rad": 0.06,
                   "steady_gap_rms_rad": 0.02, "band_rad": 0.03, "radius_band_m": 0.5}


def _both_models(cfg):
    from experiments.apps.compare import matched_roll_lag, model_configs

    cfgs = model_configs(cfg, matched_roll_lag(cfg))
    return simulate(cfgs["kinematic"]).dataset, simulate(cfgs["jsbsim"]).dataset


def _steady(ds):
    t = ds.time.values
    return t >= t[-1] - (t[-1] - ds.attrs["engage_s"]) / 3.0 - 1e-9


@pytest.mark.slow
@pytest.mark.parametrize("name", ["wind_3", "wind_5"])
def test_6dof_matches_the_kinematic_baseline_in_steady_wind(name):
    tol = WIND_TOLERANCES
    # The convergence time is one threshold crossing: over the draws it is held as the median ratio (seed
    # 2017 on wind_5: 20.2 s 6-DOF against 22.1 s kinematic, 0.91; seeds 1-3 0.94-0.96; wind_3 1.00-1.01,
    # re-measured for issue 38; 14.7 / 22.0 s, 0.67, when the block comment above was written)
    ratios, runs = [], []
    for seed in WIND_SEEDS:
        kin, six = _both_models(load_config(CONFIGS / f"{name}.yaml", [f"seed={seed}"]))
        runs.append((kin, six))
        engage = kin.attrs["engage_s"]
        ck = convergence_time(kin.time.values, kin.edge_error_rad.values, engage, tol["conv_tol_rad"])
        cj = convergence_time(six.time.values, six.edge_error_rad.values, engage, tol["conv_tol_rad"])
        assert ck is not None and cj is not None
        ratios.append(cj / ck)
    assert np.median(ratios) == pytest.approx(1.0, abs=tol["conv_rel"])
    kin, six = runs[0]  # the config's own seed, 2017: the history and band checks
    mk, mj = study_metrics(kin), study_metrics(six)
    assert mk["status"] == mj["status"] == "ok"
    assert history_difference(kin, six)["phase_error_gap_rms_rad"] < tol["gap_rms_rad"]
    gap = np.abs(kin.edge_error_rad.values - six.edge_error_rad.values)[_steady(kin)]
    assert gap.max() < tol["steady_gap_max_rad"]
    assert np.sqrt(np.mean(gap**2)) < tol["steady_gap_rms_rad"]
    assert mj["phase_error_band_rad"] == pytest.approx(mk["phase_error_band_rad"], abs=tol["band_rad"])
    assert mj["radius_error_band_m"] == pytest.approx(mk["radius_error_band_m"], abs=tol["radius_band_m"])
    # and the wind is felt: the radius band is wider than in still air (same seed, kinematic: 1.42 m; wind_3
    # 1.75 m, wind_5 2.93 m). The phase band no longer is: each node advances a neighbour's phase at the rate
    # that neighbour sent (formation.phase_rate: sender), which takes out most of what the wind did to it
    # (0.025 rad in still air, 0.032 and 0.025 rad at 3 and 5 m/s; 0.036 and 0.039 with the still-air rate)
    still = study_metrics(simulate(load_config(CONFIGS / "wind_0.yaml")).dataset)
    assert mk["radius_error_band_m"] > 1.15 * still["radius_error_band_m"]


# Light Dryden turbulence from JSBSim's own filters (3 m/s steady wind, W20 = 7.7 m/s, source: jsbsim,
# correlation: independent) is no longer a match: the kinematic model
# flies the steady wind only, and every JSBSim wing draws its own gusts, so aircraft 30-60 m apart feel
# uncorrelated turbulence although the Dryden length scale at 50 m is ~190 m (a pessimistic case for a
# formation). What is pinned is bounded degradation (figures below, LIGHT_TURBULENCE_MEDIAN_BOUNDS),
# no area exit. The vertical control splits
# the gusts differently: the classic loops hold altitude (0.93 m) and let the airspeed go (1.65 m/s), the
# TECS trades the two (2.17 m, 0.95 m/s). The bounds leave ~30 % over those values; moderate turbulence
# (band 3.1 rad: the formation is lost) is beyond them.
GUST_HOLD_BOUNDS = {"classic": (1.2, 2.1), "tecs": (2.8, 1.25)}  # max altitude error m, max airspeed error m/s
# Over three draws the largest excursions move with the draw more than with the airframe (this release,
# seeds 2017 / 1 / 2; altitude m, airspeed m/s): default wing TECS 2.19 / 1.24 / 1.55 and 1.66 / 0.98 /
# 0.79, classic 1.93 / 0.88 / 0.81 and 1.78 / 1.29 / 1.48; wing15_zagi TECS 1.78 / 1.28 / 2.04 and 0.86 /
# 0.78 / 1.61, classic 0.94 / 0.92 / 1.10 and 1.39 / 1.15 / 1.23. One draw (the bounds were set on seed
# 2017 of the Zagi-based wing) fails either wing at one seed or another; the median of three is held.
GUST_SEEDS = (2017, 1, 2)
# The formation's degradation, re-measured on this release over the same three draws x both verticals
# (6 runs): phase band 0.48 / 0.44 / 0.25 rad (TECS), 0.49 / 0.42 / 0.34 (classic), mean 0.40, std 0.095;
# radius band 5.34 / 3.67 / 5.67 m and 5.23 / 4.99 / 5.71 m, mean 5.10, std 0.75; steady RMS 0.22 / 0.15 /
# 0.13 and 0.22 / 0.13 / 0.15 rad, mean 0.164, std 0.036. The per-draw bounds (band 0.6 rad, radius band
# 8 m, RMS 0.27 rad) sit near mean + 2-4 std of one draw and are kept. The median of three draws scatters
# less: std about 1.25 std / sqrt(3) (0.069 rad, 0.54 m, 0.026 rad); it is held within mean +-3 of those,
# on both sides (the gusts must be felt, too). For the phase band the upper side (0.61) adds nothing to
# the per-draw 0.6: the draws' spread supports no tighter bound there; its lower side is new.
LIGHT_TURBULENCE_MEDIAN_BOUNDS = {"phase_band_rad": (0.40 - 3 * 0.069, 0.40 + 3 * 0.069),
                                  "radius_band_m": (5.10 - 3 * 0.54, 5.10 + 3 * 0.54),
                                  "steady_rms_rad": (0.164 - 3 * 0.026, 0.164 + 3 * 0.026)}


@pytest.mark.slow
@pytest.mark.parametrize("vertical", ["tecs", "classic"])
def test_6dof_in_light_turbulence_degrades_boundedly(vertical):
    from experiments.analysis.metrics import summarize

    alts, speeds, bands, radius_bands, rms = [], [], [], [], []
    for seed in GUST_SEEDS:
        cfg = load_config(CONFIGS / "turbulence_light.yaml", [f"autopilot.vertical={vertical}", "wind.turbulence.source=jsbsim",
                                                              "wind.turbulence.correlation=independent", f"seed={seed}"])
        kin, six = _both_models(cfg)
        mj = study_metrics(six)
        sj = summarize(six, cfg.formation.max_radius_change_m, cfg.formation.gain_m_per_rad)
        assert mj["status"] == "ok" and not mj["left_area"]
        steady_rms = float(np.sqrt(np.mean(six.edge_error_rad.values[_steady(six)] ** 2)))
        assert steady_rms < 0.27
        assert mj["phase_error_band_rad"] < 0.6 and mj["radius_error_band_m"] < 8.0
        bands.append(mj["phase_error_band_rad"])
        radius_bands.append(mj["radius_error_band_m"])
        rms.append(steady_rms)
        # the gusts are what differs: the same scenario without them is the steady-wind match above
        assert steady_rms > 4 * float(np.sqrt(np.mean(kin.edge_error_rad.values[_steady(kin)] ** 2)))
        alts.append(sj["max_altitude_error_m"])
        speeds.append(sj["max_airspeed_error_mps"])
    alt_bound, speed_bound = GUST_HOLD_BOUNDS[vertical]
    assert np.median(alts) < alt_bound and np.median(speeds) < speed_bound
    # the median of the three draws, both sides (LIGHT_TURBULENCE_MEDIAN_BOUNDS: from the measured spread)
    for name, values in (("phase_band_rad", bands), ("radius_band_m", radius_bands), ("steady_rms_rad", rms)):
        lo, hi = LIGHT_TURBULENCE_MEDIAN_BOUNDS[name]
        assert lo < np.median(values) < hi, (name, values)


def test_history_gap_is_taken_on_the_circle_not_across_the_wrap():
    """Regression: edge errors either side of +-pi (3.1 and -3.1 rad) are 0.083 rad apart, not 6.2."""
    import xarray as xr

    from experiments.analysis.study import history_difference

    def ds(values):
        return xr.Dataset({"edge_error_rad": (("time", "edge"), np.array(values, dtype=float))},
                          coords={"time": [0.0, 1.0, 2.0]}, attrs={"engage_s": 0.0})

    h = history_difference(ds([[3.1], [0.2], [-0.1]]), ds([[-3.1], [0.15], [-0.1]]))
    assert h["phase_error_gap_max_rad"] == pytest.approx(2 * math.pi - 6.2, abs=1e-12)
    assert h["phase_error_gap_rms_rad"] == pytest.approx(math.sqrt(((2 * math.pi - 6.2) ** 2 + 0.05**2) / 3), abs=1e-12)

"""The shared turbulence field against theory: MIL-F-8785C scales, one-point Dryden spectra along a
straight flight, two-point correlation functions, the three correlations, determinism, and both
models flying the air they are given."""

import math

import numpy as np
import pytest
import yaml
from scipy.signal import welch

from experiments.simulation.config import ConfigError, load_config, parse_config
from fdm.turbulence import (
    FleetAir,
    TurbulenceField,
    correlation_lateral,
    correlation_longitudinal,
    dryden_energy_spectrum,
    dryden_psd_lateral,
    dryden_psd_longitudinal,
    milspec_low_altitude,
)

from .conftest import CONFIGS

SCALES = milspec_low_altitude(7.7, 50.0)  # light, at the study's mean altitude
WIND = (3.0, 0.0)  # from the west, as in the study


def _field(seed, scales=SCALES, wind=WIND):
    return TurbulenceField(scales, wind, np.random.default_rng(seed))


def test_milspec_scales_are_jsbsims_at_50_m():
    # FGWinds, h = 164 ft: 0.177 + 0.000823 h = 0.312; sigma_u = 0.77 / 0.312^0.4, L_u = 164 ft / 0.312^1.2
    s = SCALES
    assert s.sigma_w_mps == pytest.approx(0.77)
    assert s.sigma_u_mps == pytest.approx(1.2269, rel=1e-4)
    assert s.length_w_m == pytest.approx(50.0)
    assert s.length_u_m == pytest.approx(202.29, rel=1e-4)
    # clipped at 10 ft like JSBSim, and only the low-altitude model
    low, clip = milspec_low_altitude(7.7, 1.0), milspec_low_altitude(7.7, 3.048)
    assert (low.sigma_u_mps, low.length_u_m, low.length_w_m) == (clip.sigma_u_mps, clip.length_u_m, clip.length_w_m)
    with pytest.raises(ValueError):
        milspec_low_altitude(7.7, 400.0)


def test_energy_spectrum_holds_three_halves_sigma_squared():
    from scipy.integrate import quad

    total = quad(lambda k: float(dryden_energy_spectrum(k, 1.3, 80.0)), 0, np.inf, limit=400)[0]
    assert total == pytest.approx(1.5 * 1.3**2, rel=1e-6)


def _straight_flight(seed, heading_rad, airspeed=11.0, duration_s=900.0, rate_hz=20.0):
    """Gusts along a straight, level flight at `airspeed` through the moving air: the aircraft's ground
    velocity is its air velocity plus the mean wind, and it samples the field there (Taylor)."""
    f = _field(seed)
    t = np.arange(int(duration_s * rate_hz)) / rate_hz
    d = np.array([math.cos(heading_rad), math.sin(heading_rad)])
    east = 500.0 * seed + (airspeed * d[0] + WIND[0]) * t
    north = -300.0 * seed + (airspeed * d[1] + WIND[1]) * t
    g = f.gust(t, east, north, np.full(t.size, 50.0))  # one time per sample: gust() shifts by W t
    along = g[0] * d[0] + g[1] * d[1]
    across = -g[0] * d[1] + g[1] * d[0]
    return t, along, across, g[2]


FLIGHT_SEEDS = range(1, 9)


@pytest.fixture(scope="module")
def straight_flights():
    """Eight draws, each flown twice along the same line: 40 min at 5 Hz (the bands below 0.5 Hz and
    sigma; aliasing adds about 1 % at 0.5 Hz) and 5 min at 20 Hz (the bands above)."""
    heading = math.radians(35.0)
    return {"slow": [_straight_flight(s, heading, duration_s=2400.0, rate_hz=5.0) for s in FLIGHT_SEEDS],
            "fast": [_straight_flight(s, heading, duration_s=300.0, rate_hz=20.0) for s in FLIGHT_SEEDS]}


def test_one_point_sigma_along_a_straight_flight(straight_flights):
    s = SCALES
    var = np.mean([[a.var(), c.var(), w.var()] for _, a, c, w in straight_flights["slow"]], axis=0)
    sigma = np.sqrt(var)
    assert sigma[0] == pytest.approx(s.sigma_u_mps, rel=0.10)
    assert sigma[1] == pytest.approx(s.sigma_u_mps, rel=0.10)
    assert sigma[2] == pytest.approx(s.sigma_w_mps, rel=0.10)


def test_one_point_spectra_match_dryden_in_the_band(straight_flights):
    """Welch PSDs over the eight flights, averaged in eight log bands over 0.05-2 Hz, against
    MIL-F-8785C's Dryden u, v and w spectra at the airspeed (the field moves with the wind)."""
    s, v = SCALES, 11.0
    edges = np.geomspace(0.05, 2.0, 9)
    for flights, rate, nperseg, bands in ((straight_flights["slow"], 5.0, 1024, range(5)),
                                          (straight_flights["fast"], 20.0, 1024, range(5, 8))):
        f, psd = welch(np.array([np.vstack([a, c, w]) for _, a, c, w in flights]), fs=rate, nperseg=nperseg, axis=2)
        psd = psd.mean(axis=0)
        theory = np.vstack([dryden_psd_longitudinal(f, s.sigma_u_mps, s.length_u_m, v),
                            dryden_psd_lateral(f, s.sigma_u_mps, s.length_u_m, v),
                            dryden_psd_lateral(f, s.sigma_w_mps, s.length_w_m, v)])
        for b in bands:
            band = (f >= edges[b]) & (f < edges[b + 1])
            ratio = psd[:, band].mean(axis=1) / theory[:, band].mean(axis=1)
            assert np.all(np.abs(ratio - 1.0) < 0.15), (edges[b], edges[b + 1], ratio)


SEPARATIONS_M = (10.0, 30.0, 60.0, 100.0, 200.0, 400.0)


@pytest.fixture(scope="module")
def two_point():
    """Correlation coefficients of the gust components (east, north, up) between points a separation
    apart, pooled over six draws of 500 random pairs each: {(direction, r): rho}."""
    cases = [("east", r) for r in SEPARATIONS_M] + [("up", r) for r in SEPARATIONS_M[:3]]
    cases.append(("far", 5.0 * SCALES.length_u_m))
    unit = {"east": (1.0, 0.0, 0.0), "up": (0.0, 0.0, 1.0), "far": (0.6, 0.8, 0.0)}
    num = {c: np.zeros(3) for c in cases}
    den = {c: np.zeros(3) for c in cases}
    for seed in range(6):
        f = _field(seed)
        p = np.random.default_rng(1000 + seed).uniform(-5e4, 5e4, (3, 500))
        p[2] = 50.0
        g0 = f.gust(0.0, *p)
        for c in cases:
            g1 = f.gust(0.0, *(p + c[1] * np.asarray(unit[c[0]])[:, None]))
            num[c] += np.sum(g0 * g1, axis=1)
            den[c] += np.sqrt(np.sum(g0 * g0, axis=1) * np.sum(g1 * g1, axis=1))
    return {c: num[c] / den[c] for c in cases}


@pytest.mark.parametrize("r_m", SEPARATIONS_M)
def test_two_point_correlation_against_separation(two_point, r_m):
    """Separation along east: the east component is longitudinal, f(r) = exp(-r / L_u); north and up
    are lateral, g(r) = (1 - r / 2L) exp(-r / L), with L_u and L_w. Then along the vertical."""
    s = SCALES
    rho = two_point[("east", r_m)]
    expected = [correlation_longitudinal(r_m, s.length_u_m), correlation_lateral(r_m, s.length_u_m),
                correlation_lateral(r_m, s.length_w_m)]
    assert np.all(np.abs(rho - expected) < 0.1), (rho, expected)
    if ("up", r_m) in two_point:  # vertically: up is longitudinal (L_w), the horizontal ones lateral (L_u)
        rho = two_point[("up", r_m)]
        expected = [correlation_lateral(r_m, s.length_u_m), correlation_lateral(r_m, s.length_u_m),
                    correlation_longitudinal(r_m, s.length_w_m)]
        assert np.all(np.abs(rho - expected) < 0.1), (rho, expected)


def test_correlation_is_near_zero_past_a_few_length_scales(two_point):
    assert np.all(np.abs(two_point[("far", 5.0 * SCALES.length_u_m)]) < 0.1)


def _air(correlation, seed=3, n=4):
    return FleetAir(SCALES, WIND, correlation, n, np.random.SeedSequence(seed, spawn_key=(11,)))


def test_the_three_correlations_at_zero_and_large_separation():
    east = np.array([0.0, 0.0, 1000.0, 2000.0])  # two aircraft at one point, two far away
    north = np.zeros(4)
    up = np.full(4, 50.0)
    times = np.arange(0.0, 60.0, 0.5)
    series = {c: np.array([_air(c).gust(t, east, north, up) for t in times]) for c in
              ("spatial", "identical", "independent")}
    sp, idn, ind = series["spatial"], series["identical"], series["independent"]
    # identical: every aircraft the same gust, wherever it is; spatial: the same at the same point
    assert np.array_equal(idn[:, :, 0], idn[:, :, 3]) and np.array_equal(sp[:, :, 0], sp[:, :, 1])
    # identical is the spatial field at the first aircraft
    assert np.allclose(idn[:, :, 2], sp[:, :, 0], rtol=0, atol=1e-12)  # one point or four: BLAS rounding
    # independent: every aircraft its own draw, uncorrelated even at one point (pooled over 2000 points)
    ind_air = _air("independent")
    p = np.random.default_rng(5).uniform(-5e4, 5e4, (3, 2000))
    g0, g1 = (f.gust(0.0, *p) for f in ind_air.fields[:2])
    rho = np.sum(g0 * g1, axis=1) / np.sqrt(np.sum(g0 * g0, axis=1) * np.sum(g1 * g1, axis=1))
    assert np.all(np.abs(rho) < 0.1), rho
    assert not np.array_equal(ind[:, :, 0], ind[:, :, 1])


FLEET_SEPARATIONS_M = (10.0, 30.0, 60.0, 5.0 * SCALES.length_u_m)


def _fleet_pair_correlation(correlation, separations=FLEET_SEPARATIONS_M, pairs=500, draws=6):
    """Correlation coefficient of each gust component (east, north, up) between aircraft of one FleetAir
    `r` apart along east, pooled over `draws` fleets of `pairs` random reference aircraft each (spread
    over 100 km, so the pairs are effectively independent): {r: rho (3,)}."""
    num = {r: np.zeros(3) for r in separations}
    den = {r: np.zeros(3) for r in separations}
    m = len(separations) + 1
    for seed in range(draws):
        p = np.random.default_rng(2000 + seed).uniform(-5e4, 5e4, (3, pairs))
        p[2] = 50.0
        pos = np.concatenate([p] + [p + np.array([[r], [0.0], [0.0]]) for r in separations], axis=1)
        g = _air(correlation, seed, n=m * pairs).gust(3.0, *pos)
        g0 = g[:, :pairs]
        for k, r in enumerate(separations, start=1):
            g1 = g[:, k * pairs:(k + 1) * pairs]
            num[r] += np.sum(g0 * g1, axis=1)
            den[r] += np.sqrt(np.sum(g0 * g0, axis=1) * np.sum(g1 * g1, axis=1))
    return {r: num[r] / den[r] for r in separations}


def test_spatial_fleet_air_decorrelates_with_separation_as_dryden_says():
    """FleetAir(spatial), not the bare field: each aircraft must meet the gust at its own position, so the
    gust correlation between two aircraft falls with their separation along the Dryden functions (east
    component longitudinal, f = exp(-r / L_u); north and up lateral, g with L_u and L_w), reaches ~0 far
    beyond L_u, and stays below the identical bound (1.0 at every separation) at any r > 0.

    Bound 0.08 on |rho - theory|: the per-draw spread of rho over these six draws was measured at up to
    0.049 (up component at 5 L_u), so 0.02 for the pooled six; 0.08 is four of those. The draws are fixed
    (seeded), so the test is deterministic; it is the bound a correct field passes by a margin, not a fit.
    """
    s = SCALES
    spatial = _fleet_pair_correlation("spatial")
    identical = _fleet_pair_correlation("identical", separations=FLEET_SEPARATIONS_M[:1] + FLEET_SEPARATIONS_M[-1:],
                                        draws=1)
    for r, rho in spatial.items():
        theory = np.array([correlation_longitudinal(r, s.length_u_m), correlation_lateral(r, s.length_u_m),
                           correlation_lateral(r, s.length_w_m)])
        assert np.all(np.abs(rho - theory) < 0.08), (r, rho, theory)
        assert np.all(rho < 1.0 - 0.02), (r, rho)  # strictly less correlated than one gust for all
    assert np.all(np.abs(spatial[FLEET_SEPARATIONS_M[-1]]) < 0.1)  # far beyond L_u: uncorrelated
    rows = np.array([spatial[r] for r in FLEET_SEPARATIONS_M])
    assert np.all(np.diff(rows, axis=0) < 0.0), rows  # falls with separation, each component
    for r, rho in identical.items():  # the identical bound: one gust, correlation 1 at any separation
        assert np.allclose(rho, 1.0, rtol=0, atol=1e-12), (r, rho)


def test_same_seed_same_field_different_seed_another():
    p = np.random.default_rng(0).uniform(-500, 500, (3, 50))
    a, b, c = (_air("spatial", seed, n=50).gust(12.5, *p) for seed in (3, 3, 4))
    assert np.array_equal(a, b) and not np.allclose(a, c)


def _run_air_in_a_worker(seed):
    p = np.random.default_rng(0).uniform(-500, 500, (3, 20))
    return _air("spatial", seed, n=20).gust(7.0, *p)


def test_same_field_whatever_the_worker_count():
    from concurrent.futures import ProcessPoolExecutor

    serial = [_run_air_in_a_worker(s) for s in (1, 2, 3)]
    with ProcessPoolExecutor(2) as pool:
        parallel = list(pool.map(_run_air_in_a_worker, (1, 2, 3)))
    assert all(np.array_equal(a, b) for a, b in zip(serial, parallel))


def test_turbulence_sweep_is_bit_identical_on_one_and_two_workers(tmp_path):
    from experiments.analysis.outputs import read_dataset
    from experiments.apps.sweep import load_sweep, run_sweep

    path = tmp_path / "sweep.yaml"
    path.write_text(yaml.safe_dump({"base": str(CONFIGS / "turbulence_light.yaml"), "parameters": {
        "duration_s": [10.0], "formation.engage_s": [5.0], "seed": [1, 2]}}))
    sw = load_sweep(path)
    runs = []
    for workers in (1, 2):
        out = tmp_path / f"w{workers}"
        run_sweep(sw, out, workers=workers, plots=False)
        runs.append([read_dataset(out / "runs" / r.run_id / "timeseries.nc") for r in sw.runs])
    for a, b in zip(*runs):
        for v in ("wind_e_mps", "wind_n_mps", "wind_u_mps", "airspeed_mps", "east_m"):
            assert np.array_equal(a[v].values, b[v].values)
    assert not np.array_equal(runs[0][0].wind_u_mps.values, runs[0][1].wind_u_mps.values)


# ---------------------------------------------------------------------------- config
def _cfg_dict(**turbulence):
    d = yaml.safe_load((CONFIGS / "turbulence_light.yaml").read_text())
    d["wind"]["turbulence"].update(turbulence)
    return d


@pytest.mark.parametrize("change, field", [
    ({"shared": True}, "wind.turbulence.shared: replaced by correlation"),
    ({"correlation": "spatial", "source": "jsbsim"}, "wind.turbulence.correlation: spatial needs source field"),
    ({"correlation": "partial"}, "wind.turbulence.correlation"),
    ({"height_m": 500.0}, "wind.turbulence.height_m"),
])
def test_bad_turbulence_config_names_the_field(change, field):
    with pytest.raises(ConfigError) as err:
        parse_config(_cfg_dict(**change))
    assert str(err.value).startswith(field) and "\n" not in str(err.value)


def test_default_correlation_is_spatial_from_the_field():
    t = load_config(CONFIGS / "turbulence_light.yaml").wind.turbulence
    assert (t.correlation, t.source) == ("spatial", "field")


# ---------------------------------------------------------------------------- the models fly it
class _StepGust:
    """Stands in for FleetAir: still air until t0, then a uniform gust (east, north) for good."""

    def __init__(self, t0, east, north):
        self.t0, self.g = t0, (east, north)

    def gust(self, t, e, n, u):
        on = t >= self.t0 - 1e-9
        return np.array([[self.g[0] * on] * len(e), [self.g[1] * on] * len(e), [0.0] * len(e)])


def test_kinematic_airspeed_takes_a_wind_step_and_recovers():
    """A 1 m/s tailwind step along the heading: the air-relative speed drops by 1 m/s at once (the
    aircraft's inertia) and recovers as exp(-t / airspeed_tau_s); the ground speed jumps by 0 at once
    and ends 1 m/s up; the logged wind is the steady wind plus the step."""
    from experiments.simulation.vehicles import KinematicVehicles

    d = yaml.safe_load((CONFIGS / "imav2017.yaml").read_text())
    d["aircraft"] = [{"id": 1, "east_m": 0.0, "north_m": 0.0, "alt_m": 50.0, "course_deg": 90.0, "airspeed_mps": 11.0}]
    d["aircraft"] += [{"id": i, "east_m": 0.0, "north_m": 100.0 * i, "alt_m": 50.0, "course_deg": 90.0,
                       "airspeed_mps": 11.0} for i in (2, 3)]
    d["wind"] = {"speed_mps": 0.0, "turbulence": {"windspeed_20ft_mps": 0.0}}  # the stub below brings the gust
    cfg = parse_config(d)
    v = KinematicVehicles(cfg)
    v.air = _StepGust(1.0, 1.0, 0.0)  # heading east: a tailwind
    dt, tau = cfg.step_s, cfg.kinematic.airspeed_tau_s
    rows = []
    for k in range(int(6.0 / dt)):
        v.step(np.zeros(3), None, None)
        st = v.state()
        rows.append(((k + 1) * dt, st.airspeed_mps[0], st.groundspeed_mps[0], v.extras()["wind_e_mps"][0]))
    t, va, vg, we = np.array(rows).T
    after = t >= 1.0 - 1e-9
    assert np.allclose(va[~after], 11.0) and np.allclose(vg[~after], 11.0)
    expected = 11.0 - np.exp(-(t[after] - 1.0) / tau)
    assert np.allclose(va[after], expected, atol=1e-12)
    assert vg[after][0] == pytest.approx(11.0) and vg[-1] == pytest.approx(12.0, abs=0.02)
    assert np.all(we[after] == 1.0) and np.all(we[~after] == 0.0)


def test_kinematic_wind_is_the_field_at_each_aircraft():
    from experiments.simulation.vehicles import KinematicVehicles, build_air

    cfg = load_config(CONFIGS / "turbulence_light.yaml")
    v = KinematicVehicles(cfg)
    air = build_air(cfg)
    for _ in range(100):
        v.step(np.full(3, 0.3), None, None)
    st, x = v.state(), v.extras()
    g = air.gust(100 * cfg.step_s, st.east_m, st.north_m, st.up_m)
    we, wn = cfg.wind.en_mps
    assert np.array_equal(x["wind_e_mps"], we + g[0]) and np.array_equal(x["wind_n_mps"], wn + g[1])
    assert np.array_equal(x["wind_u_mps"], g[2])
    # the ground velocity is the air velocity plus that wind
    assert np.allclose(st.vel_e_mps, st.airspeed_mps * st.heading_e + x["wind_e_mps"], atol=1e-12)


@pytest.mark.slow
@pytest.mark.parametrize("correlation", ["spatial", "identical"])
def test_jsbsim_flies_the_field_with_its_own_turbulence_off(correlation):
    from experiments.simulation.vehicles import SixDofVehicles, build_air

    # model=jsbsim: the tick (cfg.step_s) is the control period the vehicle steps at (the config says kinematic)
    cfg = load_config(CONFIGS / "turbulence_light.yaml", [f"wind.turbulence.correlation={correlation}", "model=jsbsim"])
    v = SixDofVehicles(cfg)
    air = build_air(cfg)
    assert all(w._get("atmosphere/turb-type") == 0 for w in v.wings)
    for _ in range(30):
        st = v.state()
        e, n, u = st.east_m.copy(), st.north_m.copy(), st.up_m.copy()
        k = v._tick
        v.step(np.zeros(3), np.array([40.0, 50.0, 60.0]), np.full(3, 11.0))
    g = air.gust(k * cfg.step_s, e, n, u)  # set at the start of the last tick
    we, wn = cfg.wind.en_mps
    got = np.array([w.wind_enu() for w in v.wings]).T
    assert np.allclose(got, np.array([we, wn, 0.0])[:, None] + g, atol=1e-9)
    if correlation == "identical":
        assert np.allclose(got, got[:, :1], atol=1e-12)


@pytest.mark.slow
def test_both_models_feel_the_gusts_alike_in_light_turbulence():
    """Acceptance: the kinematic run's airspeed and ground speed vary as the 6-DOF run's do
    (turbulence_light.yaml after engage; measured std 0.28-0.35 against 0.27-0.33 m/s airspeed,
    1.12-1.14 against 1.18-1.24 m/s ground speed, 0.64-0.78 against 0.65-0.78 m/s vertical wind; in the
    steady wind alone the kinematic airspeed is constant), and both log the wind they flew alike."""
    from experiments.simulation.runner import simulate

    cfg = load_config(CONFIGS / "turbulence_light.yaml")
    kin = simulate(cfg).dataset
    six = simulate(cfg.model_copy(update={"model": "jsbsim"})).dataset
    after = kin.time.values >= cfg.formation.engage_s
    sd = {name: [ds[v].values[after].std(axis=0) for v in ("airspeed_mps", "groundspeed_mps", "wind_u_mps")]
          for name, ds in (("kin", kin), ("six", six))}
    for i in range(3):
        assert 0.15 < sd["kin"][0][i] and 0.15 < sd["six"][0][i]
        assert sd["kin"][0][i] == pytest.approx(sd["six"][0][i], rel=0.4)
        assert sd["kin"][1][i] == pytest.approx(sd["six"][1][i], rel=0.25)
        assert sd["kin"][2][i] == pytest.approx(sd["six"][2][i], rel=0.25)


@pytest.mark.parametrize("severity,knots", [("light", 15.0), ("moderate", 30.0), ("severe", 45.0)])
def test_severity_sets_w20_per_milspec_unless_given(severity, knots):
    """MIL-F-8785C's low-altitude model: W20 of 15 / 30 / 45 kt for light / moderate / severe, and sigma_w =
    0.1 W20 in the field both models fly. (Regression: every severity flew the key's old default, 5 m/s.)"""
    from experiments.simulation.config import parse_config
    from experiments.simulation.vehicles import build_air

    base = {"name": "sev", "duration_s": 10.0, "trajectory": {"type": "circle", "radius_m": 30.0},
            "aircraft": [{"id": 1, "east_m": 30.0, "north_m": 0.0, "alt_m": 50.0, "course_deg": 0.0, "airspeed_mps": 11.0}]}
    cfg = parse_config({**base, "wind": {"turbulence": {"severity": severity}}})
    w20 = knots * 1852.0 / 3600.0
    assert cfg.wind.turbulence.w20_mps == pytest.approx(w20, rel=1e-12)
    assert build_air(cfg).fields[0].scales.sigma_w_mps == pytest.approx(0.1 * w20, rel=1e-12)
    given = parse_config({**base, "wind": {"turbulence": {"severity": severity, "windspeed_20ft_mps": 3.0}}})
    assert given.wind.turbulence.w20_mps == 3.0

"""Parity of the array twin's equations of motion (fdm/array6dof: atmosphere, earth, propagate) with the
real JSBSim (the installed jsbsim package, aircraft/wing15), docs/array6dof.md.

1. the standard atmosphere and the gravity against JSBSim's own properties at many altitudes/latitudes;
2. the initial condition: after run_ic, every derived value (position, attitude, velocities, alpha,
   beta, qbar, vt, vc, ...) and, from JSBSim's own forces, the accelerations;
3. trajectories: JSBSim's wing15 flown open loop for 30 s (throttle and elevon steps, steady wind),
   JSBSim's total forces and moments, mass and inertia fed each frame into the twin's equations of
   motion, the propagated states compared every frame.

The twin's modules are imported by path through a namespace stand-in when the package's __init__ (twin
A's) cannot be imported yet, so these tests never depend on the force model.
"""

from __future__ import annotations

import importlib
import math
import pathlib
import sys
import types

import numpy as np
import pytest

jsbsim = pytest.importorskip("jsbsim")
# one worker runs the array6dof tests: on a cold numba cache (a fresh checkout) the kernels then compile
# once, not once per worker (about 40 s of CPU each)
pytestmark = pytest.mark.xdist_group("array6dof")

REPO = pathlib.Path(__file__).resolve().parents[1]
AIRCRAFT = REPO / "aircraft"
FT = 0.3048


def _modules():
    try:
        importlib.import_module("fdm.array6dof")
    except ImportError:  # the package __init__ (twin A's) is not importable yet
        import fdm
        pkg = types.ModuleType("fdm.array6dof")
        pkg.__path__ = [str(REPO / "fdm" / "array6dof")]
        sys.modules["fdm.array6dof"] = pkg
        fdm.array6dof = pkg
    return (importlib.import_module("fdm.array6dof.atmosphere"), importlib.import_module("fdm.array6dof.earth"),
            importlib.import_module("fdm.array6dof.propagate"))


ATM, EARTH, P = _modules()


def _fdm(model="wing15"):
    fdm = jsbsim.FGFDMExec(str(AIRCRAFT), None)
    fdm.set_debug_level(0)
    fdm.set_aircraft_path(".")
    fdm.set_engine_path("engine")
    fdm.set_systems_path("systems")
    assert fdm.load_model(model)
    fdm.set_dt(1.0 / 120.0)
    return fdm


def _forces(fdm):
    """What FGAircraft hands FGAccelerations (totals about the CG, body axes; airborne: no friction),
    FGMassBalance's mass and J (J[0,2] = ixz property, the JSBSim convention; wing15 has no products)."""
    f = [fdm[f"forces/fb{c}-total-lbs"] for c in "xyz"]
    m = [fdm[f"moments/{c}-total-lbsft"] for c in "lmn"]
    ixx, iyy, izz, ixz = (fdm[f"inertia/{c}-slugs_ft2"] for c in ("ixx", "iyy", "izz", "ixz"))
    j = [[ixx, 0.0, ixz], [0.0, iyy, 0.0], [ixz, 0.0, izz]]
    return f, m, fdm["inertia/mass-slugs"], j


IC_NAMES = ("ic/terrain-elevation-ft", "ic/lat-geod-rad", "ic/long-gc-rad", "ic/h-sl-ft", "ic/phi-rad",
            "ic/theta-rad", "ic/psi-true-rad", "ic/u-fps", "ic/v-fps", "ic/w-fps", "ic/p-rad_sec",
            "ic/q-rad_sec", "ic/r-rad_sec")


def _set_ic(fdm, ic):
    for k in IC_NAMES:  # the order fdm/jsbsim_wing.py uses
        if k in ic:
            fdm[k] = float(ic[k])


# Values subject to cancellation: a height is a difference of two ~2e7 ft radii (one ulp 3.7e-9 ft), the
# terrain elevation JSBSim reports is re-derived from a contact point through ECEF. Absolute tolerances.
_ABS_FT = {"position/h-sl-ft", "position/h-agl-ft", "position/geod-alt-ft", "position/terrain-elevation-asl-ft"}


def _compare(out, fdm, names, rtol=1e-12, atol=1e-12, i=0):
    """Worst relative error (rows over tolerance listed) between the twin's outputs and JSBSim's."""
    bad, worst = [], 0.0
    pm = fdm.get_property_manager()
    for k in names:
        if not pm.hasNode(k):
            continue
        a, b = float(out[k][i]), fdm[k]
        if k in _ABS_FT:
            ok = abs(a - b) < 2e-8
        elif k.endswith("psi-rad") or k.endswith("psi-gt-rad"):  # [0, 2pi): compare on the circle
            d = (a - b + math.pi) % (2 * math.pi) - math.pi
            ok = abs(d) <= rtol * 2 * math.pi + atol
        else:
            err = abs(a - b)
            worst = max(worst, err / max(abs(b), 1e-300)) if abs(b) > 1e-9 else worst
            ok = err <= rtol * abs(b) + atol
        if not ok:
            bad.append((k, a, b))
    return worst, bad


# ----------------------------------------------------------------------------------- constants, atmosphere
def test_planet_constants_are_the_projects_wgs84():
    from fdm.earth import WGS84_A_M, WGS84_F
    assert EARTH.SEMIMAJOR_FT == pytest.approx(WGS84_A_M / FT, rel=1e-12)
    assert EARTH.SEMIMINOR_FT == pytest.approx(WGS84_A_M * (1 - WGS84_F) / FT, rel=1e-10)
    fdm = _fdm()
    pm = fdm.get_property_manager()
    assert fdm["simulation/gravity-model"] == EARTH.GRAVITY_MODEL_WGS84
    assert tuple(int(fdm[k]) for k in P.INTEGRATOR_PROPERTIES) == P.DEFAULT_INTEGRATORS
    assert pm.hasNode("simulation/gravitational-torque") and fdm["simulation/gravitational-torque"] == 0


ALTS_FT = (-1500.0, 0.0, 300.0, 820.2, 3000.0, 12000.0, 36089.0, 40000.0, 70000.0, 110000.0, 160000.0,
           200000.0, 250000.0, 290000.0, 320000.0)


def test_atmosphere_and_gravity_match_jsbsim():
    fdm = _fdm()
    lats = np.radians([0.0, 43.5649, -33.0, 60.0, -75.0, 89.0])
    rows = []
    for j, h in enumerate(ALTS_FT):
        lat = lats[j % len(lats)]
        _set_ic(fdm, {"ic/terrain-elevation-ft": -3000.0, "ic/lat-geod-rad": lat, "ic/long-gc-rad": 0.3 * j - 2,
                      "ic/h-sl-ft": h, "ic/u-fps": 50.0})
        assert fdm.run_ic()
        hsl = fdm["position/h-sl-ft"]
        mine = ATM.atmosphere([hsl])
        for k in ("atmosphere/T-R", "atmosphere/P-psf", "atmosphere/rho-slugs_ft3", "atmosphere/a-fps",
                  "atmosphere/T-sl-R", "atmosphere/P-sl-psf", "atmosphere/rho-sl-slugs_ft3",
                  "atmosphere/a-sl-fps"):
            assert mine[k][0] == pytest.approx(fdm[k], rel=1e-13, abs=0), (k, h)
        ecef = np.array([[fdm[f"position/ecef-{c}-ft"] for c in "xyz"]])
        g = np.empty((1, 3))
        EARTH.gravity_arrays(ecef, 1, g)
        rows.append((np.linalg.norm(g[0]), fdm["accelerations/gravity-ft_sec2"]))
        geo = np.empty((1, 5))
        EARTH.ecef_to_geodetic_arrays(ecef, geo)
        assert geo[0, 0] == pytest.approx(fdm["position/lat-geod-rad"], abs=1e-14)
        assert geo[0, 2] == pytest.approx(fdm["position/lat-gc-rad"], abs=1e-14)
        assert geo[0, 4] == pytest.approx(hsl, abs=2e-8)
        assert geo[0, 1] == pytest.approx(fdm["position/geod-alt-ft"], abs=2e-8)
    for mine_g, jsb_g in rows:
        assert mine_g == pytest.approx(jsb_g, rel=1e-13)


# --------------------------------------------------------------------------------------------- the IC
def _random_ics(n, seed):
    rng = np.random.default_rng(seed)
    ics = []
    for k in range(n):
        h = rng.uniform(200.0, 30000.0)
        ics.append({
            "ic/terrain-elevation-ft": rng.uniform(-100.0, h - 100.0),
            "ic/lat-geod-rad": math.radians(rng.uniform(-85.0, 85.0)),
            "ic/long-gc-rad": rng.uniform(-math.pi, math.pi),
            "ic/h-sl-ft": h,
            "ic/phi-rad": rng.uniform(-1.3, 1.3), "ic/theta-rad": rng.uniform(-1.2, 1.2),
            "ic/psi-true-rad": rng.uniform(-math.pi, 2 * math.pi),
            "ic/u-fps": rng.uniform(15.0, 300.0), "ic/v-fps": rng.uniform(-20.0, 20.0),
            "ic/w-fps": rng.uniform(-20.0, 20.0),
            "ic/p-rad_sec": rng.uniform(-1, 1), "ic/q-rad_sec": rng.uniform(-1, 1),
            "ic/r-rad_sec": rng.uniform(-1, 1)})
    return ics


def _twin_run_ic(state, out, ic_batch, wind, forces):
    """FGFDMExec::RunIC on the twin: initialize, the (suspended) frame twice, the derivative history."""
    P.initialize(state, ic_batch, wind)
    for _ in range(2):
        P.propagate(state, 0.0)
        P.auxiliary(state, wind, out)
        P.accelerations(state, *forces, out=out)
    P.init_history(state)


def test_initial_condition_matches_jsbsim():
    ics = _random_ics(8, seed=39)
    ics.append({"ic/terrain-elevation-ft": 150 / FT, "ic/lat-geod-rad": math.radians(43.5649),
                "ic/long-gc-rad": math.radians(1.4816), "ic/h-sl-ft": 250 / FT, "ic/phi-rad": 0.1,
                "ic/theta-rad": 0.05, "ic/psi-true-rad": -1.0, "ic/u-fps": 36.0, "ic/v-fps": 1.0,
                "ic/w-fps": 2.0, "ic/p-rad_sec": 0.1, "ic/q-rad_sec": -0.05, "ic/r-rad_sec": 0.2})
    n = len(ics)
    fdm = _fdm()
    snaps, forces = [], ([], [], [], [])
    pm = fdm.get_property_manager()
    for ic in ics:
        _set_ic(fdm, ic)
        assert fdm.run_ic()
        snaps.append({k: fdm[k] for k in P.OUT_NAMES if pm.hasNode(k)})
        for acc, v in zip(forces, _forces(fdm)):
            acc.append(v)
    batch = {k: np.array([ic[k] for ic in ics]) for k in IC_NAMES}
    state, out = P.new_state(n), P.new_out(n)
    wind = np.zeros((n, 3))
    _twin_run_ic(state, out, batch, wind, tuple(np.array(a) for a in forces))

    class Snap:  # a JSBSim stand-in answering from the snapshot
        def __init__(self, d):
            self.d = d

        def __getitem__(self, k):
            return self.d[k]

        def get_property_manager(self):
            return self

        def hasNode(self, k):
            return k in self.d

    worst_all = 0.0
    for i in range(n):
        worst, bad = _compare(out, Snap(snaps[i]), P.OUT_NAMES, rtol=1e-12, atol=1e-12, i=i)
        assert not bad, (i, bad)
        worst_all = max(worst, worst_all)
    print(f"IC parity: worst relative error {worst_all:.1e} over {n} states")


def test_wind_after_run_ic_matches_jsbsim():
    """fdm/jsbsim_wing.py's sequence: run_ic without wind, then the wind and a suspended frame."""
    ic = _random_ics(1, seed=7)[0]
    ic.update({"ic/u-fps": 40.0, "ic/v-fps": 2.0, "ic/w-fps": 3.0})
    fdm = _fdm()
    _set_ic(fdm, ic)
    assert fdm.run_ic()
    state, out = P.new_state(1), P.new_out(1)
    batch = {k: np.array([ic[k]]) for k in IC_NAMES}
    _twin_run_ic(state, out, batch, np.zeros((1, 3)), tuple(np.array([a]) for a in _forces(fdm)))
    w = (6.0, -4.0, 1.5)
    for c, v in zip(("north", "east", "down"), w):
        fdm[f"atmosphere/wind-{c}-fps"] = v
    fdm.suspend_integration()
    fdm.run()
    fdm.resume_integration()
    wind = np.array([w])
    P.propagate(state, 0.0)
    P.auxiliary(state, wind, out)
    P.accelerations(state, *(np.array([a]) for a in _forces(fdm)), out=out)
    worst, bad = _compare(out, fdm, P.OUT_NAMES)
    assert not bad, bad
    assert abs(out["aero/alpha-rad"][0] - math.atan2(3.0, 40.0)) > 1e-3  # the wind did change alpha


def test_ic_from_airspeed_gives_the_ground_velocity_plus_wind():
    n = 3
    ic = {"ic/lat-geod-rad": np.full(n, 0.7), "ic/long-gc-rad": np.zeros(n), "ic/h-sl-ft": np.full(n, 1000.0),
          "ic/phi-rad": np.array([0.0, 0.3, -0.2]), "ic/theta-rad": np.array([0.05, 0.1, 0.0]),
          "ic/psi-true-rad": np.array([0.0, 1.0, 4.0]), "ic/vt-fps": np.full(n, 40.0),
          "ic/alpha-rad": np.full(n, 0.06), "ic/beta-rad": np.array([0.0, 0.02, -0.03])}
    wind = np.array([[0.0, 0.0, 0.0], [5.0, -3.0, 0.5], [-7.0, 2.0, 0.0]])
    s, out = P.new_state(n), P.new_out(n)
    P.initialize(s, ic, wind)
    P.auxiliary(s, wind, out)
    np.testing.assert_allclose(out["velocities/vt-fps"], 40.0, rtol=1e-13)
    np.testing.assert_allclose(out["aero/alpha-rad"], 0.06, rtol=1e-12)
    np.testing.assert_allclose(out["aero/beta-rad"], ic["ic/beta-rad"], atol=1e-13)
    np.testing.assert_allclose(out["attitude/phi-rad"], ic["ic/phi-rad"], atol=1e-13)
    ic2 = dict(ic)
    del ic2["ic/vt-fps"]
    ic2["ic/vc-kts"] = out["velocities/vc-kts"].copy()
    s2 = P.new_state(n)
    P.initialize(s2, ic2, wind)
    np.testing.assert_allclose(s2.uvw, s.uvw, rtol=1e-11)


# --------------------------------------------------------------------------------------- trajectories
STATE_KEYS = ("position/ecef-x-ft", "position/ecef-y-ft", "position/ecef-z-ft", "attitude/phi-rad",
              "attitude/theta-rad", "attitude/psi-rad", "velocities/u-fps", "velocities/v-fps", "velocities/w-fps",
              "velocities/p-rad_sec", "velocities/q-rad_sec", "velocities/r-rad_sec", "aero/alpha-rad",
              "aero/beta-rad", "velocities/vt-fps", "aero/qbar-psf", "position/h-sl-ft")


def _schedule(t):
    """Open-loop controls: throttle and elevon steps, an aileron doublet."""
    thr = 0.6 if t < 4.0 else (1.0 if t < 14.0 else 0.3)
    ele = 0.0 if t < 2.0 else (0.15 if t < 8.0 else (-0.05 if t < 20.0 else 0.1))
    ail = 0.0 if t < 10.0 else (0.2 if t < 11.0 else (-0.2 if t < 12.0 else 0.0))
    return thr, ele - ail, ele + ail


def _fly(seconds, ic, wind_fps, twin_step=False):
    fdm = _fdm()
    _set_ic(fdm, ic)
    thr, el, er = _schedule(0.0)
    fdm["fcs/throttle-cmd-norm"], fdm["fcs/elevon-left-cmd-norm"], fdm["fcs/elevon-right-cmd-norm"] = thr, el, er
    assert fdm.run_ic()
    state, out = P.new_state(1), P.new_out(1)
    batch = {k: np.array([ic[k]]) for k in IC_NAMES}
    zero = np.zeros((1, 3))
    _twin_run_ic(state, out, batch, zero, tuple(np.array([a]) for a in _forces(fdm)))
    for c, v in zip(("north", "east", "down"), wind_fps):
        fdm[f"atmosphere/wind-{c}-fps"] = v
    fdm.suspend_integration()
    fdm.run()
    fdm.resume_integration()
    wind = np.array([wind_fps], dtype=np.float64)
    P.propagate(state, 0.0)
    P.auxiliary(state, wind, out)
    F = tuple(np.array([a]) for a in _forces(fdm))
    P.accelerations(state, *F, out=out)
    dt = 1.0 / 120.0
    worst = dict.fromkeys(STATE_KEYS, 0.0)
    pos_err_ft = 0.0
    for k in range(int(round(seconds / dt))):
        thr, el, er = _schedule((k + 1) * dt)
        fdm["fcs/throttle-cmd-norm"], fdm["fcs/elevon-left-cmd-norm"], fdm["fcs/elevon-right-cmd-norm"] = thr, el, er
        assert fdm.run()
        if twin_step:
            P.step(state, *F, dt)
            P.auxiliary(state, wind, out)
            F = tuple(np.array([a]) for a in _forces(fdm))
        else:
            P.propagate(state, dt)
            P.auxiliary(state, wind, out)
            F = tuple(np.array([a]) for a in _forces(fdm))
            P.accelerations(state, *F, out=out)
        assert fdm["position/h-agl-ft"] > 20.0, "the test flight must stay airborne (no ground friction model)"
        for key in STATE_KEYS:
            d = float(out[key][0]) - fdm[key]
            if key.endswith("psi-rad"):
                d = (d + math.pi) % (2 * math.pi) - math.pi
            worst[key] = max(worst[key], abs(d))
        pos_err_ft = max(pos_err_ft, math.dist([float(out[f"position/ecef-{c}-ft"][0]) for c in "xyz"],
                                               [fdm[f"position/ecef-{c}-ft"] for c in "xyz"]))
    return worst, pos_err_ft, fdm, out


TRAJ_IC = {"ic/terrain-elevation-ft": 150 / FT, "ic/lat-geod-rad": math.radians(43.5649),
           "ic/long-gc-rad": math.radians(1.4816), "ic/h-sl-ft": 450 / FT, "ic/phi-rad": 0.05,
           "ic/theta-rad": 0.04, "ic/psi-true-rad": 2.0, "ic/u-fps": 11.0 / FT, "ic/v-fps": 0.1,
           "ic/w-fps": 0.5, "ic/p-rad_sec": 0.0, "ic/q-rad_sec": 0.0, "ic/r-rad_sec": 0.0}


def test_30s_open_loop_trajectory_matches_jsbsim():
    worst, pos_err_ft, fdm, out = _fly(30.0, TRAJ_IC, (4.0, -3.0, 0.5))
    print("trajectory parity (max over 3600 frames):", {k: f"{v:.1e}" for k, v in worst.items()},
          f"position {pos_err_ft * FT:.1e} m")
    assert pos_err_ft * FT < 1e-6  # metres (the bound is 1 m)
    for key in ("attitude/phi-rad", "attitude/theta-rad", "attitude/psi-rad", "aero/alpha-rad", "aero/beta-rad"):
        assert worst[key] < 1e-9, (key, worst[key])  # rad (the bound: 0.5 deg)
    for key in ("velocities/u-fps", "velocities/v-fps", "velocities/w-fps", "velocities/vt-fps"):
        assert worst[key] < 1e-8, (key, worst[key])  # ft/s (the bound: 0.1 m/s)
    for key in ("velocities/p-rad_sec", "velocities/q-rad_sec", "velocities/r-rad_sec"):
        assert worst[key] < 1e-8, (key, worst[key])
    # the accelerations the next frame integrates agree too
    worst_acc, bad = _compare(out, fdm, P.ACC_NAMES, rtol=1e-9, atol=1e-10)
    assert not bad, bad


def test_step_is_accelerations_then_propagate():
    ic = dict(TRAJ_IC, **{"ic/psi-true-rad": -0.7})
    a = _fly(2.0, ic, (0.0, 2.0, 0.0), twin_step=False)
    b = _fly(2.0, ic, (0.0, 2.0, 0.0), twin_step=True)
    for key in STATE_KEYS:
        assert a[0][key] == pytest.approx(b[0][key], abs=1e-15)

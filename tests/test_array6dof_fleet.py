"""``Fleet`` against JSBSim: the property interface, open-loop manoeuvres, the pack, ground strikes.

JSBSim instances are built here (the oracle). The fleet flies 16 wings from random ICs under
open-loop elevon and throttle commands for 30 s; every frame its positions (ECEF), attitudes,
ground velocities and propeller speeds must stay within 1 m, 0.5 deg, 0.1 m/s and 20 rpm of
JSBSim's (issue 39), and a wing's ground strike must come in the same frame as JSBSim's latched
``contact/strike``, while the other wings fly on. The pack's soc and voltage over 60 s must agree
within 1e-6. After one second every property the fleet and JSBSim both have (the ic/ ones included:
FGInitialCondition derives alpha, vt, vc... from the values set) must agree to 1e-9 of its scale, and
every ic/ getter must follow JSBSim's through a sequence of ic/ settings.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

jsbsim = pytest.importorskip("jsbsim")
# one worker runs the array6dof tests: on a cold numba cache (a fresh checkout) the kernels then compile
# once, not once per worker (about 40 s of CPU each)
pytestmark = pytest.mark.xdist_group("array6dof")

from fdm.array6dof.fleet import STATUS_DIVERGED, STATUS_GROUND_STRIKE, STATUS_OK, Fleet  # noqa: E402
from tests.test_array6dof_forces import aircraft_names, build_jsbsim  # noqa: E402

ROOT = Path(__file__).resolve().parents[1] / "aircraft"
DT = 1.0 / 120.0
FT = 0.3048


def random_ics(n, rng, h_lo=1500.0, h_hi=2500.0):
    vt = rng.uniform(11, 14, n) / FT
    al = np.radians(rng.uniform(2, 5, n))
    ic = {"ic/h-sl-ft": rng.uniform(h_lo, h_hi, n), "ic/terrain-elevation-ft": np.full(n, 150.0),
          "ic/lat-geod-deg": rng.uniform(43.5, 43.6, n), "ic/long-gc-deg": rng.uniform(1.4, 1.5, n),
          "ic/psi-true-deg": rng.uniform(0, 360, n), "ic/phi-deg": rng.uniform(-10, 10, n),
          "ic/theta-deg": rng.uniform(0, 5, n), "ic/u-fps": vt * np.cos(al), "ic/v-fps": np.zeros(n),
          "ic/w-fps": vt * np.sin(al)}
    for k in ("ic/p-rad_sec", "ic/q-rad_sec", "ic/r-rad_sec"):
        ic[k] = rng.uniform(-0.1, 0.1, n)
    return ic


class Commands:
    """Open-loop elevon sines around a random trim and a slowly varying throttle, per wing."""

    def __init__(self, n, rng):
        self.el0 = rng.uniform(-0.1, 0.1, n)
        self.thr0 = rng.uniform(0.4, 0.8, n)
        self.f = rng.uniform(0.2, 1.0, n)
        self.amp = rng.uniform(0.02, 0.1, n)

    def __call__(self, t):
        e = self.el0 + self.amp * np.sin(2 * math.pi * self.f * t)
        a = 0.5 * self.amp * np.sin(math.pi * self.f * t + 1.0)
        return {"fcs/elevon-left-cmd-norm": e - a, "fcs/elevon-right-cmd-norm": e + a,
                "fcs/throttle-cmd-norm": np.clip(self.thr0 + 0.2 * np.sin(0.3 * t), 0.0, 1.0)}


class Pair:
    """A fleet and its n JSBSim twins flown side by side."""

    def __init__(self, model, n, seed, ic_override=None, **ic_kw):
        rng = np.random.default_rng(seed)
        self.n = n
        self.ic = random_ics(n, rng, **ic_kw)
        self.ic.update({k: np.asarray(v, dtype=float) for k, v in (ic_override or {}).items()})
        self.cmd = Commands(n, rng)
        self.fleet = Fleet(ROOT, model, n, DT)
        self.fdms = [build_jsbsim(ROOT, model) for _ in range(n)]
        c = self.cmd(0.0)
        for k, v in list(self.ic.items()) + list(c.items()):
            self.fleet[k] = v
            for i, f in enumerate(self.fdms):
                f[k] = float(v[i])
        self.fleet.run_ic()
        for f in self.fdms:
            f.run_ic()
        self.frame = 0

    def run(self):
        self.frame += 1
        c = self.cmd(self.frame * DT)
        for k, v in c.items():
            self.fleet[k] = v
        self.fleet.run()
        for i, f in enumerate(self.fdms):
            for k, v in c.items():
                f[k] = float(v[i])
            f.run()

    def jsb(self, name):
        return np.array([f[name] for f in self.fdms])


def errors(p: Pair):
    """Per wing: position (m), attitude (deg), ground velocity (m/s), rpm differences."""
    pos = np.sqrt(sum((p.jsb(f"position/ecef-{a}-ft") - p.fleet[f"position/ecef-{a}-ft"]) ** 2 for a in "xyz")) * FT
    att = []
    for k in ("attitude/phi-rad", "attitude/theta-rad", "attitude/psi-rad"):
        d = np.abs(p.jsb(k) - p.fleet[k]) % (2 * math.pi)
        att.append(np.degrees(np.minimum(d, 2 * math.pi - d)))
    vel = np.sqrt(sum((p.jsb(f"velocities/v-{a}-fps") - p.fleet[f"velocities/v-{a}-fps"]) ** 2
                      for a in ("north", "east", "down"))) * FT
    rpm = np.abs(p.jsb("propulsion/engine/propeller-rpm") - p.fleet["propulsion/engine/propeller-rpm"])
    return pos, np.max(att, axis=0), vel, rpm


@pytest.mark.parametrize("model", aircraft_names(ROOT))
def test_open_loop_manoeuvres_of_16_wings_for_30_s(model):
    p = Pair(model, 16, seed=11, h_lo=3000.0, h_hi=4500.0)
    worst = np.zeros(4)
    strike_j = np.full(p.n, -1)
    strike_f = np.full(p.n, -1)
    for s in range(1, int(round(30.0 / DT)) + 1):
        p.run()
        js = p.jsb("contact/strike") > 0.5
        strike_j[(strike_j < 0) & js] = s
        strike_f[(strike_f < 0) & (p.fleet.status == STATUS_GROUND_STRIKE)] = s
        flying = (strike_j < 0) & (p.fleet.status == STATUS_OK)
        if flying.any():
            e = np.array([x[flying].max() for x in errors(p)])
            worst = np.maximum(worst, e)
    assert (p.fleet.status != STATUS_DIVERGED).all()
    assert np.array_equal(strike_j, strike_f), (strike_j, strike_f)
    assert (strike_j < 0).sum() >= 8, "most wings must fly the whole 30 s for the comparison to mean something"
    limits = np.array([1.0, 0.5, 0.1, 20.0])
    assert (worst <= limits).all(), dict(zip(("pos m", "att deg", "vel m/s", "rpm"), worst))
    # measured parity is far inside the limits; this bound is what the docs report
    assert (worst <= np.array([1e-6, 1e-7, 1e-8, 1e-6])).all(), worst


def test_a_struck_wing_stops_and_the_others_fly_on():
    # wing 0 starts 10 ft above the terrain, 30 deg nose down; wings 1 and 2 fly 1850 ft higher
    p = Pair("wing15", 3, seed=5, ic_override={"ic/h-sl-ft": [160.0, 2000.0, 2000.0],
                                                "ic/theta-deg": [-30.0, 2.0, 2.0], "ic/phi-deg": [0.0, 0.0, 0.0]})
    first_j = None
    for s in range(1, 241):
        p.run()
        if first_j is None and p.jsb("contact/strike")[0] > 0.5:
            first_j = s
        if p.fleet.status[0] == STATUS_GROUND_STRIKE:
            break
    assert p.fleet.status.tolist() == [STATUS_GROUND_STRIKE, STATUS_OK, STATUS_OK]
    assert (p.jsb("contact/strike") > 0.5).tolist() == [True, False, False]
    assert first_j == s < 120, (first_j, s)  # the same frame as JSBSim's latched strike
    held = p.fleet["position/ecef-x-ft"][0], p.fleet["propulsion/engine/propeller-rpm"][0]
    x12 = np.array([p.fleet[f"position/ecef-{a}-ft"][1:] for a in "xyz"])
    for _ in range(60):
        p.run()
    assert (p.fleet["position/ecef-x-ft"][0], p.fleet["propulsion/engine/propeller-rpm"][0]) == held
    assert p.fleet.status.tolist() == [STATUS_GROUND_STRIKE, STATUS_OK, STATUS_OK]
    moved = np.sqrt(((np.array([p.fleet[f"position/ecef-{a}-ft"][1:] for a in "xyz"]) - x12) ** 2).sum(axis=0)) * FT
    assert (moved > 5.0).all(), moved  # half a second at 11-14 m/s
    pos, att, vel, rpm = errors(p)
    assert (pos[1:] <= 1.0).all() and (att[1:] <= 0.5).all() and (vel[1:] <= 0.1).all() and (rpm[1:] <= 20.0).all()


@pytest.mark.parametrize("model", aircraft_names(ROOT))
def test_the_pack_over_60_s(model):
    p = Pair(model, 4, seed=21, h_lo=5000.0, h_hi=6000.0)
    worst_soc = worst_v = 0.0
    for s in range(1, int(round(60.0 / DT)) + 1):
        p.run()
        if s % 12 == 0:
            ok = p.fleet.status == STATUS_OK
            worst_soc = max(worst_soc, np.abs(p.jsb("electrical/battery/soc") - p.fleet["electrical/battery/soc"])[ok].max())
            worst_v = max(worst_v, np.abs(p.jsb("electrical/battery/voltage-v")
                                          - p.fleet["electrical/battery/voltage-v"])[ok].max())
    # open-loop sines spiral some airframes down 1.5 km within the minute (elsmall, heavy, zagi: one wing of
    # four each); a struck wing is compared up to its strike, and most must fly the whole minute
    ok = p.fleet.status == STATUS_OK
    assert ok.sum() >= 3, p.fleet.status
    drained = (1.0 - p.fleet["electrical/battery/soc"])[ok]
    assert (drained > 1e-3).all(), drained
    assert worst_soc <= 1e-6 and worst_v <= 1e-6, (worst_soc, worst_v)


def test_every_shared_property_agrees_after_one_second():
    p = Pair("wing15", 4, seed=3)
    for _ in range(120):
        p.run()
    pm = p.fdms[0].get_property_manager()
    names = [k for k in p.fleet.property_names() if pm.hasNode(k) and not k.startswith("simulation/")]
    assert len(names) > 200
    bad = {}
    for k in names:
        a, b = p.jsb(k), p.fleet[k]
        scale = max(1.0, float(np.abs(a).max()))
        if not np.abs(a - b).max() <= 1e-9 * scale:
            bad[k] = (a.tolist(), b.tolist())
    assert not bad, bad


def test_the_property_interface():
    f = Fleet(ROOT, "wing15", 3, DT)
    with pytest.raises(KeyError, match="no/such-property"):
        f["no/such-property"]
    with pytest.raises(KeyError, match="no/such-property"):
        f["no/such-property"] = 1.0
    with pytest.raises(KeyError, match="read-only"):
        f["forces/fbx-aero-lbs"] = 1.0
    f["ic/phi-deg"] = [10.0, 20.0, 30.0]
    assert np.allclose(f["ic/phi-rad"], np.radians([10.0, 20.0, 30.0]), rtol=1e-15)
    f["inertia/pointmass-weight-lbs[0]"] = 0.5
    assert (f["inertia/pointmass-weight-lbs"] == 0.5).all()
    for name in ("ic/lat-geod-deg", "ic/long-gc-deg", "ic/h-sl-ft", "ic/terrain-elevation-ft", "ic/u-fps",
                 "ic/v-fps", "ic/w-fps", "ic/p-rad_sec", "ic/q-rad_sec", "ic/r-rad_sec", "ic/phi-rad", "ic/theta-rad",
                 "ic/psi-true-rad", "ic/psi-true-deg", "ic/theta-deg", "ic/vc-kts", "fcs/elevon-left-cmd-norm",
                 "fcs/elevon-right-pos-rad", "fcs/throttle-cmd-norm", "fcs/throttle-pos-norm",
                 "forces/fbz-total-lbs", "moments/n-prop-lbsft", "position/lat-geod-rad", "position/long-gc-rad",
                 "position/h-sl-ft", "position/h-agl-ft", "attitude/psi-rad", "velocities/vc-kts",
                 "velocities/v-north-fps", "aero/alpha-rad", "aero/beta-rad", "aero/alpha-deg",
                 "atmosphere/wind-north-fps", "propulsion/engine/propeller-rpm", "electrical/battery/soc",
                 "electrical/battery/voltage-v", "electrical/esc/duty", "contact/unit[3]/WOW"):
        assert f[name].shape == (3,), name
    f["ic/h-sl-ft"] = 2000.0
    f["ic/u-fps"] = [40.0, np.nan, 40.0]
    f.run_ic()
    f.run()
    assert f.status.tolist() == [STATUS_OK, STATUS_DIVERGED, STATUS_OK]


IC_SEQUENCE = (("ic/h-sl-ft", 500, 3000), ("ic/lat-geod-deg", 40, 50), ("ic/long-gc-deg", 0, 2),
               ("ic/terrain-elevation-ft", 0, 200), ("ic/psi-true-deg", 0, 360), ("ic/phi-deg", -20, 20),
               ("ic/theta-deg", -10, 10), ("ic/u-fps", 30, 50), ("ic/v-fps", -3, 3), ("ic/w-fps", -2, 5),
               ("ic/theta-deg", -10, 10), ("ic/vt-fps", 35, 55), ("ic/alpha-deg", 0, 8), ("ic/vc-kts", 20, 30),
               ("ic/h-sl-ft", 500, 3000), ("ic/lat-geod-deg", 40, 50), ("ic/beta-deg", -5, 5),
               ("ic/phi-deg", -20, 20), ("ic/alpha-rad", 0.0, 0.1), ("ic/psi-true-rad", -1, 1),
               ("ic/p-rad_sec", -1, 1), ("ic/q-rad_sec", -1, 1), ("ic/r-rad_sec", -1, 1), ("ic/w-fps", 0, 4))


def test_the_ic_properties_move_as_fginitialcondition():
    """Each ic/ setter moves the others as JSBSim's FGInitialCondition does (theta keeps u/v/w, alpha
    moves theta, vc is kept over an altitude change...), every getter agrees after every step, and
    run_ic starts the same state."""
    from fdm.array6dof.initial import NAMES

    n = 4
    rng = np.random.default_rng(7)
    fleet = Fleet(ROOT, "wing15", n, DT)
    fdms = [build_jsbsim(ROOT, "wing15") for _ in range(n)]
    worst = {}
    for name, lo, hi in IC_SEQUENCE:
        v = rng.uniform(lo, hi, n)
        fleet[name] = v
        for i, f in enumerate(fdms):
            f[name] = float(v[i])
        for k in NAMES:
            a = np.array([f[k] for f in fdms])
            worst[k] = max(worst.get(k, 0.0), float(np.abs(a - fleet[k]).max() / max(1.0, np.abs(a).max())))
    # the position is stored as set; JSBSim's getters go through its ECEF location (1e-8 ft round trip)
    for k in ("ic/h-sl-ft", "ic/terrain-elevation-ft"):
        assert worst.pop(k) <= 1e-7, k
    assert max(worst.values()) <= 1e-9, worst
    fleet.run_ic()
    for f in fdms:
        f.run_ic()
    for k in ("attitude/phi-rad", "attitude/theta-rad", "attitude/psi-rad", "velocities/u-fps", "velocities/v-fps",
              "velocities/w-fps", "velocities/vc-kts", "aero/alpha-rad", "aero/beta-rad", "velocities/p-rad_sec",
              "velocities/q-rad_sec", "velocities/r-rad_sec"):
        a = np.array([f[k] for f in fdms])
        assert np.abs(a - fleet[k]).max() <= 1e-9 * max(1.0, np.abs(a).max()), k


def test_a_model_reading_reported_values_gets_them_every_frame(tmp_path):
    """An aero function reading FGAuxiliary's reported values (vc, flight path angle), which the fleet
    otherwise computes only when read: the fleet then computes them every frame, as JSBSim does."""
    from tests.test_array6dof_forces import _copy_aircraft

    root = _copy_aircraft(tmp_path)
    aero = root / "wing15" / "aero.xml"
    extra = ('<function name="aero/test/reported"> <sum> <property> velocities/vc-kts </property>'
             ' <property> flight-path/gamma-rad </property> </sum> </function>')
    aero.write_text(aero.read_text().replace("<aerodynamics>", "<aerodynamics>" + extra, 1))
    n = 3
    rng = np.random.default_rng(4)
    ic = random_ics(n, rng, h_lo=3000.0, h_hi=4000.0)
    cmd = Commands(n, rng)
    fleet = Fleet(root, "wing15", n, DT)
    assert fleet._aux_full
    fdms = [build_jsbsim(root, "wing15") for _ in range(n)]
    for k, v in list(ic.items()) + list(cmd(0.0).items()):
        fleet[k] = v
        for i, f in enumerate(fdms):
            f[k] = float(v[i])
    fleet.run_ic()
    for f in fdms:
        f.run_ic()
    for s in range(1, 121):
        for k, v in cmd(s * DT).items():
            fleet[k] = v
            for i, f in enumerate(fdms):
                f[k] = float(v[i])
        fleet.run()
        for f in fdms:
            f.run()
        a = np.array([f["aero/test/reported"] for f in fdms])
        assert np.abs(a - fleet.P[fleet.m.store.index["aero/test/reported"]]).max() <= 1e-9 * np.abs(a).max(), s
    assert np.ptp(a) > 0.1


def test_a_reader_and_a_writer_are_the_property_interface_resolved_once():
    p = Pair("wing15", 3, seed=8)
    f = p.fleet
    names = [k for k in f.property_names() if not k.startswith(("ic/", "simulation/"))][::7]
    assert len(names) > 20
    read = f.reader(names)
    for _ in range(3):
        p.run()
        got = read()  # after each frame: the lazily reported values (Euler angles, vc) refreshed as by f[name]
        assert got.shape == (len(names), 3)
        for i, k in enumerate(names):
            np.testing.assert_array_equal(got[i], f[k], err_msg=k)
    write = f.writer("atmosphere/wind-north-fps")
    write([1.0, 2.0, 3.0])
    assert f["atmosphere/wind-north-fps"].tolist() == [1.0, 2.0, 3.0]
    f.run()
    other, calm = Pair("wing15", 3, seed=8), Pair("wing15", 3, seed=8)  # written through fleet[name]; not at all
    for _ in range(3):
        other.run()
        calm.run()
    other.fleet["atmosphere/wind-north-fps"] = [1.0, 2.0, 3.0]
    other.fleet.run()
    calm.fleet.run()
    np.testing.assert_array_equal(other.fleet["velocities/vc-fps"], f["velocities/vc-fps"])
    assert (f["velocities/vc-fps"] != calm.fleet["velocities/vc-fps"]).all()  # the wind was felt
    with pytest.raises(KeyError, match="ic/"):
        f.reader(["ic/u-fps"])
    with pytest.raises(KeyError, match="writable"):
        f.writer("forces/fbx-aero-lbs")

"""Parity of the array twin's force models with JSBSim itself (fdm/array6dof, issue 39).

For every aircraft under aircraft/ (none skipped) one JSBSim instance is built here and flown
through 200 random states (alpha -4..14 deg, beta +-10 deg, rates +-1 rad/s, airspeed 7.5-18 m/s,
any attitude, random elevon and throttle commands): each state is set as its IC, run_ic, a few
frames with the airframe integrators off (servos, propeller and pack move), new commands, then one
frame. The twin's force side (flight controls and systems, mass balance, motor and propeller,
aerodynamics, sums) runs the same frames on the auxiliary values JSBSim computed (aero/alpha,
qbar, body air velocity, inertial rates, density...): the equations of motion are twin B's and
tested in tests/test_array6dof_eom.py. The body forces and moments (aero, prop, total) must agree
within 1e-9 of their rms over the states; a quantity that is zero in JSBSim must be zero here.

The same JSBSim instance carries its servos, propeller speed and pack from one state to the next
(run_ic keeps them), and so does the twin's single column: the states differ in history as well.
"""

from __future__ import annotations

import math
import os
import shutil
import zlib
import sys
from pathlib import Path

import numpy as np
import pytest

jsbsim = pytest.importorskip("jsbsim")
# one worker runs the array6dof tests: on a cold numba cache (a fresh checkout) the kernels then compile
# once, not once per worker (about 40 s of CPU each)
pytestmark = pytest.mark.xdist_group("array6dof")

from fdm.array6dof.fleet import Model  # noqa: E402
from fdm.array6dof.xmlmodel import UnsupportedElement, aircraft_names, load_aircraft  # noqa: E402

ROOT = Path(__file__).resolve().parents[1] / "aircraft"
N_STATES = 200
SETTLE = 3  # frozen frames between run_ic and the compared frame
TOL = 1e-9
INTEG = ("simulation/integrator/rate/rotational", "simulation/integrator/rate/translational",
         "simulation/integrator/position/rotational", "simulation/integrator/position/translational")
COMPARED = ([f"forces/fb{a}-{k}-lbs" for k in ("aero", "prop", "total") for a in "xyz"]
            + [f"moments/{a}-{k}-lbsft" for k in ("aero", "prop", "total") for a in "lmn"])
ALSO = ("propulsion/engine/propeller-rpm", "propulsion/engine/thrust-lbs", "propulsion/engine/current-amperes",
        "propulsion/engine/power-hp", "propulsion/engine/propeller-torque-ftlb", "fcs/throttle-pos-norm",
        "fcs/elevon-left-pos-rad", "fcs/elevon-right-pos-rad", "electrical/battery/voltage-v",
        "electrical/battery/soc", "electrical/esc/limit", "forces/fwx-aero-lbs", "forces/fwy-aero-lbs",
        "forces/fwz-aero-lbs", "inertia/mass-slugs", "inertia/ixx-slugs_ft2", "inertia/cg-x-in")


class _Quiet:
    """JSBSim prints its banner on the C stdout at load."""

    def __enter__(self):
        sys.stdout.flush()
        self.fd = os.dup(1)
        self.null = open(os.devnull, "w")
        os.dup2(self.null.fileno(), 1)

    def __exit__(self, *a):
        os.dup2(self.fd, 1)
        os.close(self.fd)
        self.null.close()


def build_jsbsim(root: Path, model: str):
    with _Quiet():
        fdm = jsbsim.FGFDMExec(str(root), None)
        fdm.set_debug_level(0)
        fdm.set_aircraft_path(".")
        fdm.set_engine_path("engine")
        fdm.set_systems_path("systems")
        ok = fdm.load_model(model)
    assert ok, model
    return fdm


def fly_states(root: Path, model: str, n_states: int, seed: int, extra=()):
    """(jsbsim values, twin values) of COMPARED + ALSO + extra, one row per state."""
    rng = np.random.default_rng(seed)
    fdm = build_jsbsim(root, model)
    m = Model(root, model, 1, 1.0 / 120.0)
    pm = fdm.get_property_manager()
    names = [k for k in m.imports if not k.startswith("atmosphere/wind-")]
    nodes = [pm.get_node(k) for k in names]
    rows = [m.store.index[k] for k in names]
    P = m.P
    defaults = {k: fdm[k] for k in INTEG}
    watch = list(COMPARED) + list(ALSO) + list(extra)
    got_j = np.zeros((n_states, len(watch)))
    got_t = np.zeros((n_states, len(watch)))
    watch_rows = [m.store.index[k] for k in watch]

    def inject():
        for r, nd in zip(rows, nodes):
            P[r, 0] = nd.get_double_value()

    def command():
        for k, v in (("fcs/elevon-left-cmd-norm", rng.uniform(-1, 1)), ("fcs/elevon-right-cmd-norm", rng.uniform(-1, 1)),
                     ("fcs/throttle-cmd-norm", rng.uniform(0, 1))):
            fdm[k] = v
            P[m.store.index[k], 0] = v

    for s in range(n_states):
        vt = rng.uniform(7.5, 18.0) / 0.3048
        al, be = math.radians(rng.uniform(-4, 14)), math.radians(rng.uniform(-10, 10))
        ic = {"ic/h-sl-ft": rng.uniform(300, 3000), "ic/terrain-elevation-ft": 0.0, "ic/lat-geod-deg": 43.56,
              "ic/long-gc-deg": 1.48, "ic/u-fps": vt * math.cos(al) * math.cos(be), "ic/v-fps": vt * math.sin(be),
              "ic/w-fps": vt * math.sin(al) * math.cos(be), "ic/phi-deg": rng.uniform(-45, 45),
              "ic/theta-deg": rng.uniform(-20, 20), "ic/psi-true-deg": rng.uniform(0, 360),
              "ic/p-rad_sec": rng.uniform(-1, 1), "ic/q-rad_sec": rng.uniform(-1, 1), "ic/r-rad_sec": rng.uniform(-1, 1)}
        for k, v in ic.items():
            fdm[k] = v
        command()
        fdm.run_ic()
        inject()
        m.frame_without_eom(0.0)  # FGFDMExec::Initialize's Run
        m.frame_without_eom(0.0)  # RunIC's Run
        for k in INTEG:
            fdm[k] = 0
        for _ in range(SETTLE):
            fdm.run()
            inject()
            m.frame_without_eom(1.0 / 120.0)
        for k, v in defaults.items():
            fdm[k] = v
        command()
        fdm.run()
        inject()
        m.frame_without_eom(1.0 / 120.0)
        got_j[s] = [fdm[k] for k in watch]
        got_t[s] = P[watch_rows, 0]
    return watch, got_j, got_t


def relative_errors(watch, a, b):
    out = {}
    for k, name in enumerate(watch):
        rms = float(np.sqrt(np.mean(a[:, k] ** 2)))
        err = float(np.max(np.abs(a[:, k] - b[:, k])))
        out[name] = (err / rms if rms > 0 else (0.0 if err == 0 else math.inf), rms)
    return out


@pytest.mark.parametrize("model", aircraft_names(ROOT))
def test_forces_and_moments_after_one_frame_match_jsbsim(model):
    watch, a, b = fly_states(ROOT, model, N_STATES, seed=zlib.crc32(model.encode()))
    errs = relative_errors(watch, a, b)
    bad = {k: v for k, v in errs.items() if k in COMPARED and not v[0] <= TOL}
    assert not bad, f"{model}: relative error over rms > {TOL}: {bad}"
    # the states must exercise the models: forces, propeller and servos all move
    for k in ("forces/fbz-aero-lbs", "forces/fbx-prop-lbs", "moments/l-aero-lbsft", "moments/l-prop-lbsft"):
        assert errs[k][1] > 1e-3, (k, errs[k])
    assert np.ptp(a[:, watch.index("propulsion/engine/propeller-rpm")]) > 2000
    also = {k: v for k, v in errs.items() if k in ALSO and not v[0] <= TOL}
    assert not also, f"{model}: {also}"


def _copy_aircraft(tmp: Path, model: str = "wing15") -> Path:
    root = tmp / "aircraft"
    root.mkdir()
    shutil.copytree(ROOT / "engine", root / "engine")
    shutil.copytree(ROOT / model, root / model)
    return root


TABLES_3D = """
    <function name="aero/test/t3">
      <table>
        <independentVar lookup="row"> aero/alpha-deg </independentVar>
        <independentVar lookup="column"> aero/beta-rad </independentVar>
        <independentVar lookup="table"> fcs/elevon-left-pos-rad </independentVar>
        <tableData breakPoint="-0.2">
                 -0.1    0.0    0.05   0.1
            -2   1.0     2.0    2.5    -1.0
             0   0.5     0.0    1.5     3.0
             6   4.0    -2.0    0.5     1.0
            10   2.0     1.0    7.0    -3.0
        </tableData>
        <tableData breakPoint="0.0">
                 -0.1    0.05
             0   1.0     -1.0
             8   3.0      2.0
        </tableData>
        <tableData breakPoint="0.3">
                 -0.05   0.0    0.1
            -1   -1.0    2.0    0.0
             4    2.0    5.0    1.0
             9    0.0   -4.0    2.0
        </tableData>
      </table>
    </function>
    <function name="aero/test/t2">
      <product>
        <table>
          <independentVar lookup="row"> aero/alpha-deg </independentVar>
          <independentVar lookup="column"> fcs/elevon-right-pos-rad </independentVar>
          <tableData>
                   -0.2   0.0   0.25
              0    1.0   2.0   -1.0
              5    0.0   1.0    4.0
              9    3.0  -2.0    0.5
          </tableData>
        </table>
        <max> <value> -0.5 </value> <min> <property> aero/beta-rad </property> <value> 0.1 </value> </min> </max>
        <quotient> <value> 1 </value> <sum> <value> 2 </value> <property> aero/qbar-psf </property> </sum> </quotient>
      </product>
    </function>
"""


def test_3d_and_2d_tables_clamp_and_interpolate_as_jsbsim(tmp_path):
    """A 3-D table (three 2-D tables of different sizes), a 2-D one and min/max/quotient, added to a
    copy of wing15's aero file, against JSBSim on states that reach past every table edge."""
    root = _copy_aircraft(tmp_path)
    aero = root / "wing15" / "aero.xml"
    text = aero.read_text()
    aero.write_text(text.replace("<aerodynamics>", "<aerodynamics>" + TABLES_3D, 1))
    watch, a, b = fly_states(root, "wing15", 60, seed=7, extra=("aero/test/t3", "aero/test/t2"))
    errs = relative_errors(watch, a, b)
    for k in ("aero/test/t3", "aero/test/t2"):
        assert errs[k][0] <= TOL, (k, errs[k])
        assert np.ptp(a[:, watch.index(k)]) > 0.01, k


@pytest.mark.parametrize("where, old, new, element", [
    ("wing15/aero.xml", "<sum>", "<sum> <random/>", "random"),
    ("wing15/wing15.xml", "<pure_gain name=\"fcs/elevon-left-cmd-rad\">",
     "<lag_filter name=\"fcs/x\"> <input> fcs/elevon-left-cmd-norm </input> <c1> 1 </c1> </lag_filter>"
     "<pure_gain name=\"fcs/elevon-left-cmd-rad\">", "lag_filter"),
    ("wing15/wing15.xml", "<lag> 33.3 </lag>", "<lag> 33.3 </lag> <hysteresis_width> 0.1 </hysteresis_width>",
     "hysteresis_width"),
    ("wing15/wing15.xml", "<system file=\"power\"/>", "<system file=\"power\"/> <autopilot file=\"ap\"/>",
     "autopilot"),
    ("engine/APC_8x6E.xml", "<numblades> 2 </numblades>", "<numblades> 2 </numblades> <maxpitch> 30 </maxpitch>",
     "maxpitch"),
    ("wing15/aero.xml", "<property> aero/qbar-psf </property>", "<property> aero/no-such-thing </property>",
     "property"),
])
def test_an_unsupported_element_is_refused_naming_file_line_and_element(tmp_path, where, old, new, element):
    root = _copy_aircraft(tmp_path)
    path = root / where
    text = path.read_text()
    assert old in text
    text = text.replace(old, new, 1)
    path.write_text(text)
    line = text[:text.index(new)].count("\n") + 1 + new[:new.index("<" + element)].count("\n") \
        if ("<" + element) in new else None
    with pytest.raises(UnsupportedElement) as e:
        Model(root, "wing15", 2, 1.0 / 120.0)
    msg = str(e.value)
    assert msg.startswith(f"{path}:"), msg
    assert f"<{element}>" in msg, msg
    if line is not None:
        assert e.value.line == line, (msg, line)


def test_every_aircraft_loads_and_its_files_are_found_as_jsbsim_finds_them():
    names = aircraft_names(ROOT)
    assert len(names) >= 10
    for name in names:
        ac = load_aircraft(ROOT, name)
        # the variants share wing15's power system through a relative <system file>
        assert any(f.endswith("wing15/Systems/power.xml") for f in ac.files), (name, ac.files)
        assert ac.engines and ac.engines[0].propeller.c_thrust is not None


def test_a_changed_source_drops_the_packages_compiled_kernels(tmp_path):
    """numba checks a cached kernel against its own file only; the package's guard drops every kernel's cache
    when any of its modules changed (a frame kernel would otherwise keep a callee's old code)."""
    from fdm.array6dof import drop_stale_kernels

    pkg = tmp_path / "pkg"
    (pkg / "__pycache__").mkdir(parents=True)
    (pkg / "a.py").write_text("x = 1\n")
    (pkg / "b.py").write_text("y = 2\n")
    kernel = pkg / "__pycache__" / "a.f-3.py311.nbi"
    kernel.write_text("cached")
    assert drop_stale_kernels(pkg) and not kernel.exists()  # no record of the sources yet: dropped
    kernel.write_text("cached")
    assert not drop_stale_kernels(pkg) and kernel.exists()  # unchanged: kept
    (pkg / "b.py").write_text("y = 3\n")  # another module than the kernel's
    assert drop_stale_kernels(pkg) and not kernel.exists()

"""aircraft/wing15/aero.xml is what aircraft/derive_wing15.py writes from the geometry.

Needs the optional extra (pip install -e '.[derive]'): AeroSandbox's vortex lattice and NeuralFoil.
Skipped only when AeroSandbox is absent.
"""

import importlib.util
import math
import sys
import xml.etree.ElementTree as ET

import pytest

from fdm.jsbsim_wing import DEFAULT_AIRCRAFT_DIR

pytest.importorskip("aerosandbox")
# about 30 s of vortex lattice and NeuralFoil, once: the module stays on one xdist worker (its fixture is module-scoped)
pytestmark = [pytest.mark.slow, pytest.mark.xdist_group("derive_wing15")]


@pytest.fixture(scope="module")
def derive():
    spec = importlib.util.spec_from_file_location("derive_wing15", DEFAULT_AIRCRAFT_DIR / "derive_wing15.py")
    mod = importlib.util.module_from_spec(spec)
    sys.modules["derive_wing15"] = mod
    spec.loader.exec_module(mod)
    return mod


@pytest.fixture(scope="module")
def derived(derive):
    return derive.derive()


def test_committed_aero_xml_is_what_the_script_writes(derive, derived):
    text = derive.render(derived)
    assert (DEFAULT_AIRCRAFT_DIR / "wing15" / "aero.xml").read_text() == text
    # and the SHA-256 the script records beside it (checked fast by tests/test_wing_aero.py) is that text's
    out = DEFAULT_AIRCRAFT_DIR / "wing15" / "aero.xml"
    assert derive.sha256_path(out).read_text() == derive.sha256_record(text, "aero.xml")
    # the model file's CG, masses and inertia are the script's too (the family members' are made from it)
    for path, body in derive.outputs(derive.CENTRAL, derived).items():
        assert path.read_text() == body, path


def test_model_cg_is_the_derivation_cg(derive, derived):
    root = ET.parse(DEFAULT_AIRCRAFT_DIR / "wing15" / "wing15.xml").getroot()
    x_cg = float(root.find("mass_balance/location[@name='CG']/x").text)
    assert x_cg == pytest.approx(derived["x_cg"], abs=5e-5)
    assert derived["x_np"] - derived["x_cg"] == pytest.approx(derive.STATIC_MARGIN * derive.MAC_M, rel=1e-9)


def test_geometry_is_the_readme_planform(derive):
    xs = derive.airplane_symmetric(0.0).wings[0].xsecs
    flat = [x for x in xs if x.xyz_le[2] == 0.0]
    wing = sum((a.chord + b.chord) / 2 * (b.xyz_le[1] - a.xyz_le[1]) for a, b in zip(flat, flat[1:]))
    winglet = (xs[-2].chord + xs[-1].chord) / 2 * (xs[-1].xyz_le[2] - xs[-2].xyz_le[2])
    assert 2 * wing == pytest.approx(0.33, rel=1e-9)
    assert winglet == pytest.approx(0.015, rel=1e-9)
    assert 2 * flat[-1].xyz_le[1] == pytest.approx(1.5, rel=1e-12)
    assert derive.MAC_M == pytest.approx(0.228, abs=5e-4)


def test_lift_slope_against_the_swept_wing_formula(derived):
    # DATCOM/Helmbold for the bare planform: 2 pi A / (2 + sqrt(A^2 (1 + tan^2 half-chord sweep) + 4)),
    # 4.38 /rad for A 6.82 and 20.2 deg half-chord sweep; the winglets' end-plate effect adds a few
    # per cent (lattice: 4.57).
    a, lam = 1.5**2 / 0.33, 0.5
    t_half = math.tan(math.radians(25.0)) - 2.0 / a * (1 - lam) / (1 + lam)
    helmbold = 2 * math.pi * a / (2 + math.sqrt(a * a * (1 + t_half**2) + 4))
    assert helmbold < derived["CLa"] < 1.10 * helmbold


def test_lateral_derivatives_have_their_physical_signs(derive, derived):
    d = derived["deriv"]
    row = derive.DERIV_ROWS_DEG.index
    i = row(4.0)  # near cruise
    assert d["Clb"][i] < 0 and d["Cnb"][i] > 0 and d["CYb"][i] < 0  # dihedral effect, weathercock
    assert d["Clp"][i] < 0 and d["Cnr"][i] < 0 and d["Cmq"][i] < 0  # damping
    # swept-wing dihedral effect and Cl_r grow with CL (alpha) up to the stall, and fall with it past
    lo, hi, past = row(-4.0), row(12.0), row(20.0)
    assert d["Clb"][lo] > d["Clb"][i] > d["Clb"][hi] and d["Clb"][past] > d["Clb"][hi]
    assert d["Clr"][lo] < d["Clr"][i] < d["Clr"][hi] and d["Clr"][past] < d["Clr"][hi]
    # on the lift line the tables are the lattice's own values
    for a, k in ((-4.0, 0), (0.0, 1), (4.0, 2), (8.0, 3)):
        assert d["Clb"][row(a)] == pytest.approx(derived["lattice"]["Clb"][k], rel=1e-9)
    c = derived["ctrl"]
    assert c["CLde"][i] > 0 and c["Cmde"][i] < 0 and c["Clda"][i] > 0

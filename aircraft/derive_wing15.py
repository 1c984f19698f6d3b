"""Derive wing15's aerodynamic coefficients from its geometry and write the JSBSim aerodynamics of the
default model, aircraft/wing15 (aircraft/wing15_zagi keeps the Zagi-based set it flew on before).

    pip install -e '.[derive]'
    python aircraft/derive_wing15.py            # writes aircraft/wing15/aero.xml, prints a summary
    python aircraft/derive_wing15.py --check    # exit 1 if the committed file differs

Beside its output the script records the file's SHA-256 (aircraft/wing15/aero.xml.sha256, in the
format of sha256sum), so that a fast test can tell a hand edit of aero.xml from a regenerated file
without re-deriving it (tests/test_wing_aero.py).

Geometry (aircraft/README.md): span 1.50 m, area 0.33 m^2, taper 0.5, leading-edge sweep 25 deg,
winglets 2 x 0.015 m^2 (0.12 m tall), MH 45 section, elevons of 20 % chord from 0.15 m to the tip.
Estimates (E) of this script: washout 3 deg (linear, tip nose down), winglet section NACA 0008,
winglet leading-edge sweep 35 deg, static margin 7 % of the MAC.

Method (AeroSandbox):
- Vortex lattice (wing + winglets, camber lines meshed): lift slope, neutral point, zero-alpha lift
  and moment (camber, washout), the lateral and rate derivatives at several angles of attack (the
  ones that grow with CL are tabulated against alpha), and the elevons' 3-D effect. Except the
  yaw damping Cn_r, mostly a drag effect the inviscid lattice lacks: from the build-up.
- Elevons: thin-airfoil theory gives a 20 % chord flap as a zero-lift-angle shift tau delta plus a
  quarter-chord moment; NeuralFoil's MH 45 gives the viscous lift effectiveness (tau scaled by its
  ratio to thin-airfoil tau) and the deflection drag. The shift enters the vortex lattice as a twist
  of the elevon span, so roll and pitch control carry the 3-D (induced) reduction.
- AeroBuildup (NeuralFoil sections) gives the viscous part: the profile drag, the lift and moment
  departures from linear near and past CLmax, at several airspeeds (Reynolds numbers). Beyond
  20 deg the tables blend into a flat plate by 30 deg.
- Parasitic drag not on the wing (pod, motor, antennas, horns, gaps) and the hand-built surface
  finish: the README's build-up items.

The CG (moment reference) is placed at the vortex-lattice neutral point minus the static margin.
Everything is deterministic: the committed aero.xml is byte for byte what this script writes.
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np

import aerosandbox as asb

from fdm.earth import G0_MPS2

HERE = Path(__file__).resolve().parent
OUT = HERE / "wing15" / "aero.xml"


def sha256_path(out: Path) -> Path:
    """Where the SHA-256 of an output file is recorded: beside it, ``<name>.sha256``."""
    return out.with_name(out.name + ".sha256")


def sha256_record(text: str, name: str) -> str:
    """The record of the file's bytes (UTF-8), as sha256sum prints it: '<hex digest>  <name>'."""
    import hashlib

    return f"{hashlib.sha256(text.encode('utf-8')).hexdigest()}  {name}\n"

# --- geometry (aircraft/README.md) ---
SPAN_M = 1.50
AREA_M2 = 0.33
TAPER = 0.5
SWEEP_LE_RAD = math.radians(25.0)
ROOT_CHORD_M = 2 * AREA_M2 / (SPAN_M * (1 + TAPER))
TIP_CHORD_M = TAPER * ROOT_CHORD_M
MAC_M = 2.0 / 3.0 * ROOT_CHORD_M * (1 + TAPER + TAPER**2) / (1 + TAPER)
WASHOUT_DEG = -3.0  # (E) tip twist, linear in span
ELEVON_Y0_M = 0.15  # (E) inner edge: the 8 in pusher propeller turns between the elevons
ELEVON_RAMP_M = 0.03  # the flap edge is modelled as a 3 cm twist ramp
HINGE = 0.8  # 20 % chord elevons
WINGLET_H_M = 0.12
WINGLET_AREA_M2 = 0.015
WINGLET_SWEEP_RAD = math.radians(35.0)  # (E)
STATIC_MARGIN = 0.07  # (E) middle of the 5-10 % of small reflexed flying wings

# --- flight condition for the derivation ---
MASS_KG = 0.799  # 3S1P (README build-up)
ALTITUDE_M = 250.0  # the runs fly 100 m over a 150 m origin
CRUISE_MPS = 11.0
CD_MISC = 0.0035 + 0.0040 + 0.0020 + 0.0015 + 0.0060  # README build-up items off the wing
# (E) finish of a hand-built foam wing (tape, spar line, waviness) over NeuralFoil's smooth MH 45
# (n_crit 9): the README's earlier build-up put the section at 0.018 against 0.0125 smooth.
CD_FINISH = 0.0055

VLM_RES = dict(spanwise_resolution=8, chordwise_resolution=8)
ALPHA_DERIV_DEG = (-4.0, 0.0, 4.0, 8.0, 12.0)
ALPHA_TABLE_DEG = tuple(range(-16, 26, 2))
LINEAR_RANGE_DEG = (-4.0, 8.0)  # attached flow: the vortex-lattice lines alone
ALPHA_FAR_DEG = (-90.0, -60.0, -40.0, -30.0, 30.0, 40.0, 60.0, 90.0)
AIRSPEEDS_MPS = (7.0, 9.0, 11.0, 13.0, 15.0, 18.0)
FT = 0.3048

AIRFOIL = asb.Airfoil("mh45")
WINGLET_AIRFOIL = asb.Airfoil("naca0008")


def _chord(y: float) -> float:
    return ROOT_CHORD_M * (1 - (1 - TAPER) * abs(y) / (SPAN_M / 2))


def _half_wing(side: int, flap_twist_deg: float, x0: float) -> asb.Wing:
    """One half wing (side +1 right, -1 left) with its winglet; the elevon as a twist increment.

    Geometry x is shifted by -x0 (the moment reference at the origin: AeroSandbox rotates the
    flow about the geometry origin for the rate derivatives). The left half lists its sections
    from the winglet inwards: AeroSandbox orients panels and twist axes by the section order, and
    only with +y ordering does the pair reproduce its own symmetric wing.
    """
    xsecs = []
    for y, flap in ((0.0, 0.0), (ELEVON_Y0_M - ELEVON_RAMP_M, 0.0), (ELEVON_Y0_M, 1.0),
                    (SPAN_M / 2, 1.0)):
        xsecs.append(asb.WingXSec(xyz_le=[y * math.tan(SWEEP_LE_RAD) - x0, side * y, 0.0], chord=_chord(y),
                                  twist=WASHOUT_DEG * y / (SPAN_M / 2) + flap * flap_twist_deg,
                                  airfoil=AIRFOIL))
    x_tip = SPAN_M / 2 * math.tan(SWEEP_LE_RAD)
    xsecs.append(asb.WingXSec(xyz_le=[x_tip + WINGLET_H_M * math.tan(WINGLET_SWEEP_RAD) - x0, side * SPAN_M / 2,
                                      WINGLET_H_M],
                              chord=2 * WINGLET_AREA_M2 / WINGLET_H_M - TIP_CHORD_M, airfoil=WINGLET_AIRFOIL))
    return asb.Wing(name="right" if side > 0 else "left", symmetric=False,
                    xsecs=xsecs if side > 0 else xsecs[::-1])


def airplane(x_ref: float, de_twist_deg: float = 0.0, da_twist_deg: float = 0.0) -> asb.Airplane:
    """Wing + winglets about the reference x_ref (m aft of the root leading edge); elevator and
    aileron as the equivalent elevon twist (deg, > 0 more lift; aileron > 0 rolls right)."""
    return asb.Airplane(wings=[_half_wing(+1, de_twist_deg - da_twist_deg, x_ref),
                               _half_wing(-1, de_twist_deg + da_twist_deg, x_ref)],
                        xyz_ref=[0.0, 0.0, 0.0], s_ref=AREA_M2, c_ref=MAC_M, b_ref=SPAN_M)


def airplane_symmetric(x_ref: float) -> asb.Airplane:
    """The clean wing as one symmetric AeroSandbox wing (same sections as ``airplane``)."""
    w = _half_wing(+1, 0.0, x_ref)
    w.symmetric = True
    return asb.Airplane(wings=[w], xyz_ref=[0.0, 0.0, 0.0], s_ref=AREA_M2, c_ref=MAC_M, b_ref=SPAN_M)


def _op(alpha_deg, v=CRUISE_MPS, beta_deg=0.0):
    return asb.OperatingPoint(atmosphere=asb.Atmosphere(altitude=ALTITUDE_M), velocity=v, alpha=alpha_deg,
                              beta=beta_deg)


def _vlm(ap, alpha_deg, **deriv):
    v = asb.VortexLatticeMethod(ap, _op(alpha_deg), **VLM_RES)
    return v.run_with_stability_derivatives(**deriv) if deriv else v.run()


def elevon_section() -> dict:
    """Flap effectiveness of the MH 45 with a 20 % chord elevon (per rad of deflection)."""
    th = math.acos(1 - 2 * HINGE)
    tau_thin = (math.pi - th + math.sin(th)) / math.pi  # d alpha_0 / d delta
    cm_thin = -math.sin(th) * (1 - math.cos(th)) / 4  # d cm_c/4 / d delta
    re = _op(2.0).reynolds(MAC_M)
    d = 3.0
    res = {s: AIRFOIL.get_aero_from_neuralfoil(alpha=np.array([0.0, 2.0, 4.0]), Re=re, model_size="large",
                                               control_surfaces=[asb.ControlSurface(hinge_point=HINGE, deflection=s * d)])
           for s in (-1, 0, 1)}
    cl_a = (res[0]["CL"][2] - res[0]["CL"][0]) / math.radians(4.0)
    cl_d = (res[1]["CL"][1] - res[-1]["CL"][1]) / math.radians(2 * d)
    cd2 = (res[1]["CD"][1] - 2 * res[0]["CD"][1] + res[-1]["CD"][1]) / (2 * math.radians(d) ** 2)
    tau = float(cl_d / cl_a)
    return {"tau": tau, "tau_thin": tau_thin, "cm_delta": cm_thin * tau / tau_thin, "cd_delta2": float(cd2),
            "re": float(re)}


def cruise_cl() -> float:
    rho = asb.Atmosphere(altitude=ALTITUDE_M).density()
    return MASS_KG * G0_MPS2 / (0.5 * rho * CRUISE_MPS**2 * AREA_M2)


def neutral_point() -> tuple[float, float]:
    """Neutral point x (m, aft of the root leading edge) at the cruise CL, and that alpha (deg)."""
    ap = airplane(0.0)
    r0 = _vlm(ap, 0.0, alpha=True, beta=False, p=False, q=False, r=False)
    alpha = math.degrees((cruise_cl() - r0["CL"]) / r0["CLa"])
    r = _vlm(ap, alpha, alpha=True, beta=False, p=False, q=False, r=False)
    return float(r["x_np"]), alpha  # x_np is in the geometry frame: x_ref 0 = root leading edge


def derive() -> dict:
    x_np, alpha_cruise = neutral_point()
    x_cg = x_np - STATIC_MARGIN * MAC_M
    sec = elevon_section()
    ap = airplane(x_cg)

    # Linear part (vortex lattice): CL and Cm at alpha 0 and their slopes.
    lin = _vlm(ap, 0.0, alpha=True, beta=False, p=False, q=False, r=False)
    cl0, cla, cm0, cma = (float(lin[k]) for k in ("CL", "CLa", "Cm", "Cma"))

    # Lateral and rate derivatives against alpha.
    keys = ("CYb", "Clb", "Cnb", "CYp", "Clp", "Cnp", "CYr", "Clr", "Cnr", "CLq", "Cmq")
    deriv = {k: [] for k in keys}
    for a in ALPHA_DERIV_DEG:
        r = _vlm(ap, a, alpha=False, beta=True, p=True, q=True, r=True)
        for k in keys:
            deriv[k].append(float(r[k]))
    # Yaw damping: a flying wing's is mostly drag (the wing's and the winglets' section drag
    # growing on the advancing side) and winglet lift, which the inviscid lattice lacks (it gives
    # a third of it): Cn_r from the build-up, the lattice's kept for the record. Gryte et al. (2018)
    # met the same shortfall on the X8 (XFLR5's Cn_r times 6 to match flight).
    deriv["Cnr_vlm"] = deriv.pop("Cnr")
    deriv["Cnr"] = []
    for a in ALPHA_DERIV_DEG:
        r = asb.AeroBuildup(airplane_symmetric(x_cg), _op(a), model_size="large").run_with_stability_derivatives(
            alpha=False, beta=False, p=False, q=False, r=True)
        deriv["Cnr"].append(float(np.ravel(r["Cnr"])[0]))

    # Elevons: the twist equivalent in the lattice, plus the section moment for the elevator.
    dtw = 2.0  # deg of equivalent twist for the differences
    ctrl = {k: [] for k in ("CLde", "Cmde", "Clda", "Cnda", "CYda")}
    for a in ALPHA_DERIV_DEG:
        up, dn = _vlm(airplane(x_cg, de_twist_deg=dtw), a), _vlm(airplane(x_cg, de_twist_deg=-dtw), a)
        k = sec["tau"] / math.radians(2 * dtw)  # per rad of elevon
        ctrl["CLde"].append(float((up["CL"] - dn["CL"]) * k))
        ctrl["Cmde"].append(float((up["Cm"] - dn["Cm"]) * k + sec["cm_delta"] * _elevon_area_moment_fraction()))
        # da > 0 rolls right: right elevon up (less lift), left down.
        up, dn = _vlm(airplane(x_cg, da_twist_deg=dtw), a), _vlm(airplane(x_cg, da_twist_deg=-dtw), a)
        ctrl["Clda"].append(float((up["Cl"] - dn["Cl"]) * k))
        ctrl["Cnda"].append(float((up["Cn"] - dn["Cn"]) * k))
        ctrl["CYda"].append(float((up["CY"] - dn["CY"]) * k))

    # Viscous part (AeroBuildup, on the symmetric wing: it takes each wing's own span for the
    # induced drag) at each airspeed: drag, and the departures of lift and moment from their
    # low-alpha linear fit (stall). The build-up's lift line and the lattice's differ (viscous
    # zero-lift angle against the camber line's): its data are read at the build-up angle of
    # attack that gives the lattice's lift, so drag and stall follow CL, not alpha.
    alphas = np.array(ALPHA_TABLE_DEG, dtype=float)
    a_rad = np.radians(alphas)
    fine = np.arange(-24.0, 36.01, 0.5)
    ab_ap = airplane_symmetric(x_cg)
    cl_tab, cd_tab, cm_tab = [], [], []
    fit = (fine >= -2.0) & (fine <= 6.0)
    for v in AIRSPEEDS_MPS:
        r = asb.AeroBuildup(ab_ap, _op(fine, v=v), model_size="large").run()
        cl, cd, cm = (np.asarray(r[k], dtype=float).ravel() for k in ("CL", "CD", "Cm"))
        pl = np.polyfit(np.radians(fine[fit]), cl[fit], 1)
        pm = np.polyfit(np.radians(fine[fit]), cm[fit], 1)
        a_ab = np.degrees((cl0 + cla * a_rad - pl[1]) / pl[0])
        dev_cl = np.interp(a_ab, fine, cl - np.polyval(pl, np.radians(fine)))
        dev_cm = np.interp(a_ab, fine, cm - np.polyval(pm, np.radians(fine)))
        cl_tab.append(cl0 + cla * a_rad + _departure(alphas, dev_cl))
        cm_tab.append(cm0 + cma * a_rad + _departure(alphas, dev_cm))
        cd_tab.append(np.interp(a_ab, fine, cd) + CD_MISC + CD_FINISH)
    cl_tab, cd_tab, cm_tab = (np.array(t).T for t in (cl_tab, cd_tab, cm_tab))  # rows alpha, cols airspeed

    return {"x_np": x_np, "x_cg": x_cg, "alpha_cruise_deg": alpha_cruise, "cruise_cl": cruise_cl(),
            "section": sec, "CL0": cl0, "CLa": cla, "Cm0": cm0, "Cma": cma, "deriv": deriv, "ctrl": ctrl,
            "CD_de2": sec["cd_delta2"] * _elevon_span_fraction(),
            "alphas": alphas, "CL": cl_tab, "CD": cd_tab, "Cm": cm_tab}


def _departure(alphas: np.ndarray, dev: np.ndarray) -> np.ndarray:
    """The build-up's departure from its linear fit, outside the attached-flow range only.

    Inside LINEAR_RANGE_DEG the vortex-lattice line stands alone: NeuralFoil's MH 45 at
    Re 1-2e5 has laminar-bubble wiggles there (a 0.04 step of Cm between -2 and 0 deg) that no
    3-D wing shows. Outside, the departure counts from its value at the range's edge, so the
    tables are continuous.
    """
    lo, hi = LINEAR_RANGE_DEG
    d_lo, d_hi = np.interp(lo, alphas, dev), np.interp(hi, alphas, dev)
    return np.where(alphas > hi, dev - d_hi, np.where(alphas < lo, dev - d_lo, 0.0))


def _elevon_span_fraction() -> float:
    """Share of the wing area ahead of the elevons (for the section drag and moment)."""
    y0, y1 = ELEVON_Y0_M, SPAN_M / 2
    return 2 * (_chord(y0) + _chord(y1)) / 2 * (y1 - y0) / AREA_M2


def _elevon_area_moment_fraction() -> float:
    """2 int c^2 dy over the elevon span, over S c_ref: weight of a section cm increment in Cm."""
    y = np.linspace(ELEVON_Y0_M, SPAN_M / 2, 2001)
    c2 = np.array([_chord(v) ** 2 for v in y])
    return float(2 * np.sum((c2[1:] + c2[:-1]) / 2 * np.diff(y)) / (AREA_M2 * MAC_M))


def _flat_plate(alpha_deg: float, x_cg: float) -> tuple[float, float, float]:
    """Flat plate: normal force 1.2 sin(alpha), acting at mid chord of the MAC."""
    a = math.radians(alpha_deg)
    cn = 1.2 * math.sin(a)
    x_mac_le = (SPAN_M / 6) * (1 + 2 * TAPER) / (1 + TAPER) * math.tan(SWEEP_LE_RAD)
    return cn * math.cos(a), cn * math.sin(a) + 0.03, -cn * (x_mac_le + 0.5 * MAC_M - x_cg) / MAC_M


def _full_tables(d: dict):
    """Alpha rows from -90 to 90 deg: the derived range, blended into the flat plate by 30 deg."""
    rows = sorted(set(ALPHA_FAR_DEG) | set(float(a) for a in d["alphas"]))
    out = {k: [] for k in ("CL", "CD", "Cm")}
    for a in rows:
        fp = _flat_plate(a, d["x_cg"])
        inside = d["alphas"][0] <= a <= d["alphas"][-1]
        w = min(1.0, max(0.0, (abs(a) - 20.0) / 10.0)) if inside else 1.0
        for i, k in enumerate(("CL", "CD", "Cm")):
            if inside:
                j = int(np.argmin(np.abs(d["alphas"] - a)))
                val = (1 - w) * d[k][j] + w * fp[i]
            else:
                val = np.full(len(AIRSPEEDS_MPS), fp[i])
            out[k].append(val)
    return rows, {k: np.array(v) for k, v in out.items()}


def _g(x: float) -> str:
    s = f"{x:.4g}" if abs(x) >= 5e-6 else "0"
    return "0" if s in ("0", "-0") else s


def _table2(name_row: str, rows, cols, data, indent: str) -> str:
    lines = [f"{indent}<table>",
             f'{indent}  <independentVar lookup="row"> {name_row} </independentVar>',
             f'{indent}  <independentVar lookup="column"> velocities/vt-fps </independentVar>',
             f"{indent}  <tableData>",
             f"{indent}          " + " ".join(f"{c:>9s}" for c in (_g(v / FT) for v in cols))]
    for a, row in zip(rows, data):
        lines.append(f"{indent}    {_g(a):>5s} " + " ".join(f"{_g(v):>9s}" for v in row))
    lines += [f"{indent}  </tableData>", f"{indent}</table>"]
    return "\n".join(lines)


def _table1(values, indent: str) -> str:
    lines = [f"{indent}<table>",
             f'{indent}  <independentVar lookup="row"> aero/alpha-deg </independentVar>',
             f"{indent}  <tableData>"]
    for a, v in zip(ALPHA_DERIV_DEG, values):
        lines.append(f"{indent}    {_g(a):>5s} {_g(v):>9s}")
    lines += [f"{indent}  </tableData>", f"{indent}</table>"]
    return "\n".join(lines)


def _term(values, *props, indent="            ") -> str:
    inner = "".join(f"\n{indent}  <property> {p} </property>" for p in props)
    return f"{indent}<product>{inner}\n{_table1(values, indent + '  ')}\n{indent}</product>"


def render(d: dict) -> str:
    rows, tab = _full_tables(d)
    dv, ct = d["deriv"], d["ctrl"]
    i8 = "        "
    head = f"""<?xml version="1.0"?>
<!--
  wing15 aerodynamics, WRITTEN BY aircraft/derive_wing15.py (AeroSandbox {asb.__version__}): do not edit,
  re-run the script. Geometry and method: the script's docstring and aircraft/README.md.
  Moment reference = CG at x {d['x_cg']:.4f} m aft of the root leading edge (vortex-lattice neutral
  point {d['x_np']:.4f} m minus a {STATIC_MARGIN:.0%} static margin of the {MAC_M:.4f} m MAC).
  Forces in wind axes (lift, drag, side), moments in body axes; rates normalised with c/2V, b/2V.
  de > 0: elevons trailing edge down (nose down); da > 0: rolls right (right elevon up).
  Lift, drag and moment: rows alpha (deg), columns true airspeed (ft/s: {', '.join(_g(v) for v in AIRSPEEDS_MPS)} m/s).
  Stability and control derivatives (per rad): tables against alpha (they vary with CL).
-->
<aerodynamics>
    <!-- Elevon positions (trailing edge up positive) to de (trailing edge down) and da (roll right). -->
    <function name="aero/de-rad">
      <product>
        <value> -0.5 </value>
        <sum> <property> fcs/elevon-left-pos-rad </property> <property> fcs/elevon-right-pos-rad </property> </sum>
      </product>
    </function>
    <function name="aero/da-rad">
      <product>
        <value> 0.5 </value>
        <difference> <property> fcs/elevon-right-pos-rad </property> <property> fcs/elevon-left-pos-rad </property> </difference>
      </product>
    </function>
    <function name="aero/cl-basic">
{_table2("aero/alpha-deg", rows, AIRSPEEDS_MPS, tab["CL"], i8)}
    </function>
    <function name="aero/cl-static">
      <sum>
        <property> aero/cl-basic </property>
{_term(ct["CLde"], "aero/de-rad", indent=i8)}
      </sum>
    </function>
"""
    lift = f"""
    <axis name="LIFT">
      <function name="aero/force/lift">
        <product>
          <property> aero/qbar-psf </property>
          <property> metrics/Sw-sqft </property>
          <sum>
            <property> aero/cl-static </property>
{_term(dv["CLq"], "aero/ci2vel", "velocities/q-aero-rad_sec")}
          </sum>
        </product>
      </function>
    </axis>
"""
    drag = f"""
    <axis name="DRAG">
      <!-- Profile and induced drag (AeroBuildup) + {CD_MISC:.4f} off-wing parasitic + {CD_FINISH:.4f} surface finish; elevon deflection drag
           {d['CD_de2']:.4f} per rad^2 (NeuralFoil section, elevon-span share). -->
      <function name="aero/force/drag">
        <product>
          <property> aero/qbar-psf </property>
          <property> metrics/Sw-sqft </property>
          <sum>
{_table2("aero/alpha-deg", rows, AIRSPEEDS_MPS, tab["CD"], "            ")}
            <product> <value> {_g(d['CD_de2'])} </value> <property> aero/de-rad </property> <property> aero/de-rad </property> </product>
            <product> <value> {_g(d['CD_de2'])} </value> <property> aero/da-rad </property> <property> aero/da-rad </property> </product>
          </sum>
        </product>
      </function>
    </axis>
"""
    side = f"""
    <axis name="SIDE">
      <function name="aero/force/side">
        <product>
          <property> aero/qbar-psf </property>
          <property> metrics/Sw-sqft </property>
          <sum>
{_term(dv["CYb"], "aero/beta-rad")}
{_term(dv["CYp"], "aero/bi2vel", "velocities/p-aero-rad_sec")}
{_term(dv["CYr"], "aero/bi2vel", "velocities/r-aero-rad_sec")}
{_term(ct["CYda"], "aero/da-rad")}
          </sum>
        </product>
      </function>
    </axis>
"""

    def moment(axis, name, ref, terms):
        body = "\n".join(terms)
        return f"""
    <axis name="{axis}">
      <function name="aero/moment/{name}">
        <product>
          <property> aero/qbar-psf </property>
          <property> metrics/Sw-sqft </property>
          <property> {ref} </property>
          <sum>
{body}
          </sum>
        </product>
      </function>
    </axis>
"""
    roll = moment("ROLL", "roll", "metrics/bw-ft", [
        _term(dv["Clb"], "aero/beta-rad"), _term(dv["Clp"], "aero/bi2vel", "velocities/p-aero-rad_sec"),
        _term(dv["Clr"], "aero/bi2vel", "velocities/r-aero-rad_sec"), _term(ct["Clda"], "aero/da-rad")])
    pitch = moment("PITCH", "pitch", "metrics/cbarw-ft", [
        _table2("aero/alpha-deg", rows, AIRSPEEDS_MPS, tab["Cm"], "            "),
        _term(dv["Cmq"], "aero/ci2vel", "velocities/q-aero-rad_sec"), _term(ct["Cmde"], "aero/de-rad")])
    yaw = moment("YAW", "yaw", "metrics/bw-ft", [
        _term(dv["Cnb"], "aero/beta-rad"), _term(dv["Cnp"], "aero/bi2vel", "velocities/p-aero-rad_sec"),
        _term(dv["Cnr"], "aero/bi2vel", "velocities/r-aero-rad_sec"), _term(ct["Cnda"], "aero/da-rad")])
    return head + lift + drag + side + roll + pitch + yaw + "</aerodynamics>\n"


def summary(d: dict) -> str:
    i11 = ALPHA_DERIV_DEG.index(4.0)
    s = d["section"]
    lines = [f"neutral point x {d['x_np']:.4f} m, CG x {d['x_cg']:.4f} m (static margin {STATIC_MARGIN:.2f} MAC), "
             f"cruise CL {d['cruise_cl']:.3f} at alpha {d['alpha_cruise_deg']:.2f} deg",
             f"CL0 {d['CL0']:.4f}  CLa {d['CLa']:.4f}  Cm0 {d['Cm0']:.4f}  Cma {d['Cma']:.4f}  "
             f"Cm at CL 0 {d['Cm0'] - d['Cma'] / d['CLa'] * d['CL0']:.4f}",
             f"elevon section: tau {s['tau']:.3f} (thin airfoil {s['tau_thin']:.3f}), cm_delta {s['cm_delta']:.3f}, "
             f"cd_delta2 {s['cd_delta2']:.4f}, Re {s['re']:.3g}",
             "alpha (deg)   " + " ".join(f"{a:8.1f}" for a in ALPHA_DERIV_DEG)]
    for k, v in list(d["deriv"].items()) + list(d["ctrl"].items()):
        lines.append(f"{k:12s}  " + " ".join(f"{x:8.4f}" for x in v))
    j = int(np.argmax(d["CL"][:, 2]))
    lines.append(f"CLmax at 11 m/s {d['CL'][j, 2]:.3f} at alpha {d['alphas'][j]:.0f} deg; CD at alpha 4: "
                 f"{d['CD'][list(d['alphas']).index(4.0), 2]:.4f}; derivs at alpha 4: Cnr {d['deriv']['Cnr'][i11]:.4f}")
    return "\n".join(lines)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true", help="compare with the committed file, write nothing")
    ap.add_argument("--out", type=Path, default=OUT)
    args = ap.parse_args(argv)
    d = derive()
    text = render(d)
    record = sha256_record(text, args.out.name)
    if args.check:
        same = args.out.read_text() == text
        print("aero.xml is what the script writes" if same else "aero.xml differs from what the script writes")
        recorded = sha256_path(args.out).read_text() if sha256_path(args.out).exists() else None
        if recorded != record:
            print(f"{sha256_path(args.out).name} is not the SHA-256 of what the script writes")
        return 0 if same and recorded == record else 1
    tmp = args.out.with_suffix(".xml.tmp")
    tmp.write_text(text)
    tmp.replace(args.out)
    sha256_path(args.out).write_text(record)
    print(summary(d))
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""Derive wing15's aerodynamic coefficients from its geometry and write the JSBSim aerodynamics of the
default model, aircraft/wing15 (aircraft/wing15_zagi keeps the Zagi-based set it flew on before).

    pip install -e '.[derive]'
    python aircraft/derive_wing15.py            # writes aircraft/wing15/ (aero.xml, its SHA-256, wing15.xml)
    python aircraft/derive_wing15.py --family   # every member of the family of plausible wings (FAMILY)
    python aircraft/derive_wing15.py --member wing15_wl08 [--check]   # one member; --check: exit 1 if it differs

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
- AeroBuildup (NeuralFoil sections) gives the viscous part: the profile drag, the moment's
  departure from linear near the stall, at several airspeeds (Reynolds numbers). Beyond
  20 deg the tables blend into a flat plate by 30 deg.
- Issue 18: the maximum lift is Raymer's 0.9 clmax cos(sweep) on the MH 45's published clmax, past
  the stall the forces blend into the flat plate; the wing's own Cn_beta (DATCOM 5.1.2.1) is added to
  the lattice's; the derivative tables run to 30 deg through the lift; the elevons lose effectiveness
  at large throws (DATCOM K'); the section flap moment is thin-airfoil theory's; the winglet joint is
  untwisted (no mitre). The airframe's unknowns are a ``Geometry``; FAMILY lists the plausible wings.
- Parasitic drag not on the wing (pod, motor, antennas, horns, gaps) and the hand-built surface
  finish: the README's build-up items.

The CG (moment reference) is placed at the vortex-lattice neutral point minus the static margin.
Everything is deterministic: the committed aero.xml is byte for byte what this script writes.
"""

from __future__ import annotations

import argparse
import math
import sys
from dataclasses import dataclass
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
SPAN_M = 1.50  # the paper's; every member of the family keeps it
TAPER = 0.5
SWEEP_LE_RAD = math.radians(25.0)
WASHOUT_DEG = -3.0  # (E) tip twist, linear in span
ELEVON_RAMP_M = 0.03  # the flap edge is modelled as a 3 cm twist ramp
WINGLET_SWEEP_RAD = math.radians(35.0)  # (E)

# --- flight condition for the derivation ---
ALTITUDE_M = 250.0  # the runs fly 100 m over a 150 m origin
CRUISE_MPS = 11.0
CD_MISC = 0.0035 + 0.0040 + 0.0020 + 0.0015 + 0.0060  # README build-up items off the wing
# (E) finish of a hand-built foam wing (tape, spar line, waviness) over NeuralFoil's smooth MH 45
# (n_crit 9): the README's earlier build-up put the section at 0.018 against 0.0125 smooth.
CD_FINISH = 0.0055

# --- maximum lift and stall (issue 18; aircraft/README.md "Maximum lift and the stall") ---
# Raymer, Aircraft Design: A Conceptual Approach, ch. 12 (clean maximum lift of a high-aspect-ratio
# wing): CLmax = 0.9 clmax cos(sweep of the quarter-chord line); alpha at CLmax = CLmax / CL_alpha +
# the zero-lift angle + the DATCOM increment for the nonlinear part of the lift curve.
CLMAX_RAYMER_FACTOR = 0.9
# (E) the published MH 45 polars put the section clmax at 1.0-1.1 at Re 1-1.7e5 (Hepperle, MH 45 on
# mh-aerotools.de, "Airfoils for flying wings"); NeuralFoil's is 1.17-1.21 there. The section clmax is
# NeuralFoil's Reynolds-number trend scaled to 1.05 (the band's middle) at Re 1.35e5 (the band's middle).
SECTION_CLMAX_REF = 1.05
SECTION_CLMAX_REF_RE = 1.35e5
DALPHA_CLMAX_DEG = 2.0  # (E) DATCOM's increment of alpha at CLmax for 25 deg of leading-edge sweep
POST_STALL_WIDTH_DEG = 6.0  # (E) past the stall the wing's forces blend into a flat plate's over this width

# --- the wing's own directional stability, which the lattice (wakes fixed to the body) leaves out ---
# USAF DATCOM 5.1.2.1 (wing contribution to Cn_beta, per rad, per CL^2), x_bar the aerodynamic centre
# aft of the CG over the MAC.

# --- large-throw loss of the elevons (plain flap): DATCOM 6.1.1.1's empirical correction K' of the
# linear flap effectiveness at large deflections, 20 % chord: 1 to 10 deg, about 0.75 at 20 deg. (E) the
# points between and past 20 deg are read as a smooth curve through those. Effective deflection =
# deflection x K'(deflection), per elevon.
FLAP_KPRIME = ((0.0, 1.0), (10.0, 1.0), (15.0, 0.88), (20.0, 0.75), (25.0, 0.66), (30.0, 0.58))

# Uniform spanwise spacing: AeroSandbox's default cosine spacing crowds each segment's ends with panels of a
# fraction of a millimetre at the 1 cm strip before the winglet joint, where the lattice went ill-conditioned
# (the 0.363 m^2 member's elevator effectiveness at 0 deg alpha came out -32 per rad of twist against +3.5).
VLM_RES = dict(spanwise_resolution=8, chordwise_resolution=8, spanwise_spacing_function=np.linspace)
ALPHA_DERIV_DEG = (-4.0, 0.0, 4.0, 8.0, 12.0)  # where the lattice is run for the lateral derivatives
# rows of the derivative tables in aero.xml: past the stall, so that JSBSim holds no value of attached
# flow beyond the table's end (above 30 deg it holds the 30 deg row, a flat plate's CL)
DERIV_ROWS_DEG = (-8.0, -4.0, 0.0, 2.0, 4.0, 6.0, 8.0, 10.0, 12.0, 14.0, 16.0, 18.0, 20.0, 25.0, 30.0)
ALPHA_TABLE_DEG = tuple(range(-16, 26, 2))
LINEAR_RANGE_DEG = (-4.0, 8.0)  # attached flow: the vortex-lattice lines alone
ALPHA_FAR_DEG = (-90.0, -60.0, -40.0, -30.0, 30.0, 40.0, 60.0, 90.0)
AIRSPEEDS_MPS = (7.0, 9.0, 11.0, 13.0, 15.0, 18.0)
FT = 0.3048

AIRFOIL = asb.Airfoil("mh45")
WINGLET_AIRFOIL = asb.Airfoil("naca0008")


@dataclass(frozen=True)
class Geometry:
    """The unknowns of the airframe (the paper gives the span, the section and the parts, not these).

    Defaults are the central wing, aircraft/wing15; aircraft/README.md ("A family of plausible wings")
    gives each one's plausible range and its source. Everything else (span, taper, sweep, washout,
    section, the parts' masses but the airframe's) is fixed.
    """

    name: str = "wing15"
    area_m2: float = 0.33  # (E) middle of the reference's 0.30-0.40 m^2
    winglet_h_m: float = 0.12  # (E)
    winglet_area_m2: float = 0.015  # (E) each
    elevon_chord: float = 0.20  # (E) fraction of the local chord
    elevon_y0_m: float = 0.15  # (E) inner edge: the 8 in pusher propeller turns between the elevons
    mass_kg: float = 0.799  # 3S1P, the README's build-up (the airframe's 520 g the unknown part)
    static_margin: float = 0.07  # (E) middle of the 5-10 % of small reflexed flying wings
    note: str = "the central wing"

    @property
    def root_chord_m(self) -> float:
        return 2 * self.area_m2 / (SPAN_M * (1 + TAPER))

    @property
    def tip_chord_m(self) -> float:
        return TAPER * self.root_chord_m

    @property
    def mac_m(self) -> float:
        return 2.0 / 3.0 * self.root_chord_m * (1 + TAPER + TAPER**2) / (1 + TAPER)

    @property
    def hinge(self) -> float:
        return 1.0 - self.elevon_chord

    @property
    def aspect_ratio(self) -> float:
        return SPAN_M**2 / self.area_m2

    @property
    def sweep_c4_rad(self) -> float:
        return math.atan(math.tan(SWEEP_LE_RAD) - self.root_chord_m * (1 - TAPER) / (2 * SPAN_M))

    def chord(self, y: float) -> float:
        return self.root_chord_m * (1 - (1 - TAPER) * abs(y) / (SPAN_M / 2))


CENTRAL = Geometry()
# the central wing's constants, as other code and tests name them
AREA_M2 = CENTRAL.area_m2
ROOT_CHORD_M = CENTRAL.root_chord_m
TIP_CHORD_M = CENTRAL.tip_chord_m
MAC_M = CENTRAL.mac_m
STATIC_MARGIN = CENTRAL.static_margin

# The family of plausible wings (issue 18): each unknown to the ends of its plausible range, one at a
# time, the wing loading's two ends together (area and mass), the elevons' two ends together (chord and
# span). Ranges and sources: aircraft/README.md.
FAMILY = (
    CENTRAL,
    Geometry(name="wing15_wl08", winglet_h_m=0.08, winglet_area_m2=0.010, note="small winglets"),
    Geometry(name="wing15_wl20", winglet_h_m=0.20, winglet_area_m2=0.025, note="large winglets"),
    Geometry(name="wing15_elsmall", elevon_chord=0.15, elevon_y0_m=0.22, note="small elevons"),
    Geometry(name="wing15_ellarge", elevon_chord=0.25, elevon_y0_m=0.10, note="large elevons"),
    Geometry(name="wing15_light", area_m2=0.363, mass_kg=0.70, note="light, large wing (low wing loading)"),
    Geometry(name="wing15_heavy", area_m2=0.297, mass_kg=0.90, note="heavy, small wing (high wing loading)"),
    Geometry(name="wing15_sm05", static_margin=0.05, note="CG aft: 5 % margin"),
    Geometry(name="wing15_sm10", static_margin=0.10, note="CG forward: 10 % margin"),
)
MEMBERS = {g.name: g for g in FAMILY}


WINGLET_JOINT_EDGE_M = 0.01  # the wing's last strip before the winglet: where the joint's twist axis turns


def _wing_sections(g: Geometry, flap_twist_deg: float, x0: float, side: int) -> list:
    """The wing's sections out to the winglet joint, the joint itself untwisted.

    AeroSandbox twists a section about its local spanwise axis, which at a section between two panels
    is the bisector of their directions: at the wing-winglet joint a 45 degree mitre. Twisted there, the
    tip's 3 deg of washout acted as 3 / sqrt(2) = 2.1 deg of pitch and toed the winglet by as much (issue
    18). The washout and the elevon's twist now end 1 cm inboard of the joint (a section whose axis is the
    wing's own) and the joint section has no twist: the wing carries its washout to 0.74 m, the winglet
    has no toe, and the circulation stays continuous round the corner (the winglet as a surface of its
    own shed the wing's tip vortex along its root and turned Cn_beta of the 0.20 m winglet negative from
    8 deg).
    """
    out = []
    y_edge = SPAN_M / 2 - WINGLET_JOINT_EDGE_M
    for y, flap in ((0.0, 0.0), (g.elevon_y0_m - ELEVON_RAMP_M, 0.0), (g.elevon_y0_m, 1.0), (y_edge, 1.0)):
        out.append(asb.WingXSec(xyz_le=[y * math.tan(SWEEP_LE_RAD) - x0, side * y, 0.0], chord=g.chord(y),
                                twist=WASHOUT_DEG * y / (SPAN_M / 2) + flap * flap_twist_deg, airfoil=AIRFOIL))
    y = SPAN_M / 2
    out.append(asb.WingXSec(xyz_le=[y * math.tan(SWEEP_LE_RAD) - x0, side * y, 0.0], chord=g.chord(y), twist=0.0,
                            airfoil=AIRFOIL))
    return out


def _winglet_top(g: Geometry, x0: float, side: int):
    x_tip = SPAN_M / 2 * math.tan(SWEEP_LE_RAD)
    return asb.WingXSec(xyz_le=[x_tip + g.winglet_h_m * math.tan(WINGLET_SWEEP_RAD) - x0, side * SPAN_M / 2,
                                g.winglet_h_m],
                        chord=2 * g.winglet_area_m2 / g.winglet_h_m - g.tip_chord_m, airfoil=WINGLET_AIRFOIL)


def _half_wing(g: Geometry, side: int, flap_twist_deg: float, x0: float) -> asb.Wing:
    """One half wing (side +1 right, -1 left) with its winglet; the elevon as a twist increment.

    Geometry x is shifted by -x0 (the moment reference at the origin: AeroSandbox rotates the
    flow about the geometry origin for the rate derivatives). The left half lists its sections
    from the winglet inwards: AeroSandbox orients panels and twist axes by the section order, and
    only with +y ordering does the pair reproduce its own symmetric wing.
    """
    xsecs = _wing_sections(g, flap_twist_deg, x0, side) + [_winglet_top(g, x0, side)]
    return asb.Wing(name="right" if side > 0 else "left", symmetric=False,
                    xsecs=xsecs if side > 0 else xsecs[::-1])


def airplane(x_ref: float, de_twist_deg: float = 0.0, da_twist_deg: float = 0.0,
             g: Geometry = CENTRAL) -> asb.Airplane:
    """Wing + winglets about the reference x_ref (m aft of the root leading edge); elevator and
    aileron as the equivalent elevon twist (deg, > 0 more lift; aileron > 0 rolls right)."""
    return asb.Airplane(wings=[_half_wing(g, +1, de_twist_deg - da_twist_deg, x_ref),
                               _half_wing(g, -1, de_twist_deg + da_twist_deg, x_ref)],
                        xyz_ref=[0.0, 0.0, 0.0], s_ref=g.area_m2, c_ref=g.mac_m, b_ref=SPAN_M)


def airplane_symmetric(x_ref: float, g: Geometry = CENTRAL) -> asb.Airplane:
    """The clean wing as one symmetric AeroSandbox wing (same sections as ``airplane``)."""
    w = _half_wing(g, +1, 0.0, x_ref)
    w.symmetric = True
    return asb.Airplane(wings=[w], xyz_ref=[0.0, 0.0, 0.0], s_ref=g.area_m2, c_ref=g.mac_m, b_ref=SPAN_M)


def _op(alpha_deg, v=CRUISE_MPS, beta_deg=0.0):
    return asb.OperatingPoint(atmosphere=asb.Atmosphere(altitude=ALTITUDE_M), velocity=v, alpha=alpha_deg,
                              beta=beta_deg)


def _vlm(ap, alpha_deg, **deriv):
    v = asb.VortexLatticeMethod(ap, _op(alpha_deg), **VLM_RES)
    return v.run_with_stability_derivatives(**deriv) if deriv else v.run()


def thin_airfoil_flap(hinge: float) -> tuple[float, float]:
    """Thin-airfoil theory of a plain flap hinged at x/c = hinge, per rad of deflection (down > 0).

    theta_h = arccos(1 - 2 hinge) (x/c = (1 - cos theta) / 2); the flap's zero-lift-angle shift
    tau = (pi - theta_h + sin theta_h) / pi and its quarter-chord moment
    dcm/ddelta = (pi / 4) (A2 - A1) = -(1/2) sin theta_h (1 - cos theta_h). Issue 18: the moment was
    written with 1/4, half of this.
    """
    th = math.acos(1 - 2 * hinge)
    return (math.pi - th + math.sin(th)) / math.pi, -0.5 * math.sin(th) * (1 - math.cos(th))


def elevon_section(g: Geometry = CENTRAL) -> dict:
    """Flap effectiveness of the MH 45 with the elevon's chord (per rad of deflection)."""
    tau_thin, cm_thin = thin_airfoil_flap(g.hinge)
    re = _op(2.0).reynolds(g.mac_m)
    d = 3.0
    res = {s: AIRFOIL.get_aero_from_neuralfoil(alpha=np.array([0.0, 2.0, 4.0]), Re=re, model_size="large",
                                               control_surfaces=[asb.ControlSurface(hinge_point=g.hinge,
                                                                                    deflection=s * d)])
           for s in (-1, 0, 1)}
    cl_a = (res[0]["CL"][2] - res[0]["CL"][0]) / math.radians(4.0)
    cl_d = (res[1]["CL"][1] - res[-1]["CL"][1]) / math.radians(2 * d)
    cd2 = (res[1]["CD"][1] - 2 * res[0]["CD"][1] + res[-1]["CD"][1]) / (2 * math.radians(d) ** 2)
    tau = float(cl_d / cl_a)
    return {"tau": tau, "tau_thin": tau_thin, "cm_thin": cm_thin, "cm_delta": cm_thin * tau / tau_thin,
            "cd_delta2": float(cd2), "re": float(re)}


def section_clmax(re: float) -> float:
    """The MH 45's clmax at this Reynolds number: NeuralFoil's trend, scaled to the published level."""
    a = np.arange(4.0, 20.01, 0.25)

    def nf(r):
        return float(np.max(np.asarray(AIRFOIL.get_aero_from_neuralfoil(alpha=a, Re=r, model_size="large")["CL"])))

    return SECTION_CLMAX_REF * nf(re) / nf(SECTION_CLMAX_REF_RE)


def raymer_clmax(g: Geometry, v_mps: float) -> float:
    return CLMAX_RAYMER_FACTOR * section_clmax(_op(0.0, v=v_mps).reynolds(g.mac_m)) * math.cos(g.sweep_c4_rad)


def datcom_cn_beta_per_cl2(g: Geometry) -> float:
    """USAF DATCOM 5.1.2.1, the wing's own Cn_beta / CL^2 (per rad), x_bar = static margin (a.c. aft of CG)."""
    a, lam, xb = g.aspect_ratio, g.sweep_c4_rad, g.static_margin
    c, s, t = math.cos(lam), math.sin(lam), math.tan(lam)
    return 1 / (4 * math.pi * a) - t / (math.pi * a * (a + 4 * c)) * (c - a / 2 - a * a / (8 * c) + 6 * xb * s / a)


def cruise_cl(g: Geometry = CENTRAL) -> float:
    rho = asb.Atmosphere(altitude=ALTITUDE_M).density()
    return g.mass_kg * G0_MPS2 / (0.5 * rho * CRUISE_MPS**2 * g.area_m2)


def neutral_point(g: Geometry = CENTRAL) -> tuple[float, float]:
    """Neutral point x (m, aft of the root leading edge) at the cruise CL, and that alpha (deg)."""
    ap = airplane(0.0, g=g)
    r0 = _vlm(ap, 0.0, alpha=True, beta=False, p=False, q=False, r=False)
    alpha = math.degrees((cruise_cl(g) - r0["CL"]) / r0["CLa"])
    r = _vlm(ap, alpha, alpha=True, beta=False, p=False, q=False, r=False)
    return float(r["x_np"]), alpha  # x_np is in the geometry frame: x_ref 0 = root leading edge


def stall_lift(alphas: np.ndarray, cl_lin: np.ndarray, cla: float, clmax: float) -> tuple[np.ndarray, float, float]:
    """Lift with the Raymer maximum: the linear line, a parabolic top that reaches CLmax with zero slope
    DALPHA_CLMAX_DEG past the line's crossing of CLmax (slope and value continuous where it leaves the
    line, 2 DALPHA_CLMAX_DEG earlier), and past the stall a blend into the flat plate (``_post_stall``).
    Returns the lift, alpha at CLmax (deg) and where the top leaves the line (deg); rows below the top's
    start keep the line."""
    a_cross = float(np.interp(clmax, cl_lin, alphas))
    a_s = a_cross + DALPHA_CLMAX_DEG
    a_b = a_s - 2 * DALPHA_CLMAX_DEG
    k = cla / math.radians(2 * DALPHA_CLMAX_DEG)  # CL = CLmax - k (a_s - a)^2 / 2, in rad
    top = clmax - 0.5 * k * np.radians(a_s - alphas) ** 2
    return np.where(alphas <= a_b, cl_lin, np.where(alphas <= a_s, top, clmax)), a_s, a_b


def _post_stall_weight(alphas: np.ndarray, a_s: float) -> np.ndarray:
    """Share of the attached-flow value past the stall: 1 up to alpha_stall, exp(-((a - a_s) / w)^2) on."""
    return np.where(alphas <= a_s, 1.0, np.exp(-((alphas - a_s) / POST_STALL_WIDTH_DEG) ** 2))


def derive(g: Geometry = CENTRAL) -> dict:
    x_np, alpha_cruise = neutral_point(g)
    x_cg = x_np - g.static_margin * g.mac_m
    sec = elevon_section(g)
    ap = airplane(x_cg, g=g)

    # Linear part (vortex lattice): CL and Cm at alpha 0 and their slopes.
    lin = _vlm(ap, 0.0, alpha=True, beta=False, p=False, q=False, r=False)
    cl0, cla, cm0, cma = (float(lin[k]) for k in ("CL", "CLa", "Cm", "Cma"))

    # Lateral and rate derivatives at the lattice's alphas.
    keys = ("CYb", "Clb", "Cnb", "CYp", "Clp", "Cnp", "CYr", "Clr", "Cnr", "CLq", "Cmq")
    at = {k: [] for k in keys}
    for a in ALPHA_DERIV_DEG:
        r = _vlm(ap, a, alpha=False, beta=True, p=True, q=True, r=True)
        for k in keys:
            at[k].append(float(r[k]))
    # Yaw damping: a flying wing's is mostly drag (the wing's and the winglets' section drag
    # growing on the advancing side) and winglet lift, which the inviscid lattice lacks (it gives
    # a third of it): Cn_r from the build-up, the lattice's kept for the record. Gryte et al. (2018)
    # met the same shortfall on the X8 (XFLR5's Cn_r times 6 to match flight).
    at["Cnr_vlm"] = at.pop("Cnr")
    at["Cnr"] = []
    for a in ALPHA_DERIV_DEG:
        r = asb.AeroBuildup(airplane_symmetric(x_cg, g), _op(a), model_size="large").run_with_stability_derivatives(
            alpha=False, beta=False, p=False, q=False, r=True)
        at["Cnr"].append(float(np.ravel(r["Cnr"])[0]))

    # Elevons: the twist equivalent in the lattice, plus the section moment for the elevator.
    dtw = 2.0  # deg of equivalent twist for the differences
    ctrl_at = {k: [] for k in ("CLde", "Cmde", "Clda", "Cnda", "CYda")}
    for a in ALPHA_DERIV_DEG:
        up, dn = _vlm(airplane(x_cg, de_twist_deg=dtw, g=g), a), _vlm(airplane(x_cg, de_twist_deg=-dtw, g=g), a)
        k = sec["tau"] / math.radians(2 * dtw)  # per rad of elevon
        ctrl_at["CLde"].append(float((up["CL"] - dn["CL"]) * k))
        ctrl_at["Cmde"].append(float((up["Cm"] - dn["Cm"]) * k + sec["cm_delta"] * _elevon_area_moment_fraction(g)))
        # da > 0 rolls right: right elevon up (less lift), left down.
        up, dn = _vlm(airplane(x_cg, da_twist_deg=dtw, g=g), a), _vlm(airplane(x_cg, da_twist_deg=-dtw, g=g), a)
        ctrl_at["Clda"].append(float((up["Cl"] - dn["Cl"]) * k))
        ctrl_at["Cnda"].append(float((up["Cn"] - dn["Cn"]) * k))
        ctrl_at["CYda"].append(float((up["CY"] - dn["CY"]) * k))

    # Viscous part (AeroBuildup, on the symmetric wing: it takes each wing's own span for the
    # induced drag) at each airspeed: drag, and the departures of lift and moment from their
    # low-alpha linear fit (stall). The build-up's lift line and the lattice's differ (viscous
    # zero-lift angle against the camber line's): its data are read at the build-up angle of
    # attack that gives the lattice's lift, so drag and moment follow CL, not alpha. The maximum
    # lift is Raymer's (above), not the build-up's: past the stall the forces blend into a flat plate.
    alphas = np.array(ALPHA_TABLE_DEG, dtype=float)
    a_rad = np.radians(alphas)
    fine = np.arange(-24.0, 36.01, 0.5)
    ab_ap = airplane_symmetric(x_cg, g)
    cl_tab, cd_tab, cm_tab, clmax, a_stall = [], [], [], [], []
    fit = (fine >= -2.0) & (fine <= 6.0)
    cl_lin = cl0 + cla * a_rad
    for v in AIRSPEEDS_MPS:
        r = asb.AeroBuildup(ab_ap, _op(fine, v=v), model_size="large").run()
        cl, cd, cm = (np.asarray(r[k], dtype=float).ravel() for k in ("CL", "CD", "Cm"))
        pl = np.polyfit(np.radians(fine[fit]), cl[fit], 1)
        pm = np.polyfit(np.radians(fine[fit]), cm[fit], 1)
        a_ab = np.degrees((cl_lin - pl[1]) / pl[0])
        dev_cl = np.interp(a_ab, fine, cl - np.polyval(pl, np.radians(fine)))
        dev_cm = np.interp(a_ab, fine, cm - np.polyval(pm, np.radians(fine)))
        cmax = raymer_clmax(g, v)
        lift, a_s, _ = stall_lift(alphas, cl_lin, cla, cmax)
        w = _post_stall_weight(alphas, a_s)
        fp = np.array([_flat_plate(a, x_cg, g) for a in alphas])
        lift = np.where(alphas < 0, cl_lin + _departure(alphas, dev_cl), w * lift + (1 - w) * fp[:, 0])
        cm_att = cm0 + cma * a_rad + _departure(alphas, dev_cm)
        cd_att = np.interp(a_ab, fine, cd) + CD_MISC + CD_FINISH
        cl_tab.append(lift)
        cm_tab.append(np.where(alphas < 0, cm_att, w * cm_att + (1 - w) * fp[:, 2]))
        cd_tab.append(np.where(alphas < 0, cd_att, w * cd_att + (1 - w) * fp[:, 1]))
        clmax.append(cmax)
        a_stall.append(a_s)
    cl_tab, cd_tab, cm_tab = (np.array(t).T for t in (cl_tab, cd_tab, cm_tab))  # rows alpha, cols airspeed

    # The derivative tables against alpha through the lift: the lattice gives each derivative at its
    # alphas on the linear lift line; a row of the table takes the value at the lift the wing has at
    # that alpha (11 m/s column), so past the stall they follow the lift down instead of the line up.
    i11 = AIRSPEEDS_MPS.index(CRUISE_MPS)
    rows = np.array(DERIV_ROWS_DEG)
    cl_rows = np.interp(rows, alphas, cl_tab[:, i11])
    cl_pts = cl0 + cla * np.radians(np.array(ALPHA_DERIV_DEG))
    datcom = datcom_cn_beta_per_cl2(g)

    def through_lift(vals):
        return [float(v) for v in np.interp(cl_rows, cl_pts, np.asarray(vals))]

    deriv = {k: through_lift(v) for k, v in at.items()}
    deriv["Cnb_vlm"] = deriv["Cnb"]
    deriv["Cnb"] = [c + datcom * cl * cl for c, cl in zip(deriv["Cnb_vlm"], cl_rows)]
    ctrl = {k: through_lift(v) for k, v in ctrl_at.items()}

    return {"geometry": g, "x_np": x_np, "x_cg": x_cg, "alpha_cruise_deg": alpha_cruise, "cruise_cl": cruise_cl(g),
            "section": sec, "CL0": cl0, "CLa": cla, "Cm0": cm0, "Cma": cma, "deriv": deriv, "ctrl": ctrl,
            "lattice": {**at, **ctrl_at}, "cn_beta_datcom_per_cl2": datcom, "deriv_rows_deg": rows,
            "deriv_rows_cl": cl_rows, "CD_de2": sec["cd_delta2"] * _elevon_span_fraction(g),
            "clmax": np.array(clmax), "alpha_stall_deg": np.array(a_stall),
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


def _elevon_span_fraction(g: Geometry = CENTRAL) -> float:
    """Share of the wing area ahead of the elevons (for the section drag and moment)."""
    y0, y1 = g.elevon_y0_m, SPAN_M / 2
    return 2 * (g.chord(y0) + g.chord(y1)) / 2 * (y1 - y0) / g.area_m2


def _elevon_area_moment_fraction(g: Geometry = CENTRAL) -> float:
    """2 int c^2 dy over the elevon span, over S c_ref: weight of a section cm increment in Cm."""
    y = np.linspace(g.elevon_y0_m, SPAN_M / 2, 2001)
    c2 = np.array([g.chord(v) ** 2 for v in y])
    return float(2 * np.sum((c2[1:] + c2[:-1]) / 2 * np.diff(y)) / (g.area_m2 * g.mac_m))


def _flat_plate(alpha_deg: float, x_cg: float, g: Geometry = CENTRAL) -> tuple[float, float, float]:
    """Flat plate: normal force 1.2 sin(alpha), acting at mid chord of the MAC."""
    a = math.radians(alpha_deg)
    cn = 1.2 * math.sin(a)
    x_mac_le = (SPAN_M / 6) * (1 + 2 * TAPER) / (1 + TAPER) * math.tan(SWEEP_LE_RAD)
    return cn * math.cos(a), cn * math.sin(a) + 0.03, -cn * (x_mac_le + 0.5 * g.mac_m - x_cg) / g.mac_m


def _full_tables(d: dict):
    """Alpha rows from -90 to 90 deg: the derived range, blended into the flat plate by 30 deg."""
    g = d["geometry"]
    rows = sorted(set(ALPHA_FAR_DEG) | set(float(a) for a in d["alphas"]))
    out = {k: [] for k in ("CL", "CD", "Cm")}
    for a in rows:
        fp = _flat_plate(a, d["x_cg"], g)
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
    for a, v in zip(DERIV_ROWS_DEG, values):
        lines.append(f"{indent}    {_g(a):>5s} {_g(v):>9s}")
    lines += [f"{indent}  </tableData>", f"{indent}</table>"]
    return "\n".join(lines)


def _term(values, *props, indent="            ") -> str:
    inner = "".join(f"\n{indent}  <property> {p} </property>" for p in props)
    return f"{indent}<product>{inner}\n{_table1(values, indent + '  ')}\n{indent}</product>"


def _effective_deflections() -> str:
    """Each elevon's effective deflection (DATCOM K', large-throw loss) and the de, da made of them."""
    pts = sorted({(s * a, s * a * k) for a, k in FLAP_KPRIME for s in (-1, 1)})
    lines = []
    for side in ("left", "right"):
        rows = "\n".join(f"              {_g(math.radians(a)):>9s} {_g(math.radians(e)):>9s}" for a, e in pts)
        lines.append(f"""    <function name="aero/elevon-{side}-eff-rad">
      <table>
        <independentVar lookup="row"> fcs/elevon-{side}-pos-rad </independentVar>
        <tableData>
{rows}
        </tableData>
      </table>
    </function>""")
    lines.append("""    <!-- Lift, moments and side force take the effective deflections; the deflection drag the geometric ones. -->
    <function name="aero/de-eff-rad">
      <product>
        <value> -0.5 </value>
        <sum> <property> aero/elevon-left-eff-rad </property> <property> aero/elevon-right-eff-rad </property> </sum>
      </product>
    </function>
    <function name="aero/da-eff-rad">
      <product>
        <value> 0.5 </value>
        <difference> <property> aero/elevon-right-eff-rad </property> <property> aero/elevon-left-eff-rad </property> </difference>
      </product>
    </function>""")
    return "\n".join(lines)


def render(d: dict) -> str:
    g = d["geometry"]
    rows, tab = _full_tables(d)
    dv, ct = d["deriv"], d["ctrl"]
    i8 = "        "
    head = f"""<?xml version="1.0"?>
<!--
  {g.name} aerodynamics, WRITTEN BY aircraft/derive_wing15.py (AeroSandbox {asb.__version__}): do not edit,
  re-run the script. Geometry and method: the script's docstring and aircraft/README.md.
  Geometry: {_geometry_line(g)}.
  Moment reference = CG at x {d['x_cg']:.4f} m aft of the root leading edge (vortex-lattice neutral
  point {d['x_np']:.4f} m minus a {g.static_margin:.0%} static margin of the {g.mac_m:.4f} m MAC).
  Forces in wind axes (lift, drag, side), moments in body axes; rates normalised with c/2V, b/2V.
  de > 0: elevons trailing edge down (nose down); da > 0: rolls right (right elevon up).
  Lift, drag and moment: rows alpha (deg), columns true airspeed (ft/s: {', '.join(_g(v) for v in AIRSPEEDS_MPS)} m/s).
  Stability and control derivatives (per rad): tables against alpha, through the lift (they vary with CL).
  de, da in the lift, moment and side terms: effective deflections (large-throw loss, DATCOM K').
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
{_effective_deflections()}
    <function name="aero/cl-basic">
{_table2("aero/alpha-deg", rows, AIRSPEEDS_MPS, tab["CL"], i8)}
    </function>
    <function name="aero/cl-static">
      <sum>
        <property> aero/cl-basic </property>
{_term(ct["CLde"], "aero/de-eff-rad", indent=i8)}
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
{_term(ct["CYda"], "aero/da-eff-rad")}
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
        _term(dv["Clr"], "aero/bi2vel", "velocities/r-aero-rad_sec"), _term(ct["Clda"], "aero/da-eff-rad")])
    pitch = moment("PITCH", "pitch", "metrics/cbarw-ft", [
        _table2("aero/alpha-deg", rows, AIRSPEEDS_MPS, tab["Cm"], "            "),
        _term(dv["Cmq"], "aero/ci2vel", "velocities/q-aero-rad_sec"), _term(ct["Cmde"], "aero/de-eff-rad")])
    yaw = moment("YAW", "yaw", "metrics/bw-ft", [
        _term(dv["Cnb"], "aero/beta-rad"), _term(dv["Cnp"], "aero/bi2vel", "velocities/p-aero-rad_sec"),
        _term(dv["Cnr"], "aero/bi2vel", "velocities/r-aero-rad_sec"), _term(ct["Cnda"], "aero/da-eff-rad")])
    return head + lift + drag + side + roll + pitch + yaw + "</aerodynamics>\n"


def _geometry_line(g: Geometry) -> str:
    return (f"S {g.area_m2:.4g} m^2, winglets {g.winglet_h_m:.3g} m / {g.winglet_area_m2:.3g} m^2, elevons "
            f"{g.elevon_chord:.0%} chord from {g.elevon_y0_m:.3g} m, {g.mass_kg:.3g} kg (3S1P), margin {g.static_margin:.0%}")


# --- mass properties (aircraft/README.md, "Mass and inertia"): the component build-up ---
# (mass kg, x m aft of the root leading edge as a function of the root chord, y, z); the airframe's mass
# is what the total leaves, spread uniformly over the planform; the pack is placed to put the CG on x_cg.
PACK_KG = 0.150


def _parts(g: Geometry) -> list[tuple[float, tuple[float, float, float]]]:
    cr = g.root_chord_m
    servo_x = 0.30 * math.tan(SWEEP_LE_RAD) + 0.6 * g.chord(0.30)
    return [(0.040, (cr + 0.03, 0, 0)), (0.014, (cr + 0.05, 0, 0)), (0.005, (cr - 0.04, 0, 0)),
            (0.0125, (servo_x, -0.30, 0)), (0.0125, (servo_x, 0.30, 0)), (0.035, (0.06, 0, 0.01)),
            (0.010, (0.12, 0, 0))]


def mass_build_up(g: Geometry, x_cg: float) -> dict:
    """Mass, pack position and inertia about the CG of the build-up with its CG on x_cg."""
    ny, nx = 300, 60
    ys = (np.arange(ny) + 0.5) / ny * SPAN_M - SPAN_M / 2
    pts, ws = [], []
    for y in ys:
        c = g.chord(y)
        for x in abs(y) * math.tan(SWEEP_LE_RAD) + (np.arange(nx) + 0.5) / nx * c:
            pts.append((x, y, 0.0))
            ws.append(c)
    parts = _parts(g)
    airframe = g.mass_kg - PACK_KG - sum(m for m, _ in parts)
    pts, ws = np.array(pts), np.array(ws)
    ws = ws / ws.sum() * airframe
    pts = np.vstack([pts] + [np.array(p, dtype=float)[None] for _, p in parts])
    ws = np.concatenate([ws, [m for m, _ in parts]])
    pack_x = (g.mass_kg * x_cg - float((ws * pts[:, 0]).sum())) / PACK_KG
    pts = np.vstack([pts, [[pack_x, 0.0, 0.0]]])
    ws = np.concatenate([ws, [PACK_KG]])
    cg = (ws[:, None] * pts).sum(0) / ws.sum()
    r = pts - cg
    return {"mass_kg": float(ws.sum()), "airframe_kg": float(airframe), "pack_x_m": float(pack_x),
            "cg_x_m": float(cg[0]), "ixx": float((ws * (r[:, 1] ** 2 + r[:, 2] ** 2)).sum()),
            "iyy": float((ws * (r[:, 0] ** 2 + r[:, 2] ** 2)).sum()),
            "izz": float((ws * (r[:, 0] ** 2 + r[:, 1] ** 2)).sum())}


def render_model(g: Geometry, d: dict, template: str) -> str:
    """The member's JSBSim model file: aircraft/wing15/wing15.xml with this geometry's metrics and masses."""
    import re

    m = mass_build_up(g, d["x_cg"])
    x = f"{d['x_cg']:.4f}"
    subs = [(r'<fdm_config name="[^"]+"', f'<fdm_config name="{g.name}"'),
            (r'(<wingarea unit="M2">) [^<]+ (</wingarea>)', rf"\g<1> {g.area_m2:.4g} \g<2>"),
            (r'(<chord unit="M">) [^<]+ (</chord>)', rf"\g<1> {g.mac_m:.4f} \g<2>"),
            (r'(<location name="(?:AERORP|VRP|CG)" unit="M"> <x>) [^<]+ (</x>)', rf"\g<1> {x} \g<2>"),
            (r'(<pointmass name="second_string">\s*<weight unit="KG"> 0.0 </weight>\s*<location unit="M"> <x>) [^<]+ (</x>)',
             rf"\g<1> {x} \g<2>"),
            (r'(<ixx unit="KG\*M2">) [^<]+ (</ixx>)', rf"\g<1> {m['ixx']:.4f} \g<2>"),
            (r'(<iyy unit="KG\*M2">) [^<]+ (</iyy>)', rf"\g<1> {m['iyy']:.4f} \g<2>"),
            (r'(<izz unit="KG\*M2">) [^<]+ (</izz>)', rf"\g<1> {m['izz']:.4f} \g<2>"),
            (r'(<emptywt unit="KG">) [^<]+ (</emptywt>)', rf"\g<1> {g.mass_kg:.4g} \g<2>"),
            (r'<system file="[^"]+"/>', '<system file="power"/>' if g.name == CENTRAL.name
             else '<system file="../wing15/Systems/power"/>'),
            (r"<!-- 3S1P aircraft, pack included \(component build-up, README[^)]*\)\. -->",
             f"<!-- 3S1P aircraft, pack included (component build-up, README; pack at x {m['pack_x_m']:.4f} m). -->"),
            (r"  FAMILY MEMBER[^\n]*\n", "")]
    text = template
    for pat, rep in subs:
        text, n = re.subn(pat, rep, text)
        if n == 0 and not pat.startswith("  FAMILY"):
            raise ValueError(f"the model template lacks {pat!r}")
    if g.name != CENTRAL.name:
        text = text.replace("<!--\n", f"<!--\n  FAMILY MEMBER {g.name} ({g.note}) written by aircraft/derive_wing15.py from "
                            f"aircraft/wing15/wing15.xml: {_geometry_line(g)}.\n", 1)
    return text


def summary(d: dict) -> str:
    g = d["geometry"]
    i4 = DERIV_ROWS_DEG.index(4.0)
    s = d["section"]
    i11 = AIRSPEEDS_MPS.index(CRUISE_MPS)
    lines = [f"{g.name}: {_geometry_line(g)}",
             f"neutral point x {d['x_np']:.4f} m, CG x {d['x_cg']:.4f} m (static margin {g.static_margin:.2f} MAC), "
             f"cruise CL {d['cruise_cl']:.3f} at alpha {d['alpha_cruise_deg']:.2f} deg",
             f"CL0 {d['CL0']:.4f}  CLa {d['CLa']:.4f}  Cm0 {d['Cm0']:.4f}  Cma {d['Cma']:.4f}  "
             f"Cm at CL 0 {d['Cm0'] - d['Cma'] / d['CLa'] * d['CL0']:.4f}",
             f"elevon section: tau {s['tau']:.3f} (thin airfoil {s['tau_thin']:.3f}), cm_delta {s['cm_delta']:.3f} "
             f"(thin airfoil {s['cm_thin']:.3f}), cd_delta2 {s['cd_delta2']:.4f}, Re {s['re']:.3g}",
             f"CLmax (Raymer) {', '.join(f'{c:.3f}' for c in d['clmax'])} at alpha "
             f"{', '.join(f'{a:.1f}' for a in d['alpha_stall_deg'])} deg ({', '.join(f'{v:g}' for v in AIRSPEEDS_MPS)} m/s); "
             f"DATCOM wing Cn_beta {d['cn_beta_datcom_per_cl2']:.4f} CL^2",
             "alpha (deg)   " + " ".join(f"{a:8.1f}" for a in DERIV_ROWS_DEG),
             "CL (11 m/s)   " + " ".join(f"{a:8.3f}" for a in d["deriv_rows_cl"])]
    for k, v in list(d["deriv"].items()) + list(d["ctrl"].items()):
        lines.append(f"{k:12s}  " + " ".join(f"{x:8.4f}" for x in v))
    j = int(np.argmax(d["CL"][:, i11]))
    lines.append(f"CLmax at 11 m/s in the table {d['CL'][j, i11]:.3f} at alpha {d['alphas'][j]:.0f} deg; CD at alpha 4: "
                 f"{d['CD'][list(d['alphas']).index(4.0), i11]:.4f}; derivs at alpha 4: Cnr {d['deriv']['Cnr'][i4]:.4f}")
    return "\n".join(lines)


def outputs(g: Geometry, d: dict, root: Path = HERE) -> dict[Path, str]:
    """The files a member's derivation writes: aero.xml, its SHA-256 record, the model file."""
    folder = root / g.name
    aero = render(d)
    template = (root / CENTRAL.name / f"{CENTRAL.name}.xml").read_text()
    return {folder / "aero.xml": aero, sha256_path(folder / "aero.xml"): sha256_record(aero, "aero.xml"),
            folder / f"{g.name}.xml": render_model(g, d, template)}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true", help="compare with the committed files, write nothing")
    ap.add_argument("--member", action="append", choices=sorted(MEMBERS), help="a member of the family (repeatable;"
                    " default: the central wing, wing15)")
    ap.add_argument("--family", action="store_true", help="every member of the family (the central wing first)")
    ap.add_argument("--root", type=Path, default=HERE, help="the aircraft folder (default: this script's)")
    args = ap.parse_args(argv)
    names = [g.name for g in FAMILY] if args.family else (args.member or [CENTRAL.name])
    if CENTRAL.name in names:  # the members' model files are made from the central one's
        names = [CENTRAL.name] + [n for n in names if n != CENTRAL.name]
    bad = 0
    for name in names:
        g = MEMBERS[name]
        d = derive(g)
        files = outputs(g, d, args.root)
        if args.check:
            for path, text in files.items():
                if not path.is_file() or path.read_text() != text:
                    print(f"{path.relative_to(args.root)} differs from what the script writes")
                    bad += 1
            continue
        path_of = None
        for path, text in files.items():
            path.parent.mkdir(parents=True, exist_ok=True)
            tmp = path.with_name(path.name + ".tmp")
            tmp.write_text(text)
            tmp.replace(path)
            path_of = path
        print(summary(d))
        print(f"-> {path_of.parent}")
    if args.check:
        print("the files are what the script writes" if not bad else f"{bad} file(s) differ")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())

"""``Fleet``: n copies of one JSBSim aircraft as arrays, behind FGFDMExec's property names.

Owns the frame (FGFDMExec::Run's model order), the property store ``P`` (functions.py's layout:
a row per property, a column per wing), the ic/ values, the status of every wing, the
aerodynamic force and moment assembly (models/FGAerodynamics.cpp), the contact points
(models/FGGroundReactions.cpp / FGLGear.cpp: WOW when a contact point is below the terrain) and
the force and moment sums (models/FGAircraft.cpp). The equations of motion are twin B's
(propagate.py: initialize, propagate, auxiliary, accelerations): this module only calls them.
It must never import jsbsim (the tests do: JSBSim is the oracle, not a dependency).

One ``run()`` is one numba call (``_frame_kernel``), the models in FGFDMExec::Run's order:
  propagate (B, integrates with the last frame's accelerations) -> flight controls and systems
  (op codes) -> mass balance -> atmosphere and auxiliary (B; plus alpha-deg, beta-deg, bi2vel,
  ci2vel here) -> propulsion -> aerodynamics (op codes, then wind -> body and moments about the CG)
  -> contact points -> force sums -> accelerations (B) -> status of the wings still ok.
FGAuxiliary's reported values that no model reads (vc, ground track, lat/lon, ECEF...) are computed
when they are read (propagate._k_aux_cold), from the same state: the numbers are the same.
``run_ic()`` is FGFDMExec::RunIC: initialize (B, from initial.py's FGInitialCondition), then that
frame twice with dt = 0 (Initialize's Run and RunIC's Run), then the integrators' history is seeded.

Status codes (``Fleet.status``): 0 ok, 1 ground strike (the model's latched ``contact/strike`` when
it has one, as fdm/jsbsim_wing.py and experiments/simulation/vehicles/sixdof.py decide a strike;
otherwise any contact's WOW), 2 diverged (a non-finite position, velocity or attitude). A wing
that is not ok stops: from that frame on its state and properties are held.
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
from numba import njit

from fdm.array6dof import propagate as B
from fdm.array6dof.initial import NAMES as IC_NAMES, InitialConditions
from fdm.array6dof.functions import OP_ADD, OP_COPY, Compiler, Store, Tables, run_ops, share_intervals, specialize_pow
from fdm.array6dof.massbalance import MassBalance, mass_balance
from fdm.array6dof.propulsion import Propulsion, propeller
from fdm.array6dof.xmlmodel import UnsupportedElement, load_aircraft

RADTODEG = 57.295779513082320876798154814105  # FGJSBBase::radtodeg
INCHTOFT = 1.0 / 12.0
STATUS_OK, STATUS_GROUND_STRIKE, STATUS_DIVERGED = 0, 1, 2

# values this module derives from B's auxiliary outputs (FGAuxiliary quantities B does not report)
ADAPTER_NAMES = ("aero/alpha-deg", "aero/beta-deg", "aero/bi2vel", "aero/ci2vel", "aero/mag-beta-deg",
                 "velocities/vtrue-fps")
AERO_OUTPUTS = ("forces/fbx-aero-lbs", "forces/fby-aero-lbs", "forces/fbz-aero-lbs",
                "forces/fwx-aero-lbs", "forces/fwy-aero-lbs", "forces/fwz-aero-lbs",
                "moments/l-aero-lbsft", "moments/m-aero-lbsft", "moments/n-aero-lbsft")
TOTAL_OUTPUTS = ("forces/fbx-total-lbs", "forces/fby-total-lbs", "forces/fbz-total-lbs",
                 "moments/l-total-lbsft", "moments/m-total-lbsft", "moments/n-total-lbsft")
GEAR_OUTPUTS = ("forces/fbx-gear-lbs", "forces/fby-gear-lbs", "forces/fbz-gear-lbs",
                "moments/l-gear-lbsft", "moments/m-gear-lbsft", "moments/n-gear-lbsft", "gear/wow")
_AXIS_ORDER = ("DRAG", "SIDE", "LIFT", "ROLL", "PITCH", "YAW")

_INDEX0 = re.compile(r"\[0\]")


def normalize(name: str) -> str:
    """JSBSim's property paths: 'a[0]/b' is 'a/b'; leading '/' and '/fdm/jsbsim/' dropped."""
    name = name.strip()
    if name.startswith("/fdm/jsbsim/"):
        name = name[len("/fdm/jsbsim/"):]
    return _INDEX0.sub("", name.lstrip("/"))


def _mk_property_name(name: str) -> str:
    # FGPropertyManager::mkPropertyName(name, lowercase=true) for a component named without a path
    return re.sub(r"[^a-z0-9_.\-/]", "", name.strip().lower().replace(" ", "-"))


class Model:
    """The force side of one aircraft for n wings: store, op codes and the model kernels."""

    def __init__(self, root, model: str, n: int, dt: float):
        self.ac = ac = load_aircraft(root, model)
        self.n = int(n)
        self.dt = float(dt)
        s = self.store = Store()
        t = self.tables = Tables()
        self.imports: list[str] = []  # rows filled from outside (B's auxiliary, this module's adapter)
        self._import_ok = set(B.OUT_NAMES) | set(ADAPTER_NAMES)
        s.add("simulation/dt", 0.0, writable=False)
        s.add("simulation/sim-time-sec", 0.0, writable=False)
        for k, v in ac.metrics.items():
            s.add(k, v)
        self.mass = MassBalance(ac, s)
        for k in ("fcs/throttle-cmd-norm", "fcs/throttle-pos-norm", "fcs/mixture-cmd-norm",
                  "fcs/mixture-pos-norm"):
            s.add(k, 0.0)
        for name in ("velocities/u-aero-fps", "velocities/v-aero-fps", "velocities/w-aero-fps",
                     "atmosphere/rho-slugs_ft3", "atmosphere/a-fps", "velocities/pi-rad_sec",
                     "velocities/qi-rad_sec", "velocities/ri-rad_sec", "aero/alpha-rad", "aero/beta-rad",
                     "velocities/vt-fps", "position/h-agl-ft", "attitude/phi-rad", "attitude/theta-rad",
                     "attitude/psi-rad", "atmosphere/wind-north-fps", "atmosphere/wind-east-fps",
                     "atmosphere/wind-down-fps"):
            self._import(name)
        self.prop = Propulsion(ac, s, t)
        self.contact_rows = []
        for i, c in enumerate(ac.contacts):
            sfx = "" if i == 0 else f"[{i}]"
            self.contact_rows.append((s.add(f"contact/unit{sfx}/WOW", 0.0), s.add(f"contact/unit{sfx}/AGL-ft", 0.0)))
        self.contact_loc = np.array([c.location_in for c in ac.contacts] or [[0.0, 0.0, 0.0]], dtype=np.float64)
        self.contact_idx = np.array([r for pair in self.contact_rows for r in pair] or [0, 0], dtype=np.int64)
        for name in AERO_OUTPUTS + TOTAL_OUTPUTS + GEAR_OUTPUTS:
            s.add(name, 0.0, writable=False)
        self._compile_fcs()
        self._compile_aero()
        ops, self.fpar = self.comp.arrays()
        self.ti, self.tf = t.arrays()
        # tables read through the same breakpoints with the same key find their interval once (functions.py)
        ops = specialize_pow(ops, s)
        self.ops, ((_, self.fcs_end), (_, self.aero_end)) = share_intervals(
            ops, self.ti, self.tf, s, [(0, self.fcs_end), (self.fcs_end, self.aero_end)])
        self.P = s.array(self.n)
        rows = s.index
        self.aero_in = np.array([rows[k] for k in ("aero/alpha-rad", "aero/beta-rad", "inertia/cg-x-in",
                                                    "inertia/cg-y-in", "inertia/cg-z-in")] + self.axis_rows,
                                dtype=np.int64)
        self.aero_out = np.array([rows[k] for k in AERO_OUTPUTS], dtype=np.int64)
        self.aerorp = np.array(ac.aerorp_in, dtype=np.float64)
        self.sum_rows = np.array([rows[k] for k in AERO_OUTPUTS[:3] + AERO_OUTPUTS[6:]]
                                 + list(self.prop.force_rows)
                                 + [rows[k] for k in TOTAL_OUTPUTS], dtype=np.int64)
        self.ground_in = np.array([rows[k] for k in ("position/h-agl-ft", "attitude/phi-rad", "attitude/theta-rad",
                                                      "inertia/cg-x-in", "inertia/cg-y-in", "inertia/cg-z-in",
                                                      "gear/wow")], dtype=np.int64)
        self.adapter_rows = np.array([rows.get(k, -1) for k in ("aero/alpha-rad", "aero/beta-rad",
                                                                "velocities/vt-fps", "metrics/bw-ft",
                                                                "metrics/cbarw-ft") + ADAPTER_NAMES],
                                     dtype=np.int64)
        self.dt_row = rows["simulation/dt"]

    # ------------------------------------------------------------------ names
    def _import(self, name: str) -> int:
        if name not in self.store.index:
            self.store.add(name, 0.0, writable=name.startswith("atmosphere/wind-"))
            self.imports.append(name)
        return self.store.index[name]

    def resolve(self, name: str, node) -> int:
        name = normalize(name)
        s = self.store
        if name in s.index:
            return s.index[name]
        if name in self._import_ok:
            return self._import(name)
        raise UnsupportedElement(node, f"property {name!r} is neither declared in the model nor provided by "
                                       f"the twin")

    # ------------------------------------------------------------------ compile
    def _component_names(self, comp) -> list:
        name = comp.attrib.get("name", "")
        if not name:
            raise UnsupportedElement(comp, "component without a name")
        name = normalize(name) if "/" in name else "fcs/" + _mk_property_name(name)
        return [name] + [normalize(o.data) for o in comp.findall("output")]

    def _compile_fcs(self):
        s = self.store
        # pass 1: every name the systems and flight controls define (JSBSim late-binds forward references)
        for doc in self.ac.fcs:
            for name, value, node in doc.declarations:
                name = normalize(name)
                if name in self._import_ok and name not in s.index:
                    raise UnsupportedElement(node, f"declares {name!r}, a property the equations of motion own")
                if name in s.index:
                    if value is not None and name in s.writable:
                        s.init[s.index[name]] = value
                else:
                    s.add(name, 0.0 if value is None else value)
            for ch in doc.channels:
                for comp in ch.children:
                    if comp.tag == "documentation":
                        continue
                    for nm in self._component_names(comp):
                        if nm in self._import_ok and nm not in s.index:
                            raise UnsupportedElement(comp, f"writes {nm!r}, a property the equations of motion own")
                        s.add(nm, 0.0)
        self.comp = c = Compiler(s, self.tables, self.resolve)
        # FGFCS::Run: positions follow the commands before the channels run
        c.emit(OP_COPY, s.index["fcs/throttle-pos-norm"], s.index["fcs/throttle-cmd-norm"])
        c.emit(OP_COPY, s.index["fcs/mixture-pos-norm"], s.index["fcs/mixture-cmd-norm"])
        for doc in self.ac.fcs:
            for ch in doc.channels:
                for comp in ch.children:
                    if comp.tag == "documentation":
                        continue
                    c.component(comp, self.dt, self._component_names(comp))
        self.fcs_end = len(c.ops)

    def _compile_aero(self):
        s, c = self.store, self.comp
        pre = self.ac.aero_functions
        names = []
        for fn in pre + [f for fs in self.ac.aero_axes.values() for f in fs]:
            nm = fn.attrib.get("name")
            if not nm:
                raise UnsupportedElement(fn, "aerodynamic function without a name")
            nm = normalize(nm)
            if nm in s.index:
                raise UnsupportedElement(fn, f"function name {nm!r} is already a property")
            names.append(nm)
            s.add(nm, 0.0, writable=False)
        axis_names = set(names[len(pre):])
        # an axis function is recomputed on every read in JSBSim (not cached): refuse reads of it
        for fn in pre:
            self._refuse_reads(fn, axis_names)
        for doc in self.ac.fcs:
            self._refuse_reads(doc.node, axis_names)
        for fn in pre:
            c.function(fn, s.index[normalize(fn.attrib["name"])])
        self.axis_rows = []
        for ax in _AXIS_ORDER:
            fs = self.ac.aero_axes.get(ax, [])
            for fn in fs:
                self._refuse_reads(fn, axis_names)
                c.function(fn, s.index[normalize(fn.attrib["name"])])
            acc = s.add(f"#axis/{ax}", 0.0, writable=False)
            if not fs:
                c.emit(OP_COPY, acc, s.const(0.0))
            else:
                c.emit(OP_COPY, acc, s.index[normalize(fs[0].attrib["name"])])
                for fn in fs[1:]:
                    c.emit(OP_ADD, acc, acc, s.index[normalize(fn.attrib["name"])])
            self.axis_rows.append(acc)
        self.aero_end = len(c.ops)

    @staticmethod
    def _refuse_reads(node, names):
        stack = [node]
        while stack:
            x = stack.pop()
            if x.tag in ("property", "p", "independentVar", "input") and normalize(x.data.lstrip("-")) in names:
                raise UnsupportedElement(x, "reads an aerodynamic axis function, which JSBSim recomputes on "
                                            "every read: not supported")
            stack.extend(x.children)

    # ------------------------------------------------------------------ the frame (force side)
    def adapter(self):
        adapter_aux(self.P, self.adapter_rows)

    def fcs(self):
        run_ops(self.P, self.ops, self.fpar, self.ti, self.tf, 0, self.fcs_end)

    def forces(self):
        """Propulsion, aerodynamics, contacts and sums, from the rows the auxiliary filled."""
        P = self.P
        self.prop.run(P, self.ti, self.tf)
        run_ops(P, self.ops, self.fpar, self.ti, self.tf, self.fcs_end, self.aero_end)
        aero_assembly(P, self.aero_in, self.aero_out, self.aerorp)
        contacts(P, self.ground_in, self.contact_loc, self.contact_idx)
        force_sums(P, self.sum_rows)

    def frame_without_eom(self, dt: float):
        """fcs, mass, adapter, forces, with the imported rows as they are (tests: aux set directly)."""
        self.P[self.dt_row] = dt
        self.fcs()
        self.mass.run(self.P)
        self.adapter()
        self.forces()


@njit(cache=True, error_model="numpy")
def adapter_aux(P, r):
    # FGAuxiliary: alpha and beta in degrees (radtodeg), bi2vel = b/(2 Vt), ci2vel = c/(2 Vt), 0 at Vt = 0
    n = P.shape[1]
    for i in range(n):
        vt = P[r[2], i]
        if r[5] >= 0:
            P[r[5], i] = P[r[0], i] * RADTODEG
        if r[6] >= 0:
            P[r[6], i] = P[r[1], i] * RADTODEG
        if r[7] >= 0:
            P[r[7], i] = P[r[3], i] / (2.0 * vt) if vt != 0.0 else 0.0
        if r[8] >= 0:
            P[r[8], i] = P[r[4], i] / (2.0 * vt) if vt != 0.0 else 0.0
        if r[9] >= 0:
            P[r[9], i] = abs(P[r[1], i]) * RADTODEG
        if r[10] >= 0:
            P[r[10], i] = vt


@njit(cache=True, error_model="numpy")
def aero_assembly(P, inr, outr, rp):
    """FGAerodynamics::Run for LIFT/DRAG/SIDE forces and ROLL/PITCH/YAW body moments."""
    n = P.shape[1]
    for i in range(n):
        al = P[inr[0], i]
        be = P[inr[1], i]
        ca, sa, cb, sb = math.cos(al), math.sin(al), math.cos(be), math.sin(be)
        d = P[inr[5], i]
        sd = P[inr[6], i]
        lf = P[inr[7], i]
        # wind axes (-D, S, -L) to body with FGAuxiliary's Tw2b
        wx, wy, wz = -d, sd, -lf
        fx = ca * cb * wx - ca * sb * wy - sa * wz
        fy = sb * wx + cb * wy
        fz = sa * cb * wx - sa * sb * wy + ca * wz
        # the aerodynamic reference point relative to the CG, body axes (MassBalance::StructuralToBody)
        dx = INCHTOFT * (P[inr[2], i] - rp[0])
        dy = INCHTOFT * (rp[1] - P[inr[3], i])
        dz = INCHTOFT * (P[inr[4], i] - rp[2])
        P[outr[0], i] = fx
        P[outr[1], i] = fy
        P[outr[2], i] = fz
        P[outr[3], i] = d
        P[outr[4], i] = sd
        P[outr[5], i] = lf
        P[outr[6], i] = P[inr[8], i] + (dy * fz - dz * fy)
        P[outr[7], i] = P[inr[9], i] + (dz * fx - dx * fz)
        P[outr[8], i] = P[inr[10], i] + (dx * fy - dy * fx)


@njit(cache=True, error_model="numpy")
def contacts(P, gr, loc, idx):
    """FGLGear's WOW for contact points: below the terrain along the local vertical."""
    n = P.shape[1]
    nc = idx.shape[0] // 2
    for i in range(n):
        agl = P[gr[0], i]
        phi = P[gr[1], i]
        tht = P[gr[2], i]
        # down component of a body vector: the last row of Tb2l
        l0 = -math.sin(tht)
        l1 = math.sin(phi) * math.cos(tht)
        l2 = math.cos(phi) * math.cos(tht)
        anywow = 0.0
        for k in range(nc):
            bx = INCHTOFT * (P[gr[3], i] - loc[k, 0])
            by = INCHTOFT * (loc[k, 1] - P[gr[4], i])
            bz = INCHTOFT * (P[gr[5], i] - loc[k, 2])
            h = agl - (l0 * bx + l1 * by + l2 * bz)
            P[idx[2 * k + 1], i] = h
            w = 1.0 if h < 0.0 else 0.0
            P[idx[2 * k], i] = w
            if w > 0.0:
                anywow = 1.0
        P[gr[6], i] = anywow


@njit(cache=True, error_model="numpy")
def contacts_tl2b(P, x, gr, loc, idx):
    """``contacts`` with the down row of Tb2l read from the state's Tl2b (the quaternion's matrix,
    what FGLGear uses: in.Tb2l) instead of rebuilt from phi and theta: the frame kernel's version."""
    n = P.shape[1]
    nc = idx.shape[0] // 2
    for i in range(n):
        agl = P[gr[0], i]
        l0 = x[i, B.TL2B + 2]
        l1 = x[i, B.TL2B + 5]
        l2 = x[i, B.TL2B + 8]
        anywow = 0.0
        for k in range(nc):
            bx = INCHTOFT * (P[gr[3], i] - loc[k, 0])
            by = INCHTOFT * (loc[k, 1] - P[gr[4], i])
            bz = INCHTOFT * (P[gr[5], i] - loc[k, 2])
            h = agl - (l0 * bx + l1 * by + l2 * bz)
            P[idx[2 * k + 1], i] = h
            w = 1.0 if h < 0.0 else 0.0
            P[idx[2 * k], i] = w
            if w > 0.0:
                anywow = 1.0
        P[gr[6], i] = anywow


@njit(cache=True, error_model="numpy")
def force_sums(P, r):
    # FGAircraft::Run: aero + propulsion (+ ground, external, buoyant: none modelled in flight)
    n = P.shape[1]
    for i in range(n):
        for k in range(6):
            P[r[12 + k], i] = (0.0 + P[r[k], i]) + P[r[6 + k], i]


class Fleet:
    """n wings of ``model`` (a folder under ``root``), stepped at ``dt`` (s), FGFDMExec's interface."""

    def __init__(self, root, model: str, n: int, dt: float = 1.0 / 120.0):
        self.root = Path(root)
        self.model_name = model
        self.n = int(n)
        self.dt = float(dt)
        self.m = m = Model(root, model, n, dt)
        s = m.store
        self.P = m.P
        self.state = B.new_state(self.n)
        self.out = B.new_out(self.n)
        self.ic = InitialConditions(self.n)  # FGInitialCondition (initial.py)
        self.status = np.zeros(self.n, dtype=np.int8)
        self._held = None
        self._time = 0.0
        idx = s.index
        self._wind_rows = [idx["atmosphere/wind-north-fps"], idx["atmosphere/wind-east-fps"],
                           idx["atmosphere/wind-down-fps"]]
        self._wind = np.zeros((self.n, 3))  # kept equal to the wind rows of P (__setitem__, run_ic)
        # B's outputs this model reads, as (row in P, column in B's block)
        pairs = [(idx[k], B._AUX_INDEX[k]) for k in m.imports if k in B._AUX_INDEX]
        # FGAuxiliary's reported values are computed when read (_k_aux_cold), unless the model reads
        # one beyond the attitude and height above the terrain every frame
        self._aux_full = any(k in B.COLD_NAMES and k not in B.WARM_NAMES for k in m.imports)
        self._cold_stale = False
        # the Euler angles too, when nothing of the frame reads them (the contact points take Tl2b): their
        # rows of P are then filled when read (_refresh)
        reads = set(m.ops[:, 2:6].ravel().tolist()) | set(m.aero_in.tolist()) | set(m.adapter_rows.tolist()) \
            | set(m.sum_rows.tolist()) | set(getattr(m.prop, "in_rows", np.zeros(0, np.int64)).tolist())
        euler = [k for k in ("attitude/phi-rad", "attitude/theta-rad", "attitude/psi-rad") if k in idx]
        self._euler = self._aux_full or any(idx[k] in reads for k in euler)
        self._lazy_p = {} if self._euler else {idx[k]: B._AUX_INDEX[k] for k in euler}
        pairs = [p for p in pairs if p[0] not in self._lazy_p]
        self._imp_rows = np.array([p[0] for p in pairs], dtype=np.int64)
        self._imp_cols = np.array([p[1] for p in pairs], dtype=np.int64)
        self._fb = np.zeros((self.n, 3))  # FGAircraft's total force and moment, for FGAccelerations
        self._mb = np.zeros((self.n, 3))
        self._mass = np.zeros(self.n)
        self._j = np.zeros((self.n, 3, 3))
        self._tot_rows = np.array([idx[k] for k in TOTAL_OUTPUTS], dtype=np.int64)
        self._strike_row = idx.get("contact/strike", idx["gear/wow"])
        # (a non-finite attitude is a non-finite quaternion: the state check covers it)
        self._div_rows = np.array([idx[k] for k in ("velocities/vt-fps", "position/h-agl-ft")], dtype=np.int64)
        self.integrator_names = {k: i for i, k in enumerate(B.INTEGRATOR_PROPERTIES)}
        pr = m.prop
        if pr.enabled:
            prop = (True, pr.in_rows, pr.out_rows, pr.force_rows, pr.par, pr.T, pr.t_ct, pr.t_cp)
        else:
            prop = (False, np.zeros(13, np.int64), pr.out_rows, pr.force_rows, np.zeros(16), np.eye(3), 0, 0)
        mb = m.mass
        # everything the frame kernel reads besides the state, the time step and the ring head
        self._args = (self.P, self.out.block, self._wind, self._aux_full, self._euler, m.dt_row,
                      idx["simulation/sim-time-sec"], m.ops, m.fpar, m.ti, m.tf, m.fcs_end, m.aero_end,
                      mb.pm_rows, mb.npm, mb.out_rows, mb.empty, mb.base_cg, mb.base_j,
                      self._imp_rows, self._imp_cols, m.adapter_rows) + prop + (
                      m.aero_in, m.aero_out, m.aerorp, m.ground_in, m.contact_loc, m.contact_idx, m.sum_rows,
                      self._tot_rows, self._fb, self._mb, self._mass, self._j, self.status, self._strike_row,
                      self._div_rows)

    # ------------------------------------------------------------------ properties
    def _lookup(self, name: str):
        name = normalize(name)
        s = self.m.store
        if name in IC_NAMES:
            return ("ic", name, 1.0)
        if name in self.integrator_names:
            return ("integ", self.integrator_names[name], 1.0)
        if name in s.index:
            return ("p", s.index[name], 1.0)
        if name in B._AUX_INDEX:
            return ("b", B._AUX_INDEX[name], 1.0)
        raise KeyError(f"{name!r}: no such property in model {self.model_name!r}")

    def __contains__(self, name: str) -> bool:
        try:
            self._lookup(name)
            return True
        except KeyError:
            return False

    def __getitem__(self, name: str) -> np.ndarray:
        kind, key, f = self._lookup(name)
        if kind == "ic":
            return self.ic.get(key)
        if kind == "integ":
            return np.full(self.n, float(self.state.integrators[key]))
        if kind == "p":
            if self._cold_stale and key in self._lazy_p:
                self._refresh()
            return self.P[key].copy()
        if self._cold_stale and B.NHOT <= key < B.NAUX:
            self._refresh()
        return self.out.block[:, key].copy()

    def _refresh(self):
        """FGAuxiliary's reported values of the last frame (computed on demand, from the same state)."""
        B._k_aux_cold(self.state.x, self.out.block)
        for r, c in self._lazy_p.items():
            self.P[r] = self.out.block[:, c]
        self._cold_stale = False

    def __setitem__(self, name: str, value) -> None:
        kind, key, f = self._lookup(name)
        v = np.broadcast_to(np.asarray(value, dtype=np.float64), (self.n,))
        if kind == "ic":
            self.ic.set(key, v)
            return
        if kind == "integ":
            vals = np.unique(v)
            if vals.size != 1:
                raise ValueError(f"{name}: one integrator for the whole fleet")
            integ = self.state.integrators.copy()
            integ[key] = int(vals[0])
            B._check_integrators(integ)
            self.state.integrators[key] = integ[key]
            return
        if kind == "p":
            s = self.m.store
            pname = s.names[key]
            if pname not in s.writable:
                raise KeyError(f"{pname!r} is read-only in JSBSim")
            self.P[key] = v
            if key in self._wind_rows:
                self._wind[:, self._wind_rows.index(key)] = v
            return
        raise KeyError(f"{normalize(name)!r} is computed by the equations of motion (read-only)")

    def reader(self, names):
        """A function of no arguments that reads ``names`` at once, as an array (len(names), n): row i is
        ``self[names[i]]``. The names are resolved here, once; for a caller that reads the same
        properties every frame (fdm/array6dof_wings.py), where resolving each name per read costs more
        than the frame. Only the properties of the store and of the equations of motion (not ic/)."""
        looks = [self._lookup(name) for name in names]
        bad = [name for name, (kind, _, _) in zip(names, looks) if kind not in ("p", "b")]
        if bad:
            raise KeyError(f"{bad[0]!r}: a reader reads the model's and the equations of motion's properties"
                           " (ic/ and integrator settings through fleet[name])")
        p_at = [i for i, (kind, _, _) in enumerate(looks) if kind == "p"]
        b_at = [i for i, (kind, _, _) in enumerate(looks) if kind == "b"]
        p_rows = np.array([looks[i][1] for i in p_at], dtype=np.intp)
        b_cols = np.array([looks[i][1] for i in b_at], dtype=np.intp)
        # the values FGAuxiliary reports only on demand (``_refresh``) among them
        lazy = any(int(r) in self._lazy_p for r in p_rows) or any(B.NHOT <= int(c) < B.NAUX for c in b_cols)
        k = len(looks)

        def read() -> np.ndarray:
            if lazy and self._cold_stale:
                self._refresh()
            out = np.empty((k, self.n))
            if p_at:
                out[p_at] = self.P[p_rows]
            if b_at:
                out[b_at] = self.out.block[:, b_cols].T
            return out

        return read

    def writer(self, name: str):
        """A function of one value (an array of n or a scalar) that does ``self[name] = value`` with the
        name resolved once (see ``reader``); only a writable property of the model's store."""
        kind, key, _ = self._lookup(name)
        s = self.m.store
        if kind != "p" or s.names[key] not in s.writable:
            raise KeyError(f"{normalize(name)!r}: a writer writes a writable property of the model (fleet[name] = v"
                           " for the others)")
        wind = self._wind_rows.index(key) if key in self._wind_rows else None
        shape = (self.n,)

        def write(value) -> None:
            v = np.broadcast_to(np.asarray(value, dtype=np.float64), shape)
            self.P[key] = v
            if wind is not None:
                self._wind[:, wind] = v

        return write

    def property_names(self) -> list:
        names = [k for k in self.m.store.names if not k.startswith("#")]
        return sorted(set(names) | set(IC_NAMES) | set(B.OUT_NAMES) | set(self.integrator_names))

    # ------------------------------------------------------------------ running
    def _frame(self, dt: float) -> int:
        """FGFDMExec::Run for every wing in one compiled call (_frame_kernel); the number of wings that
        struck or diverged in this frame."""
        head = self.state._next_head(dt)
        new = _frame_kernel(self.state.x, dt, self.state.integrators, head, self.state.gravity_model,
                            self._time, *self._args)
        self._cold_stale = not self._aux_full
        return new

    def run_ic(self) -> bool:
        B._check_integrators(self.state.integrators)
        ic = self.ic.snapshot()  # what FGPropagate::SetInitialState reads from FGInitialCondition
        # FGFDMExec::RunIC copies the IC's wind (none here) into FGWinds
        for r in self._wind_rows:
            self.P[r] = 0.0
        self._wind[:] = 0.0
        B.initialize(self.state, ic, self._wind)
        self._time = 0.0
        self.status[:] = STATUS_OK
        self._held = None
        for _ in range(2):  # Initialize's Run and RunIC's Run, integration suspended
            self._frame(0.0)
        self.status[:] = STATUS_OK
        B.init_history(self.state)
        return True

    def run(self) -> bool:
        """One frame of dt for every wing (FGFDMExec::Run); wings that are not ok are held."""
        self._time += self.dt
        new = self._frame(self.dt)
        if self._held is not None:
            idx, x, cols, out = self._held
            self.state.x[idx] = x
            self.P[:, idx] = cols
            self.out.block[idx] = out
        if new:
            idx = np.flatnonzero(self.status != STATUS_OK)
            if self._cold_stale:  # the held block carries the reported values too
                self._refresh()
            self._held = (idx, self.state.x[idx].copy(), self.P[:, idx].copy(), self.out.block[idx].copy())
        return True


@njit(cache=True, error_model="numpy")
def copy_rows(P, block, rows, cols):
    n = P.shape[1]
    for k in range(rows.shape[0]):
        r = rows[k]
        c = cols[k]
        for i in range(n):
            P[r, i] = block[i, c]


@njit(cache=True, error_model="numpy")
def _frame_kernel(x, dt, integ, head, gmodel, time, P, o, wind, aux_full, euler, dt_row, time_row, ops, fpar, ti, tf,
                  fcs_end, aero_end, pm_rows, npm, mass_out, empty, base_cg, base_j, imp_rows, imp_cols,
                  adapter_rows, prop_on, prop_in, prop_out, prop_force, prop_par, prop_t, t_ct, t_cp, aero_in,
                  aero_out, aerorp, ground_in, contact_loc, contact_idx, sum_rows, tot_rows, fb, mb, mass, J, status,
                  strike_row, div_rows):
    """One FGFDMExec::Run of every wing, the models in JSBSim's order (src/FGFDMExec.cpp): Propagate
    (integrates with the last frame's accelerations), FCS and systems, MassBalance, Atmosphere and
    Auxiliary, Propulsion, Aerodynamics, GroundReactions (contact points), Aircraft (sums),
    Accelerations; then the status of the wings still ok (1 ground strike, 2 diverged)."""
    n = P.shape[1]
    B._k_propagate(x, dt, integ, head)
    for i in range(n):
        P[dt_row, i] = dt
        P[time_row, i] = time
    run_ops(P, ops, fpar, ti, tf, 0, fcs_end)
    mass_balance(P, pm_rows, npm, mass_out, empty, base_cg, base_j)
    B._k_aux_warm(x, wind, o, euler)
    if aux_full:  # the same numbers as auxiliary(..., full=True): the cold part reads the hot values
        B._k_aux_cold(x, o)
    copy_rows(P, o, imp_rows, imp_cols)
    adapter_aux(P, adapter_rows)
    if prop_on:
        propeller(P, prop_in, prop_out, prop_force, prop_par, prop_t, ti, tf, t_ct, t_cp)
    else:
        for k in range(prop_force.shape[0]):
            for i in range(n):
                P[prop_force[k], i] = 0.0
    run_ops(P, ops, fpar, ti, tf, fcs_end, aero_end)
    aero_assembly(P, aero_in, aero_out, aerorp)
    contacts_tl2b(P, x, ground_in, contact_loc, contact_idx)
    force_sums(P, sum_rows)
    # FGMassBalance's mJ about the CG from the inertia/ rows (the products of inertia with JSBSim's sign)
    for i in range(n):
        for k in range(3):
            fb[i, k] = P[tot_rows[k], i]
            mb[i, k] = P[tot_rows[3 + k], i]
        mass[i] = P[mass_out[1], i]
        ixy, ixz, iyz = P[mass_out[8], i], P[mass_out[9], i], P[mass_out[10], i]
        J[i, 0, 0] = P[mass_out[5], i]
        J[i, 1, 1] = P[mass_out[6], i]
        J[i, 2, 2] = P[mass_out[7], i]
        J[i, 0, 1] = J[i, 1, 0] = -ixy
        J[i, 0, 2] = J[i, 2, 0] = -ixz
        J[i, 1, 2] = J[i, 2, 1] = -iyz
    B._k_accelerations(x, fb, mb, mass, J, gmodel, o, True)
    new = 0
    for i in range(n):
        if status[i] != STATUS_OK:
            continue
        bad = False
        for k in range(div_rows.shape[0]):
            if not math.isfinite(P[div_rows[k], i]):
                bad = True
        for k in range(15):
            if not math.isfinite(x[i, k]):
                bad = True
        if P[strike_row, i] > 0.5:
            status[i] = STATUS_GROUND_STRIKE
            new += 1
        elif bad:
            status[i] = STATUS_DIVERGED
            new += 1
    return new

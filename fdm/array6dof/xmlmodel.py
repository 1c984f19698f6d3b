"""Reads a JSBSim aircraft folder into plain Python data, as JSBSim's loaders read it.

Owns the XML side of the twin: file lookup (FGFDMExec::LoadModel, FGModel/FGFCS/FGPropulsion
FindFullPathName), unit conversion (FGXMLElement's ``convert`` table and
FindElementValueAsNumberConvertTo / FindElementTripletConvertTo), and the load-time refusal of
every element this twin does not implement, named by file, line and element. It never
evaluates anything (functions.py compiles the function trees kept here as ``XNode``) and
never imports jsbsim or numba.

Sections follow: FGAircraft::Load (metrics), FGMassBalance::Load (mass_balance, pointmass),
FGGroundReactions/FGLGear (contact locations only), FGPropulsion::Load, FGEngine::LoadThruster
(engine and thruster files, location/orient/sense), FGBrushLessDCMotor and FGPropeller
constructors (engine and propeller files), FGFCS::Load (system files, flight_control),
FGAerodynamics::Load (aero file or inline, axes LIFT/DRAG/SIDE/ROLL/PITCH/YAW).
"""

from __future__ import annotations

import math
import xml.parsers.expat
from dataclasses import dataclass, field
from pathlib import Path


class UnsupportedElement(ValueError):
    """An element, attribute or value of a JSBSim file that this twin does not implement."""

    def __init__(self, node: "XNode | None", why: str, file: str | None = None, line: int | None = None):
        if node is not None:
            file, line = node.file, node.line
            msg = f"{file}:{line}: <{node.tag}>: {why}"
        else:
            msg = f"{file}:{line}: {why}"
        super().__init__(msg)
        self.file, self.line = file, line
        self.element = node.tag if node is not None else None


@dataclass
class XNode:
    """One XML element: tag, attributes, its own text, children, and where it was read."""

    tag: str
    attrib: dict
    file: str
    line: int
    children: list = field(default_factory=list)
    text: str = ""
    parent: "XNode | None" = None

    def find(self, tag: str) -> "XNode | None":
        for c in self.children:
            if c.tag == tag:
                return c
        return None

    def findall(self, tag: str) -> list:
        return [c for c in self.children if c.tag == tag]

    @property
    def data(self) -> str:
        """The element's text, stripped (JSBSim's GetDataLine of a one-line element)."""
        return self.text.strip()

    def number(self) -> float:
        s = self.data
        try:
            return float(s)
        except ValueError:
            raise UnsupportedElement(self, f"expected a number, got {s!r}") from None

    def only(self, allowed: set, where: str = "") -> None:
        """Refuse any child element outside ``allowed``."""
        for c in self.children:
            if c.tag not in allowed:
                raise UnsupportedElement(c, f"element not supported {where or 'inside <' + self.tag + '>'}"
                                            f" (supported: {', '.join(sorted(allowed))})")


def parse_xml(path: Path | str) -> XNode:
    """Parse one file keeping every element's line (expat: ElementTree drops lines)."""
    path = str(path)
    parser = xml.parsers.expat.ParserCreate()
    stack: list[XNode] = []
    root: list[XNode] = []
    texts: list[list[str]] = []

    def start(tag, attrib):
        node = XNode(tag, dict(attrib), path, parser.CurrentLineNumber, parent=stack[-1] if stack else None)
        if stack:
            stack[-1].children.append(node)
        else:
            root.append(node)
        stack.append(node)
        texts.append([])

    def end(tag):
        node = stack.pop()
        node.text = "".join(texts.pop())

    def chars(data):
        if texts:
            texts[-1].append(data)

    parser.StartElementHandler = start
    parser.EndElementHandler = end
    parser.CharacterDataHandler = chars
    with open(path, "rb") as fh:
        try:
            parser.ParseFile(fh)
        except xml.parsers.expat.ExpatError as e:
            raise UnsupportedElement(None, f"not well-formed XML: {e}", path, e.lineno) from None
    return root[0]


# ---------------------------------------------------------------- units (FGXMLElement::convert)
_M_FT = 3.2808399
_CONVERT = {
    ("M", "FT"): _M_FT, ("FT", "M"): 1.0 / _M_FT,
    ("CM", "FT"): 0.032808399, ("FT", "IN"): 12.0, ("IN", "FT"): 1.0 / 12.0,
    ("M", "IN"): _M_FT * 12.0, ("IN", "M"): (1.0 / 12.0) * (1.0 / _M_FT),
    ("M2", "FT2"): _M_FT * _M_FT, ("FT2", "M2"): 1.0 / (_M_FT * _M_FT),
    ("FT2", "IN2"): 144.0, ("IN2", "FT2"): 1.0 / 144.0,
    ("LBS", "KG"): 0.45359237, ("KG", "LBS"): 1.0 / 0.45359237,
    ("SLUG", "KG"): 14.59390, ("KG", "SLUG"): 1.0 / 14.59390,
    ("SLUG*FT2", "KG*M2"): 1.35594, ("KG*M2", "SLUG*FT2"): 1.0 / 1.35594,
    ("RAD", "DEG"): 180.0 / math.pi, ("DEG", "RAD"): 1.0 / (180.0 / math.pi),
    ("LBS/FT", "N/M"): 14.5939, ("N/M", "LBS/FT"): 1.0 / 14.5939,
    ("LBS/FT/SEC", "N/M/SEC"): 14.5939, ("N/M/SEC", "LBS/FT/SEC"): 1.0 / 14.5939,
}
_SAME = {"M", "FT", "IN", "CM", "M2", "FT2", "IN2", "KG", "LBS", "SLUG", "KG*M2", "SLUG*FT2", "DEG", "RAD",
         "LBS/FT", "N/M", "LBS/FT/SEC", "N/M/SEC"}


def _factor(node: XNode, unit: str, target: str) -> float:
    if not unit:
        return 1.0
    if unit == target and unit in _SAME:
        return 1.0
    f = _CONVERT.get((unit, target))
    if f is None:
        raise UnsupportedElement(node, f"unit {unit!r} cannot be converted to {target} (FGXMLElement)")
    return f


def value_as(node: XNode, target: str) -> float:
    """FindElementValueAsNumberConvertTo on an element already found: number x convert[unit][target]."""
    v = node.number()
    unit = node.attrib.get("unit", "")
    return v * _factor(node, unit, target) if unit else v


def child_value(node: XNode, tag: str, target: str | None = None, default: float | None = None) -> float:
    c = node.find(tag)
    if c is None:
        if default is None:
            raise UnsupportedElement(node, f"missing <{tag}>")
        return default
    return value_as(c, target) if target else c.number()


def triplet(node: XNode, target: str, names=("x", "y", "z"), alt=("roll", "pitch", "yaw")) -> tuple:
    """FindElementTripletConvertTo: x|roll, y|pitch, z|yaw, each times the element's unit factor."""
    unit = node.attrib.get("unit", "")
    f = _factor(node, unit, target)
    node.only(set(names) | set(alt))
    out = []
    for a, b in zip(names, alt):
        item = node.find(a) or node.find(b)
        out.append(item.number() * f if (item is not None and unit) else (item.number() if item is not None else 0.0))
    return tuple(out)


# ---------------------------------------------------------------- the model
@dataclass
class PointMass:
    name: str
    weight_lbs: float
    location_in: tuple


@dataclass
class Contact:
    name: str
    kind: str
    location_in: tuple


@dataclass
class BrushlessMotor:
    """FGBrushLessDCMotor's constants, as in the engine file (volts, rpm/V, ohm, A)."""

    name: str
    file: str
    max_volts: float
    kv_rpm_per_v: float
    coil_resistance_ohm: float
    no_load_current_a: float


@dataclass
class Propeller:
    """FGPropeller's constants (slug ft^2, ft) and its C_THRUST / C_POWER tables over J."""

    name: str
    file: str
    ixx_slugft2: float
    diameter_ft: float
    numblades: int
    gear_ratio: float
    ct_factor: float
    cp_factor: float
    c_thrust: XNode
    c_power: XNode
    location_in: tuple
    orient_rad: tuple  # roll, pitch, yaw (FGForce::SetAnglesToBody)
    sense: float
    p_factor: float


@dataclass
class Engine:
    motor: BrushlessMotor
    propeller: Propeller


@dataclass
class FcsDoc:
    """One <system> file or the <flight_control> element: declarations then channels in order."""

    kind: str  # "system" | "flight_control"
    node: XNode
    declarations: list  # (name, value or None, XNode)
    channels: list  # XNode <channel>


@dataclass
class Aircraft:
    name: str
    file: str
    folder: str
    metrics: dict  # JSBSim metrics/ property name -> value
    aerorp_in: tuple
    vrp_in: tuple
    eyepoint_in: tuple
    empty_weight_lbs: float
    inertia_slugft2: dict  # ixx iyy izz ixy ixz iyz as in the file (JSBSim signs applied in massbalance)
    cg_in: tuple
    pointmasses: list
    contacts: list
    engines: list
    fcs: list  # FcsDoc in JSBSim's load order: systems first, then flight_control
    aero_functions: list  # pre-functions (XNode <function name=...>)
    aero_axes: dict  # axis name -> list of XNode <function>
    aero_node: XNode | None
    files: list = field(default_factory=list)


def _check_path(base: Path, name: str) -> Path | None:
    # CheckPathName: the name relative to base, with ".xml" appended where it has no extension
    p = base / name
    if not p.name.endswith(".xml"):
        p = p.with_name(p.name + ".xml")
    return p if p.is_file() else None


def _find(node: XNode, name: str, bases: list, what: str) -> Path:
    for b in bases:
        p = _check_path(b, name)
        if p is not None:
            return p
    raise UnsupportedElement(node, f"{what} file {name!r} not found in {', '.join(str(b) for b in bases)}")


_IGNORED_METRICS = {"htailarea", "htailarm", "vtailarea", "vtailarm", "wing_incidence"}


def _metrics(el: XNode) -> tuple:
    el.only({"wingarea", "wingspan", "chord", "location"} | _IGNORED_METRICS)
    m = {
        "metrics/Sw-sqft": child_value(el, "wingarea", "FT2", 0.0),
        "metrics/bw-ft": child_value(el, "wingspan", "FT", 0.0),
        "metrics/cbarw-ft": child_value(el, "chord", "FT", 0.0),
        "metrics/iw-rad": child_value(el, "wing_incidence", "RAD", 0.0),
        "metrics/Sh-sqft": child_value(el, "htailarea", "FT2", 0.0),
        "metrics/lh-ft": child_value(el, "htailarm", "FT", 0.0),
        "metrics/Sv-sqft": child_value(el, "vtailarea", "FT2", 0.0),
        "metrics/lv-ft": child_value(el, "vtailarm", "FT", 0.0),
    }
    m["metrics/iw-deg"] = m["metrics/iw-rad"] * (180.0 / math.pi)
    locs = {"AERORP": (0.0, 0.0, 0.0), "VRP": (0.0, 0.0, 0.0), "EYEPOINT": (0.0, 0.0, 0.0)}
    for loc in el.findall("location"):
        name = loc.attrib.get("name", "")
        if name not in locs:
            raise UnsupportedElement(loc, f"location name {name!r} (supported: AERORP, EYEPOINT, VRP)")
        locs[name] = triplet(loc, "IN")
    for k, prop in (("AERORP", "aero-rp"), ("EYEPOINT", "eyepoint"), ("VRP", "visualrefpoint")):
        for axis, v in zip("xyz", locs[k]):
            m[f"metrics/{prop}-{axis}-in"] = v
    return m, locs["AERORP"], locs["VRP"], locs["EYEPOINT"]


def _mass_balance(el: XNode) -> tuple:
    el.only({"ixx", "iyy", "izz", "ixy", "ixz", "iyz", "emptywt", "location", "pointmass", "documentation"})
    if el.attrib.get("negated_crossproduct_inertia", "true") != "true":
        raise UnsupportedElement(el, "negated_crossproduct_inertia other than true")
    inertia = {k: child_value(el, k, "SLUG*FT2", 0.0) for k in ("ixx", "iyy", "izz", "ixy", "ixz", "iyz")}
    empty = child_value(el, "emptywt", "LBS", 0.0)
    cg = (0.0, 0.0, 0.0)
    for loc in el.findall("location"):
        if loc.attrib.get("name", "CG") != "CG":
            raise UnsupportedElement(loc, "mass_balance location other than CG")
        cg = triplet(loc, "IN")
    pms = []
    for pm in el.findall("pointmass"):
        pm.only({"weight", "location"}, "inside <pointmass> (no <form>: point masses without their own inertia)")
        loc = pm.find("location")
        if loc is None:
            raise UnsupportedElement(pm, "pointmass without <location>")
        pms.append(PointMass(pm.attrib.get("name", ""), child_value(pm, "weight", "LBS"), triplet(loc, "IN")))
    return inertia, empty, cg, pms


_CONTACT_TAGS = {"location", "static_friction", "dynamic_friction", "rolling_friction", "spring_coeff",
                 "damping_coeff", "damping_coeff_rebound", "max_steer", "brake_group", "retractable",
                 "relaxation_velocity", "force_lag_filter", "wheel_slip_filter"}


def _ground(el: XNode) -> list:
    el.only({"contact", "documentation"})
    out = []
    for c in el.findall("contact"):
        c.only(_CONTACT_TAGS)
        kind = c.attrib.get("type", "BOGEY")
        if kind not in ("BOGEY", "STRUCTURE"):
            raise UnsupportedElement(c, f"contact type {kind!r}")
        loc = c.find("location")
        if loc is None:
            raise UnsupportedElement(c, "contact without <location>")
        out.append(Contact(c.attrib.get("name", ""), kind, triplet(loc, "IN")))
    return out


def _motor(path: Path) -> BrushlessMotor:
    root = parse_xml(path)
    if root.tag != "brushless_dc_motor":
        raise UnsupportedElement(root, "engine type not supported (supported: brushless_dc_motor)")
    root.only({"maxvolts", "velocityconstant", "coilresistance", "noloadcurrent", "documentation"})
    g = lambda t: child_value(root, t)  # noqa: E731
    return BrushlessMotor(root.attrib.get("name", ""), str(path), g("maxvolts"), g("velocityconstant"),
                          g("coilresistance"), g("noloadcurrent"))


def _propeller(path: Path, thr: XNode) -> Propeller:
    root = parse_xml(path)
    if root.tag != "propeller":
        raise UnsupportedElement(root, "thruster type not supported (supported: propeller)")
    root.only({"ixx", "diameter", "numblades", "gearratio", "constspeed", "table", "ct_factor", "cp_factor",
               "documentation"}, "inside <propeller> (fixed-pitch propellers only)")
    cs = root.find("constspeed")
    if cs is not None and cs.number() != 0.0:
        raise UnsupportedElement(cs, "constant-speed propellers are not supported")
    gr = child_value(root, "gearratio", None, 1.0)
    if gr != 1.0:
        raise UnsupportedElement(root.find("gearratio"), "gear ratio other than 1 is not supported")
    tables = {}
    for t in root.findall("table"):
        name = t.attrib.get("name", "")
        if name not in ("C_THRUST", "C_POWER"):
            raise UnsupportedElement(t, f"propeller table {name!r} (supported: C_THRUST, C_POWER)")
        if t.findall("independentVar"):
            raise UnsupportedElement(t, "propeller tables over a pitch (variable pitch) are not supported")
        tables[name] = t
    for name in ("C_THRUST", "C_POWER"):
        if name not in tables:
            raise UnsupportedElement(root, f"propeller without table {name}")
    thr.only({"location", "orient", "sense", "p_factor"})
    loc = thr.find("location")
    orient = thr.find("orient")
    sense_el = thr.find("sense")
    sense = 1.0
    if sense_el is not None:
        s = sense_el.number()
        sense = abs(s) / s
    pf = child_value(thr, "p_factor", None, 0.0)
    if pf != 0.0:
        raise UnsupportedElement(thr.find("p_factor"), "p_factor other than 0 is not supported")
    return Propeller(root.attrib.get("name", ""), str(path), child_value(root, "ixx", "SLUG*FT2", 0.0),
                     child_value(root, "diameter", "FT", 0.0), int(child_value(root, "numblades", None, 0.0)),
                     gr, child_value(root, "ct_factor", None, 1.0), child_value(root, "cp_factor", None, 1.0),
                     tables["C_THRUST"], tables["C_POWER"],
                     triplet(loc, "IN") if loc is not None else (0.0, 0.0, 0.0),
                     triplet(orient, "RAD") if orient is not None else (0.0, 0.0, 0.0), sense, pf)


def _propulsion(el: XNode, folder: Path, root: Path) -> list:
    el.only({"engine", "documentation"}, "inside <propulsion> (no tanks)")
    bases = [folder, folder / "Engines", root / "engine"]
    engines = []
    for e in el.findall("engine"):
        e.only({"thruster", "location", "orient", "feed"})
        name = e.attrib.get("file", "")
        motor = _motor(_find(e, name, bases, "engine"))
        thr = e.find("thruster")
        if thr is None:
            raise UnsupportedElement(e, "engine without <thruster>")
        prop = _propeller(_find(thr, thr.attrib.get("file", ""), bases, "thruster"), thr)
        engines.append(Engine(motor, prop))
    if len(engines) > 1:
        raise UnsupportedElement(el.findall("engine")[1], "more than one engine is not supported")
    return engines


_CHANNEL_COMPONENTS = {"pure_gain", "actuator", "fcs_function"}


def _fcs_doc(node: XNode, kind: str) -> FcsDoc:
    node.only({"property", "channel", "documentation"})
    decls = []
    for p in node.findall("property"):
        extra = set(p.attrib) - {"value"}
        if extra:
            raise UnsupportedElement(p, f"property attribute(s) {sorted(extra)} not supported")
        v = p.attrib.get("value")
        decls.append((p.data, float(v) if v is not None else None, p))
    chans = node.findall("channel")
    for ch in chans:
        if ch.attrib.get("execrate", "1") not in ("1", ""):
            raise UnsupportedElement(ch, "channel execrate other than 1")
        if "execute" in ch.attrib:
            raise UnsupportedElement(ch, "channel execute (on/off property)")
        ch.only(_CHANNEL_COMPONENTS | {"documentation"}, "in a channel (supported fcs components)")
    return FcsDoc(kind, node, decls, chans)


_AXES = ("LIFT", "DRAG", "SIDE", "ROLL", "PITCH", "YAW")


def _aero(el: XNode) -> tuple:
    el.only({"function", "axis", "documentation"})
    axes = {}
    for ax in el.findall("axis"):
        name = ax.attrib.get("name", "")
        if name not in _AXES:
            raise UnsupportedElement(ax, f"aerodynamic axis {name!r} (supported: {', '.join(_AXES)})")
        if "frame" in ax.attrib or "unit" in ax.attrib:
            raise UnsupportedElement(ax, "axis frame/unit attributes are not supported")
        ax.only({"function", "documentation"})
        axes.setdefault(name, []).extend(ax.findall("function"))
    return el.findall("function"), axes


def load_aircraft(root: Path | str, model: str) -> Aircraft:
    """The aircraft ``model`` under ``root`` (aircraft path '.', engine path 'engine', systems
    path 'systems', as fdm/jsbsim_wing.py sets them), every referenced file read."""
    root = Path(root)
    folder = root / model
    path = folder / f"{model}.xml"
    doc = parse_xml(path)
    if doc.tag != "fdm_config":
        raise UnsupportedElement(doc, "not a JSBSim aircraft file (root element fdm_config)")
    doc.only({"fileheader", "metrics", "mass_balance", "ground_reactions", "propulsion", "system",
              "flight_control", "aerodynamics"}, "in an aircraft file")
    files = [str(path)]
    m_el = doc.find("metrics")
    if m_el is None:
        raise UnsupportedElement(doc, "no <metrics>")
    metrics, aerorp, vrp, eye = _metrics(m_el)
    mb = doc.find("mass_balance")
    if mb is None:
        raise UnsupportedElement(doc, "no <mass_balance>")
    inertia, empty, cg, pms = _mass_balance(mb)
    gr = doc.find("ground_reactions")
    contacts = _ground(gr) if gr is not None else []
    pr = doc.find("propulsion")
    engines = _propulsion(pr, folder, root) if pr is not None else []
    for e in engines:
        files += [e.motor.file, e.propeller.file]
    fcs = []
    for s in doc.findall("system"):
        fname = s.attrib.get("file")
        if fname:
            p = _find(s, fname, [folder, folder / "Systems", root / "systems"], "system")
            files.append(str(p))
            sdoc = parse_xml(p)
            if sdoc.tag != "system":
                raise UnsupportedElement(sdoc, "system file whose root is not <system>")
            fcs.append(_fcs_doc(sdoc, "system"))
        else:
            fcs.append(_fcs_doc(s, "system"))
    fc = doc.find("flight_control")
    if fc is not None:
        fcs.append(_fcs_doc(fc, "flight_control"))
    ae = doc.find("aerodynamics")
    pre, axes, aero_node = [], {}, None
    if ae is not None:
        fname = ae.attrib.get("file")
        if fname:
            p = _find(ae, fname, [folder], "aerodynamics")
            files.append(str(p))
            ae = parse_xml(p)
            if ae.tag != "aerodynamics":
                raise UnsupportedElement(ae, "aerodynamics file whose root is not <aerodynamics>")
        pre, axes = _aero(ae)
        aero_node = ae
    return Aircraft(doc.attrib.get("name", model), str(path), str(folder), metrics, aerorp, vrp, eye, empty,
                    inertia, cg, pms, contacts, engines, fcs, pre, axes, aero_node, files)


def aircraft_names(root: Path | str) -> list:
    """Every aircraft folder under ``root`` holding ``<name>/<name>.xml``."""
    root = Path(root)
    return sorted(d.name for d in root.iterdir() if d.is_dir() and (d / f"{d.name}.xml").is_file())


__all__ = ["UnsupportedElement", "XNode", "parse_xml", "load_aircraft", "aircraft_names", "value_as", "triplet",
           "Aircraft", "Engine", "BrushlessMotor", "Propeller", "PointMass", "Contact", "FcsDoc"]

"""JSBSim's function algebra, tables and flight-control components as op-code arrays.

Owns the property store layout (one float64 array ``P`` of shape (n_properties, n): a row per
JSBSim property, a column per wing), the compiler that turns every ``<function>``,
``<fcs_function>``, ``<pure_gain>``, ``<actuator>``, ``<property value=...>`` and ``<table>`` into
rows of an int64 op-code array, and the one numba interpreter (``run_ops``) that executes a
stretch of op codes over all wings (loop over ops outside, over wings inside, so that every op
is a tight vectorisable loop). The interpreter knows no aircraft: everything specific sits in
the arrays. It must never touch the equations of motion (twin B's propagate) nor parse XML
(xmlmodel.py does).

Semantics follow JSBSim 1.3:
- math/FGFunction.cpp: sum (0 + p0 + p1 ...), product (1 * p0 * ...), difference (p0 - p1 - ...),
  quotient (HUGE_VAL when the divisor is 0), pow, exp, ln, log10, sqrt, abs, trigonometry,
  min/max (running comparison from +-HUGE_VAL), lt/le/gt/ge/eq/ne/and/or/not (1 or 0), ifthen
  (p0 != 0 selects p1), toradians/todegrees. Named aero functions are tied to GetValue and the
  pre-functions cached once a frame; evaluating them in declaration order gives the same values.
- math/FGTable.cpp: 1-D tables return the end values outside the breakpoints; 2-D and 3-D tables
  clamp each interpolation factor to [0, 1]; the interval is the first breakpoint >= key.
- models/flight_control/FGFCSComponent.cpp (inputs with '-' sign, Clip with Constrain, outputs
  written to the name and every <output>), FGGain.cpp (pure_gain: gain x input, gain a number or
  a property), FGFCSFunction.cpp (function value, times the input if any), FGActuator.cpp (lag:
  Tustin first-order filter ca = dt lag/(2 + dt lag), cb = (2 - dt lag)/(2 + dt lag), bypassed on
  the first run; rate_limit with the component's dt, also bypassed on the first run; then clip).
- models/FGFCS.cpp: throttle/mixture positions copied from the commands before the channels.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from fdm.array6dof.xmlmodel import UnsupportedElement, XNode

HUGE = math.inf  # HUGE_VAL

# op codes: [code, dst, a, b, c, e]
(OP_COPY, OP_ADD, OP_SUB, OP_MUL, OP_DIV, OP_POW, OP_MINACC, OP_MAXACC, OP_LT, OP_LE, OP_GT, OP_GE, OP_EQ,
 OP_NE, OP_AND, OP_OR, OP_NOT, OP_IFTHEN, OP_EXP, OP_LN, OP_LOG10, OP_SQRT, OP_ABS, OP_SIN, OP_COS, OP_TAN,
 OP_ASIN, OP_ACOS, OP_ATAN, OP_ATAN2, OP_NEG, OP_TABLE1, OP_TABLE2, OP_TABLE3, OP_CLIP, OP_ACTUATOR,
 OP_SETCONST, OP_INTERVAL, OP_TABLE1_AT, OP_TABLE2_AT, OP_SQRTPOS) = range(41)

_BINARY = {"quotient": OP_DIV, "pow": OP_POW, "lt": OP_LT, "le": OP_LE, "gt": OP_GT, "ge": OP_GE,
           "eq": OP_EQ, "ne": OP_NE, "atan2": OP_ATAN2}
_UNARY = {"exp": OP_EXP, "ln": OP_LN, "log10": OP_LOG10, "sqrt": OP_SQRT, "abs": OP_ABS, "sin": OP_SIN,
          "cos": OP_COS, "tan": OP_TAN, "asin": OP_ASIN, "acos": OP_ACOS, "atan": OP_ATAN, "not": OP_NOT}
_NARY = {"sum", "product", "difference", "min", "max", "and", "or"}
FUNCTION_OPS = set(_BINARY) | set(_UNARY) | _NARY | {"property", "value", "table", "ifthen", "toradians",
                                                     "todegrees", "p", "v", "t"}


def _py_op(code: int, a: float, b: float = 0.0, c: float = 0.0) -> float:
    """Constant folding: the same arithmetic as the kernel, in Python doubles."""
    if code == OP_ADD:
        return a + b
    if code == OP_SUB:
        return a - b
    if code == OP_MUL:
        return a * b
    if code == OP_DIV:
        return a / b if b != 0.0 else HUGE
    if code == OP_POW:
        try:
            return math.pow(a, b)
        except (ValueError, OverflowError):
            return math.nan
    if code == OP_MINACC:
        return b if b < a else a
    if code == OP_MAXACC:
        return b if b > a else a
    if code == OP_NEG:
        return -a
    if code == OP_COPY:
        return a
    raise KeyError(code)


class Store:
    """Property names -> rows of P, with initial values, constants and scratch rows."""

    def __init__(self):
        self.names: list[str] = []
        self.index: dict[str, int] = {}
        self.init: list[float] = []
        self.writable: set[str] = set()
        self._consts: dict[float, int] = {}
        self._ntmp = 0

    def add(self, name: str, value: float = 0.0, writable: bool = True) -> int:
        if name in self.index:
            return self.index[name]
        self.index[name] = len(self.names)
        self.names.append(name)
        self.init.append(float(value))
        if writable:
            self.writable.add(name)
        return self.index[name]

    def has(self, name: str) -> bool:
        return name in self.index

    def const(self, value: float) -> int:
        key = float(value)
        if key in self._consts and not math.isnan(key):
            return self._consts[key]
        r = self.add(f"#const[{len(self._consts)}]={key!r}", key, writable=False)
        self._consts[key] = r
        return r

    def is_const(self, row: int) -> bool:
        return self.names[row].startswith("#const")

    def value(self, row: int) -> float:
        return self.init[row]

    def tmp(self) -> int:
        self._ntmp += 1
        return self.add(f"#tmp[{self._ntmp}]", 0.0, writable=False)

    def array(self, n: int) -> np.ndarray:
        return np.repeat(np.asarray(self.init, dtype=np.float64)[:, None], n, axis=1)


class Tables:
    """Every table's breakpoints and data, flat; ``tabi[k]`` = kind, rows, cols, key offsets, data offset."""

    def __init__(self):
        self.f: list[float] = []
        self.i: list[list[int]] = []

    def _put(self, vals) -> int:
        off = len(self.f)
        self.f.extend(float(v) for v in vals)
        return off

    def add_1d(self, keys, vals) -> int:
        self.i.append([1, len(keys), 1, self._put(keys), 0, self._put(vals)])
        return len(self.i) - 1

    def add_2d(self, rkeys, ckeys, data) -> int:
        flat = [v for row in data for v in row]
        self.i.append([2, len(rkeys), len(ckeys), self._put(rkeys), self._put(ckeys), self._put(flat)])
        return len(self.i) - 1

    def add_3d(self, tkeys, subtables) -> int:
        first = len(self.i) + 1
        self.i.append([3, len(tkeys), first, self._put(tkeys), 0, 0])
        me = len(self.i) - 1
        for rk, ck, d in subtables:
            self.add_2d(rk, ck, d)
        return me

    def arrays(self):
        ti = np.asarray(self.i if self.i else [[0] * 6], dtype=np.int64)
        tf = np.asarray(self.f if self.f else [0.0], dtype=np.float64)
        return ti, tf


def _numbers(node: XNode) -> list:
    out = []
    for line in node.text.splitlines():
        toks = line.split()
        if not toks:
            continue
        try:
            out.append([float(t) for t in toks])
        except ValueError:
            raise UnsupportedElement(node, f"non-numeric table data {line.strip()!r}") from None
    return out


def _check_increasing(node: XNode, keys, what: str) -> None:
    for a, b in zip(keys, keys[1:]):
        if not b > a:
            raise UnsupportedElement(node, f"{what} breakpoints are not strictly increasing ({a}, {b})")


def parse_table_data(node: XNode) -> tuple:
    """(kind, payload) of a <table>: 1-D (keys, values), 2-D (rows, cols, data), 3-D [(tkey, 2-D)...]."""
    datas = node.findall("tableData")
    if not datas:
        raise UnsupportedElement(node, "table without <tableData>")
    if len(datas) > 1 or "breakPoint" in datas[0].attrib:
        subs, tkeys = [], []
        for d in datas:
            if "breakPoint" not in d.attrib:
                raise UnsupportedElement(d, "3-D table data without breakPoint")
            tkeys.append(float(d.attrib["breakPoint"]))
            subs.append(_parse_2d(d))
        _check_increasing(node, tkeys, "table")
        return 3, (tkeys, subs)
    rows = _numbers(datas[0])
    if rows and all(len(r) == 2 for r in rows):
        keys = [r[0] for r in rows]
        _check_increasing(datas[0], keys, "row")
        return 1, (keys, [r[1] for r in rows])
    return 2, _parse_2d(datas[0])


def _parse_2d(d: XNode) -> tuple:
    rows = _numbers(d)
    if len(rows) < 2:
        raise UnsupportedElement(d, "2-D table needs a column-key line and at least one row")
    ckeys = rows[0]
    data, rkeys = [], []
    for r in rows[1:]:
        if len(r) != len(ckeys) + 1:
            raise UnsupportedElement(d, f"2-D table row of {len(r)} numbers, expected {len(ckeys) + 1}")
        rkeys.append(r[0])
        data.append(r[1:])
    _check_increasing(d, rkeys, "row")
    _check_increasing(d, ckeys, "column")
    return rkeys, ckeys, data


class Compiler:
    """Emits op rows into ``ops`` for functions and fcs components, resolving property names."""

    def __init__(self, store: Store, tables: Tables, resolve):
        self.s = store
        self.t = tables
        self.resolve = resolve  # (name, node) -> row, raises UnsupportedElement if unknown
        self.ops: list[list[int]] = []
        self.fpar: list[float] = []
        self.actuator_state_rows: list[int] = []

    def emit(self, code, dst, a=0, b=0, c=0, e=0) -> int:
        self.ops.append([code, dst, a, b, c, e])
        return dst

    # ----------------------------------------------------------- function algebra
    def _prop(self, node: XNode) -> int:
        name = node.data
        sign = 1.0
        if name.startswith("-"):
            sign, name = -1.0, name[1:]
        r = self.resolve(name, node)
        if sign < 0:
            return self.emit(OP_NEG, self.s.tmp(), r)
        return r

    def _fold(self, code, a, b=None):
        s = self.s
        if s.is_const(a) and (b is None or s.is_const(b)):
            return s.const(_py_op(code, s.value(a), s.value(b) if b is not None else 0.0))
        return None

    def _bin(self, code, a, b):
        f = self._fold(code, a, b)
        if f is not None and code in (OP_ADD, OP_SUB, OP_MUL, OP_DIV, OP_MINACC, OP_MAXACC):
            return f
        return self.emit(code, self.s.tmp(), a, b)

    def expr(self, node: XNode) -> int:
        tag = node.tag
        if tag in ("property", "p"):
            return self._prop(node)
        if tag in ("value", "v"):
            return self.s.const(node.number())
        if tag in ("table", "t"):
            return self.table(node)
        if tag not in FUNCTION_OPS:
            raise UnsupportedElement(node, f"function operation not supported (supported: "
                                           f"{', '.join(sorted(FUNCTION_OPS))})")
        args = [self.expr(c) for c in node.children if c.tag != "documentation"]
        if tag == "sum":
            acc = args[0] if args else self.s.const(0.0)
            for a in args[1:]:
                acc = self._bin(OP_ADD, acc, a)
            return acc
        if tag == "product":
            acc = args[0] if args else self.s.const(1.0)
            for a in args[1:]:
                acc = self._bin(OP_MUL, acc, a)
            return acc
        if tag == "difference":
            self._nargs(node, args, 1, None)
            acc = args[0]
            for a in args[1:]:
                acc = self._bin(OP_SUB, acc, a)
            return acc
        if tag in ("min", "max"):
            self._nargs(node, args, 1, None)
            acc = self.s.const(HUGE if tag == "min" else -HUGE)
            code = OP_MINACC if tag == "min" else OP_MAXACC
            for a in args:
                acc = self._bin(code, acc, a)
            return acc
        if tag in ("and", "or"):
            self._nargs(node, args, 1, None)
            code = OP_AND if tag == "and" else OP_OR
            acc = self.emit(OP_NE, self.s.tmp(), args[0], self.s.const(0.0))
            for a in args[1:]:
                acc = self.emit(code, self.s.tmp(), acc, a)
            return acc
        if tag in _BINARY:
            self._nargs(node, args, 2, 2)
            return self._bin(_BINARY[tag], args[0], args[1])
        if tag in _UNARY:
            self._nargs(node, args, 1, 1)
            return self.emit(_UNARY[tag], self.s.tmp(), args[0])
        if tag == "ifthen":
            self._nargs(node, args, 3, 3)
            return self.emit(OP_IFTHEN, self.s.tmp(), args[0], args[1], args[2])
        if tag == "toradians":
            self._nargs(node, args, 1, 1)
            return self._bin(OP_MUL, args[0], self.s.const(math.pi / 180.0))
        if tag == "todegrees":
            self._nargs(node, args, 1, 1)
            return self._bin(OP_MUL, args[0], self.s.const(180.0 / math.pi))
        raise UnsupportedElement(node, "function operation not supported")

    @staticmethod
    def _nargs(node, args, lo, hi):
        if len(args) < lo or (hi is not None and len(args) > hi):
            raise UnsupportedElement(node, f"takes {lo}{'' if hi == lo else '..' + (str(hi) if hi else 'n')}"
                                           f" arguments, got {len(args)}")

    def table(self, node: XNode) -> int:
        if "name" in node.attrib:
            raise UnsupportedElement(node, "named (property-tied) tables inside functions are not supported")
        node.only({"independentVar", "tableData", "documentation"})
        ivs = {"row": None, "column": None, "table": None}
        for iv in node.findall("independentVar"):
            look = iv.attrib.get("lookup", "row")
            if look not in ivs or ivs[look] is not None:
                raise UnsupportedElement(iv, f"independentVar lookup {look!r}")
            ivs[look] = self._prop(iv)
        kind, payload = parse_table_data(node)
        need = {1: ("row",), 2: ("row", "column"), 3: ("row", "column", "table")}[kind]
        for k in need:
            if ivs[k] is None:
                raise UnsupportedElement(node, f"{kind}-D table without a {k} independentVar")
        if kind == 1:
            tid = self.t.add_1d(*payload)
            return self.emit(OP_TABLE1, self.s.tmp(), tid, ivs["row"])
        if kind == 2:
            tid = self.t.add_2d(*payload)
            return self.emit(OP_TABLE2, self.s.tmp(), tid, ivs["row"], ivs["column"])
        tkeys, subs = payload
        tid = self.t.add_3d(tkeys, subs)
        return self.emit(OP_TABLE3, self.s.tmp(), tid, ivs["row"], ivs["column"], ivs["table"])

    def function(self, fn: XNode, dst: int) -> None:
        """A <function> element's value into row ``dst``."""
        kids = [c for c in fn.children if c.tag not in ("description", "documentation")]
        if len(kids) != 1:
            raise UnsupportedElement(fn, f"a function holds exactly one operation, found {len(kids)}")
        r = self.expr(kids[0])
        self.move(r, dst)

    def move(self, src: int, dst: int) -> None:
        if src == dst:
            return
        last = self.ops[-1] if self.ops else None
        # retarget the op that produced a scratch row instead of copying it
        if last is not None and last[1] == src and self.s.names[src].startswith("#tmp"):
            last[1] = dst
        else:
            self.emit(OP_COPY, dst, src)

    # ----------------------------------------------------------- fcs components
    def param(self, text: str, node: XNode) -> int:
        """FGParameterValue: a number or a (possibly '-'-signed) property."""
        t = text.strip()
        try:
            return self.s.const(float(t))
        except ValueError:
            pass
        sign = 1.0
        if t.startswith("-"):
            sign, t = -1.0, t[1:]
        r = self.resolve(t, node)
        return self.emit(OP_NEG, self.s.tmp(), r) if sign < 0 else r

    def _input(self, comp: XNode) -> int:
        ins = comp.findall("input")
        if len(ins) != 1:
            raise UnsupportedElement(comp, f"expects one <input>, found {len(ins)}")
        return self._prop(ins[0])

    def _clip(self, comp: XNode, r: int) -> int:
        cl = comp.find("clipto")
        if cl is None:
            return r
        cl.only({"min", "max"})
        if "type" in cl.attrib:
            raise UnsupportedElement(cl, "cyclic clipto is not supported")
        mn, mx = cl.find("min"), cl.find("max")
        if mn is None or mx is None:
            raise UnsupportedElement(cl, "clipto needs <min> and <max>")
        lo, hi = self.param(mn.data, mn), self.param(mx.data, mx)
        out = self.s.tmp()
        self.emit(OP_CLIP, out, r, lo, hi)
        return out

    def _outputs(self, comp: XNode, r: int, names: list) -> None:
        rows = [self.resolve(n, comp) for n in names]
        self.move(r, rows[0])
        for row in rows[1:]:
            self.emit(OP_COPY, row, rows[0])

    def component(self, comp: XNode, dt: float, names: list) -> None:
        """One channel component; ``names`` = its name property then its <output> properties."""
        tag = comp.tag
        if tag == "pure_gain":
            comp.only({"input", "gain", "clipto", "output", "documentation"})
            x = self._input(comp)
            g = comp.find("gain")
            gain = self.param(g.data, g) if g is not None else self.s.const(1.0)
            r = self.emit(OP_MUL, self.s.tmp(), gain, x)
            self._outputs(comp, self._clip(comp, r), names)
        elif tag == "fcs_function":
            comp.only({"function", "input", "clipto", "output", "documentation"})
            fn = comp.find("function")
            if fn is None:
                raise UnsupportedElement(comp, "fcs_function without <function>")
            if "name" in fn.attrib:
                raise UnsupportedElement(fn, "named function inside an fcs_function")
            r = self.s.tmp()
            self.function(fn, r)
            if comp.findall("input"):
                r = self.emit(OP_MUL, self.s.tmp(), r, self._input(comp))
            self._outputs(comp, self._clip(comp, r), names)
        elif tag == "actuator":
            comp.only({"input", "lag", "rate_limit", "clipto", "output", "documentation"},
                      "inside <actuator> (supported: lag, rate_limit, clipto)")
            x = self._input(comp)
            lag_el = comp.find("lag")
            flags = 0
            base = len(self.fpar)
            ca = cb = 0.0
            if lag_el is not None:
                try:
                    lag = float(lag_el.data)
                except ValueError:
                    raise UnsupportedElement(lag_el, "a property-valued lag is not supported") from None
                denom = 2.0 + dt * lag
                ca, cb = dt * lag / denom, (2.0 - dt * lag) / denom
                flags |= 1
            incr = decr = math.nan
            for rl in comp.findall("rate_limit"):
                try:
                    v = float(rl.data)
                except ValueError:
                    raise UnsupportedElement(rl, "a property-valued rate_limit is not supported") from None
                sense = rl.attrib.get("sense", "")
                if sense.startswith("incr"):
                    incr = v
                elif sense.startswith("decr"):
                    decr = v
                elif sense:
                    raise UnsupportedElement(rl, f"rate_limit sense {sense!r}")
                else:
                    incr = decr = v
                flags |= 2
            self.fpar.extend([ca, cb, dt, incr, decr])
            # per-wing state rows: previous lag input, lag output, rate-limit output, initialized
            st = self.s.add(f"#actuator[{names[0]}]/lag-in", 0.0, writable=False)
            for k in ("lag-out", "ratelim-out", "initialized"):
                self.s.add(f"#actuator[{names[0]}]/{k}", 0.0, writable=False)
            self.actuator_state_rows.append(st)
            r = self.emit(OP_ACTUATOR, self.s.tmp(), x, st, base, flags)
            self._outputs(comp, self._clip(comp, r), names)
        else:
            raise UnsupportedElement(comp, "fcs component not supported (supported: pure_gain, actuator, "
                                           "fcs_function)")

    def arrays(self):
        ops = np.asarray(self.ops if self.ops else [[OP_COPY, 0, 0, 0, 0, 0]], dtype=np.int64)
        fpar = np.asarray(self.fpar if self.fpar else [0.0], dtype=np.float64)
        return ops, fpar


def specialize_pow(ops, store):
    """<pow> with a constant exponent of 2 or 0.5 (the pack's emf^2 and square roots): x*x and sqrt(x)
    (for x > 0; pow itself otherwise) instead of a general pow. Both are correctly rounded; std::pow
    agrees with them but for about one value in a thousand, by one unit in the last place."""
    ops = ops.copy()
    for k in range(ops.shape[0]):
        if ops[k, 0] != OP_POW or not store.is_const(int(ops[k, 3])):
            continue
        e = store.value(int(ops[k, 3]))
        if e == 2.0:
            ops[k, 0] = OP_MUL
            ops[k, 3] = ops[k, 2]
        elif e == 0.5:
            ops[k, 0] = OP_SQRTPOS
    return ops


def share_intervals(ops, ti, tf, store, segments):
    """Common-subexpression pass over the op codes: 1-D tables and the rows of 2-D tables that read the
    same key row through the same breakpoints (the aerodynamic tables keyed on aero/alpha-deg, say) find
    their interval once per wing and segment (OP_INTERVAL) instead of once per table. Only keys that no op
    of the segment writes are shared, so every table sees the key it would have read; the interval and
    the interpolation factor are FGTable's (models/FGTable.cpp GetValue, as table1/table2 here), so the
    values are the same bit for bit. ``segments`` are (lo, hi) op ranges run separately; returns the new
    ops and segment bounds."""
    out = []
    bounds = []
    for lo, hi in segments:
        seg = ops[lo:hi]
        written = set(int(r) for r in seg[:, 1])
        for row in seg[seg[:, 0] == OP_ACTUATOR]:
            written.update(int(row[3]) + k for k in range(4))
        groups = {}
        for k, row in enumerate(seg):
            code, key = int(row[0]), int(row[3])
            if code not in (OP_TABLE1, OP_TABLE2) or key in written:
                continue
            tid = int(row[2])
            nk, koff = int(ti[tid, 1]), int(ti[tid, 3])
            if nk < 2:
                continue
            groups.setdefault((key, tuple(tf[koff:koff + nk].tolist())), []).append(k)
        first = {}
        for (key, _), members in groups.items():
            if len(members) < 2:
                continue
            r_row = store.tmp()
            f_row = store.tmp()
            first[members[0]] = (key, r_row, f_row)
            for k in members:
                seg[k] = seg[k].copy()
            for k in members:
                row = seg[k]
                if row[0] == OP_TABLE1:
                    seg[k] = [OP_TABLE1_AT, row[1], row[2], r_row, f_row, 0]
                else:
                    seg[k] = [OP_TABLE2_AT, row[1], row[2], r_row, row[4], f_row]
        start = len(out)
        for k, row in enumerate(seg):
            if k in first:
                key, r_row, f_row = first[k]
                out.append([OP_INTERVAL, r_row, int(row[2]), key, f_row, 0])
            out.append([int(v) for v in row])
        bounds.append((start, len(out)))
    return np.asarray(out if out else [[OP_COPY, 0, 0, 0, 0, 0]], dtype=np.int64), bounds


# ------------------------------------------------------------------ the kernel
@njit(cache=True, inline="always", error_model="numpy")
def _interval(tf, off, nk, key):
    # FGTable: the first breakpoint >= key (keys strictly increasing), searched from 1
    lo = 1
    hi = nk - 1
    while lo < hi:
        mid = (lo + hi) >> 1
        if tf[off + mid] < key:
            lo = mid + 1
        else:
            hi = mid
    return lo


@njit(cache=True, error_model="numpy")
def table1(tf, nk, koff, doff, key):
    if key <= tf[koff]:
        return tf[doff]
    if key >= tf[koff + nk - 1]:
        return tf[doff + nk - 1]
    r = _interval(tf, koff, nk, key)
    x0 = tf[koff + r - 1]
    factor = (key - x0) / (tf[koff + r] - x0)
    y0 = tf[doff + r - 1]
    return factor * (tf[doff + r] - y0) + y0


@njit(cache=True, error_model="numpy")
def table2(tf, nr, nc, roff, coff, doff, rkey, ckey):
    if nc == 1:
        return table1(tf, nr, roff, doff, rkey)
    c = _interval(tf, coff, nc, ckey)
    x0 = tf[coff + c - 1]
    cf = (ckey - x0) / (tf[coff + c] - x0)
    if cf < 0.0:
        cf = 0.0
    elif cf > 1.0:
        cf = 1.0
    if nr == 1:
        y0 = tf[doff + c - 1]
        return cf * (tf[doff + c] - y0) + y0
    r = _interval(tf, roff, nr, rkey)
    x0 = tf[roff + r - 1]
    rf = (rkey - x0) / (tf[roff + r] - x0)
    if rf < 0.0:
        rf = 0.0
    elif rf > 1.0:
        rf = 1.0
    a0 = tf[doff + (r - 1) * nc + c - 1]
    a1 = tf[doff + r * nc + c - 1]
    b0 = tf[doff + (r - 1) * nc + c]
    b1 = tf[doff + r * nc + c]
    col1 = rf * a1 + (1.0 - rf) * a0
    col2 = rf * b1 + (1.0 - rf) * b0
    return cf * (col2 - col1) + col1


@njit(cache=True, error_model="numpy")
def table_value(ti, tf, tid, x, y, z):
    kind = ti[tid, 0]
    if kind == 1:
        return table1(tf, ti[tid, 1], ti[tid, 3], ti[tid, 5], x)
    if kind == 2:
        return table2(tf, ti[tid, 1], ti[tid, 2], ti[tid, 3], ti[tid, 4], ti[tid, 5], x, y)
    nt = ti[tid, 1]
    first = ti[tid, 2]
    koff = ti[tid, 3]
    if nt == 1:
        t = first
        return table2(tf, ti[t, 1], ti[t, 2], ti[t, 3], ti[t, 4], ti[t, 5], x, y)
    r = _interval(tf, koff, nt, z)
    x0 = tf[koff + r - 1]
    f = (z - x0) / (tf[koff + r] - x0)
    if f < 0.0:
        f = 0.0
    elif f > 1.0:
        f = 1.0
    t0 = first + r - 1
    t1 = first + r
    y0 = table2(tf, ti[t0, 1], ti[t0, 2], ti[t0, 3], ti[t0, 4], ti[t0, 5], x, y)
    y1 = table2(tf, ti[t1, 1], ti[t1, 2], ti[t1, 3], ti[t1, 4], ti[t1, 5], x, y)
    return f * (y1 - y0) + y0


@njit(cache=True, error_model="numpy")
def run_ops(P, ops, fpar, ti, tf, lo, hi):
    """Execute op rows lo..hi-1 over every column (wing) of P."""
    n = P.shape[1]
    for k in range(lo, hi):
        code = ops[k, 0]
        d = ops[k, 1]
        a = ops[k, 2]
        b = ops[k, 3]
        c = ops[k, 4]
        if code == OP_COPY:
            for i in range(n):
                P[d, i] = P[a, i]
        elif code == OP_ADD:
            for i in range(n):
                P[d, i] = P[a, i] + P[b, i]
        elif code == OP_SUB:
            for i in range(n):
                P[d, i] = P[a, i] - P[b, i]
        elif code == OP_MUL:
            for i in range(n):
                P[d, i] = P[a, i] * P[b, i]
        elif code == OP_DIV:
            for i in range(n):
                y = P[b, i]
                P[d, i] = P[a, i] / y if y != 0.0 else np.inf
        elif code == OP_POW:
            for i in range(n):
                P[d, i] = P[a, i] ** P[b, i]
        elif code == OP_MINACC:
            for i in range(n):
                x = P[b, i]
                acc = P[a, i]
                P[d, i] = x if x < acc else acc
        elif code == OP_MAXACC:
            for i in range(n):
                x = P[b, i]
                acc = P[a, i]
                P[d, i] = x if x > acc else acc
        elif code == OP_LT:
            for i in range(n):
                P[d, i] = 1.0 if P[a, i] < P[b, i] else 0.0
        elif code == OP_LE:
            for i in range(n):
                P[d, i] = 1.0 if P[a, i] <= P[b, i] else 0.0
        elif code == OP_GT:
            for i in range(n):
                P[d, i] = 1.0 if P[a, i] > P[b, i] else 0.0
        elif code == OP_GE:
            for i in range(n):
                P[d, i] = 1.0 if P[a, i] >= P[b, i] else 0.0
        elif code == OP_EQ:
            for i in range(n):
                P[d, i] = 1.0 if P[a, i] == P[b, i] else 0.0
        elif code == OP_NE:
            for i in range(n):
                P[d, i] = 1.0 if P[a, i] != P[b, i] else 0.0
        elif code == OP_AND:
            for i in range(n):
                P[d, i] = 1.0 if (P[a, i] != 0.0 and P[b, i] != 0.0) else 0.0
        elif code == OP_OR:
            for i in range(n):
                P[d, i] = 1.0 if (P[a, i] != 0.0 or P[b, i] != 0.0) else 0.0
        elif code == OP_NOT:
            for i in range(n):
                P[d, i] = 1.0 if P[a, i] == 0.0 else 0.0
        elif code == OP_IFTHEN:
            for i in range(n):
                P[d, i] = P[b, i] if P[a, i] != 0.0 else P[c, i]
        elif code == OP_EXP:
            for i in range(n):
                P[d, i] = math.exp(P[a, i])
        elif code == OP_LN:
            for i in range(n):
                x = P[a, i]
                P[d, i] = math.log(x) if x > 0.0 else (-np.inf if x == 0.0 else np.nan)
        elif code == OP_LOG10:
            for i in range(n):
                x = P[a, i]
                P[d, i] = math.log10(x) if x > 0.0 else (-np.inf if x == 0.0 else np.nan)
        elif code == OP_SQRT:
            for i in range(n):
                x = P[a, i]
                P[d, i] = math.sqrt(x) if x >= 0.0 else np.nan
        elif code == OP_ABS:
            for i in range(n):
                P[d, i] = abs(P[a, i])
        elif code == OP_SIN:
            for i in range(n):
                P[d, i] = math.sin(P[a, i])
        elif code == OP_COS:
            for i in range(n):
                P[d, i] = math.cos(P[a, i])
        elif code == OP_TAN:
            for i in range(n):
                P[d, i] = math.tan(P[a, i])
        elif code == OP_ASIN:
            for i in range(n):
                x = P[a, i]
                P[d, i] = math.asin(x) if -1.0 <= x <= 1.0 else np.nan
        elif code == OP_ACOS:
            for i in range(n):
                x = P[a, i]
                P[d, i] = math.acos(x) if -1.0 <= x <= 1.0 else np.nan
        elif code == OP_ATAN:
            for i in range(n):
                P[d, i] = math.atan(P[a, i])
        elif code == OP_ATAN2:
            for i in range(n):
                P[d, i] = math.atan2(P[a, i], P[b, i])
        elif code == OP_NEG:
            for i in range(n):
                P[d, i] = -P[a, i]
        elif code == OP_TABLE1:
            nk = ti[a, 1]
            koff = ti[a, 3]
            doff = ti[a, 5]
            for i in range(n):
                P[d, i] = table1(tf, nk, koff, doff, P[b, i])
        elif code == OP_TABLE2:
            nr = ti[a, 1]
            nc = ti[a, 2]
            roff = ti[a, 3]
            coff = ti[a, 4]
            doff = ti[a, 5]
            for i in range(n):
                P[d, i] = table2(tf, nr, nc, roff, coff, doff, P[b, i], P[c, i])
        elif code == OP_SQRTPOS:
            for i in range(n):
                x = P[a, i]
                P[d, i] = math.sqrt(x) if x > 0.0 else x ** P[b, i]
        elif code == OP_INTERVAL:
            # FGTable's interval of the key in table a's breakpoints: r = 0 below the first, nk at or above
            # the last, else the first breakpoint >= key (from 1) with its factor
            nk = ti[a, 1]
            koff = ti[a, 3]
            lo_k = tf[koff]
            hi_k = tf[koff + nk - 1]
            for i in range(n):
                key = P[b, i]
                if key <= lo_k:
                    P[d, i] = 0.0
                    P[c, i] = 0.0
                elif key >= hi_k:
                    P[d, i] = nk
                    P[c, i] = 1.0
                else:
                    r = _interval(tf, koff, nk, key)
                    x0 = tf[koff + r - 1]
                    P[d, i] = r
                    P[c, i] = (key - x0) / (tf[koff + r] - x0)
        elif code == OP_TABLE1_AT:
            nk = ti[a, 1]
            doff = ti[a, 5]
            for i in range(n):
                r = int(P[b, i])
                if r == 0:
                    P[d, i] = tf[doff]
                elif r == nk:
                    P[d, i] = tf[doff + nk - 1]
                else:
                    y0 = tf[doff + r - 1]
                    P[d, i] = P[c, i] * (tf[doff + r] - y0) + y0
        elif code == OP_TABLE2_AT:
            nr = ti[a, 1]
            nc = ti[a, 2]
            coff = ti[a, 4]
            doff = ti[a, 5]
            e = ops[k, 5]
            for i in range(n):
                r = int(P[b, i])
                if r == 0:
                    r = 1
                    rf = 0.0
                elif r == nr:
                    r = nr - 1
                    rf = 1.0
                else:
                    rf = P[e, i]
                if nc == 1:
                    # table1 on the rows: below/above the ends it gives the end values
                    if int(P[b, i]) == 0:
                        P[d, i] = tf[doff]
                    elif int(P[b, i]) == nr:
                        P[d, i] = tf[doff + nr - 1]
                    else:
                        y0 = tf[doff + r - 1]
                        P[d, i] = rf * (tf[doff + r] - y0) + y0
                    continue
                ckey = P[c, i]
                cc = _interval(tf, coff, nc, ckey)
                x0 = tf[coff + cc - 1]
                cf = (ckey - x0) / (tf[coff + cc] - x0)
                if cf < 0.0:
                    cf = 0.0
                elif cf > 1.0:
                    cf = 1.0
                a0 = tf[doff + (r - 1) * nc + cc - 1]
                a1 = tf[doff + r * nc + cc - 1]
                b0 = tf[doff + (r - 1) * nc + cc]
                b1 = tf[doff + r * nc + cc]
                col1 = rf * a1 + (1.0 - rf) * a0
                col2 = rf * b1 + (1.0 - rf) * b0
                P[d, i] = cf * (col2 - col1) + col1
        elif code == OP_TABLE3:
            e = ops[k, 5]
            for i in range(n):
                P[d, i] = table_value(ti, tf, a, P[b, i], P[c, i], P[e, i])
        elif code == OP_CLIP:
            for i in range(n):
                x = P[a, i]
                vmin = P[b, i]
                vmax = P[c, i]
                if vmax - vmin >= 0.0:
                    if x < vmin:
                        x = vmin
                    elif x > vmax:
                        x = vmax
                P[d, i] = x
        elif code == OP_ACTUATOR:
            flags = ops[k, 5]
            ca = fpar[c]
            cb = fpar[c + 1]
            dt = fpar[c + 2]
            incr = fpar[c + 3]
            decr = fpar[c + 4]
            for i in range(n):
                out = P[a, i]
                init = P[b + 3, i] != 0.0
                if flags & 1:
                    x = out
                    if init:
                        out = ca * (x + P[b, i]) + P[b + 1, i] * cb
                    P[b, i] = x
                    P[b + 1, i] = out
                if flags & 2:
                    x = out
                    if init:
                        delta = x - P[b + 2, i]
                        if not math.isnan(incr):
                            if delta > dt * incr:
                                out = P[b + 2, i] + incr * dt
                        if not math.isnan(decr):
                            if delta < dt * (-decr):
                                out = P[b + 2, i] + (-decr) * dt
                    P[b + 2, i] = out
                P[b + 3, i] = 1.0
                P[d, i] = out
        elif code == OP_SETCONST:
            v = fpar[a]
            for i in range(n):
                P[d, i] = v

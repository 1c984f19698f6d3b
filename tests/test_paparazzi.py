"""formation.law: paparazzi, held to a second statement of the dcf module's formulas written here, apart
from formation/paparazzi.py and formation/laws.py: random scenarios through the node, and the known
cases by name (the long way round, truncation bias, the fifth neighbour, nei_id 0, the boot window,
the broadcast schedule, safe mode)."""

import math

import numpy as np
import pytest

from autopilot.gvf import GVFParams, circle_turn_rate, paparazzi_circle_bank, paparazzi_circle_eval, turn_rate
from experiments.simulation.config import parse_config
from formation.laws import ConsensusLaw, LawSettings
from formation.node import Kind, Message, OwnSense
from formation.paparazzi import PaparazziNode, PaparazziSettings, RegTable
from tests.conftest import on_circle

F = np.float32
EPS32 = float(np.finfo(np.float32).eps)


# --- the module, stated again: scalar float32 steps in the order of the C source ---------------------------
def ref_store(theta_sent: float) -> int:
    """What the receiver's int16 slot holds for a phase sent as float32: trunc(f32(theta) * 1800 / pi)."""
    x = float(F(theta_sent) * F(1800)) / math.pi
    return int(x) if x >= 0 else -int(-x)  # toward zero


def ref_rad(tenths: int) -> F:
    return F(tenths * math.pi / 1800.0)


def ref_u(x, y, xc, yc, rows, now_ms, s, k, timeout_ms):
    """u of the task: rows are (id, theta int16, sigma int16, last_ms); id -1 is an empty slot."""
    t1 = np.arctan2(F(y) - F(yc), F(x) - F(xc))
    u, used = F(0.0), 0
    for ident, theta, sigma, last in rows:
        if ident == -1:
            continue
        if (now_ms - last) % 2**32 > timeout_ms:
            continue
        t2, td = ref_rad(theta), ref_rad(sigma)
        c1, s1, c2, s2 = np.cos(t1), np.sin(t1), np.cos(t2), np.sin(t2)
        e = np.arctan2(c2 * s1 - s2 * c1, c1 * c2 + s1 * s2) - F(s) * td
        u = F(u + e)
        used += 1
    return float(u * (F(-s) * F(k))), used


def node_for(ac, s=1, k=10.0, timeout_ms=1500, broadtime_ms=200, boot_s=0.0, radius=30.0, max_neighbors=4):
    return PaparazziNode(ac, PaparazziSettings((0.0, 0.0), radius, s, k, timeout_ms, broadtime_ms, max_neighbors, boot_s))


def own_at(theta, r=30.0):
    return OwnSense(r * math.cos(theta), r * math.sin(theta), 0.0, True, 11.0)


def theta_msg(src, dst, theta):
    return Message(src, dst, Kind.THETA, 0.0, float(F(theta)))


def f32_bound(k, n):
    """How far two float32 evaluations of the same formulas may differ: a few roundings of each of the n
    errors (each within pi + the offset < 2 pi) and of their sum, times k."""
    return 8.0 * EPS32 * k * (n + 1) * 2.0 * math.pi


# --- random scenarios ----------------------------------------------------------------------------------------
def test_random_scenarios_match_the_statement_of_the_module():
    rng = np.random.default_rng(24)
    checked = {"rows_used": 0, "rows_stale": 0, "long_way": 0}
    for case in range(3000):
        s = int(rng.choice([-1, 1]))
        k = float(rng.choice([10.0, rng.uniform(0.5, 40.0)]))
        timeout_ms = int(rng.choice([1500, 2000, int(rng.integers(100, 5000))]))
        node = node_for(7, s, k, timeout_ms, boot_s=float(rng.uniform(0.0, 5.0)))
        boot = node.settings.boot_s
        n_nei = int(rng.integers(0, 5))
        ids = [int(i) for i in rng.choice(np.arange(1, 60), n_nei, replace=False) if i != 7]
        rows = []
        t_now = boot + float(rng.uniform(6.0, 100.0))
        now_ms = math.floor((t_now - boot) * 1000.0 + 1e-6)
        for j in ids:
            sigma = int(rng.integers(-1800, 1801))
            node.register(RegTable(7, j, sigma))
            theta = float(rng.uniform(-math.pi, math.pi))
            # receipt ages spread about the timeout, to the millisecond
            age_ms = int(timeout_ms + rng.integers(-30, 31)) if rng.random() < 0.5 else int(rng.integers(0, timeout_ms))
            t_rx = boot + (now_ms - age_ms) / 1000.0
            node.receive(theta_msg(j, 7, theta), t_rx)
            rows.append((j, ref_store(theta), sigma, now_ms - age_ms))
        own = float(rng.uniform(-math.pi, math.pi))
        r = float(rng.uniform(5.0, 80.0))
        sense = OwnSense(r * math.cos(own), r * math.sin(own), t_now, bool(rng.random() < 0.8), 11.0)
        out = node.periodic(t_now, sense)
        u_ref, used_ref = ref_u(sense.east_m, sense.north_m, 0.0, 0.0, rows, now_ms, s, k, timeout_ms)
        assert out.used == used_ref, case
        assert abs(out.u_r_m - u_ref) <= f32_bound(k, used_ref), (case, out.u_r_m, u_ref)
        assert out.radius_m == float(F(30.0) + F(out.u_r_m))  # R + u in float32, no clip
        checked["rows_used"] += used_ref
        checked["rows_stale"] += len(rows) - used_ref
        for j, th, sg, last in rows:
            if (now_ms - last) <= timeout_ms:
                d = math.remainder(math.atan2(sense.north_m, sense.east_m) - th * math.pi / 1800, 2 * math.pi)
                checked["long_way"] += abs(d - s * sg * math.pi / 1800) > math.pi
    # the scenarios reach every branch: rows used, rows timed out, errors beyond pi
    assert min(checked.values()) > 100, checked


# --- the known cases ---------------------------------------------------------------------------------------
def test_the_long_way_round():
    """120 deg offset, relative phase -100 deg: the module's e is -220 deg (not wrapped again), so its
    correction has the opposite sign of the paper's (which wraps to +140 deg)."""
    s, k = 1, 10.0
    node = node_for(1, s, k)
    node.register(RegTable(1, 2, 1200))  # sigma 120.0 deg: equilibrium theta_1 - theta_2 = s sigma
    theta_1, theta_2 = math.radians(10.0), math.radians(110.0)
    node.receive(theta_msg(2, 1, theta_2), 10.0)
    out = node.periodic(10.1, own_at(theta_1))
    e_module = math.radians(-100.0 - 120.0)
    assert out.u_r_m == pytest.approx(-s * k * e_module, abs=1e-3)  # +38.4 m
    paper = ConsensusLaw(LawSettings(s, k, 1e9)).radius_correction(
        np.array([theta_1]), np.array([theta_2]), np.array([math.radians(120.0)]), np.array([0]), 1)[0]
    assert paper == pytest.approx(-s * k * math.radians(140.0), abs=1e-6)  # -24.4 m
    assert out.u_r_m > 0 > paper


def test_truncation_bias_toward_zero():
    """A received phase is truncated to the tenth of a degree toward zero (not rounded): 12.39 deg is held as
    12.3 deg and -12.39 deg as -12.3 deg; the own phase is not quantised."""
    node = node_for(1, 1, 10.0)
    node.register(RegTable(1, 2, 0))
    for deg, held in ((12.39, 123), (-12.39, -123), (12.31, 123), (-0.09, 0)):
        node.receive(theta_msg(2, 1, math.radians(deg)), 5.0)
        assert node.slots[0].theta == held
    # rendezvous at the same true phase: the module sees the neighbour 0.09 deg behind toward zero
    node.receive(theta_msg(2, 1, math.radians(12.39)), 5.0)
    out = node.periodic(5.2, own_at(math.radians(12.39)))
    assert out.u_r_m == pytest.approx(-10.0 * math.radians(12.39 - 12.3), rel=1e-3)


def test_the_fifth_neighbour_is_dropped():
    node = node_for(1, -1, 10.0)
    for j in (2, 3, 4, 5, 6):
        node.register(RegTable(1, j, 0))
    assert node.neighbour_ids == (2, 3, 4, 5)
    for j in (2, 3, 4, 5, 6):
        node.receive(theta_msg(j, 1, 0.5), 9.0)
    out = node.periodic(9.1, own_at(0.3))
    assert out.used == 4 and {m.dst for m in out.outbox} == {2, 3, 4, 5}
    o = own_at(0.3)
    u_ref, _ = ref_u(o.east_m, o.north_m, 0.0, 0.0, [(j, ref_store(0.5), 0, 9000) for j in (2, 3, 4, 5)], 9100, -1, 10.0, 1500)
    assert out.u_r_m == pytest.approx(u_ref, abs=f32_bound(10.0, 4))


def test_nei_id_0_clears_the_ids_but_keeps_theta_and_time():
    """After nei_id 0, aircraft 2's phase is ignored; aircraft 9 registered next takes the slot and, never
    heard, counts with 2's old phase until 2's last receipt times out."""
    node = node_for(1, 1, 10.0)
    node.register(RegTable(1, 2, 0))
    node.receive(theta_msg(2, 1, 1.0), 20.0)
    node.register(RegTable(1, 0, 0))
    assert node.neighbour_ids == ()
    assert node.periodic(20.5, own_at(0.2)).used == 0
    node.receive(theta_msg(2, 1, -1.0), 20.6)  # not registered any more: dropped
    node.register(RegTable(1, 9, 0))
    out = node.periodic(21.5, own_at(0.2))  # 1.5 s after 2's receipt: still within the timeout
    assert out.used == 1 and node.slots[0].theta == ref_store(1.0)
    assert out.u_r_m == pytest.approx(-10.0 * (0.2 - ref_store(1.0) * math.pi / 1800), abs=1e-4)
    assert node.periodic(21.501, own_at(0.2)).used == 0  # 1501 ms: timed out


def test_the_boot_window():
    """Registered at boot, never heard: the row counts with theta = 0 while the clock is within the timeout."""
    node = node_for(1, 1, 10.0, boot_s=3.0)
    node.register(RegTable(1, 2, 300))  # sigma 30 deg
    out = node.periodic(3.0 + 1.5, own_at(0.7))
    assert out.used == 1
    assert out.u_r_m == pytest.approx(-10.0 * (0.7 - math.radians(30.0)), abs=1e-4)
    assert node.periodic(3.0 + 1.501, own_at(0.7)).used == 0
    assert node.periodic(3.0 + 1.501, own_at(0.7)).u_r_m == 0.0


def test_timeout_in_integer_ms_of_the_receivers_clock_and_last_message_wins():
    node = node_for(1, 1, 10.0, timeout_ms=1500)
    node.register(RegTable(1, 2, 0))
    node.receive(theta_msg(2, 1, 0.4), 10.0004)  # receipt at 10000 ms (the clock is whole ms)
    assert node.periodic(11.5009, own_at(0.4)).used == 1  # 1500 ms
    assert node.periodic(11.501, own_at(0.4)).used == 0  # 1501 ms
    node.receive(Message(2, 1, Kind.THETA, 50.0, 0.1), 12.0)  # newer measurement...
    node.receive(Message(2, 1, Kind.THETA, 40.0, 0.3), 12.01)  # ...overwritten by an older one arriving later
    assert node.slots[0].theta == ref_store(0.3)


@pytest.mark.parametrize("period_s, broadtime_ms, sent_every_s", [(0.5, 200, 0.5), (0.1, 200, 0.3), (0.2, 200, 0.4)])
def test_broadcast_after_strictly_more_than_broadtime(period_s, broadtime_ms, sent_every_s):
    node = node_for(1, 1, 10.0, broadtime_ms=broadtime_ms)
    node.register(RegTable(1, 2, 0))
    sends = [round(m * period_s, 6) for m in range(1, 40) if node.periodic(m * period_s, own_at(0.0)).outbox]
    assert sends[0] == pytest.approx(next(m * period_s for m in range(1, 40) if m * period_s * 1000 > broadtime_ms))
    assert np.allclose(np.diff(sends), sent_every_s)


def test_no_fix_condition_and_no_join_or_leave():
    node = node_for(1, 1, 10.0)
    node.register(RegTable(1, 2, 0))
    out = node.periodic(1.0, OwnSense(30.0, 0.0, -100.0, False, 11.0))  # no fix, a 101 s old position
    assert [m.dst for m in out.outbox] == [2] and out.outbox[0].theta_rad == 0.0
    assert node.join_messages(2.0) == [] and node.leave_messages(2.0) == []
    node.receive(Message(3, 1, Kind.JOIN, 2.0, offset_rad=1.0), 2.0)
    assert node.neighbour_ids == (2,)


# --- the guidance: the normalised ellipse and its safe mode ---------------------------------------------------
P = GVFParams(ke=1.0, kd=0.6, max_bank_rad=math.radians(40.0), direction=1)


def test_normalised_ellipse_is_the_paper_circle_with_ke_over_a_squared():
    """phi = (dx/a)^2 + (dy/a)^2 - 1 is the paper's circle function over a^2: the same field with ke / a^2,
    so the module's effective gain falls as u_r grows the circle."""
    rng = np.random.default_rng(3)
    dx, dy = rng.uniform(-60, 60, 200), rng.uniform(-60, 60, 200)
    ve, vn = rng.uniform(-11, 11, 200), rng.uniform(-11, 11, 200)
    a = rng.uniform(5.0, 70.0, 200)
    ev = paparazzi_circle_eval(dx, dy, a)
    np.testing.assert_allclose(ev.phi, (dx**2 + dy**2 - a**2) / a**2, rtol=1e-12, atol=1e-12)
    w_pprz = turn_rate(ev, ve, vn, 1, 0.9, 0.6)
    w_paper = circle_turn_rate(dx, dy, a, ve, vn, 1, 0.9 / a**2, 0.6, np.hypot(ve, vn))
    np.testing.assert_allclose(w_pprz, w_paper, rtol=1e-9, atol=1e-12)
    w_same_ke = circle_turn_rate(dx, dy, a, ve, vn, 1, 0.9 / 30.0**2, 0.6, np.hypot(ve, vn))
    assert np.max(np.abs(w_pprz - w_same_ke)) > 1e-2  # away from a = 30 m the gains differ


def test_safe_mode_flies_60_m_below_a_1_m_semi_axis():
    e, n, ve, vn = np.array([25.0]), np.array([-40.0]), np.array([8.0]), np.array([-7.0])
    bank = lambda a: paparazzi_circle_bank(0.0, 0.0, np.array([a]), e, n, ve, vn, 0.9, P)  # noqa: E731
    assert bank(0.999) == bank(60.0) == bank(-25.0)
    assert bank(1.0) != bank(60.0)  # 1 m is not safe mode
    ev = paparazzi_circle_eval(np.array([60.0]), np.array([0.0]), np.array([0.5]))
    assert ev.phi[0] == 0.0  # on the 60 m circle


def test_config_chooses_the_guidance_with_the_law():
    base = {"name": "p", "duration_s": 5.0, "trajectory": {"type": "circle", "radius_m": 30.0, "direction": "cw"},
            "formation": {"graph": {"edges": [[1, 2]]}},
            "aircraft": [on_circle(1, 0.0, 30.0, "cw"), on_circle(2, 1.0, 30.0, "cw")]}
    assert parse_config(base).guidance_phi == "paper"
    pp = parse_config({**base, "formation": {"law": "paparazzi", "graph": {"edges": [[1, 2]]}}})
    assert pp.guidance_phi == "paparazzi" and pp.dcf.timeout_ms == 1500 and pp.dcf.broadtime_ms == 200
    mixed = parse_config({**base, "guidance": {"phi": "paper"}, "formation": {"law": "paparazzi", "graph": {"edges": [[1, 2]]}}})
    assert mixed.guidance_phi == "paper"

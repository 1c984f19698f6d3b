"""On-board nodes, radio and GPS: locality, timeout, fix, join/leave, radio statistics, faults, equivalence."""

import ast
import json
import math

import numpy as np
import pytest
import yaml
from hypothesis import given
from hypothesis.strategies import floats as st_floats
from hypothesis.strategies import sampled_from as st_sampled_from

from autopilot.sensors import Gps, GpsSettings
from experiments.apps.cli import main
from experiments.simulation.config import parse_config
from experiments.analysis.outputs import read_dataset
from experiments.simulation.runner import simulate
from formation.node import FormationNode, Kind, Message, NodeSettings, OwnSense, quantise
from formation.radio import BurstSettings, Radio, RadioSettings

from .conftest import CONFIGS, REPO

SETTINGS = NodeSettings(center_en_m=(0.0, 0.0), radius_m=30.0, direction=1, gain_m_per_rad=10.0,
                        max_radius_change_m=10.0, timeout_s=2.0, predict_phase=False)


def own_at(theta, t=0.0, fix=True, rate=-11.0 / 30.0):
    """On the 30 m circle at phase theta, moving at phase rate `rate` (clockwise at 11 m/s by default)."""
    e, n = 30 * math.cos(theta), 30 * math.sin(theta)
    return OwnSense(e, n, t, fix, 11.0, -rate * n, rate * e)


def theta_msg(src, dst, theta, t):
    return Message(src, dst, Kind.THETA, t, theta)


# --- the node ---------------------------------------------------------------------------------

def test_node_law_is_the_matrix_law_row():
    node = FormationNode(2, SETTINGS, {1: -0.2, 3: 0.5})  # z*(1,2) = 0.2 seen from 2, z*(2,3) = 0.5
    node.receive(theta_msg(1, 2, 0.4, 0.0), 0.0)
    node.receive(theta_msg(3, 2, -0.1, 0.0), 0.0)
    out = node.periodic(0.0, own_at(0.1))
    # matrix row of aircraft 2 (head of edge 1-2, tail of edge 2-3), s = +1
    e12 = (0.4 - 0.1 - 0.2)
    e23 = (0.1 - (-0.1) - 0.5)
    assert out.u_r_m == pytest.approx(-1 * 10.0 * (-e12 + e23))
    assert out.used == 2 and out.radius_m == pytest.approx(30.0 + out.u_r_m)


def test_node_ignores_non_neighbours_and_mail_for_others():
    node = FormationNode(1, SETTINGS, {2: 0.0})
    node.receive(theta_msg(2, 1, 0.3, 0.0), 0.0)
    base = node.periodic(0.5, own_at(0.0, 0.5)).u_r_m
    for theta in (-2.0, 0.7, 3.0):
        node.receive(theta_msg(3, 1, theta, 0.4), 0.4)  # 3 is not registered
        node.receive(theta_msg(2, 4, theta, 0.4), 0.4)  # addressed to somebody else
        assert node.periodic(0.5, own_at(0.0, 0.5)).u_r_m == base
    node.receive(theta_msg(2, 1, 0.1, 0.45), 0.45)  # the neighbour moves: the output changes
    assert node.periodic(0.5, own_at(0.0, 0.5)).u_r_m != base


def test_timeout_drops_a_silent_neighbour_at_the_right_time():
    node = FormationNode(1, SETTINGS, {2: 0.0})
    for k in range(21):  # neighbour sends at 0, 0.5, ..., 10.0 s, then falls silent
        node.receive(theta_msg(2, 1, 0.2, 0.5 * k), 0.5 * k)
    assert node.periodic(12.0, own_at(0.0, 12.0)).used == 1  # 2.0 s old: still used
    assert node.periodic(12.02, own_at(0.0, 12.02)).used == 0  # past the timeout
    assert node.periodic(12.02, own_at(0.0, 12.02)).u_r_m == 0.0


def test_out_of_order_messages_do_not_replace_newer_ones():
    node = FormationNode(1, SETTINGS, {2: 0.0})
    node.receive(theta_msg(2, 1, 0.5, 3.0), 3.1)
    node.receive(theta_msg(2, 1, 0.1, 2.5), 3.2)  # older measurement arriving late
    assert node.table[2].theta_rad == 0.5 and node.table[2].received_s == 3.1


def test_sends_only_with_a_fix():
    node = FormationNode(1, SETTINGS, {2: 0.0, 3: 0.0})
    assert {m.dst for m in node.periodic(0.0, own_at(0.0, fix=True)).outbox} == {2, 3}
    assert node.periodic(0.5, own_at(0.0, fix=False)).outbox == []


def test_join_and_leave():
    a = FormationNode(1, SETTINGS, {2: 0.0})
    b = FormationNode(3, SETTINGS, {1: 0.7})  # 3 wants theta_3 - theta_1 = 0.7
    for m in b.join_messages(5.0):
        a.receive(m, 5.0)
    assert 3 in a.table and a.table[3].offset_rad == pytest.approx(-0.7)
    assert {m.dst for m in a.periodic(5.5, own_at(0.0, 5.5)).outbox} == {2, 3}
    a.receive(theta_msg(3, 1, 0.2, 6.0), 6.0)
    assert a.periodic(6.5, own_at(0.0, 6.5)).used == 1
    for m in b.leave_messages(7.0):
        a.receive(m, 7.0)
    assert 3 not in a.table
    assert {m.dst for m in a.periodic(7.5, own_at(0.0, 7.5)).outbox} == {2}


@pytest.mark.parametrize("mode", ["sender", "still_air"])
def test_phase_prediction_removes_the_staleness_bias(mode):
    """A neighbour's phase measured 0.5 s ago, and our own from a fix 0.2 s old, are advanced to the task
    time: at the rate the sender put in its message, or at the still-air rate -s V / R."""
    st = NodeSettings(**{**SETTINGS.__dict__, "predict_phase": True, "phase_rate": mode})
    node = FormationNode(1, st, {2: 0.0})
    rate = -1 * 11.0 / 30.0
    # neighbour exactly in phase with us at 0.5 s, its message measured at 0.0, our fix at 0.3
    node.receive(Message(2, 1, Kind.THETA, 0.0, 0.3 - rate * 0.5, rate_radps=rate), 0.2)
    own = own_at(0.3 - rate * 0.2, 0.3)
    assert node.periodic(0.5, own).u_r_m == pytest.approx(0.0, abs=1e-12)
    # the printed algorithm (no prediction) sees the neighbour behind by rate x (0.5 - 0.2) s of extra age
    plain = FormationNode(1, SETTINGS, {2: 0.0})
    plain.receive(Message(2, 1, Kind.THETA, 0.0, 0.3 - rate * 0.5, rate_radps=rate), 0.2)
    assert plain.periodic(0.5, own).u_r_m == pytest.approx(-10.0 * (-rate * 0.2 + rate * 0.5), abs=1e-12)


def test_sender_rate_follows_the_sender_not_the_still_air_rate():
    """In wind a neighbour's phase rate differs from V / R: the sender-rate prediction uses what it sent."""
    rate_j = -0.5  # the neighbour is downwind, faster than 11 / 30
    msg = Message(2, 1, Kind.THETA, 0.0, 0.3, rate_radps=rate_j)
    own = own_at(0.3 + rate_j * 0.5, 0.5)
    sender = FormationNode(1, NodeSettings(**{**SETTINGS.__dict__, "predict_phase": True}), {2: 0.0})
    sender.receive(msg, 0.1)
    assert sender.periodic(0.5, own).u_r_m == pytest.approx(0.0, abs=1e-12)
    still = FormationNode(1, NodeSettings(**{**SETTINGS.__dict__, "predict_phase": True, "phase_rate": "still_air"}),
                          {2: 0.0})
    still.receive(msg, 0.1)
    assert still.periodic(0.5, own).u_r_m == pytest.approx(-10.0 * (rate_j - (-11.0 / 30.0)) * 0.5, abs=1e-12)


def test_theta_goes_on_the_air_in_tenths_of_a_degree():
    st = NodeSettings(**{**SETTINGS.__dict__, "phase_quantum_rad": math.radians(0.1)})
    out = FormationNode(1, st, {2: 0.0}).periodic(0.0, own_at(math.radians(12.34567)))
    deg10 = math.degrees(out.outbox[0].theta_rad) * 10
    assert deg10 == pytest.approx(123.0, abs=1e-9)  # an int16 of tenths: 12.3 degrees
    exact = FormationNode(1, SETTINGS, {2: 0.0}).periodic(0.0, own_at(math.radians(12.34567)))
    assert exact.outbox[0].theta_rad == pytest.approx(math.radians(12.34567), abs=1e-12)


@pytest.mark.parametrize("deg, tenths", [(12.36, 124), (12.34, 123), (-12.36, -124), (-12.34, -123),
                                          (179.97, -1800), (0.06, 1), (-0.06, -1)])
def test_theta_on_the_air_is_rounded_to_the_nearest_tenth_not_truncated(deg, tenths):
    # 12.36 deg rounds to 12.4 and truncates (int16 cast) to 12.3; -12.36 rounds to -12.4, truncates to
    # -12.3; 179.97 rounds to 180.0 (the same angle as -180.0: compared modulo 360 deg), truncates to 179.9
    st = NodeSettings(**{**SETTINGS.__dict__, "phase_quantum_rad": math.radians(0.1)})
    out = FormationNode(1, st, {2: 0.0}).periodic(0.0, own_at(math.radians(deg)))
    on_air = out.outbox[0].theta_rad
    deg10 = math.degrees(on_air) * 10
    assert math.remainder(deg10 - tenths, 3600.0) == pytest.approx(0.0, abs=1e-9)
    assert -math.pi - 1e-12 <= on_air <= math.pi + 1e-12


@given(theta=st_floats(-50.0, 50.0), quantum_deg=st_sampled_from([0.1, 0.5, 1.0, 7.0]))
def test_theta_on_the_air_is_within_half_a_quantum(theta, quantum_deg):
    """|on_air - theta| <= q / 2 (wrapped) for any phase and quantum, and on_air is a whole number of quanta."""
    q = math.radians(quantum_deg)
    on_air = quantise(theta, q)
    assert abs(math.remainder(on_air - theta, 2 * math.pi)) <= q / 2 * (1 + 1e-9)
    assert on_air / q == pytest.approx(round(on_air / q), abs=1e-6)
    assert abs(on_air) <= math.pi + q / 2
    assert quantise(theta, 0.0) == theta  # 0: exact


def test_node_stops_using_its_own_phase_once_its_fix_is_too_old():
    node = FormationNode(1, SETTINGS, {2: 0.0})
    node.receive(theta_msg(2, 1, 0.5, 9.9), 10.0)
    assert node.periodic(10.0, own_at(0.0, 8.0, fix=False)).u_r_m != 0.0  # 2.0 s old: still used
    out = node.periodic(10.0, own_at(0.0, 7.9, fix=False))
    assert out.u_r_m == 0.0 and out.used == 0 and out.outbox == []


def test_formation_modules_import_no_model_or_runner():
    """The formation sees no flight model, no autopilot and no runner: of fdm it may take only the
    Earth's constants and the angle wrap (fdm.earth)."""
    for f in (REPO / "formation").glob("*.py"):
        tree = ast.parse(f.read_text())
        mods = {n.module for n in ast.walk(tree) if isinstance(n, ast.ImportFrom) and n.module}
        mods |= {a.name for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names}
        bad = {m for m in mods if m.split(".")[0] in {"fdm", "experiments", "autopilot"} and m != "fdm.earth"}
        assert not bad, (f.name, bad)


# --- the radio ---------------------------------------------------------------------------------

def _blast(settings, n=40000, dt=0.01, every=1):
    radio = Radio(settings, dt, 5)
    delays = []
    sent_at = {}
    for k in range(n):
        if k % every == 0:
            m = theta_msg(1, 2, 0.0, k * dt)
            sent_at[m.stamp_s] = k
            radio.send(m, k, 10.0)
        for d in radio.deliver(k):
            delays.append((k - sent_at[d.stamp_s]) * dt)
    for k in range(n, n + 1000):
        for d in radio.deliver(k):
            delays.append((k - sent_at[d.stamp_s]) * dt)
    return radio, np.array(delays)


def test_loss_and_latency_match_their_settings():
    s = RadioSettings(latency_s=0.2, jitter_s=0.05, loss=0.3, max_rate_hz=1e6)
    radio, delays = _blast(s)
    st = radio.links[(1, 2)]
    n = st.sent
    assert st.delivered + st.dropped == n
    assert abs(st.dropped / n - 0.3) < 4 * math.sqrt(0.3 * 0.7 / n)
    # delay = latency + U(0, jitter), rounded up to whole ticks of 0.01 s
    u = np.linspace(0, 1, 200001)
    expected = np.mean(np.ceil((0.2 + 0.05 * u) / 0.01 - 1e-9) * 0.01)
    assert abs(delays.mean() - expected) < 4 * delays.std() / math.sqrt(delays.size)
    assert delays.min() >= 0.2 - 1e-9 and delays.max() <= 0.25 + 0.01 + 1e-9


def test_gilbert_elliott_bursts():
    b = BurstSettings(p_enter=0.05, p_exit=0.25, loss_bad=1.0)
    s = RadioSettings(latency_s=0.0, jitter_s=0.0, loss=0.0, burst=b, max_rate_hz=1e6)
    radio = Radio(s, 0.01, 9)
    lost = []
    for k in range(200000):
        before = radio.links.get((1, 2)).dropped if (1, 2) in radio.links else 0
        radio.send(theta_msg(1, 2, 0.0, k), k, 1.0)
        lost.append(radio.links[(1, 2)].dropped > before)
        radio.deliver(k)
    lost = np.array(lost)
    assert lost.mean() == pytest.approx(s.mean_loss(), abs=0.01)  # 0.05 / 0.30 = 0.167
    # lengths of loss bursts: geometric with mean 1 / p_exit = 4 messages
    edges = np.diff(np.concatenate(([0], lost.astype(int), [0])))
    runs = np.flatnonzero(edges == -1) - np.flatnonzero(edges == 1)
    assert runs.mean() == pytest.approx(1 / b.p_exit, rel=0.05)


def test_range_rate_and_link_down():
    radio = Radio(RadioSettings(latency_s=0.0, jitter_s=0.0, loss=0.0, range_m=500.0, max_rate_hz=10.0), 0.1, 0)
    radio.send(theta_msg(1, 2, 0.0, 0.0), 0, 600.0)
    assert radio.links[(1, 2)].dropped_range == 1
    for i in range(15):  # a burst beyond the bucket (10 deep)
        radio.send(theta_msg(1, 3, 0.0, 0.1 * i), 1, 10.0)
    assert radio.links[(1, 3)].dropped_rate == 5
    radio.send(theta_msg(1, 3, 0.0, 9.0), 11, 10.0)  # a second later the bucket has refilled
    assert radio.links[(1, 3)].dropped_rate == 5
    radio.set_link_down(3, 1, True)
    radio.send(theta_msg(1, 3, 0.0, 9.5), 12, 10.0)
    assert radio.links[(1, 3)].dropped_down == 1
    assert len(radio.deliver(20)) == 11


def test_gps_rate_latency_noise_and_outage():
    gps = Gps(GpsSettings(rate_hz=4.0, noise_m=0.0, latency_s=0.1), 2, 0.02, [np.random.default_rng(k) for k in range(2)])
    seen = []
    for k in range(0, 1000):
        gps.update(k, [k * 1.0, 0.0], [0.0, 0.0], [0.0, 0.0], [True, k < 30])
        if k == 4:
            assert not gps.fix[0] and gps.fix_time_s[0] == -math.inf  # the first fix is still in the receiver
        if k == 5:
            assert gps.fix[0] and gps.fix_time_s[0] == 0.0 and gps.east_m[0] == 0.0  # 0.1 s = 5 ticks later
        if not seen or gps.fix_time_s[0] != seen[-1]:
            seen.append(gps.fix_time_s[0])
    # fixes at the first tick at or after m / 4 Hz (12.5 ticks apart): 0, 13, 25, 38, 50, ... -> 4 Hz on average
    stamps = np.array(seen[1:])
    np.testing.assert_allclose(stamps[:5], np.array([0, 13, 25, 38, 50]) * 0.02)
    np.testing.assert_allclose(stamps, np.ceil(np.arange(len(stamps)) * 12.5) * 0.02)
    assert not gps.fix[1] and gps.fix_time_s[1] == pytest.approx(25 * 0.02)  # kept its last fix in the outage
    noisy = Gps(GpsSettings(rate_hz=50.0, noise_m=0.5, latency_s=0.0), 5000, 0.02,
                [np.random.default_rng(k) for k in range(5000)])
    noisy.update(0, np.zeros(5000), np.zeros(5000), np.zeros(5000), np.ones(5000, bool))
    assert noisy.east_m.std() == pytest.approx(0.5, rel=0.05)


# --- the whole system --------------------------------------------------------------------------

IMAV = yaml.safe_load((CONFIGS / "imav2017.yaml").read_text())


def _cfg(**changes):
    d = yaml.safe_load(yaml.safe_dump(IMAV))
    for path, value in changes.items():
        node = d
        *parents, last = path.split("__")
        for p in parents:
            node = node.setdefault(p, {})
        node[last] = value
    return parse_config(d)


def test_ideal_radio_matches_the_matrix_form():
    """No loss, no latency, exact GPS every tick, one-tick task and guidance: the nodes reproduce the oracle.

    What remains is the one tick a message takes (phases one tick old, advanced at the nominal rate).
    """
    ideal = dict(formation__period_s=0.02, formation__task_offset="aligned", formation__phase_quantum_deg=0.0,
                 guidance__rate_hz=50.0, network={"latency_s": 0.0, "jitter_s": 0.0, "loss": 0.0, "max_rate_hz": 1000.0},
                 gps={"rate_hz": 50.0, "noise_m": 0.0, "latency_s": 0.0, "velocity_noise_mps": 0.0})
    dist = simulate(_cfg(formation__mode="distributed", **ideal)).dataset
    mat = simulate(_cfg(formation__mode="matrix", **ideal)).dataset
    assert np.max(np.abs(dist.edge_error_rad.values - mat.edge_error_rad.values)) < 5e-3
    assert np.max(np.hypot(dist.east_m - mat.east_m, dist.north_m - mat.north_m)) < 0.2
    assert np.max(np.abs(dist.edge_error_rad.values[-1])) < 1e-4


def test_locality_in_the_running_system():
    """Moving an aircraft that is nobody's neighbour changes nothing the nodes of the others do."""
    extra = {"id": 9, "east_m": 50.0, "north_m": 50.0, "alt_m": 90.0, "course_deg": 0.0, "airspeed_mps": 11.0}
    base = _cfg(aircraft=IMAV["aircraft"] + [extra], duration_s=60.0)
    moved = _cfg(aircraft=IMAV["aircraft"] + [{**extra, "east_m": -70.0, "course_deg": 200.0}], duration_s=60.0)
    a, b = simulate(base).dataset, simulate(moved).dataset
    assert not np.array_equal(a.east_m.values[:, 3], b.east_m.values[:, 3])
    np.testing.assert_array_equal(a.radius_cmd_m.values[:, :3], b.radius_cmd_m.values[:, :3])
    np.testing.assert_array_equal(a.east_m.values[:, :3], b.east_m.values[:, :3])
    # and moving a neighbour (aircraft 3, neighbour of 2) does change what node 2 does
    ac = [dict(x) for x in IMAV["aircraft"]]
    ac[2]["east_m"] = -20.0
    c = simulate(_cfg(aircraft=ac, duration_s=60.0)).dataset
    assert not np.array_equal(simulate(_cfg(duration_s=60.0)).dataset.radius_cmd_m.values[:, 1], c.radius_cmd_m.values[:, 1])


def test_gps_outage_stops_sending_and_neighbours_time_out():
    cfg = _cfg(faults=[{"kind": "gps_outage", "aircraft": 2, "start_s": 40.0, "end_s": 50.0}], duration_s=70.0)
    ds = simulate(cfg).dataset
    t, size = ds.time.values, ds.table_size.values
    # aircraft 1 hears only 2: empty once the timeout has passed after the last fix-carrying message
    assert np.all(size[(t > 42.6) & (t < 50.0), 0] == 0)
    assert np.all(size[(t > 51.0) & (t < 60.0), 0] == 1)


def test_announced_leave_empties_the_row_at_once():
    cfg = _cfg(faults=[{"kind": "leave", "aircraft": 3, "start_s": 40.0, "end_s": 50.0, "announce": True}],
               duration_s=60.0, network={"latency_s": 0.02, "jitter_s": 0.0, "loss": 0.0})
    ds = simulate(cfg).dataset
    t, size = ds.time.values, ds.table_size.values
    assert np.all(size[(t >= 40.5) & (t < 50.0), 1] == 1)  # 2 forgets 3 at its next task, long before a timeout
    assert np.all(size[(t > 51.0), 1] == 2)  # and registers it again when it rejoins


def test_faults_scenario_converges_again(tmp_path):
    out = tmp_path / "run"
    assert main(["run", str(CONFIGS / "imav2017_faults.yaml"), "--out", str(out), "--quiet"]) == 0
    s = json.loads((out / "summary.json").read_text())
    assert s["status"] == "ok"
    assert s["final_phase_error_max_rad"] <= 0.1
    assert s["convergence_reference_s"] == pytest.approx(90.0)
    assert s["convergence_time_s"] is not None and s["convergence_time_s"] <= 60.0
    m = s["messages"]
    assert m["sent"] > 0 and m["sent"] == m["delivered"] + m["dropped"] + m["in_flight"]
    assert abs(m["dropped"] / m["sent"] - 0.3) < 0.06
    assert s["time_in_formation_s"]["3"] == pytest.approx(s["time_in_formation_s"]["1"] - 30.0, abs=0.2)
    ds = read_dataset(out / "timeseries.nc")
    t = ds.time.values
    away = ds.away.values[:, 2] > 0
    assert np.all(away[(t >= 60.0) & (t < 90.0)]) and not np.any(away[(t < 60.0) | (t >= 90.05)])
    # while 3 is away the other two stay synchronised
    assert np.max(np.abs(ds.edge_error_rad.values[(t > 70) & (t < 90), 0])) < 0.1
    assert (out / "plots" / "neighbour_table.png").stat().st_size > 0


def test_same_seed_same_output_other_seed_other_output():
    cfg = parse_config({**yaml.safe_load((CONFIGS / "imav2017_faults.yaml").read_text()), "duration_s": 100.0})
    a, b = simulate(cfg).dataset, simulate(cfg).dataset
    for v in a.data_vars:
        np.testing.assert_array_equal(a[v].values, b[v].values)
    assert a.attrs["messages_json"] == b.attrs["messages_json"]
    c = simulate(cfg.model_copy(update={"seed": 7})).dataset
    assert not np.array_equal(a.east_m.values, c.east_m.values)


# --- own clocks, on-board information only (issue 9) ---------------------------------------------

def _five_tree(**changes):
    extra = [{"id": 4, "east_m": -40.0, "north_m": -40.0, "alt_m": 70.0, "course_deg": 30.0, "airspeed_mps": 11.0},
             {"id": 5, "east_m": 60.0, "north_m": 10.0, "alt_m": 80.0, "course_deg": 180.0, "airspeed_mps": 11.0}]
    graph = {"edges": [[1, 2], [2, 3], [2, 4], [4, 5]], "desired_phase_deg": [0.0, 0.0, 0.0, 0.0]}
    return _cfg(aircraft=IMAV["aircraft"] + extra, formation__graph=graph, **changes)


def test_task_offsets_are_drawn_per_aircraft_in_one_period():
    from experiments.simulation.formation import TaskClock

    rnd, three = TaskClock(_five_tree()), TaskClock(_cfg())
    per = rnd.per
    assert np.all((rnd.offset_ticks >= 0) & (rnd.offset_ticks < per)) and np.ptp(rnd.offset_ticks) > 0
    np.testing.assert_array_equal(rnd.offset_ticks[:3], three.offset_ticks)  # by id: a fleet change moves nobody
    t0 = rnd.engage_tick
    np.testing.assert_array_equal(rnd.ticks(0, t0 + 200)[:3], t0 + np.ceil(rnd.offset_ticks[0] - 1e-6) + np.arange(3) * per)
    aligned = TaskClock(_five_tree(formation__task_offset="aligned"))
    assert np.all(aligned.next_tick == t0)
    drift = TaskClock(_cfg(formation__clock_drift_ppm=1e4, formation__task_offset="aligned"))
    assert np.all(np.abs(drift.drift) <= 1e-2) and np.ptp(drift.drift) > 0
    # 1 % fast or slow: after 1000 periods the tasks have slipped by drift x 1000 periods
    slip = np.array([drift.ticks(k, t0 + 26000)[1000] - t0 for k in range(3)]) - 1000 * per
    np.testing.assert_allclose(slip, -1000 * per * drift.drift / (1 + drift.drift), atol=1.0)


def test_messages_carry_the_gps_time_of_their_fix():
    cfg = _cfg(duration_s=30.0)
    from experiments.simulation.formation import DistributedFormation
    from experiments.simulation.sensing import build_gps

    gps = build_gps(cfg)
    form = DistributedFormation(cfg, gps)
    sent = []
    form._send = lambda messages, tick: sent.extend((tick, m) for m in messages)
    from experiments.simulation.vehicles import build_vehicles
    fleet = build_vehicles(cfg)
    for k in range(cfg.ticks(25.0)):
        st = fleet.state()
        gps.update(k, st.east_m, st.north_m, st.up_m, form.gps_ok, st.vel_e_mps, st.vel_n_mps)
        form.update(k, st)
        fleet.step(np.zeros(3), None, None)
    fix_times = set(np.round(gps.fix_ticks(cfg.ticks(25.0)) * cfg.step_s, 9))
    assert sent and all(round(m.stamp_s, 9) in fix_times for _, m in sent)
    ages = [tick * cfg.step_s - m.stamp_s for tick, m in sent]
    assert min(ages) >= cfg.gps.latency_s - 1e-9 and max(ages) <= 0.25 + cfg.gps.latency_s + 1e-9
    # the tasks of the three aircraft fall on different ticks (random offsets)
    assert len({tick % form.clock.per for tick, _ in sent}) == 3


def test_each_aircraft_and_link_draws_its_own_numbers():
    """Aircraft 1's GPS noise and the 1->2 link's drops are bit-identical with and without a fourth
    aircraft (with its own edge and traffic) and an unrelated fault."""
    from experiments.simulation.formation import DistributedFormation
    from experiments.simulation.sensing import build_gps

    base = _cfg()
    extra = {"id": 4, "east_m": 50.0, "north_m": 50.0, "alt_m": 90.0, "course_deg": 0.0, "airspeed_mps": 11.0}
    more = _cfg(aircraft=IMAV["aircraft"] + [extra],
                formation__graph={"edges": [[1, 2], [2, 3], [3, 4]], "desired_phase_deg": [0.0, 0.0, 0.0]},
                faults=[{"kind": "gps_outage", "aircraft": 4, "start_s": 1.0, "end_s": 2.0},
                        {"kind": "link_down", "aircraft": [3, 4], "start_s": 0.5}])
    fixes = []
    for cfg in (base, more):
        gps = build_gps(cfg)
        n = len(cfg.aircraft)
        row = []
        for k in range(200):
            gps.update(k, np.zeros(n), np.zeros(n), np.zeros(n), np.ones(n, bool), np.zeros(n), np.zeros(n))
            row.append((gps.east_m[0], gps.north_m[0], gps.vel_e_mps[0], gps.vel_n_mps[0]))
        fixes.append(np.array(row))
    assert np.all(np.isfinite(fixes[0][-1])) and np.std(fixes[0][-100:, 0]) > 0.1
    np.testing.assert_array_equal(fixes[0], fixes[1])
    # the radio: the same messages on 1 -> 2, with other traffic interleaved in one run only
    delivered, links = [], []
    for cfg, others in ((base, False), (more, True)):
        radio = DistributedFormation(cfg, build_gps(cfg)).radio
        got = []
        for k in range(3000):
            if others:
                radio.send(theta_msg(3, 4, 0.0, k), k, 10.0)
                radio.send(theta_msg(2, 1, 0.0, k), k, 10.0)
            if k % 25 == 0:
                radio.send(theta_msg(1, 2, 0.0, k * 0.02), k, 10.0)
            got += [(k, m.stamp_s) for m in radio.deliver(k) if (m.src, m.dst) == (1, 2)]
        delivered.append(got)
        links.append(radio.links[(1, 2)])
    # 120 messages on 1 -> 2 at 2 % loss, none left in flight (delay 1-2 ticks, the last sent at tick
    # 2975): every message is delivered or dropped, each delivered once, and the drops are Binomial(120,
    # 0.02), mean 2.4: more than 12 has probability 1e-6 (scipy.stats.binom.sf(12, 120, 0.02)), the bound.
    # With this seed the link does lose some (a check that the loss is on; P(none) = 0.98^120 = 9 %).
    st = links[0]
    assert st.sent == 120 and st.delivered + st.dropped == 120 and st.dropped_range == st.dropped_rate == 0
    assert len(delivered[0]) == st.delivered == len(set(delivered[0]))
    assert 1 <= st.dropped <= 12
    # each delivered after latency + jitter, 0.02-0.03 s, rounded up to whole 0.02 s ticks: 1 or 2 ticks
    assert {k - round(stamp / 0.02) for k, stamp in delivered[0]} <= {1, 2}
    assert delivered[0] == delivered[1]


def test_gps_outage_propagates_the_last_fix_with_its_velocity():
    gps = Gps(GpsSettings(rate_hz=4.0, noise_m=0.0, latency_s=0.0, velocity_noise_mps=0.0), 1, 0.02,
              [np.random.default_rng(0)])
    V, R = 11.0, 30.0
    w = -V / R  # clockwise on the circle
    for k in range(200):
        t = k * 0.02
        th = w * t
        gps.update(k, [R * math.cos(th)], [R * math.sin(th)], [0.0], [k < 100],
                   [-R * w * math.sin(th)], [R * w * math.cos(th)])
    t_fix = gps.fix_time_s[0]
    assert not gps.fix[0] and t_fix < 2.0
    # 1.5 s into the outage the estimate has kept turning with the last two fixes' course rate: still on the circle
    e, n, ve, vn = gps.dead_reckoned(t_fix + 1.5)
    th = w * (t_fix + 1.5)
    assert math.hypot(e[0] - R * math.cos(th), n[0] - R * math.sin(th)) < 0.05
    assert math.hypot(ve[0], vn[0]) == pytest.approx(V, rel=1e-9)
    # and it moves: the position is not frozen at the last fix
    assert math.hypot(e[0] - gps.east_m[0], n[0] - gps.north_m[0]) > 15.0
    # with the AHRS's turn rate (what the runner passes): the same circle; with no turn, the tangent line
    e, n, _, _ = gps.dead_reckoned(t_fix + 1.5, [w])
    assert math.hypot(e[0] - R * math.cos(th), n[0] - R * math.sin(th)) < 1e-9
    e, n, _, _ = gps.dead_reckoned(t_fix + 1.5, [0.0])
    assert e[0] == pytest.approx(gps.east_m[0] + 1.5 * gps.vel_e_mps[0], abs=1e-12)
    assert n[0] == pytest.approx(gps.north_m[0] + 1.5 * gps.vel_n_mps[0], abs=1e-12)


def test_commanded_turn_rate_is_the_coordinated_turn():
    from autopilot.sensors import coordinated_turn_rate

    np.testing.assert_allclose(coordinated_turn_rate([math.radians(22.3), -0.1], [11.0, 12.0]),
                               [-9.80665 * math.tan(math.radians(22.3)) / 11.0, 9.80665 * math.tan(0.1) / 12.0])
    # on the 30 m circle at 11 m/s the turn that flies it is the orbital rate
    bank = math.atan(11.0**2 / (9.80665 * 30.0))
    assert coordinated_turn_rate(bank, 11.0) == pytest.approx(-11.0 / 30.0, rel=1e-12)


def test_navigation_defaults_to_gps_and_truth_stays_an_option():
    assert _cfg().sensors.navigation == "gps"
    a = simulate(_cfg(duration_s=30.0)).dataset
    b = simulate(_cfg(duration_s=30.0, sensors={"navigation": "truth"})).dataset
    assert not np.array_equal(a.east_m.values, b.east_m.values)  # (both fly their circles: tests/test_scenarios.py)


# --- the staleness bias, predicted -------------------------------------------------------------

def test_staleness_equilibrium_of_an_aligned_chain_is_analytic():
    """Three aircraft in a chain, every age a and own age g: z = (omega (a - g) / 3) (1, -1)."""
    from formation.staleness import equilibrium_edge_errors

    w, a, g = -11.0 / 30.0, 0.52, 0.2
    b = np.array([w * (a - g), 2 * w * (a - g), w * (a - g)])
    z = equilibrium_edge_errors([(0, 1), (1, 2)], 3, [0.0, 0.0], b)
    np.testing.assert_allclose(z, [w * (a - g) / 3, -w * (a - g) / 3], atol=1e-12)
    # the desired offsets pass through on a tree
    z = equilibrium_edge_errors([(0, 1), (1, 2)], 3, [0.5, -1.0], b)
    np.testing.assert_allclose(z, [w * (a - g) / 3, -w * (a - g) / 3], atol=1e-12)


@pytest.mark.parametrize("fleet", ["imav2017", "tree5"])
def test_predicted_staleness_bias_matches_the_printed_algorithm(fleet):
    """predict_phase false, over three offset draws: the measured steady bias (mean edge error over the
    last third after engage) is the linear equilibrium for the run's own ages. Noise-free GPS and a
    lossless radio (jitter and latency kept): a lost message or GPS noise adds a zero-mean wander of a few
    mrad to the mean of one window, not a bias."""
    from experiments.analysis.metrics import summarize

    changes = dict(formation__predict_phase=False, gps={"noise_m": 0.0, "velocity_noise_mps": 0.0},
                   network={"loss": 0.0, "latency_s": 0.05, "jitter_s": 0.05})
    biases = []
    for seed in (1, 2, 3):
        cfg = (_five_tree if fleet == "tree5" else _cfg)(seed=seed, **changes)
        s = summarize(simulate(cfg).dataset, cfg.formation.max_radius_change_m, cfg.formation.gain_m_per_rad)
        meas, pred = np.array(s["steady_phase_bias_rad"]), np.array(s["predicted_phase_bias_rad"])
        assert np.all(np.abs(meas - pred) <= np.maximum(0.2 * np.abs(pred), 0.005)), (seed, meas, pred)
        biases.append(pred)
    biases = np.array(biases)
    assert np.max(np.abs(biases)) > 0.05  # a bias worth predicting
    assert np.ptp(biases, axis=0).max() > 0.02  # and it depends on the offsets drawn


def test_predicted_bias_is_zero_with_the_sender_rate_prediction():
    from experiments.analysis.metrics import summarize

    cfg = _cfg(gps={"noise_m": 0.0, "velocity_noise_mps": 0.0}, network={"loss": 0.0})
    s = summarize(simulate(cfg).dataset, 10.0, 10.0)
    assert np.allclose(s["predicted_phase_bias_rad"], 0.0)
    assert np.max(np.abs(s["steady_phase_bias_rad"])) < 0.003  # the 0.1 degree quantum and the guidance


# --- JOIN until heard ----------------------------------------------------------------------------

def test_join_is_repeated_until_the_neighbour_answers():
    a = FormationNode(1, SETTINGS, {2: 0.0})
    b = FormationNode(2, SETTINGS, {1: 0.0})
    for m in a.leave_messages(1.0):
        b.receive(m, 1.0)
    assert 1 not in b.table
    a.join_messages(2.0)  # lost on the air
    out = a.periodic(2.5, own_at(0.0, 2.5))
    joins = [m for m in out.outbox if m.kind is Kind.JOIN]
    assert [m.dst for m in joins] == [2]
    b.receive(joins[0], 2.6)
    answer = [m for m in b.periodic(3.0, own_at(0.1, 3.0)).outbox if m.dst == 1]
    assert answer and answer[0].kind is Kind.THETA
    a.receive(answer[0], 3.1)
    assert not [m for m in a.periodic(3.5, own_at(0.0, 3.5)).outbox if m.kind is Kind.JOIN]


@pytest.mark.parametrize("loss", ["bernoulli", "bursty"])
def test_announced_leave_and_rejoin_reconverge_under_40_percent_loss(loss):
    """Ten seeds: the JOIN after an announced leave is lost 40 % of the time; every seed comes back."""
    from experiments.analysis.metrics import summarize

    net = {"latency_s": 0.05, "jitter_s": 0.02, "loss": 0.4} if loss == "bernoulli" else \
        {"latency_s": 0.05, "jitter_s": 0.02, "loss": 0.1, "burst": {"p_enter": 0.2, "p_exit": 0.4, "loss_bad": 1.0}}
    fault = {"kind": "leave", "aircraft": 3, "start_s": 30.0, "end_s": 40.0, "announce": True,
             "hold_center_en_m": [0.0, 62.0], "hold_radius_m": 30.0}
    for seed in range(10):
        cfg = _cfg(seed=seed, duration_s=100.0, network=net, faults=[fault])
        assert 0.38 < RadioSettings(loss=cfg.network.loss, burst=None if loss == "bernoulli" else
                                    BurstSettings(**cfg.network.burst.model_dump())).mean_loss() < 0.42
        ds = simulate(cfg).dataset
        s = summarize(ds, 10.0, 10.0)
        t = ds.time.values
        # aircraft 2 registered 3 again: it hears both neighbours most of the time (40 % loss times some out)
        assert np.mean(ds.table_size.values[t > 50.0, 1] == 2) > 0.6, seed
        assert np.mean(ds.table_size.values[t > 50.0, 2] == 1) > 0.6, seed
        assert s["convergence_time_s"] is not None and s["convergence_time_s"] <= 55.0, (seed, s["convergence_note"])
        assert s["convergence_reference_s"] == pytest.approx(40.0)


# --- metrics that cannot flatter -----------------------------------------------------------------

def test_a_run_that_stopped_early_gets_no_convergence_time():
    from experiments.analysis.metrics import summarize

    ds = simulate(_cfg(duration_s=90.0)).dataset
    ok = summarize(ds, 10.0, 10.0)
    assert ok["convergence_time_s"] is not None and ok["convergence_note"] is None
    ds.attrs["status"] = "ground strike: aircraft 2 at t=90.00 s"
    s = summarize(ds, 10.0, 10.0)
    assert s["convergence_time_s"] is None and "stopped early" in s["convergence_note"]


def test_no_edge_among_the_aircraft_present_is_null_not_zero():
    """Aircraft 2, the middle of the chain, leaves for good: 1 and 3 have no edge between them."""
    from experiments.analysis.metrics import summarize

    cfg = _cfg(duration_s=60.0, faults=[{"kind": "leave", "aircraft": 2, "start_s": 40.0}])
    s = summarize(simulate(cfg).dataset, 10.0, 10.0)
    assert s["aircraft_present_at_end"] == [1, 3]
    assert s["convergence_time_s"] is None and "no edge" in s["convergence_note"]
    assert s["final_phase_error_max_rad"] is None
    # nothing to be synchronised with after 40 s: 1 and 3 count only the time before (at most 20 s)
    for a in ("1", "3"):
        assert s["time_in_formation_s"][a] == pytest.approx(40.1, abs=0.2)
        assert s["time_synchronised_s"][a] <= 20.0 + 1e-9


def test_matrix_mode_logs_no_table_size():
    ds = simulate(_cfg(duration_s=30.0, formation__mode="matrix")).dataset
    assert np.all(np.isnan(ds.table_size.values))


def test_sender_rate_prediction_narrows_the_phase_band_in_wind():
    """5 m/s wind: ground speed and phase rate swing with the position on the circle, so the still-air rate
    mis-advances every neighbour; the rate the neighbour sent (from its GPS ground velocity) does not."""
    from experiments.analysis.study import study_metrics
    from experiments.simulation.config import load_config

    bands = {}
    for mode in ("sender", "still_air"):
        bands[mode] = [study_metrics(simulate(load_config(CONFIGS / "wind_5.yaml",
                                                          [f"formation.phase_rate={mode}", f"seed={seed}"])).dataset)
                       ["phase_error_band_rad"] for seed in (1, 2, 3)]
    assert all(a < b for a, b in zip(bands["sender"], bands["still_air"])), bands
    assert np.mean(bands["sender"]) < 0.7 * np.mean(bands["still_air"]), bands

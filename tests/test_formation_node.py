"""formation.node on hand-worked cases that the scenario tests do not pin one by one: an off-centre
circle, a curve's phase and phase rate, the own-phase prediction, the state a task leaves, the
messages' fields, JOIN offsets and their timing. Written for the survivors of mutation testing
(docs/testing.md)."""

import math

import numpy as np
import pytest

from autopilot.curves import Circle
from formation.node import FormationNode, Kind, Message, NodeSettings, OwnSense, _wrap

CENTRE = (40.0, -25.0)
R = 30.0


def settings(**changes):
    base = dict(center_en_m=CENTRE, radius_m=R, direction=1, gain_m_per_rad=10.0, max_radius_change_m=10.0,
                timeout_s=2.0, predict_phase=False)
    return NodeSettings(**{**base, **changes})


def on_circle(theta, t=0.0, speed=11.0, direction=1, fix=True, centre=CENTRE):
    """On the circle at phase theta, flying it clockwise (direction 1) or counter-clockwise at `speed`."""
    e, n = centre[0] + R * math.cos(theta), centre[1] + R * math.sin(theta)
    ve, vn = direction * speed * math.sin(theta), -direction * speed * math.cos(theta)
    return OwnSense(e, n, t, fix, speed, ve, vn)


def test_phase_and_rate_about_an_off_centre_circle():
    node = FormationNode(1, settings(), {2: 0.0})
    for theta in (0.3, 2.0, -2.5):
        s = on_circle(theta)
        assert node.phase_of(s.east_m, s.north_m) == pytest.approx(theta, abs=1e-12)
        # clockwise at 11 m/s on a 30 m circle: theta falls at 11 / 30 rad/s
        assert node.phase_rate_of(s.east_m, s.north_m, s.vel_e_mps, s.vel_n_mps) == pytest.approx(-11.0 / R, rel=1e-12)
    assert node.phase_rate_of(*CENTRE, 3.0, 4.0) == 0.0  # at the centre the phase has no rate
    assert node.still_air_rate(11.0) == pytest.approx(-11.0 / R, rel=1e-12)
    ccw = FormationNode(1, settings(direction=-1), {2: 0.0})
    assert ccw.still_air_rate(11.0) == pytest.approx(11.0 / R, rel=1e-12)


@pytest.mark.parametrize("direction", [1, -1])
def test_phase_and_rate_along_a_curve(direction):
    """With a curve, the arc-length phase 2 pi s / L and its rate from a short step of the motion: on a
    circle curve (same centre and radius) both are the polar ones, whatever the centre."""
    curve = Circle(CENTRE, R)
    node = FormationNode(1, settings(curve=curve, direction=direction), {2: 0.0})
    polar = FormationNode(1, settings(direction=direction), {2: 0.0})
    for theta in (0.3, 2.0, -2.5):
        s = on_circle(theta, direction=direction)
        assert _wrap(node.phase_of(s.east_m, s.north_m) - curve.phase_rad(s.east_m, s.north_m)) == pytest.approx(0, abs=1e-12)
        assert _wrap(node.phase_of(s.east_m, s.north_m) - polar.phase_of(s.east_m, s.north_m)) == pytest.approx(
            0.0, abs=1e-9)
        rate = node.phase_rate_of(s.east_m, s.north_m, s.vel_e_mps, s.vel_n_mps)
        # the step is 0.1 s along the tangent, 1.1 m: it ends atan(1.1 / 30) further round (the nearest
        # point of a circle is the radial one), 4.5e-4 short of the tangent rate 11 / 30
        assert rate == pytest.approx(-direction * math.atan(11.0 * 0.1 / R) / 0.1, rel=1e-9)
    assert node.still_air_rate(11.0) == pytest.approx(-direction * curve.orbital_rate_rps(11.0), rel=1e-12)


def test_own_phase_is_predicted_at_the_sender_rate_or_the_still_air_rate():
    """The own fix is 0.5 s old; a neighbour's phase (stamped at the task time) is aligned with where
    the aircraft is now. With the sender rate the own phase moves at its GPS rate (here twice the still-air
    rate: a tail wind), with the still-air rate at -V / R."""
    now, age = 20.0, 0.5
    gps_rate = -22.0 / R
    own = on_circle(1.0, t=now - age, speed=22.0)  # ground speed 22 m/s ...
    own = OwnSense(own.east_m, own.north_m, own.fix_time_s, True, 11.0, own.vel_e_mps, own.vel_n_mps)  # ... airspeed 11
    for mode, rate in (("sender", gps_rate), ("still_air", -11.0 / R)):
        node = FormationNode(1, settings(predict_phase=True, phase_rate=mode), {2: 0.0})
        theta_now = 1.0 + rate * age
        node.receive(Message(2, 1, Kind.THETA, now, theta_now - 0.1, rate_radps=gps_rate), now)
        out = node.periodic(now, own)
        assert out.u_r_m == pytest.approx(-10.0 * 0.1, abs=1e-9), mode
        assert node.u_r_m == out.u_r_m and node.theta_rad == pytest.approx(1.0, abs=1e-12)


def test_neighbour_phase_is_advanced_by_its_own_age():
    # stamped at 9.5 s, used at 10 s: advanced by 0.5 s at the rate it sent (not by now + stamp)
    node = FormationNode(1, settings(predict_phase=True), {2: 0.0})
    node.receive(Message(2, 1, Kind.THETA, 9.5, 1.0, rate_radps=-0.2), 9.6)
    out = node.periodic(10.0, on_circle(1.0 - 0.1, t=10.0))
    assert out.u_r_m == pytest.approx(-10.0 * _wrap(0.9 - (1.0 - 0.2 * 0.5)), abs=1e-9)


def test_state_and_messages_of_a_task():
    node = FormationNode(7, settings(), {2: 0.0, 3: 0.5})
    assert node.u_r_m == 0.0 and node.theta_rad is None  # before any task
    own = on_circle(0.4, t=3.0)
    out = node.periodic(3.2, own)
    assert out.radius_m == R + out.u_r_m and out.used == 0
    assert [(m.src, m.dst, m.kind, m.stamp_s) for m in out.outbox] == [(7, 2, Kind.THETA, 3.0), (7, 3, Kind.THETA, 3.0)]
    assert all(m.rate_radps == pytest.approx(-11.0 / R, rel=1e-12) for m in out.outbox)  # its own GPS rate
    assert all(m.theta_rad == pytest.approx(0.4, abs=1e-12) for m in out.outbox)
    # without a usable fix: no own phase, the nominal radius, u_r 0, and the JOIN requests still go out
    node.u_r_m = 3.0
    node.join_messages(5.0)
    out = node.periodic(10.0, on_circle(0.4, t=7.0, fix=False))
    assert out.u_r_m == 0.0 and node.u_r_m == 0.0 and out.radius_m == R and out.used == 0
    assert [(m.dst, m.kind, m.stamp_s, m.offset_rad) for m in out.outbox] == [(2, Kind.JOIN, 10.0, 0.0),
                                                                               (3, Kind.JOIN, 10.0, 0.5)]


def test_join_and_leave_messages_carry_the_time_and_offsets():
    node = FormationNode(1, settings(), {2: 0.25})
    assert [(m.src, m.dst, m.kind, m.stamp_s, m.offset_rad) for m in node.join_messages(4.5)] == [
        (1, 2, Kind.JOIN, 4.5, 0.25)]
    assert [(m.src, m.dst, m.kind, m.stamp_s) for m in node.leave_messages(6.0)] == [(1, 2, Kind.LEAVE, 6.0)]


def test_a_join_registers_the_opposite_offset_and_is_answered():
    node = FormationNode(1, settings(), {2: 0.0})
    node.receive(Message(5, 1, Kind.JOIN, 1.0, offset_rad=0.3), 1.0)  # 5 wants theta_5 - theta_1 = 0.3
    assert node.table[5].offset_rad == pytest.approx(-0.3) and 5 in node.neighbour_ids
    node.receive(Message(5, 1, Kind.JOIN, 2.0, offset_rad=0.4), 2.0)  # a repeated join updates the offset
    assert node.table[5].offset_rad == pytest.approx(-0.4)
    assert [m.offset_rad for m in node.join_messages(3.0) if m.dst == 5] == [pytest.approx(-0.4)]
    # its phase enters the law with that offset: theta_1 - theta_5 - (-0.4)
    node.receive(Message(5, 1, Kind.THETA, 3.0, 0.6), 3.0)
    out = node.periodic(3.0, on_circle(0.0, t=3.0))
    assert out.u_r_m == pytest.approx(-10.0 * (0.0 - 0.6 + 0.4), abs=1e-9)
    node.receive(Message(5, 1, Kind.LEAVE, 4.0), 4.0)
    assert 5 not in node.table and 5 not in node.neighbour_ids
    assert all(m.dst != 5 for m in node.join_messages(5.0))


def test_a_phase_heard_at_the_join_time_answers_the_join():
    node = FormationNode(1, settings(), {2: 0.0, 3: 0.0})
    node.join_messages(5.0)
    node.receive(Message(2, 1, Kind.THETA, 4.9, 0.1), 5.0)  # heard at exactly the join time: an answer
    out = node.periodic(5.2, on_circle(0.0, t=5.1))
    assert [m.dst for m in out.outbox if m.kind is Kind.JOIN] == [3]


def test_a_phase_with_the_same_stamp_refreshes_the_row():
    """Only a strictly older phase is dropped (reordering); the same fix heard again keeps the row fresh."""
    node = FormationNode(1, settings(), {2: 0.0})
    node.receive(Message(2, 1, Kind.THETA, 1.0, 0.2), 1.0)
    node.receive(Message(2, 1, Kind.THETA, 1.0, 0.2), 2.5)
    assert node.table[2].received_s == 2.5 and node.fresh(4.4) == [2]


def test_bad_phase_rate_mode_is_named():
    with pytest.raises(ValueError, match="phase_rate.*'wind'"):
        FormationNode(1, settings(phase_rate="wind"), {2: 0.0})


# --- the radio and the graph checks (formation.radio, formation.consensus) ------------------------

def _theta(src, dst, stamp):
    return Message(src, dst, Kind.THETA, stamp, 0.0)


def test_mean_loss_of_a_bursty_channel_is_the_stationary_mix_and_the_radio_loses_that():
    from formation.radio import BurstSettings, Radio, RadioSettings

    b = BurstSettings(p_enter=0.05, p_exit=0.25, loss_bad=0.8)
    s = RadioSettings(latency_s=0.0, jitter_s=0.0, loss=0.1, burst=b, max_rate_hz=1e6)
    pb = 0.05 / 0.30  # stationary P(bad) of the two-state chain
    assert s.mean_loss() == pytest.approx((1 - pb) * 0.1 + pb * 0.8, rel=1e-12)
    radio = Radio(s, 0.01, 3)
    for k in range(100000):
        radio.send(_theta(1, 2, k), k, 1.0)
    st = radio.links[(1, 2)]
    # burst-correlated drops: the variance is inflated; 0.01 is > 5 std of the mean over 1e5 messages
    assert st.dropped / st.sent == pytest.approx(s.mean_loss(), abs=0.01)


def test_a_bursty_link_starts_in_the_good_state():
    from formation.radio import BurstSettings, Radio, RadioSettings

    never_bad = BurstSettings(p_enter=0.0, p_exit=0.01, loss_bad=1.0)  # started bad, it would lose ~100
    radio = Radio(RadioSettings(latency_s=0.0, jitter_s=0.0, loss=0.0, burst=never_bad, max_rate_hz=1e6), 0.01, 0)
    for k in range(50):
        radio.send(_theta(1, 2, k), k, 1.0)
    assert radio.links[(1, 2)].dropped == 0


def test_links_draw_independent_losses():
    from formation.radio import Radio, RadioSettings

    radio = Radio(RadioSettings(latency_s=0.0, jitter_s=0.0, loss=0.5, max_rate_hz=1e6), 0.01, 0)
    lost = {(1, 2): [], (2, 1): [], (1, 3): []}
    for k in range(400):
        for link in lost:
            before = radio.links[link].dropped if link in radio.links else 0
            radio.send(_theta(*link, k), k, 1.0)
            lost[link].append(radio.links[link].dropped > before)
    a, b, c = (np.array(v) for v in lost.values())
    # independent fair coins agree on half the messages (+-5 std of 400 is +-0.125)
    assert abs(np.mean(a == b) - 0.5) < 0.125 and abs(np.mean(a == c) - 0.5) < 0.125


def test_delay_rounds_up_to_whole_ticks_and_is_at_least_one():
    from formation.radio import Radio, RadioSettings

    for latency, ticks in ((0.0, 1), (0.02, 2), (0.021, 3)):  # dt 0.01: 0.02 s is exactly two ticks
        radio = Radio(RadioSettings(latency_s=latency, jitter_s=0.0, loss=0.0, max_rate_hz=1e6), 0.01, 0)
        radio.send(_theta(1, 2, 0.0), 10, 1.0)
        got = [k for k in range(10, 20) if radio.deliver(k)]
        assert got == [10 + ticks], latency


def test_same_tick_deliveries_keep_the_send_order():
    from formation.radio import Radio, RadioSettings

    radio = Radio(RadioSettings(latency_s=0.05, jitter_s=0.0, loss=0.0, max_rate_hz=1e6), 0.01, 0)
    for i in range(5):
        radio.send(Message(1, 2, Kind.THETA, float(i), 0.0), 0, 1.0)
    assert [m.stamp_s for m in radio.deliver(5)] == [0.0, 1.0, 2.0, 3.0, 4.0]


def test_drop_counters_count_and_the_range_is_inclusive():
    from formation.radio import Radio, RadioSettings

    radio = Radio(RadioSettings(latency_s=0.0, jitter_s=0.0, loss=0.0, range_m=500.0, max_rate_hz=1e6), 0.01, 0)
    radio.send(_theta(1, 2, 0.0), 0, 500.0)  # at the range: delivered
    radio.send(_theta(1, 2, 0.1), 1, 500.1)
    radio.send(_theta(1, 2, 0.2), 2, 900.0)
    radio.set_link_down(1, 2, True)
    radio.send(_theta(1, 2, 0.3), 3, 1.0)
    radio.send(_theta(2, 1, 0.4), 4, 1.0)  # down both ways
    radio.set_link_down(2, 1, False)  # and up again, named either way round
    radio.send(_theta(1, 2, 0.5), 5, 1.0)
    st = radio.links[(1, 2)]
    assert (st.dropped_range, st.dropped_down, radio.links[(2, 1)].dropped_down) == (2, 1, 1)
    assert sum(len(radio.deliver(k)) for k in range(10)) == 2


def test_the_rate_bucket_refills_at_the_rate():
    from formation.radio import Radio, RadioSettings

    radio = Radio(RadioSettings(latency_s=0.0, jitter_s=0.0, loss=0.0, max_rate_hz=10.0), 0.01, 0)
    for i in range(10):  # empties the 10-deep bucket at tick 0
        radio.send(_theta(1, 2, 0.0), 0, 1.0)
    for i in range(5):  # 0.3 s later: 3 tokens back (10 Hz), not a full bucket
        radio.send(_theta(1, 2, 0.3), 30, 1.0)
    assert radio.links[(1, 2)].dropped_rate == 2


def test_graph_checks():
    import warnings

    from formation.consensus import GraphCycleWarning, RadiusConsensus, has_cycle, incidence_matrix

    assert has_cycle([(0, 1), (1, 0), (1, 2), (2, 0)], 3)  # a repeated edge first, then the cycle
    assert not has_cycle([(0, 1), (1, 0), (1, 2)], 3)
    for bad in ([(0, 3)], [(1, 1)], [(-1, 0)]):
        with pytest.raises(ValueError):
            incidence_matrix(bad, 3)
        with pytest.raises(ValueError):
            RadiusConsensus(bad, 3, 0.0, 10.0, 10.0, 1)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        RadiusConsensus([(0, 1), (1, 2)], 3, 0.0, 10.0, 10.0, 1)  # a tree: no warning
        with pytest.raises(GraphCycleWarning):
            RadiusConsensus([(0, 1), (1, 2), (2, 0)], 3, 0.0, 10.0, 10.0, 1)


def test_on_an_ellipse_the_phase_is_the_arc_length_one_not_the_polar_angle():
    from autopilot.curves import Ellipse

    curve = Ellipse(CENTRE, 60.0, 25.0, 0.4)
    node = FormationNode(1, settings(curve=curve), {2: 0.0})
    for e, n in ((90.0, -10.0), (10.0, 5.0), (40.0, -60.0)):
        assert node.phase_of(e, n) == pytest.approx(float(curve.phase_rad(e, n)), abs=1e-12)
    e, n = 90.0, -10.0
    polar = math.atan2(n - CENTRE[1], e - CENTRE[0])
    assert abs(_wrap(node.phase_of(e, n) - polar)) > 0.05  # the two differ off the axes


def test_a_repeated_join_keeps_the_phase_heard_and_a_stray_leave_is_harmless():
    node = FormationNode(1, settings(), {2: 0.0})
    node.receive(Message(5, 1, Kind.JOIN, 1.0, offset_rad=0.3), 1.0)
    node.receive(Message(5, 1, Kind.THETA, 1.5, 0.7), 1.5)
    node.receive(Message(5, 1, Kind.JOIN, 2.0, offset_rad=0.3), 2.0)  # its first answer was lost
    assert node.table[5].theta_rad == 0.7 and node.fresh(2.0) == [5]  # 2 has sent nothing yet
    assert node.table[5].stamp_s == 1.5
    node.receive(Message(9, 1, Kind.LEAVE, 3.0), 3.0)  # from an aircraft we never had
    assert set(node.table) == {2, 5} and node.neighbour_ids == (2, 5)

"""The fleet autopilot (autopilot/fleet.py over the compiled loops of autopilot/kernels.py) against one
autopilot.loops.Autopilot per wing: bit for bit."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from autopilot.design import DesignTargets, PlantCoefficients, design_gains
from autopilot.fleet import FleetAutopilot, FleetSense, TecsSettings, mix_elevons_fleet
from autopilot.kernels import trig
from autopilot.loops import TECS, Autopilot, Gains, mix_elevons
from autopilot.sensors import SENSE_COLUMNS, AttitudeSensors

COEFFS = PlantCoefficients(11.0, 9.4, 31.5, 2.4, 94.7, 23.8, 0.47, 10.5, 0.083, 0.50, 0.46, 0.083)
DT = 1.0 / 60.0


def random_gains(rng: np.random.Generator, damper: bool) -> Gains:
    """Designed gains of a randomly perturbed plant (the spread makes some wings saturate)."""
    c = PlantCoefficients(*(v * rng.uniform(0.6, 1.6) for v in (
        COEFFS.airspeed_mps, COEFFS.a_phi1, COEFFS.a_phi2, COEFFS.a_th1, 40.0, COEFFS.a_th3, COEFFS.a_v1,
        COEFFS.a_v2, COEFFS.pitch_trim_rad, COEFFS.elevator_trim, COEFFS.throttle_trim, COEFFS.alpha_trim_rad)))
    g = design_gains(c, DesignTargets(max_elevator=float(rng.choice([0.35, 1.0]))))
    kw = {"roll_kr": float(rng.uniform(0.2, 1.2))} if damper else {}
    return Gains(**{**g.__dict__, **kw, "yaw_washout_s": float(rng.uniform(0.3, 1.0))})


def build(seed: int, n: int, vertical: str, damper: str):
    rng = np.random.default_rng(seed)
    gains = [random_gains(rng, damper == "on" or (damper == "mixed" and k % 2 == 0)) for k in range(n)]
    banks = [float(rng.uniform(0.5, 0.8)) for _ in range(n)]
    settings_ = [TecsSettings(float(rng.uniform(5.0, 15.0)), 0.6, float(rng.uniform(0.5, 1.0)),
                              float(rng.uniform(1.5, 3.0))) for _ in range(n)]
    aps = [Autopilot(g, b, TECS(g, s.a_v2, s.altitude_wn, s.speed_wn, s.max_climb_mps) if vertical == "tecs" else None)
           for g, b, s in zip(gains, banks, settings_)]
    return rng, aps, gains, banks, settings_


def inputs(rng: np.random.Generator, n: int, steps: int):
    """Random walks around level flight with steps large enough to saturate every loop now and then."""
    base = np.array([0.0, 0.05, 0.0, 0.0, 0.0, 100.0, 11.0, 0.0])
    scale = np.array([0.08, 0.03, 0.3, 0.2, 0.2, 0.8, 0.3, 0.3])
    x = base + rng.normal(size=(n, 8)) * scale
    for t in range(steps):
        x = x + rng.normal(size=(n, 8)) * scale * 0.3
        if t % 50 == 0:  # jumps: upsets, altitude and speed steps
            x = x + rng.normal(size=(n, 8)) * scale * 10.0
        sp = np.stack([rng.normal(0.0, 0.6, n), 100.0 + rng.normal(0.0, 15.0, n), 11.0 + rng.normal(0.0, 3.0, n)])
        yield sp, x.copy()


def run_fleet(fleet: FleetAutopilot, how: str, t: int, sp, x) -> tuple[np.ndarray, ...]:
    """One tick through the array API ("array"), the plain-float rows API ("rows"), or each in turn."""
    if how == "rows" or (how == "alternate" and t % 3 == 1):
        out = np.array(fleet.update_rows(DT, sp[0].tolist(), sp[1].tolist(), sp[2].tolist(), x.tolist()))
        return tuple(out.T)
    cmd = fleet.update(DT, sp[0], sp[1], sp[2], FleetSense(*(x[:, j].copy() for j in range(8))))
    return cmd.elevator, cmd.aileron, cmd.throttle, cmd.elevon_left, cmd.elevon_right


def same(a, b) -> bool:
    """Equal bit for bit (NaN and the sign of zero included)."""
    return np.asarray(a, dtype=float).tobytes() == np.asarray(b, dtype=float).tobytes()


# the backend names only the vehicles' choice of I/O form around the one compiled implementation
@pytest.mark.parametrize("backend,how", [("numpy", "array"), ("scalar", "rows"), ("numpy", "alternate")])
@pytest.mark.parametrize("vertical", ["classic", "tecs"])
@pytest.mark.parametrize("damper", ["off", "on", "mixed"])
@pytest.mark.parametrize("seed", [0, 1])
def test_fleet_equals_the_per_wing_autopilot_bit_for_bit(backend, how, vertical, damper, seed):
    n, steps = 7, 400
    rng, aps, gains, banks, ts = build(seed, n, vertical, damper)
    tecs = None if vertical == "classic" else ts
    fleet = FleetAutopilot(gains, banks, tecs, backend=backend)
    seen = {"ail_sat": 0, "thr_sat": 0, "elev_mix": 0, "pitch_cap": 0}
    for tick, (sp, x) in enumerate(inputs(rng, n, steps)):
        got = run_fleet(fleet, how, tick, sp, x)
        ref = [ap.update(DT, sp[0, k], sp[1, k], sp[2, k], *x[k]) for k, ap in enumerate(aps)]
        e, a, t = (np.array(c) for c in zip(*ref))
        lr = np.array([mix_elevons(ek, ak) for ek, ak in zip(e, a)])
        assert same(got[0], e) and same(got[1], a) and same(got[2], t)
        assert same(got[3], lr[:, 0]) and same(got[4], lr[:, 1])
        i = fleet.integrals()
        assert same(i["roll"], [ap.roll.pi.i for ap in aps]) and same(i["pitch"], [ap.pitch.pi.i for ap in aps])
        if vertical == "tecs":
            assert same(i["total"], [ap.tecs.total.i for ap in aps])
            assert same(i["balance"], [ap.tecs.balance.i for ap in aps])
        else:
            assert same(i["alt"], [ap.alt.pi.i for ap in aps]) and same(i["speed"], [ap.speed.i for ap in aps])
        seen["ail_sat"] += int(np.sum(np.abs(a) == 1.0))
        seen["thr_sat"] += int(np.sum((t == 0.0) | (t == 1.0)))
        seen["elev_mix"] += int(np.sum(np.abs(a) > 0.5))
        seen["pitch_cap"] += int(np.sum(e == np.array([g.max_elevator for g in gains])))
    # the run went through the saturations the anti-windup logic handles
    assert all(v > 0 for v in seen.values()), seen


@pytest.mark.parametrize("backend", ["numpy", "scalar"])
def test_from_autopilots_and_a_changed_gain_is_seen(backend):
    rng, aps, gains, banks, _ = build(3, 4, "tecs", "mixed")
    fleet = FleetAutopilot.from_autopilots(aps, backend=backend)
    # the same fleet with one wing's roll gain changed in its last digit must differ at once
    off = Gains(**{**gains[2].__dict__, "roll_kp": math.nextafter(gains[2].roll_kp, math.inf)})
    other = FleetAutopilot([*gains[:2], off, gains[3]], banks,
                           [TecsSettings(1.0, 0.6, 0.8)] * 4, backend=backend)  # other TECS too
    differs = False
    for sp, x in inputs(rng, 4, 60):
        sense = FleetSense(*(x[:, j].copy() for j in range(8)))
        cmd = fleet.update(DT, sp[0], sp[1], sp[2], sense)
        ref = np.array([ap.update(DT, sp[0, k], sp[1, k], sp[2, k], *x[k]) for k, ap in enumerate(aps)])
        assert same(cmd.elevator, ref[:, 0]) and same(cmd.aileron, ref[:, 1]) and same(cmd.throttle, ref[:, 2])
        differs |= not same(other.update(DT, sp[0], sp[1], sp[2], sense).aileron, cmd.aileron)
    assert differs


def test_mixed_vertical_modes_are_refused():
    g = design_gains(COEFFS)
    with pytest.raises(ValueError):
        FleetAutopilot.from_autopilots([Autopilot(g, 0.7), Autopilot(g, 0.7, TECS(g, 10.0, 0.6, 0.8))])
    with pytest.raises(ValueError):
        FleetAutopilot([g, g], [0.7])


finite = st.floats(-1e6, 1e6, allow_nan=False, allow_infinity=False)
special = st.one_of(finite, st.sampled_from([0.0, -0.0, 1.0, -1.0, 1e-300, -1e-300]))


@settings(max_examples=60, deadline=None)
@given(st.lists(st.tuples(special, special), min_size=1, max_size=6))
def test_mix_equals_mix_elevons(pairs):
    e, a = np.array(pairs).T
    left, right = mix_elevons_fleet(e, a)
    ref = np.array([mix_elevons(x, y) for x, y in pairs])
    assert same(left, ref[:, 0]) and same(right, ref[:, 1])


@settings(max_examples=40, deadline=None)
@given(st.lists(st.tuples(*[special] * 11), min_size=3, max_size=3, unique_by=lambda t: t[0]),
       st.sampled_from(["classic", "tecs"]), st.sampled_from(["numpy", "scalar"]))
def test_extreme_inputs_bit_for_bit(rows, vertical, backend):
    """Arbitrary (finite) setpoints and sensed values, signed zeros included, over three ticks."""
    g = design_gains(COEFFS)
    g2 = Gains(**{**g.__dict__, "roll_kr": 0.5})
    gains = [g, g2, g]
    t = [TecsSettings(10.5, 0.6, 0.8)] * 3 if vertical == "tecs" else None
    aps = [Autopilot(x, 0.7, TECS(x, 10.5, 0.6, 0.8) if t else None) for x in gains]
    fleet = FleetAutopilot(gains, 0.7, t, backend=backend)
    x = np.array(rows)
    with np.errstate(all="ignore"):  # huge values overflow to inf in both implementations alike
        for _ in range(3):
            sense = FleetSense(*(x[:, 3 + j].copy() for j in range(8)))
            cmd = fleet.update(DT, x[:, 0], x[:, 1], x[:, 2], sense)
            ref = np.array([ap.update(DT, *row) for ap, row in zip(aps, x.tolist())])
            assert same(cmd.elevator, ref[:, 0]) and same(cmd.aileron, ref[:, 1]) and same(cmd.throttle, ref[:, 2])


def test_kernel_trigonometry_is_the_math_modules():
    """The compiled loops' cos and sin are the C library's, as Python's math (no SVML, no other libm):
    checked over angles where a different implementation would show an ulp somewhere."""
    rng = np.random.default_rng(5)
    x = np.concatenate([rng.uniform(-4.0, 4.0, 20000), rng.uniform(-1e3, 1e3, 2000), [0.0, -0.0, 1e-300, math.pi,
                                                                                        -math.pi / 2, 1e6]])
    out = np.empty((2, x.size))
    trig(x, out)
    assert same(out[0], [math.cos(v) for v in x.tolist()]) and same(out[1], [math.sin(v) for v in x.tolist()])


@pytest.mark.parametrize("vertical", ["classic", "tecs"])
def test_sense_update_is_the_sensors_then_update(vertical):
    """The sensors' arithmetic in the compiled call (truth + bias + std * draw) equals
    AttitudeSensors.sense followed by update, bit for bit, on the same streams."""
    n = 5
    rng, aps, gains, banks, ts = build(7, n, vertical, "mixed")
    tecs = None if vertical == "classic" else ts
    a, b = FleetAutopilot(gains, banks, tecs), FleetAutopilot(gains, banks, tecs)

    def sensors():
        return AttitudeSensors([np.random.default_rng(100 + k) for k in range(n)], 0.01, 0.02, 0.003, 0.5, 0.2, 0.1)

    sa, sb = sensors(), sensors()
    out = np.empty((5, n))
    cols = np.array(SENSE_COLUMNS, dtype=np.int64)
    for tick, (sp, x) in enumerate(inputs(rng, n, 200)):
        truth = rng.normal(size=(n, 13))
        truth[:, SENSE_COLUMNS] = x
        cmd = a.update(DT, sp[0], sp[1], sp[2], sa.sense(truth))
        b.sense_update(DT, sp[0].copy(), sp[1].copy(), sp[2].copy(), np.ascontiguousarray(truth.T), cols, sb.bias,
                       sb.std, sb.draws(), out)
        for k, v in enumerate((cmd.elevator, cmd.aileron, cmd.throttle, cmd.elevon_left, cmd.elevon_right)):
            assert same(out[k], v), (tick, k)

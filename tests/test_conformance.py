"""Every registered implementation keeps its interface's contract: formation laws (node and matrix form
agree bit for bit), vehicle kinds (state, log variables, tick), curves (geometry and round trip),
exporters (a whole file from a saved run). Parametrised over the registries as they stand, so a
user's registration is held to the same contract."""

import math

import numpy as np
import pytest

from autopilot.curves import CURVES, curve_from_params
from autopilot.paths import PATHS, PathCurve, build_path, path_from_params
from experiments.analysis.export import EXPORTERS
from experiments.runfile import AIRCRAFT_VARS, Termination
from experiments.simulation.config import parse_config
from experiments.simulation.vehicles import VEHICLES
from fdm.records import FleetState
from formation.consensus import RadiusConsensus
from fdm.earth import wrap_pi
from formation.laws import LAWS, ConsensusLaw, LawSettings
from formation.node import FormationNode, NodeSettings, OwnSense
from tests.conftest import on_circle

EDGES = [(0, 1), (1, 2), (1, 3), (3, 4)]  # a tree of five aircraft, ids 10..14


@pytest.mark.parametrize("name", sorted(LAWS))
@pytest.mark.parametrize("direction", [-1, 1])
def test_law_node_and_matrix_form_agree_bit_for_bit(name, direction):
    """Five on-board nodes, each told its neighbours' exact phases, give the matrix form's u_r exactly."""
    law = LAWS[name](LawSettings(direction, 10.0, 6.0))
    assert law.name == name and isinstance(law.predictions_apply, bool) and isinstance(law.saturates, bool)
    assert law.node in ("standard", "paparazzi")
    _node_and_matrix_agree(law, direction)


class _WrapFirst(ConsensusLaw):
    """A subclass that changes only the row error (the offset after the wrap, as Paparazzi's module)."""

    name = "wrap_first_test"
    predictions_apply = False

    def errors(self, theta_i, theta_j, offset_rad):
        return wrap_pi(np.asarray(theta_i) - theta_j) - offset_rad


@pytest.mark.parametrize("direction", [-1, 1])
def test_a_law_that_changes_only_the_row_error_is_flown_with_it_on_board(direction):
    """Regression: the paper's law sums one node's rows in floats; a subclass's own ``errors`` must still
    be what the node flies (the fast path once summed the paper's errors for it, silently)."""
    law = _WrapFirst(LawSettings(direction, 10.0, 6.0))
    u = _node_and_matrix_agree(law, direction)
    paper = _node_and_matrix_agree(ConsensusLaw(LawSettings(direction, 10.0, 6.0)), direction)
    assert u != paper  # the long-way rows (|wrap(theta_i - theta_j) - delta| > pi) change sign


def _node_and_matrix_agree(law, direction) -> list[float]:
    rng = np.random.default_rng(5)
    flown = []
    desired = rng.uniform(-math.pi, math.pi, len(EDGES))
    matrix = RadiusConsensus(EDGES, 5, desired, 10.0, 6.0, direction, law=law)
    neighbours = {k: {} for k in range(5)}
    for (i, j), z in zip(EDGES, desired):
        neighbours[i][j], neighbours[j][i] = z, -z
    settings = NodeSettings((0.0, 0.0), 30.0, direction, 10.0, 6.0, predict_phase=False, law=law)
    for _ in range(50):
        theta = rng.uniform(-math.pi, math.pi, 5) * rng.choice([0.05, 1.0])  # small and large errors
        u_node = []
        for k in range(5):
            node = FormationNode(k, settings, neighbours[k])
            for j in neighbours[k]:
                row = node.table[j]
                row.theta_rad, row.stamp_s, row.received_s = float(theta[j]), 0.0, 0.0
            east, north = 30.0 * math.cos(theta[k]), 30.0 * math.sin(theta[k])
            node_theta = math.atan2(north, east)  # the phase the node computes from its position
            theta_k = theta.copy()
            theta_k[k] = node_theta
            u_node.append(node.periodic(0.0, OwnSense(east, north, 0.0, True, 11.0)).u_r_m)
            assert u_node[-1] == matrix.radius_correction(theta_k)[k]
        if law.saturates:  # a law that clips keeps |u_r| within max_radius_change_m
            assert all(abs(u) <= 6.0 for u in u_node)
        flown += u_node
    return flown


def _small_config(model):
    return parse_config({
        "name": "conf", "seed": 3, "model": model, "duration_s": 2.0,
        "trajectory": {"type": "circle", "radius_m": 30.0, "direction": "ccw"},
        "formation": {"graph": {"edges": [[1, 2]]}},
        "aircraft": [on_circle(1, 0.0, 30.0, "ccw"), on_circle(2, 1.0, 30.0, "ccw")],
    })


@pytest.mark.parametrize("kind", sorted(VEHICLES))
def test_vehicle_kind_keeps_the_contract(kind):
    cls = VEHICLES[kind]
    cfg = _small_config(kind)
    assert cls.kind == kind and cls.tick_s(cfg) > 0.0 and isinstance(cls.tick_name(cfg), str)
    assert not set(cls.log_vars) & set(AIRCRAFT_VARS)  # a model adds variables, never redefines the common ones
    assert all(len(spec) == 2 and all(isinstance(x, str) for x in spec) for spec in cls.log_vars.values())
    v = cls(cfg)
    assert v.n == 2
    st = v.state()
    assert isinstance(st, FleetState) and st.east_m.shape == (2,)
    np.testing.assert_allclose(st.east_m, [30.0, 30.0 * math.cos(1.0)], atol=1e-3)  # where the config put them
    for _ in range(int(round(1.0 / cls.tick_s(cfg)))):
        v.step(np.full(2, 0.3), np.full(2, 50.0), np.full(2, 11.0))
    st = v.state()
    extras = v.extras()
    assert set(extras) == set(cls.log_vars)
    assert all(np.asarray(x).shape == (2,) and np.all(np.isfinite(x)) for x in extras.values())
    assert v.failure() is None or isinstance(v.failure(), Termination)
    # one second of flight at 11 m/s (within what the 6-DOF hold lets the airspeed swing)
    assert np.all(np.abs(np.hypot(st.vel_e_mps, st.vel_n_mps) - 11.0) < 1.0)


@pytest.mark.parametrize("name", sorted(CURVES))
def test_curve_kind_keeps_the_contract(name):
    kind = CURVES[name]
    keys = {"radius_m": 30.0, "semi_axes_m": (40.0, 25.0), "straight_m": 50.0, "area_m2": 3000.0, "aspect": 1.5}
    curve = kind.from_config((5.0, -3.0), 0.4, **{k: keys[k] for k in kind.config_keys})
    again = curve_from_params(curve.params())
    e, n = curve.points(181)
    np.testing.assert_allclose(again.distance_m(e, n), 0.0, atol=1e-6)  # the round trip is the same curve
    np.testing.assert_allclose(curve.distance_m(e, n), 0.0, atol=1e-6)
    np.testing.assert_allclose(curve.evaluate(e, n).phi, 0.0, atol=1e-6 * curve.length_m() ** 2)
    theta = curve.phase_rad(e, n)
    assert np.all((theta >= -math.pi) & (theta <= math.pi))
    seg = np.hypot(np.diff(e), np.diff(n)).sum()
    assert seg == pytest.approx(curve.length_m(), rel=1e-3)
    assert 0.0 < curve.smallest_size_m() < curve.length_m()
    assert curve.length_m(2.0) > curve.length_m()  # u_r > 0 grows the level set


@pytest.mark.parametrize("name", sorted(PATHS))
def test_path_kind_keeps_the_contract(name):
    """A parametric path (autopilot.paths.Path): f, f', f'' as (3, n) arrays, its length that of its polyline,
    the round trip through params(), and its view as a curve (PathCurve) on itself."""
    from tests.test_paths import KEYS

    kind = PATHS[name]
    keys = {k: KEYS[name][k] for k in kind.config_keys}
    for arc in (False, True):
        path = build_path(name, (5.0, -3.0), 0.4, 60.0, keys, arc)
        assert path.dims in (2, 3) and path.dims == kind.dims
        w = np.linspace(0.0, 2.0 * math.pi, 2001)
        f0, f1, f2 = path.evaluate(w)
        assert f0.shape == f1.shape == f2.shape == (3, w.size)
        seg = np.sqrt(np.sum(np.diff(f0[: path.dims], axis=1) ** 2, axis=0)).sum()
        assert seg == pytest.approx(path.length_m(), rel=1e-5)
        np.testing.assert_array_equal(path_from_params(path.params()).evaluate(w)[0], f0)
        curve = PathCurve(path)
        e, n = curve.points(181)
        np.testing.assert_allclose(curve.distance_m(e, n), 0.0, atol=1e-6)
        assert curve_from_params(curve.params()).length_m() == pytest.approx(curve.length_m(), rel=1e-12)
        theta = curve.phase_rad(e, n)
        assert np.all((theta >= -math.pi) & (theta <= math.pi))


@pytest.fixture(scope="module")
def saved_run(tmp_path_factory):
    from experiments.analysis.outputs import read_dataset, write_dataset
    from experiments.simulation.runner import simulate

    path = tmp_path_factory.mktemp("run") / "timeseries.nc"
    write_dataset(path, simulate(_small_config("kinematic")).dataset)
    return read_dataset(path)


@pytest.mark.parametrize("name", sorted(EXPORTERS))
def test_exporter_keeps_the_contract(name, saved_run, tmp_path):
    exporter = EXPORTERS[name]
    path = exporter.write(saved_run, tmp_path / f"out.{exporter.suffix}")
    assert path == tmp_path / f"out.{exporter.suffix}" and path.stat().st_size > 0
    assert [p.name for p in tmp_path.iterdir()] == [path.name]  # written whole: no temporary left beside it

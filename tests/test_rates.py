"""measured_rates: the decay of each edge mode, fitted as an exponential or, when the mode crosses zero, as a
decaying oscillation — against known signals and against an independent envelope fit of the demo's slow mode.
(Regression: the former log-linear fit over a window of |q| gave -0.002 1/s, "a growing mode", for the demo.)"""

import math

import numpy as np
import pytest
import xarray as xr

from experiments.analysis.metrics import decay_rate, measured_rates, summarize
from experiments.simulation.config import load_config
from experiments.simulation.runner import simulate
from formation.consensus import incidence_matrix

from .conftest import CONFIGS


def test_decay_rate_of_a_known_exponential_and_a_known_oscillation():
    t = np.arange(0.0, 40.0, 0.1)
    # an exact exponential is also fitted by e^{-rt} cos(wt) with w -> 0: the four-parameter fit is
    # ill-conditioned there to ~1e-5 in r (measured_rates fits one-signed modes log-linearly, exactly)
    assert decay_rate(t, 0.8 * np.exp(-0.13 * t)) == pytest.approx(0.13, rel=1e-4)
    assert decay_rate(t, 0.8 * np.exp(-0.17 * t) * np.cos(0.4 * t + 0.3)) == pytest.approx(0.17, rel=1e-6)
    noisy = 0.8 * np.exp(-0.17 * t) * np.cos(0.4 * t + 0.3) + np.random.default_rng(1).normal(0, 0.002, t.size)
    assert decay_rate(t, noisy) == pytest.approx(0.17, rel=0.05)
    assert decay_rate(t, 0.8 * np.exp(+0.05 * t) * np.cos(0.4 * t)) is None  # growing: no decay rate


def _dataset(modes, t, r=30.0):
    """A saved run whose edge errors are the given per-mode signals on a 3-aircraft chain, unsaturated."""
    B = incidence_matrix([(0, 1), (1, 2)], 3)
    lam, vecs = np.linalg.eigh(B.T @ B)
    z = np.stack(modes, axis=1) @ vecs.T
    n = t.size
    return xr.Dataset(
        {"edge_error_rad": (("time", "edge"), z), "radius_cmd_m": (("time", "aircraft"), np.full((n, 3), r))},
        coords={"time": t, "aircraft": [1, 2, 3], "edge_tail": ("edge", [1, 2]), "edge_head": ("edge", [2, 3])},
        attrs={"engage_s": 0.0, "reference_radius_m": r})


def test_measured_rates_of_known_modes():
    t = np.arange(0.0, 120.0, 0.1)
    ds = _dataset([0.25 * np.exp(-0.05 * t), 0.2 * np.exp(-0.2 * t) * np.cos(0.5 * t)], t)
    rates = measured_rates(ds, 10.0)
    assert rates == pytest.approx([0.05, 0.2], rel=1e-3)


@pytest.fixture(scope="module")
def demo():
    return simulate(load_config(CONFIGS / "imav2017.yaml")).dataset


def test_the_demo_modes_decay_at_the_rate_of_their_envelope(demo):
    """The demo's slow mode oscillates (period ~50 s) as it decays: its rate is that of its envelope. The
    truth here is independent of the fit: a log-linear line through the peaks of |q| after the last
    saturated sample, above the noise."""
    s = summarize(demo, 10.0, 10.0)
    rates = s["measured_rates"]
    assert all(r is not None and r > 0.0 for r in rates)  # a converging formation reads as decaying
    t, z = demo.time.values, demo.edge_error_rad.values
    B = incidence_matrix([(0, 1), (1, 2)], 3)
    _, vecs = np.linalg.eigh(B.T @ B)
    unsat = np.all(np.abs(demo.radius_cmd_m.values - 30.0) < 0.999 * 10.0, axis=1)
    start = np.flatnonzero(~unsat & (t >= 20.0))[-1] + 1
    q = np.abs(z[start:] @ vecs[:, 0])
    tq = t[start:]
    peaks = [0] + [k for k in range(1, q.size - 1) if q[k] >= q[k - 1] and q[k] >= q[k + 1] and q[k] > 0.02]
    assert len(peaks) >= 2
    envelope_rate = -np.polyfit(tq[peaks], np.log(q[peaks]), 1)[0]
    assert rates[0] == pytest.approx(envelope_rate, rel=0.15)
    # beside the first-order prediction V k / R^2 = 0.122 1/s: the guidance lag makes it second order
    assert s["predicted_rates"][0] == pytest.approx(11.0 * 10.0 / 900.0)
    assert 0.5 * s["predicted_rates"][0] < rates[0] < 2.0 * s["predicted_rates"][0]
    assert math.isfinite(rates[1])


def test_the_summary_of_a_log_without_rows_is_nulls_not_an_error(demo):
    """A run interrupted before its first logged row (or a truncated file) summarises to nulls with a note.
    (Regression: IndexError.)"""
    empty = demo.isel(time=slice(0, 0)).assign_attrs(status="interrupted")
    s = summarize(empty, 10.0, 10.0)
    assert s["duration_s"] == 0.0 and s["convergence_time_s"] is None and "interrupted" in s["convergence_note"]
    assert s["final_phase_error_max_rad"] is None and s["measured_rates"] == [None, None]

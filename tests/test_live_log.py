"""A run's live outputs fed from the run's own log (experiments/simulation/recorder.py, rows_together
and logged; experiments/analysis/live/worker.py): the recorder keeps its logs as one row table, a
logged row goes to the output process in one copy, and the child hands the rows waiting to each
output in batches. Checked against the run's dataset, value for value, and against a run without
live."""

import json
import os
import time

import numpy as np
import pytest

from experiments.analysis.live import Paced
from experiments.analysis.live.replay import row_variables
from experiments.analysis.live.worker import HOLD_FRAMES
from experiments.simulation.config import load_config
from experiments.simulation.runner import simulate

from .conftest import CONFIGS

pytestmark = pytest.mark.skipif(not hasattr(os, "fork"), reason="the output process needs fork")


def _cfg():
    return load_config(CONFIGS / "imav2017.yaml", ["duration_s=30", "formation.engage_s=5"])


class _Frames:
    """A LiveOutput (frame by frame) that writes what the child gave it to a file at close."""

    def __init__(self, path):
        self.path = str(path)
        self.got = []

    def open(self, meta):
        pass

    def frame(self, t_s, rows, edge_error_rad):
        self.got.append([t_s, {k: np.asarray(v).tolist() for k, v in rows.items() if not k.startswith("_")},
                         np.asarray(edge_error_rad).tolist()])

    def close(self):
        with open(self.path, "w") as f:
            json.dump(self.got, f)


class _Batches(_Frames):
    """The same, taking several frames at once (frames()); slow, so that the run gets ahead of it."""

    def frame(self, t_s, rows, edge_error_rad):  # a frame alone comes this way: kept as a batch of one
        self.got.append([[t_s], {k: [np.asarray(v).tolist()] for k, v in rows.items() if not k.startswith("_")},
                         [np.asarray(edge_error_rad).tolist()]])

    def frames(self, t_s, rows, edge_error_rad):
        time.sleep(0.004)
        self.got.append([np.asarray(t_s).tolist(), {k: np.asarray(v).tolist() for k, v in rows.items()
                                                     if not k.startswith("_")}, np.asarray(edge_error_rad).tolist()])


def _as_frames(got, batched):
    """[(t, rows, edges)] frame by frame, and the batch sizes."""
    if not batched:
        return got, [1] * len(got)
    out, sizes = [], []
    for ts, rows, edges in got:
        sizes.append(len(ts))
        for k, t in enumerate(ts):
            out.append([t, {name: v[k] for name, v in rows.items()}, edges[k]])
    return out, sizes


@pytest.mark.parametrize("batched", [False, True])
def test_the_child_reads_every_row_where_the_run_wrote_it(tmp_path, batched):
    plain = simulate(_cfg()).dataset
    out = (_Batches if batched else _Frames)(tmp_path / "got.json")
    paced = Paced([out], speed=0, process=True)
    live = simulate(_cfg(), observers=[paced]).dataset
    # the run is the same, bit for bit, with its logs in the shared memory
    for name in plain.data_vars:
        np.testing.assert_array_equal(live[name].values, plain[name].values)
    got, sizes = _as_frames(json.loads((tmp_path / "got.json").read_text()), batched)
    assert paced.stats["frames"] == plain.sizes["time"] == len(got)
    assert [t for t, _, _ in got] == plain.time.values.tolist()
    names = row_variables(plain)
    for i, (_, rows, edges) in enumerate(got):
        assert set(rows) == set(names)
        for name in names:
            np.testing.assert_array_equal(np.array(rows[name], dtype=float), plain[name].values[i])
        np.testing.assert_array_equal(np.array(edges, dtype=float), plain.edge_error_rad.values[i])
    if batched:  # the run was ahead of the output: frames came together, never more than HOLD_FRAMES
        assert max(sizes) > 1 and max(sizes) <= HOLD_FRAMES


class _Indexed:
    """An observer that asks for the logs as one row table and is told rows by index."""

    rows_together = True

    def __init__(self):
        self.told = []

    def attach_log(self, logs, edge_log, table):
        self.logs, self.edge_log, self.table = logs, edge_log, table

    def open(self, meta):
        pass

    def logged(self, i, t_s):
        self.told.append((i, t_s, self.table[i].copy()))

    def close(self):
        pass


def test_the_recorder_keeps_its_logs_as_one_row_table_when_asked():
    plain = simulate(_cfg()).dataset
    obs = _Indexed()
    live = simulate(_cfg(), observers=[obs]).dataset
    for name in plain.data_vars:
        np.testing.assert_array_equal(live[name].values, plain[name].values)
    # told once a row, in order, when the row was whole, at the dataset's times; each row of the table
    # is every log's row in the order of the logs, then the edges'
    assert [i for i, _, _ in obs.told] == list(range(plain.sizes["time"]))
    assert [t for _, t, _ in obs.told] == plain.time.values.tolist()
    names = list(obs.logs)
    for i, _, row in obs.told:
        want = np.concatenate([plain[name].values[i] for name in names] + [plain.edge_error_rad.values[i]])
        np.testing.assert_array_equal(row, want)

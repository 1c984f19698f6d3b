"""Regression: every shipped config gives the results it gave when tests/data/results_digests.json was
recorded (timeseries variables and summary values, bit for bit). It pins refactors, not physics: a change
meant to move results re-records the file with ``python tests/results_digest.py --record
tests/data/results_digests.json`` and says in its commit what moved and why.

The fast test flies every config on the kinematic model; the slow one every config on the 6-DOF model.
"""

import json
from pathlib import Path

import pytest

from tests.results_digest import CONFIGS, differences, run_digest

RECORDED = json.loads((Path(__file__).parent / "data" / "results_digests.json").read_text())["runs"]
SHIPPED = sorted(p.stem for p in CONFIGS.glob("*.yaml"))


def test_every_shipped_config_is_recorded():
    assert sorted({k.split("/")[0] for k in RECORDED}) == SHIPPED


@pytest.mark.parametrize("config", SHIPPED)
def test_kinematic_results_unchanged(config):
    run = f"{config}/kinematic"
    assert differences({run: RECORDED[run]}, {run: run_digest(CONFIGS / f"{config}.yaml", "kinematic")}) == []


@pytest.mark.slow
@pytest.mark.parametrize("config", SHIPPED)
def test_sixdof_results_unchanged(config):
    run = f"{config}/jsbsim"
    assert differences({run: RECORDED[run]}, {run: run_digest(CONFIGS / f"{config}.yaml", "jsbsim")}) == []

"""Tacview's fixed-point frame text (experiments/analysis/live/tacview.py FixedPointText): the `%`
template's text, to a unit of the last digit at most, and a large fleet's stream read back."""

import random
import re

import numpy as np

from experiments.analysis.live.tacview import FIXED_POINT_FROM, FixedPointText, TacviewOutput

_NUM = re.compile(r"-?\d+(?:\.\d+)?")


def _units(text: str) -> int:
    """A fixed-point number in units of its last digit: "-12.34" -> -1234."""
    return int(text.replace(".", ""))


def test_fixed_point_text_is_the_templates_to_a_unit_of_the_last_digit():
    template = "a,T=%.8f|%.2f|%.1f,b=%.2f|%.0f%%|%.6f|%.7f\n"
    precision = (8, 2, 1, 2, 0, 6, 7)
    f = FixedPointText(template)
    rng = random.Random(1)
    special = [0.0, -0.0, 0.5, -0.05, 0.125, 999999.994, 0.999999995, -1e-9, 2.675, 99999.995, 9.9999999996]
    same = 0
    for _ in range(20000):
        x = [rng.choice([-1, 1]) * 10 ** rng.uniform(-10, 6.2) for _ in precision]
        x[rng.randrange(len(x))] = rng.choice(special)
        want, got = template % tuple(x), f(np.array(x))
        if got is None:  # a number of 10**6 or more: the caller takes the template
            assert max(abs(v) for v in x) >= 999999.5 - 1e-6
            continue
        got = got.decode()
        same += got == want
        # the same text around the numbers, each number within one unit of its last digit
        assert _NUM.sub("#", got) == _NUM.sub("#", want)
        for a, b in zip(_NUM.findall(want), _NUM.findall(got)):
            assert len(a.partition(".")[2]) == len(b.partition(".")[2])
            assert abs(_units(a) - _units(b)) <= 1, (x, want, got)
    assert same > 15000  # different only where x * 10**p is within a rounding error of a half


def test_a_large_fleet_frame_is_the_template_text():
    n = 40
    ids = list(range(1, n + 1))
    edges = [(i, i + 1) for i in range(1, n)]
    out = TacviewOutput(port=0)
    out._prepare({"aircraft_ids": ids, "edges": edges})
    assert out._fixed is not None and 7 * n + 2 * len(edges) >= FIXED_POINT_FROM
    rng = np.random.default_rng(2)
    for _ in range(50):
        rows = {"east_m": rng.normal(0, 500, n), "north_m": rng.normal(0, 500, n), "up_m": rng.normal(50, 20, n),
                "bank_rad": rng.normal(0, 0.4, n), "heading_rad": rng.uniform(-4, 4, n), "radius_cmd_m": rng.normal(80, 5, n)}
        v = out._values(rows, rng.normal(0, 1, len(edges)))
        want = "#12.30\n" + out._template % tuple(v.tolist())
        got = out._frame_text(12.3, v)
        assert _NUM.sub("#", got) == _NUM.sub("#", want)
        for a, b in zip(_NUM.findall(want), _NUM.findall(got)):
            assert len(a.partition(".")[2]) == len(b.partition(".")[2]) and abs(_units(a) - _units(b)) <= 1, (a, b)

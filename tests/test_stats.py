"""Sweep statistics (experiments.analysis.stats, `dcfsim stats`): numbers against hand-computed truth."""

import csv
import io
import math

import numpy as np
import pytest

from experiments.analysis.stats import (StatsError, describe, group_stats, mean_interval, paired_differences,
                                        stats_csv)
from experiments.apps.cli import main

KEYS = ["wind.speed_mps", "model", "seed"]


def _row(wind, model, seed, conv, status="ok", **more):
    return {"index": 0, "run_id": f"{model}{wind}{seed}", "wind.speed_mps": wind, "model": model, "seed": seed,
            "status": status, "convergence_time_s": conv, **more}


def test_describe_is_the_textbook_statistics_of_the_finite_values():
    s = describe([1.0, 2.0, 3.0, 4.0, 10.0, math.nan])
    assert s["n"] == 5 and s["mean"] == 4.0 and s["median"] == 3.0
    # sample standard deviation: sum of squares (9 + 4 + 1 + 0 + 36) over n - 1 = 4
    assert s["std"] == pytest.approx(math.sqrt(50.0 / 4.0), rel=1e-15)
    assert s["ci_low"] < 4.0 < s["ci_high"]
    one = describe([7.0])
    assert (one["n"], one["mean"], one["median"]) == (1, 7.0, 7.0)
    assert math.isnan(one["std"]) and math.isnan(one["ci_low"]) and math.isnan(one["ci_high"])
    assert describe([])["n"] == 0 and math.isnan(describe([])["mean"])


def test_the_interval_of_the_mean_is_the_normal_one_for_many_values_and_reproducible():
    # 400 draws of a normal: the bootstrap interval of the mean must be mean +- z s / sqrt(n) to a few percent
    x = np.random.default_rng(12).normal(50.0, 4.0, size=400)
    low, high = mean_interval(x, 0.9, seed=3)
    half = 1.6448536269514722 * np.std(x, ddof=1) / math.sqrt(x.size)
    assert (high - low) / 2 == pytest.approx(half, rel=0.05)
    assert (low + high) / 2 == pytest.approx(float(np.mean(x)), abs=0.05 * half)
    assert mean_interval(x, 0.9, seed=3) == (low, high)  # the same seed, the same digits
    assert mean_interval(x, 0.9, seed=4) != (low, high)
    wide = mean_interval(x, 0.99, seed=3)
    assert wide[0] < low and wide[1] > high
    assert mean_interval([2.5, 2.5, 2.5]) == (2.5, 2.5)  # no spread: BCa is undefined, the interval is the value


def test_a_run_that_is_not_ok_is_counted_and_never_averaged():
    rows = [_row(0.0, "kinematic", s, c) for s, c in ((1, 30.0), (2, 31.0), (3, None))]
    rows.append(_row(0.0, "kinematic", 4, 5.0, status="ground strike: aircraft 1 at t=50.00 s"))
    rows.append(_row(0.0, "kinematic", 5, None, status="error: RuntimeError: boom"))
    (rec,) = group_stats(rows, ["wind.speed_mps", "model"], ["convergence_time_s"])
    # five runs, two not ok; of the three ok ones, one never converged (no value, not a zero)
    assert (rec["runs"], rec["not_ok"], rec["n"]) == (5, 2, 2)
    assert rec["mean"] == 30.5 and rec["median"] == 30.5 and rec["std"] == pytest.approx(math.sqrt(0.5))


def test_stats_csv_groups_by_every_swept_key_but_the_seed():
    rows = [_row(w, m, s, 20.0 + w + s + (m == "jsbsim"), time_synchronised_s=100.0 - s)
            for w in (0.0, 5.0) for m in ("kinematic", "jsbsim") for s in (1, 2, 3)]
    table = list(csv.DictReader(io.StringIO(stats_csv(rows, KEYS, ["convergence_time_s", "time_synchronised_s"]))))
    assert list(table[0]) == ["wind.speed_mps", "model", "metric", "runs", "not_ok", "n", "mean", "std", "median",
                              "ci90_low", "ci90_high"]
    assert [(r["wind.speed_mps"], r["model"], r["metric"]) for r in table][:3] == [
        ("0.0", "kinematic", "convergence_time_s"), ("0.0", "kinematic", "time_synchronised_s"),
        ("0.0", "jsbsim", "convergence_time_s")]
    six5 = next(r for r in table if (r["wind.speed_mps"], r["model"], r["metric"]) == ("5.0", "jsbsim", "convergence_time_s"))
    assert float(six5["mean"]) == 20.0 + 5.0 + 2.0 + 1.0 and float(six5["std"]) == 1.0 and six5["n"] == "3"
    assert float(six5["ci90_low"]) < 28.0 < float(six5["ci90_high"])


def _paired_rows():
    """Kinematic and 6-DOF at wind 0 and 5, seeds 1-4, with known same-seed differences; the 6-DOF seed 3
    at 5 m/s stopped early (its pair drops out) and the kinematic seed 4 has no 5 m/s run (unpaired)."""
    base = {1: 30.0, 2: 28.0, 3: 33.0, 4: 29.0}
    shift = {"kinematic": {1: 1.0, 2: 2.0, 3: 0.5}, "jsbsim": {1: -3.0, 2: -0.5, 3: -6.0, 4: -1.0}}
    rows = []
    for model in ("kinematic", "jsbsim"):
        for seed, c in base.items():
            rows.append(_row(0.0, model, seed, c))
            if seed in shift[model]:
                bad = model == "jsbsim" and seed == 3
                rows.append(_row(5.0, model, seed, c + shift[model][seed], status="left area" if bad else "ok"))
    return rows, shift


def test_paired_differences_are_the_same_seed_differences():
    rows, shift = _paired_rows()
    diffs = paired_differences(rows, KEYS, ["model"], "wind.speed_mps", "seed", ["convergence_time_s"])
    kin, six = diffs
    assert (kin.group, kin.level, kin.reference) == ({"model": "kinematic"}, 5.0, 0.0)
    assert kin.pairs == [({"seed": 1}, 1.0), ({"seed": 2}, 2.0), ({"seed": 3}, 0.5)]
    assert kin.unpaired == 1 and kin.dropped == 0
    assert kin.stats["mean"] == pytest.approx(3.5 / 3) and kin.stats["median"] == 1.0
    assert six.pairs == [({"seed": 1}, -3.0), ({"seed": 2}, -0.5), ({"seed": 4}, -1.0)]
    assert six.dropped == 1 and six.unpaired == 0
    expected = np.array([shift["jsbsim"][s] for s in (1, 2, 4)])
    assert six.stats["mean"] == pytest.approx(expected.mean()) and six.stats["std"] == pytest.approx(expected.std(ddof=1))
    assert six.stats["ci_low"] <= expected.mean() <= six.stats["ci_high"]
    # the difference of the means is not the mean of the differences when a pair is missing: pairs only
    assert six.stats["mean"] != pytest.approx(np.mean([r["convergence_time_s"] for r in rows if r["model"] == "jsbsim"
                                                        and r["wind.speed_mps"] == 5.0 and r["status"] == "ok"]) - 30.0)


def test_keys_left_out_of_the_groups_pair_runs_too():
    # grouped by nothing and differenced by model: a pair is the same seed *and* the same wind
    rows, _ = _paired_rows()
    (d,) = paired_differences(rows, KEYS, [], "model", "seed", ["convergence_time_s"])
    assert (d.level, d.reference) == ("jsbsim", "kinematic")
    assert d.pairs == [({"wind.speed_mps": w, "seed": s}, v) for w, s, v in (  # in the table's order
        (0.0, 1, 0.0), (5.0, 1, -4.0), (0.0, 2, 0.0), (5.0, 2, -2.5), (0.0, 3, 0.0), (0.0, 4, 0.0))]
    assert d.dropped == 1 and d.unpaired == 1  # the 6-DOF seed 3 at 5 m/s is not ok; its seed 4 has no partner


def test_pairs_must_be_unambiguous():
    rows = [_row(w, m, 1, 30.0) for w in (0.0, 5.0) for m in ("kinematic", "jsbsim")]
    with pytest.raises(StatsError, match="two runs at wind.speed_mps=0.0 with model=kinematic, seed=1"):
        paired_differences([*rows, _row(0.0, "kinematic", 1, 31.0)], KEYS, [], "wind.speed_mps", "seed",
                           ["convergence_time_s"])
    with pytest.raises(StatsError, match="--paired-by"):
        paired_differences(rows, KEYS, ["model"], "wind.speed_mps", "model", ["convergence_time_s"])
    with pytest.raises(StatsError, match="--diff: wind.speed_mps has one value"):
        paired_differences(rows[:2], KEYS, ["model"], "wind.speed_mps", "seed", ["convergence_time_s"])


def _table(tmp_path, rows):
    cols = ["index", "run_id", *KEYS, "status", "convergence_time_s", "time_synchronised_s", "config_hash"]
    out = tmp_path / "sweep"
    out.mkdir()
    with open(out / "summary.csv", "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(cols)
        for r in rows:
            w.writerow(["" if r.get(c) is None else r.get(c) for c in cols])
    return out


def test_stats_command_prints_the_groups_and_the_paired_differences(tmp_path, capsys):
    rows, _ = _paired_rows()
    out = _table(tmp_path, rows)
    args = ["stats", str(out), "--by", "model", "--paired-by", "seed", "--diff", "wind.speed_mps",
            "--metrics", "convergence_time_s"]
    assert main(args) == 0
    text = capsys.readouterr().out
    assert "model=jsbsim: convergence_time_s, wind.speed_mps 5.0 - 0.0, same seed: mean -1.5" in text
    assert "3 pairs, 1 dropped" in text and "seed=1:-3 seed=2:-0.5 seed=4:-1" in text
    # the groups are shown at each value of --diff: jsbsim at 5 m/s has 4 runs, one not ok; kinematic 3
    line = next(ln for ln in text.splitlines() if ln.startswith("jsbsim") and " 5.0 " in ln)
    assert line.split()[3:6] == ["4", "1", "3"]
    line = next(ln for ln in text.splitlines() if ln.startswith("kinematic") and " 5.0 " in ln)
    assert line.split()[3:7] == ["3", "0", "3", f"{(31 + 30 + 33.5) / 3:.4g}"]
    assert main(args) == 0 and capsys.readouterr().out == text  # seeded: the same intervals every time


@pytest.mark.parametrize("extra, flag", [
    (["--by", "modle"], "--by: 'modle' is not a swept key"),
    (["--diff", "wind"], "--diff: 'wind' is not a swept key"),
    (["--paired-by", "seed"], "--paired-by: pairs the runs of --diff"),
    (["--metrics", "status"], "--metrics: 'status' is not a numeric column"),
    (["--confidence", "1.5"], "--confidence:"),
    (["--diff", "wind.speed_mps", "--by", "model", "--paired-by", "model"], "--paired-by:"),
])
def test_stats_command_rejects_bad_flags_with_one_line(tmp_path, capsys, extra, flag):
    rows, _ = _paired_rows()
    out = _table(tmp_path, rows)
    assert main(["stats", str(out), *extra]) == 2
    captured = capsys.readouterr()
    err = captured.err.strip()
    assert len(err.splitlines()) == 1 and flag in err and "Traceback" not in err
    assert captured.out == ""  # nothing printed before the error


def test_stats_command_needs_a_sweep_folder(tmp_path, capsys):
    assert main(["stats", str(tmp_path)]) == 2
    assert "no summary.csv" in capsys.readouterr().err

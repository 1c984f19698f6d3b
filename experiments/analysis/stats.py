"""Statistics of a sweep's table: per-group summaries (stats.csv) and same-seed paired differences.

Owns the rule for what a statistic counts: only runs whose status is "ok", and of those only the
finite values (a run that never converged has no convergence time, and is not a zero). Every group
says how many runs it had, how many were not ok and how many values each statistic is of, so a
failed run is counted, never folded into a mean.

Intervals are bootstrap confidence intervals of the mean (``scipy.stats.bootstrap``, BCa), each drawn
from its own generator seeded with ``seed``: an interval does not depend on which other groups or
metrics were computed before it, and the same table and seed give the same digits.

Reads rows as ``experiments.apps.sweep.read_summary`` returns them (dicts, None for an empty cell).
"""

from __future__ import annotations

import csv
import io
import math
import warnings
from dataclasses import dataclass

import numpy as np
import pandas as pd
import scipy.stats

CONFIDENCE = 0.90
N_RESAMPLES = 9999
SEED = 0
# summary.csv columns that are not metrics of a run's flight: counted or used as keys, never averaged
NOT_METRICS = ("index", "run_id", "config_hash", "status", "left_area", "model", "seed")
STAT_COLUMNS = ("n", "mean", "std", "median", "ci_low", "ci_high")


class StatsError(ValueError):
    """A request the table cannot answer; str() is the one line shown to the user."""


def _number(v) -> float:
    return float(v) if isinstance(v, (int, float)) and not isinstance(v, bool) else math.nan


def mean_interval(values, confidence: float = CONFIDENCE, seed: int = SEED) -> tuple[float, float]:
    """The bootstrap (BCa) confidence interval of the mean of `values` (finite numbers); NaN under two
    values. Values all equal: the interval is that value (BCa is undefined without spread)."""
    x = np.asarray(values, dtype=float)
    if x.size < 2:
        return math.nan, math.nan
    if np.ptp(x) == 0.0:
        return float(x[0]), float(x[0])
    with warnings.catch_warnings():
        # a handful of values: BCa may warn that its acceleration is poorly estimated; the interval stands
        warnings.simplefilter("ignore")
        res = scipy.stats.bootstrap((x,), np.mean, confidence_level=confidence, n_resamples=N_RESAMPLES,
                                    method="BCa", rng=np.random.default_rng(seed))
    return float(res.confidence_interval.low), float(res.confidence_interval.high)


def describe(values, confidence: float = CONFIDENCE, seed: int = SEED) -> dict:
    """n, mean, std (ddof 1), median and the interval of the mean of the finite ones among `values`."""
    x = np.asarray([v for v in values if math.isfinite(v)], dtype=float)
    low, high = mean_interval(x, confidence, seed)
    return {"n": int(x.size), "mean": float(np.mean(x)) if x.size else math.nan,
            "std": float(np.std(x, ddof=1)) if x.size > 1 else math.nan,
            "median": float(np.median(x)) if x.size else math.nan, "ci_low": low, "ci_high": high}


def numeric_metrics(rows: list[dict], keys: list[str]) -> list[str]:
    """The table's metric columns that hold numbers (at least one run has one), in the table's order."""
    cols = list(rows[0]) if rows else []
    return [c for c in cols if c not in keys and c not in NOT_METRICS
            and any(isinstance(r.get(c), (int, float)) and not isinstance(r.get(c), bool) for r in rows)]


def _frame(rows: list[dict], keys: list[str], metrics: list[str]) -> pd.DataFrame:
    df = pd.DataFrame({k: [r.get(k) for r in rows] for k in keys})
    df["_ok"] = [r.get("status") == "ok" for r in rows]
    for m in metrics:
        # a run that is not ok measures nothing: NaN, whatever its truncated log gave
        df[m] = [_number(r.get(m)) if r.get("status") == "ok" else math.nan for r in rows]
    return df


def _groups(df: pd.DataFrame, by: list[str]):
    if not by:
        yield (), df
        return
    # in the table's order of first appearance (the sweep's order), None a value like any other
    for g, part in df.groupby(by, sort=False, dropna=False):
        yield tuple(_py(v) for v in (g if isinstance(g, tuple) else (g,))), part


def _py(v):
    """A key's value as the table has it (numpy's scalars print as np.float64(5.0))."""
    return v.item() if isinstance(v, np.generic) else v


def group_stats(rows: list[dict], by: list[str], metrics: list[str] | None = None, confidence: float = CONFIDENCE,
                seed: int = SEED) -> list[dict]:
    """One record per group of `by` and metric: the group's values, ``metric``, ``runs`` (all runs of the
    group), ``not_ok`` (runs whose status is not ok: left out of every statistic), then STAT_COLUMNS."""
    metrics = numeric_metrics(rows, by) if metrics is None else metrics
    df = _frame(rows, by, metrics)
    out = []
    for values, part in _groups(df, by):
        head = dict(zip(by, values))
        for m in metrics:
            out.append({**head, "metric": m, "runs": len(part), "not_ok": int((~part["_ok"]).sum()),
                        **describe(part[m].to_numpy(), confidence, seed)})
    return out


@dataclass
class PairedDifference:
    group: dict  # the values of the --by keys (without the diff key)
    metric: str
    level: object  # the diff key's value whose runs are subtracted from...
    reference: object  # ...those at this value (the first in the table)
    # (the pair's keys, difference level - reference), in the table's order; the keys are paired_by and any
    # other swept key outside --by that varies in the table
    pairs: list[tuple[dict, float]]
    dropped: int  # pairs in which a run is not ok or has no value of the metric
    unpaired: int  # runs at level or reference with no partner
    stats: dict  # describe() of the differences


def paired_differences(rows: list[dict], keys: list[str], by: list[str], diff: str, paired_by: str,
                       metrics: list[str], confidence: float = CONFIDENCE, seed: int = SEED) -> list[PairedDifference]:
    """Same-`paired_by` differences of each metric between each value of `diff` and its first value, within
    each group of `by` (without `diff`). A pair is two runs that agree on every swept key but `diff` and
    the grouping keys: `paired_by` and any other key left out of `by` (which must not leave two runs of a
    value of `diff` with the same partner key)."""
    group_keys = [k for k in by if k != diff]
    match = [k for k in keys if k not in group_keys and k != diff]
    if paired_by not in match:
        raise StatsError(f"--paired-by: {paired_by!r} is not a swept key outside --by and --diff"
                         f" (swept: {', '.join(keys)})")
    df = _frame(rows, list(dict.fromkeys([*group_keys, diff, *match])), metrics)
    levels = list(dict.fromkeys(_py(v) for v in df[diff]))
    if len(levels) < 2:
        raise StatsError(f"--diff: {diff} has one value in the table ({levels[0]!r}): nothing to difference")
    reference, out = levels[0], []
    shown = [i for i, k in enumerate(match) if k == paired_by or df[k].nunique(dropna=False) > 1]
    for values, part in _groups(df, group_keys):
        group = dict(zip(group_keys, values))
        at: dict = {}  # diff value -> {partner key: the run's row}
        for rec in part.to_dict("records"):
            ident = tuple(_py(rec[k]) for k in match)
            runs = at.setdefault(_py(rec[diff]), {})
            if ident in runs:
                shown = ", ".join(f"{k}={v}" for k, v in zip(match, ident))
                where = ", ".join(f"{k}={v}" for k, v in group.items())
                raise StatsError(f"--paired-by: two runs at {diff}={rec[diff]} with {shown}"
                                 f"{' (' + where + ')' if where else ''}: add the key that tells them apart to --by")
            runs[ident] = rec
        ref = at.get(reference, {})
        for level in levels[1:]:
            lev = at.get(level, {})
            common = [i for i in lev if i in ref]
            unpaired = len(lev) + len(ref) - 2 * len(common)
            for m in metrics:
                d = [({match[k]: i[k] for k in shown}, lev[i][m] - ref[i][m]) for i in common]
                kept = [(p, float(v)) for p, v in d if math.isfinite(v)]
                out.append(PairedDifference(group, m, level, reference, kept, len(d) - len(kept), unpaired,
                                            describe([v for _, v in kept], confidence, seed)))
    return out


# --- text ------------------------------------------------------------------------------------------

def _cell(v) -> str:
    if v is None:
        return ""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return "" if math.isnan(v) else repr(v)  # empty for "no value", as summary.csv; every digit otherwise
    return str(v)


def stats_csv(rows: list[dict], keys: list[str], metrics: list[str] | None = None, confidence: float = CONFIDENCE,
              seed: int = SEED) -> str:
    """stats.csv: group_stats of `metrics` (default: the numeric columns) by every swept key but the seed,
    one line per group and metric; the interval columns are named by their confidence (ci90_low, ci90_high)."""
    by = [k for k in keys if k != "seed"]
    records = group_stats(rows, by, metrics, confidence, seed)
    pct = f"{100 * confidence:g}"
    head = [*by, "metric", "runs", "not_ok", "n", "mean", "std", "median", f"ci{pct}_low", f"ci{pct}_high"]
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(head)
    for r in records:
        w.writerow([_cell(r[k]) for k in (*by, "metric", "runs", "not_ok", *STAT_COLUMNS)])
    return buf.getvalue()


def _g(v) -> str:
    return "-" if v is None or (isinstance(v, float) and math.isnan(v)) else f"{v:.4g}"


def _columns(head: list[str], body: list[list[str]]) -> str:
    widths = [max(len(x) for x in col) for col in zip(head, *body)]
    return "\n".join("  ".join(x.ljust(w) for x, w in zip(line, widths)).rstrip() for line in [head, *body]) + "\n"


def stats_text(records: list[dict], by: list[str], confidence: float = CONFIDENCE) -> str:
    pct = f"{100 * confidence:g}"
    head = [*by, "metric", "runs", "not ok", "n", "mean", "std", "median", f"{pct} % CI of the mean"]
    body = [[_cell(r[k]) for k in by] + [r["metric"], str(r["runs"]), str(r["not_ok"]), str(r["n"]), _g(r["mean"]),
            _g(r["std"]), _g(r["median"]), f"[{_g(r['ci_low'])}, {_g(r['ci_high'])}]"] for r in records]
    return _columns(head, body)


def differences_text(diffs: list[PairedDifference], diff: str, paired_by: str, confidence: float = CONFIDENCE) -> str:
    pct = f"{100 * confidence:g}"
    lines = []
    for d in diffs:
        where = ", ".join(f"{k}={v}" for k, v in d.group.items())
        s = d.stats
        lines.append(f"{where + ': ' if where else ''}{d.metric}, {diff} {d.level} - {d.reference}, same {paired_by}:"
                     f" mean {_g(s['mean'])} [{pct} % CI {_g(s['ci_low'])}, {_g(s['ci_high'])}],"
                     f" median {_g(s['median'])}, std {_g(s['std'])}, {s['n']} pairs"
                     + (f", {d.dropped} dropped (a run not ok, or no value)" if d.dropped else "")
                     + (f", {d.unpaired} runs without a partner" if d.unpaired else ""))
        if d.pairs:
            lines.append("    " + " ".join(",".join(f"{k}={x}" for k, x in p.items()) + f":{_g(v)}" for p, v in d.pairs))
    return "\n".join(lines) + "\n"

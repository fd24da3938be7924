"""Two-sample comparisons for the paper's Scenario 2 claims (seeds as independent samples)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import stats


@dataclass(frozen=True)
class Comparison:
    """b against a: means, difference b - a, Welch's two-sided t-test and Cohen's d (pooled std).

    Samples are one value per seed; NaN values (a run without a completed glance) are dropped.
    """

    mean_a: float
    mean_b: float
    difference: float
    t: float
    p: float
    cohen_d: float
    n_a: int
    n_b: int


def compare(a, b) -> Comparison:
    """Welch's t-test (two-sided) of sample b against sample a, with Cohen's d = (b̄ - ā) / s_pooled."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    a, b = a[np.isfinite(a)], b[np.isfinite(b)]
    diff = float(np.mean(b) - np.mean(a)) if a.size and b.size else math.nan
    if a.size < 2 or b.size < 2:
        return Comparison(float(np.mean(a)) if a.size else math.nan, float(np.mean(b)) if b.size else math.nan, diff,
                          math.nan, math.nan, math.nan, a.size, b.size)
    pooled = math.sqrt(((a.size - 1) * np.var(a, ddof=1) + (b.size - 1) * np.var(b, ddof=1)) / (a.size + b.size - 2))
    if pooled == 0.0:
        t, p, d = (math.nan, math.nan, math.nan) if diff == 0.0 else (math.copysign(math.inf, diff), 0.0,
                                                                       math.copysign(math.inf, diff))
    else:
        res = stats.ttest_ind(b, a, equal_var=False)
        t, p, d = float(res.statistic), float(res.pvalue), diff / pooled
    return Comparison(float(np.mean(a)), float(np.mean(b)), diff, t, p, d, a.size, b.size)


@dataclass(frozen=True)
class PairedComparison:
    """b against a measured in the same runs (a stretch of the road against the rest, per seed):
    means, the mean of the differences b - a, the paired two-sided t-test, Cohen's d_z (mean
    difference over the differences' std) and in how many pairs b - a is positive / negative.

    Pairs with a NaN on either side (a stretch without a completed glance) are dropped.
    """

    mean_a: float
    mean_b: float
    difference: float
    t: float
    p: float
    cohen_dz: float
    n: int
    above: int
    below: int


def compare_paired(a, b) -> PairedComparison:
    """The paired t-test (two-sided) of b against a, pair k being (a[k], b[k])."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    keep = np.isfinite(a) & np.isfinite(b)
    a, b = a[keep], b[keep]
    d = b - a
    mean_a, mean_b = (float(np.mean(v)) if v.size else math.nan for v in (a, b))
    diff = float(np.mean(d)) if d.size else math.nan
    above, below = int(np.sum(d > 0)), int(np.sum(d < 0))
    if d.size < 2:
        return PairedComparison(mean_a, mean_b, diff, math.nan, math.nan, math.nan, d.size, above, below)
    sd = float(np.std(d, ddof=1))
    if sd == 0.0:
        t, p, dz = (math.nan, math.nan, math.nan) if diff == 0.0 else (math.copysign(math.inf, diff), 0.0,
                                                                       math.copysign(math.inf, diff))
    else:
        res = stats.ttest_rel(b, a)
        t, p, dz = float(res.statistic), float(res.pvalue), diff / sd
    return PairedComparison(mean_a, mean_b, diff, t, p, dz, d.size, above, below)


def mean_ci(values, level: float = 0.95) -> tuple[float, float, int]:
    """(mean, half-width of its ``level`` confidence interval, n) of one sample, seeds as
    independent draws: Student's t with n - 1 degrees of freedom, half-width t_q · s / √n.

    NaN values are dropped; the half-width is NaN below two values and 0 when they are all equal.
    """
    v = np.asarray(values, dtype=float)
    v = v[np.isfinite(v)]
    if not v.size:
        return math.nan, math.nan, 0
    if v.size < 2:
        return float(v[0]), math.nan, 1
    q = float(stats.t.ppf(0.5 + level / 2.0, v.size - 1))
    return float(np.mean(v)), q * float(np.std(v, ddof=1)) / math.sqrt(v.size), int(v.size)

"""Two-sample comparisons of the Scenario 2 claims (aif_traffic.stats, reproduce's comparison table)."""

import math

import numpy as np
import pytest

from aif_traffic.reproduce import comparison_table
from aif_traffic.stats import compare


def test_welch_test_and_effect_size():
    rng = np.random.default_rng(0)
    a, b = rng.normal(0.0, 1.0, 10), rng.normal(2.0, 1.0, 10)
    c = compare(a, b)
    assert c.p < 0.01 and c.cohen_d > 1.0 and c.difference > 0
    same = compare(a, rng.normal(0.0, 1.0, 10))
    assert same.p > 0.05
    assert math.isnan(compare([1.0], [2.0, 3.0]).p)  # one sample of one: no test
    assert compare([1.0, np.nan, 1.2], [2.0, 2.2]).n_a == 2  # NaN runs (no glance) are dropped


def test_comparison_table_says_which_claims_hold():
    def runs(values, **fixed):
        return [(s, "", {"sdlp": v, "mean_speed": 10.0 - v, "median_onroad_glance": 0.4, "mean_onroad_glance": 0.4,
                         "mean_offroad_glance": 1.0, **fixed}) for s, v in enumerate(values)]
    base = np.linspace(0.1, 0.2, 10)
    table = {"baseline": runs(base), "vts": runs(base + 0.5), "narrow": runs(base + 0.5)}
    _, rows, _ = comparison_table(table)
    holds = {r[0]: r[-1] for r in rows}
    assert holds["2a: VTS raises SDLP"] == "yes" and holds["2a: VTS lowers speed"] == "yes"
    assert holds["2b: narrow lane lowers speed"] == "no"


def test_paired_test_counts_the_pairs_in_each_direction():
    from aif_traffic.stats import compare_paired

    a = np.array([1.0, 2.0, 3.0, 4.0, 5.0])
    c = compare_paired(a, a - np.array([0.3, 0.2, 0.4, 0.1, 0.3]))
    assert c.difference == pytest.approx(-0.26) and c.p < 0.01 and c.cohen_dz < -1.0
    assert (c.above, c.below, c.n) == (0, 5, 5)
    mixed = compare_paired(a, a + np.array([0.3, -0.2, 0.1, -0.4, np.nan]))  # a NaN pair is dropped
    assert mixed.n == 4 and (mixed.above, mixed.below) == (2, 2) and mixed.p > 0.5
    assert math.isnan(compare_paired([1.0], [2.0]).p)

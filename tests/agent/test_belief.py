import logging

import numpy as np

from hypothesis import given, settings
from hypothesis import strategies as st

from aif_traffic.agent import ParticleBelief, systematic_indices
from aif_traffic.agent.belief import distinct_rows


def test_systematic_resampling_keeps_proportions():
    rng = np.random.default_rng(0)
    w = np.array([0.2, 0.8])
    for n in (5, 16, 32, 128):
        idx = systematic_indices(w, n, rng)
        share = np.mean(idx == 0)
        assert abs(share - 0.2) <= 1.0 / n + 1e-12


def test_draw_keeps_a_twenty_percent_context_for_shuffled_particles():
    rng = np.random.default_rng(1)
    n = 1000
    context = rng.permutation((np.arange(n) < 200).astype(float))
    belief = ParticleBelief.uniform(context[:, None])
    for _ in range(20):
        particles, weights = belief.draw(16, rng)
        assert abs(weights @ particles[:, 0] - 0.2) <= 1 / 16 + 1e-12
        merged, mw = belief.draw(16, rng, merge=True)
        assert merged.shape[0] == 2 and abs(mw @ merged[:, 0] - 0.2) <= 1 / 16 + 1e-12


def test_reweight_and_resample_when_degenerate():
    rng = np.random.default_rng(2)
    particles = np.arange(10, dtype=float)[:, None]
    belief = ParticleBelief.uniform(particles)
    ll = np.where(particles[:, 0] < 3, 0.0, -np.inf)
    updated = belief.reweight(ll)
    assert np.isclose(updated.weights.sum(), 1.0)
    assert np.isclose(updated.n_eff, 3.0)
    resampled = updated.resample_if_degenerate(rng)  # 3 <= 10 / 2
    assert set(resampled.particles[:, 0]) <= {0.0, 1.0, 2.0}
    assert np.allclose(resampled.weights, 0.1)
    # not degenerate: left as it is
    mild = belief.reweight(np.log(np.linspace(0.9, 1.0, 10)))
    assert mild.resample_if_degenerate(rng) is mild


def test_zero_likelihood_recovers_without_nan(caplog):
    belief = ParticleBelief.uniform(np.zeros((50, 1)))
    with caplog.at_level(logging.WARNING):
        out = belief.reweight(np.full(50, -np.inf), recover=lambda p: p + 1.0)
    assert "zero likelihood" in caplog.text
    assert np.all(np.isfinite(out.weights)) and np.isclose(out.weights.sum(), 1.0)
    assert np.all(out.particles == 1.0)


def test_summaries():
    p = np.array([[0.0, 1.0], [2.0, 0.0], [4.0, 1.0]])
    belief = ParticleBelief(p, np.log(np.array([0.25, 0.5, 0.25])))
    assert np.allclose(belief.mean(), [2.0, 0.5])
    assert np.allclose(belief.std(), [np.sqrt(2.0), 0.5])
    assert np.isclose(belief.probability(1, 1.0), 0.5)


@settings(max_examples=60, deadline=None)
@given(st.integers(1, 40), st.integers(1, 6), st.integers(0, 2**32 - 1))
def test_distinct_rows_is_np_unique(n, d, seed):
    rng = np.random.default_rng(seed)
    particles = rng.integers(0, 3, size=(n, d)).astype(float)  # few values: many repeated rows
    particles[:, rng.random(d) < 0.5] = 1.5  # and constant columns
    values, inverse = distinct_rows(particles)
    ref_values, ref_inverse = np.unique(particles, axis=0, return_inverse=True)
    np.testing.assert_array_equal(values, ref_values)
    np.testing.assert_array_equal(inverse, ref_inverse.ravel())
    np.testing.assert_array_equal(values[inverse], particles)

import numpy as np
import pytest

from aif_traffic.agent import EpistemicConfig, epistemic_value, exact_entropy, expected_free_energy, kde_entropy, pragmatic_value

NULL = -1000.0


def two_point(p_present: float, n: int = 128):
    """n particles predicting a site observation: present at (39, -2), absent at the null."""
    k = int(round(p_present * n))
    obs = np.full((1, n, 1, 2), NULL)
    obs[0, :k, 0] = [39.0, -2.0]
    return obs, np.full(n, 1.0 / n)


def binary_entropy(p):
    return -(p * np.log(p) + (1 - p) * np.log(1 - p))


def test_exact_entropy_of_a_twenty_percent_site_is_h_of_p():
    obs, w = two_point(0.2, 100)
    assert np.isclose(exact_entropy(obs, w)[0, 0], binary_entropy(0.2))
    occluded = np.full((1, 100, 1, 2), NULL)
    assert exact_entropy(occluded, w)[0, 0] == pytest.approx(0.0)


def brute_force_kde(x, w, n):
    """Independent, loop-based resubstitution KDE entropy with Scott bandwidth, constant dims dropped."""
    mu = w @ x
    sigma = np.sqrt(w @ (x - mu) ** 2)
    keep = sigma > 1e-9 * np.maximum(1, abs(mu))
    x, sigma = x[:, keep], sigma[keep]
    d = x.shape[1]
    if d == 0:
        return 0.0
    h = sigma * n ** (-1 / (d + 4))
    total = 0.0
    for i in range(len(x)):
        dens = 0.0
        for j in range(len(x)):
            dens += w[j] * np.prod(np.exp(-0.5 * ((x[i] - x[j]) / h) ** 2) / (h * np.sqrt(2 * np.pi)))
        total -= w[i] * np.log(dens)
    return total


def test_kde_matches_a_brute_force_estimate():
    rng = np.random.default_rng(0)
    x = rng.normal(size=(40, 3)) * [1.0, 0.1, 0.0] + [0.0, 5.0, 7.0]  # third dimension constant
    w = np.full(40, 1 / 40)
    got = kde_entropy(x[None, :, None, :], w)[0, 0]
    assert np.isclose(got, brute_force_kde(x, w, 40), rtol=1e-10)


def test_kde_over_distinct_values_equals_the_pairwise_kde():
    obs, w = two_point(0.2, 128)
    pairwise = kde_entropy(obs, w)[0, 0]
    merged = kde_entropy(obs[:, [0, -1]], np.array([26, 102]) / 128, n_samples=128)[0, 0]
    assert np.isclose(pairwise, merged, rtol=1e-12)


def test_kde_has_a_built_in_scale_set_by_the_null_placeholder():
    """Well-separated clusters: KDE = H(p) + Σ_d log(h_d √(2π)) with h_d ∝ |site - null|."""
    obs, w = two_point(0.2, 128)
    p = 26 / 128
    kde = kde_entropy(obs, w)[0, 0]
    sigma = np.sqrt(p * (1 - p)) * np.abs(np.array([39.0, -2.0]) - NULL)
    h = sigma * 128 ** (-1 / 6)
    assert np.isclose(kde, binary_entropy(p) + np.sum(np.log(h * np.sqrt(2 * np.pi))), rtol=1e-6)
    assert kde > 20 * exact_entropy(obs, w)[0, 0]
    # the point mass (every particle sees the null) carries nothing
    assert kde_entropy(np.full((1, 128, 1, 2), NULL), w)[0, 0] == 0.0


def test_epistemic_value_subtracts_expected_ambiguity_and_efe_sums_the_horizon():
    obs, w = two_point(0.5, 4)
    cfg = EpistemicConfig("exact")
    amb = np.full((1, 4, 1), 0.25)
    assert np.isclose(epistemic_value(obs, w, cfg, ambiguity=amb)[0, 0], np.log(2) - 0.25)
    prag = pragmatic_value(np.arange(4.0).reshape(1, 4, 1) * np.ones((1, 1, 3)), w)
    assert prag.shape == (1, 3) and np.allclose(prag, 1.5)
    g = expected_free_energy(prag, np.ones((1, 3)), epistemic_weight=2.0)
    assert np.isclose(g[0], -(3 * 1.5 + 3 * 2.0))
    with pytest.raises(ValueError, match="estimator"):
        epistemic_value(obs, w, EpistemicConfig("bogus"))


def test_distinct_values_give_the_same_entropies_as_all_particles():
    """Sorting into distinct observations (many particles) agrees with the pairwise estimates."""
    from aif_traffic.agent.efe import distinct_observations

    rng = np.random.default_rng(3)
    n = 64
    obs = np.full((3, n, 4, 2), NULL)
    seen = rng.random((3, 1, 4, 1)) < 0.5
    present = (np.arange(n) < 13)[None, :, None, None]
    obs = np.where(seen & present, [39.0, -2.0], obs)
    obs[2, :, 3] = rng.normal(size=(n, 2))  # one continuous group: every value distinct
    w = np.full(n, 1 / n)
    values, wts = distinct_observations(obs, w)
    assert values.shape[2] == n and np.allclose(wts.sum(axis=-1), 1.0)
    p = 13 / n
    for m in range(2):
        for h in range(3):
            expect = binary_entropy(p) if seen[m, 0, h, 0] else 0.0
            assert np.isclose(exact_entropy(obs, w)[m, h], expect)
    # the KDE over distinct values equals the brute force over all particles
    for m, h in ((0, 0), (2, 3)):
        assert np.isclose(kde_entropy(obs, w)[m, h], brute_force_kde(obs[m, :, h], w, n), rtol=1e-9)


@pytest.mark.parametrize("particles", [1, 2, 5, 8, 30])
@pytest.mark.parametrize("floor", [0.0, 1e-3])
def test_compiled_kde_equals_the_numpy_estimate(particles, floor):
    """Both KDE paths (few particles and distinct values) agree with the numpy version."""
    rng = np.random.default_rng(particles)
    obs = rng.integers(0, 3, size=(6, particles, 7, 4)).astype(float)
    obs[..., 1] = np.where(obs[..., 1] > 1, NULL, obs[..., 1] + rng.normal(0.0, 1.0, obs[..., 1].shape))
    obs[:, :, 3:5] = obs[:, :, 2:3]  # repeated groups along the horizon (the kernel reuses them)
    w = rng.random(particles)
    w /= w.sum()
    ref = kde_entropy(obs, w, n_samples=128, bandwidth_floor=floor)
    got = kde_entropy(obs, w, n_samples=128, bandwidth_floor=floor, compiled=True)
    np.testing.assert_allclose(got, ref, rtol=1e-12, atol=1e-12)

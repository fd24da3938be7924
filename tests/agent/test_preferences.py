import numpy as np
from scipy import integrate, stats

from aif_traffic.agent import Absolute, Bernoulli, Gaussian, Triangular


def test_gaussian_is_the_normal_log_density():
    o = np.linspace(5, 15, 11)
    assert np.allclose(Gaussian(10.0, 1.0).log_prob(o), stats.norm(10.0, 1.0).logpdf(o))


def test_triangular_is_a_density_bounded_at_the_lane_edges():
    tri = Triangular(-1.5, 1.5, 0.0)
    total, _ = integrate.quad(lambda y: np.exp(tri.log_prob(y)), -1.5, 1.5, points=[0.0])
    assert np.isclose(total, 1.0, atol=1e-6)
    assert tri.log_prob(0.0) > tri.log_prob(0.5) > tri.log_prob(1.4)
    assert tri.log_prob(2.0) == tri.outside  # outside the lane: floored, finite
    # a narrower lane is more peaked at its centre (the -log half-width normalisation)
    assert Triangular(-1.25, 1.25).log_prob(0.0) > tri.log_prob(0.0)


def test_absolute_penalises_only_the_event():
    pref = Absolute(-1000.0)
    assert pref.log_prob(np.array([False, True])).tolist() == [0.0, -1000.0]


def test_bernoulli_normalises_and_handles_log_zero():
    pref = Bernoulli(-7.0)
    assert np.isclose(np.exp(pref.log_prob(1)) + np.exp(pref.log_prob(0)), 1.0)
    certain = Bernoulli(0.0, impossible=-1000.0)
    assert certain.log_prob(1) == 0.0 and certain.log_prob(0) == -1000.0

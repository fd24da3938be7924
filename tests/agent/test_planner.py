import numpy as np
import pytest

from aif_traffic.agent import ActionSpace, CEMConfig, CEMPlanner
from aif_traffic.agent.planner import coloured_noise

SPACE = ActionSpace(names=("a", "b", "gaze"), low=(-3.0, 0.0, 0.0), high=(3.0, 0.0, 1.0), init_std=(2.0, 2.0, 0.0),
                    categories=(0, 0, 2))


def test_cem_finds_the_minimum_and_the_best_category():
    target = np.linspace(-1.0, 1.0, 10)

    def cost(plans):
        return ((plans[..., 0] - target) ** 2).sum(axis=1) + (plans[..., 2] != (np.arange(10) % 2)).sum(axis=1)

    planner = CEMPlanner(SPACE, CEMConfig(horizon=10, plans=256, elites=0.1, iterations=8))
    result = planner.plan(cost, np.random.default_rng(0))
    assert np.allclose(result.mean[:, 0], target, atol=0.15)
    assert np.all(result.mean[:, 1] == 0.0)  # a fixed dimension stays fixed
    assert result.mean[:, 2].tolist() == (np.arange(10) % 2).tolist()
    assert np.isclose(result.action[0], target[0], atol=0.15)


def test_cem_respects_bounds_and_warm_starts_shifted():
    planner = CEMPlanner(SPACE, CEMConfig(horizon=5, plans=64, iterations=4))
    seen = []

    def cost(plans):
        seen.append(plans)
        return -plans[..., 0].sum(axis=1)  # wants the largest acceleration

    result = planner.plan(cost, np.random.default_rng(1))
    plans = np.concatenate(seen)
    assert plans[..., 0].max() <= 3.0 and plans[..., 0].min() >= -3.0
    assert result.action[0] > 2.0 and np.all(result.mean[:, 0] > 2.0)
    # the next decision starts from the previous mean shifted by one step
    assert np.allclose(planner._mean[:-1, 0], result.mean[1:, 0])


@pytest.mark.parametrize("n", [1, 2, 7, 20])
def test_coloured_noise_has_unit_variance_and_the_asked_for_smoothness(n):
    rng = np.random.default_rng(0)
    white, smooth = coloured_noise(0.0, (20000, n), rng), coloured_noise(2.0, (20000, n), rng)
    for x in (white, smooth):
        np.testing.assert_allclose(x.std(axis=0), 1.0, atol=0.03)
    if n >= 7:
        lag1 = lambda x: np.mean([np.corrcoef(x[:, t], x[:, t + 1])[0, 1] for t in range(n - 1)])  # noqa: E731
        assert abs(lag1(white)) < 0.05 and lag1(smooth) > (0.7 if n >= 20 else 0.4)


def test_cem_with_coloured_noise_still_finds_the_minimum():
    target = np.linspace(-1.0, 1.0, 10)

    def cost(plans):
        return np.sum((plans[..., 0] - target) ** 2, axis=1)

    planner = CEMPlanner(SPACE, CEMConfig(horizon=10, plans=64, iterations=8, noise_beta=2.0))
    result = planner.plan(cost, np.random.default_rng(0))
    assert cost(result.mean[None])[0] < 0.1 * cost(np.zeros((1, 10, 3)))[0]
    assert np.all(result.mean[:, 1] == 0.0)  # a fixed dimension stays fixed

import numpy as np
import pytest

from aif_traffic.models import OcclusionModel, make_agent
from aif_traffic.records import Observation
from aif_traffic.scenario import load_scenario


def observation(x=0.0, y=0.0, v=10.0, observed=False, present=False, position=(np.nan, np.nan)):
    return Observation(t=0.0, x=x, y=y, heading=0.0, speed=v, vx=v, vy=0.0, ax=0.0, ay=0.0,
                       ped_observed=np.array([observed]), ped_present=np.array([present]),
                       ped_position=np.array([position], dtype=float))


@pytest.fixture
def model(scenarios_dir):
    return OcclusionModel(load_scenario(scenarios_dir / "occlusion_1c.toml"))


def test_prior_is_stratified(model):
    p = model.initial_particles(1000, np.random.default_rng(0))
    assert p[:, 6].sum() == 200


def test_belief_update_on_an_observed_site(model):
    p = model.initial_particles(100, np.random.default_rng(0))
    ll = model.log_likelihood(p, observation(observed=True, present=False))
    assert np.all(np.isinf(ll[p[:, 6] == 1])) and np.all(ll[p[:, 6] == 0] == 0)
    assert np.all(model.log_likelihood(p, observation(observed=False)) == 0)
    rec = model.recover(p, observation(observed=True, present=True, position=(39.0, -1.0)))
    assert np.all(rec[:, 6] == 1) and np.all(rec[:, 8] == -1.0)


def test_conflict_is_one_event_per_rollout(model):
    particles = model.initial_particles(10, np.random.default_rng(0))
    present = particles[particles[:, 6] == 1][:1]
    absent = particles[particles[:, 6] == 0][:1]
    plans = np.zeros((1, 20, 2))  # 10 m/s straight through the pedestrian's x (39 m) at t = 3.8-4 s
    lp_present = model.rollout(present, plans, None).log_preference
    lp_absent = model.rollout(absent, plans, None).log_preference
    diff = lp_absent - lp_present
    assert np.isclose(diff.sum(), 10000.0)  # counted once, however long the ego stays in the zone
    assert np.count_nonzero(diff) == 1


def test_observations_are_null_until_line_of_sight(model):
    particles = model.initial_particles(10, np.random.default_rng(0))
    present = particles[particles[:, 6] == 1][:1]
    obs = model.rollout(present, np.zeros((1, 20, 2)), None).observations[0, 0]  # (H, 4)
    t_seen = np.argmax(obs[:, 0] > 0.5)
    assert 12 <= t_seen <= 14  # line of sight at x = 27 m: after 2.6-2.8 s at 10 m/s
    assert np.all(obs[:t_seen, 1:3] == -1000.0) and np.allclose(obs[t_seen, 1:3], [39.0, -2.0])


def test_lane_exit_is_penalised(model):
    particles = model.initial_particles(10, np.random.default_rng(0))[:1]
    plans = np.zeros((2, 20, 2))
    plans[1, :, 1] = 2.0  # drift left out of the lane
    lp = model.rollout(particles, plans, None).log_preference.sum(axis=(1, 2))
    assert lp[1] < lp[0] - 1000.0


def planned_path(plan, v0=10.0, dt=0.2):
    """Integrate a planned (H, 2) acceleration sequence: lateral positions and forward speeds."""
    vy = np.cumsum(plan[:, 1]) * dt
    return np.cumsum(vy) * dt, v0 + np.cumsum(plan[:, 0]) * dt


@pytest.mark.parametrize("seed", range(3))
def test_selected_policy_slows_and_looks_only_with_uncertainty(scenarios_dir, seed):
    """The agent alone (no simulator): with a 20 % prior the selected policy slows down and moves
    left to see behind the bus; with a 0 % prior it keeps speed and lane."""
    for prior in (0.2, 0.0):
        s = load_scenario(scenarios_dir / "occlusion_1c.toml", [f"belief.p_pedestrian={prior}"])
        agent = make_agent(s, seed=seed)
        agent.reset(observation())
        action, diag = agent.act(observation())
        y, v = planned_path(diag.plan)
        if prior > 0:
            assert y.max() > 0.4 and v.min() < 9.0
            assert diag.epistemic > 0
        else:
            assert np.abs(y).max() < 0.25 and v.min() > 9.5
            assert diag.epistemic == pytest.approx(0.0)
        assert np.isclose(diag.efe, -(diag.pragmatic + diag.epistemic))
        assert diag.belief["p_pedestrian"] == pytest.approx(prior)


@pytest.mark.parametrize("layout", ["occlusion_1c.toml", "layouts/junction_corner.toml", "layouts/two_parked_cars.toml",
                                    "layouts/truck_and_van.toml", "layouts/bus_left.toml"])
def test_compiled_rollout_equals_the_numpy_reference(scenarios_dir, layout):
    """The numba kernel and the whole-array numpy code give the same rollouts, bit for bit, for
    scattered particles (ego states, contexts, pedestrians moved) and random plans."""
    compiled = OcclusionModel(load_scenario(scenarios_dir / layout))
    reference = OcclusionModel(load_scenario(scenarios_dir / layout, ["planner.compiled=false"]))
    assert compiled.compiled and not reference.compiled
    rng = np.random.default_rng(3)
    p = compiled.initial_particles(40, rng)
    p[:, 0] += rng.normal(0.0, 8.0, 40)
    p[:, 1] = np.abs(p[:, 1] + rng.normal(0.0, 4.0, 40))
    p[:, 3] += rng.normal(0.0, 1.0, 40)
    p[:, 4] = rng.normal(0.0, 0.5, 40)
    p[:8, 7::3] += rng.normal(0.0, 3.0, (8, compiled.n_sites))  # pedestrians seen off their sites
    p[:8, 8::3] += rng.normal(0.0, 3.0, (8, compiled.n_sites))
    plans = np.stack([rng.normal(0.0, 3.0, (32, 20)), rng.normal(0.0, 1.0, (32, 20))], axis=-1)
    a, b = compiled.rollout(p, plans, None), reference.rollout(p, plans, None)
    np.testing.assert_array_equal(a.log_preference, b.log_preference)
    np.testing.assert_array_equal(a.observations, b.observations)
    assert 0.05 < a.observations[..., 0].mean() < 0.95  # some sites seen, some hidden
    assert np.any(a.log_preference < -5000.0)  # some conflicts or occluder contacts


def test_compiled_rollout_equals_the_numpy_reference_with_walls(scenarios_dir):
    """With building walls (Observation.walls) the kernel and the numpy reference still agree bit
    for bit, and the walls hide sites the occluders alone leave in sight: a wall 1 m behind the
    kerb along the site's stretch, its end across the site's line of sight from farther back."""
    compiled = OcclusionModel(load_scenario(scenarios_dir / "occlusion_1c.toml"))
    reference = OcclusionModel(load_scenario(scenarios_dir / "occlusion_1c.toml", ["planner.compiled=false"]))
    rng = np.random.default_rng(5)
    p = compiled.initial_particles(40, rng)
    p[:, 0] += rng.normal(0.0, 8.0, 40)
    p[:, 3] += rng.normal(0.0, 1.0, 40)
    p[:8, 7::3] += rng.normal(0.0, 3.0, (8, compiled.n_sites))
    plans = np.stack([rng.normal(0.0, 3.0, (32, 20)), rng.normal(0.0, 1.0, (32, 20))], axis=-1)
    open_street = compiled.rollout(p, plans, None).observations
    site = compiled.sites[0]
    walls = np.array([[site[0] - 30.0, site[1] - 1.0, site[0] - 1.0, site[1] - 1.0],
                      [site[0] - 1.0, site[1] - 1.0, site[0] - 1.0, site[1] - 6.0],
                      [site[0] - 1.0, site[1] + 0.5, site[0] - 1.0, site[1] - 0.5]])  # a corner, and a post
    obs = observation()
    obs = Observation(**{**obs.__dict__, "walls": walls})
    for model in (compiled, reference):
        model.condition(p, obs)
        assert model.walls.shape == (3, 4)
    a, b = compiled.rollout(p, plans, None), reference.rollout(p, plans, None)
    np.testing.assert_array_equal(a.log_preference, b.log_preference)
    np.testing.assert_array_equal(a.observations, b.observations)
    seen_open, seen_walled = open_street[..., 0], a.observations[..., 0]
    assert np.all(seen_walled <= seen_open) and seen_walled.sum() < seen_open.sum()  # walls only hide
    assert seen_walled.sum() > 0  # not everything

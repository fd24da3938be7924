import numpy as np
import pytest

from aif_traffic.agent.efe import gaussian_information, loo_kde_information
from aif_traffic.kinematics import step_bicycle
from aif_traffic.models import TimesharingModel, make_agent
from aif_traffic.models.timesharing import G, TH, Y
from aif_traffic.records import Observation
from aif_traffic.scenario import load_scenario

NAN = float("nan")


def observation(gaze=1, y=0.0, heading=0.0, left=False, right=False):
    on = gaze == 1
    return Observation(t=0.0, x=0.0 if on else NAN, y=y if on else NAN, heading=heading if on else NAN, speed=10.0,
                       vx=10.0 if on else NAN, vy=0.0 if on else NAN, ax=0.0, ay=NAN, steering=0.0 if on else NAN,
                       steering_rate=0.0, gaze=gaze, crossed_left=left, crossed_right=right)


@pytest.fixture
def model(scenarios_dir):
    return TimesharingModel(load_scenario(scenarios_dir / "timesharing_vts.toml"))


def test_off_road_the_lateral_belief_spreads_and_an_on_road_glance_resets_it(model):
    rng = np.random.default_rng(0)
    p = model.initial_particles(500, rng)
    stds = []
    for _ in range(15):  # 3 s looking away, steering straight
        p = model.propagate(p, np.array([0.0, 0.0, 0.0]), rng)
        p = model.condition(p, observation(gaze=0))
        assert np.all(model.log_likelihood(p, observation(gaze=0)) == 0.0)
        stds.append(p[:, Y].std())
    assert np.all(np.diff(stds) >= 0.0) and stds[-1] > 0.01  # never shrinks while off road
    p = model.condition(model.propagate(p, np.array([0.0, 0.0, 1.0]), rng), observation(gaze=1, y=0.2))
    assert p[:, Y].std() == 0.0 and np.all(p[:, Y] == 0.2) and np.all(p[:, G] == 1.0)


def test_rumble_strips_rule_out_particles_on_the_wrong_side(model):
    p = model.initial_particles(4, np.random.default_rng(0))
    p[:, Y] = [-2.0, -0.5, 0.5, 2.0]
    assert np.isinf(model.log_likelihood(p, observation(gaze=0))[[0, 3]]).all()
    assert np.isfinite(model.log_likelihood(p, observation(gaze=0, left=True))[3])
    rec = model.recover(p, observation(gaze=0, left=True))
    assert np.all(rec[:, Y] > 1.5)


def test_epistemic_value_only_at_on_road_steps_and_growing_with_the_spread(model):
    rng = np.random.default_rng(1)
    p = model.initial_particles(32, rng)
    plans = np.zeros((2, 20, 3))
    plans[0, :, 2] = 1.0  # look at the road at every step
    plans[1, 10:, 2] = 1.0  # look only in the second half
    r = model.rollout(p, plans, rng)
    assert np.all(r.epistemic[1, :10] == 0.0)
    assert r.epistemic[0, -1] > r.epistemic[0, 0] > -1e-9  # the later the look, the more it tells
    # off-road steps carry no lane-keeping preference: a plan that looks away scores more per step
    assert r.log_preference[1, :, 0].mean() > r.log_preference[0, :, 0].mean()


def test_estimators_agree_on_gaussian_clouds_and_give_zero_for_a_point_mass():
    rng = np.random.default_rng(2)
    floor = np.array([1e-4, 1e-3])
    w = np.full(256, 1 / 256)
    for scale in (0.01, 0.1):
        cloud = rng.normal(size=(1, 256, 2)) * np.array([scale, scale / 10])
        g = gaussian_information(cloud, w, floor)[0]
        k = loo_kde_information(cloud, w, floor)[0]
        assert abs(g - k) < 1.5 and g > 4  # the KDE sits about d/2 = 1 nat above the Gaussian form
    point = np.zeros((1, 256, 2))
    assert gaussian_information(point, w, floor)[0] == pytest.approx(0.0)
    assert loo_kde_information(point, w, floor)[0] == pytest.approx(0.0, abs=1e-6)


def test_baseline_never_looks_away_and_vts_does(scenarios_dir):
    for name, looks_away in (("timesharing_baseline.toml", False), ("timesharing_vts.toml", True)):
        agent = make_agent(load_scenario(scenarios_dir / name), seed=0)
        agent.reset(observation())
        action, diag = agent.act(observation())
        assert (action.gaze == 0) == looks_away
        assert 0.0 <= diag.belief["y_std"] < 1e-12


@pytest.mark.parametrize("dtype, tol", [(np.float64, 1e-12), (np.float32, 1e-5)])
def test_rollout_paths_are_the_worlds_bicycle(model, dtype, tol):
    """The closed-form speeds and the running sums of the lateral paths reproduce step-by-step
    kinematics.step_bicycle (what the world integrates), also through a stop, in either precision."""
    rng = np.random.default_rng(4)
    p = model.initial_particles(16, rng)
    p[:, Y] += rng.normal(0.0, 0.3, 16)
    p[:, TH] = rng.normal(0.0, 0.02, 16)
    p[:, 3] = rng.normal(0.0, 0.005, 16)  # steering angle
    plans = np.stack([rng.normal(0.0, 2.0, (8, 20)), rng.normal(0.0, 0.01, (8, 20)), np.ones((8, 20))], axis=-1)
    plans[0, :, 0] = -6.0  # brakes to a standstill
    noise = model.noise * rng.standard_normal((20, 16))
    walk = model.speeds(np.full((8, 1), 10.0), plans[:, :, 0])
    v = np.full((8, 1), 10.0)
    x, y, th, dl = (np.broadcast_to(p[None, :, c], (8, 16)) for c in (0, Y, TH, 3))
    ys, ths = [], []
    for t in range(20):
        np.testing.assert_allclose(walk[:, :, t], v, atol=1e-12)
        x, y, th, dl, v, _ = step_bicycle(x, y, th, dl, v, plans[:, t, 0:1], plans[:, t, 1:2], noise[t], model.dt)
        ys.append(y)
        ths.append(th)
    assert np.all(walk[0, 0, -5:] == 0.0)
    model.dtype = dtype
    got_y, got_th = model.lateral_paths(p, plans, walk[..., :-1], noise)
    assert got_y.dtype == dtype
    np.testing.assert_allclose(got_y, np.array(ys), atol=tol)
    np.testing.assert_allclose(got_th, np.array(ths), atol=tol)

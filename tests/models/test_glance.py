"""Scenario 2's glance: a look whose information accrues over its dwell, in the sensor and the model."""

import numpy as np
import pytest

from aif_traffic import compiled
from aif_traffic.agent.efe import pragmatic_value
from aif_traffic.envs.gaze_lane import STEERING_SEEN, GazeLaneEnv
from aif_traffic.models import glance_kernel
from aif_traffic.models.glance import belief_course, glance_noise
from aif_traffic.models.timesharing import DL, TH, Y, TimesharingModel
from aif_traffic.records import Observation
from aif_traffic.scenario import scenario_from_dict

FLOOR = (0.05, 0.005)


def minimal(profile="glance", **world):
    return scenario_from_dict({"name": "g", "model": "timesharing", "duration": 4.0, "profile": profile,
                               "world": {"lane_width": 3.0, **world}, "preferences": {"gaze_on_road": -7.0}})


def test_glance_noise_falls_with_the_dwell():
    dwell = np.arange(1, 11) * 0.2
    sigma = glance_noise(dwell, FLOOR, 0.5)
    assert np.all(np.diff(sigma, axis=0) < 0.0)  # every further step of a glance sees better
    assert sigma[0, 0] == pytest.approx(0.05 * (1 + 2.5**2))  # the first step: 7.25 σ_∞
    assert np.all(sigma[4] <= 1.25 * np.array(FLOOR) + 1e-12)  # within 25 % after 2 τ_a
    assert np.all(glance_noise(dwell, (0.0, 0.0), 0.5) == 0.0)  # the paper's exact look


def _kalman_reference(cov0, speeds, on_road, dwell0, q, dt, wheelbase):
    """The same course with full 3x3 matrices (the textbook Kalman filter)."""
    cov, dwell, var, info = np.array(cov0, dtype=float), dwell0, [], []
    h = np.array([[1.0, 0, 0], [0, 1.0, 0]])
    for v, look in zip(speeds, on_road):
        f = np.array([[1.0, v * dt, 0], [0, 1.0, v * dt / wheelbase], [0, 0, 1.0]])
        cov = f @ cov @ f.T + np.diag([0.0, 0.0, q])
        var.append(cov[0, 0])
        dwell = dwell + dt if look else 0.0
        if not look:
            info.append(0.0)
            continue
        r = np.diag(glance_noise(dwell, FLOOR, 0.5) ** 2)
        post = cov - cov @ h.T @ np.linalg.inv(h @ cov @ h.T + r) @ h @ cov
        info.append(0.5 * np.log(np.linalg.det(cov[:2, :2]) / np.linalg.det(post[:2, :2])))
        cov = post
    return np.array(var), np.array(info)


def test_belief_course_is_the_kalman_filter_and_counts_information_once():
    rng = np.random.default_rng(3)
    a = rng.normal(size=(3, 3)) * [0.1, 0.01, 0.003]
    cov0 = a @ a.T
    on_road = np.array([[0, 0, 1, 1, 1, 0, 0, 1, 0, 0], [1] * 10], dtype=bool)
    speeds = np.array([np.full(10, 10.0), np.linspace(8.0, 12.0, 10)])
    var, info = belief_course(cov0, speeds, on_road, 0.0, 1e-6, FLOOR, 0.5, 0.2, 2.5)
    for k in range(2):
        ref_var, ref_info = _kalman_reference(cov0, speeds[k], on_road[k], 0.0, 1e-6, 0.2, 2.5)
        np.testing.assert_allclose(var[k], ref_var, rtol=1e-9, atol=1e-15)
        np.testing.assert_allclose(info[k], ref_info, rtol=1e-7, atol=1e-12)
    assert np.all(info[0][~on_road[0]] == 0.0)
    # a second look at what the first has already told brings less: information is counted once
    assert info[0, 3] < info[0, 2] * 1.5 and info[0, 2] > 0.0
    # a point-mass belief with no disturbance has nothing to learn
    _, none = belief_course(np.zeros((3, 3)), speeds, on_road, 0.0, 0.0, FLOOR, 0.5, 0.2, 2.5)
    assert np.all(none == 0.0)


def _spread_belief(model, n=2000, seed=0):
    rng = np.random.default_rng(seed)
    p = model.initial_particles(n, rng)
    p[:, Y] = rng.normal(0.0, 0.4, n)
    p[:, TH] = rng.normal(0.0, 0.02, n)
    p[:, 8] = 0.0  # the gaze has been off the road
    return p, np.full(n, 1.0 / n)


def test_a_look_informs_over_its_duration_not_in_one_step():
    """Successive on-road observations shrink the lateral belief step by step; the paper's exact
    look collapses it at once."""
    model = TimesharingModel(minimal())
    particles, weights = _spread_belief(model)
    rng = np.random.default_rng(1)
    stds = []
    for _ in range(4):
        particles = model.propagate(particles, np.array([0.0, 0.0, 1.0]), rng)
        obs = Observation(t=0.0, x=0.0, y=0.1, heading=0.0, speed=10.0, vx=10.0, vy=0.0, ax=0.0, ay=np.nan,
                          steering=np.nan, steering_rate=0.0, gaze=1)
        particles = model.condition(particles, obs)
        logw = np.log(weights) + model.log_likelihood(particles, obs)
        weights = np.exp(logw - logw.max())
        weights /= weights.sum()
        idx = rng.choice(particles.shape[0], particles.shape[0], p=weights)
        particles, weights = particles[idx], np.full(particles.shape[0], 1.0 / particles.shape[0])
        stds.append(particles[:, Y].std())
    assert stds[0] > 0.2 and np.all(np.diff(stds) < 0.0) and stds[-1] < 0.08
    paper = TimesharingModel(minimal("paper"))
    p, _ = _spread_belief(paper)
    obs = Observation(t=0.0, x=0.0, y=0.1, heading=0.0, speed=10.0, vx=10.0, vy=0.0, ax=0.0, ay=np.nan,
                      steering=0.0, steering_rate=0.0, gaze=1)
    assert np.ptp(paper.condition(p, obs)[:, Y]) == 0.0


@pytest.mark.parametrize("profile, favours_looking", [("glance", False), ("paper", True)])
def test_lane_keeping_constant_favours_looking_only_in_the_paper_form(profile, favours_looking):
    """Scored over states, lane keeping is the same on and off road for a known position: an
    on-road step differs from an off-road one by the gaze preference alone.  Scored over
    observations (the paper), its normalisation log(2/W) enters only at on-road steps: a term on
    looking that grows as the lane narrows."""
    s = minimal(profile, **({"glance_noise": [0.05, 0.005]} if profile == "glance" else {}))
    model = TimesharingModel(s)
    particles = model.initial_particles(8, np.random.default_rng(0))
    weights = np.full(8, 1.0 / 8)
    plans = np.zeros((2, 1, 3))
    plans[1, 0, 2] = 1.0
    rollout = model.rollout(particles, plans, np.random.default_rng(0))
    prag = pragmatic_value(rollout.log_preference, weights)[:, 0]
    gaze = model.preferences.gaze
    bonus = (prag[1] - prag[0]) - (gaze.log_p_one - gaze.log_p_zero)
    if favours_looking:
        assert bonus == pytest.approx(np.log(2.0 / 3.0), abs=1e-6)
    else:
        assert bonus == pytest.approx(0.0, abs=1e-9)


def test_gaze_lane_sensor_sees_better_the_longer_it_looks():
    env = GazeLaneEnv(config={"glance_noise": [0.05, 0.005], "glance_acquisition": 0.5, "duration": 300.0,
                              "physical_actions": True})
    env.reset(seed=0)
    errors = {1: [], 5: []}
    for _ in range(60):
        for k in range(1, 7):
            obs, *_ = env.step(np.array([0.0, 0.0, 1.0]))
            if k in errors:
                errors[k].append(env.reading[1] - env.vehicle.state[1])
            assert obs[3] == 0.0 and obs[STEERING_SEEN] == 0.0  # the disturbed steering angle is not seen
        env.step(np.array([0.0, 0.0, 0.0]))
    first, settled = np.std(errors[1]), np.std(errors[5])
    assert first == pytest.approx(0.05 * 7.25, rel=0.3) and settled == pytest.approx(0.05 * 1.25, rel=0.3)


def test_paper_profile_sensor_is_exact():
    env = GazeLaneEnv(config={"duration": 10.0, "physical_actions": True})
    env.reset(seed=0)
    env.step(np.array([0.0, 0.0, 1.0]))
    reading = env.reading
    assert reading[1] == env.vehicle.state[1] and reading[3] == env.vehicle.state[3]  # highway-env frame, both
    assert reading[STEERING_SEEN] == 1.0


@pytest.mark.skipif(not compiled.available(), reason="numba is not installed")
def test_the_compiled_belief_course_agrees_with_the_numpy_reference():
    """glance_kernel.belief_course against glance.belief_course, on random covariances, speeds
    through a stop and mixed gaze patterns with a dwell carried in."""
    rng = np.random.default_rng(11)
    for trial in range(5):
        a = rng.normal(size=(3, 3)) * [0.3, 0.02, 0.004]
        cov0 = a @ a.T
        on_road = rng.random((16, 20)) < 0.5
        speeds = np.clip(rng.normal(9.0, 3.0, (16, 20)), 0.0, None)
        dwell = 0.0 if trial == 0 else float(rng.uniform(0.2, 2.0))
        ref = belief_course(cov0, speeds, on_road, dwell, 1.8e-6, FLOOR, 0.5, 0.2, 2.5)
        got = glance_kernel.belief_course(cov0, speeds, on_road, dwell, 1.8e-6, FLOOR[0], FLOOR[1], 0.5, 0.2, 2.5)
        for r, g in zip(ref, got):
            np.testing.assert_allclose(g, r, rtol=1e-12, atol=1e-15)

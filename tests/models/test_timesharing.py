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
    xs, ys, ths = [], [], []
    for t in range(20):
        np.testing.assert_allclose(walk[:, :, t], v, atol=1e-12)
        x, y, th, dl, v, _ = step_bicycle(x, y, th, dl, v, plans[:, t, 0:1], plans[:, t, 1:2], noise[t], model.dt)
        xs.append(x)
        ys.append(y)
        ths.append(th)
    assert np.all(walk[0, 0, -5:] == 0.0)
    model.dtype = dtype
    got_y, got_th = model.lateral_paths(p, plans, walk[..., :-1], noise)
    assert got_y.dtype == dtype
    np.testing.assert_allclose(got_y, np.array(ys), atol=tol)
    np.testing.assert_allclose(got_th, np.array(ths), atol=tol)
    np.testing.assert_allclose(model.along_paths(p, got_th, walk[..., :-1]), np.array(xs), atol=tol * 10)


def _demand_model(scenarios_dir, *overrides):
    return TimesharingModel(load_scenario(scenarios_dir / "timesharing_demand.toml", list(overrides)))


def test_a_lane_section_is_narrower_in_the_model(scenarios_dir):
    """timesharing_demand: 3 m, and 2 m on x in [120, 180) m (tapers on [100, 120) and [180, 200)).
    A particle 1.2 m left of the centre is in the lane at x = 50 m and beyond its edge at 150 m:
    the rumble strips, the recovery and the lane exits of both rollout forms use the local width,
    and lane keeping (the triangle here; the Gaussian below) keeps the constant of the 3 m lane."""
    model = _demand_model(scenarios_dir, "preferences.lane_keeping=triangular")
    p = model.initial_particles(2, np.random.default_rng(0))
    p[:, 0], p[:, Y] = [50.0, 150.0], 1.2
    assert np.isfinite(model.log_likelihood(p, observation(gaze=0))).tolist() == [True, False]
    assert np.isfinite(model.log_likelihood(p, observation(gaze=0, left=True))).tolist() == [False, True]
    p[:, Y] = 1.4
    rec = model.recover(p, observation(gaze=0))
    assert rec[0, Y] == pytest.approx(1.4) and rec[1, Y] == pytest.approx(1.0)  # clipped to the local edge
    keep = model.lane_keeping(np.array([0.0, 0.0, 0.6]), np.array([1.5, 1.0, 1.0]))
    assert keep[0] == keep[1] == pytest.approx(np.log(2.0 / 3.0))  # no reward for being in a stretch
    assert keep[2] == pytest.approx(np.log(2.0 / 3.0) + np.log(0.4))  # the shape follows the local width
    plans = np.zeros((1, 5, 3))
    plans[:, :, 2] = 1.0
    for m in (model, _demand_model(scenarios_dir, 'profile="paper"')):
        exits = []
        for x in (50.0, 150.0):
            q = m.initial_particles(32, np.random.default_rng(1))
            q[:, 0], q[:, Y] = x, 1.2
            exits.append(m.rollout(q, plans, np.random.default_rng(2)).log_preference[0, 0, 0])
        assert exits[1] < exits[0] - 900.0  # the lane-exit penalty (-1000) at the narrow x only
    plain = TimesharingModel(load_scenario(scenarios_dir / "timesharing_glance.toml", ["preferences.lane_keeping=triangular"]))
    y = np.linspace(-2.0, 2.0, 41)
    np.testing.assert_array_equal(plain.lane_keeping(y, 1.5), plain.preferences.lane_keeping.log_prob(y))


def test_looking_is_worth_more_ahead_of_and_in_the_narrow_stretch(scenarios_dir):
    """The same lateral belief (0.5 m left, std 0.25 m, the gaze off the road): keeping the eyes
    on the road for 4 s against looking away for the first 2 s.  On the 3 m lane looking away is
    worth more; at x = 90 m (the taper 10 m ahead, the full 2 m 30 m ahead) less so, and in the
    2 m stretch looking wins."""
    model = _demand_model(scenarios_dir)
    plans = np.zeros((2, 20, 3))
    plans[0, :, 2] = 1.0  # eyes on the road throughout
    plans[1, 10:, 2] = 1.0  # off the road for 2 s first
    advantage = {}
    for x in (40.0, 90.0, 130.0, 250.0):
        rng = np.random.default_rng(0)
        p = model.initial_particles(512, rng)
        p[:, 0], p[:, Y], p[:, TH], p[:, 8] = x, rng.normal(0.5, 0.25, 512), rng.normal(0.0, 0.005, 512), 0.0
        r = model.rollout(p, plans, rng)
        value = r.log_preference[:, 0, :].sum(axis=-1) + r.epistemic.sum(axis=-1)  # -EFE (equal weights)
        advantage[x] = value[0] - value[1]
    assert advantage[40.0] < 0.0 and advantage[250.0] < 0.0
    assert advantage[90.0] > advantage[40.0] + 10.0
    assert advantage[130.0] > 0.0


@pytest.mark.parametrize("sign", [1.0, -1.0])
def test_the_centring_candidate_brings_the_bicycle_back_to_the_lane_centre(model, sign):
    """centre_profile's steering rates, integrated by the world's bicycle, end near y = 0 and
    straight; an offset to the other side gives the mirrored steering."""
    y0, th0, dl0 = sign * 0.6, sign * 0.01, sign * 0.002
    rates = model.centre_profile(y0, th0, dl0, 10.0, 2.5, 20)
    assert np.sign(rates[:3].mean()) == -sign  # steers back towards the centre first
    np.testing.assert_allclose(model.centre_profile(-y0, -th0, -dl0, 10.0, 2.5, 20), -rates, atol=1e-12)
    x, y, th, dl, v = 0.0, y0, th0, dl0, 10.0
    for w in rates:
        x, y, th, dl, v, _ = step_bicycle(x, y, th, dl, v, 0.0, w, 0.0, model.dt)
    assert abs(y) < 0.05 and abs(th) < 0.005 and abs(dl) < 1e-3


def test_time_sharing_candidates_are_gaze_patterns_over_centring_and_holding(scenarios_dir):
    """The candidates: steering held or centring, speed held or back to the preferred one, and
    gaze patterns that look now or later (a one-step peek, always on, always away among them)."""
    m = TimesharingModel(load_scenario(scenarios_dir / "timesharing_glance.toml"))
    p = m.initial_particles(32, np.random.default_rng(0))
    p[:, Y] = 0.5
    c = m.candidate_plans(p, 1, 20)
    assert c.shape[1:] == (1, 20, 3)
    gaze = c[:, 0, :, 2]
    assert {tuple(g) for g in gaze} >= {(1.0,) * 20, (0.0,) * 20, ((1.0,) + (0.0,) * 3) * 5, ((0.0,) * 3 + (1.0,)) * 5}
    steer = c[:, 0, :, 1]
    assert np.any(np.all(steer == 0.0, axis=1)) and np.any(steer[:, 0] < 0.0)  # held, and back from y = 0.5
    assert np.all(c >= np.array(m.action_space.low)) and np.all(c <= np.array(m.action_space.high))


def test_gaussian_lane_keeping_is_tighter_in_a_narrow_stretch_with_one_constant(scenarios_dir):
    m = _demand_model(scenarios_dir, "preferences.lane_keeping=gaussian")
    y = np.array([0.0, 0.3, -0.3])
    wide, narrow = m.lane_keeping(y, 1.5), m.lane_keeping(y, np.array([1.0]))
    assert wide[0] == narrow[0]  # the same value at the centre: no reward for the stretch itself
    assert narrow[1] < wide[1] and wide[1] == wide[2] and narrow[1] == narrow[2]
    np.testing.assert_allclose(wide[1] - wide[0], -0.5 * (0.3 / (0.125 * 3.0)) ** 2)
    far = m.lane_keeping(np.array([1.0, 2.0, 4.0]), 1.5)
    assert far[0] > far[1] > far[2]  # keeps pulling back from outside the lane (no floor)


def test_gaussian_lane_values_are_the_quadrature_in_closed_form_and_the_compiled_twin_agrees(scenarios_dir):
    """The closed-form E log N of the Gaussian preference equals the Gauss-Hermite quadrature of
    the same density (exact for a quadratic), and timesharing_kernel.lane_values agrees with the
    numpy reference, lane exit included, on a lane of one width and along a narrow stretch, with
    lane keeping at every step and at on-road steps only."""
    from aif_traffic import compiled
    from aif_traffic.models import timesharing, timesharing_kernel

    rng = np.random.default_rng(3)
    mean_y, var_y = rng.normal(0.0, 0.8, (12, 20)), rng.uniform(0.0, 0.3, (12, 20)) ** 2
    on_road = rng.random((12, 20)) < 0.5
    for sets in ([], ["preferences.lane_keeping_scored=observations"]):
        m = TimesharingModel(load_scenario(scenarios_dir / "timesharing_glance.toml", overrides=["planner.compiled=false", *sets]))
        for half in (None, rng.uniform(1.0, 1.5, (12, 20))):
            got = m.lane_values(mean_y, var_y, on_road, half)
            w = m.half_width if half is None else half
            nodes = mean_y[..., None] + np.sqrt(var_y)[..., None] * timesharing._NODES
            keep = m.lane_keeping(nodes, w if half is None else w[..., None]) @ timesharing._NODE_WEIGHTS
            keep = keep if not sets else np.where(on_road, keep, 0.0)
            exit_p = timesharing.ndtr((-w - mean_y) / np.sqrt(var_y)) + timesharing.ndtr((mean_y - w) / np.sqrt(var_y))
            np.testing.assert_allclose(got, keep + exit_p * m.preferences.lane_exit.penalty, rtol=1e-9, atol=1e-9)
            assert np.ptp(got) > 1.0  # the check compares values that differ, exits among them
            if compiled.available():
                twin = timesharing_kernel.lane_values(mean_y, var_y, on_road, np.broadcast_to(w, mean_y.shape).astype(float),
                                                      m.spread, m.lane_keeping_constant, m.scored_always,
                                                      m.preferences.lane_exit.penalty)
                np.testing.assert_allclose(twin, got, rtol=1e-12, atol=1e-9)

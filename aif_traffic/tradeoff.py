"""The paper's Fig. 10: one-step value of an on- vs an off-road glance against the lateral belief std."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from aif_traffic.agent.efe import pragmatic_value
from aif_traffic.models.timesharing import Y, TimesharingModel
from aif_traffic.records import Observation
from aif_traffic.scenario import Scenario, load_scenario

NAN = float("nan")


@dataclass(frozen=True)
class GlanceTradeoff:
    """Per belief (grown off road for 0, 1, 2 ... steps): its lateral std and the one-step
    pragmatic, epistemic and total value (-EFE) of looking on road (index 1) or off road (index 0).

    sigma: (S,); pragmatic, epistemic, total: (S, 2); crossover: the smallest std at which looking
    at the road is worth more than looking away (NaN if never).
    """

    gaze_on_road: float
    sigma: np.ndarray
    pragmatic: np.ndarray
    epistemic: np.ndarray
    total: np.ndarray
    crossover: float


def glance_tradeoff(scenario: Scenario, steps: int = 40, particles: int = 256, seed: int = 0) -> GlanceTradeoff:
    """Grow a belief naturally (driving straight at the start speed, eyes off road) and score,
    after every step, a one-step policy that looks at the road against one that does not (the
    paper's rollouts), or, with a predicted belief, a policy over the horizon that looks now
    against the same policy looking one step later."""
    model = TimesharingModel(scenario)
    rng = np.random.default_rng(seed)
    v = scenario.ego.speed
    blind = Observation(t=0.0, x=NAN, y=NAN, heading=NAN, speed=v, vx=NAN, vy=NAN, ax=0.0, ay=NAN,
                        steering=NAN, steering_rate=0.0, gaze=0)
    belief = model.initial_particles(particles, rng)
    # the paper's rollouts: one step.  A predicted belief (lateral_prediction = "belief") scores a
    # step before its look, so a look pays off only later: over the planner's horizon, looking now
    # against one step later (both on the road after it)
    horizon = 1 if model.prediction == "rollouts" else int(round(scenario.planner.horizon / model.dt))
    plans = np.zeros((2, horizon, 3))
    plans[:, 1:, 2] = 1.0
    plans[1, 0, 2] = 1.0  # plan 0 looks away now, plan 1 looks at the road
    weights = np.full(particles, 1.0 / particles)
    sig, prag, epi = [], [], []
    for _ in range(steps):
        belief = model.condition(model.propagate(belief, np.zeros(3), rng), blind)
        rollout = model.rollout(belief, plans, rng)
        sig.append(belief[:, Y].std())
        prag.append(pragmatic_value(rollout.log_preference, weights).sum(axis=-1))
        epi.append(rollout.epistemic.sum(axis=-1))
    sigma, pragmatic, epistemic = np.array(sig), np.array(prag), np.array(epi)
    total = pragmatic + scenario.planner.epistemic_weight * epistemic
    better = np.flatnonzero(total[:, 1] > total[:, 0])
    return GlanceTradeoff(scenario.preferences.gaze_on_road, sigma, pragmatic, epistemic, total,
                          float(sigma[better[0]]) if better.size else NAN)


def tradeoffs(path, gaze_preferences=(-7.0, -10.0), lane_exit: float = -100.0, **kwargs) -> list[GlanceTradeoff]:
    """Fig. 10's two rows.  As in the paper the lane-exit log preference is truncated (to -100)
    so that the decision points stay visible."""
    return [glance_tradeoff(load_scenario(path, [f"preferences.gaze_on_road={g}", f"preferences.lane_exit={lane_exit}"]),
                            **kwargs) for g in gaze_preferences]

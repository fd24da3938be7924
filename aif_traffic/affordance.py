"""Epistemic affordance map (the paper's Fig. 7): epistemic value of one observation per ego position."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from aif_traffic.agent import ParticleBelief
from aif_traffic.agent.efe import epistemic_value
from aif_traffic.models import agent_config, make_model
from aif_traffic.scenario import Scenario


@dataclass(frozen=True)
class AffordanceMap:
    """value: (len(ys), len(xs)) epistemic value [nats] of the observation made from each position."""

    xs: np.ndarray
    ys: np.ndarray
    value: np.ndarray
    estimator: str


def epistemic_affordance(scenario: Scenario, xs: np.ndarray, ys: np.ndarray, seed: int = 0) -> AffordanceMap:
    """Place the ego at every (x, y) of the grid with the prior belief and score the predictive
    entropy of what it would observe there, minus ambiguity (0 here), with the scenario's
    estimator and planning-particle count."""
    model = make_model(scenario)
    config = agent_config(scenario)
    rng = np.random.default_rng(seed)
    belief = ParticleBelief.uniform(model.initial_particles(config.belief_particles, rng))
    particles, weights = belief.draw(config.planning_particles, rng, merge=True)
    present, pos = model.ped_state(particles)
    gx, gy = np.meshgrid(xs, ys)
    eye = np.stack([gx.ravel(), gy.ravel()], axis=-1)  # (G, 2)
    eye = np.broadcast_to(eye[:, None, :], (eye.shape[0], particles.shape[0], 2))
    obs = model.observe_pedestrians(eye, present, pos, np.zeros(eye.shape[:2], dtype=bool))  # (G, P, d)
    value = epistemic_value(obs[:, :, None, :], weights, config.epistemic, n_samples=config.planning_particles)
    return AffordanceMap(np.asarray(xs), np.asarray(ys), value[:, 0].reshape(gy.shape), config.epistemic.estimator)

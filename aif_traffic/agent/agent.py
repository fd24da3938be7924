"""The active-inference driver: perceive (particle filter), plan (CEM on EFE), act (Algorithm 1)."""

from __future__ import annotations

import logging
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from aif_traffic.agent.belief import ParticleBelief
from aif_traffic.agent.efe import EpistemicConfig, epistemic_value, expected_free_energy, pragmatic_value
from aif_traffic.agent.model import GenerativeModel
from aif_traffic.agent.planner import CEMConfig, CEMPlanner

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class AgentConfig:
    """Sizes of the belief and of planning."""

    belief_particles: int = 1000  # N
    planning_particles: int = 128  # Ñ
    cem: CEMConfig = field(default_factory=CEMConfig)
    epistemic: EpistemicConfig = field(default_factory=EpistemicConfig)
    merge_identical: bool = True  # deterministic models: roll out each distinct particle once


@dataclass(frozen=True)
class Diagnostics:
    """Why the agent did what it did at one step.

    pragmatic, epistemic, efe: of the selected policy (the final plan mean), summed over the
    horizon; epistemic in nats (before its weight); belief: the model's summaries.
    plan: (horizon, action_dim) the selected policy.
    """

    pragmatic: float
    epistemic: float
    efe: float
    belief: dict[str, float]
    plan: np.ndarray
    unique_particles: int


class ActiveInferenceAgent:
    """Driver whose every action minimises expected free energy under its own belief."""

    def __init__(self, model: GenerativeModel, config: AgentConfig, seed: int = 0):
        self.model = model
        self.config = config
        self.seed = seed
        self.planner = CEMPlanner(model.action_space, config.cem)
        self.rng = np.random.default_rng(seed)
        self.belief: ParticleBelief | None = None
        self._last_action: np.ndarray | None = None

    # -- perception ---------------------------------------------------------------------------
    def reset(self, observation: Any) -> ParticleBelief:
        """Start a new episode: prior belief, conditioned on the first observation."""
        self.rng = np.random.default_rng(self.seed)
        self.planner.reset()
        self._last_action = None
        self.belief = ParticleBelief.uniform(self.model.initial_particles(self.config.belief_particles, self.rng))
        return self.infer_states(observation)

    def infer_states(self, observation: Any) -> ParticleBelief:
        """Propagate the belief with the last action, weight by P(o|s), resample if degenerate."""
        assert self.belief is not None, "call reset(observation) first"
        belief = self.belief
        if self._last_action is not None:
            belief = belief.with_particles(self.model.propagate(belief.particles, self._last_action, self.rng))
        belief = belief.with_particles(self.model.condition(belief.particles, observation))
        loglik = self.model.log_likelihood(belief.particles, observation)
        belief = belief.reweight(loglik, recover=lambda p: self.model.recover(p, observation))
        self.belief = belief.resample_if_degenerate(self.rng)
        return self.belief

    # -- planning -----------------------------------------------------------------------------
    def planning_particles(self) -> tuple[np.ndarray, np.ndarray]:
        """Ñ particles drawn by systematic resampling (:meth:`ParticleBelief.draw`); with
        deterministic rollouts, identical particles are merged into one with the summed weight.

        Returns particles (P, D) and weights (P,).
        """
        merge = self.model.deterministic and self.config.merge_identical
        return self.belief.draw(self.config.planning_particles, self.rng, merge=merge)

    def evaluate(self, particles: np.ndarray, weights: np.ndarray, plans: np.ndarray):
        """Pragmatic and epistemic value per plan and step, and G per plan.

        plans: (M, H, A).  Returns pragmatic (M, H), epistemic (M, H), efe (M,).
        """
        rollout = self.model.rollout(particles, plans, self.rng)
        prag = pragmatic_value(rollout.log_preference, weights)
        if rollout.epistemic is not None:
            epi = rollout.epistemic
        else:
            epi = epistemic_value(
                rollout.observations,
                weights,
                self.config.epistemic,
                ambiguity=rollout.ambiguity,
                n_samples=self.config.planning_particles,
            )
        return prag, epi, expected_free_energy(prag, epi, self.config.epistemic.weight)

    def infer_policies(self):
        """CEM over policies; returns the plan result and the selected policy's values."""
        particles, weights = self.planning_particles()
        result = self.planner.plan(lambda plans: self.evaluate(particles, weights, plans)[2], self.rng)
        prag, epi, g = self.evaluate(particles, weights, result.mean[None])
        return result, float(prag.sum()), float(epi.sum()), float(g[0]), particles.shape[0]

    def act(self, observation: Any):
        """One 5 Hz step: update the belief with ``observation``, plan, return the first action.

        Returns (action record, :class:`Diagnostics`).
        """
        if self.belief is None:
            self.reset(observation)
        elif self._last_action is not None:  # reset() has already taken in the first observation
            self.infer_states(observation)
        result, prag, epi, g, n_unique = self.infer_policies()
        self._last_action = result.action
        diag = Diagnostics(
            pragmatic=prag,
            epistemic=epi,
            efe=g,
            belief=self.model.summary(self.belief.particles, self.belief.weights),
            plan=result.mean,
            unique_particles=n_unique,
        )
        return self.model.to_action(result.action), diag

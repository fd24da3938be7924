"""Particle belief over hidden states: SIR update with systematic resampling (Algorithm 1)."""

from __future__ import annotations

import logging
from dataclasses import dataclass
from typing import Callable

import numpy as np

log = logging.getLogger(__name__)


def systematic_indices(weights: np.ndarray, n: int, rng: np.random.Generator) -> np.ndarray:
    """Systematic resampling: n equidistant points u + k/n through the weights' CDF.

    weights: (N,) normalised.  Returns (n,) particle indices, ascending.  Each particle is drawn
    floor(n w) or ceil(n w) times, so a 20 % context stays 20 % even for small n.
    """
    cdf = np.cumsum(weights)
    cdf[-1] = 1.0
    points = (rng.random() + np.arange(n)) / n
    return np.searchsorted(cdf, points, side="right").clip(0, len(weights) - 1)


def distinct_rows(particles: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The distinct rows of (N, D) particles in lexicographic order, and each row's index into them.

    The same result as ``np.unique(particles, axis=0, return_inverse=True)``, but sorting only the
    columns that vary across particles (a belief is mostly identical observed columns: in Scenario 1
    only the pedestrian contexts differ), which is an order of magnitude cheaper.
    Returns values (U, D) and inverse (N,).
    """
    n = particles.shape[0]
    varying = np.flatnonzero(np.any(particles != particles[:1], axis=0))
    if varying.size == 0:
        return particles[:1].copy(), np.zeros(n, dtype=np.intp)
    keys = particles[:, varying]
    order = np.lexsort(keys.T[::-1])
    ordered = keys[order]
    new = np.empty(n, dtype=bool)
    new[0] = True
    new[1:] = np.any(ordered[1:] != ordered[:-1], axis=1)
    inverse = np.empty(n, dtype=np.intp)
    inverse[order] = np.cumsum(new) - 1
    return particles[order[new]], inverse


@dataclass(frozen=True)
class ParticleBelief:
    """N weighted particles over the model's state vector.

    particles: (N, state_dim); log_weights: (N,), normalised so that logsumexp = 0.
    """

    particles: np.ndarray
    log_weights: np.ndarray

    @classmethod
    def uniform(cls, particles: np.ndarray) -> "ParticleBelief":
        n = particles.shape[0]
        return cls(particles, np.full(n, -np.log(n)))

    @property
    def size(self) -> int:
        return self.particles.shape[0]

    @property
    def weights(self) -> np.ndarray:
        """(N,) normalised weights."""
        return np.exp(self.log_weights)

    @property
    def n_eff(self) -> float:
        """Effective sample size 1 / Σ w²."""
        w = self.weights
        return float(1.0 / np.sum(w * w))

    def reweight(
        self,
        log_likelihood: np.ndarray,
        recover: Callable[[np.ndarray], np.ndarray] | None = None,
    ) -> "ParticleBelief":
        """SIR weight update w ∝ w · P(o|s).

        log_likelihood: (N,) log P(o|s) per particle, -inf where impossible.  When every particle
        is impossible (the observation contradicts the whole belief, e.g. a pedestrian appears
        where the prior said 0 %), the weights would be NaN; instead the belief is *recovered*:
        ``recover(particles)`` projects the particles onto the observation (the model knows how),
        the weights become uniform, and a warning is logged.
        """
        lw = self.log_weights + log_likelihood
        top = np.max(lw)
        if not np.isfinite(top):
            log.warning("observation has zero likelihood under every particle; recovering the belief")
            particles = recover(self.particles) if recover is not None else self.particles
            return ParticleBelief.uniform(particles)
        lw = lw - (top + np.log(np.sum(np.exp(lw - top))))
        return ParticleBelief(self.particles, lw)

    def resample_if_degenerate(self, rng: np.random.Generator) -> "ParticleBelief":
        """Systematic resampling when N_eff <= N/2 (weights become uniform)."""
        if self.n_eff > self.size / 2:
            return self
        idx = systematic_indices(self.weights, self.size, rng)
        return ParticleBelief.uniform(self.particles[idx])

    def with_particles(self, particles: np.ndarray) -> "ParticleBelief":
        return ParticleBelief(particles, self.log_weights)

    def draw(self, n: int, rng: np.random.Generator, merge: bool = False) -> tuple[np.ndarray, np.ndarray]:
        """n equally weighted particles by systematic resampling over the *distinct* particle
        values (sorted, weights summed).  Systematic draws keep proportions only over contiguous
        runs of equal particles, so this keeps a 20 % context within 1/n of 20 % instead of
        letting it vary like a hypergeometric sample.

        merge: return each distinct drawn value once with its summed weight (for deterministic
        rollouts: the same expected free energy from fewer rollouts).
        Returns particles (n or fewer, state_dim) and weights summing to 1.
        """
        values, inverse = distinct_rows(self.particles)
        mass = np.bincount(inverse, weights=self.weights, minlength=values.shape[0])
        idx = systematic_indices(mass / mass.sum(), n, rng)
        if not merge:
            return values[idx], np.full(n, 1.0 / n)
        kept, counts = np.unique(idx, return_counts=True)
        return values[kept], counts / n

    def mean(self) -> np.ndarray:
        """(state_dim,) weighted mean."""
        return self.weights @ self.particles

    def std(self) -> np.ndarray:
        """(state_dim,) weighted standard deviation."""
        m = self.mean()
        return np.sqrt(np.maximum(self.weights @ (self.particles - m) ** 2, 0.0))

    def probability(self, column: int, value: float) -> float:
        """P(state[column] == value) under the belief (for discrete variables)."""
        return float(np.sum(self.weights[self.particles[:, column] == value]))

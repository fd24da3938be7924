"""Expected free energy of policies from particle rollouts (Eq 1, 2 and Algorithm 1).

G(π) = -Σ_τ [pragmatic_τ + λ · epistemic_τ]
pragmatic_τ = E_Q(o_τ|π)[log P(o_τ)]                  (mean log preference of predicted observations)
epistemic_τ = H[Q(o_τ|π)] - E_Q(s_τ|π) H[P(o_τ|s_τ)]  (predictive entropy minus expected ambiguity)

Two estimators of the predictive entropy H[Q(o_τ|π)] over the particle-predicted observation
vectors (``docs/calibration.md`` compares them):

``exact``  the plug-in entropy of the distinct observation vectors, -Σ_i w_i log Σ_j w_j [o_i = o_j].
           Exact wherever predicted observations are discrete or cluster on a few values (a site
           is observed or not, a pedestrian present or absent): at most H(0.2) = 0.50 nats per step
           for a 20 % prior.
``kde``    the paper's Gaussian kernel-density estimate (resubstitution), -Σ_i w_i log p̂(o_i) with
           p̂(o) = Σ_j w_j Π_d N(o_d; o_jd, h_d²), per-dimension Scott bandwidth h_d = σ_d n^(-1/(d+4)).
           Dimensions that are constant across particles carry no information and are dropped, so
           a point mass (every particle predicts the same observation) has entropy 0.  The null
           observation enters as a far placeholder (e.g. -1000), which makes h_d large and turns
           the KDE into the exact entropy plus Σ_d log(h_d √(2π)): a large built-in scale.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np

EntropyEstimator = Literal["exact", "kde"]

_LOG_SQRT_2PI = 0.5 * np.log(2.0 * np.pi)
_CONSTANT_RTOL = 1e-9
_MAX_PAIR_ELEMENTS = 4_000_000


def pragmatic_value(log_preference: np.ndarray, weights: np.ndarray) -> np.ndarray:
    """Mean log preference over particles.

    log_preference: (plans, particles, horizon), broadcastable along particles; weights:
    (particles,) normalised.  Returns (plans, horizon).
    """
    lp = np.broadcast_to(log_preference, (log_preference.shape[0], weights.shape[0], log_preference.shape[2]))
    return np.einsum("mph,p->mh", lp, weights)


def _groups(observations: np.ndarray) -> np.ndarray:
    """(plans, particles, horizon, d) -> (plans, horizon, particles, d)."""
    return np.moveaxis(observations, 1, 2)


def exact_entropy(observations: np.ndarray, weights: np.ndarray) -> np.ndarray:
    """Plug-in entropy of the distinct predicted observation vectors [nats].

    observations: (plans, particles, horizon, d); weights: (particles,).  Returns (plans, horizon).
    """
    o = _groups(observations)
    same = np.all(o[..., :, None, :] == o[..., None, :, :], axis=-1)  # (M, H, P, P)
    q = same @ weights  # (M, H, P): probability of each particle's own observation
    return -np.einsum("mhp,p->mh", np.log(q), weights)


def kde_entropy(
    observations: np.ndarray,
    weights: np.ndarray,
    n_samples: float | None = None,
    bandwidth_floor: float = 0.0,
) -> np.ndarray:
    """Gaussian-KDE resubstitution entropy of predicted observations [nats].

    observations: (plans, particles, horizon, d); weights: (particles,) normalised.
    n_samples: the sample count for Scott's rule (default 1/Σw²).  Passing the count of the
    planning particles lets a deduplicated particle set (distinct values with summed weights)
    give exactly the pairwise KDE of the full set.
    bandwidth_floor: 0 drops constant dimensions (point mass -> 0 nats); > 0 keeps every
    dimension with h_d >= floor (a point mass then has the floor kernel's entropy).
    Returns (plans, horizon).
    """
    o = _groups(observations)  # (M, H, P, d)
    m, h, p, d = o.shape
    n = float(n_samples) if n_samples is not None else 1.0 / float(np.sum(weights**2))
    mean = np.einsum("mhpd,p->mhd", o, weights)
    var = np.einsum("mhpd,p->mhd", (o - mean[..., None, :]) ** 2, weights)
    sigma = np.sqrt(np.maximum(var, 0.0))
    if bandwidth_floor > 0.0:
        kept = np.ones_like(sigma, dtype=bool)
    else:
        kept = sigma > _CONSTANT_RTOL * np.maximum(1.0, np.abs(mean))
    dims = kept.sum(axis=-1, keepdims=True)  # (M, H, 1)
    bandwidth = sigma * n ** (-1.0 / (dims + 4.0))
    bandwidth = np.maximum(bandwidth, bandwidth_floor) if bandwidth_floor > 0.0 else np.where(kept, bandwidth, 1.0)
    log_w = np.log(np.maximum(weights, np.finfo(float).tiny))
    log_norm = np.where(kept, -np.log(bandwidth) - _LOG_SQRT_2PI, 0.0).sum(axis=-1)  # (M, H)

    flat_o = o.reshape(m * h, p, d)
    flat_bw = bandwidth.reshape(m * h, 1, 1, d)
    flat_kept = kept.reshape(m * h, 1, 1, d)
    out = np.empty(m * h)
    chunk = max(1, _MAX_PAIR_ELEMENTS // max(1, p * p * d))
    for start in range(0, m * h, chunk):
        sl = slice(start, start + chunk)
        diff = (flat_o[sl, :, None, :] - flat_o[sl, None, :, :]) / flat_bw[sl]  # direct differences
        quad = -0.5 * np.where(flat_kept[sl], diff * diff, 0.0).sum(axis=-1)  # (G, P, P)
        z = quad + log_w
        top = z.max(axis=-1, keepdims=True)
        log_density = (top[..., 0] + np.log(np.exp(z - top).sum(axis=-1)))  # (G, P)
        out[sl] = -(log_density @ weights)
    return out.reshape(m, h) - log_norm


@dataclass(frozen=True)
class EpistemicConfig:
    """How epistemic value is estimated and weighted."""

    estimator: EntropyEstimator = "kde"
    weight: float = 1.0  # precision λ on the epistemic term
    bandwidth_floor: float = 0.0  # kde only


def epistemic_value(
    observations: np.ndarray,
    weights: np.ndarray,
    config: EpistemicConfig,
    ambiguity: np.ndarray | None = None,
    n_samples: float | None = None,
) -> np.ndarray:
    """Predictive entropy minus expected ambiguity: (plans, horizon) [nats].

    observations: (plans, particles, horizon, d); ambiguity: (plans, particles, horizon) entropy
    of P(o|s) per particle (None: observations are deterministic given the state).
    """
    if config.estimator == "exact":
        entropy = exact_entropy(observations, weights)
    elif config.estimator == "kde":
        entropy = kde_entropy(observations, weights, n_samples=n_samples, bandwidth_floor=config.bandwidth_floor)
    else:
        raise ValueError(f"unknown entropy estimator {config.estimator!r}; expected 'exact' or 'kde'")
    if ambiguity is not None:
        entropy = entropy - pragmatic_value(ambiguity, weights)
    return entropy


def expected_free_energy(pragmatic: np.ndarray, epistemic: np.ndarray, epistemic_weight: float = 1.0) -> np.ndarray:
    """G per policy: -Σ_τ (pragmatic + λ epistemic).  (plans, horizon) -> (plans,)."""
    return -(pragmatic + epistemic_weight * epistemic).sum(axis=-1)

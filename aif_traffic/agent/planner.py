"""Cross-entropy method over action sequences with continuous and discrete parts.

Continuous dimensions are sampled from, and refitted as, independent Gaussians per horizon
step; discrete dimensions (gaze) as categoricals per step.  The two are refitted separately from
the same elite set (the paper's "separately fitting the discrete and continuous variables").
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np

from aif_traffic.agent.model import ActionSpace


@dataclass(frozen=True)
class CEMConfig:
    """Planner sizes (Algorithm 1: M plans, top x % retained, K iterations)."""

    horizon: int = 20  # steps
    plans: int = 128  # M
    elites: float = 0.1  # x, fraction of plans retained
    iterations: int = 5  # K
    include_mean: bool = True  # evaluate the current mean as one of the M plans (iCEM)
    keep_elites: bool = True  # previous iteration's elites compete again (iCEM elite reuse)
    cold_fraction: float = 0.25  # share of the first iteration's plans drawn around zero, not the warm start
    noise_beta: float = 0.0  # exponent of the sampling noise's power spectrum 1/f^β over the horizon (iCEM: 2)

    @property
    def n_elites(self) -> int:
        return max(2, int(round(self.elites * self.plans)))


def coloured_noise(beta: float, shape: tuple[int, ...], rng: np.random.Generator) -> np.ndarray:
    """Gaussian noise with power spectrum ∝ 1/f^β along the last axis, unit variance per sample.

    β = 0 is white noise; β = 2 (iCEM's choice) gives smooth, drifting action sequences, so fewer
    plans cover the slow manoeuvres a driver makes.  Built in the frequency domain: independent
    Gaussian Fourier coefficients scaled by f^(-β/2) (the lowest frequency stands in for f = 0),
    transformed back, divided by the resulting standard deviation.  shape: (..., n).
    """
    n = shape[-1]
    if n < 2:
        return rng.standard_normal(shape)
    freq = np.fft.rfftfreq(n)
    freq[0] = freq[1]
    amplitude = freq ** (-beta / 2.0)
    k = freq.size
    real = rng.standard_normal(shape[:-1] + (k,))
    imag = rng.standard_normal(shape[:-1] + (k,))
    imag[..., 0] = 0.0  # the mean and (for even n) the Nyquist term are real, with variance 2
    real[..., 0] *= np.sqrt(2.0)
    if n % 2 == 0:
        imag[..., -1] = 0.0
        real[..., -1] *= np.sqrt(2.0)
    series = np.fft.irfft((real + 1j * imag) * amplitude, n=n, axis=-1)
    # Var x_t = (2 a_0² + 4 Σ_mid a_k² + 2 a_Nyquist²) / n²: each complex bin enters twice
    terms = np.full(k, 4.0)
    terms[0] = 2.0
    if n % 2 == 0:
        terms[-1] = 2.0
    std = np.sqrt(np.sum(terms * amplitude**2)) / n
    return series / std


@dataclass(frozen=True)
class PlanResult:
    """The final plan distribution: mean (horizon, action_dim) and the action to execute."""

    mean: np.ndarray
    action: np.ndarray


class CEMPlanner:
    """CEM with a warm start from the previous solution shifted by one step."""

    def __init__(self, space: ActionSpace, config: CEMConfig):
        self.space = space
        self.config = config
        self._cont = np.flatnonzero(space.continuous)
        self._disc = np.flatnonzero(~space.continuous)
        self._low = np.array(space.low, dtype=float)
        self._high = np.array(space.high, dtype=float)
        self._init_std = np.where(self._high > self._low, np.array(space.init_std, dtype=float), 0.0)
        self._kmax = max([space.categories[i] for i in self._disc], default=1)
        self.reset()

    def reset(self) -> None:
        """Forget the previous solution (zero mean, initial categoricals)."""
        h = self.config.horizon
        self._mean = np.clip(np.zeros((h, len(self._cont))), self._low[self._cont], self._high[self._cont])
        self._probs = self._initial_probs()

    def _initial_probs(self) -> np.ndarray:
        """(horizon, discrete dims, max categories) initial categoricals."""
        probs = np.zeros((self.config.horizon, len(self._disc), self._kmax))
        for j, i in enumerate(self._disc):
            probs[:, j, : self.space.categories[i]] = self.space.initial_probs(i)
        return probs

    def _sample(self, mean, std, probs, rng) -> np.ndarray:
        m, h = self.config.plans, self.config.horizon
        plans = np.empty((m, h, self.space.dim))
        if len(self._cont):
            if self.config.noise_beta > 0.0:  # temporally correlated ("coloured") deviations
                noise = np.swapaxes(coloured_noise(self.config.noise_beta, (m, len(self._cont), h), rng), 1, 2)
            else:
                noise = rng.standard_normal((m, h, len(self._cont)))
            noise *= std
            noise += mean
            np.maximum(noise, self._low[self._cont], out=noise)
            plans[..., self._cont] = np.minimum(noise, self._high[self._cont], out=noise)
        if len(self._disc):
            u = rng.random((m, h, len(self._disc)))
            cdf = np.cumsum(probs, axis=-1)
            plans[..., self._disc] = np.minimum((u[..., None] >= cdf).sum(axis=-1), self._kmax - 1)
        return plans

    def plan(self, evaluate: Callable[[np.ndarray], np.ndarray], rng: np.random.Generator) -> PlanResult:
        """Run K CEM iterations.

        evaluate: (plans, horizon, action_dim) -> (plans,) expected free energy (lower is better).
        """
        mean = self._mean.copy()
        std = np.broadcast_to(self._init_std[self._cont], mean.shape).copy()
        probs = self._probs.copy()
        n_e = self.config.n_elites
        elite, elite_g = None, None
        for it in range(self.config.iterations):
            plans = self._sample(mean, std, probs, rng)
            n_cold = int(round(self.config.cold_fraction * self.config.plans)) if it == 0 else 0
            if n_cold:  # a warm start can lock the search into a stale plan (braking at a standstill)
                zero = np.clip(np.zeros_like(mean), self._low[self._cont], self._high[self._cont])
                cold = self._sample(zero, np.broadcast_to(self._init_std[self._cont], mean.shape), self._initial_probs(), rng)
                plans[-n_cold:] = cold[:n_cold]
            if self.config.include_mean:
                plans[0, :, self._cont] = mean.T
                plans[0, :, self._disc] = probs.argmax(axis=-1).T
            g = evaluate(plans)
            if elite is not None and self.config.keep_elites:
                plans, g = np.concatenate([plans, elite]), np.concatenate([g, elite_g])
            order = np.argsort(g, kind="stable")[:n_e]
            elite, elite_g = plans[order], g[order]
            if len(self._cont):
                mean = elite[..., self._cont].mean(axis=0)
                std = elite[..., self._cont].std(axis=0)
            if len(self._disc):
                onehot = elite[..., self._disc, None] == np.arange(self._kmax)
                probs = onehot.mean(axis=0)
        self._remember(mean, probs)
        full = np.empty((self.config.horizon, self.space.dim))
        full[:, self._cont] = mean
        full[:, self._disc] = probs.argmax(axis=-1)
        return PlanResult(mean=full, action=full[0].copy())

    def _remember(self, mean: np.ndarray, probs: np.ndarray) -> None:
        """Warm start for the next decision: shift by one step, repeat the last one."""
        self._mean = np.concatenate([mean[1:], mean[-1:]], axis=0)
        shifted = np.concatenate([probs[1:], probs[-1:]], axis=0)
        # keep discrete parts explorable: a categorical that collapsed to one value never recovers
        self._probs = 0.5 * shifted + 0.5 * self._initial_probs()

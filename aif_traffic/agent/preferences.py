"""Preferences: prior distributions over observations, as log-densities (Tables 2 and 4).

Each preference maps an array of observations of any shape to an array of log P(o) of the same
shape.  The pragmatic value of a policy is the mean of these over the predicted observations.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

_LOG_SQRT_2PI = 0.5 * np.log(2.0 * np.pi)


@dataclass(frozen=True)
class Gaussian:
    """N(mean, std²) over a continuous observation (speed, acceleration, steering rate)."""

    mean: float
    std: float

    def log_prob(self, o: np.ndarray) -> np.ndarray:
        z = (np.asarray(o) - self.mean) / self.std
        return -0.5 * z * z - np.log(self.std) - _LOG_SQRT_2PI


@dataclass(frozen=True)
class Triangular:
    """Triangular density on [low, high] with its mode at ``mode`` (lane keeping).

    Outside the support the density is 0; its log is floored at ``outside`` (a finite value:
    leaving the lane is scored separately by an :class:`Absolute` lane-exit preference, so the
    triangle only has to stay finite and monotone there).
    """

    low: float
    high: float
    mode: float = 0.0
    outside: float = -20.0

    def log_prob(self, o: np.ndarray) -> np.ndarray:
        """log of 2/(high - low) · min((o - low)/(mode - low), (high - o)/(high - mode)), the
        rising side below the mode and the falling side above it; in float32 for float32 input
        (two temporaries, the rest in place: this runs over (horizon, plans, particles) arrays)."""
        o = np.asarray(o)
        shape = o.shape
        o = np.atleast_1d(o if o.dtype.kind == "f" else o.astype(float))
        ft = o.dtype.type
        rising = np.subtract(o, ft(self.low))
        rising *= ft(1.0 / (self.mode - self.low))
        falling = np.subtract(ft(self.high), o)
        falling *= ft(1.0 / (self.high - self.mode))
        logp = np.minimum(rising, falling, out=rising)
        np.maximum(logp, ft(0.0), out=logp)
        with np.errstate(divide="ignore"):
            np.log(logp, out=logp)
        logp += ft(np.log(2.0 / (self.high - self.low)))
        return np.maximum(logp, ft(self.outside), out=logp).reshape(shape)


@dataclass(frozen=True)
class Absolute:
    """An absolute preference against an event (conflict, lane exit).

    log P = 0 when the event does not happen and ``penalty`` (a large, finite negative log
    probability) when it does: finite so that plans that all conflict can still be ranked.
    """

    penalty: float = -1000.0

    def log_prob(self, event: np.ndarray) -> np.ndarray:
        return np.where(np.asarray(event, dtype=bool), self.penalty, 0.0)


@dataclass(frozen=True)
class Bernoulli:
    """A preference over a binary observation given as log P(value = 1).

    ``log_p_one`` = 0 means the value 1 is certain; then log P(0) = log 0, which is replaced by
    ``impossible`` (a large finite penalty) so that EFE stays finite.
    """

    log_p_one: float
    impossible: float = -1000.0

    @property
    def log_p_zero(self) -> float:
        p_zero = -np.expm1(self.log_p_one)
        return float(np.log(p_zero)) if p_zero > 0.0 else self.impossible

    def log_prob(self, o: np.ndarray) -> np.ndarray:
        return np.where(np.asarray(o) >= 0.5, self.log_p_one, self.log_p_zero)

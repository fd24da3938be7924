"""Compiled twin of :meth:`aif_traffic.models.timesharing.TimesharingModel.lane_values` for the
Gaussian lane-keeping preference (the time-sharing kind's default).

One loop over (plan, step): the closed-form expected log density of the Gaussian preference,
-(μ² + σ²) / 2s² + log-normaliser with s = ``lane_keeping_spread`` · W(x), and the lane-exit
probability Φ((-W/2 - μ) / σ) + Φ((μ - W/2) / σ) times its penalty, as the numpy reference does
with whole-array operations (the tests compare the two).  Φ is ½ erfc(-z / √2), the same
function as ``scipy.special.ndtr`` to rounding; an edge more than ``FAR`` √2 σ away is not
evaluated (its probability times the lane-exit penalty is below 1e-26).
"""

from __future__ import annotations

import math

import numpy as np

from aif_traffic.compiled import kernel

_SQRT_HALF = math.sqrt(0.5)
FAR = 8.0  # erfc beyond this is below 1.2e-29: an edge this many √2 σ away adds nothing a double can hold


@kernel
def lane_values(mean_y, var_y, on_road, half, spread, constant, scored_always, exit_penalty):
    """mean_y, var_y: (M, H) [m, m²]; on_road: (M, H) bool; half: (M, H) the lane's half width at
    each step [m]; spread: the preference's std as a share of the local width; constant: its log
    normaliser [nats]; scored_always: lane keeping at every step (else at on-road steps only);
    exit_penalty: the lane exit's log preference [nats].  Returns (M, H) [nats], as the reference."""
    m, h = mean_y.shape
    out = np.empty((m, h))
    for i in range(m):
        for t in range(h):
            mu, var, w = mean_y[i, t], max(var_y[i, t], 0.0), half[i, t]
            keep = 0.0
            if scored_always or on_road[i, t]:
                s = 2.0 * spread * w
                keep = -0.5 * (mu * mu + var) / (s * s) + constant
            sd = max(math.sqrt(var), 1e-9)
            exit_p = 0.0
            left, right = (w + mu) / sd * _SQRT_HALF, (w - mu) / sd * _SQRT_HALF
            if left < FAR:
                exit_p += 0.5 * math.erfc(left)
            if right < FAR:
                exit_p += 0.5 * math.erfc(right)
            out[i, t] = keep + exit_p * exit_penalty
    return out

"""Compiled twin of :func:`aif_traffic.models.glance.belief_course`.

One loop over (plan, step) with the six distinct covariance entries of (y, θ, δ) as scalars: the
same prediction, the same Kalman update of y and θ with the glance's noise σ(τ) and the same
information ½ log det S / det R as the numpy reference, operation for operation (the tests
compare the two).  It saves the reference's per-step array temporaries, which dominate a
time-sharing decision (:mod:`aif_traffic.compiled`).
"""

from __future__ import annotations

import math

import numpy as np

from aif_traffic.compiled import kernel


@kernel
def belief_course(cov0, speeds, on_road, dwell0, q, floor_y, floor_theta, acquisition, dt, wheelbase):
    """cov0: (3, 3); speeds: (M, H) [m/s]; on_road: (M, H) bool; dwell0 [s]; q [rad²];
    floor_y [m], floor_theta [rad]: σ_∞; acquisition τ_a [s]; dt [s]; wheelbase [m].
    Returns var_y (M, H) [m²] and information (M, H) [nats], as the reference."""
    m, h = on_road.shape
    var_y = np.empty((m, h))
    info = np.zeros((m, h))
    for i in range(m):
        yy, yt, yd = cov0[0, 0], cov0[0, 1], cov0[0, 2]
        tt, td, dd = cov0[1, 1], cov0[1, 2], cov0[2, 2]
        dwell = dwell0
        for t in range(h):
            a = speeds[i, t] * dt
            b = a / wheelbase
            yy, yt, yd, tt, td, dd = (yy + 2.0 * a * yt + a * a * tt, yt + b * yd + a * tt + a * b * td, yd + a * td,
                                      tt + 2.0 * b * td + b * b * dd, td + b * dd, dd + q)
            var_y[i, t] = yy
            if not on_road[i, t]:
                dwell = 0.0
                continue
            dwell = dwell + dt
            tau = max(dwell, dt)
            gain = 1.0 + (acquisition / tau) ** 2
            r1, r2 = (floor_y * gain) ** 2, (floor_theta * gain) ** 2
            s11, s22 = yy + r1, tt + r2
            det = s11 * s22 - yt * yt
            i11, i12, i22 = s22 / det, -yt / det, s11 / det
            ky0, ky1 = yy * i11 + yt * i12, yy * i12 + yt * i22
            kt0, kt1 = yt * i11 + tt * i12, yt * i12 + tt * i22
            kd0, kd1 = yd * i11 + td * i12, yd * i12 + td * i22
            yy, yt, yd, tt, td, dd = (yy - ky0 * yy - ky1 * yt, yt - ky0 * yt - ky1 * tt, yd - ky0 * yd - ky1 * td,
                                      tt - kt0 * yt - kt1 * tt, td - kt0 * yd - kt1 * td, dd - kd0 * yd - kd1 * td)
            info[i, t] = max(0.5 * math.log(det / (r1 * r2)), 0.0)
    return var_y, info

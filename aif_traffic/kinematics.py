"""Vehicle kinematics shared by the driver's generative models and the true worlds.

One implementation per vehicle model, so that "generative model = generative process" holds by
construction where the paper says it does.  Pure numpy; every argument broadcasts.
"""

from __future__ import annotations

import numpy as np


def step_point_mass(x, vx, y, vy, ax, ay, dt):
    """One step of a point mass with constant commanded accelerations; forward speed >= 0.

    Positions [m], speeds [m/s], accelerations [m/s^2], dt [s].  Positions integrate the mean of
    the old and new speeds (exact for a constant acceleration).  Returns x, vx, ax_effective, y,
    vy, ay, where ax_effective is the realised acceleration (0 once stopped).
    """
    vx_new = np.maximum(vx + ax * dt, 0.0)
    ax_eff = (vx_new - vx) / dt
    vy_new = vy + ay * dt
    return x + 0.5 * (vx + vx_new) * dt, vx_new, ax_eff, y + 0.5 * (vy + vy_new) * dt, vy_new, ay

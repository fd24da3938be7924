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


CRAB = 0.5  # a car's sideways speed is at most this share of its forward speed (none standing)


def step_car_mass(x, vx, y, vy, ax, ay, dt, crab: float = CRAB):
    """:func:`step_point_mass` for a car: its sideways speed after the step held within ``crab``
    times its forward speed then (a car does not slide across its lane standing, nor crab faster
    than it rolls on), its sideways position integrating the held speed.  The traffic model's
    driver and the SUMO traffic world both move the ego this way.  Returns as step_point_mass,
    ay the realised sideways acceleration."""
    x_new, vx_new, ax_eff, _, vy_free, _ = step_point_mass(x, vx, y, vy, ax, ay, dt)
    limit = crab * vx_new
    vy_new = np.clip(vy_free, -limit, limit)
    return x_new, vx_new, ax_eff, y + 0.5 * (vy + vy_new) * dt, vy_new, (vy_new - vy) / dt


WHEELBASE = 2.5  # [m], kinematic bicycle of Scenario 2


def step_bicycle(x, y, theta, delta, v, a, w, noise, dt, wheelbase=WHEELBASE):
    """One step of the kinematic bicycle in lane coordinates (rear-axle reference point).

    x, y [m], heading theta [rad], steering angle delta [rad], speed v [m/s]; commands: longitudinal
    acceleration a [m/s^2] and steering rate w [rad/s]; ``noise`` is the steering-angle disturbance
    of this step [rad], already scaled (a Wiener increment sigma * sqrt(dt) * xi for a steering-rate
    noise of intensity sigma [rad/s]).  Explicit Euler on the old heading and speed; forward speed
    >= 0.  Returns x, y, theta, delta, v, a_effective.
    """
    x_new = x + v * np.cos(theta) * dt
    y_new = y + v * np.sin(theta) * dt
    theta_new = theta + v / wheelbase * np.tan(delta) * dt
    delta_new = delta + w * dt + noise
    v_new = np.maximum(v + a * dt, 0.0)
    return x_new, y_new, theta_new, delta_new, v_new, (v_new - v) / dt


def steering_noise_scale(sigma: float, dt: float) -> float:
    """Std of the per-step steering-angle disturbance for a steering-rate noise sigma [rad/s]:
    sigma * sqrt(dt) (the Wiener increment of white noise on the steering rate) [rad]."""
    return float(sigma * np.sqrt(dt))

"""When a stop line ahead stops the driver: the rule the traffic and the occlusion models share.

A red light (state 1) stops the ego while it can still stop before the line at the braking
bound, an amber one (0.5) while it can at half the bound; a line its front has reached, a green
one (0) and a light it can no longer stop for (it is committed) do not.  Each model then keeps
its own form of "stop": the traffic model a standing body just beyond the line, the occlusion
model a cost on its front passing the line.
"""

from __future__ import annotations


def must_stop(room: float, speed: float, state: float, brake: float) -> bool:
    """Whether a stop line ``room`` [m] ahead of the ego's front whose light shows ``state`` (1
    red, 0.5 amber, 0 green) stops the ego at ``speed`` [m/s] under the braking bound ``brake``
    [m/s^2, > 0]: red while v² / brake <= 2 room, amber while v² / (brake / 2) <= 2 room."""
    bound = brake if state >= 1.0 else 0.5 * brake
    return not (state < 0.5 or room <= 0.0 or max(speed, 0.0) ** 2 / bound > 2.0 * room)


__all__ = ["must_stop"]

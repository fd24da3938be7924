"""Traffic lights on the ego's route in SUMO: the stop lines ahead and what their lights show.

Both SUMO worlds that drive a route through lights use this: the traffic model's
(:mod:`aif_traffic.adapters.sumo_traffic`, positions the route frame's s) and Scenario 1's
(:class:`~aif_traffic.adapters.sumo.SumoOcclusionWorld`, positions its road frame's x: s on a
route off +x, SUMO's x along it).  A stop line is a :class:`~aif_traffic.adapters.sumo_route.StopLine`
(the end of the lane whose connection a light controls, the light's id and the connection's link
index); its state is read each step with ``trafficlight.getRedYellowGreenState``.  A step in
which the ego's front crosses a line whose light was red when the step began is a red light run
(:class:`RedLightRuns`: the CSV's ``red_light``, the metric ``red_lights``), counted the same way
in both worlds.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Iterable

from aif_traffic.scenario import EGO_LENGTH

# SUMO's link states: red and red-yellow (about to turn green) stop, amber stops when it still can
LIGHT_STATE = {"r": 1.0, "u": 1.0, "y": 0.5, "Y": 0.5}


def light_states(traci, lines: Iterable, s: float, reach: float) -> list[tuple[float, float]]:
    """(position of the stop line [m], state) of the ``lines`` whose position lies ahead of the
    ego's rear and within ``reach`` [m] of its centre ``s`` [m]: LIGHT_STATE of the line's link,
    1 red, 0.5 amber, 0 otherwise (green, off, a link index the light does not have)."""
    rows = []
    for line in lines:
        if s - EGO_LENGTH / 2.0 < line.s <= s + reach:
            state = traci.trafficlight.getRedYellowGreenState(line.tls)
            rows.append((line.s, LIGHT_STATE.get(state[line.link] if line.link < len(state) else "", 0.0)))
    return rows


def runs_red(lights: Iterable[tuple[float, float]], front0: float, front1: float) -> bool:
    """Whether the ego's front, moving from ``front0`` to ``front1`` [m] in a step, crossed a stop
    line of ``lights`` (:func:`light_states` at the step's start) that was red."""
    return any(front0 <= line < front1 for line, state in lights if state >= 1.0)


@dataclass
class RedLightRuns:
    """The ego's red light runs in a SUMO world's run: whether its front crossed the stop line of
    a red light in the last step (``last``: that step's ``GroundTruth.red_light``) and in how many
    steps so far (``count``)."""

    last: bool = False
    count: int = 0

    def step(self, lights: Iterable[tuple[float, float]], centre0: float, centre1: float) -> bool:
        """Take in one step of the ego, its centre moving from ``centre0`` to ``centre1`` [m along
        the lights' axis: the road frame's x, or the route's s] past ``lights`` (:func:`light_states`
        at the step's start): whether its front (``EGO_LENGTH / 2`` ahead) ran a red (:func:`runs_red`)."""
        self.last = runs_red(lights, centre0 + EGO_LENGTH / 2.0, centre1 + EGO_LENGTH / 2.0)
        self.count += int(self.last)
        return self.last


__all__ = ["LIGHT_STATE", "RedLightRuns", "light_states", "runs_red"]

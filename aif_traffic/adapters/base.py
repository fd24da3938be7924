"""The World protocol: a simulator behind a narrow interface, stepped at 5 Hz in the road frame."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

from aif_traffic.records import Action, Observation
from aif_traffic.scenario import Scenario


class World(Protocol):
    """A world the driver acts in.  Observations come from the world's own sensor model."""

    backend: str
    dt: float  # [s], 0.2

    def reset(self, seed: int) -> Observation:
        """Build the scene and return the first observation."""

    def step(self, action: Action) -> Observation:
        """Apply one 0.2 s action and return the next observation."""

    def ground_truth(self) -> dict[str, float]:
        """What the world knows and the driver may not (for metrics only)."""

    def version(self) -> str:
        """The simulator's name and version, for the run's sidecar."""

    def close(self) -> None:
        """Release the simulator."""


@dataclass(frozen=True)
class WorldCheck:
    """What checking a world's inputs without starting it found (``aif-traffic validate``).

    scenario: the scenario as the world runs it (with ``world.pedestrian_sites = "from_crossings"``
    its sites are those the SUMO world takes from the net); warnings: one line each; axes: the
    names of the road frame's coordinates the sites are in: ("x", "y"), or ("s", "r") on a SUMO
    route's lane frame (along the route, left of it)."""

    scenario: Scenario
    warnings: tuple[str, ...] = ()
    axes: tuple[str, str] = ("x", "y")

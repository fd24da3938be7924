"""The World protocol: a simulator behind a narrow interface, stepped at 5 Hz in the road frame."""

from __future__ import annotations

from typing import Protocol

from aif_traffic.records import Action, Observation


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

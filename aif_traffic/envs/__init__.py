"""Our highway-env scenarios, registered as gymnasium environments on ``import aif_traffic``."""

from gymnasium.envs.registration import register, registry

ENV_IDS = {
    "aif_traffic/OccludedPedestrian-v0": "aif_traffic.envs.occluded_pedestrian:OccludedPedestrianEnv",
    "aif_traffic/GazeLane-v0": "aif_traffic.envs.gaze_lane:GazeLaneEnv",
}


def register_envs() -> None:
    """Register every env id by string entry point (idempotent; importing costs nothing)."""
    for env_id, entry_point in ENV_IDS.items():
        if env_id not in registry:
            register(id=env_id, entry_point=entry_point)

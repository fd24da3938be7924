"""Our highway-env scenarios, registered as gymnasium environments on ``import aif_traffic``.

Each model kind with an env has two ids (:mod:`aif_traffic.kinds`): ``aif_traffic/<Name>-v0`` and its
normalised variant ``aif_traffic/<Name>Normalized-v0``; their entry points
(:mod:`aif_traffic.adapters.registered`) take ``scenario=`` (a shipped name or a path) or ``config=``.
"""

from gymnasium.envs.registration import register, registry

from aif_traffic.kinds import KINDS

ENV_IDS = {  # one of our highway-env scenarios per model kind, and its normalised variant
    **{k.env_id: k.env_entry_point for k in KINDS.values() if k.env_id},
    **{k.env_normalized_id: k.env_normalized_entry_point for k in KINDS.values() if k.env_normalized_id},
}


def register_envs() -> None:
    """Register every env id by string entry point (idempotent; importing costs nothing)."""
    for env_id, entry_point in ENV_IDS.items():
        if env_id not in registry:
            register(id=env_id, entry_point=entry_point)

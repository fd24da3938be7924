"""aif_traffic: an active-inference driver (Engström et al.) for highway-env and SUMO."""

from aif_traffic.envs import register_envs

register_envs()

__version__ = "0.1.0"

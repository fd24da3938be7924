"""Worlds behind the :class:`~aif_traffic.adapters.base.World` protocol, one per backend."""

from __future__ import annotations

from aif_traffic.adapters.base import World, WorldCheck
from aif_traffic.scenario import Scenario, ScenarioError


def _highway(scenario: Scenario, env=None, sumo_run=None) -> World:
    from aif_traffic.kinds import kind_of

    world = kind_of(scenario.model).load("highway_world")
    return world(scenario, env=env) if env is not None else world(scenario)


def _sumo_world_class(scenario: Scenario):
    from aif_traffic.extras import require
    from aif_traffic.kinds import kind_of

    kind = kind_of(scenario.model)
    if not kind.sumo:
        raise ScenarioError(scenario.source, "world.backend", f"the highway backend (the {scenario.model} model has "
                            "no SUMO world yet)", "sumo")
    if scenario.world.lane_sections:
        raise ScenarioError(scenario.source, "world.lane_sections", "the highway backend for lane sections (the SUMO "
                            "lane has one width)", found="--backend sumo")
    require("sumo")  # one line naming the extra to install
    return kind.load("sumo")


def _sumo(scenario: Scenario, env=None, sumo_run=None) -> World:
    return _sumo_world_class(scenario)(scenario, run=sumo_run)


BACKENDS = {"highway": _highway, "sumo": _sumo}


def _check_backend(scenario: Scenario, name: str) -> None:
    """The backend by name exists, and takes what the scenario reads from the simulation (with
    ``--backend highway`` over a SUMO scenario: its sites from the net's crossings, its occluders
    from SUMO's vehicles), in one line each."""
    if name not in BACKENDS:
        raise ScenarioError(scenario.source, "world.backend", "one of " + ", ".join(repr(b) for b in BACKENDS), name)
    if name != "sumo" and scenario.world.pedestrian_sites_from_crossings:
        raise ScenarioError(scenario.source, "world.pedestrian_sites", 'sites ("from_crossings" needs the sumo '
                            "backend: the sites are taken from a SUMO net's crossings)", found=f"--backend {name}")
    if name != "sumo" and scenario.world.occluders_from_simulation:
        raise ScenarioError(scenario.source, "world.occluders", 'boxes ("from_simulation" needs the sumo backend: '
                            "the occluders are SUMO's stopped vehicles)", found=f"--backend {name}")


def check_world(scenario: Scenario, backend: str | None = None) -> WorldCheck:
    """Check what the world of ``scenario`` on ``backend`` reads besides the scenario file, without
    starting it (SUMO: the configuration's files and the ego's route against the network, and the
    configuration's options read by the installed SUMO, :func:`sumo_options.check_config_options`).
    Raises :class:`ScenarioError` on the first problem; returns the scenario as the world runs it
    (``world.pedestrian_sites = "from_crossings"``: the sites it takes from the net, by the world's
    own code) and the warnings, one line each (:class:`~aif_traffic.adapters.base.WorldCheck`)."""
    name = backend or scenario.world.backend
    _check_backend(scenario, name)
    if name != "sumo":
        return WorldCheck(scenario)
    from aif_traffic.adapters.sumo_net import find_config
    from aif_traffic.adapters.sumo_options import check_config_options

    world = _sumo_world_class(scenario)
    checked = world.check(scenario)
    check_config_options(find_config(scenario, world.default_config))  # the .sumocfg's options, read by SUMO itself
    return checked


def check_run(scenario: Scenario, backend: str | None = None, sumo_run=None) -> None:
    """Refuse, in one line, a :class:`~aif_traffic.adapters.sumo_options.SumoRun` asking for what
    only SUMO gives (``fcd``, ``gui``) on the highway backend, and ``gui`` where there is no display
    (before anything runs or is written)."""
    name = backend or scenario.world.backend
    if sumo_run is None:
        return
    why = {"--fcd": "SUMO writes the fcd-output", "--gui": "sumo-gui shows SUMO's runs; --render saves highway-env's "
           "own frames"}
    for flag, wanted in (("--fcd", sumo_run.fcd), ("--gui", sumo_run.gui)):
        if wanted and name != "sumo":
            raise ScenarioError(flag, "", f"a run on the sumo backend ({why[flag]}; this run of {scenario.name} is on "
                                f"{name})")
    from aif_traffic.adapters.sumo_options import check_display

    check_display(sumo_run)


def make_world(scenario: Scenario, backend: str | None = None, env=None, sumo_run=None) -> World:
    """The world of ``scenario`` on ``backend`` (default: the scenario's ``world.backend``).

    env: a highway-env environment the user already made (``gymnasium.make("merge-v0")``), for
    the traffic model: the AIF ego takes its ego's place.  sumo_run: a SUMO world's
    :class:`~aif_traffic.adapters.sumo_options.SumoRun` (its output folder, ``--fcd``, ``--gui``),
    checked by :func:`check_run`."""
    name = backend or scenario.world.backend
    _check_backend(scenario, name)
    if env is not None and (name != "highway" or scenario.model != "traffic"):
        raise ScenarioError(scenario.source, "model", "the traffic model on the highway backend for a given env",
                            scenario.model)
    check_run(scenario, name, sumo_run)
    return BACKENDS[name](scenario, env, sumo_run)


__all__ = ["BACKENDS", "World", "WorldCheck", "check_run", "check_world", "make_world"]

"""One record per kind of generative model, read by every layer.

A scenario names its model kind (``model = "occlusion"``).  Everything that differs by kind lives
in its :class:`ModelKind`: the generative model, the highway-env binding and env id, the SUMO
world, the summary metrics, the entropy estimators it supports, the scenario defaults of that kind,
the sizes the planner's memory budget counts, what the animation draws and what the benchmark
times.  Adding a kind means adding one record here.

The record holds *entry points* (``"module:attribute"``, as gymnasium's registry does) rather than
the objects, so this module imports nothing of the package: the scenario layer can read it, and
each layer loads only the part it owns (:meth:`ModelKind.load`), keeping the import arrows pointing
down.
"""

from __future__ import annotations

import importlib
from dataclasses import dataclass, field
from typing import Any


BASE_TRUTH = ("x", "y", "heading", "speed", "vx", "vy", "ax", "ay", "steering", "steering_rate", "gaze",
              "conflict", "lane_exit", "ped_gap", "collision", "contact_speed")  # records.GroundTruth fields


@dataclass(frozen=True)
class ModelKind:
    """What one kind of generative model brings to every layer."""

    name: str
    description: str
    model: str  # entry point of the generative model class: Model(scenario)
    highway: str  # entry point of the adapters.highway.EnvBinding that runs it on highway-env
    env_id: str  # gymnasium id of our highway-env scenario of this kind
    env_entry_point: str  # its factory (adapters.registered: scenario= or config=, TimeLimit from the duration)
    sumo: str  # entry point of the adapters.sumo world class
    metrics: str  # entry point of the summary-metrics function (rows, scenario) -> dict
    estimators: tuple[str, ...]  # planner.epistemic values it supports
    needs_sites: bool = False  # at least one world.pedestrian_sites entry
    defaults: dict[str, dict[str, Any]] = field(default_factory=dict)  # raw scenario defaults of the kind
    state_dims: tuple[int, int] = (0, 0)  # (fixed, per pedestrian site): budget's state_dim
    observation_dims: tuple[int, int] = (0, 0)  # (fixed, per site): budget's observation_dim
    view: str = "sites"  # what the animation draws: "sites" (occluders, sites, lines of sight) or "lane_belief"
    belief_panel: tuple[str, str] = ("p_pedestrian", "P(pedestrian)")  # (CSV column, label) of its belief panel
    bench_scenario: str = ""  # shipped scenario the benchmark times
    bench_estimators: tuple[str, ...] = ()
    profiles: dict = field(default_factory=dict)  # per profile name, this kind's values of it (before `defaults`)
    bench_reference: str = ""  # a shipped scenario whose estimator variants are timed instead (the paper's profile)
    bench_decisions: int | None = None  # decisions timed (None: the whole episode)
    highway_world: str = "aif_traffic.adapters.highway:HighwayWorld"  # entry point of its highway-env world
    env_normalized_id: str = ""  # gymnasium id of its normalised variant (actions in [-1, 1], a discrete gaze)
    env_normalized_entry_point: str = ""
    truth_columns: tuple[str, ...] = BASE_TRUTH  # the GroundTruth fields its CSV carries
    sumo_truth_columns: tuple[str, ...] = ()  # the GroundTruth fields its SUMO world's CSV adds to those

    def load(self, part: str) -> Any:
        """The object behind one of the entry points (``kind.load("model")``)."""
        module, _, attribute = getattr(self, part).partition(":")
        return getattr(importlib.import_module(module), attribute)

    def dims(self, sites: int) -> tuple[int, int]:
        """(state_dim, observation_dim) of a scenario with ``sites`` pedestrian sites."""
        return self.state_dims[0] + self.state_dims[1] * sites, self.observation_dims[0] + self.observation_dims[1] * sites

    def truth_columns_on(self, backend: str) -> tuple[str, ...]:
        """The GroundTruth fields the CSV of a run on ``backend`` ("highway" | "sumo") carries."""
        return self.truth_columns + (self.sumo_truth_columns if backend == "sumo" else ())


OCCLUSION = ModelKind(
    name="occlusion",
    description="Scenario 1: passing occluders that may hide pedestrians (the paper's Table 1)",
    model="aif_traffic.models.occlusion:OcclusionModel",
    highway="aif_traffic.adapters.highway:OCCLUSION_BINDING",
    env_id="aif_traffic/OccludedPedestrian-v0",
    env_entry_point="aif_traffic.adapters.registered:occluded_pedestrian",
    env_normalized_id="aif_traffic/OccludedPedestrianNormalized-v0",
    env_normalized_entry_point="aif_traffic.adapters.registered:occluded_pedestrian_normalized",
    sumo="aif_traffic.adapters.sumo:SumoOcclusionWorld",
    metrics="aif_traffic.metrics:occlusion_metrics",
    estimators=("kde", "exact"),
    needs_sites=True,
    state_dims=(6, 3),
    observation_dims=(1, 3),
    view="sites",
    belief_panel=("p_pedestrian", "P(pedestrian)"),
    bench_scenario="occlusion_1c.toml",
    bench_estimators=("kde", "exact"),
    sumo_truth_columns=("red_light",),  # SUMO's routes have traffic lights; highway-env's road has none
)

TIMESHARING = ModelKind(
    name="timesharing",
    description="Scenario 2: visual time sharing on a lane seen only while the gaze is on the road (Table 4)",
    model="aif_traffic.models.timesharing:TimesharingModel",
    highway="aif_traffic.adapters.highway:TIMESHARING_BINDING",
    env_id="aif_traffic/GazeLane-v0",
    env_entry_point="aif_traffic.adapters.registered:gaze_lane",
    env_normalized_id="aif_traffic/GazeLaneNormalized-v0",
    env_normalized_entry_point="aif_traffic.adapters.registered:gaze_lane_normalized",
    sumo="aif_traffic.adapters.sumo:SumoGazeWorld",
    metrics="aif_traffic.metrics:timesharing_metrics",
    estimators=("gaussian", "kde"),
    # a file of this kind that sets only the model, the lane width and the gaze preference drives exactly
    # like timesharing_glance.toml minus what it sets: the glance time course, task-driven (issue 15:
    # docs/calibration.md, "Scenario 2: the task-driven glance"); profile = "paper" gives the paper's forms
    defaults={"planner": {"particles": 32, "epistemic": "gaussian", "lateral_prediction": "belief"},
              "world": {"steering_noise": 0.003, "glance_noise": [0.05, 0.005]},
              "preferences": {"lane_keeping_scored": "states", "lane_keeping": "gaussian",
                              "steering_rate": {"mean": 0.0, "std": 0.015}, "speed": {"mean": 10.0, "std": 2.0}}},
    profiles={"paper": {"preferences": {"speed": {"mean": 10.0, "std": 1.0}}}},  # Table 4's speed preference
    state_dims=(9, 0),
    observation_dims=(2, 0),
    view="lane_belief",
    belief_panel=("gaze", "gaze (1 on road)"),
    bench_scenario="timesharing_glance.toml",  # the kind's defaults
    bench_estimators=("gaussian", "kde"),  # of the paper's profile: the default's information is the belief course's
    bench_reference="timesharing_vts.toml",
    bench_decisions=60,  # 12 s of a time-sharing run: glances on and off
)

TRAFFIC = ModelKind(
    name="traffic",
    description="The ego among other road users in highway-env's own environments or SUMO's traffic, in its route's lane frame",
    model="aif_traffic.models.traffic:TrafficModel",
    highway="",
    env_id="",
    env_entry_point="",
    sumo="aif_traffic.adapters.sumo_traffic:SumoTrafficWorld",
    metrics="aif_traffic.metrics:traffic_metrics",
    estimators=("exact",),
    # seen road users are observed exactly; the particles differ only in the hidden-vehicle hypothesis and, per
    # pedestrian site, in whether a pedestrian stands there and whether it crosses (2 x 3^K distinct)
    defaults={"belief": {"particles": 100, "p_pedestrian": 0.0}, "planner": {"particles": 16, "epistemic": "exact"},
              "world": {"lane_width": 4.0, "env": "highway-v0"},
              # a collision's size grows with the relative speed up to highway speeds (10 m/s saturates
              # every rear-end at speed: no slope left to brake along)
              # the preferred speed's mean is the road's speed limit unless the file sets preferences.speed;
              # its spread is wider than Scenario 1's: at highway speeds 1 m/s makes every slow-down cost
              # hundreds of nats per step, and the driver creeps up to a stopped car
              "preferences": {"acceleration": {"mean": 0.0, "std": 1.0}, "conflict_speed": 30.0,
                              "speed": {"mean": 30.0, "std": 3.0}}},
    state_dims=(6 + 11 * 16 + 1, 6),  # per pedestrian site: present, crosses, x, y, vx, vy
    observation_dims=(1, 3),  # per site: in sight, the pedestrian's x, y
    view="traffic",
    belief_panel=("lead_gap", "gap to the lead vehicle [m]"),
    bench_scenario="traffic/highway.toml",
    bench_estimators=("exact",),
    highway_world="aif_traffic.adapters.highway_traffic:TrafficWorld",
    truth_columns=BASE_TRUTH + ("lead_gap", "lead_speed", "collided_with", "s", "r", "lane_centre", "red_light"),
    sumo_truth_columns=("arrived",),  # SUMO's ego leaves the net at its route's end; highway-env's drives on
)

KINDS: dict[str, ModelKind] = {k.name: k for k in (OCCLUSION, TIMESHARING, TRAFFIC)}


def kind_of(name: str) -> ModelKind:
    """The record of a model kind by name (KeyError naming the known ones otherwise)."""
    try:
        return KINDS[name]
    except KeyError:
        raise KeyError(f"unknown model kind {name!r}; known: {', '.join(KINDS)}") from None

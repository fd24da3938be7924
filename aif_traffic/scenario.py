"""Scenario files (TOML, read with ``tomllib``) validated into typed dataclasses.

Every error names the file, the key (``world.occluders[1].width``) and what was expected, and is
raised as :class:`ScenarioError`; the CLI prints it on one line and exits with status 2.
``--set KEY=VALUE`` overrides are applied to the raw table before validation, so they pass the
same checks.  Files are data only: TOML, no code.
"""

from __future__ import annotations

import copy
import dataclasses
import math
import os
import re
import stat
import tomllib
import types
import typing
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

import numpy as np

from aif_traffic import geometry
from aif_traffic.kinds import KINDS

DT = 0.2  # the driver's and the worlds' step [s] (5 Hz)
EGO_LENGTH = 5.0  # footprint used to check the start against occluders [m]
EGO_WIDTH = 2.0  # [m]


STREET_ENV = KINDS["occlusion"].env_id  # Scenario 1's street, also a world for the traffic model

MAX_FILE_BYTES = 1 << 20  # a scenario file is read up to this size [bytes]
MAX_NESTING = 32  # tables and arrays nested deeper than this are refused
NAME_PATTERN = re.compile(r"[A-Za-z0-9_.-]{1,100}")  # a safe file-name stem (the output folder)


class ScenarioError(ValueError):
    """A scenario file or override that cannot be used.

    Picklable (it crosses process pools and Dask): :meth:`__reduce__` rebuilds it from its parts.
    """

    def __init__(self, source: str, key: str, expected: str, got: Any = dataclasses.MISSING, found: str = ""):
        self.source, self.key, self.expected, self.got, self.found = source, key, expected, got, found
        got_text = f", found {found}" if found else ("" if got is dataclasses.MISSING else f", got {_short(got)}")
        where = f"{key if key.isprintable() else repr(key)}: " if key else ""
        super().__init__(f"{source}: {where}expected {expected}{got_text}".replace("\n", " "))  # always one line

    def __reduce__(self):
        got = _Missing() if self.got is dataclasses.MISSING else self.got
        return (self.__class__, (self.source, self.key, self.expected, got, self.found))


class _Missing:
    """Stands in for ``dataclasses.MISSING`` across pickling (that sentinel is not picklable as itself)."""

    def __reduce__(self):
        return (_missing, ())


def _missing():
    return dataclasses.MISSING


def _short(value: Any, limit: int = 120) -> str:
    """``repr(value)`` cut to ``limit`` characters, so that a huge value keeps the error one short line."""
    text = repr(value)
    return text if len(text) <= limit else text[: limit - 3] + "..."


def spec(default: Any = dataclasses.MISSING, *, lo: float | None = None, hi: float | None = None,
         lo_open: bool = False, hi_open: bool = False, unit: str = "", doc: str = "", factory=None):
    """A dataclass field with its range, unit and documentation (used by the validator)."""
    meta = {"lo": lo, "hi": hi, "lo_open": lo_open, "hi_open": hi_open, "unit": unit, "doc": doc}
    if factory is not None:
        return field(default_factory=factory, metadata=meta)
    return field(default=default, metadata=meta)


@dataclass(frozen=True)
class Occluder:
    """A box in the road frame that blocks the line of sight (a parked bus, a truck)."""

    x: float = spec(doc="centre along the road", unit="m")
    y: float = spec(doc="centre across the road, + left", unit="m")
    length: float = spec(lo=0.0, lo_open=True, unit="m", doc="extent along its heading")
    width: float = spec(lo=0.0, lo_open=True, unit="m", doc="extent across its heading")
    heading: float = spec(0.0, lo=-math.pi, hi=math.pi, unit="rad", doc="counter-clockwise from the road axis")

    def box(self) -> geometry.Box:
        return geometry.Box(self.x, self.y, self.length, self.width, self.heading)


@dataclass(frozen=True)
class PedestrianSite:
    """A place a hidden pedestrian may step out from."""

    x: float = spec(unit="m")
    y: float = spec(unit="m", doc="kerb side: < 0 right of the lane, > 0 left")
    present: bool = spec(False, doc="ground truth of this run: a pedestrian is really there")


@dataclass(frozen=True)
class PedestrianMotion:
    """How a real pedestrian behaves in the world (not in the driver's model)."""

    speed: float = spec(1.4, lo=0.0, lo_open=True, unit="m/s", doc="walking speed across the road")
    trigger_distance: float = spec(20.0, lo=0.0, unit="m", doc="starts walking when the ego is this close (along x)")
    clear_margin: float = spec(0.5, lo=0.0, unit="m", doc="has cleared the lane this far beyond its far edge")


@dataclass(frozen=True)
class RoadVehicle:
    """Another vehicle placed in a traffic world at the start (a lead car ahead of the ego)."""

    x: float = spec(unit="m", doc="centre along the road at the start")
    y: float = spec(0.0, unit="m", doc="centre across the road, + left (0: the centre of the ego's lane)")
    speed: float = spec(10.0, lo=0.0, hi=100.0, unit="m/s", doc="speed at the start (and the IDM's target speed)")
    length: float = spec(5.0, lo=0.0, lo_open=True, hi=30.0, unit="m")
    width: float = spec(2.0, lo=0.0, lo_open=True, hi=5.0, unit="m")
    behaviour: Literal["idm", "constant"] = spec("idm", doc="idm: highway-env's IDMVehicle keeping its lane (it "
                                                 "brakes for anything within 1 m of its lane, a pedestrian waiting "
                                                 "at the kerb included); constant: highway-env's Vehicle holding its "
                                                 "speed and heading")


@dataclass(frozen=True)
class LaneSection:
    """A stretch of the lane with its own width (timesharing, highway backend): the lane stays
    centred on y = 0 and its edges step at ``from_x`` and ``to_x`` (a narrowing for a stretch
    of visual demand, or a widening)."""

    from_x: float = spec(unit="m", doc="where the section starts along the road (its width holds from here)")
    to_x: float = spec(unit="m", doc="where it ends (the lane's own width again from here)")
    width: float = spec(lo=0.0, lo_open=True, hi=20.0, unit="m", doc="the lane's width inside the section")
    taper: float = spec(0.0, lo=0.0, hi=1000.0, unit="m", doc="over the section's first and last this many metres "
                        "the width changes linearly between world.lane_width and its own (0: the edges step)")


@dataclass(frozen=True)
class World:
    backend: Literal["highway", "sumo"] = spec("highway")
    lane_width: float = spec(3.0, lo=0.0, lo_open=True, unit="m")
    lane_sections: list[LaneSection] = spec(factory=list, doc="timesharing (highway backend): stretches of the "
                                            "lane with their own width, in order along x and not overlapping "
                                            "(world.lane_width elsewhere)")
    speed_limit: float = spec(10.0, lo=0.0, lo_open=True, hi=100.0, unit="m/s")
    sumo_config: str = spec("", doc="SUMO configuration for the sumo backend")
    sumo_warmup: float = spec(0.0, lo=0.0, hi=600.0, unit="s", doc="SUMO runs this long before the ego enters "
                              "(background traffic fills the street, buses reach their stops)")
    sumo_options: list[str] = spec(factory=list, doc="SUMO: extra command-line options for sumo, as tokens "
                                   '(["--tripinfo-output", "trips.xml", "--time-to-teleport", "-1"]); output files '
                                   "are relative to the run's folder and written beside its CSV as <stem>.<name> "
                                   "(aif_traffic.adapters.sumo_options)")
    steering_noise: float = spec(0.003, lo=0.0, hi=1.0, unit="rad/s", doc="white noise on the steering rate (timesharing; "
                                 "the paper's 0.001 in the paper profile)")
    glance_noise: tuple[float, float] = spec((0.05, 0.005), doc="[m, rad] timesharing: σ_∞ of an on-road look at y and θ "
                                             "after a long dwell (aif_traffic.models.glance); [0, 0]: the paper's exact look")
    glance_acquisition: float = spec(0.5, lo=0.0, lo_open=True, hi=10.0, unit="s", doc="timesharing: τ_a, the dwell "
                                     "over which a look's noise falls, σ(τ) = σ_∞ (1 + (τ_a/τ)²)")
    occluders: list[Occluder] = spec(factory=list, doc='boxes, or "from_simulation" (SUMO: stopped and parked '
                                      'vehicles at the start)')
    pedestrian_sites: list[PedestrianSite] = spec(factory=list, doc='sites, or "from_crossings" (SUMO, occlusion '
                                                  "model: one site per crossing of the net over the ego's route, "
                                                  "ahead of its start, at the crossing's end on the right of the "
                                                  "route, no pedestrian present)")
    pedestrian: PedestrianMotion = spec(factory=PedestrianMotion)
    env: str = spec("", doc="traffic model: the id of one of highway-env's own environments (highway-v0, "
                    "merge-v0, two-way-v0, roundabout-v0, intersection-v0) whose traffic the ego drives in, or "
                    "aif_traffic/OccludedPedestrian-v0: Scenario 1's street with its occluders and pedestrian sites")
    env_config: dict = spec(factory=dict, doc="traffic model: a table passed to the highway-env environment's "
                            "configure() (lanes_count, vehicles_count, ...)")
    vehicles: list[RoadVehicle] = spec(factory=list, doc="traffic model on Scenario 1's street "
                                       "(env = aif_traffic/OccludedPedestrian-v0): vehicles placed at the start beside "
                                       "the ego (a lead car), heading along the road")
    occluders_from_simulation: bool = field(default=False, metadata={"internal": True})  # set by the string
    pedestrian_sites_from_crossings: bool = field(default=False, metadata={"internal": True})  # set by the string

    def section_rows(self) -> tuple[tuple[float, float, float, float], ...]:
        """The lane sections as ``(from_x, to_x, width, taper)`` rows [m] (:func:`geometry.lane_half_width`)."""
        return tuple((sec.from_x, sec.to_x, sec.width, sec.taper) for sec in self.lane_sections)


@dataclass(frozen=True)
class Ego:
    x: float = spec(0.0, unit="m")
    y: float = spec(0.0, unit="m")
    speed: float = spec(10.0, lo=0.0, hi=100.0, unit="m/s")
    lateral: bool = spec(True, doc="false: straight only (sims 1a, 1b)")
    route: str = spec("", doc='SUMO: the id of a route the ego drives, defined in the configuration\'s route or '
                      'additional files; "" and no ego.edges: the route "east" (the shipped networks)')
    edges: list[str] = spec(factory=list, doc="SUMO: the ego's route as the network's edge ids, in driving order "
                            "(instead of ego.route)")
    depart_pos: float | None = spec(None, lo=0.0, hi=1e6, unit="m", doc="SUMO: the ego's front bumper along its "
                                    "route's first edge at the start (SUMO's departPos); set, it places the ego "
                                    "instead of ego.x")
    depart_speed: float | None = spec(None, lo=0.0, hi=100.0, unit="m/s", doc="SUMO: the ego's speed at the start "
                                      "(SUMO's departSpeed); set, it is used instead of ego.speed")


@dataclass(frozen=True)
class Belief:
    particles: int = spec(1000, lo=1, hi=1_000_000, doc="N, belief particles")
    p_pedestrian: float = spec(0.2, lo=0.0, hi=1.0, doc="prior probability of a hidden pedestrian per site")
    p_hidden_vehicle: float = spec(0.1, lo=0.0, hi=1.0, doc="traffic model: prior probability of a car just out of "
                                   "sight in each oncoming lane")
    p_crossing: float = spec(0.5, lo=0.0, hi=1.0, doc="traffic model: probability that a pedestrian at a site "
                             "(hidden, or seen standing) steps out and crosses now rather than waits at the kerb")


@dataclass(frozen=True)
class GaussianPreference:
    mean: float = spec()
    std: float = spec(lo=0.0, lo_open=True)


@dataclass(frozen=True)
class Preferences:
    speed: GaussianPreference = spec(factory=lambda: GaussianPreference(10.0, 1.0))
    acceleration: GaussianPreference = spec(factory=lambda: GaussianPreference(0.0, 0.5))
    steering_rate: GaussianPreference = spec(factory=lambda: GaussianPreference(0.0, 0.005))
    gaze_on_road: float = spec(-7.0, lo=-1000.0, hi=0.0, doc="log P(on-road glance); 0 = never look away")
    lane_keeping: Literal["triangular", "gaussian"] = spec("triangular", doc="timesharing: the preferred lateral "
                                                          "position: triangular over the lane (Table 4) or a Gaussian "
                                                          "about its centre whose std is lane_keeping_spread times the "
                                                          "lane's local width (a narrower lane is kept more tightly)")
    lane_keeping_spread: float = spec(0.125, lo=0.0, lo_open=True, hi=1.0, doc="timesharing, lane_keeping = "
                                      "\"gaussian\": the preferred lateral position's std as a share of the lane's width")
    safe_distance: float = spec(2.0, lo=0.0, lo_open=True, unit="m", doc="a pedestrian in the ego's path closer than "
                                "this along the road is a conflict (measured as safe_distance_from says)")
    safe_distance_from: Literal["body", "centre"] = spec("body", doc="body: from the ego's front and rear bumpers "
                                                         "(EGO_LENGTH / 2 from its centre); centre: from its centre, "
                                                         "the paper's point mass")
    conflict: float = spec(-10000.0, hi=0.0, hi_open=True, doc="log-penalty of a conflict event (graded: at the "
                           "reference speed and at the first step)")
    conflict_cost: Literal["graded", "event"] = spec("graded", doc="graded: the penalty grows with the kinetic energy "
                                                     "at the conflict and shrinks with its lateness; event: the "
                                                     "paper's fixed penalty for any conflict")
    conflict_floor: float = spec(0.5, lo=0.0, hi=1.0, lo_open=True, doc="graded: share of the penalty kept for a "
                                 "conflict at zero speed")
    conflict_speed: float = spec(10.0, lo=0.0, lo_open=True, unit="m/s", doc="graded: the speed at which a conflict "
                                 "costs the full penalty (faster ones cost no more)")
    conflict_lateness: float = spec(0.25, lo=0.0, hi=1.0, hi_open=True, doc="graded: share of the penalty a conflict "
                                    "at the horizon's end is spared, in proportion to its step")
    lane_exit: float = spec(-1000.0, hi=0.0, hi_open=True, doc="log-penalty per step outside the lane")
    speed_from_road: bool = field(default=False, metadata={"internal": True})  # traffic: no speed set in the file
    time_headway: float = spec(1.5, lo=0.0, hi=10.0, unit="s", doc="traffic model: the shortest time gap to a "
                               "vehicle ahead in the ego's lane it prefers")
    headway_std: float = spec(0.15, lo=0.0, lo_open=True, hi=10.0, unit="s", doc="traffic model: how sharply a "
                              "shorter time gap is dispreferred (a Gaussian half-width)")
    junction_dwell: float = spec(-10.0, hi=0.0, doc="traffic model: log-preference per step standing with the ego's "
                                 "body in a conflict zone of its route (a junction's box, a roundabout's entry, where "
                                 "other roads' lanes cross or merge; in proportion below 5 m/s): the driver waits "
                                 "before a junction rather than in it")
    curve_acceleration_std: float = spec(2.0, lo=0.0, lo_open=True, hi=20.0, unit="m/s^2", doc="traffic model: "
                                         "the spread of the lateral acceleration v^2 kappa a driver accepts in a curve "
                                         "of its route (a zero-mean Gaussian: it sets how much the driver slows for a bend)")
    lane_keeping_scored: Literal["states", "observations"] = spec("states", doc="timesharing: states: lane keeping "
                                                                  "scored at every step (a preference over the lateral "
                                                                  "position, whose constant is the same on and off road); "
                                                                  "observations: at on-road steps only (the paper)")

    @property
    def conflict_reach(self) -> float:
        """How far along the road from the ego's centre a pedestrian in its path is a conflict [m]."""
        return self.safe_distance + (EGO_LENGTH / 2.0 if self.safe_distance_from == "body" else 0.0)


@dataclass(frozen=True)
class Planner:
    horizon: float = spec(4.0, lo=DT, hi=20.0, unit="s")
    plans: int = spec(128, lo=4, hi=100_000, doc="M")
    particles: int = spec(128, lo=1, hi=100_000, doc="planning particles")
    elites: float = spec(0.1, lo=0.0, hi=1.0, lo_open=True, doc="fraction of plans refitted")
    iterations: int = spec(5, lo=1, hi=100, doc="K")
    init_std: float = spec(2.0, lo=0.0, lo_open=True, unit="m/s^2", doc="initial CEM std of the longitudinal acceleration")
    lateral_init_std: float = spec(0.5, lo=0.0, lo_open=True, unit="m/s^2", doc="initial CEM std of the lateral acceleration")
    acceleration_bounds: tuple[float, float] = spec((-6.0, 3.0), unit="m/s^2")
    lateral_acceleration_bounds: tuple[float, float] = spec((-2.0, 2.0), unit="m/s^2")
    steering_rate_bounds: tuple[float, float] = spec((-0.1, 0.1), unit="rad/s")
    steering_init_std: float = spec(0.005, lo=0.0, lo_open=True, unit="rad/s", doc="initial CEM std of the steering rate")
    gaze_init_on: float = spec(0.5, lo=0.0, hi=1.0, lo_open=True, hi_open=True, doc="initial CEM P(on-road glance)")
    observation_noise: tuple[float, float] = spec((1e-4, 1e-3), doc="[m, rad]: finest lateral position and heading "
                                                  "the driver tells apart (timesharing KDE floor and sensor noise)")
    epistemic: Literal["kde", "exact", "gaussian"] = spec("kde", doc="predictive-entropy estimator")
    lateral_prediction: Literal["belief", "rollouts"] = spec("belief", doc="timesharing: belief: the lateral spread "
                                                             "along a plan is the driver's predicted belief (Kalman "
                                                             "course over its glances; known errors get corrected) and "
                                                             "a look's information is the belief entropy it removes; "
                                                             "rollouts: the paper's open-loop particle rollouts and "
                                                             "the information of their spread")
    epistemic_weight: float = spec(1.0, lo=0.0, hi=1e6, doc="precision on the epistemic term")
    kde_null: float = spec(-1000.0, lo=-1e6, hi=1e6, doc="placeholder coordinate of a null (unseen) observation")
    kde_bandwidth_floor: float = spec(0.0, lo=0.0, doc="0: drop constant dimensions")
    noise_beta: float = spec(0.0, lo=0.0, hi=4.0, doc="CEM sampling noise ~ 1/f^beta over the horizon (0 white; iCEM uses 2)")
    compiled: bool = spec(True, doc="numba-compiled rollouts and entropies (false: the pure-numpy reference)")
    candidates: bool = spec(True, doc="structured candidate plans (hold speed, stops before each conflict zone, an "
                            "emergency stop) join CEM's samples, and the best plan evaluated is never lost: a prior "
                            "over policies")
    contingency: bool = spec(True, doc="policies branch on what the driver will see (one continuation per "
                             "distinguishable hypothesis); false: the paper's open-loop action sequences")
    max_branches: int = spec(4, lo=1, hi=16, doc="contingency: at most this many continuations per policy")
    memory_budget: float = spec(float(2 << 30), lo=1e6, hi=float(1 << 50), unit="bytes", doc="largest planner memory per decision "
                                "(estimated from the sizes, see aif_traffic.budget) before the run is refused")


@dataclass(frozen=True)
class Scenario:
    name: str = spec()
    model: Literal.__getitem__(tuple(KINDS)) = spec(doc="the kind of generative model (aif_traffic.kinds)")
    duration: float = spec(lo=DT, hi=3600.0, unit="s")
    description: str = spec("")
    profile: Literal["default", "paper", "glance"] = spec("default", doc="default: the safe driver's defaults (graded conflict "
                                                "cost from the ego's body, candidates, contingency plans); paper: the "
                                                "paper's forms for reproducing its sims; glance: the time sharing's "
                                                "glance time course (keys set in the file win)")
    seed: int = spec(0, lo=0, hi=2**32 - 1)
    world: World = spec(factory=World)
    ego: Ego = spec(factory=Ego)
    belief: Belief = spec(factory=Belief)
    preferences: Preferences = spec(factory=Preferences)
    planner: Planner = spec(factory=Planner)
    source: str = field(default="<memory>", compare=False, metadata={"internal": True})

    @property
    def steps(self) -> int:
        return int(round(self.duration / DT))

    def to_dict(self) -> dict:
        """The scenario as a table that :func:`scenario_from_dict` reads back (resolved occluders)."""
        d = dataclasses.asdict(self)
        d.pop("source")
        d["world"].pop("occluders_from_simulation")
        d["world"].pop("pedestrian_sites_from_crossings")
        d["preferences"].pop("speed_from_road")
        return d


# -- validation ------------------------------------------------------------------------------
def optional_inner(tp):
    """``X`` for a field typed ``X | None`` (a key that may be left unset), else None."""
    if typing.get_origin(tp) in (typing.Union, types.UnionType):
        args = [a for a in typing.get_args(tp) if a is not type(None)]
        if len(args) == 1:
            return args[0]
    return None


def _describe(tp) -> str:
    origin = typing.get_origin(tp)
    if optional_inner(tp) is not None:
        return _describe(optional_inner(tp))
    if origin is Literal:
        return "one of " + ", ".join(repr(a) for a in typing.get_args(tp))
    if origin is list:
        return "an array of strings" if typing.get_args(tp) == (str,) else "an array of tables"
    if origin is tuple:
        return f"an array of {len(typing.get_args(tp))} numbers"
    if dataclasses.is_dataclass(tp):
        return "a table"
    return {float: "a number", int: "an integer", bool: "true or false", str: "a string", dict: "a table"}.get(tp, str(tp))


def _range_text(meta: dict) -> str:
    lo, hi = meta.get("lo"), meta.get("hi")
    unit = f" {meta['unit']}" if meta.get("unit") else ""
    if lo is not None and hi is not None:
        return f" in {'(' if meta['lo_open'] else '['}{lo}, {hi}{')' if meta['hi_open'] else ']'}{unit}"
    if lo is not None:
        return f" {'>' if meta['lo_open'] else '>='} {lo}{unit}"
    if hi is not None:
        return f" {'<' if meta['hi_open'] else '<='} {hi}{unit}"
    return unit and f" ({unit.strip()})"


MAX_MAGNITUDE = 1e9  # no number in a scenario is larger than this in magnitude
MIN_POSITIVE = 1e-9  # a value that must be > 0 is at least this (5e-324 would overflow the preferences)


def _check_range(value: float, meta: dict, source: str, key: str, what: str) -> None:
    lo, hi = meta.get("lo"), meta.get("hi")
    bad = (lo is not None and (value < lo or (meta["lo_open"] and value == lo))) or (
        hi is not None and (value > hi or (meta["hi_open"] and value == hi))
    )
    if bad or (isinstance(value, float) and not math.isfinite(value)):
        raise ScenarioError(source, key, what + _range_text(meta), value)
    too_large = (hi is None and value > MAX_MAGNITUDE) or (lo is None and value < -MAX_MAGNITUDE)  # unless ranged
    if isinstance(value, float) and (too_large or (lo == 0.0 and meta.get("lo_open") and value < MIN_POSITIVE)):
        raise ScenarioError(source, key, f"{what}{_range_text(meta)}, between {MIN_POSITIVE:g} and {MAX_MAGNITUDE:g} "
                            "in magnitude", value)


def _convert(tp, value, meta: dict, source: str, key: str):
    inner = optional_inner(tp)
    if inner is not None:  # unset is None (a sidecar's null); TOML has no null, so a file sets a value
        return None if value is None else _convert(inner, value, meta, source, key)
    origin = typing.get_origin(tp)
    expected = _describe(tp)
    if origin is Literal:
        if value not in typing.get_args(tp):
            raise ScenarioError(source, key, expected, value)
        return value
    if dataclasses.is_dataclass(tp):
        if not isinstance(value, dict):
            raise ScenarioError(source, key, expected, value)
        return _build(tp, value, source, key + ".")
    if origin is list:
        (item,) = typing.get_args(tp)
        if not isinstance(value, list):
            raise ScenarioError(source, key, expected, value)
        return [_convert(item, v, {}, source, f"{key}[{i}]") for i, v in enumerate(value)]
    if origin is tuple:
        args = typing.get_args(tp)
        if not isinstance(value, (list, tuple)) or len(value) != len(args):
            raise ScenarioError(source, key, expected, value)
        return tuple(_convert(a, v, {}, source, f"{key}[{i}]") for i, (a, v) in enumerate(zip(args, value)))
    if tp is bool:
        if not isinstance(value, bool):
            raise ScenarioError(source, key, expected, value)
        return value
    if tp is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise ScenarioError(source, key, expected + _range_text(meta), value)
        _check_range(value, meta, source, key, expected)
        return value
    if tp is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ScenarioError(source, key, expected + _range_text(meta), value)
        value = float(value)
        _check_range(value, meta, source, key, expected)
        return value
    if tp is str:
        if not isinstance(value, str):
            raise ScenarioError(source, key, expected, value)
        return value
    if tp is dict:
        if not isinstance(value, dict):
            raise ScenarioError(source, key, "a table", value)
        return copy.deepcopy(value)
    raise TypeError(f"unsupported field type {tp!r}")


def _with_default_keys(f: dataclasses.Field, value):
    """A table given in part for a field whose default is a record (``preferences.steering_rate =
    { std = 0.02 }``) keeps the default record's other keys."""
    if not isinstance(value, dict) or f.default_factory is dataclasses.MISSING:
        return value
    base = f.default_factory()
    if not dataclasses.is_dataclass(base):
        return value
    known = {g.name for g in dataclasses.fields(base) if not g.metadata.get("internal")}
    return {**{k: v for k, v in dataclasses.asdict(base).items() if k in known}, **value}


def _build(cls, data: dict, source: str, prefix: str = ""):
    hints = typing.get_type_hints(cls)
    fields = {f.name: f for f in dataclasses.fields(cls) if not f.metadata.get("internal")}
    for key in data:
        if key not in fields:
            raise ScenarioError(source, prefix + key, "one of the known keys (" + ", ".join(fields) + ")",
                                found="an unknown key")
    kwargs = {}
    for name, f in fields.items():
        key = prefix + name
        if name in data:
            kwargs[name] = _convert(hints[name], _with_default_keys(f, data[name]), dict(f.metadata), source, key)
        elif f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING:
            raise ScenarioError(source, key, _describe(hints[name]) + " (required key missing)")
    return cls(**kwargs)


def _multiple_of_dt(value: float) -> bool:
    return abs(value / DT - round(value / DT)) < 1e-9


def _check_name(s: Scenario) -> None:
    """The name becomes a folder under --out: a safe file-name stem, never a path."""
    if not NAME_PATTERN.fullmatch(s.name) or s.name in (".", ".."):
        raise ScenarioError(s.source, "name", "a file-name stem of 1 to 100 letters, digits, '_', '-' or '.' "
                            "(not '.' or '..')", s.name)


def _check_budget(s: Scenario) -> None:
    from aif_traffic.budget import planner_memory

    need = planner_memory(s)
    if need > s.planner.memory_budget:
        pl = s.planner
        raise ScenarioError(s.source, "planner", f"sizes whose planner memory fits planner.memory_budget = "
                            f"{pl.memory_budget / 2**30:.3g} GiB (plans {pl.plans} x particles {pl.particles} x "
                            f"horizon {int(round(pl.horizon / DT))} steps needs about {need / 2**30:.3g} GiB "
                            "per decision)")


def _check_ego_route(s: Scenario) -> None:
    """ego.route or ego.edges, not both, and no empty id (the network checks them on SUMO)."""
    src, ego = s.source, s.ego
    if ego.route and ego.edges:
        raise ScenarioError(src, "ego.edges", 'either ego.route or ego.edges, not both (ego.route = '
                            f'"{ego.route}" is set)', ego.edges)
    for i, edge in enumerate(ego.edges):
        if not edge.strip() or edge != edge.strip():
            raise ScenarioError(src, f"ego.edges[{i}]", "an edge id (not empty, no surrounding spaces)", edge)
    if ego.route != ego.route.strip():
        raise ScenarioError(src, "ego.route", "a route id (no surrounding spaces)", ego.route)


def check_scenario(s: Scenario) -> None:
    """The checks across keys (name, durations, the ego's start, route keys, planner memory) that
    :func:`scenario_from_dict` runs after the keys' own; a backend that moves the ego's start
    (SUMO's ``ego.depart_pos``) runs them again on the start it resolved."""
    _check_name(s)
    _check_geometry(s)
    _check_ego_route(s)
    _check_budget(s)


def _check_lane_sections(s: Scenario) -> None:
    """Lane sections: the timesharing model on the highway backend, each ending after it starts,
    in order along x and not overlapping."""
    src, sections = s.source, s.world.lane_sections
    if not sections:
        return
    if s.model != "timesharing":
        raise ScenarioError(src, "world.lane_sections", f"no lane sections for model {s.model!r} (they are a "
                            "timesharing world's)", found=f"{len(sections)} section(s)")
    if s.world.backend != "highway":
        raise ScenarioError(src, "world.lane_sections", "the highway backend for lane sections (the SUMO lane has "
                            "one width)", found=f'world.backend = "{s.world.backend}"')
    for k, sec in enumerate(sections):
        if sec.to_x <= sec.from_x:
            raise ScenarioError(src, f"world.lane_sections[{k}].to_x", f"a number > its from_x = {sec.from_x:g} m",
                                sec.to_x)
        if 2.0 * sec.taper > sec.to_x - sec.from_x:
            raise ScenarioError(src, f"world.lane_sections[{k}].taper", f"at most half the section's length "
                                f"({(sec.to_x - sec.from_x) / 2.0:g} m: a taper at each end)", sec.taper)
        if k and sec.from_x < sections[k - 1].to_x:
            raise ScenarioError(src, f"world.lane_sections[{k}].from_x", f"a number >= world.lane_sections[{k - 1}]"
                                f".to_x = {sections[k - 1].to_x:g} m (sections in order along x, not overlapping)",
                                sec.from_x)


def _check_geometry(s: Scenario) -> None:
    src, w = s.source, s.world
    if not _multiple_of_dt(s.duration):
        raise ScenarioError(src, "duration", f"a multiple of {DT} s", s.duration)
    if not _multiple_of_dt(s.planner.horizon):
        raise ScenarioError(src, "planner.horizon", f"a multiple of {DT} s", s.planner.horizon)
    for key, (lo, hi) in (("planner.acceleration_bounds", s.planner.acceleration_bounds),
                          ("planner.lateral_acceleration_bounds", s.planner.lateral_acceleration_bounds),
                          ("planner.steering_rate_bounds", s.planner.steering_rate_bounds)):
        if not lo <= 0.0 <= hi:
            raise ScenarioError(src, key, "[low, high] with low <= 0 <= high", [lo, hi])
    _check_lane_sections(s)
    half = float(geometry.lane_half_width(s.ego.x, w.lane_width, w.section_rows()))
    if abs(s.ego.y) >= half:
        raise ScenarioError(src, "ego.y", f"a start inside the lane, |y| < {half} m", s.ego.y)
    kind = KINDS[s.model]
    if kind.needs_sites and not w.pedestrian_sites and not w.pedestrian_sites_from_crossings:
        raise ScenarioError(src, "world.pedestrian_sites", f"at least one site for the {s.model} model")
    supported = kind.estimators
    if s.planner.epistemic not in supported:
        raise ScenarioError(src, "planner.epistemic", f"one of {', '.join(map(repr, supported))} for model {s.model!r}",
                            s.planner.epistemic)
    if s.planner.epistemic == "kde" and s.planner.particles < 2:
        raise ScenarioError(src, "planner.particles", "at least 2 planning particles for the kde estimator (a density "
                            "of one sample has no entropy to reduce)", s.planner.particles)
    _check_traffic_world(s)
    reach = s.preferences.conflict_reach
    for k, site in enumerate(w.pedestrian_sites):
        if abs(site.x - s.ego.x) <= reach:
            raise ScenarioError(src, f"world.pedestrian_sites[{k}].x", f"a site more than the conflict reach "
                                f"({reach:g} m) along the road from the ego's start x = {s.ego.x:g} m (a pedestrian "
                                "there is a conflict at t = 0)", site.x)
    g = w.glance_noise
    if min(g) < 0.0 or (min(g) == 0.0 and max(g) > 0.0):
        raise ScenarioError(src, "world.glance_noise", "two numbers > 0, or [0, 0] (an exact look)", list(g))
    if s.model == "timesharing" and s.planner.lateral_prediction == "belief" and min(g) == 0.0:
        raise ScenarioError(src, "world.glance_noise", 'two numbers > 0 for planner.lateral_prediction = "belief" '
                            '(an exact look carries infinite information about a spread belief; use "rollouts")', list(g))
    if min(s.planner.observation_noise) <= 0.0:
        raise ScenarioError(src, "planner.observation_noise", "two numbers > 0", list(s.planner.observation_noise))
    if not w.occluders:
        return
    boxes = geometry.boxes_array([o.box() for o in w.occluders])
    hits = geometry.footprints_overlap_boxes(s.ego.x, s.ego.y, EGO_LENGTH, EGO_WIDTH, boxes)
    for i in np.flatnonzero(hits):
        raise ScenarioError(src, f"world.occluders[{i}]", f"an occluder clear of the ego's start footprint "
                            f"({EGO_LENGTH} x {EGO_WIDTH} m at x={s.ego.x}, y={s.ego.y})", found="an overlap")
    sites = np.array([[p.x, p.y] for p in w.pedestrian_sites]).reshape(-1, 2)
    inside = geometry.points_in_boxes(sites, boxes)
    for k, i in zip(*np.nonzero(inside)):
        raise ScenarioError(src, f"world.pedestrian_sites[{k}]", f"a site outside every occluder "
                            f"(it is inside world.occluders[{i}])", [sites[k, 0], sites[k, 1]])


def _check_traffic_world(s: Scenario) -> None:
    """world.vehicles belong to the traffic model; occluders, pedestrian sites and placed vehicles to
    a traffic world only on Scenario 1's street (highway-env's own roads have no kerbs, and their ego
    starts where the env puts it); no vehicle overlaps the ego's start footprint or an occluder."""
    src, w = s.source, s.world
    if w.vehicles and s.model != "traffic":
        raise ScenarioError(src, "world.vehicles", "no vehicles (they are placed only in the traffic model's "
                            f"worlds, not for model {s.model!r})", found=f"{len(w.vehicles)} vehicles")
    if s.model == "traffic" and w.env != STREET_ENV:
        for key, items in (("world.pedestrian_sites", w.pedestrian_sites), ("world.occluders", w.occluders),
                           ("world.vehicles", w.vehicles)):
            if items:
                raise ScenarioError(src, key, f"none unless world.env = {STREET_ENV!r} (Scenario 1's street, "
                                    "where the scenario places the ego, its kerbs and what hides them)", w.env)
    boxes = geometry.boxes_array([o.box() for o in w.occluders])
    for i, v in enumerate(w.vehicles):
        if geometry.footprints_overlap_boxes(s.ego.x, s.ego.y, EGO_LENGTH, EGO_WIDTH,
                                             geometry.body_box(v.x, v.y, v.length, v.width)).any():
            raise ScenarioError(src, f"world.vehicles[{i}]", f"a vehicle clear of the ego's start footprint "
                                f"({EGO_LENGTH} x {EGO_WIDTH} m at x={s.ego.x}, y={s.ego.y})", found="an overlap")
        if boxes.shape[0] and geometry.footprints_overlap_boxes(v.x, v.y, v.length, v.width, boxes).any():
            raise ScenarioError(src, f"world.vehicles[{i}]", "a vehicle clear of every occluder", found="an overlap")


# -- overrides ------------------------------------------------------------------------------
_PART = re.compile(r"^([A-Za-z_][A-Za-z0-9_]*)((?:\[\d+\])*)$")


def parse_value(text: str) -> Any:
    """A --set value as TOML (numbers, booleans, strings, arrays, inline tables); bare words are strings."""
    try:
        value = tomllib.loads(f"v = {text}")["v"]
    except tomllib.TOMLDecodeError:
        return text
    except RecursionError:
        raise ScenarioError("--set", "", f"a value nested at most {MAX_NESTING} levels deep", found="deeper nesting") from None
    if _depth(value) > MAX_NESTING:
        raise ScenarioError("--set", "", f"a value nested at most {MAX_NESTING} levels deep", found="deeper nesting")
    return value


def apply_override(raw: dict, assignment: str, source: str = "--set") -> None:
    """Apply ``KEY=VALUE`` (``world.occluders[0].x=35``) to a raw scenario table, in place."""
    if "=" not in assignment:
        raise ScenarioError(source, assignment, "KEY=VALUE")
    key, text = assignment.split("=", 1)
    key = key.strip()
    node: Any = raw
    parts = key.split(".")
    for n, part in enumerate(parts):
        m = _PART.match(part)
        if not m:
            raise ScenarioError(source, key, "a dotted key such as world.occluders[0].x")
        name, idx = m.group(1), [int(i) for i in re.findall(r"\d+", m.group(2))]
        last = n == len(parts) - 1
        if last and not idx:
            if not isinstance(node, dict):
                raise ScenarioError(source, key, "a key inside a table")
            node[name] = parse_value(text.strip())
            return
        if not isinstance(node, dict):
            raise ScenarioError(source, key, "a key inside a table")
        node = node.setdefault(name, {} if not idx else [])
        for j, i in enumerate(idx):
            if not isinstance(node, list) or i >= len(node):
                raise ScenarioError(source, key, f"an index into an existing array (index {i})")
            if last and j == len(idx) - 1:
                node[i] = parse_value(text.strip())
                return
            node = node[i]


# The defaults a profile changes; a key the file sets itself wins over its profile's.
PROFILES: dict[str, dict[str, dict[str, Any]]] = {
    "default": {},
    "paper": {
        "world": {"steering_noise": 0.001, "glance_noise": [0.0, 0.0]},
        "preferences": {"conflict_cost": "event", "safe_distance_from": "centre", "lane_keeping_scored": "observations",
                        "lane_keeping": "triangular", "steering_rate": {"mean": 0.0, "std": 0.005}},
        "planner": {"candidates": False, "contingency": False, "lateral_prediction": "rollouts"},
    },
    # the time-sharing kind's own defaults since issue 15 (aif_traffic.kinds): the name is kept for the
    # files that set it, and changes nothing beyond them
    "glance": {},
}


def _apply_defaults(raw: dict, defaults: dict[str, Any]) -> None:
    """Fill defaults into the raw table, in place and at every depth: a key the table sets wins, and
    a table it sets in part (``preferences.speed.mean`` alone) keeps the default's other keys."""
    for key, value in defaults.items():
        if key not in raw:
            raw[key] = copy.deepcopy(value)
        elif isinstance(value, dict) and isinstance(raw[key], dict):
            _apply_defaults(raw[key], value)


def _apply_profile(raw: dict, source: str) -> None:
    """Fill the defaults of ``raw["profile"]``, then of the model kind, into the raw table, in
    place (explicit keys win; a kind's defaults come from :mod:`aif_traffic.kinds`)."""
    name = raw.get("profile", "default")
    if not isinstance(name, str) or name not in PROFILES:
        raise ScenarioError(source, "profile", "one of " + ", ".join(repr(p) for p in PROFILES), name)
    _apply_defaults(raw, PROFILES[name])
    model = raw.get("model")
    if isinstance(model, str) and model in KINDS:  # an unknown kind is the validator's to name
        _apply_defaults(raw, KINDS[model].profiles.get(name, {}))  # the kind's own values of that profile
        _apply_defaults(raw, KINDS[model].defaults)


def scenario_from_dict(raw: dict, source: str = "<memory>", overrides: typing.Iterable[str] = ()) -> Scenario:
    """Validate a raw table (as read from TOML) into a :class:`Scenario`."""
    raw = copy.deepcopy(raw)
    for assignment in overrides:
        apply_override(raw, assignment)
    speed_set = isinstance(raw, dict) and isinstance(raw.get("preferences"), dict) and "speed" in raw["preferences"]
    if isinstance(raw, dict):
        _apply_profile(raw, source)
    world = raw.get("world")
    from_simulation = isinstance(world, dict) and world.get("occluders") == "from_simulation"
    if from_simulation:
        world["occluders"] = []
    from_crossings = isinstance(world, dict) and world.get("pedestrian_sites") == "from_crossings"
    if from_crossings:
        world["pedestrian_sites"] = []
    s = _build(Scenario, raw, source)
    if from_simulation:
        if s.world.backend != "sumo":
            raise ScenarioError(source, "world.occluders", 'boxes ("from_simulation" needs world.backend = "sumo")',
                                "from_simulation")
        s = dataclasses.replace(s, world=dataclasses.replace(s.world, occluders_from_simulation=True))
    if from_crossings:
        if s.world.backend != "sumo" or s.model != "occlusion":
            raise ScenarioError(source, "world.pedestrian_sites", 'sites ("from_crossings" needs world.backend = '
                                '"sumo" and model = "occlusion")', "from_crossings")
        s = dataclasses.replace(s, world=dataclasses.replace(s.world, pedestrian_sites_from_crossings=True))
    if s.model == "traffic" and not speed_set:  # the road's speed limit
        s = dataclasses.replace(s, preferences=dataclasses.replace(s.preferences, speed_from_road=True))
    s = dataclasses.replace(s, source=source)
    check_scenario(s)
    return s


def resolve_scenario(path: str | Path) -> Path:
    """The file a scenario argument names: an existing path, else a shipped scenario of that name
    (``occlusion_1c``, see ``aif-traffic list``)."""
    from aif_traffic.resources import shipped_path

    text = str(path)
    if "\0" in text or not text:
        raise ScenarioError(repr(text), "", "a scenario file or the name of a shipped scenario")
    p = Path(path)
    if os.path.lexists(p):
        return p
    shipped = shipped_path(text)
    if shipped is None:
        raise ScenarioError(text, "", "an existing scenario file or the name of a shipped scenario (aif-traffic list)")
    return shipped


def read_text_file(path: Path, what: str, limit: int = MAX_FILE_BYTES) -> str:
    """The UTF-8 text of a regular file of at most ``limit`` bytes; anything else is a one-line
    :class:`ScenarioError` naming the file."""
    src = str(path)
    try:
        st = path.stat()
        if stat.S_ISDIR(st.st_mode):
            raise ScenarioError(src, "", what, found="a directory")
        if not stat.S_ISREG(st.st_mode):
            raise ScenarioError(src, "", what, found="a special file (device, pipe or socket)")
        with open(path, "rb") as f:
            data = f.read(limit + 1)
    except FileNotFoundError:
        raise ScenarioError(src, "", what, found="no such file") from None
    except OSError as err:
        raise ScenarioError(src, "", what, found=f"an unreadable file ({err.strerror or err})") from None
    if len(data) > limit:
        raise ScenarioError(src, "", f"{what} of at most {limit} bytes", found="a larger file")
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as err:
        raise ScenarioError(src, "", f"{what} in UTF-8", found=f"a byte that is not UTF-8 at offset {err.start}") from None


def _depth(value: Any) -> int:
    """How deeply tables and arrays nest in ``value`` (iteratively: any depth is measured)."""
    deepest, stack = 0, [(value, 0)]
    while stack:
        node, d = stack.pop()
        deepest = max(deepest, d)
        if isinstance(node, dict):
            stack += [(v, d + 1) for v in node.values()]
        elif isinstance(node, list):
            stack += [(v, d + 1) for v in node]
    return deepest


def parse_toml(text: str, source: str) -> dict:
    """A TOML document as a table; syntax errors and too deep nesting are :class:`ScenarioError`."""
    try:
        raw = tomllib.loads(text)
    except tomllib.TOMLDecodeError as err:
        raise ScenarioError(source, "", f"valid TOML ({err})") from None
    except RecursionError:
        raise ScenarioError(source, "", f"TOML nested at most {MAX_NESTING} levels deep", found="deeper nesting") from None
    if _depth(raw) > MAX_NESTING:
        raise ScenarioError(source, "", f"TOML nested at most {MAX_NESTING} levels deep", found="deeper nesting")
    return raw


def load_scenario(path: str | Path, overrides: typing.Iterable[str] = (), **kwargs: Any) -> Scenario:
    """Read and validate a scenario file, or a shipped scenario by name (``"occlusion_1c"``).

    overrides: ``KEY=VALUE`` strings (as ``--set``); kwargs: the same as keyword arguments, with
    ``__`` for dots (``planner__plans=64``).
    """
    path = resolve_scenario(path)
    src = str(path)
    raw = parse_toml(read_text_file(path, "a scenario file (TOML)"), src)
    extra = [f"{k.replace('__', '.')}={_toml_literal(v)}" for k, v in kwargs.items()]
    return scenario_from_dict(raw, src, list(overrides) + extra)


def _toml_literal(v: Any) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_toml_literal(x) for x in v) + "]"
    return repr(v)


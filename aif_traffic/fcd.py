"""A run as SUMO fcd-output XML (``aif-traffic export-fcd``), for sumolib and SUMO's trajectory tools.

One ``<timestep time="t">`` per row of the trajectory CSV; in it the ego (``<vehicle id="ego"
type="ego">``; not once it has arrived at its route's end on SUMO, ``arrived``: it has left SUMO) and, where the run recorded them (``<stem>.road_users.csv``: traffic runs and SUMO
Scenario 1 runs), the other road users in sensor range at that step: cars, trucks, buses and bicycles as ``<vehicle>``
(``type`` their kind), pedestrians as ``<person>``.  Attributes are in the order SUMO 1.28 writes
them (sumolib's ``parse_fast`` needs that order): vehicles ``id x y angle type speed pos lane
slope``, persons ``id x y angle type speed edge slope``.

Frame: SUMO's (x east, y north, metres).  The road frame of our CSVs has x along the road and y to
its left, so it *is* SUMO's frame with the road running east: nothing is mirrored.  Runs on
highway-env lie where highway-env put the road (a straight road from x = 0; its roundabouts and
junctions mirrored into y-left, as in the CSV); a SUMO traffic run's road frame is the net's own
frame; a SUMO run of the occlusion or time-sharing world is shifted by the ego lane's y in the net
(``lane_offset``, read from the net as the world does) so that it lands on the net.

Each body as SUMO places it: ``x, y`` of its front bumper (the CSV's centre plus half the length
along the heading), ``angle`` in navigational degrees (0 = north, clockwise, [0, 360)):
``90 - degrees(heading)``.  ``speed`` [m/s]: the ego's CSV speed, a road user's |(vx, vy)|.
``pos`` (the ego only): its front bumper's distance along the road frame's x, or along the route
(``s``) for traffic runs [m] -- not a SUMO lane position, as the CSV records no SUMO lane;
``lane`` and ``edge`` are empty for the same reason; ``slope`` 0 (the worlds are flat).
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any, Iterable
from xml.sax.saxutils import quoteattr

from aif_traffic import io
from aif_traffic.scenario import EGO_LENGTH, Scenario, ScenarioError, scenario_from_dict

SCHEMA = "http://sumo.dlr.de/xsd/fcd_file.xsd"
EGO_ID = "ego"
EGO_TYPE = "ego"  # the SUMO worlds' vehicle type of the ego (adapters.sumo.PROJECT_TYPES)
PERSON_KINDS = ("pedestrian",)  # road-user kinds written as <person>


def navigation_angle(heading: float) -> float:
    """SUMO's angle [deg, 0 = north, clockwise, in [0, 360)] of a road-frame heading [rad, ccw from +x]."""
    return (90.0 - math.degrees(heading)) % 360.0


def front_bumper(x: float, y: float, heading: float, length: float) -> tuple[float, float]:
    """The middle of the front bumper [m] of a body centred at (x, y) [m] with ``heading`` [rad]."""
    return x + 0.5 * length * math.cos(heading), y + 0.5 * length * math.sin(heading)


def _num(value: float) -> str:
    return io.format_cell(float(value))


def _element(tag: str, attrs: Iterable[tuple[str, Any]]) -> str:
    text = " ".join(f"{k}={quoteattr(v if isinstance(v, str) else _num(v))}" for k, v in attrs)
    return f"        <{tag} {text}/>"


def lane_offset(scenario: Scenario, sidecar: dict) -> float:
    """The SUMO y of the road frame's y = 0 [m]: the ego lane's centre in the net for a SUMO run of
    a world that shifts the road frame (occlusion, time sharing; read from the net as the world
    does, its files looked up beside the run's scenario file ``sidecar["scenario_file"]``), else 0."""
    if sidecar.get("backend") != "sumo" or scenario.model == "traffic":  # the traffic world's frame is the net's
        return 0.0
    from aif_traffic.adapters.sumo_net import prepare
    from aif_traffic.kinds import kind_of

    source = sidecar.get("scenario_file")
    if isinstance(source, str) and Path(source).is_file():
        scenario = scenario_from_dict(sidecar["scenario"], source)
    world = kind_of(scenario.model).load("sumo")
    return float(prepare(scenario, world.default_config).route.lane_offset)


def _ego(row: dict[str, Any], offset: float, along: str) -> str:
    fx, fy = front_bumper(row["x"], row["y"], row["heading"], EGO_LENGTH)
    pos = row[along] + 0.5 * EGO_LENGTH
    return _element("vehicle", [("id", EGO_ID), ("x", fx), ("y", fy + offset), ("angle", navigation_angle(row["heading"])),
                                ("type", EGO_TYPE), ("speed", row["speed"]), ("pos", pos), ("lane", ""),
                                ("slope", 0.0)])


def _road_user(user: dict[str, Any], offset: float) -> str:
    fx, fy = front_bumper(user["x"], user["y"], user["heading"], user["length"])
    person = user["kind"] in PERSON_KINDS
    attrs = [("id", str(user["id"])), ("x", fx), ("y", fy + offset), ("angle", navigation_angle(user["heading"])),
             ("type", user["kind"]), ("speed", math.hypot(user["vx"], user["vy"]))]
    attrs += [("edge", "")] if person else [("lane", "")]
    return _element("person" if person else "vehicle", attrs + [("slope", 0.0)])


def _user_id(value: str) -> str:
    """A road user's CSV id ("7" or "7.000000") as SUMO's id text."""
    try:
        number = float(value)
    except ValueError:
        return value
    return str(int(number)) if number.is_integer() else value


def read_road_users(csv_path: Path) -> dict[int, list[dict[str, Any]]]:
    """The run's road users by CSV step ({} when the run recorded none)."""
    from aif_traffic.runner import ROAD_USER_COLUMNS, road_users_path

    path = road_users_path(csv_path)
    if not path.is_file():
        return {}
    _, rows = io.read_csv(path, ROAD_USER_COLUMNS, text_columns=("id", "kind"), min_rows=0)
    by_step: dict[int, list[dict[str, Any]]] = {}
    for row in rows:
        row["id"] = _user_id(row["id"])
        by_step.setdefault(int(row["step"]), []).append(row)
    return by_step


def fcd_xml(csv_path: str | Path) -> str:
    """The fcd-output XML of a run (see the module's docstring): a trajectory CSV with its JSON
    sidecar beside it (and its road-users CSV, when there is one).  Bad input is a one-line
    :class:`ScenarioError` naming the file and what was expected."""
    from aif_traffic.runner import BASE_COLUMNS

    csv_path = Path(csv_path)
    sidecar = io.read_sidecar(csv_path)  # also: the CSV exists
    columns, rows = io.read_csv(csv_path, BASE_COLUMNS, text_columns=("collided_with",))
    for n, row in enumerate(rows, start=2):
        for c in ("t", "x", "y", "heading", "speed"):
            if math.isnan(row[c]):
                raise ScenarioError(str(csv_path), f"line {n}, column {c}", "a number (every step has the ego's pose)",
                                    "an empty cell")
    scenario = scenario_from_dict(sidecar["scenario"], str(csv_path.with_suffix(".json")))
    offset = lane_offset(scenario, sidecar)
    along = "s" if "s" in columns and not any(math.isnan(r["s"]) for r in rows) else "x"
    users = read_road_users(csv_path)
    name = csv_path.name.replace("--", "- -")  # "--" may not stand in an XML comment
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             f"<!-- aif-traffic export-fcd of {name}: SUMO's frame (x east, y north) = the run's road frame "
             f"(y to the left){f' + {offset:g} m in y' if offset else ''}; front bumpers, navigational angles -->",
             f'<fcd-export xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="{SCHEMA}">']
    for row in rows:
        lines.append(f'    <timestep time="{_num(row["t"])}">')
        if not row.get("arrived", 0.0) > 0.5:  # an arrived ego has left SUMO (traffic runs on SUMO)
            lines.append(_ego(row, offset, along))
        step_users = users.get(int(row["step"]), [])
        lines += [_road_user(u, offset) for u in step_users if u["kind"] not in PERSON_KINDS]
        lines += [_road_user(u, offset) for u in step_users if u["kind"] in PERSON_KINDS]
        lines.append("    </timestep>")
    lines.append("</fcd-export>")
    return "\n".join(lines) + "\n"


def export_fcd(csv_path: str | Path, out: str | Path | None = None) -> Path:
    """Write :func:`fcd_xml` of a run to ``out`` (default ``<stem>.fcd.xml`` beside the CSV),
    atomically; returns the file."""
    csv_path = Path(csv_path)
    text = fcd_xml(csv_path)
    return io.atomic_write_text(Path(out) if out else csv_path.with_suffix(".fcd.xml"), text)

"""Per-run summary metrics from a trajectory (DESIGN.md), for the sidecar and runs.csv."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from aif_traffic.kinds import kind_of
from aif_traffic.scenario import Scenario


def _first_time(t: np.ndarray, mask: np.ndarray) -> float:
    idx = np.flatnonzero(mask)
    return float(t[idx[0]]) if idx.size else math.nan


def _first_contact_speed(rows: list[dict]) -> float:
    """The ego's speed at its first contact [m/s] (the first row that carries one), NaN without."""
    for r in rows:
        v = r.get("contact_speed")
        if v is not None and not math.isnan(float(v)):
            return float(v)
    return math.nan


def red_lights(rows: list[dict]) -> int:
    """The steps in which the ego's front crossed the stop line of a red light (the CSV's
    ``red_light``; 0 for rows without the column)."""
    return int(sum(1 for r in rows if r.get("red_light") is not None and float(r["red_light"]) > 0.5))


def occlusion_metrics(rows: list[dict], scenario: Scenario) -> dict[str, float]:
    """resolve_time (first t with every site observed), min_speed, max_left (max y), max_right
    (max -y), pass_time (ego beyond the last occluder's far end), conflict, lane_exit, collision
    (any contact of the ego's body with an occluder, a vehicle or a pedestrian), contact_speed
    (the ego's speed at the first contact [m/s], NaN without one), and min_ped_gap (smallest
    true distance between the ego's body and a pedestrian's body still in its path [m], 0 in
    contact); on SUMO (rows with ``red_light``) also red_lights (:func:`red_lights`)."""
    col = lambda name: np.array([r[name] for r in rows], dtype=float)  # noqa: E731
    t = col("t")
    out = {
        "resolve_time": _first_time(t, col("ped_observed") > 0.5),
        "min_speed": float(np.min(col("speed"))),
        "max_left": float(np.max(col("y"))) + 0.0,
        "max_right": float(np.max(-col("y"))) + 0.0,
        "conflict": bool(np.any(col("conflict") > 0.5)),
        "lane_exit": bool(np.any(col("lane_exit") > 0.5)),
        "collision": bool(np.any(col("collision") > 0.5)),
    }
    far = [o.x + 0.5 * (abs(o.length * math.cos(o.heading)) + abs(o.width * math.sin(o.heading)))
           for o in scenario.world.occluders]
    out["pass_time"] = _first_time(t, col("x") > max(far)) if far else math.nan
    sites = scenario.world.pedestrian_sites
    if len(sites) > 1:
        for k in range(len(sites)):
            out[f"resolve_time_{k}"] = _first_time(t, col(f"ped_observed_{k}") > 0.5)
    gaps = col("ped_gap")
    out["min_ped_gap"] = float(np.nanmin(gaps)) if np.any(np.isfinite(gaps)) else math.nan
    out["contact_speed"] = _first_contact_speed(rows)
    if "red_light" in rows[0]:  # SUMO's routes have lights (highway-env's road has none: no column, no metric)
        out["red_lights"] = red_lights(rows)
    return out


def _runs(mask: np.ndarray) -> list[int]:
    """Lengths of the runs of True in a boolean sequence."""
    runs, n = [], 0
    for m in mask:
        if m:
            n += 1
        elif n:
            runs.append(n)
            n = 0
    if n:
        runs.append(n)
    return runs


STEERING_REVERSAL = 0.0025  # [rad], the paper's threshold on the front wheel angle


@dataclass(frozen=True)
class Glances:
    """The completed glances of a gaze sequence (:func:`completed_glances`).

    start: (n,) the step index each glance begins at; duration: (n,) [s]; on_road: (n,) bool, an
    on-road glance (a look back at the road) or an off-road one.
    """

    start: np.ndarray
    duration: np.ndarray
    on_road: np.ndarray


def completed_glances(gaze: np.ndarray, dt: float) -> Glances:
    """Completed on-road and off-road glances of a gaze sequence (1 on road, 0 off), in order.

    An on-road glance counts once it follows an off-road one and is followed by one (the drive's
    opening look and a look still running at the end are not glances); an off-road glance counts
    once it has ended.  dt: the step [s].
    """
    on = np.asarray(gaze) >= 0.5
    change = np.flatnonzero(on[1:] != on[:-1]) + 1
    bounds = np.concatenate([[0], change, [on.size]]).astype(int)
    lengths, looks = np.diff(bounds) * dt, on[bounds[:-1]]
    index = np.arange(lengths.size)
    done = index < lengths.size - 1  # the last run is unfinished
    keep = done & (~looks | (index > 0))
    return Glances(start=bounds[:-1][keep], duration=lengths[keep], on_road=looks[keep])


def glance_durations(gaze: np.ndarray, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """Completed on-road and off-road glances [s] of a gaze sequence (:func:`completed_glances`).

    Returns (on-road (n_on,), off-road (n_off,)).
    """
    g = completed_glances(gaze, dt)
    return g.duration[g.on_road], g.duration[~g.on_road]


def _stat(values: np.ndarray, q: float) -> float:
    return float(np.percentile(values, q)) if values.size else math.nan


@dataclass(frozen=True)
class Stretch:
    """The glances of one stretch of the road (:func:`stretch_glances`).

    name: ``section<k>`` (``world.lane_sections[k]``) or ``outside`` (every step outside the
    sections, at ``world.lane_width``); from_x, to_x: the section's ends [m] (NaN for outside);
    width [m] (a section's own, reached after its taper); onroad, offroad: durations [s] of the
    completed glances that begin there; steps: the steps the ego spent there; off_steps: those
    with the gaze off the road; speeds: its speed at those steps [m/s]; ys: its true lateral
    position at those steps (road frame) [m]; lane_exits: the departures from the lane that begin
    there.
    """

    name: str
    from_x: float
    to_x: float
    width: float
    onroad: np.ndarray
    offroad: np.ndarray
    steps: int
    off_steps: int
    speeds: np.ndarray
    ys: np.ndarray
    lane_exits: int

    @property
    def eyes_off_road(self) -> float:
        """Share of the stretch's steps with the gaze off the road (NaN if never there)."""
        return self.off_steps / self.steps if self.steps else math.nan

    def metrics(self) -> dict[str, float]:
        """``<name>_median_onroad_glance``, ``_mean_onroad_glance``, ``_median_offroad_glance``,
        ``_p85_offroad_glance`` [s] (NaN without a glance), ``_eyes_off_road`` (share of steps), ``_mean_speed`` [m/s],
        ``_sdlp`` (std of y there [m]) and ``_lane_exits`` (departures beginning there)."""
        return {f"{self.name}_median_onroad_glance": _stat(self.onroad, 50),
                f"{self.name}_mean_onroad_glance": float(np.mean(self.onroad)) if self.onroad.size else math.nan,
                f"{self.name}_median_offroad_glance": _stat(self.offroad, 50),
                f"{self.name}_p85_offroad_glance": _stat(self.offroad, 85),
                f"{self.name}_eyes_off_road": self.eyes_off_road,
                f"{self.name}_mean_speed": float(np.mean(self.speeds)) if self.speeds.size else math.nan,
                f"{self.name}_sdlp": float(np.std(self.ys)) if self.ys.size else math.nan,
                f"{self.name}_lane_exits": self.lane_exits}


def stretch_glances(rows: list[dict], scenario: Scenario) -> list[Stretch]:
    """A run's glances per stretch of the lane: one :class:`Stretch` per ``world.lane_sections``
    entry, then ``outside`` for the rest of the road.

    A step belongs to the stretch that holds the ego's true x (road frame) at that step; a glance
    to the stretch where it begins (the step its gaze turns), so that a glance that runs on into
    the next stretch is counted once.  Completed glances only (:func:`completed_glances`).
    """
    x = np.array([r["x"] for r in rows], dtype=float)
    gaze = np.array([r["gaze"] for r in rows], dtype=float)
    speed = np.array([r["speed"] for r in rows], dtype=float)
    y = np.array([r["y"] for r in rows], dtype=float)
    exits = np.array([r["lane_exit"] for r in rows], dtype=float) > 0.5
    departs = exits & ~np.concatenate([[False], exits[:-1]])  # the first step outside the lane
    dt = float(rows[1]["t"] - rows[0]["t"]) if len(rows) > 1 else 0.2
    sections = scenario.world.lane_sections
    where = np.full(x.shape, -1)
    for k, sec in enumerate(sections):
        where[(x >= sec.from_x) & (x < sec.to_x)] = k
    g = completed_glances(gaze, dt)
    stretches = [(k, f"section{k}", sec.from_x, sec.to_x, sec.width) for k, sec in enumerate(sections)]
    stretches.append((-1, "outside", math.nan, math.nan, scenario.world.lane_width))
    out = []
    for k, name, start, end, width in stretches:
        here, begins = where == k, where[g.start] == k
        out.append(Stretch(name, start, end, width, g.duration[begins & g.on_road], g.duration[begins & ~g.on_road],
                           int(here.sum()), int((here & (gaze < 0.5)).sum()), speed[here], y[here],
                           int((here & departs).sum())))
    return out


def timesharing_metrics(rows: list[dict], scenario: Scenario) -> dict[str, float]:
    """mean_speed, sdlp (std of y), steering_reversals (steps with |δ| > 0.0025 rad, as the paper
    defines them), offroad_glances per minute, mean_offroad_glance [s], eyes_off_road (fraction of
    steps), lane_exits (count of departures from the lane); of the completed glances
    (:func:`glance_durations`): median_onroad_glance, mean_onroad_glance (the statistic the 2b
    test uses: a run's median is nearly always a whole number of 0.2 s steps, so medians of
    different runs tie), median_offroad_glance and p85_offroad_glance [s] (NaN without one), and eyes_off_road_time (seconds off road per 30 s).  With
    ``world.lane_sections``, the same glance measures and the mean speed per stretch
    (:func:`stretch_glances`, :meth:`Stretch.metrics`): ``section<k>_*`` and ``outside_*``."""
    col = lambda name: np.array([r[name] for r in rows], dtype=float)  # noqa: E731
    off = col("gaze") < 0.5
    glances = _runs(off)
    dt = float(rows[1]["t"] - rows[0]["t"]) if len(rows) > 1 else 0.2
    on_glances, off_glances = glance_durations(col("gaze"), dt)
    minutes = (float(rows[-1]["t"] - rows[0]["t"]) + dt) / 60.0
    exits = col("lane_exit") > 0.5
    out = {
        "mean_speed": float(np.mean(col("speed"))),
        "sdlp": float(np.std(col("y"))),
        "steering_reversals": int(np.sum(np.abs(col("steering")) > STEERING_REVERSAL)),
        "offroad_glances": len(glances) / minutes,
        "mean_offroad_glance": float(np.mean(glances) * dt) if glances else 0.0,
        "eyes_off_road": float(np.mean(off)),
        "eyes_off_road_time": float(np.mean(off)) * 30.0,
        "median_onroad_glance": _stat(on_glances, 50),
        "mean_onroad_glance": float(np.mean(on_glances)) if len(on_glances) else math.nan,
        "median_offroad_glance": _stat(off_glances, 50),
        "p85_offroad_glance": _stat(off_glances, 85),
        "lane_exits": int(np.sum(exits[1:] & ~exits[:-1]) + int(exits[0])),
        "max_y_std": float(np.nanmax(col("y_std"))),
        "collision": bool(np.any(col("collision") > 0.5)),
    }
    if scenario.world.lane_sections:
        for stretch in stretch_glances(rows, scenario):
            out.update(stretch.metrics())
    return out


def summary_metrics(rows: list[dict], scenario: Scenario) -> dict[str, float]:
    """The summary metrics of the scenario's model kind (:mod:`aif_traffic.kinds`)."""
    return kind_of(scenario.model).load("metrics")(rows, scenario)


def changing_lanes(lanes: np.ndarray, offsets: np.ndarray, width: float, tolerance: float = 0.5) -> np.ndarray:
    """(T,) bool: the steps at which the ego is changing lanes, from its lane at every step --
    ``lanes`` (T,) [m] the offset of the lane it is on across the route (the CSV's ``lane_centre``:
    0 the route's own lane) -- and its distance from that lane's centre line ``offsets`` (T,) [m].

    A lane change is in progress at step k when the ego is not settled in a lane (settled: within
    ``tolerance`` of the centre of the lane it is on) and its target lane differs from its current
    one: the lane of the next settled step lies more than half a lane ``width`` [m] across from
    the lane of the last settled step (before the first or after the last settled step: the lane
    it is on then).  A swerve that comes back to the lane it left is no lane change."""
    lanes, settled = np.asarray(lanes, dtype=float), np.abs(np.asarray(offsets, dtype=float)) <= tolerance
    idx = np.arange(lanes.size)
    last = np.maximum.accumulate(np.where(settled, idx, -1))
    following = np.minimum.accumulate(np.where(settled, idx, lanes.size)[::-1])[::-1]
    current = np.where(last >= 0, lanes[np.maximum(last, 0)], lanes)
    target = np.where(following < lanes.size, lanes[np.minimum(following, lanes.size - 1)], lanes)
    return ~settled & (np.abs(target - current) > 0.5 * width)


def traffic_metrics(rows: list[dict], scenario: Scenario) -> dict[str, float]:
    """collision (the ego's body touched a road user or an object), contact_speed (its speed then
    [m/s]), collided_with (the other's kind, "" none), min_time_headway (smallest lead gap / own
    speed [s] while moving), min_ttc (smallest lead gap / closing speed [s] while closing),
    mean_speed and min_speed [m/s], progress (distance along the route [m]: along x on a straight
    road), lane_changes (changes of the nearest lane centre by more than half ``world.lane_width``),
    lane_exit (left the road), red_lights (steps in which the ego's front crossed the stop line of a
    red light), on SUMO (rows with ``arrived``) arrival_time (the first t at which the ego had
    arrived at its route's end [s], NaN: it did not), conflict (a pedestrian in the ego's path within the conflict reach);
    with pedestrian sites also resolve_time (first t with every site in sight [s]) and min_ped_gap
    (smallest distance between the ego's body and a pedestrian's still in its path [m])."""
    col = lambda name: np.array([np.nan if r[name] is None else r[name] for r in rows], dtype=float)  # noqa: E731
    speed, gap, lead = col("speed"), col("lead_gap"), col("lead_speed")
    moving = speed > 0.5
    headway = np.where(moving & np.isfinite(gap), np.maximum(gap, 0.0) / np.maximum(speed, 1e-9), np.nan)
    closing = speed - lead
    ttc = np.where(np.isfinite(gap) & (closing > 0.1), np.maximum(gap, 0.0) / np.where(closing > 0.1, closing, 1.0), np.nan)
    along = col("s") if "s" in rows[0] else col("x")
    centre = col("lane_centre") if "lane_centre" in rows[0] else np.round(col("y") / scenario.world.lane_width) * scenario.world.lane_width
    hits = col("collision") > 0.5
    contact = col("contact_speed")
    with_whom = next((r.get("collided_with") or "" for r in rows if r.get("collided_with")), "")
    out = {
        "collision": bool(np.any(hits)),
        "contact_speed": float(contact[np.isfinite(contact)][0]) if np.any(np.isfinite(contact)) else math.nan,
        "collided_with": with_whom,
        "min_time_headway": float(np.nanmin(headway)) if np.any(np.isfinite(headway)) else math.nan,
        "min_ttc": float(np.nanmin(ttc)) if np.any(np.isfinite(ttc)) else math.nan,
        "mean_speed": float(np.mean(speed)),
        "progress": float(along[-1] - along[0]),
        "lane_changes": int(np.sum(np.abs(np.diff(centre)) > 0.5 * scenario.world.lane_width)),
        "lane_exit": bool(np.any(col("lane_exit") > 0.5)),
        "red_lights": red_lights(rows),
        "min_speed": float(np.min(speed)),
        "conflict": bool(np.any(col("conflict") > 0.5)),
    }
    if "arrived" in rows[0]:
        arrived = col("arrived") > 0.5
        out["arrival_time"] = float(col("t")[arrived][0]) if arrived.any() else math.nan
    if scenario.world.pedestrian_sites:
        gaps = col("ped_gap")
        out["resolve_time"] = _first_time(col("t"), col("ped_observed") > 0.5)
        out["min_ped_gap"] = float(np.nanmin(gaps)) if np.any(np.isfinite(gaps)) else math.nan
    return out

"""Issue 14's check on every shipped SUMO world of the traffic model, seed by seed.

For each scenario (``scenarios/traffic/*_sumo.toml``: the netgenerate grid, with and without its
corner buildings, spider and random nets and the hand-written bus-stop junction) and seed, one
full run, and per run:

- ``error``: the run's exception in one line ("" none: no traceback);
- ``reached``: the ego reached its route's end -- its front within ``REACH_MARGIN`` m of the end
  of the route's last lane at the last step (the route's end is a stop line the ego stops at);
- ``offset``: the largest distance [m] from the ego's body centre to the centre line of the lane
  it is on (:func:`sumo_route.lane_on`: sumolib's lane shapes, in a junction the route's internal
  lane there; measured after every step, not read from the route frame's r) outside lane changes
  (:func:`metrics.changing_lanes` on the lanes' indices across their edges: the target lane differs
  from the current one), and where
  (frame s [m] and the lane);
- ``changing``: steps excluded as changing lanes;
- ``collision``: the world's contact latch (our box check at 3 frames per step, or SUMO's
  collision report naming the ego) and with what;
- ``sumo_collisions``: every collision in SUMO's own list (``simulation.getCollisions()``, read
  after every step: vehicles and persons, the ego or not) and how many of them involve the ego;
- ``sumo_alone``, ``sumo_plain_ego``: SUMO's collisions in two control runs of the same
  configuration and seed over the same time, SUMO's own road users only -- without the ego, and
  with the ego's route driven by SUMO's own driver model (a plain SUMO car of the ego's size added
  when and where the ego is) --: the collisions SUMO has among its own road users, whatever the
  ego does (they are counted in ``sumo_collisions`` all the same: the check does not pass with any);
- ``red_lights``: steps in which the ego's front crossed the stop line of a red light;
- decision and SUMO step time medians [ms] (under whatever load the machine has).

The check passes (``ok``) for a run with no error, reached, offset <= 0.5 m, no collision of either
kind and no red light.  ``ego_ok`` sets SUMO's own collisions aside: it passes with every other
criterion, no collision involving the ego in either check, and no more collisions among SUMO's
road users than the larger of the two controls has (SUMO's junction model lets its cars and
persons collide on some nets with no ego at all; the collision settings are the worlds', so those
in a junction are reported as they are in ours).  Collisions are counted per step they are listed.

    .venv/bin/python benchmarks/sumo_nets.py                    # seeds 0-4, markdown table
    .venv/bin/python benchmarks/sumo_nets.py --seeds 2 --only spider_sumo
"""

from __future__ import annotations

import argparse
import json
import math
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from aif_traffic.adapters import make_world
from aif_traffic.adapters.sumo import EGO
from aif_traffic.adapters.sumo_route import lane_on
from aif_traffic.metrics import changing_lanes
from aif_traffic.models import make_agent
from aif_traffic.runner import run_episode
from aif_traffic.scenario import DT, EGO_LENGTH, EGO_WIDTH, load_scenario

ROOT = Path(__file__).resolve().parent.parent
WORLDS = ("grid_sumo", "grid_buildings_sumo", "spider_sumo", "random_sumo", "bus_stop_sumo")
REACH_MARGIN = 3.0  # [m] the ego's front this close to its route's end has reached it
TOLERANCE = 0.5  # [m] from the lane's centre


@dataclass
class Run:
    world: str
    seed: int
    error: str = ""
    reached: bool = False
    end_gap: float = math.nan
    offset: float = math.nan
    offset_s: float = math.nan
    offset_lane: str = ""
    changing: int = 0
    collision: bool = False
    collided_with: str = ""
    sumo_collisions: int = 0
    sumo_collisions_ego: int = 0
    sumo_alone: int = -1  # -1: not run
    sumo_plain_ego: int = -1
    red_lights: int = 0
    decision_ms: float = math.nan
    sumo_step_ms: float = math.nan

    @property
    def ok(self) -> bool:
        return self.ego_ok and self.sumo_collisions == 0

    @property
    def ego_ok(self) -> bool:
        """The check with SUMO's own collisions set aside: every other criterion, no collision
        involving the ego (our latch, SUMO's list naming it), and no more collisions among SUMO's
        own road users than the larger control has (none where the controls did not run)."""
        others = self.sumo_collisions - self.sumo_collisions_ego
        return (not self.error and self.reached and self.offset <= TOLERANCE and not self.collision
                and self.sumo_collisions_ego == 0 and others <= max(self.sumo_alone, self.sumo_plain_ego, 0)
                and self.red_lights == 0)


def control_collisions(config: Path, seed: int, seconds: float, ego: dict | None) -> int:
    """SUMO's collisions over ``seconds`` s of ``config`` with ``seed`` and the worlds' collision
    options, no ego driven by us: none at all (``ego`` None), or a plain SUMO car of the ego's size
    on its route (``ego``: edges, depart [s], lane, pos [m], speed [m/s]), driven by SUMO."""
    import libsumo as traci

    traci.start(["sumo", "-c", str(config), "--step-length", str(DT), "--collision.action", "warn",
                 "--collision.check-junctions", "true", "--collision.mingap-factor", "0", "--seed", str(seed),
                 "--no-step-log", "true", "--no-warnings", "true", "--begin", "0"])
    try:
        count = 0
        for k in range(int(round(seconds / DT))):
            if ego is not None and abs(k * DT - ego["depart"]) < DT / 2.0:
                traci.route.add("control_ego", ego["edges"])
                traci.vehicletype.copy("DEFAULT_VEHTYPE", "control_ego")
                traci.vehicletype.setLength("control_ego", EGO_LENGTH)
                traci.vehicletype.setWidth("control_ego", EGO_WIDTH)
                traci.vehicletype.setMinGap("control_ego", 0.0)
                traci.vehicle.add("control_ego", "control_ego", typeID="control_ego", depart="now",
                                  departLane=ego["lane"], departPos=ego["pos"], departSpeed=ego["speed"])
            traci.simulation.step()
            count += len(traci.simulation.getCollisions())
        return count
    finally:
        traci.close()


class Probe:
    """Called after the reset and after every step: the lane the ego is on and its distance from
    that lane's centre line, and SUMO's collision list."""

    def __init__(self):
        self.s, self.lanes, self.offsets, self.lane_ids, self.indices = [], [], [], [], []
        self.collisions, self.ego_collisions = 0, 0
        self.time = 0.0  # [s] SUMO's clock at the last call

    def __call__(self, world) -> None:
        s = float(world.state[0])
        x, y, _, _ = world._pose()
        lane, offset = lane_on(world.net, world.route, s, x, y)
        self.s.append(s)
        self.lane_ids.append(lane)
        self.offsets.append(offset)
        self.lanes.append(world.ground_truth().lane_centre)
        index = self.indices[-1] if lane.startswith(":") and self.indices else int(lane.rsplit("_", 1)[1])
        self.indices.append(index)  # the lane's index across its edge (in a junction: the last edge's)
        found = world.traci.simulation.getCollisions()
        self.collisions += len(found)
        self.ego_collisions += sum(EGO in (c.collider, c.victim) for c in found)
        self.time = float(world.traci.simulation.getTime())


def run_one(name: str, seed: int, controls: bool = True) -> Run:
    return run_path(ROOT / "scenarios" / "traffic" / f"{name}.toml", seed, controls)


def run_path(path: Path, seed: int, controls: bool = True) -> Run:
    """One run of the scenario file ``path`` and its check; with ``controls`` the two control runs
    of SUMO without the ego's driver (``sumo_alone``, ``sumo_plain_ego``)."""
    out = Run(path.stem, seed)
    scenario = load_scenario(path)
    probe = Probe()
    try:
        world = make_world(scenario)
        try:
            traj = run_episode(world, make_agent(scenario, seed), scenario, seed, observer=probe)
            end = world.route.end
            width = float(world.net.getLane(world.route.pieces[0].lane).getWidth())
            first = world.route.pieces[0]
            ego = {"edges": list(world.route.edges), "depart": scenario.world.sumo_warmup,
                   "lane": first.lane.rsplit("_", 1)[1], "speed": str(world.setup.start_speed),
                   "pos": f"{max(first.lane_position(world.setup.start_s + EGO_LENGTH / 2.0), 0.0):.3f}"}
        finally:
            world.close()
        if controls:
            out.sumo_alone = control_collisions(world.config, seed, probe.time, None)
            out.sumo_plain_ego = control_collisions(world.config, seed, probe.time, ego)
    except Exception as err:  # noqa: BLE001 - the check records any failure as one line
        out.error = f"{type(err).__name__}: {' '.join(str(err).split())}"[:160]
        return out
    m = traj.metrics
    offsets, lanes = np.abs(np.array(probe.offsets)), width * np.array(probe.indices, dtype=float)
    changing = changing_lanes(lanes, offsets, width, TOLERANCE)  # by the lanes' indices: lanes cross the frame's r where the route changes lanes
    kept = np.where(changing, 0.0, offsets)
    k = int(np.argmax(kept))
    out.reached = bool(end - (probe.s[-1] + EGO_LENGTH / 2.0) <= REACH_MARGIN)
    out.end_gap = float(end - (probe.s[-1] + EGO_LENGTH / 2.0))
    out.offset, out.offset_s, out.offset_lane = float(kept[k]), float(probe.s[k]), probe.lane_ids[k]
    out.changing = int(changing.sum())
    out.collision, out.collided_with = bool(m["collision"]), str(m["collided_with"])
    out.sumo_collisions, out.sumo_collisions_ego = probe.collisions, probe.ego_collisions
    out.red_lights = int(m["red_lights"])
    out.decision_ms, out.sumo_step_ms = traj.timing["decision_median_ms"], traj.timing["world_step_median_ms"]
    return out


def table(runs: list[Run]) -> str:
    head = ("| world | seed | ok (SUMO's own aside) | reached (front to end, m) | max lane offset (m) at s, lane | lane-change steps "
            "| collision | SUMO collisions (ego) | SUMO alone / plain ego | red lights | decision / SUMO step ms | error |")
    rows = [head, "|" + "---|" * 12]
    for r in runs:
        rows.append(f"| {r.world} | {r.seed} | {'yes' if r.ok else 'NO'} ({'yes' if r.ego_ok else 'NO'}) | {'yes' if r.reached else 'no'} ({r.end_gap:.1f}) "
                    f"| {r.offset:.2f} at {r.offset_s:.0f}, {r.offset_lane} | {r.changing} "
                    f"| {'yes (' + r.collided_with + ')' if r.collision else 'no'} | {r.sumo_collisions} ({r.sumo_collisions_ego}) "
                    f"| {r.sumo_alone} / {r.sumo_plain_ego} "
                    f"| {r.red_lights} | {r.decision_ms:.0f} / {r.sumo_step_ms:.1f} | {r.error} |")
    return "\n".join(rows)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--seeds", type=int, default=5, help="seeds 0..N-1 (default 5)")
    parser.add_argument("--only", nargs="*", default=list(WORLDS), help="scenario stems (default: every shipped SUMO traffic world)")
    parser.add_argument("--json", action="store_true", help="raw per-run records instead of the table")
    parser.add_argument("--no-controls", action="store_true", help="skip the control runs of SUMO without the ego's driver")
    args = parser.parse_args()
    runs = [run_one(name, seed, not args.no_controls) for name in args.only for seed in range(args.seeds)]
    print(json.dumps([asdict(r) | {"ok": r.ok, "ego_ok": r.ego_ok} for r in runs], indent=1) if args.json else table(runs))


if __name__ == "__main__":
    main()

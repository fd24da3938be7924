"""Issue 14's check of the occlusion model on a SUMO route off +x, from the CLI's own files.

For each scenario (default: ``scenarios/occlusion_bus_stop_turn_sumo.toml``, the pedestrian
absent, and ``..._present_sumo.toml``) and seed, one run of ``python -m aif_traffic.cli run
SCENARIO --seed K --out DIR --fcd`` with SUMO's collision output (``world.sumo_options =
["--collision-output", "collisions.xml"]``), then from what it wrote:

- ``error``: the run's exit status and the last line of its stderr when it failed ("" none), and
  whether a traceback was printed;
- ``reached``: the ego's front (fcd-output, SUMO's) came within ``REACH_MARGIN`` m of its route's
  end (the world removes the ego from SUMO there: its last fcd position);
- ``offset``: the largest distance [m] from the ego's body centre (fcd: its front less half its
  length along its angle) to the centre line of the lane it is on
  (:func:`~aif_traffic.adapters.sumo_route.lane_on`, sumolib's shapes, in a junction the route's
  internal lane), and where;
- ``sumo_collisions``: entries in SUMO's collision output (any vehicle or person);
- ``collision``, ``conflict``, ``lane_exit``, ``min_ped_gap``, ``resolve_time``: the sidecar's;
- ``red_lights``: steps in which the ego's front (fcd) crossed a stop line of its route
  (:attr:`SumoRoute.stop_lines`) whose light showed red or amber at the step's start (the net's
  static programs, ``tlLogic`` phases and offset);
- ``red_wait``, ``line_gap``: the time [s] the ego's front stood (fcd, under 0.1 m/s) within 10 m
  before a stop line of its route whose light showed red or amber, and the shortest distance
  [m] from its front to such a line then (NaN: it never stood at one);
- ``min_speed_before``: the lowest speed [m/s] before the ego's centre passes the site (the CSV),
  from where its front passed the route's last stop line before the site (the pedestrian's part of
  the drive; the whole approach on a route without lights);
- ``behind``: for a present pedestrian, its lateral clearance [m] to the left of the ego's body
  when the ego's front reaches the pedestrian's s (road_users.csv; > 0: the pedestrian has
  crossed the ego's path, the ego passes behind it);
- decision and SUMO step medians [ms] (the sidecar's timing, under whatever load the machine has).

    .venv/bin/python benchmarks/sumo_occlusion.py                       # seeds 0-4, markdown table
    .venv/bin/python benchmarks/sumo_occlusion.py --seeds 1 --set ego.lateral=true
    .venv/bin/python benchmarks/sumo_occlusion.py --set world.sumo_warmup=10 --set duration=50   # red on arrival
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from aif_traffic.adapters.sumo_net import prepare, read_net
from aif_traffic.adapters.sumo_route import build_route, lane_on
from aif_traffic.scenario import DT, EGO_LENGTH, EGO_WIDTH, load_scenario

ROOT = Path(__file__).resolve().parent.parent
SCENARIOS = ("occlusion_bus_stop_turn_sumo", "occlusion_bus_stop_turn_present_sumo")
REACH_MARGIN = 3.0  # [m] the ego's front this close to its route's end has reached it
TOLERANCE = 0.5  # [m] from the lane's centre


@dataclass
class Run:
    scenario: str
    seed: int
    error: str = ""
    traceback: bool = False
    reached: bool = False
    end_gap: float = math.nan
    offset: float = math.nan
    offset_s: float = math.nan
    offset_lane: str = ""
    collision: bool = False
    conflict: bool = False
    lane_exit: bool = False
    sumo_collisions: int = 0
    red_lights: int = 0
    light_at_line: str = ""
    red_wait: float = 0.0
    line_gap: float = math.nan
    resolve_time: float = math.nan
    min_speed: float = math.nan
    min_speed_before: float = math.nan
    min_ped_gap: float = math.nan
    behind: float = math.nan
    decision_ms: float = math.nan
    sumo_step_ms: float = math.nan

    @property
    def ok(self) -> bool:
        return (not self.error and not self.traceback and self.reached and self.offset <= TOLERANCE
                and not self.collision and self.sumo_collisions == 0 and self.red_lights == 0)


def light_programs(net_file: Path) -> dict[str, tuple[float, list[tuple[float, str]]]]:
    """Per traffic light of the net: (offset [s], [(phase duration [s], state), ...])."""
    out = {}
    for tl in ET.parse(net_file).getroot().iter("tlLogic"):
        phases = [(float(p.get("duration")), p.get("state")) for p in tl.iter("phase")]
        out[tl.get("id")] = (float(tl.get("offset", "0")), phases)
    return out


def light_state(program: tuple[float, list[tuple[float, str]]], t: float, link: int) -> str:
    """The state letter of ``link`` at simulation time t [s] under a static program."""
    offset, phases = program
    cycle = sum(d for d, _ in phases)
    u = (t + offset) % cycle  # SUMO: a positive offset starts the program that far in
    for duration, state in phases:
        if u < duration - 1e-9:
            return state[link]
        u -= duration
    return phases[-1][1][link]


def ego_track(fcd: Path) -> list[tuple[float, float, float, float]]:
    """(time [s], front x, front y [m], SUMO angle [deg]) of the ego at every fcd timestep."""
    rows = []
    for step in ET.parse(fcd).getroot().iter("timestep"):
        for v in step.iter("vehicle"):
            if v.get("id") == "ego":
                rows.append((float(step.get("time")), float(v.get("x")), float(v.get("y")), float(v.get("angle"))))
    return rows


def run_one(path: Path, seed: int, out: Path, sets: list[str]) -> Run:
    name = path.stem
    res = Run(name, seed)
    folder = out / name / f"seed{seed}"
    args = [sys.executable, "-m", "aif_traffic.cli", "run", str(path), "--seed", str(seed), "--out", str(folder),
            "--fcd", "--set", 'world.sumo_options=["--collision-output", "collisions.xml"]']
    for s in sets:
        args += ["--set", s]
    done = subprocess.run(args, capture_output=True, text=True, cwd=ROOT)
    res.traceback = "Traceback" in done.stderr
    if done.returncode:
        res.error = f"exit {done.returncode}: " + (done.stderr.strip().splitlines() or [""])[-1][:160]
        return res
    scenario = load_scenario(path, sets)
    sumo = next(folder.rglob(f"seed{seed}.csv")).parent
    side = json.loads((sumo / f"seed{seed}.json").read_text())
    m, timing = side["metrics"], side["timing"]
    res.collision, res.conflict, res.lane_exit = bool(m["collision"]), bool(m["conflict"]), bool(m["lane_exit"])
    res.resolve_time = m["resolve_time"] if m["resolve_time"] is not None else math.nan
    res.min_speed = m["min_speed"]
    res.min_ped_gap = m["min_ped_gap"] if m["min_ped_gap"] is not None else math.nan
    res.decision_ms, res.sumo_step_ms = timing["decision_median_ms"], timing["world_step_median_ms"]
    res.sumo_collisions = sum(1 for _ in ET.parse(sumo / f"seed{seed}.collisions.xml").getroot().iter("collision"))
    # SUMO's geometry: the route's lanes, its end and stop lines, the ego's track
    setup = prepare(scenario, "")
    net = read_net(setup.files.net, internal=True)
    route = build_route(net, list(setup.route.edges))
    frame = setup.route.frame
    track = ego_track(sumo / f"seed{seed}.fcd.xml")
    fronts, worst = [], (-1.0, math.nan, "")
    for _, fx, fy, angle in track:
        h = math.radians(90.0 - angle)
        cx, cy = fx - EGO_LENGTH / 2.0 * math.cos(h), fy - EGO_LENGTH / 2.0 * math.sin(h)
        s = frame.from_sumo(cx, cy)[0]
        lane, off = lane_on(net, route, s, cx, cy)
        if abs(off) > worst[0]:
            worst = (abs(off), s, lane)
        fronts.append(frame.from_sumo(fx, fy)[0])
    res.offset, res.offset_s, res.offset_lane = worst
    res.end_gap = float(setup.route.x_range[1] - fronts[-1])
    res.reached = res.end_gap <= REACH_MARGIN
    programs = light_programs(setup.files.net)
    states = []
    for (t0, *_), (t1, *_), a, b in zip(track, track[1:], fronts, fronts[1:]):
        for line in route.stop_lines:
            if a <= line.s < b:
                state = light_state(programs[line.tls], t1 - DT, line.link)
                states.append(f"{line.tls}:{state}@{t1 - DT:.1f}s")
                res.red_lights += state in "rRyY"
    res.light_at_line = " ".join(states)
    gaps = []
    for (t0, *_), (t1, *_), a, b in zip(track, track[1:], fronts, fronts[1:]):
        for line in route.stop_lines:
            if b - a < 0.1 * DT and 0.0 <= line.s - b <= 10.0 and light_state(programs[line.tls], t0, line.link) in "rRyYu":
                res.red_wait += t1 - t0
                gaps.append(line.s - b)
    res.line_gap = min(gaps) if gaps else math.nan
    # the driver's side: its speeds before the site, and a present pedestrian's clearance
    with open(sumo / f"seed{seed}.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    site = scenario.world.pedestrian_sites[0]
    lines = [line.s for line in setup.route.stop_lines if line.s < site.x]
    after = max(lines) if lines else -math.inf  # road x: the route's last stop line before the site
    before = [float(r["speed"]) for r in rows if float(r["x"]) <= site.x and float(r["x"]) + EGO_LENGTH / 2.0 > after]
    res.min_speed_before = min(before) if before else math.nan
    if site.present:
        with open(sumo / f"seed{seed}.road_users.csv", newline="") as f:
            peds = [r for r in csv.DictReader(f) if r["kind"] == "pedestrian"]
        by_step = {int(r["step"]): r for r in peds}
        for r in rows:
            p = by_step.get(int(r["step"]))
            if p is not None and float(r["x"]) + EGO_LENGTH / 2.0 >= float(p["x"]):
                res.behind = float(p["y"]) - float(p["width"]) / 2.0 - (float(r["y"]) + EGO_WIDTH / 2.0)
                break
    return res


def table(runs: list[Run]) -> str:
    head = ("| scenario | seed | ok | reached (front to end, m) | max lane offset (m) at s, lane | collision / SUMO's "
            "| red lights (light at the line) | stood at red (s) / front to line (m) | resolve s "
            "| min speed before the site | min ped gap | passes behind (m) | decision / SUMO step ms | error |")
    rows = [head, "|" + "---|" * 14]
    for r in runs:
        rows.append(f"| {r.scenario} | {r.seed} | {'yes' if r.ok else 'NO'} | {'yes' if r.reached else 'no'} "
                    f"({r.end_gap:.1f}) | {r.offset:.3f} at {r.offset_s:.0f}, {r.offset_lane} "
                    f"| {'yes' if r.collision else 'no'} / {r.sumo_collisions} | {r.red_lights} ({r.light_at_line}) "
                    f"| {r.red_wait:.1f} / {r.line_gap:.2f} | {r.resolve_time:.1f} | {r.min_speed_before:.2f} | {r.min_ped_gap:.2f} | {r.behind:.2f} "
                    f"| {r.decision_ms:.0f} / {r.sumo_step_ms:.1f} | {r.error}{' (traceback)' if r.traceback else ''} |")
    return "\n".join(rows)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--seeds", type=int, default=5, help="seeds 0..N-1 (default 5)")
    parser.add_argument("--only", nargs="*", default=list(SCENARIOS), help="scenario stems of scenarios/")
    parser.add_argument("--set", action="append", default=[], help="KEY=VALUE for every run (as the CLI's)")
    parser.add_argument("--out", default="", help="keep the runs' files here (default: a temporary folder)")
    parser.add_argument("--json", action="store_true", help="raw per-run records instead of the table")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(args.out or tmp)
        runs = [run_one(ROOT / "scenarios" / f"{name}.toml", seed, out, args.set) for name in args.only
                for seed in range(args.seeds)]
    print(json.dumps([asdict(r) | {"ok": r.ok} for r in runs], indent=1) if args.json else table(runs))


if __name__ == "__main__":
    main()

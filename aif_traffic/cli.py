"""``aif-traffic``: run scenarios, draw the paper's figures, validate files, benchmark.

Every failure is one line on stderr (``aif-traffic: error: ...``): status 2 for bad input (a
scenario file or override, an option, a CSV, an output folder, a missing extra), status 1 for a
run that failed (a simulator error, a non-finite value, memory).  ``-v`` also logs the traceback.
"""

from __future__ import annotations

import argparse
import csv
import errno
import json
import logging
import math
import os
import subprocess
import sys
from pathlib import Path

from aif_traffic.scenario import ScenarioError, load_scenario

EXIT_FAILED = 1
EXIT_USAGE = 2
MAX_SEED = 2**32 - 1
MAX_MAP_POINTS = 10_000  # x positions of an epistemic map
log = logging.getLogger("aif_traffic.cli")


class OneLineParser(argparse.ArgumentParser):
    """argparse with its usage errors on one line (``aif-traffic run: error: ...``), status 2."""

    def error(self, message: str):
        self.exit(EXIT_USAGE, f"{self.prog}: error: {message} (see {self.prog} --help)\n".replace("\n", " ").rstrip() + "\n")


def _int_in(lo: int, hi: int, what: str):
    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected {what}, an integer in [{lo}, {hi}], got {text!r}") from None
        if not lo <= value <= hi:
            raise argparse.ArgumentTypeError(f"expected {what}, an integer in [{lo}, {hi}], got {value}")
        return value
    return parse


def _finite_float(not_a_number: str, out_of_range: str, ok):
    """An argparse type: a finite number for which ``ok(value)`` holds; the one-line errors say
    ``expected <not_a_number>`` or ``expected <out_of_range>``."""
    def parse(text: str) -> float:
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected {not_a_number}, got {text!r}") from None
        if not (math.isfinite(value) and ok(value)):
            raise argparse.ArgumentTypeError(f"expected {out_of_range}, got {text!r}")
        return value
    return parse


def _positive_float(what: str):
    return _finite_float(f"{what}, a number > 0", f"{what}, a finite number > 0", lambda v: v > 0.0)


def _time_s(what: str):
    return _finite_float(f"a time in seconds for {what}", f"a time in seconds >= 0 for {what}", lambda v: v >= 0.0)


SEED = _int_in(0, MAX_SEED, "a seed")
WORKERS = _int_in(1, 1024, "a number of processes")


def cmd_run(args) -> int:
    from aif_traffic.runner import output_path, run_scenario

    scenario = load_scenario(args.scenario, args.set)
    seed = scenario.seed if args.seed is None else args.seed
    backend = args.backend or scenario.world.backend
    sumo_run = _sumo_run(scenario, backend, output_path(args.out, scenario, backend, seed), args)  # refused before the run
    if args.render:
        traj = _run_rendered(scenario, seed, args)
    else:
        traj = run_scenario(scenario, seed=seed, backend=args.backend, sumo_run=sumo_run)
    csv = traj.to_csv(output_path(args.out, scenario, traj.backend, seed))
    print(csv)
    if args.render:
        print(csv.with_suffix(".frames.gif"))
    if args.fcd:
        print(sumo_run.fcd_path)
    for key, value in traj.metrics.items():
        print(f"  {key:>14} = {value:.3f}" if isinstance(value, float) else f"  {key:>14} = {value}")
    print(f"  decision median {traj.timing['decision_median_ms']:.1f} ms over {traj.timing['decisions']} steps")
    return 0


def _sumo_run(scenario, backend: str, csv: Path, args):
    """The run's SUMO side (its folder and stem for SUMO's outputs, --fcd, --gui), checked:
    --fcd and --gui need the sumo backend, --gui a display."""
    from aif_traffic.adapters import check_run
    from aif_traffic.adapters.sumo_options import SumoRun

    run = SumoRun.beside(csv, fcd=args.fcd, gui=args.gui)
    check_run(scenario, backend, run)
    return run


def _run_rendered(scenario, seed: int, args):
    """A highway-env run that keeps highway-env's own rgb_array frames, saved as a GIF."""
    from aif_traffic.animate import save_frames_gif
    from aif_traffic.kinds import kind_of
    from aif_traffic.models import make_agent
    from aif_traffic.runner import output_path, run_episode

    if (args.backend or scenario.world.backend) != "highway":
        raise ScenarioError(scenario.source, "--render", "the highway backend (on SUMO, --gui watches the run in sumo-gui)")
    frames = []
    world = kind_of(scenario.model).load("highway_world")(scenario, render_mode="rgb_array")
    try:
        traj = run_episode(world, make_agent(scenario, seed), scenario, seed, observer=lambda w: frames.append(w.render()))
    finally:
        world.close()
    save_frames_gif(frames, output_path(args.out, scenario, "highway", seed).with_suffix(".frames.gif"))
    return traj


def cmd_animate(args) -> int:
    from aif_traffic.animate import animate_run
    from aif_traffic.progress import progress_bar

    out = args.out or str(Path(args.run).with_suffix(".gif"))
    _writable_file(out, "--out")
    with progress_bar(None, "animate", unit="frame") as bar:
        path = animate_run(args.run, out, fps=args.fps, start=args.start, end=args.end,
                           progress=lambda done, total: bar.set(done, total))
    print(path)
    return 0


def _figure_format(out: str | None, fmt: str | None) -> str:
    """The format of a figure file: --out's suffix (png, pdf or svg) if --out is given, else --format, else png."""
    from aif_traffic.figure_style import FORMATS

    if out is None:
        return fmt or "png"
    suffix = Path(out).suffix.lower().lstrip(".")
    if suffix not in FORMATS:
        raise ScenarioError("--out", "", "a file name ending in .png, .pdf or .svg", out)
    if fmt is not None and fmt != suffix:
        raise ScenarioError("--format", "", f"the format of --out ({suffix})", fmt)
    return suffix


def cmd_plot(args) -> int:
    from aif_traffic import io, plots
    from aif_traffic.runner import BASE_COLUMNS

    if args.label and len(args.label) != len(args.runs):
        raise ScenarioError("--label", "", f"one --label per CSV ({len(args.runs)})", found=str(len(args.label)))
    fmt = _figure_format(args.out, args.format)
    labels = args.label or [plots.run_label(p) for p in args.runs]
    runs = [(label, io.read_csv(p, BASE_COLUMNS)[1]) for label, p in zip(labels, args.runs)]
    out = args.out or str(Path(args.runs[0]).with_suffix(f".{fmt}"))
    _writable_file(out, "--out")
    if len(runs) == 1:
        fig = plots.occlusion_figure([runs[0][1]], title=labels[0], label=labels[0])
    else:
        fig = plots.runs_figure(runs, title=f"{len(runs)} runs")
    print(plots.save_figure(fig, out, args.dpi))
    return 0


def cmd_epistemic_map(args) -> int:
    import numpy as np

    from aif_traffic import plots
    from aif_traffic.affordance import epistemic_affordance

    fmt = _figure_format(args.out, args.format)
    scenario = load_scenario(args.scenario, args.set)
    if scenario.model != "occlusion":
        raise ScenarioError(scenario.source, "model", "an occlusion (Scenario 1) scenario for the epistemic map",
                            scenario.model)
    half = scenario.world.lane_width / 2.0
    far = max([o.x + o.length for o in scenario.world.occluders] + [s.x for s in scenario.world.pedestrian_sites])
    if (far - scenario.ego.x) / args.step > MAX_MAP_POINTS:
        raise ScenarioError("--step", "", f"a spacing of at most {MAX_MAP_POINTS} points from the ego's start to the "
                            f"last site or occluder ({far - scenario.ego.x:.1f} m)", args.step)
    if far < scenario.ego.x:
        raise ScenarioError(scenario.source, "world", "an occluder or a site ahead of the ego's start for the map")
    out = args.out or f"{scenario.name}_epistemic_map.{fmt}"
    _writable_file(out, "--out")
    amap = epistemic_affordance(scenario, np.arange(scenario.ego.x, far + 0.01, args.step), np.linspace(-half, half, 25))
    print(plots.plot_affordance(amap, scenario, out, args.dpi))
    low, high = (round(float(v), 2) + 0.0 for v in (amap.value.min(), amap.value.max()))  # no "-0.00"
    print(f"  epistemic value per observation: min {low:.2f}, max {high:.2f} nats "
          f"({amap.estimator}); gap {amap.value.max() - amap.value.min():.2f}")
    return 0


def cmd_reproduce(args) -> int:
    from aif_traffic import io
    from aif_traffic.progress import progress_bar
    from aif_traffic.reproduce import reproduce
    from aif_traffic.resources import SCENARIOS

    option, folder = "--scenario-dir", args.scenario_dir
    if args.scenarios_deprecated is not None:
        log.warning("reproduce --scenarios is deprecated: use --scenario-dir")
        option, folder = "--scenarios", folder or args.scenarios_deprecated
    scen_dir = Path(folder) if folder else SCENARIOS
    if not scen_dir.is_dir():
        raise ScenarioError(option, "", "a folder of scenario files", found=f"{scen_dir}, which is not a folder")
    io.output_dir(args.out)
    parts = {"1": (1,), "2": (2,), "all": (1, 2)}[args.scenario]
    with progress_bar(None, "reproduce", unit="run", enabled=not args.quiet) as bar:
        result = reproduce(scen_dir, Path(args.out), quick=args.quick, workers=args.workers or os.cpu_count() or 1,
                           progress=lambda done, total: bar.set(done, total), parts=parts, seeds=args.seeds,
                           fmt=args.format, dpi=args.dpi)
    for f in result["figures"]:
        print(f)
    print(result["summary"])
    print(Path(result["summary"]).read_text(), end="")
    return 0


def _batch_progress(bar, done: int, failed: int, total: int, eta: float) -> None:
    """run_batch's progress on ``bar``: its first call (ETA NaN) counts the runs an earlier batch finished."""
    if math.isnan(eta):
        bar.skip(done)
    else:
        bar.set(done, total, failed=failed)


def cmd_batch(args) -> int:
    from aif_traffic.batch import expand, parse_grid, parse_seeds, run_batch
    from aif_traffic.progress import progress_bar

    if args.quiet:
        logging.getLogger("aif_traffic").setLevel(logging.INFO)
    from aif_traffic.extras import require

    seeds = parse_seeds(args.seeds)
    specs = expand(args.scenarios, seeds, parse_grid(args.grid), args.out, backend=args.backend, overrides=args.set,
                   fcd=args.fcd)
    if any(s.backend == "sumo" for s in specs):
        require("sumo")
    if args.engine == "dask":
        require("dask")
    with progress_bar(len(specs), "batch", unit="run", enabled=not args.quiet) as bar:
        result = run_batch(specs, args.out, workers=args.workers or os.cpu_count() or 1, engine=args.engine,
                           scheduler=args.scheduler,
                           progress=lambda done, failed, total, eta: _batch_progress(bar, done, failed, total, eta))
    failed = result.failed
    print(f"{len(result.records)} runs, {len(failed)} failed: {result.runs_csv}")
    for r in failed:
        grid = " ".join(f"{k}={v}" for k, v in r.spec.grid)
        print(f"  failed: {r.spec.name} seed {r.spec.seed} {grid}: {r.error}")
    return 1 if failed else 0


def cmd_export_fcd(args) -> int:
    from aif_traffic.fcd import export_fcd

    if args.out:
        _writable_file(args.out, "--out")
    print(export_fcd(args.run, args.out))
    return 0


def cmd_list(args) -> int:
    from aif_traffic.resources import shipped_scenarios

    shipped = shipped_scenarios()
    width = max((len(s.name) for s in shipped), default=0)
    for s in shipped:
        print(f"{s.name:<{width}}  {s.description}")
    return 0


def cmd_validate(args) -> int:
    from aif_traffic.adapters import check_world

    for path in args.scenarios:
        s = load_scenario(path, args.set)
        backend = args.backend or s.world.backend
        checked = check_world(s, backend)  # SUMO: the configuration's files and the route on the net
        for warning in checked.warnings:
            sys.stderr.write(f"aif-traffic: warning: {_one_line(warning)}\n")
        print(f"ok {path} ({s.name}: model {s.model}, {backend}, {s.duration} s, {len(s.world.occluders)} occluders, "
              f"{_sites_text(checked)})")
    return 0


def _sites_text(checked) -> str:
    """"N sites" of a checked world; with ``pedestrian_sites = "from_crossings"`` also where the
    world puts them (road frame [m]: (x, y), or (s, r) on a route's lane frame)."""
    scenario = checked.scenario
    sites = scenario.world.pedestrian_sites
    if not scenario.world.pedestrian_sites_from_crossings:
        return f"{len(sites)} sites"
    at = ", ".join(f"({p.x:.1f}, {p.y:.1f})" for p in sites)
    return f"{len(sites)} sites from the net's crossings at ({checked.axes[0]}, {checked.axes[1]}) = {at} m"


def cmd_schema(args) -> int:
    from aif_traffic import io
    from aif_traffic.schema import json_schema

    text = json.dumps(json_schema(), indent=2) + "\n"
    if args.out:
        print(io.atomic_write_text(args.out, text))
    else:
        sys.stdout.write(text)
    return 0


def cmd_bench(args) -> int:
    env = dict(os.environ)
    from aif_traffic.bench import THREAD_VARS

    for var in THREAD_VARS:
        env[var] = "1"
    cmd = [sys.executable, "-m", "aif_traffic.bench"] + (["--quick"] if args.quick else [])
    status, stdout, stderr = _bench_child(cmd, env)
    if status != 0:
        sys.stderr.write(stderr)
        return status
    result = json.loads(stdout)
    if args.json:
        print(json.dumps(result, indent=2))
        return 0
    print(f"CPU: {result['machine']['cpu']}, one thread")
    for model, r in result.items():
        if model in ("machine", "throughput", "memory"):
            continue
        s = r["sizes"]
        print(f"{model} ({r['scenario']}, {r['estimator']}): median {r['median_ms']:.1f} ms, p90 {r['p90_ms']:.1f} ms "
              f"per decision; {s['plans']} plans x {s['planning_particles']} particles x {s['horizon']} steps x "
              f"{s['iterations']} iterations = {r['particle_steps']} particle-steps, "
              f"{r['ns_per_particle_step']:.2f} ns each")
        if r.get("median_ms_with_10_in_view") is not None:
            print(f"    with >= 10 road users in view: median {r['median_ms_with_10_in_view']:.1f} ms over "
                  f"{r['decisions_with_10_in_view']} decisions (median {r['road_users_in_view_median']:.0f} in view)")
        for name, v in r["variants"].items():
            print(f"    {name:>14}: median {v['median_ms']:8.1f} ms, p90 {v['p90_ms']:8.1f} ms, "
                  f"{v['rolled_out_particles']} particles rolled out")
            if "world_step_median_ms" in v:  # a traffic world: the decisions in traffic, and the world's own step
                ten = v["median_ms_with_10_in_view"]
                print(f"    {'':>14}  >= 10 in view: median {'-' if ten is None else f'{ten:.1f}'} ms over "
                      f"{v['decisions_with_10_in_view']} decisions; world step median {v['world_step_median_ms']:.1f} ms, "
                      f"p90 {v['world_step_p90_ms']:.1f} ms")
    for name, v in result.get("throughput", {}).items():
        print(f"batch throughput, {name.replace('_', ' ')}: {v['runs']} Scenario 1 runs (10 s) in {v['seconds']:.1f} s = "
              f"{v['runs_per_minute']:.0f} runs per minute")
    for name, v in result.get("memory", {}).items():
        print(f"peak memory of one run, {name} ({v['backend']}, {v['steps']} steps): {v['peak_rss_mb']:.0f} MB")
    return 0


def _bench_child(cmd: list[str], env: dict[str, str]) -> tuple[int, str, str]:
    """Run the benchmark's child process, drawing its progress lines (``bench.PROGRESS_PREFIX``) as
    a progress bar; returns (exit status, its stdout, the rest of its stderr)."""
    import threading

    from aif_traffic.bench import PROGRESS_PREFIX, bench_sections
    from aif_traffic.progress import progress_bar

    proc = subprocess.Popen(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    stdout: list[str] = []
    reader = threading.Thread(target=lambda: stdout.append(proc.stdout.read()), daemon=True)
    reader.start()
    other = []
    with progress_bar(len(bench_sections("--quick" in cmd)), "bench", unit="part") as bar:
        for line in proc.stderr:
            if line.startswith(PROGRESS_PREFIX):
                fields = line[len(PROGRESS_PREFIX):].rstrip("\n").split(" ", 2)
                finished = {"finished": fields[2]} if len(fields) > 2 and fields[2] else {}
                bar.set(int(fields[0]), int(fields[1]), **finished)
            else:
                other.append(line)
    status = proc.wait()
    reader.join()
    return status, "".join(stdout), "".join(other)


class HelpFormatter(argparse.ArgumentDefaultsHelpFormatter):
    """argparse's help with each option's default, except the defaults that say nothing (None,
    False, an empty list: the help says what happens then)."""

    def _get_help_string(self, action):
        default = action.default
        if default is None or default is False or (isinstance(default, list) and not default):
            return action.help
        return super()._get_help_string(action)


DEPRECATED = {"--scenarios": "--scenario-dir"}  # reproduce's hidden old names -> the new ones


def build_parser() -> argparse.ArgumentParser:
    p = OneLineParser(prog="aif-traffic", description=__doc__.splitlines()[0], formatter_class=HelpFormatter)
    p.add_argument("-v", "--verbose", action="store_true", help="log progress (INFO) and tracebacks of errors "
                   "(before or after the command)")
    p.add_argument("--version", action="version", version=f"%(prog)s {_version()}", help="print the version and exit")
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND")

    def add_figure_options(q, shown: str | None = None, default: str | None = None):
        """--format and --dpi; ``shown``: the default in words when it is not a value (HelpFormatter adds values)."""
        from aif_traffic.figure_style import DEFAULT_DPI, FORMATS

        q.add_argument("--format", choices=FORMATS, default=default, help="figure file format"
                       + (f" (default: {shown})" if shown else "") + "; pdf and svg keep lines and text as vectors")
        q.add_argument("--dpi", type=_int_in(20, 1200, "dots per inch"), default=DEFAULT_DPI,
                       help="resolution of PNGs and of the colour maps inside a PDF or SVG")

    def add_set(q):
        q.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                       help="override a scenario key, e.g. --set belief.p_pedestrian=0.05 (repeatable)")

    q = sub.add_parser("run", help="run one scenario → trajectory CSV + JSON sidecar")
    q.add_argument("scenario", help="a scenario file or the name of a shipped scenario (aif-traffic list)")
    q.add_argument("--backend", choices=["highway", "sumo"], default=None,
                   help="simulator (default: the scenario's world.backend)")
    q.add_argument("--seed", type=SEED, default=None, help="random seed (default: the scenario's seed)")
    add_set(q)
    q.add_argument("--out", default="out", help="output folder: OUT/<scenario>/<backend>/seed<k>.csv and .json")
    q.add_argument("--render", action="store_true", help="also save highway-env's own frames as a GIF")
    q.add_argument("--fcd", action="store_true", help="SUMO: also write SUMO's fcd-output (every road user's "
                   "position each step) as RUN.fcd.xml beside the CSV")
    q.add_argument("--gui", action="store_true", help="SUMO: watch the run in sumo-gui (needs a display)")
    q.set_defaults(func=cmd_run)

    q = sub.add_parser("animate", help="a run as a top-down animation with its belief and policy values below")
    q.add_argument("run", metavar="RUN.csv", help="a trajectory CSV with its JSON sidecar beside it")
    q.add_argument("--out", default=None, help="RUN.gif (default) or a .mp4 (needs ffmpeg)")
    q.add_argument("--fps", type=_int_in(1, 60, "frames per second"), default=5, help="frames per second")
    q.add_argument("--start", type=_time_s("--start"), default=None, metavar="S",
                   help="draw the run from this time [s] (default: its start)")
    q.add_argument("--end", type=_time_s("--end"), default=None, metavar="S",
                   help="draw the run up to this time [s] (default: its end)")
    q.set_defaults(func=cmd_animate)

    q = sub.add_parser("plot", help="plot trajectory CSVs (one: Fig. 3's panels; several: overlaid)")
    q.add_argument("runs", nargs="+", metavar="RUN.csv", help="trajectory CSVs (several: drawn together)")
    q.add_argument("--out", default=None, help="the figure file, .png, .pdf or .svg (default: the first CSV's name "
                   "with --format's suffix)")
    q.add_argument("--label", action="append", default=[], metavar="NAME",
                   help="a legend name per CSV, in order (default: '<scenario> seed <k>' from its JSON sidecar)")
    add_figure_options(q, "png, or --out's suffix")
    q.set_defaults(func=cmd_plot)

    q = sub.add_parser("epistemic-map", help="the paper's Fig. 7: epistemic value over ego positions")
    q.add_argument("scenario", help="an occlusion (Scenario 1) scenario file or shipped name")
    q.add_argument("--out", default=None, help="the figure file, .png, .pdf or .svg (default: "
                   "<scenario>_epistemic_map with --format's suffix)")
    q.add_argument("--step", type=_positive_float("a grid spacing [m]"), default=0.5, help="grid spacing along x [m]")
    add_set(q)
    add_figure_options(q, "png, or --out's suffix")
    q.set_defaults(func=cmd_epistemic_map)

    q = sub.add_parser("reproduce", help="the paper's simulations, figures and metric tables")
    q.add_argument("--quick", action="store_true", help="3 seeds per simulation instead of 10, a 3 x 3 heatmap")
    q.add_argument("--scenario", choices=["1", "2", "all"], default="all",
                   help="which of the paper's scenarios: 1 (sims 1a-1d), 2 (sims 2a, 2b) or all")
    q.add_argument("--seeds", type=_int_in(1, 1000, "seeds per simulation"), default=None,
                   help="seeds per simulation (overrides --quick's 3)")
    q.add_argument("--out", default="out", help="output folder for the runs, figures/ and summary.md")
    q.add_argument("--scenario-dir", default=None, metavar="DIR",
                   help="folder of the paper's scenario files (default: the shipped ones)")
    q.add_argument("--scenarios", dest="scenarios_deprecated", default=None, help=argparse.SUPPRESS)
    q.add_argument("--workers", type=WORKERS, default=None, help="processes (default: CPU count)")
    q.add_argument("--quiet", action="store_true", help="no progress bar")
    add_figure_options(q, default="png")
    q.set_defaults(func=cmd_reproduce)

    q = sub.add_parser("batch", help="scenarios x seeds x grid values; resumes; local processes or Dask")
    q.add_argument("scenarios", nargs="+", metavar="SCENARIO", help="scenario files or shipped names")
    q.add_argument("--seeds", default="0", help="seeds: a range 0-9, one seed 3 or a list 0,2,5")
    q.add_argument("--grid", action="append", default=[], metavar="KEY=V1,V2",
                   help="a scenario key and its values, e.g. --grid preferences.gaze_on_road=-5,-7,-10 (repeatable)")
    add_set(q)
    q.add_argument("--backend", choices=["highway", "sumo"], default=None,
                   help="simulator (default: each scenario's world.backend)")
    q.add_argument("--workers", type=WORKERS, default=None, help="processes (default: CPU count)")
    q.add_argument("--engine", choices=["local", "dask"], default="local", help="local processes or a Dask cluster")
    q.add_argument("--scheduler", default=None, help="Dask scheduler address (default: a LocalCluster)")
    q.add_argument("--out", default="out", help="output folder: runs under it and OUT/runs.csv")
    q.add_argument("--quiet", action="store_true", help="no progress bar (logs only)")
    q.add_argument("--fcd", action="store_true", help="SUMO: also write each run's SUMO fcd-output as "
                   "seed<k>.fcd.xml beside its CSV")
    q.set_defaults(func=cmd_batch)

    q = sub.add_parser("export-fcd", help="a run as SUMO fcd-output XML (ego and recorded road users)")
    q.add_argument("run", metavar="RUN.csv", help="a trajectory CSV with its JSON sidecar (and RUN.road_users.csv)")
    q.add_argument("--out", default=None, help="XML file (default: RUN.fcd.xml beside the CSV)")
    q.set_defaults(func=cmd_export_fcd)

    q = sub.add_parser("list", help="the scenarios shipped with the package (run them by name)")
    q.set_defaults(func=cmd_list)

    q = sub.add_parser("validate", help="check scenario files (and a SUMO scenario's files against its network) "
                       "without running them")
    q.add_argument("scenarios", nargs="+", metavar="SCENARIO", help="scenario files or shipped names")
    q.add_argument("--backend", choices=["highway", "sumo"], default=None, help="check for this backend (default: "
                   "the scenario's world.backend)")
    add_set(q)
    q.set_defaults(func=cmd_validate)

    q = sub.add_parser("schema", help="the scenario format as a JSON Schema (for editors)")
    q.add_argument("--out", default=None, help="JSON file (default: print to stdout)")
    q.set_defaults(func=cmd_schema)

    q = sub.add_parser("bench", help="decision latency at the default sizes (one thread)")
    q.add_argument("--json", action="store_true", help="print the results as one JSON object")
    q.add_argument("--quick", action="store_true", help="skip the slow unmerged pairwise reference, the batch "
                   "throughput and the memory runs")
    q.set_defaults(func=cmd_bench)

    for q in sub.choices.values():  # every command: defaults shown, -v after the command too
        q.formatter_class = HelpFormatter
        q.add_argument("-v", "--verbose", action="store_true", default=argparse.SUPPRESS,
                       help="log progress (INFO) and tracebacks of errors")
    return p


def _version() -> str:
    from aif_traffic.provenance import distribution_version

    return distribution_version("aif_traffic") or "unknown"


def _writable_file(path: str, option: str) -> None:
    """An output file's name: not an existing folder, and its folder (if it exists) is one."""
    p = Path(path)
    if p.is_dir():
        raise ScenarioError(option, "", "an output file name", found=f"{p}, which is a folder")
    parent = p.parent
    if os.path.lexists(parent) and not parent.is_dir():
        raise ScenarioError(option, "", "an output file in a folder", found=f"{parent}, which is not a folder")


def _one_line(text: str, limit: int = 400) -> str:
    text = " ".join(str(text).split())
    return text if len(text) <= limit else text[: limit - 3] + "..."


def _failure(err: BaseException) -> tuple[int, str]:
    """(exit status, message) of an error that reached the command line."""
    from aif_traffic.extras import MissingExtraError
    from aif_traffic.finite import NonFiniteError

    if isinstance(err, (ScenarioError, MissingExtraError)):
        return EXIT_USAGE, str(err)
    if isinstance(err, NonFiniteError):
        return EXIT_FAILED, str(err)
    if isinstance(err, MemoryError):
        return EXIT_FAILED, "out of memory (reduce planner.plans, planner.particles or planner.horizon)"
    if isinstance(err, RecursionError):
        return EXIT_USAGE, "input nested too deeply"
    if isinstance(err, UnicodeError):
        return EXIT_USAGE, f"expected UTF-8 text ({err})"
    if isinstance(err, (json.JSONDecodeError, csv.Error)):
        return EXIT_USAGE, f"expected valid {'JSON' if isinstance(err, json.JSONDecodeError) else 'CSV'} ({err})"
    if isinstance(err, OSError):
        where = f"{err.filename}: " if err.filename else ""
        status = EXIT_FAILED if err.errno in (errno.ENOSPC, errno.EDQUOT, errno.EROFS, errno.EIO) else EXIT_USAGE
        return status, f"{where}{err.strerror or type(err).__name__} ({type(err).__name__})"
    return EXIT_FAILED, f"the run failed: {type(err).__name__}: {err}"


def main(argv: list[str] | None = None) -> int:
    try:
        args = build_parser().parse_args(argv)
    except SystemExit as stop:  # --help, --version, usage errors (already one line)
        return int(stop.code or 0) if not isinstance(stop.code, str) else EXIT_USAGE
    logging.basicConfig(level=logging.INFO if args.verbose else logging.WARNING, format="%(levelname)s %(name)s: %(message)s")
    try:
        return args.func(args)
    except KeyboardInterrupt:
        sys.stderr.write("aif-traffic: interrupted\n")
        return 130
    except BrokenPipeError:  # the reader of stdout went away (| head): no message to a closed pipe
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return EXIT_FAILED
    except Exception as err:  # noqa: BLE001 - every failure is one line; -v logs the traceback
        if args.verbose:
            log.exception("traceback")
        status, message = _failure(err)
        sys.stderr.write(f"aif-traffic: error: {_one_line(message)}\n")
        return status


if __name__ == "__main__":
    sys.exit(main())

"""Many runs that never lose one: scenarios × seeds × grid values on processes or a Dask cluster.

Every run writes its CSV (and a traffic run its road-users CSV), then its JSON sidecar, each to a
temporary name renamed into place; the sidecar (written last) carries a key of what was run and the
SHA-256 of each CSV, so a rerun of the same
batch skips exactly the runs that finished, removes partial files and redoes the rest.
``DIR/runs.csv`` (one row per run) is rewritten atomically whenever a run ends.  The bytes of a
run's CSV depend only on its scenario, backend, seed and grid values.
"""

from __future__ import annotations

import contextlib
import csv as csv_module
import hashlib
import importlib.metadata
import itertools
import json
import logging
import multiprocessing as mp
import os
import queue
import re
import time
import traceback
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Sequence

from aif_traffic import io
from aif_traffic.scenario import ScenarioError, load_scenario

log = logging.getLogger(__name__)

RUNS_FILE = "runs.csv"
LOCK_FILE = ".aif-traffic-batch.lock"  # held (flock) by the batch writing into its folder
MAX_RUNS = 1_000_000  # seeds x grid values x scenarios in one batch
_PARTIAL = re.compile(r"\.(.+)\.[A-Za-z0-9_]+\.part")  # io.atomic_write_text's ".<name>.<random>.part"


def package_version() -> str:
    """The installed package's version (from its metadata; part of every run's resume key)."""
    try:
        return importlib.metadata.version("aif_traffic")
    except importlib.metadata.PackageNotFoundError:
        return "unknown"


@dataclass(frozen=True)
class RunSpec:
    """One run of a batch."""

    scenario_file: str
    seed: int
    backend: str
    grid: tuple[tuple[str, str], ...]  # (key, value text) in grid order
    overrides: tuple[str, ...]  # --set assignments applied before the grid's
    name: str  # the scenario's name
    csv: str  # output path
    fcd: bool = False  # SUMO: also its fcd-output, seed<k>.fcd.xml beside the CSV

    @property
    def assignments(self) -> list[str]:
        return list(self.overrides) + [f"{k}={v}" for k, v in self.grid]

    def key(self) -> str:
        """What determines the run's bytes: the scenario file's content, overrides, grid, seed, backend
        and the package's version (a new version redoes the runs of an old one)."""
        text = Path(self.scenario_file).read_bytes()
        what = [hashlib.sha256(text).hexdigest(), self.assignments, self.seed, self.backend, package_version()]
        blob = json.dumps(what + (["fcd"] if self.fcd else []))
        return hashlib.sha256(blob.encode()).hexdigest()


@dataclass
class RunRecord:
    """What became of one run (a row of runs.csv)."""

    spec: RunSpec
    status: str  # ok | failed | skipped (finished by an earlier batch)
    error: str = ""
    metrics: dict[str, Any] = field(default_factory=dict)
    seconds: float = 0.0


# -- parsing the command line ------------------------------------------------------------------
MAX_SEED = 2**32 - 1  # numpy's and SUMO's seed range


def parse_seeds(text: str, limit: int = MAX_RUNS) -> list[int]:
    """``0-9``, ``3``, ``0,2,5`` or ``0-3,8``: at most ``limit`` distinct seeds in [0, 2^32 - 1],
    counted from the ranges before any list is built."""
    ranges: list[tuple[int, int]] = []
    if len(text) > 10_000:
        raise ScenarioError("--seeds", "", "at most 10000 characters of seeds", found=f"{len(text)} characters")
    for part in text.split(","):
        part = part.strip()
        try:
            if "-" in part[1:]:
                cut = part.index("-", 1)
                lo, hi = int(part[:cut]), int(part[cut + 1:])
            else:
                lo = hi = int(part)
        except ValueError:
            raise ScenarioError("--seeds", "", "seeds such as 0-9, 3 or 0,2,5", text) from None
        if lo < 0 or hi < 0:
            raise ScenarioError("--seeds", "", "non-negative seeds", text)
        if hi < lo:
            raise ScenarioError("--seeds", "", "ranges LOW-HIGH with LOW <= HIGH", part)
        if hi > MAX_SEED:
            raise ScenarioError("--seeds", "", f"seeds at most {MAX_SEED}", part)
        ranges.append((lo, hi))
    if sum(hi - lo + 1 for lo, hi in ranges) > limit:
        raise ScenarioError("--seeds", "", f"at most {limit} seeds in one batch", text)
    return list(dict.fromkeys(s for lo, hi in ranges for s in range(lo, hi + 1)))


def split_values(text: str) -> list[str]:
    """Split ``V1,V2,...`` on the commas that are not inside brackets, braces or quotes."""
    out, depth, quote, cur = [], 0, "", ""
    for ch in text:
        if quote:
            quote = "" if ch == quote else quote
        elif ch in "\"'":
            quote = ch
        elif ch in "[{":
            depth += 1
        elif ch in "]}":
            depth -= 1
        elif ch == "," and depth == 0:
            out.append(cur.strip())
            cur = ""
            continue
        cur += ch
    out.append(cur.strip())
    return [v for v in out if v]


def parse_grid(items: Sequence[str]) -> list[tuple[str, list[str]]]:
    """``KEY=V1,V2`` items -> [(key, [values])]."""
    grid = []
    for item in items:
        if "=" not in item:
            raise ScenarioError("--grid", item, "KEY=V1,V2,...")
        key, values = item.split("=", 1)
        vals = split_values(values)
        if not vals:
            raise ScenarioError("--grid", key.strip(), "at least one value")
        grid.append((key.strip(), vals))
    return grid


def grid_value(text: str) -> Any:
    """A grid value as the scenario sees it (TOML), for runs.csv and folder names."""
    from aif_traffic.scenario import parse_value

    return parse_value(text)


def _slug(grid: tuple[tuple[str, str], ...]) -> str:
    text = ",".join(f"{k}={grid_value(v)}" for k, v in grid)
    return "".join(c if c.isalnum() or c in "=,.-_+" else "_" for c in text)


def expand(scenario_files: Sequence[str], seeds: Sequence[int], grid: Sequence[tuple[str, list[str]]],
           out_dir: str | Path, backend: str | None = None, overrides: Sequence[str] = (),
           fcd: bool = False) -> list[RunSpec]:
    """The cross product of scenarios, grid values and seeds, each validated before anything runs.

    Outputs: ``DIR/<scenario>/<backend>/seed<k>.csv``, or ``DIR/<scenario>/<backend>/<grid>/seed<k>.csv``
    when there is a grid (``fcd``: and SUMO's fcd-output ``seed<k>.fcd.xml`` beside it, SUMO runs
    only).  Raises :class:`ScenarioError` for the first combination that does not validate.
    """
    from aif_traffic.scenario import resolve_scenario

    specs = []
    out_dir = io.output_dir(out_dir)
    n_combos = 1
    for _, vals in grid:
        n_combos *= len(vals)
    if n_combos * len(seeds) * len(scenario_files) > MAX_RUNS:
        raise ScenarioError("batch", "", f"at most {MAX_RUNS} runs (scenarios x grid values x seeds)",
                            found=f"{len(scenario_files)} x {n_combos} x {len(seeds)}")
    combos = list(itertools.product(*[[(k, v) for v in vals] for k, vals in grid])) or [()]
    for name in scenario_files:
        path = resolve_scenario(name)
        for combo in combos:
            assignments = list(overrides) + [f"{k}={v}" for k, v in combo]
            scenario = load_scenario(path, assignments)
            be = backend or scenario.world.backend
            if fcd and be != "sumo":
                raise ScenarioError("--fcd", "", f"runs on the sumo backend (SUMO writes fcd-output; {scenario.name} "
                                    f"runs on {be})")
            folder = Path(scenario.name) / be
            if combo:
                folder = folder / _slug(tuple(combo))
            for seed in seeds:
                csv = io.path_under(out_dir, folder / f"seed{seed}.csv")
                specs.append(RunSpec(str(path), seed, be, tuple(combo), tuple(overrides), scenario.name, str(csv), fcd))
    seen: set[str] = set()
    for dup in (s.csv for s in specs):
        if dup in seen:
            raise ScenarioError("batch", "", "scenarios with distinct names (two runs would write the same file)", dup)
        seen.add(dup)
    return specs


# -- one run -------------------------------------------------------------------------------------
def _sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def _users_match(csv: Path, batch_info: dict) -> bool:
    """The road-users CSV beside ``csv`` matches the checksum the sidecar records (a run without
    one records none)."""
    from aif_traffic.runner import road_users_path

    want = batch_info.get("road_users_sha256")
    return want is None or (road_users_path(csv).is_file() and want == _sha256(road_users_path(csv)))


def _fcd_matches(csv: Path, batch_info: dict) -> bool:
    """The fcd-output beside ``csv`` matches the checksum the sidecar records (none recorded: no --fcd)."""
    from aif_traffic.adapters.sumo_options import SumoRun

    want = batch_info.get("fcd_sha256")
    path = SumoRun.beside(csv).fcd_path
    return want is None or (path.is_file() and want == _sha256(path))


def finished(spec: RunSpec) -> dict | None:
    """The sidecar of a run that completed with this spec (key and checksums of its CSVs and
    fcd-output match), else None."""
    csv = Path(spec.csv)
    side = csv.with_suffix(".json")
    if not (csv.is_file() and side.is_file()):
        return None
    try:
        data = json.loads(side.read_text())
        info = data.get("batch", {})
        if (info.get("key") == spec.key() and info.get("csv_sha256") == _sha256(csv) and _users_match(csv, info)
                and _fcd_matches(csv, info)):
            return data
    except (ValueError, KeyError, OSError, AttributeError):
        return None  # unreadable or foreign sidecar: the run is redone
    return None


def execute(spec: RunSpec) -> RunRecord:
    """Run one spec and write its CSV and sidecar (atomically, sidecar last).  Never raises: a
    failure is returned as a record with the error message."""
    from aif_traffic.adapters.sumo_options import SumoRun
    from aif_traffic.runner import road_users_path, run_scenario

    start = time.perf_counter()
    try:
        scenario = load_scenario(spec.scenario_file, spec.assignments)
        csv = Path(spec.csv)
        sumo_run = SumoRun.beside(csv, fcd=spec.fcd) if spec.backend == "sumo" else None  # SUMO's outputs beside it
        traj = run_scenario(scenario, seed=spec.seed, backend=spec.backend, sumo_run=sumo_run)
        io.atomic_write_text(csv, traj.csv_text())
        side = traj.sidecar()
        side["batch"] = {"key": spec.key(), "csv_sha256": _sha256(csv), "grid": dict(spec.grid),
                         "overrides": list(spec.overrides)}
        if spec.fcd:
            side["batch"]["fcd_sha256"] = _sha256(sumo_run.fcd_path)
        users = traj.road_users_csv_text()
        if users is not None:
            side["batch"]["road_users_sha256"] = _sha256(io.atomic_write_text(road_users_path(csv), users))
        io.write_json(csv.with_suffix(".json"), side)
        return RunRecord(spec, "ok", metrics=traj.metrics, seconds=time.perf_counter() - start)
    except Exception as err:  # noqa: BLE001 - a failed run is data, not a crash of the batch
        log.debug("run %s failed:\n%s", spec.csv, traceback.format_exc())
        return RunRecord(spec, "failed", error=f"{type(err).__name__}: {err}".replace("\n", " "),
                         seconds=time.perf_counter() - start)


def remove_partials(out_dir: Path, specs: Sequence[RunSpec]) -> int:
    """Delete the temporary files that this batch's own writes leave when they are killed:
    ``.<name>.<random>.part`` regular files next to each run's CSV and sidecar and next to
    runs.csv.  Nothing else is touched (a user's ``notes.part``, a folder ending in ``.part``)."""
    from aif_traffic.runner import road_users_path

    names: dict[Path, set[str]] = {out_dir: {RUNS_FILE}}
    for spec in specs:
        csv = Path(spec.csv)
        names.setdefault(csv.parent, set()).update((csv.name, csv.with_suffix(".json").name, road_users_path(csv).name))
    n = 0
    for folder, ours in names.items():
        try:
            entries = list(os.scandir(folder))
        except (FileNotFoundError, NotADirectoryError):
            continue
        for entry in entries:
            m = _PARTIAL.fullmatch(entry.name)
            if m and m.group(1) in ours and entry.is_file(follow_symlinks=False):
                with contextlib.suppress(FileNotFoundError):
                    os.unlink(entry.path)
                    n += 1
    return n


@contextlib.contextmanager
def locked(out_dir: Path):
    """Hold an exclusive lock on ``out_dir`` (``flock`` of its LOCK_FILE) while a batch writes into it.
    A second batch on the same folder gets a one-line :class:`ScenarioError`; the lock goes with the
    process (also when it is killed)."""
    try:
        import fcntl
    except ImportError:  # no flock on this system: batches are not guarded against each other
        yield
        return
    path = out_dir / LOCK_FILE
    try:
        fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o644)
    except OSError as err:
        raise ScenarioError("--out", "", f"a folder where a batch can create its lock file {path}",
                            found=err.strerror or str(err)) from None
    try:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            raise ScenarioError("--out", "", f"a folder no other batch is writing to ({out_dir})",
                                found=f"the lock {path} held by a running batch") from None
        yield
    finally:
        os.close(fd)


# -- engines ---------------------------------------------------------------------------------------
def _child(fn: Callable[[RunSpec], RunRecord], spec: RunSpec, results) -> None:
    results.put((spec.csv, fn(spec)))


def run_local(specs: Sequence[RunSpec], workers: int, on_done: Callable[[RunRecord], None],
              fn: Callable[[RunSpec], RunRecord] = execute) -> None:
    """One process per run, at most ``workers`` at a time (libsumo allows one simulation per
    process).  A process that dies without a result is recorded as failed with its exit code."""
    ctx = mp.get_context("fork") if "fork" in mp.get_all_start_methods() else mp.get_context()
    results = ctx.Queue()
    pending = list(specs)
    running: dict[str, tuple[Any, RunSpec]] = {}
    while pending or running:
        while pending and len(running) < max(1, workers):
            spec = pending.pop(0)
            proc = ctx.Process(target=_child, args=(fn, spec, results), daemon=True)
            proc.start()
            running[spec.csv] = (proc, spec)
        try:
            csv, record = results.get(timeout=0.2)
            proc, _ = running.pop(csv)
            proc.join()
            on_done(record)
        except queue.Empty:
            for csv, (proc, spec) in list(running.items()):
                if not proc.is_alive() and proc.exitcode is not None:
                    try:  # the result may have arrived just as the process ended
                        got, record = results.get(timeout=0.5)
                    except queue.Empty:
                        got = None
                    if got is not None:
                        running.pop(got)[0].join()
                        on_done(record)
                        continue
                    running.pop(csv)
                    on_done(RunRecord(spec, "failed", error=f"worker process died (exit code {proc.exitcode})"))


def run_dask(specs: Sequence[RunSpec], workers: int, on_done: Callable[[RunRecord], None],
             scheduler: str | None = None, fn: Callable[[RunSpec], RunRecord] = execute) -> None:
    """``client.map`` over a Dask cluster (``scheduler`` address), or a LocalCluster of ``workers``
    single-threaded processes.  Workers must see the same file system as this process."""
    from distributed import Client, LocalCluster, as_completed

    cluster = None
    if scheduler:
        client = Client(scheduler)
    else:
        cluster = LocalCluster(n_workers=max(1, workers), threads_per_worker=1, processes=True,
                               dashboard_address=None)
        client = Client(cluster)
    try:
        futures = client.map(fn, list(specs), pure=False)
        spec_of = {f.key: s for f, s in zip(futures, specs)}
        for future in as_completed(futures):
            try:
                on_done(future.result())
            except Exception as err:  # noqa: BLE001 - e.g. KilledWorker
                on_done(RunRecord(spec_of[future.key], "failed", error=f"{type(err).__name__}: {err}"))
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


# -- the batch ----------------------------------------------------------------------------------
@dataclass
class BatchResult:
    records: list[RunRecord]
    runs_csv: Path

    @property
    def failed(self) -> list[RunRecord]:
        return [r for r in self.records if r.status == "failed"]


def write_runs(path: Path, specs: Sequence[RunSpec], records: dict[str, RunRecord], grid_keys: Sequence[str],
               metric_order: Sequence[str] = ()) -> list[str]:
    """runs.csv: one row per run in batch order (runs not yet ended have status 'pending').

    Metric columns keep ``metric_order`` (the header of an earlier runs.csv of this folder) and
    add new ones in batch order, so a resumed batch keeps its columns where they were.  The
    ``csv`` and ``json`` paths are relative to runs.csv.  Returns the columns written.
    """
    fixed = ["scenario", "backend", "seed", *grid_keys, "status", "error", "csv", "json"]
    metric_keys = [k for k in metric_order if k not in fixed]
    for spec in specs:
        rec = records.get(spec.csv)
        if rec:
            metric_keys += [k for k in rec.metrics if k not in metric_keys and k not in fixed]
    columns = ["scenario", "backend", "seed"] + list(grid_keys) + ["status", "error"] + metric_keys + ["csv", "json"]
    rows = []
    for spec in specs:
        rec = records.get(spec.csv)
        rel = Path(os.path.relpath(spec.csv, path.parent)).as_posix()
        row: dict[str, Any] = {"scenario": spec.name, "backend": spec.backend, "seed": spec.seed,
                               "status": rec.status if rec else "pending", "error": rec.error if rec else "",
                               "csv": rel, "json": rel[: -len(".csv")] + ".json"}
        row.update({k: grid_value(v) for k, v in spec.grid})
        if rec:
            row.update({k: v for k, v in rec.metrics.items() if k not in fixed})
        rows.append(row)
    io.atomic_write_text(path, io.csv_text(columns, ({k: _cell(v) for k, v in r.items()} for r in rows)))
    return columns


def _previous_columns(path: Path) -> list[str]:
    """The header of an existing runs.csv (empty when there is none or it cannot be read)."""
    try:
        with open(path, encoding="utf-8", newline="") as f:
            return next(csv_module.reader([f.readline()]), [])
    except (OSError, UnicodeDecodeError, csv_module.Error):
        return []


def _cell(v: Any) -> Any:
    if isinstance(v, str):
        return '"' + v.replace('"', '""') + '"' if any(c in v for c in ',"\n') else v
    return v


def run_batch(specs: Sequence[RunSpec], out_dir: str | Path, workers: int = 1, engine: str = "local",
              scheduler: str | None = None, progress: Callable[[int, int, int, float], None] | None = None,
              fn: Callable[[RunSpec], RunRecord] = execute) -> BatchResult:
    """Run (or resume) a batch; returns every run's record.  ``progress(done, failed, total, eta_s)``:
    once before any run (the runs an earlier batch finished, ``eta_s`` NaN), then after each run."""
    out_dir = io.output_dir(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    with locked(out_dir):
        return _run_locked(specs, out_dir, workers, engine, scheduler, progress, fn)


def _run_locked(specs, out_dir: Path, workers, engine, scheduler, progress, fn) -> BatchResult:
    removed = remove_partials(out_dir, specs)
    if removed:
        log.info("removed %d partial files", removed)
    grid_keys = list(dict.fromkeys(k for s in specs for k, _ in s.grid))
    records: dict[str, RunRecord] = {}
    todo = []
    for spec in specs:
        side = finished(spec)
        if side is not None:
            records[spec.csv] = RunRecord(spec, "ok", metrics=side.get("metrics", {}))
        else:
            todo.append(spec)
    runs_csv = out_dir / RUNS_FILE
    order = write_runs(runs_csv, specs, records, grid_keys, _previous_columns(runs_csv))
    log.info("%d runs, %d already finished, %d to run", len(specs), len(specs) - len(todo), len(todo))
    start, done_now = time.perf_counter(), 0

    def on_done(record: RunRecord) -> None:
        nonlocal done_now, order
        records[record.spec.csv] = record
        done_now += 1
        order = write_runs(runs_csv, specs, records, grid_keys, order)
        if record.status == "failed":
            log.info("run failed: %s seed %d %s: %s", record.spec.name, record.spec.seed, dict(record.spec.grid),
                        record.error)
        if progress:
            rate = (time.perf_counter() - start) / done_now
            n_failed = sum(r.status == "failed" for r in records.values())
            progress(len(records), n_failed, len(specs), rate * (len(todo) - done_now))

    if progress:
        progress(len(records), 0, len(specs), float("nan"))
    if todo:
        if engine == "dask":
            run_dask(todo, workers, on_done, scheduler, fn)
        elif engine == "local":
            run_local(todo, workers, on_done, fn)
        else:
            raise ScenarioError("--engine", "", "local or dask", engine)
    return BatchResult([records[s.csv] for s in specs], runs_csv)


def load_runs(out_dir: str | Path) -> tuple[list[str], list[dict[str, str]]]:
    """runs.csv back as columns and rows of strings (pandas: ``pd.read_csv(DIR / "runs.csv")``)."""
    with open(Path(out_dir) / RUNS_FILE, newline="") as f:
        reader = csv_module.DictReader(f)
        return list(reader.fieldnames or []), list(reader)


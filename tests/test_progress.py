"""Progress of the long commands: a tqdm bar on a terminal, plain lines at most every 5 s elsewhere."""

from __future__ import annotations

import io as stdio
import subprocess
import sys
import time
from pathlib import Path

from aif_traffic.progress import LINE_INTERVAL, BarProgress, LineProgress, NoProgress, progress_bar


class FakeTty(stdio.StringIO):
    def isatty(self) -> bool:
        return True


class Clock:
    def __init__(self):
        self.now = 100.0

    def __call__(self) -> float:
        return self.now


def test_a_terminal_gets_a_tqdm_bar_redrawn_in_place():
    tty = FakeTty()
    with progress_bar(10, "batch", unit="run", stream=tty) as bar:
        assert isinstance(bar, BarProgress)
        for done in range(1, 11):
            bar.set(done, failed=0)
            time.sleep(0.002)
    text = tty.getvalue()
    assert "\r" in text and "10/10" in text and "failed=0" in text
    assert text.count("\n") <= 1  # one bar, redrawn on its line


def test_a_log_gets_plain_lines_at_most_every_five_seconds():
    out, clock = stdio.StringIO(), Clock()
    bar = LineProgress(100, "batch", "run", out, clock=clock)
    bar.set(0)
    for done in range(1, 101):  # one run every 0.5 s: 50 s in all
        clock.now += 0.5
        bar.set(done, failed=done // 10)
    bar.close()
    lines = out.getvalue().splitlines()
    assert "\r" not in out.getvalue()
    assert len(lines) == 1 + 50 / LINE_INTERVAL  # the start, then one per 5 s; the last already shows 100/100
    assert lines[0].startswith("batch:") and "0/100" in lines[0]
    assert "100/100" in lines[-1] and "failed=10" in lines[-1]


def test_a_log_gets_a_final_line_even_within_five_seconds():
    out, clock = stdio.StringIO(), Clock()
    with_bar = LineProgress(3, "animate", "frame", out, clock=clock)
    for done in (0, 1, 2, 3):
        clock.now += 0.1
        with_bar.set(done)
    with_bar.close()
    lines = out.getvalue().splitlines()
    assert len(lines) == 2 and "0/3" in lines[0] and "3/3" in lines[1]


def test_a_resumed_batch_counts_the_finished_runs_but_not_in_the_rate():
    out, clock = stdio.StringIO(), Clock()
    bar = LineProgress(8, "batch", "run", out, interval=0.0, clock=clock)
    bar.skip(6)
    clock.now += 10.0
    bar.set(7)
    bar.close()
    lines = out.getvalue().splitlines()
    assert "6/8" in lines[0] and "7/8" in lines[1]
    assert "10.00s/run" in lines[1] and "<00:10" in lines[1]  # one run in 10 s, one to go: not 8 runs in 10 s


def test_no_line_when_the_work_never_started():
    out = stdio.StringIO()
    LineProgress(5, "reproduce", "run", out).close()
    assert out.getvalue() == ""


def test_a_pipe_or_quiet_picks_lines_or_nothing():
    pipe = stdio.StringIO()
    with progress_bar(None, "reproduce", unit="run", stream=pipe) as bar:
        assert isinstance(bar, LineProgress)
        bar.set(2, 4)  # the total comes with the first callback
    assert "2/4" in pipe.getvalue().splitlines()[-1]
    quiet = FakeTty()
    with progress_bar(4, "batch", stream=quiet, enabled=False) as bar:
        assert isinstance(bar, NoProgress)
        bar.set(4)
    assert quiet.getvalue() == ""


def test_batch_under_a_non_terminal_stderr_writes_at_most_a_line_per_five_seconds(tmp_path, scenarios_dir):
    start = time.monotonic()
    proc = subprocess.run([sys.executable, "-m", "aif_traffic.cli", "batch", str(scenarios_dir / "occlusion_1c.toml"),
                           "--seeds", "0-3", "--set", "duration=0.2", "--workers", "2", "--out", str(tmp_path)],
                          capture_output=True, text=True)
    wall = time.monotonic() - start
    assert proc.returncode == 0, proc.stderr
    assert "\r" not in proc.stderr
    lines = [line for line in proc.stderr.splitlines() if line.startswith("batch:")]
    assert len(lines) <= wall / LINE_INTERVAL + 2, proc.stderr  # one per 5 s, plus the first and the last
    assert "0/4" in lines[0] and "4/4" in lines[-1] and "failed=0" in lines[-1]


def test_bench_reports_every_section(monkeypatch):
    from aif_traffic import bench

    fake = {"median_ms": 1.0, "p90_ms": 1.0, "rolled_out_particles": 1}
    monkeypatch.setattr(bench, "time_decisions", lambda *a, **k: dict(fake))
    monkeypatch.setattr(bench, "contingency_bench", lambda: dict(fake))
    monkeypatch.setattr(bench, "traffic_bench", lambda: dict(fake))
    monkeypatch.setattr(bench, "batch_throughput", lambda w: {"runs": 1})
    monkeypatch.setattr(bench, "peak_memory", lambda path: {"peak_rss_mb": 1.0})
    for quick in (True, False):
        calls = []
        result = bench.run_bench(quick, progress=lambda done, total, name: calls.append((done, total, name)))
        sections = bench.bench_sections(quick)
        assert [c[0] for c in calls] == list(range(len(sections) + 1))
        assert {c[1] for c in calls} == {len(sections)} and [c[2] for c in calls[1:]] == sections
        assert set(result) >= {"occlusion", "timesharing", "contingency", "traffic"}
        assert ("throughput" in result) == (not quick) and len(result.get("memory", {})) == (0 if quick else 3)


def test_bench_child_progress_lines_become_the_bar_and_the_rest_is_kept(capsys):
    from aif_traffic.bench import PROGRESS_PREFIX
    from aif_traffic.cli import _bench_child

    child = (f"import sys\nfor k in range(5): sys.stderr.write('{PROGRESS_PREFIX}%d 4 part %d\\n' % (k, k))\n"
             "sys.stderr.write('a warning\\n')\nprint('{\"ok\": 1}')\n")
    status, out, err = _bench_child([sys.executable, "-c", child, "--quick"], dict(__import__("os").environ))
    assert status == 0 and out.strip() == '{"ok": 1}' and err == "a warning\n"
    drawn = capsys.readouterr().err.splitlines()
    assert drawn[0].startswith("bench:") and "4/4" in drawn[-1] and PROGRESS_PREFIX not in "".join(drawn)


def test_animate_reports_every_frame(tmp_path):
    from aif_traffic.animate import animate_run
    from aif_traffic.cli import main

    assert main(["run", "occlusion_1c", "--set", "duration=0.6", "--out", str(tmp_path)]) == 0
    csv = Path(tmp_path) / "occlusion_1c" / "highway" / "seed0.csv"
    calls = []
    animate_run(csv, tmp_path / "a.gif", progress=lambda done, total: calls.append((done, total)))
    assert calls == [(k, 4) for k in range(5)]


def _fake_job(job):
    """A stand-in for reproduce._run (module level: the process pool pickles it by name)."""
    return job.key, job.seed, f"{job.key}/seed{job.seed}.csv", {"seed": job.seed}


def test_reproduce_reports_before_the_first_run_and_after_each(monkeypatch):
    from aif_traffic import reproduce

    monkeypatch.setattr(reproduce, "_run", _fake_job)
    calls = []
    jobs = [reproduce.Job(key, "unused.toml", seed, "out") for key in ("1a", "1b") for seed in range(2)]
    out = reproduce.run_jobs(jobs, 2, progress=lambda done, total: calls.append((done, total)))
    assert calls == [(k, 4) for k in range(5)]
    assert out["1b"] == [(0, "1b/seed0.csv", {"seed": 0}), (1, "1b/seed1.csv", {"seed": 1})]

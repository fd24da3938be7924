"""Every example runs from a clean checkout (they are the README's API documentation)."""

import re
import subprocess
import sys
from pathlib import Path

import pytest

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"


def run(name, tmp_path):
    proc = subprocess.run([sys.executable, str(EXAMPLES / name)], cwd=tmp_path, capture_output=True, text=True,
                          timeout=300)
    assert proc.returncode == 0, proc.stderr
    return proc.stdout


def test_run_scenario_example(tmp_path):
    out = run("run_scenario.py", tmp_path)
    assert (tmp_path / "out" / "example_run.csv").is_file() and (tmp_path / "out" / "example_run.json").is_file()
    left = float(re.search(r"moved ([0-9.]+) m left", out).group(1))
    assert left > 0.3  # even a 5 % prior makes the driver look behind the bus


def test_own_gymnasium_loop_example(tmp_path):
    out = run("own_loop.py", tmp_path)
    assert "any conflict False" in out and "belief in the pedestrian 1.00" in out
    assert float(re.search(r"closest approach ([0-9.]+) m", out).group(1)) >= 2.0


def test_custom_layout_example(tmp_path):
    out = run("custom_layout.py", tmp_path)
    right, left = (float(v) for v in re.search(r"moved ([0-9.]+) m right \(([0-9.]+) m left\)", out).groups())
    assert right > 0.2 and right > left + 0.2  # vans on the left: it moves right (the safe driver moves less than 1c's paper form)
    assert (tmp_path / "out" / "vans_on_the_left.gif").stat().st_size > 10_000


def test_sumo_traffic_example(tmp_path):
    out = run("sumo_traffic.py", tmp_path)
    assert "backend sumo" in out and "collision False" in out
    assert float(re.search(r"slowest ([0-9.]+) m/s", out).group(1)) < 6.0


def test_rl_loop_example(tmp_path):
    out = run("rl_loop.py", tmp_path)
    lines = dict(line.split(": ", 1) for line in out.strip().splitlines())
    assert set(lines) == {"aif_traffic/OccludedPedestrianNormalized-v0", "aif_traffic/GazeLaneNormalized-v0"}
    for env_id, fields in (("aif_traffic/OccludedPedestrianNormalized-v0", "(2, 14)"),
                           ("aif_traffic/GazeLaneNormalized-v0", "(2, 11)")):
        line = lines[env_id]
        assert f"observations {fields} float32" in line and "4 episodes" in line and "lengths [10]" in line, line
    occluded = float(re.search(r"mean return ([-0-9.]+)", lines["aif_traffic/OccludedPedestrianNormalized-v0"]).group(1))
    assert 5.0 < occluded < 15.0  # about 1 per step at the speed limit (no pedestrian in 1c's 2 s)


@pytest.mark.parametrize("name", sorted(p.name for p in EXAMPLES.glob("*.py")))
def test_every_example_is_tested(name):
    assert name in {"run_scenario.py", "own_loop.py", "custom_layout.py", "sumo_traffic.py", "rl_loop.py"}, \
        f"add a test for examples/{name}"

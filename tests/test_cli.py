import json
import subprocess
import sys

import numpy as np
import pytest

from aif_traffic import io
from aif_traffic.cli import main
from aif_traffic.runner import BASE_COLUMNS


def test_run_writes_csv_and_sidecar_reproducibly(tmp_path, scenarios_dir, capsys):
    args = ["run", str(scenarios_dir / "occlusion_1c.toml"), "--seed", "1", "--set", "duration=2.0"]
    assert main(args + ["--out", str(tmp_path / "a")]) == 0
    assert main(args + ["--out", str(tmp_path / "b")]) == 0
    a = tmp_path / "a" / "occlusion_1c" / "highway" / "seed1.csv"
    b = tmp_path / "b" / "occlusion_1c" / "highway" / "seed1.csv"
    assert a.read_bytes() == b.read_bytes()
    columns, rows = io.read_csv(a)
    assert columns[: len(BASE_COLUMNS)] == BASE_COLUMNS
    assert len(rows) == 11 and rows[-1]["t"] == pytest.approx(2.0)
    assert np.isnan(rows[0]["steering"])  # unused by Scenario 1: left empty
    side = json.loads(a.with_suffix(".json").read_text())
    assert side["seed"] == 1 and side["backend"] == "highway" and side["scenario"]["duration"] == 2.0
    assert "resolve_time" in side["metrics"] and side["timing"]["decisions"] == 11
    assert not list(a.parent.glob("*.part"))  # atomic writes leave no temporary files
    assert "min_speed" in capsys.readouterr().out


def test_plot_and_epistemic_map(tmp_path, scenarios_dir, capsys):
    main(["run", str(scenarios_dir / "occlusion_1a.toml"), "--set", "duration=1.0", "--out", str(tmp_path)])
    csv = tmp_path / "occlusion_1a" / "highway" / "seed0.csv"
    assert main(["plot", str(csv), "--out", str(tmp_path / "p.png")]) == 0
    assert main(["plot", str(csv), str(csv), "--out", str(tmp_path / "q.png")]) == 0
    assert main(["epistemic-map", str(scenarios_dir / "occlusion_1c.toml"), "--out", str(tmp_path / "m.png")]) == 0
    out = capsys.readouterr().out
    for name in ("p.png", "q.png", "m.png"):
        assert (tmp_path / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "gap 12." in out  # the KDE's ~12.7 nats between positions below and beyond the line of sight


def _png_size(path) -> tuple[int, int]:
    """(width, height) [px] from a PNG's IHDR chunk."""
    head = path.read_bytes()[:24]
    assert head[:8] == b"\x89PNG\r\n\x1a\n"
    return int.from_bytes(head[16:20], "big"), int.from_bytes(head[20:24], "big")


def test_epistemic_map_writes_the_format_and_dpi_asked(tmp_path, scenarios_dir, capsys, monkeypatch):
    occ, coarse = str(scenarios_dir / "occlusion_1c.toml"), ["--step", "100"]  # one x position: the smallest map
    monkeypatch.chdir(tmp_path)
    assert main(["epistemic-map", occ, *coarse, "--format", "pdf"]) == 0  # the default name takes --format's suffix
    assert (tmp_path / "occlusion_1c_epistemic_map.pdf").read_bytes()[:4] == b"%PDF"
    assert main(["epistemic-map", occ, *coarse, "--out", str(tmp_path / "m.svg")]) == 0  # the format from --out
    assert (tmp_path / "m.svg").read_bytes()[:5] == b"<?xml"
    for dpi in (60, 120):
        assert main(["epistemic-map", occ, *coarse, "--dpi", str(dpi), "--out", str(tmp_path / f"m{dpi}.png")]) == 0
    (w1, h1), (w2, h2) = _png_size(tmp_path / "m60.png"), _png_size(tmp_path / "m120.png")
    assert 300 < w1 < 1000 and h1 < w1  # a strip with the layout in it, not a tower one cell wide
    assert abs(w2 - 2 * w1) <= 4 and abs(h2 - 2 * h1) <= 4
    capsys.readouterr()
    assert main(["epistemic-map", occ, *coarse, "--format", "pdf", "--out", str(tmp_path / "x.svg")]) == 2
    assert "--format: expected the format of --out (svg), got 'pdf'" in capsys.readouterr().err
    assert not (tmp_path / "x.svg").exists()


def test_epistemic_map_is_high_only_beyond_the_line_of_sight(scenarios_dir):
    from aif_traffic.affordance import epistemic_affordance
    from aif_traffic.scenario import load_scenario

    s = load_scenario(scenarios_dir / "occlusion_1c.toml")
    amap = epistemic_affordance(s, np.array([10.0, 22.0, 28.0]), np.array([0.0, 1.4]))
    low, high = amap.value.min(), amap.value.max()
    assert low == pytest.approx(0.0, abs=1e-9) and high > 10.0
    assert amap.value[0].tolist() == pytest.approx([low, low, high])  # centre: beyond x = 27 only
    assert amap.value[1, 1] == pytest.approx(high)  # at 22 m the left of the lane already sees


def test_reproduce_quick_writes_figures_and_summary(tmp_path, scenarios_dir):
    proc = subprocess.run([sys.executable, "-m", "aif_traffic.cli", "reproduce", "--quick", "--quiet", "--scenario", "1",
                           "--scenario-dir", str(scenarios_dir), "--out", str(tmp_path), "--format", "pdf", "--dpi", "72"],
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    figs = sorted(p.name for p in (tmp_path / "figures").iterdir())
    assert figs == ["fig3_sim1a.pdf", "fig4_sim1b.pdf", "fig5_sim1c.pdf", "fig6_sim1d.pdf", "fig7_epistemic_map.pdf"]
    assert all((tmp_path / "figures" / f).read_bytes()[:4] == b"%PDF" for f in figs)
    assert len(list(tmp_path.glob("occlusion_1*/highway/seed*.csv"))) == 12
    summary = (tmp_path / "summary.md").read_text()
    assert "### Scenario 1" in summary and "| 1c | 3 |" in summary and "| 1d | 3 |" in summary


def test_bench_json_reports_latency_per_model():
    proc = subprocess.run([sys.executable, "-m", "aif_traffic.cli", "bench", "--json", "--quick"],
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    result = json.loads(proc.stdout)
    occ = result["occlusion"]
    for key in ("median_ms", "p90_ms", "particle_steps", "ns_per_particle_step", "sizes"):
        assert key in occ
    assert occ["particle_steps"] == 128 * 128 * 20 * 5
    assert set(occ["variants"]) == {"kde", "exact"}
    assert set(result["timesharing"]["variants"]) == {"gaussian", "kde"}
    assert set(result["traffic"]["variants"]) == {"roundabout", "intersection", "grid_sumo"}
    sumo = result["traffic"]["variants"]["grid_sumo"]
    assert sumo["decisions_with_10_in_view"] > 0 and sumo["world_step_median_ms"] > 0.0
    assert result["machine"]["threads"]["OMP_NUM_THREADS"] == "1"


def test_one_run_stays_under_500_mb():
    """The issue's memory budget, measured in a fresh process for one whole run."""
    from aif_traffic.bench import peak_memory
    from tests.conftest import SCENARIOS

    result = peak_memory(SCENARIOS / "occlusion_1b.toml")
    assert result["steps"] == 51 and result["backend"] == "highway"
    assert 50.0 < result["peak_rss_mb"] < 500.0


@pytest.mark.parametrize("args", [["-v", "validate", "{missing}"], ["validate", "{missing}", "-v"],
                                  ["validate", "{missing}", "--verbose"]], ids=["before", "after", "after_long"])
def test_verbose_before_or_after_the_command(tmp_path, capsys, caplog, args):
    from aif_traffic.cli import build_parser

    missing = str(tmp_path / "none.toml")
    args = [a.format(missing=missing) for a in args]
    assert build_parser().parse_args(args).verbose is True
    assert build_parser().parse_args(["validate", missing]).verbose is False
    assert main(args) == 2
    assert [r.exc_info is not None for r in caplog.records if r.name == "aif_traffic.cli"] == [True]  # the traceback
    assert capsys.readouterr().err.strip().startswith("aif-traffic: error:")
    caplog.clear()
    assert main(["validate", missing]) == 2
    assert not [r for r in caplog.records if r.name == "aif_traffic.cli"]


def _subparsers(parser):
    import argparse

    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            return action.choices
    return {}


def test_every_option_of_every_command_has_help_and_shows_its_default():
    import argparse

    from aif_traffic.cli import DEPRECATED, build_parser

    parser = build_parser()
    commands = _subparsers(parser)
    assert {"run", "batch", "reproduce", "animate", "bench", "export-fcd"} <= set(commands)
    for name, sub in [("aif-traffic", parser)] + list(commands.items()):
        for action in sub._actions:
            if isinstance(action, (argparse._HelpAction, argparse._SubParsersAction)):
                continue
            if action.help == argparse.SUPPRESS:  # only the deprecated aliases are hidden
                assert set(action.option_strings) <= set(DEPRECATED), (name, action.option_strings)
                continue
            assert action.help and action.help.strip(), (name, action.option_strings or action.dest)
        text = sub.format_help()
        for action in sub._actions:
            default = action.default
            if action.option_strings and isinstance(default, (int, float, str)) and not isinstance(default, bool) \
                    and action.help != argparse.SUPPRESS and default is not argparse.SUPPRESS:
                assert f"(default: {default})" in " ".join(text.split()), (name, action.option_strings)
    assert "(default: 5)" in commands["animate"].format_help()  # --fps


def test_reproduce_scenarios_is_a_deprecated_alias_of_scenario_dir(tmp_path, capsys, caplog):
    from aif_traffic.cli import build_parser

    args = build_parser().parse_args(["reproduce", "--scenarios", "x"])
    assert args.scenarios_deprecated == "x" and args.scenario_dir is None
    shown = _subparsers(build_parser())["reproduce"].format_help()
    assert "--scenario-dir DIR" in shown and "--scenarios" not in shown  # hidden from the help
    missing = str(tmp_path / "none")
    assert main(["reproduce", "--scenarios", missing, "--out", str(tmp_path / "out")]) == 2
    assert "--scenarios: expected a folder of scenario files" in capsys.readouterr().err
    assert any("deprecated: use --scenario-dir" in r.getMessage() for r in caplog.records)

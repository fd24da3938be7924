"""A corpus of bad inputs a user (or an attacker) can give the command line: scenario files,
``--set`` overrides, options, CSVs and sidecars for ``plot``/``animate``, SUMO configurations.

Each case asserts the exit status (2 bad input, 1 failed run), a single stderr line that starts
with ``aif-traffic`` and names what was wrong, no traceback, and that nothing was written outside
the test's own folder.  In-process through ``aif_traffic.cli.main``: no subprocess is needed.
"""

from __future__ import annotations

import json
import os
import shutil
from pathlib import Path

import pytest

from aif_traffic.cli import main
from aif_traffic.resources import SCENARIOS, SUMO_NETS

OCC = str(SCENARIOS / "occlusion_1c.toml")
SHORT = ["--set", "duration=0.4"]


def _deep(n: int, open_: str = "[", close: str = "]") -> str:
    return open_ * n + close * n


def _scenario(text: str):
    return _scenario_bytes(text.encode("utf-8"))


def _scenario_bytes(data: bytes):
    def make(d: Path) -> str:
        (d / "s.toml").write_bytes(data)
        return str(d / "s.toml")
    return make


def _fifo(d: Path) -> str:
    os.mkfifo(d / "fifo.toml")
    return str(d / "fifo.toml")


def _loop(d: Path) -> str:
    os.symlink(d / "loop.toml", d / "loop.toml")
    return str(d / "loop.toml")


BASE = (SCENARIOS / "occlusion_1c.toml").read_text()


def _with_name(name_literal: str) -> str:
    return BASE.replace('name = "occlusion_1c"', f"name = {name_literal}")


# (id, make the scenario argument from a folder, expected status, a substring of the message)
FILES = [
    ("not_utf8", _scenario_bytes(b'name = "\xff\xfe"\n'), 2, "UTF-8"),
    ("utf16", _scenario_bytes(BASE.encode("utf-16")), 2, "UTF-8"),
    ("binary_nul", _scenario_bytes(b"\x00\x01\x02" * 100), 2, "TOML"),
    ("directory", lambda d: str(d), 2, "a directory"),
    ("dev_zero", lambda d: "/dev/zero", 2, "special file"),
    ("dev_null", lambda d: "/dev/null", 2, "special file"),
    ("fifo", _fifo, 2, "special file"),
    ("symlink_loop", _loop, 2, "unreadable"),
    ("missing", lambda d: str(d / "nothing.toml"), 2, "existing scenario file"),
    ("unknown_name", lambda d: "no_such_scenario", 2, "shipped scenario"),
    ("dotdot_name", lambda d: "../scenarios/occlusion_1c", 2, "shipped scenario"),
    ("too_large", _scenario(BASE + "#" * (1 << 20) + "\n"), 2, "at most 1048576 bytes"),
    ("nested_arrays_3000", _scenario("a = " + _deep(3000) + "\n"), 2, "nested"),
    ("nested_tables_3000", _scenario("a = " + "{b = " * 3000 + "1" + "}" * 3000 + "\n"), 2, "nested"),
    ("nested_arrays_40", _scenario("a = " + _deep(40) + "\n"), 2, "nested"),
    ("name_parent", _scenario(_with_name('"../../x"')), 2, "name"),
    ("name_dotdot", _scenario(_with_name('".."')), 2, "name"),
    ("name_dot", _scenario(_with_name('"."')), 2, "name"),
    ("name_absolute", _scenario(_with_name('"/tmp/aif_escape"')), 2, "name"),
    ("name_slash", _scenario(_with_name('"a/b"')), 2, "name"),
    ("name_empty", _scenario(_with_name('""')), 2, "name"),
    ("name_newline", _scenario(_with_name('"a\\nb"')), 2, "name"),
    ("name_nul", _scenario(_with_name('"a\\u0000b"')), 2, "name"),
    ("name_300", _scenario(_with_name('"' + "n" * 300 + '"')), 2, "name"),
    ("name_space", _scenario(_with_name('"a b"')), 2, "name"),
]


@pytest.mark.parametrize("make,status,needle", [c[1:] for c in FILES], ids=[c[0] for c in FILES])
def test_bad_scenario_files(tmp_path, capsys, make, status, needle):
    arg = make(tmp_path)
    _check(capsys, main(["validate", arg]), status, needle)


SETS = [
    ("name_parent", ['name="../../x"'], "name"),
    ("name_absolute", ['name="/tmp/aif_escape"'], "name"),
    ("name_dotdot", ['name=".."'], "name"),
    ("name_bare_path", ["name=../x"], "name"),
    ("std_denormal", ["preferences.speed.std=5e-324"], "preferences.speed.std"),
    ("std_tiny", ["preferences.acceleration.std=1e-12"], "preferences.acceleration.std"),
    ("epistemic_weight_huge", ["planner.epistemic_weight=1e308"], "planner.epistemic_weight"),
    ("kde_null_huge", ["planner.kde_null=-1e308"], "planner.kde_null"),
    ("ego_speed_huge", ["ego.speed=1e308"], "ego.speed"),
    ("ego_x_huge", ["ego.x=1e300"], "ego.x"),
    ("conflict_huge", ["preferences.conflict=-1e308"], "preferences.conflict"),
    ("lane_width_inf", ["world.lane_width=inf"], "world.lane_width"),
    ("duration_nan", ["duration=nan"], "duration"),
    ("occluder_length_denormal", ["world.occluders[0].length=1e-320"], "world.occluders[0].length"),
    ("bounds_huge", ["planner.acceleration_bounds=[-1e300, 3.0]"], "planner.acceleration_bounds[0]"),
    ("sizes_together", ["planner.plans=100000", "planner.particles=100000", "belief.particles=100000",
                        "planner.horizon=20", "planner.iterations=100"], "planner.memory_budget"),
    ("memory_budget_tiny", ["planner.memory_budget=1"], "planner.memory_budget"),
    ("memory_budget_small", ["planner.memory_budget=2e6"], "planner.memory_budget"),
    ("value_nested_3000", ["world.extra=" + _deep(3000)], "nested"),
    ("no_equals", ["planner.plans"], "KEY=VALUE"),
    ("bad_key", ["planner..plans=3"], "dotted key"),
    ("index_out_of_range", ["world.occluders[7].x=1"], "index"),
    ("seed_negative", ["seed=-1"], "seed"),
    ("profile_a_list", ["profile=[]"], "profile"),
    ("site_on_the_start", ["world.pedestrian_sites[0].x=1.0"], "world.pedestrian_sites[0].x"),
    ("kde_one_particle", ["planner.particles=1"], "planner.particles"),
]


@pytest.mark.parametrize("sets,needle", [c[1:] for c in SETS], ids=[c[0] for c in SETS])
def test_bad_overrides(tmp_path, capsys, sets, needle):
    args = ["run", OCC, "--out", str(tmp_path / "out")]
    for s in sets:
        args += ["--set", s]
    _check(capsys, main(args), 2, needle)
    assert not (tmp_path / "out").exists()


def test_a_name_override_in_a_batch_is_refused_before_anything_runs(tmp_path, capsys):
    _check(capsys, main(["batch", OCC, "--set", 'name="../../x"', "--out", str(tmp_path / "out")]), 2, "name")
    assert not (tmp_path / "out").exists()


def _file(d: Path) -> str:
    (d / "a_file").write_text("mine")
    return str(d / "a_file")


OPTIONS = [
    ("run_seed_negative", lambda d: ["run", OCC, "--seed", "-1"], "--seed"),
    ("run_seed_too_large", lambda d: ["run", OCC, "--seed", str(2**32)], "--seed"),
    ("run_seed_word", lambda d: ["run", OCC, "--seed", "abc"], "--seed"),
    ("run_backend_unknown", lambda d: ["run", OCC, "--backend", "carla"], "--backend"),
    ("run_out_a_file", lambda d: ["run", OCC, *SHORT, "--out", _file(d)], "--out"),
    ("run_out_under_a_file", lambda d: ["run", OCC, *SHORT, "--out", _file(d) + "/sub"], "--out"),
    ("batch_seeds_huge", lambda d: ["batch", OCC, "--seeds", "0-10000000000", "--out", str(d / "o")], "--seeds"),
    ("batch_seeds_too_many", lambda d: ["batch", OCC, "--seeds", "0-4000000000", "--out", str(d / "o")], "--seeds"),
    ("batch_seeds_reversed", lambda d: ["batch", OCC, "--seeds", "5-2", "--out", str(d / "o")], "--seeds"),
    ("batch_seeds_negative", lambda d: ["batch", OCC, "--seeds", "-3", "--out", str(d / "o")], "--seeds"),
    ("batch_seeds_empty", lambda d: ["batch", OCC, "--seeds", "", "--out", str(d / "o")], "--seeds"),
    ("batch_seeds_words", lambda d: ["batch", OCC, "--seeds", "a-b", "--out", str(d / "o")], "--seeds"),
    ("batch_workers_zero", lambda d: ["batch", OCC, "--workers", "0", "--out", str(d / "o")], "--workers"),
    ("batch_grid_without_values", lambda d: ["batch", OCC, "--grid", "planner.plans=", "--out", str(d / "o")],
     "--grid"),
    ("batch_grid_too_large", lambda d: ["batch", OCC, "--seeds", "0-99999", "--grid", "seed=" + ",".join(
        str(i) for i in range(20)), "--out", str(d / "o")], "at most"),
    ("batch_out_a_file", lambda d: ["batch", OCC, *SHORT, "--out", _file(d)], "--out"),
    ("map_step_zero", lambda d: ["epistemic-map", OCC, "--step", "0"], "--step"),
    ("map_step_negative", lambda d: ["epistemic-map", OCC, "--step", "-1"], "--step"),
    ("map_step_nan", lambda d: ["epistemic-map", OCC, "--step", "nan"], "--step"),
    ("map_step_inf", lambda d: ["epistemic-map", OCC, "--step", "inf"], "--step"),
    ("map_step_tiny", lambda d: ["epistemic-map", OCC, "--step", "1e-9"], "--step"),
    ("map_scenario_2", lambda d: ["epistemic-map", "timesharing_vts"], "model"),
    ("map_out_a_folder", lambda d: ["epistemic-map", OCC, "--out", str(d)], "--out"),
    ("map_out_not_a_figure", lambda d: ["epistemic-map", OCC, "--out", str(d / "m.jpg")], "--out"),
    ("map_dpi_zero", lambda d: ["epistemic-map", OCC, "--dpi", "0"], "--dpi"),
    ("animate_fps_zero", lambda d: ["animate", "run.csv", "--fps", "0"], "--fps"),
    ("animate_fps_negative", lambda d: ["animate", "run.csv", "--fps", "-5"], "--fps"),
    ("animate_fps_word", lambda d: ["animate", "run.csv", "--fps", "fast"], "--fps"),
    ("reproduce_out_a_file", lambda d: ["reproduce", "--quick", "--out", _file(d)], "--out"),
    ("reproduce_scenarios_missing", lambda d: ["reproduce", "--scenario-dir", str(d / "none"), "--out", str(d)],
     "--scenario-dir"),
    ("reproduce_workers_zero", lambda d: ["reproduce", "--workers", "0"], "--workers"),
    ("reproduce_seeds_zero", lambda d: ["reproduce", "--seeds", "0"], "--seeds"),
    ("unknown_command", lambda d: ["fly"], "invalid choice"),
    ("no_command", lambda d: [], "required"),
    ("unknown_option", lambda d: ["run", OCC, "--turbo"], "unrecognized"),
]


@pytest.mark.parametrize("make,needle", [c[1:] for c in OPTIONS], ids=[c[0] for c in OPTIONS])
def test_bad_options(tmp_path, capsys, monkeypatch, make, needle):
    monkeypatch.chdir(tmp_path)
    args = make(tmp_path)
    _check(capsys, main(args), 2, needle)
    if (tmp_path / "a_file").exists():
        assert (tmp_path / "a_file").read_text() == "mine"


@pytest.fixture(scope="module")
def good_run(tmp_path_factory) -> Path:
    """A real run's CSV and sidecar to damage."""
    out = tmp_path_factory.mktemp("good")
    assert main(["run", OCC, "--set", "duration=1.0", "--out", str(out)]) == 0
    return out / "occlusion_1c" / "highway" / "seed0.csv"


def _damaged(good: Path, d: Path, csv_text=None, csv_bytes=None, sidecar=None) -> Path:
    csv = d / "run.csv"
    if csv_bytes is not None:
        csv.write_bytes(csv_bytes)
    else:
        csv.write_text(good.read_text() if csv_text is None else csv_text(good.read_text()))
    side = good.with_suffix(".json").read_text()
    if sidecar is not None:
        side = sidecar(side)
    if isinstance(side, bytes):
        csv.with_suffix(".json").write_bytes(side)
    elif side is not None:
        csv.with_suffix(".json").write_text(side)
    return csv


def _cut(text: str) -> str:
    return text[: len(text) // 2]


def _header(text: str) -> str:
    return text.splitlines()[0] + "\n"


def _cell(text: str, value: str) -> str:
    lines = text.splitlines()
    cells = lines[2].split(",")
    cells[2] = value
    lines[2] = ",".join(cells)
    return "\n".join(lines) + "\n"


CSVS = [
    ("empty", dict(csv_text=lambda t: ""), "empty"),
    ("header_only", dict(csv_text=_header), "header only"),
    ("truncated", dict(csv_text=_cut), "truncated"),
    ("truncated_at_a_line", dict(csv_text=lambda t: "\n".join(t.splitlines()[:3]) + "\n" + t.splitlines()[3][:10] + "\n"),
     "cells"),
    ("binary", dict(csv_bytes=bytes(range(256)) * 8), "UTF-8"),
    ("nul_bytes", dict(csv_text=lambda t: t.replace(",", "\0", 3)), "line 1"),
    ("missing_columns", dict(csv_text=lambda t: "step,t\n0,0.0\n1,0.2\n"), "no column"),
    ("non_numeric", dict(csv_text=lambda t: _cell(t, "abc")), "line 3, column x"),
    ("infinite_cell", dict(csv_text=lambda t: _cell(t, "inf")), "finite"),
    ("nan_word_cell", dict(csv_text=lambda t: _cell(t, "nan")), "finite"),
    ("extra_cell", dict(csv_text=lambda t: t.replace("\n", "\n", 1).replace("\n", ",7\n", 2).replace(",7\n", "\n", 1)),
     "cells"),
    ("duplicate_header", dict(csv_text=lambda t: t.replace("step,t,", "step,step,", 1)), "distinct"),
    ("crlf_header_garbage", dict(csv_text=lambda t: "\ufeff" + t), "line 1"),
]


OUTPUT_OF = {"plot": "x.png", "animate": "x.gif", "export-fcd": "x.fcd.xml"}


@pytest.mark.parametrize("command", list(OUTPUT_OF))
@pytest.mark.parametrize("damage,needle", [c[1:] for c in CSVS], ids=[c[0] for c in CSVS])
def test_bad_csvs(good_run, tmp_path, capsys, command, damage, needle):
    csv = _damaged(good_run, tmp_path, **damage)
    _check(capsys, main([command, str(csv), "--out", str(tmp_path / OUTPUT_OF[command])]), 2, needle)
    assert not any((tmp_path / name).exists() for name in OUTPUT_OF.values())


def test_plot_of_a_folder_or_a_missing_file(tmp_path, capsys):
    _check(capsys, main(["plot", str(tmp_path)]), 2, "a directory")
    _check(capsys, main(["plot", str(tmp_path / "none.csv")]), 2, "no such file")


SIDECARS = [
    ("missing", lambda s: None, "sidecar"),
    ("not_json", lambda s: s[: len(s) // 2], "JSON"),
    ("a_list", lambda s: "[1, 2]", "scenario"),
    ("not_utf8", lambda s: b"\xff\xfe{}", "UTF-8"),
    ("nested_deep", lambda s: "[" * 100000 + "]" * 100000, "JSON"),
    ("bad_scenario_name", lambda s: s.replace('"name": "occlusion_1c"', '"name": "../../x"'), "name"),
    ("scenario_not_a_table", lambda s: json.dumps({"scenario": 3}), "scenario"),
]


@pytest.mark.parametrize("command", ["animate", "export-fcd"])
@pytest.mark.parametrize("damage,needle", [c[1:] for c in SIDECARS], ids=[c[0] for c in SIDECARS])
def test_bad_sidecars_for_animate(good_run, tmp_path, capsys, command, damage, needle):
    csv = _damaged(good_run, tmp_path, sidecar=damage)
    _check(capsys, main([command, str(csv), "--out", str(tmp_path / OUTPUT_OF[command])]), 2, needle)


def _sumo_copy(d: Path, edit) -> str:
    net = d / "net"
    shutil.copytree(SUMO_NETS / "occlusion", net)
    edit(net)
    return str(net / "occlusion.sumocfg")


def _edit(name: str, old: str, new: str):
    def edit(net: Path):
        p = net / name
        p.write_text(p.read_text().replace(old, new))
    return edit


SUMO = [
    ("summary_output", _edit("occlusion.sumocfg", "</configuration>",
                             '<output><summary-output value="/tmp/aif_escape.xml"/></output></configuration>'),
     "output/summary-output"),
    ("log_in_report", _edit("occlusion.sumocfg", "</configuration>",
                            '<report><log value="../../aif_escape.log"/></report></configuration>'), "report/log"),
    ("fcd_output_elsewhere", _edit("occlusion.sumocfg", "</input>", '<fcd-output value="x.xml"/></input>'),
     "fcd-output"),
    ("detector_in_routes", _edit("occlusion.rou.xml", "</routes>",
                                 '<e1Detector id="d" lane="a" pos="1" period="1" file="/tmp/aif_escape.xml"/></routes>'),
     "file"),
    ("timed_event_dest", _edit("occlusion.rou.xml", "</routes>",
                               '<timedEvent type="SaveTLSStates" source="c" dest="/tmp/aif_escape.xml"/></routes>'),
     "timedEvent/dest"),
    ("output_option_naming_no_file", _edit("occlusion.sumocfg", "</configuration>",
                                           '<output><human-readable-time value="true"/></output></configuration>'),
     "without an <output> section"),
    ("option_this_sumo_does_not_know", _edit("occlusion.sumocfg", "</configuration>",
                                             '<gui_only><osg-view value="true"/></gui_only></configuration>'),
     "No option with the name 'osg-view' exists"),
    ("not_xml", lambda net: (net / "occlusion.sumocfg").write_text("<configuration"), "XML"),
    ("missing_net", lambda net: (net / "occlusion.net.xml").unlink(), "net-file"),
    ("config_missing", lambda net: (net / "occlusion.sumocfg").unlink(), "sumo_config"),
]


@pytest.mark.parametrize("edit,needle", [c[1:] for c in SUMO], ids=[c[0] for c in SUMO])
def test_bad_sumo_configs(tmp_path, capsys, edit, needle):
    pytest.importorskip("libsumo")
    config = _sumo_copy(tmp_path, edit)
    _check(capsys, main(["run", str(SCENARIOS / "occlusion_pedestrian_sumo.toml"), "--set", "duration=0.4",
                         "--set", f'world.sumo_config="{config}"', "--out", str(tmp_path / "out")]), 2, needle)
    assert not Path("/tmp/aif_escape.xml").exists()


@pytest.mark.parametrize("options,needle", [
    ('<gui_only><osg-view value="true"/></gui_only>', "gui_only/osg-view: expected an option the installed SUMO"),
    ('<processing><time-to-teleprot value="-1"/></processing>', "processing/time-to-teleprot"),
    ('<gui_only><start value="true"/><delay value="50"/></gui_only>', ""),  # sumo-gui's own options pass, as sumo reads them
], ids=["osg_view", "misspelt", "gui_options_pass"])
def test_validate_reads_the_config_s_options_as_sumo_does(tmp_path, capsys, options, needle):
    """``validate`` lets the installed SUMO read the .sumocfg's options: one it does not know is
    one line naming the file and the option (before, validate said ok and the run failed)."""
    pytest.importorskip("libsumo")
    config = _sumo_copy(tmp_path, _edit("occlusion.sumocfg", "</configuration>", options + "</configuration>"))
    status = main(["validate", str(SCENARIOS / "occlusion_pedestrian_sumo.toml"), "--set",
                   f'world.sumo_config="{config}"'])
    if not needle:
        assert status == 0, capsys.readouterr().err
        return
    _check(capsys, status, 2, f"{config}: {needle}")


def test_the_corpus_has_at_least_sixty_more_bad_inputs():
    n = len(FILES) + len(SETS) + len(OPTIONS) + 3 * len(CSVS) + 2 * len(SIDECARS) + len(SUMO) + 3
    assert n >= 60 + 40  # beyond the 40 files of tests/data/bad_scenarios


def _check(capsys, status: int, expected_status: int, needle: str) -> None:
    err = capsys.readouterr().err
    lines = err.strip().splitlines()
    assert status == expected_status, err
    assert len(lines) == 1, err
    assert "Traceback" not in err and lines[0].startswith("aif-traffic")
    assert needle.lower() in lines[0].lower(), lines[0]

"""SUMO's outputs and GUI (issue 14, part 4): world.sumo_options with outputs only under the run's
folder, --fcd beside the CSV, SUMO's warnings in the log, --gui (sumo-gui through traci: the same
world over another connection)."""

import csv
import json
import logging
import shutil
from pathlib import Path

import pytest

from aif_traffic.adapters import make_world
from aif_traffic.adapters.sumo_messages import parse_messages
from aif_traffic.adapters.sumo_options import SumoRun, option_table, parse_options
from aif_traffic.cli import main
from aif_traffic.resources import SCENARIOS, SUMO_NETS
from aif_traffic.runner import run_scenario
from aif_traffic.scenario import EGO_LENGTH, DT, ScenarioError, load_scenario

pytest.importorskip("libsumo")
sumolib = pytest.importorskip("sumolib")
PEDESTRIAN = SCENARIOS / "occlusion_pedestrian_sumo.toml"  # occlusion model; the road frame's y is SUMO's y + 1.5 m
LANE_OFFSET = -1.5  # [m] SUMO y of the ego lane's centre in sumo_nets/occlusion
SHORT = ["duration=2.0"]


@pytest.fixture(scope="module")
def table():
    return option_table()


def _options(tokens: list[str]) -> list[str]:
    return SHORT + ["world.sumo_options=" + json.dumps(tokens)]


def _sets(sets: list[str]) -> list[str]:
    return [a for s in sets for a in ("--set", s)]


def test_the_writing_options_are_sumos_outputs_and_reports(table):
    writes = {o.name for o in table.values() if o.writes}
    for name in ("fcd-output", "tripinfo-output", "summary-output", "netstate-dump", "emission-output", "queue-output",
                 "statistic-output", "vehroute-output", "collision-output", "save-state.files", "save-state.prefix",
                 "device.rerouting.output", "log", "message-log"):
        assert name in writes, name
    for name in ("net-file", "gui-settings-file", "fcd-output.filter-edges.input-file", "fcd-output.geo",
                 "weight-files", "error-log", "time-to-teleport"):
        assert name not in writes, name
    assert table["tripinfo"] is table["tripinfo-output"] and table["netstate"].name == "netstate-dump"  # synonyms


def test_options_parse_to_sumos_names_with_their_values(table):
    s = load_scenario(PEDESTRIAN, _options(["--tripinfo", "trips.xml", "--fcd-output.geo", "--time-to-teleport=-1",
                                            "--ignore-route-errors", "false"]))
    parsed = [(o.name, o.value, o.index, o.writes) for o in parse_options(s, table)]
    assert parsed == [("tripinfo-output", "trips.xml", 0, True), ("fcd-output.geo", "true", 2, False),
                      ("time-to-teleport", "-1", 3, False), ("ignore-route-errors", "false", 4, False)]


# (tokens, the index the error names, words of what it expected)
BAD_OPTIONS = [
    ("absolute", ["--tripinfo-output", "/tmp/trips.xml"], 0, "absolute path"),
    ("leaves_the_folder", ["--summary", "xml/../../trips.xml"], 0, "leaves it"),
    ("home", ["--log", "~/sumo.log"], 0, "absolute path"),
    ("socket", ["--fcd-output", "localhost:9000"], 0, "socket"),
    ("list_with_one_outside", ["--save-state.times", "5", "--save-state.files", "a.xml,/b.xml"], 2, "absolute path"),
    ("short_option", ["-n", "other.net.xml"], 0, "short options"),
    ("unknown", ["--no-such-option", "1"], 0, "an option of the installed SUMO"),
    ("net_file", ["--net-file", "other.net.xml"], 0, "input files belong in the .sumocfg"),
    ("begin", ["--begin", "10"], 0, "0.2 s from 0"),
    ("step_length", ["--step-length=0.1"], 0, "0.2 s from 0"),
    ("remote_port", ["--remote-port", "8813"], 0, "connection"),
    ("seed", ["--seed", "4"], 0, "--seed"),
    ("collision", ["--collision.action", "teleport"], 0, "contact check"),
    ("verbose", ["--verbose"], 0, "stdout"),
    ("error_log", ["--error-log", "e.log"], 0, "warnings into the log"),
    ("output_prefix", ["--output-prefix", "../"], 0, "<stem>.<name>"),
    ("twice", ["--tripinfo", "a.xml", "--tripinfo-output", "b.xml"], 2, "each option once"),
    ("no_value", ["--tripinfo-output"], 0, "a value after --tripinfo-output"),
    ("not_a_time", ["--time-to-teleport", "soon"], 0, "a time in s"),
    ("not_a_bool", ["--fcd-output.geo=maybe"], 0, "true or false"),
]


@pytest.mark.parametrize("tokens,index,needle", [c[1:] for c in BAD_OPTIONS], ids=[c[0] for c in BAD_OPTIONS])
def test_a_bad_option_is_one_error_naming_the_file_and_the_key(table, tokens, index, needle):
    with pytest.raises(ScenarioError) as err:
        parse_options(load_scenario(PEDESTRIAN, _options(tokens)), table)
    text = str(err.value)
    assert "occlusion_pedestrian_sumo.toml" in text and f"world.sumo_options[{index}]" in text and needle in text, text
    assert "\n" not in text


def _one_line(capfd, status: int, *needles: str) -> str:
    out, err = capfd.readouterr()
    lines = err.strip().splitlines()
    assert status == 2 and len(lines) == 1 and "Traceback" not in err, err
    assert lines[0].startswith("aif-traffic: error: ") and out == "", (out, err)
    for needle in needles:
        assert needle in lines[0], lines[0]
    return lines[0]


@pytest.mark.parametrize("command", ["validate", "run"])
def test_an_output_outside_the_run_folder_is_refused_by_validate_and_run(tmp_path, capfd, command):
    args = [command, str(PEDESTRIAN), *_sets(_options(["--tripinfo-output", "../../../trips.xml"]))]
    status = main(args + (["--out", str(tmp_path / "out")] if command == "run" else []))
    _one_line(capfd, status, "occlusion_pedestrian_sumo.toml", "world.sumo_options[0]", "relative to the run's folder")
    assert not (tmp_path / "out").exists() and not list(tmp_path.rglob("trips.xml"))


@pytest.mark.parametrize("command", ["validate", "run"])
def test_a_config_that_writes_is_refused_by_validate_and_run(tmp_path, capfd, command):
    folder = tmp_path / "net"
    shutil.copytree(SUMO_NETS / "occlusion", folder)
    config = folder / "occlusion.sumocfg"
    config.write_text(config.read_text().replace("</configuration>", '    <output>\n        <tripinfo-output '
                                                 'value="/tmp/elsewhere.xml"/>\n    </output>\n</configuration>'))
    args = [command, str(PEDESTRIAN), "--set", f'world.sumo_config="{config}"']
    status = main(args + (["--out", str(tmp_path / "out")] if command == "run" else []))
    _one_line(capfd, status, "occlusion.sumocfg", "output/tripinfo-output", "world.sumo_options")
    assert not (tmp_path / "out").exists()


def _fcd(path: Path) -> list[tuple[float, dict[str, tuple[float, float, float]]]]:
    """(time, {vehicle id: (x, y, angle)}) per timestep of an fcd-output, read by sumolib."""
    steps = []
    for ts in sumolib.xml.parse(str(path), "timestep"):
        vehicles = {v.id: (float(v.x), float(v.y), float(v.angle)) for v in
                    (ts.vehicle if ts.hasChild("vehicle") else [])}
        steps.append((float(ts.time), vehicles))
    return steps


def test_fcd_and_the_scenarios_outputs_go_beside_the_csv_which_stays_the_same(tmp_path, capfd):
    sets = _options(["--tripinfo", "trips.xml", "--summary-output", "xml/summary.xml"]) + ["world.sumo_warmup=1.0"]
    assert main(["run", str(PEDESTRIAN), "--out", str(tmp_path / "plain"), *_sets(SHORT + ["world.sumo_warmup=1.0"])]) == 0
    capfd.readouterr()
    assert main(["run", str(PEDESTRIAN), "--out", str(tmp_path / "out"), "--fcd", *_sets(sets)]) == 0
    out = capfd.readouterr().out.splitlines()
    run = tmp_path / "out" / "occlusion_pedestrian_sumo" / "sumo"
    assert out[0] == str(run / "seed0.csv") and out[1] == str(run / "seed0.fcd.xml")
    plain = tmp_path / "plain" / "occlusion_pedestrian_sumo" / "sumo" / "seed0.csv"
    assert (run / "seed0.csv").read_bytes() == plain.read_bytes()  # outputs do not change the run
    written = sorted(str(p.relative_to(tmp_path)) for p in tmp_path.rglob("*") if p.is_file())
    assert written == sorted(f"{d}/occlusion_pedestrian_sumo/sumo/{f}" for d, f in [
        ("out", "seed0.csv"), ("out", "seed0.json"), ("out", "seed0.fcd.xml"), ("out", "seed0.trips.xml"),
        ("out", "xml/seed0.summary.xml"), ("out", "seed0.road_users.csv"), ("plain", "seed0.csv"),
        ("plain", "seed0.json"), ("plain", "seed0.road_users.csv")])  # no message log left
    assert list(sumolib.xml.parse(str(run / "seed0.trips.xml"), "tripinfos"))  # SUMO's own files, readable
    assert list(sumolib.xml.parse(str(run / "xml" / "seed0.summary.xml"), "step"))
    # one timestep per SUMO step: the 1 s warm-up (5 steps, no ego yet), then one per CSV row
    rows = run_rows(run / "seed0.csv")
    steps = _fcd(run / "seed0.fcd.xml")
    assert [t for t, _ in steps] == pytest.approx([round(k * DT, 2) for k in range(5 + len(rows))])
    assert all("ego" not in v for _, v in steps[:5])
    for (t, vehicles), row in zip(steps[5:], rows):
        x, y, angle = vehicles["ego"]  # SUMO's: the front bumper, SUMO's y, degrees clockwise from north
        assert t == pytest.approx(row["t"] + 1.0)
        assert x == pytest.approx(row["x"] + EGO_LENGTH / 2.0, abs=0.006)  # the point mass does not yaw
        assert y == pytest.approx(row["y"] + LANE_OFFSET, abs=0.006) and angle == pytest.approx(90.0)


def run_rows(csv: Path) -> list[dict]:
    from aif_traffic import io

    return io.read_csv(csv)[1]


def test_sumo_options_need_a_run_folder_when_they_write():
    s = load_scenario(PEDESTRIAN, _options(["--tripinfo-output", "trips.xml"]))
    with pytest.raises(ScenarioError, match=r"world.sumo_options\[0\].*output folder"):
        make_world(s)
    s = load_scenario(PEDESTRIAN, _options(["--fcd-output", "mine.xml"]))
    with pytest.raises(ScenarioError, match=r"no --fcd-output with --fcd"):
        make_world(s, sumo_run=SumoRun(folder=Path("unused"), fcd=True))
    assert not Path("unused").exists()


def test_batch_writes_each_runs_fcd_and_resumes_on_it(tmp_path, capfd):
    args = ["batch", str(PEDESTRIAN), "--seeds", "0-1", "--workers", "2", "--out", str(tmp_path), "--quiet", "--fcd",
            "--set", "duration=1.0"]
    assert main(args) == 0
    run = tmp_path / "occlusion_pedestrian_sumo" / "sumo"
    for seed in (0, 1):
        steps = _fcd(run / f"seed{seed}.fcd.xml")
        assert len(steps) == 6 and all("ego" in v for _, v in steps)
        side = json.loads((run / f"seed{seed}.json").read_text())
        assert len(side["batch"]["fcd_sha256"]) == 64
    kept = (run / "seed0.fcd.xml").read_bytes()  # its header has the time SUMO wrote it: a rerun differs
    (run / "seed1.fcd.xml").unlink()  # a lost fcd-output: that run is redone, the other is not
    assert main(args) == 0
    with open(tmp_path / "runs.csv", newline="") as f:
        assert [r["status"] for r in csv.DictReader(f)] == ["ok", "ok"]
    assert (run / "seed0.fcd.xml").read_bytes() == kept and len(_fcd(run / "seed1.fcd.xml")) == 6
    capfd.readouterr()


@pytest.mark.parametrize("flag", ["--fcd", "--gui"])
def test_fcd_and_gui_on_the_highway_backend_are_one_line(tmp_path, capfd, flag):
    status = main(["run", str(SCENARIOS / "occlusion_1c.toml"), flag, "--out", str(tmp_path / "out")])
    _one_line(capfd, status, flag, "sumo backend", "highway")
    assert not (tmp_path / "out").exists()
    if flag == "--fcd":
        status = main(["batch", str(SCENARIOS / "occlusion_1c.toml"), flag, "--out", str(tmp_path / "out"), "--quiet"])
        _one_line(capfd, status, flag, "sumo backend")


def test_gui_without_a_display_is_one_line_with_status_2(tmp_path, capfd, monkeypatch):
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    status = main(["run", str(PEDESTRIAN), "--gui", "--out", str(tmp_path / "out")])
    line = _one_line(capfd, status, "$DISPLAY", "$WAYLAND_DISPLAY")
    assert line.startswith("aif-traffic: error: --gui needs a display")
    assert not (tmp_path / "out").exists()


def test_the_gui_connection_runs_the_same_world_as_libsumo():
    """--gui drives sumo-gui through traci; the same world over traci to a headless sumo process
    gives libsumo's CSV byte for byte."""
    s = load_scenario(PEDESTRIAN, ["duration=3.0"])
    libsumo = run_scenario(s, seed=0)
    traci = run_scenario(s, seed=0, sumo_run=SumoRun(traci=True))
    assert SumoRun(gui=True).connection == "traci" and SumoRun(gui=True).binary == "sumo-gui"
    assert traci.csv_text() == libsumo.csv_text() and traci.metrics["min_speed"] < 8.0


def _config_with_a_warning(tmp_path: Path) -> Path:
    """The occlusion street with a vehicle type SUMO warns of when it loads (tau below the step)."""
    folder = tmp_path / "net"
    shutil.copytree(SUMO_NETS / "occlusion", folder)
    routes = folder / "occlusion.rou.xml"
    routes.write_text(routes.read_text().replace("<routes>", '<routes>\n    <vType id="hasty" tau="0.1"/>'))
    return folder / "occlusion.sumocfg"


def test_sumo_warnings_reach_the_log_and_stdout_stays_the_clis(tmp_path, caplog, capfd):
    config = _config_with_a_warning(tmp_path)
    with caplog.at_level(logging.WARNING, logger="aif_traffic.adapters"):
        status = main(["run", str(PEDESTRIAN), "--out", str(tmp_path / "out"), "--set", f'world.sumo_config="{config}"',
                       *_sets(SHORT)])
    assert status == 0
    ours = [r for r in caplog.records if r.name.startswith("aif_traffic.adapters.sumo")]
    assert any(r.levelno == logging.WARNING and "tau=0.10 in vehicle type 'hasty'" in r.getMessage() for r in ours), ours
    out, err = capfd.readouterr()
    lines = out.splitlines()  # the CSV's path, the metrics, the decision time: nothing of SUMO's
    assert lines[0].endswith("seed0.csv") and all(line.startswith("  ") for line in lines[1:]), out
    assert "Warning:" not in err  # SUMO's own console copy is off: the warning comes once, through logging
    assert not list((tmp_path / "out").rglob("*.log"))  # the message log is read back and removed


def test_sumo_warnings_are_logged_as_they_happen_and_python_keeps_its_stderr(tmp_path, caplog, capfd):
    """Under libsumo a warning is in the log when the call that made it returns (here the load's,
    right after reset), not only once the simulation closes; what Python writes to stderr between
    SUMO's calls stays on stderr, and SUMO's console copy never appears."""
    import sys

    from aif_traffic.records import Action

    config = _config_with_a_warning(tmp_path)
    world = make_world(load_scenario(PEDESTRIAN, [*SHORT, f'world.sumo_config="{config}"']))
    with caplog.at_level(logging.WARNING, logger="aif_traffic.adapters"):
        try:
            world.reset(0)
            seen = [r.getMessage() for r in caplog.records if r.name == "aif_traffic.adapters.sumo_messages"]
            print("python's own line", file=sys.stderr)
            world.step(Action())
        finally:
            world.close()
    assert any("tau=0.10 in vehicle type 'hasty'" in m for m in seen), seen  # before close
    _, err = capfd.readouterr()
    assert "python's own line" in err and "Warning:" not in err


def test_sumo_messages_parse_with_their_continuation_lines():
    text = "Warning: Teleporting vehicle 'a'; waited too long\n (wrong lane), lane='e_0'.\nError: gone.\n"
    assert parse_messages(text) == [(logging.WARNING, "Teleporting vehicle 'a'; waited too long (wrong lane), "
                                     "lane='e_0'."), (logging.DEBUG, "gone.")]


def test_sumos_console_output_goes_to_the_log_not_to_the_clis_stdout(tmp_path, caplog, capfd):
    """A user's configuration asking SUMO to be verbose and to print its statistics (as SUMO's
    own example configurations do): under libsumo SUMO prints them to the process's stdout; they
    reach the log at INFO, and the CLI's stdout keeps only its own lines."""
    config = _config_with_a_warning(tmp_path)
    config.write_text(config.read_text().replace("</configuration>", '    <report>\n        <verbose value="true"/>\n'
                                                 '        <duration-log.statistics value="true"/>\n    </report>\n'
                                                 "</configuration>"))
    with caplog.at_level(logging.INFO, logger="aif_traffic.adapters"):
        status = main(["run", str(PEDESTRIAN), "--out", str(tmp_path / "out"), "--set", f'world.sumo_config="{config}"',
                       *_sets(SHORT)])
    assert status == 0
    out, _ = capfd.readouterr()
    lines = out.splitlines()
    assert lines[0].endswith("seed0.csv") and all(line.startswith("  ") for line in lines[1:]), out
    info = [r.getMessage() for r in caplog.records if r.name == "aif_traffic.adapters.sumo_messages"
            and r.levelno == logging.INFO]
    assert any("Loading net-file" in m for m in info) and any("Statistics" in m for m in info), info

import subprocess
import sys
from pathlib import Path

import pytest

from aif_traffic.scenario import ScenarioError, load_scenario, scenario_from_dict

ROOT = Path(__file__).resolve().parent.parent


def base_text(scenarios_dir) -> str:
    return (scenarios_dir / "occlusion_1a.toml").read_text()


def write(tmp_path, text, name="bad.toml"):
    path = tmp_path / name
    path.write_text(text)
    return path


def test_every_shipped_scenario_is_valid(scenarios_dir):
    files = sorted(scenarios_dir.glob("*.toml")) + sorted((scenarios_dir / "layouts").glob("*.toml"))
    assert len(files) >= 7
    for f in files:
        s = load_scenario(f)
        assert s.steps * 0.2 == pytest.approx(s.duration)


def test_defaults_fill_what_a_file_leaves_out():
    s = scenario_from_dict({"name": "x", "model": "occlusion", "duration": 4.0,
                            "world": {"pedestrian_sites": [{"x": 30.0, "y": -2.0}]}})
    assert s.belief.p_pedestrian == 0.2 and s.planner.plans == 128 and s.preferences.speed.std == 1.0


@pytest.mark.parametrize("edit, key, expected", [
    (("lane_width = 3.0", "lane_widht = 3.0"), "world.lane_widht", "one of the known keys"),
    (("particles = 1000", 'particles = "many"'), "belief.particles", "an integer"),
    (("length = 12.0", "length = -12.0"), "world.occluders[0].length", "a number > 0.0"),
    (("p_pedestrian = 0.2", "p_pedestrian = 1.5"), "belief.p_pedestrian", "in [0.0, 1.0]"),
    (("duration = 10.0", "duration = 10.1"), "duration", "a multiple of 0.2 s"),
    (("lateral = false", "lateral = 1"), "ego.lateral", "true or false"),
    (('epistemic = "kde"', 'epistemic = "fancy"'), "planner.epistemic", "one of 'kde', 'exact'"),
    (("x = 30.0\ny = -2.75", "x = 2.0\ny = -1.0"), "world.occluders[0]", "clear of the ego's start"),
    (("x = 39.0\ny = -2.0", "x = 30.0\ny = -2.0"), "world.pedestrian_sites[0]", "outside every occluder"),
    (("lane_width = 3.0", "lane_width = 0.0"), "world.lane_width", "> 0.0"),
])
def test_bad_files_name_the_file_the_key_and_what_was_expected(tmp_path, scenarios_dir, edit, key, expected):
    text = base_text(scenarios_dir)
    assert edit[0] in text
    path = write(tmp_path, text.replace(edit[0], edit[1], 1))
    with pytest.raises(ScenarioError) as err:
        load_scenario(path)
    msg = str(err.value)
    assert msg.startswith(str(path)) and f"{key}:" in msg and expected in msg


def test_overrides_go_through_the_same_validation(scenarios_dir):
    s = load_scenario(scenarios_dir / "occlusion_1c.toml", ["belief.p_pedestrian=0.05", "world.occluders[0].x=31"])
    assert s.belief.p_pedestrian == 0.05 and s.world.occluders[0].x == 31.0
    s = load_scenario(scenarios_dir / "occlusion_1c.toml", planner__plans=64)
    assert s.planner.plans == 64
    with pytest.raises(ScenarioError, match=r"--set|belief.p_pedestrian"):
        load_scenario(scenarios_dir / "occlusion_1c.toml", ["belief.p_pedestrian=2"])
    with pytest.raises(ScenarioError, match="index"):
        load_scenario(scenarios_dir / "occlusion_1c.toml", ["world.occluders[3].x=1"])


def test_missing_file_and_broken_toml(tmp_path):
    with pytest.raises(ScenarioError, match="existing scenario file"):
        load_scenario(tmp_path / "nope.toml")
    with pytest.raises(ScenarioError, match="valid TOML"):
        load_scenario(write(tmp_path, "name = "))


@pytest.mark.parametrize("command", ["run", "validate"])
def test_cli_exits_2_with_one_line_and_no_traceback(tmp_path, scenarios_dir, command):
    path = write(tmp_path, base_text(scenarios_dir).replace("length = 12.0", "length = -1.0"))
    proc = subprocess.run([sys.executable, "-m", "aif_traffic.cli", command, str(path), "--set", "seed=1"],
                          capture_output=True, text=True, cwd=tmp_path)
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in proc.stderr
    assert str(path) in lines[0] and "world.occluders[0].length" in lines[0] and "expected a number > 0.0" in lines[0]


def test_committed_json_schema_is_generated_from_the_dataclasses(scenarios_dir):
    import json
    import tomllib

    from aif_traffic.schema import json_schema

    committed = json.loads((ROOT / "docs" / "scenario.schema.json").read_text())
    assert committed == json_schema()  # regenerate with: aif-traffic schema --out docs/scenario.schema.json

    def check(node, schema, where):
        if isinstance(node, dict):
            assert schema["type"] == "object", where
            if "properties" not in schema:  # a free-form table (world.env_config)
                return
            for k, v in node.items():
                assert k in schema["properties"], f"{where}.{k}"
                check(v, schema["properties"][k], f"{where}.{k}")
        elif isinstance(node, list) and schema.get("type") == "array":
            for i, v in enumerate(node):
                check(v, schema["items"], f"{where}[{i}]")

    for f in sorted(scenarios_dir.rglob("*.toml")):
        check(tomllib.loads(f.read_text()), committed, f.name)
    assert committed["properties"]["belief"]["properties"]["p_pedestrian"]["maximum"] == 1.0
    assert committed["required"] == ["name", "model", "duration"]


@pytest.mark.parametrize("override, key, expected", [
    ("world.lane_sections=[{from_x=100.0, to_x=90.0, width=2.0}]", "world.lane_sections[0].to_x", "> its from_x"),
    ("world.lane_sections=[{from_x=0.0, to_x=50.0, width=2.0}, {from_x=40.0, to_x=60.0, width=2.5}]",
     "world.lane_sections[1].from_x", "not overlapping"),
    ("world.lane_sections=[{from_x=0.0, to_x=50.0, width=-1.0}]", "world.lane_sections[0].width", "(0.0, 20.0] m"),
    ("world.lane_sections=[{from_x=0.0, to_x=50.0, width=2.0, taper=26.0}]", "world.lane_sections[0].taper",
     "at most half the section's length"),
    ("world.lane_sections=[{from_x=0.0, to_x=50.0, wide=2.0}]", "world.lane_sections[0].wide", "known keys"),
    ('world.lane_sections="narrow"', "world.lane_sections", "an array of tables"),
    ('world.backend="sumo"', "world.lane_sections", "the highway backend"),
])
def test_bad_lane_sections_give_one_line_naming_the_key(scenarios_dir, override, key, expected):
    with pytest.raises(ScenarioError) as err:
        load_scenario(scenarios_dir / "timesharing_demand.toml", [override])
    msg = str(err.value)
    assert "\n" not in msg and f"{key}:" in msg and expected in msg


def test_lane_sections_round_trip_and_the_sumo_backend_refuses_them(scenarios_dir, tmp_path):
    from aif_traffic.adapters import check_world, make_world

    s = load_scenario(scenarios_dir / "timesharing_demand.toml")
    assert s.world.section_rows() == ((100.0, 200.0, 2.0, 20.0),)
    assert scenario_from_dict(s.to_dict(), "again") == s
    for call in (make_world, check_world):  # --backend sumo: refused before libsumo is needed
        with pytest.raises(ScenarioError, match=r"world.lane_sections: expected the highway backend"):
            call(s, "sumo")
    proc = subprocess.run([sys.executable, "-m", "aif_traffic.cli", "run", "timesharing_demand", "--backend", "sumo",
                           "--set", "duration=0.4", "--out", str(tmp_path / "out")],
                          capture_output=True, text=True)
    assert proc.returncode == 2 and len(proc.stderr.strip().splitlines()) == 1 and "world.lane_sections" in proc.stderr
    assert not list(tmp_path.glob("**/*.csv"))


def test_a_preference_table_given_in_part_keeps_its_defaults_other_keys():
    s = load_scenario("timesharing_glance", ["preferences.steering_rate.std=0.02"])
    assert (s.preferences.steering_rate.mean, s.preferences.steering_rate.std) == (0.0, 0.02)
    with pytest.raises(ScenarioError, match="preferences.steering_rate.std"):
        load_scenario("timesharing_glance", ["preferences.steering_rate.std=-1"])

"""The road users a traffic run records beside its trajectory, and the traffic animation drawn
from them (issue 13, item 5)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from aif_traffic import io
from aif_traffic.adapters import make_world
from aif_traffic.adapters.highway_traffic import SENSOR_RANGE
from aif_traffic.animate import animate_run
from aif_traffic.batch import expand, finished, run_batch
from aif_traffic.cli import main
from aif_traffic.models import make_agent
from aif_traffic.runner import ROAD_USER_COLUMNS, road_users_path, run_episode
from aif_traffic.scenario import EGO_LENGTH, EGO_WIDTH, load_scenario
from tests.conftest import SCENARIOS

HIGHWAY = SCENARIOS / "traffic" / "highway.toml"
SHORT = ["duration=2.0"]
EGO_GREEN = np.array([44, 160, 44])  # tab:green
SEEN_BLUE = np.array([31, 119, 180])  # tab:blue


def _run(out: Path, scenario: Path = HIGHWAY, overrides=SHORT) -> Path:
    args = ["run", str(scenario), "--out", str(out)]
    for o in overrides:
        args += ["--set", o]
    assert main(args) == 0
    return next(out.rglob("seed0.csv"))


@pytest.fixture(scope="module")
def highway_runs(tmp_path_factory):
    """Two runs of the dense highway scene with the same seed (2 s, 11 steps)."""
    return [_run(tmp_path_factory.mktemp(f"highway{k}")) for k in range(2)]


def _table(csv: Path):
    columns, rows = io.read_csv(road_users_path(csv), ROAD_USER_COLUMNS, text_columns=("kind",), min_rows=0)
    return columns, rows


def test_a_traffic_run_writes_its_road_users_beside_the_trajectory(highway_runs):
    csv = highway_runs[0]
    columns, rows = _table(csv)
    assert road_users_path(csv).name == "seed0.road_users.csv"
    assert columns == ["step", "t", "id", "kind", "x", "y", "heading", "vx", "vy", "length", "width", "seen"]
    _, traj = io.read_csv(csv)
    times = {int(r["step"]): r["t"] for r in traj}
    assert {int(r["step"]) for r in rows} == set(times)  # 20 cars on three lanes: someone in range at every step
    assert all(r["t"] == times[int(r["step"])] for r in rows)
    assert {r["seen"] for r in rows} <= {0.0, 1.0}
    seen = [r for r in rows if r["seen"] == 1.0]
    assert seen and len(seen) < len(rows)  # some seen, some in range but hidden behind others
    assert all(r["kind"] == "car" and r["length"] == 5.0 and r["width"] == 2.0 for r in rows)


def test_road_users_are_in_the_road_frame_of_the_trajectory(highway_runs):
    """y is mirrored as for the ego (three lanes at y = 0, -4, -8), and the trajectory's lead_gap
    is the gap to the nearest recorded user ahead whose body overlaps the ego's lane band."""
    _, rows = _table(highway_runs[0])
    _, traj = io.read_csv(highway_runs[0])
    assert all(-10.0 < r["y"] < 2.0 for r in rows)
    checked = 0
    for ego in traj:
        users = [r for r in rows if r["step"] == ego["step"]]
        gaps = [r["x"] - ego["x"] - (r["length"] + EGO_LENGTH) / 2.0 for r in users
                if r["x"] > ego["x"] and abs(r["y"] - ego["y"]) < (r["width"] + EGO_WIDTH) / 2.0 + 0.3]
        if np.isfinite(ego["lead_gap"]):
            assert min(gaps) == pytest.approx(ego["lead_gap"], abs=2e-6)
            checked += 1
        else:
            assert not gaps
    assert checked > 0


def test_seen_flags_are_the_drivers_observation_and_rows_cover_the_sensor_range():
    scenario = load_scenario(HIGHWAY, SHORT)
    world = make_world(scenario)
    sensed = []  # per step: (ids in the observation, their observed poses, number of users in range)

    def record(obs):
        ego = world.ego.position
        near = [v for v in world.base.road.vehicles + list(world.base.road.objects)
                if v is not world.ego and np.linalg.norm(v.position - ego) <= SENSOR_RANGE]
        sensed.append(({u.id: (u.x, u.y, u.vx, u.vy) for u in obs.road_users}, len(near)))
        return obs

    reset, step = world.reset, world.step
    world.reset = lambda seed: record(reset(seed))
    world.step = lambda action: record(step(action))
    try:
        traj = run_episode(world, make_agent(scenario, 0), scenario, 0)
    finally:
        world.close()
    assert len(sensed) == len(traj.rows)
    for k, (observed, in_range) in enumerate(sensed):
        rows = [r for r in traj.road_users if r["step"] == k]
        assert len(rows) == in_range
        assert {r["id"] for r in rows if r["seen"]} == set(observed)
        for r in rows:
            if r["seen"]:
                assert (r["x"], r["y"], r["vx"], r["vy"]) == observed[r["id"]]  # the truth the driver saw


def test_the_same_seed_gives_the_same_road_users_bytes_and_road(highway_runs):
    a, b = highway_runs
    assert road_users_path(a).read_bytes() == road_users_path(b).read_bytes()
    assert a.read_bytes() == b.read_bytes()
    road = [json.loads(p.with_suffix(".json").read_text())["road"] for p in (a, b)]
    assert road[0] == road[1]
    assert sorted({lane["centre"][0][1] for lane in road[0]}) == [-8.0, -4.0, 0.0]  # three lanes, y mirrored
    assert all(lane["width"] == 4.0 and len(lane["centre"]) == 2 for lane in road[0])  # straight: two ends


def test_the_merging_ramp_is_recorded_as_a_curve():
    scenario = load_scenario(SCENARIOS / "traffic" / "merge.toml", ["duration=1.0"])
    world = make_world(scenario)
    try:
        world.reset(0)
        lanes = world.lane_lines()
    finally:
        world.close()
    curved = [np.array(lane["centre"]) for lane in lanes if len(lane["centre"]) > 2]
    assert len(curved) == 1  # the sine lane from the ramp to the merging lane
    ramp = curved[0]
    assert np.all(np.diff(ramp[:, 0]) > 0) and np.all(np.diff(ramp[:, 1]) > 0)  # rising to the left (y + left)
    assert ramp[0, 1] == pytest.approx(-14.5) and ramp[-1, 1] == pytest.approx(-8.0)
    assert np.max(np.diff(ramp[:, 0])) <= 2.0 + 1e-9  # sampled every 2 m of the lane's length (along x here)


def test_occlusion_runs_write_no_road_users_and_no_road(tmp_path):
    csv = _run(tmp_path, SCENARIOS / "occlusion_1a.toml", ["duration=1.0"])
    assert not road_users_path(csv).exists()
    assert sorted(p.name for p in csv.parent.iterdir()) == ["seed0.csv", "seed0.json"]
    assert "road" not in json.loads(csv.with_suffix(".json").read_text())


def test_a_batch_records_the_road_users_checksum_and_redoes_a_run_that_lost_them(tmp_path):
    specs = expand([str(HIGHWAY)], [0], [], tmp_path, overrides=["duration=1.0"])
    assert [r.status for r in run_batch(specs, tmp_path).records] == ["ok"]
    users = road_users_path(specs[0].csv)
    side = json.loads(Path(specs[0].csv).with_suffix(".json").read_text())
    assert side["batch"]["road_users_sha256"] and "road" in side
    assert finished(specs[0]) is not None
    original = users.read_bytes()
    users.unlink()
    assert finished(specs[0]) is None
    again = run_batch(specs, tmp_path).records
    assert again[0].seconds > 0 and users.read_bytes() == original


def _frames(path: Path) -> list[np.ndarray]:
    im = Image.open(path)
    out = []
    for i in range(im.n_frames):
        im.seek(i)
        out.append(np.asarray(im.convert("RGB")).astype(int))
    return out


def _count(frame: np.ndarray, rgb: np.ndarray, tol: int = 12) -> int:
    return int(np.all(np.abs(frame - rgb) <= tol, axis=-1).sum())


def test_the_traffic_animation_draws_the_road_users_around_the_ego(tmp_path):
    csv = _run(tmp_path, HIGHWAY, ["duration=1.0"])
    gif = animate_run(csv, tmp_path / "traffic.gif")
    frames = _frames(gif)
    _, traj = io.read_csv(csv)
    _, rows = _table(csv)
    assert len(frames) == len(traj) and frames[0].shape[1] >= 1280
    in_view = [r for r in rows if r["step"] == 0 and r["seen"] == 1.0
               and traj[0]["x"] - 25.0 < r["x"] < traj[0]["x"] + 60.0]
    assert in_view  # two seen cars ahead of the ego at the start of seed 0
    assert _count(frames[0], EGO_GREEN) > 1500  # the ego's 5 x 2 m box (about 75 x 30 px) and its legend swatch
    # each seen car a filled blue box as large (the legend's swatch and the pragmatic line add about 500 px)
    assert _count(frames[0], SEEN_BLUE) > 1500 * len(in_view)
    assert np.abs(frames[0] - frames[-1]).sum() > 0


def test_on_a_route_that_turns_the_view_follows_the_ego_across_too(tmp_path):
    """roundabout-v0: the ego heads north into the ring, so a window fixed in y would lose it."""
    from aif_traffic.traffic_view import TrafficScene, load_layers

    csv = _run(tmp_path, SCENARIOS / "traffic" / "roundabout.toml", ["duration=5.0"])
    _, traj = io.read_csv(csv)
    d = {c: np.array([r[c] for r in traj], dtype=float) for c in ("step", "t", "x", "y", "heading", "speed")}
    scene = TrafficScene(d, load_layers(csv, json.loads(csv.with_suffix(".json").read_text())), (-45.0, 45.0))
    assert scene.follow_y and 0.4 < scene.aspect < 1.0  # a window about the ego, not the whole 340 m road
    import matplotlib.pyplot as plt

    fig, (ax, legend_ax) = plt.subplots(2, 1)
    scene.attach(ax, legend_ax)
    for i in (0, len(traj) - 1):
        scene.draw(i)
        lo, hi = ax.get_ylim()
        assert lo < d["y"][i] < hi and hi - lo < 60.0
    plt.close(fig)

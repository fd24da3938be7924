"""Animations you can read on a slide (issue 16, item 2): frames at least 1280 px wide with 11 pt
text, the next site in view, legends, the recorded road users and SUMO lanes of an urban run,
--start/--end and a progress callback."""

from __future__ import annotations

import json
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pytest
from matplotlib.colors import to_rgba
from PIL import Image

from aif_traffic import io
from aif_traffic.animate import OCCLUDER_GREY, animate_run, build_animation
from aif_traffic.cli import main
from aif_traffic.runner import ROAD_USER_COLUMNS, columns_for, road_users_path
from aif_traffic.scenario import load_scenario
from tests.conftest import SCENARIOS


def _run(out: Path, scenario: str, *extra: str) -> Path:
    args = ["run", str(SCENARIOS / scenario), "--out", str(out)]
    for e in extra:
        args += ["--set", e] if "=" in e else [e]
    assert main(args) == 0
    return next(out.rglob("seed0.csv"))


@pytest.fixture(scope="module")
def run_1c(tmp_path_factory) -> Path:
    return _run(tmp_path_factory.mktemp("sim1c"), "occlusion_1c.toml", "duration=2.0")


@pytest.fixture(scope="module")
def urban(tmp_path_factory) -> Path:
    """urban_bus_stop on SUMO, its first 6 s (31 steps): the bus at its stop, cars on both carriageways
    (from 5.4 s one of them hidden behind another)."""
    return _run(tmp_path_factory.mktemp("urban"), "urban_bus_stop.toml", "--backend", "sumo", "duration=6.0")


def _gif(path: Path) -> Image.Image:
    return Image.open(path)


def _road(fig):
    return fig.axes[0]  # the road view is the first axes of every figure


def test_frames_are_1280_px_wide_with_text_of_11_pt(run_1c, tmp_path, capsys):
    out = tmp_path / "sim1c.gif"
    assert main(["animate", str(run_1c), "--out", str(out), "--end", "0.4"]) == 0
    im = _gif(out)
    assert im.size[0] >= 1280 and im.n_frames == 3
    fig, frame, _ = build_animation(run_1c, end=0.4)
    frame(0)
    for ax in [a for a in fig.axes if a.axison]:  # not the legend's frameless axes
        labels = [t for t in ax.get_xticklabels() + ax.get_yticklabels() if t.get_text()]
        assert all(t.get_fontsize() >= 11.0 for t in labels), ax
    legends = [t for ax in fig.axes if ax.get_legend() for t in ax.get_legend().get_texts()]
    assert _road(fig).xaxis.label.get_fontsize() >= 11.0 and min(t.get_fontsize() for t in legends) >= 10.0
    plt.close(fig)


def test_at_the_first_frame_of_sim_1c_the_site_and_the_bus_are_in_view(run_1c):
    scenario = load_scenario(SCENARIOS / "occlusion_1c.toml")
    site, bus = scenario.world.pedestrian_sites[0], scenario.world.occluders[0]
    fig, frame, _ = build_animation(run_1c)
    frame(0)
    lo, hi = _road(fig).get_xlim()
    assert lo < scenario.ego.x < hi
    assert lo < bus.x - bus.length / 2.0 and bus.x + bus.length / 2.0 < site.x < hi  # the site, the whole bus
    plt.close(fig)


def test_the_legends_name_the_sites_colours_and_the_lines_of_sight(run_1c):
    fig, frame, _ = build_animation(run_1c)
    frame(0)
    texts = [t.get_text() for ax in fig.axes if ax.get_legend() for t in ax.get_legend().get_texts()]
    want = {"sight line to site: clear", "sight line: blocked", "occluder", "pedestrian site (colour: belief)"}
    assert want <= set(texts)
    bars = [ax for ax in fig.axes if ax.get_xlabel().startswith("site colour: P(pedestrian")]
    assert len(bars) == 1 and bars[0].get_xlim() == (0.0, 1.0)
    plt.close(fig)


def test_start_and_end_cut_the_run_and_progress_counts_the_frames(run_1c, tmp_path):
    out = tmp_path / "cut.gif"
    assert main(["animate", str(run_1c), "--out", str(out), "--start", "0.4", "--end", "1.0"]) == 0
    assert _gif(out).n_frames == 4  # t = 0.4, 0.6, 0.8, 1.0
    calls = []
    animate_run(run_1c, tmp_path / "p.gif", start=1.6, progress=lambda i, n: calls.append((i, n)))
    assert calls == [(0, 3), (1, 3), (2, 3), (3, 3)]  # before the first frame, then t = 1.6, 1.8, 2.0


@pytest.mark.parametrize("cut, needle", [
    (["--start", "1.0", "--end", "0.4"], "--start: expected a time before --end (0.4 s), got 1.0"),
    (["--start", "1.0", "--end", "1.0"], "--start: expected a time before --end"),
    (["--start", "50"], "--start: expected a time within the run's times (0 to 2 s), got 50.0"),
    (["--end", "50"], "--end: expected a time within the run's times (0 to 2 s), got 50.0"),
    (["--start", "-1"], "expected a time in seconds >= 0 for --start"),
    (["--end", "soon"], "expected a time in seconds for --end, got 'soon'"),
])
def test_a_bad_start_or_end_is_one_clear_line(run_1c, tmp_path, capsys, cut, needle):
    out = tmp_path / "bad.gif"
    capsys.readouterr()
    assert main(["animate", str(run_1c), "--out", str(out), *cut]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and needle in err and "Traceback" not in err
    assert not out.exists() and not list(tmp_path.iterdir())


def test_a_sumo_urban_run_records_the_other_traffic_and_the_lanes(urban):
    columns, rows = io.read_csv(urban)
    assert columns == columns_for(load_scenario(SCENARIOS / "urban_bus_stop.toml"))  # the trajectory as before
    header, users = io.read_csv(road_users_path(urban), ROAD_USER_COLUMNS, text_columns=("kind",), min_rows=0)
    assert header == ROAD_USER_COLUMNS
    assert {int(r["step"]) for r in users} == {int(r["step"]) for r in rows}
    kinds = {r["kind"] for r in users}
    assert {"bus", "car"} <= kinds
    bus = [r for r in users if r["kind"] == "bus" and r["step"] == 0.0]
    assert len(bus) == 1 and bus[0]["length"] == 12.0 and bus[0]["seen"] == 1.0  # at its stop, in plain view
    assert np.hypot(bus[0]["vx"], bus[0]["vy"]) <= 0.1 and abs(bus[0]["x"] - 306.2) < 1.0
    assert {r["seen"] for r in users} == {0.0, 1.0}  # some in range are hidden behind others
    road = json.loads(urban.with_suffix(".json").read_text())["road"]
    assert len(road) > 10 and all(len(lane["centre"]) >= 2 and lane["width"] > 0 for lane in road)
    ego_lane = [lane for lane in road if lane["width"] == 3.2 and all(abs(y) < 0.01 for _, y in lane["centre"])]
    assert ego_lane  # the ego's lane on the road frame's y = 0 (SUMO y minus the lane offset)


def test_the_urban_animation_draws_the_bus_the_other_traffic_and_the_lanes(urban, tmp_path):
    _, users = io.read_csv(road_users_path(urban), ROAD_USER_COLUMNS, text_columns=("kind",), min_rows=0)
    fig, frame, frames = build_animation(urban, start=5.4, end=6.0)
    assert frames == 4
    frame(0)  # t = 5.4 s: step 27
    road = _road(fig)
    at_27 = [r for r in users if r["step"] == 27.0]
    grey = [p for p in road.patches if p.get_facecolor() == to_rgba(OCCLUDER_GREY)]
    stopped_seen = sum(np.hypot(r["vx"], r["vy"]) <= 0.1 and r["seen"] == 1.0 for r in at_27)
    assert len(grey) == stopped_seen >= 1  # stopped vehicles, the occluders, filled grey
    dashed = [p for p in road.patches if p.get_linestyle() == "--"]
    assert len(dashed) == sum(r["seen"] == 0.0 for r in at_27) >= 1  # hidden ones as dashed outlines
    lanes = [p for p in road.patches if p.get_facecolor() == to_rgba("0.86")]
    assert len(lanes) > 10  # the net's lanes
    assert "bus" in [t.get_text() for t in road.texts]
    assert "sees" in road.get_title("left")
    plt.close(fig)
    out = animate_run(urban, tmp_path / "urban.gif", start=5.4, end=6.0)
    im = _gif(out)
    assert im.size[0] >= 1280 and im.n_frames == 4
    rgb = np.asarray(im.convert("RGB")).astype(int)
    bus_px = np.all(np.abs(rgb - 89) <= 6, axis=-1).sum()  # "0.35" grey
    assert bus_px > 1500  # the 12 m x 2.5 m bus, at about 11 px/m

import numpy as np
import pytest
from PIL import Image

from aif_traffic.animate import animate_run
from aif_traffic.cli import main
from aif_traffic.scenario import ScenarioError

EGO_GREEN = np.array([44, 160, 44])  # tab:green (Scenario 2: gaze on road)
EGO_ORANGE = np.array([255, 127, 14])  # tab:orange (Scenario 2: gaze off road)
OCCLUDER_GREY = np.array([89, 89, 89])  # "0.35"


def frames(path):
    im = Image.open(path)
    out = []
    for i in range(im.n_frames):
        im.seek(i)
        out.append(np.asarray(im.convert("RGB")).astype(int))
    return out


def has_colour(frame, rgb, tol=12, count=30):
    return int(np.all(np.abs(frame - rgb) <= tol, axis=-1).sum()) >= count


@pytest.mark.parametrize("scenario, extra", [("occlusion_1c.toml", ["duration=3.0"]),
                                             ("timesharing_vts.toml", ["duration=4.0"])])
def test_animation_frames_show_the_scene_and_change(tmp_path, scenarios_dir, scenario, extra):
    args = ["run", str(scenarios_dir / scenario), "--out", str(tmp_path)]
    for e in extra:
        args += ["--set", e]
    assert main(args) == 0
    csv = next(tmp_path.rglob("seed0.csv"))
    gif = animate_run(csv, tmp_path / "run.gif")
    fr = frames(gif)
    rows = len(csv.read_text().splitlines()) - 1
    assert len(fr) == rows
    assert np.abs(fr[0] - fr[-1]).sum() > 0  # the scene moves
    assert all(has_colour(f, EGO_GREEN) or has_colour(f, EGO_ORANGE) for f in (fr[0], fr[-1]))  # the ego is drawn
    if scenario.startswith("occlusion"):
        assert has_colour(fr[0], OCCLUDER_GREY, count=200)  # and the bus


def test_render_saves_highway_env_frames(tmp_path, scenarios_dir, capsys):
    assert main(["run", str(scenarios_dir / "occlusion_1a.toml"), "--set", "duration=1.0", "--render",
                 "--out", str(tmp_path)]) == 0
    gif = next(tmp_path.rglob("*.frames.gif"))
    fr = frames(gif)
    assert len(fr) == 6 and fr[0].shape == (200, 800, 3) and fr[0].std() > 10


def test_mp4_without_ffmpeg_or_a_bad_name_is_a_clear_error(tmp_path, scenarios_dir, monkeypatch):
    main(["run", str(scenarios_dir / "occlusion_1a.toml"), "--set", "duration=1.0", "--out", str(tmp_path)])
    csv = next(tmp_path.rglob("seed0.csv"))
    monkeypatch.setattr("shutil.which", lambda name: None)
    with pytest.raises(ScenarioError, match="ffmpeg"):
        animate_run(csv, tmp_path / "run.mp4")
    with pytest.raises(ScenarioError, match=".gif or .mp4"):
        animate_run(csv, tmp_path / "run.avi")

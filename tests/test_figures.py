"""Print-ready figures: every figure ``aif-traffic reproduce`` makes has a title, axis labels with
units and a legend entry per plotted series (checked by :func:`figure_problems`, which is shown to
fail on figures without them), colour maps readable in greyscale, cell text that contrasts with
its cell, bands over seeds, confidence intervals as the error bars; PDF, SVG and PNG output."""

from __future__ import annotations

import json
import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from matplotlib.container import BarContainer, ErrorbarContainer  # noqa: E402
from matplotlib.ticker import FixedFormatter  # noqa: E402

from aif_traffic import io, plots, reproduce  # noqa: E402
from aif_traffic.cli import main  # noqa: E402
from aif_traffic.runner import BASE_COLUMNS  # noqa: E402
from aif_traffic.stats import mean_ci  # noqa: E402

UNITS = re.compile(r"\[[^\]]+\]|\([^)]+\)")
UNIFORM_MAPS = {"viridis", "cividis", "magma", "inferno", "plasma"}  # lightness monotonic: greyscale-safe


def _categorical(axis) -> bool:
    """An axis whose ticks name categories (conditions) rather than values: no unit to state."""
    fmt = axis.get_major_formatter()
    if not isinstance(fmt, FixedFormatter):
        return False
    try:
        [float(text.replace("−", "-")) for text in fmt.seq if text]
    except ValueError:
        return True
    return False


def _flatten(artists):
    for a in artists:
        if isinstance(a, (tuple, list)):
            yield from _flatten(a)
        elif a is not None:
            yield a


def figure_problems(fig) -> list[str]:
    """What keeps ``fig`` from print: per data Axes a title (or the figure's suptitle), x and y
    labels (on it or an Axes sharing that axis) with a unit in brackets or parentheses unless the
    axis is categorical, a legend entry (in the Axes' or a figure legend) for every line,
    collection and patch holding data, and a colour bar with a labelled unit and a perceptually
    uniform map for every colour-mapped image or mesh."""
    fig.canvas.draw()
    legend_texts = {t.get_text() for leg in [*fig.legends, *(ax.get_legend() for ax in fig.axes)] if leg
                    for t in leg.get_texts()}
    mappables = [m for ax in fig.axes for m in [*ax.images, *ax.collections] if getattr(m, "colorbar", None)]
    colorbar_axes = {m.colorbar.ax for m in mappables}
    problems = []
    for k, ax in enumerate(fig.axes):
        if ax in colorbar_axes or not ax.axison:
            continue
        name = f"axes {k} ({ax.get_title() or 'untitled'})"
        if not (ax.get_title() or ax.get_title("left") or fig.get_suptitle()):
            problems.append(f"{name}: no title")
        for which, axis, shared in (("x", ax.xaxis, ax.get_shared_x_axes()), ("y", ax.yaxis, ax.get_shared_y_axes())):
            labels = [getattr(a, f"get_{which}label")() for a in shared.get_siblings(ax)]
            label = next((lab for lab in labels if lab), "")
            if not label:
                problems.append(f"{name}: no {which} label")
            elif not _categorical(axis) and not UNITS.search(label):
                problems.append(f"{name}: {which} label {label!r} without a unit")
        covered = set()
        for c in ax.containers:
            if isinstance(c, (BarContainer, ErrorbarContainer)):
                if c.get_label() not in legend_texts:
                    problems.append(f"{name}: {type(c).__name__} {c.get_label()!r} not in a legend")
                covered.update(id(a) for a in _flatten(c.get_children()))
        for artist in [*ax.get_lines(), *ax.collections, *ax.patches, *ax.images]:
            if id(artist) in covered or (hasattr(artist, "get_xdata") and not len(artist.get_xdata())):
                continue
            if getattr(artist, "colorbar", None) is not None:
                cmap = artist.get_cmap().name
                if cmap not in UNIFORM_MAPS:
                    problems.append(f"{name}: colour map {cmap} is not perceptually uniform")
                if not UNITS.search(artist.colorbar.ax.get_ylabel() + artist.colorbar.ax.get_xlabel()):
                    problems.append(f"{name}: colour bar without a labelled unit")
                continue
            label = artist.get_label()
            if label.startswith("_") or label not in legend_texts:
                problems.append(f"{name}: {type(artist).__name__} {label!r} without a legend entry")
    return problems


def test_the_checker_flags_a_bare_figure():
    fig, ax = plt.subplots()
    ax.plot([0, 1], [0, 1])
    ax.imshow(np.eye(2), cmap="jet")
    problems = " | ".join(figure_problems(fig))
    for expected in ("no title", "no x label", "no y label", "Line2D", "AxesImage"):
        assert expected in problems
    plt.close(fig)

    fig, ax = plt.subplots()  # labelled and titled, but one unit and one legend entry missing
    line, = ax.plot([0, 1], [0, 1], label="a")
    ax.plot([0, 1], [1, 0], label="b")
    band = ax.fill_between([0, 1], [0, 0], [1, 1], label="band")
    ax.legend([line, band], ["a", "band"])  # "b" drawn but not in the legend
    ax.set(title="t", xlabel="time [s]", ylabel="speed")
    problems = figure_problems(fig)
    assert problems == ["axes 0 (t): y label 'speed' without a unit", "axes 0 (t): Line2D 'b' without a legend entry"]
    ax.set_ylabel("speed [m/s]")
    ax.legend()
    assert figure_problems(fig) == []
    plt.close(fig)


# made-up runs with every column reproduce's figures read ----------------------------------------------------------


def _rows(seed: int, steps: int, dt: float = 0.2) -> list[dict]:
    rng = np.random.default_rng(seed)
    rows = []
    for k in range(steps):
        t = round(dt * k, 10)
        row = {c: 0.0 for c in BASE_COLUMNS}
        row.update(step=k, t=t, x=2.0 * k, y=0.1 * np.sin(t + seed),
                   speed=10.0 - 2.0 * np.exp(-(t - 3.0) ** 2) + 0.1 * seed,
                   heading=0.01 * np.cos(t), steering=0.002 * np.sin(3 * t), ax=0.1 * rng.standard_normal(),
                   gaze=float(k % 6 == seed % 6), ped_observed=float(t >= 2.4 + 0.2 * seed),
                   p_pedestrian=0.2 if t < 2.4 + 0.2 * seed else 0.0, y_std=0.01 * (k % 6),
                   pragmatic=-50.0 - 10.0 * rng.random(), epistemic=100.0 + 50.0 * rng.random(), efe=0.0)
        rows.append(row)
    return rows


def _metrics(seed: int, cell: int = 0) -> dict:
    return {"mean_speed": 10.0 - 0.1 * seed - 0.3 * cell, "sdlp": 0.1 + 0.02 * seed, "steering_reversals": 5 + seed,
            "mean_offroad_glance": 1.2 + 0.1 * seed + 0.25 * cell, "offroad_glances": 30.0 + seed, "eyes_off_road": 0.7}


@pytest.fixture(scope="module")
def made_up_runs(tmp_path_factory) -> dict:
    """reproduce's {key: [(seed, csv, metrics)]} for the quick sims, 3 seeds (1 per heatmap cell)."""
    root = tmp_path_factory.mktemp("runs")
    runs = {}

    def add(key: str, seeds: int, steps: int, cell: int = 0):
        for s in range(seeds):
            path = root / key.replace("/", "_") / f"seed{s}.csv"
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(io.csv_text(BASE_COLUMNS, _rows(s, steps)))
            runs.setdefault(key, []).append((s, str(path), _metrics(s, cell)))

    for sim in reproduce.SCENARIO_1:
        add(sim, 3, 51)
    for sim in reproduce.SCENARIO_2:
        add(sim, 3, 151)
    cells = [(g, sd) for g in reproduce.HEATMAP_GAZE[True] for sd in reproduce.HEATMAP_SPEED_STD[True]]
    for cell, (g, sd) in enumerate(cells):
        add(f"heatmap/gaze{g:g}_speedstd{sd:g}", 1, 151, cell)
    return runs


@pytest.fixture(scope="module")
def figures(made_up_runs, scenarios_dir) -> dict:
    figs = {**reproduce.scenario1_figures(made_up_runs, scenarios_dir),
            **reproduce.scenario2_figures(made_up_runs, scenarios_dir, quick=True)}
    yield figs
    for fig in figs.values():
        plt.close(fig)


def test_every_reproduce_figure_has_title_units_and_a_legend_entry_per_series(figures):
    assert sorted(figures, key=lambda s: int(s[3:].split("_")[0])) == [
        "fig3_sim1a", "fig4_sim1b", "fig5_sim1c", "fig6_sim1d", "fig7_epistemic_map", "fig8_sim2a",
        "fig9_sim2a_metrics",
        "fig10_glance_tradeoff", "fig11_sim2b_lane_width", "fig12_value_decomposition", "fig13_heatmap",
        "fig14_glance_histograms"]
    problems = {stem: figure_problems(fig) for stem, fig in figures.items()}
    assert problems == {stem: [] for stem in figures}


def test_figs_3_to_6_draw_the_mean_and_min_max_band_of_every_seed(made_up_runs, figures):
    speed_ax = figures["fig3_sim1a"].axes[0]
    speeds = np.array([[r["speed"] for r in io.read_csv(csv)[1]] for _, csv, _ in made_up_runs["1a"]])
    mean = next(line for line in speed_ax.get_lines() if line.get_label() == "1a, mean of 3 seeds")
    assert np.allclose(mean.get_ydata(), speeds.mean(axis=0))
    band = next(c for c in speed_ax.collections if c.get_label() == "1a, min-max of 3 seeds")
    ys = np.concatenate([p.vertices[:, 1] for p in band.get_paths()])
    assert ys.min() == pytest.approx(speeds.min()) and ys.max() == pytest.approx(speeds.max())
    labels = [t.get_text() for t in figures["fig6_sim1d"].axes[0].get_legend().get_texts()]
    assert labels == ["1c, mean of 3 seeds", "1d, mean of 3 seeds", "1d, min-max of 3 seeds"]  # 1d named, 1c grey


def _band_range(ax, label: str) -> tuple[float, float]:
    band = next(c for c in ax.collections if c.get_label() == label)
    ys = np.concatenate([p.vertices[:, 1] for p in band.get_paths()])
    return ys.min(), ys.max()


def _line(ax, label: str):
    return next(line for line in ax.get_lines() if line.get_label() == label)


def test_figs_8_and_12_draw_the_band_of_every_seed_and_the_glances_of_seed_0(made_up_runs, figures):
    seeds = {sim: [io.read_csv(csv)[1] for _, csv, _ in made_up_runs[sim]] for sim in ("vts", "narrow")}
    fig8 = figures["fig8_sim2a"]
    panel = {name: ax for (name, _), ax in zip(plots.TIMESHARING_PANELS, fig8.axes)}
    ys = np.array([[r["y"] for r in rows] for rows in seeds["vts"]])
    assert np.allclose(_line(panel["y"], "VTS (gaze -7), mean of 3 seeds").get_ydata(), ys.mean(axis=0))
    assert _band_range(panel["y"], "VTS (gaze -7), min-max of 3 seeds") == pytest.approx((ys.min(), ys.max()))
    gaze = _line(panel["gaze"], "VTS (gaze -7): gaze, seed 0")
    assert gaze.get_ydata().tolist() == [r["gaze"] for r in seeds["vts"][0]] and not panel["gaze"].collections
    legend = {t.get_text() for t in fig8.legends[0].get_texts()}
    assert {"VTS (gaze -7), min-max of 3 seeds", "VTS (gaze -7): gaze, seed 0",
            "VTS (gaze -7): σ(b_y), seed 0"} <= legend
    assert "lines: mean of 3 seeds, shaded: their min-max; glances: seed 0" in fig8.get_suptitle()

    fig12 = figures["fig12_value_decomposition"]
    gaze_ax, pragmatic_ax = fig12.axes[1], fig12.axes[3]  # 3 rows x 2 columns, row by row: the narrow column
    t = np.array([r["t"] for r in seeds["narrow"][0]])
    last = t >= t[-1] - 15.0
    pragmatic = np.array([[r["pragmatic"] for r in rows] for rows in seeds["narrow"]])[:, last]
    assert np.allclose(_line(pragmatic_ax, "pragmatic value, mean of 3 seeds").get_ydata(), pragmatic.mean(axis=0))
    assert _band_range(pragmatic_ax, "pragmatic value, min-max of 3 seeds") == pytest.approx(
        (pragmatic.min(), pragmatic.max()))
    on = _line(gaze_ax, "seed 0: on-road glance step (gaze = 1)")
    glances = [r["t"] for r in seeds["narrow"][0] if r["gaze"] > 0.5 and r["t"] >= t[-1] - 15.0]
    assert on.get_xdata().tolist() == pytest.approx(glances) and glances
    assert "shaded: their min-max" in fig12.get_suptitle()


def test_figs_8_and_12_of_one_seed_draw_that_run_without_a_band():
    runs = [("a", [_rows(0, 151)]), ("b", [_rows(1, 151)])]
    for fig in (plots.timesharing_figure(runs, "one seed each"), plots.value_decomposition_figure(runs, title="one")):
        assert figure_problems(fig) == []
        assert not [c for ax in fig.axes for c in ax.collections] and "\n" not in fig.get_suptitle()
        plt.close(fig)


def test_error_bars_of_figs_9_and_11_are_the_95_ci_of_the_mean(made_up_runs, figures):
    fig = figures["fig9_sim2a_metrics"]
    ax = fig.axes[0]  # mean speed: baseline, VTS
    bars = [c for c in ax.containers if isinstance(c, ErrorbarContainer)]
    segments = bars[0].lines[2][0].get_segments()[0]
    mean, half, n = mean_ci([m["mean_speed"] for *_, m in made_up_runs["baseline"]])
    assert n == 3 and segments[:, 1].tolist() == pytest.approx([mean - half, mean + half])
    labels = {t.get_text() for t in fig.legends[0].get_texts()}
    assert "95 % CI of the mean (Student t over the seeds)" in labels and "one seed" in labels


def test_mean_ci_is_students_t_interval():
    mean, half, n = mean_ci([1.0, 2.0, 3.0, float("nan")])
    assert (mean, n) == (2.0, 3) and half == pytest.approx(4.302652729911275 / np.sqrt(3))  # t(0.975, 2 dof)
    assert np.isnan(mean_ci([4.0])[1]) and mean_ci([]) [2] == 0


def test_heatmap_numbers_contrast_with_their_cells(figures):
    checked = 0
    for ax in [a for a in figures["fig13_heatmap"].axes if a.images]:  # the two maps, not their colour bars
        image = ax.images[0]
        for text in ax.texts:
            checked += 1
            j, i = (int(round(v)) for v in text.get_position())
            cell = image.cmap(image.norm(image.get_array()[i, j]))
            assert plots.contrast_ratio(cell, matplotlib.colors.to_rgba(text.get_color())) >= 4.5  # WCAG AA
    assert checked == 2 * 3 * 3
    assert plots.text_colour_on((0.993, 0.906, 0.144)) == "black"  # viridis' yellow: black on it, not white


def test_fig_7_legend_names_lane_occluder_and_site(figures):
    labels = [t.get_text() for t in figures["fig7_epistemic_map"].legends[0].get_texts()]
    assert labels == ["lane edge", "occluder (parked vehicle)", "pedestrian site"]


def test_figures_save_as_pdf_svg_and_png_reproducibly(tmp_path):
    def fig():
        f, ax = plt.subplots()
        ax.plot([0, 1], [0, 1], label="a")
        return f

    heads = {"pdf": b"%PDF", "svg": b"<?xml", "png": b"\x89PNG"}
    for fmt, head in heads.items():
        a = plots.save_figure(fig(), tmp_path / f"a.{fmt}", dpi=80)
        b = plots.save_figure(fig(), tmp_path / f"b.{fmt}", dpi=80)
        assert a.read_bytes().startswith(head) and a.read_bytes() == b.read_bytes()
    with pytest.raises(ValueError, match="expected a file name ending in .png, .pdf or .svg"):
        plots.save_figure(fig(), tmp_path / "c.jpg")


def test_reproduce_saves_every_figure_in_the_format_asked(figures, tmp_path):
    paths = reproduce.save_figures(figures, tmp_path, "pdf", dpi=72)  # closes them in pyplot; they stay drawable
    assert len(paths) == 12 and all(p.suffix == ".pdf" and p.read_bytes()[:4] == b"%PDF" for p in paths)


# aif-traffic plot ---------------------------------------------------------------------------------------------------


def _run_csv(root, name="occlusion_1a", seed=0, sidecar=True):
    path = root / name / "highway" / f"seed{seed}.csv"
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(io.csv_text(BASE_COLUMNS, _rows(seed, 11)))
    if sidecar:
        path.with_suffix(".json").write_text(json.dumps({"scenario": {"name": name}, "seed": seed}))
    return path


def test_run_labels_name_the_scenario_and_seed_not_the_path(tmp_path):
    assert plots.run_label(_run_csv(tmp_path, "occlusion_1c", 2)) == "occlusion_1c seed 2"
    assert plots.run_label(_run_csv(tmp_path, "my_run", 4, sidecar=False)) == "my_run seed4"
    lone = tmp_path / "lone.csv"
    lone.write_text(io.csv_text(BASE_COLUMNS, _rows(0, 3)))
    assert plots.run_label(lone) == "lone"


def test_plot_labels_runs_and_writes_the_format_asked(tmp_path, capsys):
    a, b = _run_csv(tmp_path, "occlusion_1a", 0), _run_csv(tmp_path, "occlusion_1c", 1)
    assert main(["plot", str(a), str(b), "--label", "straight", "--label", "lateral", "--format", "svg",
                 "--dpi", "72", "--out", str(tmp_path / "both.svg")]) == 0
    svg = (tmp_path / "both.svg").read_text()
    assert "straight" in svg and "lateral" in svg and str(tmp_path) not in svg
    assert main(["plot", str(a), "--format", "pdf"]) == 0
    assert a.with_suffix(".pdf").read_bytes()[:4] == b"%PDF"
    assert main(["plot", str(a), str(b), "--out", str(tmp_path / "default.svg")]) == 0
    default = (tmp_path / "default.svg").read_text()
    assert "occlusion_1a seed 0" in default and "occlusion_1c seed 1" in default
    capsys.readouterr()


@pytest.mark.parametrize("args, message", [
    (["--label", "only one"], "--label: expected one --label per CSV (2), found 1"),
    (["--out", "x.jpg"], "--out: expected a file name ending in .png, .pdf or .svg, got"),
    (["--format", "pdf", "--out", "x.svg"], "--format: expected the format of --out (svg), got 'pdf'"),
])
def test_plot_refuses_bad_labels_and_formats_in_one_line(tmp_path, capsys, args, message):
    a, b = _run_csv(tmp_path, "occlusion_1a", 0), _run_csv(tmp_path, "occlusion_1c", 1)
    args = [str(tmp_path / v) if v.startswith("x.") else v for v in args]
    assert main(["plot", str(a), str(b), *args]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and message in err
    assert not list(tmp_path.glob("x.*")) and not list(tmp_path.rglob("*.png"))


def test_the_figures_of_plot_are_print_ready_too():
    one = plots.occlusion_figure([_rows(0, 11)], title="occlusion_1a seed 0", label="occlusion_1a seed 0")
    several = plots.runs_figure([("a", _rows(0, 11)), ("b", _rows(1, 11))])
    assert figure_problems(one) == [] and figure_problems(several) == []
    assert [t.get_text() for t in several.legends[0].get_texts()] == ["a", "b"]
    plt.close(one), plt.close(several)

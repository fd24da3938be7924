"""reproduce's glance figure (Fig. 14) and its stretch tables, from small made-up runs."""

import numpy as np

from aif_traffic import io, plots
from aif_traffic.reproduce import demand_stretches, glance_figure, stretch_comparisons, stretch_table

COLUMNS = ["t", "x", "y", "speed", "gaze", "lane_exit"]


def _csv(path, gaze, speed=10.0):
    rows = [{"t": round(0.2 * k, 10), "x": 2.0 * k, "y": 0.0, "speed": speed, "gaze": g, "lane_exit": 0.0}
            for k, g in enumerate(gaze)]
    path.write_text(io.csv_text(COLUMNS, rows))
    return str(path)


def test_glance_histograms_carry_the_human_reference_bands(tmp_path):
    rng = np.random.default_rng(0)
    groups = [("a", 0.2 * rng.integers(1, 5, 40), 0.2 * rng.integers(3, 12, 40), 0.7),
              ("b", np.array([0.4, 0.6]), np.array([]), 0.5)]
    fig = plots.glance_histogram_figure(groups)
    on_ax, off_ax = fig.axes[:2]
    on_labels = [t.get_text() for t in on_ax.get_legend().get_texts()]
    off_labels = [t.get_text() for t in off_ax.get_legend().get_texts()]
    assert any("≈ 0.5 s" in t for t in on_labels) and any("0.7-1.6 s" in t for t in on_labels)
    assert any("NHTSA 2013: 85th percentile ≤ 2 s" in t for t in off_labels)
    assert any("1.2-1.4 s" in t for t in off_labels) and any("0.8 s" in t for t in off_labels)
    assert any(t.startswith("b: no completed glance") for t in off_labels)  # an empty group is named, not drawn
    assert 2.0 in [line.get_xdata()[0] for line in off_ax.get_lines() if len(line.get_xdata())]  # the NHTSA line
    caption = " ".join(t.get_text() for t in fig.texts)
    assert "NHTSA" in caption and "12 s" in caption and "Liang, Horrey & Hoffman 2015" in caption
    out = plots.plot_glance_histograms(groups, tmp_path / "f.png")
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_reproduce_splits_the_demand_sim_by_stretch(tmp_path, scenarios_dir):
    """timesharing_demand's section is x in [100, 200) m: at 2 m per step, steps 50-99.  Off-road
    glances of 1.0 s outside and 0.4 s inside, in both seeds."""
    outside, inside = [1, 1, 0, 0, 0, 0, 0] * 7, [1, 0, 0] * 17
    gaze = (outside + [1])[:50] + inside[:50] + (outside * 2)[:51]
    runs = {key: [(s, _csv(tmp_path / f"{key}{s}.csv", gaze), {"eyes_off_road": 0.6}) for s in range(2)]
            for key in ("vts", "demand")}
    stretches = demand_stretches(runs, scenarios_dir)
    assert [st.name for st in stretches[0]] == ["section0", "outside"] and stretches[0][0].steps == 50
    header, rows, _ = stretch_table(stretches)
    assert rows[0][0] == "section0: x 100-200 m, 2 m" and rows[1][0] == "outside the sections, 3 m"
    assert rows[0][header.index("off-road median [s] (n)")].startswith("0.40") and rows[0][1] == "2"
    assert rows[1][header.index("off-road median [s] (n)")].startswith("1.00")
    _, comparisons, csv_rows = stretch_comparisons(stretches)
    shorter = next(r for r in csv_rows if r["claim"] == "off-road glances shorter")
    assert shorter["section - outside"] < 0 and shorter["seeds in that direction"] == 2
    assert len(comparisons) == 6  # on-road median and mean, off-road median and p85, eyes off, speed
    longer = next(r for r in csv_rows if r["claim"] == "on-road glances longer (mean)")
    assert longer["section - outside"] < 0  # the section's on-road looks here are one step, outside's two
    out = plots.save_figure(glance_figure(runs, stretches), tmp_path / "fig14.png")
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_the_layout_draws_the_lane_edges_of_the_sections(scenarios_dir):
    import matplotlib.pyplot as plt

    from aif_traffic.scenario import load_scenario

    fig, ax = plt.subplots()
    plots.draw_layout(ax, load_scenario(scenarios_dir / "timesharing_demand.toml"))
    for line in ax.get_lines():
        x, y = line.get_xdata(), line.get_ydata()
        sign = np.sign(y[0])
        assert np.interp(150.0, x, y) == sign * 1.0 and np.interp(50.0, x, y) == sign * 1.5
        assert np.interp(110.0, x, y) == sign * 1.25  # half-way down the 20 m taper
    assert len(ax.get_lines()) == 2
    plt.close(fig)

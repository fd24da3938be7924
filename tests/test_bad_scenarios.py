"""Malformed scenario files: one line naming the file, the key and what was expected; exit 2."""

from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from aif_traffic.cli import main
from aif_traffic.scenario import ScenarioError, scenario_from_dict

BAD = sorted((Path(__file__).parent / "data" / "bad_scenarios").glob("*.toml"))


def test_there_are_at_least_thirty():
    assert len(BAD) >= 30


@pytest.mark.parametrize("path", BAD, ids=[p.stem for p in BAD])
def test_each_bad_file_gives_one_line_and_status_2(path, capsys):
    assert main(["validate", str(path)]) == 2
    err = capsys.readouterr().err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in err
    assert lines[0].startswith(f"aif-traffic: error: {path}: ") and "expected" in lines[0]


def _paths(tree, prefix=()):
    """Every (path, value) in a nested table, arrays of tables included."""
    if isinstance(tree, dict):
        for k, v in tree.items():
            yield prefix + (k,), v
            yield from _paths(v, prefix + (k,))
    elif isinstance(tree, list):
        for i, v in enumerate(tree):
            yield prefix + (i,), v
            yield from _paths(v, prefix + (i,))


VALUES = st.one_of(st.none(), st.booleans(), st.integers(-10**6, 10**6), st.floats(allow_nan=True, allow_infinity=True),
                   st.text(max_size=8), st.lists(st.floats(-10, 10), max_size=3),
                   st.dictionaries(st.text(max_size=5), st.integers(), max_size=2))


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(data=st.data())
def test_random_edits_never_produce_a_traceback(scenarios_dir, data):
    import copy
    import tomllib

    raw = tomllib.loads((scenarios_dir / data.draw(st.sampled_from(["occlusion_1c.toml", "timesharing_vts.toml",
                                                                    "layouts/two_parked_cars.toml"]))).read_text())
    for _ in range(data.draw(st.integers(1, 3))):
        paths = list(_paths(raw))
        path, _ = data.draw(st.sampled_from(paths))
        node = raw
        for p in path[:-1]:
            node = node[p]
        action = data.draw(st.sampled_from(["replace", "delete", "add"]))
        if action == "delete":
            del node[path[-1]]
        elif action == "add" and isinstance(node, dict):
            node[data.draw(st.text(min_size=1, max_size=6))] = data.draw(VALUES)
        else:
            value = data.draw(VALUES)
            if value is None:
                continue
            node[path[-1]] = value
    try:
        scenario_from_dict(copy.deepcopy(raw), "edited.toml")
    except ScenarioError as err:
        assert str(err).startswith("edited.toml: ") and "\n" not in str(err)

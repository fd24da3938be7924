"""Shared fixtures: the repository's scenario folder and a cache of Scenario 1 runs."""

from __future__ import annotations

from pathlib import Path

import pytest

import aif_traffic  # noqa: F401  (registers the gymnasium ids)
from aif_traffic.runner import run_scenario
from aif_traffic.scenario import load_scenario

ROOT = Path(__file__).resolve().parent.parent
SCENARIOS = ROOT / "scenarios"
SEEDS = range(5)


@pytest.fixture(scope="session")
def scenarios_dir() -> Path:
    return SCENARIOS


class RunCache:
    """Runs each (scenario file, seed, overrides) once per test session."""

    def __init__(self):
        self._runs = {}

    def __call__(self, relpath: str, seed: int, overrides: tuple[str, ...] = ()):
        key = (relpath, seed, overrides)
        if key not in self._runs:
            self._runs[key] = run_scenario(load_scenario(SCENARIOS / relpath, list(overrides)), seed=seed)
        return self._runs[key]


@pytest.fixture(scope="session")
def runs() -> RunCache:
    return RunCache()

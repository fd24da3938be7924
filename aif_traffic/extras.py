"""Optional parts of the package and the extra that installs each: ``[sumo]`` and ``[dask]``."""

from __future__ import annotations

import importlib.util

EXTRAS = {"sumo": ("libsumo", "sumolib", "traci"), "dask": ("distributed",)}
WHAT = {"sumo": "the SUMO backend", "dask": "the Dask engine"}


class MissingExtraError(RuntimeError):
    """An optional dependency is not installed (picklable: its only argument is the message)."""


def require(extra: str) -> None:
    """Raise :class:`MissingExtraError` with the pip command when a module of ``extra`` is missing."""
    missing = [m for m in EXTRAS[extra] if importlib.util.find_spec(m) is None]
    if missing:
        raise MissingExtraError(f"{WHAT[extra]} needs {', '.join(missing)}: pip install 'aif_traffic[{extra}]'")

"""Trajectory CSV and JSON sidecar, written atomically (temporary name, then rename)."""

from __future__ import annotations

import json
import math
import os
import tempfile
from pathlib import Path
from typing import Any, Iterable

import numpy as np


def output_dir(out_dir: str | Path, option: str = "--out") -> Path:
    """``out_dir`` as a directory to write into: an existing file there is a one-line error."""
    from aif_traffic.scenario import ScenarioError

    base = Path(out_dir)
    for folder in (base, *base.parents):  # the nearest existing one must be a directory
        if os.path.lexists(folder):
            if not folder.is_dir():
                raise ScenarioError(option, "", "a directory for the outputs", found=f"{folder}, which is not a directory")
            break
    return base


def path_under(out_dir: str | Path, relative: str | Path, option: str = "--out") -> Path:
    """``out_dir / relative``, refused (:class:`ScenarioError`) when it resolves outside ``out_dir``
    (an absolute or ``..`` part, or a symbolic link that leads away)."""
    from aif_traffic.scenario import ScenarioError

    base = output_dir(out_dir, option)
    path = base / relative
    root, target = base.resolve(), path.resolve()
    if target != root and root not in target.parents:
        raise ScenarioError(option, "", f"output paths under {base}", found=f"{path}, which resolves to {target}")
    return path


def atomic_write_text(path: str | Path, text: str) -> Path:
    """Write ``text`` to ``path`` so that readers see the old file or the whole new one, never a part."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".part", dir=path.parent)
    try:
        os.chmod(tmp, 0o666 & ~_umask())  # mkstemp makes 0600; a result file gets the usual permissions
        with os.fdopen(fd, "w", newline="") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
    return path


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def format_cell(value: Any) -> str:
    """One CSV cell: integers and flags as integers, floats with 6 decimals, NaN/None empty,
    strings as they are."""
    if value is None:
        return ""
    if isinstance(value, bool):
        return "1" if value else "0"
    if isinstance(value, (int, np.integer)):
        return str(value)
    if isinstance(value, str):
        return value
    v = float(value)
    if math.isnan(v):
        return ""
    text = f"{v:.6f}"
    return "0.000000" if text == "-0.000000" else text


def csv_text(columns: list[str], rows: Iterable[dict[str, Any]]) -> str:
    lines = [",".join(columns)]
    for row in rows:
        lines.append(",".join(format_cell(row.get(c)) for c in columns))
    return "\n".join(lines) + "\n"


MAX_CSV_BYTES = 256 << 20  # a trajectory CSV is read up to this size [bytes]


def read_csv(path: str | Path, required: Iterable[str] = (), text_columns: Iterable[str] = (),
             min_rows: int = 1) -> tuple[list[str], list[dict[str, Any]]]:
    """Read a trajectory CSV back: (columns, rows of floats; empty cells are NaN).

    Anything but a whole CSV as :func:`csv_text` writes it (a header, at least ``min_rows`` rows,
    as many cells in each row as in the header, numbers or empty cells, a final newline, the
    ``required`` columns) is a one-line :class:`~aif_traffic.scenario.ScenarioError` naming the
    file and the row.  Cells of the ``text_columns`` (``collided_with``, ``kind``) stay strings.
    """
    from aif_traffic.scenario import ScenarioError, read_text_file

    path = Path(path)
    src = str(path)
    text = read_text_file(path, "a trajectory CSV", limit=MAX_CSV_BYTES)
    if not text:
        raise ScenarioError(src, "", "a trajectory CSV with a header and rows", found="an empty file")
    if not text.endswith("\n"):
        raise ScenarioError(src, "", "a trajectory CSV ending in a newline", found="a truncated last line")
    lines = text[:-1].split("\n")
    columns = lines[0].split(",")
    if len(set(columns)) != len(columns) or not all(c.isidentifier() for c in columns):
        raise ScenarioError(src, "line 1", "a header of distinct column names", _short_text(lines[0]))
    missing = [c for c in required if c not in columns]
    if missing:
        raise ScenarioError(src, "line 1", "the columns of a trajectory CSV", found=f"no column {', '.join(missing[:5])}")
    if len(lines) < 1 + min_rows:
        raise ScenarioError(src, "", "a trajectory CSV with at least one row", found="a header only")
    keep = set(text_columns)
    rows = []
    for n, line in enumerate(lines[1:], start=2):
        cells = line.split(",")
        if len(cells) != len(columns):
            raise ScenarioError(src, f"line {n}", f"{len(columns)} cells as in the header", found=f"{len(cells)}")
        row = {}
        for c, v in zip(columns, cells):
            row[c] = v if c in keep else _number(v, src, f"line {n}, column {c}")
        rows.append(row)
    return columns, rows


def _number(text: str, src: str, where: str) -> float:
    from aif_traffic.scenario import ScenarioError

    if text == "":
        return float("nan")
    try:
        value = float(text)
    except ValueError:
        raise ScenarioError(src, where, "a number or an empty cell", _short_text(text)) from None
    if not math.isfinite(value):
        raise ScenarioError(src, where, "a finite number or an empty cell", _short_text(text))
    return value


def _short_text(text: str, limit: int = 40) -> str:
    return text if len(text) <= limit else text[: limit - 3] + "..."


def strict_json(value: Any) -> Any:
    """``value`` with numpy arrays and scalars as Python values and NaN/inf as None (JSON null)."""
    if isinstance(value, dict):
        return {str(k): strict_json(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [strict_json(v) for v in value]
    if hasattr(value, "tolist"):
        return strict_json(value.tolist())
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def write_json(path: str | Path, data: dict) -> Path:
    """Strict JSON (NaN and inf written as null, never as the non-standard NaN), atomically."""
    return atomic_write_text(path, json.dumps(strict_json(data), indent=2, sort_keys=True, allow_nan=False) + "\n")


def read_sidecar(csv_path: str | Path) -> dict:
    """The JSON sidecar beside a trajectory CSV, with the run's scenario as a table (a one-line
    :class:`ScenarioError` naming the file otherwise)."""
    from aif_traffic.scenario import ScenarioError, read_text_file

    csv_path = Path(csv_path)
    side = csv_path.with_suffix(".json")
    if not csv_path.is_file():
        raise ScenarioError(str(csv_path), "", "an existing trajectory CSV")
    if not side.is_file():
        raise ScenarioError(str(side), "", "the run's JSON sidecar next to its CSV")
    text = read_text_file(side, "the run's JSON sidecar")
    try:
        sidecar = json.loads(text)
    except json.JSONDecodeError as err:
        raise ScenarioError(str(side), "", f"a JSON sidecar ({err})") from None
    except RecursionError:
        raise ScenarioError(str(side), "", "a JSON sidecar", found="too deep nesting") from None
    if not isinstance(sidecar, dict) or not isinstance(sidecar.get("scenario"), dict):
        raise ScenarioError(str(side), "scenario", "a JSON object with the run's scenario as a table")
    return sidecar

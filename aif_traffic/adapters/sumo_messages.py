"""SUMO's warnings in Python's log.

SUMO starts with ``--no-warnings true --error-log FILE``: its console copy of a warning is off
(the CLI's output stays the CLI's), and every warning and error goes to FILE, a temporary file in
the run's folder (the system's temporary folder for a run without one).  SUMO buffers FILE and
writes it out when the simulation closes, so :meth:`SumoMessages.close` reads it then and logs
each warning as a ``logging`` WARNING of this module's logger (``aif_traffic.adapters.sumo_messages``),
``SUMO: <SUMO's text>`` with SUMO's continuation lines joined, and deletes the file.  SUMO's
errors are logged at DEBUG only: an error that stops SUMO also reaches the caller as the
exception of the call that failed.
"""

from __future__ import annotations

import logging
import os
import tempfile
from pathlib import Path

log = logging.getLogger(__name__)
WARNING, ERROR = "Warning: ", "Error: "


def parse_messages(text: str) -> list[tuple[int, str]]:
    """(logging level, message) of each message in an error log's text: a line starting with
    ``Warning:`` or ``Error:`` starts one, other lines continue it."""
    out: list[tuple[int, str]] = []
    for line in text.splitlines():
        if line.startswith(WARNING):
            out.append((logging.WARNING, line[len(WARNING):].strip()))
        elif line.startswith(ERROR):
            out.append((logging.DEBUG, line[len(ERROR):].strip()))
        elif line.strip() and out:
            level, message = out[-1]
            out[-1] = (level, f"{message} {line.strip()}")
        elif line.strip():
            out.append((logging.WARNING, line.strip()))
    return out


class SumoMessages:
    """The error log of one SUMO simulation: a file made at construction (``folder``: the run's
    folder, None for the system's temporary folder; ``stem``: the start of its name)."""

    def __init__(self, folder: Path | None, stem: str):
        if folder is not None:
            folder.mkdir(parents=True, exist_ok=True)
        fd, name = tempfile.mkstemp(prefix=f".{stem}.sumo-messages.", suffix=".log", dir=folder)
        os.close(fd)
        self.path = Path(name)

    def arguments(self) -> list[str]:
        """SUMO's options that send its warnings to this log, and not to the console."""
        return ["--no-warnings", "true", "--error-log", str(self.path)]

    def close(self) -> int:
        """Log what SUMO wrote (call after the simulation closed) and delete the file; returns the
        number of warnings logged."""
        try:
            text = self.path.read_text(errors="replace")
        except FileNotFoundError:
            return 0
        finally:
            self.path.unlink(missing_ok=True)
        messages = parse_messages(text)
        for level, message in messages:
            log.log(level, "SUMO: %s", message)
        return sum(level == logging.WARNING for level, _ in messages)


__all__ = ["SumoMessages", "parse_messages"]

"""SUMO's warnings in Python's log, as they happen.

Two ways, by connection:

``live`` (libsumo: SUMO in this process, the default)  SUMO writes its warnings to the process's
    standard error (file descriptor 2) and buffers nothing there.  :meth:`SumoMessages.capture`
    points descriptor 2 at a temporary file for the length of one call into SUMO (loading, a
    simulation step, closing: the calls that warn) and, as soon as the call returns, gives
    descriptor 2 back and logs what SUMO wrote; Python's own standard error (the CLI's log and
    progress lines) is untouched between calls.  Descriptor 1 likewise: what SUMO prints to the
    console (a configuration's ``verbose`` or ``duration-log.statistics``) is logged at INFO
    instead of mixing into the CLI's standard output.  :func:`capturing` wraps the libsumo module so
    that every call of a world that changes the simulation (a step, adding, moving or removing a
    road user, closing; not the getters) is such a call.
``file`` (traci: SUMO in its own process, ``--gui`` and ``SumoRun(traci=True)``)  SUMO starts with
    ``--no-warnings true --error-log FILE``: its console copy of a warning is off and every warning
    and error goes to FILE, a temporary file in the run's folder (the system's temporary folder for
    a run without one).  SUMO buffers FILE and writes it out when the simulation closes, so
    :meth:`SumoMessages.close` reads it then and deletes the file.

Either way each warning is a ``logging`` WARNING of this module's logger
(``aif_traffic.adapters.sumo_messages``), ``SUMO: <SUMO's text>`` with SUMO's continuation lines
joined.  SUMO's errors are logged at DEBUG only: an error that stops SUMO also reaches the caller
as the exception of the call that failed.
"""

from __future__ import annotations

import contextlib
import logging
import os
import sys
import tempfile
from pathlib import Path

log = logging.getLogger(__name__)
WARNING, ERROR = "Warning: ", "Error: "
STDERR = 2  # the file descriptor SUMO writes its warnings to when it runs in this process
STDOUT = 1  # ... and its other console output (a configuration's verbose, duration-log.statistics)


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
    """SUMO's messages of one simulation.  ``folder``: the run's folder, None for the system's
    temporary folder; ``stem``: the start of the error log's name; ``live``: SUMO runs in this
    process and writes to its standard error (:meth:`capture`), else to an error log read at
    :meth:`close`."""

    def __init__(self, folder: Path | None, stem: str, live: bool = False):
        self.live = live
        self.warnings = 0  # logged so far
        self.errors: list[str] = []  # SUMO's errors so far (each also logged at DEBUG)
        if live:
            self._sink = tempfile.TemporaryFile()  # no name: nothing left behind in any folder
            self._out_sink = tempfile.TemporaryFile()
            self.path = None
            return
        if folder is not None:
            folder.mkdir(parents=True, exist_ok=True)
        fd, name = tempfile.mkstemp(prefix=f".{stem}.sumo-messages.", suffix=".log", dir=folder)
        os.close(fd)
        self.path = Path(name)

    def arguments(self) -> list[str]:
        """SUMO's options for this way: none live (SUMO's default, warnings to standard error);
        else its warnings to the error log, and not to the console."""
        return [] if self.live else ["--no-warnings", "true", "--error-log", str(self.path)]

    @contextlib.contextmanager
    def capture(self):
        """Around one call into SUMO (live): its standard error goes to this log's sink, and what
        it wrote is logged when the call returns.  A no-op for the error-log way."""
        if not self.live:
            yield
            return
        sys.stderr.flush()  # what Python had written stays Python's
        sys.stdout.flush()
        saved, saved_out = os.dup(STDERR), os.dup(STDOUT)
        os.dup2(self._sink.fileno(), STDERR)
        os.dup2(self._out_sink.fileno(), STDOUT)  # SUMO's console output is not the CLI's (its --json, its paths)
        try:
            yield
        finally:
            os.dup2(saved, STDERR)
            os.dup2(saved_out, STDOUT)
            os.close(saved)
            os.close(saved_out)
            self._drain()

    @staticmethod
    def _take(sink) -> str:
        """What ``sink`` holds, emptied."""
        fd = sink.fileno()
        size = os.fstat(fd).st_size
        if not size:
            return ""
        os.lseek(fd, 0, os.SEEK_SET)
        text = os.read(fd, size).decode(errors="replace")
        os.ftruncate(fd, 0)
        os.lseek(fd, 0, os.SEEK_SET)
        return text

    def _drain(self) -> None:
        """Log what the sinks hold (SUMO's standard output at INFO, line by line), and empty them."""
        text = self._take(self._sink)
        if text:
            self._log(text)
        for line in self._take(self._out_sink).splitlines():
            if line.strip():
                log.info("SUMO: %s", line.strip())

    def _log(self, text: str) -> None:
        for level, message in parse_messages(text):
            log.log(level, "SUMO: %s", message)
            self.warnings += level == logging.WARNING
            if level == logging.DEBUG:
                self.errors.append(message)

    def close(self) -> int:
        """Log what is left (the error log, after the simulation closed) and delete the sink or
        file; returns the number of warnings logged over the simulation."""
        if self.live:
            self._drain()
            self._sink.close()
            self._out_sink.close()
            return self.warnings
        try:
            text = self.path.read_text(errors="replace")
        except FileNotFoundError:
            return self.warnings
        finally:
            self.path.unlink(missing_ok=True)
        self._log(text)
        return self.warnings


class _CapturedDomain:
    """A libsumo domain (``vehicle``, ``simulation``, ...) whose calls that change the simulation
    run inside :meth:`SumoMessages.capture`: every function but the getters (``get*``), which
    read and do not warn, and are passed through untouched (a traffic world makes many)."""

    def __init__(self, domain, messages: SumoMessages):
        self._domain, self._messages = domain, messages

    def __getattr__(self, name):
        function = getattr(self._domain, name)
        if not callable(function) or name.startswith("get"):
            setattr(self, name, function)  # looked up once
            return function
        messages = self._messages

        def captured(*args, **kwargs):
            with messages.capture():
                return function(*args, **kwargs)

        setattr(self, name, captured)
        return captured


class _CapturedSumo:
    """The libsumo module with its domains' calls that change the simulation, and ``close``,
    inside :meth:`SumoMessages.capture`; every other name is the module's own."""

    def __init__(self, module, messages: SumoMessages):
        self._module, self._messages = module, messages

    def close(self, *args):
        with self._messages.capture():
            return self._module.close(*args)

    def __getattr__(self, name):
        attr = getattr(self._module, name)
        if isinstance(attr, type) and hasattr(attr, "getIDList"):  # a domain
            attr = _CapturedDomain(attr, self._messages)
        setattr(self, name, attr)
        return attr


def capturing(module, messages: SumoMessages):
    """libsumo (``module``) as a world uses it, its warnings logged as each call makes them."""
    return _CapturedSumo(module, messages)


__all__ = ["SumoMessages", "capturing", "parse_messages"]

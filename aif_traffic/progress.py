"""Progress of the CLI's long commands (batch, reproduce, animate, bench) on stderr, with tqdm.

The CLI layer only: library functions take a callback (``progress(done, total)`` and the like)
and never print; the command line turns the callback into one of these.

* On a terminal: a tqdm bar, redrawn in place (``\\r``) at most every :data:`TTY_INTERVAL` s.
* Anywhere else (a log file, a pipe, CI): whole lines, ``\\n``-terminated and without ``\\r``,
  in tqdm's own format (``tqdm.format_meter``) -- the first when the work starts, then at most
  one every :data:`LINE_INTERVAL` s, and a final one when it ends.

Use it as a context manager::

    with progress_bar(total=len(specs), desc="batch", unit="run") as bar:
        run_batch(..., progress=lambda done, failed, total, eta: bar.set(done, failed=failed))

``bar.skip(n)`` counts ``n`` items done before the command started (a resumed batch) without
counting them in the rate and the ETA.
"""

from __future__ import annotations

import shutil
import sys
import time
from typing import IO, Any, Callable

from tqdm import tqdm

LINE_INTERVAL = 5.0  # [s] at least this long between two plain progress lines (not a terminal)
TTY_INTERVAL = 0.1  # [s] tqdm's mininterval on a terminal


def _is_tty(stream: IO[str]) -> bool:
    isatty = getattr(stream, "isatty", None)
    try:
        return bool(isatty and isatty())
    except ValueError:  # a closed stream
        return False


def _postfix_text(postfix: dict[str, Any]) -> str:
    return ", ".join(f"{k}={v}" for k, v in postfix.items())


class BarProgress:
    """A tqdm bar on a terminal; :meth:`set` moves it to an absolute count."""

    def __init__(self, total: int | None, desc: str, unit: str, stream: IO[str]):
        # the terminal's size with shutil's fallback (80 x 24) where it reports 0 x 0 (some CI ptys):
        # tqdm would take 0 rows and hide the bar
        size = shutil.get_terminal_size()
        self.bar = tqdm(total=total, desc=desc, unit=unit, file=stream, mininterval=TTY_INTERVAL,
                        ncols=size.columns, nrows=size.lines, leave=True, ascii=None)

    def set(self, done: int, total: int | None = None, **postfix: Any) -> None:
        """``done`` of ``total`` (unchanged when None) finished; ``postfix`` shown after the bar."""
        if total is not None and total != self.bar.total:
            self.bar.total = total
        if postfix:
            self.bar.set_postfix_str(_postfix_text(postfix), refresh=False)
        self.bar.update(done - self.bar.n)  # tqdm redraws at most every mininterval

    def skip(self, done: int) -> None:
        """``done`` items finished before this command started (a resumed batch): counted, not timed."""
        self.bar.initial = self.bar.n = self.bar.last_print_n = done
        self.bar.refresh()

    def close(self) -> None:
        self.bar.close()


class LineProgress:
    """Plain lines (no ``\\r``) for a stream that is not a terminal: the first at the first
    :meth:`set` or :meth:`skip` (the work's start), then at most one every ``interval`` s, and a
    last one at :meth:`close` unless the last line written already showed the final state."""

    def __init__(self, total: int | None, desc: str, unit: str, stream: IO[str], interval: float = LINE_INTERVAL,
                 clock: Callable[[], float] = time.monotonic):
        self.total, self.desc, self.unit, self.stream = total, desc, unit, stream
        self.interval, self.clock = interval, clock
        self.start = clock()
        self.done, self.initial, self.postfix = 0, 0, ""
        self.last_line: float | None = None  # clock time of the last line written (None: none yet)
        self.written_state: tuple | None = None

    def _line(self) -> str:
        return tqdm.format_meter(self.done, self.total, self.clock() - self.start, prefix=self.desc,
                                 unit=self.unit, postfix=self.postfix or None, ascii=True, ncols=0,
                                 initial=self.initial)

    def _write(self) -> None:
        self.stream.write(self._line().replace("\r", "") + "\n")
        self.stream.flush()
        self.last_line = self.clock()
        self.written_state = (self.done, self.total, self.postfix)

    def set(self, done: int, total: int | None = None, **postfix: Any) -> None:
        """``done`` of ``total`` (unchanged when None) finished; ``postfix`` shown after the counts.
        A line is written only when ``interval`` s have passed since the last one."""
        self.done = done
        self.total = self.total if total is None else total
        if postfix:
            self.postfix = _postfix_text(postfix)
        if self.last_line is None or self.clock() - self.last_line >= self.interval:
            self._write()

    def skip(self, done: int) -> None:
        """``done`` items finished before this command started (a resumed batch): counted, not in
        the rate."""
        self.done = self.initial = done
        if self.last_line is None:
            self._write()

    def close(self) -> None:
        """The final line, unless the last one showed this state or none was written (the
        command stopped before its work began)."""
        if self.last_line is not None and self.written_state != (self.done, self.total, self.postfix):
            self._write()


class NoProgress:
    """``--quiet``: nothing written."""

    def set(self, done: int, total: int | None = None, **postfix: Any) -> None:
        """Ignored."""
        del done, total, postfix

    def skip(self, done: int) -> None:
        """Ignored."""
        del done

    def close(self) -> None:
        """Nothing to close."""


class progress_bar:  # noqa: N801 - used like a function: ``with progress_bar(...) as bar``
    """The progress display for ``stream`` (default ``sys.stderr``): a :class:`BarProgress` on a
    terminal, a :class:`LineProgress` otherwise, a :class:`NoProgress` when not ``enabled``."""

    def __init__(self, total: int | None, desc: str, unit: str = "it", stream: IO[str] | None = None,
                 enabled: bool = True, interval: float = LINE_INTERVAL):
        stream = sys.stderr if stream is None else stream
        if not enabled:
            self.display: BarProgress | LineProgress | NoProgress = NoProgress()
        elif _is_tty(stream):
            self.display = BarProgress(total, desc, unit, stream)
        else:
            self.display = LineProgress(total, desc, unit, stream, interval)

    def __enter__(self):
        return self.display

    def __exit__(self, *exc) -> None:
        self.display.close()

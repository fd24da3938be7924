"""numba compilation of the planner's hot loops, with the pure-numpy code as the reference.

numba is a dependency.  Where it cannot be imported (a Python release it does not support yet),
``available()`` is False and every caller runs its pure-numpy implementation instead; the tests
run both and compare them.  Compiled functions are cached on disk next to their module
(``__pycache__``), so only the first process after an install pays the compile time (a few seconds).
"""

from __future__ import annotations

import importlib.util
from typing import Callable, TypeVar

F = TypeVar("F", bound=Callable)

_NUMBA = importlib.util.find_spec("numba") is not None


def available() -> bool:
    """Whether the compiled kernels can be used."""
    return _NUMBA


def use_compiled(requested: bool) -> bool:
    """The configuration's ``compiled`` switch, honoured only where numba is installed."""
    return requested and _NUMBA


def kernel(fn: F | None = None, *, inline: bool = False):
    """Compile ``fn`` lazily in nopython mode (first call), cached on disk; without numba, the
    function is returned as it is and never called by the library (callers check :func:`available`).
    ``inline``: a helper called from other kernels in their inner loops, inlined into them
    (a call passing arrays costs reference counting, ~100 ns)."""
    def wrap(f):
        if not _NUMBA:
            return f
        import numba

        return numba.njit(cache=True, nogil=True, inline="always" if inline else "never")(f)

    return wrap(fn) if fn is not None else wrap

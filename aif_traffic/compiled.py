"""numba compilation of the planner's hot loops, with the pure-numpy code as the reference.

numba is a dependency.  Where it cannot be imported (a Python release it does not support yet),
``available()`` is False and every caller runs its pure-numpy implementation instead; the tests
run both and compare them.  Compiled functions are cached on disk next to their module
(``__pycache__``), so only the first process after an install pays the compile time (a few seconds).
"""

from __future__ import annotations

from typing import Callable, TypeVar

F = TypeVar("F", bound=Callable)

try:  # installed is not enough: numba refuses to import beside a numpy release it does not support
    import numba
except ImportError:
    numba = None

_NUMBA = numba is not None


def available() -> bool:
    """Whether the compiled kernels can be used."""
    return _NUMBA


def use_compiled(requested: bool) -> bool:
    """The configuration's ``compiled`` switch, honoured only where numba is installed."""
    return requested and _NUMBA


def kernel(fn: F) -> F:
    """Compile ``fn`` lazily in nopython mode (first call), cached on disk; without numba, the
    function is returned as it is and never called by the library (callers check :func:`available`)."""
    if not _NUMBA:
        return fn
    return numba.njit(cache=True, nogil=True)(fn)

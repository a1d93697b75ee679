"""numba's on-disk cache for core's compiled functions, keyed on all of core's compiled sources.

numba keys a cached function on its own source file only, so a change in a function it calls from
another module (the solver's step calls ``core.filters`` and ``core.quat``) would keep the old
compiled code running. :func:`install`, called before any ``@njit(cache=True)`` in core (``core.quat``,
``core.filters`` and ``core.solver`` call it first), puts locators ahead of numba's own that stamp
core's functions with a digest of every such source: any edit recompiles them all, once.
Where the cache goes is unchanged (``NUMBA_CACHE_DIR``, else ``__pycache__`` beside the sources,
else the user-wide cache directory). Reads source files; computes nothing posebridge outputs.
"""
from __future__ import annotations

import hashlib
from pathlib import Path

from numba.core import caching

_HERE = Path(__file__).resolve().parent
#: The core modules whose functions are compiled with ``cache=True``.
SOURCES = ("camera.py", "filters.py", "quat.py", "solver.py", "tilt.py")


def _digest() -> str:
    h = hashlib.sha256()
    for name in SOURCES:
        h.update(name.encode() + b"\0" + (_HERE / name).read_bytes())
    return h.hexdigest()


_DIGEST = _digest()


def _core_locator(base: type) -> type:
    class Locator(base):
        """``base``, for core's functions only, stamped with the digest of all of core's sources."""

        def get_source_stamp(self):
            return _DIGEST

        @classmethod
        def from_function(cls, py_func, py_file):
            if Path(py_file).resolve().parent != _HERE:
                return None
            return super().from_function(py_func, py_file)

    Locator.__name__ = Locator.__qualname__ = f"Core{base.__name__}"
    return Locator


_OURS = [_core_locator(b) for b in (caching.UserProvidedCacheLocator, caching.InTreeCacheLocator,
                                     caching.UserWideCacheLocator)]


def install() -> None:
    """Put the locators in front of numba's (once per process)."""
    classes = caching.CacheImpl._locator_classes
    if classes[:len(_OURS)] != _OURS:
        classes[:0] = _OURS

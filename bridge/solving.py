"""Building the solver for a command: numba compiles its per-frame step on a machine's first run
(about 10 s, then cached), which a user should be told about rather than left waiting in silence."""
from __future__ import annotations

import sys
import threading

from posebridge.core.skeleton import Skeleton
from posebridge.core.solver import Solver, SolverConfig

#: Building a Solver from numba's cache takes well under this (seconds); past it, say why.
NOTICE_AFTER_S = 1.0


def build_solver(skeleton: Skeleton, config: SolverConfig) -> Solver:
    """A Solver, compiled or loaded from numba's cache now (so the first frame never stalls); a
    line on stderr if that takes longer than :data:`NOTICE_AFTER_S`."""
    timer = threading.Timer(NOTICE_AFTER_S, lambda: print(
        "posebridge: compiling the solver for this machine (the first run only, about 10 s)…",
        file=sys.stderr, flush=True))
    timer.daemon = True
    timer.start()
    try:
        return Solver(skeleton, config)
    finally:
        timer.cancel()

"""One batch worker: its estimators and solver built once, then one whole input per task.

The same object serves a process of the pool (:mod:`bridge.batch_pool`) and a Ray actor
(:mod:`bridge.batch_ray`). A task is one input with its output paths; the result is a plain dict
(the manifest's line less its time), so it crosses a process or machine boundary as is. A whole
video is one task: tracking and smoothing need its frames in order.
"""
from __future__ import annotations

import argparse
import glob
import os
import socket
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from posebridge.errors import UserError

#: Temporary names the writers use beside an output until it is complete (protocols/files.py
#: atomic_path), and the ``.partial-PID`` name that convert's own writer used before: what an interrupted
#: worker may leave.
TEMP_PATTERNS = (".{name}.tmp*", ".{name}.partial-*")


@dataclass(frozen=True)
class Task:
    """One input to convert: ``path`` absolute, ``outputs`` absolute paths (their suffixes name
    their types), ``index`` its place in the batch."""

    index: int
    path: str
    outputs: tuple[str, ...]


class Worker:
    """Converts task after task with one set of estimators (``threads`` intra-op threads each, 1 in
    a pool of N: their onnxruntime sessions are what is worth building once) and the solver's
    compiled step, loaded once per process (a Solver for each input costs a millisecond and keeps
    no state of the last one). ``options``: ``posebridge convert``'s parsed options, as a dict."""

    def __init__(self, options: dict, threads: int | None = 1):
        from posebridge.avatars import resolve
        from posebridge.convert import EstimatorCache, solver_config
        from posebridge.core.solver import Solver
        from posebridge.core.skeleton import default_skeleton
        import cv2
        self.args = argparse.Namespace(**options)
        if self.args.threads is None:
            self.args.threads = threads
        if self.args.threads == 1:
            # One core per worker: OpenCV's own decoding threads would only compete with the
            # other workers (measured: 17 ms per frame with one, 19 with its default).
            cv2.setNumThreads(1)
        self.skel, self.avatar = resolve(self.args.avatar)
        solver_config(self.args)                                   # bad settings fail here, once
        # Load (or compile) the solver's step now, not inside the first input's timing.
        Solver(default_skeleton()).solve_rows(np.zeros(1), np.zeros((1, 33, 5)))
        self.estimators = EstimatorCache(self.args.threads, self.args.provider,
                                         hands=not getattr(self.args, "no_hands", False),
                                         face=not getattr(self.args, "no_face", False))
        self.who = f"{socket.gethostname()}:{os.getpid()}"

    def convert(self, task: Task) -> dict:
        """Convert ``task``; never raises for a bad input (its error is in the result)."""
        from posebridge.convert import convert_input
        from posebridge.progress import Progress
        progress = Progress(enabled=False)
        t0 = time.perf_counter()
        result = {"index": task.index, "path": task.path, "status": "done", "frames": 0, "seconds": 0.0,
                  "video_seconds": 0.0, "outputs": list(task.outputs), "error": None, "worker": self.who,
                  "inference_s": 0.0, "inferred": 0}
        try:
            for out in task.outputs:
                Path(out).parent.mkdir(parents=True, exist_ok=True)
            done = convert_input(task.path, list(task.outputs), self.args, self.skel, self.avatar, progress,
                                 estimators=self.estimators, require_person=True)
            result.update(frames=done.frames, video_seconds=round(done.seconds, 3))
            if done.inference:
                # The inference stage: decoding and the estimator, frame by frame.
                rate = progress.rate()
                result.update(inferred=progress.done, inference_s=progress.done / rate if rate else 0.0)
        except UserError as exc:
            result.update(status="failed", error=str(exc), outputs=[])
        except OSError as exc:
            result.update(status="failed", error=f"{task.path}: {exc.strerror or exc}", outputs=[])
        except Exception as exc:   # a bug must not end the batch: it is this input's failure
            result.update(status="failed", error=f"{task.path}: internal error: {type(exc).__name__}: {exc}",
                          outputs=[])
        result["seconds"] = round(time.perf_counter() - t0, 3)
        return result

    def close(self) -> None:
        self.estimators.close()


def usable_cores() -> int:
    """The cores this process may run on (its CPU affinity, e.g. a container's share), else all."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except (AttributeError, OSError):       # not on macOS or Windows
        return os.cpu_count() or 1


def remove_temporaries(outputs: list[str] | tuple[str, ...]) -> None:
    """Delete what an interrupted writer left beside ``outputs`` (never an output itself)."""
    for out in outputs:
        p = Path(out)
        if p.parent.is_dir():
            for pattern in TEMP_PATTERNS:
                for tmp in p.parent.glob(pattern.format(name=glob.escape(p.name))):
                    tmp.unlink(missing_ok=True)

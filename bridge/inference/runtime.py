"""onnxruntime sessions: threads, spinning off, execution provider selection, and two models at once."""
from __future__ import annotations

import collections
import concurrent.futures
import os
import threading
from pathlib import Path

import numpy as np
import onnxruntime as ort

#: ``--provider`` names → onnxruntime execution providers.
PROVIDERS: dict[str, str] = {
    "cpu": "CPUExecutionProvider",
    "cuda": "CUDAExecutionProvider",
    "tensorrt": "TensorrtExecutionProvider",
    "coreml": "CoreMLExecutionProvider",
    "directml": "DmlExecutionProvider",
    "openvino": "OpenVINOExecutionProvider",
}


def available_providers() -> list[str]:
    """The ``--provider`` names the installed onnxruntime can run."""
    have = set(ort.get_available_providers())
    return [k for k, v in PROVIDERS.items() if v in have]


def make_session(path: str | Path, provider: str = "cpu", threads: int | None = None) -> ort.InferenceSession:
    """An InferenceSession for ``path`` on ``provider`` (CPU kept as the fallback for unsupported nodes).

    The installed models hold only the outputs posebridge reads (``models.install_models`` prunes
    them once), so loading needs no ``onnx``. Spinning is off: the detector and landmark sessions
    share the cores and spinning threads of one starve the other (measured on 2 cores).
    """
    key = provider.lower()
    if key not in PROVIDERS:
        raise ValueError(f"unknown provider {provider!r}; choose one of: {', '.join(PROVIDERS)}")
    if key not in available_providers():
        raise ValueError(f"provider {provider!r} is not available in this onnxruntime "
                         f"(available: {', '.join(available_providers())})")
    so = ort.SessionOptions()
    so.log_severity_level = 3
    so.graph_optimization_level = ort.GraphOptimizationLevel.ORT_ENABLE_ALL
    so.add_session_config_entry("session.intra_op.allow_spinning", "0")
    so.add_session_config_entry("session.inter_op.allow_spinning", "0")
    so.execution_mode = ort.ExecutionMode.ORT_SEQUENTIAL
    so.inter_op_num_threads = 1
    if threads:
        so.intra_op_num_threads = int(threads)
    providers = [PROVIDERS[key]] + (["CPUExecutionProvider"] if key != "cpu" else [])
    return ort.InferenceSession(str(path), so, providers=providers)


def usable_cores() -> int:
    """The cores this process may run on (its affinity where the OS says, else all)."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except (AttributeError, OSError):   # (macOS and Windows have no sched_getaffinity)
        return os.cpu_count() or 1


def lane_threads(threads: int | None, provider: str = "cpu") -> int | None:
    """Intra-op threads of a session that runs side by side with another (:class:`Lanes`), or None
    when models should run one after the other: an explicit ``threads`` (every session that many,
    as batch workers ask with 1), a non-CPU provider (the device schedules its own work) or one core.

    On the CPU two small models side by side on half the cores each beat the same two one after
    the other on all of them: measured on this 2-core machine, both hands' recrop + landmark models
    18.1 ms after the body against 20.2 ms, and the body beside the face landmark model 22.1 against
    26.3 ms (these models use two cores poorly: hand_recrop is no faster on two than on one).
    """
    if threads is not None or (provider or "cpu").lower() != "cpu":
        return None
    cores = usable_cores()
    return max(1, cores // 2) if cores >= 2 else None


_LANE = threading.local()


class SplitSession:
    """One model as two sessions: ``solo`` (all the threads) for a call made alone, ``lane`` (half
    the cores) for a call made inside :meth:`Lanes.side_by_side`. The two give the same outputs
    (onnxruntime's CPU kernels split the work, not the sums, across threads; tested). Reads like an
    ``InferenceSession`` to the model wrappers, which need not know which one runs."""

    def __init__(self, solo: ort.InferenceSession, lane: ort.InferenceSession):
        self.solo, self.lane = solo, lane

    def run(self, output_names, input_feed, run_options=None):
        session = self.lane if getattr(_LANE, "side_by_side", False) else self.solo
        return session.run(output_names, input_feed, run_options)

    def get_inputs(self):
        return self.solo.get_inputs()

    def get_outputs(self):
        return self.solo.get_outputs()


def split_session(path: str | Path, provider: str, threads: int | None, lane: int | None):
    """``make_session`` alone when ``lane`` is None (no side-by-side runs), else a :class:`SplitSession`."""
    solo = make_session(path, provider, threads)
    return solo if lane is None else SplitSession(solo, make_session(path, provider, lane))


class ScheduleChooser:
    """Whether two at a time (:class:`Lanes`) beats one after the other *now*, from the frames' own times.

    Two at a time wins on an idle machine and loses on a busy one: measured on the shared 2-core
    machine at load average 4–5, body + hands 63.8 against 43.4 ms a frame, with the face 72.1
    against 57.8 (a lane whose thread is descheduled holds the frame up, where onnxruntime's parallel
    loops let the other thread take its work over); idle, 22.0 against 25.4 ms. So the estimator
    probes both — ``block`` frames each way, twice, alternating — keeps the faster by median for
    ``period`` frames, and probes again then, or sooner when the kept schedule's frames grow
    ``slowdown`` times slower than they were while probed (the load changed). Either schedule gives
    the same outputs, so switching changes only the time a frame takes.
    """

    def __init__(self, block: int = 8, period: int = 240, slowdown: float = 1.3, window: int = 30):
        self.block, self.period, self.slowdown, self.window = int(block), int(period), float(slowdown), int(window)
        self.side_by_side = True
        self._probe: dict[bool, list[float]] = {True: [], False: []}
        self._probing = 0          # frames into the probe (0 … 4·block − 1); −1: keeping a choice
        self._kept = 0             # frames since the choice
        self._kept_ms = 0.0        # the kept schedule's probe median
        self._recent: collections.deque[float] = collections.deque(maxlen=self.window)
        #: How many frames ran two at a time and one after the other (benchmarks and tests).
        self.frames = {True: 0, False: 0}

    def pick(self) -> bool:
        """The schedule for the next frame (True: two at a time)."""
        if self._probing >= 0:
            self.side_by_side = (self._probing // self.block) % 2 == 0
        return self.side_by_side

    def record(self, seconds: float) -> None:
        """The time the frame just picked for took."""
        ms = float(seconds) * 1000.0
        self.frames[self.side_by_side] += 1
        if self._probing >= 0:
            self._probe[self.side_by_side].append(ms)
            self._probing += 1
            if self._probing >= 4 * self.block:
                both = float(np.median(self._probe[True])), float(np.median(self._probe[False]))
                self.side_by_side = both[0] < both[1]
                self._kept_ms = min(both)
                self._probing, self._kept = -1, 0
                self._recent.clear()
                self._probe = {True: [], False: []}
            return
        self._kept += 1
        self._recent.append(ms)
        slower = len(self._recent) == self.window and np.median(self._recent) > self.slowdown * self._kept_ms
        if self._kept >= self.period or slower:
            self._probing = 0


class Lanes:
    """Calls run two at a time: the calling thread and one worker thread take them in order, each
    call inside ``side_by_side`` so that :class:`SplitSession` models run on their lane sessions (a
    call left alone runs on its solo sessions). onnxruntime releases the GIL while a model runs, and
    so do OpenCV's crops, so the two really overlap.

    ``chooser``: a :class:`ScheduleChooser` that turns the lanes off while one after the other is
    faster (``begin_frame`` / ``end_frame`` around each frame); None: always on. While off, ``run``
    makes its calls one after the other on this thread."""

    def __init__(self, chooser: ScheduleChooser | None = None):
        self._worker = concurrent.futures.ThreadPoolExecutor(max_workers=1, thread_name_prefix="posebridge-lane")
        self.chooser = chooser
        self.active = True

    def begin_frame(self) -> None:
        if self.chooser is not None:
            self.active = self.chooser.pick()

    def end_frame(self, seconds: float) -> None:
        if self.chooser is not None:
            self.chooser.record(seconds)

    def run(self, *calls):
        """Each call's result, in order. One call runs alone on this thread; two or more are shared
        out in the order given (so put a long one first). An exception from any call is raised here
        once both threads have stopped, so nothing runs on after the frame."""
        if len(calls) < 2 or not self.active:
            return [c() for c in calls]
        results: list = [None] * len(calls)
        errors: list[BaseException] = []
        order = iter(range(len(calls)))
        lock = threading.Lock()

        def take() -> None:
            _LANE.side_by_side = True
            try:
                while not errors:
                    with lock:
                        k = next(order, None)
                    if k is None:
                        return
                    try:
                        results[k] = calls[k]()
                    except BaseException as exc:   # (re-raised on the calling thread)
                        errors.append(exc)
            finally:
                _LANE.side_by_side = False

        pending = self._worker.submit(take)
        take()
        pending.result()
        if errors:
            raise errors[0]
        return results

    def side_by_side(self, first, second):
        """``(first(), second())``, run at the same time."""
        a, b = self.run(first, second)
        return a, b

    def close(self) -> None:
        self._worker.shutdown(wait=True)

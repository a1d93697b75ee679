"""onnxruntime sessions: threads, spinning off, execution provider selection, and two models at once."""
from __future__ import annotations

import concurrent.futures
import os
import threading
from pathlib import Path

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


class Lanes:
    """Calls run two at a time: the calling thread and one worker thread take them in order, each
    call inside ``side_by_side`` so that :class:`SplitSession` models run on their lane sessions (a
    call left alone runs on its solo sessions). onnxruntime releases the GIL while a model runs, and
    so do OpenCV's crops, so the two really overlap."""

    def __init__(self):
        self._worker = concurrent.futures.ThreadPoolExecutor(max_workers=1, thread_name_prefix="posebridge-lane")

    def run(self, *calls):
        """Each call's result, in order. One call runs alone on this thread; two or more are shared
        out in the order given (so put a long one first). An exception from any call is raised here
        once both threads have stopped, so nothing runs on after the frame."""
        if len(calls) < 2:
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

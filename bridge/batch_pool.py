"""The batch on one machine: a process pool of N workers, each a :class:`bridge.batch_worker.Worker`.

Tasks go out one at a time in the order given (longest first), so a free worker takes the next.
Workers ignore SIGINT (a terminal's Ctrl+C reaches the whole process group): the parent alone
decides, ends them (SIGTERM, which a worker turns into an exit that runs its writers' clean-up,
so no temporary file stays) and says which inputs were interrupted.
"""
from __future__ import annotations

import multiprocessing
import signal
from collections.abc import Callable, Iterable

from posebridge.batch_worker import Task, Worker

_worker: Worker | None = None
_worker_args: tuple[dict, int | None] = ({}, 1)


def _exit_on_term(signum, frame) -> None:
    raise SystemExit(128 + signum)     # unwinds: atomic writers delete their temporary files


def _init(options: dict, threads: int | None) -> None:
    global _worker_args
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, _exit_on_term)
    _worker_args = (options, threads)


def _convert(task: Task) -> dict:
    global _worker
    if _worker is None:
        # Built on the first task, not in the initializer: a failure here is that task's (and the
        # next's), where an initializer that raises would have the pool start workers forever.
        try:
            _worker = Worker(*_worker_args)
        except Exception as exc:
            return {"index": task.index, "path": task.path, "status": "failed", "frames": 0, "seconds": 0.0,
                    "video_seconds": 0.0, "outputs": [], "error": f"cannot start a worker: {exc}",
                    "worker": None, "inference_s": 0.0, "inferred": 0}
    return _worker.convert(task)


def run_pool(tasks: list[Task], options: dict, workers: int, on_result: Callable[[dict], None],
             threads: int | None = 1) -> None:
    """Convert ``tasks`` on ``workers`` processes; ``on_result`` gets each result as it ends (in
    the parent). KeyboardInterrupt propagates once the workers are ended."""
    # Fresh interpreters, not forks: forked workers ran 1.5-2x slower per frame here (the parent's
    # OpenCV and onnxruntime state comes along), and spawn is what macOS and Windows have anyway.
    ctx = multiprocessing.get_context("spawn")
    pool = ctx.Pool(max(1, workers), initializer=_init, initargs=(options, threads))
    try:
        results: Iterable[dict] = pool.imap_unordered(_convert, tasks, chunksize=1)
        for result in results:
            on_result(result)
        pool.close()
    except BaseException:
        pool.terminate()
        raise
    finally:
        pool.join()

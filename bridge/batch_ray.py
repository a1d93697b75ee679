"""The batch on a Ray cluster: one actor per CPU (``num_cpus=1``), each a
:class:`bridge.batch_worker.Worker`, fed one input at a time through Ray's ``ActorPool``.

``address`` None starts a local cluster of ``workers`` CPUs (``ray.init(num_cpus=…)``); ``"auto"`` or
``ray://host:port`` joins a running one. Actors write their outputs themselves, to the paths the
tasks name: on a cluster of several machines OUTDIR must be the same shared folder on each (an NFS
or object-store mount at one path). Ray is the optional ``ray`` extra; without it this says, in
one line, how to install it.
"""
from __future__ import annotations

import logging
from collections.abc import Callable

from posebridge.batch_worker import Task, Worker, usable_cores
from posebridge.errors import UserError

INSTALL_HINT = "--ray needs Ray: pip install 'posebridge[ray]' (or pip install ray)"


def import_ray():
    """The ``ray`` module; UserError (one line, how to install it) where it is missing."""
    try:
        import ray
        from ray.util import ActorPool  # noqa: F401  (checked here: a broken install fails now)
    except ImportError as exc:
        raise UserError(f"{INSTALL_HINT} ({exc})") from None
    return ray


class _Actor(Worker):
    """A Worker as a Ray actor (ray.remote wraps it in :func:`run_ray`)."""

    def ready(self) -> bool:
        return True


def run_ray(tasks: list[Task], options: dict, workers: int | None, on_result: Callable[[dict], None],
            address: str | None = None, threads: int | None = 1) -> int:
    """Convert ``tasks`` on Ray actors; ``on_result`` gets each result as it ends (in the driver).
    Returns the number of actors. KeyboardInterrupt propagates once the actors are ended (and the
    local cluster, if this call started it, shut down)."""
    ray = import_ray()
    from ray.util import ActorPool
    started = not ray.is_initialized()
    if started:
        # The dashboard, its agents and the workers' log forwarding are not needed for a batch:
        # they would cost start-up time and print to the console.
        kwargs = dict(include_dashboard=False, logging_level=logging.WARNING, log_to_driver=False,
                      configure_logging=True)
        if address:
            ray.init(address=address, **kwargs)
        else:
            ray.init(num_cpus=workers or usable_cores(), **kwargs)
    actors = []
    try:
        n = workers or max(1, int(ray.cluster_resources().get("CPU", 1)))
        cls = ray.remote(num_cpus=1)(_Actor)
        actors = [cls.remote(options, threads) for _ in range(n)]
        pool = ActorPool(actors)
        for task in tasks:
            pool.submit(lambda actor, t: actor.convert.remote(t), task)
        while pool.has_next():
            on_result(pool.get_next_unordered())
        return n
    finally:
        for a in actors:
            ray.kill(a)
        if started:
            ray.shutdown()

"""The pose stream's clients and which message each gets, decided without sockets.

Every client first gets the hello (:func:`hello_text`), then pose frames: :meth:`Stream.publish`
hands an encoded frame to every client's :class:`Outbox`, and the server's I/O (bridge/ws_server.py)
asks :meth:`Stream.next_frame` what to write to a client whose socket is ready and reports
:meth:`Stream.frame_sent` once the client took it. A slow client — one whose last send is still in
progress — gets only the newest frame (latest frame wins); a client that keeps up gets every frame.

Sans-I/O, in the shape of websockets' own protocol core: events in (publish, join, leave, sent),
decisions out (which client to wake, which frame to write). One thread drives a :class:`Stream`
(the server's event loop), but for :meth:`Stream.remember` and :meth:`Stream.stats`, which any
thread may call.
"""
from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass, field
from typing import Callable, Hashable

from posebridge.protocols import ws_messages

#: Frames a keeping-up client may have queued: when the server thread itself was held up (a busy
#: machine), frames are sent late rather than lost; a client that is slow never gets more than one.
BURST = 8


@dataclass(eq=False)  # identity-hashed: one per client
class Outbox:
    """One client's queue of encoded frames.

    While a send to this client is in progress (its socket is full: the client is slow), a new
    frame replaces everything queued — latest frame wins. While the client's task is idle it is
    keeping up, so frames queue (at most ``BURST``, oldest dropped) until the task runs.
    """

    queue: deque = field(default_factory=deque)
    sending: bool = False
    sent: int = 0
    dropped: int = 0

    def offer(self, text: str) -> None:
        if self.sending:
            self.dropped += len(self.queue)
            self.queue.clear()
        elif len(self.queue) >= BURST:
            self.queue.popleft()
            self.dropped += 1
        self.queue.append(text)


class Stream:
    """The stream's clients (any hashable key: the server uses its connections) and their outboxes.

    ``latest`` is the newest frame (a late joiner starts from it); ``published`` counts frames.
    """

    def __init__(self) -> None:
        self.latest: str | None = None
        self.published = 0
        self._boxes: dict[Hashable, Outbox] = {}

    @property
    def clients(self) -> int:
        return len(self._boxes)

    def remember(self, text: str) -> None:
        """Count a frame and keep it for the next joiner, offering it to no one (safe from any
        thread: the publisher uses it while no client is connected)."""
        self.latest = text
        self.published += 1

    def offer(self, text: str) -> list[Hashable]:
        """Queue a frame (already remembered) for every client; returns the clients that now have a
        frame to send (all of them)."""
        for box in self._boxes.values():
            box.offer(text)
        return list(self._boxes)

    def publish(self, text: str) -> list[Hashable]:
        """:meth:`remember` and :meth:`offer` in one (the server does them on two threads)."""
        self.remember(text)
        return self.offer(text)

    def join(self, client: Hashable) -> bool:
        """Add a client (after its hello); True when it has a frame to send at once (the latest)."""
        box = self._boxes[client] = Outbox()
        if self.latest is not None:
            box.offer(self.latest)
        return bool(box.queue)

    def leave(self, client: Hashable) -> None:
        self._boxes.pop(client, None)

    def next_frame(self, client: Hashable) -> str | None:
        """The frame to write to ``client`` now (it is then in flight until :meth:`frame_sent`), or
        None when it has none queued (or has left)."""
        box = self._boxes.get(client)
        if box is None or not box.queue:
            return None
        box.sending = True
        return box.queue.popleft()

    def frame_sent(self, client: Hashable) -> None:
        """``client`` took the frame in flight: it keeps up again."""
        box = self._boxes.get(client)
        if box is not None:
            box.sending = False
            box.sent += 1

    def idle(self, client: Hashable) -> bool:
        """True when ``client`` is a stream client with no send in progress (it reads: a polite close
        frame will reach it)."""
        box = self._boxes.get(client)
        return box is not None and not box.sending

    def stats(self) -> dict:
        """``clients``, ``published``, ``sent``, ``dropped`` and ``per_client`` (the ``/status``
        object's ``ws`` section; safe from any thread)."""
        boxes = _snapshot(self._boxes)
        return {"clients": len(boxes), "published": self.published,
                "sent": sum(b.sent for b in boxes), "dropped": sum(b.dropped for b in boxes),
                "per_client": [{"sent": b.sent, "dropped": b.dropped} for b in boxes]}


def _snapshot(boxes: dict) -> list[Outbox]:
    # Called from another thread while the loop adds or removes a client: retry the copy.
    for _ in range(10):
        try:
            return list(boxes.values())
        except RuntimeError:
            continue
    return []


def hello_text(hello: dict, status: Callable[[], dict] | None) -> str:
    """The first message every client gets: ``hello`` (``"type": "hello"`` first, added when
    missing) with the current telemetry as ``"status"`` when a status callable is given. A
    failing callable gives ``{"error": …}``: a broken status source must not refuse connections."""
    obj = {"type": "hello", **{k: v for k, v in hello.items() if k != "type"}}
    if status is not None:
        try:
            obj["status"] = finite(status())
        except Exception as exc:  # any failure of the caller's callable: said in the hello, not raised
            obj["status"] = {"error": str(exc)}
    return ws_messages.encode(obj)


def finite(obj):
    """``obj`` with every non-finite float as None: JSON has no NaN (browsers cannot parse one)."""
    if isinstance(obj, float):
        return obj if math.isfinite(obj) else None
    if isinstance(obj, dict):
        return {k: finite(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [finite(v) for v in obj]
    return obj

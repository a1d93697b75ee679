"""The WebSocket stream and the built-in viewer, on one port, in a thread of their own.

Routes (GET only):

- ``/ws``          the pose stream: ``hello`` then ``pose`` messages (protocols.ws_messages)
- ``/``            the viewer page (bridge/viewer/index.html)
- ``/viewer/NAME`` the viewer's own files (bridge/viewer, no sub-folders)
- ``/vendor/…``    the three / three-vrm module files the page imports (bridge/viewer/vendor: copied
                   from npm's lock into the package, so an installed posebridge needs no Node.js)
- ``/avatar.vrm``  the avatar file, or 404 when there is none
- ``/status``      JSON: the ``status`` callable's object + ``"ws"`` (clients, frames, drops) and
                   ``"viewer"`` (whether an avatar is served)

Only files from fixed tables are served: a request path is looked up, never joined onto a folder,
so there is no traversal and no listing. ``publish`` encodes a frame once and hands it to every
client's outbox; a task per client sends when that client's socket is ready. A slow or stalled
client gets only the newest frame (older ones dropped) and never slows the caller or the other
clients (see _Client).
"""
from __future__ import annotations

import asyncio
import hmac
import ipaddress
import json
import logging
import socket
import threading
from collections import deque
from dataclasses import dataclass, field
from http import HTTPStatus
from pathlib import Path
from typing import Callable
from urllib.parse import parse_qs, urlsplit

from websockets.asyncio.server import Server, ServerConnection, serve
from websockets.datastructures import Headers
from websockets.exceptions import ConnectionClosed
from websockets.http11 import Request, Response

from posebridge.errors import UserError
from posebridge.core.pose import Pose
from posebridge.protocols import ws_messages

log = logging.getLogger("posebridge.ws")

VIEWER_DIR = Path(__file__).with_name("viewer")
#: three and @pixiv/three-vrm's module files in node_modules' layout (``./dev.sh vendor`` copies
#: them from the npm lock; they ship as package data): ``/vendor/P`` serves ``VENDOR_DIR / P``.
VENDOR_DIR = VIEWER_DIR / "vendor"
#: The module every page load needs first: without it the install is broken.
VENDOR_ENTRY = "three/build/three.module.js"

_TYPES = {".html": "text/html; charset=utf-8", ".js": "text/javascript; charset=utf-8",
          ".css": "text/css; charset=utf-8", ".json": "application/json", ".vrm": "model/gltf-binary"}


class WsServerError(UserError):
    """Cannot serve as asked (bad bind, port in use); ``str()`` is one line for the user (a
    UserError: the command line prints it and exits non-zero)."""


def is_loopback(host: str) -> bool:
    """True when every address ``host`` resolves to is a loopback address."""
    if host in ("localhost",):
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        pass
    try:
        infos = socket.getaddrinfo(host, None)
    except socket.gaierror:
        return False
    return bool(infos) and all(ipaddress.ip_address(i[4][0]).is_loopback for i in infos)


#: Frames a keeping-up client may have queued: when the server thread itself was held up (a busy
#: machine), frames are sent late rather than lost; a client that is slow never gets more than one.
_BURST = 8


@dataclass(eq=False)  # identity-hashed: clients live in a set
class _Client:
    """One connection's outbox.

    While a send to this client is in progress (its socket is full: the client is slow), a new
    frame replaces everything queued — latest frame wins. While the client's task is idle it is
    keeping up, so frames queue (at most ``_BURST``, oldest dropped) until the task runs.
    """

    queue: deque = field(default_factory=deque)
    ready: asyncio.Event = field(default_factory=asyncio.Event)
    sending: bool = False
    sent: int = 0
    dropped: int = 0
    pump: asyncio.Task | None = None
    ws: ServerConnection | None = None

    def offer(self, text: str) -> None:
        if self.sending:
            self.dropped += len(self.queue)
            self.queue.clear()
        elif len(self.queue) >= _BURST:
            self.queue.popleft()
            self.dropped += 1
        self.queue.append(text)
        self.ready.set()


def _peer(ws: ServerConnection) -> str:
    try:
        host, port = ws.remote_address[:2]
        return f"{host}:{port}"
    except Exception:  # already gone
        return "?"


class WsServer:
    """WebSocket pose stream + viewer on ``host:port`` (default 127.0.0.1:8765).

    avatar_path: the .vrm served at ``/avatar.vrm`` (None → 404; the viewer says "no avatar").
    hello: the hello object (``protocols.ws_messages.hello_message(...)``, or a pose file header
        dict: ``"type": "hello"`` is added when missing), sent first on every connection.
    status: a callable returning a JSON-ready dict for ``/status`` (None → only the server's own).
    allow_remote / token: a bind address that is not loopback needs ``allow_remote=True`` and a
        token; clients then pass ``?token=…`` on ``/``, ``/ws``, ``/avatar.vrm`` and ``/status``.
        A token also protects a loopback bind. Otherwise ``WsServerError`` at construction.

    ``start()`` returns once listening (port 0 picks a free port; ``.port`` and ``.url`` then tell
    it), raising WsServerError when the port cannot be bound. ``publish(pose)`` is thread-safe and
    non-blocking; ``stop()`` closes every connection and joins the thread. ``.url`` is the viewer
    page (with the token), ``.ws_url`` the stream.
    """

    #: Seconds a client may take no data at all (its socket full) before it is disconnected.
    stall_timeout: float = 20.0

    def __init__(self, host: str, port: int, avatar_path: str | Path | None, hello: dict,
                 status: Callable[[], dict] | None = None, allow_remote: bool = False,
                 token: str | None = None):
        if not is_loopback(host):
            if not allow_remote:
                raise WsServerError(f"refusing to serve on {host}:{port}, which other machines can reach: "
                                    "bind 127.0.0.1, or allow remote clients explicitly and set a token")
            if not token:
                raise WsServerError(f"refusing to serve on {host}:{port} without a token: "
                                    "remote clients must pass ?token=…")
        self.host, self.port = host, int(port)
        self.token = token or None
        self.avatar_path = Path(avatar_path) if avatar_path is not None else None
        self._hello_obj = {"type": "hello", **{k: v for k, v in hello.items() if k != "type"}}
        self._status = status
        self._files = self._file_table()
        self._avatar_bytes: bytes | None = None
        self._clients: set[_Client] = set()
        self._latest: str | None = None
        self.published = 0
        self._loop: asyncio.AbstractEventLoop | None = None
        self._server: Server | None = None
        self._thread: threading.Thread | None = None
        self._stopped: asyncio.Event | None = None

    # -- files ------------------------------------------------------------------------------
    @staticmethod
    def _file_table() -> dict[str, Path]:
        table: dict[str, Path] = {}
        if VIEWER_DIR.is_dir():
            for p in VIEWER_DIR.iterdir():
                if p.is_file() and p.suffix in _TYPES:
                    table[f"/viewer/{p.name}"] = p
        if (VIEWER_DIR / "index.html").is_file():
            table["/"] = table["/index.html"] = VIEWER_DIR / "index.html"
        # The table is built once, from what is there: requests are looked up in it, never joined
        # onto the folder.
        if VENDOR_DIR.is_dir():
            for p in sorted(VENDOR_DIR.rglob("*.js")):
                if p.is_file():
                    table["/vendor/" + p.relative_to(VENDOR_DIR).as_posix()] = p
        if "/vendor/" + VENDOR_ENTRY not in table:
            log.warning("viewer: %s lacks %s (a broken install or checkout); the page will not load",
                        VENDOR_DIR, VENDOR_ENTRY)
        return table

    # -- lifecycle --------------------------------------------------------------------------
    @property
    def url(self) -> str:
        """The viewer page, ``http://HOST:PORT/`` (+ ``?token=…``)."""
        return f"http://{self._url_host}:{self.port}/" + (f"?token={self.token}" if self.token else "")

    @property
    def ws_url(self) -> str:
        """The stream, ``ws://HOST:PORT/ws`` (+ ``?token=…``)."""
        return f"ws://{self._url_host}:{self.port}/ws" + (f"?token={self.token}" if self.token else "")

    @property
    def _url_host(self) -> str:
        h = "127.0.0.1" if self.host in ("", "0.0.0.0") else "::1" if self.host == "::" else self.host
        return f"[{h}]" if ":" in h else h

    def start(self) -> "WsServer":
        """Bind and serve in a daemon thread; returns when listening. WsServerError if it cannot."""
        if self._thread is not None:
            return self
        ready = threading.Event()
        failure: list[BaseException] = []

        def main() -> None:
            loop = asyncio.new_event_loop()
            asyncio.set_event_loop(loop)
            self._loop = loop
            try:
                loop.run_until_complete(self._serve(ready, failure))
            finally:
                loop.close()
                ready.set()

        self._thread = threading.Thread(target=main, name="posebridge-ws", daemon=True)
        self._thread.start()
        ready.wait()
        if failure:
            self._thread.join()
            self._thread = None
            exc = failure[0]
            raise WsServerError(f"cannot serve WebSocket on {self.host}:{self.port}: "
                                f"{getattr(exc, 'strerror', None) or exc}") from None
        return self

    async def _serve(self, ready: threading.Event, failure: list[BaseException]) -> None:
        self._stopped = asyncio.Event()
        try:
            # No permessage-deflate: each client would compress each frame again (CPU per client).
            # close_timeout 1 s: a stalled client must not hold up stop() for the default 10 s.
            self._server = await serve(self._handler, self.host, self.port, process_request=self._route,
                                       compression=None, max_size=64 * 1024, server_header="posebridge",
                                       close_timeout=1.0)
        except OSError as exc:
            failure.append(exc)
            ready.set()
            return
        self.port = self._server.sockets[0].getsockname()[1]
        ready.set()
        await self._stopped.wait()
        # A client whose socket is full would never take the close frame (websockets waits for
        # the buffer to drain, without a timeout): drop those connections outright.
        for c in _snapshot(self._clients):
            if c.sending and c.ws is not None:
                c.ws.transport.abort()
        self._server.close(close_connections=True)
        await self._server.wait_closed()

    def stop(self) -> None:
        """Close all connections and the port; idempotent."""
        loop, thread = self._loop, self._thread
        if thread is None or loop is None:
            return
        if self._stopped is not None and not loop.is_closed():
            try:
                loop.call_soon_threadsafe(self._stopped.set)
            except RuntimeError:  # the loop already ended
                pass
        thread.join(timeout=15)
        self._thread = None

    def __enter__(self):
        return self.start()

    def __exit__(self, *exc):
        self.stop()

    # -- publishing -------------------------------------------------------------------------
    def publish(self, pose: Pose) -> None:
        """Offer a frame to every client (thread-safe, never blocks; encodes once)."""
        text = ws_messages.encode_pose(pose)
        self._latest = text
        self.published += 1
        loop = self._loop
        if self._clients and loop is not None:
            try:
                loop.call_soon_threadsafe(self._fan_out, text)
            except RuntimeError:  # stopping
                pass

    def _hello_text(self) -> str:
        """The hello, with the current telemetry (``"status"``) when a status callable is given."""
        hello = self._hello_obj
        if self._status is not None:
            try:
                hello = {**hello, "status": self._status()}
            except Exception as exc:  # a broken status source must not refuse connections
                hello = {**hello, "status": {"error": str(exc)}}
        return ws_messages.encode(hello)

    def _fan_out(self, text: str) -> None:
        for c in self._clients:
            c.offer(text)

    async def _handler(self, ws: ServerConnection) -> None:
        client = _Client(ws=ws)
        try:
            await ws.send(self._hello_text())
            if self._latest is not None:  # a late joiner starts from the current frame
                client.offer(self._latest)
            self._clients.add(client)
            client.pump = asyncio.create_task(self._pump(ws, client))
            try:
                async for _ in ws:  # messages from viewers are not used; this waits for the close
                    pass
            finally:
                client.pump.cancel()
        except ConnectionClosed:
            pass
        finally:
            self._clients.discard(client)

    async def _pump(self, ws: ServerConnection, client: _Client) -> None:
        try:
            while True:
                await client.ready.wait()
                client.ready.clear()
                while client.queue:
                    text = client.queue.popleft()
                    client.sending = True
                    # Waits while this client's socket is full; the other clients go on.
                    async with asyncio.timeout(self.stall_timeout):
                        await ws.send(text)
                    client.sending = False
                    client.sent += 1
        except ConnectionClosed:
            pass
        except TimeoutError:
            # Its buffers have been full that long: a viewer that froze or a client that never
            # reads. (websockets' keep-alive pings would wait behind the same full buffer.)
            log.info("WebSocket client %s took nothing for %g s; disconnecting it",
                     _peer(ws), self.stall_timeout)
            ws.transport.abort()

    # -- HTTP -------------------------------------------------------------------------------
    def _authorized(self, query: str) -> bool:
        if self.token is None:
            return True
        given = parse_qs(query).get("token", [""])[0]
        return hmac.compare_digest(given.encode(), self.token.encode())

    async def _route(self, ws: ServerConnection, request: Request) -> Response | None:
        parts = urlsplit(request.path)
        path = parts.path
        protected = path in ("/", "/index.html", "/ws", "/avatar.vrm", "/status")
        if protected and not self._authorized(parts.query):
            return ws.respond(HTTPStatus.FORBIDDEN, "posebridge: a valid ?token=… is required\n")
        if path == "/ws":
            return None  # the WebSocket handshake
        if path == "/status":
            return _response(HTTPStatus.OK, json.dumps(self.status()).encode(), _TYPES[".json"])
        if path == "/avatar.vrm":
            if self.avatar_path is None:
                return ws.respond(HTTPStatus.NOT_FOUND, "posebridge: no avatar is configured (--avatar FILE.vrm)\n")
            body = await self._avatar()
            if body is None:
                return ws.respond(HTTPStatus.NOT_FOUND, f"posebridge: cannot read {self.avatar_path.name}\n")
            return _response(HTTPStatus.OK, body, _TYPES[".vrm"])
        file = self._files.get(path)
        if file is None:
            return ws.respond(HTTPStatus.NOT_FOUND, "posebridge: not found\n")
        try:
            body = await asyncio.to_thread(file.read_bytes)
        except OSError:
            return ws.respond(HTTPStatus.NOT_FOUND, "posebridge: not found\n")
        return _response(HTTPStatus.OK, body, _TYPES[file.suffix])

    async def _avatar(self) -> bytes | None:
        if self._avatar_bytes is None and self.avatar_path is not None:
            try:
                self._avatar_bytes = await asyncio.to_thread(self.avatar_path.read_bytes)
            except OSError as exc:
                log.warning("viewer: cannot read the avatar %s: %s", self.avatar_path, exc.strerror)
        return self._avatar_bytes

    def status(self) -> dict:
        """The ``/status`` object: the callable's dict + ``ws`` and ``viewer`` sections."""
        out: dict = {}
        if self._status is not None:
            try:
                out.update(self._status())
            except Exception as exc:  # a broken status source must not break the page
                log.warning("status callable failed: %s", exc)
                out["status_error"] = str(exc)
        clients = _snapshot(self._clients)
        out["ws"] = {"clients": len(clients), "published": self.published,
                     "sent": sum(c.sent for c in clients), "dropped": sum(c.dropped for c in clients),
                     "per_client": [{"sent": c.sent, "dropped": c.dropped} for c in clients]}
        out["viewer"] = {"avatar": self.avatar_path is not None and self.avatar_path.is_file()}
        return out


def _snapshot(clients: set[_Client]) -> list[_Client]:
    # status() may run on another thread while the loop adds or removes a client.
    for _ in range(10):
        try:
            return list(clients)
        except RuntimeError:
            continue
    return []


def _response(status: HTTPStatus, body: bytes, content_type: str) -> Response:
    headers = Headers()
    headers["Content-Type"] = content_type
    headers["Content-Length"] = str(len(body))
    headers["Cache-Control"] = "no-cache"
    headers["X-Content-Type-Options"] = "nosniff"
    headers["Connection"] = "close"
    return Response(status.value, status.phrase, headers, body)

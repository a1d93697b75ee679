"""The WebSocket stream and the built-in viewer, on one port, in a thread of their own: the I/O.

Routes (GET, but for POST /calibrate):

- ``/ws``          the pose stream: ``hello`` then ``pose`` messages (protocols.ws_messages)
- ``/``, ``/viewer/NAME``, ``/vendor/…`` the viewer's files (bridge/viewer_files.py's fixed table)
- ``/avatar.vrm``  the avatar file, or 404 when there is none
- ``/status``      JSON: the ``status`` callable's object + ``"ws"`` (clients, frames, drops) and
                   ``"viewer"`` (whether an avatar is served)
- ``POST /calibrate[?what=face]`` JSON: the ``calibrate`` callable's answer (called with ``what``
                   when the query gives one: ``face`` recalibrates the neutral face; none: the camera's
                   tilt; ``posebridge calibrate``), 503 when the server has none

The decisions are pure and live elsewhere: which requests are answered and with what (host names,
origins, the token, the route) is bridge/ws_policy.py's; which frames each stream client gets
(latest frame wins) is bridge/ws_stream.py's. The WebSocket protocol itself is websockets' sans-I/O
``ServerProtocol``. This module owns the sockets, the event loop and its thread: at most
``max_connections`` connections and ``max_file_responses`` file downloads at once, a request head
must arrive within ``head_timeout`` and a client that takes nothing for ``stall_timeout`` is
dropped; files are streamed a chunk at a time (bridge/ws_http.py).

``publish`` encodes a frame once and hands it to every client's outbox; a task per client sends
when that client's socket is ready, so a slow or stalled client never slows the caller or the
other clients.
"""
from __future__ import annotations

import asyncio
import functools
import ipaddress
import logging
import socket
import threading
from http import HTTPStatus
from pathlib import Path
from typing import Callable

from websockets.frames import CloseCode
from websockets.http11 import Request
from websockets.protocol import State
from websockets.server import ServerProtocol

from posebridge.core.pose import Pose
from posebridge.protocols import ws_messages
from posebridge.protocols.errors import UserError
from posebridge.ratelog import RateLog
from posebridge.viewer_files import CONTENT_TYPES, file_table
from posebridge.ws_http import Connection
from posebridge.ws_policy import Policy
from posebridge.ws_stream import Stream, finite, hello_text

log = logging.getLogger("posebridge.ws")


class WsServerError(UserError):
    """The server cannot serve as asked (a bind other machines reach without a token, a port in
    use); ``str()`` is one line for the user."""


def is_loopback(host: str) -> bool:
    """True when every address ``host`` resolves to is a loopback address."""
    if host in ("localhost",):
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:   # a name, not an address: resolve it
        pass
    try:
        infos = socket.getaddrinfo(host, None)
    except (socket.gaierror, UnicodeError):
        return False
    return bool(infos) and all(ipaddress.ip_address(i[4][0]).is_loopback for i in infos)


#: Bytes a connection's write buffer may hold before a send waits for the client to take them.
_HIGH_WATER = 64 * 1024
#: The kernel's send buffer per connection (it doubles this): bounded, loopback still fast.
_SNDBUF = 128 * 1024
#: A request head larger than this is refused (websockets' parser also bounds lines and headers).
_MAX_HEAD = 16 * 1024
#: Incoming WebSocket messages larger than this close the connection (viewers send nothing).
_MAX_MESSAGE = 64 * 1024


class WsServer:
    """WebSocket pose stream + viewer on ``host:port`` (default 127.0.0.1:8765).

    avatar_path: the .vrm served at ``/avatar.vrm`` (None → 404; the viewer says "no avatar").
    hello: the hello object (``protocols.ws_messages.hello_message(...)``, or a pose file header
        dict: ``"type": "hello"`` is added when missing), sent first on every connection.
    status: a callable returning a JSON-ready dict for ``/status`` (None → only the server's own).
    allow_remote / token: a bind address that is not loopback needs ``allow_remote=True`` and a
        token; every route then needs ``?token=…`` (or the cookie the page sets when opened with it).
        A token also protects a loopback bind. Otherwise ``WsServerError`` at construction.
    allow_origins: web page origins (``https://host:port``) besides the viewer's own that may open
        the stream (a user's own page); every other ``Origin`` is refused.
    calibrate: a callable for ``POST /calibrate`` returning a JSON-ready dict (it may block for a
        moment: it runs off the event loop); settable later as ``.calibrate``. None → 503.

    ``start()`` returns once listening (port 0 picks a free port; ``.port`` and ``.url`` then tell
    it), raising WsServerError when the port cannot be bound. ``publish(pose)`` is thread-safe and
    non-blocking; ``stop()`` closes every connection and joins the thread. ``.url`` is the viewer
    page (with the token), ``.ws_url`` the stream.
    """

    #: Seconds a client may take no data at all (its socket full) before it is disconnected.
    stall_timeout: float = 20.0
    #: Seconds a connection has to send its request head.
    head_timeout: float = 10.0
    #: Connections at once (WebSocket and HTTP); more are closed at once, unanswered.
    max_connections: int = 512
    #: File responses in progress at once; more are answered 503 (the stream is not held up).
    max_file_responses: int = 64

    def __init__(self, host: str, port: int, avatar_path: str | Path | None, hello: dict,
                 status: Callable[[], dict] | None = None, allow_remote: bool = False,
                 token: str | None = None, allow_origins: tuple[str, ...] | list[str] = (),
                 calibrate: Callable[[], dict] | None = None):
        remote = not is_loopback(host)
        if remote:
            if not allow_remote:
                raise WsServerError(f"refusing to serve on {host}:{port}, which other machines can reach: "
                                    "bind 127.0.0.1, or allow remote clients explicitly and set a token")
            if not token:
                raise WsServerError(f"refusing to serve on {host}:{port} without a token: "
                                    "remote clients must pass ?token=…")
        self.host, self.port = host, int(port)
        self.token = token or None
        self.allow_origins = tuple(allow_origins)
        self.avatar_path = Path(avatar_path) if avatar_path is not None else None
        self._hello = dict(hello)
        self._status = status
        self.calibrate = calibrate
        self._files = file_table()
        try:
            self._policy = Policy(host, self.port, self.token, self.allow_origins, frozenset(self._files),
                                  remote=remote, avatar=self.avatar_path is not None)
        except ValueError as exc:
            raise WsServerError(str(exc)) from None
        self._conns: set[Connection] = set()
        self._stream = Stream()
        self.refused = 0
        self._file_responses = 0
        self._rate = RateLog(log, period=10.0)
        self._loop: asyncio.AbstractEventLoop | None = None
        self._server: asyncio.Server | None = None
        self._thread: threading.Thread | None = None
        self._stopped: asyncio.Event | None = None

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
    def status_url(self) -> str:
        """``http://HOST:PORT/status`` (+ ``?token=…``)."""
        return f"http://{self._url_host}:{self.port}/status" + (f"?token={self.token}" if self.token else "")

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
            self._server = await asyncio.start_server(self._connection, self.host, self.port,
                                                      limit=_MAX_HEAD, backlog=128)
        except (OSError, UnicodeError) as exc:
            failure.append(exc)
            ready.set()
            return
        self.port = self._server.sockets[0].getsockname()[1]
        self._policy.port = self.port
        ready.set()
        await self._stopped.wait()
        self._server.close()
        for c in list(self._conns):
            if c.protocol is not None and c.protocol.state is State.OPEN and self._stream.idle(c) \
                    and not c.closing:
                c.protocol.send_close(CloseCode.GOING_AWAY)   # a polite close to a client that reads
                c.flush()
                c.writer.transport.close()
            else:
                # A client whose socket is full would never take the close frame: drop it outright.
                c.abort()
        tasks = [t for t in asyncio.all_tasks() if t is not asyncio.current_task()]
        if tasks:
            await asyncio.wait(tasks, timeout=1.0)
            for t in tasks:
                t.cancel()
            for c in list(self._conns):
                c.abort()
            await asyncio.wait(tasks, timeout=0.5)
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
    @property
    def published(self) -> int:
        """Frames published so far."""
        return self._stream.published

    def publish(self, pose: Pose) -> None:
        """Offer a frame to every client (thread-safe, never blocks; encodes once)."""
        text = ws_messages.encode_pose(pose)
        self._stream.remember(text)
        loop = self._loop
        if self._stream.clients and loop is not None:
            try:
                loop.call_soon_threadsafe(self._offer, text)
            except RuntimeError:  # the loop closed: stopping, no one to offer it to
                pass

    def _offer(self, text: str) -> None:
        for conn in self._stream.offer(text):
            conn.ready.set()

    def _note(self, level: int, msg: str, *args) -> None:
        """Log, at most once per period for each distinct line (the next says how many were held)."""
        key = (msg % args if args else msg) if level >= logging.WARNING else msg   # routine: one per kind
        self._rate.log(level, key, msg, *args)

    # -- connections ------------------------------------------------------------------------
    async def _connection(self, reader: asyncio.StreamReader, writer: asyncio.StreamWriter) -> None:
        conn = Connection(reader, writer, self.stall_timeout)
        writer.transport.set_write_buffer_limits(high=_HIGH_WATER)
        sock = writer.get_extra_info("socket")
        if sock is not None:
            # The kernel would otherwise grow a stalled client's send buffer to tcp_wmem's maximum
            # (4 MB by default): memory the machine holds per connection, outside this process.
            try:
                sock.setsockopt(socket.SOL_SOCKET, socket.SO_SNDBUF, _SNDBUF)
            except OSError:   # a platform without the option: the kernel's default buffer then
                pass
        if len(self._conns) >= self.max_connections or (self._stopped is not None and self._stopped.is_set()):
            self.refused += 1
            self._note(logging.WARNING, "viewer: more than %d connections at once; refusing new ones",
                       self.max_connections)
            conn.abort()
            return
        self._conns.add(conn)
        try:
            await self._converse(conn)
        except (ConnectionError, TimeoutError, asyncio.IncompleteReadError, asyncio.LimitOverrunError):
            conn.abort()
        except asyncio.CancelledError:
            conn.abort()
        except Exception as exc:   # one connection's failure must not end the server; one line, no trace
            self._note(logging.WARNING, "viewer: dropped a connection after an error: %s: %s",
                       type(exc).__name__, exc)
            conn.abort()
        finally:
            self._conns.discard(conn)
            self._stream.leave(conn)
            if not conn.closing:
                writer.transport.close()

    async def _read_request(self, conn: Connection) -> Request | None:
        """The request head, or None when the client left or was already answered (a malformed or
        oversized head)."""
        protocol = conn.protocol = ServerProtocol(max_size=_MAX_MESSAGE)
        got = 0
        async with asyncio.timeout(self.head_timeout):
            while True:
                data = await conn.reader.read(4096)
                if not data:
                    return None
                got += len(data)
                protocol.receive_data(data)
                for event in protocol.events_received():
                    if isinstance(event, Request):
                        return event
                if protocol.handshake_exc is not None:
                    # websockets' parser answered a malformed head itself (a 400 or 414)
                    conn.flush()
                    return None
                if got > _MAX_HEAD:
                    await conn.send_simple(HTTPStatus.REQUEST_HEADER_FIELDS_TOO_LARGE,
                                           "posebridge: request head too large\n")
                    return None

    async def _converse(self, conn: Connection) -> None:
        request = await self._read_request(conn)
        if request is None:
            return
        headers: dict[str, str] = {}
        for k, v in request.headers.raw_items():
            headers.setdefault(k.lower(), v)
        calibrate = self.calibrate
        decision = self._policy.decide(request.method, request.path, headers,
                                       can_calibrate=calibrate is not None)
        if decision.route == "ws":
            await self._websocket(conn, request)
        elif decision.route == "refuse":
            await conn.send_simple(decision.status, decision.text)
        elif decision.route == "status":
            await conn.send_json(finite(self.status()))
        elif decision.route == "calibrate":
            assert calibrate is not None
            await self._calibrate(conn, calibrate, decision.what)
        elif decision.route == "avatar":
            assert self.avatar_path is not None
            await self._send_file(conn, self.avatar_path, None, avatar=True)
        else:
            await self._send_file(conn, self._files[decision.path], decision.set_cookie)

    async def _calibrate(self, conn: Connection, fn: Callable, what: str | None) -> None:
        try:
            call = fn if what is None else functools.partial(fn, what)
            answer = await asyncio.to_thread(call)   # waits for the solve thread: off the event loop
        except Exception as exc:   # any failure of the caller's callable: a 503 that says it
            self._note(logging.WARNING, "calibrate failed: %s", exc)
            await conn.send_simple(HTTPStatus.SERVICE_UNAVAILABLE, f"posebridge: calibrate failed: {exc}\n")
            return
        await conn.send_json(finite(answer))

    async def _send_file(self, conn: Connection, path: Path, cookie: str | None, avatar: bool = False) -> None:
        """Stream one file, unless ``max_file_responses`` are already under way (503)."""
        if self._file_responses >= self.max_file_responses:
            self._note(logging.WARNING, "viewer: more than %d file downloads at once; answering 503",
                       self.max_file_responses)
            await conn.send_simple(HTTPStatus.SERVICE_UNAVAILABLE, "posebridge: busy, try again\n")
            return
        self._file_responses += 1
        try:
            await conn.send_file(path, CONTENT_TYPES[".vrm" if avatar else path.suffix], cookie)
        except OSError as exc:   # raised before anything was sent: the file cannot be opened
            if avatar:
                self._note(logging.WARNING, "viewer: cannot read the avatar %s: %s", path.name,
                           exc.strerror or exc)
                await conn.send_simple(HTTPStatus.NOT_FOUND, f"posebridge: cannot read {path.name}\n")
            else:
                await conn.send_simple(HTTPStatus.NOT_FOUND, "posebridge: not found\n")
        finally:
            self._file_responses -= 1

    # -- WebSocket --------------------------------------------------------------------------
    async def _websocket(self, conn: Connection, request: Request) -> None:
        protocol = conn.protocol
        assert protocol is not None
        response = protocol.accept(request)
        protocol.send_response(response)
        conn.flush()
        if response.status_code != 101:   # not a WebSocket handshake (websockets says why, a 4xx)
            await conn.drain()
            return
        protocol.send_text(hello_text(self._hello, self._status).encode())
        conn.flush()
        if self._stream.join(conn):   # a late joiner starts from the current frame
            conn.ready.set()
        pump = asyncio.create_task(self._pump(conn))
        try:
            while protocol.state is not State.CLOSED and not conn.closing:
                data = await conn.reader.read(65536)
                if not data:
                    protocol.receive_eof()
                    conn.flush()
                    break
                protocol.receive_data(data)
                protocol.events_received()   # messages from viewers are not used; pings are answered
                conn.flush()
        finally:
            self._stream.leave(conn)
            pump.cancel()
            conn.ready.set()

    async def _pump(self, conn: Connection) -> None:
        """Write this client's frames as its socket takes them (ws_stream decides which)."""
        protocol = conn.protocol
        assert protocol is not None
        try:
            while protocol.state is State.OPEN and not conn.closing:
                await conn.ready.wait()
                conn.ready.clear()
                while protocol.state is State.OPEN and not conn.closing:
                    text = self._stream.next_frame(conn)
                    if text is None:
                        break
                    protocol.send_text(text.encode())
                    conn.flush()
                    # Waits while this client's socket is full; the other clients go on.
                    await conn.drain()
                    self._stream.frame_sent(conn)
        except ConnectionError:
            conn.abort()
        except TimeoutError:
            # Its buffers have been full that long: a viewer that froze or a client that never reads.
            self._note(logging.INFO, "WebSocket client %s took nothing for %g s; disconnecting it",
                       conn.peer(), self.stall_timeout)
            conn.abort()

    def status(self) -> dict:
        """The ``/status`` object: the callable's dict + ``ws`` and ``viewer`` sections."""
        out: dict = {}
        if self._status is not None:
            try:
                out.update(self._status())
            except Exception as exc:  # a broken status source must not break the page
                self._note(logging.WARNING, "status callable failed: %s", exc)
                out["status_error"] = str(exc)
        out["ws"] = {**self._stream.stats(), "connections": len(self._conns), "refused": self.refused}
        out["viewer"] = {"avatar": self.avatar_path is not None and self.avatar_path.is_file()}
        return out

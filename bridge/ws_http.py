"""One TCP connection of the WebSocket server (bridge/ws_server.py): its asyncio streams, the
WebSocket protocol state once upgraded, and its plain HTTP/1.1 answers.

Every write waits for the client to take the buffer down to the low-water mark (``drain``); a
client that takes nothing for ``stall_timeout`` seconds raises TimeoutError. A file is streamed one
chunk at a time, the next read only once the client took the last: at most the write buffer's
high-water mark + one chunk is queued per connection, never a whole copy.
"""
from __future__ import annotations

import asyncio
import json
import os
import stat as st
from dataclasses import dataclass, field
from http import HTTPStatus
from pathlib import Path

from websockets.server import ServerProtocol

#: File responses are read and written this much at a time.
CHUNK = 64 * 1024


@dataclass(eq=False)  # identity-hashed: connections live in a set
class Connection:
    """One TCP connection. ``ready`` wakes its stream task (a frame was queued, or it is closing)."""

    reader: asyncio.StreamReader
    writer: asyncio.StreamWriter
    stall_timeout: float
    protocol: ServerProtocol | None = None
    ready: asyncio.Event = field(default_factory=asyncio.Event)

    def peer(self) -> str:
        """``host:port`` of the client, ``?`` once the connection is gone (no peer name then)."""
        try:
            host, port = self.writer.get_extra_info("peername")[:2]
            return f"{host}:{port}"
        except (TypeError, ValueError):
            return "?"

    @property
    def closing(self) -> bool:
        return self.writer.transport.is_closing()

    def flush(self) -> None:
        """Write what the protocol has to send (frames, pongs, a close); an empty chunk is its
        end-of-stream. Nothing is written to a transport that is gone (asyncio would log each)."""
        assert self.protocol is not None
        for data in self.protocol.data_to_send():
            if self.closing:
                return
            if data:
                self.writer.write(data)
            else:
                self.writer.transport.close()

    def abort(self) -> None:
        self.writer.transport.abort()

    async def drain(self) -> None:
        """Wait until the client has taken the buffer down to the low-water mark (TimeoutError if it
        takes nothing for ``stall_timeout``)."""
        async with asyncio.timeout(self.stall_timeout):
            await self.writer.drain()

    def send_head(self, status: HTTPStatus, content_type: str, length: int, cookie: str | None = None) -> None:
        lines = [f"HTTP/1.1 {status.value} {status.phrase}", "Server: posebridge",
                 f"Content-Type: {content_type}", f"Content-Length: {length}", "Cache-Control: no-cache",
                 "X-Content-Type-Options: nosniff", "Connection: close"]
        if cookie:
            lines.append(f"Set-Cookie: {cookie}")
        if not self.closing:
            self.writer.write(("\r\n".join(lines) + "\r\n\r\n").encode("latin-1"))

    async def send_simple(self, status: HTTPStatus, text: str) -> None:
        """A plain-text answer (a refusal: ``text`` is its one line)."""
        body = text.encode()
        self.send_head(status, "text/plain; charset=utf-8", len(body))
        if not self.closing:
            self.writer.write(body)
            await self.drain()

    async def send_json(self, obj) -> None:
        """``200 OK`` with ``obj`` as JSON (it must hold no NaN: see ws_stream.finite)."""
        body = json.dumps(obj).encode()
        self.send_head(HTTPStatus.OK, "application/json", len(body))
        self.writer.write(body)
        await self.drain()

    async def send_file(self, path: Path, content_type: str, cookie: str | None) -> None:
        """Stream ``path`` (``200 OK``). OSError, with nothing sent, when it cannot be opened; a
        path that is no regular file (a folder, a FIFO) is answered 404."""
        fh = await asyncio.to_thread(open, path, "rb")
        try:
            info = os.fstat(fh.fileno())
            if not st.S_ISREG(info.st_mode):
                await self.send_simple(HTTPStatus.NOT_FOUND, f"posebridge: cannot read {path.name}\n")
                return
            left = info.st_size
            self.send_head(HTTPStatus.OK, content_type, left, cookie)
            while left > 0 and not self.closing:
                chunk = await asyncio.to_thread(fh.read, min(CHUNK, left))
                if not chunk:     # the file shrank while being sent: the client sees a short body
                    self.abort()
                    return
                left -= len(chunk)
                self.writer.write(chunk)
                await self.drain()
        finally:
            fh.close()

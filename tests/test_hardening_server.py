"""Hostile local clients against a real WsServer (issue 18), all on loopback, every loop bounded.

The server runs in a subprocess of its own under an address-space limit (``prlimit --as``), so a
regression that buffers without bound fails that process, never the machine; its RSS is read from
``/proc/PID/status``. It publishes poses at 60 Hz while a reading client counts what it gets.
"""
from __future__ import annotations

import asyncio
import base64
import http.client
import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest
from websockets.asyncio.client import connect
from websockets.exceptions import InvalidMessage, InvalidStatus

from posebridge.ratelog import RateLog
from posebridge.ws_policy import Policy

ROOT = Path(__file__).resolve().parents[1]
THREE = "/vendor/three/build/three.core.js"
AS_LIMIT = 3 * 1024 ** 3   # bytes of address space for the server process (numpy's maps fit easily)
RSS_GROWTH_MB = 150        # what a bounded server may grow by under the attacks below

SERVER = r"""
import sys, time, threading
import numpy as np
from posebridge.core.pose import Pose
from posebridge.ws_server import WsServer
from posebridge.core.bones import NAMES
avatar = sys.argv[1] if sys.argv[1] != "-" else None
token = sys.argv[2] if sys.argv[2] != "-" else None
srv = WsServer("127.0.0.1", 0, avatar, {"format": "posebridge.pose", "version": 1}, token=token)
srv.stall_timeout = float(sys.argv[3])
srv.head_timeout = float(sys.argv[4])
srv.start()
bones = tuple(NAMES[:20])
rot = np.tile([0.0, 0.0, 0.0, 1.0], (len(bones), 1))
print("PORT", srv.port, flush=True)
stop = threading.Event()
def feed():
    k = 0
    t0 = time.monotonic()
    while not stop.is_set():
        srv.publish(Pose(k / 60, True, bones, rot, np.array([0.0, 0.9, 0.0])))
        k += 1
        time.sleep(max(0.0, t0 + k / 60 - time.monotonic()))
threading.Thread(target=feed, daemon=True).start()
try:
    sys.stdin.readline()
finally:
    stop.set()
    srv.stop()
print("STOPPED", flush=True)
"""


class Server:
    """The WsServer subprocess: ``.port``, ``.rss_mb()``, ``.close()``."""

    def __init__(self, avatar: Path | None = None, token: str | None = None, stall: float = 20.0,
                 head: float = 10.0):
        cmd = [sys.executable, "-c", SERVER, str(avatar) if avatar else "-", token or "-", str(stall), str(head)]
        if shutil.which("prlimit"):
            cmd = ["prlimit", f"--as={AS_LIMIT}", "--"] + cmd
        self.proc = subprocess.Popen(cmd, stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                     text=True, cwd=ROOT)
        line = self.proc.stdout.readline().split()
        assert line[:1] == ["PORT"], self.proc.stderr.read()
        self.port = int(line[1])
        self.token = token

    def mem_mb(self) -> float:
        """The server's RSS + the machine's TCP buffers (what the kernel holds for its sockets)."""
        return self.rss_mb() + _tcp_mb()

    def rss_mb(self) -> float:
        with open(f"/proc/{self.proc.pid}/status") as fh:
            for line in fh:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1]) / 1024
        raise AssertionError("no VmRSS")

    def close(self) -> str:
        try:
            self.proc.stdin.write("\n")
            self.proc.stdin.flush()
            out, err = self.proc.communicate(timeout=15)
        finally:
            self.proc.kill()
        assert "STOPPED" in out, err
        return err

    def url(self, path: str = "/ws") -> str:
        q = f"?token={self.token}" if self.token else ""
        return f"ws://127.0.0.1:{self.port}{path}{q}"


def _tcp_mb() -> float:
    """Memory in every TCP socket buffer of the machine (``/proc/net/sockstat``: pages)."""
    with open("/proc/net/sockstat") as fh:
        for line in fh:
            if line.startswith("TCP:"):
                f = line.split()
                return int(f[f.index("mem") + 1]) * os.sysconf("SC_PAGE_SIZE") / 2 ** 20
    return 0.0


def _raw(port: int, request: bytes, rcvbuf: int = 4096) -> socket.socket:
    """A client that sends ``request`` and then reads nothing (a tiny receive buffer)."""
    s = socket.socket()
    s.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, rcvbuf)
    s.settimeout(10)
    s.connect(("127.0.0.1", port))
    s.sendall(request)
    return s


def _get(port: int, path: str, headers: dict | None = None) -> tuple[int, bytes]:
    conn = http.client.HTTPConnection("127.0.0.1", port, timeout=10)
    try:
        conn.request("GET", path, headers=headers or {})
        r = conn.getresponse()
        return r.status, r.read()
    finally:
        conn.close()


async def _count_frames(url: str, seconds: float) -> int:
    n = 0
    async with connect(url, open_timeout=10) as ws:
        await asyncio.wait_for(ws.recv(), 10)    # the hello
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            try:
                await asyncio.wait_for(ws.recv(), max(0.01, end - time.monotonic()))
                n += 1
            except TimeoutError:
                break
    return n


def _attack(srv: Server, path: str, n: int, seconds: float = 3.0) -> tuple[float, int, float]:
    """``n`` clients request ``path`` and never read; returns (peak growth MB of the server's RSS
    plus the kernel's TCP buffers, frames a reading client got meanwhile in ``seconds``, the
    memory before MB)."""
    time.sleep(0.5)
    before = srv.mem_mb()
    q = f"?token={srv.token}" if srv.token else ""
    req = f"GET {path}{q} HTTP/1.1\r\nHost: 127.0.0.1:{srv.port}\r\n\r\n".encode()
    socks = []
    samples = [before]
    done = threading.Event()

    def sample() -> None:   # the peak, not the end: a server may free what it held after a while
        while not done.wait(0.02):
            samples.append(srv.mem_mb())
    sampler = threading.Thread(target=sample, daemon=True)
    sampler.start()
    try:
        for _ in range(n):
            socks.append(_raw(srv.port, req))
        frames = asyncio.run(_count_frames(srv.url(), seconds))
    finally:
        done.set()
        sampler.join()
        for s in socks:
            s.close()
    peak = max(samples)
    print(f"\n{n} non-reading clients on {path}: RSS + TCP buffers {before:.0f} → {peak:.0f} MB; "
          f"a reader got {frames} frames in {seconds:g} s")
    return peak - before, frames, before


@pytest.fixture
def big_avatar(tmp_path) -> Path:
    p = tmp_path / "big.vrm"
    with open(p, "wb") as fh:
        fh.write(b"glTF" + os.urandom(20 * 1024 * 1024))
    return p


def test_non_reading_clients_on_a_large_avatar_cost_little_memory(big_avatar):
    srv = Server(big_avatar)
    try:
        growth, frames, _ = _attack(srv, "/avatar.vrm", 60)
        # A reading client still gets the stream at its rate (60 Hz; loose for a busy machine).
        assert frames >= 0.6 * 60 * 3
        assert growth < RSS_GROWTH_MB
        # The avatar is still served whole to a client that reads.
        code, body = _get(srv.port, "/avatar.vrm")
        assert code == 200 and body == big_avatar.read_bytes()
    finally:
        srv.close()


def test_non_reading_clients_on_static_files_need_the_token_and_cost_little_memory():
    srv = Server(token="s3cret")
    try:
        # Every route needs the token: static files too.
        for path in (THREE, "/viewer/viewer.js", "/", "/status", "/avatar.vrm"):
            assert _get(srv.port, path)[0] == 403, path
        code, body = _get(srv.port, THREE + "?token=s3cret")
        assert code == 200 and len(body) > 100_000
        growth, frames, _ = _attack(srv, THREE, 300)
        assert growth < RSS_GROWTH_MB
        assert frames >= 0.6 * 60 * 3
    finally:
        srv.close()


def test_the_page_opened_with_the_token_sets_a_cookie_that_lets_its_files_in():
    srv = Server(token="s3cret")
    try:
        conn = http.client.HTTPConnection("127.0.0.1", srv.port, timeout=10)
        conn.request("GET", "/?token=s3cret")
        r = conn.getresponse()
        r.read()
        cookie = r.getheader("Set-Cookie")
        conn.close()
        assert r.status == 200 and cookie and "HttpOnly" in cookie and "SameSite=Strict" in cookie
        pair = cookie.split(";")[0]
        assert _get(srv.port, THREE, {"Cookie": pair})[0] == 200
        assert _get(srv.port, THREE, {"Cookie": pair.split("=")[0] + "=wrong"})[0] == 403
    finally:
        srv.close()


def test_foreign_origins_and_host_names_are_refused():
    srv = Server()
    try:
        async def main():
            for origin in ("https://evil.example", "null", f"http://127.0.0.1:{srv.port + 1}"):
                with pytest.raises(InvalidStatus) as exc:
                    async with connect(srv.url(), origin=origin):
                        pass
                assert exc.value.response.status_code == 403, origin
            # The viewer's own origin and a client that sends none get the stream.
            for origin in (f"http://127.0.0.1:{srv.port}", None):
                async with connect(srv.url(), origin=origin) as ws:
                    assert json.loads(await asyncio.wait_for(ws.recv(), 5))["type"] == "hello"
        asyncio.run(main())
        for host in ("attacker.example", f"attacker.example:{srv.port}", "127.0.0.1.evil.example"):
            code, body = _get(srv.port, "/status", {"Host": host})
            assert code == 403 and b"host" in body, host
        assert _get(srv.port, "/status", {"Host": f"localhost:{srv.port}"})[0] == 200
        assert _get(srv.port, "/status", {"Origin": "https://evil.example"})[0] == 403
    finally:
        srv.close()


def test_malformed_requests_are_a_400_without_a_traceback_and_the_log_stays_short():
    srv = Server()
    try:
        for _ in range(300):
            code, body = _get(srv.port, "//[x")
            assert code == 400
        # Clients that open the stream, ping and vanish.
        key = base64.b64encode(os.urandom(16)).decode()
        hs = (f"GET /ws HTTP/1.1\r\nHost: 127.0.0.1:{srv.port}\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
              f"Sec-WebSocket-Key: {key}\r\nSec-WebSocket-Version: 13\r\n\r\n").encode()
        ping = bytes([0x89, 0x80]) + os.urandom(4)    # a masked, empty ping
        for _ in range(200):
            s = _raw(srv.port, hs + ping * 5)
            s.setsockopt(socket.SOL_SOCKET, socket.SO_LINGER, b"\x01\x00\x00\x00\x00\x00\x00\x00")
            s.close()   # a reset, while the server has pongs and frames to send
        for junk in (b"\x16\x03\x01\x00\xa5garbage\r\n\r\n", b"GET / HTTP/1.1\r\n" + b"X: y\r\n" * 300 + b"\r\n",
                     b"GET /" + b"a" * 20000 + b" HTTP/1.1\r\n\r\n"):
            s = _raw(srv.port, junk)
            s.settimeout(5)
            try:
                reply = s.recv(200)
            except OSError:
                reply = b""
            s.close()
            assert reply == b"" or reply.startswith(b"HTTP/1.1 4"), reply
        assert asyncio.run(_count_frames(srv.url(), 1.0)) > 20   # still serving
    finally:
        err = srv.close()
    lines = err.splitlines()
    assert "Traceback" not in err and len(lines) <= 5, err[-3000:]


def test_slow_heads_and_too_many_connections_are_bounded():
    # A head timeout long enough that all 520 are still held when the extra one comes, on a busy machine.
    srv = Server(head=6.0)
    try:
        idle = [socket.create_connection(("127.0.0.1", srv.port)) for _ in range(520)]
        try:
            time.sleep(1.0)
            # Over the cap (512), a new connection is closed unanswered while the others hold it.
            with pytest.raises((OSError, InvalidMessage)):
                asyncio.run(_count_frames(srv.url(), 0.5))
            # A connection that sends no request head within head_timeout is dropped.
            for s in idle[:20]:
                s.settimeout(15)
                assert s.recv(100) == b""
            assert asyncio.run(_count_frames(srv.url(), 1.0)) > 20
        finally:
            for s in idle:
                s.close()
    finally:
        srv.close()


def test_sigint_under_attack_stops_within_a_second(big_avatar, tmp_path):
    """A real `posebridge run` with its viewer, attacked, stops on SIGINT with its recording."""
    out = tmp_path / "x.pose.jsonl"
    p = subprocess.Popen([sys.executable, "-m", "posebridge.cli", "run", "--source",
                          str(ROOT / "recordings" / "sample.landmarks.jsonl"), "--loop", "--no-vmc",
                          "--ws", "127.0.0.1:0", "--record", str(out)],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=tmp_path)
    try:
        port = None
        for _ in range(200):
            line = p.stdout.readline()
            if not line:
                break
            if "viewer" in line and "http://" in line:
                port = int(line.split("http://")[1].split("/")[0].rsplit(":", 1)[1])
                break
        assert port, p.stderr.read()
        req = f"GET {THREE} HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\n\r\n".encode()
        socks = [_raw(port, req) for _ in range(100)]
        socks += [socket.create_connection(("127.0.0.1", port)) for _ in range(50)]   # no head at all
        time.sleep(1.0)
        t0 = time.monotonic()
        p.send_signal(signal.SIGINT)
        _, err = p.communicate(timeout=10)
        took = time.monotonic() - t0
        for s in socks:
            s.close()
    finally:
        p.kill()
    print(f"\nSIGINT with 100 non-reading and 50 head-less clients: stopped in {took:.2f} s")
    assert p.returncode == 0, err
    assert took < 1.5, took
    assert out.stat().st_size > 1000 and "Traceback" not in err


# -- the policy on its own ------------------------------------------------------------------

def test_policy_host_origin_and_token_rules():
    pol = Policy("127.0.0.1", 8765, None, ("https://Me.Example:8443/",), frozenset({"/"}))
    h = {"host": "127.0.0.1:8765"}
    assert pol.decide("GET", "/ws", h).route == "ws"
    assert pol.decide("GET", "/ws", {"host": "[::1]:8765"}).route == "ws"
    assert pol.decide("GET", "/ws", {"host": "LOCALHOST"}).route == "ws"
    assert pol.decide("GET", "/ws", {}).status == 403                       # no Host at all
    assert pol.decide("GET", "/ws", {"host": "evil.example:8765"}).status == 403
    assert pol.decide("GET", "/ws", {"host": "127.0.0.1:x"}).status == 403
    assert pol.decide("GET", "/ws", {**h, "origin": "https://me.example:8443"}).route == "ws"
    assert pol.decide("GET", "/ws", {**h, "origin": "http://127.0.0.1:8765"}).route == "ws"
    assert pol.decide("GET", "/ws", {**h, "origin": "http://127.0.0.1:8766"}).status == 403
    assert pol.decide("GET", "/ws", {**h, "origin": "null"}).status == 403
    assert pol.decide("GET", "//[x", h).status == 400
    assert pol.decide("GET", "//etc/passwd", h).status == 404
    assert pol.decide("POST", "/", h).status == 405
    with pytest.raises(ValueError, match="allow-origin"):
        Policy("127.0.0.1", allow_origins=("evil.example",))
    # A wildcard bind (remote clients, a token required) answers any host name.
    wide = Policy("0.0.0.0", 8765, "t", (), frozenset({"/", "/viewer/viewer.js"}))
    assert wide.decide("GET", "/ws?token=t", {"host": "192.168.1.5:8765"}).route == "ws"
    assert wide.decide("GET", "/ws", {"host": "192.168.1.5:8765"}).status == 403
    page = wide.decide("GET", "/?token=t", {"host": "192.168.1.5:8765"})
    assert page.route == "file" and page.set_cookie.startswith("posebridge_token_8765=t;")
    assert wide.decide("GET", "/viewer/viewer.js", {"host": "x", "cookie": "posebridge_token_8765=t"}).route == "file"
    assert wide.decide("GET", "/viewer/viewer.js", {"host": "x", "cookie": "posebridge_token_8766=t"}).status == 403


def test_repeated_log_lines_are_one_line_with_a_count():
    import logging
    got = []

    class Keep(logging.Handler):
        def emit(self, record):
            got.append(record.getMessage())
    logger = logging.getLogger("posebridge.test_ratelog")
    logger.propagate = False
    logger.addHandler(Keep())
    now = [0.0]
    rate = RateLog(logger, period=10, clock=lambda: now[0], max_keys=4)
    assert rate.warn("a", "bad %s", "x") and not any(rate.warn("a", "bad %s", "x") for _ in range(5))
    assert rate.warn("b", "other")
    now[0] = 11.0
    assert rate.warn("a", "bad %s", "y")
    assert got == ["bad x", "other", "bad y (and 5 more like it)"]
    for k in range(100):      # distinct keys: remembered at most max_keys
        rate.warn(f"k{k}", "k")
    assert len(rate._last) <= 4


def test_allow_origin_from_the_flag_and_the_config_file(tmp_path):
    """`posebridge run --allow-origin URL` (and ``allow-origin`` in the TOML) lets that page in."""
    def free_port() -> int:
        with socket.socket() as s:
            s.bind(("127.0.0.1", 0))
            return s.getsockname()[1]

    (tmp_path / "c.toml").write_text('allow-origin = ["https://cfg.example"]\n')
    sample = ROOT / "recordings" / "sample.landmarks.jsonl"
    for extra, allowed in ((["--allow-origin", "https://me.example:8443"], "https://me.example:8443"),
                           (["--config", "c.toml"], "https://cfg.example")):
        port = free_port()
        p = subprocess.Popen([sys.executable, "-m", "posebridge.cli", "run", "--source", str(sample), "--loop",
                              "--no-vmc", "--ws", f"127.0.0.1:{port}", *extra], cwd=tmp_path,
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        try:
            for _ in range(50):
                if p.stdout.readline().strip().startswith("stop"):
                    break

            async def main():
                async with connect(f"ws://127.0.0.1:{port}/ws", origin=allowed) as ws:
                    assert json.loads(await asyncio.wait_for(ws.recv(), 5))["type"] == "hello"
                with pytest.raises(InvalidStatus) as exc:
                    async with connect(f"ws://127.0.0.1:{port}/ws", origin="https://other.example"):
                        pass
                assert exc.value.response.status_code == 403
            asyncio.run(main())
        finally:
            p.terminate()
            p.communicate(timeout=20)


def test_a_remote_bind_answers_any_host_name_but_only_with_the_token():
    pol = Policy("192.168.1.5", 8765, "t", (), frozenset({"/"}), remote=True)
    assert pol.decide("GET", "/ws?token=t", {"host": "mypc.local:8765"}).route == "ws"
    assert pol.decide("GET", "/ws", {"host": "mypc.local:8765"}).status == 403
    assert pol.decide("GET", "/ws?token=t", {"host": "mypc.local:8765", "origin": "https://evil.example"}).status == 403

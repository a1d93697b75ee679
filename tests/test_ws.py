"""WebSocket stream and HTTP side of bridge.ws_server, against a real server and real clients.

Clients are the ``websockets`` library's own client, raw TCP sockets and ``http.client``; expected
messages come from the pose file writer (protocols.pose_file.PoseJournal), i.e. what
``posebridge convert … -o x.pose.jsonl`` writes.
"""
from __future__ import annotations

import asyncio
import base64
import http.client
import json
import logging
import os
import socket
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from websockets.asyncio.client import connect
from websockets.exceptions import InvalidStatus

from posebridge.counting_receivers import Readers
from posebridge.ws_server import WsServer, WsServerError
from posebridge.core.skeleton import default_skeleton
from posebridge.core.solver import solve_batch
from posebridge.protocols.landmarks_file import read_landmark_file
from posebridge.protocols.pose_file import PoseHeader, PoseJournal, read_pose_file
from posebridge.protocols.ws_messages import hello_message

ROOT = Path(__file__).resolve().parents[1]
FIXTURES = ROOT / "tests" / "fixtures"
LANDMARKS = FIXTURES / "golden" / "mediapipe-oracle" / "pose_squats.video.landmarks.jsonl"
ROBOT = Path(__file__).with_name("fixtures") / "avatars" / "addon_debug_robot_vrm1.vrm"


def _hello(**extra) -> dict:
    return hello_message(PoseHeader(), **extra)


@pytest.fixture
def solved():
    _, frames = read_landmark_file(LANDMARKS)
    return solve_batch(frames, default_skeleton())


def _get(server: WsServer, path: str) -> tuple[int, bytes, str]:
    conn = http.client.HTTPConnection("127.0.0.1", server.port, timeout=10)
    try:
        conn.request("GET", path)  # http.client sends the path verbatim: no normalisation
        r = conn.getresponse()
        return r.status, r.read(), r.getheader("Content-Type") or ""
    finally:
        conn.close()


async def _recv_json(ws, timeout: float = 5.0) -> dict:
    return json.loads(await asyncio.wait_for(ws.recv(), timeout))


def _expected_lines(poses, header: PoseHeader, tmp_path: Path) -> list[dict]:
    path = tmp_path / "x.pose.jsonl"
    with PoseJournal(path, header) as j:
        for p in poses:
            j.write(p)
    return [json.loads(line) for line in path.read_text().splitlines()]


def _stream_and_compare(poses, header_obj: dict, lines: list[dict]) -> None:
    """Publish ``poses`` one at a time; the client must get hello + each line (plus "type")."""
    with WsServer("127.0.0.1", 0, None, hello_message(header_obj, telemetry={"fps": 30.0})) as srv:
        async def client():
            async with connect(srv.ws_url) as ws:
                hello = await _recv_json(ws)
                assert hello == {"type": "hello", **lines[0], "telemetry": {"fps": 30.0}}
                for pose, line in zip(poses, lines[1:]):
                    srv.publish(pose)
                    assert await _recv_json(ws) == {"type": "pose", **line}
        asyncio.run(client())


def test_hello_and_poses_equal_the_pose_file(solved, tmp_path):
    header = PoseHeader()
    lines = _expected_lines(solved, header, tmp_path)
    assert len(lines) == len(solved) + 1
    _stream_and_compare(solved, header.to_json(), lines)


def test_poses_equal_posebridge_convert_output(tmp_path):
    if not (ROOT / "bridge" / "convert.py").is_file():
        pytest.skip("posebridge convert is not implemented yet (bridge/convert.py)")
    out = tmp_path / "x.pose.jsonl"
    r = subprocess.run([sys.executable, "-m", "posebridge.cli", "convert", str(LANDMARKS), "-o", str(out)],
                       cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    header_line, *frame_lines = [json.loads(x) for x in out.read_text().splitlines()]
    _, poses = read_pose_file(out)
    _stream_and_compare(poses, header_line, [header_line, *frame_lines])


def _stalled_client(port: int) -> socket.socket:
    """A WebSocket client that completes the handshake and then never reads again."""
    s = socket.socket()
    s.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)
    s.connect(("127.0.0.1", port))
    key = base64.b64encode(os.urandom(16)).decode()
    s.sendall((f"GET /ws HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
               f"Sec-WebSocket-Key: {key}\r\nSec-WebSocket-Version: 13\r\n\r\n").encode())
    buf = b""
    while b"\r\n\r\n" not in buf:
        buf += s.recv(1)  # byte by byte: leave the frames after the headers unread
    assert buf.startswith(b"HTTP/1.1 101"), buf
    return s


def _block(srv: WsServer, pose, timeout: float = 30.0) -> None:
    """Publish fast until the server can send the stalled client nothing more (its TCP buffers,
    a few MB on loopback, are full), so that it is stalled for the whole measurement."""
    t0 = time.monotonic()
    last, since = -1, time.monotonic()
    while time.monotonic() - t0 < timeout:
        for _ in range(20):
            srv.publish(pose)
            time.sleep(0.0005)
        sent = srv.status()["ws"]["sent"]
        if sent != last:
            last, since = sent, time.monotonic()
        elif time.monotonic() - since > 0.5:
            return
    raise AssertionError("the client that never reads was never stalled")


def test_twenty_clients_keep_the_frame_rate_while_one_never_reads(solved):
    rate, seconds, n_clients = 60.0, 3.0, 20
    poses = [solved[i % len(solved)] for i in range(int(rate * seconds))]
    with WsServer("127.0.0.1", 0, None, _hello()) as srv:
        stalled = _stalled_client(srv.port)
        _block(srv, solved[0])
        stalled_sent = max(srv.status()["ws"]["per_client"], key=lambda c: c["dropped"])["sent"]
        # The 20 readers run in a process of their own, as browsers would: in this process they
        # would compete with the server thread for the GIL and measure the harness, not the server.
        readers = Readers(srv.ws_url, n_clients)
        try:
            assert srv.status()["ws"]["clients"] == n_clients + 1
            publish_times = []
            t0 = time.perf_counter()
            for k, p in enumerate(poses):
                delay = t0 + k / rate - time.perf_counter()
                if delay > 0:
                    time.sleep(delay)
                a = time.perf_counter()
                srv.publish(p)
                publish_times.append(time.perf_counter() - a)
            time.sleep(0.5)
            status = srv.status()["ws"]
            counts = readers.finish()["ws"]
        finally:
            readers.proc.kill()
            stalled.close()
    published = len(poses)
    stalled = max(status["per_client"], key=lambda c: c["dropped"])
    print(f"\nper-client frames: min {min(counts)}, max {max(counts)} of {published}; publish() median "
          f"{np.median(publish_times) * 1e3:.3f} ms, p95 {np.percentile(publish_times, 95) * 1e3:.3f} ms, "
          f"max {max(publish_times) * 1e3:.1f} ms; the stalled client got {stalled['sent'] - stalled_sent}")
    # (Each reader also gets the current frame when it joins: hence up to published + 1.)
    assert len(counts) == n_clients and min(counts) >= 0.95 * published and max(counts) <= published + 1
    assert stalled["sent"] - stalled_sent <= 1, "the client that never reads cannot have been sent more"
    # A publish() that waited for the stalled client would hang for good; the bound leaves room for
    # a busy 2-core machine's scheduling (other processes), which the median shows is rare.
    # publish() only hands the frame over: it must never wait for a client (loose bounds: a
    # loaded CI machine is slow; the cost itself is measured by `posebridge bench outputs`).
    assert np.median(publish_times) < 0.02 and max(publish_times) < 0.5


def test_a_client_that_takes_nothing_is_disconnected_and_never_holds_up_stop(solved):
    srv = WsServer("127.0.0.1", 0, None, _hello())
    srv.stall_timeout = 1.0
    with srv:
        first = _stalled_client(srv.port)
        deadline = time.monotonic() + 30
        while srv.status()["ws"]["clients"] and time.monotonic() < deadline:
            srv.publish(solved[0])
            time.sleep(0.001)
        assert srv.status()["ws"]["clients"] == 0, "the stalled client should have been dropped"
        second = _stalled_client(srv.port)
        srv.stall_timeout = 60.0
        _block(srv, solved[0])
        t0 = time.monotonic()
    assert time.monotonic() - t0 < 3.0, "stop() waited for a client that never reads"
    first.close()
    second.close()


def test_disconnects_are_routine(solved, caplog):
    caplog.set_level(logging.INFO)
    with WsServer("127.0.0.1", 0, None, _hello()) as srv:
        async def main():
            async with connect(srv.ws_url) as keeper:
                await _recv_json(keeper)
                for _ in range(3):
                    rude = await connect(srv.ws_url)
                    await _recv_json(rude)
                    srv.publish(solved[0])
                    rude.transport.abort()  # vanish without a closing handshake
                    await _recv_json(keeper)
                polite = await connect(srv.ws_url)
                await polite.close()
                srv.publish(solved[1])
                assert (await _recv_json(keeper))["t"] == round(solved[1].t, 6)
        asyncio.run(main())
        time.sleep(0.2)
        assert srv.status()["ws"]["clients"] == 0
    errors = [r for r in caplog.records if r.levelno >= logging.ERROR]
    assert not errors, [r.getMessage() for r in errors]


def test_http_routes_serve_only_their_own_files(caplog):
    caplog.set_level(logging.INFO)
    stat = {"source": "file.landmarks.jsonl", "fps": 30.0}
    with WsServer("127.0.0.1", 0, ROBOT, _hello(), status=lambda: stat) as srv:
        code, body, ctype = _get(srv, "/")
        assert code == 200 and b"importmap" in body and ctype.startswith("text/html")
        for path in ("/viewer/viewer.js", "/vendor/three/build/three.module.js",
                     "/vendor/@pixiv/three-vrm/lib/three-vrm.module.js"):
            code, body, ctype = _get(srv, path)
            assert code == 200 and ctype.startswith("text/javascript"), path
        code, body, ctype = _get(srv, "/avatar.vrm")
        assert code == 200 and body == ROBOT.read_bytes() and body[:4] == b"glTF"
        code, body, _ = _get(srv, "/status")
        st = json.loads(body)
        assert code == 200 and st["source"] == stat["source"] and st["viewer"] == {"avatar": True}
        assert st["ws"]["clients"] == 0
        for bad in ("/viewer/../pyproject.toml", "/../pyproject.toml", "/%2e%2e/pyproject.toml",
                    "/viewer/%2e%2e/%2e%2e/pyproject.toml", "/vendor/../../package.json", "/viewer/",
                    "/vendor/", "/vendor/three/package.json", "/vendor/three/build/", "//etc/passwd",
                    "/bridge/ws_server.py", "/viewer/..%2f..%2fpyproject.toml", "/node_modules/three/package.json",
                    "/avatar.vrm/../pyproject.toml", "/viewer/index.html/.."):
            code, body, _ = _get(srv, bad)
            assert code == 404, bad
            assert b"[build-system]" not in body and b'"name"' not in body
    errors = [r for r in caplog.records if r.levelno >= logging.WARNING]
    assert not errors, [r.getMessage() for r in errors]


def test_messages_round_trip(solved):
    from posebridge.protocols import FormatError
    from posebridge.protocols.ws_messages import decode, encode, encode_pose, pose_from_message
    kind, obj = decode(encode_pose(solved[3]))
    assert kind == "pose"
    back = pose_from_message(obj)
    assert back.bones == solved[3].bones
    np.testing.assert_allclose(back.rotations, solved[3].rotations, atol=1e-7)
    kind, obj = decode(encode(_hello(telemetry={"fps": 29.97})))
    assert kind == "hello" and obj["space"] == "vrm1-normalized" and obj["telemetry"] == {"fps": 29.97}
    for bad in ("not json", "[1, 2]", '{"type": "other"}'):
        with pytest.raises(FormatError):
            decode(bad)
    with pytest.raises(FormatError, match="rotations lack"):
        pose_from_message({"type": "pose", "t": 0.0, "rotations": {"hips": [0, 0, 0, 1]}})
    with pytest.raises(ValueError, match="pose file header"):
        hello_message({"format": "something else"})


def test_no_avatar_is_a_clean_404_and_status_survives_a_broken_callable():
    def broken():
        raise RuntimeError("camera gone")
    with WsServer("127.0.0.1", 0, None, _hello(), status=broken) as srv:
        code, body, _ = _get(srv, "/avatar.vrm")
        assert code == 404 and b"no avatar" in body
        code, body, _ = _get(srv, "/status")
        st = json.loads(body)
        assert code == 200 and st["viewer"] == {"avatar": False} and "camera gone" in st["status_error"]


def test_remote_bind_needs_a_flag_and_a_token():
    with pytest.raises(WsServerError, match="refusing.*0.0.0.0"):
        WsServer("0.0.0.0", 0, None, _hello())
    with pytest.raises(WsServerError, match="token"):
        WsServer("0.0.0.0", 0, None, _hello(), allow_remote=True)
    with WsServer("0.0.0.0", 0, None, _hello(), allow_remote=True, token="s3cret") as srv:
        assert srv.ws_url.endswith("/ws?token=s3cret")
        plain = f"ws://127.0.0.1:{srv.port}/ws"

        async def main():
            for url in (plain, plain + "?token=wrong"):
                with pytest.raises(InvalidStatus) as exc:
                    async with connect(url):
                        pass
                assert exc.value.response.status_code == 403
            async with connect(plain + "?token=s3cret") as ws:
                assert (await _recv_json(ws))["type"] == "hello"
        asyncio.run(main())
        assert _get(srv, "/")[0] == 403
        assert _get(srv, "/status")[0] == 403
        assert _get(srv, "/status?token=s3cret")[0] == 200


def test_port_in_use_is_a_clear_error_and_publish_is_safe_any_time(solved):
    with WsServer("127.0.0.1", 0, None, _hello()) as srv:
        with pytest.raises(WsServerError, match=f"cannot serve WebSocket on 127.0.0.1:{srv.port}"):
            WsServer("127.0.0.1", srv.port, None, _hello()).start()
    idle = WsServer("127.0.0.1", 0, None, _hello())
    idle.publish(solved[0])  # before start
    idle.start()
    idle.stop()
    idle.publish(solved[0])  # after stop
    idle.stop()


def test_pose_messages_carry_the_finger_bones_sent():
    """A pose with the robot's 30 finger bones turned: each arrives under its VRM 1.0 name as the
    quaternion published (to the contract's 7 decimals), and reads back as the same Pose."""
    from posebridge.core import quat
    from posebridge.core.pose import Pose
    from posebridge.protocols.vrm import load_avatar
    from posebridge.protocols.ws_messages import decode, pose_from_message
    skel = load_avatar(ROBOT).skeleton
    fingers = [n for n in skel.names if any(f in n for f in ("Thumb", "Index", "Middle", "Ring", "Little"))]
    assert len(fingers) == 30
    rng = np.random.default_rng(5)
    q = quat.normalize(rng.normal(size=(len(skel.names), 4)))
    pose = Pose(1.25, True, skel.names, q, skel.rest[skel.index["hips"]].copy())
    with WsServer("127.0.0.1", 0, None, _hello()) as srv:
        async def client():
            async with connect(srv.ws_url) as ws:
                await _recv_json(ws)
                srv.publish(pose)
                return await asyncio.wait_for(ws.recv(), 5)
        text = asyncio.run(client())
    kind, obj = decode(text)
    assert kind == "pose" and set(fingers) <= set(obj["rotations"])
    for n in fingers:
        assert np.abs(np.array(obj["rotations"][n]) - q[skel.index[n]]).max() <= 5e-8, n
    back = pose_from_message(obj)
    for n in fingers:
        assert np.abs(back.rotation(n) - q[skel.index[n]]).max() <= 5e-8

"""``posebridge run`` as users run it: a subprocess, real UDP/HTTP on loopback, real signals.

- the embedded default (no --source): falls back to the bundled sample (no camera here), VMC
  datagrams arrive and parse with python-osc, the viewer and /status answer; with literally no
  flags too, when the default ports are free;
- SIGTERM during ``--record``: exit 0 within 2 s, every file valid (read back by the readers; the
  .vrma by the GLB reader); kill -9: journals lose ≤ 1 frame and stay readable;
- bad input: one line on stderr, non-zero exit, no traceback.
"""
from __future__ import annotations

import json
import os
import signal
import socket
import subprocess
import sys
import threading
import time
import urllib.request
from pathlib import Path

import numpy as np
import pytest
from pythonosc.osc_bundle import OscBundle
from pythonosc.osc_message import OscMessage

from posebridge.sources import SAMPLE_RECORDING
from posebridge.core.bones import UNITY_NAME
from posebridge.core.skeleton import default_skeleton
from posebridge.protocols.glb import read_glb
from posebridge.protocols.landmarks_file import ReadReport, read_landmark_file
from posebridge.protocols.pose_file import read_pose_file

ROOT = Path(__file__).resolve().parents[1]
FIXTURES = ROOT / "tests" / "fixtures"
SQUATS_VIDEO = ROOT / "recordings" / "pose_squats.mp4"   # ships as the benches' default footage
EXE = [sys.executable, "-m", "posebridge.cli"]
SAMPLE = read_landmark_file(SAMPLE_RECORDING)[1]


def _env():
    env = dict(os.environ)
    env["PYTHONPATH"] = str(ROOT) + os.pathsep + env.get("PYTHONPATH", "")
    return env


def _start(args: list[str], cwd: Path) -> subprocess.Popen:
    return subprocess.Popen(EXE + args, cwd=cwd, env=_env(), stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, bufsize=1)


def _stop(p: subprocess.Popen, rx: "Receiver") -> None:
    """After a run: kill the bridge if it is still up, free the receiver's port."""
    if p.poll() is None:
        p.kill()
    rx.close()


def _read_banner(p: subprocess.Popen, timeout: float = 20.0) -> list[str]:
    """stdout lines up to the banner's last line ("stop …")."""
    lines: list[str] = []
    done = threading.Event()

    def reader():
        for line in p.stdout:
            lines.append(line.rstrip("\n"))
            if line.strip().startswith("stop"):
                done.set()
                return
        done.set()

    threading.Thread(target=reader, daemon=True).start()
    assert done.wait(timeout), f"no banner: {lines}, stderr: {p.stderr.read() if p.poll() is not None else ''}"
    return lines


class Receiver:
    """A UDP port collecting every OSC message (python-osc parses; bundles may nest)."""

    def __init__(self, port: int = 0):
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4 << 20)
        self.sock.bind(("127.0.0.1", port))
        self.sock.settimeout(0.2)
        self.port = self.sock.getsockname()[1]
        self.messages: list[tuple[float, OscMessage]] = []
        self.sizes: list[int] = []
        self._stop = threading.Event()
        self._th = threading.Thread(target=self._run, daemon=True)
        self._th.start()

    def _run(self):
        while not self._stop.is_set():
            try:
                d = self.sock.recv(65536)
            except OSError:
                continue
            now = time.perf_counter()
            self.sizes.append(len(d))
            self.messages += [(now, m) for m in _messages(d)]

    def close(self):
        self._stop.set()
        self._th.join()
        self.sock.close()


def _messages(d: bytes):
    if OscBundle.dgram_is_bundle(d):
        for c in OscBundle(d):
            yield from (_messages(c.dgram) if isinstance(c, OscBundle) else [c])
    else:
        yield OscMessage(d)


def _get(url: str, timeout: float = 5.0) -> tuple[int, bytes, str]:
    with urllib.request.urlopen(url, timeout=timeout) as r:
        return r.status, r.read(), r.headers.get("Content-Type", "")


def _port_free(port: int, kind: int) -> bool:
    s = socket.socket(socket.AF_INET, kind)
    try:
        s.bind(("127.0.0.1", port))
        return True
    except OSError:
        return False
    finally:
        s.close()


def _check_vmc(rx: Receiver, seconds: float) -> None:
    """Every frame carries Root/Pos, every solved bone under its Unity name, OK and T; ≈ 30 fps."""
    msgs = [m for _, m in rx.messages]
    assert max(rx.sizes) <= 1500
    times = [m.params[0] for m in msgs if m.address == "/VMC/Ext/T"]
    assert len(times) >= 0.8 * 30 * seconds, len(times)
    assert all(b > a for a, b in zip(times, times[1:]))
    assert times[0] < 10  # seconds since start, never Unix time
    bones = {m.params[0] for m in msgs if m.address == "/VMC/Ext/Bone/Pos"}
    assert {UNITY_NAME[n] for n in default_skeleton().names} <= bones
    assert any(m.address == "/VMC/Ext/Root/Pos" and m.params[0] == "root" for m in msgs)
    assert any(m.address == "/VMC/Ext/OK" and m.params[0] == 1 for m in msgs)
    for m in msgs:
        if m.address == "/VMC/Ext/Bone/Pos":
            q = np.array(m.params[4:8])
            assert abs(np.linalg.norm(q) - 1) < 1e-3


def test_embedded_default_streams_the_sample_and_serves_the_viewer(tmp_path):
    rx = Receiver()
    p = _start(["--help"], tmp_path)  # warm the interpreter's caches (first import is slow)
    p.communicate(timeout=30)
    p = _start(["run", "--vmc", f"127.0.0.1:{rx.port}", "--ws", "127.0.0.1:0", "--duration", "6"], tmp_path)
    try:
        banner = _read_banner(p)
        text = "\n".join(banner)
        assert "bundled sample" in text and "looping" in text and f"127.0.0.1:{rx.port}" in text
        viewer = next(l for l in banner if l.strip().startswith("viewer")).split()[1]
        assert viewer.startswith("http://127.0.0.1:")
        time.sleep(2.0)
        status, body, ctype = _get(viewer.rstrip("/") + "/status")
        st = json.loads(body)
        assert status == 200 and "json" in ctype
        assert 15 < st["fps"]["sent"] < 35 and st["source_state"] == "running"   # 30 fps, slack for load
        for stage in ("capture", "solve", "send", "capture_to_send"):
            assert stage in st["latency_ms"]
        assert st["ws"]["published"] > 30
        status, page, _ = _get(viewer)
        assert status == 200 and b"<html" in page.lower()
        out, err = p.communicate(timeout=15)
    finally:
        _stop(p, rx)
    assert p.returncode == 0, err
    assert "Traceback" not in err
    _check_vmc(rx, 5.0)
    # The 5 s sample looped (6 s run): /VMC/Ext/T kept increasing across the loop (checked above).


def test_avatar_flag_drives_the_skeleton_and_the_viewer_file(tmp_path):
    """--avatar: VMC carries exactly the avatar's solved bones, the viewer serves that very file."""
    from posebridge.protocols.vrm import load_avatar
    avatar = FIXTURES / "avatars" / "addon_minimal_vrm0.vrm"
    rx = Receiver()
    p = _start(["run", "--source", str(SAMPLE_RECORDING), "--avatar", str(avatar), "--vmc", f"127.0.0.1:{rx.port}",
                "--ws", "127.0.0.1:0", "--duration", "3", "--record", "a.pose.jsonl"], tmp_path)
    try:
        banner = _read_banner(p)
        viewer = next(l for l in banner if l.strip().startswith("viewer")).split()[1]
        time.sleep(1.0)
        status, body, _ = _get(viewer.rstrip("/") + "/avatar.vrm")
        assert status == 200 and body == avatar.read_bytes()
        out, err = p.communicate(timeout=15)
    finally:
        _stop(p, rx)
    assert p.returncode == 0, err
    names = load_avatar(avatar).skeleton.names
    bones = {m.params[0] for _, m in rx.messages if m.address == "/VMC/Ext/Bone/Pos"}
    assert bones == {UNITY_NAME[n] for n in names}
    head, poses = read_pose_file(tmp_path / "a.pose.jsonl")
    assert head.avatar == avatar.name and set(poses[0].bones) == set(names)


@pytest.mark.skipif(not (_port_free(39539, socket.SOCK_DGRAM) and _port_free(8765, socket.SOCK_STREAM)),
                    reason="the default ports 39539/8765 are in use on this machine")
def test_no_flags_at_all_uses_the_default_ports(tmp_path):
    rx = Receiver(39539)
    p = _start(["run"], tmp_path)
    try:
        banner = _read_banner(p)
        assert any("127.0.0.1:39539" in l for l in banner) and any("http://127.0.0.1:8765/" in l for l in banner)
        time.sleep(2.5)
        status, body, _ = _get("http://127.0.0.1:8765/status")
        assert status == 200 and json.loads(body)["fps"]["sent"] > 10
        t0 = time.perf_counter()
        p.send_signal(signal.SIGINT)
        out, err = p.communicate(timeout=10)
        assert time.perf_counter() - t0 < 2.0
    finally:
        _stop(p, rx)
    assert p.returncode == 0, err
    _check_vmc(rx, 2.0)


def _record_run(tmp_path: Path, rx: Receiver, extra: list[str]) -> subprocess.Popen:
    return _start(["run", "--source", str(SAMPLE_RECORDING), "--record", "x.landmarks.jsonl", "--record",
                   "y.pose.jsonl", *extra, "--no-ws", "--vmc", f"127.0.0.1:{rx.port}"], tmp_path)


def _assert_prefix_of_sample(frames) -> None:
    """The journal holds the sample's frames 0…n−1, none missing, values as written (6 decimals)."""
    assert len(frames) >= 30
    for i, f in enumerate(frames):
        ref = SAMPLE[i % len(SAMPLE)]
        assert f.world is not None and np.allclose(f.world, ref.world, atol=2e-6), i
    ts = np.array([f.t for f in frames])
    assert np.allclose(np.diff(ts), 1 / 30, atol=2e-6)


def test_sigterm_finalizes_every_recording_and_exits_0(tmp_path):
    rx = Receiver()
    p = _record_run(tmp_path, rx, ["--record", "z.vrma", "--record", "w.vrm"])
    try:
        _read_banner(p)
        time.sleep(2.0)
        t0 = time.perf_counter()
        p.send_signal(signal.SIGTERM)
        out, err = p.communicate(timeout=10)
        took = time.perf_counter() - t0
    finally:
        _stop(p, rx)
    assert p.returncode == 0, err
    assert took < 2.0, took
    assert "Traceback" not in err
    rep = ReadReport()
    head, lms = read_landmark_file(tmp_path / "x.landmarks.jsonl", rep)
    assert not rep.skipped and not rep.truncated_tail
    assert head.fps == 30.0
    _assert_prefix_of_sample(lms)
    rep = ReadReport()
    ph, poses = read_pose_file(tmp_path / "y.pose.jsonl", rep)
    assert not rep.skipped and not rep.truncated_tail
    assert len(poses) == len(lms) and [q.t for q in poses] == pytest.approx([f.t for f in lms], abs=1e-6)
    glb = read_glb(tmp_path / "z.vrma")
    anim = glb.json["animations"][0]
    assert "VRMC_vrm_animation" in glb.json["extensions"]
    times = glb.json["accessors"][anim["samplers"][0]["input"]]
    assert times["count"] == len(poses) and times["max"][0] == pytest.approx(poses[-1].t, abs=1e-3)
    assert not list(tmp_path.glob(".*.tmp*"))     # no temporary output left (protocols/files.atomic_path)
    baked = read_glb(tmp_path / "w.vrm")
    assert "VRMC_vrm" in baked.json["extensions"] and baked.json["animations"]
    # The Khronos validator (npm gltf-validator), when installed: 0 errors in both.
    from anim_helpers import need_node, validate
    try:
        need_node()
    except pytest.skip.Exception:
        return
    report = validate(tmp_path / "z.vrma", tmp_path / "w.vrm")
    assert all(r["errors"] == 0 for r in report.values()), report
    # VMC kept going until the end (the live output may skip a frame under load; journals never).
    sent = sum(1 for _, m in rx.messages if m.address == "/VMC/Ext/T")
    assert 0.9 * len(poses) <= sent <= len(poses)


def test_sigterm_with_websocket_clients_one_stalled_stops_within_2s(tmp_path):
    rx = Receiver()
    p = _start(["run", "--source", str(SAMPLE_RECORDING), "--loop", "--vmc", f"127.0.0.1:{rx.port}",
                "--ws", "127.0.0.1:0", "--record", "s.pose.jsonl"], tmp_path)
    socks = []
    try:
        banner = _read_banner(p)
        viewer = next(l for l in banner if l.strip().startswith("viewer")).split()[1]
        host, port = viewer.split("//")[1].rstrip("/").split(":")
        import websockets.sync.client as wsc
        with wsc.connect(f"ws://{host}:{port}/ws") as reader:
            hello = json.loads(reader.recv(timeout=5))
            assert hello["type"] == "hello" and hello["format"] == "posebridge.pose"
            # A client that connects and then never reads a byte.
            stalled = socket.create_connection((host, int(port)))
            stalled.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)
            stalled.sendall(f"GET /ws HTTP/1.1\r\nHost: {host}\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
                            "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n\r\n".encode())
            socks.append(stalled)
            time.sleep(1.5)
            for _ in range(20):
                assert json.loads(reader.recv(timeout=5))["type"] == "pose"
            t0 = time.perf_counter()
            p.send_signal(signal.SIGTERM)
            out, err = p.communicate(timeout=10)
            took = time.perf_counter() - t0
    finally:
        for s_ in socks:
            s_.close()
        _stop(p, rx)
    assert p.returncode == 0 and took < 2.0, (took, err)
    _, poses = read_pose_file(tmp_path / "s.pose.jsonl")
    assert len(poses) >= 40


def test_kill_9_loses_at_most_one_frame(tmp_path):
    rx = Receiver()
    p = _record_run(tmp_path, rx, [])
    try:
        _read_banner(p)
        time.sleep(2.2)
        p.kill()
        p.communicate(timeout=10)
    finally:
        rx.close()
    rep = ReadReport()
    _, lms = read_landmark_file(tmp_path / "x.landmarks.jsonl", rep)
    assert not rep.skipped
    _assert_prefix_of_sample(lms)
    rep2 = ReadReport()
    _, poses = read_pose_file(tmp_path / "y.pose.jsonl", rep2)
    assert not rep2.skipped
    assert abs(len(poses) - len(lms)) <= 1
    # Every frame that went out over VMC before the kill is in both journals, but for the one in
    # flight (no wall-clock assumptions: the machine may be slow).
    sent = sum(1 for _, m in rx.messages if m.address == "/VMC/Ext/T")
    assert sent > 10
    assert min(len(poses), len(lms)) >= sent - 1, (sent, len(poses), len(lms))


def test_config_file_runs_like_flags(tmp_path):
    rx = Receiver()
    (tmp_path / "c.toml").write_text(f'source = "{SAMPLE_RECORDING}"\nvmc = "127.0.0.1:{rx.port}"\nno-ws = true\n'
                                     f'duration = 1.5\nspeed = 2.0\nrecord = ["rec/out.pose.jsonl"]\n')
    (tmp_path / "rec").mkdir()
    elsewhere = tmp_path / "cwd"
    elsewhere.mkdir()
    p = _start(["run", "--config", str(tmp_path / "c.toml"), "--log-interval", "0"], elsewhere)
    out, err = p.communicate(timeout=30)
    rx.close()
    assert p.returncode == 0, err
    _, poses = read_pose_file(tmp_path / "rec" / "out.pose.jsonl")
    assert 75 <= len(poses) <= 95          # 1.5 s at speed 2 of a 30 fps file
    assert poses[-1].t == pytest.approx(len(poses) / 30 - 1 / 30, abs=1e-6)


@pytest.mark.parametrize("args, needle", [
    (["--source", "missing.landmarks.jsonl"], "missing.landmarks.jsonl"),
    (["--source", "nowhere.mp4"], "no such file"),
    (["--source", str(SAMPLE_RECORDING), "--record", "out.txt"], "must end in"),
    (["--source", str(SAMPLE_RECORDING), "--vmc", "localhost"], "expected HOST:PORT"),
    (["--source", str(SAMPLE_RECORDING), "--speed", "0"], "--speed must be > 0"),
    (["--source", str(SAMPLE_RECORDING), "--config", "nope.toml"], "cannot open config"),
    (["--source", str(SAMPLE_RECORDING), "--ws", "0.0.0.0:0"], "refusing"),
    (["--source", "camera:x"], "camera:N"),
    (["--source", str(FIXTURES / "golden" / "pose_squats_3d.full.json")], "give --fps"),
])
def test_bad_input_is_one_line_and_a_nonzero_exit(tmp_path, args, needle):
    ws = [] if "--ws" in args else ["--no-ws"]
    p = subprocess.run(EXE + ["run", "--no-vmc", *ws, *args], cwd=tmp_path, env=_env(), capture_output=True, text=True,
                       timeout=30)
    assert p.returncode != 0
    lines = [l for l in p.stderr.splitlines() if l.strip()]
    assert len(lines) == 1 and needle in lines[0], p.stderr
    assert "Traceback" not in p.stderr


def test_a_failed_start_leaves_earlier_recordings_alone(tmp_path):
    """The WebSocket port is taken: the run refuses to start, and the file it would have
    recorded to keeps its old content."""
    keep = tmp_path / "keep.pose.jsonl"
    keep.write_text("an earlier recording\n")
    with socket.socket() as busy:
        busy.bind(("127.0.0.1", 0))
        busy.listen()
        port = busy.getsockname()[1]
        p = subprocess.run([sys.executable, "-m", "posebridge.cli", "run", "--source", str(SAMPLE_RECORDING), "--no-vmc",
                            "--ws", f"127.0.0.1:{port}", "--record", str(keep)],
                           capture_output=True, text=True, cwd=ROOT, env=_env(), timeout=60)
    assert p.returncode != 0 and "Traceback" not in p.stderr
    assert keep.read_text() == "an earlier recording\n"


def test_video_source_runs_real_inference_into_vmc_and_a_journal(tmp_path):
    """The whole live path on real footage: the squats video → BlazePose on onnxruntime → solver
    → VMC on loopback, with a landmark journal that matches MediaPipe's own VIDEO-mode output."""
    video = SQUATS_VIDEO
    oracle = read_landmark_file(FIXTURES / "golden" / "mediapipe-oracle" / "pose_squats.video.landmarks.jsonl")[1]
    rx = Receiver()
    try:
        # --no-face: the body against MediaPipe's oracle is this test's subject; the face's inference
        # time would make a loaded machine skip more frames (tests/test_face_pipeline.py runs the face).
        p = subprocess.run(EXE + ["run", "--source", str(video), "--speed", "2", "--no-ws", "--no-face", "--vmc",
                                  f"127.0.0.1:{rx.port}", "--record", "v.landmarks.jsonl", "--record", "v.vrma"],
                           cwd=tmp_path, env=_env(), capture_output=True, text=True, timeout=120)
        time.sleep(0.3)
    finally:
        rx.close()
    assert p.returncode == 0, p.stderr
    _, frames = read_landmark_file(tmp_path / "v.landmarks.jsonl")
    assert len(frames) >= 30                      # a busy stage may skip a frame, never many
    by_t = {round(f.t, 3): f for f in oracle}
    errs = [np.linalg.norm(f.world[:, :3] - by_t[round(f.t, 3)].world[:, :3], axis=1)
            for f in frames if f.world is not None and round(f.t, 3) in by_t]
    # Frames skipped under load change what the tracker sees, so this is looser than the
    # inference tests' 10 mm (tests/test_inference.py).
    assert len(errs) >= 30 and np.median(np.concatenate(errs)) < 0.03   # metres
    bones = {m.params[0] for _, m in rx.messages if m.address == "/VMC/Ext/Bone/Pos"}
    assert {"Hips", "LeftUpperArm", "RightLowerLeg", "Head"} <= bones
    assert read_glb(tmp_path / "v.vrma").json["extensions"]["VRMC_vrm_animation"]["specVersion"] == "1.0"


def test_record_bvh_on_stop(tmp_path):
    from posebridge.protocols.bvh import read_bvh
    p = subprocess.run(EXE + ["run", "--source", str(SAMPLE_RECORDING), "--duration", "2", "--no-vmc", "--no-ws",
                              "--record", "r.bvh"], cwd=tmp_path, env=_env(), capture_output=True, text=True, timeout=60)
    assert p.returncode == 0, p.stderr
    clip = read_bvh(tmp_path / "r.bvh")
    assert clip.rotations.shape[0] >= 30 and "leftUpperArm" in clip.names

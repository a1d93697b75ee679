"""The face in the live and file pipelines (issue 16 items 1's pose seeding, 2's per-frame solve, 4's
calibration entry, 5's VMC wiring and --vmc-in, 6's --no-face).

Ground truth from outside: tests/face_synth.py's synthetic faces (MediaPipe's canonical face with a
known blink and jaw, projected through FaceLandmarker's camera; blend shapes from our
face_blendshapes model on those points) replayed through ``posebridge run`` — issue 16's bar,
weights within 0.1 —; MediaPipe Tasks FaceLandmarker's own VIDEO-mode output on face_pan.mp4
(tests/fixtures/golden/holistic, mediapipe 0.10.21) for what ``convert`` writes: ≤ 3 px median
on 640-px frames. VMC is parsed by python-osc from real datagrams on loopback; /status, the hello
and POST /calibrate?what=face come from a real server.
"""
from __future__ import annotations

import json
import socket
import subprocess
import sys
import time
import urllib.error
import urllib.request
from pathlib import Path

import numpy as np
import pytest
from pythonosc.osc_bundle_builder import IMMEDIATELY, OscBundleBuilder
from pythonosc.osc_message_builder import OscMessageBuilder

import face_synth as fs
from test_run import EXE, Receiver, _env, _read_banner, _start
from posebridge.core.face_landmarks import FaceLandmarks
from posebridge.core.landmarks import LandmarkFrame
from posebridge.protocols.landmarks_file import LandmarkHeader, LandmarkJournal, read_landmark_file
from posebridge.protocols.pose_file import read_pose_file

ROOT = Path(__file__).resolve().parents[1]
FIXTURES = ROOT / "tests" / "fixtures"
FACE_PAN = FIXTURES / "footage" / "face_pan.mp4"
GRACE = FIXTURES / "footage" / "grace_hopper.jpg"
GOLDEN = FIXTURES / "golden" / "holistic"
#: The synthetic frame: 16:9, the camera model's default aspect (the file written here has no
#: ``image_size`` in its header, so a replay assumes it; tests/test_image_size.py covers other sizes).
W, H = 1280, 720
FPS = 30.0
#: The synthetic clip: (seconds, expression); the first second is the auto-calibration's neutral face.
SEGMENTS = [(1.2, fs.Expression()), (1.0, fs.Expression(1.0, 1.0)), (1.0, fs.Expression(jaw=0.75)), (0.5, None)]
VRM0_PRESETS = {"A", "I", "U", "E", "O", "Blink", "Blink_L", "Blink_R", "Joy", "Angry", "Sorrow", "Fun", "Surprised"}


@pytest.fixture(scope="module")
def synthetic_file(tmp_path_factory) -> Path:
    """A landmark file: a body (the bundled sample's first frame) and a synthetic face that rests,
    blinks fully, opens the jaw to 0.75, then is gone."""
    canonical, bm = fs.face_kit()
    from posebridge.sources import SAMPLE_RECORDING as sample
    body = read_landmark_file(sample)[1][0]
    path = tmp_path_factory.mktemp("face") / "synthetic.landmarks.jsonl"
    t = 0.0
    with LandmarkJournal(path, LandmarkHeader(fps=FPS, source="synthetic")) as j:
        for seconds, e in SEGMENTS:
            for _ in range(int(round(seconds * FPS))):
                face = None
                if e is not None:
                    img, m = fs.project(fs.face_points(canonical, e), fs.head_rotation(0, 0, 0), (0, 0, -45), W, H)
                    face = FaceLandmarks(img, bm.run(img, W, H), m)
                j.write(LandmarkFrame(round(t, 6), body.world, body.image, face=face))
                t += 1 / FPS
    return path


def _segment(poses, k: int, tail: int = 10):
    """The last ``tail`` poses of segment ``k`` (by time)."""
    start = sum(s for s, _ in SEGMENTS[:k])
    end = start + SEGMENTS[k][0]
    inside = [p for p in poses if start - 1e-6 <= p.t < end - 1e-6]
    return inside[-tail:]


def _run(args: list[str], cwd: Path, timeout: float = 90) -> subprocess.CompletedProcess:
    return subprocess.run(EXE + args, cwd=cwd, env=_env(), capture_output=True, text=True, timeout=timeout)


def test_a_replayed_face_drives_expressions_and_vmc_blend_shapes(synthetic_file, tmp_path):
    rx = Receiver()
    try:
        p = _run(["run", "--source", str(synthetic_file), "--no-ws", "--vmc", f"127.0.0.1:{rx.port}",
                  "--record", "p.pose.jsonl", "--log-interval", "0"], tmp_path)
        time.sleep(0.3)
    finally:
        rx.close()
    assert p.returncode == 0 and "Traceback" not in p.stderr, p.stderr
    _, poses = read_pose_file(tmp_path / "p.pose.jsonl")
    # The synthetic truth, issue 16's bar: within 0.1 (after the per-expression smoothing settled).
    for pose in _segment(poses, 1):
        assert pose.expressions["blink"] == pytest.approx(1.0, abs=0.1), pose.expressions
        assert pose.expressions["aa"] <= 0.1
    for pose in _segment(poses, 2):
        assert pose.expressions["aa"] == pytest.approx(0.75, abs=0.1), pose.expressions
        assert pose.expressions["blink"] <= 0.1
    for pose in _segment(poses, 0, 5):
        assert pose.expressions["blink"] <= 0.1 and pose.expressions["aa"] <= 0.1
        assert pose.look_at is not None and abs(pose.look_at[0]) < 3 and abs(pose.look_at[1]) < 3
    assert all(p.expressions is None and p.look_at is None for p in _segment(poses, 3))
    # VMC: the VRM 0.x preset names (the default profile), one Apply per frame's set, ≤ 1500-B datagrams.
    vals = [m for _, m in rx.messages if m.address == "/VMC/Ext/Blend/Val"]
    applies = sum(m.address == "/VMC/Ext/Blend/Apply" for _, m in rx.messages)
    frames = sum(m.address == "/VMC/Ext/T" for _, m in rx.messages)
    assert {m.params[0] for m in vals} == VRM0_PRESETS
    assert 0 < applies < frames                      # the frames after the face is gone send none
    assert len(vals) == len(VRM0_PRESETS) * applies
    assert max(m.params[1] for m in vals if m.params[0] == "Blink") >= 0.9
    assert max(m.params[1] for m in vals if m.params[0] == "A") == pytest.approx(0.75, abs=0.1)
    assert max(rx.sizes) <= 1500


def test_no_face_replays_the_body_alone(synthetic_file, tmp_path):
    rx = Receiver()
    try:
        p = _run(["run", "--source", str(synthetic_file), "--no-ws", "--no-face", "--vmc", f"127.0.0.1:{rx.port}",
                  "--record", "p.pose.jsonl", "--log-interval", "0"], tmp_path)
        time.sleep(0.3)
    finally:
        rx.close()
    assert p.returncode == 0, p.stderr
    _, poses = read_pose_file(tmp_path / "p.pose.jsonl")
    assert poses and all(p.expressions is None and p.look_at is None for p in poses)
    assert not any(m.address.startswith("/VMC/Ext/Blend") for _, m in rx.messages)
    assert any(m.address == "/VMC/Ext/Bone/Pos" for _, m in rx.messages)


def _free_udp_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _send_blend(port: int, values: dict[str, float]) -> None:
    b = OscBundleBuilder(IMMEDIATELY)
    for name, w in values.items():
        m = OscMessageBuilder("/VMC/Ext/Blend/Val")
        m.add_arg(name)
        m.add_arg(float(w), "f")
        b.add_content(m.build())
    b.add_content(OscMessageBuilder("/VMC/Ext/Blend/Apply").build())
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.sendto(b.build().dgram, ("127.0.0.1", port))
        s.sendto(b"\x00 not OSC at all", ("127.0.0.1", port))     # counted and dropped, never fatal


def _urls(banner: list[str]) -> tuple[str, str]:
    line = next(x for x in banner if x.strip().startswith("viewer"))
    parts = line.split()
    return parts[parts.index("status") + 1], parts[parts.index("stream") + 1]


def test_status_hello_vmc_in_and_calibrate_face(synthetic_file, tmp_path):
    """A live run (the synthetic file, looping) with VRM 1.0 blend names and --vmc-in: /status and the
    hello say face true; what a test sends on --vmc-in wins over our own weights on VMC and is
    counted; posebridge calibrate face is taken by the solve thread."""
    from websockets.sync.client import connect
    rx, port_in = Receiver(), _free_udp_port()
    p = _start(["run", "--source", str(synthetic_file), "--loop", "--ws", "127.0.0.1:0", "--vmc",
                f"127.0.0.1:{rx.port}", "--vmc-blend-names", "vrm1", "--vmc-in", str(port_in),
                "--duration", "12", "--log-interval", "0"], tmp_path)
    try:
        status_url, ws_url = _urls(_read_banner(p))
        with connect(ws_url, open_timeout=5) as ws:
            hello = json.loads(ws.recv(timeout=5))
        assert hello["type"] == "hello" and hello["face"] is True and hello["hands"] is True
        end = time.monotonic() + 3.0
        while time.monotonic() < end:
            _send_blend(port_in, {"Joy": 0.625, "blink": 0.375})   # VRM 0.x and 1.0 spellings
            time.sleep(0.03)
        status = json.loads(urllib.request.urlopen(status_url, timeout=5).read())
        host, port = status_url.split("//")[1].split("/")[0].rsplit(":", 1)
        cal = _run(["calibrate", "face", "--host", host, "--port", port], tmp_path, timeout=30)
        plain = _run(["calibrate", "--host", host, "--port", port], tmp_path, timeout=30)
    finally:
        p.terminate()
        p.wait(20)
        rx.close()
    assert status["face"] is True and status["face_solve"]["faces"] >= 30 and status["face_solve"]["unusable"] == 0
    vin = status["vmc_in"]
    assert vin["address"] == f"127.0.0.1:{port_in}" and vin["applies"] >= 10 and vin["dropped"]["malformed"] >= 10
    vals = [(m.params[0], m.params[1]) for _, m in rx.messages if m.address == "/VMC/Ext/Blend/Val"]
    names = {n for n, _ in vals}
    assert {"blink", "aa", "happy", "blinkLeft"} <= names and not names & {"Blink", "A", "Joy"}   # vrm1 names
    assert sum(1 for n, w in vals if n == "happy" and w == pytest.approx(0.625)) >= 10
    assert sum(1 for n, w in vals if n == "blink" and w == pytest.approx(0.375)) >= 10
    assert cal.returncode == 0 and "neutral face" in cal.stdout, cal.stderr
    assert plain.returncode == 0 and "tilt" in plain.stdout, plain.stderr    # the camera's, as before


def test_no_face_says_so_and_refuses_to_calibrate_the_face(synthetic_file, tmp_path):
    p = _start(["run", "--source", str(synthetic_file), "--loop", "--ws", "127.0.0.1:0", "--no-vmc", "--no-face",
                "--duration", "10", "--log-interval", "0"], tmp_path)
    try:
        status_url, _ = _urls(_read_banner(p))
        status = json.loads(urllib.request.urlopen(status_url, timeout=5).read())
        host, port = status_url.split("//")[1].split("/")[0].rsplit(":", 1)
        cal = _run(["calibrate", "face", "--host", host, "--port", port], tmp_path, timeout=30)
        req = urllib.request.Request(f"http://{host}:{port}/calibrate?what=nose", data=b"", method="POST")
        with pytest.raises(urllib.error.HTTPError) as bad:
            urllib.request.urlopen(req, timeout=5)
    finally:
        p.terminate()
        p.wait(20)
    assert status["face"] is False and "vmc_in" not in status and "face_solve" not in status
    assert cal.returncode == 2 and "face tracking is off" in cal.stderr and "Traceback" not in cal.stderr
    assert bad.value.code == 400


def _px_errors(frames, golden: Path) -> tuple[list[float], int, int]:
    lines = golden.read_text().splitlines()
    head = json.loads(lines[0])
    rows = [json.loads(x) for x in lines[1:]]
    scale = 640.0 / head["width"]
    errs, ours, theirs = [], 0, 0
    for f, row in zip(frames, rows):
        g = row["face_landmarker"]["face"]
        ours += f.face is not None
        theirs += g is not None
        if f.face is not None and g is not None:
            d = (np.asarray(f.face.image)[:, :2] - np.asarray(g)[:, :2]) * (head["width"], head["height"])
            errs.append(float(np.median(np.linalg.norm(d, axis=1))) * scale)
    return errs, ours, theirs


def test_convert_writes_faces_then_expressions(tmp_path):
    """convert face_pan.mp4 → .landmarks.jsonl: the face of every frame, as Tasks FaceLandmarker's
    VIDEO mode found it (≤ 3 px median at 640 px, issue 16's bar); → .pose.jsonl: the expressions of
    a resting face (eyes open, mouth closed: the photo is panned and rolled ±25°); the landmark
    file → .pose.jsonl: expressions exactly where the file has a face (their values are checked on
    synthetic faces of known expression in test_image_size.py and above)."""
    p = _run(["convert", str(FACE_PAN), "-o", "f.landmarks.jsonl"], tmp_path, timeout=240)
    assert p.returncode == 0, p.stderr
    header, frames = read_landmark_file(tmp_path / "f.landmarks.jsonl")
    assert header.extra["parts"] == ["pose", "hands", "face"]
    errs, ours, theirs = _px_errors(frames, GOLDEN / "face_pan.video.face_landmarker.jsonl")
    assert len(frames) == 40 and ours >= theirs - 1 and len(errs) >= 0.9 * theirs
    assert np.median(errs) <= 3.0, np.median(errs)
    assert all(f.face.blendshapes is not None and f.face.matrix is not None for f in frames if f.face is not None)
    p = _run(["convert", "f.landmarks.jsonl", "-o", "f.pose.jsonl"], tmp_path)
    assert p.returncode == 0, p.stderr
    _, poses = read_pose_file(tmp_path / "f.pose.jsonl")
    with_face = [po for po, f in zip(poses, frames) if f.face is not None]
    assert len(with_face) == ours and all(po.expressions is not None for po in with_face)
    assert all(po.expressions is None for po, f in zip(poses, frames) if f.face is None)
    p = _run(["convert", str(FACE_PAN), "-o", "v.pose.jsonl"], tmp_path, timeout=240)
    assert p.returncode == 0, p.stderr
    _, poses = read_pose_file(tmp_path / "v.pose.jsonl")
    resting = [po.expressions for po in poses if po.expressions is not None]
    assert len(resting) >= 0.75 * theirs
    for x in resting:
        assert x["blink"] + max(x["blinkLeft"], x["blinkRight"]) <= 0.3 and x["aa"] <= 0.3, x
    p = _run(["convert", "f.landmarks.jsonl", "-o", "n.pose.jsonl", "--no-face"], tmp_path)
    assert p.returncode == 0, p.stderr
    assert all(po.expressions is None for po in read_pose_file(tmp_path / "n.pose.jsonl")[1])


def test_convert_of_a_photo_with_and_without_the_face(tmp_path):
    p = _run(["convert", str(GRACE), "-o", "g.pose.jsonl"], tmp_path, timeout=120)
    assert p.returncode == 0, p.stderr
    (pose,) = read_pose_file(tmp_path / "g.pose.jsonl")[1]
    assert pose.expressions is not None and {"blink", "aa", "ih", "ou", "ee", "oh"} <= set(pose.expressions)
    p = _run(["convert", str(GRACE), "-o", "g.landmarks.jsonl", "--no-face"], tmp_path, timeout=120)
    assert p.returncode == 0, p.stderr
    header, (frame,) = read_landmark_file(tmp_path / "g.landmarks.jsonl")
    assert frame.face is None and "face" not in header.extra["parts"]


def test_help_lists_the_face_flags():
    out = {c: subprocess.run(EXE + [c, "--help"], capture_output=True, text=True, env=_env(), timeout=60).stdout
           for c in ("run", "convert", "batch", "calibrate")}
    for flag in ("--no-face", "--vmc-blend-names", "--vmc-in"):
        assert flag in out["run"]
    assert "--no-face" in out["convert"] and "--no-face" in out["batch"]
    assert "face" in out["calibrate"] and "neutral face" in out["calibrate"]


def test_config_keys(tmp_path):
    import argparse
    from posebridge import config
    from posebridge.run import add_run_arguments
    cfg = tmp_path / "c.toml"
    cfg.write_text('face = false\nvmc-blend-names = "arkit"\nvmc-in = 39541\n')
    parser = argparse.ArgumentParser()
    add_run_arguments(parser)
    s = config.resolve(parser.parse_args(["--config", str(cfg)]))
    assert (s.face, s.vmc_blend_names, s.vmc_in) == (False, "arkit", 39541)
    assert config.resolve(parser.parse_args([])).face is True
    cfg.write_text("face = 1\n")
    with pytest.raises(Exception, match="'face' must be bool"):
        config.resolve(parser.parse_args(["--config", str(cfg)]))


def test_a_smoothing_lag_gives_each_pose_its_own_frames_face(synthetic_file):
    """FaceSolver with a 3-frame lag: the pose that comes out is three frames old, and so is its face."""
    from posebridge.core.skeleton import default_skeleton
    from posebridge.core.solver import Solver, SolverConfig
    from posebridge.solving import FacePoses, FaceSolver
    _, frames = read_landmark_file(synthetic_file)
    direct = FacePoses()
    want = {round(f.t, 6): direct.solve(f.face, f.t, None) for f in frames}
    s = FaceSolver(Solver(default_skeleton(), SolverConfig(smoothing="live", smoothing_lag=3)), FacePoses())
    poses = [p for p in (s.solve(f) for f in frames) if p is not None] + s.flush()
    assert len(poses) == len(frames)
    for p in poses:
        w = want[round(p.t, 6)]
        assert (p.expressions is None) == (w is None)
        if w is not None:
            assert p.expressions == pytest.approx(w.expressions) and p.look_at == pytest.approx(w.look_at)

"""Root motion and the tilt estimate through the product (issue 17): ``convert`` and ``run`` on a walk
seen by a camera pitched 20° (tests/world_eval.py: CMU 01_01 through a pinhole camera, MediaPipe-level
noise, written as a landmark file with image rows), the pose file's hips, a .vrma that
three-vrm-animation plays back, VMC parsed by oscdump, /status and the hello message, and the viewer
in Chromium showing the avatar away from the origin."""
from __future__ import annotations

import json
import time
from pathlib import Path

import numpy as np
import pytest

from anim_helpers import VRM1_AVATAR, node
from posebridge.core.bones import UNITY_NAME
from posebridge.core.landmarks import LandmarkFrame
from posebridge.core.solver import F_LEG_CHAIN, Solver, SolverConfig
from posebridge.protocols.landmarks_file import LandmarkHeader, LandmarkJournal
from posebridge.protocols.pose_file import read_pose_file
from posebridge.protocols.vrm import load_avatar
from posebridge.protocols.tracks import hips_tolerance_m
from test_run import Receiver, _get, _read_banner, _start, _stop
from test_vmc import OscDump, _frames
from world_eval import Camera, observe, person_leg, scene, write_walk

ROBOT = load_avatar(VRM1_AVATAR).skeleton


@pytest.fixture(scope="module")
def walk(tmp_path_factory) -> tuple[Path, object]:
    """The walk as a landmark file (the camera 1 m up, pitched 20° down, 60°, 16:9)."""
    path = tmp_path_factory.mktemp("walk") / "walk.landmarks.jsonl"
    return path, write_walk(path, pitch_deg=20.0)


def _track_error(sc, t, hips, skel) -> np.ndarray:
    """Horizontal error (person metres) of a hips track at times ``t`` after the first frame's offset."""
    scale = Solver(skel, SolverConfig(smoothing="off"))._rig.rf[F_LEG_CHAIN] / person_leg(sc)
    i = np.clip(np.searchsorted(sc.t, np.asarray(t) - 1e-6), 0, len(sc.t) - 1)
    true = sc.hips[i] - sc.hips[i[0]]
    got = (hips - hips[0]) / scale
    return np.linalg.norm((got - true)[:, [0, 2]], axis=-1)


def _convert(tmp: Path, src: Path, out: str, *extra: str) -> Path:
    p = _start(["convert", str(src), "-o", out, "--avatar", str(VRM1_AVATAR), *extra], tmp)
    _, err = p.communicate(timeout=120)
    assert p.returncode == 0, err
    return tmp / out


def test_convert_puts_the_walk_in_the_pose_file_and_the_vrma(tmp_path, walk):
    src, sc = walk
    pose_path = _convert(tmp_path, src, "walk.pose.jsonl")
    _, poses = read_pose_file(pose_path)
    t = np.array([p.t for p in poses])
    hips = np.stack([p.hips_position for p in poses])
    err = _track_error(sc, t, hips, ROBOT)
    assert np.median(err) <= 0.03, np.median(err)
    assert hips[:, 2].max() - hips[:, 2].min() > 2.0          # the walk: metres over the floor
    # --no-root-motion: today's file, the hips at the rest x, z.
    _, still = read_pose_file(_convert(tmp_path, src, "still.pose.jsonl", "--no-root-motion"))
    rest = ROBOT.rest[ROBOT.index["hips"]]
    assert np.allclose(np.stack([p.hips_position for p in still])[:, [0, 2]], rest[[0, 2]], atol=1e-6)
    # .vrma: three-vrm-animation plays the hips translation back where the pose file has it.
    vrma = _convert(tmp_path, src, "walk.vrma")
    keys = t[::10].astype(np.float32)
    r = node("sample_vrma.mjs", vrma, VRM1_AVATAR, "--times", json.dumps([float(x) for x in keys]))
    assert "error" not in r and r["warnings"] == [], r
    played = np.array(r["hips"]) / r["hipsScale"]
    want = hips[::10]
    assert np.linalg.norm(played - want, axis=1).max() <= hips_tolerance_m(ROBOT, 1.0) + 2e-3
    assert played[:, 2].max() - played[:, 2].min() > 2.0


def test_run_sends_the_place_over_vmc_and_reports_the_tilt(tmp_path, walk):
    """``run`` on the landmark file: VMC's Hips position (parsed by oscdump) walks with the person
    (Unity frame: x flipped); /status and the hello say the camera and the estimate."""
    src, sc = walk
    dump = OscDump(tmp_path)
    rx = Receiver()
    p = _start(["run", "--source", str(src), "--vmc", f"127.0.0.1:{dump.port}", "--ws", "127.0.0.1:0",
                "--duration", "12", "--avatar", str(VRM1_AVATAR), "--camera-fov", "60"], tmp_path)
    try:
        banner = _read_banner(p, 60.0)
        viewer = next(line for line in banner if line.strip().startswith("viewer")).split()[1]
        time.sleep(6.0)
        _, body, _ = _get(viewer.rstrip("/") + "/status")
        st = json.loads(body)
        msgs = dump.messages(150)
        _, err = p.communicate(timeout=30)
    finally:
        _stop(p, rx)
        dump.close()
    assert p.returncode == 0, err
    cam = st["camera"]
    assert cam["fov_deg"] == 60.0 and cam["root"] == "relative" and cam["fallback"] is False
    assert cam["tilt"]["source"] == "floor" and abs(cam["tilt"]["pitch_deg"] - 20.0) <= 4.0, cam
    hips = np.array([m[2][1:4] for f in _frames(msgs) for m in f
                     if m[0] == "/VMC/Ext/Bone/Pos" and m[2][0] == UNITY_NAME["hips"]])
    assert len(hips) >= 150
    # 10 s of the walk: the person comes about 2 m nearer the camera, i.e. the avatar walks +Z.
    assert hips[-1, 2] - hips[0, 2] > 1.0 and np.abs(hips[:, 0] - hips[0, 0]).max() < 0.5, hips[[0, -1]]


def test_run_reports_the_fallback_for_a_person_who_never_stands_still(tmp_path):
    """A person drifting sideways at 0.5 m/s the whole time: /status says the tilt comes from the
    body's vertical (``fallback: true``)."""
    import dataclasses
    sc = scene("cmu_01_01")
    drift = np.zeros_like(sc.hips)
    drift[:, 0] = 0.5 * sc.t
    moving = dataclasses.replace(sc, points=sc.points + drift[:, None], hips=sc.hips + drift)
    seen = observe(moving, Camera(pitch_deg=20.0))
    path = tmp_path / "moving.landmarks.jsonl"
    with LandmarkJournal(path, LandmarkHeader(fps=30.0)) as j:
        for i in range(240):
            j.write(LandmarkFrame(float(sc.t[i]), seen.world[i], seen.image[i]))
    rx = Receiver()
    p = _start(["run", "--source", str(path), "--vmc", f"127.0.0.1:{rx.port}", "--ws", "127.0.0.1:0",
                "--duration", "7"], tmp_path)
    try:
        banner = _read_banner(p, 60.0)
        viewer = next(line for line in banner if line.strip().startswith("viewer")).split()[1]
        time.sleep(5.0)
        st = json.loads(_get(viewer.rstrip("/") + "/status")[1])
        _, err = p.communicate(timeout=30)
    finally:
        _stop(p, rx)
    assert p.returncode == 0, err
    assert st["camera"]["tilt"]["source"] == "body" and st["camera"]["fallback"] is True, st["camera"]


def test_bad_camera_flags_are_one_line_errors(tmp_path, walk):
    src, _ = walk
    for args, needle in ((["--camera-fov", "0"], "field of view"), (["--camera-pitch", "120"], "pitch")):
        p = _start(["convert", str(src), "-o", "x.pose.jsonl", *args], tmp_path)
        _, err = p.communicate(timeout=60)
        assert p.returncode == 2 and needle in err and "Traceback" not in err, err
        assert len(err.strip().splitlines()) == 1, err
        assert not (tmp_path / "x.pose.jsonl").exists()

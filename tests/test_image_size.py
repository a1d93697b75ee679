"""Landmark files keep the source frame's size (CONTRACT.md's optional header ``image_size``).

The camera model of root motion (core/camera.py) and the face's un-projection (core/face_expressions.py)
need the frame's aspect ratio; a landmark file without it replays as 16:9 (or --camera-aspect).
Ground truth from outside the code under test: tests/world_eval.py's pinhole harness (a mocap walk,
CMU 01_01, projected through a camera of a chosen aspect) and tests/face_synth.py's synthetic face
(MediaPipe's canonical face with the jaw opened by a known amount, projected through
FaceLandmarker's camera onto a 720 × 720 frame). Real files in tmp_path, ``posebridge convert``
in-process through the CLI and ``posebridge run`` as a subprocess.
"""
from __future__ import annotations

import json
import subprocess
from pathlib import Path

import cv2
import numpy as np
import pytest

import face_synth as fs
import world_eval as we
from test_run import EXE, _env
from posebridge.avatars import resolve
from posebridge.cli import main as posebridge
from posebridge.core.face_landmarks import FaceLandmarks
from posebridge.core.landmarks import LandmarkFrame
from posebridge.core.solver import Solver, SolverConfig
from posebridge.protocols import FormatError
from posebridge.protocols.journal import json_line
from posebridge.protocols.landmarks_file import (LandmarkHeader, LandmarkJournal, iter_landmark_file,
                                                 read_landmark_arrays, read_landmark_file)
from posebridge.protocols.pose_file import read_pose_file
from posebridge.solving import FacePoses
from posebridge.sources import SAMPLE_RECORDING, LandmarkReplay

ROOT = Path(__file__).resolve().parents[1]
POSE_JPG = ROOT / "tests" / "fixtures" / "footage" / "pose.jpg"
BODY = read_landmark_file(SAMPLE_RECORDING)[1][0]       # a person's rows for frames that need one
FPS = 30.0


def _frames(n: int, size=None) -> list[LandmarkFrame]:
    return [LandmarkFrame(round(i / FPS, 6), BODY.world, BODY.image, size) for i in range(n)]


def _write(path: Path, frames, header: LandmarkHeader) -> Path:
    with LandmarkJournal(path, header) as j:
        for f in frames:
            j.write(f)
    return path


def _header_line(path: Path) -> dict:
    return json.loads(path.read_bytes().split(b"\n", 1)[0])


def _without_size(src: Path, dst: Path) -> Path:
    """``src`` with its header's ``image_size`` dropped: the same file as an old writer wrote it."""
    head, rest = src.read_bytes().split(b"\n", 1)
    h = json.loads(head)
    del h["image_size"]
    dst.write_bytes(json_line(h).encode() + rest)
    return dst


# ---- the header ----------------------------------------------------------------------------------
def test_the_header_round_trips_and_every_frame_read_gets_the_size(tmp_path):
    path = _write(tmp_path / "a.landmarks.jsonl", _frames(3),
                  LandmarkHeader(fps=FPS, source="cam", image_size=(640, 480)))
    assert _header_line(path)["image_size"] == [640, 480]
    header, frames = read_landmark_file(path)
    assert header.image_size == (640, 480) and "image_size" not in header.extra
    assert [f.image_size for f in frames] == [(640, 480)] * 3
    header, it = iter_landmark_file(path)
    assert header.image_size == (640, 480) and [f.image_size for f in it] == [(640, 480)] * 3
    _, arrays = read_landmark_arrays(path)
    assert arrays.image_size == (640, 480)
    assert [f.image_size for f in LandmarkReplay(path).load()] == [(640, 480)] * 3
    # Written back out (convert landmarks → landmarks): the same bytes, the size kept.
    out = tmp_path / "b.landmarks.jsonl"
    assert posebridge(["convert", str(path), "-o", str(out)]) == 0
    assert out.read_bytes() == path.read_bytes()


def test_a_header_without_a_size_takes_the_first_frames(tmp_path):
    header = LandmarkHeader(fps=FPS, source="cam")
    path = _write(tmp_path / "a.landmarks.jsonl", _frames(2, (720, 720)), header)
    assert _header_line(path) == {**header.to_json(), "image_size": [720, 720]}
    assert read_landmark_file(path)[0].image_size == (720, 720)
    # No frame came: the header alone, as before this key existed.
    empty = _write(tmp_path / "e.landmarks.jsonl", [], header)
    assert empty.read_bytes() == json_line(header.to_json()).encode()


def test_old_files_read_and_write_as_before(tmp_path):
    path = _write(tmp_path / "old.landmarks.jsonl", _frames(3), LandmarkHeader(fps=FPS, source="cam"))
    lines = path.read_bytes().split(b"\n")
    assert lines[0] == json_line(LandmarkHeader(fps=FPS, source="cam").to_json()).rstrip().encode()
    assert b"image_size" not in path.read_bytes()
    header, frames = read_landmark_file(path)
    assert header.image_size is None and all(f.image_size is None for f in frames)
    assert read_landmark_arrays(path)[1].image_size is None
    out = tmp_path / "copy.landmarks.jsonl"
    assert posebridge(["convert", str(path), "-o", str(out)]) == 0
    assert out.read_bytes() == path.read_bytes()


@pytest.mark.parametrize("value", [[640], [640, 480, 3], [640.0, 480], [0, 480], [640, -480], [70000, 480],
                                   "640x480", [True, 480], None, {"w": 640, "h": 480}])
def test_a_bad_size_is_one_line(tmp_path, capsys, value):
    path = tmp_path / "bad.landmarks.jsonl"
    head = {**LandmarkHeader(fps=FPS).to_json(), "image_size": value}
    path.write_text(json_line(head) + "".join(json_line({"t": f.t, "world": f.world.tolist()})
                                             for f in _frames(2)))
    for read in (read_landmark_file, read_landmark_arrays, iter_landmark_file):
        with pytest.raises(FormatError, match=r"bad \"image_size\"") as exc:
            read(path)
        assert "\n" not in str(exc.value) and str(exc.value).startswith(f"{path}:1:")
    out = tmp_path / "out.pose.jsonl"
    assert posebridge(["convert", str(path), "-o", str(out)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "image_size" in err[0] and "Traceback" not in err[0]
    assert not out.exists()


def test_appending_frames_of_another_size_is_refused(tmp_path):
    path = _write(tmp_path / "a.landmarks.jsonl", _frames(2, (640, 480)), LandmarkHeader(fps=FPS))
    before = path.read_bytes()
    with LandmarkJournal(path, LandmarkHeader(fps=FPS), append=True) as j:
        with pytest.raises(FormatError, match=r"cannot append: its header has image_size \[640, 480\], "
                                              r"this recording's frames are 1280 x 720"):
            j.write(_frames(1, (1280, 720))[0])
    assert path.read_bytes() == before
    with LandmarkJournal(path, LandmarkHeader(fps=FPS), append=True) as j:   # the same size: appended
        j.write(LandmarkFrame(1.0, BODY.world, BODY.image, (640, 480)))
    assert [f.t for f in read_landmark_file(path)[1]] == [0.0, round(1 / FPS, 6), 1.0]
    # A file without the key (an old one) takes frames of any size, as before.
    old = _write(tmp_path / "old.landmarks.jsonl", _frames(1), LandmarkHeader(fps=FPS))
    with LandmarkJournal(old, LandmarkHeader(fps=FPS), append=True) as j:
        j.write(LandmarkFrame(1.0, BODY.world, BODY.image, (1280, 720)))
    assert len(read_landmark_file(old)[1]) == 2 and read_landmark_file(old)[0].image_size is None


# ---- writers -------------------------------------------------------------------------------------
def test_convert_and_run_record_write_the_images_size(tmp_path):
    h, w = cv2.imread(str(POSE_JPG)).shape[:2]      # the image's own size, read by OpenCV
    out = tmp_path / "p.landmarks.jsonl"
    assert posebridge(["convert", str(POSE_JPG), "-o", str(out), "--no-hands", "--no-face"]) == 0
    assert _header_line(out)["image_size"] == [w, h]
    assert read_landmark_file(out)[0].image_size == (w, h)
    # run --record: the journal's header, written with its first frame, has the source's size.
    p = _run(["run", "--source", str(POSE_JPG), "--no-ws", "--no-vmc", "--log-interval", "0", "--no-hands",
              "--no-face", "--record", "r.landmarks.jsonl"], tmp_path)
    assert p.returncode == 0 and "Traceback" not in p.stderr, p.stderr
    assert _header_line(tmp_path / "r.landmarks.jsonl")["image_size"] == [w, h]
    assert len(read_landmark_file(tmp_path / "r.landmarks.jsonl")[1]) == 1
    # A frame with nobody in it has a size all the same (a recording may start before anyone is seen).
    blank = tmp_path / "blank.png"
    cv2.imwrite(str(blank), np.full((240, 320, 3), 128, np.uint8))
    out = tmp_path / "blank.landmarks.jsonl"
    assert posebridge(["convert", str(blank), "-o", str(out), "--no-hands", "--no-face"]) == 0
    assert _header_line(out)["image_size"] == [320, 240]
    assert [f.world for f in read_landmark_file(out)[1]] == [None]


# ---- readers: the root motion's camera model -----------------------------------------------------
@pytest.mark.parametrize("size", [(640, 480), (720, 720)])
def test_a_replayed_walk_solves_with_the_files_aspect(tmp_path, size):
    sc = we.scene("cmu_01_01")
    n = 240
    seen = we.observe(sc, we.Camera(aspect=size[0] / size[1]))
    frames = [LandmarkFrame(round(float(sc.t[i]), 6), seen.world[i], seen.image[i], size) for i in range(n)]
    sized = _write(tmp_path / "walk.landmarks.jsonl", frames, LandmarkHeader(fps=FPS, source="walk"))
    assert _header_line(sized)["image_size"] == list(size)
    unsized = _without_size(sized, tmp_path / "walk_old.landmarks.jsonl")
    hips = {}
    for name, path in (("sized", sized), ("unsized", unsized)):
        out = tmp_path / f"{name}.pose.jsonl"
        assert posebridge(["convert", str(path), "-o", str(out)]) == 0
        hips[name] = np.stack([p.hips_position for p in read_pose_file(out)[1]])
    # The frames solved directly with their size (convert's default: offline smoothing), from the
    # file's rounded rows.
    skel, _ = resolve(None)
    lm = read_landmark_arrays(sized)[1]
    s = Solver(skel, SolverConfig(smoothing="offline"))
    s.set_image_size(*size)
    _, direct, _ = s.solve_rows(lm.t, lm.world, lm.tracked, lm.image[..., :3])
    np.testing.assert_allclose(hips["sized"], direct, atol=2e-6)
    # Dropped, the key's absence means 16:9: the hips walk somewhere else (measured ≥ 0.2 m median).
    assert np.median(np.linalg.norm(hips["unsized"] - direct, axis=1)) > 0.1
    # batch from the landmark file: convert's bytes.
    p = _run(["batch", str(sized), "-o", str(tmp_path / "out"), "--to", "pose.jsonl", "--workers", "1"], tmp_path)
    assert p.returncode == 0, p.stderr
    assert (tmp_path / "out" / "walk.pose.jsonl").read_bytes() == (tmp_path / "sized.pose.jsonl").read_bytes()


# ---- readers: the face -----------------------------------------------------------------------------
W = H = 720                                  # a square frame: 16:9 un-projects it wrongly
JAW = 0.5
NEUTRAL_FRAMES, JAW_FRAMES = 36, 30          # the first second is the auto-calibration's neutral face


@pytest.fixture(scope="module")
def square_face(tmp_path_factory) -> Path:
    """A landmark file of a 720 × 720 source: a body and a synthetic face, neutral for 1.2 s, then
    the jaw opened to ``JAW`` for 1 s; the header says the size."""
    canonical, bm = fs.face_kit()
    faces = []
    for e in (fs.Expression(), fs.Expression(jaw=JAW)):
        img, m = fs.project(fs.face_points(canonical, e), fs.head_rotation(0, 0, 0), (0, 0, -45), W, H)
        faces.append(FaceLandmarks(img, bm.run(img, W, H), m))
    seq = [faces[0]] * NEUTRAL_FRAMES + [faces[1]] * JAW_FRAMES
    frames = [LandmarkFrame(round(i / FPS, 6), BODY.world, BODY.image, (W, H), face=f) for i, f in enumerate(seq)]
    return _write(tmp_path_factory.mktemp("face") / "face.landmarks.jsonl", frames,
                  LandmarkHeader(fps=FPS, source="synthetic face"))


def _aa(poses, tail: int = 10) -> np.ndarray:
    return np.array([p.expressions["aa"] for p in poses[-tail:]])


def _direct_aa(path: Path, aspect: float) -> np.ndarray:
    """The face solved frame by frame, as run and convert solve it, with ``aspect``."""
    fp = FacePoses(None, False, aspect)
    return np.array([fp.solve(f.face, f.t).expressions["aa"] for f in read_landmark_file(path)[1]])


def test_convert_solves_the_face_with_the_files_aspect(square_face, tmp_path):
    unsized = _without_size(square_face, tmp_path / "old.landmarks.jsonl")
    right, wrong = _direct_aa(square_face, W / H), _direct_aa(square_face, 16 / 9)
    got = {}
    for name, path in (("sized", square_face), ("unsized", unsized)):
        out = tmp_path / f"{name}.pose.jsonl"
        assert posebridge(["convert", str(path), "-o", str(out)]) == 0
        got[name] = _aa(read_pose_file(out)[1])
    np.testing.assert_allclose(got["sized"], right[-10:], atol=1e-6)
    np.testing.assert_allclose(got["unsized"], wrong[-10:], atol=1e-6)
    # The truth, issue 16's bar (within 0.1), is met only with the file's size (16:9: ~0.32).
    assert np.all(np.abs(got["sized"] - JAW) <= 0.1), got
    assert np.all(np.abs(got["unsized"] - JAW) > 0.1), got


def _run(args: list[str], cwd: Path) -> subprocess.CompletedProcess:
    return subprocess.run(EXE + args, cwd=cwd, env=_env(), capture_output=True, text=True, timeout=120)


def test_run_replays_the_face_with_the_files_aspect_and_records_the_size(square_face, tmp_path):
    p = _run(["run", "--source", str(square_face), "--no-ws", "--no-vmc", "--log-interval", "0",
              "--record", "p.pose.jsonl", "--record", "r.landmarks.jsonl"], tmp_path)
    assert p.returncode == 0 and "Traceback" not in p.stderr, p.stderr
    aa = _aa(read_pose_file(tmp_path / "p.pose.jsonl")[1])
    assert np.all(np.abs(aa - JAW) <= 0.1), aa
    np.testing.assert_allclose(aa, _direct_aa(square_face, W / H)[-10:], atol=0.02)
    # The journal of the replay keeps the source's size.
    assert _header_line(tmp_path / "r.landmarks.jsonl")["image_size"] == [W, H]


def test_run_refuses_to_append_frames_of_another_size(square_face, tmp_path):
    old = _write(tmp_path / "old.landmarks.jsonl", _frames(2, (640, 480)), LandmarkHeader(fps=FPS))
    before = old.read_bytes()
    p = _run(["run", "--source", str(square_face), "--no-ws", "--no-vmc", "--log-interval", "0",
              "--record", str(old), "--append"], tmp_path)
    assert p.returncode == 1 and "Traceback" not in p.stderr, p.stderr
    assert "cannot append: its header has image_size [640, 480], this recording's frames are 720 x 720" in p.stderr
    assert old.read_bytes() == before

"""Pose inference (bridge.inference) on the real BlazePose models against MediaPipe's own outputs.

Needs the converted models: run ``posebridge models install`` (``./dev.sh test`` does)
first. Oracle: tests/fixtures/golden/mediapipe-oracle/*.landmarks.jsonl (MediaPipe PoseLandmarker, full
model). World distances in millimetres (MediaPipe world frame), image distances in input pixels.
"""
from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

import cv2
import numpy as np
import pytest

from posebridge.bench import inference as bench_inference
from posebridge.inference import detector, models, sources
from posebridge.cli import main as posebridge
from posebridge.inference.graph import PoseEstimator
from posebridge.inference.landmarker import PoseLandmarker
from posebridge.protocols import FormatError
from posebridge.protocols.landmarks_file import read_landmark_file

FIXTURES = Path(__file__).with_name("fixtures")
FOOTAGE = FIXTURES / "footage"                      # the stills
SQUATS_VIDEO = Path(__file__).resolve().parents[1] / "recordings" / "pose_squats.mp4"  # ships: the benches' default
GOLDEN = FIXTURES / "golden"
ORACLE = GOLDEN / "mediapipe-oracle"
STILLS = ["pose.jpg", "test_image.jpg", "business-person.png"]


@pytest.fixture(scope="module")
def model_paths():
    try:
        return models.ensure_models()
    except models.ModelsUnavailable as exc:  # a clear failure, not a skip: CI must install the models
        pytest.fail(f"{exc} (CI: ./dev.sh test runs `posebridge models install` first)")


@pytest.fixture(scope="module")
def image_estimator(model_paths):
    est = PoseEstimator(mode="image")
    yield est
    est.close()


def _oracle(name: str):
    return read_landmark_file(ORACLE / name)[1]


def _world_mm(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.linalg.norm(a[:, :3] - b[:, :3], axis=1) * 1000.0


def _image_px(a: np.ndarray, b: np.ndarray, w: int, h: int) -> np.ndarray:
    return np.linalg.norm((a[:, :2] - b[:, :2]) * [w, h], axis=1)


# ---------------------------------------------------------------------------------------------------
# Models and converter
# ---------------------------------------------------------------------------------------------------

def test_converted_models_match_tflite_reference(model_paths):
    errors = models.verify(model_paths)  # raises when out of tolerance; values relative to each range
    assert errors["pose_landmark_full/Identity_4"] < 1e-4  # world landmarks
    assert errors["pose_landmark_full/Identity"] < 1e-4    # image landmarks
    assert errors["pose_detection/Identity"] < 1e-4        # boxes and keypoints


def test_onnx_boundary_keeps_nhwc_and_tflite_names(model_paths):
    import onnx

    for key, shape in [("pose_detection", [1, 224, 224, 3]), ("pose_landmark_full", [1, 256, 256, 3])]:
        g = onnx.load(str(model_paths[key])).graph
        assert [i.name for i in g.input] == ["input_1"]
        assert [d.dim_value for d in g.input[0].type.tensor_type.shape.dim] == shape
    g = onnx.load(str(model_paths["pose_landmark_full"])).graph
    # Installed pruned: only what PoseLandmarker fetches (the segmentation map, Identity_2, is cut out).
    assert [o.name for o in g.output] == ["Identity", "Identity_1", "Identity_3", "Identity_4"]
    assert [o.name for o in g.output] == PoseLandmarker.FETCH
    assert [d.dim_value for d in g.output[2].type.tensor_type.shape.dim] == [1, 64, 64, 39]
    assert not any(n.output[0].startswith("Identity_2") for n in g.node)


def test_loading_needs_no_converter():
    code = ("import sys; from posebridge.inference.graph import PoseEstimator; PoseEstimator(mode='image'); "
            "bad = sorted(m for m in ('onnx', 'tflite') if m in sys.modules); print(bad); sys.exit(bool(bad))")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stdout + proc.stderr


def test_missing_models_are_one_line_and_no_network(tmp_path, monkeypatch):
    def no_subprocess(*a, **k):
        raise AssertionError(f"ran {a[0] if a else k}")
    monkeypatch.setattr(subprocess, "run", no_subprocess)  # no pip, no download from a constructor
    monkeypatch.setenv("POSEBRIDGE_CACHE", str(tmp_path / "empty"))
    for build in (lambda: models.ensure_models(), lambda: PoseEstimator(mode="image")):
        with pytest.raises(models.ModelsUnavailable) as info:
            build()
        msg = str(info.value)
        assert "\n" not in msg and "posebridge models install" in msg and str(tmp_path / "empty") in msg
    old = tmp_path / "old"  # a cache from an older converter: the same one line, saying so
    old.mkdir()
    (old / "manifest.json").write_text('{"converter_version": 1}')
    with pytest.raises(models.ModelsUnavailable, match="another posebridge version.*posebridge models install"):
        models.ensure_models(old)


def test_models_help_and_usage(capsys):
    with pytest.raises(SystemExit) as info:
        models.main(["--help"])
    assert info.value.code == 0 and "install" in capsys.readouterr().out
    with pytest.raises(SystemExit) as info:
        models.main([])
    assert info.value.code == 2 and "install" in capsys.readouterr().err


def test_converter_packages_install_says_so_and_fails_in_one_line(tmp_path, monkeypatch):
    # As where posebridge[convert] is not installed and PyPI cannot be reached (instant: no index).
    monkeypatch.setattr(models.importlib.util, "find_spec", lambda name: None)
    monkeypatch.setenv("PIP_NO_INDEX", "1")
    monkeypatch.setenv("PIP_FIND_LINKS", "")
    lines: list[str] = []
    path = list(sys.path)
    with pytest.raises(models.ModelsUnavailable) as info:
        with models._converter_packages(lines.append):
            pass
    assert len(lines) == 1 and "temporary folder" in lines[0] and "posebridge[convert]" in lines[0]
    msg = str(info.value)
    assert "\n" not in msg and "pip install 'posebridge[convert]'" in msg
    assert sys.path == path


def test_wrong_wheel_is_refused(tmp_path):
    bogus = tmp_path / "mediapipe-0.10.21-cp311-cp311-manylinux_2_28_x86_64.whl"
    bogus.write_bytes(b"not a zip")
    with pytest.raises(models.ModelsUnavailable):
        models.install_models(tmp_path / "cache", wheel=bogus)


def test_ssd_anchors():
    a = detector.ssd_anchors()
    assert a.shape == (2254, 2)
    np.testing.assert_allclose(a[0], [0.5 / 28, 0.5 / 28])
    np.testing.assert_allclose(a[-1], [6.5 / 7, 6.5 / 7])


# ---------------------------------------------------------------------------------------------------
# IMAGE mode against the oracle
# ---------------------------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def squats_frames():
    return [img for _, img in sources.open_frame_source(str(SQUATS_VIDEO))]


def test_image_mode_matches_mediapipe(image_estimator, squats_frames):
    world, image = [], []
    cases = [(cv2.imread(str(FOOTAGE / n)), _oracle(n.rsplit(".", 1)[0] + ".image.landmarks.jsonl")[0]) for n in STILLS]
    cases += list(zip(squats_frames, _oracle("pose_squats.image.landmarks.jsonl")))
    assert len(cases) == 3 + 65
    for img, ref in cases:
        got = image_estimator.process(img, ref.t)
        assert (got.world is None) == (ref.world is None), "a frame detected by only one side"
        if got.world is None:
            continue
        h, w = img.shape[:2]
        world.append(_world_mm(got.world, ref.world))
        image.append(_image_px(got.image, ref.image, w, h))
        # Per image too: every still on its own within the bounds.
        assert np.median(world[-1]) <= 3.0 and np.percentile(world[-1], 95) <= 10.0
    world, image = np.concatenate(world), np.concatenate(image)
    assert np.median(world) <= 3.0, np.median(world)
    assert np.percentile(world, 95) <= 10.0, np.percentile(world, 95)
    assert np.median(image) <= 1.0, np.median(image)


def test_visibility_presence_and_z_match(image_estimator):
    ref = _oracle("pose.image.landmarks.jsonl")[0]
    got = image_estimator.process(cv2.imread(str(FOOTAGE / "pose.jpg")), 0.0)
    assert got.world.shape == (33, 5) and got.image.shape == (33, 5)
    np.testing.assert_allclose(got.image[:, 2], ref.image[:, 2], atol=2e-3)  # z: relative depth
    np.testing.assert_allclose(got.world[:, 3:], ref.world[:, 3:], atol=1e-3)  # visibility, presence


def test_no_person_gives_none(image_estimator):
    white = np.full((100, 100, 3), 255, np.uint8)  # MediaPipe's test_blank_image
    frame = image_estimator.process(white, 0.0)
    assert frame.world is None and frame.image is None and not frame.tracked


# ---------------------------------------------------------------------------------------------------
# MediaPipe's own published expectations
# ---------------------------------------------------------------------------------------------------

def test_pose_jpg_within_mediapipe_pose_test_tolerances(image_estimator):
    # mediapipe/python/solutions/pose_test.py: 15 px, 0.2 m; tfjs-models mediapipe_test.ts: 11 px, 0.11 m.
    exp = json.loads((GOLDEN / "golden_index.json").read_text())["images"]["a_real_footage/tfjs-models/pose.jpg"]
    sol = exp["mediapipe_solutions_pose_test"]
    img = cv2.imread(str(FOOTAGE / "pose.jpg"))
    h, w = img.shape[:2]
    got = image_estimator.process(img, 0.0)
    px = np.abs(got.image[:, :2] * [w, h] - np.array(sol["pixels_xy"]))
    assert px.max() < min(sol["pixel_tolerance"], 11)
    assert np.abs(got.world[:, :3] - np.array(sol["world_xyz_m"])).max() < min(sol["world_tolerance_m"], 0.11)
    # mediapipe/tasks/testdata/vision/pose_landmarks.pbtxt (PoseLandmarker task), normalized.
    txt = (GOLDEN / "pose_landmarks.pbtxt").read_text()
    blocks = txt.split("landmark {")[1:]
    pb = np.array([[float(re.search(rf"\b{k}: (\S+)", b).group(1)) for k in "xy"] for b in blocks])
    assert pb.shape == (33, 2)
    assert np.abs(got.image[:, :2] - pb).max() < 0.03


def test_test_image_within_mediapipe_samples_expectations(image_estimator):
    # PoseLandmarkerTests.swift (full model, iOS CPU): exact asserts there; 0.03 normalized cross-platform.
    exp = json.loads((GOLDEN / "golden_index.json").read_text())["images"]
    full = np.array(exp["a_real_footage/mediapipe-samples/test_image.jpg"]["normalized_xyz"]["full"])
    got = image_estimator.process(cv2.imread(str(FOOTAGE / "test_image.jpg")), 0.0)
    assert np.abs(got.image[:, :3] - full).max() < 0.03


# ---------------------------------------------------------------------------------------------------
# VIDEO mode, through `posebridge convert … -o X.landmarks.jsonl`
# ---------------------------------------------------------------------------------------------------

def test_convert_video_mode_matches_mediapipe(model_paths, tmp_path):
    out = tmp_path / "squats.landmarks.jsonl"
    assert posebridge(["convert", str(SQUATS_VIDEO), "-o", str(out), "--mode", "video"]) == 0
    header, frames = read_landmark_file(out)
    ref = _oracle("pose_squats.video.landmarks.jsonl")
    assert header.fps == 5.0 and header.source == "pose_squats.mp4"
    assert len(frames) == len(ref) == 65
    np.testing.assert_allclose([f.t for f in frames], [r.t for r in ref], atol=1e-6)
    assert [f.world is None for f in frames] == [r.world is None for r in ref]
    world = np.concatenate([_world_mm(f.world, r.world) for f, r in zip(frames, ref) if r.world is not None])
    # Tracking is chaotic (see bridge/inference/graph.py): only the statistics can match.
    assert np.median(world) <= 10.0, np.median(world)
    assert frames[1].world is not None and np.median(_world_mm(frames[1].world, ref[1].world)) < 1.0


def test_video_mode_tracks_without_detector(model_paths, squats_frames):
    est = PoseEstimator(mode="video", smooth=False)
    paths = []
    for i, img in enumerate(squats_frames[:10]):
        est.process(img, i / 5.0)
        paths.append(est.last_path)
    est.close()
    assert paths == ["detector"] + ["tracked"] * 9


def test_convert_folder_in_image_mode_writes_nulls(model_paths, tmp_path):
    folder = tmp_path / "frames"
    folder.mkdir()
    cv2.imwrite(str(folder / "a.png"), cv2.imread(str(FOOTAGE / "pose.jpg")))
    cv2.imwrite(str(folder / "b.png"), np.full((120, 160, 3), 255, np.uint8))  # nobody
    out = tmp_path / "f.landmarks.jsonl"
    assert posebridge(["convert", str(folder), "-o", str(out), "--mode", "image", "--fps", "10"]) == 0
    lines = out.read_text().splitlines()
    assert json.loads(lines[2])["world"] is None
    _, frames = read_landmark_file(out)
    assert [f.t for f in frames] == [0.0, 0.1]
    ref = _oracle("pose.image.landmarks.jsonl")[0]
    assert np.median(_world_mm(frames[0].world, ref.world)) <= 3.0


def test_convert_bad_input_is_one_line(tmp_path, capsys):
    bad = tmp_path / "x.mp4"
    bad.write_bytes(b"not a video")
    assert posebridge(["convert", str(bad), "-o", str(tmp_path / "o.landmarks.jsonl")]) == 2     # a user error
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "x.mp4" in err


# ---------------------------------------------------------------------------------------------------
# Sources and the benchmark entry point
# ---------------------------------------------------------------------------------------------------

def test_video_source_timestamps():
    ts = [t for t, _ in sources.open_frame_source(str(SQUATS_VIDEO))]
    assert len(ts) == 65
    np.testing.assert_allclose(ts, np.arange(65) / 5.0, atol=1e-6)


def test_image_sources(tmp_path):
    (t, img), = list(sources.open_frame_source(str(FOOTAGE / "pose.jpg")))
    assert t == 0.0 and img.shape == (667, 1000, 3)
    for n in ("b.png", "a.png", "c.txt"):
        (tmp_path / n).write_bytes(cv2.imencode(".png", np.zeros((4, 6, 3), np.uint8))[1].tobytes())
    got = list(sources.open_frame_source(str(tmp_path), fps=2.0))
    assert [t for t, _ in got] == [0.0, 0.5]


@pytest.mark.parametrize("spec", ["/nonexistent/video.mp4", "camera:abc", __file__])
def test_unreadable_sources_raise_format_error(spec):
    with pytest.raises(FormatError) as info:
        sources.open_frame_source(spec)
    assert "\n" not in str(info.value)


def test_bench_entry_point_runs_on_its_bundled_default(model_paths, capsys):
    assert bench_inference.DEFAULT_VIDEO.resolve() == SQUATS_VIDEO.resolve()
    assert bench_inference.main(["--frames", "12", "--detector-frames", "3"]) == 0
    out = capsys.readouterr().out
    assert "pose_squats.mp4, 65 frames 720x1280" in out
    assert "tracked frame" in out and "detector frame" in out and "memory RSS" in out


# ---------------------------------------------------------------------------------------------------
# Crops: MediaPipe's cv::warpPerspective (OpenCV 4.x) reproduced whatever OpenCV is installed
# ---------------------------------------------------------------------------------------------------

# sha256 of cv2.warpPerspective(boxPoints(roi) → tensor corners) under OpenCV 4.11.0 (what MediaPipe's
# ImageToTensorCalculator does), on a seeded noise image: every pixel of every crop must agree.
_OPENCV4_CROPS = [
    ((320.0, 240.0, 640.0, 640.0, 0.0), 224, "zero",
     "f6eeb76649b1e8894c51a413f3fb776bfd8d2d990b2e23ff0b7c5548d62b0f06", 14386715),
    ((300.25, 200.5, 410.7, 410.7, -0.3), 256, "replicate",
     "499f88454dc547513504b7adf15df27d6502fa2a04695980c0cce7c08f1f6446", 25064731),
    ((500.0, 420.0, 380.0, 380.0, 2.5), 256, "replicate",
     "969430b4e5e19baa8a1af67fab3b33ec707b1df27dc9160a373cb878943c0587", 25343395),
]


@pytest.mark.parametrize("roi_px, size, border, sha, total", _OPENCV4_CROPS)
def test_crop_is_bit_exact_with_opencv4_warp(roi_px, size, border, sha, total):
    import hashlib

    from posebridge.inference import roi

    img = np.random.RandomState(0).randint(0, 256, (480, 640, 3)).astype(np.uint8)
    mode = cv2.BORDER_CONSTANT if border == "zero" else cv2.BORDER_REPLICATE
    crop = roi.crop(img, roi.PixelRoi(*(np.float32(v) for v in roi_px)), size, size, mode)
    assert crop.shape == (size, size, 3)
    assert int(crop.astype(np.int64).sum()) == total
    assert hashlib.sha256(crop.tobytes()).hexdigest() == sha

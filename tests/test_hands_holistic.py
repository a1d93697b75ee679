"""Holistic-style hands (bridge/inference/hands.py, hand_roi.py, hand_landmarker.py, graph.py's hands).

Oracle: MediaPipe 0.10.21's legacy Holistic on the same frames (tests/fixtures/golden/holistic/
*.hands.jsonl, trimmed by tests/trim_hand_goldens.py from ../shared/data/golden/holistic/): its left and
right hands' image points. Distances in pixels scaled to a 640-px-wide frame. Bars from issue 15: median
≤ 1.5 px in IMAGE mode, ≤ 5 px in VIDEO mode, and ≥ 95 % of the hands either side finds found by the
other. Needs the hand models (``posebridge models install``).
"""
from __future__ import annotations

import json
import math
import os
import shutil
from pathlib import Path

import cv2
import numpy as np
import pytest

from hands_eval import compare, load_golden, read_frames, run_hands
from posebridge.core.hand_landmarks import HandLandmarks
from posebridge.inference import hand_roi, models
from posebridge.inference.graph import PoseEstimator
from posebridge.inference.hands import HandTracker
from posebridge.inference.roi import Rect

FIXTURES = Path(__file__).with_name("fixtures")
FOOTAGE = FIXTURES / "footage"
GOLDEN = FIXTURES / "golden" / "holistic"
SQUATS = Path(__file__).resolve().parents[1] / "recordings" / "pose_squats.mp4"
STILLS = {"test_image": FOOTAGE / "test_image.jpg", "business-person": FOOTAGE / "business-person.png",
          "pose": FOOTAGE / "pose.jpg"}


@pytest.fixture(scope="module")
def model_paths():
    try:
        return models.ensure_models(keys=models.BODY_MODELS + PoseEstimator.HAND_KEYS)
    except models.ModelsUnavailable as exc:  # a clear failure, not a skip: CI must install the models
        pytest.fail(f"{exc} (CI: ./dev.sh test runs `posebridge models install` first)")


@pytest.fixture(scope="module")
def image_estimator(model_paths):
    with PoseEstimator(mode="image", face=False) as est:
        yield est


def _agreement(est, media: Path, golden: Path):
    header, gold = load_golden(golden)
    ours, _ = run_hands(est, media, header.get("fps"))
    return compare(ours, gold, header["width"], header["height"])


# --- against MediaPipe Holistic -------------------------------------------------------------------------

@pytest.mark.parametrize("name", sorted(STILLS))
def test_image_mode_stills_match_holistic(image_estimator, name):
    agr = _agreement(image_estimator, STILLS[name], GOLDEN / f"{name}.image.hands.jsonl")
    assert agr.both == 2 and agr.golden_only == 0 and agr.ours_only == 0, agr.line()
    assert agr.median <= 1.5, agr.line()


def test_image_mode_squats_match_holistic(image_estimator):
    agr = _agreement(image_estimator, SQUATS, GOLDEN / "pose_squats.image.hands.jsonl")
    assert agr.both >= 100, agr.line()  # the clip has hands: 65 frames, both hands in most
    assert agr.median <= 1.5, agr.line()
    assert agr.found_of_golden >= 0.95 and agr.golden_of_ours >= 0.95, agr.line()


def test_video_mode_squats_match_holistic(model_paths):
    with PoseEstimator(mode="video", face=False) as est:
        header, gold = load_golden(GOLDEN / "pose_squats.video.hands.jsonl")
        ours, paths = [], []
        for i, frame in enumerate(read_frames(SQUATS)):
            f = est.process(frame, i / header["fps"])
            ours.append({"left": f.left_hand and f.left_hand.image, "right": f.right_hand and f.right_hand.image})
            paths += est.hands.last_paths.values()
    agr = compare(ours, gold, header["width"], header["height"])
    assert agr.median <= 5.0, agr.line()
    assert agr.found_of_golden >= 0.95 and agr.golden_of_ours >= 0.95, agr.line()
    # VIDEO mode tracks: some hands come from last frame's region, the rest from the pose's recrop.
    assert paths.count("tracked") >= 10 and paths.count("recrop") >= 10, paths


@pytest.mark.parametrize("name", ["test_image", "business-person"])
def test_sides_agree_with_handedness(image_estimator, name):
    """The pose's sides are the subject's own, and the model's handedness says the same."""
    f = image_estimator.process(cv2.imread(str(STILLS[name])), 0.0)
    assert f.left_hand is not None and f.right_hand is not None
    assert f.left_hand.right_score < 0.2 and f.right_hand.right_score > 0.8
    assert f.left_hand.world.shape == (21, 3) and 0.02 < np.ptp(f.left_hand.world[:, 1]) < 0.3  # metres
    assert 0.5 <= f.left_hand.presence <= 1.0


@pytest.mark.parametrize("name, media", [("thumb_up", "thumb_up.jpg"), ("hands", "hands.jpg")])
def test_palm_detection_finds_hands_the_pose_cannot_place(image_estimator, name, media):
    """No person in these (MediaPipe's pose finds none): palm detection fills the sides, as Tasks
    HandLandmarker finds them (its golden, by H3's palm path: sides from handedness)."""
    header, gold = load_golden(GOLDEN / f"{name}.image.hand_landmarker.jsonl", "hand_landmarker")
    frame = cv2.imread(str(FOOTAGE / media))
    f = image_estimator.process(frame, 0.0)
    assert f.world is None and f.image is None                     # no body
    assert set(image_estimator.hands.last_paths.values()) <= {"palm", "none"} and "palm" in image_estimator.hands.last_paths.values()
    ours = [{"left": f.left_hand and f.left_hand.image, "right": f.right_hand and f.right_hand.image}]
    agr = compare(ours, gold, header["width"], header["height"])
    assert agr.both >= 1 and agr.golden_only == 0 and agr.ours_only == 0, agr.line()
    assert agr.median <= 1.5, agr.line()


def test_a_close_up_hand_the_pose_misplaces_is_found_by_palm_detection(model_paths):
    """asl_hand: one hand filling the frame; the body model reads a "person" whose wrist regions hold no
    hand in most frames (Holistic finds the hand in 13 of 325 IMAGE frames). Those sides fall back to palm
    detection: VIDEO mode finds what Tasks HandLandmarker finds, where it finds it."""
    header, gold = load_golden(GOLDEN / "asl_hand.25fps.video.hand_landmarker.jsonl", "hand_landmarker")
    with PoseEstimator(mode="video", face=False) as est:
        ours, _ = run_hands(est, FOOTAGE / "asl_hand.25fps.mp4", header["fps"], limit=len(gold))
    agr = compare(ours, gold, header["width"], header["height"])
    assert len(gold) >= 100 and agr.both >= 0.9 * len(gold), agr.line()   # (the fixture: the clip's start)
    assert agr.found_of_golden >= 0.95 and agr.golden_of_ours >= 0.9, agr.line()
    assert agr.median <= 1.5, agr.line()


# --- hands=False -----------------------------------------------------------------------------------------

def test_no_hands_loads_no_hand_model_and_keeps_the_body(model_paths, tmp_path, monkeypatch):
    # A cache holding only the body's models: hands=False runs from it, hands=True says what is missing.
    cache = tmp_path / "models"
    cache.mkdir()
    src = Path(model_paths["pose_detection"]).parent
    shutil.copy(src / "manifest.json", cache / "manifest.json")
    for k in models.BODY_MODELS:
        os.symlink(src / f"{k}.onnx", cache / f"{k}.onnx")
    monkeypatch.setenv("POSEBRIDGE_CACHE", str(tmp_path))
    with pytest.raises(models.ModelsUnavailable, match="hand models"):
        PoseEstimator(mode="video", face=False)     # (the face is another test's: test_face_graph)
    frames = [f for _, f in zip(range(12), read_frames(SQUATS))]
    with PoseEstimator(mode="video", hands=False, face=False) as bare:
        assert bare.hands is None
        out_bare = [bare.process(fr, i / 5.0) for i, fr in enumerate(frames)]
    monkeypatch.delenv("POSEBRIDGE_CACHE")
    with PoseEstimator(mode="video", face=False) as full:
        out_full = [full.process(fr, i / 5.0) for i, fr in enumerate(frames)]
    assert all(f.left_hand is None and f.right_hand is None for f in out_bare)
    assert sum(f.left_hand is not None for f in out_full) >= 6
    for a, b in zip(out_bare, out_full):  # the body is byte for byte what it was without hands
        assert a.world.tobytes() == b.world.tobytes() and a.image.tobytes() == b.image.tobytes()


# --- the regions, against MediaPipe's calculators' arithmetic ---------------------------------------------

def _pose_with_hand(w: int, h: int, wrist, pinky, index, visibility=0.9) -> np.ndarray:
    pose = np.zeros((33, 5))
    for row, (x, y) in zip(hand_roi.POSE_HAND_ROWS["left"], (wrist, pinky, index)):
        pose[row, :2] = (x / w, y / h)
        pose[row, 3] = visibility
    return pose


def test_rect_from_pose_is_holistics_region():
    w, h = 400, 300
    pose = _pose_with_hand(w, h, wrist=(100, 200), pinky=(130, 100), index=(100, 100))
    r = hand_roi.rect_from_pose(pose, "left", w, h)
    # Middle finger at (2·index + pinky)/3 = (110, 100); box 2·|middle − wrist|, ×2.7; wrist → middle up.
    mx, my = 110.0, 100.0
    box = 2.0 * math.hypot(mx - 100, my - 200)
    rot = math.pi / 2 - math.atan2(-(my - 200), mx - 100)
    # The −0.1 shift is along the rect's own y axis (rotated clockwise on screen), in box units.
    cx, cy = mx + 0.1 * box * math.sin(rot), my - 0.1 * box * math.cos(rot)
    assert r.rotation == pytest.approx(rot)
    assert (r.x_center * w, r.y_center * h) == pytest.approx((cx, cy))
    assert (r.width * w, r.height * h) == pytest.approx((2.7 * box, 2.7 * box))
    assert hand_roi.rect_from_pose(_pose_with_hand(w, h, (100, 200), (130, 100), (100, 100), 0.05),
                                   "left", w, h) is None  # the wrist gate (visibility ≤ 0.1)


def test_hand_landmarks_rect_and_tracking_rules():
    w, h = 640, 480
    pts = np.zeros((21, 3))
    pts[:, 0] = np.linspace(300, 340, 21) / w   # a hand 40 px wide, 100 px tall, fingers up
    pts[:, 1] = np.linspace(300, 200, 21) / h
    pts[[4, 6, 8], 0] = 320 / w                  # Holistic's "PIP" points straight above the wrist
    pts[0] = (320 / w, 300 / h, 0)
    pts[1, 0] = 300 / w                          # the left edge again (row 0 held it)
    r = hand_roi.hand_landmarks_to_rect(pts, w, h)
    assert r.rotation == pytest.approx(0.0, abs=1e-9)
    assert (r.x_center * w, r.y_center * h, r.width * w, r.height * h) == pytest.approx((320, 250, 40, 100))
    nxt = hand_roi.rect_from_hand_landmarks(pts, w, h)
    assert (nxt.x_center * w, nxt.y_center * h, nxt.width * w, nxt.height * h) == pytest.approx((320, 240, 200, 200))
    # RoiTracking: the same region keeps tracking; 45° off or 25 % moved loses it; the scale rule is
    # relative to this frame's recrop region (|prev − recrop| ≤ 0.4·recrop): 1.5× bigger keeps, 0.7× loses.
    def resized(k):
        return Rect(nxt.x_center, nxt.y_center, nxt.width * k, nxt.height * k)
    assert hand_roi.keep_tracking(pts, nxt, nxt, w, h)
    assert not hand_roi.keep_tracking(pts, nxt, Rect(nxt.x_center, nxt.y_center, nxt.width, nxt.height, 0.8), w, h)
    assert not hand_roi.keep_tracking(pts, nxt, Rect(nxt.x_center + 50 / w, nxt.y_center, nxt.width, nxt.height), w, h)
    assert hand_roi.keep_tracking(pts, nxt, resized(1.5), w, h)
    assert not hand_roi.keep_tracking(pts, nxt, resized(0.7), w, h)
    assert hand_roi.keep_tracking(pts, nxt, resized(0.75), w, h)  # 50 ≤ 0.4·150
    # …and so does a last-frame point outside the recrop region shrunk by 10 %.
    off = pts.copy()
    off[20, 0] = (320 + 95) / w
    assert not hand_roi.keep_tracking(off, nxt, nxt, w, h)


def test_one_hand_claimed_by_both_sides_goes_to_its_handedness():
    img = np.zeros((21, 3))
    img[:, 0] = np.linspace(0.4, 0.5, 21)
    img[:, 1] = np.linspace(0.6, 0.4, 21)
    found = {"left": HandLandmarks(img, None, 0.9, 0.8), "right": HandLandmarks(img + 0.001, None, 0.9, 0.9)}
    HandTracker._check_sides(found, 640, 480)
    assert found["left"] is None and found["right"] is not None
    apart = {"left": HandLandmarks(img, None, 0.9, 0.8), "right": HandLandmarks(img + 0.2, None, 0.9, 0.9)}
    HandTracker._check_sides(apart, 640, 480)  # two hands: both kept whatever the scores say
    assert apart["left"] is not None and apart["right"] is not None


def test_compiled_crop_maps_are_the_numpy_reference():
    """roi's compiled warp maps (the hands' crops are fresh every frame) equal the numpy form bit for bit."""
    from posebridge.inference import roi
    rng = np.random.default_rng(7)
    for _ in range(60):
        cx, cy = rng.uniform(-100, 800, 2)
        w = rng.uniform(5, 900)
        size = int(rng.choice([192, 224, 256, 33]))
        src = roi.box_points(roi.PixelRoi(cx, cy, w, w * rng.uniform(0.5, 2), rng.uniform(-4, 4)))
        dst = np.array([[0, size], [0, 0], [size, 0], [size, size]], dtype=np.float32)
        fwd = cv2.getPerspectiveTransform(src, dst)
        for a, b in zip(roi._warp_maps(fwd, size, size), roi._warp_maps_numpy(fwd, size, size)):
            assert a.dtype == b.dtype and np.array_equal(a, b)


def test_model_input_tensor_is_the_reference_expression_bit_for_bit():
    """roi.rgb_tensor (every model's image input: [0, 1], and the detectors' [−1, 1]) equals the plain
    numpy form each model input was made with before exactly."""
    from posebridge.inference import roi
    rng = np.random.default_rng(7)
    for size in (128, 192, 224, 256, 33):
        img = rng.integers(0, 256, (size, size + 1, 3), dtype=np.uint8)
        img[0, :3] = [[0, 0, 0], [255, 255, 255], [1, 128, 254]]
        rgb = img[:, :, ::-1].astype(np.float32)
        for got, ref in ((roi.rgb_tensor(img), (rgb * np.float32(1.0 / 255.0))[None]),
                         (roi.rgb_tensor(img, scale=2.0 / 255.0, offset=1.0),
                          (rgb * np.float32(2.0 / 255.0) - np.float32(1.0))[None])):
            assert got.dtype == np.float32 and got.shape == ref.shape and got.tobytes() == ref.tobytes()


def test_degenerate_pose_points_make_no_region_and_no_error(image_estimator):
    """A pose whose hand points coincide (or are not finite) places no hand: no crop of nothing."""
    w, h = 400, 300
    assert hand_roi.rect_from_pose(_pose_with_hand(w, h, (100, 200), (100, 200), (100, 200)), "left", w, h) is None
    assert hand_roi.rect_from_pose(_pose_with_hand(w, h, (100, 200), (np.nan, 100), (100, 100)), "left", w, h) is None
    assert not hand_roi.usable(Rect(0.5, 0.5, 0.001, 0.001), w, h) and hand_roi.usable(Rect(0.5, 0.5, 0.1, 0.1), w, h)
    frame = cv2.imread(str(STILLS["pose"]))
    pose = _pose_with_hand(frame.shape[1], frame.shape[0], (100, 200), (100, 200), (100, 200))
    tracker = image_estimator.hands
    left, right = tracker.process(frame, pose)     # left: degenerate; right: wrist unseen (visibility 0)
    assert tracker.last_paths["left"] != "recrop"  # no region was cropped from the pose for it


def test_video_mode_palm_detection_backs_off_while_it_finds_nothing(model_paths):
    """VIDEO mode: palm detection runs on every frame until two runs in a row fill no side, then on
    every PALM_BACKOFF_FRAMES-th frame; a hand found last frame and lost now makes it run at once.
    IMAGE mode runs it on every frame that lacks a hand."""
    from posebridge.inference import hands as hands_mod
    k = hands_mod.PALM_BACKOFF_FRAMES
    assert hands_mod.PALM_MISSES_BEFORE_BACKOFF == 2 and k >= 2
    blank = np.zeros((480, 640, 3), np.uint8)      # no person, no hand
    one = cv2.imread(str(FOOTAGE / "thumb_up.jpg"))  # no person, one hand palm detection finds
    with PoseEstimator(mode="video", face=False) as est:
        tracker = est.hands
        t = iter(range(10_000))
        runs = []
        for _ in range(2 + 2 * k):
            est.process(blank, next(t) / 30)
            runs.append(tracker.palm_runs)
        # Frames 0 and 1 ran it (two misses); then once every k frames.
        assert np.diff([0] + runs).tolist() == [1, 1] + ([0] * (k - 1) + [1]) * 2, runs
        # A hand coming into view waits for the next due frame (fewer than k frames), then is found.
        seen = None
        for i in range(k):
            f = est.process(one, next(t) / 30)
            if f.left_hand is not None or f.right_hand is not None:
                seen = i
                break
        assert seen is not None and tracker.palm_runs == runs[-1] + 1
        # Tracked from its own points; the other side stays empty, its palm runs find nothing new ...
        n = tracker.palm_runs
        for _ in range(2 + k):
            f = est.process(one, next(t) / 30)
            assert (f.left_hand is None) != (f.right_hand is None)
        assert tracker.palm_runs == n + 3, (n, tracker.palm_runs)   # 2 misses, then 1 of the next k
        # ... until the hand is lost: then palm detection runs at once, whatever the back-off.
        n = tracker.palm_runs
        f = est.process(blank, next(t) / 30)
        assert f.left_hand is None and f.right_hand is None and tracker.palm_runs == n + 1
    with PoseEstimator(mode="image", face=False) as est:
        for i in range(2 + 2 * k):
            est.process(blank, 0.0)
        assert est.hands.palm_runs == 2 + 2 * k

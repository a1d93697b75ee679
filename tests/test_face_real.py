"""A real face that blinks and winks: our face graph against MediaPipe's, and the expression solve on it.

Footage: fixtures/footage/blinks.mp4 (tfjs-models' facemesh demo video, Apache-2.0; cut and cropped
by tests/record_face_goldens.py): one woman, glasses on, mouth closed throughout — at rest and
blinking (frames 0–11), winking her left eye (12–19), her right eye (22–25), squeezing both shut
(26–27), blinking again (28–31); 10 fps, 320×320, two cuts (11→12, 27→28).

Oracles: (1) what the frames show, labelled by eye below (sides are the subject's own, as
``eyeBlinkLeft`` and ``blinkLeft``); (2) MediaPipe 0.10.21's Tasks FaceLandmarker on the same
decoded frames (fixtures/golden/holistic/blinks.image.face_landmarker.jsonl): its 478 points and 52
blend shape scores for the graph, its ``eyeBlinkLeft/Right`` and ``jawOpen`` for the solve.

Bars: the graph as issue 16's (IMAGE: points median ≤ 1 px at 640 px wide, blend shapes median
|Δ| ≤ 0.02, p95 ≤ 0.05, rotation ≤ 2°). The solve, with the neutral face taken from the clip's
first second (one blink in it, outvoted by the median) as ``run`` takes it — a single still has no
neutral, so the clip is what a user's session is: (a) per frame (each frame's own graph result, no
smoothing): open eyes ≤ 0.2, a closed mouth's aa ≤ 0.1; closed eyes: issue 16's "≥ 0.8" holds for
the median of the closed frames, not for each — MediaPipe's mesh never shuts a real eye (it keeps
up to 41 % of the neutral lid gap: 24–33 % on this left wink) and CLOSED_FRACTION can rise only to 0.1
before the synthetic faces' bar breaks (tests/test_face_expressions.py, whose lids do meet) — so
each closed frame is held to ≥ 0.6 and to reading at least as closed as MediaPipe's own
``eyeBlink`` score (0.47–0.78 on these frames); (b) as a user meets it (VIDEO mode's tracking and
landmark smoothing, the bridge's One Euro on the weights): every blink and wink peaks past 0.6 and
past MediaPipe's score, settled open eyes ≤ 0.2. No wide-open mouth is in this footage
(MediaPipe's jawOpen ≤ 0.16), so aa ≥ 0.6 is not checked on a real face here.
Needs the installed face models (``posebridge models install``).
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from face_eval import compare, frames_of, read_golden
from posebridge.solving import FacePoses
from test_face_graph import _landmarker, built  # noqa: F401 (built: the face models' sessions, a fixture)

FIXTURES = Path(__file__).with_name("fixtures")
CLIP = FIXTURES / "footage" / "blinks.mp4"
GOLDEN = FIXTURES / "golden" / "holistic" / "blinks.image.face_landmarker.jsonl"

# What the frames show (by eye, frame by frame; index = frame of blinks.mp4).
OPEN_BOTH = [*range(0, 8), 20, 21, 28]
CLOSED = {"Left": [8, 9, *range(13, 20), 26, 27, 29, 30],     # the subject's own left eye
          "Right": [8, 9, *range(23, 28), 29, 30]}
SIDE = {"Left": 0, "Right": 1}


@pytest.fixture(scope="module")
def theirs() -> list[dict]:
    """MediaPipe's blend shape scores per frame."""
    _, rows = read_golden(GOLDEN)
    return [r["face_landmarker"]["blendshapes"] for r in rows]


def _solve(built, mode: str, poses) -> list[np.ndarray]:
    """Per frame of the clip: (left, right) blink and aa, from our graph in ``mode`` through
    ``poses`` (a :class:`FacePoses`: the bridge's face solve), the frame's time i / 10 s."""
    fl = _landmarker(built, mode)
    out = []
    for i, img in enumerate(frames_of(CLIP)):
        t = i / 10.0
        r = fl.process(img, t)
        assert r.face is not None, i
        x = poses.solve(r.face, t, (img.shape[1], img.shape[0])).expressions
        out.append(np.array([x["blink"] + x["blinkLeft"], x["blink"] + x["blinkRight"], x["aa"]]))
    assert not poses.calibrating  # the first second made the neutral face
    return out


@pytest.fixture(scope="module")
def raw(built) -> list[np.ndarray]:
    """The solve itself: each frame's own graph result (IMAGE mode), no smoothing; the neutral face
    from the first second, as ``run`` takes it."""
    poses = FacePoses()
    poses.solver.settings.smooth = False
    return _solve(built, "image", poses)


@pytest.fixture(scope="module")
def live(built) -> list[np.ndarray]:
    """What a user meets: VIDEO mode (tracking, MediaPipe's landmark smoothing) and the bridge's
    defaults (One Euro on the weights)."""
    return _solve(built, "video", FacePoses())


def test_our_graph_matches_mediapipe_on_a_blinking_face(built):
    c = compare(_landmarker(built, "image"), GOLDEN, CLIP)
    s = c.summary()
    assert c.ours == c.theirs and all(c.theirs), s
    assert s["px_median"] <= 1.0, s  # issue 16's bars
    assert s["blend_median"] <= 0.02 and s["blend_p95"] <= 0.05, s
    assert s["rot_max_deg"] <= 2.0, s
    # Tighter, from what we measure (median 0.018 px, worst frame 0.032 px, blend shapes p95 9e-4,
    # 0.026°): closed lids and winks cost the graph no more than the open portraits do.
    assert s["px_median"] <= 0.1 and s["worst_frame_px"] <= 0.5 and s["blend_p95"] <= 0.01, s


def test_the_labels_agree_with_mediapipes_scores(theirs):
    """The second oracle sees the same: closed eyes score well above open ones, mouths stay shut."""
    for side, frames in CLOSED.items():
        assert min(theirs[i][f"eyeBlink{side}"] for i in frames) >= 0.45, side
        assert max(theirs[i][f"eyeBlink{side}"] for i in OPEN_BOTH) <= 0.2, side
    assert max(b["jawOpen"] for b in theirs) <= 0.2


def test_open_eyes_and_a_closed_mouth_read_as_such(raw):
    for i in OPEN_BOTH:
        assert raw[i][:2].max() <= 0.2, (i, raw[i])
    # The mouth stays shut (MediaPipe's jawOpen ≤ 0.16): no aa. (Her resting pout — mouthPucker
    # 0.3–0.5 — reads as up to 0.4 of ou where the lips part by a millimetre.)
    assert max(v[2] for v in raw) <= 0.1


def test_closed_eyes_read_as_closed(raw, theirs):
    for side, frames in CLOSED.items():
        ours = np.array([raw[i][SIDE[side]] for i in frames])
        mp = np.array([theirs[i][f"eyeBlink{side}"] for i in frames])
        assert np.median(ours) >= 0.8, (side, ours.round(2))
        assert ours.min() >= 0.6, (side, ours.round(2))
        assert (ours >= mp).all(), (side, ours.round(2), mp.round(2))


# Each closing of the clip: its frames and the eyes that close.
EVENTS = [(range(8, 11), ("Left", "Right")), (range(13, 20), ("Left",)), (range(23, 28), ("Right",)),
          (range(26, 28), ("Left", "Right")), (range(29, 31), ("Left", "Right"))]


def test_what_a_user_meets_blinks_and_winks(live, theirs):
    """Tracked and smoothed, each blink and wink still closes its eyes at least as far as
    MediaPipe's own scores say (and past 0.6); settled open eyes stay at or below 0.2 (the frame
    that reopens lags by the smoothing: up to 0.3 here at 10 fps); the mouth gives no aa."""
    for frames, sides in EVENTS:
        for side in sides:
            ours = max(live[i][SIDE[side]] for i in frames)
            mp = max(theirs[i][f"eyeBlink{side}"] for i in frames)
            assert ours >= max(mp, 0.6), (frames, side, ours, mp)
    settled = [i for i in OPEN_BOTH if i - 1 in OPEN_BOTH]
    assert settled and max(live[i][:2].max() for i in settled) <= 0.2
    assert max(live[i][:2].max() for i in OPEN_BOTH) <= 0.35
    assert max(v[2] for v in live) <= 0.1

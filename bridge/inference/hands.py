"""Both hands, as MediaPipe Holistic finds them: seeded from the pose, refined by recrop, tracked.

Per side, per frame (HandLandmarksFromPoseCpu): the pose's wrist, pinky and index points give a search
region (skipped while the pose wrist's visibility is under 0.1), ``hand_recrop`` refines it, and the
landmark model runs on it — or, in VIDEO mode, on the region made from last frame's hand points when
that still agrees with this frame's recrop region (RoiTrackingCalculator). A hand the landmark model
does not see (presence < 0.5) leaves no points, so the next frame starts from the pose again.

Sides are the subject's own (un-mirrored image): the pose's left wrist seeds ``left``. When both
sides' regions land on the same hand (crossed or hidden hands), the side the model's handedness
contradicts is dropped — Holistic itself would report that hand twice.

Where the pose cannot place a hand (no person found, its wrist unseen, or its region holding no hand)
optional palm detection (:class:`posebridge.inference.palm.PalmHandFinder`) may fill that side, as
Tasks HandLandmarker would: the palm's region, the landmark model, the side from its handedness; in
VIDEO mode such a hand is tracked from its own points (Tasks' region, ``palm.landmarks_rect``) and palm
detection runs again only while a side stays unfilled. Palms over a hand already found are skipped
before the landmark model runs, so no hand is read twice.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Callable

import numpy as np

from posebridge.core.hand_landmarks import HandLandmarks
from posebridge.inference import hand_roi
from posebridge.inference import palm as palm_mod
from posebridge.inference.hand_landmarker import HandLandmarkModel
from posebridge.inference.roi import Rect

SIDES = ("left", "right")
#: Two hands whose wrists are closer than this fraction of the hand's size are one hand.
SAME_HAND_WRIST_FRACTION = 0.25
#: A palm region overlapping a found hand's region by more than this IoU is that hand (Tasks'
#: min_tracking_confidence, the same test in its HandAssociationCalculator).
PALM_OVERLAP_IOU = palm_mod.MIN_TRACKING_CONFIDENCE
#: VIDEO mode's palm back-off: after this many palm detections in a row that filled no side ...
PALM_MISSES_BEFORE_BACKOFF = 2
#: ... palm detection runs on every this-many-th frame only, until it fills a side again or a hand
#: found last frame is lost this frame (then it runs at once, as Tasks would). Palm detection costs
#: about as much as the body's landmark model (17-20 ms on 2 cores), and a hand out of view kept it
#: running every frame; a hand that comes into view waits at most this many frames (133 ms at 30 fps).
PALM_BACKOFF_FRAMES = 4


@dataclass
class _SideState:
    points: np.ndarray | None = None   # last frame's 21 image points (normalised), None when not found
    rect: Rect | None = None           # the region those points give for this frame
    palm_rect: Rect | None = None      # VIDEO mode: a palm-found hand's region for this frame (Tasks' form)


def same_hand(a: HandLandmarks, b: HandLandmarks, w: int, h: int) -> bool:
    """Whether two results are one hand: wrists within :data:`SAME_HAND_WRIST_FRACTION` of its size.

    (Tasks' looser duplicate test, palm.duplicates, also merges hands MediaPipe Holistic reports on both
    sides: on pose_squats it dropped 3 of them, so it is not used here.)"""
    pa, pb = a.image, b.image
    size = max(np.ptp(pa[:, 0] * w), np.ptp(pa[:, 1] * h), 1.0)
    return bool(np.hypot((pa[0, 0] - pb[0, 0]) * w, (pa[0, 1] - pb[0, 1]) * h) <= SAME_HAND_WRIST_FRACTION * size)


@dataclass
class HandTracker:
    """The hand half of Holistic. ``process`` → (left, right) :class:`HandLandmarks` or None each.

    mode: "video" (track from frame to frame) or "image" (every frame from the pose alone).
    palm: optional palm detection (``palm.PalmHandFinder``) for the sides the pose cannot place.
    lanes: optional ``runtime.Lanes``: the two sides the pose places run side by side (each side's
    steps and result are the same either way).
    """

    landmarks: HandLandmarkModel
    recrop: hand_roi.HandRecropModel
    mode: str = "video"
    palm: Any = None
    lanes: Any = None
    _state: dict[str, _SideState] = field(init=False, default_factory=lambda: {s: _SideState() for s in SIDES})
    #: Palm detections in a row that filled no side, and frames since the last one (VIDEO back-off).
    _palm_misses: int = field(init=False, default=0)
    _palm_idle: int = field(init=False, default=0)
    #: How many frames ran palm detection (benchmarks and tests).
    palm_runs: int = field(init=False, default=0)
    #: What the last call did per side: "tracked", "recrop", "palm", "palm-tracked" or "none".
    last_paths: dict[str, str] = field(init=False, default_factory=lambda: {s: "none" for s in SIDES})

    def __post_init__(self):
        if self.mode not in ("video", "image"):
            raise ValueError(f"mode must be 'video' or 'image', not {self.mode!r}")

    def reset(self) -> None:
        """Forget the tracked hands."""
        for s in SIDES:
            self._state[s] = _SideState()
            self.last_paths[s] = "none"
        self._palm_misses = self._palm_idle = 0

    def _region(self, image_bgr: np.ndarray, seed: Rect, side: str) -> Rect | None:
        h, w = image_bgr.shape[:2]
        recrop = self.recrop.run(image_bgr, seed)
        if recrop is None:  # RoiTracking outputs nothing without a recrop region: no hand this frame
            return None
        st = self._state[side]
        if self.mode == "video" and st.points is not None and hand_roi.usable(st.rect, w, h) \
                and hand_roi.keep_tracking(st.points, st.rect, recrop, w, h):
            self.last_paths[side] = "tracked"
            return st.rect
        self.last_paths[side] = "recrop"
        return recrop

    def process(self, image_bgr: np.ndarray, pose_image: np.ndarray | None,
                beside: Callable[[], Any] | None = None) -> tuple[HandLandmarks | None, HandLandmarks | None]:
        """The subject's (left, right) hands in a BGR frame.

        ``pose_image``: this frame's BlazePose image rows (33+, x, y normalised, z, visibility, …) as the
        body graph outputs them (smoothed in VIDEO mode, as Holistic feeds its hands), or None when no
        person was found. ``beside``: a call to make while the sides the pose places are read (with
        ``lanes``, at the same time; its result is the caller's to keep), before palm detection.
        """
        h, w = image_bgr.shape[:2]
        found: dict[str, HandLandmarks | None] = {s: None for s in SIDES}
        had = {s for s in SIDES if self._state[s].points is not None}
        seeds = {}
        for s in SIDES:
            self.last_paths[s] = "none"
            seed = hand_roi.rect_from_pose(pose_image, s, w, h) if pose_image is not None else None
            if seed is not None:
                seeds[s] = seed
        unplaced = [s for s in SIDES if s not in seeds]

        def one(s: str) -> HandLandmarks | None:
            rect = self._region(image_bgr, seeds[s], s)
            return self.landmarks.run(image_bgr, rect) if rect is not None else None

        calls = ([beside] if beside is not None else []) + [lambda s=s: one(s) for s in seeds]
        done = self.lanes.run(*calls) if self.lanes is not None else [c() for c in calls]
        found.update(zip(seeds, done[len(done) - len(seeds):]))
        self._check_sides(found, w, h)
        # A side whose pose region held no hand is unplaced too: the pose can be wrong about a hand
        # (a close-up hand reads as a "person" whose wrist sits elsewhere), palm detection is not.
        unplaced = [s for s in SIDES if found[s] is None]
        by_palm = self._from_palms(image_bgr, found, unplaced, w, h, had) \
            if unplaced and self.palm is not None else ()
        for s in SIDES:
            hand, st = found[s], self._state[s]
            if hand is None:
                st.points = st.rect = st.palm_rect = None
            else:
                st.points = hand.image
                st.rect = hand_roi.rect_from_hand_landmarks(hand.image, w, h)
                st.palm_rect = palm_mod.landmarks_rect(hand.image, w, h) if s in by_palm and self.mode == "video" \
                    else None
        return found["left"], found["right"]

    def _palm_due(self, lost: bool) -> bool:
        """Whether palm detection runs this frame (IMAGE mode: always; VIDEO mode: see
        :data:`PALM_BACKOFF_FRAMES`). ``lost``: a side that had a hand last frame has none now."""
        self._palm_idle += 1
        if self.mode == "image" or lost or self._palm_misses < PALM_MISSES_BEFORE_BACKOFF \
                or self._palm_idle >= PALM_BACKOFF_FRAMES:
            self._palm_idle = 0
            return True
        return False

    def _from_palms(self, image_bgr: np.ndarray, found: dict[str, HandLandmarks | None], unplaced: list[str],
                    w: int, h: int, had: set[str] = frozenset()) -> set[str]:
        """Fill the unplaced sides from palm detection (by handedness); returns the sides it filled.
        ``had``: the sides that had a hand last frame.

        Tasks HandLandmarker runs palm detection on every frame while fewer than two hands are tracked;
        Holistic runs none. Here VIDEO mode backs off (:data:`PALM_BACKOFF_FRAMES`) while it keeps
        finding nothing new — a hand out of view would otherwise cost a detection every frame."""
        filled: set[str] = set()

        def take(hand: HandLandmarks | None, path: str) -> None:
            if hand is None:
                return
            side = "right" if (hand.right_score or 0.0) >= 0.5 else "left"
            if side in unplaced and found[side] is None \
                    and not any(found[x] is not None and same_hand(found[x], hand, w, h) for x in SIDES):
                found[side] = hand
                filled.add(side)
                self.last_paths[side] = path

        for s in unplaced:  # VIDEO mode: last frame's palm-found hands, from their own points
            rect = self._state[s].palm_rect
            if hand_roi.usable(rect, w, h):
                take(self.landmarks.run(image_bgr, rect), "palm-tracked")
        lost = any(s in had and found[s] is None for s in unplaced)   # (after the palm-tracked regions)
        if all(found[s] is not None for s in unplaced) or not self._palm_due(lost):
            return filled
        self.palm_runs += 1
        before = len(filled)
        taken = [palm_mod.landmarks_rect(found[s].image, w, h) for s in SIDES if found[s] is not None]
        for rect, _score in self.palm.find(image_bgr):
            if any(palm_mod.rect_iou(t, rect) > PALM_OVERLAP_IOU for t in taken):
                continue  # a hand already found: do not read it again
            taken.append(rect)
            take(self.landmarks.run(image_bgr, rect), "palm")
            if all(found[s] is not None for s in unplaced):
                break
        self._palm_misses = 0 if len(filled) > before else self._palm_misses + 1
        return filled

    @staticmethod
    def _check_sides(found: dict[str, HandLandmarks | None], w: int, h: int) -> None:
        """Both sides' regions on one hand (crossed or hidden hands): keep the side its handedness says."""
        left, right = found["left"], found["right"]
        if left is None or right is None or not same_hand(left, right, w, h):
            return
        score = np.mean([0.5 if x.right_score is None else x.right_score for x in (left, right)])
        found["left" if score >= 0.5 else "right"] = None

"""The BlazePose GHUM 3D graph on onnxruntime: MediaPipe's PoseLandmarker (one person), IMAGE or VIDEO mode.

IMAGE mode: every frame runs detector → ROI → landmark model, independently.
VIDEO mode: the next frame's ROI comes from this frame's (unsmoothed) landmark rows 33 → 34 (hip
centre → scale point), as in MediaPipe's Tasks PoseLandmarker; the detector runs only when there is no
ROI or the landmark model's pose flag drops below 0.5. With ``smooth`` the output landmarks are
filtered (MediaPipe's video-mode One Euro + visibility low-pass). The legacy Solutions graph also
smoothed rows 33/34 before making the ROI; against MediaPipe's PoseLandmarker output on the shared
footage that raises the world error from 6.1 to 9.8 mm median, so the Tasks behaviour is the one kept.

Tracking is chaotic: a 0.001-px change of one ROI moves later frames' world landmarks by 5–10 mm
(the crops sample on a 1/32-px grid), so VIDEO mode can only match MediaPipe statistically; IMAGE mode
matches it to ~0.03 mm. Output frames: see :class:`core.landmarks.LandmarkFrame`.

Hands (``hands=True``): after the body, MediaPipe Holistic's hand path (:mod:`.hands`) seeded from the
body's output image rows fills ``left_hand`` / ``right_hand`` (the subject's own sides); where the body
cannot place a hand, palm detection (:mod:`.palm`) does. ``hands=False`` loads no hand model and
leaves the body's output exactly as it was.

Face (``face=True``): then MediaPipe Tasks' FaceLandmarker (:mod:`.face`, in this estimator's mode)
seeded with this frame's pose image rows fills ``face`` (478 points, 52 blend shape scores, the facial
transformation matrix); it may find a face in a frame without a person. ``face=False`` loads no face
model and changes nothing else.

Two at a time (CPU, ``threads`` left to the estimator, 2+ cores): the face landmark model runs beside
the body on last frame's face region (or the whole-frame face detection), and the two hands beside
each other, each on half the cores (:class:`runtime.Lanes`), while that is the faster schedule on
this machine now (:class:`runtime.ScheduleChooser`: not on a busy one); what each step computes is
unchanged.
"""
from __future__ import annotations

import time

import cv2
import numpy as np

from posebridge.core.landmarks import COUNT, LandmarkFrame
from posebridge.inference import detector as det_mod
from posebridge.inference import roi as roi_mod
from posebridge.inference.face import FaceLandmarker
from posebridge.inference.landmarker import PoseLandmarker
from posebridge.inference.models import BODY_MODELS, FACE_MODELS, ensure_models
from posebridge.inference.runtime import Lanes, ScheduleChooser, lane_threads, make_session, split_session
from posebridge.inference.smoothing import (ImageLandmarkSmoother, VisibilitySmoother, WorldLandmarkSmoother,
                                        to_ns)

POSE_PRESENCE_THRESHOLD = 0.5
AUX_HIP, AUX_SCALE = 33, 34


def _as_bgr(image: np.ndarray) -> np.ndarray:
    """H×W×3 uint8 BGR (grey and BGRA accepted). The frame stays BGR: only the small model crops are
    reordered to RGB (warping is per channel, so that is the same as converting the frame first)."""
    if not isinstance(image, np.ndarray) or image.dtype != np.uint8:
        raise ValueError("expected a uint8 image array (BGR)")
    if image.ndim == 3 and image.shape[2] == 3:
        return image
    if image.ndim == 2:
        return cv2.cvtColor(image, cv2.COLOR_GRAY2BGR)
    if image.ndim == 3 and image.shape[2] == 4:
        return cv2.cvtColor(image, cv2.COLOR_BGRA2BGR)
    raise ValueError(f"expected an H×W×3 BGR image, got shape {image.shape}")


class PoseEstimator:
    """BlazePose on onnxruntime, matching MediaPipe's PoseLandmarker (full model, one pose).

    mode: "video" (tracked, timestamps must increase) or "image" (independent frames).
    threads: intra-op threads per session, every model one after the other (None: onnxruntime's
    default, one per core, and on 2+ CPU cores the hands and face models two at a time on half the
    cores each, see the module docstring).
    provider: "cpu" (default), "cuda", "coreml", "directml", … where the installed onnxruntime has it.
    smooth: in video mode, filter the output landmarks (One Euro + visibility low-pass) like MediaPipe.
    hands: also track both hands (Holistic's hand graph + palm detection); False skips the hand models.
    face: also track the face (FaceLandmarker seeded from the pose); False skips the face models.
    """

    #: The hand models a ``hands=True`` estimator loads.
    HAND_KEYS = ("hand_landmark_full", "hand_recrop", "palm_detection_full")

    def __init__(self, mode: str = "video", threads: int | None = None, provider: str | None = "cpu",
                 smooth: bool = True, hands: bool = True, face: bool = True):
        mode = mode or "video"
        provider = provider or "cpu"
        if mode not in ("video", "image"):
            raise ValueError(f"mode must be 'video' or 'image', not {mode!r}")
        self.mode = mode
        self.smooth = smooth and mode == "video"
        # Never downloads: a missing model is one line naming `posebridge models install`.
        paths = ensure_models(keys=BODY_MODELS + (self.HAND_KEYS if hands else ()) + (FACE_MODELS if face else ()))
        lane = lane_threads(threads, provider) if hands or face else None
        #: The side-by-side runner (None: every model one after the other), on only while it is the
        #: faster schedule on this machine now (runtime.ScheduleChooser).
        self.lanes = Lanes(ScheduleChooser()) if lane is not None else None
        self.detector = det_mod.PoseDetector(make_session(paths["pose_detection"], provider, threads))
        self.landmarker = PoseLandmarker(make_session(paths["pose_landmark_full"], provider, threads))
        self._rect: roi_mod.Rect | None = None
        self.hands = self._hand_tracker(paths, mode, provider, threads, lane, self.lanes) if hands else None
        self.face = FaceLandmarker.from_cache(mode, provider=provider, threads=threads, lane_threads=lane) \
            if face else None
        self._vis = VisibilitySmoother(0.1)
        self._image = ImageLandmarkSmoother(0.05, 80.0, 1.0)
        self._world = WorldLandmarkSmoother(0.1, 40.0, 1.0)
        #: What the last call did: "detector", "tracked" or "none" (for benchmarks and tests).
        self.last_path = "none"

    @staticmethod
    def _hand_tracker(paths, mode: str, provider: str, threads: int | None, lane: int | None,
                      lanes: Lanes | None):
        from posebridge.inference import hand_roi
        from posebridge.inference.hand_landmarker import HandLandmarkModel
        from posebridge.inference.hands import HandTracker
        from posebridge.inference.palm import PalmHandFinder
        # Both sides at once when `lanes` is given (each on its lane session), one after the other on
        # all the cores otherwise, and always so for a side alone and for palm detection.
        landmarks = HandLandmarkModel(split_session(paths["hand_landmark_full"], provider, threads, lane))
        recrop = hand_roi.HandRecropModel(split_session(paths["hand_recrop"], provider, threads, lane))
        palm = PalmHandFinder(make_session(paths["palm_detection_full"], provider, threads))
        return HandTracker(landmarks, recrop, mode=mode, palm=palm, lanes=lanes)

    def reset(self) -> None:
        """Forget the tracked ROI, hands and filter state (next frame runs the detector)."""
        self._reset_body()
        if self.hands is not None:
            self.hands.reset()
        if self.face is not None:
            self.face.reset()

    def _reset_body(self) -> None:
        self._rect = None
        for f in (self._vis, self._image, self._world):
            f.reset()

    def _body(self, bgr: np.ndarray, t: float) -> tuple[np.ndarray, np.ndarray] | None:
        """This frame's body (image rows, world rows; smoothed in VIDEO mode), or None when no person
        was found (the body's tracking is then forgotten)."""
        h, w = bgr.shape[:2]
        rect = self._rect if self.mode == "video" else None
        self.last_path = "tracked"
        if rect is None:
            self.last_path = "detector"
            det = self.detector.detect(bgr)
            if det is None:
                self._reset_body()
                return None
            rect = det_mod.detection_to_rect(det, w, h)
        res = self.landmarker.run(bgr, rect)
        if res.presence < POSE_PRESENCE_THRESHOLD:
            self._reset_body()
            return None
        image, world = res.image, res.world
        if self.mode == "video":
            nxt = roi_mod.rect_from_alignment_points(image[AUX_HIP, :2], image[AUX_SCALE, :2], w, h)
            self._rect = nxt = roi_mod.transform_rect(nxt, w, h)
            if self.smooth:
                t_ns = to_ns(t)
                # MediaPipe scales the image filter by the next frame's ROI (mean side, px).
                roi_scale = (nxt.width * w + nxt.height * h) / 2.0
                image = self._image.apply(t_ns, self._vis.apply(image[:COUNT]), w, h, roi_scale)
                world = self._world.apply(t_ns, world[:COUNT])
                world[:, 3] = image[:, 3]  # the smoothed visibility, as MediaPipe copies it
        return image, world

    def process(self, image_bgr: np.ndarray, t: float) -> LandmarkFrame:
        """One frame → world (33, 5) and image (33, 5) rows, both None when no person was found, and
        with hands the subject's ``left_hand`` / ``right_hand`` (None each when not found; palm
        detection may find hands in a frame without a person).

        ``t``: seconds; in video mode it must increase from call to call (filters use the rate).
        """
        if self.lanes is None:
            return self._process(image_bgr, t)
        start = time.perf_counter()
        self.lanes.begin_frame()
        try:
            return self._process(image_bgr, t)
        finally:
            self.lanes.end_frame(time.perf_counter() - start)

    def _process(self, image_bgr: np.ndarray, t: float) -> LandmarkFrame:
        bgr = _as_bgr(image_bgr)
        h, w = bgr.shape[:2]
        ahead = None
        if self.face is not None and self.lanes is not None and self.lanes.active:
            # The face's first step needs no pose: its landmark model runs beside the body's.
            body, ahead = self.lanes.side_by_side(lambda: self._body(bgr, t), lambda: self.face.prefetch(bgr))
        else:
            body = self._body(bgr, t)
        image, world = body if body is not None else (None, None)
        faces = []
        # FaceLandmarker, seeded with the pose's face points where its own detector finds no face.
        face_step = (lambda: faces.append(self.face.process(bgr, t, pose_image=image, ahead=ahead).face)) \
            if self.face is not None else None
        left = right = None
        if self.hands is not None:
            # Holistic seeds the hands from the pose it outputs (smoothed in VIDEO mode); with no
            # person, palm detection may still find hands. With its landmarks read ahead, the face's
            # step is short and runs beside the hands; without, it runs after them on all the cores
            # (the three side by side would leave one core idle while the last one finishes).
            short = ahead is not None and ahead.rect is not None
            left, right = self.hands.process(bgr, image, beside=face_step if short else None)
            if not short and face_step is not None:
                face_step()
        elif face_step is not None:
            face_step()
        face = faces[0] if faces else None
        if image is not None:
            image, world = np.ascontiguousarray(image[:COUNT]), np.ascontiguousarray(world[:COUNT])
        # (the size also without a person: a landmark journal's header takes its first frame's; it is
        # also the solver's camera model, its aspect ratio)
        return LandmarkFrame(float(t), world, image, image_size=(int(w), int(h)),
                             left_hand=left, right_hand=right, face=face)

    def close(self) -> None:
        """Release the sessions (and the side-by-side worker thread)."""
        if self.lanes is not None:
            self.lanes.close()
            self.lanes = None
        self.detector = None
        self.landmarker = None
        self.hands = None
        self.face = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

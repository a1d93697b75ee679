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
"""
from __future__ import annotations

import cv2
import numpy as np

from posebridge.core.landmarks import COUNT, LandmarkFrame
from posebridge.inference import detector as det_mod
from posebridge.inference import roi as roi_mod
from posebridge.inference.face import FaceLandmarker
from posebridge.inference.landmarker import PoseLandmarker
from posebridge.inference.models import BODY_MODELS, FACE_MODELS, ensure_models
from posebridge.inference.runtime import make_session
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
    threads: intra-op threads per session (None: onnxruntime's default, one per core).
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
        self.detector = det_mod.PoseDetector(make_session(paths["pose_detection"], provider, threads))
        self.landmarker = PoseLandmarker(make_session(paths["pose_landmark_full"], provider, threads))
        self._rect: roi_mod.Rect | None = None
        self.hands = self._hand_tracker(paths, mode, provider, threads) if hands else None
        self.face = FaceLandmarker.from_cache(mode, provider=provider, threads=threads) if face else None
        self._vis = VisibilitySmoother(0.1)
        self._image = ImageLandmarkSmoother(0.05, 80.0, 1.0)
        self._world = WorldLandmarkSmoother(0.1, 40.0, 1.0)
        #: What the last call did: "detector", "tracked" or "none" (for benchmarks and tests).
        self.last_path = "none"

    @staticmethod
    def _hand_tracker(paths, mode: str, provider: str, threads: int | None):
        from posebridge.inference import hand_roi
        from posebridge.inference.hand_landmarker import HandLandmarkModel
        from posebridge.inference.hands import HandTracker
        from posebridge.inference.palm import PalmHandFinder
        # One side after the other, each session on all the cores (onnxruntime's parallel loops), not the
        # two sides at once on one core each in a thread pool: on this shared 2-core machine, interleaved
        # in one process, the pool gave 44 vs 46 ms per frame at load average 2.5 but 103-124 vs 73-74 ms
        # at load 6 (a side whose thread is descheduled holds the frame up; onnxruntime's loops let the
        # calling thread take the work over), and it adds threads that compete with the pipeline's.
        landmarks = HandLandmarkModel(make_session(paths["hand_landmark_full"], provider, threads))
        recrop = hand_roi.HandRecropModel(make_session(paths["hand_recrop"], provider, threads))
        palm = PalmHandFinder(make_session(paths["palm_detection_full"], provider, threads))
        return HandTracker(landmarks, recrop, mode=mode, palm=palm)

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

    def _no_person(self, bgr: np.ndarray, t: float) -> LandmarkFrame:
        """No body this frame: forget the body's tracking; palm detection may still find hands."""
        self._reset_body()
        left = right = face = None
        if self.hands is not None:
            left, right = self.hands.process(bgr, None)
        if self.face is not None:
            face = self.face.process(bgr, t, pose_image=None).face
        h, w = bgr.shape[:2]
        # (the size also without a person: a landmark journal's header takes its first frame's)
        return LandmarkFrame(float(t), None, None, image_size=(int(w), int(h)),
                             left_hand=left, right_hand=right, face=face)

    def process(self, image_bgr: np.ndarray, t: float) -> LandmarkFrame:
        """One frame → world (33, 5) and image (33, 5) rows, both None when no person was found, and
        with hands the subject's ``left_hand`` / ``right_hand`` (None each when not found; palm
        detection may find hands in a frame without a person).

        ``t``: seconds; in video mode it must increase from call to call (filters use the rate).
        """
        bgr = _as_bgr(image_bgr)
        h, w = bgr.shape[:2]
        rect = self._rect if self.mode == "video" else None
        self.last_path = "tracked"
        if rect is None:
            self.last_path = "detector"
            det = self.detector.detect(bgr)
            if det is None:
                return self._no_person(bgr, t)
            rect = det_mod.detection_to_rect(det, w, h)
        res = self.landmarker.run(bgr, rect)
        if res.presence < POSE_PRESENCE_THRESHOLD:
            return self._no_person(bgr, t)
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
        left = right = None
        if self.hands is not None:
            # Holistic seeds the hands from the pose it outputs (smoothed in VIDEO mode).
            left, right = self.hands.process(bgr, image)
        # FaceLandmarker, seeded with the pose's face points where its own detector finds no face.
        face = self.face.process(bgr, t, pose_image=image).face if self.face is not None else None
        return LandmarkFrame(float(t), np.ascontiguousarray(world[:COUNT]), np.ascontiguousarray(image[:COUNT]),
                             image_size=(int(w), int(h)),     # (the solver's camera model: its aspect ratio)
                             left_hand=left, right_hand=right, face=face)

    def close(self) -> None:
        """Release the sessions."""
        self.detector = None
        self.landmarker = None
        self.hands = None
        self.face = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

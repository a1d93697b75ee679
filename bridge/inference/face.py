"""MediaPipe Tasks' FaceLandmarker on our ONNX models: face detection, 478 landmarks, 52 blend shapes, head pose.

The steps follow mediapipe 0.10.21's ``face_detector_graph.cc``, ``face_landmarker_graph.cc``,
``face_landmarks_detector_graph.cc``, ``face_blendshapes_graph.cc`` and the face geometry pipeline
(:mod:`bridge.inference.face_geometry`), with FaceLandmarker's defaults (``num_faces`` 1, every
confidence 0.5):

- **Detector** (``face_detector``, BlazeFace short range): the whole frame letterboxed to 128×128 RGB
  in [−1, 1] (zero border); 896 SSD anchors (4 layers, strides 8/16/16/16, fixed size); 16 values per
  box (box, then 6 keypoints); score ≥ 0.5; weighted NMS at IoU 0.3; the best face. Its region:
  the box, rotated so keypoint 0 → 1 (the eyes) is level, ×1.5 (not squared).
- **Landmarks** (``face_landmarks_detector``): that region letterboxed to 256×256 RGB in [0, 1], the
  frame's edge pixels replicated where the region leaves it (a zero border instead moved the points
  of faces at the frame's edge or turned 25° by 0.2–0.7 px median against Tasks' own); 478 ×
  (x, y, z) in crop pixels → frame-normalised (z ÷ 256, then × the region's width: x units);
  presence = sigmoid(logit) ≥ 0.5. The next frame's region: the landmarks' box, rotated so
  landmark 33 → 263 (the outer eye corners) is level, squared on its long side, ×1.5.
- **VIDEO mode**: the detector runs only while no face is tracked; the landmarks go through
  FaceLandmarker's One Euro filter (min cutoff 0.05, β 80, derivative cutoff 1, in pixels, scaled
  by the landmarks' own size), reset when the face is lost. IMAGE mode: every frame alone, no filter.
- **Blend shapes** (``face_blendshapes``): x, y in frame pixels of the 146 landmarks of
  :data:`BLENDSHAPE_SUBSET` (of the filtered landmarks in VIDEO mode) → 52 scores.
- **Head pose**: :class:`face_geometry.FaceGeometry` on the (filtered) 468 mesh points.
- **The body's help** (not FaceLandmarker's; only when ``process`` is given the pose's image points):
  where the whole-frame detector finds no face (a full body in the frame leaves the face too small
  for it), the detector runs on the region the pose's face points give, as MediaPipe's Holistic
  does (their box levelled by points 5 → 2, squared, ×3); in VIDEO mode a tracked region that
  strays from the pose's face or loses the face is replaced on the same frame. On pose_squats this
  finds the face on 64 of 65 frames (FaceLandmarker: none), within 1.1 px median of Holistic's mesh.

Coordinates: regions are :class:`roi.Rect` (frame-normalised, rotation clockwise on screen);
results are :class:`core.face_landmarks.FaceLandmarks`.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

from posebridge.core.face_landmarks import BLENDSHAPE_COUNT, COUNT, FaceLandmarks
from posebridge.inference import detector as det_mod
from posebridge.inference import roi as roi_mod
from posebridge.inference.face_geometry import FaceGeometry
from posebridge.inference.roi import Rect
from posebridge.inference.smoothing import ImageLandmarkSmoother, to_ns

DETECTOR_SIZE = 128
DETECTOR_KEYPOINTS = 6
DETECTOR_STRIDES = (8, 16, 16, 16)
NMS_IOU = 0.3
#: FaceDetectorGraph's RectTransformation of a detection's box (no square, no shift).
DETECTION_SCALE = 1.5
LANDMARKS_SIZE = 256
#: SingleFaceLandmarksDetectorGraph's next-frame region: landmarks 33 → 263 level, square long, ×1.5.
EYE_OUTER_RIGHT, EYE_OUTER_LEFT = 33, 263
TRACK_SCALE = 1.5
#: FaceLandmarkerOptions' defaults.
MIN_FACE_DETECTION_CONFIDENCE = 0.5
MIN_FACE_PRESENCE_CONFIDENCE = 0.5
#: FaceLandmarker's landmark filter in VIDEO mode (ConfigureLandmarksSmoothingCalculator).
SMOOTH_MIN_CUTOFF, SMOOTH_BETA, SMOOTH_DERIVATE_CUTOFF = 0.05, 80.0, 1.0
#: face_blendshapes_graph.cc's kLandmarksSubsetIdxs: the model's 146 input points, in its order.
BLENDSHAPE_SUBSET: tuple[int, ...] = (
    0, 1, 4, 5, 6, 7, 8, 10, 13, 14, 17, 21, 33, 37, 39, 40, 46, 52, 53, 54, 55, 58, 61, 63, 65, 66, 67, 70, 78,
    80, 81, 82, 84, 87, 88, 91, 93, 95, 103, 105, 107, 109, 127, 132, 133, 136, 144, 145, 146, 148, 149, 150,
    152, 153, 154, 155, 157, 158, 159, 160, 161, 162, 163, 168, 172, 173, 176, 178, 181, 185, 191, 195, 197,
    234, 246, 249, 251, 263, 267, 269, 270, 276, 282, 283, 284, 285, 288, 291, 293, 295, 296, 297, 300, 308,
    310, 311, 312, 314, 317, 318, 321, 323, 324, 332, 334, 336, 338, 356, 361, 362, 365, 373, 374, 375, 377,
    378, 379, 380, 381, 382, 384, 385, 386, 387, 388, 389, 390, 397, 398, 400, 402, 405, 409, 415, 454, 466,
    468, 469, 470, 471, 472, 473, 474, 475, 476, 477)

_F = np.float32


def _sigmoid(x: float) -> float:
    x = max(-100.0, min(100.0, float(x)))
    return 1.0 / (1.0 + math.exp(-x))


def _output(session, last_dim: int, what: str) -> str:
    for o in session.get_outputs():
        if o.shape and o.shape[-1] == last_dim:
            return o.name
    raise ValueError(f"not a {what} model: outputs {[(o.name, o.shape) for o in session.get_outputs()]}")


class FaceDetector:
    """``face_detector`` on a whole BGR frame: the faces above the score threshold after NMS, best first."""

    def __init__(self, session, min_score: float = MIN_FACE_DETECTION_CONFIDENCE):
        self.session = session
        self.min_score = float(min_score)
        self.input_name = session.get_inputs()[0].name
        self.anchors = det_mod.ssd_anchors(DETECTOR_SIZE, strides=DETECTOR_STRIDES)
        if len(self.anchors) != 896:  # a mismatch would decode boxes against the wrong cells
            raise AssertionError("face detector anchors")
        self.box_name = _output(session, 4 + 2 * DETECTOR_KEYPOINTS, "face detector")
        self.score_name = _output(session, 1, "face detector")

    def tensor(self, image_bgr: np.ndarray, region: Rect | None = None
               ) -> tuple[np.ndarray, tuple[float, float, float, float]]:
        """Letterboxed 1×128×128×3 RGB input in [−1, 1] (zero border) of the whole frame, or of
        ``region`` (a rotated frame-normalised rect), and its padding fractions."""
        h, w = image_bgr.shape[:2]
        roi, pad = roi_mod.pad_roi(roi_mod.to_pixels(region or roi_mod.FULL_IMAGE, w, h), DETECTOR_SIZE,
                                   DETECTOR_SIZE)
        img = roi_mod.crop(image_bgr, roi, DETECTOR_SIZE, DETECTOR_SIZE, cv2.BORDER_CONSTANT)
        return roi_mod.rgb_tensor(img, scale=2.0 / 255.0, offset=1.0), pad

    def detect(self, image_bgr: np.ndarray, region: Rect | None = None) -> list[det_mod.Detection]:
        """Faces in a BGR frame (or in ``region`` of it), best first: box and 6 keypoints normalised
        to the frame (a region's detections are projected back: keypoints through its rotation, the
        box as the axis-aligned box of its projected corners, as DetectionProjectionCalculator does)."""
        x, pad = self.tensor(image_bgr, region)
        raw_boxes, raw_scores = self.session.run([self.box_name, self.score_name], {self.input_name: x})
        scores, boxes, kps = det_mod.decode(raw_boxes, raw_scores, self.anchors, threshold=self.min_score,
                                            input_size=DETECTOR_SIZE, num_keypoints=DETECTOR_KEYPOINTS)
        if scores.size == 0:
            return []
        found = det_mod.weighted_nms(scores, boxes, kps, iou_threshold=NMS_IOU, max_detections=len(scores))
        out = []
        for d in found:
            kp = roi_mod.remove_letterbox(np.asarray(d.keypoints, dtype=np.float64), pad)
            corners = roi_mod.remove_letterbox(np.array([[d.box[0], d.box[1]], [d.box[2], d.box[1]],
                                                         [d.box[2], d.box[3]], [d.box[0], d.box[3]]], float), pad)
            if region is not None:
                kp = roi_mod.project(kp, region)
                corners = roi_mod.project(corners, region)
            box = np.array([corners[:, 0].min(), corners[:, 1].min(), corners[:, 0].max(), corners[:, 1].max()])
            out.append(det_mod.Detection(d.score, box, kp))
        return out


def _level_rect(x0: float, y0: float, x1: float, y1: float, p0, p1, image_w: int, image_h: int) -> Rect:
    """DetectionsToRects (normalised): the box (x0, y0)–(x1, y1), rotated so ``p0`` → ``p1`` is level
    (target angle 0; in pixels)."""
    dx = (p1[0] - p0[0]) * image_w
    dy = (p1[1] - p0[1]) * image_h
    rotation = roi_mod.normalize_radians(0.0 - math.atan2(-dy, dx))
    return Rect((x0 + x1) / 2, (y0 + y1) / 2, x1 - x0, y1 - y0, rotation)


def detection_rect(det: det_mod.Detection, image_w: int, image_h: int) -> Rect:
    """The landmark region of a detected face: its box levelled by the eyes (keypoints 0 → 1), ×1.5."""
    x0, y0, x1, y1 = (float(_F(v)) for v in det.box)
    r = _level_rect(x0, y0, x1, y1, det.keypoints[0], det.keypoints[1], image_w, image_h)
    return roi_mod.rect_transformation(r, image_w, image_h, scale_x=DETECTION_SCALE, scale_y=DETECTION_SCALE)


def landmarks_rect(image_points: np.ndarray, image_w: int, image_h: int) -> Rect:
    """The next frame's region of a tracked face: LandmarksToDetection (the points' box), levelled by
    landmarks 33 → 263, squared on its long side, ×1.5. ``image_points``: (478, ≥2) frame-normalised."""
    p = np.asarray(image_points, dtype=np.float64)
    x0, y0 = p[:, 0].min(), p[:, 1].min()
    x1, y1 = p[:, 0].max(), p[:, 1].max()
    r = _level_rect(x0, y0, x1, y1, p[EYE_OUTER_RIGHT], p[EYE_OUTER_LEFT], image_w, image_h)
    return roi_mod.rect_transformation(r, image_w, image_h, scale_x=TRACK_SCALE, scale_y=TRACK_SCALE,
                                       square_long=True)


#: Holistic's face region from the pose (face_landmarks_from_pose_to_recrop_roi.pbtxt): the box of
#: pose landmarks 0–10, levelled by 5 → 2 (the eyes' outer points), squared on its long side, ×3.
POSE_FACE_POINTS = 11
POSE_EYE_RIGHT_OUTER, POSE_EYE_LEFT_OUTER = 5, 2
POSE_FACE_SCALE = 3.0


def pose_face_rect(pose_image: np.ndarray, image_w: int, image_h: int) -> Rect | None:
    """The region to look for the face in, from the body's image landmarks (``(≥11, ≥2)``
    frame-normalised, BlazePose order: 0 nose … 10 mouth right), or None when they are not finite."""
    p = np.asarray(pose_image, dtype=np.float64)[:POSE_FACE_POINTS, :2]
    if p.shape != (POSE_FACE_POINTS, 2) or not np.isfinite(p).all():
        return None
    r = _level_rect(p[:, 0].min(), p[:, 1].min(), p[:, 0].max(), p[:, 1].max(), p[POSE_EYE_RIGHT_OUTER],
                    p[POSE_EYE_LEFT_OUTER], image_w, image_h)
    r = roi_mod.rect_transformation(r, image_w, image_h, scale_x=POSE_FACE_SCALE, scale_y=POSE_FACE_SCALE,
                                    square_long=True)
    return r if usable(r) else None


#: VIDEO mode with the pose at hand: a tracked region whose centre is farther than this fraction of
#: its side from the pose's face centre (the mean of its points 0–10) no longer follows the face
#: (fast motion at a low frame rate); the face is looked for afresh. Holistic's RoiTracking uses
#: 0.1 of the region for the same decision; the pose's face centre sits a little off the mesh
#: box's centre, hence more here.
POSE_TRACK_MAX_SHIFT = 0.15


def follows_pose(rect: Rect, pose_image: np.ndarray, image_w: int, image_h: int) -> bool:
    """Whether a tracked face region still sits on the face the pose sees (see POSE_TRACK_MAX_SHIFT)."""
    p = np.asarray(pose_image, dtype=np.float64)[:POSE_FACE_POINTS, :2]
    if p.shape != (POSE_FACE_POINTS, 2) or not np.isfinite(p).all():
        return True  # nothing to check against
    cx, cy = p[:, 0].mean() * image_w, p[:, 1].mean() * image_h
    side = max(rect.width * image_w, rect.height * image_h)
    return math.hypot(cx - rect.x_center * image_w, cy - rect.y_center * image_h) <= POSE_TRACK_MAX_SHIFT * side


def usable(r: Rect) -> bool:
    """Whether a region can be cropped: finite, with a positive size."""
    vals = (r.x_center, r.y_center, r.width, r.height, r.rotation)
    return all(math.isfinite(v) for v in vals) and r.width > 0 and r.height > 0


class FaceLandmarksModel:
    """``face_landmarks_detector`` on a region of a BGR frame: 478 frame-normalised points and presence."""

    def __init__(self, session, border: int = cv2.BORDER_REPLICATE):
        self.session = session
        self.border = border
        self.input_name = session.get_inputs()[0].name
        self.points_name = _output(session, 3 * COUNT, "face landmarks")
        # The presence logit is the (1, 1, 1, 1) output; Identity_2 (1, 1) is not read by FaceLandmarker.
        pres = [o.name for o in session.get_outputs() if len(o.shape) == 4 and o.shape[-1] == 1]
        if not pres:
            raise ValueError("face landmarks model has no presence output")
        self.presence_name = pres[0]

    def tensor(self, image_bgr: np.ndarray, rect: Rect) -> tuple[np.ndarray, tuple[float, float, float, float]]:
        """The 1×256×256×3 RGB crop in [0, 1] and its letterbox padding."""
        h, w = image_bgr.shape[:2]
        roi, pad = roi_mod.pad_roi(roi_mod.to_pixels(rect, w, h), LANDMARKS_SIZE, LANDMARKS_SIZE)
        return roi_mod.rgb_tensor(roi_mod.crop(image_bgr, roi, LANDMARKS_SIZE, LANDMARKS_SIZE, self.border)), pad

    def run(self, image_bgr: np.ndarray, rect: Rect) -> tuple[np.ndarray, float]:
        """(478 × 3 frame-normalised points, presence probability) on ``rect``, whatever the presence."""
        x, pad = self.tensor(image_bgr, rect)
        raw, logit = self.session.run([self.points_name, self.presence_name], {self.input_name: x})
        pts = raw.reshape(COUNT, 3).astype(np.float64) / LANDMARKS_SIZE
        pts = roi_mod.project(roi_mod.remove_letterbox(pts, pad), rect)
        return pts, _sigmoid(np.asarray(logit).reshape(-1)[0])


class BlendshapeModel:
    """``face_blendshapes``: 52 scores from the 146 subset landmarks in frame pixels."""

    def __init__(self, session):
        self.session = session
        self.input_name = session.get_inputs()[0].name
        self.output_name = session.get_outputs()[0].name
        self._subset = np.array(BLENDSHAPE_SUBSET)

    def run(self, image_points: np.ndarray, image_w: int, image_h: int) -> np.ndarray:
        xy = np.asarray(image_points, dtype=np.float64)[self._subset, :2] * (image_w, image_h)
        (scores,) = self.session.run([self.output_name], {self.input_name: xy.astype(np.float32)[None]})
        out = np.asarray(scores, dtype=np.float64).reshape(-1)
        if out.shape != (BLENDSHAPE_COUNT,):
            raise ValueError(f"blend shape model gave {out.shape}, expected ({BLENDSHAPE_COUNT},)")
        return out


@dataclass
class FaceAhead:
    """A frame's first face step, computed ahead of :meth:`FaceLandmarker.process` (beside the body,
    whose output it does not need): the detections it would start from, and the landmark model's
    output on the region it would most likely use. ``process`` takes what it would have computed
    the same way and computes the rest, so the results are the same with or without it."""

    whole: list | None = None      # the whole-frame detector's faces (None: it did not run)
    searched: list | None = None   # the faces in last frame's pose face region (None: not looked)
    rect: Rect | None = None       # the region the landmark model ran on (None: it did not run)
    points: np.ndarray | None = None
    presence: float = 0.0


@dataclass
class FaceResult:
    """One frame's face (None when none was found) and the regions behind it."""

    face: FaceLandmarks | None
    rect: Rect | None = None       # the region the landmark model ran on
    next_rect: Rect | None = None  # the region its landmarks give for the next frame
    detected: bool = False         # the detector ran on this frame


class FaceLandmarker:
    """MediaPipe Tasks' FaceLandmarker (one face) on our ONNX sessions; see the module docstring.

    ``process(image_bgr, t)`` → :class:`FaceResult`. ``t`` (seconds, increasing) drives VIDEO mode's
    filter, as Tasks' timestamps do. ``blendshapes`` / ``geometry``: compute those too (a
    :class:`FaceGeometry`, or None to leave the matrix out).
    """

    def __init__(self, detector_session, landmarks_session, blendshapes_session=None,
                 geometry: FaceGeometry | None = None, mode: str = "image",
                 min_detection: float = MIN_FACE_DETECTION_CONFIDENCE,
                 min_presence: float = MIN_FACE_PRESENCE_CONFIDENCE, border: int = cv2.BORDER_REPLICATE):
        if mode not in ("image", "video"):
            raise ValueError(f"mode must be 'image' or 'video', not {mode!r}")
        self.detector = FaceDetector(detector_session, min_detection)
        self.landmarks = FaceLandmarksModel(landmarks_session, border)
        self.blendshapes = BlendshapeModel(blendshapes_session) if blendshapes_session is not None else None
        self.geometry = geometry
        self.mode = mode
        self.min_presence = float(min_presence)
        self.detector_runs = 0
        self.seeded_runs = 0  # detector runs on the pose's face region (after the whole frame found none)
        self._prev: Rect | None = None
        #: The last tracked region was replaced because it strayed from the pose's face or lost it.
        self._strayed = False
        #: VIDEO mode: last frame's pose face region (:func:`pose_face_rect`), where a face that
        #: strays from its tracked region is looked for first.
        self._search: Rect | None = None
        #: Frames whose landmarks came from a :class:`FaceAhead` (benchmarks and tests).
        self.ahead_used = 0
        self._smoother = ImageLandmarkSmoother(SMOOTH_MIN_CUTOFF, SMOOTH_BETA, SMOOTH_DERIVATE_CUTOFF)

    @classmethod
    def from_cache(cls, mode: str = "image", directory: Path | None = None, provider: str = "cpu",
                   threads: int | None = None, lane_threads: int | None = None, **kw) -> "FaceLandmarker":
        """Built from the installed models (ModelsUnavailable, one line, when they are not).
        ``lane_threads``: also sessions of that many threads for :meth:`prefetch` run beside another
        model (``runtime.split_session``)."""
        from posebridge.inference import models
        from posebridge.inference.runtime import split_session

        paths = models.ensure_models(directory, keys=models.FACE_MODELS)
        geometry = FaceGeometry.from_file(models.face_geometry_path(directory))
        s = {k: split_session(p, provider, threads, lane_threads if k != "face_blendshapes" else None)
             for k, p in paths.items()}
        return cls(s["face_detector"], s["face_landmarks_detector"], s["face_blendshapes"], geometry, mode, **kw)

    def reset(self) -> None:
        """Forget the tracked face (the next VIDEO frame starts with the detector)."""
        self._prev = self._search = None
        self._strayed = False
        self._smoother.reset()

    def _lost(self) -> None:
        self._prev = None
        self._smoother.reset()  # LandmarksSmoothingCalculator resets on a frame without landmarks

    def _detect(self, image_bgr: np.ndarray, pose_image: np.ndarray | None, whole: list | None = None,
                pose_first: bool = False) -> Rect | None:
        """The region of a newly detected face, or None. ``whole``: the whole-frame detector's faces
        when they were found ahead (:class:`FaceAhead`). ``pose_first``: look where the pose puts the
        face before looking in the whole frame (a tracked face that strayed from the pose: the face
        is where the pose is, and the whole-frame look is wasted where the face is small)."""
        h, w = image_bgr.shape[:2]
        self.detector_runs += 1
        region = pose_face_rect(pose_image, w, h) if pose_image is not None else None
        dets: list = []
        if pose_first and region is not None and whole is None:
            self.seeded_runs += 1
            dets = self.detector.detect(image_bgr, region)
            region = None   # (not looked at twice)
        if not dets:
            dets = self.detector.detect(image_bgr) if whole is None else whole
        if not dets and region is not None:
            # A face too small for the whole-frame detector (a full body in the frame): look where
            # the pose puts it, as Holistic does, in a region 3× the pose's face points.
            self.seeded_runs += 1
            dets = self.detector.detect(image_bgr, region)
        return detection_rect(dets[0], w, h) if dets else None

    def _searched(self, image_bgr: np.ndarray, region: Rect, ahead: FaceAhead | None) -> Rect | None:
        """The region of the face found in ``region`` (last frame's pose face region; the faces
        found ahead when ``ahead`` looked there), or None."""
        h, w = image_bgr.shape[:2]
        self.detector_runs += 1
        self.seeded_runs += 1
        dets = ahead.searched if ahead is not None and ahead.searched is not None \
            else self.detector.detect(image_bgr, region)
        rect = detection_rect(dets[0], w, h) if dets else None
        return rect if rect is not None and usable(rect) else None

    @staticmethod
    def _check_frame(image_bgr: np.ndarray) -> None:
        if image_bgr.ndim != 3 or image_bgr.shape[2] != 3 or image_bgr.dtype != np.uint8:
            raise ValueError(f"expected an H×W×3 uint8 BGR frame, got {image_bgr.dtype} {image_bgr.shape}")

    def prefetch(self, image_bgr: np.ndarray) -> FaceAhead:
        """This frame's first step, which needs no pose (see :class:`FaceAhead`): in VIDEO mode the
        landmark model on the tracked region — or, while the face keeps straying from it (fast
        motion, a low frame rate), the detector in last frame's pose face region and the landmark
        model on what it finds; without a tracked region (and in IMAGE mode) the whole-frame
        detection and the landmark model on its region. Reads the tracking state and changes
        nothing, so it may run beside the body."""
        self._check_frame(image_bgr)
        h, w = image_bgr.shape[:2]
        whole = searched = None
        rect = self._prev if self.mode == "video" else None
        if rect is not None and self._strayed and self._search is not None:
            searched = self.detector.detect(image_bgr, self._search)
            rect = detection_rect(searched[0], w, h) if searched else None
        elif rect is None:
            whole = self.detector.detect(image_bgr)
            rect = detection_rect(whole[0], w, h) if whole else None
        if rect is None or not usable(rect):
            return FaceAhead(whole, searched)
        pts, presence = self.landmarks.run(image_bgr, rect)
        return FaceAhead(whole, searched, rect, pts, presence)

    def _landmarks_on(self, image_bgr: np.ndarray, rect: Rect, ahead: FaceAhead | None):
        if ahead is not None and ahead.rect is not None and ahead.rect == rect:
            self.ahead_used += 1
            return ahead.points, ahead.presence
        return self.landmarks.run(image_bgr, rect)

    def process(self, image_bgr: np.ndarray, t: float | None = None,
                pose_image: np.ndarray | None = None, ahead: FaceAhead | None = None) -> FaceResult:
        """The face in one BGR frame (never mirrored), or a FaceResult with ``face`` None.

        ``pose_image``: the body's image landmarks on this frame (``(33, ≥2)`` frame-normalised,
        BlazePose order), optional. When the whole-frame detector finds no face, it runs again on
        the region the pose's face points give (:func:`pose_face_rect`); in VIDEO mode a tracked
        region that strays from the pose's face (:func:`follows_pose`) or loses the face is replaced
        by a fresh detection on the same frame: first in last frame's pose face region (which the
        face rarely leaves in one frame, and which :meth:`prefetch` can search beside the body),
        then in this frame's. Without it, and wherever the whole-frame detector finds the face,
        results are FaceLandmarker's own.

        ``ahead``: this frame's :meth:`prefetch`, made before this call and after the previous one;
        what it computed is used instead of being computed again (the results are the same).
        """
        self._check_frame(image_bgr)
        if self.mode == "video" and t is None:
            raise ValueError("VIDEO mode needs each frame's time t (seconds)")
        h, w = image_bgr.shape[:2]
        search = self._search
        if self.mode == "video":
            self._search = pose_face_rect(pose_image, w, h) if pose_image is not None else None
        rect = self._prev if self.mode == "video" else None
        strayed = detected = False
        if rect is not None and pose_image is not None and not follows_pose(rect, pose_image, w, h):
            rect, strayed = None, True
            self._smoother.reset()
            if search is not None:   # (a face found there is on this frame: no pose check needed)
                rect = self._searched(image_bgr, search, ahead)
                detected = rect is not None
        self._strayed = strayed
        if rect is None:
            detected = True
            rect = self._detect(image_bgr, pose_image, ahead.whole if ahead is not None else None, strayed)
            if rect is not None and not usable(rect):
                rect = None
        if rect is None:
            self._lost()
            return FaceResult(None, detected=detected)
        pts, presence = self._landmarks_on(image_bgr, rect, ahead)
        if presence < self.min_presence and not detected and pose_image is not None:
            # The tracked region lost the face (fast motion); with the pose at hand, look again on
            # this same frame rather than dropping it (FaceLandmarker alone would drop it).
            detected = self._strayed = True
            self._smoother.reset()  # as after a lost frame: the filter must not pull towards the old place
            retry = self._detect(image_bgr, pose_image, pose_first=True)
            if retry is not None and usable(retry):
                rect = retry
                pts, presence = self.landmarks.run(image_bgr, rect)
        if presence < self.min_presence:
            self._lost()
            return FaceResult(None, rect, detected=detected)
        next_rect = landmarks_rect(pts, w, h)
        if self.mode == "video":
            self._prev = next_rect if usable(next_rect) else None
            pts = self._smoother.apply(to_ns(t), pts, w, h)
        scores = self.blendshapes.run(pts, w, h) if self.blendshapes is not None else None
        matrix = self.geometry.matrix(pts, w, h) if self.geometry is not None else None
        face = FaceLandmarks(image=np.ascontiguousarray(pts), blendshapes=scores, matrix=matrix,
                             presence=presence)
        return FaceResult(face, rect, next_rect, detected)

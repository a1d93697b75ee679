"""BlazePose person detector: letterbox, SSD anchors, box decoding, weighted NMS (MediaPipe's constants).

Coordinates: boxes and keypoints come out normalized to the input image (x right, y down, [0, 1]).
Keypoints: 0 mid-hip, 1 full-body size/rotation point, 2 mid-shoulder, 3 upper-body point.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import cv2
import numpy as np

from posebridge.inference import roi as roi_mod

INPUT_SIZE = 224
NUM_KEYPOINTS = 4
SCORE_THRESHOLD = 0.5
SCORE_CLIP = 100.0
NMS_IOU = 0.3  # 0.5 (MediaPipe's generic default) moves world landmarks by ~6 cm: keep 0.3


def ssd_anchors(input_size: int = INPUT_SIZE, strides=(8, 16, 32, 32, 32), min_scale: float = 0.1484375,
                max_scale: float = 0.75, offset: float = 0.5) -> np.ndarray:
    """SsdAnchorsCalculator with fixed anchor size, aspect 1.0 + interpolated: ``(N, 2)`` centres.

    Layers with the same stride share one grid; each grid cell holds 2 anchors per merged layer,
    in MediaPipe's order (row, column, anchor).
    """
    centres = []
    n = len(strides)
    layer = 0
    while layer < n:
        per_cell = 0
        last = layer
        while last < n and strides[last] == strides[layer]:
            per_cell += 2  # aspect ratio 1.0 and the interpolated scale; sizes are fixed so only counts matter
            last += 1
        fm = math.ceil(input_size / strides[layer])
        ys, xs = np.meshgrid(np.arange(fm), np.arange(fm), indexing="ij")
        c = np.stack([(xs + offset) / fm, (ys + offset) / fm], axis=-1).reshape(-1, 1, 2)
        centres.append(np.repeat(c, per_cell, axis=1).reshape(-1, 2))
        layer = last
    # Float32 like MediaPipe's anchors.
    return np.concatenate(centres).astype(np.float32)


@dataclass
class Detection:
    score: float
    box: np.ndarray        # (xmin, ymin, xmax, ymax), normalized image
    keypoints: np.ndarray  # (K, 2), normalized image (K = 4 for the pose detector, 7 for palms)


def decode(raw_boxes: np.ndarray, raw_scores: np.ndarray, anchors: np.ndarray,
           threshold: float = SCORE_THRESHOLD, input_size: int = INPUT_SIZE,
           num_keypoints: int = NUM_KEYPOINTS) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """TensorsToDetections: → scores (M,), boxes (M, 4) xyxy, keypoints (M, K, 2), tensor-normalized.

    Raw values are ``input_size``-px offsets from the anchor centre (x before y); anchors have unit
    size. The defaults are the pose detector's (224 px, 4 keypoints); palm detection passes 192 and 7.
    """
    raw_boxes = raw_boxes.reshape(-1, 4 + 2 * num_keypoints)
    logits = np.clip(raw_scores.reshape(-1).astype(np.float32), -SCORE_CLIP, SCORE_CLIP)
    with np.errstate(over="ignore"):  # exp(100) overflows float32 to inf: the score is then 0, as in C++
        scores = np.float32(1.0) / (np.float32(1.0) + np.exp(-logits))
    keep = np.nonzero(scores >= threshold)[0]
    r = raw_boxes[keep].astype(np.float32)
    a = anchors[keep]
    s = np.float32(input_size)
    cx = r[:, 0] / s + a[:, 0]
    cy = r[:, 1] / s + a[:, 1]
    w = r[:, 2] / s
    h = r[:, 3] / s
    boxes = np.stack([cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2], axis=1)
    kp = r[:, 4:].reshape(-1, num_keypoints, 2) / s + a[:, None, :]
    return scores[keep], boxes, kp


def _iou(box: np.ndarray, boxes: np.ndarray) -> np.ndarray:
    ix0 = np.maximum(box[0], boxes[:, 0])
    iy0 = np.maximum(box[1], boxes[:, 1])
    ix1 = np.minimum(box[2], boxes[:, 2])
    iy1 = np.minimum(box[3], boxes[:, 3])
    inter = np.clip(ix1 - ix0, 0, None) * np.clip(iy1 - iy0, 0, None)
    inter = np.where((ix1 > ix0) & (iy1 > iy0), inter, 0.0)
    area = (box[2] - box[0]) * (box[3] - box[1])
    areas = (boxes[:, 2] - boxes[:, 0]) * (boxes[:, 3] - boxes[:, 1])
    union = area + areas - inter
    return np.where(union > 0, inter / np.where(union > 0, union, 1), 0.0)


def weighted_nms(scores, boxes, keypoints, iou_threshold: float = NMS_IOU, max_detections: int = 1
                 ) -> list[Detection]:
    """MediaPipe's WEIGHTED non-max suppression: each kept detection is the score-weighted mean of the
    boxes and keypoints overlapping it by IoU > threshold (its own score is kept)."""
    order = np.argsort(-scores, kind="stable")
    out: list[Detection] = []
    while order.size and len(out) < max_detections:
        top = order[0]
        sim = _iou(boxes[top], boxes[order])
        cand = order[sim > iou_threshold]
        rest = order[~(sim > iou_threshold)]
        if cand.size == 0:  # a degenerate (zero-area) box overlaps nothing, not even itself
            cand = order[:1]
        w = scores[cand].astype(np.float64)
        total = w.sum()
        box = (boxes[cand] * w[:, None]).sum(0) / total
        kp = (keypoints[cand] * w[:, None, None]).sum(0) / total
        out.append(Detection(float(scores[top]), box, kp))
        if rest.size == order.size:
            break
        order = rest
    return out


class PoseDetector:
    """Runs the detector session on a whole BGR frame; returns at most one person."""

    def __init__(self, session):
        self.session = session
        self.input_name = session.get_inputs()[0].name
        self.anchors = ssd_anchors()
        names = [o.name for o in session.get_outputs()]
        # Boxes [1, 2254, 12] and scores [1, 2254, 1]: tell them apart by shape, not by order.
        shapes = {o.name: o.shape[-1] for o in session.get_outputs()}
        self.box_name = next(n for n in names if shapes[n] == 4 + 2 * NUM_KEYPOINTS)
        self.score_name = next(n for n in names if shapes[n] == 1)

    def tensor(self, image_bgr: np.ndarray) -> tuple[np.ndarray, tuple[float, float, float, float]]:
        """Letterboxed 1×224×224×3 RGB input in [−1, 1] (zero = black border) and its padding fractions."""
        h, w = image_bgr.shape[:2]
        roi, pad = roi_mod.pad_roi(roi_mod.to_pixels(roi_mod.FULL_IMAGE, w, h), INPUT_SIZE, INPUT_SIZE)
        img = roi_mod.crop(image_bgr, roi, INPUT_SIZE, INPUT_SIZE, cv2.BORDER_CONSTANT)
        return roi_mod.rgb_tensor(img, scale=2.0 / 255.0, offset=1.0), pad

    def detect(self, image_bgr: np.ndarray) -> Detection | None:
        """The best person in a BGR frame, or None."""
        x, pad = self.tensor(image_bgr)
        raw_boxes, raw_scores = self.session.run([self.box_name, self.score_name], {self.input_name: x})
        scores, boxes, kps = decode(raw_boxes, raw_scores, self.anchors)
        if scores.size == 0:
            return None
        det = weighted_nms(scores, boxes, kps)[0]
        # Undo the letterbox (DetectionProjectionCalculator): tensor-normalized → image-normalized.
        left, top, right, bottom = pad
        sx, sy = 1.0 - left - right, 1.0 - top - bottom
        kp = np.empty_like(det.keypoints, dtype=np.float64)
        kp[:, 0] = (det.keypoints[:, 0] - left) / sx
        kp[:, 1] = (det.keypoints[:, 1] - top) / sy
        box = np.array([(det.box[0] - left) / sx, (det.box[1] - top) / sy,
                        (det.box[2] - left) / sx, (det.box[3] - top) / sy])
        return Detection(det.score, box, kp)


def detection_to_rect(det: Detection, image_w: int, image_h: int) -> roi_mod.Rect:
    """The landmark ROI for a detection: alignment points kp0 → kp1, then ×1.25, squared."""
    r = roi_mod.rect_from_alignment_points(det.keypoints[0], det.keypoints[1], image_w, image_h)
    return roi_mod.transform_rect(r, image_w, image_h)

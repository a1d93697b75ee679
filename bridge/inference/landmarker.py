"""BlazePose GHUM 3D landmark model on a rotated ROI: crop, run, decode, heatmap refinement, projection.

Outputs 39 rows (33 body + 6 auxiliary; row 33 = hip centre, 34 = scale/rotation point):
``image`` rows in MediaPipe image frame (x, y normalized, z relative depth in image-width units),
``world`` rows in MediaPipe world frame (metres, hip-centred, y down), both with visibility and presence.
"""
from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from posebridge.inference import roi as roi_mod
from posebridge.inference.roi import Rect

INPUT_SIZE = 256
NUM_LANDMARKS = 39
HEATMAP_KERNEL = 7
HEATMAP_MIN_CONFIDENCE = 0.5


def _sigmoid(x: np.ndarray) -> np.ndarray:
    return 1.0 / (1.0 + np.exp(-x))


def refine_from_heatmap(xy: np.ndarray, heatmap: np.ndarray, kernel: int = HEATMAP_KERNEL,
                        min_confidence: float = HEATMAP_MIN_CONFIDENCE) -> np.ndarray:
    """RefineLandmarksFromHeatmapCalculator: replace (x, y) by the sigmoid-weighted mean heatmap cell
    around it where the window's peak confidence ≥ ``min_confidence``.

    ``xy``: (N, 2) tensor-normalized; ``heatmap``: (H, W, N) logits. Like MediaPipe, the window centre
    is the truncated (toward zero) cell index and the mean is ``Σ col·c / W / Σ c`` (no half-cell).
    """
    hm_h, hm_w, n = heatmap.shape
    cols = np.trunc(xy[:, 0] * hm_w).astype(np.int64)
    rows = np.trunc(xy[:, 1] * hm_h).astype(np.int64)
    off = (kernel - 1) // 2
    d = np.arange(-off, off + 1)
    cc = cols[:, None] + d[None, :]  # (N, k)
    rr = rows[:, None] + d[None, :]
    valid = ((rr >= 0) & (rr < hm_h))[:, :, None] & ((cc >= 0) & (cc < hm_w))[:, None, :]  # (N, k, k)
    ch = np.arange(n)
    vals = heatmap[np.clip(rr, 0, hm_h - 1)[:, :, None], np.clip(cc, 0, hm_w - 1)[:, None, :], ch[:, None, None]]
    conf = np.where(valid, _sigmoid(vals.astype(np.float64)), 0.0)
    total = conf.sum(axis=(1, 2))
    peak = conf.max(axis=(1, 2))
    wc = (conf * cc[:, None, :]).sum(axis=(1, 2))
    wr = (conf * rr[:, :, None]).sum(axis=(1, 2))
    # MediaPipe keeps landmarks whose window centre lies outside the heatmap (its column test).
    inside = (cols >= 0) & (cols < hm_w) & (rows >= 0) & (cols < hm_h)
    ok = inside & (peak >= min_confidence) & (total > 0)
    out = xy.astype(np.float64, copy=True)
    safe = np.where(total > 0, total, 1.0)
    out[ok, 0] = (wc / hm_w / safe)[ok]
    out[ok, 1] = (wr / hm_h / safe)[ok]
    return out


@dataclass
class LandmarkResult:
    presence: float       # the model's pose flag (probability a person is in the ROI)
    image: np.ndarray     # (39, 5) image-normalized x, y, z, visibility, presence
    world: np.ndarray     # (39, 5) metres x, y, z, visibility, presence


class PoseLandmarker:
    """Runs the landmark session on the ROI ``rect`` of a BGR frame."""

    #: Identity [1,195] landmarks, Identity_1 [1,1] pose flag, Identity_3 [1,64,64,39] heatmap,
    #: Identity_4 [1,117] world. The segmentation map (Identity_2) is not used.
    FETCH = ["Identity", "Identity_1", "Identity_3", "Identity_4"]

    def __init__(self, session):
        self.session = session
        self.input_name = session.get_inputs()[0].name
        self.outputs = {o.name: o for o in session.get_outputs()}
        self.fetch = list(self.FETCH)
        missing = [n for n in self.fetch if n not in self.outputs]
        if missing:
            raise ValueError(f"landmark model lacks outputs {missing}")

    def tensor(self, image_bgr: np.ndarray, rect: Rect) -> tuple[np.ndarray, tuple[float, float, float, float]]:
        """The 1×256×256×3 RGB crop in [0, 1] (replicated border) and its letterbox padding."""
        h, w = image_bgr.shape[:2]
        roi, pad = roi_mod.pad_roi(roi_mod.to_pixels(rect, w, h), INPUT_SIZE, INPUT_SIZE)
        return roi_mod.rgb_tensor(roi_mod.crop(image_bgr, roi, INPUT_SIZE, INPUT_SIZE, cv2.BORDER_REPLICATE)), pad

    def run(self, image_bgr: np.ndarray, rect: Rect) -> LandmarkResult:
        """Landmarks of the person in ``rect`` of a BGR frame."""
        x, pad = self.tensor(image_bgr, rect)
        raw, flag, heatmap, world = self.session.run(self.fetch, {self.input_name: x})
        raw = raw.reshape(NUM_LANDMARKS, 5).astype(np.float64)
        lm = np.empty((NUM_LANDMARKS, 5))
        lm[:, :3] = raw[:, :3] / INPUT_SIZE  # crop pixels → tensor-normalized (z too, in x units)
        lm[:, 3] = _sigmoid(raw[:, 3])
        lm[:, 4] = _sigmoid(raw[:, 4])
        lm[:, :2] = refine_from_heatmap(lm[:, :2], heatmap[0])
        lm[:, :3] = roi_mod.remove_letterbox(lm[:, :3], pad)
        lm[:, :3] = roi_mod.project(lm[:, :3], rect)
        wl = np.empty((NUM_LANDMARKS, 5))
        wl[:, :3] = roi_mod.rotate_world(world.reshape(NUM_LANDMARKS, 3).astype(np.float64), rect.rotation)
        wl[:, 3:] = lm[:, 3:]  # MediaPipe copies visibility/presence onto the world landmarks
        return LandmarkResult(float(np.asarray(flag).reshape(-1)[0]), lm, wl)

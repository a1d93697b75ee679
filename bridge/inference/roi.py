"""Regions of interest: MediaPipe's rotated rects, crops into model tensors, and projection back.

A :class:`Rect` is MediaPipe's ``NormalizedRect``: centre and size as fractions of the image width /
height (x right, y down), rotation in radians, clockwise on screen (image y points down).
Pixel quantities are in input-image pixels. The arithmetic follows MediaPipe's calculators
(AlignmentPointsRectsCalculator, RectTransformationCalculator, ImageToTensorCalculator's OpenCV
converter, LandmarkProjectionCalculator) step for step: a 1-px ROI shift moves world landmarks by
centimetres, so "close enough" is not.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import cv2
import numpy as np
from numba import njit


@dataclass(frozen=True)
class Rect:
    x_center: float
    y_center: float
    width: float
    height: float
    rotation: float = 0.0


FULL_IMAGE = Rect(0.5, 0.5, 1.0, 1.0, 0.0)


def normalize_radians(angle: float) -> float:
    """Angle wrapped to [-π, π)."""
    return angle - 2 * math.pi * math.floor((angle + math.pi) / (2 * math.pi))


def rect_from_alignment_points(p0, p1, image_w: int, image_h: int, target_angle: float = math.pi / 2) -> Rect:
    """Rect centred on ``p0``, side 2·|p1 − p0| px, rotated so p0→p1 points along ``target_angle``.

    ``p0``, ``p1``: normalized image (x, y). BlazePose: p0 = mid-hip, p1 = the full-body
    size/rotation point (detector keypoints 0/1, or landmark rows 33/34).
    """
    x0, y0 = p0[0] * image_w, p0[1] * image_h
    x1, y1 = p1[0] * image_w, p1[1] * image_h
    box = math.sqrt((x1 - x0) ** 2 + (y1 - y0) ** 2) * 2.0
    rotation = normalize_radians(target_angle - math.atan2(-(y1 - y0), x1 - x0))
    return Rect(x0 / image_w, y0 / image_h, box / image_w, box / image_h, rotation)


def transform_rect(r: Rect, image_w: int, image_h: int, scale: float = 1.25, square_long: bool = True) -> Rect:
    """RectTransformationCalculator without shift: square on the long side (in pixels), then scale."""
    w, h = r.width, r.height
    if square_long:
        long_side = max(w * image_w, h * image_h)
        w, h = long_side / image_w, long_side / image_h
    return Rect(r.x_center, r.y_center, w * scale, h * scale, r.rotation)


@dataclass(frozen=True)
class PixelRoi:
    """A rotated rectangle in pixels (ImageToTensorCalculator's RotatedRect; float32 like MediaPipe's)."""

    cx: float
    cy: float
    width: float
    height: float
    rotation: float


_F = np.float32


def to_pixels(r: Rect, image_w: int, image_h: int) -> PixelRoi:
    return PixelRoi(_F(r.x_center) * _F(image_w), _F(r.y_center) * _F(image_h),
                    _F(r.width) * _F(image_w), _F(r.height) * _F(image_h), _F(r.rotation))


def pad_roi(roi: PixelRoi, tensor_w: int, tensor_h: int) -> tuple[PixelRoi, tuple[float, float, float, float]]:
    """Grow the ROI to the tensor's aspect ratio (keep_aspect_ratio): the letterbox.

    Returns the padded ROI and the padding (left, top, right, bottom) as fractions of the tensor.
    """
    one, two = _F(1.0), _F(2.0)
    tensor_aspect = _F(tensor_h) / _F(tensor_w)
    roi_aspect = _F(roi.height) / _F(roi.width)
    if tensor_aspect > roi_aspect:
        new_w, new_h = _F(roi.width), _F(roi.width) * tensor_aspect
        v = float((one - roi_aspect / tensor_aspect) / two)
        pad = (0.0, v, 0.0, v)
    else:
        new_w, new_h = _F(roi.height) / tensor_aspect, _F(roi.height)
        hz = float((one - tensor_aspect / roi_aspect) / two)
        pad = (hz, 0.0, hz, 0.0)
    return PixelRoi(roi.cx, roi.cy, new_w, new_h, roi.rotation), pad


# --- OpenCV 4.x warpPerspective, reproduced ------------------------------------------------------
# MediaPipe's crops are cv::warpPerspective (OpenCV 4.x: fixed-point bilinear, 1/32-px grid). OpenCV 5
# changed both cv::boxPoints' float arithmetic and warpPerspective's sampling, which alone moves world
# landmarks by 2–5 mm; so the three steps are rebuilt here and only cv2.remap (unchanged since 4.x,
# with fixed-point maps) does the sampling. Bit-exact against OpenCV 4.11's warpPerspective.

_INTER_BITS = 5
_TAB = 1 << _INTER_BITS


def box_points(roi: PixelRoi) -> np.ndarray:
    """cv::RotatedRect::points in float32: bottom-left, top-left, top-right, bottom-right (angle 0)."""
    cx, cy, w, h = _F(roi.cx), _F(roi.cy), _F(roi.width), _F(roi.height)
    angle_deg = _F(float(_F(roi.rotation) * _F(180.0)) / math.pi)  # MediaPipe: rotation * 180.f / M_PI
    ang = float(angle_deg) * math.pi / 180.0
    b = _F(math.cos(ang)) * _F(0.5)
    a = _F(math.sin(ang)) * _F(0.5)
    p0 = (cx - a * h - b * w, cy + b * h - a * w)
    p1 = (cx + a * h - b * w, cy - b * h - a * w)
    p2 = (_F(2) * cx - p0[0], _F(2) * cy - p0[1])
    p3 = (_F(2) * cx - p1[0], _F(2) * cy - p1[1])
    return np.array([p0, p1, p2, p3], dtype=np.float32)


def _invert3(m: np.ndarray) -> np.ndarray:
    """cv::invert for a 3×3 CV_64F matrix (its closed form, same operation order)."""
    S = m.astype(np.float64)
    det = (S[0, 0] * (S[1, 1] * S[2, 2] - S[1, 2] * S[2, 1])
           - S[0, 1] * (S[1, 0] * S[2, 2] - S[1, 2] * S[2, 0])
           + S[0, 2] * (S[1, 0] * S[2, 1] - S[1, 1] * S[2, 0]))
    if det == 0:
        return np.zeros((3, 3))
    d = 1.0 / det
    return np.array([
        (S[1, 1] * S[2, 2] - S[1, 2] * S[2, 1]) * d, (S[0, 2] * S[2, 1] - S[0, 1] * S[2, 2]) * d,
        (S[0, 1] * S[1, 2] - S[0, 2] * S[1, 1]) * d, (S[1, 2] * S[2, 0] - S[1, 0] * S[2, 2]) * d,
        (S[0, 0] * S[2, 2] - S[0, 2] * S[2, 0]) * d, (S[0, 2] * S[1, 0] - S[0, 0] * S[1, 2]) * d,
        (S[1, 0] * S[2, 1] - S[1, 1] * S[2, 0]) * d, (S[0, 1] * S[2, 0] - S[0, 0] * S[2, 1]) * d,
        (S[0, 0] * S[1, 1] - S[0, 1] * S[1, 0]) * d]).reshape(3, 3)


@lru_cache(maxsize=8)
def _grid(out_w: int, out_h: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    # OpenCV walks the output in blocks of bw0 columns; X0 is taken at the block start, then + M·x1.
    bw0 = min(1024 // min(16, out_h), out_w)
    col = np.arange(out_w)
    xb = ((col // bw0) * bw0).astype(np.float64)[None, :]
    x1 = (col % bw0).astype(np.float64)[None, :]
    y = np.arange(out_h, dtype=np.float64)[:, None]
    return xb, x1, y


def _warp_maps_numpy(forward: np.ndarray, out_w: int, out_h: int) -> tuple[np.ndarray, np.ndarray]:
    """:func:`_warp_maps` in numpy (the reference the compiled kernel is tested against)."""
    M = _invert3(forward).reshape(-1)
    xb, x1, y = _grid(out_w, out_h)
    W = (M[6] * xb + M[7] * y + M[8]) + M[6] * x1
    nz = W != 0
    W = np.divide(_TAB, W, out=np.zeros_like(W), where=nz)
    fx = ((M[0] * xb + M[1] * y + M[2]) + M[0] * x1) * W
    fy = ((M[3] * xb + M[4] * y + M[5]) + M[3] * x1) * W
    lim = 2.0 ** 31
    X = np.rint(np.clip(fx, -lim, lim - 1, out=fx), out=fx).astype(np.int32)
    Y = np.rint(np.clip(fy, -lim, lim - 1, out=fy), out=fy).astype(np.int32)
    xy = np.empty((out_h, out_w, 2), dtype=np.int16)
    xy[..., 0] = np.clip(X >> _INTER_BITS, -32768, 32767)
    xy[..., 1] = np.clip(Y >> _INTER_BITS, -32768, 32767)
    frac = ((Y & (_TAB - 1)) * _TAB + (X & (_TAB - 1))).astype(np.uint16)
    return xy, frac


@njit(cache=True)
def _warp_maps_kernel(M: np.ndarray, out_w: int, out_h: int, bw0: int) -> tuple[np.ndarray, np.ndarray]:
    # The numpy form's arithmetic element by element, in the same order (no fastmath: no FMA), so the
    # maps are bit-identical (tested); ~20× faster, which the hands' fresh ROIs every frame need.
    xy = np.empty((out_h, out_w, 2), dtype=np.int16)
    frac = np.empty((out_h, out_w), dtype=np.uint16)
    lim = 2.0 ** 31
    xbs = np.empty(out_w)
    x1s = np.empty(out_w)
    for c in range(out_w):
        xbs[c] = float((c // bw0) * bw0)
        x1s[c] = float(c % bw0)
    for r in range(out_h):
        y = float(r)
        for c in range(out_w):
            xb, x1 = xbs[c], x1s[c]
            w = (M[6] * xb + M[7] * y + M[8]) + M[6] * x1
            w = _TAB / w if w != 0 else 0.0
            fx = ((M[0] * xb + M[1] * y + M[2]) + M[0] * x1) * w
            fy = ((M[3] * xb + M[4] * y + M[5]) + M[3] * x1) * w
            fx = -lim if fx < -lim else (lim - 1 if fx > lim - 1 else fx)
            fy = -lim if fy < -lim else (lim - 1 if fy > lim - 1 else fy)
            X = np.int32(np.rint(fx))
            Y = np.int32(np.rint(fy))
            xi = X >> _INTER_BITS
            yi = Y >> _INTER_BITS
            xy[r, c, 0] = -32768 if xi < -32768 else (32767 if xi > 32767 else xi)
            xy[r, c, 1] = -32768 if yi < -32768 else (32767 if yi > 32767 else yi)
            frac[r, c] = (Y & (_TAB - 1)) * _TAB + (X & (_TAB - 1))
    return xy, frac


def _warp_maps(forward: np.ndarray, out_w: int, out_h: int) -> tuple[np.ndarray, np.ndarray]:
    """WarpPerspectiveInvoker's fixed-point maps: integer source pixel (CV_16SC2) + 1/32 fraction index."""
    M = _invert3(forward).reshape(-1)
    bw0 = min(1024 // min(16, out_h), out_w)  # OpenCV's block width (see _grid)
    return _warp_maps_kernel(np.ascontiguousarray(M, dtype=np.float64), int(out_w), int(out_h), int(bw0))


@lru_cache(maxsize=4)  # the detector's letterbox ROI repeats every frame of a given size
def _maps_for(cx: float, cy: float, w: float, h: float, rotation: float, out_w: int, out_h: int):
    src = box_points(PixelRoi(cx, cy, w, h, rotation))
    dst = np.array([[0, out_h], [0, 0], [out_w, 0], [out_w, out_h]], dtype=np.float32)
    return _warp_maps(cv2.getPerspectiveTransform(src, dst), out_w, out_h)


def crop(image: np.ndarray, roi: PixelRoi, out_w: int, out_h: int, border: int) -> np.ndarray:
    """Warp the rotated ``roi`` of ``image`` (uint8 H×W×C) to ``out_h × out_w``, bilinear.

    MediaPipe's OpenCV path: the ROI's corners (cv::boxPoints) map onto the tensor's corners
    (0,H), (0,0), (W,0), (W,H) by a perspective transform. ``border``: cv2.BORDER_CONSTANT (zero)
    or cv2.BORDER_REPLICATE.
    """
    xy, frac = _maps_for(float(roi.cx), float(roi.cy), float(roi.width), float(roi.height),
                         float(roi.rotation), out_w, out_h)
    return cv2.remap(image, xy, frac, cv2.INTER_LINEAR, borderMode=border, borderValue=(0, 0, 0, 0))


def rgb_tensor(crop_bgr: np.ndarray, scale: float = 1.0 / 255.0, offset: float = 0.0) -> np.ndarray:
    """A model input from a :func:`crop`: 1×H×W×3 float32 RGB, ``u8 · float32(scale) − float32(offset)``
    (the defaults give [0, 1]; the detectors' [−1, 1] is ``scale=2/255, offset=1``).

    Bit-identical to ``(crop[:, :, ::-1].astype(np.float32) * np.float32(scale) - np.float32(offset))[None]``
    (tested) and ~10× faster (0.04 vs 0.47 ms a 224×224 crop here): OpenCV's channel swap, then in-place
    float32 steps, instead of a strided read and two temporaries."""
    x = cv2.cvtColor(crop_bgr, cv2.COLOR_BGR2RGB).astype(np.float32)
    x *= np.float32(scale)
    if offset:
        x -= np.float32(offset)
    return x[None]


def remove_letterbox(points: np.ndarray, pad: tuple[float, float, float, float]) -> np.ndarray:
    """Tensor-normalized (x, y[, z]) → ROI-normalized, undoing :func:`pad_roi` (z scales with x)."""
    left, top, right, bottom = pad
    out = points.astype(np.float64, copy=True)
    sx, sy = 1.0 - left - right, 1.0 - top - bottom
    out[..., 0] = (out[..., 0] - left) / sx
    out[..., 1] = (out[..., 1] - top) / sy
    if out.shape[-1] > 2:
        out[..., 2] = out[..., 2] / sx
    return out


def project(points: np.ndarray, r: Rect) -> np.ndarray:
    """ROI-normalized (x, y[, z]) → image-normalized: rotate about the ROI centre, scale, shift.

    z (relative depth, in ROI-width units) is scaled by the ROI width, as MediaPipe does.
    """
    out = points.astype(np.float64, copy=True)
    x, y = out[..., 0] - 0.5, out[..., 1] - 0.5
    c, s = math.cos(r.rotation), math.sin(r.rotation)
    out[..., 0] = (c * x - s * y) * r.width + r.x_center
    out[..., 1] = (s * x + c * y) * r.height + r.y_center
    if out.shape[-1] > 2:
        out[..., 2] = out[..., 2] * r.width
    return out


def rotate_world(points: np.ndarray, rotation: float) -> np.ndarray:
    """World landmarks (metres) rotated in the x/y plane by the ROI rotation (WorldLandmarkProjection)."""
    out = points.astype(np.float64, copy=True)
    c, s = math.cos(rotation), math.sin(rotation)
    x, y = points[..., 0], points[..., 1]
    out[..., 0] = c * x - s * y
    out[..., 1] = s * x + c * y
    return out


def rect_transformation(r: Rect, image_w: int, image_h: int, *, scale_x: float = 1.0, scale_y: float = 1.0,
                        shift_x: float = 0.0, shift_y: float = 0.0, square_long: bool = False) -> Rect:
    """RectTransformationCalculator with its shift: move the centre by (shift_x·width, shift_y·height)
    along the rect's own (rotated) axes, square on the long side in pixels, then scale.

    The hand graphs use it with shifts (Holistic's hand ROIs: shift_y −0.1 towards the fingertips;
    palm detection: −0.5); :func:`transform_rect` is the body's shift-free form.
    """
    w, h, rot = r.width, r.height, r.rotation
    if rot == 0.0:
        cx, cy = r.x_center + w * shift_x, r.y_center + h * shift_y
    else:
        c, s = math.cos(rot), math.sin(rot)
        cx = r.x_center + (image_w * w * shift_x * c - image_h * h * shift_y * s) / image_w
        cy = r.y_center + (image_w * w * shift_x * s + image_h * h * shift_y * c) / image_h
    if square_long:
        long_side = max(w * image_w, h * image_h)
        w, h = long_side / image_w, long_side / image_h
    return Rect(cx, cy, w * scale_x, h * scale_y, rot)

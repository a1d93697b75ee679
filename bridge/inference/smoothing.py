"""MediaPipe's landmark filters: One Euro (LandmarksSmoothingCalculator) and visibility low-pass.

Follows mediapipe/util/filtering/one_euro_filter.cc, vectorised over all landmark coordinates: the first
frame initialises the filter and passes through; the rate stays at the 30 Hz default while the last
timestamp is 0 (so a clip starting at t = 0 filters its second frame at 30 Hz whatever its real rate);
a non-increasing timestamp returns the raw value. Fitted against MediaPipe's PoseLandmarker output on
the shared footage, where this reproduces frames 1–2 to 0.1–0.5 mm (older MediaPipe code skipped a
first frame stamped 0 entirely; the oracle shows it does not). Timestamps are integer nanoseconds from
microseconds, as MediaPipe's packet timestamps are.
"""
from __future__ import annotations

import math

import numpy as np


def to_ns(t_seconds: float) -> int:
    """Seconds → MediaPipe timestamp (microsecond resolution) in nanoseconds."""
    return int(round(t_seconds * 1e6)) * 1000


class _LowPass:
    def __init__(self):
        self.raw: np.ndarray | None = None
        self.stored: np.ndarray | None = None

    def apply(self, value: np.ndarray, alpha) -> np.ndarray:
        if self.stored is None:
            result = value.copy()
        else:
            result = alpha * value + (1.0 - alpha) * self.stored
        self.raw, self.stored = value.copy(), result
        return result


class OneEuroFilter:
    """One Euro filter over an array of values sharing one timestamp stream."""

    def __init__(self, min_cutoff: float, beta: float, derivate_cutoff: float, frequency: float = 30.0):
        self.min_cutoff, self.beta, self.derivate_cutoff = min_cutoff, beta, derivate_cutoff
        self.default_frequency = frequency
        self.reset()

    def reset(self) -> None:
        self.frequency = self.default_frequency
        self.last_time: int | None = None
        self.x = _LowPass()
        self.dx = _LowPass()

    def _alpha(self, cutoff):
        te = 1.0 / self.frequency
        tau = 1.0 / (2 * math.pi * cutoff)
        return 1.0 / (1.0 + tau / te)

    def apply(self, t_ns: int, value: np.ndarray, value_scale: float = 1.0) -> np.ndarray:
        value = np.asarray(value, dtype=np.float64)
        if self.last_time is not None and self.last_time >= t_ns:
            return value.copy()  # MediaPipe: non-increasing timestamp → the raw value, state untouched
        if self.last_time and t_ns != 0:  # MediaPipe keeps the default rate while the last stamp is 0
            self.frequency = 1e9 / (t_ns - self.last_time)
        self.last_time = t_ns
        if self.x.raw is not None:
            dvalue = (value - self.x.raw) * value_scale * self.frequency
        else:
            dvalue = np.zeros_like(value)
        edvalue = self.dx.apply(dvalue, self._alpha(self.derivate_cutoff))
        cutoff = self.min_cutoff + self.beta * np.abs(edvalue)
        return self.x.apply(value, self._alpha(cutoff))


class VisibilitySmoother:
    """VisibilitySmoothingCalculator: low-pass of the visibility column, ``alpha`` on the new value."""

    def __init__(self, alpha: float = 0.1):
        self.alpha = alpha
        self.f = _LowPass()

    def reset(self) -> None:
        self.f = _LowPass()

    def apply(self, rows: np.ndarray) -> np.ndarray:
        out = rows.copy()
        out[:, 3] = self.f.apply(rows[:, 3], self.alpha)
        return out


class ImageLandmarkSmoother:
    """One Euro on image-normalized landmarks, filtered in pixels (z in x pixels).

    The derivative is scaled by 1 / object scale (px): the ROI's mean side when ``roi_scale`` is given
    to :meth:`apply`, else the landmarks' own bounding-box mean side.
    """

    MIN_OBJECT_SCALE = 1e-6

    def __init__(self, min_cutoff: float, beta: float, derivate_cutoff: float):
        self.f = OneEuroFilter(min_cutoff, beta, derivate_cutoff)

    def reset(self) -> None:
        self.f.reset()

    def apply(self, t_ns: int, rows: np.ndarray, image_w: int, image_h: int,
              roi_scale: float | None = None) -> np.ndarray:
        px = rows[:, :3] * np.array([image_w, image_h, image_w], dtype=np.float64)
        if roi_scale is None:
            span = px[:, :2].max(axis=0) - px[:, :2].min(axis=0)
            scale = float(span.sum() / 2.0)
        else:
            scale = roi_scale
        out = rows.copy()
        if scale < self.MIN_OBJECT_SCALE:
            return out  # MediaPipe returns the landmarks as is (and leaves the filter alone)
        filt = self.f.apply(t_ns, px, 1.0 / scale)
        out[:, :3] = filt / np.array([image_w, image_h, image_w], dtype=np.float64)
        return out


class WorldLandmarkSmoother:
    """One Euro on world landmarks (metres), no value scaling."""

    def __init__(self, min_cutoff: float, beta: float, derivate_cutoff: float):
        self.f = OneEuroFilter(min_cutoff, beta, derivate_cutoff)

    def reset(self) -> None:
        self.f.reset()

    def apply(self, t_ns: int, rows: np.ndarray) -> np.ndarray:
        out = rows.copy()
        out[:, :3] = self.f.apply(t_ns, rows[:, :3], 1.0)
        return out

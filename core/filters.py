"""Temporal filters. Times in seconds; values in whatever units the caller uses (metres here)."""
from __future__ import annotations

import math

import numpy as np


def _alpha(cutoff: np.ndarray | float, dt: float) -> np.ndarray | float:
    tau = 1.0 / (2.0 * math.pi * cutoff)
    return 1.0 / (1.0 + tau / dt)


class OneEuroFilter:
    """The One Euro filter (Casiez et al. 2012), elementwise over an array of any shape.

    min_cutoff (Hz) sets the smoothing at rest, beta how fast the cutoff rises with speed (per
    unit/s), d_cutoff (Hz) the derivative's low-pass. MediaPipe uses (0.1, 40, 1.0) on world
    landmarks. A non-increasing timestamp returns the previous output unchanged.
    """

    def __init__(self, min_cutoff: float = 0.1, beta: float = 40.0, d_cutoff: float = 1.0):
        self.min_cutoff, self.beta, self.d_cutoff = min_cutoff, beta, d_cutoff
        self.reset()

    def reset(self) -> None:
        self._t: float | None = None
        self._x: np.ndarray | None = None
        self._dx: np.ndarray | None = None

    def __call__(self, t: float, x: np.ndarray) -> np.ndarray:
        x = np.asarray(x, dtype=np.float64)
        if self._t is None or self._x is None or self._x.shape != x.shape:
            self._t, self._x, self._dx = t, x.copy(), np.zeros_like(x)
            return x.copy()
        dt = t - self._t
        if dt <= 0:
            return self._x.copy()
        dx = (x - self._x) / dt
        a_d = _alpha(self.d_cutoff, dt)
        self._dx = a_d * dx + (1.0 - a_d) * self._dx
        cutoff = self.min_cutoff + self.beta * np.abs(self._dx)
        a = _alpha(cutoff, dt)
        self._x = a * x + (1.0 - a) * self._x
        self._t = t
        return self._x.copy()

    def run(self, t: np.ndarray, x: np.ndarray) -> np.ndarray:
        """Filter a whole sequence ``x (N, ...)`` at times ``t (N,)``; continues from the state."""
        out = np.empty_like(np.asarray(x, dtype=np.float64))
        for i in range(len(t)):
            out[i] = self(float(t[i]), x[i])
        return out


def smoothstep(x: np.ndarray, lo: float, hi: float) -> np.ndarray:
    """0 below ``lo``, 1 above ``hi``, C¹-smooth in between."""
    u = np.clip((np.asarray(x, dtype=np.float64) - lo) / (hi - lo), 0.0, 1.0)
    return u * u * (3.0 - 2.0 * u)

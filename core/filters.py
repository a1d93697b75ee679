"""Temporal filters. Times in seconds; values in whatever units the caller uses (metres here).

Each filter has a one-sample step (the live path) and a whole-sequence form (the batch path) that
gives the same numbers in a few array passes, on the recurrence blocks of
:func:`linear_recurrence` (which the solver's batch path also uses for the roll).
"""
from __future__ import annotations

import math

import numpy as np

_BLOCK = 16
_TINY = 1e-150


def linear_recurrence(a: np.ndarray, b: np.ndarray, y0: np.ndarray) -> np.ndarray:
    """``y_t = a_t · y_{t−1} + b_t`` for t = 0…N−1 along axis 0, from ``y_{−1} = y0``.

    ``a`` broadcasts against ``b`` (e.g. ``(N, 1)`` against ``(N, E)``), real or complex. The
    sequence is cut into blocks of 16 samples; all blocks step together from a zero start (16
    array operations across blocks, not N), are chained by a log-depth doubling scan over the
    block ends, and each block then adds its start value carried by its running product of ``a``.
    Only products and sums: no division, so nothing overflows.

    The blocks are held sample-in-block first, ``(16, blocks, ...)``, so that each step is one
    contiguous pass (a strided step costs several times a copy into this layout and back).
    """
    n = b.shape[0]
    shape = np.broadcast_shapes(a.shape[1:], b.shape[1:], np.shape(y0))
    dtype = np.result_type(a, b, y0)
    if n == 0:
        return np.empty((0,) + shape, dtype)
    m = -(-n // _BLOCK)
    at = _blocks(np.broadcast_to(a, (n,) + a.shape[1:]), m, 1.0)
    y = _blocks(np.broadcast_to(b, (n,) + shape), m, 0.0, dtype)
    _steps(at, y, y0)
    out = np.empty((n,) + shape, dtype)
    _unblock(y, out)
    return out


def _blocks(x: np.ndarray, m: int, fill: float, dtype=None) -> np.ndarray:
    """``x (n, ...)`` as ``(16, m, ...)``: ``[j, i]`` is sample ``16 i + j``; ``fill`` past n."""
    n = x.shape[0]
    out = np.empty((_BLOCK, m) + x.shape[1:], dtype or x.dtype)
    full = n // _BLOCK
    np.copyto(out[:, :full].swapaxes(0, 1), x[:full * _BLOCK].reshape((full, _BLOCK) + x.shape[1:]))
    if full < m:
        rest = n - full * _BLOCK
        out[:rest, full] = x[full * _BLOCK:]
        out[rest:, full] = fill
    return out


def _unblock(y: np.ndarray, out: np.ndarray) -> None:
    """:func:`_blocks` undone, into ``out (n, ...)``."""
    n = out.shape[0]
    full = n // _BLOCK
    np.copyto(out[:full * _BLOCK].reshape((full, _BLOCK) + out.shape[1:]), y[:, :full].swapaxes(0, 1))
    if full < y.shape[1]:
        out[full * _BLOCK:] = y[:n - full * _BLOCK, full]


def _scan(A: np.ndarray, B: np.ndarray, y0) -> np.ndarray:
    """Block starts from each block's product of ``a`` (A) and its end from a zero start (B), by a
    log-depth doubling scan (A and B are overwritten)."""
    s, m = 1, B.shape[0]
    while s < m:
        B[s:] += A[s:] * B[:-s]
        A[s:] = A[s:] * A[:-s]
        # Products of many factors < 1 reach the subnormal range, where arithmetic is ~100×
        # slower; what they would carry is below 1e-150 of the start, so they become 0.
        tiny = np.abs(A[s:]) < _TINY
        if tiny.any():
            A[s:][tiny] = 0.0
        s *= 2
    starts = np.empty(B.shape, B.dtype)
    starts[0] = y0
    np.multiply(A[:-1], y0, out=starts[1:])
    starts[1:] += B[:-1]                           # y at the end of each earlier block
    return starts


def _steps(a: np.ndarray, y: np.ndarray, y0) -> None:
    """The general case, in place on ``y (16, m, ...)`` holding b."""
    P = np.empty(a.shape, y.dtype)
    P[0] = a[0]
    tmp = np.empty(y.shape[1:], y.dtype)
    for j in range(1, _BLOCK):
        np.multiply(a[j], y[j - 1], out=tmp)
        y[j] += tmp
        np.multiply(P[j - 1], a[j], out=P[j])
    A = np.broadcast_to(P[-1], y.shape[1:]).copy()
    starts = _scan(A, y[-1].copy(), y0)
    if P.shape == y.shape:
        P *= starts                                # in place: no block-sized temporary
        y += P
    else:
        y += P * starts


class OneEuroFilter:
    """The One Euro filter (Casiez et al. 2012), elementwise over an array of any shape, in
    MediaPipe's form (``mediapipe/util/filtering/one_euro_filter.cc``): the speed is the change of
    the *raw* value, which makes the whole filter two linear recurrences once the samples are known.

    min_cutoff (Hz) sets the smoothing at rest, beta how fast the cutoff rises with speed (per
    unit/s), d_cutoff (Hz) the speed's low-pass. MediaPipe uses (0.1, 40, 1.0) on world landmarks.
    A sample whose time does not increase returns the previous output and changes nothing.
    Outputs are the filter's own state: read them, do not modify them in place.
    """

    def __init__(self, min_cutoff: float = 0.1, beta: float = 40.0, d_cutoff: float = 1.0):
        if not (min_cutoff > 0.0 and beta >= 0.0 and d_cutoff > 0.0):
            raise ValueError(f"One Euro filter: min_cutoff and d_cutoff must be > 0 and beta ≥ 0 "
                             f"(got {min_cutoff}, {beta}, {d_cutoff})")
        self.min_cutoff, self.beta, self.d_cutoff = min_cutoff, beta, d_cutoff
        self.reset()

    def reset(self) -> None:
        self._t: float | None = None
        self._x: np.ndarray | None = None    # last raw value
        self._y: np.ndarray | None = None    # last output
        self._dx: np.ndarray | None = None   # last smoothed speed

    def _start(self, t: float, x: np.ndarray) -> None:
        self._t, self._x, self._y, self._dx = t, x.copy(), x.copy(), np.zeros_like(x)
        self._scratch = (np.empty_like(x), np.empty_like(x))   # the step's temporaries, reused

    def __call__(self, t: float, x: np.ndarray) -> np.ndarray:
        """One sample. ``a = 1 / (1 + 1/(2π·cutoff·dt))`` is the low-pass weight of the new value."""
        x = np.array(x, dtype=np.float64)     # kept as the last raw value
        if self._t is None or self._x is None or self._x.shape != x.shape:
            self._start(t, x)
            return self._y
        dt = t - self._t
        if dt <= 0:
            return self._y
        g = 2.0 * math.pi * dt
        k = g * self.d_cutoff
        k /= 1.0 + k
        tmp, gc = self._scratch
        dx = x - self._x
        dx *= k / dt
        dx += np.multiply(self._dx, 1.0 - k, out=tmp)
        np.abs(dx, out=gc)
        gc *= g * self.beta
        gc += g * self.min_cutoff
        # y' + a (x − y') with a = gc / (1 + gc), in fewer array passes.
        y = gc * x
        y += self._y
        gc += 1.0
        y /= gc
        self._t, self._x, self._y, self._dx = t, x, y, dx
        return y

    def run(self, t: np.ndarray, x: np.ndarray, out: np.ndarray | None = None) -> np.ndarray:
        """Filter a whole sequence ``x (N, ...)`` at times ``t (N,)``, continuing from the state;
        the same numbers as calling the filter sample by sample. ``out``: where to write them
        (any layout; by default a new array like ``x``)."""
        x = np.asarray(x, dtype=np.float64)
        t = np.asarray(t, dtype=np.float64)
        if out is None:
            out = np.empty_like(x)
        if len(t) == 0:
            return out
        if self._t is None or self._x is None or self._x.shape != x.shape[1:]:
            self._start(float(t[0]), x[0])
            out[0] = x[0]
            self.run(t[1:], x[1:], out[1:])
            return out
        # Only samples later than every earlier one count; the others repeat the last output.
        before = np.maximum.accumulate(np.concatenate(([self._t], t[:-1])))
        ok = t > before
        if ok.all():
            return self._run(t, x, out)
        take = np.flatnonzero(ok)
        y_before = self._y
        y = self._run(t[take], x[take], np.empty((len(take),) + x.shape[1:]))
        # Forward-fill: each sample shows the output of the last sample taken at or before it.
        pos = np.searchsorted(take, np.arange(len(t)), side="right") - 1
        have = pos >= 0
        out[have] = y[pos[have]]
        out[~have] = y_before
        return out

    def _run(self, t: np.ndarray, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """``run`` on samples that all move time forward, into ``y``.

        Both recurrences in one pass over recurrence blocks ``(16, m, ...)`` (see
        :func:`linear_recurrence`), held so from the start (one copy in, one out). The speed's
        factor is one per sample, so its block starts come first from weighted sums; then each
        step takes the true speed, the weight of the old output and the output from a zero block
        start, and the output's block starts are added at the end. The speed is carried scaled by
        ``s = 2π·dt·beta``, which saves a pass: the old output's weight is then
        ``1 / (1 + |s·dx| + 2π·dt·min_cutoff)``.
        """
        n = len(t)
        if n == 0:
            return y
        m = -(-n // _BLOCK)
        tb = _blocks(t, m, 0.0)
        pad = m * _BLOCK - n                                  # past the end: any later times
        tb[_BLOCK - pad:, m - 1] = t[-1] + np.arange(1.0, pad + 1.0)
        xb = _blocks(x, m, 0.0)
        dt = _step_back(tb, self._t)
        g = 2.0 * np.pi * dt
        k = g * self.d_cutoff
        k /= 1.0 + k
        speed = self.beta > 0.0                               # (with beta 0 the speed has no say)
        sc = g * self.beta if speed else g
        a = (1.0 - k) * sc / _previous(sc, 1.0)               # (1 − k)·s_t / s_{t−1}; the state is unscaled
        d = _step_back(xb, self._x)
        d *= (k * sc / dt)[:, :, None]
        rev = np.cumprod(a[::-1], axis=0)[::-1]              # a_j · … · a_15 in each block
        w = np.ones(a.shape)
        w[:-1] = rev[1:]                                      # step j's weight in its block's end
        dx = _scan(rev[0][:, None].copy(), np.einsum("ji,jie->ie", w, d), self._dx)
        gm = 1.0 + g * self.min_cutoff
        yb = np.empty_like(xb)
        P = np.empty_like(xb)             # the old output's weight, then its running product
        tmp = np.empty(xb.shape[1:])
        for j in range(_BLOCK):
            dj, kj, yj, xj = d[j], P[j], yb[j], xb[j]
            np.multiply(a[j][:, None], dx, out=tmp)
            dj += tmp                                         # the (scaled) speed
            dx = dj
            if speed:
                np.abs(dj, out=kj)
                kj += gm[j][:, None]
            else:
                kj[...] = gm[j][:, None]
            np.reciprocal(kj, out=kj)
            if j:                                             # y = x + weight·(y' − x)
                np.subtract(yb[j - 1], xj, out=yj)
                yj *= kj
                yj += xj
                kj *= P[j - 1]
            else:
                np.multiply(kj, xj, out=yj)
                np.subtract(xj, yj, out=yj)
        last = ((n - 1) % _BLOCK, m - 1)
        self._dx = d[last] / sc[last]
        starts = _scan(P[-1].copy(), yb[-1].copy(), self._y)
        P *= starts
        yb += P
        _unblock(yb, y)
        self._t, self._x, self._y = float(t[-1]), x[-1].copy(), y[-1].copy()
        return y


def _previous(xb: np.ndarray, before) -> np.ndarray:
    """The sample before each of blocked samples (``before`` for the first)."""
    p = np.empty_like(xb)
    p[1:] = xb[:-1]
    p[0, 1:] = xb[-1, :-1]
    p[0, 0] = before
    return p


def _step_back(xb: np.ndarray, before) -> np.ndarray:
    """Blocked samples minus the sample before each (``before`` for the first)."""
    d = np.empty_like(xb)
    np.subtract(xb[1:], xb[:-1], out=d[1:])
    np.subtract(xb[0, 1:], xb[-1, :-1], out=d[0, 1:])
    d[0, 0] = xb[0, 0] - before
    return d

"""Temporal filters. Times in seconds; values in whatever units the caller uses (metres here).

Each filter has a one-sample step (the live path) and a whole-sequence form (the batch path) that
gives the same numbers in a few array passes, on the recurrence blocks of
:func:`linear_recurrence` (which the solver's batch path also uses for the roll).

Below them: the constant-velocity Kalman filter for landmark coordinates, its fixed-lag and offline
(Rauch–Tung–Striebel) smoothers, as numba-compiled loops (see the section's header comment).
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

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


# ---------------------------------------------------------------------------------------------
# Constant-velocity Kalman filter and its smoothers (numba-compiled), one scalar coordinate at a
# time. Each landmark coordinate (metres, in whatever frame the caller's landmarks are in) is
# filtered on its own: state x = [p, v] (m, m/s), transition over dt seconds F = [[1, dt], [0, 1]],
# process noise of a white-noise acceleration with spectral density q (m²/s³):
# Q = q·[[dt³/3, dt²/2], [dt²/2, dt]], measurement z = p + noise of variance r (m²).
#
# Conventions shared by every function below:
# * z = NaN: not measured this frame (predict only).
# * dt <= 0 (duplicate or out-of-order timestamp): no prediction; a measurement is still fused.
# * A coordinate starts (p = z, v = 0, P = diag(r, START_VELOCITY_VAR)) at its first measurement
#   and starts so again at a measurement more than MAX_GAP_S after its last one. A coordinate
#   unmeasured for more than MAX_GAP_S is lost: its output (and its whole filter state) is NaN
#   until it is measured again; so is it before its first measurement. Within MAX_GAP_S the output
#   is the constant-velocity prediction.
# * r must be finite and > 0 (see measurement_variance); q >= 0.
# * Arrays are float64 and C-contiguous (another dtype or layout compiles another specialisation).
# The functions are plain numeric loops, so with NUMBA_DISABLE_JIT=1 they give the same numbers.
# ---------------------------------------------------------------------------------------------

MAX_GAP_S = 0.25
"""Seconds a coordinate may go unmeasured before it is lost (output NaN) and restarts at its next
measurement. Bounds constant-velocity extrapolation: at 1.5 m/s a lost hand drifts at most 0.375 m;
at 30 fps it bridges up to 7 missing frames."""

START_VELOCITY_VAR = 4.0
"""Velocity variance (m²/s²) at a (re)start: (2 m/s)², about the speed of a fast hand, so the first
frames after a start learn the velocity from the measurements instead of assuming rest."""

# Columns of the causal state, shape (n, STATE_COLS), one row per coordinate.
P_COL = 0        # position p (m); NaN while there is no estimate
V_COL = 1        # velocity v (m/s)
PXX_COL = 2      # covariance of p (m²)
PXV_COL = 3      # covariance of p and v (m²/s)
PVV_COL = 4      # covariance of v (m²/s²)
GAP_COL = 5      # seconds since the last measurement (sum of the positive dt's); inf before the first
STATE_COLS = 6

# Columns of the fixed-lag history, shape (lag + 1, n, HIST_COLS): frame f lives in slot f % (lag + 1).
H_P = 0          # filtered position of the frame (m)
H_V = 1          # filtered velocity (m/s)
H_PRIOR_P = 2    # its position predicted from the frame before (m)
H_PRIOR_V = 3    # its velocity predicted from the frame before (m/s)
H_C00 = 4        # RTS gain C = P F' (F P F' + Q)⁻¹ of the frame before, row-major (4 columns)
H_C01 = 5
H_C10 = 6
H_C11 = 7
H_LINK = 8       # 1.0 if the frame continues the frame before (predicted from it), else 0.0
HIST_COLS = 9

# Entries of the fixed-lag counters (int64).
M_PUSHED = 0     # frames pushed
M_EMITTED = 1    # frames output (by push or flush)
META_LEN = 2

# Columns of rts_smooth's per-frame work array.
_W_V = 0         # filtered velocity
_W_C00 = 1       # RTS gain linking the frame to the next one (4 columns)
_W_C01 = 2
_W_C10 = 3
_W_C11 = 4
_W_COLS = 5


def kalman_state(n: int) -> np.ndarray:
    """A fresh causal state for ``n`` coordinates, shape ``(n, STATE_COLS)``: no estimate yet."""
    state = np.empty((n, STATE_COLS))
    kalman_reset(state)
    return state


@njit(cache=True)
def kalman_reset(state: np.ndarray) -> None:
    """Forget every coordinate: each restarts at its next measurement."""
    for i in range(state.shape[0]):
        for c in range(STATE_COLS):
            state[i, c] = np.nan
        state[i, GAP_COL] = np.inf


@njit(cache=True)
def _step(state, i, z, r, q, dt):
    """One frame for coordinate ``i`` of ``state``, in place. Returns ``(link, prior_p, prior_v,
    c00, c01, c10, c11)``: whether the new estimate continues the previous one, the prediction it
    was updated from and the RTS gain of the previous frame (zeros when not linked)."""
    p = state[i, P_COL]
    v = state[i, V_COL]
    pxx = state[i, PXX_COL]
    pxv = state[i, PXV_COL]
    pvv = state[i, PVV_COL]
    h = dt if dt > 0.0 else 0.0
    gap = state[i, GAP_COL] + h
    have = not math.isnan(p)
    # Predict: F x, F P F' + Q (dt³ as products: ** may round differently compiled).
    if have and h > 0.0:
        h2 = h * h
        ap = p + h * v
        av = v
        axx = pxx + h * (2.0 * pxv + h * pvv) + q * (h2 * h / 3.0)
        axv = pxv + h * pvv + q * (h2 * 0.5)
        avv = pvv + q * h
    else:
        ap, av, axx, axv, avv = p, v, pxx, pxv, pvv
    link = False
    if math.isnan(z):
        if gap > MAX_GAP_S:              # lost: no estimate until the next measurement
            np_, nv, nxx, nxv, nvv = np.nan, np.nan, np.nan, np.nan, np.nan
        else:
            np_, nv, nxx, nxv, nvv = ap, av, axx, axv, avv
            link = have
    elif not have or gap > MAX_GAP_S:    # (re)start from the measurement
        np_, nv, nxx, nxv, nvv = z, 0.0, r, 0.0, START_VELOCITY_VAR
        gap = 0.0
    else:                                # update with H = [1, 0]
        s = axx + r
        kx = axx / s
        kv = axv / s
        y = z - ap
        np_ = ap + kx * y
        nv = av + kv * y
        nxx = axx - kx * axx
        nxv = axv - kx * axv
        nvv = avv - kv * axv
        gap = 0.0
        link = True
    c00 = c01 = c10 = c11 = 0.0
    if link:
        # C = P F' (F P F' + Q)⁻¹ with P the previous filtered covariance.
        a00 = pxx + h * pxv
        a01 = pxv
        a10 = pxv + h * pvv
        a11 = pvv
        det = axx * avv - axv * axv
        c00 = (a00 * avv - a01 * axv) / det
        c01 = (a01 * axx - a00 * axv) / det
        c10 = (a10 * avv - a11 * axv) / det
        c11 = (a11 * axx - a10 * axv) / det
    state[i, P_COL] = np_
    state[i, V_COL] = nv
    state[i, PXX_COL] = nxx
    state[i, PXV_COL] = nxv
    state[i, PVV_COL] = nvv
    state[i, GAP_COL] = gap
    return link, ap, av, c00, c01, c10, c11


@njit(cache=True)
def kalman_step(state: np.ndarray, z: np.ndarray, r: np.ndarray, q: np.ndarray, dt: float) -> None:
    """One causal frame for every coordinate, in place on ``state (n, STATE_COLS)``.

    ``z (n,)`` measured positions (m, NaN = not measured), ``r (n,)`` their variances (m²),
    ``q (n,)`` process noise densities (m²/s³), ``dt`` seconds since the previous frame. The
    filtered positions are then ``state[:, P_COL]`` (NaN where there is no estimate).
    """
    for i in range(state.shape[0]):
        _step(state, i, z[i], r[i], q[i], dt)


def fixed_lag_state(n: int, lag: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Fresh fixed-lag smoother buffers for ``n`` coordinates and a lag of ``lag`` frames:
    ``(state (n, STATE_COLS), hist (lag + 1, n, HIST_COLS), meta (META_LEN,) int64)``."""
    if isinstance(lag, bool) or not isinstance(lag, (int, np.integer)) or lag < 0:
        raise ValueError(f"fixed-lag smoother: lag must be an int >= 0 frames (got {lag!r})")
    hist = np.zeros((int(lag) + 1, n, HIST_COLS))
    return kalman_state(n), hist, np.zeros(META_LEN, np.int64)


@njit(cache=True)
def _smooth_back(hist, newest, frame, out):
    """RTS backward pass over the history from frame ``newest`` to frame ``frame``; its positions
    into ``out (n,)``. xs_f = x_f + C_f (xs_{f+1} − x_{f+1|f}); only means are needed for that."""
    slots = hist.shape[0]
    for i in range(hist.shape[1]):
        s = newest % slots
        sp = hist[s, i, H_P]
        sv = hist[s, i, H_V]
        for f in range(newest, frame, -1):
            s = f % slots
            b = (f - 1) % slots
            if hist[s, i, H_LINK] != 0.0:
                dp = sp - hist[s, i, H_PRIOR_P]
                dv = sv - hist[s, i, H_PRIOR_V]
                sp = hist[b, i, H_P] + hist[s, i, H_C00] * dp + hist[s, i, H_C01] * dv
                sv = hist[b, i, H_V] + hist[s, i, H_C10] * dp + hist[s, i, H_C11] * dv
            else:                        # the frame before ends its run: nothing later informs it
                sp = hist[b, i, H_P]
                sv = hist[b, i, H_V]
        out[i] = sp


@njit(cache=True)
def fixed_lag_push(state: np.ndarray, hist: np.ndarray, meta: np.ndarray, z: np.ndarray,
                   r: np.ndarray, q: np.ndarray, dt: float, out: np.ndarray) -> bool:
    """Push one frame (``z, r, q, dt`` as in :func:`kalman_step`) into a fixed-lag smoother made by
    :func:`fixed_lag_state`. Once more than ``lag`` frames are held, writes into ``out (n,)`` the
    RTS-smoothed positions of the oldest held frame (``lag`` frames back, given every frame up to
    this one) and returns True; otherwise returns False. With lag 0 that is the causal filter."""
    slots = hist.shape[0]
    k = meta[M_PUSHED]
    s = k % slots
    for i in range(state.shape[0]):
        link, ap, av, c00, c01, c10, c11 = _step(state, i, z[i], r[i], q[i], dt)
        hist[s, i, H_P] = state[i, P_COL]
        hist[s, i, H_V] = state[i, V_COL]
        hist[s, i, H_PRIOR_P] = ap
        hist[s, i, H_PRIOR_V] = av
        hist[s, i, H_C00] = c00
        hist[s, i, H_C01] = c01
        hist[s, i, H_C10] = c10
        hist[s, i, H_C11] = c11
        hist[s, i, H_LINK] = 1.0 if link else 0.0
    meta[M_PUSHED] = k + 1
    if k + 1 - meta[M_EMITTED] < slots:
        return False
    _smooth_back(hist, k, meta[M_EMITTED], out)
    meta[M_EMITTED] += 1
    return True


@njit(cache=True)
def fixed_lag_flush(state: np.ndarray, hist: np.ndarray, meta: np.ndarray, out: np.ndarray) -> bool:
    """At the end of a stream: the oldest frame still held, smoothed with the frames after it that
    exist, into ``out (n,)``; True, or False when none is held. Call until False (at most ``lag``
    times). Pushing again afterwards continues the stream (the lag fills again)."""
    k = meta[M_PUSHED]
    e = meta[M_EMITTED]
    if e >= k:
        return False
    _smooth_back(hist, k - 1, e, out)
    meta[M_EMITTED] = e + 1
    return True


@njit(cache=True)
def rts_smooth(t: np.ndarray, Z: np.ndarray, R: np.ndarray, q: np.ndarray, out: np.ndarray) -> None:
    """Offline: the forward filter then the Rauch–Tung–Striebel backward pass over a whole sequence.

    ``t (N,)`` seconds, ``Z (N, n)`` measured positions (m, NaN = missing), ``R (N, n)`` their
    variances (m²), ``q (n,)`` process noise densities (m²/s³); smoothed positions into
    ``out (N, n)`` (NaN where the forward filter has no estimate). The MAX_GAP_S restarts split a
    coordinate into independent runs, each smoothed on its own. Memory: 5 floats and a flag per
    frame and coordinate besides ``out`` (about 80 MB for 20,000 frames × 99).
    """
    N = Z.shape[0]
    n = Z.shape[1]
    if N == 0:
        return
    state = np.empty((n, STATE_COLS))
    kalman_reset(state)
    work = np.empty((N, n, _W_COLS))
    link = np.zeros((N, n), np.bool_)   # link[k, i]: frame k + 1 continues frame k
    for k in range(N):
        dt = t[k] - t[k - 1] if k > 0 else 0.0
        for i in range(n):
            lk, ap, av, c00, c01, c10, c11 = _step(state, i, Z[k, i], R[k, i], q[i], dt)
            out[k, i] = state[i, P_COL]
            work[k, i, _W_V] = state[i, V_COL]
            if k > 0:
                link[k - 1, i] = lk
                work[k - 1, i, _W_C00] = c00
                work[k - 1, i, _W_C01] = c01
                work[k - 1, i, _W_C10] = c10
                work[k - 1, i, _W_C11] = c11
    sv = np.empty(n)
    for i in range(n):
        sv[i] = work[N - 1, i, _W_V]
    for k in range(N - 2, -1, -1):
        dt = t[k + 1] - t[k]
        h = dt if dt > 0.0 else 0.0
        for i in range(n):
            p = out[k, i]
            v = work[k, i, _W_V]
            if link[k, i]:
                # The prior of frame k + 1, as the forward pass formed it (no prediction if h = 0).
                ap = p + h * v if h > 0.0 else p
                dp = out[k + 1, i] - ap
                dv = sv[i] - v
                out[k, i] = p + work[k, i, _W_C00] * dp + work[k, i, _W_C01] * dv
                sv[i] = v + work[k, i, _W_C10] * dp + work[k, i, _W_C11] * dv
            else:
                sv[i] = v


MIN_VISIBILITY = 0.05
"""Visibility floor in :func:`measurement_variance`: caps the inflation at 20× the std (400× the
variance), so a doubtful landmark is trusted little but never ignored, and nothing divides by 0."""


@njit(cache=True)
def measurement_variance(sigma: np.ndarray, vis: np.ndarray, out: np.ndarray) -> None:
    """Per-coordinate measurement variances r (m²) from per-landmark standard deviations ``sigma
    (m,)`` (m) and visibilities ``vis (m,)``, into ``out (m·d,)``: coordinate j of landmark i is
    ``out[i·d + j]`` (a ``(m, d)`` landmark array flattened row-major), ``d = out.size // m``.

    r = sigma² / max(vis, MIN_VISIBILITY)²: MediaPipe's visibility is the probability that the
    landmark is in view (not occluded), so a landmark it doubts gets a wider measurement noise and
    the filter leans on its prediction instead; a NaN visibility counts as the floor.
    """
    m = sigma.shape[0]
    d = out.shape[0] // m
    for i in range(m):
        w = vis[i]
        if not (w > MIN_VISIBILITY):     # (also NaN)
            w = MIN_VISIBILITY
        ri = (sigma[i] / w) * (sigma[i] / w)
        for j in range(d):
            out[i * d + j] = ri

"""The constant-velocity Kalman filter and smoothers of core.filters against filterpy (the outside
oracle: its KalmanFilter with the same F, H, Q, R and its RTS smoother), frame by frame and
coordinate by coordinate. Only the start / restart / lost rules (MAX_GAP_S) are posebridge's own:
the reference below applies them as documented, and filterpy does every filter and smoother step.

filterpy's FixedLagSmoother is not used: its smoother gain is formed from the posterior covariance,
so it does not give the RTS estimate (checked by hand against rts_smoother on truncated sequences);
the fixed lag is checked against rts_smoother on the frames up to each pushed frame instead.
"""
from __future__ import annotations

import json
import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from filterpy.common import Q_continuous_white_noise
from filterpy.kalman import KalmanFilter

from posebridge.core import filters as kf
from posebridge.core.filters import (GAP_COL, MAX_GAP_S, P_COL, PVV_COL, PXV_COL, PXX_COL,
                          START_VELOCITY_VAR, STATE_COLS, V_COL)

ROOT = Path(__file__).resolve().parents[1]


# --- the reference -------------------------------------------------------------------------------

def _runs(t: np.ndarray, z: np.ndarray) -> list[list[int]]:
    """The documented rules for one coordinate: runs of frames, each one independent filter. A run
    starts at a measurement with no estimate before it or more than MAX_GAP_S (sum of the positive
    dt's) after the last measurement; unmeasured frames within MAX_GAP_S continue it; others are in
    no run (no estimate)."""
    runs, cur, gap = [], None, math.inf
    for k in range(len(t)):
        gap += max(t[k] - t[k - 1], 0.0) if k else 0.0
        if math.isnan(z[k]):
            if cur is not None and gap > MAX_GAP_S:
                cur = None
            if cur is not None:
                cur.append(k)
        else:
            if cur is None or gap > MAX_GAP_S:
                cur = []
                runs.append(cur)
            cur.append(k)
            gap = 0.0
    return runs


def _filterpy_run(t, z, r, q, frames, smooth):
    """filterpy over one run: filtered (or RTS-smoothed) states (len, 2) and covariances (len, 2, 2)."""
    f = KalmanFilter(dim_x=2, dim_z=1)
    f.H = np.array([[1.0, 0.0]])
    k0 = frames[0]
    f.x = np.array([z[k0], 0.0])
    f.P = np.diag([r[k0], START_VELOCITY_VAR])
    xs, ps, Fs, Qs = [f.x.copy()], [f.P.copy()], [np.eye(2)], [np.zeros((2, 2))]
    for a, b in zip(frames[:-1], frames[1:]):
        h = sum(max(t[j] - t[j - 1], 0.0) for j in range(a + 1, b + 1))
        F = np.array([[1.0, h], [0.0, 1.0]])
        Q = Q_continuous_white_noise(dim=2, dt=h, spectral_density=q)
        f.predict(F=F, Q=Q)
        f.update(None if math.isnan(z[b]) else z[b], R=r[b])
        xs.append(f.x.copy())
        ps.append(f.P.copy())
        Fs.append(F)
        Qs.append(Q)
    xs, ps = np.array(xs), np.array(ps)
    if smooth and len(frames) > 1:
        xs, ps, _, _ = f.rts_smoother(xs, ps, Fs, Qs)   # the method: Fs[k + 1] takes k to k + 1
    return xs, ps


def _reference(t, Z, R, q, smooth):
    """(N, n) positions and (N, n, 2, 2) covariances by filterpy; NaN where there is no estimate."""
    N, n = Z.shape
    x = np.full((N, n, 2), np.nan)
    P = np.full((N, n, 2, 2), np.nan)
    for i in range(n):
        for frames in _runs(t, Z[:, i]):
            xs, ps = _filterpy_run(t, Z[:, i], R[:, i], q[i], frames, smooth)
            x[frames, i] = xs
            P[frames, i] = ps
    return x, P


def _data(seed: int = 0, N: int = 70, n: int = 5):
    """Random motion with varying dt (a duplicate and an out-of-order timestamp among them),
    short NaN gaps, one gap longer than MAX_GAP_S, one coordinate unmeasured at the start,
    per-frame r and per-coordinate q."""
    rng = np.random.default_rng(seed)
    dt = rng.uniform(0.02, 0.05, N)
    dt[10] = 0.0
    dt[20] = -0.01
    t = np.cumsum(dt)
    truth = np.cumsum(rng.normal(0.0, 0.02, (N, n)), axis=0) + rng.normal(0.0, 0.3, n)
    sd = rng.uniform(0.005, 0.03, (N, n))
    Z = truth + rng.normal(0.0, 1.0, (N, n)) * sd
    Z[rng.random((N, n)) < 0.12] = np.nan
    Z[30:45, 0] = np.nan                        # ≥ 14 frames ≥ 0.28 s: lost, then restarts
    Z[:8, n - 1] = np.nan                       # no estimate until frame 8
    q = rng.uniform(1.0, 50.0, n)
    return t, Z, sd * sd, q


def _causal(t, Z, R, q):
    N, n = Z.shape
    state = kf.kalman_state(n)
    out = np.empty((N, n, STATE_COLS))
    for k in range(N):
        kf.kalman_step(state, Z[k], R[k], q, float(t[k] - t[k - 1]) if k else 0.0)
        out[k] = state
    return out


def _assert_close(a, b, tol=1e-9):
    """Equal within tol (relative to max(1, |b|)), with NaN exactly where the reference has NaN."""
    np.testing.assert_array_equal(np.isnan(a), np.isnan(b))
    ok = ~np.isnan(b)
    assert np.all(np.abs(a[ok] - b[ok]) <= tol * np.maximum(1.0, np.abs(b[ok])))


# --- against filterpy ----------------------------------------------------------------------------

@pytest.mark.parametrize("seed", [0, 1])
def test_causal_step_matches_filterpy(seed):
    t, Z, R, q = _data(seed)
    got = _causal(t, Z, R, q)
    x, P = _reference(t, Z, R, q, smooth=False)
    _assert_close(got[:, :, P_COL], x[..., 0])
    _assert_close(got[:, :, V_COL], x[..., 1])
    _assert_close(got[:, :, PXX_COL], P[..., 0, 0])
    _assert_close(got[:, :, PXV_COL], P[..., 0, 1])
    _assert_close(got[:, :, PVV_COL], P[..., 1, 1])
    assert np.isnan(got[:8, -1, P_COL]).all() and not np.isnan(got[8:, -1, P_COL]).any()


@pytest.mark.parametrize("seed", [0, 1])
def test_rts_smooth_matches_filterpy(seed):
    t, Z, R, q = _data(seed)
    out = np.empty(Z.shape)
    kf.rts_smooth(t, Z, R, q, out)
    x, _ = _reference(t, Z, R, q, smooth=True)
    _assert_close(out, x[..., 0])
    # Smoothing does something: it is not the causal filter.
    assert np.nanmax(np.abs(out - _causal(t, Z, R, q)[:, :, P_COL])) > 1e-3


@pytest.mark.parametrize("lag", [0, 1, 2, 3])
def test_fixed_lag_is_rts_over_the_frames_so_far(lag):
    """Frame k − lag as the RTS smoother gives it from frames 0…k; at the end, flush gives the held
    frames as the RTS smoother over the whole stream does."""
    t, Z, R, q = _data(3, N=45)
    N, n = Z.shape
    state, hist, meta = kf.fixed_lag_state(n, lag)
    got = np.full((N, n), np.inf)
    emitted, buf = 0, np.empty(n)
    for k in range(N):
        ready = kf.fixed_lag_push(state, hist, meta, Z[k], R[k], q,
                                  float(t[k] - t[k - 1]) if k else 0.0, buf)
        assert ready == (k >= lag)
        if ready:
            ref, _ = _reference(t[:k + 1], Z[:k + 1], R[:k + 1], q, smooth=True)
            _assert_close(buf, ref[k - lag, :, 0])
            got[emitted] = buf
            emitted += 1
    while kf.fixed_lag_flush(state, hist, meta, buf):
        got[emitted] = buf
        emitted += 1
    assert emitted == N
    full, _ = _reference(t, Z, R, q, smooth=True)
    _assert_close(got[N - lag:], full[N - lag:, :, 0])
    if lag == 0:
        np.testing.assert_array_equal(got, _causal(t, Z, R, q)[:, :, P_COL])


def test_fixed_lag_stream_shorter_than_the_lag():
    t, Z, R, q = _data(4)
    t, Z, R = t[:2], Z[:2], R[:2]
    state, hist, meta = kf.fixed_lag_state(Z.shape[1], 3)
    buf = np.empty(Z.shape[1])
    assert not kf.fixed_lag_push(state, hist, meta, Z[0], R[0], q, 0.0, buf)
    assert not kf.fixed_lag_push(state, hist, meta, Z[1], R[1], q, float(t[1] - t[0]), buf)
    full, _ = _reference(t, Z, R, q, smooth=True)
    for k in range(2):
        assert kf.fixed_lag_flush(state, hist, meta, buf)
        _assert_close(buf, full[k, :, 0])
    assert not kf.fixed_lag_flush(state, hist, meta, buf)


def test_fixed_lag_bad_lag_is_one_clear_error():
    for bad in (-1, 1.5, True):
        with pytest.raises(ValueError, match="lag must be an int >= 0"):
            kf.fixed_lag_state(3, bad)


# --- the documented rules ------------------------------------------------------------------------

def _one(z, dt=1 / 30, r=1e-4, q=5.0):
    """Causal states (N, STATE_COLS) of one coordinate."""
    z = np.asarray(z, float)
    t = np.arange(len(z)) * dt
    return _causal(t, z[:, None], np.full((len(z), 1), r), np.array([q]))[:, 0]


def test_max_gap_loses_the_estimate_and_restarts_from_the_next_measurement():
    dt = 1 / 30
    held = int(MAX_GAP_S / dt)                 # unmeasured frames still within MAX_GAP_S
    z = [0.01 * k for k in range(20)] + [np.nan] * (held + 3) + [2.0, 2.01]
    s = _one(z, dt)
    k_last = 19
    # Within the gap: the constant-velocity prediction from the last estimate.
    for j in range(1, held + 1):
        np.testing.assert_allclose(s[k_last + j, P_COL], s[k_last, P_COL] + j * dt * s[k_last, V_COL],
                                   rtol=0, atol=1e-12)
    # Beyond it: no estimate at all (nothing to run away), the gap still counted.
    lost = s[k_last + held + 1: k_last + held + 4]
    assert np.isnan(lost[:, :GAP_COL]).all() and (lost[:, GAP_COL] > MAX_GAP_S).all()
    # The next measurement starts afresh.
    k = k_last + held + 4
    np.testing.assert_array_equal(s[k], [2.0, 0.0, 1e-4, 0.0, START_VELOCITY_VAR, 0.0])


def test_runs_split_by_a_long_gap_are_smoothed_independently():
    t, Z, R, q = _data(5, N=60, n=1)
    Z[25:40] = np.nan
    a = np.empty(Z.shape)
    kf.rts_smooth(t, Z, R, q, a)
    Z2 = Z.copy()
    Z2[:25] += 1.0                              # change only the first run
    b = np.empty(Z.shape)
    kf.rts_smooth(t, Z2, R, q, b)
    np.testing.assert_array_equal(a[40:], b[40:])
    assert np.isnan(a[25:40]).any()


def test_duplicate_and_backward_timestamps_do_not_predict():
    s = kf.kalman_state(1)
    r, q = np.array([1e-4]), np.array([5.0])
    kf.kalman_step(s, np.array([0.0]), r, q, 0.0)
    kf.kalman_step(s, np.array([0.03]), r, q, 1 / 30)
    before = s.copy()
    for dt in (0.0, -0.02):                     # unmeasured: nothing changes, not even the gap
        kf.kalman_step(s, np.array([np.nan]), r, q, dt)
        np.testing.assert_array_equal(s, before)
    # Measured at the same time: fused without prediction (the position variance shrinks as
    # for two measurements of one value).
    kf.kalman_step(s, np.array([0.04]), r, q, 0.0)
    pxx = before[0, PXX_COL]
    np.testing.assert_allclose(s[0, PXX_COL], pxx * 1e-4 / (pxx + 1e-4), rtol=1e-12)
    np.testing.assert_allclose(s[0, P_COL], before[0, P_COL]
                               + pxx / (pxx + 1e-4) * (0.04 - before[0, P_COL]), rtol=1e-12)


def test_all_nan_input_gives_nan_output_and_no_other_nan():
    N, n = 20, 3
    t = np.arange(N) / 30
    Z = np.full((N, n), np.nan)
    R = np.full((N, n), 1e-4)
    q = np.full(n, 5.0)
    s = _causal(t, Z, R, q)
    assert np.isnan(s[:, :, :GAP_COL]).all() and np.isinf(s[:, :, GAP_COL]).all()
    out = np.zeros((N, n))
    kf.rts_smooth(t, Z, R, q, out)
    assert np.isnan(out).all()
    state, hist, meta = kf.fixed_lag_state(n, 2)
    buf = np.zeros(n)
    for k in range(N):
        if kf.fixed_lag_push(state, hist, meta, Z[k], R[k], q, 1 / 30, buf):
            assert np.isnan(buf).all()
    # And a measurement afterwards starts the coordinate at once; nothing else is NaN.
    kf.fixed_lag_push(state, hist, meta, np.array([1.0, np.nan, 3.0]), R[0], q, 1 / 30, buf)
    np.testing.assert_array_equal(state[:, P_COL], [1.0, np.nan, 3.0])
    assert not np.isnan(state[[0, 2]]).any()


def test_empty_sequence():
    out = np.empty((0, 4))
    kf.rts_smooth(np.empty(0), np.empty((0, 4)), np.empty((0, 4)), np.ones(4), out)


def test_measurement_variance():
    sigma = np.array([0.01, 0.02, 0.03, 0.04])
    vis = np.array([1.0, 0.5, 0.0, np.nan])
    out = np.empty(12)
    kf.measurement_variance(sigma, vis, out)
    want = np.array([0.01 ** 2, (0.02 / 0.5) ** 2, (0.03 / 0.05) ** 2, (0.04 / 0.05) ** 2])
    np.testing.assert_allclose(out.reshape(4, 3), np.repeat(want[:, None], 3, axis=1), rtol=1e-12)


# --- numba: the same numbers uncompiled, and the on-disk cache ------------------------------------

_SCRIPT = r"""
import json, sys
import numpy as np
sys.path.insert(0, {root!r})
sys.path.insert(0, {tests!r})
from test_filters_kalman import _data, _causal
from posebridge.core import filters as kf
t, Z, R, q = _data(7, N=40, n=4)
c = _causal(t, Z, R, q)
o = np.empty(Z.shape)
kf.rts_smooth(t, Z, R, q, o)
state, hist, meta = kf.fixed_lag_state(4, 2)
fl, buf = [], np.empty(4)
for k in range(len(t)):
    if kf.fixed_lag_push(state, hist, meta, Z[k], R[k], q, float(t[k] - t[k - 1]) if k else 0.0, buf):
        fl.append(buf.copy())
while kf.fixed_lag_flush(state, hist, meta, buf):
    fl.append(buf.copy())
np.savez({out!r}, causal=c, rts=o, lag=np.array(fl))
hits = {{f.__name__: sum(f.stats.cache_hits.values()) if hasattr(f, "stats") else 0
        for f in (kf.kalman_step, kf.rts_smooth, kf.fixed_lag_push, kf.fixed_lag_flush)}}
misses = {{f.__name__: sum(f.stats.cache_misses.values()) if hasattr(f, "stats") else 0
          for f in (kf.kalman_step, kf.rts_smooth, kf.fixed_lag_push, kf.fixed_lag_flush)}}
print(json.dumps({{"hits": hits, "misses": misses}}))
"""


def _run_script(tmp_path: Path, name: str, **env) -> tuple[dict, dict]:
    out = tmp_path / f"{name}.npz"
    code = _SCRIPT.format(root=str(ROOT), tests=str(ROOT / "tests"), out=str(out))
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         env={**os.environ, **env}, timeout=600)
    assert res.returncode == 0, res.stderr[-2000:]
    return json.loads(res.stdout.strip().splitlines()[-1]), dict(np.load(out))


def test_uncompiled_gives_the_same_numbers(tmp_path):
    _, jit = _run_script(tmp_path, "jit", NUMBA_CACHE_DIR=str(tmp_path / "cache"))
    _, py = _run_script(tmp_path, "py", NUMBA_DISABLE_JIT="1")
    for key in ("causal", "rts", "lag"):
        np.testing.assert_array_equal(jit[key], py[key])


def test_a_second_process_loads_the_compiled_code_from_the_cache(tmp_path):
    cache = str(tmp_path / "cache")
    first, _ = _run_script(tmp_path, "a", NUMBA_CACHE_DIR=cache)
    second, _ = _run_script(tmp_path, "b", NUMBA_CACHE_DIR=cache)
    assert all(v > 0 for v in first["misses"].values())       # compiled and saved
    assert all(v == 0 for v in second["misses"].values())     # ... and loaded, not compiled
    assert all(v > 0 for v in second["hits"].values())


def test_a_jump_restarts_instead_of_being_smoothed_across():
    """A measurement more than MAX_JUMP_M from its prediction (a teleport: a tracking glitch, a cut,
    a mocap clip's T-pose first frame) restarts the coordinate: the causal output takes it as is,
    and the offline smoother treats the frames before and after it as two independent runs."""
    from posebridge.core.filters import MAX_JUMP_M, kalman_state, kalman_step, rts_smooth
    rng = np.random.default_rng(3)
    N = 40
    t = np.arange(N) / 30.0
    truth = 0.1 * np.sin(2 * np.pi * t)
    truth[20:] += 2.0 * MAX_JUMP_M                     # a teleport between frames 19 and 20
    Z = (truth + rng.normal(0.0, 0.005, N))[:, None]
    R = np.full((N, 1), 0.005 ** 2)
    q = np.array([5.0])
    state = kalman_state(1)
    out = []
    for k in range(N):
        kalman_step(state, Z[k], R[k], q, t[k] - t[k - 1] if k else 0.0)
        out.append(state[0, P_COL])
    assert out[20] == Z[20, 0]                         # restarted at the measurement
    whole, before, after = np.empty((N, 1)), np.empty((20, 1)), np.empty((N - 20, 1))
    rts_smooth(t, Z, R, q, whole)
    rts_smooth(t[:20], Z[:20], R[:20], q, before)
    rts_smooth(t[20:], Z[20:], R[20:], q, after)
    assert np.array_equal(whole[:20], before) and np.array_equal(whole[20:], after)

"""Temporal filters and the component-form quaternion math the solver's two paths share."""
from __future__ import annotations

import math

import numpy as np
import pytest

from core import quat
from core.filters import OneEuroFilter, linear_recurrence


def _mediapipe_one_euro(t, x, min_cutoff, beta, d_cutoff):
    """MediaPipe's OneEuroFilter::Apply (mediapipe/util/filtering/one_euro_filter.cc), transcribed
    for one scalar: the speed is taken from the last *raw* value; LowPassFilter keeps
    ``stored = alpha·value + (1 − alpha)·stored`` and its first value unchanged. One deliberate
    difference: where MediaPipe returns the raw value for a timestamp that does not increase,
    posebridge repeats the last output (a duplicated frame must not jump)."""
    def alpha(cutoff, rate):
        te = 1.0 / rate
        tau = 1.0 / (2 * math.pi * cutoff)
        return 1.0 / (1.0 + tau / te)

    out, last_t, raw, xs, dxs = [], None, None, None, None
    for ti, v in zip(t, x):
        if last_t is not None and ti <= last_t:
            out.append(xs)
            continue
        rate = 1.0 / (ti - last_t) if last_t is not None else None
        dv = (v - raw) * rate if raw is not None else 0.0
        a = alpha(d_cutoff, rate) if rate else 1.0
        dxs = dv if dxs is None else a * dv + (1 - a) * dxs
        cutoff = min_cutoff + beta * abs(dxs)
        a = alpha(cutoff, rate) if rate else 1.0
        xs = v if xs is None else a * v + (1 - a) * xs
        raw, last_t = v, ti
        out.append(xs)
    return np.array(out)


@pytest.mark.parametrize("params", [(0.5, 5.0, 1.0), (0.1, 40.0, 1.0), (1.0, 0.0, 1.0)])  # ours, MediaPipe's, no speed term
def test_one_euro_matches_mediapipe_and_its_batch_form(params):
    rng = np.random.default_rng(1)
    n = 700
    t = np.cumsum(rng.uniform(0.02, 0.05, n))
    t[100] = t[99]          # a repeated timestamp
    t[300] = t[297]         # one that goes back
    x = np.cumsum(rng.normal(0, 0.03, (n, 4)), axis=0)
    ref = np.stack([_mediapipe_one_euro(t, x[:, j], *params) for j in range(4)], axis=1)
    step = OneEuroFilter(*params)
    a = np.stack([step(float(t[i]), x[i]).copy() for i in range(n)])
    assert np.abs(a - ref).max() < 1e-12
    batch = OneEuroFilter(*params)
    cuts = [0, 1, 37, 300, 301, 650, 700]      # continuing across calls, including 1-sample calls
    parts = [batch.run(t[s:e], x[s:e]) for s, e in zip(cuts[:-2], cuts[1:-1])]
    parts += [np.stack([batch(float(t[i]), x[i]).copy() for i in range(650, 700)])]   # then live steps
    b = np.concatenate(parts)
    assert np.abs(b - ref).max() < 1e-12
    assert np.abs(np.diff(ref, axis=0)).mean() < np.abs(np.diff(x, axis=0)).mean()  # it smooths


def test_one_euro_rejects_meaningless_settings():
    with pytest.raises(ValueError, match="beta"):
        OneEuroFilter(0.5, -1.0, 1.0)


@pytest.mark.parametrize("n", [1, 15, 16, 17, 1000])
@pytest.mark.parametrize("kind", ["real", "complex", "per-row"])
def test_linear_recurrence_equals_the_loop(n, kind):
    rng = np.random.default_rng(n)
    a = rng.uniform(0.0, 1.0, (n, 3))
    a[::5] = 0.0                               # resets, as a bent limb gives
    b = rng.normal(size=(n, 3))
    y0 = rng.normal(size=3)
    if kind == "complex":
        a = a * np.exp(1j * rng.uniform(0, 2 * np.pi, (n, 3)))
        b = b + 1j * rng.normal(size=(n, 3))
    if kind == "per-row":
        a = a[:, :1]
    y, ref = linear_recurrence(a, b, y0), np.empty(b.shape, dtype=np.result_type(a, b))
    cur = y0
    for i in range(n):
        cur = a[i] * cur + b[i]
        ref[i] = cur
    assert y.shape == ref.shape and np.abs(y - ref).max() < 1e-12


def test_component_form_matches_the_array_functions():
    """The same formulas on floats (live) and on arrays (batch) as quat's array functions."""
    rng = np.random.default_rng(4)
    q = quat.normalize(rng.normal(size=(400, 4)))
    q[:50] = quat.from_axis_angle(quat.normalize(rng.normal(size=(50, 3))), rng.uniform(2.2, 3.14, 50))  # w < ½
    mats = quat.to_matrix(q)
    axis = quat.normalize(rng.normal(size=3))
    v = rng.normal(size=(400, 3))
    qs = np.where(q[:, 3:] < 0, -q, q)
    for m, rows in ((quat.ARRAY, lambda a: tuple(a.T)), (quat.SCALAR, None)):
        if rows is None:
            got = np.array([quat.from_matrix_parts(*mats[i].ravel(), m) for i in range(len(q))])
            pw = np.array([quat.power_parts(tuple(q[i]), 0.3, m) for i in range(len(q))])
            rot = np.array([quat.rotate_parts(tuple(q[i]), tuple(v[i])) for i in range(len(q))])
            tw = np.array([np.concatenate(quat.twist_parts(tuple(q[i]), tuple(axis), m)) for i in range(len(q))])
        else:
            got = np.stack(quat.from_matrix_parts(*np.moveaxis(mats.reshape(-1, 9), 1, 0), m), axis=1)
            pw = np.stack(quat.power_parts(rows(q), 0.3, m), axis=1)
            rot = np.stack(quat.rotate_parts(rows(q), rows(v)), axis=1)
            tw = np.concatenate([np.stack(p, axis=1) for p in quat.twist_parts(rows(q), tuple(axis), m)], axis=1)
        assert np.abs(got - qs).max() < 1e-7                         # w ≥ 0, both branches
        big = qs[:, 3] > 0.5
        assert np.abs(got[big] - qs[big]).max() < 1e-14              # exact under 120°
        assert np.abs(pw - quat.power(q, 0.3)).max() < 1e-12
        assert np.abs(rot - quat.rotate(q, v)).max() < 1e-12
        t_ref, s_ref = quat.swing_twist(q, axis)
        assert np.abs(tw - np.concatenate((t_ref, s_ref), axis=1)).max() < 1e-12
    a, b = quat.normalize(rng.normal(size=(2, 50, 4)))
    assert np.abs(np.stack(quat.mul_parts(tuple(a.T), tuple(b.T)), 1) - quat.mul(a, b)).max() < 1e-14
    assert np.abs(np.stack(quat.conj_mul_parts(tuple(a.T), tuple(b.T)), 1) - quat.mul(quat.conj(a), b)).max() < 1e-14

"""Quaternion math, vectorised over leading axes.

Hamilton convention, stored ``[x, y, z, w]`` (CONTRACT.md). ``mul(a, b)`` applies ``b`` first, then
``a`` (as matrices ``A @ B``). All functions accept arrays of shape ``(..., 4)`` / ``(..., 3)``.
"""
from __future__ import annotations

import numpy as np

IDENTITY = np.array([0.0, 0.0, 0.0, 1.0])
_EPS = 1e-12


def identity(shape: tuple[int, ...] = ()) -> np.ndarray:
    q = np.zeros(shape + (4,))
    q[..., 3] = 1.0
    return q


def mul(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Hamilton product ``a ⊗ b``."""
    a = np.asarray(a, dtype=np.float64)
    b = np.asarray(b, dtype=np.float64)
    ax, ay, az, aw = a[..., 0], a[..., 1], a[..., 2], a[..., 3]
    bx, by, bz, bw = b[..., 0], b[..., 1], b[..., 2], b[..., 3]
    out = np.empty(np.broadcast_shapes(a.shape, b.shape))
    out[..., 0] = aw * bx + ax * bw + ay * bz - az * by
    out[..., 1] = aw * by - ax * bz + ay * bw + az * bx
    out[..., 2] = aw * bz + ax * by - ay * bx + az * bw
    out[..., 3] = aw * bw - ax * bx - ay * by - az * bz
    return out


def cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Cross product over the last axis (``np.cross`` without its per-call overhead)."""
    ax, ay, az = a[..., 0], a[..., 1], a[..., 2]
    bx, by, bz = b[..., 0], b[..., 1], b[..., 2]
    out = np.empty(np.broadcast_shapes(np.shape(a), np.shape(b)))
    out[..., 0] = ay * bz - az * by
    out[..., 1] = az * bx - ax * bz
    out[..., 2] = ax * by - ay * bx
    return out


def conj(q: np.ndarray) -> np.ndarray:
    """Inverse of a unit quaternion."""
    q = np.array(q, dtype=np.float64)
    q[..., :3] *= -1.0
    return q


inv = conj


def normalize(q: np.ndarray) -> np.ndarray:
    q = np.asarray(q, dtype=np.float64)
    n = np.linalg.norm(q, axis=-1, keepdims=True)
    return q / np.maximum(n, _EPS)


def rotate(q: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Rotate vectors ``v (..., 3)`` by unit quaternions ``q (..., 4)``."""
    q = np.asarray(q, dtype=np.float64)
    v = np.asarray(v, dtype=np.float64)
    u = q[..., :3]
    w = q[..., 3:4]
    t = 2.0 * cross(u, v)
    return v + w * t + cross(u, t)


def to_matrix(q: np.ndarray) -> np.ndarray:
    """``(..., 4)`` → ``(..., 3, 3)`` rotation matrices (column vectors)."""
    q = normalize(q)
    x, y, z, w = np.moveaxis(q, -1, 0)
    m = np.empty(q.shape[:-1] + (3, 3))
    m[..., 0, 0] = 1 - 2 * (y * y + z * z)
    m[..., 0, 1] = 2 * (x * y - z * w)
    m[..., 0, 2] = 2 * (x * z + y * w)
    m[..., 1, 0] = 2 * (x * y + z * w)
    m[..., 1, 1] = 1 - 2 * (x * x + z * z)
    m[..., 1, 2] = 2 * (y * z - x * w)
    m[..., 2, 0] = 2 * (x * z - y * w)
    m[..., 2, 1] = 2 * (y * z + x * w)
    m[..., 2, 2] = 1 - 2 * (x * x + y * y)
    return m


def from_matrix(m: np.ndarray) -> np.ndarray:
    """Rotation matrices ``(..., 3, 3)`` → unit quaternions (w ≥ 0), branch-free per element."""
    m = np.asarray(m, dtype=np.float64)
    m00, m11, m22 = m[..., 0, 0], m[..., 1, 1], m[..., 2, 2]
    # Four candidate magnitudes; take the largest for numerical stability.
    t = np.stack((1 + m00 - m11 - m22, 1 - m00 + m11 - m22, 1 - m00 - m11 + m22, 1 + m00 + m11 + m22), -1)
    k = np.argmax(t, axis=-1)
    s = np.sqrt(np.maximum(np.take_along_axis(t, k[..., None], -1)[..., 0], _EPS)) * 2.0
    c = np.stack((
        np.stack((s / 4, (m[..., 0, 1] + m[..., 1, 0]) / s, (m[..., 0, 2] + m[..., 2, 0]) / s, (m[..., 2, 1] - m[..., 1, 2]) / s), -1),
        np.stack(((m[..., 0, 1] + m[..., 1, 0]) / s, s / 4, (m[..., 1, 2] + m[..., 2, 1]) / s, (m[..., 0, 2] - m[..., 2, 0]) / s), -1),
        np.stack(((m[..., 0, 2] + m[..., 2, 0]) / s, (m[..., 1, 2] + m[..., 2, 1]) / s, s / 4, (m[..., 1, 0] - m[..., 0, 1]) / s), -1),
        np.stack(((m[..., 2, 1] - m[..., 1, 2]) / s, (m[..., 0, 2] - m[..., 2, 0]) / s, (m[..., 1, 0] - m[..., 0, 1]) / s, s / 4), -1),
    ), -2)
    q = np.take_along_axis(c, k[..., None, None], -2)[..., 0, :]
    q = normalize(q)
    return np.where(q[..., 3:4] < 0, -q, q)


def from_axis_angle(axis: np.ndarray, angle: np.ndarray) -> np.ndarray:
    """Rotation by ``angle`` radians about unit ``axis`` (right-hand rule)."""
    axis = np.asarray(axis, dtype=np.float64)
    half = 0.5 * np.asarray(angle, dtype=np.float64)[..., None]
    return np.concatenate((axis * np.sin(half), np.cos(half)), axis=-1)


def any_perpendicular(v: np.ndarray) -> np.ndarray:
    """A unit vector perpendicular to each ``v``."""
    v = np.asarray(v, dtype=np.float64)
    a = np.where(np.abs(v[..., :1]) < 0.9, np.array([1.0, 0, 0]), np.array([0, 1.0, 0]))
    p = cross(v, a)
    return p / np.maximum(np.linalg.norm(p, axis=-1, keepdims=True), _EPS)


def from_two_vectors(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The shortest rotation taking direction ``a`` to direction ``b``.

    Opposite vectors give a 180° turn about an axis perpendicular to ``a`` (not identity).
    """
    a = np.asarray(a, dtype=np.float64)
    b = np.asarray(b, dtype=np.float64)
    a = a / np.maximum(np.linalg.norm(a, axis=-1, keepdims=True), _EPS)
    b = b / np.maximum(np.linalg.norm(b, axis=-1, keepdims=True), _EPS)
    d = np.sum(a * b, axis=-1, keepdims=True)
    c = cross(a, b)
    q = np.concatenate((c, 1.0 + d), axis=-1)
    opposite = (1.0 + d) < 1e-9
    if np.any(opposite):
        flip = np.concatenate((any_perpendicular(a), np.zeros_like(d)), axis=-1)
        q = np.where(opposite, flip, q)
    return normalize(q)


def angle(q: np.ndarray) -> np.ndarray:
    """Rotation angle in radians, in [0, π]."""
    q = normalize(q)
    return 2.0 * np.arctan2(np.linalg.norm(q[..., :3], axis=-1), np.abs(q[..., 3]))


def angle_between(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Angle in radians of the rotation taking ``a`` to ``b``."""
    return angle(mul(conj(a), b))


def power(q: np.ndarray, t: float | np.ndarray) -> np.ndarray:
    """``q^t``: the same axis, ``t`` times the angle (shortest arc)."""
    q = normalize(q)
    q = np.where(q[..., 3:4] < 0, -q, q)
    v = q[..., :3]
    s = np.linalg.norm(v, axis=-1, keepdims=True)
    half = np.arctan2(s, q[..., 3:4])
    axis = v / np.maximum(s, _EPS)
    th = half * np.asarray(t, dtype=np.float64)[..., None] if np.ndim(t) else half * t
    return np.concatenate((axis * np.sin(th), np.cos(th)), axis=-1)


def slerp(a: np.ndarray, b: np.ndarray, t: float | np.ndarray) -> np.ndarray:
    """Spherical interpolation from ``a`` (t = 0) to ``b`` (t = 1), shortest arc."""
    return mul(a, power(mul(conj(a), b), t))


def swing_twist(q: np.ndarray, axis: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Split ``q = swing ⊗ twist`` = ``twist' ⊗ swing'``; returns ``(twist, swing)`` with
    ``q = twist ⊗ swing`` and ``twist`` a rotation about unit ``axis`` (same frame as ``q``)."""
    q = np.asarray(q, dtype=np.float64)
    axis = np.asarray(axis, dtype=np.float64)
    proj = np.sum(q[..., :3] * axis, axis=-1, keepdims=True) * axis
    tw = np.concatenate((proj, q[..., 3:4]), axis=-1)
    n = np.linalg.norm(tw, axis=-1, keepdims=True)
    tw = np.where(n < 1e-9, identity(q.shape[:-1]), tw / np.maximum(n, _EPS))
    return tw, mul(conj(tw), q)


def make_continuous(q: np.ndarray, prev: np.ndarray | None = None) -> np.ndarray:
    """Flip signs so each quaternion has dot ≥ 0 with the one before it.

    ``q``: ``(N, ..., 4)`` a sequence along axis 0; ``prev``: the quaternion(s) before ``q[0]``.
    """
    q = np.array(q, dtype=np.float64, copy=True)
    if q.shape[0] == 0:
        return q
    if prev is not None:
        q[0] = np.where(np.sum(q[0] * prev, -1, keepdims=True) < 0, -q[0], q[0])
    d = np.sum(q[1:] * q[:-1], axis=-1)
    flips = np.concatenate((np.zeros((1,) + d.shape[1:], dtype=bool), d < 0), axis=0)
    parity = np.cumsum(flips, axis=0) % 2 == 1
    return np.where(parity[..., None], -q, q)

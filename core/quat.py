"""Quaternion math, vectorised over leading axes.

Hamilton convention, stored ``[x, y, z, w]`` (CONTRACT.md). ``mul(a, b)`` applies ``b`` first, then
``a`` (as matrices ``A @ B``). All functions accept arrays of shape ``(..., 4)`` / ``(..., 3)``.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

from posebridge.core import jit_cache

jit_cache.install()     # before any @njit(cache=True): the cache is keyed on all of core's compiled sources

IDENTITY = np.array([0.0, 0.0, 0.0, 1.0])
_EPS = 1e-12


def _norm(v: np.ndarray, keepdims: bool = False) -> np.ndarray:
    """Euclidean norm over the last axis (cheaper than np.linalg.norm on small arrays)."""
    return np.sqrt((v * v).sum(-1, keepdims=keepdims))


def identity(shape: tuple[int, ...] = ()) -> np.ndarray:
    q = np.zeros(shape + (4,))
    q[..., 3] = 1.0
    return q


def _product_table(f) -> np.ndarray:
    """``(n·m, k)`` matrix ``M`` with ``f(a, b) = outer(a, b).ravel() @ M`` for a bilinear ``f``."""
    n = 4 if f is _mul_ref else 3
    e = np.eye(n)
    return np.stack([f(e[j], e[k]) for j in range(n) for k in range(n)])


def _mul_ref(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return np.array([aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx,
                     aw * bz + ax * by - ay * bx + az * bw, aw * bw - ax * bx - ay * by - az * bz])


def _cross_ref(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]])


# Bilinear products as one outer product and one small matrix product: two numpy calls whatever
# the array shape, which keeps the one-frame live path cheap.
_MUL = _product_table(_mul_ref)
_CROSS = _product_table(_cross_ref)


def _bilinear(a: np.ndarray, b: np.ndarray, table: np.ndarray, n: int) -> np.ndarray:
    o = np.asarray(a, dtype=np.float64)[..., :, None] * np.asarray(b, dtype=np.float64)[..., None, :]
    return o.reshape(o.shape[:-2] + (n * n,)) @ table


#: Above this many elements the per-component form is cheaper than the outer product.
_LARGE = 4096


def mul(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Hamilton product ``a ⊗ b``."""
    a = np.asarray(a, dtype=np.float64)
    b = np.asarray(b, dtype=np.float64)
    if a.size < _LARGE and b.size < _LARGE:
        return _bilinear(a, b, _MUL, 4)
    ax, ay, az, aw = a[..., 0], a[..., 1], a[..., 2], a[..., 3]
    bx, by, bz, bw = b[..., 0], b[..., 1], b[..., 2], b[..., 3]
    out = np.empty(np.broadcast(ax, bx).shape + (4,))
    out[..., 0] = aw * bx + ax * bw + ay * bz - az * by
    out[..., 1] = aw * by - ax * bz + ay * bw + az * bx
    out[..., 2] = aw * bz + ax * by - ay * bx + az * bw
    out[..., 3] = aw * bw - ax * bx - ay * by - az * bz
    return out


def cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Cross product over the last axis."""
    a = np.asarray(a, dtype=np.float64)
    b = np.asarray(b, dtype=np.float64)
    if a.size < _LARGE and b.size < _LARGE:
        return _bilinear(a, b, _CROSS, 3)
    ax, ay, az = a[..., 0], a[..., 1], a[..., 2]
    bx, by, bz = b[..., 0], b[..., 1], b[..., 2]
    out = np.empty(np.broadcast(ax, bx).shape + (3,))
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
    return q / np.maximum(np.sqrt((q * q).sum(-1, keepdims=True)), _EPS)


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
    """Rotation matrices ``(..., 3, 3)`` → unit quaternions.

    Each component's magnitude from the diagonal, its sign from the antisymmetric part (w ≥ 0):
    no branches, accurate to ~1e-8 rad for orthonormal input.
    """
    m = np.asarray(m, dtype=np.float64)
    m00, m11, m22 = m[..., 0, 0], m[..., 1, 1], m[..., 2, 2]
    q = np.empty(m.shape[:-2] + (4,))
    q[..., 0] = np.copysign(np.sqrt(np.maximum(0.0, 1.0 + m00 - m11 - m22)), m[..., 2, 1] - m[..., 1, 2])
    q[..., 1] = np.copysign(np.sqrt(np.maximum(0.0, 1.0 - m00 + m11 - m22)), m[..., 0, 2] - m[..., 2, 0])
    q[..., 2] = np.copysign(np.sqrt(np.maximum(0.0, 1.0 - m00 - m11 + m22)), m[..., 1, 0] - m[..., 0, 1])
    q[..., 3] = np.sqrt(np.maximum(0.0, 1.0 + m00 + m11 + m22))
    return q / np.maximum(np.sqrt((q * q).sum(-1, keepdims=True)), _EPS)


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
    return p / np.maximum(_norm(p, True), _EPS)


def from_two_vectors(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The shortest rotation taking direction ``a`` to direction ``b``.

    Opposite vectors give a 180° turn about an axis perpendicular to ``a`` (not identity).
    """
    a = np.asarray(a, dtype=np.float64)
    b = np.asarray(b, dtype=np.float64)
    a = a / np.maximum(_norm(a, True), _EPS)
    b = b / np.maximum(_norm(b, True), _EPS)
    d = (a * b).sum(-1, keepdims=True)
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
    return 2.0 * np.arctan2(_norm(q[..., :3]), np.abs(q[..., 3]))


def angle_between(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Angle in radians of the rotation taking ``a`` to ``b``."""
    return angle(mul(conj(a), b))


def power(q: np.ndarray, t: float | np.ndarray) -> np.ndarray:
    """``q^t``: the same axis, ``t`` times the angle (shortest arc)."""
    q = normalize(q)
    q = np.where(q[..., 3:4] < 0, -q, q)
    v = q[..., :3]
    s = _norm(v, True)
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
    proj = (q[..., :3] * axis).sum(-1, keepdims=True) * axis
    tw = np.concatenate((proj, q[..., 3:4]), axis=-1)
    n = _norm(tw, True)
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
        q[0] *= np.where((q[0] * prev).sum(-1, keepdims=True) < 0, -1.0, 1.0)
    if q.shape[0] == 1:
        return q
    flips = (q[1:] * q[:-1]).sum(-1) < 0
    # Each flip changes the sign of everything after it: the parity of the running count.
    sign = np.ones(q.shape[:-1])
    sign[1:] -= 2.0 * (np.cumsum(flips, axis=0) & 1)
    q *= sign[..., None]
    return q


# ---------------------------------------------------------------------------------------------
# Scalar form, for the solver's compiled per-frame step (``core.solver``): quaternions and vectors
# as tuples of floats ``(x, y, z, w)`` / ``(x, y, z)``, compiled by numba (plain Python with
# ``NUMBA_DISABLE_JIT=1``: the same numbers).

@njit(cache=True)
def mul_parts(a, b):
    """``a ⊗ b`` on component tuples ``(x, y, z, w)``."""
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return (aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw, aw * bw - ax * bx - ay * by - az * bz)


@njit(cache=True)
def conj_mul_parts(a, b):
    """``a⁻¹ ⊗ b`` on component tuples (unit ``a``)."""
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return (aw * bx - ax * bw - ay * bz + az * by, aw * by + ax * bz - ay * bw - az * bx,
            aw * bz - ax * by + ay * bx - az * bw, aw * bw + ax * bx + ay * by + az * bz)


@njit(cache=True)
def rotate_parts(q, v):
    """Vector ``v`` rotated by unit quaternion ``q``, both component tuples."""
    x, y, z, w = q
    vx, vy, vz = v
    tx, ty, tz = 2.0 * (y * vz - z * vy), 2.0 * (z * vx - x * vz), 2.0 * (x * vy - y * vx)
    return (vx + w * tx + y * tz - z * ty, vy + w * ty + z * tx - x * tz, vz + w * tz + x * ty - y * tx)


@njit(cache=True)
def from_matrix_parts(m00, m01, m02, m10, m11, m12, m20, m21, m22):
    """A rotation matrix's entries → unit quaternion components (w ≥ 0).

    For turns under 120° (w > ½) x, y, z come from the antisymmetric part divided by 4w, exact to
    rounding; beyond, as :func:`from_matrix`, from the diagonal with the antisymmetric part's sign.
    """
    w = 0.5 * math.sqrt(max(1.0 + m00 + m11 + m22, 0.0))
    if w > 0.5:
        k = 0.25 / w
        return ((m21 - m12) * k, (m02 - m20) * k, (m10 - m01) * k, w)
    return (0.5 * math.copysign(math.sqrt(max(1.0 + m00 - m11 - m22, 0.0)), m21 - m12),
            0.5 * math.copysign(math.sqrt(max(1.0 - m00 + m11 - m22, 0.0)), m02 - m20),
            0.5 * math.copysign(math.sqrt(max(1.0 - m00 - m11 + m22, 0.0)), m10 - m01), w)


@njit(cache=True)
def power_parts(q, t):
    """``q^t`` (as :func:`power`) on component tuples of a unit quaternion."""
    x, y, z, w = q
    sg = math.copysign(1.0, w)
    x, y, z, w = x * sg, y * sg, z * sg, w * sg
    s = math.sqrt(x * x + y * y + z * z)
    half = math.atan2(s, w) * t
    k = math.sin(half) / max(s, _EPS)
    return (x * k, y * k, z * k, math.cos(half))


@njit(cache=True)
def twist_parts(q, axis):
    """``(twist, swing)`` with ``q = twist ⊗ swing`` (as :func:`swing_twist`), component tuples."""
    x, y, z, w = q
    ax, ay, az = axis
    d = x * ax + y * ay + z * az
    tx, ty, tz = d * ax, d * ay, d * az
    n = math.sqrt(tx * tx + ty * ty + tz * tz + w * w)
    if n < 1e-9:
        tw = (0.0, 0.0, 0.0, 1.0)
    else:
        k = 1.0 / n
        tw = (tx * k, ty * k, tz * k, w * k)
    return tw, conj_mul_parts(tw, q)

"""BlazePose landmarks → local rotations of VRM normalized bones.

Frames: landmarks arrive in MediaPipe world (metres, y down) and are read in VRM1 normalized space
(``(x, −y, −z)``, see ``core.frames``; the sign and the mirror's left/right swap are folded into the
landmark weights below). Every bone rotation is in VRM1 normalized space; outputs are *local*
rotations (relative to the parent normalized bone, identity = T-pose).

Method (two vectors, done right): a basis built from two landmark vectors is an absolute frame,
so a bone's world rotation is ``B(now) · B(rest)⁻¹`` with ``B(rest)`` the same construction on the
avatar's rest landmarks (``Skeleton.markers``); ``q_local = q_parent_world⁻¹ · q_world``.

- Hips: hip line + mid-hip→mid-shoulder. The top of the torso: shoulder line + the same up vector;
  the rotation between them is shared equally by spine, chest and upperChest.
- Neck/head: ear line + ears→(nose, eyes), shared between neck and head.
- Arms and legs: the upper bone's direction comes from its two joints and its roll from the hinge
  plane (elbow: shoulder-elbow-wrist; knee: hip-knee-ankle). The lower bone is a pure hinge about
  its rest hinge axis, clamped to [0°, max]. Forearm twist comes from the hand basis and goes to the
  lower arm, never into the elbow; the hand keeps the remaining swing. Feet from ankle, heel, toe.
- Roll continuity: as a limb straightens (hinge plane undefined) the roll reference blends smoothly
  to the previous frame's, carried along by the minimal rotation between the bone's directions
  (parallel transport). The first frame starts from the parent's rest hinge axis carried along the
  bone's swing from its rest direction (no twist), which stays defined for an arm hanging straight.
- Low visibility: a bone holds its last good local rotation, then eases to rest.
- Quaternion signs are continuous over time (dot ≥ 0 with the previous frame).

Two paths, one set of formulas. The per-frame geometry is written once, on vectors and
quaternions held as tuples of components (``core.quat`` "component form") and traced once per
avatar into straight-line kernels (``core.kernel``, the rest constants folded in): the live path
(``Solver.solve``) runs them on Python floats, one frame at a time, which costs no per-call array
overhead; the batch path (``Solver.solve_rows``) runs the very same traces on arrays of thousands
of frames, one ufunc per step into kept buffers. What carries from frame to frame (the One Euro
filter, the roll, holds, signs) is a step on the live path and its closed form on the batch path
(``core.filters``); ``tests/test_solver.py`` checks that both give the same numbers.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from itertools import chain

import numpy as np

from core import landmarks as L
from core import quat
from core.filters import OneEuroFilter, linear_recurrence
from core.kernel import TRACE, trace
from core.landmarks import MIRROR, LandmarkFrame
from core.pose import Pose
from core.skeleton import Skeleton

SCALAR, ARRAY = quat.SCALAR, quat.ARRAY

#: Most frames per pass of the batch path (passes are made about equal): large enough to amortise
#: each array call, small enough for the kernels' buffers to stay near the cache (measured by
#: ``posebridge bench solver``: 4096–8192 within a few per cent, 2048 ~8 % slower).
BATCH_CHUNK = 8192
FILTER_CHUNK = 4096     # the One Euro filter's passes (it touches every landmark coordinate)


@dataclass
class SolverConfig:
    """Solver settings. Angles in degrees, times in seconds."""

    mirror: bool = False
    smoothing: bool = True
    # One Euro on the world landmarks. MediaPipe smooths its own output with (0.1 Hz, 40); on raw
    # landmarks with ~2 cm noise (0.5 Hz, 5) halves the jitter for little lag (tests/test_solver.py).
    min_cutoff: float = 0.5
    beta: float = 5.0
    d_cutoff: float = 1.0
    grounding: bool = True    # lowest foot on y = 0
    visibility_threshold: float = 0.5
    hold_seconds: float = 0.5     # low visibility: hold the last good rotation this long…
    ease_seconds: float = 1.0     # …then ease to rest over this long
    # Hinge angle ranges over which the hinge plane takes over the roll (arms, legs): below them
    # the roll is carried from the previous frame (and, for legs, pulled toward the foot).
    arm_roll_blend_deg: tuple[float, float] = (2.0, 10.0)
    leg_roll_blend_deg: tuple[float, float] = (3.0, 12.0)
    elbow_max_deg: float = 160.0
    knee_max_deg: float = 160.0
    neck_share: float = 0.4
    foot_roll_weight: float = 0.25  # per frame, how fast a straight leg's roll follows its foot


# ---------------------------------------------------------------------------------------------
# Landmark vectors. Every vector a basis or a limb needs is a fixed linear combination of the 33
# points, so one matrix product (``weights @ points``) makes them all, live or batch.

def _combo(*terms: tuple[float, int]) -> np.ndarray:
    """A row of landmark weights: ``sum(w · p[i])`` as a (33,) vector."""
    row = np.zeros(L.COUNT)
    for w, i in terms:
        row[i] += w
    return row


#: Limbs: (side, upper, lower, end bone, joints a→b→c, hinge axis at rest).
_LIMBS = (
    ("left", "UpperArm", "LowerArm", "Hand", (L.LEFT_SHOULDER, L.LEFT_ELBOW, L.LEFT_WRIST), (0.0, -1.0, 0.0)),
    ("right", "UpperArm", "LowerArm", "Hand", (L.RIGHT_SHOULDER, L.RIGHT_ELBOW, L.RIGHT_WRIST), (0.0, 1.0, 0.0)),
    ("left", "UpperLeg", "LowerLeg", "Foot", (L.LEFT_HIP, L.LEFT_KNEE, L.LEFT_ANKLE), (1.0, 0.0, 0.0)),
    ("right", "UpperLeg", "LowerLeg", "Foot", (L.RIGHT_HIP, L.RIGHT_KNEE, L.RIGHT_ANKLE), (1.0, 0.0, 0.0)),
)
_FEET = (L.LEFT_HEEL, L.LEFT_FOOT_INDEX, L.RIGHT_HEEL, L.RIGHT_FOOT_INDEX)


def _vector_weights() -> np.ndarray:
    """``(26, 33)``: every landmark vector the solver uses, as a linear map of the 33 points.

    Rows 0–6: primary vectors of the hips, torso top, head, hands, feet bases; 7–13 their secondary
    vectors; 14–17 upper limb bones (joint a→b); 18–21 lower limb bones (b→c); 22–25 the heels and
    toes relative to the mid-hip (grounding).
    """
    h, s_ = 0.5, 1.0 / 3.0
    up = _combo((h, L.LEFT_SHOULDER), (h, L.RIGHT_SHOULDER), (-h, L.LEFT_HIP), (-h, L.RIGHT_HIP))
    prim = [_combo((1, L.LEFT_HIP), (-1, L.RIGHT_HIP)), _combo((1, L.LEFT_SHOULDER), (-1, L.RIGHT_SHOULDER)),
            _combo((1, L.LEFT_EAR), (-1, L.RIGHT_EAR))]
    sec = [up, up, _combo((s_, L.NOSE), (s_, L.LEFT_EYE), (s_, L.RIGHT_EYE), (-h, L.LEFT_EAR), (-h, L.RIGHT_EAR))]
    for w, i, k in ((L.LEFT_WRIST, L.LEFT_INDEX, L.LEFT_PINKY), (L.RIGHT_WRIST, L.RIGHT_INDEX, L.RIGHT_PINKY)):
        prim.append(_combo((h, i), (h, k), (-1, w)))
        sec.append(_combo((1, i), (-1, k)))
    for a, hl, t in ((L.LEFT_ANKLE, L.LEFT_HEEL, L.LEFT_FOOT_INDEX), (L.RIGHT_ANKLE, L.RIGHT_HEEL, L.RIGHT_FOOT_INDEX)):
        prim.append(_combo((1, t), (-1, hl)))
        sec.append(_combo((1, a), (-1, hl)))
    upper = [_combo((1, b), (-1, a)) for _, _, _, _, (a, b, _), _ in _LIMBS]
    lower = [_combo((1, c), (-1, b)) for _, _, _, _, (_, b, c), _ in _LIMBS]
    feet = [_combo((1, f), (-h, L.LEFT_HIP), (-h, L.RIGHT_HIP)) for f in _FEET]
    return np.stack(prim + sec + upper + lower + feet)


_WEIGHTS = _vector_weights()
_ZERO = (0.0, 0.0, 0.0)
#: Cosine below which a bone counts as reversed between two frames (over ~179.2°): the minimal
#: rotation that carries the roll is then ill-defined.
_REVERSED = -0.9999


# ---------------------------------------------------------------------------------------------
# Per-frame geometry, component form: each vector a tuple (x, y, z), each quaternion (x, y, z, w),
# each component a float (live) or an array (batch); ``m`` is ``SCALAR`` or ``ARRAY``.

def _ease(x, lo: float, hi: float, m):
    """Smoothstep: 0 below ``lo``, 1 above ``hi``."""
    v = m.minimum(m.maximum((x - lo) / (hi - lo), 0.0), 1.0)
    return v * v * (3.0 - 2.0 * v)


def _unit_len(v, m):
    x, y, z = v
    n = m.sqrt(x * x + y * y + z * z)
    k = 1.0 / (n + 1e-30)      # a zero vector stays zero (cheaper than a max on the live path)
    return (x * k, y * k, z * k), n


def _rotation(ax, ay, az, bx, by, bz, cx, cy, cz, R, m):
    """The quaternion of ``B · Rᵀ``: B the frame with columns a, b, c, R a rest frame given as its
    nine entries column by column."""
    r1x, r1y, r1z, r2x, r2y, r2z, r3x, r3y, r3z = R
    return m.from_matrix(
        ax * r1x + bx * r2x + cx * r3x, ax * r1y + bx * r2y + cx * r3y, ax * r1z + bx * r2z + cx * r3z,
        ay * r1x + by * r2x + cy * r3x, ay * r1y + by * r2y + cy * r3y, ay * r1z + by * r2z + cy * r3z,
        az * r1x + bz * r2x + cz * r3x, az * r1y + bz * r2y + cz * r3y, az * r1z + bz * r2z + cz * r3z)


def _frame(a, b, m):
    """The orthonormal frame of two vectors, as its nine entries column by column:
    e1 ∥ a, e2 ⊥ e1 toward b, e3 = e1 × e2."""
    ax, ay, az = a
    bx, by, bz = b
    k = 1.0 / m.sqrt(ax * ax + ay * ay + az * az + 1e-60)
    ax, ay, az = ax * k, ay * k, az * k
    d = bx * ax + by * ay + bz * az
    bx, by, bz = bx - d * ax, by - d * ay, bz - d * az
    k = 1.0 / m.sqrt(bx * bx + by * by + bz * bz + 1e-60)
    bx, by, bz = bx * k, by * k, bz * k
    return ax, ay, az, bx, by, bz, ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx


def _basis(a, b, R, m):
    """World rotation of a basis bone: the frame of landmark vectors a, b times the inverse of the
    same frame at rest, ``R``."""
    return _rotation(*_frame(a, b, m), R, m)


def _transport(a, b, v, m):
    """``v`` carried by the minimal rotation taking unit ``a`` to unit ``b``:
    ``c·v + k × v + k (k·v) / (1 + c)`` with ``k = a × b``, ``c = a · b``."""
    ax, ay, az = a
    bx, by, bz = b
    vx, vy, vz = v
    kx, ky, kz = ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx
    c = ax * bx + ay * by + az * bz
    s = (kx * vx + ky * vy + kz * vz) / m.maximum(1.0 + c, 1e-6)
    return (c * vx + ky * vz - kz * vy + kx * s, c * vy + kz * vx - kx * vz + ky * s,
            c * vz + kx * vy - ky * vx + kz * s)


def _perp(v, u):
    """``v`` without its component along unit ``u``."""
    d = v[0] * u[0] + v[1] * u[1] + v[2] * u[2]
    return (v[0] - d * u[0], v[1] - d * u[1], v[2] - d * u[2])


def _dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def _carried_roll(pu, u, roll, carry, b, m):
    """A limb's roll reference for this frame (⊥ unit ``u``): the last one carried along the
    bone's swing from ``pu``, weighted by ``carry``, plus the hinge plane's (and foot's) pull ``b``.
    With ``carry`` 0 this is exactly the pull alone."""
    r = _transport(pu, u, roll, m)
    return _perp((carry * r[0] + b[0], carry * r[1] + b[1], carry * r[2] + b[2]), u)


def _rest_roll(parent, u, c, m):
    """A roll reference for a limb bone along unit ``u`` with no twist of its own: the parent's rest
    hinge axis carried by the minimal rotation from the bone's rest direction to ``u``. Where ``u``
    points back against its rest direction (no such rotation), the rest axis ⊥ both instead."""
    a = quat.rotate_parts(parent, c.u0)
    r = _perp(_transport(a, u, quat.rotate_parts(parent, c.ref), m), u)
    alt = _perp(quat.rotate_parts(parent, c.alt), u)
    ok = a[0] * u[0] + a[1] * u[1] + a[2] * u[2] > -0.9
    return tuple(m.where(ok, ri, ai) for ri, ai in zip(r, alt))


class _LimbConsts:
    """Rest constants of the four limbs, each a float (one limb, live) or a ``(4, 1)`` array.

    R: the upper bone's rest frame (u0, hinge, u0 × hinge), nine entries column by column.
    G, F: ``Rᵀ (hinge × f0)`` and ``Rᵀ f0``, so the hinge angle is ``atan2(G·d, F·d)`` with d the
    lower bone's direction in the upper bone's current frame. hinge: the lower bone's hinge axis.
    ref: rest hinge axis (first-frame roll, knee flips, the foot's pull); alt: u0 × ref;
    u0, f0: rest directions.
    lo, inv_span: the roll blend's range as sines of the flexion (start, 1 / width).
    """

    def __init__(self, values: dict[str, np.ndarray], k: int | None):
        for name, arr in values.items():
            if k is None:
                part = tuple(arr[:, j:j + 1] for j in range(arr.shape[1])) if arr.ndim == 2 else arr[:, None]
            else:
                part = tuple(float(x) for x in arr[k]) if arr.ndim == 2 else float(arr[k])
            setattr(self, name, part)


def _limb_pre(U, F, body_ref, plane_ok, c, m):
    """A limb's unit directions (upper u, lower f), its shoulder→wrist (hip→ankle) length, and
    the hinge plane's unit normal (⊥ u) with its weight in the roll: 0 while the limb is straight,
    rising smoothly to 1 over the blend range (``c.lo``, ``c.inv_span``). ``body_ref``: the parent's
    rest hinge axis in the world (read for knees only)."""
    (ux, uy, uz), nu = _unit_len(U, m)
    (fx, fy, fz), nf = _unit_len(F, m)
    bx, by, bz = body_ref
    cx, cy, cz = uy * fz - uz * fy, uz * fx - ux * fz, ux * fy - uy * fx
    s = m.sqrt(cx * cx + cy * cy + cz * cz)
    # Knees cannot roll the thigh by 180°: a plane normal against the hips' lateral axis is a
    # hyperextended knee, not a flipped leg.
    k = (1.0 - 2.0 * c.knee * ((cx * bx + cy * by + cz * bz) < 0.0)) / (s + 1e-30)
    v = m.minimum(m.maximum((s - c.lo) * c.inv_span, 0.0), 1.0)
    return ((ux, uy, uz), (fx, fy, fz), nu + nf, (cx * k, cy * k, cz * k),
            v * v * (3.0 - 2.0 * v) * plane_ok)


def _limb_post(u, r, f, parent, end, c, m):
    """Local rotations of the upper bone, the hinge (lower bone), and the end bone relative to the
    lower one. u, f: unit upper/lower directions; r: roll reference ⊥ u; parent, end: world."""
    ux, uy, uz = u
    rx, ry, rz = r
    k = 1.0 / m.sqrt(rx * rx + ry * ry + rz * rz + 1e-60)
    rx, ry, rz = rx * k, ry * k, rz * k
    tx, ty, tz = uy * rz - uz * ry, uz * rx - ux * rz, ux * ry - uy * rx
    q_up = _rotation(ux, uy, uz, rx, ry, rz, tx, ty, tz, c.R, m)
    fx, fy, fz = f
    d1 = ux * fx + uy * fy + uz * fz
    d2 = rx * fx + ry * fy + rz * fz
    d3 = tx * fx + ty * fy + tz * fz
    G, F = c.G, c.F
    ang = m.atan2(G[0] * d1 + G[1] * d2 + G[2] * d3, F[0] * d1 + F[1] * d2 + F[2] * d3)
    half = 0.5 * m.minimum(m.maximum(ang, 0.0), c.max_hinge)
    sh = m.sin(half)
    q_h = (c.hinge[0] * sh, c.hinge[1] * sh, c.hinge[2] * sh, m.cos(half))
    return (quat.conj_mul_parts(parent, q_up), q_h,
            quat.conj_mul_parts(quat.mul_parts(q_up, q_h), end))


def _torso(q_hips, q_top, q_head, exps, m):
    """Local rotations of each spine bone, the neck and the head: hips → top shared in equal
    parts (``exps[0]``), top → head split between neck and head (``exps[1]``, ``exps[2]``)."""
    body, head = quat.conj_mul_parts(q_hips, q_top), quat.conj_mul_parts(q_top, q_head)
    return (quat.power_parts(body, exps[0], m), quat.power_parts(head, exps[1], m),
            quat.power_parts(head, exps[2], m))


def _snap(a: np.ndarray) -> np.ndarray:
    """Rest constants within 1e-12 of 0 or ±1 made exact (a T-pose's axes are, to rounding), so
    the traced kernels fold them away; a change far below any pose's precision."""
    a = np.array(a, dtype=np.float64)
    a[np.abs(a) < 1e-12] = 0.0
    one = np.abs(np.abs(a) - 1.0) < 1e-12
    a[one] = np.sign(a[one])
    return a


def _even_step(n: int, most: int) -> int:
    """Pass length for n frames in passes of at most ``most``, all about equal (no short tail
    pass, and one set of kernel buffers)."""
    return -(-n // -(-n // most)) if n else most


def _last_seen(mask: np.ndarray) -> np.ndarray:
    """For each sample along the last axis, the index of the latest ``True`` at or before it
    (−1 before the first)."""
    return np.maximum.accumulate(np.where(mask, np.arange(mask.shape[-1]), -1), axis=-1)


def _hips_height(foot_y, foot_ok, leg_len, leg_ok, q_hips, rig: "_Rig", m):
    """Hips height with the lowest visible foot landmark on the floor, and whether it was seen.

    foot_y: heights of the heels and toes above the mid-hip (person's metres); leg_len, leg_ok:
    hip→knee→ankle lengths of both legs and whether they were seen (1.0/0.0).
    """
    inf = math.inf
    lo01 = m.minimum(m.where(foot_ok[0], foot_y[0], inf), m.where(foot_ok[1], foot_y[1], inf))
    lo23 = m.minimum(m.where(foot_ok[2], foot_y[2], inf), m.where(foot_ok[3], foot_y[3], inf))
    fy = m.minimum(lo01, lo23)
    n_ok = leg_ok[0] + leg_ok[1]
    have = (fy < inf) & (n_ok > 0.0)
    person = (leg_len[0] * leg_ok[0] + leg_len[1] * leg_ok[1]) / m.maximum(n_ok, 1.0)
    scale = rig.leg_chain / m.where(have, m.maximum(person, 1e-6), 1.0)
    # The hips bone sits above the hip joints' midpoint; carry that offset with the pelvis.
    above = quat.rotate_parts(q_hips, rig.above)[1]
    return m.where(have, -fy * scale + rig.ground_offset + above, 0.0), have


# ---------------------------------------------------------------------------------------------

class _Rig:
    """Everything the solver precomputes from the rest skeleton and the settings.

    Landmark indices here are *raw* MediaPipe indices: with ``mirror`` the person's right side
    drives the avatar's left, so the weights and visibility gates are permuted once, up front.
    """

    def __init__(self, skel: Skeleton, cfg: SolverConfig):
        ix = skel.index
        self.skel, self.names, self.B = skel, tuple(skel.names), len(skel.names)
        perm = MIRROR if cfg.mirror else np.arange(L.COUNT)
        W = _WEIGHTS[:, perm]
        self.used = np.flatnonzero(np.abs(W).sum(0) > 0)
        self.W = W[:, self.used].copy()
        # The solver's input is flat, in MediaPipe's axes (the One Euro filter commutes with the
        # sign flips) and by axis: the x of every used landmark, then the y's, then the z's (the
        # batch path then reads each axis as one block of rows). VRM1 = sign · MediaPipe, per
        # axis (``core.frames``), applied to the landmark vectors: ``M`` does weights and signs
        # in one, into x, y, z of each vector in turn.
        E = len(self.used)
        by_axis = (np.arange(E)[None, :] * 3 + np.arange(3)[:, None]).ravel()   # interleaved index of each
        self.sign3 = np.array([-1.0 if cfg.mirror else 1.0, -1.0, -1.0])
        self.M = np.kron(self.W, np.diag(self.sign3))[:, by_axis]      # (78, 3E)
        self.W_axes = [self.W * sg for sg in self.sign3]
        self.rest_x = (skel.markers[perm][self.used] * self.sign3).T.ravel()   # what the weights see at rest
        self._by_axis = by_axis
        self._cols: dict = {}
        m = ARRAY
        vec = _WEIGHTS @ skel.markers                             # (26, 3) rest vectors
        rest9 = np.stack(_frame(tuple(vec[0:7].T), tuple(vec[7:14].T), m), axis=1)   # (7, 9)
        self.basis_R = [tuple(float(x) for x in row) for row in _snap(rest9)]
        u0, _ = _unit_len(tuple(vec[14:18].T), m)
        f0, _ = _unit_len(tuple(vec[18:22].T), m)
        u0, f0 = np.stack(u0, 1), np.stack(f0, 1)
        h = np.array([lm[5] for lm in _LIMBS])
        h = h - (h * u0).sum(-1, keepdims=True) * u0
        h /= np.linalg.norm(h, axis=-1, keepdims=True)
        hinge = h - (h * f0).sum(-1, keepdims=True) * f0
        hinge /= np.linalg.norm(hinge, axis=-1, keepdims=True)
        R = np.stack((u0, h, np.cross(u0, h)), axis=-1)           # (4, 3, 3) columns
        g = np.cross(hinge, f0)
        blend = np.radians([cfg.arm_roll_blend_deg] * 2 + [cfg.leg_roll_blend_deg] * 2)
        consts = dict(
            R=np.swapaxes(R, 1, 2).reshape(4, 9), G=np.einsum("kji,kj->ki", R, g), F=np.einsum("kji,kj->ki", R, f0),
            hinge=hinge, ref=h, alt=np.cross(u0, h), u0=u0, f0=f0, lo=np.sin(blend[:, 0]), inv_span=1.0 / (np.sin(blend[:, 1]) - np.sin(blend[:, 0])),
            max_hinge=np.radians([cfg.elbow_max_deg] * 2 + [cfg.knee_max_deg] * 2), knee=np.array([0.0, 0.0, 1.0, 1.0]),
        )
        consts = {k: _snap(v) for k, v in consts.items()}
        self.limbs = [_LimbConsts(consts, k) for k in range(4)]
        self.limbs_a = _LimbConsts(consts, None)
        self.limb_bones = [(ix[s + a], ix[s + b], ix[s + c]) for s, a, b, c, _, _ in _LIMBS]
        self.limb_vis = np.array([[perm[j] for j in lm[4]] for lm in _LIMBS])     # (4, 3) raw
        self.foot_vis = perm[list(_FEET)]                                          # (4,) raw
        self.limb_vis_l = self.limb_vis.tolist()
        self.foot_vis_l = self.foot_vis.tolist()
        self.torso = [ix[n] for n in ("spine", "chest", "upperChest") if n in ix]
        self.neck, self.head = ix.get("neck"), ix["head"]
        ns = cfg.neck_share
        self.torso_exp = (1.0 / max(len(self.torso), 1), ns, 1.0 - ns if self.neck is not None else 1.0)
        # Visibility gates: which landmarks must be seen for each bone's rotation to count.
        trunk = [L.LEFT_HIP, L.RIGHT_HIP, L.LEFT_SHOULDER, L.RIGHT_SHOULDER]
        face = [L.LEFT_EAR, L.RIGHT_EAR, L.NOSE, L.LEFT_EYE, L.RIGHT_EYE]
        groups: list[list[int]] = [[] for _ in skel.names]
        for n, i in ix.items():
            if n in ("hips", "spine", "chest", "upperChest"):
                groups[i] = trunk
            elif n in ("neck", "head"):
                groups[i] = trunk + face
        for s, a, b, c, (ja, jb, jc), _ in _LIMBS:
            end = (L.INDEX[f"{s}_index"], L.INDEX[f"{s}_pinky"]) if c == "Hand" else \
                (L.INDEX[f"{s}_heel"], L.INDEX[f"{s}_foot_index"])
            groups[ix[s + a]], groups[ix[s + b]], groups[ix[s + c]] = [ja, jb], [jb, jc], [jc, *end]
        gate = np.zeros((L.COUNT, self.B))
        for i, g_ in enumerate(groups):
            gate[perm[g_], i] = 1.0
        self.gate = gate
        mk = skel.markers
        legs = [np.linalg.norm(mk[L.LEFT_KNEE] - mk[L.LEFT_HIP]) + np.linalg.norm(mk[L.LEFT_ANKLE] - mk[L.LEFT_KNEE]),
                np.linalg.norm(mk[L.RIGHT_KNEE] - mk[L.RIGHT_HIP]) + np.linalg.norm(mk[L.RIGHT_ANKLE] - mk[L.RIGHT_KNEE])]
        self.leg_chain = float(np.mean(legs))
        self.ground_offset = float(np.mean(mk[list(_FEET), 1]))
        self.rest_hips = tuple(float(x) for x in skel.rest[0])
        self.rest_hips_a = np.array(self.rest_hips)
        self.ones4 = np.ones((4, 1))
        self.above = tuple(float(x) for x in skel.rest[0] - 0.5 * (mk[L.LEFT_HIP] + mk[L.RIGHT_HIP]))
        self.identity = [(0.0, 0.0, 0.0, 1.0)] * self.B
        driven = {0, self.head, *self.torso, *([self.neck] if self.neck is not None else []),
                  *(i for bones in self.limb_bones for i in bones)}
        self.rest_bones = [i for i in range(self.B) if i not in driven]     # always identity
        self.not_seen = [False] * L.COUNT
        self.all_seen, self.all_good = [True] * L.COUNT, [True] * self.B

    def trunk_pose(self, q_hips, share, neck, head) -> list:
        """B local rotations, identity but for the hips, the spine bones' equal shares, the neck
        and the head."""
        local = list(self.identity)
        local[0] = q_hips
        for i in self.torso:
            local[i] = share
        if self.neck is not None:
            local[self.neck] = neck
        local[self.head] = head
        return local

    def columns(self, C: int) -> tuple[np.ndarray, np.ndarray]:
        """Flat indices into a ``(33, C)`` row block: the used landmarks' x, y, z, and their
        visibilities."""
        cols = self._cols.get(C)
        if cols is None:
            cols = self._cols[C] = ((self.used[:, None] * C + np.arange(3)).ravel()[self._by_axis], self.used * C + 3)
        return cols

    def inputs(self, rows: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """``(N, 33, C)`` MediaPipe rows → ``(N, 3E)`` flat solver input (used landmarks,
        MediaPipe axes) and ``(N, 33)`` visibilities, gathered in one pass."""
        n, _, C = rows.shape
        key = ("all", C)
        cols = self._cols.get(key)
        if cols is None:
            cols = self._cols[key] = np.concatenate((self.columns(C)[0], np.arange(L.COUNT) * C + 3))
        G = np.take(rows.reshape(n, L.COUNT * C), cols, axis=1)
        E3 = 3 * len(self.used)
        return G[:, :E3], G[:, E3:]


class _LiveKernels:
    """The live path's formulas for one rig, traced into float kernels (``core.kernel``) with the
    rig's rest constants folded in: the same functions the batch path evaluates on arrays."""

    def __init__(self, rig: _Rig, cfg: SolverConfig):
        T, R = TRACE, rig.basis_R

        def bases(V):
            V = [V[3 * k:3 * k + 3] for k in range(14)]
            qw = [_basis(V[k], V[7 + k], R[k], T) for k in range(7)]
            return qw, _torso(qw[0], qw[1], qw[2], rig.torso_exp, T)

        def carry_roll(pu, u, roll, carry, b):
            return _carried_roll(pu, u, roll, carry, b, T)

        def steady(V, prev_u, roll):
            # A frame with every landmark seen after a frame with state: all of _solve_one's
            # choices are known but three, which are returned as a flag (reversed or rollless
            # limb: the caller then takes the general path).
            V = [V[3 * k:3 * k + 3] for k in range(26)]
            qw = [_basis(V[k], V[7 + k], R[k], T) for k in range(7)]
            share, neck, head = _torso(qw[0], qw[1], qw[2], rig.torso_exp, T)
            local = rig.trunk_pose(qw[0], share, neck, head)
            us, rs, legs, odd = [], [], [], False
            for k, c in enumerate(rig.limbs):
                parent = qw[1] if k < 2 else qw[0]
                body_ref = quat.rotate_parts(parent, c.ref) if k >= 2 else _ZERO
                u, f, length, n, w = _limb_pre(V[14 + k], V[18 + k], body_ref, 1.0, c, T)
                carry = 1.0 - w
                b = (w * n[0], w * n[1], w * n[2])
                if k >= 2:
                    wf = cfg.foot_roll_weight * (1.0 - w)
                    carry = carry * (1.0 - wf)
                    fr = quat.rotate_parts(qw[3 + k], c.ref)
                    b = (b[0] + wf * fr[0], b[1] + wf * fr[1], b[2] + wf * fr[2])
                    legs.append(length)
                pu = prev_u[k]
                r = _carried_roll(pu, u, roll[k], carry, b, T)
                rev = (pu[0] * u[0] + pu[1] * u[1] + pu[2] * u[2] < _REVERSED) & (carry > 0.0)
                odd = odd | rev | (r[0] * r[0] + r[1] * r[1] + r[2] * r[2] < 1e-12)
                up, low, end = post_formula(u, r, f, parent, qw[3 + k], c, k)
                iu, il, ie = rig.limb_bones[k]
                local[iu], local[il], local[ie] = up, low, end
                us.append(u)
                rs.append(r)
            g = _hips_height((V[22][1], V[23][1], V[24][1], V[25][1]), (True,) * 4, legs, (1.0, 1.0),
                             qw[0], rig, T) if cfg.grounding else (0.0, False)
            return local, g, us, rs, odd

        def post_formula(u, r, f, parent, end, c, k):
            up, low, end = _limb_post(u, r, f, parent, end, c, T)
            if k < 2:     # forearm twist: out of the hand, into the lower arm
                tw, end = quat.twist_parts(end, c.f0, T)
                low = quat.mul_parts(low, tw)
            return up, low, end

        def ground(foot_y, foot_ok, legs, legs_ok, q_hips):
            return _hips_height(foot_y, foot_ok, legs, legs_ok, q_hips, rig, T)

        # The batch path's roll frames and recurrence terms (see Solver._solve_chunk).
        def plane(u):
            ux, uy, uz = u
            ex = ((ux < 0.9) & (ux > -0.9)) * 1.0
            ey = 1.0 - ex
            p, _ = _unit_len((-uz * ey, uz * ex, ux * ey - uy * ex), T)
            return p, (uy * p[2] - uz * p[1], uz * p[0] - ux * p[2], ux * p[1] - uy * p[0])

        def roll_terms(pu, u, pp, p, q, carry, b):
            tp = _transport(pu, u, pp, T)
            return (carry * _dot(tp, p), carry * _dot(tp, q), _dot(b, p), _dot(b, q), _dot(pu, u) < _REVERSED)

        self.bases = trace(bases, (42,), "bases")
        self.carry_roll = trace(carry_roll, (3, 3, 3, None, 3), "carry_roll")
        self.ground = trace(ground, (4, 4, 2, 2, 4), "ground")
        self.plane = trace(plane, (3,), "plane")
        self.roll_terms = trace(roll_terms, (3, 3, 3, 3, 3, None, 3), "roll_terms")
        self.steady = trace(steady, (78, (3,) * 4, (3,) * 4), "steady")
        self.pre, self.post = [], []
        for k, c in enumerate(rig.limbs):
            def pre(U, F, parent, plane_ok, c=c, k=k):
                # Knees check the hinge plane against the parent's rest hinge axis.
                body_ref = quat.rotate_parts(parent, c.ref) if k >= 2 else _ZERO
                return _limb_pre(U, F, body_ref, plane_ok, c, T)

            def post(u, r, f, parent, end, c=c, k=k):
                return post_formula(u, r, f, parent, end, c, k)

            self.pre.append(trace(pre, (3, 3, 4, None), f"limb_pre_{k}"))
            self.post.append(trace(post, (3, 3, 3, 4, 4), f"limb_post_{k}"))


@dataclass
class _State:
    """What the solve carries from one frame to the next (plain lists: the live path's form)."""

    prev_u: list | None = None      # 4 × (x, y, z): last upper-bone directions
    roll: list | None = None        # 4 × (x, y, z): roll references (world, ⊥ the bone)
    last_good: list | None = None   # B × (x, y, z, w): last well-seen local rotations…
    t_good: list | None = None      # …and their times
    prev_out: np.ndarray | None = None  # (B, 4) last output, for sign continuity
    hips_y: float = 0.0             # last grounded hips height…
    t_hips: float = -math.inf       # …and its time
    last_x: np.ndarray | None = None  # last tracked (filtered) landmark input
    filt: OneEuroFilter | None = None


class Solver:
    """Landmarks → poses, keeping roll and sign continuity and the filter state between calls.

    ``solve`` takes one frame (the live path); ``solve_many``/``solve_rows`` take a whole sequence
    (the batch path). Both continue from the same state and give the same numbers.
    """

    def __init__(self, skeleton: Skeleton, config: SolverConfig | None = None):
        self.skeleton = skeleton
        self.config = config or SolverConfig()
        self._rig = _Rig(skeleton, self.config)
        # Traced up front (~50 ms), so the first live frame costs what the others do.
        self._kernels = _LiveKernels(self._rig, self.config)
        self.reset()

    def reset(self) -> None:
        c = self.config
        self._state = _State(filt=OneEuroFilter(c.min_cutoff, c.beta, c.d_cutoff) if c.smoothing else None)

    # -- live path ----------------------------------------------------------------------------

    def solve(self, frame: LandmarkFrame) -> Pose:
        rig, st = self._rig, self._state
        t = float(frame.t)
        rows = frame.world
        X = None
        if rows is not None:
            cols, vis = rig.columns(rows.shape[1])
            X = rows.take(cols)
            # x·x is finite unless an entry is not (or absurdly large: then ask exactly).
            if not math.isfinite(X @ X) and not np.isfinite(X).all():
                X = None                     # NaN/inf landmarks: "no person", never a NaN pose
        tracked = X is not None
        if tracked:
            if st.filt is not None:
                X = st.filt(t, X)
            st.last_x = X
            thr = self.config.visibility_threshold
            if rows.take(vis).min() >= thr:     # (a NaN visibility fails here too)
                seen, good = rig.all_seen, rig.all_good
            else:
                seen = rows[:, 3] >= thr
                good = ((~seen) @ rig.gate == 0).tolist()
                seen = seen.tolist()
        else:
            X = st.last_x if st.last_x is not None else rig.rest_x
            seen, good = rig.not_seen, [False] * rig.B
        local, hips_y = self._solve_one(t, rig.M.dot(X).tolist(), seen, good)
        q = np.fromiter(chain.from_iterable(local), np.float64, 4 * rig.B).reshape(rig.B, 4)
        if st.prev_out is not None:     # sign continuity: dot ≥ 0 with the previous output
            np.negative(q, out=q, where=(q * st.prev_out) @ rig.ones4 < 0.0)
        st.prev_out = q.copy()
        hips = rig.rest_hips_a.copy()
        hips[1] = hips_y
        return Pose(t, tracked, rig.names, q, hips)

    def _solve_one(self, t: float, V: list, seen: list, good: list) -> tuple[list, float]:
        """One frame on floats: V the 26 landmark vectors (x, y, z one after the other, VRM1
        axes), seen the raw landmarks' visibility,
        good each bone's gate. Returns the B local rotations and the hips height."""
        rig, cfg, st, m = self._rig, self.config, self._state, SCALAR
        K = self._kernels
        if good is rig.all_good and st.roll is not None and st.last_good is not None:
            local, (g, have), st_u, st_r, odd = K.steady(V, st.prev_u, st.roll)
            if not odd:
                st.prev_u, st.roll = st_u, st_r
                st.last_good, st.t_good = local, [t] * rig.B
                if have:
                    st.hips_y, st.t_hips = g, t
                    return local, g
                return local, self._hips_idle(t)
        qw, (share, neck, head) = K.bases(V[:42])
        q_hips, q_top = qw[0], qw[1]
        local = rig.trunk_pose(q_hips, share, neck, head)

        prev_u = st.prev_u if st.prev_u is not None else [None] * 4
        roll = st.roll if st.roll is not None else [None] * 4
        legs, legs_ok = [0.0, 0.0], [0.0, 0.0]
        fv = rig.foot_vis_l
        for k in range(4):
            c = rig.limbs[k]
            parent = q_top if k < 2 else q_hips
            ia, ib, ic = rig.limb_vis_l[k]
            plane_ok = seen[ia] and seen[ib] and seen[ic]
            pu = prev_u[k]
            U = V[42 + 3 * k:45 + 3 * k]
            if not (seen[ia] and seen[ib]):   # hold the last seen direction (the transport is then identity)
                U = pu if pu is not None else quat.rotate_parts(parent, c.u0)
            u, f, length, n, w = K.pre[k](U, V[54 + 3 * k:57 + 3 * k], parent, 1.0 if plane_ok else 0.0)
            if pu is None:
                pu = u
            carry = 1.0 - w
            bx, by, bz = w * n[0], w * n[1], w * n[2]
            if k >= 2:
                # A straight leg also has the foot: the ankle barely twists, so the knee's hinge
                # axis follows the foot's lateral axis. Pull the carried roll toward it.
                if plane_ok and seen[fv[2 * k - 4]] and seen[fv[2 * k - 3]]:
                    wf = cfg.foot_roll_weight * (1.0 - w)
                    carry *= 1.0 - wf
                    fr = quat.rotate_parts(qw[3 + k], c.ref)
                    bx, by, bz = bx + wf * fr[0], by + wf * fr[1], bz + wf * fr[2]
                if plane_ok:
                    legs[k - 2], legs_ok[k - 2] = length, 1.0
            if carry == 0.0:      # a bent limb: the hinge plane alone sets the roll
                r = _perp((bx, by, bz), u)
            else:
                if pu[0] * u[0] + pu[1] * u[1] + pu[2] * u[2] < _REVERSED:
                    r0 = _rest_roll(parent, u, c, m)     # no rotation carries a reversed bone's roll
                    r = _perp((carry * r0[0] + bx, carry * r0[1] + by, carry * r0[2] + bz), u)
                else:
                    r0 = roll[k] if roll[k] is not None else _rest_roll(parent, u, c, m)
                    r = K.carry_roll(pu, u, r0, carry, (bx, by, bz))
            prev_u[k], roll[k] = u, r
            if r[0] * r[0] + r[1] * r[1] + r[2] * r[2] < 1e-12:
                r = _rest_roll(parent, u, c, m)
            up, low, end = K.post[k](u, r, f, parent, qw[3 + k])
            iu, il, ie = rig.limb_bones[k]
            local[iu], local[il], local[ie] = up, low, end
        st.prev_u, st.roll = prev_u, roll

        # Low visibility: hold the last good local rotation, then ease to rest.
        hold, ease = cfg.hold_seconds, cfg.hold_seconds + cfg.ease_seconds
        if st.last_good is None:
            st.last_good, st.t_good = list(rig.identity), [-math.inf] * rig.B
        if all(good):
            st.last_good, st.t_good = list(local), [t] * rig.B
        else:
            lg, tg = st.last_good, st.t_good
            for i in range(rig.B):
                if good[i]:
                    lg[i], tg[i] = local[i], t
                else:
                    local[i] = quat.power_parts(lg[i], 1.0 - _ease(t - tg[i], hold, ease, m), m)
        if cfg.grounding:
            g, have = K.ground((V[67], V[70], V[73], V[76]),
                               (seen[fv[0]], seen[fv[1]], seen[fv[2]], seen[fv[3]]), legs, legs_ok, q_hips)
            if have:
                st.hips_y, st.t_hips = g, t
                return local, g
        return local, self._hips_idle(t)

    def _hips_idle(self, t: float) -> float:
        """Hips height on a frame without a grounded foot: the last one, easing to rest."""
        cfg, st, y = self.config, self._state, self._rig.rest_hips[1]
        if not cfg.grounding:
            return y
        return st.hips_y + (y - st.hips_y) * _ease(t - st.t_hips, cfg.hold_seconds,
                                                   cfg.hold_seconds + cfg.ease_seconds, SCALAR)

    # -- batch path ---------------------------------------------------------------------------

    def solve_many(self, frames: list[LandmarkFrame]) -> list[Pose]:
        if not frames:
            return []
        n = len(frames)
        t = np.fromiter((f.t for f in frames), dtype=np.float64, count=n)
        tracked = np.fromiter((f.world is not None for f in frames), dtype=bool, count=n)
        rows = np.zeros((n, L.COUNT, 5))
        for i, f in enumerate(frames):
            if f.world is not None:
                rows[i] = f.world
        local, hips, tracked = self.solve_rows(t, rows, tracked)
        names = self._rig.names
        return [Pose(float(t[i]), bool(tracked[i]), names, local[i], hips[i]) for i in range(n)]

    def solve_rows(self, t: np.ndarray, rows: np.ndarray, tracked: np.ndarray | None = None
                   ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """A sequence as arrays: times ``(N,)``, MediaPipe world rows ``(N, 33, ≥4)`` (x, y, z,
        visibility), and which frames have a person. Rows with NaN/inf landmarks count as no
        person. Returns local rotations ``(N, B, 4)``, hips positions ``(N, 3)`` and ``tracked``."""
        t = np.asarray(t, dtype=np.float64)
        rows = np.asarray(rows, dtype=np.float64)
        n = len(t)
        tracked = np.ones(n, dtype=bool) if tracked is None else np.asarray(tracked, dtype=bool).copy()
        rig, filt = self._rig, self._state.filt
        local = np.empty((n, rig.B, 4))
        hips = np.empty((n, 3))
        step = _even_step(n, BATCH_CHUNK)
        # One pass at a time from the rows to the poses, so each stage reads what the one before
        # left in cache. The pass reads its inputs coordinate by coordinate: (3E, n) rows, seen
        # as (n, 3E) (one buffer for all passes).
        XT = np.empty((3 * len(rig.used), min(step, n)))
        for s in range(0, n, step):
            e = min(s + step, n)
            X, vis = rig.inputs(rows[s:e])                            # (n, 3E), (n, 33)
            tr = tracked[s:e]
            # x·x is finite unless an entry is not (or absurdly large: then ask exactly).
            finite = np.isfinite(np.einsum("ij,ij->i", X, X))
            if not finite.all():
                finite |= np.isfinite(X).all(axis=1)
            tr &= finite
            seen = vis >= self.config.visibility_threshold
            seen &= tr[:, None]                                       # (n, 33)
            Xp = XT[:, :e - s].T
            if filt is not None:
                tk = np.flatnonzero(tr)
                fstep = _even_step(len(tk), FILTER_CHUNK)
                for f in range(0, len(tk), fstep):
                    part = tk[f:f + fstep]
                    if part[-1] - part[0] == len(part) - 1:   # a run of tracked frames: slices, no gather
                        part = slice(part[0], part[-1] + 1)
                        filt.run(t[s:e][part], X[part], Xp[part])
                    else:
                        Xp[part] = filt.run(t[s:e][part], X[part])
            else:
                Xp[...] = X
            local[s:e], hips[s:e] = self._solve_chunk(t[s:e], Xp, seen, tr)
        return local, hips, tracked

    def _solve_chunk(self, t: np.ndarray, X: np.ndarray, seen: np.ndarray, tracked: np.ndarray):
        """Frames ``t (n,)`` with filtered inputs ``X (n, 3E)`` and which landmarks are seen
        ``(n, 33)``."""
        rig, cfg, st, m = self._rig, self.config, self._state, ARRAY
        n, B = len(t), rig.B
        tk = np.flatnonzero(tracked)
        # Frames without a person see the last tracked input (or the rest pose).
        last = _last_seen(tracked)
        if not tracked.all():
            X[last < 0] = st.last_x if st.last_x is not None else rig.rest_x
            X[last >= 0] = X[last[last >= 0]]
        if len(tk):
            st.last_x = X[tk[-1]].copy()
        K = self._kernels
        # The 26 vectors' components in VRM1 axes, x, y, z of each in turn (as rig.M makes them):
        # one product per axis, of the signed weights and that axis's block of input rows.
        XT, E = X.T, len(rig.used)
        V3 = [np.dot(Wc, XT[c * E:(c + 1) * E]) for c, Wc in enumerate(rig.W_axes)]
        V = [V3[c][k] for k in range(len(rig.W)) for c in range(3)]
        qw, (share, neck, head) = K.bases.array(V[:42])
        q_hips = qw[0]
        out = np.empty((B, 4, n))
        for i in rig.rest_bones:
            out[i] = np.array(rig.identity[i])[:, None]

        def put(i, q):
            for j in range(4):
                out[i, j] = q[j]

        for i, q in enumerate(rig.trunk_pose(q_hips, share, neck, head)):
            if q is not rig.identity[i]:
                put(i, q)

        # Limbs: each through its kernels, the roll recurrence for all four at once ((4, n) arrays).
        c = rig.limbs_a
        parents = [qw[1], qw[1], qw[0], qw[0]]
        parent = tuple(np.stack([p_[j] for p_ in parents]) for j in range(4))
        sT = seen.T
        va, vb, vc = rig.limb_vis.T
        valid = sT[va] & sT[vb]
        plane_ok = valid & sT[vc]
        if st.prev_u is not None:
            start = np.array(st.prev_u).T                               # (3, 4)
        else:
            start = np.array(quat.rotate_parts(tuple(q[:, 0:1] for q in parent), c.u0))[..., 0]
        pre = []
        for k in range(4):
            U = V[42 + 3 * k:45 + 3 * k]
            if not valid[k].all():     # hold the last seen direction (the transport is then identity)
                idx = _last_seen(valid[k])
                U = np.where(idx >= 0, np.array(U)[:, np.maximum(idx, 0)], start[:, k:k + 1])
            # (In the kernel's buffers: read in this chunk only.)
            pre.append(K.pre[k].array(tuple(U), tuple(V[54 + 3 * k:57 + 3 * k]), parents[k], plane_ok[k] * 1.0))
        u, f, nrm = (tuple(np.stack([p_[i][j] for p_ in pre]) for j in range(3)) for i in (0, 1, 3))
        length = [p_[2] for p_ in pre]
        w = np.stack([p_[4] for p_ in pre])
        pu = start if st.prev_u is not None else np.array([uc[:, 0] for uc in u])
        fv = rig.foot_vis
        foot = plane_ok[2:] & sT[fv[[0, 2]]] & sT[fv[[1, 3]]]
        wf = np.zeros((4, n))
        wf[2:] = cfg.foot_roll_weight * (1.0 - w[2:]) * foot
        carry = (1.0 - w) * (1.0 - wf)
        # The feet's pull (legs only: the arms' weight is 0).
        fr = quat.rotate_parts(tuple(np.stack((qw[5][j], qw[6][j])) for j in range(4)), tuple(x[2:] for x in c.ref))
        b = tuple(w * nc for nc in nrm)
        for bc, frc in zip(b, fr):
            bc[2:] += wf[2:] * frc
        # The roll as a complex number in a plane frame (p, q) ⊥ u of each frame: the recurrence
        # r_t = carry·T_t r_{t−1} + b_t then becomes z_t = carry·e^{iφ_t} z_{t−1} + b_t, solved in
        # closed form. Any p ⊥ u will do: T_t p_{t−1} in frame t's (p, q) gives e^{iφ_t}.
        u1 = tuple(np.concatenate((p0[:, None], uc), axis=1) for p0, uc in zip(pu, u))   # (4, n+1)
        p, q = K.plane.array(u1)
        p1, q1 = tuple(x[:, 1:] for x in p), tuple(x[:, 1:] for x in q)
        ar, ai, br, bi, rev = K.roll_terms.array(tuple(x[:, :-1] for x in u1), u, tuple(x[:, :-1] for x in p),
                                                 p1, q1, carry, b)
        if st.roll is not None:
            r0 = np.array(st.roll).T
        else:
            r0 = np.array(_rest_roll(tuple(x[:, :1] for x in parent), tuple(x[:, :1] for x in u), c, m))[..., 0]
        p0, q0 = tuple(x[:, 0] for x in p), tuple(x[:, 0] for x in q)
        z0 = _dot(r0, p0) + 1j * _dot(r0, q0)
        a = ar + 1j * ai
        bz = br + 1j * bi
        if rev.any():       # a bone that reversed restarts from its rest roll (as on the live path)
            rr = _rest_roll(parent, u, c, m)
            bz = np.where(rev, bz + carry * (_dot(rr, p1) + 1j * _dot(rr, q1)), bz)
            a = np.where(rev, 0.0, a)
        z = linear_recurrence(a.T, bz.T, z0).T
        zr, zi = z.real, z.imag
        r = tuple(zr * pc + zi * qc for pc, qc in zip(p1, q1))
        st.prev_u = [tuple(float(x[k, -1]) for x in u) for k in range(4)]
        st.roll = [tuple(float(x[k, -1]) for x in r) for k in range(4)]
        weak = zr * zr + zi * zi < 1e-12
        if weak.any():
            r = tuple(np.where(weak, fb, rc) for fb, rc in zip(_rest_roll(parent, u, c, m), r))
        for k in range(4):
            bones = K.post[k].array(tuple(x[k] for x in u), tuple(x[k] for x in r), tuple(x[k] for x in f),
                                    parents[k], qw[3 + k])
            for i, q in zip(rig.limb_bones[k], bones):
                put(i, q)

        # Low visibility: hold the last good local rotation, then ease to rest.
        good = None if seen.all() else (np.dot(~seen, rig.gate) == 0).T     # (B, n)
        if st.last_good is None:
            st.last_good, st.t_good = list(rig.identity), [-math.inf] * B
        hold, ease = cfg.hold_seconds, cfg.hold_seconds + cfg.ease_seconds
        if good is not None and not good.all():
            idx = _last_seen(good)
            have = idx >= 0
            i0 = np.maximum(idx, 0)
            iB = np.arange(B)[:, None]
            lg = np.array(st.last_good)
            held = tuple(np.where(have, out[:, j][iB, i0], lg[:, j:j + 1]) for j in range(4))
            t_held = np.where(have, t[i0], np.array(st.t_good)[:, None])
            eased = quat.power_parts(held, 1.0 - _ease(t - t_held, hold, ease, m), m)
            for j in range(4):
                out[:, j] = np.where(good, out[:, j], eased[j])
            st.last_good = [tuple(float(x[i, -1]) for x in held) for i in range(B)]
            st.t_good = [float(x) for x in t_held[:, -1]]
        else:
            st.last_good = [tuple(x) for x in out[:, :, -1].tolist()]
            st.t_good = [float(t[-1])] * B
        # Sign continuity: each flip changes the sign of everything after it.
        flips = np.empty((B, n), dtype=bool)
        np.less(np.einsum("bjn,bjn->bn", out[:, :, 1:], out[:, :, :-1]), 0.0, out=flips[:, 1:])
        flips[:, 0] = (out[:, :, 0] * st.prev_out).sum(1) < 0.0 if st.prev_out is not None else False
        turned = np.flatnonzero(flips.any(axis=1))      # bones whose sign changes somewhere (few)
        if len(turned):
            out[turned] *= (1.0 - 2.0 * (np.cumsum(flips[turned], axis=1) & 1))[:, None, :]
        st.prev_out = out[:, :, -1].copy()

        hips = np.empty((n, 3))
        hips[:] = rig.rest_hips
        if cfg.grounding:
            ok = plane_ok[2:] * 1.0
            y, have = K.ground.array(tuple(V[3 * 22 + 1:3 * 26:3]), tuple(sT[fv]), (length[2], length[3]),
                                     (ok[0], ok[1]), q_hips)
            idx = _last_seen(have)
            seen_y = idx >= 0
            y_held = np.where(seen_y, y[np.maximum(idx, 0)], st.hips_y)
            t_held = np.where(seen_y, t[np.maximum(idx, 0)], st.t_hips)
            e = _ease(t - t_held, hold, ease, m)
            hips[:, 1] = np.where(have, y, y_held + (rig.rest_hips[1] - y_held) * e)
            st.hips_y, st.t_hips = float(y_held[-1]), float(t_held[-1])
        return out.transpose(2, 0, 1), hips


def solve_batch(frames: list[LandmarkFrame], skeleton: Skeleton, config: SolverConfig | None = None) -> list[Pose]:
    """Offline path: the same result as feeding ``Solver.solve`` frame by frame."""
    return Solver(skeleton, config).solve_many(frames)

"""BlazePose landmarks → local rotations of VRM normalized bones.

Frames: landmarks arrive in MediaPipe world (metres, y down) and are turned into VRM1 normalized
space (``core.frames.mediapipe_to_vrm1``). Every bone rotation below is in VRM1 normalized space;
outputs are *local* rotations (relative to the parent normalized bone, identity = T-pose).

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
  (parallel transport). The first frame starts from the parent's rest hinge axis.
- Low visibility: a bone holds its last good local rotation, then eases to rest.
- Quaternion signs are continuous over time (dot ≥ 0 with the previous frame).

The same array code serves the live path (``Solver.solve``, one frame) and the offline batch path
(``solve_batch``), so both give the same numbers.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from core import landmarks as L
from core import quat
from core.filters import OneEuroFilter, smoothstep
from core.frames import mediapipe_to_vrm1
from core.landmarks import LandmarkFrame
from core.pose import Pose
from core.skeleton import Skeleton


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
# points, so one matrix product (``_WEIGHTS @ points``) makes them all, live or batch.

def _mid(p: np.ndarray, a: int, b: int) -> np.ndarray:
    return 0.5 * (p[..., a, :] + p[..., b, :])


def _combo(*terms: tuple[float, int]) -> np.ndarray:
    """A row of landmark weights: ``sum(w · p[i])`` as a (33,) vector."""
    row = np.zeros(L.COUNT)
    for w, i in terms:
        row[i] += w
    return row


def _vector_weights() -> np.ndarray:
    """``(22, 33)``: every landmark vector the solver uses, as a linear map of the 33 points.

    Rows 0–6: primary vectors of the hips, torso top, head, hands, feet bases; 7–13 their secondary
    vectors; 14–17 upper limb bones (joint a→b); 18–21 lower limb bones (b→c).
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
    upper = [_combo((1, b), (-1, a)) for a, b, _ in _LIMB_JOINTS]
    lower = [_combo((1, c), (-1, b)) for _, b, c in _LIMB_JOINTS]
    return np.stack(prim + sec + upper + lower)


_B_HIPS, _B_TOP, _B_HEAD, _B_LHAND, _B_RHAND, _B_LFOOT, _B_RFOOT = range(7)

#: Limbs: (side, upper, lower, end bone, joints a→b→c, hinge axis at rest).
_LIMBS = (
    ("left", "UpperArm", "LowerArm", "Hand", (L.LEFT_SHOULDER, L.LEFT_ELBOW, L.LEFT_WRIST), (0.0, -1.0, 0.0)),
    ("right", "UpperArm", "LowerArm", "Hand", (L.RIGHT_SHOULDER, L.RIGHT_ELBOW, L.RIGHT_WRIST), (0.0, 1.0, 0.0)),
    ("left", "UpperLeg", "LowerLeg", "Foot", (L.LEFT_HIP, L.LEFT_KNEE, L.LEFT_ANKLE), (1.0, 0.0, 0.0)),
    ("right", "UpperLeg", "LowerLeg", "Foot", (L.RIGHT_HIP, L.RIGHT_KNEE, L.RIGHT_ANKLE), (1.0, 0.0, 0.0)),
)
_LIMB_JOINTS = [lm[4] for lm in _LIMBS]
_LIMB_A = np.array([j[0] for j in _LIMB_JOINTS])
_LIMB_B = np.array([j[1] for j in _LIMB_JOINTS])
_LIMB_C = np.array([j[2] for j in _LIMB_JOINTS])
_WEIGHTS = _vector_weights()
_LIMB_PARENT = np.array([_B_TOP, _B_TOP, _B_HIPS, _B_HIPS])
_REF_FRAMES = np.array([_B_TOP, _B_TOP, _B_HIPS, _B_HIPS, _B_LFOOT, _B_RFOOT])


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.maximum(np.sqrt((v * v).sum(-1, keepdims=True)), 1e-12)


def _frame_matrix(primary: np.ndarray, secondary: np.ndarray) -> np.ndarray:
    """Orthonormal frames ``(..., 3, 3)``, columns (e1 ∥ primary, e2 ⊥ e1 toward secondary, e1×e2)."""
    e1 = _unit(primary)
    e2 = _unit(secondary - (secondary * e1).sum(-1, keepdims=True) * e1)
    out = np.empty(e1.shape + (3,))
    out[..., 0] = e1
    out[..., 1] = e2
    out[..., 2] = quat.cross(e1, e2)
    return out


def _transport(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Rotation matrices ``(..., 3, 3)`` of the minimal rotation taking unit ``a`` to unit ``b``:
    ``c·I + [v]× + v vᵀ / (1 + c)`` with ``v = a × b``, ``c = a · b``."""
    v = quat.cross(a, b)
    c = (a * b).sum(-1)
    m = v[..., :, None] * (v[..., None, :] / np.maximum(1.0 + c, 1e-6)[..., None, None])
    m[..., 0, 0] += c
    m[..., 1, 1] += c
    m[..., 2, 2] += c
    m[..., 0, 1] -= v[..., 2]
    m[..., 0, 2] += v[..., 1]
    m[..., 1, 2] -= v[..., 0]
    m[..., 1, 0] += v[..., 2]
    m[..., 2, 0] -= v[..., 1]
    m[..., 2, 1] += v[..., 0]
    return m


def _affine_scan(A: np.ndarray, b: np.ndarray, r0: np.ndarray) -> np.ndarray:
    """``r_t = A_t r_{t−1} + b_t`` for t = 0…N−1 along axis 0, from ``r_{−1} = r0``.

    A log-depth prefix scan of affine maps, so the recurrence costs O(log N) array passes.
    """
    A = A.copy()
    b = b.copy()
    n = A.shape[0]
    s = 1
    while s < n:
        b[s:] = np.einsum("...ij,...j->...i", A[s:], b[:-s]) + b[s:]
        A[s:] = A[s:] @ A[:-s]
        s *= 2
    return np.einsum("...ij,...j->...i", A, r0) + b


# ---------------------------------------------------------------------------------------------

@dataclass
class _Rig:
    """Everything the solver precomputes from the rest skeleton."""

    skel: Skeleton
    rest_frames: np.ndarray        # (7, 3, 3) rest bases of hips, top, head, hands, feet
    rest_frames_t: np.ndarray      # their transposes (inverses)
    limb_u0: np.ndarray            # (4, 3) rest upper-bone directions
    limb_f0: np.ndarray            # (4, 3) rest lower-bone directions
    limb_h: np.ndarray             # (4, 3) rest hinge axes (⊥ u0)
    limb_hinge: np.ndarray         # (4, 3) hinge axes used for the lower bone (⊥ f0)
    limb_rest_frames_t: np.ndarray  # (4, 3, 3) inverses of the limbs' rest frames
    torso: list[int]               # indices of spine, chest, upperChest present
    neck: int | None
    head: int
    limb_bones: np.ndarray         # (4, 3) indices of upper, lower, end bones
    gate: np.ndarray               # (33, B): 1 where a landmark's visibility gates a bone
    ref_axes: np.ndarray           # (6, 3) rest hinge axes of the 4 limbs, then of the 2 legs again
    blend_sin: np.ndarray          # (2, 4) sines of the roll blend range per limb (low, high)
    max_hinge: np.ndarray          # (4,) hinge limits, radians
    leg_chain: float               # hip→knee→ankle, rest, metres
    ground_offset: float           # rest height of the heel landmarks above y = 0


def _build_rig(skel: Skeleton, cfg: SolverConfig) -> _Rig:
    ix = skel.index
    m = skel.markers
    vec = _WEIGHTS @ m
    rest_frames = _frame_matrix(vec[0:7], vec[7:14])
    u0 = _unit(vec[14:18])
    f0 = _unit(vec[18:22])
    h = np.array([lm[5] for lm in _LIMBS])
    h = _unit(h - (h * u0).sum(-1, keepdims=True) * u0)
    hinge = _unit(h - (h * f0).sum(-1, keepdims=True) * f0)
    limb_bones = np.array([[ix[s + a], ix[s + b], ix[s + c]] for s, a, b, c, _, _ in _LIMBS])
    torso = [ix[n] for n in ("spine", "chest", "upperChest") if n in ix]
    groups: list[np.ndarray] = [np.zeros(0, dtype=int)] * len(skel.names)
    trunk = [L.LEFT_HIP, L.RIGHT_HIP, L.LEFT_SHOULDER, L.RIGHT_SHOULDER]
    face = [L.LEFT_EAR, L.RIGHT_EAR, L.NOSE, L.LEFT_EYE, L.RIGHT_EYE]
    for n, i in ix.items():
        if n in ("hips", "spine", "chest", "upperChest"):
            groups[i] = np.array(trunk)
        elif n in ("neck", "head"):
            groups[i] = np.array(trunk + face)
    for k, (s, a, b, c, (ja, jb, jc), _) in enumerate(_LIMBS):
        end = (L.INDEX[f"{s}_index"], L.INDEX[f"{s}_pinky"]) if c == "Hand" else \
            (L.INDEX[f"{s}_heel"], L.INDEX[f"{s}_foot_index"])
        groups[ix[s + a]] = np.array([ja, jb])
        groups[ix[s + b]] = np.array([jb, jc])
        groups[ix[s + c]] = np.array([jc, *end])
    legs = [np.linalg.norm(m[L.LEFT_KNEE] - m[L.LEFT_HIP]) + np.linalg.norm(m[L.LEFT_ANKLE] - m[L.LEFT_KNEE]),
            np.linalg.norm(m[L.RIGHT_KNEE] - m[L.RIGHT_HIP]) + np.linalg.norm(m[L.RIGHT_ANKLE] - m[L.RIGHT_KNEE])]
    return _Rig(
        skel=skel, rest_frames=rest_frames, rest_frames_t=np.swapaxes(rest_frames, -1, -2).copy(), limb_u0=u0, limb_f0=f0, limb_h=h, limb_hinge=hinge,
        limb_rest_frames_t=np.swapaxes(_frame_matrix(u0, h), -1, -2).copy(), torso=torso, neck=ix.get("neck"), head=ix["head"],
        limb_bones=limb_bones,
        gate=np.stack([np.isin(np.arange(L.COUNT), g).astype(np.float64) for g in groups], axis=1),
        leg_chain=float(np.mean(legs)),
        ground_offset=float(np.mean(m[[L.LEFT_HEEL, L.RIGHT_HEEL, L.LEFT_FOOT_INDEX, L.RIGHT_FOOT_INDEX], 1])),
        ref_axes=np.concatenate((h, h[2:])),
        blend_sin=np.sin(np.radians(np.array([cfg.arm_roll_blend_deg] * 2 + [cfg.leg_roll_blend_deg] * 2))).T.copy(),
        max_hinge=np.radians([cfg.elbow_max_deg] * 2 + [cfg.knee_max_deg] * 2),
    )


@dataclass
class _State:
    """What the solve carries from one frame to the next."""

    prev_u: np.ndarray | None = None      # (4, 3) last upper-bone directions
    roll: np.ndarray | None = None        # (4, 3) roll reference vectors (world)
    last_good: np.ndarray | None = None   # (B, 4) last well-seen local rotations
    t_good: np.ndarray | None = None      # (B,) their times
    prev_out: np.ndarray | None = None    # (B, 4) last output, for sign continuity
    hips_y: float = 0.0                   # last grounded hips height…
    t_hips: float = -np.inf               # …and its time
    filt: OneEuroFilter | None = None


def _solve(rig: _Rig, cfg: SolverConfig, t: np.ndarray, pts: np.ndarray, vis: np.ndarray,
           tracked: np.ndarray, st: _State) -> tuple[np.ndarray, np.ndarray]:
    """Solve N frames in order. pts (N, 33, 3) VRM1 normalized; vis (N, 33); tracked (N,).

    Untracked frames may hold anything finite in ``pts``. Returns local rotations (N, B, 4) and
    hips positions (N, 3); updates ``st``.
    """
    skel = rig.skel
    N, B = len(t), len(skel.names)
    ident = quat.identity()

    # Absolute frames → world rotations.
    vec = _WEIGHTS @ pts                                           # (N, 22, 3)
    R = _frame_matrix(vec[:, 0:7], vec[:, 7:14]) @ rig.rest_frames_t
    qw = quat.from_matrix(R)                                      # (N, 7, 4)
    q_hips, q_top, q_head = qw[:, _B_HIPS], qw[:, _B_TOP], qw[:, _B_HEAD]
    local = np.empty((N, B, 4))
    local[:] = ident
    local[:, 0] = q_hips
    # Torso: hips → top shared equally by the spine bones; top → head shared by neck and head.
    # (One power() for all three shares.)
    torso_rel = quat.mul(quat.conj(q_hips), q_top)
    head_rel = quat.mul(quat.conj(q_top), q_head)
    n_torso = max(len(rig.torso), 1)
    neck_share = cfg.neck_share if rig.neck is not None else 1.0
    shares = quat.power(np.stack((torso_rel, head_rel, head_rel), axis=1),
                        np.array([1.0 / n_torso, neck_share, 1.0 - neck_share]))
    for i in rig.torso:
        local[:, i] = shares[:, 0]
    if rig.neck is not None:
        local[:, rig.neck] = shares[:, 1]
        local[:, rig.head] = shares[:, 2]
    else:
        local[:, rig.head] = head_rel

    # Limbs: directions, hinge planes, roll references.
    vis_ok = (vis >= cfg.visibility_threshold) & tracked[:, None]
    seg_len = np.sqrt((vec[:, 14:22] * vec[:, 14:22]).sum(-1))     # (N, 8) limb bone lengths
    u = vec[:, 14:18] / np.maximum(seg_len[:, :4, None], 1e-12)    # (N, 4, 3)
    f = vec[:, 18:22] / np.maximum(seg_len[:, 4:, None], 1e-12)
    valid = vis_ok[:, _LIMB_A] & vis_ok[:, _LIMB_B]
    plane_ok = valid & vis_ok[:, _LIMB_C]
    if not valid.all():
        # Hold the last seen direction through gaps so the transport below is identity there.
        last = np.maximum.accumulate(np.where(valid, np.arange(N)[:, None], -1), axis=0)
        start = st.prev_u if st.prev_u is not None else \
            quat.rotate(np.stack([q_top[0], q_top[0], q_hips[0], q_hips[0]]), rig.limb_u0)
        u = np.where((last >= 0)[..., None], u[np.maximum(last, 0), np.arange(4)], start)
    parent_q = qw[:, _LIMB_PARENT]                                # (N, 4, 4): top, top, hips, hips
    # The parents' rest hinge axes (first-frame / fallback roll) and, for legs, the feet's.
    refs = quat.rotate(qw[:, _REF_FRAMES], rig.ref_axes)         # (N, 6, 3)
    body_ref, foot_ref = refs[:, :4], refs[:, 4:]
    cross = quat.cross(u, f)
    s = np.sqrt((cross * cross).sum(-1))
    n = cross / np.maximum(s, 1e-12)[..., None]
    # Knees cannot roll the thigh by 180°: a plane normal against the hips' lateral axis is a
    # hyperextended knee, not a flipped leg.
    flip = (n[:, 2:] * body_ref[:, 2:]).sum(-1) < 0
    n[:, 2:] = np.where(flip[..., None], -n[:, 2:], n[:, 2:])
    lo, hi = rig.blend_sin
    w = smoothstep((s - lo) / (hi - lo), 0.0, 1.0) * plane_ok
    prev_u = st.prev_u if st.prev_u is not None else u[0]
    u_prev = np.concatenate((prev_u[None], u[:-1]), axis=0)
    A = (1.0 - w)[..., None, None] * _transport(u_prev, u)
    b = w[..., None] * n
    # A straight leg also has the foot: the ankle barely twists, so the knee's hinge axis follows
    # the foot's lateral axis. Pull the carried roll toward it a little each frame it is seen.
    foot_seen = plane_ok[:, 2:] & vis_ok[:, [L.LEFT_HEEL, L.RIGHT_HEEL]] & vis_ok[:, [L.LEFT_FOOT_INDEX, L.RIGHT_FOOT_INDEX]]
    wf = cfg.foot_roll_weight * foot_seen * (1.0 - w[:, 2:])
    A[:, 2:] *= (1.0 - wf)[..., None, None]
    b[:, 2:] += wf[..., None] * foot_ref
    r0 = st.roll if st.roll is not None else body_ref[0]
    if N == 1:
        r = (np.einsum("lij,lj->li", A[0], r0) + b[0])[None]
    else:
        r = _affine_scan(A, b, r0)
    st.prev_u, st.roll = u[-1].copy(), r[-1].copy()
    r_perp = r - (r * u).sum(-1, keepdims=True) * u
    weak = (r_perp * r_perp).sum(-1) < 1e-12
    if weak.any():
        r_perp = np.where(weak[..., None], body_ref - (body_ref * u).sum(-1, keepdims=True) * u, r_perp)
    R_up = _frame_matrix(u, r_perp) @ rig.limb_rest_frames_t
    q_up = quat.from_matrix(R_up)                                # (N, 4, 4) world
    # Hinge angle of the lower bone in the upper bone's frame.
    f_l = quat.rotate(quat.conj(q_up), f)
    f0 = rig.limb_f0
    ang = np.arctan2((rig.limb_hinge * quat.cross(f0, f_l)).sum(-1), (f0 * f_l).sum(-1))
    ang = np.clip(ang, 0.0, rig.max_hinge)
    q_hinge = quat.from_axis_angle(rig.limb_hinge, ang)
    q_low = quat.mul(q_up, q_hinge)
    q_end = qw[:, [_B_LHAND, _B_RHAND, _B_LFOOT, _B_RFOOT]]
    q_end_rel = quat.mul(quat.conj(q_low), q_end)
    up_i, low_i, end_i = rig.limb_bones.T
    local[:, up_i] = quat.mul(quat.conj(parent_q), q_up)
    twist, swing = quat.swing_twist(q_end_rel[:, :2], f0[:2])
    local[:, low_i[:2]] = quat.mul(q_hinge[:, :2], twist)
    local[:, end_i[:2]] = swing
    local[:, low_i[2:]] = q_hinge[:, 2:]
    local[:, end_i[2:]] = q_end_rel[:, 2:]

    # Low visibility: hold the last good local rotation, then ease to rest.
    good = ((~vis_ok).astype(np.float64) @ rig.gate == 0) & tracked[:, None]   # (N, B)
    if st.last_good is None:
        st.last_good, st.t_good = quat.identity((B,)), np.full(B, -np.inf)
    if not good.all():
        idx = np.maximum.accumulate(np.where(good, np.arange(N)[:, None], -1), axis=0)
        cols = np.arange(B)
        have = idx >= 0
        held = np.where(have[..., None], local[np.maximum(idx, 0), cols], st.last_good)
        t_held = np.where(have, t[np.maximum(idx, 0)], st.t_good)
        e = smoothstep(t[:, None] - t_held, cfg.hold_seconds, cfg.hold_seconds + cfg.ease_seconds)
        eased = quat.power(held, 1.0 - e)
        local = np.where(good[..., None], local, eased)
        st.last_good = held[-1].copy()
        st.t_good = t_held[-1].copy()
        st.last_good[good[-1]] = local[-1, good[-1]]
        st.t_good[good[-1]] = t[-1]
    else:
        st.last_good, st.t_good = local[-1].copy(), np.full(B, t[-1])

    local = quat.make_continuous(local, st.prev_out)
    st.prev_out = local[-1].copy()

    # Hips position: rest height, or the lowest visible foot landmark put on the ground.
    hips = np.tile(skel.rest[0], (N, 1))
    if cfg.grounding:
        legs = seg_len[:, 2:4] + seg_len[:, 6:8]                  # (N, 2) hip→knee→ankle
        legs_ok = valid[:, 2:] & vis_ok[:, _LIMB_C[2:]]
        feet = [L.LEFT_HEEL, L.LEFT_FOOT_INDEX, L.RIGHT_HEEL, L.RIGHT_FOOT_INDEX]
        mid_hip = _mid(pts, L.LEFT_HIP, L.RIGHT_HIP)
        fy = np.where(vis_ok[:, feet], pts[:, feet, 1] - mid_hip[:, None, 1], np.inf).min(axis=1)
        n_ok = legs_ok.sum(axis=1)
        have = np.isfinite(fy) & (n_ok > 0)
        person_leg = (legs * legs_ok).sum(axis=1) / np.maximum(n_ok, 1)
        scale = rig.leg_chain / np.where(have, np.maximum(person_leg, 1e-6), 1.0)
        # The hips bone sits above the hip joints' midpoint; carry that offset with the pelvis.
        above = quat.rotate(q_hips, skel.rest[0] - 0.5 * (skel.markers[L.LEFT_HIP] + skel.markers[L.RIGHT_HIP]))
        y = -fy * scale + rig.ground_offset + above[:, 1]
        # Feet unseen: hold the last grounded height, then ease to rest like the bones do.
        idx = np.maximum.accumulate(np.where(have, np.arange(N), -1))
        ok = idx >= 0
        y_held = np.where(ok, y[np.maximum(idx, 0)], st.hips_y)
        t_held = np.where(ok, t[np.maximum(idx, 0)], st.t_hips)
        e = smoothstep(t - t_held, cfg.hold_seconds, cfg.hold_seconds + cfg.ease_seconds)
        hips[:, 1] = np.where(have, y, y_held + (skel.rest[0, 1] - y_held) * e)
        st.hips_y, st.t_hips = float(y_held[-1]), float(t_held[-1])
    return local, hips


class Solver:
    """Live path: one frame at a time, keeping roll and sign continuity and the filter state."""

    def __init__(self, skeleton: Skeleton, config: SolverConfig | None = None):
        self.skeleton = skeleton
        self.config = config or SolverConfig()
        self._rig = _build_rig(skeleton, self.config)
        self.reset()

    def reset(self) -> None:
        c = self.config
        self._state = _State(filt=OneEuroFilter(c.min_cutoff, c.beta, c.d_cutoff) if c.smoothing else None)
        self._last_pts: np.ndarray | None = None

    def _prepare(self, frames: list[LandmarkFrame]) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        n = len(frames)
        t = np.fromiter((f.t for f in frames), dtype=np.float64, count=n)
        tracked = np.fromiter((f.world is not None for f in frames), dtype=bool, count=n)
        rows = np.empty((n, L.COUNT, 5))
        for i, f in enumerate(frames):
            rows[i] = f.world if f.world is not None else 0.0
        # A frame with NaN/inf landmarks is treated as "no person", never a NaN pose.
        finite = np.isfinite(rows).all(axis=(1, 2))
        if not finite.all():
            tracked &= finite
            rows[~finite] = 0.0
        pts = mediapipe_to_vrm1(rows, self.config.mirror)
        vis = rows[:, :, 3]
        if self.config.mirror:
            vis = vis[:, L.MIRROR]
        return t, pts, vis, tracked

    def _filter(self, t: np.ndarray, pts: np.ndarray, tracked: np.ndarray) -> np.ndarray:
        filt = self._state.filt
        last = self._last_pts
        out = pts.copy()
        for i in range(len(t)):
            if tracked[i]:
                last = filt(float(t[i]), pts[i]) if filt is not None else pts[i]
                out[i] = last
            elif last is not None:
                out[i] = last
        self._last_pts = last
        return out

    def solve_arrays(self, t: np.ndarray, pts: np.ndarray, vis: np.ndarray, tracked: np.ndarray
                     ) -> tuple[np.ndarray, np.ndarray]:
        """Frames as arrays (VRM1 normalized points, see ``_solve``) → (local (N,B,4), hips (N,3))."""
        if self.config.smoothing or not tracked.all():
            pts = self._filter(t, pts, tracked)
        return _solve(self._rig, self.config, t, pts, vis, tracked, self._state)

    def solve_many(self, frames: list[LandmarkFrame]) -> list[Pose]:
        if not frames:
            return []
        t, pts, vis, tracked = self._prepare(frames)
        local, hips = self.solve_arrays(t, pts, vis, tracked)
        names = self.skeleton.names
        return [Pose(float(t[i]), bool(tracked[i]), names, local[i], hips[i]) for i in range(len(frames))]

    def solve(self, frame: LandmarkFrame) -> Pose:
        return self.solve_many([frame])[0]


def solve_batch(frames: list[LandmarkFrame], skeleton: Skeleton, config: SolverConfig | None = None) -> list[Pose]:
    """Offline path: the same result as feeding ``Solver.solve`` frame by frame."""
    return Solver(skeleton, config).solve_many(frames)

"""A synthetic boxing clip for the world harness (tests/world_eval.py; issue 17's ≤ 7° lean bar).

There is no boxing mocap among the fixtures, so the motion is built on the default skeleton by
forward kinematics (``core.skeleton``), the legs placed by an analytic two-bone IK onto feet that
stand where the script says: an orthodox guard (left foot forward, the stance turned 25° to the
right, knees bent), **on the balls of the feet** (each foot pitched toe-down 9–15°: the toe point on
the floor, the heel 3–6 cm up), bouncing (the pelvis 2.5 cm up and down at 2.2 Hz, the heels with
it), shifting the weight (the pelvis ±6 cm sideways, ±4 cm forward, slowly), punching (jabs, a
cross with the chest turned into it, a hook) and stepping (the lead foot 25 cm forward, the rear
foot following; later both back). Frame: VRM1 world (metres, +Y up, the floor at y = 0 after the
scene's own floor fit, the person facing +Z, +X its left), 30 fps, 12 s.

:func:`boxing_points` returns ``(t, points (N, 33, 3), hips (N, 3))``: the landmarks of the posed
skeleton and the mid-hip, which :func:`world_eval.scene` turns into a :class:`world_eval.Scene`.
"""
from __future__ import annotations

import numpy as np

from posebridge.core import landmarks as L
from posebridge.core import quat
from posebridge.core.skeleton import Skeleton, default_skeleton, forward_kinematics, landmarks_from_world

X, Y, Z = np.eye(3)
FPS, SECONDS = 30.0, 12.0
STANCE_YAW_DEG = -25.0          # the stance turned to the right (the left side toward the camera)
BOUNCE_M, BOUNCE_HZ = 0.025, 2.2
#: Punches: (start s, side, kind); each lasts PUNCH_S (out and back).
PUNCHES = ((1.0, "left", "jab"), (1.6, "left", "jab"), (2.4, "right", "cross"), (5.5, "left", "jab"),
           (6.1, "right", "cross"), (6.8, "left", "hook"), (9.6, "left", "jab"), (10.3, "right", "cross"))
PUNCH_S = 0.4
#: Steps: (start s, foot, forward m); each swing lasts STEP_S, the foot lifted STEP_LIFT_M.
STEPS = ((3.5, "left", 0.25), (3.9, "right", 0.25), (8.0, "right", -0.25), (8.4, "left", -0.25))
STEP_S, STEP_LIFT_M = 0.35, 0.06


def _rot(axis: np.ndarray, deg) -> np.ndarray:
    return quat.from_axis_angle(axis, np.radians(np.asarray(deg, dtype=np.float64)))


def _ease(u: np.ndarray) -> np.ndarray:
    u = np.clip(u, 0.0, 1.0)
    return u * u * (3.0 - 2.0 * u)


def _pulse(t: np.ndarray, start: float, length: float) -> np.ndarray:
    """0 → 1 → 0 over ``[start, start + length]`` (a punch out and back), smooth."""
    u = np.clip((t - start) / length, 0.0, 1.0)
    return np.sin(np.pi * u) ** 2


def _frame(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``(..., 3, 3)`` columns: a, b made ⊥ a, a × b (all unit)."""
    e1 = a / np.linalg.norm(a, axis=-1, keepdims=True)
    e2 = b - e1 * np.sum(e1 * b, -1, keepdims=True)
    e2 /= np.linalg.norm(e2, axis=-1, keepdims=True)
    return np.stack((e1, e2, np.cross(e1, e2)), axis=-1)


def _aim(rest_dir: np.ndarray, rest_ref: np.ndarray, dirs: np.ndarray, refs: np.ndarray) -> np.ndarray:
    """World rotations ``(N, 4)`` taking the rest direction to ``dirs`` and the rest reference
    (⊥-ised) to ``refs`` (⊥-ised)."""
    r0 = _frame(rest_dir[None], rest_ref[None])
    return quat.normalize(quat.from_matrix(_frame(dirs, refs) @ np.swapaxes(r0, -1, -2)))


def _feet(t: np.ndarray, stance: np.ndarray) -> dict[str, np.ndarray]:
    """Each foot's toe point on the floor ``(N, 3)`` (with a swing's lift) and its heading."""
    fwd = quat.rotate(stance, Z)
    side = quat.rotate(stance, X)
    base = {"left": 0.15 * side[0] + 0.20 * fwd[0], "right": -0.15 * side[0] - 0.20 * fwd[0]}
    out = {}
    for s in ("left", "right"):
        p = np.repeat(base[s][None], len(t), axis=0)
        for start, foot, dist in STEPS:
            if foot == s:
                u = (t - start) / STEP_S
                p += np.outer(_ease(u), dist * fwd[0])
                p[:, 1] += STEP_LIFT_M * np.sin(np.pi * np.clip(u, 0.0, 1.0))
        out[s] = p
    return out


def place_leg(skel: Skeleton, q: np.ndarray, rot: np.ndarray, pos: np.ndarray, side: str,
              ankle: np.ndarray, foot_w: np.ndarray, pole: np.ndarray) -> None:
    """Analytic two-bone IK, in place on ``q`` (local rotations ``(N, B, 4)``): the ``side`` leg's
    upper and lower leg turned so the ankle reaches ``ankle`` ``(N, 3)`` (world, metres; at most
    99.5 % of the leg's length away) with the knee bending toward ``pole`` ``(N, 3)`` (the foot's
    heading), and the foot bone's world rotation set to ``foot_w`` ``(N, 4)``. ``rot, pos``: the
    posed skeleton's world rotations and positions (:func:`forward_kinematics`), for the hip."""
    ix = skel.index
    ul, ll, ft = ix[f"{side}UpperLeg"], ix[f"{side}LowerLeg"], ix[f"{side}Foot"]
    hip = pos[:, ul]
    l1 = np.linalg.norm(skel.rest[ll] - skel.rest[ul])
    l2 = np.linalg.norm(skel.rest[ft] - skel.rest[ll])
    d = ankle - hip
    dist = np.minimum(np.linalg.norm(d, axis=-1), 0.995 * (l1 + l2))
    dn = d / np.linalg.norm(d, axis=-1, keepdims=True)
    pole = pole - dn * np.sum(pole * dn, -1, keepdims=True)
    pole /= np.linalg.norm(pole, axis=-1, keepdims=True)
    a = (l1 * l1 - l2 * l2 + dist * dist) / (2.0 * dist)        # along hip → ankle to the knee's foot
    h = np.sqrt(np.maximum(l1 * l1 - a * a, 0.0))
    knee = hip + dn * a[:, None] + pole * h[:, None]
    ankle = hip + dn * dist[:, None]
    fwd_rest = Z
    w_ul = _aim(skel.rest[ll] - skel.rest[ul], fwd_rest, knee - hip, pole)
    w_ll = _aim(skel.rest[ft] - skel.rest[ll], fwd_rest, ankle - knee, pole)
    parent = rot[:, skel.parents[ul]]
    q[:, ul] = quat.mul(quat.conj(parent), w_ul)
    q[:, ll] = quat.mul(quat.conj(w_ul), w_ll)
    q[:, ft] = quat.mul(quat.conj(w_ll), foot_w)


def boxing_local(skel: Skeleton, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``(local (N, B, 4), hips_position (N, 3))`` of the script on ``skel``."""
    n, ix = len(t), skel.index
    B = len(skel.names)
    q = quat.identity((n, B))
    stance = _rot(Y, np.full(1, STANCE_YAW_DEG))
    # The pelvis: low (knees bent), bouncing, the weight shifting side to side and back and forth.
    bounce = 0.5 * BOUNCE_M * (1.0 - np.cos(2.0 * np.pi * BOUNCE_HZ * t))
    sway = 0.06 * np.sin(2.0 * np.pi * t / 2.7)
    surge = 0.04 * np.sin(2.0 * np.pi * t / 4.1 + 1.0)
    step_fwd = np.zeros(n)
    for start, _, dist in STEPS:
        step_fwd += 0.5 * dist * _ease((t - start) / STEP_S)   # the body follows both feet halfway each
    side, fwd = quat.rotate(stance, X)[0], quat.rotate(stance, Z)[0]
    hips_pos = np.zeros((n, 3))
    hips_pos[:] = skel.rest[ix["hips"]] + 0.01 * fwd
    hips_pos[:, 1] += -0.11 + bounce
    hips_pos += np.outer(sway, side) + np.outer(surge + step_fwd, fwd)
    # Punches: the chest turns into a cross, the hips a little; a hook swings the lead arm across.
    cross = sum(_pulse(t, s0, PUNCH_S) for s0, s, k in PUNCHES if k == "cross")
    hook = sum(_pulse(t, s0, PUNCH_S) for s0, s, k in PUNCHES if k == "hook")
    yaw = STANCE_YAW_DEG + 8.0 * np.sin(2.0 * np.pi * t / 3.3) + 15.0 * cross - 15.0 * hook
    q[:, ix["hips"]] = quat.mul(_rot(Y, yaw), _rot(X, np.full(n, 6.0)))
    for b, d in (("spine", 5.0), ("chest", 5.0), ("upperChest", 3.0)):
        if b in ix:
            q[:, ix[b]] = quat.mul(_rot(Y, 12.0 * cross - 10.0 * hook), _rot(X, np.full(n, d)))
    q[:, ix["neck"]] = _rot(X, np.full(n, -8.0))
    q[:, ix["head"]] = _rot(X, np.full(n, 4.0))
    for s, sgn in (("left", 1.0), ("right", -1.0)):
        # Guard: upper arm down 60° and forward 55°, elbow bent 125°; a jab/cross reaches forward
        # at shoulder height with the elbow almost straight; a hook keeps the elbow at 90°.
        out = sum(_pulse(t, s0, PUNCH_S) for s0, side_, k in PUNCHES if side_ == s and k != "hook")
        hk = sum(_pulse(t, s0, PUNCH_S) for s0, side_, k in PUNCHES if side_ == s and k == "hook")
        elev = -60.0 + 55.0 * out + 55.0 * hk
        swing = 55.0 + 30.0 * out + 20.0 * hk
        elbow = 125.0 - 115.0 * out - 35.0 * hk
        q[:, ix[f"{s}UpperArm"]] = quat.mul(_rot(Y, -sgn * swing), quat.mul(_rot(Z, sgn * elev), _rot(X, sgn * 20.0 * np.ones(n))))
        q[:, ix[f"{s}LowerArm"]] = _rot(-sgn * Y, elbow)
        q[:, ix[f"{s}Hand"]] = _rot(Z, sgn * 10.0 * np.ones(n))
    q = quat.normalize(q)
    # The legs: each foot pitched toe-down (on the ball of the foot; more at the bounce's low point,
    # where the heel drops less than the hips: the heel 3-6 cm up), turned with the stance (the rear
    # foot 20° further out), and the knee solved to reach it, bending toward the toes.
    rot, pos = forward_kinematics(skel, q, hips_pos)
    feet = _feet(t, stance)
    for s, out_deg in (("left", 0.0), ("right", -20.0)):
        ft = ix[f"{s}Foot"]
        toe_lm = getattr(L, f"{s.upper()}_FOOT_INDEX")
        heading = _rot(Y, np.full(n, STANCE_YAW_DEG + out_deg))
        raise_deg = 12.0 - 3.0 * np.cos(2.0 * np.pi * BOUNCE_HZ * t)      # 9–15°
        foot_w = quat.mul(heading, _rot(X, raise_deg))
        toe_rel = skel.markers[toe_lm] - skel.rest[ft]
        ankle = feet[s] + np.array([0.0, skel.markers[toe_lm, 1], 0.0]) - quat.rotate(foot_w, toe_rel)
        place_leg(skel, q, rot, pos, s, ankle, foot_w, quat.rotate(heading, Z))
    return quat.normalize(q), hips_pos


def boxing_points(skel: Skeleton | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(t (N,), points (N, 33, 3), hips (N, 3))``: the boxing script's landmarks on ``skel``
    (default: the default skeleton, human proportions) and its mid-hip, VRM1 world."""
    return scripted_points(boxing_local, skel or default_skeleton(), SECONDS, FPS)


def scripted_points(local_of, skel: Skeleton, seconds: float, fps: float
                    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(t, points (N, 33, 3), mid-hip (N, 3))`` of a script ``local_of(skel, t) -> (local,
    hips_position)`` posed on ``skel`` by forward kinematics, ``seconds`` long at ``fps``."""
    t = np.arange(int(round(seconds * fps))) / fps
    local, hips_pos = local_of(skel, t)
    rot, pos = forward_kinematics(skel, local, hips_pos)
    pts = landmarks_from_world(skel, rot, pos)
    mid = 0.5 * (pts[:, L.LEFT_HIP] + pts[:, L.RIGHT_HIP])
    return t, pts, mid

"""Accuracy measures for the solver: truth and solution are local rotations on the same skeleton."""
from __future__ import annotations

import numpy as np

from core import landmarks as L
from core import quat
from core.skeleton import Skeleton, forward_kinematics

LIMBS = ("leftUpperArm", "leftLowerArm", "leftHand", "rightUpperArm", "rightLowerArm", "rightHand",
         "leftUpperLeg", "leftLowerLeg", "leftFoot", "rightUpperLeg", "rightLowerLeg", "rightFoot")
_CHILD = {"UpperArm": "LowerArm", "LowerArm": "Hand", "UpperLeg": "LowerLeg", "LowerLeg": "Foot"}


def rest_directions(skel: Skeleton) -> dict[str, np.ndarray]:
    """Each measured bone's rest direction: to its child joint, or for hands/feet to the
    knuckles / toe landmark."""
    out = {}
    m, r, ix = skel.markers, skel.rest, skel.index
    for b in LIMBS:
        side, part = ("left", b[4:]) if b.startswith("left") else ("right", b[5:])
        if part in _CHILD:
            d = r[ix[side + _CHILD[part]]] - r[ix[b]]
        elif part == "Hand":
            S = side.upper()
            d = 0.5 * (m[getattr(L, S + "_INDEX")] + m[getattr(L, S + "_PINKY")]) - r[ix[b]]
        else:
            d = m[getattr(L, side.upper() + "_FOOT_INDEX")] - r[ix[b]]
        out[b] = d / np.linalg.norm(d)
    return out


def _deg_between(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    a = a / np.maximum(np.linalg.norm(a, axis=-1, keepdims=True), 1e-12)
    b = b / np.maximum(np.linalg.norm(b, axis=-1, keepdims=True), 1e-12)
    return np.degrees(np.arccos(np.clip(np.sum(a * b, -1), -1, 1)))


def errors(skel: Skeleton, truth: np.ndarray, solved: np.ndarray) -> dict[str, np.ndarray]:
    """Per-frame errors in degrees: bone directions, hinge planes (flexion > 20°), facings."""
    zero = np.zeros(truth.shape[:-2] + (3,))
    rt, _ = forward_kinematics(skel, truth, zero)
    rs, _ = forward_kinematics(skel, solved, zero)
    ix = skel.index
    dirs = rest_directions(skel)
    out: dict[str, np.ndarray] = {}
    for b, d in dirs.items():
        out[b] = _deg_between(quat.rotate(rt[..., ix[b], :], d), quat.rotate(rs[..., ix[b], :], d))
    for side in ("left", "right"):
        for up, lo in (("UpperArm", "LowerArm"), ("UpperLeg", "LowerLeg")):
            u_t = quat.rotate(rt[..., ix[side + up], :], dirs[side + up])
            f_t = quat.rotate(rt[..., ix[side + lo], :], dirs[side + lo])
            u_s = quat.rotate(rs[..., ix[side + up], :], dirs[side + up])
            f_s = quat.rotate(rs[..., ix[side + lo], :], dirs[side + lo])
            flex = _deg_between(u_t, f_t)
            e = _deg_between(np.cross(u_t, f_t), np.cross(u_s, f_s))
            out[f"{side}{lo}.hinge"] = np.where(flex > 20, e, np.nan)
    top = [n for n in ("upperChest", "chest", "spine") if n in ix][0]
    for name, b in (("hips.facing", "hips"), ("chest.facing", top), ("head.facing", "head")):
        out[name] = _deg_between(quat.rotate(rt[..., ix[b], :], [0, 0, 1.0]), quat.rotate(rs[..., ix[b], :], [0, 0, 1.0]))
    return out


def summary(errs: dict[str, np.ndarray]) -> dict[str, tuple[float, float]]:
    return {k: (float(np.nanmedian(v)), float(np.nanpercentile(v, 95))) for k, v in errs.items()}

"""The solver on real motion: CMU mocap subject 01 (01_01.bvh, 120 fps) turned into BlazePose
landmarks, solved on our avatars, compared with the mocap's own segment directions."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from core import landmarks as L
from core import quat
from core.frames import vrm1_to_mediapipe
from core.landmarks import LandmarkFrame
from core.skeleton import HEAD_MARKERS, default_skeleton, forward_kinematics
from core.solver import SolverConfig, solve_batch
from protocols.bvh import read_bvh
from protocols.vrm import load_avatar

SHARED = Path(__file__).resolve().parents[1].parent / "shared" / "data"
BVH = SHARED / "mocap" / "01_01.bvh"
FIXTURES = Path(__file__).with_name("fixtures")

# Landmarks carried by a joint's world rotation, offsets in the mocap's rest frame (metres): the
# cgspeed skeleton stands in a T-pose facing +Z with +X on its left, like VRM 1.0.
_HAND = {"INDEX": (0.095, 0.0, 0.03), "PINKY": (0.08, 0.0, -0.032), "THUMB": (0.055, -0.01, 0.055)}
_HEAD = HEAD_MARKERS  # where BlazePose puts the face on a head (core.skeleton)
#: Our bone → the mocap joint whose local rotation is the truth's motion for the pop check.
TRUTH_JOINT = {"hips": "Hips", "spine": "LowerBack", "chest": "Spine", "upperChest": "Spine1", "neck": "Neck",
               "head": "Head", "leftUpperArm": "LeftArm", "leftLowerArm": "LeftForeArm", "leftHand": "LeftHand",
               "rightUpperArm": "RightArm", "rightLowerArm": "RightForeArm", "rightHand": "RightHand",
               "leftUpperLeg": "LeftUpLeg", "leftLowerLeg": "LeftLeg", "leftFoot": "LeftFoot",
               "rightUpperLeg": "RightUpLeg", "rightLowerLeg": "RightLeg", "rightFoot": "RightFoot"}


def mocap_landmarks(step: int = 4):
    """(times, MediaPipe world rows (N, 33, 5), mocap local rotations by joint name)."""
    clip = read_bvh(BVH)
    rot, pos = clip.world()
    rot, pos = rot[::step], pos[::step]
    j = {n: i for i, n in enumerate(clip.names)}
    legs = (np.linalg.norm(clip.offsets[j["LeftLeg"]]) + np.linalg.norm(clip.offsets[j["LeftFoot"]]))
    scale = 0.85 / legs                                   # file units → metres (an 0.85 m leg)
    pos = pos * scale
    n = len(pos)
    pts = np.zeros((n, 33, 3))
    for s, S in (("Left", "LEFT"), ("Right", "RIGHT")):
        g = lambda k: getattr(L, f"{S}_{k}")  # noqa: E731
        sign = 1.0 if s == "Left" else -1.0
        pts[:, g("SHOULDER")] = pos[:, j[f"{s}Arm"]]
        pts[:, g("ELBOW")] = pos[:, j[f"{s}ForeArm"]]
        pts[:, g("WRIST")] = pos[:, j[f"{s}Hand"]]
        for k, off in _HAND.items():
            o = np.array([sign * off[0], off[1], off[2]])
            pts[:, g(k)] = pos[:, j[f"{s}Hand"]] + quat.rotate(rot[:, j[f"{s}Hand"]], o)
        pts[:, g("HIP")] = pos[:, j[f"{s}UpLeg"]]
        pts[:, g("KNEE")] = pos[:, j[f"{s}Leg"]]
        pts[:, g("ANKLE")] = pos[:, j[f"{s}Foot"]]
        pts[:, g("HEEL")] = pos[:, j[f"{s}Foot"]] + quat.rotate(rot[:, j[f"{s}Foot"]], np.array([0.0, -0.06, -0.06]))
        pts[:, g("FOOT_INDEX")] = pos[:, j[f"{s}ToeBase"]] + quat.rotate(rot[:, j[f"{s}ToeBase"]], np.array([0.0, 0.0, 0.05]))
    for k, off in _HEAD.items():
        pts[:, k] = pos[:, j["Head"]] + quat.rotate(rot[:, j["Head"]], np.asarray(off))
    pts -= 0.5 * (pts[:, L.LEFT_HIP:L.LEFT_HIP + 1] + pts[:, L.RIGHT_HIP:L.RIGHT_HIP + 1])
    rows = np.ones((n, 33, 5))
    rows[..., :3] = vrm1_to_mediapipe(pts)
    local = {name: clip.rotations[::step, j[name]] for name in set(TRUTH_JOINT.values())}
    return clip.times[::step], rows, local, pts


SEGMENTS = {  # bone: (from landmark, to landmark(s))
    "leftUpperArm": (L.LEFT_SHOULDER, [L.LEFT_ELBOW]), "leftLowerArm": (L.LEFT_ELBOW, [L.LEFT_WRIST]),
    "rightUpperArm": (L.RIGHT_SHOULDER, [L.RIGHT_ELBOW]), "rightLowerArm": (L.RIGHT_ELBOW, [L.RIGHT_WRIST]),
    "leftUpperLeg": (L.LEFT_HIP, [L.LEFT_KNEE]), "leftLowerLeg": (L.LEFT_KNEE, [L.LEFT_ANKLE]),
    "rightUpperLeg": (L.RIGHT_HIP, [L.RIGHT_KNEE]), "rightLowerLeg": (L.RIGHT_KNEE, [L.RIGHT_ANKLE]),
    "leftHand": (L.LEFT_WRIST, [L.LEFT_INDEX, L.LEFT_PINKY]), "rightHand": (L.RIGHT_WRIST, [L.RIGHT_INDEX, L.RIGHT_PINKY]),
    "leftFoot": (L.LEFT_HEEL, [L.LEFT_FOOT_INDEX]), "rightFoot": (L.RIGHT_HEEL, [L.RIGHT_FOOT_INDEX]),
}


def _seg(p: np.ndarray, a: int, b: list[int]) -> np.ndarray:
    d = p[..., b, :].mean(axis=-2) - p[..., a, :]
    return d / np.linalg.norm(d, axis=-1, keepdims=True)


@pytest.fixture(scope="module")
def mocap():
    return mocap_landmarks()


@pytest.mark.parametrize("avatar", ["default", "addon_debug_robot_vrm1.vrm", "univrm_EmissionMigration_v0.107.0.vrm"])
def test_mocap_directions_and_no_pops(mocap, avatar):
    t, rows, truth_local, truth_pts = mocap
    skel = default_skeleton() if avatar == "default" else load_avatar(FIXTURES / "avatars" / avatar).skeleton
    poses = solve_batch([LandmarkFrame(float(t[i]), rows[i]) for i in range(len(t))], skel, SolverConfig(smoothing=False))
    sol = np.stack([p.rotations for p in poses])
    rot, _ = forward_kinematics(skel, sol, np.zeros((len(t), 3)))
    m = skel.markers
    for bone, (a, b) in SEGMENTS.items():
        d_rest = _seg(m, a, b)
        d_sol = quat.rotate(rot[:, skel.index[bone]], d_rest)
        err = np.degrees(np.arccos(np.clip(np.sum(d_sol * _seg(truth_pts, a, b), -1), -1, 1)))
        assert np.median(err) <= 0.5 and np.percentile(err, 95) <= 2.0, (bone, np.median(err), np.percentile(err, 95))
    # Continuity: no bone jumps by > 30° in a frame while the mocap joint moves < 10°.
    for bone, joint in TRUTH_JOINT.items():
        if bone not in skel.index:
            continue
        q = sol[:, skel.index[bone]]
        jump = np.degrees(quat.angle_between(q[:-1], q[1:]))
        tq = truth_local[joint]
        moved = np.degrees(quat.angle_between(tq[:-1], tq[1:]))
        bad = np.flatnonzero((jump > 30.0) & (moved < 10.0))
        assert bad.size == 0, (bone, bad[:5], jump[bad[:5]])

"""The solver on real motion: CMU mocap subject 01 (tests/fixtures/mocap/01_01.bvh, 120 fps, taken at
30 fps) turned into BlazePose landmarks (solver_eval.mocap_landmarks), solved on our avatars,
compared with the mocap's own segment directions."""
from __future__ import annotations

import numpy as np
import pytest

from posebridge.core import landmarks as L
from posebridge.core import quat
from posebridge.core.landmarks import LandmarkFrame
from posebridge.core.skeleton import default_skeleton, forward_kinematics
from posebridge.core.solver import SolverConfig, solve_batch
from posebridge.protocols.vrm import load_avatar
from solver_eval import FIXTURES, mocap_landmarks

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
    return mocap_landmarks("cmu_01_01")


def test_the_clip_is_a_person_at_30_fps(mocap):
    """The fixture read as the marker model means: 22.9 s at 30 fps, a 0.85 m leg, and in the
    mocap's rest pose a level sole under each ankle (heel and toe 7 cm below it)."""
    assert len(mocap.t) == 688 and np.allclose(np.diff(mocap.t), 4 / 120.0, atol=1e-5)
    p = mocap.points
    leg = np.linalg.norm(p[:, L.LEFT_KNEE] - p[:, L.LEFT_HIP], axis=-1) + \
        np.linalg.norm(p[:, L.LEFT_ANKLE] - p[:, L.LEFT_KNEE], axis=-1)
    assert np.allclose(leg, 0.85, atol=1e-6)
    r = mocap.rest_points
    for a, h, t in ((L.LEFT_ANKLE, L.LEFT_HEEL, L.LEFT_FOOT_INDEX), (L.RIGHT_ANKLE, L.RIGHT_HEEL, L.RIGHT_FOOT_INDEX)):
        assert r[h, 1] == pytest.approx(r[t, 1], abs=1e-12) and r[a, 1] - r[h, 1] == pytest.approx(0.07, abs=1e-12)


@pytest.mark.parametrize("avatar", ["default", "addon_debug_robot_vrm1.vrm", "addon_minimal_vrm0.vrm",
                                    "univrm_EmissionMigration_v0.107.0.vrm"])
def test_mocap_directions_and_no_pops(mocap, avatar):
    skel = default_skeleton() if avatar == "default" else load_avatar(FIXTURES / "avatars" / avatar).skeleton
    t, rows = mocap.t, mocap.rows
    poses = solve_batch([LandmarkFrame(float(t[i]), rows[i]) for i in range(len(t))], skel, SolverConfig(smoothing="off"))
    sol = np.stack([p.rotations for p in poses])
    rot, _ = forward_kinematics(skel, sol, np.zeros((len(t), 3)))
    m = skel.markers
    for bone, (a, b) in SEGMENTS.items():
        d_rest = _seg(m, a, b)
        d_sol = quat.rotate(rot[:, skel.index[bone]], d_rest)
        err = np.degrees(np.arccos(np.clip(np.sum(d_sol * _seg(mocap.points, a, b), -1), -1, 1)))
        assert np.median(err) <= 0.5 and np.percentile(err, 95) <= 2.0, (bone, np.median(err), np.percentile(err, 95))
    # Continuity: no bone jumps by > 30° in a frame while the mocap joint moves < 10°.
    for bone, joint in mocap.truth_joint.items():
        if bone not in skel.index:
            continue
        q = sol[:, skel.index[bone]]
        jump = np.degrees(quat.angle_between(q[:-1], q[1:]))
        tq = mocap.local[joint]
        moved = np.degrees(quat.angle_between(tq[:-1], tq[1:]))
        bad = np.flatnonzero((jump > 30.0) & (moved < 10.0))
        assert bad.size == 0, (bone, bad[:5], jump[bad[:5]])

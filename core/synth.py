"""Ground truth: anatomically plausible random poses, and the BlazePose landmarks they produce.

Poses are local rotations of normalized bones (VRM1 normalized space). Landmarks come out in the
MediaPipe world frame (metres, y down, origin at mid-hip), as BlazePose would report them.
"""
from __future__ import annotations

import numpy as np

from posebridge.core import landmarks as L
from posebridge.core import quat
from posebridge.core.frames import vrm1_to_mediapipe
from posebridge.core.skeleton import Skeleton, forward_kinematics, landmarks_from_world

X, Y, Z = np.eye(3)


def _rot(axis: np.ndarray, deg: np.ndarray) -> np.ndarray:
    return quat.from_axis_angle(axis, np.radians(deg))


def random_poses(skel: Skeleton, n: int, rng: np.random.Generator, *, yaw: float = 90.0,
                 tilt: float = 8.0, bend: float = 3.0) -> np.ndarray:
    """``(n, B, 4)`` local rotations: body yaw ±``yaw``°, elbows/knees 0–150°, wrists, feet, head.

    ``tilt``: pelvis pitch/roll range; ``bend``: pitch/roll range of each spine bone (degrees).
    """
    B = len(skel.names)
    q = quat.identity((n, B))
    u = lambda lo, hi: rng.uniform(lo, hi, n)  # noqa: E731
    ix = skel.index

    def put(name: str, value: np.ndarray) -> None:
        if name in ix:
            q[:, ix[name]] = value

    # The pelvis tilt and the spine's bend are not separable from BlazePose's points (the solver
    # gives the bend to the hips): keep them modest, and the twist (which is observable) large.
    put("hips", quat.mul(_rot(Y, u(-yaw, yaw)), quat.mul(_rot(X, u(-tilt, tilt)), _rot(Z, u(-tilt, tilt)))))
    for b in ("spine", "chest", "upperChest"):
        put(b, quat.mul(_rot(Y, u(-12, 12)), quat.mul(_rot(X, u(-bend, bend)), _rot(Z, u(-bend, bend)))))
    put("neck", quat.mul(_rot(Y, u(-25, 25)), _rot(X, u(-12, 12))))
    put("head", quat.mul(_rot(Y, u(-35, 35)), quat.mul(_rot(X, u(-20, 20)), _rot(Z, u(-15, 15)))))
    for side, sgn in (("left", 1.0), ("right", -1.0)):
        put(f"{side}Shoulder", quat.mul(_rot(Z, sgn * u(-5, 15)), _rot(Y, sgn * u(-10, 10))))
        # Upper arm: swing the arm anywhere from down by the side to overhead and forward, then roll.
        elev = u(-80, 85)             # about Z: + raises the arm
        fwd = u(-30, 100)             # about Y: + swings it forward
        roll = u(-80, 80)             # about the arm (X)
        put(f"{side}UpperArm", quat.mul(_rot(Y, -sgn * fwd), quat.mul(_rot(Z, sgn * elev), _rot(X, sgn * roll))))
        put(f"{side}LowerArm", quat.mul(_rot(-sgn * Y, u(0, 150)), _rot(X, sgn * u(-70, 70))))
        put(f"{side}Hand", quat.mul(_rot(Y, u(-30, 30)), _rot(Z, sgn * u(-60, 60))))
        put(f"{side}UpperLeg", quat.mul(_rot(X, -u(-30, 100)), quat.mul(_rot(Z, sgn * u(-5, 35)), _rot(Y, sgn * u(-30, 30)))))
        put(f"{side}LowerLeg", _rot(X, u(0, 150)))
        put(f"{side}Foot", quat.mul(_rot(X, u(-35, 35)), _rot(Z, u(-15, 15))))
    return quat.normalize(q)


def pose_landmarks(skel: Skeleton, local: np.ndarray, hips: np.ndarray | None = None) -> np.ndarray:
    """MediaPipe world landmarks ``(..., 33, 3)`` of posed skeletons (origin at mid-hip)."""
    hp = np.zeros(local.shape[:-2] + (3,)) if hips is None else hips
    rot, pos = forward_kinematics(skel, local, hp)
    pts = landmarks_from_world(skel, rot, pos)
    pts = pts - 0.5 * (pts[..., L.LEFT_HIP:L.LEFT_HIP + 1, :] + pts[..., L.RIGHT_HIP:L.RIGHT_HIP + 1, :])
    return vrm1_to_mediapipe(pts)


def with_visibility(points: np.ndarray, visibility: float = 1.0) -> np.ndarray:
    """``(..., 33, 3)`` → ``(..., 33, 5)`` rows with constant visibility and presence."""
    out = np.empty(points.shape[:-1] + (5,))
    out[..., :3] = points
    out[..., 3:] = visibility
    return out


def random_motion(skel: Skeleton, seconds: float, fps: float, rng: np.random.Generator,
                  *, key_every: float = 1.0, yaw: float = 60.0) -> tuple[np.ndarray, np.ndarray]:
    """Smooth motion: random key poses every ``key_every`` s, eased slerps between them.

    Returns times ``(N,)`` and local rotations ``(N, B, 4)``.
    """
    n = int(round(seconds * fps))
    t = np.arange(n) / fps
    keys = random_poses(skel, int(np.ceil(seconds / key_every)) + 2, rng, yaw=yaw)
    k = np.floor(t / key_every).astype(int)
    u = t / key_every - k
    u = u * u * (3 - 2 * u)
    return t, quat.normalize(quat.slerp(keys[k], keys[k + 1], u[:, None]))

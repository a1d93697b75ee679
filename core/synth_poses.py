"""Smooth random motion of a whole skeleton, as poses: the recorders' and benchmarks' test input.

Local rotations of normalized bones (VRM1 normalized space) and hips positions in metres, at given
times in seconds. Unlike :mod:`posebridge.core.synth` (anatomically plausible key poses, for the
solver's ground truth), any bone may turn up to ``max_deg`` from rest: the file formats must carry
whatever rotations they are given.
"""
from __future__ import annotations

import numpy as np

from posebridge.core import quat
from posebridge.core.pose import Pose
from posebridge.core.skeleton import Skeleton


def synthetic_motion(skeleton: Skeleton, times: np.ndarray, seed: int = 0, max_deg: float = 60.0,
                     key_dt: float = 0.5) -> tuple[np.ndarray, np.ndarray]:
    """Smooth random motion: local rotations ``(N, B, 4)`` and hips positions ``(N, 3)``.

    Every ``key_dt`` seconds each bone gets a random rotation of at most ``max_deg`` from rest; in
    between, slerp with a smoothstep ease. The hips sway by up to 15 cm around the rest position.
    VRM1 normalized space, metres, seconds.
    """
    rng = np.random.default_rng(seed)
    times = np.asarray(times, dtype=np.float64)
    n_keys = int(np.ceil((times[-1] - times[0]) / key_dt)) + 2
    B = len(skeleton.names)
    axes = rng.normal(size=(n_keys, B, 3))
    axes /= np.linalg.norm(axes, axis=-1, keepdims=True)
    keys = quat.from_axis_angle(axes, np.radians(rng.uniform(0.0, max_deg, size=(n_keys, B))))
    s = (times - times[0]) / key_dt
    k = np.minimum(s.astype(np.int64), n_keys - 2)
    u = s - k
    u = u * u * (3 - 2 * u)
    rot = quat.slerp(keys[k], keys[k + 1], np.broadcast_to(u[:, None], (len(times), B)))
    ph = rng.uniform(0, 2 * np.pi, 3)
    sway = np.stack((0.15 * np.sin(0.7 * times + ph[0]), 0.04 * np.sin(1.3 * times + ph[1]) - 0.02,
                     0.15 * np.sin(0.5 * times + ph[2])), axis=-1)
    return quat.make_continuous(rot), skeleton.rest[skeleton.index["hips"]] + sway


def synthetic_poses(skeleton: Skeleton, times: np.ndarray, seed: int = 0, max_deg: float = 60.0) -> list[Pose]:
    """:func:`synthetic_motion` as one tracked :class:`Pose` per time (every bone of ``skeleton``)."""
    rot, hips = synthetic_motion(skeleton, times, seed, max_deg)
    return [Pose(float(t), True, skeleton.names, rot[i], hips[i]) for i, t in enumerate(times)]

"""Every conversion between posebridge's frames of reference (CONTRACT.md), in one place.

- MediaPipe world: x = image right, y = down, z = away from camera, metres, origin mid-hip.
- VRM1 normalized (canonical): right-handed, +Y up, faces +Z, +X = avatar's left, metres.
- VRM 0.x normalized: the same but the model faces −Z (a 180° turn about Y).
- Unity / VMC: left-handed, +Y up, faces +Z, +X = avatar's right.
"""
from __future__ import annotations

import numpy as np

from posebridge.core.landmarks import MIRROR

_MP_TO_VRM1 = np.array([1.0, -1.0, -1.0])


def mediapipe_to_vrm1(points: np.ndarray, mirror: bool = False) -> np.ndarray:
    """MediaPipe world points ``(..., 33, ≥3)`` → VRM1 normalized ``(..., 33, 3)``.

    Un-mirrored: ``(x, y, z) → (x, −y, −z)``; a person facing the camera drives the avatar's bones
    of the same side. ``mirror``: the avatar becomes the person's mirror image (the person's left
    landmarks drive the avatar's right side), i.e. reflect x and swap left/right rows.
    """
    p = np.asarray(points, dtype=np.float64)[..., :3] * _MP_TO_VRM1
    if mirror:
        p = p[..., MIRROR, :] * np.array([-1.0, 1.0, 1.0])
    return p


def vrm1_to_mediapipe(points: np.ndarray) -> np.ndarray:
    """Inverse of the un-mirrored :func:`mediapipe_to_vrm1`."""
    return np.asarray(points, dtype=np.float64)[..., :3] * _MP_TO_VRM1


def vrm1_to_unity_position(p: np.ndarray) -> np.ndarray:
    return np.asarray(p, dtype=np.float64) * np.array([-1.0, 1.0, 1.0])


def vrm1_to_unity_rotation(q: np.ndarray) -> np.ndarray:
    """``[x, y, z, w] → [x, −y, −z, w]`` (right-handed VRM1 → left-handed Unity)."""
    return np.asarray(q, dtype=np.float64) * np.array([1.0, -1.0, -1.0, 1.0])


def vrm1_to_vrm0_position(p: np.ndarray) -> np.ndarray:
    return np.asarray(p, dtype=np.float64) * np.array([-1.0, 1.0, -1.0])


def vrm1_to_vrm0_rotation(q: np.ndarray) -> np.ndarray:
    """Same visual pose on a −Z-facing VRM 0.x model: ``(−x, y, −z, w)``."""
    return np.asarray(q, dtype=np.float64) * np.array([-1.0, 1.0, -1.0, 1.0])


# The VRM0 ↔ VRM1 flip is its own inverse.
vrm0_to_vrm1_position = vrm1_to_vrm0_position
vrm0_to_vrm1_rotation = vrm1_to_vrm0_rotation

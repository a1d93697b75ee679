"""Synthetic faces of known expression: MediaPipe's canonical face with eyelids, jaw and irises set,
posed and projected through FaceLandmarker's virtual camera into 478 image landmarks.

Ground truth for tests/test_face_expressions.py. The canonical face (468 vertices, cm, y up, z out of
the face, +x the subject's left) comes from the installed face geometry metadata (MediaPipe, Apache
2.0; ``posebridge models install``). Definitions (the truths the solver must give back):

- blink ``b`` in [0, 1]: each upper-lid point moved a fraction ``b`` of the way down to the lower
  lid at the same x (``b = 1``: the lid lies on the lower lid).
- jaw ``j`` in [0, 1]: the lower lip, chin and jaw rotated ``j · JAW_MAX_DEG`` downward about the
  jaw joints' axis (x through ``JAW_PIVOT``), the mouth corners half as much, the cheeks fading out.
- gaze ``(yaw, pitch)`` degrees (yaw + = towards the subject's left, i.e. +x; pitch + = up): each
  iris (centre at the eye opening's centre, 4 rim points at IRIS_RADIUS_CM) turned about its
  eyeball's centre, EYEBALL_RADIUS_CM behind it.

Iris order as FaceLandmarker's: 468 right-iris centre, 469–472 its rim; 473 left centre, 474–477.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from posebridge.core import face_expressions as fx
from posebridge.core.face_landmarks import COUNT

JAW_MAX_DEG = fx.JAW_MAX_DEG            # the solver's full "aa" opening (the definition it shares)
JAW_PIVOT = np.array([0.0, 0.5, -3.0])  # cm: about the temporomandibular joints' height and depth
EYEBALL_RADIUS_CM = fx.EYEBALL_RADIUS_CM
IRIS_RADIUS_CM = 0.585                  # half of an 11.7 mm iris

# The eyes' lid contours (MediaPipe's face mesh: FACEMESH_LEFT_EYE / RIGHT_EYE), corner to corner.
RIGHT_UPPER = (246, 161, 160, 159, 158, 157, 173)
RIGHT_LOWER = (33, 7, 163, 144, 145, 153, 154, 155, 133)
LEFT_UPPER = (466, 388, 387, 386, 385, 384, 398)
LEFT_LOWER = (263, 249, 390, 373, 374, 380, 381, 382, 362)
# Lips (FACEMESH_LIPS): what the jaw carries.
LOWER_LIP = (146, 91, 181, 84, 17, 314, 405, 321, 375, 95, 88, 178, 87, 14, 317, 402, 318, 324)
UPPER_LIP = (185, 40, 39, 37, 0, 267, 269, 270, 409, 191, 80, 81, 82, 13, 312, 311, 310, 415)
CORNERS = (61, 291, 78, 308)


@dataclass
class Expression:
    blink_left: float = 0.0     # the subject's own left eye
    blink_right: float = 0.0
    jaw: float = 0.0
    yaw: float = 0.0
    pitch: float = 0.0


def _rx(deg: float) -> np.ndarray:
    a = math.radians(deg)
    return np.array([[1, 0, 0], [0, math.cos(a), -math.sin(a)], [0, math.sin(a), math.cos(a)]])


def head_rotation(yaw: float, pitch: float, roll: float) -> np.ndarray:
    y, r = map(math.radians, (yaw, roll))
    ry = np.array([[math.cos(y), 0, math.sin(y)], [0, 1, 0], [-math.sin(y), 0, math.cos(y)]])
    rz = np.array([[math.cos(r), -math.sin(r), 0], [math.sin(r), math.cos(r), 0], [0, 0, 1]])
    return ry @ _rx(pitch) @ rz


def _close_lid(v: np.ndarray, upper, lower, b: float) -> None:
    lo = v[:, list(lower)]
    order = np.argsort(lo[0])
    for i in upper:
        y = np.interp(v[0, i], lo[0, order], lo[1, order])
        z = np.interp(v[0, i], lo[0, order], lo[2, order])
        v[1, i] += b * (y - v[1, i])
        v[2, i] += b * (z - v[2, i])


def _open_jaw(v: np.ndarray, j: float) -> None:
    if j == 0:
        return
    corner_y = v[1, [61, 291]].mean()
    weight = np.zeros(v.shape[1])
    below = v[1] < corner_y - 0.3
    weight[below] = 1.0
    # Cheek points beside the mouth, level with it: fade in over 1 cm below the corners.
    band = (v[1] >= corner_y - 0.3) & (v[1] < corner_y + 0.2)
    weight[band] = np.clip((corner_y + 0.2 - v[1, band]) / 0.5, 0, 1) * 0.5
    weight[list(LOWER_LIP)] = 1.0
    weight[list(UPPER_LIP)] = 0.0
    weight[list(CORNERS)] = 0.5
    for i in np.nonzero(weight)[0]:
        r = _rx(weight[i] * j * JAW_MAX_DEG)   # + about x: the chin goes down and back (z out of face)
        v[:, i] = JAW_PIVOT + r @ (v[:, i] - JAW_PIVOT)


def _iris(v: np.ndarray, upper, lower, yaw: float, pitch: float) -> np.ndarray:
    """(5, 3) iris points (centre, then +x, +y, −x, −y rim) of one eye in the head frame."""
    ring = v[:, list(upper) + list(lower)]
    rest = ring.mean(axis=1)
    centre = rest - np.array([0.0, 0.0, EYEBALL_RADIUS_CM])
    y, p = math.radians(yaw), math.radians(pitch)
    d = np.array([math.sin(y) * math.cos(p), math.sin(p), math.cos(y) * math.cos(p)])
    ex = np.array([math.cos(y), 0.0, -math.sin(y)])
    ey = np.cross(d, ex)
    c = centre + EYEBALL_RADIUS_CM * d
    return np.stack([c, c + IRIS_RADIUS_CM * ex, c + IRIS_RADIUS_CM * ey,
                     c - IRIS_RADIUS_CM * ex, c - IRIS_RADIUS_CM * ey])


def face_points(canonical: np.ndarray, e: Expression) -> np.ndarray:
    """(3, 478) head-frame points (cm) of the canonical face with expression ``e``."""
    v = np.array(canonical, dtype=np.float64, copy=True)
    # Irises from the open eyes (the eyeball does not move when a lid closes).
    right = _iris(v, RIGHT_UPPER, RIGHT_LOWER, e.yaw, e.pitch)
    left = _iris(v, LEFT_UPPER, LEFT_LOWER, e.yaw, e.pitch)
    _close_lid(v, RIGHT_UPPER, RIGHT_LOWER, e.blink_right)
    _close_lid(v, LEFT_UPPER, LEFT_LOWER, e.blink_left)
    _open_jaw(v, e.jaw)
    return np.concatenate([v, right.T, left.T], axis=1)


def project(points: np.ndarray, rot: np.ndarray, t, width: int = 640, height: int = 480,
            fov_deg: float = 63.0) -> tuple[np.ndarray, np.ndarray]:
    """Pose head-frame points (cm) by ``rot``, ``t`` and project them as FaceLandmarker's camera does:
    ((478, 3) image landmarks — x, y of the frame, z relative depth in x units — and the 4×4 matrix)."""
    p = rot @ points + np.asarray(t, float)[:, None]
    depth = -p[2]
    h_near = 2 * math.tan(math.radians(fov_deg) / 2)
    w_near = width * h_near / height
    x = (p[0] / depth + w_near / 2) / w_near
    y = 1 - (p[1] / depth + h_near / 2) / h_near
    z = (depth - depth.mean()) / depth.mean() / w_near
    m = np.eye(4)
    m[:3, :3], m[:3, 3] = rot, t
    img = np.stack([x, y, z], 1)
    assert img.shape == (COUNT, 3)
    return img, m


def face_kit():
    """``(canonical, blendshape_model)``: FaceLandmarker's canonical face (468 × 3, cm) and its
    installed blend shape model (posebridge.inference.face.BlendshapeModel). A missing model is a
    clear failure, not a skip: CI installs the models."""
    import pytest

    from posebridge.inference import models
    try:
        paths = models.ensure_models(keys=models.FACE_MODELS)
        from posebridge.inference.face import BlendshapeModel
        from posebridge.inference.face_geometry import FaceGeometry
        from posebridge.inference.runtime import make_session
        canonical = FaceGeometry.from_file(models.face_geometry_path()).canonical
    except models.ModelsUnavailable as exc:
        pytest.fail(f"{exc} (CI: ./dev.sh test runs `posebridge models install` first)")
    return canonical, BlendshapeModel(make_session(paths["face_blendshapes"]))

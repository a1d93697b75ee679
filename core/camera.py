"""The pinhole camera behind the landmarks, and the person's place in front of it.

Frames: the camera frame is MediaPipe's world axes (metres, x = image right, y = image down,
z = away from the camera along the optical axis) with its origin at the camera's centre; MediaPipe's
world landmarks use these axes with the origin moved to the mid-hip. Image points are MediaPipe's
normalised image coordinates (x, y in [0, 1] of the frame's width and height, principal point at the
centre, square pixels).

A camera is its horizontal field of view and its aspect ratio (width / height): the focal length in
units of the image width is ``fx = 0.5 / tan(hfov / 2)``, in units of its height ``fy = fx · aspect``.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

from posebridge.core import jit_cache

jit_cache.install()     # before any @njit(cache=True)

#: A typical webcam's horizontal field of view (degrees) and frame shape.
DEFAULT_FOV_DEG = 60.0
DEFAULT_ASPECT = 16.0 / 9.0


def focal(hfov_deg: float, aspect: float) -> tuple[float, float]:
    """``(fx, fy)``: the focal length in units of the image width and of its height."""
    if not (math.isfinite(hfov_deg) and 1.0 <= hfov_deg <= 170.0):
        raise ValueError(f"camera field of view must be between 1 and 170 degrees, not {hfov_deg!r}")
    if not (math.isfinite(aspect) and 0.1 <= aspect <= 10.0):
        raise ValueError(f"image aspect ratio (width / height) must be between 0.1 and 10, not {aspect!r}")
    fx = 0.5 / math.tan(math.radians(hfov_deg) / 2.0)
    return fx, fx * aspect


def project(points: np.ndarray, hfov_deg: float, aspect: float) -> np.ndarray:
    """Camera-frame points ``(..., 3)`` → normalised image points ``(..., 2)``."""
    fx, fy = focal(hfov_deg, aspect)
    p = np.asarray(points, dtype=np.float64)
    return np.stack((0.5 + fx * p[..., 0] / p[..., 2], 0.5 + fy * p[..., 1] / p[..., 2]), axis=-1)


#: Landmarks the root is fitted to: all of them (the face's points, high above the feet, tell the
#: body's size in the image as much as any; on mocap with MediaPipe-level noise the depth's scatter
#: is 0.40 % with all 33, 0.65 % with the 16 limb joints alone).
FIT_POINTS = np.arange(33, dtype=np.int64)


@njit(cache=True)
def fit_root(world, image, seen, points, fx, fy, out):
    """The mid-hip's position in the camera frame, ``out (3,)`` (metres), from one frame: MediaPipe
    world rows ``world (33, ≥3)`` (camera axes, origin at the mid-hip), normalised image rows
    ``image (33, ≥2)``, which landmarks count ``seen (33,)``, of them those in ``points``.

    The 3D points ``w + T`` must project onto the image points: ``(u − ½)(w_z + T_z) = fx (w_x + T_x)``
    and ``(v − ½)(w_z + T_z) = fy (w_y + T_y)``, linear in ``T`` (the reprojection error times the
    depth, which is nearly the same for every point of a body: a near-optimal fit in one 3 × 3
    solve). Returns False (``out`` untouched) with fewer than 4 points or a fit behind the camera."""
    a00 = a01 = a02 = a11 = a12 = a22 = 0.0
    b0 = b1 = b2 = 0.0
    n = 0
    for k in range(points.shape[0]):
        i = points[k]
        if not seen[i]:
            continue
        u = image[i, 0] - 0.5
        v = image[i, 1] - 0.5
        if not (abs(u) < 5.0 and abs(v) < 5.0):       # (NaN too)
            continue
        n += 1
        # Row 1: [fx, 0, −u] · T = u w_z − fx w_x;  row 2: [0, fy, −v] · T = v w_z − fy w_y.
        r1 = u * world[i, 2] - fx * world[i, 0]
        r2 = v * world[i, 2] - fy * world[i, 1]
        a00 += fx * fx
        a02 += -fx * u
        b0 += fx * r1
        a11 += fy * fy
        a12 += -fy * v
        b1 += fy * r2
        a22 += u * u + v * v
        b2 += -u * r1 - v * r2
    if n < 4:
        return False
    # Solve the symmetric 3 × 3 system (a01 = 0) by Cramer's rule.
    det = a00 * (a11 * a22 - a12 * a12) - a01 * (a01 * a22 - a12 * a02) + a02 * (a01 * a12 - a11 * a02)
    if not abs(det) > 1e-12:
        return False
    x = (b0 * (a11 * a22 - a12 * a12) - a01 * (b1 * a22 - a12 * b2) + a02 * (b1 * a12 - a11 * b2)) / det
    y = (a00 * (b1 * a22 - a12 * b2) - b0 * (a01 * a22 - a12 * a02) + a02 * (a01 * b2 - b1 * a02)) / det
    z = (a00 * (a11 * b2 - b1 * a12) - a01 * (a01 * b2 - b1 * a02) + b0 * (a01 * a12 - a11 * a02)) / det
    if not (z > 0.05 and z < 1000.0):
        return False
    out[0], out[1], out[2] = x, y, z
    return True

"""FaceLandmarker's facial transformation matrix: the canonical face fitted to the 468 mesh points.

MediaPipe's face geometry pipeline (mediapipe/tasks/cc/vision/face_geometry: geometry_pipeline.cc,
procrustes_solver.cc, face_geometry_from_landmarks_graph.cc), step for step:

- Environment (FaceLandmarker's default): origin at the top-left corner, a perspective camera of 63°
  vertical field of view, near plane 1 cm; the frustum at the near plane is
  ``h = 2·near·tan(fov/2)`` high and ``w = h·frame_width/frame_height`` wide.
- Screen → metric (ScreenToMetricSpaceConverter): x, y (y flipped: 1 − y) and z (x units) scaled to
  the near plane; z centred on its mean and moved to the near plane; the scale found by a first
  weighted Procrustes fit on the un-projected points, refined by a second; the points un-projected
  (x·z/near, y·z/near) with z negated (right-handed, the camera looking down −z).
- The pose: the weighted orthogonal Procrustes similarity (rotation·scale, translation) that takes
  the canonical face model onto those metric points, with the metadata's per-landmark weights.

The canonical model and weights come from the installed ``geometry_pipeline_metadata_landmarks.binarypb``
(models.face_geometry_path), a GeometryPipelineMetadata protobuf read here with a small wire-format
reader (the schema: mediapipe/tasks/cc/vision/face_geometry/proto/geometry_pipeline_metadata.proto and
mesh_3d.proto). Units: centimetres (the canonical face is a real-size head).
"""
from __future__ import annotations

import math
import struct
from dataclasses import dataclass
from pathlib import Path

import numpy as np

#: FaceGeometryFromLandmarksGraph's default environment.
VERTICAL_FOV_DEGREES = 63.0
NEAR = 1.0
#: Mesh3d.VertexType VERTEX_PT: x, y, z, u, v per vertex.
_VERTEX_PT_FLOATS = 5


class GeometryDataError(ValueError):
    """The geometry metadata file is not a GeometryPipelineMetadata this reader understands."""


def _varint(buf: bytes, i: int) -> tuple[int, int]:
    shift = value = 0
    while True:
        if i >= len(buf):
            raise GeometryDataError("truncated varint")
        b = buf[i]
        i += 1
        value |= (b & 0x7F) << shift
        if not b & 0x80:
            return value, i
        shift += 7


def _fields(buf: bytes):
    """(field number, wire type, value) of each field of a protobuf message: varints as int,
    32-bit as 4 raw bytes, length-delimited as bytes."""
    i = 0
    while i < len(buf):
        key, i = _varint(buf, i)
        num, wt = key >> 3, key & 7
        if wt == 0:
            v, i = _varint(buf, i)
        elif wt == 1:
            v, i = buf[i:i + 8], i + 8
        elif wt == 2:
            n, i = _varint(buf, i)
            v, i = buf[i:i + n], i + n
        elif wt == 5:
            v, i = buf[i:i + 4], i + 4
        else:
            raise GeometryDataError(f"unsupported wire type {wt}")
        yield num, wt, v


@dataclass(frozen=True)
class GeometryMetadata:
    """The canonical face (``(3, 468)`` cm, y up, z out of the face) and the Procrustes weights (``(468,)``)."""

    canonical: np.ndarray
    weights: np.ndarray


def parse_metadata(data: bytes) -> GeometryMetadata:
    floats: list[float] = []
    basis: list[tuple[int, float]] = []
    vertex_type = 0
    for num, wt, v in _fields(data):
        if num == 1 and wt == 2:          # canonical_mesh: Mesh3d
            for mnum, mwt, mv in _fields(v):
                if mnum == 1 and mwt == 0:
                    vertex_type = mv
                elif mnum == 3 and mwt == 2:   # vertex_buffer, packed floats
                    floats.extend(struct.unpack(f"<{len(mv) // 4}f", mv))
                elif mnum == 3 and mwt == 5:
                    floats.append(struct.unpack("<f", mv)[0])
        elif num == 2 and wt == 2:        # procrustes_landmark_basis: WeightedLandmarkRef
            lid, w = 0, 0.0
            for rnum, rwt, rv in _fields(v):
                if rnum == 1 and rwt == 0:
                    lid = rv
                elif rnum == 2 and rwt == 5:
                    w = struct.unpack("<f", rv)[0]
            basis.append((lid, w))
    if vertex_type != 0 or not floats or len(floats) % _VERTEX_PT_FLOATS:
        raise GeometryDataError("canonical mesh is not a VERTEX_PT vertex buffer")
    verts = np.asarray(floats, dtype=np.float32).reshape(-1, _VERTEX_PT_FLOATS)[:, :3]
    n = len(verts)
    weights = np.zeros(n, dtype=np.float32)
    for lid, w in basis:
        if not 0 <= lid < n:
            raise GeometryDataError(f"Procrustes basis landmark {lid} outside the {n}-vertex mesh")
        weights[lid] = w
    if not basis or weights.sum() <= 0:
        raise GeometryDataError("no Procrustes landmark weights")
    return GeometryMetadata(np.ascontiguousarray(verts.T), weights)


def load_metadata(path: str | Path) -> GeometryMetadata:
    return parse_metadata(Path(path).read_bytes())


def weighted_procrustes(source: np.ndarray, target: np.ndarray, weights: np.ndarray) -> np.ndarray:
    """procrustes_solver.cc's SolveWeightedOrthogonalProblem: the 4×4 similarity ``T`` (uniform scale ·
    rotation, translation) minimising Σ wᵢ |T·sourceᵢ − targetᵢ|². ``source``, ``target``: ``(3, N)``."""
    sqrt_w = np.sqrt(weights)
    ws = source * sqrt_w
    wt = target * sqrt_w
    total = float(weights.sum())
    centre = (ws * sqrt_w).sum(axis=1, keepdims=True) / total
    cws = ws - centre * sqrt_w
    design = wt @ cws.T
    u, _, vt = np.linalg.svd(design)
    if np.linalg.det(u) * np.linalg.det(vt) < 0:
        u[:, 2] *= -1
    rot = u @ vt
    scale = float(((rot @ cws) * wt).sum() / (cws * ws).sum())
    rs = scale * rot
    translation = ((wt - rs @ ws) * sqrt_w).sum(axis=1) / total
    out = np.eye(4)
    out[:3, :3] = rs
    out[:3, 3] = translation
    return out


class FaceGeometry:
    """The transformation matrix of a face from its image landmarks (:meth:`matrix`)."""

    def __init__(self, metadata: GeometryMetadata):
        self.meta = metadata
        self.canonical = metadata.canonical.astype(np.float64)
        self.weights = metadata.weights.astype(np.float64)
        # The fit reads only the Procrustes basis (33 of the 468 points carry a weight; the others
        # add exact zeros to every sum), so it runs on those alone: ~3x faster, the same matrix to
        # rounding.
        self._basis = np.flatnonzero(self.weights > 0)
        self._basis_canonical = np.ascontiguousarray(self.canonical[:, self._basis])
        self._basis_weights = np.ascontiguousarray(self.weights[self._basis])

    def _fit(self, pts: np.ndarray) -> np.ndarray:
        return weighted_procrustes(self._basis_canonical, pts, self._basis_weights)

    @classmethod
    def from_file(cls, path: str | Path) -> "FaceGeometry":
        return cls(load_metadata(path))

    def _scale(self, pts: np.ndarray) -> float:
        return float(np.linalg.norm(self._fit(pts)[:3, 0]))

    def matrix(self, image_points: np.ndarray, frame_w: int, frame_h: int) -> np.ndarray:
        """The 4×4 facial transformation matrix (see core.face_landmarks.FaceLandmarks.matrix).

        ``image_points``: ``(≥468, 3)`` frame-normalised landmarks (x, y in [0, 1], z in x units);
        only the 468 mesh points are used (FaceGeometryFromLandmarksGraph drops the iris).
        """
        n = self.canonical.shape[1]
        p = np.asarray(image_points, dtype=np.float64)[:n, :3].T.copy()
        h_near = 2.0 * NEAR * math.tan(0.5 * math.radians(VERTICAL_FOV_DEGREES))
        w_near = frame_w * h_near / frame_h
        left, bottom = -0.5 * w_near, -0.5 * h_near
        # ProjectXY (origin top-left: y flipped), z on x's scale.
        p[1] = 1.0 - p[1]
        p *= np.array([[w_near], [h_near], [w_near]])
        p[0] += left
        p[1] += bottom
        depth_offset = float(p[2].mean())

        p = np.ascontiguousarray(p[:, self._basis])     # (the depth offset above is the whole mesh's)

        def metric(scale: float) -> np.ndarray:
            q = p.copy()
            q[2] = (q[2] - depth_offset + NEAR) / scale   # MoveAndRescaleZ
            q[0] = q[0] * q[2] / NEAR                     # UnprojectXY
            q[1] = q[1] * q[2] / NEAR
            q[2] = -q[2]                                  # ChangeHandedness
            return q

        first = p.copy()
        first[2] = -first[2]
        s1 = self._scale(first)
        s2 = self._scale(metric(s1))
        return self._fit(metric(s1 * s2))


def rotation_angle_deg(a: np.ndarray, b: np.ndarray) -> float:
    """The angle (degrees) of the rotation between two transformation matrices' rotation parts
    (each 3×3 block normalised by its scale)."""
    ra = a[:3, :3] / np.cbrt(np.linalg.det(a[:3, :3]))
    rb = b[:3, :3] / np.cbrt(np.linalg.det(b[:3, :3]))
    c = (np.trace(ra.T @ rb) - 1.0) / 2.0
    return math.degrees(math.acos(max(-1.0, min(1.0, c))))

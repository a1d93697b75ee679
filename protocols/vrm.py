"""Read a VRM avatar (0.x or 1.0) into one runtime humanoid: :class:`Avatar`.

The file's version picks its loader once (protocols/vrm0.py for ``extensions.VRM``, protocols/vrm1.py
for ``extensions.VRMC_vrm``; a file with both is read as 1.0); the loader names the bones and
expressions in VRM 1.0's vocabulary and converts the file's space to VRM1 normalized space (+Y up,
faces +Z, metres). glTF node transforms are read here, in the file's own space, for every version.
"""
from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from posebridge.core import quat
from posebridge.core.bones import BY_NAME
from posebridge.core.face_expressions import ExpressionTarget
from posebridge.core.skeleton import Skeleton, build_skeleton
from posebridge.protocols.errors import FormatError
from posebridge.protocols.glb import Glb, check_layout, read_glb
from posebridge.protocols.vrm0 import VRM0
from posebridge.protocols.vrm1 import VRM1
from posebridge.protocols.vrm_version import VrmVersion

#: The loaders, in the order a file's extensions are tried.
VERSIONS: tuple[VrmVersion, ...] = (VRM1, VRM0)


@dataclass
class Avatar:
    """A loaded VRM model: raw file-space data for writers beside the normalized humanoid.

    format: the version's loader (its space conversions: :class:`protocols.vrm_version.VrmVersion`).
    bone_nodes: VRM 1.0 bone name → glTF node index.
    node_world: ``(nodes, 4, 4)`` rest world matrices in the file's space.
    local_rotation: ``(nodes, 4)`` rest local rotations ``[x, y, z, w]`` in the file's space.
    parent: ``(nodes,)`` parent node index, −1 for scene roots.
    skeleton: the rest skeleton in VRM1 normalized space.
    expressions: the avatar's expressions and lookAt (VRM 1.0 names, normalized space).
    """

    path: str
    glb: Glb
    format: VrmVersion
    bone_nodes: dict[str, int]
    node_world: np.ndarray
    local_rotation: np.ndarray
    parent: np.ndarray
    skeleton: Skeleton
    expressions: ExpressionTarget | None = None

    @property
    def version(self) -> int:
        """0 (VRM 0.x, faces −Z) or 1 (VRM 1.0, faces +Z)."""
        return self.format.version

    @property
    def skeleton_nodes(self) -> np.ndarray:
        """``(B,)`` the glTF node of each of ``skeleton.names``."""
        return np.array([self.bone_nodes[b] for b in self.skeleton.names], dtype=np.int64)

    def raw_rotations(self, normalized: np.ndarray, bones: tuple[str, ...] | None = None) -> np.ndarray:
        """``(..., B, 4)`` normalized local rotations of ``bones`` (default ``skeleton.names``; any
        of ``bone_nodes``, e.g. the eyes) → the bone nodes' local rotations in the file's space, as
        three-vrm maps normalized to raw bones:
        ``raw = P⁻¹ · n · P · R`` (n turned into the file's space first; P = the bone node's parent's
        rest WORLD rotation, R = the node's rest LOCAL rotation). The rest pose maps to the rest pose."""
        n = self.format.from_normalized_rotation(normalized)
        nodes = self.skeleton_nodes if bones is None else np.array([self.bone_nodes[b] for b in bones], dtype=np.int64)
        parent = self.parent[nodes]
        # Columns normalised first so that a scaled ancestor does not leak into the rotation.
        m = self.node_world[np.maximum(parent, 0), :3, :3]
        p = quat.from_matrix(m / np.linalg.norm(m, axis=-2, keepdims=True))
        p[parent < 0] = quat.IDENTITY
        return quat.mul(quat.mul(quat.conj(p), n), quat.mul(p, self.local_rotation[nodes]))

    @property
    def look_at_eyes(self) -> dict[str, np.ndarray]:
        """The eye bones its gaze turns — ``leftEye``/``rightEye``, those it has, when its lookAt is
        ``bone`` type; none for an ``expression`` lookAt — each with its rest offset from the head
        bone (VRM1 normalized, metres: normalized bones have no rest rotation)."""
        if self.expressions is not None and self.expressions.look_at.type != "bone":
            return {}
        head = self.format.to_normalized_position(self.node_world[self.bone_nodes["head"], :3, 3])
        return {e: self.format.to_normalized_position(self.node_world[self.bone_nodes[e], :3, 3]) - head
                for e in ("leftEye", "rightEye") if e in self.bone_nodes}

    def raw_hips_translation(self, hips: np.ndarray) -> np.ndarray:
        """``(..., 3)`` hips positions (normalized world, metres) → the hips node's translation in
        its parent node's space (its scale included), in the file's space."""
        h = self.format.from_normalized_position(hips)
        ph = int(self.parent[self.bone_nodes["hips"]])
        if ph >= 0:
            inv = np.linalg.inv(self.node_world[ph])
            h = h @ inv[:3, :3].T + inv[:3, 3]
        return h


def version_of(gltf: dict) -> VrmVersion | None:
    """The loader for this glTF JSON (None when it has no VRM extension)."""
    ext = gltf.get("extensions") or {}
    for v in VERSIONS:
        if v.extension in ext:
            if not isinstance(ext[v.extension], dict):
                raise FormatError(f"extensions.{v.extension} is not an object")
            return v
    return None


def _node_local(node: dict) -> tuple[np.ndarray, np.ndarray]:
    """(4×4 local matrix, rotation quaternion) of a glTF node."""
    if "matrix" in node:
        m = np.asarray(node["matrix"], dtype=np.float64).reshape(4, 4).T
        r = m[:3, :3] / np.linalg.norm(m[:3, :3], axis=0)
        return m, quat.from_matrix(r)
    t = np.asarray(node.get("translation", [0, 0, 0]), dtype=np.float64)
    q = quat.normalize(np.asarray(node.get("rotation", [0, 0, 0, 1]), dtype=np.float64))
    s = np.asarray(node.get("scale", [1, 1, 1]), dtype=np.float64)
    m = np.eye(4)
    m[:3, :3] = quat.to_matrix(q) * s
    m[:3, 3] = t
    return m, q


def node_transforms(gltf: dict) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """World matrices, local rotations and parents of every node (rest pose, file space)."""
    nodes = gltf.get("nodes", [])
    n = len(nodes)
    parent = np.full(n, -1, dtype=np.int64)
    for i, nd in enumerate(nodes):
        for c in nd.get("children", []):
            if not (0 <= c < n) or parent[c] != -1:
                raise FormatError(f"node {i} has an invalid or shared child {c}")
            parent[c] = i
    local = np.zeros((n, 4, 4))
    lrot = np.zeros((n, 4))
    for i, nd in enumerate(nodes):
        local[i], lrot[i] = _node_local(nd)
    world = np.full((n, 4, 4), np.nan)
    done = np.zeros(n, dtype=bool)
    # Walked without recursion (a chain thousands of nodes deep is legal glTF): each node's chain
    # up to the first solved ancestor (or a root), then down it. Every node has at most one parent
    # (checked above), so a chain longer than n nodes is a cycle.
    for i in range(n):
        chain = []
        j = i
        while j >= 0 and not done[j]:
            chain.append(j)
            if len(chain) > n:
                raise FormatError("node hierarchy has a cycle")
            j = int(parent[j])
        for k in reversed(chain):
            p = int(parent[k])
            world[k] = local[k] if p < 0 else world[p] @ local[k]
            done[k] = True
    return world, lrot, parent


def humanoid_bones(gltf: dict, name: str = "avatar") -> tuple[VrmVersion, dict[str, int]]:
    """(the file's loader, VRM 1.0 bone name → node) of the bones this solver knows whose node exists."""
    v = version_of(gltf)
    if v is None:
        raise FormatError(f"{name}: not a VRM model (no VRMC_vrm or VRM extension)")
    n_nodes = len(gltf.get("nodes", []))
    bones = v.humanoid(gltf["extensions"][v.extension])
    return v, {k: n for k, n in bones.items() if k in BY_NAME and isinstance(n, int) and 0 <= n < n_nodes}


def load_avatar(path: str | os.PathLike) -> Avatar:
    """Load a .vrm file. Raises FormatError (one line, naming the file) for anything unusable."""
    glb = read_glb(path)
    try:
        check_layout(glb, str(path))
        v, bones = humanoid_bones(glb.json, str(path))
        with np.errstate(all="ignore"):   # a zero scale gives NaN: the skeleton check below refuses it
            world, lrot, parent = node_transforms(glb.json)
        # A finger's tip: the first child node of its distal bone that is no mesh, where the file has one.
        nodes = glb.json.get("nodes", [])
        tips = {}
        for b, n in bones.items():
            ends = [c for c in nodes[n].get("children", []) if "mesh" not in nodes[c]] if b.endswith("Distal") else []
            if ends:
                tips[b] = v.to_normalized_position(world[ends[0], :3, 3])
        pos = {b: v.to_normalized_position(world[n, :3, 3]) for b, n in bones.items()}
        skel = _checked_skeleton(pos, tips, Path(path).name)
        expressions = v.expressions(glb.json["extensions"][v.extension])
    except FormatError as exc:
        msg = str(exc)
        raise FormatError(msg if msg.startswith(str(path)) else f"{path}: {msg}") from None
    except (ValueError, TypeError, KeyError, AttributeError, IndexError) as exc:
        raise FormatError(f"{path}: malformed VRM ({type(exc).__name__}: {exc})") from None
    return Avatar(str(path), glb, v, bones, world, lrot, parent, skel, expressions)


#: Bone pairs that must lie apart: a skeleton with one of them of zero length cannot be solved.
_SEGMENTS = [("hips", "head")] + [(f"{s}{a}", f"{s}{b}") for s in ("left", "right")
                                  for a, b in (("UpperArm", "LowerArm"), ("LowerArm", "Hand"),
                                               ("UpperLeg", "LowerLeg"), ("LowerLeg", "Foot"))]


def _checked_skeleton(pos: dict[str, np.ndarray], tips: dict[str, np.ndarray], label: str) -> Skeleton:
    """The rest skeleton from normalized bone positions; FormatError when it cannot be solved."""
    try:
        skel = build_skeleton(pos, label=label, tips=tips)
    except ValueError as exc:
        raise FormatError(str(exc)) from None
    ix, r = skel.index, skel.rest
    if not np.all(np.isfinite(r)) or any(np.linalg.norm(r[ix[b]] - r[ix[a]]) < 1e-3 for a, b in _SEGMENTS):
        raise FormatError("unusable skeleton: limb or spine bones of zero length")
    return skel

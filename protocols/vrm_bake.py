"""Write a copy of a VRM avatar with the recorded motion baked in as a glTF animation.

The avatar's file is kept as it is (meshes, materials, spring bones, meta, unknown extensions,
existing animations); one animation is appended, driving the avatar's own humanoid bone nodes,
and its data is appended to the existing BIN buffer.

Frames of reference: poses are VRM1 normalized (+Y up, faces +Z, metres). The animation is in the
file's own node space: for each bone ``raw = P⁻¹ · n · P · R`` (P = the bone node's parent's rest
WORLD rotation, R = the bone's rest LOCAL rotation, n = the normalized local rotation), which is
how three-vrm maps normalized to raw bones; a VRM 0.x model faces −Z, so rotations and the hips
position are first turned by its loader (``protocols.vrm.Avatar.raw_rotations``). The hips
position (normalized world, metres) becomes the hips node's translation in its parent's space.

The face: the poses' expression weights drive the avatar's own expression binds as morph target
``weights`` channels, one per mesh node that a bound expression reaches — VRM 1.0
``expressions.preset/custom[name].morphTargetBinds`` (node, index, weight 0–1), VRM 0.x
``blendShapeGroups[].binds`` (mesh, index, weight 0–100; every node showing that mesh), a 0.x preset
under its VRM 1.0 name (``a`` → ``aa`` …). A target's weight is its rest weight plus the sum of
``expression weight × bind weight`` over the expressions that bind it, clipped to [0, 1]; a binary
expression (``isBinary``) counts as 1 above 0.5 and 0 below, as UniVRM and three-vrm apply it.
Material binds and the expressions' override rules are not baked.

The gaze: for an avatar whose lookAt is ``bone`` type, the poses' ``look_at`` turns its eye bone
nodes (those it has) through its own range maps (``core.face_expressions.eye_rotations``, as the
live solve does; a frame without a gaze looks ahead), mapped to raw as the other bones. An
``expression`` lookAt's lookUp/Down/Left/Right weights are among the poses' expressions already.
"""
from __future__ import annotations

import copy
import os

import numpy as np

from posebridge.core.face_expressions import LookAtSpec, eye_rotations
from posebridge.core.pose import Pose
from posebridge.protocols import FormatError
from posebridge.protocols.files import write_atomic
from posebridge.protocols.glb import BufferBuilder, check_layout
from posebridge.protocols.tracks import Tracks, add_animation, pose_tracks
from posebridge.protocols.vrm import Avatar
from posebridge.protocols.vrm_expressions import expression_binds

ANIMATION_NAME = "posebridge"


def _trs(node: dict, local_rotation: np.ndarray) -> None:
    """glTF forbids animating a node given by ``matrix``: rewrite it as translation/rotation/scale."""
    if "matrix" not in node:
        return
    m = np.asarray(node.pop("matrix"), dtype=np.float64).reshape(4, 4).T
    node["translation"] = [float(v) for v in m[:3, 3]]
    node["rotation"] = [float(v) for v in local_rotation]
    node["scale"] = [float(v) for v in np.linalg.norm(m[:3, :3], axis=0)]


def _morph_channels(gltf: dict, tracks: Tracks) -> list[tuple[int, str, np.ndarray, np.ndarray]]:
    """``weights`` channels (node, "weights", times, (N·T,) values) for the mesh nodes the poses'
    expressions reach through the avatar's binds (see the module docstring)."""
    if not tracks.expressions:
        return []
    binds = expression_binds(gltf)
    per_node: dict[int, np.ndarray] = {}
    for name, w in tracks.expressions.items():
        if name not in binds:
            continue
        binary, bs = binds[name]
        if binary:
            w = (w > 0.5).astype(np.float64)
        for node, index, weight in bs:
            acc = per_node.get(node)
            if acc is None:
                mesh = gltf["meshes"][gltf["nodes"][node]["mesh"]]
                count = len(mesh["primitives"][0]["targets"])
                rest = gltf["nodes"][node].get("weights") or mesh.get("weights") or [0.0] * count
                acc = per_node[node] = np.tile(np.asarray(rest, dtype=np.float64)[:count], (len(w), 1))
            acc[:, index] += weight * w
    return [(node, "weights", tracks.times, np.clip(acc, 0.0, 1.0).reshape(-1))
            for node, acc in sorted(per_node.items())]


def _eye_rotations(avatar: Avatar, tracks: Tracks) -> tuple[tuple[str, ...], np.ndarray]:
    """The eye bones the gaze turns (see the module docstring) and their ``(N, E, 4)`` normalized
    local rotations from ``tracks.look_at``; none without a gaze or eye bones."""
    eyes = tuple(e for e in avatar.look_at_eyes if e not in avatar.skeleton.index)
    if tracks.look_at is None or not eyes:
        return (), np.zeros((len(tracks.times), 0, 4))
    spec = avatar.expressions.look_at if avatar.expressions is not None else LookAtSpec.default("bone")
    out = np.empty((len(tracks.times), len(eyes), 4))
    for i, (yaw, pitch) in enumerate(tracks.look_at.tolist()):
        q = eye_rotations(spec, yaw, pitch)
        out[i] = [q[e] for e in eyes]
    return eyes, out


def check_bakeable(avatar: Avatar) -> None:
    """FormatError (one line) unless motion can be baked into ``avatar``: its buffer 0 is the GLB's
    own BIN chunk and every view and accessor lies inside it (checked before a session is
    recorded, so a long recording is never lost at stop)."""
    buffers = avatar.glb.json.get("buffers", [])
    if buffers and isinstance(buffers[0], dict) and "uri" in buffers[0]:
        raise FormatError(f"{avatar.path}: buffer 0 is an external file; only self-contained .vrm (GLB) "
                          "files can be baked")
    check_layout(avatar.glb, avatar.path)


def bake(avatar: Avatar, poses: list[Pose], fps: float | None = None):
    """The baked avatar as a :class:`protocols.glb.Glb` (see the module docstring)."""
    skel = avatar.skeleton
    tracks = pose_tracks(poses, skel, fps)
    gltf = copy.deepcopy(avatar.glb.json)
    nodes_idx = avatar.skeleton_nodes
    raw = avatar.raw_rotations(tracks.rotations)
    eyes, eye_rot = _eye_rotations(avatar, tracks)
    if eyes:   # the eye bones as further rotation columns
        nodes_idx = np.concatenate([nodes_idx, [avatar.bone_nodes[e] for e in eyes]])
        raw = np.concatenate([raw, avatar.raw_rotations(eye_rot, eyes)], axis=1)
    hips = avatar.raw_hips_translation(tracks.hips)
    h = skel.index["hips"]
    for node in nodes_idx:
        _trs(gltf["nodes"][node], avatar.local_rotation[node])

    buffers = gltf.get("buffers", [])
    check_bakeable(avatar)
    buf = BufferBuilder(gltf, bytearray(avatar.glb.bin))
    add_animation(buf, tracks, {i: int(node) for i, node in enumerate(nodes_idx)}, raw,
                  int(nodes_idx[h]), hips, None, None, ANIMATION_NAME, _morph_channels(gltf, tracks))
    out = buf.finish()
    # finish() writes a fresh buffers list: keep buffer 0's other keys and any further buffers.
    if buffers:
        out.json["buffers"] = [{**buffers[0], "byteLength": len(out.bin)}, *buffers[1:]]
    return out


def write_baked_vrm(path: str | os.PathLike, avatar: Avatar, poses: list[Pose], fps: float | None = None) -> None:
    """Write ``avatar`` with ``poses`` baked in as an added glTF animation, atomically.

    poses: VRM1 normalized local rotations and hips positions solved for ``avatar.skeleton``.
    fps: resample at this rate (slerp), else keep the poses' own timestamps (seconds).
    """
    write_atomic(path, bake(avatar, poses, fps).to_bytes())

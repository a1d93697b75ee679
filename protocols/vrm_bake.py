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
under its VRM 1.0 name (``a`` → ``aa`` …). The weights baked are the ones a player shows
(``vrm_expressions.shown_weights``: isBinary, then VRM 1.0's overrideBlink/LookAt/Mouth ``block`` |
``blend``, as three-vrm applies them). A target's weight is its rest weight plus the sum of
``shown weight × bind weight`` over the expressions that bind it, clipped to [0, 1].

Material color binds (VRM 1.0 ``materialColorBinds`` of type ``color`` / ``emissionColor``; VRM 0.x
``materialValues`` ``_Color`` / ``_EmissionColor`` on the materials of that name) animate the
material's ``pbrMetallicRoughness.baseColorFactor`` (RGBA; alpha 1 when a target gives 3 numbers)
/ ``emissiveFactor`` through KHR_animation_pointer: rest + Σ shown weight × (target − rest), as
three-vrm's VRMExpressionMaterialColorBind, clipped to [0, 1]. Texture transform binds (VRM 1.0
``textureTransformBinds``, VRM 0.x ``_MainTex_ST``) move the scale and offset of the material's
base color and emissive textures' KHR_texture_transform the same way (added, as the identity, to a
texture that has none). MToon's shade, matcap, rim and outline colors and its own textures are not
baked: no core glTF property holds them.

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
from posebridge.protocols.vrm_expressions import ExpressionRules, expression_binds, expression_rules, shown_weights
from posebridge.protocols.vrm_version import numbers

ANIMATION_NAME = "posebridge"


def _trs(node: dict, local_rotation: np.ndarray) -> None:
    """glTF forbids animating a node given by ``matrix``: rewrite it as translation/rotation/scale."""
    if "matrix" not in node:
        return
    m = np.asarray(node.pop("matrix"), dtype=np.float64).reshape(4, 4).T
    node["translation"] = [float(v) for v in m[:3, 3]]
    node["rotation"] = [float(v) for v in local_rotation]
    node["scale"] = [float(v) for v in np.linalg.norm(m[:3, :3], axis=0)]


def _morph_channels(gltf: dict, tracks: Tracks, shown: dict[str, np.ndarray]
                    ) -> list[tuple[int, str, np.ndarray, np.ndarray]]:
    """``weights`` channels (node, "weights", times, (N·T,) values) for the mesh nodes the shown
    expression weights reach through the avatar's binds (see the module docstring)."""
    binds = expression_binds(gltf)
    per_node: dict[int, np.ndarray] = {}
    for name, w in shown.items():
        for node, index, weight in binds.get(name, (False, []))[1]:
            acc = per_node.get(node)
            if acc is None:
                mesh = gltf["meshes"][gltf["nodes"][node]["mesh"]]
                count = len(mesh["primitives"][0]["targets"])
                rest = gltf["nodes"][node].get("weights") or mesh.get("weights") or [0.0] * count
                acc = per_node[node] = np.tile(np.asarray(rest, dtype=np.float64)[:count], (len(w), 1))
            acc[:, index] += weight * w
    return [(node, "weights", tracks.times, np.clip(acc, 0.0, 1.0).reshape(-1))
            for node, acc in sorted(per_node.items())]


#: A color bind's type → (its glTF material property as a JSON pointer after ``/materials/{i}``,
#: that property's default). Only the core glTF properties a player animates are baked: MToon's
#: shade, matcap, rim and outline colors live in VRMC_materials_mtoon.
COLOR_POINTERS = {"color": ("/pbrMetallicRoughness/baseColorFactor", (1.0, 1.0, 1.0, 1.0)),
                  "emissionColor": ("/emissiveFactor", (0.0, 0.0, 0.0))}
#: The texture slots a texture transform bind moves (three-vrm's ``map`` and ``emissiveMap``), as
#: JSON pointers after ``/materials/{i}``.
TEXTURE_SLOTS = ("/pbrMetallicRoughness/baseColorTexture", "/emissiveTexture")
TEXTURE_TRANSFORM = "KHR_texture_transform"


def _at(obj: dict, pointer: str):
    """The value at a JSON pointer (no escapes: our pointers have none) below ``obj``, or None."""
    for key in pointer.strip("/").split("/"):
        obj = obj.get(key) if isinstance(obj, dict) else None
    return obj


def _material_channels(gltf: dict, tracks: Tracks, shown: dict[str, np.ndarray],
                       rules: dict[str, ExpressionRules]) -> list[tuple[None, str, np.ndarray, np.ndarray]]:
    """KHR_animation_pointer channels (None, pointer, times, (N, k) values) for the material colors
    and texture transforms the shown expression weights reach (see the module docstring). A
    texture slot that a transform bind moves gets a KHR_texture_transform (identity when it had
    none), so that the pointer names a property the file has."""
    per_pointer: dict[str, np.ndarray] = {}

    def add(pointer: str, rest, goal, w: np.ndarray) -> None:
        # three-vrm's material binds: rest + Σ weight · (target − rest).
        rest = np.asarray(rest, dtype=np.float64)
        acc = per_pointer.setdefault(pointer, np.tile(rest, (len(w), 1)))
        acc += w[:, None] * (np.asarray(goal, dtype=np.float64) - rest)

    for name, w in shown.items():
        for material, kind, target in rules[name].colors:
            if kind in COLOR_POINTERS:
                suffix, default = COLOR_POINTERS[kind]
                rest = numbers(_at(gltf["materials"][material], suffix), (len(default),)) or default
                add(f"/materials/{material}{suffix}", rest, (*target, 1.0)[:len(rest)], w)   # alpha 1 unless given
        for material, scale, offset in rules[name].textures:
            m = gltf["materials"][material]
            for slot in TEXTURE_SLOTS:
                info = _at(m, slot)
                if not isinstance(info, dict) or not isinstance(info.setdefault("extensions", {}), dict):
                    continue
                tt = info["extensions"].setdefault(TEXTURE_TRANSFORM, {})
                if not isinstance(tt, dict):
                    continue
                base = f"/materials/{material}{slot}/extensions/{TEXTURE_TRANSFORM}"
                add(f"{base}/scale", numbers(tt.get("scale"), (2,)) or (1.0, 1.0), scale, w)
                add(f"{base}/offset", numbers(tt.get("offset"), (2,)) or (0.0, 0.0), offset, w)
                if TEXTURE_TRANSFORM not in gltf.setdefault("extensionsUsed", []):
                    gltf["extensionsUsed"].append(TEXTURE_TRANSFORM)
    # Colors stay in glTF's [0, 1]; UV scales and offsets have no bounds.
    return [(None, p, tracks.times, acc if TEXTURE_TRANSFORM in p else np.clip(acc, 0.0, 1.0))
            for p, acc in sorted(per_pointer.items())]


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
    rules = expression_rules(gltf)
    shown = shown_weights(tracks.expressions, rules)
    buf = BufferBuilder(gltf, bytearray(avatar.glb.bin))
    add_animation(buf, tracks, {i: int(node) for i, node in enumerate(nodes_idx)}, raw,
                  int(nodes_idx[h]), hips, None, None, ANIMATION_NAME,
                  _morph_channels(gltf, tracks, shown) + _material_channels(gltf, tracks, shown, rules))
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

"""Write ``.vrma`` files (VRMC_vrm_animation 1.0) from solved poses (the tracks: ``protocols.tracks``).

Frame of reference: the file's nodes are the skeleton's humanoid bones in VRM1 normalized space
(right-handed, +Y up, the avatar faces +Z, +X = avatar's left, metres), in the VRM T-pose with
identity rest rotations. So every rotation key is the Pose's local normalized rotation as it is,
and the hips translation key is ``Pose.hips_position`` as it is (the rest hips height included).
Times are seconds.

The face (``Pose.expressions``, ``Pose.look_at``), as the VRMC_vrm_animation spec has it: one node
per expression, listed under ``expressions.preset`` (VRM 1.0 preset names) or ``expressions.custom``
(any other name), whose translation x is the weight (0–1; y, z 0); and a ``lookAt`` node whose
rotation is the gaze, from the avatar's face front (+Z): ``Ry(yaw) · Rx(−pitch)`` with CONTRACT.md's
yaw (positive = to the avatar's left) and pitch (positive = up), i.e. the YXZ Euler angles
three-vrm's VRMLookAtQuaternionProxy reads. A frame without a face has every weight 0 and looks
ahead.
"""
from __future__ import annotations

import os

import numpy as np

from posebridge.core import quat
from posebridge.core.pose import Pose
from posebridge.core.skeleton import Skeleton
from posebridge.protocols import FormatError
from posebridge.protocols.files import write_atomic
from posebridge.protocols.glb import BufferBuilder, Glb
from posebridge.protocols.tracks import Tracks, add_animation, hips_tolerance_m, pose_tracks, reduce_keys

GENERATOR = "posebridge"
EXTENSION = "VRMC_vrm_animation"
#: VRM 1.0's expression presets (VRMC_vrm-1.0 expressions.md): these go under ``expressions.preset``.
VRM1_PRESETS = ("happy", "angry", "sad", "relaxed", "surprised", "aa", "ih", "ou", "ee", "oh", "blink",
                "blinkLeft", "blinkRight", "lookUp", "lookDown", "lookLeft", "lookRight", "neutral")
#: Expression keys are dropped while linear interpolation stays within this weight of every key
#: (when a rotation tolerance asks for key reduction): half a percent of a full weight.
EXPRESSION_TOLERANCE = 0.005


def look_at_rotation(look_at: np.ndarray) -> np.ndarray:
    """``(N, 2)`` yaw, pitch degrees (positive yaw = to the avatar's left, positive pitch = up) →
    ``(N, 4)`` gaze rotations ``Ry(yaw) · Rx(−pitch)`` of the face front +Z (VRM1 normalized)."""
    yaw, pitch = np.radians(look_at[:, 0]) / 2, -np.radians(look_at[:, 1]) / 2
    zero = np.zeros_like(yaw)
    qy = np.stack([zero, np.sin(yaw), zero, np.cos(yaw)], axis=1)
    qx = np.stack([np.sin(pitch), zero, zero, np.cos(pitch)], axis=1)
    return quat.mul(qy, qx)


def build_vrma(poses: list[Pose], skeleton: Skeleton, fps: float | None = None,
               tolerance_deg: float | None = None) -> Glb:
    """A VRMC_vrm_animation 1.0 glTF of ``poses`` on ``skeleton``.

    Nodes: one per skeleton bone, named after it, translation = ``Skeleton.rest_local`` (metres),
    identity rotation, so the rest pose is the normalized VRM T-pose (faces +Z, feet on y = 0).
    Animation 0: one LINEAR rotation channel per bone and a LINEAR hips translation channel, keyed at
    the poses' own times (seconds) or resampled at ``fps``. ``tolerance_deg``: drop keys while linear
    interpolation stays within that many degrees of every original key (hips: within
    :func:`hips_tolerance_m`).
    """
    if tolerance_deg is not None and not (np.isfinite(tolerance_deg) and tolerance_deg >= 0):
        raise FormatError(f"tolerance must be a non-negative number of degrees, got {tolerance_deg}")
    tracks = pose_tracks(poses, skeleton, fps)
    names = skeleton.names
    offs = skeleton.rest_local
    nodes: list[dict] = [{"name": n, "translation": [float(v) for v in offs[i]]} for i, n in enumerate(names)]
    for i, p in enumerate(skeleton.parents):
        if p >= 0:
            nodes[p].setdefault("children", []).append(i)
    roots = [i for i, p in enumerate(skeleton.parents) if p < 0]
    face, extra = _face_nodes(tracks, nodes, tolerance_deg)
    roots += [node for node, _, _, _ in extra]
    gltf: dict = {
        "asset": {"version": "2.0", "generator": GENERATOR},
        "extensionsUsed": [EXTENSION],
        "extensions": {EXTENSION: {
            "specVersion": "1.0",
            "humanoid": {"humanBones": {n: {"node": i} for i, n in enumerate(names)}},
            **face,
        }},
        "nodes": nodes,
        "scenes": [{"nodes": roots}],
        "scene": 0,
    }
    buf = BufferBuilder(gltf)
    add_animation(buf, tracks, {i: i for i in range(len(names))}, tracks.rotations,
                  skeleton.index["hips"], tracks.hips, tolerance_deg,
                  hips_tolerance_m(skeleton, tolerance_deg), "posebridge", extra)
    return buf.finish()


def _face_nodes(tracks: Tracks, nodes: list[dict], tolerance_deg: float | None
                ) -> tuple[dict, list[tuple[int, str, np.ndarray, np.ndarray]]]:
    """Append the face's nodes to ``nodes`` (scene roots, rest at the origin): the extension's
    ``expressions`` / ``lookAt`` objects, and per node its channel ``(node, path, times, values)``,
    keys reduced when a tolerance is given."""
    ext: dict = {}
    channels = []
    t = tracks.times
    for name, w in tracks.expressions.items():
        nodes.append({"name": f"expression:{name}"})
        i = len(nodes) - 1
        kind = "preset" if name in VRM1_PRESETS else "custom"
        ext.setdefault("expressions", {}).setdefault(kind, {})[name] = {"node": i}
        v = np.column_stack([w, np.zeros_like(w), np.zeros_like(w)])
        k = np.arange(len(t)) if tolerance_deg is None else reduce_keys(t, v, EXPRESSION_TOLERANCE, rotation=False)
        channels.append((i, "translation", t[k], v[k]))
    if tracks.look_at is not None:
        nodes.append({"name": "lookAt"})
        i = len(nodes) - 1
        ext["lookAt"] = {"node": i}
        q = quat.make_continuous(look_at_rotation(tracks.look_at))
        k = np.arange(len(t)) if tolerance_deg is None else reduce_keys(t, q, np.radians(tolerance_deg), rotation=True)
        channels.append((i, "rotation", t[k], q[k]))
    return ext, channels


def write_vrma(path: str | os.PathLike, poses: list[Pose], skeleton: Skeleton, fps: float | None = None,
               tolerance_deg: float | None = None) -> None:
    """Write :func:`build_vrma`'s file to ``path`` atomically (temp file + rename)."""
    write_atomic(path, build_vrma(poses, skeleton, fps, tolerance_deg).to_bytes())

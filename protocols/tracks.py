"""Animation tracks: solved poses stacked and resampled as arrays, keyframe reduction, and glTF
animation channels from them, shared by the animation writers (``vrma``, ``vrm_bake``, ``bvh``).

Frame of reference: VRM1 normalized (right-handed, +Y up, the avatar faces +Z, +X = avatar's
left, metres); rotations are local normalized ``[x, y, z, w]``; times are seconds. glTF's
animation rules apply (LINEAR interpolation, strictly increasing float32 times).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from posebridge.core import quat
from posebridge.core.pose import Pose
from posebridge.core.skeleton import Skeleton
from posebridge.protocols import FormatError
from posebridge.protocols.glb import BufferBuilder


@dataclass
class Tracks:
    """A recording as arrays, one column per skeleton bone.

    times: ``(N,)`` seconds, strictly increasing (also once stored as float32).
    rotations: ``(N, B, 4)`` unit local normalized rotations ``[x, y, z, w]``, sign-continuous
    along N, columns in ``Skeleton.names`` order (identity for bones the poses lack).
    hips: ``(N, 3)`` hips positions, metres, VRM1 normalized (rest hips height included).
    expressions: expression name → ``(N,)`` weights 0–1 (0 where a frame lacks it), names in
    the order they first appear; empty when no pose has a face.
    look_at: ``(N, 2)`` yaw, pitch degrees (CONTRACT.md's signs; 0, 0 where a frame has none), or
    None when no pose has one.
    """

    times: np.ndarray
    rotations: np.ndarray
    hips: np.ndarray
    expressions: dict[str, np.ndarray] = field(default_factory=dict)
    look_at: np.ndarray | None = None


#: Hips positions beyond this many metres from the origin are no recording of a person.
MAX_HIPS_M = 1e6
#: Resampling bounds: a gap between two poses longer than this (seconds) is not filled with
#: frames (an error, or held: see ``pose_tracks``) …
MAX_GAP_S = 60.0
#: … and no resampled recording has more frames than this (about 9 hours at 60 fps).
MAX_FRAMES = 2_000_000


def pose_tracks(poses: list[Pose], skeleton: Skeleton, fps: float | None = None, *,
                hold_gaps: bool = False) -> Tracks:
    """Stack poses into :class:`Tracks` for ``skeleton``; resample at ``fps`` when given.

    Frames whose time does not increase (as float32, glTF's time type) are dropped: glTF animation
    inputs must be strictly increasing. Resampling slerps rotations and lerps the hips position
    on the grid ``t0 + k / fps`` up to the last source time. A gap over ``MAX_GAP_S`` between two
    poses is a FormatError when resampling (it would be filled with frames), unless ``hold_gaps``:
    then the time after it moves up so the gap lasts one frame (the recording is kept, shorter).
    More than ``MAX_FRAMES`` resampled frames is a FormatError.
    """
    if not poses:
        raise FormatError("no poses to write: the recording is empty")
    if fps is not None and not (np.isfinite(fps) and fps > 0):
        raise FormatError(f"fps must be a positive number, got {fps}")
    times = np.fromiter((p.t for p in poses), dtype=np.float64, count=len(poses))
    if not np.all(np.isfinite(times)):
        raise FormatError("pose timestamps contain NaN or infinite values")
    rot = np.empty((len(poses), len(skeleton.names), 4))
    rot[:] = quat.IDENTITY
    hips = np.empty((len(poses), 3))
    # Poses of one recording share one bones tuple: group by it so the column map is built once.
    columns: dict[tuple[str, ...], tuple[np.ndarray, np.ndarray]] = {}
    for i, p in enumerate(poses):
        cols = columns.get(p.bones)
        if np.shape(p.rotations) != (len(p.bones), 4) or np.shape(p.hips_position) != (3,):
            raise FormatError(f"pose {i} (t = {p.t}): expected {len(p.bones)} rotations of 4 numbers and a 3-number hips position")
        if cols is None:
            pairs = [(j, skeleton.index[b]) for j, b in enumerate(p.bones) if b in skeleton.index]
            cols = columns[p.bones] = (np.array([a for a, _ in pairs], dtype=np.int64),
                                       np.array([b for _, b in pairs], dtype=np.int64))
        rot[i, cols[1]] = p.rotations[cols[0]]
        hips[i] = p.hips_position
    if not (np.all(np.isfinite(rot)) and np.all(np.isfinite(hips))):
        raise FormatError("poses contain NaN or infinite rotations or positions")
    if np.any(np.abs(hips) > MAX_HIPS_M):   # float32 (glTF) would make them infinite long before
        raise FormatError(f"poses place the hips more than {MAX_HIPS_M:g} m from the origin")
    if np.any(np.linalg.norm(rot, axis=-1) < 1e-6):
        raise FormatError("poses contain a zero-length rotation quaternion")
    names, face = _face_columns(poses)
    keep = _increasing_float32(times)
    times, rot, hips = times[keep], quat.make_continuous(quat.normalize(rot[keep])), hips[keep]
    face = face[keep]
    if fps is not None and len(times) > 1:
        gaps = np.diff(times)
        worst = int(np.argmax(gaps))
        if gaps[worst] > MAX_GAP_S:
            if not hold_gaps:
                raise FormatError(f"a gap of {gaps[worst]:.6g} s between poses at t = {times[worst]:.6g} s "
                                  f"(over {MAX_GAP_S:g} s): resampling at {fps:g} fps would fill it with frames; "
                                  "cut the gap out or write without resampling")
            times = times - np.concatenate(([0.0], np.cumsum(np.where(gaps > MAX_GAP_S, gaps - 1.0 / fps, 0.0))))
        frames = int(min(np.floor((times[-1] - times[0]) * fps + 1e-9), 2.0 ** 62)) + 1
        if frames > MAX_FRAMES:
            raise FormatError(f"resampling {times[-1] - times[0]:.6g} s at {fps:g} fps would make {frames} frames, "
                              f"more than {MAX_FRAMES}")
        grid = times[0] + np.arange(int(np.floor((times[-1] - times[0]) * fps + 1e-9)) + 1) / fps
        grid = grid[_increasing_float32(grid)]
        # The face's columns are lerped with the hips (weights and angles, as a player would).
        rot, lin = sample(times, rot, np.concatenate([hips, face], axis=1), grid)
        hips, face = lin[:, :3], lin[:, 3:]
        times, rot = grid, quat.make_continuous(rot)
    has_look = any(p.look_at is not None for p in poses)
    return Tracks(times, rot, hips, {n: face[:, 2 + i] for i, n in enumerate(names)},
                  face[:, :2] if has_look else None)


def _face_columns(poses: list[Pose]) -> tuple[list[str], np.ndarray]:
    """Expression names (first appearance order) and ``(N, 2 + E)`` columns: yaw, pitch degrees,
    then each expression's weight clipped to [0, 1]; zeros where a frame lacks one. FormatError for
    a value that is not a finite number."""
    index: dict[str, int] = {}
    for p in poses:
        for n in p.expressions or ():
            index.setdefault(n, len(index))
    out = np.zeros((len(poses), 2 + len(index)))
    for i, p in enumerate(poses):
        try:
            if p.look_at is not None:
                out[i, :2] = p.look_at
            if p.expressions:
                out[i, [2 + index[n] for n in p.expressions]] = list(p.expressions.values())
        except (TypeError, ValueError):
            raise FormatError(f"pose {i} (t = {p.t}): expressions and look_at must be numbers") from None
    if not np.all(np.isfinite(out)):
        raise FormatError("poses contain NaN or infinite expression weights or look-at angles")
    if np.any(np.abs(out[:, :2]) > 180.0):
        raise FormatError("poses contain look-at angles beyond ±180 degrees")
    out[:, 2:] = np.clip(out[:, 2:], 0.0, 1.0)
    return list(index), out


def _increasing_float32(times: np.ndarray) -> np.ndarray:
    """Mask of the times that, as float32, come strictly after every earlier kept one (a time past
    float32's range, which glTF cannot store, is never kept)."""
    fits = np.abs(times) < float(np.finfo(np.float32).max)
    t32 = np.where(fits, times, -np.inf).astype(np.float32)
    keep = np.ones(len(times), dtype=bool)
    keep[1:] = t32[1:] > np.maximum.accumulate(t32)[:-1]
    keep &= fits
    return keep


def sample(times: np.ndarray, rot: np.ndarray, pos: np.ndarray, at: np.ndarray
           ) -> tuple[np.ndarray, np.ndarray]:
    """Linear interpolation as a glTF player does it: slerp ``rot (N, ..., 4)``, lerp ``pos (N, ..., 3)``
    at times ``at`` (clamped to the ends)."""
    k = np.clip(np.searchsorted(times, at, side="right") - 1, 0, max(len(times) - 2, 0))
    if len(times) == 1:
        return np.repeat(rot[:1], len(at), 0), np.repeat(pos[:1], len(at), 0)
    u = np.clip((at - times[k]) / (times[k + 1] - times[k]), 0.0, 1.0)
    ur = u.reshape((-1,) + (1,) * (rot.ndim - 2))
    r = quat.slerp(rot[k], rot[k + 1], np.broadcast_to(ur, rot[k].shape[:-1]))
    up = u.reshape((-1,) + (1,) * (pos.ndim - 1))
    return r, pos[k] + up * (pos[k + 1] - pos[k])


def reduce_keys(times: np.ndarray, values: np.ndarray, tolerance: float, rotation: bool) -> np.ndarray:
    """Indices of the keys to keep so that linear interpolation between them stays within
    ``tolerance`` of the original at every original key.

    Douglas–Peucker, run on all open segments at once: each pass adds, to every segment whose worst
    original key is off by more than ``tolerance``, that worst key; segments within the bound are
    closed and never looked at again. ``rotation``: ``values`` are ``(N, 4)`` quaternions,
    interpolated by slerp (as glTF players do), error = rotation angle in radians; otherwise
    ``(N, k)`` points, lerp, error = Euclidean distance. The first and last keys are always kept.
    """
    n = len(times)
    if n <= 2:
        return np.arange(n)
    kept = np.array([0, n - 1])
    active = np.arange(1, n - 1)  # keys inside segments not yet known to be within the bound
    cos_tol = np.cos(tolerance / 2)
    while active.size:
        seg = np.searchsorted(kept, active, side="right") - 1
        a, b = kept[seg], kept[seg + 1]
        u = (times[active] - times[a]) / (times[b] - times[a])
        if rotation:
            # slerp(qa, qb, u) = qa ⊗ (axis·sin(uθ), cos(uθ)) with qa⁻¹ ⊗ qb = (axis·sin θ, cos θ),
            # shortest arc. Its angle to q is 2·acos|⟨slerp, q⟩|, and ⟨qa ⊗ r, q⟩ = ⟨r, qa⁻¹ ⊗ q⟩:
            # compare cosines, no slerp or arccos needed per key.
            qa_inv = quat.conj(values[a])
            rel = quat.mul(qa_inv, values[b])
            rel = np.where(rel[:, 3:] < 0, -rel, rel)
            s_half = np.linalg.norm(rel[:, :3], axis=1)
            theta = np.arctan2(s_half, rel[:, 3])
            axis = rel[:, :3] / np.maximum(s_half, 1e-15)[:, None]
            w = quat.mul(qa_inv, values[active])
            dot = np.abs(np.sum(axis * w[:, :3], axis=1) * np.sin(u * theta) + w[:, 3] * np.cos(u * theta))
            err, bound = -dot, -cos_tol  # larger = worse
        else:
            approx = values[a] + u[:, None] * (values[b] - values[a])
            err, bound = np.linalg.norm(approx - values[active], axis=-1), tolerance
        # `active` is sorted, so keys of one segment are contiguous: per-segment maxima by reduceat.
        starts = np.flatnonzero(np.r_[True, seg[1:] != seg[:-1]])
        seg_id = np.cumsum(np.r_[True, seg[1:] != seg[:-1]]) - 1
        seg_max = np.maximum.reduceat(err, starts)
        bad = seg_max > bound
        if not bad.any():
            break
        at_max = np.flatnonzero((err >= seg_max[seg_id]) & bad[seg_id])
        split = at_max[np.r_[True, seg_id[at_max][1:] != seg_id[at_max][:-1]]]  # first worst per segment
        kept = np.sort(np.concatenate((kept, active[split])))
        open_seg = bad[seg_id]
        open_seg[split] = False
        active = active[open_seg]
    return kept


#: KHR_animation_pointer: a channel whose target is a JSON pointer into the glTF (``/materials/…``).
POINTER = "KHR_animation_pointer"


def _add_track(buf: BufferBuilder, anim: dict, node: int | None, path: str, times: np.ndarray,
               values: np.ndarray, time_cache: dict) -> None:
    """One LINEAR sampler and its channel: on ``node``'s ``path`` (rotation, translation, weights),
    or, with ``node`` None, on the JSON pointer ``path`` (KHR_animation_pointer, declared used)."""
    t32 = times.astype(np.float32)
    key = t32.tobytes()  # tracks with the same keys share one input accessor
    inp = time_cache.get(key)
    if inp is None:
        inp = time_cache[key] = buf.add_accessor(t32, minmax=True)
    out = buf.add_accessor(values.astype(np.float32))
    anim["samplers"].append({"input": inp, "output": out, "interpolation": "LINEAR"})
    if node is None:
        target = {"path": "pointer", "extensions": {POINTER: {"pointer": path}}}
        used = buf.gltf.setdefault("extensionsUsed", [])
        if POINTER not in used:
            used.append(POINTER)
    else:
        target = {"node": node, "path": path}
    anim["channels"].append({"sampler": len(anim["samplers"]) - 1, "target": target})


def add_animation(buf: BufferBuilder, tracks: Tracks, rotation_nodes: dict[int, int],
                  rotations: np.ndarray, hips_node: int, hips: np.ndarray,
                  tolerance_deg: float | None, hips_tolerance: float | None, name: str,
                  extra: list[tuple[int | None, str, np.ndarray, np.ndarray]] = ()) -> dict:
    """Append one glTF animation to ``buf.gltf``: a rotation channel per ``rotation_nodes`` item
    (column → node) and a translation channel on ``hips_node``. ``rotations (N, B, 4)`` / ``hips (N, 3)``
    are the values in the target nodes' own local spaces. Rotation keys are re-made unit and
    sign-continuous; with ``tolerance_deg`` each track is reduced (:func:`reduce_keys`).
    ``extra``: further channels as they are, ``(node, path, times, values)``; node None: ``path`` is
    a KHR_animation_pointer JSON pointer."""
    anim: dict = {"name": name, "channels": [], "samplers": []}
    cache: dict = {}
    t = tracks.times
    tol = None if tolerance_deg is None else np.radians(tolerance_deg)
    for col, node in rotation_nodes.items():
        q = quat.make_continuous(quat.normalize(rotations[:, col]))
        k = np.arange(len(t)) if tol is None else reduce_keys(t, q, tol, rotation=True)
        _add_track(buf, anim, node, "rotation", t[k], q[k], cache)
    k = np.arange(len(t)) if hips_tolerance is None else reduce_keys(t, hips, hips_tolerance, rotation=False)
    _add_track(buf, anim, hips_node, "translation", t[k], hips[k], cache)
    for node, path, times, values in extra:
        _add_track(buf, anim, node, path, times, values, cache)
    buf.gltf.setdefault("animations", []).append(anim)
    return anim


def hips_tolerance_m(skeleton: Skeleton, tolerance_deg: float | None) -> float | None:
    """The hips-translation bound that goes with a rotation bound: the arc a point at hips height
    moves when turned by ``tolerance_deg`` (0.5° on a 0.98 m hips → 8.6 mm), in metres."""
    if tolerance_deg is None:
        return None
    return float(np.radians(tolerance_deg) * skeleton.hips_height)

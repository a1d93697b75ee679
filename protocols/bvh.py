"""BVH motion files: write a recording on a posebridge skeleton, read any BVH (e.g. CMU mocap).

Units: BVH has no unit field. posebridge writes **centimetres** (OFFSETs and root positions are
VRM1 normalized metres × 100); in Blender use File › Import › Motion Capture (.bvh) with Scale 0.01
to get metres. Axes as VRM1 normalized: right-handed, +Y up, the character faces +Z (+X = its
left), the usual BVH convention (CMU files too). Rest pose = the VRM T-pose.
Rotation channels are written ``Zrotation Xrotation Yrotation`` in degrees: the local rotation is
``Rz · Rx · Ry`` (intrinsic, in the listed order, as every BVH reader composes them).

The reader handles any channel order per joint and position channels on any joint: a channel
value replaces that component of the joint's OFFSET (as Blender and bvhio do).
"""
from __future__ import annotations

import math
import os
import re
from dataclasses import dataclass

import numpy as np

from posebridge.core import quat
from posebridge.core.pose import Pose
from posebridge.core.skeleton import Skeleton
from posebridge.protocols import FormatError
from posebridge.protocols.files import read_bytes, write_atomic
from posebridge.protocols.tracks import pose_tracks

#: posebridge's BVH unit: centimetres per metre.
CM_PER_M = 100.0
_AXIS = {"X": np.array([1.0, 0, 0]), "Y": np.array([0, 1.0, 0]), "Z": np.array([0, 0, 1.0])}


@dataclass
class BvhClip:
    """A parsed BVH file, in the file's own units and axes.

    names: joint names in file order (End Sites are named ``<parent>_end``).
    parents: ``(J,)`` parent index, −1 for the root.
    offsets: ``(J, 3)`` rest offsets from the parent.
    end_site: ``(J,)`` True for End Site entries (no channels).
    channels: each joint's channel names, in file order.
    rotations: ``(F, J, 4)`` local rotations ``[x, y, z, w]`` (identity where a joint has none).
    translations: ``(F, J, 3)`` local translations: OFFSET with position channels substituted.
    frame_time: seconds per frame.
    """

    names: tuple[str, ...]
    parents: np.ndarray
    offsets: np.ndarray
    end_site: np.ndarray
    channels: tuple[tuple[str, ...], ...]
    rotations: np.ndarray
    translations: np.ndarray
    frame_time: float

    @property
    def root_positions(self) -> np.ndarray:
        """``(F, 3)`` root joint positions."""
        return self.translations[:, 0]

    @property
    def times(self) -> np.ndarray:
        return np.arange(self.rotations.shape[0]) * self.frame_time

    def world(self) -> tuple[np.ndarray, np.ndarray]:
        """World rotations ``(F, J, 4)`` and positions ``(F, J, 3)`` of every joint (file units)."""
        rot = np.empty_like(self.rotations)
        pos = np.empty_like(self.translations)
        for j, p in enumerate(self.parents):
            if p < 0:
                rot[:, j], pos[:, j] = self.rotations[:, j], self.translations[:, j]
            else:
                rot[:, j] = quat.mul(rot[:, p], self.rotations[:, j])
                pos[:, j] = pos[:, p] + quat.rotate(rot[:, p], self.translations[:, j])
        return rot, pos


# --------------------------------------------------------------------------------------- reading


def _tokens(text: str) -> list[tuple[str, int]]:
    """Whitespace-separated tokens with their 1-based line numbers."""
    out = []
    for n, line in enumerate(text.splitlines(), 1):
        out.extend((tok, n) for tok in line.split())
    return out


#: The largest BVH read (it is parsed whole; mocap clips are a few MB).
MAX_BVH = 256 << 20


def read_bvh(path: str | os.PathLike) -> BvhClip:
    """A BVH file (a regular file of at most ``MAX_BVH`` bytes), parsed by :func:`parse_bvh`."""
    return parse_bvh(read_bytes(path, MAX_BVH, "BVH file").decode("utf-8", errors="replace"), str(path))


def parse_bvh(text: str, path: str = "BVH") -> BvhClip:
    """Parse BVH text; ``path`` names it in errors. Raises FormatError with the line number for
    anything malformed."""
    m = re.search(r"^\s*MOTION\s*$", text, flags=re.MULTILINE)
    if m is None:
        raise FormatError(f"{path}: not a BVH file (no MOTION section)")
    head, motion = text[: m.start()], text[m.end():]
    toks = _tokens(head)
    if not toks or toks[0][0] != "HIERARCHY":
        raise FormatError(f"{path}:1: not a BVH file (expected HIERARCHY)")
    names: list[str] = []
    parents: list[int] = []
    offsets: list[list[float]] = []
    channels: list[tuple[str, ...]] = []
    end: list[bool] = []
    stack: list[int] = []
    i = 1

    def need(k: int) -> list[tuple[str, int]]:
        if i + k > len(toks):
            raise FormatError(f"{path}:{toks[-1][1]}: unexpected end of HIERARCHY")
        return toks[i:i + k]

    pending: int | None = None
    while i < len(toks):
        tok, line = toks[i]
        if tok in ("ROOT", "JOINT"):
            (_, _), (name, _) = need(2)
            if tok == "ROOT" and names:
                raise FormatError(f"{path}:{line}: only one ROOT is supported")
            names.append(name)
            parents.append(stack[-1] if stack else -1)
            offsets.append([0.0, 0.0, 0.0])
            channels.append(())
            end.append(False)
            pending = len(names) - 1
            i += 2
        elif tok == "End":
            if not stack:
                raise FormatError(f"{path}:{line}: End Site outside a joint")
            names.append(f"{names[stack[-1]]}_end")
            parents.append(stack[-1])
            offsets.append([0.0, 0.0, 0.0])
            channels.append(())
            end.append(True)
            pending = len(names) - 1
            i += 2  # "End Site"
        elif tok == "{":
            if pending is None:
                raise FormatError(f"{path}:{line}: '{{' without a joint")
            stack.append(pending)
            pending = None
            i += 1
        elif tok == "}":
            if not stack:
                raise FormatError(f"{path}:{line}: unbalanced '}}'")
            stack.pop()
            i += 1
        elif tok == "OFFSET":
            vals = need(4)[1:]
            try:
                offsets[stack[-1]] = [float(v) for v, _ in vals]
            except (ValueError, IndexError):
                raise FormatError(f"{path}:{line}: OFFSET needs three numbers") from None
            i += 4
        elif tok == "CHANNELS":
            try:
                k = int(need(2)[1][0])
            except ValueError:
                raise FormatError(f"{path}:{line}: CHANNELS needs a count") from None
            ch = tuple(v for v, _ in need(2 + k)[2:])
            bad = [c for c in ch if len(c) != 9 or c[0] not in "XYZ" or c[1:] not in ("position", "rotation")]
            if bad or not stack:
                raise FormatError(f"{path}:{line}: unknown channel {bad[0] if bad else ''!r}")
            channels[stack[-1]] = ch
            i += 2 + k
        else:
            raise FormatError(f"{path}:{line}: unexpected {tok!r} in HIERARCHY")
    if stack or not names:
        raise FormatError(f"{path}: HIERARCHY has unbalanced braces or no joints")

    # MOTION: "Frames: N", "Frame Time: dt", then N rows of numbers.
    first_motion_line = head.count("\n") + 2
    lines = motion.splitlines()
    hdr = [ln for ln in lines[:4] if ln.strip()]
    try:
        n_frames = int(hdr[0].split(":")[1])
        frame_time = float(hdr[1].split(":")[1])
    except (IndexError, ValueError):
        raise FormatError(f"{path}:{first_motion_line}: expected 'Frames: N' and 'Frame Time: T'") from None
    if n_frames < 1 or not (math.isfinite(frame_time) and frame_time > 0):
        raise FormatError(f"{path}:{first_motion_line}: expected 'Frames: N' (N ≥ 1) and a positive 'Frame Time: T'")
    body_start = lines.index(hdr[1]) + 1
    rows = [ln for ln in lines[body_start:] if ln.strip()]
    n_ch = sum(len(c) for c in channels)
    if n_ch == 0:
        raise FormatError(f"{path}: HIERARCHY declares no CHANNELS")
    try:
        data = np.array(" ".join(rows[:n_frames]).split(), dtype=np.float64)
    except ValueError:
        raise FormatError(f"{path}: MOTION data holds something that is not a number") from None
    if len(rows) < n_frames or data.size != n_frames * n_ch:
        raise FormatError(f"{path}: MOTION has {data.size} values, expected {n_frames} frames × {n_ch} channels")
    data = data.reshape(n_frames, n_ch)

    J = len(names)
    off = np.array(offsets)
    rot = quat.identity((n_frames, J))
    trans = np.broadcast_to(off, (n_frames, J, 3)).copy()
    col = 0
    for j, ch in enumerate(channels):
        q = None
        for c in ch:
            v = data[:, col]
            col += 1
            ax = "XYZ".index(c[0])
            if c[1:] == "position":
                trans[:, j, ax] = v
            else:
                # Intrinsic in listed order: R = R_first · R_second · R_third.
                r = quat.from_axis_angle(_AXIS[c[0]], np.radians(v))
                q = r if q is None else quat.mul(q, r)
        if q is not None:
            rot[:, j] = q
    return BvhClip(tuple(names), np.array(parents), off, np.array(end), tuple(channels), rot, trans, frame_time)


# --------------------------------------------------------------------------------------- writing


def zxy_euler(q: np.ndarray) -> np.ndarray:
    """Quaternions ``(..., 4)`` → degrees ``(..., 3)`` as ``(z, x, y)`` with ``R = Rz · Rx · Ry``."""
    m = quat.to_matrix(q)
    sx = np.clip(m[..., 2, 1], -1.0, 1.0)
    x = np.arcsin(sx)
    gimbal = np.abs(sx) > 1 - 1e-9
    # R = Rz·Rx·Ry: R21 = sin x, R01 = −sin z cos x, R11 = cos z cos x, R20 = −cos x sin y, R22 = cos x cos y.
    z = np.where(gimbal, np.arctan2(m[..., 1, 0], m[..., 0, 0]), np.arctan2(-m[..., 0, 1], m[..., 1, 1]))
    y = np.where(gimbal, 0.0, np.arctan2(-m[..., 2, 0], m[..., 2, 2]))
    return np.degrees(np.stack((z, x, y), axis=-1))


def _unwrap(deg: np.ndarray) -> np.ndarray:
    """Remove 360° jumps frame to frame so importers interpolate the short way."""
    return np.degrees(np.unwrap(np.radians(deg), axis=0))


#: The highest frame rate taken from the poses' own spacing (when no fps is given).
MAX_DERIVED_FPS = 1000.0


def bvh_text(poses: list[Pose], skeleton: Skeleton, fps: float | None = None) -> str:
    """The BVH file for ``poses`` on ``skeleton`` (see the module docstring for units and axes).

    Frame time: ``1/fps`` when given (poses resampled), else the poses' median frame interval with
    the poses resampled onto that grid (BVH frames are evenly spaced).
    """
    if fps is None:
        dt = np.diff([p.t for p in poses])
        dt = dt[dt > 0]
        fps = 1.0 / float(np.median(dt)) if dt.size else 30.0
        # BVH has one frame time: poses a nanosecond apart must not set a billion-frame grid, and
        # a recording's long pause is held (a recorded session is never refused at stop).
        fps, hold = min(fps, MAX_DERIVED_FPS), True
    else:
        hold = False
    tracks = pose_tracks(poses, skeleton, fps, hold_gaps=hold)
    names, parents, offs = skeleton.names, skeleton.parents, skeleton.rest_local * CM_PER_M
    children: dict[int, list[int]] = {i: [] for i in range(len(names))}
    for i, p in enumerate(parents):
        if p >= 0:
            children[int(p)].append(i)
    out = ["HIERARCHY"]

    def joint(i: int, depth: int) -> None:
        pad = "  " * depth
        if parents[i] < 0:
            # Root OFFSET 0: the position channels hold the absolute hips position, which readers
            # that add OFFSET and readers that replace it both read the same.
            out.append(f"{pad}ROOT {names[i]}")
            out.append(f"{pad}{{")
            out.append(f"{pad}  OFFSET 0.000000 0.000000 0.000000")
            out.append(f"{pad}  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation")
        else:
            o = offs[i]
            out.append(f"{pad}JOINT {names[i]}")
            out.append(f"{pad}{{")
            out.append(f"{pad}  OFFSET {o[0]:.6f} {o[1]:.6f} {o[2]:.6f}")
            out.append(f"{pad}  CHANNELS 3 Zrotation Xrotation Yrotation")
        if children[i]:
            for c in children[i]:
                joint(c, depth + 1)
        else:
            # An End Site a quarter of the bone's length further along it (a stub for viewers).
            tip = offs[i] * 0.25 if np.linalg.norm(offs[i]) > 0 else np.array([0.0, 5.0, 0.0])
            out.append(f"{pad}  End Site")
            out.append(f"{pad}  {{")
            out.append(f"{pad}    OFFSET {tip[0]:.6f} {tip[1]:.6f} {tip[2]:.6f}")
            out.append(f"{pad}  }}")
        out.append(f"{pad}}}")

    order: list[int] = []

    def visit(i: int) -> None:
        order.append(i)
        for c in children[i]:
            visit(c)

    for r in np.flatnonzero(parents < 0):
        joint(int(r), 0)
        visit(int(r))
    n = len(tracks.times)
    out += ["MOTION", f"Frames: {n}", f"Frame Time: {1.0 / fps:.8f}"]
    euler = _unwrap(zxy_euler(tracks.rotations[:, order]))  # (N, J, 3), DFS = channel order
    cols = [tracks.hips * CM_PER_M, euler.reshape(n, -1)]
    table = np.concatenate(cols, axis=1)
    fmt = " ".join(["%.5f"] * table.shape[1])  # one %-format per row: ~4× faster than per value
    body = "\n".join(fmt % tuple(row) for row in table.tolist())
    return "\n".join(out) + "\n" + body + "\n"


def write_bvh(path: str | os.PathLike, poses: list[Pose], skeleton: Skeleton, fps: float | None = None) -> None:
    """Write ``poses`` on ``skeleton`` as a BVH file (centimetres, Y up, faces +Z, ZXY), atomically."""
    write_atomic(path, bvh_text(poses, skeleton, fps).encode("ascii"))

"""``*.pose.jsonl`` (CONTRACT.md): header + one solved frame per line, VRM1 normalized space.

The same frame object, plus ``"type": "pose"``, is the WebSocket pose message. A whole solved
sequence is written in bulk by ``write_pose_file`` (orjson, the same bytes).
"""
from __future__ import annotations

import json
import math
import os
from dataclasses import dataclass, field
from typing import Iterator

import numpy as np
import orjson

from posebridge.core.bones import BY_NAME, POSE_MINIMUM
from posebridge.core.pose import Pose
from posebridge.protocols import FormatError
from posebridge.protocols.journal import JsonlJournal, ReadReport, json_line
from posebridge.protocols.files import LineTooLong, open_regular, read_line, write_new

FORMAT = "posebridge.pose"
VERSION = 1


@dataclass
class PoseHeader:
    mirror: bool = False
    avatar: str = "default"
    extra: dict = field(default_factory=dict)

    def to_json(self) -> dict:
        d = {"format": FORMAT, "version": VERSION, "space": "vrm1-normalized",
             "mirror": bool(self.mirror), "avatar": self.avatar}
        d.update(self.extra)
        return d


def _frame_json(t: float, tracked: bool, bones: tuple[str, ...], rotations: list, hips: list,
                expressions: dict | None = None, look_at: list | None = None) -> dict:
    """The contract's frame object from numbers already rounded (``rotations``: one ``[x, y, z, w]``
    list per bone of ``bones``; ``expressions`` name → weight and ``look_at`` ``[yaw, pitch]``
    degrees, each left out when None)."""
    rots = dict(zip(bones, rotations))
    # The contract's 17 bones are always there: an avatar without a chest or neck gets identity
    # for them (its spine / head already carry the whole rotation).
    for name in POSE_MINIMUM:
        rots.setdefault(name, [0.0, 0.0, 0.0, 1.0])
    d = {"t": t, "tracked": tracked, "hips_position": hips, "rotations": rots}
    if expressions is not None:
        d["expressions"] = expressions
    if look_at is not None:
        d["look_at"] = look_at
    return d


def _round_expressions(expressions: dict[str, float] | None) -> dict | None:
    """Weights clipped to [0, 1] (the contract's range; a NaN is 0) and rounded to 6 decimals."""
    if expressions is None:
        return None
    return {str(k): round(min(max(float(v), 0.0), 1.0), 6) if v == v else 0.0 for k, v in expressions.items()}


def _round_look_at(look_at) -> list | None:
    """``[yaw, pitch]`` degrees to 4 decimals; None for no look-at (or a non-finite one)."""
    if look_at is None:
        return None
    yaw, pitch = float(look_at[0]), float(look_at[1])
    if not (math.isfinite(yaw) and math.isfinite(pitch)):
        return None
    return [round(yaw, 4), round(pitch, 4)]


def pose_to_json(pose: Pose) -> dict:
    """The contract's frame object. Rotations rounded to 7 decimals (≈ 1e-5 degrees), the hips
    position to 6 (µm), t to 6 (µs); expression weights to 6, look-at degrees to 4."""
    return _frame_json(round(float(pose.t), 6), bool(pose.tracked), pose.bones,
                       np.round(pose.rotations, 7).tolist(), np.round(pose.hips_position, 6).tolist(),
                       _round_expressions(pose.expressions), _round_look_at(pose.look_at))


# Bulk writing: each frame's object, rounded as ``pose_to_json`` rounds it, serialized by orjson,
# whose text for a float is the shortest that reads back as it, as Python's ``repr`` (which
# ``json.dumps`` writes) is. The two lay numbers out alike for 0 and 1e-4 ≤ |x| < 1e16; below that
# repr writes ``1.5e-05`` where orjson writes ``0.000015`` (and ``1e-07`` for ``1e-7``), and orjson
# writes NaN and infinities as null. A frame holding such a number is written by ``json_line``.
_CHUNK = 4096                  # frames rounded per step


def _orjson_writes_as_json(x: np.ndarray) -> np.ndarray:
    """Per frame (first axis): whether all of its numbers lie where orjson and repr agree."""
    a = np.abs(x).reshape(len(x), -1)
    return ((a == 0.0) | ((a >= 1e-4) & (a < 1e16))).all(axis=1)     # NaN fails both


def write_pose_file(path: str | os.PathLike, header: PoseHeader, t: np.ndarray, tracked: np.ndarray,
                    bones: tuple[str, ...], local: np.ndarray, hips: np.ndarray,
                    expressions: list[dict[str, float] | None] | None = None,
                    look_at: np.ndarray | None = None) -> None:
    """Write :func:`pose_file_chunks` to ``path`` as they come (not atomically: see
    ``files.write_new``). Raises OSError when the file cannot be written."""
    write_new(path, pose_file_chunks(header, t, tracked, bones, local, hips, expressions, look_at))


def pose_file_chunks(header: PoseHeader, t: np.ndarray, tracked: np.ndarray, bones: tuple[str, ...],
                     local: np.ndarray, hips: np.ndarray, expressions: list[dict[str, float] | None] | None = None,
                     look_at: np.ndarray | None = None) -> Iterator[bytes]:
    """A solved sequence as a pose file's bytes, ``_CHUNK`` frames at a time: byte for byte what
    ``PoseJournal`` writes pose by pose.

    t: ``(N,)`` seconds; tracked: ``(N,)``; bones: VRM 1.0 names of ``local`` ``(N, B, 4)`` local
    rotations ``[x, y, z, w]`` (VRM1 normalized); hips: ``(N, 3)`` hips positions in metres;
    expressions: per frame the ``Pose.expressions`` dict or None (None: no frame has a face);
    look_at: ``(N, 2)`` yaw, pitch degrees, NaN rows where a frame has none (None: no frame has).
    """
    n, bones = len(t), tuple(bones)
    t, tracked = np.asarray(t, dtype=np.float64), np.asarray(tracked, dtype=bool)
    local = np.asarray(local, dtype=np.float64).reshape(n, len(bones), 4)
    hips = np.asarray(hips, dtype=np.float64)
    yield json_line(header.to_json()).encode("ascii")
    for s in range(0, n, _CHUNK):
        e = min(s + _CHUNK, n)
        # The roundings of pose_to_json, on the whole chunk (numpy's are elementwise).
        ts = [round(x, 6) for x in t[s:e].tolist()]
        rots, hp = np.round(local[s:e], 7), np.round(hips[s:e], 6)
        fast = (_orjson_writes_as_json(rots) & _orjson_writes_as_json(hp)
                & _orjson_writes_as_json(np.array(ts)))
        # Lists made frame by frame, so that they die young (a chunk's worth alive at once
        # costs the garbage collector more than the formatting).
        lines = []
        for i, (tr, ok) in enumerate(zip(tracked[s:e].tolist(), fast.tolist())):
            ex = None if expressions is None else _round_expressions(expressions[s + i])
            la = None if look_at is None else _round_look_at(look_at[s + i])
            if ok and (ex or la):   # the face's numbers too must lie where orjson and repr agree
                ok = bool(_orjson_writes_as_json(np.array([[*(ex or {}).values(), *(la or [])]]))[0])
            obj = _frame_json(ts[i], tr, bones, rots[i].tolist(), hp[i].tolist(), ex, la)
            lines.append(orjson.dumps(obj) + b"\n" if ok else json_line(obj).encode("ascii"))
        yield b"".join(lines)


def pose_from_json(obj) -> Pose:
    if not isinstance(obj, dict):
        raise ValueError("not a JSON object")
    t = obj.get("t")
    if not isinstance(t, (int, float)) or isinstance(t, bool) or not math.isfinite(t):
        raise ValueError("missing or non-numeric 't'")
    rots = obj.get("rotations")
    if not isinstance(rots, dict):
        raise ValueError("missing 'rotations'")
    missing = [b for b in POSE_MINIMUM if b not in rots]
    if missing:
        raise ValueError(f"rotations lack {', '.join(missing)}")
    names = tuple(n for n in rots if n in BY_NAME)
    try:
        hp = np.asarray(obj.get("hips_position", [0.0, 0.0, 0.0]), dtype=np.float64)
        q = np.asarray([rots[n] for n in names], dtype=np.float64)
    except (TypeError, ValueError):
        raise ValueError("rotations and hips_position must hold numbers") from None
    if q.shape != (len(names), 4) or not np.all(np.isfinite(q)):
        raise ValueError("rotations must be finite [x, y, z, w] quaternions")
    if hp.shape != (3,) or not np.all(np.isfinite(hp)):
        raise ValueError("hips_position must be 3 finite numbers")
    tracked = obj.get("tracked", True)
    if not isinstance(tracked, bool):
        raise ValueError("'tracked' must be true or false")
    return Pose(float(t), tracked, names, q, hp, _expressions_from_json(obj.get("expressions")),
                _look_at_from_json(obj.get("look_at")))


def _is_number(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def _expressions_from_json(obj) -> dict[str, float] | None:
    """A frame's ``expressions`` (absent or null: None); ValueError unless name → weight in [0, 1]."""
    if obj is None:
        return None
    if not isinstance(obj, dict):
        raise ValueError("'expressions' must be an object of name: weight")
    for k, v in obj.items():
        if not _is_number(v) or not 0.0 <= v <= 1.0:
            raise ValueError(f"expressions: {k[:40]!r} must be a weight in [0, 1]")
    return {k: float(v) for k, v in obj.items()}


def _look_at_from_json(obj) -> tuple[float, float] | None:
    """A frame's ``look_at`` (absent or null: None); ValueError unless [yaw, pitch] degrees within ±180."""
    if obj is None:
        return None
    if (not isinstance(obj, list) or len(obj) != 2 or not all(_is_number(v) for v in obj)
            or not all(abs(v) <= 180.0 for v in obj)):
        raise ValueError("'look_at' must be [yaw, pitch], degrees within ±180")
    return float(obj[0]), float(obj[1])


def read_pose_file(path, report: ReadReport | None = None) -> tuple[PoseHeader, list[Pose]]:
    """A whole ``.pose.jsonl``, read line by line (bad lines skipped into ``report``; a crashed
    writer's unterminated last line is ``report.truncated_tail``). FormatError for a bad header,
    text that is not UTF-8, or a path that is not a regular file."""
    report = report if report is not None else ReadReport()
    with open_regular(path, "r", what="pose file", encoding="utf-8-sig", newline="\n") as fh:
        try:
            return _read_pose_lines(fh, path, report)
        except UnicodeDecodeError:
            raise FormatError(f"{path}: not a pose file: not UTF-8 text") from None
        except OSError as exc:
            raise FormatError(f"{path}: cannot read: {exc.strerror}") from None


def _read_pose_lines(fh, path, report: ReadReport) -> tuple[PoseHeader, list[Pose]]:
    try:
        head = json.loads(read_line(fh))
    except (json.JSONDecodeError, RecursionError, LineTooLong):
        raise FormatError(f"{path}:1: not a pose file: the header is not JSON") from None
    if not isinstance(head, dict) or head.get("format") != FORMAT:
        raise FormatError(f"{path}:1: not a pose file: header lacks \"format\": \"{FORMAT}\"")
    header = PoseHeader(bool(head.get("mirror", False)), str(head.get("avatar", "default")),
                        {k: v for k, v in head.items() if k not in ("format", "version", "space", "mirror", "avatar")})
    poses: list[Pose] = []
    n = 1
    while True:
        n += 1
        try:
            line = read_line(fh)
        except LineTooLong as exc:
            report.skipped.append((n, str(exc)))
            continue
        if not line:
            break
        if not line.strip():
            continue
        try:
            poses.append(pose_from_json(json.loads(line)))
        except json.JSONDecodeError as exc:
            if not line.endswith("\n"):
                report.truncated_tail = True
            else:
                report.skipped.append((n, f"not JSON ({exc.msg})"))
        except RecursionError:
            report.skipped.append((n, "nested too deeply"))
        except (ValueError, TypeError) as exc:
            report.skipped.append((n, str(exc)))
    return header, poses


class PoseJournal(JsonlJournal):
    """Appends poses to a ``.pose.jsonl``, flushed every frame. ``append``: add to an existing
    journal of the same space, mirroring and avatar (see ``JsonlJournal``)."""

    MATCH = ("space", "mirror", "avatar")

    def __init__(self, path: str | os.PathLike, header: PoseHeader, append: bool = False):
        super().__init__(path, header.to_json(), append)

    def write(self, pose: Pose) -> None:
        self.write_obj(pose_to_json(pose))

"""``*.pose.jsonl`` (CONTRACT.md): header + one solved frame per line, VRM1 normalized space.

The same frame object, plus ``"type": "pose"``, is the WebSocket pose message. A whole solved
sequence is written in bulk by ``write_pose_file`` (compiled formatting, the same bytes).
"""
from __future__ import annotations

import json
import math
import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from numba import njit

from core.bones import BY_NAME, POSE_MINIMUM
from core.pose import Pose
from protocols import FormatError
from protocols.journal import JsonlJournal, json_line
from protocols.landmarks_file import ReadReport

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


def pose_to_json(pose: Pose) -> dict:
    """The contract's frame object. Rotations rounded to 7 decimals (≈ 1e-5 degrees)."""
    rows = np.round(pose.rotations, 7).tolist()
    rots = dict(zip(pose.bones, rows))
    # The contract's 17 bones are always there: an avatar without a chest or neck gets identity
    # for them (its spine / head already carry the whole rotation).
    for name in POSE_MINIMUM:
        rots.setdefault(name, [0.0, 0.0, 0.0, 1.0])
    return {"t": round(float(pose.t), 6), "tracked": bool(pose.tracked),
            "hips_position": np.round(pose.hips_position, 6).tolist(), "rotations": rots}


# ---------------------------------------------------------------------------------------------
# Bulk writing. Each number of a frame line is ``np.round(x, d)`` (d = 7 for rotations, 6 for the
# hips), which numpy computes as rint(x·10^d) / 10^d: the double nearest k·10^-d for the integer
# k = rint(x·10^d). Python's ``json`` writes a float as the shortest decimal that reads back as it;
# no decimal with fewer digits lies within half an ulp of that double (decimals d places apart
# differ by 10^-d, far more than an ulp), so the text is k's digits with the point moved d places,
# laid out as ``repr`` lays them out. The compiled writer prints k that way.

_T, _TRACKED, _HIPS, _ROT, _END = 0, 1, 2, 3, 4
_CHUNK = 4096                  # frames formatted per write
_MAX_NUMBER = 26               # bytes: sign, 16 digits, point, exponent
_TRUE, _FALSE = np.frombuffer(b"true", dtype=np.uint8), np.frombuffer(b"false", dtype=np.uint8)


@njit(cache=True)
def _put_scaled(out, p, k, d):
    """``repr(k / 10**d)`` at ``out[p:]`` for an integer-valued ``k`` (|k| < 2**53); its end."""
    if k < 0.0 or (k == 0.0 and math.copysign(1.0, k) < 0.0):
        out[p] = 45                              # '-' (also of -0.0)
        p += 1
    m = np.int64(abs(k))
    if m == 0:
        out[p], out[p + 1], out[p + 2] = 48, 46, 48      # "0.0"
        return p + 3
    nd = 0
    x = m
    while x > 0:
        nd += 1
        x //= 10
    while m % 10 == 0:
        m //= 10
    ns = 0                                       # significant digits
    x = m
    while x > 0:
        ns += 1
        x //= 10
    decpt = nd - d                               # value = 0.DIGITS × 10^decpt
    if -4 < decpt <= 16:                         # repr's fixed notation
        if decpt <= 0:
            out[p], out[p + 1] = 48, 46          # "0."
            p += 2
            for _ in range(-decpt):
                out[p] = 48
                p += 1
            point = -1
        else:
            point = decpt
        width = ns + (point >= 0 and point < ns)
        q = p + width
        x = m
        for j in range(ns - 1, -1, -1):
            if point >= 0 and point < ns and j == point - 1:
                q -= 1
                out[q] = 46                      # '.'
            q -= 1
            out[q] = 48 + x % 10
            x //= 10
        p += width
        if point >= ns:                          # an integer: trailing zeros, then ".0"
            for _ in range(point - ns):
                out[p] = 48
                p += 1
            out[p], out[p + 1] = 46, 48
            p += 2
        return p
    # Exponent notation: D[.DDD]e±XX
    q = p + ns + (ns > 1)
    x = m
    for j in range(ns - 1, -1, -1):
        if j == 0 and ns > 1:
            q -= 1
            out[q] = 46
        q -= 1
        out[q] = 48 + x % 10
        x //= 10
    p += ns + (ns > 1)
    ex = decpt - 1
    out[p] = 101                                 # 'e'
    out[p + 1] = 45 if ex < 0 else 43
    p += 2
    ex = abs(ex)
    ne = 2 if ex < 100 else 3
    for j in range(ne - 1, -1, -1):
        out[p + j] = 48 + ex % 10
        ex //= 10
    return p + ne


@njit(cache=True)
def _format_lines(lit, lit_at, kind, index, t_text, t_at, tracked, KH, KQ, ok, out, line_end):
    """Frame lines into ``out`` from the template (``kind[j]`` follows the literal
    ``lit[lit_at[j]:lit_at[j+1]]``); a frame that is not ``ok`` gets no bytes here."""
    p = 0
    for i in range(len(tracked)):
        if ok[i]:
            for j in range(len(kind)):
                for c in range(lit_at[j], lit_at[j + 1]):
                    out[p] = lit[c]
                    p += 1
                k = kind[j]
                if k == _T:
                    for c in range(t_at[i], t_at[i + 1]):
                        out[p] = t_text[c]
                        p += 1
                elif k == _TRACKED:
                    word = _TRUE if tracked[i] else _FALSE
                    for c in range(len(word)):
                        out[p] = word[c]
                        p += 1
                elif k == _HIPS:
                    p = _put_scaled(out, p, KH[i, index[j]], 6)
                elif k == _ROT:
                    p = _put_scaled(out, p, KQ[i, index[j]], 7)
        line_end[i] = p


def _template(bones: tuple[str, ...]) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """``pose_to_json``'s line as literals between slots: t, tracked, 3 hips numbers, then the
    rotations in bone order (the contract bones a skeleton lacks: identity, after the others)."""
    pieces: list[tuple[str, int, int]] = [('{"t":', _T, 0), (',"tracked":', _TRACKED, 0),
                                          (',"hips_position":[', _HIPS, 0), (",", _HIPS, 1), (",", _HIPS, 2)]
    for b, name in enumerate(bones):
        lead = '],"rotations":{' if b == 0 else "],"
        pieces.append((f"{lead}{json.dumps(name)}:[", _ROT, 4 * b))
        pieces += [(",", _ROT, 4 * b + c) for c in (1, 2, 3)]
    rest = "".join(f",{json.dumps(n)}:[0.0,0.0,0.0,1.0]" for n in POSE_MINIMUM if n not in bones)
    pieces.append(("]" + rest + "}}\n", _END, 0))
    texts = [s.encode("ascii") for s, _, _ in pieces]
    lit = np.frombuffer(b"".join(texts), dtype=np.uint8)
    lit_at = np.concatenate(([0], np.cumsum([len(s) for s in texts]))).astype(np.int64)
    return (lit, lit_at, np.array([k for _, k, _ in pieces], dtype=np.int8),
            np.array([i for _, _, i in pieces], dtype=np.int64))


def write_pose_file(path: str | os.PathLike, header: PoseHeader, t: np.ndarray, tracked: np.ndarray,
                    bones: tuple[str, ...], local: np.ndarray, hips: np.ndarray) -> None:
    """A solved sequence as a pose file: byte for byte what ``PoseJournal`` writes pose by pose.

    t: ``(N,)`` seconds; tracked: ``(N,)``; bones: VRM 1.0 names of ``local`` ``(N, B, 4)`` local
    rotations ``[x, y, z, w]`` (VRM1 normalized); hips: ``(N, 3)`` hips positions in metres.
    Raises OSError when the file cannot be written.
    """
    n, B = len(t), len(bones)
    t, tracked = np.asarray(t, dtype=np.float64), np.asarray(tracked, dtype=bool)
    local, hips = np.asarray(local, dtype=np.float64).reshape(n, B * 4), np.asarray(hips, dtype=np.float64)
    lit, lit_at, kind, index = _template(tuple(bones))
    per_line = len(lit) + 5 + (B * 4 + 3) * _MAX_NUMBER
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "wb") as fh:
        fh.write(json_line(header.to_json()).encode("ascii"))
        for s in range(0, n, _CHUNK):
            e = min(s + _CHUNK, n)
            # np.round's own steps (multiply, rint), so k is exactly the integer it rounds to.
            KQ, KH = np.rint(local[s:e] * 1e7), np.rint(hips[s:e] * 1e6)
            ok = (np.isfinite(t[s:e]) & (np.abs(KQ) < 2.0 ** 53).all(axis=1)
                  & (np.abs(KH) < 2.0 ** 53).all(axis=1))                       # NaN fails too
            ts = [repr(round(x, 6)).encode("ascii") if good else b""
                  for x, good in zip(t[s:e].tolist(), ok.tolist())]
            t_at = np.concatenate(([0], np.cumsum([len(x) for x in ts]))).astype(np.int64)
            t_text = np.frombuffer(b"".join(ts) or b" ", dtype=np.uint8)
            out = np.empty((e - s) * per_line + int(t_at[-1]), dtype=np.uint8)
            ends = np.empty(e - s, dtype=np.int64)
            _format_lines(lit, lit_at, kind, index, t_text, t_at, tracked[s:e], KH, KQ, ok, out, ends)
            if ok.all():
                fh.write(out[:ends[-1]].data)
                continue
            # NaN, infinite or huge values: the journal's own formatting for those frames.
            at = 0
            for i in np.flatnonzero(~ok).tolist():
                fh.write(out[at:ends[i]].data)
                at = int(ends[i])
                j = s + i
                pose = Pose(float(t[j]), bool(tracked[j]), tuple(bones), local[j].reshape(B, 4), hips[j])
                fh.write(json_line(pose_to_json(pose)).encode("ascii"))
            fh.write(out[at:ends[-1]].data)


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
    return Pose(float(t), tracked, names, q, hp)


def read_pose_file(path, report: ReadReport | None = None) -> tuple[PoseHeader, list[Pose]]:
    report = report if report is not None else ReadReport()
    try:
        text = Path(path).read_text(encoding="utf-8-sig")
    except OSError as exc:
        raise FormatError(f"{path}: cannot open: {exc.strerror}") from None
    except UnicodeDecodeError:
        raise FormatError(f"{path}: not a pose file: not UTF-8 text") from None
    lines = text.split("\n")
    try:
        head = json.loads(lines[0])
    except json.JSONDecodeError:
        raise FormatError(f"{path}:1: not a pose file: the header is not JSON") from None
    if not isinstance(head, dict) or head.get("format") != FORMAT:
        raise FormatError(f"{path}:1: not a pose file: header lacks \"format\": \"{FORMAT}\"")
    header = PoseHeader(bool(head.get("mirror", False)), str(head.get("avatar", "default")),
                        {k: v for k, v in head.items() if k not in ("format", "version", "space", "mirror", "avatar")})
    poses: list[Pose] = []
    for n, line in enumerate(lines[1:], start=2):
        if not line.strip():
            continue
        try:
            poses.append(pose_from_json(json.loads(line)))
        except json.JSONDecodeError as exc:
            if n == len(lines) and not text.endswith("\n"):
                report.truncated_tail = True
            else:
                report.skipped.append((n, f"not JSON ({exc.msg})"))
        except (ValueError, TypeError) as exc:
            report.skipped.append((n, str(exc)))
    return header, poses


class PoseJournal(JsonlJournal):
    """Appends poses to a ``.pose.jsonl``, flushed every frame."""

    def __init__(self, path: str | os.PathLike, header: PoseHeader):
        super().__init__(path, header.to_json())

    def write(self, pose: Pose) -> None:
        self.write_obj(pose_to_json(pose))

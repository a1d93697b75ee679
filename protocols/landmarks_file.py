"""``*.landmarks.jsonl`` (CONTRACT.md) reading and journaling, plus MediaPipe-style JSON arrays.

Rows are stored as written: MediaPipe world frame (metres, y down) and MediaPipe image frame.
Whole files are read in bulk (``read_landmark_arrays``: a compiled scanner, per-line parsing only
for lines it cannot vouch for); ``iter_landmark_file`` reads line by line.
"""
from __future__ import annotations

import codecs
import json
import math
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterator

import numpy as np
from numba import njit

from core.landmarks import COUNT, LandmarkFrame, as_rows
from protocols import FormatError
from protocols.journal import JsonlJournal

FORMAT = "posebridge.landmarks"
VERSION = 1


@dataclass
class LandmarkHeader:
    fps: float | None = None
    source: str | None = None
    skeleton: str = "blazepose33"
    extra: dict = field(default_factory=dict)

    def to_json(self) -> dict:
        d = {"format": FORMAT, "version": VERSION, "skeleton": self.skeleton}
        if self.fps is not None:
            d["fps"] = float(self.fps)
        if self.source is not None:
            d["source"] = self.source
        d.update(self.extra)
        return d


@dataclass
class ReadReport:
    """What a reader skipped: ``(line_number, reason)`` pairs, 1-based line numbers."""

    skipped: list[tuple[int, str]] = field(default_factory=list)
    truncated_tail: bool = False

    def lines(self, path: str | os.PathLike) -> list[str]:
        out = [f"{path}:{n}: skipped: {why}" for n, why in self.skipped]
        if self.truncated_tail:
            out.append(f"{path}: last line is truncated (a crashed journal?); ignored")
        return out


def _rows_to_json(rows: np.ndarray | None) -> list | None:
    if rows is None:
        return None
    return [[round(float(v), 6) for v in r] for r in rows]


def frame_to_json(frame: LandmarkFrame) -> dict:
    d: dict = {"t": round(float(frame.t), 6), "world": _rows_to_json(frame.world)}
    if frame.image is not None:
        d["image"] = _rows_to_json(frame.image)
    return d


def _parse_frame(obj, line_no: int) -> LandmarkFrame:
    if not isinstance(obj, dict):
        raise ValueError("not a JSON object")
    t = obj.get("t")
    if not isinstance(t, (int, float)) or isinstance(t, bool) or not math.isfinite(t):
        raise ValueError("missing or non-numeric 't'")
    world = obj.get("world", None)
    image = obj.get("image", None)
    w = None if world is None else as_rows(world, what="world")
    im = None if image is None else as_rows(image, what="image")
    return LandmarkFrame(float(t), w, im)


def _parse_header(line: str, path) -> LandmarkHeader:
    try:
        head = json.loads(line)
    except json.JSONDecodeError as exc:
        raise FormatError(f"{path}:1: not a landmark file: the header is not JSON ({exc.msg})") from None
    if not isinstance(head, dict) or head.get("format") != FORMAT:
        raise FormatError(f"{path}:1: not a landmark file: header lacks \"format\": \"{FORMAT}\"")
    if head.get("version") != VERSION:
        raise FormatError(f"{path}:1: unsupported landmark file version {head.get('version')!r}")
    if head.get("skeleton", "blazepose33") != "blazepose33":
        raise FormatError(f"{path}:1: unsupported skeleton {head.get('skeleton')!r}")
    fps = head.get("fps")
    fps = float(fps) if isinstance(fps, (int, float)) and not isinstance(fps, bool) and fps > 0 else None
    extra = {k: v for k, v in head.items() if k not in ("format", "version", "skeleton", "fps", "source")}
    src = head.get("source")
    return LandmarkHeader(fps=fps, source=src if isinstance(src, str) else None, extra=extra)


def iter_landmark_file(path: str | os.PathLike, report: ReadReport | None = None
                       ) -> tuple[LandmarkHeader, Iterator[LandmarkFrame]]:
    """Open a landmark file: returns its header and a lazy frame iterator.

    Bad lines (including a ``t`` that goes backwards) are skipped and recorded in ``report``; a
    final line without a newline that does not parse is taken as a crashed journal's truncated
    tail. Raises FormatError for a bad header.
    """
    report = report if report is not None else ReadReport()
    p = Path(path)
    try:
        fh = open(p, "r", encoding="utf-8-sig")
    except OSError as exc:
        raise FormatError(f"{path}: cannot open: {exc.strerror}") from None
    try:
        first = fh.readline()
    except UnicodeDecodeError:
        fh.close()
        raise FormatError(f"{path}:1: not a landmark file: not UTF-8 text") from None
    if not first.strip():
        fh.close()
        raise FormatError(f"{path}: empty file, expected a landmark file header")
    header = _parse_header(first, path)

    def frames() -> Iterator[LandmarkFrame]:
        last_t = -math.inf
        with fh:
            line_no = 1
            while True:
                try:
                    line = fh.readline()
                except UnicodeDecodeError:
                    report.skipped.append((line_no + 1, "not UTF-8 text; rest of file ignored"))
                    return
                if not line:
                    return
                line_no += 1
                if not line.strip():
                    continue
                try:
                    frame = _parse_frame(json.loads(line), line_no)
                except json.JSONDecodeError as exc:
                    if not line.endswith("\n") and fh.read(1) == "":
                        report.truncated_tail = True
                        return
                    report.skipped.append((line_no, f"not JSON ({exc.msg})"))
                    continue
                except (ValueError, TypeError) as exc:
                    report.skipped.append((line_no, str(exc)))
                    continue
                if frame.t < last_t:
                    report.skipped.append((line_no, f"'t' goes backwards ({frame.t} after {last_t})"))
                    continue
                last_t = frame.t
                yield frame

    return header, frames()


def read_landmark_file_by_lines(path, report: ReadReport | None = None
                                ) -> tuple[LandmarkHeader, list[LandmarkFrame]]:
    """``iter_landmark_file``, all of it."""
    header, it = iter_landmark_file(path, report)
    return header, list(it)


# ---------------------------------------------------------------------------------------------
# Whole-file reading. A compiled scanner parses the lines the journals write (numbers of up to 15
# significant digits, 33-row arrays, null; other keys checked and skipped) straight into arrays.
# Any line it cannot vouch for (NaN, longer numbers such as full float precision, escaped keys, a
# bad shape, a bad line) goes to the per-line parser above, so every line gets exactly the value
# or the report it gets from ``iter_landmark_file``.

_BLANK, _OK, _SLOW = 0, 1, 2
# Exact powers of ten (10**22 is the largest a double holds exactly).
_POW10 = np.array([float(10 ** k) for k in range(23)])
_MAX_DIGITS = 15            # a 15-digit mantissa is below 2**53: exact as a double
_MAX_DEPTH = 64             # nesting the scanner follows inside an unknown key
_NULL, _TRUE, _FALSE, _KEY_T, _KEY_WORLD, _KEY_IMAGE = (
    np.frombuffer(w, dtype=np.uint8) for w in (b"null", b"true", b"false", b"t", b"world", b"image"))


@njit(cache=True)
def _ws(b, p, e):
    while p < e and (b[p] == 32 or b[p] == 9):   # space, tab (a line holds no \n, no \r)
        p += 1
    return p


@njit(cache=True)
def _digit(b, p, e):
    return p < e and 48 <= b[p] <= 57


@njit(cache=True)
def _number(b, p, e):
    """The JSON number at ``b[p:e]`` as Python's ``json`` reads it: ``(value, end)``, or
    ``(0.0, -1)`` when it is not a number or not exact by Clinger's fast path (≤ 15 significant
    digits, |decimal exponent| ≤ 22: one correctly rounded multiply or divide of exact doubles)."""
    neg = p < e and b[p] == 45
    if neg:
        p += 1
    if not _digit(b, p, e):
        return 0.0, -1
    m = 0
    nd = 0
    exp10 = 0
    is_float = False
    if b[p] == 48:
        p += 1
        if _digit(b, p, e):
            return 0.0, -1                      # a leading zero: not JSON
    else:
        while _digit(b, p, e):
            if nd == _MAX_DIGITS:
                return 0.0, -1
            m = m * 10 + (b[p] - 48)
            nd += 1
            p += 1
    if p < e and b[p] == 46:                    # '.'
        is_float = True
        p += 1
        if not _digit(b, p, e):
            return 0.0, -1
        while _digit(b, p, e):
            d = b[p] - 48
            if m != 0 or d != 0:                # leading zeros cost no precision
                if nd == _MAX_DIGITS:
                    return 0.0, -1
                m = m * 10 + d
                nd += 1
            exp10 -= 1
            p += 1
    if p < e and (b[p] == 101 or b[p] == 69):   # 'e', 'E'
        is_float = True
        p += 1
        esign = 1
        if p < e and (b[p] == 43 or b[p] == 45):
            if b[p] == 45:
                esign = -1
            p += 1
        if not _digit(b, p, e):
            return 0.0, -1
        ev = 0
        while _digit(b, p, e):
            if ev < 100000:
                ev = ev * 10 + (b[p] - 48)
            p += 1
        exp10 += esign * ev
    if m == 0:
        # "-0" is the integer 0 (float 0.0); "-0.0" and "-0e1" are the float -0.0.
        return (-0.0 if neg and is_float else 0.0), p
    if exp10 < -22 or exp10 > 22:
        return 0.0, -1
    v = float(m)
    v = v / _POW10[-exp10] if exp10 < 0 else v * _POW10[exp10]
    return (-v if neg else v), p


@njit(cache=True)
def _string(b, p, e):
    """End of the JSON string starting at ``b[p]`` (a quote), or -1; and whether it has escapes.
    Raw control characters are refused, as ``json`` (strict) refuses them."""
    if p >= e or b[p] != 34:
        return -1, False
    p += 1
    esc = False
    while p < e:
        c = b[p]
        if c == 34:
            return p + 1, esc
        if c < 32:
            return -1, esc
        if c == 92:                             # backslash
            esc = True
            p += 1
            if p >= e:
                return -1, esc
            c = b[p]
            if c == 117:                        # \uXXXX
                for k in range(1, 5):
                    if p + k >= e:
                        return -1, esc
                    h = b[p + k]
                    if not (48 <= h <= 57 or 65 <= h <= 70 or 97 <= h <= 102):
                        return -1, esc
                p += 4
            elif not (c == 34 or c == 92 or c == 47 or c == 98 or c == 102 or c == 110 or c == 114 or c == 116):
                return -1, esc
        p += 1
    return -1, esc


@njit(cache=True)
def _literal(b, p, e, word):
    n = len(word)
    if p + n > e:
        return -1
    for k in range(n):
        if b[p + k] != word[k]:
            return -1
    return p + n


@njit(cache=True)
def _skip_value(b, p, e):
    """End of the JSON value at ``b[p:e]`` (checked as ``json`` checks it), or -1 when it is not
    one the scanner can vouch for."""
    stack = np.zeros(_MAX_DEPTH, dtype=np.uint8)   # 1 = inside an object, 0 = inside an array
    depth = 0
    while True:
        p = _ws(b, p, e)
        if p >= e:
            return -1
        c = b[p]
        opened = False
        if c == 123 or c == 91:                  # '{' or '['
            q = _ws(b, p + 1, e)
            if q < e and b[q] == (125 if c == 123 else 93):
                p = q + 1                        # {} or []
            else:
                if depth == _MAX_DEPTH:
                    return -1
                stack[depth] = 1 if c == 123 else 0
                depth += 1
                p = q
                if c == 123:
                    p, _esc = _string(b, p, e)
                    if p < 0:
                        return -1
                    p = _ws(b, p, e)
                    if p >= e or b[p] != 58:
                        return -1
                    p += 1
                opened = True
        elif c == 34:
            p, _esc = _string(b, p, e)
        elif c == 45 or 48 <= c <= 57:
            _v, p = _number(b, p, e)
        elif c == 110:
            p = _literal(b, p, e, _NULL)
        elif c == 116:
            p = _literal(b, p, e, _TRUE)
        elif c == 102:
            p = _literal(b, p, e, _FALSE)
        else:
            return -1
        if p < 0:
            return -1
        if opened:
            continue
        # A value ended: close what it ends, or go on to the next member.
        while True:
            if depth == 0:
                return p
            p = _ws(b, p, e)
            if p >= e:
                return -1
            c = b[p]
            if c == 44:                          # ','
                p += 1
                if stack[depth - 1] == 1:
                    p, _esc = _string(b, _ws(b, p, e), e)
                    if p < 0:
                        return -1
                    p = _ws(b, p, e)
                    if p >= e or b[p] != 58:
                        return -1
                    p += 1
                break
            if (c == 93 and stack[depth - 1] == 0) or (c == 125 and stack[depth - 1] == 1):
                p += 1
                depth -= 1
                continue
            return -1


@njit(cache=True)
def _rows(b, p, e, out):
    """The 33-row array at ``b[p]`` into ``out (33, 5)`` (missing visibility/presence = 1.0, as
    ``as_rows``): its end, or -1 unless it is 33 rows of the same 3, 4 or 5 exact numbers."""
    p += 1                                       # past '['
    ncols = 0
    for r in range(COUNT):
        p = _ws(b, p, e)
        if p >= e or b[p] != 91:
            return -1
        c = 0
        while True:
            p = _ws(b, p + 1, e)                 # past '[' or ','
            v, p = _number(b, p, e)
            if p < 0 or c == 5:
                return -1
            out[r, c] = v
            c += 1
            p = _ws(b, p, e)
            if p >= e:
                return -1
            if b[p] == 93:
                p += 1
                break
            if b[p] != 44:
                return -1
        if c < 3 or (r > 0 and c != ncols):
            return -1
        ncols = c
        p = _ws(b, p, e)
        if p >= e or b[p] != (93 if r == COUNT - 1 else 44):
            return -1
        p += 1
    for r in range(COUNT):
        for c in range(ncols, 5):
            out[r, c] = 1.0
    return p


@njit(cache=True)
def _key_is(b, s, e, word):
    if e - s != len(word):
        return False
    for k in range(len(word)):
        if b[s + k] != word[k]:
            return False
    return True


@njit(cache=True)
def _scan_line(b, s, e, i, t, world, tracked, image, has_image, keep_image, scratch):
    """One line ``b[s:e]`` (no newline) into row ``i``: _OK, _BLANK or _SLOW."""
    p = _ws(b, s, e)
    if p == e:
        return _BLANK
    if b[p] != 123:
        return _SLOW
    p = _ws(b, p + 1, e)
    seen_t = False
    seen_w = False
    seen_i = False
    tracked[i] = False
    has_image[i] = False
    while True:
        ks = p + 1
        p, esc = _string(b, p, e)
        if p < 0 or esc:                         # an escaped key might spell a known one
            return _SLOW
        ke = p - 1
        p = _ws(b, p, e)
        if p >= e or b[p] != 58:
            return _SLOW
        p = _ws(b, p + 1, e)
        if p >= e:
            return _SLOW
        if _key_is(b, ks, ke, _KEY_T):          # "t"
            if seen_t:
                return _SLOW
            seen_t = True
            t[i], p = _number(b, p, e)
        elif _key_is(b, ks, ke, _KEY_WORLD) or _key_is(b, ks, ke, _KEY_IMAGE):   # "world", "image"
            is_world = _key_is(b, ks, ke, _KEY_WORLD)
            if (seen_w if is_world else seen_i):
                return _SLOW
            if is_world:
                seen_w = True
            else:
                seen_i = True
            if b[p] == 110:
                p = _literal(b, p, e, _NULL)
            elif b[p] == 91:
                if is_world:
                    p = _rows(b, p, e, world[i])
                    tracked[i] = True
                else:
                    p = _rows(b, p, e, image[i] if keep_image else scratch)
                    has_image[i] = True
            else:
                return _SLOW
        else:
            p = _skip_value(b, p, e)
        if p < 0:
            return _SLOW
        p = _ws(b, p, e)
        if p >= e:
            return _SLOW
        if b[p] == 44:
            p = _ws(b, p + 1, e)
            continue
        if b[p] == 125:
            p = _ws(b, p + 1, e)
            break
        return _SLOW
    if p != e or not seen_t:
        return _SLOW
    if not tracked[i]:
        world[i] = 0.0                           # rows of a frame without a person (as solve_many)
    return _OK


@njit(cache=True)
def _scan(b, start, n_lines, t, world, tracked, image, has_image, keep_image, status, line_start, line_end):
    """Every line of ``b`` from ``start`` on (``n_lines`` of them) into row ``k`` of the outputs."""
    scratch = np.ones((COUNT, 5))
    p = start
    n = len(b)
    for k in range(n_lines):
        q = p
        while q < n and b[q] != 10:
            q += 1
        line_start[k] = p
        line_end[k] = q
        status[k] = _scan_line(b, p, q, k, t, world, tracked, image, has_image, keep_image, scratch)
        p = q + 1


@dataclass
class LandmarkArrays:
    """A landmark sequence as arrays, frames in file order (bad lines left out).

    t: ``(N,)`` seconds. world: ``(N, 33, 5)`` MediaPipe world rows (metres, y down), zeros where
    ``tracked`` is False (no person). image: ``(N, 33, 5)`` MediaPipe image rows, zeros where
    ``has_image`` is False; None when the reader was asked not to keep them.
    """

    t: np.ndarray
    world: np.ndarray
    tracked: np.ndarray
    image: np.ndarray | None
    has_image: np.ndarray

    def __len__(self) -> int:
        return len(self.t)

    def frames(self) -> list[LandmarkFrame]:
        """One LandmarkFrame per frame (rows are views into these arrays)."""
        im, hi = self.image, self.has_image
        return [LandmarkFrame(t, w if tr else None, im[i] if im is not None and hi[i] else None)
                for i, (t, w, tr) in enumerate(zip(self.t.tolist(), self.world, self.tracked.tolist()))]

    @classmethod
    def from_frames(cls, frames: list[LandmarkFrame]) -> "LandmarkArrays":
        n = len(frames)
        world, image = np.zeros((n, COUNT, 5)), np.zeros((n, COUNT, 5))
        tracked, has_image = np.zeros(n, dtype=bool), np.zeros(n, dtype=bool)
        for i, f in enumerate(frames):
            if f.world is not None:
                world[i], tracked[i] = f.world, True
            if f.image is not None:
                image[i], has_image[i] = f.image, True
        t = np.fromiter((f.t for f in frames), dtype=np.float64, count=n)
        return cls(t, world, tracked, image, has_image)


def _needs_line_reader(data: bytes, start: int) -> bool:
    """A ``\\r`` (the per-line reader's universal newlines) or bytes that are not UTF-8 (where it
    reports the first undecodable read): left to that reader, so those files read as before."""
    if b"\r" in data:
        return True
    if data.isascii():
        return False
    try:
        str(memoryview(data)[start:], "utf-8")
    except UnicodeDecodeError:
        return True
    return False


def read_landmark_arrays(path: str | os.PathLike, report: ReadReport | None = None, *, keep_image: bool = True
                         ) -> tuple[LandmarkHeader, LandmarkArrays]:
    """A whole landmark file as arrays: the frames, values, skipped lines and truncated tail that
    ``iter_landmark_file`` gives, read in bulk. Raises FormatError for a bad header."""
    report = report if report is not None else ReadReport()
    try:
        data = Path(path).read_bytes()
    except OSError as exc:
        raise FormatError(f"{path}: cannot open: {exc.strerror}") from None
    start = len(codecs.BOM_UTF8) if data.startswith(codecs.BOM_UTF8) else 0
    if _needs_line_reader(data, start):
        header, frames = read_landmark_file_by_lines(path, report)
        return header, LandmarkArrays.from_frames(frames)
    nl = data.find(b"\n", start)
    body = len(data) if nl < 0 else nl + 1
    first = data[start:body].decode("utf-8")
    if not first.strip():
        raise FormatError(f"{path}: empty file, expected a landmark file header")
    header = _parse_header(first, path)

    n = 0 if body == len(data) else data.count(b"\n", body) + (not data.endswith(b"\n"))
    t, world = np.empty(n), np.empty((n, COUNT, 5))
    image = np.empty((n if keep_image else 1, COUNT, 5))
    tracked, has_image = np.zeros(n, dtype=bool), np.zeros(n, dtype=bool)
    status, starts, ends = np.empty(n, dtype=np.int8), np.empty(n, dtype=np.int64), np.empty(n, dtype=np.int64)
    _scan(np.frombuffer(data, dtype=np.uint8), body, n, t, world, tracked, image, has_image, keep_image,
          status, starts, ends)

    skipped: list[tuple[int, str]] = []
    for k in np.flatnonzero(status == _SLOW).tolist():
        line_no, end = k + 2, int(ends[k])
        has_newline = end < len(data)
        line = data[starts[k]:end + has_newline].decode("utf-8")
        status[k] = _BLANK                       # unless it parses below
        if not line.strip():
            continue
        try:
            frame = _parse_frame(json.loads(line), line_no)
        except json.JSONDecodeError as exc:
            if not has_newline:
                report.truncated_tail = True
            else:
                skipped.append((line_no, f"not JSON ({exc.msg})"))
            continue
        except (ValueError, TypeError) as exc:
            skipped.append((line_no, str(exc)))
            continue
        status[k], t[k] = _OK, frame.t
        tracked[k], world[k] = frame.world is not None, 0.0 if frame.world is None else frame.world
        has_image[k] = frame.image is not None
        if keep_image and frame.image is not None:
            image[k] = frame.image

    # A frame whose t is below an earlier kept frame's goes; kept frames never raise that bound,
    # so it is the running maximum over every parsed frame before it.
    rows = np.flatnonzero(status == _OK)
    tt = t[rows]
    before = np.concatenate(([-math.inf], np.maximum.accumulate(tt)[:-1])) if len(tt) else tt
    back = tt < before
    for j in np.flatnonzero(back).tolist():
        skipped.append((int(rows[j]) + 2, f"'t' goes backwards ({float(tt[j])} after {float(before[j])})"))
    report.skipped.extend(sorted(skipped))
    if len(rows) < n or back.any():
        keep = rows[~back]
        t, world, tracked, has_image = t[keep], world[keep], tracked[keep], has_image[keep]
        image = image[keep] if keep_image else None
    elif not keep_image:
        image = None
    if image is not None:
        image[~has_image] = 0.0
    return header, LandmarkArrays(t, world, tracked, image, has_image)


def read_landmark_file(path, report: ReadReport | None = None) -> tuple[LandmarkHeader, list[LandmarkFrame]]:
    """A whole landmark file (bad lines skipped into ``report``, as ``iter_landmark_file``)."""
    header, arrays = read_landmark_arrays(path, report)
    return header, arrays.frames()


def read_mediapipe_json(path, fps: float, report: ReadReport | None = None
                        ) -> tuple[LandmarkHeader, list[LandmarkFrame]]:
    """MediaPipe/tfjs-style ``[frames][33][x, y, z(, visibility)]`` world landmarks (metres, y down)."""
    report = report if report is not None else ReadReport()
    try:
        data = json.loads(Path(path).read_text(encoding="utf-8-sig"))
    except OSError as exc:
        raise FormatError(f"{path}: cannot open: {exc.strerror}") from None
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise FormatError(f"{path}: not JSON ({getattr(exc, 'msg', exc)})") from None
    if not isinstance(data, list):
        raise FormatError(f"{path}: expected a JSON array of frames, each 33 rows of [x, y, z]")
    if not (fps and fps > 0):
        raise FormatError(f"{path}: a JSON landmark array has no timing: give --fps")
    frames = []
    for i, rows in enumerate(data):
        try:
            world = None if rows is None else as_rows(rows, what="world")
        except (ValueError, TypeError) as exc:
            report.skipped.append((i + 1, f"frame {i}: {exc}"))
            continue
        frames.append(LandmarkFrame(i / fps, world, None))
    if not frames:
        raise FormatError(f"{path}: no usable frames")
    return LandmarkHeader(fps=fps, source=Path(path).name), frames


def _is_json_array(path: Path) -> bool:
    try:
        with open(path, "rb") as fh:
            start = fh.read(64).lstrip()
    except OSError as exc:
        raise FormatError(f"{path}: cannot open: {exc.strerror}") from None
    return start.startswith(b"[")


def load_landmarks(path, fps: float | None = None, report: ReadReport | None = None
                   ) -> tuple[LandmarkHeader, list[LandmarkFrame]]:
    """Read any supported landmark input by its content: a landmark journal or a JSON array."""
    p = Path(path)
    if _is_json_array(p):
        return read_mediapipe_json(p, fps or 0.0, report)
    return read_landmark_file(p, report)


def load_landmark_arrays(path, fps: float | None = None, report: ReadReport | None = None, *,
                         keep_image: bool = True) -> tuple[LandmarkHeader, LandmarkArrays]:
    """``load_landmarks`` as arrays (a journal read in bulk; image rows only if ``keep_image``)."""
    p = Path(path)
    if _is_json_array(p):
        header, frames = read_mediapipe_json(p, fps or 0.0, report)
        return header, LandmarkArrays.from_frames(frames)
    return read_landmark_arrays(p, report, keep_image=keep_image)


class LandmarkJournal(JsonlJournal):
    """Appends frames to a ``.landmarks.jsonl`` file, flushed each frame so a crash loses ≤ 1 frame."""

    def __init__(self, path: str | os.PathLike, header: LandmarkHeader):
        super().__init__(path, header.to_json())

    def write(self, frame: LandmarkFrame) -> None:
        self.write_obj(frame_to_json(frame))


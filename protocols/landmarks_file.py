"""``*.landmarks.jsonl`` (CONTRACT.md) reading and journaling, plus MediaPipe-style JSON arrays.

Rows are stored as written: MediaPipe world frame (metres, y down) and MediaPipe image frame.
Whole files are read in bulk (``read_landmark_arrays``: orjson on each line, Python's ``json`` again
only for the lines that fail); ``iter_landmark_file`` reads line by line.
"""
from __future__ import annotations

import codecs
import dataclasses
import json
import math
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterator

import numpy as np
import orjson

from posebridge.core import face_landmarks as F
from posebridge.core import hand_landmarks as H
from posebridge.core.face_landmarks import FaceLandmarks
from posebridge.core.hand_landmarks import HandLandmarks
from posebridge.core.landmarks import COUNT, IMAGE_RANGE, LandmarkFrame, as_rows, image_plausible
from posebridge.protocols import FormatError
from posebridge.protocols.files import MAX_FILE, MAX_LINE, LineTooLong, open_regular, read_bytes, read_line
from posebridge.protocols.journal import JsonlJournal, ReadReport, SkipList

FORMAT = "posebridge.landmarks"
VERSION = 1


#: The largest frame side (pixels) a header's ``image_size`` may give: beyond it, no camera's.
MAX_IMAGE_SIDE = 65536


@dataclass
class LandmarkHeader:
    """Line 1 of a landmark file. ``fps``: the source's frame rate; ``source``: its name;
    ``image_size``: the source frame's ``(width, height)`` in pixels, where known (the camera
    model's aspect ratio for root motion and the face: CONTRACT.md's optional ``image_size``);
    ``extra``: any other keys, kept as read."""

    fps: float | None = None
    source: str | None = None
    skeleton: str = "blazepose33"
    extra: dict = field(default_factory=dict)
    image_size: tuple[int, int] | None = None

    def to_json(self) -> dict:
        d = {"format": FORMAT, "version": VERSION, "skeleton": self.skeleton}
        if self.fps is not None:
            d["fps"] = float(self.fps)
        if self.source is not None:
            d["source"] = self.source
        if self.image_size is not None:
            d["image_size"] = [int(self.image_size[0]), int(self.image_size[1])]
        d.update(self.extra)
        return d


def parse_image_size(value, what: str) -> tuple[int, int]:
    """A header's ``image_size``: ``[width, height]``, two integers in 1..MAX_IMAGE_SIDE pixels.
    FormatError (one line, led by ``what``) for anything else: a wrong size is a wrong camera
    model, so it is refused rather than ignored."""
    ok = (isinstance(value, list) and len(value) == 2
          and all(isinstance(v, int) and not isinstance(v, bool) and 0 < v <= MAX_IMAGE_SIDE for v in value))
    if not ok:
        shown = json.dumps(value)
        shown = shown if len(shown) <= 40 else shown[:40] + "…"
        raise FormatError(f"{what}: bad \"image_size\" {shown}: expected [width, height], two whole numbers "
                          f"of pixels from 1 to {MAX_IMAGE_SIDE}")
    return int(value[0]), int(value[1])


def _rows_to_json(rows: np.ndarray | None) -> list | None:
    if rows is None:
        return None
    return [[round(float(v), 6) for v in r] for r in rows]


# -- hands (CONTRACT.md's extension: "left_hand" / "right_hand", absent or null = not tracked) ----
#: The two hand keys of a frame line, the subject's own sides (never mirrored).
HAND_KEYS = ("left_hand", "right_hand")
#: A hand world point farther than this from the hand's origin (metres; a hand spans ~0.2 m) is no
#: hand: the line is refused rather than solved into a wild finger.
HAND_WORLD_MAX_M = 1.0


def hand_to_json(hand: HandLandmarks, side: str) -> dict:
    """A hand's object: ``image`` and ``world`` (null when the source gave image points only) as
    21 ``[x, y, z]``, ``presence``, and ``handedness``: the model's probability that the hand is the
    side it is filed under (``side``, ``"left_hand"`` or ``"right_hand"``; omitted when unknown)."""
    d: dict = {"image": _rows_to_json(hand.image), "world": _rows_to_json(hand.world),
               "presence": round(float(hand.presence), 6)}
    if hand.right_score is not None:
        rs = float(hand.right_score)
        d["handedness"] = round(rs if side == "right_hand" else 1.0 - rs, 6)
    return d


def _score(obj: dict, key: str, what: str, default: float | None) -> float | None:
    v = obj.get(key, None)
    if v is None:
        return default
    if not isinstance(v, (int, float)) or isinstance(v, bool) or not (0.0 <= v <= 1.0):
        raise ValueError(f"{what}: '{key}' must be a number in [0, 1]")
    return float(v)


def hand_from_json(obj, side: str) -> HandLandmarks | None:
    """A hand object of a frame line (``side``: its key), or None for null. ValueError (a short
    reason naming the key) for anything else that is not a hand: a hand is checked as strictly as
    the body's rows, so a bad one makes the whole line a skipped line."""
    if obj is None:
        return None
    if not isinstance(obj, dict):
        raise ValueError(f"{side}: not a JSON object")
    if "image" not in obj or obj["image"] is None:
        raise ValueError(f"{side}: missing 'image'")
    image = H.as_points(obj["image"], what=f"{side}: image")
    lo, hi = IMAGE_RANGE
    if not np.all((image[:, :2] >= lo) & (image[:, :2] <= hi)):
        raise ValueError(f"{side}: image: points far outside the frame (x, y beyond [{lo:g}, {hi:g}])")
    world = obj.get("world", None)
    if world is not None:
        world = H.as_points(world, what=f"{side}: world")
        if np.abs(world).max() > HAND_WORLD_MAX_M:
            raise ValueError(f"{side}: world: points farther than {HAND_WORLD_MAX_M:g} m from the hand")
    presence = _score(obj, "presence", side, 1.0)
    handed = _score(obj, "handedness", side, None)
    right = None if handed is None else (handed if side == "right_hand" else 1.0 - handed)
    return HandLandmarks(image, world, presence, right)


# -- face (CONTRACT.md's extension: "face", absent or null = not tracked) ---------------------------
def face_to_json(face: FaceLandmarks) -> dict:
    """A face's object: ``image`` 478 ``[x, y, z]``, ``blendshapes`` MediaPipe's 52 names → score,
    ``matrix`` 4 rows of 4 (each left out when the face has none) and ``presence``; 6 decimals."""
    d: dict = {"image": _rows_to_json(face.image)}
    if face.blendshapes is not None:
        d["blendshapes"] = {n: round(float(v), 6) for n, v in zip(F.BLENDSHAPE_NAMES, face.blendshapes)}
    if face.matrix is not None:
        d["matrix"] = _rows_to_json(face.matrix)
    d["presence"] = round(float(face.presence), 6)
    return d


def _finite_array(values, shape: tuple[int, ...], what: str) -> np.ndarray:
    try:
        arr = np.asarray(values, dtype=np.float64)
    except (TypeError, ValueError, OverflowError):
        raise ValueError(f"{what}: expected {' x '.join(map(str, shape))} numbers") from None
    if arr.shape != shape:
        raise ValueError(f"{what}: expected shape {shape}, got {tuple(arr.shape)}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{what}: contains NaN or infinite values")
    return arr


def face_from_json(obj) -> FaceLandmarks | None:
    """A frame line's ``face`` object, or None for null. ValueError (a short reason) for anything
    else that is not a face, checked as strictly as the body's rows: 478 finite ``[x, y, z]``
    within the frame's plausible range; ``blendshapes`` (optional) exactly MediaPipe's 52 names,
    each a score in [0, 1]; ``matrix`` (optional) 4×4 finite; ``presence`` (optional) in [0, 1]."""
    if obj is None:
        return None
    if not isinstance(obj, dict):
        raise ValueError("face: not a JSON object")
    if obj.get("image") is None:
        raise ValueError("face: missing 'image'")
    image = _finite_array(obj["image"], (F.COUNT, 3), "face: image")
    lo, hi = IMAGE_RANGE
    if not np.all((image[:, :2] >= lo) & (image[:, :2] <= hi)):
        raise ValueError(f"face: image: points far outside the frame (x, y beyond [{lo:g}, {hi:g}])")
    scores = None
    bs = obj.get("blendshapes")
    if bs is not None:
        if not isinstance(bs, dict):
            raise ValueError("face: 'blendshapes' must be an object of name: score")
        unknown = [k for k in bs if k not in F.BLENDSHAPE_INDEX]
        if unknown:
            raise ValueError(f"face: blendshapes: unknown name {unknown[0][:40]!r}")
        missing = [n for n in F.BLENDSHAPE_NAMES if n not in bs]
        if missing:
            raise ValueError(f"face: blendshapes: lacks {len(missing)} of the 52 names ({missing[0]}, …)")
        scores = np.empty(F.BLENDSHAPE_COUNT)
        for n, v in bs.items():
            if not isinstance(v, (int, float)) or isinstance(v, bool) or not 0.0 <= v <= 1.0:
                raise ValueError(f"face: blendshapes: {n!r} must be a score in [0, 1]")
            scores[F.BLENDSHAPE_INDEX[n]] = v
    matrix = obj.get("matrix")
    matrix = None if matrix is None else _finite_array(matrix, (4, 4), "face: matrix")
    presence = _score(obj, "presence", "face", 1.0)
    return FaceLandmarks(image, scores, matrix, presence)


def frame_to_json(frame: LandmarkFrame) -> dict:
    d: dict = {"t": round(float(frame.t), 6), "world": _rows_to_json(frame.world)}
    if frame.image is not None:
        d["image"] = _rows_to_json(frame.image)
    for key, hand in zip(HAND_KEYS, (frame.left_hand, frame.right_hand)):
        if hand is not None:
            d[key] = hand_to_json(hand, key)
    face = getattr(frame, "face", None)
    if face is not None:
        d["face"] = face_to_json(face)
    return d


def _parse_frame(obj, line_no: int) -> LandmarkFrame:
    if not isinstance(obj, dict):
        raise ValueError("not a JSON object")
    t = obj.get("t")
    if not isinstance(t, (int, float)) or isinstance(t, bool):
        raise ValueError("missing or non-numeric 't'")
    try:
        t = float(t)              # (an integer past a double's range overflows here)
    except OverflowError:
        raise ValueError("'t' out of range") from None
    if not math.isfinite(t):
        raise ValueError("missing or non-numeric 't'")
    world = obj.get("world", None)
    image = obj.get("image", None)
    w = None if world is None else as_rows(world, what="world")
    im = None if image is None else as_rows(image, what="image")
    if im is not None and not image_plausible(im):
        im = None   # absurd image coordinates (1e200): the frame keeps its world rows, no image rows
    left, right = (hand_from_json(obj.get(k), k) for k in HAND_KEYS)
    return LandmarkFrame(t, w, im, left_hand=left, right_hand=right, face=face_from_json(obj.get("face")))


_TOO_LONG = f"a line longer than {MAX_LINE} characters"


def _loads(line: str):
    """``json.loads`` of a frame line; nesting past the parser's depth is a bad line (ValueError)."""
    try:
        return json.loads(line)
    except RecursionError:
        raise ValueError("nested too deeply") from None


def _parse_header(line: str, path) -> LandmarkHeader:
    try:
        head = json.loads(line)
    except json.JSONDecodeError as exc:
        raise FormatError(f"{path}:1: not a landmark file: the header is not JSON ({exc.msg})") from None
    except RecursionError:
        raise FormatError(f"{path}:1: not a landmark file: the header is not JSON (nested too deeply)") from None
    if not isinstance(head, dict) or head.get("format") != FORMAT:
        raise FormatError(f"{path}:1: not a landmark file: header lacks \"format\": \"{FORMAT}\"")
    if head.get("version") != VERSION:
        raise FormatError(f"{path}:1: unsupported landmark file version {head.get('version')!r}")
    if head.get("skeleton", "blazepose33") != "blazepose33":
        raise FormatError(f"{path}:1: unsupported skeleton {head.get('skeleton')!r}")
    fps = head.get("fps")
    fps = float(fps) if isinstance(fps, (int, float)) and not isinstance(fps, bool) and fps > 0 else None
    size = None if "image_size" not in head else parse_image_size(head["image_size"], f"{path}:1")
    extra = {k: v for k, v in head.items()
             if k not in ("format", "version", "skeleton", "fps", "source", "image_size")}
    src = head.get("source")
    return LandmarkHeader(fps=fps, source=src if isinstance(src, str) else None, extra=extra, image_size=size)


def iter_landmark_file(path: str | os.PathLike, report: ReadReport | None = None
                       ) -> tuple[LandmarkHeader, Iterator[LandmarkFrame]]:
    """Open a landmark file: returns its header and a lazy frame iterator.

    Bad lines (including a ``t`` that goes backwards) are skipped and recorded in ``report``; a
    final line without a newline that does not parse is taken as a crashed journal's truncated
    tail. Raises FormatError for a bad header.
    """
    report = report if report is not None else ReadReport()
    p = Path(path)
    fh = open_regular(p, "r", what="landmark file", encoding="utf-8-sig")
    try:
        first = read_line(fh)
    except UnicodeDecodeError:
        fh.close()
        raise FormatError(f"{path}:1: not a landmark file: not UTF-8 text") from None
    except LineTooLong:
        fh.close()
        raise FormatError(f"{path}:1: not a landmark file: the header is longer than {MAX_LINE} characters") from None
    if not first.strip():
        fh.close()
        raise FormatError(f"{path}: empty file, expected a landmark file header")
    header = _parse_header(first, path)
    size = header.image_size

    def frames() -> Iterator[LandmarkFrame]:
        last_t = -math.inf
        with fh:
            line_no = 1
            while True:
                try:
                    line = read_line(fh)
                except UnicodeDecodeError:
                    report.skipped.append((line_no + 1, "not UTF-8 text; rest of file ignored"))
                    return
                except LineTooLong:
                    line_no += 1
                    report.skipped.append((line_no, _TOO_LONG))
                    continue
                if not line:
                    return
                line_no += 1
                if not line.strip():
                    continue
                try:
                    frame = _parse_frame(_loads(line), line_no)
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
                frame.image_size = size        # (a frame line holds no size: the file's is every frame's)
                yield frame

    return header, frames()


def read_landmark_file_by_lines(path, report: ReadReport | None = None
                                ) -> tuple[LandmarkHeader, list[LandmarkFrame]]:
    """``iter_landmark_file``, all of it."""
    header, it = iter_landmark_file(path, report)
    return header, list(it)


# ---------------------------------------------------------------------------------------------
# Whole-file reading: orjson parses each line and ``_parse_frame`` checks it, as the per-line reader
# does with ``json``. orjson refuses some lines ``json`` reads (NaN and Infinity literals, numbers
# beyond a double's range, lone surrogates); those lines, and any it reads that ``_parse_frame``
# refuses, are judged again exactly as ``iter_landmark_file`` judges them (``json``), so every line
# gets the value or the report it gets from that reader. Where both accept a line they give the
# same values: both round each decimal to the nearest double.


def _fast_frame(line: bytes) -> LandmarkFrame | None:
    """The frame on a journal line, or None where the line needs the per-line reader's verdict."""
    try:
        return _parse_frame(orjson.loads(line), 0)
    except (ValueError, TypeError):                    # orjson.JSONDecodeError is a ValueError
        return None


@dataclass
class HandArrays:
    """One side's hands over a sequence, frames in file order (``HandLandmarks``' fields as arrays).

    found: ``(N,)`` whether the frame has this hand. image: ``(N, 21, 3)`` MediaPipe image points
    (zeros where not found). world: ``(N, 21, 3)`` metres in MediaPipe's hand world frame, NaN where
    the frame has no hand or the hand has image points only. presence: ``(N,)`` 0–1, NaN where not
    found. right_score: ``(N,)`` the probability that it is the subject's right hand, NaN where not
    known.
    """

    found: np.ndarray
    image: np.ndarray
    world: np.ndarray
    presence: np.ndarray
    right_score: np.ndarray

    @classmethod
    def empty(cls, n: int) -> "HandArrays":
        nan = np.full(n, np.nan)
        return cls(np.zeros(n, dtype=bool), np.zeros((n, H.COUNT, 3)), np.full((n, H.COUNT, 3), np.nan),
                   nan, nan.copy())

    @classmethod
    def from_hands(cls, hands: list[HandLandmarks | None]) -> "HandArrays | None":
        """The arrays of one hand per frame (None: not found); None when no frame has a hand."""
        if all(h is None for h in hands):
            return None
        out = cls.empty(len(hands))
        for i, h in enumerate(hands):
            if h is not None:
                out.put(i, h)
        return out

    def put(self, i: int, h: HandLandmarks) -> None:
        self.found[i], self.image[i], self.presence[i] = True, h.image, h.presence
        if h.world is not None:
            self.world[i] = h.world
        if h.right_score is not None:
            self.right_score[i] = h.right_score

    def get(self, i: int) -> HandLandmarks | None:
        """Frame ``i``'s hand (its arrays are views into these), or None."""
        if not self.found[i]:
            return None
        w = self.world[i]
        rs = float(self.right_score[i])
        return HandLandmarks(self.image[i], None if np.isnan(w[0, 0]) else w, float(self.presence[i]),
                             None if math.isnan(rs) else rs)

    def take(self, idx: np.ndarray) -> "HandArrays":
        return HandArrays(self.found[idx], self.image[idx], self.world[idx], self.presence[idx],
                          self.right_score[idx])


@dataclass
class LandmarkArrays:
    """A landmark sequence as arrays, frames in file order (bad lines left out).

    t: ``(N,)`` seconds. world: ``(N, 33, 5)`` MediaPipe world rows (metres, y down), zeros where
    ``tracked`` is False (no person). image: ``(N, 33, 5)`` MediaPipe image rows, zeros where
    ``has_image`` is False; None when the reader was asked not to keep them. left_hand, right_hand:
    the subject's own hands (:class:`HandArrays`), None when no frame has that hand. face: one
    FaceLandmarks or None per frame, None when no frame has a face. image_size: the source
    frame's ``(width, height)`` in pixels (a file's header ``image_size``; frames': the first
    one's that has one), None when unknown.
    """

    t: np.ndarray
    world: np.ndarray
    tracked: np.ndarray
    image: np.ndarray | None
    has_image: np.ndarray
    left_hand: HandArrays | None = None
    right_hand: HandArrays | None = None
    face: list[FaceLandmarks | None] | None = None
    image_size: tuple[int, int] | None = None

    def __len__(self) -> int:
        return len(self.t)

    def hands(self, i: int) -> tuple[HandLandmarks | None, HandLandmarks | None]:
        """Frame ``i``'s (left, right) hands."""
        return tuple(None if a is None else a.get(i) for a in (self.left_hand, self.right_hand))

    def frames(self) -> list[LandmarkFrame]:
        """One LandmarkFrame per frame (rows are views into these arrays)."""
        im, hi, size = self.image, self.has_image, self.image_size
        out = [LandmarkFrame(t, w if tr else None, im[i] if im is not None and hi[i] else None, size)
               for i, (t, w, tr) in enumerate(zip(self.t.tolist(), self.world, self.tracked.tolist()))]
        if self.left_hand is not None or self.right_hand is not None:
            for i, f in enumerate(out):
                f.left_hand, f.right_hand = self.hands(i)
        if self.face is not None:
            for f, face in zip(out, self.face):
                f.face = face
        return out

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
        faces = [getattr(f, "face", None) for f in frames]
        return cls(t, world, tracked, image, has_image,
                   HandArrays.from_hands([getattr(f, "left_hand", None) for f in frames]),
                   HandArrays.from_hands([getattr(f, "right_hand", None) for f in frames]),
                   faces if any(f is not None for f in faces) else None,
                   next((f.image_size for f in frames if f.image_size is not None), None))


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


#: The bulk reader takes the file this much at a time (whole lines), so memory follows the frames
#: kept, not the file's size.
_BLOCK = 8 << 20


class _UseLineReader(Exception):
    """The file needs the per-line reader's treatment (see ``_needs_line_reader``)."""


def read_landmark_arrays(path: str | os.PathLike, report: ReadReport | None = None, *, keep_image: bool = True
                         ) -> tuple[LandmarkHeader, LandmarkArrays]:
    """A whole landmark file as arrays: the frames, values, skipped lines and truncated tail that
    ``iter_landmark_file`` gives, read in blocks of whole lines. Raises FormatError for a bad
    header or a file that is not a regular file."""
    report = report if report is not None else ReadReport()
    with open_regular(path, "rb", what="landmark file") as fh:
        try:
            try:
                first = read_line(fh)
            except LineTooLong:
                raise FormatError(f"{path}:1: not a landmark file: the header is longer than {MAX_LINE} "
                                  "characters") from None
            start = len(codecs.BOM_UTF8) if first.startswith(codecs.BOM_UTF8) else 0
            if _needs_line_reader(first, start):
                raise _UseLineReader
            text = first[start:].decode("utf-8")
            if not text.strip():
                raise FormatError(f"{path}: empty file, expected a landmark file header")
            header = _parse_header(text, path)
            arrays = _read_frames_in_blocks(fh, report, keep_image)
            arrays.image_size = header.image_size
            return header, arrays
        except _UseLineReader:
            pass
        except OSError as exc:
            raise FormatError(f"{path}: cannot read: {exc.strerror}") from None
    header, frames = read_landmark_file_by_lines(path, report)
    return header, LandmarkArrays.from_frames(frames)


def _read_frames_in_blocks(fh, report: ReadReport, keep_image: bool) -> LandmarkArrays:
    """The frames after the header line, ``_BLOCK`` bytes of whole lines at a time."""
    ts, worlds, images, trackeds, has_images, oks = [], [], [], [], [], []
    # Hands, sparse: (index among the frames kept so far, left, right) for frames that have any,
    # so a file without hands costs no hand arrays.
    hands: list[tuple[int, HandLandmarks | None, HandLandmarks | None]] = []
    faces: list[tuple[int, FaceLandmarks]] = []     # the same, for faces
    kept = 0
    skipped = SkipList()
    truncated = False
    line_no = 1              # lines consumed so far (the header's is 1)
    carry = b""              # the unfinished line at the end of the data so far
    skipping = False         # inside a line longer than MAX_LINE: discarded up to its newline
    while True:
        block = fh.read(_BLOCK)
        at_end = not block
        if skipping:
            nl = block.find(b"\n")
            if nl < 0:
                if at_end:
                    break
                continue
            block, skipping, line_no = block[nl + 1:], False, line_no + 1
            data = block
        else:
            data = carry + block
        cut = len(data) if at_end else data.rfind(b"\n") + 1
        part, carry = data[:cut], data[cut:]
        if _needs_line_reader(part, 0):
            raise _UseLineReader
        lines = part.split(b"\n") if part else []
        ends_with_newline = part.endswith(b"\n")
        if ends_with_newline:
            lines.pop()
        n = len(lines)
        t, world = np.zeros(n), np.zeros((n, COUNT, 5))
        image = np.zeros((n if keep_image else 1, COUNT, 5))
        tracked, has_image, ok = np.zeros(n, dtype=bool), np.zeros(n, dtype=bool), np.zeros(n, dtype=bool)
        block_hands: dict[int, tuple] = {}
        block_faces: dict[int, FaceLandmarks] = {}
        for k, raw in enumerate(lines):
            no = line_no + 1 + k
            if len(raw) > MAX_LINE:
                skipped.append((no, _TOO_LONG))
                continue
            frame = _fast_frame(raw)
            if frame is None:
                # The per-line reader's verdict, on the line as it reads it (with its newline).
                has_newline = k < n - 1 or ends_with_newline
                line = (raw + b"\n" if has_newline else raw).decode("utf-8")
                if not line.strip():
                    continue
                try:
                    frame = _parse_frame(_loads(line), no)
                except json.JSONDecodeError as exc:
                    if not has_newline:
                        truncated = True
                    else:
                        skipped.append((no, f"not JSON ({exc.msg})"))
                    continue
                except (ValueError, TypeError) as exc:
                    skipped.append((no, str(exc)))
                    continue
            ok[k], t[k] = True, frame.t
            if frame.world is not None:
                tracked[k], world[k] = True, frame.world
            if frame.image is not None:
                has_image[k] = True
                if keep_image:
                    image[k] = frame.image
            if frame.left_hand is not None or frame.right_hand is not None:
                block_hands[k] = (frame.left_hand, frame.right_hand)
            if frame.face is not None:
                block_faces[k] = frame.face
        line_no += n
        if len(carry) > MAX_LINE:
            skipped.append((line_no + 1, _TOO_LONG))
            carry, skipping = b"", True
        keep = np.flatnonzero(ok)
        if block_hands:
            hands += [(kept + j, *block_hands[k]) for j, k in enumerate(keep.tolist()) if k in block_hands]
        if block_faces:
            faces += [(kept + j, block_faces[k]) for j, k in enumerate(keep.tolist()) if k in block_faces]
        kept += len(keep)
        ts.append(t[keep]), worlds.append(world[keep]), trackeds.append(tracked[keep])
        has_images.append(has_image[keep]), oks.append(line_no + 1 - n + keep)   # file line numbers
        if keep_image:
            images.append(image[keep])
        if at_end:
            break
    report.truncated_tail = report.truncated_tail or truncated
    if not ts:
        return LandmarkArrays.from_frames([])
    t, world = np.concatenate(ts), np.concatenate(worlds)
    tracked, has_image, rows = np.concatenate(trackeds), np.concatenate(has_images), np.concatenate(oks)
    image = np.concatenate(images) if keep_image else None
    del ts, worlds, images
    # A frame whose t is below an earlier kept frame's goes; kept frames never raise that bound,
    # so it is the running maximum over every parsed frame before it.
    before = np.concatenate(([-math.inf], np.maximum.accumulate(t)[:-1])) if len(t) else t
    back = t < before
    for j in np.flatnonzero(back).tolist():
        skipped.append((int(rows[j]), f"'t' goes backwards ({float(t[j])} after {float(before[j])})"))
    report.skipped.extend(sorted(skipped))
    if hasattr(report.skipped, "more"):
        report.skipped.more += skipped.more
    left = right = None
    if hands:
        left, right = HandArrays.empty(len(t)), HandArrays.empty(len(t))
        for i, lh, rh in hands:
            if lh is not None:
                left.put(i, lh)
            if rh is not None:
                right.put(i, rh)
        left = left if left.found.any() else None
        right = right if right.found.any() else None
    face = None
    if faces:
        face = [None] * len(t)
        for i, f in faces:
            face[i] = f
    if back.any():
        keep = ~back
        t, world, tracked, has_image = t[keep], world[keep], tracked[keep], has_image[keep]
        image = image[keep] if keep_image else None
        left = None if left is None else left.take(keep)
        right = None if right is None else right.take(keep)
        if face is not None:
            face = [f for f, k in zip(face, keep.tolist()) if k]
            face = face if any(f is not None for f in face) else None
    return LandmarkArrays(t, world, tracked, image, has_image, left, right, face)


def read_landmark_file(path, report: ReadReport | None = None) -> tuple[LandmarkHeader, list[LandmarkFrame]]:
    """A whole landmark file (bad lines skipped into ``report``, as ``iter_landmark_file``)."""
    header, arrays = read_landmark_arrays(path, report)
    return header, arrays.frames()


def read_mediapipe_json(path, fps: float, report: ReadReport | None = None
                        ) -> tuple[LandmarkHeader, list[LandmarkFrame]]:
    """MediaPipe/tfjs-style ``[frames][33][x, y, z(, visibility)]`` world landmarks (metres, y down)."""
    report = report if report is not None else ReadReport()
    raw = read_bytes(path, MAX_FILE, "JSON landmark array")
    try:
        data = json.loads(raw.decode("utf-8-sig"))
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise FormatError(f"{path}: not JSON ({getattr(exc, 'msg', exc)})") from None
    except RecursionError:
        raise FormatError(f"{path}: not JSON (nested too deeply)") from None
    del raw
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
    with open_regular(path, "rb", what="landmark file") as fh:
        try:
            start = fh.read(64).lstrip()
        except OSError as exc:
            raise FormatError(f"{path}: cannot read: {exc.strerror}") from None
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
    """Appends frames to a ``.landmarks.jsonl`` file, flushed each frame so a crash loses ≤ 1 frame.
    ``append``: add to an existing journal of the same skeleton (see ``JsonlJournal``).

    The header's ``image_size``, where ``header`` lacks one, is the first frame's: a new journal's
    line 1 is written with its first frame (or on close, when none came), since a source's frame
    size is known only once it delivers. Appending frames of another size than an existing
    journal's header states is refused (FormatError, before any of them is written): replayed,
    they would take the file's camera model. A journal without the key takes any frames, as before.
    ``keep_empty`` False: no file at all when no frame came (``JsonlJournal``; ``run --record``).
    """

    MATCH = ("skeleton",)

    def __init__(self, path: str | os.PathLike, header: LandmarkHeader, append: bool = False, *,
                 keep_empty: bool = True):
        super().__init__(path, header.to_json(), append, defer_header=header.image_size is None,
                         keep_empty=keep_empty)
        self._header = header
        end = self.appended_to
        # The size the frames must have (an appended journal's, as stated), and whether checked.
        self._file_size = end.header.get("image_size") if end is not None else None
        self._sized = self._file_size is None

    def write(self, frame: LandmarkFrame) -> None:
        size = frame.image_size
        if self.pending_header is not None and size is not None:
            self.pending_header = dataclasses.replace(self._header, image_size=tuple(size)).to_json()
        if not self._sized and size is not None:
            if list(size) != self._file_size:
                raise FormatError(f"{self.path}: cannot append: its header has image_size {self._file_size}, "
                                  f"this recording's frames are {size[0]} x {size[1]}; record to another file")
            self._sized = True
        self.write_obj(frame_to_json(frame))


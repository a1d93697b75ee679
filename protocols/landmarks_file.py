"""``*.landmarks.jsonl`` (CONTRACT.md) reading and journaling, plus MediaPipe-style JSON arrays.

Rows are stored as written: MediaPipe world frame (metres, y down) and MediaPipe image frame.
"""
from __future__ import annotations

import json
import math
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterator

import numpy as np

from core.landmarks import LandmarkFrame, as_rows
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


def read_landmark_file(path, report: ReadReport | None = None) -> tuple[LandmarkHeader, list[LandmarkFrame]]:
    header, it = iter_landmark_file(path, report)
    return header, list(it)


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


def load_landmarks(path, fps: float | None = None, report: ReadReport | None = None
                   ) -> tuple[LandmarkHeader, list[LandmarkFrame]]:
    """Read any supported landmark input by its content: a landmark journal or a JSON array."""
    p = Path(path)
    try:
        with open(p, "rb") as fh:
            start = fh.read(64).lstrip()
    except OSError as exc:
        raise FormatError(f"{path}: cannot open: {exc.strerror}") from None
    if start.startswith(b"["):
        return read_mediapipe_json(p, fps or 0.0, report)
    return read_landmark_file(p, report)


class LandmarkJournal(JsonlJournal):
    """Appends frames to a ``.landmarks.jsonl`` file, flushed each frame so a crash loses ≤ 1 frame."""

    def __init__(self, path: str | os.PathLike, header: LandmarkHeader):
        super().__init__(path, header.to_json())

    def write(self, frame: LandmarkFrame) -> None:
        self.write_obj(frame_to_json(frame))


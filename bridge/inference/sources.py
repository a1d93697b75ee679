"""Frame sources through OpenCV: ``camera:N``, video files, image files, folders of images.

Each source yields ``(t_seconds, image_bgr)``: ``t`` from the source's own clock (video: the frame's
position in the stream, CAP_PROP_POS_MSEC, else frame index / fps; camera: seconds since opening;
images: index / fps, fps defaulting to 30), non-decreasing; ``image_bgr`` an H×W×3 uint8 array.
"""
from __future__ import annotations

import os
import time
from pathlib import Path
from typing import Iterator

import cv2
import numpy as np

from posebridge.protocols import FormatError

IMAGE_SUFFIXES = (".jpg", ".jpeg", ".png", ".bmp", ".webp", ".tif", ".tiff", ".ppm", ".pgm")
DEFAULT_IMAGE_FPS = 30.0


def source_kind(spec: str) -> str:
    """"camera", "folder", "image" or "video" for a source spec (by name; the file is not opened)."""
    if spec.startswith("camera:"):
        return "camera"
    p = Path(spec)
    if p.is_dir():
        return "folder"
    if p.suffix.lower() in IMAGE_SUFFIXES:
        return "image"
    return "video"


def _read_image(path: Path) -> np.ndarray:
    # imdecode from bytes: cv2.imread cannot open non-ASCII paths on Windows.
    try:
        data = np.fromfile(str(path), dtype=np.uint8)
    except OSError as exc:
        raise FormatError(f"{path}: cannot open: {exc.strerror}") from None
    img = cv2.imdecode(data, cv2.IMREAD_COLOR)
    if img is None:
        raise FormatError(f"{path}: not a readable image")
    return img


def _images(paths: list[Path], fps: float | None) -> Iterator[tuple[float, np.ndarray]]:
    rate = fps or DEFAULT_IMAGE_FPS
    for i, p in enumerate(paths):
        yield i / rate, _read_image(p)


def _video(path: str, fps: float | None) -> Iterator[tuple[float, np.ndarray]]:
    cap = cv2.VideoCapture(path)
    if not cap.isOpened():
        raise FormatError(f"{path}: not a readable video or image")
    try:
        native = cap.get(cv2.CAP_PROP_FPS)
        rate = fps or (native if native and native > 0 and np.isfinite(native) else DEFAULT_IMAGE_FPS)
        i = 0
        last_t = -1.0
        first = True
        while True:
            ok, frame = cap.read()
            if not ok:
                if first:
                    raise FormatError(f"{path}: no decodable frames")
                return
            first = False
            if fps:
                t = i / rate  # an explicit fps overrides the container's clock
            else:
                ms = cap.get(cv2.CAP_PROP_POS_MSEC)
                t = round(ms / 1000.0, 6) if ms and ms > 0 else i / rate
                # POS_MSEC of the first frame(s) can read 0 on some backends: keep t increasing.
                if t <= last_t:
                    t = i / rate if i / rate > last_t else last_t + 1.0 / rate
            last_t = t
            yield t, frame
            i += 1
    finally:
        cap.release()


def _camera(index: int) -> Iterator[tuple[float, np.ndarray]]:
    cap = cv2.VideoCapture(index)
    if not cap.isOpened():
        raise FormatError(f"camera:{index}: cannot open the camera")
    t0 = time.monotonic()
    last_t = -1.0
    try:
        while True:
            ok, frame = cap.read()
            if not ok:
                return
            t = time.monotonic() - t0
            if t <= last_t:
                t = last_t + 1e-6
            last_t = t
            yield t, frame
    finally:
        cap.release()


def open_frame_source(spec: str, fps: float | None = None) -> Iterator[tuple[float, np.ndarray]]:
    """Open ``spec`` and return its frame iterator. Raises FormatError (one line) for unreadable input.

    Errors on opening are raised here, not on the first ``next()``.
    """
    if fps is not None and not (fps > 0):
        raise FormatError(f"fps must be positive, got {fps}")
    kind = source_kind(spec)
    if kind == "camera":
        try:
            index = int(spec.split(":", 1)[1])
        except ValueError:
            raise FormatError(f"{spec}: expected camera:N with N a number") from None
        it = _camera(index)
    elif kind == "folder":
        paths = sorted((p for p in Path(spec).iterdir() if p.suffix.lower() in IMAGE_SUFFIXES),
                       key=lambda p: p.name)
        if not paths:
            raise FormatError(f"{spec}: folder holds no images ({', '.join(IMAGE_SUFFIXES)})")
        it = _images(paths, fps)
    elif kind == "image":
        if not Path(spec).is_file():
            raise FormatError(f"{spec}: no such file")
        it = _images([Path(spec)], fps)
    else:
        if not Path(spec).is_file():
            raise FormatError(f"{spec}: no such file")
        it = _video(spec, fps)
    return _primed(it)


def _primed(it: Iterator) -> Iterator:
    """Run the generator up to its first frame now, so opening errors surface at open time."""
    try:
        first = next(it)
    except StopIteration:
        return iter(())

    def chain():
        yield first
        yield from it

    return chain()


def frame_count(spec: str) -> int | None:
    """Number of frames if cheaply known (video container count, folder size), else None."""
    kind = source_kind(spec)
    if kind == "image":
        return 1
    if kind == "folder":
        return sum(1 for p in Path(spec).iterdir() if p.suffix.lower() in IMAGE_SUFFIXES)
    if kind == "video" and os.path.isfile(spec):
        cap = cv2.VideoCapture(spec)
        n = int(cap.get(cv2.CAP_PROP_FRAME_COUNT)) if cap.isOpened() else 0
        cap.release()
        return n if n > 0 else None
    return None

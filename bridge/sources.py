"""Frame sources for the live pipeline: landmark replays, and cameras/videos/images via inference.

Every source implements :class:`Source`: it hands out ``(t, payload)`` items one at a time and does
no pacing, looping or retrying — the pipeline's capture stage does (``bridge.pipeline`` with the
rules of ``bridge.capture``), the same way for every source, so a test can inject any object with
this interface.
"""
from __future__ import annotations

import logging
import math
import os
from pathlib import Path
from typing import Any, Iterator, Literal, Protocol, runtime_checkable

from posebridge import recordings
from posebridge.core.landmarks import LandmarkFrame
from posebridge.protocols import FormatError
from posebridge.protocols.landmarks_file import ReadReport, load_landmarks
from posebridge.ratelog import RateLog

log = logging.getLogger("posebridge.sources")
_rate = RateLog(log)     # a camera that fails each time it is closed: one line per period

#: The bundled sample replayed when no camera opens (see recordings/NOTICE).
SAMPLE_RECORDING = Path(recordings.__file__).resolve().parent / "sample.landmarks.jsonl"

LANDMARK_SUFFIXES = (".jsonl", ".json")


class SourceUnavailable(Exception):
    """The source cannot be opened (yet): no such camera, no inference backend, …"""


class Source(Protocol):
    """What the capture stage reads.

    ``name``: the spec it was made from (``camera:0``, a path); logs and errors lead with it.
    ``kind``: ``"landmarks"`` — payloads are :class:`~core.landmarks.LandmarkFrame` (MediaPipe
    world/image frames); ``"images"`` — BGR ``uint8`` images, for the pipeline's estimator.
    ``live``: True for cameras — a failure or the end of the stream means *retry with back-off*,
    and ``t`` is replaced by the pipeline's wall clock; False for files — the end means stop (or
    loop), a failure to open ends the run.
    ``paced``: True when the pipeline must release items at ``t / speed`` of real time (files);
    False when the device paces itself (cameras).
    ``fps``: the source's frame rate (frames per second) when it states one, else None; read
    once, when the pipeline is built: its interval spaces a loop's first frame after the last one
    until the file's own spacing is seen, and it is the rate of untracked frames while a live
    source is away (unless ``out_fps`` is set).
    """

    name: str
    kind: Literal["landmarks", "images"]
    live: bool
    paced: bool
    fps: float | None

    def open(self) -> None:
        """Acquire the device/file; raises (:class:`SourceUnavailable` or any exception) when it
        cannot. Called again after a failure or, with ``--loop``, at the end of a file."""

    def read(self) -> tuple[float, Any] | None:
        """The next ``(t, payload)``: ``t`` seconds on the source's own clock; None at the end of
        the stream. May raise (a camera unplugged)."""

    def close(self) -> None:
        """Release the device/file; safe to call when not open."""


@runtime_checkable
class ReadsFile(Protocol):
    """A source that parsed a file up front and kept a :class:`ReadReport` of the lines it
    skipped (counted once as ``skipped_lines``)."""

    report: ReadReport


def is_camera(spec: str) -> bool:
    return spec.startswith("camera:")


def is_landmark_file(spec: str) -> bool:
    return spec.lower().endswith(LANDMARK_SUFFIXES)


def fps_from_times(t: list[float]) -> float | None:
    """Frames per second that timestamps ``t`` (seconds, non-decreasing) show: 1 / the median
    interval between successive frames. The median, because a camera recording has gaps (the
    camera away, frames a busy stage dropped) and jitter that a mean would take in. Repeated
    times (a clock that stalled) are left out; None when fewer than two distinct times remain.
    Rounded to 0.01 fps: files store t to the microsecond, which moves 1/30 s by 3e-5 relative
    (30.0003 fps), a precision no rate needs."""
    steps = [b - a for a, b in zip(t, t[1:]) if b > a]
    if not steps:
        return None
    steps.sort()
    mid = len(steps) // 2
    median = steps[mid] if len(steps) % 2 else 0.5 * (steps[mid - 1] + steps[mid])
    return round(1.0 / median, 2)


class LandmarkReplay:
    """A landmark file (``*.landmarks.jsonl`` or a MediaPipe-style JSON array) replayed frame by frame.

    The file is read once, on the first ``open()`` (bad lines are logged and counted in
    ``report``); later ``open()`` calls rewind for ``--loop``. ``fps`` is the file's header rate,
    else the ``fps`` given (required for JSON arrays, which carry no timing), else the rate its
    timestamps show (recordings of videos and cameras carry no header rate); None only for a
    file of one frame.
    """

    kind: Literal["landmarks"] = "landmarks"
    live = False
    paced = True

    def __init__(self, path: str | os.PathLike, fps: float | None = None):
        self.path = Path(path)
        self.name = str(path)
        self._fps_arg = fps
        self.fps: float | None = fps
        self.report = ReadReport()
        self.frames: list[LandmarkFrame] | None = None
        self._pos = 0

    def load(self) -> list[LandmarkFrame]:
        """Read the file now; raises FormatError (one line) for unreadable input."""
        if self.frames is None:
            header, frames = load_landmarks(self.path, self._fps_arg, self.report)
            for line in self.report.lines(self.path, limit=20):   # then one line with the count
                log.warning("%s", line)
            if not frames:
                raise FormatError(f"{self.path}: no frames to replay")
            self.frames = frames
            self.fps = header.fps or self._fps_arg or fps_from_times([f.t for f in frames])
        return self.frames

    @property
    def duration(self) -> float:
        """Seconds from the first frame to one frame interval past the last (a loop's period)."""
        f = self.load()
        step = 1.0 / self.fps if self.fps else (f[-1].t - f[0].t) / max(len(f) - 1, 1)
        return f[-1].t - f[0].t + step

    def open(self) -> None:
        self.load()
        self._pos = 0

    def read(self) -> tuple[float, LandmarkFrame] | None:
        assert self.frames is not None, "open() first"
        if self._pos >= len(self.frames):
            return None
        f = self.frames[self._pos]
        self._pos += 1
        return f.t, f

    def close(self) -> None:
        pass


class ImageSource:
    """A camera (``camera:N``), video file, image file or image folder, decoded by the inference
    package's ``bridge.inference.sources.open_frame_source(spec, fps)`` into ``(t, image_bgr)``."""

    kind: Literal["images"] = "images"

    def __init__(self, spec: str, fps: float | None = None):
        self.name = spec
        self.fps = fps
        self.live = is_camera(spec)
        self.paced = not self.live
        self._it: Iterator | None = None

    def open(self) -> None:
        self.close()
        try:
            # Here, not at the top: OpenCV loads only when images are read.
            from posebridge.inference import sources as frames
        except ImportError as exc:
            raise SourceUnavailable(f"cannot read {self.name}: video/camera input is not available in this "
                                    f"install (posebridge.inference.sources: {exc})") from None
        self._it = iter(frames.open_frame_source(self.name, self.fps))

    def read(self) -> tuple[float, Any] | None:
        if self._it is None:
            raise SourceUnavailable(f"{self.name} is not open")
        item = next(self._it, None)
        if item is None:
            return None
        t, image = item
        return float(t), image

    def close(self) -> None:
        it, self._it = self._it, None
        close = getattr(it, "close", None)     # a generator's; a plain iterator has none
        if close is not None:
            try:
                close()
            except Exception as exc:  # a device that fails while closing is already gone
                _rate.warn("close", "%s: closing failed (%s); released anyway", self.name, exc)


def video_rate(spec: str) -> float | None:
    """A video file's own frame rate (its container's), or None for anything else or when it
    states none."""
    if is_camera(spec) or is_landmark_file(spec):
        return None
    try:
        import cv2

        from posebridge.inference.sources import source_kind
    except ImportError:         # no inference package or OpenCV in this install
        return None
    try:
        if source_kind(spec) != "video":
            return None
        cap = cv2.VideoCapture(spec)
        try:
            native = cap.get(cv2.CAP_PROP_FPS)
        finally:
            cap.release()
    except (OSError, ValueError, cv2.error):   # a path the OS refuses, a file OpenCV cannot open
        return None
    return float(native) if native and native > 0 and math.isfinite(native) else None


def load_estimator(mode: str | None, threads: int | None, provider: str | None, smooth: bool,
                   hands: bool = True, face: bool = True):
    """``bridge.inference.PoseEstimator`` built with the given options (those left None use its
    defaults; ``hands``, ``face``: track the hands, the face too). Raises SourceUnavailable with the reason when
    inference cannot run here."""
    try:
        from posebridge.inference import PoseEstimator
    except ImportError as exc:
        raise SourceUnavailable(f"pose inference is not available in this install ({exc})") from None
    kw = {k: v for k, v in (("mode", mode), ("threads", threads), ("provider", provider)) if v is not None}
    if not hands:
        kw["hands"] = False     # (PoseEstimator tracks the hands by default)
    if not face:
        kw["face"] = False      # (and the face)
    try:
        return PoseEstimator(smooth=smooth, **kw)
    except Exception as exc:  # missing models, a bad provider name, onnxruntime failing to load
        raise SourceUnavailable(f"pose inference cannot start: {exc}") from None


def probe_camera(index: int = 0, fps: float | None = None) -> tuple[bool, str]:
    """Whether ``camera:index`` opens and delivers a frame; (ok, reason when not)."""
    src = ImageSource(f"camera:{index}", fps)
    try:
        src.open()
        item = src.read()
        if item is None:
            return False, f"camera {index} gave no frame"
        return True, ""
    except Exception as exc:  # any backend failure means "no camera" for the default choice
        return False, str(exc) or type(exc).__name__
    finally:
        src.close()

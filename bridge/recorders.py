"""``run --record PATH`` sinks, chosen by suffix (CONTRACT.md).

- ``.landmarks.jsonl``: the landmark frames the solver consumed (MediaPipe world/image frames),
  appended and flushed per frame by :class:`protocols.landmarks_file.LandmarkJournal`.
- ``.pose.jsonl``: every solved pose (VRM1 normalized), flushed per frame by
  :class:`protocols.pose_file.PoseJournal`. ``kill -9`` loses at most the frame in flight.
- ``.vrma`` / ``.vrm``: poses kept in memory and written on stop through a temporary file and a
  rename, so the path holds either nothing or a complete file. The writers
  (``protocols.vrma.write_vrma``, ``protocols.vrm_bake.write_baked_vrm``) are imported when the
  recorder is created, so a missing writer is reported before the run starts, not at its end.
"""
from __future__ import annotations

import importlib
import os
from pathlib import Path
from typing import Callable

from core.landmarks import LandmarkFrame
from core.pose import Pose
from core.skeleton import Skeleton
from protocols import FormatError
from protocols.landmarks_file import LandmarkHeader, LandmarkJournal
from protocols.pose_file import PoseHeader, PoseJournal

SUFFIXES = (".landmarks.jsonl", ".pose.jsonl", ".vrma", ".vrm", ".bvh")


class RecorderError(FormatError):
    """A ``--record`` path that cannot be recorded; one line for the user."""


def kind_of(path: str | os.PathLike) -> str:
    name = str(path).lower()
    for s in SUFFIXES:
        if name.endswith(s):
            return s
    raise RecorderError(f"cannot record {path}: the name must end in {', '.join(SUFFIXES)}")


class _JournalRecorder:
    """A journal (landmark or pose) written and flushed frame by frame."""

    wants_landmarks = False

    def __init__(self, path: str | os.PathLike, journal):
        self.path = Path(path)
        try:
            self._j = journal(self.path)
        except OSError as exc:
            raise RecorderError(f"cannot record {path}: {exc.strerror or exc}") from None
        self.frames = 0

    def write_landmarks(self, frame: LandmarkFrame) -> None:
        pass

    def write_pose(self, pose: Pose) -> None:
        pass

    def close(self) -> None:
        self._j.close()


class LandmarkRecorder(_JournalRecorder):
    wants_landmarks = True

    def __init__(self, path: str | os.PathLike, header: LandmarkHeader):
        super().__init__(path, lambda p: LandmarkJournal(p, header))

    def write_landmarks(self, frame: LandmarkFrame) -> None:
        self._j.write(frame)
        self.frames += 1


class PoseRecorder(_JournalRecorder):
    def __init__(self, path: str | os.PathLike, header: PoseHeader):
        super().__init__(path, lambda p: PoseJournal(p, header))

    def write_pose(self, pose: Pose) -> None:
        self._j.write(pose)
        self.frames += 1


def _writer(module: str, name: str, what: str) -> Callable:
    try:
        return getattr(importlib.import_module(module), name)
    except (ImportError, AttributeError):
        raise RecorderError(f"cannot record {what}: this install has no {module}.{name} "
                            f"(record a .pose.jsonl and convert it later)") from None


class AnimationRecorder:
    """Collects poses and writes them on :meth:`close` with ``write(tmp_path, poses)``, then renames.

    Nothing is written for a run that solved no frame (a file with no frames is no animation).
    """

    wants_landmarks = False

    def __init__(self, path: str | os.PathLike, write: Callable[[Path, list[Pose]], None]):
        self.path = Path(path)
        self._write = write
        self.poses: list[Pose] = []
        parent = self.path.parent
        if not parent.is_dir():
            raise RecorderError(f"cannot record {path}: no folder {parent}")
        if not os.access(parent, os.W_OK):
            raise RecorderError(f"cannot record {path}: {parent} is not writable")

    def write_landmarks(self, frame: LandmarkFrame) -> None:
        pass

    def write_pose(self, pose: Pose) -> None:
        self.poses.append(pose)

    def close(self) -> None:
        if not self.poses:
            return
        # Same folder (same filesystem: the rename is atomic), same suffix (writers may check it).
        tmp = self.path.with_name(f".{self.path.stem}.partial-{os.getpid()}{self.path.suffix}")
        try:
            self._write(tmp, self.poses)
            os.replace(tmp, self.path)
        finally:
            if tmp.exists():
                tmp.unlink()


def make_recorders(paths: list[str], *, skeleton: Skeleton, avatar, avatar_label: str, mirror: bool,
                   source: str, fps: float | None) -> list:
    """One recorder per path; raises RecorderError (one line) for a path that cannot be recorded.

    ``avatar`` is the loaded ``protocols.vrm.Avatar`` the ``.vrm`` is baked into (required for
    ``.vrm``); ``skeleton`` the rest skeleton the ``.vrma`` uses.
    """
    seen = set()
    for p in paths:
        kind_of(p)
        key = os.path.abspath(p)
        if key in seen:
            raise RecorderError(f"cannot record {p} twice")
        seen.add(key)
    out = []
    try:
        for p in paths:
            kind = kind_of(p)
            if kind == ".landmarks.jsonl":
                out.append(LandmarkRecorder(p, LandmarkHeader(fps=fps, source=source)))
            elif kind == ".pose.jsonl":
                out.append(PoseRecorder(p, PoseHeader(mirror=mirror, avatar=avatar_label)))
            elif kind == ".vrma":
                write_vrma = _writer("protocols.vrma", "write_vrma", p)
                out.append(AnimationRecorder(p, lambda tmp, poses, w=write_vrma: w(tmp, poses, skeleton)))
            elif kind == ".bvh":
                write_bvh = _writer("protocols.bvh", "write_bvh", p)
                out.append(AnimationRecorder(p, lambda tmp, poses, w=write_bvh: w(tmp, poses, skeleton)))
            else:
                if avatar is None:
                    raise RecorderError(f"cannot record {p}: a baked .vrm needs --avatar FILE.vrm "
                                        f"(or the bundled mannequin, which this install lacks)")
                bake = _writer("protocols.vrm_bake", "write_baked_vrm", p)
                out.append(AnimationRecorder(p, lambda tmp, poses, w=bake: w(tmp, avatar, poses)))
    except RecorderError:
        for r in out:
            r.close()
        raise
    except OSError as exc:
        for r in out:
            r.close()
        raise RecorderError(f"cannot record {exc.filename or paths}: {exc.strerror or exc}") from None
    return out

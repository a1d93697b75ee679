"""``run --record PATH`` sinks, chosen by suffix (CONTRACT.md).

- ``.landmarks.jsonl``: the landmark frames the solver consumed (MediaPipe world/image frames),
  appended and flushed per frame by :class:`protocols.landmarks_file.LandmarkJournal`. A new one
  is created with its first frame (its header holds that frame's size): a run stopped, killed or
  crashed before any frame leaves no file (and a file ``--overwrite`` would replace as it was).
- ``.pose.jsonl``: every solved pose (VRM1 normalized), flushed per frame by
  :class:`protocols.pose_file.PoseJournal`. ``kill -9`` loses at most the frame in flight.
  With ``append``, both add to an existing journal: the new frames' ``t`` continue one frame
  interval after its last frame (readers skip frames whose ``t`` goes backwards).
- ``.vrma`` / ``.vrm`` / ``.bvh``: poses kept in memory and written once, on stop, by writers that
  write atomically (``protocols.files.write_atomic``: a temporary file and a rename, the path holds
  either its old content or the complete new file): ``protocols.vrma.write_vrma``,
  ``protocols.vrm_bake.write_baked_vrm``, ``protocols.bvh.write_bvh``.

Whether a path may be recorded to at all (an existing file, an input) is the command's check
(``bridge.errors.check_output``); recorders replace or append as they are told.
"""
from __future__ import annotations

import dataclasses
import os
from pathlib import Path
from typing import Callable

from posebridge.core.landmarks import LandmarkFrame
from posebridge.core.pose import Pose
from posebridge.core.skeleton import Skeleton
from posebridge.protocols import FormatError, UserError
from posebridge.protocols.bvh import write_bvh
from posebridge.protocols.landmarks_file import LandmarkHeader, LandmarkJournal
from posebridge.protocols.pose_file import PoseHeader, PoseJournal
from posebridge.protocols.vrm_bake import check_bakeable, write_baked_vrm
from posebridge.protocols.vrma import write_vrma

SUFFIXES = (".landmarks.jsonl", ".pose.jsonl", ".vrma", ".vrm", ".bvh")


class RecorderError(UserError):
    """A ``--record`` path that cannot be recorded (a folder not writable, a journal of another
    kind to append to, …); one line for the user."""


def pose_header(*, mirror: bool, avatar_label: str) -> PoseHeader:
    """The header every pose stream of a run starts with: a ``.pose.jsonl`` recording's line 1 and
    the WebSocket hello (which adds the run's live facts to it)."""
    return PoseHeader(mirror=mirror, avatar=avatar_label)


def kind_of(path: str | os.PathLike) -> str:
    name = str(path).lower()
    for s in SUFFIXES:
        if name.endswith(s):
            return s
    raise RecorderError(f"cannot record {path}: the name must end in {', '.join(SUFFIXES)}")


class _JournalRecorder:
    """A journal (landmark or pose) written and flushed frame by frame.

    ``step``: seconds between frames, the gap left after an existing journal's last frame when
    appending to it."""

    wants_landmarks = False

    def __init__(self, path: str | os.PathLike, journal, step: float):
        self.path = Path(path)
        try:
            self._j = journal(self.path)
        except OSError as exc:
            raise RecorderError(f"cannot record {path}: {exc.strerror or exc}") from None
        except FormatError as exc:       # appending to a journal of another kind, avatar, …
            raise RecorderError(str(exc)) from None
        self.frames = 0
        end = self._j.appended_to
        self.appended = end is not None      # frames go after an existing journal's
        last_t = end.last.get("t") if end is not None and end.last is not None else None
        # The first new frame lands one step after the journal's last; later ones keep their spacing.
        self._resume = float(last_t) + step if isinstance(last_t, (int, float)) and not isinstance(last_t, bool) \
            else None
        self._offset: float | None = None

    def _t(self, t: float) -> float:
        """``t`` on the journal's clock (shifted only when appending)."""
        if self._resume is None:
            return t
        if self._offset is None:
            self._offset = self._resume - t
        return t + self._offset

    def write_landmarks(self, frame: LandmarkFrame) -> None:
        pass

    def write_pose(self, pose: Pose) -> None:
        pass

    @property
    def written(self) -> bool:
        """Whether the recording's file is there: created, replaced or appended to."""
        return self._j.opened

    def close(self) -> None:
        self._j.close()


class LandmarkRecorder(_JournalRecorder):
    wants_landmarks = True

    def __init__(self, path: str | os.PathLike, header: LandmarkHeader, append: bool = False, step: float = 1 / 30):
        super().__init__(path, lambda p: LandmarkJournal(p, header, append, keep_empty=False), step)

    def write_landmarks(self, frame: LandmarkFrame) -> None:
        if self._resume is not None:
            frame = dataclasses.replace(frame, t=self._t(frame.t))   # a copy: others share it
        self._j.write(frame)
        self.frames += 1


class PoseRecorder(_JournalRecorder):
    def __init__(self, path: str | os.PathLike, header: PoseHeader, append: bool = False, step: float = 1 / 30):
        super().__init__(path, lambda p: PoseJournal(p, header, append), step)

    def write_pose(self, pose: Pose) -> None:
        if self._resume is not None:
            pose = dataclasses.replace(pose, t=self._t(pose.t))
        self._j.write(pose)
        self.frames += 1


class AnimationRecorder:
    """Collects poses and writes them on :meth:`close` with ``write(path, poses)``, a writer that
    writes atomically itself (``protocols.files.write_atomic``), so the file is written once.

    Nothing is written for a run that solved no frame (a file with no frames is no animation).
    """

    wants_landmarks = False
    appended = False

    def __init__(self, path: str | os.PathLike, write: Callable[[Path, list[Pose]], None]):
        self.path = Path(path)
        self._write = write
        self.poses: list[Pose] = []
        self.written = False   # whether close() wrote the file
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
        poses, self.poses = self.poses, []     # written once, even if close() is called again
        if poses:
            self._write(self.path, poses)
            self.written = True


def make_recorders(paths: list[str], *, skeleton: Skeleton, avatar, avatar_label: str, mirror: bool,
                   source: str, fps: float | None, append: bool = False) -> list:
    """One recorder per path; raises RecorderError (one line) for a path that cannot be recorded.

    ``avatar`` is the loaded ``protocols.vrm.Avatar`` the ``.vrm`` is baked into (required for
    ``.vrm``); ``skeleton`` the rest skeleton the ``.vrma`` uses. ``append``: journals add to an
    existing file (``fps``, else 30, spaces the first new frame from its last); other files are
    replaced.
    """
    seen = set()
    for p in paths:
        kind_of(p)
        key = os.path.abspath(p)
        if key in seen:
            raise RecorderError(f"cannot record {p} twice")
        seen.add(key)
    step = 1.0 / (fps or 30.0)
    made: dict[str, object] = {}
    # Files written on stop first (creating them touches no file), journals last: a path that
    # cannot be recorded is refused before any journal is opened (and an existing one replaced).
    order = sorted(paths, key=lambda p: kind_of(p) in (".landmarks.jsonl", ".pose.jsonl"))
    try:
        for p in order:
            kind = kind_of(p)
            if kind == ".landmarks.jsonl":
                made[p] = LandmarkRecorder(p, LandmarkHeader(fps=fps, source=source), append, step)
            elif kind == ".pose.jsonl":
                made[p] = PoseRecorder(p, pose_header(mirror=mirror, avatar_label=avatar_label), append, step)
            elif kind == ".vrma":
                made[p] = AnimationRecorder(p, lambda path, poses: write_vrma(path, poses, skeleton))
            elif kind == ".bvh":
                made[p] = AnimationRecorder(p, lambda path, poses: write_bvh(path, poses, skeleton))
            else:
                if avatar is None:
                    raise RecorderError(f"cannot record {p}: a baked .vrm needs --avatar FILE.vrm "
                                        f"(or the bundled mannequin, which this install lacks)")
                try:
                    check_bakeable(avatar)   # now, not at stop: a refused avatar must not cost a session
                except FormatError as exc:
                    raise RecorderError(f"cannot record {p}: {exc}") from None
                made[p] = AnimationRecorder(p, lambda path, poses: write_baked_vrm(path, avatar, poses))
    except RecorderError:
        for r in made.values():
            r.close()
        raise
    except OSError as exc:
        for r in made.values():
            r.close()
        raise RecorderError(f"cannot record {exc.filename or paths}: {exc.strerror or exc}") from None
    return [made[p] for p in paths]

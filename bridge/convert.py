"""``posebridge convert INPUT -o OUTPUT``: landmarks, poses and animation files, by suffix.

INPUT: a ``*.landmarks.jsonl``, a MediaPipe-style JSON array (with ``--fps``), a ``*.pose.jsonl``
(to rebuild a recording, e.g. after a crash), or a video / image / folder of images (inference).
OUTPUT: ``.landmarks.jsonl``, ``.pose.jsonl``, ``.vrma``, ``.vrm`` (the ``--avatar`` model, default the
bundled mannequin, with the motion baked in), ``.bvh``.

The output is written once, atomically: it holds its old content (or does not exist) until the
complete new file replaces it. An existing output needs ``--overwrite``; an output that is an
input (INPUT, ``--avatar``) is refused. Progress shows on a terminal (:mod:`bridge.progress`);
Ctrl+C leaves nothing under the output's name and exits 130 — but for a ``camera:N``, which has no
end, it ends the capture and the frames so far are converted.
"""
from __future__ import annotations

import argparse
import contextlib
import signal
import sys
import threading
from dataclasses import dataclass
from pathlib import Path
from typing import Iterator

import numpy as np

from posebridge.avatars import resolve
from posebridge.errors import INTERRUPTED_EXIT, UserError, check_output
from posebridge.progress import Progress
from posebridge.config import WORLD_SETTINGS, add_flags
from posebridge.solving import (FacePoses, face_config, face_rows, face_tracks, hand_rows, hands_config, image_rows,
                                world_config)
from posebridge.core.landmarks import LandmarkFrame
from posebridge.core.pose import Pose
from posebridge.core.skeleton import Skeleton
from posebridge.core.solver import SMOOTHING_MODES, Solver, SolverConfig
from posebridge.protocols.files import atomic_path
from posebridge.protocols.landmarks_file import (LandmarkArrays, LandmarkHeader, LandmarkJournal, ReadReport,
                                      load_landmark_arrays)
from posebridge.protocols.pose_file import PoseHeader, PoseJournal, read_pose_file, write_pose_file

OUTPUTS = (".landmarks.jsonl", ".pose.jsonl", ".vrma", ".vrm", ".bvh")
LANDMARK_INPUTS = (".landmarks.jsonl", ".jsonl", ".json")
MAX_WARNINGS = 20


def add_convert_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("input", help="landmark file, JSON landmark array, pose file, video, image or image folder")
    p.add_argument("-o", "--output", required=True, help="output file: " + ", ".join(OUTPUTS))
    p.add_argument("--overwrite", action="store_true", help="replace OUTPUT if it exists")
    p.add_argument("--avatar", help="VRM 0.x/1.0 avatar whose skeleton to solve for (and, for .vrm output, the model"
                                    " the motion is baked into; default: the bundled mannequin)")
    p.add_argument("--mirror", action="store_true", help="make the avatar the person's mirror image")
    p.add_argument("--smoothing", metavar="{offline,live,off}",
                   help="offline: the whole clip smoothed forward and backward (default); live: the causal "
                        "filter of posebridge run; off: none")
    # The settings convert shares with run, as run's table declares them (with their defaults).
    add_flags(p, ("no_smoothing", "smoothing_lag", "smoothing_strength"), layered=False)
    p.add_argument("--no-grounding", action="store_true", help="keep the hips at rest height instead of on the feet")
    add_flags(p, WORLD_SETTINGS, layered=False)
    p.add_argument("--fps", type=float, help="frame rate of a JSON landmark array or image folder; resampling rate for .vrma/.vrm")
    p.add_argument("--tolerance", type=float, metavar="DEG", help="keyframe reduction bound for .vrma/.vrm, degrees")
    p.add_argument("--mode", choices=("image", "video"), default="video", help="inference mode for video input")
    p.add_argument("--provider", default="cpu", metavar="NAME",
                   help="onnxruntime execution provider for video input: cpu (default), cuda, tensorrt, coreml, "
                        "directml, openvino (those the installed onnxruntime has)")
    add_flags(p, ("threads",), layered=False)
    p.add_argument("--no-hands", action="store_true",
                   help="no hand tracking for video and image input: faster, the fingers keep their rest pose")
    p.add_argument("--no-face", action="store_true",
                   help="no face tracking for video and image input, and a landmark file's faces unused: "
                        "no expressions or gaze")


def solver_config(args: argparse.Namespace) -> SolverConfig:
    """The solver settings of a conversion; UserError (one line) for bad smoothing values.

    Smoothing defaults to "offline" for every input: a file is a whole clip, so each frame can be
    smoothed with the frames after it too."""
    mode = args.smoothing
    if args.no_smoothing:
        if mode not in (None, "off"):
            raise UserError(f"--no-smoothing contradicts --smoothing {mode}; give one of them")
        mode = "off"
    mode = "offline" if mode is None else mode
    if mode not in SMOOTHING_MODES:
        raise UserError(f"--smoothing {mode!r}: choose {', '.join(SMOOTHING_MODES)}")
    try:
        return SolverConfig(mirror=args.mirror, smoothing=mode, smoothing_lag=args.smoothing_lag,
                            smoothing_strength=args.smoothing_strength, grounding=not args.no_grounding,
                            **world_config(args), **hands_config(not getattr(args, "no_hands", False)))
    except ValueError as exc:
        raise UserError(str(exc)) from None


def _suffix(path: str, choices: tuple[str, ...]) -> str | None:
    low = path.lower()
    return next((s for s in choices if low.endswith(s)), None)


def _warn(report: ReadReport, path: str) -> None:
    lines = report.lines(path)
    for line in lines[:MAX_WARNINGS]:
        print(f"posebridge: warning: {line}", file=sys.stderr)
    if len(lines) > MAX_WARNINGS:
        print(f"posebridge: warning: {len(lines) - MAX_WARNINGS} more skipped lines in {path}", file=sys.stderr)


def open_inference(input: str, mode: str = "video", fps: float | None = None, threads: int | None = None,
                   provider: str = "cpu", smooth: bool = True, estimators: "EstimatorCache | None" = None,
                   hands: bool = True, face: bool = True
                   ) -> tuple[LandmarkHeader, Iterator[LandmarkFrame], int | None]:
    """Pose inference over a video, image, folder of images or ``camera:N``.

    Returns the landmark file header (``fps``: ``fps`` if given, else the video's own rate, else
    the image folder rate), an iterator of LandmarkFrames (MediaPipe world/image frames, ``t`` in
    seconds of the source; ``world`` None where no person was found; the hands, with ``hands``, and
    the face, with ``face``, where they were found) that runs the estimator
    frame by frame and closes it at its end, and the number of frames if known. ``smooth``: the
    estimator's own landmark filter. ``estimators``: where a built estimator is kept for the next
    input (a batch worker's; reset here, not closed); None: one is built for this input and closed
    at its end. Raises UserError (one line) when the input or the models cannot be opened.
    """
    try:
        from posebridge.inference import PoseEstimator, sources
        from posebridge.inference.models import ModelsUnavailable
    except ImportError as exc:  # pragma: no cover - only without the inference package
        raise UserError(f"pose inference is not available: {exc}") from None
    images = sources.open_frame_source(input, fps)   # FormatError (a UserError) for what it cannot open
    kind = sources.source_kind(input)
    if mode == "video" and kind == "image":
        mode = "image"  # one still: nothing to track
    try:
        # (PoseEstimator tracks the hands and the face by default)
        off = {**({} if hands else {"hands": False}), **face_config(face)}
        est = (estimators.get(mode, smooth) if estimators is not None
               else PoseEstimator(mode=mode, threads=threads, provider=provider, smooth=smooth, **off))
    except (ModelsUnavailable, ValueError) as exc:
        raise UserError(str(exc)) from None
    header_fps = fps
    if header_fps is None and kind == "video":
        import cv2

        cap = cv2.VideoCapture(input)
        native = cap.get(cv2.CAP_PROP_FPS)
        cap.release()
        header_fps = float(native) if native and native > 0 else None
    elif header_fps is None and kind == "folder":
        header_fps = sources.DEFAULT_IMAGE_FPS
    header = LandmarkHeader(fps=header_fps, source=Path(input).name if kind != "camera" else input,
                            extra={"producer": f"posebridge BlazePose GHUM 3D full (onnxruntime), {mode} mode",
                                   "parts": ["pose"] + (["hands"] if hands else []) + (["face"] if face else [])})

    def frames() -> Iterator[LandmarkFrame]:
        try:
            for t, img in images:
                yield est.process(img, t)
        finally:
            if estimators is None:
                est.close()

    return header, frames(), sources.frame_count(input)


class EstimatorCache:
    """Pose estimators built once and reused for input after input (a batch worker's): one per
    (mode, smooth), each reset to a first frame when handed out. ``threads``: intra-op threads of
    each onnxruntime session (a worker of a pool of N takes 1)."""

    def __init__(self, threads: int | None = None, provider: str = "cpu", hands: bool = True, face: bool = True):
        self.threads, self.provider, self.hands, self.face = threads, provider, hands, face
        self._built: dict[tuple[str, bool], object] = {}

    def get(self, mode: str, smooth: bool):
        from posebridge.inference import PoseEstimator
        est = self._built.get((mode, smooth))
        if est is None:
            off = {**({} if self.hands else {"hands": False}), **face_config(self.face)}
            est = self._built[(mode, smooth)] = PoseEstimator(mode=mode, threads=self.threads,
                                                              provider=self.provider, smooth=smooth, **off)
        est.reset()
        return est

    def close(self) -> None:
        for est in self._built.values():
            est.close()
        self._built.clear()


def write_poses(path: str, poses: list[Pose], skel: Skeleton, avatar, header: PoseHeader,
                fps: float | None = None, tolerance: float | None = None) -> None:
    """Write solved poses to any pose-level output by its suffix."""
    try:
        _write_poses(path, poses, skel, avatar, header, fps, tolerance)
    except OSError as exc:
        raise UserError(f"cannot write {path}: {exc.strerror or exc}") from None


def _write_poses(path: str, poses: list[Pose], skel: Skeleton, avatar, header: PoseHeader,
                 fps: float | None, tolerance: float | None) -> None:
    kind = _suffix(path, OUTPUTS)
    # .vrma, .vrm and .bvh writers write atomically themselves; the pose file is written here so.
    if kind == ".pose.jsonl":
        with atomic_path(path) as tmp, PoseJournal(tmp, header) as j:
            for p in poses:
                j.write(p)
    elif kind == ".vrma":
        from posebridge.protocols.vrma import write_vrma
        write_vrma(path, poses, skel, fps=fps, tolerance_deg=tolerance)
    elif kind == ".vrm":
        if avatar is None:
            raise UserError(".vrm output needs --avatar FILE.vrm (the model to bake the motion into)")
        from posebridge.protocols.vrm_bake import write_baked_vrm
        write_baked_vrm(path, avatar, poses, fps=fps)
    elif kind == ".bvh":
        from posebridge.protocols.bvh import write_bvh
        write_bvh(path, poses, skel, fps=fps)
    else:
        raise UserError(f"{path}: unknown output type; use one of {', '.join(OUTPUTS)}")


def write_solved(path: str, t, tracked, local, hips, skel: Skeleton, avatar, header: PoseHeader,
                 fps: float | None = None, tolerance: float | None = None, expressions: list | None = None,
                 look_at=None) -> None:
    """Write a solved sequence, as ``Solver.solve_rows`` returns it (times ``(N,)`` s, tracked,
    local rotations ``(N, B, 4)`` of ``skel``'s bones, hips ``(N, 3)`` m), with the face's
    ``expressions`` (per frame a dict or None) and ``look_at`` (``(N, 2)`` degrees, NaN rows: none)
    where given (:func:`bridge.solving.face_tracks`), to any pose-level output. A pose file is
    written in bulk; the others take Pose objects."""
    if _suffix(path, OUTPUTS) == ".pose.jsonl":
        try:
            with atomic_path(path) as tmp:
                write_pose_file(tmp, header, t, tracked, tuple(skel.names), local, hips, expressions, look_at)
        except OSError as exc:
            raise UserError(f"cannot write {path}: {exc.strerror or exc}") from None
        return
    names = tuple(skel.names)
    poses = [Pose(float(t[i]), bool(tracked[i]), names, local[i], hips[i]) for i in range(len(t))]
    for i, p in enumerate(poses):
        if expressions is not None:
            p.expressions = expressions[i]
        if look_at is not None and np.isfinite(look_at[i]).all():
            p.look_at = (float(look_at[i][0]), float(look_at[i][1]))
    write_poses(path, poses, skel, avatar, header, fps, tolerance)


def _frames(n: int) -> str:
    return f"{n} frame" + ("" if n == 1 else "s")


def avatar_label(avatar: str | None) -> str:
    return Path(avatar).name if avatar else "default"


def convert_main(args: argparse.Namespace) -> int:
    """``posebridge convert``; Ctrl+C: one line on what was kept, exit 130."""
    progress = Progress()
    existed = Path(args.output).exists()
    try:
        return _convert(args, progress)
    except KeyboardInterrupt:
        progress.clear()
        kept = f"{args.output} is as it was" if existed else f"{args.output} was not created"
        print(f"posebridge: interrupted {progress.where()}: nothing written ({kept})", file=sys.stderr)
        return INTERRUPTED_EXIT
    finally:
        progress.clear()


def _convert(args: argparse.Namespace, progress: Progress) -> int:
    out_kind = _suffix(args.output, OUTPUTS)
    if out_kind is None:
        raise UserError(f"{args.output}: unknown output type; use one of {', '.join(OUTPUTS)}")
    solver_config(args)        # bad smoothing flags fail before any file is looked at
    if out_kind == ".vrm" and not args.avatar:
        # Bake into the bundled mannequin, whose skeleton is the default one.
        from posebridge.avatars import DEFAULT_AVATAR
        args.avatar = str(DEFAULT_AVATAR)
    inp = args.input
    if not Path(inp).exists() and not inp.startswith("camera:"):
        raise UserError(f"{inp}: no such file or folder")
    if Path(inp).exists() and not (Path(inp).is_file() or Path(inp).is_dir()):   # /dev/zero, a FIFO
        raise UserError(f"{inp}: not a regular file (a device, pipe or socket)")
    check_output(args.output, "-o", {"INPUT": inp, "--avatar": args.avatar}, overwrite=args.overwrite)
    skel, avatar = resolve(args.avatar)
    done = convert_input(inp, [args.output], args, skel, avatar, progress)
    progress.clear()
    if out_kind == ".landmarks.jsonl" and done.tracked is not None:
        print(f"posebridge: wrote {args.output} ({_frames(done.frames)}, a person in {done.tracked}; "
              f"inference: {done.inference})", file=sys.stderr)
    else:
        inferred = f"; inference: {done.inference}" if done.inference else ""
        print(f"posebridge: wrote {args.output} ({_frames(done.frames)}{inferred})", file=sys.stderr)
    return 0


@dataclass(frozen=True)
class Converted:
    """What :func:`convert_input` did: ``frames`` in its outputs, ``tracked`` of them with a
    person where inference ran (None otherwise), ``inference`` its Progress.summary() ("" when
    none ran), ``seconds`` the clip's length (frames × their mean interval, s of the source)."""

    frames: int
    tracked: int | None
    inference: str
    seconds: float = 0.0


def _span(first: float, last: float, n: int) -> float:
    """A clip's length: n frames × their mean interval (0 for one frame), seconds."""
    return (last - first) * n / (n - 1) if n > 1 else 0.0


def _no_person(inp: str, n: int) -> UserError:
    return UserError(f"{inp}: no person found in any of its {_frames(n)}")


def convert_input(inp: str, outputs: list[str], args: argparse.Namespace, skel: Skeleton, avatar,
                  progress: Progress, *, estimators: EstimatorCache | None = None,
                  require_person: bool = False) -> Converted:
    """Convert one input (a file checked by the caller) into each of ``outputs``, whose suffixes
    name their types (``OUTPUTS``), with ``args``' conversion options; what ``posebridge convert``
    and each batch worker run, so both write the same bytes. Inference runs once for all pose-level
    outputs; a ``.landmarks.jsonl`` beside them, with smoothing on, takes a pass of its own (its
    frames keep the estimator's filter, the solver's input does not). ``estimators``: built once
    and reused (a batch worker's); None builds them here. ``require_person``: an input
    with a person in none of its frames is a UserError, and nothing is written. Each output is
    written whole under a temporary name first. UserError (one line) for a bad input."""
    kinds = [_suffix(o, OUTPUTS) for o in outputs]
    cfg = solver_config(args)
    lm_out = next((o for o, k in zip(outputs, kinds) if k == ".landmarks.jsonl"), None)
    pose_outs = [o for o, k in zip(outputs, kinds) if k != ".landmarks.jsonl"]
    report = ReadReport()

    if inp.lower().endswith(".pose.jsonl"):
        if lm_out:
            raise UserError("a pose file holds no landmarks: it cannot become a .landmarks.jsonl")
        progress.stage("reading")
        header, poses = read_pose_file(inp, report)
        _warn(report, inp)
        if not poses:
            raise UserError(f"{inp}: no usable frames")
        if require_person and not any(p.tracked for p in poses):
            raise _no_person(inp, len(poses))
        progress.stage(f"writing {_frames(len(poses))}")
        for out in pose_outs:
            write_poses(out, poses, skel, avatar, header, args.fps, args.tolerance)
        return Converted(len(poses), None, "", _span(poses[0].t, poses[-1].t, len(poses)))

    inferred, tracked = "", None
    if _suffix(inp, LANDMARK_INPUTS):
        # Read in bulk, as arrays; image rows are kept only where they are written back out.
        progress.stage("reading")
        lheader, lm = load_landmark_arrays(inp, args.fps, report, keep_image=lm_out is not None or cfg.root_motion)
        _warn(report, inp)
        if getattr(args, "no_face", False):
            lm.face = None          # --no-face: the file's faces are not used (nor written back out)
        if require_person and len(lm) and not lm.tracked.any():
            raise _no_person(inp, len(lm))
    else:
        # Landmarks written out keep the estimator's own filter unless smoothing is off; for
        # poses the solver filters them once (the estimator's filter would add its lag).
        lm_smooth = cfg.smoothing != "off"
        if lm_out and (lm_smooth or not pose_outs):
            n, tracked, inferred, span = _infer_pass(inp, args, progress, estimators, lm_smooth, lm_out, False,
                                                     require_person)
            if not pose_outs:
                return Converted(n, tracked, inferred, span)
            lm_out = None                                 # written
        n, tracked, inferred, _, collected, lheader = _infer_pass(inp, args, progress, estimators, False, lm_out,
                                                               True, require_person)
        lm_out = None
        lm = LandmarkArrays.from_frames(collected)
    # The source frame's size (a landmark file's header, inference's frames): the camera model's
    # and the face's aspect ratio; None (an old file): the configured camera_aspect, 16:9.
    size = lm.image_size
    if not len(lm):
        raise UserError(f"{inp}: no usable frames")

    if lm_out:
        progress.stage(f"writing {_frames(len(lm))}")
        try:
            with atomic_path(lm_out) as tmp, LandmarkJournal(tmp, lheader) as j:
                for f in lm.frames():
                    j.write(f)
        except OSError as exc:
            raise UserError(f"cannot write {lm_out}: {exc.strerror or exc}") from None
    if pose_outs:
        # The whole clip as arrays: the solver's batch path, then the bulk writers.
        progress.stage(f"solving {_frames(len(lm))}")
        # A new solver for every input, also in a batch worker: it costs a millisecond (the compiled
        # step is loaded once per process), and no state of the last clip (image size, tilt) can leak.
        solver = Solver(skel, cfg)
        if size is not None:
            solver.set_image_size(*size)
        faces = face_rows(lm, cfg.visibility_threshold)
        local, hips, solved = solver.solve_rows(lm.t, lm.world, lm.tracked, image_rows(lm), hand_rows(lm),
                                                **({"faces": faces} if faces is not None else {}))
        # The face's expressions and gaze, frame by frame as run solves them, for the same avatar.
        fp = FacePoses(getattr(avatar, "expressions", None), args.mirror, size[0] / size[1] if size else
                       cfg.camera_aspect)
        expressions, look_at = face_tracks(lm, fp, size)
        header = PoseHeader(mirror=args.mirror, avatar=avatar_label(args.avatar),
                            extra={"source": lheader.source} if lheader.source else {})
        progress.stage(f"writing {_frames(len(lm))}")
        for out in pose_outs:
            write_solved(out, lm.t, solved, local, hips, skel, avatar, header, args.fps, args.tolerance,
                         expressions, look_at)
    return Converted(len(lm), tracked, inferred, _span(float(lm.t[0]), float(lm.t[-1]), len(lm)))


def _infer_pass(inp: str, args: argparse.Namespace, progress: Progress, estimators: EstimatorCache | None,
                smooth: bool, lm_out: str | None, collect: bool, require_person: bool):
    """One inference pass over ``inp``: its frames streamed into the landmark file ``lm_out``
    (if given) and, with ``collect``, kept. Returns (frames, with a person, Progress summary, clip
    seconds), and
    with ``collect`` also the frames and the landmark header. UserError when no frame could be read."""
    lheader, frames, total = open_inference(inp, args.mode, args.fps, args.threads, args.provider,
                                            smooth=smooth, estimators=estimators,
                                            hands=not getattr(args, "no_hands", False),
                                            face=not getattr(args, "no_face", False))
    progress.stage("inference", total=total, counting=True)
    collected: list[LandmarkFrame] = []
    n = tracked = 0
    first = last = 0.0
    with contextlib.ExitStack() as stack:
        stack.enter_context(contextlib.closing(frames))
        stopped = stack.enter_context(_ctrl_c_ends_a_camera(inp))
        if stopped is not None:
            frames = _until(frames, stopped)
        journal = None
        if lm_out:
            try:
                tmp = stack.enter_context(atomic_path(lm_out))
                journal = stack.enter_context(LandmarkJournal(tmp, lheader))
            except OSError as exc:
                raise UserError(f"cannot write {lm_out}: {exc.strerror or exc}") from None
        try:
            for f in frames:
                if journal is not None:
                    journal.write(f)
                if collect:
                    collected.append(f)
                if not n:
                    first = f.t
                last = f.t
                n += 1
                tracked += f.world is not None
                progress.step()
            if not n:
                raise UserError(f"{inp}: no frames could be read")
            if require_person and not tracked:
                raise _no_person(inp, n)
        except OSError as exc:
            raise UserError(f"cannot write {lm_out}: {exc.strerror or exc}") from None
    result = (n, tracked, progress.summary(), _span(first, last, n))
    return result + (collected, lheader) if collect else result


@contextlib.contextmanager
def _ctrl_c_ends_a_camera(inp: str) -> Iterator[threading.Event | None]:
    """A camera has no end: there Ctrl+C ends the capture (the Event is set) and the frames so far
    are converted, as ``run`` stops on it. Other inputs: None, and Ctrl+C interrupts."""
    if not inp.startswith("camera:") or threading.current_thread() is not threading.main_thread():
        yield None
        return
    stopped = threading.Event()
    old = signal.signal(signal.SIGINT, lambda signum, frame: stopped.set())
    try:
        yield stopped
    finally:
        signal.signal(signal.SIGINT, old)


def _until(frames: Iterator[LandmarkFrame], stopped: threading.Event) -> Iterator[LandmarkFrame]:
    for f in frames:
        yield f
        if stopped.is_set():
            return

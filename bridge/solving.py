"""Building the solver for a command: numba compiles its per-frame step on a machine's first run
(about 20 s, then cached), which a user should be told about rather than left waiting in silence."""
from __future__ import annotations

import dataclasses
import sys
import threading

import numpy as np

from posebridge.core.skeleton import Skeleton
from posebridge.core.solver import Solver, SolverConfig

#: Building a Solver from numba's cache takes under this (seconds; 0.7–0.9 s measured on the shared
#: 2-core machine since the solver carries the fingers, more under load); past it, say why. A
#: compile takes about 20 s, so the notice still comes early.
NOTICE_AFTER_S = 3.0


def build_solver(skeleton: Skeleton, config: SolverConfig) -> Solver:
    """A Solver, compiled or loaded from numba's cache now (so the first frame never stalls); a
    line on stderr if that takes longer than :data:`NOTICE_AFTER_S`."""
    timer = threading.Timer(NOTICE_AFTER_S, lambda: print(
        "posebridge: compiling the solver for this machine (the first run only, about 20 s)…",
        file=sys.stderr, flush=True))
    timer.daemon = True
    timer.start()
    try:
        return Solver(skeleton, config)
    finally:
        timer.cancel()


def hands_config(hands: bool) -> dict:
    """The SolverConfig field of ``--no-hands``: ``hands=False`` only when hands are off (the
    solver's default uses them)."""
    return {} if hands else {"hands": False}


# -- the avatar in the world (issue 17): the camera model and root motion, for run and convert alike

def world_config(ns) -> dict:
    """The SolverConfig fields of the world settings (``bridge.config.WORLD_SETTINGS``: a
    ``RunSettings``, or convert's parsed flags, which have the same names and defaults);
    SolverConfig checks them."""
    return {"camera_fov_deg": ns.camera_fov, "camera_pitch_deg": ns.camera_pitch, "root": ns.root,
            "root_motion": not ns.no_root_motion}


def camera_report(solver: Solver) -> dict:
    """The ``"camera"`` object of the hello message and ``/status``: the field of view and aspect
    ratio in use, the root mode (``off`` without root motion) and the tilt estimate (``source``:
    ``floor``, ``body`` — the fallback, said so by ``fallback: true`` —, ``given``, ``none`` while
    nothing was seen yet, ``off``)."""
    cfg = solver.config
    tilt = solver.tilt
    return {"fov_deg": cfg.camera_fov_deg, "aspect": round(solver.camera_aspect, 4),
            "root": cfg.root if cfg.root_motion else "off", "tilt": tilt, "fallback": tilt["source"] == "body"}


def image_rows(lm) -> "np.ndarray | None":
    """A ``LandmarkArrays``' image rows as ``Solver.solve_rows`` takes them (NaN where a frame has
    none), or None when it kept none."""
    if lm.image is None or not lm.has_image.any():
        return None
    out = np.array(lm.image[:, :, :3], dtype=np.float64)
    out[~lm.has_image] = np.nan
    return out


def hand_rows(lm) -> "np.ndarray | None":
    """A ``LandmarkArrays``' hands as ``Solver.solve_rows`` takes them: ``(N, 42, 4)``, the
    subject's left hand's 21 world points then the right's (metres, MediaPipe's hand world frame),
    the fourth column the hand's presence (``core.hand_landmarks.world_rows`` frame by frame); NaN
    rows where a frame has no such hand or it has image points only. None when no frame has one."""
    if lm.left_hand is None and lm.right_hand is None:
        return None
    from posebridge.core.hand_landmarks import COUNT
    out = np.full((len(lm), 2 * COUNT, 4), np.nan)
    for h, arr in enumerate((lm.left_hand, lm.right_hand)):
        if arr is None:
            continue
        has = arr.found & np.isfinite(arr.world).all(axis=(1, 2))
        block = out[:, h * COUNT:(h + 1) * COUNT]
        block[has, :, :3] = arr.world[has]
        block[has, :, 3] = arr.presence[has, None]
    return out


#: Seconds ``calibrate_answer`` waits for the first new estimate after a recalibration.
CALIBRATE_WAIT_S = 1.0


def calibrate_answer(pipe, solver: Solver, wait_s: float = CALIBRATE_WAIT_S) -> dict:
    """``POST /calibrate`` (``posebridge calibrate``): have ``pipe`` (a running Pipeline) forget
    the tilt evidence and estimate it afresh, then answer ``{"recalibrated": bool, "camera":
    camera_report, "reason": str (when not)}``. The camera object is taken once the new estimate
    has a source again (at most ``wait_s`` s; ``none`` when no person was seen by then); the tilt
    applied still turns to it at the fast rate, never jumping."""
    import time
    cfg = solver.config
    if not cfg.root_motion:
        why = "the camera's tilt is not taken out with --no-root-motion"
    elif cfg.camera_pitch_deg is not None:
        why = f"the camera's tilt is given (--camera-pitch {cfg.camera_pitch_deg:g}), not estimated"
    elif not pipe.recalibrate():
        why = "the solver did not take the request (the run is stopping)"
    else:
        end = time.monotonic() + wait_s
        while solver.tilt["source"] == "none" and time.monotonic() < end:
            time.sleep(0.02)
        return {"recalibrated": True, "camera": camera_report(solver)}
    return {"recalibrated": False, "reason": why, "camera": camera_report(solver)}


# -- the face (issue 16): expressions and look-at, for run and convert alike ------------------------

def face_config(face: bool) -> dict:
    """The estimator keyword of ``--no-face``: ``face=False`` only when the face is off (the
    estimator tracks it by default)."""
    return {} if face else {"face": False}


class FacePoses:
    """The one place a frame's face becomes its pose's ``expressions`` and ``look_at``
    (:class:`core.face_expressions.FaceExpressionSolver` for the avatar's expressions, mirrored as
    the body is), for ``run`` (frame by frame, :class:`FaceSolver`) and ``convert`` (a whole clip,
    :func:`face_tracks`).

    target: the avatar's ``Avatar.expressions`` (None: the bundled mannequin, which has none: the
    VRM 1.0 presets, a bone lookAt). aspect: the frame's width / height where a frame does not say
    (a landmark file without a header ``image_size``): the solver's camera model's. A frame without a face (or
    one whose points are unusable) resets the smoothing once and gives None: no expressions.

    Eye bones: for a bone lookAt the solve's leftEye/rightEye rotations go on the Pose as
    ``eyes`` (beside its bones: the body skeleton solves none), mirrored with the gaze; VMC sends
    them for the avatar's eye bones (:func:`look_at_eyes`). Recordings keep ``look_at``.
    """

    def __init__(self, target=None, mirror: bool = False, aspect: float = 16 / 9):
        from posebridge.core.face_expressions import ExpressionTarget, FaceExpressionSolver, FaceSettings
        self.solver = FaceExpressionSolver(target or ExpressionTarget(), FaceSettings(mirror=mirror))
        self.aspect = float(aspect)
        self._tracking = False
        self.faces = 0          # frames whose face was solved
        self.unusable = 0       # frames with a face the solve could not use (degenerate points)

    def solve(self, face, t: float, image_size: tuple[int, int] | None = None):
        """One frame's :class:`FaceSolution`, or None (no face, or an unusable one)."""
        sol = None
        if face is not None:
            w, h = image_size if image_size else (0, 0)
            sol = self.solver.solve(face, float(t), w / h if w > 0 and h > 0 else self.aspect)
            if sol is None:
                self.unusable += 1
        if sol is None:
            if self._tracking:          # the face was lost: its smoothing must not bridge the gap
                self.solver.reset()
                self._tracking = False
            return None
        self._tracking = True
        self.faces += 1
        return sol

    def calibrate(self) -> None:
        """Take the next second of faces as the neutral face (``posebridge calibrate face``)."""
        self.solver.calibrate()

    @property
    def calibrating(self) -> bool:
        return self.solver.calibrating


def apply_face(pose, sol) -> None:
    """A FaceSolution onto its frame's Pose (None: the pose carries no face)."""
    if sol is not None:
        pose.expressions = sol.expressions
        pose.look_at = sol.look_at
        pose.eyes = sol.eye_bones


def look_at_eyes(avatar) -> dict[str, np.ndarray]:
    """The eye bones a frame's gaze turns over VMC, each with its rest offset from the head (VRM1
    normalized, metres): the avatar's (``Avatar.look_at_eyes``: none for an expression lookAt or an
    avatar without eye bones); without an avatar (None) the default skeleton's, whose lookAt is a
    bone one (as :class:`FacePoses` assumes)."""
    if avatar is not None:
        return avatar.look_at_eyes
    from posebridge.core.skeleton import DEFAULT_JOINTS
    head = np.array(DEFAULT_JOINTS["head"])
    return {e: np.array(DEFAULT_JOINTS[e]) - head for e in ("leftEye", "rightEye")}


class FaceSolver:
    """A body :class:`core.solver.Solver` with the face solved beside it, frame by frame
    (``run``'s solve stage): ``solve(frame)`` gives the body solver's pose with that same frame's
    expressions and look-at — with a fixed smoothing lag the pose that comes out is a frame from
    earlier, and so is the face it gets (matched by time). Everything else (``flush``,
    ``recalibrate``, ``tilt``, ``config`` …) is the body solver's. ``face`` None (``--no-face``):
    frames reach the body solver without their face (a landmark file's included), and poses carry
    none. Not thread-safe, as the solver: :meth:`request_face_calibration` is the one call for
    other threads."""

    #: Face solutions kept waiting for their pose (more than any smoothing lag holds).
    MAX_PENDING = 256

    def __init__(self, solver, face: FacePoses | None):
        import threading
        from collections import deque
        self.body = solver
        self.face = face
        self._pending: deque = deque()
        self._calib = threading.Event()

    def __getattr__(self, name):
        return getattr(self.body, name)

    @property
    def face_calibration_pending(self) -> bool:
        """A :meth:`request_face_calibration` the solve thread has not taken yet."""
        return self._calib.is_set()

    def request_face_calibration(self) -> None:
        """Thread-safe: the solve thread starts a neutral-face calibration before its next frame."""
        self._calib.set()

    def solve(self, frame):
        if self.face is None:
            if frame.face is not None:
                frame = dataclasses.replace(frame, face=None)
            return self.body.solve(frame)
        if self._calib.is_set():
            self._calib.clear()
            self.face.calibrate()
        sol = self.face.solve(frame.face, frame.t, frame.image_size)
        if len(self._pending) >= self.MAX_PENDING:
            self._pending.popleft()
        self._pending.append((float(frame.t), sol))
        pose = self.body.solve(frame)
        if pose is not None:
            self._attach(pose)
        return pose

    def flush(self) -> list:
        poses = self.body.flush()
        for p in poses:
            self._attach(p)
        self._pending.clear()
        return poses

    def _attach(self, pose) -> None:
        # Poses come out in frame order; the solutions of frames before this pose's are done with.
        while self._pending and self._pending[0][0] < pose.t - 1e-9:
            self._pending.popleft()
        if self._pending and abs(self._pending[0][0] - pose.t) <= 1e-9:
            apply_face(pose, self._pending.popleft()[1])


def face_tracks(lm, face: FacePoses, image_size: tuple[int, int] | None = None
                ) -> tuple[list | None, np.ndarray | None]:
    """A ``LandmarkArrays``' faces solved in frame order: per frame the ``Pose.expressions`` dict
    or None, and ``(N, 2)`` look-at (yaw, pitch) degrees, NaN rows where a frame has none — as
    ``protocols.pose_file.write_pose_file`` takes them; (None, None) when no frame has a face."""
    if lm.face is None:
        return None, None
    n = len(lm)
    expressions: list = [None] * n
    look = np.full((n, 2), np.nan)
    for i, (t, f) in enumerate(zip(lm.t.tolist(), lm.face)):
        sol = face.solve(f, t, image_size)
        if sol is not None:
            expressions[i] = sol.expressions
            if sol.look_at is not None:
                look[i] = sol.look_at
    if not any(e is not None for e in expressions):
        return None, None
    return expressions, (look if np.isfinite(look).any() else None)


def face_rows(lm, visibility_threshold: float) -> "np.ndarray | None":
    """A ``LandmarkArrays``' faces as ``Solver.solve_rows`` takes them: ``(N, 4, 4)`` facial
    transformation matrices (canonical face → FaceLandmarker's camera), NaN where a frame has no
    face, one without a matrix or with a presence under ``visibility_threshold`` (as the live
    ``solve`` checks); None when no frame has one."""
    if lm.face is None:
        return None
    out = np.full((len(lm), 4, 4), np.nan)
    for i, f in enumerate(lm.face):
        if f is not None and f.matrix is not None and f.presence >= visibility_threshold:
            m = np.asarray(f.matrix, dtype=np.float64)
            if m.shape == (4, 4):
                out[i] = m
    return out if np.isfinite(out).any() else None


def calibrate_face_answer(pipe, solver, wait_s: float = CALIBRATE_WAIT_S) -> dict:
    """``POST /calibrate?what=face`` (``posebridge calibrate face``): the solve thread takes the next
    ``calibration_seconds`` of faces as the neutral face (eyes open, looking at the camera, mouth
    closed). Answers ``{"recalibrated": bool, "what": "face", "seconds": s}``, with ``"reason"``
    when not: face tracking off, or the solve stage not taking the request within ``wait_s``."""
    import time
    face = getattr(solver, "face", None)
    if not isinstance(solver, FaceSolver) or face is None:
        return {"recalibrated": False, "what": "face", "reason": "face tracking is off (--no-face)"}
    seconds = face.solver.settings.calibration_seconds
    solver.request_face_calibration()
    end = time.monotonic() + wait_s
    while solver.face_calibration_pending and time.monotonic() < end and not pipe.stop_event.is_set():
        time.sleep(0.01)
    if solver.face_calibration_pending:
        return {"recalibrated": False, "what": "face", "reason": "the solver did not take the request (no frames?)"}
    return {"recalibrated": True, "what": "face", "seconds": seconds}

"""The live pipeline: capture → inference → solve → send, one thread per stage, plus a recorder.

Hand-offs between stages are :class:`LatestSlot`\\ s — a mailbox where a new frame replaces one
the next stage has not taken yet. A slow stage therefore drops frames (counted as ``dropped_*``)
instead of queueing them, so latency stays bounded, and since each slot has one producer, frames
that do get through stay in order. Capture → inference and solve → send hold one frame; the
solver's input holds up to ``solve_backlog`` (30: one second at 30 fps) so that a scheduling
stall (a loaded 2-core machine) punches no holes into the journals: the solver is ~15× faster
than the frame interval and drains such a backlog within tens of milliseconds, and being stateful (filters, roll
continuity) it is better fed every frame; a solver that stays slow still drops, oldest first.
Recording gets a FIFO queue drained by its own thread: journals hold every solved frame, and a
slow disk never delays the live outputs.

Faults are handled here, the same way for every source (``bridge.sources.Source`` is the interface;
the timing and retry rules are ``bridge.capture``'s):

- a live source (camera) that fails to open, raises, ends or keeps returning bad frames is closed
  and reopened with exponential back-off (0.1 s … 1 s); meanwhile the solver is fed untracked
  frames ``LandmarkFrame(t, None)`` at the output rate, so the avatar holds and then eases to
  rest while every output keeps streaming; frames resume when the source returns;
- a file source ends the run at its end, or rewinds with ``loop`` (``t`` keeps increasing);
- bad frames (not an image, NaN landmarks, inference errors) are skipped and counted;
- an output or recorder that raises is counted and logged (rate-limited), never stops the loop.

A solver with a fixed smoothing lag returns no pose for a frame while its lag fills (counted as
``held``, not as a drop); at the end of the stream or a stop its ``flush()`` poses go to the
recorders only (the live outputs have moved on by then).

Times: ``t`` is seconds on the source's clock (files: the file's own timestamps, shifted by one
period per loop; cameras: the pipeline's wall clock since start), non-decreasing through every
stage. Latencies are ``time.perf_counter`` seconds recorded into :class:`~bridge.telemetry.Telemetry`.
"""
from __future__ import annotations

import dataclasses
import logging
import queue
import threading
import time
from collections import deque
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Generic, Iterable, NoReturn, Protocol, TypeVar

import numpy as np

from posebridge.core.hand_landmarks import COUNT as HAND_COUNT, HandLandmarks
from posebridge.core.landmarks import COUNT, LandmarkFrame
from posebridge.capture import Pacer, ReconnectPolicy, SourceClock, SourceState, UntrackedFill, problem_line
from posebridge.core.pose import Pose
from posebridge.ratelog import RateLog
from posebridge.sources import ReadsFile, Source
from posebridge.telemetry import Telemetry

log = logging.getLogger("posebridge.pipeline")

T = TypeVar("T")


class Closed(Exception):
    """The producer closed the slot and the last item has been taken."""


class _CaptureEnds(Exception):
    """The capture stage ends here: stopped during a wait, or the source failed for good."""


class _Reopen(Exception):
    """The capture stage opens its source again: a live source's back-off is over, or a file
    rewinds for ``loop``."""


class LatestSlot(Generic[T]):
    """Latest-frame-wins hand-off between two threads (one producer, one consumer).

    ``capacity`` 1 (the default): a new item replaces one not yet taken. A larger capacity keeps
    that many items in order and drops the *oldest* when full — a short backlog that absorbs a
    scheduling hiccup without holes in the journals, while a stage that stays slow still drops
    frames instead of queueing them without bound.
    """

    def __init__(self, on_drop: Callable[[], None] | None = None, capacity: int = 1):
        self._cond = threading.Condition()
        self._items: deque[T] = deque()
        self._capacity = max(1, int(capacity))
        self._closed = False
        self._on_drop = on_drop
        self.dropped = 0

    def put(self, item: T) -> None:
        with self._cond:
            if len(self._items) >= self._capacity:
                self._items.popleft()
                self.dropped += 1
                if self._on_drop is not None:
                    self._on_drop()
            self._items.append(item)
            self._cond.notify()

    def get(self, timeout: float) -> T | None:
        """The next item, or None after ``timeout`` seconds; raises Closed once closed and empty."""
        with self._cond:
            if not self._items and not self._closed:
                self._cond.wait(timeout)
            if self._items:
                return self._items.popleft()
            if self._closed:
                raise Closed
            return None

    def pending(self) -> int:
        with self._cond:
            return len(self._items)

    def close(self) -> None:
        with self._cond:
            self._closed = True
            self._cond.notify_all()


@dataclass
class Item:
    """A frame in flight: ``t`` source seconds, ``payload`` image / LandmarkFrame / Pose,
    ``available`` the perf_counter instant the frame was available (start of capture→send)."""

    seq: int
    t: float
    payload: Any
    available: float
    synthetic: bool = False


class Output(Protocol):
    """A live output: ``send(pose)`` must not block for long (UDP send, hand-off to a server)."""

    name: str

    def send(self, pose: Pose) -> None: ...


@dataclass
class FnOutput:
    """Adapts any callable (``VmcSender.send``, ``WsServer.publish``) to :class:`Output`."""

    name: str
    send: Callable[[Pose], None]


class Recorder(Protocol):
    """A ``--record`` sink. ``close()`` finalizes the file (journals: close; .vrma/.vrm: write)."""

    path: Any
    wants_landmarks: bool

    def write_landmarks(self, frame: LandmarkFrame) -> None: ...
    def write_pose(self, pose: Pose) -> None: ...
    def close(self) -> None: ...


class Estimator(Protocol):
    def process(self, image_bgr: np.ndarray, t: float) -> LandmarkFrame: ...


class SolverLike(Protocol):
    """``solve`` returns None while a fixed smoothing lag fills (that frame's pose comes out with
    a later call); ``flush`` (optional) gives the poses still held back at the end of a stream."""

    def solve(self, frame: LandmarkFrame) -> Pose | None: ...


@dataclass
class PipelineConfig:
    """speed: replay speed of paced sources. loop: rewind files at their end.
    out_fps: rate of untracked frames while a live source is down (the source's fps if None).
    solve_backlog: frames the solver's input may hold (see LatestSlot); 1 = pure latest-wins.
    max_wait_s: a camera/video frame that would wait longer than this for a busy inference stage
    is dropped at once (None: keep the newest frame waiting, pure latest-wins).
    stall_s: a live source silent this long counts as down. log_interval: telemetry line period
    (0 = never). give_up_s: a live source that has not delivered a single frame this long after
    the start ends the run with an error (an explicit ``camera:N`` that does not exist); None:
    retry for ever. Once it has delivered, a live source is always retried."""

    speed: float = 1.0
    loop: bool = False
    out_fps: float | None = None
    stall_s: float = 0.5
    backoff_min: float = 0.1
    backoff_max: float = 1.0
    max_bad_in_row: int = 30
    late_reanchor_s: float = 0.25
    #: A paced source whose next frame is due more than this (seconds of wall time) later is
    #: re-anchored there (one line): a file's timestamp jump of days must not stall the replay
    #: (nor overflow the timer: waits past ~9e9 s do).
    max_gap_s: float = 60.0
    solve_backlog: int = 30
    max_wait_s: float | None = 0.005
    log_interval: float = 5.0
    give_up_s: float | None = None


def _unpack(item: Any) -> tuple[float, Any]:
    """A source's ``(t, payload)``; ``t`` NaN (a bad frame) when the item is not such a pair."""
    try:
        raw_t, payload = item
        return float(raw_t), payload
    except (TypeError, ValueError):
        return float("nan"), None


def valid_image(img: Any) -> bool:
    return isinstance(img, np.ndarray) and img.dtype == np.uint8 and img.ndim in (2, 3) and img.size > 0 \
        and (img.ndim == 2 or img.shape[2] in (1, 3, 4))


def _finite_pose(pose: Any) -> bool:
    """Every rotation and the hips position finite (a NaN pose must reach no output)."""
    return bool(np.isfinite(pose.t) and np.all(np.isfinite(pose.rotations))
                and np.all(np.isfinite(pose.hips_position)))


def valid_landmarks(frame: Any) -> bool:
    """A LandmarkFrame whose rows (if any) are ``(33, ≥3)`` and finite."""
    if not isinstance(frame, LandmarkFrame) or not np.isfinite(frame.t):
        return False
    for rows in (frame.world, frame.image):
        if rows is None:
            continue
        a = np.asarray(rows)
        if a.ndim != 2 or a.shape[0] != COUNT or a.shape[1] < 3 or not np.all(np.isfinite(a)):
            return False
    return True


def valid_hand(hand: Any) -> bool:
    """A HandLandmarks whose image (and world, if any) points are ``(21, 3)`` and finite."""
    if not isinstance(hand, HandLandmarks) or not np.isfinite(hand.presence):
        return False
    for pts in (hand.image, hand.world):
        if pts is None:
            continue
        a = np.asarray(pts)
        if a.shape != (HAND_COUNT, 3) or not np.all(np.isfinite(a)):
            return False
    return True


def drop_bad_hands(frame: LandmarkFrame) -> tuple[LandmarkFrame, bool]:
    """``frame`` without any hand that is not :func:`valid_hand` (the body stays), and whether one
    was dropped."""
    bad = {k: None for k in ("left_hand", "right_hand")
           if getattr(frame, k) is not None and not valid_hand(getattr(frame, k))}
    return (dataclasses.replace(frame, **bad), True) if bad else (frame, False)


@dataclass
class PipelineResult:
    """How a run ended: ``reason`` is "end" (source finished), "stopped" or "error".
    ``source_failed``: the error is the source's (it could not be opened or never delivered),
    a problem with the user's input rather than with posebridge."""

    reason: str
    error: str | None = None
    recorder_errors: list[str] = field(default_factory=list)
    source_failed: bool = False


class Pipeline:
    """Runs ``source`` through ``estimator`` (image sources only) and ``solver`` into ``outputs``
    and ``recorders``. Use :meth:`run` (blocking, for the main thread) or :meth:`start` /
    :meth:`stop` / :meth:`close`."""

    def __init__(self, source: Source, solver: SolverLike, outputs: Iterable[Output] = (), recorders: Iterable[Recorder] = (),
                 estimator: Estimator | None = None, telemetry: Telemetry | None = None,
                 config: PipelineConfig | None = None, overlay: Callable[[Pose], Pose] | None = None):
        self.source = source
        # Applied to every solved pose before the outputs and recorders (``--vmc-in``: received
        # blend shapes and bones win); one that raises is counted and the pose goes on as solved.
        self.overlay = overlay
        self.solver = solver
        self.outputs = list(outputs)
        self.recorders = list(recorders)
        self.estimator = estimator
        self.telemetry = telemetry or Telemetry()
        self.config = config or PipelineConfig()
        if source.kind == "images" and estimator is None:
            raise ValueError("an image source needs an estimator")
        if self.config.speed <= 0:
            raise ValueError("speed must be > 0")
        tel = self.telemetry
        self.stop_event = threading.Event()
        self._done = threading.Event()
        self._frames: LatestSlot[Item] = LatestSlot(lambda: tel.count("dropped_inference"))
        self._landmarks: LatestSlot[Item] = LatestSlot(lambda: tel.count("dropped_solve"), self.config.solve_backlog)
        self._poses: LatestSlot[Item] = LatestSlot(lambda: tel.count("dropped_send"))
        self._rec_q: queue.Queue = queue.Queue()
        self._rate = RateLog(log)
        self._threads: list[threading.Thread] = []
        self._rec_thread: threading.Thread | None = None
        self._t0 = time.perf_counter()
        self._source_down = threading.Event()
        self._infer_started: float | None = None
        self._infer_ema: float | None = None
        self._last_input = self._t0
        self.error: str | None = None
        self.source_failed = False
        self.ended = False
        self._closed = False
        self._disabled_recorders: dict[int, str] = {}
        self._calib_lock = threading.Lock()
        self._calib_requests: list[threading.Event] = []    # recalibrate()'s, for the solve thread
        fps = source.fps
        self._step = 1.0 / fps if fps else 1.0 / 30.0
        self._out_step = 1.0 / (self.config.out_fps or fps or 30.0)
        # Names only, no folders: /status and the hello are readable by the viewer page.
        tel.set_info(source=Path(source.name).name, source_kind=source.kind,
                     source_state="starting", outputs=[o.name for o in self.outputs],
                     recording=[Path(str(r.path)).name for r in self.recorders])

    # ---- lifecycle -------------------------------------------------------------------------------
    def start(self) -> None:
        self._t0 = time.perf_counter()
        self._last_input = self._t0
        first = self._frames if self.source.kind == "images" else self._landmarks
        spec = [("capture", lambda: self._capture_loop(first)), ("solve", self._solve_loop), ("send", self._send_loop)]
        if self.source.kind == "images":
            spec.insert(1, ("inference", self._inference_loop))
        for name, fn in spec:
            th = threading.Thread(target=self._guard(name, fn), name=f"posebridge-{name}", daemon=True)
            self._threads.append(th)
        self._rec_thread = threading.Thread(target=self._guard("record", self._record_loop),
                                            name="posebridge-record", daemon=True)
        self._rec_thread.start()
        for th in self._threads:
            th.start()

    def _guard(self, name: str, fn: Callable[[], None]) -> Callable[[], None]:
        """A stage that dies from a bug must not leave the others hanging: record it and stop."""
        def run() -> None:
            try:
                fn()
            except Exception as exc:  # a bug, not a fault: report it once and end the run
                log.exception("%s stage failed", name)
                self.error = self.error or f"internal error in the {name} stage: {exc}"
                self.stop_event.set()
        return run

    def recalibrate(self, timeout: float = 2.0) -> bool:
        """Have the solve thread call ``solver.recalibrate()`` (re-estimate the camera's tilt) before
        its next frame — the solver is not thread-safe, so no other thread touches it. True once
        done, False when the solver has no such method or the solve stage did not get to it within
        ``timeout`` seconds (not started, or stopping). Thread-safe; waits at most ``timeout``."""
        if not callable(getattr(self.solver, "recalibrate", None)):
            return False
        done = threading.Event()
        with self._calib_lock:
            self._calib_requests.append(done)
        return done.wait(timeout)

    def _take_calibration(self) -> None:
        """The solve thread's side of :meth:`recalibrate`: one recalibration for every request so far."""
        with self._calib_lock:
            waiting, self._calib_requests = self._calib_requests, []
        if not waiting:
            return
        try:
            self.solver.recalibrate()
            self.telemetry.count("recalibrated")
        except Exception as exc:
            self._rate.warn("recalibrate", "the solver failed to recalibrate (%s)", exc)
            return      # the waiters time out: the request was not carried out
        for done in waiting:
            done.set()

    def stop(self) -> None:
        """Ask every stage to stop (returns at once; :meth:`close` waits and finalizes)."""
        self.stop_event.set()

    def finished(self) -> bool:
        """True once the send stage has ended (source finished or stop requested)."""
        return self._done.is_set()

    def close(self, timeout: float = 1.5) -> list[str]:
        """Stop, join the stages, drain the recorder queue and finalize every recorder.

        Returns one line per recorder that failed. Journals are already on disk frame by frame;
        ``.vrma``/``.vrm`` recorders write their file here.
        """
        if self._closed:
            return []
        self._closed = True
        self.stop_event.set()
        deadline = time.monotonic() + timeout
        for th in self._threads:
            th.join(max(0.0, deadline - time.monotonic()))
        self._rec_q.put(None)
        if self._rec_thread is not None:
            # Journals are flushed per frame, so draining is quick; a slow disk still gets a full
            # second before the recorders are closed under it.
            self._rec_thread.join(max(1.0, deadline - time.monotonic()))
        errors = list(self._disabled_recorders.values())
        for r in self.recorders:
            try:
                r.close()
            except Exception as exc:
                errors.append(f"{r.path}: could not finalize: {exc}")
        self._close_source()
        return errors

    def run(self, duration: float | None = None) -> PipelineResult:
        """Start, log telemetry every ``log_interval`` s, stop at the source's end, after
        ``duration`` s or when :attr:`stop_event` is set (a signal handler sets it), then close."""
        self.start()
        start = time.monotonic()
        interval = self.config.log_interval
        next_log = start + interval if interval > 0 else float("inf")
        while not self._done.is_set() and not self.stop_event.is_set():
            now = time.monotonic()
            if duration is not None and now - start >= duration:
                break
            if now >= next_log:
                log.info("%s", self.telemetry.summary_line())
                next_log = now + interval
            wait = 0.1 if duration is None else max(0.0, min(0.1, start + duration - now))
            self.stop_event.wait(wait)
        errors = self.close()
        reason = "error" if self.error else ("end" if self.ended else "stopped")
        return PipelineResult(reason, self.error, errors, self.source_failed)

    # ---- stages ----------------------------------------------------------------------------------
    def _set_state(self, state: SourceState) -> None:
        if state == "running":
            self._source_down.clear()
        else:
            self._source_down.set()
        self.telemetry.set_info(source_state=state)

    def _capture_loop(self, out: LatestSlot[Item]) -> None:
        """open → read → check → re-time → pace → hand off. A live source that fails is
        reconnected through one :class:`ReconnectPolicy`; a file ends the run (or rewinds)."""
        src, cfg, tel = self.source, self.config, self.telemetry
        policy = ReconnectPolicy(src.name, cfg.backoff_min, cfg.backoff_max, cfg.max_bad_in_row,
                                 cfg.give_up_s if src.live else None)
        clock = SourceClock(src.live, self._step)
        pacer = Pacer(cfg.speed, cfg.max_gap_s, cfg.late_reanchor_s, time.perf_counter, self.stop_event.wait)
        opened = False
        seq = 0
        try:
            while not self.stop_event.is_set():
                why = policy.give_up(time.perf_counter() - self._t0)
                if why is not None:
                    self._source_error(why)
                try:
                    if not opened:
                        self._open_source(policy, clock, pacer)
                        opened = True
                    r0 = time.perf_counter()
                    item = self._read_source(policy)
                    r1 = time.perf_counter()
                    if item is None:                    # the end of a file
                        if not (cfg.loop and clock.started):
                            self.ended = True
                            self._set_state("ended")
                            return
                        self._close_source()
                        clock.rewind()
                        tel.count("loops")
                        raise _Reopen
                    frame = self._checked(item, policy)
                except _Reopen:
                    opened = False
                    continue
                if frame is None:
                    continue
                raw_t, payload = frame
                t = clock.stamp(raw_t, r1 - self._t0)
                available = self._pace(pacer, t) if src.paced else r1
                tel.latency("capture", r1 - r0)
                tel.event("captured")
                if src.kind == "images" and self._would_wait_long(time.perf_counter()):
                    # Inference is busy for a while yet: this frame would age in the slot. Drop it
                    # now; the next one arrives about when inference is free (latency over rate).
                    tel.count("dropped_inference")
                    continue
                if src.kind == "landmarks":
                    payload = dataclasses.replace(payload, t=t)
                out.put(Item(seq, t, payload, available))
                seq += 1
        except _CaptureEnds:
            return
        finally:
            out.close()

    def _open_source(self, policy: ReconnectPolicy, clock: SourceClock, pacer: Pacer) -> None:
        """Open the source. A live source that refuses is retried after the policy's back-off
        (raises _Reopen); a file that cannot be opened ends the run (_CaptureEnds)."""
        src, tel = self.source, self.telemetry
        try:
            src.open()
        except Exception as exc:
            if not src.live:
                self._source_error(str(exc) or f"cannot open {src.name}")
            self._reconnect(policy, problem_line(src.name, exc), "open", f"{src.name} unavailable ({exc})")
        if not clock.rewinding:
            pacer.restart()     # a rewind keeps the schedule: t runs on across loops
        if policy.opens and src.live:
            tel.count("reconnects")
            log.warning("%s is back", src.name)
        if not policy.opens and isinstance(src, ReadsFile) and src.report.skipped:
            tel.count("skipped_lines", len(src.report.skipped))
        policy.opened()
        self._set_state("running")

    def _read_source(self, policy: ReconnectPolicy) -> Any:
        """The source's next item; None at the end of a file (a read error there counts as its
        end). A live source that raises or ends is reconnected (raises _Reopen)."""
        src = self.source
        try:
            item = src.read()
        except Exception as exc:
            if src.live:
                self._reconnect(policy, f"{src.name}: read failed ({exc})", "read", f"{src.name} failed ({exc})")
            self.telemetry.count("source_errors")
            log.warning("%s: read error (%s); treating it as the end of the file", src.name, exc)
            return None
        if item is None and src.live:
            self._reconnect(policy, f"{src.name}: opened but delivered no frame", "end",
                            f"{src.name} stopped delivering frames")
        return item

    def _checked(self, item: Any, policy: ReconnectPolicy) -> tuple[float, Any] | None:
        """``(t, payload)`` of a good item; None for a bad one (skipped and counted). A live
        source that sends ``max_bad_in_row`` bad ones in a row is reconnected (raises _Reopen)."""
        src = self.source
        raw_t, payload = _unpack(item)
        ok = valid_image(payload) if src.kind == "images" else valid_landmarks(payload)
        if ok and np.isfinite(raw_t):
            policy.frame_ok()
            return raw_t, payload
        self.telemetry.count("bad_frames")
        self._rate.warn("bad", "%s: bad frame skipped", src.name)
        if policy.bad_frame(f"{src.name}: delivered only bad frames") and src.live:
            log.warning("%s: %d bad frames in a row; reconnecting", src.name, policy.bad_run)
            self._close_source()
            self._set_state("reconnecting")
            raise _Reopen
        return None

    def _reconnect(self, policy: ReconnectPolicy, problem: str, key: str, what: str) -> NoReturn:
        """A live source failed (``problem``, one line; ``what`` for the log): close it, report it
        down, wait the policy's back-off, then raise _Reopen (_CaptureEnds when stopped meanwhile)."""
        self._close_source()
        self._set_state("reconnecting")
        self.telemetry.count("source_errors")
        delay = policy.failed(problem)
        self._rate.warn(key, "%s; retrying in %.1f s", what, delay)
        if self.stop_event.wait(delay):
            raise _CaptureEnds
        raise _Reopen

    def _pace(self, pacer: Pacer, t: float) -> float:
        """Hold the frame of time ``t`` until it is due; the instant it left. Raises _CaptureEnds
        when stopped meanwhile."""
        release = pacer.release(t)
        if release is None:
            raise _CaptureEnds
        if release.late:
            self.telemetry.count("late_frames")
        if release.gap_s is not None:
            self._rate.warn("gap", "%s: a gap of %.3g s between frames; going on from the next frame",
                            self.source.name, release.gap_s)
        return release.at

    def _source_error(self, error: str) -> NoReturn:
        """End the run with the source's own error (the user's input, exit 2)."""
        self.error = error
        self.source_failed = True
        raise _CaptureEnds

    def _would_wait_long(self, now: float) -> bool:
        """True when the inference stage is expected to stay busy longer than ``max_wait_s``."""
        limit = self.config.max_wait_s
        started, ema = self._infer_started, self._infer_ema
        if limit is None or started is None or ema is None:
            return False
        return ema - (now - started) > limit

    def _close_source(self) -> None:
        try:
            self.source.close()
        except Exception as exc:    # a device that fails while closing is already gone
            self._rate.warn("close", "%s: closing failed (%s)", self.source.name, exc)

    def _drain(self, slot):
        """Items from a hand-off until it is closed, or until a stop with nothing waiting."""
        while True:
            try:
                item = slot.get(0.05)
            except Closed:
                return
            if item is None:
                if self.stop_event.is_set():
                    return
                continue
            yield item

    def _inference_loop(self) -> None:
        tel, est = self.telemetry, self.estimator
        assert est is not None
        try:
            for item in self._drain(self._frames):
                t0 = time.perf_counter()
                self._infer_started = t0
                try:
                    frame = est.process(item.payload, item.t)
                except Exception as exc:
                    tel.count("bad_frames")
                    self._rate.warn("infer", "inference failed on a frame (%s); skipped", exc)
                    continue
                finally:
                    self._infer_started = None
                dt = time.perf_counter() - t0
                # A running estimate of one inference, for the capture stage's drop decision.
                self._infer_ema = dt if self._infer_ema is None else 0.8 * self._infer_ema + 0.2 * dt
                tel.latency("inference", dt)
                if not valid_landmarks(frame):
                    tel.count("bad_frames")
                    self._rate.warn("nan", "inference gave invalid landmarks (NaN or wrong shape); frame skipped")
                    continue
                frame, dropped = drop_bad_hands(frame)
                if dropped:
                    tel.count("bad_hands")
                    self._rate.warn("hand", "inference gave an invalid hand (NaN or wrong shape); hand skipped")
                tel.event("inferred")
                self._landmarks.put(Item(item.seq, item.t, dataclasses.replace(frame, t=item.t),
                                         item.available))
        finally:
            self._landmarks.close()

    def _solve_loop(self) -> None:
        tel, cfg = self.telemetry, self.config
        live = self.source.live
        fill = UntrackedFill(self._out_step)
        last_t = -float("inf")
        seq = 0
        try:
            while True:
                timeout = fill.timeout(time.perf_counter()) if live else 0.05
                self._take_calibration()
                try:
                    item = self._landmarks.get(timeout)
                except Closed:
                    return
                now = time.perf_counter()
                if item is None:
                    if self.stop_event.is_set():
                        return
                    down = live and (self._source_down.is_set() or now - self._last_input > cfg.stall_s)
                    if not fill.due(now, down):
                        continue
                    # The camera is away: an untracked frame, so the solver holds the last pose
                    # and then eases to rest while the outputs keep streaming.
                    frame = LandmarkFrame(max(now - self._t0, last_t), None)
                    item = Item(-1, frame.t, frame, now, synthetic=True)
                    tel.count("untracked_filled")
                else:
                    self._last_input = now
                frame = item.payload
                t0 = time.perf_counter()
                try:
                    pose = self.solver.solve(frame)
                except Exception as exc:
                    tel.count("solve_errors")
                    self._rate.warn("solve", "solver failed on a frame (%s); skipped", exc)
                    continue
                tel.latency("solve", time.perf_counter() - t0)
                if pose is not None and not _finite_pose(pose):
                    # Never on VMC, the WebSocket or a recording (a .vrma would refuse the whole
                    # session at stop): this frame is dropped and counted.
                    tel.count("nonfinite_dropped")
                    self._rate.warn("nonfinite", "the solver gave a non-finite pose; frame dropped")
                    continue
                if pose is None:
                    # The smoothing lag is filling: this frame's pose comes out with a later one.
                    tel.count("held")
                    if self.recorders and not item.synthetic:
                        self._rec_q.put(("landmarks", frame))
                    continue
                if pose.t < last_t:
                    pose.t = last_t
                last_t = pose.t
                if self.overlay is not None:
                    pose = self._overlaid(pose)
                tel.event("solved")
                # Live outputs first: the recorder thread then competes for the GIL after the
                # send stage has been woken, not before.
                self._poses.put(Item(seq, pose.t, pose, item.available, item.synthetic))
                if self.recorders:
                    if not item.synthetic:
                        self._rec_q.put(("landmarks", frame))
                    self._rec_q.put(("pose", pose))
                seq += 1
        finally:
            self._poses.close()
            self._flush_solver(last_t)
            self._rec_q.put(None)

    def _overlaid(self, pose: Pose) -> Pose:
        try:
            out = self.overlay(pose)
        except Exception as exc:
            self.telemetry.count("overlay_errors")
            self._rate.warn("overlay", "merging received VMC values failed (%s); the pose goes out as solved", exc)
            return pose
        if out is None or not _finite_pose(out):
            self.telemetry.count("overlay_errors")
            return pose
        return out

    def _flush_solver(self, last_t: float) -> None:
        """The poses a smoothing lag still holds, into the recordings (oldest first)."""
        flush = getattr(self.solver, "flush", None)
        if flush is None:
            return
        try:
            poses = flush()
        except Exception as exc:
            self.telemetry.count("solve_errors")
            log.warning("solver failed to flush its last frames (%s); they are not recorded", exc)
            return
        if not self.recorders:
            return
        for pose in poses:
            if not _finite_pose(pose):
                self.telemetry.count("nonfinite_dropped")
                continue
            if pose.t < last_t:
                pose.t = last_t
            last_t = pose.t
            self._rec_q.put(("pose", pose))

    def _send_loop(self) -> None:
        tel = self.telemetry
        try:
            for item in self._drain(self._poses):
                t0 = time.perf_counter()
                for out in self.outputs:
                    try:
                        out.send(item.payload)
                    except Exception as exc:
                        tel.count(f"{out.name}_errors")
                        self._rate.warn(f"out-{out.name}", "%s output failed (%s); frame not sent there", out.name, exc)
                t1 = time.perf_counter()
                tel.latency("send", t1 - t0)
                if not item.synthetic:
                    tel.latency("capture_to_send", t1 - item.available)
                tel.event("sent")
        finally:
            self._done.set()

    def _record_loop(self) -> None:
        recs = self.recorders
        while True:
            msg = self._rec_q.get()
            if msg is None:
                return
            kind, obj = msg
            for i, r in enumerate(recs):
                if i in self._disabled_recorders:
                    continue
                try:
                    if kind == "pose":
                        r.write_pose(obj)
                    elif r.wants_landmarks:
                        r.write_landmarks(obj)
                except Exception as exc:
                    # A full disk or a vanished folder: stop this recording, keep the show going.
                    self._disabled_recorders[i] = f"{r.path}: recording stopped: {exc}"
                    log.error("%s: recording stopped: %s", r.path, exc)
                    self.telemetry.count("record_errors")

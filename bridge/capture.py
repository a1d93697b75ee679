"""The capture stage's decisions, apart from its thread: when a frame leaves, what ``t`` it carries,
when a live source is retried and when it is given up.

Each piece is a small object fed the instants it needs (seconds, on whatever clock the caller
injects: ``time.perf_counter`` in the pipeline, a counter in tests), so a test drives it without
threads or sleeping:

- :class:`SourceClock` stamps frames with the pipeline's ``t``: a file's own timestamps, shifted by
  one period per loop; a camera's wall clock since the start. Never backwards.
- :class:`Pacer` releases the frames of a paced source (a file) at ``t / speed`` of real time.
- :class:`ReconnectPolicy` says how long a live source (a camera) waits before the next try, when
  a run of bad frames means "reconnect", and when a source that never delivered is given up.
- :class:`UntrackedFill` times the untracked frames that keep the outputs streaming while a live
  source is away (the solve stage asks it).

The stages themselves (``bridge.pipeline.Pipeline._capture_loop``, ``_solve_loop``) read,
validate and hand off; they own no timing rule of their own.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Literal

#: What ``/status`` reports as ``source_state``: before the first open; delivering; down and being
#: retried (a camera away); at its end (a file that does not loop).
SourceState = Literal["starting", "running", "reconnecting", "ended"]


class SourceClock:
    """The pipeline's ``t`` (seconds) for each frame of one source.

    ``live``: ``t`` is the caller's ``since_start`` (a camera's own timestamps are not trusted
    across reconnects). Otherwise ``t`` is the frame's own time plus an offset that grows by one
    period per loop: after :meth:`rewind` the next frame lands one of the file's own frame
    intervals after the last frame stamped — the latest step between two successive frames, or
    ``step`` (1 / the source's fps) until one has been seen. ``t`` never decreases: a clock that
    steps back is held at the last ``t``.
    """

    def __init__(self, live: bool, step: float):
        self.live = live
        self.step = step
        self.last: float | None = None      # the last t stamped
        self._offset = 0.0                  # added to the source's t (grows per loop)
        self._rebase = False                # after a rewind: map the next frame to last + one step
        self._prev_raw: float | None = None  # the previous frame's own t
        self._raw_step: float | None = None  # the file's own latest frame spacing

    @property
    def started(self) -> bool:
        """Whether a frame has been stamped (a file of only bad frames must not loop for ever)."""
        return self.last is not None

    @property
    def rewinding(self) -> bool:
        """Between :meth:`rewind` and the next frame stamped."""
        return self._rebase

    def rewind(self) -> None:
        """The source starts over (``--loop``): its next frame continues after the last one."""
        self._rebase = True

    def stamp(self, raw_t: float, since_start: float) -> float:
        """``t`` for a frame whose own time is ``raw_t``, read ``since_start`` seconds after the
        pipeline started."""
        if self.live:
            t = since_start
        else:
            if self._rebase:
                step = self._raw_step or self.step
                self._offset = (self.last + step) - raw_t if self.last is not None else 0.0
                self._rebase = False
            elif self._prev_raw is not None and raw_t > self._prev_raw:
                self._raw_step = raw_t - self._prev_raw
            self._prev_raw = raw_t
            t = raw_t + self._offset
        if self.last is not None and t < self.last:
            t = self.last
        self.last = t
        return t


@dataclass(frozen=True)
class Release:
    """When :class:`Pacer` let a frame go. ``at``: the clock instant (the frame's "available"
    time, where capture→send starts); ``late``: the replay had fallen behind by more than
    ``late_reanchor_s`` and the schedule restarts at this frame; ``gap_s``: source seconds of a gap
    longer than ``max_gap_s`` that was skipped (the schedule restarts too), else None."""

    at: float
    late: bool = False
    gap_s: float | None = None


class Pacer:
    """Releases the frames of a paced source at real time divided by ``speed``.

    The schedule is anchored at the first frame after :meth:`restart` (clock instant ``c0``, frame
    time ``t0``): a frame of time ``t`` is due at ``c0 + (t - t0) / speed``. ``wait(seconds)``
    sleeps and returns True when the run is stopping (``threading.Event.wait``); it is asked to
    wake early by the lateness its timer has shown (learnt, at most :attr:`MAX_EARLY` s), so frames
    leave on schedule. A frame more than ``late_reanchor_s`` overdue (decoding fell behind) is
    released at once and the schedule restarts there — a live show wants now, not catch-up; a
    frame due more than ``max_gap_s`` from now (a file's timestamp jump of days) is released at
    once too, rather than stalling the replay (or overflowing the timer).
    """

    #: The most a timed wait is shortened to make up for its timer's lateness (seconds).
    MAX_EARLY = 0.002

    def __init__(self, speed: float, max_gap_s: float, late_reanchor_s: float,
                 clock: Callable[[], float], wait: Callable[[float], bool]):
        if not speed > 0:
            raise ValueError("speed must be > 0")
        self.speed, self.max_gap_s, self.late_reanchor_s = speed, max_gap_s, late_reanchor_s
        self._clock, self._wait = clock, wait
        self._anchor: tuple[float, float] | None = None   # (clock instant, t) the schedule counts from
        self.early = 0.0        # how much earlier than due the next wait ends (learnt lateness)

    def restart(self) -> None:
        """Anchor the schedule at the next frame (a source opened afresh; not after a rewind,
        whose times run on)."""
        self._anchor = None

    def release(self, t: float) -> Release | None:
        """Wait until the frame of time ``t`` is due; when it left, or None when stopping."""
        now = self._clock()
        if self._anchor is None:
            self._anchor = (now, t)
        due = self._anchor[0] + (t - self._anchor[1]) / self.speed
        gap = None
        late = False
        if due - now > self.max_gap_s:
            gap = (due - now) * self.speed
            self._anchor, due = (now, t), now
        if due > now:
            if self._wait(max(0.0, due - now - self.early)):
                return None
            lateness = self._clock() - due
            self.early = min(self.MAX_EARLY, max(0.0, self.early + 0.1 * lateness))
        elif now - due > self.late_reanchor_s:
            late = True
            self._anchor, due = (now, t), now
        # A wait that ended early (see ``early``) releases the frame now, not at its due time:
        # it is available when it leaves, so capture→send never reads negative.
        return Release(min(due, self._clock()), late, gap)


def problem_line(name: str, exc: BaseException) -> str:
    """One line for why source ``name`` failed to open: the exception's text, led by the name
    unless it already is."""
    msg = str(exc) or f"cannot open ({type(exc).__name__})"
    return msg if msg.startswith(name) else f"{name}: {msg}"


class ReconnectPolicy:
    """When a live source (a camera) is tried again, and when it is given up.

    Each failure (:meth:`failed`: open refused, read raised, stream ended) costs one try and a
    wait that doubles from ``backoff_min`` to at most ``backoff_max`` seconds; a good frame
    (:meth:`frame_ok`) resets it. ``max_bad_in_row`` bad frames in a row since the last open mean
    "reconnect" (:meth:`bad_frame`). ``give_up_s``: a source that has not delivered one good
    frame this many seconds after the start is given up (:meth:`give_up`), with the latest reason
    (:attr:`problem`); None, or once it has delivered: retried for ever.
    """

    def __init__(self, name: str, backoff_min: float, backoff_max: float, max_bad_in_row: int,
                 give_up_s: float | None = None):
        self.backoff_min, self.backoff_max = backoff_min, backoff_max
        self.max_bad_in_row, self.give_up_s = max_bad_in_row, give_up_s
        self.delay = backoff_min        # the wait after the next failure (seconds)
        self.tries = 0                  # failures so far
        self.opens = 0                  # successful opens so far
        self.bad_run = 0                # bad frames since the last good frame or open
        self.delivered = False          # a good frame has arrived
        self.problem = f"{name}: no frame yet"   # why it has not delivered: the latest reason

    def opened(self) -> None:
        self.opens += 1
        self.bad_run = 0

    def failed(self, problem: str) -> float:
        """A try failed because of ``problem`` (one line): seconds to wait before the next one."""
        self.tries += 1
        self.problem = problem
        delay, self.delay = self.delay, min(self.delay * 2, self.backoff_max)
        return delay

    def frame_ok(self) -> None:
        self.bad_run = 0
        self.delay = self.backoff_min
        self.delivered = True

    def bad_frame(self, problem: str) -> bool:
        """A bad frame arrived; True when it makes ``max_bad_in_row`` in a row (reconnect)."""
        self.bad_run += 1
        self.problem = problem
        return self.bad_run >= self.max_bad_in_row

    def give_up(self, elapsed: float) -> str | None:
        """The one-line error to end the run with, ``elapsed`` seconds after the start; None to
        go on."""
        if self.give_up_s is None or self.delivered or elapsed < self.give_up_s:
            return None
        tries = f"{self.tries} {'try' if self.tries == 1 else 'tries'}"
        return f"{self.problem} (gave up after {tries} in {self.give_up_s:g} s)"


class UntrackedFill:
    """When the solve stage makes an untracked frame while a live source is down, so that every
    output keeps streaming at ``step`` seconds (1 / the output rate) and the avatar holds, then
    eases to rest.

    Frames are due on a steady grid from the last instant the source was seen up, so the first
    untracked frame comes as soon as it is seen down. A stage that was late for a while gets two
    frames of catch-up at most (the grid restarts one step before now), never a burst.
    """

    #: The shortest wait for input (seconds): polling the next due frame closer than this is moot.
    MIN_WAIT = 0.0005

    def __init__(self, step: float):
        self.step = step
        self._next = 0.0        # clock instant the next untracked frame is due

    def timeout(self, now: float) -> float:
        """How long to wait for input at ``now`` before asking :meth:`due` again."""
        return min(self.step, max(self.MIN_WAIT, self._next - now))

    def due(self, now: float, down: bool) -> bool:
        """No input came by ``now``; whether to make an untracked frame (``down``: the source is
        away)."""
        if not down:
            self._next = now
            return False
        if now < self._next:
            return False
        self._next = max(self._next + self.step, now - self.step)
        return True

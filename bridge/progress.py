"""Progress of a long conversion, on stderr.

On a terminal: one line redrawn in place — the stage, frames done of the total, frames per second
and the time left — once the work has run for a second (shorter work shows nothing), at most five
times a second. Anywhere else (a log file, a pipe) nothing while it runs, so logs get no ``\\r``
lines: the caller prints one line at the end, with :meth:`Progress.summary`'s numbers.
"""
from __future__ import annotations

import os
import sys
import time
from typing import Callable, TextIO


def clock_text(seconds: float) -> str:
    """``m:ss``, or ``h:mm:ss`` from an hour on."""
    s = max(0, int(round(seconds)))
    h, rest = divmod(s, 3600)
    return f"{h}:{rest // 60:02d}:{rest % 60:02d}" if h else f"{rest // 60}:{rest % 60:02d}"


def _frames(n: int) -> str:
    return f"{n} frame" + ("" if n == 1 else "s")


class Progress:
    """Follows one conversion: the work names its stages (:meth:`stage`) and, in a counting
    stage (inference, frame by frame), reports its frames (:meth:`step`).

    ``stream``: default stderr. ``enabled``: False draws nothing anywhere. ``tty``: whether
    ``stream`` is a terminal (default: ask it). ``delay_s``: nothing is drawn before the work has
    run this long. Times are seconds of ``clock`` (monotonic).
    """

    def __init__(self, stream: TextIO | None = None, *, enabled: bool = True, tty: bool | None = None,
                 delay_s: float = 1.0, interval_s: float = 0.2, clock: Callable[[], float] = time.monotonic):
        self.stream = stream if stream is not None else sys.stderr
        if tty is None:
            isatty = getattr(self.stream, "isatty", None)
            tty = bool(isatty and isatty())
        self.live = enabled and tty
        self.delay_s, self.interval_s, self._clock = delay_s, interval_s, clock
        self.t0 = clock()
        self.stage_name = ""
        self.counting = False            # the current stage reports frames
        self.total: int | None = None    # frames the last counting stage expects (None: unknown)
        self.done = 0                    # frames it has reported
        self._since = self.t0            # when it began
        self._until: float | None = None  # when it ended (a later stage began)
        self._last_draw = -float("inf")
        self._drawn = False

    # ---- what the work reports -------------------------------------------------------------------
    def stage(self, name: str, *, total: int | None = None, counting: bool = False) -> None:
        """A new stage (``"inference"``, ``"solving"``, ``"writing"``…). ``counting``: it reports
        its frames with :meth:`step`, ``total`` of them if known (frames, fps and time left are shown)."""
        now = self._clock()
        if self.counting and self._until is None:
            self._until = now
        self.stage_name, self.counting = name, counting
        if counting:
            self.total, self.done, self._since, self._until = total, 0, now, None
        self._draw(force=True)

    def step(self, n: int = 1) -> None:
        """``n`` more frames done in the counting stage."""
        self.done += n
        self._draw()

    # ---- what the caller asks --------------------------------------------------------------------
    @property
    def elapsed(self) -> float:
        """Seconds since the conversion began."""
        return self._clock() - self.t0

    def rate(self) -> float | None:
        """Frames per second of the (last) counting stage; None before its first frame."""
        dt = (self._until if self._until is not None else self._clock()) - self._since
        return self.done / dt if self.done and dt > 0 else None

    def summary(self) -> str:
        """The counting stage's numbers for the final line, e.g. ``900 frames in 31.2 s, 28.8 fps``."""
        dt = (self._until if self._until is not None else self._clock()) - self._since
        r = self.rate()
        return f"{_frames(self.done)} in {dt:.1f} s" + (f", {r:.1f} fps" if r else "")

    def where(self) -> str:
        """Where the work stands, for a message after Ctrl+C: ``after 120 of 900 frames`` in a
        counting stage, else ``while solving``."""
        if self.counting:
            return f"after {self.done} of {self.total} frames" if self.total else f"after {_frames(self.done)}"
        return f"while {self.stage_name}" if self.stage_name else "at the start"

    def clear(self) -> None:
        """Erase the drawn line (before anything else is printed); a later report draws it again."""
        if self._drawn:
            self.stream.write("\r\x1b[K")
            self.stream.flush()
            self._drawn = False

    # ---- drawing ---------------------------------------------------------------------------------
    def text(self) -> str:
        """The line shown, e.g. ``posebridge: inference 120/900 frames (13%), 29.5 fps, 0:26 left``."""
        if not self.counting:
            return f"posebridge: {self.stage_name}…"
        head = f"posebridge: {self.stage_name} {self.done}"
        head += f"/{self.total} frames ({min(100, 100 * self.done // self.total)}%)" if self.total else " frames"
        parts = [head]
        r = self.rate()
        if r:
            parts.append(f"{r:.1f} fps")
            if self.total and self.total > self.done:
                parts.append(f"{clock_text((self.total - self.done) / r)} left")
        return ", ".join(parts)

    def _draw(self, force: bool = False) -> None:
        if not self.live:
            return
        now = self._clock()
        if now - self.t0 < self.delay_s or (not force and now - self._last_draw < self.interval_s):
            return
        self._last_draw = now
        try:
            width = os.get_terminal_size(self.stream.fileno()).columns or 80   # 0: a terminal that never said
        except (OSError, ValueError, AttributeError):
            width = 80
        # Marked drawn first: Ctrl+C may land inside the write, and clear() must still erase it.
        self._drawn = True
        # One row: a line that wraps cannot be redrawn with \r.
        self.stream.write("\r" + self.text()[: max(10, width - 1)] + "\x1b[K")
        self.stream.flush()

"""Repeated log lines, bounded: the first of a kind is logged, then at most one per period, and the
line that passes says how many were held back (``"… (and 41 more like it)"``)."""
from __future__ import annotations

import logging
import threading
import time


class RateLog:
    """Logs the first occurrence of a kind of problem (``key``), then at most once per ``period``
    seconds; thread-safe. At most ``max_keys`` kinds are remembered (a flood of distinct keys
    cannot grow it). ``clock`` is injectable for tests."""

    def __init__(self, logger: logging.Logger, period: float = 5.0, clock=time.monotonic, max_keys: int = 256):
        self.logger, self.period, self.clock, self.max_keys = logger, period, clock, max_keys
        self._last: dict[str, float] = {}
        self._suppressed: dict[str, int] = {}
        self._lock = threading.Lock()

    def log(self, level: int, key: str, msg: str, *args) -> bool:
        """Log ``msg % args`` at ``level`` unless ``key`` was logged less than ``period`` ago;
        whether it was logged."""
        now = self.clock()
        with self._lock:
            if now - self._last.get(key, -1e18) < self.period:
                self._suppressed[key] = self._suppressed.get(key, 0) + 1
                return False
            if len(self._last) >= self.max_keys and key not in self._last:
                self._last.clear()
                self._suppressed.clear()
            n = self._suppressed.pop(key, 0)
            self._last[key] = now
        self.logger.log(level, msg + (f" (and {n} more like it)" if n else ""), *args)
        return True

    def warn(self, key: str, msg: str, *args) -> bool:
        return self.log(logging.WARNING, key, msg, *args)

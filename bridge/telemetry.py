"""Live pipeline telemetry: per-stage latency, frame rates and fault counters.

Latencies are wall-clock milliseconds measured with ``time.perf_counter``:

- ``capture``: time spent reading one frame from the source (decode/parse; for a camera this
  includes waiting for the device's next frame, which is the frame interval, not a delay).
- ``inference``: ``PoseEstimator.process`` on one image (absent for landmark replays).
- ``solve``: ``Solver.solve`` on one landmark frame.
- ``send``: handing one pose to every live output (VMC datagrams + WebSocket publish).
- ``capture_to_send``: from the moment a frame was available (a paced file's due time, or the end
  of a camera read) to the end of its send — every queue wait included. This is the end-to-end
  latency the targets are stated in.

Counters are faults and drops, plus ``held``: frames whose pose a fixed smoothing lag holds back
(it comes out with a later frame; not a drop, not a fault). ``info`` carries descriptive state:
the source, the outputs, and ``smoothing`` (``{"mode", "lag", "strength"}``, set by ``run``).

Rates (``fps``) are events per second over the last :data:`WINDOW_S` seconds. Everything is
thread-safe; :meth:`Telemetry.snapshot` is what the WebSocket hello/status messages and HTTP
``/status`` carry.
"""
from __future__ import annotations

import threading
import time
from collections import deque

import numpy as np

STAGES: tuple[str, ...] = ("capture", "inference", "solve", "send", "capture_to_send")
RATES: tuple[str, ...] = ("captured", "inferred", "solved", "sent")
#: Counters that are neither faults nor drops, left out of the log line's fault list.
NOT_FAULTS: tuple[str, ...] = ("held",)
#: Seconds of history used for rates and latency statistics.
WINDOW_S = 5.0
_MAX_SAMPLES = 1024


class Telemetry:
    """Collects samples from the pipeline threads; cheap to feed (one deque append under a lock)."""

    def __init__(self, clock=time.perf_counter):
        self._clock = clock
        self._lock = threading.Lock()
        self.started = clock()
        self._lat: dict[str, deque] = {s: deque(maxlen=_MAX_SAMPLES) for s in STAGES}
        self._events: dict[str, deque] = {r: deque(maxlen=_MAX_SAMPLES) for r in RATES}
        self.counters: dict[str, int] = {}
        self.info: dict[str, object] = {}

    def latency(self, stage: str, seconds: float) -> None:
        """Record one latency sample (seconds) for ``stage``."""
        now = self._clock()
        with self._lock:
            self._lat[stage].append((now, seconds))

    def event(self, rate: str, n: int = 1) -> None:
        """Count one frame through ``rate`` (``captured``, ``inferred``, ``solved``, ``sent``)."""
        now = self._clock()
        with self._lock:
            self._events[rate].append(now)
            self.counters[rate] = self.counters.get(rate, 0) + n

    def count(self, name: str, n: int = 1) -> None:
        """Bump a fault/drop counter (``bad_frames``, ``dropped_solve``, ``vmc_errors``, …)."""
        with self._lock:
            self.counters[name] = self.counters.get(name, 0) + n

    def set_info(self, **kw) -> None:
        """Descriptive state: source name and state, outputs, … (JSON-serialisable values)."""
        with self._lock:
            self.info.update(kw)

    def latencies(self, stage: str) -> np.ndarray:
        """All retained samples of ``stage`` in milliseconds (oldest first)."""
        with self._lock:
            return np.array([v for _, v in self._lat[stage]], dtype=np.float64) * 1e3

    def snapshot(self) -> dict:
        """JSON-ready state: ``{"uptime_s", "fps": {...}, "latency_ms": {stage: {median, p95, max, n}},
        "counters": {...}, ...info}``. Statistics cover the last :data:`WINDOW_S` seconds."""
        now = self._clock()
        lo = now - WINDOW_S
        with self._lock:
            lat = {s: [v for t, v in d if t >= lo] for s, d in self._lat.items()}
            ev = {r: [t for t in d if t >= lo] for r, d in self._events.items()}
            counters = dict(self.counters)
            info = dict(self.info)
        span = min(WINDOW_S, now - self.started)
        fps = {}
        for r, ts in ev.items():
            # Rate over the span actually covered, so a young pipeline does not under-report.
            fps[r] = round((len(ts) - 1) / (ts[-1] - ts[0]), 2) if len(ts) >= 2 and ts[-1] > ts[0] else 0.0
            if span <= 0:
                fps[r] = 0.0
        latency = {}
        for s, vals in lat.items():
            if vals:
                a = np.asarray(vals) * 1e3
                latency[s] = {"median": round(float(np.median(a)), 3), "p95": round(float(np.percentile(a, 95)), 3),
                              "max": round(float(a.max()), 3), "n": len(vals)}
        return {"uptime_s": round(now - self.started, 2), "fps": fps, "latency_ms": latency,
                "counters": counters, **info}

    def summary_line(self) -> str:
        """One log line: rates and median latencies."""
        s = self.snapshot()
        lat = s["latency_ms"]
        parts = [f"{s['fps'].get('sent', 0.0):.1f} fps out"]
        for stage in STAGES:
            if stage in lat:
                parts.append(f"{stage} {lat[stage]['median']:.2f} ms")
        c = s["counters"]
        faults = [f"{k} {v}" for k, v in sorted(c.items()) if k not in RATES and k not in NOT_FAULTS and v]
        if s.get("source_state") not in (None, "running"):
            faults.insert(0, f"source {s['source_state']}")
        return ", ".join(parts) + (f" | {', '.join(faults)}" if faults else "")

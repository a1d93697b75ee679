"""``posebridge bench pipeline``: capture→send latency and CPU use of the live pipeline.

Runs the real pipeline in-process (``bridge.pipeline.Pipeline`` with the real solver, a real
``VmcSender`` to a loopback UDP port and a real ``WsServer``), on

1. the bundled sample recording replayed at its own 30 fps, always;
2. a video through pose inference, when the models are installed: by default
   ``recordings/pose_squats.mp4``, the real squats clip that ships with posebridge (recordings/NOTICE).
   The clip is a 5 fps video, so it is played at ``--video-fps`` (30) — speed 6 — to load the
   pipeline like a 30 fps camera; it loops for the run's length. It runs twice: with hand
   tracking (the default of ``run``; the fingers solved and sent) and without (``--no-hands``),
   each with the share of frames in which hands were found.

and prints per-stage medians (see ``bridge.telemetry`` for what each stage measures), the
capture→send median and p95, the output rate, drops and CPU use (process CPU seconds per wall
second: 100 % = one core busy; this machine's core count is printed beside it).

``--soak SECONDS --clients N``: the replay looping for that long with N WebSocket clients reading
the stream and a pose journal, reporting RSS at the start (after a warm-up) and the end, the
frames each client got, and whether the journal is complete (one frame per 1/30 s, none missing).
"""
from __future__ import annotations

import argparse
import asyncio
import json
import os
import shutil
import socket
import tempfile
import threading
import time
from pathlib import Path

import numpy as np

from posebridge.bench.inference import DEFAULT_VIDEO
from posebridge.errors import UserError
from posebridge.pipeline import FnOutput, Pipeline, PipelineConfig
from posebridge.sources import SAMPLE_RECORDING, ImageSource, LandmarkReplay, SourceUnavailable, load_estimator
from posebridge.telemetry import Telemetry
from posebridge.core.skeleton import default_skeleton
from posebridge.core.solver import Solver, SolverConfig

TARGET_REPLAY_MS = 2.0
TARGET_INFERENCE_MS = 35.0          # body only (--no-hands)
TARGET_HANDS_MS = 45.0              # body and both hands (issue 15)
TARGET_FACE_MS = 50.0               # body, both hands and the face: everything on (issue 16)


class _CountHands:
    """The estimator, counting the frames it found a person and each hand in."""

    def __init__(self, est):
        self.est = est
        self.frames = self.person = self.left = self.right = 0

    def process(self, image, t):
        f = self.est.process(image, t)
        self.frames += 1
        self.person += f.world is not None
        self.left += f.left_hand is not None
        self.right += f.right_hand is not None
        return f

    def close(self) -> None:
        self.est.close()

    def report(self) -> dict:
        n = max(self.frames, 1)
        return {"frames_inferred": self.frames, "person_percent": round(100 * self.person / n, 1),
                "left_hand_percent": round(100 * self.left / n, 1),
                "right_hand_percent": round(100 * self.right / n, 1)}


def rss_mb() -> float:
    """Resident set size of this process in MB (Linux /proc; 0 elsewhere)."""
    try:
        for line in Path("/proc/self/status").read_text().splitlines():
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024.0
    except OSError:
        pass
    return 0.0


class _Sinks:
    """A VMC sender to a bound loopback port nobody reads (the send path is complete; no reader
    burns CPU in this process) and a WebSocket server on a free port."""

    def __init__(self, skeleton, ws: bool = True):
        from posebridge.vmc_sender import VmcSender
        self.rx = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.rx.bind(("127.0.0.1", 0))
        self.vmc = VmcSender([self.rx.getsockname()], skeleton)
        self.outputs = [FnOutput("vmc", self.vmc.send)]
        self.ws = None
        if ws:
            from posebridge.ws_server import WsServer
            self.ws = WsServer("127.0.0.1", 0, None, {"format": "posebridge.pose", "version": 1}, None).start()
            self.outputs.append(FnOutput("ws", self.ws.publish))

    def close(self) -> None:
        self.vmc.close()
        self.rx.close()
        if self.ws is not None:
            self.ws.stop()


def _measure(source, estimator, seconds: float, speed: float, loop: bool, recorders=(), ws=True,
             during=None, solver_config: SolverConfig | None = None) -> dict:
    skel = default_skeleton()
    sinks = _Sinks(skel, ws)
    tel = Telemetry()
    pipe = Pipeline(source, Solver(skel, solver_config or SolverConfig()), sinks.outputs, list(recorders), estimator, tel,
                    PipelineConfig(speed=speed, loop=loop, log_interval=0))
    extra = during(sinks) if during else None
    try:
        w0, c0 = time.perf_counter(), time.process_time()
        res = pipe.run(seconds)
        wall, cpu = time.perf_counter() - w0, time.process_time() - c0
    finally:
        if extra is not None:
            extra.stop()
        sinks.close()
    out = {"seconds": round(wall, 2), "reason": res.reason, "cpu_percent_of_one_core": round(100 * cpu / wall, 1),
           "cores": os.cpu_count(), "counters": dict(tel.counters)}
    out["fps_out"] = round(tel.counters.get("sent", 0) / wall, 2)
    try:
        out["load_average"] = round(os.getloadavg()[0], 2)   # timings depend on what else runs here
    except (AttributeError, OSError):
        pass
    for stage in ("capture", "inference", "solve", "send", "capture_to_send"):
        a = tel.latencies(stage)
        if a.size:
            out[stage] = {"median_ms": round(float(np.median(a)), 3), "p95_ms": round(float(np.percentile(a, 95)), 3),
                          "n": int(a.size)}
    if extra is not None:
        out.update(extra.report())
    return out


class _Clients:
    """N websockets clients in one asyncio thread, each counting the pose messages it receives."""

    def __init__(self, url: str, n: int):
        self.url, self.n = url, n
        self.counts = [0] * n
        self._stop = threading.Event()
        self._th = threading.Thread(target=lambda: asyncio.run(self._main()), daemon=True)
        self._th.start()

    async def _one(self, i: int) -> None:
        from websockets.asyncio.client import connect
        async with connect(self.url, max_size=None) as ws:
            while not self._stop.is_set():
                try:
                    msg = await asyncio.wait_for(ws.recv(), 0.5)
                except asyncio.TimeoutError:
                    continue
                if '"pose"' in msg[:40]:
                    self.counts[i] += 1

    async def _main(self) -> None:
        await asyncio.gather(*(self._one(i) for i in range(self.n)), return_exceptions=True)

    def stop(self) -> None:
        self._stop.set()
        self._th.join(5)

    def report(self) -> dict:
        return {"client_frames": list(self.counts)}


def _soak(seconds: float, clients: int) -> dict:
    from posebridge.recorders import PoseRecorder
    from posebridge.protocols.pose_file import PoseHeader, read_pose_file
    tmp = Path(tempfile.mkdtemp(prefix="posebridge-soak-"))
    journal = tmp / "soak.pose.jsonl"
    rec = PoseRecorder(journal, PoseHeader())
    rss: list[tuple[float, float]] = []
    holder = {}

    class During:
        def __init__(self, sinks):
            self.clients = _Clients(sinks.ws.ws_url, clients)
            self._stop = threading.Event()
            self._th = threading.Thread(target=self._sample, daemon=True)
            self._th.start()

        def _sample(self):
            t0 = time.perf_counter()
            while not self._stop.wait(1.0 if time.perf_counter() - t0 < 10 else 10.0):
                rss.append((time.perf_counter() - t0, rss_mb()))

        def stop(self):
            self._stop.set()
            self.clients.stop()
            rss.append((rss[-1][0] if rss else 0.0, rss_mb()))

        def report(self):
            return self.clients.report()

    def during(sinks):
        holder["d"] = During(sinks)
        return holder["d"]

    out = _measure(LandmarkReplay(SAMPLE_RECORDING), None, seconds, 1.0, True, [rec], True, during)
    _, poses = read_pose_file(journal)
    ts = np.array([p.t for p in poses])
    steps = np.diff(ts)
    # Warm-up: the first 5 s (imports, first connections, allocator growth) are not "start".
    start = next((m for t, m in rss if t >= 5.0), rss[0][1] if rss else 0.0)
    out.update({"rss_start_mb": round(start, 1), "rss_end_mb": round(rss[-1][1], 1) if rss else 0.0,
                "rss_max_mb": round(max(m for _, m in rss), 1) if rss else 0.0,
                "journal_frames": len(poses), "solved": out["counters"].get("solved", 0),
                "journal_missing": int(np.sum(np.round(steps * 30) - 1)) if steps.size else 0})
    shutil.rmtree(tmp, ignore_errors=True)   # an hour's journal is ~150 MB of /tmp
    out["rss_delta_mb"] = round(out["rss_end_mb"] - out["rss_start_mb"], 1)
    return out


def _print(name: str, r: dict, target: float | None) -> None:
    print(f"{name}: {r['seconds']} s, {r['fps_out']} fps out, CPU {r['cpu_percent_of_one_core']} % of one core "
          f"({r['cores']} cores, load average {r.get('load_average', '?')}: other processes share them)")
    for stage in ("capture", "inference", "solve", "send"):
        if stage in r:
            print(f"  {stage:<16} median {r[stage]['median_ms']:7.3f} ms   p95 {r[stage]['p95_ms']:7.3f} ms")
    if "capture_to_send" in r:
        m = r["capture_to_send"]["median_ms"]
        verdict = "" if target is None else f"   target ≤ {target:g} ms: {'met' if m <= target else 'NOT met'}"
        print(f"  capture→send     median {m:7.3f} ms   p95 {r['capture_to_send']['p95_ms']:7.3f} ms{verdict}")
    c = {k: v for k, v in r["counters"].items() if k not in ("captured", "inferred", "solved", "sent") and v}
    if c:
        print("  " + ", ".join(f"{k} {v}" for k, v in sorted(c.items())))


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(prog="posebridge bench pipeline",
                                 description="Capture→send latency and CPU use of the live pipeline (real solver, "
                                             "VMC to a loopback port, WebSocket server): the bundled sample "
                                             "replayed, then a video through pose inference.")
    ap.add_argument("--seconds", type=float, default=10.0, metavar="S", help="length of each run, seconds (default 10)")
    ap.add_argument("--video", default=str(DEFAULT_VIDEO),
                    help="video for the inference run, looped (default: the bundled %(default)s)")
    ap.add_argument("--video-fps", type=float, default=30.0, metavar="FPS",
                    help="rate the video is played at, like a camera at that rate (default 30)")
    ap.add_argument("--no-video", action="store_true", help="skip the inference runs (the replay run only)")
    ap.add_argument("--no-hands", action="store_true",
                    help="only the inference run without hand tracking (default: with hands, then without)")
    ap.add_argument("--threads", type=int, default=None, metavar="N",
                    help="intra-op threads per onnxruntime session, as `run --threads` (default: the estimator's "
                         "choice: all cores, and on 2+ cores the hands and face two at a time on half the cores each)")
    ap.add_argument("--face", action="store_true",
                    help="track the face too in the run with hands, as `run` does by default (default: body and "
                         "hands only, the targets' case)")
    ap.add_argument("--soak", type=float, metavar="SECONDS",
                    help="instead: a memory soak, the sample replayed this long with WebSocket clients and a "
                         "pose journal (default: no soak)")
    ap.add_argument("--clients", type=int, default=5, metavar="N", help="WebSocket clients during --soak (default 5)")
    ap.add_argument("--json", action="store_true", help="print one JSON object instead of the report")
    a = ap.parse_args(argv)
    if a.threads is not None and a.threads < 1:
        raise UserError("--threads must be ≥ 1")
    if a.seconds <= 0 or a.video_fps <= 0 or (a.soak is not None and a.soak <= 0) or a.clients < 0:
        raise UserError("--seconds, --video-fps and --soak must be > 0, --clients ≥ 0")
    if not a.no_video and not a.soak and not Path(a.video).is_file():
        raise UserError(f"{a.video}: no such file (give --video PATH, or --no-video)")
    results: dict = {}
    if a.soak:
        r = _soak(a.soak, a.clients)
        results["soak"] = r
        if not a.json:
            _print(f"soak, {a.clients} WebSocket clients", r, None)
            print(f"  RSS start {r['rss_start_mb']} MB (after 5 s), end {r['rss_end_mb']} MB, delta "
                  f"{r['rss_delta_mb']:+} MB, max {r['rss_max_mb']} MB")
            print(f"  journal {r['journal_frames']} frames of {r['solved']} solved, {r['journal_missing']} missing; "
                  f"clients got {r['client_frames']} of {r['counters'].get('sent', 0)} sent")
        else:
            print(json.dumps(results))
        return 0
    r = _measure(LandmarkReplay(SAMPLE_RECORDING), None, a.seconds, 1.0, True)
    results["replay"] = r
    if not a.json:
        _print("replay (bundled sample, 30 fps, VMC + WebSocket)", r, TARGET_REPLAY_MS)
    runs = [("inference", False, TARGET_INFERENCE_MS)]
    if not a.no_hands:
        runs.insert(0, ("inference_hands", True, TARGET_FACE_MS if a.face else TARGET_HANDS_MS))
    for key, hands, target in runs if not a.no_video else ():
        what = ("body + hands" + (" + face" if a.face else "")) if hands else "body only, --no-hands"
        try:
            # As in `run`: the solver filters; hands=False only for the run without them.
            # The face (on by default in `run`) only with --face: issue 15's targets are body + hands.
            est = _CountHands(load_estimator(None, a.threads, None, smooth=False, hands=hands,
                                             face=a.face and hands))
            src = ImageSource(a.video)
            src.open()
            src.close()
            import cv2
            # The video opened above: its native rate, or None (0) where the container does not say.
            cap = cv2.VideoCapture(a.video)
            native = cap.get(cv2.CAP_PROP_FPS) or None
            cap.release()
            speed = a.video_fps / native if native else 1.0
            r = _measure(src, est, a.seconds, speed, True, solver_config=SolverConfig(hands=hands))
            r["video"] = {"path": a.video, "native_fps": native, "played_fps": a.video_fps, "speed": speed}
            r["hands"] = {"on": hands, **est.report()}
            results[key] = r
            if not a.json:
                native_txt = f"{native:g} fps" if native else "unknown fps"
                _print(f"video + inference, {what} ({Path(a.video).name}, {native_txt} played at "
                       f"{a.video_fps:g} fps)", r, target)
                h = r["hands"]
                print(f"  found in {h['frames_inferred']} frames: person {h['person_percent']} %, left hand "
                      f"{h['left_hand_percent']} %, right hand {h['right_hand_percent']} %")
        except SourceUnavailable as exc:
            results[key] = {"skipped": str(exc)}
            if not a.json:
                print(f"video + inference, {what}: skipped ({exc})")
    if a.json:
        print(json.dumps(results))
    return 0

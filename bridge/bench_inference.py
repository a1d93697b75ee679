"""``posebridge bench inference``: per-frame pose inference time (tracked and detector frames) and memory.

Decodes up to 120 frames of a video once (untimed), then runs BlazePose on onnxruntime over them:
IMAGE mode (detector + landmark model on every frame) for ``--detector-frames`` frames, and VIDEO
mode (the landmark model tracking from the previous frame; the detector only when tracking is
lost) for ``--frames`` frames, looping the clip with time rising at 30 fps. Prints the median and
p90 in milliseconds per frame and the process's resident memory (MiB) along the VIDEO run.

The default video is ``recordings/pose_squats.mp4``, a real woman squatting (720×1280, 65 frames;
see recordings/NOTICE), which ships with posebridge beside the bundled sample recording.
"""
from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

from posebridge.errors import UserError
from posebridge.sources import SAMPLE_RECORDING
from posebridge.protocols import FormatError

#: The benchmarks' footage (bench inference, bench pipeline): beside the bundled sample recording.
DEFAULT_VIDEO = SAMPLE_RECORDING.with_name("pose_squats.mp4")
#: MediaPipe's own PoseLandmarker VIDEO mode on the reference 2-core machine (BLAZEPOSE.md).
MEDIAPIPE_REFERENCE_MS = (18.0, 21.0)
#: Frames decoded and looped (decoding is not timed; the default clip has 65).
MAX_FRAMES = 120


def _rss_mb() -> float:
    """Resident set size of this process in MiB (Linux /proc; elsewhere the peak from resource)."""
    try:
        with open("/proc/self/statm") as fh:
            return int(fh.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2**20
    except (OSError, ValueError):
        import resource

        peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
        return peak / 2**20 if sys.platform == "darwin" else peak / 1024


def _load_frames(path: str, limit: int = MAX_FRAMES) -> list[np.ndarray]:
    """The first ``limit`` frames, decoded once (the benchmark loops them; decoding is not timed)."""
    from posebridge.inference import sources

    return [img for _, (_, img) in zip(range(limit), sources.open_frame_source(path))]


_MEDIAPIPE_SCRIPT = r"""
import sys, time, json, cv2, numpy as np
import mediapipe as mp
cap = cv2.VideoCapture(sys.argv[1]); frames = []
while True:
    ok, f = cap.read()
    if not ok: break
    frames.append(cv2.cvtColor(f, cv2.COLOR_BGR2RGB))
times = []
with mp.solutions.pose.Pose(static_image_mode=False, model_complexity=1) as pose:
    for rep in range(int(sys.argv[2])):
        for f in frames:
            t0 = time.perf_counter(); pose.process(f); times.append(time.perf_counter() - t0)
print(json.dumps({"median_ms": float(np.median(times[len(frames):] or times)) * 1000, "n": len(times)}))
"""


def _mediapipe_time(python: str, video: str, reps: int) -> float | None:
    """Median ms per frame of MediaPipe's own tracker (legacy Pose, full model) in another interpreter."""
    try:
        proc = subprocess.run([python, "-c", _MEDIAPIPE_SCRIPT, video, str(reps)], capture_output=True,
                              text=True, timeout=1800)
        return float(json.loads(proc.stdout.strip().splitlines()[-1])["median_ms"])
    except (OSError, subprocess.SubprocessError, ValueError, IndexError, KeyError) as exc:
        print(f"posebridge: error: mediapipe comparison failed ({exc.__class__.__name__}); see --mediapipe-python",
              file=sys.stderr)
        return None


def parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="posebridge bench inference", description="Per-frame pose inference time (tracked and detector frames) and memory, "
                                 "over many frames of a video.")
    ap.add_argument("video", nargs="?", default=str(DEFAULT_VIDEO),
                    help=f"video to loop, its first {MAX_FRAMES} frames (default: the bundled %(default)s)")
    ap.add_argument("--frames", type=int, default=1000, metavar="N",
                    help="frames to run in VIDEO mode, looping the clip (default 1000; 10000 for the memory check)")
    ap.add_argument("--detector-frames", type=int, default=130, metavar="N",
                    help="frames to run in IMAGE mode, detector on every frame (default 130)")
    ap.add_argument("--threads", type=int, default=None, metavar="N",
                    help="intra-op threads per onnxruntime session (default: onnxruntime's choice, all cores)")
    ap.add_argument("--provider", default="cpu", metavar="NAME",
                    help="onnxruntime execution provider: cpu, cuda, coreml, directml, ... (default cpu)")
    ap.add_argument("--mediapipe-python", metavar="PYTHON",
                    help="a Python with mediapipe==0.10.21 installed (a separate venv): time MediaPipe's own "
                         "tracker on the same frames and print the ratio (default: print the reference numbers)")
    return ap


def main(argv: list[str]) -> int:
    args = parser().parse_args(argv)
    if args.frames < 1 or args.detector_frames < 1:
        raise UserError("--frames and --detector-frames must be ≥ 1")
    if args.threads is not None and args.threads < 1:
        raise UserError("--threads must be ≥ 1")
    if not Path(args.video).is_file():
        raise UserError(f"{args.video}: no such file (give the video path)")
    from posebridge.inference.graph import PoseEstimator
    from posebridge.inference.models import ModelsUnavailable

    try:
        frames = _load_frames(args.video)
        video = PoseEstimator("video", threads=args.threads, provider=args.provider, smooth=True)
        image = PoseEstimator("image", threads=args.threads, provider=args.provider)
    except (ModelsUnavailable, ValueError) as exc:
        raise UserError(str(exc)) from None
    if not frames:
        raise FormatError(f"{args.video}: no frames")
    print(f"posebridge bench inference: {Path(args.video).name}, {len(frames)} frames "
          f"{frames[0].shape[1]}x{frames[0].shape[0]}, provider {args.provider}, threads {args.threads or 'default'}, "
          f"{os.cpu_count()} cores")
    # Detector frames: IMAGE mode runs detector + landmark model on every frame.
    for f in frames[:3]:
        image.process(f, 0.0)
    det_ms = []
    for i in range(args.detector_frames):
        t0 = time.perf_counter()
        image.process(frames[i % len(frames)], 0.0)
        det_ms.append((time.perf_counter() - t0) * 1000)
    image.close()
    # Tracked frames + memory: VIDEO mode over --frames frames, looping the clip with increasing time.
    tracked_ms, detector_in_video = [], 0
    dt = 1.0 / 30.0
    rss = []
    warm = min(100, max(args.frames // 10, 1))
    for i in range(args.frames):
        t0 = time.perf_counter()
        video.process(frames[i % len(frames)], i * dt)
        ms = (time.perf_counter() - t0) * 1000
        if video.last_path == "tracked":
            tracked_ms.append(ms)
        else:
            detector_in_video += 1
        if i == warm or i == args.frames - 1 or (i > warm and i % 1000 == 0):
            rss.append((i, _rss_mb()))
    video.close()
    med_t = float(np.median(tracked_ms)) if tracked_ms else float("nan")
    med_d = float(np.median(det_ms))
    print(f"tracked frame   median {med_t:6.2f} ms  (p90 {np.percentile(tracked_ms, 90):.2f}, n={len(tracked_ms)})"
          if tracked_ms else "tracked frame   none (tracking never held)")
    print(f"detector frame  median {med_d:6.2f} ms  (p90 {np.percentile(det_ms, 90):.2f}, n={len(det_ms)})")
    print(f"video mode: detector ran on {detector_in_video} of {args.frames} frames")
    growth = rss[-1][1] - rss[0][1]   # rss holds at least the last frame's reading
    print("memory RSS: " + ", ".join(f"{mb:.0f} MiB @ {i}" for i, mb in rss)
          + f"; growth {growth:+.1f} MiB over {rss[-1][0] - rss[0][0]} frames "
          + ("(flat)" if abs(growth) < 8 else "(NOT flat)"))
    if args.mediapipe_python:
        mp_ms = _mediapipe_time(args.mediapipe_python, args.video, reps=3)
        if mp_ms:
            print(f"mediapipe 0.10.21 solutions.Pose (full model, video mode; same frames, this machine): median {mp_ms:.2f} ms; "
                  f"posebridge/mediapipe = {med_t / mp_ms:.2f}")
    else:
        lo, hi = MEDIAPIPE_REFERENCE_MS
        print(f"reference: MediaPipe's own PoseLandmarker VIDEO mode measured {lo:.0f}-{hi:.0f} ms/frame on the "
              f"2-core reference machine (BLAZEPOSE.md); give --mediapipe-python for a same-machine ratio")
    return 0

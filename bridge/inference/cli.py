"""Command-line entry points of the inference backend (wired into ``posebridge`` by bridge/cli.py).

- ``models_install_main`` — ``posebridge models install [--wheel FILE] [--force]``
- ``bench_inference_main`` — ``posebridge bench inference [VIDEO] [--frames N] [--threads N] ...``
- ``convert_to_landmarks`` — ``posebridge convert VIDEO|IMAGE|FOLDER -o OUT.landmarks.jsonl``
"""
from __future__ import annotations

import argparse
import contextlib
import json
import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

from protocols import FormatError

#: ../shared/data/footage/pose_squats.mp4 beside the repository (the shared test footage).
DEFAULT_BENCH_VIDEO = Path(__file__).resolve().parents[2].parent / "shared" / "data" / "footage" / "pose_squats.mp4"
#: MediaPipe's own PoseLandmarker VIDEO mode on the reference 2-core machine (BLAZEPOSE.md).
MEDIAPIPE_REFERENCE_MS = (18.0, 21.0)


def _err(msg: str) -> None:
    print(f"posebridge: error: {msg}", file=sys.stderr)


def _info(msg: str) -> None:
    print(f"posebridge: {msg}", file=sys.stderr)


# --------------------------------------------------------------------------------------------------
# posebridge models install
# --------------------------------------------------------------------------------------------------

def models_install_main(argv: list[str]) -> int:
    from bridge.inference import models

    ap = argparse.ArgumentParser(prog="posebridge models install",
                                 description="Fetch the BlazePose models from the mediapipe==0.10.21 wheel on "
                                             "PyPI (download only), convert them to ONNX and cache them.")
    ap.add_argument("--wheel", type=Path, help="use this already-downloaded mediapipe 0.10.21 wheel (offline)")
    ap.add_argument("--force", action="store_true", help="rebuild even if the cache looks complete")
    ap.add_argument("--dir", type=Path, help=f"cache directory (default {models.cache_dir()})")
    args = ap.parse_args(argv)
    try:
        models.install_models(args.dir, wheel=args.wheel, force=args.force, log=_info)
    except models.ModelsUnavailable as exc:
        _err(str(exc))
        return 1
    return 0


# --------------------------------------------------------------------------------------------------
# posebridge convert … -o OUT.landmarks.jsonl
# --------------------------------------------------------------------------------------------------

def convert_to_landmarks(input: str, output: str, mode: str = "video", fps: float | None = None,
                         progress: bool = True, threads: int | None = None, provider: str = "cpu",
                         smooth: bool = True) -> int:
    """Run pose inference over ``input`` (video, image, folder, camera:N) into a ``.landmarks.jsonl``.

    What ``posebridge convert INPUT -o OUT.landmarks.jsonl`` does (``bridge.convert``), as a
    function: frames without a person are written with ``"world": null``; the file appears
    complete or not at all. ``progress``: the progress line (on a terminal only) and the final
    line. Returns the exit status (0 ok, 1 with one line on stderr for bad input or missing models).
    """
    from bridge.convert import infer_to_landmarks, open_inference
    from bridge.errors import UserError
    from bridge.progress import Progress

    bar = Progress(enabled=progress)
    try:
        header, frames, total = open_inference(input, mode, fps, threads, provider, smooth)
        bar.stage("inference", total=total, counting=True)
        with contextlib.closing(frames):
            return infer_to_landmarks(input, output, header, frames, bar, report=progress)
    except (UserError, FormatError) as exc:
        bar.clear()
        _err(str(exc))
        return 1


# --------------------------------------------------------------------------------------------------
# posebridge bench inference
# --------------------------------------------------------------------------------------------------

def _rss_mb() -> float:
    """Resident set size of this process in MiB (Linux /proc; elsewhere the peak from resource)."""
    try:
        with open("/proc/self/statm") as fh:
            return int(fh.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2**20
    except (OSError, ValueError):
        import resource

        peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
        return peak / 2**20 if sys.platform == "darwin" else peak / 1024


def _load_frames(path: str, limit: int = 120) -> list[np.ndarray]:
    """The first ``limit`` frames, decoded once (the benchmark loops them; decoding is not timed)."""
    from bridge.inference import sources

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
        _err(f"mediapipe comparison failed ({exc.__class__.__name__}); see --mediapipe-python")
        return None


def bench_inference_main(argv: list[str]) -> int:
    from bridge.inference.graph import PoseEstimator
    from bridge.inference.models import ModelsUnavailable

    ap = argparse.ArgumentParser(prog="posebridge bench inference",
                                 description="Per-frame inference time (tracked and detector frames) and "
                                             "memory over many frames.")
    ap.add_argument("video", nargs="?", default=str(DEFAULT_BENCH_VIDEO), help="video to loop (default: %(default)s)")
    ap.add_argument("--frames", type=int, default=1000, help="frames to run in VIDEO mode, looping (default 1000; "
                                                             "10000 for the memory check)")
    ap.add_argument("--detector-frames", type=int, default=130, help="frames in IMAGE mode (detector every frame)")
    ap.add_argument("--threads", type=int, default=None, help="intra-op threads per session (default: all cores)")
    ap.add_argument("--provider", default="cpu", help="execution provider (cpu, cuda, coreml, directml, ...)")
    ap.add_argument("--mediapipe-python", metavar="PYTHON",
                    help="a Python with mediapipe==0.10.21 installed (a separate venv): time MediaPipe's own "
                         "tracker on the same frames and print the ratio")
    args = ap.parse_args(argv)
    if not Path(args.video).is_file():
        _err(f"{args.video}: no such file (give the video path)")
        return 1
    try:
        frames = _load_frames(args.video)
        video = PoseEstimator("video", threads=args.threads, provider=args.provider, smooth=True)
        image = PoseEstimator("image", threads=args.threads, provider=args.provider)
    except (FormatError, ModelsUnavailable, ValueError) as exc:
        _err(str(exc))
        return 1
    if not frames:
        _err(f"{args.video}: no frames")
        return 1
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
    growth = rss[-1][1] - rss[0][1]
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

"""``posebridge bench inference``: per-frame inference time (body + both hands; tracked and detector frames) and memory.

Decodes up to 120 frames of a video once (untimed), then runs BlazePose and the Holistic-style hands
(``--no-hands``: the body alone) on onnxruntime over them:
IMAGE mode (detector + landmark model on every frame) for ``--detector-frames`` frames, and VIDEO
mode (the landmark model tracking from the previous frame; the detector only when tracking is
lost) for ``--frames`` frames, looping the clip with time rising at 30 fps. Prints the median and
p90 in milliseconds per frame and the process's resident memory (MiB) along the VIDEO run. With hands,
the headline is the tracked frame with both hands found (body + two hand crops + two recrops), the issue's
"body + both hands tracked" number.

``--mediapipe-python PYTHON`` (or ``$POSEBRIDGE_MEDIAPIPE_PYTHON``): a Python with mediapipe 0.10.21 (a
separate environment, run as a subprocess, never imported here) times MediaPipe's own legacy Holistic
(with hands; ``--no-hands``: legacy Pose) in VIDEO mode on the same frames, one pass over the clip after
each fifth of our VIDEO run (interleaved, so both meet the same load on this shared machine; never at
once), and the ratio is printed.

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
#: MediaPipe's legacy Holistic VIDEO mode there (issue 15; it also runs its face model).
MEDIAPIPE_HOLISTIC_REFERENCE_MS = (35.0, 49.0)
#: Where ``--mediapipe-python`` may come from instead.
MEDIAPIPE_PYTHON_ENV = "POSEBRIDGE_MEDIAPIPE_PYTHON"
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


def _load_average() -> str:
    """The 1-minute load average ("?" where the OS has none): timings here depend on it."""
    try:
        return f"{os.getloadavg()[0]:.1f}"
    except (AttributeError, OSError):
        return "?"


def _load_frames(path: str, limit: int = MAX_FRAMES) -> list[np.ndarray]:
    """The first ``limit`` frames, decoded once (the benchmark loops them; decoding is not timed)."""
    from posebridge.inference import sources

    return [img for _, (_, img) in zip(range(limit), sources.open_frame_source(path))]


_MEDIAPIPE_SCRIPT = r"""
import sys, time, json, cv2, numpy as np
import mediapipe as mp
cap = cv2.VideoCapture(sys.argv[1]); frames = []
while len(frames) < int(sys.argv[3]):
    ok, f = cap.read()
    if not ok: break
    frames.append(cv2.cvtColor(f, cv2.COLOR_BGR2RGB))
holistic = sys.argv[2] in ("holistic", "holistic-refined")
graph = (mp.solutions.holistic.Holistic(static_image_mode=False, model_complexity=1,
                                        refine_face_landmarks=sys.argv[2] == "holistic-refined") if holistic
         else mp.solutions.pose.Pose(static_image_mode=False, model_complexity=1))
print(json.dumps({"ready": len(frames)}), flush=True)
with graph:
    for line in sys.stdin:             # one pass over the frames per line; idle (blocked) in between
        times, both = [], []
        for f in frames:
            t0 = time.perf_counter(); r = graph.process(f); dt = time.perf_counter() - t0
            times.append(dt * 1000)
            if holistic and r.left_hand_landmarks and r.right_hand_landmarks:
                both.append(dt * 1000)
        print(json.dumps({"times": times, "both": both}), flush=True)
"""


class _MediaPipeWorker:
    """MediaPipe's own tracker (legacy Holistic, or Pose with ``holistic=False``; full model, VIDEO mode;
    ``refined``: Holistic's face with the iris, 478 points like our face's, as the face's target asks)
    in another interpreter, run one pass over the clip at a time *between* our own timed chunks, so the
    two see the same machine load (this machine is shared) and never run at once."""

    def __init__(self, python: str, video: str, holistic: bool, refined: bool = False):
        self.times: list[float] = []
        self.both: list[float] = []
        self.proc = subprocess.Popen([python, "-c", _MEDIAPIPE_SCRIPT, video,
                                      ("holistic-refined" if refined else "holistic") if holistic else "pose",
                                      str(MAX_FRAMES)], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                     stderr=subprocess.DEVNULL, text=True)
        json.loads(self.proc.stdout.readline())["ready"]   # its frames decoded, its graph built
        self.run_pass(keep=False)                          # warm-up (MediaPipe's first frames are slow)

    def run_pass(self, keep: bool = True) -> None:
        self.proc.stdin.write("pass\n")
        self.proc.stdin.flush()
        out = json.loads(self.proc.stdout.readline())
        if keep:
            self.times += out["times"]
            self.both += out["both"]

    def result(self) -> dict:
        return {"median_ms": float(np.median(self.times)), "n": len(self.times),
                "both_hands_median_ms": float(np.median(self.both)) if self.both else None,
                "both_hands_n": len(self.both)}

    def close(self) -> None:
        try:
            self.proc.stdin.close()
            self.proc.wait(10)
        except (OSError, subprocess.SubprocessError):
            self.proc.kill()


def _mediapipe_worker(python: str, video: str, holistic: bool, refined: bool = False) -> _MediaPipeWorker | None:
    try:
        return _MediaPipeWorker(python, video, holistic, refined)
    except (OSError, subprocess.SubprocessError, ValueError, KeyError, TypeError) as exc:
        print(f"posebridge: error: mediapipe comparison failed ({exc.__class__.__name__}); see --mediapipe-python",
              file=sys.stderr)
        return None


#: Our VIDEO run is cut into this many chunks, each followed by one MediaPipe pass (when compared).
MEDIAPIPE_ROUNDS = 5


def parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="posebridge bench inference", description="Per-frame inference time (body + both "
                                 "hands; tracked and detector frames) and memory, over many frames of a video.")
    ap.add_argument("video", nargs="?", default=str(DEFAULT_VIDEO),
                    help=f"video to loop, its first {MAX_FRAMES} frames (default: the bundled %(default)s)")
    ap.add_argument("--frames", type=int, default=1000, metavar="N",
                    help="frames to run in VIDEO mode, looping the clip (default 1000; 10000 for the memory check)")
    ap.add_argument("--detector-frames", type=int, default=130, metavar="N",
                    help="frames to run in IMAGE mode, detector on every frame (default 130)")
    ap.add_argument("--threads", type=int, default=None, metavar="N",
                    help="intra-op threads per onnxruntime session, every model one after the other (default: the "
                         "estimator's choice: all cores, and on 2+ cores the hands and face two at a time on half "
                         "the cores each)")
    ap.add_argument("--provider", default="cpu", metavar="NAME",
                    help="onnxruntime execution provider: cpu, cuda, coreml, directml, ... (default cpu)")
    ap.add_argument("--no-hands", action="store_true",
                    help="the body alone (no hand models), as `run --no-hands`")
    ap.add_argument("--face", action="store_true",
                    help="also track the face (FaceLandmarker seeded from the pose; default off: the body and hands "
                         "alone, issue 15's number; MediaPipe's Holistic runs its face model either way, and with --face "
                         "refine_face_landmarks, issue 16's comparison)")
    ap.add_argument("--mediapipe-python", metavar="PYTHON", default=os.environ.get(MEDIAPIPE_PYTHON_ENV),
                    help="a Python with mediapipe==0.10.21 installed (a separate venv): time MediaPipe's own "
                         "legacy Holistic (Pose with --no-hands) in VIDEO mode on the same frames and print the "
                         f"ratio (default: ${MEDIAPIPE_PYTHON_ENV}; unset: the reference numbers)")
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
        hands = not args.no_hands
        video = PoseEstimator("video", threads=args.threads, provider=args.provider, smooth=True, hands=hands,
                              face=args.face)
        image = PoseEstimator("image", threads=args.threads, provider=args.provider, hands=hands, face=args.face)
    except (ModelsUnavailable, ValueError) as exc:
        raise UserError(str(exc)) from None
    if not frames:
        raise FormatError(f"{args.video}: no frames")
    print(f"posebridge bench inference: {Path(args.video).name}, {len(frames)} frames "
          f"{frames[0].shape[1]}x{frames[0].shape[0]}, provider {args.provider}, threads {args.threads or 'default'}, "
          f"{os.cpu_count()} cores, {'body + hands' if hands else 'body only (--no-hands)'}{' + face' if args.face else ''}, load average "
          f"{_load_average()} (other processes share these cores: compare runs at similar loads)")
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
    both_ms: list[float] = []       # tracked body frames with both hands found
    hands_found = [0, 0, 0]         # tracked frames with 0, 1, 2 hands
    paths: dict[str, int] = {}
    dt = 1.0 / 30.0
    rss = []
    warm = min(100, max(args.frames // 10, 1))
    mp_worker = _mediapipe_worker(args.mediapipe_python, args.video, hands, refined=args.face) \
        if args.mediapipe_python else None
    chunk = max(args.frames // MEDIAPIPE_ROUNDS, 1)
    for i in range(args.frames):
        if mp_worker is not None and i > warm and (i - warm) % chunk == 0:
            try:
                mp_worker.run_pass()      # between our chunks: the same load for both, never at once
            except (OSError, ValueError, KeyError) as exc:
                print(f"posebridge: error: mediapipe comparison failed ({exc.__class__.__name__})", file=sys.stderr)
                mp_worker.close()
                mp_worker = None
        t0 = time.perf_counter()
        out = video.process(frames[i % len(frames)], i * dt)
        ms = (time.perf_counter() - t0) * 1000
        if video.last_path == "tracked":
            tracked_ms.append(ms)
            if hands:
                n = (out.left_hand is not None) + (out.right_hand is not None)
                hands_found[n] += 1
                if n == 2:
                    both_ms.append(ms)
                for p in video.hands.last_paths.values():
                    paths[p] = paths.get(p, 0) + 1
        else:
            detector_in_video += 1
        if i == warm or i == args.frames - 1 or (i > warm and i % 1000 == 0):
            rss.append((i, _rss_mb()))
    palm_runs = video.hands.palm_runs if hands else 0
    chooser = video.lanes.chooser if video.lanes is not None else None
    video.close()
    med_t = float(np.median(tracked_ms)) if tracked_ms else float("nan")
    med_d = float(np.median(det_ms))
    med_both = float(np.median(both_ms)) if both_ms else float("nan")
    if hands:
        print(f"tracked frame, body + both hands  median {med_both:6.2f} ms"
              + (f"  (p90 {np.percentile(both_ms, 90):.2f}, n={len(both_ms)})" if both_ms else "  (no frame had both hands)"))
        print(f"tracked frames with 2/1/0 hands: {hands_found[2]}/{hands_found[1]}/{hands_found[0]}; hand regions: "
              + ", ".join(f"{k} {v}" for k, v in sorted(paths.items())) + f"; palm detection on {palm_runs} of "
              f"{args.frames} frames")
    print(f"tracked frame   median {med_t:6.2f} ms  (p90 {np.percentile(tracked_ms, 90):.2f}, n={len(tracked_ms)})"
          if tracked_ms else "tracked frame   none (tracking never held)")
    print(f"detector frame  median {med_d:6.2f} ms  (p90 {np.percentile(det_ms, 90):.2f}, n={len(det_ms)})")
    print(f"video mode: detector ran on {detector_in_video} of {args.frames} frames")
    if chooser is not None:
        n = chooser.frames[True] + chooser.frames[False]
        print(f"schedule: two models at a time on {chooser.frames[True]} of {n} frames, the rest one after the "
              "other (each kept while faster; see runtime.ScheduleChooser)")
    else:
        print("schedule: every model one after the other (--threads given, one core, or not the CPU)")
    growth = rss[-1][1] - rss[0][1]   # rss holds at least the last frame's reading
    print("memory RSS: " + ", ".join(f"{mb:.0f} MiB @ {i}" for i, mb in rss)
          + f"; growth {growth:+.1f} MiB over {rss[-1][0] - rss[0][0]} frames "
          + ("(flat)" if abs(growth) < 8 else "(NOT flat)"))
    if args.mediapipe_python:
        mp = None
        if mp_worker is not None:
            try:
                if not mp_worker.times:
                    mp_worker.run_pass()
                mp = mp_worker.result()
            except (OSError, ValueError, KeyError) as exc:
                print(f"posebridge: error: mediapipe comparison failed ({exc.__class__.__name__})", file=sys.stderr)
            mp_worker.close()
        if mp and hands:
            mp_both = mp.get("both_hands_median_ms")
            face = "its face model refined (478 points with the iris, as ours)" if args.face else "its face model"
            print(f"mediapipe 0.10.21 solutions.Holistic (full pose model, hands via hand_recrop, and {face}; "
                  f"video mode; same frames, interleaved with ours): median {mp['median_ms']:.2f} ms"
                  + (f", with both hands {mp_both:.2f} ms (n={mp['both_hands_n']}); posebridge/mediapipe = "
                     f"{med_both / mp_both:.2f} (both hands)" if mp_both else "; it found both hands in no frame"))
        elif mp:
            print(f"mediapipe 0.10.21 solutions.Pose (full model, video mode; same frames, interleaved with ours): median "
                  f"{mp['median_ms']:.2f} ms; posebridge/mediapipe = {med_t / mp['median_ms']:.2f}")
    else:
        lo, hi = MEDIAPIPE_HOLISTIC_REFERENCE_MS if hands else MEDIAPIPE_REFERENCE_MS
        what = "legacy Holistic" if hands else "PoseLandmarker"
        print(f"MediaPipe not run (no --mediapipe-python or ${MEDIAPIPE_PYTHON_ENV}): its {what} VIDEO mode measured "
              f"{lo:.0f}-{hi:.0f} ms/frame on the 2-core reference machine")
    return 0

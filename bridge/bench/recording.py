"""``posebridge bench vrma``: a long landmark file → .vrma, timed end to end (read, solve, write).

The input is synthesised once (untimed) from the default skeleton: smooth random motion, forward
kinematics (``core.synth_poses``, ``core.skeleton``), the BlazePose landmark model, converted to the MediaPipe world frame
(``core.frames.vrm1_to_mediapipe``) and written as a ``.landmarks.jsonl`` file. Target: a 10-minute
30 fps file in ≤ 10 s.
"""
from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import numpy as np

from posebridge.core.frames import vrm1_to_mediapipe
from posebridge.core.landmarks import LandmarkFrame
from posebridge.core.skeleton import Skeleton, default_skeleton, forward_kinematics, landmarks_from_world
from posebridge.core.solver import SolverConfig, solve_batch
from posebridge.core.synth_poses import synthetic_motion
from posebridge.protocols.landmarks_file import LandmarkHeader, LandmarkJournal, load_landmarks
from posebridge.protocols.vrma import write_vrma

TARGET_S = 10.0


def write_synthetic_landmarks(path: str | Path, skeleton: Skeleton, minutes: float, fps: float,
                              seed: int = 0) -> int:
    """Write a ``.landmarks.jsonl`` of synthetic motion (MediaPipe world frame); returns frames."""
    times = np.arange(int(round(minutes * 60 * fps))) / fps
    rot, hips = synthetic_motion(skeleton, times, seed, max_deg=45.0)
    wrot, wpos = forward_kinematics(skeleton, rot, hips)
    lm = landmarks_from_world(skeleton, wrot, wpos)
    mid_hip = (lm[:, 23] + lm[:, 24]) / 2  # MediaPipe world landmarks are centred on the mid-hip
    world = vrm1_to_mediapipe(lm - mid_hip[:, None])
    rows = np.concatenate((world, np.ones(world.shape[:-1] + (1,))), axis=-1)
    with LandmarkJournal(path, LandmarkHeader(fps=fps, source="synthetic")) as j:
        for i, t in enumerate(times):
            j.write(LandmarkFrame(float(t), rows[i]))
    return len(times)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="posebridge bench vrma", description=__doc__.split("\n\n")[0].replace("``", ""))
    ap.add_argument("--minutes", type=float, default=10.0, metavar="MIN", help="length of the synthetic input (default 10)")
    ap.add_argument("--fps", type=float, default=30.0, metavar="FPS", help="frame rate of the synthetic input (default 30)")
    ap.add_argument("--input", metavar="FILE",
                    help="time this .landmarks.jsonl file instead of a synthetic one (default: synthetic)")
    ap.add_argument("--tolerance", type=float, default=None, metavar="DEG",
                    help="keyframe reduction bound, degrees (default: no reduction, a key per frame)")
    ap.add_argument("--keep", metavar="DIR", help="folder to keep the input and the .vrma in (default: a temp folder)")
    ap.add_argument("--strict", action="store_true", help=f"exit 1 when over the {TARGET_S:.0f} s target")
    a = ap.parse_args(argv)
    skel = default_skeleton()
    with tempfile.TemporaryDirectory(prefix="posebridge-bench-") as tmp:
        folder = Path(a.keep or tmp)
        folder.mkdir(parents=True, exist_ok=True)
        src = Path(a.input) if a.input else folder / "bench.landmarks.jsonl"
        if not a.input:
            t0 = time.perf_counter()
            n = write_synthetic_landmarks(src, skel, a.minutes, a.fps)
            print(f"synthesised {n} frames ({a.minutes:g} min at {a.fps:g} fps, "
                  f"{src.stat().st_size / 1e6:.1f} MB) in {time.perf_counter() - t0:.2f} s (not timed)")
        out = folder / "bench.vrma"
        stages = {}
        t0 = time.perf_counter()
        _, frames = load_landmarks(src)
        stages["read"] = time.perf_counter() - t0
        t1 = time.perf_counter()
        poses = solve_batch(frames, skel, SolverConfig())
        stages["solve"] = time.perf_counter() - t1
        t2 = time.perf_counter()
        write_vrma(out, poses, skel, tolerance_deg=a.tolerance)
        stages["write"] = time.perf_counter() - t2
        total = time.perf_counter() - t0
        split = ", ".join(f"{k} {v:.2f} s" for k, v in stages.items())
        verdict = "ok" if total <= TARGET_S else "OVER TARGET"
        print(f"vrma: {len(frames)} frames → {out.stat().st_size / 1e6:.1f} MB in {total:.2f} s "
              f"({split}); target ≤ {TARGET_S:.0f} s: {verdict}")
    return 1 if (a.strict and total > TARGET_S) else 0

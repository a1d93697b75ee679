"""``posebridge bench solver``: the solver's per-frame step on synthetic motion of the default
skeleton (or ``--avatar``): the live path (one ``Solver.solve`` per frame: all bones, roll and sign
continuity, the Kalman filter), the batch loop (a whole recording), and start-up: the first run's
compile and a later process's start from numba's cache. Prints medians and the targets (issue 11):
live with smoothing ≤ 20 µs per frame, batch ≥ 100,000 frames per second, a cached process's first
solved frame within 0.5 s of its start.

Baseline, measured in the same process: one numpy call on a frame's 33×3 landmarks.
"""
from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from posebridge.avatars import resolve
from posebridge.core.landmarks import LandmarkFrame
from posebridge.core.solver import Solver, SolverConfig
from posebridge.core.synth import pose_landmarks, random_motion, with_visibility

#: A child process that solves one frame and prints, on this machine's clock, when it started
#: solving (imports done), when the Solver was ready and when the first pose came out.
_START = """
import time, sys
import numpy as np
from posebridge.core.skeleton import default_skeleton
from posebridge.core.solver import Solver, SolverConfig
from posebridge.core.landmarks import LandmarkFrame
a = time.time()
s = Solver(default_skeleton(), SolverConfig())
b = time.time()
s.solve(LandmarkFrame(0.0, np.ones((33, 5))))
print(a, b, time.time())
"""


def _per_frame_us(fn, rounds: int) -> float:
    """Median time of each call in ``fn()`` (a fresh list of calls per pass) over ``rounds``
    passes; the first 10 calls of a pass warm up."""
    per = []
    for _ in range(rounds):
        for i, item in enumerate(fn()):
            t0 = time.perf_counter()
            item()
            if i >= 10:
                per.append(time.perf_counter() - t0)
    return float(np.median(per)) * 1e6


def start_times(cache_dir: str) -> tuple[float, float, float]:
    """Seconds from starting a Python process (with numba's cache in ``cache_dir``) to its imports
    done, its Solver ready, and its first solved frame."""
    root = Path(__file__).resolve().parents[1]
    env = dict(os.environ, NUMBA_CACHE_DIR=cache_dir, PYTHONPATH=str(root))
    t0 = time.time()
    out = subprocess.run([sys.executable, "-c", _START], env=env, cwd=root, capture_output=True, text=True, check=True)
    a, b, c = (float(x) for x in out.stdout.split()[-3:])
    return a - t0, b - t0, c - t0


def bench_convert(n_frames: int = 18000, avatar: str | None = None, rounds: int = 3) -> float:
    """``posebridge convert X.landmarks.jsonl -o Y.pose.jsonl`` end to end, in this process, through
    the function the command calls (default settings: offline smoothing): frames per second, the
    median of ``rounds`` runs after one that loads the compiled code. The input is synthetic motion
    of ``avatar``'s skeleton (default: the built-in one) with noise, written in a temporary folder
    in the landmark journal's layout (world and image rows, 5 values each, 6 decimals)."""
    import contextlib
    import io
    import json

    from posebridge.convert import add_convert_arguments, convert_main
    from posebridge.protocols.landmarks_file import LandmarkHeader

    skel, _ = resolve(avatar)
    rng = np.random.default_rng(1)
    t, truth = random_motion(skel, n_frames / 30.0, 30.0, rng)
    n = len(t)
    world = with_visibility(pose_landmarks(skel, truth) + rng.normal(0, 0.008, (n, 33, 3)))
    world[..., 3:] = rng.uniform(0.9, 1.0, (n, 33, 2))
    image = world.copy()                       # a rough projection, in the image frame's range
    image[..., :2] = 0.5 + world[..., :2] / 2.5
    image[..., 2] *= 0.3
    # One %r per number: the text json.dumps would give these rounded lists, much faster.
    rows = "[" + ",".join(["[" + ",".join(["%r"] * 5) + "]"] * 33) + "]"
    line = '{"t":%r,"world":' + rows + ',"image":' + rows + "}\n"
    W, I = np.round(world, 6).reshape(n, -1).tolist(), np.round(image, 6).reshape(n, -1).tolist()
    with tempfile.TemporaryDirectory() as tmp:
        src, out = Path(tmp) / "bench.landmarks.jsonl", Path(tmp) / "bench.pose.jsonl"
        with open(src, "w", encoding="utf-8") as fh:
            fh.write(json.dumps(LandmarkHeader(fps=30.0, source="synthetic").to_json(), separators=(",", ":")) + "\n")
            fh.writelines(line % (round(float(t[i]), 6), *W[i], *I[i]) for i in range(n))
        parser = argparse.ArgumentParser()
        add_convert_arguments(parser)
        runs = []
        for _ in range(rounds + 1):
            args = parser.parse_args([str(src), "-o", str(out), "--overwrite"] + (["--avatar", avatar] if avatar else []))
            t0 = time.perf_counter()
            with contextlib.redirect_stderr(io.StringIO()):      # its "wrote ..." line
                convert_main(args)
            runs.append(time.perf_counter() - t0)
    return n / float(np.median(runs[1:]))


def main(argv: list[str]) -> int:
    p = argparse.ArgumentParser(prog="posebridge bench solver", description=__doc__.split("\n\n")[0])
    p.add_argument("--avatar", help="a .vrm whose skeleton to solve (default: the built-in one)")
    p.add_argument("--frames", type=int, default=18000, help="batch length (default: 10 min at 30 fps)")
    p.add_argument("--live-frames", type=int, default=2000, help="frames per live pass (default 2000)")
    p.add_argument("--repeat", type=int, default=5, help="batch runs to take the median of (default 5)")
    p.add_argument("--no-start", action="store_true", help="skip the compile and start-up measurement")
    a = p.parse_args(argv)
    skel, _ = resolve(a.avatar)
    rng = np.random.default_rng(0)
    t, truth = random_motion(skel, a.frames / 30.0, 30.0, rng)
    rows = with_visibility(pose_landmarks(skel, truth) + rng.normal(0, 0.008, (len(t), 33, 3)))
    n_live = min(a.live_frames, len(t))
    x = rows[0, :, :3].copy()
    call_us = _per_frame_us(lambda: [lambda: np.add(x, x)] * 2000, 3)
    print(f"same-process reference: one numpy call on 33×3 landmarks {call_us:.2f} µs")
    verdict = lambda ok: "ok" if ok else "MISSED"  # noqa: E731
    if not a.no_start:
        with tempfile.TemporaryDirectory() as cache:
            first = start_times(cache)
            cached = min((start_times(cache) for _ in range(3)), key=lambda s: s[2])
        print(f"start: first run (compiling) {first[2]:.2f} s to the first solved frame; from the cache "
              f"{cached[2]:.2f} s (imports {cached[0]:.2f} s, Solver {cached[1] - cached[0]:.2f} s; "
              f"target ≤ 0.5: {verdict(cached[2] <= 0.5)})")
    frames = [LandmarkFrame(float(t[i]), rows[i]) for i in range(n_live)]
    if skel.fingers:    # both hands tracked (their 21 world points each, fingers in random poses)
        from posebridge.core.hand_landmarks import HandLandmarks
        from posebridge.core.synth_hands import hand_rows, random_fingers
        hr = hand_rows(skel, random_fingers(skel, truth[:n_live], rng)) + rng.normal(0, 0.002, (n_live, 42, 4))
        hand = lambda i, h: HandLandmarks(np.zeros((21, 3)), hr[i, 21 * h:21 * h + 21, :3], 1.0)  # noqa: E731
        hand_frames = [LandmarkFrame(float(t[i]), rows[i], left_hand=hand(i, 0), right_hand=hand(i, 1))
                       for i in range(n_live)]

        def live_items(frames):
            """One fresh live Solver's step over ``frames``, a call per frame."""
            def items():
                s = Solver(skel, SolverConfig())
                return [lambda f=f: s.solve(f) for f in frames]
            return items

        hands_us = _per_frame_us(live_items(hand_frames), 3)
        print(f"smoothing live, hands  : live {hands_us:5.1f} µs/frame with both hands tracked "
              f"(target ≤ 20: {verdict(hands_us <= 20)})")
        # …and the face: FaceLandmarker's matrix for the true head (its rotation turns the head).
        from posebridge.core.face_landmarks import FaceLandmarks
        from posebridge.core.quat import to_matrix
        from posebridge.core.skeleton import forward_kinematics
        head = forward_kinematics(skel, truth[:n_live], np.zeros((n_live, 3)))[0][:, skel.index["head"]]
        mats = np.tile(np.eye(4), (n_live, 1, 1))
        mats[:, :3, :3], mats[:, 2, 3] = to_matrix(head), -50.0    # (its camera's axes are VRM1's, facing it)
        face_frames = [LandmarkFrame(f.t, f.world, left_hand=f.left_hand, right_hand=f.right_hand,
                                     face=FaceLandmarks(np.zeros((478, 3)), None, mats[i]))
                       for i, f in enumerate(hand_frames)]

        face_us = _per_frame_us(live_items(face_frames), 3)
        print(f"smoothing live, +face  : live {face_us:5.1f} µs/frame with both hands and the face tracked "
              f"(target ≤ 20: {verdict(face_us <= 20)})")
    for label, cfg in (("smoothing live", SolverConfig()), ("smoothing live, lag 2", SolverConfig(smoothing_lag=2)),
                       ("smoothing off", SolverConfig(smoothing="off")),
                       ("smoothing offline", SolverConfig(smoothing="offline"))):
        line = f"{label:22s}:"
        if cfg.smoothing != "offline":
            def live_items(cfg=cfg):
                s = Solver(skel, cfg)
                return [lambda f=f: s.solve(f) for f in frames]

            live_us = _per_frame_us(live_items, 3)
            line += (f" live {live_us:5.1f} µs/frame ({live_us / call_us:.0f} numpy calls' worth"
                     + (f"; target ≤ 20: {verdict(live_us <= 20)})" if label == "smoothing live" else ")") + " |")
        runs = []
        for _ in range(a.repeat):
            s = Solver(skel, cfg)
            t0 = time.perf_counter()
            s.solve_rows(t, rows)
            runs.append(time.perf_counter() - t0)
        fps = len(t) / float(np.median(runs))
        line += f" batch {fps:9,.0f} frames/s over {len(t)} frames"
        if cfg.smoothing != "offline":
            line += f" (target ≥ 100,000: {verdict(fps >= 100_000)})"
        print(line)
    print(f"convert landmarks→pose file: {(conv := bench_convert(a.frames, a.avatar)):,.0f} frames/s over {a.frames} "
          f"frames (target ≥ 8,000: {verdict(conv >= 8000)})")
    return 0

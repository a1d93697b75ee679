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

from bridge.avatars import resolve
from core.landmarks import LandmarkFrame
from core.solver import Solver, SolverConfig
from core.synth import pose_landmarks, random_motion, with_visibility

#: A child process that solves one frame and prints, on this machine's clock, when it started
#: solving (imports done), when the Solver was ready and when the first pose came out.
_START = """
import time, sys
import numpy as np
from core.skeleton import default_skeleton
from core.solver import Solver, SolverConfig
from core.landmarks import LandmarkFrame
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
    return 0

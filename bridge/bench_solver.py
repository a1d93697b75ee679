"""``posebridge bench solver``: the solver's live path (one frame at a time, all bones, roll and
sign continuity, smoothing) and its batch path (a whole recording as arrays), on synthetic motion
of the default skeleton (or ``--avatar``). Prints medians; targets ≤ 50 µs and ≤ 4 µs per frame.

Baselines, measured in the same process: the batch code driven one frame at a time (what the live
path would cost without its float evaluation), and one numpy call on a frame's 33×3 landmarks,
the unit that bounds any per-frame array code.
"""
from __future__ import annotations

import argparse
import time

import numpy as np

from bridge.avatars import resolve
from core.landmarks import LandmarkFrame
from core.solver import Solver, SolverConfig
from core.synth import pose_landmarks, random_motion, with_visibility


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


def main(argv: list[str]) -> int:
    p = argparse.ArgumentParser(prog="posebridge bench solver")
    p.add_argument("--avatar")
    p.add_argument("--frames", type=int, default=18000, help="batch length (default: 10 min at 30 fps)")
    p.add_argument("--live-frames", type=int, default=600)
    p.add_argument("--repeat", type=int, default=5)
    a = p.parse_args(argv)
    skel, _ = resolve(a.avatar)
    rng = np.random.default_rng(0)
    t, truth = random_motion(skel, a.frames / 30.0, 30.0, rng)
    rows = with_visibility(pose_landmarks(skel, truth) + rng.normal(0, 0.005, (len(t), 33, 3)))
    n_live = min(a.live_frames, len(t))
    x = rows[0, :, :3].copy()
    call_us = _per_frame_us(lambda: [lambda: np.add(x, x)] * 2000, 3)
    print(f"same-process reference: one numpy call on 33×3 landmarks {call_us:.2f} µs")
    verdict = lambda v, target: "ok" if v <= target else "OVER"  # noqa: E731
    # The batch path's array kernels compile on first use, once per process and avatar
    # (core.kernel): setup, like tracing a Solver, so timed apart.
    fresh = Solver(skel, SolverConfig())
    t0 = time.perf_counter()
    fresh.solve_rows(t[:64], rows[:64])
    print(f"batch path setup: array kernels compiled on first use in {(time.perf_counter() - t0) * 1e3:.0f} ms "
          "(once per process and avatar)")
    for smoothing in (True, False):
        cfg = SolverConfig(smoothing=smoothing)
        frames = [LandmarkFrame(float(t[i]), rows[i]) for i in range(n_live)]

        def live_items():
            s = Solver(skel, cfg)
            return [lambda f=f: s.solve(f) for f in frames]

        def array_items():
            s = Solver(skel, cfg)
            return [lambda i=i: s.solve_rows(t[i:i + 1], rows[i:i + 1]) for i in range(n_live)]

        live_us = _per_frame_us(live_items, 3)
        array_us = _per_frame_us(array_items, 1)
        runs = []
        for _ in range(a.repeat):
            s = Solver(skel, cfg)
            t0 = time.perf_counter()
            s.solve_rows(t, rows)
            runs.append(time.perf_counter() - t0)
        batch_us = float(np.median(runs)) / len(t) * 1e6
        print(f"smoothing {'on ' if smoothing else 'off'}: live path median {live_us:6.1f} µs/frame "
              f"(target ≤ 50: {verdict(live_us, 50)}; the array code one frame at a time: {array_us:6.1f} µs, "
              f"{array_us / live_us:.1f}× slower; {live_us / call_us:.0f} numpy calls' worth) | "
              f"batch path {batch_us:5.2f} µs/frame over {len(t)} frames (target ≤ 4: {verdict(batch_us, 4)}; "
              f"{live_us / batch_us:.0f}× the live path's throughput)")
    return 0

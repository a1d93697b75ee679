"""``posebridge bench batch``: how ``posebridge batch`` fills a machine — 1 worker, N workers and
Ray on the same clips, in one run.

Cuts ``--clips`` clips of ``--clip-frames`` frames from a video (default the bundled
recordings/pose_squats.mp4, 5 fps; each clip starts elsewhere in it and loops it) into a temporary
folder, then converts them to .vrma three ways, each from a cold start: a process pool of 1 worker,
one of ``--workers`` workers, and Ray actors on a local cluster of ``--workers`` CPUs (start-up and
shut-down of the cluster included). Prints each run's wall time and throughput in video seconds per
wall second, the ratios, and the per-frame time inside the workers (decoding and inference)
beside the same estimator's per-frame time in this one process, measured as ``bench inference``
measures it (median of tracked frames; one intra-op thread, and onnxruntime's default).
"""
from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from posebridge.errors import UserError


def _clips(video: str, folder: Path, count: int, frames: int) -> list[str]:
    """``count`` clips of ``frames`` frames each, cut from ``video`` (looped), at its own rate."""
    import cv2
    from posebridge.inference import sources
    src = [img for _, img in sources.open_frame_source(video)]
    cap = cv2.VideoCapture(video)
    fps = cap.get(cv2.CAP_PROP_FPS) or 30.0
    cap.release()
    h, w = src[0].shape[:2]
    paths = []
    for k in range(count):
        p = folder / f"clip{k}.mp4"
        vw = cv2.VideoWriter(str(p), cv2.VideoWriter_fourcc(*"mp4v"), fps, (w, h))
        start = (k * len(src)) // count
        for i in range(frames):
            vw.write(src[(start + i) % len(src)])
        vw.release()
        paths.append(str(p))
    return paths


def _run(kind: str, paths: list[str], outdir: Path, workers: int) -> dict:
    """One cold run of ``kind`` ("pool" or "ray"): wall seconds (start-up and shut-down included),
    ``startup`` (Ray: starting the local cluster and its shut-down), video seconds, frames, and the
    workers' own milliseconds per frame in their inference stage."""
    from posebridge.batch import add_batch_arguments, batch_options
    from posebridge.batch_worker import Task
    parser = argparse.ArgumentParser()
    add_batch_arguments(parser)
    options = batch_options(parser.parse_args(["x", "-o", str(outdir)]))
    tasks = [Task(i, p, (str(outdir / f"{Path(p).stem}.vrma"),)) for i, p in enumerate(paths)]
    results: list[dict] = []
    startup = 0.0
    t0 = time.perf_counter()
    if kind == "ray":
        import logging
        import ray
        from posebridge.batch_ray import run_ray
        # Started here (as run_ray would) to time the cluster's start and stop apart from the work.
        ray.init(num_cpus=workers, include_dashboard=False, logging_level=logging.WARNING, log_to_driver=False)
        startup = time.perf_counter() - t0
        try:
            run_ray(tasks, options, workers, results.append)
        finally:
            t1 = time.perf_counter()
            ray.shutdown()
            startup += time.perf_counter() - t1
    else:
        from posebridge.batch_pool import run_pool
        cpu0 = _children_cpu()
        run_pool(tasks, options, workers, results.append)
    wall = time.perf_counter() - t0
    # The cores the pool's workers got (their CPU seconds over the wall time): on a machine
    # others use too, N workers get fewer than N, and the ratio to 1 worker shows it.
    cores = (_children_cpu() - cpu0) / wall if kind == "pool" else float("nan")
    bad = [r for r in results if r["status"] != "done"]
    if bad:
        raise UserError(f"bench batch: {bad[0]['path']} failed: {bad[0]['error']}")
    inferred = sum(r["inferred"] for r in results)
    return {"wall": wall, "startup": startup, "cores": cores, "video_s": sum(r["video_seconds"] for r in results),
            "frames": sum(r["frames"] for r in results),
            "frame_ms": 1000 * sum(r["inference_s"] for r in results) / inferred if inferred else float("nan")}


def _children_cpu() -> float:
    """CPU seconds (user + system) of this process's ended children."""
    import resource
    ru = resource.getrusage(resource.RUSAGE_CHILDREN)
    return ru.ru_utime + ru.ru_stime


def _single_process_ms(video: str, threads: int | None, frames: int = 150) -> float:
    """Median ms per tracked frame of one estimator in this process (``bench inference``'s measure)."""
    from posebridge.inference import PoseEstimator
    from posebridge.inference import sources
    imgs = [img for _, (_, img) in zip(range(120), sources.open_frame_source(video))]
    est = PoseEstimator("video", threads=threads, smooth=True)
    times = []
    for i in range(frames):
        t0 = time.perf_counter()
        est.process(imgs[i % len(imgs)], i / 30.0)
        if est.last_path == "tracked":
            times.append((time.perf_counter() - t0) * 1000)
    est.close()
    return float(np.median(times)) if times else float("nan")


def parser() -> argparse.ArgumentParser:
    from posebridge.bench.inference import DEFAULT_VIDEO
    ap = argparse.ArgumentParser(prog="posebridge bench batch",
                                 description="posebridge batch on 1 worker, N workers and Ray, same clips, one run.")
    ap.add_argument("video", nargs="?", default=str(DEFAULT_VIDEO), help="video to cut the clips from (default: the bundled %(default)s)")
    ap.add_argument("--clips", type=int, default=8, metavar="N", help="clips (default 8)")
    ap.add_argument("--clip-frames", type=int, default=325, metavar="N",
                    help="frames per clip (default 325: 65 s at the default video's 5 fps)")
    ap.add_argument("--rounds", type=int, default=1, metavar="N",
                    help="rounds of the three runs, interleaved; the best of each is compared (default 1)")
    ap.add_argument("--workers", type=int, default=os.cpu_count() or 2, metavar="N",
                    help="workers of the second pool and of Ray (default: the number of cores)")
    ap.add_argument("--no-ray", action="store_true", help="leave Ray out (it is measured where it is installed)")
    return ap


def main(argv: list[str]) -> int:
    args = parser().parse_args(argv)
    if args.clips < 1 or args.clip_frames < 2 or args.workers < 1 or args.rounds < 1:
        raise UserError("--clips, --workers and --rounds must be ≥ 1, --clip-frames ≥ 2")
    if not Path(args.video).is_file():
        raise UserError(f"{args.video}: no such file (give the video path)")
    from posebridge.batch import _check_models
    _check_models()
    use_ray = not args.no_ray
    if use_ray:
        try:
            import ray  # noqa: F401  (only whether it imports)
        except ImportError:
            print("posebridge bench batch: Ray is not installed (pip install 'posebridge[ray]'): measured without it",
                  file=sys.stderr)
            use_ray = False
    with tempfile.TemporaryDirectory(prefix="posebridge-bench-batch-") as tmp:
        folder = Path(tmp)
        paths = _clips(args.video, folder, args.clips, args.clip_frames)
        print(f"posebridge bench batch: {args.clips} clips x {args.clip_frames} frames cut from "
              f"{Path(args.video).name}, -> .vrma, {os.cpu_count()} cores, load average "
              f"{os.getloadavg()[0]:.1f} (other processes take cores from the workers)")
        # Compile the solver's step (numba cache) once, so no run pays for it.
        from posebridge.core.skeleton import default_skeleton
        from posebridge.core.solver import Solver
        Solver(default_skeleton()).solve_rows(np.zeros(1), np.zeros((1, 33, 5)))
        runs: dict[str, dict] = {}
        plan = [("pool x1", "pool", 1), (f"pool x{args.workers}", "pool", args.workers)]
        if use_ray:
            plan.append((f"ray x{args.workers}", "ray", args.workers))
        for k in range(args.rounds):
            for name, kind, n in plan:
                out = folder / f"{name.replace(' ', '_')}_{k}"
                out.mkdir()
                r = _run(kind, paths, out, n)
                extra = (f", cluster start+stop {r['startup']:.1f} s" if kind == "ray"
                         else f", workers busy on {r['cores']:.2f} cores")
                print(f"{name:<9} {r['wall']:6.1f} s wall{extra}, {r['frames']} frames, {r['video_s']:.0f} video s: "
                      f"{r['video_s'] / r['wall']:6.2f} video s per wall s; in the workers {r['frame_ms']:.1f} "
                      f"ms/frame (decode + inference)", flush=True)
                if name not in runs or r["wall"] < runs[name]["wall"]:
                    runs[name] = r
    if args.rounds > 1:
        print(f"best of {args.rounds} rounds:")
    one = runs["pool x1"]
    many = runs[f"pool x{args.workers}"]
    tput = {k: v["video_s"] / v["wall"] for k, v in runs.items()}
    print(f"pool x{args.workers} / pool x1 = {tput[f'pool x{args.workers}'] / tput['pool x1']:.2f}x, "
          f"with {many['cores'] / one['cores']:.2f}x the cores busy")
    if use_ray:
        r = runs[f"ray x{args.workers}"]
        print(f"ray x{args.workers} / pool x{args.workers} = {tput[f'ray x{args.workers}'] / tput[f'pool x{args.workers}']:.2f} "
              f"start-up included, {r['video_s'] / (r['wall'] - r['startup']) / tput[f'pool x{args.workers}']:.2f} "
              f"without the cluster's start and stop")
    single1 = _single_process_ms(args.video, 1)
    single = _single_process_ms(args.video, None)
    print(f"per frame: workers {one['frame_ms']:.1f} ms (x1), {many['frame_ms']:.1f} ms (x{args.workers}) with decoding; "
          f"one process, bench inference's measure: {single1:.1f} ms tracked (1 thread), {single:.1f} ms (default threads)")
    return 0

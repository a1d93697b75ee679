"""Print the issue-17 numbers (tests/world_eval.py): for each clip, camera pitch and noise seed,
today's solve (``root_motion=False``), live (``Solver.solve`` frame by frame) and offline; lengths
in cm.

    cd tests && PYTHONPATH=. ../.venv/bin/python world_report.py [--avatar FILE.vrm] [--clip NAME ...]
        [--pitch DEG ...] [--seed N ...] [--modes today,live,offline]
"""
from __future__ import annotations

import argparse

from posebridge.core.skeleton import default_skeleton
from posebridge.core.solver import SolverConfig
from world_eval import CLIPS, Camera, measure, observe, scene, solve, summary

CM = ("root.med", "drift", "slide.med", "slide.p95", "sink.max")
MODES = {"today": (SolverConfig(root_motion=False), False), "live": (SolverConfig(), True),
         "offline": (SolverConfig(smoothing="offline"), False)}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--avatar", help="a VRM file (default: the default skeleton)")
    ap.add_argument("--clip", action="append", choices=CLIPS, help="a clip (repeatable; default: all)")
    ap.add_argument("--pitch", action="append", type=float, help="camera pitch, degrees (default: 0, 20, 35)")
    ap.add_argument("--seed", action="append", type=int, help="noise seed (repeatable; default: 0)")
    ap.add_argument("--modes", default="today,live,offline", help="comma-separated of " + ", ".join(MODES))
    a = ap.parse_args()
    if a.avatar:
        from posebridge.protocols.vrm import load_avatar
        skel = load_avatar(a.avatar).skeleton
    else:
        skel = default_skeleton()
    for clip in a.clip or CLIPS:
        sc = scene(clip)
        for pitch in a.pitch or (0.0, 20.0, 35.0):
            for seed in a.seed or (0,):
                seen = observe(sc, Camera(pitch_deg=pitch), seed=seed)
                for name in a.modes.split(","):
                    cfg, live = MODES[name]
                    local, hips, tilts = solve(skel, sc, seen, cfg, live)
                    s = summary(measure(skel, sc, seen, local, hips, tilts))
                    cells = "  ".join(f"{k} {v * 100 if k in CM else v:5.1f}" for k, v in s.items())
                    print(f"{clip:10s} pitch {pitch:4.0f} seed {seed}  {name:8s} {cells}  tilt from {tilts[-1]['source']}",
                          flush=True)


if __name__ == "__main__":
    main()

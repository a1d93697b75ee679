"""Print the issue-17 numbers (tests/world_eval.py): for each mocap clip and camera pitch, today's
solve (``root_motion=False``), live (``Solver.solve`` frame by frame) and offline; lengths in cm.

    cd tests && PYTHONPATH=. ../.venv/bin/python world_report.py [--avatar FILE.vrm]
"""
from __future__ import annotations

import argparse

from posebridge.core.skeleton import default_skeleton
from posebridge.core.solver import SolverConfig
from world_eval import Camera, measure, observe, scene, solve, summary

CM = ("root.med", "drift", "slide.med", "slide.p95", "sink.max")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--avatar", help="a VRM file (default: the default skeleton)")
    a = ap.parse_args()
    if a.avatar:
        from posebridge.protocols.vrm import load_avatar
        skel = load_avatar(a.avatar).skeleton
    else:
        skel = default_skeleton()
    for clip in ("cmu_01_01", "mocapbank"):
        sc = scene(clip)
        for pitch in (0.0, 20.0, 35.0):
            seen = observe(sc, Camera(pitch_deg=pitch))
            for name, cfg, live in (("today", SolverConfig(root_motion=False), False), ("live", SolverConfig(), True),
                                    ("offline", SolverConfig(smoothing="offline"), False)):
                local, hips, tilts = solve(skel, sc, seen, cfg, live)
                s = summary(measure(skel, sc, seen, local, hips, tilts))
                cells = "  ".join(f"{k} {v * 100 if k in CM else v:5.1f}" for k, v in s.items())
                print(f"{clip:10s} pitch {pitch:4.0f}  {name:8s} {cells}  tilt from {tilts[-1]['source']}")


if __name__ == "__main__":
    main()

"""Rebuild ``recordings/sample.landmarks.jsonl`` from MediaPipe's own output (see NOTICE).

The oracle is MediaPipe's own PoseLandmarker output on ``pose_squats.mp4``, a 5 fps video. We keep
one full squat (oracle frames 0–24, standing → squat → standing) and resample it to 30 fps by
linear interpolation between consecutive real frames, so a replay drives the avatar at a live
camera's rate. Every original frame stays at its own time (t = k / 5); the clip ends one 30 fps
step before oracle frame 25, which is the closest standing frame to frame 0, so ``--loop`` is
seamless. Landmark rows stay in the MediaPipe world / image frames (CONTRACT.md).

    python recordings/make_sample.py [ORACLE] [OUT]
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

from posebridge.core.landmarks import LandmarkFrame
from posebridge.protocols.landmarks_file import LandmarkHeader, LandmarkJournal, read_landmark_file

HERE = Path(__file__).resolve().parent
ORACLE = HERE.parent / "tests" / "fixtures" / "golden" / "mediapipe-oracle" / "pose_squats.video.landmarks.jsonl"
FIRST, LAST = 0, 25   # interpolate over [frame 0, frame 25), frame 25 itself excluded
OUT_FPS = 30.0


def resample(frames: list[LandmarkFrame], fps: float) -> list[LandmarkFrame]:
    """Linear resampling of tracked frames onto t = i / fps within [frames[0].t, frames[-1].t)."""
    t = np.array([f.t for f in frames])
    world = np.stack([f.world for f in frames])
    image = np.stack([f.image for f in frames])
    out = []
    n = int(round((t[-1] - t[0]) * fps))
    for i in range(n):
        ti = t[0] + i / fps
        k = min(int(np.searchsorted(t, ti, side="right")) - 1, len(t) - 2)
        a = (ti - t[k]) / (t[k + 1] - t[k])
        out.append(LandmarkFrame(round(ti - t[0], 6), (1 - a) * world[k] + a * world[k + 1],
                                 (1 - a) * image[k] + a * image[k + 1]))
    return out


def main(argv: list[str]) -> int:
    src = Path(argv[0]) if argv else ORACLE
    dst = Path(argv[1]) if len(argv) > 1 else HERE / "sample.landmarks.jsonl"
    header, frames = read_landmark_file(src)
    clip = frames[FIRST:LAST + 1]
    if any(f.world is None or f.image is None for f in clip):
        print(f"{src}: expected every frame {FIRST}–{LAST} to be tracked", file=sys.stderr)
        return 1
    out = resample(clip, OUT_FPS)
    head = LandmarkHeader(fps=OUT_FPS, source="pose_squats.mp4", extra={
        "producer": header.extra.get("producer", "mediapipe PoseLandmarker"),
        "resampled": f"oracle frames {FIRST}-{LAST - 1} at {header.fps} fps, linear interpolation to {OUT_FPS} fps",
        "license": "Apache-2.0, see recordings/NOTICE"})
    with LandmarkJournal(dst, head) as j:
        for f in out:
            j.write(f)
    print(f"wrote {dst}: {len(out)} frames, {out[-1].t + 1 / OUT_FPS:.2f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

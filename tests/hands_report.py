"""Print the issue-15 hand fidelity numbers: our Holistic-style hands against MediaPipe Holistic's on the
project's hand footage, per clip and mode (it reads a data folder outside the repository, so it is a
report, not a test).

    cd tests && PYTHONPATH=. ../.venv/bin/python hands_report.py DATA [--pipeline hand_landmarker] [NAME ...]

DATA: the folder holding footage/, holistic/ and golden/holistic/ (the project's shared data).

``--pipeline hand_landmarker`` compares with Tasks HandLandmarker instead (the palm path's reference,
for footage where the pose places no hand).
"""
from __future__ import annotations

import sys
from pathlib import Path

from hands_eval import compare, load_golden, run_hands
from posebridge.inference.graph import PoseEstimator

#: Each clip's file, relative to DATA.
MEDIA = {"pose_squats": "footage/pose_squats.mp4", "test_image": "footage/test_image.jpg",
         "business-person": "footage/business-person.png", "pose": "footage/pose.jpg",
         "asl_hand.25fps": "holistic/asl_hand.25fps.mp4", "hands": "holistic/hands.jpg",
         "thumb_up": "holistic/thumb_up.jpg"}


def main() -> None:
    if len(sys.argv) < 2 or sys.argv[1].startswith("-"):
        sys.exit(__doc__)
    data, args = Path(sys.argv[1]), sys.argv[2:]
    pipeline = "holistic"
    if args[:1] == ["--pipeline"]:
        pipeline, args = args[1], args[2:]
    names = args or list(MEDIA)
    for name in names:
        for mode in ("image", "video"):
            gpath = data / "golden/holistic" / f"{name}.{mode}.holistic.jsonl"
            if not gpath.is_file():
                continue
            header, golden = load_golden(gpath, pipeline)
            with PoseEstimator(mode=mode) as est:
                ours, _ = run_hands(est, data / MEDIA[name], header.get("fps"))
            agr = compare(ours, golden, header["width"], header["height"])
            print(f"{name:16s} {mode:5s} vs {pipeline}: {agr.line()}", flush=True)


if __name__ == "__main__":
    main()

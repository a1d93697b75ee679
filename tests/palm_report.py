"""Prints our palm-detection hand path against Tasks HandLandmarker on the whole shared footage, per clip
and mode, and what palm detection costs per frame. It reads a data folder outside the repository
(footage/, holistic/ and golden/holistic/: the project's shared data), so it is a report, not a test.

    .venv/bin/python tests/palm_report.py DATA [--threads N]
"""
from __future__ import annotations

import argparse
import json
import statistics
import time
from pathlib import Path

from palm_eval import compare, read_frames
from posebridge.inference import models, palm
from posebridge.inference.hand_landmarker import HandLandmarkModel
from posebridge.inference.runtime import make_session

#: Each clip's file, relative to DATA.
MEDIA = {
    "thumb_up": "holistic/thumb_up.jpg",
    "hands": "holistic/hands.jpg",
    "test_image": "footage/test_image.jpg",
    "asl_hand.25fps": "holistic/asl_hand.25fps.mp4",
    "pose_squats": "footage/pose_squats.mp4",
}


def palm_cost(session, media: Path, limit: int = 200) -> tuple[float, float]:
    """Median ms per frame of PalmDetector.detect (letterbox + model + decode + NMS), and of the
    model run alone, over up to ``limit`` frames."""
    det = palm.PalmDetector(session)
    whole, model = [], []
    for i, frame in enumerate(read_frames(media)):
        if i >= limit:
            break
        x, _ = det.tensor(frame)
        t1 = time.perf_counter()
        session.run([det.box_name, det.score_name], {det.input_name: x})
        t2 = time.perf_counter()
        det.detect(frame)
        t3 = time.perf_counter()
        model.append(t2 - t1)
        whole.append(t3 - t2)
    return 1000 * statistics.median(whole), 1000 * statistics.median(model)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("data", type=Path, help="the folder holding footage/, holistic/ and golden/holistic/")
    ap.add_argument("--threads", type=int, default=None, help="onnxruntime intra-op threads")
    args = ap.parse_args()
    media_of = {clip: args.data / rel for clip, rel in MEDIA.items()}
    paths = models.ensure_models(keys=["palm_detection_full", "hand_landmark_full"])
    ps = make_session(paths["palm_detection_full"], threads=args.threads)
    hm = HandLandmarkModel(make_session(paths["hand_landmark_full"], threads=args.threads))
    for clip, media in media_of.items():
        for mode in ("image", "video"):
            golden = args.data / "golden" / "holistic" / f"{clip}.{mode}.holistic.jsonl"
            if not golden.exists():
                continue
            s = compare(palm.PalmHandLandmarker(ps, hm, mode=mode), media, golden)
            mp_ms = json.loads(golden.read_text().split("\n", 1)[0]).get("median_ms_per_frame_this_run")
            mp = (mp_ms or {}).get("hand_landmarker") if isinstance(mp_ms, dict) else None
            extra = f"  (Tasks when the golden was made: {mp:.1f} ms/frame)" if mp else ""
            print(f"{clip:15s} {mode:5s} {s.line()}{extra}", flush=True)
    for clip in ("asl_hand.25fps", "pose_squats"):
        whole, model = palm_cost(ps, media_of[clip])
        print(f"palm detection on {clip}: {whole:.2f} ms/frame (model alone {model:.2f} ms)")


if __name__ == "__main__":
    main()

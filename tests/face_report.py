"""One-off report (not a test): the face graph against MediaPipe's FaceLandmarker, and each face model's cost.

    .venv/bin/python tests/face_report.py [--data DATA] [--runs N]

Fidelity on the committed goldens (tests/fixtures/golden/holistic/*.face_landmarker.jsonl);
``--data DATA`` adds DATA/golden/holistic's pose_squats goldens (the face_landmarker pipeline,
made in a scratch MediaPipe run) on DATA/footage/pose_squats.mp4 (the project's shared data). Cost: median milliseconds per call of
each face model on onnxruntime (what ``process`` adds per frame: the detector only on frames without a
tracked face in VIDEO mode), with 1 thread and with onnxruntime's default, and the whole
``process`` call per frame in IMAGE and VIDEO mode. The machine is shared: read medians, not minima.
"""
from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from pathlib import Path

import cv2
import numpy as np

sys.path.insert(0, str(Path(__file__).parent))
from face_eval import compare, frames_of  # noqa: E402

from posebridge.inference import face as face_mod  # noqa: E402
from posebridge.inference import models  # noqa: E402
from posebridge.inference.face_geometry import FaceGeometry  # noqa: E402
from posebridge.inference.runtime import make_session  # noqa: E402

HERE = Path(__file__).parent
G = HERE / "fixtures" / "golden" / "holistic"
F = HERE / "fixtures" / "footage"


def landmarker(mode: str, threads: int | None = None) -> face_mod.FaceLandmarker:
    p = models.ensure_models(keys=models.FACE_MODELS)
    s = {k: make_session(v, threads=threads) for k, v in p.items()}
    return face_mod.FaceLandmarker(s["face_detector"], s["face_landmarks_detector"], s["face_blendshapes"],
                                   FaceGeometry.from_file(models.face_geometry_path()), mode=mode)


def timed(fn, runs: int) -> float:
    fn()
    ts = []
    for _ in range(runs):
        t0 = time.perf_counter()
        fn()
        ts.append((time.perf_counter() - t0) * 1e3)
    return statistics.median(ts)


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--data", type=Path, help="the data folder holding golden/holistic/ and footage/")
    ap.add_argument("--runs", type=int, default=200)
    args = ap.parse_args()
    cases = [("business-person", F / "business-person.png", "image"), ("grace_hopper", F / "grace_hopper.jpg", "image"), ("face_pan", F / "face_pan.mp4", "image"),
             ("face_pan", F / "face_pan.mp4", "video"), ("pose", F / "pose.jpg", "image"),
             ("test_image", F / "test_image.jpg", "image"),
             ("pose_squats", HERE.parent / "recordings" / "pose_squats.mp4", "image"),
             ("pose_squats", HERE.parent / "recordings" / "pose_squats.mp4", "video")]
    for stem, media, mode in cases:
        s = compare(landmarker(mode), G / f"{stem}.{mode}.face_landmarker.jsonl", media).summary()
        print(f"{stem} {mode}: " + json.dumps({k: (round(v, 5) if isinstance(v, float) else v) for k, v in s.items()}))
    if args.data:
        for mode in ("image", "video"):
            s = compare(landmarker(mode), args.data / "golden" / "holistic" / f"pose_squats.{mode}.holistic.jsonl",
                        args.data / "footage" / "pose_squats.mp4").summary()
            print(f"data pose_squats {mode}: faces ours {s['faces_ours']}, MediaPipe {s['faces_theirs']}, "
                  f"agree {s['agree']}/{s['frames']}")

    img = cv2.imread(str(F / "business-person.png"))
    h, w = img.shape[:2]
    for threads in (1, None):
        fl = landmarker("image", threads)
        r = fl.process(img)
        x_det, _ = fl.detector.tensor(img)
        x_lm, _ = fl.landmarks.tensor(img, r.rect)
        pts = r.face.image
        d = fl.detector.session
        lm = fl.landmarks.session
        bs = fl.blendshapes
        print(f"threads={threads or 'default'}: median ms per call over {args.runs} runs")
        print(f"  face_detector (128x128)            {timed(lambda: d.run(None, {d.get_inputs()[0].name: x_det}), args.runs):6.2f}")
        print(f"  face_landmarks_detector (256x256)  {timed(lambda: lm.run(None, {lm.get_inputs()[0].name: x_lm}), args.runs):6.2f}")
        print(f"  face_blendshapes (146 points)      {timed(lambda: bs.run(pts, w, h), args.runs):6.2f}")
        print(f"  geometry (Procrustes x3)           {timed(lambda: fl.geometry.matrix(pts, w, h), args.runs):6.2f}")
        print(f"  detector letterbox (no model)     {timed(lambda: fl.detector.tensor(img), args.runs):6.2f}")
        print(f"  landmark crop (no model)           {timed(lambda: fl.landmarks.tensor(img, r.rect), args.runs):6.2f}")
        print(f"  process(), IMAGE mode, whole frame {timed(lambda: fl.process(img), args.runs // 4):6.2f}")
    frames = frames_of(F / "face_pan.mp4")
    fl = landmarker("video", 1)
    ts = []
    for i, f in enumerate(frames * 3):
        t0 = time.perf_counter()
        fl.process(f, i / 30.0)
        ts.append((time.perf_counter() - t0) * 1e3)
    print(f"process(), VIDEO mode, face_pan x3 (1 thread): median {statistics.median(ts):.2f} ms/frame, "
          f"detector on {fl.detector_runs} of {len(ts)} frames")
    return 0


if __name__ == "__main__":
    sys.exit(main())

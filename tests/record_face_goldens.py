"""Make the face clips (footage/face_pan.mp4, footage/blinks.mp4) and record MediaPipe's own FaceLandmarker on them (not a test).

The clip: business-person.png (mediapipe-samples, Apache-2.0) moved, turned and scaled by a
similarity transform per frame — 640×640, 30 fps, 40 frames; the face pans, rolls ±25°, grows
and shrinks, touches the frame's edge (frames 14–17) and leaves it (frames 26–29), so VIDEO mode
loses and finds it again. Encoded with OpenCV's mp4v (decoded bit-exactly by any OpenCV).

The goldens: mediapipe 0.10.21's Tasks FaceLandmarker (num_faces 1, blend shapes, transformation
matrix) with face_landmarker.task (float16/1, sha256 64184e22…4e0bc9ff) on that clip, IMAGE and
VIDEO mode (timestamps round(1000·i/fps) ms), on business-person.png, grace_hopper.jpg, pose.jpg and
test_image.jpg, and on recordings/pose_squats.mp4 (IMAGE and VIDEO), in the holistic golden format (../shared/data/holistic/README.md), face_landmarker
pipeline only. Run with the scratch environment that has mediapipe, never the project's .venv:

    /work/mpenv/bin/python tests/record_face_goldens.py FACE_LANDMARKER.task

Blinks (tests/test_face_real.py): footage/blinks.mp4 is cut from tensorflow/tfjs-models'
facemesh/demo/input.mp4 (commit 1e559fea, Apache-2.0; 1080×720, 30 fps, sha256 dffc80a9…2fe1b7): a real
face that rests and blinks (source frames 5–38), winks its left eye, then its right, squeezes both
shut (203–249) and blinks (276–285): every third frame of those three runs (10 fps, 32 frames, two
cuts; the first second at rest but for one blink, as a user's calibration meets it), cropped to the
480 px square around the face and scaled to 320×320, mp4v. Its golden is IMAGE mode only (full
rows cost 14 KB a frame). To make it again give the source; ``--only`` records just the named stems:

    /work/mpenv/bin/python tests/record_face_goldens.py FACE_LANDMARKER.task --blink-source input.mp4 --only blinks
"""
from __future__ import annotations

import argparse
import hashlib
import json
import math
import sys
from pathlib import Path

import cv2
import numpy as np

ROOT = Path(__file__).resolve().parent
FOOTAGE = ROOT / "fixtures" / "footage"
OUT = ROOT / "fixtures" / "golden" / "holistic"
SIZE, FPS, FRAMES = 640, 30, 40
TASK_SHA = "64184e229b263107bc2b804c6625db1341ff2bb731874b0bcc2fe6544e0bc9ff"
BLINK_SOURCE_SHA = "dffc80a9cf2e0c36ba7384b2b607389fa8a3d3659c357b43fe5d5e26bc2fe1b7"
BLINK_FRAMES = [*range(5, 39, 3), *range(203, 250, 3), *range(276, 286, 3)]  # source frames (30 fps) kept
BLINK_CROP = (300, 40, 480)             # x, y, side of the square around the face (source pixels)
BLINK_SIZE, BLINK_FPS = 320, 10


def clip_frames(src: np.ndarray) -> list[np.ndarray]:
    face = np.array([514.0, 376.0])  # the face's centre in business-person.png (958×1358)
    frames = []
    for i in range(FRAMES):
        u = i / (FRAMES - 1)
        scale = 0.75 + 0.35 * math.sin(math.pi * u)            # 0.75 → 1.1 → 0.75 of the source
        angle = 25.0 * math.sin(2 * math.pi * u)              # roll, degrees
        target = np.array([320 + 150 * math.sin(2 * math.pi * u * 1.5), 300 + 60 * math.cos(2 * math.pi * u)])
        if 14 <= i <= 17:
            target[0] = 40.0 + 10 * (i - 14)                  # at the left edge, part of the face cut off
        if 26 <= i <= 29:
            target[0] = -400.0                                # gone
        m = cv2.getRotationMatrix2D((float(face[0]), float(face[1])), angle, scale)
        m[:, 2] += target - face
        frames.append(cv2.warpAffine(src, m, (SIZE, SIZE), flags=cv2.INTER_LINEAR, borderMode=cv2.BORDER_CONSTANT,
                                     borderValue=(40, 40, 40)))
    return frames


def blink_frames(source: Path) -> list[np.ndarray]:
    """footage/blinks.mp4's frames from tfjs-models' facemesh/demo/input.mp4 (see the docstring)."""
    if hashlib.sha256(source.read_bytes()).hexdigest() != BLINK_SOURCE_SHA:
        raise SystemExit(f"{source}: not tfjs-models' facemesh/demo/input.mp4 (1e559fea)")
    x, y, side = BLINK_CROP
    cap = cv2.VideoCapture(str(source))
    out, i = [], 0
    while True:
        ok, f = cap.read()
        if not ok or i > BLINK_FRAMES[-1]:
            break
        if i in BLINK_FRAMES:
            out.append(cv2.resize(f[y:y + side, x:x + side], (BLINK_SIZE, BLINK_SIZE), interpolation=cv2.INTER_AREA))
        i += 1
    assert len(out) == len(BLINK_FRAMES), len(out)
    return out


def write_clip(path: Path, frames: list[np.ndarray], fps: float) -> list[np.ndarray]:
    """Encode with OpenCV's mp4v and give back the decoded frames (the goldens are of those, as the
    tests read them)."""
    h, w = frames[0].shape[:2]
    vw = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*"mp4v"), fps, (w, h))
    for f in frames:
        vw.write(f)
    vw.release()
    cap = cv2.VideoCapture(str(path))
    decoded = []
    while True:
        ok, f = cap.read()
        if not ok:
            break
        decoded.append(f)
    assert len(decoded) == len(frames), len(decoded)
    return decoded


def _r(v, nd=5):
    return [round(float(x), nd) for x in v]


def face_entry(res) -> dict:
    if not res.face_landmarks:
        return {"face": None, "blendshapes": None, "matrix": None}
    lm = res.face_landmarks[0]
    return {"face": [_r((p.x, p.y, p.z)) for p in lm],
            "blendshapes": {c.category_name: round(float(c.score), 6) for c in res.face_blendshapes[0]},
            "matrix": [_r(row) for row in np.asarray(res.facial_transformation_matrixes[0])]}


def read_clip(path: Path) -> tuple[list[np.ndarray], float]:
    cap = cv2.VideoCapture(str(path))
    fps, frames = cap.get(cv2.CAP_PROP_FPS), []
    while True:
        ok, f = cap.read()
        if not ok:
            break
        frames.append(f)
    return frames, fps


def main() -> int:
    import mediapipe as mp
    from mediapipe.tasks.python import BaseOptions
    from mediapipe.tasks.python import vision

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("task", type=Path, help="face_landmarker.task (float16/1)")
    ap.add_argument("--blink-source", type=Path, help="tfjs-models' facemesh/demo/input.mp4: (re)make footage/blinks.mp4")
    ap.add_argument("--only", nargs="+", metavar="STEM", help="record only these stems (face_pan, blinks, grace_hopper …)")
    args = ap.parse_args()
    if hashlib.sha256(args.task.read_bytes()).hexdigest() != TASK_SHA:
        raise SystemExit(f"{args.task}: not face_landmarker.task float16/1")
    wanted = (lambda stem: stem in args.only) if args.only else (lambda stem: True)

    def landmarker(mode):
        return vision.FaceLandmarker.create_from_options(vision.FaceLandmarkerOptions(
            base_options=BaseOptions(model_asset_path=str(args.task)), running_mode=mode, num_faces=1,
            output_face_blendshapes=True, output_facial_transformation_matrixes=True))

    jobs = []
    if wanted("face_pan"):
        decoded = write_clip(FOOTAGE / "face_pan.mp4", clip_frames(cv2.imread(str(FOOTAGE / "business-person.png"))), FPS)
        jobs += [("face_pan", decoded, FPS, "image"), ("face_pan", decoded, FPS, "video")]
    if wanted("blinks"):
        clip = FOOTAGE / "blinks.mp4"
        if args.blink_source:
            decoded = write_clip(clip, blink_frames(args.blink_source), BLINK_FPS)
        else:
            decoded, _ = read_clip(clip)
        jobs.append(("blinks", decoded, BLINK_FPS, "image"))
    for still in ("business-person.png", "grace_hopper.jpg", "pose.jpg", "test_image.jpg"):
        if wanted(Path(still).stem):
            jobs.append((Path(still).stem, [cv2.imread(str(FOOTAGE / still))], None, "image"))
    if wanted("pose_squats"):  # recordings/pose_squats.mp4: a whole body whose small face MediaPipe never finds
        squats, squats_fps = read_clip(ROOT.parent / "recordings" / "pose_squats.mp4")
        jobs += [("pose_squats", squats, squats_fps, "image"), ("pose_squats", squats, squats_fps, "video")]
    names = None
    for stem, imgs, fps, mode in jobs:
        lmk = landmarker(vision.RunningMode.VIDEO if mode == "video" else vision.RunningMode.IMAGE)
        rows = []
        for i, bgr in enumerate(imgs):
            image = mp.Image(image_format=mp.ImageFormat.SRGB, data=np.ascontiguousarray(bgr[:, :, ::-1]))
            ts = round(1000 * i / fps) if fps else 0
            res = lmk.detect_for_video(image, ts) if mode == "video" else lmk.detect(image)
            e = face_entry(res)
            if e["blendshapes"]:
                names = list(e["blendshapes"])
            rows.append({"t": ts / 1000.0, "face_landmarker": e})
        h, w = imgs[0].shape[:2]
        header = {"format": "posebridge.holistic", "version": 1, "source": f"{stem}{'.mp4' if fps else ''}",
                  "width": w, "height": h, "fps": fps, "frames": len(imgs), "mode": mode,
                  "producer": f"mediapipe {mp.__version__} Tasks FaceLandmarker (RunningMode.{mode.upper()})",
                  "pipelines": {"face_landmarker": {"models": [{"file": "face_landmarker.task", "sha256": TASK_SHA}]}},
                  "schema": {"face": "478 x [x, y, z] normalised", "matrix": "4x4 row-major, canonical face -> camera, cm"},
                  "blendshape_names": names}
        path = OUT / f"{stem}.{mode}.face_landmarker.jsonl"
        path.write_text("\n".join(json.dumps(r, separators=(",", ":")) for r in [header, *rows]) + "\n")
        found = sum(1 for r in rows if r["face_landmarker"]["face"])
        print(f"{path.name}: {found} of {len(rows)} frames with a face, {path.stat().st_size} bytes")
    for clip in ("face_pan.mp4", "blinks.mp4"):
        if wanted(Path(clip).stem):
            print(f"{clip}: {(FOOTAGE / clip).stat().st_size} bytes")
    return 0


if __name__ == "__main__":
    sys.exit(main())

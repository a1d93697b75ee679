"""Print the solver's accuracy (issue 11's figures) on synthetic motion and CMU mocap.

    .venv/bin/python tests/solver_report.py [--avatar NAME] [--smoothing live|offline|off] [--lag N]
                                            [--noise clean|mediapipe|both] [--per-bone]

One table per avatar (``default`` and the avatars in tests/fixtures/avatars; ``--avatar`` picks
one), one row per motion and noise level ("clean", or "mp": MediaPipe-level landmark noise,
tests/solver_eval.py NOISE_STD). All figures in degrees; each is the worst bone's (e.g. ``long``
= the largest median over upper/lower arms and legs). Columns:

  long, ends      direction error of the long bones / hands and feet: median and p95
  hinge           hinge plane error where the true flexion > 20°: median
  pure            elbow/knee purity (lower bone out of its hinge plane): median and p95
  hips chest head facing (+Z of the bone): median; hips→ chest→: the same seen from above
  foot palm       the foot's up axis (+Y) / the palm's normal (−Y): median
  jit, jitE       jitter |Δ²d_solved − Δ²d_true|: median over frames, long bones / hands and feet
  flips           frames where a local rotation jumps > 30° while the truth moves < 10°
"""
from __future__ import annotations

import argparse
import sys
import zlib
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))            # solver_eval
sys.path.insert(0, str(Path(__file__).resolve().parents[1]))        # core, protocols

import numpy as np  # noqa: E402

import solver_eval as E  # noqa: E402
from posebridge.core.solver import MAX_SMOOTHING_LAG, SMOOTHING_MODES, SolverConfig  # noqa: E402

COLUMNS = (("long", "dir.long.med"), ("p95", "dir.long.p95"), ("ends", "dir.ends.med"), ("p95", "dir.ends.p95"),
           ("hinge", "hinge.med"), ("pure", "purity.med"), ("p95", "purity.p95"),
           ("hips", "facing.hips.med"), ("chest", "facing.chest.med"), ("head", "facing.head.med"),
           ("hips→", "heading.hips.med"), ("chest→", "heading.chest.med"),
           ("foot", "up.med"), ("palm", "palm.med"), ("jit", "jitter.long.med"), ("jitE", "jitter.ends.med"),
           ("flips", "flips"))


def _row(label: str, s: dict[str, float]) -> str:
    cells = [f"{s[k]:6.0f}" if k == "flips" else f"{s[k]:6.2f}" for _, k in COLUMNS]
    return f"{label:<24}" + " ".join(cells)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description="The solver's accuracy against synthetic and mocap ground truth.")
    ap.add_argument("--avatar", help="default, or a file name in tests/fixtures/avatars (all when left out)")
    ap.add_argument("--smoothing", choices=SMOOTHING_MODES, default=SolverConfig().smoothing)
    ap.add_argument("--lag", type=int, default=0, help=f"live smoothing lag, frames (0–{MAX_SMOOTHING_LAG})")
    ap.add_argument("--noise", choices=("clean", "mediapipe", "both"), default="both")
    ap.add_argument("--per-bone", action="store_true", help="also print each bone's direction error and jitter")
    a = ap.parse_args(argv)
    try:
        cfg = SolverConfig(smoothing=a.smoothing, smoothing_lag=a.lag)
    except ValueError as exc:
        ap.error(str(exc))
    skels = E.skeletons()
    if a.avatar is not None and a.avatar not in skels:
        ap.error(f"unknown avatar {a.avatar!r}: choose from {', '.join(skels)}")
    noises = {"clean": [False], "mediapipe": [True], "both": [False, True]}[a.noise]
    print(f"smoothing {cfg.smoothing}, lag {cfg.smoothing_lag}; degrees")
    for name, skel in skels.items():
        if a.avatar is not None and name != a.avatar:
            continue
        print(f"\n{name}")
        print(" " * 24 + " ".join(f"{c:>6}" for c, _ in COLUMNS))
        for motion in E.motions(skel):
            for noisy in noises:
                rows = E.add_noise(motion.rows, zlib.crc32(motion.name.encode())) if noisy else motion.rows
                m = E.measure(skel, motion, E.solve(skel, motion.t, rows, cfg))
                s = E.summarize(m)
                print(_row(f"{motion.name} {'mp' if noisy else 'clean'}", s))
                if a.per_bone:
                    for b in E.LIMBS:
                        print(f"    {b:<16} dir {s[f'dir.{b}.med']:6.2f} / {s[f'dir.{b}.p95']:6.2f}"
                              f"   jitter {s[f'jitter.{b}.med']:6.2f}")
                flips = E.flip_frames(m)
                if not noisy:                   # where, on clean input (under noise: only how many)
                    for bone, frame in flips[:10]:
                        print(f"    flip: {bone} at frame {frame} (t = {motion.t[frame]:.3f} s)")
                    if len(flips) > 10:
                        print(f"    … and {len(flips) - 10} more")
    return 0


if __name__ == "__main__":
    np.seterr(all="ignore")
    sys.exit(main())

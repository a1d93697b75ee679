"""The solver's smoothing on landmarks with MediaPipe's own noise level, against ground truth:
fast synthetic motion through forward kinematics, on the robot VRM 1.0 and the default skeleton.

Noise (issue 11, measured on MediaPipe's IMAGE-mode world landmarks of real footage): per axis
0.8 cm on body joints, 0.6 cm on the face, 1.5 cm on the hand points, 1.0 cm on heels and toes.
Jitter = per frame |Δ²(solved bone direction) − Δ²(true direction)| in degrees, median over frames.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from posebridge.core import quat
from posebridge.core.skeleton import default_skeleton, forward_kinematics
from posebridge.core.solver import Solver, SolverConfig
from posebridge.core.synth import pose_landmarks, random_motion, with_visibility
from posebridge.protocols.vrm import load_avatar
from solver_eval import rest_directions

FIXTURES = Path(__file__).with_name("fixtures")
LONG = ("leftUpperArm", "leftLowerArm", "rightUpperArm", "rightLowerArm",
        "leftUpperLeg", "leftLowerLeg", "rightUpperLeg", "rightLowerLeg")
ENDS = ("leftHand", "rightHand", "leftFoot", "rightFoot")
#: (long bones error, jitter; hands and feet error, jitter), degrees (issue 11).
BARS = {"offline": (3.0, 3.0, 11.0, 10.0), "live": (4.5, 6.0, 15.0, 20.0)}


def mediapipe_noise(shape: tuple, rng: np.random.Generator) -> np.ndarray:
    sigma = np.full(33, 0.008)
    sigma[:11], sigma[17:23], sigma[29:] = 0.006, 0.015, 0.010
    return rng.normal(0.0, 1.0, shape) * sigma[:, None]


def directions(skel, local: np.ndarray) -> dict[str, np.ndarray]:
    rot, _ = forward_kinematics(skel, local, np.zeros(local.shape[:-2] + (3,)))
    rest = rest_directions(skel)
    return {b: quat.rotate(rot[:, skel.index[b]], rest[b]) for b in LONG + ENDS}


def scores(skel, truth: np.ndarray, solved: np.ndarray) -> tuple[float, float, float, float]:
    td, sd = directions(skel, truth), directions(skel, solved)

    def err(bones):
        return float(np.median(np.concatenate(
            [np.degrees(np.arccos(np.clip((sd[b] * td[b]).sum(-1), -1, 1))) for b in bones])))

    def jitter(bones):
        d2 = lambda d: d[2:] - 2 * d[1:-1] + d[:-2]  # noqa: E731
        return float(np.median(np.concatenate([np.degrees(np.linalg.norm(d2(sd[b]) - d2(td[b]), axis=-1))
                                               for b in bones])))
    return err(LONG), jitter(LONG), err(ENDS), jitter(ENDS)


@pytest.fixture(scope="module", params=["default", "robot"])
def clip(request):
    skel = default_skeleton() if request.param == "default" else \
        load_avatar(FIXTURES / "avatars" / "addon_debug_robot_vrm1.vrm").skeleton
    rng = np.random.default_rng(21)
    t, truth = random_motion(skel, 40.0, 30.0, rng, key_every=0.4)     # a new pose every 0.4 s
    clean = pose_landmarks(skel, truth)
    return skel, t, truth, with_visibility(clean + mediapipe_noise(clean.shape, rng))


@pytest.mark.parametrize("mode,lag", [("live", 0), ("live", 1), ("offline", 0)])
def test_smoothing_meets_the_bars_on_fast_motion(clip, mode, lag):
    skel, t, truth, rows = clip
    got = scores(skel, truth, Solver(skel, SolverConfig(smoothing=mode, smoothing_lag=lag)).solve_rows(t, rows)[0])
    raw = scores(skel, truth, Solver(skel, SolverConfig(smoothing="off")).solve_rows(t, rows)[0])
    bars = BARS[mode]
    for name, value, bar, unfiltered in zip(("long bones", "long-bone jitter", "hands/feet", "hands/feet jitter"),
                                            got, bars, raw):
        assert value <= bar, (name, value, bar)
    assert got[1] < 0.8 * raw[1] and got[3] < 0.8 * raw[3], (got, raw)    # the filter really filters
    assert got[0] < raw[0] + 0.5, (got, raw)                              # and costs no accuracy


def test_strength_trades_smoothness_for_lag(clip):
    """Lower strength = smoother (less jitter) and more lag (more error on fast motion)."""
    skel, t, truth, rows = clip
    soft, hard = (scores(skel, truth, Solver(skel, SolverConfig(smoothing_strength=x)).solve_rows(t, rows)[0])
                  for x in (0.1, 10.0))
    assert soft[1] < hard[1] and soft[3] < hard[3]
    assert soft[0] > hard[0]

"""The avatar in the world (issue 17) on a dance: the synthetic clip of tests/world_dance.py (hip
sway, a grapevine and step-touches across the camera's view, steps toward and away from it, a 360°
turn on the left foot's ball, a hop, the arms overhead) seen through world_eval's pinhole camera,
1 m high, pitched down 0°, 20° and 35°, with MediaPipe-level noise. The bars are the issue's for
"walking and dance": whole-body lean median ≤ 4°, root horizontal median ≤ 3 cm after the first
frame's offset and drift ≤ 5 cm, feet sliding during true contacts median ≤ 3 cm and p95 ≤ 10 cm,
never more than 2 cm below the floor, and with a level camera no worse lean than today's solve."""
from __future__ import annotations

from functools import lru_cache

import numpy as np
import pytest

from posebridge.core import landmarks as L
from posebridge.core.skeleton import default_skeleton
from posebridge.core.solver import F_LEG_CHAIN, Solver, SolverConfig
from posebridge.protocols.vrm import load_avatar
from solver_eval import FIXTURES
from world_dance import HOP, HOP_PUSH_S, PIVOT, RISE_S, STEP_S, STEPS
from world_eval import (SOLES, Camera, contact_slides, measure, observe, person_leg, resampled, scene, solve,
                        solved_soles, summary)

MODES = {"live": (SolverConfig(), True), "offline": (SolverConfig(smoothing="offline"), False),
         "today-live": (SolverConfig(root_motion=False), False),
         "today-offline": (SolverConfig(root_motion=False, smoothing="offline"), False)}
SKELETONS = ("default", "robot")


@lru_cache(maxsize=None)
def _skeleton(who: str):
    if who == "default":
        return default_skeleton()
    return load_avatar(FIXTURES / "avatars" / "addon_debug_robot_vrm1.vrm").skeleton


@lru_cache(maxsize=None)
def _solved(who: str, pitch: float, mode: str, seed: int = 0, fps: float = 30.0):
    """``(summary, local, hips, tilts)`` of the dance solved on ``who`` (one solve per cell, shared
    by the tests that judge it)."""
    skel = _skeleton(who)
    sc = scene("dance") if fps == 30.0 else resampled(scene("dance"), fps)
    seen = observe(sc, Camera(pitch_deg=pitch), seed=seed)
    cfg, live = MODES[mode]
    local, hips, tilts = solve(skel, sc, seen, cfg, live)
    return summary(measure(skel, sc, seen, local, hips, tilts)), local, hips, tilts


def _segments(c: np.ndarray) -> list[tuple[int, int]]:
    """``(first, last)`` frames of each run of True in ``c``."""
    d = np.diff(np.concatenate(([0], c.astype(int), [0])))
    return list(zip(np.flatnonzero(d == 1), np.flatnonzero(d == -1) - 1))


def test_the_dance_ground_truth_is_a_dance():
    """The clip does what tests/world_dance.py says, judged on its landmarks with world_eval's
    contact rule (a sole point within 3 cm of the floor and slower than 0.3 m/s): every foot
    touches down again and again, no planted point moves (the turn's toe included: the foot turns
    about it), the turn sweeps the left foot round a whole turn on its toe with the heel up, the
    hop has every sole point off the floor for about 0.2 s, the person travels across the view
    and toward the camera, and the hands go over the head."""
    sc = scene("dance")
    fps = 1.0 / np.median(np.diff(sc.t))
    assert fps == pytest.approx(30.0) and 12.0 <= sc.t[-1] <= 15.0
    for j in range(4):
        segs = _segments(sc.contact[:, j])
        assert len(segs) >= 8, (SOLES[j], len(segs))
        for s0, e in segs:
            p = sc.points[s0:e + 1, SOLES[j]]
            moved = np.linalg.norm((p - p[0])[:, [0, 2]], axis=-1).max()
            assert moved <= 0.01, (SOLES[j], s0, e, moved)
    # Steps last a real step's time: each lift of a toe off the floor (but the turn's and the
    # hop's) between 0.3 and 0.6 s, each step STEP_S.
    assert 0.4 <= STEP_S <= 0.6 and len(STEPS) >= 12
    turn = (PIVOT[0] - 0.1, PIVOT[0] + 2 * RISE_S + PIVOT[3] + 0.1)
    for j in (1, 3):
        for s0, e in _segments(~sc.contact[:, j]):
            if s0 == 0 or e == len(sc.t) - 1 or turn[0] <= sc.t[s0] <= turn[1] or abs(sc.t[s0] - HOP) < 0.5:
                continue
            assert 0.3 <= (e - s0 + 1) / fps <= 0.6, (SOLES[j], s0, e)
    # The turn: the left toe planted throughout, the heel up, the foot's heading round 360°.
    i0, i1 = np.searchsorted(sc.t, [PIVOT[0] + RISE_S, PIVOT[0] + RISE_S + PIVOT[3]])
    assert PIVOT[1] == "left" and sc.contact[i0:i1 + 1, 1].all()
    assert np.all(sc.points[i0:i1 + 1, L.LEFT_HEEL, 1] > 0.03)
    along = sc.points[:, L.LEFT_FOOT_INDEX] - sc.points[:, L.LEFT_HEEL]
    heading = np.degrees(np.unwrap(np.arctan2(along[:, 0], along[:, 2])))
    assert abs(heading[i1] - heading[i0]) >= 355.0, heading[i1] - heading[i0]
    assert not sc.contact[i0:i1 + 1, 2:].any()          # the right foot up, carried round
    # The hop: all four sole points above 3 cm for 0.17–0.3 s, no contact then.
    air = np.all(sc.points[:, SOLES, 1] > 0.03, axis=1)
    flights = _segments(air)
    assert len(flights) == 1, flights
    (a0, a1), = flights
    assert 0.17 <= (a1 - a0 + 1) / fps <= 0.3 and abs(sc.t[a0] - HOP - HOP_PUSH_S) < 0.15, (a0, a1)
    assert not sc.contact[a0:a1 + 1].any()
    # Across the view (±X: from the start 0.8 m to the left, then 1.2 m back) and toward it.
    x = sc.hips[:, 0] - sc.hips[0, 0]
    assert x.max() >= 0.7 and x.min() <= -0.35, (x.max(), x.min())
    assert np.ptp(sc.hips[:, 2]) >= 0.35
    over = np.minimum(sc.points[:, L.LEFT_WRIST, 1], sc.points[:, L.RIGHT_WRIST, 1]) > sc.points[:, L.NOSE, 1] + 0.15
    assert over.sum() / fps >= 2.0


@pytest.mark.parametrize("mode", ["live", "offline"])
@pytest.mark.parametrize("pitch", [0.0, 20.0, 35.0])
@pytest.mark.parametrize("who", SKELETONS)
def test_dance_lean_root_and_feet(who, pitch, mode):
    """The issue's bars on the dance, human proportions and the robot (its pelvis 0.5 m wide)."""
    s, _, _, tilts = _solved(who, pitch, mode)
    today = _solved(who, pitch, "today-" + mode)[0]
    assert tilts[-1]["source"] == "floor", tilts[-1]
    assert s["up.med"] <= 4.0, s
    assert s["root.med"] <= 0.03 and s["drift"] <= 0.05, s
    assert s["slide.med"] <= 0.03 and s["slide.p95"] <= 0.10 and s["sink.max"] <= 0.02, s
    # The checks can fail: today's solve stands on one spot, its feet slide, it leans with the camera.
    assert today["root.med"] > 0.2 and today["slide.med"] > 0.05, today
    if pitch == 0.0:
        assert s["up.med"] <= today["up.med"] + 0.6, (s, today)
    else:
        assert today["up.med"] >= pitch - 3.0, today


@pytest.mark.parametrize("seed", [1, 2])
@pytest.mark.parametrize("who", SKELETONS)
def test_dance_other_noise_seeds_live(who, seed):
    """The same bars live on other noise draws, every pitch."""
    for pitch in (0.0, 20.0, 35.0):
        s, _, _, tilts = _solved(who, pitch, "live", seed)
        assert tilts[-1]["source"] == "floor", (pitch, tilts[-1])
        assert s["up.med"] <= 4.0 and s["root.med"] <= 0.03 and s["drift"] <= 0.05, (pitch, s)
        assert s["slide.med"] <= 0.03 and s["slide.p95"] <= 0.10 and s["sink.max"] <= 0.02, (pitch, s)


@pytest.mark.parametrize("mode", ["live", "offline"])
@pytest.mark.parametrize("pitch", [0.0, 20.0, 35.0])
@pytest.mark.parametrize("who", ["default", "robot"])
def test_dance_turn_holds_the_planted_toe(who, pitch, mode):
    """The 360° turn on the left ball: its toe stands (a true contact the whole turn) while the foot
    turns about it. The issue's p95 slide bar on the turn's frames alone: ≤ 10 cm from where the
    toe's contact began. The lock's drift is the one of the heel and the toe that moved less: the
    heel–toe midpoint circles the planted toe 13 cm out, and judged by it the lock let go 100° into
    the turn, where the robot's 0.5 m pelvis carried its unlocked toe 24–30 cm."""
    sc = scene("dance")
    skel = _skeleton(who)
    _, local, hips, _ = _solved(who, pitch, mode)
    scale = Solver(skel, SolverConfig(smoothing="off"))._rig.rf[F_LEG_CHAIN] / person_leg(sc)
    i0, i1 = np.searchsorted(sc.t, [PIVOT[0] + RISE_S, PIVOT[0] + RISE_S + PIVOT[3]])
    held = [(s0, d) for j, s0, d in contact_slides(sc, solved_soles(skel, local, hips) / scale)
            if SOLES[j] == L.LEFT_FOOT_INDEX and s0 <= i0 and s0 + len(d) > i1]
    assert len(held) == 1, "the turn's toe is one true contact"
    (s0, d), = held
    turn = d[i0 - s0:i1 - s0 + 1]
    assert np.percentile(turn, 95) <= 0.10, np.round(turn * 100, 1)


def test_dance_at_60_fps():
    """The dance resampled to 60 fps, live at 20° (as test_world_placement's other frame rates):
    the same bars."""
    s, _, _, tilts = _solved("default", 20.0, "live", 1, 60.0)
    assert tilts[-1]["source"] == "floor" and s["tilt.med"] <= 1.5 and s["up.med"] <= 4.0, s
    assert s["root.med"] <= 0.03 and s["drift"] <= 0.05, s
    assert s["slide.med"] <= 0.03 and s["slide.p95"] <= 0.10 and s["sink.max"] <= 0.02, s

"""A synthetic dance clip for the world harness (tests/world_eval.py; issue 17's "walking and dance").

There is no dance mocap among the fixtures, so the motion is built as tests/world_boxing.py builds
boxing: the default skeleton posed by forward kinematics, the legs by the analytic two-bone IK
(:func:`world_boxing.place_leg`) onto feet that stand where the script below says. What a dance does
that the walk, the crouch and the boxing do not:

- weight shifts with a hip sway (the pelvis ±8 cm sideways and rolled with it, the feet planted);
- a grapevine to the left (side, cross behind, side, close) and step-touches back to the right:
  the person travels sideways across the camera's view, +0.8 m then −0.4 m (1.2 m back);
- a step toward the camera (0.4 m) and one away from it;
- a full 360° turn in place on the left foot's ball: its toe point planted (the rotation's
  centre), its heel 7 cm up, the right foot lifted beside it, turning with the body (1.2 s);
- a small hop: both feet more than 3 cm off the floor for about 0.2 s, a crouch before and after;
- the arms out, overhead during the turn, up on the hop and overhead again at the end.

Steps take :data:`STEP_S` (0.5 s: a 0.1 s push-off, the heel rising about the planted toe, then a
0.4 s swing); a planted foot is flat (heel and toe on the floor) and does not move, except for the
turn (about its toe) and the push-offs (about the toe). Frame: VRM1 world (metres, +Y up, the floor
at y = 0 after the scene's own floor fit, the person facing +Z, +X its left; the camera of
world_eval stands on +Z), 30 fps, 14.5 s.

:func:`dance_points` returns ``(t, points (N, 33, 3), hips (N, 3))``; :func:`world_eval.scene`
turns it into a :class:`world_eval.Scene`. :data:`PIVOT` and :data:`HOP` say where the turn and
the flight are, for the tests.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from posebridge.core import landmarks as L
from posebridge.core import quat
from posebridge.core.skeleton import Skeleton, default_skeleton, forward_kinematics
from world_boxing import _ease, _rot, place_leg, scripted_points

X, Y, Z = np.eye(3)
FPS, SECONDS = 30.0, 14.5
STEP_S, PUSH_S, LIFT_M = 0.5, 0.1, 0.07   # a step: push-off (heel up about the toe), then the swing
PUSH_DEG = 20.0                            # the foot's pitch (toe down) at the end of a push-off
SWAY = ((1.0, 3.0), (12.9, 14.3))          # hip-sway spans (s): the pelvis ±SWAY_M sideways at 1 Hz
SWAY_M, SWAY_ROLL_DEG_M = 0.08, 75.0       # the pelvis rolls toward the loaded leg, degrees per metre
KNEES_M = 0.05                             # the hips this much below rest: knees a little bent
#: The turn: (start s, side, degrees, seconds); the heel rises over RISE_S before, lowers after.
PIVOT = (10.0, "left", 360.0, 1.2)
RISE_S, PIVOT_PITCH_DEG = 0.15, 15.0
#: The hop: (start s); a crouch before it, the push-off, the flight (feet up HOP_M, sin²), landing.
HOP = 12.0
HOP_PUSH_S, HOP_FLIGHT_S, HOP_M = 0.1, 0.32, 0.10
HALF_FOOT = 0.1325                         # heel → toe / 2 of the default skeleton's sole markers


@dataclass(frozen=True)
class Step:
    """At ``t0``, ``side`` steps to put its foot's centre (heel–toe midpoint on the floor) at
    ``x, z`` (metres, world), heading ``yaw`` degrees (about +Y; 0 = +Z, positive toward +X)."""

    t0: float
    side: str
    x: float
    z: float
    yaw: float


_OUT = 8.0     # feet turned out: the left toe toward +X, the right toward −X
#: Where each foot stands at the start (centre x, z, yaw).
START = {"left": (0.13, 0.0, _OUT), "right": (-0.13, 0.0, -_OUT)}
STEPS = (
    # Grapevine to the left: side, cross behind, side, close.
    Step(3.0, "left", 0.48, 0.0, _OUT), Step(3.5, "right", 0.52, -0.17, -20.0),
    Step(4.0, "left", 0.90, 0.0, _OUT), Step(4.5, "right", 0.64, 0.0, -_OUT),
    # Step-touches to the right, three of them.
    Step(5.0, "right", 0.24, 0.0, -_OUT), Step(5.5, "left", 0.50, 0.0, _OUT),
    Step(6.0, "right", -0.16, 0.0, -_OUT), Step(6.5, "left", 0.10, 0.0, _OUT),
    Step(7.0, "right", -0.56, 0.0, -_OUT), Step(7.5, "left", -0.30, 0.0, _OUT),
    # A step toward the camera (+Z) and the other foot closing; then away again.
    Step(8.0, "left", -0.30, 0.40, _OUT), Step(8.5, "right", -0.56, 0.40, -_OUT),
    Step(9.0, "right", -0.56, 0.0, -_OUT), Step(9.5, "left", -0.30, 0.0, _OUT),
)


def _keys(t: np.ndarray, keys: list[tuple[float, float]]) -> np.ndarray:
    """A value eased from key to key ``(time s, value)``; held before the first and after the last."""
    out = np.full(len(t), keys[0][1], dtype=np.float64)
    for (t0, v0), (t1, v1) in zip(keys, keys[1:]):
        out += (v1 - v0) * _ease((t - t0) / (t1 - t0))
    return out


def _bump(t: np.ndarray, t0: float, length: float) -> np.ndarray:
    """0 → 1 → 0 over ``[t0, t0 + length]`` (sin²: no speed at either end)."""
    return np.sin(np.pi * np.clip((t - t0) / length, 0.0, 1.0)) ** 2


def _wrap(deg: float) -> float:
    return (deg + 180.0) % 360.0 - 180.0


def _toe_of(x: float, z: float, yaw: float) -> np.ndarray:
    """The toe point on the floor (y = 0 here) of a flat foot centred at ``x, z``."""
    a = np.radians(yaw)
    return np.array([x, 0.0, z]) + HALF_FOOT * np.array([np.sin(a), 0.0, np.cos(a)])


def _turn(t: np.ndarray) -> np.ndarray:
    """The body's and the pivot foot's added heading (degrees): 0 → :data:`PIVOT`'s turn."""
    t0, _, deg, dur = PIVOT
    return deg * _ease((t - t0 - RISE_S) / dur)


def _foot_track(t: np.ndarray, side: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(toe (N, 3) world with y = 0 on the floor, yaw (N,) degrees, pitch (N,) degrees toe down)``
    of one foot. Flat and still between steps; a step pitches it about its toe (push-off), then
    swings the toe to the new place, the heading eased the short way round, the pitch back to 0."""
    n = len(t)
    toe = np.repeat(_toe_of(*START[side])[None], n, axis=0)
    yaw = np.full(n, START[side][2])
    pitch = np.zeros(n)
    for st in (s for s in STEPS if s.side == side):
        at = t >= st.t0
        old_toe, old_yaw = toe[at][0].copy(), yaw[at][0]
        new_toe = _toe_of(st.x, st.z, st.yaw)
        turn = _wrap(st.yaw - old_yaw)
        u = (t[at] - st.t0 - PUSH_S) / (STEP_S - PUSH_S)
        e = _ease(u)[:, None]
        toe[at] = old_toe + e * (new_toe - old_toe)
        toe[at, 1] = LIFT_M * np.sin(np.pi * np.clip(u, 0.0, 1.0)) ** 2
        yaw[at] = old_yaw + turn * e[:, 0]
        pitch[at] = PUSH_DEG * (_ease((t[at] - st.t0) / PUSH_S) - _ease(u))
    t0, pivot_side, _, dur = PIVOT
    if side == pivot_side:
        # On the ball: the heel rises about the toe, the foot turns about the toe, the heel lowers.
        yaw += _turn(t)
        pitch += PIVOT_PITCH_DEG * (_ease((t - t0) / RISE_S) - _ease((t - t0 - RISE_S - dur) / RISE_S))
    else:
        # The free foot: lifted beside the pivot foot and carried round with the body, pulled in
        # toward it, pointed; put down where it was (the turn is a whole one).
        other, _, _ = _foot_track(t, pivot_side)
        at = np.flatnonzero(t >= t0)[0]
        off = toe[at] - other[at]
        end = t0 + 2.0 * RISE_S + dur
        b = _ease((t - t0) / 0.25) * _ease((end - t) / 0.25)
        a = np.radians(_turn(t))
        c, s = np.cos(a), np.sin(a)
        k = 1.0 - 0.4 * b
        orbit = other + np.stack((c * off[0] + s * off[2], np.zeros(n), -s * off[0] + c * off[2]), 1) * k[:, None]
        live = (t >= t0) & (t <= end)
        toe[live] = orbit[live]
        toe[live, 1] = 0.09 * b[live]
        yaw[live] += _turn(t)[live]
        pitch[live] += 20.0 * b[live]
    # The hop, in place: both feet pitched about the toes, up (sin²) and down flat.
    push = _ease((t - HOP) / HOP_PUSH_S)
    fl = (t - HOP - HOP_PUSH_S) / HOP_FLIGHT_S
    toe[:, 1] += HOP_M * _bump(t, HOP + HOP_PUSH_S, HOP_FLIGHT_S)
    pitch += 25.0 * (push - _ease(fl))
    return toe, yaw, pitch


def _hips_track(t: np.ndarray, feet: dict) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(hips position x, z (N, 2), sway (N,) metres along the body's x, body yaw (N,) degrees)``:
    over the feet that carry the weight (a foot's support point its centre when flat, its ball
    when on it), eased over 0.12 s so the weight moves before a step as a dancer's does."""
    num, den = np.zeros((len(t), 2)), np.zeros(len(t))
    for toe, yaw, pitch in feet.values():
        a = np.radians(yaw)
        ball = np.clip(pitch / PIVOT_PITCH_DEG, 0.0, 1.0)
        support = toe[:, [0, 2]] - (HALF_FOOT * (1.0 - ball))[:, None] * np.stack((np.sin(a), np.cos(a)), 1)
        w = 1.0 - np.clip(toe[:, 1] / 0.02, 0.0, 1.0) + 1e-3      # a lifted foot carries none
        num += w[:, None] * support
        den += w
    xz = num / den[:, None]
    k = np.exp(-0.5 * (np.arange(-12, 13) / (0.12 * FPS)) ** 2)
    k /= k.sum()
    pad = np.pad(xz, ((12, 12), (0, 0)), mode="edge")
    xz = np.stack([np.convolve(pad[:, i], k, mode="valid") for i in range(2)], 1)
    sway = np.zeros(len(t))
    for t0, t1 in SWAY:
        env = _ease((t - t0) / 0.3) * _ease((t1 - t) / 0.3)
        sway += SWAY_M * env * np.sin(2.0 * np.pi * (t - t0))
    return xz, sway, _turn(t)


def dance_local(skel: Skeleton, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``(local (N, B, 4), hips_position (N, 3))`` of the script on ``skel``."""
    n, ix = len(t), skel.index
    q = quat.identity((n, len(skel.names)))
    feet = {s: _foot_track(t, s) for s in ("left", "right")}
    xz, sway, yaw = _hips_track(t, feet)
    roll = SWAY_ROLL_DEG_M * sway
    # The hips bone: the body's heading (the turn), a little twist into the travel, the sway's roll.
    twist = 6.0 * np.sin(2.0 * np.pi * (t - 3.0) / 1.0) * ((t > 3.0) & (t < 5.0))
    q_hips = quat.mul(_rot(Y, yaw + twist), quat.mul(_rot(Z, roll), _rot(X, np.full(n, 4.0))))
    q[:, ix["hips"]] = q_hips
    for b, k in (("spine", -0.4), ("chest", -0.3), ("upperChest", -0.2)):
        if b in ix:
            q[:, ix[b]] = quat.mul(_rot(Y, -0.5 * twist), _rot(Z, k * roll))
    q[:, ix["head"]] = _rot(Z, -0.2 * roll)
    # The arms: down, out to the sides for the travel, overhead for the turn, up on the hop,
    # overhead and swaying at the end (elevation from the T-pose, degrees: −75 down, 80 overhead).
    elev = _keys(t, [(0.0, -75.0), (1.0, -75.0), (1.6, -45.0), (2.9, -45.0), (3.2, 0.0), (7.8, 0.0),
                     (8.2, -60.0), (9.5, -60.0), (10.1, 80.0), (11.4, 80.0), (11.8, -60.0),
                     (12.05, -70.0), (12.2, 70.0), (12.6, 70.0), (12.9, 80.0), (14.3, 80.0)])
    elbow = _keys(t, [(0.0, 10.0), (9.5, 10.0), (10.1, 35.0), (11.4, 35.0), (11.8, 10.0), (12.9, 10.0),
                      (13.2, 25.0)])
    wave = 20.0 * np.sin(2.0 * np.pi * (t - 12.9) / 1.4) * ((t > 12.9) & (t < 14.3))
    for s, sgn in (("left", 1.0), ("right", -1.0)):
        swing = 15.0 + 10.0 * np.sin(2.0 * np.pi * t / 1.0 + (0.0 if sgn > 0 else np.pi)) * (t > 3.0) * (t < 7.8)
        q[:, ix[f"{s}UpperArm"]] = quat.mul(_rot(Y, -sgn * swing), _rot(Z, sgn * (elev + sgn * wave)))
        q[:, ix[f"{s}LowerArm"]] = _rot(-sgn * Y, elbow)
    q = quat.normalize(q)
    # The hips' height: KNEES_M below rest, the hop's crouches and flight, and never more than 97 %
    # of a leg's reach above its ankle (a soft minimum, below each).
    hop = _keys(t, [(HOP - 0.2, 0.0), (HOP, -0.07), (HOP + HOP_PUSH_S, 0.0)]) \
        + HOP_M * _bump(t, HOP + HOP_PUSH_S, HOP_FLIGHT_S) \
        + _keys(t, [(HOP + HOP_PUSH_S + HOP_FLIGHT_S, 0.0), (HOP + 0.65, -0.06), (HOP + 0.9, 0.0)])
    side = quat.rotate(_rot(Y, yaw), X)
    hips_pos = np.zeros((n, 3))
    hips_pos[:, [0, 2]] = xz + sway[:, None] * side[:, [0, 2]]
    rot, pos = forward_kinematics(skel, q, hips_pos)
    ankles, walls = {}, []
    for s in ("left", "right"):
        toe, fyaw, fpitch = feet[s]
        ft = ix[f"{s}Foot"]
        toe_lm = getattr(L, f"{s.upper()}_FOOT_INDEX")
        foot_w = quat.mul(_rot(Y, fyaw), _rot(X, fpitch))
        ankle = toe + np.array([0.0, skel.markers[toe_lm, 1], 0.0]) - quat.rotate(foot_w, skel.markers[toe_lm] - skel.rest[ft])
        ul, ll = ix[f"{s}UpperLeg"], ix[f"{s}LowerLeg"]
        reach = 0.97 * (np.linalg.norm(skel.rest[ll] - skel.rest[ul]) + np.linalg.norm(skel.rest[ft] - skel.rest[ll]))
        r2 = np.sum((pos[:, ul] - ankle)[:, [0, 2]] ** 2, -1)
        walls.append(ankle[:, 1] + np.sqrt(reach * reach - r2) - pos[:, ul, 1])
        ankles[s] = (ankle, foot_w, quat.rotate(_rot(Y, fyaw), Z))
    want = skel.rest[ix["hips"], 1] - KNEES_M + hop
    tau = 0.01
    hips_pos[:, 1] = -tau * np.log(np.exp(-want / tau) + sum(np.exp(-w / tau) for w in walls))
    rot, pos = forward_kinematics(skel, q, hips_pos)
    for s, (ankle, foot_w, pole) in ankles.items():
        place_leg(skel, q, rot, pos, s, ankle, foot_w, pole)
    return quat.normalize(q), hips_pos


def dance_points(skel: Skeleton | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(t (N,), points (N, 33, 3), hips (N, 3))``: the dance script's landmarks on ``skel``
    (default: the default skeleton, human proportions) and its mid-hip, VRM1 world."""
    return scripted_points(dance_local, skel or default_skeleton(), SECONDS, FPS)

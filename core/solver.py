"""BlazePose landmarks → local rotations of VRM normalized bones.

Frames: landmarks arrive in MediaPipe world (metres, y down, origin at mid-hip) and are read in VRM1
normalized space (``(x, −y, −z)``, see ``core.frames``; the signs and the mirror's left/right swap
are folded into the landmark weights below). Every bone rotation is in VRM1 normalized space;
outputs are *local* rotations (relative to the parent normalized bone, identity = T-pose).

Method (two vectors, done right): a basis built from two landmark vectors is an absolute frame,
so a bone's world rotation is ``B(now) · B(rest)⁻¹`` with ``B(rest)`` the same construction on the
avatar's rest landmarks (``Skeleton.markers``); ``q_local = q_parent_world⁻¹ · q_world``.

- Hips: hip line + mid-hip→mid-shoulder. The top of the torso: shoulder line + the same up vector;
  the rotation between them is shared equally by spine, chest and upperChest.
- Neck/head: ear line + ears→(nose, eyes), shared between neck and head; where the face is tracked
  (``LandmarkFrame.face``), the face's rotation instead: FaceLandmarker's facial transformation
  matrix (a rigid fit of its canonical face to the landmarks), its axes filtered like landmarks,
  relative to a neutral face looking straight at the camera (eased in and out over FACE_BLEND_S).
- Arms and legs: the upper bone's direction comes from its two joints and its roll from the hinge
  plane (elbow: shoulder-elbow-wrist; knee: hip-knee-ankle). The lower bone is a pure hinge about
  its rest hinge axis, clamped to [0°, max]. Forearm twist comes from the hand basis and goes to the
  lower arm, never into the elbow; the hand keeps the remaining swing. Feet from ankle, heel, toe.
- Roll continuity: as a limb straightens (hinge plane undefined) the roll reference blends smoothly
  to the previous frame's, carried along by the minimal rotation between the bone's directions
  (parallel transport). The first frame starts from the parent's rest hinge axis carried along the
  bone's swing from its rest direction (no twist), which stays defined for an arm hanging straight.
- Low visibility: a bone holds its last good local rotation, then eases to rest.
- Quaternion signs are continuous over time (dot ≥ 0 with the previous frame).
- Smoothing: one filter stage, on the landmarks before the solve (``core.filters``: a
  constant-velocity Kalman filter per coordinate, measurement noise per landmark class and raised
  at low visibility); live it is causal (optionally with a fixed lag of a few frames), offline a
  forward–backward smoother over the whole clip.

One per-frame step, written once: :func:`_step` takes one frame's landmarks and the solver's state
and writes that frame's rotations; it is plain numeric Python compiled by numba (the same numbers
uncompiled, ``NUMBA_DISABLE_JIT=1``). The live path (``Solver.solve``) calls it once per frame;
the batch path (``Solver.solve_rows``) is a compiled loop over the same step. Constants and state
are flat float/int arrays with named offsets (``_Layout``), so one call passes a handful of arrays.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from posebridge.core import camera, filters, jit_cache, tilt
from posebridge.core import hand_landmarks as HL
from posebridge.core import landmarks as L
from posebridge.core.bones import FINGER_NAMES, FINGERS, SOLVED, finger_chain
from posebridge.core.landmarks import MIRROR, LandmarkFrame
from posebridge.core.pose import Pose
from posebridge.core.quat import (conj_mul_parts, from_matrix_parts, mul_parts, power_parts, rotate_parts,
                       twist_parts)
from posebridge.core.skeleton import Skeleton

jit_cache.install()     # before any @njit(cache=True): the cache is keyed on all of core's compiled sources

#: The smoothing modes (``SolverConfig.smoothing``): a causal filter for live use, a forward–backward
#: smoother over a whole clip, or none.
SMOOTHING_MODES = ("live", "offline", "off")
MAX_SMOOTHING_LAG = 3
#: Where the hips' place on the floor starts (``SolverConfig.root``).
ROOT_MODES = ("relative", "absolute")


@dataclass
class SolverConfig:
    """Solver settings. Angles in degrees, times in seconds.

    smoothing: ``"live"`` (causal constant-velocity Kalman filter on the landmarks), ``"offline"``
    (the same model smoothed forward and backward over the whole sequence: batch only, it sees the
    future; a live ``solve`` then runs as ``"live"``), ``"off"``. ``True``/``False`` are read as
    ``"live"``/``"off"``.
    smoothing_lag: live only, 0–3 frames of fixed lag (each frame's pose comes out that many
    frames later, smoothed with what followed it).
    smoothing_strength: scales the filter's process noise: lower = smoother, more lag.
    """

    mirror: bool = False
    smoothing: str = "live"
    smoothing_lag: int = 0
    smoothing_strength: float = 1.0
    grounding: bool = True    # lowest foot on y = 0
    visibility_threshold: float = 0.5
    hold_seconds: float = 0.5     # low visibility: hold the last good rotation this long…
    ease_seconds: float = 1.0     # …then ease to rest over this long
    # Hinge angle ranges over which the hinge plane takes over the roll (arms, legs): below them
    # the roll is carried from the previous frame (and, for legs, pulled toward the foot).
    arm_roll_blend_deg: tuple[float, float] = (2.0, 10.0)
    leg_roll_blend_deg: tuple[float, float] = (3.0, 12.0)
    elbow_max_deg: float = 160.0
    knee_max_deg: float = 160.0
    # A nearly straight arm whose bend points against its last roll is hyperextended up to this
    # (real elbows bend backward by up to about 15°), not turned over.
    elbow_hyperextension_deg: float = 15.0
    # A limb's roll, carried while it was straight, turns at most this fast to meet its hinge
    # plane as it bends (a fast human upper-arm roll; at 30 fps 15° a frame).
    roll_catch_up_deg_per_s: float = 450.0
    roll_lag_error_deg: float = 1.5     # …as long as the lower bone stays this close to its landmarks
    neck_share: float = 0.4
    foot_roll_weight: float = 0.25  # per frame, how fast a straight leg's roll follows its foot
    # The avatar in the world (frames with image landmarks only): the camera's tilt taken out of
    # every bone, the hips moving over the floor. False: today's solve (hips x, z at rest, the
    # landmarks as the camera sees them).
    root_motion: bool = True
    root: str = "relative"      # "relative": the first tracked frame at the avatar's origin; "absolute": camera-relative
    camera_fov_deg: float = camera.DEFAULT_FOV_DEG     # horizontal field of view
    camera_aspect: float = camera.DEFAULT_ASPECT        # image width / height
    camera_pitch_deg: float | None = None   # given (down > 0): no estimate; None: estimated
    foot_lock: bool = True      # with root motion: a planted foot held where it landed (two-bone leg IK)
    # The hands' own landmarks (LandmarkFrame.left_hand / right_hand): the hand bone's rotation and
    # the avatar's finger bones. False: the hand from BlazePose's three hand points, fingers relaxed.
    hands: bool = True

    def __post_init__(self) -> None:
        if self.smoothing is True or self.smoothing is False:
            self.smoothing = "live" if self.smoothing else "off"
        if self.smoothing not in SMOOTHING_MODES:
            raise ValueError(f"smoothing must be one of {', '.join(SMOOTHING_MODES)}, not {self.smoothing!r}")
        lag = self.smoothing_lag
        if isinstance(lag, bool) or not isinstance(lag, (int, np.integer)) or not 0 <= lag <= MAX_SMOOTHING_LAG:
            raise ValueError(f"smoothing lag must be a whole number of frames from 0 to {MAX_SMOOTHING_LAG}, not {lag!r}")
        self.smoothing_lag = int(lag)
        x = self.smoothing_strength
        if isinstance(x, bool) or not isinstance(x, (int, float, np.floating)) or not (math.isfinite(x) and x > 0):
            raise ValueError(f"smoothing strength must be a number above 0, not {x!r}")
        self.smoothing_strength = float(x)
        if self.root not in ROOT_MODES:
            raise ValueError(f"root must be one of {', '.join(ROOT_MODES)}, not {self.root!r}")
        camera.focal(float(self.camera_fov_deg), float(self.camera_aspect))      # (raises if out of range)
        p = self.camera_pitch_deg
        if p is not None and not (isinstance(p, (int, float, np.floating)) and math.isfinite(p) and -90.0 < p < 90.0):
            raise ValueError(f"camera pitch must be between -90 and 90 degrees, not {p!r}")

    @property
    def smoothed(self) -> bool:
        return self.smoothing != "off"


# ---------------------------------------------------------------------------------------------
# Flat layouts: the step's constants and state as a few arrays with named offsets (numba reads
# module-level ints as compile-time constants).

class _Layout:
    """Consecutive named blocks of a flat array: ``add(name, size)`` returns the block's offset."""

    def __init__(self) -> None:
        self.size = 0

    def add(self, size: int) -> int:
        off, self.size = self.size, self.size + size
        return off


B_MAX = len(SOLVED) + len(FINGERS)     # bones a skeleton can have in the solve (22 + 30 fingers)
N_VEC = 26              # landmark vectors (see _vector_terms)
N_TERMS = 6             # most landmarks in one vector
N_GATE = 10             # most landmarks one bone's rotation needs
#: What the filter smooths per frame: the 33 landmarks (levelled MediaPipe axes), then the root
#: (the mid-hip's place relative to the camera, levelled, metres) at ``Z_ROOT``, then the subject's
#: left and right hands' 21 world points each (levelled MediaPipe axes, origin the hand's own) at
#: ``Z_HAND``, then the face's two axes at ``Z_FACE``: the canonical face's +x (the subject's left)
#: and +y (up) from FaceLandmarker's facial transformation matrix, in levelled MediaPipe axes, each
#: ``FACE_LEVER`` long (points a head's radius from its centre: filtered like landmarks).
Z_ROOT = 3 * L.COUNT
Z_HAND = Z_ROOT + 3
Z_FACE = Z_HAND + 2 * 3 * HL.COUNT
N_Z = Z_FACE + 6
#: Which inputs count this frame: the 33 landmarks, then the subject's left and right hands, then
#: the face's rotation.
SEEN_HAND = L.COUNT
SEEN_FACE = L.COUNT + 2
N_SEEN = L.COUNT + 3
#: Finger slots: 15 per avatar side (5 fingers × 3 bones, base first), left side first.
N_FING = 30
N_FIT = len(camera.FIT_POINTS)

#: Landmark vectors: rows 0–6 the primary vectors of the hips, torso top, head, hands, feet bases,
#: 7–13 their secondary vectors, 14–17 upper limb bones (joint a→b), 18–21 lower limb bones (b→c),
#: 22–25 the heels and toes relative to the mid-hip (grounding).
V_PRIM, V_SEC, V_UPPER, V_LOWER, V_FEET = 0, 7, 14, 18, 22
#: Bases (world rotations) in the order of their primary vectors.
Q_HIPS, Q_TOP, Q_HEAD, Q_HAND, Q_FOOT = 0, 1, 2, 3, 5     # hands 3, 4 (left, right); feet 5, 6

_f = _Layout()      # rig constants, float64
F_VEC_W = _f.add(N_VEC * N_TERMS)       # weight of each term of each vector
F_SIGN = _f.add(3)                      # MediaPipe → VRM1 sign per axis (x flips too when mirrored)
F_BASIS_R = _f.add(7 * 9)               # rest frames of the 7 bases, nine entries column by column
F_LIMB_R = _f.add(4 * 9)                # upper bone's rest frame (u0, hinge, u0 × hinge)
F_LIMB_G = _f.add(4 * 3)                # Rᵀ (hinge × f0): hinge angle = atan2(G·d, F·d)
F_LIMB_F = _f.add(4 * 3)                # Rᵀ f0
F_LIMB_HINGE = _f.add(4 * 3)            # the lower bone's hinge axis
F_LIMB_REF = _f.add(4 * 3)              # rest hinge axis (first-frame roll, knee flips, foot's pull)
F_LIMB_ALT = _f.add(4 * 3)              # u0 × ref (roll for a bone turned back against its rest)
F_LIMB_U0 = _f.add(4 * 3)               # rest direction of the upper bone
F_LIMB_F0 = _f.add(4 * 3)               # rest direction of the lower bone
F_LIMB_LO = _f.add(4)                   # roll blend start, as the sine of the flexion
F_LIMB_INV_SPAN = _f.add(4)             # 1 / the blend's width (sines)
F_LIMB_MAX = _f.add(4)                  # hinge maximum (radians)
F_LIMB_KNEE = _f.add(4)                 # 1.0 for knees (no 180° thigh roll), else 0.0
F_REST_X = _f.add(L.COUNT * 3)          # the input the rest pose gives (MediaPipe axes)
F_SIGMA = _f.add(L.COUNT)               # measurement noise per landmark (metres, per axis)
F_Q = _f.add(N_Z)                       # process noise per coordinate (m²/s³), the root's last
F_FOCAL = _f.add(2)                     # fx, fy (image width and height units)
F_LEG_REST = _f.add(2 * 3 * 3)          # per leg: upper leg from the hips, lower leg from it, foot from that (rest)
F_SOLE_REST = _f.add(4 * 3)             # the avatar's heel and toe markers from their foot bone (rest)
F_ROOT_SD = _f.add(3)                   # the root's measurement noise per camera axis, per metre of depth
F_LEG_CHAIN = _f.add(1)                 # the avatar's hip→knee→ankle length
F_GROUND_OFFSET = _f.add(1)             # rest height of the foot landmarks
F_REST_HIPS = _f.add(3)                 # rest hips position
F_ABOVE = _f.add(3)                     # hips bone above the hip joints' midpoint
F_EXP = _f.add(3)                       # shares: each spine bone, neck, head
F_FOOT_ROLL_W = _f.add(1)
F_HYPER = _f.add(1)                     # sine of the most an elbow bends backward
F_ROLL_RATE = _f.add(1)                 # how fast a roll catches up with its hinge plane (rad/s)
F_LAG_ERR = _f.add(1)                   # sin(½ · the most a lagging roll may swing the lower bone)
F_VIS_THR = _f.add(1)
F_HOLD = _f.add(1)
F_EASE = _f.add(1)                      # hold + ease: the end of the ease
F_MAX_COORD = _f.add(1)                 # coordinates beyond this (metres from mid-hip): no person
F_HAND_R = _f.add(2 * 9)                # rest palm frame of each side (wrist, index and little knuckles)
F_THUMB_R = _f.add(2 * 9)               # rest frame of each thumb's base (its direction, its hinge axis)
F_FING_R = _f.add(N_FING * 3)           # rest direction of each finger bone (hand axes at rest)
F_FING_A = _f.add(N_FING * 3)           # its curl (hinge) axis
F_FING_N = _f.add(N_FING * 3)           # its spread axis (the palm normal ⊥ the bone)
F_FING_LIM = _f.add(N_FING * 3)         # curl minimum, maximum, spread maximum (radians)
F_FING_CS = _f.add(N_FING * 6)          # cos, sin of the curl minimum, maximum, spread maximum
F_RELAX = _f.add(B_MAX * 4)             # the pose a bone eases to when lost (fingers relaxed, else rest)
F_FACE_SIGN = _f.add(3)                 # MediaPipe → VRM1 sign per axis of the face's +x (the mirror: its −x)
F_SIZE = _f.size

_i = _Layout()      # rig constants, int64
I_VEC_LM = _i.add(N_VEC * N_TERMS)      # landmark of each term (raw MediaPipe index; −1 none)
I_B = _i.add(1)                         # bones in the skeleton
I_GROUNDING = _i.add(1)
I_FILTER = _i.add(1)                    # 1: the step runs the live filter
I_LAG = _i.add(1)                       # fixed lag (frames)
I_TORSO = _i.add(3)                     # spine, chest, upperChest (−1: absent)
I_NECK = _i.add(1)                      # −1: absent
I_HEAD = _i.add(1)
I_LIMB_BONES = _i.add(4 * 3)            # upper, lower, end bone of each limb
I_LIMB_VIS = _i.add(4 * 3)              # its joints' landmarks a, b, c (raw)
I_FOOT_VIS = _i.add(4)                  # heels and toes (raw), left heel, left toe, right…
I_GATE = _i.add(B_MAX * N_GATE)         # landmarks each bone's rotation needs (−1 pad)
I_WORLD = _i.add(1)                     # 1: tilt and root motion (SolverConfig.root_motion)
I_ABSOLUTE = _i.add(1)                  # 1: the root camera-relative, not from the first frame
I_TILT_HELD = _i.add(1)                 # 1: the tilt estimate is not updated (offline's second pass)
I_FOOT_LOCK = _i.add(1)
I_FIT = _i.add(N_FIT)                   # the landmarks the root is fitted to (raw)
I_HANDS = _i.add(1)                     # 1: the hands' own landmarks are used (SolverConfig.hands)
I_HAND_SRC = _i.add(2)                  # the subject's hand (0 left, 1 right) driving each avatar side
I_FING_BONE = _i.add(N_FING)            # bone of each finger slot (−1: the avatar lacks that finger)
I_TRUNK = _i.add(4)                     # the hips and shoulders (raw): the neck's and head's gate with a face
I_SIZE = _i.size

_s = _Layout()      # state, float64
S_HAVE_PREV = _s.add(1)                 # 1.0 once a frame set the limbs' directions and rolls
S_HAVE_OUT = _s.add(1)                  # 1.0 once a frame was output (sign continuity)
S_HAVE_X = _s.add(1)                    # 1.0 once a tracked input was seen
S_HIPS_Y = _s.add(1)                    # last grounded hips height…
S_T_HIPS = _s.add(1)                    # …and its time
S_PREV_U = _s.add(4 * 3)                # last upper-bone directions
S_ROLL = _s.add(4 * 3)                  # roll references (world, ⊥ the bone)
S_LIMB_W = _s.add(4)                    # the hinge plane's weight in each limb's roll, last frame
S_CATCHING = _s.add(4)                  # 1.0 while a limb's roll catches up with its hinge plane
S_LIMB_S = _s.add(4)                    # sine of each limb's flexion, last frame
S_T_PREV = _s.add(1)                    # the time of the last frame solved
S_LAST_GOOD = _s.add(B_MAX * 4)         # last well-seen local rotations…
S_T_GOOD = _s.add(B_MAX)                # …and their times
S_PREV_OUT = _s.add(B_MAX * 4)          # last output
S_LAST_X = _s.add(L.COUNT * 3)          # last tracked (filtered) input, MediaPipe axes
S_LAST_T = _s.add(1)                    # the last pushed frame's time (the filter's dt)
S_AGE = _s.add(N_Z)                     # the filter's measurements per coordinate since its start
S_TILT = _s.add(tilt.T_SIZE)            # the tilt estimate (core.tilt's block)
S_ROOT0 = _s.add(3)                     # the first tracked frame's root (relative mode)…
S_HAVE_ROOT0 = _s.add(1)                # …once there is one
S_ORIGIN_FIT = _s.add(3 + 2 * 3)        # …as a line fit over ORIGIN_S: Σ1, Σt, Σt², per axis Σx, Σt·x
S_T_ROOT0 = _s.add(1)                   # its time
S_LEG_SUM = _s.add(1)                   # the person's leg length (hip→knee→ankle, m): sum…
S_LEG_N = _s.add(1)                     # …over this many frames
S_HIPS_XZ = _s.add(2)                   # the hips' place on the floor, last frame out (VRM1, m)
#: Per foot: planted (1.0), the lock's blend weight, where it was planted (3: the sole point that
#: touched, FOOT_J: 0 heel, 1 toe), how many frames were pushed to its past, where the person's own
#: foot was planted (FOOT_PERSON: its heel and toe, camera frame, metres), when its run of frames
#: began (FOOT_T0: after a gap there is no past), and its past over the last FOOT_RING frames
#: (FOOT_ROW each, oldest overwritten: time, the person's heel–toe midpoint in the camera frame,
#: the avatar's unlocked heel and toe); then the time of the last frame the feet saw. (FOOT_RING
#: covers FOOT_SPAN_MAX_S at up to 75 fps.)
FOOT_RING, FOOT_ROW = 32, 10
FOOT_LOCKED, FOOT_W, FOOT_ANCHOR, FOOT_K, FOOT_J, FOOT_PERSON, FOOT_T0, FOOT_PAST = 0, 1, 2, 5, 6, 7, 13, 14
FOOT_LEN = FOOT_PAST + FOOT_ROW * FOOT_RING
S_FOOT = _s.add(2 * FOOT_LEN)
S_T_FOOT = _s.add(1)
#: Per avatar side: the thumb's hinge axis last frame (hand axes) and that frame's time.
S_THUMB = _s.add(2 * 4)
#: The face: how far the head has turned from the ears/nose estimate to the face's (0–1), the
#: face-derived head's rotation relative to the torso's top when last seen (what it eases back from)
#: and that frame's time.
S_FACE_W = _s.add(1)
S_FACE_HEAD = _s.add(4)
S_T_FACE = _s.add(1)
#: The frames a fixed lag holds: time, tracked, and which landmarks were seen, per slot.
RING_T, RING_TRACKED, RING_SEEN = 0, 1, 2
RING_LEN = 2 + N_SEEN
S_RING = _s.add((MAX_SMOOTHING_LAG + 1) * RING_LEN)
S_SIZE = _s.size

#: Cosine below which a bone counts as reversed between two frames (over ~179.2°): the minimal
#: rotation that carries the roll is then ill-defined.
_REVERSED = -0.9999
#: Cosine of the most a bone turns between two frames of smooth motion (20°: 600°/s at 30 fps).
_SMOOTH = 0.9396926207859084
#: The most the sine of a limb's flexion changes between two frames of smooth motion (20° from straight).
_SMOOTH_BEND = 0.3420201433256687


# ---------------------------------------------------------------------------------------------
# Landmark vectors. Every vector a basis or a limb needs is a fixed combination of a few points.

#: Limbs: (side, upper, lower, end bone, joints a→b→c, hinge axis at rest).
_LIMBS = (
    ("left", "UpperArm", "LowerArm", "Hand", (L.LEFT_SHOULDER, L.LEFT_ELBOW, L.LEFT_WRIST), (0.0, -1.0, 0.0)),
    ("right", "UpperArm", "LowerArm", "Hand", (L.RIGHT_SHOULDER, L.RIGHT_ELBOW, L.RIGHT_WRIST), (0.0, 1.0, 0.0)),
    ("left", "UpperLeg", "LowerLeg", "Foot", (L.LEFT_HIP, L.LEFT_KNEE, L.LEFT_ANKLE), (1.0, 0.0, 0.0)),
    ("right", "UpperLeg", "LowerLeg", "Foot", (L.RIGHT_HIP, L.RIGHT_KNEE, L.RIGHT_ANKLE), (1.0, 0.0, 0.0)),
)
_FEET = (L.LEFT_HEEL, L.LEFT_FOOT_INDEX, L.RIGHT_HEEL, L.RIGHT_FOOT_INDEX)


def _vector_terms() -> list[list[tuple[float, int]]]:
    """The 26 landmark vectors (rows as listed at ``V_PRIM``…), each as ``(weight, landmark)``
    terms: ``v = Σ w · p[i]``."""
    h, s_ = 0.5, 1.0 / 3.0
    up = [(h, L.LEFT_SHOULDER), (h, L.RIGHT_SHOULDER), (-h, L.LEFT_HIP), (-h, L.RIGHT_HIP)]
    prim = [[(1, L.LEFT_HIP), (-1, L.RIGHT_HIP)], [(1, L.LEFT_SHOULDER), (-1, L.RIGHT_SHOULDER)],
            [(1, L.LEFT_EAR), (-1, L.RIGHT_EAR)]]
    sec = [up, up, [(s_, L.NOSE), (s_, L.LEFT_EYE), (s_, L.RIGHT_EYE), (-h, L.LEFT_EAR), (-h, L.RIGHT_EAR)]]
    for w, i, k in ((L.LEFT_WRIST, L.LEFT_INDEX, L.LEFT_PINKY), (L.RIGHT_WRIST, L.RIGHT_INDEX, L.RIGHT_PINKY)):
        prim.append([(h, i), (h, k), (-1, w)])
        sec.append([(1, i), (-1, k)])
    for a, hl, t in ((L.LEFT_ANKLE, L.LEFT_HEEL, L.LEFT_FOOT_INDEX), (L.RIGHT_ANKLE, L.RIGHT_HEEL, L.RIGHT_FOOT_INDEX)):
        prim.append([(1, t), (-1, hl)])
        sec.append([(1, a), (-1, hl)])
    upper = [[(1, b), (-1, a)] for _, _, _, _, (a, b, _), _ in _LIMBS]
    lower = [[(1, c), (-1, b)] for _, _, _, _, (_, b, c), _ in _LIMBS]
    feet = [[(1, f), (-h, L.LEFT_HIP), (-h, L.RIGHT_HIP)] for f in _FEET]
    return prim + sec + upper + lower + feet


_TERMS = _vector_terms()

#: Measurement noise of MediaPipe's world landmarks, per axis (metres): the robust second-difference
#: noise of its IMAGE-mode output on real footage (issue 11): face, body joints, hand points, feet.
NOISE_FACE, NOISE_BODY, NOISE_HAND, NOISE_FOOT = 0.006, 0.008, 0.015, 0.010
#: Process noise (white acceleration, m²/s³) at strength 1, per landmark class: what fast dance
#: needs (tuned on mocap, see README); hands and feet move fastest.
MOTION_BODY, MOTION_HAND, MOTION_FOOT = 6.0, 12.0, 8.0
#: The root's measurement noise per camera axis (x, y, z), per metre of depth: the fit's depth comes
#: from the body's size in the image, several times less sure than its place across the image
#: (measured on mocap with MediaPipe-level noise: 0.4 % of the depth, 0.06 % across); and its
#: process noise (m²/s³): the hips move more smoothly than any landmark.
NOISE_ROOT = (0.0008, 0.0008, 0.004)
MOTION_ROOT = 1.0
#: Foot contact (issue 17): planted when a heel or toe is within CONTACT_IN_M of the floor and the
#: foot slower than CONTACT_IN_SPEED; released above CONTACT_OUT_SPEED, the person's foot
#: CONTACT_DRIFT_M from where it was planted, or CONTACT_OUT_M above the floor; the lock blends in
#: and out over FOOT_BLEND_S.
CONTACT_IN_M, CONTACT_IN_SPEED = 0.03, 0.3
CONTACT_OUT_M, CONTACT_OUT_SPEED, CONTACT_DRIFT_M = 0.06, 1.0, 0.2
#: …and where the avatar's own foot, unlocked, strays this far from the anchor (metres: its legs
#: cannot hold it there without twisting). An avatar whose pelvis is wider than the person's swings
#: its unlocked foot about the planted one as the person turns on it: a hip 0.25 m out, a quarter
#: turn, 0.4 m (at 0.4 the robot VRM's planted foot was let go mid-turn and planted 23 cm away).
CONTACT_REACH_M = 0.6
FOOT_BLEND_S = 0.075
#: A live foot jitters by a centimetre or two a frame (0.3–0.6 m/s at 30 fps): its speed is judged
#: over at least this long (and at most FOOT_SPAN_MAX_S), from where it was then to where it is now.
FOOT_SPAN_S, FOOT_SPAN_MAX_S = 0.25, 0.4
#: A lock taking hold holds the foot where it landed (:func:`_landed`): as far back as the person's
#: foot stood within LAND_NEAR_M across the floor and LAND_RISE_M up of where it stands now, at
#: most LAND_BACK_S.
LAND_NEAR_M, LAND_RISE_M, LAND_BACK_S = 0.04, 0.02, 0.4
#: Seconds of roots whose line gives the first frame's place (the relative origin): the avatar's
#: place may shift by the first frame's noise (centimetres) over this long, then stays.
ORIGIN_S = 1.0


#: The hands' own world points (MediaPipe's hand landmark model): measurement noise per axis
#: (metres) and process noise (m²/s³; the points move with the hand's turn about its centre and
#: the fingers, fast). The noise is the robust second-difference noise of Tasks HandLandmarker's
#: IMAGE-mode world points on the shared asl_hand clip (0.57, 0.64, 0.79 mm in x, y, z, median over
#: the 21 points; motion included, so an upper bound), far finer than BlazePose's hand points.
NOISE_FINGER = 0.0008
#: Swept on synthetic motion (random finger keys 0.2–1 s apart, the body moving, 0.8 mm noise;
#: finger direction error median/p95, live, no lag): raw 2.3/5.8°; 0.1: 2.1/5.3° but 7.9° p95 at
#: 0.2 s keys; 0.5: 2.2/5.6°, never worse than raw; 20: no smoothing at all.
MOTION_FINGER = 0.5
#: The face's rotation (FaceLandmarker's facial transformation matrix) is filtered as its two axes,
#: points FACE_LEVER (metres) from the head's centre, like landmarks. Measurement noise: the robust
#: second-difference noise of the matrix's unit axes on the shared face_pan clip (Tasks
#: FaceLandmarker, VIDEO and IMAGE mode alike: 0.0030 per component, the pan's motion included, so
#: an upper bound) at that lever: 20 times finer than BlazePose's face points. Process noise: the
#: body's face points' ratio q/σ² (MOTION_BODY / NOISE_FACE²), so the face-derived head follows
#: with the same lag as the ears/nose estimate did, its noise 20 times lower.
FACE_LEVER = 0.1
NOISE_FACE_AXIS = 0.0030 * FACE_LEVER
MOTION_FACE_AXIS = MOTION_BODY * (NOISE_FACE_AXIS / NOISE_FACE) ** 2
#: Seconds over which the head turns from the ears/nose estimate to the face's as the face is found,
#: and back as it is lost (the two differ by the person's face against the avatar's markers: no pop).
FACE_BLEND_S = 0.2
#: Finger limits (degrees): curl (flexion, + toward the palm) minimum and maximum at the knuckle,
#: the middle and the end joint, the spread (abduction) either way at the knuckle; the thumb's two
#: hinges after its base. The thumb's base turns freely (its three degrees of freedom are fitted).
FINGER_CURL_DEG = ((-20.0, 95.0), (-5.0, 115.0), (-15.0, 90.0))
FINGER_SPREAD_DEG = 30.0
THUMB_CURL_DEG = ((-15.0, 80.0), (-25.0, 95.0))
#: The relaxed hand a lost hand eases to: curls (degrees) at the knuckle, middle and end joints;
#: the thumb's two hinges.
RELAXED_CURL_DEG = (10.0, 15.0, 10.0)
RELAXED_THUMB_DEG = (5.0, 10.0)
#: The thumb's bend (the sum of the sines of its two hinges' angles) over which its bending plane
#: takes over its base's twist from the no-twist reference (a straight thumb shows no twist).
THUMB_PLANE_LO, THUMB_PLANE_HI = 0.05, 0.2


def landmark_noise() -> tuple[np.ndarray, np.ndarray]:
    """Per landmark: measurement noise σ (metres, per axis) and process noise q (m²/s³)."""
    sigma = np.full(L.COUNT, NOISE_BODY)
    q = np.full(L.COUNT, MOTION_BODY)
    sigma[:L.MOUTH_RIGHT + 1] = NOISE_FACE
    sigma[L.LEFT_PINKY:L.RIGHT_THUMB + 1] = NOISE_HAND
    q[L.LEFT_WRIST:L.RIGHT_THUMB + 1] = MOTION_HAND
    sigma[L.LEFT_HEEL:] = NOISE_FOOT
    q[L.LEFT_ANKLE:] = MOTION_FOOT
    return sigma, q


# ---------------------------------------------------------------------------------------------
# Per-frame geometry on tuples of floats (compiled).

@njit(cache=True)
def _v3(a, o):
    return (a[o], a[o + 1], a[o + 2])


@njit(cache=True)
def _put3(a, o, v):
    a[o], a[o + 1], a[o + 2] = v[0], v[1], v[2]


@njit(cache=True)
def _q4(a, o):
    return (a[o], a[o + 1], a[o + 2], a[o + 3])


@njit(cache=True)
def _put4(a, o, q):
    a[o], a[o + 1], a[o + 2], a[o + 3] = q[0], q[1], q[2], q[3]


@njit(cache=True)
def _dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


@njit(cache=True)
def _cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


@njit(cache=True)
def _axpy(k, a, b):
    """``k·a + b``."""
    return (k * a[0] + b[0], k * a[1] + b[1], k * a[2] + b[2])


@njit(cache=True)
def _ease(x, lo, hi):
    """Smoothstep: 0 below ``lo``, 1 above ``hi``."""
    v = min(max((x - lo) / (hi - lo), 0.0), 1.0)
    return v * v * (3.0 - 2.0 * v)


@njit(cache=True)
def _unit_len(v):
    n = math.sqrt(_dot(v, v))
    k = 1.0 / (n + 1e-30)      # a zero vector stays zero
    return (v[0] * k, v[1] * k, v[2] * k), n


@njit(cache=True)
def _perp(v, u):
    """``v`` without its component along unit ``u``."""
    return _axpy(-_dot(v, u), u, v)


@njit(cache=True)
def _rotation(a, b, c, R, o):
    """The quaternion of ``B · Rᵀ``: B the frame with columns a, b, c; R a rest frame stored at
    ``R[o:o+9]`` column by column."""
    r1, r2, r3 = _v3(R, o), _v3(R, o + 3), _v3(R, o + 6)
    return from_matrix_parts(
        a[0] * r1[0] + b[0] * r2[0] + c[0] * r3[0], a[0] * r1[1] + b[0] * r2[1] + c[0] * r3[1],
        a[0] * r1[2] + b[0] * r2[2] + c[0] * r3[2],
        a[1] * r1[0] + b[1] * r2[0] + c[1] * r3[0], a[1] * r1[1] + b[1] * r2[1] + c[1] * r3[1],
        a[1] * r1[2] + b[1] * r2[2] + c[1] * r3[2],
        a[2] * r1[0] + b[2] * r2[0] + c[2] * r3[0], a[2] * r1[1] + b[2] * r2[1] + c[2] * r3[1],
        a[2] * r1[2] + b[2] * r2[2] + c[2] * r3[2])


@njit(cache=True)
def _frame(a, b):
    """The orthonormal frame of two vectors: e1 ∥ a, e2 ⊥ e1 toward b, e3 = e1 × e2."""
    k = 1.0 / math.sqrt(_dot(a, a) + 1e-60)
    e1 = (a[0] * k, a[1] * k, a[2] * k)
    b = _perp(b, e1)
    k = 1.0 / math.sqrt(_dot(b, b) + 1e-60)
    e2 = (b[0] * k, b[1] * k, b[2] * k)
    return e1, e2, _cross(e1, e2)


@njit(cache=True)
def _transport(a, b, v):
    """``v`` carried by the minimal rotation taking unit ``a`` to unit ``b``:
    ``c·v + k × v + k (k·v) / (1 + c)`` with ``k = a × b``, ``c = a · b``."""
    k = _cross(a, b)
    c = _dot(a, b)
    s = _dot(k, v) / max(1.0 + c, 1e-6)
    kv = _cross(k, v)
    return (c * v[0] + kv[0] + k[0] * s, c * v[1] + kv[1] + k[1] * s, c * v[2] + kv[2] + k[2] * s)


@njit(cache=True)
def _basis(rf, V, j):
    """World rotation of basis ``j``: the frame of its two landmark vectors times the inverse of
    the same frame at rest."""
    e1, e2, e3 = _frame(_v3(V[V_PRIM + j], 0), _v3(V[V_SEC + j], 0))
    return _rotation(e1, e2, e3, rf, F_BASIS_R + 9 * j)


@njit(cache=True)
def _rest_roll(rf, k, parent, u):
    """A roll reference for limb ``k``'s upper bone along unit ``u`` with no twist of its own: the
    parent's rest hinge axis carried by the minimal rotation from the bone's rest direction to
    ``u``. Where ``u`` points back against its rest direction (no such rotation), the rest axis ⊥
    both instead."""
    a = rotate_parts(parent, _v3(rf, F_LIMB_U0 + 3 * k))
    if _dot(a, u) > -0.9:
        return _perp(_transport(a, u, rotate_parts(parent, _v3(rf, F_LIMB_REF + 3 * k))), u)
    return _perp(rotate_parts(parent, _v3(rf, F_LIMB_ALT + 3 * k)), u)


@njit(cache=True)
def _vectors(rf, ri, X, V):
    """The 26 landmark vectors (VRM1 axes) into ``V (26, 3)`` from ``X (33, 3)`` (MediaPipe)."""
    for j in range(N_VEC):
        x = y = z = 0.0
        for n in range(N_TERMS):
            i = ri[I_VEC_LM + j * N_TERMS + n]
            if i < 0:
                break
            w = rf[F_VEC_W + j * N_TERMS + n]
            x += w * X[i, 0]
            y += w * X[i, 1]
            z += w * X[i, 2]
        V[j, 0] = x * rf[F_SIGN]
        V[j, 1] = y * rf[F_SIGN + 1]
        V[j, 2] = z * rf[F_SIGN + 2]


@njit(cache=True)
def _catch_up(rf, st, k, r_prev, r, u, s, dt):
    """The roll ``r`` (⊥ unit ``u``), turned from the last frame's ``r_prev`` by at most the catch-up
    rate. While a limb is straight its roll is carried, not seen; as it bends, the hinge plane
    shows the roll, which may have moved meanwhile: the roll then catches up at a human rate
    (``F_ROLL_RATE``) instead of snapping in a frame — but never lags so far that the lower bone
    (bent by ``asin s``) points more than ``F_LAG_ERR`` away from where it is seen. A bent limb's
    roll follows its plane at once."""
    st[S_CATCHING + k] = 0.0
    if _dot(r, r) < 1e-12 or _dot(r_prev, r_prev) < 1e-12:
        return r
    a, _ = _unit_len(r_prev)
    b, nb = _unit_len(r)
    ang = math.atan2(_dot(_cross(a, b), u), _dot(a, b))
    # A roll off by α swings a lower bone bent by φ off by 2·asin(sin φ · sin(α/2)).
    most = 2.0 * math.asin(min(1.0, rf[F_LAG_ERR] / max(s, 1e-12)))
    lag = min(abs(ang) - rf[F_ROLL_RATE] * max(dt, 0.0), most)
    if lag <= 0.0:
        return r
    st[S_CATCHING + k] = 1.0
    turn = math.copysign(abs(ang) - lag, ang)
    c, s_ = math.cos(turn) * nb, math.sin(turn) * nb
    au = _cross(u, a)
    return (c * a[0] + s_ * au[0], c * a[1] + s_ * au[1], c * a[2] + s_ * au[2])


@njit(cache=True)
def _limb(rf, ri, st, k, V, seen, qw, local, legs, dt):
    """Limb ``k``: its three local rotations into ``local``, its roll state carried in ``st``;
    for a leg seen whole, its hip→ankle length into ``legs[k − 2]``. ``dt``: seconds since the
    last frame solved."""
    have_prev = st[S_HAVE_PREV] > 0.0
    parent = qw[Q_TOP] if k < 2 else qw[Q_HIPS]
    ia, ib, ic = ri[I_LIMB_VIS + 3 * k], ri[I_LIMB_VIS + 3 * k + 1], ri[I_LIMB_VIS + 3 * k + 2]
    plane_ok = seen[ia] and seen[ib] and seen[ic]
    pu = _v3(st, S_PREV_U + 3 * k)
    U = _v3(V[V_UPPER + k], 0)
    if not (seen[ia] and seen[ib]):   # hold the last seen direction (the transport is then identity)
        U = pu if have_prev else rotate_parts(parent, _v3(rf, F_LIMB_U0 + 3 * k))
    u, nu = _unit_len(U)
    f, nf = _unit_len(_v3(V[V_LOWER + k], 0))
    c = _cross(u, f)
    s = math.sqrt(_dot(c, c))
    if not have_prev:
        pu = u
    kn = 1.0
    if k >= 2:
        # Knees cannot roll the thigh by 180°: a plane normal against the hips' lateral axis is a
        # hyperextended knee, not a flipped leg.
        if _dot(c, rotate_parts(parent, _v3(rf, F_LIMB_REF + 3 * k))) < 0.0:
            kn = -1.0
    elif s < rf[F_HYPER]:
        # Nor can a nearly straight arm roll by 180° from one frame to the next: a plane normal
        # against the roll carried from the last frame is an elbow bent a little backward
        # (hyperextended, its hinge angle then clamps to 0), not an arm turned over.
        ref = _transport(pu, u, _v3(st, S_ROLL + 3 * k)) if have_prev else _rest_roll(rf, k, parent, u)
        if _dot(c, ref) < 0.0:
            kn = -1.0
    kn /= s + 1e-30
    n = (c[0] * kn, c[1] * kn, c[2] * kn)
    v = min(max((s - rf[F_LIMB_LO + k]) * rf[F_LIMB_INV_SPAN + k], 0.0), 1.0)
    w = v * v * (3.0 - 2.0 * v) if plane_ok else 0.0
    carry = 1.0 - w
    b = (w * n[0], w * n[1], w * n[2])
    if k >= 2:
        # A straight leg also has the foot: the ankle barely twists, so the knee's hinge axis
        # follows the foot's lateral axis. Pull the carried roll toward it.
        fv = I_FOOT_VIS + 2 * (k - 2)
        if plane_ok and seen[ri[fv]] and seen[ri[fv + 1]]:
            wf = rf[F_FOOT_ROLL_W] * (1.0 - w)
            carry *= 1.0 - wf
            b = _axpy(wf, rotate_parts(qw[Q_FOOT + k - 2], _v3(rf, F_LIMB_REF + 3 * k)), b)
        if plane_ok:
            legs[k - 2] = nu + nf
    if carry == 0.0:      # a bent limb: the hinge plane alone sets the roll
        r = _perp(b, u)
    elif _dot(pu, u) < _REVERSED:     # no rotation carries a reversed bone's roll: restart
        r = _perp(_axpy(carry, _rest_roll(rf, k, parent, u), b), u)
    else:
        r0 = _v3(st, S_ROLL + 3 * k) if have_prev else _rest_roll(rf, k, parent, u)
        r = _perp(_axpy(carry, _transport(pu, u, r0), b), u)
    # (Only for a limb moving smoothly: one whose upper bone turned or whose elbow bent a long way
    # since the last frame has no roll to keep, as in a cut or a sequence of unrelated poses.)
    # (Arms only: a knee's roll is held by the hips and the foot.)
    if k < 2 and have_prev and (w < 1.0 or st[S_LIMB_W + k] < 1.0 or st[S_CATCHING + k] > 0.0) \
            and _dot(pu, u) > _SMOOTH and abs(s - st[S_LIMB_S + k]) < _SMOOTH_BEND:
        r = _catch_up(rf, st, k, _perp(_transport(pu, u, _v3(st, S_ROLL + 3 * k)), u), r, u, s, dt)
    st[S_LIMB_W + k] = w
    st[S_LIMB_S + k] = s
    _put3(st, S_PREV_U + 3 * k, u)
    _put3(st, S_ROLL + 3 * k, r)
    if _dot(r, r) < 1e-12:
        r = _rest_roll(rf, k, parent, u)
    # The upper bone from its direction and roll, the lower one a hinge about its rest axis.
    r, _ = _unit_len(r)
    t = _cross(u, r)
    q_up = _rotation(u, r, t, rf, F_LIMB_R + 9 * k)
    d = (_dot(u, f), _dot(r, f), _dot(t, f))
    ang = math.atan2(_dot(_v3(rf, F_LIMB_G + 3 * k), d), _dot(_v3(rf, F_LIMB_F + 3 * k), d))
    half = 0.5 * min(max(ang, 0.0), rf[F_LIMB_MAX + k])
    sh = math.sin(half)
    h = _v3(rf, F_LIMB_HINGE + 3 * k)
    q_h = (h[0] * sh, h[1] * sh, h[2] * sh, math.cos(half))
    low = q_h
    end = conj_mul_parts(mul_parts(q_up, q_h), qw[Q_HAND + k])
    if k < 2:     # forearm twist: out of the hand, into the lower arm
        tw, end = twist_parts(end, _v3(rf, F_LIMB_F0 + 3 * k))
        low = mul_parts(low, tw)
    bones = I_LIMB_BONES + 3 * k
    _put4(local, 4 * ri[bones], conj_mul_parts(parent, q_up))
    _put4(local, 4 * ri[bones + 1], low)
    _put4(local, 4 * ri[bones + 2], end)


@njit(cache=True)
def _hand_vec(rf, H, o, a, b):
    """Hand point ``b`` minus point ``a`` of the hand block at row ``o`` of ``H``, VRM1 axes."""
    return ((H[o + b, 0] - H[o + a, 0]) * rf[F_SIGN], (H[o + b, 1] - H[o + a, 1]) * rf[F_SIGN + 1],
            (H[o + b, 2] - H[o + a, 2]) * rf[F_SIGN + 2])


@njit(cache=True)
def _hand_basis(rf, ri, H, seen, k):
    """Avatar side ``k``'s hand from its own landmarks: ``(ok, world rotation)``, the palm frame
    (wrist → between the index and little knuckles, index → little knuckle) of the subject's hand
    that drives it times the same frame of the avatar's rest hand. ``ok`` False (and identity)
    when that hand is not seen this frame."""
    src = ri[I_HAND_SRC + k]
    if ri[I_HANDS] == 0 or not seen[SEEN_HAND + src]:
        return False, (0.0, 0.0, 0.0, 1.0)
    o = HL.COUNT * src
    i, m = _hand_vec(rf, H, o, 0, HL.INDEX_FINGER[0]), _hand_vec(rf, H, o, 0, HL.PINKY[0])
    e1, e2, e3 = _frame((0.5 * (i[0] + m[0]), 0.5 * (i[1] + m[1]), 0.5 * (i[2] + m[2])),
                        (i[0] - m[0], i[1] - m[1], i[2] - m[2]))
    return True, _rotation(e1, e2, e3, rf, F_HAND_R + 9 * k)


@njit(cache=True)
def _axis_angle(a, ang):
    sh = math.sin(0.5 * ang)
    return (a[0] * sh, a[1] * sh, a[2] * sh, math.cos(0.5 * ang))


@njit(cache=True)
def _turn(a, s, c, rf, o, lo, hi):
    """The rotation about unit ``a`` by the angle whose sine and cosine are proportional to ``s``
    and ``c``, clamped to ``[lo, hi]`` (radians, at most 180° apart; their cosines and sines at
    ``rf[o:o+4]``): within them from half-angle formulas (no trigonometry: the live step's budget),
    beyond them the limit's."""
    n = math.sqrt(s * s + c * c)
    if n < 1e-30:
        return (0.0, 0.0, 0.0, 1.0)
    # Within [lo, hi] ⇔ both turns, from lo to the angle and from it to hi, are under 180°.
    if s * rf[o] - c * rf[o + 1] < 0.0 or c * rf[o + 3] - s * rf[o + 2] < 0.0:
        ang = math.atan2(s, c)
        return _axis_angle(a, min(max(ang, lo), hi))
    return _half_turn(a, s, c / n)


@njit(cache=True)
def _half_turn(a, s, c):
    """The rotation about unit ``a`` by the angle of cosine ``c`` whose sine has the sign of ``s``."""
    sh = math.copysign(math.sqrt(max(0.5 * (1.0 - c), 0.0)), s)
    return (a[0] * sh, a[1] * sh, a[2] * sh, math.sqrt(max(0.5 * (1.0 + c), 0.0)))


@njit(cache=True)
def _hinge(rf, g, d):
    """Finger slot ``g``'s rotation about its rest hinge axis that best turns its rest direction to
    unit ``d`` (its parent's axes): the angle of ``d`` projected on the hinge's plane, clamped."""
    a, r = _v3(rf, F_FING_A + 3 * g), _v3(rf, F_FING_R + 3 * g)
    rp, _ = _unit_len(_perp(r, a))
    return _turn(a, _dot(d, _cross(a, rp)), _dot(d, rp), rf, F_FING_CS + 6 * g, rf[F_FING_LIM + 3 * g],
                 rf[F_FING_LIM + 3 * g + 1])


@njit(cache=True)
def _twist_residual(e, f, d0, d, s, kk, s0, c, sn):
    """The hinge axis turned by ``atan2(sn, c)`` about ``d0`` (its part ⊥ d0 between unit ``e``
    and ``f``): how far its component along ``d`` is from ``s``, and that residual's derivative."""
    a, b = _dot(e, d), _dot(f, d)
    return kk * (c * a + sn * b) + s0 * _dot(d0, d) - s, kk * (c * b - sn * a)


@njit(cache=True)
def _thumb_twist(rf, g, d0, d1, d2, e, a_t):
    """The thumb base's twist refined: its hinge axis ``w`` (⊥ part along unit ``e`` ⊥ ``d0`` to
    start) keeps, as any hinge does, its rest components along each bone (``w · dᵢ = rᵢ · a_t``),
    which the plane's normal alone misses where the rest thumb is not flat. A few Gauss–Newton
    steps in the twist angle (at most ±30° from the start; none for a straight thumb, where the
    twist shows in nothing)."""
    s0 = _dot(_v3(rf, F_FING_R + 3 * g), a_t)
    s1 = _dot(_v3(rf, F_FING_R + 3 * (g + 1)), a_t)
    s2 = _dot(_v3(rf, F_FING_R + 3 * (g + 2)), a_t)
    kk = math.sqrt(max(1.0 - s0 * s0, 0.0))
    f = _cross(d0, e)
    psi = 0.0
    for _ in range(3):
        c, sn = math.cos(psi), math.sin(psi)
        r1, p1 = _twist_residual(e, f, d0, d1, s1, kk, s0, c, sn)
        r2, p2 = _twist_residual(e, f, d0, d2, s2, kk, s0, c, sn)
        den = p1 * p1 + p2 * p2
        if den < 1e-6:
            break
        psi -= min(max((r1 * p1 + r2 * p2) / den, -0.3), 0.3)
    psi = min(max(psi, -0.5), 0.5)
    c, sn = math.cos(psi), math.sin(psi)
    return (c * e[0] + sn * f[0], c * e[1] + sn * f[1], c * e[2] + sn * f[2])


@njit(cache=True)
def _fingers(rf, ri, st, t, H, k, q_hand, local):
    """Avatar side ``k``'s finger bones into ``local`` from the hand points ``H (42, 3)`` (the
    subject's hand that drives side ``k``), each relative to the hand's world rotation ``q_hand``
    (:func:`_hand_basis`). A finger: the knuckle's curl about its rest hinge axis and its spread
    about the palm normal (``q = curl · spread``: the spread turns with the curl, as the knuckle's
    does), the middle and end joints hinges about their rest axes. The thumb: its base's three
    degrees of freedom (its direction, and its twist from the plane its two hinges bend in), then
    the two hinges. Angles within the ``FINGER_*``/``THUMB_*`` limits. ``st``/``t``: the thumb's
    hinge axis last frame (its sign carried on: a thumb bent a little backward reads either way)."""
    o = HL.COUNT * ri[I_HAND_SRC + k]
    inv = (-q_hand[0], -q_hand[1], -q_hand[2], q_hand[3])
    for f in range(5):
        g = 15 * k + 3 * f
        if ri[I_FING_BONE + g] < 0:
            continue
        base = 1 + 4 * f
        d0, _ = _unit_len(rotate_parts(inv, _hand_vec(rf, H, o, base, base + 1)))
        d1, _ = _unit_len(rotate_parts(inv, _hand_vec(rf, H, o, base + 1, base + 2)))
        d2, _ = _unit_len(rotate_parts(inv, _hand_vec(rf, H, o, base + 2, base + 3)))
        r0 = _v3(rf, F_FING_R + 3 * g)
        if f == 0:
            # Thumb base: its direction, and its roll from the normal of the plane its hinges bend
            # in: signed as a flexion (the thumb bends toward the palm), or as last frame's axis
            # while the thumb is followed (no flip between frames); a straight thumb shows no roll
            # and keeps the rest axis carried along without twist.
            a_t = _v3(rf, F_FING_N + 3 * g)
            ref = _transport(r0, d0, a_t)
            c = _axpy(1.0, _cross(d0, d1), _cross(d1, d2))
            so = S_THUMB + 4 * k
            if t - st[so + 3] <= filters.MAX_GAP_S and _dot(c, _v3(st, so)) < 0.0:
                c = (-c[0], -c[1], -c[2])
            cu, nc = _unit_len(c)
            w = _ease(nc, THUMB_PLANE_LO, THUMB_PLANE_HI)
            e, _ = _unit_len(_perp(_axpy(w, cu, (ref[0] * (1.0 - w), ref[1] * (1.0 - w), ref[2] * (1.0 - w))), d0))
            e = _thumb_twist(rf, g, d0, d1, d2, e, a_t)
            _put3(st, so, e)
            st[so + 3] = t
            e1, e2, e3 = _frame(d0, e)
            q0 = _rotation(e1, e2, e3, rf, F_THUMB_R + 9 * k)
        else:
            n0, a0 = _v3(rf, F_FING_N + 3 * g), _v3(rf, F_FING_A + 3 * g)
            sb = -min(max(_dot(d0, a0), -1.0), 1.0)         # the spread's sine (its cosine ≥ 0)
            lim = rf[F_FING_LIM + 3 * g + 2]
            # (|spread| ≤ lim ⇔ |sine| ≤ sin(lim): the spread's cosine is ≥ 0)
            ls = rf[F_FING_CS + 6 * g + 5]
            q_spread = _half_turn(n0, sb, math.sqrt(1.0 - min(sb * sb, ls * ls)))
            q_curl = _turn(a0, _dot(d0, n0), _dot(d0, r0), rf, F_FING_CS + 6 * g, rf[F_FING_LIM + 3 * g],
                           rf[F_FING_LIM + 3 * g + 1])
            q0 = mul_parts(q_curl, q_spread)
        q1 = _hinge(rf, g + 1, rotate_parts((-q0[0], -q0[1], -q0[2], q0[3]), d1))
        q01 = mul_parts(q0, q1)
        q2 = _hinge(rf, g + 2, rotate_parts((-q01[0], -q01[1], -q01[2], q01[3]), d2))
        _put4(local, 4 * ri[I_FING_BONE + g], q0)
        _put4(local, 4 * ri[I_FING_BONE + g + 1], q1)
        _put4(local, 4 * ri[I_FING_BONE + g + 2], q2)


@njit(cache=True)
def _face_head(rf, Fz):
    """The head's world rotation (VRM1) from the face's (filtered) axes ``Fz (6,)`` (``Z_FACE``'s
    layout): the frame of its left (+x; mirrored, its right) and up axes. The avatar's rest head
    is that frame of a neutral face looking straight at the camera (identity: its left, up and out
    of the face are VRM1's +x, +y, +z, as the avatar faces the camera at rest)."""
    a = (Fz[0] * rf[F_FACE_SIGN], Fz[1] * rf[F_FACE_SIGN + 1], Fz[2] * rf[F_FACE_SIGN + 2])
    b = (Fz[3] * rf[F_SIGN], Fz[4] * rf[F_SIGN + 1], Fz[5] * rf[F_SIGN + 2])
    e1, e2, e3 = _frame(a, b)
    return from_matrix_parts(e1[0], e2[0], e3[0], e1[1], e2[1], e3[1], e1[2], e2[2], e3[2])


@njit(cache=True)
def _face_blend(rf, st, t, Fz, face_seen, top, head, dt):
    """The head relative to the torso's top (shared by neck and head): the face's (``Fz``) in place
    of the ears/nose estimate ``head``, turned to over ``FACE_BLEND_S`` as the face is found. A face
    missed for a few frames (up to ``filters.MAX_GAP_S``) is bridged as the landmarks are: by the
    filter's prediction (smoothed; unsmoothed, its last rotation held); lost for longer, the head
    turns back to the ears/nose estimate over ``FACE_BLEND_S`` (at once on a first frame or after
    a gap in the frames)."""
    w = st[S_FACE_W]
    if w <= 0.0 and not face_seen:
        return head
    jump = st[S_HAVE_OUT] == 0.0 or not (dt > 0.0 and dt <= filters.MAX_GAP_S)
    step = 1.0 if jump else dt / FACE_BLEND_S
    recent = t - st[S_T_FACE] <= filters.MAX_GAP_S
    if face_seen:
        st[S_T_FACE] = t
    if (face_seen or recent) and math.isfinite(Fz[0]) and math.isfinite(Fz[3]):
        hf = conj_mul_parts(top, _face_head(rf, Fz))
        _put4(st, S_FACE_HEAD, hf)
        w = min(w + step, 1.0)
    elif recent:
        hf = _q4(st, S_FACE_HEAD)
    else:
        hf = _q4(st, S_FACE_HEAD)
        w = max(w - step, 0.0)
    st[S_FACE_W] = w
    if w >= 1.0:
        return hf
    if w <= 0.0:
        return head
    e = w * w * (3.0 - 2.0 * w)
    return mul_parts(head, power_parts(conj_mul_parts(head, hf), e))


@njit(cache=True)
def _solve_frame(rf, ri, st, t, X, H, Fz, seen, out):
    """One frame's rotations: ``X (33, 3)`` the (filtered) landmarks in MediaPipe axes, ``H (42,
    3)`` the subject's left and right hands' (filtered) points in the same axes, ``Fz (6,)`` the
    face's (filtered) axes (``Z_FACE``), ``seen (N_SEEN,)`` which of them count, ``out (B, 4)`` the
    local rotations written. Returns the hips height."""
    B = ri[I_B]
    V = np.empty((N_VEC, 3))
    _vectors(rf, ri, X, V)
    qw = (_basis(rf, V, 0), _basis(rf, V, 1), _basis(rf, V, 2), _basis(rf, V, 3), _basis(rf, V, 4),
          _basis(rf, V, 5), _basis(rf, V, 6))
    # A hand tracked by its own landmarks: its rotation from them, not from BlazePose's three points.
    ok0, qh0 = _hand_basis(rf, ri, H, seen, 0)
    ok1, qh1 = _hand_basis(rf, ri, H, seen, 1)
    if ok0 or ok1:
        qw = (qw[0], qw[1], qw[2], qh0 if ok0 else qw[3], qh1 if ok1 else qw[4], qw[5], qw[6])
    local = np.zeros(4 * B)
    for i in range(B):
        local[4 * i + 3] = 1.0
    # Trunk: hips → torso top shared equally by the spine bones, top → head by neck and head.
    _put4(local, 0, qw[Q_HIPS])
    body = conj_mul_parts(qw[Q_HIPS], qw[Q_TOP])
    dt = t - st[S_T_PREV]
    st[S_T_PREV] = t
    head = _face_blend(rf, st, t, Fz, seen[SEEN_FACE], qw[Q_TOP], conj_mul_parts(qw[Q_TOP], qw[Q_HEAD]), dt)
    share = power_parts(body, rf[F_EXP])
    for j in range(3):
        if ri[I_TORSO + j] >= 0:
            _put4(local, 4 * ri[I_TORSO + j], share)
    if ri[I_NECK] >= 0:
        _put4(local, 4 * ri[I_NECK], power_parts(head, rf[F_EXP + 1]))
    _put4(local, 4 * ri[I_HEAD], power_parts(head, rf[F_EXP + 2]))
    legs = np.zeros(2)
    for k in range(4):
        _limb(rf, ri, st, k, V, seen, qw, local, legs, dt)
    st[S_HAVE_PREV] = 1.0
    if ok0:
        _fingers(rf, ri, st, t, H, 0, qh0, local)
    if ok1:
        _fingers(rf, ri, st, t, H, 1, qh1, local)

    # Low visibility: hold the last good local rotation, then ease to rest.
    for i in range(B):
        good = True
        for n in range(N_GATE):
            j = ri[I_GATE + i * N_GATE + n]
            if j < 0:
                break
            good = good and seen[j]
        # (A hand tracked by its own landmarks needs only its wrist, not BlazePose's hand points.)
        for k in range(2):
            if not good and i == ri[I_LIMB_BONES + 3 * k + 2] and (ok0 if k == 0 else ok1):
                good = seen[ri[I_LIMB_VIS + 3 * k + 2]]
        # (Nor a head turned by the face its ears and nose: only the trunk it is relative to.)
        if not good and seen[SEEN_FACE] and (i == ri[I_NECK] or i == ri[I_HEAD]):
            good = seen[ri[I_TRUNK]] and seen[ri[I_TRUNK + 1]] and seen[ri[I_TRUNK + 2]] and seen[ri[I_TRUNK + 3]]
        if good:
            for c in range(4):
                st[S_LAST_GOOD + 4 * i + c] = local[4 * i + c]
            st[S_T_GOOD + i] = t
        else:
            e = _ease(t - st[S_T_GOOD + i], rf[F_HOLD], rf[F_EASE])
            if e >= 1.0:                          # eased all the way: the relaxed pose (rest but fingers)
                _put4(local, 4 * i, _q4(rf, F_RELAX + 4 * i))
            elif rf[F_RELAX + 4 * i + 3] < 1.0:     # (a finger: toward its relaxed pose)
                relax = _q4(rf, F_RELAX + 4 * i)
                _put4(local, 4 * i, mul_parts(relax, power_parts(
                    conj_mul_parts(relax, _q4(st, S_LAST_GOOD + 4 * i)), 1.0 - e)))
            else:
                _put4(local, 4 * i, power_parts(_q4(st, S_LAST_GOOD + 4 * i), 1.0 - e))
    # Sign continuity: dot ≥ 0 with the previous output.
    flip_ok = st[S_HAVE_OUT] > 0.0
    for i in range(B):
        sg = 1.0
        if flip_ok and (local[4 * i] * st[S_PREV_OUT + 4 * i] + local[4 * i + 1] * st[S_PREV_OUT + 4 * i + 1]
                        + local[4 * i + 2] * st[S_PREV_OUT + 4 * i + 2] + local[4 * i + 3] * st[S_PREV_OUT + 4 * i + 3]) < 0.0:
            sg = -1.0
        for c in range(4):
            q = local[4 * i + c] * sg
            out[i, c] = q
            st[S_PREV_OUT + 4 * i + c] = q
    st[S_HAVE_OUT] = 1.0
    return _hips_height(rf, ri, st, t, V, seen, legs, qw[Q_HIPS])


@njit(cache=True)
def _hips_height(rf, ri, st, t, V, seen, legs, q_hips):
    """Hips height with the lowest seen foot landmark on the floor, scaled by leg length; without
    one, the last such height easing to rest."""
    rest_y = rf[F_REST_HIPS + 1]
    if ri[I_GROUNDING] == 0:
        return rest_y
    fy = math.inf
    for j in range(4):
        if seen[ri[I_FOOT_VIS + j]]:
            fy = min(fy, V[V_FEET + j, 1])
    n_ok = (legs[0] > 0.0) * 1.0 + (legs[1] > 0.0) * 1.0
    if fy < math.inf and n_ok > 0.0:
        person = (legs[0] + legs[1]) / n_ok
        scale = rf[F_LEG_CHAIN] / max(person, 1e-6)
        # The hips bone sits above the hip joints' midpoint; carry that offset with the pelvis.
        above = rotate_parts(q_hips, _v3(rf, F_ABOVE))[1]
        y = -fy * scale + rf[F_GROUND_OFFSET] + above
        st[S_HIPS_Y], st[S_T_HIPS] = y, t
        return y
    y = st[S_HIPS_Y]
    return y + (rest_y - y) * _ease(t - st[S_T_HIPS], rf[F_HOLD], rf[F_EASE])


@njit(cache=True)
def _seen_input(rf, ri, rows, hands, face, tracked, seen):
    """Whether a frame has a usable person: every coordinate finite and within ``F_MAX_COORD`` of
    the mid-hip (a wild value is no person, never a wild pose); ``seen`` from visibility, and for
    each of the subject's hands (``hands (42, ≥4)``: x, y, z, presence) whether it is tracked: with
    a person, presence at the visibility threshold, every point finite and within a metre of the
    hand's origin; and whether the face's matrix ``face (≥3, ≥4)`` counts (:func:`_face_ok`)."""
    lim = rf[F_MAX_COORD]
    if tracked:
        for i in range(L.COUNT):
            for c in range(3):
                x = rows[i, c]
                if not (x >= -lim and x <= lim):      # NaN fails too
                    tracked = False
    thr = rf[F_VIS_THR]
    for i in range(L.COUNT):
        seen[i] = tracked and rows[i, 3] >= thr      # (a NaN visibility fails here too)
    for h in range(2):
        o = HL.COUNT * h
        ok = tracked and ri[I_HANDS] != 0 and hands[o, 3] >= thr
        if ok:
            for i in range(HL.COUNT):
                for c in range(3):
                    if not (abs(hands[o + i, c]) <= 1.0):
                        ok = False
        seen[SEEN_HAND + h] = ok
    seen[SEEN_FACE] = tracked and _face_ok(face)
    return tracked


@njit(cache=True)
def _face_ok(m):
    """Whether FaceLandmarker's matrix ``m`` (its rows 0–2 read) is a face to use: the face in
    front of the camera (translation finite, z < 0), the rotation · scale's first two columns
    finite, each of length 0.5–2 and within about 6° of perpendicular."""
    if not (m[2, 3] < 0.0 and abs(m[0, 3]) < math.inf and abs(m[1, 3]) < math.inf):     # (NaN fails)
        return False
    a0, a1, a2, b0, b1, b2 = m[0, 0], m[1, 0], m[2, 0], m[0, 1], m[1, 1], m[2, 1]
    na = a0 * a0 + a1 * a1 + a2 * a2
    nb = b0 * b0 + b1 * b1 + b2 * b2
    if not (na >= 0.25 and na <= 4.0 and nb >= 0.25 and nb <= 4.0):
        return False
    return abs(a0 * b0 + a1 * b1 + a2 * b2) <= 0.1 * math.sqrt(na * nb)


@njit(cache=True)
def _solve_input(rf, ri, st, t, X, H, Fz, tracked, seen, out):
    """Solve one frame whose (filtered) landmarks are ``X (33, 3)``; an untracked frame sees the
    last tracked input (or the rest pose) with nothing seen: its bones hold, then ease to rest."""
    if tracked:
        for i in range(L.COUNT):
            for c in range(3):
                st[S_LAST_X + 3 * i + c] = X[i, c]
        st[S_HAVE_X] = 1.0
    else:
        src = S_LAST_X if st[S_HAVE_X] > 0.0 else -1
        for i in range(L.COUNT):
            for c in range(3):
                X[i, c] = st[src + 3 * i + c] if src >= 0 else rf[F_REST_X + 3 * i + c]
    return _solve_frame(rf, ri, st, t, X, H, Fz, seen, out)


@njit(cache=True)
def _measure_hands(ri, st, hands, seen, z):
    """The hands' points into ``z[Z_HAND:]`` (levelled like the body's landmarks; NaN for a hand
    not seen)."""
    u = _v3(st, S_TILT + tilt.T_UP)
    for h in range(2):
        o = HL.COUNT * h
        for i in range(HL.COUNT):
            j = Z_HAND + 3 * (o + i)
            if not seen[SEEN_HAND + h]:
                z[j] = z[j + 1] = z[j + 2] = np.nan
            elif ri[I_WORLD] == 0:
                z[j], z[j + 1], z[j + 2] = hands[o + i, 0], hands[o + i, 1], hands[o + i, 2]
            else:
                x, y, w = tilt.level(u, hands[o + i, 0], hands[o + i, 1], hands[o + i, 2])
                z[j], z[j + 1], z[j + 2] = x, y, w


@njit(cache=True)
def _measure_face(ri, st, face, seen, z):
    """The face's +x and +y axes into ``z[Z_FACE:]`` (``FACE_LEVER`` long, MediaPipe axes, levelled
    like the body's landmarks; NaN for a face not seen) from FaceLandmarker's matrix ``face``:
    canonical face → its camera frame (x right, y up, z toward the viewer), the face at its
    translation. BlazePose's world landmarks show a body as seen along its line of sight (a face
    looking into the camera is frontal wherever it is in the frame); the matrix's rotation is the
    camera's, which turns with the face's place (a face 18° above the optical axis looking into
    the camera reads 18° pitched down): the axes are first carried by the smallest rotation that
    takes the line of sight to the face onto the optical axis. MediaPipe's world axes are then the
    camera frame's x, −y, −z."""
    u = _v3(st, S_TILT + tilt.T_UP)
    ray, _ = _unit_len((face[0, 3], face[1, 3], face[2, 3]))
    for c in range(2):
        j = Z_FACE + 3 * c
        if not seen[SEEN_FACE]:
            z[j] = z[j + 1] = z[j + 2] = np.nan
            continue
        x, y, w = _transport(ray, (0.0, 0.0, -1.0), (face[0, c], face[1, c], face[2, c]))
        k = FACE_LEVER / math.sqrt(x * x + y * y + w * w)
        x, y, w = x * k, -y * k, -w * k
        if ri[I_WORLD] != 0:
            x, y, w = tilt.level(u, x, y, w)
        z[j], z[j + 1], z[j + 2] = x, y, w


@njit(cache=True)
def _measure(rf, ri, st, t, rows, hands, face, img, has_img, tracked, seen, z):
    """What the filter takes from one frame, into ``z (N_Z,)``: the landmarks turned upright (the
    camera's tilt taken out, MediaPipe axes) and the root, the mid-hip's place in the camera frame
    (``core.camera.fit_root`` from ``img``, the frame's image rows, when ``has_img``); NaN for what
    was not measured. Updates the tilt estimate (``core.tilt``) and the
    person's leg length."""
    if not tracked:
        for j in range(N_Z):
            z[j] = np.nan
        return
    if ri[I_WORLD] == 0:      # today's solve: the landmarks as the camera sees them, no root
        for i in range(L.COUNT):
            for c in range(3):
                z[3 * i + c] = rows[i, c]
        for c in range(3):
            z[Z_ROOT + c] = np.nan
        _measure_hands(ri, st, hands, seen, z)
        _measure_face(ri, st, face, seen, z)
        return
    root = np.zeros(3)
    root_ok = False
    if has_img:
        root_ok = camera.fit_root(rows, img, seen, ri[I_FIT:I_FIT + N_FIT], rf[F_FOCAL], rf[F_FOCAL + 1], root)
        soles = np.empty((4, 3))
        sole_ok = np.empty(4, dtype=np.bool_)
        support = np.zeros(3)       # the mid-hip (the rows' origin) above the seen soles' midpoint
        n_soles = 0
        for j in range(4):
            i = ri[I_FOOT_VIS + j]
            sole_ok[j] = seen[i]
            n_soles += 1 if seen[i] else 0
            for c in range(3):
                soles[j, c] = rows[i, c] + root[c]
                support[c] -= rows[i, c] if seen[i] else 0.0
        # The legs (either side: the mirror does not matter here): their length, and whether both
        # are straight (standing: the hips above the ankles show the vertical).
        body = np.zeros(3)
        straight = 0
        chain_sum = 0.0
        n_legs = 0
        for hip, knee, ankle in ((L.LEFT_HIP, L.LEFT_KNEE, L.LEFT_ANKLE), (L.RIGHT_HIP, L.RIGHT_KNEE, L.RIGHT_ANKLE)):
            if not (seen[hip] and seen[knee] and seen[ankle]):
                continue
            h, k, a = _v3(rows[hip], 0), _v3(rows[knee], 0), _v3(rows[ankle], 0)
            d = _axpy(-1.0, a, h)
            chain = math.sqrt(_dot(_axpy(-1.0, k, h), _axpy(-1.0, k, h))) + math.sqrt(_dot(_axpy(-1.0, a, k), _axpy(-1.0, a, k)))
            chain_sum += chain
            n_legs += 1
            if math.sqrt(_dot(d, d)) >= tilt.STRAIGHT * chain:
                straight += 1
            for c in range(3):
                body[c] += 0.5 * d[c]
        if n_legs > 0:
            st[S_LEG_SUM] += chain_sum / n_legs
            st[S_LEG_N] += 1.0
        if ri[I_TILT_HELD] == 0:
            tilt.update(st, S_TILT, t, soles, sole_ok, root_ok, body, straight == 2, support / max(n_soles, 1))
    u = _v3(st, S_TILT + tilt.T_UP)
    for i in range(L.COUNT):
        x, y, w = tilt.level(u, rows[i, 0], rows[i, 1], rows[i, 2])
        z[3 * i], z[3 * i + 1], z[3 * i + 2] = x, y, w
    for c in range(3):      # (camera frame: levelled as it is placed, by the tilt of that moment)
        z[Z_ROOT + c] = root[c] if root_ok else np.nan
    _measure_hands(ri, st, hands, seen, z)
    _measure_face(ri, st, face, seen, z)


@njit(cache=True)
def _place(rf, ri, st, t, tracked, z):
    """The hips' place on the floor (VRM1 x, z, metres on the avatar) into ``S_HIPS_XZ`` from the
    (filtered) root at ``z[Z_ROOT:]`` (camera frame): relative to the first tracked frame's (or the
    camera), both levelled by the tilt in use now (so a tilt still settling turns the whole track,
    never shifts it), scaled by the avatar's leg over the person's. Without a root the last place
    holds."""
    if ri[I_WORLD] == 0 or not tracked:
        return
    if not (math.isfinite(z[Z_ROOT]) and math.isfinite(z[Z_ROOT + 1]) and math.isfinite(z[Z_ROOT + 2])):
        return
    u = _v3(st, S_TILT + tilt.T_UP)
    rx, _, rz = tilt.level(u, z[Z_ROOT], z[Z_ROOT + 1], z[Z_ROOT + 2])
    p0x = p0z = 0.0
    if ri[I_ABSOLUTE] == 0:
        if st[S_HAVE_ROOT0] == 0.0:
            st[S_HAVE_ROOT0] = 1.0
            st[S_T_ROOT0] = t
        h = t - st[S_T_ROOT0]
        if h <= ORIGIN_S:
            # One frame's root is as noisy as the fit (a far person's depth by centimetres): the
            # first frame's place is the line through the first ORIGIN_S of roots at that frame.
            o = S_ORIGIN_FIT
            st[o] += 1.0
            st[o + 1] += h
            st[o + 2] += h * h
            det = st[o] * st[o + 2] - st[o + 1] * st[o + 1]
            for c in range(3):
                st[o + 3 + 2 * c] += z[Z_ROOT + c]
                st[o + 4 + 2 * c] += h * z[Z_ROOT + c]
                sx, stx = st[o + 3 + 2 * c], st[o + 4 + 2 * c]
                if st[o] >= 3.0 and det > 1e-12:
                    st[S_ROOT0 + c] = (st[o + 2] * sx - st[o + 1] * stx) / det
                else:
                    st[S_ROOT0 + c] = sx / st[o]
        p0x, _, p0z = tilt.level(u, st[S_ROOT0], st[S_ROOT0 + 1], st[S_ROOT0 + 2])
    n = st[S_LEG_N]
    scale = rf[F_LEG_CHAIN] / max(st[S_LEG_SUM] / n, 1e-6) if n > 0.0 else 1.0
    st[S_HIPS_XZ] = rf[F_REST_HIPS] + rf[F_SIGN] * scale * (rx - p0x)
    st[S_HIPS_XZ + 1] = rf[F_REST_HIPS + 2] + rf[F_SIGN + 2] * scale * (rz - p0z)


@njit(cache=True)
def _lowest_sole(rf, ri, out):
    """The lowest of the avatar's heel and toe markers (metres, relative to the hips bone) in the
    pose ``out (B, 4)`` (local rotations; the toes stay at rest): forward kinematics of the legs."""
    qh = (out[0, 0], out[0, 1], out[0, 2], out[0, 3])
    low = math.inf
    for k in range(2):
        b = I_LIMB_BONES + 3 * (k + 2)
        q_up = mul_parts(qh, _q4(out[ri[b]], 0))
        q_low = mul_parts(q_up, _q4(out[ri[b + 1]], 0))
        q_foot = mul_parts(q_low, _q4(out[ri[b + 2]], 0))
        o = F_LEG_REST + 9 * k
        p = rotate_parts(qh, _v3(rf, o))
        p = _axpy(1.0, rotate_parts(q_up, _v3(rf, o + 3)), p)
        p = _axpy(1.0, rotate_parts(q_low, _v3(rf, o + 6)), p)
        for j in range(2):
            low = min(low, p[1] + rotate_parts(q_foot, _v3(rf, F_SOLE_REST + 6 * k + 3 * j))[1])
    return low


@njit(cache=True)
def _solve_z(rf, ri, st, t, z, tracked, seen, out):
    """Solve one frame from what the filter gives, ``z (N_Z,)`` (:func:`_measure`'s layout).
    Returns ``(True, t, tracked, hips height)``; the hips' place goes to ``S_HIPS_XZ``."""
    X = z[:Z_ROOT].copy().reshape((L.COUNT, 3))
    H = z[Z_HAND:Z_FACE].copy().reshape((2 * HL.COUNT, 3))
    y = _solve_input(rf, ri, st, t, X, H, z[Z_FACE:N_Z], tracked, seen, out)
    _place(rf, ri, st, t, tracked, z)
    if ri[I_WORLD] and ri[I_GROUNDING] and tracked and math.isfinite(z[Z_ROOT]):
        # Never below the floor: the landmarks' lowest foot is on it, but the avatar's own legs
        # (other proportions) may reach lower; then the hips rise instead.
        y = max(y, rf[F_GROUND_OFFSET] - _lowest_sole(rf, ri, out))
        if ri[I_FOOT_LOCK]:
            hips = (st[S_HIPS_XZ], y, st[S_HIPS_XZ + 1])
            u = _v3(st, S_TILT + tilt.T_UP)
            dt = t - st[S_T_FOOT]
            st[S_T_FOOT] = t
            # Each foot's height above the floor as the person's landmarks show it (their lowest sole
            # point on it, as the grounding has it; up is −y), on the avatar's scale: the avatar's
            # own legs (a wider pelvis, other lengths) may hold a planted foot a few cm up.
            n = st[S_LEG_N]
            scale = rf[F_LEG_CHAIN] / max(st[S_LEG_SUM] / n, 1e-6) if n > 0.0 else 1.0
            up = np.empty(4)
            for j in range(4):
                up[j] = -X[ri[I_FOOT_VIS + j], 1] if seen[ri[I_FOOT_VIS + j]] else -math.inf
            lowest = max(up[0], up[1], up[2], up[3])
            for j in range(4):
                lowest = min(lowest, up[j]) if up[j] > -math.inf else lowest
            for k in range(2):
                h = max(up[2 * k], up[2 * k + 1])
                person = (min(up[2 * k], up[2 * k + 1]) - lowest) * scale if h > -math.inf else math.inf
                if not (up[2 * k] > -math.inf and up[2 * k + 1] > -math.inf):
                    person = math.inf     # (a foot not seen whole: never planted by it)
                # The person's own heel and toe where the camera sees them (metres, camera frame:
                # the root plus the landmarks turned back from level): whether the foot stands
                # still and how far it drifts are the person's, whatever the
                # avatar's legs (a wider pelvis, other lengths move its unlocked foot while the
                # person's stands), the tilt still settling or the first frame's place refitted.
                sole_pts = np.empty((2, 3))      # (its heel, its toe)
                for j in range(2):
                    a = ri[I_FOOT_VIS + 2 * k + j]
                    sole_pts[j, 0], sole_pts[j, 1], sole_pts[j, 2] = tilt.unlevel(u, X[a, 0], X[a, 1], X[a, 2])
                    for c in range(3):
                        sole_pts[j, c] += z[Z_ROOT + c]
                _foot_lock(rf, ri, st, k, t, hips, u, dt, person, sole_pts, out)
            y = max(y, rf[F_GROUND_OFFSET] - _lowest_sole(rf, ri, out))
    return True, t, tracked, y


@njit(cache=True)
def _foot_lock(rf, ri, st, k, t, hips, u, dt, person, soles, out):
    """Leg ``k`` (0 left, 1 right): contact in or out (``CONTACT_*``), and while planted the foot
    held where it landed: the knee's hinge angle set for the hip → ankle distance (law of cosines),
    then the thigh swung (smallest rotation) to point the ankle at its anchor, so the knee stays in
    its hinge plane; the foot keeps its world orientation. ``hips``: the hips bone's position,
    ``u``: the tilt's up vector in use, ``person``: the foot's height above the floor as the
    landmarks show it (metres, the avatar's scale; the contact's height is the lower of that and
    the avatar's own), ``soles (2, 3)``: the person's heel and toe in the camera frame (metres):
    their midpoint's speed plants and releases the foot, and it drifts (levelled by ``u``) as far
    as the one of them that moved less (a turn on the ball of the foot circles the heel and the
    midpoint about the planted toe),
    ``out (B, 4)`` the local rotations, changed in place."""
    b = I_LIMB_BONES + 3 * (k + 2)
    iu, il, iff = ri[b], ri[b + 1], ri[b + 2]
    qh = _q4(out[0], 0)
    q_up = mul_parts(qh, _q4(out[iu], 0))
    q_low = mul_parts(q_up, _q4(out[il], 0))
    q_foot = mul_parts(q_low, _q4(out[iff], 0))
    o = F_LEG_REST + 9 * k
    hip = _axpy(1.0, rotate_parts(qh, _v3(rf, o)), hips)
    knee = _axpy(1.0, rotate_parts(q_up, _v3(rf, o + 3)), hip)
    ankle = _axpy(1.0, rotate_parts(q_low, _v3(rf, o + 6)), knee)
    heel = _axpy(1.0, rotate_parts(q_foot, _v3(rf, F_SOLE_REST + 6 * k)), ankle)
    toe = _axpy(1.0, rotate_parts(q_foot, _v3(rf, F_SOLE_REST + 6 * k + 3)), ankle)
    sole, jlow = (heel[1], 0) if heel[1] <= toe[1] else (toe[1], 1)
    height = min(sole - rf[F_GROUND_OFFSET], person)
    f = S_FOOT + FOOT_LEN * k
    fresh = dt > 0.0 and dt < 0.25      # (after a gap there is no speed to judge by: start again)
    kk = int(st[f + FOOT_K]) if fresh else 0
    if kk == 0:
        st[f + FOOT_T0] = t
    foot = (0.5 * (soles[0, 0] + soles[1, 0]), 0.5 * (soles[0, 1] + soles[1, 1]), 0.5 * (soles[0, 2] + soles[1, 2]))
    speed = math.inf
    for back in range(1, min(kk, FOOT_RING - 1) + 1):
        r = f + FOOT_PAST + FOOT_ROW * ((kk - back) % FOOT_RING)
        span = t - st[r]
        if span > FOOT_SPAN_MAX_S:
            break
        if span >= FOOT_SPAN_S:
            d = _axpy(-1.0, _v3(st, r + 1), foot)
            speed = math.sqrt(_dot(d, d)) / span
            break
    r = f + FOOT_PAST + FOOT_ROW * (kk % FOOT_RING)
    st[r] = t
    _put3(st, r + 1, foot)
    _put3(st, r + 4, heel)
    _put3(st, r + 7, toe)
    st[f + FOOT_K] = kk + 1
    judged = speed < math.inf
    # The first FOOT_SPAN_S of a run (the first frames, or after a gap) have no speed to judge by:
    # a foot found on the floor then (not lifted: below CONTACT_OUT_M, as the tilt, still settling,
    # shows it) is taken to stand, as the tilt takes the first frame's feet, and held until the
    # speed can be judged.
    starting = t - st[f + FOOT_T0] < FOOT_SPAN_S
    # The point that touched, where the foot is now (its world orientation as solved).
    off = rotate_parts(q_foot, _v3(rf, F_SOLE_REST + 6 * k + 3 * int(st[f + FOOT_J])))
    if st[f + FOOT_LOCKED] > 0.0:
        if starting and not judged:     # (not yet known to stand: how far it drifts counts from
            _put_soles(st, f + FOOT_PERSON, soles)      # where it is when its speed can first be judged)
        a = _axpy(-1.0, _v3(st, f + FOOT_ANCHOR), _axpy(1.0, off, ankle))
        drift = math.inf
        for j in range(2):
            dx, _, dz = tilt.level(u, *_axpy(-1.0, _v3(st, f + FOOT_PERSON + 3 * j), _v3(soles[j], 0)))
            drift = min(drift, math.hypot(dx, dz))
        if (not judged and not starting) or speed > CONTACT_OUT_SPEED and judged or height > CONTACT_OUT_M or \
                drift > CONTACT_DRIFT_M or math.sqrt(_dot(a, a)) > CONTACT_REACH_M:
            st[f + FOOT_LOCKED] = 0.0
    elif height < CONTACT_IN_M and speed < CONTACT_IN_SPEED or starting and not judged and height < CONTACT_OUT_M:
        st[f + FOOT_LOCKED] = 1.0
        st[f + FOOT_J] = jlow
        _put_soles(st, f + FOOT_PERSON, soles)
        off = rotate_parts(q_foot, _v3(rf, F_SOLE_REST + 6 * k + 3 * jlow))
        r = _landed(st, f, kk + 1, u)
        _put3(st, f + FOOT_ANCHOR, _v3(st, r + 4 + 3 * jlow))
    step = max(dt, 0.0) / FOOT_BLEND_S if fresh else 1.0
    w = st[f + FOOT_W]
    w = min(w + step, 1.0) if st[f + FOOT_LOCKED] > 0.0 else max(w - step, 0.0)
    st[f + FOOT_W] = w
    if w <= 0.0:
        return
    ease = w * w * (3.0 - 2.0 * w)
    # The ankle where it puts the touching point on its anchor, the foot turned as solved.
    anchor = _axpy(-1.0, off, _v3(st, f + FOOT_ANCHOR))
    target = _axpy(ease, _axpy(-1.0, ankle, anchor), ankle)
    # The knee: its hinge angle for the distance hip → target.
    la = math.sqrt(_dot(_v3(rf, o + 3), _v3(rf, o + 3)))
    lb = math.sqrt(_dot(_v3(rf, o + 6), _v3(rf, o + 6)))
    d0v = _axpy(-1.0, hip, ankle)
    d1v = _axpy(-1.0, hip, target)
    d0 = math.sqrt(_dot(d0v, d0v))
    lo, hi = abs(la - lb) + 1e-4, la + lb - 1e-4
    d1 = min(max(math.sqrt(_dot(d1v, d1v)), lo), hi)
    d0 = min(max(d0, lo), hi)
    inner0 = math.acos(min(1.0, max(-1.0, (la * la + lb * lb - d0 * d0) / (2.0 * la * lb))))
    inner1 = math.acos(min(1.0, max(-1.0, (la * la + lb * lb - d1 * d1) / (2.0 * la * lb))))
    h = _v3(rf, F_LIMB_HINGE + 3 * (k + 2))
    ql = _q4(out[il], 0)
    phi = 2.0 * math.atan2(_dot((ql[0], ql[1], ql[2]), h), ql[3]) - (inner1 - inner0)
    phi = min(max(phi, 0.0), rf[F_LIMB_MAX + k + 2])
    s_, c_ = math.sin(0.5 * phi), math.cos(0.5 * phi)
    ql = (h[0] * s_, h[1] * s_, h[2] * s_, c_)
    q_low = mul_parts(q_up, ql)
    ankle1 = _axpy(1.0, rotate_parts(q_low, _v3(rf, o + 6)), knee)
    # The thigh: the smallest turn taking the new ankle to the target.
    u, _ = _unit_len(_axpy(-1.0, hip, ankle1))
    v, _ = _unit_len(d1v)
    ax = _cross(u, v)
    c = _dot(u, v)
    sw = (ax[0], ax[1], ax[2], 1.0 + c)
    n = math.sqrt(sw[0] * sw[0] + sw[1] * sw[1] + sw[2] * sw[2] + sw[3] * sw[3])
    if 1.0 + c < 1e-6 or n < 1e-12:
        return
    sw = (sw[0] / n, sw[1] / n, sw[2] / n, sw[3] / n)
    q_up = mul_parts(sw, q_up)
    q_low = mul_parts(q_up, ql)
    _put4(out[iu], 0, _sign_like(conj_mul_parts(qh, q_up), _q4(out[iu], 0)))
    _put4(out[il], 0, _sign_like(ql, _q4(out[il], 0)))
    _put4(out[iff], 0, _sign_like(conj_mul_parts(q_low, q_foot), _q4(out[iff], 0)))
    # What is held when the person is lost, and what the next frame's signs follow, is the pose
    # as output (the lock included), not as solved before it.
    for i in (iu, il, iff):
        q = _q4(out[i], 0)
        if st[S_T_GOOD + i] == t:
            _put4(st, S_LAST_GOOD + 4 * i, q)
        _put4(st, S_PREV_OUT + 4 * i, q)


@njit(cache=True)
def _put_soles(st, o, soles):
    """The person's heel and toe ``soles (2, 3)`` into ``st[o:o + 6]``."""
    _put3(st, o, _v3(soles[0], 0))
    _put3(st, o + 3, _v3(soles[1], 0))


@njit(cache=True)
def _landed(st, f, kk, u):
    """The row of the foot's past (its sole points: the avatar's world, metres) when the foot came
    to rest: the contact is judged over FOOT_SPAN_S and more, so by the time the lock takes hold
    the unlocked foot has followed the solve's leg error, the avatar's other proportions and the
    settling tilt for a few frames (centimetres, while the person's foot stood); the lock holds
    the foot where it landed, not where it got to. Back from the newest of the ``kk`` frames of
    the foot's past, the oldest of an unbroken run in which the person's foot stood where it
    stands now (levelled by ``u``: within LAND_NEAR_M across the floor, LAND_RISE_M up), at most
    LAND_BACK_S back. (Within a distance of now, not a speed from frame to frame: a live foot
    jitters by a centimetre or two a frame.)"""
    r1 = f + FOOT_PAST + FOOT_ROW * ((kk - 1) % FOOT_RING)
    best = r1
    t1 = st[r1]
    for back in range(2, min(kk, FOOT_RING) + 1):
        r = f + FOOT_PAST + FOOT_ROW * ((kk - back) % FOOT_RING)
        if st[r] >= st[best] or t1 - st[r] > LAND_BACK_S:
            break
        dx, dy, dz = tilt.level(u, *_axpy(-1.0, _v3(st, r1 + 1), _v3(st, r + 1)))
        if -dy > LAND_RISE_M or math.hypot(dx, dz) > LAND_NEAR_M:      # (up is −y)
            break
        best = r
    return best


@njit(cache=True)
def _sign_like(q, ref):
    """``q`` or ``−q``, whichever is nearer ``ref`` (sign continuity)."""
    if q[0] * ref[0] + q[1] * ref[1] + q[2] * ref[2] + q[3] * ref[3] < 0.0:
        return (-q[0], -q[1], -q[2], -q[3])
    return q


@njit(cache=True)
def _emit(rf, ri, st, k, smoothed, out):
    """Solve held frame number ``k`` (its slot in the lag's ring) with its smoothed measurement
    ``smoothed (N_Z,)``. Returns ``(True, t, tracked, hips height)``."""
    o = S_RING + (k % (ri[I_LAG] + 1)) * RING_LEN
    t = st[o + RING_T]
    tracked = st[o + RING_TRACKED] > 0.0
    seen = np.empty(N_SEEN, dtype=np.bool_)
    for i in range(N_SEEN):
        seen[i] = st[o + RING_SEEN + i] > 0.0
    return _solve_z(rf, ri, st, t, smoothed, tracked, seen, out)


@njit(cache=True)
def _variances(rf, vis, z, r):
    """The measurement variances of one frame, ``r (N_Z,)``: per landmark from its visibility
    ``vis (33,)``, then the root's from its depth in ``z`` (:func:`_measure`'s layout)."""
    filters.measurement_variance(rf[F_SIGMA:F_SIGMA + L.COUNT], vis, r[:Z_ROOT])
    depth = z[Z_ROOT + 2] if z[Z_ROOT + 2] > 0.5 else 0.5       # (NaN: not measured, any value)
    for c in range(3):
        r[Z_ROOT + c] = (rf[F_ROOT_SD + c] * depth) ** 2
    for j in range(Z_HAND, Z_FACE):
        r[j] = NOISE_FINGER * NOISE_FINGER
    for j in range(Z_FACE, N_Z):
        r[j] = NOISE_FACE_AXIS * NOISE_FACE_AXIS


@njit(cache=True)
def _step(rf, ri, st, kf, hist, meta, t, rows, hands, face, img, has_img, tracked, flush, out):
    """One frame in: ``rows (33, ≥4)`` MediaPipe world rows (x, y, z, visibility) at time ``t``
    (s), ``tracked`` whether it holds a person, ``hands (42, ≥4)`` the subject's left then right
    hand's world points (MediaPipe's hand world frame: x, y, z, presence; NaN: not tracked),
    ``face (≥3, ≥4)`` FaceLandmarker's facial transformation matrix (canonical face → its camera
    frame, rows 0–2 read; NaN: no face), ``img (33, ≥2)`` its image rows when ``has_img``.
    One frame out, into ``out (B, 4)``: this one, or with a fixed lag the one that many frames back
    (none while the lag fills). With ``flush`` (the end of a stream) nothing goes in, and the oldest
    frame the lag still holds comes out. Returns ``(emitted, t, tracked, hips height)`` of the frame
    out (its place on the floor in ``S_HIPS_XZ``). ``kf, hist, meta``: the filter's state
    (``core.filters.fixed_lag_state``), used when ``I_FILTER`` is set."""
    smoothed = np.empty(N_Z)
    if flush:
        if ri[I_FILTER] == 0 or not filters.fixed_lag_flush(kf, hist, meta, smoothed):
            return False, 0.0, False, 0.0
        return _emit(rf, ri, st, meta[filters.M_EMITTED] - 1, smoothed, out)
    seen = np.empty(N_SEEN, dtype=np.bool_)
    tracked = _seen_input(rf, ri, rows, hands, face, tracked, seen)
    z = np.empty(N_Z)
    _measure(rf, ri, st, t, rows, hands, face, img, has_img, tracked, seen, z)
    if ri[I_FILTER] == 0:
        return _solve_z(rf, ri, st, t, z, tracked, seen, out)
    # The filter sees every frame: a frame without a person is a prediction (NaN measurement).
    r = np.empty(N_Z)
    vis = np.empty(L.COUNT)
    for i in range(L.COUNT):
        vis[i] = rows[i, 3]
    _variances(rf, vis, z, r)
    k = meta[filters.M_PUSHED]
    o = S_RING + (k % (ri[I_LAG] + 1)) * RING_LEN
    st[o + RING_T] = t
    st[o + RING_TRACKED] = 1.0 if tracked else 0.0
    for i in range(N_SEEN):
        st[o + RING_SEEN + i] = 1.0 if seen[i] else 0.0
    dt = t - st[S_LAST_T] if k > 0 else 0.0
    st[S_LAST_T] = t
    # (gated: a first frame that the next ones contradict, e.g. a glitch, is not smoothed into a
    # velocity that would drag a planted foot for the next frames; core.filters.START_GATE)
    if not filters.fixed_lag_push_gated(kf, hist, meta, st[S_AGE:S_AGE + N_Z], z, r, rf[F_Q:F_Q + N_Z], dt,
                                        smoothed):
        return False, t, tracked, 0.0
    return _emit(rf, ri, st, meta[filters.M_EMITTED] - 1, smoothed, out)


@njit(cache=True)
def _put_hips(st, y, hips):
    hips[0], hips[1], hips[2] = st[S_HIPS_XZ], y, st[S_HIPS_XZ + 1]


@njit(cache=True)
def _run(rf, ri, st, kf, hist, meta, t, rows, hands, faces, imgs, has_img, tracked, out, hips):
    """The batch path: :func:`_step` over frames ``t (N,)``, ``rows (N, 33, ≥4)``, ``hands (N, 42,
    4)``, ``faces (N, 4, 4)``, ``imgs (N, 33, ≥2)`` (where ``has_img (N,)``), ``tracked (N,)``, then
    the lag's flush: the N frames out, in
    order, into ``out (N, B, 4)``, ``tracked`` (overwritten) and ``hips (N, 3)``. Returns how many
    came out (N unless frames were held from before)."""
    m = 0
    n = len(t)
    for j in range(n):
        emitted, _, tr, y = _step(rf, ri, st, kf, hist, meta, t[j], rows[j], hands[j], faces[j], imgs[j],
                                  has_img[j], tracked[j], False, out[m])
        if emitted:
            tracked[m] = tr
            _put_hips(st, y, hips[m])
            m += 1
    while m < n:
        emitted, _, tr, y = _step(rf, ri, st, kf, hist, meta, 0.0, rows[0], hands[0], faces[0], imgs[0], False,
                                  False, True, out[m])
        if not emitted:
            break
        tracked[m] = tr
        _put_hips(st, y, hips[m])
        m += 1
    return m


@njit(cache=True)
def _measure_run(rf, ri, st, t, rows, hands, faces, imgs, has_img, tracked, seen, Z, R):
    """Offline, first half: :func:`_measure` over a whole sequence into ``Z, R (N, N_Z)`` (the
    measurements and their variances), ``seen (N, N_SEEN)`` and ``tracked (N,)`` (overwritten)."""
    for j in range(len(t)):
        tracked[j] = _seen_input(rf, ri, rows[j], hands[j], faces[j], tracked[j], seen[j])
        _measure(rf, ri, st, t[j], rows[j], hands[j], faces[j], imgs[j], has_img[j], tracked[j], seen[j], Z[j])
        vis = np.empty(L.COUNT)
        for i in range(L.COUNT):
            vis[i] = rows[j, i, 3]
        _variances(rf, vis, Z[j], R[j])


@njit(cache=True)
def _run_z(rf, ri, st, t, Z, tracked, seen, out, hips):
    """Offline, second half: :func:`_solve_z` over the smoothed measurements ``Z (N, N_Z)``."""
    for j in range(len(t)):
        _, _, _, y = _solve_z(rf, ri, st, t[j], Z[j], tracked[j], seen[j], out[j])
        _put_hips(st, y, hips[j])


# ---------------------------------------------------------------------------------------------
# The rig: everything the step reads that comes from the skeleton and the settings.

def _snap(a) -> np.ndarray:
    """Rest constants within 1e-12 of 0 or ±1 made exact (a T-pose's axes are, to rounding)."""
    a = np.array(a, dtype=np.float64)
    a[np.abs(a) < 1e-12] = 0.0
    one = np.abs(np.abs(a) - 1.0) < 1e-12
    a[one] = np.sign(a[one])
    return a


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


@dataclass
class _Rig:
    """The step's constants for one skeleton and config (``rf`` floats, ``ri`` ints)."""

    rf: np.ndarray
    ri: np.ndarray
    names: tuple[str, ...]
    rest_hips: np.ndarray


def _build_rig(skel: Skeleton, cfg: SolverConfig) -> _Rig:
    """Landmark indices in ``ri`` are *raw* MediaPipe indices: with ``mirror`` the person's right
    side drives the avatar's left, so the terms and visibility gates are permuted once, up front."""
    B = len(skel.names)
    if B > B_MAX:
        raise ValueError(f"a skeleton with {B} solved bones (at most {B_MAX})")
    ix, mk = skel.index, skel.markers
    perm = MIRROR if cfg.mirror else np.arange(L.COUNT)
    rf, ri = np.zeros(F_SIZE), np.full(I_SIZE, -1, dtype=np.int64)
    vec = np.zeros((N_VEC, 3))          # rest vectors
    for j, terms in enumerate(_TERMS):
        for n, (w, i) in enumerate(terms):
            rf[F_VEC_W + j * N_TERMS + n] = w
            ri[I_VEC_LM + j * N_TERMS + n] = perm[i]
            vec[j] += w * mk[i]
    sign = np.array([-1.0 if cfg.mirror else 1.0, -1.0, -1.0])
    rf[F_SIGN:F_SIGN + 3] = sign
    # The same frame construction as the live bases (the compiled _frame, called from Python).
    rest = [np.concatenate(_frame(tuple(vec[V_PRIM + j]), tuple(vec[V_SEC + j]))) for j in range(7)]
    rf[F_BASIS_R:F_BASIS_R + 63] = _snap(rest).ravel()
    u0, f0 = _unit(vec[V_UPPER:V_UPPER + 4]), _unit(vec[V_LOWER:V_LOWER + 4])
    h = np.array([lm[5] for lm in _LIMBS])
    h = _unit(h - (h * u0).sum(-1, keepdims=True) * u0)
    hinge = _unit(h - (h * f0).sum(-1, keepdims=True) * f0)
    R = np.stack((u0, h, np.cross(u0, h)), axis=-1)           # (4, 3, 3) columns
    blend = np.radians([cfg.arm_roll_blend_deg] * 2 + [cfg.leg_roll_blend_deg] * 2)
    for off, value in ((F_LIMB_R, np.swapaxes(R, 1, 2)), (F_LIMB_G, np.einsum("kji,kj->ki", R, np.cross(hinge, f0))),
                       (F_LIMB_F, np.einsum("kji,kj->ki", R, f0)), (F_LIMB_HINGE, hinge), (F_LIMB_REF, h),
                       (F_LIMB_ALT, np.cross(u0, h)), (F_LIMB_U0, u0), (F_LIMB_F0, f0),
                       (F_LIMB_LO, np.sin(blend[:, 0])), (F_LIMB_INV_SPAN, 1.0 / (np.sin(blend[:, 1]) - np.sin(blend[:, 0]))),
                       (F_LIMB_MAX, np.radians([cfg.elbow_max_deg] * 2 + [cfg.knee_max_deg] * 2)),
                       (F_LIMB_KNEE, [0.0, 0.0, 1.0, 1.0])):
        v = _snap(value).ravel()
        rf[off:off + len(v)] = v
    rf[F_REST_X:F_REST_X + 3 * L.COUNT] = (mk * sign)[perm].ravel()
    sigma, q = landmark_noise()
    rf[F_SIGMA:F_SIGMA + L.COUNT] = sigma          # (raw indices: left and right alike)
    rf[F_Q:F_Q + 3 * L.COUNT] = np.repeat(q * cfg.smoothing_strength, 3)
    rf[F_Q + Z_ROOT:F_Q + Z_HAND] = MOTION_ROOT * cfg.smoothing_strength
    rf[F_Q + Z_HAND:F_Q + Z_FACE] = MOTION_FINGER * cfg.smoothing_strength
    rf[F_Q + Z_FACE:F_Q + N_Z] = MOTION_FACE_AXIS * cfg.smoothing_strength
    # The face's +x is the subject's left: mirrored, the avatar's left is the subject's right (−x),
    # as the mirror swaps the ears.
    rf[F_FACE_SIGN:F_FACE_SIGN + 3] = sign * (-1.0 if cfg.mirror else 1.0)
    rf[F_FOCAL:F_FOCAL + 2] = camera.focal(float(cfg.camera_fov_deg), float(cfg.camera_aspect))
    rf[F_ROOT_SD:F_ROOT_SD + 3] = NOISE_ROOT
    legs = [np.linalg.norm(mk[L.LEFT_KNEE] - mk[L.LEFT_HIP]) + np.linalg.norm(mk[L.LEFT_ANKLE] - mk[L.LEFT_KNEE]),
            np.linalg.norm(mk[L.RIGHT_KNEE] - mk[L.RIGHT_HIP]) + np.linalg.norm(mk[L.RIGHT_ANKLE] - mk[L.RIGHT_KNEE])]
    rf[F_LEG_CHAIN] = np.mean(legs)
    rf[F_GROUND_OFFSET] = np.mean(mk[list(_FEET), 1])
    rest_hips = skel.rest[0].astype(np.float64)
    rf[F_REST_HIPS:F_REST_HIPS + 3] = rest_hips
    rf[F_ABOVE:F_ABOVE + 3] = rest_hips - 0.5 * (mk[L.LEFT_HIP] + mk[L.RIGHT_HIP])
    torso = [ix[n] for n in ("spine", "chest", "upperChest") if n in ix]
    neck = ix.get("neck", -1)
    rf[F_EXP:F_EXP + 3] = (1.0 / max(len(torso), 1), cfg.neck_share, 1.0 - cfg.neck_share if neck >= 0 else 1.0)
    rf[F_FOOT_ROLL_W] = cfg.foot_roll_weight
    rf[F_HYPER] = math.sin(math.radians(cfg.elbow_hyperextension_deg))
    rf[F_ROLL_RATE] = math.radians(cfg.roll_catch_up_deg_per_s)
    rf[F_LAG_ERR] = math.sin(0.5 * math.radians(cfg.roll_lag_error_deg))
    rf[F_VIS_THR] = cfg.visibility_threshold
    rf[F_HOLD] = cfg.hold_seconds
    rf[F_EASE] = cfg.hold_seconds + cfg.ease_seconds
    rf[F_MAX_COORD] = MAX_COORD

    ri[I_B] = B
    ri[I_GROUNDING] = int(cfg.grounding)
    ri[I_FILTER] = int(cfg.smoothed)
    ri[I_LAG] = cfg.smoothing_lag if cfg.smoothed else 0
    ri[I_TORSO:I_TORSO + len(torso)] = torso
    ri[I_NECK], ri[I_HEAD] = neck, ix["head"]
    for k, (s, a, b, c, joints, _) in enumerate(_LIMBS):
        ri[I_LIMB_BONES + 3 * k:I_LIMB_BONES + 3 * k + 3] = (ix[s + a], ix[s + b], ix[s + c])
        ri[I_LIMB_VIS + 3 * k:I_LIMB_VIS + 3 * k + 3] = perm[list(joints)]
    ri[I_FOOT_VIS:I_FOOT_VIS + 4] = perm[list(_FEET)]
    ri[I_WORLD] = int(cfg.root_motion)
    ri[I_ABSOLUTE] = int(cfg.root == "absolute")
    ri[I_TILT_HELD] = 0
    ri[I_FOOT_LOCK] = int(cfg.foot_lock)
    ri[I_FIT:I_FIT + N_FIT] = camera.FIT_POINTS
    for k, (s, *_rest) in enumerate(_LIMBS[2:]):
        up, low, foot = ix[s + "UpperLeg"], ix[s + "LowerLeg"], ix[s + "Foot"]
        rf[F_LEG_REST + 9 * k:F_LEG_REST + 9 * k + 9] = np.concatenate(
            (skel.rest[up] - skel.rest[0], skel.rest[low] - skel.rest[up], skel.rest[foot] - skel.rest[low]))
        for j, m in enumerate(_FEET[2 * k:2 * k + 2]):
            rf[F_SOLE_REST + 6 * k + 3 * j:F_SOLE_REST + 6 * k + 3 * j + 3] = mk[m] - skel.rest[foot]
    # Visibility gates: which landmarks must be seen for each bone's rotation to count.
    trunk = [L.LEFT_HIP, L.RIGHT_HIP, L.LEFT_SHOULDER, L.RIGHT_SHOULDER]
    face = [L.LEFT_EAR, L.RIGHT_EAR, L.NOSE, L.LEFT_EYE, L.RIGHT_EYE]
    groups: dict[int, list[int]] = {}
    for n, i in ix.items():
        if n in ("hips", "spine", "chest", "upperChest"):
            groups[i] = trunk
        elif n in ("neck", "head"):
            groups[i] = trunk + face
    for s, a, b, c, (ja, jb, jc), _ in _LIMBS:
        end = (L.INDEX[f"{s}_index"], L.INDEX[f"{s}_pinky"]) if c == "Hand" else \
            (L.INDEX[f"{s}_heel"], L.INDEX[f"{s}_foot_index"])
        groups[ix[s + a]], groups[ix[s + b]], groups[ix[s + c]] = [ja, jb], [jb, jc], [jc, *end]
    for i, g in groups.items():
        ri[I_GATE + i * N_GATE:I_GATE + i * N_GATE + len(g)] = perm[g]
    ri[I_TRUNK:I_TRUNK + 4] = perm[trunk]
    _hand_rig(skel, cfg, rf, ri)
    return _Rig(rf, ri, tuple(skel.names), rest_hips)


def _hand_rig(skel: Skeleton, cfg: SolverConfig, rf: np.ndarray, ri: np.ndarray) -> None:
    """The hands' constants: which of the subject's hands drives each avatar side (the mirror
    swaps them), the rest palm frames, each finger bone's rest direction, hinge and spread axes
    (hand axes at rest = VRM1 normalized: a normalized bone's rest is identity), limits and
    relaxed pose, and the fingers' visibility gates (their hand tracked)."""
    ix, mk = skel.index, skel.markers
    ri[I_HANDS] = int(cfg.hands)
    rf[F_RELAX + 3:F_RELAX + 4 * B_MAX:4] = 1.0
    for k, (side, sgn) in enumerate((("left", 1.0), ("right", -1.0))):
        src = 1 - k if cfg.mirror else k
        ri[I_HAND_SRC + k] = src
        S = side.upper()
        wrist = skel.rest[ix[f"{side}Hand"]]
        # The palm's knuckles where the avatar has them, else the landmark model's hand points.
        idx = skel.rest[ix[f"{side}IndexProximal"]] if f"{side}IndexProximal" in ix else mk[getattr(L, f"{S}_INDEX")]
        lit = skel.rest[ix[f"{side}LittleProximal"]] if f"{side}LittleProximal" in ix else mk[getattr(L, f"{S}_PINKY")]
        prim, sec = 0.5 * (idx + lit) - wrist, idx - lit
        rf[F_HAND_R + 9 * k:F_HAND_R + 9 * k + 9] = np.concatenate(_frame(tuple(prim), tuple(sec)))
        # The palm's normal, out of the palm (−Y in a T-pose, palms down).
        palm = _unit(sgn * np.cross(prim, sec))
        for f, finger in enumerate(FINGER_NAMES):
            chain = finger_chain(side, finger)
            if not all(n in ix for n in chain):
                continue
            pts = [skel.rest[ix[n]] for n in chain] + [skel.tips[chain[2]]]
            g = 15 * k + 3 * f
            if finger == "Thumb":
                r_mid = _unit(pts[3] - pts[1])
                a_t = _unit(np.cross(r_mid, _unit(palm - (palm @ r_mid) * r_mid)))
                r0 = _unit(pts[1] - pts[0])
                rf[F_THUMB_R + 9 * k:F_THUMB_R + 9 * k + 9] = np.concatenate(_frame(tuple(r0), tuple(a_t)))
                lims = [(0.0, 0.0), *THUMB_CURL_DEG]
                relax = (0.0, *RELAXED_THUMB_DEG)
            else:
                lims, relax = FINGER_CURL_DEG, RELAXED_CURL_DEG
            for m in range(3):
                r = _unit(pts[m + 1] - pts[m])
                n = _unit(palm - (palm @ r) * r)
                a = _unit(np.cross(r, n))
                if finger == "Thumb":
                    n, a = a_t, a_t
                b = ix[chain[m]]
                ri[I_FING_BONE + g + m] = b
                rf[F_FING_R + 3 * (g + m):F_FING_R + 3 * (g + m) + 3] = r
                rf[F_FING_A + 3 * (g + m):F_FING_A + 3 * (g + m) + 3] = a
                rf[F_FING_N + 3 * (g + m):F_FING_N + 3 * (g + m) + 3] = n
                lim = np.radians((*lims[m], FINGER_SPREAD_DEG))
                rf[F_FING_LIM + 3 * (g + m):F_FING_LIM + 3 * (g + m) + 3] = lim
                rf[F_FING_CS + 6 * (g + m):F_FING_CS + 6 * (g + m) + 6] = np.stack((np.cos(lim), np.sin(lim)), 1).ravel()
                h = math.radians(relax[m]) * 0.5
                rf[F_RELAX + 4 * b:F_RELAX + 4 * b + 4] = (*(a * math.sin(h)), math.cos(h))
                ri[I_GATE + b * N_GATE:I_GATE + b * N_GATE + N_GATE] = -1
                ri[I_GATE + b * N_GATE] = SEEN_HAND + src


#: Landmark coordinates farther than this from the mid-hip (metres) mean no person (MediaPipe's
#: world landmarks of a real body stay within about 1.5 m of it).
MAX_COORD = 10.0


def _new_state(rig: _Rig, cfg: SolverConfig) -> np.ndarray:
    st = np.zeros(S_SIZE)
    given = None if cfg.camera_pitch_deg is None else tilt.up_from_pitch_roll(cfg.camera_pitch_deg)
    tilt.new_state(st, S_TILT, given)
    st[S_HIPS_XZ], st[S_HIPS_XZ + 1] = rig.rest_hips[0], rig.rest_hips[2]
    st[S_T_HIPS] = -math.inf
    st[S_T_GOOD:S_T_GOOD + B_MAX] = -math.inf
    st[S_THUMB + 3:S_THUMB + 8:4] = -math.inf
    st[S_T_FACE] = -math.inf
    st[S_LAST_GOOD + 3:S_LAST_GOOD + 4 * B_MAX:4] = 1.0      # identity
    return st


class Solver:
    """Landmarks → poses, keeping roll and sign continuity and the filter state between calls.

    ``solve`` takes one frame (the live path); ``solve_many``/``solve_rows`` take a whole sequence
    (the batch path: the same step in a compiled loop, then the lag's flush). Both continue from the
    same state and give the same numbers, except ``smoothing="offline"``, which smooths each whole
    sequence given to the batch path at once (``solve`` then filters live).
    """

    def __init__(self, skeleton: Skeleton, config: SolverConfig | None = None):
        self.skeleton = skeleton
        self.config = config or SolverConfig()
        self._rig = _build_rig(skeleton, self.config)
        self._zeros = np.zeros((L.COUNT, 5))
        self._hands_buf = np.empty((2 * HL.COUNT, 4))
        self._size: tuple[int, int] | None = None     # the last frame size a frame gave
        self._aspect: float | None = None              # the image's aspect ratio, once known
        # Compile (first run) or load from numba's cache now, so the first live frame never stalls
        # (the batch path's loop loads on its first use).
        self.reset()
        self.solve(LandmarkFrame(0.0, None))
        self.flush()
        self.reset()

    def reset(self) -> None:
        """Forget every frame seen, the image size a frame gave included: the next one starts afresh."""
        if self._aspect is not None:
            self._size = self._aspect = None
            self._rig.rf[F_FOCAL:F_FOCAL + 2] = camera.focal(float(self.config.camera_fov_deg),
                                                             float(self.config.camera_aspect))
        self._st = _new_state(self._rig, self.config)
        self._kf, self._hist, self._meta = filters.fixed_lag_state(N_Z, self._rig.ri[I_LAG])

    @property
    def relaxed(self) -> np.ndarray:
        """``(B, 4)`` the pose a bone eases to when it is lost: rest, the fingers relaxed (a slight
        curl about their rest hinge axes, ``RELAXED_*``)."""
        return self._rig.rf[F_RELAX:F_RELAX + 4 * len(self._rig.names)].reshape(-1, 4).copy()

    @property
    def held(self) -> int:
        """Frames taken in but not yet out (a fixed lag filling)."""
        return int(self._meta[filters.M_PUSHED] - self._meta[filters.M_EMITTED]) if self._rig.ri[I_FILTER] else 0

    def _pose(self, out: np.ndarray, t: float, tracked: bool, y: float) -> Pose:
        hips = np.array([self._st[S_HIPS_XZ], y, self._st[S_HIPS_XZ + 1]])
        return Pose(t, bool(tracked), self._rig.names, out, hips)

    def set_image_size(self, width: int, height: int) -> None:
        """The source's frame size in pixels (the camera model's aspect ratio); takes effect from
        the next frame."""
        if not (width > 0 and height > 0):
            raise ValueError(f"image size must be positive, not {width} × {height}")
        # Solver state, not configuration: the caller's SolverConfig (shared, read by /status)
        # keeps what was configured; ``camera_aspect`` says what is in use.
        self._rig.rf[F_FOCAL:F_FOCAL + 2] = camera.focal(float(self.config.camera_fov_deg), width / height)
        self._aspect = width / height

    @property
    def camera_aspect(self) -> float:
        """The camera model's aspect ratio (width / height) in use: the source's frame size once
        one was given (a frame's ``image_size`` or :meth:`set_image_size`), else the configured one."""
        return self.config.camera_aspect if self._aspect is None else self._aspect

    @property
    def tilt(self) -> dict:
        """The camera tilt in use: ``source`` (``none`` while there is no evidence yet: a level
        camera is assumed; ``body``: the body's vertical, the fallback; ``floor``: the soles;
        ``given``: ``camera_pitch_deg``; ``off`` without root motion), ``pitch_deg`` (down > 0),
        ``roll_deg`` and ``floor_points`` (the still sole points the floor estimate rests on, with
        the slow forgetting; :meth:`recalibrate` starts them from 0)."""
        if not self._rig.ri[I_WORLD]:
            return {"source": "off", "pitch_deg": 0.0, "roll_deg": 0.0, "floor_points": 0}
        o = S_TILT
        pitch, roll = tilt.pitch_roll(self._st[o + tilt.T_UP:o + tilt.T_UP + 3])
        return {"source": tilt.SOURCES[int(self._st[o + tilt.T_SOURCE])], "pitch_deg": round(pitch, 2),
                "roll_deg": round(roll, 2), "floor_points": int(round(self._st[o + tilt.T_W]))}

    def recalibrate(self) -> None:
        """Forget the tilt evidence and estimate it afresh from the next frames (a given pitch
        stays); the applied tilt turns to the new estimate at the fast rate, never jumps."""
        o = S_TILT
        if self._st[o + tilt.T_SOURCE] == tilt.SRC_GIVEN:
            return
        up = self._st[o + tilt.T_UP:o + tilt.T_UP + 3].copy()
        have, last = self._st[o + tilt.T_HAVE], self._st[o + tilt.T_T_LAST]
        tilt.new_state(self._st, o)
        self._st[o + tilt.T_UP:o + tilt.T_UP + 3] = up
        # (the last update's time too: the turn's rate is per second since then)
        self._st[o + tilt.T_HAVE], self._st[o + tilt.T_T_LAST] = have, last

    def _take_size(self, frame: LandmarkFrame) -> None:
        size = frame.image_size
        if size is not None and size != self._size:
            self.set_image_size(*size)
            self._size = size

    @staticmethod
    def _image(image) -> tuple[np.ndarray, bool]:
        """Image rows as the step reads them (``(33, ≥2)``), and whether there are any."""
        if image is None:
            return _NO_IMAGE, False
        img = np.ascontiguousarray(image, dtype=np.float64)
        if img.ndim != 2 or img.shape[0] != L.COUNT or img.shape[1] < 2:
            raise ValueError(f"image rows must be (33, ≥2), not {img.shape}")
        return img, True

    # -- live path ----------------------------------------------------------------------------

    def solve(self, frame: LandmarkFrame) -> Pose | None:
        """One frame in, one pose out: this frame's, or with a fixed lag the one that many frames
        back (None while the lag fills)."""
        rig = self._rig
        rows = frame.world
        tracked = rows is not None
        rows = self._zeros if rows is None else np.ascontiguousarray(rows, dtype=np.float64)
        if rows.ndim != 2 or rows.shape[0] != L.COUNT or rows.shape[1] < 4:     # (the step reads 33 × 4)
            raise ValueError(f"landmark rows must be (33, ≥4), not {rows.shape}")
        img, has_img = self._image(frame.image if tracked else None)
        hands = _NO_HANDS if frame.left_hand is None and frame.right_hand is None else \
            self._hand_rows(frame.left_hand, frame.right_hand)
        face = _NO_FACE if frame.face is None else self._face_rows(frame.face)
        self._take_size(frame)
        out = np.empty((len(rig.names), 4))
        t = float(frame.t)
        if not math.isfinite(t):
            raise ValueError(f"frame time must be a finite number of seconds, not {frame.t!r}")
        emitted, t, tracked, y = _step(rig.rf, rig.ri, self._st, self._kf, self._hist, self._meta,
                                       t, rows, hands, face, img, has_img, tracked, False, out)
        return self._pose(out, t, tracked, y) if emitted else None

    def _face_rows(self, face) -> np.ndarray:
        """A face as the step reads it: its facial transformation matrix (``(4, 4)``, rows 0–2
        read), or :data:`_NO_FACE` for a face without one, below the visibility threshold's
        presence, or whose matrix is not a 2-D array of at least 3×4 (no face that frame, never an
        error: a live frame is skipped, not fatal)."""
        m = face.matrix
        if m is None or not face.presence >= self.config.visibility_threshold:
            return _NO_FACE
        if not (isinstance(m, np.ndarray) and m.dtype == np.float64 and m.flags.c_contiguous and m.flags.writeable):
            # (another dtype, layout or a read-only array would compile another specialisation)
            try:
                m = np.array(m, dtype=np.float64, order="C")
            except (TypeError, ValueError):
                return _NO_FACE
        if m.ndim != 2 or m.shape[0] < 3 or m.shape[1] < 4:
            return _NO_FACE
        return m

    def _hand_rows(self, left, right) -> np.ndarray:
        """:func:`core.hand_landmarks.world_rows` for the live step, into one reused buffer (one
        compiled call instead of a few numpy ones: the live step's budget is microseconds)."""
        buf = self._hands_buf
        lw = _NO_HAND_POINTS if left is None or left.world is None else left.world
        rw = _NO_HAND_POINTS if right is None or right.world is None else right.world
        _pack_hands(lw if lw.dtype == np.float64 else lw.astype(np.float64),
                    rw if rw.dtype == np.float64 else rw.astype(np.float64),
                    np.nan if lw is _NO_HAND_POINTS else float(left.presence),
                    np.nan if rw is _NO_HAND_POINTS else float(right.presence), buf)
        return buf

    def flush(self) -> list[Pose]:
        """The poses still held back by a fixed smoothing lag, at the end of a stream (oldest
        first, each smoothed with the frames after it that came)."""
        rig, poses = self._rig, []
        while True:
            out = np.empty((len(rig.names), 4))
            emitted, t, tracked, y = _step(rig.rf, rig.ri, self._st, self._kf, self._hist, self._meta,
                                           0.0, self._zeros, _NO_HANDS, _NO_FACE, _NO_IMAGE, False, False, True,
                                           out)
            if not emitted:
                return poses
            poses.append(self._pose(out, t, tracked, y))

    # -- batch path ---------------------------------------------------------------------------

    def solve_many(self, frames: list[LandmarkFrame]) -> list[Pose]:
        if not frames:
            return []
        n = len(frames)
        t = np.fromiter((f.t for f in frames), dtype=np.float64, count=n)
        tracked = np.fromiter((f.world is not None for f in frames), dtype=bool, count=n)
        rows = np.zeros((n, L.COUNT, 5))
        image = hands = None
        faces = self.face_matrices([f.face if f.world is not None else None for f in frames])
        sized = next((f for f in frames if f.image_size is not None), None)
        if sized is not None:
            self._take_size(sized)
        for i, f in enumerate(frames):
            if f.world is not None:
                rows[i] = f.world
                if f.image is not None:
                    if image is None:
                        image = np.full((n, L.COUNT, 3), np.nan)
                    image[i] = np.asarray(f.image, dtype=np.float64)[:, :3]
                if f.left_hand is not None or f.right_hand is not None:
                    if hands is None:
                        hands = np.full((n, 2 * HL.COUNT, 4), np.nan)
                    hands[i] = HL.world_rows(f.left_hand, f.right_hand)
        local, hips, tracked = self.solve_rows(t, rows, tracked, image, hands, faces)
        names = self._rig.names
        return [Pose(float(t[i]), bool(tracked[i]), names, local[i], hips[i]) for i in range(n)]

    def face_matrices(self, faces) -> np.ndarray | None:
        """Per frame's face (``FaceLandmarks`` or None; a landmark file's ``LandmarkArrays.face``)
        the ``(N, 4, 4)`` matrices :meth:`solve_rows` takes (NaN where a frame has no face the live
        path would use: none, no matrix, presence under the visibility threshold, a malformed
        matrix), or None when no frame has one."""
        out = None
        for i, face in enumerate(faces):
            m = _NO_FACE if face is None else self._face_rows(face)
            if m is not _NO_FACE:
                if out is None:
                    out = np.full((len(faces), 4, 4), np.nan)
                out[i, :3] = m[:3, :4]
        return out

    def solve_rows(self, t: np.ndarray, rows: np.ndarray, tracked: np.ndarray | None = None,
                   image: np.ndarray | None = None, hands: np.ndarray | None = None,
                   faces: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """A sequence as arrays: times ``(N,)``, MediaPipe world rows ``(N, 33, ≥4)`` (x, y, z,
        visibility), which frames have a person, and optionally MediaPipe image rows ``(N, 33,
        ≥2)`` (a frame whose image rows hold NaN has none: no root for it) and the hands' world
        rows ``(N, 42, 4)`` (``core.hand_landmarks.world_rows``: the subject's left hand then the
        right, x, y, z, presence; NaN rows: not tracked) and the faces ``(N, 4, 4)``:
        FaceLandmarker's facial transformation matrix per frame (``FaceLandmarks.matrix``: canonical
        face → its camera frame; NaN: no face that frame), whose rotation turns the head where a face
        is (``LandmarkFrame.face``'s presence is checked by ``solve``/``solve_many``, not here). Rows with NaN/inf or
        far-off landmarks count as no person. Returns local rotations ``(N, B, 4)``, hips positions
        ``(N, 3)`` and ``tracked``, one for each frame in: a fixed lag is flushed at the end (frames
        that earlier ``solve`` calls still hold must be taken with ``flush`` first)."""
        if self.held:
            raise ValueError("the solver holds frames from earlier solve() calls: flush() them first")
        t = np.ascontiguousarray(t, dtype=np.float64)
        rows = np.ascontiguousarray(rows, dtype=np.float64)
        n = len(t)
        if not np.isfinite(t).all():
            raise ValueError("frame times must be finite numbers of seconds")
        if rows.ndim != 3 or rows.shape[:2] != (n, L.COUNT) or rows.shape[2] < 4:
            raise ValueError(f"rows must be (frames, 33, ≥4) for {n} frames, not {rows.shape}")
        if image is None:
            imgs, has_img = np.zeros((max(n, 1), L.COUNT, 2)), np.zeros(n, dtype=bool)
        else:
            imgs = np.ascontiguousarray(image, dtype=np.float64)
            if imgs.ndim != 3 or imgs.shape[:2] != (n, L.COUNT) or imgs.shape[2] < 2:
                raise ValueError(f"image rows must be (frames, 33, ≥2) for {n} frames, not {imgs.shape}")
            has_img = np.isfinite(imgs[:, :, :2]).all(axis=(1, 2))
        if hands is None:
            hands = np.broadcast_to(_NO_HANDS, (max(n, 1),) + _NO_HANDS.shape)
        hands = np.ascontiguousarray(hands, dtype=np.float64)
        if hands.shape != (max(n, 1), 2 * HL.COUNT, 4) and hands.shape != (n, 2 * HL.COUNT, 4):
            raise ValueError(f"hand rows must be (frames, 42, 4) for {n} frames, not {hands.shape}")
        if faces is None:
            faces = np.broadcast_to(_NO_FACE, (max(n, 1), 4, 4))
        faces = np.ascontiguousarray(faces, dtype=np.float64)
        if faces.shape != (n, 4, 4) and faces.shape != (max(n, 1), 4, 4):
            raise ValueError(f"face matrices must be (frames, 4, 4) for {n} frames, not {faces.shape}")
        tracked = np.ones(n, dtype=bool) if tracked is None else np.array(tracked, dtype=bool)
        rig = self._rig
        local = np.empty((n, len(rig.names), 4))
        hips = np.empty((n, 3))
        if self.config.smoothing == "offline" and n:
            self._solve_offline(t, rows, hands, faces, imgs, has_img, tracked, local, hips)
        else:
            _run(rig.rf, rig.ri, self._st, self._kf, self._hist, self._meta, t, rows, hands, faces, imgs, has_img,
                 tracked, local, hips)
        return local, hips, tracked

    def _solve_offline(self, t, rows, hands, faces, imgs, has_img, tracked, local, hips) -> None:
        """The whole sequence measured (:func:`_measure`), its measurements smoothed forward and
        backward (``core.filters.rts_smooth``: frames without a person are gaps the smoother
        bridges), then solved. Offline looks ahead for the tilt too: a first measuring pass
        gathers the whole clip's evidence, so every frame is levelled by the settled estimate."""
        n = len(t)
        rf, ri = self._rig.rf, self._rig.ri
        seen = np.empty((n, N_SEEN), dtype=np.bool_)
        Z, R = np.empty((n, N_Z)), np.empty((n, N_Z))
        if ri[I_WORLD] and has_img.any():
            ahead = self._st.copy()
            _measure_run(rf, ri, ahead, t, rows, hands, faces, imgs, has_img, tracked.copy(), seen, Z, R)
            o = S_TILT
            self._st[o:o + tilt.T_SIZE] = ahead[o:o + tilt.T_SIZE]
            ri = ri.copy()
            ri[I_TILT_HELD] = 1         # the clip's evidence is in: every frame gets its estimate
        _measure_run(rf, ri, self._st, t, rows, hands, faces, imgs, has_img, tracked, seen, Z, R)
        smoothed = np.empty_like(Z)
        filters.rts_smooth(t, Z, R, rf[F_Q:F_Q + N_Z], smoothed)
        _run_z(rf, ri, self._st, t, smoothed, tracked, seen, local, hips)


#: The image rows of a frame without any (never read).
_NO_IMAGE = np.zeros((L.COUNT, 2))
#: The hand rows of a frame without hands, and one hand's points not tracked.
_NO_HANDS = np.full((2 * HL.COUNT, 4), np.nan)
_NO_HAND_POINTS = np.full((HL.COUNT, 3), np.nan)
#: The face rotation of a frame without a face.
_NO_FACE = np.full((4, 4), np.nan)


@njit(cache=True)
def _pack_hands(left, right, p_left, p_right, out):
    """Both hands' world points ``(21, 3)`` and presences into the step's ``out (42, 4)`` rows (a
    hand not tracked: NaN points; a wrong shape: NaN rows, the hand not seen)."""
    for h in range(2):
        pts, p = (left, p_left) if h == 0 else (right, p_right)
        ok = pts.shape[0] == HL.COUNT and pts.shape[1] >= 3
        for i in range(HL.COUNT):
            for c in range(3):
                out[HL.COUNT * h + i, c] = pts[i, c] if ok else np.nan
            out[HL.COUNT * h + i, 3] = p if ok else np.nan


def solve_batch(frames: list[LandmarkFrame], skeleton: Skeleton, config: SolverConfig | None = None) -> list[Pose]:
    """Offline path: a whole sequence through one Solver."""
    return Solver(skeleton, config).solve_many(frames)

"""Accuracy measures for the solver, against ground truth from outside it.

Two kinds of truth:

- ``core.synth``: known local rotations on the avatar's own skeleton, landmarks from its markers;
- CMU mocap (``tests/fixtures/mocap``): a real person's motion turned into BlazePose landmarks by a
  person-like marker model (:func:`mocap_landmarks`); the truth is the mocap's own segments.

Everything is in VRM1 normalized space (metres, +Y up, faces +Z, +X = the avatar's left) unless
said; angles are degrees. A :class:`Motion` holds landmarks and truth; :func:`measure` scores a
solved sequence against it; :func:`summarize` turns that into the numbers of issue 11.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np

from posebridge.core import landmarks as L
from posebridge.core import quat
from posebridge.core.frames import vrm1_to_mediapipe
from posebridge.core.landmarks import LandmarkFrame
from posebridge.core.skeleton import HEAD_MARKERS, Skeleton, forward_kinematics
from posebridge.core.solver import SolverConfig, solve_batch
from posebridge.core.synth import pose_landmarks, random_motion, with_visibility

LIMBS = ("leftUpperArm", "leftLowerArm", "leftHand", "rightUpperArm", "rightLowerArm", "rightHand",
         "leftUpperLeg", "leftLowerLeg", "leftFoot", "rightUpperLeg", "rightLowerLeg", "rightFoot")
LONG_BONES = tuple(b for b in LIMBS if not b.endswith(("Hand", "Foot")))
ENDS = ("leftHand", "rightHand", "leftFoot", "rightFoot")
LOWER = ("leftLowerArm", "rightLowerArm", "leftLowerLeg", "rightLowerLeg")
_CHILD = {"UpperArm": "LowerArm", "LowerArm": "Hand", "UpperLeg": "LowerLeg", "LowerLeg": "Foot"}
#: Each lower bone's hinge axis at rest, before it is made ⊥ the bones (the solver's own choice:
#: elbows bend the forearm forward, knees the shin backward).
HINGE = {"leftLowerArm": (0.0, -1.0, 0.0), "rightLowerArm": (0.0, 1.0, 0.0),
         "leftLowerLeg": (1.0, 0.0, 0.0), "rightLowerLeg": (1.0, 0.0, 0.0)}
X, Y, Z = np.eye(3)

FIXTURES = Path(__file__).with_name("fixtures")
AVATAR_FILES = ("addon_debug_robot_vrm1.vrm", "addon_minimal_vrm0.vrm", "univrm_EmissionMigration_v0.107.0.vrm")

#: Landmark noise at MediaPipe's own level: per axis standard deviation (metres), Gaussian, iid per
#: frame — the robust second-difference noise of MediaPipe's IMAGE-mode world landmarks on
#: pose_squats.mp4 (issue 11): face 0.6 cm, hand points 1.5 cm, heel/toe 1.0 cm, the rest 0.8 cm.
NOISE_STD = np.full(L.COUNT, 0.008)
NOISE_STD[0:11] = 0.006
NOISE_STD[17:23] = 0.015
NOISE_STD[29:33] = 0.010


def add_noise(rows: np.ndarray, seed: int) -> np.ndarray:
    """``(N, 33, 5)`` MediaPipe rows with :data:`NOISE_STD` added to x, y, z (a copy)."""
    out = np.array(rows, dtype=np.float64, copy=True)
    rng = np.random.default_rng(seed)
    out[..., :3] += rng.normal(0.0, 1.0, out[..., :3].shape) * NOISE_STD[:, None]
    return out


# ----------------------------------------------------------------------------- geometry helpers

def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.maximum(np.linalg.norm(v, axis=-1, keepdims=True), 1e-12)


def _deg_between(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Angle between directions, degrees (any lengths)."""
    return np.degrees(np.arccos(np.clip(np.sum(_unit(a) * _unit(b), -1), -1, 1)))


def _basis(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``(..., 3, 3)`` orthonormal frame with columns a, b made ⊥ a, a × b: how the solver turns a
    pair of landmark vectors into a frame."""
    e1 = _unit(a)
    e2 = _unit(b - e1 * np.sum(e1 * b, -1, keepdims=True))
    return np.stack((e1, e2, np.cross(e1, e2)), axis=-1)


def _torso_vectors(p: np.ndarray) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """The solver's landmark vector pairs of the hips, torso top and head, from ``(..., 33, 3)``."""
    up = 0.5 * (p[..., L.LEFT_SHOULDER, :] + p[..., L.RIGHT_SHOULDER, :]) \
        - 0.5 * (p[..., L.LEFT_HIP, :] + p[..., L.RIGHT_HIP, :])
    face = (p[..., L.NOSE, :] + p[..., L.LEFT_EYE, :] + p[..., L.RIGHT_EYE, :]) / 3.0 \
        - 0.5 * (p[..., L.LEFT_EAR, :] + p[..., L.RIGHT_EAR, :])
    return {"hips": (p[..., L.LEFT_HIP, :] - p[..., L.RIGHT_HIP, :], up),
            "chest": (p[..., L.LEFT_SHOULDER, :] - p[..., L.RIGHT_SHOULDER, :], up),
            "head": (p[..., L.LEFT_EAR, :] - p[..., L.RIGHT_EAR, :], face)}


def top_spine(skel: Skeleton) -> str:
    """The highest spine bone the avatar has (the one the shoulders turn)."""
    return [n for n in ("upperChest", "chest", "spine") if n in skel.index][0]


def rest_directions(skel: Skeleton) -> dict[str, np.ndarray]:
    """Each measured bone's rest direction: to its child joint, or for hands/feet from the wrist to
    the knuckles' midpoint / from the heel to the toe landmark (the solver's own hand and foot axes)."""
    out = {}
    m, r, ix = skel.markers, skel.rest, skel.index
    for b in LIMBS:
        side, part = ("left", b[4:]) if b.startswith("left") else ("right", b[5:])
        S = side.upper()
        if part in _CHILD:
            d = r[ix[side + _CHILD[part]]] - r[ix[b]]
        elif part == "Hand":
            d = 0.5 * (m[getattr(L, S + "_INDEX")] + m[getattr(L, S + "_PINKY")]) - r[ix[b]]
        else:
            d = m[getattr(L, S + "_FOOT_INDEX")] - m[getattr(L, S + "_HEEL")]
        out[b] = d / np.linalg.norm(d)
    return out


def hinge_axes(skel: Skeleton) -> dict[str, np.ndarray]:
    """Each lower bone's rest hinge axis, ⊥ both rest bone directions of its limb."""
    dirs, out = rest_directions(skel), {}
    for lo, h in HINGE.items():
        up = lo.replace("Lower", "Upper")
        h = np.asarray(h) - dirs[up] * (np.asarray(h) @ dirs[up])
        h = h - dirs[lo] * (h @ dirs[lo])
        out[lo] = h / np.linalg.norm(h)
    return out


# ----------------------------------------------------------------------- measures on one skeleton

def errors(skel: Skeleton, truth: np.ndarray, solved: np.ndarray) -> dict[str, np.ndarray]:
    """Per-frame errors in degrees of solved against true local rotations ``(N, B, 4)`` on the same
    skeleton: bone directions, hinge planes (flexion > 20°), facings."""
    zero = np.zeros(truth.shape[:-2] + (3,))
    rt, _ = forward_kinematics(skel, truth, zero)
    rs, _ = forward_kinematics(skel, solved, zero)
    ix = skel.index
    dirs = rest_directions(skel)
    out: dict[str, np.ndarray] = {}
    for b, d in dirs.items():
        out[b] = _deg_between(quat.rotate(rt[..., ix[b], :], d), quat.rotate(rs[..., ix[b], :], d))
    for side in ("left", "right"):
        for up, lo in (("UpperArm", "LowerArm"), ("UpperLeg", "LowerLeg")):
            u_t = quat.rotate(rt[..., ix[side + up], :], dirs[side + up])
            f_t = quat.rotate(rt[..., ix[side + lo], :], dirs[side + lo])
            u_s = quat.rotate(rs[..., ix[side + up], :], dirs[side + up])
            f_s = quat.rotate(rs[..., ix[side + lo], :], dirs[side + lo])
            flex = _deg_between(u_t, f_t)
            e = _deg_between(np.cross(u_t, f_t), np.cross(u_s, f_s))
            out[f"{side}{lo}.hinge"] = np.where(flex > 20, e, np.nan)
    top = top_spine(skel)
    for name, b in (("hips.facing", "hips"), ("chest.facing", top), ("head.facing", "head")):
        out[name] = _deg_between(quat.rotate(rt[..., ix[b], :], Z), quat.rotate(rs[..., ix[b], :], Z))
    return out


def summary(errs: dict[str, np.ndarray]) -> dict[str, tuple[float, float]]:
    return {k: (float(np.nanmedian(v)), float(np.nanpercentile(v, 95))) for k, v in errs.items()}


# ------------------------------------------------------------------------------------ motions

@dataclass
class Motion:
    """Landmarks of a moving person and what the avatar should do (the truth).

    t: ``(N,)`` seconds. rows: ``(N, 33, 5)`` MediaPipe world rows (clean).
    dirs: bone of :data:`LIMBS` → ``(N, 3)`` true world direction (upper/lower arm and leg: joint to
    joint; hand: wrist → mid(index, pinky); foot: heel → toe).
    frames: ``hips``, ``chest``, ``head``, ``leftHand``, … ``rightFoot`` → ``(N, 4)`` true world
    rotation from the VRM T-pose (facing +Z, palms down, feet flat).
    moves: avatar bone → ``(N, 4)`` true local rotation, whose frame-to-frame change tells a real
    fast turn from a flip.
    """

    name: str
    t: np.ndarray
    rows: np.ndarray
    dirs: dict[str, np.ndarray]
    frames: dict[str, np.ndarray]
    moves: dict[str, np.ndarray]


def _world(skel: Skeleton, local: np.ndarray) -> np.ndarray:
    rot, _ = forward_kinematics(skel, local, np.zeros(local.shape[:-2] + (3,)))
    return rot


def synth_motion(skel: Skeleton, *, key_every: float = 1.0, seconds: float = 20.0, fps: float = 30.0,
                 seed: int = 1) -> Motion:
    """``core.synth.random_motion`` on ``skel``: new random key poses every ``key_every`` s (1.0:
    smooth, 0.4: fast), landmarks from the skeleton's own markers."""
    t, truth = random_motion(skel, seconds, fps, np.random.default_rng(seed), key_every=key_every)
    rot, ix, d0 = _world(skel, truth), skel.index, rest_directions(skel)
    frames = {"hips": rot[:, 0], "chest": rot[:, ix[top_spine(skel)]], "head": rot[:, ix["head"]]}
    frames.update({b: rot[:, ix[b]] for b in ENDS})
    return Motion(f"synth/{key_every:g}s", t, with_visibility(pose_landmarks(skel, truth)),
                  {b: quat.rotate(rot[:, ix[b]], d0[b]) for b in LIMBS}, frames,
                  {b: truth[:, i] for b, i in ix.items()})


# --------------------------------------------------------------------------------------- mocap

@dataclass(frozen=True)
class _Rig:
    """How one BVH skeleton carries a person. Joint names with ``{s}`` take ``Left``/``Right``."""

    file: str
    step: int                  # keep every step-th frame (to 30 fps)
    shoulder: str
    elbow: str
    wrist: str
    hand_end: str              # a point further along the hand: its rest direction
    hip: str
    knee: str
    ankle: str
    toe: str                   # a point ahead of the ankle: the foot's rest heading
    chest: str                 # the spine joint that carries the shoulders
    truth_joint: dict          # avatar bone → mocap joint whose local rotation is the truth's motion


def _sided(d: dict[str, str]) -> dict[str, str]:
    """``{s}`` in keys → ``left``/``right``, in values → ``Left``/``Right`` (``{c}``: ``L``/``R``)."""
    out = {k: v for k, v in d.items() if "{s}" not in k}
    for k, v in d.items():
        if "{s}" in k:
            for s in ("left", "right"):
                out[k.format(s=s)] = v.format(s=s.capitalize(), c=s[0].upper())
    return out


RIGS = {
    # CMU subject 01 trial 01 (cgspeed conversion): 120 fps, T-pose rest facing +Z, +X its left.
    "cmu_01_01": _Rig("01_01.bvh", 4, "{s}Arm", "{s}ForeArm", "{s}Hand", "{c}Fingers", "{s}UpLeg", "{s}Leg",
                      "{s}Foot", "{s}ToeBase_end", "Spine1", _sided({
                          "hips": "Hips", "spine": "LowerBack", "chest": "Spine", "upperChest": "Spine1",
                          "neck": "Neck", "head": "Head", "{s}Shoulder": "{s}Shoulder", "{s}UpperArm": "{s}Arm",
                          "{s}LowerArm": "{s}ForeArm", "{s}Hand": "{s}Hand", "{s}UpperLeg": "{s}UpLeg",
                          "{s}LowerLeg": "{s}Leg", "{s}Foot": "{s}Foot", "{s}Toes": "{s}ToeBase"})),
    # bvhtoolbox's test clip: 30 fps, arms-down rest facing +Z, no fingers or toes (End Sites).
    "mocapbank": _Rig("test_mocapbank.bvh", 1, "{s}Shoulder", "{s}Elbow", "{s}Wrist", "{s}Wrist_end", "{s}Hip",
                      "{s}Knee", "{s}Ankle", "{s}Ankle_end", "Chest2", _sided({
                          "hips": "Hips", "spine": "Chest", "chest": "Chest2", "upperChest": "Chest2",
                          "neck": "Neck", "head": "Head", "{s}Shoulder": "{s}Collar", "{s}UpperArm": "{s}Shoulder",
                          "{s}LowerArm": "{s}Elbow", "{s}Hand": "{s}Wrist", "{s}UpperLeg": "{s}Hip",
                          "{s}LowerLeg": "{s}Knee", "{s}Foot": "{s}Ankle", "{s}Toes": "{s}Ankle"})),
}
MOCAP_CLIPS = tuple(RIGS)

#: The person-like marker model, in a segment's T-pose frame (metres; left side, x mirrored for the
#: right): BlazePose's index and pinky points on the knuckles, the thumb tip; the heel and the toe
#: tip on the sole 7 cm below the ankle, so a foot flat on the floor has a level heel → toe line.
HAND_POINTS = {"INDEX": (0.095, 0.0, 0.03), "PINKY": (0.08, 0.0, -0.032), "THUMB": (0.055, -0.01, 0.055)}
FOOT_POINTS = {"HEEL": (0.0, -0.07, -0.06), "FOOT_INDEX": (0.0, -0.07, 0.19)}
#: A person's leg (hip → knee → ankle), metres: sets the scale of the mocap's units.
LEG_LENGTH = 0.85


@dataclass
class MocapLandmarks:
    """A mocap clip as a BlazePose-watched person.

    t: ``(N,)`` seconds at 30 fps. points: ``(N, 33, 3)`` landmarks, VRM1 axes, origin mid-hip.
    rows: the same as MediaPipe world rows ``(N, 33, 5)``. segments: segment → ``(N, 4)`` world
    rotation from its T-pose frame (``leftHand`` … ``rightFoot``, and the mocap joints of the hips,
    chest and head from their rest). rest_points: ``(33, 3)`` the landmarks of the mocap's rest
    pose. local: mocap joint → ``(N, 4)`` local rotation. truth_joint: avatar bone → mocap joint.
    """

    name: str
    t: np.ndarray
    points: np.ndarray
    rows: np.ndarray
    segments: dict[str, np.ndarray]
    rest_points: np.ndarray
    local: dict[str, np.ndarray]
    truth_joint: dict[str, str]


def _place(rig: _Rig, j: dict[str, int], rot: np.ndarray, pos: np.ndarray, seg: dict[str, np.ndarray]
           ) -> np.ndarray:
    """``(N, 33, 3)`` landmarks from joint world rotations/positions and the segments' T frames."""
    pts = np.zeros(pos.shape[:-2] + (L.COUNT, 3))
    for s, S, sign in (("Left", "LEFT", 1.0), ("Right", "RIGHT", -1.0)):
        name = lambda k: getattr(rig, k).format(s=s, c=s[0])  # noqa: E731
        g = lambda k: getattr(L, f"{S}_{k}")  # noqa: E731
        for lm, joint in (("SHOULDER", "shoulder"), ("ELBOW", "elbow"), ("WRIST", "wrist"),
                          ("HIP", "hip"), ("KNEE", "knee"), ("ANKLE", "ankle")):
            pts[..., g(lm), :] = pos[..., j[name(joint)], :]
        for points, part, at in ((HAND_POINTS, "Hand", "wrist"), (FOOT_POINTS, "Foot", "ankle")):
            for k, off in points.items():
                o = np.array([sign * off[0], off[1], off[2]])
                pts[..., g(k), :] = pos[..., j[name(at)], :] + quat.rotate(seg[s.lower() + part], o)
    for k, off in HEAD_MARKERS.items():
        pts[..., k, :] = pos[..., j["Head"], :] + quat.rotate(rot[..., j["Head"], :], np.asarray(off))
    return pts - 0.5 * (pts[..., L.LEFT_HIP:L.LEFT_HIP + 1, :] + pts[..., L.RIGHT_HIP:L.RIGHT_HIP + 1, :])


@lru_cache(maxsize=None)
def mocap_landmarks(clip: str = "cmu_01_01") -> MocapLandmarks:
    """Landmarks of a mocap clip of :data:`RIGS` (from ``tests/fixtures/mocap``), scaled to a person
    with :data:`LEG_LENGTH` legs. Hands and feet carry :data:`HAND_POINTS` / :data:`FOOT_POINTS` in
    their T-pose frame: the mocap joint's rest frame turned (shortest arc) so that the hand lies
    along ±X, or (about +Y) so that the foot heads along +Z; the face is HEAD_MARKERS on the head."""
    from posebridge.protocols.bvh import read_bvh

    rig = RIGS[clip]
    bvh = read_bvh(FIXTURES / "mocap" / rig.file)
    j = {n: i for i, n in enumerate(bvh.names)}
    rot, pos = bvh.world()
    rot, pos = rot[::rig.step], pos[::rig.step]
    knee, ankle = rig.knee.format(s="Left"), rig.ankle.format(s="Left")
    scale = LEG_LENGTH / (np.linalg.norm(bvh.offsets[j[knee]]) + np.linalg.norm(bvh.offsets[j[ankle]]))
    pos = pos * scale
    rest = np.zeros((len(bvh.names), 3))                   # rest joint positions (file units)
    for i, p in enumerate(bvh.parents):
        rest[i] = bvh.offsets[i] + (rest[p] if p >= 0 else 0.0)
    seg, seg_rest = {}, {}
    for s, sign in (("Left", 1.0), ("Right", -1.0)):
        name = lambda k: getattr(rig, k).format(s=s, c=s[0])  # noqa: E731
        hand = quat.from_two_vectors(np.array([sign, 0.0, 0.0]), rest[j[name("hand_end")]] - rest[j[name("wrist")]])
        ahead = rest[j[name("toe")]] - rest[j[name("ankle")]]
        foot = quat.from_axis_angle(Y, np.arctan2(ahead[0], ahead[2]))
        for part, joint, a in (("Hand", "wrist", hand), ("Foot", "ankle", foot)):
            seg[s.lower() + part] = quat.mul(rot[:, j[name(joint)]], a)
            seg_rest[s.lower() + part] = a
    for key, joint in (("hips", "Hips"), ("chest", rig.chest), ("head", "Head")):
        seg[key] = rot[:, j[joint]]
    pts = _place(rig, j, rot, pos, seg)
    rest_pts = _place(rig, j, quat.identity((len(bvh.names),)), rest * scale, seg_rest)
    rows = np.ones(pts.shape[:-1] + (5,))
    rows[..., :3] = vrm1_to_mediapipe(pts)
    local = {n: bvh.rotations[::rig.step, i] for n, i in j.items()}
    return MocapLandmarks(clip, bvh.times[::rig.step], pts, rows, seg, rest_pts, local, rig.truth_joint)


def mocap_motion(skel: Skeleton, clip: str = "cmu_01_01") -> Motion:
    """A mocap clip as a :class:`Motion` for ``skel``.

    The hips, chest and head truths are rest-calibrated: the mocap joint's rotation from its rest,
    after the rotation the solver's own landmark frames give for the mocap's rest pose on this
    avatar (a person's rest lean, e.g. CMU's shoulders 8 cm behind the hips, is not the avatar's;
    what the landmarks cannot tell is a constant, not an error)."""
    m = mocap_landmarks(clip)
    p = m.points
    dirs = {}
    for b in LIMBS:
        side, S = ("left", "LEFT") if b.startswith("left") else ("right", "RIGHT")
        g = lambda k: p[:, getattr(L, f"{S}_{k}")]  # noqa: E731
        part = b[len(side):]
        dirs[b] = _unit({"UpperArm": g("ELBOW") - g("SHOULDER"), "LowerArm": g("WRIST") - g("ELBOW"),
                         "Hand": 0.5 * (g("INDEX") + g("PINKY")) - g("WRIST"),
                         "UpperLeg": g("KNEE") - g("HIP"), "LowerLeg": g("ANKLE") - g("KNEE"),
                         "Foot": g("FOOT_INDEX") - g("HEEL")}[part])
    frames = {b: m.segments[b] for b in ENDS}
    person, avatar = _torso_vectors(m.rest_points), _torso_vectors(skel.markers)
    for key in ("hips", "chest", "head"):
        calib = quat.from_matrix(_basis(*person[key]) @ _basis(*avatar[key]).T)
        frames[key] = quat.mul(m.segments[key], calib)
    moves = {b: m.local[jn] for b, jn in m.truth_joint.items() if b in skel.index}
    return Motion(clip, m.t, m.rows, dirs, frames, moves)


def motions(skel: Skeleton) -> list[Motion]:
    """Every motion source for ``skel``: smooth and fast random motion, the mocap clips."""
    return [synth_motion(skel, key_every=1.0), synth_motion(skel, key_every=0.4, seed=2)] + \
        [mocap_motion(skel, c) for c in MOCAP_CLIPS]


def skeletons() -> dict[str, Skeleton]:
    """The default skeleton and the fixture avatars', by name."""
    from posebridge.core.skeleton import default_skeleton
    from posebridge.protocols.vrm import load_avatar

    out = {"default": default_skeleton()}
    out.update({f: load_avatar(FIXTURES / "avatars" / f).skeleton for f in AVATAR_FILES})
    return out


# ------------------------------------------------------------------------------------- scoring

def solve(skel: Skeleton, t: np.ndarray, rows: np.ndarray, cfg: SolverConfig) -> np.ndarray:
    """``(N, B, 4)`` solved local rotations, one per frame (a fixed lag's held-back poses included)."""
    frames = [LandmarkFrame(float(t[i]), rows[i]) for i in range(len(t))]
    poses = solve_batch(frames, skel, cfg)          # the same as live, frame by frame (test_solver)
    assert len(poses) == len(frames), (len(poses), len(frames))
    return np.stack([p.rotations for p in poses])


def measure(skel: Skeleton, motion: Motion, solved: np.ndarray) -> dict[str, np.ndarray]:
    """Per-frame scores (degrees) of solved local rotations ``(N, B, 4)`` against ``motion``.

    Keys: ``dir.<bone>``, ``hinge.<lower bone>`` (NaN where the true flexion is ≤ 20°),
    ``purity.<lower bone>`` (how far the lower bone leaves its hinge plane: the swing of its local
    rotation not about the rest hinge axis; twist about the bone itself is free),
    ``facing.hips|chest|head`` (+Z), ``heading.hips|chest|head`` (the same seen from above: the
    pelvis's pitch and the spine's curve cannot be seen in BlazePose's points), ``up.<foot>`` (+Y), ``palm.<hand>`` (−Y), ``jitter.<bone>``
    (``|Δ²d_solved − Δ²d_true|`` of unit directions, as an angle; N − 2 values) and
    ``flip.<bone>`` (N − 1 booleans: the local rotation jumps > 30° while the truth moves < 10°).
    """
    ix = skel.index
    rot = _world(skel, solved)
    d0 = rest_directions(skel)
    dirs = {b: quat.rotate(rot[:, ix[b]], d0[b]) for b in LIMBS}
    out: dict[str, np.ndarray] = {}
    for b in LIMBS:
        out[f"dir.{b}"] = _deg_between(dirs[b], motion.dirs[b])
    hinge = hinge_axes(skel)
    for lo in LOWER:
        up = lo.replace("Lower", "Upper")
        flex = _deg_between(motion.dirs[up], motion.dirs[lo])
        e = _deg_between(np.cross(motion.dirs[up], motion.dirs[lo]), np.cross(dirs[up], dirs[lo]))
        out[f"hinge.{lo}"] = np.where(flex > 20.0, e, np.nan)
        f = quat.rotate(solved[:, ix[lo]], d0[lo])
        out[f"purity.{lo}"] = np.degrees(np.arcsin(np.clip(np.abs(f @ hinge[lo]), 0.0, 1.0)))
    flat = np.array([1.0, 0.0, 1.0])
    for key, bone in (("hips", "hips"), ("chest", top_spine(skel)), ("head", "head")):
        a, b = quat.rotate(rot[:, ix[bone]], Z), quat.rotate(motion.frames[key], Z)
        out[f"facing.{key}"] = _deg_between(a, b)
        out[f"heading.{key}"] = _deg_between(a * flat, b * flat)
    for b in ENDS:
        v = Y if b.endswith("Foot") else -Y
        out[("up." if b.endswith("Foot") else "palm.") + b] = \
            _deg_between(quat.rotate(rot[:, ix[b]], v), quat.rotate(motion.frames[b], v))
    for b in LIMBS:
        dd = lambda d: d[2:] - 2.0 * d[1:-1] + d[:-2]  # noqa: E731
        out[f"jitter.{b}"] = np.degrees(np.linalg.norm(dd(dirs[b]) - dd(motion.dirs[b]), axis=-1))
    for b, truth in motion.moves.items():
        q = solved[:, ix[b]]
        jump = np.degrees(quat.angle_between(q[:-1], q[1:]))
        moved = np.degrees(quat.angle_between(truth[:-1], truth[1:]))
        out[f"flip.{b}"] = (jump > 30.0) & (moved < 10.0)
    return out


def summarize(m: dict[str, np.ndarray]) -> dict[str, float]:
    """The figures of issue 11 from :func:`measure`'s output: per key its median and p95
    (``dir.<bone>.med``, ``jitter.<bone>.p95``, …); per group of bones (``dir.long``, ``dir.ends``,
    ``hinge``, ``purity``, ``up``, ``palm``, ``jitter.long``, ``jitter.ends``) the median and p95
    over all its bones' frames together and ``.worst``, the largest of its bones' medians; and
    ``flips`` (frames, all bones)."""
    s: dict[str, float] = {}
    for k, v in m.items():
        if k.startswith("flip."):
            continue
        s[f"{k}.med"] = float(np.nanmedian(v))
        s[f"{k}.p95"] = float(np.nanpercentile(v, 95))
    groups = {"dir.long": [f"dir.{b}" for b in LONG_BONES], "dir.ends": [f"dir.{b}" for b in ENDS],
              "hinge": [f"hinge.{b}" for b in LOWER], "purity": [f"purity.{b}" for b in LOWER],
              "up": ["up.leftFoot", "up.rightFoot"], "palm": ["palm.leftHand", "palm.rightHand"],
              "jitter.long": [f"jitter.{b}" for b in LONG_BONES], "jitter.ends": [f"jitter.{b}" for b in ENDS]}
    for g, keys in groups.items():
        pooled = np.concatenate([m[k] for k in keys])
        s[f"{g}.med"], s[f"{g}.p95"] = float(np.nanmedian(pooled)), float(np.nanpercentile(pooled, 95))
        s[f"{g}.worst"] = max(s[f"{k}.med"] for k in keys)
    s["flips"] = float(sum(int(v.sum()) for k, v in m.items() if k.startswith("flip.")))
    return s


def flip_frames(m: dict[str, np.ndarray]) -> list[tuple[str, int]]:
    """``(bone, frame)`` of every flip in :func:`measure`'s output (frame = the one jumped to)."""
    return [(k[5:], int(i) + 1) for k, v in m.items() if k.startswith("flip.") for i in np.flatnonzero(v)]

"""Ground truth for the avatar in the world (issue 17): mocap seen through a pinhole camera we place.

A :class:`Scene` is a mocap clip's landmarks in the mocap's own world (VRM1 axes: metres, +Y up from
the floor, the person starts facing +Z), from ``solver_eval``'s person-like marker model plus the
BVH's hips trajectory. :func:`observe` puts a camera ``distance`` metres in front of the clip (on
+Z, looking toward −Z), ``height`` metres up, pitched down by ``pitch_deg``, with a horizontal field
of view ``fov_deg`` and a 16:9 frame, and returns what BlazePose would report: world rows (camera
axes, origin at the mid-hip) and image rows, each with MediaPipe-level noise (``solver_eval.NOISE_STD``
per axis, independent draws for the image, projected). For this camera the levelled camera frame
read as VRM1 (``(x, −y, −z)``) is the mocap world's axes, so solved hips positions and rotations
compare with the mocap's directly.

Measures (:func:`measure`): ``up`` (the whole-body lean: the solved hips bone's up axis against the
mocap pelvis's, degrees), ``tilt`` (the levelling left over: the true up in the camera frame against
the solver's estimate, degrees), ``root`` (horizontal error of the hips' track after removing the
first frame's offset, person metres) and ``drift`` (the same error's change from the first second to
the last), ``slide`` (how far a solved heel/toe moves during a true contact from where the contact
began, metres) and ``sink`` (how far solved heels/toes go below the floor).
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from posebridge.core import landmarks as L
from posebridge.core import quat
from posebridge.core.camera import project
from posebridge.core.landmarks import LandmarkFrame
from posebridge.core.skeleton import Skeleton, forward_kinematics, landmarks_from_world
from posebridge.core.solver import F_LEG_CHAIN, Solver, SolverConfig
from posebridge.protocols.landmarks_file import LandmarkHeader, LandmarkJournal
from solver_eval import FIXTURES, LEG_LENGTH, NOISE_STD, RIGS, _basis, _torso_vectors, mocap_landmarks

SOLES = (L.LEFT_HEEL, L.LEFT_FOOT_INDEX, L.RIGHT_HEEL, L.RIGHT_FOOT_INDEX)
Y = np.array([0.0, 1.0, 0.0])
ASPECT = 16.0 / 9.0
#: True contact (issue 17): a heel or toe within 3 cm of the floor and slower than 0.3 m/s.
CONTACT_HEIGHT, CONTACT_SPEED = 0.03, 0.3


@dataclass
class Scene:
    """t ``(N,)`` s; points ``(N, 33, 3)`` landmarks in the mocap world (floor at y = 0);
    hips ``(N, 3)`` the mid-hip; contact ``(N, 4)`` the true contacts of :data:`SOLES`."""

    name: str
    t: np.ndarray
    points: np.ndarray
    hips: np.ndarray
    contact: np.ndarray


#: The clips :func:`scene` knows: the mocap of ``solver_eval.RIGS`` (CMU 01_01 walks, mocapbank
#: crouches), the synthetic boxing clip (tests/world_boxing.py) and dance clip (tests/world_dance.py).
CLIPS = ("cmu_01_01", "mocapbank", "boxing", "dance")


@lru_cache(maxsize=None)
def scene(clip: str = "cmu_01_01") -> Scene:
    """A clip of :data:`CLIPS` placed in its world, its floor at y = 0 (the 2nd percentile of the
    soles' heights)."""
    if clip == "boxing":
        from world_boxing import boxing_points
        t, pts, hips = boxing_points()
        return _grounded(clip, t, pts, hips)
    if clip == "dance":
        from world_dance import dance_points
        t, pts, hips = dance_points()
        return _grounded(clip, t, pts, hips)
    from posebridge.protocols.bvh import read_bvh

    m = mocap_landmarks(clip)
    rig = RIGS[clip]
    bvh = read_bvh(FIXTURES / "mocap" / rig.file)
    j = {n: i for i, n in enumerate(bvh.names)}
    _, pos = bvh.world()
    pos = pos[::rig.step]
    knee, ankle = rig.knee.format(s="Left"), rig.ankle.format(s="Left")
    scale = LEG_LENGTH / (np.linalg.norm(bvh.offsets[j[knee]]) + np.linalg.norm(bvh.offsets[j[ankle]]))
    hips = 0.5 * (pos[:, j[rig.hip.format(s="Left")]] + pos[:, j[rig.hip.format(s="Right")]]) * scale
    return _grounded(clip, m.t, m.points + hips[:, None, :], hips)


def resampled(sc: Scene, fps: float) -> Scene:
    """The scene at another frame rate (the landmarks and the hips linearly interpolated; the
    true contacts judged again at the new rate)."""
    t = np.arange(0.0, sc.t[-1] - sc.t[0] + 1e-9, 1.0 / fps) + sc.t[0]

    def at(a: np.ndarray) -> np.ndarray:
        flat = a.reshape(len(sc.t), -1)
        return np.stack([np.interp(t, sc.t, flat[:, i]) for i in range(flat.shape[1])], 1).reshape((len(t),) + a.shape[1:])
    return _grounded(f"{sc.name}@{fps:g}", t, at(sc.points), at(sc.hips))


def _grounded(clip: str, t: np.ndarray, pts: np.ndarray, hips: np.ndarray) -> Scene:
    """The scene with its floor moved to y = 0 and the true contacts of :data:`SOLES`."""
    pts = pts.copy()
    floor = np.percentile(pts[:, SOLES, 1], 2)
    pts[..., 1] -= floor
    hips = hips - np.array([0.0, floor, 0.0])
    sole = pts[:, SOLES]
    speed = np.linalg.norm(np.gradient(sole, axis=0), axis=-1) / np.gradient(t)[:, None]
    contact = (sole[..., 1] < CONTACT_HEIGHT) & (speed < CONTACT_SPEED)
    return Scene(clip, t, pts, hips, contact)


@dataclass(frozen=True)
class Camera:
    """Where the camera stands (metres, degrees): ``distance`` in front of the clip's nearest hips
    position, ``height`` above the floor, pitched down by ``pitch_deg``."""

    height: float = 1.0
    distance: float = 2.5
    pitch_deg: float = 20.0
    fov_deg: float = 60.0
    aspect: float = ASPECT
    roll_deg: float = 0.0       # clockwise as the camera sees it (the image's right side lower)

    def axes(self) -> np.ndarray:
        """``(3, 3)`` rows: the camera's right, down and forward axes in the world."""
        p, r = np.radians(self.pitch_deg), np.radians(self.roll_deg)
        fwd = np.array([0.0, -np.sin(p), -np.cos(p)])
        right = np.array([1.0, 0.0, 0.0])
        down = np.cross(fwd, right)
        return np.stack((np.cos(r) * right - np.sin(r) * down, np.sin(r) * right + np.cos(r) * down, fwd))


@dataclass
class Seen:
    """What BlazePose reports: world ``(N, 33, 5)`` and image ``(N, 33, 3)`` rows; the true up
    vector in the camera frame; the camera."""

    world: np.ndarray
    image: np.ndarray
    up: np.ndarray
    camera: Camera

    def frames(self, t: np.ndarray) -> list[LandmarkFrame]:
        return [LandmarkFrame(float(t[i]), self.world[i], self.image[i]) for i in range(len(t))]


def observe(sc: Scene, cam: Camera, seed: int = 0, noise: bool = True) -> Seen:
    R = cam.axes()
    centre = np.array([np.mean(sc.hips[:, 0]), cam.height, np.max(sc.hips[:, 2]) + cam.distance])
    rng = np.random.default_rng(seed)
    sd = NOISE_STD[:, None] if noise else np.zeros((L.COUNT, 1))
    rel = (sc.points - sc.hips[:, None, :]) @ R.T
    world = np.ones(rel.shape[:-1] + (5,))
    world[..., :3] = rel + rng.normal(0.0, 1.0, rel.shape) * sd
    cam_pts = (sc.points - centre) @ R.T + rng.normal(0.0, 1.0, rel.shape) * sd
    image = np.zeros(rel.shape)
    image[..., :2] = project(cam_pts, cam.fov_deg, cam.aspect)
    return Seen(world, image, R @ Y, cam)


def write_walk(path, pitch_deg: float = 20.0):
    """CMU 01_01 seen by a camera 1 m up, pitched ``pitch_deg`` down (60°, 16:9, MediaPipe-level
    noise), written to ``path`` as a landmark file with image rows at 30 fps; returns the scene."""
    sc = scene("cmu_01_01")
    seen = observe(sc, Camera(pitch_deg=pitch_deg))
    with LandmarkJournal(path, LandmarkHeader(fps=30.0, source="synthetic walk")) as j:
        for f in seen.frames(sc.t):
            j.write(f)
    return sc


def solve(skel: Skeleton, sc: Scene, seen: Seen, cfg: SolverConfig, live: bool = False
          ) -> tuple[np.ndarray, np.ndarray, list[dict]]:
    """``(local (N, B, 4), hips (N, 3), tilt per frame)``: frame by frame through ``Solver.solve``
    (``live``, every frame's tilt estimate recorded) or through the batch path."""
    s = Solver(skel, cfg)
    frames = seen.frames(sc.t)
    if not live:
        local, hips, _ = s.solve_rows(sc.t, seen.world, None, seen.image)
        return local, hips, [s.tilt] * len(sc.t)
    poses, tilts = [], []
    for f in frames:
        p = s.solve(f)
        tilts.append(s.tilt)
        if p is not None:
            poses.append(p)
    poses += s.flush()
    return np.stack([p.rotations for p in poses]), np.stack([p.hips_position for p in poses]), tilts


def person_leg(sc: Scene) -> float:
    """The person's hip → knee → ankle length, both legs' mean (metres)."""
    p = sc.points[0]
    return float(np.mean([np.linalg.norm(p[k] - p[h]) + np.linalg.norm(p[a] - p[k]) for h, k, a in
                          ((L.LEFT_HIP, L.LEFT_KNEE, L.LEFT_ANKLE), (L.RIGHT_HIP, L.RIGHT_KNEE, L.RIGHT_ANKLE))]))


def _deg(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    a = a / np.linalg.norm(a, axis=-1, keepdims=True)
    b = b / np.linalg.norm(b, axis=-1, keepdims=True)
    return np.degrees(np.arccos(np.clip(np.sum(a * b, -1), -1.0, 1.0)))


def up_of(pitch_deg: float, roll_deg: float) -> np.ndarray:
    from posebridge.core.tilt import up_from_pitch_roll
    return up_from_pitch_roll(pitch_deg, roll_deg)


def measure(skel: Skeleton, sc: Scene, seen: Seen, local: np.ndarray, hips: np.ndarray, tilts: list[dict]
            ) -> dict[str, np.ndarray]:
    """Per-frame errors (see the module's docstring); lengths in the person's metres."""
    ix = skel.index
    # The whole body's lean: the solver's hips basis (hip line, mid-hip → mid-shoulder) applied to
    # the avatar's up, against the same construction on the true landmarks.
    rest = _basis(*_torso_vectors(skel.markers)["hips"])
    true_b = _basis(*_torso_vectors(sc.points)["hips"]) @ rest.T
    out = {"up": _deg(quat.rotate(local[:, ix["hips"]], Y), true_b @ Y)}
    est = np.stack([up_of(d["pitch_deg"], d["roll_deg"]) for d in tilts])
    out["tilt"] = _deg(est, np.broadcast_to(seen.up, est.shape))
    scale = Solver(skel, SolverConfig(smoothing="off"))._rig.rf[F_LEG_CHAIN] / person_leg(sc)
    track = (hips - hips[0]) / scale
    true = sc.hips - sc.hips[0]
    err = np.linalg.norm((track - true)[:, [0, 2]], axis=-1)
    out["root"] = err
    n = max(1, int(round(1.0 / np.median(np.diff(sc.t)))))
    d = (track - true)[:, [0, 2]]
    out["drift"] = np.array([np.linalg.norm(np.median(d[-n:], axis=0) - np.median(d[:n], axis=0))])
    feet = solved_soles(skel, local, hips) / scale
    slide = [d for _, _, d in contact_slides(sc, feet)]
    out["slide"] = np.concatenate(slide) if slide else np.zeros(1)
    floor = skel.markers[list(SOLES), 1].mean() / scale     # the rest soles' height: the avatar's floor
    out["sink"] = np.maximum(0.0, floor - feet[..., 1]).ravel()
    return out


def solved_soles(skel: Skeleton, local: np.ndarray, hips: np.ndarray) -> np.ndarray:
    """``(N, 4, 3)``: the solved heels and toes (:data:`SOLES`) in the avatar's world (metres)."""
    rot, pos = forward_kinematics(skel, local, hips)
    return landmarks_from_world(skel, rot, pos)[:, SOLES]


def contact_slides(sc: Scene, feet: np.ndarray) -> list[tuple[int, int, np.ndarray]]:
    """Each true contact of the scene: ``(sole point j of SOLES, first frame, how far the solved
    point ``feet[:, j]`` moved across the floor from where it was on that frame, per frame)``."""
    out = []
    for j in range(4):
        c = sc.contact[:, j]
        for s0 in np.flatnonzero(c & ~np.concatenate(([False], c[:-1]))):
            e = s0
            while e + 1 < len(c) and c[e + 1]:
                e += 1
            seg = feet[s0:e + 1, j]
            out.append((j, int(s0), np.linalg.norm((seg - seg[0])[:, [0, 2]], axis=-1)))
    return out


def summary(m: dict[str, np.ndarray]) -> dict[str, float]:
    return {"up.med": float(np.median(m["up"])), "tilt.med": float(np.median(m["tilt"])),
            "tilt.end": float(m["tilt"][-1]), "root.med": float(np.median(m["root"])),
            "drift": float(m["drift"][0]), "slide.med": float(np.median(m["slide"])),
            "slide.p95": float(np.percentile(m["slide"], 95)), "sink.max": float(np.max(m["sink"]))}

"""VRMA writer (issue 4): the Khronos validator, pixiv's three-vrm-animation in Node, and the
VRMC_vrm_animation 1.0 rules, against poses built directly (independent of the solver).

Setup: `npm install` at the repo root (three, @pixiv/three-vrm, @pixiv/three-vrm-animation,
gltf-validator); Node 20.
"""
from __future__ import annotations

import json

import numpy as np
import pytest

from anim_helpers import (FINGER_BONES, FIXTURES, VRM0_AVATAR, VRM1_AVATAR, angle_deg, assert_valid, node,
                          validate)
from posebridge.avatars import DEFAULT_AVATAR
from posebridge.core.synth_poses import synthetic_poses
from posebridge.core import quat
from posebridge.core.bones import REQUIRED
from posebridge.core.frames import vrm0_to_vrm1_position, vrm0_to_vrm1_rotation
from posebridge.core.pose import Pose
from posebridge.core.skeleton import default_skeleton
from posebridge.protocols import FormatError
from posebridge.protocols.glb import parse_glb, read_glb
from posebridge.protocols.tracks import hips_tolerance_m, reduce_keys
from posebridge.protocols.vrm import load_avatar
from posebridge.protocols.vrma import build_vrma, write_vrma

SK = default_skeleton()


def _times(n: int = 75, fps: float = 30.0, seed: int = 3) -> np.ndarray:
    """Live-like timestamps: 30 fps with ±4 ms jitter, starting at 0."""
    rng = np.random.default_rng(seed)
    t = np.arange(n) / fps + rng.uniform(-0.004, 0.004, n)
    t[0] = 0.0
    return np.sort(t)


def _poses(skel=SK, seed: int = 1, n: int = 75) -> list[Pose]:
    poses = synthetic_poses(skel, _times(n), seed=seed, max_deg=60.0)
    # Flip the sign of some input quaternions: the file must still be sign-continuous.
    for i in range(0, n, 7):
        poses[i].rotations = -poses[i].rotations
    return poses


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    d = tmp_path_factory.mktemp("vrma")
    poses = _poses()
    out = {"poses": poses}
    for name, kw in {"plain": {}, "fps24": {"fps": 24.0}, "reduced": {"tolerance_deg": 1.0}}.items():
        out[name] = d / f"{name}.vrma"
        write_vrma(out[name], poses, SK, **kw)
    robot = load_avatar(VRM1_AVATAR)
    out["robot_poses"] = _poses(robot.skeleton, seed=2)
    out["robot"] = d / "robot_skeleton.vrma"
    write_vrma(out["robot"], out["robot_poses"], robot.skeleton)
    return out


def _tracks(path):
    g = read_glb(path)
    a = g.json["animations"][0]
    nodes = g.json["nodes"]
    out = {}
    for ch in a["channels"]:
        s = a["samplers"][ch["sampler"]]
        out[(nodes[ch["target"]["node"]]["name"], ch["target"]["path"])] = (g.accessor(s["input"]), g.accessor(s["output"]), s)
    return g, out


def test_khronos_validator_reports_no_errors(files):
    assert_valid(validate(files["plain"], files["fps24"], files["reduced"], files["robot"]))


def test_file_follows_vrmc_vrm_animation(files):
    g, tracks = _tracks(files["plain"])
    js = g.json
    ext = js["extensions"]["VRMC_vrm_animation"]
    assert "VRMC_vrm_animation" in js["extensionsUsed"] and ext["specVersion"] == "1.0"
    hb = ext["humanoid"]["humanBones"]
    assert set(hb) == set(SK.names) and set(REQUIRED) <= set(hb)
    assert "leftEye" not in hb and "rightEye" not in hb
    nodes = js["nodes"]
    assert all("rotation" not in n and "scale" not in n and "matrix" not in n for n in nodes)
    # Rest pose: FK of the nodes' translations = the VRM T-pose of the skeleton (feet near y = 0,
    # hips above it, arms along ±X, facing +Z: toes ahead of the ankles).
    idx = {n: hb[n]["node"] for n in hb}
    world = {}
    def place(i, base):
        world[i] = base + np.asarray(nodes[i].get("translation", [0, 0, 0]))
        for c in nodes[i].get("children", []):
            place(c, world[i])
    for r in js["scenes"][js["scene"]]["nodes"]:
        place(r, np.zeros(3))
    for n in SK.names:
        np.testing.assert_allclose(world[idx[n]], SK.rest[SK.index[n]], atol=1e-9)
    assert world[idx["hips"]][1] > 0.5
    assert min(p[1] for p in world.values()) >= 0 and world[idx["leftToes"]][1] < 0.05
    assert world[idx["leftToes"]][2] > world[idx["leftFoot"]][2]
    assert world[idx["leftHand"]][0] > world[idx["leftUpperArm"]][0] > 0  # +X = avatar's left
    # One animation: a rotation channel per bone and one hips translation, all LINEAR.
    assert len(js["animations"]) == 1
    assert {k for k in tracks if k[1] == "rotation"} == {(n, "rotation") for n in SK.names}
    assert [k for k in tracks if k[1] == "translation"] == [("hips", "translation")]
    src = np.array([p.t for p in files["poses"]])
    for (name, path), (t, v, s) in tracks.items():
        assert s["interpolation"] == "LINEAR"
        assert np.all(np.diff(t) > 0)
        np.testing.assert_allclose(t, src, atol=1e-6)  # the source's own timestamps
        if path == "rotation":
            np.testing.assert_allclose(np.linalg.norm(v, axis=1), 1.0, atol=1e-6)
            assert np.all(np.sum(v[1:] * v[:-1], axis=1) >= 0), f"{name}: sign flips between keys"
            np.testing.assert_array_less(angle_deg(v, np.stack([p.rotation(name) for p in files["poses"]])), 1e-3)
        else:
            np.testing.assert_allclose(v, np.stack([p.hips_position for p in files["poses"]]), atol=1e-6)


def _sample(vrma, avatar, times):
    r = node("sample_vrma.mjs", vrma, avatar, "--times", json.dumps([float(t) for t in times]))
    assert "error" not in r, r
    assert r["warnings"] == [], r["warnings"]  # loads and builds the clip with no warnings
    return r


@pytest.mark.parametrize("avatar", [VRM1_AVATAR, VRM0_AVATAR, DEFAULT_AVATAR], ids=["vrm1", "vrm0", "mannequin"])
@pytest.mark.parametrize("which", ["plain", "robot"])
def test_three_vrm_animation_plays_the_poses(files, avatar, which):
    """three-vrm-animation's normalized bones at every key = the Pose's rotations within 0.5°."""
    poses = files["poses" if which == "plain" else "robot_poses"]
    times = np.array([p.t for p in poses], dtype=np.float32)
    r = _sample(files[which], avatar, times)
    vrm0 = r["metaVersion"] == "0"
    assert vrm0 == (avatar == VRM0_AVATAR)
    compared = 0
    for name in poses[0].bones:
        if name not in r["bones"]:
            continue
        got = np.array(r["bones"][name])
        if vrm0:
            got = vrm0_to_vrm1_rotation(got)
        want = np.stack([p.rotation(name) for p in poses])
        err = angle_deg(got, want)
        assert err.max() < 0.5, f"{name}: {err.max():.3f}° off"
        compared += 1
    assert compared >= 17
    hips = np.array(r["hips"]) / r["hipsScale"]  # three-vrm-animation scales hips by the avatar's height
    if vrm0:
        hips = vrm0_to_vrm1_position(hips)
    np.testing.assert_allclose(hips, np.stack([p.hips_position for p in poses]), atol=2e-4)


def _curled_hands(skel, n: int = 45, seed: int = 15) -> list[Pose]:
    """Poses whose 30 finger bones curl and spread as hands do (each finger joint about its own
    axis, up to 90°, the thumb's base about all three), the body turned too."""
    poses = synthetic_poses(skel, _times(n, seed=seed), seed=seed, max_deg=30.0)
    rng = np.random.default_rng(seed)
    for p in poses:
        for name in FINGER_BONES:
            curl = np.radians(rng.uniform(0, 90)) * (1 if name.startswith("left") else -1)
            q = quat.from_axis_angle(np.array([0.0, 0.0, 1.0]), curl)
            if "Thumb" in name or name.endswith("Proximal"):
                spread = quat.from_axis_angle(np.array([0.0, 1.0, 0.0]), np.radians(rng.uniform(-20, 20)))
                q = quat.mul(spread, q)
            if "ThumbMetacarpal" in name:
                q = quat.mul(quat.from_axis_angle(np.array([1.0, 0.0, 0.0]), np.radians(rng.uniform(-30, 30))), q)
            p.rotations[skel.index[name]] = q
    return poses


@pytest.mark.parametrize("avatar", [VRM1_AVATAR, VRM0_AVATAR], ids=["vrm1", "vrm0"])
def test_finger_tracks_play_back_within_half_a_degree(tmp_path, avatar):
    """A .vrma of a skeleton with fingers has a rotation track for each of the 30 finger bones, the
    validator finds nothing, and three-vrm-animation plays every finger within 0.5° of the poses on
    a VRM 1.0 and a VRM 0.x avatar with full finger rigs."""
    skel = load_avatar(avatar).skeleton
    assert set(FINGER_BONES) <= set(skel.names), "the avatar's skeleton carries its 30 finger bones"
    poses = _curled_hands(skel)
    path = tmp_path / "hands.vrma"
    write_vrma(path, poses, skel)
    assert_valid(validate(path))
    _, tracks = _tracks(path)
    assert {(n, "rotation") for n in FINGER_BONES} <= set(tracks)
    r = _sample(path, avatar, np.array([p.t for p in poses], dtype=np.float32))
    vrm0 = r["metaVersion"] == "0"
    assert vrm0 == (avatar == VRM0_AVATAR)
    worst = 0.0
    for name in FINGER_BONES:
        got = np.array(r["bones"][name])
        if vrm0:
            got = vrm0_to_vrm1_rotation(got)
        err = angle_deg(got, np.stack([p.rotation(name) for p in poses]))
        worst = max(worst, float(err.max()))
        assert err.max() < 0.5, f"{name}: {err.max():.3f}° off"
    # (the poses really bend the fingers: a track left at rest would be tens of degrees off)
    assert min(float(angle_deg(np.stack([p.rotation(n) for p in poses]), quat.IDENTITY).max())
               for n in FINGER_BONES) > 45
    print(f"{avatar.name}: 30 finger tracks, worst {worst:.4f}°")


def test_resampled_at_fps_interpolates_the_source(files):
    poses = files["poses"]
    _, tracks = _tracks(files["fps24"])
    t, _, _ = tracks[("leftUpperArm", "rotation")]
    np.testing.assert_allclose(t, np.arange(len(t)) / 24.0, atol=1e-5)
    assert t[-1] <= poses[-1].t + 1e-6 and t[-1] > poses[-1].t - 1 / 24
    r = _sample(files["fps24"], VRM1_AVATAR, t)
    src_t = np.array([p.t for p in poses])
    for name in ("leftUpperArm", "rightLowerLeg", "head", "hips"):
        src = quat.make_continuous(np.stack([p.rotation(name) for p in poses]))
        k = np.clip(np.searchsorted(src_t, t, side="right") - 1, 0, len(src_t) - 2)
        u = np.clip((t - src_t[k]) / (src_t[k + 1] - src_t[k]), 0, 1)
        want = quat.slerp(src[k], src[k + 1], u)
        assert angle_deg(np.array(r["bones"][name]), want).max() < 0.5


def test_keyframe_reduction_stays_within_its_bound(files):
    poses = files["poses"]
    _, full = _tracks(files["plain"])
    _, red = _tracks(files["reduced"])
    n_full = sum(len(v[0]) for v in full.values())
    n_red = sum(len(v[0]) for v in red.values())
    assert n_red < 0.6 * n_full, (n_red, n_full)
    # Played by three-vrm-animation at every ORIGINAL time: within the 1° bound of the source.
    times = np.array([p.t for p in poses], dtype=np.float32)
    r = _sample(files["reduced"], VRM1_AVATAR, times)
    worst = max(angle_deg(np.array(r["bones"][n]), np.stack([p.rotation(n) for p in poses])).max()
                for n in SK.names if n in r["bones"])
    assert worst <= 1.0 + 0.01, worst
    hips = np.array(r["hips"]) / r["hipsScale"]
    err = np.linalg.norm(hips - np.stack([p.hips_position for p in poses]), axis=1).max()
    assert err <= hips_tolerance_m(SK, 1.0) + 2e-4


def test_reduce_keys_is_tight_and_exact_on_lines():
    t = np.linspace(0, 1, 101)
    # A constant-speed turn is exactly linear: only the end keys survive.
    q = quat.from_axis_angle(np.array([0, 0, 1.0]), t * np.radians(80))
    assert list(reduce_keys(t, q, np.radians(0.01), rotation=True)) == [0, 100]
    # A kink in a polyline: kept exactly at the corner.
    p = np.stack((t, np.minimum(t, 0.3)), axis=1)
    assert list(reduce_keys(t, p, 1e-9, rotation=False)) == [0, 30, 100]


def test_three_vrm_known_fact_on_the_idle_loop():
    """Harness check against a published fact: three-vrm plays three-vrm_idle_loop.vrma's middle key
    (t = 5.208 s) as leftUpperArm (−0.0109, −0.0189, −0.6173, 0.7864) on VRM 1.0 and
    (0.0109, −0.0189, 0.6173, 0.7864) on VRM 0.x."""
    vrma = FIXTURES / "vrma" / "three-vrm_idle_loop.vrma"
    r1 = _sample(vrma, VRM1_AVATAR, [5.208375])
    r0 = _sample(vrma, VRM0_AVATAR, [5.208375])
    np.testing.assert_allclose(r1["bones"]["leftUpperArm"][0], [-0.0109, -0.0189, -0.6173, 0.7864], atol=1e-4)
    np.testing.assert_allclose(r0["bones"]["leftUpperArm"][0], [0.0109, -0.0189, 0.6173, 0.7864], atol=1e-4)


def test_bad_input_is_one_clear_error(tmp_path):
    with pytest.raises(FormatError, match="empty"):
        build_vrma([], SK)
    p = _poses(n=5)
    p[2].rotations = p[2].rotations * np.nan
    with pytest.raises(FormatError, match="NaN"):
        build_vrma(p, SK)
    with pytest.raises(FormatError, match="fps"):
        build_vrma(_poses(n=5), SK, fps=-1)
    with pytest.raises(FormatError, match="tolerance"):
        build_vrma(_poses(n=5), SK, tolerance_deg=-2)
    p = _poses(n=5)
    p[1].rotations = p[1].rotations[:3]
    with pytest.raises(FormatError, match="pose 1"):
        build_vrma(p, SK)
    p = _poses(n=5)
    p[3].rotations[2] = 0.0
    with pytest.raises(FormatError, match="zero-length"):
        build_vrma(p, SK)


def test_write_is_atomic_and_handles_duplicate_times(tmp_path):
    out = tmp_path / "a.vrma"
    out.write_bytes(b"old")
    poses = _poses(n=10)
    poses[5].t = poses[4].t  # a repeated timestamp: dropped, glTF needs increasing times
    write_vrma(out, poses, SK)
    assert [p.name for p in tmp_path.iterdir()] == ["a.vrma"]
    g = parse_glb(out.read_bytes())
    t = g.accessor(g.json["animations"][0]["samplers"][0]["input"])
    assert len(t) == 9 and np.all(np.diff(t) > 0)

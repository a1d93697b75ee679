"""Baked VRM writer (issue 4): the avatar's own file plus one glTF animation on its bone nodes,
checked with the Khronos validator and three-vrm in Node on VRM 1.0 and VRM 0.x models.

Setup: `npm install` at the repo root; Node 20.
"""
from __future__ import annotations

import json

import numpy as np
import pytest

from anim_helpers import (FINGER_BONES, VRM0_AVATAR, VRM0_MINIMAL, VRM1_AVATAR, angle_deg, assert_valid, node,
                          validate)
from posebridge.avatars import DEFAULT_AVATAR
from posebridge.core.synth_poses import synthetic_poses
from posebridge.core.frames import vrm0_to_vrm1_position, vrm0_to_vrm1_rotation
from posebridge.protocols import FormatError
from posebridge.protocols.glb import read_glb
from posebridge.protocols.vrm import load_avatar
from posebridge.protocols.vrm_bake import ANIMATION_NAME, write_baked_vrm

AVATARS = {"vrm1_robot": VRM1_AVATAR, "vrm0_univrm": VRM0_AVATAR, "vrm0_minimal": VRM0_MINIMAL,
           "mannequin": DEFAULT_AVATAR}
VRM0_WARNING = ("INVALID_EXTENSION_NAME_FORMAT",)


@pytest.fixture(scope="module")
def baked(tmp_path_factory):
    d = tmp_path_factory.mktemp("baked")
    out = {}
    for key, src in AVATARS.items():
        if not src.exists():
            continue
        av = load_avatar(src)
        times = np.arange(60) / 30.0
        poses = synthetic_poses(av.skeleton, times, seed=len(key), max_deg=60.0)
        path = d / f"{key}.vrm"
        write_baked_vrm(path, av, poses)
        out[key] = (av, poses, path)
    return out


def test_khronos_validator_reports_no_errors(baked):
    report = validate(*[p for _, _, p in baked.values()])
    assert_valid(report, allow_warnings=VRM0_WARNING)
    # Nothing new compared with the input files (the VRM 0.x name warning is theirs too).
    src = validate(*[a.path for a, _, _ in baked.values()])
    for (av, _, p) in baked.values():
        assert report[str(p)]["warnings"] == src[av.path]["warnings"]


@pytest.mark.parametrize("key", list(AVATARS))
def test_three_vrm_plays_back_the_normalized_pose(baked, key):
    if key not in baked:
        pytest.skip(f"{AVATARS[key]} not built")
    av, poses, path = baked[key]
    times = np.array([p.t for p in poses], dtype=np.float32)
    r = node("sample_baked.mjs", path, "--times", json.dumps(times.tolist()))
    assert "error" not in r, r
    orig = node("sample_baked.mjs", av.path, "--animation", "none")
    assert set(r["warnings"]) <= set(orig["warnings"]), "baking added load warnings"
    assert r["animations"][-1] == ANIMATION_NAME
    vrm0 = av.version == 0
    assert r["metaVersion"] == ("0" if vrm0 else "1")
    for name in av.skeleton.names:
        got = np.array(r["bones"][name])
        if vrm0:
            got = vrm0_to_vrm1_rotation(got)
        err = angle_deg(got, np.stack([p.rotation(name) for p in poses]))
        assert err.max() < 0.5, f"{key} {name}: {err.max():.3f}° off"
    hips = np.array(r["hipsWorld"])
    if vrm0:
        hips = vrm0_to_vrm1_position(hips)
    np.testing.assert_allclose(hips, np.stack([p.hips_position for p in poses]), atol=1e-4)


@pytest.mark.parametrize("key", ["vrm1_robot", "vrm0_univrm"])
def test_the_baked_animation_moves_the_avatars_own_finger_nodes(baked, key):
    """Avatars with full finger rigs: the baked animation has a rotation channel on each of the
    avatar's 30 finger bone nodes, and three-vrm plays each within 0.5° of the poses (which bend
    them: up to 60° about random axes)."""
    av, poses, path = baked[key]
    assert set(FINGER_BONES) <= set(av.skeleton.names)
    anim = read_glb(path).json["animations"][-1]
    rotated = {ch["target"]["node"] for ch in anim["channels"] if ch["target"]["path"] == "rotation"}
    assert {av.bone_nodes[n] for n in FINGER_BONES} <= rotated
    r = node("sample_baked.mjs", path, "--times", json.dumps([float(np.float32(p.t)) for p in poses]))
    for name in FINGER_BONES:
        got = np.array(r["bones"][name])
        if av.version == 0:
            got = vrm0_to_vrm1_rotation(got)
        want = np.stack([p.rotation(name) for p in poses])
        assert angle_deg(want, np.array([0.0, 0.0, 0.0, 1.0])).max() > 20, f"{name} barely moves"
        err = angle_deg(got, want)
        assert err.max() < 0.5, f"{key} {name}: {err.max():.3f}° off"


@pytest.mark.parametrize("key", ["vrm1_robot", "vrm0_univrm"])
def test_everything_else_is_kept(baked, key):
    av, _, path = baked[key]
    src, out = av.glb, read_glb(path)
    a, b = src.json, out.json
    for k in set(a) | set(b):
        if k in ("accessors", "bufferViews", "animations", "buffers", "nodes"):
            continue
        assert a.get(k) == b.get(k), f"{k} changed"
    n = len(a.get("accessors", []))
    assert b["accessors"][:n] == a.get("accessors", [])
    assert b["bufferViews"][: len(a.get("bufferViews", []))] == a.get("bufferViews", [])
    assert b["animations"][: len(a.get("animations", []))] == a.get("animations", [])
    assert len(b["animations"]) == len(a.get("animations", [])) + 1
    # Nodes: only a `matrix` may have become translation/rotation/scale.
    for na, nb in zip(a["nodes"], b["nodes"], strict=True):
        if "matrix" not in na:
            assert na == nb
    # The BIN buffer is appended to, never rewritten.
    assert out.bin[: len(src.bin)] == src.bin and len(out.bin) > len(src.bin)
    assert b["buffers"][0]["byteLength"] == len(out.bin)
    # Animation channels drive the avatar's own humanoid bone nodes.
    targets = {ch["target"]["node"] for ch in b["animations"][-1]["channels"]}
    assert targets == {av.bone_nodes[n] for n in av.skeleton.names}


def test_resampling_and_errors(baked, tmp_path):
    av, poses, _ = baked["vrm1_robot"]
    path = tmp_path / "r.vrm"
    write_baked_vrm(path, av, poses, fps=10.0)
    g = read_glb(path)
    s = g.json["animations"][-1]["samplers"][0]
    t = g.accessor(s["input"])
    np.testing.assert_allclose(t, np.arange(len(t)) / 10.0, atol=1e-6)
    with pytest.raises(FormatError):
        write_baked_vrm(tmp_path / "e.vrm", av, [])
    assert not (tmp_path / "e.vrm").exists()


def _twisted_copy(src, dst, seed: int = 5, root_scale: float = 1.0) -> None:
    """A copy of a mesh-less VRM whose nodes all get random rest rotations, with translations
    recomputed so every node keeps its rest world position (the same avatar, another rig);
    ``root_scale`` ≠ 1 also hangs the scene under a new scaled, turned root node."""
    from posebridge.core import quat
    from posebridge.protocols.files import write_atomic
    from posebridge.protocols.vrm import node_transforms
    g = read_glb(src)
    js = json.loads(json.dumps(g.json))
    world, _, parent = node_transforms(js)
    rng = np.random.default_rng(seed)
    axes = rng.normal(size=(len(world), 3))
    W = quat.from_axis_angle(axes / np.linalg.norm(axes, axis=1, keepdims=True), rng.uniform(0.3, 3.0, len(world)))
    for i, nd in enumerate(js["nodes"]):
        nd.pop("matrix", None)
        p = parent[i]
        Wp = W[p] if p >= 0 else quat.IDENTITY
        d = world[i, :3, 3] - (world[p, :3, 3] if p >= 0 else 0.0)
        nd["translation"] = quat.rotate(quat.conj(Wp), d).tolist()
        nd["rotation"] = quat.mul(quat.conj(Wp), W[i]).tolist()
        nd.pop("scale", None)
    if root_scale != 1.0:
        scene = js["scenes"][js.get("scene", 0)]
        js["nodes"].append({"name": "scaled_root", "children": scene["nodes"], "scale": [root_scale] * 3,
                            "rotation": quat.from_axis_angle(np.array([0, 1.0, 0]), 0.3).tolist()})
        scene["nodes"] = [len(js["nodes"]) - 1]
    g.json = js
    write_atomic(dst, g.to_bytes())


@pytest.mark.parametrize("root_scale", [1.0, 1.5])
def test_vrm0_with_rotated_rest_bones(tmp_path, root_scale):
    """VRM 0.x and non-identity rest rotations together: raw = P⁻¹ · n · P · R after the VRM0 turn
    (and a scaled, turned node above the hips: the hips position goes into its parent's space)."""
    src = tmp_path / "twisted_vrm0.vrm"
    _twisted_copy(VRM0_MINIMAL, src, root_scale=root_scale)
    av = load_avatar(src)
    if root_scale == 1.0:
        np.testing.assert_allclose(av.skeleton.rest, load_avatar(VRM0_MINIMAL).skeleton.rest, atol=1e-9)
    poses = synthetic_poses(av.skeleton, np.arange(20) / 30.0, seed=9, max_deg=60.0)
    out = tmp_path / "baked.vrm"
    write_baked_vrm(out, av, poses)
    assert_valid(validate(out), allow_warnings=VRM0_WARNING)
    r = node("sample_baked.mjs", out, "--times", json.dumps([p.t for p in poses]))
    for name in av.skeleton.names:
        got = vrm0_to_vrm1_rotation(np.array(r["bones"][name]))
        assert angle_deg(got, np.stack([p.rotation(name) for p in poses])).max() < 0.5, name
    hips = vrm0_to_vrm1_position(np.array(r["hipsWorld"]))
    np.testing.assert_allclose(hips, np.stack([p.hips_position for p in poses]), atol=1e-4)

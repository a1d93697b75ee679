"""BVH reader and writer (issue 4), checked against the independent PyPI parser `bvhio` on real
mocap (CMU 01_01, mocapbank) and on files with arbitrary channel orders, and against forward
kinematics of the poses.
"""
from __future__ import annotations

import numpy as np
import pytest

from anim_helpers import FINGER_BONES, FIXTURES, VRM0_AVATAR, VRM1_AVATAR
from posebridge.core.synth_poses import synthetic_poses
from posebridge.core import quat
from posebridge.core.skeleton import default_skeleton, forward_kinematics
from posebridge.protocols import FormatError
from posebridge.protocols.bvh import CM_PER_M, parse_bvh, read_bvh, write_bvh, zxy_euler
from posebridge.protocols.vrm import load_avatar

bvhio = pytest.importorskip("bvhio")

MOCAP = FIXTURES / "mocap"


def _bvhio_world(path, frames) -> dict[str, np.ndarray]:
    """World joint positions by bvhio: {joint name: (len(frames), 3)}."""
    root = bvhio.readAsHierarchy(str(path))
    joints = [j for j, _, _ in root.layout()]
    out = {j.Name: np.zeros((len(frames), 3)) for j in joints}
    for k, f in enumerate(frames):
        root.loadPose(int(f))
        for j in joints:
            out[j.Name][k] = np.array(j.PositionWorld)
    return out


def _compare_with_bvhio(path, n_samples: int = 25) -> None:
    clip = read_bvh(path)
    _, pos = clip.world()
    frames = np.linspace(0, pos.shape[0] - 1, min(n_samples, pos.shape[0])).astype(int)
    ref = _bvhio_world(path, frames)
    size = np.ptp(pos[frames].reshape(-1, 3), axis=0).max()
    assert set(ref) == {n for n, e in zip(clip.names, clip.end_site) if not e}
    for name, p in ref.items():
        err = np.linalg.norm(pos[frames, clip.names.index(name)] - p, axis=1).max() / size
        assert err < 1e-6, f"{path.name} {name}: relative error {err:.2e}"


@pytest.mark.parametrize("name", ["01_01.bvh", "test_mocapbank.bvh"])
def test_reader_matches_bvhio_on_real_mocap(name):
    _compare_with_bvhio(MOCAP / name)


def test_reader_layout_of_cmu_01_01():
    clip = read_bvh(MOCAP / "01_01.bvh")
    assert clip.rotations.shape[0] == 2752 and abs(clip.frame_time - 1 / 120) < 1e-6
    assert clip.names[0] == "Hips" and clip.parents[0] == -1
    assert clip.channels[0] == ("Xposition", "Yposition", "Zposition", "Zrotation", "Yrotation", "Xrotation")
    np.testing.assert_allclose(np.linalg.norm(clip.rotations, axis=-1), 1.0, atol=1e-12)
    assert clip.end_site.sum() == 7


def _random_bvh(path, seed: int = 0) -> None:
    """A BVH with a different rotation order on every joint and position channels on a child."""
    rng = np.random.default_rng(seed)
    orders = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"]
    lines = ["HIERARCHY", "ROOT R", "{", "  OFFSET 1 2 3",
             "  CHANNELS 6 Zrotation Xposition Yrotation Yposition Xrotation Zposition"]
    n_ch = 6
    depth = 1
    for k in range(6):
        pad = "  " * depth
        o = rng.uniform(-10, 10, 3)
        lines += [f"{pad}JOINT J{k}", f"{pad}{{", f"{pad}  OFFSET {o[0]:.4f} {o[1]:.4f} {o[2]:.4f}"]
        if k == 2:
            lines.append(f"{pad}  CHANNELS 6 Xposition Yposition Zposition {' '.join(c + 'rotation' for c in orders[k])}")
            n_ch += 6
        else:
            lines.append(f"{pad}  CHANNELS 3 {' '.join(c + 'rotation' for c in orders[k])}")
            n_ch += 3
        depth += 1
    pad = "  " * depth
    lines += [f"{pad}End Site", f"{pad}{{", f"{pad}  OFFSET 0 4 0", f"{pad}}}"]
    for d in range(depth - 1, -1, -1):
        lines.append("  " * d + "}")
    data = rng.uniform(-170, 170, (12, n_ch))
    lines += ["MOTION", "Frames: 12", "Frame Time: 0.04"] + [" ".join(f"{v:.4f}" for v in row) for row in data]
    path.write_text("\n".join(lines) + "\n")


@pytest.mark.parametrize("seed", [0, 1])
def test_reader_handles_any_channel_order(tmp_path, seed):
    p = tmp_path / f"orders{seed}.bvh"
    _random_bvh(p, seed)
    _compare_with_bvhio(p, n_samples=12)


def _poses(skel, n=40, seed=4):
    return synthetic_poses(skel, np.arange(n) / 30.0, seed=seed, max_deg=60.0)


@pytest.mark.parametrize("which", ["default", "robot"])
def test_written_bvh_gives_the_poses_bone_directions(tmp_path, which):
    """bvhio re-reads our file: world bone directions = FK of the poses within 0.5°, hips in cm."""
    skel = default_skeleton() if which == "default" else load_avatar(VRM1_AVATAR).skeleton
    poses = _poses(skel)
    path = tmp_path / "out.bvh"
    write_bvh(path, poses, skel)
    text = path.read_text()
    assert "CHANNELS 3 Zrotation Xrotation Yrotation" in text and "Frame Time: 0.03333333" in text
    frames = np.arange(len(poses))
    ref = _bvhio_world(path, frames)
    rot = np.stack([p.rotations for p in poses])
    hips = np.stack([p.hips_position for p in poses])
    _, pos = forward_kinematics(skel, rot, hips)
    np.testing.assert_allclose(ref["hips"], hips * CM_PER_M, atol=1e-3)
    worst = 0.0
    for b, par in enumerate(skel.parents):
        if par < 0:
            continue
        want = pos[:, b] - pos[:, par]
        got = ref[skel.names[b]] - ref[skel.names[par]]
        cos = np.sum(want * got, 1) / np.linalg.norm(want, axis=1) / np.linalg.norm(got, axis=1)
        worst = max(worst, np.degrees(np.arccos(np.clip(cos, -1, 1))).max())
        np.testing.assert_allclose(np.linalg.norm(got, axis=1), np.linalg.norm(want, axis=1) * CM_PER_M, rtol=1e-5)
    assert worst < 0.5, worst
    # Our reader agrees with the local rotations themselves (q or −q).
    clip = read_bvh(path)
    err = np.degrees(quat.angle_between(clip.rotations[:, [clip.names.index(n) for n in skel.names]], rot))
    assert err.max() < 0.01


@pytest.mark.parametrize("avatar", [VRM1_AVATAR, VRM0_AVATAR], ids=["vrm1-robot", "vrm0-univrm"])
def test_a_bvh_of_an_avatar_with_fingers_carries_the_30_finger_joints(tmp_path, avatar):
    """Each finger bone a JOINT with rotation channels under its parent bone, and bvhio's world
    positions of each finger joint = FK of the poses within 0.01 mm (cm in the file)."""
    skel = load_avatar(avatar).skeleton
    assert set(FINGER_BONES) <= set(skel.names)
    poses = _poses(skel, n=20, seed=15)
    path = tmp_path / "hands.bvh"
    write_bvh(path, poses, skel)
    text = path.read_text()
    for name in FINGER_BONES:
        assert f"JOINT {name}\n" in text
    clip = read_bvh(path)
    for name in FINGER_BONES:
        j = clip.names.index(name)
        assert clip.names[clip.parents[j]] == skel.names[skel.parents[skel.index[name]]]
        assert "Zrotation" in clip.channels[j]
    ref = _bvhio_world(path, np.arange(len(poses)))
    _, pos = forward_kinematics(skel, np.stack([p.rotations for p in poses]), np.stack([p.hips_position for p in poses]))
    for name in FINGER_BONES:
        np.testing.assert_allclose(ref[name], pos[:, skel.index[name]] * CM_PER_M, atol=1e-3, err_msg=name)
    # The distal joints move only End Sites: their local rotations, read back (q or −q).
    rot = np.stack([p.rotations for p in poses])
    cols = [skel.index[n] for n in FINGER_BONES]
    err = np.degrees(quat.angle_between(clip.rotations[:, [clip.names.index(n) for n in FINGER_BONES]], rot[:, cols]))
    assert err.max() < 0.01


def test_zxy_euler_round_trip_including_gimbal():
    rng = np.random.default_rng(0)
    q = quat.normalize(rng.normal(size=(500, 4)))
    # Gimbal lock: x = ±90°, with and without a y turn after it.
    gimbal = quat.from_axis_angle(np.array([1.0, 0, 0]), np.radians(np.array([90.0, -90.0])))
    gimbal = np.concatenate((gimbal, quat.mul(gimbal, quat.from_axis_angle(np.array([0, 1.0, 0]), np.radians(np.array([30.0, 70.0]))))))
    q = np.concatenate((q, gimbal))
    zxy = np.radians(zxy_euler(q))
    ax = np.eye(3)
    back = quat.mul(quat.mul(quat.from_axis_angle(ax[2], zxy[:, 0]), quat.from_axis_angle(ax[0], zxy[:, 1])),
                    quat.from_axis_angle(ax[1], zxy[:, 2]))
    assert np.degrees(quat.angle_between(back, q)).max() < 1e-4


#: Runs inside Blender: import a BVH as Blender's own importer does, print joint world positions.
_BLENDER_SCRIPT = """
import builtins, bpy, json, sys
_open = builtins.open
# Debian's Blender 3.4 runs on Python 3.11, where the BVH importer's open(path, "rU") fails.
builtins.open = lambda f, mode="r", *a, **k: _open(f, mode.replace("U", ""), *a, **k)
path, out = sys.argv[sys.argv.index("--") + 1:]
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_anim.bvh(filepath=path, global_scale=0.01, rotate_mode="NATIVE", axis_forward="-Z",
                        axis_up="Y", update_scene_duration=True)
arm = [o for o in bpy.context.scene.objects if o.type == "ARMATURE"][0]
scn = bpy.context.scene
first, last = (int(round(v)) for v in arm.animation_data.action.frame_range)
res = {"frames": [first, last], "bones": {}}
for f in range(first, last + 1):
    scn.frame_set(f)
    for pb in arm.pose.bones:
        res["bones"].setdefault(pb.name, []).append(list(arm.matrix_world @ pb.head))
json.dump(res, open(out, "w"))
"""


def test_blender_imports_the_bvh(tmp_path):
    """Blender's own BVH importer (Scale 0.01 → metres, Y up) poses the joints as FK of the poses."""
    import json
    import shutil
    import subprocess
    if shutil.which("blender") is None:
        pytest.skip("blender not installed (apt-get install --no-install-recommends blender)")
    skel = default_skeleton()
    poses = _poses(skel, n=12)
    path = tmp_path / "out.bvh"
    write_bvh(path, poses, skel)
    script = tmp_path / "import.py"
    script.write_text(_BLENDER_SCRIPT)
    out = tmp_path / "blender.json"
    r = subprocess.run(["blender", "-b", "--factory-startup", "--python", str(script), "--", str(path), str(out)],
                       capture_output=True, text=True, timeout=120)
    assert out.exists(), r.stdout[-2000:] + r.stderr[-2000:]
    res = json.loads(out.read_text())
    assert res["frames"][1] - res["frames"][0] + 1 == len(poses)
    _, pos = forward_kinematics(skel, np.stack([p.rotations for p in poses]), np.stack([p.hips_position for p in poses]))
    for name, got in res["bones"].items():
        b = np.asarray(got)
        file_space = np.stack((b[:, 0], b[:, 2], -b[:, 1]), axis=1)  # Blender Z-up → the file's Y-up
        np.testing.assert_allclose(file_space, pos[:, skel.index[name]], atol=1e-4, err_msg=name)


@pytest.mark.parametrize("text,where", [
    ("HIERARCHY\nROOT A\n{\n OFFSET 0 0\n}\nMOTION\nFrames: 0\nFrame Time: 0.1\n", ":4:"),
    ("HIERARCHY\nROOT A\n{\n OFFSET 0 0 0\n CHANNELS 1 Wrotation\n}\nMOTION\nFrames: 0\nFrame Time: 0.1\n", ":5:"),
    ("HIERARCHY\nROOT A\n{\n OFFSET 0 0 0\n CHANNELS 1 Xrotation\n}\nMOTION\nFrames: 2\nFrame Time: 0.1\n1\n", "expected 2 frames"),
    ("HIERARCHY\nROOT A\n{\n OFFSET 0 0 0\n", "MOTION"),
    ("hello", "not a BVH"),
])
def test_bad_files_are_one_line_errors(tmp_path, text, where):
    p = tmp_path / "bad.bvh"
    p.write_text(text)
    with pytest.raises(FormatError) as e:
        read_bvh(p)
    assert where in str(e.value) and "\n" not in str(e.value)


def test_parse_bvh_is_the_format_and_read_bvh_the_file(tmp_path):
    """The parser takes text (no file), naming it as told in errors; the reader is it over the file."""
    skel = default_skeleton()
    p = tmp_path / "a.bvh"
    write_bvh(p, synthetic_poses(skel, np.arange(12) / 30.0, seed=4), skel)
    text = p.read_text()
    from_text, from_file = parse_bvh(text), read_bvh(p)
    assert from_text.names == from_file.names and from_text.frame_time == from_file.frame_time
    np.testing.assert_array_equal(from_text.rotations, from_file.rotations)
    np.testing.assert_array_equal(from_text.translations, from_file.translations)
    with pytest.raises(FormatError, match=r"^take 3: not a BVH file \(no MOTION section\)$"):
        parse_bvh(text.split("MOTION")[0], "take 3")

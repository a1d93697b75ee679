"""Eye bones for a bone-type VRM lookAt (issue 16: the gaze "applied as the avatar's VRM lookAt says",
"eye bones as bones" over VMC), from a synthetic face of known gaze to real VMC datagrams on loopback
(oscdump, liblo's C parser, and python-osc) and to a baked .vrm that the Khronos validator checks and
three.js plays back.

Ground truth: tests/face_synth.py's faces (MediaPipe's canonical face with the irises turned by a
known yaw/pitch). The expected eye turn is the VRM 1.0 lookAt spec's range maps written out here
(``outputScale · clamp(angle / inputMaxValue, 0, 1)``; a look to the avatar's left turns its left eye
outward, its right eye inward; up by ``rangeMapVerticalUp``, down by ``rangeMapVerticalDown``), read
from the avatar's JSON, with asymmetric maps so that a swapped map or eye shows. Directions: VRM 1.0
normalized (+X the avatar's left, +Y up, faces +Z); Unity, which VMC speaks: +X the avatar's right.
"""
from __future__ import annotations

import json
import math

import numpy as np
import pytest
from pythonosc.osc_bundle import OscBundle

import face_synth as fs
from anim_helpers import VRM0_MINIMAL, VRM1_AVATAR, assert_valid, node, validate
from posebridge.core.frames import vrm0_to_vrm1_rotation
from posebridge.core.pose import Pose
from posebridge.core.synth_poses import synthetic_poses
from posebridge.protocols.glb import Glb, read_glb
from posebridge.protocols.vmc import MAX_DATAGRAM
from posebridge.protocols.vrm import load_avatar
from posebridge.protocols.vrm_bake import write_baked_vrm
from posebridge.solving import FacePoses, apply_face, look_at_eyes
from test_face_expressions import W, H, _face, kit  # noqa: F401  (kit: a fixture)
from test_vmc import _frames, oscdump, send_and_capture  # noqa: F401  (oscdump: a fixture)

#: Asymmetric VRM 1.0 range maps (inputMaxValue °, outputScale °) the robot avatar is given here.
MAPS = {"rangeMapHorizontalInner": (20.0, 8.0), "rangeMapHorizontalOuter": (60.0, 14.0),
        "rangeMapVerticalDown": (30.0, 9.0), "rangeMapVerticalUp": (45.0, 6.0)}
#: VRM 0.x firstPerson keys for the same maps (xRange = input, yRange = output; linear curves).
VRM0_KEYS = {"rangeMapHorizontalInner": "lookAtHorizontalInner", "rangeMapHorizontalOuter": "lookAtHorizontalOuter",
             "rangeMapVerticalDown": "lookAtVerticalDown", "rangeMapVerticalUp": "lookAtVerticalUp"}
GAZES = [(20.0, 0.0), (-15.0, 10.0), (10.0, -12.0), (25.0, 8.0), (-25.0, -5.0)]
FPS = 30.0


def _map(key: str, deg: float, maps=MAPS) -> float:
    imax, scale = maps[key]
    return scale * min(max(deg / imax, 0.0), 1.0)


def expected_eye(eye: str, yaw: float, pitch: float, maps=MAPS) -> tuple[float, float]:
    """(yaw, pitch) degrees the eye bone turns for a gaze (+ = the avatar's left / up), VRM 1.0 spec."""
    toward_left, toward_right = (("rangeMapHorizontalOuter", "rangeMapHorizontalInner") if eye == "leftEye"
                                 else ("rangeMapHorizontalInner", "rangeMapHorizontalOuter"))
    y = _map(toward_left, yaw, maps) if yaw >= 0 else -_map(toward_right, -yaw, maps)
    p = _map("rangeMapVerticalUp", pitch, maps) if pitch >= 0 else -_map("rangeMapVerticalDown", -pitch, maps)
    return y, p


def _rotate(q: np.ndarray, v: np.ndarray) -> np.ndarray:
    """``q · v · q*`` for a unit quaternion ``[x, y, z, w]``."""
    u, w = np.asarray(q[:3], float), float(q[3])
    return v + 2.0 * np.cross(u, np.cross(u, v) + w * v)


def direction_deg(q: np.ndarray, left_x: float) -> tuple[float, float]:
    """(yaw, pitch) degrees an eye turned by ``q`` looks, from its rest (+Z ahead): yaw + towards the
    avatar's left (``left_x``: the sign of X on the avatar's left in q's frame), pitch + up."""
    f = _rotate(np.asarray(q, float) / np.linalg.norm(q), np.array([0.0, 0.0, 1.0]))
    return math.degrees(math.atan2(left_x * f[0], f[2])), math.degrees(math.asin(np.clip(f[1], -1, 1)))


def _write(glb: Glb, gl: dict, dst) -> None:
    dst.write_bytes(Glb(gl, glb.bin).to_bytes())


def robot(dst, kind: str = "bone"):
    """The VRM 1.0 robot (eye bones, a bone lookAt) with :data:`MAPS` and the lookAt ``kind``."""
    glb = read_glb(VRM1_AVATAR)
    gl = json.loads(json.dumps(glb.json))
    la = gl["extensions"]["VRMC_vrm"]["lookAt"]
    la["type"] = kind
    for key, (imax, scale) in MAPS.items():
        la[key] = {"inputMaxValue": imax, "outputScale": scale if kind == "bone" else 1.0}
    _write(glb, gl, dst)
    return dst


#: The eye nodes :func:`vrm0_with_eyes` adds under the head, file space (VRM 0.x faces −Z, so the
#: avatar's left is −X and its front −Z).
VRM0_EYES = {"leftEye": [-0.03, 0.05, -0.04], "rightEye": [0.03, 0.05, -0.04]}


def vrm0_with_eyes(dst, eyes: bool = True):
    """The minimal VRM 0.x avatar (a Bone lookAt with its own asymmetric maps) with eye bones added."""
    glb = read_glb(VRM0_MINIMAL)
    gl = json.loads(json.dumps(glb.json))
    v = gl["extensions"]["VRM"]
    head = next(b["node"] for b in v["humanoid"]["humanBones"] if b["bone"] == "head")
    if eyes:
        for name, t in VRM0_EYES.items():
            gl["nodes"].append({"name": name, "translation": t})
            gl["nodes"][head].setdefault("children", []).append(len(gl["nodes"]) - 1)
            v["humanoid"]["humanBones"].append({"bone": name, "node": len(gl["nodes"]) - 1, "useDefaultValues": True})
    _write(glb, gl, dst)
    return dst


def vrm0_maps(path) -> dict:
    fp = read_glb(path).json["extensions"]["VRM"]["firstPerson"]
    return {k: (fp[v]["xRange"], fp[v]["yRange"]) for k, v in VRM0_KEYS.items()}


def _rest_pose(skel, t: float) -> Pose:
    return Pose(t, True, skel.names, np.tile([0.0, 0.0, 0.0, 1.0], (len(skel.names), 1)),
                skel.rest[skel.index["hips"]].copy())


def gaze_poses(kit, avatar, gazes, mirror: bool = False, hold_s: float = 3.0) -> list[Pose]:
    """Per gaze, a pose whose face the run's FacePoses solved for ``avatar`` (defaults: the first
    second calibrates, One Euro smoothing) after a neutral second and ``hold_s`` of that gaze."""
    out = []
    for yaw, pitch in gazes:
        fp = FacePoses(avatar.expressions, mirror, W / H)
        n_neutral, n_hold = int(1.1 * FPS), int(hold_s * FPS)
        neutral, look = (_face(kit, fs.Expression(yaw=y, pitch=p), blend=False) for y, p in ((0, 0), (yaw, pitch)))
        for i in range(n_neutral + n_hold):
            sol = fp.solve(neutral if i < n_neutral else look, i / FPS, (W, H))
        pose = _rest_pose(avatar.skeleton, len(out) / FPS)
        apply_face(pose, sol)
        out.append(pose)
    return out


def _send(poses, avatar, oscdump=None) -> tuple[list[bytes], list]:
    """``poses`` through a real VmcSender given the avatar's eye bones (test_vmc.send_and_capture)."""
    return send_and_capture(poses, avatar.skeleton, oscdump, eyes=look_at_eyes(avatar))


def _bones_by_frame(datagrams) -> list[dict[str, np.ndarray]]:
    """python-osc's reading: per frame (ending with /VMC/Ext/T), Bone/Pos name → 7 floats."""
    msgs = [(m.address, m.params) for d in datagrams for m in OscBundle(d)]
    return [{a[0]: np.array(a[1:]) for addr, a in f if addr == "/VMC/Ext/Bone/Pos"} for f in _frames(msgs)]


@pytest.mark.parametrize("mirror", [False, True], ids=["plain", "mirror"])
def test_vmc_sends_eye_bones_turned_by_the_gaze_through_the_range_maps(kit, oscdump, tmp_path, mirror):
    avatar = load_avatar(robot(tmp_path / "robot.vrm"))
    poses = gaze_poses(kit, avatar, GAZES, mirror)
    lost = [_rest_pose(avatar.skeleton, (len(poses) + k) / FPS) for k in range(2)]   # the face lost
    datagrams, msgs = _send(poses + lost, avatar, oscdump)
    assert datagrams and max(map(len, datagrams)) <= MAX_DATAGRAM
    dumped = _frames(msgs)
    assert len(dumped) == len(poses) + 2
    gl = read_glb(avatar.path).json
    hb = gl["extensions"]["VRMC_vrm"]["humanoid"]["humanBones"]
    head = hb["head"]["node"]
    by_frame = _bones_by_frame(datagrams)
    for k, ((yaw, pitch), frame, dump) in enumerate(zip(GAZES, by_frame, dumped)):
        liblo = {a[0]: np.array(a[1:]) for addr, types, a in dump if addr == "/VMC/Ext/Bone/Pos"}
        gaze_yaw = -yaw if mirror else yaw           # a mirror image looks the other way
        for eye, unity in (("leftEye", "LeftEye"), ("rightEye", "RightEye")):
            v = frame[unity]
            np.testing.assert_allclose(liblo[unity], v, atol=1e-5)   # both parsers read the same
            # The position: the eye node's rest translation from its parent, the head (the robot's
            # head and eyes have no ancestor turn), in Unity's frame (X flipped).
            node_ = gl["nodes"][hb[eye]["node"]]
            assert hb[eye]["node"] in gl["nodes"][head]["children"]
            np.testing.assert_allclose(v[:3], np.array(node_["translation"]) * [-1, 1, 1], atol=1e-6)
            got = direction_deg(v[3:], left_x=-1.0)  # Unity: the avatar's left is −X
            want = expected_eye(eye, gaze_yaw, pitch)
            assert got == pytest.approx(want, abs=1.0), (k, eye, (yaw, pitch), got, want)
        assert len(frame) == len(avatar.skeleton.names) + 2   # the body's bones, then the two eyes
    # The frame after the face is lost sends the eyes once at rest; the next sends none.
    for unity in ("LeftEye", "RightEye"):
        np.testing.assert_allclose(by_frame[len(poses)][unity][3:], [0, 0, 0, 1], atol=1e-7)
    assert "LeftEye" not in by_frame[len(poses) + 1] and "RightEye" not in by_frame[len(poses) + 1]


def test_an_expression_lookat_or_an_avatar_without_eye_bones_sends_no_eye_bones(kit, tmp_path):
    expr = load_avatar(robot(tmp_path / "expr.vrm", kind="expression"))
    assert look_at_eyes(expr) == {}
    poses = gaze_poses(kit, expr, [(20.0, 0.0)], hold_s=2.0)
    assert poses[0].eyes is None and poses[0].look_at is not None
    frames = [(m.address, m.params) for d in _send(poses, expr)[0] for m in OscBundle(d)]
    assert not [a for addr, a in frames if addr == "/VMC/Ext/Bone/Pos" and a[0] in ("LeftEye", "RightEye")]
    # The gaze goes out as the lookLeft expression instead, by the outer map (VRM 0.x name LookLeft).
    blend = {a[0]: a[1] for addr, a in frames if addr == "/VMC/Ext/Blend/Val"}
    imax = MAPS["rangeMapHorizontalOuter"][0]
    assert blend["LookLeft"] == pytest.approx(20.0 / imax, abs=3.0 / imax) and blend["LookRight"] == 0.0
    # A bone lookAt on an avatar with no eye bones: the pose has eye rotations, none are sent.
    plain = load_avatar(vrm0_with_eyes(tmp_path / "no_eyes.vrm", eyes=False))
    assert plain.expressions.look_at.type == "bone" and look_at_eyes(plain) == {}
    poses = gaze_poses(kit, plain, [(20.0, 0.0)], hold_s=1.0)
    assert set(poses[0].eyes) == {"leftEye", "rightEye"}
    sent = {m.params[0] for d in _send(poses, plain)[0] for m in OscBundle(d) if m.address == "/VMC/Ext/Bone/Pos"}
    assert sent and not sent & {"LeftEye", "RightEye"}


def test_without_an_avatar_the_default_skeletons_eyes_are_sent(kit):
    from posebridge.core.skeleton import DEFAULT_JOINTS, default_skeleton
    eyes = look_at_eyes(None)
    np.testing.assert_allclose(eyes["leftEye"], np.subtract(DEFAULT_JOINTS["leftEye"], DEFAULT_JOINTS["head"]))
    skel = default_skeleton()
    pose = _rest_pose(skel, 0.0)
    fp = FacePoses(None, False, W / H)
    for i in range(int(2.5 * FPS)):
        sol = fp.solve(_face(kit, fs.Expression(yaw=10 if i > FPS * 1.1 else 0), blend=False), i / FPS, (W, H))
    apply_face(pose, sol)
    from posebridge.protocols.vmc import VmcEncoder
    bones = _bones_by_frame(VmcEncoder(skel, eyes=eyes).encode(pose, 0.0))[0]
    # three-vrm's default maps (90° → 10°): 10° of gaze turns both eyes about 1.1° to the avatar's left.
    for unity in ("LeftEye", "RightEye"):
        yaw, pitch = direction_deg(bones[unity][3:], left_x=-1.0)
        assert yaw == pytest.approx(10.0 * 10 / 90, abs=0.35) and abs(pitch) < 0.35


def _bake_poses(avatar, gazes) -> list[Pose]:
    times = np.arange(len(gazes)) / FPS
    poses = synthetic_poses(avatar.skeleton, times, seed=3, max_deg=30.0)
    for p, g in zip(poses, gazes):
        p.look_at = g
    return poses


@pytest.mark.parametrize("kind", ["vrm1", "vrm0"])
def test_the_baked_vrm_turns_the_avatars_eye_nodes_by_its_range_maps(tmp_path, kind):
    src = robot(tmp_path / "src.vrm") if kind == "vrm1" else vrm0_with_eyes(tmp_path / "src.vrm")
    maps = MAPS if kind == "vrm1" else vrm0_maps(src)
    avatar = load_avatar(src)
    gazes = [(0.0, 0.0)] + GAZES + [None, (40.0, 30.0), (-60.0, -40.0)]   # None: no gaze that frame
    poses = _bake_poses(avatar, gazes)
    baked = tmp_path / "baked.vrm"
    write_baked_vrm(baked, avatar, poses)
    assert_valid(validate(baked), ("INVALID_EXTENSION_NAME_FORMAT",) if kind == "vrm0" else ())
    gl = read_glb(baked).json
    eye_nodes = {avatar.bone_nodes[e] for e in ("leftEye", "rightEye")}
    channels = gl["animations"][-1]["channels"]
    assert eye_nodes <= {c["target"]["node"] for c in channels if c["target"]["path"] == "rotation"}
    r = node("sample_baked.mjs", baked, "--times", json.dumps([p.t for p in poses]))
    assert "error" not in r, r
    for eye in ("leftEye", "rightEye"):
        got = np.array(r["bones"][eye])
        if kind == "vrm0":
            got = vrm0_to_vrm1_rotation(got)
        for g, q in zip(gazes, got):
            want = expected_eye(eye, *(g or (0.0, 0.0)), maps)
            assert direction_deg(q, left_x=1.0) == pytest.approx(want, abs=0.05), (eye, g)
    # The body is baked as before (the eye columns did not shift the others).
    for name in ("head", "leftHand"):
        got = np.array(r["bones"][name])
        if kind == "vrm0":
            got = vrm0_to_vrm1_rotation(got)
        d = np.abs(np.sum(got * np.stack([p.rotation(name) for p in poses]), axis=1))
        assert np.degrees(2 * np.arccos(np.clip(d, 0, 1))).max() < 0.5, name


def test_no_eye_animation_without_a_bone_lookat_or_a_gaze(tmp_path):
    expr = load_avatar(robot(tmp_path / "expr.vrm", kind="expression"))
    bone = load_avatar(robot(tmp_path / "bone.vrm"))
    for avatar, gazes in ((expr, GAZES), (bone, [None] * 4)):
        baked = tmp_path / "baked.vrm"
        write_baked_vrm(baked, avatar, _bake_poses(avatar, gazes))
        targets = {c["target"]["node"] for c in read_glb(baked).json["animations"][-1]["channels"]}
        assert not targets & {avatar.bone_nodes["leftEye"], avatar.bone_nodes["rightEye"]}

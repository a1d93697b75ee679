"""VMC performer: real UDP datagrams on loopback, parsed by an independent OSC implementation.

The oracle is Debian liblo-tools' ``oscdump`` (liblo, C); python-osc is a second parser for
structure. Expected Unity values come from CONTRACT.md's rule written out here — position
``(−x, y, z)``, rotation ``(x, −y, −z, w)`` — and Unity's HumanBodyBones enum, not from our code.
Setup: ``apt-get install -y liblo-tools``.
"""
from __future__ import annotations

import re
import shutil
import socket
import subprocess
import time
from pathlib import Path

import numpy as np
import pytest
from pythonosc.osc_bundle import OscBundle

from posebridge.vmc_sender import VmcSender, parse_target
from posebridge.core import quat
from posebridge.core.bones import NAMES
from posebridge.core.pose import Pose
from posebridge.core.skeleton import default_skeleton
from posebridge.core.solver import solve_batch
from posebridge.protocols.landmarks_file import read_landmark_file
from posebridge.protocols.vmc import MAX_DATAGRAM, PROFILES, VmcEncoder

FIXTURES = Path(__file__).with_name("fixtures")
LANDMARKS = FIXTURES / "golden" / "mediapipe-oracle" / "pose_squats.video.landmarks.jsonl"

#: UnityEngine.HumanBodyBones (docs.unity3d.com), minus LastBone.
HUMAN_BODY_BONES = """Hips LeftUpperLeg RightUpperLeg LeftLowerLeg RightLowerLeg LeftFoot RightFoot Spine Chest
Neck Head LeftShoulder RightShoulder LeftUpperArm RightUpperArm LeftLowerArm RightLowerArm LeftHand RightHand
LeftToes RightToes LeftEye RightEye Jaw LeftThumbProximal LeftThumbIntermediate LeftThumbDistal
LeftIndexProximal LeftIndexIntermediate LeftIndexDistal LeftMiddleProximal LeftMiddleIntermediate
LeftMiddleDistal LeftRingProximal LeftRingIntermediate LeftRingDistal LeftLittleProximal
LeftLittleIntermediate LeftLittleDistal RightThumbProximal RightThumbIntermediate RightThumbDistal
RightIndexProximal RightIndexIntermediate RightIndexDistal RightMiddleProximal RightMiddleIntermediate
RightMiddleDistal RightRingProximal RightRingIntermediate RightRingDistal RightLittleProximal
RightLittleIntermediate RightLittleDistal UpperChest""".split()

#: VRM 1.0's finger bones → Unity's HumanBodyBones (the VRM 1.0 humanoid spec: VRM's thumb has a
#: metacarpal, Unity's none, so VRM ThumbMetacarpal/Proximal/Distal are Unity Thumb
#: Proximal/Intermediate/Distal; the other fingers keep their names).
UNITY_FINGERS = {
    f"{side}{vrm}": f"{side.capitalize()}{unity}"
    for side in ("left", "right")
    for vrm, unity in [("ThumbMetacarpal", "ThumbProximal"), ("ThumbProximal", "ThumbIntermediate"),
                       ("ThumbDistal", "ThumbDistal")]
    + [(f"{f}{j}", f"{f}{j}") for f in ("Index", "Middle", "Ring", "Little")
       for j in ("Proximal", "Intermediate", "Distal")]
}


def _unity(name: str) -> str:
    """The Unity name of a VRM 1.0 bone, from the spec's table (body bones: capitalised)."""
    return UNITY_FINGERS.get(name, name[0].upper() + name[1:])


#: CONTRACT.md: VRM1 normalized → Unity.
UNITY_POS = np.array([-1.0, 1.0, 1.0])
UNITY_ROT = np.array([1.0, -1.0, -1.0, 1.0])


def _free_udp_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _drain(sock: socket.socket) -> list[bytes]:
    """Every datagram already queued on ``sock`` (read often: a small receive buffer drops)."""
    out = []
    sock.setblocking(False)
    try:
        while True:
            out.append(sock.recv(65536))
    except BlockingIOError:
        pass
    finally:
        sock.setblocking(True)
    return out


def send_and_capture(poses, skeleton, oscdump=None, gap: float = 0.004, **sender_kw) -> tuple[list[bytes], list]:
    """Send ``poses`` through a real VmcSender (``sender_kw``: its profile, eyes) to ``oscdump`` (when
    given) and to a raw socket, ``gap`` seconds apart (oscdump prints every message: give it time
    rather than drop). Returns the raw socket's datagrams (sizes, bundle framing) and oscdump's
    messages for all the frames ([] without it)."""
    raw = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    raw.bind(("127.0.0.1", 0))
    targets = ([("127.0.0.1", oscdump.port)] if oscdump is not None else []) + [raw.getsockname()]
    sender = VmcSender(targets, skeleton, **sender_kw)
    datagrams, msgs = [], []
    try:
        for p in poses:
            sender.send(p)
            time.sleep(gap)
            datagrams += _drain(raw)
        if oscdump is not None:
            msgs = oscdump.messages(expect_t=len(poses))
        else:
            time.sleep(0.05)
        datagrams += _drain(raw)
    finally:
        sender.close()
        raw.close()
    return datagrams, msgs


def _random_poses(skel, n: int, seed: int = 7) -> list[Pose]:
    """Poses with every solved bone turned by up to ~90° about a random axis, hips moving."""
    rng = np.random.default_rng(seed)
    out = []
    for k in range(n):
        axis = rng.normal(size=(len(skel.names), 3))
        axis /= np.linalg.norm(axis, axis=1, keepdims=True)
        half = rng.uniform(0, np.pi / 4, size=(len(skel.names), 1))
        q = np.concatenate([axis * np.sin(half), np.cos(half)], axis=1)
        hips = skel.rest[0] + rng.normal(scale=0.05, size=3)
        out.append(Pose(k / 30, True, skel.names, q, hips))
    return out


def _angle_deg(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    d = np.abs(np.sum(quat.normalize(a) * quat.normalize(b), axis=-1))
    return np.degrees(2 * np.arccos(np.clip(d, 0.0, 1.0)))


_LINE = re.compile(r"^\S+ (/\S+) (\S*) ?(.*)$")
_ARG = re.compile(r'"((?:[^"\\]|\\.)*)"|(\S+)')


def _parse_oscdump(text: str) -> list[tuple[str, str, list]]:
    """oscdump lines ``TIMETAG ADDRESS TYPES ARGS…`` → (address, types, typed args)."""
    out = []
    for line in text.splitlines():
        m = _LINE.match(line)
        if not m:
            continue
        address, types, rest = m.groups()
        raw = [a.group(1) if a.group(1) is not None else a.group(2) for a in _ARG.finditer(rest)]
        args = []
        for t, v in zip(types, raw):
            args.append(v if t == "s" else int(v) if t == "i" else float(v))
        assert len(args) == len(types), line
        out.append((address, types, args))
    return out


class OscDump:
    """``oscdump -L PORT`` in a subprocess; ready once it has echoed a probe message."""

    def __init__(self, folder: Path):
        if shutil.which("oscdump") is None:
            pytest.skip("oscdump missing: apt-get install -y liblo-tools")
        self.port = _free_udp_port()
        self.out_path = folder / "oscdump.txt"
        self._fh = open(self.out_path, "w")
        self.proc = subprocess.Popen(["oscdump", "-L", str(self.port)], stdout=self._fh, stderr=subprocess.STDOUT)
        probe = b"/probe\x00\x00,\x00\x00\x00"
        with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
            for _ in range(100):
                s.sendto(probe, ("127.0.0.1", self.port))
                time.sleep(0.05)
                if "/probe" in self.out_path.read_text():
                    return
        self.close()
        raise AssertionError("oscdump did not start")

    def messages(self, expect_t: int, timeout: float = 10.0) -> list[tuple[str, str, list]]:
        """Messages after the probes, once ``expect_t`` /VMC/Ext/T messages have arrived."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            msgs = [m for m in _parse_oscdump(self.out_path.read_text()) if m[0] != "/probe"]
            if sum(m[0] == "/VMC/Ext/T" for m in msgs) >= expect_t:
                return msgs
            time.sleep(0.05)
        return msgs

    def close(self):
        self.proc.terminate()
        self.proc.wait(5)
        self._fh.close()


@pytest.fixture
def oscdump(tmp_path):
    d = OscDump(tmp_path)
    yield d
    d.close()


def _frames(msgs):
    """Group messages into frames: each frame ends with its /VMC/Ext/T."""
    frames, cur = [], []
    for m in msgs:
        cur.append(m)
        if m[0] == "/VMC/Ext/T":
            frames.append(cur)
            cur = []
    return frames


def test_oscdump_receives_every_bone_of_every_frame_within_0_1_degree(oscdump):
    skel = default_skeleton()
    _, lm = read_landmark_file(LANDMARKS)
    poses = solve_batch(lm[:20], skel) + _random_poses(skel, 60)
    # A second target, a raw socket, sees the datagrams themselves (sizes, bundle framing).
    datagrams, msgs = send_and_capture(poses, skel, oscdump)

    frames = _frames(msgs)
    assert len(frames) == len(poses), f"oscdump saw {len(frames)} of {len(poses)} frames"
    rest_local = {n: skel.rest_local[i] for i, n in enumerate(skel.names)}
    unity = {n: _unity(n) for n in skel.names}
    worst = 0.0
    last_t = -1.0
    for pose, frame in zip(poses, frames):
        by_addr: dict[str, list] = {}
        for address, types, args in frame:
            by_addr.setdefault(address, []).append((types, args))
        assert by_addr["/VMC/Ext/Root/Pos"] == [("sfffffff", ["root", 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0])]
        assert by_addr["/VMC/Ext/OK"] == [("i", [1])]
        (types, (t,)), = by_addr["/VMC/Ext/T"]
        assert types == "f" and last_t <= t < 60.0, "T must be seconds since start, not Unix time"
        last_t = t
        bones = {args[0]: (types, np.array(args[1:])) for types, args in by_addr["/VMC/Ext/Bone/Pos"]}
        assert len(bones) == len(by_addr["/VMC/Ext/Bone/Pos"]), "a bone was sent twice"
        assert set(bones) == {unity[n] for n in pose.bones}, "every bone every frame"
        for i, name in enumerate(pose.bones):
            types, v = bones[unity[name]]
            assert types == "sfffffff"
            expect_pos = (pose.hips_position if name == "hips" else rest_local[name]) * UNITY_POS
            np.testing.assert_allclose(v[:3], expect_pos, atol=2e-6, err_msg=name)
            ang = float(_angle_deg(v[3:], pose.rotations[i] * UNITY_ROT))
            worst = max(worst, ang)
            assert ang < 0.1, f"{name}: {ang:.4f}° off"
    print(f"worst rotation error {worst:.6f}° over {len(poses)} frames × {len(skel.names)} bones")

    assert datagrams and max(len(d) for d in datagrams) <= MAX_DATAGRAM
    # As few bundles as fit: the frame's messages (each with its 4-byte size) over the room one
    # bundle has after its 16-byte head, rounded up, at most one more for the split's slack.
    room = MAX_DATAGRAM - 16
    frame_bytes = sum(len(d) - 16 for d in datagrams) / len(poses)
    per_frame = len(datagrams) / len(poses)
    assert per_frame == int(per_frame) and -(-frame_bytes // room) <= per_frame <= -(-frame_bytes // room) + 1
    for d in datagrams:
        assert d.startswith(b"#bundle\x00")


AVATARS = FIXTURES / "avatars"
FINGER_AVATARS = [AVATARS / "addon_debug_robot_vrm1.vrm", AVATARS / "univrm_EmissionMigration_v0.107.0.vrm"]


@pytest.mark.parametrize("avatar", FINGER_AVATARS, ids=["vrm1-robot", "vrm0-univrm"])
def test_oscdump_receives_the_30_finger_bones_with_unity_names_in_bundles_of_at_most_1500_bytes(
        oscdump, avatar):
    """An avatar with a full finger rig (VRM 1.0 and VRM 0.x): every frame carries its 30 finger
    bones under Unity's names, each at the avatar's rest local position, turned as the pose says."""
    from posebridge.protocols.vrm import load_avatar
    skel = load_avatar(avatar).skeleton
    assert set(UNITY_FINGERS) <= set(skel.names), "the avatar's skeleton carries its 30 finger bones"
    poses = _random_poses(skel, 40, seed=15)
    datagrams, msgs = send_and_capture(poses, skel, oscdump, gap=0.006)
    assert datagrams and all(len(d) <= MAX_DATAGRAM for d in datagrams), max(map(len, datagrams))
    assert all(d.startswith(b"#bundle\x00") for d in datagrams)
    frames = _frames(msgs)
    assert len(frames) == len(poses), f"oscdump saw {len(frames)} of {len(poses)} frames"
    rest_local = {n: skel.rest_local[i] for i, n in enumerate(skel.names)}
    worst = 0.0
    for pose, frame in zip(poses, frames):
        bones = {args[0]: np.array(args[1:]) for address, _, args in frame if address == "/VMC/Ext/Bone/Pos"}
        assert set(UNITY_FINGERS.values()) <= set(bones), "every finger bone, every frame"
        for vrm, unity in UNITY_FINGERS.items():
            v = bones[unity]
            np.testing.assert_allclose(v[:3], rest_local[vrm] * UNITY_POS, atol=2e-6, err_msg=vrm)
            ang = float(_angle_deg(v[3:], pose.rotation(vrm) * UNITY_ROT))
            worst = max(worst, ang)
            assert ang < 0.1, f"{vrm} → {unity}: {ang:.4f}° off"
    print(f"{avatar.name}: {len(datagrams) // len(poses)} bundles per frame of {len(skel.names)} bones, "
          f"largest {max(map(len, datagrams))} B, worst finger rotation error {worst:.6f}°")


def test_a_refusing_target_never_affects_the_others():
    skel = default_skeleton()
    dead = _free_udp_port()  # nobody listens: loopback answers ICMP port unreachable
    good = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    good.bind(("127.0.0.1", 0))
    poses = _random_poses(skel, 50)
    sender = VmcSender([("127.0.0.1", dead), good.getsockname(), ("127.0.0.1", dead)], skel)
    try:
        per_frame = len(sender.encoder.encode(poses[0], 0.0))
        times, got = [], 0
        for p in poses:
            t0 = time.perf_counter()
            sender.send(p)  # must not raise
            times.append(time.perf_counter() - t0)
            got += len(_drain(good))
        time.sleep(0.1)
        got += len(_drain(good))
        stats = sender.status()
    finally:
        sender.close()
        good.close()
    assert got == per_frame * len(poses)
    assert stats["targets"][0]["errors"] > 0 and stats["targets"][2]["errors"] > 0
    assert stats["targets"][1]["errors"] == 0 and stats["targets"][1]["datagrams"] == got
    assert max(times) < 0.5  # a refusing target never blocks the send (loose: CI may be loaded)


def test_unity_names_of_every_vrm_bone_and_the_thumb_shift():
    skel = default_skeleton()
    names = tuple(n for n in NAMES)  # all 55 VRM 1.0 bones, fingers included
    q = quat.identity((len(names),))
    pose = Pose(0.0, True, names, q, skel.rest[0])
    datagrams = VmcEncoder(skel).encode(pose, 0.25)
    assert max(len(d) for d in datagrams) <= MAX_DATAGRAM
    sent = []
    for d in datagrams:  # python-osc as a second, independent parser
        for m in OscBundle(d):
            if m.address == "/VMC/Ext/Bone/Pos":
                assert len(m.params) == 8 and all(isinstance(v, float) for v in m.params[1:])
                sent.append(m.params[0])
    assert sorted(sent) == sorted(HUMAN_BODY_BONES)
    by_vrm = dict(zip(names, sent))
    assert by_vrm["leftThumbMetacarpal"] == "LeftThumbProximal"
    assert by_vrm["leftThumbProximal"] == "LeftThumbIntermediate"
    assert by_vrm["rightThumbDistal"] == "RightThumbDistal"


def test_profiles():
    skel = default_skeleton()
    pose = _random_poses(skel, 1)[0]
    pose.tracked = False

    def msgs(profile):
        return {m.address: m.params for d in VmcEncoder(skel, profile).encode(pose, 1.0) for m in OscBundle(d)}

    assert msgs("default")["/VMC/Ext/OK"] == [1]
    assert msgs("extended")["/VMC/Ext/OK"] == [1, 3, 0, 0]
    assert msgs("vnyan+z")["/VMC/Ext/Root/Pos"][4:] == [0.0, 1.0, 0.0, 0.0]
    assert set(PROFILES) >= {"default", "extended", "vnyan+z"}
    with pytest.raises(ValueError, match="unknown VMC profile 'vseeface2'.*default"):
        VmcSender([("127.0.0.1", 39539)], skel, profile="vseeface2")


def test_bad_targets_are_one_line_errors():
    with pytest.raises(ValueError, match="cannot resolve"):
        VmcSender([("no-such-host.invalid", 39539)], default_skeleton())
    assert parse_target("127.0.0.1:39540") == ("127.0.0.1", 39540)
    assert parse_target("localhost") == ("localhost", 39539)
    assert parse_target("[::1]:9000") == ("::1", 9000)
    with pytest.raises(ValueError, match="port"):
        parse_target("host:abc")

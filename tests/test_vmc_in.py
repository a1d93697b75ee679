"""``--vmc-in`` (issue 16 item 5): a VMC receiver on loopback fed by real senders — python-osc's
SimpleUDPClient (as a phone face tracker or EVMC4U-style sender would send) and our own
VmcSender (another posebridge) — and ``merge`` overlaying what arrived onto our pose.

The expected names are the VRM specs' tables written out here (VRM 0.x BlendShapePreset → VRM 1.0
preset, the VRM 1.0 spec's migration table), the expected rotations Unity's documented behaviour
(``Quaternion.Euler(0, 30, 0) * Vector3.forward == (0.5, 0, 0.866)``, Unity's +X = the avatar's
right) and CONTRACT.md's frames table, not our code.
"""
from __future__ import annotations

import logging
import math
import socket
import time
from dataclasses import replace

import numpy as np
import pytest
from pythonosc.osc_bundle_builder import IMMEDIATELY, OscBundleBuilder
from pythonosc.osc_message_builder import OscMessageBuilder
from pythonosc.udp_client import SimpleUDPClient

from posebridge.core import quat
from posebridge.core.pose import Pose
from posebridge.core.skeleton import default_skeleton
from posebridge.errors import UserError
from posebridge.protocols.vmc import VmcEncoder
from posebridge.vmc_in import (MAX_DATAGRAM_IN, MAX_NAMES, Received, VmcInState, VmcReceiver,
                               canonical_name, check_no_loop, merge)
from posebridge.vmc_sender import VmcSender
from test_vmc import _frames, oscdump  # noqa: F401  (oscdump: a fixture)

SKEL = default_skeleton()
#: VRM 0.x BlendShapePreset → VRM 1.0 expression preset (VRMC_vrm-1.0 expressions.md migration table).
VRM0_TO_VRM1 = {"A": "aa", "I": "ih", "U": "ou", "E": "ee", "O": "oh", "Blink": "blink", "Blink_L": "blinkLeft",
                "Blink_R": "blinkRight", "Joy": "happy", "Angry": "angry", "Sorrow": "sad", "Fun": "relaxed",
                "LookUp": "lookUp", "LookDown": "lookDown", "LookLeft": "lookLeft", "LookRight": "lookRight",
                "Neutral": "neutral"}


def _msg(address: str, *args) -> OscMessageBuilder:
    m = OscMessageBuilder(address)
    for a in args:
        m.add_arg(a, "f" if isinstance(a, float) else None)
    return m


def _bundle(*msgs: OscMessageBuilder) -> bytes:
    b = OscBundleBuilder(IMMEDIATELY)
    for m in msgs:
        b.add_content(m.build())
    return b.build().dgram


def _pose(expressions: dict[str, float] | None = None, seed: int = 1) -> Pose:
    rng = np.random.default_rng(seed)
    axis = rng.normal(size=(len(SKEL.names), 3))
    axis /= np.linalg.norm(axis, axis=1, keepdims=True)
    half = rng.uniform(0, np.pi / 4, size=(len(SKEL.names), 1))
    q = np.concatenate([axis * np.sin(half), np.cos(half)], axis=1)
    return Pose(0.0, True, SKEL.names, q, SKEL.rest[0] + rng.normal(scale=0.05, size=3), expressions)


def _wait(rx: VmcReceiver, datagrams: int, timeout: float = 5.0) -> None:
    end = time.monotonic() + timeout
    while rx.stats().datagrams < datagrams:
        assert time.monotonic() < end, f"only {rx.stats().datagrams} of {datagrams} datagrams arrived"
        time.sleep(0.005)


def test_canonical_names_follow_the_vrm_migration_table_and_arkit_in_any_case():
    for v0, v1 in VRM0_TO_VRM1.items():
        assert canonical_name(v0) == v1 and canonical_name(v0.lower()) == v1 and canonical_name(v1.lower()) == v1
    assert canonical_name("eyeblinkleft") == "eyeBlinkLeft"
    assert canonical_name("BlendShape.JawOpen") == "jawOpen"
    assert canonical_name("Tongue_Wiggle") == "Tongue_Wiggle"   # a custom name is kept as sent


def test_blend_shapes_from_a_tracker_apply_on_apply_and_merge_in_the_poses_naming():
    ours = {"blink": 0.1, "blinkLeft": 0.2, "aa": 0.0, "BlendShape.EyeBlinkLeft": 0.5, "sad": 0.4}
    with VmcReceiver(0) as rx:
        c = SimpleUDPClient("127.0.0.1", rx.port)
        # EVMC4U lower-cases names; a phone tracker sends ARKit's; VRM 0.x presets from VSeeFace.
        c.send_message("/VMC/Ext/Blend/Val", ["blink_l", 0.75])
        c.send_message("/VMC/Ext/Blend/Val", ["EYEBLINKLEFT", 0.25])
        c.send_message("/VMC/Ext/Blend/Val", ["jawopen", 0.5])
        c.send_message("/VMC/Ext/Blend/Val", ["Joy", 1.5])            # clipped to 1
        c.send_message("/VMC/Ext/Blend/Val", ["Tongue_Wiggle", 0.125])
        _wait(rx, 5)
        # Held back until Apply, as VMC receivers do.
        assert dict(rx.received().expressions) == {}
        assert merge(_pose(ours), rx.received(), time.monotonic()).expressions == ours
        c.send_message("/VMC/Ext/Blend/Apply", [])
        _wait(rx, 6)
        got = merge(_pose(ours), rx.received(), time.monotonic())
    assert got.expressions == {"blink": 0.1, "blinkLeft": 0.75, "aa": 0.0, "BlendShape.EyeBlinkLeft": 0.25,
                               "sad": 0.4, "jawOpen": 0.5, "happy": 1.0, "Tongue_Wiggle": 0.125}
    assert rx.stats().applies == 1 and sum(rx.stats().dropped.values()) == 0
    # A pose with no face tracked gets only theirs.
    assert merge(_pose(None), rx.received(), time.monotonic() - 0.1).expressions == {
        "blinkLeft": 0.75, "eyeBlinkLeft": 0.25, "jawOpen": 0.5, "happy": 1.0, "Tongue_Wiggle": 0.125}
    # Given the avatar's names: its spelling, and what it lacks is not passed on.
    avatar = ("aa", "blinkLeft", "happy", "BlendShape.JawOpen", "tongue_wiggle")
    assert merge(_pose(None), rx.received(), time.monotonic(), names=avatar).expressions == {
        "blinkLeft": 0.75, "BlendShape.JawOpen": 0.5, "happy": 1.0, "tongue_wiggle": 0.125}
    assert merge(_pose(ours), rx.received(), time.monotonic(), names=avatar).expressions == {
        **ours, "blinkLeft": 0.75, "BlendShape.EyeBlinkLeft": 0.25, "BlendShape.JawOpen": 0.5, "happy": 1.0,
        "tongue_wiggle": 0.125}
    nothing = _pose(None)
    assert merge(nothing, rx.received(), time.monotonic(), names=("sad",)).expressions is None


def test_bones_in_unity_frame_become_vrm1_normalized_rotations():
    s, c = math.sin(math.radians(15)), math.cos(math.radians(15))
    with VmcReceiver(0, bones=True) as rx:
        cl = SimpleUDPClient("127.0.0.1", rx.port)
        # Unity's Quaternion.Euler(0, 30, 0): turns forward (+Z) toward Unity's +X, the avatar's right.
        cl.send_message("/VMC/Ext/Bone/Pos", ["Head", 0.0, 0.1, 0.0, 0.0, s, 0.0, c])
        # Unity's LeftThumbProximal is VRM 1.0's leftThumbMetacarpal (CONTRACT.md's bone names).
        cl.send_message("/VMC/Ext/Bone/Pos", ["LeftThumbProximal", 0.0, 0.0, 0.0, 0.0, 0.0, 2 * s, 2 * c])
        cl.send_message("/VMC/Ext/Bone/Pos", ["Hips", 0.25, 0.9, 0.5, 0.0, 0.0, 0.0, 1.0])
        _wait(rx, 3)
        ours = _pose({"aa": 0.5})
        got = merge(ours, rx.received(), time.monotonic())
        moved = merge(ours, rx.received(), time.monotonic(), hips_position=True)
    head = got.rotation("head")
    np.testing.assert_allclose(np.abs(head), [0.0, s, 0.0, c], atol=1e-6)
    fwd = quat.rotate(head, np.array([0.0, 0.0, 1.0]))
    # VRM1 normalized: +X is the avatar's left, so the avatar's right is -X (CONTRACT.md).
    np.testing.assert_allclose(fwd, [-0.5, 0.0, math.sqrt(3) / 2], atol=1e-6)
    np.testing.assert_allclose(np.abs(got.rotation("leftThumbMetacarpal")), [0.0, 0.0, s, c], atol=1e-6)
    # Every other bone, the expressions and (unless asked) the hips position are ours.
    np.testing.assert_allclose(np.abs(got.rotation("hips")), [0.0, 0.0, 0.0, 1.0], atol=1e-6)
    others = [i for i, b in enumerate(SKEL.names) if b not in ("hips", "head", "leftThumbMetacarpal")]
    np.testing.assert_array_equal(got.rotations[others], ours.rotations[others])
    np.testing.assert_array_equal(got.hips_position, ours.hips_position)
    np.testing.assert_allclose(moved.hips_position, [-0.25, 0.9, 0.5], atol=1e-6)
    assert got.expressions == {"aa": 0.5}
    # The sign nearest ours: a pose's sign continuity survives the overlay.
    for b in ("hips", "head", "leftThumbMetacarpal"):
        assert np.dot(got.rotation(b), ours.rotation(b)) >= 0
    # merge is pure: our pose is untouched.
    assert not np.array_equal(ours.rotation("head"), got.rotation("head"))


def test_bones_are_ignored_unless_asked():
    with VmcReceiver(0) as rx:
        SimpleUDPClient("127.0.0.1", rx.port).send_message("/VMC/Ext/Bone/Pos", ["Head", 0.0, 0.1, 0.0, 0.0, 0.5, 0.0, 0.8])
        _wait(rx, 1)
        ours = _pose()
        assert merge(ours, rx.received(), time.monotonic()) is ours
    assert rx.stats().dropped == {"unused": 1}


def test_another_posebridge_stream_round_trips_expressions_and_bones():
    theirs = _pose({"aa": 0.25, "blinkLeft": 0.75, "BlendShape.JawOpen": 0.5, "Tongue_Wiggle": 1.0}, seed=2)
    with VmcReceiver(0, bones=True) as rx:
        sender = VmcSender([("127.0.0.1", rx.port)], SKEL)   # default profile: VRM 0.x names (A, Blink_L)
        try:
            sender.send(theirs)
            n = len(VmcEncoder(SKEL).encode(theirs, 0.0))
        finally:
            sender.close()
        _wait(rx, n)
        ours = _pose({"aa": 0.0, "ih": 0.5}, seed=3)
        got = merge(ours, rx.received(), time.monotonic(), hips_position=True)
    assert got.expressions == {"aa": 0.25, "ih": 0.5, "blinkLeft": 0.75, "jawOpen": 0.5, "Tongue_Wiggle": 1.0}
    # float32 on the wire: within 1e-6 of theirs, every bone (sign aside).
    d = np.abs(np.sum(got.rotations * theirs.rotations, axis=1))
    assert d.min() > 1 - 1e-6, SKEL.names[int(np.argmin(d))]
    np.testing.assert_allclose(got.hips_position, theirs.hips_position, atol=1e-6)
    assert rx.stats().dropped == {"unused": 3}   # Root/Pos, OK, T
    assert rx.stats().bones == len(SKEL.names)


def test_malformed_oversized_and_garbage_are_counted_and_the_receiver_keeps_working(caplog):
    good = _bundle(_msg("/VMC/Ext/Blend/Val", "A", 0.5), _msg("/VMC/Ext/Blend/Apply"))
    big = _bundle(*[_msg("/VMC/Ext/Blend/Val", f"n{i}", 1.0) for i in range(200)], _msg("/VMC/Ext/Blend/Apply"))
    assert len(big) > 4000
    bad = [
        (b"hello world!", "malformed"),
        (good[:-4], "malformed"),                      # a bundle element cut short
        (bytes(range(256)) * 4, "malformed"),
        (good.replace(b",sf\x00", b",sX\x00"), "malformed"),   # a type tag python-osc cannot read
        (_msg("/VMC/Ext/Blend/Val", "Joy", 1.0).build().dgram.replace(b"Joy", b"J\xffy"), "malformed"),  # not UTF-8
        (big, "oversized"),
        (_msg("/VMC/Ext/Blend/Val", "Joy", 1).build().dgram, "bad arguments"),  # an int weight
        (_msg("/VMC/Ext/Bone/Pos", "Hips", 1.0, 2.0).build().dgram, "bad arguments"),
        (_msg("/VMC/Ext/Blend/Val", "Joy", float("nan")).build().dgram, "bad value"),
        (_msg("/VMC/Ext/Bone/Pos", "Head", *[0.0] * 7).build().dgram, "bad value"),  # zero quaternion
        (_msg("/VMC/Ext/Bone/Pos", "Tail", *[0.0] * 6, 1.0).build().dgram, "unknown bone"),
        (_msg("/VMC/Ext/Blend/Val", "x" * 300, 1.0).build().dgram, "name too long"),
        (_msg("/avatar/parameters/Foo", 1.0).build().dgram, "unknown address"),
    ]
    caplog.set_level(logging.WARNING, "posebridge.vmc_in")
    with VmcReceiver(0, bones=True, max_datagram=4000) as rx:
        raw = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        for data, _ in bad * 3:
            raw.sendto(data, ("127.0.0.1", rx.port))
        raw.sendto(good, ("127.0.0.1", rx.port))
        _wait(rx, 3 * len(bad) + 1)
        raw.close()
        st = rx.stats()
        got = merge(_pose({"aa": 0.0}), rx.received(), time.monotonic())
        assert rx._thread.is_alive()
    want: dict[str, int] = {}
    for _, reason in bad:
        want[reason] = want.get(reason, 0) + 3
    assert dict(st.dropped) == want
    assert got.expressions == {"aa": 0.5}          # the good datagram after all that still applies
    assert "n0" not in rx.received().expressions   # nothing of the oversized one was applied
    # One log line per reason (rate-limited), each naming the sender and the reason.
    lines = [r.getMessage() for r in caplog.records if r.name == "posebridge.vmc_in"]
    assert len(lines) == len(want), lines
    assert all(line.startswith("VMC in: dropped from 127.0.0.1:") for line in lines)
    assert {line.split("(")[1].split(")")[0] for line in lines} == set(want)


def test_default_cap_and_name_flood():
    st = VmcInState()
    st.add(b"#bundle\x00" + bytes(MAX_DATAGRAM_IN), "x:1", 0.0)   # over 64 KiB: never parsed
    flood = [_bundle(*[_msg("/VMC/Ext/Blend/Val", f"n{k}_{i}", 0.5) for i in range(40)]) for k in range(15)]
    for d in flood:
        st.add(d, "x:1", 1.0)
    st.add(_bundle(_msg("/VMC/Ext/Blend/Apply")), "x:1", 1.0)
    assert st.stats().dropped == {"oversized": 1, "too many names": 600 - MAX_NAMES}
    assert len(st.received().expressions) == MAX_NAMES
    assert st.stats().summary() == ("17 datagrams (90 kB), 1 applies, 0 bones; dropped: oversized 1, "
                                    "too many names 88")


def test_a_flood_past_the_rate_is_dropped_unparsed_then_the_next_second_is_taken():
    st = VmcInState(max_rate=10)
    val = _bundle(_msg("/VMC/Ext/Blend/Val", "A", 0.5), _msg("/VMC/Ext/Blend/Apply"))
    for i in range(25):
        st.add(val, "x:1", 5.0 + i * 0.01)
    assert st.stats().dropped == {"flood": 15} and st.stats().applies == 10
    st.add(val, "x:1", 6.0)
    assert st.stats().applies == 11 and st.stats().datagrams == 26


def test_age_limit_drops_stale_values_name_by_name():
    st = VmcInState(bones=True, max_age=0.5)
    apply = _msg("/VMC/Ext/Blend/Apply")
    st.add(_bundle(_msg("/VMC/Ext/Blend/Val", "Blink", 1.0), _msg("/VMC/Ext/Blend/Val", "A", 0.5), apply),
           "phone:1", 10.0)
    st.add(_msg("/VMC/Ext/Bone/Pos", "Neck", 0.0, 0.0, 0.0, 0.0, 0.6, 0.0, 0.8).build().dgram, "phone:1", 10.0)
    ours = _pose({"blink": 0.0, "aa": 0.0})
    fresh = merge(ours, st.received(), 10.5)
    assert fresh.expressions == {"blink": 1.0, "aa": 0.5}
    np.testing.assert_allclose(np.abs(fresh.rotation("neck")), [0.0, 0.6, 0.0, 0.8], atol=1e-6)
    # The tracker stopped: past the age limit our own face and neck come back.
    assert merge(ours, st.received(), 10.51) is ours
    # Only what is sent again stays.
    st.add(_bundle(_msg("/VMC/Ext/Blend/Val", "A", 0.25), apply), "phone:1", 10.4)
    assert merge(ours, st.received(), 10.8).expressions == {"blink": 0.0, "aa": 0.25}
    r = st.received().fresh(10.8)
    assert set(r.expressions) == {"aa"} and not r.bones


def test_a_stopped_sender_stops_counting_on_the_live_receiver():
    with VmcReceiver(0, max_age=0.2) as rx:
        c = SimpleUDPClient("127.0.0.1", rx.port)
        c.send_message("/VMC/Ext/Blend/Val", ["Blink", 1.0])
        c.send_message("/VMC/Ext/Blend/Apply", [])
        _wait(rx, 2)
        sent = rx.stats().last_arrival
        assert merge(_pose({"blink": 0.0}), rx.received(), sent).expressions == {"blink": 1.0}
        time.sleep(0.3)
        ours = _pose({"blink": 0.0})
        assert merge(ours, rx.received(), time.monotonic()) is ours


def test_stop_releases_the_port_and_a_busy_port_is_one_line():
    rx = VmcReceiver(0).start()
    port = rx.port
    with pytest.raises(UserError) as e:
        VmcReceiver(port)
    assert "\n" not in str(e.value) and f"127.0.0.1:{port}" in str(e.value)
    rx.stop()
    assert not rx._thread.is_alive()
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.bind(("127.0.0.1", port))   # free again
    s.close()
    rx.stop()                     # idempotent


def test_merge_with_nothing_received_is_the_pose_itself():
    ours = _pose({"aa": 0.5})
    assert merge(ours, Received(), 0.0) is ours
    with pytest.raises(ValueError):
        VmcInState(max_age=0)


def test_our_own_vmc_target_on_the_vmc_in_port_is_refused_in_one_line():
    check_no_loop("127.0.0.1", 39540, [("127.0.0.1", 39539), ("10.0.0.5", 39540)])
    for host, target in (("127.0.0.1", ("localhost", 39540)), ("0.0.0.0", ("192.168.1.2", 39540)),
                         ("127.0.0.1", ("127.0.0.1", 39540))):
        with pytest.raises(UserError) as e:
            check_no_loop(host, 39540, [("127.0.0.1", 39539), target])
        assert "\n" not in str(e.value) and "its own stream" in str(e.value)


def _forward(q: np.ndarray) -> np.ndarray:
    """Where a bone turned by ``q`` (VRM1 normalized) looks, from its rest (+Z ahead)."""
    return quat.rotate(np.asarray(q, float), np.array([0.0, 0.0, 1.0]))


def test_eye_bones_become_the_poses_eyes_in_vrm1_and_win_over_ours():
    """LeftEye/RightEye (Unity local rotations, as VMC's bones are) go to ``Pose.eyes``: the body
    skeleton solves no eye bones, ``eyes`` is where our gaze's are. Unity is left-handed with +X the
    avatar's right: ``Quaternion.Euler(0, 12, 0) * forward = (sin 12°, 0, cos 12°)`` looks to the
    avatar's right, ``Quaternion.Euler(-9, 0, 0) * forward = (0, sin 9°, cos 9°)`` looks up."""
    s12, c12 = math.sin(math.radians(6)), math.cos(math.radians(6))       # half angles
    s9, c9 = math.sin(math.radians(-4.5)), math.cos(math.radians(-4.5))
    st = VmcInState(bones=True, max_age=0.5)
    st.add(_bundle(_msg("/VMC/Ext/Bone/Pos", "LeftEye", 1.0, 2.0, 3.0, 0.0, s12, 0.0, c12),
                   _msg("/VMC/Ext/Bone/Pos", "righteye", 0.0, 0.0, 0.0, s9, 0.0, 0.0, c9)), "phone:1", 10.0)
    assert st.stats().bones == 2 and not st.stats().dropped
    # A pose without eyes (no face of ours, or an expression lookAt) gets theirs.
    bare = _pose({"aa": 0.5})
    got = merge(bare, st.received(), 10.2)
    assert set(got.eyes) == {"leftEye", "rightEye"} and bare.eyes is None
    # VRM1 normalized: the avatar's right is -X (CONTRACT.md's frames table).
    np.testing.assert_allclose(_forward(got.eyes["leftEye"]), [-math.sin(math.radians(12)), 0.0,
                                                               math.cos(math.radians(12))], atol=1e-6)
    np.testing.assert_allclose(_forward(got.eyes["rightEye"]), [0.0, math.sin(math.radians(9)),
                                                                math.cos(math.radians(9))], atol=1e-6)
    # The body, the expressions and the hips are ours, untouched.
    assert got.rotations is bare.rotations and got.expressions == {"aa": 0.5}
    np.testing.assert_array_equal(got.hips_position, bare.hips_position)
    # Ours (the face tracked): theirs win, each with the sign nearest ours; an eye they do not send stays ours.
    ours = replace(bare, eyes={"leftEye": np.array([0.0, 0.0, 0.0, -1.0])})
    st2 = VmcInState(bones=True)
    st2.add(_msg("/VMC/Ext/Bone/Pos", "LeftEye", 0.0, 0.0, 0.0, 0.0, s12, 0.0, c12).build().dgram, "phone:1", 10.0)
    won = merge(ours, st2.received(), 10.0)
    np.testing.assert_allclose(won.eyes["leftEye"], [0.0, s12, 0.0, -c12], atol=1e-6)
    assert set(won.eyes) == {"leftEye"}
    np.testing.assert_array_equal(ours.eyes["leftEye"], [0.0, 0.0, 0.0, -1.0])   # merge is pure
    # The age limit, as for every bone: past it our own eyes come back.
    assert merge(ours, st.received(), 10.51) is ours
    # Not taken unless bones are.
    off = VmcInState()
    off.add(_msg("/VMC/Ext/Bone/Pos", "LeftEye", 0.0, 0.0, 0.0, 0.0, s12, 0.0, c12).build().dgram, "phone:1", 10.0)
    assert merge(bare, off.received(), 10.0) is bare and off.stats().dropped == {"unused": 1}


def test_another_posebridges_eye_bones_round_trip():
    """Our own VmcSender's eye bones (issue 16's "eye bones as bones") back into Pose.eyes: the one
    frame conversion, there and back, within float32."""
    from posebridge.solving import look_at_eyes
    theirs = replace(_pose({"blink": 0.5}, seed=4),
                     eyes={"leftEye": quat.normalize(np.array([0.05, 0.12, 0.0, 0.99])),
                           "rightEye": quat.normalize(np.array([-0.07, 0.1, 0.01, 0.99]))})
    with VmcReceiver(0, bones=True) as rx:
        sender = VmcSender([("127.0.0.1", rx.port)], SKEL, eyes=look_at_eyes(None))
        try:
            sender.send(theirs)
            n = len(sender.encoder.encode(theirs, 0.0))
        finally:
            sender.close()
        _wait(rx, n)
        got = merge(_pose(None, seed=5), rx.received(), time.monotonic())
    assert rx.stats().bones == len(SKEL.names) + 2
    for e in ("leftEye", "rightEye"):
        np.testing.assert_allclose(got.eyes[e], theirs.eyes[e], atol=1e-6)


#: Unity local rotations a face tracker sends for the eyes (each held ~1 s): looks right, up-left, down.
EYE_STREAM = [
    {"LeftEye": (0.0, 0.104528, 0.0, 0.994522), "RightEye": (0.0, 0.087156, 0.0, 0.996195)},
    {"LeftEye": (-0.061049, -0.078459, 0.0, 0.995046), "RightEye": (-0.052336, -0.069756, 0.0, 0.996190)},
    {"LeftEye": (0.078459, 0.0, 0.0, 0.996917), "RightEye": (0.078459, 0.0, 0.0, 0.996917)},
]


@pytest.mark.parametrize("mirror", [False, True], ids=["plain", "mirrored"])
def test_a_run_passes_received_eye_bones_to_its_vmc_output(tmp_path, oscdump, mirror):
    """A real ``posebridge run`` (the bundled sample: a body and no face of ours) with ``--vmc-in``
    and ``--vmc`` to oscdump: the eye bones a tracker sends with python-osc leave our VMC sender as
    they were sent (within 1e-5: float32 and oscdump's six decimals), at our avatar's eye offsets,
    mirrored run or not (``--mirror`` flips our camera's person, not another Performer's bones);
    once the tracker stops and its values age out, the eyes go to rest once, as ours do."""
    from test_run import _read_banner, _start
    from posebridge.solving import look_at_eyes
    from posebridge.sources import SAMPLE_RECORDING
    port_in = _free_port()
    p = _start(["run", "--source", str(SAMPLE_RECORDING), "--loop", "--no-ws", "--vmc", f"127.0.0.1:{oscdump.port}",
                "--vmc-in", str(port_in), "--duration", "30", "--log-interval", "0", *(["--mirror"] if mirror else [])],
               tmp_path)
    try:
        _read_banner(p)
        c = SimpleUDPClient("127.0.0.1", port_in)
        for held in EYE_STREAM:
            end = time.monotonic() + 1.0
            while time.monotonic() < end:
                for name, q in held.items():
                    # The sender's own eye position (ignored: the position sent is our avatar's offset).
                    c.send_message("/VMC/Ext/Bone/Pos", [name, 1.0, 2.0, 3.0, *q])
                time.sleep(1 / 30)
        time.sleep(1.0)   # past the 0.5 s age limit
    finally:
        p.terminate()
        out, err = p.communicate(timeout=20)
    assert p.returncode == 0 and "Traceback" not in err, err
    frames = _frames(oscdump.messages(expect_t=10 ** 9, timeout=1.0))
    assert len(frames) >= 60
    rest = {e: v for e, v in look_at_eyes(None).items()}
    matched = {k: 0 for k in range(len(EYE_STREAM))}
    at_rest = 0
    for frame in frames:
        eyes = {m[2][0]: m[2][1:] for m in frame if m[0] == "/VMC/Ext/Bone/Pos" and m[2][0] in ("LeftEye", "RightEye")}
        assert "Head" in {m[2][0] for m in frame if m[0] == "/VMC/Ext/Bone/Pos"}
        if not eyes:
            continue
        assert set(eyes) == {"LeftEye", "RightEye"}, eyes
        for name, v in eyes.items():   # our avatar's eye offset from the head, in Unity's frame
            vrm = "leftEye" if name == "LeftEye" else "rightEye"
            np.testing.assert_allclose(v[:3], rest[vrm] * [-1.0, 1.0, 1.0], atol=1e-5)
        got = np.array([eyes["LeftEye"][3:], eyes["RightEye"][3:]])
        hits = [k for k, held in enumerate(EYE_STREAM)
                if np.abs(got - np.array([held["LeftEye"], held["RightEye"]])).max() <= 1e-5]
        if hits:
            matched[hits[0]] += 1
        else:   # nothing in between: only the one rest frame after the stream stopped
            np.testing.assert_allclose(got, [[0, 0, 0, 1], [0, 0, 0, 1]], atol=1e-6)
            at_rest += 1
    assert all(n >= 5 for n in matched.values()), matched
    assert at_rest >= 1
    assert "VMC in on 127.0.0.1:" in out and " 0 bones" not in out


def _free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]

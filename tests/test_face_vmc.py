"""Face over VMC (issue 16): ``/VMC/Ext/Blend/Val`` for every expression of every frame, then one
``/VMC/Ext/Blend/Apply``, in real datagrams on loopback read by oscdump (liblo, C) and python-osc.

The expected names are the VRM specs' own tables written out here, not taken from our code: VRM 1.0
preset → VRM 0.x BlendShapePreset (UniVRM's enum spelling) for the default ``vrm0`` names; ARKit's
52 blend shape names (Apple's ARFaceAnchor.BlendShapeLocation) for ``arkit``.
"""
from __future__ import annotations


import numpy as np
import pytest
from pythonosc.osc_bundle import OscBundle

from posebridge.core.bones import NAMES
from posebridge.core.pose import Pose
from posebridge.core.skeleton import default_skeleton
from posebridge.protocols.vmc import MAX_DATAGRAM, PROFILES, VmcEncoder, get_profile
from test_vmc import _frames, _random_poses, oscdump, send_and_capture  # noqa: F401  (oscdump: a fixture)

#: VRM 1.0 preset → VRM 0.x preset, from the two specs (VRMC_vrm-1.0 expressions.md's migration
#: table; VRM 0.x's BlendShapePreset). ``surprised`` is new in 1.0 and keeps its name.
VRM1_TO_VRM0 = {"aa": "A", "ih": "I", "ou": "U", "ee": "E", "oh": "O", "blink": "Blink", "blinkLeft": "Blink_L",
                "blinkRight": "Blink_R", "happy": "Joy", "angry": "Angry", "sad": "Sorrow", "relaxed": "Fun",
                "surprised": "Surprised", "lookUp": "LookUp", "lookDown": "LookDown", "lookLeft": "LookLeft",
                "lookRight": "LookRight", "neutral": "Neutral"}
#: Apple ARKit's 52 blend shape locations.
ARKIT = """browDownLeft browDownRight browInnerUp browOuterUpLeft browOuterUpRight cheekPuff cheekSquintLeft
cheekSquintRight eyeBlinkLeft eyeBlinkRight eyeLookDownLeft eyeLookDownRight eyeLookInLeft eyeLookInRight
eyeLookOutLeft eyeLookOutRight eyeLookUpLeft eyeLookUpRight eyeSquintLeft eyeSquintRight eyeWideLeft eyeWideRight
jawForward jawLeft jawOpen jawRight mouthClose mouthDimpleLeft mouthDimpleRight mouthFrownLeft mouthFrownRight
mouthFunnel mouthLeft mouthLowerDownLeft mouthLowerDownRight mouthPressLeft mouthPressRight mouthPucker mouthRight
mouthRollLower mouthRollUpper mouthShrugLower mouthShrugUpper mouthSmileLeft mouthSmileRight mouthStretchLeft
mouthStretchRight mouthUpperUpLeft mouthUpperUpRight noseSneerLeft noseSneerRight tongueOut""".split()

SKEL = default_skeleton()


def _face_poses(n: int, seed: int = 16) -> list[Pose]:
    """Random body poses with every VRM 1.0 preset, a custom expression and 51 perfect-sync names
    spelled as a VRM 0.x perfect-sync avatar does (``BlendShape.EyeBlinkLeft``), random weights."""
    rng = np.random.default_rng(seed)
    out = []
    for p in _random_poses(SKEL, n, seed):
        names = list(VRM1_TO_VRM0) + ["Tongue_Wiggle"] + ["BlendShape." + a[0].upper() + a[1:] for a in ARKIT[:-1]]
        p.expressions = {k: float(v) for k, v in zip(names, rng.uniform(0, 1, len(names)).round(4))}
        p.look_at = (float(rng.uniform(-20, 20)), float(rng.uniform(-10, 10)))
        out.append(p)
    return out


def _expected(pose: Pose, blend_names: str) -> dict[str, float]:
    out = {}
    for k, v in pose.expressions.items():
        if blend_names == "vrm0":
            out[VRM1_TO_VRM0.get(k, k)] = v
        elif blend_names == "vrm1":
            out[k] = v
        else:
            low = k.lower().removeprefix("blendshape.")
            match = [a for a in ARKIT if a.lower() == low]
            if match:
                out[match[0]] = v
    return out


@pytest.mark.parametrize("blend_names", ["vrm0", "vrm1", "arkit"])
def test_oscdump_gets_every_expression_named_by_the_profile_then_one_apply_per_frame(oscdump, blend_names):
    poses = _face_poses(30)
    datagrams, msgs = send_and_capture(poses, SKEL, oscdump, gap=0.006,
                                       profile=get_profile("default", blend_names))
    assert datagrams and max(map(len, datagrams)) <= MAX_DATAGRAM
    frames = _frames(msgs)
    assert len(frames) == len(poses), f"oscdump saw {len(frames)} of {len(poses)} frames"
    for pose, frame in zip(poses, frames):
        addresses = [m[0] for m in frame]
        assert addresses.count("/VMC/Ext/Blend/Apply") == 1
        vals = [(types, args) for address, types, args in frame if address == "/VMC/Ext/Blend/Val"]
        apply_at = addresses.index("/VMC/Ext/Blend/Apply")
        assert max(i for i, a in enumerate(addresses) if a == "/VMC/Ext/Blend/Val") < apply_at
        assert all(types == "sf" for types, _ in vals)
        got = {args[0]: args[1] for _, args in vals}
        assert len(got) == len(vals), "a name sent twice"
        want = _expected(pose, blend_names)
        assert set(got) == set(want)
        np.testing.assert_allclose([got[k] for k in want], list(want.values()), atol=1e-6)
    # python-osc, the second parser: the same datagrams, framed as bundles of at most 1500 bytes.
    per_frame = len(datagrams) // len(poses)
    first = [m for d in datagrams[:per_frame] for m in OscBundle(d)]
    assert sum(m.address == "/VMC/Ext/Blend/Apply" for m in first) == 1
    assert {m.params[0] for m in first if m.address == "/VMC/Ext/Blend/Val"} == set(_expected(poses[0], blend_names))
    print(f"{blend_names}: {per_frame} bundles per frame, largest {max(map(len, datagrams))} B")


def test_vrm0_names_are_the_default_and_the_arkit_profile_has_all_52():
    assert all(p.blend_names == "vrm0" for p in PROFILES.values())
    pose = Pose(0.0, True, tuple(SKEL.names), np.tile([0.0, 0, 0, 1], (len(SKEL.names), 1)), SKEL.rest[0],
                expressions={**{a.lower(): 0.5 for a in ARKIT}, "blink": 1.0})
    msgs = [m for d in VmcEncoder(SKEL, get_profile("extended", "arkit")).encode(pose, 0.0) for m in OscBundle(d)]
    assert sorted(m.params[0] for m in msgs if m.address == "/VMC/Ext/Blend/Val") == sorted(ARKIT)
    assert [m.params for m in msgs if m.address == "/VMC/Ext/OK"] == [[1, 3, 0, 1]]  # the base profile kept
    with pytest.raises(ValueError, match="unknown VMC blend shape names 'vrm2'.*vrm0, vrm1, arkit"):
        get_profile("default", "vrm2")


def test_a_frame_without_a_face_sends_no_blend_and_weights_are_clipped_to_0_1():
    names = tuple(SKEL.names)
    q = np.tile([0.0, 0, 0, 1], (len(names), 1))
    enc = VmcEncoder(SKEL)
    none = [m.address for d in enc.encode(Pose(0.0, True, names, q, SKEL.rest[0]), 0.0) for m in OscBundle(d)]
    assert not any(a.startswith("/VMC/Ext/Blend") for a in none)
    pose = Pose(0.0, True, names, q, SKEL.rest[0], expressions={"blink": 1.7, "aa": -0.2, "ou": float("nan"),
                                                                "笑い": 0.25})
    got = {m.params[0]: m.params[1] for d in enc.encode(pose, 0.0) for m in OscBundle(d)
           if m.address == "/VMC/Ext/Blend/Val"}
    assert got == {"Blink": 1.0, "A": 0.0, "U": 0.0, "笑い": 0.25}   # a custom name in UTF-8, as uOSC reads it


def test_all_55_bones_and_70_expressions_still_fit_1500_byte_bundles():
    names = tuple(NAMES)
    pose = Pose(0.0, True, names, np.tile([0.0, 0, 0, 1], (len(names), 1)), SKEL.rest[0],
                expressions={**{a: 0.1 for a in ARKIT}, **{k: 0.2 for k in VRM1_TO_VRM0}})
    datagrams = VmcEncoder(SKEL, get_profile("default", "vrm1")).encode(pose, 0.0)
    assert max(map(len, datagrams)) <= MAX_DATAGRAM
    msgs = [m for d in datagrams for m in OscBundle(d)]
    assert sum(m.address == "/VMC/Ext/Blend/Val" for m in msgs) == 70
    assert [m.address for m in msgs][-3:] == ["/VMC/Ext/Blend/Apply", "/VMC/Ext/OK", "/VMC/Ext/T"]


def test_names_no_receiver_could_take_are_left_out_and_never_break_the_frame():
    names = tuple(SKEL.names)
    pose = Pose(0.0, True, names, np.tile([0.0, 0, 0, 1], (len(names), 1)), SKEL.rest[0],
                expressions={"bad\ud800": 1.0, "nul\x00inside": 1.0, "x" * 5000: 1.0, "blink": 0.5})
    datagrams = VmcEncoder(SKEL).encode(pose, 0.0)
    assert max(map(len, datagrams)) <= MAX_DATAGRAM
    msgs = [m for d in datagrams for m in OscBundle(d)]
    assert [m.params for m in msgs if m.address == "/VMC/Ext/Blend/Val"] == [["Blink", 0.5]]
    assert sum(m.address == "/VMC/Ext/Blend/Apply" for m in msgs) == 1

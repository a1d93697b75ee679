"""The baked ``.vrm`` shows the expressions as a VRM player would (issue 16): isBinary and VRM 1.0's
overrideBlink/LookAt/Mouth rules (VRMC_vrm-1.0 expressions.md, as three-vrm's VRMExpressionManager
applies them) in the morph weights, and the material color and texture transform binds (VRM 1.0
``materialColorBinds``/``textureTransformBinds``, VRM 0.x ``materialValues``) as
KHR_animation_pointer channels on the materials' glTF colors and KHR_texture_transform.

The avatars are the fixture avatars with a face of known morph binds (``anim_helpers.face_avatar``:
targets blink, aa, blinkLeft, eyeBlinkLeft) and rules added here. Each file passes the Khronos
validator; three.js's AnimationMixer (with Needle's KHR_animation_pointer plugin for the materials)
plays it at the key times, and what it shows is compared with values worked out by hand from the
spec's rules (each frame's sum is written out in its comment).
"""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from anim_helpers import FACE_TARGETS, VRM0_AVATAR, VRM1_AVATAR, assert_valid, face_avatar, node, validate
from posebridge.core.pose import Pose
from posebridge.protocols.glb import Glb, read_glb
from posebridge.protocols.vrm import load_avatar
from posebridge.protocols.vrm_bake import write_baked_vrm
from posebridge.protocols.vrm_expressions import ExpressionRules, expression_rules, shown_weights

FPS = 10.0
#: The index of each morph target on the face mesh.
T = {name: i for i, name in enumerate(FACE_TARGETS)}


def _edit(src: Path, dst: Path, change) -> Path:
    """A copy of the .vrm ``src`` whose glTF JSON ``change(json)`` has edited (the BIN chunk as is)."""
    glb = read_glb(src)
    gl = json.loads(json.dumps(glb.json))
    change(gl)
    dst.write_bytes(Glb(gl, glb.bin).to_bytes())
    return dst


def _poses(avatar: Path, frames: list[dict[str, float]]) -> list[Pose]:
    """A still body, one frame per ``frames`` item (its expression weights), at ``k / FPS`` s."""
    skel = load_avatar(avatar).skeleton
    return [Pose(k / FPS, True, skel.names, np.tile([0.0, 0, 0, 1], (len(skel.names), 1)),
                 skel.rest[skel.index["hips"]].copy(), ex) for k, ex in enumerate(frames)]


def _play(baked: Path, n: int) -> dict:
    r = node("sample_baked.mjs", baked, "--times", json.dumps([k / FPS for k in range(n)]))
    assert "error" not in r, r
    assert not r["warnings"], r["warnings"]
    return r


# ---------------------------------------------------------------- VRM 1.0: overrides, isBinary, colors

def _vrm1_rules(gl: dict) -> None:
    ex = gl["extensions"]["VRMC_vrm"]["expressions"]
    pre = ex["preset"]
    pre["blinkLeft"]["isBinary"] = True
    pre.setdefault("happy", {}).update(overrideBlink="blend", materialColorBinds=[
        {"material": 0, "type": "color", "targetValue": [1.0, 0.0, 0.0, 1.0]},
        {"material": 99, "type": "color", "targetValue": [0.0, 0.0, 0.0, 1.0]}],   # no such material: left out
        textureTransformBinds=[{"material": 1, "scale": [2.0, 2.0], "offset": [0.5, 0.25]}])
    pre.setdefault("relaxed", {}).update(overrideBlink="blend")
    pre.setdefault("surprised", {}).update(isBinary=True, overrideBlink="block")
    pre.setdefault("angry", {}).update(overrideMouth="block", materialColorBinds=[
        {"material": 0, "type": "color", "targetValue": [0.0, 0.0, 1.0, 0.5]}],
        textureTransformBinds=[{"material": 2}])        # back to the identity from material 2's own transform
    gl["materials"][2]["pbrMetallicRoughness"]["baseColorTexture"]["extensions"] = {
        "KHR_texture_transform": {"offset": [0.1, 0.0], "scale": [2.0, 1.0]}}
    gl.setdefault("extensionsUsed", []).append("KHR_texture_transform")


#: (weights set, expected blink, aa, blinkLeft shown, material 0's base color RGBA).
VRM1_FRAMES = [
    ({"blink": 1.0, "aa": 0.6}, 1.0, 0.6, 0.0, [1, 1, 1, 1]),
    # happy blends blink: 1 − 0.8; its color: 1 + 0.8·([1,0,0,1] − 1)
    ({"blink": 1.0, "aa": 0.6, "happy": 0.8}, 0.2, 0.6, 0.0, [1, 0.2, 0.2, 1]),
    # surprised is binary: 0.4 outputs 0, so it blocks nothing
    ({"blink": 1.0, "aa": 0.6, "happy": 0.8, "surprised": 0.4}, 0.2, 0.6, 0.0, [1, 0.2, 0.2, 1]),
    # surprised 0.7 outputs 1 and blocks blink
    ({"blink": 1.0, "aa": 0.6, "surprised": 0.7}, 0.0, 0.6, 0.0, [1, 1, 1, 1]),
    # angry 0.3 > 0 blocks the mouth; its color: 1 + 0.3·([0,0,1,0.5] − 1)
    ({"blink": 1.0, "aa": 0.6, "angry": 0.3}, 1.0, 0.0, 0.0, [0.7, 0.7, 1, 0.85]),
    # blinkLeft is binary: 0.4 → 0, 0.9 → 1
    ({"blink": 1.0, "blinkLeft": 0.4}, 1.0, 0.0, 0.0, [1, 1, 1, 1]),
    ({"blink": 1.0, "blinkLeft": 0.9}, 1.0, 0.0, 1.0, [1, 1, 1, 1]),
    # happy 0.8 scales blinkLeft's 1 to 0.2, and a binary expression under 1 shows 0
    ({"blink": 1.0, "blinkLeft": 0.9, "happy": 0.8}, 0.2, 0.0, 0.0, [1, 0.2, 0.2, 1]),
    # the amounts add (0.5 + 0.7 ≥ 1 → blink × 0; a product of factors would show 0.15)
    ({"blink": 1.0, "happy": 0.5, "relaxed": 0.7}, 0.0, 0.0, 0.0, [1, 0.5, 0.5, 1]),
    # both colors: 1 + 0.5·([1,0,0,1] − 1) + 0.5·([0,0,1,0.5] − 1), clipped to [0, 1]
    ({"blink": 0.5, "aa": 1.0, "happy": 0.5, "angry": 0.5}, 0.25, 0.0, 0.0, [0.5, 0.0, 0.5, 0.75]),
]


def test_vrm1_bake_shows_override_rules_binary_and_material_colors(tmp_path):
    avatar = _edit(face_avatar(VRM1_AVATAR, tmp_path / "face.vrm"), tmp_path / "rules.vrm", _vrm1_rules)
    assert read_glb(avatar).json["materials"][0]["pbrMetallicRoughness"].get("baseColorFactor", [1] * 4) == [1, 1, 1, 1]
    baked = tmp_path / "baked.vrm"
    write_baked_vrm(baked, load_avatar(avatar), _poses(avatar, [f[0] for f in VRM1_FRAMES]))
    assert_valid(validate(baked))
    gl = read_glb(baked).json
    assert "KHR_animation_pointer" in gl["extensionsUsed"] and "KHR_animation_pointer" not in gl.get("extensionsRequired", [])
    pointers = [c["target"]["extensions"]["KHR_animation_pointer"]["pointer"]
                for c in gl["animations"][-1]["channels"] if c["target"]["path"] == "pointer"]
    tt = "/materials/1/pbrMetallicRoughness/baseColorTexture/extensions/KHR_texture_transform"
    tt2 = tt.replace("/materials/1/", "/materials/2/")
    assert pointers == ["/materials/0/pbrMetallicRoughness/baseColorFactor", f"{tt}/offset", f"{tt}/scale",
                        f"{tt2}/offset", f"{tt2}/scale"]
    assert gl["materials"][1]["pbrMetallicRoughness"]["baseColorTexture"]["extensions"] == {"KHR_texture_transform": {}}
    assert "KHR_texture_transform" in gl["extensionsUsed"]
    r = _play(baked, len(VRM1_FRAMES))
    face = np.array(r["morphs"]["Face"])
    want = np.array([f[1:4] for f in VRM1_FRAMES])
    np.testing.assert_allclose(face[:, [T["blink"], T["aa"], T["blinkLeft"]]], want, atol=1e-6)
    np.testing.assert_allclose(r["colors"]["0"]["baseColor"], [f[4] for f in VRM1_FRAMES], atol=1e-6)
    # happy's texture transform on material 1: scale 1 + h·(2 − 1), offset h·(0.5, 0.25)
    happy = np.array([f[0].get("happy", 0.0) for f in VRM1_FRAMES])
    np.testing.assert_allclose(r["colors"]["1"]["map"], np.column_stack([1 + happy, 1 + happy, 0.5 * happy, 0.25 * happy]),
                               atol=1e-6)
    for other in ("1", "2"):          # materials no color binds reach keep their color
        assert r["colors"][other]["baseColor"] == [r["colors"][other]["baseColor"][0]] * len(VRM1_FRAMES)
    # angry's on material 2, from its own (2, 1) scale and (0.1, 0) offset: 2 − a, 1; 0.1 − 0.1·a, 0
    angry = np.array([f[0].get("angry", 0.0) for f in VRM1_FRAMES])
    np.testing.assert_allclose(r["colors"]["2"]["map"], np.column_stack([2 - angry, np.ones_like(angry),
                                                                         0.1 - 0.1 * angry, 0 * angry]), atol=1e-6)


# ---------------------------------------------------------------- VRM 0.x: isBinary and materialValues

def _vrm0_rules(gl: dict) -> None:
    # The player (Needle's plugin) finds an animated material by a name without dots: "0.5" → "0_5".
    for m in gl["materials"]:
        m["name"] = m["name"].replace(".", "_")
    groups = gl["extensions"]["VRM"]["blendShapeMaster"]["blendShapeGroups"]
    joy = next(g for g in groups if g["presetName"] == "joy")
    # VRM 0.x has no override rules: a 1.0 key on a group is not read.
    joy.update(isBinary=True, overrideBlink="block", materialValues=[
        {"materialName": "Standard_Emission_0_5", "propertyName": "_EmissionColor", "targetValue": [1.0, 0.0, 0.0, 1.0]},
        {"materialName": "Unlit_Linear_0_5", "propertyName": "_Color", "targetValue": [0.0, 1.0, 0.0, 1.0]},
        {"materialName": "Unlit_Linear_0_5", "propertyName": "_MainTex_ST", "targetValue": [2.0, 2.0, 0.0, 0.0]},
        {"materialName": "NoSuchMaterial", "propertyName": "_Color", "targetValue": [0.0, 0.0, 0.0, 1.0]}])
    next(g for g in groups if g["presetName"] == "a")["isBinary"] = True


#: (weights set, expected blink, aa shown, Standard_Emission_0_5's emissive, Unlit_Linear_0_5's color).
E0, C0 = 0.214041144, 0.5          # the materials' own emissiveFactor and baseColorFactor
VRM0_FRAMES = [
    ({"blink": 1.0, "aa": 0.4}, 1.0, 0.0, [E0] * 3, [C0, C0, C0, 1]),              # a binary: 0.4 → 0
    ({"blink": 1.0, "aa": 0.7, "happy": 0.4}, 1.0, 1.0, [E0] * 3, [C0, C0, C0, 1]),  # joy binary: 0.4 → 0
    # joy 0.6 → 1: no override in 0.x (blink stays 1); the colors reach their targets
    ({"blink": 1.0, "aa": 0.7, "happy": 0.6}, 1.0, 1.0, [1, 0, 0], [0, 1, 0, 1]),
]


def test_vrm0_bake_shows_binary_groups_and_material_values(tmp_path):
    avatar = _edit(face_avatar(VRM0_AVATAR, tmp_path / "face.vrm"), tmp_path / "rules.vrm", _vrm0_rules)
    mats = [m["name"] for m in read_glb(avatar).json["materials"]]
    emission, unlit = mats.index("Standard_Emission_0_5"), mats.index("Unlit_Linear_0_5")
    baked = tmp_path / "baked.vrm"
    write_baked_vrm(baked, load_avatar(avatar), _poses(avatar, [f[0] for f in VRM0_FRAMES]))
    assert_valid(validate(baked), ("INVALID_EXTENSION_NAME_FORMAT",))   # VRM 0.x's "VRM" itself
    gl = read_glb(baked).json
    pointers = [c["target"]["extensions"]["KHR_animation_pointer"]["pointer"]
                for c in gl["animations"][-1]["channels"] if c["target"]["path"] == "pointer"]
    # _MainTex_ST moves no texture here: Unlit_Linear_0_5 has none
    assert pointers == [f"/materials/{emission}/emissiveFactor", f"/materials/{unlit}/pbrMetallicRoughness/baseColorFactor"]
    assert "KHR_texture_transform" not in gl["extensionsUsed"]
    r = _play(baked, len(VRM0_FRAMES))
    face = np.array(r["morphs"]["Face"])
    np.testing.assert_allclose(face[:, [T["blink"], T["aa"]]], [f[1:3] for f in VRM0_FRAMES], atol=1e-6)
    np.testing.assert_allclose(r["colors"][str(emission)]["emissive"], [f[3] for f in VRM0_FRAMES], atol=1e-6)
    np.testing.assert_allclose(r["colors"][str(unlit)]["baseColor"], [f[4] for f in VRM0_FRAMES], atol=1e-6)


# ---------------------------------------------------------------- the rule itself

def test_shown_weights_follow_three_vrm_for_every_group():
    """lookAt and mouth groups too (the face mesh binds no look expression), and an expression
    with several overrides: angry blends lookAt and blocks blink at once."""
    rules = {n: ExpressionRules() for n in ("blink", "lookUp", "lookLeft", "aa", "oh")}
    rules["angry"] = ExpressionRules(override_blink="block", override_look_at="blend")
    rules["sad"] = ExpressionRules(is_binary=True, override_mouth="blend")
    w = {"blink": np.array([1.0, 1.0, 0.3]), "lookUp": np.array([1.0, 0.5, 0.5]),
         "lookLeft": np.array([0.2, 0.2, 0.2]), "aa": np.array([0.8, 0.8, 0.8]), "oh": np.array([0.4, 0.4, 0.4]),
         "angry": np.array([0.0, 0.25, 0.25]), "sad": np.array([0.5, 0.51, 0.0]), "notOnTheAvatar": np.ones(3)}
    got = shown_weights(w, rules)
    assert set(got) == set(rules)
    np.testing.assert_allclose(got["blink"], [1.0, 0.0, 0.0])              # angry > 0 blocks
    np.testing.assert_allclose(got["lookUp"], [1.0, 0.375, 0.375])        # × (1 − 0.25)
    np.testing.assert_allclose(got["lookLeft"], [0.2, 0.15, 0.15])
    np.testing.assert_allclose(got["aa"], [0.8, 0.0, 0.8])                # sad 0.51 → 1 blends the mouth out
    np.testing.assert_allclose(got["oh"], [0.4, 0.0, 0.4])
    np.testing.assert_allclose(got["sad"], [0.0, 1.0, 0.0])
    np.testing.assert_allclose(got["angry"], w["angry"])                  # not in a group: as set


def test_expression_rules_read_both_versions(tmp_path):
    a1 = read_glb(_edit(face_avatar(VRM1_AVATAR, tmp_path / "f1.vrm"), tmp_path / "r1.vrm", _vrm1_rules)).json
    r1 = expression_rules(a1)
    assert r1["happy"] == ExpressionRules(override_blink="blend", colors=((0, "color", (1.0, 0.0, 0.0, 1.0)),),
                                          textures=((1, (2.0, 2.0), (0.5, 0.25)),))
    assert r1["surprised"] == ExpressionRules(is_binary=True, override_blink="block")
    assert r1["blinkLeft"].is_binary and r1["blink"] == ExpressionRules()
    # Values outside the spec are shown as three-vrm shows them: an unknown override acts as none,
    # a bind without a material the file has or with a bad target is left out.
    def odd(gl):
        _vrm1_rules(gl)
        sad = gl["extensions"]["VRMC_vrm"]["expressions"]["preset"].setdefault("sad", {})
        sad.update(overrideMouth="sometimes", isBinary=1, materialColorBinds=[
            {"material": 0, "type": "glow", "targetValue": [1, 1, 1, 1]},
            {"material": 0, "type": "color", "targetValue": [1, "red", 1]},
            {"material": True, "type": "color", "targetValue": [1, 1, 1]}],
            textureTransformBinds=[{"material": 0, "scale": [1, 2, 3]}, {"material": 2, "offset": [0.1, 0.2]}])
    r = expression_rules(read_glb(_edit(face_avatar(VRM1_AVATAR, tmp_path / "f2.vrm"), tmp_path / "r2.vrm", odd)).json)
    assert r["sad"] == ExpressionRules(is_binary=True, textures=((2, (1.0, 1.0), (0.1, 0.2)),))
    a0 = read_glb(_edit(face_avatar(VRM0_AVATAR, tmp_path / "f0.vrm"), tmp_path / "r0.vrm", _vrm0_rules)).json
    mats = [m["name"] for m in a0["materials"]]
    r0 = expression_rules(a0)
    assert r0["happy"] == ExpressionRules(is_binary=True, colors=(
        (mats.index("Standard_Emission_0_5"), "emissionColor", (1.0, 0.0, 0.0, 1.0)),
        (mats.index("Unlit_Linear_0_5"), "color", (0.0, 1.0, 0.0, 1.0))),
        # _MainTex_ST (2, 2, 0, 0): Unity's bottom-left offset 0 → glTF's top-left 1 − 0 − 2
        textures=((mats.index("Unlit_Linear_0_5"), (2.0, 2.0), (0.0, -1.0)),))
    assert r0["aa"] == ExpressionRules(is_binary=True)


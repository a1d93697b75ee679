"""One loader per VRM version (protocols/vrm0.py, protocols/vrm1.py) giving one normalized humanoid.

The oracle: each VRM 0.x fixture is migrated here to VRM 1.0 by the VRM 1.0 specification's rules,
written independently of the loaders — the scene turned half a turn about +Y (VRM 0.x faces −Z,
1.0 faces +Z), the thumb bones shifted one joint, blend shape groups become expressions (preset
names by the spec's migration table, mesh binds become node binds, weights 0–100 → 0–1),
firstPerson's lookAt becomes VRMC_vrm.lookAt (the offset's z negated). The two files describe the
same model, so both loaders must give the same normalized skeleton, bone nodes, expressions,
lookAt and binds.
"""
from __future__ import annotations

import copy
from pathlib import Path

import numpy as np
import pytest
from anim_helpers import face_avatar

from posebridge.core import quat
from posebridge.protocols import FormatError
from posebridge.protocols.glb import read_glb
from posebridge.protocols.vrm import load_avatar
from posebridge.protocols.vrm0 import VRM0
from posebridge.protocols.vrm1 import VRM1
from posebridge.protocols.vrm_expressions import expression_binds, parse

AVATARS = Path(__file__).with_name("fixtures") / "avatars"
VRM0_FILES = ["addon_minimal_vrm0.vrm", "univrm_EmissionMigration_v0.107.0.vrm"]

# The VRM 1.0 specification's migration tables (vrm-specification, VRMC_vrm-1.0/humanoid.md and
# expressions.md), written out here as the oracle.
THUMBS = {"leftThumbProximal": "leftThumbMetacarpal", "leftThumbIntermediate": "leftThumbProximal",
          "rightThumbProximal": "rightThumbMetacarpal", "rightThumbIntermediate": "rightThumbProximal"}
PRESETS = {"neutral": "neutral", "a": "aa", "i": "ih", "u": "ou", "e": "ee", "o": "oh", "blink": "blink",
           "joy": "happy", "angry": "angry", "sorrow": "sad", "fun": "relaxed", "lookup": "lookUp",
           "lookdown": "lookDown", "lookleft": "lookLeft", "lookright": "lookRight", "blink_l": "blinkLeft",
           "blink_r": "blinkRight", "surprised": "surprised"}
TURN = np.diag([-1.0, 1.0, -1.0, 1.0])      # half a turn about +Y


def _migrate(js: dict) -> dict:
    """The VRM 1.0 JSON of the same model (see the module docstring)."""
    js = copy.deepcopy(js)
    for nd in js["nodes"]:
        if "translation" in nd:
            x, y, z = nd["translation"]
            nd["translation"] = [-x, y, -z]
        if "rotation" in nd:
            x, y, z, w = nd["rotation"]
            nd["rotation"] = [-x, y, -z, w]
        if "matrix" in nd:
            m = np.asarray(nd["matrix"], dtype=np.float64).reshape(4, 4).T
            nd["matrix"] = (TURN @ m @ TURN).T.reshape(-1).tolist()
    v0 = js["extensions"].pop("VRM")
    nodes_of = {}
    for i, nd in enumerate(js["nodes"]):
        if "mesh" in nd:
            nodes_of.setdefault(nd["mesh"], []).append(i)
    preset, custom = {}, {}
    for g in v0["blendShapeMaster"]["blendShapeGroups"]:
        p = PRESETS.get(g.get("presetName", "unknown").lower())
        into, name = (preset, p) if p else (custom, g["name"])
        into.setdefault(name, {"isBinary": g.get("isBinary", False), "morphTargetBinds": [
            {"node": n, "index": b["index"], "weight": b["weight"] / 100.0}
            for b in g.get("binds", []) for n in nodes_of.get(b["mesh"], [])]})
    fp = v0["firstPerson"]
    o = fp["firstPersonBoneOffset"]
    look = {"type": {"Bone": "bone", "BlendShape": "expression"}[fp["lookAtTypeName"]],
            "offsetFromHeadBone": [o["x"], o["y"], -o["z"]]}
    for old, new in (("lookAtHorizontalInner", "rangeMapHorizontalInner"), ("lookAtHorizontalOuter", "rangeMapHorizontalOuter"),
                     ("lookAtVerticalDown", "rangeMapVerticalDown"), ("lookAtVerticalUp", "rangeMapVerticalUp")):
        look[new] = {"inputMaxValue": fp[old]["xRange"], "outputScale": fp[old]["yRange"]}
    js["extensions"]["VRMC_vrm"] = {
        "specVersion": "1.0", "meta": {"name": v0["meta"].get("title", "migrated"), "licenseUrl": "https://vrm.dev/licenses/1.0/"},
        "humanoid": {"humanBones": {THUMBS.get(b["bone"], b["bone"]): {"node": b["node"]}
                                    for b in v0["humanoid"]["humanBones"]}},
        "expressions": {"preset": preset, "custom": custom}, "lookAt": look}
    js["extensionsUsed"] = [e for e in js.get("extensionsUsed", []) if e != "VRM"] + ["VRMC_vrm"]
    return js


def _write(glb, js: dict, path: Path) -> Path:
    glb.json = js
    path.write_bytes(glb.to_bytes())
    return path


@pytest.mark.parametrize("name", VRM0_FILES)
def test_vrm0_and_its_vrm1_migration_give_the_same_normalized_humanoid(tmp_path, name):
    glb = read_glb(AVATARS / name)
    js0 = glb.json
    js1 = _migrate(js0)
    a0 = load_avatar(AVATARS / name)
    a1 = load_avatar(_write(glb, js1, tmp_path / "migrated_vrm1.vrm"))
    assert (a0.version, a0.format, a1.version, a1.format) == (0, VRM0, 1, VRM1)
    assert a0.bone_nodes == a1.bone_nodes and len(a0.bone_nodes) == len(js0["extensions"]["VRM"]["humanoid"]["humanBones"])
    s0, s1 = a0.skeleton, a1.skeleton
    assert s0.names == s1.names
    if any(b["bone"] == "leftThumbProximal" for b in js0["extensions"]["VRM"]["humanoid"]["humanBones"]):
        assert "leftThumbMetacarpal" in s0.names          # 0.x's proximal thumb is 1.0's metacarpal
    np.testing.assert_array_equal(s0.parents, s1.parents)
    for field in ("rest", "markers", "marker_bone"):
        np.testing.assert_allclose(getattr(s0, field), getattr(s1, field), atol=1e-9, err_msg=field)
    assert s0.tips.keys() == s1.tips.keys()
    for k in s0.tips:
        np.testing.assert_allclose(s0.tips[k], s1.tips[k], atol=1e-9)
    # A humanoid that faces +Z: the left hand is at +X in normalized space, whatever the file's version.
    assert s0.rest[s0.index["leftHand"], 0] > 0.1
    # The same expressions (names, lookAt, perfect-sync map) and the same binds.
    e0, e1 = a0.expressions, a1.expressions
    assert set(e0.names) == set(e1.names) and e0.look_at == e1.look_at and e0.perfect_sync == e1.perfect_sync
    assert e0 == parse(js0) and e1 == parse(js1)
    assert expression_binds(js0) == expression_binds(js1)
    # The file spaces differ by the turn; the loader converts a VRM 0.x file's positions.
    for bone, n in a0.bone_nodes.items():
        np.testing.assert_allclose(VRM0.to_normalized_position(a0.node_world[n, :3, 3]), a1.node_world[n, :3, 3],
                                   atol=1e-9, err_msg=bone)


def test_blend_shape_binds_migrate_to_the_same_node_binds(tmp_path):
    """No fixture binds a morph target: anim_helpers.face_avatar gives the UniVRM one a face whose
    blend shape groups bind it (weight 100 on 0.x's scale); both files give the same node binds."""
    js0 = read_glb(face_avatar(AVATARS / "univrm_EmissionMigration_v0.107.0.vrm", tmp_path / "face0.vrm")).json
    face = next(i for i, n in enumerate(js0["nodes"]) if n.get("name") == "Face")
    binds = expression_binds(js0)
    assert binds["blink"] == (False, [(face, 0, 1.0)]) and binds["eyeBlinkLeft"] == (False, [(face, 3, 1.0)])
    assert binds == expression_binds(_migrate(js0))


def test_each_space_conversion_is_the_half_turn_or_the_identity():
    rng = np.random.default_rng(3)
    p = rng.normal(size=(20, 3))
    q = quat.normalize(rng.normal(size=(20, 4)))
    turn = np.array([0.0, 1.0, 0.0, 0.0])          # 180° about +Y
    np.testing.assert_allclose(VRM0.to_normalized_position(p), quat.rotate(turn, p), atol=1e-12)
    np.testing.assert_allclose(VRM0.from_normalized_position(VRM0.to_normalized_position(p)), p, atol=1e-12)
    want = quat.mul(quat.mul(turn, q), quat.conj(turn))   # the same visual rotation, seen from the turned frame
    got = VRM0.from_normalized_rotation(q)
    assert np.all(np.abs(np.sum(got * want, axis=-1)) > 1 - 1e-12)
    for f in (VRM1.to_normalized_position, VRM1.from_normalized_position, VRM1.from_normalized_rotation):
        np.testing.assert_array_equal(f(q), q)


def test_the_version_is_chosen_once_and_a_bad_extension_is_one_line(tmp_path):
    glb = read_glb(AVATARS / "addon_minimal_vrm0.vrm")
    js0 = glb.json
    both = _migrate(js0)
    both["extensions"]["VRM"] = js0["extensions"]["VRM"]   # VRMC_vrm wins, as three-vrm reads it
    assert load_avatar(_write(glb, both, tmp_path / "both.vrm")).format is VRM1
    bad = copy.deepcopy(js0)
    bad["extensions"]["VRM"] = ["not", "an", "object"]
    path = _write(glb, bad, tmp_path / "bad.vrm")
    with pytest.raises(FormatError) as err:
        load_avatar(path)
    assert str(err.value) == f"{path}: extensions.VRM is not an object"
    none = copy.deepcopy(js0)
    del none["extensions"]["VRM"]
    path = _write(glb, none, tmp_path / "plain.vrm")
    with pytest.raises(FormatError, match="not a VRM model"):
        load_avatar(path)


@pytest.mark.parametrize("src", ["addon_minimal_vrm0.vrm", "addon_debug_robot_vrm1.vrm"])
def test_the_rest_pose_maps_to_the_files_own_rest_transforms(tmp_path, src):
    """On a rig whose every node has a random rest rotation under a scaled, turned root: identity
    normalized rotations are each bone node's own rest rotation, and the normalized rest hips are
    the hips node's own translation, as the file gives them (three-vrm's normalized → raw rig)."""
    from test_vrm_bake import _twisted_copy
    path = tmp_path / "twisted.vrm"
    _twisted_copy(AVATARS / src, path, root_scale=1.5)
    av = load_avatar(path)
    js = read_glb(path).json
    nodes = av.skeleton_nodes
    rest = np.array([js["nodes"][n]["rotation"] for n in nodes])
    raw = av.raw_rotations(np.tile(quat.IDENTITY, (2, len(nodes), 1)))
    assert raw.shape == (2, len(nodes), 4)
    assert np.all(np.abs(np.sum(raw * rest, axis=-1)) > 1 - 1e-9)
    hips = av.skeleton.rest[av.skeleton.index["hips"]]
    np.testing.assert_allclose(av.raw_hips_translation(hips), js["nodes"][av.bone_nodes["hips"]]["translation"], atol=1e-9)

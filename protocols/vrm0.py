"""The VRM 0.x loader: ``extensions.VRM`` (humanoid, blend shape groups, firstPerson's lookAt). A
VRM 0.x model faces −Z: its positions and rotations are turned half a turn about +Y into VRM1
normalized space (+Y up, faces +Z, metres) and back (``core.frames``).

Names are given in VRM 1.0's vocabulary: the thumb shifts one joint (``leftThumbProximal`` →
``leftThumbMetacarpal``…) and a blend shape group's ``presetName`` becomes the VRM 1.0 preset name
(``a`` → ``aa``…; for ``unknown``, the group's ``name`` as the avatar spells it). Blend shape
binds are (mesh, index, weight 0–100): every node showing that mesh gets the bind, weight / 100;
``materialValues`` colors (``_Color`` …) and ``_MainTex_ST`` become color and texture transform
binds on the materials of that name, values as given, as three-vrm reads them. VRM 0.x has no override rules.
lookAt: ``firstPerson``'s ``lookAtTypeName`` ``Bone`` | ``BlendShape`` and its degree maps
``lookAtHorizontalInner`` … (``xRange`` degrees, ``yRange`` output; curves read as linear, as
three-vrm does) and ``firstPersonBoneOffset`` (z negated: VRM 0.x faces −Z); missing values take
three-vrm's defaults.
"""
from __future__ import annotations

from posebridge.core.face_expressions import ExpressionTarget, LookAtSpec, perfect_sync_names
from posebridge.core.frames import vrm0_to_vrm1_position, vrm1_to_vrm0_position, vrm1_to_vrm0_rotation
from posebridge.protocols.vrm_version import ExpressionRules, VrmExpressionsError, VrmVersion, number, numbers, range_map

EXTENSION = "VRM"

#: VRM 0.x thumb names → VRM 1.0 (the thumb shifts one joint).
VRM0_TO_VRM1 = {
    "leftThumbProximal": "leftThumbMetacarpal", "leftThumbIntermediate": "leftThumbProximal",
    "rightThumbProximal": "rightThumbMetacarpal", "rightThumbIntermediate": "rightThumbProximal",
}

#: VRM 0.x presetName → VRM 1.0 preset name (VRM 1.0 spec's migration table).
VRM0_PRESETS: dict[str, str] = {
    "a": "aa", "i": "ih", "u": "ou", "e": "ee", "o": "oh", "blink": "blink", "blink_l": "blinkLeft",
    "blink_r": "blinkRight", "joy": "happy", "angry": "angry", "sorrow": "sad", "fun": "relaxed",
    "surprised": "surprised", "lookup": "lookUp", "lookdown": "lookDown", "lookleft": "lookLeft",
    "lookright": "lookRight", "neutral": "neutral",
}


def humanoid(ext: dict) -> dict[str, object]:
    """``humanoid.humanBones``: VRM 1.0 bone name → node, as given."""
    hb = ext.get("humanoid", {}).get("humanBones", [])
    return {VRM0_TO_VRM1.get(b.get("bone"), b.get("bone")): b.get("node") for b in hb if isinstance(b, dict)}


def _groups(ext: dict) -> list[tuple[str, dict]]:
    """(VRM 1.0 name, group) of every blend shape group with a name (checked objects)."""
    master = ext.get("blendShapeMaster")
    groups = master.get("blendShapeGroups") if isinstance(master, dict) else None
    if groups is None:
        return []
    if not isinstance(groups, list):
        raise VrmExpressionsError("VRM.blendShapeMaster.blendShapeGroups is not a list")
    out = []
    for g in groups:
        if not isinstance(g, dict):
            raise VrmExpressionsError("VRM.blendShapeMaster.blendShapeGroups holds a non-object")
        preset = str(g.get("presetName") or "unknown").lower()
        name = VRM0_PRESETS.get(preset) or (str(g["name"]) if g.get("name") else None)
        if name is not None:
            out.append((name, g))
    return out


def _look_at(fp) -> LookAtSpec:
    fp = fp or {}
    if not isinstance(fp, dict):
        raise VrmExpressionsError("VRM.firstPerson is not an object")
    kind = {"Bone": "bone", "BlendShape": "expression"}.get(fp.get("lookAtTypeName", "Bone"))
    if kind is None:
        raise VrmExpressionsError(f"VRM.firstPerson.lookAtTypeName is {fp.get('lookAtTypeName')!r}, "
                                  "not Bone or BlendShape")
    out = 10.0 if kind == "bone" else 1.0
    o = fp.get("firstPersonBoneOffset") or {}
    return LookAtSpec(kind, *(range_map(fp.get(k), out, "xRange", "yRange", k) for k in
                              ("lookAtHorizontalInner", "lookAtHorizontalOuter",
                               "lookAtVerticalDown", "lookAtVerticalUp")),
                      offset_from_head_bone=(number(o.get("x"), 0.0, "offset x"), number(o.get("y"), 0.06, "offset y"),
                                             0.0 - number(o.get("z"), 0.0, "offset z")))


def expressions(ext: dict) -> ExpressionTarget:
    """The blend shape groups' names (VRM 1.0 names for presets) and firstPerson's lookAt."""
    names = tuple(dict.fromkeys(name for name, _ in _groups(ext)))
    return ExpressionTarget(names, _look_at(ext.get("firstPerson")), perfect_sync_names(names))


def expression_binds(gltf: dict) -> dict[str, tuple[bool, list]]:
    """Each group's ``isBinary`` and binds as (node, index, weight 0–1), one per node showing the
    bound mesh; the first group of a name wins."""
    by_mesh: dict[int, list[int]] = {}
    for i, n in enumerate(gltf.get("nodes", [])):
        if isinstance(n.get("mesh"), int):
            by_mesh.setdefault(n["mesh"], []).append(i)
    out: dict[str, tuple[bool, list]] = {}
    for name, g in _groups(gltf["extensions"][EXTENSION]):
        if name in out:
            continue
        binds = [(node, b.get("index"), b.get("weight", 100.0) / 100.0) for b in g.get("binds") or []
                 if isinstance(b, dict) and isinstance(b.get("weight", 100.0), (int, float))
                 for node in by_mesh.get(b.get("mesh"), [])]
        out[name] = (bool(g.get("isBinary", False)), binds)
    return out


#: materialValues' propertyName → three-vrm's color bind type (its v0ExpressionMaterialColorMap;
#: ``_MainTex_ST`` is the texture transform).
COLOR_PROPERTIES = {"_Color": "color", "_EmissionColor": "emissionColor", "_ShadeColor": "shadeColor",
                    "_RimColor": "rimColor", "_OutlineColor": "outlineColor"}


def expression_rules(gltf: dict) -> dict[str, ExpressionRules]:
    """Each group's ``isBinary`` (VRM 0.x has no override rules) and its ``materialValues``: colors
    and the ``_MainTex_ST`` texture transform (its offset turned to glTF's top-left origin, as
    three-vrm and UniVRM's migration do), on every material of that ``materialName`` (glTF
    ``materials[].name``); the first group of a name wins (as :func:`expression_binds`)."""
    by_name: dict[str, list[int]] = {}
    for i, m in enumerate(gltf.get("materials", [])):
        if isinstance(m, dict) and isinstance(m.get("name"), str):
            by_name.setdefault(m["name"], []).append(i)
    out: dict[str, ExpressionRules] = {}
    for name, g in _groups(gltf["extensions"][EXTENSION]):
        if name in out:
            continue
        colors, textures = [], []
        for mv in g.get("materialValues") or []:
            if not isinstance(mv, dict):
                continue
            prop, mats = mv.get("propertyName"), by_name.get(mv.get("materialName"), [])
            if prop == "_MainTex_ST" and (st := numbers(mv.get("targetValue"), (4,))) is not None:
                # Unity's (scale u, v, offset u, v) from the bottom left → glTF UVs from the top left.
                textures += [(m, st[:2], (st[2], 1.0 - st[3] - st[1])) for m in mats]
            elif prop in COLOR_PROPERTIES and (v := numbers(mv.get("targetValue"), (3, 4))) is not None:
                colors += [(m, COLOR_PROPERTIES[prop], v) for m in mats]
        out[name] = ExpressionRules(bool(g.get("isBinary", False)), colors=tuple(colors), textures=tuple(textures))
    return out


VRM0 = VrmVersion(0, EXTENSION, humanoid, expressions, expression_binds, expression_rules,
                  vrm0_to_vrm1_position, vrm1_to_vrm0_position, vrm1_to_vrm0_rotation)

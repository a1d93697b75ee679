"""The VRM 1.0 loader: ``extensions.VRMC_vrm`` (humanoid, expressions, lookAt), already in VRM1
normalized space (+Y up, faces +Z, metres), so its space conversions are the identity.

Expressions: ``expressions.preset`` (keys are VRM 1.0 preset names) and ``expressions.custom`` (keys
are the avatar's own names), each with ``morphTargetBinds`` (node, index, weight 0–1) and
``isBinary``, ``overrideBlink/LookAt/Mouth``, ``materialColorBinds`` and ``textureTransformBinds`` (read for the bake:
:func:`expression_rules`). lookAt: ``type`` ``bone`` | ``expression`` with ``rangeMapHorizontalInner/Outer``,
``rangeMapVerticalDown/Up`` (``inputMaxValue`` degrees, ``outputScale`` degrees or weight) and
``offsetFromHeadBone``; missing values take three-vrm's defaults (VRMLookAtLoaderPlugin): 90° in,
10° out for bones, 1 for expressions; offset (0, 0.06, 0).
"""
from __future__ import annotations

import numpy as np

from posebridge.core.face_expressions import ExpressionTarget, LookAtSpec, perfect_sync_names
from posebridge.protocols.vrm_version import (ColorBind, ExpressionRules, TextureBind, VrmExpressionsError, VrmVersion,
                                              number, numbers, range_map)

EXTENSION = "VRMC_vrm"


def humanoid(ext: dict) -> dict[str, object]:
    """``humanoid.humanBones``: VRM 1.0 bone name → node, as given."""
    hb = ext.get("humanoid", {}).get("humanBones", {})
    return {k: v.get("node") for k, v in hb.items() if isinstance(v, dict)}


def _groups(ext: dict) -> dict[str, dict]:
    """``expressions.preset`` then ``.custom`` as one name → expression map (checked objects)."""
    exprs = ext.get("expressions")
    if exprs is None:
        return {}
    if not isinstance(exprs, dict):
        raise VrmExpressionsError("VRMC_vrm.expressions is not an object")
    out: dict[str, dict] = {}
    for group in ("preset", "custom"):
        g = exprs.get(group) or {}
        if not isinstance(g, dict):
            raise VrmExpressionsError(f"VRMC_vrm.expressions.{group} is not an object")
        out.update({str(k): v for k, v in g.items()})
    return out


def _look_at(la) -> LookAtSpec:
    if la is None:
        return LookAtSpec.default("bone")
    if not isinstance(la, dict):
        raise VrmExpressionsError("VRMC_vrm.lookAt is not an object")
    kind = la.get("type", "bone")
    if kind not in ("bone", "expression"):
        raise VrmExpressionsError(f"VRMC_vrm.lookAt.type is {kind!r}, not bone or expression")
    out = 10.0 if kind == "bone" else 1.0
    off = la.get("offsetFromHeadBone") or [0.0, 0.06, 0.0]
    if not (isinstance(off, list) and len(off) == 3):
        raise VrmExpressionsError("VRMC_vrm.lookAt.offsetFromHeadBone is not 3 numbers")
    return LookAtSpec(kind, *(range_map(la.get(k), out, "inputMaxValue", "outputScale", k) for k in
                              ("rangeMapHorizontalInner", "rangeMapHorizontalOuter",
                               "rangeMapVerticalDown", "rangeMapVerticalUp")),
                      offset_from_head_bone=tuple(number(v, 0.0, "offsetFromHeadBone") for v in off))


def expressions(ext: dict) -> ExpressionTarget:
    """The expression names (presets, then customs) and the lookAt."""
    names = tuple(dict.fromkeys(_groups(ext)))
    return ExpressionTarget(names, _look_at(ext.get("lookAt")), perfect_sync_names(names))


def expression_binds(gltf: dict) -> dict[str, tuple[bool, list]]:
    """Each expression's ``isBinary`` and ``morphTargetBinds`` as (node, index, weight)."""
    out = {}
    for name, e in _groups(gltf["extensions"][EXTENSION]).items():
        if not isinstance(e, dict):
            continue
        binds = [(b.get("node"), b.get("index"), b.get("weight", 1.0)) for b in e.get("morphTargetBinds") or []
                 if isinstance(b, dict)]
        out[name] = (bool(e.get("isBinary", False)), binds)
    return out


#: The override values the spec allows; anything else is shown as ``none`` (as three-vrm does).
OVERRIDES = ("none", "block", "blend")
#: materialColorBinds' types (VRMC_vrm-1.0 expressions.md).
COLOR_TYPES = ("color", "emissionColor", "shadeColor", "matcapColor", "rimColor", "outlineColor")


def _colors(e: dict, materials: int) -> tuple[ColorBind, ...]:
    """``materialColorBinds`` that name a material the file has, a known type and 3–4 numbers."""
    out = []
    for b in e.get("materialColorBinds") or []:
        if isinstance(b, dict) and _material(b, materials) and b.get("type") in COLOR_TYPES:
            v = numbers(b.get("targetValue"), (3, 4))
            if v is not None:
                out.append((b["material"], b["type"], v))
    return tuple(out)


def _textures(e: dict, materials: int) -> tuple[TextureBind, ...]:
    """``textureTransformBinds`` that name a material the file has (scale [1, 1], offset [0, 0]
    when absent, as three-vrm reads them)."""
    out = []
    for b in e.get("textureTransformBinds") or []:
        if isinstance(b, dict) and _material(b, materials):
            scale, offset = numbers(b.get("scale", [1.0, 1.0]), (2,)), numbers(b.get("offset", [0.0, 0.0]), (2,))
            if scale is not None and offset is not None:
                out.append((b["material"], scale, offset))
    return tuple(out)


def _material(b: dict, materials: int) -> bool:
    m = b.get("material")
    return isinstance(m, int) and not isinstance(m, bool) and 0 <= m < materials


def expression_rules(gltf: dict) -> dict[str, ExpressionRules]:
    """Each expression's ``isBinary``, ``overrideBlink``/``LookAt``/``Mouth`` and material color and
    texture transform binds."""
    materials = len(gltf.get("materials", []))

    def override(e: dict, key: str) -> str:
        v = e.get(key, "none")
        return v if v in OVERRIDES else "none"

    return {name: ExpressionRules(bool(e.get("isBinary", False)), override(e, "overrideBlink"),
                                  override(e, "overrideLookAt"), override(e, "overrideMouth"), _colors(e, materials),
                                  _textures(e, materials))
            for name, e in _groups(gltf["extensions"][EXTENSION]).items() if isinstance(e, dict)}


def _same(a: np.ndarray) -> np.ndarray:
    return np.asarray(a, dtype=np.float64)


VRM1 = VrmVersion(1, EXTENSION, humanoid, expressions, expression_binds, expression_rules, _same, _same, _same)

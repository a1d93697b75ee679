"""An avatar's expressions from its VRM glTF JSON, read by its version's loader (protocols/vrm0.py,
protocols/vrm1.py; protocols.vrm.version_of picks it): the names and lookAt (:func:`parse`, issue 16
items 2–3), the morph target binds the bake drives (:func:`expression_binds`) and the rules by which a
player shows the weights (:func:`expression_rules`, :func:`shown_weights`).

Names are VRM 1.0's (a VRM 0.x preset under its 1.0 name); the lookAt is in VRM1 normalized space.
Bad values are a :class:`VrmExpressionsError` (a FormatError: one line).
"""
from __future__ import annotations

import numpy as np

from posebridge.core.face_expressions import ExpressionTarget
from posebridge.protocols.vrm import version_of
from posebridge.protocols.vrm_version import Bind, ExpressionRules, VrmExpressionsError

__all__ = ["Bind", "ExpressionRules", "VrmExpressionsError", "expression_binds", "expression_rules", "parse",
           "shown_weights"]

#: The expressions each override rule scales (VRMC_vrm-1.0 expressions.md; three-vrm's
#: VRMExpressionManager blink/lookAt/mouthExpressionNames).
OVERRIDE_GROUPS = {"override_blink": ("blink", "blinkLeft", "blinkRight"),
                   "override_look_at": ("lookLeft", "lookRight", "lookUp", "lookDown"),
                   "override_mouth": ("aa", "ee", "ih", "oh", "ou")}


def parse(gltf: dict) -> ExpressionTarget:
    """The avatar's expressions and lookAt from its glTF JSON, by its version's loader; a glTF
    with neither VRM extension gets the VRM 1.0 presets and a bone lookAt."""
    v = version_of(gltf)
    return ExpressionTarget() if v is None else v.expressions(gltf["extensions"][v.extension])


def expression_binds(gltf: dict) -> dict[str, tuple[bool, list[Bind]]]:
    """The avatar's morph target binds by expression name (VRM 1.0 names for presets): name →
    (is binary, [(node, morph target index, weight 0–1)]). Binds that point at no mesh node or at a
    target the mesh lacks are left out (the validator and the players ignore them too)."""
    v = version_of(gltf)
    if v is None:
        return {}
    nodes, meshes = gltf.get("nodes", []), gltf.get("meshes", [])

    def targets(node) -> int:
        if not (isinstance(node, int) and 0 <= node < len(nodes)):
            return 0
        m = nodes[node].get("mesh")
        if not (isinstance(m, int) and 0 <= m < len(meshes)):
            return 0
        prims = meshes[m].get("primitives") or [{}]
        return len(prims[0].get("targets") or [])

    return {name: (binary, [(n, i, float(w)) for n, i, w in binds
                            if isinstance(i, int) and 0 <= i < targets(n) and isinstance(w, (int, float))])
            for name, (binary, binds) in v.expression_binds(gltf).items()}


def expression_rules(gltf: dict) -> dict[str, ExpressionRules]:
    """The avatar's expressions' isBinary, override rules and material color binds by name (VRM 1.0
    names for presets); empty for a glTF with neither VRM extension. Color binds on a material the
    file lacks, of an unknown type or without 3–4 numbers are left out (three-vrm skips them too)."""
    v = version_of(gltf)
    return {} if v is None else v.expression_rules(gltf)


def shown_weights(weights: dict[str, np.ndarray], rules: dict[str, ExpressionRules]) -> dict[str, np.ndarray]:
    """The weight each expression shows, from the weights set on it: the avatar's expressions
    (``rules``) that ``weights`` names, each ``(N,)`` 0–1 per frame; others are not shown.

    VRMC_vrm-1.0 expressions.md, as three-vrm's VRMExpressionManager.update() computes it:
    an ``isBinary`` expression outputs 1 when its weight is over 0.5, else 0. Each override group
    (blink: blink/blinkLeft/blinkRight; lookAt: lookUp/Down/Left/Right; mouth: aa/ih/ou/ee/oh) gets a
    multiplier ``max(0, 1 − Σ amount)`` over every expression, whose amount for that group is
    ``block``: 1 while its output is over 0, ``blend``: its output, ``none``: 0. An expression in a
    group shows its output times the group's multiplier, and a binary one that ends under 1 shows 0.
    VRM 0.x expressions have no override rules (``none``), so only isBinary acts there.
    """
    output = {n: (w > 0.5).astype(np.float64) if rules[n].is_binary else np.asarray(w, dtype=np.float64)
              for n, w in weights.items() if n in rules}
    shown = dict(output)
    for rule, members in OVERRIDE_GROUPS.items():
        amount = 0.0   # every multiplier is taken from the outputs, before any is applied
        for n, w in output.items():
            how = getattr(rules[n], rule)
            amount = amount + ((w > 0.0) if how == "block" else w if how == "blend" else 0.0)
        for n in members:
            if n in shown:
                shown[n] = shown[n] * np.maximum(0.0, 1.0 - amount)
    return {n: np.where(w < 1.0, 0.0, w) if rules[n].is_binary else w for n, w in shown.items()}

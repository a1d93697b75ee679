"""An avatar's expressions from its VRM glTF JSON, read by its version's loader (protocols/vrm0.py,
protocols/vrm1.py; protocols.vrm.version_of picks it): the names and lookAt (:func:`parse`, issue 16
items 2–3) and the morph target binds the bake drives (:func:`expression_binds`).

Names are VRM 1.0's (a VRM 0.x preset under its 1.0 name); the lookAt is in VRM1 normalized space.
Bad values are a :class:`VrmExpressionsError` (a FormatError: one line).
"""
from __future__ import annotations

from posebridge.core.face_expressions import ExpressionTarget
from posebridge.protocols.vrm import version_of
from posebridge.protocols.vrm_version import Bind, VrmExpressionsError

__all__ = ["Bind", "VrmExpressionsError", "expression_binds", "parse"]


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

"""Generate posebridge's default avatar: a box mannequin VRM 1.0 on ``core.skeleton.default_skeleton()``.

    python -m posebridge.protocols.mannequin OUT.vrm

Frame of reference: VRM 1.0 file space = VRM1 normalized (right-handed, +Y up, faces +Z, +X = the
avatar's left, metres), T-pose, feet on y = 0. Every humanoid bone node has identity rotation and
its rest offset from its parent as translation, so its rest equals the normalized bone. The file
holds every solved bone, the 30 finger bones included (a thin box each, the thumbs accented; their tips
are extrapolated on reading, as ``core.skeleton.TIP_RATIO`` says). Each bone carries a
child mesh node (rigidly parented, no skinning) with boxes in the bone's local frame: limbs, torso,
a head with a nose pointing +Z and toes pointing +Z, so facing and handedness are visible.

Licence of the generated model: CC0 1.0 (meta: redistribution and modification allowed, credit
not required).
"""
from __future__ import annotations

import os
import sys

import numpy as np

from posebridge.core.bones import BONES, effective_parent
from posebridge.core.skeleton import DEFAULT_JOINTS, Skeleton, default_skeleton
from posebridge.protocols.files import write_atomic
from posebridge.protocols.glb import BufferBuilder, Glb

ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER = 34962, 34963

#: (name, RGBA) of the two materials: body and the accent that shows the front.
MATERIALS = (("body", (0.72, 0.74, 0.78, 1.0)), ("accent", (0.95, 0.45, 0.12, 1.0)))

# A unit cube's faces: (normal, four corners in counter-clockwise order seen from outside).
_FACES = []
for _ax in range(3):
    for _sgn in (1.0, -1.0):
        _n = np.zeros(3)
        _n[_ax] = _sgn
        _u = np.roll(np.eye(3)[_ax], 1) * 1.0
        _v = np.cross(_n, _u)
        _c = _n * 0.5
        _FACES.append((_n, [_c - _u / 2 - _v / 2, _c + _u / 2 - _v / 2, _c + _u / 2 + _v / 2, _c - _u / 2 + _v / 2]))


def box(center, size, axes=None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(positions (24, 3), normals (24, 3), triangle indices (36,)) of a box.

    ``axes``: a 3×3 matrix whose columns are the box's x/y/z directions (default: the world axes).
    """
    axes = np.eye(3) if axes is None else np.asarray(axes, dtype=np.float64)
    pos, nrm, idx = [], [], []
    for n, quad in _FACES:
        base = len(pos)
        for c in quad:
            pos.append(axes @ (c * np.asarray(size)) + np.asarray(center))
            nrm.append(axes @ n)
        idx += [base, base + 1, base + 2, base, base + 2, base + 3]
    return np.array(pos), np.array(nrm), np.array(idx)


def segment(a, b, width: float, depth: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A box from point ``a`` to ``b`` with a ``width × depth`` cross-section (depth along the
    direction nearest +Z, so limbs' flat sides face front/back)."""
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    u = b - a
    length = float(np.linalg.norm(u))
    u = u / length
    ref = np.array([0.0, 0.0, 1.0]) if abs(u[2]) < 0.9 else np.array([0.0, 1.0, 0.0])
    d = ref - u * (u @ ref)
    d /= np.linalg.norm(d)
    w = np.cross(u, d)  # (w, u, d) right-handed, so the faces keep their outward winding
    return box((a + b) / 2, (width, length, depth), np.column_stack((w, u, d)))


def _merge(parts) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    pos, nrm, idx, off = [], [], [], 0
    for p, n, i in parts:
        pos.append(p)
        nrm.append(n)
        idx.append(i + off)
        off += len(p)
    return np.concatenate(pos), np.concatenate(nrm), np.concatenate(idx)


def _shapes(skel: Skeleton) -> dict[str, list[tuple[int, tuple]]]:
    """Per bone: (material, box) pairs in WORLD rest coordinates (metres)."""
    j = {n: skel.rest[i] for i, n in enumerate(skel.names)}
    body, accent = 0, 1
    s: dict[str, list] = {n: [] for n in skel.names}
    y = np.array([0.0, 1.0, 0.0])
    hips_top = j["spine"]
    legs_y = (j["leftUpperLeg"][1] + j["rightUpperLeg"][1]) / 2
    s["hips"].append((body, box(((0, (hips_top[1] + legs_y) / 2 - 0.02, hips_top[2])),
                                (0.30, hips_top[1] - legs_y + 0.08, 0.18))))
    torso = [("spine", "chest", 0.27), ("chest", "upperChest", 0.30), ("upperChest", "neck", 0.32)]
    for a, b, w in torso:
        if a in j and b in j:
            s[a].append((body, segment(j[a], j[b], w, 0.18)))
    # Front marker on the chest (accent), so the model's +Z front is obvious.
    if "chest" in j:
        c = j["chest"] + np.array([0.0, 0.06, 0.095])
        s["chest"].append((accent, box(c, (0.12, 0.04, 0.01))))
    s["neck"].append((body, segment(j["neck"], j["head"], 0.08, 0.08)))
    h = j["head"]
    s["head"].append((body, box(h + 0.11 * y, (0.17, 0.22, 0.20))))
    s["head"].append((accent, box(h + np.array([0.0, 0.09, 0.115]), (0.03, 0.04, 0.04))))  # nose
    for side, sx in (("left", 1.0), ("right", -1.0)):
        def J(n: str) -> np.ndarray:
            return j[f"{side}{n}"]
        if f"{side}Shoulder" in j:
            s[f"{side}Shoulder"].append((body, segment(J("Shoulder"), J("UpperArm"), 0.08, 0.08)))
        s[f"{side}UpperArm"].append((body, segment(J("UpperArm"), J("LowerArm"), 0.085, 0.085)))
        s[f"{side}LowerArm"].append((body, segment(J("LowerArm"), J("Hand"), 0.07, 0.07)))
        hand = J("Hand")
        fingers = [n for n in skel.fingers if n.startswith(side)]
        if fingers:      # a palm, and a thin box per finger bone (the thumb's accented)
            s[f"{side}Hand"].append((body, box(hand + np.array([sx * 0.05, 0.0, -0.012]), (0.10, 0.03, 0.085))))
            for n in fingers:
                i = skel.index[n]
                end = skel.tips.get(n)
                if end is None:
                    end = skel.rest[[c for c in range(len(skel.names)) if skel.parents[c] == i][0]]
                s[n].append((accent if "Thumb" in n else body, segment(j[n], end, 0.016, 0.014)))
        else:
            s[f"{side}Hand"].append((body, box(hand + np.array([sx * 0.09, 0.0, 0.0]), (0.18, 0.03, 0.09))))
            s[f"{side}Hand"].append((accent, box(hand + np.array([sx * 0.05, 0.0, 0.06]), (0.06, 0.025, 0.03))))  # thumb
        s[f"{side}UpperLeg"].append((body, segment(J("UpperLeg"), J("LowerLeg"), 0.13, 0.13)))
        s[f"{side}LowerLeg"].append((body, segment(J("LowerLeg"), J("Foot"), 0.10, 0.10)))
        foot = J("Foot")
        toes = j.get(f"{side}Toes", foot + np.array([0.0, -foot[1] + 0.02, 0.13]))
        heel_z, front_z = foot[2] - 0.06, toes[2]
        s[f"{side}Foot"].append((body, box((foot[0], foot[1] / 2, (heel_z + front_z) / 2),
                                           (0.09, foot[1], front_z - heel_z))))
        if f"{side}Toes" in j:
            s[f"{side}Toes"].append((accent, box((toes[0], toes[1] / 2 + 0.005, toes[2] + 0.035),
                                                 (0.09, toes[1] + 0.01, 0.07))))
    return s


META = {
    "name": "posebridge mannequin",
    "version": "1.0",
    "authors": ["posebridge"],
    "copyrightInformation": "Dedicated to the public domain (CC0 1.0) by the posebridge authors",
    "licenseUrl": "https://vrm.dev/licenses/1.0/",
    "avatarPermission": "everyone",
    "allowExcessivelyViolentUsage": True,
    "allowExcessivelySexualUsage": True,
    "commercialUsage": "corporation",
    "allowPoliticalOrReligiousUsage": True,
    "allowAntisocialOrHateUsage": True,
    "creditNotation": "unnecessary",
    "allowRedistribution": True,
    "modification": "allowModificationRedistribution",
    "otherLicenseUrl": "https://creativecommons.org/publicdomain/zero/1.0/",
}


def _bone_positions(skel: Skeleton) -> dict[str, np.ndarray]:
    """Rest world positions of the humanoid bones to put in the file: the skeleton's solved bones
    plus, for the default skeleton, the finger roots its hand landmarks were placed from (so that
    ``load_avatar`` of the file rebuilds exactly ``default_skeleton()``, landmark model included)."""
    pos = {n: skel.rest[i] for i, n in enumerate(skel.names)}
    if skel.label == "default":
        for n, p in DEFAULT_JOINTS.items():
            if n not in pos and ("Thumb" in n or "Proximal" in n):
                pos[n] = np.asarray(p, dtype=np.float64)
    return pos


def build_mannequin(skel: Skeleton | None = None) -> Glb:
    """The mannequin as a GLB (VRM 1.0) on ``skel`` (default: ``default_skeleton()``)."""
    skel = skel or default_skeleton()
    pos = _bone_positions(skel)
    names = [b.name for b in BONES if b.name in pos]  # parents before children
    present = frozenset(names)
    node_of = {n: i for i, n in enumerate(names)}
    nodes: list[dict] = []
    for n in names:
        p = effective_parent(n, present)
        t = pos[n] - (pos[p] if p else 0.0)
        nodes.append({"name": n, "translation": [float(v) for v in t]})
        if p:
            nodes[node_of[p]].setdefault("children", []).append(node_of[n])
    gltf: dict = {
        "asset": {"version": "2.0", "generator": "posebridge mannequin"},
        "extensionsUsed": ["VRMC_vrm"],
        "extensions": {"VRMC_vrm": {
            "specVersion": "1.0",
            "meta": META,
            "humanoid": {"humanBones": {n: {"node": i} for i, n in enumerate(names)}},
        }},
        "materials": [{"name": n, "pbrMetallicRoughness": {"baseColorFactor": list(c), "metallicFactor": 0.0,
                                                          "roughnessFactor": 0.8}} for n, c in MATERIALS],
        "meshes": [],
        "nodes": nodes,
        "scenes": [{"name": "mannequin", "nodes": [node_of["hips"]]}],
        "scene": 0,
    }
    buf = BufferBuilder(gltf)
    for bone, parts in _shapes(skel).items():
        if not parts:
            continue
        origin = skel.rest[skel.index[bone]]
        prims = []
        for mat in sorted({m for m, _ in parts}):
            p, n, idx = _merge([b for m, b in parts if m == mat])
            prims.append({
                "attributes": {
                    "POSITION": buf.add_accessor(p - origin, target=ARRAY_BUFFER, minmax=True),
                    "NORMAL": buf.add_accessor(n, target=ARRAY_BUFFER),
                },
                "indices": buf.add_accessor(idx, target=ELEMENT_ARRAY_BUFFER, component=5123),
                "material": mat,
            })
        gltf["meshes"].append({"name": f"{bone}_mesh", "primitives": prims})
        nodes.append({"name": f"{bone}_mesh", "mesh": len(gltf["meshes"]) - 1})
        nodes[node_of[bone]].setdefault("children", []).append(len(nodes) - 1)
    return buf.finish()


def write_mannequin(path: str | os.PathLike, skel: Skeleton | None = None) -> None:
    write_atomic(path, build_mannequin(skel).to_bytes())


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) != 1 or argv[0].startswith("-"):
        print("usage: python -m posebridge.protocols.mannequin OUT.vrm", file=sys.stderr)
        return 2
    write_mannequin(argv[0])
    print(f"wrote {argv[0]}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""Shared by the recording tests (VRMA, baked VRM, BVH, mannequin): fixture paths, synthetic
poses and the Node harness in tests/js (three-vrm, three-vrm-animation, the Khronos validator)."""
from __future__ import annotations

import json
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from posebridge.core import quat

ROOT = Path(__file__).resolve().parents[1]
FIXTURES = ROOT / "tests" / "fixtures"
AVATARS = FIXTURES / "avatars"
VRM1_AVATAR = AVATARS / "addon_debug_robot_vrm1.vrm"
VRM0_AVATAR = AVATARS / "univrm_EmissionMigration_v0.107.0.vrm"
VRM0_MINIMAL = AVATARS / "addon_minimal_vrm0.vrm"
JS = ROOT / "tests" / "js"
#: VRM 1.0's 30 finger bones (the humanoid spec's names), spelled out here rather than taken from
#: core.bones: the recordings must carry exactly these.
FINGER_BONES = tuple(f"{side}{finger}{joint}" for side in ("left", "right")
                     for finger, joints in [("Thumb", ("Metacarpal", "Proximal", "Distal"))]
                     + [(f, ("Proximal", "Intermediate", "Distal")) for f in ("Index", "Middle", "Ring", "Little")]
                     for joint in joints)


def need_node() -> None:
    """Skip (with the setup step) when Node or the npm packages are missing."""
    if shutil.which("node") is None:
        pytest.skip("node not found (Node 20 is needed for the three-vrm / validator checks)")
    for pkg in ("three", "@pixiv/three-vrm", "@pixiv/three-vrm-animation", "gltf-validator",
                "@needle-tools/three-animation-pointer"):
        if not (ROOT / "node_modules" / pkg / "package.json").exists():
            pytest.skip(f"npm package {pkg} missing: run `npm install` in {ROOT}")


def node(script: str, *args, timeout: float = 120) -> dict:
    """Run ``tests/js/<script>`` and parse the one JSON object it prints."""
    need_node()
    r = subprocess.run(["node", str(JS / script), *map(str, args)], cwd=ROOT, capture_output=True,
                       text=True, timeout=timeout)
    assert r.returncode == 0, f"{script} failed: {r.stderr[-2000:]}"
    return json.loads(r.stdout.strip().splitlines()[-1])


def validate(*paths) -> dict:
    """Khronos glTF validator report per file."""
    return node("validate.mjs", *paths)


def assert_valid(report: dict, allow_warnings: tuple[str, ...] = ()) -> None:
    for path, r in report.items():
        errors = [m for m in r["messages"] if m["severity"] == 0]
        warns = [m for m in r["messages"] if m["severity"] == 1 and m["code"] not in allow_warnings]
        assert r["errors"] == 0 and not errors, f"{path}: validator errors {errors[:5]}"
        assert not warns, f"{path}: unexpected validator warnings {warns[:5]}"


def angle_deg(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Rotation angle between quaternions (sign-independent), degrees."""
    return np.degrees(quat.angle_between(quat.normalize(a), quat.normalize(b)))



#: The morph targets :func:`face_avatar` gives its face mesh, in order; each expression of the same
#: name binds its target at full weight (VRM 0.x: the preset of that name, see VRM0_PRESETS).
FACE_TARGETS = ("blink", "aa", "blinkLeft", "eyeBlinkLeft")
#: VRM 1.0 preset → VRM 0.x blendShapeGroups presetName (the VRM 0.x spec's lower-case presets).
VRM0_PRESETS = {"blink": "blink", "aa": "a", "blinkLeft": "blink_l"}


def face_avatar(src: Path, dst: Path) -> Path:
    """A copy of the VRM avatar ``src`` with a face: a small triangle mesh under its head bone
    whose morph targets (:data:`FACE_TARGETS`, each moving the vertices by a known offset) its
    expressions bind — VRM 1.0 ``expressions.preset``/``custom`` ``morphTargetBinds`` (weight 1),
    VRM 0.x ``blendShapeGroups`` ``binds`` (weight 100, the 0.x scale); the custom one is named
    ``eyeBlinkLeft`` (perfect sync). None of the fixture avatars has a morph target, so the face
    tests make their own this way."""
    from posebridge.protocols.glb import BufferBuilder, read_glb

    glb = read_glb(src)
    gl = json.loads(json.dumps(glb.json))
    buf = BufferBuilder(gl, bytearray(glb.bin))
    pos = np.array([[-0.02, 0.0, 0.1], [0.02, 0.0, 0.1], [0.0, 0.03, 0.1]], dtype=np.float32)
    base = buf.add_accessor(pos, target=34962, minmax=True)
    targets = []
    for k in range(len(FACE_TARGETS)):
        d = np.zeros_like(pos)
        d[:, 1] = -0.01 * (k + 1)           # each target moves the triangle down by (k + 1) cm
        targets.append({"POSITION": buf.add_accessor(d, target=34962, minmax=True)})
    gl.setdefault("meshes", []).append({"name": "Face", "primitives": [{"attributes": {"POSITION": base},
                                        "targets": targets, "mode": 4}], "weights": [0.0] * len(targets),
                                        "extras": {"targetNames": list(FACE_TARGETS)}})
    mesh = len(gl["meshes"]) - 1
    gl["nodes"].append({"name": "Face", "mesh": mesh})
    face_node = len(gl["nodes"]) - 1
    ext = gl["extensions"]
    if "VRMC_vrm" in ext:
        v = ext["VRMC_vrm"]
        head = v["humanoid"]["humanBones"]["head"]["node"]
        ex = v.setdefault("expressions", {})
        for kind in ("preset", "custom"):
            for name in FACE_TARGETS:
                if (kind == "custom") == (name not in VRM0_PRESETS):
                    e = ex.setdefault(kind, {}).setdefault(name, {})
                    e["morphTargetBinds"] = [{"node": face_node, "index": FACE_TARGETS.index(name), "weight": 1.0}]
    else:
        v = ext["VRM"]
        head = next(b["node"] for b in v["humanoid"]["humanBones"] if b["bone"] == "head")
        groups = v.setdefault("blendShapeMaster", {}).setdefault("blendShapeGroups", [])
        for name in FACE_TARGETS:
            preset = VRM0_PRESETS.get(name, "unknown")
            g = next((g for g in groups if preset != "unknown" and g.get("presetName") == preset), None)
            if g is None:
                g = {"name": name, "presetName": preset, "isBinary": False, "materialValues": []}
                groups.append(g)
            g["binds"] = [{"mesh": mesh, "index": FACE_TARGETS.index(name), "weight": 100.0}]
    gl["nodes"][head].setdefault("children", []).append(face_node)
    out = buf.finish()
    out.json["buffers"] = [{**glb.json["buffers"][0], "byteLength": len(out.bin)}]
    dst.write_bytes(out.to_bytes())
    return dst

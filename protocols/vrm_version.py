"""What a per-version VRM loader gives (protocols/vrm0.py, protocols/vrm1.py), as three-vrm keeps
one loader per VRM version beside one runtime humanoid, and the checked JSON reads they share.

A :class:`VrmVersion` reads its own extension (``VRM`` for 0.x, ``VRMC_vrm`` for 1.0) into the
normalized vocabulary — VRM 1.0 bone and expression names, the lookAt in VRM1 normalized space —
and converts between the file's own space and VRM1 normalized space (+Y up, faces +Z, metres): the
one place that knows a VRM 0.x model faces −Z. protocols/vrm.py picks the loader once per file.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np

from posebridge.core.face_expressions import ExpressionTarget, RangeMap
from posebridge.protocols.errors import FormatError


class VrmExpressionsError(FormatError):
    """The VRM's expressions or lookAt are not what the spec allows (one line)."""


#: A morph target bind: (glTF node, morph target index, weight 0–1).
Bind = tuple[int, int, float]

#: A material color bind: (glTF material index, three-vrm's type — ``color`` | ``emissionColor`` |
#: ``shadeColor`` | ``matcapColor`` | ``rimColor`` | ``outlineColor`` —, target RGBA or RGB, linear).
ColorBind = tuple[int, str, tuple[float, ...]]
#: A texture transform bind: (glTF material index, target scale (u, v), target offset (u, v)), in
#: KHR_texture_transform's terms (glTF UVs, origin top left).
TextureBind = tuple[int, tuple[float, float], tuple[float, float]]


@dataclass(frozen=True)
class ExpressionRules:
    """How an expression's weight is shown (VRMC_vrm-1.0 expressions.md): ``is_binary`` (shown 1
    above 0.5, else 0); ``override_blink``/``_look_at``/``_mouth``: ``none`` | ``block`` | ``blend``
    (VRM 0.x has no override rules: ``none``); ``colors``, ``textures``: its material color and
    texture transform binds."""

    is_binary: bool = False
    override_blink: str = "none"
    override_look_at: str = "none"
    override_mouth: str = "none"
    colors: tuple[ColorBind, ...] = ()
    textures: tuple[TextureBind, ...] = ()


@dataclass(frozen=True)
class VrmVersion:
    """One VRM version's reader and its space.

    version: the VRM major version (0 or 1), kept as data for writers (the bake writes the file's
        own space back).
    extension: the glTF extension that marks a file of this version.
    humanoid: extension object → {VRM 1.0 bone name: node index as the file gives it (unchecked)}.
    expressions: extension object → the avatar's expression names (VRM 1.0 preset names) and lookAt.
    expression_binds: glTF JSON → {expression name (VRM 1.0 names for presets): (is binary, morph
        target binds as the file gives them, weights scaled to 0–1)}.
    expression_rules: glTF JSON → {expression name: its :class:`ExpressionRules` (checked)}.
    to_normalized_position, from_normalized_position: ``(..., 3)`` positions, file space ↔ VRM1
        normalized space (metres).
    from_normalized_rotation: ``(..., 4)`` ``[x, y, z, w]`` rotations, VRM1 normalized → file space.
    """

    version: int
    extension: str
    humanoid: Callable[[dict], dict[str, object]]
    expressions: Callable[[dict], ExpressionTarget]
    expression_binds: Callable[[dict], dict[str, tuple[bool, list[tuple[object, object, object]]]]]
    expression_rules: Callable[[dict], dict[str, ExpressionRules]]
    to_normalized_position: Callable[[np.ndarray], np.ndarray]
    from_normalized_position: Callable[[np.ndarray], np.ndarray]
    from_normalized_rotation: Callable[[np.ndarray], np.ndarray]


def numbers(v, sizes: tuple[int, ...]) -> tuple[float, ...] | None:
    """``v`` as a tuple of floats when it is a list of one of ``sizes`` numbers, else None."""
    if isinstance(v, list) and len(v) in sizes and all(
            isinstance(x, (int, float)) and not isinstance(x, bool) and x == x for x in v):
        return tuple(float(x) for x in v)
    return None


def number(v, default: float, what: str) -> float:
    """A lookAt number, ``default`` when absent; VrmExpressionsError for anything but a number."""
    if v is None:
        return default
    if isinstance(v, bool) or not isinstance(v, (int, float)) or v != v:
        raise VrmExpressionsError(f"VRM lookAt: {what} is not a number ({v!r})")
    return float(v)


def range_map(d, default_out: float, inp: str, out: str, what: str) -> RangeMap:
    """A lookAt range map (degrees in → degrees or weight out) from its object, whose keys are
    ``inp`` and ``out``; three-vrm's defaults (90° in, ``default_out``) for what is missing."""
    if d is None:
        return RangeMap(90.0, default_out)
    if not isinstance(d, dict):
        raise VrmExpressionsError(f"VRM lookAt: {what} is not an object")
    return RangeMap(max(number(d.get(inp), 90.0, f"{what}.{inp}"), 0.01), number(d.get(out), default_out, f"{what}.{out}"))

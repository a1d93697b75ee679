"""The solver's output: one frame of normalized bone rotations."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass
class Pose:
    """One solved frame, VRM1 normalized space.

    t: seconds from the start of the source.
    tracked: False when the frame had no person (rotations hold or ease to rest).
    bones: VRM 1.0 names, parents before children (the skeleton's solved bones).
    rotations: ``(B, 4)`` local rotations ``[x, y, z, w]`` of normalized bones, sign-continuous.
    hips_position: ``(3,)`` hips bone position in metres, the rest hips height included.
    expressions: VRM expression weights in [0, 1] by name (VRM 1.0 preset names, e.g. ``blink``,
    ``aa``; custom names as the avatar spells them, e.g. ARKit's ``eyeBlinkLeft`` for perfect
    sync), or None when the frame carries no face (CONTRACT.md's pose file ``expressions``).
    look_at: ``(yaw, pitch)`` degrees the eyes look, positive yaw = to the avatar's left, positive
    pitch = up; None when not tracked (CONTRACT.md's ``look_at``).
    eyes: ``leftEye``/``rightEye`` → ``(4,)`` local rotation ``[x, y, z, w]`` of the normalized eye
    bone (the ``look_at`` through the avatar's lookAt range maps), only while the face is tracked
    and the avatar's lookAt is ``bone`` type; None otherwise. Kept apart from ``bones`` (the body
    skeleton solves no eye bones): the VMC output sends them for the eye bones the avatar has; the
    recordings keep ``look_at``, from which a writer turns its own avatar's eyes.
    """

    t: float
    tracked: bool
    bones: tuple[str, ...]
    rotations: np.ndarray
    hips_position: np.ndarray
    expressions: dict[str, float] | None = None
    look_at: tuple[float, float] | None = None
    eyes: dict[str, np.ndarray] | None = None

    def rotation(self, name: str) -> np.ndarray:
        return self.rotations[self.bones.index(name)]


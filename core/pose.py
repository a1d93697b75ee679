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
    """

    t: float
    tracked: bool
    bones: tuple[str, ...]
    rotations: np.ndarray
    hips_position: np.ndarray

    def rotation(self, name: str) -> np.ndarray:
        return self.rotations[self.bones.index(name)]


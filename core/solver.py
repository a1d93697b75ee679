"""PLACEHOLDER being replaced by the real solver (lead is writing it). Interface is final."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from core import quat
from core.landmarks import LandmarkFrame
from core.pose import Pose
from core.skeleton import Skeleton


@dataclass
class SolverConfig:
    mirror: bool = False
    smoothing: bool = True
    min_cutoff: float = 0.1
    beta: float = 40.0
    d_cutoff: float = 1.0
    grounding: bool = True
    visibility_threshold: float = 0.5
    hold_seconds: float = 0.5
    ease_seconds: float = 1.0


class Solver:
    """Live path: one frame at a time, keeping roll/sign continuity and filter state."""

    def __init__(self, skeleton: Skeleton, config: SolverConfig | None = None):
        self.skeleton = skeleton
        self.config = config or SolverConfig()

    def reset(self) -> None:
        pass

    def solve(self, frame: LandmarkFrame) -> Pose:
        s = self.skeleton
        return Pose(frame.t, frame.world is not None, s.names, quat.identity((len(s.names),)), s.rest[0].copy())


def solve_batch(frames: list[LandmarkFrame], skeleton: Skeleton, config: SolverConfig | None = None) -> list[Pose]:
    """Offline path: the same result as feeding ``Solver.solve`` frame by frame."""
    solver = Solver(skeleton, config)
    return [solver.solve(f) for f in frames]

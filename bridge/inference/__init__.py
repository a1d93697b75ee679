"""Pose inference: BlazePose GHUM 3D (MediaPipe's full model) on onnxruntime.

- :class:`PoseEstimator` (``graph``): frames → :class:`core.landmarks.LandmarkFrame`
- ``models``: ``posebridge models install`` — weights from the mediapipe 0.10.21 wheel, converted by
  ``tflite2onnx`` and cached
- ``sources``: camera / video / image / folder frames with timestamps
"""
from __future__ import annotations

__all__ = ["PoseEstimator"]


def __getattr__(name: str):
    # Lazy: importing bridge.inference.sources should not load onnxruntime.
    if name == "PoseEstimator":
        from posebridge.inference.graph import PoseEstimator

        return PoseEstimator
    raise AttributeError(name)

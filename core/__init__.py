"""Pure math for posebridge: numpy only, no I/O.

Frames of reference (see ../shared/docs/CONTRACT.md and core/frames.py):
MediaPipe world (y down, metres), VRM1 normalized (canonical: +Y up, faces +Z, +X = avatar's left),
Unity/VMC (left-handed, +X = avatar's right).
"""

"""Pure math for posebridge: numpy, and numba for the solver's per-frame step; no I/O (but numba's
on-disk cache of compiled code, see core/jit_cache.py).

Frames of reference (see the project contract, CONTRACT.md, and core/frames.py):
MediaPipe world (y down, metres), VRM1 normalized (canonical: +Y up, faces +Z, +X = avatar's left),
Unity/VMC (left-handed, +X = avatar's right).
"""

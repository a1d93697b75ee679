"""glTF 2.0 binary container (GLB): read the JSON and BIN chunks, read accessors, build new files.

No frame conversions here: glTF space is right-handed, +Y up (VRM 1.0 models face +Z, VRM 0.x −Z).
"""
from __future__ import annotations

import json
import os
import struct
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from posebridge.protocols import FormatError

MAGIC = 0x46546C67  # "glTF"
CHUNK_JSON = 0x4E4F534A
CHUNK_BIN = 0x004E4942

COMPONENT = {5120: np.int8, 5121: np.uint8, 5122: np.int16, 5123: np.uint16, 5125: np.uint32, 5126: np.float32}
WIDTH = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT2": 4, "MAT3": 9, "MAT4": 16}


@dataclass
class Glb:
    json: dict
    bin: bytes = b""

    def accessor(self, index: int) -> np.ndarray:
        """An accessor's data as ``(count, width)`` (or ``(count,)`` for SCALAR), float for floats."""
        acc = self.json["accessors"][index]
        dtype = np.dtype(COMPONENT[acc["componentType"]])
        width = WIDTH[acc["type"]]
        count = acc["count"]
        if "bufferView" not in acc:
            out = np.zeros((count, width), dtype=dtype)
        else:
            view = self.json["bufferViews"][acc["bufferView"]]
            if view.get("buffer", 0) != 0:
                raise FormatError("only the GLB's own binary buffer is supported")
            start = view.get("byteOffset", 0) + acc.get("byteOffset", 0)
            stride = view.get("byteStride") or dtype.itemsize * width
            raw = np.frombuffer(self.bin, dtype=np.uint8, count=stride * (count - 1) + dtype.itemsize * width,
                                offset=start)
            out = np.lib.stride_tricks.as_strided(raw, shape=(count, width * dtype.itemsize),
                                                  strides=(stride, 1)).copy().view(dtype).reshape(count, width)
        if acc.get("normalized") and dtype != np.float32:
            out = out.astype(np.float64) / np.iinfo(dtype).max
        return out[:, 0] if width == 1 else out

    def to_bytes(self) -> bytes:
        js = json.dumps(self.json, separators=(",", ":"), ensure_ascii=False).encode("utf-8")
        js += b" " * (-len(js) % 4)
        body = struct.pack("<II", len(js), CHUNK_JSON) + js
        if self.bin:
            b = self.bin + b"\0" * (-len(self.bin) % 4)
            body += struct.pack("<II", len(b), CHUNK_BIN) + b
        return struct.pack("<III", MAGIC, 2, 12 + len(body)) + body


def parse_glb(data: bytes, name: str = "file") -> Glb:
    if len(data) < 20:
        raise FormatError(f"{name}: not a GLB file (too short)")
    magic, version, length = struct.unpack_from("<III", data, 0)
    if magic != MAGIC:
        raise FormatError(f"{name}: not a GLB/VRM file (no glTF magic)")
    if version != 2:
        raise FormatError(f"{name}: glTF container version {version}, expected 2")
    if length > len(data):
        raise FormatError(f"{name}: truncated GLB ({len(data)} of {length} bytes)")
    off = 12
    js: dict | None = None
    bin_chunk = b""
    while off + 8 <= length:
        clen, ctype = struct.unpack_from("<II", data, off)
        chunk = data[off + 8: off + 8 + clen]
        if ctype == CHUNK_JSON:
            try:
                js = json.loads(chunk.decode("utf-8"))
            except (UnicodeDecodeError, json.JSONDecodeError):
                raise FormatError(f"{name}: the GLB's JSON chunk is not valid JSON") from None
        elif ctype == CHUNK_BIN and not bin_chunk:
            bin_chunk = bytes(chunk)
        off += 8 + clen
    if not isinstance(js, dict):
        raise FormatError(f"{name}: GLB without a JSON chunk")
    return Glb(js, bin_chunk)


def read_glb(path: str | os.PathLike) -> Glb:
    try:
        data = Path(path).read_bytes()
    except OSError as exc:
        raise FormatError(f"{path}: cannot open: {exc.strerror}") from None
    return parse_glb(data, str(path))


def write_atomic(path: str | os.PathLike, data: bytes) -> None:
    """Write a whole file via a temp file + rename, so readers never see half a file."""
    p = Path(path)
    p.parent.mkdir(parents=True, exist_ok=True)
    tmp = p.with_name(f".{p.name}.tmp{os.getpid()}")
    try:
        with open(tmp, "wb") as fh:
            fh.write(data)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, p)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise


@dataclass
class BufferBuilder:
    """Accumulates binary data and accessors for a GLB being written."""

    gltf: dict
    data: bytearray = field(default_factory=bytearray)

    def add_accessor(self, array: np.ndarray, *, target: int | None = None, minmax: bool = False,
                     component: int = 5126) -> int:
        a = np.ascontiguousarray(array, dtype=COMPONENT[component])
        width = 1 if a.ndim == 1 else a.shape[1]
        kind = {1: "SCALAR", 2: "VEC2", 3: "VEC3", 4: "VEC4", 16: "MAT4"}[width]
        self.data += b"\0" * (-len(self.data) % 4)
        view = {"buffer": 0, "byteOffset": len(self.data), "byteLength": a.nbytes}
        if target is not None:
            view["target"] = target
        self.data += a.tobytes()
        views = self.gltf.setdefault("bufferViews", [])
        views.append(view)
        acc = {"bufferView": len(views) - 1, "componentType": component, "count": int(a.shape[0]), "type": kind}
        if minmax:
            a2 = a.reshape(a.shape[0], -1)
            acc["min"] = [float(v) if component == 5126 else int(v) for v in a2.min(axis=0)]
            acc["max"] = [float(v) if component == 5126 else int(v) for v in a2.max(axis=0)]
        accs = self.gltf.setdefault("accessors", [])
        accs.append(acc)
        return len(accs) - 1

    def finish(self) -> Glb:
        self.data += b"\0" * (-len(self.data) % 4)
        self.gltf["buffers"] = [{"byteLength": len(self.data)}]
        return Glb(self.gltf, bytes(self.data))

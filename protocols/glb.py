"""glTF 2.0 binary container (GLB): read the JSON and BIN chunks, read accessors, build new files.

No frame conversions here: glTF space is right-handed, +Y up (VRM 1.0 models face +Z, VRM 0.x −Z).
"""
from __future__ import annotations

import json
import os
import struct
from dataclasses import dataclass, field

import numpy as np

from posebridge.protocols import FormatError
from posebridge.protocols.files import MAX_GLB, read_bytes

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
        if off + 8 + clen > length:   # a chunk's size is checked against the file before it is used
            raise FormatError(f"{name}: truncated GLB (a chunk of {clen} bytes at byte {off} runs past "
                              f"the {length}-byte file)")
        chunk = data[off + 8: off + 8 + clen]
        if ctype == CHUNK_JSON:
            try:
                js = json.loads(chunk.decode("utf-8"))
            except (UnicodeDecodeError, json.JSONDecodeError):
                raise FormatError(f"{name}: the GLB's JSON chunk is not valid JSON") from None
            except RecursionError:
                raise FormatError(f"{name}: the GLB's JSON chunk is not valid JSON (nested too deeply)") from None
        elif ctype == CHUNK_BIN and not bin_chunk:
            bin_chunk = bytes(chunk)
        off += 8 + clen
    if not isinstance(js, dict):
        raise FormatError(f"{name}: GLB without a JSON chunk")
    return Glb(js, bin_chunk)


def read_glb(path: str | os.PathLike) -> Glb:
    """A GLB file (a regular file of at most ``files.MAX_GLB`` bytes)."""
    return parse_glb(read_bytes(path, MAX_GLB, "GLB/VRM file"), str(path))


def check_layout(glb: Glb, name: str = "file") -> None:
    """FormatError (one line) unless buffer 0 fits the BIN chunk, every buffer view fits its buffer
    and every accessor fits its view: what reading or extending the buffer relies on."""
    gl = glb.json
    buffers, views, accessors = gl.get("buffers", []), gl.get("bufferViews", []), gl.get("accessors", [])
    if not all(isinstance(x, list) for x in (buffers, views, accessors)):
        raise FormatError(f"{name}: malformed glTF (buffers, bufferViews and accessors must be lists)")
    sizes = []
    for i, b in enumerate(buffers):
        size = b.get("byteLength") if isinstance(b, dict) else None
        if not isinstance(size, int) or size < 0:
            raise FormatError(f"{name}: buffer {i} has no valid byteLength")
        if i == 0 and "uri" not in b and size > len(glb.bin):
            raise FormatError(f"{name}: truncated buffer: buffer 0 declares {size} bytes, the BIN chunk "
                              f"holds {len(glb.bin)}")
        sizes.append(size)
    for i, v in enumerate(views):
        ok = isinstance(v, dict) and isinstance(v.get("buffer"), int) and 0 <= v["buffer"] < len(sizes)
        off, length = (v.get("byteOffset", 0), v.get("byteLength")) if ok else (None, None)
        if not (ok and isinstance(off, int) and isinstance(length, int) and off >= 0 and length >= 0
                and off + length <= sizes[v["buffer"]]):
            raise FormatError(f"{name}: buffer view {i} lies outside its buffer")
    for i, a in enumerate(accessors):
        if not isinstance(a, dict):
            raise FormatError(f"{name}: accessor {i} is not an object")
        if "bufferView" not in a:
            continue
        dtype = COMPONENT.get(a.get("componentType"))
        width, count, vi = WIDTH.get(a.get("type")), a.get("count"), a.get("bufferView")
        off = a.get("byteOffset", 0)
        if dtype is None or width is None or not isinstance(count, int) or count < 1 \
                or not isinstance(vi, int) or not 0 <= vi < len(views) or not isinstance(off, int) or off < 0:
            raise FormatError(f"{name}: accessor {i} is malformed")
        item = np.dtype(dtype).itemsize * width
        stride = views[vi].get("byteStride") or item
        if not isinstance(stride, int) or stride < item or off + stride * (count - 1) + item > views[vi]["byteLength"]:
            raise FormatError(f"{name}: accessor {i} reads past its buffer view")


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

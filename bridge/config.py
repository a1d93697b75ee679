"""``posebridge run --config FILE.toml``: a TOML file mirroring every ``run`` flag.

Keys are the flag names without the dashes (``no-vmc`` and ``no_vmc`` both work); repeatable
flags take a list (a single string is accepted too)::

    source = "camera:0"
    vmc = ["127.0.0.1:39539", "192.168.1.20:39539"]
    ws = "127.0.0.1:8765"
    record = ["session.pose.jsonl"]
    mirror = true
    speed = 1.0

A flag given on the command line overrides the file's value (for a repeatable flag the flags
replace the file's list). Relative paths in the file (source, record, avatar) are taken relative
to the file's folder, so a config file works from any current directory.
"""
from __future__ import annotations

import argparse
import os
import tomllib
from dataclasses import dataclass, field, fields
from pathlib import Path

from protocols import FormatError


@dataclass
class RunSettings:
    """Everything ``posebridge run`` needs, after merging defaults ← config file ← flags."""

    source: str | None = None           # None: camera 0 if it opens, else the bundled sample (looping)
    vmc: list[str] = field(default_factory=lambda: ["127.0.0.1:39539"])
    no_vmc: bool = False
    vmc_profile: str | None = None
    ws: str = "127.0.0.1:8765"
    no_ws: bool = False
    record: list[str] = field(default_factory=list)
    avatar: str | None = None
    mirror: bool = False
    no_smoothing: bool = False
    loop: bool = False
    speed: float = 1.0
    fps: float | None = None
    duration: float | None = None
    allow_remote: bool = False
    token: str | None = None
    provider: str | None = None
    threads: int | None = None
    mode: str | None = None
    log_interval: float = 5.0
    config: str | None = None


_TYPES: dict[str, tuple[type, ...]] = {
    "source": (str,), "vmc": (list,), "no_vmc": (bool,), "vmc_profile": (str,), "ws": (str,), "no_ws": (bool,), "record": (list,),
    "avatar": (str,), "mirror": (bool,), "no_smoothing": (bool,), "loop": (bool,), "speed": (int, float),
    "fps": (int, float), "duration": (int, float), "allow_remote": (bool,), "token": (str,),
    "provider": (str,), "threads": (int,), "mode": (str,), "log_interval": (int, float),
}
_PATHS = ("source", "avatar")
_PATH_LISTS = ("record",)


def _is_path_like(value: str) -> bool:
    return not value.startswith("camera:")


def load_config(path: str | os.PathLike) -> dict:
    """The file's settings as ``{field: value}``, paths resolved against the file's folder.

    Raises FormatError (one line) for an unreadable file, bad TOML, unknown keys or wrong types.
    """
    p = Path(path)
    try:
        data = tomllib.loads(p.read_text(encoding="utf-8"))
    except OSError as exc:
        raise FormatError(f"{path}: cannot open config: {exc.strerror}") from None
    except UnicodeDecodeError:
        raise FormatError(f"{path}: config is not UTF-8 text") from None
    except tomllib.TOMLDecodeError as exc:
        raise FormatError(f"{path}: not valid TOML: {exc}") from None
    base = p.resolve().parent
    out: dict = {}
    for key, value in data.items():
        name = key.replace("-", "_")
        if name not in _TYPES:
            known = ", ".join(sorted(k.replace("_", "-") for k in _TYPES))
            raise FormatError(f"{path}: unknown setting {key!r} (known: {known})")
        if name in ("vmc", "record") and isinstance(value, str):
            value = [value]
        types = _TYPES[name]
        ok = isinstance(value, types) and not (isinstance(value, bool) and bool not in types)
        if ok and isinstance(value, list):
            ok = all(isinstance(v, str) for v in value)
        if not ok:
            want = "a list of strings" if list in types else " or ".join(t.__name__ for t in types)
            raise FormatError(f"{path}: setting {key!r} must be {want}, not {value!r}")
        if name in _PATHS and _is_path_like(value):
            value = str(base / value)
        elif name in _PATH_LISTS:
            value = [str(base / v) for v in value]
        out[name] = float(value) if isinstance(value, int) and float in types else value
    return out


def resolve(args: argparse.Namespace) -> RunSettings:
    """Merge: built-in defaults, then ``args.config`` (if any), then every flag the user gave.

    Flags are recognised as "given" when their parsed value is not None (``add_run_arguments``
    declares every default as None for that reason).
    """
    s = RunSettings()
    cfg_path = getattr(args, "config", None)
    if cfg_path:
        for k, v in load_config(cfg_path).items():
            setattr(s, k, v)
        s.config = cfg_path
    for f in fields(RunSettings):
        if f.name == "config":
            continue
        v = getattr(args, f.name, None)
        if v is not None:
            setattr(s, f.name, v)
    return s

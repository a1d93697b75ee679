"""``posebridge run``'s settings: one table (:class:`RunSettings`) from which its flags, the keys of
``--config FILE.toml`` and their type checks, and the help texts with their defaults all come.

Keys are the flag names without the dashes (``no-vmc`` and ``no_vmc`` both work); repeatable
flags take a list (a single string is accepted too)::

    source = "camera:0"
    vmc = ["127.0.0.1:39539", "192.168.1.20:39539"]
    ws = "127.0.0.1:8765"
    record = ["session.pose.jsonl"]
    mirror = true
    speed = 1.0
    smoothing = "live"          # or "off"; ``no-smoothing = true`` is the same as "off"
    smoothing-lag = 1
    smoothing-strength = 0.5
    camera-fov = 60             # the camera's horizontal field of view, degrees
    hands = false               # no hand tracking (the fingers hold their rest pose): --no-hands
    face = false                # no face tracking (no expressions, no gaze): --no-face
    vmc-blend-names = "arkit"   # VMC blend shape names: vrm0 (default), vrm1, arkit
    vmc-in = 39540              # receive VMC blend shapes (and bones) on this UDP port and merge them

A flag given on the command line overrides the file's value (for a repeatable flag the flags
replace the file's list). Relative paths in the file (source, record, avatar) are taken relative
to the file's folder, so a config file works from any current directory.

A setting is added in one place: a :class:`RunSettings` field declared with :func:`setting`.
"""
from __future__ import annotations

import argparse
import math
import os
import tomllib
import types
import typing
from collections.abc import Iterable
from dataclasses import dataclass, field, fields
from pathlib import Path

from posebridge.core.camera import DEFAULT_FOV_DEG
from posebridge.core.solver import MAX_SMOOTHING_LAG, ROOT_MODES
from posebridge.protocols.errors import UserError
from posebridge.protocols.vmc import BLEND_NAMES as VMC_BLEND_NAMES, PROFILES as VMC_PROFILES


class ConfigError(UserError):
    """A config file that cannot be used (unreadable, not TOML, an unknown key, a wrong type), or
    settings that contradict each other; ``str()`` is the one line shown."""


@dataclass(frozen=True)
class Setting:
    """How one :class:`RunSettings` field is spelled on the command line and in a config file.

    ``help``: the flag's help text; ``{default}`` in it is the field's default (a list's items
    joined by ", "; format specs work: ``{default:g}``), so a default is written once, in the field.
    The flag is the field's name with dashes (``--no-NAME`` for a setting that is on by default,
    a ``store_false`` flag); its value's type is the field's. ``metavar``, ``choices``: argparse's.
    ``toml``: the value types a config file may give, when not those of the field's type.
    ``key``: whether a config file may set it. ``path``: a path (or list of paths), taken relative
    to the config file's folder (a ``camera:N`` is not a path). ``check``: the value's own rule,
    run on the merged value (flag, file or default) by :func:`resolve`: the one line that refuses
    it, or None when it is fine.
    """

    help: str
    metavar: str | None = None
    choices: tuple[str, ...] | None = None
    toml: tuple[type, ...] | None = None
    key: bool = True
    path: bool = False
    check: typing.Callable[[typing.Any], str | None] | None = None


def setting(default, help: str, **spelling) -> typing.Any:
    """A :class:`RunSettings` field: its default and its :class:`Setting` (``spelling``: the
    Setting's other fields)."""
    meta = {"setting": Setting(help, **spelling)}
    if isinstance(default, list):
        return field(default_factory=lambda: list(default), metadata=meta)
    return field(default=default, metadata=meta)


#: ``--speed`` bounds: replay timing divides by it (1e-300 would overflow the clock arithmetic).
MIN_SPEED, MAX_SPEED = 1e-3, 1e3


def _check_speed(v: float) -> str | None:
    if not v > 0:
        return f"--speed must be > 0, not {v:g}"
    if not MIN_SPEED <= v <= MAX_SPEED:
        return f"--speed {v:g}: choose from {MIN_SPEED:g} to {MAX_SPEED:g}"
    return None


def _positive(flag: str) -> typing.Callable[[float | None], str | None]:
    """The check of an optional number that must be > 0 when given (``--fps``, ``--duration``)."""
    return lambda v: None if v is None or v > 0 else f"{flag} must be > 0, not {v:g}"


def _check_log_interval(v: float) -> str | None:
    if math.isfinite(v) and v >= 0:
        return None
    return f"--log-interval must be 0 (off) or a number of seconds > 0, not {v:g}"


#: ``--provider`` names (bridge.inference.runtime.PROVIDERS, written out here so that ``--help``
#: does not load onnxruntime).
PROVIDER_CHOICES = "cpu, cuda, tensorrt, coreml, directml, openvino"


@dataclass
class RunSettings:
    """Everything ``posebridge run`` needs, after merging defaults ← config file ← flags. The
    fields' order is the flags' order in ``--help``."""

    source: str | None = setting(   # None: camera 0 if it opens, else the bundled sample (looping)
        None, "camera:N, a video, an image, a folder of images, a *.landmarks.jsonl or a JSON landmark array "
              "(default: camera 0, else the bundled sample, looping)", metavar="SRC", path=True)
    vmc: list[str] = setting(["127.0.0.1:39539"], "VMC/OSC target, repeatable (default {default})",
                             metavar="HOST:PORT")
    no_vmc: bool = setting(False, "no VMC output")
    vmc_profile: str | None = setting(   # None: the "default" profile
        None, f"VMC receiver profile: {', '.join(VMC_PROFILES)} (default \"default\")", metavar="NAME")
    ws: str = setting("127.0.0.1:8765", "WebSocket stream and viewer address (default {default})",
                      metavar="HOST:PORT")
    no_ws: bool = setting(False, "no WebSocket stream or viewer")
    record: list[str] = setting(
        [], "record to .landmarks.jsonl, .pose.jsonl, .vrma, .vrm or .bvh (repeatable; an existing file is "
            "refused unless --overwrite or --append)", metavar="PATH", path=True)
    overwrite: bool = setting(False, "replace --record files that exist")
    append: bool = setting(False, "add to --record journals (.landmarks.jsonl, .pose.jsonl) that exist; "
                                  "their time runs on")
    avatar: str | None = setting(None, "the avatar to solve for and show (default: the bundled mannequin)",
                                 metavar="FILE.vrm", path=True)
    mirror: bool = setting(False, "the avatar mirrors the person")
    smoothing: str = setting(   # core.solver.SMOOTHING_MODES; ``run`` takes live or off (run.solver_config)
        "live", "live: a causal filter on the landmarks (default); off: none (offline needs a whole clip: "
                "posebridge convert)", metavar="{live,off}")
    no_smoothing: bool = setting(   # an alias of smoothing = "off"; resolve() keeps the two agreeing
        False, "the same as --smoothing off")
    smoothing_lag: int = setting(   # frames of fixed lag (live)
        0, f"live: N frames of fixed lag, smoother, N frames later (0–{MAX_SMOOTHING_LAG}, default {{default}})",
        metavar="N")
    smoothing_strength: float = setting(   # scales the filter's process noise
        1.0, "lower = smoother, more lag (default {default})", metavar="X")
    # The avatar in the world (issue 17): the camera model and root motion, for run and convert alike.
    camera_fov: float = setting(
        DEFAULT_FOV_DEG, "the camera's horizontal field of view, degrees (default {default:g}, a typical webcam): "
                         "the camera model that places the hips on the floor", metavar="DEG")
    camera_pitch: float | None = setting(   # degrees down; None: estimated from the person
        None, "the camera's tilt, degrees down (default: estimated from the person's soles, else their vertical)",
        metavar="DEG")
    root: str = setting("relative", "relative: the first tracked frame at the avatar's origin (default); "
                                    "absolute: the place relative to the camera", choices=ROOT_MODES)
    no_root_motion: bool = setting(   # hips x, z at rest and no tilt estimate: the solve before issue 17
        False, "hips stay at the avatar's rest x, z and the camera's tilt is not taken out (the solve before "
               "root motion)")
    loop: bool = setting(False, "restart a video or landmark file at its end")
    speed: float = setting(1.0, "replay speed of files (default {default})", metavar="X", check=_check_speed)
    fps: float | None = setting(None, "camera/image rate, or the timing of a JSON landmark array",
                                check=_positive("--fps"))
    config: str | None = setting(None, "settings file mirroring these flags (flags override it)",
                                 metavar="FILE.toml", key=False)
    duration: float | None = setting(None, "stop after S seconds", metavar="S", check=_positive("--duration"))
    allow_remote: bool = setting(False, "allow a non-loopback --ws address (needs --token)")
    token: str | None = setting(None, "token WebSocket clients must give as ?token=…")
    allow_origin: list[str] = setting(
        [], "a web page origin (https://host:port) besides the viewer's own that may open the stream "
            "(repeatable; other pages are refused)", metavar="URL")
    provider: str | None = setting(   # None: cpu
        None, f"onnxruntime execution provider for inference: {PROVIDER_CHOICES} (those the installed "
              "onnxruntime has; default cpu)", metavar="NAME")
    threads: int | None = setting(None, "onnxruntime threads per model, the models one after the other "
                                        "(default: all cores, and on 2+ cores the hands and face models two at "
                                        "a time on half the cores each)")
    mode: str | None = setting(   # None: video
        None, "inference mode: video (tracked, default) or image (every frame on its own)",
        choices=("video", "image"))
    hands: bool = setting(True, "no hand tracking: faster inference, the fingers keep their rest pose "
                                "(config: hands = false)")
    face: bool = setting(True, "no face tracking: faster inference, no expressions or gaze (config: face = false)")
    vmc_blend_names: str | None = setting(   # None: the VMC profile's (vrm0)
        None, "how VMC blend shapes are named: vrm0 (VRM 0.x presets, default), vrm1 (VRM 1.0 presets), "
              "arkit (perfect sync names)", metavar="NAMES", choices=VMC_BLEND_NAMES)
    vmc_in: str | None = setting(   # [HOST:]PORT; a config file may give the port as a number
        None, "receive VMC blend shapes and bones (a phone face tracker, another posebridge) on this UDP port "
              "(host 127.0.0.1 unless given; 0.0.0.0 for other machines) and merge them into the stream: theirs "
              "win for what they send (default off)", metavar="[HOST:]PORT", toml=(str, int))
    log_interval: float = setting(5.0, "seconds between telemetry log lines (default {default:g}, 0 = off)",
                                  metavar="S", check=_check_log_interval)


#: The settings of the avatar in the world, which ``convert`` has too.
WORLD_SETTINGS = ("camera_fov", "camera_pitch", "root", "no_root_motion")


@dataclass(frozen=True)
class _Entry:
    """A RunSettings field with what its declaration implies: ``kind`` is its value's type (bool,
    int, float, str or list, None left out) and ``toml`` the types a config file may give."""

    name: str
    kind: type
    default: typing.Any
    spelling: Setting

    @property
    def flag(self) -> str:
        dashed = self.name.replace("_", "-")
        return f"--no-{dashed}" if self.kind is bool and self.default else f"--{dashed}"

    @property
    def toml(self) -> tuple[type, ...]:
        # A TOML integer is a number too (``speed = 2``).
        return self.spelling.toml or {float: (int, float)}.get(self.kind, (self.kind,))

    def help(self) -> str:
        shown = ", ".join(self.default) if isinstance(self.default, list) else self.default
        return self.spelling.help.format(default=shown).replace("%", "%%")   # argparse formats % too


def _kind(annotation) -> type:
    """``str | None`` → str, ``list[str]`` → list, ``float`` → float."""
    if isinstance(annotation, types.UnionType):
        (annotation,) = [a for a in typing.get_args(annotation) if a is not type(None)]
    return typing.get_origin(annotation) or annotation


def _table() -> dict[str, _Entry]:
    hints = typing.get_type_hints(RunSettings)
    blank = RunSettings()
    return {f.name: _Entry(f.name, _kind(hints[f.name]), getattr(blank, f.name), f.metadata["setting"])
            for f in fields(RunSettings)}


#: Every setting, in RunSettings' order.
TABLE: dict[str, _Entry] = _table()
#: The keys a config file may set (field names; dashes work too) and the value types each takes.
KEYS: dict[str, tuple[type, ...]] = {name: e.toml for name, e in TABLE.items() if e.spelling.key}


def add_flags(parser: argparse.ArgumentParser, names: Iterable[str] | None = None, *, layered: bool = True) -> None:
    """The flags of the named settings (all of them by default, in the table's order).

    ``layered`` (``run``): every default None, so that :func:`resolve` tells a flag given from one
    left out and a config file's value applies unless the flag is given; else the table's
    defaults (``convert``, which has no config file)."""
    for name in TABLE if names is None else names:
        e = TABLE[name]
        kw: dict = {"dest": name, "help": e.help(), "metavar": e.spelling.metavar, "choices": e.spelling.choices}
        if e.kind is bool:
            kw = {"dest": name, "help": kw["help"], "action": "store_false" if e.default else "store_true"}
        elif e.kind is list:
            kw["action"] = "append"
        elif e.kind in (int, float):
            kw["type"] = e.kind
        kw["default"] = None if layered else (list(e.default) if e.kind is list else e.default)
        parser.add_argument(e.flag, **kw)


#: A settings file is a few lines; anything larger is not one.
MAX_CONFIG = 1 << 20


def _is_path_like(value: str) -> bool:
    return not value.startswith("camera:")


def _read_toml(path: str | os.PathLike) -> dict:
    p = Path(path)
    try:
        if p.exists() and not p.is_file():   # /dev/zero, a FIFO: never read to their end
            raise ConfigError(f"{path}: cannot open config: not a regular file")
        with open(p, "rb") as fh:
            raw = fh.read(MAX_CONFIG + 1)
        if len(raw) > MAX_CONFIG:
            raise ConfigError(f"{path}: cannot open config: larger than {MAX_CONFIG // 1024} KB")
        return tomllib.loads(raw.decode("utf-8"))
    except OSError as exc:
        raise ConfigError(f"{path}: cannot open config: {exc.strerror}") from None
    except UnicodeDecodeError:
        raise ConfigError(f"{path}: config is not UTF-8 text") from None
    except tomllib.TOMLDecodeError as exc:
        raise ConfigError(f"{path}: not valid TOML: {exc}") from None
    except RecursionError:   # tomllib parses nested arrays and tables recursively
        raise ConfigError(f"{path}: not valid TOML: nested too deeply") from None


def _value(e: _Entry, key: str, value, base: Path, path) -> typing.Any:
    """A config file's ``value`` for ``e``, checked against its types, paths resolved against
    ``base``; ConfigError naming ``key`` otherwise."""
    if e.kind is list and isinstance(value, str):
        value = [value]
    want = e.toml
    ok = isinstance(value, want) and not (isinstance(value, bool) and bool not in want)
    if ok and isinstance(value, list):
        ok = all(isinstance(v, str) for v in value)
    if not ok:
        wanted = "a list of strings" if list in want else " or ".join(t.__name__ for t in want)
        shown = repr(value) if len(repr(value)) <= 80 else repr(value)[:60] + "…"
        raise ConfigError(f"{path}: setting {key!r} must be {wanted}, not {shown}")
    if e.spelling.path:
        if isinstance(value, list):
            value = [str(base / v) for v in value]
        elif _is_path_like(value):
            value = str(base / value)
    if isinstance(value, int) and float in want:
        try:
            value = float(value)
        except OverflowError:   # a TOML integer past a double's range
            raise ConfigError(f"{path}: setting {key!r} is out of range") from None
    elif isinstance(value, int) and not isinstance(value, bool) and abs(value) > 2 ** 31:
        raise ConfigError(f"{path}: setting {key!r} is out of range")
    return value


def load_config(path: str | os.PathLike) -> dict:
    """The file's settings as ``{field: value}``, paths resolved against the file's folder.

    Raises ConfigError (one line) for an unreadable file, bad TOML, unknown keys or wrong types.
    """
    data = _read_toml(path)
    base = Path(path).resolve().parent
    out: dict = {}
    for key, value in data.items():
        name = key.replace("-", "_")
        if name not in KEYS:
            known = ", ".join(sorted(k.replace("_", "-") for k in KEYS))
            raise ConfigError(f"{path}: unknown setting {key!r} (known: {known})")
        out[name] = _value(TABLE[name], key, value, base, path)
    return out


def _apply(s: RunSettings, given: dict, where: str | None) -> None:
    """Set one layer's values on ``s``. ``no_smoothing`` is an alias of ``smoothing = "off"``,
    applied within its own layer, so a later layer's ``smoothing`` still overrides it."""
    no_smoothing = given.pop("no_smoothing", None)
    for k, v in given.items():
        setattr(s, k, v)
    if no_smoothing:
        mode = given.get("smoothing")
        if mode is not None and mode != "off":
            raise ConfigError(f"--no-smoothing contradicts --smoothing {mode}; give one of them" if where is None else
                              f"{where}: no-smoothing = true contradicts smoothing = {mode!r}; give one of them")
        s.smoothing = "off"
    s.no_smoothing = s.smoothing == "off"


def resolve(args: argparse.Namespace) -> RunSettings:
    """Merge: built-in defaults, then ``args.config`` (if any), then every flag the user gave.

    Flags are recognised as "given" when their parsed value is not None (``add_flags`` declares
    every default as None for that reason). The smoothing values are checked later, by
    ``SolverConfig``.
    """
    s = RunSettings()
    cfg_path = getattr(args, "config", None)
    if cfg_path:
        _apply(s, load_config(cfg_path), str(cfg_path))
        s.config = cfg_path
    flags = {name: getattr(args, name, None) for name in TABLE if name != "config"}
    _apply(s, {k: v for k, v in flags.items() if v is not None}, None)
    for name, spec in TABLE.items():
        problem = spec.spelling.check(getattr(s, name)) if spec.spelling.check else None
        if problem:
            raise ConfigError(problem)
    return s

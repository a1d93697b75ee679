"""VMC protocol (OSC over UDP) Performer messages, sans I/O: Pose + Skeleton → datagrams (bytes).

We are a VMC *Performer*: every frame we send the whole body to a *Marionette* (VSeeFace, Warudo,
VNyan, VMagicMirror, EVMC4U …), see INTEROP.md and protocol.vmc.info (v3.1).

Per frame, in this order, packed into as few OSC bundles as fit in :data:`MAX_DATAGRAM` bytes:

- ``/VMC/Ext/Root/Pos`` s "root", f px py pz, f qx qy qz qw (the profile's root pose, Unity frame)
- ``/VMC/Ext/Bone/Pos`` s HumanBodyBones name, f px py pz, f qx qy qz qw — for every bone of the
  pose, its **local** pose in Unity's frame: the position is the avatar's rest local translation
  (``Skeleton.rest_local``; receivers that sync positions collapse the body when fed zeros), the
  hips position is the pose's ``hips_position`` (rest height included), the rotation the pose's
  local rotation of the normalized bone.
- ``/VMC/Ext/Blend/Val`` s name, f weight — one per expression of ``Pose.expressions`` (weights
  0–1, clipped), named as the profile's :attr:`VmcProfile.blend_names` says, then exactly one
  ``/VMC/Ext/Blend/Apply`` (none when the frame carries no face: ``expressions`` is None).
- Eye bones: ``/VMC/Ext/Bone/Pos`` ``LeftEye``/``RightEye`` after the body's, as the other bones
  (the eye's rest offset from the head, the pose's ``eyes`` rotation converted the same way), for
  the eye bones the encoder is given (``eyes``: an avatar's whose lookAt is ``bone`` type) while
  the pose carries them (the face tracked). Receivers keep a bone's last value, so the frame after
  the eyes stop (the face lost) sends them once at rest (identity); then nothing until they return.
- ``/VMC/Ext/OK`` i 1 [, i calibration state, i calibration mode, i tracking status]
- ``/VMC/Ext/T`` f seconds since the sender started (never Unix time: as float32, 1.6e9 has a
  128 s resolution and VSeeFace ignores such senders).

Frames: the pose is VRM1 normalized (right-handed, +Y up, faces +Z, +X = avatar's left); VMC is
Unity (left-handed, +Y up, faces +Z, +X = avatar's right). The conversion is
``core.frames.vrm1_to_unity_position`` ``(−x, y, z)`` and ``vrm1_to_unity_rotation``
``(x, −y, −z, w)``. Units: metres, seconds. Every float is an OSC ``f`` (big-endian float32).

Receiver profiles (:data:`PROFILES`) — where today's Marionettes differ (INTEROP.md):

``default``
    The VMC spec's form: root identity at the origin, ``/VMC/Ext/OK 1`` only, Unity local
    rotations of normalized bones — what VSeeFace and EVMC4U apply (VSeeFace shows VRM 0 avatars
    only; the Unity rotations are the same for VRM 0 and 1). Bone positions are always the rest
    translations because EVMC4U syncs positions by default and collapses an avatar fed zeros.
``extended``
    ``/VMC/Ext/OK 1, 3, 0, tracking`` (the spec's optional calibration state "calibrated",
    calibration mode "normal", tracking status 1/0 from ``Pose.tracked``) for receivers that act on
    tracking loss. Receivers must ignore extra arguments, but the short form is what every one of
    them handles, hence not the default.
``vnyan+z``
    The root turned 180° about Y. XR Animator ships per-app modes for root facing (VSeeFace,
    Warudo, VNyan, "VNyan +Z"); this is our reading of the last one, not checked against VNyan
    itself. Bones are unchanged.

Blend shape names (:data:`BLEND_NAMES`, the profile's ``blend_names``; ``dataclasses.replace`` a
profile to combine it with any of them):

``vrm0`` (default)
    VRM 1.0 presets as VRM 0.x's BlendShapePreset names (:data:`VRM0_NAMES`: ``aa`` → ``A``,
    ``blinkLeft`` → ``Blink_L``, ``happy`` → ``Joy`` …), what VSeeFace and EVMC4U's VRM 0 avatars
    take; any other (custom, perfect sync) name as the avatar spells it.
``vrm1``
    Every name as the pose has it (VRM 1.0 preset names, custom names as spelled).
``arkit``
    Perfect sync only: names that are ARKit blend shapes in any case, with or without a
    ``BlendShape.`` prefix, sent in ARKit's spelling (``eyeBlinkLeft``, ``jawOpen`` …); other
    names (VRM presets, other custom expressions) are not sent.
"""
from __future__ import annotations

import struct
from collections.abc import Mapping
from dataclasses import dataclass, replace

import numpy as np

from posebridge.core.bones import UNITY_NAME
from posebridge.core.face_landmarks import BLENDSHAPE_NAMES
from posebridge.core.frames import vrm1_to_unity_position, vrm1_to_unity_rotation
from posebridge.core.pose import Pose
from posebridge.core.skeleton import Skeleton

#: The eye bones a bone lookAt turns (VRM 1.0 names; Unity's LeftEye/RightEye).
EYES = ("leftEye", "rightEye")
#: Keep every datagram within one Ethernet MTU (INTEROP.md: ~1500 bytes).
MAX_DATAGRAM = 1500
DEFAULT_PORT = 39539

# VMC message addresses (protocol.vmc.info). Root/Bone: s name, f px py pz, f qx qy qz qw (Unity
# frame, local to the parent; Root/Pos may append 6 floats, scale and offset, since VMC 2.1).
# Blend/Val: s blend shape name, f value 0..1, applied together on the next Blend/Apply.
ROOT_POS = "/VMC/Ext/Root/Pos"
BONE_POS = "/VMC/Ext/Bone/Pos"
BLEND_VAL = "/VMC/Ext/Blend/Val"
BLEND_APPLY = "/VMC/Ext/Blend/Apply"
OK = "/VMC/Ext/OK"
TIME = "/VMC/Ext/T"

#: VRM 1.0 expression presets → VRM 0.x BlendShapePreset names as VMC receivers spell them (UniVRM 0.x's
#: enum; VRM 1.0's ``surprised`` has no 0.x preset and goes by its own name, as UniVRM's migration
#: does).
VRM0_NAMES: dict[str, str] = {
    "aa": "A", "ih": "I", "ou": "U", "ee": "E", "oh": "O",
    "blink": "Blink", "blinkLeft": "Blink_L", "blinkRight": "Blink_R",
    "happy": "Joy", "angry": "Angry", "sad": "Sorrow", "relaxed": "Fun", "surprised": "Surprised",
    "lookUp": "LookUp", "lookDown": "LookDown", "lookLeft": "LookLeft", "lookRight": "LookRight",
    "neutral": "Neutral",
}
#: ARKit's 52 blend shape names (MediaPipe's 51 + ``tongueOut``), keyed by their lower case.
ARKIT_NAMES: dict[str, str] = {n.lower(): n for n in BLENDSHAPE_NAMES[1:] + ("tongueOut",)}
#: Longest expression name sent, bytes of UTF-8 (padded): far above any avatar's, far below a bundle.
MAX_BLEND_NAME = 256
#: The choices of :attr:`VmcProfile.blend_names`.
BLEND_NAMES = ("vrm0", "vrm1", "arkit")


def arkit_name(name: str) -> str | None:
    """ARKit's spelling of an expression name that is an ARKit blend shape (any case, an optional
    ``BlendShape.`` prefix, as perfect-sync avatars name them), else None."""
    low = name.lower()
    if low.startswith("blendshape."):
        low = low[len("blendshape."):]
    return ARKIT_NAMES.get(low)


def blend_name(name: str, blend_names: str) -> str | None:
    """The name ``/VMC/Ext/Blend/Val`` carries for expression ``name`` under ``blend_names``
    (:data:`BLEND_NAMES`), or None when that profile does not send it."""
    if blend_names == "vrm0":
        return VRM0_NAMES.get(name, name)
    if blend_names == "vrm1":
        return name
    return arkit_name(name)


_BUNDLE_HEAD = b"#bundle\x00" + struct.pack(">Q", 1)  # time tag 1 = "immediately"


def osc_string(s: str, encoding: str = "ascii") -> bytes:
    """An OSC string: ASCII (``encoding``), NUL-terminated, padded to a multiple of 4 bytes."""
    b = s.encode(encoding) + b"\x00"
    return b + b"\x00" * (-len(b) % 4)


def osc_message(address: str, tags: str, *args) -> bytes:
    """One OSC message; ``tags`` without the comma, of ``s`` / ``f`` / ``i`` only."""
    out = [osc_string(address), osc_string("," + tags)]
    for tag, a in zip(tags, args, strict=True):
        if tag == "s":
            out.append(osc_string(a))
        elif tag == "f":
            out.append(struct.pack(">f", a))
        elif tag == "i":
            out.append(struct.pack(">i", a))
        else:
            raise ValueError(f"unsupported OSC type tag {tag!r}")
    return b"".join(out)


def osc_bundle(messages: list[bytes]) -> bytes:
    """An OSC bundle (time tag "immediately") holding ``messages``."""
    return _BUNDLE_HEAD + b"".join(struct.pack(">i", len(m)) + m for m in messages)


@dataclass(frozen=True)
class VmcProfile:
    """How one kind of receiver wants the stream.

    root_rotation: Unity-frame quaternion ``[x, y, z, w]`` sent in ``/VMC/Ext/Root/Pos``.
    extended_ok: send calibration state/mode and tracking status with ``/VMC/Ext/OK``.
    blend_names: how ``/VMC/Ext/Blend/Val`` names expressions, one of :data:`BLEND_NAMES`.
    """

    name: str
    root_rotation: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 1.0)
    extended_ok: bool = False
    blend_names: str = "vrm0"

    def __post_init__(self):
        if self.blend_names not in BLEND_NAMES:
            raise ValueError(f"unknown VMC blend shape names {self.blend_names!r}: choose {', '.join(BLEND_NAMES)}")


PROFILES: dict[str, VmcProfile] = {
    "default": VmcProfile("default"),
    "extended": VmcProfile("extended", extended_ok=True),
    "vnyan+z": VmcProfile("vnyan+z", root_rotation=(0.0, 1.0, 0.0, 0.0)),
}


def get_profile(profile: str | VmcProfile, blend_names: str | None = None) -> VmcProfile:
    """A profile by name (or the profile itself), with its ``blend_names`` replaced when given
    (``--vmc-blend-names``); ValueError naming the choices otherwise."""
    if not isinstance(profile, VmcProfile):
        try:
            profile = PROFILES[profile]
        except KeyError:
            raise ValueError(f"unknown VMC profile {profile!r}: choose {', '.join(PROFILES)}") from None
    if blend_names is not None and blend_names != profile.blend_names:
        profile = replace(profile, blend_names=blend_names)
    return profile


# Static byte prefixes: everything of a Bone/Pos message before its 7 floats.
_BONE_PREFIX = osc_string(BONE_POS) + osc_string(",sfffffff")
_ROOT_PREFIX = osc_string(ROOT_POS) + osc_string(",sfffffff") + osc_string("root")
_T_PREFIX = osc_string(TIME) + osc_string(",f")
_BLEND_PREFIX = osc_string(BLEND_VAL) + osc_string(",sf")
_APPLY_MSG = osc_string(BLEND_APPLY) + osc_string(",")
_BONE_SIZE_FLOATS = 7 * 4


class VmcEncoder:
    """Encodes poses of one skeleton into VMC datagrams. Reuse one per stream: layouts are cached.

    skeleton: the avatar's rest skeleton (VRM1 normalized) whose ``rest_local`` are the positions.
    profile: a name in :data:`PROFILES` or a :class:`VmcProfile`.
    eyes: the eye bones to send (``leftEye``/``rightEye`` → ``(3,)`` rest offset from the head,
    VRM1 normalized metres: ``bridge.solving.look_at_eyes``); none by default.
    """

    def __init__(self, skeleton: Skeleton, profile: str | VmcProfile = "default",
                 eyes: Mapping[str, np.ndarray] | None = None):
        self.skeleton = skeleton
        self.profile = get_profile(profile)
        self.eyes = {e: np.asarray(v, dtype=np.float64) for e, v in (eyes or {}).items()
                     if e in EYES and not skeleton.has(e)}
        self._eyes_sent = False   # the last frame sent eye rotations (rest goes once after them)
        root = struct.pack(">7f", 0.0, 0.0, 0.0, *self.profile.root_rotation)
        self._root_msg = _ROOT_PREFIX + root
        self._layouts: dict[tuple, _Layout] = {}
        self._blend: dict[tuple[str, ...], tuple[list[int], list[bytes]]] = {}

    def _layout(self, bones: tuple[str, ...], blends: tuple[bytes, ...] | None) -> "_Layout":
        key = (bones, blends)
        lay = self._layouts.get(key)
        if lay is None:
            if len(self._layouts) > 64:   # expression names that change every frame: no unbounded cache
                self._layouts.clear()
            lay = self._layouts[key] = _Layout(bones, self.skeleton, len(self._root_msg), blends, self.eyes)
        return lay

    def _eye_rotations(self, pose: Pose) -> dict[str, np.ndarray]:
        """The eye bones this frame sends and their normalized local rotations (see the module
        docstring): the pose's for the eyes given, else rest once after a frame that sent them."""
        got = {e: pose.eyes[e] for e in self.eyes if e in pose.eyes} if pose.eyes else {}
        if not got and self._eyes_sent:
            got = {e: np.array([0.0, 0.0, 0.0, 1.0]) for e in self.eyes}
            self._eyes_sent = False
        else:
            self._eyes_sent = bool(got)
        return got

    def _blend_prefixes(self, names: tuple[str, ...]) -> tuple[list[int], list[bytes]]:
        """For one frame's expression names: which of them the profile sends (their indices) and
        each one's Blend/Val prefix (address, tags, name). Names are UTF-8, as VMC senders and
        receivers (uOSC, python-osc) take them: custom expressions are often not ASCII."""
        got = self._blend.get(names)
        if got is None:
            if len(self._blend) > 64:
                self._blend.clear()
            keep, prefixes = [], []
            for i, n in enumerate(names):
                out = blend_name(n, self.profile.blend_names)
                try:
                    name = None if out is None or "\x00" in out else osc_string(out, "utf-8")
                except UnicodeEncodeError:   # a lone surrogate (a JSON "\ud800" escape in a VRM)
                    name = None
                # A name no receiver could take (not UTF-8, a NUL inside, longer than any avatar's
                # expression name, which would overflow a bundle) is not sent.
                if name is not None and len(name) <= MAX_BLEND_NAME:
                    keep.append(i)
                    prefixes.append(_BLEND_PREFIX + name)
            got = self._blend[names] = (keep, prefixes)
        return got

    def encode(self, pose: Pose, t: float) -> list[bytes]:
        """Datagrams for one frame. ``t``: seconds since the sender started (``/VMC/Ext/T``)."""
        blends = None
        if pose.expressions is not None:
            keep, blends = self._blend_prefixes(tuple(pose.expressions))
            weights = list(pose.expressions.values())
            values = np.clip(np.array([weights[i] for i in keep], dtype=np.float64), 0.0, 1.0)
            blends = tuple(blends)
        eyes = self._eye_rotations(pose)
        lay = self._layout(tuple(pose.bones) + tuple(eyes), blends)
        # (B, 7) floats per bone: Unity local position, Unity local rotation, as big-endian float32.
        data = lay.floats
        rotations = np.concatenate([pose.rotations, list(eyes.values())]) if eyes else pose.rotations
        data[:, 3:] = vrm1_to_unity_rotation(rotations)
        if lay.hips >= 0:
            data[lay.hips, :3] = vrm1_to_unity_position(pose.hips_position)
        raw = data.astype(">f4").tobytes()
        msgs = [self._root_msg]
        msgs += [p + raw[i * _BONE_SIZE_FLOATS:(i + 1) * _BONE_SIZE_FLOATS] for i, p in enumerate(lay.prefixes)]
        if blends is not None:
            # A NaN weight (never expected) is sent as 0: a receiver would carry it into its mesh.
            w = np.nan_to_num(values, nan=0.0).astype(">f4").tobytes()
            msgs += [p + w[4 * i:4 * i + 4] for i, p in enumerate(blends)]
            msgs.append(_APPLY_MSG)
        msgs.append(self._ok(pose.tracked))
        msgs.append(_T_PREFIX + struct.pack(">f", t))
        return [osc_bundle(msgs[a:b]) for a, b in lay.groups]

    def _ok(self, tracked: bool) -> bytes:
        if self.profile.extended_ok:
            return osc_message(OK, "iiii", 1, 3, 0, 1 if tracked else 0)
        return osc_message(OK, "i", 1)


class _Layout:
    """Per bone list: message prefixes, rest positions and how messages split into bundles."""

    def __init__(self, bones: tuple[str, ...], skeleton: Skeleton, root_size: int,
                 blends: tuple[bytes, ...] | None = None, eyes: Mapping[str, np.ndarray] | None = None):
        unknown = [b for b in bones if b not in UNITY_NAME]
        if unknown:
            raise ValueError(f"pose has bones without a Unity name: {', '.join(unknown)}")
        self.prefixes = [_BONE_PREFIX + osc_string(UNITY_NAME[b]) for b in bones]
        self.floats = np.zeros((len(bones), 7))
        rest_local = skeleton.rest_local
        for i, b in enumerate(bones):
            # A bone the skeleton lacks keeps zero translation (only rotations matter for it).
            # "+ 0.0" turns the conversion's −0.0 into 0.0 (same value, tidier dumps).
            if skeleton.has(b):
                self.floats[i, :3] = vrm1_to_unity_position(rest_local[skeleton.index[b]]) + 0.0
            elif eyes and b in eyes:   # an eye bone: its rest offset from the head
                self.floats[i, :3] = vrm1_to_unity_position(eyes[b]) + 0.0
        self.hips = bones.index("hips") if "hips" in bones else -1
        ok_size = len(osc_message(OK, "iiii", 1, 3, 0, 1))  # the longer form
        t_size = len(_T_PREFIX) + 4
        sizes = [root_size] + [len(p) + _BONE_SIZE_FLOATS for p in self.prefixes]
        if blends is not None:
            sizes += [len(p) + 4 for p in blends] + [len(_APPLY_MSG)]
        sizes += [ok_size, t_size]
        self.groups = _pack(sizes, MAX_DATAGRAM - len(_BUNDLE_HEAD))


def _pack(sizes: list[int], budget: int) -> list[tuple[int, int]]:
    """Greedy, order-keeping split of bundle elements (each + its 4-byte size) into ≤ budget runs."""
    groups, start, used = [], 0, 0
    for i, s in enumerate(sizes):
        s += 4
        if used + s > budget and i > start:
            groups.append((start, i))
            start, used = i, 0
        used += s
    groups.append((start, len(sizes)))
    return groups


def encode_frame(pose: Pose, skeleton: Skeleton, t: float, profile: str | VmcProfile = "default",
                 eyes: Mapping[str, np.ndarray] | None = None) -> list[bytes]:
    """One-shot :meth:`VmcEncoder.encode` (build a VmcEncoder for a stream instead)."""
    return VmcEncoder(skeleton, profile, eyes).encode(pose, t)


# --------------------------------------------------------------------------------------------------
# Reading: what a datagram from any VMC Performer holds (posebridge vmc monitor). Sans I/O.
# --------------------------------------------------------------------------------------------------

#: Argument types each VMC message starts with; later spec versions may append more (Root/Pos's
#: scale and offset, OK's calibration and tracking), so extra arguments are fine.
SIGNATURES: dict[str, str] = {ROOT_POS: "sfffffff", BONE_POS: "sfffffff", BLEND_VAL: "sf",
                              BLEND_APPLY: "", OK: "i", TIME: "f"}

#: OSC type tags python-osc decodes; it skips any other with a log line and misreads what
#: follows, so a message using one is counted as malformed instead.
_KNOWN_TAGS = frozenset("ihfdsbrmtTFN[]")
_BUNDLE_TAG = b"#bundle\x00"


@dataclass(frozen=True)
class VmcMessage:
    """One OSC message: its address, its decoded arguments (str / float / int / bool / bytes …),
    and ``problem``, why the arguments do not fit :data:`SIGNATURES` (None when they fit or the
    address is not one of them)."""

    address: str
    args: tuple
    problem: str | None = None


@dataclass(frozen=True)
class VmcDatagram:
    """What one UDP datagram holds.

    size: bytes. messages: every message in order, nested bundles flattened.
    bundles: the number of elements of each bundle in it, outermost first (empty for a lone message).
    error: why it is not a well-formed OSC packet; then ``messages`` and ``bundles`` are empty.
    """

    size: int
    messages: tuple[VmcMessage, ...] = ()
    bundles: tuple[int, ...] = ()
    error: str | None = None


def read_datagram(data: bytes) -> VmcDatagram:
    """Parse one datagram with python-osc, never raising: a malformed packet gives ``error``.

    python-osc trusts a bundle's element sizes (a negative one loops forever, one past the end is
    silently cut short) and skips unknown type tags, so the framing and the tags are checked here
    first; python-osc then decodes the values.
    """
    from pythonosc.osc_bundle import OscBundle
    from pythonosc.osc_message import OscMessage

    problem = _packet_problem(data)
    if problem:
        return VmcDatagram(len(data), error=problem)
    try:
        if data.startswith(_BUNDLE_TAG):
            messages, bundles = [], []
            _flatten(OscBundle(data), messages, bundles)
        else:
            messages, bundles = [OscMessage(data)], []
        out = tuple(VmcMessage(m.address, tuple(m.params), _args_problem(m.address, m.params)) for m in messages)
    except Exception as exc:  # noqa: BLE001 - any decoding failure of untrusted bytes is "malformed"
        # python-osc's own ParseErrors, and what it lets through (UnicodeDecodeError from a non-UTF-8
        # string, OverflowError from a time tag argument past datetime's range).
        return VmcDatagram(len(data), error=f"undecodable: {_reason(exc)}"[:200])
    return VmcDatagram(len(data), out, tuple(bundles))


def _reason(exc: BaseException) -> str:
    """The innermost cause python-osc wrapped (its ParseErrors nest the real one in ``args``)."""
    if isinstance(exc, UnicodeDecodeError):
        return "a string argument is not UTF-8"
    inner = [a for a in exc.args if isinstance(a, BaseException)]
    return _reason(inner[-1]) if inner else (str(exc) or type(exc).__name__)


def _flatten(bundle, messages: list, bundles: list) -> None:
    bundles.append(bundle.num_contents)
    for item in bundle:
        if hasattr(item, "address"):
            messages.append(item)
        else:
            _flatten(item, messages, bundles)


def _packet_problem(data: bytes, depth: int = 0) -> str | None:
    """Why ``data`` is not an OSC message or bundle (framing and type tags only), else None."""
    if not data:
        return "empty datagram"
    if len(data) % 4:
        return f"{len(data)} bytes, not a multiple of 4"
    if data.startswith(b"/"):
        return _message_problem(data)
    if not data.startswith(_BUNDLE_TAG):
        return f"neither an OSC message nor a bundle (starts with {data[:8]!r})"
    if depth > 8:
        return "bundles nested more than 8 deep"
    if len(data) < 16:
        return "bundle shorter than its time tag"
    i = 16
    while i < len(data):
        if i + 4 > len(data):
            return "bundle element size cut short"
        n = int.from_bytes(data[i:i + 4], "big", signed=True)
        i += 4
        if n <= 0 or n % 4 or i + n > len(data):
            return f"bundle element of size {n} with {len(data) - i} bytes left"
        problem = _packet_problem(data[i:i + n], depth + 1)
        if problem:
            return f"in a bundle: {problem}"
        i += n
    return None


def _message_problem(data: bytes) -> str | None:
    """Address and type tag string readable, every tag one python-osc decodes."""
    from pythonosc.parsing import osc_types

    try:
        _, i = osc_types.get_string(data, 0)
        if i == len(data):
            return None  # no type tag string: a message without arguments (old OSC)
        tags, _ = osc_types.get_string(data, i)
    except (osc_types.ParseError, UnicodeDecodeError) as exc:
        return f"unreadable address or type tags ({exc})"[:200]
    if not tags.startswith(","):
        return f"type tags {tags[:20]!r} do not start with ','"
    unknown = set(tags[1:]) - _KNOWN_TAGS
    if unknown:
        return f"unsupported OSC type tag {''.join(sorted(unknown))!r}"
    return None


def _args_problem(address: str, args: list) -> str | None:
    """Why ``args`` do not start with the types :data:`SIGNATURES` names for ``address``."""
    sig = SIGNATURES.get(address)
    if sig is None:
        return None
    kinds = {"s": str, "f": float, "i": int}
    if len(args) < len(sig) or any(type(a) is not kinds[t] for t, a in zip(sig, args)):
        got = "".join({str: "s", float: "f", int: "i"}.get(type(a), "?") for a in args)
        return f"{address} wants arguments {sig or 'none'}, got {got or 'none'}"
    return None

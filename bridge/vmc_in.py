"""``--vmc-in PORT``: receive VMC blend shapes (and optionally bones) from another Performer — a
phone face tracker, another posebridge — and overlay them on our own poses (theirs win for what
they send).

API (what the pipeline uses)::

    check_no_loop("127.0.0.1", port, vmc_targets)  # UserError: --vmc-in would hear our own --vmc
    rx = VmcReceiver(port, host="127.0.0.1", bones=False, max_age=DEFAULT_MAX_AGE)  # binds now;
    rx.start()                                   # UserError (one line) when the port is taken
    ...
    pose = merge(pose, rx.received(), time.monotonic(),   # every frame, before the outputs
                 names=target.names)             # optional: the avatar's expression names
    rx.stats()                                   # VmcInStats: counts, drops per reason; .summary()
    rx.stop()                                    # joins the thread, releases the port

- :class:`VmcReceiver`: a bound UDP socket (``bridge.vmc_monitor.VmcListener``, the one place that
  opens a listening VMC socket) read by its own daemon thread. Each datagram is parsed by
  ``protocols.vmc.read_datagram`` (python-osc, with its framing checked first), so nothing a sender
  sends can raise out of it. It keeps the latest value of every blend shape and bone, each with its
  arrival time (``time.monotonic()`` seconds).
- :class:`Received`: an immutable snapshot of that state, taken under the receiver's lock.
- :func:`merge`: pure; the pose with the fresh received values overlaid.

Blend shapes (``/VMC/Ext/Blend/Val`` s name, f weight) are held back until the next
``/VMC/Ext/Blend/Apply``, as VMC receivers (EVMC4U, VSeeFace) apply them; a name keeps its last
applied weight (clipped to [0, 1]) until it is sent again or grows older than ``max_age``.
Names are matched to the pose's naming case-insensitively (EVMC4U lower-cases them): VRM 0.x
preset names (``A``, ``Blink_L``, ``Joy`` …) become VRM 1.0's (``aa``, ``blinkLeft``, ``happy``),
VRM 1.0 presets keep their spelling, ARKit names (``eyeBlinkLeft``, any case, with or without a
``BlendShape.`` prefix) are spelled as ARKit does, any other name is kept as sent; a name the pose
already carries in another spelling takes the pose's spelling.

Bones (``/VMC/Ext/Bone/Pos`` s Unity HumanBodyBones name, f px py pz, f qx qy qz qw), when
``bones=True``: the Unity local rotation of a normalized bone, converted to VRM1 normalized by
``core.frames`` (the VRM1 ↔ Unity flip is its own inverse: rotation ``(x, −y, −z, w)``, position
``(−x, y, z)``); names by ``core.bones.UNITY_NAME``. Only the hips' position is kept (VRM1 metres,
the sender's avatar's hips height), and :func:`merge` applies it only when asked, since the
sender's avatar is rarely ours. Bones the pose does not carry are not added, but for the eye bones
(``LeftEye``/``RightEye``, which the body skeleton does not solve): they go to ``Pose.eyes``, the
one place our own gaze's eye rotations are (a pose without them gets them), and leave through the
VMC sender as ours would, for an avatar whose lookAt turns eye bones.

Dropped, counted by reason in :attr:`VmcInStats.dropped` and logged at most once per 5 s a reason
(``bridge.ratelog``): datagrams ``oversized`` (over ``max_datagram`` bytes) or ``malformed`` (not
OSC), messages with ``bad arguments`` (types other than VMC's), ``bad value`` (NaN/inf, a zero
quaternion), ``unknown bone``, ``name too long`` (over 256 bytes), ``too many names`` (past
:data:`MAX_NAMES` distinct ones), ``unknown address`` (not ``/VMC/…``), and datagrams past
:data:`MAX_RATE` a second as ``flood`` (unparsed: a flood must not starve the pipeline). VMC messages we do not
use (Root/Pos, OK, T, Cam, bones while ``bones=False`` …) are counted as ``unused``, not logged.
"""
from __future__ import annotations

import functools
import logging
import math
import threading
from collections import Counter
from dataclasses import dataclass, field, replace
from types import MappingProxyType
from typing import Iterable, Mapping

import numpy as np

from posebridge.core.bones import UNITY_NAME
from posebridge.core.frames import vrm1_to_unity_position, vrm1_to_unity_rotation
from posebridge.core.pose import Pose
from posebridge.errors import UserError
from posebridge.protocols.vmc import (BLEND_APPLY, BLEND_VAL, BONE_POS, EYES, MAX_BLEND_NAME, arkit_name,
                                      read_datagram)
from posebridge.protocols.vrm0 import VRM0_PRESETS
from posebridge.ratelog import RateLog
from posebridge.vmc_monitor import VmcListener

log = logging.getLogger("posebridge.vmc_in")

#: Seconds after its arrival that a received value stops counting: a tracker that stopped (a phone
#: locked) must not freeze the face; VMC senders send every 16-33 ms.
DEFAULT_MAX_AGE = 0.5
#: The largest datagram taken, bytes: what one UDP datagram can carry (VMC senders keep theirs
#: within an MTU, ours within protocols.vmc.MAX_DATAGRAM = 1500).
MAX_DATAGRAM_IN = 64 * 1024
#: Distinct blend shape names (and pending Blend/Val names) kept at most: a sender inventing names
#: cannot grow memory. ARKit's 52 plus an avatar's presets and customs fit many times over.
MAX_NAMES = 512
#: Datagrams parsed per second at most (all senders together): a sender sends ~6 a frame at 30-60
#: fps; parsing a full-body frame costs ~4 ms of Python here, so a flood past this would take the
#: pipeline's interpreter time. The rest of that second is dropped unparsed as ``flood``.
MAX_RATE = 2000
#: Seconds between two log lines of the same drop reason.
LOG_EVERY_S = 5.0
#: How often the receiver thread wakes to check for stop() while nothing arrives.
_POLL_S = 0.05

# Received spelling (lower case) → the canonical one: VRM 0.x presets → VRM 1.0, VRM 1.0 presets as
# spelled by the spec. ARKit names go through protocols.vmc.arkit_name.
_PRESETS: dict[str, str] = {**{v.lower(): v for v in VRM0_PRESETS.values()}, **VRM0_PRESETS}
# Unity HumanBodyBones names (lower case: be lenient) → VRM 1.0 names, the inverse of core.bones'.
_VRM_BONE: dict[str, str] = {u.lower(): n for n, u in UNITY_NAME.items()}

# Datagram- and message-level drop reasons (the keys of VmcInStats.dropped).
OVERSIZED, MALFORMED, BAD_ARGS, BAD_VALUE = "oversized", "malformed", "bad arguments", "bad value"
UNKNOWN_BONE, NAME_TOO_LONG, TOO_MANY = "unknown bone", "name too long", "too many names"
UNKNOWN_ADDRESS, UNUSED, FLOOD = "unknown address", "unused", "flood"
_QUIET = frozenset({UNUSED})


@functools.lru_cache(maxsize=4096)   # merge asks for the pose's names every frame
def canonical_name(name: str) -> str:
    """The expression name ``name`` stands for: ARKit's spelling for an ARKit blend shape (any case,
    optional ``BlendShape.`` prefix), VRM 1.0's preset name for a VRM 0.x or 1.0 preset (any case),
    else ``name`` itself."""
    a = arkit_name(name)
    if a is not None:
        return a
    return _PRESETS.get(name.lower(), name)


@dataclass(frozen=True)
class Received:
    """A snapshot of what a :class:`VmcReceiver` holds. Times are ``time.monotonic()`` seconds.

    expressions: canonical name (:func:`canonical_name`) → (weight in [0, 1], arrival time).
    bones: VRM 1.0 bone name → (``(4,)`` local rotation ``[x, y, z, w]`` of the normalized bone,
    VRM1 normalized, unit length; arrival time); the eye bones (``leftEye``/``rightEye``) too.
    hips_position: ``((3,)`` VRM1 metres of the sender's hips, arrival time) or None.
    max_age: seconds after arrival a value is still applied.
    """

    expressions: Mapping[str, tuple[float, float]] = field(default_factory=dict)
    bones: Mapping[str, tuple[np.ndarray, float]] = field(default_factory=dict)
    hips_position: tuple[np.ndarray, float] | None = None
    max_age: float = DEFAULT_MAX_AGE

    def fresh(self, now: float) -> "Received":
        """Only the values at most ``max_age`` old at ``now``."""
        lim = now - self.max_age
        hp = self.hips_position if self.hips_position is not None and self.hips_position[1] >= lim else None
        return Received({n: v for n, v in self.expressions.items() if v[1] >= lim},
                        {n: v for n, v in self.bones.items() if v[1] >= lim}, hp, self.max_age)


def merge(pose: Pose, received: Received, now: float, *, hips_position: bool = False,
          names: Iterable[str] | None = None) -> Pose:
    """``pose`` with ``received``'s values that are fresh at ``now`` overlaid: theirs win for what
    they send. Pure (``pose`` is not changed); ``pose`` itself when nothing fresh applies.

    Expressions: each received name in the pose's spelling when the pose has it (matched by
    :func:`canonical_name`, case-insensitively), else in the spelling of ``names`` (the avatar's
    expression names, ``ExpressionTarget.names``) when given — and dropped when the avatar has no
    such expression —, else its canonical spelling; the pose's other expressions are kept. A pose without expressions (``None``: no face tracked) gets only the
    received ones. ``look_at`` is left as it is.
    Bones: the rotation of each bone the pose carries, its sign chosen nearest the pose's own
    (``dot ≥ 0``, so a pose's sign continuity survives the overlay); bones it lacks are skipped,
    but for the eye bones (:data:`protocols.vmc.EYES`), which go to ``pose.eyes`` (added to a pose
    without them; the sign nearest the pose's own eye where it has one). Neither is mirrored with
    ``--mirror``: that flips our camera's person, not what another Performer sends.
    hips_position: take the sender's hips position too (off by default: it is the sender's avatar's).
    """
    r = received.fresh(now)
    exprs = pose.expressions
    if r.expressions:
        avatar = None if names is None else {canonical_name(n).lower(): n for n in names}
        mine = {canonical_name(n).lower(): n for n in (pose.expressions or ())}
        exprs = dict(pose.expressions or {})
        for canon, (w, _) in r.expressions.items():
            key = canon.lower()
            name = mine.get(key) or (canon if avatar is None else avatar.get(key))
            if name is not None:
                exprs[name] = w
        if not exprs and pose.expressions is None:
            exprs = None   # nothing the avatar has: still "no face"
    rotations, eyes = pose.rotations, pose.eyes
    if r.bones:
        index = {b: i for i, b in enumerate(pose.bones)}
        hits = [(index[b], q) for b, (q, _) in r.bones.items() if b in index]
        if hits:
            rotations = np.array(pose.rotations, dtype=np.float64, copy=True)
            for i, q in hits:
                rotations[i] = q if float(np.dot(q, rotations[i])) >= 0.0 else -q
        got = [(e, r.bones[e][0]) for e in EYES if e in r.bones and e not in index]
        if got:
            eyes = dict(pose.eyes or {})
            for e, q in got:
                mine = eyes.get(e)
                eyes[e] = q.copy() if mine is None or float(np.dot(q, mine)) >= 0.0 else -q
    hips = pose.hips_position
    if hips_position and r.hips_position is not None:
        hips = r.hips_position[0].copy()
    if exprs is pose.expressions and rotations is pose.rotations and hips is pose.hips_position \
            and eyes is pose.eyes:
        return pose
    return replace(pose, expressions=exprs, rotations=rotations, hips_position=hips, eyes=eyes)


_LOCAL = frozenset({"127.0.0.1", "localhost", "::1", "0.0.0.0", "::", ""})


def check_no_loop(host: str, port: int, targets: Iterable[tuple[str, int]]) -> None:
    """UserError (one line) when a VMC target (``--vmc HOST:PORT``) is the ``--vmc-in`` address:
    we would receive our own stream, and since received values win, the face and bones would
    freeze on the first frame sent. Compares names, not resolved addresses (a target named by this
    machine's LAN address is not caught)."""
    for th, tp in targets:
        same_host = th == host or (th.lower() in _LOCAL and host.lower() in _LOCAL) or host in ("0.0.0.0", "::")
        if tp == port and same_host:
            raise UserError(f"--vmc-in {host}:{port} is also a --vmc target ({th}:{tp}): posebridge would "
                            "receive its own stream; use another port for one of them")


@dataclass
class VmcInStats:
    """Totals since the receiver started: datagrams and bytes read, Blend/Apply and Bone/Pos messages
    taken, ``dropped`` per reason (datagrams for ``oversized``/``malformed``, messages otherwise),
    ``last_arrival`` (monotonic s of the last datagram, None before any)."""

    datagrams: int = 0
    bytes: int = 0
    applies: int = 0
    bones: int = 0
    dropped: Counter = field(default_factory=Counter)
    last_arrival: float | None = None

    def copy(self) -> "VmcInStats":
        return replace(self, dropped=Counter(self.dropped))

    def summary(self) -> str:
        """One line for the log at stop: ``"1200 datagrams (96 kB), 200 applies, 0 bones; dropped:
        malformed 3, unused 400"``."""
        drops = ", ".join(f"{k} {n}" for k, n in sorted(self.dropped.items())) or "none"
        return (f"{self.datagrams} datagrams ({self.bytes / 1000:.0f} kB), {self.applies} applies, "
                f"{self.bones} bones; dropped: {drops}")


class VmcInState:
    """What arrived over VMC: the latest blend shapes and bones. ``add`` takes one datagram; the
    caller passes the arrival time. Thread-safe (one lock); never raises on any input bytes."""

    def __init__(self, bones: bool = False, max_age: float = DEFAULT_MAX_AGE,
                 max_datagram: int = MAX_DATAGRAM_IN, ratelog: RateLog | None = None,
                 max_rate: int = MAX_RATE):
        if not max_age > 0 or not math.isfinite(max_age):
            raise ValueError(f"max_age must be a positive number of seconds, not {max_age!r}")
        self.take_bones, self.max_age, self.max_datagram = bones, float(max_age), int(max_datagram)
        self._log = ratelog or RateLog(log, LOG_EVERY_S)
        self._lock = threading.Lock()
        self._pending: dict[str, tuple[str, float]] = {}   # lower canonical → (canonical, weight)
        self._expr: dict[str, tuple[str, float, float]] = {}  # lower canonical → (canonical, weight, t)
        self._bones: dict[str, tuple[np.ndarray, float]] = {}
        self._hips: tuple[np.ndarray, float] | None = None
        self._stats = VmcInStats()
        self.max_rate = max_rate
        self._window, self._in_window = -math.inf, 0   # start (s) and datagrams of the rate window

    def _drop(self, reason: str, sender: str, detail: str) -> None:
        self._stats.dropped[reason] += 1
        if reason not in _QUIET:
            self._log.warn(reason, "VMC in: dropped from %s (%s): %s", sender, reason, detail)

    def add(self, data: bytes, sender: str, now: float) -> None:
        """Take one datagram from ``sender`` ("host:port") that arrived at ``now`` (monotonic s)."""
        with self._lock:
            st = self._stats
            st.datagrams += 1
            st.bytes += len(data)
            st.last_arrival = now
            if not now - self._window < 1.0:
                self._window, self._in_window = now, 0
            self._in_window += 1
            if self._in_window > self.max_rate:
                self._drop(FLOOD, sender, f"more than {self.max_rate} datagrams in a second")
                return
        # Parsed outside the lock: the pipeline's received() never waits on python-osc. An oversized
        # datagram is not parsed at all: its cost is what a cap is for.
        d = read_datagram(data) if len(data) <= self.max_datagram else None
        with self._lock:
            if d is None:
                self._drop(OVERSIZED, sender, f"{len(data)} bytes, over {self.max_datagram}")
                return
            if d.error:
                self._drop(MALFORMED, sender, d.error)
                return
            for m in d.messages:
                if m.problem:
                    self._drop(BAD_ARGS, sender, m.problem)
                elif m.address == BLEND_VAL:
                    self._blend_val(m.args[0], m.args[1], sender)
                elif m.address == BLEND_APPLY:
                    st.applies += 1
                    for key, (canon, w) in self._pending.items():
                        if key in self._expr or len(self._expr) < MAX_NAMES:
                            self._expr[key] = (canon, w, now)
                        else:
                            self._drop(TOO_MANY, sender, f"more than {MAX_NAMES} blend shape names")
                    self._pending.clear()
                elif m.address == BONE_POS and self.take_bones:
                    self._bone(m.args, sender, now)
                elif m.address.startswith("/VMC/"):
                    self._drop(UNUSED, sender, m.address)
                else:
                    self._drop(UNKNOWN_ADDRESS, sender, m.address[:80])

    def _blend_val(self, name: str, w: float, sender: str) -> None:
        if len(name.encode("utf-8", "surrogatepass")) > MAX_BLEND_NAME:
            self._drop(NAME_TOO_LONG, sender, f"a blend shape name of {len(name)} characters")
            return
        if not math.isfinite(w):
            self._drop(BAD_VALUE, sender, f"blend shape {name[:40]!r} weight {w}")
            return
        canon = canonical_name(name)
        key = canon.lower()
        if key not in self._pending and len(self._pending) >= MAX_NAMES:
            self._drop(TOO_MANY, sender, f"more than {MAX_NAMES} blend shape names before an Apply")
            return
        self._pending[key] = (canon, min(max(w, 0.0), 1.0))

    def _bone(self, args: tuple, sender: str, now: float) -> None:
        bone = _VRM_BONE.get(args[0].lower())
        if bone is None:
            self._drop(UNKNOWN_BONE, sender, repr(args[0][:40]))
            return
        v = args[1:8]
        # Plain floats, not numpy, per value: a full body is ~55 bones a frame, 30-60 frames a second.
        n = math.hypot(*v[3:])
        if not all(map(math.isfinite, v)) or not n > 1e-6 or not math.isfinite(n):
            self._drop(BAD_VALUE, sender, f"bone {args[0]} {list(v)}")
            return
        self._stats.bones += 1
        # Unity → VRM1: the flip is its own inverse (core.frames).
        self._bones[bone] = (vrm1_to_unity_rotation(np.array(v[3:]) / n), now)
        if bone == "hips":
            self._hips = (vrm1_to_unity_position(np.array(v[:3])), now)

    def received(self) -> Received:
        """A snapshot of the applied values (stale ones included: :func:`merge` filters by age)."""
        with self._lock:
            return Received(MappingProxyType({c: (w, t) for c, w, t in self._expr.values()}),
                            MappingProxyType(dict(self._bones)), self._hips, self.max_age)

    def stats(self) -> VmcInStats:
        with self._lock:
            return self._stats.copy()


class VmcReceiver(VmcInState):
    """A :class:`VmcInState` fed by a UDP socket on ``host:port`` in its own daemon thread.

    The socket is bound on construction (UserError, one line, when it cannot be: a Marionette or
    another receiver on the port); ``start()`` starts reading, ``stop()`` ends the thread and closes
    the socket (the port is free again when it returns). ``port=0`` binds any free port
    (:attr:`port` says which).
    """

    def __init__(self, port: int, host: str = "127.0.0.1", bones: bool = False,
                 max_age: float = DEFAULT_MAX_AGE, max_datagram: int = MAX_DATAGRAM_IN, max_rate: int = MAX_RATE):
        super().__init__(bones=bones, max_age=max_age, max_datagram=max_datagram, max_rate=max_rate)
        self._listener = VmcListener(host, port)
        # VmcListener hands every datagram to its ``tally`` (``add(data, sender, now)``): us.
        self._listener.tally = self
        self.address: str = self._listener.address
        self.port: int = self._listener.sock.getsockname()[1]
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None

    def start(self) -> "VmcReceiver":
        if self._thread is None:
            self._thread = threading.Thread(target=self._run, name="posebridge-vmc-in", daemon=True)
            self._thread.start()
            log.info("VMC in: listening on %s (UDP)%s", self.address, ", bones too" if self.take_bones else "")
        return self

    def _run(self) -> None:
        while not self._stop.is_set():
            try:
                self._listener.poll(_POLL_S)
            except OSError as exc:   # the socket closed under us: nothing more to read
                if not self._stop.is_set():
                    log.warning("VMC in: stopped reading %s: %s", self.address, exc.strerror or exc)
                return
            except Exception as exc:  # noqa: BLE001 - a bug here must not end the daemon's input
                self._log.warn("internal", "VMC in: a datagram failed: %s: %s", type(exc).__name__, exc)

    def stop(self) -> None:
        """Stop reading and release the port. Idempotent."""
        self._stop.set()
        if self._thread is not None:
            self._thread.join(timeout=5.0)
        self._listener.close()

    def __enter__(self) -> "VmcReceiver":
        return self.start()

    def __exit__(self, *exc) -> None:
        self.stop()

"""Sends VMC datagrams (protocols.vmc) over UDP to several Marionettes at once.

One connected, non-blocking UDP socket per target, so that a target that refuses (ICMP port
unreachable, reported by Linux as ECONNREFUSED on that socket's next send) or whose send buffer is
full only drops its own datagrams: never the other targets', never a stall of the caller's loop.
"""
from __future__ import annotations

import logging
import time
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from posebridge.errors import UserError
from posebridge.udp import udp_socket
from posebridge.core.pose import Pose
from posebridge.core.skeleton import Skeleton
from posebridge.protocols.vmc import DEFAULT_PORT, VmcEncoder, VmcProfile

log = logging.getLogger("posebridge.vmc")

#: Seconds between two log lines about the same failing target.
_LOG_EVERY = 10.0


def parse_target(text: str, default_port: int = DEFAULT_PORT) -> tuple[str, int]:
    """``"HOST:PORT"`` / ``"HOST"`` / ``":PORT"`` / ``"[v6]:PORT"`` → (host, port); VmcTargetError
    (a ValueError) if bad. Also fits ``--ws HOST:PORT`` with ``default_port=8765``."""
    host, port = text, None
    if text.startswith("["):
        host, _, rest = text[1:].partition("]")
        port = rest[1:] if rest.startswith(":") else None
    elif text.count(":") == 1:
        host, port = text.split(":")
    try:
        p = default_port if port in (None, "") else int(port)
    except ValueError:
        raise VmcTargetError(f"{text!r}: the port must be a number (HOST:PORT)") from None
    if not 0 < p < 65536:
        raise VmcTargetError(f"{text!r}: the port must be 1–65535")
    return host or "127.0.0.1", p


class VmcTargetError(UserError, ValueError):
    """A bad ``--vmc`` target or profile; ``str()`` is one line (the command line prints it)."""


@dataclass
class TargetStats:
    host: str
    port: int
    datagrams: int = 0
    errors: int = 0
    last_error: str | None = None


class _Target:
    def __init__(self, host: str, port: int):
        self.stats = TargetStats(host, port)
        # Connected: refusals come back on this socket only.
        self.sock = udp_socket(host, port, f"VMC target {host}:{port}", error=VmcTargetError)
        self._logged = -_LOG_EVERY

    def send(self, datagrams: list[bytes]) -> None:
        for d in datagrams:
            try:
                self.sock.send(d)
                self.stats.datagrams += 1
            except OSError as exc:  # refused, unreachable, buffer full: drop this target's frame
                self.stats.errors += 1
                self.stats.last_error = exc.strerror or type(exc).__name__
                now = time.monotonic()
                if now - self._logged >= _LOG_EVERY:
                    self._logged = now
                    log.warning("VMC %s:%d: %s; skipping its datagrams (no receiver listening?)",
                                self.stats.host, self.stats.port, self.stats.last_error)
                return


class VmcSender:
    """A VMC Performer over UDP.

    targets: ``[(host, port), …]`` Marionettes (default port 39539); each gets every datagram.
    skeleton: the avatar's rest skeleton (VRM1 normalized) — its rest local translations are sent
        as bone positions.
    profile: a receiver profile name of ``protocols.vmc.PROFILES`` ("default", "extended",
        "vnyan+z") or a VmcProfile.
    eyes: the avatar's eye bones the gaze turns, with their rest offsets from the head
        (``bridge.solving.look_at_eyes``); none sent without them.

    ``send(pose)`` encodes once and sends to all targets; it never raises for a failing target and
    never blocks. ``/VMC/Ext/T`` is seconds since this sender was created (monotonic clock).
    Raises VmcTargetError (a UserError and ValueError, one line) for an unknown profile or an
    unresolvable host.
    """

    def __init__(self, targets: list[tuple[str, int]], skeleton: Skeleton,
                 profile: str | VmcProfile = "default", eyes: Mapping[str, np.ndarray] | None = None):
        try:
            self.encoder = VmcEncoder(skeleton, profile, eyes)
        except ValueError as exc:
            raise VmcTargetError(str(exc)) from None
        self._targets: list[_Target] = []
        try:
            for host, port in targets:
                self._targets.append(_Target(host, int(port)))
        except BaseException:
            self.close()
            raise
        self._start = time.monotonic()
        self.frames = 0

    def send(self, pose: Pose) -> None:
        """Send one frame (all bones) to every target."""
        datagrams = self.encoder.encode(pose, time.monotonic() - self._start)
        for t in self._targets:
            t.send(datagrams)
        self.frames += 1

    def status(self) -> dict:
        """JSON-ready counters: frames sent and per-target datagrams/errors."""
        return {"frames": self.frames, "profile": self.encoder.profile.name,
                "targets": [vars(t.stats).copy() for t in self._targets]}

    @property
    def targets(self) -> list[TargetStats]:
        return [t.stats for t in self._targets]

    def close(self) -> None:
        """Close the sockets; idempotent."""
        for t in self._targets:
            t.sock.close()
        self._targets = []

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

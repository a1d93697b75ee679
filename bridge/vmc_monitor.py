"""``posebridge vmc monitor``: a live view of the VMC stream arriving on a UDP port.

For a user checking what a Performer (VSeeFace, posebridge, XR Animator …) sends: who sends, how
many frames, bones and blend shapes per second, the root and hips positions, datagram and bundle
sizes, the message addresses seen and how many datagrams were malformed. It listens where a
Marionette would (default 127.0.0.1:39539), so stop the Marionette first or point the Performer
at another port.

Datagrams come from a plain UDP socket and are decoded by ``protocols.vmc.read_datagram``
(python-osc), so a malformed one is counted, never a crash. Positions are shown as received:
Unity's frame (left-handed, +Y up, +X = the avatar's right), metres. Rates are per second of the
monotonic clock at arrival.
"""
from __future__ import annotations

import argparse
import errno
import select
import shutil
import sys
import textwrap
import time
from collections import Counter, deque
from dataclasses import dataclass, field
from typing import TextIO

from posebridge.errors import UserError
from posebridge.udp import udp_socket
from posebridge.protocols.vmc import (BLEND_APPLY, BLEND_VAL, BONE_POS, DEFAULT_PORT, OK, ROOT_POS, TIME,
                           VmcDatagram, read_datagram)

#: Seconds between redraws on a terminal, between plain lines otherwise.
REFRESH_S = 0.5
LINE_EVERY_S = 5.0
#: Live rates are over this many seconds of recent traffic (smooths 30 fps to a steady number).
RATE_WINDOW_S = 2.0
#: Datagrams read per wake-up at most, so a flood cannot starve the view.
_BATCH = 5000


@dataclass
class SenderStats:
    """One sender (its UDP source address): datagrams, bytes, first and last arrival (monotonic s)."""

    datagrams: int = 0
    bytes: int = 0
    first: float = 0.0
    last: float = 0.0


@dataclass
class VmcTally:
    """Running totals of what arrived. Pure: the caller passes the arrival time ``now``.

    frames are ``/VMC/Ext/OK`` messages (the spec's once-per-frame "available"), or ``/VMC/Ext/T``
    for a sender that sends no OK. root/hips: the last ``Root/Pos`` / ``Bone/Pos Hips`` position,
    Unity frame, metres.
    """

    datagrams: int = 0
    bytes: int = 0
    malformed: int = 0
    last_malformed: str | None = None
    bad_messages: int = 0
    last_bad: str | None = None
    senders: dict[str, SenderStats] = field(default_factory=dict)
    addresses: Counter = field(default_factory=Counter)
    bone_names: set[str] = field(default_factory=set)
    blend_names: set[str] = field(default_factory=set)
    root: tuple[float, float, float] | None = None
    hips: tuple[float, float, float] | None = None
    sender_time: float | None = None
    datagram_sizes: tuple[int, int] | None = None  # min, max bytes
    bundle_sizes: tuple[int, int] | None = None  # min, max elements of one bundle
    first: float | None = None
    last: float | None = None

    def add(self, data: bytes, sender: str, now: float) -> VmcDatagram:
        """Count one datagram from ``sender`` ("host:port") that arrived at ``now`` (s)."""
        d = read_datagram(data)
        self.datagrams += 1
        self.bytes += len(data)
        s = self.senders.get(sender)
        if s is None:
            s = self.senders[sender] = SenderStats(first=now)
        s.datagrams += 1
        s.bytes += len(data)
        s.last = now
        self.first = now if self.first is None else self.first
        self.last = now
        self.datagram_sizes = _extend(self.datagram_sizes, len(data))
        if d.error:
            self.malformed += 1
            self.last_malformed = f"{sender}: {d.error}"
            return d
        for n in d.bundles:
            self.bundle_sizes = _extend(self.bundle_sizes, n)
        for m in d.messages:
            self.addresses[m.address] += 1
            if m.problem:
                self.bad_messages += 1
                self.last_bad = f"{sender}: {m.problem}"
                continue
            a = m.args
            if m.address == BONE_POS:
                self.bone_names.add(a[0])
                if a[0] == "Hips":
                    self.hips = (a[1], a[2], a[3])
            elif m.address == ROOT_POS:
                self.root = (a[1], a[2], a[3])
            elif m.address == BLEND_VAL:
                self.blend_names.add(a[0])
            elif m.address == TIME:
                self.sender_time = a[0]
        return d

    @property
    def frames(self) -> int:
        return self.addresses[OK] or self.addresses[TIME]

    def counts(self) -> dict[str, int]:
        """The totals that have a rate: datagrams, frames, bones, blend values, applies."""
        return {"datagrams": self.datagrams, "frames": self.frames, "bones": self.addresses[BONE_POS],
                "blend": self.addresses[BLEND_VAL], "applies": self.addresses[BLEND_APPLY]}

    def average_rates(self) -> dict[str, float]:
        """Per-second rates over the whole stream (first to last arrival).

        N frames span N − 1 frame intervals, so each total is taken per frame and times the frame
        rate (N − 1) / span: 30 frames of 55 bones sent at 30 fps give 1650 bones/s, not 1707.
        """
        c = self.counts()
        span = (self.last - self.first) if self.first is not None else 0.0
        if span <= 0:
            return {k: 0.0 for k in c}
        if c["frames"] >= 2:
            fps = (c["frames"] - 1) / span
            return {k: v / c["frames"] * fps for k, v in c.items()}
        return {k: v / span for k, v in c.items()}


def _extend(r: tuple[int, int] | None, v: int) -> tuple[int, int]:
    return (v, v) if r is None else (min(r[0], v), max(r[1], v))


class RateWindow:
    """Rates of :meth:`VmcTally.counts` over the last ``window`` seconds, from snapshots."""

    def __init__(self, window: float, now: float, counts: dict[str, int]):
        self.window = window
        self._snaps: deque[tuple[float, dict[str, int]]] = deque([(now, counts)])

    def update(self, now: float, counts: dict[str, int]) -> dict[str, float]:
        """Record ``counts`` at ``now`` and return per-second rates since ~``window`` s ago."""
        self._snaps.append((now, counts))
        while len(self._snaps) > 2 and self._snaps[1][0] <= now - self.window:
            self._snaps.popleft()
        t0, c0 = self._snaps[0]
        dt = now - t0
        return {k: (v - c0.get(k, 0)) / dt if dt > 0 else 0.0 for k, v in counts.items()}


# --------------------------------------------------------------------------------------------------
# Text
# --------------------------------------------------------------------------------------------------

def _xyz(p: tuple[float, float, float] | None) -> str:
    # "+ 0.0" after rounding: a mirrored 0 (-0.0, or -0.0001) shows as 0.000, not -0.000.
    return "none" if p is None else "(" + ", ".join(f"{round(v, 3) + 0.0:.3f}" for v in p) + ")"


def _range(r: tuple[int, int] | None, unit: str) -> str:
    if r is None:
        return f"no {unit}"
    return f"{r[0]} {unit}" if r[0] == r[1] else f"{r[0]}-{r[1]} {unit}"


def _names(names: set[str], most: int = 12) -> str:
    s = sorted(names)
    return ", ".join(s[:most]) + (f" (+{len(s) - most} more)" if len(s) > most else "")


def _senders(t: VmcTally, now: float, most: int = 4) -> list[str]:
    items = sorted(t.senders.items(), key=lambda kv: -kv[1].datagrams)
    lines = [f"{k}: {s.datagrams} datagrams, {s.bytes} bytes, last {now - s.last:.1f} s ago" for k, s in items[:most]]
    return lines + ([f"(+{len(items) - most} more)"] if len(items) > most else [])


_INDENT = " " * 12


def view_lines(t: VmcTally, rates: dict[str, float], listen: str, elapsed: float, now: float,
               width: int = 100) -> list[str]:
    """The terminal view: one topic a line, the message list wrapped to ``width`` (ASCII only:
    any console can show it)."""
    head = f"posebridge vmc monitor on {listen} (UDP), {elapsed:.0f} s; Ctrl+C to stop"
    if not t.datagrams:
        return [head, f"waiting for datagrams: point the VMC sender (Performer) at {listen}"]
    frames = t.frames
    per_frame = f"{t.addresses[BONE_POS] / frames:.1f} per frame, " if frames else ""
    clock = f"; sender clock /VMC/Ext/T {t.sender_time:.2f} s" if t.sender_time is not None else ""
    msgs = ", ".join(f"{a} {n}" for a, n in sorted(t.addresses.items(), key=lambda kv: (-kv[1], kv[0])))
    senders = _senders(t, now)
    lines = [
        head,
        f"senders     {senders[0]}",
        *(_INDENT + s for s in senders[1:]),
        f"frames      {rates['frames']:.1f}/s{clock}",
        f"bones       {rates['bones']:.0f}/s, {per_frame}{len(t.bone_names)} names",
        f"blend       {rates['blend']:.0f} values/s, {rates['applies']:.1f} applies/s, "
        f"{len(t.blend_names)} names{': ' + _names(t.blend_names) if t.blend_names else ''}",
        f"root        {_xyz(t.root)}",
        f"hips        {_xyz(t.hips)}",
        f"datagrams   {rates['datagrams']:.1f}/s, {_range(t.datagram_sizes, 'bytes')}; "
        f"bundles of {_range(t.bundle_sizes, 'messages')}",
        *textwrap.wrap(msgs or "none", width, initial_indent="messages    ", subsequent_indent=_INDENT,
                       break_long_words=False, break_on_hyphens=False),
        f"malformed   {t.malformed} datagrams, {t.bad_messages} messages with wrong arguments",
    ]
    for last in (t.last_malformed, t.last_bad):
        if last:
            lines.append(f"  last: {last}")
    return lines


def status_line(t: VmcTally, rates: dict[str, float], listen: str, elapsed: float) -> str:
    """One line for logs and the final summary (``rates``: per second)."""
    head = f"posebridge vmc monitor: {elapsed:.1f} s on {listen}"
    if not t.datagrams:
        return f"{head}: no datagrams (is the VMC sender pointed at this host and port?)"
    blend = f": {_names(t.blend_names, 6)}," if t.blend_names else ""
    line = (f"{head}: {t.datagrams} datagrams from {', '.join(sorted(t.senders))}; "
            f"{t.frames} frames ({rates['frames']:.1f}/s), bones {len(t.bone_names)} "
            f"({rates['bones']:.0f}/s), blend shapes {len(t.blend_names)}{blend} "
            f"{rates['applies']:.1f} applies/s; root {_xyz(t.root)}, hips {_xyz(t.hips)}; "
            f"{_range(t.datagram_sizes, 'bytes')}, bundles of {_range(t.bundle_sizes, 'messages')}; "
            f"malformed {t.malformed}, wrong arguments {t.bad_messages}")
    return line + (f"; last malformed: {t.last_malformed}" if t.last_malformed else "")


# --------------------------------------------------------------------------------------------------
# Socket
# --------------------------------------------------------------------------------------------------

class VmcListener:
    """A bound UDP socket feeding a :class:`VmcTally`. ``poll(timeout)`` reads what arrives.

    Raises UserError (one line) when the address cannot be bound (a Marionette on the port …).
    """

    def __init__(self, host: str = "127.0.0.1", port: int = DEFAULT_PORT):
        try:
            # A big receive buffer: bursts between two reads (a redraw) must not be dropped.
            self.sock = udp_socket(host, port, f"cannot listen on {host}:{port}", bind=True, rcvbuf=4 << 20)
        except OSError as exc:
            hint = {errno.EADDRINUSE: " (another VMC receiver, e.g. VSeeFace or a second monitor, has this "
                                      "port: stop it or use --port)",
                    errno.EADDRNOTAVAIL: " (not an address of this machine; --host 0.0.0.0 listens on all)",
                    }.get(exc.errno, "")
            raise UserError(f"cannot listen on {host}:{port}: {exc.strerror or exc}{hint}") from None
        self.address = _addr_text(self.sock.getsockname())
        self.tally = VmcTally()

    def poll(self, timeout: float) -> int:
        """Wait up to ``timeout`` s for datagrams; count all that are queued. Returns how many."""
        ready, _, _ = select.select([self.sock], [], [], max(timeout, 0.0))
        if not ready:
            return 0
        n = 0
        while n < _BATCH:
            try:
                data, addr = self.sock.recvfrom(65536)
            except (BlockingIOError, InterruptedError):
                break
            except ConnectionResetError:  # Windows: an ICMP "port unreachable" for an earlier send
                continue
            self.tally.add(data, _addr_text(addr), time.monotonic())
            n += 1
        return n

    def close(self) -> None:
        self.sock.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def _addr_text(addr: tuple) -> str:
    host, port = addr[0], addr[1]
    return f"[{host}]:{port}" if ":" in host else f"{host}:{port}"


# --------------------------------------------------------------------------------------------------
# Command line
# --------------------------------------------------------------------------------------------------

def _port(text: str) -> int:
    try:
        p = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a port number") from None
    if not 0 < p < 65536:
        raise argparse.ArgumentTypeError(f"port {p} out of range (1-65535)")
    return p


def _seconds(text: str) -> float:
    try:
        s = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number of seconds") from None
    if not s > 0 or s == float("inf"):
        raise argparse.ArgumentTypeError(f"{text}: the duration must be a positive number of seconds")
    return s


def add_monitor_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--port", type=_port, default=DEFAULT_PORT,
                        help=f"UDP port to listen on (default {DEFAULT_PORT}, the Marionettes' port)")
    parser.add_argument("--host", default="127.0.0.1",
                        help="address to listen on (default 127.0.0.1; 0.0.0.0 for senders on other machines)")
    parser.add_argument("--duration", type=_seconds, metavar="S",
                        help="stop after S seconds (default: run until Ctrl+C)")


def monitor_main(args: argparse.Namespace, out: TextIO | None = None) -> int:
    """Listen, show the stream until ``--duration`` or Ctrl+C, then print one summary line; 0.

    On a terminal the view is redrawn in place every 0.5 s; otherwise a plain line every 5 s.
    """
    out = out or sys.stdout
    tty = out.isatty()
    with VmcListener(args.host, args.port) as listener:
        t = listener.tally
        start = time.monotonic()
        end = start + args.duration if args.duration else float("inf")
        every = REFRESH_S if tty else LINE_EVERY_S
        window = RateWindow(RATE_WINDOW_S if tty else LINE_EVERY_S, start, t.counts())
        next_show, drawn = start + (0.0 if tty else every), 0
        try:
            while True:
                now = time.monotonic()
                if now >= end:
                    break
                if now >= next_show:
                    rates = window.update(now, t.counts())
                    if tty:
                        drawn = _draw(out, view_lines(t, rates, listener.address, now - start, now, _width()), drawn)
                    else:
                        print(status_line(t, rates, listener.address, now - start), file=out, flush=True)
                    next_show += every
                    if next_show <= now:  # a slow terminal fell behind: skip, do not burst
                        next_show = now + every
                listener.poll(min(next_show, end) - now)
        except KeyboardInterrupt:
            pass  # the summary below is the answer to Ctrl+C
        now = time.monotonic()
        if tty:
            _draw(out, view_lines(t, window.update(now, t.counts()), listener.address, now - start, now, _width()),
                  drawn)
        print(status_line(t, t.average_rates(), listener.address, now - start), file=out, flush=True)
    return 0


def _width() -> int:
    return max(40, shutil.get_terminal_size().columns - 1)


def _draw(out: TextIO, lines: list[str], drawn: int) -> int:
    """Redraw the view in place: up ``drawn`` lines, clear below, write (cut to the terminal's
    width, since a line the terminal wraps would throw the next redraw's line count off)."""
    width = _width()
    text = (f"\x1b[{drawn}F" if drawn else "") + "\x1b[J" + "".join(line[:width] + "\n" for line in lines)
    out.write(text)
    out.flush()
    return len(lines)

"""The one place that opens a UDP socket: resolve the host, a socket of its address family,
connected (a sender's target) or bound (a listener), non-blocking. Used by the VMC sender
(bridge/vmc_sender.py) and the VMC listeners (bridge/vmc_monitor.py, and through it --vmc-in)."""
from __future__ import annotations

import socket

from posebridge.errors import UserError


def udp_socket(host: str, port: int, what: str, *, bind: bool = False, rcvbuf: int | None = None,
               error: type[UserError] = UserError) -> socket.socket:
    """A non-blocking UDP socket of ``host``'s address family (IPv4 or IPv6), connected to
    ``(host, port)`` — a sender's, so that a target's refusals come back on its own socket only —
    or, with ``bind``, bound to it (``rcvbuf``: its receive buffer, bytes).

    Raises ``error`` (one line: "``what``: cannot resolve the host (…)") for a host that does not
    resolve, and the OSError of ``connect``/``bind`` as it is (the socket closed) for the caller to
    word.
    """
    try:
        family, _, _, _, addr = socket.getaddrinfo(host, port, type=socket.SOCK_DGRAM)[0]
    except socket.gaierror as exc:
        raise error(f"{what}: cannot resolve the host ({exc.strerror})") from None
    sock = socket.socket(family, socket.SOCK_DGRAM)
    try:
        if rcvbuf:
            sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, rcvbuf)
        if bind:
            sock.bind(addr)
        else:
            sock.connect(addr)
        sock.setblocking(False)
    except OSError:
        sock.close()
        raise
    return sock

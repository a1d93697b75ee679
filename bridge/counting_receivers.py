"""The far end of the outputs, counting what arrives: UDP sockets (VMC receivers) and WebSocket
clients (viewers) in a process of their own, on loopback.

For measuring what sending costs (``posebridge bench outputs``) and for proving that every client
keeps up (tests): receivers in the sending process would contend with it for the GIL and be
measured with it. Run as ``python -m posebridge.counting_receivers URL|- N_WS N_UDP``; :class:`Readers`
starts it and reads its two lines.
"""
from __future__ import annotations

import asyncio
import json
import subprocess
import sys

from websockets.asyncio.client import connect


async def _readers(url: str | None, n_ws: int, n_udp: int) -> None:
    """The receiving end: ``n_udp`` UDP sockets on 127.0.0.1 and ``n_ws`` WebSocket clients of
    ``url`` that count what they get (datagrams; ``pose`` messages). Prints ``READY port…`` once
    all are connected, then, when a line arrives on stdin, one JSON line ``{"ws": [...], "udp": [...]}``."""
    loop = asyncio.get_running_loop()
    udp_counts = [0] * n_udp
    ws_counts = [0] * n_ws

    class Count(asyncio.DatagramProtocol):
        def __init__(self, i):
            self.i = i

        def datagram_received(self, data, addr):
            udp_counts[self.i] += 1

    ports = []
    for i in range(n_udp):
        tr, _ = await loop.create_datagram_endpoint(lambda i=i: Count(i), local_addr=("127.0.0.1", 0))
        ports.append(tr.get_extra_info("sockname")[1])
    stop = asyncio.Event()
    ready = [asyncio.Event() for _ in range(n_ws)]

    async def one(i):
        async with connect(url) as ws:
            json.loads(await ws.recv())  # hello
            ready[i].set()
            while not stop.is_set():
                try:
                    msg = await asyncio.wait_for(ws.recv(), 0.2)
                except asyncio.TimeoutError:
                    continue
                if json.loads(msg)["type"] == "pose":
                    ws_counts[i] += 1

    tasks = [asyncio.create_task(one(i)) for i in range(n_ws)]
    await asyncio.gather(*(r.wait() for r in ready))
    print("READY", *ports, flush=True)
    await loop.run_in_executor(None, sys.stdin.readline)
    stop.set()
    await asyncio.gather(*tasks)
    print(json.dumps({"ws": ws_counts, "udp": udp_counts}), flush=True)


class Readers:
    """:func:`_readers` in a subprocess, so that receiving costs the measured process nothing
    (in-process receiver threads would contend for the GIL and be measured with the sender).

    ``url``: the WebSocket server's ``ws://`` address (None with ``n_ws`` 0); ``udp_ports``: where
    the ``n_udp`` UDP sockets listen, once started."""

    def __init__(self, url: str | None, n_ws: int, n_udp: int = 0):
        self.proc = subprocess.Popen([sys.executable, "-m", "posebridge.counting_receivers", url or "-", str(n_ws), str(n_udp)],
                                     stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
        line = self.proc.stdout.readline().split()
        if not line or line[0] != "READY":
            self.proc.kill()
            raise RuntimeError("the reader process did not start")
        self.udp_ports = [int(p) for p in line[1:]]

    def finish(self) -> dict:
        """Stop reading; ``{"ws": [frames per client], "udp": [datagrams per socket]}``."""
        try:
            self.proc.stdin.write("stop\n")
            self.proc.stdin.flush()
            out = json.loads(self.proc.stdout.readline())
            self.proc.wait(10)
            return out
        finally:
            self.proc.kill()


if __name__ == "__main__":
    asyncio.run(_readers(sys.argv[1] if sys.argv[1] != "-" else None, int(sys.argv[2]), int(sys.argv[3])))

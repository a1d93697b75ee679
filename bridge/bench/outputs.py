"""``posebridge bench outputs``: what one frame costs the solve loop to send (VMC + WebSocket).

Measures, on the calling thread, ``VmcSender.send`` (encode every solved bone, one datagram set
to each target over loopback UDP) and ``WsServer.publish`` (encode the pose message once, hand it
to the server thread) with real receivers attached — UDP sockets and WebSocket clients in another
process. Two runs: paced at the solve rate (what the live loop sees: caches go cold between
frames, more so on a busy machine) and back to back (the warm cost). Prints median and p95 in
milliseconds. Target: median ≤ 0.3 ms for both outputs together, judged on the paced run.
"""
from __future__ import annotations

import argparse
import time

import numpy as np

from posebridge.counting_receivers import Readers
from posebridge.errors import UserError
from posebridge.vmc_sender import VmcSender
from posebridge.ws_server import WsServer
from posebridge.core import quat
from posebridge.core.pose import Pose
from posebridge.core.skeleton import default_skeleton
from posebridge.protocols.pose_file import PoseHeader
from posebridge.protocols.ws_messages import hello_message

TARGET_MS = 0.3


def _poses(n: int) -> list[Pose]:
    """Random but plausible poses of every solved bone of the default skeleton."""
    skel = default_skeleton()
    rng = np.random.default_rng(0)
    out = []
    for k in range(n):
        q = quat.normalize(np.concatenate([rng.normal(scale=0.3, size=(len(skel.names), 3)),
                                           np.ones((len(skel.names), 1))], axis=1))
        out.append(Pose(k / 60, True, skel.names, q, skel.rest[0] + rng.normal(scale=0.02, size=3)))
    return out


def _stats(samples: list[float]) -> tuple[float, float]:
    a = np.asarray(samples) * 1e3
    return float(np.median(a)), float(np.percentile(a, 95))


def _measure(vmc: VmcSender, ws: WsServer, poses: list[Pose], rate: float
             ) -> tuple[list[float], list[float], list[float]]:
    """Seconds spent in vmc.send, ws.publish and both, per frame, sending at ``rate`` (0: no pause)."""
    t_vmc, t_ws, t_both = [], [], []
    start = time.perf_counter()
    for k, p in enumerate(poses):
        if rate > 0:
            delay = start + k / rate - time.perf_counter()
            if delay > 0:
                time.sleep(delay)
        a = time.perf_counter()
        vmc.send(p)
        b = time.perf_counter()
        ws.publish(p)
        c = time.perf_counter()
        t_vmc.append(b - a)
        t_ws.append(c - b)
        t_both.append(c - a)
    return t_vmc, t_ws, t_both


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(prog="posebridge bench outputs", description=__doc__.splitlines()[0].replace("``", ""))
    ap.add_argument("--frames", type=int, default=600, metavar="N", help="frames to send (default 600)")
    ap.add_argument("--rate", type=float, default=60.0, metavar="FPS",
                    help="frames per second of the paced run, judged against the target (default 60); "
                         "a back-to-back run follows for reference; 0 = back to back only")
    ap.add_argument("--vmc-targets", type=int, default=1, metavar="N", help="VMC receivers (default 1)")
    ap.add_argument("--ws-clients", type=int, default=1, metavar="N", help="WebSocket clients (default 1)")
    ap.add_argument("--check", action="store_true", help=f"exit 1 when the median exceeds {TARGET_MS} ms")
    args = ap.parse_args(argv)
    if args.frames < 1 or args.vmc_targets < 1 or args.ws_clients < 0 or args.rate < 0:
        raise UserError("--frames and --vmc-targets must be ≥ 1, --ws-clients and --rate ≥ 0")

    poses = _poses(args.frames)
    skel = default_skeleton()
    ws = WsServer("127.0.0.1", 0, None, hello_message(PoseHeader())).start()
    vmc = None
    readers = Readers(ws.ws_url, args.ws_clients, args.vmc_targets)
    runs: dict[str, tuple[list, list, list]] = {}
    try:
        vmc = VmcSender([("127.0.0.1", p) for p in readers.udp_ports], skel)
        for p in poses[:30]:  # warm-up: caches, first-frame layouts
            vmc.send(p)
            ws.publish(p)
        plan = ([(f"paced at {args.rate:g} fps", args.rate)] if args.rate > 0 else []) + [("back to back", 0.0)]
        for label, rate in plan:
            runs[label] = _measure(vmc, ws, poses, rate)
            time.sleep(0.3)
    finally:
        got = readers.finish()
        ws.stop()
        if vmc is not None:
            vmc.close()

    print(f"posebridge bench outputs: {args.frames} frames of {len(skel.names)} bones, "
          f"{args.vmc_targets} VMC target(s), {args.ws_clients} WebSocket client(s) in another process")
    verdicts = []
    for label, (t_vmc, t_ws, t_both) in runs.items():
        print(f"  {label}:")
        for name, samples in (("VMC send", t_vmc), ("WebSocket publish", t_ws), ("both outputs", t_both)):
            med, p95 = _stats(samples)
            print(f"    {name:<18} median {med:.3f} ms   p95 {p95:.3f} ms")
        verdicts.append(_stats(t_both)[0])
    print(f"  received: {sum(got['udp'])} VMC datagrams, {sum(got['ws'])} WebSocket frames")
    med = verdicts[0]
    print(f"  target: median ≤ {TARGET_MS} ms for both outputs ({next(iter(runs))}): "
          f"{'ok' if med <= TARGET_MS else 'OVER'} ({med:.3f} ms)")
    return 1 if args.check and med > TARGET_MS else 0

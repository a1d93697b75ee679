"""``posebridge run``: the live bridge (CONTRACT.md "Command line").

Builds a source (camera, video, images or a landmark replay), the solver, the outputs (VMC
performer, WebSocket stream + viewer) and the recorders from flags and ``--config``, prints what it
does and where to look, and runs :class:`bridge.pipeline.Pipeline` until the source ends,
``--duration`` passes or SIGINT/SIGTERM arrives — then finalizes every recording and exits 0.

With no ``--source``: camera 0 if it opens (and pose inference is installed), else the bundled
sample recording (``recordings/sample.landmarks.jsonl``), looping.
"""
from __future__ import annotations

import argparse
import logging
import signal
import sys
import threading
from pathlib import Path


from posebridge import config as cfgmod
from posebridge import sources as src
from posebridge.avatars import DEFAULT_AVATAR, avatar_file, resolve
from posebridge.errors import USER_ERROR_EXIT, UserError, check_output
from posebridge.pipeline import FnOutput, Pipeline, PipelineConfig
from posebridge.recorders import kind_of, make_recorders, pose_header
from posebridge.solving import (FacePoses, FaceSolver, build_solver, calibrate_answer, calibrate_face_answer,
                                camera_report, face_config, hands_config, look_at_eyes, world_config)
from posebridge.telemetry import Telemetry
from posebridge.core.solver import SolverConfig

log = logging.getLogger("posebridge.run")


def add_run_arguments(parser: argparse.ArgumentParser) -> None:
    """``run``'s flags: every setting of :class:`bridge.config.RunSettings`, each defaulting to None
    so that ``--config`` values apply unless a flag is given."""
    cfgmod.add_flags(parser)


def parse_endpoint(text: str, what: str, allow_zero: bool = False) -> tuple[str, int]:
    """``HOST:PORT`` or ``[IPv6]:PORT`` → (host, port); UserError otherwise. Port 0 (any free
    port) only where ``allow_zero``: a server can pick one, a VMC target cannot."""
    host, sep, port = text.rpartition(":")
    if host.startswith("[") and host.endswith("]"):
        host = host[1:-1]
    if not sep or not host or not port.isdigit():
        raise UserError(f"{what} {text!r}: expected HOST:PORT, e.g. 127.0.0.1:39539")
    low = 0 if allow_zero else 1
    if not low <= int(port) <= 65535:
        raise UserError(f"{what} {text!r}: port {int(port)} out of range ({low}–65535)")
    return host, int(port)


def _setup_logging() -> None:
    logger = logging.getLogger("posebridge")
    if not logger.handlers:
        h = logging.StreamHandler(sys.stderr)
        h.setFormatter(logging.Formatter("posebridge: %(message)s"))
        logger.addHandler(h)
    logger.setLevel(logging.INFO)


#: An explicit ``--source camera:N`` that has not delivered a frame this long ends the run.
CAMERA_GIVE_UP_S = 5.0

#: ``run`` smooths once, in the solver: the estimator's own MediaPipe landmark filter would add its
#: lag in front of the solver's filter (issue 11), so it is off here.
ESTIMATOR_SMOOTHING = False

#: The smoothing modes ``run`` takes: "offline" sees the future, so it needs a whole clip.
RUN_SMOOTHING_MODES = ("live", "off")


def solver_config(s: cfgmod.RunSettings) -> SolverConfig:
    """The solver settings ``run`` uses; UserError (one line) for bad smoothing values."""
    mode = "off" if s.no_smoothing else s.smoothing
    if mode == "offline":
        raise UserError("--smoothing offline needs the whole clip at once: use it with posebridge convert "
                        "(run takes live or off)")
    if mode not in RUN_SMOOTHING_MODES:
        raise UserError(f"--smoothing {mode!r}: choose live or off")
    try:
        return SolverConfig(mirror=s.mirror, smoothing=mode, smoothing_lag=s.smoothing_lag,
                            smoothing_strength=s.smoothing_strength, **world_config(s), **hands_config(s.hands))
    except ValueError as exc:
        raise UserError(str(exc)) from None


def smoothing_report(cfg: SolverConfig) -> dict:
    """The ``"smoothing"`` object of the hello message and ``/status``: mode, lag (frames),
    strength (the process-noise scale)."""
    return {"mode": cfg.smoothing, "lag": cfg.smoothing_lag, "strength": cfg.smoothing_strength}


def _estimator_options(s: cfgmod.RunSettings) -> dict:
    """hands/face False only when asked: the estimator tracks both by default."""
    return {**({} if s.hands else {"hands": False}), **face_config(s.face)}


def _estimator(s: cfgmod.RunSettings, what: str):
    try:
        return src.load_estimator(s.mode, s.threads, s.provider, smooth=ESTIMATOR_SMOOTHING, **_estimator_options(s))
    except src.SourceUnavailable as exc:
        raise UserError(f"cannot run {what}: {exc}") from None


def choose_source(s: cfgmod.RunSettings):
    """(source, estimator or None, loop, one-line description). Raises UserError."""
    spec = s.source
    if spec is None:
        ok, why = src.probe_camera(0, s.fps)
        if ok:
            try:
                est = src.load_estimator(s.mode, s.threads, s.provider, smooth=ESTIMATOR_SMOOTHING,
                                         **_estimator_options(s))
                return src.ImageSource("camera:0", s.fps), est, s.loop, "camera 0 (live)"
            except src.SourceUnavailable as exc:
                why = str(exc)
        replay = src.LandmarkReplay(src.SAMPLE_RECORDING)
        if not src.SAMPLE_RECORDING.exists():
            raise UserError(f"no camera ({why}) and the bundled sample {src.SAMPLE_RECORDING} is missing: give --source")
        replay.load()
        return replay, None, True, (f"the bundled sample {src.SAMPLE_RECORDING.name} "
                                    f"({replay.duration:.1f} s at {replay.fps:g} fps, looping): no camera ({why})")
    if src.is_camera(spec):
        if not spec[len("camera:"):].isdigit():
            raise UserError(f"--source {spec!r}: expected camera:N, e.g. camera:0")
        return src.ImageSource(spec, s.fps), _estimator(s, spec), s.loop, (
            f"{spec} (live; an error if no frame comes within {CAMERA_GIVE_UP_S:g} s, retries if it goes away later)")
    if src.is_landmark_file(spec):
        replay = src.LandmarkReplay(spec, s.fps)
        replay.load()
        rate = f"{len(replay.frames)} frames at {replay.fps:g} fps" if replay.fps else "1 frame"
        return replay, None, s.loop, (f"{spec} (landmark replay, {rate}"
                                      f"{', looping' if s.loop else ''}{f', speed {s.speed:g}' if s.speed != 1 else ''})")
    if not Path(spec).exists():
        raise UserError(f"--source {spec}: no such file or folder")
    if not (Path(spec).is_file() or Path(spec).is_dir()):   # /dev/zero, a FIFO: never read
        raise UserError(f"--source {spec}: not a regular file (a device, pipe or socket)")
    image = src.ImageSource(spec, s.fps)
    est = _estimator(s, spec)
    try:
        image.open()
        if image.read() is None:
            raise UserError(f"--source {spec}: no frames")
    except UserError:
        raise
    except Exception as exc:   # OpenCV's cv2.error, a decoder's ValueError…: the file is not readable
        raise UserError(f"--source {spec}: cannot read: {exc}") from None
    finally:
        image.close()
    return image, est, s.loop, f"{spec} ({'looping, ' if s.loop else ''}real-time pace, speed {s.speed:g})"


def _open_vmc(targets: list[tuple[str, int]], skeleton, profile: str | None, blend_names: str | None = None,
              eyes=None):
    try:
        from posebridge.protocols.vmc import get_profile
        from posebridge.vmc_sender import VmcSender
    except ImportError as exc:
        raise UserError(f"VMC output is not available in this install ({exc}); use --no-vmc") from None
    try:
        return VmcSender(targets, skeleton, profile=get_profile(profile or "default", blend_names), eyes=eyes)
    except (OSError, ValueError) as exc:
        raise UserError(f"cannot open the VMC output: {exc}") from None


def _open_ws(s: cfgmod.RunSettings, host: str, port: int, hello: dict, status):
    try:
        from posebridge.ws_server import WsServer, is_loopback
    except ImportError as exc:
        raise UserError(f"the WebSocket stream is not available in this install ({exc}); use --no-ws") from None
    # The server refuses these too; here the refusal can name the flags that lift it.
    if not is_loopback(host):
        if not s.allow_remote:
            raise UserError(f"--ws {s.ws}: refusing an address other machines can reach; bind 127.0.0.1, "
                            f"or give --allow-remote and --token SECRET to serve them")
        if not s.token:
            raise UserError(f"--ws {s.ws} with --allow-remote needs --token SECRET "
                            f"(remote clients then open the viewer with ?token=SECRET)")
    # The server's own refusals (a port in use, an --allow-origin that is no origin) are
    # WsServerErrors: UserErrors whose one line says what it refused, shown as they are.
    server = WsServer(host, port, avatar_file(s.avatar), hello, status, allow_remote=s.allow_remote,
                      token=s.token, allow_origins=s.allow_origin)
    return server.start()


def _vmc_in_endpoint(spec, vmc_targets) -> tuple[str, int] | None:
    """``--vmc-in`` → (host, port), or None when off. ``PORT`` alone listens on loopback only (other
    machines' trackers need ``0.0.0.0:PORT``); UserError for a bad value or one of our own --vmc targets."""
    if spec is None:
        return None
    text = str(spec)
    host, port = parse_endpoint(text if ":" in text else f"127.0.0.1:{text}", "--vmc-in")
    from posebridge.vmc_in import check_no_loop
    check_no_loop(host, port, vmc_targets)
    return host, port


def _open_vmc_in(host: str, port: int):
    from posebridge.vmc_in import VmcReceiver
    try:
        return VmcReceiver(port, host=host, bones=True).start()
    except OSError as exc:
        raise UserError(f"--vmc-in {host}:{port}: cannot listen: {exc.strerror or exc}") from None


def _vmc_in_overlay(receiver, avatar):
    """The pipeline's overlay: the receiver's fresh blend shapes (in the avatar's expression names)
    and bones over each pose (``bridge.vmc_in.merge``; the sender's hips position is not taken)."""
    import time
    from posebridge.core.face_expressions import ExpressionTarget
    from posebridge.vmc_in import merge
    names = (getattr(avatar, "expressions", None) or ExpressionTarget()).names
    return lambda pose: merge(pose, receiver.received(), time.monotonic(), names=names)


def vmc_in_report(receiver) -> dict:
    """``/status``'s ``"vmc_in"``: where it listens and its counters (datagrams, bytes, applies, bones,
    dropped by reason, seconds since the last datagram)."""
    import time
    st = receiver.stats()
    age = None if st.last_arrival is None else round(time.monotonic() - st.last_arrival, 3)
    return {"address": receiver.address, "datagrams": st.datagrams, "bytes": st.bytes, "applies": st.applies,
            "bones": st.bones, "dropped": dict(st.dropped), "last_s_ago": age}


def _load_bake_avatar(s: cfgmod.RunSettings, avatar):
    """The Avatar a ``.vrm`` recording is baked into: --avatar, else the bundled mannequin."""
    if avatar is not None or not any(str(p).lower().endswith(".vrm") for p in s.record):
        return avatar
    if DEFAULT_AVATAR.exists():
        from posebridge.protocols.vrm import load_avatar
        return load_avatar(DEFAULT_AVATAR)
    return None


def run_main(args: argparse.Namespace) -> int:
    _setup_logging()
    s = cfgmod.resolve(args)    # each setting's own checks (--speed, --fps, …) are the table's
    if s.overwrite and s.append:
        raise UserError("--overwrite replaces and --append adds to: give one of them")
    for rec in s.record:
        kind_of(rec)   # a name that cannot be recorded is refused first, whatever else is wrong with it
        check_output(rec, "--record", {"--source": s.source, "--avatar": s.avatar, "--config": s.config},
                     overwrite=s.overwrite, append=s.append, offers_append=True)
    vmc_targets = [parse_endpoint(v, "--vmc") for v in s.vmc]   # checked even when --no-vmc
    if s.no_vmc:
        vmc_targets = []
    ws_host, ws_port = parse_endpoint(s.ws, "--ws", allow_zero=True)
    vmc_in = _vmc_in_endpoint(s.vmc_in, vmc_targets)
    solver_cfg = solver_config(s)   # before any source opens: a bad setting fails at once

    skeleton, avatar = resolve(s.avatar)
    label = "default" if s.avatar is None else Path(s.avatar).name
    source, estimator, loop, described = choose_source(s)
    bake_avatar = _load_bake_avatar(s, avatar)
    for rec in s.record:   # the source chosen by default (the bundled sample) is an input too
        check_output(rec, "--record", {"--source": source.name}, overwrite=s.overwrite, append=s.append,
                     offers_append=True)
    recorders: list = []
    telemetry = Telemetry()
    telemetry.set_info(smoothing=smoothing_report(solver_cfg), hands=s.hands, face=s.face)
    body = build_solver(skeleton, solver_cfg)
    # The face beside the body, for the same avatar (its expressions and lookAt) and mirroring.
    face = FacePoses(getattr(avatar, "expressions", None), s.mirror, solver_cfg.camera_aspect) if s.face else None
    solver = FaceSolver(body, face)
    outputs, closers = [], []
    receiver = None
    try:
        if vmc_in is not None:
            receiver = _open_vmc_in(*vmc_in)
            closers.append(receiver.stop)
        if vmc_targets:
            vmc = _open_vmc(vmc_targets, skeleton, s.vmc_profile, s.vmc_blend_names, look_at_eyes(avatar))
            outputs.append(FnOutput("vmc", vmc.send))
            closers.append(vmc.close)
        ws = None
        vmc_status = (lambda: {"vmc": vmc.status()}) if vmc_targets else (lambda: {})
        if not s.no_ws:
            hello = pose_header(mirror=s.mirror, avatar_label=label).to_json()   # the recordings' header too
            hello["source"] = Path(source.name).name   # a name only: a web page must not learn local paths
            # The viewer applies hips motion relative to the solver's rest hips (another avatar
            # height must not float or sink).
            hello["hips_rest"] = skeleton.rest[skeleton.index["hips"]].tolist()
            hello["smoothing"] = smoothing_report(solver_cfg)
            hello["camera"] = camera_report(solver)
            hello["hands"] = s.hands        # whether hands are tracked and the fingers solved
            hello["face"] = s.face          # whether the face is tracked (expressions, look_at)
            ws = _open_ws(s, ws_host, ws_port, hello,
                          lambda: {**telemetry.snapshot(), **vmc_status(), "camera": camera_report(solver),
                                   **({"vmc_in": vmc_in_report(receiver)} if receiver is not None else {}),
                                   # frames whose face was solved, unusable faces, a calibration running
                                   **({"face_solve": {"faces": face.faces, "unusable": face.unusable,
                                                      "calibrating": face.calibrating}} if face else {})})
            outputs.append(FnOutput("ws", ws.publish))
            closers.append(ws.stop)
        # Recordings are opened (and existing files replaced) only once every output is up, so a
        # failed start never wipes an earlier recording.
        recorders = make_recorders(s.record, skeleton=skeleton, avatar=bake_avatar, avatar_label=label,
                                   mirror=s.mirror, source=Path(source.name).name,
                                   # A video's own rate: a replay of its journal runs at it even
                                   # where a slow inference dropped frames.
                                   fps=source.fps or src.video_rate(source.name),
                                   append=s.append)
        # An explicit camera:N that never delivers ends the run; the default camera was probed.
        give_up = CAMERA_GIVE_UP_S if s.source is not None and src.is_camera(s.source) else None
        pipe = Pipeline(source, solver, outputs, recorders, estimator, telemetry,
                        PipelineConfig(speed=s.speed, loop=loop, out_fps=s.fps, log_interval=s.log_interval,
                                       give_up_s=give_up),
                        overlay=None if receiver is None else _vmc_in_overlay(receiver, avatar))
        if ws is not None:      # POST /calibrate (posebridge calibrate): the solve thread re-estimates the tilt
            # (?what=face: the neutral face instead, posebridge calibrate face)
            ws.calibrate = lambda what="camera": (calibrate_face_answer(pipe, solver) if what == "face"
                                                  else calibrate_answer(pipe, body))
        _banner(described, vmc_targets, ws, s)
        restore = _install_signals(pipe)
        try:
            result = pipe.run(s.duration)
        finally:
            restore()
    except BaseException:
        for r in recorders:
            try:
                r.close()
            except Exception as exc:   # the run is failing already: that error is the one to raise
                log.warning("closing the recording %s: %s", r.path, exc)
        raise
    finally:
        _close_outputs(closers, CLOSE_DEADLINE_S)
        if estimator is not None:
            try:
                estimator.close()
            except Exception as exc:   # the run's own outcome stands; the models are released at exit
                log.warning("closing the estimator: %s", exc)
    c = telemetry.snapshot()["counters"]
    why = {"end": "the source ended", "stopped": "stopped", "error": "stopped by an error"}.get(result.reason,
                                                                                          result.reason)
    # dropped_*: frames a busy later stage skipped (latest frame wins), not lost recordings.
    print(f"posebridge: {why}: {c.get('sent', 0)} frames sent"
          + "".join(f", {k.replace('_', ' ')} {v}" for k, v in sorted(c.items())
                    if k in ("bad_frames", "bad_hands", "skipped_lines", "reconnects", "dropped_send", "dropped_solve",
                             "dropped_inference") and v), flush=True)
    if receiver is not None:
        print(f"posebridge: VMC in on {receiver.address}: {receiver.stats().summary()}", flush=True)
    for r in recorders:
        if r.written:   # a landmark journal that got no frame made no file; an --overwrite target stays
            print(f"posebridge: {'appended to' if r.appended else 'recorded'} {r.path}", flush=True)
    for line in result.recorder_errors:
        print(f"posebridge: error: {line}", file=sys.stderr)
    if result.error:
        print(f"posebridge: error: {result.error}", file=sys.stderr)
        # A source that cannot be opened is the user's to fix (2, as every user error); a stage
        # that failed is posebridge's (1).
        return USER_ERROR_EXIT if result.source_failed else 1
    return 1 if result.recorder_errors else 0


#: Outputs get this long to close after the recordings are final; the stop must stay within 2 s.
CLOSE_DEADLINE_S = 0.7


def _close_outputs(closers, deadline_s: float) -> None:
    """Close the outputs in a helper thread and wait at most ``deadline_s``: a WebSocket client
    that never answers the closing handshake must not hold the process (their threads are
    daemons; the recordings are already final by now)."""
    def close_all():
        for close in reversed(closers):
            try:
                close()
            except Exception as exc:
                log.warning("closing an output: %s", exc)

    th = threading.Thread(target=close_all, name="posebridge-close", daemon=True)
    th.start()
    th.join(deadline_s)
    if th.is_alive():
        log.warning("an output did not close within %.1f s (a client not answering?); exiting anyway", deadline_s)


def _banner(described: str, vmc_targets, ws, s: cfgmod.RunSettings) -> None:
    lines = ["posebridge run", f"  source   {described}"]
    if vmc_targets:
        lines.append("  VMC      → " + ", ".join(f"{h}:{p}" for h, p in vmc_targets)
                     + "  (OSC/UDP; point VSeeFace, Warudo, VNyan… at this port)")
    else:
        lines.append("  VMC      off")
    if s.vmc_in is not None:
        lines.append(f"  VMC in   ← {s.vmc_in}  (received blend shapes and bones win over ours)")
    if ws is not None:
        # The server's own URLs: with a token, its query follows the path (…/ws?token=T).
        lines.append(f"  viewer   {ws.url}   stream {ws.ws_url}   status {ws.status_url}")
    else:
        lines.append("  viewer   off")
    for p in s.record:
        lines.append(f"  record   {p}")
    lines.append(f"  stop     Ctrl+C{f' (or after {s.duration:g} s)' if s.duration else ''}")
    print("\n".join(lines), flush=True)


def _install_signals(pipe: Pipeline):
    """SIGINT/SIGTERM → a clean stop. Returns a function restoring the previous handlers."""
    if threading.current_thread() is not threading.main_thread():
        return lambda: None
    old = {}

    def handler(signum, frame):
        pipe.stop()

    for sig in (signal.SIGINT, signal.SIGTERM):
        old[sig] = signal.signal(sig, handler)

    def restore():
        for sig, h in old.items():
            signal.signal(sig, h)
    return restore

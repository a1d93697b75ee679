"""``posebridge`` command line (CONTRACT.md). Each subcommand lives in its own module.

Errors the user can fix print one line on stderr and exit non-zero; never a traceback.
"""
from __future__ import annotations

import argparse
import os
import sys

from bridge.errors import UserError
from protocols import FormatError

__all__ = ["main", "UserError"]


def _run(argv: list[str]) -> int:
    from bridge import run
    parser = argparse.ArgumentParser(prog="posebridge run", description="Stream a live or replayed person to VMC and WebSocket.")
    run.add_run_arguments(parser)
    return run.run_main(parser.parse_args(argv))


def _convert(argv: list[str]) -> int:
    from bridge import convert
    parser = argparse.ArgumentParser(prog="posebridge convert", description="Convert between landmark, pose and animation files.")
    convert.add_convert_arguments(parser)
    return convert.convert_main(parser.parse_args(argv))


def _bench(argv: list[str]) -> int:
    if not argv or argv[0] in ("-h", "--help"):
        print("usage: posebridge bench {solver,inference,outputs,vrma,pipeline} [options]")
        return 0 if argv else 2
    what, rest = argv[0], argv[1:]
    if what == "solver":
        from bridge.bench_solver import main as m
    elif what == "inference":
        from bridge.inference.cli import bench_inference_main as m
    elif what == "outputs":
        from bridge.bench_outputs import main as m
    elif what == "vrma":
        from bridge.bench_recording import main as m
    elif what == "pipeline":
        from bridge.bench_pipeline import main as m
    else:
        raise UserError(f"unknown benchmark {what!r}: choose solver, inference, outputs, vrma or pipeline")
    return m(rest)


def _models(argv: list[str]) -> int:
    if not argv or argv[0] != "install":
        raise UserError("usage: posebridge models install")
    from bridge.inference.cli import models_install_main
    return models_install_main(argv[1:])


COMMANDS = {"run": _run, "convert": _convert, "bench": _bench, "models": _models}


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    # OpenCV's and FFmpeg's own chatter (a missing camera, a broken video) would break the
    # one-line error rule; our messages say what went wrong.
    os.environ.setdefault("OPENCV_LOG_LEVEL", "ERROR")
    os.environ.setdefault("OPENCV_FFMPEG_LOGLEVEL", "-8")
    if not argv or argv[0] in ("-h", "--help"):
        print("usage: posebridge {run,convert,bench,models} ...\n"
              "  run       stream a camera, video or landmark file to VMC and WebSocket (and record)\n"
              "  convert   video/landmarks → .landmarks.jsonl, .pose.jsonl, .vrma, .vrm, .bvh\n"
              "  bench     solver | inference | outputs | vrma | pipeline\n"
              "  models    install: fetch and convert the BlazePose models")
        return 0 if argv else 2
    cmd = COMMANDS.get(argv[0])
    try:
        if cmd is None:
            raise UserError(f"unknown command {argv[0]!r}; try: posebridge --help")
        return cmd(argv[1:])
    except (UserError, FormatError) as exc:
        print(f"posebridge: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130


if __name__ == "__main__":
    sys.exit(main())

"""``posebridge`` command line (CONTRACT.md). Each subcommand lives in its own module.

Errors the user can fix (a UserError: FormatError and the others of its family, a bad option)
print one line on stderr and exit 2, whatever the command (:data:`USER_ERROR`, mapped in
:func:`main` only); never a traceback. Each command's modules are imported only when it runs.
"""
from __future__ import annotations

import argparse
import os
import sys
from collections.abc import Callable
from pathlib import Path

from posebridge.errors import INTERRUPTED_EXIT, USER_ERROR_EXIT, UserError

__all__ = ["main", "UserError"]


class _Parser(argparse.ArgumentParser):
    """argparse whose usage errors are UserErrors: one line and the one exit status (main)."""

    def error(self, message: str):
        raise UserError(f"{message} (see {self.prog} --help)")


def _run(argv: list[str]) -> int:
    from posebridge import run
    parser = _Parser(prog="posebridge run", description="Stream a live or replayed person to VMC and WebSocket.")
    run.add_run_arguments(parser)
    return run.run_main(parser.parse_args(argv))


def _convert(argv: list[str]) -> int:
    from posebridge import convert
    parser = _Parser(prog="posebridge convert", description="Convert between landmark, pose and animation files.")
    convert.add_convert_arguments(parser)
    return convert.convert_main(parser.parse_args(argv))


def _batch(argv: list[str]) -> int:
    from posebridge import batch
    parser = _Parser(prog="posebridge batch",
                     description="Convert folders of videos and landmark files on a process pool or a Ray cluster.")
    batch.add_batch_arguments(parser)
    return batch.batch_main(parser.parse_args(argv))


def _calibrate(argv: list[str]) -> int:
    from posebridge import calibrate
    parser = _Parser(prog="posebridge calibrate",
                     description="Have a running 'posebridge run' re-estimate the camera's tilt from the person now, "
                                 "or (posebridge calibrate face) take the face held during the next second "
                                 "as the neutral face.")
    calibrate.add_calibrate_arguments(parser)
    return calibrate.calibrate_main(parser.parse_args(argv))


def _bench_solver(argv: list[str]) -> int:
    from posebridge.bench import solver
    return solver.main(argv)


def _bench_inference(argv: list[str]) -> int:
    from posebridge.bench import inference
    return inference.main(argv)


def _bench_outputs(argv: list[str]) -> int:
    from posebridge.bench import outputs
    return outputs.main(argv)


def _bench_vrma(argv: list[str]) -> int:
    from posebridge.bench import recording
    return recording.main(argv)


def _bench_pipeline(argv: list[str]) -> int:
    from posebridge.bench import pipeline
    return pipeline.main(argv)


def _bench_batch(argv: list[str]) -> int:
    from posebridge.bench import batch
    return batch.main(argv)


#: ``posebridge bench NAME``: one line each, and the function running the bench package's module.
_BENCHES = {
    "solver": ("the solver's per-frame step, batch loop and start-up", _bench_solver),
    "inference": ("per-frame pose inference time and memory on a video", _bench_inference),
    "outputs": ("what sending one frame over VMC and WebSocket costs", _bench_outputs),
    "vrma": ("a long landmark file -> .vrma, end to end", _bench_vrma),
    "pipeline": ("capture -> send latency and CPU use of the live pipeline", _bench_pipeline),
    "batch": ("posebridge batch throughput: 1 vs 2 workers vs Ray on short clips", _bench_batch),
}


def _models(argv: list[str]) -> int:
    # models parses its own arguments (install and its options) in bridge/inference/models.py.
    from posebridge.inference import models
    return models.main(argv)


def _vmc_monitor(argv: list[str]) -> int:
    from posebridge import vmc_monitor
    parser = _Parser(
        prog="posebridge vmc monitor",
        description="Listen where a VMC receiver would and show what arrives: senders, frames, bones and "
                    "blend shapes per second, root and hips positions, bundle sizes, message types, "
                    "malformed datagrams. Ctrl+C (or --duration) stops it with a summary line.")
    vmc_monitor.add_monitor_arguments(parser)
    return vmc_monitor.monitor_main(parser.parse_args(argv))


_VMC = {"monitor": ("a live view of the VMC stream arriving on a UDP port (what a sender sends)", _vmc_monitor)}


def _group(name: str, subcommands: dict[str, tuple[str, Callable[[list[str]], int]]], argv: list[str]) -> int:
    """``posebridge NAME SUB …``: help listing the subcommands, or SUB's own ``main(argv)``."""
    usage = f"usage: posebridge {name} {{{','.join(subcommands)}}} [options]"
    if argv and argv[0] in ("-h", "--help"):
        width = max(map(len, subcommands))
        print(usage + "\n" + "".join(f"  {k:<{width}}  {d}\n" for k, (d, _) in subcommands.items())
              + f"'posebridge {name} COMMAND --help' for its options.")
        return 0
    if not argv:
        raise UserError(f"{name} needs a command: {' or '.join(subcommands)} (posebridge {name} --help)")
    entry = subcommands.get(argv[0])
    if entry is None:
        raise UserError(f"unknown {name} command {argv[0]!r}: choose {' or '.join(subcommands)}")
    return entry[1](argv[1:])


COMMANDS = {
    "run": ("stream a camera, video or landmark file to VMC and WebSocket (and record)", _run),
    "convert": ("video/landmarks -> .landmarks.jsonl, .pose.jsonl, .vrma, .vrm, .bvh", _convert),
    "batch": ("convert whole folders on a process pool or a Ray cluster, resumably (OUTDIR/batch.jsonl)", _batch),
    "calibrate": ("have a running 'run' re-estimate the camera's tilt, or the neutral face (POST /calibrate)",
                  _calibrate),
    "bench": ("measure speed: " + ", ".join(_BENCHES), lambda argv: _group("bench", _BENCHES, argv)),
    "models": ("install: fetch the body, hand and face models and convert them to ONNX (once)", _models),
    "vmc": ("monitor: show the VMC stream arriving on a port", lambda argv: _group("vmc", _VMC, argv)),
}

#: The exit status of an error the user can fix (bad option, bad input file, busy port), the same
#: for every command (bridge/errors.py; argparse exits with 2 for its own errors too). 1 is left for
#: failures at run time (a recorder that could not write), 130 for Ctrl+C.
USER_ERROR = USER_ERROR_EXIT

#: The checkout's pyproject.toml when running from one (bridge/ beside it).
_PYPROJECT = Path(__file__).resolve().parents[1] / "pyproject.toml"


def version(pyproject: Path = _PYPROJECT) -> str:
    """posebridge's version: the installed distribution's (importlib.metadata), else, running
    from a checkout that is not installed, its pyproject.toml's; "unknown" when neither says."""
    from importlib import metadata
    try:
        return metadata.version("posebridge")
    except metadata.PackageNotFoundError:
        pass
    try:
        import tomllib
        project = tomllib.loads(pyproject.read_text(encoding="utf-8")).get("project", {})
        if project.get("name") == "posebridge" and isinstance(project.get("version"), str):
            return project["version"]
    except (OSError, ValueError):
        pass
    return "unknown"


def _help() -> str:
    width = max(map(len, COMMANDS))
    return (f"usage: posebridge {{{','.join(COMMANDS)}}} ... | --version\n"
            + "".join(f"  {k:<{width}}  {d}\n" for k, (d, _) in COMMANDS.items())
            + "'posebridge COMMAND --help' for its options.")


def _set_process_environment() -> None:
    """The one place posebridge sets process-wide environment variables, first thing in :func:`main`
    (before any command imports OpenCV; tests/test_imports.py keeps it the only one). A variable the
    user set is left as it is."""
    # OpenCV's and FFmpeg's own chatter (a missing camera, a broken video) would break the
    # one-line error rule; our messages say what went wrong.
    os.environ.setdefault("OPENCV_LOG_LEVEL", "ERROR")
    os.environ.setdefault("OPENCV_FFMPEG_LOGLEVEL", "-8")


def main(argv: list[str] | None = None) -> int:
    _set_process_environment()
    argv = list(sys.argv[1:] if argv is None else argv)
    if argv and argv[0] in ("-h", "--help"):
        print(_help())
        return 0
    if argv and argv[0] in ("-V", "--version"):
        print(f"posebridge {version()}")
        return 0
    if not argv:
        print(_help(), file=sys.stderr)
        return USER_ERROR
    cmd = COMMANDS.get(argv[0])
    try:
        if cmd is None:
            raise UserError(f"unknown command {argv[0]!r}: choose {', '.join(COMMANDS)} (posebridge --help)")
        return cmd[1](argv[1:])
    except UserError as exc:
        # The one place a user error becomes an exit status.
        print(f"posebridge: error: {exc}", file=sys.stderr)
        return USER_ERROR
    except SystemExit as exc:
        # argparse's --help (0) and its usage errors (2) — returned, so main() is callable in-process.
        if exc.code is None or isinstance(exc.code, int):
            return exc.code or 0
        print(f"posebridge: error: {exc.code}", file=sys.stderr)   # sys.exit("message")
        return USER_ERROR
    except KeyboardInterrupt:
        return INTERRUPTED_EXIT


if __name__ == "__main__":
    sys.exit(main())

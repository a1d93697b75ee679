"""``posebridge batch INPUTS… -o OUTDIR --to vrma[,bvh,…]``: convert a whole library of videos and
landmark files, on a process pool (one machine) or a Ray cluster (``--ray [ADDRESS]``).

Each input is converted exactly as ``posebridge convert`` would (bridge/convert.py convert_input,
the same options), by a worker that built its estimators and solver once; the longest inputs go
first. ``OUTDIR/batch.jsonl`` (bridge/batch_manifest.py) gets a line as each input ends; a re-run
skips inputs done with the same options whose outputs are newer than they are, ``--force`` redoes
them. A bad input (unreadable, corrupt, no person in it) is reported and the batch goes on. Exit
status: 0 all converted or skipped, 1 some inputs failed, 2 a user error before anything ran, 130
Ctrl+C (finished outputs kept, nothing partial under an output's name, the rest listed as
interrupted).
"""
from __future__ import annotations

import argparse
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

from posebridge.batch_inputs import FORMATS, discover, longest_first, parse_formats
from posebridge.batch_manifest import MANIFEST_NAME, Manifest
from posebridge.batch_worker import Task, remove_temporaries, usable_cores
from posebridge.errors import INTERRUPTED_EXIT, UserError
from posebridge.progress import Progress, clock_text

#: convert's arguments batch has its own kind of (its inputs, OUTDIR, its overwrite rule): not mirrored.
_OWN = {"input", "output", "overwrite"}
#: Mirrored settings that change how fast, not what: left out of a manifest entry's ``options``
#: (a re-run on another machine or with other threads still skips what is done).
_NOT_RECORDED = {"threads", "provider"}


def add_batch_arguments(p: argparse.ArgumentParser) -> None:
    """batch's arguments: its own, then every conversion option of ``convert`` (mirrored from
    :func:`bridge.convert.add_convert_arguments`, so a flag added there is one here too)."""
    from posebridge.convert import add_convert_arguments
    p.add_argument("inputs", nargs="+", metavar="INPUT",
                   help="videos, images, landmark/pose files, folders (searched recursively) or .txt lists of paths")
    p.add_argument("-o", "--outdir", required=True, metavar="OUTDIR",
                   help=f"folder for the outputs and the manifest {MANIFEST_NAME} (on a cluster: a shared folder)")
    p.add_argument("--to", default="vrma", metavar="FORMATS",
                   help=f"comma-separated output types: {', '.join(FORMATS)} (default vrma)")
    p.add_argument("--workers", type=int, metavar="N",
                   help="worker processes (Ray: actors); default: the number of cores (Ray: the cluster's CPUs)")
    p.add_argument("--ray", nargs="?", const="local", metavar="ADDRESS",
                   help="run on Ray: a local cluster, or join ADDRESS (auto, ray://host:port); needs posebridge[ray]")
    p.add_argument("--force", action="store_true", help="convert inputs the manifest lists as done again")
    p.add_argument("--overwrite", action="store_true",
                   help="replace existing outputs that no earlier batch into OUTDIR wrote")
    # The conversion options, as convert has them: its parser's actions, less its input/output ones.
    donor = argparse.ArgumentParser(add_help=False)
    add_convert_arguments(donor)
    for action in donor._actions:    # argparse has no public list of a parser's arguments
        if action.dest in _OWN or not action.option_strings:
            continue
        p._add_action(action)


def batch_options(args: argparse.Namespace) -> dict:
    """The conversion settings of ``args`` (what the workers get and the manifest records)."""
    from posebridge.convert import add_convert_arguments
    donor = argparse.ArgumentParser(add_help=False)
    add_convert_arguments(donor)
    names = {a.dest for a in donor._actions if a.option_strings and a.dest not in _OWN}
    return {k: getattr(args, k) for k in sorted(names) if hasattr(args, k)}


@dataclass
class _Tally:
    """What the batch has done so far (the driver's view)."""

    total: int
    converted: int = 0
    failed: int = 0
    skipped: int = 0
    frames: int = 0
    video_seconds: float = 0.0
    inference_s: float = 0.0
    inferred: int = 0
    finished: set[int] = field(default_factory=set)


def batch_main(args: argparse.Namespace) -> int:
    """``posebridge batch``."""
    from posebridge.convert import solver_config
    formats = parse_formats(args.to)
    solver_config(args)                                   # bad smoothing flags: one line, now
    if args.workers is not None and args.workers < 1:
        raise UserError(f"--workers {args.workers}: give 1 or more")
    if "vrm" in formats and not args.avatar:
        from posebridge.avatars import DEFAULT_AVATAR     # as convert: bake into the mannequin
        args.avatar = str(DEFAULT_AVATAR)
    if args.avatar:
        from posebridge.avatars import resolve
        resolve(args.avatar)                              # a broken avatar fails once, here
        args.avatar = str(Path(args.avatar).resolve())
    outdir = Path(args.outdir)
    if outdir.exists() and not outdir.is_dir():
        raise UserError(f"-o {outdir}: not a folder")
    # An earlier batch's .pose.jsonl/.landmarks.jsonl outputs, where OUTDIR is an input folder, are no inputs.
    items = longest_first(discover(args.inputs, outdir, exclude=Manifest(outdir).made))
    if any(it.kind != "file" for it in items):
        _check_models()
    ray = args.ray
    if ray is not None:
        from posebridge.batch_ray import import_ray
        import_ray()                                      # not installed: one line, before any work
    outdir.mkdir(parents=True, exist_ok=True)
    manifest = Manifest(outdir)
    options = batch_options(args)
    opts_recorded = {k: v for k, v in options.items() if k not in _NOT_RECORDED}

    tally = _Tally(total=len(items))
    tasks: list[Task] = []
    for i, it in enumerate(items):
        outs = it.outputs(outdir, formats)
        if not args.force and manifest.is_done(it.path, outs, opts_recorded):
            tally.skipped += 1
            continue
        taken = [o for o in outs if Path(o).exists() and not manifest.made(o) and not args.overwrite]
        clash = [o for o in outs if Path(o).resolve() == Path(it.path)]
        if clash or taken:
            why = (f"{clash[0]} is the input itself" if clash
                   else f"{taken[0]} exists and no batch into {outdir} wrote it: give --overwrite to replace it")
            _report_failure(manifest, tally, None, {"path": it.path, "error": why}, opts_recorded)
            continue
        tasks.append(Task(i, it.path, tuple(outs)))

    by_index = {t.index: t for t in tasks}
    progress = Progress()
    frames_known = sum(it.frames or 0 for it in items if it.path in {t.path for t in tasks})
    progress.stage(_files_text(tally), total=frames_known or None, counting=True)
    t0 = time.perf_counter()

    def on_result(r: dict) -> None:
        tally.finished.add(r["index"])
        if r["status"] == "done":
            tally.converted += 1
            tally.frames += r["frames"]
            tally.video_seconds += r["video_seconds"]
            tally.inference_s += r["inference_s"]
            tally.inferred += r["inferred"]
            manifest.append(_entry(manifest, r, opts_recorded))
        else:
            _report_failure(manifest, tally, progress, r, opts_recorded, claimed=by_index[r["index"]].outputs)
        progress.stage_name = _files_text(tally)
        progress.step(r["frames"])

    workers = args.workers or usable_cores()
    try:
        if not tasks:
            pass
        elif ray is not None:
            from posebridge.batch_ray import run_ray
            workers = run_ray(tasks, options, args.workers, on_result,
                              address=None if ray == "local" else ray, threads=args.threads or 1)
        else:
            from posebridge.batch_pool import run_pool
            run_pool(tasks, options, min(workers, len(tasks)), on_result, threads=args.threads or 1)
    except KeyboardInterrupt:
        progress.clear()
        left = [t for t in tasks if t.index not in tally.finished]
        for t in left:
            remove_temporaries(t.outputs)
            manifest.append({"path": t.path, "status": "interrupted", "frames": 0, "seconds": 0.0,
                             "video_seconds": 0.0, "outputs": [], "error": "interrupted (Ctrl+C)",
                             "options": opts_recorded, "worker": None,
                             "claimed": [manifest.relative(o) for o in t.outputs]})
        print(f"posebridge: interrupted: {tally.converted} converted and kept, {len(left)} interrupted "
              f"(listed in {manifest.path}; run the same command again to finish them)", file=sys.stderr)
        return INTERRUPTED_EXIT
    finally:
        progress.clear()
    wall = time.perf_counter() - t0
    rate = f", {tally.video_seconds / wall:.2f} video seconds per wall second" if tally.converted and wall > 0 else ""
    print(f"posebridge: batch: {tally.converted} converted, {tally.skipped} skipped, {tally.failed} failed "
          f"in {clock_text(wall)} ({wall:.1f} s){rate}; manifest {manifest.path}", file=sys.stderr)
    return 1 if tally.failed else 0


def _check_models() -> None:
    try:
        from posebridge.inference.models import ModelsUnavailable, ensure_models
    except ImportError as exc:  # pragma: no cover - only without the inference package
        raise UserError(f"pose inference is not available: {exc}") from None
    try:
        ensure_models()
    except ModelsUnavailable as exc:
        raise UserError(str(exc)) from None


def _files_text(t: _Tally) -> str:
    done = t.converted + t.failed + t.skipped
    return f"batch {done}/{t.total} files" + (f" ({t.failed} failed)" if t.failed else "") + ","


def _entry(manifest: Manifest, r: dict, options: dict) -> dict:
    return {"path": r["path"], "status": r["status"], "frames": r["frames"], "seconds": r["seconds"],
            "video_seconds": r["video_seconds"], "outputs": [manifest.relative(o) for o in r["outputs"]],
            "error": r["error"], "options": options, "worker": r["worker"]}


def _report_failure(manifest: Manifest, tally: _Tally, progress: Progress | None, r: dict, options: dict,
                    claimed: tuple[str, ...] = ()) -> None:
    """Count, print and record a failed input; ``claimed``: the outputs its worker may have left
    (complete, under their names) before failing, which a later batch may then replace."""
    tally.failed += 1
    error = r["error"] or "failed"
    if progress is not None:
        progress.clear()
    line = error if r["path"] in error else f"{r['path']}: {error}"
    print(f"posebridge: failed: {line}", file=sys.stderr)
    manifest.append({"path": r["path"], "status": "failed", "frames": r.get("frames", 0),
                     "seconds": r.get("seconds", 0.0), "video_seconds": 0.0, "outputs": [], "error": error,
                     "options": options, "worker": r.get("worker"),
                     "claimed": [manifest.relative(o) for o in claimed]})


__all__ = ["add_batch_arguments", "batch_main", "batch_options"]

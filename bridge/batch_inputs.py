"""What a ``posebridge batch`` converts: its inputs found, named in OUTDIR, and put in order.

INPUTS are files, folders (searched recursively for known suffixes; hidden files and OUTDIR itself
skipped) or text files listing paths (``.txt``/``.lst``: one a line, relative to the list's own
folder, ``#`` comments). An input's outputs go to OUTDIR under its path relative to the folder it
was found in (a file named directly, or listed, goes to OUTDIR's top level), its suffix replaced by
each format's: ``dance/a.mp4`` with ``--to vrma,bvh`` -> ``OUTDIR/dance/a.vrma``, ``OUTDIR/dance/a.bvh``.
"""
from __future__ import annotations

import os
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from posebridge.errors import UserError

VIDEO_SUFFIXES = (".mp4", ".mov", ".avi", ".mkv", ".webm", ".m4v", ".mpg", ".mpeg", ".wmv", ".flv")
IMAGE_SUFFIXES = (".jpg", ".jpeg", ".png", ".bmp", ".webp", ".tif", ".tiff")
#: Files of landmarks or poses (no inference: the solver only). A MediaPipe JSON array (``.json``)
#: is taken only when named directly: a folder holds too many other JSON files.
LANDMARK_SUFFIXES = (".landmarks.jsonl", ".pose.jsonl")
LIST_SUFFIXES = (".txt", ".lst")
#: ``--to`` names -> output suffixes (bridge/convert.py OUTPUTS).
FORMATS = {"vrma": ".vrma", "bvh": ".bvh", "vrm": ".vrm", "pose.jsonl": ".pose.jsonl",
           "landmarks.jsonl": ".landmarks.jsonl"}


@dataclass(frozen=True)
class BatchInput:
    """One input: ``path`` absolute; ``stem`` its outputs' path under OUTDIR without a suffix
    (``/``-separated); ``kind`` "video", "image" or "file" (landmarks/poses: no inference);
    ``frames`` the container's frame count where known; ``size`` bytes."""

    path: str
    stem: str
    kind: str
    frames: int | None
    size: int

    def outputs(self, outdir: str | os.PathLike, formats: list[str]) -> list[str]:
        """The output paths for ``formats`` (``--to`` names), absolute."""
        base = Path(outdir).resolve() / self.stem
        return [str(base.with_name(base.name + FORMATS[f])) for f in formats]


def parse_formats(text: str) -> list[str]:
    """``--to vrma,bvh`` -> ["vrma", "bvh"]; UserError for an unknown one."""
    names = [s.strip().lstrip(".").lower() for s in text.split(",") if s.strip()]
    bad = [n for n in names if n not in FORMATS]
    if bad or not names:
        raise UserError(f"--to {text!r}: choose one or more of {', '.join(FORMATS)}, separated by commas")
    return list(dict.fromkeys(names))


def _suffix_of(path: Path) -> str | None:
    low = path.name.lower()
    for s in LANDMARK_SUFFIXES + VIDEO_SUFFIXES + IMAGE_SUFFIXES + (".json",):
        if low.endswith(s):
            return s
    return None


def _stem(name: str) -> str:
    low = name.lower()
    for s in LANDMARK_SUFFIXES:
        if low.endswith(s):
            return name[: -len(s)]
    return Path(name).stem


def _inside(path: Path, folder: Path) -> bool:
    return path == folder or folder in path.parents


def _found_in(folder: Path, outdir: Path) -> list[tuple[Path, str]]:
    found = []
    for root, dirs, files in os.walk(folder):
        rootp = Path(root)
        # Sorted, hidden folders and OUTDIR skipped (a re-run must not convert its own outputs).
        dirs[:] = sorted(d for d in dirs if not d.startswith(".") and not _inside((rootp / d).resolve(), outdir))
        for name in sorted(files):
            p = rootp / name
            s = _suffix_of(p)
            if name.startswith(".") or s is None or s == ".json":
                continue
            found.append((p, (p.relative_to(folder).parent / _stem(name)).as_posix()))
    return found


def _listed(listing: Path) -> list[Path]:
    try:
        text = listing.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise UserError(f"{listing}: cannot read the list of inputs: {getattr(exc, 'strerror', None) or exc}") from None
    out = []
    for line in text.splitlines():
        line = line.strip()
        if line and not line.startswith("#"):
            out.append(listing.parent / line)
    return out


def _kind(path: Path) -> str:
    s = _suffix_of(path)
    return "video" if s in VIDEO_SUFFIXES else "image" if s in IMAGE_SUFFIXES else "file"


def discover(inputs: list[str], outdir: str | os.PathLike,
             exclude: Callable[[str], bool] = lambda path: False) -> list[BatchInput]:
    """The inputs named by ``inputs`` (files, folders, lists), each once, in the order found;
    found in a folder, a file ``exclude`` says yes to (an earlier batch's output) is no input.

    UserError (one line) for a missing path, a file of an unknown type, nothing found at all, or
    two inputs whose outputs would have one name (e.g. ``a.mp4`` and ``a.landmarks.jsonl`` in one
    folder)."""
    out = Path(outdir).resolve()
    pairs: list[tuple[Path, str, bool]] = []     # path, stem, found by walking a folder

    def add(p: Path, from_list: bool) -> None:
        if p.is_dir():
            pairs.extend((q, stem, True) for q, stem in _found_in(p, out))
        elif not p.exists():
            raise UserError(f"{p}: no such file or folder" + (" (named in a list of inputs)" if from_list else ""))
        elif p.name.lower().endswith(LIST_SUFFIXES) and not from_list:
            for q in _listed(p):
                add(q, True)
        elif _suffix_of(p) is None:
            raise UserError(f"{p}: not a video, image, landmark, pose or list (.txt) file")
        else:
            pairs.append((p, _stem(p.name), False))

    for spec in inputs:
        add(Path(spec), False)
    seen: dict[str, str] = {}
    by_stem: dict[str, str] = {}
    items = []
    for p, stem, walked in pairs:
        full = str(p.resolve())
        if full in seen or (walked and exclude(full)):
            continue
        if stem in by_stem:
            raise UserError(f"{by_stem[stem]} and {full} would both be written as {out / stem}.*: rename one, "
                            f"or convert them in separate batches")
        seen[full] = by_stem[stem] = full
        kind = _kind(p)
        items.append(BatchInput(full, stem, kind, _frame_count(full) if kind != "file" else None,
                                p.stat().st_size))
    if not items:
        raise UserError(f"no inputs found in {' '.join(inputs)} (videos: {', '.join(VIDEO_SUFFIXES)}; "
                        f"also images, {', '.join(LANDMARK_SUFFIXES)})")
    return items


def _frame_count(path: str) -> int | None:
    from posebridge.inference import sources
    return sources.frame_count(path)


def longest_first(items: list[BatchInput]) -> list[BatchInput]:
    """Videos by frame count, most first (then those whose count the container does not give, by
    size), then images, then landmark and pose files by size: the end of a batch then does not
    wait on one big file started last. Inference is most of the work, so videos lead."""
    def key(it: BatchInput):
        order = {"video": 0, "image": 1, "file": 2}[it.kind]
        return (order, it.frames is None, -(it.frames or 0), -it.size, it.path)
    return sorted(items, key=key)

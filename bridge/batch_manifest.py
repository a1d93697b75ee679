"""``OUTDIR/batch.jsonl``: what a batch did with each input, one JSON line per input as it ends.

Each line: ``path`` (the input, absolute), ``status`` ("done", "failed" or "interrupted"), ``frames``,
``seconds`` (wall-clock seconds its conversion took), ``video_seconds`` (the clip's length),
``outputs`` (paths relative to OUTDIR), ``error`` (one line, or null), ``options`` (the conversion
settings it was made with), ``worker`` (host:pid), ``time`` (UTC, ISO 8601), and for a failed or
interrupted input ``claimed``: the outputs it was to write, which its worker may have finished
(whole: every output is renamed into place complete) before the end, so a later batch may replace them. Lines are appended
and fsync'd as inputs finish, so a crash or Ctrl+C loses none that were written; the last line for
a path is the one that counts. A torn last line (power cut mid-write) is ignored on reading.
"""
from __future__ import annotations

import json
import os
import time
from pathlib import Path

MANIFEST_NAME = "batch.jsonl"


class Manifest:
    """The manifest of ``outdir``: the latest entry per input, and appending new ones."""

    def __init__(self, outdir: str | os.PathLike):
        self.outdir = Path(outdir).resolve()
        self.path = self.outdir / MANIFEST_NAME
        self.latest: dict[str, dict] = {}
        self._ours: set[str] = set()          # every output an entry ever listed (absolute)
        if self.path.exists():
            for line in self.path.read_text(encoding="utf-8", errors="replace").splitlines():
                try:
                    entry = json.loads(line)
                except ValueError:
                    continue
                if isinstance(entry, dict) and isinstance(entry.get("path"), str):
                    self._note(entry)

    def _note(self, entry: dict) -> None:
        self.latest[entry["path"]] = entry
        for o in (entry.get("outputs") or []) + (entry.get("claimed") or []):
            self._ours.add(str(self.outdir / o))

    def append(self, entry: dict) -> None:
        """Add one line (``time`` filled in) and fsync it before returning."""
        entry = {**entry, "time": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime())}
        self.outdir.mkdir(parents=True, exist_ok=True)
        with open(self.path, "a", encoding="utf-8") as fh:
            fh.write(json.dumps(entry, ensure_ascii=False) + "\n")
            fh.flush()
            os.fsync(fh.fileno())
        self._note(entry)

    def relative(self, output: str) -> str:
        """An output path as the manifest lists it: relative to OUTDIR (the shared folder may be
        mounted elsewhere on another machine)."""
        return Path(output).resolve().relative_to(self.outdir).as_posix()

    def is_done(self, path: str, outputs: list[str], options: dict) -> bool:
        """Whether ``path`` was converted to exactly ``outputs`` with ``options`` and each output
        is still there and newer than the input (an input edited since is converted again)."""
        entry = self.latest.get(path)
        if not entry or entry.get("status") != "done" or entry.get("options") != options:
            return False
        if sorted(entry.get("outputs") or ()) != sorted(self.relative(o) for o in outputs):
            return False
        try:
            t_in = os.stat(path).st_mtime
            return all(os.stat(o).st_mtime >= t_in for o in outputs)
        except OSError:
            return False

    def made(self, output: str) -> bool:
        """Whether an earlier batch into this OUTDIR wrote ``output`` (so it may be replaced)."""
        return str(Path(output).resolve()) in self._ours

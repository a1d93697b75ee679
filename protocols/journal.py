"""Append-only JSON Lines journals: a header line, then one object per frame, flushed every
frame so a crash (even ``kill -9``) loses at most the frame being written."""
from __future__ import annotations

import json
import os
from pathlib import Path
from typing import IO


def json_line(obj: dict) -> str:
    """One JSON Lines line (compact, ASCII, newline-terminated), as every journal writes it."""
    return json.dumps(obj, separators=(",", ":")) + "\n"


class JsonlJournal:
    """Writes ``header`` as line 1, then :meth:`write_obj` appends one JSON object per line."""

    def __init__(self, path: str | os.PathLike, header: dict):
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._fh: IO[str] | None = open(self.path, "w", encoding="utf-8")
        self.write_obj(header)

    def write_obj(self, obj: dict) -> None:
        if self._fh is None:
            raise ValueError(f"{self.path}: journal is closed")
        self._fh.write(json_line(obj))
        self._fh.flush()

    def close(self) -> None:
        if self._fh is not None:
            self._fh.close()
            self._fh = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

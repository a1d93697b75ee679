"""Append-only JSON Lines journals: a header line, then one object per frame, flushed every
frame so a crash (even ``kill -9``) loses at most the frame being written.

A journal can be reopened to add frames to it (``append=True``): its header stays, and the
caller continues its clock from :attr:`JournalEnd.last` (readers skip frames whose ``t`` goes
backwards). Readers of either journal (landmarks, poses) tell what they skipped in a
:class:`ReadReport`.
"""
from __future__ import annotations

import codecs
import json
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import IO, Iterator

from posebridge.protocols import FormatError
from posebridge.protocols.files import (MAX_LINE, LineTooLong, open_journal, open_regular, probe_writable, read_line,
                                        size_if_file)


def json_line(obj: dict) -> str:
    """One JSON Lines line (compact, ASCII, newline-terminated), as every journal writes it."""
    return json.dumps(obj, separators=(",", ":")) + "\n"


class SkipList(list):
    """A list that keeps its first ``CAP`` items and counts the rest in ``more``: a file of millions
    of bad lines must not grow a report without bound."""

    CAP = 1000

    def __init__(self, items=()):
        super().__init__()
        self.more = 0
        self.extend(items)

    def append(self, item) -> None:
        if len(self) < self.CAP:
            super().append(item)
        else:
            self.more += 1

    def extend(self, items) -> None:
        for item in items:
            self.append(item)


@dataclass
class ReadReport:
    """What a reader skipped: ``(line_number, reason)`` pairs, 1-based line numbers (the first
    ``SkipList.CAP`` of them; ``skipped.more`` counts the rest)."""

    skipped: list[tuple[int, str]] = field(default_factory=SkipList)
    truncated_tail: bool = False

    def lines(self, path: str | os.PathLike, limit: int | None = None) -> list[str]:
        """One line per skipped line (the first ``limit`` of them), then one line with the count
        of the rest."""
        limit = len(self.skipped) if limit is None else limit
        more = max(0, len(self.skipped) - limit) + getattr(self.skipped, "more", 0)
        out = [f"{path}:{n}: skipped: {why}" for n, why in self.skipped[:limit]]
        if more:
            out.append(f"{path}: skipped {more} more bad lines")
        if self.truncated_tail:
            out.append(f"{path}: last line is truncated (a crashed journal?); ignored")
        return out


@dataclass
class JournalEnd:
    """What appending to an existing journal needs to know.

    header: line 1. last: the last frame object that reads as JSON (None: no frame yet).
    keep: bytes of the file to keep — all of it, less a crashed writer's unterminated last line
    that is not JSON (no reader reads it; left there it would glue onto the first new frame).
    needs_newline: the kept bytes end without a newline (a complete last line cut off before it).
    """

    header: dict
    last: dict | None
    keep: int
    needs_newline: bool


def _object(line: bytes) -> dict | None:
    try:
        obj = json.loads(line)
    except (ValueError, UnicodeDecodeError, RecursionError):
        return None
    return obj if isinstance(obj, dict) else None


def _lines_backwards(fh, start: int, end: int, chunk: int = 1 << 16) -> Iterator[bytes]:
    """The lines of bytes ``[start, end)`` of ``fh``, last first, without their newlines; the
    first one given is what follows the last newline (empty when the range ends with one)."""
    pos, rest = end, b""
    while pos > start:
        n = min(chunk, pos - start)
        pos -= n
        fh.seek(pos)
        parts = (fh.read(n) + rest).split(b"\n")
        rest = parts[0]
        if len(rest) > MAX_LINE:
            raise LineTooLong(f"a line longer than {MAX_LINE} characters")
        yield from reversed(parts[1:])
    yield rest


def read_journal_end(path: str | os.PathLike) -> JournalEnd:
    """Header and last frame of a journal, reading only its first line and its end.

    Raises FormatError (one line) when the file cannot be read or line 1 is not a JSON object.
    """
    fh = open_regular(path, "rb", what="journal")
    with fh:
        try:
            first = read_line(fh)
        except LineTooLong:
            raise FormatError(f"{path}:1: not a journal: the header is longer than {MAX_LINE} characters") from None
        header = _object(first.removeprefix(codecs.BOM_UTF8))
        if header is None:
            raise FormatError(f"{path}:1: not a journal: the header is not a JSON object")
        size = fh.seek(0, os.SEEK_END)
        keep, needs_newline, last = size, not first.endswith(b"\n"), None
        if len(first) < size:
            lines = _lines_backwards(fh, len(first), size)
            try:
                tail = next(lines)
            except LineTooLong as exc:
                raise FormatError(f"{path}: cannot append: its end is {exc}") from None
            if tail.strip():
                last = _object(tail)
                if last is None:
                    keep -= len(tail)
                else:
                    needs_newline = True
            try:
                for line in lines:
                    if last is not None:
                        break
                    if line.strip():
                        last = _object(line)
            except LineTooLong as exc:
                raise FormatError(f"{path}: cannot append: it holds {exc}") from None
    return JournalEnd(header, last, keep, needs_newline)


class JsonlJournal:
    """Writes ``header`` as line 1, then :meth:`write_obj` appends one JSON object per line.

    ``append=True`` with a journal already at ``path``: its header stays and new lines follow its
    last one (:attr:`appended_to` describes what was there). The existing header must agree with
    ``header`` on ``format``, ``version`` and the keys in :attr:`MATCH`, else FormatError.

    A new journal is created with its header at once, or, with ``defer_header`` or without
    ``keep_empty``, only with its first frame: until then the path is as it was (no file, or the
    file it replaces untouched), so that a stop, a crash or ``kill -9`` before any frame leaves no
    empty file; whether it can be written is checked at once all the same (OSError, as opening
    would give: ``files.probe_writable``).
    """

    #: Header keys whose values must agree for frames to be appended to an existing journal.
    MATCH: tuple[str, ...] = ()

    def __init__(self, path: str | os.PathLike, header: dict, append: bool = False, *, defer_header: bool = False,
                 keep_empty: bool = True):
        """``defer_header``: a new journal's header line waits for the first :meth:`write_obj`
        (or :meth:`close`), so that a subclass can complete it from the first frame
        (:attr:`pending_header`). ``keep_empty``: a new journal closed without a frame is its
        header alone (a converter's output); False: no file at all (``run --record``: a run that
        got no frame recorded nothing)."""
        self.path = Path(path)
        self.appended_to: JournalEnd | None = None
        #: A new journal's header not written yet (``defer_header``); None once it is.
        self.pending_header: dict | None = None
        self._fh: IO[str] | None = None
        # A new journal not created yet: its header, and whether a file was at the path (replaced
        # then; else one that appears meanwhile is not ours to replace).
        self._unwritten: dict | None = None
        self._existed = False
        self._keep_empty = keep_empty
        #: Whether the journal has opened its file (created, replaced or appended to it).
        self.opened = False
        if append and size_if_file(self.path) > 0:
            end = read_journal_end(self.path)
            for key in ("format", "version", *self.MATCH):
                if end.header.get(key) != header.get(key):
                    raise FormatError(f"{self.path}: cannot append: its header has {key} "
                                      f"{end.header.get(key)!r}, this recording {header.get(key)!r}; "
                                      f"record to another file")
            self._fh = open_journal(self.path, keep=end.keep)
            if end.needs_newline:
                self._fh.write("\n")
            self.appended_to = end
            self._fh.flush()
            self.opened = True
        elif defer_header or not keep_empty:
            self._existed = probe_writable(self.path)
            self._unwritten = dict(header)
            if defer_header:
                self.pending_header = self._unwritten
        else:
            self._fh = open_journal(self.path)
            self.opened = True
            self.write_obj(header)

    def _create(self) -> str:
        """Create a new journal's file now; returns its header line, to write with what comes next."""
        head = self.pending_header if self.pending_header is not None else self._unwritten
        self._fh = open_journal(self.path, exclusive=not self._existed)
        self._unwritten = self.pending_header = None
        self.opened = True
        return json_line(head)

    def write_obj(self, obj: dict) -> None:
        if self._fh is None and self._unwritten is None:
            raise ValueError(f"{self.path}: journal is closed")
        # A new journal's header goes out with its first frame, in the same flush.
        head = self._create() if self._fh is None else ""
        self._fh.write(head + json_line(obj))
        self._fh.flush()

    def close(self) -> None:
        if self._unwritten is not None:        # a new journal that got no frame
            if self._keep_empty:
                head = self._create()          # its header alone
                self._fh.write(head)
            self._unwritten = self.pending_header = None
        if self._fh is not None:
            self._fh.close()
            self._fh = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

"""Bounds every reader applies before it parses: what a hostile or broken file can cost.

- :func:`open_regular`: a regular file only (``/dev/zero``, a FIFO, a terminal never end), at most
  ``max_bytes``; the size is checked before anything is read.
- :func:`loads`: JSON whose nesting exceeds Python's parser (a ``RecursionError``, thousands of
  ``[``) is one FormatError line, like any other invalid JSON.
- :func:`read_line`: one line of at most ``MAX_LINE`` characters (a 50 MB line is refused, not
  read into memory whole).

Every failure is a :class:`~posebridge.protocols.FormatError` whose text is one line.
"""
from __future__ import annotations

import json
import os
import stat
from typing import IO, Any

from posebridge.protocols import FormatError

#: The longest journal line read (a landmark frame with image rows is about 4 KB; a pose, 3 KB).
MAX_LINE = 1 << 20
#: The largest file a reader takes whole (a .vrm avatar, a BVH, a JSON landmark array).
MAX_FILE = 1 << 30
#: A GLB/VRM's largest size (models are tens of MB; a GB-sized one would be read whole).
MAX_GLB = 512 << 20


def check_regular(path: str | os.PathLike, max_bytes: int | None = None, what: str = "file") -> int:
    """The size of ``path`` in bytes; FormatError when it cannot be opened, is not a regular file, or
    is larger than ``max_bytes``."""
    try:
        info = os.stat(path)
    except OSError as exc:
        raise FormatError(f"{path}: cannot open: {exc.strerror}") from None
    return _check(path, info, max_bytes, what)


def _check(path, info: os.stat_result, max_bytes: int | None, what: str) -> int:
    if not stat.S_ISREG(info.st_mode):
        kind = "a folder" if stat.S_ISDIR(info.st_mode) else "not a regular file (a device, pipe or socket)"
        raise FormatError(f"{path}: {kind}; expected a {what}")
    if max_bytes is not None and info.st_size > max_bytes:
        raise FormatError(f"{path}: {info.st_size / 2**20:.0f} MB, larger than the {max_bytes / 2**20:.0f} MB "
                          f"a {what} may be")
    return info.st_size


def open_regular(path: str | os.PathLike, mode: str = "rb", max_bytes: int | None = None, what: str = "file",
                 **kw) -> IO:
    """``open(path, mode)`` for reading, once it is known to be a regular file within ``max_bytes``
    (checked on the opened file, so a swap between check and open cannot slip past)."""
    try:
        # O_NONBLOCK: opening a FIFO with no writer would otherwise block before the check.
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_CLOEXEC", 0))
    except OSError as exc:
        raise FormatError(f"{path}: cannot open: {exc.strerror}") from None
    try:
        _check(path, os.fstat(fd), max_bytes, what)
        if hasattr(os, "set_blocking"):
            os.set_blocking(fd, True)
        return open(fd, mode, **kw)
    except BaseException:
        os.close(fd)
        raise


def read_bytes(path: str | os.PathLike, max_bytes: int = MAX_FILE, what: str = "file") -> bytes:
    """A whole regular file of at most ``max_bytes`` (FormatError otherwise)."""
    with open_regular(path, "rb", max_bytes, what) as fh:
        try:
            return fh.read(max_bytes + 1)[:max_bytes]
        except OSError as exc:
            raise FormatError(f"{path}: cannot read: {exc.strerror}") from None


def loads(text: str | bytes, where: str, what: str = "JSON") -> Any:
    """``json.loads``; FormatError ``"{where}: not valid {what} (…)"`` for invalid or too deeply
    nested JSON."""
    try:
        return json.loads(text)
    except json.JSONDecodeError as exc:
        raise FormatError(f"{where}: not valid {what} ({exc.msg})") from None
    except UnicodeDecodeError:
        raise FormatError(f"{where}: not valid {what} (not UTF-8)") from None
    except RecursionError:
        raise FormatError(f"{where}: not valid {what} (nested too deeply)") from None


class LineTooLong(ValueError):
    """A line longer than the limit: the reader skips it (it was not read into memory whole)."""


def read_line(fh: IO, limit: int = MAX_LINE):
    """One line of ``fh`` (text or binary), at most ``limit`` characters. A longer line is consumed
    in ``limit``-sized pieces (never held whole) and raises LineTooLong."""
    line = fh.readline(limit + 1)
    if len(line) <= limit or line.endswith("\n" if isinstance(line, str) else b"\n"):
        return line
    nl = "\n" if isinstance(line, str) else b"\n"
    while True:
        rest = fh.readline(limit)
        if not rest or rest.endswith(nl):
            raise LineTooLong(f"a line longer than {limit} characters")

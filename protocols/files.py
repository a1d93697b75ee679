"""Reading and writing files: the one module of ``protocols`` that opens them.

Formats parse and build bytes or text; their ``read_X(path)`` / ``write_X(path, …)`` functions are
thin wrappers over this module. What it guarantees:

- Reading (:func:`open_regular`, :func:`read_bytes`): a regular file only (``/dev/zero``, a FIFO,
  a terminal never end), at most ``max_bytes``; both are checked on the opened file, before
  anything is read. :func:`read_line`: one line of at most ``MAX_LINE`` characters (a 50 MB line is
  refused, not read into memory whole).
- Writing a whole file (:func:`write_atomic`, :func:`atomic_path`): a temporary file beside the
  target, written, fsynced and renamed over it once: the path holds either its old content or the
  complete new file, and no temporary file is left behind, whatever fails.
- Writing as the data comes: :func:`write_new` (a bulk file; the caller picks a temporary name
  when it must be atomic) and :func:`open_journal` (a journal, new or appended to), which a writer
  may open only once it has a line to write, having checked the path with :func:`probe_writable`.

Every refusal to read is a :class:`~posebridge.protocols.FormatError` whose text is one line;
write failures are the OSError the system gave (the caller names the flag).
"""
from __future__ import annotations

import os
import stat
from contextlib import contextmanager
from pathlib import Path
from typing import IO, Iterable, Iterator

from posebridge.protocols.errors import FormatError

#: The longest journal line read (a landmark frame with image rows is about 4 KB; a pose, 3 KB).
MAX_LINE = 1 << 20
#: The largest file a reader takes whole (a .vrm avatar, a BVH, a JSON landmark array).
MAX_FILE = 1 << 30
#: A GLB/VRM's largest size (models are tens of MB; a GB-sized one would be read whole).
MAX_GLB = 512 << 20


# ------------------------------------------------------------------------------------------ reading


def _check(path, info: os.stat_result, max_bytes: int | None, what: str) -> int:
    """``info``'s size in bytes; FormatError unless it is a regular file within ``max_bytes``."""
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
    (checked on the opened file, so a swap between check and open cannot slip past). ``what``
    names the file in the one-line FormatError (``"a pose file"``)."""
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


class LineTooLong(ValueError):
    """A line longer than the limit: the reader skips it (it was not read into memory whole)."""


def read_line(fh: IO, limit: int = MAX_LINE):
    """One line of ``fh`` (text or binary), at most ``limit`` characters. A longer line is consumed
    in ``limit``-sized pieces (never held whole) and raises LineTooLong."""
    line = fh.readline(limit + 1)
    nl = "\n" if isinstance(line, str) else b"\n"
    if len(line) <= limit or line.endswith(nl):
        return line
    while True:
        rest = fh.readline(limit)
        if not rest or rest.endswith(nl):
            raise LineTooLong(f"a line longer than {limit} characters")


def size_if_file(path: str | os.PathLike) -> int:
    """The size in bytes of the regular file at ``path``; 0 when there is none (or it is empty)."""
    try:
        info = os.stat(path)
    except OSError:
        return 0
    return info.st_size if stat.S_ISREG(info.st_mode) else 0


# ------------------------------------------------------------------------------------------ writing


@contextmanager
def atomic_path(path: str | os.PathLike) -> Iterator[Path]:
    """A temporary name beside ``path`` (``.NAME.tmpPID``, in a folder made if missing) for the
    block to write; when the block completes the file is fsynced and renamed to ``path`` (one
    rename, atomic on one filesystem). If the block or the rename raises, or is interrupted, the
    temporary file is removed and ``path`` keeps what it held."""
    p = Path(path)
    p.parent.mkdir(parents=True, exist_ok=True)
    tmp = p.with_name(f".{p.name}.tmp{os.getpid()}")
    try:
        yield tmp
        fd = os.open(tmp, os.O_RDONLY | getattr(os, "O_CLOEXEC", 0))
        try:
            os.fsync(fd)    # the data is on disk before the name points at it
        finally:
            os.close(fd)
        os.replace(tmp, p)
    finally:
        tmp.unlink(missing_ok=True)


def write_atomic(path: str | os.PathLike, data: bytes) -> None:
    """Write a whole file once, atomically (:func:`atomic_path`): readers never see half a file."""
    with atomic_path(path) as tmp:
        with open(tmp, "wb") as fh:
            fh.write(data)


def write_new(path: str | os.PathLike, chunks: Iterable[bytes]) -> None:
    """Create or replace ``path`` (its folder made if missing) with ``chunks`` as they come, so a
    large file is never held whole. Not atomic: a caller that needs that writes to
    :func:`atomic_path`'s name."""
    p = Path(path)
    p.parent.mkdir(parents=True, exist_ok=True)
    with open(p, "wb") as fh:
        for chunk in chunks:
            fh.write(chunk)


def open_journal(path: str | os.PathLike, keep: int | None = None, *, exclusive: bool = False) -> IO[str]:
    """A journal opened for writing UTF-8 text (its folder made if missing). ``keep`` None: a new
    file (an existing one is replaced; with ``exclusive``, FileExistsError instead: a file that
    appeared since :func:`probe_writable` said there was none is not ours to replace). ``keep`` a
    byte count: appended to, after cutting the file to its first ``keep`` bytes (a crashed
    writer's unreadable last line)."""
    p = Path(path)
    p.parent.mkdir(parents=True, exist_ok=True)
    if keep is None:
        return open(p, "x" if exclusive else "w", encoding="utf-8")
    if keep < os.stat(p).st_size:
        os.truncate(p, keep)
    return open(p, "a", encoding="utf-8")


def probe_writable(path: str | os.PathLike) -> bool:
    """Check that ``path`` can be written as a new file, changing nothing there: raises the OSError
    that opening it for writing would (its folder is made if missing, as :func:`open_journal`
    makes it). True when a file is there already (opened to append to, nothing written); False
    when none is (the probe's own empty file is removed at once). A writer that creates its file
    only once it has something to write checks with this first, so that a run stopped, killed or
    crashed before then leaves the path as it was."""
    p = Path(path)
    p.parent.mkdir(parents=True, exist_ok=True)
    flags = os.O_WRONLY | getattr(os, "O_CLOEXEC", 0) | getattr(os, "O_NONBLOCK", 0)
    try:
        fd = os.open(p, flags | os.O_CREAT | os.O_EXCL, 0o666)
    except FileExistsError:
        os.close(os.open(p, flags | os.O_APPEND))
        return True
    os.close(fd)
    p.unlink()
    return False

"""protocols/files.py, the one module of protocols that opens files: atomic writes that never leave
half a file or a temporary one, size caps, non-regular files refused in one line before anything
is read, bounded lines, journals opened new or for appending."""
from __future__ import annotations

import os
import signal

import pytest

from posebridge.protocols import FormatError, UserError
from posebridge.protocols import files


def _leftovers(folder) -> list[str]:
    return sorted(p.name for p in folder.iterdir() if ".tmp" in p.name)


def test_write_atomic_replaces_the_whole_file_by_one_rename(tmp_path):
    target = tmp_path / "out.vrma"
    target.write_bytes(b"old" * 1000)
    before = os.stat(target).st_ino
    with open(target, "rb") as reader:          # a reader that opened the old file …
        files.write_atomic(target, b"new content")
        assert reader.read() == b"old" * 1000    # … reads all of the old one, never a mix
    assert target.read_bytes() == b"new content"
    assert os.stat(target).st_ino != before      # a new file renamed over it, not rewritten in place
    assert _leftovers(tmp_path) == []


def test_write_atomic_makes_the_folder(tmp_path):
    files.write_atomic(tmp_path / "a" / "b" / "x.bvh", b"HIERARCHY\n")
    assert (tmp_path / "a" / "b" / "x.bvh").read_bytes() == b"HIERARCHY\n"


@pytest.mark.parametrize("fault", ["fsync", "replace"])
def test_a_failed_atomic_write_keeps_the_old_file_and_leaves_no_temp(tmp_path, monkeypatch, fault):
    """The disk refusing the data (fsync's EIO) or the rename failing: the target holds exactly
    what it held, and the temporary file is gone."""
    target = tmp_path / "keep.vrm"
    target.write_bytes(b"the user's file")

    def refuse(*_args):
        raise OSError(5, "Input/output error")
    monkeypatch.setattr(files.os, fault, refuse)
    with pytest.raises(OSError):
        files.write_atomic(target, b"x" * 100_000)
    monkeypatch.undo()
    assert target.read_bytes() == b"the user's file"
    assert _leftovers(tmp_path) == []


def test_an_interrupted_atomic_write_leaves_nothing(tmp_path):
    """Ctrl+C while the data is being written (a KeyboardInterrupt out of the block)."""
    target = tmp_path / "x.pose.jsonl"
    with pytest.raises(KeyboardInterrupt):
        with files.atomic_path(target) as tmp:
            tmp.write_bytes(b"half")
            raise KeyboardInterrupt
    assert not target.exists() and _leftovers(tmp_path) == []


def test_an_atomic_write_over_a_folder_is_an_os_error_and_leaves_the_folder(tmp_path):
    """The rename is refused (the target is a folder): an OSError for the caller to word, the
    folder and its files untouched, no temporary file."""
    folder = tmp_path / "out.vrma"
    folder.mkdir()
    (folder / "inside").write_bytes(b"mine")
    with pytest.raises(IsADirectoryError):
        files.write_atomic(folder, b"new")
    assert [p.name for p in folder.iterdir()] == ["inside"] and _leftovers(tmp_path) == []


def test_size_caps_are_checked_before_reading(tmp_path):
    f = tmp_path / "big.bvh"
    f.write_bytes(b"x" * (3 << 20))
    assert files.read_bytes(f, 3 << 20, "BVH file") == b"x" * (3 << 20)       # exactly the cap: read
    with pytest.raises(FormatError) as e:
        files.read_bytes(f, (3 << 20) - 1, "BVH file")
    msg = str(e.value)
    assert msg == f"{f}: 3 MB, larger than the 3 MB a BVH file may be" and "\n" not in msg
    # A sparse 2 GB file: refused by its size, not read (it would take seconds and 2 GB of memory).
    sparse = tmp_path / "sparse.vrm"
    with open(sparse, "wb") as fh:
        fh.truncate(2 << 30)
    with pytest.raises(FormatError, match=r"2048 MB, larger than the 512 MB a GLB/VRM file may be"):
        files.read_bytes(sparse, files.MAX_GLB, "GLB/VRM file")


def test_non_regular_files_are_refused_in_one_line_without_blocking(tmp_path):
    fifo = tmp_path / "f.landmarks.jsonl"
    os.mkfifo(fifo)
    # A FIFO with no writer would block a plain open() forever: the alarm fails the test instead.
    def blocked(*_args):
        raise TimeoutError("open_regular blocked on a FIFO")
    old = signal.signal(signal.SIGALRM, blocked)
    signal.alarm(5)
    try:
        with pytest.raises(FormatError) as e:
            files.open_regular(fifo, "rb", what="landmark file")
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, old)
    assert str(e.value) == f"{fifo}: not a regular file (a device, pipe or socket); expected a landmark file"
    with pytest.raises(FormatError, match=r"^/dev/zero: not a regular file .*; expected a BVH file$"):
        files.read_bytes("/dev/zero", what="BVH file")
    with pytest.raises(FormatError, match=r": a folder; expected a pose file$"):
        files.open_regular(tmp_path, what="pose file")
    with pytest.raises(FormatError, match=r"^.*nothing\.vrm: cannot open: No such file or directory$"):
        files.read_bytes(tmp_path / "nothing.vrm")
    # One family: the command line shows these as one line and exits 2.
    assert issubclass(FormatError, UserError)


def test_read_line_is_bounded(tmp_path):
    f = tmp_path / "l.jsonl"
    f.write_bytes(b"short\n" + b"y" * 50 + b"\n" + b"z" * 10 + b"\nlast")
    with open(f, "rb") as fh:
        assert files.read_line(fh, 20) == b"short\n"
        with pytest.raises(files.LineTooLong, match="a line longer than 20 characters"):
            files.read_line(fh, 20)
        assert files.read_line(fh, 20) == b"z" * 10 + b"\n"      # the long line was consumed whole
        assert files.read_line(fh, 20) == b"last"
        assert files.read_line(fh, 20) == b""
    with open(f, encoding="utf-8") as fh:                         # text files alike
        assert files.read_line(fh, 6) == "short\n"


def test_open_journal_new_replaces_and_append_cuts_to_keep(tmp_path):
    j = tmp_path / "sub" / "a.pose.jsonl"
    with files.open_journal(j) as fh:                    # the folder is made
        fh.write('{"h":1}\n{"t":0}\n{"t":1')
    size = j.stat().st_size
    assert files.size_if_file(j) == size and files.size_if_file(tmp_path / "none") == 0
    assert files.size_if_file(tmp_path) == 0             # a folder is no journal to append to
    keep = len('{"h":1}\n{"t":0}\n')
    with files.open_journal(j, keep=keep) as fh:         # the crashed writer's tail is cut
        fh.write('{"t":2}\n')
    assert j.read_text() == '{"h":1}\n{"t":0}\n{"t":2}\n'
    with files.open_journal(j, keep=j.stat().st_size) as fh:
        fh.write('{"t":3}\n')
    assert j.read_text().endswith('{"t":2}\n{"t":3}\n')
    with files.open_journal(j) as fh:                    # new: the old journal is replaced
        fh.write("x\n")
    assert j.read_text() == "x\n"


def test_write_new_streams_chunks(tmp_path):
    def chunks():
        yield b"header\n"
        yield b"a" * 10
    out = tmp_path / "d" / "p.pose.jsonl"
    files.write_new(out, chunks())
    assert out.read_bytes() == b"header\n" + b"a" * 10

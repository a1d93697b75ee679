"""Errors shown to the user as one line (never a traceback), and the rule that no command
destroys a user's file without being told to (:func:`check_output`)."""
from __future__ import annotations

import os
from pathlib import Path

# The family's root lives in protocols (formats raise it too); bridge code imports it from here.
from posebridge.protocols.errors import FormatError, UserError

__all__ = ["UserError", "FormatError", "USER_ERROR_EXIT", "INTERRUPTED_EXIT", "check_output", "same_file"]


#: The exit status of every command for a user error (bad flags, files, devices), as argparse's.
USER_ERROR_EXIT = 2
#: The exit status after Ctrl+C (128 + SIGINT, as shells report it).
INTERRUPTED_EXIT = 130

#: Outputs that ``--append`` can add frames to.
JOURNALS = (".landmarks.jsonl", ".pose.jsonl")


def same_file(a: str | os.PathLike, b: str | os.PathLike) -> bool:
    """Whether ``a`` and ``b`` name one file: the same path once resolved (symlinks, ``..``), or,
    where both exist, the same file on disk (hard links, a case-insensitive filesystem)."""
    pa, pb = Path(a), Path(b)
    if pa.resolve() == pb.resolve():
        return True
    try:
        return pa.exists() and pb.exists() and os.path.samefile(pa, pb)
    except OSError:
        return False


def check_output(path: str, flag: str, inputs: dict[str, str | None], *, overwrite: bool = False,
                 append: bool = False, offers_append: bool = False) -> None:
    """Refuse, with a one-line UserError, an output that would destroy a user's file.

    ``path`` is the output given with ``flag`` (``--record``, ``-o``); ``inputs`` maps each input
    flag to its path (None, or a ``camera:N``, is skipped). Refused: an output that is an input
    (whatever ``overwrite`` says: the input is read while the output is written); a folder; an
    existing file unless ``overwrite``, or ``append`` for a journal (``JOURNALS``).
    ``offers_append``: the command has ``--append`` (the refusal then names it for journals).
    """
    for in_flag, in_path in inputs.items():
        if in_path and not in_path.startswith("camera:") and same_file(path, in_path):
            raise UserError(f"{flag} {path} is the {in_flag} file: writing it would destroy the input; "
                            f"give another name")
    p = Path(path)
    if p.is_dir():
        raise UserError(f"cannot write {flag} {path}: it is a folder; give a file name")
    if p.exists() and not p.is_file():
        # A device or FIFO (perhaps behind a symlink): "appending" to /dev/zero would record nothing.
        raise UserError(f"cannot write {flag} {path}: not a regular file (a device, pipe or socket); "
                        f"give a file name")
    journal = str(path).lower().endswith(JOURNALS)
    if append and not journal and p.exists() and not overwrite:
        raise UserError(f"{flag} {path} exists and --append adds only to .landmarks.jsonl and .pose.jsonl "
                        f"journals: give --overwrite to replace it, or another name")
    if p.exists() and not overwrite and not (append and journal):
        more = "--append to add to it, --overwrite to replace it" if journal and offers_append \
            else "--overwrite to replace it"
        raise UserError(f"{flag} {path} exists: give {more}, or another name")

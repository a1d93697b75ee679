"""The one error family for "a user must read one line".

Every problem a user can fix — a file that cannot be read, a bad setting, a folder that is not
writable, a port that is taken — is a :class:`UserError` (or a subclass); ``str()`` is the whole
message, one line, no traceback. Formats, recorders, the config and the servers raise these; only
the command line (``posebridge.cli.main``) turns them into an exit status. It lives in
``protocols`` (imports nothing) so that formats and the daemon share one root.
"""
from __future__ import annotations


class UserError(Exception):
    """A problem with the user's input or setup; ``str()`` is the one line shown."""


class FormatError(UserError, ValueError):
    """A file or message that cannot be read (a ``ValueError`` too, as parsers raise)."""

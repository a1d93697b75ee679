"""Errors shown to the user as one line (never a traceback)."""


class UserError(Exception):
    """A problem with the user's input or setup; ``str()`` is the one line shown."""

"""Wire and file formats. Imports only ``core``."""


class FormatError(ValueError):
    """A file or message that cannot be read; ``str()`` is one line meant for the user."""

"""Wire and file formats. Imports only ``core``.

``FormatError`` is re-exported from :mod:`posebridge.protocols.errors`, the error family's root.
"""
from posebridge.protocols.errors import FormatError, UserError

__all__ = ["FormatError", "UserError"]

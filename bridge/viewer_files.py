"""The viewer's files the WebSocket server may serve: a fixed table, request path → file.

- ``/``, ``/index.html`` the viewer page (bridge/viewer/index.html)
- ``/viewer/NAME``       the viewer's own files (bridge/viewer, no sub-folders)
- ``/vendor/…``          the three / three-vrm module files the page imports (bridge/viewer/vendor:
                         copied from npm's lock into the package, so an installed posebridge needs
                         no Node.js)

The table is built once, from what is there: a request path is looked up in it, never joined onto a
folder, so there is no traversal and no listing.
"""
from __future__ import annotations

import logging
from pathlib import Path

log = logging.getLogger("posebridge.ws")

VIEWER_DIR = Path(__file__).with_name("viewer")
#: three and @pixiv/three-vrm's module files in node_modules' layout (``./dev.sh vendor`` copies
#: them from the npm lock; they ship as package data): ``/vendor/P`` serves ``VENDOR_DIR / P``.
VENDOR_DIR = VIEWER_DIR / "vendor"
#: The module every page load needs first: without it the install is broken.
VENDOR_ENTRY = "three/build/three.module.js"

#: Content-Type by file suffix (every file served has one of these).
CONTENT_TYPES = {".html": "text/html; charset=utf-8", ".js": "text/javascript; charset=utf-8",
                 ".css": "text/css; charset=utf-8", ".json": "application/json",
                 ".vrm": "model/gltf-binary"}


def file_table() -> dict[str, Path]:
    """Request path → file, for every viewer and vendor file there is (a warning when the vendor
    entry module is missing: the page would not load)."""
    table: dict[str, Path] = {}
    if VIEWER_DIR.is_dir():
        for p in VIEWER_DIR.iterdir():
            if p.is_file() and p.suffix in CONTENT_TYPES:
                table[f"/viewer/{p.name}"] = p
    if (VIEWER_DIR / "index.html").is_file():
        table["/"] = table["/index.html"] = VIEWER_DIR / "index.html"
    if VENDOR_DIR.is_dir():
        for p in sorted(VENDOR_DIR.rglob("*.js")):
            if p.is_file():
                table["/vendor/" + p.relative_to(VENDOR_DIR).as_posix()] = p
    if "/vendor/" + VENDOR_ENTRY not in table:
        log.warning("viewer: %s lacks %s (a broken install or checkout); the page will not load",
                    VENDOR_DIR, VENDOR_ENTRY)
    return table

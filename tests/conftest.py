"""pytest set-up: the helpers beside the tests on sys.path, and a guard that the suite reads only
the repository."""
import os
import sys
from pathlib import Path

import pytest

# Test helpers (solver_eval) live beside the tests.
sys.path.insert(0, str(Path(__file__).parent))

# The suite must pass on a plain clone, where the project's shared material (``../shared`` beside
# the checkout) does not exist: what a test needs is copied into tests/fixtures with its licence.
# Where ../shared does exist (the project's own machines), a test reaching for it would still
# pass, so every open or listing under it by Python code in this process is refused and fails the
# run. Files opened by C libraries (OpenCV) and by the processes the tests start are not seen:
# .ci/run covers them by running the suite from a copy of the repository with no ../shared beside it.
_SHARED = Path(__file__).resolve().parents[1].parent / "shared"
_FORBIDDEN = tuple(sorted({str(_SHARED), os.path.realpath(_SHARED)}))
_WATCHED = {"open", "os.listdir", "os.scandir"}
_refused: list[str] = []


class ReadOutsideRepository(RuntimeError):
    """A test opened a file under ../shared (not an OSError, so no ``except OSError`` hides it)."""


def _audit(event: str, args: tuple) -> None:
    if event not in _WATCHED or not args or not isinstance(args[0], (str, bytes, os.PathLike)):
        return
    path = os.fsdecode(args[0])
    if "shared" not in path:   # the cheap test first: the hook sees every open of the run
        return
    full = os.path.abspath(path)
    if any(full == p or full.startswith(p + os.sep) for p in _FORBIDDEN):
        _refused.append(full)
        raise ReadOutsideRepository(f"{full}: tests must read only the repository "
                                    "(copy the file into tests/fixtures with its licence)")


sys.addaudithook(_audit)


def pytest_sessionfinish(session: pytest.Session, exitstatus: int) -> None:
    # A refused open swallowed by a broad ``except`` still fails the run.
    if _refused:
        session.exitstatus = pytest.ExitCode.TESTS_FAILED


def pytest_terminal_summary(terminalreporter) -> None:
    if _refused:
        terminalreporter.section("reads outside the repository")
        for p in sorted(set(_refused)):
            terminalreporter.write_line(p)

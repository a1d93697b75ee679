"""A ``run --record X.landmarks.jsonl`` that gets no frame leaves no file (issue 16's gap: the header
waits for the first frame, which holds the frame size, so a stop before it used to leave a 0-byte
file, a broken recording). The journal creates its file with its first frame and checks at once that
it could: Ctrl+C, SIGTERM, ``kill -9`` or a camera that gives up before any frame leave the path as
it was — no file, or the file ``--overwrite`` would have replaced, byte for byte —, while a run that
recorded frames keeps them. Real ``posebridge run`` processes with a fake camera (one that
delivers nothing, or test_product_io's, which delivers the bundled sample's frames); the readers'
error for an empty file is one line and exit 2.
"""
from __future__ import annotations

import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import numpy as np
import pytest

from posebridge.core.landmarks import LandmarkFrame
from posebridge.core.skeleton import default_skeleton
from posebridge.protocols import FormatError
from posebridge.protocols.landmarks_file import LandmarkHeader, LandmarkJournal, ReadReport, read_landmark_file
from posebridge.recorders import RecorderError, make_recorders
from posebridge.sources import SAMPLE_RECORDING
from test_product_io import FAKE_CAMERA
from test_run import EXE, _env, _read_banner

SAMPLE = read_landmark_file(SAMPLE_RECORDING)[1]
OLD = b'{"an": "earlier recording"}\n'

#: ``posebridge`` with a camera that delivers nothing: ``camera:N`` opens and ends at once, every
#: time it is reopened (the run gives up after 5 s, an error of the source's).
NO_FRAMES = textwrap.dedent("""
    import sys, time
    import posebridge.inference.sources as isrc
    import posebridge.sources as bsrc

    class NoEstimator:   # never given an image
        def close(self):
            pass

    def no_frames(spec, fps=None):
        time.sleep(0.05)
        return iter(())

    isrc.open_frame_source = no_frames
    bsrc.load_estimator = lambda *a, **k: NoEstimator()
    from posebridge.cli import main
    sys.exit(main(sys.argv[1:]))
""")


def _start(tmp_path: Path, frames: bool, *args: str) -> subprocess.Popen:
    """``run --source camera:0`` with a fake camera: test_product_io's (30 frames a second of the
    bundled sample) when ``frames``, else :data:`NO_FRAMES`."""
    fake = tmp_path / "fake_camera.py"
    fake.write_text(FAKE_CAMERA if frames else NO_FRAMES)
    return subprocess.Popen([sys.executable, str(fake), "run", "--source", "camera:0", "--no-ws", "--no-vmc",
                             "--log-interval", "0", *args], cwd=tmp_path, env=_env(), stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, bufsize=1)


def _finish(p: subprocess.Popen, sig: int | None) -> tuple[int, str, str]:
    """Send ``sig`` (None: let the run end itself); the exit status, stdout and stderr."""
    if sig is not None:
        p.send_signal(sig)
    try:
        out, err = p.communicate(timeout=30)
    finally:
        if p.poll() is None:
            p.kill()
    return p.returncode, out, err


def _recorder(path: Path, append: bool = False):
    """``run --record PATH``'s recorder for a camera (no header rate)."""
    (rec,) = make_recorders([str(path)], skeleton=default_skeleton(), avatar=None, avatar_label="default",
                            mirror=False, source="camera:0", fps=None, append=append)
    return rec


def _names(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.iterdir() if p.name != "fake_camera.py")


# ---- real runs -----------------------------------------------------------------------------------
@pytest.mark.parametrize("how", ["SIGINT", "SIGTERM", "SIGKILL", "the camera gives up"])
def test_a_run_stopped_before_its_first_frame_leaves_no_journal(tmp_path, how):
    p = _start(tmp_path, False, "--record", "x.landmarks.jsonl")
    _read_banner(p)
    time.sleep(1.0)                         # the run is up, its camera delivering nothing
    assert _names(tmp_path) == []           # nothing is created before a frame (kill -9 safe)
    sig = None if how == "the camera gives up" else getattr(signal, how)
    code, _, err = _finish(p, sig)
    assert "Traceback" not in err, err
    if how == "the camera gives up":        # an error of the source's: exit 2, one line
        assert code == 2 and "posebridge: error: camera:0" in err, err
    elif how == "SIGKILL":
        assert code == -signal.SIGKILL
    else:                                   # a clean stop
        assert code == 0, err
    assert _names(tmp_path) == []


def test_overwrite_and_a_stop_before_the_first_frame_leaves_the_old_file_as_it_was(tmp_path):
    old = tmp_path / "x.landmarks.jsonl"
    old.write_bytes(OLD)
    p = _start(tmp_path, False, "--record", "x.landmarks.jsonl", "--overwrite")
    _read_banner(p)
    time.sleep(1.0)
    code, out, err = _finish(p, signal.SIGINT)
    assert code == 0 and "Traceback" not in err, err
    assert old.read_bytes() == OLD and _names(tmp_path) == ["x.landmarks.jsonl"]
    assert "recorded" not in out


def test_a_run_that_recorded_frames_keeps_them_after_ctrl_c(tmp_path):
    p = _start(tmp_path, True, "--record", "x.landmarks.jsonl")
    path = tmp_path / "x.landmarks.jsonl"
    end = time.monotonic() + 30
    while not (path.exists() and path.read_text().count("\n") >= 11):   # the header and ≥ 10 frames
        assert time.monotonic() < end and p.poll() is None, p.stderr.read() if p.poll() is not None else "timeout"
        time.sleep(0.05)
    code, out, err = _finish(p, signal.SIGINT)
    assert code == 0 and "Traceback" not in err, err
    assert "posebridge: recorded x.landmarks.jsonl" in out
    rep = ReadReport()
    header, frames = read_landmark_file(path, rep)
    assert header.source == "camera:0" and len(frames) >= 10 and not rep.skipped and not rep.truncated_tail
    for f in frames:   # each a frame of the sample, as the fake camera's estimator gave it
        assert min(np.abs(f.world - s.world).max() for s in SAMPLE) < 2e-6


# ---- the journal and the recorder ----------------------------------------------------------------
def test_the_journal_makes_its_file_with_its_first_frame_only(tmp_path):
    path = tmp_path / "sub" / "x.landmarks.jsonl"
    j = LandmarkJournal(path, LandmarkHeader(fps=30.0), keep_empty=False)
    assert path.parent.is_dir() and list(path.parent.iterdir()) == []    # checked, not created
    j.close()
    assert list(path.parent.iterdir()) == []
    # An existing file is replaced only when a frame comes.
    path.write_bytes(OLD)
    j = LandmarkJournal(path, LandmarkHeader(fps=30.0), keep_empty=False)
    j.close()
    assert path.read_bytes() == OLD
    with LandmarkJournal(path, LandmarkHeader(fps=30.0), keep_empty=False) as j:
        assert path.read_bytes() == OLD
        j.write(LandmarkFrame(0.0, SAMPLE[0].world, SAMPLE[0].image, image_size=(640, 480)))
    header, frames = read_landmark_file(path)
    assert header.image_size == (640, 480) and len(frames) == 1
    # keep_empty (the default: convert renames its output into place): the header alone, as before.
    kept = tmp_path / "kept.landmarks.jsonl"
    LandmarkJournal(kept, LandmarkHeader(fps=30.0)).close()
    assert read_landmark_file(kept) == (LandmarkHeader(fps=30.0), [])


def test_a_file_that_appears_before_the_first_frame_is_not_replaced(tmp_path):
    path = tmp_path / "x.landmarks.jsonl"
    j = LandmarkJournal(path, LandmarkHeader(fps=30.0), keep_empty=False)
    path.write_bytes(OLD)                  # someone else's, since the journal found none
    with pytest.raises(FileExistsError):
        j.write(LandmarkFrame(0.0, SAMPLE[0].world, SAMPLE[0].image))
    j.close()
    assert path.read_bytes() == OLD


def test_a_path_that_cannot_be_written_is_refused_at_once_in_one_line(tmp_path):
    (tmp_path / "a_file").write_bytes(b"x")
    for path in (tmp_path / "a_file" / "x.landmarks.jsonl", tmp_path / "folder.landmarks.jsonl"):
        (tmp_path / "folder.landmarks.jsonl").mkdir(exist_ok=True)
        with pytest.raises(RecorderError) as e:
            _recorder(path)
        assert str(e.value).startswith(f"cannot record {path}: ") and "\n" not in str(e.value)
    assert _names(tmp_path) == ["a_file", "folder.landmarks.jsonl"]


def test_appending_to_an_empty_file_that_gets_no_frame_leaves_it(tmp_path):
    """An existing empty file (say, an earlier crash's) is not ours to remove."""
    path = tmp_path / "e.landmarks.jsonl"
    path.write_bytes(b"")
    rec = _recorder(path, append=True)
    rec.close()
    assert path.read_bytes() == b"" and not rec.written


# ---- readers of an empty file --------------------------------------------------------------------
def test_an_empty_landmark_file_is_one_line_and_exit_2(tmp_path):
    empty = tmp_path / "e.landmarks.jsonl"
    empty.write_bytes(b"")
    with pytest.raises(FormatError) as e:
        read_landmark_file(empty)
    assert str(e.value) == f"{empty}: empty file, expected a landmark file header"
    for args in (["run", "--source", str(empty), "--no-ws", "--no-vmc"], ["convert", str(empty), "-o", "e.pose.jsonl"]):
        p = subprocess.run(EXE + args, cwd=tmp_path, env=_env(), capture_output=True, text=True, timeout=60)
        lines = [line for line in p.stderr.splitlines() if line.strip()]
        assert p.returncode == 2 and len(lines) == 1 and "empty file" in lines[0], (args, p.stderr)
    assert _names(tmp_path) == ["e.landmarks.jsonl"]

"""``posebridge batch`` end to end: a folder of real clips through the process pool and Ray, the
manifest, re-runs, ``--force``, Ctrl+C; every output checked against ``posebridge convert``'s bytes.

The clips are cut here from the bundled recording (recordings/pose_squats.mp4, 5 fps, a person
squatting), plus MediaPipe's own landmarks of it (tests/fixtures/golden), a corrupt video and a
video of an empty grey room (no person). Needs the converted models (``./dev.sh test`` installs them).
"""
from __future__ import annotations

import json
import os
import pty
import re
import select
import signal
import subprocess
import sys
import time
from pathlib import Path

import cv2
import numpy as np
import pytest

from posebridge.cli import main as posebridge_main
from posebridge.inference import models

ROOT = Path(__file__).resolve().parents[1]
SQUATS = ROOT / "recordings" / "pose_squats.mp4"
ORACLE = Path(__file__).with_name("fixtures") / "golden" / "mediapipe-oracle" / "pose_squats.video.landmarks.jsonl"
FORMATS = "vrma,bvh,landmarks.jsonl"
SUFFIXES = (".vrma", ".bvh", ".landmarks.jsonl")
GOOD = {"clip_a.mp4": (0, 12), "clip_b.mp4": (20, 36), "moves/clip_c.mp4": (40, 50)}   # frame ranges


def _frames() -> list[np.ndarray]:
    cap = cv2.VideoCapture(str(SQUATS))
    out = []
    while True:
        ok, img = cap.read()
        if not ok:
            break
        out.append(img)
    cap.release()
    return out


def _write_video(path: Path, frames: list[np.ndarray], fps: float = 5.0) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    h, w = frames[0].shape[:2]
    vw = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*"mp4v"), fps, (w, h))
    assert vw.isOpened()
    for f in frames:
        vw.write(f)
    vw.release()


@pytest.fixture(scope="module")
def library(tmp_path_factory) -> Path:
    """Six inputs: three clips with a person, a landmark file, a corrupt video, an empty room."""
    try:
        models.ensure_models()
    except models.ModelsUnavailable as exc:   # CI installs them: a failure, not a skip
        pytest.fail(f"{exc} (./dev.sh test runs `posebridge models install` first)")
    root = tmp_path_factory.mktemp("library")
    frames = _frames()
    assert len(frames) == 65
    for name, (a, b) in GOOD.items():
        _write_video(root / name, frames[a:b])
    (root / "squats.landmarks.jsonl").write_bytes(ORACLE.read_bytes())
    whole = root / "clip_a.mp4"
    (root / "broken.mp4").write_bytes(whole.read_bytes()[:3000])          # cut short: no index, no frames
    _write_video(root / "empty_room.mp4", [np.full_like(frames[0], 128)] * 6)
    (root / "notes.md").write_text("not an input: ignored in a folder\n")
    return root


def batch(*args: str, timeout: float = 300) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "posebridge.cli", "batch", *args], capture_output=True, text=True,
                          cwd=ROOT, timeout=timeout)


def manifest(outdir: Path) -> list[dict]:
    return [json.loads(line) for line in (outdir / "batch.jsonl").read_text().splitlines()]


def stems(root: Path) -> dict[str, str]:
    """Input path -> its outputs' stem under OUTDIR, for the inputs that convert."""
    good = {str((root / n).resolve()): n[: -len(".mp4")] for n in GOOD}
    good[str((root / "squats.landmarks.jsonl").resolve())] = "squats"
    return good


@pytest.fixture(scope="module")
def convert_outputs(library, tmp_path_factory) -> Path:
    """What ``posebridge convert`` writes for each good input and format (in this process)."""
    ref = tmp_path_factory.mktemp("convert")
    for inp, stem in stems(library).items():
        for suffix in SUFFIXES:
            out = ref / (stem + suffix)
            out.parent.mkdir(parents=True, exist_ok=True)
            assert posebridge_main(["convert", inp, "-o", str(out)]) == 0
    return ref


def assert_outputs_equal_convert(outdir: Path, ref: Path, inputs: dict[str, str]) -> None:
    for stem in inputs.values():
        for suffix in SUFFIXES:
            got, want = outdir / (stem + suffix), ref / (stem + suffix)
            assert got.read_bytes() == want.read_bytes(), f"{got} differs from convert's {want}"


def assert_no_temporaries(outdir: Path) -> None:
    left = [p for p in outdir.rglob(".*") if p.is_file()]
    assert not left, left


def check_first_run(library: Path, outdir: Path, proc: subprocess.CompletedProcess, ref: Path) -> None:
    assert proc.returncode == 1, proc.stderr            # some inputs failed: 1, and the batch went on
    assert "Traceback" not in proc.stderr
    good = stems(library)
    entries = manifest(outdir)
    assert len(entries) == 6                              # one line per input
    by_path = {e["path"]: e for e in entries}
    assert {p for p, e in by_path.items() if e["status"] == "done"} == set(good)
    failed = {Path(p).name: e for p, e in by_path.items() if e["status"] == "failed"}
    assert set(failed) == {"broken.mp4", "empty_room.mp4"}
    assert "no person" in failed["empty_room.mp4"]["error"]
    assert failed["broken.mp4"]["error"] and failed["broken.mp4"]["outputs"] == []
    for name in failed:                                   # one console line each
        assert sum(name in ln for ln in proc.stderr.splitlines() if ln.startswith("posebridge: failed:")) == 1
    # Frames and clip lengths as the sources have them (5 fps).
    for path, stem in good.items():
        e = by_path[path]
        n = 65 if stem == "squats" else dict((k[:-4], b - a) for k, (a, b) in GOOD.items())[stem]
        assert e["frames"] == n and e["video_seconds"] == pytest.approx(n / 5.0, abs=1e-3)
        assert sorted(e["outputs"]) == sorted(stem + s for s in SUFFIXES) and e["error"] is None
    assert "4 converted, 0 skipped, 2 failed" in proc.stderr
    assert_outputs_equal_convert(outdir, ref, good)
    assert_no_temporaries(outdir)
    assert not (outdir / "notes.md").exists() and not list(outdir.glob("broken*")) and not list(outdir.glob("empty_room*"))


def test_pool_converts_reports_resumes_and_forces(library, convert_outputs, tmp_path):
    out = tmp_path / "out"
    proc = batch(str(library), "-o", str(out), "--to", FORMATS, "--workers", "2")
    check_first_run(library, out, proc, convert_outputs)
    stamps = {p: p.stat().st_mtime_ns for p in out.rglob("*") if p.is_file() and p.name != "batch.jsonl"}

    # A re-run skips every done input (their outputs untouched) and tries the failed ones again.
    again = batch(str(library), "-o", str(out), "--to", FORMATS, "--workers", "2")
    assert again.returncode == 1 and "0 converted, 4 skipped, 2 failed" in again.stderr, again.stderr
    assert {p: p.stat().st_mtime_ns for p in stamps} == stamps
    assert [e["status"] for e in manifest(out)[6:]] == ["failed", "failed"]

    # An input edited since is converted again; --force redoes them all.
    clip = library / "clip_a.mp4"
    os.utime(clip, None)
    os.utime(out / "clip_a.vrma", (time.time() - 60, time.time() - 60))
    edited = batch(str(library), "-o", str(out), "--to", FORMATS, "--workers", "2")
    assert "1 converted, 3 skipped, 2 failed" in edited.stderr, edited.stderr
    forced = batch(str(library), "-o", str(out), "--to", FORMATS, "--workers", "2", "--force")
    assert "4 converted, 0 skipped, 2 failed" in forced.stderr, forced.stderr
    assert all(p.stat().st_mtime_ns > stamps[p] for p in stamps)
    assert_outputs_equal_convert(out, convert_outputs, stems(library))

    # Other options are other outputs: the manifest's entries no longer count as done.
    mirrored = batch(str(library / "squats.landmarks.jsonl"), "-o", str(out), "--to", "vrma", "--mirror")
    assert mirrored.returncode == 0 and "1 converted" in mirrored.stderr, mirrored.stderr


def test_ray_local_cluster_gives_the_same(library, convert_outputs, tmp_path):
    pytest.importorskip("ray", reason="Ray is not installed here (pip install 'posebridge[ray]'); "
                                      "./dev.sh test installs it")
    out = tmp_path / "ray"
    proc = batch(str(library), "-o", str(out), "--to", FORMATS, "--ray", "--workers", "2")
    check_first_run(library, out, proc, convert_outputs)
    workers = {e["worker"] for e in manifest(out) if e["status"] == "done"}
    assert workers and all(w and ":" in w for w in workers)
    again = batch(str(library), "-o", str(out), "--to", FORMATS, "--ray", "--workers", "2")
    assert "0 converted, 4 skipped, 2 failed" in again.stderr, again.stderr


@pytest.mark.parametrize("runner", [[], ["--ray"]], ids=["pool", "ray"])
def test_ctrl_c_keeps_finished_files_and_lists_the_rest(library, tmp_path, runner):
    if runner:
        pytest.importorskip("ray", reason="Ray is not installed here (pip install 'posebridge[ray]'); "
                                          "./dev.sh test installs it")
    src = tmp_path / "long"
    frames = _frames()
    for i in range(4):
        _write_video(src / f"take{i}.mp4", frames[i: i + 40])
    out = tmp_path / "out"
    cmd = [sys.executable, "-m", "posebridge.cli", "batch", str(src), "-o", str(out), "--to", "vrma,bvh",
           "--workers", "1", *runner]
    # On a terminal (a pseudo-terminal here): Ctrl+C once the progress line says one file is done.
    master, slave = pty.openpty()
    proc = subprocess.Popen(cmd, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=slave)
    os.close(slave)
    drawn, deadline = b"", time.monotonic() + 120
    while time.monotonic() < deadline and b"batch 1/4 files" not in drawn:
        if select.select([master], [], [], 0.1)[0]:
            try:
                drawn += os.read(master, 4096)
            except OSError:
                break
    proc.send_signal(signal.SIGINT)
    proc.wait(timeout=60)
    while select.select([master], [], [], 0.2)[0]:
        try:
            chunk = os.read(master, 4096)
        except OSError:
            break
        if not chunk:
            break
        drawn += chunk
    os.close(master)
    err = drawn.decode()
    # The line: files done of the total, frames of the known total, frames per second over all workers.
    assert re.search(r"batch 1/4 files, 40/160 frames \(25%\), [0-9.]+ fps", err), err
    assert proc.returncode == 130, err
    assert "Traceback" not in err and "interrupted" in err
    entries = manifest(out)
    assert len(entries) == 4 and {e["path"] for e in entries} == {str(p.resolve()) for p in src.glob("*.mp4")}
    done = [e for e in entries if e["status"] == "done"]
    stopped = [e for e in entries if e["status"] == "interrupted"]
    assert done and stopped and len(done) + len(stopped) == 4
    for e in done:
        for o in e["outputs"]:
            assert (out / o).stat().st_size > 0
    assert_no_temporaries(out)

    # Run again: the rest is converted, the finished files are not touched, and all equal convert's.
    kept = {o: (out / o).stat().st_mtime_ns for e in done for o in e["outputs"]}
    rerun = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert rerun.returncode == 0 and f"{len(stopped)} converted, {len(done)} skipped" in rerun.stderr, rerun.stderr
    assert {o: (out / o).stat().st_mtime_ns for o in kept} == kept
    for p in src.glob("*.mp4"):
        ref = tmp_path / f"ref_{p.stem}.vrma"
        assert posebridge_main(["convert", str(p), "-o", str(ref)]) == 0
        assert (out / f"{p.stem}.vrma").read_bytes() == ref.read_bytes()


def test_inputs_are_found_named_and_ordered_longest_first(library, tmp_path):
    from posebridge.batch_inputs import discover, longest_first
    items = longest_first(discover([str(library)], library / "out"))
    # Videos by the container's frame count, the one whose count is unknown (corrupt) after them,
    # then the landmark file; notes.md is no input.
    assert [(it.stem, it.frames) for it in items] == [
        ("clip_b", 16), ("clip_a", 12), ("moves/clip_c", 10), ("empty_room", 6), ("broken", None), ("squats", None)]
    assert items[2].outputs(tmp_path, ["vrma", "pose.jsonl"]) == [
        str(tmp_path.resolve() / "moves" / "clip_c.vrma"), str(tmp_path.resolve() / "moves" / "clip_c.pose.jsonl")]


def test_user_errors_are_one_line(library, tmp_path):
    for args, expect in [
        ([str(tmp_path / "nope"), "-o", str(tmp_path / "o")], "no such file"),
        ([str(library), "-o", str(tmp_path / "o"), "--to", "gif"], "--to"),
        ([str(library / "notes.md"), "-o", str(tmp_path / "o")], "not a video"),
        ([str(library), "-o", str(tmp_path / "o"), "--workers", "0"], "--workers"),
    ]:
        proc = batch(*args)
        lines = [ln for ln in proc.stderr.splitlines() if ln.strip()]
        assert proc.returncode == 2 and len(lines) == 1 and expect in lines[0], proc.stderr


def test_a_list_file_and_an_output_no_batch_wrote(library, tmp_path):
    listing = tmp_path / "inputs.txt"
    listing.write_text(f"# two inputs\n{library / 'squats.landmarks.jsonl'}\n\n{library / 'broken.mp4'}\n")
    out = tmp_path / "out"
    out.mkdir()
    (out / "squats.bvh").write_text("the user's own file")
    proc = batch(str(listing), "-o", str(out), "--to", "bvh")
    assert proc.returncode == 1 and "--overwrite" in proc.stderr, proc.stderr
    assert (out / "squats.bvh").read_text() == "the user's own file"
    proc = batch(str(listing), "-o", str(out), "--to", "bvh", "--overwrite")
    assert "1 converted" in proc.stderr and (out / "squats.bvh").read_text().startswith("HIERARCHY")


def test_batch_takes_every_conversion_option_of_convert(capsys):
    import argparse
    from posebridge.batch import add_batch_arguments
    from posebridge.convert import add_convert_arguments
    conv, bat = argparse.ArgumentParser(), argparse.ArgumentParser()
    add_convert_arguments(conv)
    add_batch_arguments(bat)
    flags = lambda p: {s for a in p._actions for s in a.option_strings}
    assert flags(conv) - {"-o", "--output"} <= flags(bat)
    assert {"--to", "--workers", "--ray", "--force", "--outdir"} <= flags(bat)


def test_bench_batch_runs_on_the_bundled_clip():
    proc = subprocess.run([sys.executable, "-m", "posebridge.cli", "bench", "batch", "--clips", "2", "--clip-frames", "6", "--workers", "2",
                           "--no-ray"], capture_output=True, text=True, cwd=ROOT, timeout=300)
    assert proc.returncode == 0, proc.stderr
    assert "pool x1 " in proc.stdout and "pool x2 / pool x1 = " in proc.stdout and "bench inference" in proc.stdout


def test_ray_missing_is_one_line_naming_the_extra(library, tmp_path):
    # A `ray` that fails to import, first on the path: as where Ray is not installed.
    fake = tmp_path / "no_ray" / "ray"
    fake.mkdir(parents=True)
    (fake / "__init__.py").write_text("raise ImportError(\"No module named 'ray'\")\n")
    env = {**os.environ, "PYTHONPATH": f"{fake.parent}{os.pathsep}{os.environ.get('PYTHONPATH', '')}"}
    proc = subprocess.run([sys.executable, "-m", "posebridge.cli", "batch", str(library), "-o", str(tmp_path / "o"),
                           "--ray"], capture_output=True, text=True, cwd=ROOT, env=env, timeout=120)
    lines = [ln for ln in proc.stderr.splitlines() if ln.strip()]
    assert proc.returncode == 2 and len(lines) == 1 and "pip install 'posebridge[ray]'" in lines[0], proc.stderr
    assert not (tmp_path / "o" / "batch.jsonl").exists()


def test_outdir_inside_the_input_folder_is_not_taken_for_input(tmp_path):
    lib = tmp_path / "lib"
    lib.mkdir()
    (lib / "squats.landmarks.jsonl").write_bytes(ORACLE.read_bytes())
    for _ in range(2):   # the second run must neither convert squats.pose.jsonl nor call it a clash
        proc = batch(str(lib), "-o", str(lib), "--to", "pose.jsonl")
    assert proc.returncode == 0 and "0 converted, 1 skipped, 0 failed" in proc.stderr, proc.stderr
    assert sorted(p.name for p in lib.iterdir()) == ["batch.jsonl", "squats.landmarks.jsonl", "squats.pose.jsonl"]

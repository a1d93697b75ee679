"""What ``run`` and ``convert`` do with a user's files and terminal, as users run them (subprocesses,
VMC received on loopback, real signals):

- record → replay: recordings of a video (real inference on the bundled squats clip) and of a
  camera (a fake device in the subprocess) carry no header fps; they replay at the rate their
  timestamps show;
- no silent overwrites: an output that is an input, or that exists, is refused with one line and
  the files stay byte-identical; ``--overwrite`` replaces, ``--append`` adds to journals;
- progress on a terminal only (a pty), one line in logs; Ctrl+C leaves nothing under the output
  name and exits 130;
- messages: port out of range, the flags that lift the remote-WebSocket refusal, the choices in
  ``--help``, exit 2 for user errors, an explicit camera that cannot open.
"""
from __future__ import annotations

import os
import pty
import re
import select
import shutil
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import numpy as np
import pytest

from posebridge.avatars import DEFAULT_AVATAR
from posebridge.sources import SAMPLE_RECORDING, LandmarkReplay
from posebridge.core.bones import UNITY_NAME
from posebridge.core.skeleton import default_skeleton
from posebridge.protocols.landmarks_file import LandmarkHeader, LandmarkJournal, ReadReport, read_landmark_file
from posebridge.protocols.pose_file import read_pose_file
from test_run import Receiver as _RunReceiver

ROOT = Path(__file__).resolve().parents[1]
SQUATS_VIDEO = ROOT / "recordings" / "pose_squats.mp4"      # ships with the repository (recordings/NOTICE)
EXE = [sys.executable, "-m", "posebridge.cli"]
SAMPLE = read_landmark_file(SAMPLE_RECORDING)[1]


def _env() -> dict:
    env = dict(os.environ)
    env["PYTHONPATH"] = str(ROOT) + os.pathsep + env.get("PYTHONPATH", "")
    return env


def _posebridge(*args: str, cwd: Path, exe: list[str] = EXE, timeout: float = 120) -> subprocess.CompletedProcess:
    return subprocess.run([*exe, *args], cwd=cwd, env=_env(), capture_output=True, text=True, timeout=timeout)


def _one_error_line(p: subprocess.CompletedProcess) -> str:
    """A user error: exit 2, one line on stderr, no traceback."""
    lines = [ln for ln in p.stderr.splitlines() if ln.strip()]
    assert p.returncode == 2 and len(lines) == 1 and "Traceback" not in p.stderr, (p.returncode, p.stderr)
    return lines[0]


class Receiver(_RunReceiver):
    """test_run's loopback OSC receiver, counting VMC frames and bone names."""

    def close(self):
        time.sleep(0.2)   # the last datagrams of a run that just exited
        super().close()

    def frames(self) -> int:
        return sum(1 for _, m in self.messages if m.address == "/VMC/Ext/T")

    def bones(self) -> set[str]:
        return {m.params[0] for _, m in self.messages if m.address == "/VMC/Ext/Bone/Pos"}


def _median_fps(t) -> float:
    """The rate a file's timestamps show, computed here with numpy (the oracle for the replay)."""
    d = np.diff(np.asarray(t))
    return 1.0 / float(np.median(d[d > 0]))


def _replay(path: Path, tmp_path: Path) -> tuple[subprocess.CompletedProcess, Receiver]:
    rx = Receiver()
    try:
        p = _posebridge("run", "--source", str(path), "--speed", "4", "--no-ws", "--vmc", f"127.0.0.1:{rx.port}",
                        "--log-interval", "0", cwd=tmp_path)
    finally:
        rx.close()
    return p, rx


def _banner_fps(stdout: str) -> float:
    line = next(ln for ln in stdout.splitlines() if ln.strip().startswith("source"))
    return float(line.split(" frames at ")[1].split(" fps")[0])


# ---------------------------------------------------------------------------------------------------
# Record, then replay
# ---------------------------------------------------------------------------------------------------

def test_fps_of_a_file_without_a_header_rate_comes_from_its_timestamps(tmp_path):
    """25 fps with gaps (dropped frames) and one repeated time: the median interval, 1/25 s."""
    t = [i / 25 for i in range(40) if i % 7 != 3]
    t.insert(10, t[9])
    path = tmp_path / "gaps.landmarks.jsonl"
    with LandmarkJournal(path, LandmarkHeader(source="camera:0")) as j:     # no fps, as run records a camera
        for k, ti in enumerate(t):
            j.write(type(SAMPLE[0])(ti, SAMPLE[k % len(SAMPLE)].world))
    replay = LandmarkReplay(path)
    replay.load()
    assert replay.fps == pytest.approx(25.0, abs=0.01)
    assert replay.duration == pytest.approx(t[-1] - t[0] + 1 / 25, abs=1e-6)


def test_a_recording_of_a_video_replays(tmp_path):
    """Real inference on the squats clip (5 fps, from its container) into a journal, then that
    journal replayed to VMC: the banner states the clip's rate, every bone arrives."""
    import cv2
    cap = cv2.VideoCapture(str(SQUATS_VIDEO))
    native_fps = cap.get(cv2.CAP_PROP_FPS)
    cap.release()
    rx = Receiver()
    try:
        rec = _posebridge("run", "--source", str(SQUATS_VIDEO), "--speed", "4", "--no-ws", "--vmc",
                          f"127.0.0.1:{rx.port}", "--record", "v.landmarks.jsonl", "--log-interval", "0", cwd=tmp_path)
    finally:
        rx.close()
    assert rec.returncode == 0, rec.stderr
    rep = ReadReport()
    header, frames = read_landmark_file(tmp_path / "v.landmarks.jsonl", rep)
    assert not rep.skipped and len(frames) >= 20
    assert header.fps is None or header.fps == pytest.approx(native_fps)
    p, rx = _replay(tmp_path / "v.landmarks.jsonl", tmp_path)
    assert p.returncode == 0 and "Traceback" not in p.stderr, p.stderr
    assert _banner_fps(p.stdout) == pytest.approx(native_fps, abs=0.01)
    assert f"{len(frames)} frames" in p.stdout
    assert 0.9 * len(frames) <= rx.frames() <= len(frames)
    assert {UNITY_NAME[n] for n in default_skeleton().names} <= rx.bones()


#: Runs ``posebridge`` with a fake camera: ``camera:N`` delivers 30 images a second, each carrying
#: its frame number in its pixels; the fake estimator maps it to that frame of the bundled sample.
FAKE_CAMERA = textwrap.dedent("""
    import sys, time
    import numpy as np
    import posebridge.inference.sources as isrc
    import posebridge.sources as bsrc
    from posebridge.core.landmarks import LandmarkFrame
    from posebridge.protocols.landmarks_file import read_landmark_file

    SAMPLE = read_landmark_file(bsrc.SAMPLE_RECORDING)[1]
    real_open = isrc.open_frame_source

    def fake_open(spec, fps=None):
        if not spec.startswith("camera:"):
            return real_open(spec, fps)
        def frames():
            t0 = time.monotonic()
            for i in range(100000):
                time.sleep(max(0.0, t0 + i / 30 - time.monotonic()))
                yield time.monotonic() - t0, np.full((4, 4, 3), i % len(SAMPLE), np.uint8)
        return frames()

    class FakeEstimator:
        def process(self, image, t):
            f = SAMPLE[int(image[0, 0, 0])]
            return LandmarkFrame(t, f.world, f.image)
        def close(self):
            pass

    isrc.open_frame_source = fake_open
    bsrc.load_estimator = lambda *a, **k: FakeEstimator()          # run
    import posebridge.inference
    posebridge.inference.PoseEstimator = lambda **kw: FakeEstimator()  # convert
    from posebridge.cli import main
    sys.exit(main(sys.argv[1:]))
""")


def test_a_recording_of_a_camera_replays(tmp_path):
    """A camera recording's t is the wall clock: no header rate, jittered intervals. Its replay
    runs at the median rate of its own timestamps and sends every frame."""
    fake = tmp_path / "fake_camera.py"
    fake.write_text(FAKE_CAMERA)
    rx = Receiver()
    try:
        rec = _posebridge("run", "--source", "camera:0", "--duration", "2.5", "--no-ws", "--vmc",
                          f"127.0.0.1:{rx.port}", "--record", "c.landmarks.jsonl", "--record", "c.pose.jsonl",
                          "--log-interval", "0", cwd=tmp_path, exe=[sys.executable, str(fake)])
    finally:
        rx.close()
    assert rec.returncode == 0, rec.stderr
    rep = ReadReport()
    header, frames = read_landmark_file(tmp_path / "c.landmarks.jsonl", rep)
    assert not rep.skipped and len(frames) >= 20 and header.fps is None
    # What the camera saw: each recorded frame is one of the sample's, as the fake estimator gave it.
    for f in frames:
        assert min(np.abs(f.world - s.world).max() for s in SAMPLE) < 2e-6
    p, rx = _replay(tmp_path / "c.landmarks.jsonl", tmp_path)
    assert p.returncode == 0 and "Traceback" not in p.stderr, p.stderr
    assert _banner_fps(p.stdout) == pytest.approx(_median_fps([f.t for f in frames]), abs=0.01)
    assert 0.9 * len(frames) <= rx.frames() <= len(frames)
    _, poses = read_pose_file(tmp_path / "c.pose.jsonl")
    assert len(poses) == len(frames)


def test_an_explicit_camera_that_cannot_open_ends_with_one_clear_error(tmp_path):
    """camera:97 (no such device) is retried, then the run ends: exit 2, the reason on the last
    line. Meanwhile the outputs were kept alive with untracked frames, as for any camera."""
    rx = Receiver()
    try:
        p = _posebridge("run", "--source", "camera:97", "--no-ws", "--vmc", f"127.0.0.1:{rx.port}",
                        "--log-interval", "0", cwd=tmp_path, timeout=60)
    finally:
        rx.close()
    err = [ln for ln in p.stderr.splitlines() if ln.strip()]
    assert p.returncode == 2 and "Traceback" not in p.stderr, p.stderr
    assert "camera:97" in err[-1] and ("gave up" in err[-1] or "inference" in err[-1]), err
    if "gave up" in err[-1]:
        assert rx.frames() > 0


# ---------------------------------------------------------------------------------------------------
# No silent overwrites
# ---------------------------------------------------------------------------------------------------

@pytest.fixture
def files(tmp_path):
    """An avatar, a landmark journal of 65 frames and a pose file, as a user's folder holds them."""
    shutil.copy(DEFAULT_AVATAR, tmp_path / "robot.vrm")
    lines = SAMPLE_RECORDING.read_text().splitlines()
    (tmp_path / "existing.landmarks.jsonl").write_text("\n".join(lines[:66]) + "\n")
    (tmp_path / "old.pose.jsonl").write_text('{"format":"posebridge.pose","version":1}\n')
    (tmp_path / "old.vrma").write_bytes(b"an earlier animation")
    (tmp_path / "c.toml").write_text("mirror = true\n")
    return tmp_path


@pytest.mark.parametrize("args, needle", [
    (["convert", "{SAMPLE}", "-o", "robot.vrm", "--avatar", "robot.vrm"], "is the --avatar file"),
    (["convert", "{SAMPLE}", "-o", "robot.vrm", "--avatar", "robot.vrm", "--overwrite"], "is the --avatar file"),
    (["convert", "{SAMPLE}", "-o", "same.vrm", "--avatar", "robot.vrm", "--overwrite"], "is the --avatar file"),
    (["convert", "existing.landmarks.jsonl", "-o", "./existing.landmarks.jsonl", "--overwrite"], "is the INPUT file"),
    (["convert", "{SAMPLE}", "-o", "old.vrma"], "--overwrite"),
    (["convert", "{SAMPLE}", "-o", "old.pose.jsonl"], "exists: give --overwrite"),
    (["run", "--avatar", "robot.vrm", "--record", "robot.vrm"], "is the --avatar file"),
    (["run", "--avatar", "robot.vrm", "--record", "robot.vrm", "--overwrite"], "is the --avatar file"),
    (["run", "--record", "existing.landmarks.jsonl"], "--append"),
    (["run", "--record", "old.pose.jsonl"], "--append"),
    (["run", "--record", "old.vrma"], "--overwrite"),
    (["run", "--record", "old.vrma", "--append"], "--append adds only"),
    (["run", "--record", "new.pose.jsonl", "--append", "--overwrite"], "give one of them"),
    (["run", "--source", "existing.landmarks.jsonl", "--record", "existing.landmarks.jsonl", "--overwrite"],
     "is the --source file"),
    (["run", "--source", "existing.landmarks.jsonl", "--record", "existing.landmarks.jsonl", "--append"],
     "is the --source file"),
])
def test_outputs_that_would_destroy_a_file_are_refused(files, args, needle):
    os.link(files / "robot.vrm", files / "same.vrm")          # the same file under another name
    before = {p.name: p.read_bytes() for p in files.iterdir()}
    args = [a.replace("{SAMPLE}", str(SAMPLE_RECORDING)) for a in args]
    if args[0] == "run":
        args += ["--no-ws", "--no-vmc", "--duration", "1"] + ([] if "--source" in args else ["--source", str(SAMPLE_RECORDING)])
    line = _one_error_line(_posebridge(*args, cwd=files))
    assert needle in line
    assert {p.name: p.read_bytes() for p in files.iterdir()} == before


def test_a_config_file_is_an_input(files):
    """--config names are inputs too (a .pose.jsonl config is odd, but it must survive)."""
    cfg = files / "settings.pose.jsonl"
    cfg.write_text("mirror = true\n")
    line = _one_error_line(_posebridge("run", "--config", str(cfg), "--source", str(SAMPLE_RECORDING), "--no-ws",
                                       "--no-vmc", "--record", "settings.pose.jsonl", "--overwrite", cwd=files))
    assert "is the --config file" in line and cfg.read_text() == "mirror = true\n"


def test_overwrite_replaces_the_file(files):
    p = _posebridge("convert", str(SAMPLE_RECORDING), "-o", "old.vrma", "--overwrite", cwd=files)
    assert p.returncode == 0, p.stderr
    from posebridge.protocols.glb import read_glb
    assert "VRMC_vrm_animation" in read_glb(files / "old.vrma").json["extensions"]
    p = _posebridge("run", "--source", str(SAMPLE_RECORDING), "--duration", "1", "--no-ws", "--no-vmc",
                    "--record", "existing.landmarks.jsonl", "--overwrite", cwd=files)
    assert p.returncode == 0, p.stderr
    _, frames = read_landmark_file(files / "existing.landmarks.jsonl")
    assert frames[0].t == SAMPLE[0].t and len(frames) < 65
    assert not [p.name for p in files.iterdir() if p.name.startswith(".")]   # no temporary file left


def test_append_continues_a_runs_journals(files):
    """Two runs into the same journals: the second run's frames follow the first's, one frame
    interval (the source's 1/30 s) after its last, and hold the sample again from its start."""
    run = ["run", "--source", str(SAMPLE_RECORDING), "--duration", "1", "--no-ws", "--no-vmc",
           "--record", "a.landmarks.jsonl", "--record", "a.pose.jsonl", "--log-interval", "0"]
    assert _posebridge(*run, cwd=files).returncode == 0
    _, first = read_landmark_file(files / "a.landmarks.jsonl")
    _, first_poses = read_pose_file(files / "a.pose.jsonl")
    p = _posebridge(*run, "--append", cwd=files)
    assert p.returncode == 0, p.stderr
    assert "appended to" in p.stdout
    rep = ReadReport()
    header, frames = read_landmark_file(files / "a.landmarks.jsonl", rep)
    assert not rep.skipped and not rep.truncated_tail and header.fps == 30.0
    assert len(files.joinpath("a.landmarks.jsonl").read_text().split('"format"')) == 2   # one header
    n = len(first)
    assert len(frames) > n + 10
    assert frames[n].t == pytest.approx(first[-1].t + 1 / 30, abs=2e-6)
    assert np.allclose(np.diff([f.t for f in frames]), 1 / 30, atol=3e-6)
    for i, f in enumerate(frames[n:]):
        assert np.allclose(f.world, SAMPLE[i].world, atol=2e-6)
    rep = ReadReport()
    _, poses = read_pose_file(files / "a.pose.jsonl", rep)
    assert not rep.skipped and len(poses) == len(frames)
    assert [q.t for q in poses] == pytest.approx([f.t for f in frames], abs=1e-6)
    # The appended poses are the second run's: a fresh solver on the same frames solves them alike.
    assert np.allclose(poses[n].rotations, first_poses[0].rotations, atol=1e-6)


def test_append_after_a_crash_cuts_the_half_written_line(tmp_path):
    """kill -9 mid-line leaves an unterminated last line; appending cuts it (no reader reads it)
    instead of gluing the next frame onto it: the file then reads with nothing skipped."""
    path = tmp_path / "crashed.landmarks.jsonl"
    with LandmarkJournal(path, LandmarkHeader(fps=30.0)) as j:
        for f in SAMPLE[:10]:
            j.write(f)
    data = path.read_bytes()
    path.write_bytes(data[:-700])                           # the 10th frame, half written
    with LandmarkJournal(path, LandmarkHeader(fps=30.0), append=True) as j:
        assert j.appended_to.last["t"] == pytest.approx(SAMPLE[8].t)
        for f in SAMPLE[:3]:
            j.write(type(f)(SAMPLE[8].t + (1 + f.t * 30) / 30, f.world, f.image))
    rep = ReadReport()
    _, frames = read_landmark_file(path, rep)
    assert not rep.skipped and not rep.truncated_tail
    assert len(frames) == 12 and frames[9].t == pytest.approx(SAMPLE[9].t, abs=2e-6)


def test_append_to_a_journal_of_another_avatar_is_refused(files):
    p = _posebridge("run", "--source", str(SAMPLE_RECORDING), "--duration", "1", "--no-ws", "--no-vmc",
                    "--record", "b.pose.jsonl", cwd=files)
    assert p.returncode == 0, p.stderr
    before = (files / "b.pose.jsonl").read_bytes()
    line = _one_error_line(_posebridge("run", "--source", str(SAMPLE_RECORDING), "--duration", "1", "--no-ws",
                                       "--no-vmc", "--avatar", "robot.vrm", "--record", "b.pose.jsonl", "--append",
                                       cwd=files))
    assert "cannot append" in line and "avatar" in line
    assert (files / "b.pose.jsonl").read_bytes() == before


# ---------------------------------------------------------------------------------------------------
# Progress and Ctrl+C
# ---------------------------------------------------------------------------------------------------

def _noise_video(path: Path, frames: int) -> None:
    """A video without a person (inference runs the detector on every frame: slow enough to watch)."""
    import cv2
    w = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*"MJPG"), 30, (96, 64))
    rng = np.random.default_rng(0)
    for _ in range(frames):
        w.write(rng.integers(0, 255, (64, 96, 3), dtype=np.uint8))
    w.release()


def _on_a_terminal(args: list[str], cwd: Path, interrupt_after: str | None, timeout: float = 120,
                   exe: list[str] = EXE) -> tuple[int, str]:
    """Run with stderr on a pseudo-terminal; SIGINT once the regular expression ``interrupt_after``
    matches what has been drawn. Returns the exit status and everything written to the terminal."""
    master, slave = pty.openpty()
    p = subprocess.Popen([*exe, *args], cwd=cwd, env=_env(), stdout=subprocess.DEVNULL, stderr=slave)
    os.close(slave)
    out, sent, deadline = b"", False, time.monotonic() + timeout
    try:
        while time.monotonic() < deadline:
            ready, _, _ = select.select([master], [], [], 0.1)
            if ready:
                try:
                    chunk = os.read(master, 4096)
                except OSError:          # the child closed the terminal
                    break
                if not chunk:
                    break
                out += chunk
            if interrupt_after and not sent and re.search(interrupt_after.encode(), out):
                p.send_signal(signal.SIGINT)
                sent = True
            if not ready and p.poll() is not None:
                break
        return p.wait(timeout=30), out.decode()
    finally:
        if p.poll() is None:
            p.kill()
        os.close(master)


@pytest.mark.parametrize("output", ["x.vrma", "x.landmarks.jsonl"])
def test_progress_on_a_terminal_and_ctrl_c_keeps_nothing(tmp_path, output):
    video = tmp_path / "long.avi"
    _noise_video(video, 3000)
    code, screen = _on_a_terminal(["convert", str(video), "-o", output], tmp_path, interrupt_after=" left")
    assert code == 130, screen
    bar = [s for s in screen.split("\r") if "frames" in s and " left" in s]
    assert bar and "inference" in bar[0] and "/3000 frames" in bar[0] and "fps" in bar[0]
    last = screen.strip().split("\r")[-1].replace("\x1b[K", "").strip()
    assert last.startswith("posebridge: interrupted after ") and "of 3000 frames" in last
    assert f"{output} was not created" in last
    assert sorted(p.name for p in tmp_path.iterdir()) == ["long.avi"]


@pytest.mark.parametrize("output", ["cam.landmarks.jsonl", "cam.pose.jsonl"])
def test_ctrl_c_ends_a_camera_capture_and_keeps_it(tmp_path, output):
    """A camera has no end: Ctrl+C is how its conversion stops, and what was captured is written."""
    fake = tmp_path / "fake_camera.py"
    fake.write_text(FAKE_CAMERA)
    code, screen = _on_a_terminal(["convert", "camera:0", "-o", output], tmp_path,
                                  interrupt_after=r"inference ([3-9]\d|\d{3,}) frames", exe=[sys.executable, str(fake)])
    assert code == 0, screen
    last = screen.strip().split("\r")[-1].replace("\x1b[K", "").strip()
    assert last.startswith(f"posebridge: wrote {output} (")
    if output.endswith(".landmarks.jsonl"):
        rep = ReadReport()
        header, frames = read_landmark_file(tmp_path / output, rep)
        assert not rep.skipped and not rep.truncated_tail and header.source == "camera:0"
        assert len(frames) >= 30
        for f in frames:
            assert min(np.abs(f.world - s.world).max() for s in SAMPLE) < 2e-6
    else:
        _, poses = read_pose_file(tmp_path / output)
        assert len(poses) >= 30


def test_ctrl_c_with_overwrite_leaves_the_old_output_as_it_was(tmp_path):
    video = tmp_path / "long.avi"
    _noise_video(video, 3000)
    (tmp_path / "x.bvh").write_bytes(b"the old one")
    code, screen = _on_a_terminal(["convert", str(video), "-o", "x.bvh", "--overwrite"], tmp_path,
                                  interrupt_after=" left")
    assert code == 130 and "x.bvh is as it was" in screen, screen
    assert sorted(p.name for p in tmp_path.iterdir()) == ["long.avi", "x.bvh"]
    assert (tmp_path / "x.bvh").read_bytes() == b"the old one"


@pytest.mark.parametrize("output", ["s.pose.jsonl", "s.landmarks.jsonl"])
def test_a_log_gets_one_line_at_the_end(tmp_path, output):
    """stderr not a terminal: no progress lines (no \\r), one line when done."""
    p = _posebridge("convert", str(SQUATS_VIDEO), "-o", output, cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    assert "\r" not in p.stderr and len(p.stderr.splitlines()) == 1, p.stderr
    assert p.stderr.startswith(f"posebridge: wrote {output} (65 frames")
    if output.endswith(".landmarks.jsonl"):
        header, frames = read_landmark_file(tmp_path / output)
        assert header.fps == 5.0 and len(frames) == 65


def test_progress_line_itself():
    """Frames, rate and time left from a clock the test sets; nothing in the first second."""
    import io

    class Clock:
        now = 0.0

        def __call__(self):
            return self.now

    from posebridge.progress import Progress
    clock, screen = Clock(), io.StringIO()
    bar = Progress(screen, tty=True, clock=clock)
    bar.stage("inference", total=900, counting=True)
    clock.now = 0.5
    bar.step(15)
    assert screen.getvalue() == ""                         # under a second: nothing drawn
    clock.now = 4.0
    bar.step(105)                                          # 120 frames in 4 s: 30 fps, 780 to go: 26 s
    assert screen.getvalue().endswith("\rposebridge: inference 120/900 frames (13%), 30.0 fps, 0:26 left\x1b[K")
    assert bar.where() == "after 120 of 900 frames"
    bar.stage("solving 900 frames")
    assert bar.where() == "while solving 900 frames" and bar.summary() == "120 frames in 4.0 s, 30.0 fps"
    bar.clear()
    assert screen.getvalue().endswith("\r\x1b[K")
    log = io.StringIO()
    quiet = Progress(log, tty=False, clock=clock)
    quiet.stage("inference", total=900, counting=True)
    clock.now = 60.0
    quiet.step(900)
    assert log.getvalue() == ""


# ---------------------------------------------------------------------------------------------------
# Messages
# ---------------------------------------------------------------------------------------------------

@pytest.mark.parametrize("args, needles", [
    (["run", "--vmc", "127.0.0.1:99999"], ["port 99999 out of range"]),
    (["run", "--ws", "127.0.0.1:70000"], ["port 70000 out of range"]),
    (["run", "--ws", "0.0.0.0:0"], ["--allow-remote", "--token"]),
    (["run", "--ws", "0.0.0.0:0", "--allow-remote"], ["--token"]),
    (["run", "--source", "nowhere.landmarks.jsonl"], ["nowhere.landmarks.jsonl"]),
    (["run", "--source", "nowhere.mp4"], ["no such file"]),
    (["convert", "nowhere.mp4", "-o", "x.vrma"], ["no such file"]),
    (["convert", "{BAD_VIDEO}", "-o", "x.landmarks.jsonl"], ["not a readable video"]),
    (["convert", "{BAD_VIDEO}", "-o", "x.vrma"], ["not a readable video"]),
])
def test_user_errors_are_one_line_and_exit_2(tmp_path, args, needles):
    (tmp_path / "bad.mp4").write_bytes(b"not a video at all")
    args = [a.replace("{BAD_VIDEO}", str(tmp_path / "bad.mp4")) for a in args]
    if args[0] == "run":
        args += ["--no-vmc"] + ([] if "--ws" in args else ["--no-ws"]) + \
                ([] if "--source" in args else ["--source", str(SAMPLE_RECORDING)])
    line = _one_error_line(_posebridge(*args, cwd=tmp_path))
    assert all(n in line for n in needles), line
    assert not (tmp_path / "x.vrma").exists() and not (tmp_path / "x.landmarks.jsonl").exists()


def test_help_lists_the_choices(tmp_path):
    from posebridge.inference.runtime import PROVIDERS
    from posebridge.protocols.vmc import PROFILES
    # The options' descriptions (after the usage lines), whitespace joined as argparse wraps it.
    run = " ".join(_posebridge("run", "--help", cwd=tmp_path).stdout.split()).split("options:")[1]
    convert = " ".join(_posebridge("convert", "--help", cwd=tmp_path).stdout.split()).split("options:")[1]
    for name in PROFILES:
        assert name in run.split("--vmc-profile NAME")[1].split("--ws")[0]
    for name in PROVIDERS:
        assert name in run.split("--provider NAME")[1].split("--threads")[0]
        assert name in convert.split("--provider NAME")[1].split("--threads")[0]
    for flag in ("--overwrite", "--append", "--log-interval"):
        assert flag in run
    assert "--overwrite" in convert

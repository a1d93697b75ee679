"""The live pipeline in-process: hand-offs, pacing, loop/speed, slow stages, telemetry, config.

Landmarks are the real MediaPipe oracle resample in recordings/ (see recordings/NOTICE); timings
are checked against the file's own timestamps and the wall clock, not against our own numbers.
"""
from __future__ import annotations

import argparse
import json
import threading
import time
from pathlib import Path

import numpy as np
import pytest

from posebridge import config as cfgmod
from posebridge.pipeline import Closed, LatestSlot, Pipeline, PipelineConfig
from posebridge.recorders import make_recorders
from posebridge.run import add_run_arguments
from posebridge.sources import SAMPLE_RECORDING, LandmarkReplay
from posebridge.telemetry import Telemetry
from posebridge.core.skeleton import default_skeleton
from posebridge.core.solver import Solver, SolverConfig
from posebridge.config import ConfigError
from posebridge.protocols.landmarks_file import LandmarkJournal, read_landmark_file
from posebridge.protocols.pose_file import read_pose_file

SKEL = default_skeleton()


def _clip(tmp_path: Path, n: int, name: str = "clip.landmarks.jsonl") -> Path:
    """The first ``n`` frames of the bundled sample (30 fps, real MediaPipe output)."""
    header, frames = read_landmark_file(SAMPLE_RECORDING)
    out = tmp_path / name
    with LandmarkJournal(out, header) as j:
        for f in frames[:n]:
            j.write(f)
    return out


class Collect:
    """An output that records what it got (t, tracked, wall time)."""

    def __init__(self, name: str = "collect", delay: float = 0.0):
        self.name, self.delay = name, delay
        self.got: list[tuple[float, bool, float]] = []

    def send(self, pose) -> None:
        if self.delay:
            time.sleep(self.delay)
        self.got.append((pose.t, pose.tracked, time.perf_counter()))


def _pipe(source, outputs=(), recorders=(), **cfg) -> Pipeline:
    cfg.setdefault("log_interval", 0)
    return Pipeline(source, Solver(SKEL, SolverConfig()), outputs, recorders, None, Telemetry(), PipelineConfig(**cfg))


# ---- hand-offs ---------------------------------------------------------------------------------
def test_latest_slot_keeps_the_newest_and_counts_drops():
    s = LatestSlot()
    for i in range(5):
        s.put(i)
    assert s.get(0.01) == 4 and s.dropped == 4
    assert s.get(0.01) is None
    s.put(7)
    s.close()
    assert s.get(0.01) == 7
    with pytest.raises(Closed):
        s.get(0.01)


def test_backlog_slot_drops_oldest_and_keeps_order():
    s = LatestSlot(capacity=3)
    for i in range(5):
        s.put(i)
    assert [s.get(0.01) for _ in range(3)] == [2, 3, 4] and s.dropped == 2


def test_slot_order_is_preserved_across_threads():
    s: LatestSlot[int] = LatestSlot()
    got = []

    def consume():
        while True:
            try:
                v = s.get(0.05)
            except Closed:
                return
            if v is not None:
                got.append(v)
                time.sleep(0.0005)

    th = threading.Thread(target=consume)
    th.start()
    for i in range(3000):
        s.put(i)
    s.close()
    th.join(5)
    assert got == sorted(got) and len(set(got)) == len(got)
    assert got[-1] == 2999 and 0 < len(got) < 3000  # the consumer was slower: it dropped, in order


# ---- pacing, speed, loop -----------------------------------------------------------------------
def test_replay_runs_at_the_files_own_timing_and_speed(tmp_path):
    path = _clip(tmp_path, 30)            # t = 0 … 29/30 s
    _, frames = read_landmark_file(path)
    for speed in (1.0, 2.0):
        out = Collect()
        t0 = time.perf_counter()
        pipe = _pipe(LandmarkReplay(path), [out], speed=speed)
        out.pipe = pipe
        res = pipe.run(10)
        wall = time.perf_counter() - t0
        assert res.reason == "end"
        file_t = np.array([f.t for f in frames])
        got_t = np.array([t for t, _, _ in out.got])
        # Every output frame is one of the file's, in order (a stalled machine may skip some sends).
        assert len(got_t) >= 20 and np.all(np.diff(got_t) > 0)
        assert np.all(np.min(np.abs(got_t[:, None] - file_t[None, :]), axis=1) < 1e-9)
        assert pipe_counters(out)["solved"] == 30
        expected = frames[-1].t / speed
        # Never faster than the file's clock; the upper bound only guards against a stall (a
        # loaded CI machine may be late, so it is loose: speed is measured in the bench).
        assert expected - 0.02 < wall < expected + 1.5, (speed, wall)
        # Frames leave on the file's clock (t / speed), around one common offset.
        sent = np.array([w for _, _, w in out.got])
        lag = sent - got_t / speed
        assert np.median(np.abs(lag - np.median(lag))) < 0.03


def pipe_counters(out) -> dict:
    return out.pipe.telemetry.counters


def test_loop_keeps_time_increasing_by_one_period(tmp_path):
    path = _clip(tmp_path, 15)            # 0.5 s per period
    out = Collect()
    src = LandmarkReplay(path)
    recs = make_recorders([str(tmp_path / "loop.pose.jsonl")], skeleton=SKEL, avatar=None, avatar_label="default",
                          mirror=False, source="clip", fps=30.0)
    res = _pipe(src, [out], recs, loop=True, speed=2.0).run(1.3)   # ≈ 5 periods at speed 2
    assert res.reason == "stopped" and src.duration == pytest.approx(0.5)
    ts = np.array([t for t, _, _ in out.got])
    assert np.all(np.diff(ts) > 0) and len(ts) > 25
    # The journal holds every frame: one 30 fps clock running on through each rewind.
    _, poses = read_pose_file(tmp_path / "loop.pose.jsonl")
    jt = np.array([p.t for p in poses])
    assert len(jt) > 40 and np.allclose(jt, np.arange(len(jt)) / 30, atol=2e-6)


def test_a_mediapipe_json_array_replays_at_the_given_fps(tmp_path):
    """tfjs BlazePose's ``[frames][33][x, y, z]`` world landmarks (tests/fixtures/golden), timed by --fps."""
    src = Path(__file__).with_name("fixtures") / "golden" / "pose_squats_3d.full.json"
    raw = json.loads(src.read_text())
    recs = make_recorders([str(tmp_path / "j.landmarks.jsonl")], skeleton=SKEL, avatar=None, avatar_label="default",
                          mirror=False, source=src.name, fps=30.0)
    t0 = time.perf_counter()
    res = _pipe(LandmarkReplay(src, fps=30.0), [Collect()], recs, speed=4.0).run(10)
    wall = time.perf_counter() - t0
    assert res.reason == "end"
    _, frames = read_landmark_file(tmp_path / "j.landmarks.jsonl")
    assert len(frames) == len(raw) == 65
    assert np.allclose([f.t for f in frames], np.arange(65) / 30, atol=2e-6)
    assert np.allclose(frames[10].world[:, :3], np.asarray(raw[10])[:, :3], atol=2e-6)
    assert 64 / 30 / 4 - 0.02 < wall < 64 / 30 / 4 + 1.5   # loose above: a loaded machine is late


# ---- slow stages drop instead of queueing --------------------------------------------------------
def test_slow_output_drops_frames_but_journals_keep_every_frame(tmp_path):
    path = _clip(tmp_path, 45)            # 1.5 s at 30 fps
    slow = Collect("slow", delay=0.1)     # 10 fps at most
    recs = make_recorders([str(tmp_path / "a.pose.jsonl"), str(tmp_path / "a.landmarks.jsonl")], skeleton=SKEL,
                          avatar=None, avatar_label="default", mirror=False, source="clip", fps=30.0)
    pipe = _pipe(LandmarkReplay(path), [slow], recs)
    res = pipe.run(10)
    assert res.reason == "end" and not res.recorder_errors
    c = pipe.telemetry.counters
    assert c["solved"] == 45 and c["dropped_send"] > 10
    assert 5 <= len(slow.got) <= 25
    ts = [t for t, _, _ in slow.got]
    assert ts == sorted(ts)
    # Latency stays near one slow send + one frame, never a growing queue (which would reach
    # seconds here); the bound is loose for a loaded CI machine.
    e2e = pipe.telemetry.latencies("capture_to_send")
    assert np.max(e2e) < 1000, e2e
    _, poses = read_pose_file(tmp_path / "a.pose.jsonl")
    _, lms = read_landmark_file(tmp_path / "a.landmarks.jsonl")
    assert len(poses) == 45 and len(lms) == 45


def test_telemetry_snapshot_reports_stages_and_rate(tmp_path):
    path = _clip(tmp_path, 60)
    out = Collect()
    pipe = _pipe(LandmarkReplay(path), [out])
    seen = {}

    def peek():
        time.sleep(1.5)
        seen.update(pipe.telemetry.snapshot())

    th = threading.Thread(target=peek)
    th.start()
    pipe.run(10)
    th.join()
    json.dumps(seen)                       # JSON-ready for /status
    assert 20 < seen["fps"]["sent"] < 33    # a 30 fps file; a loaded machine may skip a few sends
    for stage in ("capture", "solve", "send", "capture_to_send"):
        assert seen["latency_ms"][stage]["median"] >= 0 and seen["latency_ms"][stage]["n"] > 20
    assert seen["source_state"] == "running" and seen["source_kind"] == "landmarks"
    line = pipe.telemetry.summary_line()
    assert "fps out" in line and "solve" in line


def test_stop_returns_quickly_and_finalizes(tmp_path):
    path = _clip(tmp_path, 150)
    recs = make_recorders([str(tmp_path / "s.pose.jsonl")], skeleton=SKEL, avatar=None, avatar_label="default",
                          mirror=False, source="clip", fps=30.0)
    pipe = _pipe(LandmarkReplay(path), [Collect()], recs)
    threading.Timer(0.6, pipe.stop).start()
    t0 = time.perf_counter()
    res = pipe.run()
    assert time.perf_counter() - t0 < 0.6 + 0.5
    assert res.reason == "stopped"
    _, poses = read_pose_file(tmp_path / "s.pose.jsonl")
    assert 12 <= len(poses) <= 22


# ---- images through an injected estimator -------------------------------------------------------
class FakeVideo:
    """A paced, finite image source: ``n`` frames at ``fps``; the frame index is in pixel (0, 0)."""

    kind, live, paced = "images", False, True

    def __init__(self, n: int, fps: float):
        self.name, self.n, self.fps = "fake.mp4", n, fps
        self.i = 0

    def open(self):
        self.i = 0

    def read(self):
        if self.i >= self.n:
            return None
        img = np.zeros((8, 8, 3), np.uint8)
        img[0, 0] = (self.i % 256, self.i // 256, 0)
        self.i += 1
        return (self.i - 1) / self.fps, img

    def close(self):
        pass


class ReplayEstimator:
    """Returns the sample's real landmark frames, one per image, after ``delay`` seconds."""

    def __init__(self, delay: float = 0.0):
        self.frames = read_landmark_file(SAMPLE_RECORDING)[1]
        self.delay = delay
        self.seen: list[int] = []

    def process(self, image, t):
        i = int(image[0, 0, 0]) + 256 * int(image[0, 0, 1])
        self.seen.append(i)
        if self.delay:
            time.sleep(self.delay)
        f = self.frames[i % len(self.frames)]
        return type(f)(t, f.world, f.image)


def test_slow_inference_drops_frames_in_order_with_bounded_latency():
    est = ReplayEstimator(delay=0.05)        # 20 fps inference on a 60 fps video
    out = Collect()
    pipe = Pipeline(FakeVideo(90, 60.0), Solver(SKEL), [out], [], est, Telemetry(), PipelineConfig(log_interval=0))
    res = pipe.run(10)
    assert res.reason == "end"
    assert est.seen == sorted(est.seen) and 8 <= len(est.seen) <= 35
    assert pipe.telemetry.counters["dropped_inference"] >= 50
    e2e = pipe.telemetry.latencies("capture_to_send")
    # One inference (50 ms) plus at most max_wait_s and the solve/send, never a backlog (which
    # would grow toward seconds); loose bounds so a loaded CI machine does not fail it.
    assert np.median(e2e) < 150 and np.percentile(e2e, 90) < 400, e2e


# ---- config ------------------------------------------------------------------------------------
def _args(argv: list[str]) -> argparse.Namespace:
    p = argparse.ArgumentParser()
    add_run_arguments(p)
    return p.parse_args(argv)


def test_config_mirrors_flags_and_flags_override(tmp_path):
    cfg = tmp_path / "c.toml"
    cfg.write_text('source = "clip.landmarks.jsonl"\nvmc = ["127.0.0.1:1", "127.0.0.1:2"]\nno-ws = true\n'
                   'record = "out.pose.jsonl"\nmirror = true\nspeed = 2\nloop = true\nduration = 3\n'
                   'no_smoothing = true\nthreads = 1\nmode = "video"\nws = "127.0.0.1:9"\n')
    s = cfgmod.resolve(_args(["--config", str(cfg)]))
    assert s.source == str(tmp_path / "clip.landmarks.jsonl")
    assert s.vmc == ["127.0.0.1:1", "127.0.0.1:2"] and s.no_ws and s.mirror and s.loop and s.no_smoothing
    assert s.record == [str(tmp_path / "out.pose.jsonl")]
    assert s.speed == 2.0 and isinstance(s.speed, float) and s.duration == 3.0 and s.threads == 1
    s = cfgmod.resolve(_args(["--config", str(cfg), "--vmc", "10.0.0.1:5", "--speed", "0.5", "--source", "camera:1"]))
    assert s.vmc == ["10.0.0.1:5"] and s.speed == 0.5 and s.source == "camera:1"
    assert s.mirror  # not given as a flag: the file's value stands
    d = cfgmod.resolve(_args([]))
    assert d.vmc == ["127.0.0.1:39539"] and d.ws == "127.0.0.1:8765" and d.source is None and d.speed == 1.0


def test_config_names_every_flag():
    p = argparse.ArgumentParser()
    add_run_arguments(p)
    flags = {a.dest for a in p._actions if a.dest not in ("help", "config")}
    assert flags <= set(cfgmod.KEYS), flags - set(cfgmod.KEYS)


@pytest.mark.parametrize("text, needle", [
    ("colour = 1\n", "unknown setting 'colour'"),
    ("speed = \"fast\"\n", "setting 'speed' must be"),
    ("mirror = 1\n", "setting 'mirror' must be bool"),
    ("vmc = [1]\n", "must be a list of strings"),
    ("source = \n", "not valid TOML"),
])
def test_bad_config_is_one_clear_line(tmp_path, text, needle):
    cfg = tmp_path / "bad.toml"
    cfg.write_text(text)
    with pytest.raises(ConfigError) as e:
        cfgmod.resolve(_args(["--config", str(cfg)]))
    assert needle in str(e.value) and "\n" not in str(e.value)



def test_a_looping_video_without_a_declared_rate_keeps_its_own_frame_spacing(tmp_path):
    """A source that does not state its fps (a video's container clock): each rewind continues
    one of the file's own frame intervals after its last frame, not a guessed 1/30 s."""
    class NoRate(FakeVideo):
        fps = None                        # t = 0, 0.1, … 0.4, but no declared rate

        def __init__(self):
            super().__init__(5, 10.0)
            self.fps = None

        def read(self):
            self.fps = 10.0
            try:
                return super().read()
            finally:
                self.fps = None

    recs = make_recorders([str(tmp_path / "v.pose.jsonl")], skeleton=SKEL, avatar=None, avatar_label="default",
                          mirror=False, source="v", fps=None)
    cfg = PipelineConfig(loop=True, speed=4.0, log_interval=0, max_wait_s=None)
    res = Pipeline(NoRate(), Solver(SKEL), [], recs, ReplayEstimator(), Telemetry(), cfg).run(0.9)
    _, poses = read_pose_file(tmp_path / "v.pose.jsonl")
    ts = np.array([p.t for p in poses])
    assert res.reason == "stopped" and len(ts) >= 12 and ts[-1] > 1.0
    # Every frame sits on the file's own 0.1 s grid, across every rewind (capture → inference is
    # latest-wins, so a stalled machine may skip a frame, never shift one).
    k = np.round(ts / 0.1)
    assert np.allclose(ts, k * 0.1, atol=1e-6) and np.all(np.diff(k) >= 1), ts

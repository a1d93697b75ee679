"""Two models at a time: bridge/inference/runtime.py's Lanes and SplitSession, and graph.py's schedule
(the face's landmark model beside the body, the two hands beside each other).

Oracles: the same estimator with every model one after the other (``threads`` given: the schedule
before lanes existed) must give bit-identical outputs on real footage, in VIDEO and IMAGE mode, with
hands and face; and two calls that wait for each other at a barrier must both get through (calls
made one after the other never could). Needs the models (``posebridge models install``).
"""
from __future__ import annotations

import threading
from pathlib import Path

import numpy as np
import pytest

from hands_eval import read_frames
from posebridge.inference import models, runtime
from posebridge.inference.graph import PoseEstimator
from posebridge.inference.runtime import Lanes, SplitSession

FOOTAGE = Path(__file__).with_name("fixtures") / "footage"
SQUATS = Path(__file__).resolve().parents[1] / "recordings" / "pose_squats.mp4"


class _Recorder:
    """A session stand-in that records which thread ran it and whether it was the lane one."""

    def __init__(self, name: str, log: list):
        self.name, self.log = name, log

    def run(self, output_names, input_feed, run_options=None):
        self.log.append((self.name, threading.get_ident()))
        return [self.name]

    def get_inputs(self):
        return [self.name + "-inputs"]

    def get_outputs(self):
        return [self.name + "-outputs"]


@pytest.fixture
def lanes():
    lanes = Lanes()
    yield lanes
    lanes.close()


def test_two_calls_run_at_the_same_time_and_return_in_order(lanes):
    barrier = threading.Barrier(2, timeout=10)    # one after the other, the first would wait forever

    def meet(value):
        barrier.wait()
        return value, threading.get_ident()

    (a, ta), (b, tb) = lanes.run(lambda: meet("a"), lambda: meet("b"))
    assert (a, b) == ("a", "b") and ta != tb and threading.get_ident() in (ta, tb)   # this thread and the worker
    assert lanes.side_by_side(lambda: 1, lambda: 2) == (1, 2)
    assert lanes.run(*[lambda k=k: k * k for k in range(7)]) == [k * k for k in range(7)]
    assert lanes.run() == [] and lanes.run(lambda: 5) == [5]


def test_split_session_runs_its_lane_session_only_inside_lanes(lanes):
    log: list = []
    session = SplitSession(_Recorder("solo", log), _Recorder("lane", log))
    assert session.get_inputs() == ["solo-inputs"] and session.get_outputs() == ["solo-outputs"]
    assert session.run(None, {}) == ["solo"]
    lanes.run(lambda: session.run(None, {}))            # a call alone: the solo session, this thread
    assert log[-1] == ("solo", threading.get_ident())
    log.clear()
    barrier = threading.Barrier(2, timeout=10)

    def both():
        barrier.wait()
        return session.run(None, {})

    assert lanes.run(both, both) == [["lane"], ["lane"]]
    assert {name for name, _ in log} == {"lane"} and len({t for _, t in log}) == 2
    assert session.run(None, {}) == ["solo"]           # the flag does not outlive the call
    assert lanes.run(lambda: session.run(None, {})) == [["solo"]]


def test_an_error_in_either_call_is_raised_after_both_stopped(lanes):
    finished = threading.Event()
    barrier = threading.Barrier(2, timeout=10)

    def slow_ok():
        barrier.wait()
        finished.wait(0.2)
        finished.set()
        return "ok"

    def fails():
        barrier.wait()
        raise ValueError("a bad crop")

    for calls in ((slow_ok, fails), (fails, slow_ok)):
        finished.clear()
        barrier.reset()
        with pytest.raises(ValueError, match="a bad crop"):
            lanes.run(*calls)
        assert finished.is_set()          # the other call was waited for, not left running
    assert lanes.run(lambda: 1, lambda: 2) == [1, 2]    # and the lanes still work


def test_lanes_only_where_they_help(monkeypatch):
    monkeypatch.setattr(runtime, "usable_cores", lambda: 2)
    assert runtime.lane_threads(None, "cpu") == 1
    assert runtime.lane_threads(None, "CPU") == 1
    assert runtime.lane_threads(1, "cpu") is None            # an explicit --threads: one after the other
    assert runtime.lane_threads(2, "cpu") is None
    assert runtime.lane_threads(None, "cuda") is None        # a device schedules its own work
    monkeypatch.setattr(runtime, "usable_cores", lambda: 8)
    assert runtime.lane_threads(None, "cpu") == 4
    monkeypatch.setattr(runtime, "usable_cores", lambda: 1)
    assert runtime.lane_threads(None, "cpu") is None


def _drive(chooser: runtime.ScheduleChooser, ms_side_by_side: float, ms_one_by_one: float, frames: int) -> list[bool]:
    picks = []
    for _ in range(frames):
        picks.append(chooser.pick())
        chooser.record((ms_side_by_side if picks[-1] else ms_one_by_one) / 1000.0)
    return picks


def test_the_chooser_keeps_the_faster_schedule_and_follows_the_load():
    c = runtime.ScheduleChooser(block=4, period=50, slowdown=1.3, window=10)
    probe = _drive(c, 20.0, 25.0, 16)             # the probe: 4 each way, alternating, twice
    assert probe == [True] * 4 + [False] * 4 + [True] * 4 + [False] * 4
    assert _drive(c, 20.0, 25.0, 50) == [True] * 50        # idle: two at a time is kept
    assert c.pick() is True and c._probing == 0            # the period is over: probe again
    # The machine gets busy: side by side now takes 64 ms, one after the other 43 (measured ratios).
    _drive(c, 64.0, 43.0, 16)
    assert _drive(c, 64.0, 43.0, 30) == [False] * 30
    # Load changes mid-choice: the kept schedule slows 1.5x, so the probe comes back before the period.
    picks = _drive(c, 30.0, 43.0 * 1.5, 30)
    # (re-probed once most of the last window is slow: the 6th slow frame of 10)
    assert picks[:6] == [False] * 6 and picks[6:10] == [True] * 4
    assert c.frames[True] + c.frames[False] == 16 + 50 + 16 + 30 + 30


def test_lanes_switched_off_run_the_calls_on_this_thread():
    chooser = runtime.ScheduleChooser(block=2)
    lanes = Lanes(chooser)
    try:
        seen = []
        in_lane = lambda: (getattr(runtime._LANE, "side_by_side", False), threading.get_ident())  # noqa: E731
        for i in range(8):              # the probe: 2 frames two at a time, 2 one after the other, ...
            lanes.begin_frame()
            (lane_a, ta), (lane_b, tb) = lanes.run(in_lane, in_lane)
            seen.append(lane_a and lane_b)
            if not lanes.active:
                assert not lane_a and not lane_b and ta == tb == threading.get_ident()
            lanes.end_frame(0.010 if lanes.active else 0.020)
        assert seen == [True, True, False, False] * 2
        assert chooser.side_by_side is True                   # 10 ms beat 20 ms
    finally:
        lanes.close()


@pytest.fixture(scope="module")
def installed():
    try:
        models.ensure_models(keys=models.BODY_MODELS + PoseEstimator.HAND_KEYS + models.FACE_MODELS)
    except models.ModelsUnavailable as exc:  # a clear failure, not a skip: CI must install the models
        pytest.fail(f"{exc} (CI: ./dev.sh test runs `posebridge models install` first)")


def _same(a, b, where: str) -> None:
    assert (a is None) == (b is None), where
    if a is not None:
        assert np.asarray(a).tobytes() == np.asarray(b).tobytes(), where


@pytest.mark.parametrize("mode", ["video", "image"])
def test_side_by_side_changes_no_output_bit(installed, mode):
    if runtime.usable_cores() < 2:
        pytest.skip("one core: the estimator runs every model one after the other")
    clips = {"asl_hand": (FOOTAGE / "asl_hand.25fps.mp4", 24), "face_pan": (FOOTAGE / "face_pan.mp4", 24),
             "pose_squats": (SQUATS, 30)}
    with PoseEstimator(mode=mode) as lanes_on, PoseEstimator(mode=mode, threads=runtime.usable_cores()) as plain:
        assert lanes_on.lanes is not None and plain.lanes is None
        assert isinstance(lanes_on.lanes.chooser, runtime.ScheduleChooser)
        lanes_on.lanes.chooser = None         # always two at a time here, whatever the machine's load
        seen = {"hands": 0, "face": 0, "ahead": 0}
        for name, (clip, n) in clips.items():
            lanes_on.reset()
            plain.reset()
            for i, frame in zip(range(n), read_frames(clip)):
                t = i / 25.0
                a, b = lanes_on.process(frame, t), plain.process(frame, t)
                where = f"{name} frame {i}"
                _same(a.image, b.image, where)
                _same(a.world, b.world, where)
                for ha, hb in ((a.left_hand, b.left_hand), (a.right_hand, b.right_hand)):
                    assert (ha is None) == (hb is None), where
                    if ha is not None:
                        seen["hands"] += 1
                        for field in ("image", "world", "presence", "right_score"):
                            _same(getattr(ha, field), getattr(hb, field), f"{where} hand {field}")
                assert (a.face is None) == (b.face is None), where
                if a.face is not None:
                    seen["face"] += 1
                    for field in ("image", "blendshapes", "matrix", "presence"):
                        _same(getattr(a.face, field), getattr(b.face, field), f"{where} face {field}")
                assert lanes_on.face.detector_runs == plain.face.detector_runs, where
            seen["ahead"] = lanes_on.face.ahead_used     # (a running count)
            assert plain.face.ahead_used == 0
    # The clips exercise what runs side by side: hands, faces, and landmarks read ahead.
    assert seen["hands"] >= 40 and seen["face"] >= 40 and seen["ahead"] >= 30, seen


def test_close_stops_the_lane_thread(installed):
    est = PoseEstimator(mode="image", hands=False, face=False)
    assert est.lanes is None                   # nothing to run side by side: no thread
    est.close()
    if runtime.usable_cores() < 2:
        pytest.skip("one core: no lanes")
    est = PoseEstimator(mode="image", hands=True, face=False)
    worker = est.lanes._worker
    est.process(np.zeros((96, 128, 3), np.uint8), 0.0)
    est.close()
    assert est.lanes is None and worker._shutdown
    assert not any(t.name.startswith("posebridge-lane") and t.is_alive() for t in threading.enumerate()
                   if t in getattr(worker, "_threads", ()))

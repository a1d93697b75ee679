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
        seen = {"hands": 0, "face": 0, "ahead": 0}
        for name, (clip, n) in clips.items():
            lanes_on.reset()
            plain.reset()
            for i, frame in zip(range(n), read_frames(clip)):
                t = i / 25.0
                seen["ahead"] += lanes_on.face.ahead_useful()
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
    # The clips exercise what runs side by side: hands, faces, and landmarks read ahead.
    assert seen["hands"] >= 40 and seen["face"] >= 40 and seen["ahead"] >= 40, seen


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

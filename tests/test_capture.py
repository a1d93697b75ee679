"""The capture stage's rules (bridge/capture.py), driven without threads or sleeping: a fake clock
whose ``wait`` advances it, and the expectations worked out from the rules the pipeline documents
(``t`` runs on across loops by the file's own frame interval; frames leave at ``t / speed``; the
back-off doubles from 0.1 s to at most 1 s; an explicit camera that never delivers is given up).
"""
from __future__ import annotations

import re

import numpy as np
import pytest

from posebridge.core.skeleton import default_skeleton
from posebridge.core.solver import Solver
from posebridge.pipeline import Pipeline, PipelineConfig
from posebridge.telemetry import Telemetry
from posebridge.capture import Pacer, ReconnectPolicy, SourceClock, UntrackedFill, problem_line
from posebridge.sources import SAMPLE_RECORDING, ImageSource, LandmarkReplay, ReadsFile


class FakeTime:
    """A clock (seconds) that moves only when waited on: each wait ends ``lateness`` s after the
    time asked for, as a real timer does. ``wait`` returns True (stop) once ``stop_at`` passes."""

    def __init__(self, lateness: float = 0.0, stop_at: float = float("inf")):
        self.now = 100.0      # not 0: nothing may assume the clock starts at zero
        self.lateness = lateness
        self.stop_at = stop_at
        self.waits: list[float] = []

    def clock(self) -> float:
        return self.now

    def wait(self, seconds: float) -> bool:
        self.waits.append(seconds)
        self.now += seconds + self.lateness
        return self.now >= self.stop_at


def _pacer(ft: FakeTime, speed: float = 1.0, **kw) -> Pacer:
    return Pacer(speed, kw.get("max_gap_s", 60.0), kw.get("late_reanchor_s", 0.25), ft.clock, ft.wait)


# ---- SourceClock ---------------------------------------------------------------------------------

def test_a_looped_file_runs_on_by_its_own_frame_interval():
    """Five frames 0.1 s apart, looped twice: the rewound frames continue one interval after the
    last (0.5, not 0.4 + 1/30 from a guessed rate), so t is 0.0 … 1.4 on one 0.1 s grid."""
    clock = SourceClock(live=False, step=1 / 30)
    raw = [0.0, 0.1, 0.2, 0.3, 0.4]
    ts = []
    for loop in range(3):
        if loop:
            assert clock.started
            clock.rewind()
            assert clock.rewinding
        for r in raw:
            ts.append(clock.stamp(r + 7.0, since_start=999.0))   # (a file's t need not start at 0)
            assert not clock.rewinding
    assert ts == pytest.approx([7.0 + 0.1 * k for k in range(15)], abs=1e-9)


def test_a_looped_one_frame_file_steps_by_its_declared_rate():
    """One frame has no spacing of its own: each loop is one 1/fps step later."""
    clock = SourceClock(live=False, step=1 / 25)
    ts = []
    for _ in range(4):
        ts.append(clock.stamp(3.0, since_start=0.0))
        clock.rewind()
    assert ts == pytest.approx([3.0, 3.04, 3.08, 3.12])


def test_source_time_never_goes_back():
    """A file whose clock steps back (0.2 then 0.1) is held at 0.2; later frames go on from theirs."""
    clock = SourceClock(live=False, step=1 / 30)
    assert [clock.stamp(r, 0.0) for r in (0.0, 0.2, 0.1, 0.3)] == [0.0, 0.2, 0.2, 0.3]


def test_a_live_source_is_stamped_with_the_pipeline_clock():
    """A camera's own timestamps are ignored (they restart with each reconnect); the wall clock
    since the start is t, never backwards."""
    clock = SourceClock(live=True, step=1 / 30)
    assert [clock.stamp(r, s) for r, s in ((0.0, 1.5), (0.0, 1.53), (5.0, 1.52), (0.1, 2.0))] == [1.5, 1.53, 1.53, 2.0]


# ---- Pacer ---------------------------------------------------------------------------------------

def test_speed_2_across_a_loop_boundary_releases_every_frame_at_half_its_time():
    """A 10 fps file of five frames at --speed 2 --loop: source t runs 0.0 … 0.9 across the
    rewind, each frame released (t - t0) / 2 after the first — 0.05 s apart, the seam included."""
    ft = FakeTime()
    clock, pacer = SourceClock(live=False, step=0.1), _pacer(ft, speed=2.0)
    start = ft.now
    ts, at = [], []
    for loop in range(2):
        if loop:
            clock.rewind()
        else:
            pacer.restart()
        for k in range(5):
            t = clock.stamp(k / 10, since_start=0.0)
            rel = pacer.release(t)
            assert rel is not None and not rel.late and rel.gap_s is None
            ts.append(t)
            at.append(rel.at - start)
    assert ts == pytest.approx([k / 10 for k in range(10)])
    assert at == pytest.approx([k / 20 for k in range(10)])
    assert ft.waits == pytest.approx([0.05] * 9)     # one wait per frame after the first


def test_the_pacer_learns_its_timers_lateness():
    """A timer that always wakes 1 ms late: the first paced frame wakes 1 ms after it is due; each
    wait then ends 10 % of the remaining error earlier (early_n = 1 ms · (1 − 0.9ⁿ)), so the n-th
    frame wakes 1 ms · 0.9ⁿ⁻¹ late — within 2 µs after 60 frames. Every frame is released at its
    due time (a late wake still counts from there: the lateness shows in capture→send)."""
    ft = FakeTime(lateness=0.001)
    pacer = _pacer(ft)
    start = ft.now
    woke_late = []
    for k in range(61):
        rel = pacer.release(k / 30)
        assert rel.at == pytest.approx(start + k / 30, abs=1e-12)
        woke_late.append(ft.now - (start + k / 30))
    assert woke_late[0] == 0
    for n in (1, 2, 10, 60):
        assert woke_late[n] == pytest.approx(0.001 * 0.9 ** (n - 1), abs=1e-9)
    assert woke_late[60] < 2e-6
    assert pacer.early == pytest.approx(0.001 * (1 - 0.9 ** 60))


def test_the_pacer_shortens_a_wait_by_at_most_two_milliseconds():
    """A timer 10 ms late: waits end at most 2 ms early, so each frame wakes 8 ms late and the
    next wait is the interval less that 8 ms and the 2 ms: 1/30 − 10 ms."""
    ft = FakeTime(lateness=0.010)
    pacer = _pacer(ft)
    for k in range(200):
        pacer.release(k / 30)
    assert pacer.early == Pacer.MAX_EARLY == 0.002
    assert ft.waits[-1] == pytest.approx(1 / 30 - 0.010)


def test_a_replay_that_fell_behind_restarts_its_schedule():
    """Decoding stalls 0.2 s (under late_reanchor_s 0.25): the frame keeps its due time as its
    available time (the delay shows in capture→send). Stalled 0.4 s: it is late, released now,
    and the next frame is due one interval after it — no burst of catch-up frames."""
    ft = FakeTime()
    pacer = _pacer(ft)
    start = ft.now
    pacer.release(0.0)
    ft.now += 0.1 + 0.2                            # frame 1 due at +0.1, decoded at +0.3
    rel = pacer.release(0.1)
    assert not rel.late and rel.at == pytest.approx(start + 0.1)
    ft.now = start + 0.2 + 0.4                     # frame 2 due at +0.2, decoded at +0.6
    rel = pacer.release(0.2)
    assert rel.late and rel.at == pytest.approx(start + 0.6)
    rel = pacer.release(0.3)
    assert not rel.late and rel.at == pytest.approx(start + 0.7)


def test_a_timestamp_jump_longer_than_max_gap_is_skipped_once():
    """A file that jumps 1e10 s: that frame leaves at once (gap_s says how far it jumped, at
    --speed 4 in source seconds), the schedule restarts there, and no wait of 2.5e9 s is asked."""
    ft = FakeTime()
    pacer = _pacer(ft, speed=4.0)
    start = ft.now
    assert pacer.release(0.0).gap_s is None
    rel = pacer.release(1e10)
    assert rel.gap_s == pytest.approx(1e10) and rel.at == start
    rel = pacer.release(1e10 + 0.4)
    assert rel.gap_s is None and rel.at == pytest.approx(start + 0.1)
    assert max(ft.waits) == pytest.approx(0.1)


def test_a_stop_during_the_wait_releases_nothing():
    ft = FakeTime(stop_at=100.05)
    pacer = _pacer(ft)
    assert pacer.release(0.0) is not None
    assert pacer.release(0.1) is None


def test_a_pacer_needs_a_positive_speed():
    with pytest.raises(ValueError):
        _pacer(FakeTime(), speed=0.0)


# ---- ReconnectPolicy -----------------------------------------------------------------------------

def test_the_back_off_doubles_to_its_cap_and_resets_with_a_good_frame():
    p = ReconnectPolicy("camera:0", 0.1, 1.0, max_bad_in_row=30)
    assert [p.failed("camera:0: gone") for _ in range(7)] == pytest.approx([0.1, 0.2, 0.4, 0.8, 1.0, 1.0, 1.0])
    p.frame_ok()
    assert p.failed("camera:0: gone") == 0.1 and p.failed("camera:0: gone") == 0.2


def test_a_camera_that_never_opens_is_given_up_on_schedule():
    """give_up_s 5 with the back-off 0.1 … 1 s: tries at 0, 0.1, 0.3, 0.7, 1.5, 2.5, 3.5, 4.5 s,
    then at 5.5 s the run ends with the latest reason and the count of tries."""
    p = ReconnectPolicy("camera:97", 0.1, 1.0, max_bad_in_row=30, give_up_s=5.0)
    elapsed, tries_at = 0.0, []
    while (why := p.give_up(elapsed)) is None:
        tries_at.append(elapsed)
        elapsed += p.failed(problem_line("camera:97", OSError("no such camera")))
    assert tries_at == pytest.approx([0, 0.1, 0.3, 0.7, 1.5, 2.5, 3.5, 4.5])
    assert elapsed == pytest.approx(5.5)
    assert why == "camera:97: no such camera (gave up after 8 tries in 5 s)"


def test_give_up_reports_the_latest_reason_and_one_try():
    p = ReconnectPolicy("camera:1", 0.1, 1.0, max_bad_in_row=30, give_up_s=2.0)
    assert p.give_up(2.0) == "camera:1: no frame yet (gave up after 0 tries in 2 s)"
    p.opened()
    p.failed("camera:1: opened but delivered no frame")
    assert p.give_up(1.99) is None
    assert p.give_up(2.0) == "camera:1: opened but delivered no frame (gave up after 1 try in 2 s)"


def test_a_source_that_delivered_or_has_no_limit_is_never_given_up():
    p = ReconnectPolicy("camera:0", 0.1, 1.0, max_bad_in_row=30, give_up_s=2.0)
    p.frame_ok()
    p.failed("camera:0: read failed (unplugged)")
    assert p.give_up(1e9) is None
    assert ReconnectPolicy("camera:0", 0.1, 1.0, max_bad_in_row=30).give_up(1e9) is None


def test_a_run_of_bad_frames_means_reconnect_and_counts_again_after_the_open():
    p = ReconnectPolicy("camera:0", 0.1, 1.0, max_bad_in_row=3)
    assert [p.bad_frame("camera:0: delivered only bad frames") for _ in range(3)] == [False, False, True]
    assert p.problem == "camera:0: delivered only bad frames"
    p.opened()
    assert [p.bad_frame("x") for _ in range(2)] == [False, False]
    p.frame_ok()                                       # a good frame breaks the run too
    assert [p.bad_frame("x") for _ in range(3)] == [False, False, True]


@pytest.mark.parametrize("exc, line", [
    (OSError("no such camera"), "camera:5: no such camera"),
    (OSError("camera:5: busy"), "camera:5: busy"),              # already led by the name
    (OSError(), "camera:5: cannot open (OSError)"),
])
def test_problem_line(exc, line):
    assert problem_line("camera:5", exc) == line


# ---- UntrackedFill -------------------------------------------------------------------------------

def _fill_times(fill: UntrackedFill, polls, down_from: float) -> list[float]:
    return [now for now in polls if fill.due(now, down=now >= down_from)]


def test_untracked_frames_come_at_the_output_rate_from_the_moment_the_source_is_down():
    """Polled every millisecond, up until 9.999 s and down from 10.0 s, 30 fps out: the first
    untracked frame at once, then one per 1/30 s step of the grid that starts at the last instant
    the source was seen up — each at the first poll on or after its grid point: 31 by 10.999 s."""
    step = 1 / 30
    fill = UntrackedFill(step)
    polls = [9.5 + k / 1000 for k in range(1500)]      # 9.5 … 10.999 s
    got = _fill_times(fill, polls, down_from=10.0)
    grid = [9.999 + k * step for k in range(1, 31)]
    assert len(got) == 31 and got[0] == pytest.approx(10.0)
    assert all(g - 1e-9 <= t < g + 0.001 + 1e-9 for t, g in zip(got[1:], grid)), got


def test_a_late_solve_stage_gets_two_catch_up_frames_not_a_burst():
    """Filling at 30 fps, then the stage stalls 0.5 s: the grid restarts one step before now, so
    it makes the frame due and two to catch up (the last due exactly now), then goes on one
    step apart — not the 15 it missed."""
    step = 1 / 30
    fill = UntrackedFill(step)
    assert not fill.due(9.99, down=False)
    assert fill.due(10.0, down=True)
    assert not fill.due(10.01, down=True) and fill.due(9.99 + 2 * step, down=True)
    assert [fill.due(10.5, down=True) for _ in range(4)] == [True, True, True, False]
    assert not fill.due(10.5 + step - 1e-6, down=True) and fill.due(10.5 + step, down=True)


def test_the_fill_waits_for_input_until_its_next_frame():
    """Up: wait at most one output step (then look again whether the source went down). Down:
    wait until the next frame is due, but never less than MIN_WAIT."""
    step = 1 / 30
    fill = UntrackedFill(step)
    fill.due(5.0, down=False)
    assert fill.timeout(5.0) == UntrackedFill.MIN_WAIT
    assert fill.due(5.0, down=True)
    assert fill.timeout(5.01) == pytest.approx(step - 0.01)
    assert fill.timeout(4.0) == pytest.approx(step)


# ---- the sources' protocol -----------------------------------------------------------------------

def test_only_a_parsed_file_reports_skipped_lines():
    """The capture stage counts ``skipped_lines`` for a :class:`ReadsFile` source: a landmark
    replay is one (its report is of the file it read), a camera/video source is not."""
    replay = LandmarkReplay(SAMPLE_RECORDING)
    replay.open()
    assert isinstance(replay, ReadsFile) and replay.report.skipped == []
    assert not isinstance(ImageSource("camera:0"), ReadsFile)
    t, frame = replay.read()
    assert replay.kind == "landmarks" and not replay.live and replay.paced and replay.fps > 0
    assert np.isfinite(t) and t == frame.t


class MissingCamera:
    """A live source that is never there."""

    name, kind, live, paced, fps = "camera:fake", "landmarks", True, False, 30.0

    def __init__(self):
        self.opens = 0

    def open(self):
        self.opens += 1
        raise OSError("no such camera")

    def read(self):
        raise AssertionError("never opened")

    def close(self):
        pass


def test_the_pipeline_gives_up_a_camera_through_the_policy():
    """Wired into a real pipeline (threads, real waits): give_up_s 1 with the 0.1 … 1 s back-off
    tries at 0, 0.1, 0.3, 0.7 s and gives up at 1.5 s — 4 tries (3 if a loaded machine delays
    the fourth past 1 s), the source's error, and "reconnecting" on /status meanwhile."""
    cam = MissingCamera()
    tel = Telemetry()
    pipe = Pipeline(cam, Solver(default_skeleton()), [], [], None, tel,
                    PipelineConfig(give_up_s=1.0, log_interval=0))
    res = pipe.run(10.0)
    assert res.reason == "error" and res.source_failed
    assert re.fullmatch(r"camera:fake: no such camera \(gave up after [34] tries in 1 s\)", res.error), res.error
    assert cam.opens in (3, 4) and tel.counters["source_errors"] == cam.opens
    assert tel.info["source_state"] == "reconnecting"

"""Hands in landmark files and through the pipeline (issue 15): CONTRACT.md's ``left_hand`` /
``right_hand`` extension written, read back by both readers (bulk and per line), strict on bad
hands (one skipped line naming its line number), old files unchanged, and no stage of the live
pipeline (replay, inference, recorders) losing a hand.

The hands are generated here: 21 points per hand from a seeded generator, within the frame. The
expected values are the contract's: every number written to 6 decimals, ``handedness`` the
probability that the hand is the side it is filed under.
"""
from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from posebridge.core.hand_landmarks import HandLandmarks
from posebridge.core.landmarks import LandmarkFrame
from posebridge.core.skeleton import default_skeleton
from posebridge.core.solver import Solver
from posebridge.pipeline import Pipeline, PipelineConfig, drop_bad_hands
from posebridge.protocols.landmarks_file import (LandmarkArrays, LandmarkHeader, LandmarkJournal, ReadReport,
                                                 frame_to_json, read_landmark_arrays, read_landmark_file,
                                                 read_landmark_file_by_lines)
from posebridge.recorders import make_recorders
from posebridge.sources import SAMPLE_RECORDING, LandmarkReplay
from posebridge.telemetry import Telemetry

SKEL = default_skeleton()
RNG_SEED = 15


def _hand(rng: np.random.Generator, world: bool = True, right: float | None = 0.1) -> HandLandmarks:
    img = np.column_stack([rng.uniform(0.2, 0.8, 21), rng.uniform(0.2, 0.8, 21), rng.uniform(-0.1, 0.1, 21)])
    w = rng.uniform(-0.09, 0.09, (21, 3)) if world else None
    return HandLandmarks(img, w, float(rng.uniform(0.5, 1.0)), right)


def _frames_with_hands(n: int = 40) -> list[LandmarkFrame]:
    """The bundled sample's first ``n`` frames (real BlazePose rows), with generated hands: left in
    even frames, right in every third (image points only in some), none in others."""
    rng = np.random.default_rng(RNG_SEED)
    _, frames = read_landmark_file(SAMPLE_RECORDING)
    out = []
    for i, f in enumerate(frames[:n]):
        left = _hand(rng, right=0.03) if i % 2 == 0 else None
        right = _hand(rng, world=i % 6 != 0, right=None if i % 9 == 0 else 0.96) if i % 3 == 0 else None
        out.append(LandmarkFrame(f.t, f.world, f.image, left_hand=left, right_hand=right))
    return out


def _write(path: Path, frames: list[LandmarkFrame]) -> Path:
    with LandmarkJournal(path, LandmarkHeader(fps=30.0, source="test", extra={"parts": ["pose", "hands"]})) as j:
        for f in frames:
            j.write(f)
    return path


def _same_hand(a: HandLandmarks | None, b: HandLandmarks | None) -> None:
    assert (a is None) == (b is None)
    if a is None:
        return
    assert np.abs(a.image - b.image).max() <= 5e-7          # written to 6 decimals
    assert (a.world is None) == (b.world is None)
    if a.world is not None:
        assert np.abs(a.world - b.world).max() <= 5e-7
    assert abs(a.presence - b.presence) <= 5e-7
    assert (a.right_score is None) == (b.right_score is None)
    if a.right_score is not None:
        assert abs(a.right_score - b.right_score) <= 1e-6


# ---- the file format ---------------------------------------------------------------------------
def test_a_hand_is_written_as_the_contract_says():
    rng = np.random.default_rng(1)
    left, right = _hand(rng, right=0.03), _hand(rng, world=False, right=0.96)
    d = frame_to_json(LandmarkFrame(0.5, None, None, left_hand=left, right_hand=right))
    assert set(d["left_hand"]) == {"image", "world", "presence", "handedness"}
    assert len(d["left_hand"]["image"]) == 21 and all(len(p) == 3 for p in d["left_hand"]["image"])
    assert d["left_hand"]["handedness"] == pytest.approx(0.97)      # P(left) of a hand filed as left
    assert d["right_hand"]["handedness"] == pytest.approx(0.96)
    assert d["right_hand"]["world"] is None
    assert d["left_hand"]["image"][4][0] == round(float(left.image[4, 0]), 6)
    # A frame without hands is written as before: no hand keys at all.
    assert set(frame_to_json(LandmarkFrame(0.0, None, None))) == {"t", "world"}


@pytest.mark.parametrize("reader", ["bulk", "lines"])
def test_hands_read_back_as_written_by_both_readers(tmp_path, reader):
    frames = _frames_with_hands()
    p = _write(tmp_path / "h.landmarks.jsonl", frames)
    report = ReadReport()
    read = read_landmark_file if reader == "bulk" else read_landmark_file_by_lines
    header, got = read(p, report)
    assert not report.skipped and header.extra["parts"] == ["pose", "hands"]
    assert len(got) == len(frames)
    for a, b in zip(frames, got):
        _same_hand(a.left_hand, b.left_hand)
        _same_hand(a.right_hand, b.right_hand)
        assert np.allclose(a.world, b.world, atol=5e-7)


def test_the_bulk_arrays_hold_the_hands_and_leave_them_out_of_files_without(tmp_path):
    frames = _frames_with_hands()
    _, lm = read_landmark_arrays(_write(tmp_path / "h.landmarks.jsonl", frames))
    assert lm.left_hand is not None and lm.right_hand is not None
    assert lm.left_hand.found.tolist() == [f.left_hand is not None for f in frames]
    assert lm.right_hand.found.tolist() == [f.right_hand is not None for f in frames]
    i = next(i for i, f in enumerate(frames) if f.right_hand is not None and f.right_hand.world is None)
    assert np.isnan(lm.right_hand.world[i]).all() and lm.hands(i)[1].world is None
    # from_frames (convert's inference path) gives the same arrays.
    again = LandmarkArrays.from_frames(lm.frames())
    assert np.array_equal(again.left_hand.found, lm.left_hand.found)
    assert np.allclose(again.left_hand.image, lm.left_hand.image)
    # The bundled sample (a file from before hands) has none: no hand arrays at all.
    _, old = read_landmark_arrays(SAMPLE_RECORDING)
    assert old.left_hand is None and old.right_hand is None
    assert all(f.left_hand is None and f.right_hand is None for f in old.frames())


def test_a_frame_whose_t_goes_backwards_takes_its_hands_with_it(tmp_path):
    """The bulk reader drops a frame whose t goes back after the block is parsed: the hand arrays
    must stay aligned with the frames that remain."""
    frames = _frames_with_hands(6)
    frames[3] = LandmarkFrame(0.0, frames[3].world, frames[3].image, left_hand=frames[3].left_hand,
                              right_hand=frames[3].right_hand)
    p = _write(tmp_path / "back.landmarks.jsonl", frames)
    for read in (read_landmark_file, read_landmark_file_by_lines):
        report = ReadReport()
        _, got = read(p, report)
        assert [n for n, _ in report.skipped] == [5]
        kept = frames[:3] + frames[4:]
        for a, b in zip(kept, got, strict=True):
            _same_hand(a.left_hand, b.left_hand)
            _same_hand(a.right_hand, b.right_hand)


BAD_HANDS = [
    ({"image": [[0.5, 0.5, 0.0]] * 20}, "left_hand: image: expected 21 rows"),
    ({"world": [[0.0, 0.0, 0.0]] * 21}, "left_hand: missing 'image'"),
    ({"image": [[0.5, 0.5, 0.0]] * 20 + [[0.5, "x", 0.0]]}, "left_hand: image: expected 21 rows of numbers"),
    ({"image": [[0.5, 0.5, 0.0]] * 21, "world": [[0.0, 0.0, 0.0]] * 20 + [[0.0, 5.0, 0.0]]},
     "left_hand: world: points farther than 1 m"),
    ({"image": [[0.5, 0.5, 0.0]] * 20 + [[1e200, 0.5, 0.0]]}, "left_hand: image: points far outside the frame"),
    ({"image": [[0.5, 0.5, 0.0]] * 21, "presence": 1.5}, "left_hand: 'presence' must be a number in [0, 1]"),
    ({"image": [[0.5, 0.5, 0.0]] * 21, "handedness": True}, "left_hand: 'handedness' must be a number in [0, 1]"),
    ([1, 2, 3], "left_hand: not a JSON object"),
]


@pytest.mark.parametrize("hand,why", BAD_HANDS, ids=[w for _, w in BAD_HANDS])
def test_a_bad_hand_is_one_skipped_line_naming_its_number(tmp_path, hand, why):
    frames = _frames_with_hands(4)
    p = _write(tmp_path / "bad.landmarks.jsonl", frames)
    lines = p.read_text().splitlines(keepends=True)
    obj = json.loads(lines[3])                  # frame 2 (file line 3... the header is line 1)
    obj["left_hand"] = hand
    lines[3] = json.dumps(obj) + "\n"
    p.write_text("".join(lines))
    for read in (read_landmark_file, read_landmark_file_by_lines):
        report = ReadReport()
        _, got = read(p, report)
        assert len(got) == 3
        assert [n for n, _ in report.skipped] == [4]
        assert report.skipped[0][1].startswith(why), report.skipped
        assert report.lines(p) == [f"{p}:4: skipped: {report.skipped[0][1]}"]


def test_null_hands_and_a_hand_without_scores_are_fine(tmp_path):
    p = tmp_path / "n.landmarks.jsonl"
    pts = [[0.5, 0.5]] * 21                    # x, y only: z is 0
    p.write_text(json.dumps({"format": "posebridge.landmarks", "version": 1}) + "\n"
                 + json.dumps({"t": 0.0, "world": None, "left_hand": None, "right_hand": {"image": pts}}) + "\n")
    for read in (read_landmark_file, read_landmark_file_by_lines):
        report = ReadReport()
        _, (f,) = read(p, report)
        assert not report.skipped and f.left_hand is None and f.world is None
        h = f.right_hand
        assert h.world is None and h.presence == 1.0 and h.right_score is None and np.all(h.image[:, 2] == 0)


def test_convert_reports_a_bad_hand_with_its_line_and_keeps_the_rest(tmp_path):
    frames = _frames_with_hands(10)
    p = _write(tmp_path / "in.landmarks.jsonl", frames)
    lines = p.read_text().splitlines(keepends=True)
    obj = json.loads(lines[5])
    obj["right_hand"] = {"image": [[0.5, 0.5, float("nan")]] * 21}
    lines[5] = json.dumps(obj) + "\n"           # json writes NaN as the literal NaN
    p.write_text("".join(lines))
    out = tmp_path / "out.landmarks.jsonl"
    r = subprocess.run([sys.executable, "-m", "posebridge.cli", "convert", str(p), "-o", str(out)],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    assert f"{p}:6: skipped: right_hand: image: contains NaN or infinite values" in r.stderr
    assert "Traceback" not in r.stderr
    _, got = read_landmark_file(out)
    kept = frames[:4] + frames[5:]
    assert len(got) == len(kept)
    for a, b in zip(kept, got):
        _same_hand(a.left_hand, b.left_hand)
        _same_hand(a.right_hand, b.right_hand)


# ---- the pipeline keeps them -------------------------------------------------------------------
class SeeingSolver(Solver):
    """The real solver, remembering the frames it was handed."""

    def __init__(self, skel):
        self.seen: list[LandmarkFrame] = []
        super().__init__(skel)                  # (solves one empty frame to warm up)

    def solve(self, frame):
        self.seen.append(frame)
        return super().solve(frame)


def test_a_replay_hands_every_hand_to_the_solver_and_the_recorder(tmp_path):
    frames = _frames_with_hands(30)
    src = _write(tmp_path / "in.landmarks.jsonl", frames)
    rec_path = tmp_path / "rec.landmarks.jsonl"
    recs = make_recorders([str(rec_path)], skeleton=SKEL, avatar=None, avatar_label="default", mirror=False,
                          source="in", fps=30.0)
    solver = SeeingSolver(SKEL)
    res = Pipeline(LandmarkReplay(src), solver, [], recs, None, Telemetry(),
                   PipelineConfig(speed=8.0, log_interval=0)).run(30)
    assert res.reason == "end"
    seen = {round(f.t, 6): f for f in solver.seen[1:]}
    assert len(seen) == len(frames)             # a paced replay at 8x: no frame dropped on this clip
    for a in frames:
        b = seen[round(a.t, 6)]
        _same_hand(a.left_hand, b.left_hand)
        _same_hand(a.right_hand, b.right_hand)
    _, rec = read_landmark_file(rec_path)
    by_t = {round(f.t, 6): f for f in rec}
    for a in frames:
        b = by_t[round(a.t, 6)]
        _same_hand(a.left_hand, b.left_hand)
        _same_hand(a.right_hand, b.right_hand)


def test_an_invalid_hand_from_inference_is_dropped_and_the_body_kept():
    rng = np.random.default_rng(3)
    good, bad = _hand(rng), _hand(rng)
    bad.image[7, 1] = np.nan
    body = read_landmark_file(SAMPLE_RECORDING)[1][0]
    f, dropped = drop_bad_hands(LandmarkFrame(1.0, body.world, body.image, left_hand=good, right_hand=bad))
    assert dropped and f.left_hand is good and f.right_hand is None and f.world is body.world
    f, dropped = drop_bad_hands(LandmarkFrame(1.0, body.world, None, left_hand=good))
    assert not dropped and f.left_hand is good
    short = HandLandmarks(np.zeros((20, 3)), None)
    assert drop_bad_hands(LandmarkFrame(1.0, None, None, right_hand=short))[0].right_hand is None


# ---- --no-hands and the config key -------------------------------------------------------------
def _run_settings(argv: list[str], toml: str | None = None, tmp_path: Path | None = None):
    import argparse

    from posebridge import config as cfgmod
    from posebridge import run
    p = argparse.ArgumentParser()
    run.add_run_arguments(p)
    if toml is not None:
        (tmp_path / "c.toml").write_text(toml)
        argv = [*argv, "--config", str(tmp_path / "c.toml")]
    return cfgmod.resolve(p.parse_args(argv))


@pytest.mark.parametrize("argv, toml, want", [
    ([], None, True),
    (["--no-hands"], None, False),
    ([], "hands = false\n", False),
    ([], "hands = true\n", True),
    (["--no-hands"], "hands = true\n", False),          # the flag wins over the file
])
def test_no_hands_and_the_config_key_reach_the_solver_config(tmp_path, argv, toml, want):
    from posebridge import run
    s = _run_settings(argv, toml, tmp_path)
    assert s.hands is want
    assert run.solver_config(s).hands is want


def test_convert_and_batch_take_no_hands():
    import argparse

    from posebridge import batch, convert
    p = argparse.ArgumentParser()
    convert.add_convert_arguments(p)
    assert convert.solver_config(p.parse_args(["a.mp4", "-o", "a.pose.jsonl", "--no-hands"])).hands is False
    assert convert.solver_config(p.parse_args(["a.mp4", "-o", "a.pose.jsonl"])).hands is True
    b = argparse.ArgumentParser()
    batch.add_batch_arguments(b)
    args = b.parse_args(["in", "-o", "out", "--no-hands"])
    assert batch.batch_options(args)["no_hands"] is True


def test_a_bad_hands_setting_is_one_line(tmp_path):
    from posebridge.errors import UserError     # a config error is one line for the user (ConfigError)
    with pytest.raises(UserError, match=r"setting 'hands' must be bool, not 'no'"):
        _run_settings([], 'hands = "no"\n', tmp_path)


class MadeEstimator:
    """Stands in for PoseEstimator where only how it is built is under test."""

    made: list[dict] = []

    def __init__(self, **kw):
        MadeEstimator.made.append(kw)

    def reset(self):
        pass

    def close(self):
        pass


def test_every_estimator_builder_passes_hands_false(monkeypatch):
    import posebridge.inference
    from posebridge import convert, run
    from posebridge import sources as src
    monkeypatch.setattr(posebridge.inference, "PoseEstimator", MadeEstimator)
    MadeEstimator.made = []
    run._estimator(_run_settings(["--no-hands"]), "x")
    run._estimator(_run_settings([]), "x")
    convert.EstimatorCache(1, "cpu", hands=False).get("video", False)
    convert.EstimatorCache(1, "cpu").get("video", False)
    src.load_estimator("video", 1, "cpu", smooth=False, hands=False)
    # Off: hands=False, always; on: the estimator's default (which tracks them).
    assert [kw.get("hands", True) for kw in MadeEstimator.made] == [False, True, False, True, False]


def test_the_real_estimator_without_hands_loads_no_hand_model():
    inference = pytest.importorskip("posebridge.inference")
    from posebridge import sources as src
    try:
        est = src.load_estimator("video", 1, "cpu", smooth=False, hands=False)
    except src.SourceUnavailable as exc:
        pytest.skip(f"no pose models here: {exc}")
    try:
        assert isinstance(est, inference.PoseEstimator) and est.hands is None
    finally:
        est.close()


@pytest.mark.parametrize("flags, want", [([], True), (["--no-hands"], False)])
def test_hello_and_status_say_whether_hands_are_on(tmp_path, flags, want):
    import asyncio
    import signal

    from websockets.asyncio.client import connect

    from test_run import EXE, _env, _get, _read_banner
    p = subprocess.Popen(EXE + ["run", "--source", str(SAMPLE_RECORDING), "--no-vmc", "--ws", "127.0.0.1:0",
                                "--duration", "30", "--log-interval", "0", *flags],
                         cwd=tmp_path, env=_env(), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                         bufsize=1)
    try:
        viewer = next(line for line in _read_banner(p) if line.strip().startswith("viewer")).split()
        base, stream = viewer[1].rstrip("/"), viewer[3]

        async def first_message():
            async with connect(stream) as ws:
                return json.loads(await asyncio.wait_for(ws.recv(), 10))

        hello = asyncio.run(first_message())
        status, body, _ = _get(base + "/status")
        p.send_signal(signal.SIGTERM)
        _, err = p.communicate(timeout=20)
    finally:
        if p.poll() is None:
            p.kill()
    assert p.returncode == 0, err
    assert hello["type"] == "hello" and hello["hands"] is want
    assert status == 200 and json.loads(body)["hands"] is want


# ---- a landmark file's hands reach the solver: convert and run, against finger ground truth -----
def _finger_truth_file(tmp_path: Path, n: int = 60):
    """The sample's first ``n`` tracked frames with both hands from ground truth: random finger
    poses within anatomical limits (core.synth_hands) → forward kinematics on the default
    avatar's own finger joints → MediaPipe hand world points. Returns (file, skeleton, the true
    local rotations (n, B, 4))."""
    from posebridge.core import quat, synth_hands
    skel = default_skeleton()
    frames = [f for f in read_landmark_file(SAMPLE_RECORDING)[1] if f.world is not None][:n]
    local = synth_hands.random_fingers(skel, np.tile(quat.IDENTITY, (len(frames), len(skel.names), 1)),
                                       np.random.default_rng(RNG_SEED))
    wl, wr = synth_hands.hand_world(skel, local, "left"), synth_hands.hand_world(skel, local, "right")
    img = np.full((21, 3), 0.5)
    out = [LandmarkFrame(f.t, f.world, f.image, left_hand=HandLandmarks(img, wl[i], 0.99, 0.01),
                         right_hand=HandLandmarks(img, wr[i], 0.99, 0.99)) for i, f in enumerate(frames)]
    return _write(tmp_path / "truth.landmarks.jsonl", out), skel, local


def _finger_errors(skel, truth: np.ndarray, poses) -> np.ndarray:
    """Degrees between each finger bone's direction (its rest direction turned by its local
    rotation, in its parent's frame) solved and true, over every frame and finger bone."""
    from posebridge.core import quat, synth_hands
    errs = []
    for side in synth_hands.SIDES:
        for name, (rest_dir, _, _) in synth_hands.rest_axes(skel, side).items():
            want = quat.rotate(truth[:len(poses), skel.index[name]], rest_dir)
            got = quat.rotate(np.stack([p.rotation(name) for p in poses]), rest_dir)
            errs.append(np.degrees(np.arccos(np.clip(np.sum(want * got, axis=-1), -1, 1))))
    return np.concatenate(errs)


@pytest.mark.parametrize("how", ["convert", "run"])
def test_the_files_hands_drive_the_fingers_and_no_hands_turns_them_off(tmp_path, how):
    from posebridge.protocols.pose_file import read_pose_file
    src, skel, truth = _finger_truth_file(tmp_path)
    result = {}
    for flags in ([], ["--no-hands"]):
        out = tmp_path / f"out{len(flags)}.pose.jsonl"
        if how == "convert":
            argv = ["convert", str(src), "-o", str(out), "--smoothing", "off", *flags]
        else:
            argv = ["run", "--source", str(src), "--no-vmc", "--no-ws", "--record", str(out), "--smoothing", "off",
                    "--speed", "4", "--log-interval", "0", *flags]
        r = subprocess.run([sys.executable, "-m", "posebridge.cli", *argv], capture_output=True, text=True,
                           timeout=300)
        assert r.returncode == 0, r.stderr
        _, poses = read_pose_file(out)
        assert poses and all(n in poses[0].bones for n in skel.names if "Index" in n)
        if how == "run":            # a live replay may drop a frame: compare the frames recorded
            by_t = {round(float(f), 6): i for i, f in enumerate(
                [fr.t for fr in read_landmark_file(src)[1]])}
            idx = [by_t[round(p.t, 6)] for p in poses]
            err = _finger_errors(skel, truth[idx], poses)
        else:
            assert len(poses) == len(truth)
            err = _finger_errors(skel, truth, poses)
        result[bool(flags)] = (float(np.median(err)), float(np.percentile(err, 95)))
    print(f"{how}: finger direction error median/p95 with hands {result[False]}, --no-hands {result[True]}")
    # The bar for clean synthetic hands; without hands the fingers do not follow.
    assert result[False][0] <= 1.0 and result[False][1] <= 3.0
    assert result[True][0] > 10.0


@pytest.mark.parametrize("cmd", ["run", "convert", "batch"])
def test_help_lists_no_hands(cmd):
    r = subprocess.run([sys.executable, "-m", "posebridge.cli", cmd, "--help"], capture_output=True, text=True,
                       timeout=60)
    assert r.returncode == 0 and "--no-hands" in r.stdout
    assert "no hand tracking" in " ".join(r.stdout.split())


def test_the_pipeline_skips_an_invalid_hand_from_inference_and_records_the_rest(tmp_path):
    """An estimator whose right hand is NaN in every third frame: those hands are dropped and
    counted (bad_hands), every other hand and every body reaches the landmark journal."""
    from test_pipeline import FakeVideo

    frames = _frames_with_hands(30)

    class HandsEstimator:
        bad = 0

        def process(self, image, t):
            i = int(image[0, 0, 0])
            f = frames[i]
            right = f.right_hand
            if i % 3 == 0 and right is not None:
                right = HandLandmarks(np.full((21, 3), np.nan), None, 0.9, 0.9)
                self.bad += 1
            return LandmarkFrame(t, f.world, f.image, left_hand=f.left_hand, right_hand=right)

        def close(self):
            pass

    rec_path = tmp_path / "rec.landmarks.jsonl"
    recs = make_recorders([str(rec_path)], skeleton=SKEL, avatar=None, avatar_label="default", mirror=False,
                          source="fake", fps=30.0)
    tel, est = Telemetry(), HandsEstimator()
    res = Pipeline(FakeVideo(len(frames), 30.0), Solver(SKEL), [], recs, est, tel,
                   PipelineConfig(log_interval=0)).run(30)
    assert res.reason == "end"
    _, rec = read_landmark_file(rec_path)
    assert est.bad >= 3 and tel.counters.get("bad_hands", 0) == est.bad
    assert len(rec) >= len(frames) - 3          # (latest-wins hand-offs may skip a frame on a busy machine)
    by_t = {round(f.t, 6): i for i, f in enumerate(frames)}
    for f in rec:
        i = by_t[round(f.t, 6)]
        assert f.world is not None
        _same_hand(frames[i].left_hand, f.left_hand)
        _same_hand(None if i % 3 == 0 else frames[i].right_hand, f.right_hand)


def test_convert_writes_the_hands_of_a_video_and_none_with_no_hands(tmp_path):
    """Real inference on the bundled squats clip: the landmark file holds hands (a hand's wrist
    point where BlazePose puts that side's wrist, so the sides are the person's own), and with
    --no-hands none (its header says which parts it has)."""
    pytest.importorskip("posebridge.inference")
    from posebridge import sources as src
    try:
        src.load_estimator("video", 1, "cpu", smooth=False).close()
    except src.SourceUnavailable as exc:
        pytest.skip(f"no hand models here: {exc}")
    video = Path(SAMPLE_RECORDING).with_name("pose_squats.mp4")
    got = {}
    for flags in ([], ["--no-hands"]):
        out = tmp_path / f"v{len(flags)}.landmarks.jsonl"
        r = subprocess.run([sys.executable, "-m", "posebridge.cli", "convert", str(video), "-o", str(out), *flags],
                           capture_output=True, text=True, timeout=600)
        assert r.returncode == 0, r.stderr
        got[bool(flags)] = read_landmark_file(out)
    header, frames = got[False]
    # (the face is tracked by default too: issue 16)
    assert header.extra["parts"] == ["pose", "hands", "face"] and got[True][0].extra["parts"] == ["pose", "face"]
    assert all(f.left_hand is None and f.right_hand is None for f in got[True][1])
    near = 0
    for f in frames:
        for hand, wrist in ((f.left_hand, 15), (f.right_hand, 16)):     # BlazePose left/right wrist
            if hand is None or f.image is None:
                continue
            assert hand.world is not None and hand.world.shape == (21, 3) and 0.0 <= hand.presence <= 1.0
            near += np.hypot(*(hand.image[0, :2] - f.image[wrist, :2])) < 0.05
    found = sum((f.left_hand is not None) + (f.right_hand is not None) for f in frames)
    print(f"{len(frames)} frames, {found} hands, {near} with the wrist within 5 % of the frame of the body's")
    assert found >= len(frames) and near >= 0.9 * found

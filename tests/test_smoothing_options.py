"""The smoothing options as users reach them (issue 11): ``--smoothing``, ``--no-smoothing``,
``--smoothing-lag``, ``--smoothing-strength`` and their TOML keys, down to the SolverConfig that
``run`` and ``convert`` build; the settings in the hello message and ``/status`` of a real run;
one filter stage (the estimator's MediaPipe filter off in ``run`` and wherever the solver smooths);
the pipeline with a solver whose fixed lag holds poses back; bad values as one line.

The filter itself is tested with the solver; here the oracle is the user's request (what was
asked for must be what the solver is given) and, for ``convert``, the output files themselves.
"""
from __future__ import annotations

import argparse
import asyncio
import json
import signal
import subprocess
import threading
from collections import deque

import pytest
from websockets.asyncio.client import connect

import posebridge.inference
import posebridge.inference.graph
import posebridge.inference.sources
from posebridge import cli
from posebridge import config as cfgmod
from posebridge import convert, run
from posebridge import sources as src
from posebridge.errors import UserError
from posebridge.pipeline import Pipeline, PipelineConfig
from posebridge.recorders import make_recorders
from posebridge.sources import SAMPLE_RECORDING, LandmarkReplay
from posebridge.telemetry import Telemetry
from posebridge.core.solver import Solver, SolverConfig
from posebridge.protocols.landmarks_file import read_landmark_file
from posebridge.protocols.pose_file import read_pose_file
from test_pipeline import SKEL, Collect, _clip
from test_run import EXE, _env, _get, _read_banner

SAMPLE = read_landmark_file(SAMPLE_RECORDING)[1]


def _run_args(argv: list[str]) -> argparse.Namespace:
    p = argparse.ArgumentParser()
    run.add_run_arguments(p)
    return p.parse_args(argv)


def _convert_args(argv: list[str]) -> argparse.Namespace:
    p = argparse.ArgumentParser()
    convert.add_convert_arguments(p)
    return p.parse_args(["in.landmarks.jsonl", "-o", "out.pose.jsonl", *argv])


def _smoothing(cfg: SolverConfig) -> tuple[str, int, float]:
    return cfg.smoothing, cfg.smoothing_lag, cfg.smoothing_strength


# ---- run: flags and TOML keys → SolverConfig -----------------------------------------------------
@pytest.mark.parametrize("argv, toml, want", [
    ([], None, ("live", 0, 1.0)),
    (["--smoothing", "off"], None, ("off", 0, 1.0)),
    (["--no-smoothing"], None, ("off", 0, 1.0)),
    (["--smoothing", "live", "--smoothing-lag", "2", "--smoothing-strength", "0.5"], None, ("live", 2, 0.5)),
    ([], 'smoothing = "live"\nsmoothing-lag = 1\nsmoothing-strength = 0.5\n', ("live", 1, 0.5)),
    ([], 'smoothing = "off"\n', ("off", 0, 1.0)),
    ([], "no-smoothing = true\n", ("off", 0, 1.0)),
    ([], "smoothing_strength = 2\n", ("live", 0, 2.0)),            # a TOML integer is a number too
    (["--smoothing", "live"], "no-smoothing = true\n", ("live", 0, 1.0)),   # the flag overrides the file
    (["--no-smoothing"], 'smoothing = "live"\nsmoothing-lag = 3\n', ("off", 3, 1.0)),
    (["--smoothing-lag", "0"], "smoothing-lag = 2\n", ("live", 0, 1.0)),
])
def test_run_flags_and_config_keys_reach_the_solver_config(tmp_path, argv, toml, want):
    if toml is not None:
        (tmp_path / "c.toml").write_text(toml)
        argv = ["--config", str(tmp_path / "c.toml"), *argv]
    s = cfgmod.resolve(_run_args(argv))
    cfg = run.solver_config(s)
    assert _smoothing(cfg) == want
    assert s.no_smoothing == (want[0] == "off")    # the old key keeps telling the truth


def test_run_keeps_mirror_and_refuses_offline_and_contradictions():
    s = cfgmod.resolve(_run_args(["--mirror", "--smoothing", "off"]))
    assert run.solver_config(s).mirror
    with pytest.raises(UserError, match="posebridge convert"):
        run.solver_config(cfgmod.resolve(_run_args(["--smoothing", "offline"])))
    with pytest.raises(Exception, match="contradicts"):
        cfgmod.resolve(_run_args(["--smoothing", "live", "--no-smoothing"]))


def test_help_lists_the_choices_and_what_they_do():
    for cmd, choices in (("run", "{live,off}"), ("convert", "{offline,live,off}")):
        p = subprocess.run(EXE + [cmd, "--help"], env=_env(), capture_output=True, text=True, timeout=60)
        assert p.returncode == 0, p.stderr
        text = " ".join(p.stdout.split())     # argparse wraps the help text
        assert f"--smoothing {choices}" in text and "--no-smoothing" in text
        assert "N frames of fixed lag, smoother, N frames later" in text
        assert "lower = smoother, more lag" in text


@pytest.mark.parametrize("cmd, args, toml, needle", [
    ("run", ["--smoothing-lag", "7"], None, "from 0 to 3, not 7"),
    ("run", ["--smoothing-lag", "-1"], None, "from 0 to 3, not -1"),
    ("run", ["--smoothing-strength", "0"], None, "above 0"),
    ("run", ["--smoothing-strength", "-0.5"], None, "above 0"),
    ("run", ["--smoothing-strength", "nan"], None, "above 0"),
    ("run", ["--smoothing", "kalman"], None, "choose live or off"),
    ("run", ["--smoothing", "offline"], None, "posebridge convert"),
    ("run", [], "smoothing-lag = 7\n", "from 0 to 3, not 7"),
    ("run", [], 'smoothing-strength = "strong"\n', "setting 'smoothing-strength' must be"),
    ("convert", ["--smoothing-lag", "4"], None, "from 0 to 3, not 4"),
    ("convert", ["--smoothing-strength", "0"], None, "above 0"),
    ("convert", ["--smoothing", "kalman"], None, "choose live, offline, off"),
    ("convert", ["--no-smoothing", "--smoothing", "offline"], None, "contradicts"),
])
def test_bad_values_are_one_line_and_the_usual_exit_code(tmp_path, cmd, args, toml, needle):
    if cmd == "run":
        argv = ["run", "--no-vmc", "--no-ws", "--source", str(SAMPLE_RECORDING), *args]
        if toml is not None:
            (tmp_path / "c.toml").write_text(toml)
            argv += ["--config", str(tmp_path / "c.toml")]
    else:
        argv = ["convert", str(SAMPLE_RECORDING), "-o", str(tmp_path / "x.pose.jsonl"), *args]
    p = subprocess.run(EXE + argv, cwd=tmp_path, env=_env(), capture_output=True, text=True, timeout=60)
    lines = [l for l in p.stderr.splitlines() if l.strip()]
    assert p.returncode == 2, p.stderr          # what every other bad setting of these commands exits with
    assert len(lines) == 1 and needle in lines[0], p.stderr
    assert "Traceback" not in p.stderr
    assert not (tmp_path / "x.pose.jsonl").exists()


# ---- run: the settings are reported --------------------------------------------------------------
def test_hello_and_status_carry_the_smoothing_settings(tmp_path):
    p = subprocess.Popen(EXE + ["run", "--source", str(SAMPLE_RECORDING), "--no-vmc", "--ws", "127.0.0.1:0",
                                "--duration", "30", "--log-interval", "0",
                                "--smoothing-lag", "1", "--smoothing-strength", "0.5"],
                         cwd=tmp_path, env=_env(), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                         bufsize=1)
    want = {"mode": "live", "lag": 1, "strength": 0.5}
    try:
        viewer_line = next(l for l in _read_banner(p) if l.strip().startswith("viewer")).split()
        base, stream = viewer_line[1].rstrip("/"), viewer_line[3]

        async def first_message():
            async with connect(stream) as ws:
                return json.loads(await asyncio.wait_for(ws.recv(), 10))

        hello = asyncio.run(first_message())
        status, body, _ = _get(base + "/status")
        st = json.loads(body)
        p.send_signal(signal.SIGTERM)      # a clean stop, sooner than --duration
        out, err = p.communicate(timeout=20)
    finally:
        if p.poll() is None:
            p.kill()
    assert p.returncode == 0, err
    assert hello["type"] == "hello" and hello["smoothing"] == want
    assert hello["status"]["smoothing"] == want
    # The existing keys stay as they were.
    assert hello["format"] and hello["space"] == "vrm1-normalized" and len(hello["hips_rest"]) == 3
    assert status == 200 and st["smoothing"] == want
    assert "fps" in st and "latency_ms" in st and "ws" in st and st["source_kind"] == "landmarks"


# ---- one filter stage -----------------------------------------------------------------------------
def test_run_turns_the_estimators_own_filter_off(monkeypatch):
    """Every way ``run`` loads the estimator (a named camera, the default camera) asks for raw
    landmarks: the solver filters once."""
    asked = []
    monkeypatch.setattr(src, "load_estimator", lambda mode, threads, provider, smooth: asked.append(smooth) or "est")
    monkeypatch.setattr(src, "probe_camera", lambda index=0, fps=None: (True, ""))
    for spec in ("camera:0", None):
        _, est, _, _ = run.choose_source(cfgmod.RunSettings(source=spec))
        assert est == "est"
    assert asked == [False, False]


class FakeEstimator:
    """Stands in for PoseEstimator: remembers how it was made, answers with the sample's frames."""

    made: list[dict] = []

    def __init__(self, **kw):
        FakeEstimator.made.append(kw)
        self.n = 0

    def process(self, img, t):
        f = SAMPLE[self.n % len(SAMPLE)]
        self.n += 1
        return type(f)(t, f.world, f.image)

    def close(self):
        pass


@pytest.mark.parametrize("output, args, smooth", [
    ("x.landmarks.jsonl", [], True),                        # MediaPipe-compatible landmarks: its exact filter
    ("x.landmarks.jsonl", ["--smoothing", "live"], True),
    ("x.landmarks.jsonl", ["--smoothing", "off"], False),
    ("x.landmarks.jsonl", ["--no-smoothing"], False),
    ("x.pose.jsonl", [], False),                            # the solver smooths: raw landmarks in
    ("x.pose.jsonl", ["--smoothing", "live"], False),
    ("x.bvh", [], False),
    ("x.vrma", ["--no-smoothing"], False),
])
def test_convert_filters_landmarks_in_the_estimator_only_for_landmark_files(tmp_path, monkeypatch, output, args,
                                                                            smooth):
    frames = tmp_path / "frames"        # a folder of images, as far as convert can tell
    frames.mkdir()
    FakeEstimator.made = []
    monkeypatch.setattr(posebridge.inference, "PoseEstimator", FakeEstimator, raising=False)
    monkeypatch.setattr(posebridge.inference.graph, "PoseEstimator", FakeEstimator)
    monkeypatch.setattr(posebridge.inference.sources, "open_frame_source",
                        lambda spec, fps=None: ((i / 30, None) for i in range(20)))
    assert cli.main(["convert", str(frames), "-o", str(tmp_path / output), *args]) == 0
    assert [kw["smooth"] for kw in FakeEstimator.made] == [smooth]
    assert (tmp_path / output).stat().st_size > 0


# ---- convert: defaults, judged by the files it writes ---------------------------------------------
def test_convert_defaults_to_offline_and_no_smoothing_is_off(tmp_path):
    assert _smoothing(convert.solver_config(_convert_args([]))) == ("offline", 0, 1.0)
    assert _smoothing(convert.solver_config(_convert_args(["--no-smoothing"]))) == ("off", 0, 1.0)
    assert _smoothing(convert.solver_config(_convert_args(["--smoothing", "live", "--smoothing-lag", "2",
                                                           "--smoothing-strength", "3"]))) == ("live", 2, 3.0)
    cfg = convert.solver_config(_convert_args(["--mirror", "--no-grounding"]))
    assert cfg.mirror and not cfg.grounding

    def out(name: str, *args: str) -> list:
        path = tmp_path / f"{name}.pose.jsonl"
        assert cli.main(["convert", str(SAMPLE_RECORDING), "-o", str(path), *args]) == 0
        return [json.loads(l) for l in path.read_text().splitlines()]

    default, offline = out("default"), out("offline", "--smoothing", "offline")
    no_smoothing, off = out("no", "--no-smoothing"), out("off", "--smoothing", "off")
    assert default == offline and no_smoothing == off
    assert default[1:] != off[1:]        # the sample is real MediaPipe output: smoothing changes it
    assert len(default) == len(off) == len(SAMPLE) + 1     # a pose for every frame (plus the header)


# ---- the pipeline with a lagging solver -----------------------------------------------------------
class LaggedSolver:
    """A solver with a fixed lag of ``lag`` frames, as ``Solver`` with ``smoothing_lag``: None
    while the lag fills, then each call gives the pose of ``lag`` frames before; ``flush`` the
    rest. Built on the real solver, so the poses are real ones."""

    def __init__(self, lag: int):
        self.inner = Solver(SKEL, SolverConfig(smoothing="off"))
        self.lag = lag
        self.held: deque = deque()
        self.flushed = 0

    def solve(self, frame):
        self.held.append(self.inner.solve(frame))
        return self.held.popleft() if len(self.held) > self.lag else None

    def flush(self):
        out = list(self.held)
        self.held.clear()
        self.flushed += len(out)
        return out


def test_pipeline_sends_what_the_lag_releases_and_records_every_frame(tmp_path):
    n, lag = 45, 2
    path = _clip(tmp_path, n)
    out = Collect()
    recs = make_recorders([str(tmp_path / "a.pose.jsonl"), str(tmp_path / "a.landmarks.jsonl")], skeleton=SKEL,
                          avatar=None, avatar_label="default", mirror=False, source="clip", fps=30.0)
    solver = LaggedSolver(lag)
    pipe = Pipeline(LandmarkReplay(path), solver, [out], recs, None, Telemetry(),
                    PipelineConfig(log_interval=0))
    res = pipe.run(20)
    assert res.reason == "end" and not res.recorder_errors and res.error is None
    c = pipe.telemetry.counters
    assert c["held"] == lag and c["solved"] == n - lag and solver.flushed == lag
    assert not any(k.startswith("dropped") or k == "solve_errors" for k in c), c
    assert "held" not in pipe.telemetry.summary_line()     # not a fault
    src_t = [f.t for f in read_landmark_file(path)[1]]
    # Live outputs: every pose the lag released, in order (the held tail is not sent late).
    assert [t for t, _, _ in out.got] == pytest.approx(src_t[:n - lag], abs=1e-6)
    # Recordings: every frame, the flushed tail included, each pose at its own frame's time.
    _, poses = read_pose_file(tmp_path / "a.pose.jsonl")
    _, lms = read_landmark_file(tmp_path / "a.landmarks.jsonl")
    assert [p.t for p in poses] == pytest.approx(src_t, abs=1e-6) and len(lms) == n


def test_pipeline_flushes_the_lag_into_recordings_on_stop(tmp_path):
    path = _clip(tmp_path, 150)
    recs = make_recorders([str(tmp_path / "s.pose.jsonl"), str(tmp_path / "s.landmarks.jsonl")], skeleton=SKEL,
                          avatar=None, avatar_label="default", mirror=False, source="clip", fps=30.0)
    solver = LaggedSolver(3)
    pipe = Pipeline(LandmarkReplay(path), solver, [Collect()], recs, None, Telemetry(), PipelineConfig(log_interval=0))
    threading.Timer(0.6, pipe.stop).start()
    res = pipe.run()
    assert res.reason == "stopped"
    _, poses = read_pose_file(tmp_path / "s.pose.jsonl")
    _, lms = read_landmark_file(tmp_path / "s.landmarks.jsonl")
    assert solver.flushed == 3 and len(poses) == len(lms) > 3
    assert [p.t for p in poses] == pytest.approx([f.t for f in lms], abs=1e-6)

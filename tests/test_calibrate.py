"""Calibrate on demand (issue 17, item 2): ``POST /calibrate`` on a running ``posebridge run`` and
``posebridge calibrate`` make the daemon forget the tilt evidence and estimate it afresh, the
solve thread doing it (the pipeline's request hand-off); /status shows the estimate restarted
(``recalibrated`` counted, the estimate back to ``floor`` near the true pitch afterwards). The
walk is tests/world_eval.py's CMU 01_01 seen by a camera 1 m up pitched 20° down."""
from __future__ import annotations

import json
import socket
import subprocess
import time
import urllib.error
import urllib.request
from http import HTTPStatus
from pathlib import Path

import pytest

from posebridge.core import tilt
from posebridge.ws_policy import Policy
from test_run import EXE, Receiver, _env, _get, _read_banner, _start, _stop
from world_eval import write_walk

TOKEN = "s3cret"


@pytest.fixture(scope="module")
def walk(tmp_path_factory) -> Path:
    path = tmp_path_factory.mktemp("walk") / "walk.landmarks.jsonl"
    write_walk(path, pitch_deg=20.0)
    return path


def _calibrate_cli(cwd: Path, *args: str) -> subprocess.CompletedProcess:
    return subprocess.run(EXE + ["calibrate", *args], cwd=cwd, env=_env(), capture_output=True, text=True,
                          timeout=60)


def _post(url: str) -> tuple[int, str]:
    req = urllib.request.Request(url, data=b"", method="POST")
    try:
        with urllib.request.urlopen(req, timeout=5.0) as r:
            return r.status, r.read().decode()
    except urllib.error.HTTPError as exc:
        return exc.code, exc.read().decode()


def _status(base: str) -> dict:
    return json.loads(_get(f"{base}/status?token={TOKEN}")[1])


def _wait_status(base: str, ok, timeout: float) -> dict:
    end = time.monotonic() + timeout
    while True:
        st = _status(base)
        if ok(st) or time.monotonic() > end:
            return st
        time.sleep(0.2)


def _daemon(tmp: Path, src: Path, *extra: str):
    rx = Receiver()
    p = _start(["run", "--source", str(src), "--vmc", f"127.0.0.1:{rx.port}", "--ws", "127.0.0.1:0",
                "--token", TOKEN, *extra], tmp)
    banner = _read_banner(p, 60.0)
    viewer = next(line for line in banner if line.strip().startswith("viewer")).split()[1]
    base = viewer.split("?")[0].rstrip("/")
    return p, rx, base, int(base.rsplit(":", 1)[1])


def test_calibrate_restarts_the_estimate_of_a_running_daemon(tmp_path, walk):
    p, rx, base, port = _daemon(tmp_path, walk, "--duration", "20")
    try:
        before = _wait_status(base, lambda s: s["camera"]["tilt"]["floor_points"] >= 150, 10.0)
        t_before = time.monotonic()
        # The route: POST only, and the token like every other route.
        assert _post(f"{base}/calibrate")[0] == HTTPStatus.FORBIDDEN
        with pytest.raises(urllib.error.HTTPError) as got:
            _get(f"{base}/calibrate?token={TOKEN}")
        assert got.value.code == HTTPStatus.METHOD_NOT_ALLOWED
        assert _status(base)["counters"].get("recalibrated", 0) == 0   # refused requests did nothing
        r = _calibrate_cli(tmp_path, "--port", str(port), "--token", TOKEN)
        right_after = _status(base)
        elapsed = time.monotonic() - t_before
        # The new estimate converges again: the soles on the floor, the true pitch (its first floor
        # estimates, from the first few steps, may be off by several degrees).
        again = _wait_status(base, lambda s: s["camera"]["tilt"]["source"] == "floor"
                             and abs(s["camera"]["tilt"]["pitch_deg"] - 20.0) <= 4.0, 10.0)
        code, body = _post(f"{base}/calibrate?token={TOKEN}")
        _, err = p.communicate(timeout=30)
    finally:
        _stop(p, rx)
    assert p.returncode == 0, err
    assert before["camera"]["tilt"]["source"] == "floor" and before["camera"]["tilt"]["floor_points"] >= 150, \
        before["camera"]
    assert r.returncode == 0 and r.stderr == "", r
    line, = r.stdout.strip().splitlines()
    assert "recalibrating" in line and "pitch" in line, line
    # Restarted: counted once, the floor evidence forgotten (it counts afresh from zero), and the
    # applied tilt has not jumped away from the one before: it turns toward the new estimate at
    # most at the fast rate (the replay is paced: its time is the wall clock's) over the time the
    # calibrate command and the two status reads took.
    assert right_after["counters"]["recalibrated"] == 1, right_after["counters"]
    assert right_after["camera"]["tilt"]["floor_points"] < before["camera"]["tilt"]["floor_points"] / 2, \
        (before["camera"], right_after["camera"])
    turned = abs(right_after["camera"]["tilt"]["pitch_deg"] - before["camera"]["tilt"]["pitch_deg"])
    assert turned <= tilt.FAST_DEG_S * elapsed + 1.0, (turned, elapsed)
    assert again["camera"]["tilt"]["source"] == "floor", again["camera"]
    assert abs(again["camera"]["tilt"]["pitch_deg"] - 20.0) <= 4.0, again["camera"]
    answer = json.loads(body)
    assert code == 200 and answer["recalibrated"] is True and "tilt" in answer["camera"], answer


def test_calibrate_without_a_daemon_or_with_a_given_pitch_is_one_line(tmp_path, walk):
    with socket.socket() as s:      # a port nobody listens on
        s.bind(("127.0.0.1", 0))
        free = s.getsockname()[1]
    r = _calibrate_cli(tmp_path, "--port", str(free))
    assert r.returncode == 2 and r.stdout == "" and "no posebridge run answers" in r.stderr, r
    assert len(r.stderr.strip().splitlines()) == 1 and "Traceback" not in r.stderr, r.stderr
    p, rx, base, port = _daemon(tmp_path, walk, "--duration", "8", "--camera-pitch", "20")
    try:
        given = _calibrate_cli(tmp_path, "--port", str(port), "--token", TOKEN)
        no_token = _calibrate_cli(tmp_path, "--port", str(port))
        st = _status(base)
    finally:
        p.kill()
        p.communicate(timeout=30)
        _stop(p, rx)
    assert given.returncode == 2 and "--camera-pitch 20" in given.stderr, given
    assert len(given.stderr.strip().splitlines()) == 1, given.stderr
    assert no_token.returncode == 2 and "refused" in no_token.stderr and "token" in no_token.stderr, no_token
    assert len(no_token.stderr.strip().splitlines()) == 1, no_token.stderr
    assert st["camera"]["tilt"]["source"] == "given" and st["counters"].get("recalibrated", 0) == 0


def test_the_policy_lets_only_post_calibrate_change_state():
    pol = Policy("127.0.0.1", 8765, TOKEN)
    h = {"host": "127.0.0.1:8765"}
    assert pol.decide("POST", f"/calibrate?token={TOKEN}", h).route == "calibrate"
    assert pol.decide("POST", "/calibrate", h).status == HTTPStatus.FORBIDDEN
    for method, path in (("GET", "/calibrate"), ("POST", "/status"), ("POST", "/ws"), ("PUT", "/calibrate")):
        d = pol.decide(method, f"{path}?token={TOKEN}", h)
        assert d.route == "refuse" and d.status == HTTPStatus.METHOD_NOT_ALLOWED, (method, path, d)
    # Another web page cannot post it (browsers send Origin with a POST), even without a token.
    open_pol = Policy("127.0.0.1", 8765, None)
    assert open_pol.decide("POST", "/calibrate", {**h, "origin": "https://evil.example"}).status == HTTPStatus.FORBIDDEN
    assert open_pol.decide("POST", "/calibrate", {**h, "origin": "http://127.0.0.1:8765"}).route == "calibrate"

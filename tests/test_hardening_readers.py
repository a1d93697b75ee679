"""Hostile files and absurd values against the readers, the CLI and a live replay (issue 18).

Every command runs in a subprocess under an address-space limit (``prlimit --as``) so a reader that
regressed to allocating without bound fails there, not on the machine; its peak RSS is read with
``getrusage`` in a small wrapper process. Bad input must be one line on stderr and exit 2 (never a
traceback); a live session must survive one absurd value with every output finite.
"""
from __future__ import annotations

import asyncio
import json
import math
import os
import random
import re
import shutil
import socket
import subprocess
import sys
import threading
import time
import urllib.request
from pathlib import Path

import numpy as np
import pytest
from pythonosc.osc_packet import OscPacket

from posebridge.protocols import FormatError
from posebridge.protocols import landmarks_file as lf
from posebridge.protocols.glb import Glb, parse_glb, read_glb
from posebridge.protocols.journal import read_journal_end
from posebridge.protocols.landmarks_file import (ReadReport, read_landmark_arrays,
                                                 read_landmark_file_by_lines)
from posebridge.protocols.files import MAX_LINE
from posebridge.protocols.pose_file import read_pose_file
from posebridge.protocols.vrm import load_avatar, node_transforms

ROOT = Path(__file__).resolve().parents[1]
SAMPLE = ROOT / "recordings" / "sample.landmarks.jsonl"
ROBOT = ROOT / "tests" / "fixtures" / "avatars" / "addon_debug_robot_vrm1.vrm"
AS_LIMIT = 3 * 1024 ** 3
DEEP = "[" * 100_000 + "]" * 100_000

# Runs argv[1:] as a child and reports its peak RSS (KB) on the last stderr line.
_MEASURE = ("import resource, subprocess, sys; r = subprocess.run(sys.argv[1:]); "
            "print('PEAK_KB', resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss, file=sys.stderr); "
            "sys.exit(r.returncode)")


def cli(args: list[str], cwd: Path, timeout: float = 90) -> tuple[int, list[str], float, float]:
    """(exit code, stderr lines without the solver's first-run notice, peak RSS MB, seconds)."""
    cmd = [sys.executable, "-m", "posebridge.cli", *map(str, args)]
    if shutil.which("prlimit"):
        cmd = ["prlimit", f"--as={AS_LIMIT}", "--"] + cmd
    t0 = time.monotonic()
    p = subprocess.run([sys.executable, "-c", _MEASURE, *cmd], cwd=cwd, capture_output=True, text=True,
                       timeout=timeout)
    took = time.monotonic() - t0
    lines = [ln for ln in p.stderr.splitlines() if ln.strip() and "compiling the solver" not in ln]
    peak = float(lines.pop().split()[1]) / 1024 if lines and lines[-1].startswith("PEAK_KB") else math.nan
    return p.returncode, lines, peak, took


def one_line_error(rc: int, lines: list[str], needle: str) -> None:
    assert rc == 2, lines
    assert len(lines) == 1 and needle in lines[0] and "Traceback" not in lines[0], lines


def sample_lines() -> list[str]:
    return SAMPLE.read_text().splitlines()


# -- nesting, devices, long lines ------------------------------------------------------------

def test_nested_json_is_one_line_in_every_reader(tmp_path):
    head, *frames = sample_lines()
    cases = {
        "hdr.landmarks.jsonl": ('{"a": ' + DEEP + "}\n", "nested too deeply"),
        "arr.json": (DEEP, "nested too deeply"),
        "hdr.pose.jsonl": (DEEP + "\n", "not a pose file"),
    }
    for name, (text, needle) in cases.items():
        (tmp_path / name).write_text(text)
        rc, lines, _, _ = cli(["convert", name, "--fps", "30", "-o", name + ".vrma"], tmp_path)
        one_line_error(rc, lines, needle)
    # A nested frame line is a skipped line, in both landmark readers and the pose reader.
    (tmp_path / "line.landmarks.jsonl").write_text("\n".join([head, frames[0], DEEP, frames[1]]) + "\n")
    for reader in (read_landmark_arrays, read_landmark_file_by_lines):
        rep = ReadReport()
        reader(tmp_path / "line.landmarks.jsonl", rep)
        assert rep.skipped == [(3, "nested too deeply")]
    (tmp_path / "line.pose.jsonl").write_text('{"format": "posebridge.pose", "version": 1}\n' + DEEP + "\n")
    rep = ReadReport()
    assert read_pose_file(tmp_path / "line.pose.jsonl", rep)[1] == [] and rep.skipped == [(2, "nested too deeply")]
    # A journal to append to whose end is deeply nested: no last frame, no exception.
    (tmp_path / "tail.landmarks.jsonl").write_text(head + "\n" + DEEP + "\n")
    assert read_journal_end(tmp_path / "tail.landmarks.jsonl").last is None
    # The GLB JSON chunk.
    g = Glb({"asset": {"version": "2.0"}}).to_bytes()
    js = DEEP.encode()
    js += b" " * (-len(js) % 4)
    bad = g[:12] + len(js).to_bytes(4, "little") + b"JSON" + js
    bad = bad[:8] + len(bad).to_bytes(4, "little") + bad[12:]
    with pytest.raises(FormatError, match="nested too deeply"):
        parse_glb(bad, "deep.vrm")


def test_devices_and_fifos_are_refused_before_reading(tmp_path):
    for name in ("z.landmarks.jsonl", "z.pose.jsonl", "z.json", "z.vrm", "z.toml"):
        (tmp_path / name).symlink_to("/dev/zero")
    os.mkfifo(tmp_path / "f.landmarks.jsonl")
    for args, needle in ((["convert", "z.landmarks.jsonl", "-o", "a.vrma"], "not a regular file"),
                         (["convert", "/dev/zero", "-o", "a.vrma"], "not a regular file"),
                         (["run", "--source", "/dev/zero", "--no-vmc", "--no-ws", "--duration", "1"],
                          "not a regular file"),
                         (["convert", "f.landmarks.jsonl", "-o", "a.vrma"], "not a regular file"),
                         (["convert", "z.pose.jsonl", "-o", "a.vrma"], "not a regular file"),
                         (["convert", "z.json", "--fps", "30", "-o", "a.vrma"], "not a regular file"),
                         (["convert", SAMPLE, "--avatar", "z.vrm", "-o", "a.vrm"], "not a regular file"),
                         (["run", "--config", "z.toml", "--no-vmc", "--no-ws", "--duration", "1"], "not a regular file"),
                         (["run", "--source", "z.landmarks.jsonl", "--no-vmc", "--no-ws", "--duration", "1"],
                          "not a regular file")):
        rc, lines, peak, _ = cli(args, tmp_path, timeout=60)
        one_line_error(rc, lines, needle)
        assert peak < 600, (args, peak)


def test_an_output_that_is_a_device_is_refused(tmp_path):
    """``--append`` or ``--overwrite`` onto a symlink to /dev/null would "record" into the device."""
    (tmp_path / "dev.pose.jsonl").symlink_to("/dev/null")
    for args in (["convert", SAMPLE, "-o", "dev.pose.jsonl", "--overwrite"],
                 ["run", "--source", SAMPLE, "--no-vmc", "--no-ws", "--duration", "1",
                  "--record", "dev.pose.jsonl", "--append"]):
        rc, lines, _, _ = cli(args, tmp_path, timeout=60)
        one_line_error(rc, lines, "not a regular file")


def test_a_deeply_nested_websocket_message_is_one_format_error():
    from posebridge.protocols.ws_messages import decode
    with pytest.raises(FormatError, match="nested too deeply"):
        decode(DEEP)


def test_a_50_mb_line_is_skipped_without_being_held(tmp_path):
    head, *frames = sample_lines()
    path = tmp_path / "long.landmarks.jsonl"
    with open(path, "w") as fh:
        fh.write("\n".join([head, *frames[:20]]) + "\n")
        fh.write('{"t": 1, "pad": "' + "a" * 50_000_000 + '"}\n')
        fh.write("\n".join(frames[20:40]) + "\n")
    rc, lines, peak, _ = cli(["convert", path.name, "-o", "x.vrma"], tmp_path)
    assert rc == 0 and any(f"{path.name}:22: skipped: a line longer than" in ln for ln in lines), lines
    print(f"\nconvert with a 50 MB line: peak RSS {peak:.0f} MB")
    assert peak < 300


def test_the_bulk_reader_agrees_with_the_line_reader_on_broken_files(tmp_path, monkeypatch):
    """Random corruptions, block sizes down to less than one line: same frames, same report."""
    head, *frames = sample_lines()
    rng = random.Random(18)
    for trial in range(25):
        lines = [head, *frames[:40]]
        for _ in range(rng.randint(1, 4)):
            at = rng.randint(1, len(lines))
            lines.insert(at, rng.choice(["x" * (MAX_LINE + rng.randint(-2, 3000)), DEEP[:20000],
                                         '{"t":', "", "[" * 3000 + "]" * 3000]))
        path = tmp_path / f"c{trial}.landmarks.jsonl"
        path.write_text("\n".join(lines) + ("\n" if rng.random() < 0.7 else ""))
        monkeypatch.setattr(lf, "_BLOCK", rng.choice([3000, 1 << 16, 1 << 20, 8 << 20]))
        r1, r2 = ReadReport(), ReadReport()
        _, a = read_landmark_arrays(path, r1)
        _, f = read_landmark_file_by_lines(path, r2)
        b = lf.LandmarkArrays.from_frames(f)
        assert np.array_equal(a.t, b.t) and np.array_equal(a.world, b.world) and np.array_equal(a.image, b.image)
        assert (r1.skipped, r1.truncated_tail) == (r2.skipped, r2.truncated_tail)
        assert len(a) >= 39


# -- GLB / VRM ---------------------------------------------------------------------------------

def _robot() -> Glb:
    return read_glb(ROBOT)


def _write(glb: Glb, path: Path) -> Path:
    path.write_bytes(glb.to_bytes())
    return path


def test_a_node_chain_thousands_deep_loads_and_a_cycle_is_refused(tmp_path):
    glb = _robot()
    nodes = glb.json["nodes"]
    first = len(nodes)
    depth = 3000
    for k in range(depth):
        nodes.append({"name": f"chain{k}", "translation": [0, 0.001, 0], "children": [first + k + 1]
                      if k < depth - 1 else []})
    nodes[glb.json["scenes"][0]["nodes"][0]].setdefault("children", []).append(first)
    av = load_avatar(_write(glb, tmp_path / "deep.vrm"))
    ref = load_avatar(ROBOT)
    np.testing.assert_allclose(av.skeleton.rest, ref.skeleton.rest)
    world, _, _ = node_transforms(glb.json)
    # The chain's last node sits 3000 × 1 mm above its root's world position.
    np.testing.assert_allclose(world[first + depth - 1][:3, 3] - world[first][:3, 3], [0, 2.999, 0], atol=1e-9)
    with pytest.raises(FormatError, match="cycle"):
        node_transforms({"nodes": [{"children": [1]}, {"children": [0]}]})


def test_bad_buffers_are_refused_when_the_avatar_loads_and_before_a_session(tmp_path):
    g = _robot()
    g.json["buffers"][0]["byteLength"] = len(g.bin) + 1000      # a truncated BIN chunk
    _write(g, tmp_path / "trunc.vrm")
    g = _robot()
    g.json["accessors"][0]["count"] = 10 ** 6                     # reads far past its view
    _write(g, tmp_path / "acc.vrm")
    raw = ROBOT.read_bytes()
    (tmp_path / "chunk.vrm").write_bytes(raw[:-100] + b"")       # a chunk running past the file
    fixed = bytearray(raw[:-100])
    fixed[8:12] = len(fixed).to_bytes(4, "little")
    (tmp_path / "chunk.vrm").write_bytes(bytes(fixed))
    for name, needle in (("trunc.vrm", "truncated buffer"), ("acc.vrm", "accessor 0"), ("chunk.vrm", "runs past")):
        with pytest.raises(FormatError, match=needle):
            load_avatar(tmp_path / name)
        rc, lines, _, _ = cli(["convert", SAMPLE, "--avatar", name, "-o", name + ".out.vrm"], tmp_path)
        one_line_error(rc, lines, needle)
        assert not (tmp_path / (name + ".out.vrm")).exists()
    # An external buffer: the avatar can drive the solver, but a .vrm recording is refused at start.
    g = _robot()
    g.json["buffers"][0]["uri"] = "robot.bin"
    _write(g, tmp_path / "ext.vrm")
    t0 = time.monotonic()
    rc, lines, _, _ = cli(["run", "--source", SAMPLE, "--loop", "--avatar", "ext.vrm", "--record", "s.vrm",
                           "--no-vmc", "--no-ws", "--duration", "20"], tmp_path)
    one_line_error(rc, lines, "external file")
    assert time.monotonic() - t0 < 20, "refused only after the session"


# -- resampling, clocks, settings ----------------------------------------------------------------

def test_a_one_million_second_gap_resampled_is_one_line(tmp_path):
    head, *frames = sample_lines()
    rows = [json.loads(x) for x in frames[:5]]
    for i, r in enumerate(rows):
        r["t"] = i * 1e6
    (tmp_path / "gap.landmarks.jsonl").write_text("\n".join([head, *map(json.dumps, rows)]) + "\n")
    for out in ("g.vrma", "g.bvh", "g.vrm"):
        rc, lines, peak, took = cli(["convert", "gap.landmarks.jsonl", "--fps", "30", "-o", out], tmp_path)
        print(f"\nconvert --fps 30 over a 1e6 s gap → {out}: exit {rc}, peak RSS {peak:.0f} MB, {took:.1f} s")
        one_line_error(rc, lines, "a gap of 1e+06 s")
        assert peak < 600 and took < 30
        assert not (tmp_path / out).exists()
    # Without --fps a .bvh (one frame time) holds the gap: written, and small.
    rc, lines, peak, _ = cli(["convert", "gap.landmarks.jsonl", "-o", "h.bvh"], tmp_path)
    assert rc == 0 and peak < 600, lines
    assert "Frames: 5" in (tmp_path / "h.bvh").read_text()


@pytest.mark.parametrize("toml, needle", [
    ("fps = " + "[" * 3000 + "]" * 3000, "nested too deeply"),
    ("fps = " + "9" * 401, "out of range"),
    ("threads = " + "9" * 30, "out of range"),
    ("token = " + "[1]" , "must be str"),
])
def test_config_files_that_cannot_be_settings_are_one_line(tmp_path, toml, needle):
    (tmp_path / "c.toml").write_text(toml + "\n")
    rc, lines, _, _ = cli(["run", "--config", "c.toml", "--source", SAMPLE, "--no-vmc", "--no-ws", "--duration", "1"],
                          tmp_path)
    one_line_error(rc, lines, needle)


@pytest.mark.parametrize("args, needle", [
    (["--speed", "1e-300"], "--speed"),
    (["--speed", "1e300"], "--speed"),
    (["--log-interval", "nan"], "--log-interval"),
    (["--log-interval", "-1"], "--log-interval"),
    (["--allow-origin", "evil.example"], "allow-origin"),
])
def test_absurd_flags_are_one_line(tmp_path, args, needle):
    rc, lines, _, _ = cli(["run", "--source", SAMPLE, "--no-vmc", "--ws", "127.0.0.1:0", *args, "--duration", "1"],
                          tmp_path)
    one_line_error(rc, lines, needle)


def test_a_replay_with_a_timestamp_jump_of_1e10_s_keeps_going(tmp_path):
    head, *frames = sample_lines()
    rows = [json.loads(x) for x in frames[:60]]
    for r in rows[30:]:
        r["t"] += 1e10
    (tmp_path / "jump.landmarks.jsonl").write_text("\n".join([head, *map(json.dumps, rows)]) + "\n")
    rc, lines, _, took = cli(["run", "--source", "jump.landmarks.jsonl", "--no-vmc", "--no-ws", "--record",
                              "j.pose.jsonl"], tmp_path, timeout=60)
    assert rc == 0 and took < 30, lines
    assert sum("a gap of" in ln for ln in lines) == 1 and not any("Traceback" in ln for ln in lines), lines
    _, poses = read_pose_file(tmp_path / "j.pose.jsonl")
    assert len(poses) == 60


# -- one absurd value in a live session ----------------------------------------------------------

def test_one_1e200_coordinate_poisons_nothing(tmp_path):
    """A replay with one 1e200 world coordinate, one 1e155 and one 1e200 image coordinate: the
    WebSocket JSON, the VMC datagrams and every recording stay finite, exit 0, recordings kept."""
    head, *frames = sample_lines()
    rows = [json.loads(x) for x in frames]
    rows[50]["world"][15][0] = 1e200
    rows[60]["image"][3][1] = 1e155
    rows[70]["image"][20][0] = 1e200
    rows[80]["world"][0][2] = -1e155
    (tmp_path / "bad.landmarks.jsonl").write_text("\n".join([head, *map(json.dumps, rows)]) + "\n")
    vmc = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    vmc.bind(("127.0.0.1", 0))
    vmc.settimeout(0.2)
    counts = {"vmc": 0, "vmc_nan": 0}
    done = threading.Event()

    def receive():
        while not done.is_set():
            try:
                data, _ = vmc.recvfrom(65536)
            except socket.timeout:
                continue
            counts["vmc"] += 1
            for m in OscPacket(data).messages:
                counts["vmc_nan"] += sum(isinstance(a, float) and not math.isfinite(a) for a in m.message.params)
    rx = threading.Thread(target=receive, daemon=True)
    rx.start()
    port = _free_port()
    outs = ["o.vrma", "o.pose.jsonl", "o.bvh", "o.vrm", "o.landmarks.jsonl"]
    rec = [x for o in outs for x in ("--record", o)]
    p = subprocess.Popen([sys.executable, "-m", "posebridge.cli", "run", "--source", "bad.landmarks.jsonl",
                          "--vmc", f"127.0.0.1:{vmc.getsockname()[1]}", "--ws", f"127.0.0.1:{port}", *rec,
                          "--speed", "2"], cwd=tmp_path, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        ws_frames, ws_bad = asyncio.run(_read_stream(f"ws://127.0.0.1:{port}/ws"))
        _, err = p.communicate(timeout=60)
    finally:
        p.kill()
        done.set()
        rx.join()
        vmc.close()
    assert p.returncode == 0, err
    assert "Traceback" not in err and "could not finalize" not in err
    assert ws_frames > 100 and ws_bad == 0
    assert counts["vmc"] > 100 and counts["vmc_nan"] == 0
    for o in outs:
        assert (tmp_path / o).stat().st_size > 1000, o
    _, poses = read_pose_file(tmp_path / "o.pose.jsonl")
    assert len(poses) == len(rows) and all(np.isfinite(q.rotations).all() for q in poses)
    # The frames after the absurd ones are tracked again: the session is not poisoned.
    assert all(q.tracked for q in poses[90:])
    text = (tmp_path / "o.bvh").read_text()
    assert not re.search(r"\bnan\b|\binf\b", text, re.IGNORECASE)


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


async def _read_stream(url: str) -> tuple[int, int]:
    from websockets.asyncio.client import connect
    for _ in range(300):
        try:
            async with connect(url) as ws:
                n = bad = 0
                try:
                    async for m in ws:
                        n += 1
                        try:
                            json.loads(m, parse_constant=lambda c: (_ for _ in ()).throw(ValueError(c)))
                        except ValueError:
                            bad += 1
                except Exception:
                    pass
                return n, bad
        except OSError:
            await asyncio.sleep(0.1)
    raise AssertionError("the stream never opened")


# -- the token banner, names only -------------------------------------------------------------------

def test_the_banner_urls_work_with_a_token_and_no_paths_leak(tmp_path):
    port = _free_port()
    src = tmp_path / "deep" / "folder" / "mine.landmarks.jsonl"
    src.parent.mkdir(parents=True)
    shutil.copy(SAMPLE, src)
    p = subprocess.Popen([sys.executable, "-m", "posebridge.cli", "run", "--source", str(src), "--loop", "--no-vmc",
                          "--ws", f"127.0.0.1:{port}", "--token", "t0ken", "--record", str(tmp_path / "r.pose.jsonl")],
                         cwd=tmp_path, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        banner = ""
        for _ in range(50):
            line = p.stdout.readline()
            banner += line
            if line.strip().startswith("viewer"):
                break
        urls = re.findall(r"(?:http|ws)://\S+", banner)
        assert len(urls) == 3 and all(u.endswith("?token=t0ken") for u in urls), banner
        page, stream, status = urls
        assert urllib.request.urlopen(page, timeout=10).status == 200
        st = json.loads(urllib.request.urlopen(status, timeout=10).read())

        async def hello():
            from websockets.asyncio.client import connect
            async with connect(stream) as ws:
                return json.loads(await asyncio.wait_for(ws.recv(), 10))
        h = asyncio.run(hello())
    finally:
        p.terminate()
        p.communicate(timeout=20)
    for text in (json.dumps(st), json.dumps(h)):
        assert str(tmp_path) not in text and "mine.landmarks.jsonl" in text
    assert st["recording"] == ["r.pose.jsonl"]


def test_absurd_image_coordinates_leave_the_frame_its_world_rows(tmp_path):
    head, *frames = sample_lines()
    rows = [json.loads(x) for x in frames[:3]]
    rows[1]["image"][4][0] = 1e200
    rows[2]["image"][4][1] = -1.5         # a frame-width and a half outside: no person in view
    path = tmp_path / "img.landmarks.jsonl"
    path.write_text("\n".join([head, *map(json.dumps, rows)]) + "\n")
    for reader in (read_landmark_arrays, read_landmark_file_by_lines):
        _, got = reader(path)
        fr = got.frames() if hasattr(got, "frames") else got
        assert [f.image is not None for f in fr] == [True, False, False]
        assert all(f.world is not None for f in fr)


def test_the_pipeline_drops_and_counts_a_non_finite_pose_and_keeps_the_recording(tmp_path):
    """The output boundary: should a solver ever give a NaN pose (the real one holds against every
    input above), that frame reaches no output and no recording; the .vrma is still written."""
    from posebridge.core.skeleton import default_skeleton
    from posebridge.core.solver import Solver, SolverConfig
    from posebridge.pipeline import FnOutput, Pipeline, PipelineConfig
    from posebridge.recorders import make_recorders
    from posebridge.sources import LandmarkReplay
    from posebridge.telemetry import Telemetry
    from posebridge.protocols.glb import read_glb as _read

    skel = default_skeleton()

    class Poisoned(Solver):
        """The real solver; its 10th and 20th poses corrupted (one NaN rotation, one inf hips)."""
        n = 0

        def solve(self, frame):
            pose = super().solve(frame)
            if pose is not None:
                Poisoned.n += 1
                if Poisoned.n == 10:
                    pose.rotations = pose.rotations.copy()
                    pose.rotations[3, 1] = np.nan
                if Poisoned.n == 20:
                    pose.hips_position = np.array([0.0, np.inf, 0.0])
            return pose

    sent = []
    recs = make_recorders([str(tmp_path / "p.vrma"), str(tmp_path / "p.pose.jsonl")], skeleton=skel, avatar=None,
                          avatar_label="default", mirror=False, source="sample", fps=30.0)
    tel = Telemetry()
    res = Pipeline(LandmarkReplay(SAMPLE), Poisoned(skel, SolverConfig()), [FnOutput("x", sent.append)], recs, None,
                   tel, PipelineConfig(speed=8.0, log_interval=0)).run(30)
    assert res.reason == "end"
    n = len(sample_lines()) - 1
    assert tel.counters.get("nonfinite_dropped") == 2
    # (A live output may skip a frame a busy stage dropped: latest frame wins.)
    assert 0.9 * n < len(sent) <= n - 2 and all(np.isfinite(p.rotations).all() and np.isfinite(p.hips_position).all()
                                      for p in sent)
    _, poses = read_pose_file(tmp_path / "p.pose.jsonl")
    assert len(poses) == n - 2
    assert _read(tmp_path / "p.vrma").json["animations"]


def test_a_file_of_bad_lines_gives_a_bounded_report_and_a_short_log(tmp_path):
    head, *frames = sample_lines()
    path = tmp_path / "bad.landmarks.jsonl"
    path.write_text(head + "\n" + '{"t":\n' * 200_000 + "\n".join(frames[:10]) + "\n")
    for reader in (read_landmark_arrays, read_landmark_file_by_lines):
        rep = ReadReport()
        _, got = reader(path, rep)
        assert len(rep.skipped) == 1000 and rep.skipped.more == 199_000
        assert rep.lines(path, limit=20)[-1].endswith("skipped 199980 more bad lines")
    rc, lines, _, _ = cli(["run", "--source", path.name, "--no-vmc", "--no-ws", "--duration", "1"], tmp_path)
    assert rc == 0 and len(lines) < 30, lines[:30]


def test_a_pose_file_with_absurd_hips_is_one_line_not_an_infinite_key(tmp_path):
    from posebridge.core.bones import POSE_MINIMUM
    head = '{"format": "posebridge.pose", "version": 1}'
    lines = [head]
    for i in range(5):
        lines.append(json.dumps({"t": i / 30, "tracked": True, "hips_position": [0.0, 1e200 if i == 2 else 1.0, 0.0],
                                 "rotations": {b: [0, 0, 0, 1] for b in POSE_MINIMUM}}))
    (tmp_path / "h.pose.jsonl").write_text("\n".join(lines) + "\n")
    for out in ("h.vrma", "h.bvh"):
        rc, err, _, _ = cli(["convert", "h.pose.jsonl", "-o", out], tmp_path)
        one_line_error(rc, err, "hips more than")


def test_the_solver_stays_finite_and_recovers_after_absurd_frames():
    """The real live solver fed absurd frames: every pose finite (numpy warnings are errors here),
    and the frames after them tracked again."""
    import warnings
    from posebridge.core.landmarks import LandmarkFrame
    from posebridge.core.skeleton import default_skeleton
    from posebridge.core.solver import Solver, SolverConfig
    from posebridge.protocols.landmarks_file import read_landmark_file
    _, frames = read_landmark_file(SAMPLE)
    cases = {
        "coordinate 1e200": lambda i, t, w: (t, _scaled(w, 3, 1e200) if i == 40 else w),
        "coordinate 9.9 m": lambda i, t, w: (t, w * 9.9 if i == 40 else w),
        "a NaN row": lambda i, t, w: (t, _scaled(w, 3, np.nan) if i == 40 else w),
        "t jumps 1e10 s": lambda i, t, w: (t + (1e10 if i >= 40 else 0), w),
        "t jumps to 1e300": lambda i, t, w: (1e300 + i * 1e290 if i >= 40 else t, w),
        "t steps back to -1e300": lambda i, t, w: (-1e300 if i == 40 else t, w),
        "t 1e-300 apart": lambda i, t, w: (i * 1e-300, w),
    }
    for name, change in cases.items():
        solver = Solver(default_skeleton(), SolverConfig(smoothing="live"))
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            poses = []
            for i, f in enumerate(frames[:100]):
                t, w = change(i, f.t, f.world)
                p = solver.solve(LandmarkFrame(t, w, f.image))
                if p is not None:
                    poses.append(p)
        assert all(np.isfinite(p.rotations).all() and np.isfinite(p.hips_position).all() for p in poses), name
        assert all(p.tracked for p in poses[50:]), name


def _scaled(w: np.ndarray, row: int, value: float) -> np.ndarray:
    w = w.copy()
    w[row, 0] = value
    return w

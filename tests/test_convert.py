"""``posebridge convert`` end to end, as a user runs it: real files in, real files out, clear errors."""
from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from posebridge.protocols.pose_file import read_pose_file

FIXTURES = Path(__file__).with_name("fixtures")
ORACLE = FIXTURES / "golden" / "mediapipe-oracle" / "pose_squats.video.landmarks.jsonl"


def posebridge(*args: str, cwd: Path | None = None) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "posebridge.cli", *args], capture_output=True, text=True,
                          cwd=cwd or Path(__file__).resolve().parents[1], timeout=120)


def one_error_line(proc: subprocess.CompletedProcess) -> str:
    assert proc.returncode != 0
    assert "Traceback" not in proc.stderr
    lines = [ln for ln in proc.stderr.splitlines() if ln.strip()]
    assert len(lines) == 1, proc.stderr
    return lines[0]


def test_convert_real_landmarks_to_pose_file(tmp_path):
    out = tmp_path / "squats.pose.jsonl"
    proc = posebridge("convert", str(ORACLE), "-o", str(out))
    assert proc.returncode == 0, proc.stderr
    header, poses = read_pose_file(out)
    assert header.avatar == "default" and not header.mirror
    first = json.loads(out.read_text().splitlines()[0])
    assert first["format"] == "posebridge.pose" and first["space"] == "vrm1-normalized"
    n_frames = len(ORACLE.read_text().strip().splitlines()) - 1
    assert len(poses) == n_frames
    for p in poses:
        assert np.allclose(np.linalg.norm(p.rotations, axis=-1), 1.0, atol=1e-6)
    # A squat: the knees bend well past 60° at the bottom and the hips go down.
    knee = np.array([np.degrees(2 * np.arccos(min(1.0, abs(p.rotation("leftLowerLeg")[3])))) for p in poses])
    assert knee.max() > 60 and knee.min() < 30
    hips_y = np.array([p.hips_position[1] for p in poses])
    assert hips_y.max() - hips_y.min() > 0.15


def test_json_array_needs_fps_and_then_converts(tmp_path):
    src = FIXTURES / "golden" / "pose_squats_3d.full.json"
    line = one_error_line(posebridge("convert", str(src), "-o", str(tmp_path / "a.pose.jsonl")))
    assert "--fps" in line
    proc = posebridge("convert", str(src), "--fps", "30", "-o", str(tmp_path / "a.pose.jsonl"))
    assert proc.returncode == 0, proc.stderr
    _, poses = read_pose_file(tmp_path / "a.pose.jsonl")
    assert len(poses) == 65 and poses[1].t == pytest.approx(1 / 30, abs=1e-6)


@pytest.mark.parametrize("content, expect", [
    (b"", "empty"),
    (b"not json at all\n", "not a landmark file"),
    (b'{"format": "something.else"}\n', "not a landmark file"),
    (b"\xff\xfe\x00garbage", "UTF-8"),
])
def test_bad_files_give_one_line(tmp_path, content, expect):
    bad = tmp_path / "bad.landmarks.jsonl"
    bad.write_bytes(content)
    line = one_error_line(posebridge("convert", str(bad), "-o", str(tmp_path / "o.pose.jsonl")))
    assert expect in line and str(bad) in line
    assert not (tmp_path / "o.pose.jsonl").exists()


def test_missing_input_and_unknown_output(tmp_path):
    assert "no such file" in one_error_line(posebridge("convert", str(tmp_path / "nope.landmarks.jsonl"), "-o", str(tmp_path / "x.pose.jsonl")))
    assert "unknown output" in one_error_line(posebridge("convert", str(ORACLE), "-o", str(tmp_path / "x.txt")))


def test_bad_lines_are_skipped_and_reported_with_line_numbers(tmp_path):
    lines = ORACLE.read_text().splitlines()
    good_frames = len(lines) - 1
    bad = list(lines)
    bad[3] = "{broken"                                     # line 4: not JSON
    row = json.loads(bad[5]); row["world"] = row["world"][:20]; bad[5] = json.dumps(row)   # line 6: shape
    bad[7] = bad[7].replace("[0.", "[NaN, 0.", 1)          # line 8: NaN (4+ numbers, still 33 rows? no: NaN)
    src = tmp_path / "bad.landmarks.jsonl"
    src.write_text("\n".join(bad) + "\n" + lines[-1][: len(lines[-1]) // 2])   # truncated tail, no newline
    out = tmp_path / "o.pose.jsonl"
    proc = posebridge("convert", str(src), "-o", str(out))
    assert proc.returncode == 0, proc.stderr
    assert "Traceback" not in proc.stderr
    assert f"{src}:4:" in proc.stderr and f"{src}:6:" in proc.stderr and f"{src}:8:" in proc.stderr
    assert "truncated" in proc.stderr
    _, poses = read_pose_file(out)
    assert len(poses) == good_frames - 3


def test_unwritable_outputs_are_one_line(tmp_path):
    (tmp_path / "afile").write_text("x")
    (tmp_path / "adir.vrma").mkdir()
    for out in (tmp_path / "afile" / "a.pose.jsonl", tmp_path / "adir.vrma"):
        assert "cannot write" in one_error_line(posebridge("convert", str(ORACLE), "-o", str(out)))
    assert not [p for p in tmp_path.iterdir() if ".tmp" in p.name]   # no temp files left behind


def test_malformed_lines_of_any_type_are_skipped(tmp_path):
    lines = ORACLE.read_text().splitlines()
    lines[2] = json.dumps({"t": 0.2, "world": {"a": 1}})
    src = tmp_path / "odd.landmarks.jsonl"
    src.write_text("\n".join(lines) + "\n")
    proc = posebridge("convert", str(src), "-o", str(tmp_path / "o.pose.jsonl"))
    assert proc.returncode == 0 and f"{src}:3:" in proc.stderr and "Traceback" not in proc.stderr


def test_broken_avatars_are_one_line(tmp_path):
    robot = (Path(__file__).with_name("fixtures") / "avatars" / "addon_debug_robot_vrm1.vrm").read_bytes()
    bad = tmp_path / "bad.vrm"
    bad.write_bytes(robot[: len(robot) // 2])
    assert "truncated" in one_error_line(posebridge("convert", str(ORACLE), "-o", str(tmp_path / "o.pose.jsonl"), "--avatar", str(bad)))
    # A VRM whose humanoid is the wrong JSON type.
    from posebridge.protocols.glb import parse_glb
    glb = parse_glb(robot)
    glb.json["extensions"]["VRMC_vrm"]["humanoid"] = []
    bad.write_bytes(glb.to_bytes())
    assert "malformed VRM" in one_error_line(posebridge("convert", str(ORACLE), "-o", str(tmp_path / "o.pose.jsonl"), "--avatar", str(bad)))


def test_an_avatar_without_chest_or_neck_still_writes_the_contract_bones(tmp_path):
    from posebridge.protocols.glb import parse_glb
    robot = (Path(__file__).with_name("fixtures") / "avatars" / "addon_debug_robot_vrm1.vrm").read_bytes()
    glb = parse_glb(robot)
    hb = glb.json["extensions"]["VRMC_vrm"]["humanoid"]["humanBones"]
    for b in ("chest", "upperChest", "neck", "leftShoulder", "rightShoulder"):
        hb.pop(b, None)
    avatar = tmp_path / "nochest.vrm"
    avatar.write_bytes(glb.to_bytes())
    out = tmp_path / "nc.pose.jsonl"
    assert posebridge("convert", str(ORACLE), "-o", str(out), "--avatar", str(avatar)).returncode == 0
    _, poses = read_pose_file(out)
    assert len(poses) == 65 and {"chest", "neck"} <= set(poses[0].bones)
    proc = posebridge("convert", str(out), "-o", str(tmp_path / "nc.vrma"), "--avatar", str(avatar))
    assert proc.returncode == 0, proc.stderr

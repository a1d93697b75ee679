"""bridge/recorders.py: the ``run --record`` sinks. A .vrma / .bvh / .vrm recording is written once,
by one rename (its writer is atomic: no temp of a temp), as the format's own builder makes it; a
path that cannot be recorded is a one-line UserError (not a format problem)."""
from __future__ import annotations

import json
import os

import numpy as np
import pytest

from posebridge.core.skeleton import default_skeleton
from posebridge.core.synth_poses import synthetic_poses
from posebridge.protocols import FormatError, UserError
from posebridge.protocols import files
from posebridge.protocols.bvh import bvh_text
from posebridge.protocols.vrma import build_vrma
from posebridge.recorders import RecorderError, make_recorders, pose_header

SKEL = default_skeleton()


def _record(paths, **kw):
    args = dict(skeleton=SKEL, avatar=None, avatar_label="default", mirror=False, source="cam", fps=30.0)
    args.update(kw)
    return make_recorders([str(p) for p in paths], **args)


@pytest.mark.parametrize("suffix", [".vrma", ".bvh"])
def test_an_animation_recording_is_written_once_by_one_rename(tmp_path, monkeypatch, suffix):
    poses = synthetic_poses(SKEL, np.arange(20) / 30.0, seed=3)
    out = tmp_path / f"take{suffix}"
    (rec,) = _record([out])
    for p in poses:
        rec.write_pose(p)
    renames = []
    real = files.os.replace
    monkeypatch.setattr(files.os, "replace", lambda a, b: (renames.append((a, b)), real(a, b))[1])
    rec.close()
    rec.close()                                   # a second close writes nothing again
    assert [os.path.basename(b) for _, b in renames] == [out.name]
    want = build_vrma(poses, SKEL).to_bytes() if suffix == ".vrma" else bvh_text(poses, SKEL).encode("ascii")
    assert out.read_bytes() == want               # byte for byte the format's own file
    assert sorted(p.name for p in tmp_path.iterdir()) == [out.name]     # no temporary file left


def test_a_run_with_no_pose_writes_no_animation(tmp_path):
    (rec,) = _record([tmp_path / "empty.vrma"])
    rec.close()
    assert list(tmp_path.iterdir()) == []


def test_a_path_that_cannot_be_recorded_is_a_user_error_not_a_format_error(tmp_path):
    for path, needle in [(tmp_path / "no" / "such" / "x.vrma", "no folder"),
                         (tmp_path / "x.mp4", "the name must end in"),
                         (tmp_path / "x.vrm", "a baked .vrm needs --avatar")]:
        with pytest.raises(RecorderError) as e:
            _record([path])
        assert isinstance(e.value, UserError) and not isinstance(e.value, FormatError)
        assert needle in str(e.value) and "\n" not in str(e.value)
    # Appending to a journal of another kind is refused in one line too (as a RecorderError).
    other = tmp_path / "a.pose.jsonl"
    other.write_text(json.dumps({"format": "posebridge.pose", "version": 1, "space": "vrm1-normalized",
                                 "mirror": True, "avatar": "default"}) + "\n")
    with pytest.raises(RecorderError, match="cannot append: its header has mirror True"):
        _record([other], append=True)


def test_the_pose_recording_starts_with_the_runs_pose_header(tmp_path):
    out = tmp_path / "p.pose.jsonl"
    (rec,) = _record([out], mirror=True, avatar_label="robot.vrm")
    rec.close()
    # CONTRACT.md's pose file header, and the same object the WebSocket hello starts from.
    want = {"format": "posebridge.pose", "version": 1, "space": "vrm1-normalized", "mirror": True,
            "avatar": "robot.vrm"}
    assert json.loads(out.read_text().splitlines()[0]) == want
    assert pose_header(mirror=True, avatar_label="robot.vrm").to_json() == want

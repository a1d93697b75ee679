"""Bulk landmark reading and bulk pose writing give what the per-line reader and the pose journal
give: the same frames, values (to the bit), skipped line numbers and reasons, truncated tail, and
the same pose file bytes.

Oracles: ``iter_landmark_file`` (Python's ``json`` on each line, the reader every file was read
with before), Python's ``json`` for single numbers, ``PoseJournal`` (one ``json.dumps`` per pose),
and the synthetic values themselves (``core.synth``) rounded as the files round them.
"""
from __future__ import annotations

import json

import numpy as np
import pytest

from posebridge.core.landmarks import LandmarkFrame
from posebridge.core.pose import Pose
from posebridge.core.skeleton import default_skeleton
from posebridge.core.synth import pose_landmarks, random_poses, with_visibility
from posebridge.protocols.landmarks_file import (LandmarkArrays, LandmarkHeader, LandmarkJournal, ReadReport,
                                      read_landmark_arrays, read_landmark_file, read_landmark_file_by_lines)
from posebridge.protocols.pose_file import PoseHeader, PoseJournal, read_pose_file, write_pose_file


def synthetic_frames(n: int, seed: int = 0) -> list[LandmarkFrame]:
    """Random poses of the default skeleton with noise: world rows (metres) with visibility and
    presence, image rows from a rough projection; every 7th frame has no person."""
    skel = default_skeleton()
    rng = np.random.default_rng(seed)
    world = with_visibility(pose_landmarks(skel, random_poses(skel, n, rng)) + rng.normal(0, 0.01, (n, 33, 3)))
    world[..., 3:] = rng.uniform(0.5, 1.0, (n, 33, 2))
    image = world.copy()
    image[..., :2] = 0.5 + world[..., :2] / 2.5
    return [LandmarkFrame(i / 30, None if i % 7 == 3 else world[i], None if i % 7 == 3 else image[i])
            for i in range(n)]


def read_both(path) -> tuple:
    """Both readers on one file: (fast frames, fast report, per-line frames, per-line report)."""
    fast, slow = ReadReport(), ReadReport()
    h1, f1 = read_landmark_file(path, fast)
    h2, f2 = read_landmark_file_by_lines(path, slow)
    assert h1 == h2
    return f1, fast, f2, slow


def assert_same_frames(got: list[LandmarkFrame], want: list[LandmarkFrame]) -> None:
    assert len(got) == len(want)
    for a, b in zip(got, want):
        assert type(a.t) is float and a.t == b.t and np.signbit(a.t) == np.signbit(b.t)
        for x, y in ((a.world, b.world), (a.image, b.image)):
            assert (x is None) == (y is None)
            if x is not None:      # bit for bit, the sign of zero included
                assert x.shape == y.shape == (33, 5) and x.dtype == y.dtype
                assert np.array_equal(x.view(np.int64), y.view(np.int64))


def bad_lines(last: str) -> list[tuple[str, str | None]]:
    """Odd and bad frame lines built from ``last``, the good frame line just before them, each with
    the reason it is skipped for (None: read as a frame, or a blank line). Frames that parse have
    the time of ``last``, so none goes backwards by accident."""
    o = json.loads(last)

    def edit(**kw) -> str:
        return json.dumps({**o, **kw}, separators=(",", ":"))

    w, base = o["world"], edit()
    a = base.index("[[") + 2
    nan = base[:a] + "NaN" + base[base.index(",", a):]                 # still 5 numbers per row
    return [
        ("{broken", "not JSON (Expecting property name enclosed in double quotes)"),
        (nan, "world: contains NaN or infinite values"),
        (edit(world=w[:20]), "world: expected 33 rows of 3, 4 or 5 numbers, got shape (20, 5)"),
        (edit(world=[r[:3] for r in w[:5]] + w[5:]), "world: expected 33 rows of numbers"),   # ragged
        (edit(world={"a": 1}), "world: expected 33 rows of numbers"),
        (edit(t=True), "missing or non-numeric 't'"),
        (edit(t=o["t"] - 1.0), f"'t' goes backwards ({o['t'] - 1.0} after {o['t']})"),
        (base[:a] + "01.5" + base[base.index(",", a):], "not JSON (Expecting ',' delimiter)"),
        ('{"world": null}', "missing or non-numeric 't'"),
        ("[1, 2]", "not a JSON object"),
        (base + " x", "not JSON (Extra data)"),
        (base[:-1] + ',"note":"a\x01b"}', "not JSON (Invalid control character at)"),
        (edit(image=w[:3]), "image: expected 33 rows of 3, 4 or 5 numbers, got shape (3, 5)"),
        # Valid, though off the scanner's fast path or odd: read as frames.
        (edit(world=[[str(v) for v in r] for r in w]), None),               # numbers as strings (numpy reads them)
        (edit(world=[[True, 0, 0.5] for _ in w]), None),                    # booleans, ints
        (edit(world=[[r[0] + 1e-16, r[1], -0.0] for r in w]), None),        # 17 digits, negative zero
        (edit(world=[[v * 1e-9 for v in r] for r in w]), None),             # exponents
        (edit(image=None, world=None), None),
        (edit(left_hand={"image": [[0.1, 0.2, 0.3]] * 21, "presence": 0.9, "note": "caf\u00e9 \\ \"x\""},
              face=None), None),
        (base.replace('"world"', '"\\u0077orld"'), None),                  # an escaped key still says "world"
        ('{"t":-5.0,' + base[1:], None),                                   # a duplicate key: the last one counts
        (" \t" + json.dumps(o, separators=(", ", ": ")) + " ", None),      # spaces
        (edit(world=[r[:3] for r in w], image=[r[:4] for r in w]), None),   # 3 and 4 values per row
        ("", None), ("   ", None), ("\x1c", None),                         # blank lines (as str.strip sees them)
    ]


def write_journal(path, frames: list[LandmarkFrame]) -> list[str]:
    with LandmarkJournal(path, LandmarkHeader(fps=30.0, source="synth")) as j:
        for f in frames:
            j.write(f)
    return path.read_text().splitlines()


def test_fast_reader_matches_the_line_reader_on_bad_lines(tmp_path):
    frames = synthetic_frames(40)
    path = tmp_path / "a.landmarks.jsonl"
    lines = write_journal(path, frames)
    header, good = lines[0], lines[1:]
    odd = bad_lines(good[9])                       # frame 9 is tracked
    body = good[:10] + [s for s, _ in odd] + good[10:]
    # Then a crashed journal's last line: truncated, no newline.
    path.write_text("\n".join([header] + body) + "\n" + good[-1][: len(good[-1]) // 2])
    got, fast, want, slow = read_both(path)
    assert_same_frames(got, want)
    assert fast.skipped == slow.skipped and fast.truncated_tail and slow.truncated_tail
    # The skipped lines (header = line 1, the odd ones from line 12) and why, from outside the readers.
    assert fast.skipped == [(12 + k, why) for k, (_, why) in enumerate(odd) if why is not None]
    parsed = sum(1 for s, why in odd if why is None and s.strip() and s != "\x1c")
    assert len(got) == len(frames) + parsed
    # Good frames hold exactly what the journal wrote: the synthetic values rounded to 6 decimals.
    for f, src in zip(got[:10], frames[:10]):
        assert f.t == round(src.t, 6) and (f.world is None) == (src.world is None)
        if src.world is not None:
            assert f.world.tolist() == [[round(float(v), 6) for v in r] for r in src.world]
            assert f.image.tolist() == [[round(float(v), 6) for v in r] for r in src.image]


@pytest.mark.parametrize("variant, n_frames", [("crlf", 12), ("cr", 12), ("bom", 12), ("no-final-newline", 12),
                                               ("empty-body", 0), ("latin1", None)])
def test_fast_reader_matches_the_line_reader_on_odd_files(tmp_path, variant, n_frames):
    path = tmp_path / "b.landmarks.jsonl"
    write_journal(path, synthetic_frames(12, seed=1))
    data = path.read_bytes()
    data = {"crlf": data.replace(b"\n", b"\r\n"), "cr": data.replace(b"\n", b"\r"),
            "bom": b"\xef\xbb\xbf" + data, "no-final-newline": data.rstrip(b"\n"),
            "empty-body": data.split(b"\n")[0] + b"\n",
            # (past the first 8 KiB, which the line reader decodes with the header)
            "latin1": b"\n".join(data.split(b"\n")[:8] + [b'{"t": 9, "note": "caf\xe9"}'] + data.split(b"\n")[8:])}[variant]
    path.write_bytes(data)
    got, fast, want, slow = read_both(path)
    assert_same_frames(got, want)
    assert fast == slow
    if n_frames is None:          # not UTF-8: the rest of the file from the first bad read is ignored
        assert "not UTF-8 text" in fast.skipped[-1][1]
    else:
        assert len(got) == n_frames and fast == ReadReport()


def test_arrays_hold_the_frames_and_can_leave_images_out(tmp_path):
    frames = synthetic_frames(30, seed=2)
    path = tmp_path / "c.landmarks.jsonl"
    write_journal(path, frames)
    _, full = read_landmark_arrays(path)
    _, lean = read_landmark_arrays(path, keep_image=False)
    assert lean.image is None and np.array_equal(lean.world, full.world) and np.array_equal(lean.t, full.t)
    assert list(full.tracked) == [f.world is not None for f in frames]
    assert np.all(full.world[~full.tracked] == 0.0)              # as solve_many fills them
    assert np.allclose(full.t, [f.t for f in frames], atol=5e-7)
    for a, f in zip(full.frames(), frames):
        if f.world is not None:
            assert np.allclose(a.world, f.world, atol=5e-7) and np.allclose(a.image, f.image, atol=5e-7)
    again = LandmarkArrays.from_frames(full.frames())
    for name in ("t", "world", "tracked", "image", "has_image"):
        assert np.array_equal(getattr(again, name), getattr(full, name))


def test_bulk_reader_reads_numbers_exactly_as_json(tmp_path):
    """Numbers of every form in world rows and in t: each value to the bit what Python's ``json``
    reads, and the lines ``json`` refuses skipped as the per-line reader skips them."""
    rng = np.random.default_rng(3)
    words = ["0", "-0", "0.0", "-0.0", "0e5", "-0E-5", "1E22", "1e23", "1e-22", "123456789012345",
             "1234567890123456", "0.000000000000000000001", "123456789012345e-22", "1.5e-7", "-2E+1",
             "9007199254740993", "18446744073709551616", "-123456789012345678901234567890", "1.0e-400",
             "2.5e-324", "2.2250738585072011e-308", "4.9406564584124654e-324", "1.7976931348623157e308",
             "0.1000000000000000055511151231257827", "9.999999999999999e22", "7.0e-10", "1E+2"]
    words += [repr(round(float(v), int(d))) for v, d in zip(rng.uniform(-3, 3, 3000), rng.integers(0, 9, 3000))]
    words += [repr(float(np.float32(v))) for v in rng.uniform(-1, 1, 1000)]
    words += [repr(float(v)) for v in rng.normal(0, 10.0 ** rng.integers(-30, 30, 1000))]
    words += [f"{m}e{e}" for m, e in zip(rng.integers(1, 10**15, 2000), rng.integers(-25, 25, 2000))]
    words += [f"{m}{rng.integers(10**8, 10**9)}e{e}" for m, e in zip(rng.integers(10**9, 10**10, 1000),
                                                                    rng.integers(-345, 288, 1000))]
    bad = ["01", "1.", ".5", "+1", "-", "1e", "1e+", "2.5e308", "-1e400", "NaN", "Infinity", "-Infinity", "0x10"]
    rows = [words[i:i + 5] for i in range(0, len(words) - 4, 5)]
    lines = ['{"t":%d,"world":[%s]}' % (k, ",".join("[" + ",".join(r) + "]" for r in rows[j:j + 33]))
             for k, j in enumerate(range(0, len(rows) - 32, 33))]
    lines += ['{"t":1e9,"world":[%s]}' % ",".join(["[%s,0.5,0.5]" % w] * 33) for w in bad]
    # And each number as a frame's t (in order, so that none goes backwards).
    lines_t = ['{"t":%s,"world":null}' % w for w in sorted(words, key=lambda w: float(w))]
    head = json.dumps(LandmarkHeader().to_json()) + "\n"
    (tmp_path / "n.landmarks.jsonl").write_text(head + "\n".join(lines) + "\n")
    (tmp_path / "t.landmarks.jsonl").write_text(head + "\n".join(lines_t) + "\n")
    got, fast, want, slow = read_both(tmp_path / "n.landmarks.jsonl")
    assert_same_frames(got, want)
    assert fast == slow and [n for n, _ in fast.skipped] == list(range(len(lines) - len(bad) + 2, len(lines) + 2))
    n_rows = (len(rows) // 33) * 33
    ref = np.array([[float(json.loads(w)) for w in r] for r in rows[:n_rows]]).reshape(-1, 33, 5)
    assert len(got) == len(ref)
    assert np.array_equal(np.array([f.world for f in got]).view(np.int64), ref.view(np.int64))
    got, fast, want, slow = read_both(tmp_path / "t.landmarks.jsonl")
    assert_same_frames(got, want)
    assert fast == slow == ReadReport()
    ref_t = np.array(sorted(float(json.loads(w)) for w in words))
    assert np.array_equal(np.array([f.t for f in got]).view(np.int64), ref_t.view(np.int64))


def test_bulk_reader_matches_the_line_reader_on_mangled_lines(tmp_path):
    """Good lines with bytes deleted, doubled or replaced by JSON's own characters: each read, or
    skipped for its reason, as the per-line reader does."""
    frames = synthetic_frames(8, seed=5)
    path = tmp_path / "m.landmarks.jsonl"
    lines = write_journal(path, frames)
    rng = np.random.default_rng(5)
    alphabet = list('{}[],:"-.0123456789eE+ \tNaIfnyulstr\\')
    out = [lines[0]]
    for k in range(1500):
        # Line k has t = k and keeps it (edits come after it), so no line goes backwards.
        good = lines[1 + k % 8] if k % 3 else '{"t":0,"world":null,"x":[1,-0.5e3,"a"]}'
        s = list('{"t":%d' % k + good[good.index(","):])
        for _ in range(int(rng.integers(1, 4))):
            i = int(rng.integers(len('{"t":%d' % k) + 1, len(s)))
            op = int(rng.integers(0, 3))
            if op == 0:
                del s[i]
            elif op == 1:
                s.insert(i, s[i])
            else:
                s[i] = alphabet[int(rng.integers(0, len(alphabet)))]
        out.append("".join(s))
    path.write_text("\n".join(out) + "\n")
    got, fast, want, slow = read_both(path)
    assert_same_frames(got, want)
    assert fast == slow
    assert 100 < len(got) < 1400 and len(fast.skipped) > 100      # both kinds are there


def random_solved(n: int, bones: tuple[str, ...], seed: int = 0):
    rng = np.random.default_rng(seed)
    q = rng.normal(size=(n, len(bones), 4))
    q /= np.linalg.norm(q, axis=-1, keepdims=True)
    q[:, 1] = [0.0, 0.0, 0.0, 1.0]
    q[:, 2] *= 10.0 ** rng.integers(-9, 0, (n, 1))          # tiny values: exponent notation
    q[0, 3] = [-0.0, 4e-8, -6e-8, 1e-4]                      # rounds to -0.0, 0.0 and -1e-07
    hips = rng.normal([0.0, 1.0, 0.0], 0.3, (n, 3))
    hips[1] = [1e16, 12345.678, -1e-7]
    t = np.arange(n) / 30 + 1e-9
    tracked = rng.random(n) > 0.2
    return t, tracked, q, hips


def test_bulk_pose_writer_gives_the_journal_bytes(tmp_path):
    bones = tuple(default_skeleton().names)
    t, tracked, q, hips = random_solved(5000, bones)
    q[7, 4, 0] = np.nan                                      # written as the journal writes NaN
    hips[8, 2] = np.inf
    header = PoseHeader(mirror=True, avatar="x.vrm", extra={"source": "caf\u00e9.mp4"})
    write_pose_file(tmp_path / "bulk.pose.jsonl", header, t, tracked, bones, q, hips)
    with PoseJournal(tmp_path / "journal.pose.jsonl", header) as j:
        for i in range(len(t)):
            j.write(Pose(float(t[i]), bool(tracked[i]), bones, q[i], hips[i]))
    assert (tmp_path / "bulk.pose.jsonl").read_bytes() == (tmp_path / "journal.pose.jsonl").read_bytes()


def test_bulk_pose_writer_gives_the_journal_bytes_at_every_magnitude(tmp_path):
    """Numbers from 1e-6 to 1e18 with every count of digits (and t from 0): still the journal's bytes."""
    bones = tuple(default_skeleton().names)
    rng = np.random.default_rng(6)
    n = 3000
    # Each frame's numbers within 3 decades of its own magnitude, 1e-6 to 1e18.
    mag = lambda *shape: (rng.choice([-1.0, 1.0], shape)                                   # noqa: E731
                          * 10.0 ** (rng.uniform(-6, 15, shape[0]).reshape(-1, *[1] * (len(shape) - 1))
                                     + rng.uniform(0, 3, shape)))
    q, hips = mag(n, len(bones), 4), mag(n, 3)
    d = 10.0 ** rng.integers(0, 12, (n // 2, 1, 1))
    q[::2] = np.rint(q[::2] * d) / d                                        # short decimals, some integers
    q[1::4] = 10.0 ** rng.uniform(-4.1, -3.95, (n // 4, len(bones), 4))     # around 1e-4 and 1e16, where
    hips[2::5] = 10.0 ** rng.uniform(15.9, 16.05, (n // 5, 3))              # repr and orjson lay out apart
    t = np.sort(rng.uniform(0, 1e-3, n)) * 10.0 ** rng.integers(0, 8, n)
    tracked = rng.random(n) > 0.5
    write_pose_file(tmp_path / "bulk.pose.jsonl", PoseHeader(), t, tracked, bones, q, hips)
    with PoseJournal(tmp_path / "journal.pose.jsonl", PoseHeader()) as j:
        for i in range(n):
            j.write(Pose(float(t[i]), bool(tracked[i]), bones, q[i], hips[i]))
    assert (tmp_path / "bulk.pose.jsonl").read_bytes() == (tmp_path / "journal.pose.jsonl").read_bytes()


def test_bulk_pose_file_reads_back_as_the_poses(tmp_path):
    # A skeleton without chest and neck: the contract still gets them, as identity.
    bones = tuple(b for b in default_skeleton().names if b not in ("chest", "upperChest", "neck"))
    t, tracked, q, hips = random_solved(300, bones, seed=4)
    path = tmp_path / "sub" / "r.pose.jsonl"
    write_pose_file(path, PoseHeader(), t, tracked, bones, q, hips)
    report = ReadReport()
    head, poses = read_pose_file(path, report)
    assert report == ReadReport() and head.avatar == "default" and len(poses) == len(t)
    for i, p in enumerate(poses):
        assert p.t == pytest.approx(t[i], abs=5e-7) and p.tracked == tracked[i]
        assert np.allclose(p.hips_position, hips[i], atol=6e-7, rtol=0)
        assert np.allclose([p.rotation(b) for b in bones], q[i], atol=6e-8, rtol=0)
        assert np.array_equal(p.rotation("chest"), [0, 0, 0, 1]) and np.array_equal(p.rotation("neck"), [0, 0, 0, 1])


def test_an_integer_past_a_double_is_a_skipped_line_not_a_traceback(tmp_path):
    """JSON allows integers of any size; one of 400 digits (as a coordinate or as ``t``) cannot be a
    double: that line is skipped with its reason, like any other bad line."""
    big = "1" + "0" * 400
    rows = ",".join(["[0.1,0.2,0.3,1,1]"] * 32)
    path = tmp_path / "big.landmarks.jsonl"
    path.write_text('{"format":"posebridge.landmarks","version":1,"skeleton":"blazepose33","fps":30.0}\n'
                    f'{{"t":0.0,"world":[[{big},0,0,1,1],{rows}]}}\n'
                    f'{{"t":{big},"world":[{rows},[0,0,0,1,1]]}}\n'
                    f'{{"t":0.1,"world":[{rows},[0,0,0,1,1]]}}\n')
    report = ReadReport()
    _, frames = read_landmark_file(path, report)
    assert [f.t for f in frames] == [0.1]
    assert report.skipped == [(2, "world: expected 33 rows of numbers"), (3, "'t' out of range")]

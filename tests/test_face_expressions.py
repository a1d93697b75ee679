"""Face → VRM expressions and look-at (core.face_expressions, issue 16 items 2–3).

Ground truth: tests/face_synth.py's synthetic faces — MediaPipe's canonical face (from the installed
face geometry metadata) with known blinks, jaw and gaze deformed in, posed and projected through
FaceLandmarker's virtual camera, with the blend shape scores of our face_blendshapes model run on those
landmarks. Issue 16's bars: blink and mouth weights within 0.1, gaze within 3°. Real faces:
Tasks FaceLandmarker's goldens (grace_hopper, business-person, face_pan; eyes open, mouth closed,
looking at the camera) must read as open eyes, a closed mouth and a gaze near straight ahead.
LookAt: the VRM 1.0 spec's range maps and three-vrm's appliers (which eye turns by which map).
"""
from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

import face_synth as fs
from posebridge.core import face_expressions as fx
from posebridge.core import quat
from posebridge.core.face_landmarks import BLENDSHAPE_INDEX, BLENDSHAPE_NAMES, FaceLandmarks

GOLDEN = Path(__file__).with_name("fixtures") / "golden" / "holistic"
W, H = 640, 480
RAW = fx.FaceSettings(smooth=False, auto_calibrate=False)


@pytest.fixture(scope="module")
def kit():
    return fs.face_kit()


def _face(kit, e: fs.Expression, head=(0, 0, 0), t=(0, 0, -45), blend=True, matrix=True) -> FaceLandmarks:
    canonical, bm = kit
    img, m = fs.project(fs.face_points(canonical, e), fs.head_rotation(*head), t, W, H)
    return FaceLandmarks(img, bm.run(img, W, H) if blend else None, m if matrix else None)


def _calibrated(kit, head, settings=RAW, target=None, **kw) -> fx.FaceExpressionSolver:
    s = fx.FaceExpressionSolver(target, settings)
    s.calibrate(fx.Neutral.from_measures([fx.measure(_face(kit, fs.Expression(), head, **kw), W / H)]))
    return s


CASES = [fs.Expression(0, 0, 0, 0, 0), fs.Expression(0.5, 0.3), fs.Expression(1, 1), fs.Expression(0.8, 0, 0.5),
         fs.Expression(jaw=0.25), fs.Expression(jaw=0.75, yaw=15), fs.Expression(jaw=1, pitch=-12),
         fs.Expression(0.2, 0.2, 0, -20, 10), fs.Expression(yaw=25, pitch=15), fs.Expression(yaw=-10, pitch=-20),
         fs.Expression(0.4, 0.4, 0, 12, -8)]
HEADS = [(0, 0, 0), (25, -10, 5), (-30, 15, -10), (10, 20, 15)]


@pytest.mark.parametrize("blend,matrix", [(True, True), (False, True), (True, False)],
                         ids=["scores+matrix", "no-scores", "no-matrix"])
@pytest.mark.parametrize("head", HEADS, ids=[f"head{h}" for h in HEADS])
def test_synthetic_faces_of_known_expression(kit, head, blend, matrix):
    s = _calibrated(kit, head, blend=blend, matrix=matrix)
    for e in CASES:
        r = s.solve(_face(kit, e, head, blend=blend, matrix=matrix), 0.0, W / H)
        x = r.expressions
        # blink is what both eyes share; blinkLeft/Right the rest of each (they add up on the avatar).
        assert x["blink"] + x["blinkLeft"] == pytest.approx(e.blink_left, abs=0.1), (e, x)
        assert x["blink"] + x["blinkRight"] == pytest.approx(e.blink_right, abs=0.1), (e, x)
        assert min(x["blinkLeft"], x["blinkRight"]) == 0.0
        assert x["aa"] == pytest.approx(e.jaw, abs=0.1), (e, x)
        assert max(x[v] for v in ("ih", "ou", "ee", "oh")) <= 0.1, (e, x)   # a plain jaw is aa alone
        assert all(x[k] == 0.0 for k in fx.EMOTIONS)
        if max(e.blink_left, e.blink_right) < 0.5:
            assert r.look_at[0] == pytest.approx(e.yaw, abs=3.0), (e, r.look_at)
            assert r.look_at[1] == pytest.approx(e.pitch, abs=3.0), (e, r.look_at)
        assert set(r.eye_bones) == {"leftEye", "rightEye"}   # a default (bone) lookAt


def test_the_definitions_shared_with_the_synthetic_faces(kit):
    """The constants the solver's scale rests on are the canonical face's own measures."""
    canonical, _ = kit
    v = canonical.T
    assert np.linalg.norm(v[263] - v[33]) == pytest.approx(fx.CANONICAL_EYE_SPAN_CM, abs=1e-4)
    np.testing.assert_allclose(fx._CANON_FRAME_POINTS, v[[33, 263, 10, 152]], atol=1e-5)
    assert fx.lid_gap(v, fx.LEFT_UPPER, fx.LEFT_LOWER) == pytest.approx(fx.CANONICAL_LID_GAP_CM, abs=1e-5)
    assert np.linalg.norm(v[61] - v[291]) == pytest.approx(fx.CANONICAL_MOUTH_WIDTH_CM, abs=1e-5)
    opened = fs.face_points(canonical, fs.Expression(jaw=1.0)).T
    grow = np.linalg.norm(opened[13] - opened[14]) - np.linalg.norm(v[13] - v[14])
    assert grow == pytest.approx(fx.JAW_OPEN_CM, abs=1e-3)


def test_mirror_swaps_the_sides_and_the_yaw(kit):
    e = fs.Expression(blink_left=0.9, yaw=15, pitch=5)
    plain = _calibrated(kit, (0, 0, 0)).solve(_face(kit, e), 0.0, W / H)
    mirrored = _calibrated(kit, (0, 0, 0), fx.FaceSettings(mirror=True, smooth=False, auto_calibrate=False))
    m = mirrored.solve(_face(kit, e), 0.0, W / H)
    assert plain.expressions["blinkLeft"] > 0.8 and plain.expressions["blinkRight"] == 0.0
    assert m.expressions["blinkRight"] > 0.8 and m.expressions["blinkLeft"] == 0.0
    assert m.look_at[0] == pytest.approx(-plain.look_at[0]) and m.look_at[1] == pytest.approx(plain.look_at[1])


def test_the_first_second_calibrates_and_calibrate_restarts_it(kit):
    """A user whose resting eyes sit 6° left and 5° down of the mesh's straight ahead and whose lips rest
    apart (jaw 0.2): after the first second that is neutral — gaze 0, mouth closed."""
    rest = fs.Expression(jaw=0.2, yaw=6, pitch=-5)
    s = fx.FaceExpressionSolver(settings=fx.FaceSettings(smooth=False))
    assert s.calibrating
    first = s.solve(_face(kit, rest), 0.0, W / H)
    assert first.expressions["aa"] > 0.15          # the defaults: those parted lips read as a mouth open
    for i in range(1, 32):
        r = s.solve(_face(kit, rest), i / 30, W / H)
    assert not s.calibrating
    assert abs(r.look_at[0]) < 0.5 and abs(r.look_at[1]) < 0.5 and r.expressions["aa"] < 0.02
    look = s.solve(_face(kit, fs.Expression(jaw=0.2, yaw=16, pitch=-5)), 1.1, W / H)
    assert look.look_at[0] == pytest.approx(10.0, abs=3.0)
    s.calibrate()                                  # on demand: the next second is the new neutral
    assert s.calibrating
    for i in range(32):
        r = s.solve(_face(kit, fs.Expression()), 2 + i / 30, W / H)
    assert not s.calibrating and r.expressions["aa"] < 0.02 and abs(r.look_at[0]) < 0.5


def test_smoothing_follows_a_blink_within_a_few_frames(kit):
    s = _calibrated(kit, (0, 0, 0), fx.FaceSettings(auto_calibrate=False))
    open_, shut = _face(kit, fs.Expression()), _face(kit, fs.Expression(1, 1))
    for i in range(10):
        assert s.solve(open_, i / 30, W / H).expressions["blink"] < 0.05
    seen = [s.solve(shut, (10 + i) / 30, W / H).expressions["blink"] for i in range(6)]
    assert 0.0 < seen[0] < 0.9          # smoothed: not the whole step at once …
    assert seen[3] > 0.9                # … but a blink (~100 ms) still closes the eyes
    assert seen == sorted(seen)         # and no overshoot back and forth


def _golden_faces(clip: str):
    lines = (GOLDEN / f"{clip}.face_landmarker.jsonl").read_text().splitlines()
    head = json.loads(lines[0])
    for ln in lines[1:]:
        r = json.loads(ln)
        f = r["face_landmarker"]
        if not f or not f.get("face"):
            continue
        b = f["blendshapes"]
        scores = np.array([b[n] for n in BLENDSHAPE_NAMES]) if isinstance(b, dict) else np.asarray(b, float)
        yield r["t"], head["width"] / head["height"], FaceLandmarks(np.asarray(f["face"], float), scores,
                                                                      np.asarray(f["matrix"], float))


@pytest.mark.parametrize("clip", ["grace_hopper.image", "business-person.image", "face_pan.video"])
def test_real_faces_eyes_open_mouth_closed_looking_ahead(clip):
    """Uncalibrated defaults on MediaPipe's own landmarks of real faces (FaceLandmarker's eyeBlink
    scores on them: 0.05–0.16): no blink, no viseme, gaze within 10° of straight ahead."""
    s = fx.FaceExpressionSolver(settings=fx.FaceSettings(auto_calibrate=False))
    n = 0
    for t, aspect, face in _golden_faces(clip):
        r = s.solve(face, t, aspect)
        x = r.expressions
        assert max(x["blink"] + x["blinkLeft"], x["blink"] + x["blinkRight"]) < 0.15, (t, x)
        assert max(x[v] for v in fx.VISEMES) < 0.1, (t, x)
        assert abs(r.look_at[0]) < 10 and abs(r.look_at[1]) < 10, (t, r.look_at)
        n += 1
    assert n >= 1


def test_a_face_with_its_eyelids_shut_on_real_landmarks_reads_as_a_blink():
    """grace_hopper's own landmarks with each upper lid moved onto its lower lid (in the image)."""
    t, aspect, face = next(_golden_faces("grace_hopper.image"))
    img = face.image.copy()
    for up, lo in ((fx.LEFT_UPPER, fx.LEFT_LOWER), (fx.RIGHT_UPPER, fx.RIGHT_LOWER)):
        o = np.argsort(img[list(lo), 0])
        xs, ys = img[list(lo), 0][o], img[list(lo), 1][o]
        for i in up:
            img[i, 1] = np.interp(img[i, 0], xs, ys)
    r = fx.FaceExpressionSolver(settings=RAW).solve(FaceLandmarks(img, face.blendshapes, face.matrix), t, aspect)
    assert r.expressions["blink"] > 0.9


def test_perfect_sync_drives_the_avatars_arkit_names(kit):
    names = [f"BlendShape.{n[0].upper()}{n[1:]}" for n in fx.ARKIT_NAMES] + ["blink", "aa"]
    target = fx.ExpressionTarget.from_names(names)
    assert len(target.perfect_sync) == 51 and target.perfect_sync["eyeBlinkLeft"] == "BlendShape.EyeBlinkLeft"
    face = _face(kit, fs.Expression(blink_left=1.0, jaw=0.6))
    r = fx.FaceExpressionSolver(target, RAW).solve(face, 0.0, W / H)
    assert set(r.expressions) == {target.perfect_sync[a] for a in fx.ARKIT_NAMES}   # no presets beside them
    for a in fx.ARKIT_NAMES:
        assert r.expressions[target.perfect_sync[a]] == pytest.approx(face.blendshape(a))
    m = fx.FaceExpressionSolver(target, fx.FaceSettings(mirror=True, smooth=False, auto_calibrate=False))
    rm = m.solve(face, 0.0, W / H).expressions
    assert rm["BlendShape.EyeBlinkRight"] == pytest.approx(face.blendshape("eyeBlinkLeft"))
    assert rm["BlendShape.JawOpen"] == pytest.approx(face.blendshape("jawOpen"))
    assert fx.perfect_sync_names(["Joy", "A", "eyeblinkleft"]) == {"eyeBlinkLeft": "eyeblinkleft"}


def test_emotions_only_where_the_user_maps_them(kit):
    face = _face(kit, fs.Expression())
    b = face.blendshapes.copy()
    b[BLENDSHAPE_INDEX["mouthSmileLeft"]] = b[BLENDSHAPE_INDEX["mouthSmileRight"]] = 0.9
    smiling = FaceLandmarks(face.image, b, face.matrix)
    plain = fx.FaceExpressionSolver(settings=RAW).solve(smiling, 0.0, W / H).expressions
    assert plain["happy"] == 0.0
    settings = fx.FaceSettings(smooth=False, auto_calibrate=False,
                               emotions={"happy": {"mouthSmileLeft": 0.6, "mouthSmileRight": 0.6}})
    mapped = fx.FaceExpressionSolver(settings=settings).solve(smiling, 0.0, W / H).expressions
    assert mapped["happy"] == pytest.approx(1.0)          # 0.6·0.9 + 0.6·0.9, clamped
    with pytest.raises(ValueError, match="face emotion mapping"):
        fx.FaceExpressionSolver(settings=fx.FaceSettings(emotions={"happy": {"smile": 1.0}}))


def _direction(q: np.ndarray) -> tuple[float, float]:
    d = quat.rotate(q, np.array([0.0, 0.0, 1.0]))     # the eye's forward, VRM1 normalized (+Z ahead, +X left)
    return math.degrees(math.atan2(d[0], d[2])), math.degrees(math.asin(d[1]))


def test_look_at_as_the_avatars_vrm_look_at_says():
    spec = fx.LookAtSpec("bone", fx.RangeMap(90, 8), fx.RangeMap(90, 12), fx.RangeMap(45, 10), fx.RangeMap(30, 6))
    eyes = fx.eye_rotations(spec, 45.0, 15.0)      # look to the avatar's left and up
    ly, lp = _direction(eyes["leftEye"])
    ry, rp = _direction(eyes["rightEye"])
    assert ly == pytest.approx(6.0) and ry == pytest.approx(4.0)   # left eye outward (12·½), right inward (8·½)
    assert lp == pytest.approx(3.0) and rp == pytest.approx(3.0)   # up: 6·(15/30)
    eyes = fx.eye_rotations(spec, -90.0, -90.0)    # right and down, saturated
    assert _direction(eyes["leftEye"]) == pytest.approx((-8.0, -10.0))
    assert _direction(eyes["rightEye"]) == pytest.approx((-12.0, -10.0))
    ex = fx.LookAtSpec.default("expression")
    assert fx.look_expressions(ex, 45.0, -30.0) == pytest.approx(
        {"lookLeft": 0.5, "lookRight": 0.0, "lookUp": 0.0, "lookDown": 1 / 3})


def test_expression_look_at_avatar_gets_look_weights_not_bones(kit):
    target = fx.ExpressionTarget(look_at=fx.LookAtSpec.default("expression"))
    s = _calibrated(kit, (0, 0, 0), target=target)
    r = s.solve(_face(kit, fs.Expression(yaw=-18, pitch=9)), 0.0, W / H)
    assert r.eye_bones is None
    assert r.expressions["lookRight"] == pytest.approx(18 / 90, abs=3 / 90)
    assert r.expressions["lookUp"] == pytest.approx(9 / 90, abs=3 / 90)
    assert r.expressions["lookLeft"] == 0.0 and r.expressions["lookDown"] == 0.0


def test_unusable_points_are_no_solution(kit):
    face = _face(kit, fs.Expression())
    bad = face.image.copy()
    bad[5, 0] = np.nan
    s = fx.FaceExpressionSolver(settings=RAW)
    assert s.solve(FaceLandmarks(bad, face.blendshapes, face.matrix), 0.0, W / H) is None
    flat = np.zeros_like(face.image)
    assert s.solve(FaceLandmarks(flat, None, None), 0.0, W / H) is None

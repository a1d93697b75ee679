"""The avatar in the world (issue 17): the camera's tilt taken out of the pose, the hips moving over the
floor in metres, planted feet held. Ground truth: CMU 01_01 (a walk across the room, 3.7 m toward the camera) and the
mocapbank clip (in place, crouching) seen through a pinhole camera 1 m high, pitched down 0°, 20°
and 35°, with MediaPipe-level noise (tests/world_eval.py). The bars are the issue's: whole-body lean
median ≤ 4°, root horizontal median ≤ 3 cm after the first frame's offset, drift ≤ 5 cm; feet sliding
during true contacts median ≤ 3 cm, p95 ≤ 10 cm (offline), never more than 2 cm below the floor."""
from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from posebridge.core import landmarks as L
from posebridge.core import tilt
from posebridge.core.landmarks import LandmarkFrame
from posebridge.core.skeleton import default_skeleton
from posebridge.core import solver as S
from posebridge.core.solver import Solver, SolverConfig
from posebridge.protocols.vrm import load_avatar
from solver_eval import FIXTURES
from world_eval import (Camera, contact_slides, measure, observe, person_leg, resampled, scene, solve,
                        solved_soles, summary)

CLIPS = ("cmu_01_01", "mocapbank")
MODES = {"live": (SolverConfig(), True), "offline": (SolverConfig(smoothing="offline"), False)}


@pytest.fixture(scope="module")
def skel():
    return load_avatar(FIXTURES / "avatars" / "addon_debug_robot_vrm1.vrm").skeleton


def _run(skel, clip, pitch, cfg, live, seed=0, **cam):
    sc = scene(clip)
    seen = observe(sc, Camera(pitch_deg=pitch, **cam), seed=seed)
    local, hips, tilts = solve(skel, sc, seen, cfg, live)
    return summary(measure(skel, sc, seen, local, hips, tilts)), hips, tilts


@pytest.mark.parametrize("mode", MODES)
@pytest.mark.parametrize("pitch", [0.0, 20.0, 35.0])
@pytest.mark.parametrize("clip", CLIPS)
def test_lean_and_root(skel, clip, pitch, mode):
    cfg, live = MODES[mode]
    s, _, tilts = _run(skel, clip, pitch, cfg, live)
    today, _, _ = _run(skel, clip, pitch, SolverConfig(root_motion=False, smoothing=cfg.smoothing), False)
    assert s["up.med"] <= 4.0, s
    assert s["root.med"] <= 0.03 and s["drift"] <= 0.05, s
    assert tilts[-1]["source"] == "floor"
    # Feet: none below the floor; planted ones held, on this robot (its pelvis 0.5 m wide) as on
    # human proportions. What plants and releases a foot is the person's: the drift (the robot's
    # unlocked foot swings further on a turn: released by that, live mocapbank slid 12–16 cm p95,
    # offline CMU 11–12 cm) and the speed (judged on the robot's foot, which moves while the
    # person's stands, the lock took hold late and held the foot where it had got to: live on the
    # walk median 3.4–3.6 cm, p95 10.6–11.1 cm; now 1.4–2.4 and 4.6–7.5 cm over three seeds).
    assert s["sink.max"] <= 0.02, s
    assert s["slide.med"] <= 0.03 and s["slide.p95"] <= 0.10, s
    assert today["slide.med"] > 0.05, today
    if pitch == 0.0:
        # A level camera: within 0.2° of today's (which knows it is level). The soles of this marker
        # model stand unevenly (CMU's left toe 0.8 cm above its right, heels and toes at different
        # heights): the floor they show is tipped by 0.6–1.0°, which leaned the live walk and crouch
        # 0.3–0.5° more than today's. The prior's level share (tilt.LEVEL_SHARE) reads a floor that
        # cannot tell its camera from a level one as level.
        assert s["up.med"] <= today["up.med"] + 0.2, (s, today)
    else:
        # The check can fail: today's solve leans by the camera's pitch.
        assert today["up.med"] >= pitch - 3.0, today
    # Today, every frame's hips are at the avatar's rest x, z.
    assert today["root.med"] > 0.1 or clip == "mocapbank"


def test_tilt_never_jumps_and_converges_live(skel):
    """Live, the applied tilt starts at the first estimate (the body's vertical: CMU 01_01 starts
    with a jump, leaning) and turns at most 30°/s, reaching the floor's within 4 s and staying."""
    sc = scene("cmu_01_01")
    seen = observe(sc, Camera(pitch_deg=35.0))
    _, _, tilts = solve(skel, sc, seen, SolverConfig(), True)
    up = np.stack([tilt.up_from_pitch_roll(d["pitch_deg"], d["roll_deg"]) for d in tilts])
    step = np.degrees(np.arccos(np.clip(np.sum(up[1:] * up[:-1], -1), -1, 1)))
    dt = np.diff(sc.t)
    assert np.all(step <= 30.0 * dt + 0.02), step.max()
    err = np.degrees(np.arccos(np.clip(up @ seen.up, -1, 1)))
    assert np.all(err <= 10.0), err.max()      # from the first frame (not the level camera, 35° off)
    assert np.all(err[sc.t >= 4.0] <= 4.0), err[sc.t >= 4.0].max()


def test_given_pitch_is_used_as_is(skel):
    s, _, tilts = _run(skel, "cmu_01_01", 20.0, SolverConfig(camera_pitch_deg=20.0), True)
    assert {d["source"] for d in tilts} == {"given"} and tilts[-1]["pitch_deg"] == 20.0
    assert s["tilt.med"] < 1e-6 and s["up.med"] <= 4.0
    wrong, _, _ = _run(skel, "cmu_01_01", 20.0, SolverConfig(camera_pitch_deg=0.0), True)
    assert wrong["up.med"] >= 17.0


def test_a_wrong_field_of_view_grows_the_errors_smoothly(skel):
    """The camera is 60°; the solver told 40–80°: nothing breaks, the root's error grows with the
    mistake and stays finite and small next to the walk (3.7 m)."""
    root, up = {}, {}
    for fov in (40.0, 50.0, 55.0, 60.0, 65.0, 70.0, 80.0):
        s, hips, _ = _run(skel, "cmu_01_01", 20.0, SolverConfig(camera_fov_deg=fov, smoothing="offline"), False)
        assert np.isfinite(hips).all()
        root[fov], up[fov] = s["root.med"], s["up.med"]
    assert root[60.0] <= 0.03
    assert root[55.0] < root[50.0] < root[40.0] and root[65.0] < root[70.0] < root[80.0], root
    assert root[60.0] < min(root[55.0], root[65.0])
    assert max(root.values()) < 1.0 and max(up.values()) < 10.0, (root, up)


def test_a_person_who_never_stands_still_falls_back_to_the_body(skel):
    """The whole walk drifting sideways at 0.5 m/s (a treadmill turned across the view): no sole is
    ever still, the tilt comes from the body's vertical, and says so."""
    sc = scene("cmu_01_01")
    drift = np.zeros_like(sc.hips)
    drift[:, 0] = 0.5 * sc.t
    moving = dataclasses.replace(sc, points=sc.points + drift[:, None], hips=sc.hips + drift,
                                 contact=np.zeros_like(sc.contact))
    seen = observe(moving, Camera(pitch_deg=20.0))
    for cfg, live in MODES.values():
        local, hips, tilts = solve(skel, moving, seen, cfg, live)
        s = summary(measure(skel, moving, seen, local, hips, tilts))
        assert tilts[-1]["source"] == "body", tilts[-1]
        assert s["up.med"] <= 7.0 and s["root.med"] <= 0.05, s


def test_a_clip_starting_with_the_feet_out_of_view(skel):
    """The first 2 s: knees down out of the frame (MediaPipe: low visibility, points extrapolated
    past the image's edge). Nothing breaks, the hips still move, and once the feet are in view the
    tilt comes from the floor."""
    sc = scene("cmu_01_01")
    seen = observe(sc, Camera(pitch_deg=20.0))
    early = sc.t < 2.0
    legs = [L.LEFT_KNEE, L.RIGHT_KNEE, L.LEFT_ANKLE, L.RIGHT_ANKLE, L.LEFT_HEEL, L.RIGHT_HEEL,
            L.LEFT_FOOT_INDEX, L.RIGHT_FOOT_INDEX]
    seen.world[np.ix_(early, legs, [3, 4])] = 0.05
    seen.image[np.ix_(early, legs, [1])] = np.maximum(seen.image[np.ix_(early, legs, [1])], 1.02)
    for cfg, live in MODES.values():
        local, hips, tilts = solve(skel, sc, seen, cfg, live)
        assert np.isfinite(local).all() and np.isfinite(hips).all()
        s = summary(measure(skel, sc, seen, local, hips, tilts))
        assert tilts[-1]["source"] == "floor" and s["tilt.end"] <= 3.0, (tilts[-1], s)
        assert s["root.med"] <= 0.05 and s["up.med"] <= 5.0, s
    # Live, no estimate until the legs are seen: level, then a turn at the fast rate, never a jump.
    assert tilts[0]["source"] in ("none", "floor") or not live


def test_no_root_motion_is_todays_solve():
    """``root_motion=False``: the numbers of a solve without image rows, frame for frame (the hips
    at the rest x, z), whatever the image says."""
    skel = default_skeleton()
    sc = scene("mocapbank")
    seen = observe(sc, Camera(pitch_deg=20.0))
    a = Solver(skel, SolverConfig(root_motion=False)).solve_rows(sc.t, seen.world, None, seen.image)
    b = Solver(skel, SolverConfig()).solve_rows(sc.t, seen.world)
    assert np.array_equal(a[0], b[0]) and np.array_equal(a[1], b[1])
    assert np.all(a[1][:, [0, 2]] == skel.rest[0][[0, 2]])


def test_absolute_root_and_mirror():
    """``root="absolute"``: the hips at the camera-relative place (the camera 2.5 m in front of the
    walk's end: the first frame 6.2 m away, in front of the avatar being −Z); mirrored, x flips."""
    skel = default_skeleton()
    sc = scene("cmu_01_01")
    seen = observe(sc, Camera(pitch_deg=20.0))
    _, hips, _ = solve(skel, sc, seen, SolverConfig(root="absolute", smoothing="offline"), False)
    from world_eval import person_leg
    from posebridge.core.solver import F_LEG_CHAIN
    scale = Solver(skel, SolverConfig())._rig.rf[F_LEG_CHAIN] / person_leg(sc)
    centre_z = np.max(sc.hips[:, 2]) + 2.5
    assert np.median(np.abs(hips[:, 2] / scale - (sc.hips[:, 2] - centre_z))) <= 0.05
    _, a, _ = solve(skel, sc, seen, SolverConfig(smoothing="offline"), False)
    _, m, _ = solve(skel, sc, seen, SolverConfig(smoothing="offline", mirror=True), False)
    assert np.abs(a[:, 0]).max() > 0.03
    assert np.allclose(m[:, 0], -a[:, 0], atol=0.01) and np.allclose(m[:, 2], a[:, 2], atol=0.01)


def test_live_one_frame_at_a_time_equals_the_batch():
    skel = default_skeleton()
    sc = scene("mocapbank")
    seen = observe(sc, Camera(pitch_deg=35.0))
    cfg = SolverConfig(smoothing_lag=2)
    s = Solver(skel, cfg)
    poses = [p for f in seen.frames(sc.t) if (p := s.solve(f)) is not None] + s.flush()
    local, hips, _ = Solver(skel, cfg).solve_rows(sc.t, seen.world, None, seen.image)
    assert np.abs(np.stack([p.hips_position for p in poses]) - hips).max() < 1e-12
    assert np.abs(np.stack([p.rotations for p in poses]) - local).max() < 1e-12


@pytest.mark.parametrize("clip, at", [("mocapbank", 200), ("cmu_01_01", 300)])
def test_recalibrate_re_estimates_without_a_jump(clip, at):
    skel = default_skeleton()
    sc = scene(clip)
    seen = observe(sc, Camera(pitch_deg=20.0))
    s = Solver(skel, SolverConfig())
    frames = seen.frames(sc.t)
    for f in frames[:at]:
        s.solve(f)
    before = s.tilt
    s.recalibrate()
    assert s.tilt["pitch_deg"] == before["pitch_deg"]
    pitch = [before["pitch_deg"]]
    for f in frames[at:]:
        s.solve(f)
        pitch.append(s.tilt["pitch_deg"])
    assert s.tilt["source"] == "floor" and abs(s.tilt["pitch_deg"] - 20.0) <= 3.0
    # It turns from where it was toward the fresh estimate at most at the fast rate per frame
    # (the first estimate afresh is degrees off: turned to at once, it would jump; on the walk 4.8°).
    dt = float(np.median(np.diff(sc.t)))
    assert np.abs(np.diff(pitch)).max() <= tilt.FAST_DEG_S * dt + 0.05, np.abs(np.diff(pitch)).max()
    assert np.abs(np.array(pitch) - before["pitch_deg"]).max() >= 1.5     # (the check can fail)


def test_bad_camera_settings_are_refused():
    for kw in ({"camera_fov_deg": 0.0}, {"camera_fov_deg": float("nan")}, {"camera_aspect": -1.0},
               {"camera_pitch_deg": 95.0}, {"root": "sideways"}):
        with pytest.raises(ValueError):
            SolverConfig(**kw)
    with pytest.raises(ValueError):
        Solver(default_skeleton()).solve(LandmarkFrame(0.0, np.zeros((33, 5)), np.zeros((5, 3))))


@pytest.mark.parametrize("clip", CLIPS)
def test_feet_stay_planted(clip):
    """The issue's bars on human proportions (the default skeleton), offline: slide during true
    contacts median ≤ 3 cm, p95 ≤ 10 cm, never below the floor."""
    s, _, _ = _run(default_skeleton(), clip, 20.0, SolverConfig(smoothing="offline"), False)
    assert s["slide.med"] <= 0.03 and s["slide.p95"] <= 0.10 and s["sink.max"] <= 0.02, s


@pytest.mark.parametrize("pitch", [0.0, 20.0])
def test_a_glitched_first_frame_does_not_drag_the_planted_feet_live(pitch):
    """CMU 01_01's first frame is a glitch (the right toe 17 cm off, the nose 5.5 cm, against frame
    1) while the feet are planted. Live, the filter's start-up check (core.filters.START_GATE)
    restarts what the next frames contradict instead of following the velocity the glitch made up:
    slide p95 ≤ 10 cm on human proportions (without it 10.0 cm at 0°, 11.1 cm at 20°)."""
    s, _, _ = _run(default_skeleton(), "cmu_01_01", pitch, SolverConfig(), True)
    assert s["slide.med"] <= 0.03 and s["slide.p95"] <= 0.10 and s["sink.max"] <= 0.02, s


def test_foot_lock_holds_planted_feet():
    """The same walk without the lock slides more (live, where the filter smooths least): the lock
    is what holds the feet."""
    skel = default_skeleton()
    on, _, _ = _run(skel, "cmu_01_01", 20.0, SolverConfig(), True)
    off, _, _ = _run(skel, "cmu_01_01", 20.0, SolverConfig(foot_lock=False), True)
    assert on["slide.med"] < 0.8 * off["slide.med"], (on, off)
    assert on["sink.max"] <= 0.02 and off["sink.max"] <= 0.02       # (the hips rise either way)


def test_feet_found_planted_are_held_while_the_tilt_settles_live():
    """CMU 01_01 starts standing. Live at 35° (noise seed 1) the first estimate (the body's
    vertical over the stance) is off by 5°, and in its first second the tilt turns 8° at the fast
    rate: the whole body about the hips, the unlocked feet 12 cm. A foot found on the floor is held
    from the first frame (there is no speed to judge by until FOOT_SPAN_S has passed), and the
    speed that plants a foot is the person's with the tilt's turn taken out: the feet's first
    contacts (the first 1.8 s) slide at most 3 cm (they slid 11–12 cm), and the walk's first
    contact after the floor's estimate corrects the stance's by 4° (at 2.5 s) at most 6 cm (9)."""
    skel = default_skeleton()
    sc = scene("cmu_01_01")
    seen = observe(sc, Camera(pitch_deg=35.0), seed=1)
    local, hips, tilts = solve(skel, sc, seen, SolverConfig(), True)
    assert max(d["pitch_deg"] for d in tilts[:30]) - min(d["pitch_deg"] for d in tilts[:30]) >= 6.0   # (it settles)
    scale = Solver(skel, SolverConfig(smoothing="off"))._rig.rf[S.F_LEG_CHAIN] / person_leg(sc)
    slides = contact_slides(sc, solved_soles(skel, local, hips) / scale)
    first = [d for j, s0, d in slides if s0 <= 3]
    assert len(first) >= 2 and max(d.max() for d in first) <= 0.03, [round(d.max(), 3) for d in first]
    walk = [d for j, s0, d in slides if 65 <= s0 <= 75]
    assert walk and max(d.max() for d in walk) <= 0.06, [round(d.max(), 3) for d in walk]


@pytest.mark.parametrize("fps", [15.0, 60.0])
def test_other_frame_rates(fps):
    """The walk at 15 and 60 fps (the mocap resampled), live at 20°: the same bars. The tilt's
    stillness test and the feet's speed look back over a time, not a count of frames (at 60 fps
    the 8 frames the tilt kept were 0.13 s, under its 0.15 s: no sole point was ever still, no
    floor, the tilt 3.1° off and the lean 4.1°; the feet's 12 frames were 0.18 s, under their
    0.25 s: no foot was ever planted, slide p95 15.6 cm), and evidence counts per second (its
    noise is correlated over time, not frame by frame)."""
    skel = default_skeleton()
    sc = resampled(scene("cmu_01_01"), fps)
    seen = observe(sc, Camera(pitch_deg=20.0), seed=1)
    local, hips, tilts = solve(skel, sc, seen, SolverConfig(), True)
    s = summary(measure(skel, sc, seen, local, hips, tilts))
    assert tilts[-1]["source"] == "floor" and s["tilt.med"] <= 1.5 and s["up.med"] <= 4.0, s
    assert s["root.med"] <= 0.03 and s["drift"] <= 0.05, s
    assert s["slide.med"] <= 0.03 and s["slide.p95"] <= 0.10 and s["sink.max"] <= 0.02, s


def test_unlevel_turns_back_what_level_turned():
    """tilt.unlevel: the level frame's vector back in the camera frame whose up is u (the solver
    takes the person's foot back to the camera frame with it: where the camera saw it, which no
    tilt estimate moves), the inverse of tilt.level, and up itself goes to (0, −1, 0) and back."""
    v = np.array([0.12, 0.85, -0.2])
    for pitch, roll in ((0.0, 0.0), (10.0, 1.0), (35.0, -3.0), (60.0, 8.0)):
        u = tilt.up_from_pitch_roll(pitch, roll)
        assert np.allclose(tilt.unlevel(u, *tilt.level(u, *v)), v, atol=1e-12)
        assert np.allclose(tilt.level(u, *tilt.unlevel(u, *v)), v, atol=1e-12)
        assert np.allclose(tilt.unlevel(u, 0.0, -1.0, 0.0), u, atol=1e-12)
        assert np.isclose(np.linalg.norm(tilt.unlevel(u, *v)), np.linalg.norm(v))


@pytest.mark.parametrize("pitch", [0.0, 20.0, 35.0])
def test_feet_stay_planted_live_when_the_clip_starts_planted(pitch):
    """Live, on human proportions: mocapbank starts with both feet planted from its first frame,
    while the tilt is still the first estimate's (the body's vertical). That estimate is weighed
    against the prior that cameras stand level sideways (tilt.PRIOR_ROLL_DEG), so the feet do not
    swing sideways as the floor's estimate takes over: slide p95 ≤ 10 cm (was 10–18.5 cm when the
    body's 10° roll was applied as is)."""
    s, _, _ = _run(default_skeleton(), "mocapbank", pitch, SolverConfig(), True)
    assert s["slide.med"] <= 0.03 and s["slide.p95"] <= 0.10 and s["sink.max"] <= 0.02, s


def test_the_estimate_is_weighed_against_a_level_prior():
    """tilt._shrink: an estimate's pitch and roll each scaled by prior² / (prior² + σ²): a body
    vertical (σ = BODY_SIGMA_DEG) keeps most of its pitch but little of its roll; a well-fitted floor
    (σ small) keeps both."""
    def shrunk(pitch, roll, sigma_deg):
        u = tilt.up_from_pitch_roll(pitch, roll)
        return tilt.pitch_roll(np.array(tilt._shrink(u[0], u[1], u[2], np.radians(sigma_deg))))

    pp, pr, sb = tilt.PRIOR_PITCH_DEG ** 2, tilt.PRIOR_ROLL_DEG ** 2, tilt.BODY_SIGMA_DEG ** 2
    p, r = shrunk(35.0, 10.0, tilt.BODY_SIGMA_DEG)
    assert p == pytest.approx(35.0 * pp / (pp + sb), abs=0.05) and p > 30.0, p
    assert r == pytest.approx(10.0 * pr / (pr + sb), abs=0.05) and r < 2.5, r
    p, r = shrunk(35.0, 3.0, 0.3)
    assert abs(p - 35.0) < 0.01 and abs(r - 3.0) < 0.03, (p, r)


def test_the_floor_is_trusted_along_its_spread_only():
    """tilt._floor_normal: the floor's tilt toward each direction is known to SOLE_BIAS_M (the soles'
    unknown heights, which no number of frames averages away) over the sole points' spread that
    way. Still sole points of a walk toward a level camera (3 m along the view, ±10 cm sideways):
    the pitch is pinned (error under a degree), the roll is not (several degrees), so the prior
    keeps the roll level and the pitch as measured."""
    rng = np.random.default_rng(0)
    n = 600
    pts = np.stack([rng.uniform(-0.1, 0.1, n), np.full(n, 1.0), rng.uniform(2.0, 5.0, n)], axis=1)
    # A floor rolled 2° and pitched 3° (camera frame, y down), points 5 mm noisy off it.
    up = tilt.up_from_pitch_roll(3.0, 2.0)
    pts -= np.outer(pts @ up + 1.0, up)
    pts += rng.normal(0.0, 0.005, (n, 1)) * up
    st = np.zeros(tilt.T_SIZE)
    st[tilt.T_W] = n
    st[tilt.T_W + 1:tilt.T_W + 4] = pts.sum(0)
    st[tilt.T_W + 4:tilt.T_W + 10] = [pts[:, a] @ pts[:, b] for a, b in ((0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2))]
    nx, ny, nz, cpp, cpr, crr = tilt._floor_normal(st, 0, 0.0, -1.0, 0.0)
    p, r = tilt.pitch_roll(np.array([nx, ny, nz]))
    assert abs(p - 3.0) < 0.2 and abs(r - 2.0) < 1.0, (p, r)
    sd_p, sd_r = np.degrees(np.sqrt(cpp)), np.degrees(np.sqrt(crr))
    # SOLE_BIAS_M over each spread (std: 0.87 m along, 5.8 cm across), the noise's share small.
    assert np.degrees(tilt.SOLE_BIAS_M / 0.87) <= sd_p < 1.0, sd_p
    assert np.degrees(tilt.SOLE_BIAS_M / 0.058) <= sd_r < 1.3 * np.degrees(tilt.SOLE_BIAS_M / 0.058), sd_r
    post = tilt.pitch_roll(np.array(tilt._posterior(nx, ny, nz, cpp, cpr, crr)))
    assert abs(post[0] - p) < 0.05 and abs(post[1]) < 0.5 * abs(r), (post, p, r)


def test_reset_forgets_the_image_size_a_frame_gave():
    """A solver reused after ``reset`` (one per batch worker, say) solves the next clip as a fresh
    one would: the last clip's frame size (here 4:3, against the configured 16:9) must not stay in
    its camera model."""
    sc = scene("cmu_01_01")
    frames = observe(sc, Camera(pitch_deg=20.0)).frames(sc.t)[:60]
    cfg = SolverConfig(smoothing="live")
    fresh = [p.hips_position for p in map(Solver(default_skeleton(), cfg).solve, frames) if p]
    used = Solver(default_skeleton(), dataclasses.replace(cfg))
    for f in frames:
        used.solve(dataclasses.replace(f, image_size=(640, 480)))
    used.reset()
    again = [p.hips_position for p in map(used.solve, frames) if p]
    # Kept, the 4:3 model moves these hips by up to 13 cm.
    np.testing.assert_array_equal(np.array(again), np.array(fresh))


def test_a_frames_image_size_is_solver_state_not_configuration():
    """A frame's size sets the camera model's aspect ratio in the solver (``Solver.camera_aspect``,
    what ``/status`` reports) and leaves the caller's SolverConfig as configured: one config may be
    shared (run reads it for the face and the report), and the next solver built from it must not
    inherit the last source's frame shape."""
    from posebridge.solving import camera_report
    sc = scene("cmu_01_01")
    frame = observe(sc, Camera(pitch_deg=20.0)).frames(sc.t)[0]
    cfg = SolverConfig()
    s = Solver(default_skeleton(), cfg)
    assert s.camera_aspect == pytest.approx(16.0 / 9.0)
    s.solve(dataclasses.replace(frame, image_size=(640, 480)))
    assert cfg.camera_aspect == pytest.approx(16.0 / 9.0)
    assert s.camera_aspect == pytest.approx(4.0 / 3.0)
    assert camera_report(s)["aspect"] == pytest.approx(1.3333)
    s.set_image_size(1080, 1920)
    assert s.camera_aspect == pytest.approx(0.5625) and cfg.camera_aspect == pytest.approx(16.0 / 9.0)
    s.reset()
    assert s.camera_aspect == pytest.approx(16.0 / 9.0)
    with pytest.raises(ValueError):
        s.set_image_size(0, 480)


@pytest.mark.parametrize("mode", MODES)
@pytest.mark.parametrize("pitch", [0.0, 20.0, 35.0])
def test_boxing_on_the_balls_of_the_feet(skel, pitch, mode):
    """The synthetic boxing clip (tests/world_boxing.py: a guard on bent knees and the balls of the
    feet, bouncing, punching, two steps and back): the issue's lean bar for boxing (≤ 7°), the root
    bars, none below the floor, the tilt from the floor. Without the bent-legs body witness
    (tilt.BENT_SIGMA_DEG) the pitched camera was never estimated (source none: a 20–35° lean);
    without the toes' own plane (tilt._floor) the raised heels tipped the floor by 4°."""
    cfg, live = MODES[mode]
    s, _, tilts = _run(skel, "boxing", pitch, cfg, live)
    assert s["up.med"] <= 7.0 and s["tilt.end"] <= 1.0, s
    assert s["root.med"] <= 0.03 and s["drift"] <= 0.05 and s["sink.max"] <= 0.02, s
    assert tilts[-1]["source"] == "floor"
    if not live:
        assert s["slide.med"] <= 0.03 and s["slide.p95"] <= 0.10, s
    today, _, _ = _run(skel, "boxing", pitch, SolverConfig(root_motion=False, smoothing=cfg.smoothing), False)
    assert today["up.med"] >= pitch - 3.0 and today["slide.med"] > 0.05, today
    if pitch == 0.0:
        # A level camera: as good as today's solve, which knows it is level (live 2.2° against
        # 2.2°; 3.6° before the first frame's estimate and the toes' line, tilt._fuse).
        assert s["up.med"] <= today["up.med"] + 0.6, (s, today)


def test_raised_heels_are_left_off_the_floor():
    """tilt._floor: still toe points on a level floor seen by a level camera (camera frame: y down,
    the floor 1 m below; two feet a stride apart, stepping about) and heel points 26 cm behind
    them. Heels on the floor (flat feet): every point's plane, level. Heels 4.5 cm up (the balls of
    the feet), which a plane tipped ~10° along the feet fits about as well: the toes' own plane,
    level. Heels 1 cm up (a marker's height, not a raised heel): every point's plane again, tipped
    by that centimetre."""
    rng = np.random.default_rng(1)
    n = 400
    toes = np.stack([rng.choice([-0.1, 0.1], n) + rng.normal(0, 0.05, n), np.full(n, 1.0),
                     3.0 + rng.uniform(-0.4, 0.4, n)], axis=1)

    def floors(rise):
        """(chosen, every point's, the toes') normals."""
        heels = toes + np.array([0.0, -rise, 0.26])
        st = np.zeros(tilt.T_SIZE)
        for j, p in enumerate(np.concatenate((toes, heels)) + rng.normal(0, 0.005, (2 * n, 3))):
            tilt._add_point(st, tilt.T_W, *p, 1.0)
            if j < n:
                tilt._add_point(st, tilt.T_TOE, *p, 1.0)
        return [np.array(f(st, o, 0.0, -1.0, 0.0)[:3]) for f, o in
                ((lambda *a: tilt._floor(*a, True), 0), (tilt._floor_normal, 0), (tilt._plane, tilt.T_TOE))]

    def deg(u):
        return np.degrees(np.arccos(-u[1]))

    for rise in (0.0, 0.01):
        chosen, every, _ = floors(rise)
        assert np.array_equal(chosen, every) and deg(chosen) < 1.0, (rise, deg(chosen))
    chosen, every, toes_only = floors(0.045)
    assert np.array_equal(chosen, toes_only) and deg(chosen) < 0.5 and deg(every) > 2.0, (deg(chosen), deg(every))


@pytest.mark.parametrize("seed", [1, 2])
@pytest.mark.parametrize("clip", CLIPS)
def test_other_noise_seeds_live(clip, seed):
    """The lean bar live on other noise draws, every pitch. With seed 2 the walk's first floor came
    out 6° tipped, and the low band, measured from that floor, shut out every sole point the walk
    put further away: 6° of lean for 15 s (median 5.5–6.2°). The band now widens with the floor's
    height error away from its evidence (tilt.BAND_SIGMAS)."""
    for pitch in (0.0, 20.0, 35.0):
        s, _, tilts = _run(default_skeleton(), clip, pitch, SolverConfig(), True, seed=seed)
        assert s["up.med"] <= 4.0 and tilts[-1]["source"] == "floor", (pitch, s)


def _first_tilt_error(clip, pitch, seed=0):
    """Degrees between the tilt applied to the first frame, live, and the camera's true one."""
    sc = scene(clip)
    seen = observe(sc, Camera(pitch_deg=pitch), seed=seed)
    s = Solver(default_skeleton(), SolverConfig())
    s.solve(seen.frames(sc.t)[0])
    u = tilt.up_from_pitch_roll(s.tilt["pitch_deg"], s.tilt["roll_deg"])
    return float(np.degrees(np.arccos(np.clip(u @ seen.up, -1.0, 1.0)))), s.tilt["source"]


@pytest.mark.parametrize("pitch", [20.0, 35.0])
def test_boxing_live_feet_stay_planted_from_the_first_frame(skel, pitch):
    """Live boxing under a pitched camera: both feet are planted from the first frame for 3.5 s
    (tests/world_boxing.py) while the tilt is found. The guard on bent knees and the balls of the
    feet gave no estimate until the feet had been seen at rest, so the first frames were solved
    level and the tilt then turned 20–35° under the planted feet (slide p95 31–58 cm on human
    proportions, 18–42 cm on the robot); and the heels' and toes' plane, tipped by the raised
    heels, then moved it by 4° more. Now the first frame's two feet (tilt's pair witness, ⊥ up)
    pin the tilt along the stance, and the toes' line stands in for the toes' plane until the feet
    have stepped (tilt._floor, T_PICK 2): the issue's slide bars on human proportions, every seed
    (measured: median 1.5–2.6 cm, p95 2.8–5.3 cm); on the robot p95 3.4–6.0 cm, median 2.6–3.0 cm."""
    for seed in (0, 1, 2):
        s, _, _ = _run(default_skeleton(), "boxing", pitch, SolverConfig(), True, seed=seed)
        assert s["slide.med"] <= 0.03 and s["slide.p95"] <= 0.10 and s["sink.max"] <= 0.02, (seed, s)
        assert s["up.med"] <= 4.0 and s["root.med"] <= 0.03 and s["drift"] <= 0.05, (seed, s)
        r, _, _ = _run(skel, "boxing", pitch, SolverConfig(), True, seed=seed)
        assert r["slide.med"] <= 0.035 and r["slide.p95"] <= 0.10 and r["sink.max"] <= 0.02, (seed, r)


@pytest.mark.parametrize("pitch", [0.0, 20.0, 35.0])
def test_the_first_frame_is_levelled_by_an_estimate(pitch):
    """Live, the very first frame gets an estimate: the boxer on bent legs from the mid-hip over the
    soles' midpoint and the line between the two feet's lowest points (before: level, 20–35° off
    under a pitched camera), within 3° (measured 0.7–2.7°)."""
    for seed in (0, 1):
        err, source = _first_tilt_error("boxing", pitch, seed)
        assert source == "body" and err <= 3.0, (seed, err, source)


def test_the_feet_pair_pins_the_tilt_along_the_stance():
    """tilt._fuse: a body vertical 10° off in pitch and 6° in roll (a boxer's hips behind the balls
    of the feet), with pairs of feet points along the view (a stance 0.5 m deep) on a floor seen by a
    camera pitched 30°: the pitch comes from the pairs (within a degree), the roll from the level
    prior (the pairs say nothing across them; the body's 15° σ little)."""
    true = tilt.up_from_pitch_roll(30.0, 0.0)
    body = tilt.up_from_pitch_roll(40.0, -6.0)
    # Floor vectors ⊥ true up: mostly along the camera's view (its z), a little sideways.
    along = np.cross(true, [1.0, 0.0, 0.0])
    along /= np.linalg.norm(along)
    side = np.cross(along, true)
    st = np.zeros(tilt.T_SIZE)
    rng = np.random.default_rng(0)
    b = tilt.T_PAIR
    for _ in range(30):
        d = 0.5 * along + 0.1 * side + rng.normal(0.0, 0.01, 3)
        st[b] += 1.0
        st[b + 1:b + 7] += [d[0] * d[0], d[0] * d[1], d[0] * d[2], d[1] * d[1], d[1] * d[2], d[2] * d[2]]
    e = np.array(tilt._fuse(*body, np.radians(tilt.BENT_SIGMA_DEG) ** 2, st, b))
    p, r = tilt.pitch_roll(e)
    assert abs(p - 30.0) < 1.0 and abs(r) < 1.0, (p, r)
    # Without pairs: the body against the prior (tilt._shrink), its pitch well short of 30° + 10°.
    p0, _ = tilt.pitch_roll(np.array(tilt._fuse(*body, np.radians(tilt.BENT_SIGMA_DEG) ** 2, np.zeros(tilt.T_SIZE), b)))
    assert p0 == pytest.approx(tilt.pitch_roll(np.array(tilt._shrink(*body, np.radians(tilt.BENT_SIGMA_DEG))))[0], abs=1e-6)
    assert abs(p0 - 30.0) > 1.5, p0


@pytest.mark.parametrize("clip, roll, least", [("dance", 6.0, 4.5), ("dance", -5.0, -3.5), ("cmu_01_01", 6.0, 0.5)])
def test_a_rolled_camera(clip, roll, least):
    """A camera rolled sideways (pitched 20°): the roll is estimated toward the truth from the
    floor, never past it, by as much as the feet's spread sideways shows (tilt.SOLE_BIAS_M; the
    prior keeps cameras near level, tilt.PRIOR_ROLL_DEG). The dance travels ±1 m across the view:
    it shows the roll (6° read as 5.2°); the walk toward the camera hardly does (1.5°): there the
    lean stays under the camera's roll, not over it."""
    sc = scene(clip)
    seen = observe(sc, Camera(pitch_deg=20.0, roll_deg=roll), seed=1)
    local, hips, tilts = solve(default_skeleton(), sc, seen, SolverConfig(), True)
    s = summary(measure(default_skeleton(), sc, seen, local, hips, tilts))
    end = tilts[-1]
    assert end["source"] == "floor" and abs(end["pitch_deg"] - 20.0) <= 1.5, end
    assert abs(least) <= abs(end["roll_deg"]) <= abs(roll) + 0.5 and np.sign(end["roll_deg"]) == np.sign(roll), end
    assert s["up.med"] < abs(roll) + 0.5, s


def test_a_floor_that_cannot_tell_its_camera_from_a_level_one_reads_as_level():
    """tilt._posterior_mixed: the prior mixes a level camera (tilt.LEVEL_SHARE) with tilted ones.
    A floor whose roll is known only to 6.8° (feet a stride apart sideways, as on CMU 01_01) and
    reads −2.8° is taken as nearly level (before: the roll prior alone left −0.7°, which leaned a
    level camera's walk 0.3–0.5° more than the solve without tilt); one that pins a 20° pitch to 1.6°
    keeps it; the blend is smooth between."""
    def post(pitch, roll, sd_p, sd_r):
        u = tilt.up_from_pitch_roll(pitch, roll)
        c = (np.radians(sd_p) ** 2, 0.0, np.radians(sd_r) ** 2)
        return tilt.pitch_roll(np.array(tilt._posterior_mixed(*u, *c))), tilt._level_weight(*u, *c)

    (p, r), w = post(-0.07, -2.8, 1.6, 6.8)
    assert w > 0.8 and abs(r) < 0.2 and abs(p) < 0.05, (p, r, w)
    (p, r), w = post(20.0, 0.5, 1.6, 6.8)
    assert w < 1e-6 and abs(p - 20.0) < 0.1, (p, r, w)
    pitches = [post(x, 0.0, 2.0, 4.0)[0][0] for x in np.linspace(0.0, 12.0, 49)]
    assert np.all(np.diff(pitches) > 0.0) and np.max(np.diff(pitches)) < 1.0, np.round(pitches, 2)
    assert abs(pitches[-1] - 12.0) < 0.3

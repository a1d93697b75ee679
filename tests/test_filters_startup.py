"""The fixed-lag filter's start-up check (core.filters.fixed_lag_push_gated, START_GATE): a first
frame that the next ones contradict (a glitch: a mocap clip's or a camera's first frame off by
centimetres) restarts the coordinate instead of giving it a velocity that drags it for frames
(issue 17: a planted toe moved by about 10 cm over 6 frames after a 17 cm first-frame jump)."""
from __future__ import annotations

import numpy as np

from posebridge.core import filters as kf

DT = 1 / 30
R = 0.01 ** 2       # MediaPipe's heel/toe noise (1 cm per axis)
Q = 8.0             # the solver's process noise for feet (m²/s³)


def _run(z: np.ndarray, gated: bool, vel: list | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Causal outputs (N,) of one coordinate and its links (N,) (hist's H_LINK per frame); its
    filtered velocities appended to ``vel``."""
    state, hist, meta = kf.fixed_lag_state(1, 0)
    age = np.zeros(1)
    out, links, buf = [], [], np.empty(1)
    r, q = np.array([R]), np.array([Q])
    for k, v in enumerate(z):
        zz = np.array([v])
        dt = DT if k else 0.0
        if gated:
            assert kf.fixed_lag_push_gated(state, hist, meta, age, zz, r, q, dt, buf)
        else:
            assert kf.fixed_lag_push(state, hist, meta, zz, r, q, dt, buf)
        out.append(buf[0])
        links.append(hist[(meta[kf.M_PUSHED] - 1) % hist.shape[0], 0, kf.H_LINK])
        if vel is not None:
            vel.append(state[0, kf.V_COL])
    return np.array(out), np.array(links)


def test_a_glitched_first_frame_does_not_drag_a_still_point():
    rng = np.random.default_rng(0)
    z = rng.normal(0.0, 0.01, 40)
    z[0] += 0.17                                    # frame 0 off by 17 cm (CMU 01_01's right toe)
    v_plain, v_gated = [], []
    plain, _ = _run(z, gated=False, vel=v_plain)
    gated, links = _run(z, gated=True, vel=v_gated)
    # Without the check the glitch leaves a made-up velocity (5 m/s after frame 1, still over
    # 1 m/s after frame 2) that carries the point off: the check can fail.
    assert abs(v_plain[1]) > 4.0 and abs(v_plain[2]) > 1.0, v_plain[:4]
    assert abs(plain[2]) > 0.012, plain[:4]
    # With it, the third frame restarts the point at its measurement (velocity 0), and it stays put.
    assert links[2] == 0.0 and links[3:].all() and v_gated[2] == 0.0
    assert np.abs(gated[2:]).max() < 0.03 and abs(gated[2]) < 0.01, gated[:10]


def test_a_glitched_second_frame_is_caught_too():
    rng = np.random.default_rng(1)
    z = rng.normal(0.0, 0.01, 30)
    z[1] -= 0.15
    gated, links = _run(z, gated=True)
    assert links[2] == 0.0 and np.abs(gated[2:]).max() < 0.03, gated[:8]


def test_smooth_motion_is_never_restarted():
    """A start in motion (1.5 m/s, accelerating, with noise): the first frames agree with the
    velocity they give, so the gated filter is the plain one, number for number, over many draws."""
    t = np.arange(30) * DT
    for seed in range(200):
        rng = np.random.default_rng(seed)
        z = 0.3 + 1.5 * t + 3.0 * t * t + rng.normal(0.0, 0.01, len(t))
        plain, _ = _run(z, gated=False)
        gated, links = _run(z, gated=True)
        assert links[1:].all()
        np.testing.assert_array_equal(gated, plain)


def test_the_check_follows_every_restart():
    """After a long gap the coordinate starts afresh (MAX_GAP_S), and its new start is checked as
    the first was; the count restarts with it."""
    rng = np.random.default_rng(2)
    z = rng.normal(0.0, 0.01, 50)
    z[20:30] = np.nan                               # 10 frames: beyond MAX_GAP_S
    z[30] += 0.2                                    # the new start is a glitch
    state, hist, meta = kf.fixed_lag_state(1, 0)
    age, buf = np.zeros(1), np.empty(1)
    r, q = np.array([R]), np.array([Q])
    ages, outs = [], []
    for k, v in enumerate(z):
        kf.fixed_lag_push_gated(state, hist, meta, age, np.array([v]), r, q, DT if k else 0.0, buf)
        ages.append(age[0])
        outs.append(buf[0])
    ages, outs = np.array(ages), np.array(outs)
    assert ages[19] == 20 and ages[28] == 0         # lost in the gap
    assert ages[30] == 1 and ages[31] == 2 and ages[32] == 1    # restarted at its measurement…
    assert np.abs(outs[32:]).max() < 0.03           # …and not dragged

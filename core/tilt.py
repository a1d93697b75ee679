"""The camera's tilt from the person: which way is up, in the camera frame.

Frame: the camera frame of ``core.camera`` (MediaPipe axes: x = image right, y = image down, z away
from the camera; metres). "Up" is a unit vector in it, against gravity; a level camera sees
``(0, −1, 0)``; one pitched down by θ (no roll) sees ``(0, −cos θ, −sin θ)``.

Two witnesses, the first that has seen enough wins:

- the floor: heel and toe points that stand still (under ``STILL_SPEED`` over ``STILL_SPAN`` s) and
  low (within ``LOW_BAND`` of the floor seen so far) lie on it; their scatter, gathered over many
  frames with a slow forgetting (``MEMORY_S``), is flat, and its flattest direction is up. Needs the
  absolute points (the root from ``core.camera.fit_root`` plus the world landmarks). The toe points
  are also kept apart: where the heels stand well above the toes' own plane (``SOLE_STEP``: on the
  balls of the feet) the floor is the toes' alone.
- the body's vertical: hips above the ankles while both legs are straight (standing), averaged;
  failing that (a boxer's guard, a crouch), the hips above the soles' midpoint while both feet are
  at rest (``BENT_SIGMA_DEG``: less sure), or on the very first frame. It is sharpened by the feet's
  pairs (:func:`_fuse`): the vector from one foot's lowest point to the other's lies on the floor
  while both stand on it (at rest and low, or on the first frame), so up is ⊥ it. A stance of two
  feet apart thus fixes the tilt along it from the first frame on, where the body's vertical is off
  by the posture's lean (a boxer's hips behind the balls of the feet: 10°), and the toes of a person
  on the balls of the feet, who has not stepped yet, show a line, not a plane (``T_PICK`` 2).

Each estimate is weighed against a prior on cameras (``PRIOR_*_DEG``: looking down by tens of
degrees at most, level sideways); the floor's, also against the chance that the camera stands level
(``LEVEL_SHARE``: a floor that cannot tell its camera from a level one is read as level).

The up vector applied (``T_UP``) starts at the first estimate and then turns toward the newest one
at a bounded rate: fast for the first seconds of each witness (``FAST_DEG_S`` for ``FAST_S``),
slowly after (``SLOW_DEG_S``), so it never jumps. Everything here is compiled and called by the solver's step;
the state is a block of the step's flat state array starting at offset ``o``.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

from posebridge.core import jit_cache

jit_cache.install()     # before any @njit(cache=True)

STILL_SPEED = 0.3       # m/s: a sole point slower than this over STILL_SPAN is standing
STILL_SPAN = 0.15       # s
LOW_BAND = 0.05         # m above the floor estimate (or the lowest sole point before there is one)
#: Frames between two judgements of whether the heels are raised (tilt._floor).
PICK_FRAMES = 8
#: The low band widens by this many standard errors of the floor's height away from its evidence.
BAND_SIGMAS = 2.0
SOLE_STEP = 0.035       # m: heels this far above the toes' plane are raised (on the balls of the feet)
MEMORY_S = 30.0         # s: time constant of the evidence's forgetting
MIN_FLOOR_POINTS = 40.0     # weighted points before the floor counts…
MIN_FLOOR_SPREAD = 0.04     # …spread this far (m, std) in both directions of the floor…
MAX_FLATNESS = 0.2          # …and this flat (smallest / middle eigenvalue)
MIN_BODY_FRAMES = 1.0       # standing frames before the body's vertical counts (from the first: better than level)
STRAIGHT = 0.96             # hip–ankle distance over the leg's length: a straight leg
FAST_DEG_S, FAST_S, SLOW_DEG_S = 30.0, 3.0, 3.0
#: How far cameras are tilted (degrees, a prior centred on level): pitch widely (a webcam on a
#: monitor looks down 10–35°), roll little (a camera on a monitor or tripod stands level sideways).
PRIOR_PITCH_DEG, PRIOR_ROLL_DEG = 30.0, 4.0
#: …and many stand level (a tripod, a shelf, a laptop's upright lid): this share of the prior is a
#: level camera (within LEVEL_SIGMA_DEG). A floor that cannot tell its camera from a level one
#: (the soles' own unevenness tips it by a degree or so) is then read as level, as the solve
#: without tilt would have it; one that can, as it shows.
LEVEL_SHARE, LEVEL_SIGMA_DEG = 0.3, 0.5
#: The body's vertical as a witness of up: the hips over the ankles lean by a posture's few degrees.
BODY_SIGMA_DEG = 8.0
#: The same on bent legs, balanced on both feet at rest (a boxer's guard, a crouch): the hips over
#: the soles' midpoint, as a body's weight must stand, but less surely (mocap: 3–10° off).
BENT_SIGMA_DEG = 15.0
#: Sole points of one foot standing this many frames count as one independent floor sample.
FLOOR_SAMPLE_FRAMES = 15.0
#: Evidence is counted in frames of this rate: a frame weighs its time since the last one times
#: REF_FPS (at most MAX_FRAME_WEIGHT, the first 1), so what is seen per second, whose noise is
#: correlated over time, counts the same at any frame rate (a 60 fps camera does not know the
#: floor twice as surely, or twice as fast).
REF_FPS, MAX_FRAME_WEIGHT = 30.0, 2.0
#: How high each heel or toe landmark sits above the sole is unknown by about this much (metres:
#: heel against toe, one foot against the other, shoes; MediaPipe's own heel/toe noise scale). It
#: does not average away over frames or footprints, so the floor's tilt toward each direction along
#: it is known no better than this over the sole points' spread that way (a walk toward the camera
#: pins the pitch; feet a stride apart sideways leave the roll to the prior).
SOLE_BIAS_M = 0.01
#: A heel or toe landmark's own noise per frame (metres; MediaPipe's, as the solver's NOISE_FOOT).
SOLE_NOISE_M = 0.01
#: The first frame's two feet are taken to stand on the floor (a pair) unless one foot's lowest
#: point stands higher than this slope over the other's (a step: tan 20°).
PAIR_MAX_SLOPE = 0.36

#: What the applied up vector came from (``T_SOURCE``; ``SOURCES`` names them).
SRC_NONE, SRC_BODY, SRC_FLOOR, SRC_GIVEN = 0, 1, 2, 3
SOURCES = ("none", "body", "floor", "given")

RING = 24               # frames of sole points kept for the stillness test (STILL_SPAN at up to 150 fps)
_RING_ROW = 1 + 4 * 4   # time, then per sole point x, y, z, valid

# Offsets within the block.
T_HAVE = 0              # 1.0 once an up vector is applied
T_UP = 1                # the applied up vector (3)
T_SOURCE = 4
T_T_EST = 5             # time of the first estimate (the fast window starts there)
T_T_LAST = 6            # time of the last update
T_W = 7                 # floor evidence: weight, Σw·p (3), Σw·p pᵀ (6: xx xy xz yy yz zz)
T_BODY = 17             # body evidence: weight, Σw·up (3)
T_TOE = 21              # the toe points' share of the floor evidence, laid out as T_W's (10)
T_BENT = 31             # balanced-on-bent-legs evidence: weight, Σw·up (3)
T_PAIR = 35             # the feet's pair evidence: weight, Σ d dᵀ (6: xx xy xz yy yz zz)
T_PICK = 42             # 1.0 while the floor is the toes' plane, 2.0 while the toes show a line only
T_RING_K = 43           # ring frames pushed
T_RING = 44
T_SIZE = T_RING + RING * _RING_ROW


def new_state(st: np.ndarray, o: int, given_up: np.ndarray | None = None) -> None:
    """Reset the block at ``st[o:o + T_SIZE]``; with ``given_up`` (a camera-frame up vector) it is
    applied as is and never estimated."""
    st[o:o + T_SIZE] = 0.0
    st[o + T_UP:o + T_UP + 3] = (0.0, -1.0, 0.0)
    if given_up is not None:
        u = np.asarray(given_up, dtype=np.float64)
        st[o + T_UP:o + T_UP + 3] = u / np.linalg.norm(u)
        st[o + T_HAVE] = 1.0
        st[o + T_SOURCE] = SRC_GIVEN


def up_from_pitch_roll(pitch_deg: float, roll_deg: float = 0.0) -> np.ndarray:
    """The up vector a camera pitched down by ``pitch_deg`` and rolled by ``roll_deg`` (clockwise
    as the camera sees it: the image's right side lower) sees."""
    p, r = math.radians(pitch_deg), math.radians(roll_deg)
    return np.array([math.sin(r) * math.cos(p), -math.cos(r) * math.cos(p), -math.sin(p)])


def pitch_roll(up: np.ndarray) -> tuple[float, float]:
    """Inverse of :func:`up_from_pitch_roll`: ``(pitch, roll)`` in degrees (pitch > 0 looks down)."""
    u = np.asarray(up, dtype=np.float64)
    u = u / np.linalg.norm(u)
    return math.degrees(math.asin(max(-1.0, min(1.0, -u[2])))), math.degrees(math.atan2(u[0], -u[1]))


@njit(cache=True)
def level(u, x, y, z):
    """``(x, y, z)`` (camera frame) turned by the smallest rotation taking unit ``u`` to
    ``(0, −1, 0)``: the same vector in a level frame (gravity along +y, heading kept)."""
    # k = u × g, c = u · g with g = (0, −1, 0).
    kx, ky, kz = u[2], 0.0, -u[0]
    c = -u[1]
    s = (kx * x + kz * z) / max(1.0 + c, 1e-9)
    cx, cy, cz = ky * z - kz * y, kz * x - kx * z, kx * y - ky * x
    return c * x + cx + kx * s, c * y + cy, c * z + cz + kz * s


@njit(cache=True)
def unlevel(u, x, y, z):
    """The inverse of :func:`level`: ``(x, y, z)`` of the level frame back in the camera frame
    whose up is ``u``."""
    kx, kz = -u[2], u[0]        # (level's axis, reversed)
    c = -u[1]
    s = (kx * x + kz * z) / max(1.0 + c, 1e-9)
    cx, cy, cz = -kz * y, kz * x - kx * z, kx * y
    return c * x + cx + kx * s, c * y + cy, c * z + cz + kz * s


@njit(cache=True)
def _unit(x, y, z):
    n = math.sqrt(x * x + y * y + z * z)
    if n < 1e-12:
        return 0.0, 0.0, 0.0
    return x / n, y / n, z / n


@njit(cache=True)
def _floor_normal(st, o, ux, uy, uz):
    """The flattest direction of the floor evidence (sign toward ``u``) and the covariance of its
    pitch and roll errors (radians²: ``pp, pr, rr``), or zeros when it is too little, too narrow or
    not flat."""
    return _plane(st, o + T_W, ux, uy, uz)


@njit(cache=True)
def _plane(st, b, ux, uy, uz):
    """:func:`_floor_normal` of the point sums at ``st[b:b + 10]`` (weight, Σp, Σp pᵀ)."""
    w = st[b]
    if w < MIN_FLOOR_POINTS:
        return 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
    m = st[b + 1:b + 4] / w
    s = st[b + 4:b + 10] / w
    c = np.empty((3, 3))
    c[0, 0] = s[0] - m[0] * m[0]
    c[0, 1] = c[1, 0] = s[1] - m[0] * m[1]
    c[0, 2] = c[2, 0] = s[2] - m[0] * m[2]
    c[1, 1] = s[3] - m[1] * m[1]
    c[1, 2] = c[2, 1] = s[4] - m[1] * m[2]
    c[2, 2] = s[5] - m[2] * m[2]
    lam, vec = np.linalg.eigh(c)
    if lam[1] < MIN_FLOOR_SPREAD * MIN_FLOOR_SPREAD or lam[0] > MAX_FLATNESS * lam[1]:
        return 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
    nx, ny, nz = vec[0, 0], vec[1, 0], vec[2, 0]
    if nx * ux + ny * uy + nz * uz < 0.0:
        nx, ny, nz = -nx, -ny, -nz
    # The normal's error, tipping toward each direction along the plane (radians²): a plane fit's
    # (the scatter off the plane over the independent samples) plus the soles' unknown heights
    # (SOLE_BIAS_M), over the spread that way; then as pitch and roll (core.tilt's angles).
    off = max(lam[0], 0.0) / max(w / FLOOR_SAMPLE_FRAMES, 1.0) + SOLE_BIAS_M * SOLE_BIAS_M
    cov = np.zeros((3, 3))
    for k in range(1, 3):
        g = off / lam[k]
        for i in range(3):
            for j in range(3):
                cov[i, j] += g * vec[i, k] * vec[j, k]
    rho = max(nx * nx + ny * ny, 1e-12)
    J = np.zeros((2, 3))
    J[0, 2] = -1.0 / math.sqrt(rho)
    J[1, 0], J[1, 1] = -ny / rho, nx / rho
    c = J @ cov @ J.T
    return nx, ny, nz, c[0, 0], c[0, 1], c[1, 1]


@njit(cache=True)
def _shrink(ex, ey, ez, sigma):
    """The estimate ``e`` (unit up) combined with the prior (level, ``PRIOR_*_DEG``), pitch and roll
    apart: each angle scaled by prior² / (prior² + σ²), ``sigma`` the estimate's error (radians)."""
    s2 = sigma * sigma
    return _posterior(ex, ey, ez, s2, 0.0, s2)


@njit(cache=True)
def _posterior(ex, ey, ez, cpp, cpr, crr):
    """The estimate ``e`` (unit up) whose pitch and roll err with the covariance ``[[cpp, cpr],
    [cpr, crr]]`` (radians²) combined with the prior (level, ``PRIOR_*_DEG``, pitch and roll
    independent): the Gaussian posterior's mean, P (P + C)⁻¹ e."""
    p, r = _posterior_angles(ex, ey, ez, cpp, cpr, crr)
    return _up(p, r)


@njit(cache=True)
def _posterior_mixed(ex, ey, ez, cpp, cpr, crr):
    """:func:`_posterior` under the prior that mixes a level camera (LEVEL_SHARE, LEVEL_SIGMA_DEG)
    with the tilted ones (PRIOR_*_DEG): the posterior mean, each component's mean weighed by how
    well it explains the estimate (:func:`_level_weight`). Smooth in ``e``: no jumps."""
    p, r = _posterior_angles(ex, ey, ez, cpp, cpr, crr)
    return _toward_level(p, r, _level_weight(ex, ey, ez, cpp, cpr, crr))


@njit(cache=True)
def _toward_level(p, r, w):
    """The up vector of pitch ``p`` and roll ``r`` (radians) the share ``w`` of the way to level:
    the mixture's mean, the level component's own mean being level (LEVEL_SIGMA_DEG is small
    against any estimate's error)."""
    return _up((1.0 - w) * p, (1.0 - w) * r)


@njit(cache=True)
def _level_weight(ex, ey, ez, cpp, cpr, crr):
    """The level camera's share of the posterior, given the estimate ``e`` (unit up) whose pitch
    and roll err with the covariance ``[[cpp, cpr], [cpr, crr]]`` (radians²): LEVEL_SHARE and the
    tilted prior's remainder, each times its evidence N(e; 0, P + C)."""
    pitch = math.asin(min(1.0, max(-1.0, -ez)))
    roll = math.atan2(ex, -ey)
    lv = math.radians(LEVEL_SIGMA_DEG) ** 2
    pp, pr = math.radians(PRIOR_PITCH_DEG) ** 2, math.radians(PRIOR_ROLL_DEG) ** 2
    level = LEVEL_SHARE * _evidence(pitch, roll, lv + cpp, cpr, lv + crr)
    tilted = (1.0 - LEVEL_SHARE) * _evidence(pitch, roll, pp + cpp, cpr, pr + crr)
    return level / (level + tilted) if level + tilted > 0.0 else 0.0


@njit(cache=True)
def _evidence(p, r, a, b, d):
    """The Gaussian density of ``(p, r)`` under the covariance ``[[a, b], [b, d]]`` (its 2π
    dropped: only ratios are used)."""
    det = a * d - b * b
    return math.exp(-0.5 * (d * p * p - 2.0 * b * p * r + a * r * r) / det) / math.sqrt(det)


@njit(cache=True)
def _posterior_angles(ex, ey, ez, cpp, cpr, crr):
    """:func:`_posterior` as its pitch and roll (radians)."""
    pitch = math.asin(min(1.0, max(-1.0, -ez)))
    roll = math.atan2(ex, -ey)
    pp, pr = math.radians(PRIOR_PITCH_DEG) ** 2, math.radians(PRIOR_ROLL_DEG) ** 2
    a, b, d = pp + cpp, cpr, pr + crr
    det = a * d - b * b
    ip, ir = (d * pitch - b * roll) / det, (a * roll - b * pitch) / det
    return pp * ip, pr * ir


@njit(cache=True)
def _add_point(st, b, px, py, pz, w):
    """One point of weight ``w`` into the sums at ``st[b:b + 10]``."""
    st[b] += w
    st[b + 1] += w * px
    st[b + 2] += w * py
    st[b + 3] += w * pz
    _add_outer(st, b + 4, px, py, pz, w)


@njit(cache=True)
def _add_outer(st, b, x, y, z, w):
    """``w v vᵀ`` into the six sums at ``st[b:b + 6]`` (xx xy xz yy yz zz)."""
    st[b] += w * x * x
    st[b + 1] += w * x * y
    st[b + 2] += w * x * z
    st[b + 3] += w * y * y
    st[b + 4] += w * y * z
    st[b + 5] += w * z * z


@njit(cache=True)
def _floor(st, o, ux, uy, uz, recheck):
    """The floor (:func:`_floor_normal`'s answer) from every still, low sole point, or from the
    toe points alone where the heels' stand higher than SOLE_STEP above the toes' plane (a person
    on the balls of the feet: the heels are not on the floor, and a plane through both, tipped along
    the feet, would fit them as well as the floor). Toe points of two feet that have not moved yet
    lie on a line, not a plane: then there is no floor (zeros; the feet's pairs and the body say
    where up is, :func:`_fuse`), the heels judged against ``u``. Which of these is judged again
    when ``recheck`` (the choice kept at ``T_PICK`` in between: one eigen-solve a frame, not two)."""
    if not recheck:
        pick = st[o + T_PICK]
        if pick > 0.0:
            tx, ty, tz, tpp, tpr, trr = _plane(st, o + T_TOE, ux, uy, uz)
            if tx != 0.0 or ty != 0.0 or tz != 0.0:
                return tx, ty, tz, tpp, tpr, trr
            if pick == 2.0:
                return 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
        return _floor_normal(st, o, ux, uy, uz)
    st[o + T_PICK] = 0.0
    nx, ny, nz, cpp, cpr, crr = _floor_normal(st, o, ux, uy, uz)
    tx, ty, tz, tpp, tpr, trr = _plane(st, o + T_TOE, ux, uy, uz)
    w_toe = st[o + T_TOE]
    w_heel = st[o + T_W] - w_toe
    line = tx == 0.0 and ty == 0.0 and tz == 0.0
    if w_toe < MIN_FLOOR_POINTS / 4.0:
        return nx, ny, nz, cpp, cpr, crr
    if w_heel < MIN_FLOOR_POINTS / 4.0:
        if line:        # (too few heels to judge them yet: no plane, judged again next frame)
            st[o + T_PICK] = 2.0
            return 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
        return nx, ny, nz, cpp, cpr, crr
    mx, my, mz = (ux, uy, uz) if line else (tx, ty, tz)
    # The heels' mean height above the toes' mean, along the toes' plane's up (or u's).
    rise = 0.0
    for c in range(3):
        heel_mean = (st[o + T_W + 1 + c] - st[o + T_TOE + 1 + c]) / w_heel
        n_c = mx if c == 0 else (my if c == 1 else mz)
        rise += n_c * (heel_mean - st[o + T_TOE + 1 + c] / w_toe)
    if rise > SOLE_STEP:
        if line:
            st[o + T_PICK] = 2.0
            return 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
        st[o + T_PICK] = 1.0
        return tx, ty, tz, tpp, tpr, trr
    return nx, ny, nz, cpp, cpr, crr


@njit(cache=True)
def _lowest(soles, sole_ok, k, rx, ry, rz):
    """Foot ``k``'s (0 left, 1 right) lowest seen sole point along up ``r`` (its index in
    ``soles``), or −1 when neither its heel nor its toe was seen."""
    best, low = -1, math.inf
    for j in (2 * k, 2 * k + 1):
        if sole_ok[j]:
            h = rx * soles[j, 0] + ry * soles[j, 1] + rz * soles[j, 2]
            if h < low:
                best, low = j, h
    return best


@njit(cache=True)
def _fuse(ex, ey, ez, s2, st, b):
    """The body's estimate ``e`` (unit up, error ``s2`` radians² in pitch and roll) combined with
    the prior (level, ``PRIOR_*_DEG``) and the feet's pairs at ``st[b:b + 7]`` (weight, Σ d dᵀ of
    the vectors from one foot's lowest point to the other's, both on the floor: up is ⊥ each, their
    heights known to SOLE_NOISE_M a frame and SOLE_BIAS_M always): the Gaussian posterior's mode
    over pitch and roll (a few Gauss–Newton steps). Without pairs: the body against the prior."""
    n = st[b]
    if n <= 0.0:
        return _shrink(ex, ey, ez, math.sqrt(s2))
    p, r = _posterior_angles(ex, ey, ez, s2, 0.0, s2)      # (the start: the body against the prior)
    pb = math.asin(min(1.0, max(-1.0, -ez)))
    rb = math.atan2(ex, -ey)
    # (a pair's height difference: two points' noise, averaged over the independent samples, and
    # their bias, which is not)
    s2d = 2.0 * (SOLE_NOISE_M * SOLE_NOISE_M / max(n / FLOOR_SAMPLE_FRAMES, 1.0) + SOLE_BIAS_M * SOLE_BIAS_M)
    k = 1.0 / (n * s2d)
    sxx, sxy, sxz, syy, syz, szz = (st[b + 1] * k, st[b + 2] * k, st[b + 3] * k, st[b + 4] * k,
                                    st[b + 5] * k, st[b + 6] * k)
    ip, ir = 1.0 / math.radians(PRIOR_PITCH_DEG) ** 2, 1.0 / math.radians(PRIOR_ROLL_DEG) ** 2
    for _ in range(4):
        cp, sp, cr, sr = math.cos(p), math.sin(p), math.cos(r), math.sin(r)
        ux, uy, uz = sr * cp, -cr * cp, -sp         # u and its derivatives in pitch and roll
        px, py, pz = -sr * sp, cr * sp, -cp
        rx, ry = cr * cp, sr * cp                   # (∂u/∂r has no z)
        # S v for v = u, ∂u/∂p, ∂u/∂r
        sux, suy, suz = sxx * ux + sxy * uy + sxz * uz, sxy * ux + syy * uy + syz * uz, sxz * ux + syz * uy + szz * uz
        spx, spy, spz = sxx * px + sxy * py + sxz * pz, sxy * px + syy * py + syz * pz, sxz * px + syz * py + szz * pz
        srx, sry, srz = sxx * rx + sxy * ry, sxy * rx + syy * ry, sxz * rx + syz * ry
        a = ip + 1.0 / s2 + px * spx + py * spy + pz * spz
        c = px * srx + py * sry + pz * srz
        d = ir + 1.0 / s2 + rx * srx + ry * sry
        gp = ip * p + (p - pb) / s2 + px * sux + py * suy + pz * suz
        gr = ir * r + (r - rb) / s2 + rx * sux + ry * suy
        det = a * d - c * c
        p -= (d * gp - c * gr) / det
        r -= (a * gr - c * gp) / det
    return _up(p, r)


@njit(cache=True)
def _up(p, r):
    """The up vector of pitch ``p`` and roll ``r`` (radians; :func:`up_from_pitch_roll`)."""
    return math.sin(r) * math.cos(p), -math.cos(r) * math.cos(p), -math.sin(p)


@njit(cache=True)
def update(st, o, t, soles, sole_ok, have_soles, body, standing, support):
    """One frame of evidence, then the applied up vector moved toward the newest estimate.

    ``soles (4, 3)``: the absolute camera-frame heel and toe points (left heel, left toe, right heel,
    right toe), ``sole_ok (4,)`` which of them were seen, ``have_soles`` whether they are absolute
    (the root was fitted); ``body (3,)``: the hips-above-ankles direction, ``standing`` whether it
    counts this frame; ``support (3,)``: the mid-hip above the seen soles' midpoint, which counts
    (weaker) when both feet are at rest on bent legs. A given up vector (``SRC_GIVEN``) is never
    changed."""
    if st[o + T_SOURCE] == SRC_GIVEN:
        return
    dt = t - st[o + T_T_LAST] if st[o + T_HAVE] > 0.0 else 0.0
    st[o + T_T_LAST] = t
    keep = math.exp(-max(dt, 0.0) / MEMORY_S)
    wf = min(max(dt, 0.0) * REF_FPS, MAX_FRAME_WEIGHT) if st[o + T_HAVE] > 0.0 else 1.0
    for j in range(T_W, T_PAIR + 7):        # floor, body, toe, bent-body and pair evidence
        st[o + j] *= keep
    ux, uy, uz = st[o + T_UP], st[o + T_UP + 1], st[o + T_UP + 2]
    # The floor as the evidence so far has it (one 3 × 3 eigen-solve a frame: it serves both the
    # low-point test and this frame's estimate, which thus lags the evidence by a frame).
    ref = (ux, uy, uz) if st[o + T_HAVE] > 0.0 else (0.0, -1.0, 0.0)
    recheck = int(st[o + T_RING_K]) % PICK_FRAMES == 0 or st[o + T_PICK] == 2.0
    fx, fy, fz, f_pp, f_pr, f_rr = _floor(st, o, ref[0], ref[1], ref[2], recheck)
    have_floor = fx != 0.0 or fy != 0.0 or fz != 0.0
    # --- the floor: still, low sole points.
    k = int(st[o + T_RING_K])
    row = o + T_RING + (k % RING) * _RING_ROW
    st[row] = t
    for j in range(4):
        st[row + 1 + 4 * j + 3] = 1.0 if (have_soles and sole_ok[j]) else 0.0
        for c in range(3):
            st[row + 1 + 4 * j + c] = soles[j, c]
    st[o + T_RING_K] = k + 1
    balanced = False
    if have_soles:
        # The floor's height along up: from the evidence if any, else the lowest sole point now.
        w = 1.0
        pp, pr = math.radians(PRIOR_PITCH_DEG) ** 2, math.radians(PRIOR_ROLL_DEG) ** 2
        if have_floor:
            w = st[o + T_W]
            floor_h = (fx * st[o + T_W + 1] + fy * st[o + T_W + 2] + fz * st[o + T_W + 3]) / w
            hx, hy, hz = fx, fy, fz
        else:
            floor_h = math.inf
            hx, hy, hz = ux, uy, uz
            for j in range(4):
                if sole_ok[j]:
                    floor_h = min(floor_h, hx * soles[j, 0] + hy * soles[j, 1] + hz * soles[j, 2])
        # The oldest ring frame within the stillness span.
        best = -1
        for back in range(1, min(k, RING - 1) + 1):
            r = o + T_RING + ((k - back) % RING) * _RING_ROW
            if t - st[r] >= STILL_SPAN:
                best = r
                break
        still = np.zeros(4, dtype=np.bool_)
        height = np.zeros(4)
        if best >= 0 and floor_h < math.inf:
            span = t - st[best]
            for j in range(4):
                if not sole_ok[j]:
                    continue
                height[j] = hx * soles[j, 0] + hy * soles[j, 1] + hz * soles[j, 2] - floor_h
                if st[best + 1 + 4 * j + 3] == 0.0:
                    continue
                dx = soles[j, 0] - st[best + 1 + 4 * j]
                dy = soles[j, 1] - st[best + 1 + 4 * j + 1]
                dz = soles[j, 2] - st[best + 1 + 4 * j + 2]
                still[j] = math.sqrt(dx * dx + dy * dy + dz * dz) <= STILL_SPEED * span
            for j in range(4):
                # A point away from the evidence is low within BAND_SIGMAS of the floor's height
                # error there (its tilt's error toward pitch and roll, times how far that way): a
                # floor first seen over a stride and tipped by a few degrees must not shut out the
                # walk that would right it.
                band = LOW_BAND
                if have_floor:
                    dx = soles[j, 0] - st[o + T_W + 1] / w
                    dz = soles[j, 2] - st[o + T_W + 3] / w
                    # (the errors as the prior leaves them: P C / (P + C) each way)
                    var = dz * dz * f_pp * pp / (pp + f_pp) + dx * dx * f_rr * pr / (pr + f_rr)
                    band += BAND_SIGMAS * math.sqrt(max(var, 0.0))
                if not still[j] or height[j] > band:
                    continue
                _add_point(st, o + T_W, soles[j, 0], soles[j, 1], soles[j, 2], wf)
                if j % 2 == 1:      # (left toe, right toe)
                    _add_point(st, o + T_TOE, soles[j, 0], soles[j, 1], soles[j, 2], wf)
            balanced = (still[0] or still[1]) and (still[2] or still[3])
        # --- the feet's pair: one foot's lowest point to the other's, while both stand on the
        # floor (at rest and low), or on the first frame (before any estimate: a person found
        # standing, whose two feet show where up is before any foot has been seen at rest; unless
        # one foot is clearly up, a step). Up is ⊥ it: the stance of two feet apart pins the tilt
        # along it from the first frame on, where the body's vertical is off by a posture's lean.
        first = st[o + T_HAVE] == 0.0
        rx, ry, rz = ux, uy, uz
        if first:
            rx, ry, rz = _unit(support[0], support[1], support[2])
        lo0, lo1 = _lowest(soles, sole_ok, 0, rx, ry, rz), _lowest(soles, sole_ok, 1, rx, ry, rz)
        if lo0 >= 0 and lo1 >= 0 and (rx != 0.0 or ry != 0.0 or rz != 0.0):
            dx, dy, dz = soles[lo0, 0] - soles[lo1, 0], soles[lo0, 1] - soles[lo1, 1], soles[lo0, 2] - soles[lo1, 2]
            if first:
                ok = abs(rx * dx + ry * dy + rz * dz) <= PAIR_MAX_SLOPE * math.sqrt(dx * dx + dy * dy + dz * dz)
                balanced = ok
            else:
                ok = balanced and height[lo0] <= LOW_BAND and height[lo1] <= LOW_BAND
            if ok:
                st[o + T_PAIR] += wf
                _add_outer(st, o + T_PAIR + 1, dx, dy, dz, wf)
    # --- the body's vertical: standing straight, or else balanced on both feet at rest.
    b = T_BODY if standing else (T_BENT if balanced else -1)
    v = body if standing else support
    if b >= 0:
        st[o + b] += wf
        st[o + b + 1] += wf * v[0]
        st[o + b + 2] += wf * v[1]
        st[o + b + 3] += wf * v[2]
    # --- the estimate: the floor if it has enough, else the body, else none.
    ex, ey, ez = fx, fy, fz
    src = SRC_FLOOR
    if not have_floor:
        src = SRC_NONE
        if st[o + T_BODY] >= MIN_BODY_FRAMES:
            ex, ey, ez = _unit(st[o + T_BODY + 1], st[o + T_BODY + 2], st[o + T_BODY + 3])
            src = SRC_BODY
            ex, ey, ez = _fuse(ex, ey, ez, math.radians(BODY_SIGMA_DEG) ** 2, st, o + T_PAIR)
        elif st[o + T_BENT] >= MIN_BODY_FRAMES:
            ex, ey, ez = _unit(st[o + T_BENT + 1], st[o + T_BENT + 2], st[o + T_BENT + 3])
            src = SRC_BODY
            ex, ey, ez = _fuse(ex, ey, ez, math.radians(BENT_SIGMA_DEG) ** 2, st, o + T_PAIR)
    else:
        ex, ey, ez = _posterior_mixed(ex, ey, ez, f_pp, f_pr, f_rr)
    if src == SRC_NONE:
        if st[o + T_HAVE] == 0.0:
            st[o + T_HAVE] = 1.0       # level until there is evidence
            st[o + T_T_EST] = -1.0
        return
    if st[o + T_SOURCE] != src:        # a new witness: the fast window starts again
        st[o + T_T_EST] = t
    st[o + T_SOURCE] = src
    if st[o + T_HAVE] == 0.0:          # the first frame: nothing to jump from
        st[o + T_UP], st[o + T_UP + 1], st[o + T_UP + 2] = ex, ey, ez
        st[o + T_HAVE] = 1.0
        return
    # Turn toward the estimate by at most the rate allowed.
    rate = FAST_DEG_S if t - st[o + T_T_EST] <= FAST_S else SLOW_DEG_S
    most = math.radians(rate) * max(dt, 0.0)
    cosang = min(1.0, max(-1.0, ux * ex + uy * ey + uz * ez))
    ang = math.acos(cosang)
    if ang <= most or ang < 1e-9:
        nx, ny, nz = ex, ey, ez
    else:
        f = most / ang     # slerp by the fraction f of the way
        s = math.sin(ang)
        a, b = math.sin((1.0 - f) * ang) / s, math.sin(f * ang) / s
        nx, ny, nz = _unit(a * ux + b * ex, a * uy + b * ey, a * uz + b * ez)
    st[o + T_UP], st[o + T_UP + 1], st[o + T_UP + 2] = nx, ny, nz

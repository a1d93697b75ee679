"""Face → VRM expressions and look-at: blinks, gaze, visemes and ARKit perfect sync (issue 16 items 2–3).

Input: :class:`core.face_landmarks.FaceLandmarks` per frame (478 image points, 52 blend shape
scores, the facial transformation matrix) with its time in seconds and its frame's aspect
(width / height). Output: :class:`FaceSolution` — VRM 1.0 expression weights in [0, 1] (preset
names; with perfect sync the avatar's own spelling of the ARKit names), the look-at ``(yaw, pitch)``
degrees (positive yaw = the avatar looks to its left, positive pitch = up: CONTRACT.md's
``look_at``), and, for an avatar whose VRM lookAt is ``bone``, the two eye bones' local rotations.

Frames of reference:

- **Head frame** (where everything is measured): the canonical face model's axes — +x the subject's
  own left, +y up, +z out of the face — in centimetres. Image points are un-projected through
  FaceLandmarker's virtual camera (63° vertical field of view, z as relative depth; x right, y up,
  z towards the camera: the facial matrix's camera axes), turned by the inverse of the matrix's rotation (or, without a
  matrix, of a frame built from the eye corners, forehead and chin) and scaled so that the outer eye
  corners lie as far apart as on the canonical face (8.89 cm).
- **Sides**: MediaPipe's ``…Left``/``…Right`` scores and our per-eye measures are the subject's own
  sides. Unmirrored, the avatar moves as the subject does: the subject's left eye drives the avatar's
  ``blinkLeft`` and a look to the subject's left is a positive yaw; ``mirror=True`` swaps sides and
  negates the yaw (a mirror image: the avatar faces the subject).

Measures (each calibrated against a neutral face: :meth:`FaceExpressionSolver.calibrate`, and by
default the first second of frames):

- **Blink**: each eye's lid gap — the upper lid's points' height above the lower lid at the same x,
  averaged — as a fraction of the neutral gap; ``blink = (1 − fraction) / (1 − CLOSED_FRACTION)``.
- **Gaze**: each iris centre's offset from its eye corners' midpoint (less the neutral offset) on
  an eyeball of ``EYEBALL_RADIUS_CM``: ``pitch = asin(dy / r)``, ``yaw = asin(dx / (r·cos pitch))``;
  the eyes weighted by how open they are; held while both are closed.
- **Mouth opening**: the inner lips' distance (points 13–14) beyond the neutral one, over
  ``JAW_OPEN_CM`` (the canonical face's inner-lip opening at a ``JAW_MAX_DEG`` jaw; see
  tests/face_synth.py, which shares these definitions as its ground truth).
- **Mouth shape**: rounding (``mouthFunnel``/``mouthPucker``) and spreading (``mouthStretch*``,
  half of ``mouthSmile*``) from the blend shape scores above neutral; without scores, the mouth
  corners' width (61–291) against the neutral width.
- **Visemes**: ``aa = open·(1−round)·(1−spread)``, ``oh = open·round``, ``ee = open·spread``,
  ``ou = round·(1−open)``, ``ih = spread·(1−open)`` (the last two only once the lips part).

Perfect sync (:func:`perfect_sync_names`): when the avatar has expressions named like ARKit's
(any case, with or without a ``BlendShape.`` prefix), the 51 scores drive them under the avatar's
spelling and the presets are not sent (they would drive the same face twice).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from posebridge.core.face_landmarks import BLENDSHAPE_INDEX, BLENDSHAPE_NAMES, COUNT, FaceLandmarks
from posebridge.core import quat

# --- definitions (shared with tests/face_synth.py's ground truth) -----------------------------------
#: Eyeball radius (cm): an adult's is about 12 mm.
EYEBALL_RADIUS_CM = 1.2
#: A jaw rotated this far (degrees) is a full ``aa``.
JAW_MAX_DEG = 20.0
#: The canonical face's inner-lip (13–14) opening at a JAW_MAX_DEG jaw (cm, tests/face_synth.py).
JAW_OPEN_CM = 3.151
#: A lid gap this fraction of the neutral one is fully closed. MediaPipe's mesh never shuts a real eye:
#: closed eyes keep up to 41 % of the neutral gap (tests/test_face_real.py: 24–33 % on a left wink in
#: IMAGE mode, more in VIDEO mode), so the higher the better for real faces; 0.1 is as high as the
#: synthetic faces allow (their lids do meet: a lid b of the way closed must read b ± 0.1, worst 0.089).
CLOSED_FRACTION = 0.1

#: FaceLandmarker's virtual camera (face_geometry's environment): vertical field of view, degrees.
VERTICAL_FOV_DEGREES = 63.0
#: The canonical face's outer eye corners (33, 263) lie this far apart (cm).
CANONICAL_EYE_SPAN_CM = 8.891718
# Canonical vertices of the fallback head frame (cm): 33, 263 (outer eye corners), 10, 152 (forehead, chin).
_CANON_FRAME_POINTS = np.array([[-4.445859, 2.663991, 3.173422], [4.445859, 2.663991, 3.173422],
                                [0.0, 8.261778, 4.481535], [0.0, -9.403378, 4.264492]])

# Mesh indices (MediaPipe's face mesh; FACEMESH_LEFT_EYE / RIGHT_EYE / LIPS).
RIGHT_UPPER = (246, 161, 160, 159, 158, 157, 173)   # the subject's right eye's upper lid
RIGHT_LOWER = (33, 7, 163, 144, 145, 153, 154, 155, 133)
LEFT_UPPER = (466, 388, 387, 386, 385, 384, 398)
LEFT_LOWER = (263, 249, 390, 373, 374, 380, 381, 382, 362)
RIGHT_CORNERS = (33, 133)
LEFT_CORNERS = (263, 362)
RIGHT_IRIS_CENTRE = 468
LEFT_IRIS_CENTRE = 473
INNER_LIPS = (13, 14)
MOUTH_CORNERS = (61, 291)
_USED = np.array(sorted(set(RIGHT_UPPER + RIGHT_LOWER + LEFT_UPPER + LEFT_LOWER + INNER_LIPS + MOUTH_CORNERS
                            + (RIGHT_IRIS_CENTRE, LEFT_IRIS_CENTRE, 10, 152))))

#: Neutral defaults (cm), used until a calibration replaces them. Lid gap per eye and mouth width:
#: the canonical face's (real open eyes measure more: 0.46–0.62 on the portrait goldens, so they read
#: as open). Iris offset (x, y) from the corners' midpoint: real eyes looking at the camera hold the
#: iris above the corners' line (portrait goldens: y 0.11 grace_hopper, 0.19–0.23 business-person);
#: the canonical face has no iris. Inner-lip distance: closed lips in MediaPipe's mesh (the portrait
#: goldens: 0.01–0.06; the canonical face's mouth is parted, 0.58).
CANONICAL_LID_GAP_CM = 0.455237
DEFAULT_IRIS_OFFSET_CM = ((0.0, 0.16), (0.0, 0.16))  # (left eye, right eye)
DEFAULT_LIP_GAP_CM = 0.05
CANONICAL_MOUTH_WIDTH_CM = 4.912412

ARKIT_NAMES: tuple[str, ...] = BLENDSHAPE_NAMES[1:]   # the 51 MediaPipe gives (no tongueOut)
VISEMES = ("aa", "ih", "ou", "ee", "oh")
EMOTIONS = ("happy", "angry", "sad", "relaxed", "surprised")
LOOK_EXPRESSIONS = ("lookUp", "lookDown", "lookLeft", "lookRight")
VRM1_PRESETS = ("aa", "ih", "ou", "ee", "oh", "blink", "blinkLeft", "blinkRight", "happy", "angry", "sad",
                "relaxed", "surprised", "lookUp", "lookDown", "lookLeft", "lookRight", "neutral")


def _clamp01(x: float) -> float:
    return 0.0 if not x > 0.0 else (1.0 if x > 1.0 else float(x))


def _key(name: str) -> str:
    n = name.strip()
    if n.lower().startswith("blendshape."):
        n = n[len("blendshape."):]
    return n.lower()


def perfect_sync_names(avatar_names) -> dict[str, str]:
    """ARKit name → the avatar's own expression name, for each of the 51 the avatar has (matched
    in any case, with or without a ``BlendShape.`` prefix); empty when it has none."""
    by_key = {}
    for n in avatar_names:
        by_key.setdefault(_key(n), n)
    return {a: by_key[a.lower()] for a in ARKIT_NAMES if a.lower() in by_key}


# --- look-at -------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class RangeMap:
    """VRM lookAt range map: ``output = output_scale · clamp(input_deg / input_max, 0, 1)`` (degrees of
    eye-bone rotation for ``bone``, a weight for ``expression``)."""

    input_max: float = 90.0
    output_scale: float = 10.0

    def map(self, deg: float) -> float:
        return self.output_scale * min(max(deg / max(self.input_max, 0.01), 0.0), 1.0)


@dataclass(frozen=True)
class LookAtSpec:
    """An avatar's VRM lookAt: ``type`` "bone" (eye bones turn) or "expression" (lookUp/Down/Left/Right
    weights), and its four range maps (VRM 1.0 ``VRMC_vrm.lookAt``; VRM 0.x ``firstPerson``'s degree
    maps, curves read as linear as three-vrm does). Defaults: three-vrm's (90° → 10° for bones, → 1
    for expressions)."""

    type: str = "bone"
    horizontal_inner: RangeMap = RangeMap()
    horizontal_outer: RangeMap = RangeMap()
    vertical_down: RangeMap = RangeMap()
    vertical_up: RangeMap = RangeMap()
    offset_from_head_bone: tuple[float, float, float] = (0.0, 0.06, 0.0)

    @classmethod
    def default(cls, kind: str = "bone") -> "LookAtSpec":
        s = 10.0 if kind == "bone" else 1.0
        m = RangeMap(90.0, s)
        return cls(kind, m, m, m, m)


def look_expressions(spec: LookAtSpec, yaw: float, pitch: float) -> dict[str, float]:
    """lookLeft/Right/Up/Down weights for ``(yaw, pitch)`` (degrees, + = the avatar's left / up), as
    three-vrm's VRMLookAtExpressionApplier: horizontal both ways by the outer map."""
    return {"lookLeft": _clamp01(spec.horizontal_outer.map(yaw)), "lookRight": _clamp01(spec.horizontal_outer.map(-yaw)),
            "lookUp": _clamp01(spec.vertical_up.map(pitch)), "lookDown": _clamp01(spec.vertical_down.map(-pitch))}


def eye_rotations(spec: LookAtSpec, yaw: float, pitch: float) -> dict[str, np.ndarray]:
    """leftEye/rightEye local rotations ``[x, y, z, w]`` in VRM1 normalized space (the avatar faces +Z,
    +X its left) for ``(yaw, pitch)`` degrees (+ = the avatar's left / up): the range maps give each
    eye's angles (a look to the avatar's left turns its left eye outward, its right eye inward; VRM
    1.0 spec), applied as yaw about +Y then pitch (about −X: up) — three-vrm's YXZ Euler. Up uses
    ``vertical_up``, down ``vertical_down``, as UniVRM's LookAtEyeDirectionApplicableToBone does
    (three-vrm's bone applier takes them the other way round; they differ only where an avatar's two
    vertical maps do)."""
    up = spec.vertical_up.map(pitch) if pitch >= 0 else -spec.vertical_down.map(-pitch)
    out = {}
    for bone, toward_left, toward_right in (("leftEye", spec.horizontal_outer, spec.horizontal_inner),
                                            ("rightEye", spec.horizontal_inner, spec.horizontal_outer)):
        y = toward_left.map(yaw) if yaw >= 0 else -toward_right.map(-yaw)
        qy = quat.from_axis_angle(np.array([0.0, 1.0, 0.0]), np.array(math.radians(y)))
        qx = quat.from_axis_angle(np.array([1.0, 0.0, 0.0]), np.array(-math.radians(up)))
        out[bone] = quat.mul(qy, qx)
    return out


# --- the avatar ---------------------------------------------------------------------------------------
@dataclass(frozen=True)
class ExpressionTarget:
    """What an avatar offers: its expression names (VRM 1.0 preset names for its presets, its own
    spelling for custom ones) and its lookAt. ``perfect_sync``: ARKit name → avatar name."""

    names: tuple[str, ...] = VRM1_PRESETS
    look_at: LookAtSpec = LookAtSpec.default("bone")
    perfect_sync: dict[str, str] = field(default_factory=dict)

    @classmethod
    def from_names(cls, names, look_at: LookAtSpec | None = None) -> "ExpressionTarget":
        names = tuple(names)
        return cls(names, look_at or LookAtSpec.default("bone"), perfect_sync_names(names))


# --- geometry -----------------------------------------------------------------------------------------
def _frame(p: np.ndarray) -> np.ndarray:
    """Columns x, y, z of the frame built from 33, 263, 10, 152 (``p``: (4, 3))."""
    x = p[1] - p[0]
    x /= np.linalg.norm(x)
    y = p[2] - p[3]
    y = y - x * (x @ y)
    y /= np.linalg.norm(y)
    return np.stack([x, y, np.cross(x, y)], axis=1)


_CANON_FRAME = _frame(_CANON_FRAME_POINTS)


def head_points(face: FaceLandmarks, aspect: float) -> np.ndarray | None:
    """The face's 478 points in the head frame (cm, see the module docstring), or None when they are
    not finite or degenerate."""
    img = np.asarray(face.image, dtype=np.float64)
    if img.shape != (COUNT, 3) or not np.isfinite(img).all() or not aspect > 0:
        return None
    # Un-project as FaceLandmarker's geometry pipeline does: a 63° vertical-FOV camera, each point's
    # depth (1 + z·w_near) times the face's mean depth; units of that depth, x right, y up, z to the camera.
    h_near = 2.0 * math.tan(math.radians(VERTICAL_FOV_DEGREES) / 2.0)
    w_near = h_near * aspect
    p = img[_USED]                        # only the points measured (a fifth of the mesh: cheaper)
    depth = 1.0 + p[:, 2] * w_near
    if not (depth > 0.2).all():
        return None
    q = np.zeros((COUNT, 3))
    q[_USED] = np.stack([(p[:, 0] - 0.5) * w_near * depth, (0.5 - p[:, 1]) * h_near * depth, 1.0 - depth], axis=1)
    rot = None
    if face.matrix is not None:
        m = np.asarray(face.matrix, dtype=np.float64)[:3, :3]
        det = np.linalg.det(m) if np.isfinite(m).all() else 0.0
        if det > 1e-9:
            rot = m / np.cbrt(det)
    if rot is None:
        if np.linalg.norm(q[263] - q[33]) < 1e-9:
            return None
        rot = _frame(q[[33, 263, 10, 152]]) @ _CANON_FRAME.T
    h = q @ rot                           # rot.T @ q per point (only differences are measured)
    span = np.linalg.norm(h[263] - h[33])
    if not span > 1e-9:
        return None
    return h * (CANONICAL_EYE_SPAN_CM / span)


def lid_gap(h: np.ndarray, upper, lower) -> float:
    """Mean height (cm) of the upper lid's points above the lower lid at the same x (head frame)."""
    lo = h[list(lower)]
    order = np.argsort(lo[:, 0])
    up = h[list(upper)]
    return float(np.mean(up[:, 1] - np.interp(up[:, 0], lo[order, 0], lo[order, 1])))


@dataclass
class Measures:
    """One frame's raw measures (head frame, cm; sides the subject's own: index 0 left, 1 right)."""

    lid_gap: np.ndarray          # (2,)
    iris_offset: np.ndarray      # (2, 2): x, y of each iris centre from its corners' midpoint
    lip_gap: float
    mouth_width: float
    blend: np.ndarray | None     # (52,)


def measure(face: FaceLandmarks, aspect: float) -> Measures | None:
    h = head_points(face, aspect)
    if h is None:
        return None
    gaps = np.array([lid_gap(h, LEFT_UPPER, LEFT_LOWER), lid_gap(h, RIGHT_UPPER, RIGHT_LOWER)])
    iris = np.array([h[LEFT_IRIS_CENTRE, :2] - 0.5 * (h[LEFT_CORNERS[0], :2] + h[LEFT_CORNERS[1], :2]),
                     h[RIGHT_IRIS_CENTRE, :2] - 0.5 * (h[RIGHT_CORNERS[0], :2] + h[RIGHT_CORNERS[1], :2])])
    blend = None
    if face.blendshapes is not None:
        b = np.asarray(face.blendshapes, dtype=np.float64).reshape(-1)
        if b.shape == (len(BLENDSHAPE_NAMES),) and np.isfinite(b).all():
            blend = np.clip(b, 0.0, 1.0)
    return Measures(gaps, iris, float(np.linalg.norm(h[INNER_LIPS[0]] - h[INNER_LIPS[1]])),
                    float(np.linalg.norm(h[MOUTH_CORNERS[0]] - h[MOUTH_CORNERS[1]])), blend)


@dataclass
class Neutral:
    """A resting face's measures (see :class:`Measures`); defaults: see DEFAULT_* and CANONICAL_*."""

    lid_gap: np.ndarray = field(default_factory=lambda: np.full(2, CANONICAL_LID_GAP_CM))
    iris_offset: np.ndarray = field(default_factory=lambda: np.array(DEFAULT_IRIS_OFFSET_CM))
    lip_gap: float = DEFAULT_LIP_GAP_CM
    mouth_width: float = CANONICAL_MOUTH_WIDTH_CM
    blend: np.ndarray = field(default_factory=lambda: np.zeros(len(BLENDSHAPE_NAMES)))

    @classmethod
    def from_measures(cls, ms: list[Measures]) -> "Neutral":
        """The median of each measure over frames (a blink or a word during calibration is outvoted)."""
        blends = [m.blend for m in ms if m.blend is not None]
        return cls(np.median([m.lid_gap for m in ms], axis=0), np.median([m.iris_offset for m in ms], axis=0),
                   float(np.median([m.lip_gap for m in ms])), float(np.median([m.mouth_width for m in ms])),
                   np.median(blends, axis=0) if blends else np.zeros(len(BLENDSHAPE_NAMES)))


def blinks(m: Measures, n: Neutral) -> np.ndarray:
    """(left, right) blink weights."""
    frac = m.lid_gap / np.maximum(n.lid_gap, 1e-6)
    return np.clip((1.0 - frac) / (1.0 - CLOSED_FRACTION), 0.0, 1.0)


def gaze(m: Measures, n: Neutral, blink: np.ndarray) -> tuple[float, float] | None:
    """(yaw, pitch) degrees in the head frame (+ yaw = the subject's left, + pitch = up), or None
    when both eyes are closed."""
    w = np.clip(1.0 - blink / 0.6, 0.0, 1.0)   # a half-closed lid already hides the iris's rim
    if w.sum() < 1e-6:
        return None
    d = ((m.iris_offset - n.iris_offset) * w[:, None]).sum(axis=0) / w.sum() / EYEBALL_RADIUS_CM
    pitch = math.asin(max(-1.0, min(1.0, d[1])))
    yaw = math.asin(max(-1.0, min(1.0, d[0] / max(math.cos(pitch), 1e-6))))
    return math.degrees(yaw), math.degrees(pitch)


def _score(b: np.ndarray, n: Neutral, *names: str) -> float:
    return sum(float(b[BLENDSHAPE_INDEX[k]] - n.blend[BLENDSHAPE_INDEX[k]]) for k in names) / len(names)


def mouth(m: Measures, n: Neutral) -> dict[str, float]:
    """Viseme weights aa/ih/ou/ee/oh (see the module docstring)."""
    opening = _clamp01((m.lip_gap - n.lip_gap) / JAW_OPEN_CM)
    if m.blend is not None:
        b = m.blend
        rnd = _clamp01(max(_score(b, n, "mouthFunnel"), _score(b, n, "mouthPucker")) / 0.6)
        spread = _clamp01((_score(b, n, "mouthStretchLeft", "mouthStretchRight")
                           + 0.5 * _score(b, n, "mouthSmileLeft", "mouthSmileRight")) / 0.6)
    else:
        ratio = m.mouth_width / max(n.mouth_width, 1e-6)
        rnd = _clamp01((1.0 - ratio) / 0.25)
        spread = _clamp01((ratio - 1.0) / 0.2)
    parted = _clamp01(opening / 0.1)
    return {"aa": opening * (1.0 - rnd) * (1.0 - spread), "ih": spread * (1.0 - opening) * parted,
            "ou": rnd * (1.0 - opening) * parted, "ee": spread * opening, "oh": rnd * opening}


# --- smoothing ------------------------------------------------------------------------------------------
class OneEuro:
    """One Euro filter (Casiez et al. 2012) over a vector, time in seconds; the first value and a
    non-increasing time pass through (the latter without touching the state)."""

    def __init__(self, min_cutoff: float, beta: float, d_cutoff: float = 1.0):
        self.min_cutoff, self.beta, self.d_cutoff = min_cutoff, beta, d_cutoff
        self.reset()

    def reset(self) -> None:
        self.t: float | None = None
        self.x: np.ndarray | None = None
        self.dx: np.ndarray | None = None

    @staticmethod
    def _alpha(cutoff, dt: float):
        tau = 1.0 / (2.0 * math.pi * cutoff)
        return 1.0 / (1.0 + tau / dt)

    def __call__(self, t: float, x: np.ndarray) -> np.ndarray:
        x = np.asarray(x, dtype=np.float64)
        if self.x is None or self.x.shape != x.shape:
            self.t, self.x, self.dx = t, x.copy(), np.zeros_like(x)
            return x.copy()
        if self.t is not None and t <= self.t:
            return x.copy()
        dt = t - self.t
        dx = (x - self.x) / dt
        self.dx = self.dx + self._alpha(self.d_cutoff, dt) * (dx - self.dx)
        a = self._alpha(self.min_cutoff + self.beta * np.abs(self.dx), dt)
        self.x = self.x + a * (x - self.x)
        self.t = t
        return self.x.copy()


# --- the solver -----------------------------------------------------------------------------------------
@dataclass
class FaceSettings:
    """mirror: swap left/right and negate the yaw. calibration_seconds: how long a calibration
    collects (the first one starts with the first face unless ``auto_calibrate`` is False).
    emotions: a user's mapping, VRM preset (``happy`` …) → {ARKit name: gain}; the preset's weight is
    ``clamp(Σ gain·(score − neutral score))``; presets not mapped stay 0. smoothing: One Euro
    (min cutoff Hz, beta) for weights (per second of change) and for gaze (per degree/second);
    ``smooth=False`` passes raw values."""

    mirror: bool = False
    auto_calibrate: bool = True
    calibration_seconds: float = 1.0
    emotions: dict[str, dict[str, float]] = field(default_factory=dict)
    smooth: bool = True
    weight_smoothing: tuple[float, float] = (2.0, 1.5)
    gaze_smoothing: tuple[float, float] = (1.0, 0.05)


@dataclass
class FaceSolution:
    """One frame's face for the Pose: ``expressions`` (name → weight), ``look_at`` (yaw, pitch degrees,
    + = the avatar's left / up; None when the eyes are closed from the start), and ``eye_bones``
    (leftEye/rightEye → ``[x, y, z, w]`` VRM1 normalized local rotations; only for a ``bone`` lookAt)."""

    expressions: dict[str, float]
    look_at: tuple[float, float] | None
    eye_bones: dict[str, np.ndarray] | None


class FaceExpressionSolver:
    """Per-frame face solve with calibration, smoothing and mirroring; see the module docstring."""

    def __init__(self, target: ExpressionTarget | None = None, settings: FaceSettings | None = None):
        self.target = target or ExpressionTarget()
        self.settings = settings or FaceSettings()
        self.neutral = Neutral()
        for preset, gains in self.settings.emotions.items():
            bad = [k for k in gains if k not in BLENDSHAPE_INDEX]
            if preset not in EMOTIONS or bad:
                raise ValueError(f"face emotion mapping: {preset!r} → {bad or 'not one of ' + ', '.join(EMOTIONS)}")
        self.reset()

    def reset(self) -> None:
        """Forget the smoothing and the last gaze (a lost face); the calibration stays."""
        self._weights = OneEuro(*self.settings.weight_smoothing)
        self._gaze = OneEuro(*self.settings.gaze_smoothing)
        self._last_gaze: tuple[float, float] | None = None
        if not hasattr(self, "_calib"):
            self._calib: list[Measures] | None = [] if self.settings.auto_calibrate else None
            self._calib_start: float | None = None

    @property
    def calibrating(self) -> bool:
        return self._calib is not None

    def calibrate(self, neutral: Neutral | None = None) -> None:
        """Take ``neutral`` as the resting face, or collect the next ``calibration_seconds`` of faces
        and take their median (the user holds a neutral face, eyes open, looking at the camera)."""
        if neutral is not None:
            self.neutral, self._calib = neutral, None
        else:
            self._calib, self._calib_start = [], None

    def _collect(self, m: Measures, t: float) -> None:
        if self._calib_start is None:
            self._calib_start = t
        self._calib.append(m)
        if t - self._calib_start >= self.settings.calibration_seconds:
            self.neutral, self._calib = Neutral.from_measures(self._calib), None

    def solve(self, face: FaceLandmarks, t: float, aspect: float) -> FaceSolution | None:
        """One frame: ``t`` seconds, ``aspect`` the frame's width / height. None for a face whose
        points are unusable (not finite, degenerate)."""
        m = measure(face, aspect)
        if m is None:
            return None
        if self._calib is not None:
            self._collect(m, t)
        n = self.neutral
        blink = blinks(m, n)
        g = gaze(m, n, blink)
        mth = mouth(m, n)
        s = self.settings
        if s.mirror:
            blink = blink[::-1]
        names = list(ARKIT_NAMES) if self.target.perfect_sync else []
        scores = np.zeros(len(names))
        if names and m.blend is not None:
            src = [BLENDSHAPE_INDEX[_mirror_name(a) if s.mirror else a] for a in names]
            scores = m.blend[src]
        emo = {}
        for preset, gains in s.emotions.items():
            emo[preset] = _clamp01(sum(gain * _score(m.blend, n, k) for k, gain in gains.items())) \
                if m.blend is not None else 0.0
        vec = np.concatenate([blink, [mth[v] for v in VISEMES], list(emo.values()), scores])
        if s.smooth:
            vec = np.clip(self._weights(t, vec), 0.0, 1.0)
        if g is not None:
            yaw, pitch = (-g[0], g[1]) if s.mirror else g
            g = tuple(float(v) for v in (self._gaze(t, np.array([yaw, pitch])) if s.smooth else (yaw, pitch)))
            self._last_gaze = g
        else:
            g = self._last_gaze
        out: dict[str, float] = {}
        if self.target.perfect_sync:
            for a, w in zip(names, vec[-len(names):]):
                out[self.target.perfect_sync[a]] = float(w)
        else:
            left, right = float(vec[0]), float(vec[1])
            both = min(left, right)
            out.update(blink=both, blinkLeft=left - both, blinkRight=right - both)
            out.update({v: float(w) for v, w in zip(VISEMES, vec[2:7])})
            out.update({e: 0.0 for e in EMOTIONS})
        out.update({k: float(w) for k, w in zip(emo, vec[7:7 + len(emo)])})
        spec = self.target.look_at
        bones = None
        if g is not None:
            if spec.type == "expression":
                out.update(look_expressions(spec, *g))
            else:
                bones = eye_rotations(spec, *g)
        return FaceSolution(out, g, bones)


def _mirror_name(name: str) -> str:
    if name.endswith("Left"):
        return name[:-4] + "Right"
    if name.endswith("Right"):
        return name[:-5] + "Left"
    return name

"""posebridge.core.quat's scalar form (the solver step's compiled quaternion functions) against its array
functions."""
from __future__ import annotations

import numpy as np

from posebridge.core import quat


def test_scalar_form_matches_the_array_functions():
    rng = np.random.default_rng(4)
    q = quat.normalize(rng.normal(size=(400, 4)))
    q[:50] = quat.from_axis_angle(quat.normalize(rng.normal(size=(50, 3))), rng.uniform(2.2, 3.14, 50))  # w < ½
    mats = quat.to_matrix(q)
    axis = tuple(quat.normalize(rng.normal(size=3)))
    v = rng.normal(size=(400, 3))
    qs = np.where(q[:, 3:] < 0, -q, q)
    got = np.array([quat.from_matrix_parts(*mats[i].ravel()) for i in range(len(q))])
    pw = np.array([quat.power_parts(tuple(q[i]), 0.3) for i in range(len(q))])
    rot = np.array([quat.rotate_parts(tuple(q[i]), tuple(v[i])) for i in range(len(q))])
    tw = np.array([np.concatenate(quat.twist_parts(tuple(q[i]), axis)) for i in range(len(q))])
    assert np.abs(got - qs).max() < 1e-7                         # w ≥ 0, both branches
    big = qs[:, 3] > 0.5
    assert np.abs(got[big] - qs[big]).max() < 1e-14              # exact under 120°
    assert np.abs(pw - quat.power(q, 0.3)).max() < 1e-12
    assert np.abs(rot - quat.rotate(q, v)).max() < 1e-12
    t_ref, s_ref = quat.swing_twist(q, np.array(axis))
    assert np.abs(tw - np.concatenate((t_ref, s_ref), axis=1)).max() < 1e-12
    a, b = quat.normalize(rng.normal(size=(2, 50, 4)))
    assert np.abs(np.array([quat.mul_parts(tuple(x), tuple(y)) for x, y in zip(a, b)]) - quat.mul(a, b)).max() < 1e-14
    assert np.abs(np.array([quat.conj_mul_parts(tuple(x), tuple(y)) for x, y in zip(a, b)])
                  - quat.mul(quat.conj(a), b)).max() < 1e-14
    # A twist about an axis the rotation has no part of is the identity.
    assert quat.twist_parts((1.0, 0.0, 0.0, 0.0), (0.0, 1.0, 0.0))[0] == (0.0, 0.0, 0.0, 1.0)

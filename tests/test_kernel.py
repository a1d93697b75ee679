"""core.kernel: a traced kernel computes what the untraced formula computes on floats."""
import math

import numpy as np
import pytest

from core import quat
from core.kernel import TRACE, trace
from core.solver import _basis, _frame, _limb_post, _limb_pre, _torso, _transport, Solver
from core.skeleton import default_skeleton


def _close(a, b, tol=0.0):
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    assert a.shape == b.shape
    assert np.all(np.abs(a - b) <= tol), np.abs(a - b).max()


def test_folding_keeps_float_results_exact():
    # x·0, x·1, x+0, −(−x), a + (−b): folded away, and the numbers do not change.
    def f(v, c):
        x, y, z = v
        return (x * 0.0 + y, x * 1.0 - 0.0, -(-z), x + (-y), (-x) * 2.0, 1.0 - (-y), c * x / 1.0)

    k = trace(f, (3, None))
    assert "* 0.0" not in k.source and "* 1.0" not in k.source
    rng = np.random.default_rng(0)
    for v in rng.normal(size=(50, 3)):
        v = tuple(float(x) for x in v)
        assert k(v, 0.7) == f(v, 0.7)


def test_branches_follow_the_scalar_ops():
    # where / maximum / minimum and comparisons become Python conditionals with SCALAR's choices.
    def f(v, m):
        x, y = v
        big = (x > y) & (x > 0.0)
        return m.where(big, x - y, y), m.maximum(x, 0.25), m.minimum(y, -0.5), (x < 0.0) * 3.0

    k = trace(lambda v: f(v, TRACE), (2,))
    for x in (-1.0, 0.0, 0.25, 0.3, 2.0):
        for y in (-2.0, -0.5, 0.0, 1.0):
            assert k((x, y)) == f((x, y), quat.SCALAR)


def test_lists_stay_lists_and_unread_inputs_cost_nothing():
    k = trace(lambda a, b, c: ([a[0] * c[1][0]], (a[2],)), (3, 5, (2, 2)))
    out = k([2.0, 9.0, 4.0], None, ((0.0, 0.0), (3.0, 1.0)))
    assert out == ([6.0], (4.0,)) and isinstance(out[0], list)
    assert "a1" not in k.source.split("\n", 1)[1] and "a2_0_0" not in k.source


@pytest.mark.parametrize("angle", [0.3, 1.5, 2.2, 3.1])     # both from_matrix branches (120°)
def test_basis_kernel_equals_the_scalar_formula(angle):
    rng = np.random.default_rng(1)
    R = _frame(tuple(rng.normal(size=3)), tuple(rng.normal(size=3)), quat.SCALAR)
    k = trace(lambda a, b: _basis(a, b, R, TRACE), (3, 3))
    for _ in range(20):
        axis = rng.normal(size=3)
        q = quat.from_axis_angle(axis / np.linalg.norm(axis), angle)
        M = quat.to_matrix(q) @ np.array(R).reshape(3, 3).T     # rest columns turned by q
        a, b = tuple(M[:, 0] * 1.7), tuple(M[:, 1] * 0.6 + M[:, 0] * 0.3)
        _close(k(a, b), _basis(a, b, R, quat.SCALAR))
        got = np.array(k(a, b))
        assert min(np.abs(got - q).max(), np.abs(got + q).max()) < 1e-9   # and it is the turn


def test_solver_kernels_equal_the_formulas_they_trace():
    solver = Solver(default_skeleton())
    rig, K = solver._rig, solver._kernels
    rng = np.random.default_rng(2)
    m = quat.SCALAR
    for _ in range(30):
        V = rng.normal(size=78).tolist()
        V3 = [tuple(V[3 * i:3 * i + 3]) for i in range(26)]
        qw = [_basis(V3[i], V3[7 + i], rig.basis_R[i], m) for i in range(7)]
        got_qw, got_torso = K.bases(V[:42])
        _close(got_qw, qw, 1e-15)
        _close(got_torso, _torso(qw[0], qw[1], qw[2], rig.torso_exp, m), 1e-15)
        for k, c in enumerate(rig.limbs):
            parent = qw[1] if k < 2 else qw[0]
            ref = quat.rotate_parts(parent, c.ref) if k >= 2 else (0.0, 0.0, 0.0)
            pre = _limb_pre(V3[14 + k], V3[18 + k], ref, 1.0, c, m)
            _close([*pre[0], *pre[1], pre[2], *pre[3], pre[4]],
                   [x for part in K.pre[k](V3[14 + k], V3[18 + k], parent, 1.0) for x in np.ravel(part)], 1e-15)
            u, f, n = pre[0], pre[1], pre[3]
            up, low, end = _limb_post(u, n, f, parent, qw[3 + k], c, m)
            if k < 2:
                tw, end = quat.twist_parts(end, c.f0, m)
                low = quat.mul_parts(low, tw)
            _close(K.post[k](u, n, f, parent, qw[3 + k]), (up, low, end), 1e-15)
        pu = tuple(rng.normal(size=3) / math.sqrt(3))
        u = pre[0]
        pu = tuple(np.asarray(pu) / np.linalg.norm(pu))
        r = _transport(pu, u, n, m)
        want = (0.4 * r[0] + 0.1, 0.4 * r[1], 0.4 * r[2] - 0.2)
        d = sum(a * b for a, b in zip(want, u))
        _close(K.carry_roll(pu, u, n, 0.4, (0.1, 0.0, -0.2)), [w - d * x for w, x in zip(want, u)], 1e-15)


def test_array_kernel_equals_the_array_formula():
    # The same trace on arrays: each step into a kept buffer, both from_matrix branches (the rare
    # one on its samples only), where/maximum/minimum, boolean results, folded constants.
    rng = np.random.default_rng(3)
    R = _frame(tuple(rng.normal(size=3)), tuple(rng.normal(size=3)), quat.SCALAR)

    def f(a, b, m):
        q = _basis(a, b, R, m)
        big = (a[0] > 0.0) & (b[1] < 0.5)
        return q, m.where(big, a[2] * 2.0, b[0]), m.maximum(a[1], 0.25) * m.minimum(b[2], -0.5), big, a[0] * 0.0

    k = trace(lambda a, b: f(a, b, TRACE), (3, 3))
    n = 500
    angles = rng.uniform(0.0, 3.1, n)           # about half beyond 120°: both branches
    axes = rng.normal(size=(n, 3))
    q = quat.from_axis_angle(axes / np.linalg.norm(axes, axis=1, keepdims=True), angles)
    M = quat.to_matrix(q) @ np.array(R).reshape(3, 3).T
    a, b = tuple((M[:, :, 0] * 1.3).T), tuple((M[:, :, 1] * 0.7 + M[:, :, 0] * 0.2).T)
    for _ in range(2):                          # the second call reuses the buffers
        got, want = k.array(a, b), f(a, b, quat.ARRAY)
        _close(got[0], want[0], 1e-15)
        _close(got[1:3], want[1:3], 0.0)
        assert got[3].dtype == bool and np.array_equal(got[3], want[3])
        assert got[4] == 0.0
    assert min(np.abs(np.array(got[0]).T - q).max(), np.abs(np.array(got[0]).T + q).max()) < 1e-9
    assert "from_matrix_into" in k.array_source and " + " not in k.array_source


def test_solver_kernels_on_arrays_equal_them_on_floats():
    # Each of the solver's kernels, run on arrays of frames, gives per frame what it gives on
    # floats (the live path): the batch path's geometry is the live path's, frame by frame.
    solver = Solver(default_skeleton())
    K = solver._kernels
    rng = np.random.default_rng(4)
    n = 40

    def unit(k):
        v = rng.normal(size=(k, n))
        return v / np.linalg.norm(v, axis=0)

    def at(x, i):          # frame i of the arguments, as floats (and bools)
        if isinstance(x, (tuple, list)):
            return type(x)(at(v, i) for v in x)
        return x[i].item() if isinstance(x, np.ndarray) else x

    cases = [(K.bases, (list(rng.normal(size=(42, n))),)),
             (K.ground, (tuple(rng.normal(size=(4, n))), tuple(rng.uniform(size=(4, n)) < 0.7),
                         tuple(rng.uniform(0.5, 1.0, (2, n))), tuple((rng.uniform(size=(2, n)) < 0.8) * 1.0),
                         tuple(unit(4)))),
             (K.plane, (tuple(unit(3)),)),
             (K.roll_terms, (tuple(unit(3)), tuple(unit(3)), tuple(unit(3)), tuple(unit(3)), tuple(unit(3)),
                             rng.uniform(size=n), tuple(rng.normal(size=(3, n)))))]
    for k in range(4):
        cases.append((K.pre[k], (tuple(rng.normal(size=(3, n))), tuple(rng.normal(size=(3, n))), tuple(unit(4)),
                                 (rng.uniform(size=n) < 0.8) * 1.0)))
        cases.append((K.post[k], (tuple(unit(3)), tuple(rng.normal(size=(3, n))), tuple(unit(3)), tuple(unit(4)),
                                  tuple(unit(4)))))
    for kernel, args in cases:
        got = kernel.array(*args)
        for i in range(n):
            want = kernel(*at(args, i))
            _close(np.ravel([np.ravel(np.broadcast_to(np.asarray(g, dtype=float), (n,)))[i] for g in _leaves(got)]),
                   np.ravel([float(w) for w in _leaves(want)]), 1e-14)


def _leaves(x):
    if isinstance(x, (tuple, list)):
        return [leaf for v in x for leaf in _leaves(v)]
    return [x]

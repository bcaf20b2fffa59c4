"""The large-swarm fast path against the dense law (paper eq. 5) on the exact radius graph.

Covers what decision 030 added to ``uavgent.inner.fast``: the blocked cell search (its padded
tail reads), the fused rebuild+control body compiled serial and parallel, the list buffer
sized from a hint (and re-run when the hint is too small), the skipped second distance test
when ``cutoff == radius``, the cheaper Verlet displacement check and the 5-term cost model.
References are a dense numpy evaluation written independently of the kernels; degrees are
compared exactly (a missed or spurious edge fails), velocities to rounding.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from uavgent.inner.fast import kernels as K
from uavgent.inner.fast import neighbours as N
from uavgent.inner.fast.neighbours import VerletList


def _dense_law(p, pr, q, r, gain, w):
    """Eq. 5 plus anchor term, dense, row by row:
    ``u_i = k (sum_j ((p_j - p_i) - (p^r_j - p^r_i)) + w_i (p^r_i - p_i))`` over
    ``N_i = {j != i : ||p_j - p_i|| <= r}`` (drones and targets; ``p^r_j = p_j`` for targets).
    Returns ``(u, degree, drone_degree)``."""
    na = p.shape[0]
    allp = np.concatenate([p, q])
    allr = np.concatenate([pr, q])
    d = allp[:na, None, :] - allp[None, :, :]
    adj = d[..., 0] * d[..., 0] + d[..., 1] * d[..., 1] + d[..., 2] * d[..., 2] <= r * r
    adj[np.arange(na), np.arange(na)] = False
    u = np.zeros((na, 3))
    for i in range(na):
        js = np.flatnonzero(adj[i])
        u[i] = ((allp[js] - allp[i]) - (allr[js] - allr[i])).sum(axis=0) + w[i] * (pr[i] - p[i])
    return gain * u, adj.sum(axis=1), adj[:, :na].sum(axis=1)


def _assert_law(u, deg, ddeg, p, pr, q, r, gain, w):
    ur, dr, ddr = _dense_law(p, pr, q, r, gain, w)
    np.testing.assert_array_equal(deg, dr)
    np.testing.assert_array_equal(ddeg, ddr)
    scale = max(1.0, float(np.abs(np.concatenate([p, pr, q])).max())) * (1 + abs(gain))
    np.testing.assert_allclose(u, ur, rtol=0.0, atol=1e-11 * scale * (1 + dr.max(initial=0)))


@st.composite
def swarms(draw):
    """A random swarm: drones (some clustered or coincident), targets, references, weights."""
    seed = draw(st.integers(0, 2**32 - 1))
    rng = np.random.default_rng(seed)
    na = draw(st.integers(1, 160))
    nb = draw(st.integers(0, 6))
    r = draw(st.sampled_from([0.5, 1.0, 2.5]))
    degree = draw(st.sampled_from([0.5, 4.0, 12.0, 40.0]))
    side = max((na * 4.0 / 3.0 * np.pi * r**3 / degree) ** (1.0 / 3.0), 1e-3)
    p = rng.uniform(0.0, side, (na, 3))
    if draw(st.booleans()):  # a tight cluster and exact duplicates
        k = max(1, na // 4)
        p[:k] = p[0] + rng.normal(0.0, 0.05 * r, (k, 3))
        p[k // 2 : k] = p[0]
    if draw(st.booleans()):  # planar swarm
        p[:, 2] = 0.0
    q = rng.uniform(0.0, side, (nb, 3))
    pr = p + rng.normal(0.0, draw(st.sampled_from([0.0, 0.1, 3.0])), (na, 3))
    w = rng.uniform(0.0, 2.0, na) * draw(st.sampled_from([0.0, 1.0]))
    gain = draw(st.sampled_from([1.0, 0.3, 2.0]))
    skin = draw(st.sampled_from([0.0, 0.1, 0.3]))
    return p, pr, q, r, gain, w, skin


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(swarms())
def test_fast_control_equals_the_dense_law_on_random_swarms(swarm):
    p, pr, q, r, gain, w, skin = swarm
    allp = np.concatenate([p, q])
    for parallel in (False, True):
        for hint in (0, 1, 64):
            fn = K._BUILD_CONTROL.pick(parallel)
            out = fn(allp, pr, p.shape[0], r * (1.0 + skin), r, gain, w, hint)
            assert out[6]  # finite
            _assert_law(out[7], out[8], out[9], p, pr, q, r, gain, w)
    # the package path: a Verlet list (adaptive skin) along a short random trajectory
    v = VerletList(r, max(skin, 1e-9), adaptive=True)
    rng = np.random.default_rng(int(abs(p).sum() * 1e6) % 2**32)
    for _ in range(4):
        u, deg, ddeg = v.control(p, pr, q, gain, w)
        _assert_law(u, deg, ddeg, p, pr, q, r, gain, w)
        p = p + rng.normal(0.0, 0.05 * r, p.shape) + 10.0  # relative motion + a common shift
        q = q + 10.0


@pytest.mark.parametrize("m", list(range(0, 10)) + [31, 32, 33])
def test_tiny_swarms_and_the_padded_tail_of_the_blocked_search(m):
    # all nodes in a few cells: the last nodes' blocks read past the end of the sorted arrays
    rng = np.random.default_rng(m)
    p = rng.uniform(0.0, 1.5, (m, 3))
    sc = K.build_sorted_candidates(p, 1.0)
    indptr, indices = K.sorted_to_caller(sc)
    d = p[:, None, :] - p[None, :, :]
    a = (d * d).sum(axis=2) <= 1.0
    np.fill_diagonal(a, False)
    for i in range(m):
        assert sorted(indices[indptr[i] : indptr[i + 1]]) == list(np.flatnonzero(a[i]))
    if m:
        sc2, u, deg, ddeg = K.build_and_control_sorted(p, p * 0.5, m, 1.0, 1.0, 1.0, 0.0)
        _assert_law(u, deg, ddeg, p, p * 0.5, np.empty((0, 3)), 1.0, 1.0, np.zeros(m))
        assert sc2.n_pairs == sc.n_pairs == a.sum() // 2


def _swarm(n, seed, degree=10.0):
    rng = np.random.default_rng(seed)
    side = (n * 4.0 / 3.0 * np.pi / degree) ** (1.0 / 3.0)
    return rng.uniform(0.0, side, (n, 3)), rng.uniform(0.0, side, (n, 3))


@pytest.mark.parametrize("cutoff", [1.0, 1.25])
def test_fused_body_serial_and_parallel_agree_bitwise_and_match_the_two_step_path(cutoff):
    p, pr = _swarm(6000, 3)
    q = p[:5] + 0.3
    allp = np.concatenate([p, q])
    w = np.linspace(0.0, 1.0, len(p))
    outs = [K._BUILD_CONTROL.pick(par)(allp, pr, len(p), cutoff, 1.0, 0.7, w, h)
            for par in (False, True) for h in (0, 2, 40)]  # fmt: skip
    sc = K.build_sorted_candidates(allp, cutoff)
    u2, deg2, ddeg2 = K.edge_error_control_sorted(p, pr, q, sc, 1.0, 0.7, w)
    for out in outs:
        np.testing.assert_array_equal(out[7], u2)  # same rows, same order, same rounding
        np.testing.assert_array_equal(out[8], deg2)
        np.testing.assert_array_equal(out[9], ddeg2)
        assert int(out[2].sum()) == sc.n_pairs
        # the list it leaves behind is the same set of pairs
        got = K.sorted_to_caller(K.SortedCandidates(out[0], out[1], out[2], out[3], out[4],
                                                    bool(out[5]), int(out[2].sum())))  # fmt: skip
        ref = K.sorted_to_caller(sc)
        np.testing.assert_array_equal(got[0], ref[0])
        for i in range(0, len(allp), 97):
            a, b = got[1][got[0][i] : got[0][i + 1]], ref[1][ref[0][i] : ref[0][i + 1]]
            assert sorted(a) == sorted(b)


def test_a_too_small_hint_is_re_run_with_counted_buffers():
    # a dense clump: the hint of 1 store per node overflows every region -> counted re-run
    rng = np.random.default_rng(5)
    p = np.concatenate([rng.normal(0.0, 0.2, (3000, 3)), rng.uniform(0.0, 20.0, (500, 3))])
    pr = np.zeros_like(p)
    a = K.build_and_control_sorted(p, pr, len(p), 1.0, 1.0, 1.0, 0.5, per_node_hint=1)
    b = K.build_and_control_sorted(p, pr, len(p), 1.0, 1.0, 1.0, 0.5)
    assert a[0].n_pairs == b[0].n_pairs > 100 * len(p)
    for x, y in zip(a[1:], b[1:], strict=True):
        np.testing.assert_array_equal(x, y)


def test_exact_path_without_second_test_equals_a_slightly_larger_cutoff():
    # cutoff == radius: every candidate is an edge and the second test is skipped; the result
    # must be the law on the same graph as with any larger cutoff
    p, pr = _swarm(3000, 9)
    w = np.ones(len(p))
    _, u1, d1, dd1 = K.build_and_control_sorted(p, pr, len(p), 1.0, 1.0, 1.0, w)
    _, u2, d2, dd2 = K.build_and_control_sorted(p, pr, len(p), 1.0 + 1e-9, 1.0, 1.0, w)
    np.testing.assert_array_equal(d1, d2)
    np.testing.assert_array_equal(dd1, dd2)
    np.testing.assert_allclose(u1, u2, rtol=1e-12, atol=1e-12)


def test_pairs_at_exactly_the_radius_are_edges_on_the_exact_path():
    p = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [3.0, 0.0, 0.0]])
    _, u, deg, _ = K.build_and_control_sorted(p, np.zeros_like(p), 4, 1.0, 1.0, 1.0, 0.0)
    np.testing.assert_array_equal(deg, [2, 1, 1, 0])
    _assert_law(u, deg, deg, p, np.zeros_like(p), np.empty((0, 3)), 1.0, 1.0, np.zeros(4))


def test_displacement_check_matches_numpy_and_propagates_nan():
    rng = np.random.default_rng(2)
    last = rng.normal(0.0, 50.0, (1003, 3))
    pa = last[:1000] + rng.normal(0.0, 0.1, (1000, 3)) + 7.0
    pb = last[1000:] + 7.0
    dp = np.concatenate([pa, pb]) - last
    dev_ref = np.linalg.norm(dp - dp.mean(axis=0), axis=1).max()
    dev, moved = N._max_relative_displacement(pa, pb, last)
    assert dev == pytest.approx(dev_ref, rel=1e-9)
    assert moved >= np.abs(dp).max() * (1 - 1e-12)  # bounds how far any coordinate moved
    for k in (0, 3, 998, 999):  # NaN anywhere (in the unrolled part or the tail) -> NaN
        bad = pa.copy()
        bad[k, 1] = np.nan
        assert np.isnan(N._max_relative_displacement(bad, pb, last)[0])
    v = VerletList(1.0, 0.3)
    v.control(pa, pa, pb)
    bad = pa.copy()
    bad[999, 2] = np.nan
    assert v.needs_rebuild(bad, pb)
    with pytest.raises(ValueError, match="finite"):
        v.control(bad, pa, pb)


def test_rigid_motion_of_a_formation_never_rebuilds():
    p, _ = _swarm(2000, 4)
    q = p[:1] + 0.5
    v = VerletList(1.0, adaptive=True)
    shift = np.zeros(3)
    for k in range(30):
        shift += [0.03, -0.02, 0.01 * np.sin(k)]  # a few m/s at dt = 0.01
        u, deg, ddeg = v.control(p + shift, p + shift, q + shift, 1.0, 1.0)
        if k % 10 == 0:
            _assert_law(u, deg, ddeg, p + shift, p + shift, q + shift, 1.0, 1.0, np.ones(2000))
    assert v.rebuilds == 1


def test_cost_model_forms_and_validation():
    assert N.COST_MODEL == VerletList(1.0, adaptive=True).cost_model
    four = VerletList(1.0, adaptive=True, cost_model=(1.0, 2.0, 3.0, 4.0))
    assert four.cost_model == (1.0, 2.0, 3.0, 4.0, 10.0)  # E = B0 + B1 + C0 + C1, as before
    for bad in ((1.0, 2.0, 3.0), (1.0, 2.0, 3.0, 4.0, -1.0), (1.0, 2.0, 3.0, 4.0, 5.0, 6.0)):
        with pytest.raises(ValueError, match="cost_model"):
            VerletList(1.0, adaptive=True, cost_model=bad)
    # a free skin-less step (E = 0) is always chosen; a costly one keeps a skin
    rng = np.random.default_rng(0)
    p, _ = _swarm(500, 1)
    for e, expect_skin in ((0.0, False), (1e6, True)):
        v = VerletList(1.0, 0.3, adaptive=True, cost_model=(1.0, 1.0, 1.0, 1.0, e))
        x = p.copy()
        for _ in range(12):
            x = x + rng.normal(0.0, 0.05, x.shape)
            u, deg, ddeg = v.control(x, p, np.empty((0, 3)))
        assert v.rebuilds > 3 and (v.skin > 0.0) == expect_skin
        _assert_law(u, deg, ddeg, x, p, np.empty((0, 3)), 1.0, 1.0, np.zeros(500))


@pytest.mark.parametrize("parallel", [False, True])
def test_no_drones_or_no_nodes_at_all(parallel):
    fn = K._BUILD_CONTROL.pick(parallel)
    q = np.array([[0.0, 0.0, 0.0], [0.5, 0.0, 0.0]])
    out = fn(q, np.empty((0, 3)), 0, 1.0, 1.0, 1.0, np.empty(0), 8)  # targets only
    assert out[7].shape == (0, 3) and out[8].shape == (0,) and int(out[2].sum()) == 1
    out = fn(np.empty((0, 3)), np.empty((0, 3)), 0, 1.0, 1.0, 1.0, np.empty(0), 0)
    assert out[7].shape == (0, 3) and int(out[2].sum()) == 0
    v = VerletList(1.0, adaptive=True)
    u, deg, ddeg = v.control(np.empty((0, 3)), np.empty((0, 3)), q)
    assert u.shape == (0, 3) and deg.shape == ddeg.shape == (0,)

"""Tests of the compiled inner-loop kernels (uavgent.inner.fast.kernels) and the Verlet list.

References are independent: scipy's cKDTree (pairs) and a dense numpy evaluation of the control
law (paper eq. 5 plus the anchor term).  Comparisons of graphs are exact (sets of pairs), so a
single missed or spurious pair fails the test.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial import cKDTree

from uavgent.inner.fast import kernels as K
from uavgent.inner.fast.neighbours import VerletList

# ----------------------------------------------------------------------------------------------
# helpers
# ----------------------------------------------------------------------------------------------


def _cell_candidates(p: np.ndarray, cutoff: float) -> tuple[np.ndarray, np.ndarray]:
    """Caller-order CSR list of all pairs within ``cutoff`` from the cell-list kernels."""
    return K.sorted_to_caller(K.build_sorted_candidates(p, cutoff))


def _pairs_from_csr(indptr: np.ndarray, indices: np.ndarray) -> np.ndarray:
    """Sorted (K, 2) array of the ordered pairs of a CSR list; asserts no duplicates."""
    rows = np.repeat(np.arange(indptr.shape[0] - 1), np.diff(indptr))
    pairs = np.stack([rows, indices], axis=1).astype(np.int64)
    if pairs.shape[0] == 0:
        return pairs.reshape(0, 2)
    pairs = pairs[np.lexsort((pairs[:, 1], pairs[:, 0]))]
    assert not np.any(np.all(pairs[1:] == pairs[:-1], axis=1)), "duplicate pair"
    return pairs


def _kdtree_pairs(p: np.ndarray, r: float) -> np.ndarray:
    """Sorted ordered pairs (both directions) within ``r`` according to cKDTree."""
    pr = cKDTree(p).query_pairs(r, output_type="ndarray").astype(np.int64)
    both = np.concatenate([pr, pr[:, ::-1]]) if pr.size else np.empty((0, 2), np.int64)
    if both.shape[0]:
        both = both[np.lexsort((both[:, 1], both[:, 0]))]
    return both


def _brute_pairs(p: np.ndarray, r: float) -> np.ndarray:
    """Sorted ordered pairs with ``d2 <= r*r`` evaluated exactly like the kernels."""
    d = p[:, None, :] - p[None, :, :]
    d2 = d[..., 0] * d[..., 0] + d[..., 1] * d[..., 1] + d[..., 2] * d[..., 2]
    a = d2 <= r * r
    np.fill_diagonal(a, False)
    return np.argwhere(a).astype(np.int64)


def _dense_control(p, pr, q, r, gain, w):
    """Dense numpy law: u_i = k (sum_j ((p_j - p_i) - (p^r_j - p^r_i)) + w_i (p^r_i - p_i))."""
    na = p.shape[0]
    allp = np.concatenate([p, q])
    allr = np.concatenate([pr, q])  # targets: p^r_j = p_j
    d = [allp[:na, None, k] - allp[None, :, k] for k in range(3)]
    adj = d[0] * d[0] + d[1] * d[1] + d[2] * d[2] <= r * r
    adj[np.arange(na), np.arange(na)] = False
    deg = adj.sum(axis=1)
    # sum_j ((p_j - p_i) - (p^r_j - p^r_i)) = A (p - p^r) - deg_i (p_i - p^r_i)
    u = adj.astype(float) @ (allp - allr) - deg[:, None] * (p - pr) + w[:, None] * (pr - p)
    return gain * u, deg, adj[:, :na].sum(axis=1)


def _cloud(n: int, seed: int, dim: int = 3, degree: float = 8.0, r: float = 1.0) -> np.ndarray:
    rng = np.random.default_rng(seed)
    side = max((n * (4.0 / 3.0) * np.pi * r**3 / degree) ** (1.0 / 3.0), 1.0)
    p = rng.uniform(-side / 2, side / 2, size=(n, 3))
    if dim == 2:
        p[:, 2] = 0.0
    return p


@pytest.mark.parametrize(
    "kernel", [K._SORTED_CANDIDATES, K._SORTED_CONTROL, K._EDGE_ERROR_CONTROL, K._BUILD_CONTROL]
)
def test_variants_are_two_compilations_with_separate_caches(kernel):
    # one body, compiled with and without parallel=True under different names: numba's disk
    # cache is keyed by name and bytecode only, so a shared name would mix the two
    assert kernel.serial.py_func.__code__ is kernel.parallel.py_func.__code__
    assert kernel.serial.py_func.__qualname__ != kernel.parallel.py_func.__qualname__
    assert kernel.parallel.targetoptions.get("parallel") is True
    assert not kernel.serial.targetoptions.get("parallel")
    assert kernel.pick(True) is kernel.parallel and kernel.pick(False) is kernel.serial


@pytest.fixture(params=["serial", "parallel"])
def variant(request, monkeypatch):
    """Run a test through the serial kernels and through the prange kernels."""
    threshold = 10**12 if request.param == "serial" else 1
    monkeypatch.setattr(K, "PARALLEL_THRESHOLD", threshold)
    monkeypatch.setattr(K, "FUSED_PARALLEL_THRESHOLD", threshold)
    return request.param


# ----------------------------------------------------------------------------------------------
# candidate lists
# ----------------------------------------------------------------------------------------------


@pytest.mark.parametrize("n", [0, 1, 2, 3, 17, 300, 3000])
@pytest.mark.parametrize("dim", [2, 3])
@pytest.mark.parametrize("seed", [0, 1])
def test_cell_candidates_match_kdtree(n, dim, seed, variant):
    p = _cloud(n, seed, dim)
    for cutoff in (1.0, 1.37):
        got = _pairs_from_csr(*_cell_candidates(p, cutoff))
        np.testing.assert_array_equal(got, _kdtree_pairs(p, cutoff))


@pytest.mark.parametrize("n", [0, 1, 2, 40, 400])
def test_cell_candidates_match_brute_force_including_large_cutoffs(n, variant):
    p = _cloud(n, 7)
    for cutoff in (0.0, 0.3, 2.5, 1e3):
        got = _pairs_from_csr(*_cell_candidates(p, cutoff))
        np.testing.assert_array_equal(got, _brute_pairs(p, cutoff))


def test_pairs_at_exactly_the_cutoff_are_included(variant):
    # integer lattice: axis neighbours at exactly 1, face diagonals at d2 = 2, body at d2 = 3
    g = np.stack(np.meshgrid(*[np.arange(7.0)] * 3, indexing="ij"), -1).reshape(-1, 3)
    for cutoff, margin, per_interior_node in ((1.0, 1, 6), (2.0, 2, 6 + 12 + 8 + 6)):
        ip, ix = _cell_candidates(g, cutoff)
        np.testing.assert_array_equal(_pairs_from_csr(ip, ix), _brute_pairs(g, cutoff))
        interior = np.all((g >= margin) & (g <= 6 - margin), axis=1)
        assert np.all(np.diff(ip)[interior] == per_interior_node)
    # dyadic offsets (exact arithmetic): (0.375, 0.5, 0) has length exactly 0.625
    rng = np.random.default_rng(3)
    base = rng.integers(0, 8, size=(200, 3)).astype(float) * 2.0
    q = np.concatenate([base, base + np.array([0.375, 0.5, 0.0])])
    got = _pairs_from_csr(*_cell_candidates(q, 0.625))
    np.testing.assert_array_equal(got, _brute_pairs(q, 0.625))
    assert got.shape[0] >= 2 * 200  # every offset pair is an edge at exactly the cutoff


def test_degenerate_inputs(variant):
    ip, ix = _cell_candidates(np.empty((0, 3)), 1.0)
    assert ip.tolist() == [0] and ix.size == 0
    ip, ix = _cell_candidates(np.zeros((1, 3)), 1.0)
    assert ip.tolist() == [0, 0] and ix.size == 0
    same = np.full((50, 3), 3.25)
    for cutoff in (0.0, 1.0):
        got = _pairs_from_csr(*_cell_candidates(same, cutoff))
        assert got.shape[0] == 50 * 49
    # 2-D arrays (n, 2) are zero-padded
    p2 = _cloud(500, 4, dim=2)[:, :2]
    got = _pairs_from_csr(*_cell_candidates(p2, 1.0))
    np.testing.assert_array_equal(got, _kdtree_pairs(p2, 1.0))
    with pytest.raises(ValueError):
        _cell_candidates(np.array([[0.0, 0.0, np.nan]]), 1.0)
    with pytest.raises(ValueError):
        _cell_candidates(np.zeros((3, 3)), -1.0)


def test_huge_and_sparse_extents_use_hashed_cells(variant):
    rng = np.random.default_rng(5)
    centres = rng.uniform(-1e7, 1e7, size=(60, 3))
    p = (centres[:, None, :] + rng.normal(0.0, 0.7, size=(60, 30, 3))).reshape(-1, 3)
    dense = K._bin_nodes(p, 1.0)[4]
    assert not dense  # the hashed grid is exercised
    np.testing.assert_array_equal(_pairs_from_csr(*_cell_candidates(p, 1.0)), _kdtree_pairs(p, 1.0))
    # extents that overflow float64 differences: single cell, still exact
    far = np.array([[-1e308, 0, 0], [1e308, 0, 0], [0, 0, 0], [0.5, 0, 0], [0.5, 0.5, 0]])
    np.testing.assert_array_equal(
        _pairs_from_csr(*_cell_candidates(far, 0.75)), _brute_pairs(far[2:], 0.75) + 2
    )


def test_sorted_candidates_are_half_of_the_symmetric_list():
    p = _cloud(2000, 11)
    sc = K.build_sorted_candidates(p, 1.3)
    assert sorted(sc.order.tolist()) == list(range(2000))
    half = []
    for s in range(2000):
        for t in sc.buf[sc.start[s] : sc.start[s] + sc.count[s]]:
            half.append((sc.order[s], sc.order[t]))
    half = np.array(half)
    assert sc.n_pairs == half.shape[0]
    full = np.concatenate([half, half[:, ::-1]])
    full = full[np.lexsort((full[:, 1], full[:, 0]))]
    np.testing.assert_array_equal(full, _kdtree_pairs(p, 1.3))


# ----------------------------------------------------------------------------------------------
# control law
# ----------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("na", "nb", "seed"), [(1, 0, 0), (2, 1, 1), (60, 6, 2), (700, 40, 3), (900, 0, 4)]
)
def test_control_matches_dense_numpy(na, nb, seed, variant):
    rng = np.random.default_rng(seed)
    p = _cloud(na, seed)
    pr = p + rng.normal(0.0, 0.6, size=p.shape)  # references near the drones: mixed errors
    q = _cloud(nb, seed + 100)
    w = rng.uniform(0.0, 2.0, size=na)
    w[::3] = 0.0
    r, gain = 1.0, 0.7
    u_ref, deg_ref, ddeg_ref = _dense_control(p, pr, q, r, gain, w)
    allp = np.concatenate([p, q])
    for cutoff in (r, 1.3 * r, 3.0 * r):  # any superset candidate list gives the exact law
        ip, ix = _cell_candidates(allp, cutoff)
        u, deg, ddeg = K.edge_error_control_csr(p, pr, q, ip, ix, r, gain, w)
        np.testing.assert_allclose(u, u_ref, rtol=1e-12, atol=1e-12)
        np.testing.assert_array_equal(deg, deg_ref)
        np.testing.assert_array_equal(ddeg, ddeg_ref)
        us, degs, ddegs = K.edge_error_control_sorted(
            p, pr, q, K.build_sorted_candidates(allp, cutoff), r, gain, w
        )
        np.testing.assert_allclose(us, u_ref, rtol=1e-12, atol=1e-12)
        np.testing.assert_array_equal(degs, deg_ref)
        np.testing.assert_array_equal(ddegs, ddeg_ref)
    v = VerletList(r)
    u, deg, ddeg = v.control(p, pr, q, gain, w)
    np.testing.assert_allclose(u, u_ref, rtol=1e-12, atol=1e-12)
    np.testing.assert_array_equal(deg, deg_ref)


def test_control_serial_and_parallel_agree_bitwise(monkeypatch):
    p = _cloud(6000, 9)
    pr = p + np.random.default_rng(9).normal(0.0, 0.5, p.shape)
    q = _cloud(300, 10)
    res = []
    for th in (10**12, 1):
        monkeypatch.setattr(K, "PARALLEL_THRESHOLD", th)
        v = VerletList(1.0)
        res.append(
            v.control(p, pr, q, 1.0, 1.0)
            + K.edge_error_control_csr(p, pr, q, *v.candidates(p, q), 1.0, 1.0, 1.0)
        )
    for a, b in zip(*res, strict=True):
        np.testing.assert_array_equal(a, b)


def test_control_uses_edges_at_exactly_the_radius(variant):
    # integer lattice, r = 1: every axis neighbour is at exactly the radius
    g = np.stack(np.meshgrid(*[np.arange(5.0)] * 3, indexing="ij"), -1).reshape(-1, 3)
    pr = g + np.random.default_rng(61).normal(0.0, 0.2, g.shape)
    q = np.array([[2.0, 2.0, 5.0]])  # a target at exactly r from drone (2, 2, 4)
    w = np.full(len(g), 0.25)
    u_ref, deg_ref, ddeg_ref = _dense_control(g, pr, q, 1.0, 1.0, w)
    assert deg_ref.max() == 6 and deg_ref.sum() == 2 * 3 * 4 * 25 + 1
    allp = np.concatenate([g, q])
    u, deg, ddeg = K.edge_error_control_csr(g, pr, q, *_cell_candidates(allp, 1.3), 1.0, 1.0, w)
    us, degs, ddegs = VerletList(1.0).control(g, pr, q, 1.0, w)
    for uu, dd, dr in ((u, deg, ddeg), (us, degs, ddegs)):
        np.testing.assert_allclose(uu, u_ref, rtol=1e-12, atol=1e-12)
        np.testing.assert_array_equal(dd, deg_ref)
        np.testing.assert_array_equal(dr, ddeg_ref)


def _half_pairs_set(sc: K.SortedCandidates) -> set:
    out = set()
    for s in range(sc.order.shape[0]):
        for t in sc.buf[sc.start[s] : sc.start[s] + sc.count[s]]:
            out.add((int(sc.order[s]), int(sc.order[t])))
    return out


def test_fused_rebuild_and_control_equals_the_two_steps(variant):
    p = _cloud(2500, 71)
    pr = p + np.random.default_rng(71).normal(0.0, 0.5, p.shape)
    q = _cloud(40, 72)
    w = np.linspace(0.0, 1.0, len(p))
    allp = np.concatenate([p, q])
    sc, u, deg, ddeg = K.build_and_control_sorted(allp, pr, len(p), 1.3, 1.0, 0.8, w)
    sc2 = K.build_sorted_candidates(allp, 1.3)
    u2, deg2, ddeg2 = K.edge_error_control_sorted(p, pr, q, sc2, 1.0, 0.8, w)
    np.testing.assert_array_equal(u, u2)
    np.testing.assert_array_equal(deg, deg2)
    np.testing.assert_array_equal(ddeg, ddeg2)
    assert _half_pairs_set(sc) == _half_pairs_set(sc2) and sc.n_pairs == sc2.n_pairs
    # and the list it leaves behind gives the same law at the next (unchanged) call
    u3, _, _ = K.edge_error_control_sorted(p, pr, q, sc, 1.0, 0.8, w)
    np.testing.assert_array_equal(u3, u)


def test_target_neighbour_acts_as_moving_anchor():
    p = np.array([[0.0, 0.0, 0.0]])
    pr = np.array([[2.0, -1.0, 0.5]])
    q = np.array([[0.5, 0.0, 0.0], [5.0, 0.0, 0.0]])  # one target within r, one not
    ip, ix = _cell_candidates(np.concatenate([p, q]), 1.0)
    for w in (0.0, 1.5):
        u, deg, ddeg = K.edge_error_control_csr(p, pr, q, ip, ix, 1.0, 2.0, np.array([w]))
        np.testing.assert_allclose(u[0], 2.0 * (1.0 + w) * (pr[0] - p[0]))
        assert deg.tolist() == [1] and ddeg.tolist() == [0]


def test_two_dimensional_inputs_keep_their_dimension():
    p = _cloud(300, 12, dim=2)[:, :2]
    pr = p + 0.3
    q = np.empty((0, 2))
    ip, ix = _cell_candidates(p, 1.0)
    u, _, _ = K.edge_error_control_csr(p, pr, q, ip, ix, 1.0, 1.0, 0.5)
    assert u.shape == (300, 2)
    pad = np.concatenate([p, np.zeros((300, 1))], axis=1)
    u_ref, _, _ = _dense_control(
        pad, pad + np.array([0.3, 0.3, 0.0]), np.empty((0, 3)), 1.0, 1.0, np.full(300, 0.5)
    )
    np.testing.assert_allclose(u, u_ref[:, :2], rtol=1e-12, atol=1e-12)
    u2, _, _ = VerletList(1.0).control(p, pr, q, 1.0, 0.5)
    np.testing.assert_allclose(u2, u, rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize("w", [1.0, 0.5])
def test_isolated_drone_with_anchor_converges_to_reference(w):
    p = np.array([[0.0, 0.0, 0.0], [100.0, 0.0, 0.0]])  # far apart: no edges
    pr = np.array([[3.0, -4.0, 12.0], [90.0, 5.0, 0.0]])
    anchor = np.array([w, 0.0])
    v = VerletList(1.0)
    dt, gain = 0.01, 1.0
    e0 = np.linalg.norm(pr[0] - p[0])
    for k in range(1, 3001):
        u, deg, _ = v.control(p, pr, np.empty((0, 3)), gain, anchor)
        assert deg.tolist() == [0, 0]
        p = p + dt * u
        if k in (100, 1000):  # exact Euler contraction of the anchor edge
            err = np.linalg.norm(pr[0] - p[0])
            np.testing.assert_allclose(err, e0 * (1.0 - dt * gain * w) ** k, rtol=1e-9)
    assert np.linalg.norm(pr[0] - p[0]) < 1e-6 * e0
    np.testing.assert_array_equal(p[1], [100.0, 0.0, 0.0])  # no anchor, no neighbour: at rest


# ----------------------------------------------------------------------------------------------
# Verlet list
# ----------------------------------------------------------------------------------------------


def _check_exact(v: VerletList, p: np.ndarray, q: np.ndarray) -> None:
    """The candidates of ``v``, filtered with the true distance, are exactly the radius graph."""
    allp = np.concatenate([p, q])
    pairs = _pairs_from_csr(*v.candidates(p, q))
    d = allp[pairs[:, 0]] - allp[pairs[:, 1]]
    within = d[:, 0] * d[:, 0] + d[:, 1] * d[:, 1] + d[:, 2] * d[:, 2] <= v.radius**2
    np.testing.assert_array_equal(pairs[within], _kdtree_pairs(allp, v.radius))


def test_verlet_list_is_exact_along_a_random_trajectory():
    rng = np.random.default_rng(21)
    p = _cloud(1000, 21)
    q = _cloud(30, 22)
    pr = p + rng.normal(0.0, 0.5, p.shape)
    v = VerletList(1.0, skin=0.3)
    reused = 0
    for step in range(50):
        before = v.rebuilds
        _check_exact(v, p, q)
        u, deg, _ = v.control(p, pr, q, 1.0, 1.0)
        u_ref, deg_ref, _ = _dense_control(p, pr, q, 1.0, 1.0, np.ones(len(p)))
        np.testing.assert_allclose(u, u_ref, rtol=1e-12, atol=1e-12)
        np.testing.assert_array_equal(deg, deg_ref)
        reused += v.rebuilds == before
        scale = 0.004 if step % 10 else 0.08  # mostly small moves, sometimes large ones
        p = p + rng.normal(0.0, scale, p.shape)
        q = q + rng.normal(0.0, scale, q.shape)
    assert 5 <= v.rebuilds <= 45 and reused >= 5  # both branches exercised


def test_rigid_translation_does_not_rebuild_but_relative_motion_does():
    p = _cloud(1000, 31)
    q = _cloud(20, 32)
    v = VerletList(1.0, skin=0.3)
    _check_exact(v, p, q)
    assert v.rebuilds == 1
    shift = np.array([1234.5, -987.25, 4321.0])  # far larger than the skin
    p2, q2 = p + shift, q + shift
    assert not v.needs_rebuild(p2, q2)
    _check_exact(v, p2, q2)
    assert v.rebuilds == 1
    # one drone moving by more than skin / 2 relative to the rest must trigger a rebuild
    p3 = p2.copy()
    p3[17] += [0.2, 0.0, 0.0]
    assert v.needs_rebuild(p3, q2)
    _check_exact(v, p3, q2)
    assert v.rebuilds == 2
    # a target moving counts as well
    q4 = q2.copy()
    q4[3] += [0.0, 0.0, 0.2]
    assert v.needs_rebuild(p3, q4)
    # a just-sub-threshold relative move is reused
    p5 = p3.copy()
    p5[5] += [0.1, 0.0, 0.0]  # 2 * max |dp - mean| ~= 0.2 < 0.3
    assert not v.needs_rebuild(p5, q2)


def test_verlet_list_keeps_a_pair_that_closes_in_by_almost_the_full_skin():
    r, skin = 1.0, 0.4
    none = np.empty((0, 3))
    p = np.array([[0.0, 0.0, 0.0], [r + skin - 1e-6, 0.0, 0.0], [50.0, 0.0, 0.0]])
    v = VerletList(r, skin)
    v.candidates(p, none)
    delta = skin / 2 - 1e-7  # mean displacement 0, so 2 max|dp - mean| = 2 delta < skin
    moved = p + np.array([[delta, 0.0, 0.0], [-delta, 0.0, 0.0], [0.0, 0.0, 0.0]])
    assert not v.needs_rebuild(moved, none)
    assert moved[1, 0] - moved[0, 0] <= r  # now an edge, found without a rebuild
    _, deg, _ = v.control(moved, moved, none, 1.0, 0.0)
    assert v.rebuilds == 1 and deg.tolist() == [1, 1, 0]
    # one more step of the same size crosses the threshold
    assert v.needs_rebuild(moved + np.array([[1e-3, 0, 0], [0, 0, 0], [0, 0, 0]]), none)


def test_verlet_list_rebuilds_when_node_counts_change():
    p = _cloud(200, 41)
    v = VerletList(1.0)
    v.candidates(p, np.empty((0, 3)))
    v.candidates(p, np.empty((0, 3)))
    assert v.rebuilds == 1
    v.candidates(p, p[:3] + 0.1)
    assert v.rebuilds == 2
    v.candidates(p[:150], p[:3] + 0.1)
    assert v.rebuilds == 3
    _check_exact(v, p[:150], p[:3] + 0.1)


def test_verlet_list_validation_and_defaults():
    v = VerletList(2.0)
    assert v.skin == pytest.approx(0.6) and v.cutoff == pytest.approx(2.6)
    assert v.rebuilds == 0 and v.last_build_positions is None
    for bad in (0.0, -1.0, np.nan, np.inf):
        with pytest.raises(ValueError):
            VerletList(bad)
    for bad in (-0.1, np.nan):
        with pytest.raises(ValueError):
            VerletList(1.0, bad)
    v0 = VerletList(1.0, skin=0.0)  # zero skin: exact, rebuilds at every call
    p = _cloud(100, 42)
    v0.candidates(p, np.empty((0, 3)))
    v0.candidates(p, np.empty((0, 3)))
    assert v0.rebuilds == 2
    v.candidates(p, np.empty((0, 3)))
    np.testing.assert_array_equal(v.last_build_positions, p)


def test_adaptive_skin_is_exact_and_follows_the_motion():
    rng = np.random.default_rng(51)
    p = _cloud(1200, 51)
    q = _cloud(10, 52)
    v = VerletList(1.0, skin=0.4, adaptive=True)
    skins = []
    for step in range(40):
        _check_exact(v, p, q)
        skins.append(v.skin)
        fast = step < 20  # fast relative motion first, then a slow drift
        p = p + rng.normal(0.0, 0.3 if fast else 0.002, p.shape)
        q = q + rng.normal(0.0, 0.3 if fast else 0.002, q.shape)
    assert all(0.0 <= s <= 0.4 for s in skins)
    assert min(skins[5:20]) == 0.0  # a skin that is used up in one step is dropped
    assert skins[-1] > 0.0  # and comes back when the swarm slows down
    with pytest.raises(ValueError):
        VerletList(1.0, adaptive=True, cost_model=(1.0, 2.0, -1.0, 1.0))

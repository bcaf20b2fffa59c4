"""Decision 037's speed-ups give exactly the numbers of the code they replace."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from uavgent.inner.reanchoring import diverged_sets, local_reassignment, set_spread
from uavgent.inner.references import AnchoredReferences
from uavgent.inner.world import StepInfo, edge_signature
from uavgent.run.mission import Mission, _reference_frames
from uavgent.run.scenario import load_scenario


def _former_anchor_positions(refs: AnchoredReferences, q: np.ndarray) -> np.ndarray:
    """The former :meth:`AnchoredReferences.anchor_positions`: one ``mean`` per set."""
    q = np.asarray(q, dtype=float)
    out = np.array(refs.world_points, dtype=float, copy=True)
    if refs.anchor_sets:
        centroids = np.stack([q[list(s)].mean(axis=0) for s in refs.anchor_sets])
        rows = np.flatnonzero(~refs.world_anchored)
        out[rows] = centroids[np.asarray(refs.anchor_index)[rows]]
    return out


@st.composite
def _refs_and_targets(draw):
    nb = draw(st.integers(1, 7))
    na = draw(st.integers(1, 12))
    d = draw(st.integers(1, 3))
    n_sets = draw(st.integers(0, 5))
    sets = tuple(
        tuple(draw(st.lists(st.integers(0, nb - 1), min_size=1, max_size=6))) for _ in range(n_sets)
    )
    idx = np.array(draw(st.lists(st.integers(-1, n_sets - 1), min_size=na, max_size=na)))
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    scale = 10.0 ** draw(st.integers(-4, 6))
    off = rng.normal(size=(na, d)) * scale
    wp = rng.normal(size=(na, d)) * 100.0
    frames = rng.normal(size=(draw(st.integers(1, 4)), nb, d)) * scale
    special = draw(st.sampled_from(["none", "negzero", "nan", "inf", "equal"]))
    if special == "negzero":
        frames[0] = -0.0
        off[0] = -0.0
    elif special == "nan":
        frames[0, 0, 0] = np.nan
    elif special == "inf":
        frames[-1, -1, -1] = np.inf
    elif special == "equal":
        frames[:] = frames[0, 0]
    return AnchoredReferences(off, idx, wp, sets), frames


def _same(a: np.ndarray, b: np.ndarray) -> bool:
    return a.shape == b.shape and a.dtype == b.dtype and a.tobytes() == b.tobytes()


@settings(max_examples=400, deadline=None)
@given(_refs_and_targets())
def test_anchor_positions_are_the_former_means_bit_for_bit(case):
    refs, frames = case
    for q in frames:
        former = _former_anchor_positions(refs, q)
        assert _same(refs.anchor_positions(q), former)
        assert _same(refs.positions(q), former + refs.offsets)
        v = former.copy()
        v[refs.world_anchored] = 0.0
        assert _same(refs.velocities(q), v)
    over = refs.positions_over(frames)
    assert _same(over, np.stack([refs.positions(q) for q in frames]))


def test_positions_refuse_missing_targets_and_bad_frames():
    refs = AnchoredReferences.tracking(np.zeros((2, 3)), np.array([0, 1]), ((0,), (1, 3)))
    with pytest.raises(ValueError, match=r"anchor set \(1, 3\) names a target"):
        refs.positions(np.zeros((2, 3)))
    with pytest.raises(ValueError, match=r"\(F, Nb, d\)"):
        refs.positions_over(np.zeros((4, 3)))
    neg = AnchoredReferences.tracking(np.zeros((1, 3)), np.array([0]), ((-1,),))
    with pytest.raises(ValueError, match="does not exist"):
        neg.positions(np.zeros((2, 3)))


def test_reference_frames_group_by_references_object():
    a = AnchoredReferences.tracking(np.ones((2, 3)), np.array([0, 0]), ((0, 1),))
    b = AnchoredReferences.world(np.arange(6.0).reshape(2, 3))
    rng = np.random.default_rng(5)
    qs = [rng.normal(size=(2, 3)) for _ in range(6)]
    seq = [a, a, b, b, a, b]
    out = _reference_frames(seq, qs)
    assert _same(out, np.stack([r.positions(q) for r, q in zip(seq, qs, strict=True)]))


def _former_diverged(sets, q, threshold):
    return [k for k, s in enumerate(sets) if len(s) > 1 and set_spread(q, s) > threshold]


@settings(max_examples=300, deadline=None)
@given(
    nb=st.integers(1, 6),
    seed=st.integers(0, 2**32 - 1),
    data=st.data(),
)
def test_diverged_sets_equal_the_per_set_spreads(nb, seed, data):
    rng = np.random.default_rng(seed)
    q = rng.normal(size=(nb, 3)) * 30.0
    if data.draw(st.booleans()):
        q[rng.integers(nb), rng.integers(2)] = np.nan
    sets = tuple(
        tuple(data.draw(st.lists(st.integers(-nb, nb - 1), min_size=1, max_size=4)))
        for _ in range(data.draw(st.integers(0, 5)))
    )
    threshold = data.draw(st.sampled_from([0.0, 10.0, 40.0, float(set_spread(q, (0,)))]))
    assert diverged_sets(sets, q, threshold) == _former_diverged(sets, q, threshold)
    with pytest.raises(IndexError):
        diverged_sets(((0, nb),), q, 0.0)


def test_local_reassignment_moves_only_the_drones_of_diverged_sets():
    q = np.array([[0.0, 0.0, 0.0], [60.0, 0.0, 0.0], [5.0, 5.0, 0.0]])
    refs = AnchoredReferences.tracking(np.zeros((4, 3)), np.array([0, 0, 1, -1]), ((0, 1), (2,)))
    p = np.array([[1.0, 0, 0], [59.0, 0, 0], [5.0, 5, 0], [0.0, 0, 0]])
    new, moves = local_reassignment(refs, p, q, 10.0, 25.0, 6.0)
    assert [(d, s, g) for d, s, g in moves] == [(0, (0, 1), 0), (1, (0, 1), 1)]
    assert new.anchor_sets == ((0, 1), (2,), (0,), (1,))
    assert new.anchor_index.tolist() == [2, 3, 1, -1]
    same, none = local_reassignment(refs, p, q, 10.0, 100.0, 6.0)
    assert same is refs and none == []


def test_step_info_of_is_the_dataclass():
    from dataclasses import fields

    values = (2, 3.5, 4, 0, 1, 0.25, 3, 0.1, 0.2, (0.025, 0.025), 77, True)
    a, b = StepInfo._of(*values), StepInfo(*values)
    assert a == b and hash(a) == hash(b) and repr(a) == repr(b)
    assert list(a.__dict__) == [f.name for f in fields(StepInfo)]  # every field, in order
    with pytest.raises(AttributeError):
        a.substeps = 3  # still frozen


def test_graph_signature_is_the_edge_signature_at_every_step():
    """The compiled step's cached signature equals a fresh ``edge_signature`` of the first
    sub-step's graph, step after step (kept graphs, changed graphs, new references)."""
    m = Mission(load_scenario("police-chase-1"))
    loop, sup = m.loop, m.supervisor
    state = m.initial_state()
    seen = set()
    for k in range(300):
        if k == 5:
            m.command(state, m.scenario.commands[0].text)
        sup.between_checks(state)
        g = loop.graph(state, sup.refs)
        state = loop.step(state, sup.refs)
        if loop.fast_path_reason(state) is None:
            assert loop.last_info.graph_signature == edge_signature(g)
            seen.add(loop.last_info.graph_signature)
    assert len(seen) > 1  # the graph changed along the way


def _former_fold(bound, pieces, lam, lam_max, gain):
    """The former :meth:`DiscreteBound.fold`: sizes checked first, then folded one by one."""
    from uavgent.theory.bounds import DiscreteBound, _contraction_rates, _numpy_sum

    p, s, tau, steps, elapsed = bound.decay, bound.forcing, bound.hold, bound.steps, bound.elapsed
    for sizes, continues in pieces:
        for hi in sizes:
            if not (np.isfinite(hi) and hi >= 0):
                raise ValueError("bad")
        for i, hi in enumerate(sizes):
            if i == 0 and continues and tau > 0:
                tau += hi
                continue
            if tau > 0:
                rate, top = _contraction_rates(lam, lam_max, gain)
                r = max(abs(1.0 - tau * rate), abs(1.0 - tau * top))
                p, s = p * r, r * s + tau
            tau, steps = hi, steps + 1
        elapsed = elapsed + _numpy_sum(sizes)
    return DiscreteBound(p, s, tau, elapsed, steps)


_hold = st.sampled_from([0.05, 0.05 / 3, 0.025, 0.0, -0.0, 0.0123456789, 1e-9])


@settings(max_examples=300, deadline=None)
@given(
    pieces=st.lists(
        st.tuples(st.lists(_hold, min_size=0, max_size=11), st.booleans()), max_size=25
    ),
    start=st.tuples(st.floats(0, 1), st.floats(0, 1), _hold, st.sampled_from([0.0, -0.0, 2.5])),
    lam=st.floats(0.01, 2.0),
    spread=st.floats(1.0, 10.0),
    gain=st.floats(0.1, 3.0),
)
def test_fold_is_the_former_fold_bit_for_bit(pieces, start, lam, spread, gain):
    from uavgent.theory.bounds import DiscreteBound

    b0 = DiscreteBound(start[0], start[1], abs(start[2]), start[3], 3)
    new = b0.fold(pieces, lam, lam * spread, gain)
    old = _former_fold(b0, pieces, lam, lam * spread, gain)
    got = (new.decay, new.forcing, new.hold, new.elapsed, new.steps)
    want = (old.decay, old.forcing, old.hold, old.elapsed, old.steps)
    assert np.array(got[:4]).tobytes() == np.array(want[:4]).tobytes() and got[4] == want[4]
    with pytest.raises(ValueError, match="finite number"):
        b0.fold([([0.05, float("nan")], False)], lam, lam * spread, gain)


def _former_rows(table, closed, gain, modes):
    """The former ``ModalForcing._rows``: the whole table times each new hold's ``ρ``."""
    old = table.shape[0]
    holds = np.asarray(closed)
    out = np.empty((old + holds.size, modes.size))
    out[:old] = table
    out[old:] = holds[:, None]
    rho = np.abs(1.0 - gain * holds[:, None] * modes)
    for j in range(holds.size):
        out[: old + j] *= rho[j]
    return out


@settings(max_examples=200, deadline=None)
@given(
    runs=st.lists(st.tuples(_hold, st.integers(1, 40)), min_size=1, max_size=6),
    flushes=st.integers(1, 3),
    n_modes=st.integers(1, 30),
    seed=st.integers(0, 2**32 - 1),
    gain=st.floats(0.1, 3.0),
)
def test_modal_rows_are_the_former_rows_bit_for_bit(runs, flushes, n_modes, seed, gain):
    from uavgent.theory.bounds import ModalForcing

    modes = np.random.default_rng(seed).uniform(1e-3, 20.0, n_modes)
    holds = [abs(h) for h, k in runs for _ in range(k)]
    mf = ModalForcing(modes, gain)
    table = np.zeros((0, n_modes))
    cuts = np.linspace(0, len(holds), flushes + 1).astype(int)
    for a, b in itertools.pairwise(cuts):
        mf.add_many([(holds[a:b], False)])
        closed = list(mf._closed)
        got = mf._rows()
        table = _former_rows(table, closed, gain, modes) if closed else table
        assert got.tobytes() == table.tobytes()


def _tree_graph(p, q, r, anchored):
    """The KD-tree form of :func:`uavgent.inner.graph.radius_graph` (the former only path)."""
    from scipy.spatial import cKDTree

    from uavgent.inner.graph import RadiusGraph

    na, nb = p.shape[0], q.shape[0]
    parts = []
    tree = cKDTree(p) if na >= 2 or (na and nb) else None
    if na >= 2:
        parts.append(tree.query_pairs(r, output_type="ndarray").astype(np.int64))
    if na and nb:
        dt = tree.sparse_distance_matrix(cKDTree(q), r, output_type="ndarray")
        parts.append(np.column_stack([dt["i"], na + dt["j"]]).astype(np.int64))
    edges = np.vstack(parts) if parts else np.zeros((0, 2), dtype=np.int64)
    edges = edges.reshape(-1, 2)
    if edges.size:
        edges = edges[np.lexsort((edges[:, 1], edges[:, 0]))]
    return RadiusGraph(na, nb, edges, anchored, float(r))


@settings(max_examples=400, deadline=None)
@given(
    na=st.integers(1, 40),
    nb=st.integers(0, 5),
    d=st.integers(1, 3),
    seed=st.integers(0, 2**32 - 1),
    layout=st.sampled_from(["random", "lattice", "on_radius", "coincident", "far"]),
    r=st.sampled_from([0.3, 1.0, 5.0, 20.0, 7.123456789]),
)
def test_all_pairs_radius_graph_is_the_kd_tree_graph(na, nb, d, seed, layout, r):
    from uavgent.inner.graph import radius_graph

    rng = np.random.default_rng(seed)
    p = rng.uniform(-1, 1, (na, d)) * r * 2
    q = rng.uniform(-1, 1, (nb, d)) * r * 2
    if layout == "lattice":
        p, q = np.round(p / r * 2) * r / 2, np.round(q / r * 2) * r / 2
    elif layout == "on_radius" and na > 1:  # distances exactly r: the tree decides
        p[1] = p[0]
        p[1, 0] += r
        if nb:
            q[0] = p[0]
            q[0, -1] -= r
    elif layout == "coincident" and na > 2:
        p[2] = p[0]
    elif layout == "far":
        p = p * 1e5 + 1e6
    anchored = rng.integers(0, 2, na).astype(bool)
    g = radius_graph(p, q, r, anchored)
    want = _tree_graph(p, q, r, anchored)
    assert g.edges.dtype == want.edges.dtype and g.edges.shape == want.edges.shape
    assert np.array_equal(g.edges, want.edges)
    assert np.array_equal(g.all_edges(), want.all_edges())


@settings(max_examples=200, deadline=None)
@given(na=st.integers(1, 30), seed=st.integers(0, 2**32 - 1), r=st.floats(3.0, 30.0))
def test_small_gram_and_spectra_are_the_sparse_ones(na, seed, r):
    import scipy.sparse as sp

    from uavgent.inner.graph import drone_incidence, radius_graph
    from uavgent.theory import bounds

    rng = np.random.default_rng(seed)
    p = rng.uniform(0, 40, (na, 3))
    q = rng.uniform(0, 40, (rng.integers(0, 4), 3))
    g = radius_graph(p, q, r, rng.integers(0, 2, na).astype(bool))
    if g.n_edges == 0:
        return
    ea = sp.csc_matrix(drone_incidence(g), dtype=float)
    for rows in (True, False):
        sparse = ((ea @ ea.T) if rows else (ea.T @ ea)).toarray()
        assert bounds._gram(ea, rows).tobytes() == sparse.tobytes()
    weighted = ea.multiply(1.0 / np.sqrt(np.arange(1, ea.shape[1] + 1))).tocsc()
    assert bounds._gram(weighted, True).tobytes() == (weighted @ weighted.T).toarray().tobytes()
    # the structure's components are SciPy's
    from scipy.sparse.csgraph import connected_components

    labels, _ = bounds._incidence_structure(ea)
    ea.sort_indices()
    nnz = np.diff(ea.indptr)
    two = np.flatnonzero(nnz == 2)
    r0, r1 = ea.indices[ea.indptr[two]], ea.indices[ea.indptr[two] + 1]
    adj = sp.coo_matrix((np.ones(two.size), (r0, r1)), shape=(na, na))
    assert np.array_equal(labels, connected_components(adj, directed=False)[1])


def test_uniform_bound_cache_is_the_fold():
    from uavgent.theory.bounds import DiscreteBound
    from uavgent.theory.monitor import _uniform_bound

    for n, h, lam, top, gain in [(80, 0.05, 0.3, 4.0, 1.0), (240, 0.05 / 3, 0.01, 9.5, 2.0)]:
        want = DiscreteBound().then(np.full(n, h), lam, top, gain)
        assert _uniform_bound(n, h, lam, top, gain) == want
        assert _uniform_bound(n, h, lam, top, gain) == want  # from the cache
    with pytest.raises(ValueError):
        _uniform_bound(10, 0.1, 2.0, 1.0, 1.0)  # lam_max < lam, as then() refuses


@settings(max_examples=200, deadline=None)
@given(
    na=st.integers(1, 30),
    nb=st.integers(0, 4),
    seed=st.integers(0, 2**32 - 1),
    r=st.floats(2.0, 40.0),
)
def test_small_spectra_are_the_three_calls(na, nb, seed, r):
    from uavgent.inner.graph import drone_incidence, radius_graph
    from uavgent.theory import bounds

    rng = np.random.default_rng(seed)
    p = rng.uniform(0, 40, (na, 3))
    g = radius_graph(p, rng.uniform(0, 40, (nb, 3)), r, rng.integers(0, 2, na).astype(bool))
    ea = drone_incidence(g).tocsr()
    got = bounds.small_spectra(ea)
    if ea.count_nonzero() == 0:
        assert got is None
        return
    assert got is not None
    lam, norm, modes = got
    assert lam == bounds.lambda_k(ea) and norm == bounds.spectral_norm(ea)
    assert modes.tobytes() == bounds.positive_modes(ea).tobytes()


def test_small_spectra_decline_what_takes_another_path():
    import scipy.sparse as sp

    from uavgent.theory import bounds

    weighted = sp.csr_matrix(np.array([[0.5, -0.5, 0.0], [0.0, 0.5, 1.0]]))
    assert bounds.small_spectra(weighted) is None  # not integer: the sparse products
    big = sp.csr_matrix(np.eye(300))  # 90 000 entries dense
    assert bounds.small_spectra(big) is None
    assert bounds.small_spectra(np.eye(3)) is None  # dense input: the calls
    assert bounds.small_spectra(sp.csr_matrix((3, 4))) is None  # no entry: lambda_k raises


@settings(max_examples=300, deadline=None)
@given(
    na=st.integers(1, 12),
    m=st.integers(0, 30),
    seed=st.integers(0, 2**32 - 1),
    kind=st.integers(0, 3),
)
def test_dense_incidence_structure_is_the_sparse_one(na, m, seed, kind):
    import scipy.sparse as sp

    from uavgent.theory import bounds

    rng = np.random.default_rng(seed)
    d = np.zeros((na, m))
    for c in range(m):
        rows = rng.choice(
            na, size=min(na, int(rng.integers(1, 3 if kind < 3 else 4))), replace=False
        )
        if rows.size == 2:
            w = float(rng.choice([1.0, 0.5, 2.0]))
            d[rows[0], c], d[rows[1], c] = w, -w if kind != 1 else -w * 1.5  # kind 1: no cancel
        else:
            d[rows, c] = rng.choice([1.0, -1.0], rows.size)
    if kind == 2 and m:
        d[0, 0] = 0.0  # a column emptied: a stored zero counts for neither
    r, c = np.nonzero(d)
    data = d[r, c]
    if kind == 2 and m:  # a stored zero at (0, 0)
        r, c, data = np.append(r, 0), np.append(c, 0), np.append(data, 0.0)
    sparse = sp.coo_matrix((data, (r, c)), shape=d.shape).tocsc()
    want = bounds._incidence_structure(sparse)
    got = bounds._dense_incidence_structure(d)
    if want is None:
        assert got is None
    else:
        assert got is not None
        assert np.array_equal(got[0], want[0]) and got[0].dtype == want[0].dtype
        assert np.array_equal(got[1], want[1])


def _former_add_many(mf, pieces):
    """The former ``ModalForcing.add_many`` (the attributes updated size by size)."""
    for sizes, continues in pieces:
        for i, hi in enumerate(sizes):
            if not (np.isfinite(hi) and hi >= 0):
                raise ValueError("bad")
            if i == 0 and continues and mf._hold > 0:
                mf._hold += hi
                continue
            if mf._hold > 0:
                mf._closed.append(mf._hold)
            mf._hold = hi


@settings(max_examples=300, deadline=None)
@given(
    batches=st.lists(
        st.lists(
            st.tuples(
                st.lists(st.sampled_from([0.05, 0.0, 0.02, 0.01, float("nan")]), max_size=4),
                st.booleans(),
            ),
            max_size=6,
        ),
        min_size=1,
        max_size=4,
    )
)
def test_add_many_is_the_former_fold_of_holds(batches):
    from uavgent.theory.bounds import ModalForcing

    new, old = ModalForcing(np.array([0.5, 2.0]), 1.0), ModalForcing(np.array([0.5, 2.0]), 1.0)
    for pieces in batches:
        raised = []
        for mf, fn in ((new, ModalForcing.add_many), (old, _former_add_many)):
            try:
                fn(mf, pieces)
                raised.append(False)
            except ValueError:
                raised.append(True)
        assert raised[0] == raised[1]
        assert new._hold == old._hold and new._closed == old._closed


@settings(max_examples=300, deadline=None)
@given(
    n=st.integers(1, 8),
    seed=st.integers(0, 2**32 - 1),
    repeat=st.booleans(),
    special=st.sampled_from(["none", "nan", "inf"]),
)
def test_kernel_interpolation_is_np_interp(n, seed, repeat, special):
    from uavgent.inner.fast.step import _interp3

    rng = np.random.default_rng(seed)
    kt = np.sort(rng.uniform(0, 50, n))
    if repeat and n > 2:
        kt[1] = kt[2]  # a repeated knot time
    kp = rng.normal(size=(n, 3)) * 100
    if special == "nan":
        kp[rng.integers(n), rng.integers(3)] = np.nan
    elif special == "inf":
        kp[rng.integers(n), rng.integers(3)] = np.inf
    xs = np.concatenate([kt, rng.uniform(-5, 55, 12), [kt[0] - 1.0, kt[-1] + 1.0]])
    out = np.zeros((1, 3))
    for x in xs:
        _interp3(float(x), kt, kp, 0, n, out, 0)
        want = np.array([np.interp(x, kt, kp[:, a]) for a in range(3)])
        assert out[0].tobytes() == want.tobytes()

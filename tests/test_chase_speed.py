"""Decision 036: the cheaper check-time routines give exactly what the SciPy forms gave."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest
import scipy.sparse as sp
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.sparse.csgraph import connected_components as scipy_cc
from scipy.spatial import cKDTree

from uavgent.inner import graph as G
from uavgent.middle import plans
from uavgent.theory.monitor import BoundMonitor

SETTINGS = settings(max_examples=150, deadline=None)


@st.composite
def edge_lists(draw, max_nodes: int = 40):
    n = draw(st.integers(1, max_nodes))
    m = draw(st.integers(0, 3 * n))
    i = draw(st.lists(st.integers(0, n - 1), min_size=m, max_size=m))
    j = draw(st.lists(st.integers(0, n - 1), min_size=m, max_size=m))
    return n, i, j


@SETTINGS
@given(edge_lists())
def test_edge_components_equals_scipy(case):
    n, i, j = case
    adj = sp.coo_matrix((np.ones(len(i)), (i, j)), shape=(n, n))
    want_n, want = scipy_cc(adj, directed=False)
    got_n, got = G.edge_components(n, i, j)
    assert got_n == want_n
    assert got.dtype == want.dtype
    np.testing.assert_array_equal(got, want)


@SETTINGS
@given(st.integers(1, 30), st.floats(0.0, 1.0), st.booleans(), st.integers(0, 2**32 - 1))
def test_dense_components_equals_scipy(n, density, symmetric, seed):
    rng = np.random.default_rng(seed)
    adj = rng.random((n, n)) < density
    if symmetric:
        adj = adj | adj.T
    for a in (adj, adj.astype(np.int64)):
        want_n, want = scipy_cc(a, directed=False)
        got_n, got = G.dense_components(a)
        assert got_n == want_n
        np.testing.assert_array_equal(got, want)


def test_dense_components_float_and_large_take_scipy():
    a = np.array([[0.0, np.nan, 1.0], [np.nan, 0.0, 0.0], [1.0, 0.0, 0.0]])
    np.testing.assert_array_equal(G.dense_components(a)[1], scipy_cc(a, directed=False)[1])
    big = np.eye(G.SMALL_COMPONENTS_NODES + 3, dtype=bool)
    assert G.dense_components(big)[0] == G.SMALL_COMPONENTS_NODES + 3


def test_component_errors_are_one_line():
    with pytest.raises(ValueError, match="outside"):
        G.edge_components(3, [0, 3], [1, 1])
    with pytest.raises(ValueError, match="outside"):
        G.edge_components(3, [-1], [1])
    with pytest.raises(ValueError, match="end points"):
        G.edge_components(3, [0], [])
    with pytest.raises(ValueError, match="square"):
        G.dense_components(np.zeros((2, 3), dtype=bool))


@st.composite
def swarms(draw):
    seed = draw(st.integers(0, 2**32 - 1))
    rng = np.random.default_rng(seed)
    na = draw(st.integers(0, 30))
    nb = draw(st.integers(0, 4))
    spread = draw(st.floats(1.0, 60.0))
    p = rng.uniform(-spread, spread, (na, 3))
    q = rng.uniform(-spread, spread, (nb, 3))
    if na and draw(st.booleans()):  # exact-radius ties and coincident drones
        p[rng.integers(0, na)] = p[0]
    anchored = rng.random(na) < draw(st.floats(0.0, 1.0))
    radius = draw(st.floats(0.5, 30.0))
    return p, q, anchored, radius


def _old_radius_graph(p, q, radius, anchored):
    """radius_graph before decision 036 (a second KD-tree of the drones for the targets)."""
    na, nb = p.shape[0], q.shape[0]
    parts = []
    if na >= 2:
        parts.append(cKDTree(p).query_pairs(radius, output_type="ndarray").astype(np.int64))
    if na and nb:
        dt = cKDTree(p).sparse_distance_matrix(cKDTree(q), radius, output_type="ndarray")
        parts.append(np.column_stack([dt["i"], na + dt["j"]]).astype(np.int64))
    edges = np.vstack(parts) if parts else np.zeros((0, 2), dtype=np.int64)
    edges = edges.reshape(-1, 2)
    if edges.size:
        edges = edges[np.lexsort((edges[:, 1], edges[:, 0]))]
    return edges


def _old_all_edges(g):
    drones = np.flatnonzero(g.anchored)
    virtual = g.n_drones + g.n_targets + np.arange(drones.size)
    return np.vstack([g.edges, np.column_stack([drones, virtual])]).astype(np.int64)


def _old_components(g):
    e = _old_all_edges(g)
    n = g.n_nodes
    adj = sp.coo_matrix((np.ones(e.shape[0]), (e[:, 0], e[:, 1])), shape=(n, n))
    return scipy_cc(adj, directed=False)


@SETTINGS
@given(swarms())
def test_graph_routines_equal_former_forms(case):
    p, q, anchored, radius = case
    g = G.radius_graph(p, q, radius, anchored)
    want = _old_radius_graph(p, q, radius, anchored)
    assert g.edges.dtype == want.dtype
    np.testing.assert_array_equal(g.edges, want)
    e = g.all_edges()
    np.testing.assert_array_equal(e, _old_all_edges(g))
    assert e.dtype == np.int64
    e[...] = -7  # a copy: the graph is not changed through it
    np.testing.assert_array_equal(g.all_edges(), _old_all_edges(g))
    want_n, want_lab = _old_components(g)
    got_n, got_lab = G.connected_components(g)
    assert got_n == want_n
    np.testing.assert_array_equal(got_lab, want_lab)
    na = g.n_drones
    old_anchored = np.isin(want_lab[:na], np.unique(want_lab[na:]))
    got = G.is_anchored(g)
    assert got.dtype == old_anchored.dtype and got.shape == old_anchored.shape
    np.testing.assert_array_equal(got, old_anchored)


def _former_cluster_targets(target_positions, previous, candidates, split, merge):
    """``plans.cluster_targets`` before decision 036 (pdist, np.linalg.norm, SciPy)."""
    from scipy.spatial.distance import pdist, squareform

    def components(points, threshold):
        if points.shape[0] == 1:
            return np.zeros(1, dtype=np.int64)
        adj = squareform(pdist(points[:, :2])) <= threshold
        return scipy_cc(adj, directed=False)[1]

    cand = [int(c) for c in candidates]
    if not cand:
        return ()
    prev = [tuple(c for c in s if c in cand) for s in previous]
    prev = [s for s in prev if s]
    seen = {c for s in prev for c in s}
    prev += [(c,) for c in cand if c not in seen]
    if not previous:
        prev = [tuple(cand)]
    pieces = []
    for s in prev:
        lab = components(target_positions[list(s)], split)
        for k in np.unique(lab):
            pieces.append(tuple(int(s[i]) for i in np.flatnonzero(lab == k)))
    n = len(pieces)
    adj = np.zeros((n, n), dtype=bool)
    for a in range(n):
        for b in range(a + 1, n):
            pa = target_positions[list(pieces[a]), :2]
            pb = target_positions[list(pieces[b]), :2]
            dmin = np.min(np.linalg.norm(pa[:, None] - pb[None], axis=2))
            adj[a, b] = adj[b, a] = dmin <= merge
    lab = scipy_cc(adj, directed=False)[1] if n > 1 else np.zeros(n, dtype=int)
    merged = []
    for k in np.unique(lab):
        merged.append(tuple(sorted(c for i in np.flatnonzero(lab == k) for c in pieces[i])))
    merged.sort(key=lambda s: s[0])
    return tuple(merged)


@settings(max_examples=400, deadline=None)
@given(
    st.integers(0, 2**32 - 1),
    st.integers(1, 8),
    st.floats(0.5, 40.0),
    st.floats(0.0, 30.0),
    st.floats(0.0, 30.0),
    st.booleans(),
    st.sampled_from(["none", "dup", "nan", "inf", "grid"]),
)
def test_cluster_targets_equals_former_form(seed, nb, spread, split, merge, with_previous, odd):
    rng = np.random.default_rng(seed)
    pos = rng.uniform(-spread, spread, (nb, 3))
    if odd == "grid":  # distances exactly at the thresholds
        pos = np.round(pos) * 0.5
        split, merge = round(split) * 0.5, round(merge) * 0.5
    k = int(rng.integers(0, nb))
    if odd == "dup" and nb > 1:
        pos[1] = pos[0]
    elif odd == "nan":
        pos[k, int(rng.integers(0, 2))] = np.nan
    elif odd == "inf":
        pos[k, 0] = np.inf
    cand = tuple(int(c) for c in np.flatnonzero(rng.random(nb) < 0.8))
    previous: tuple[tuple[int, ...], ...] = ()
    if with_previous:
        lab = rng.integers(0, 3, nb)
        groups = (np.flatnonzero(lab == k).tolist() for k in range(3))
        previous = tuple(tuple(s) for s in groups if s)
    got = plans.cluster_targets(pos, previous, cand, split, merge)
    assert got == _former_cluster_targets(pos, previous, cand, split, merge)
    pos32 = pos.astype(np.float32)  # other dtypes keep the numpy forms
    got32 = plans.cluster_targets(pos32, previous, cand, split, merge)
    assert got32 == _former_cluster_targets(pos32, previous, cand, split, merge)


@SETTINGS
@given(swarms(), st.integers(0, 2**32 - 1))
def test_monitor_same_edge_set_equals_set_comparison(case, seed):
    p, q, anchored, radius = case
    rng = np.random.default_rng(seed)
    g0 = G.radius_graph(p, q, radius, anchored)
    iv = SimpleNamespace(ends=g0.all_edges(), edges=BoundMonitor._edge_set(g0))
    moved = p + rng.normal(0.0, rng.choice([0.0, 0.5, 5.0]), p.shape)
    flip = anchored ^ (rng.random(anchored.shape) < 0.2)
    for g in (g0, G.radius_graph(moved, q, radius, anchored), G.radius_graph(p, q, radius, flip)):
        want = BoundMonitor._edge_set(g) == iv.edges
        assert BoundMonitor._same_edge_set(g, iv) is want


def _strip_wall(x):
    if isinstance(x, dict):
        return {k: _strip_wall(v) for k, v in x.items() if "wall" not in k and "latency" not in k}
    if isinstance(x, list):
        return [_strip_wall(v) for v in x]
    return x


def test_rendezvous_asks_the_graph_with_the_references_in_force(monkeypatch):
    """Without a GPS mask the rendezvous test asks the world's graph with the references
    object itself (equal in every field to ``with_gps(None)``): the same run, fewer graphs."""
    from uavgent.inner import world as W
    from uavgent.middle.supervisor import Supervisor
    from uavgent.run.mission import Mission
    from uavgent.run.scenario import load_scenario

    sc = load_scenario("police-chase-1")
    built = [0]
    radius_graph = W.radius_graph

    def counting(*a, **k):
        built[0] += 1
        return radius_graph(*a, **k)

    monkeypatch.setattr(W, "radius_graph", counting)
    new = Mission(sc)
    asked = []
    graph = new.supervisor.graph

    def spy(state, refs):
        sup = new.supervisor
        if refs.gps is None and sup.refs.gps is None:
            asked.append(refs is sup.refs)
        return graph(state, refs)

    new.supervisor.graph = spy
    start = built[0]
    a = new.run()
    n_new = built[0] - start
    assert asked and all(asked)

    original = Supervisor._rendezvous

    def former(self, state):  # decision 035's form: a new references object at every check
        refs = self.refs
        if refs.gps is None:
            self.refs = refs.with_gps(None)  # a new, equal object
        original(self, state)

    monkeypatch.setattr(Supervisor, "_rendezvous", former)
    old = Mission(sc)
    start = built[0]
    b = old.run()
    n_old = built[0] - start
    assert n_new < n_old
    assert _strip_wall(a.metrics) == _strip_wall(b.metrics)
    ea = [(e.t, e.kind, _strip_wall(e.data)) for e in a.events.events]
    eb = [(e.t, e.kind, _strip_wall(e.data)) for e in b.events.events]
    assert ea == eb
    assert np.array_equal(a.drone_positions, b.drone_positions)

"""Tests of the radius-induced graph and its matrices."""

from __future__ import annotations

import networkx as nx
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from uavgent.inner.graph import (
    actuated_edge_laplacian,
    anchored_laplacian,
    connected_components,
    degree_bound,
    drone_incidence,
    gershgorin_bound,
    incidence_matrix,
    is_anchored,
    node_laplacian,
    radius_graph,
    target_incidence,
)


def brute_edges(p, q, r):
    na = p.shape[0]
    out = set()
    for i in range(na):
        for j in range(i + 1, na):
            if np.linalg.norm(p[i] - p[j]) <= r:
                out.add((i, j))
        for b in range(q.shape[0]):
            if np.linalg.norm(p[i] - q[b]) <= r:
                out.add((i, na + b))
    return out


@settings(max_examples=40, deadline=None)
@given(
    na=st.integers(0, 40),
    nb=st.integers(0, 5),
    r=st.floats(0.5, 4.0),
    seed=st.integers(0, 10_000),
    dim=st.sampled_from([2, 3]),
)
def test_radius_graph_matches_brute_force(na, nb, r, seed, dim):
    rng = np.random.default_rng(seed)
    p = rng.uniform(-5, 5, (na, dim))
    q = rng.uniform(-5, 5, (nb, dim))
    g = radius_graph(p, q, r)
    assert {tuple(e) for e in g.edges.tolist()} == brute_edges(p, q, r)


def test_edges_at_exactly_r_are_included():
    # Integer lattice: neighbours at exactly distance 1.0 must be joined for r = 1.
    xs = np.array([[x, y, 0.0] for x in range(4) for y in range(3)])
    g = radius_graph(xs, np.array([[0.0, 0.0, 1.0]]), 1.0)
    drone_edges = [e for e in g.edges.tolist() if e[1] < 12]
    assert len(drone_edges) == 3 * 3 + 4 * 2  # horizontal + vertical lattice edges
    assert [0, 12] in g.edges.tolist()  # the target right above drone 0


def test_incidence_orientation_and_laplacians():
    rng = np.random.default_rng(1)
    p = rng.uniform(0, 6, (15, 3))
    q = rng.uniform(0, 6, (3, 3))
    anchored = np.zeros(15, dtype=bool)
    anchored[[2, 7]] = True
    g = radius_graph(p, q, 2.5, anchored=anchored)
    e = incidence_matrix(g).toarray()
    assert e.shape == (15 + 3 + 2, g.n_edges)
    assert np.allclose(e.sum(axis=0), 0) and np.all(e[:15].max(axis=0) == 1)
    # z = E^T p stacks p_i - p_j for each edge (i, j).
    nodes = np.vstack([p, q, p[[2, 7]] + 100.0])
    z = e.T @ nodes
    ed = g.all_edges()
    assert np.allclose(z, nodes[ed[:, 0]] - nodes[ed[:, 1]])
    # Node Laplacian equals networkx's Laplacian of the same graph.
    gx = nx.Graph()
    gx.add_nodes_from(range(g.n_nodes))
    gx.add_edges_from(ed.tolist())
    lap = nx.laplacian_matrix(gx, nodelist=range(g.n_nodes)).toarray()
    assert np.allclose(node_laplacian(g).toarray(), lap)
    # E_a E_a^T = drone-drone Laplacian + diagonal of target/anchor edges.
    ea = drone_incidence(g).toarray()
    assert np.allclose(anchored_laplacian(g).toarray(), ea @ ea.T)
    # ... which is the drone block of the node Laplacian (degrees count targets/anchors).
    assert np.allclose(anchored_laplacian(g).toarray(), lap[:15, :15])
    assert np.allclose(actuated_edge_laplacian(g).toarray(), ea.T @ ea)
    assert target_incidence(g).shape == (5, g.n_edges)


def test_components_and_anchoring():
    # Two clusters far apart; only the first sees a target.
    p = np.array([[0, 0, 0], [1, 0, 0], [50, 0, 0], [51, 0, 0]], dtype=float)
    q = np.array([[0, 1, 0]], dtype=float)
    g = radius_graph(p, q, 1.5)
    n, labels = connected_components(g)
    assert n == 2 and labels[0] == labels[1] == labels[4] and labels[2] == labels[3]
    assert is_anchored(g).tolist() == [True, True, False, False]
    lam = np.linalg.eigvalsh(anchored_laplacian(g).toarray())
    assert lam.min() == pytest.approx(0.0, abs=1e-12)  # unanchored cluster: singular
    g2 = radius_graph(p, q, 1.5, anchored=np.array([False, False, True, False]))
    assert is_anchored(g2).all()
    assert np.linalg.eigvalsh(anchored_laplacian(g2).toarray()).min() > 1e-6


def test_gershgorin_bounds_the_largest_eigenvalue():
    rng = np.random.default_rng(3)
    for _ in range(10):
        p = rng.uniform(0, 5, (30, 3))
        g = radius_graph(p, rng.uniform(0, 5, (2, 3)), 2.0, anchored=rng.random(30) < 0.3)
        lmax = np.linalg.eigvalsh(anchored_laplacian(g).toarray()).max() if g.n_edges else 0
        assert lmax <= gershgorin_bound(g) + 1e-9
        assert gershgorin_bound(g) == degree_bound(*g.degrees())
    assert degree_bound(np.zeros(0, int), np.zeros(0, int)) == 0.0  # no drones


def test_degrees_match_matrix():
    rng = np.random.default_rng(4)
    p = rng.uniform(0, 5, (25, 3))
    g = radius_graph(p, rng.uniform(0, 5, (3, 3)), 2.0, anchored=rng.random(25) < 0.5)
    degree, drone_degree = g.degrees()
    m = anchored_laplacian(g).toarray()
    assert np.allclose(np.diag(m), degree)
    assert np.allclose(-(m - np.diag(np.diag(m))).sum(axis=1), drone_degree)


def test_bad_input_is_a_clear_error():
    with pytest.raises(ValueError, match="NaN"):
        radius_graph(np.array([[0.0, np.nan, 0.0]]), None, 1.0)
    with pytest.raises(ValueError, match="radius"):
        radius_graph(np.zeros((2, 3)), None, 0.0)
    with pytest.raises(ValueError, match="3-D"):
        radius_graph(np.zeros((2, 3)), np.zeros((1, 2)), 1.0)

"""Tests of the distributed edge-error controller (eq. 5)."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from uavgent.inner.controller import local_control, saturate, swarm_control
from uavgent.inner.graph import anchored_laplacian, radius_graph


@settings(max_examples=30, deadline=None)
@given(seed=st.integers(0, 100_000), gain=st.floats(0.1, 5.0), na=st.integers(1, 30))
def test_local_and_swarm_forms_agree(seed, gain, na):
    rng = np.random.default_rng(seed)
    p = rng.uniform(0, 8, (na, 3))
    pr = p + rng.normal(0, 1.5, (na, 3))
    q = rng.uniform(0, 8, (3, 3))
    anchored = rng.random(na) < 0.3
    g = radius_graph(p, q, 3.0, anchored=anchored)
    u = swarm_control(p, pr, g, gain=gain)
    nodes = np.vstack([p, q])
    node_refs = np.vstack([pr, q])  # p^r_j = p_j for targets
    for i in range(na):
        nbrs = [j for (a, j) in g.edges.tolist() if a == i]
        nbrs += [a for (a, j) in g.edges.tolist() if j == i]
        ui = local_control(
            p[i],
            pr[i],
            nodes[nbrs] - p[i],
            node_refs[nbrs],
            gain=gain,
            anchor_weight=float(anchored[i]),
        )
        assert np.allclose(ui, u[i], atol=1e-10)


def test_swarm_control_is_grounded_laplacian_times_error():
    rng = np.random.default_rng(7)
    p = rng.uniform(0, 6, (20, 3))
    pr = rng.uniform(0, 6, (20, 3))
    g = radius_graph(p, rng.uniform(0, 6, (2, 3)), 2.5, anchored=rng.random(20) < 0.4)
    m = anchored_laplacian(g).toarray()
    assert np.allclose(swarm_control(p, pr, g, gain=2.0), 2.0 * m @ (pr - p))


def test_zero_input_at_reference_and_sign():
    p = np.array([[0.0, 0, 0], [1.0, 0, 0]])
    g = radius_graph(p, np.array([[0.0, 0, -1]]), 1.5)
    assert np.allclose(swarm_control(p, p, g), 0.0)
    # Drone 0 one metre short of its reference in x: it is pushed towards it.
    pr = p + np.array([[1.0, 0, 0], [0, 0, 0]])
    u = swarm_control(p, pr, g)
    assert u[0, 0] > 0 and u[1, 0] < 0  # drone 1 feels the relative error, pulled along


def test_local_control_rejects_mismatched_neighbours():
    import pytest

    with pytest.raises(ValueError, match="neighbour"):
        local_control(np.zeros(3), np.zeros(3), np.zeros((2, 3)), np.zeros((1, 3)))


def test_saturate_clips_norm_only():
    u = np.array([[3.0, 4.0, 0.0], [0.1, 0.0, 0.0]])
    s = saturate(u, 2.0)
    assert np.allclose(np.linalg.norm(s, axis=1), [2.0, 0.1])
    assert np.allclose(s[0] / np.linalg.norm(s[0]), [0.6, 0.8, 0.0])
    assert saturate(u, None) is u

"""Degree-normalised gains (issue 11): ``u_i = k/(1+deg_i) Σ …``, off by default, with its own
``λ_k`` and bound, stable at any density at the control rate."""

from __future__ import annotations

import numpy as np

from uavgent import theory as th
from uavgent.inner.controller import local_control, normalised_degree_bound, swarm_control
from uavgent.inner.graph import radius_graph
from uavgent.inner.references import AnchoredReferences
from uavgent.inner.world import InnerLoop, InnerLoopConfig, WorldState
from uavgent.theory.monitor import BoundMonitor, node_arrays


def test_local_and_swarm_forms_agree():
    rng = np.random.default_rng(4)
    p, pr = rng.uniform(-8, 8, (25, 3)), rng.uniform(-8, 8, (25, 3))
    q = rng.uniform(-8, 8, (3, 3))
    anchored = rng.random(25) < 0.3
    g = radius_graph(p, q, 6.0, anchored)
    u = swarm_control(p, pr, g, gain=1.7, normalise=True)
    u0 = swarm_control(p, pr, g, gain=1.7)
    deg = g.degrees()[0]
    assert np.allclose(u, u0 / (1 + deg)[:, None])
    for i in range(25):
        nbr = [j for a, j in g.edges.tolist() if a == i] + [
            a for a, j in g.edges.tolist() if j == i
        ]
        rel = [(p[j] if j < 25 else q[j - 25]) - p[i] for j in nbr]
        refs = [pr[j] if j < 25 else q[j - 25] for j in nbr]
        ui = local_control(
            p[i],
            pr[i],
            np.array(rel).reshape(-1, 3),
            np.array(refs).reshape(-1, 3),
            gain=1.7,
            anchor_weight=float(anchored[i]),
            normalise=True,
        )
        assert np.allclose(ui, u[i], atol=1e-12)
    assert normalised_degree_bound(*g.degrees()) < 2.0


def test_normalised_spectrum_is_below_two_whatever_the_density():
    side = np.arange(15) * 3.0
    x, y = np.meshgrid(side, side[:14])
    p = np.column_stack([x.ravel(), y.ravel(), np.full(x.size, 20.0)])[:200]
    g = radius_graph(p, np.zeros((0, 3)), 20.0, np.ones(200, dtype=bool))
    plain = th.lambda_max(th.law_incidence(g))
    norm = th.lambda_max(th.law_incidence(g, normalised=True))
    assert plain > 100 and norm < 2.0
    assert 0 < th.lambda_k(th.law_incidence(g, normalised=True)) <= norm


def test_zoh_stable_at_gain_one_on_the_dense_grid_and_bound_holds():
    """The 200-drone dense grid where eq. 5 at 50 Hz diverges for gain 1
    (tests/test_world_zoh.py): normalised, it converges, and the monitor's bound (its own
    λ_k, λ_max) holds at every step."""
    side = np.arange(15) * 3.0
    x, y = np.meshgrid(side, side[:14])
    ref = np.column_stack([x.ravel(), y.ravel(), np.full(x.size, 20.0)])[:200]
    refs = AnchoredReferences.world(ref)
    p0 = ref + np.random.default_rng(0).normal(0.0, 0.05, ref.shape)
    cfg = InnerLoopConfig(
        radius=20.0,
        gain=1.0,
        dt=0.05,
        track_gps=True,
        backend="numpy",
        integrator="zoh",
        control_rate=50.0,
        degree_normalised=True,
    )
    loop = InnerLoop(cfg)
    state = WorldState(0.0, p0, np.zeros((0, 3)))
    g = loop.graph(state, refs)
    mon = BoundMonitor(1.0, 1.0, 0.0, 0.5, step=0.02, normalised=True)
    nodes, nrefs = node_arrays(g, p0, state.target_positions, ref)
    rec = mon.open(0.0, g, nodes, nrefs, 0)
    assert rec["stable_step"] and rec["lambda_max"] < 2.0
    for _ in range(20):
        state = loop.step(state, refs)
        mon.add_step(loop.last_info)
        nodes, nrefs = node_arrays(g, state.drone_positions, state.target_positions, ref)
        assert mon.error_now(nodes, nrefs, 200) <= mon.bound_now() * (1 + 1e-9) + 1e-12
    assert np.linalg.norm(state.drone_positions - ref) < np.linalg.norm(p0 - ref)
    assert InnerLoopConfig().degree_normalised is False  # the paper's law stays the default

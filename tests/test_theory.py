"""Tests for :mod:`uavgent.theory.bounds` (paper §5 and the appendix).

The closed-loop checks integrate the *controller* (eq. controller, written here from the
neighbour sums, independently of the incidence-matrix algebra in ``theory``) with RK4 on a
constant graph, so a wrong ``λ_k``, a sign error in ``edge_error`` or a loose/overtight bound
fails.  Tightness factors quoted in docstrings were measured with the seeds used here.
"""

from __future__ import annotations

import math

import networkx as nx
import numpy as np
import pytest
import scipy.sparse as sp
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from uavgent import theory as th
from uavgent.inner.graph import (
    RadiusGraph,
    anchored_laplacian,
    drone_incidence,
    incidence_matrix,
    is_anchored,
    radius_graph,
)

RTOL = 1e-6  # RK4 (dt = 2 ms, λ_max·dt ≈ 0.03) plus float rounding, relative to the bound
HYP = settings(max_examples=60, deadline=None)


# --------------------------------------------------------------------------------------------
# helpers
# --------------------------------------------------------------------------------------------


def graph_from_edges(n, edges, n_targets=0, anchored=None) -> RadiusGraph:
    an = np.zeros(n, dtype=bool) if anchored is None else np.asarray(anchored, dtype=bool)
    e = np.asarray(sorted(edges), dtype=np.int64).reshape(-1, 2)
    return RadiusGraph(n, n_targets, e, an, 1.0)


def nx_to_graph(g: nx.Graph) -> RadiusGraph:
    g = nx.convert_node_labels_to_integers(g)
    return graph_from_edges(g.number_of_nodes(), [(min(u, v), max(u, v)) for u, v in g.edges])


def dense_lambda_min_pos(m: np.ndarray, tol: float = 1e-9) -> float:
    ev = np.linalg.eigvalsh(m)
    return float(ev[ev > tol * max(ev[-1], 1.0)][0])


def scene(seed, na=24, radius=4.0, n_anch=0):
    """Drones scattered 1-7 m around three targets; graph built from the references."""
    rng = np.random.default_rng(seed)
    tgt = np.array([[0.0, 0.0], [9.0, 0.0], [4.5, 7.5]])
    owner = rng.integers(0, 3, na)
    ang = rng.uniform(0, 2 * np.pi, na)
    rad = rng.uniform(1.0, 7.0, na)
    pra = tgt[owner] + np.column_stack([rad * np.cos(ang), rad * np.sin(ang)])
    anch = np.zeros(na, dtype=bool)
    anch[rng.choice(na, n_anch, replace=False)] = True
    g = radius_graph(pra, tgt, radius, anchored=anch)
    anchors = pra[anch] + rng.normal(0, 0.5, (n_anch, 2))  # world GPS points
    return g, pra, tgt, anchors


def controller(edges, na, k, p, pr):
    """u_i = k Σ_{j∈N_i} ((p_j - p_i) - (p^r_j - p^r_i)), eq. controller (p^r_j = p_j off-drone)."""
    i, j = edges[:, 0], edges[:, 1]
    term = (p[j] - p[i]) - (pr[j] - pr[i])
    u = np.zeros((na, p.shape[1]))
    np.add.at(u, i, term)
    dd = j < na
    np.add.at(u, j[dd], -term[dd])
    return k * u


class Run:
    """RK4 of ṗ_a = u + d_a with targets p_b = p_b0 + v t and references p^r_a0 + v t."""

    def __init__(self, g, pra0, tgt0, anchors, v, gain=1.0):
        self.g, self.pra0, self.tgt0, self.anchors = g, pra0, tgt0, anchors
        self.v, self.k, self.edges = np.asarray(v, dtype=float), gain, g.all_edges()

    def full(self, pa, t):
        return np.vstack([pa, self.tgt0 + self.v * t, self.anchors])

    def full_ref(self, t):
        return np.vstack([self.pra0 + self.v * t, self.tgt0 + self.v * t, self.anchors])

    def integrate(self, pa0, t0, t1, dt, dist):
        """dist(t) -> (Na, d) held constant on each step.  Returns times, (n, Na, d) positions."""
        n = round((t1 - t0) / dt)
        ts = t0 + dt * np.arange(n + 1)
        na = self.g.n_drones

        def f(pa, t, da):
            return controller(self.edges, na, self.k, self.full(pa, t), self.full_ref(t)) + da

        pa, out = pa0.copy(), [pa0.copy()]
        for s in range(n):
            t, da = ts[s], dist(ts[s])
            k1 = f(pa, t, da)
            k2 = f(pa + dt / 2 * k1, t + dt / 2, da)
            k3 = f(pa + dt / 2 * k2, t + dt / 2, da)
            k4 = f(pa + dt * k3, t + dt, da)
            pa = pa + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
            out.append(pa.copy())
        return ts, np.array(out)

    def edge_errors(self, ts, pas):
        return np.array(
            [
                th.edge_error(self.g, self.full(pa, t), self.full_ref(t))
                for t, pa in zip(ts, pas, strict=True)
            ]
        )


def piecewise_disturbance(rng, na, bound_rand, wind, period, t_end, d=2):
    """Random piecewise-constant d_a with stacked norm <= bound_rand, plus constant wind.

    Returns (callable, stacked bound d̄_a, list of pieces)."""
    n = int(np.ceil(t_end / period)) + 1
    pieces = []
    for _ in range(n):
        x = rng.normal(size=(na, d))
        pieces.append(x / np.linalg.norm(x) * bound_rand * rng.uniform(0.3, 1.0))
    wind_stack = np.tile(np.asarray(wind, dtype=float), (na, 1))

    def dist(t):
        return pieces[min(int(t / period + 1e-9), n - 1)] + wind_stack

    return dist, bound_rand + np.linalg.norm(wind_stack), [p + wind_stack for p in pieces]


def slow_mode(g):
    """Unit slowest eigenvector v of E_a E_a^T and its eigenvalue."""
    ev, vec = np.linalg.eigh(anchored_laplacian(g).toarray())
    return vec[:, 0], ev[0]


# --------------------------------------------------------------------------------------------
# λ_k
# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize("n", [2, 5, 13])
@pytest.mark.parametrize(
    ("make", "formula"),
    [
        (nx.path_graph, lambda n: 2 - 2 * math.cos(math.pi / n)),
        (nx.star_graph, lambda n: 1.0 if n > 2 else 2.0),  # star_graph(n-1): n nodes
        (nx.complete_graph, lambda n: float(n)),
    ],
)
def test_lambda_k_drone_only_known_graphs(make, formula, n):
    """Drone-only graphs: E_a = E, λ_k = λ_2 of the node Laplacian (algebraic connectivity)."""
    gx = make(n - 1) if make is nx.star_graph else make(n)
    g = nx_to_graph(gx)
    ea = drone_incidence(g)
    assert np.allclose(ea.toarray(), incidence_matrix(g).toarray())
    lam = th.lambda_k(g)
    assert lam == pytest.approx(formula(n), rel=1e-10)
    assert lam == pytest.approx(
        nx.algebraic_connectivity(gx, method="lanczos", tol=1e-12), rel=1e-7
    )
    d = ea.toarray()
    assert lam == pytest.approx(dense_lambda_min_pos(d.T @ d), rel=1e-10)
    assert lam == pytest.approx(dense_lambda_min_pos(d @ d.T), rel=1e-10)
    assert th.lambda_k(d, dense_max=0) == pytest.approx(lam, rel=1e-9)  # sparse path
    assert th.lambda_node(g) == 0.0  # floating: no target, node-level bound not valid


def test_lambda_k_grounded_cases():
    g = graph_from_edges(1, [(0, 1)], n_targets=1)
    assert th.lambda_k(g) == pytest.approx(1.0)
    assert th.lambda_node(g) == pytest.approx(1.0)
    for n in (3, 8, 40):
        path = [(i, i + 1) for i in range(n - 1)]
        one_end = graph_from_edges(n, [*path, (0, n)], n_targets=1)
        exp1 = 2 - 2 * math.cos(math.pi / (2 * n + 1))
        assert th.lambda_k(one_end) == pytest.approx(exp1, rel=1e-9)
        assert th.lambda_node(one_end) == pytest.approx(exp1, rel=1e-9)
        assert th.lambda_k(one_end, dense_max=0) == pytest.approx(exp1, rel=1e-8)
        an = np.zeros(n, dtype=bool)
        an[[0, n - 1]] = True  # virtual GPS anchors at both ends
        both = graph_from_edges(n, path, anchored=an)
        exp2 = 2 - 2 * math.cos(math.pi / (n + 1))
        assert th.lambda_k(both) == pytest.approx(exp2, rel=1e-9)
        assert th.lambda_k(both, dense_max=0) == pytest.approx(exp2, rel=1e-8)
        # star anchored at the hub through a target: grounded star
        assert th.lambda_k(graph_from_edges(n, [(0, n)], n_targets=1)) == pytest.approx(1.0)


def test_lambda_k_large_sparse_matches_dense():
    """A radius graph with anchored, floating and isolated drones; sparse ARPACK path
    (inverse iteration on grounded blocks) vs dense eigvalsh of both Gram matrices."""
    rng = np.random.default_rng(7)
    p = rng.uniform(0, 40, (700, 2))
    q = rng.uniform(0, 40, (4, 2))
    g = radius_graph(p, q, 2.2, anchored=rng.random(700) < 0.02)
    ea = drone_incidence(g).toarray()
    lam_dense = dense_lambda_min_pos(ea @ ea.T)  # (E_a^T E_a is 2252 x 2252: too slow here)
    assert th.lambda_k(g) == pytest.approx(lam_dense, rel=1e-9)
    assert th.lambda_k(g, dense_max=5) == pytest.approx(lam_dense, rel=1e-8)
    # one big connected floating component (grid) and a big grounded one
    grid = nx_to_graph(nx.grid_2d_graph(30, 30))
    assert th.lambda_k(grid, dense_max=10) == pytest.approx(2 - 2 * math.cos(math.pi / 30))
    an = np.zeros(900, dtype=bool)
    an[0] = True
    grounded = graph_from_edges(900, grid.edges.tolist(), anchored=an)
    lg = anchored_laplacian(grounded).toarray()
    assert th.lambda_k(grounded, dense_max=10) == pytest.approx(np.linalg.eigvalsh(lg)[0], rel=1e-8)


@st.composite
def random_graphs(draw):
    na = draw(st.integers(1, 9))
    nb = draw(st.integers(0, 3))
    pairs = [(i, j) for i in range(na) for j in range(i + 1, na + nb)]
    edges = draw(st.lists(st.sampled_from(pairs), unique=True, max_size=20)) if pairs else []
    anchored = draw(st.lists(st.booleans(), min_size=na, max_size=na))
    assume(edges or any(anchored))
    return graph_from_edges(na, edges, n_targets=nb, anchored=anchored)


@HYP
@given(g=random_graphs(), t=st.floats(0.01, 3.0))
def test_lambda_k_is_the_contraction_rate(g, t):
    """λ_k equals the dense min positive eigenvalue, on both Gram matrices and both code
    paths, and it is exactly the contraction rate of e^{-L_e^a t} on range(E_a^T)
    (eq. semigroup_bound_k): the slowest admissible direction decays like e^{-λ_k t}."""
    ea = drone_incidence(g).toarray()
    lam = th.lambda_k(g)
    assert lam == pytest.approx(dense_lambda_min_pos(ea.T @ ea), rel=1e-8)
    assert lam == pytest.approx(dense_lambda_min_pos(ea @ ea.T), rel=1e-8)
    assert th.lambda_k(sp.csr_matrix(ea), dense_max=0) == pytest.approx(lam, rel=1e-8)
    lea = ea.T @ ea
    ev, vec = np.linalg.eigh(lea)
    prop = vec @ np.diag(np.exp(-ev * t)) @ vec.T
    x = ea.T @ np.linalg.eigh(ea @ ea.T)[1]  # columns span range(E_a^T)
    norms = np.linalg.norm(x, axis=0)
    x = x[:, norms > 1e-9] / norms[norms > 1e-9]
    gains = np.linalg.norm(prop @ x, axis=0)
    assert gains.max() == pytest.approx(math.exp(-lam * t), rel=1e-7)
    assert th.lambda_node(g) == (
        pytest.approx(lam) if np.linalg.eigvalsh(ea @ ea.T)[0] > 1e-9 else 0.0
    )
    assert (th.lambda_node(g) > 0) == bool(np.all(is_anchored(g)))


def test_lambda_k_rejects_empty_and_handles_generic():
    with pytest.raises(ValueError, match="no edges"):
        th.lambda_k(np.zeros((3, 2)))
    with pytest.raises(ValueError, match="no edges"):
        th.lambda_k(graph_from_edges(3, []))
    m = np.array([[1.0, 2.0, 0.5], [0.0, 1.0, 1.0], [1.0, 0.0, 1.0]])  # not incidence-like
    assert th.lambda_k(m) == pytest.approx(np.linalg.eigvalsh(m @ m.T)[0])


# --------------------------------------------------------------------------------------------
# closed-loop ISS on a constant graph (Theorem ISS, node-level bound)
# --------------------------------------------------------------------------------------------


def test_iss_moving_targets_target_anchored_references():
    """Case A1: 24 drones, 3 targets moving with one velocity v, references translating with v
    (so ż^r = 0), plus a bounded random disturbance.  Measured (seeds 9/0): max over t > 4 s of
    ||e||/bound = 0.32 with the exact w̄ = sup||w|| = 6.7 m/s, 0.21 with the corollary
    w̄ = ||E|| d̄ = 11.9 m/s, 0.095 with ||E_a|| ν̄ = 28.7 m/s; node level 0.47.  (Over all
    t > 0 the ratio reaches 0.98, just after t_k where the bound is ~||e(t_k^+)||.)"""
    g, pra, tgt, anchors = scene(9)
    assert np.all(is_anchored(g))
    v = np.array([1.5, -0.5])
    run = Run(g, pra, tgt, anchors, v)
    rng = np.random.default_rng(0)
    dist, d_a_bar, pieces = piecewise_disturbance(rng, g.n_drones, 0.8, [0.0, 0.0], 0.1, 8.0)
    # compatibility (eq. compatibility): (E^T ⊗ I) [ṗ^r_a; v_b; 0] = 0
    e_full = incidence_matrix(g)
    vel = np.vstack([np.tile(v, (g.n_drones, 1)), np.tile(v, (3, 1))])
    assert np.abs(e_full.T @ vel).max() < 1e-12
    p0a = pra + rng.normal(0, 1.0, pra.shape)
    ts, pas = run.integrate(p0a, 0.0, 8.0, 2e-3, dist)
    errs = run.edge_errors(ts, pas)
    en = np.linalg.norm(errs, axis=(1, 2))
    ea = drone_incidence(g)
    lam = th.lambda_k(g)
    # w from eq. w_def and eq. w_simplified agree; exact w̄
    ws = []
    for da in pieces:
        w1 = ea.T @ (np.tile(v, (g.n_drones, 1)) - da)
        w2 = -(e_full.T @ np.vstack([da, np.tile(v, (3, 1))]))
        assert np.allclose(w1, w2)
        ws.append(np.linalg.norm(w1))
    w_exact = max(ws)
    nu_bar = np.sqrt(g.n_drones) * np.linalg.norm(v) + d_a_bar
    d_bar = d_a_bar + np.sqrt(3) * np.linalg.norm(v)
    w_cor = th.w_bar_from_disturbance(g, d_bar)
    w_node = th.w_bar_from_disturbance(g, nu_bar, actuated=True)
    assert w_cor >= w_exact and w_node >= w_exact
    assert w_cor == pytest.approx(np.linalg.norm(e_full.toarray(), 2) * d_bar)
    assert w_node == pytest.approx(np.linalg.norm(ea.toarray(), 2) * nu_bar)
    assert th.w_bar_from_disturbance(ea, nu_bar) == pytest.approx(w_node)
    late = ts > 4.0
    ratios = {}
    for name, wb in [("exact", w_exact), ("cor", w_cor), ("node", w_node)]:
        b = th.iss_bound(ts, en[0], wb, lam)
        assert np.all(en <= b * (1 + RTOL) + 1e-9), name
        ratios[name] = (en[late] / b[late]).max()
    assert ratios["exact"] > 0.25  # measured 0.32: a bound 10x looser fails
    assert ratios["cor"] > 0.15  # measured 0.21
    # eq. ISS_bound with the sampled ||w(t)|| (piecewise constant: zero-order hold is exact)
    wn = np.array([np.linalg.norm(ea.T @ (np.tile(v, (g.n_drones, 1)) - dist(t))) for t in ts])
    bi = th.iss_bound_integral(ts, wn, en[0], lam, hold="zoh")
    assert np.all(en <= bi * (1 + RTOL) + 1e-9)
    assert np.all(bi <= th.iss_bound(ts, en[0], w_exact, lam) * (1 + 1e-12))
    # node level (eq. node_ISS_uniform), needs E_a E_a^T ≻ 0
    lam_n = th.lambda_node(g)
    assert lam_n == pytest.approx(lam)
    pn = np.array(
        [
            np.linalg.norm(th.node_error(run.full(pa, t), run.full_ref(t), 24))
            for t, pa in zip(ts, pas, strict=True)
        ]
    )
    bn = th.node_iss_bound(ts, pn[0], nu_bar, lam_n)
    assert np.all(pn <= bn * (1 + RTOL) + 1e-9)
    assert (pn[late] / bn[late]).max() > 0.35  # measured 0.47


def test_iss_stationary_references_wind_and_floating_component():
    """Stationary references, constant wind + bounded random gusts, 3 virtual GPS anchors and
    floating drone-only components (edge bound still holds, node bound does not apply).
    Measured (seeds 0/1): max over t > 3 s of ||e||/bound = 0.56 with the exact
    w̄ = 3.4 m/s, 0.17 with the corollary w̄ = ||E|| d̄ = 11.8 m/s."""
    g, pra, tgt, anchors = scene(0, radius=4.5, n_anch=3)
    assert not np.all(is_anchored(g))
    assert th.lambda_node(g) == 0.0
    run = Run(g, pra, tgt, anchors, [0.0, 0.0])
    rng = np.random.default_rng(1)
    dist, d_a_bar, pieces = piecewise_disturbance(rng, g.n_drones, 1.0, [0.4, 0.3], 0.05, 6.0)
    ts, pas = run.integrate(pra + rng.normal(0, 0.7, pra.shape), 0.0, 6.0, 2e-3, dist)
    en = np.linalg.norm(run.edge_errors(ts, pas), axis=(1, 2))
    lam = th.lambda_k(g)
    ea = drone_incidence(g)
    w_exact = max(np.linalg.norm(ea.T @ p) for p in pieces)
    w_cor = th.w_bar_from_disturbance(incidence_matrix(g), d_a_bar)
    assert w_cor >= w_exact
    late = ts > 3.0
    for wb, floor in [(w_exact, 0.45), (w_cor, 0.12)]:
        b = th.iss_bound(ts, en[0], wb, lam)
        assert np.all(en <= b * (1 + RTOL) + 1e-9)
        assert (en[late] / b[late]).max() > floor


@pytest.mark.parametrize("gain", [1.0, 2.5])
def test_iss_worst_case_is_tight(gain):
    """Disturbance and initial error along the slowest eigenvector of E_a E_a^T: the edge and
    node bounds hold with equality (measured ratio 1 - O(1e-9) at every t > 0), so a λ_k too
    small or a bound loose by any factor fails; also checks the gain convention (rate kλ)."""
    g, pra, tgt, anchors = scene(9)
    vmin, lam_min = slow_mode(g)
    lam = th.lambda_k(g)
    assert lam == pytest.approx(lam_min)
    c = np.array([0.6, 0.8])
    mode = np.outer(vmin, c)  # unit (Na, 2)
    nu_bar, beta = 1.3, 2.0
    run = Run(g, pra, tgt, anchors, [0.0, 0.0], gain=gain)
    ts, pas = run.integrate(pra - beta * mode, 0.0, 5.0, 2e-3, lambda t: -nu_bar * mode)
    en = np.linalg.norm(run.edge_errors(ts, pas), axis=(1, 2))
    w_bar = np.linalg.norm(drone_incidence(g).T @ (nu_bar * mode))
    assert w_bar == pytest.approx(np.sqrt(lam) * nu_bar)
    b = th.iss_bound(ts, en[0], w_bar, lam, gain=gain)
    ratio = en[1:] / b[1:]
    assert ratio.max() <= 1 + RTOL
    assert ratio.min() > 1 - 1e-6
    pn = np.linalg.norm(pra[None] - pas, axis=(1, 2))
    bn = th.node_iss_bound(ts, pn[0], nu_bar, th.lambda_node(g), gain=gain)
    assert (pn[1:] / bn[1:]).min() > 1 - 1e-6 and (pn / bn).max() <= 1 + RTOL
    # the gain multiplies the rate, nothing else
    assert np.allclose(b, th.iss_bound(ts, en[0], w_bar, lam * gain))

    # eq. ISS_bound with a time-varying magnitude along the slow mode: equality again
    def level(t):
        return nu_bar * (1.0 + 0.8 * np.sin(3.0 * t))

    ts, pas = run.integrate(pra - beta * mode, 0.0, 5.0, 2e-3, lambda t: -level(t) * mode)
    en = np.linalg.norm(run.edge_errors(ts, pas), axis=(1, 2))
    bi = th.iss_bound_integral(ts, np.sqrt(lam) * level(ts), en[0], lam, gain=gain, hold="zoh")
    ratio = en[1:] / bi[1:]
    assert ratio.max() <= 1 + RTOL and ratio.min() > 1 - 1e-6


# --------------------------------------------------------------------------------------------
# jumps at supervision times (eq. jump)
# --------------------------------------------------------------------------------------------


def test_jump_is_exact_and_restarts_the_iss_bound():
    g, pra, tgt, anchors = scene(6, radius=4.5, n_anch=2)
    rng = np.random.default_rng(3)
    run = Run(g, pra, tgt, anchors, [0.0, 0.0])
    dist, _, pieces = piecewise_disturbance(rng, g.n_drones, 0.5, [0.2, 0.0], 0.1, 4.0)
    _, pas1 = run.integrate(pra + rng.normal(0, 0.5, pra.shape), 0.0, 2.0, 2e-3, dist)
    p_tk = run.full(pas1[-1], 2.0)  # positions are continuous across t_k
    before = run.full_ref(2.0)
    new_pra = pra + rng.normal(0, 0.8, pra.shape)
    after = np.vstack([new_pra, tgt, anchors])
    after_bad = after.copy()
    after_bad[g.n_drones :] += 5.0  # target rows of p^r are ignored (p^r_b = p_b)
    e_minus = th.edge_error(g, p_tk, before)
    e_plus = th.edge_error(g, p_tk, after_bad)
    dz = th.jump(g, before, after_bad)
    assert np.allclose(e_plus, e_minus + dz, atol=1e-12)
    assert np.allclose(dz, incidence_matrix(g).T @ np.vstack([new_pra - pra, 0 * tgt, 0 * anchors]))
    assert np.linalg.norm(e_plus) <= th.post_jump_bound(e_minus, dz) + 1e-12
    assert th.post_jump_bound(e_minus, 2 * e_minus) == pytest.approx(3 * np.linalg.norm(e_minus))
    assert th.post_jump_bound(e_minus, -e_minus) == pytest.approx(2 * np.linalg.norm(e_minus))
    assert th.post_jump_bound(1.5, 0.25) == pytest.approx(1.75)
    # second interval starts from e(t_k^+)
    run2 = Run(g, new_pra, tgt, anchors, [0.0, 0.0])
    ts2, pas2 = run2.integrate(pas1[-1], 2.0, 4.0, 2e-3, dist)
    en2 = np.linalg.norm(run2.edge_errors(ts2, pas2), axis=(1, 2))
    assert en2[0] == pytest.approx(np.linalg.norm(e_plus))
    w_bar = max(np.linalg.norm(drone_incidence(g).T @ p) for p in pieces)
    b = th.iss_bound(ts2, en2[0], w_bar, th.lambda_k(g), t0=2.0)
    assert np.all(en2 <= b * (1 + RTOL) + 1e-9)
    with pytest.raises(ValueError):
        th.iss_bound(1.0, 1.0, 0.0, 1.0, t0=2.0)


# --------------------------------------------------------------------------------------------
# checking period (Corollary LLM_accuracy, Remark feasibility)
# --------------------------------------------------------------------------------------------


def test_eta_max_round_trip_worst_case():
    """Start at ||e(t_k^+)|| = η_max, drive with the worst-case input (slowest mode, ||w|| = w̄)
    and a grounding error ||z^r - z*|| = ε_z aligned against e: ||z - z*|| at t_{k+1}^- equals
    δ_z to RK4 accuracy (tight), and random starts with ||e(t_k^+)|| = η_max stay below."""
    g, pra, tgt, anchors = scene(9)
    lam = th.lambda_k(g)
    vmin, _ = slow_mode(g)
    mode = np.outer(vmin, [1.0, 0.0])
    delta_z, eps_z, dt_check, w_bar = 1.0, 0.2, 2.0, 0.1
    assert th.is_feasible(delta_z, dt_check, eps_z, lam, w_bar)
    eta = th.eta_max(delta_z, dt_check, eps_z, lam, w_bar)
    assert eta > 0
    ea = drone_incidence(g)
    nu = mode * w_bar / np.sqrt(lam)  # ||E_a^T ν|| = w̄
    run = Run(g, pra, tgt, anchors, [0.0, 0.0])
    rng = np.random.default_rng(5)
    finals = []
    for start in ["mode", "random", "random"]:
        if start == "mode":
            pt0 = mode * eta / np.sqrt(lam)
        else:
            pt0 = rng.normal(size=pra.shape)
            pt0 *= eta / np.linalg.norm(ea.T @ pt0)
        ts, pas = run.integrate(pra - pt0, 0.0, dt_check, 2e-3, lambda t: -nu)
        e_end = th.edge_error(g, run.full(pas[-1], ts[-1]), run.full_ref(ts[-1]))
        assert np.linalg.norm(th.edge_error(g, run.full(pas[0], 0), run.full_ref(0))) == (
            pytest.approx(eta)
        )
        gap = -eps_z * e_end / np.linalg.norm(e_end)  # z^r - z*, worst orientation
        finals.append(np.linalg.norm(-e_end + gap))  # z - z* = (z - z^r) + (z^r - z*)
    assert finals[0] == pytest.approx(delta_z, rel=1e-6)
    assert max(finals) <= delta_z * (1 + 1e-6)
    # infeasible tolerance: η_max < 0 and is_feasible false
    tight = eps_z + w_bar / lam * (1 - math.exp(-lam * dt_check))
    assert not th.is_feasible(0.99 * tight, dt_check, eps_z, lam, w_bar)
    assert th.eta_max(0.99 * tight, dt_check, eps_z, lam, w_bar) < 0
    assert th.is_feasible(1.01 * tight, dt_check, eps_z, lam, w_bar)


pos = st.floats(1e-2, 10.0)


@HYP
@given(
    dz=pos,
    frac=st.floats(0.0, 0.9),
    lam=pos,
    w=st.floats(0.0, 5.0),
    dt=st.floats(0, 5),
    gain=st.floats(0.2, 3.0),
)
def test_feasibility_equivalences(dz, frac, lam, w, dt, gain):
    ez = frac * dz
    em = th.eta_max(dz, dt, ez, lam, w, gain=gain)
    margin = abs(ez + w / (gain * lam) * (1 - math.exp(-gain * lam * dt)) - dz)
    assume(margin > 1e-9 * dz)
    assert th.is_feasible(dz, dt, ez, lam, w, gain=gain) == (em >= 0)
    # the corollary's guarantee: ISS bound from η_max lands exactly on δ_z - ε_z
    end = th.iss_bound(dt, max(em, 0.0), w, lam, gain=gain) if em >= 0 else None
    if end is not None:
        assert end + ez == pytest.approx(dz, rel=1e-9, abs=1e-12)


@HYP
@given(
    dz=pos,
    frac=st.floats(0.0, 0.9),
    lam=pos,
    gain=st.floats(0.2, 3.0),
    excess=st.floats(1.05, 20.0),
    s=st.floats(0.0, 1.0),
    u=st.floats(0.0, 1.0),
)
def test_max_checking_period_inverts_eta_max(dz, frac, lam, gain, excess, s, u):
    ez = frac * dz
    w = excess * (dz - ez) * gain * lam  # steady state w̄/(kλ) above δ_z - ε_z: finite period
    # η in [0, δ_z - ε_z]: η_max(Δt*) = η, and any longer period fails
    eta = s * (dz - ez)
    t_star = th.max_checking_period(dz, ez, lam, w, eta, gain=gain)
    assert 0.0 <= t_star < math.inf
    assert th.eta_max(dz, t_star, ez, lam, w, gain=gain) == pytest.approx(eta, abs=1e-9 * dz)
    assert th.eta_max(dz, t_star * 1.01 + 1e-3, ez, lam, w, gain=gain) < eta
    # Δt -> η_max(Δt) -> Δt round trip on [0, Δt_max(η = 0)]
    dt = u * th.max_checking_period(dz, ez, lam, w, 0.0, gain=gain)
    eta_dt = th.eta_max(dz, dt, ez, lam, w, gain=gain)
    assert eta_dt >= -1e-12 * dz
    back = th.max_checking_period(dz, ez, lam, w, max(eta_dt, 0.0), gain=gain)
    assert back == pytest.approx(dt, rel=1e-6, abs=1e-9 / (gain * lam))
    with pytest.raises(ValueError, match="infeasible"):
        th.max_checking_period(dz, ez, lam, w, (dz - ez) * 1.01 + 1e-9, gain=gain)


@HYP
@given(
    dz=pos,
    frac=st.floats(0.0, 0.9),
    lam=pos,
    gain=st.floats(0.2, 3.0),
    below=st.floats(0.0, 0.99),
    eta_frac=st.floats(0.0, 3.0),
    dt=st.floats(0.0, 20.0),
)
def test_max_checking_period_unbounded_when_steady_state_fits(
    dz, frac, lam, gain, below, eta_frac, dt
):
    """w̄/(kλ) < δ_z - ε_z: η_max(Δt) never drops below δ_z - ε_z, so Δt_max = inf."""
    ez = frac * dz
    w = below * (dz - ez) * gain * lam
    assert th.max_checking_period(dz, ez, lam, w, eta_frac * (dz - ez), gain=gain) == math.inf
    assert th.eta_max(dz, dt, ez, lam, w, gain=gain) >= (dz - ez) * (1 - 1e-12)
    assert th.is_feasible(dz, dt, ez, lam, w, gain=gain)


def test_max_checking_period_unbounded_and_validation():
    # w̄/λ below δ_z - ε_z: every period works
    assert th.max_checking_period(1.0, 0.1, 2.0, 0.5, 0.3) == math.inf
    assert th.max_checking_period(1.0, 0.1, 2.0, 0.5, 5.0) == math.inf
    assert th.max_checking_period(1.0, 0.0, 1.0, 1.0, 0.5) == math.inf  # A = 0
    with pytest.raises(ValueError):
        th.max_checking_period(1.0, 0.0, 1.0, 1.0, 1.5)
    with pytest.raises(ValueError, match="infeasible"):
        th.max_checking_period(1.0, 1.2, 1.0, 2.0, 0.0)  # ε_z > δ_z
    for bad in (0.0, -1.0, math.nan):
        with pytest.raises(ValueError):
            th.eta_max(1.0, 1.0, 0.1, bad, 0.1)
    with pytest.raises(ValueError):
        th.iss_bound(1.0, 1.0, 1.0, 1.0, gain=0.0)
    with pytest.raises(ValueError):
        th.eta_max(1.0, -1.0, 0.1, 1.0, 0.1)


# --------------------------------------------------------------------------------------------
# ISS helpers
# --------------------------------------------------------------------------------------------


@HYP
@given(lam=pos, w=st.floats(0, 5), e0=st.floats(0, 5), gain=st.floats(0.2, 3.0))
def test_iss_integral_matches_uniform_for_constant_input(lam, w, e0, gain):
    t = np.linspace(0.0, 4.0, 57)
    for hold in ("zoh", "linear"):
        a = th.iss_bound_integral(t, np.full_like(t, w), e0, lam, gain=gain, hold=hold)
        assert np.allclose(a, th.iss_bound(t, e0, w, lam, gain=gain), rtol=1e-10, atol=1e-12)


def test_iss_integral_zero_order_hold_step():
    """||w|| = 0 on [0, 1), 1 afterwards: ∫ = (1 - e^{-λ(t-1)})/λ for t >= 1."""
    lam = 1.3
    t = np.linspace(0.0, 3.0, 31)
    w = (t >= 1.0 - 1e-12).astype(float)
    exact = np.where(t >= 1.0, -np.expm1(-lam * np.clip(t - 1.0, 0, None)) / lam, 0.0)
    assert np.allclose(th.iss_bound_integral(t, w, 0.0, lam, hold="zoh"), exact, atol=1e-14)
    with pytest.raises(ValueError):
        th.iss_bound_integral(t, w, 0.0, lam, hold="cubic")


def test_iss_integral_linear_input_is_exact():
    """||w(s)|| = 1 + s: closed form e^{-λt}e0 + ∫ e^{-λ(t-s)}(1+s) ds."""
    lam, e0 = 0.7, 2.0
    t = np.linspace(0.0, 5.0, 11)
    w = 1.0 + t
    exact = np.exp(-lam * t) * e0 + (1 - np.exp(-lam * t)) / lam * (1 - 1 / lam) + t / lam
    got = th.iss_bound_integral(t, w, e0, lam)
    assert np.allclose(got, exact, rtol=1e-12)
    with pytest.raises(ValueError):
        th.iss_bound_integral(t[::-1], w, e0, lam)


# --------------------------------------------------------------------------------------------
# two-state verification chain and horizon bounds (appendix)
# --------------------------------------------------------------------------------------------

prob = st.floats(0.0, 1.0)


@HYP
@given(p0=prob, a=prob, b=prob, K=st.integers(1, 60))
def test_wrong_probability_closed_form_matches_recursion(p0, a, b, K):
    p, rec = p0, []
    for _ in range(K):
        rec.append(p)
        p = a + (1 - a - b) * p
    ks = np.arange(K)
    assert np.allclose(th.wrong_probability(ks, p0, a, b), rec, atol=1e-12)
    assert th.mean_wrong_probability(K, p0, a, b) == pytest.approx(np.mean(rec), abs=1e-12)


def test_wrong_probability_monte_carlo():
    rng = np.random.default_rng(2024)
    a, b, p0, K, n = 0.15, 0.35, 0.8, 25, 40_000
    s = rng.random(n) < p0  # True = W
    freq = []
    for _ in range(K):
        freq.append(s.mean())
        u = rng.random(n)
        s = np.where(s, u >= b, u < a)
    pk = th.wrong_probability(np.arange(K), p0, a, b)
    se = np.sqrt(pk * (1 - pk) / n)
    assert np.all(np.abs(np.array(freq) - pk) < 5 * se)
    assert abs(np.mean(freq) - th.mean_wrong_probability(K, p0, a, b)) < 5 * se.max()


def test_chain_limits_and_validation():
    a, b = 0.1, 0.3
    pi = th.stationary_wrong_probability(a, b)
    assert pi == pytest.approx(0.25)
    assert th.wrong_probability(500, 1.0, a, b) == pytest.approx(pi)
    assert th.mean_wrong_probability(10**7, 1.0, a, b) == pytest.approx(pi, abs=1e-6)
    # periodic chain a = b = 1: p_k alternates, Cesàro mean -> 1/2
    assert th.wrong_probability(3, 1.0, 1.0, 1.0) == pytest.approx(0.0)
    assert th.mean_wrong_probability(1001, 1.0, 1.0, 1.0) == pytest.approx(501 / 1001)
    assert th.wrong_probability(7, 0.3, 0.0, 0.0) == pytest.approx(0.3)  # frozen chain
    assert th.mean_wrong_probability(7, 0.3, 0.0, 0.0) == pytest.approx(0.3)
    with pytest.raises(ValueError):
        th.stationary_wrong_probability(0.0, 0.0)
    with pytest.raises(ValueError):
        th.wrong_probability(1, 1.2, 0.1, 0.1)
    with pytest.raises(ValueError):
        th.mean_wrong_probability(0, 0.5, 0.1, 0.1)
    with pytest.raises(ValueError):
        th.horizon_bound(5, 1.0, 1.0, 0.1, 0.1, 0.5, 0.2, 0.5, 0.1, 0.1, 1.0)  # ε_C > ε_W
    hb = th.horizon_bound(10**9, 1.0, 0.5, 0.2, 0.1, 0.05, 0.4, 1.0, a, b, 3.0)
    lr = th.long_run_bound(1.0, 0.5, 0.2, 0.1, 0.05, 0.4, a, b)
    assert hb.total == pytest.approx(lr.total, rel=1e-7)
    assert lr.transient == 0.0
    assert lr.total == pytest.approx(0.2 / 0.5 + 0.1 / 0.5 + 0.05 + pi * 0.35)


@HYP
@given(
    eta0=st.floats(0, 10),
    lam=pos,
    dt=st.floats(1e-2, 5),
    w=st.floats(0, 3),
    j=st.floats(0, 3),
    gain=st.floats(0.2, 3.0),
    K=st.integers(0, 40),
)
def test_eta_closed_form_equals_recursion(eta0, lam, dt, w, j, gain, K):
    r = gain * lam
    alpha = math.exp(-r * dt)
    eta, seq = eta0, []
    for _ in range(K + 1):
        seq.append(eta)
        eta = alpha * eta + w / r * (1 - alpha) + j
    got = th.eta_sequence_bound(np.arange(K + 1), eta0, lam, dt, w, j, gain=gain)
    assert np.allclose(got, seq, rtol=1e-9, atol=1e-12)
    # 1 - e^{-r dt} without cancellation (expm1): the closed form's own accuracy
    assert th.eta_infinity(lam, dt, w, j, gain=gain) == pytest.approx(
        w / r + j / -math.expm1(-r * dt), rel=1e-12
    )


def _multi_interval(
    g, rng, n_paths, K, dt_check, n_sub, w_bar, j_bar, states, worst=False, excess0=0.0
):
    """Exact (eigen-coordinate) solution of p~_a' = -E_a E_a^T p~_a + ν on K checking intervals
    for many paths at once, sampled n_sub times per interval.  ν is constant on each interval
    with ||E_a^T ν|| <= w̄ (random direction); reference jumps ||Δz^r|| <= J̄ at t_1..t_{K-1}
    (level J̄ when the LLM state switches, 0.3 J̄ otherwise, times U(0, 1)).  ``worst``: initial
    error, ν and jumps all along the slowest mode, with ||e(t_0^+)|| = η_∞ + excess0.
    Returns the time average of ||e|| (trapezoid) and η_k = ||e(t_k^+)||, per path."""
    eat = drone_incidence(g).toarray().T
    ev, vec = np.linalg.eigh(eat.T @ eat)
    tau = np.linspace(0.0, dt_check, n_sub + 1)[:, None, None, None]
    dec = np.exp(-ev[:, None] * tau)  # (n_sub+1, 1, Na, 1)
    gin = -np.expm1(-ev[:, None] * tau) / ev[:, None]
    slow = np.repeat((np.outer(vec[:, 0], [1.0, 0.0]) / np.sqrt(ev[0]))[None], n_paths, 0)

    def edge_norm(x):  # ||(E_a^T ⊗ I) x|| over the last two axes
        return np.linalg.norm(eat @ x, axis=(-2, -1))

    def rand_dir(level, x=None):
        x = rng.normal(size=slow.shape) if x is None else x
        return x * (level / edge_norm(x))[:, None, None]

    wind = rng.normal(size=(n_paths, 2))
    wind /= np.linalg.norm(wind, axis=1, keepdims=True)

    eta_inf = th.eta_infinity(ev[0], dt_check, w_bar, j_bar)
    pt = slow * (eta_inf + excess0) if worst else rand_dir(np.full(n_paths, 3.0))
    integral, etas = np.zeros(n_paths), []
    for k in range(K):
        if k > 0:
            level = np.where(states[:, k] != states[:, k - 1], j_bar, 0.3 * j_bar)
            pt = pt + (slow * j_bar if worst else rand_dir(level * rng.uniform(0, 1, n_paths)))
        etas.append(edge_norm(pt))
        if worst:
            nu = slow * w_bar
        else:  # common wind (fixed per path) plus a random gust, ||E_a^T ν|| in [0.7, 1] w̄
            gust = rng.normal(size=slow.shape) * 0.3
            nu = rand_dir(w_bar * rng.uniform(0.7, 1.0, n_paths), wind[:, None, :] + gust)
        c = dec * (vec.T @ pt)[None] + gin * (vec.T @ nu)[None]  # (n_sub+1, P, Na, 2)
        traj = vec @ c
        en = edge_norm(traj)  # (n_sub+1, P)
        integral += ((en[1:] + en[:-1]) / 2).sum(0) * (dt_check / n_sub)
        pt = traj[-1]  # Δp~ at t_{k+1} is the reference jump: Δe = E_a^T Δp^r_a = Δz^r
    return integral / (K * dt_check), np.array(etas).T


def _chain_states(rng, n, K, p0, a, b):
    s = np.empty((n, K), dtype=bool)
    s[:, 0] = rng.random(n) < p0
    for k in range(1, K):
        u = rng.random(n)
        s[:, k] = np.where(s[:, k - 1], u >= b, u < a)
    return s


def test_horizon_bound_dominates_simulation():
    """Random run (24 drones, K = 30 checks of 1 s, 200 paths, wind + gusts, random jumps):
    every path satisfies the η_k closed form and the pathwise tracking part; the Monte-Carlo
    mean of the ground-truth error (spec gap aligned against e, so ||e_gt|| = ||e|| + ε_{S_k})
    is below horizon_bound.  Measured: random mean tracking / (tracking + transient) = 0.071,
    mean total / total bound = 0.11; the aligned worst case (everything along the slowest
    mode, η_0 = η_∞) reaches 1.0000001 of the tracking term (trapezoid error)."""
    g, *_ = scene(9)
    lam = th.lambda_k(g)
    rng = np.random.default_rng(11)
    K, dt_check, n_sub, n_paths = 30, 1.0, 100, 200
    w_bar, j_bar, eps_c, eps_w, p0, a, b = 0.3, 0.4, 0.05, 0.6, 1.0, 0.1, 0.4
    states = _chain_states(rng, n_paths, K, p0, a, b)
    track, etas = _multi_interval(g, rng, n_paths, K, dt_check, n_sub, w_bar, j_bar, states)
    eta0 = float(etas[:, 0].max())
    assert np.allclose(etas[:, 0], 3.0)
    bound_eta = th.eta_sequence_bound(np.arange(K), eta0, lam, dt_check, w_bar, j_bar)
    assert np.all(etas <= bound_eta[None] * (1 + 1e-9))
    hb = th.horizon_bound(K, dt_check, lam, w_bar, j_bar, eps_c, eps_w, p0, a, b, eta0)
    assert hb.total == pytest.approx(hb.tracking + hb.specification + hb.transient)
    assert np.all(track <= (hb.tracking + hb.transient) * (1 + 1e-3))
    spec = eps_c + (eps_w - eps_c) * states.mean(1)
    total = track + spec
    assert total.mean() <= hb.total + 4 * total.std() / np.sqrt(n_paths)
    assert spec.mean() == pytest.approx(hb.specification, abs=5 * spec.std() / np.sqrt(n_paths))
    # random inputs sit far below the worst case: measured 0.071 (tracking), 0.11 (total)
    assert track.mean() / (hb.tracking + hb.transient) > 0.05
    # worst case: everything along the slowest mode, η_0 = η_∞ -> tracking term is tight
    one = states[:1]
    worst, wetas = _multi_interval(g, rng, 1, K, dt_check, n_sub, w_bar, j_bar, one, worst=True)
    eta_inf = th.eta_infinity(lam, dt_check, w_bar, j_bar)
    assert np.allclose(wetas, eta_inf, rtol=1e-9)
    hw = th.horizon_bound(K, dt_check, lam, w_bar, j_bar, eps_c, eps_w, p0, a, b, eta_inf)
    assert hw.transient == pytest.approx(0.0, abs=1e-12)
    assert worst[0] == pytest.approx(hw.tracking, rel=1e-3)
    assert worst[0] <= hw.tracking * (1 + 1e-3)
    # start 20 m above η_∞: the transient term is needed and nearly attained (1 - α^K = 0.994)
    worst, _ = _multi_interval(
        g, rng, 1, K, dt_check, n_sub, w_bar, j_bar, one, worst=True, excess0=20.0
    )
    hw = th.horizon_bound(K, dt_check, lam, w_bar, j_bar, eps_c, eps_w, p0, a, b, eta_inf + 20)
    assert hw.transient == pytest.approx(20.0 / (K * lam * dt_check))
    assert worst[0] <= (hw.tracking + hw.transient) * (1 + 1e-3)
    alpha_k = math.exp(-lam * dt_check * K)
    assert worst[0] == pytest.approx(hw.tracking + (1 - alpha_k) * hw.transient, rel=1e-3)
    assert worst[0] > hw.tracking + 0.9 * hw.transient

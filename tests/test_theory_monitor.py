"""The monitor's bound is exact for the simulated loop (issue 11, defects 1-3).

Each test here failed on the code before the fix: the monitor judged Theorem 1's continuous
bound against the explicit-Euler world, the world chose its sub-steps from the graph at the
start of a step only, ``eta_max`` returned NaN for large ``kλΔt``, and the monitor compared
only the interval's end graphs and ignored clamps.
"""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from uavgent import theory as th
from uavgent.inner.disturbance import ConstantWind
from uavgent.inner.references import AnchoredReferences
from uavgent.inner.targets import TargetScript, WaypointPath
from uavgent.inner.world import InnerLoop, InnerLoopConfig, StepInfo, WorldState
from uavgent.theory.monitor import BoundMonitor, node_arrays


def _interval(loop, state, refs, monitor, steps, period=None):
    """Open an interval at ``state``, fly ``steps`` steps, close it; returns (record, state)."""
    pr = refs.positions(state.target_positions)
    g = loop.graph(state, refs)
    nodes, nrefs = node_arrays(g, state.drone_positions, state.target_positions, pr)
    monitor.open(state.t, g, nodes, nrefs, 0, period=period)
    for _ in range(steps):
        state = loop.step(state, refs)
        monitor.add_step(loop.last_info)
    pr = refs.positions(state.target_positions)
    g = loop.graph(state, refs)
    nodes, nrefs = node_arrays(g, state.drone_positions, state.target_positions, pr)
    return monitor.close(g, nodes, nrefs, 0), state


# -- defect 1: the bound exact for Euler, the continuous one its limit ----------------------
@settings(max_examples=60, deadline=None)
@given(
    lam=st.floats(0.05, 3.0),
    spread=st.floats(1.0, 20.0),
    gain=st.floats(0.2, 3.0),
    e0=st.floats(0.0, 10.0),
    w=st.floats(0.0, 5.0),
    t=st.floats(0.1, 20.0),
)
def test_euler_bound_tends_to_the_continuous_bound(lam, spread, gain, e0, w, t):
    lam_max = lam * spread
    cont = th.iss_bound(t, e0, w, lam, gain)
    previous = None
    for n in (10, 100, 1000, 10000):
        h = t / n
        if gain * h * lam_max > 1:
            continue
        disc = th.euler_iss_bound(np.full(n, h), e0, w, lam, lam_max, gain)[-1]
        gap = abs(disc - cont)
        if previous is not None:
            assert gap <= previous + 1e-12 * (1 + cont)  # shrinks as h does
        previous = gap
        uni = th.DiscreteBound().then(np.full(n, h), lam, lam_max, gain)
        uni = uni.bound(e0, w, lam, lam_max, gain)
        assert uni == pytest.approx(disc, rel=1e-9, abs=1e-12)
        # the closed form of the issue, per mode λ_k: (1-khλ)^n e0 + w/(kλ)(1-(1-khλ)^n)
        rho = 1 - gain * h * lam
        closed = rho**n * e0 + w / (gain * lam) * (1 - rho**n)
        assert disc == pytest.approx(closed, rel=1e-9, abs=1e-12)
    h = t / 100_000
    if gain * h * lam_max <= 1:
        fine = th.euler_iss_bound(np.full(100_000, h), e0, w, lam, lam_max, gain)[-1]
        # (1 - x)^n against e^{-n x}, x = k h λ: relative gap ~ n x² / 2 = (kλt)² / (2n)
        rel = max(1e-3, (gain * lam * t) ** 2 / 100_000)
        assert fine == pytest.approx(cont, rel=rel, abs=1e-9)


def test_euler_contraction_and_validation():
    assert th.euler_contraction(0.1, 1.0, 5.0) == pytest.approx(0.9)
    assert th.euler_contraction(0.5, 1.0, 5.0) == pytest.approx(1.5)  # k h λ_max > 2: grows
    with pytest.raises(ValueError, match="lam_max"):
        th.euler_contraction(0.1, 2.0, 1.0)
    with pytest.raises(ValueError, match="h must be"):
        th.euler_iss_bound([-0.1], 1.0, 1.0, 1.0, 2.0)


def test_monitor_judges_the_euler_bound_not_the_continuous_one():
    """Disturbance at its bound, zero initial error: the simulated error equals the Euler
    bound and exceeds Theorem 1's by ``kh/(1 - e^{-kh})`` -- the old monitor reported a
    violation of a bound that never applied to the simulated loop."""
    wind = np.array([0.6, 0.0, 0.0])
    ref = np.array([[0.0, 0.0, 10.0]])
    refs = AnchoredReferences.world(ref)
    loop = InnerLoop(
        InnerLoopConfig(radius=5.0, dt=0.5, backend="numpy"), disturbance=ConstantWind(wind)
    )
    state = WorldState(0.0, ref.copy(), np.zeros((0, 3)))
    mon = BoundMonitor(1.0, 2.0, nu_bar=0.6, tolerance=0.5, step=0.5)
    rec, _ = _interval(loop, state, refs, mon, 4)
    assert loop.last_info.substeps == 1  # k h λ̄ = 0.5: one Euler step of 0.5 s per step
    assert rec["judged"] and rec["held"]
    exact = 0.6 * (1 - 0.5**4)  # w̄/(kλ)(1 - (1 - kh)^n)
    assert rec["e_minus_m"] == pytest.approx(exact, rel=1e-4)
    assert rec["bound_m"] == pytest.approx(exact, rel=1e-4)  # the discrete bound is tight
    assert rec["e_minus_m"] > rec["continuous_bound_m"] * 1.05  # Theorem 1 is not a bound here
    s = mon.summary()
    assert s["bound_violations"] == 0 and s["continuous_violations"] == 1
    assert s["worst_ratio"] == pytest.approx(1.0, rel=1e-4)


# -- defect 2: stable at every sub-step ---------------------------------------------------
def test_substeps_stay_stable_when_the_graph_densifies_within_a_step():
    """10 GPS-anchored drones flying into a 0.5 m cluster, r = 8, dt = 1.9: the first
    sub-step's graph is empty (2 sub-steps), the second's complete (k h λ̄ = 18 with the old
    fixed count: ||p~|| 189.8 -> 89.7 m in one step).  Re-planned at every sub-step, the error
    falls and every sub-step is stable."""
    rng = np.random.default_rng(3)
    ang = np.linspace(0, 2 * np.pi, 10, endpoint=False)
    p0 = np.column_stack([60 * np.cos(ang), 60 * np.sin(ang), np.full(10, 10.0)])
    ref = np.array([0.0, 0.0, 10.0]) + rng.uniform(-0.25, 0.25, (10, 3))
    refs = AnchoredReferences.world(ref)
    loop = InnerLoop(InnerLoopConfig(radius=8.0, dt=1.9, backend="numpy", track_gps=True))
    state = WorldState(0.0, p0, np.zeros((0, 3)))
    errors = [np.linalg.norm(p0 - ref)]
    for _ in range(3):
        state = loop.step(state, refs)
        info = loop.last_info
        errors.append(np.linalg.norm(state.drone_positions - ref))
        assert math.isclose(sum(info.substep_sizes), 1.9, rel_tol=1e-12)
    first = loop.graph(WorldState(0.0, p0, np.zeros((0, 3))), refs)
    assert first.edges.shape[0] == 0  # the graph the old code sized the whole step from
    assert errors[1] < 0.01 * errors[0]
    assert all(b <= a for a, b in itertools.pairwise(errors))


def test_every_substep_satisfies_the_stability_bound():
    """Replay a densifying step: at the start of every sub-step, ``k h λ̄ <= stability`` on
    the graph of that sub-step."""
    from uavgent.inner.graph import degree_bound

    rng = np.random.default_rng(5)
    p0 = rng.uniform(-40, 40, (30, 3))
    ref = rng.uniform(-1, 1, (30, 3))
    refs = AnchoredReferences.world(ref)
    cfg = InnerLoopConfig(radius=6.0, dt=2.5, gain=1.3, backend="numpy", track_gps=True)
    loop = InnerLoop(cfg)
    state = WorldState(0.0, p0, np.zeros((0, 3)))
    for _ in range(3):
        p = np.array(state.drone_positions, copy=True)
        nxt = loop.step(state, refs)
        for h in loop.last_info.substep_sizes:
            g = loop.graph(WorldState(0.0, p, np.zeros((0, 3))), refs)
            lam = degree_bound(*g.degrees())
            assert cfg.gain * h * lam <= cfg.stability * (1 + 1e-9)
            from uavgent.inner.controller import swarm_control

            p = p + h * swarm_control(p, ref, g, gain=cfg.gain)
        assert np.allclose(p, nxt.drone_positions, atol=1e-9)
        state = nxt


# -- defect 3 ------------------------------------------------------------------------------
def test_eta_max_has_no_nan_for_large_k_lambda_dt():
    big = 1e5
    assert th.eta_max(1.0, big, 0.0, 0.3, 0.0) == math.inf  # was inf - 0*inf = NaN
    assert th.eta_max(1.0, big, 0.0, 0.3, 2.0) == -math.inf
    assert th.eta_max(0.6, big, 0.0, 0.3, 0.18) == pytest.approx(0.6)  # A = 0: w̄/(kλ)
    grid = th.eta_max(
        np.array([0.5, 1.0, 2.0])[:, None], np.array([0.0, 1.0, 1e3, 1e6]), 0.0, 0.7, 0.7
    )
    assert not np.any(np.isnan(grid))
    assert np.all(grid[:, 0] == [0.5, 1.0, 2.0])  # exact at Δt = 0


def _info(**kw) -> StepInfo:
    base = dict(substeps=1, lambda_bound=2.0, max_degree=1, isolated=0, substep_sizes=(0.1,))
    return StepInfo(**{**base, **kw})


@pytest.mark.parametrize(
    ("kw", "reason"),
    [
        ({"graph_changed": True}, "graph changed"),
        ({"clamped": 1}, "positions clamped"),
        ({"frozen_linked": 1}, "frozen drone"),
        ({"saturated": 2}, "speed limit"),
    ],
)
def test_broken_assumptions_inside_the_interval_are_not_judged(kw, reason):
    ref = np.array([[0.0, 0.0, 10.0]])
    refs = AnchoredReferences.world(ref)
    loop = InnerLoop(InnerLoopConfig(radius=5.0, dt=0.1, backend="numpy"))
    state = WorldState(0.0, ref + 1.0, np.zeros((0, 3)))
    g = loop.graph(state, refs)
    nodes, nrefs = node_arrays(g, state.drone_positions, state.target_positions, ref)
    mon = BoundMonitor(1.0, 1.0, 0.0, 0.5)
    mon.open(0.0, g, nodes, nrefs, 0)
    mon.add_step(_info(graph_signature=7))
    mon.add_step(_info(graph_signature=7, **kw))
    rec = mon.close(g, nodes, nrefs, 0)
    assert rec["judged"] is False and reason in rec["reason"]
    # the same interval without the broken assumption is judged
    mon.open(0.0, g, nodes, nrefs, 0)
    mon.add_step(_info(graph_signature=7))
    assert mon.close(g, nodes, nrefs, 0)["judged"] is True


def test_edge_lost_and_regained_inside_the_interval_is_not_judged():
    """A car drives past two hovering drones: a drone-target edge appears and goes again
    within the interval; both end graphs are the same.  The old monitor judged it."""
    ref = np.array([[0.0, 0.0, 10.0], [3.0, 0.0, 10.0]])
    refs = AnchoredReferences.world(ref)
    car = WaypointPath.create([[-60.0, 2.0, 8.0], [60.0, 2.0, 8.0]], 20.0, 0.0, 0.0, "car")
    script = TargetScript((car,))
    loop = InnerLoop(InnerLoopConfig(radius=8.0, dt=0.1, backend="numpy"), script)
    state = WorldState(0.0, ref + 0.5, script.positions(0.0))
    mon = BoundMonitor(1.0, 6.0, 0.0, 0.5, step=0.1)
    pr = refs.positions(state.target_positions)
    g0 = loop.graph(state, refs)
    rec, end = _interval(loop, state, refs, mon, 60)
    g1 = loop.graph(end, refs)
    assert BoundMonitor._edge_set(g0) == BoundMonitor._edge_set(g1)  # same ends
    assert rec == {"judged": False, "reason": "graph changed in the interval"}
    assert pr.shape == (2, 3)


def test_world_reports_a_graph_change_inside_a_step():
    ref = np.array([[0.0, 0.0, 10.0], [20.0, 0.0, 10.0]])
    start = np.array([[0.0, 0.0, 10.0], [40.0, 0.0, 10.0]])
    loop = InnerLoop(InnerLoopConfig(radius=10.0, dt=2.0, backend="numpy"))
    loop.step(WorldState(0.0, start, np.zeros((0, 3))), AnchoredReferences.world(ref))
    assert loop.last_info.substeps >= 2
    assert loop.last_info.graph_changed is False  # drone 1 stops 20 m away: no new edge
    ref2 = np.array([[0.0, 0.0, 10.0], [5.0, 0.0, 10.0]])
    loop.step(WorldState(0.0, start, np.zeros((0, 3))), AnchoredReferences.world(ref2))
    assert loop.last_info.graph_changed is True


@settings(max_examples=40, deadline=None)
@given(
    modes=st.lists(st.floats(0.05, 40.0), min_size=1, max_size=12),
    gain=st.floats(0.2, 3.0),
    hs=st.lists(st.floats(0.001, 0.5), min_size=1, max_size=30),
)
def test_per_mode_forcing_is_tighter_and_is_the_exact_worst_case_per_step(modes, gain, hs):
    """Per step, the input map ``h Φ E_a^T`` has norm ``max_μ sqrt(μ) Π ρ_μ``: summed it never
    exceeds the discrete bound's ``sqrt(λ_max) S``, and equals it for a single mode."""
    m = np.array(modes)
    lam, lam_max = float(m.min()), float(m.max())
    modal = th.ModalForcing(m, gain)
    modal.add(np.array(hs))
    disc = th.DiscreteBound().then(np.array(hs), lam, lam_max, gain)
    _, s = disc.gains(lam, lam_max, gain)
    assert modal.gain_s() <= math.sqrt(lam_max) * s * (1 + 1e-9) + 1e-12
    single = th.ModalForcing(np.array([lam]), gain)
    single.add(np.array(hs))
    d1 = th.DiscreteBound().then(np.array(hs), lam, lam, gain)
    assert single.gain_s() == pytest.approx(math.sqrt(lam) * d1.gains(lam, lam, gain)[1])

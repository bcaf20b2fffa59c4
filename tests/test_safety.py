"""Tests of the separation safety filter (``uavgent.inner.safety``, decision 018)."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.distance import pdist

from uavgent.inner.disturbance import RandomGusts
from uavgent.inner.references import AnchoredReferences
from uavgent.inner.safety import (
    SafetyParams,
    barrier_rate,
    local_safe_velocity,
    pair_cutoff,
    safety_filter,
)
from uavgent.inner.world import DroneLimits, InnerLoop, InnerLoopConfig, WorldState

D_SAFE = 0.5
#: Documented per-sub-step error: the QP tolerance (1e-12 m/s) times h, plus rounding.  The
#: tests allow 1e-6 relative to d_safe, far above it.
TOL = 1e-6 * D_SAFE
INF3 = np.full(3, np.inf)


def params(alpha=5.0, margin=0.0, lower=-INF3, upper=INF3, radius=10.0, swirl=0.0, d=D_SAFE):
    return SafetyParams(d, alpha, margin, np.asarray(lower), np.asarray(upper), radius, swirl)


def spread_points(rng, n, side, d_min):
    """``n`` random points in a cube of ``side`` m, pairwise ``>= d_min`` apart."""
    pts = []
    while len(pts) < n:
        x = rng.uniform(0, side, 3)
        if all(np.linalg.norm(x - y) >= d_min for y in pts):
            pts.append(x)
    return np.array(pts)


def run_loop(loop, state, refs, steps):
    """Step and return the least pair distance seen at every step end and the final state."""
    least = np.inf
    for _ in range(steps):
        state = loop.step(state, refs)
        least = min(least, pdist(state.drone_positions).min())
    return least, state


@pytest.mark.parametrize("swirl", [0.0, 1.0])
def test_local_function_agrees_with_the_swarm_filter(swirl):
    rng = np.random.default_rng(3)
    p = spread_points(rng, 40, 6.0, 0.6)
    u0 = rng.normal(0, 3.0, p.shape)
    prm = params(margin=0.2, lower=[-np.inf, -np.inf, 0.5], upper=[np.inf, np.inf, 5.5], radius=3.0)
    prm = SafetyParams(prm.d_safe, prm.alpha, prm.margin, prm.lower, prm.upper, 3.0, swirl)
    swarm = safety_filter(p, u0, prm).velocity
    assert swarm.shape == p.shape
    for i in range(p.shape[0]):
        dist = np.linalg.norm(p - p[i], axis=1)
        nb = (dist <= prm.radius) & (dist > 0)
        local = local_safe_velocity(
            p[i],
            u0[i],
            p[nb] - p[i],
            u0[nb],
            d_safe=D_SAFE,
            alpha=prm.alpha,
            margin=prm.margin,
            lower=prm.lower,
            upper=prm.upper,
            swirl=swirl,
        )
        np.testing.assert_allclose(local, swarm[i], atol=1e-9)


def test_active_set_solver_matches_daqp():
    rng = np.random.default_rng(4)
    for _ in range(200):
        k = int(rng.integers(1, 8))
        rel = rng.normal(0, 1.0, (k, 3))
        rel *= np.maximum(1.0, 0.55 / np.linalg.norm(rel, axis=1))[:, None]
        u0, un = rng.normal(0, 3.0, 3), rng.normal(0, 3.0, (k, 3))
        kw = dict(d_safe=D_SAFE, alpha=5.0, margin=0.1, lower=[-5, -5, 0.0], upper=[5, 5, 5])
        a = local_safe_velocity(np.zeros(3) + 1.0, u0, rel, un, **kw)
        b = local_safe_velocity(np.zeros(3) + 1.0, u0, rel, un, solver="daqp", **kw)
        np.testing.assert_allclose(a, b, atol=1e-7)


@pytest.mark.parametrize("gusts", [0.0, 0.4])
def test_head_on_pair_never_closer_than_d_safe(gusts):
    p0 = np.array([[-10.0, 0.0, 10.0], [10.0, 0.01, 10.0]])
    refs = AnchoredReferences.world(p0[::-1].copy())
    dist = RandomGusts(gusts, 1.0, seed=1) if gusts else None
    cfg = InnerLoopConfig(radius=30.0, dt=0.05, limits=DroneLimits(max_speed=6.0, d_safe=D_SAFE))
    loop = InnerLoop(cfg, disturbance=dist)
    least, state = run_loop(loop, WorldState(0.0, p0, np.zeros((0, 3))), refs, 600)
    assert least >= D_SAFE - TOL
    assert loop.safety.min_separation >= D_SAFE - TOL
    assert loop.safety.interventions > 0 and loop.safety.max_correction > 0
    # the swirl lets them slide round each other: both reach the other side
    assert np.all(np.linalg.norm(state.drone_positions - p0[::-1], axis=1) < 0.5)


def test_crowd_converging_to_one_point_keeps_every_pair_apart():
    rng = np.random.default_rng(7)
    p0 = spread_points(rng, 50, 20.0, 1.0)
    refs = AnchoredReferences.world(np.tile([10.0, 10.0, 10.0], (50, 1)))
    cfg = InnerLoopConfig(radius=8.0, dt=0.05, limits=DroneLimits(max_speed=5.0, d_safe=D_SAFE))
    loop = InnerLoop(cfg)
    least, state = run_loop(loop, WorldState(0.0, p0, np.zeros((0, 3))), refs, 300)
    assert least >= D_SAFE - TOL
    assert loop.safety.min_separation >= D_SAFE - TOL
    # they did crowd in: the cluster is tight around the point
    start = np.median(np.linalg.norm(p0 - 10.0, axis=1))
    end = np.median(np.linalg.norm(state.drone_positions - 10.0, axis=1))
    assert end < 0.5 * start
    assert pdist(state.drone_positions).min() < 0.7


def test_filter_is_inactive_when_everyone_is_far_apart():
    x = np.arange(5) * 10.0
    g = np.stack(np.meshgrid(x, x, [10.0]), axis=-1).reshape(-1, 3)
    u0 = np.random.default_rng(0).normal(0, 2.0, g.shape)
    res = safety_filter(g, u0, params(margin=0.5))
    assert res.corrected == 0 and res.max_correction == 0.0
    assert np.array_equal(res.velocity, u0)
    # and in the loop: the same trajectory as with the filter off
    refs = AnchoredReferences.world(g + 1.0)
    on = InnerLoop(InnerLoopConfig(radius=12.0, limits=DroneLimits(d_safe=D_SAFE)))
    off = InnerLoop(InnerLoopConfig(radius=12.0))
    s0 = WorldState(0.0, g, np.zeros((0, 3)))
    _, a = run_loop(on, s0, refs, 20)
    _, b = run_loop(off, s0, refs, 20)
    assert np.array_equal(a.drone_positions, b.drone_positions)
    assert on.safety.interventions == 0


def test_altitude_band_and_geofence_are_respected():
    fence = ((-5.0, -5.0, 0.0), (5.0, 5.0, 100.0))
    lim = DroneLimits(max_speed=4.0, altitude_band=(2.0, 8.0), d_safe=D_SAFE, geofence=fence)
    refs = AnchoredReferences.world(
        np.array([[20.0, 0.0, 5.0], [0.0, -30.0, 5.0], [0.0, 0.0, -10.0], [1.0, 1.0, 50.0]])
    )
    p0 = np.array([[0.0, 0.0, 5.0], [2.0, 0.0, 5.0], [0.0, 2.0, 5.0], [2.0, 2.0, 5.0]])
    loop = InnerLoop(InnerLoopConfig(radius=20.0, dt=0.1, limits=lim), disturbance=None)
    state = WorldState(0.0, p0, np.zeros((0, 3)))
    for _ in range(300):
        state = loop.step(state, refs)
        p = state.drone_positions
        assert np.all(p[:, 2] >= 2.0 - 1e-9) and np.all(p[:, 2] <= 8.0 + 1e-9)
        assert np.all(np.abs(p[:, :2]) <= 5.0 + 1e-9)
    p = state.drone_positions
    assert p[0, 0] == pytest.approx(5.0, abs=1e-3) and p[1, 1] == pytest.approx(-5.0, abs=1e-3)
    assert p[2, 2] == pytest.approx(2.0, abs=1e-3) and p[3, 2] == pytest.approx(8.0, abs=1e-3)


def test_walls_hold_against_gusts_via_the_margin():
    lim = DroneLimits(altitude_band=(2.0, 8.0))
    refs = AnchoredReferences.world(np.array([[0.0, 0.0, 0.0], [5.0, 0.0, 20.0]]))
    dist = RandomGusts(0.8, 0.5, seed=2)
    loop = InnerLoop(InnerLoopConfig(radius=1.0, dt=0.05, limits=lim), disturbance=dist)
    state = WorldState(0.0, np.array([[0.0, 0.0, 5.0], [5.0, 0.0, 5.0]]), np.zeros((0, 3)))
    for _ in range(400):
        state = loop.step(state, refs)
        z = state.drone_positions[:, 2]
        assert np.all((z >= 2.0 - 1e-9) & (z <= 8.0 + 1e-9))


@pytest.mark.parametrize(
    "kwargs",
    [
        {"altitude_band": (-1.0, 5.0)},
        {"altitude_band": (5.0, 5.0)},
        {"d_safe": 0.0},
        {"d_safe": float("nan")},
        {"geofence": ((0.0, 0.0, 0.0), (1.0, -1.0, 1.0))},
        {"geofence": ((0.0, 0.0), (1.0, 1.0, 1.0))},
    ],
)
def test_bad_limits_are_rejected_at_config_time(kwargs):
    with pytest.raises(ValueError):
        DroneLimits(**kwargs)


def test_barrier_rate_and_cutoff():
    assert barrier_rate(5.0, 0.05) == 5.0 and barrier_rate(50.0, 0.05) == pytest.approx(20.0)
    rho = pair_cutoff(3.0, 0.5, 5.0, 0.2)
    # at the cutoff a row is exactly inactive for |u| <= 3 m/s
    assert 5.0 * (rho**2 - 0.25) / (4 * rho) - 0.2 == pytest.approx(3.0)


@settings(max_examples=60, deadline=None)
@given(
    seed=st.integers(0, 2**31 - 1),
    n=st.integers(2, 25),
    speed=st.floats(0.0, 20.0),
    margin=st.floats(0.0, 0.5),
    h=st.floats(0.005, 0.5),
)
def test_one_sub_step_keeps_every_pair_and_wall(seed, n, speed, margin, h):
    """Random safe configurations and nominals: after one exact Euler sub-step of the filtered
    velocity plus any disturbance within the margin, every pair is still >= d_safe apart and
    every drone inside the box (unless a QP had to be relaxed)."""
    rng = np.random.default_rng(seed)
    p = spread_points(rng, n, 4.0, D_SAFE * 1.001)
    p[:, 2] += 1.0
    u0 = rng.normal(0, 1.0, p.shape) * speed
    lo, hi = np.array([-1.0, -1.0, 1.0]), np.array([5.0, 5.0, 5.0])
    prm = params(barrier_rate(5.0, h), margin, lo, hi, radius=50.0, swirl=1.0)
    res = safety_filter(p, u0, prm)
    d = rng.normal(0, 1.0, p.shape)
    d *= margin * rng.random((n, 1)) / np.maximum(np.linalg.norm(d, axis=1, keepdims=True), 1e-12)
    q = p + h * (res.velocity + d)
    if res.relaxed == 0:
        assert pdist(q).min() >= D_SAFE - TOL
        assert np.all(q >= lo - 1e-9) and np.all(q <= hi + 1e-9)
    if pdist(p).min() <= res.cutoff:
        assert res.min_separation == pytest.approx(pdist(p).min())


def test_compiled_and_vectorised_paths_agree():
    rng = np.random.default_rng(9)
    p = rng.uniform(0, 8, (600, 3))  # some pairs already inside d_safe
    u0 = rng.normal(0, 4.0, p.shape)
    prm = params(alpha=10.0, margin=0.1, lower=[-np.inf, -np.inf, 1.0], upper=INF3, radius=1.5)
    a = safety_filter(p, u0, prm, compiled=False)
    b = safety_filter(p, u0, prm, compiled=True)
    assert a.corrected == b.corrected > 0 and a.cutoff == b.cutoff
    assert a.min_separation == pytest.approx(b.min_separation, abs=1e-12)
    np.testing.assert_allclose(a.velocity, b.velocity, atol=1e-9)

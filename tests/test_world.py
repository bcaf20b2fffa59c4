"""Tests of the world step: dynamics, sub-stepping, limits, reproducibility."""

from __future__ import annotations

import numpy as np
import pytest

from uavgent.inner.disturbance import ConstantWind, RandomGusts, Sum
from uavgent.inner.references import AnchoredReferences
from uavgent.inner.targets import TargetScript, WaypointPath
from uavgent.inner.world import DroneLimits, InnerLoop, InnerLoopConfig, WorldState


def grid(n_side: int, spacing: float = 2.0, z: float = 10.0) -> np.ndarray:
    xs = np.arange(n_side) * spacing
    x, y = np.meshgrid(xs, xs[: max(1, 24 // n_side)])
    return np.column_stack([x.ravel(), y.ravel(), np.full(x.size, z)])


def run(loop, state, refs, steps):
    for _ in range(steps):
        state = loop.step(state, refs)
    return state


@pytest.mark.parametrize("dt", [0.01, 0.5, 3.0, 25.0])
def test_dense_grid_all_see_all_is_stable_at_any_dt(dt):
    rng = np.random.default_rng(0)
    ref = grid(6)  # 24 drones
    p0 = ref + rng.normal(0, 3.0, ref.shape)
    refs = AnchoredReferences.world(ref)
    loop = InnerLoop(InnerLoopConfig(radius=1e3, dt=dt, backend="numpy"))
    state = run(loop, WorldState(0.0, p0, np.zeros((0, 3))), refs, max(5, int(20 / dt)))
    assert loop.last_info.max_degree == 24  # 23 drones + the GPS anchor
    assert loop.last_info.substeps >= int(np.ceil(dt * 47))
    err = np.abs(state.drone_positions - ref).max()
    assert err < 1e-6, err


def test_unsubstepped_euler_would_diverge():
    """The same dense case with one plain Euler step per dt blows up: sub-stepping matters."""
    ref = grid(6)
    p = ref + np.random.default_rng(1).normal(0, 1.0, ref.shape)  # excites the fast modes
    loop = InnerLoop(InnerLoopConfig(radius=1e3, dt=0.5, backend="numpy"))
    refs = AnchoredReferences.world(ref)
    state = WorldState(0.0, p, np.zeros((0, 3)))
    g = loop.graph(state, refs)
    from uavgent.inner.controller import swarm_control

    for _ in range(20):
        p = p + 0.5 * swarm_control(p, ref, g)
    assert np.abs(p - ref).max() > 1e3
    assert np.abs(run(loop, state, refs, 20).drone_positions - ref).max() < 1e-3


def test_isolated_world_anchored_drone_reaches_waypoint():
    loop = InnerLoop(InnerLoopConfig(radius=1.0, dt=0.1))
    refs = AnchoredReferences.world(np.array([[30.0, -20.0, 12.0]]))
    state = run(loop, WorldState(0.0, np.zeros((1, 3)), np.zeros((0, 3))), refs, 200)
    assert np.allclose(state.drone_positions, [[30, -20, 12]], atol=1e-6)


def test_track_reference_follows_target_only_when_observed():
    path = WaypointPath.create([[0, 0, 0], [200, 0, 0]], speed=2.0)
    script = TargetScript((path,))
    offsets = np.array([[0.0, 0, 10], [0.0, 200, 10]])  # drone 1 never sees the target
    refs = AnchoredReferences.tracking(offsets, np.array([0, 0]), ((0,),))
    p0 = np.array([[5.0, 0, 10], [0.0, 200, 10]])
    loop = InnerLoop(InnerLoopConfig(radius=15.0, dt=0.05, feedforward=True), targets=script)
    state = run(loop, WorldState(0.0, p0, script.positions(0.0)), refs, 400)
    assert np.allclose(state.target_positions, [[40, 0, 0]])
    assert np.allclose(state.drone_positions[0], [40, 0, 10], atol=1e-3)
    # Paper law: no neighbour -> no input; the feedforward alone carries it along.
    assert np.allclose(state.drone_positions[1], [40, 200, 10], atol=1e-6)
    loop_pure = InnerLoop(InnerLoopConfig(radius=15.0, dt=0.05), targets=script)
    s2 = run(loop_pure, WorldState(0.0, p0, script.positions(0.0)), refs, 400)
    assert np.allclose(s2.drone_positions[1], p0[1])
    # Without feedforward the follower lags by v / (k * degree) = 2 m behind the car.
    assert s2.drone_positions[0, 0] == pytest.approx(38.0, abs=0.05)


def test_limits_are_respected():
    cfg = InnerLoopConfig(
        radius=50.0, dt=0.1, limits=DroneLimits(max_speed=3.0, altitude_band=(5.0, 20.0))
    )
    loop = InnerLoop(cfg)
    refs = AnchoredReferences.world(np.array([[100.0, 0, 50.0], [0.0, 0, -10.0]]))
    state = WorldState(0.0, np.array([[0.0, 0, 10], [0.0, 5, 10]]), np.zeros((0, 3)))
    for _ in range(100):
        new = loop.step(state, refs)
        speed = np.linalg.norm(new.drone_positions - state.drone_positions, axis=1) / 0.1
        assert np.all(speed <= 3.0 + 1e-9)
        assert np.all((new.drone_positions[:, 2] >= 5.0) & (new.drone_positions[:, 2] <= 20.0))
        state = new
    assert state.drone_positions[1, 2] == pytest.approx(5.0)
    assert state.drone_positions[0, 2] == pytest.approx(20.0)


def test_runs_are_reproducible_from_seed():
    rng = np.random.default_rng(5)
    p0 = rng.uniform(0, 20, (30, 3))
    refs = AnchoredReferences.world(rng.uniform(0, 20, (30, 3)))

    def go(seed):
        dist = Sum((ConstantWind((0.3, 0.0, 0.0)), RandomGusts(0.5, 1.0, seed=seed)))
        loop = InnerLoop(InnerLoopConfig(radius=5.0, dt=0.05), disturbance=dist)
        return run(loop, WorldState(0.0, p0, np.zeros((0, 3))), refs, 100).drone_positions

    assert np.array_equal(go(1), go(1))
    assert not np.allclose(go(1), go(2))


def test_bad_state_is_a_clear_error():
    with pytest.raises(ValueError, match="NaN"):
        WorldState(0.0, np.array([[0.0, np.nan, 1.0]]), np.zeros((0, 3)))
    loop = InnerLoop(InnerLoopConfig())
    state = WorldState(0.0, np.zeros((2, 3)), np.zeros((0, 3)))
    with pytest.raises(ValueError, match="references"):
        loop.step(state, AnchoredReferences.world(np.zeros((3, 3))))
    with pytest.raises(ValueError, match="dt"):
        InnerLoopConfig(dt=0.0)
    with pytest.raises(ValueError, match="max_speed"):
        DroneLimits(max_speed=-1.0)


@pytest.mark.parametrize("track_gps", [False, True])
def test_numba_and_numpy_backends_agree(track_gps):
    """The compiled Verlet-list kernel and the KD-tree path compute the same trajectory."""
    rng = np.random.default_rng(11)
    n = 600
    side = (n / (10 / (4 / 3 * np.pi))) ** (1 / 3)  # about 10 neighbours within r = 1
    p0 = rng.uniform(0, side, (n, 3))
    q = rng.uniform(0, side, (4, 3))
    script = TargetScript(
        tuple(WaypointPath.create([q[k], q[k] + [3.0, 0.0, 0.0]], speed=0.5) for k in range(4))
    )
    half = n // 2
    refs = AnchoredReferences(
        rng.normal(0, 0.3, (n, 3)),
        np.r_[np.full(half, -1), rng.integers(0, 2, n - half)],
        rng.uniform(0, side, (n, 3)),
        ((0, 1), (2,)),
    )
    states = []
    for backend in ("numpy", "numba"):
        cfg = InnerLoopConfig(
            radius=1.0,
            dt=0.05,
            backend=backend,
            track_gps=track_gps,
            feedforward=True,
            limits=DroneLimits(max_speed=2.0),
        )
        loop = InnerLoop(cfg, targets=script, disturbance=RandomGusts(0.2, 1.0, seed=3))
        states.append(run(loop, WorldState(0.0, p0, script.positions(0.0)), refs, 30))
        assert loop.last_info.substeps >= 1
    assert np.allclose(states[0].drone_positions, states[1].drone_positions, atol=1e-9)


def test_safety_filter_off_leaves_eq5_untouched_and_on_reports_its_work():
    """Without d_safe / band / geofence the step is plain eq. 5 (no totals); with them the
    loop reports the true least distance and the filter's corrections."""
    rng = np.random.default_rng(2)
    p0 = rng.uniform(0, 6, (20, 3))
    p0[:, 2] += 5.0
    refs = AnchoredReferences.world(rng.uniform(0, 6, (20, 3)) + [0, 0, 5])
    off = InnerLoop(InnerLoopConfig(radius=4.0, dt=0.05))
    state = run(off, WorldState(0.0, p0, np.zeros((0, 3))), refs, 40)
    assert off.safety.interventions == 0 and off.safety.min_separation == np.inf
    on = InnerLoop(InnerLoopConfig(radius=4.0, dt=0.05, limits=DroneLimits(d_safe=0.8)))
    least = np.inf
    s = WorldState(0.0, p0, np.zeros((0, 3)))
    for _ in range(40):
        s = on.step(s, refs)
        d = np.linalg.norm(s.drone_positions[:, None] - s.drone_positions[None], axis=2)
        least = min(least, d[np.triu_indices(20, 1)].min())
    assert on.safety.min_separation <= least + 1e-12
    assert least >= 0.8 * (1 - 1e-9) or on.safety.relaxed > 0
    assert on.last_info.correction_norm >= on.last_info.max_correction >= 0.0
    assert state.n_drones == 20

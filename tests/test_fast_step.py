"""The compiled small-swarm step (uavgent.inner.fast.step) equals the general step, and
InnerLoop.step dispatches to the general path where the kernel does not apply."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from uavgent.inner.disturbance import ConstantWind, Disturbance, NoDisturbance, RandomGusts, Sum
from uavgent.inner.fast.step import FAST_STEP_ENV
from uavgent.inner.references import AnchoredReferences
from uavgent.inner.targets import TargetScript, WaypointPath
from uavgent.inner.world import (
    DroneLimits,
    Faults,
    InnerLoop,
    InnerLoopConfig,
    Integrator,
    WorldState,
)


def _pair(cfg, targets=None, disturbance=None):
    return (
        InnerLoop(cfg, targets, disturbance, fast=True),
        InnerLoop(cfg, targets, disturbance, fast=False),
    )


def _assert_same_step(fast: InnerLoop, general: InnerLoop, state, refs, steps: int) -> None:
    """Both loops from ``state`` for ``steps`` steps: identical states and step info."""
    a = b = state
    for _ in range(steps):
        assert fast.fast_path_reason(a) is None
        a = fast.step(a, refs)
        b = general.step(b, refs)
        np.testing.assert_array_equal(a.drone_positions, b.drone_positions)
        np.testing.assert_array_equal(a.target_positions, b.target_positions)
        assert a.t == b.t and a.step_count == b.step_count
        assert fast.last_info == general.last_info
    assert fast.safety == general.safety


def _scripts(draw, nb: int) -> TargetScript | None:
    if nb == 0:
        return None
    paths = []
    for k in range(nb):
        w = draw(st.integers(1, 4))
        pts = np.asarray(
            draw(
                st.lists(
                    st.lists(st.floats(-30, 30), min_size=3, max_size=3), min_size=w, max_size=w
                )
            )
        )
        speed = draw(st.floats(0.5, 8.0))
        dwell = draw(st.sampled_from([0.0, 0.3]))
        paths.append(WaypointPath.create(pts, speed=speed, dwell=dwell, name=f"t{k}"))
    return TargetScript(tuple(paths))


@st.composite
def swarms(draw, filtered: bool):
    """A random small swarm, its references, targets, disturbance and inner-loop settings."""
    n = draw(st.integers(1, 10))
    nb = draw(st.integers(0, 3))
    seed = draw(st.integers(0, 2**31 - 1))
    rng = np.random.default_rng(seed)
    spread = draw(st.floats(1.0, 25.0))
    p = rng.uniform(-spread, spread, (n, 3)) + np.array([0.0, 0.0, 15.0])
    targets = _scripts(draw, nb)
    q = targets.positions(0.0) if targets is not None else np.zeros((0, 3))
    if nb and draw(st.booleans()):
        sets = tuple(
            tuple(sorted(set(rng.integers(0, nb, rng.integers(1, nb + 1)).tolist())))
            for _ in range(draw(st.integers(1, 3)))
        )
        idx = rng.integers(-1, len(sets), n)
        refs = AnchoredReferences(
            rng.uniform(-10, 10, (n, 3)), idx, rng.uniform(-20, 20, (n, 3)), sets
        )
        if draw(st.booleans()):
            refs = refs.with_gps(rng.random(n) < 0.5)
    else:
        refs = AnchoredReferences.world(rng.uniform(-20, 20, (n, 3)) + [0.0, 0.0, 15.0])
    limits = DroneLimits(
        max_speed=draw(st.sampled_from([None, 3.0, 12.0])),
        d_safe=draw(st.sampled_from([0.5, 2.0, None])) if filtered else None,
        altitude_band=draw(st.sampled_from([(2.0, 60.0), None])) if filtered else None,
        geofence=draw(st.sampled_from([((-40.0, -40.0, 0.0), (40.0, 40.0, 80.0)), None]))
        if filtered
        else None,
    )
    if filtered and not limits.filtered:
        limits = replace(limits, d_safe=1.0)
    dist = draw(
        st.sampled_from(
            [
                NoDisturbance(),
                ConstantWind((0.3, -0.2, 0.1)),
                RandomGusts(0.4, 0.7, seed % 1000),
                Sum((ConstantWind((0.3, 0.1, 0.0)), RandomGusts(0.3, 2.0, 3))),
            ]
        )
    )
    cfg = InnerLoopConfig(
        radius=draw(st.floats(3.0, 30.0)),
        gain=draw(st.floats(0.2, 3.0)),
        dt=draw(st.sampled_from([0.05, 0.1, 0.37])),
        feedforward=draw(st.booleans()),
        track_gps=draw(st.booleans()),
        limits=limits,
        safety_swirl=draw(st.sampled_from([0.0, 1.0])),
    )
    t0 = draw(st.sampled_from([0.0, 1.93, 7.5]))
    state = WorldState(t0, p, targets.positions(t0) if targets is not None else q)
    return cfg, targets, dist, state, refs


_SETTINGS = settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])


@_SETTINGS
@given(swarms(filtered=False))
def test_fast_step_equals_general_without_filter(case):
    cfg, targets, dist, state, refs = case
    _assert_same_step(*_pair(cfg, targets, dist), state, refs, steps=4)


@_SETTINGS
@given(swarms(filtered=True))
def test_fast_step_equals_general_with_safety_filter(case):
    cfg, targets, dist, state, refs = case
    _assert_same_step(*_pair(cfg, targets, dist), state, refs, steps=4)


def test_crowded_swarm_with_feedforward_and_filter_corrects_and_agrees():
    """A crowd converging on a moving target: the filter acts, sub-steps are re-planned."""
    rng = np.random.default_rng(5)
    n = 24
    p = rng.uniform(-6, 6, (n, 3)) + [0.0, 0.0, 10.0]
    car = TargetScript((WaypointPath.create([[0, 0, 0], [80, 0, 0]], speed=4.0),))
    refs = AnchoredReferences.tracking(
        rng.uniform(-2, 2, (n, 3)) + [0, 0, 10], np.zeros(n, np.int64), ((0,),)
    )
    cfg = InnerLoopConfig(
        radius=20.0,
        dt=0.05,
        gain=1.0,
        feedforward=True,
        limits=DroneLimits(max_speed=12.0, altitude_band=(2.0, 60.0), d_safe=1.5),
    )
    fast, general = _pair(cfg, car, Sum((ConstantWind((0.3, 0.1, 0.0)), RandomGusts(0.3, 2.0))))
    state = WorldState(0.0, p, car.positions(0.0))
    _assert_same_step(fast, general, state, refs, steps=60)
    assert fast.safety.interventions > 0
    assert max(fast.last_info.substep_sizes) < cfg.dt or fast.last_info.substeps == 1


def _plain():
    cfg = InnerLoopConfig(radius=5.0, dt=0.05, limits=DroneLimits(d_safe=0.5))
    p = np.array([[0.0, 0.0, 10.0], [1.0, 0.0, 10.0], [0.0, 2.0, 10.0]])
    return cfg, WorldState(0.0, p, np.zeros((0, 3))), AnchoredReferences.world(p + 1.0)


def test_dispatch_takes_the_kernel_for_a_plain_swarm():
    cfg, state, _ = _plain()
    assert InnerLoop(cfg).fast_path_reason(state) is None


class _Odd(Disturbance):
    @property
    def bound(self) -> float:
        return 0.1

    def value(self, t: float, n: int, d: int = 3) -> np.ndarray:
        return np.full((n, d), 0.1 * math.sin(t))


@pytest.mark.parametrize(
    ("change", "why"),
    [
        (lambda c: replace(c, integrator=Integrator.ZOH), "zero-order-hold"),
        (lambda c: replace(c, degree_normalised=True), "degree-normalised"),
        (lambda c: replace(c, backend="numba"), "compiled large-swarm"),
    ],
)
def test_dispatch_falls_back_for_settings_it_does_not_cover(change, why):
    cfg, state, refs = _plain()
    cfg = change(cfg)
    fast, general = _pair(cfg)
    assert why in fast.fast_path_reason(state)
    a, b = fast.step(state, refs), general.step(state, refs)
    np.testing.assert_array_equal(a.drone_positions, b.drone_positions)


def test_dispatch_falls_back_for_an_unknown_disturbance_and_2d_drones():
    cfg, state, _ = _plain()
    assert "disturbance" in InnerLoop(cfg, None, _Odd()).fast_path_reason(state)
    flat = WorldState(0.0, state.drone_positions[:, :2], np.zeros((0, 2)))
    cfg2 = replace(cfg, limits=DroneLimits())
    assert "3-D" in InnerLoop(cfg2).fast_path_reason(flat)
    ref2 = AnchoredReferences.world(flat.drone_positions + 1.0)
    a = InnerLoop(cfg2).step(flat, ref2)
    b = InnerLoop(cfg2, fast=False).step(flat, ref2)
    np.testing.assert_array_equal(a.drone_positions, b.drone_positions)


def test_dispatch_falls_back_under_faults_but_not_for_noise_only():
    cfg, state, refs = _plain()
    loop = InnerLoop(cfg)
    noisy = replace(state, faults=Faults.none(3, 0))
    assert loop.fast_path_reason(noisy) is None
    failed = Faults(np.array([True, False, False]), *([np.zeros(3, bool)] * 2), [], [])
    broken = replace(state, faults=failed)
    assert loop.fast_path_reason(broken) == "faults in force"
    a = loop.step(broken, refs)
    b = InnerLoop(cfg, fast=False).step(broken, refs)
    np.testing.assert_array_equal(a.drone_positions, b.drone_positions)
    assert a.drone_positions[0, 2] < state.drone_positions[0, 2]  # the failed drone descends


def test_dispatch_switches_off_by_flag_and_environment(monkeypatch):
    cfg, state, _ = _plain()
    assert "switched off" in InnerLoop(cfg, fast=False).fast_path_reason(state)
    monkeypatch.setenv(FAST_STEP_ENV, "0")
    assert FAST_STEP_ENV in InnerLoop(cfg).fast_path_reason(state)


def test_too_many_substeps_is_the_same_error_on_both_paths():
    cfg, state, refs = _plain()
    cfg = replace(cfg, gain=400.0, max_substeps=3)
    for loop in _pair(cfg):
        with pytest.raises(ValueError, match="sub-steps"):
            loop.step(state, refs)


def test_an_anchor_set_naming_a_missing_target_is_the_same_error():
    cfg, state, _ = _plain()
    bad = AnchoredReferences.tracking(np.zeros((3, 3)), np.zeros(3, np.int64), ((2,),))
    for loop in _pair(cfg):
        with pytest.raises(ValueError, match="does not exist"):
            loop.step(state, bad)


def test_dispatch_leaves_large_swarms_to_the_compiled_verlet_backend():
    cfg = InnerLoopConfig(radius=2.0, dt=0.05)
    p = np.random.default_rng(1).uniform(0, 60, (400, 3))
    big = WorldState(0.0, p, np.zeros((0, 3)))
    assert "large swarm" in InnerLoop(cfg).fast_path_reason(big)
    assert InnerLoop(cfg).fast_path_reason(replace(big, drone_positions=p[:399])) is None

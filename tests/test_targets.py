"""Tests of scripted target motion."""

from __future__ import annotations

import numpy as np
import pytest

from uavgent.inner.targets import TargetScript, WaypointPath


def test_piecewise_linear_with_dwell_and_uturn():
    path = WaypointPath.create(
        [[0, 0, 0], [10, 0, 0], [0, 0, 0]], speed=[2.0, 5.0], dwell=[1.0, 3.0, 0.0], name="car1"
    )
    s = TargetScript((path,))
    assert np.allclose(s.positions(0.5), [[0, 0, 0]])  # waits 1 s before leaving
    assert np.allclose(s.positions(3.5), [[5, 0, 0]])
    assert np.allclose(s.positions(6.0), [[10, 0, 0]])  # arrived at 6, stops until 9
    assert np.allclose(s.positions(8.9), [[10, 0, 0]])
    assert np.allclose(s.positions(10.0), [[5, 0, 0]])  # U-turn at 5 m/s
    assert np.allclose(s.positions(100.0), [[0, 0, 0]])
    assert np.allclose(s.velocities(3.5), [[2, 0, 0]])
    assert np.allclose(s.velocities(7.0), [[0, 0, 0]])
    assert np.allclose(s.velocities(10.0), [[-5, 0, 0]])
    assert path.end_time == pytest.approx(11.0)
    assert s.max_speed() == 5.0


def test_split_and_merge_and_stationary():
    common = [[0, 0, 0], [20, 0, 0]]
    cars = TargetScript(
        (
            WaypointPath.create([*common, [40, 0, 0]], speed=4.0),
            WaypointPath.create([*common, [20, 20, 0]], speed=4.0),
            WaypointPath.create([*common, [20, -20, 0], [20, 0, 0], [40, 0, 0]], speed=4.0),
            WaypointPath.stationary([5.0, 5.0, 0.0], name="person"),
        )
    )
    p = cars.positions(2.5)
    assert np.allclose(p[:3], [[10, 0, 0]] * 3)  # driving together
    p = cars.positions(10.0)
    assert np.linalg.norm(p[0] - p[1]) > 20  # split at the intersection
    assert np.allclose(cars.positions(25.0)[2], [40, 0, 0])  # came back and merged on the road
    assert np.allclose(cars.positions(1e4)[3], [5, 5, 0])
    assert cars.names[3] == "person" and cars.names[0] == "target1"


def test_invalid_paths_raise():
    with pytest.raises(ValueError, match="speed"):
        WaypointPath.create([[0, 0, 0], [1, 0, 0]], speed=0.0)
    with pytest.raises(ValueError, match="NaN"):
        WaypointPath.create([[0, 0, np.nan]])
    with pytest.raises(ValueError, match="dimensions"):
        TargetScript((WaypointPath.create([[0, 0, 0]]), WaypointPath.create([[0, 0]])))

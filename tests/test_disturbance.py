"""Tests of the bounded disturbance models."""

from __future__ import annotations

import numpy as np
import pytest

from uavgent.inner.disturbance import ConstantWind, NoDisturbance, RandomGusts, Sum


def test_gusts_bounded_deterministic_and_varying():
    g = RandomGusts(magnitude=0.7, correlation_time=0.5, seed=3)
    ts = np.linspace(0, 20, 801)
    vals = np.stack([g.value(t, 50) for t in ts])
    norms = np.linalg.norm(vals, axis=2)
    assert norms.max() <= 0.7 + 1e-12
    assert norms.max() > 0.5  # uses most of the ball
    again = np.stack([RandomGusts(0.7, 0.5, seed=3).value(t, 50) for t in ts[::-1]])[::-1]
    assert np.array_equal(vals, again)  # a pure function of (seed, t), any query order
    assert np.std(vals[:, 0, 0]) > 0.1
    assert np.abs(np.diff(vals, axis=0)).max() < 0.7 * 2 * (ts[1] - ts[0]) / 0.5 + 1e-9


def test_constant_wind_sum_and_bounds():
    w = ConstantWind((3.0, 4.0, 0.0))
    assert w.bound == pytest.approx(5.0)
    assert np.allclose(w.value(1.0, 2), [[3, 4, 0]] * 2)
    s = Sum((w, RandomGusts(1.0, seed=0), NoDisturbance()))
    assert s.bound == pytest.approx(6.0)
    assert np.linalg.norm(s.value(2.3, 10), axis=1).max() <= 6.0 + 1e-12
    with pytest.raises(ValueError):
        RandomGusts(magnitude=-1.0)
    with pytest.raises(ValueError):
        ConstantWind((np.nan, 0.0, 0.0))

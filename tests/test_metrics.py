"""Tests of formation-quality metrics."""

from __future__ import annotations

import numpy as np
import pytest

from uavgent.formations import circle_radius, formation_offsets
from uavgent.metrics import (
    FormationDeviation,
    centroid_error,
    circle_radius_error,
    formation_error,
    min_separation,
    spacing_cv,
)


def test_formation_error_is_assignment_invariant():
    slots = formation_offsets("grid", 9, 2.0, 10.0)
    rng = np.random.default_rng(0)
    perm = rng.permutation(9)
    fe = formation_error(slots[perm], slots)
    assert isinstance(fe, FormationDeviation)
    assert fe.rms == pytest.approx(0.0, abs=1e-12)
    assert np.array_equal(slots[fe.assignment], slots[perm])


def test_formation_error_values_and_shape_only():
    slots = formation_offsets("circle", 8, 2.0, 10.0)
    moved = slots + np.array([3.0, 4.0, 0.0])
    assert formation_error(moved, slots).rms == pytest.approx(5.0)
    assert formation_error(moved, slots, shape_only=True).rms == pytest.approx(0.0, abs=1e-9)
    bumped = slots.copy()
    bumped[0, 2] += 1.0
    fe = formation_error(bumped, slots)
    assert fe.max == pytest.approx(1.0) and fe.rms == pytest.approx(np.sqrt(1 / 8))
    with pytest.raises(ValueError):
        formation_error(slots[:3], slots)


def test_circle_metrics_on_regular_circle():
    c = np.array([10.0, -5.0, 0.0])
    pts = c + formation_offsets("circle", 12, 2.0, 8.0)
    rms, mx = circle_radius_error(pts, c, circle_radius(12, 2.0))
    assert rms == pytest.approx(0.0, abs=1e-9) and mx == pytest.approx(0.0, abs=1e-9)
    assert spacing_cv(pts) == pytest.approx(0.0, abs=1e-9)
    assert min_separation(pts) == pytest.approx(2.0)
    noisy = pts + np.random.default_rng(1).normal(0, 0.3, pts.shape)
    assert spacing_cv(noisy) > 0.05
    assert centroid_error(pts, c + [0, 0, 8.0]) == pytest.approx(0.0, abs=1e-9)


def test_degenerate_inputs():
    assert min_separation(np.zeros((1, 3))) == float("inf")
    assert min_separation(np.zeros((0, 3))) == float("inf")
    pts = np.array([[0.0, 0, 0], [3, 4, 0], [10, 0, 0]])
    assert min_separation(pts) == pytest.approx(5.0)
    assert min_separation(np.vstack([pts, pts[:1]])) == 0.0  # coinciding drones
    assert np.isnan(spacing_cv(np.zeros((1, 3)))) and np.isnan(spacing_cv(np.zeros((0, 3))))
    assert np.isnan(spacing_cv(np.zeros((4, 3))))  # all coincide: mean spacing 0
    assert np.isnan(centroid_error(np.zeros((0, 3)), np.zeros(3)))
    empty = formation_error(np.zeros((0, 3)), np.zeros((0, 3)))
    assert (empty.rms, empty.max, empty.assignment.size) == (0.0, 0.0, 0)

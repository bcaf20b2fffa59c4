"""Tests for uavgent.middle.assignment."""

from __future__ import annotations

import itertools
import tracemalloc

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from scipy.optimize import linear_sum_assignment
from scipy.spatial.distance import cdist

from uavgent.formations import formation_offsets
from uavgent.middle.assignment import DENSE_LIMIT, assign_groups, assign_slots, balanced_group_sizes

coord = st.floats(-100.0, 100.0, allow_nan=False, allow_infinity=False)


def point_sets(n_min: int, n_max: int, dim: int = 3):
    return st.integers(n_min, n_max).flatmap(lambda n: arrays(np.float64, (n, dim), elements=coord))


def total_travel(positions: np.ndarray, slots: np.ndarray, perm: np.ndarray) -> float:
    return float(np.linalg.norm(positions - slots[perm], axis=1).sum())


# ------------------------------------------------------------------ assign_slots


@settings(max_examples=150, deadline=None)
@given(data=st.data(), n=st.integers(0, 6))
def test_assign_slots_matches_brute_force(data, n):
    pos = data.draw(arrays(np.float64, (n, 3), elements=coord))
    slots = data.draw(arrays(np.float64, (n, 3), elements=coord))
    perm = assign_slots(pos, slots)
    assert perm.shape == (n,)
    assert perm.dtype.kind == "i"
    assert sorted(perm.tolist()) == list(range(n))
    cost = cdist(pos, slots) if n else np.zeros((0, 0))
    best = min(
        (sum(cost[i, p[i]] for i in range(n)) for p in itertools.permutations(range(n))),
        default=0.0,
    )
    assert total_travel(pos, slots, perm) == pytest.approx(best, rel=1e-9, abs=1e-9)


@settings(max_examples=50, deadline=None)
@given(n=st.integers(1, 60), seed=st.integers(0, 2**32 - 1))
def test_assign_slots_beats_random_permutations(n, seed):
    rng = np.random.default_rng(seed)
    pos = rng.uniform(-50, 50, (n, 3))
    slots = rng.uniform(-50, 50, (n, 3))
    perm = assign_slots(pos, slots)
    assert np.array_equal(np.sort(perm), np.arange(n))
    best = total_travel(pos, slots, perm)
    for _ in range(20):
        assert best <= total_travel(pos, slots, rng.permutation(n)) + 1e-9


def test_assign_slots_identity_and_shift():
    slots = np.array([[0.0, 0, 0], [10, 0, 0], [0, 10, 0], [10, 10, 5]])
    np.testing.assert_array_equal(assign_slots(slots, slots), np.arange(4))
    shuffled = slots[[2, 0, 3, 1]] + 0.1
    np.testing.assert_array_equal(assign_slots(shuffled, slots), [2, 0, 3, 1])


def test_assign_slots_empty():
    perm = assign_slots(np.zeros((0, 3)), np.zeros((0, 3)))
    assert perm.shape == (0,)
    assert perm.dtype.kind == "i"


@pytest.mark.parametrize(
    ("positions", "slots", "fragment"),
    [
        (np.zeros((3, 3)), np.zeros((4, 3)), "same shape"),
        (np.zeros((3, 3)), np.zeros((3, 2)), "same shape"),
        (np.zeros(3), np.zeros(3), "2-D"),
        (np.zeros((2, 3)), np.zeros((2, 3, 1)), "2-D"),
        (np.array([[np.nan, 0, 0]]), np.zeros((1, 3)), "NaN"),
        (np.zeros((1, 3)), np.array([[np.inf, 0, 0]]), "NaN or inf"),
    ],
)
def test_assign_slots_validation(positions, slots, fragment):
    with pytest.raises(ValueError, match=fragment):
        assign_slots(positions, slots)


# ------------------------------------------------------------------ balanced sizes


@settings(max_examples=200, deadline=None)
@given(n=st.integers(0, 10_000), g=st.integers(1, 200))
def test_balanced_group_sizes(n, g):
    sizes = balanced_group_sizes(n, g)
    assert sizes.shape == (g,)
    assert sizes.dtype.kind == "i"
    assert int(sizes.sum()) == n
    assert sizes.max() - sizes.min() <= 1
    assert np.all(np.diff(sizes) <= 0)  # first groups get the extra drones


def test_balanced_group_sizes_examples():
    np.testing.assert_array_equal(balanced_group_sizes(10, 3), [4, 3, 3])
    np.testing.assert_array_equal(balanced_group_sizes(2, 4), [1, 1, 0, 0])
    np.testing.assert_array_equal(balanced_group_sizes(0, 2), [0, 0])


@pytest.mark.parametrize(("n", "g"), [(5, 0), (-1, 2), (5, -1), (2.0, 1), (3, 1.5), (True, 1)])
def test_balanced_group_sizes_validation(n, g):
    with pytest.raises(ValueError):
        balanced_group_sizes(n, g)


# ------------------------------------------------------------------ assign_groups


@settings(max_examples=80, deadline=None)
@given(drones=point_sets(0, 40), centres=point_sets(1, 6))
def test_assign_groups_unbalanced_is_nearest(drones, centres):
    labels = assign_groups(drones, centres, balanced=False)
    assert labels.shape == (len(drones),)
    if len(drones):
        d = cdist(drones, centres)
        assert labels.min() >= 0 and labels.max() < len(centres)
        chosen = d[np.arange(len(drones)), labels]
        np.testing.assert_allclose(chosen, d.min(axis=1), rtol=1e-12, atol=1e-9)


@settings(max_examples=80, deadline=None)
@given(drones=point_sets(0, 40), centres=point_sets(1, 6))
def test_assign_groups_balanced_sizes(drones, centres):
    n, g = len(drones), len(centres)
    labels = assign_groups(drones, centres, balanced=True)
    assert labels.shape == (n,)
    counts = np.bincount(labels, minlength=g)
    np.testing.assert_array_equal(counts, balanced_group_sizes(n, g))


@settings(max_examples=60, deadline=None)
@given(data=st.data(), n=st.integers(0, 7), g=st.integers(1, 3))
def test_assign_groups_explicit_sizes_optimal(data, n, g):
    drones = data.draw(arrays(np.float64, (n, 3), elements=coord))
    centres = data.draw(arrays(np.float64, (g, 3), elements=coord))
    cuts = sorted(data.draw(st.lists(st.integers(0, n), min_size=g - 1, max_size=g - 1)))
    sizes = np.diff([0, *cuts, n])
    labels = assign_groups(drones, centres, balanced=False, sizes=sizes)
    np.testing.assert_array_equal(np.bincount(labels, minlength=g), sizes)
    # brute force over all labelings with these sizes
    d = cdist(drones, centres) if n else np.zeros((0, g))
    base = np.repeat(np.arange(g), sizes)
    best = min(
        (d[np.arange(n), list(p)].sum() for p in set(itertools.permutations(base))),
        default=0.0,
    )
    assert d[np.arange(n), labels].sum() == pytest.approx(best, rel=1e-9, abs=1e-9)


def test_assign_groups_balanced_splits_cluster():
    # 6 drones all near centre 0; balanced forces 2 per group, nearest keeps all in 0
    rng = np.random.default_rng(0)
    drones = rng.normal(0.0, 0.1, (6, 3))
    centres = np.array([[0.0, 0, 0], [100, 0, 0], [0, 100, 0]])
    assert np.all(assign_groups(drones, centres, balanced=False) == 0)
    np.testing.assert_array_equal(
        np.bincount(assign_groups(drones, centres, balanced=True), minlength=3), [2, 2, 2]
    )


def test_assign_groups_balanced_prefers_close_drones():
    drones = np.array([[0.0, 0, 0], [1, 0, 0], [9, 0, 0], [10, 0, 0]])
    centres = np.array([[10.0, 0, 0], [0, 0, 0]])
    np.testing.assert_array_equal(assign_groups(drones, centres, balanced=True), [1, 1, 0, 0])


@pytest.mark.parametrize(
    ("sizes", "fragment"),
    [
        ([2, 2], "sum"),
        ([4, -1], "nonnegative"),
        ([3], "shape"),
        ([1, 1, 1], "shape"),
        ([1.5, 1.5], "whole"),
        ([np.nan, 3], "whole"),
    ],
)
def test_assign_groups_bad_sizes(sizes, fragment):
    drones = np.zeros((3, 3))
    centres = np.array([[0.0, 0, 0], [1, 0, 0]])
    with pytest.raises(ValueError, match=fragment):
        assign_groups(drones, centres, balanced=True, sizes=np.array(sizes))


def test_assign_groups_float_whole_sizes_accepted():
    drones = np.zeros((3, 3))
    centres = np.array([[0.0, 0, 0], [1, 0, 0]])
    labels = assign_groups(drones, centres, balanced=True, sizes=np.array([1.0, 2.0]))
    np.testing.assert_array_equal(np.bincount(labels, minlength=2), [1, 2])


@pytest.mark.parametrize(
    ("drones", "centres", "fragment"),
    [
        (np.zeros((3, 3)), np.zeros((0, 3)), "at least one"),
        (np.zeros((3, 3)), np.zeros((2, 2)), "columns"),
        (np.zeros(3), np.zeros((2, 3)), "2-D"),
        (np.full((2, 3), np.nan), np.zeros((2, 3)), "NaN"),
    ],
)
@pytest.mark.parametrize("balanced", [True, False])
def test_assign_groups_validation(drones, centres, fragment, balanced):
    with pytest.raises(ValueError, match=fragment):
        assign_groups(drones, centres, balanced=balanced)


# -- large swarms: no N x N matrix ------------------------------------------------------------
class TestLargeSwarms:
    """Above DENSE_LIMIT the solvers keep memory O(N k) / O(N G) and stay near-optimal."""

    def test_near_formation_is_the_exact_optimum(self):
        rng = np.random.default_rng(3)
        n = DENSE_LIMIT + 500
        q = formation_offsets("grid", n, 2.0, 10.0)
        p = q + rng.normal(0, 0.3, q.shape)
        perm = assign_slots(p, q)
        assert sorted(perm.tolist()) == list(range(n))
        d = cdist(p, q)
        r, c = linear_sum_assignment(d)
        assert np.linalg.norm(p - q[perm], axis=1).sum() == pytest.approx(d[r, c].sum())

    def test_far_from_formation_is_near_optimal(self):
        rng = np.random.default_rng(4)
        n = DENSE_LIMIT + 500
        q = formation_offsets("circle", n, 2.0, 10.0)
        p = rng.uniform(-40, 40, (n, 3))
        perm = assign_slots(p, q)
        assert sorted(perm.tolist()) == list(range(n))
        d = cdist(p, q)
        r, c = linear_sum_assignment(d)
        assert np.linalg.norm(p - q[perm], axis=1).sum() <= 1.05 * d[r, c].sum()

    def test_groups_keep_capacities_and_are_near_optimal(self):
        rng = np.random.default_rng(5)
        n = DENSE_LIMIT + 301
        centres = np.array([[0.0, 0, 0], [300, 0, 0], [0, 300, 0]])
        p = rng.uniform(-100, 400, (n, 3))
        lab = assign_groups(p, centres, balanced=True)
        sizes = np.bincount(lab, minlength=3)
        assert sorted(sizes.tolist()) == sorted(balanced_group_sizes(n, 3).tolist())
        slots = np.repeat(np.arange(3), sizes)
        d = cdist(p, centres[slots])
        r, c = linear_sum_assignment(d)
        assert np.linalg.norm(p - centres[lab], axis=1).sum() <= 1.02 * d[r, c].sum()

    def test_100k_drones_without_an_n_by_n_matrix(self):
        rng = np.random.default_rng(6)
        n = 100_000
        q = formation_offsets("grid", n, 2.0, 10.0)
        p = q + rng.normal(0, 0.5, q.shape)
        tracemalloc.start()
        perm = assign_slots(p, q)
        lab = assign_groups(p, np.array([[0.0, 0, 0], [50, 0, 0]]), balanced=True)
        peak = tracemalloc.get_traced_memory()[1]
        tracemalloc.stop()
        assert np.unique(perm).size == n and np.bincount(lab).tolist() == [50_000, 50_000]
        assert peak < 500e6  # an N x N float matrix would be 80 GB

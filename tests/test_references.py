"""Tests of anchored references."""

from __future__ import annotations

import numpy as np
import pytest

from uavgent.inner.references import AnchoredReferences


def test_world_and_centroid_anchors():
    offsets = np.array([[1.0, 0, 10], [0, 1.0, 10], [0, 0, 5]])
    refs = AnchoredReferences(
        offsets,
        np.array([0, 1, -1]),
        np.array([[0, 0, 0], [0, 0, 0], [7.0, 7, 0]]),
        ((0, 1, 2), (2,)),
    )
    q = np.array([[0.0, 0, 0], [3.0, 0, 0], [6.0, 3, 0]])
    assert np.allclose(refs.positions(q), [[4, 1, 10], [6, 4, 10], [7, 7, 5]])
    v = np.array([[1.0, 0, 0], [1.0, 0, 0], [4.0, 0, 0]])
    assert np.allclose(refs.velocities(v), [[2, 0, 0], [4, 0, 0], [0, 0, 0]])
    assert refs.world_anchored.tolist() == [False, False, True]


def test_replace_rows_merges_anchor_sets():
    a = AnchoredReferences.tracking(np.zeros((3, 3)), np.array([0, 0, 0]), ((0, 1),))
    b = AnchoredReferences.tracking(np.ones((3, 3)), np.array([0, 1, 1]), ((0, 1), (1,)))
    c = a.replace_rows(np.array([2]), b)
    q = np.array([[0.0, 0, 0], [2.0, 0, 0]])
    assert np.allclose(c.positions(q), [[1, 0, 0], [1, 0, 0], [3, 1, 1]])


def test_invalid_references_raise():
    with pytest.raises(ValueError, match="anchor_index"):
        AnchoredReferences.tracking(np.zeros((1, 3)), np.array([2]), ((0,),))
    refs = AnchoredReferences.tracking(np.zeros((1, 3)), np.array([0]), ((4,),))
    with pytest.raises(ValueError, match="does not exist"):
        refs.positions(np.zeros((2, 3)))
    with pytest.raises(ValueError, match="NaN"):
        AnchoredReferences.world(np.array([[np.nan, 0, 0]]))

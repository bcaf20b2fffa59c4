"""Unit tests of the search planner."""

from __future__ import annotations

import numpy as np
import pytest

from uavgent.intent import SearchRegion
from uavgent.middle.search import SearchConfig, SearchPlanner, footprint_radius


def planner(strategy="coverage", p=1.0, region=None, n=4):
    region = region or SearchRegion.box(0.0, 0.0, 100.0, 60.0)
    return SearchPlanner(
        region,
        n,
        10.0,
        SearchConfig(sensing_radius=15.0, strategy=strategy, detect_probability=p),
        np.random.default_rng(0),
    )


def test_footprint_and_cells_cover_region():
    assert footprint_radius(15.0, 10.0) == pytest.approx(np.sqrt(125.0))
    with pytest.raises(ValueError, match="altitude"):
        footprint_radius(10.0, 12.0)
    pl = planner()
    assert np.all(pl.region.contains(pl.cells))
    # every point of the region is within half a cell diagonal of some cell centre
    pts = pl.region.sample_uniform(2000, np.random.default_rng(1))
    d = pl._tree.query(pts)[0]
    assert d.max() <= pl.cell_size / np.sqrt(2) + 1e-9
    assert pl.clear_radius > 0 and pl.arrival_tolerance < pl.clear_radius


def test_coverage_waypoints_are_distinct_uncleared_cells_in_own_strip():
    pl = planner()
    p = np.zeros((4, 3))
    wps = pl.assign(np.arange(4), p)
    assert len({tuple(w) for w in wps}) == 4
    idx = pl._tree.query(wps)[1]
    assert np.allclose(pl.cells[idx], wps)
    assert sorted(pl.strip[idx].tolist()) == [0, 1, 2, 3]
    # clearing cells takes them out of the candidate set
    pl.update_coverage(np.column_stack([wps, np.full(4, 10.0)]))
    assert pl.cleared[idx].all()
    again = pl.assign(np.arange(4), np.column_stack([wps, np.full(4, 10.0)]))
    assert not pl.cleared[pl._tree.query(again)[1]].any()


def test_sweep_clears_region_then_expand():
    pl = planner(n=2)
    p = np.zeros((2, 3)) + [0, 0, 10.0]
    for _ in range(500):
        if pl.region_cleared:
            break
        arrived = np.flatnonzero(pl.arrived(p))
        pl.assign(arrived, p)
        # fly straight to the waypoint, scanning every metre
        for i in range(2):
            a, b = p[i, :2].copy(), pl.waypoints[i]
            for s in np.linspace(0, 1, max(2, int(np.linalg.norm(b - a)) + 1)):
                pl.update_coverage(np.array([[*(a + s * (b - a)), 10.0]]))
            p[i, :2] = b
    assert pl.region_cleared and pl.fraction_cleared == 1.0
    n_old = len(pl.cells)
    assert pl.expand()
    assert len(pl.cells) > n_old and 0 < pl.fraction_cleared < 1.0  # old ground stays cleared
    imperfect = planner(p=0.5)
    imperfect.cleared[:] = True
    imperfect.expand()
    assert imperfect.fraction_cleared == 0.0  # canopy: search the old ground again


def test_random_strategy_and_detection():
    pl = planner("random")
    wps = pl.assign(np.arange(4), np.zeros((4, 3)))
    assert np.all(pl.region.contains(wps))
    person = np.array([50.0, 30.0, 0.0])
    drones = np.array([[50.0, 30.0, 10.0], [90.0, 50.0, 10.0]])
    assert pl.scan(drones, person).tolist() == [0]
    canopy = planner(p=0.3)
    hits = sum(canopy.scan(drones, person).size for _ in range(1000))
    assert 220 < hits < 380  # per-scan detection probability under canopy


def test_config_validation():
    with pytest.raises(ValueError):
        SearchConfig(detect_probability=0.0)
    with pytest.raises(ValueError):
        SearchConfig(strategy="spiral")


def test_drones_idle_when_nothing_is_left_to_search():
    pl = planner(n=3)
    pl.cleared[:] = True
    p = np.array([[5.0, 5.0, 10.0], [50.0, 30.0, 10.0], [90.0, 50.0, 10.0]])
    pl.assign(np.arange(3), p)
    assert np.allclose(pl.waypoints, p[:, :2]) and pl.idle.all()
    assert not pl.arrived(p).any()  # no endless clear/reassign loop while waiting
    pl.expand()
    assert not pl.idle.any() and pl.arrived(p).all()  # fresh waypoints are due

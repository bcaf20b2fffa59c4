"""Range-limited target search (paper §3.2): waypoints, coverage, detection, expansion.

The region is tiled with square cells smaller than a drone's sensing footprint (the disc on
the ground within the sensing radius at the search altitude); a scan clears the cells that lie
wholly inside the footprint, so a cleared cell really was seen.  Drones scan periodically
along their paths and on reaching their waypoint.  The *coverage* strategy gives each drone
a strip of the region and sends it to the nearest uncleared cell of its strip (then of
anywhere), unvisited cells first, flying straight legs along the strip; the *random*
strategy draws uniform waypoints in the region, the paper's baseline.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

import numpy as np
from scipy.optimize import linear_sum_assignment
from scipy.spatial import cKDTree

__all__ = ["SearchConfig", "SearchPlanner", "footprint_radius"]

Strategy = Literal["coverage", "random"]

CELL_FACTOR = 1.2
"""Cell side in units of the footprint radius (a cell is cleared from ``0.15`` of it)."""


@dataclass(frozen=True)
class SearchConfig:
    """Search settings.

    Attributes
    ----------
    sensing_radius : float
        3-D detection range of a drone's sensor (m).
    detect_probability : float
        Probability that one scan of a person within range detects them (canopy).
    scan_period : float
        Time between scans (s).
    arrival_tolerance : float
        Distance to its waypoint at which a drone has arrived (m).
    strategy : {"coverage", "random"}
    expansion_factor : float
        Linear scale applied to the region, about its centroid, when it is cleared.
    max_expansions : int
    """

    sensing_radius: float = 15.0
    detect_probability: float = 1.0
    scan_period: float = 0.1
    arrival_tolerance: float = 1.5
    strategy: Strategy = "coverage"
    expansion_factor: float = 1.8
    max_expansions: int = 3

    def __post_init__(self) -> None:
        if not (self.sensing_radius > 0 and math.isfinite(self.sensing_radius)):
            raise ValueError(f"sensing_radius must be > 0 m, got {self.sensing_radius}")
        if not (0 < self.detect_probability <= 1):
            raise ValueError(f"detect_probability must be in (0, 1], got {self.detect_probability}")
        if self.strategy not in ("coverage", "random"):
            raise ValueError(f"search strategy must be coverage or random, got {self.strategy!r}")
        if not self.expansion_factor > 1:
            raise ValueError(f"expansion_factor must be > 1, got {self.expansion_factor}")


def footprint_radius(sensing_radius: float, height: float) -> float:
    """Ground radius (m) seen from ``height`` m with a 3-D ``sensing_radius`` (m)."""
    if height >= sensing_radius:
        raise ValueError(
            f"search altitude {height:.1f} m is at or above the sensing radius "
            f"{sensing_radius:.1f} m: nothing on the ground can be detected"
        )
    return math.sqrt(sensing_radius**2 - height**2)


class SearchPlanner:
    """Waypoints and coverage bookkeeping over a search region.

    Parameters
    ----------
    region : object with ``contains(points (N, 2)) -> (N,) bool`` and ``bounds()``
        ``(xmin, ymin, xmax, ymax)`` in metres, and ``expanded(factor)``.
    n_drones : int
    altitude : float
        Search altitude above the ground (m).
    config : SearchConfig
    rng : numpy.random.Generator
        Used by the random strategy and for detections.
    """

    def __init__(
        self, region, n_drones: int, altitude: float, config: SearchConfig, rng: np.random.Generator
    ) -> None:
        self.config = config
        self.altitude = float(altitude)
        self.footprint = footprint_radius(config.sensing_radius, self.altitude)
        self.rng = rng
        self.n_drones = n_drones
        self.waypoints = np.full((n_drones, 2), np.nan)
        self.reassignments = 0
        self.expansions = 0
        self._set_region(region, previous=None)

    # -- region and cells ----------------------------------------------------------------
    def _set_region(self, region, previous) -> None:
        self.region = region
        cell = CELL_FACTOR * self.footprint
        xmin, ymin, xmax, ymax = region.bounds()
        nx = max(1, math.ceil((xmax - xmin) / cell))
        ny = max(1, math.ceil((ymax - ymin) / cell))
        sx, sy = (xmax - xmin) / nx, (ymax - ymin) / ny
        xs = xmin + (np.arange(nx) + 0.5) * sx
        ys = ymin + (np.arange(ny) + 0.5) * sy
        # a cell is cleared when it lies wholly inside the footprint at a scan
        self.clear_radius = self.footprint - 0.5 * math.hypot(sx, sy)
        self.arrival_tolerance = min(self.config.arrival_tolerance, 0.9 * self.clear_radius)
        gx, gy = np.meshgrid(xs, ys, indexing="ij")
        gi, gj = np.meshgrid(np.arange(nx), np.arange(ny), indexing="ij")
        centres = np.column_stack([gx.ravel(), gy.ravel()])
        ij = np.column_stack([gi.ravel(), gj.ravel()])
        # keep every cell that overlaps the region: centre or a corner inside it
        inside = np.asarray(region.contains(centres), dtype=bool)
        for cx, cy in ((-0.5, -0.5), (-0.5, 0.5), (0.5, -0.5), (0.5, 0.5)):
            inside |= np.asarray(region.contains(centres + [cx * sx, cy * sy]), dtype=bool)
        if not inside.any():  # a sliver thinner than a cell: the cell nearest its centroid
            inside[np.argmin(np.linalg.norm(centres - np.asarray(region.centroid()), axis=1))] = (
                True
            )
        self.cells = centres[inside]
        self.cell_ij = ij[inside]
        self._grid = np.full((xs.size, ys.size), -1, dtype=np.int64)
        self._grid[self.cell_ij[:, 0], self.cell_ij[:, 1]] = np.arange(len(self.cells))
        self.cell_size = max(sx, sy)
        self._tree = cKDTree(self.cells)
        self.cleared = np.zeros(len(self.cells), dtype=bool)
        if previous is not None and self.config.detect_probability >= 1.0:
            # a perfect sensor has really cleared the old region; an imperfect one (canopy)
            # may have missed the person there, so the whole new region is searched again
            self.cleared |= np.asarray(previous.contains(self.cells), dtype=bool)
        self.strip = self._strips()
        self.waypoints[:] = np.nan
        self.idle = np.zeros(self.n_drones, dtype=bool)

    def _strips(self) -> np.ndarray:
        """(C,) strip index of each cell: equal-count strips along the longer axis."""
        xmin, ymin, xmax, ymax = self.region.bounds()
        axis = 0 if (xmax - xmin) >= (ymax - ymin) else 1
        self.leg_axis = 1 - axis
        order = np.argsort(self.cells[:, axis], kind="stable")
        strip = np.empty(len(self.cells), dtype=np.int64)
        strip[order] = np.arange(len(self.cells)) * self.n_drones // max(len(self.cells), 1)
        return strip

    def expand(self) -> bool:
        """Grow the region by ``expansion_factor``; False when no expansion is left."""
        if self.expansions >= self.config.max_expansions:
            return False
        old = self.region
        self.expansions += 1
        self._set_region(old.expanded(self.config.expansion_factor), previous=old)
        return True

    @property
    def fraction_cleared(self) -> float:
        return float(self.cleared.mean()) if self.cleared.size else 1.0

    @property
    def region_cleared(self) -> bool:
        return bool(self.cleared.all())

    # -- per-step updates ----------------------------------------------------------------
    def update_coverage(self, drone_positions: np.ndarray) -> None:
        """Clear the cells wholly inside the footprint of the scanning drones (k, 3) m."""
        hits = self._tree.query_ball_point(drone_positions[:, :2], self.clear_radius)
        for h in hits:
            if h:
                self.cleared[h] = True

    def arrived(self, drone_positions: np.ndarray) -> np.ndarray:
        """(Na,) bool: drones within the arrival tolerance of their waypoint (or without one)."""
        d = np.linalg.norm(drone_positions[:, :2] - self.waypoints, axis=1)
        return (np.isnan(d) | (d <= self.arrival_tolerance)) & ~self.idle

    def assign(self, drones: np.ndarray, drone_positions: np.ndarray) -> np.ndarray:
        """Give each drone in ``drones`` a new waypoint; returns their waypoints (k, 2) m."""
        drones = np.asarray(drones, dtype=np.int64)
        if drones.size == 0:
            return np.zeros((0, 2))
        if self.config.strategy == "random":
            self.waypoints[drones] = self._random_points(drones.size)
            return self.waypoints[drones]
        taken = (
            self._tree.query(self.waypoints[~np.isnan(self.waypoints[:, 0])])[1]
            if np.any(~np.isnan(self.waypoints[:, 0]))
            else np.zeros(0, dtype=np.int64)
        )
        free = ~self.cleared
        free[np.asarray(taken, dtype=np.int64)] = False
        if not free.any():
            free = ~self.cleared
        if not free.any():
            # nothing left to search: hold here (idle) until the supervisor expands the region
            self.waypoints[drones] = drone_positions[drones, :2]
            self.idle[drones] = True
            return self.waypoints[drones]
        cand = np.flatnonzero(free)
        # Prefer a drone's own strip; pay a large penalty for cells of other strips.
        cost = np.linalg.norm(drone_positions[drones, None, :2] - self.cells[None, cand], axis=2)
        own = self.strip[cand][None, :] == (drones[:, None] % self.n_drones)
        cost = cost + np.where(own, 0.0, 1e6)
        if cand.size >= drones.size:
            rows, cols = linear_sum_assignment(cost)
            chosen = dict(zip(drones[rows].tolist(), cand[cols].tolist(), strict=True))
        else:
            chosen = dict(zip(drones.tolist(), cand[np.argmin(cost, axis=1)].tolist(), strict=True))
        claimed = set(chosen.values())
        for i, c in chosen.items():
            end = self._leg_end(c, drone_positions[i, :2], claimed)
            claimed.add(end)
            self.waypoints[i] = self.cells[end]
        return self.waypoints[drones]

    def _leg_end(self, cell: int, drone_xy: np.ndarray, claimed: set[int]) -> int:
        """Far end of the run of uncleared cells from ``cell`` along the leg axis.

        A drone already at ``cell`` flies the whole run in one straight leg at full speed,
        its periodic scans clearing the cells it passes; a drone far from ``cell`` goes
        there first.
        """
        if np.linalg.norm(self.cells[cell] - drone_xy) > 1.5 * self.cell_size:
            return cell
        a = self.leg_axis
        ij = self.cell_ij[cell].copy()
        here = drone_xy[a] - self.cells[cell, a]
        best = cell
        for step in (-1, 1) if here > 0 else (1, -1):
            k, end = ij.copy(), cell
            while True:
                k[a] += step
                if not (0 <= k[a] < self._grid.shape[a]):
                    break
                nxt = int(self._grid[k[0], k[1]])
                if (
                    nxt < 0
                    or self.cleared[nxt]
                    or nxt in claimed
                    or self.strip[nxt] != self.strip[cell]
                ):
                    break
                end = nxt
            if end != cell:
                best = end
                break
        return best

    def _random_points(self, k: int) -> np.ndarray:
        xmin, ymin, xmax, ymax = self.region.bounds()
        out = np.empty((0, 2))
        while out.shape[0] < k:
            pts = self.rng.uniform([xmin, ymin], [xmax, ymax], size=(4 * k, 2))
            out = np.vstack([out, pts[np.asarray(self.region.contains(pts), dtype=bool)]])
        return out[:k]

    def scan(self, drone_positions: np.ndarray, person: np.ndarray) -> np.ndarray:
        """Drones (indices) that detect the person (3,) m in this scan."""
        d = np.linalg.norm(drone_positions - person[None, :], axis=1)
        in_range = np.flatnonzero(d <= self.config.sensing_radius)
        if in_range.size == 0:
            return in_range
        hit = self.rng.random(in_range.size) < self.config.detect_probability
        return in_range[hit]

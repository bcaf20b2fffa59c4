"""Anchored drone references.

Each drone's enforced reference is an offset from an *anchor*:

- a world point (stationary formation, search waypoint), observed by GPS; or
- the centroid of a set of targets (track mode; a single target is a set of one).

A track reference therefore moves with its targets while the formation holds, so the
edge-relative reference ``z^r`` stays constant between supervision checks (assumption A1).
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field, replace

import numpy as np

__all__ = ["AnchoredReferences"]

WORLD = -1
"""Anchor index of a world-frame (GPS) anchor."""


@dataclass(frozen=True)
class AnchoredReferences:
    """References ``p^r_i = anchor_i(t) + offset_i`` for ``Na`` drones.

    Attributes
    ----------
    offsets : (Na, d) float, metres
        Offset of each drone from its anchor.
    anchor_index : (Na,) int
        Index into ``anchor_sets``, or ``-1`` for a world anchor.
    world_points : (Na, d) float, metres
        Anchor point of world-anchored drones (ignored for the others).
    anchor_sets : tuple of tuple of int
        Target index sets; the anchor of set ``s`` is the centroid of its targets.
    gps : (Na,) bool or None
        Target-anchored drones that also get a virtual GPS edge to their reference: the
        supervisor broadcasts the target estimate to drones that observe no target, directly
        or through neighbours, so they can rendezvous.  World-anchored drones always have it.
    """

    offsets: np.ndarray
    anchor_index: np.ndarray
    world_points: np.ndarray
    anchor_sets: tuple[tuple[int, ...], ...] = field(default=())
    gps: np.ndarray | None = None

    def __post_init__(self) -> None:
        n, d = np.shape(self.offsets)
        if np.shape(self.anchor_index) != (n,) or np.shape(self.world_points) != (n, d):
            raise ValueError("offsets, anchor_index and world_points disagree on the drone count")
        idx = np.asarray(self.anchor_index)
        if idx.size and (idx.min() < WORLD or idx.max() >= len(self.anchor_sets)):
            raise ValueError(
                f"anchor_index must be -1 or in [0, {len(self.anchor_sets)}), got "
                f"[{idx.min()}, {idx.max()}]"
            )
        for s in self.anchor_sets:
            if len(s) == 0:
                raise ValueError("an anchor set must name at least one target")
        if not (np.all(np.isfinite(self.offsets)) and np.all(np.isfinite(self.world_points))):
            raise ValueError("references contain NaN/inf")

    @classmethod
    def world(cls, points: np.ndarray) -> AnchoredReferences:
        """All drones anchored at world points ``points`` (Na, d), zero offsets."""
        p = np.asarray(points, dtype=float)
        return cls(np.zeros_like(p), np.full(p.shape[0], WORLD, dtype=np.int64), p.copy())

    @classmethod
    def tracking(
        cls,
        offsets: np.ndarray,
        anchor_index: np.ndarray,
        anchor_sets: tuple[tuple[int, ...], ...],
    ) -> AnchoredReferences:
        """Drones anchored at target-set centroids with the given offsets (Na, d)."""
        o = np.asarray(offsets, dtype=float)
        return cls(
            o, np.asarray(anchor_index, dtype=np.int64), np.zeros_like(o), tuple(anchor_sets)
        )

    @property
    def n_drones(self) -> int:
        return int(self.offsets.shape[0])

    @functools.cached_property
    def world_anchored(self) -> np.ndarray:
        """(Na,) bool: drones whose anchor is a world point (read-only)."""
        out = np.asarray(self.anchor_index) == WORLD
        out.flags.writeable = False
        return out

    @functools.cached_property
    def _tracked(self) -> tuple[np.ndarray, np.ndarray]:
        """Rows of the target-anchored drones and their anchor sets (int arrays): a gather by
        index is ~3x faster than by boolean mask at 10 000 drones."""
        rows = np.flatnonzero(~self.world_anchored)
        return rows, np.asarray(self.anchor_index)[rows]

    @property
    def gps_edges(self) -> np.ndarray:
        """(Na,) bool: drones with a virtual GPS edge (world anchors and ``gps`` drones)."""
        if self.gps is None:
            return self.world_anchored.copy()
        return self.world_anchored | np.asarray(self.gps, dtype=bool)

    def with_gps(self, mask: np.ndarray | None) -> AnchoredReferences:
        """Same references with the GPS-rendezvous mask (Na,) bool replaced."""
        return replace(self, gps=None if mask is None else np.asarray(mask, dtype=bool))

    @functools.cached_property
    def _centroid_plan(self) -> tuple[np.ndarray, np.ndarray, tuple, int, int]:
        """How :meth:`anchor_positions` sums the anchor sets: ``members`` (S, K) int (each
        set's targets, padded with its first), ``counts`` (S, 1) float, for every column
        ``c >= 1`` the sets that have a ``c``-th member (``None``: all of them), and the least
        and largest target index named."""
        sets = self.anchor_sets
        k = max(len(s) for s in sets)
        members = np.array([s + (s[0],) * (k - len(s)) for s in sets], dtype=np.intp)
        sizes = np.array([len(s) for s in sets])
        later = tuple(
            None if bool(np.all(sizes > c)) else np.flatnonzero(sizes > c) for c in range(1, k)
        )
        counts = sizes.astype(float)[:, None]
        return members, counts, later, int(members.min()), int(members.max())

    def _centroids(self, q: np.ndarray) -> np.ndarray:
        """(..., S, d) centroid of every anchor set of targets ``q`` (..., Nb, d): the sum of
        the members in set order divided by the count, which is what ``q[list(s)].mean(axis=0)``
        computes (numpy's axis-0 reduction starts from ``0.0`` -- hence ``-0.0`` members sum
        to ``+0.0`` -- and adds the rows one after another), bit for bit, for all sets (and
        all leading frames) at once."""
        members, counts, later, lo, hi = self._centroid_plan
        nb = q.shape[-2]
        if hi >= nb or lo < 0:
            for s in self.anchor_sets:
                if max(s) >= nb or min(s) < 0:
                    raise ValueError(f"anchor set {s} names a target that does not exist")
        acc = q[..., members[:, 0], :]
        acc += 0.0  # the reduction's start: 0.0 + x (only the sign of a zero can change)
        for c, sets in enumerate(later, start=1):
            if sets is None:
                acc += q[..., members[:, c], :]
            else:
                acc[..., sets, :] += q[..., members[sets, c], :]
        acc /= counts
        return acc

    def anchor_positions(self, target_positions: np.ndarray) -> np.ndarray:
        """(Na, d) anchor of every drone given target positions (Nb, d), metres."""
        q = np.asarray(target_positions, dtype=float)
        out = np.array(self.world_points, dtype=float, copy=True)
        if self.anchor_sets:
            rows, sets = self._tracked
            out[rows] = self._centroids(q)[sets]
        return out

    def positions_over(self, target_positions: np.ndarray) -> np.ndarray:
        """(F, Na, d) reference positions (m) at ``F`` instants of target positions
        (F, Nb, d): :meth:`positions` of every frame, the same numbers, in one array pass."""
        q = np.asarray(target_positions, dtype=float)
        if q.ndim != 3:
            raise ValueError(f"target positions over frames must be (F, Nb, d), got {q.shape}")
        out = np.repeat(np.asarray(self.world_points, dtype=float)[None], q.shape[0], axis=0)
        if self.anchor_sets:
            rows, sets = self._tracked
            out[:, rows] = self._centroids(q)[:, sets]
        out += self.offsets
        return out

    def velocities(self, target_velocities: np.ndarray) -> np.ndarray:
        """(Na, d) reference velocities ``dp^r/dt`` in m/s given target velocities (Nb, d).

        Offsets and world points are held constant, so a reference moves with its anchor.
        """
        v = self.anchor_positions(target_velocities)
        v[self.world_anchored] = 0.0
        return v

    def positions(self, target_positions: np.ndarray) -> np.ndarray:
        """(Na, d) reference positions ``p^r`` in metres at the given target positions."""
        return self.anchor_positions(target_positions) + self.offsets

    def replace_rows(self, rows: np.ndarray, other: AnchoredReferences) -> AnchoredReferences:
        """New references with ``rows`` taken from ``other`` (same drone count)."""
        rows = np.asarray(rows)
        sets = list(self.anchor_sets)
        remap = []
        for s in other.anchor_sets:
            if s not in sets:
                sets.append(s)
            remap.append(sets.index(s))
        remap_arr = np.asarray(remap, dtype=np.int64)
        idx = np.array(self.anchor_index, copy=True)
        src = other.anchor_index[rows]
        idx[rows] = np.where(src == WORLD, WORLD, remap_arr[np.maximum(src, 0)] if remap else -1)
        off = np.array(self.offsets, copy=True)
        off[rows] = other.offsets[rows]
        wp = np.array(self.world_points, copy=True)
        wp[rows] = other.world_points[rows]
        return AnchoredReferences(off, idx, wp, tuple(sets))

"""Local re-anchoring between checks (paper Phase II), on the drone's own observations."""

from __future__ import annotations

import math

import numpy as np

from uavgent.inner.references import AnchoredReferences

__all__ = ["diverged_sets", "local_reassignment", "set_spread"]


def set_spread(target_positions: np.ndarray, members: tuple[int, ...]) -> float:
    """Horizontal spread (m) of one target set: the largest pairwise x-y distance.

    Exactly ``scipy.spatial.distance.pdist(target_positions[list(members), :2]).max()``
    (0.0 for fewer than two members), bit for bit: the same ``sqrt(dx*dx + dy*dy)`` per pair,
    NaN when any pair is NaN (a target position not observed); in Python floats, since a set
    has a handful of members and this runs at every step (~1 µs instead of ~25 µs).

    Parameters
    ----------
    target_positions : (M, >=2) float array, m
    members : indices into ``target_positions``
    """
    if len(members) < 2:
        return 0.0
    return _spread(target_positions[list(members), :2].tolist())


def _spread(xy: list) -> float:
    """:func:`set_spread` of the member rows ``xy`` (list of ``[x, y]`` Python floats)."""
    best = -math.inf
    sqrt = math.sqrt
    for a in range(len(xy) - 1):
        xa, ya = xy[a]
        for xb, yb in xy[a + 1 :]:
            dx, dy = xa - xb, ya - yb
            d = sqrt(dx * dx + dy * dy)
            if d != d:  # NaN: numpy's max propagates it
                return math.nan
            if d > best:  # max(best, d)
                best = d
    return best


def diverged_sets(
    sets: tuple[tuple[int, ...], ...], target_positions: np.ndarray, threshold: float
) -> list[int]:
    """Indices of the target ``sets`` whose :func:`set_spread` exceeds ``threshold`` (m)."""
    out: list[int] = []
    xy = None
    for k, members in enumerate(sets):
        if len(members) < 2:
            continue
        if xy is None:
            q = target_positions
            if type(q) is not np.ndarray or q.ndim != 2 or q.dtype is not _FLOAT64:
                q = np.asarray(q)
                return [
                    k for k, s in enumerate(sets) if len(s) > 1 and set_spread(q, s) > threshold
                ]
            xy = q[:, :2].tolist()  # one conversion for all sets
        try:
            rows = [xy[i] for i in members]  # negative: from the end, as numpy's index
        except IndexError:
            n = len(xy)
            bad = next(i for i in members if not -n <= i < n)
            raise IndexError(f"index {bad} is out of bounds for axis 0 with size {n}") from None
        if len(rows) == 3:  # the usual set of three, _spread inline (the same operations)
            (xa, ya), (xb, yb), (xc, yc) = rows
            dx, dy = xa - xb, ya - yb
            d1 = math.sqrt(dx * dx + dy * dy)
            dx, dy = xa - xc, ya - yc
            d2 = math.sqrt(dx * dx + dy * dy)
            dx, dy = xb - xc, yb - yc
            d3 = math.sqrt(dx * dx + dy * dy)
            if d1 != d1 or d2 != d2 or d3 != d3:  # NaN: never diverged
                continue
            spread = d1
            if d2 > spread:
                spread = d2
            if d3 > spread:
                spread = d3
        else:
            spread = _spread(rows)
        if spread > threshold:
            out.append(k)
    return out


_FLOAT64 = np.dtype(np.float64)


def local_reassignment(
    refs: AnchoredReferences,
    drone_positions: np.ndarray,
    target_positions: np.ndarray,
    radius: float,
    threshold: float,
    max_offset: float,
) -> tuple[AnchoredReferences, list[tuple[int, tuple[int, ...], int]]]:
    """Re-anchor drones of diverging target sets to their nearest observed target.

    A drone anchored to a set of targets whose spread exceeds ``threshold`` (m) switches to
    the nearest target within its observation ``radius`` (m).  Its reference is kept where it
    is (the offset becomes the reference minus that target) with the horizontal offset
    clipped to ``max_offset`` (m), so the drone migrates towards the target it now follows.

    Returns
    -------
    references : AnchoredReferences
    moves : list of (drone, old target set, new target)
    """
    sets = refs.anchor_sets
    found = diverged_sets(sets, target_positions, threshold)
    if not found:
        return refs, []
    idx = np.asarray(refs.anchor_index)
    diverged = set(found)  # np.isin(idx, found) for a few sets, without its ~25 µs
    movers = np.asarray([i for i, a in enumerate(idx.tolist()) if a in diverged], dtype=np.intp)
    if movers.size == 0:
        return refs, []
    pr = None  # the references now, taken when a drone first moves
    new_sets = list(sets)
    new_idx = idx.copy()
    new_off = refs.offsets.copy()
    moves = []
    for i in movers:
        cand = list(sets[idx[i]])
        d = np.linalg.norm(target_positions[cand] - drone_positions[i], axis=1)
        seen = d <= radius
        if not seen.any():
            continue  # observes none of its targets: keeps its anchor until the next check
        tgt = cand[int(np.argmin(np.where(seen, d, np.inf)))]
        key = (tgt,)
        if key not in new_sets:
            new_sets.append(key)
        if pr is None:
            pr = refs.positions(target_positions)
        off = pr[i] - target_positions[tgt]
        h = np.linalg.norm(off[:2])
        if h > max_offset:
            off[:2] *= max_offset / h
        new_idx[i] = new_sets.index(key)
        new_off[i] = off
        moves.append((int(i), tuple(sets[idx[i]]), int(tgt)))
    return AnchoredReferences(new_off, new_idx, refs.world_points.copy(), tuple(new_sets)), moves

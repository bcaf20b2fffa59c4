"""Local re-anchoring between checks (paper Phase II), on the drone's own observations."""

from __future__ import annotations

import numpy as np
from scipy.spatial.distance import pdist

from uavgent.inner.references import AnchoredReferences

__all__ = ["local_reassignment"]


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
    if not sets:
        return refs, []
    spread = []
    for s in sets:
        pts = target_positions[list(s), :2]
        spread.append(float(pdist(pts).max()) if len(s) > 1 else 0.0)
    diverged = np.flatnonzero(np.asarray(spread) > threshold)
    if diverged.size == 0:
        return refs, []
    idx = np.asarray(refs.anchor_index)
    movers = np.flatnonzero(np.isin(idx, diverged))
    if movers.size == 0:
        return refs, []
    pr = refs.positions(target_positions)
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
        off = pr[i] - target_positions[tgt]
        h = np.linalg.norm(off[:2])
        if h > max_offset:
            off[:2] *= max_offset / h
        new_idx[i] = new_sets.index(key)
        new_off[i] = off
        moves.append((int(i), tuple(sets[idx[i]]), int(tgt)))
    return AnchoredReferences(new_off, new_idx, refs.world_points.copy(), tuple(new_sets)), moves

"""Drone-to-slot and drone-to-group assignment.

Pure numpy/scipy helpers used when a swarm forms a shape (which drone takes which
formation slot) or splits into groups (which drone joins which group). Costs are
Euclidean distances in metres; optimal assignments minimise the *sum* of distances
travelled, solved exactly with :func:`scipy.optimize.linear_sum_assignment`.
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import linear_sum_assignment
from scipy.spatial import cKDTree
from scipy.spatial.distance import cdist

from uavgent._arrays import as_points as _as_points

__all__ = [
    "assign_groups",
    "assign_slots",
    "balanced_group_sizes",
]


def _as_count(value: object, what: str, minimum: int) -> int:
    if isinstance(value, bool) or not isinstance(value, int | np.integer):
        raise ValueError(f"{what} must be an int >= {minimum}, got {value!r}")
    if value < minimum:
        raise ValueError(f"{what} must be >= {minimum}, got {value}")
    return int(value)


def assign_slots(positions: np.ndarray, slots: np.ndarray) -> np.ndarray:
    """Optimal one-to-one assignment of drones to formation slots.

    Parameters
    ----------
    positions : (N, 3) float, metres
        Current drone positions (any dimension D works, as long as both match).
    slots : (N, 3) float, metres
        Target slot positions, same shape as ``positions``.

    Returns
    -------
    perm : (N,) int
        Permutation of ``0..N-1``: drone ``i`` goes to ``slots[perm[i]]``. It minimises
        ``sum_i ||positions[i] - slots[perm[i]]||``. Empty for ``N == 0``.

    Raises
    ------
    ValueError
        If the arrays are not 2-D, their shapes differ, or they are not finite.
    """
    pos = _as_points(positions, "positions")
    tgt = _as_points(slots, "slots")
    if pos.shape != tgt.shape:
        raise ValueError(
            f"positions and slots must have the same shape (N, D); got {pos.shape} and {tgt.shape}"
        )
    n = pos.shape[0]
    if n == 0:
        return np.empty(0, dtype=np.intp)
    rows, cols = linear_sum_assignment(cdist(pos, tgt))
    perm = np.empty(n, dtype=np.intp)
    perm[rows] = cols
    return perm


def balanced_group_sizes(n_drones: int, n_groups: int) -> np.ndarray:
    """Split ``n_drones`` into ``n_groups`` sizes that differ by at most one.

    Parameters
    ----------
    n_drones : int
        Number of drones, ``>= 0``.
    n_groups : int
        Number of groups, ``>= 1``.

    Returns
    -------
    sizes : (n_groups,) int
        Sum is ``n_drones``; the first ``n_drones % n_groups`` groups get the extra one.
    """
    n_drones = _as_count(n_drones, "n_drones", 0)
    n_groups = _as_count(n_groups, "n_groups", 1)
    base, extra = divmod(n_drones, n_groups)
    return base + (np.arange(n_groups) < extra).astype(np.intp)


def _check_sizes(sizes: np.ndarray, n_drones: int, n_groups: int) -> np.ndarray:
    arr = np.asarray(sizes)
    if arr.shape != (n_groups,):
        raise ValueError(f"sizes must have shape ({n_groups},) (one per group), got {arr.shape}")
    if arr.dtype.kind not in "iu":
        if arr.dtype.kind != "f" or not np.all(np.isfinite(arr)) or np.any(arr != np.round(arr)):
            raise ValueError(f"sizes must be whole numbers, got {arr.tolist()}")
    arr = arr.astype(np.intp)
    if np.any(arr < 0):
        raise ValueError(f"sizes must be nonnegative, got {arr.tolist()}")
    if int(arr.sum()) != n_drones:
        raise ValueError(f"sizes must sum to the number of drones {n_drones}, got {int(arr.sum())}")
    return arr


def assign_groups(
    drone_positions: np.ndarray,
    group_centres: np.ndarray,
    *,
    balanced: bool,
    sizes: np.ndarray | None = None,
) -> np.ndarray:
    """Assign each drone to a group centre.

    Parameters
    ----------
    drone_positions : (N, 3) float, metres
        Drone positions.
    group_centres : (G, 3) float, metres
        Group centres (e.g. target positions), ``G >= 1``.
    balanced : bool
        If True, groups get :func:`balanced_group_sizes` members and the assignment
        minimises the total drone-to-centre distance under those capacities. If False,
        every drone joins its nearest centre (ties broken by the KD-tree).
    sizes : (G,) int, optional
        Explicit group sizes (nonnegative, summing to N). When given, the capacitated
        assignment is used with these sizes regardless of ``balanced``.

    Returns
    -------
    labels : (N,) int
        Group index in ``[0, G)`` for each drone.

    Raises
    ------
    ValueError
        Bad shapes, non-finite coordinates, ``G == 0`` or invalid ``sizes``.
    """
    drones = _as_points(drone_positions, "drone_positions")
    centres = _as_points(group_centres, "group_centres")
    if drones.shape[1] != centres.shape[1]:
        raise ValueError(
            f"drone_positions and group_centres must have the same number of columns; "
            f"got {drones.shape} and {centres.shape}"
        )
    n, g = drones.shape[0], centres.shape[0]
    if g < 1:
        raise ValueError("group_centres must contain at least one centre (G >= 1)")

    if sizes is None and not balanced:
        if n == 0:
            return np.empty(0, dtype=np.intp)
        _, labels = cKDTree(centres).query(drones, k=1)
        return np.asarray(labels, dtype=np.intp)

    caps = balanced_group_sizes(n, g) if sizes is None else _check_sizes(sizes, n, g)
    if n == 0:
        return np.empty(0, dtype=np.intp)
    slot_group = np.repeat(np.arange(g, dtype=np.intp), caps)
    slots = centres[slot_group]
    rows, cols = linear_sum_assignment(cdist(drones, slots))
    labels = np.empty(n, dtype=np.intp)
    labels[rows] = slot_group[cols]
    return labels

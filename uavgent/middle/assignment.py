"""Drone-to-slot and drone-to-group assignment.

Pure numpy/scipy helpers used when a swarm forms a shape (which drone takes which
formation slot) or splits into groups (which drone joins which group). Costs are
Euclidean distances in metres; optimal assignments minimise the *sum* of distances
travelled, solved exactly with :func:`scipy.optimize.linear_sum_assignment` up to
:data:`DENSE_LIMIT` drones. Larger swarms never build an N x N matrix: slots by recursive median
bisection down to exact leaves, groups by regret-ordered greedy placement on the N x G
costs (both near-optimal, not exact).
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import linear_sum_assignment
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import maximum_bipartite_matching, min_weight_full_bipartite_matching
from scipy.spatial import cKDTree
from scipy.spatial.distance import cdist

from uavgent._arrays import as_points as _as_points

#: Up to this many drones the exact dense solvers are used (an N x N cost matrix: 32 MB at
#: 2 000). Above it, slots are matched by bisection into exact leaves (O(leaf^2)) and groups
#: by regret-ordered greedy placement (O(N G)).
DENSE_LIMIT = 2000

__all__ = [
    "DENSE_LIMIT",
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
    if n > DENSE_LIMIT:
        near = _nearest_matching(pos, tgt)
        return near if near is not None else _sparse_slots(pos, tgt)
    rows, cols = linear_sum_assignment(cdist(pos, tgt))
    perm = np.empty(n, dtype=np.intp)
    perm[rows] = cols
    return perm


def _nearest_matching(pos: np.ndarray, tgt: np.ndarray, ks: tuple[int, ...] = (8,)):
    """Exact minimum-cost perfect matching restricted to each drone's ``k`` nearest slots
    (scipy's LAPJVsp on a sparse graph, O(N k) memory), or None when no perfect matching
    uses only those edges (the swarm is far from its formation: see :func:`_sparse_slots`).
    """
    n = pos.shape[0]
    tree = cKDTree(tgt)
    for k in ks:
        kk = min(k, n)
        dist, idx = tree.query(pos, k=kk)
        rows = np.repeat(np.arange(n), kk)
        graph = csr_matrix((dist.ravel() + 1e-9, (rows, idx.ravel())), shape=(n, n))
        if np.any(maximum_bipartite_matching(graph, perm_type="column") < 0):
            continue  # Hopcroft-Karp: no perfect matching on these edges (cheap to know)
        try:
            r, c = min_weight_full_bipartite_matching(graph)
        except ValueError:
            continue
        perm = np.empty(n, dtype=np.intp)
        perm[r] = c
        return perm
    return None


def _sparse_slots(pos: np.ndarray, tgt: np.ndarray, leaf: int = 256) -> np.ndarray:
    """Slot assignment for large swarms: O(N log N) time, O(leaf^2) memory.

    Both point sets are centred on their centroids and split recursively at the median of
    the axis along which the slots spread most (the drones at their own median on the
    same axis, so both halves hold equally many), down to ``leaf`` points, where the
    exact assignment is solved. Near-optimal when the swarm and the formation have
    similar extents (the transient of any re-plan); never builds an N x N matrix.
    """
    p = pos - pos.mean(axis=0)
    q = tgt - tgt.mean(axis=0)
    perm = np.empty(pos.shape[0], dtype=np.intp)
    stack = [(np.arange(p.shape[0]), np.arange(q.shape[0]))]
    while stack:
        di, si = stack.pop()
        if di.size <= leaf:
            r, c = linear_sum_assignment(cdist(p[di], q[si]))
            perm[di[r]] = si[c]
            continue
        axis = int(np.argmax(np.ptp(q[si], axis=0)))
        half = di.size // 2
        d_order = di[np.argsort(p[di, axis], kind="stable")]
        s_order = si[np.argsort(q[si, axis], kind="stable")]
        stack.append((d_order[:half], s_order[:half]))
        stack.append((d_order[half:], s_order[half:]))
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
    if n > DENSE_LIMIT:
        return _regret_groups(cdist(drones, centres), caps)
    slot_group = np.repeat(np.arange(g, dtype=np.intp), caps)
    slots = centres[slot_group]
    rows, cols = linear_sum_assignment(cdist(drones, slots))
    labels = np.empty(n, dtype=np.intp)
    labels[rows] = slot_group[cols]
    return labels


def _regret_groups(cost: np.ndarray, caps: np.ndarray) -> np.ndarray:
    """Capacitated assignment for large swarms in O(N G log N) time and O(N G) memory.

    Drones are served in decreasing *regret* (how much more their second-best group costs
    than their best), each to its cheapest group with room left: the drones that lose most
    by waiting choose first. Not optimal in general (the exact transportation problem is
    solved below :data:`DENSE_LIMIT`); exact capacities, every drone placed.
    """
    n, g = cost.shape
    order_pref = np.argsort(cost, axis=1, kind="stable")
    sorted_cost = np.take_along_axis(cost, order_pref, axis=1)
    regret = sorted_cost[:, 1] - sorted_cost[:, 0] if g > 1 else np.zeros(n)
    room = caps.astype(np.int64).copy()
    labels = np.empty(n, dtype=np.intp)
    for i in np.argsort(-regret, kind="stable"):
        for j in order_pref[i]:
            if room[j] > 0:
                labels[i] = j
                room[j] -= 1
                break
    return labels

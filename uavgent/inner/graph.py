"""Radius-induced interaction graph (paper §4.1) and its matrices.

Nodes are ordered drones ``0..Na-1``, then targets ``Na..Na+Nb-1``, then one *virtual anchor*
node per world-anchored drone (a world-frame reference point the drone always observes by
GPS).  An edge ``{i, j}`` joins a drone ``i`` to a drone or target ``j`` with
``||p_i - p_j|| <= r``; every world-anchored drone also has an edge to its own virtual node.

Edges are oriented from the drone ``i`` (``+1``) to ``j`` (``-1``), so that
``z = (E^T ⊗ I_d) p`` stacks ``p_i - p_j``.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property, lru_cache

import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import connected_components as _cc
from scipy.spatial import cKDTree
from scipy.spatial.distance import cdist

from uavgent._arrays import as_points

__all__ = [
    "RadiusGraph",
    "actuated_edge_laplacian",
    "anchored_laplacian",
    "connected_components",
    "degree_bound",
    "dense_components",
    "drone_incidence",
    "edge_components",
    "gershgorin_bound",
    "incidence_matrix",
    "is_anchored",
    "node_laplacian",
    "radius_graph",
    "target_incidence",
]


@dataclass(frozen=True)
class RadiusGraph:
    """Edge set of the radius-induced graph at one instant.

    Attributes
    ----------
    n_drones, n_targets : int
        Node counts ``Na`` and ``Nb`` (virtual anchor nodes not included).
    edges : (m, 2) int
        Sensed edges ``(i, j)``: ``i`` a drone, ``j`` a node index (drone ``j > i`` or target
        ``Na + b``).  Drone-drone pairs appear once.
    anchored : (Na,) bool
        Drones with a virtual GPS edge to a world-frame anchor.
    radius : float
        Observation radius ``r`` in metres.
    """

    n_drones: int
    n_targets: int
    edges: np.ndarray
    anchored: np.ndarray
    radius: float

    @property
    def n_virtual(self) -> int:
        """Number of virtual anchor nodes (one per anchored drone)."""
        return int(np.count_nonzero(self.anchored))

    @property
    def n_nodes(self) -> int:
        """All nodes: drones, targets and virtual anchors."""
        return self.n_drones + self.n_targets + self.n_virtual

    @property
    def n_edges(self) -> int:
        """Sensed edges plus virtual anchor edges."""
        return int(self.edges.shape[0]) + self.n_virtual

    def all_edges(self) -> np.ndarray:
        """(m_total, 2) int: sensed edges followed by the virtual anchor edges (a new array)."""
        return self._all_edges.copy()

    @cached_property
    def _all_edges(self) -> np.ndarray:
        # computed once per graph (a check asks for it several times); callers get copies
        drones = np.flatnonzero(self.anchored)
        virtual = self.n_drones + self.n_targets + np.arange(drones.size)
        return np.vstack([self.edges, np.column_stack([drones, virtual])]).astype(np.int64)

    def degrees(self) -> tuple[np.ndarray, np.ndarray]:
        """Per-drone degree counts.

        Returns
        -------
        degree : (Na,) int
            All neighbours: drones, targets and the virtual anchor.
        drone_degree : (Na,) int
            Drone neighbours only.
        """
        na = self.n_drones
        i, j = self.edges[:, 0], self.edges[:, 1]
        dd = j < na
        drone_degree = np.bincount(i[dd], minlength=na) + np.bincount(j[dd], minlength=na)
        degree = drone_degree + np.bincount(i[~dd], minlength=na) + self.anchored.astype(int)
        return degree, drone_degree


def radius_graph(
    drone_positions: np.ndarray,
    target_positions: np.ndarray | None,
    radius: float,
    anchored: np.ndarray | None = None,
) -> RadiusGraph:
    """Build the radius-induced graph with a KD-tree, O(N log N).

    Parameters
    ----------
    drone_positions : (Na, d) float, metres
    target_positions : (Nb, d) float, metres, or None
    radius : float
        Observation radius ``r`` in metres; pairs at distance ``<= r`` are joined.
    anchored : (Na,) bool, optional
        Drones that also observe a world-frame anchor (virtual edge).
    """
    p = as_points(drone_positions, "drone_positions")
    d = p.shape[1]
    q = (
        np.zeros((0, d))
        if target_positions is None
        else as_points(target_positions, "target_positions")
    )
    if q.shape[1] != d:
        raise ValueError(f"targets are {q.shape[1]}-D but drones are {d}-D")
    if not (np.isfinite(radius) and radius > 0):
        raise ValueError(f"radius must be a positive finite number of metres, got {radius}")
    na, nb = p.shape[0], q.shape[0]
    anchored = np.zeros(na, dtype=bool) if anchored is None else np.asarray(anchored, dtype=bool)
    if anchored.shape != (na,):
        raise ValueError(f"anchored must have shape ({na},), got {anchored.shape}")
    if 0 < na <= SMALL_GRAPH_DRONES:
        edges = _all_pairs_edges(p, q, float(radius))
        if edges is not None:
            return RadiusGraph(na, nb, edges, anchored, float(radius))
    parts = []
    tree = cKDTree(p) if na >= 2 or (na and nb) else None  # one tree for both queries
    if na >= 2:
        parts.append(tree.query_pairs(radius, output_type="ndarray").astype(np.int64))
    if na and nb:
        dt = tree.sparse_distance_matrix(cKDTree(q), radius, output_type="ndarray")
        parts.append(np.column_stack([dt["i"], na + dt["j"]]).astype(np.int64))
    edges = np.vstack(parts) if parts else np.zeros((0, 2), dtype=np.int64)
    edges = edges.reshape(-1, 2)
    if edges.size:
        # query_pairs gives i < j already; order rows for determinism.
        edges = edges[np.lexsort((edges[:, 1], edges[:, 0]))]
    return RadiusGraph(na, nb, edges, anchored, float(radius))


SMALL_GRAPH_DRONES = 64
"""Up to this many drones :func:`radius_graph` tests all pairs in arrays
instead of building a KD-tree (~30 µs against ~100 µs for 24 drones)."""

BOUNDARY_BAND = 1e-9
"""Relative band around ``r²`` in which the all-pairs test defers to the KD-tree."""


def _all_pairs_edges(p: np.ndarray, q: np.ndarray, radius: float) -> np.ndarray | None:
    """The sorted edge rows of :func:`radius_graph` from all pairs, or None when a squared
    distance lies within :data:`BOUNDARY_BAND` of ``r²`` (the KD-tree decides those).

    The tree joins a pair when its squared distance (the squared coordinate differences
    summed) is at most ``r²``; its other decisions -- pruning a node whose box is farther
    than ``r``, taking a node whose box is nearer without testing its points -- use box
    distances updated as it descends.  Both differ from the squared distance computed here
    (``cdist``'s ``sqeuclidean``, of the coordinate differences) by rounding many orders of
    magnitude below the band, so away from it every decision is the same and the edge sets
    agree exactly; a pair near ``r`` sends the whole graph to the tree.
    """
    na = p.shape[0]
    r2 = radius * radius
    dd = cdist(p, np.vstack([p, q]) if q.shape[0] else p, "sqeuclidean")  # (na, na + nb)
    if np.any(np.abs(dd - r2) <= BOUNDARY_BAND * r2):
        return None
    near = dd <= r2
    near[:, :na] &= _above_diagonal(na)
    # row-major order: by drone i, then j -- drones j > i, then targets (na + b): sorted
    return np.column_stack(np.nonzero(near)).astype(np.int64, copy=False)


@lru_cache(maxsize=8)
def _above_diagonal(n: int) -> np.ndarray:
    """(n, n) bool, True where ``j > i`` (read-only)."""
    out = np.triu(np.ones((n, n), dtype=bool), 1)
    out.flags.writeable = False
    return out


def incidence_matrix(graph: RadiusGraph) -> sp.csc_matrix:
    """Oriented incidence matrix ``E`` (n_nodes, m_total), sparse.

    Column ``k`` of edge ``(i, j)`` has ``+1`` at row ``i`` (a drone) and ``-1`` at row ``j``.
    """
    e = graph.all_edges()
    m = e.shape[0]
    cols = np.repeat(np.arange(m), 2)
    rows = e.reshape(-1)
    vals = np.tile([1.0, -1.0], m)
    return sp.csc_matrix((vals, (rows, cols)), shape=(graph.n_nodes, m))


def drone_incidence(graph: RadiusGraph) -> sp.csr_matrix:
    """Drone-row incidence ``E_a = R_a E`` (Na, m_total)."""
    return incidence_matrix(graph).tocsr()[: graph.n_drones]


def target_incidence(graph: RadiusGraph) -> sp.csr_matrix:
    """Target-row incidence ``E_b = R_b E`` (Nb + n_virtual, m_total); virtual anchors last."""
    return incidence_matrix(graph).tocsr()[graph.n_drones :]


def node_laplacian(graph: RadiusGraph) -> sp.csr_matrix:
    """Node Laplacian ``L_n = E E^T`` (n_nodes, n_nodes)."""
    e = incidence_matrix(graph)
    return (e @ e.T).tocsr()


def actuated_edge_laplacian(graph: RadiusGraph) -> sp.csr_matrix:
    """Actuated edge Laplacian ``L_e^a = E_a^T E_a`` (m_total, m_total)."""
    ea = drone_incidence(graph)
    return (ea.T @ ea).tocsr()


def anchored_laplacian(graph: RadiusGraph) -> sp.csr_matrix:
    """Grounded drone Laplacian ``E_a E_a^T`` (Na, Na).

    Equals the drone-drone Laplacian plus a diagonal counting each drone's target and
    virtual-anchor edges; the closed loop of eq. 5 is ``d(p^r - p)/dt = -k E_a E_a^T (p^r - p)``.
    """
    ea = drone_incidence(graph)
    return (ea @ ea.T).tocsr()


def connected_components(graph: RadiusGraph) -> tuple[int, np.ndarray]:
    """Connected components over all nodes.

    Returns
    -------
    n_components : int
    labels : (n_nodes,) int
    """
    e = graph.all_edges()
    n = graph.n_nodes
    if n <= SMALL_COMPONENTS_NODES and e.shape[0] <= SMALL_COMPONENTS_EDGES:
        return edge_components(n, e[:, 0].tolist(), e[:, 1].tolist())
    adj = sp.coo_matrix((np.ones(e.shape[0]), (e[:, 0], e[:, 1])), shape=(n, n))
    return _cc(adj, directed=False)


#: Largest graph (nodes, edges) whose components :func:`edge_components` finds in Python;
#: larger graphs go through ``scipy.sparse.csgraph`` (decision 036).
SMALL_COMPONENTS_NODES = 512
SMALL_COMPONENTS_EDGES = 4096


def edge_components(n: int, i: list[int], j: list[int]) -> tuple[int, np.ndarray]:
    """Connected components of an undirected graph given as an edge list (union-find).

    The labels are those of ``scipy.sparse.csgraph.connected_components(..., directed=False)``:
    components numbered ``0, 1, ...`` in the order of their lowest node, as ``int32``.  Meant
    for small graphs (a few hundred nodes), where SciPy's argument handling dominates.

    Parameters
    ----------
    n : int
        Number of nodes.
    i, j : list of int
        Edge end points, each in ``0..n-1`` (self-loops and repeats allowed).

    Returns
    -------
    n_components : int
    labels : (n,) int32
    """
    if len(i) != len(j):
        raise ValueError(f"edge_components: {len(i)} start points but {len(j)} end points")
    if i and (min(min(i), min(j)) < 0 or max(max(i), max(j)) >= n):
        raise ValueError(f"edge_components: a node index outside 0..{n - 1}")
    parent = list(range(n))
    for a, b in zip(i, j, strict=True):
        while parent[a] != a:  # path halving
            parent[a] = parent[parent[a]]
            a = parent[a]
        while parent[b] != b:
            parent[b] = parent[parent[b]]
            b = parent[b]
        if a < b:  # the root of a component is its lowest node
            parent[b] = a
        elif b < a:
            parent[a] = b
    labels = [0] * n
    count = 0
    for v in range(n):
        r = v
        while parent[r] != r:
            r = parent[r]
        if r == v:
            labels[v] = count
            count += 1
        else:  # r < v: labelled already
            labels[v] = labels[r]
    return count, np.array(labels, dtype=np.int32)


def dense_components(adj: np.ndarray) -> tuple[int, np.ndarray]:
    """Connected components of a dense (n, n) adjacency (nonzero = edge), as
    ``scipy.sparse.csgraph.connected_components(adj, directed=False)`` numbers them
    (see :func:`edge_components`); SciPy itself above ``SMALL_COMPONENTS_NODES`` nodes.
    """
    adj = np.asarray(adj)
    if adj.ndim != 2 or adj.shape[0] != adj.shape[1]:
        raise ValueError(f"dense_components: adjacency must be square, got shape {adj.shape}")
    n = adj.shape[0]
    if n > SMALL_COMPONENTS_NODES or adj.dtype.kind not in "bi":
        return _cc(adj, directed=False)
    a, b = np.nonzero(adj)
    return edge_components(n, a.tolist(), b.tolist())


def is_anchored(graph: RadiusGraph) -> np.ndarray:
    """(Na,) bool: drones whose component contains a target or a virtual anchor.

    ``E_a E_a^T`` is positive definite exactly when every drone is anchored.
    """
    _, labels = connected_components(graph)
    na = graph.n_drones
    lab = labels.tolist()
    anchor_labels = set(lab[na:])
    return np.fromiter((c in anchor_labels for c in lab[:na]), dtype=bool, count=na)


def gershgorin_bound(graph: RadiusGraph) -> float:
    """Upper bound on ``λ_max(E_a E_a^T)`` from Gershgorin's theorem (see below)."""
    return degree_bound(*graph.degrees())


def degree_bound(degree: np.ndarray, drone_degree: np.ndarray) -> float:
    """Gershgorin bound ``max_i (deg_i + drone_deg_i)`` on ``λ_max(E_a E_a^T)``; 0 for no drones.

    Row ``i`` of ``E_a E_a^T`` has diagonal ``deg_i`` (drones, targets and the virtual anchor)
    and ``drone_deg_i`` off-diagonal entries equal to -1.

    Parameters
    ----------
    degree, drone_degree : (Na,) int
        As returned by :meth:`RadiusGraph.degrees` (or the compiled kernels).
    """
    return float(np.max(degree + drone_degree)) if np.size(degree) else 0.0

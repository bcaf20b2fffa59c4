"""Distributed edge-error controller (paper eq. 5).

Each drone ``i`` applies

    u_i = k * ( sum_{j in N_i} ((p_j - p_i) - (p^r_j - p^r_i)) + g_i (p^r_i - p_i) )

where ``N_i`` are the drones and targets within the observation radius, ``p^r_j = p_j`` for a
target (targets are moving anchors), and ``g_i = 1`` when drone ``i`` observes a world-frame
anchor by GPS (a virtual target placed at its reference point).

Two forms compute the same number: :func:`local_control` from one drone's local data only
(the code a drone would run on board), and :func:`swarm_control` for the whole swarm at once.

Degree-normalised option (off by default; the paper's law is the default): ``u_i`` divided by
``1 + deg_i`` (``deg_i``: neighbours, targets and the GPS anchor included).  Stacked
``u_a = k D^{-1} E_a e`` with ``D = I + diag(deg)``, so the edge error obeys
``ė = -k E_a^T D^{-1} E_a e + w``: the same theory with the symmetric edge Laplacian
``E_a^T D^{-1} E_a`` (:func:`uavgent.theory.bounds.lambda_k` of ``D^{-1/2} E_a``).  Its largest
eigenvalue is below 2 whatever the density (Gershgorin on ``D^{-1} E_a E_a^T``: row sums
``(deg_i + drone_deg_i) / (1 + deg_i) < 2``), so a controller sampled at rate ``f`` is stable
for every gain ``k < f`` -- where eq. 5 itself needs ``k < 2 f / λ_max`` and ``λ_max`` grows
with the number of neighbours.
"""

from __future__ import annotations

import numpy as np

from uavgent.inner.graph import RadiusGraph

__all__ = [
    "degree_normalise",
    "local_control",
    "normalised_degree_bound",
    "saturate",
    "swarm_control",
]


def local_control(
    own_position: np.ndarray,
    own_reference: np.ndarray,
    neighbour_relative_positions: np.ndarray,
    neighbour_references: np.ndarray,
    *,
    gain: float = 1.0,
    anchor_weight: float = 0.0,
    normalise: bool = False,
) -> np.ndarray:
    """Control input of one drone from local data (eq. 5).

    Parameters
    ----------
    own_position : (d,) float, metres
        The drone's own position (used only by the GPS anchor term).
    own_reference : (d,) float, metres
        The drone's enforced reference ``p^r_i``.
    neighbour_relative_positions : (k, d) float, metres
        ``p_j - p_i`` for each sensed neighbour (drone or target) within the radius.
    neighbour_references : (k, d) float, metres
        ``p^r_j`` for each neighbour; for a target pass its position, ``p_i + (p_j - p_i)``.
    gain : float
        Controller gain ``k`` (1/s).
    anchor_weight : float
        1.0 when the drone observes a world-frame anchor (virtual GPS edge), else 0.0.
    normalise : bool
        Divide by ``1 + deg_i`` (``deg_i = k + anchor_weight``): the degree-normalised law.

    Returns
    -------
    u : (d,) float, m/s
    """
    p = np.asarray(own_position, dtype=float)
    r = np.asarray(own_reference, dtype=float)
    rel = np.asarray(neighbour_relative_positions, dtype=float).reshape(-1, p.shape[0])
    refs = np.asarray(neighbour_references, dtype=float).reshape(-1, p.shape[0])
    if rel.shape != refs.shape:
        raise ValueError(
            f"{rel.shape[0]} neighbour positions but {refs.shape[0]} neighbour references"
        )
    edge_terms = rel - (refs - r)
    scale = 1.0 / (1.0 + rel.shape[0] + anchor_weight) if normalise else 1.0
    return gain * scale * (edge_terms.sum(axis=0) + anchor_weight * (r - p))


def swarm_control(
    drone_positions: np.ndarray,
    drone_references: np.ndarray,
    graph: RadiusGraph,
    *,
    gain: float = 1.0,
    normalise: bool = False,
) -> np.ndarray:
    """Control inputs of all drones at once (eq. 5 stacked, ``u_a = k E_a e``).

    With ``p~ = p^r_a - p_a``, a drone-drone edge ``{i, j}`` adds ``p~_i - p~_j`` to ``u_i``
    and ``p~_j - p~_i`` to ``u_j``; a target or virtual-anchor edge adds ``p~_i``.

    Parameters
    ----------
    drone_positions, drone_references : (Na, d) float, metres
    graph : RadiusGraph
        Edges at the current instant.
    gain : float
        Controller gain ``k`` (1/s).
    normalise : bool
        The degree-normalised law ``u_a = k D^{-1} E_a e`` (module docstring).

    Returns
    -------
    u : (Na, d) float, m/s
    """
    na = graph.n_drones
    err = np.asarray(drone_references, dtype=float) - np.asarray(drone_positions, dtype=float)
    i, j = graph.edges[:, 0], graph.edges[:, 1]
    dd = j < na
    di, dj = i[dd], j[dd]
    diff = err[di] - err[dj]
    u = np.zeros_like(err)
    ti = i[~dd]
    for axis in range(err.shape[1]):
        u[:, axis] = (
            np.bincount(di, weights=diff[:, axis], minlength=na)
            - np.bincount(dj, weights=diff[:, axis], minlength=na)
            + np.bincount(ti, weights=err[ti, axis], minlength=na)
        )
    u += graph.anchored[:, None] * err
    if normalise:
        u = degree_normalise(u, graph.degrees()[0])
    return gain * u


def degree_normalise(u: np.ndarray, degree: np.ndarray) -> np.ndarray:
    """``u_i / (1 + deg_i)`` for every row of ``u`` (N, d); ``degree`` (N,) counts all of a
    drone's neighbours (drones, targets, the GPS anchor)."""
    return u / (1.0 + np.asarray(degree, dtype=float))[:, None]


def normalised_degree_bound(degree: np.ndarray, drone_degree: np.ndarray) -> float:
    """Gershgorin bound ``max_i (deg_i + drone_deg_i) / (1 + deg_i) < 2`` on the largest
    eigenvalue of ``D^{-1} E_a E_a^T`` (the degree-normalised law); 0 for no drones."""
    if not np.size(degree):
        return 0.0
    d = np.asarray(degree, dtype=float)
    return float(np.max((d + np.asarray(drone_degree, dtype=float)) / (1.0 + d)))


def saturate(u: np.ndarray, max_speed: float | None) -> np.ndarray:
    """Clip each row of ``u`` (N, d) to Euclidean norm ``max_speed`` (m/s); None: no limit."""
    if max_speed is None:
        return u
    norm = np.linalg.norm(u, axis=1, keepdims=True)
    scale = np.minimum(1.0, max_speed / np.maximum(norm, 1e-300))
    return u * scale

"""Verlet neighbour list with a rigid-motion-aware skin test.

The inner loop needs the exact radius graph ``||p_i - p_j|| <= r`` at every step (paper §4.1).
Building it costs a cell-list search; :class:`VerletList` amortises that cost by building a
*candidate* list with the larger cutoff ``r + skin`` and reusing it for as long as it provably
still contains every pair within ``r``.  The control kernels of
:mod:`uavgent.inner.fast.kernels` filter candidates with the true distance, so the graph they use
is exact at every step.

Why the reuse test is exact
---------------------------
Let ``Δp_k`` be the displacement of node ``k`` (drones *and* targets) since the last build and
``c`` any vector (we use the mean displacement).  For every pair ``(i, j)``

.. math::

    p_i - p_j = (p_i^0 - p_j^0) + (Δp_i - c) - (Δp_j - c)
    \\quad\\Rightarrow\\quad
    \\|p_i^0 - p_j^0\\| \\le \\|p_i - p_j\\| + 2 \\max_k \\|Δp_k - c\\|.

So while ``2 max_k ||Δp_k - c|| <= skin``, every pair now within ``r`` was within ``r + skin`` at
the last build and is in the candidate list.  Subtracting the common motion ``c`` means that a
formation flying as a block (all nodes translated by the same vector, however large) never
triggers a rebuild, unlike the classic absolute-displacement test.  Floating-point rounding is
covered by a tolerance of a few ulps of the coordinate magnitudes added to the left-hand side.
A change in the number of drones or targets always triggers a rebuild.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from uavgent.inner.fast.kernels import (
    SortedCandidates,
    _pad3,
    _unpad,
    build_and_control_sorted,
    build_sorted_candidates,
    edge_error_control_sorted,
    sorted_to_caller,
)

__all__ = ["COST_MODEL", "VerletList"]

_EPS = float(np.finfo(np.float64).eps)

#: Default ``VerletList`` cost model ``(B0, B1, C0, C1, E)`` [ns per node]: rebuild and control
#: costs measured at 10^4 nodes in the transient benchmark state (decision 031).
COST_MODEL = (58.0, 24.5, 43.0, 7.4, 102.0)


@njit(cache=True, fastmath={"reassoc"})
def _sum_displacement(p, last, off):
    """``sum_k Δp_k`` over the rows of ``p`` (3 floats).  Reassociation is allowed (vectorised
    sums): the reuse test is exact for *any* common vector ``c`` (module docstring), so ``c``
    needs no particular rounding; a NaN still propagates into the sums."""
    sx = 0.0
    sy = 0.0
    sz = 0.0
    for k in range(p.shape[0]):
        sx += p[k, 0] - last[off + k, 0]
        sy += p[k, 1] - last[off + k, 1]
        sz += p[k, 2] - last[off + k, 2]
    return sx, sy, sz


@njit(cache=True, fastmath=False, inline="always")
def _dev2(p, last, off, k, cx, cy, cz):
    dx = p[k, 0] - last[off + k, 0] - cx
    dy = p[k, 1] - last[off + k, 1] - cy
    dz = p[k, 2] - last[off + k, 2] - cz
    return dx * dx + dy * dy + dz * dz


@njit(cache=True, fastmath=False)
def _max_deviation2(p, last, off, cx, cy, cz):
    """``max_k ||Δp_k - c||^2`` over the rows of ``p``; NaN if any term is NaN.  Four running
    maxima (a single one is a compare-select chain, ~3x slower)."""
    m0 = 0.0
    m1 = 0.0
    m2 = 0.0
    m3 = 0.0
    bad = False
    n = p.shape[0]
    k = 0
    while k + 4 <= n:
        d0 = _dev2(p, last, off, k, cx, cy, cz)
        d1 = _dev2(p, last, off, k + 1, cx, cy, cz)
        d2 = _dev2(p, last, off, k + 2, cx, cy, cz)
        d3 = _dev2(p, last, off, k + 3, cx, cy, cz)
        bad |= (d0 != d0) | (d1 != d1) | (d2 != d2) | (d3 != d3)
        m0 = max(m0, d0)
        m1 = max(m1, d1)
        m2 = max(m2, d2)
        m3 = max(m3, d3)
        k += 4
    while k < n:
        d0 = _dev2(p, last, off, k, cx, cy, cz)
        bad |= d0 != d0
        m0 = max(m0, d0)
        k += 1
    return np.nan if bad else max(max(m0, m1), max(m2, m3))


@njit(cache=True, fastmath=False)
def _max_relative_displacement(pa, pb, last):
    """``(max_k ||Δp_k - c||, max_k |Δp_k - c|_inf + |c|_inf)`` over drones then targets, with
    ``c`` the mean displacement.  The second value bounds how far any coordinate moved (for
    the rounding tolerance).  NaN displacement if a position is NaN (the caller rebuilds)."""
    na = pa.shape[0]
    m = na + pb.shape[0]
    ax, ay, az = _sum_displacement(pa, last, 0)
    bx, by, bz = _sum_displacement(pb, last, na)
    n = max(m, 1)
    cx = (ax + bx) / n
    cy = (ay + by) / n
    cz = (az + bz) / n
    da = _max_deviation2(pa, last, 0, cx, cy, cz)
    db = _max_deviation2(pb, last, na, cx, cy, cz)
    dmax = np.nan if (da != da or db != db) else max(da, db)
    dev = np.sqrt(dmax)
    return dev, dev + max(abs(cx), abs(cy), abs(cz))


class VerletList:
    """Verlet (skin) candidate list over drones and targets, rebuilt only when needed.

    Parameters
    ----------
    radius : float
        Observation radius ``r`` [m] of the radius graph; ``> 0``.
    skin : float or None
        Verlet skin [m], ``>= 0``; candidates are all pairs within ``r + skin`` at the last
        build.  ``None`` picks ``0.3 * radius``.  ``0`` rebuilds at every call.  With
        ``adaptive=True`` this is the largest skin used.
    adaptive : bool
        Re-choose the skin in ``[0, skin]`` at every rebuild, from the measured growth ``v``
        per call of ``2 max ||Δp - mean(Δp)||`` (smoothed over rebuilds), minimising the
        modelled cost per step ``(B0 + B1 c^3) / n(s) + C0 + C1 c^3`` with
        ``c = (r + s) / r`` and ``n(s) = 1 + floor(s / v)`` steps between rebuilds; ``s = 0``
        (a rebuild at every call, whose candidates are all edges) costs ``E``.  In transient
        flight, where a skin is used up within a step or two, this drops to ``s = 0``; a slow
        swarm keeps a skin.  Exactness does not depend on the skin.  Deterministic (no timings
        are used).
    cost_model : (5,) or (4,) tuple of float
        ``(B0, B1, C0, C1, E)`` above: fixed and ``c^3``-proportional costs of a rebuild and
        of a control evaluation on a stored list, and the cost of a skin-less step, in any
        common unit (4 values: ``E = B0 + B1 + C0 + C1``).  The default was fitted to
        :meth:`control` at 10^4 nodes on a 2-core x86 machine (decision 031; 10^3 nodes give
        nearly the same shape).

    Attributes
    ----------
    radius : float
        Observation radius [m].
    skin : float
        Skin [m] of the current candidate list.
    max_skin : float
        The ``skin`` argument (upper bound of the adaptive skin).
    rebuilds : int
        Number of candidate-list builds so far.
    last_build_positions : (M, 3) float64 or None
        Positions [m] of all nodes (drones then targets) at the last build.
    last_displacement : float
        ``max_k ||Δp_k - mean(Δp)||`` [m] measured at the last call (0 after a build).
    """

    def __init__(
        self,
        radius: float,
        skin: float | None = None,
        *,
        adaptive: bool = False,
        cost_model: tuple[float, ...] = COST_MODEL,
    ) -> None:
        radius = float(radius)
        if not (np.isfinite(radius) and radius > 0.0):
            raise ValueError(f"radius must be a positive finite number, got {radius}")
        skin = 0.3 * radius if skin is None else float(skin)
        if not (np.isfinite(skin) and skin >= 0.0):
            raise ValueError(f"skin must be a finite number >= 0, got {skin}")
        cost_model = tuple(float(c) for c in cost_model)
        if len(cost_model) not in (4, 5) or not all(
            np.isfinite(c) and c >= 0.0 for c in cost_model
        ):
            raise ValueError(f"cost_model must be 4 or 5 finite numbers >= 0, got {cost_model}")
        if len(cost_model) == 4:
            cost_model = (*cost_model, sum(cost_model))
        self.radius = radius
        self.skin = skin
        self.max_skin = skin
        self.adaptive = bool(adaptive)
        self.cost_model = cost_model
        self.rebuilds = 0
        self.last_build_positions: np.ndarray | None = None
        self.last_displacement = 0.0
        self._n_drones = -1
        self._n_targets = -1
        self._amax_build = 0.0
        self._calls_since_build = 0
        self._rate: float | None = None  # smoothed growth of 2 max|dp - mean| per call [m]
        self._sorted: SortedCandidates | None = None
        self._density = 0.0  # candidate pairs per node per cutoff^3 at the last build
        self._caller: tuple[np.ndarray, np.ndarray] | None = None

    @property
    def cutoff(self) -> float:
        """Candidate cutoff ``radius + skin`` [m] of the current list."""
        return self.radius + self.skin

    def _choose_skin(self) -> float:
        """Skin minimising the modelled cost per step (see ``adaptive``)."""
        v = self._rate
        if v is None or self.max_skin == 0.0:
            return self.max_skin
        b0, b1, c0, c1, e = self.cost_model
        best_s, best_cost = 0.0, e  # s = 0: a rebuild at every call
        for j in range(1, 17):
            s = self.max_skin * j / 16.0
            c3 = ((self.radius + s) / self.radius) ** 3
            n = np.inf if v <= 0.0 else 1.0 + np.floor(s / v)
            cost = (b0 + b1 * c3) / n + c0 + c1 * c3
            if cost < best_cost:
                best_s, best_cost = s, cost
        return best_s

    def needs_rebuild(self, drone_positions: np.ndarray, target_positions: np.ndarray) -> bool:
        """Whether the current list may miss a pair within ``radius`` (see module docstring).

        Parameters
        ----------
        drone_positions : (Na, d) float64, d <= 3
            Drone positions [m].
        target_positions : (Nb, d) float64
            Target positions [m].
        """
        pa = _pad3(drone_positions, "drone_positions")
        pb = _pad3(target_positions, "target_positions")
        return self._needs_rebuild(pa, pb, count=False)

    def _needs_rebuild(self, pa: np.ndarray, pb: np.ndarray, count: bool = True) -> bool:
        if (
            self.last_build_positions is None
            or pa.shape[0] != self._n_drones
            or pb.shape[0] != self._n_targets
        ):
            return True
        dev, moved = _max_relative_displacement(pa, pb, self.last_build_positions)
        self.last_displacement = float(dev)
        self._calls_since_build += count
        # |coordinates now| <= |at the build| + how far they moved: a bound on the magnitudes
        tol = 32.0 * _EPS * (2.0 * self._amax_build + moved + self.cutoff)
        return not (2.0 * dev + tol <= self.skin)

    def _start_rebuild(self, pa: np.ndarray, pb: np.ndarray) -> np.ndarray | None:
        """If a rebuild is needed: pick the skin and return the positions to build at."""
        if not self._needs_rebuild(pa, pb):
            return None
        if self.adaptive and self._calls_since_build > 0 and np.isfinite(self.last_displacement):
            rate = 2.0 * self.last_displacement / self._calls_since_build
            self._rate = rate if self._rate is None else 0.5 * (self._rate + rate)
            self.skin = self._choose_skin()
        return np.concatenate([pa, pb], axis=0) if pb.shape[0] else pa.copy()

    def _commit(self, allpos: np.ndarray, sc: SortedCandidates, na: int) -> None:
        self._sorted = sc
        self._caller = None
        self.last_build_positions = allpos
        self._amax_build = float(max(-allpos.min(), allpos.max())) if allpos.size else 0.0
        self._calls_since_build = 0
        self._n_drones = na
        self._n_targets = allpos.shape[0] - na
        self.last_displacement = 0.0
        self.rebuilds += 1
        if allpos.shape[0] and self.cutoff > 0.0:
            self._density = sc.n_pairs / (allpos.shape[0] * self.cutoff**3)

    def _per_node_hint(self) -> int:
        """Expected stores per node of the next build (sizes its buffer; speed only)."""
        if self._density <= 0.0:
            return 0  # unknown: the kernel counts
        return int(1.25 * self._density * self.cutoff**3) + 4

    def _update(self, pa: np.ndarray, pb: np.ndarray) -> bool:
        """Rebuild the sorted list if needed; returns whether it was rebuilt."""
        allpos = self._start_rebuild(pa, pb)
        if allpos is None:
            return False
        self._commit(allpos, build_sorted_candidates(allpos, self.cutoff), pa.shape[0])
        return True

    def candidates(
        self, drone_positions: np.ndarray, target_positions: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray]:
        """Candidate CSR list over all nodes (drones ``0..Na-1``, then targets ``Na..``).

        Rebuilds (cell list, cutoff ``radius + skin``) only when :meth:`needs_rebuild` says
        so; otherwise returns the cached arrays.  The list is a superset of the radius-``r``
        graph of the given positions, which is all that
        :func:`uavgent.inner.fast.kernels.edge_error_control_csr` needs to be exact.  The
        caller-order list serves that benchmark baseline and tests; :meth:`control` is the
        package's path and never builds it.

        Parameters
        ----------
        drone_positions : (Na, d) float64, d <= 3
            Drone positions [m].
        target_positions : (Nb, d) float64
            Target positions [m] (``Nb`` may be 0).

        Returns
        -------
        indptr : (Na+Nb+1,) int64
            CSR row pointer (caller's node order).
        indices : (K,) int64
            Candidate neighbours, symmetric, no self-pairs.  Cached: do not modify.
        """
        pa = _pad3(drone_positions, "drone_positions")
        pb = _pad3(target_positions, "target_positions")
        self._update(pa, pb)
        if self._caller is None:
            self._caller = sorted_to_caller(self._sorted)
        return self._caller

    def control(
        self,
        drone_positions: np.ndarray,
        drone_references: np.ndarray,
        target_positions: np.ndarray,
        gain: float = 1.0,
        anchor_weight: np.ndarray | float = 0.0,
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Fused fast path: update the list and evaluate the control law on it.

        Same result (up to summation order, ~1e-15 relative) as
        ``edge_error_control_csr(p, p^r, q, *self.candidates(p, q), self.radius, gain, w)``,
        but evaluated on the internal cell-sorted half list (state gathered into cell order at
        each call, each pair tested once): no caller-order list is built and the neighbour loop
        stays cache-local.  The faster path at every size, by far from ~10^4 nodes on.

        Parameters
        ----------
        drone_positions, drone_references : (Na, d) float64
            Drone positions and enforced references [m].
        target_positions : (Nb, d) float64
            Target positions [m].
        gain : float
            Scalar gain [1/s].
        anchor_weight : (Na,) float64 or float
            Weight of each drone's virtual anchor (GPS) edge.

        Returns
        -------
        u : (Na, d) float64
            Control velocities [m/s].
        degree, drone_degree : (Na,) int64
            True neighbour counts (drones + targets; drones only).
        """
        pa = _pad3(drone_positions, "drone_positions")
        pb = _pad3(target_positions, "target_positions")
        allpos = self._start_rebuild(pa, pb)
        if allpos is None:
            u, deg, ddeg = edge_error_control_sorted(
                pa, drone_references, pb, self._sorted, self.radius, gain, anchor_weight
            )
        else:  # rebuild and evaluate in one pass (same result as the two calls)
            sc, u, deg, ddeg = build_and_control_sorted(
                allpos, drone_references, pa.shape[0], self.cutoff, self.radius, gain,
                anchor_weight, per_node_hint=self._per_node_hint(),
            )  # fmt: skip
            self._commit(allpos, sc, pa.shape[0])
        return _unpad(u, drone_positions), deg, ddeg

    def __repr__(self) -> str:
        return (
            f"VerletList(radius={self.radius}, skin={self.skin}, adaptive={self.adaptive}, "
            f"rebuilds={self.rebuilds})"
        )

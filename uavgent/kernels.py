"""Compiled (numba) kernels for the inner control loop (paper §3.3, eq. 5).

The inner loop of UAVgent evaluates, for every drone ``i``, the distributed edge-error law on
the radius-induced graph :math:`G(t)` (paper §3.3 and §4.1):

.. math::

    u_i = k \\Big( \\sum_{j \\in \\mathcal N_i} \\big((p_j - p_i) - (p^r_j - p^r_i)\\big)
          + w_i \\, (p^r_i - p_i) \\Big),

where :math:`\\mathcal N_i = \\{ j \\ne i : \\|p_j - p_i\\| \\le r \\}` ranges over drones *and*
targets, :math:`p^r_j := p_j` for targets (so a target neighbour contributes
:math:`p^r_i - p_i`), :math:`k` is a scalar gain (the paper uses :math:`k = 1`) and
:math:`w_i \\ge 0` is the weight of an optional virtual "GPS" edge to a world anchor
(:math:`w_i = 0` recovers eq. 5 exactly).

Three kernels are provided:

* :func:`build_cell_candidates` -- an exact, O(M) cell-list construction of the full (both
  directions) CSR list of node pairs within a cutoff distance.
* :func:`edge_error_control_csr` -- the control law evaluated on a *candidate* CSR list
  (typically a Verlet list with cutoff ``r + skin``, see :mod:`uavgent.neighbours`); the true
  radius graph is recovered exactly by filtering every candidate with ``||p_i - p_j|| <= r``.
* :func:`radius_edges_from_candidates` -- the exact edge list of the radius graph (edges with at
  least one drone end point), used to assemble sparse incidence matrices at large N.

Node convention: the candidate list is indexed over ``M = Na + Nb`` nodes, drones first
(``0 .. Na-1``) then targets (``Na .. Na+Nb-1``).  Distances are in metres (or any consistent
length unit); velocities (``u``) are in length units per second when ``gain`` is in 1/s.

The public functions are thin Python wrappers (argument validation, dtype/contiguity
normalisation, choice between a serial and a ``prange`` variant by problem size) around
``@njit(cache=True, fastmath=False)`` kernels whose names start with an underscore; those can be
called directly from other numba code.  All results are returned in the caller's node order.
"""

from __future__ import annotations

import numba as nb
import numpy as np
from numba import njit, prange

__all__ = [
    "PARALLEL_THRESHOLD",
    "build_cell_candidates",
    "edge_error_control_csr",
    "radius_edges_from_candidates",
]

#: Problem sizes (number of rows) from which the ``prange`` variants are used.  Below this the
#: thread-pool launch overhead (~10 us per parallel region) exceeds the gain on 2 cores.
PARALLEL_THRESHOLD = 4096

# Cell coordinates are clamped to [0, _MAX_CELLS_PER_DIM) per axis.  Clamping is monotone, so two
# points whose cell coordinates differ by at most one still do after clamping: adjacency (and
# hence exactness) is preserved, only far-apart cells may merge (more candidates, never fewer).
_MAX_CELLS_PER_DIM = 1 << 20
_CHUNK = 512  # sorted nodes per work item in the candidate search (fixed => deterministic output)
_FIB = np.uint64(0x9E3779B97F4A7C15)  # Fibonacci hashing multiplier


# --------------------------------------------------------------------------------------------
# Cell binning
# --------------------------------------------------------------------------------------------
@njit(cache=True, fastmath=False)
def _bin_nodes(pos, cutoff):
    """Bin nodes into cubic cells of side >= cutoff and counting-sort them by cell.

    Returns
    -------
    order : (M,) int64
        ``order[s]`` is the caller index of the ``s``-th node in cell-sorted order.
    start : (B+1,) int64
        Nodes of bucket ``b`` are ``order[start[b]:start[b+1]]``.
    scoord : (M, 3) int64
        Cell coordinates of the sorted nodes.
    nd : (3,) int64
        Number of cells per axis (after clamping).
    dense : bool
        True: bucket = row-major cell id (dense grid with ``prod(nd)`` cells).  False: bucket =
        Fibonacci hash of the cell id into ``B = 2**hbits`` buckets (sparse / huge extents).
    hbits : int64
        log2 of the hash-table size (only meaningful when ``dense`` is False).
    """
    m = pos.shape[0]
    lo = np.empty(3)
    hi = np.empty(3)
    for k in range(3):
        lo[k] = np.inf
        hi[k] = -np.inf
    for i in range(m):
        for k in range(3):
            x = pos[i, k]
            if x < lo[k]:
                lo[k] = x
            if x > hi[k]:
                hi[k] = x
    ext = 0.0
    for k in range(3):
        e = hi[k] - lo[k]
        if not (e <= ext):  # also catches inf / NaN
            ext = e
    # Cell side: cutoff plus a margin that dominates the rounding error of (x - lo) / h
    # (<= ~1e-15 * ext / h), so two points at distance <= cutoff never land two cells apart.
    h = cutoff * (1.0 + 1e-12) + 1e-12 * ext
    single = not np.isfinite(h)  # overflowed extent: one cell (still exact, O(M^2))
    if not (h > 0.0):
        h = 1.0  # M <= 1, or all points identical with cutoff 0
    inv_h = 0.0 if single else 1.0 / h

    nd = np.ones(3, dtype=np.int64)
    ncell_f = 1.0
    for k in range(3):
        if m > 0 and not single:
            span = (hi[k] - lo[k]) * inv_h
            if not (span < _MAX_CELLS_PER_DIM - 1):
                nd[k] = _MAX_CELLS_PER_DIM
            else:
                nd[k] = np.int64(span) + 1
        ncell_f *= nd[k]

    coord = np.empty((m, 3), dtype=np.int64)
    for i in range(m):
        for k in range(3):
            c = (pos[i, k] - lo[k]) * inv_h
            if not (c >= 0.0):  # NaN or -0 corner
                c = 0.0
            if c >= nd[k] - 1:
                coord[i, k] = nd[k] - 1
            else:
                coord[i, k] = np.int64(c)

    dense = ncell_f <= 4.0 * m + 64.0
    hbits = np.int64(1)
    if dense:
        nbkt = nd[0] * nd[1] * nd[2]
    else:
        while (np.int64(1) << hbits) < 2 * m:
            hbits += 1
        nbkt = np.int64(1) << hbits
    key = np.empty(m, dtype=np.int64)
    for i in range(m):
        if dense:
            key[i] = (coord[i, 0] * nd[1] + coord[i, 1]) * nd[2] + coord[i, 2]
        else:
            key[i] = _hash_cell(coord[i, 0], coord[i, 1], coord[i, 2], hbits)

    start = np.zeros(nbkt + 1, dtype=np.int64)
    for i in range(m):
        start[key[i] + 1] += 1
    for b in range(nbkt):
        start[b + 1] += start[b]
    fill = start[:-1].copy()
    order = np.empty(m, dtype=np.int64)
    for i in range(m):
        b = key[i]
        order[fill[b]] = i
        fill[b] += 1
    scoord = np.empty((m, 3), dtype=np.int64)
    for s in range(m):
        for k in range(3):
            scoord[s, k] = coord[order[s], k]
    return order, start, scoord, nd, dense, hbits


@njit(cache=True, fastmath=False)
def _hash_cell(a, b, c, hbits):
    lin = np.uint64((a << 40) | (b << 20) | c)
    return np.int64((lin * _FIB) >> np.uint64(64 - hbits))


@njit(cache=True, fastmath=False)
def _stencil_buckets(s, scoord, nd, dense, hbits, out):
    """Write the distinct buckets of the 27-cell stencil of sorted node ``s`` into ``out``.

    In dense mode, the three cells along the fastest (z) axis are contiguous, so they are
    returned as *runs*: ``out[2q], out[2q+1]`` = first and last cell id of run ``q``.  In hash
    mode each run is a single (deduplicated) bucket.  Returns the number of runs.
    """
    a0 = scoord[s, 0]
    b0 = scoord[s, 1]
    c0 = scoord[s, 2]
    nrun = 0
    if dense:
        clo = max(c0 - 1, 0)
        chi = min(c0 + 1, nd[2] - 1)
        for a in range(a0 - 1, a0 + 2):
            if a < 0 or a >= nd[0]:
                continue
            for b in range(b0 - 1, b0 + 2):
                if b < 0 or b >= nd[1]:
                    continue
                base = (a * nd[1] + b) * nd[2]
                out[2 * nrun] = base + clo
                out[2 * nrun + 1] = base + chi
                nrun += 1
    else:
        for a in range(a0 - 1, a0 + 2):
            if a < 0 or a >= nd[0]:
                continue
            for b in range(b0 - 1, b0 + 2):
                if b < 0 or b >= nd[1]:
                    continue
                for c in range(c0 - 1, c0 + 2):
                    if c < 0 or c >= nd[2]:
                        continue
                    bk = _hash_cell(a, b, c, hbits)
                    dup = False
                    for q in range(nrun):
                        if out[2 * q] == bk:
                            dup = True
                            break
                    if not dup:
                        out[2 * nrun] = bk
                        out[2 * nrun + 1] = bk
                        nrun += 1
    return nrun


@njit(cache=True, fastmath=False)
def _chunk_upper_bound(cidx, m, scoord, start, nd, dense, hbits):
    runs = np.empty(54, dtype=np.int64)
    tot = 0
    s0 = cidx * _CHUNK
    s1 = min(m, s0 + _CHUNK)
    for s in range(s0, s1):
        nrun = _stencil_buckets(s, scoord, nd, dense, hbits, runs)
        for q in range(nrun):
            tot += start[runs[2 * q + 1] + 1] - start[runs[2 * q]]
    return tot


@njit(cache=True, fastmath=False)
def _chunk_search(cidx, m, ps, scoord, start, nd, dense, hbits, cut2, w0, buf, rowstart, counts):
    """Exact search of the stencil of every sorted node of chunk ``cidx``; writes into ``buf``."""
    runs = np.empty(54, dtype=np.int64)
    w = w0
    s0 = cidx * _CHUNK
    s1 = min(m, s0 + _CHUNK)
    for s in range(s0, s1):
        rowstart[s] = w
        x = ps[s, 0]
        y = ps[s, 1]
        z = ps[s, 2]
        nrun = _stencil_buckets(s, scoord, nd, dense, hbits, runs)
        for q in range(nrun):
            t0 = start[runs[2 * q]]
            t1 = start[runs[2 * q + 1] + 1]
            for t in range(t0, t1):
                dx = ps[t, 0] - x
                dy = ps[t, 1] - y
                dz = ps[t, 2] - z
                d2 = dx * dx + dy * dy + dz * dz
                # branch-free compaction: always write, advance only on a hit
                buf[w] = t
                w += (d2 <= cut2) & (t != s)
        counts[s] = w - rowstart[s]


@njit(cache=True, fastmath=False)
def _assemble(order, buf, rowstart, counts, indptr, indices, lo, hi):
    for s in range(lo, hi):
        dst = indptr[order[s]]
        src = rowstart[s]
        for k in range(counts[s]):
            indices[dst + k] = order[buf[src + k]]


@njit(cache=True, fastmath=False)
def _build_candidates_core(pos, cutoff):
    m = pos.shape[0]
    order, start, scoord, nd, dense, hbits = _bin_nodes(pos, cutoff)
    ps = np.empty((m, 3))
    for s in range(m):
        o = order[s]
        ps[s, 0] = pos[o, 0]
        ps[s, 1] = pos[o, 1]
        ps[s, 2] = pos[o, 2]
    return order, start, scoord, nd, dense, hbits, ps


@njit(cache=True, fastmath=False)
def _build_cell_candidates_serial(pos, cutoff):
    m = pos.shape[0]
    order, start, scoord, nd, dense, hbits, ps = _build_candidates_core(pos, cutoff)
    nchunk = (m + _CHUNK - 1) // _CHUNK
    ub = np.zeros(nchunk + 1, dtype=np.int64)
    for c in range(nchunk):
        ub[c + 1] = ub[c] + _chunk_upper_bound(c, m, scoord, start, nd, dense, hbits)
    buf = np.empty(ub[nchunk], dtype=np.int32)
    rowstart = np.empty(m, dtype=np.int64)
    counts = np.empty(m, dtype=np.int64)
    cut2 = cutoff * cutoff
    for c in range(nchunk):
        _chunk_search(c, m, ps, scoord, start, nd, dense, hbits, cut2, ub[c], buf, rowstart, counts)
    indptr = np.zeros(m + 1, dtype=np.int64)
    for s in range(m):
        indptr[order[s] + 1] = counts[s]
    for i in range(m):
        indptr[i + 1] += indptr[i]
    indices = np.empty(indptr[m], dtype=np.int64)
    _assemble(order, buf, rowstart, counts, indptr, indices, 0, m)
    return indptr, indices


@njit(cache=True, fastmath=False, parallel=True)
def _build_cell_candidates_parallel(pos, cutoff):
    m = pos.shape[0]
    order, start, scoord, nd, dense, hbits, ps = _build_candidates_core(pos, cutoff)
    nchunk = (m + _CHUNK - 1) // _CHUNK
    ub = np.zeros(nchunk + 1, dtype=np.int64)
    for c in prange(nchunk):
        ub[c + 1] = _chunk_upper_bound(c, m, scoord, start, nd, dense, hbits)
    for c in range(nchunk):
        ub[c + 1] += ub[c]
    buf = np.empty(ub[nchunk], dtype=np.int32)
    rowstart = np.empty(m, dtype=np.int64)
    counts = np.empty(m, dtype=np.int64)
    cut2 = cutoff * cutoff
    for c in prange(nchunk):
        _chunk_search(c, m, ps, scoord, start, nd, dense, hbits, cut2, ub[c], buf, rowstart, counts)
    indptr = np.zeros(m + 1, dtype=np.int64)
    for s in range(m):
        indptr[order[s] + 1] = counts[s]
    for i in range(m):
        indptr[i + 1] += indptr[i]
    indices = np.empty(indptr[m], dtype=np.int64)
    for c in prange(nchunk):
        _assemble(order, buf, rowstart, counts, indptr, indices, c * _CHUNK, min(m, (c + 1) * _CHUNK))
    return indptr, indices


def _as_points(x: np.ndarray, name: str) -> np.ndarray:
    a = np.ascontiguousarray(x, dtype=np.float64)
    if a.ndim != 2 or a.shape[1] != 3:
        if a.ndim == 2 and a.shape[0] == 0:
            return np.empty((0, 3))
        raise ValueError(f"{name} must have shape (n, 3), got {a.shape}")
    return a


def build_cell_candidates(positions: np.ndarray, cutoff: float) -> tuple[np.ndarray, np.ndarray]:
    """All ordered node pairs ``(i, j)``, ``i != j``, with ``||p_i - p_j|| <= cutoff`` (exact).

    O(M) cell list: nodes are binned into cubic cells of side slightly above ``cutoff``,
    counting-sorted by cell (for memory locality) and each node is compared with the nodes of its
    27-cell stencil.  The grid is dense (row-major cell ids) when the number of cells is O(M);
    otherwise (sparse clouds, huge extents) cells are hashed into a table of ``>= 2M`` buckets,
    with stencil buckets deduplicated, so memory stays O(M) for any extent.  Every candidate is
    tested with ``d2 <= cutoff**2``; the result is the exact ``<=`` neighbourhood.

    Parameters
    ----------
    positions : (M, 3) float64
        Node positions [m].  2-D data may simply use ``z = 0``.
    cutoff : float
        Distance threshold [m], ``>= 0``.

    Returns
    -------
    indptr : (M+1,) int64
        CSR row pointer in the caller's node order.
    indices : (K,) int64
        Neighbour indices; row ``i`` is ``indices[indptr[i]:indptr[i+1]]`` (unsorted).  The list
        is symmetric (``j`` in row ``i`` iff ``i`` in row ``j``) and has no self-pairs.
    """
    pos = _as_points(positions, "positions")
    cutoff = float(cutoff)
    if not cutoff >= 0.0:
        raise ValueError(f"cutoff must be >= 0, got {cutoff}")
    if pos.shape[0] >= 2**31 - 1:
        raise ValueError("at most 2**31 - 2 nodes are supported")
    if pos.shape[0] >= PARALLEL_THRESHOLD:
        return _build_cell_candidates_parallel(pos, cutoff)
    return _build_cell_candidates_serial(pos, cutoff)


# --------------------------------------------------------------------------------------------
# Control law on a candidate CSR list
# --------------------------------------------------------------------------------------------
@njit(cache=True, fastmath=False)
def _control_row(i, pa, pr, pb, indptr, indices, r2, gain, anchor_w, u, deg, ddeg):
    na = pa.shape[0]
    xi = pa[i, 0]
    yi = pa[i, 1]
    zi = pa[i, 2]
    ex = pr[i, 0] - xi  # p^r_i - p_i
    ey = pr[i, 1] - yi
    ez = pr[i, 2] - zi
    sx = 0.0
    sy = 0.0
    sz = 0.0
    nd_ = 0
    nt = 0
    for k in range(indptr[i], indptr[i + 1]):
        j = indices[k]
        if j < na:
            dx = pa[j, 0] - xi
            dy = pa[j, 1] - yi
            dz = pa[j, 2] - zi
            if dx * dx + dy * dy + dz * dz <= r2:
                # (p_j - p_i) - (p^r_j - p^r_i)
                sx += dx - (pr[j, 0] - pr[i, 0])
                sy += dy - (pr[j, 1] - pr[i, 1])
                sz += dz - (pr[j, 2] - pr[i, 2])
                nd_ += 1
        else:
            jb = j - na
            dx = pb[jb, 0] - xi
            dy = pb[jb, 1] - yi
            dz = pb[jb, 2] - zi
            if dx * dx + dy * dy + dz * dz <= r2:
                nt += 1  # target: (p_j - p_i) - (p_j - p^r_i) = p^r_i - p_i
    c = nt + anchor_w[i]
    u[i, 0] = gain * (sx + c * ex)
    u[i, 1] = gain * (sy + c * ey)
    u[i, 2] = gain * (sz + c * ez)
    deg[i] = nd_ + nt
    ddeg[i] = nd_


@njit(cache=True, fastmath=False)
def _edge_error_control_serial(pa, pr, pb, indptr, indices, radius, gain, anchor_w):
    na = pa.shape[0]
    u = np.empty((na, 3))
    deg = np.empty(na, dtype=np.int64)
    ddeg = np.empty(na, dtype=np.int64)
    r2 = radius * radius
    for i in range(na):
        _control_row(i, pa, pr, pb, indptr, indices, r2, gain, anchor_w, u, deg, ddeg)
    return u, deg, ddeg


@njit(cache=True, fastmath=False, parallel=True)
def _edge_error_control_parallel(pa, pr, pb, indptr, indices, radius, gain, anchor_w):
    na = pa.shape[0]
    u = np.empty((na, 3))
    deg = np.empty(na, dtype=np.int64)
    ddeg = np.empty(na, dtype=np.int64)
    r2 = radius * radius
    for i in prange(na):
        _control_row(i, pa, pr, pb, indptr, indices, r2, gain, anchor_w, u, deg, ddeg)
    return u, deg, ddeg


def _check_csr(indptr: np.ndarray, indices: np.ndarray, na: int, m: int) -> tuple:
    ip = np.ascontiguousarray(indptr, dtype=np.int64)
    ix = np.ascontiguousarray(indices, dtype=np.int64)
    if ip.ndim != 1 or ip.shape[0] < na + 1:
        raise ValueError(f"indptr must have length >= Na + 1 = {na + 1}, got {ip.shape}")
    if ix.ndim != 1:
        raise ValueError("indices must be 1-D")
    return ip, ix


def edge_error_control_csr(
    drone_pos: np.ndarray,
    drone_ref: np.ndarray,
    target_pos: np.ndarray,
    indptr: np.ndarray,
    indices: np.ndarray,
    radius: float,
    gain: float,
    anchor_weight: np.ndarray | float,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Edge-error control law (paper eq. 5, plus optional anchor edge) on the exact radius graph.

    .. math::

        u_i = k \\Big(\\sum_{j \\in N_i} ((p_j - p_i) - (p^r_j - p^r_i)) + w_i (p^r_i - p_i)\\Big)

    with :math:`N_i = \\{j \\ne i: \\|p_j - p_i\\| \\le r\\}` over drones and targets and
    :math:`p^r_j = p_j` for targets.  ``N_i`` is obtained by filtering the candidate row ``i``
    with the true distance, so any superset candidate list (e.g. a Verlet list with cutoff
    ``r + skin`` that is still valid) yields the exact result.

    Parameters
    ----------
    drone_pos : (Na, 3) float64
        Drone positions :math:`p_a` [m]; nodes ``0 .. Na-1``.
    drone_ref : (Na, 3) float64
        Enforced drone references :math:`p^r_a` [m].
    target_pos : (Nb, 3) float64
        Target positions :math:`p_b` [m]; nodes ``Na .. Na+Nb-1``.
    indptr : (>= Na+1,) int64
        CSR row pointer of the candidate list over all nodes; only drone rows are read.
    indices : (K,) int64
        Candidate node indices (drones and targets), no self-pairs.
    radius : float
        Observation radius ``r`` [m]; edges use ``<= r``.
    gain : float
        Scalar gain ``k`` [1/s].
    anchor_weight : (Na,) float64 or float
        Weight ``w_i >= 0`` of the virtual edge to the world anchor (0 = paper's eq. 5).

    Returns
    -------
    u : (Na, 3) float64
        Control velocities [m/s].
    degree : (Na,) int64
        Number of true neighbours (drones + targets).
    drone_degree : (Na,) int64
        Number of true drone neighbours.
    """
    pa = _as_points(drone_pos, "drone_pos")
    na = pa.shape[0]
    pr = _as_points(drone_ref, "drone_ref")
    pb = _as_points(target_pos, "target_pos")
    if pr.shape[0] != na:
        raise ValueError("drone_ref must have the same shape as drone_pos")
    ip, ix = _check_csr(indptr, indices, na, na + pb.shape[0])
    w = np.ascontiguousarray(np.broadcast_to(np.asarray(anchor_weight, dtype=np.float64), (na,)))
    if na >= PARALLEL_THRESHOLD:
        fn = _edge_error_control_parallel
    else:
        fn = _edge_error_control_serial
    return fn(pa, pr, pb, ip, ix, float(radius), float(gain), w)


# --------------------------------------------------------------------------------------------
# Exact edge list
# --------------------------------------------------------------------------------------------
@njit(cache=True, fastmath=False)
def _edge_row(i, pa, pb, indptr, indices, r2, out, w):
    """Count (``out`` is None-like size-0) or write the edges of drone row ``i``; sorted by j."""
    na = pa.shape[0]
    n = 0
    for k in range(indptr[i], indptr[i + 1]):
        j = indices[k]
        if j < na:
            if j <= i:
                continue
            dx = pa[j, 0] - pa[i, 0]
            dy = pa[j, 1] - pa[i, 1]
            dz = pa[j, 2] - pa[i, 2]
        else:
            dx = pb[j - na, 0] - pa[i, 0]
            dy = pb[j - na, 1] - pa[i, 1]
            dz = pb[j - na, 2] - pa[i, 2]
        if dx * dx + dy * dy + dz * dz <= r2:
            if out.shape[0] > 0:
                # insertion sort on j within the row
                q = w + n
                while q > w and out[q - 1, 1] > j:
                    out[q, 0] = i
                    out[q, 1] = out[q - 1, 1]
                    q -= 1
                out[q, 0] = i
                out[q, 1] = j
            n += 1
    return n


@njit(cache=True, fastmath=False, parallel=True)
def _radius_edges(pa, pb, indptr, indices, radius):
    na = pa.shape[0]
    r2 = radius * radius
    cnt = np.zeros(na + 1, dtype=np.int64)
    empty = np.empty((0, 2), dtype=np.int64)
    for i in prange(na):
        cnt[i + 1] = _edge_row(i, pa, pb, indptr, indices, r2, empty, 0)
    for i in range(na):
        cnt[i + 1] += cnt[i]
    out = np.empty((cnt[na], 2), dtype=np.int64)
    if cnt[na] > 0:
        for i in prange(na):
            _edge_row(i, pa, pb, indptr, indices, r2, out, cnt[i])
    return out


def radius_edges_from_candidates(
    drone_pos: np.ndarray,
    target_pos: np.ndarray,
    indptr: np.ndarray,
    indices: np.ndarray,
    radius: float,
) -> np.ndarray:
    """Exact edge list of the radius graph restricted to edges with a drone end point.

    Parameters
    ----------
    drone_pos : (Na, 3) float64
        Drone positions [m] (nodes ``0 .. Na-1``).
    target_pos : (Nb, 3) float64
        Target positions [m] (nodes ``Na .. Na+Nb-1``).
    indptr, indices : CSR candidate list over all nodes (any superset of the radius graph whose
        drone rows are symmetric among drones, e.g. from :func:`build_cell_candidates` or
        :class:`uavgent.neighbours.VerletList`).
    radius : float
        Observation radius ``r`` [m]; edges use ``<= r``.

    Returns
    -------
    edges : (m, 2) int64
        Rows ``(i, j)`` with ``i`` a drone and ``j`` a node index; drone-drone edges appear once
        with ``i < j``; drone-target edges have ``j >= Na``.  Target-target pairs are not
        included.  Sorted lexicographically by ``(i, j)``.
    """
    pa = _as_points(drone_pos, "drone_pos")
    pb = _as_points(target_pos, "target_pos")
    ip, ix = _check_csr(indptr, indices, pa.shape[0], pa.shape[0] + pb.shape[0])
    return _radius_edges(pa, pb, ip, ix, float(radius))


def _num_threads() -> int:
    return int(nb.get_num_threads())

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

Public functions
----------------
* :func:`build_sorted_candidates` -- exact, O(M) cell-list construction of the *cell-sorted half
  list* of node pairs within a cutoff distance (each pair stored once, nodes renumbered by cell
  for memory locality); :func:`sorted_to_caller` mirrors it into a symmetric CSR list in the
  caller's node order.
* :func:`edge_error_control_sorted`, :func:`build_and_control_sorted` -- the control law on the
  sorted half list (typically a Verlet list with cutoff ``r + skin``, see
  :mod:`uavgent.inner.fast.neighbours`), the second one fused with the rebuild.  The true radius
  graph is recovered exactly by filtering every candidate with ``||p_i - p_j|| <= r``.  This is
  what :meth:`uavgent.inner.fast.neighbours.VerletList.control` (and so the package's inner
  loop) uses.
* :func:`edge_error_control_csr` -- the same law on a caller-order CSR candidate list.  Kept only
  as the baseline of ``benchmarks/inner_loop.py`` (its ``csr`` columns, quoted in
  ``docs/performance.md``): the sorted path is 2-3x faster at 10^5 drones in random order, whose
  caller-order list and neighbour gathers miss the caches.

Node convention: candidate lists are indexed over ``M = Na + Nb`` nodes, drones first
(``0 .. Na-1``) then targets (``Na .. Na+Nb-1``).  Positions are in metres (any consistent
length unit) and must be finite; ``(n, d)`` arrays with ``d < 3`` are zero-padded.  ``u`` is in
m/s when ``gain`` is in 1/s.

The public functions are thin Python wrappers (validation, dtype/contiguity normalisation, and
the choice between a serial and a parallel variant by problem size) around
``@njit(cache=True, fastmath=False)`` kernels (leading underscore) that other numba code can
call directly.  A kernel with a parallel variant is written once, as a plain function whose
outer loops use ``prange``, and compiled twice by :func:`_serial_and_parallel` (see
``docs/decisions/011-kernel-variants.md``).  All results are deterministic and independent of
the number of threads.
"""

from __future__ import annotations

import os
import types
from collections.abc import Callable
from typing import NamedTuple

import numpy as np
from numba import njit, prange

__all__ = [
    "FUSED_PARALLEL_THRESHOLD",
    "PARALLEL_THRESHOLD",
    "SortedCandidates",
    "build_and_control_sorted",
    "build_sorted_candidates",
    "edge_error_control_csr",
    "edge_error_control_sorted",
    "sorted_to_caller",
]

#: Problem size (nodes / rows) from which the ``prange`` variants are used.  Below it the
#: serial kernels win on 2 cores: a parallel region costs a few microseconds to launch (tens
#: with passive waiting, see below) and a step has ~5 of them.  Override with the environment
#: variable ``UAVGENT_PARALLEL_THRESHOLD`` (a huge value keeps everything serial).
PARALLEL_THRESHOLD = int(os.environ.get("UAVGENT_PARALLEL_THRESHOLD", "32768"))

#: Nodes from which :func:`build_and_control_sorted` (a Verlet rebuild fused with the control
#: law, one parallel region per phase) runs its ``prange`` variant.  Environment variable
#: ``UAVGENT_FUSED_PARALLEL_THRESHOLD``.
FUSED_PARALLEL_THRESHOLD = int(
    os.environ.get("UAVGENT_FUSED_PARALLEL_THRESHOLD", str(PARALLEL_THRESHOLD))
)

# numba's OpenMP worker threads spin while waiting by default.  On a small machine shared with
# other jobs (2 cores here) a spinning or descheduled worker stalls every parallel region and
# made parallel steps 2-5x *slower* than serial; passive waiting keeps the parallel kernels at
# least as fast as the serial ones under load at the price of a few microseconds per region.
# Only a default: an explicit OMP_WAIT_POLICY (or another threading layer) is respected.
os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")

# Cell coordinates are clamped to [0, _MAX_CELLS_PER_DIM) per axis.  Clamping is monotone, so two
# points whose cell coordinates differ by at most one still do after clamping: adjacency (and
# hence exactness) is preserved; only far-apart cells may merge (more candidates, never fewer).
_MAX_CELLS_PER_DIM = 1 << 20
_MASK = (1 << 20) - 1
_CHUNK = 512  # sorted nodes per work item of the search (fixed => deterministic output)
_BLOCK = 4  # nodes per unrolled block of the dense search (see _scan_runs)
_PAD = _BLOCK  # NaN padding nodes after the sorted positions (read by a block's tail)
_SLACK = 1024  # extra stores per chunk region sized from a per-node hint (see _build_control)
_FIB = np.uint64(0x9E3779B97F4A7C15)  # Fibonacci hashing multiplier


class _Variants(NamedTuple):
    """One kernel body compiled twice: ``serial`` (``prange`` runs as ``range``), ``parallel``."""

    serial: Callable
    parallel: Callable

    def pick(self, parallel: bool) -> Callable:
        """The parallel variant if ``parallel``, else the serial one."""
        return self.parallel if parallel else self.serial


def _serial_and_parallel(body: Callable) -> _Variants:
    """Compile ``body`` (a plain function whose outer loops use ``prange``) both ways.

    With ``parallel=False`` numba runs ``prange`` as ``range``, so both variants execute the
    same statements; a body whose iterations write disjoint entries (every one here) gives
    bitwise equal results either way.  The parallel variant is compiled from a copy of the
    function under the name ``<name>_parallel``: numba's on-disk cache is keyed by qualified
    name and bytecode but not by compile options, so two dispatchers of one function object
    would load each other's machine code.
    """
    twin = types.FunctionType(
        body.__code__, body.__globals__, f"{body.__name__}_parallel", body.__defaults__
    )
    twin.__qualname__ = f"{body.__qualname__}_parallel"
    twin.__doc__ = body.__doc__
    return _Variants(
        njit(cache=True, fastmath=False)(body),
        njit(cache=True, fastmath=False, parallel=True)(twin),
    )


class SortedCandidates(NamedTuple):
    """Cell-sorted half candidate list (every unordered pair once).

    Attributes
    ----------
    order : (M,) int64
        Sorted node ``s`` is caller node ``order[s]`` (row-major cell order, z fastest).
    start, count : (M,) int64
        Forward neighbours of sorted node ``s`` are ``buf[start[s] : start[s] + count[s]]``.
    buf : (B,) int32
        Sorted-space neighbour indices (with unused gaps between work chunks).
    slabs : (S+1,) int64
        Sorted-index boundaries of slabs of whole cell planes.  If ``local``, the forward
        neighbours of slab ``k`` lie in slabs ``k`` and ``k+1``, so even slabs (then odd slabs)
        can be processed concurrently without write conflicts.
    local : bool
        Whether the slab property holds (dense grid; False for the hashed grid).
    n_pairs : int
        Number of unordered candidate pairs.
    """

    order: np.ndarray
    start: np.ndarray
    count: np.ndarray
    buf: np.ndarray
    slabs: np.ndarray
    local: bool
    n_pairs: int


# --------------------------------------------------------------------------------------------
# Cell binning
# --------------------------------------------------------------------------------------------
@njit(cache=True, fastmath=False)
def _cell_count(span):
    """Number of cells covering ``span`` cell sides (clamped; NaN/inf-safe)."""
    if not (span < _MAX_CELLS_PER_DIM - 1):
        return np.int64(_MAX_CELLS_PER_DIM)
    return np.int64(span) + 1


@njit(cache=True, fastmath=False)
def _cell_coord(d, inv_h, n):
    c = d * inv_h
    if not (c >= 0.0):
        return np.int64(0)
    if c >= n - 1:
        return n - 1
    return np.int64(c)


@njit(cache=True, fastmath=False)
def _hash_lin(lin, hbits):
    return np.int64((np.uint64(lin) * _FIB) >> np.uint64(64 - hbits))


@njit(cache=True, fastmath=False)
def _bin_nodes(pos, cutoff):
    """Bin nodes into cubic cells of side >= cutoff and counting-sort them by cell.

    Returns ``(order, start, slin, nd, dense, hbits, finite)``: ``order[s]`` = caller index of
    sorted node ``s``; nodes of bucket ``b`` are sorted ``start[b] .. start[b+1]-1``;
    ``slin[s]`` = packed cell coordinates ``a << 40 | b << 20 | c`` of sorted node ``s``;
    ``nd`` = cells per axis.  ``dense``: bucket = row-major cell id; else bucket = Fibonacci
    hash of the cell into ``2**hbits >= 2M`` buckets (sparse clouds / huge extents).
    """
    m = pos.shape[0]
    lx = np.inf
    ly = np.inf
    lz = np.inf
    hx = -np.inf
    hy = -np.inf
    hz = -np.inf
    finite = True
    for i in range(m):
        x = pos[i, 0]
        y = pos[i, 1]
        z = pos[i, 2]
        if not (np.isfinite(x) and np.isfinite(y) and np.isfinite(z)):
            finite = False
        lx = min(lx, x)
        ly = min(ly, y)
        lz = min(lz, z)
        hx = max(hx, x)
        hy = max(hy, y)
        hz = max(hz, z)
    ext = 0.0
    if m > 0:
        ext = max(hx - lx, hy - ly, hz - lz)
    # Cell side: cutoff plus a margin that dominates the rounding error of (x - lo) / h
    # (<= ~1e-15 ext / h), so two points at distance <= cutoff never land two cells apart.
    h = cutoff * (1.0 + 1e-12) + 1e-12 * ext
    single = not np.isfinite(h)  # overflowed extent: a single cell (still exact)
    if not (h > 0.0):
        h = 1.0  # M <= 1, or identical points with cutoff 0
    inv_h = 0.0 if single else 1.0 / h
    nd = np.ones(3, dtype=np.int64)
    if m > 0 and not single:
        nd[0] = _cell_count((hx - lx) * inv_h)
        nd[1] = _cell_count((hy - ly) * inv_h)
        nd[2] = _cell_count((hz - lz) * inv_h)
    n0 = nd[0]
    n1 = nd[1]
    n2 = nd[2]
    dense = float(n0) * float(n1) * float(n2) <= 4.0 * m + 64.0
    hbits = np.int64(1)
    while (np.int64(1) << hbits) < 2 * m:
        hbits += 1
    nbkt = n0 * n1 * n2 if dense else np.int64(1) << hbits

    lin = np.empty(m, dtype=np.int64)
    key = np.empty(m, dtype=np.int64)
    cnt = np.zeros(nbkt + 1, dtype=np.int64)
    for i in range(m):
        a = _cell_coord(pos[i, 0] - lx, inv_h, n0)
        b = _cell_coord(pos[i, 1] - ly, inv_h, n1)
        c = _cell_coord(pos[i, 2] - lz, inv_h, n2)
        li = (a << 40) | (b << 20) | c
        lin[i] = li
        k = (a * n1 + b) * n2 + c if dense else _hash_lin(li, hbits)
        key[i] = k
        cnt[k + 1] += 1
    for b in range(nbkt):
        cnt[b + 1] += cnt[b]
    start = cnt
    cur = start[:-1].copy()
    order = np.empty(m, dtype=np.int64)
    for i in range(m):
        k = key[i]
        order[cur[k]] = i
        cur[k] += 1
    slin = np.empty(m, dtype=np.int64)
    for s in range(m):
        slin[s] = lin[order[s]]
    return order, start, slin, nd, dense, hbits, finite


# --------------------------------------------------------------------------------------------
# Half-stencil search
# --------------------------------------------------------------------------------------------
# Half stencil: the 13 cells whose offset (da, db, dc) is lexicographically positive, plus the
# node's own cell restricted to later sorted nodes.  Every unordered pair of nodes in adjacent
# cells is examined exactly once, from the node whose cell comes first.
@njit(cache=True, fastmath=False)
def _fwd_runs_dense(s, slin, start, nd, runs):
    """Forward candidate ranges ``[runs[2q], runs[2q+1])`` of sorted node ``s`` (dense grid).

    Cells are numbered row-major with z fastest, so z-neighbouring cells are contiguous: the own
    cell (after ``s``) plus its ``+z`` cell form one range, then the rows ``(a, b+1)``,
    ``(a+1, b-1)``, ``(a+1, b)``, ``(a+1, b+1)`` over ``c-1 .. c+1``.  At most 5 ranges.
    """
    li = slin[s]
    a0 = li >> 40
    b0 = (li >> 20) & _MASK
    c0 = li & _MASK
    n1 = nd[1]
    n2 = nd[2]
    cid = (a0 * n1 + b0) * n2 + c0
    runs[0] = s + 1
    runs[1] = start[cid + 2] if c0 + 1 < n2 else start[cid + 1]
    nrun = 1
    clo = max(c0 - 1, 0)
    chi = min(c0 + 1, n2 - 1) + 1
    if b0 + 1 < n1:
        base = (a0 * n1 + b0 + 1) * n2
        runs[2] = start[base + clo]
        runs[3] = start[base + chi]
        nrun = 2
    if a0 + 1 < nd[0]:
        for b in range(max(b0 - 1, 0), min(b0 + 1, n1 - 1) + 1):
            base = ((a0 + 1) * n1 + b) * n2
            runs[2 * nrun] = start[base + clo]
            runs[2 * nrun + 1] = start[base + chi]
            nrun += 1
    return nrun


@njit(cache=True, fastmath=False)
def _fwd_cells_hash(s, slin, nd, hbits, cells):
    """Own cell, then the (up to 13) forward cells of sorted node ``s``: rows (bucket, lin)."""
    li = slin[s]
    a0 = li >> 40
    b0 = (li >> 20) & _MASK
    c0 = li & _MASK
    n = 0
    for da in range(0, 2):
        for db in range(-1, 2):
            for dc in range(-1, 2):
                if da == 0 and (db < 0 or (db == 0 and dc < 0)):
                    continue
                a = a0 + da
                b = b0 + db
                c = c0 + dc
                if a >= nd[0] or b < 0 or b >= nd[1] or c < 0 or c >= nd[2]:
                    continue
                lc = (a << 40) | (b << 20) | c
                cells[n, 0] = _hash_lin(lc, hbits)
                cells[n, 1] = lc
                n += 1
    return n


@njit(cache=True, fastmath=False)
def _chunk_bound(cidx, m, slin, start, nd, dense, hbits):
    """Number of distance tests of chunk ``cidx`` (upper bound of its forward hits)."""
    runs = np.empty(10, dtype=np.int64)
    cells = np.empty((14, 2), dtype=np.int64)
    tot = 0
    prev = -1
    end0 = 0
    rest = 0
    for s in range(cidx * _CHUNK, min(m, (cidx + 1) * _CHUNK)):
        if dense:
            if slin[s] != prev:  # runs 1.. depend on the cell only: once per cell
                prev = slin[s]
                nrun = _fwd_runs_dense(s, slin, start, nd, runs)
                end0 = runs[1]
                rest = 0
                for q in range(1, nrun):
                    rest += runs[2 * q + 1] - runs[2 * q]
            tot += end0 - s - 1 + rest
        else:
            ncell = _fwd_cells_hash(s, slin, nd, hbits, cells)
            for q in range(ncell):
                tot += start[cells[q, 0] + 1] - start[cells[q, 0]]
    return tot


@njit(cache=True, fastmath=False, inline="always")
def _scan_runs(s, ps, runs, nrun, cut2, w, buf):
    """Forward neighbours (``d2 <= cut2``) of sorted node ``s`` in the ranges ``runs`` (dense).

    Each range is scanned in fixed blocks of :data:`_BLOCK` nodes (unrolled, tail lanes masked
    by ``t < end``): the ranges are short (~2-10 nodes) and of random length, and a loop per
    node and range whose exit is mispredicted cost more than the distance tests themselves
    (blocks of 4 halved the search time at 10^4 nodes, decision 030).  Reads up to
    ``_BLOCK - 1`` nodes past a range, so ``ps`` carries :data:`_PAD` padding nodes.  Stores
    are branch-free (always store, advance on a hit); ``buf`` has room for one store per test
    plus :data:`_BLOCK` slack.  Returns the new write position (uint64).
    """
    x = ps[3 * s]
    y = ps[3 * s + 1]
    z = ps[3 * s + 2]
    for q in range(nrun):
        # unsigned indices on a flat array: no negative-index wraparound code in the
        # hottest loop of the module
        r1 = np.uint64(runs[2 * q + 1])
        t0 = np.uint64(runs[2 * q])
        while t0 < r1:
            for j in range(_BLOCK):
                t = t0 + np.uint64(j)
                k = np.uint64(3) * t
                dx = ps[k] - x
                dy = ps[k + np.uint64(1)] - y
                dz = ps[k + np.uint64(2)] - z
                buf[w] = t
                w += np.uint64((dx * dx + dy * dy + dz * dz <= cut2) & (t < r1))
            t0 += np.uint64(_BLOCK)
    return w


@njit(cache=True, fastmath=False, inline="always")
def _hash_row(s, ps, slin, start, nd, hbits, cut2, w, buf, cells):
    """Forward neighbours (``d2 <= cut2``) of sorted node ``s`` on the hashed grid, written to
    ``buf[w:]`` (branch-free stores); returns the new write position (uint64)."""
    x = ps[3 * s]
    y = ps[3 * s + 1]
    z = ps[3 * s + 2]
    ncell = _fwd_cells_hash(s, slin, nd, hbits, cells)
    for q in range(ncell):
        lc = cells[q, 1]
        for t in range(start[cells[q, 0]], start[cells[q, 0] + 1]):
            # a bucket may hold nodes of other (colliding) cells: keep only this cell,
            # and in the own cell (q == 0) only later nodes
            if slin[t] != lc or (q == 0 and t <= s):
                continue
            dx = ps[3 * t] - x
            dy = ps[3 * t + 1] - y
            dz = ps[3 * t + 2] - z
            buf[w] = t
            w += np.uint64(dx * dx + dy * dy + dz * dz <= cut2)
    return w


@njit(cache=True, fastmath=False)
def _search_rows_into(lo, hi, ps, slin, start, nd, dense, hbits, cut2, wcur, buf, fstart, nf):
    """Forward lists of sorted rows ``lo .. hi``; row ``s`` is appended at ``wcur[s // _CHUNK]``
    (its chunk's region of ``buf``).  The dense and hashed grids have separate loops: one loop
    with both row kinds compiled to a search twice as slow."""
    runs = np.empty(10, dtype=np.int64)
    cells = np.empty((14, 2), dtype=np.int64)
    if dense:
        prev = np.int64(-1)
        nrun = np.int64(0)
        for s in range(lo, hi):
            if slin[s] != prev:  # the ranges but the own one depend on the cell only
                prev = slin[s]
                nrun = _fwd_runs_dense(s, slin, start, nd, runs)
            runs[0] = s + 1
            c = s // _CHUNK
            w0 = wcur[c]
            w = _scan_runs(s, ps, runs, nrun, cut2, np.uint64(w0), buf)
            fstart[s] = w0
            nf[s] = np.int64(w) - w0
            wcur[c] = np.int64(w)
    else:
        for s in range(lo, hi):
            c = s // _CHUNK
            w0 = wcur[c]
            w = _hash_row(s, ps, slin, start, nd, hbits, cut2, np.uint64(w0), buf, cells)
            fstart[s] = w0
            nf[s] = np.int64(w) - w0
            wcur[c] = np.int64(w)


@njit(cache=True, fastmath=False)
def _chunk_search(cidx, m, ps, slin, start, nd, dense, hbits, cut2, w0, buf, fstart, nf):
    """Forward lists of the sorted nodes of chunk ``cidx``, written from ``buf[w0]`` on."""
    wcur = np.empty(cidx + 1, dtype=np.int64)
    wcur[cidx] = w0
    lo = cidx * _CHUNK
    _search_rows_into(lo, min(m, lo + _CHUNK), ps, slin, start, nd, dense, hbits, cut2, wcur,
                      buf, fstart, nf)  # fmt: skip


@njit(cache=True, fastmath=False)
def _padded_positions(m):
    """Flat (3 (m + _PAD),) buffer for sorted positions, the padding nodes NaN (never hit)."""
    ps = np.empty(3 * (m + _PAD))
    ps[3 * m :] = np.nan
    return ps


@njit(cache=True, fastmath=False)
def _gather_rows(lo, hi, pos, order, ps):
    """Flat sorted copy of the positions: ``ps[3 s : 3 s + 3] = pos[order[s]]``."""
    for s in range(lo, hi):
        o = order[s]
        ps[3 * s] = pos[o, 0]
        ps[3 * s + 1] = pos[o, 1]
        ps[3 * s + 2] = pos[o, 2]


@njit(cache=True, fastmath=False)
def _make_slabs(start, nd, dense, m):
    """Slab boundaries: runs of whole x-planes with >= ~m/64 nodes each (see SortedCandidates)."""
    if not dense or m == 0:
        out = np.empty(2, dtype=np.int64)
        out[0] = 0
        out[1] = m
        return out
    plane = nd[1] * nd[2]
    target = max(m // 64, 1)
    tmp = np.empty(nd[0] + 1, dtype=np.int64)
    tmp[0] = 0
    ns = 0
    for a in range(nd[0]):
        e = start[(a + 1) * plane]
        if e - tmp[ns] >= target or a == nd[0] - 1:
            ns += 1
            tmp[ns] = e
    return tmp[: ns + 1].copy()


def _sorted_candidates(pos, cutoff):
    """Cell-sorted half list of ``pos`` (see :func:`build_sorted_candidates`); one body for
    both variants (work items are whole chunks, so the output does not depend on threads)."""
    m = pos.shape[0]
    order, start, slin, nd, dense, hbits, finite = _bin_nodes(pos, cutoff)
    ps = _padded_positions(m)
    nchunk = (m + _CHUNK - 1) // _CHUNK
    ub = np.zeros(nchunk + 1, dtype=np.int64)
    for c in prange(nchunk):
        _gather_rows(c * _CHUNK, min(m, (c + 1) * _CHUNK), pos, order, ps)
        ub[c + 1] = _chunk_bound(c, m, slin, start, nd, dense, hbits) + _BLOCK
    for c in range(nchunk):
        ub[c + 1] += ub[c]
    buf = np.empty(ub[nchunk] + 1, dtype=np.int32)
    fstart = np.empty(m, dtype=np.int64)
    nf = np.empty(m, dtype=np.int64)
    cut2 = cutoff * cutoff
    for c in prange(nchunk):
        _chunk_search(c, m, ps, slin, start, nd, dense, hbits, cut2, ub[c], buf, fstart, nf)
    slabs = _make_slabs(start, nd, dense, m)
    return order, fstart, nf, buf, slabs, dense, finite


_SORTED_CANDIDATES = _serial_and_parallel(_sorted_candidates)


@njit(cache=True, fastmath=False)
def _half_to_caller(order, fstart, nf, buf):
    """Symmetric caller-order CSR ``(indptr, indices)`` of a sorted half list."""
    m = order.shape[0]
    indptr = np.zeros(m + 1, dtype=np.int64)
    for s in range(m):
        indptr[order[s] + 1] += nf[s]
        for k in range(fstart[s], fstart[s] + nf[s]):
            indptr[order[buf[k]] + 1] += 1
    for i in range(m):
        indptr[i + 1] += indptr[i]
    cur = indptr[:-1].copy()
    indices = np.empty(indptr[m], dtype=np.int64)
    for s in range(m):
        os_ = order[s]
        for k in range(fstart[s], fstart[s] + nf[s]):
            ot = order[buf[k]]
            indices[cur[os_]] = ot
            cur[os_] += 1
            indices[cur[ot]] = os_
            cur[ot] += 1
    return indptr, indices


# --------------------------------------------------------------------------------------------
# Python wrappers: candidate lists
# --------------------------------------------------------------------------------------------
def _pad3(x: np.ndarray, name: str) -> np.ndarray:
    """``x`` as a C-contiguous (n, 3) float64 array; (n, d < 3) inputs are zero-padded."""
    a = np.asarray(x, dtype=np.float64)
    if a.ndim == 2 and a.shape[1] == 3:
        return np.ascontiguousarray(a)
    if a.ndim == 2 and a.shape[0] == 0:
        return np.empty((0, 3))
    if a.ndim == 2 and 1 <= a.shape[1] < 3:
        out = np.zeros((a.shape[0], 3))
        out[:, : a.shape[1]] = a
        return out
    raise ValueError(f"{name} must have shape (n, d) with 1 <= d <= 3, got {a.shape}")


def _weights(w: np.ndarray | float, n: int) -> np.ndarray:
    """Anchor weights as a contiguous (n,) float64 array (fast path for the common cases)."""
    if type(w) is np.ndarray and w.dtype == np.float64 and w.shape == (n,) and w.flags.c_contiguous:
        return w
    if np.ndim(w) == 0:
        return np.full(n, float(w))
    return np.ascontiguousarray(np.broadcast_to(np.asarray(w, dtype=np.float64), (n,)))


def build_sorted_candidates(positions: np.ndarray, cutoff: float) -> SortedCandidates:
    """Cell-sorted half list of all node pairs with ``||p_i - p_j|| <= cutoff`` (exact).

    O(M) cell list: nodes are binned into cubic cells of side slightly above ``cutoff`` (the
    margin dominates the rounding of the binning, so no pair is missed), counting-sorted by cell
    for memory locality, and every unordered pair in adjacent cells is tested once with
    ``d2 <= cutoff**2`` (half of the 27-cell stencil, branch-free compaction).  The grid is
    dense (row-major cell ids) when it has O(M) cells; otherwise (sparse clouds, huge extents)
    cells are hashed into ``>= 2M`` buckets and bucket entries are filtered by their exact cell,
    so memory stays O(M) for any extent.  M = 0 or 1, identical points and planar data are fine.

    Parameters
    ----------
    positions : (M, d) float64, d <= 3
        Node positions [m], finite.
    cutoff : float
        Distance threshold [m], ``>= 0``.

    Returns
    -------
    SortedCandidates
    """
    pos = _pad3(positions, "positions")
    cutoff = float(cutoff)
    if not cutoff >= 0.0:
        raise ValueError(f"cutoff must be >= 0, got {cutoff}")
    if pos.shape[0] >= 2**31 - 1:
        raise ValueError("at most 2**31 - 2 nodes are supported")
    fn = _SORTED_CANDIDATES.pick(pos.shape[0] >= PARALLEL_THRESHOLD)
    order, fstart, nf, buf, slabs, dense, finite = fn(pos, cutoff)
    if not finite:
        raise ValueError("positions must be finite")
    return SortedCandidates(order, fstart, nf, buf, slabs, bool(dense), int(nf.sum()))


def sorted_to_caller(sc: SortedCandidates) -> tuple[np.ndarray, np.ndarray]:
    """Symmetric CSR list of ``sc`` in the caller's node order.

    Returns
    -------
    indptr : (M+1,) int64
        CSR row pointer in the caller's node order.
    indices : (K,) int64
        Neighbour indices; row ``i`` is ``indices[indptr[i]:indptr[i+1]]`` (unordered).  The
        list is symmetric (``j`` in row ``i`` iff ``i`` in row ``j``), without self-pairs.
    """
    return _half_to_caller(sc.order, sc.start, sc.count, sc.buf)


def _control_inputs(
    drone_pos: np.ndarray,
    drone_ref: np.ndarray,
    target_pos: np.ndarray,
    anchor_weight: np.ndarray | float,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """``(pa, pr, pb, w)``: the control-law inputs padded to 3-D, with matching shapes."""
    pa = _pad3(drone_pos, "drone_pos")
    pr = _pad3(drone_ref, "drone_ref")
    pb = _pad3(target_pos, "target_pos")
    if pr.shape[0] != pa.shape[0]:
        raise ValueError("drone_ref must have the same shape as drone_pos")
    return pa, pr, pb, _weights(anchor_weight, pa.shape[0])


def _unpad(u: np.ndarray, like: np.ndarray) -> np.ndarray:
    """``u`` (n, 3) cut back to the dimension ``d`` of the caller's (n, d) array ``like``."""
    d = np.shape(like)[1] if np.ndim(like) == 2 else 3
    return u if d == 3 else np.ascontiguousarray(u[:, :d])


# --------------------------------------------------------------------------------------------
# Control law on a caller-order candidate CSR list
# --------------------------------------------------------------------------------------------
@njit(cache=True, fastmath=False)
def _control_row(i, pa, pt, pb, indptr, indices, r2, gain, anchor_w, u, deg, ddeg):
    """Row ``i`` of the law, using ``(p_j - p_i) - (p^r_j - p^r_i) = pt_j - pt_i``.

    ``pt = p - p^r`` (drones).  A target neighbour contributes ``p^r_i - p_i = -pt_i`` and the
    anchor edge ``w_i (p^r_i - p_i) = -w_i pt_i``, so ``u_i = k (S_i - (deg_i + w_i) pt_i)``
    with ``S_i`` the sum of ``pt_j`` over drone neighbours.  The distance test is written
    branch-free (mask multiply) because it is unpredictable (~45 % hits for skin 0.3 r).
    """
    na = pa.shape[0]
    xi = pa[i, 0]
    yi = pa[i, 1]
    zi = pa[i, 2]
    sx = 0.0
    sy = 0.0
    sz = 0.0
    cd = 0
    ct = 0
    for k in range(indptr[i], indptr[i + 1]):
        j = indices[k]
        if j < na:
            dx = pa[j, 0] - xi
            dy = pa[j, 1] - yi
            dz = pa[j, 2] - zi
            hit = dx * dx + dy * dy + dz * dz <= r2
            f = 1.0 if hit else 0.0
            sx += f * pt[j, 0]
            sy += f * pt[j, 1]
            sz += f * pt[j, 2]
            cd += hit
        else:
            jb = j - na
            dx = pb[jb, 0] - xi
            dy = pb[jb, 1] - yi
            dz = pb[jb, 2] - zi
            ct += dx * dx + dy * dy + dz * dz <= r2
    c = cd + ct + anchor_w[i]
    u[i, 0] = gain * (sx - c * pt[i, 0])
    u[i, 1] = gain * (sy - c * pt[i, 1])
    u[i, 2] = gain * (sz - c * pt[i, 2])
    deg[i] = cd + ct
    ddeg[i] = cd


def _edge_error_control(pa, pr, pb, indptr, indices, radius, gain, anchor_w):
    """The law on a caller-order candidate CSR list, row by row (rows are independent)."""
    na = pa.shape[0]
    pt = np.empty((na, 3))
    for i in prange(na):
        pt[i, 0] = pa[i, 0] - pr[i, 0]
        pt[i, 1] = pa[i, 1] - pr[i, 1]
        pt[i, 2] = pa[i, 2] - pr[i, 2]
    u = np.empty((na, 3))
    deg = np.empty(na, dtype=np.int64)
    ddeg = np.empty(na, dtype=np.int64)
    r2 = radius * radius
    for i in prange(na):
        _control_row(i, pa, pt, pb, indptr, indices, r2, gain, anchor_w, u, deg, ddeg)
    return u, deg, ddeg


_EDGE_ERROR_CONTROL = _serial_and_parallel(_edge_error_control)


def _check_csr(indptr: np.ndarray, indices: np.ndarray, na: int) -> tuple:
    """Contiguous int64 ``(indptr, indices)`` with at least the ``na`` drone rows."""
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
    """:func:`edge_error_control_sorted` on a caller-order CSR candidate list.

    The benchmark baseline (see the module docstring); the package evaluates the law on the
    sorted half list.  Each drone row is filtered with the true distance, so any superset
    candidate list yields the exact result, equal to the sorted path up to the summation order.

    Parameters
    ----------
    drone_pos, drone_ref : (Na, d) float64
        Drone positions and references [m]; nodes ``0 .. Na-1``.
    target_pos : (Nb, d) float64
        Target positions [m]; nodes ``Na .. Na+Nb-1``.
    indptr : (>= Na+1,) int64
        CSR row pointer of the candidate list over all nodes; only drone rows are read.
    indices : (K,) int64
        Candidate node indices (drones and targets), no self-pairs.
    radius, gain, anchor_weight
        As in :func:`edge_error_control_sorted`.

    Returns
    -------
    u : (Na, d) float64, degree : (Na,) int64, drone_degree : (Na,) int64
        As in :func:`edge_error_control_sorted`.
    """
    pa, pr, pb, w = _control_inputs(drone_pos, drone_ref, target_pos, anchor_weight)
    ip, ix = _check_csr(indptr, indices, pa.shape[0])
    fn = _EDGE_ERROR_CONTROL.pick(pa.shape[0] >= PARALLEL_THRESHOLD)
    u, deg, ddeg = fn(pa, pr, pb, ip, ix, float(radius), float(gain), w)
    return _unpad(u, drone_pos), deg, ddeg


# --------------------------------------------------------------------------------------------
# Fused control on the sorted half list
# --------------------------------------------------------------------------------------------
@njit(cache=True, fastmath=False)
def _gather_state(lo, hi, pa, pr, pb, order, P, T):
    """Sorted copies: flat ``P[3s:3s+3] = p``; ``T[s] = (p - p^r, 1)`` (drone) / 0 (target)."""
    na = pa.shape[0]
    for s in range(lo, hi):
        o = order[s]
        if o < na:
            for k in range(3):
                P[3 * s + k] = pa[o, k]
                T[s, k] = pa[o, k] - pr[o, k]
            T[s, 3] = 1.0
        else:
            for k in range(3):
                P[3 * s + k] = pb[o - na, k]
                T[s, k] = 0.0  # targets: p^r_j = p_j, so pt_j = 0
            T[s, 3] = 0.0


@njit(cache=True, fastmath=False, inline="always")
def _pair_row(s, P, T, k0, k1, buf, r2, A, D, hits):
    """Both ends of every true edge among the forward candidates ``buf[k0:k1]`` of ``s``.

    ``A[s, :3] += pt_t`` and ``A[t, :3] += pt_s`` (``pt = p - p^r``, 0 for targets), ``A[., 3]``
    counts drone neighbours and ``D`` all neighbours.  Two passes: a branch-free compaction of
    the hits (the distance test is unpredictable), then the updates.
    """
    x = P[3 * s]
    y = P[3 * s + 1]
    z = P[3 * s + 2]
    nh = 0
    for k in range(k0, k1):
        t = buf[k]
        dx = P[3 * t] - x
        dy = P[3 * t + 1] - y
        dz = P[3 * t + 2] - z
        hits[nh] = t
        nh += dx * dx + dy * dy + dz * dz <= r2
    _accumulate(s, T, A, D, hits, 0, nh)


@njit(cache=True, fastmath=False)
def _half_pairs(lo, hi, P, T, fstart, nf, buf, r2, A, D):
    """:func:`_pair_row` for the forward rows ``lo .. hi``."""
    longest = 0
    for s in range(lo, hi):
        longest = max(longest, nf[s])
    hits = np.empty(longest, dtype=np.int64)
    for s in range(lo, hi):
        _pair_row(s, P, T, fstart[s], fstart[s] + nf[s], buf, r2, A, D, hits)


@njit(cache=True, fastmath=False)
def _finish_rows(lo, hi, na, order, T, A, D, gain, aw, u, deg, ddeg):
    """``u_i = k (sum_j pt_j - (deg_i + w_i) pt_i)`` (= eq. 5 + anchor term), caller order."""
    for s in range(lo, hi):
        o = order[s]
        if o >= na:
            continue
        c = D[s] + aw[o]
        u[o, 0] = gain * (A[s, 0] - c * T[s, 0])
        u[o, 1] = gain * (A[s, 1] - c * T[s, 1])
        u[o, 2] = gain * (A[s, 2] - c * T[s, 2])
        deg[o] = D[s]
        ddeg[o] = np.int64(A[s, 3])


def _sorted_control(pa, pr, pb, order, fstart, nf, buf, slabs, radius, gain, aw):
    """The law on a sorted half list.  Even slabs, then odd slabs: with a ``local`` list no two
    concurrent slabs write the same node, and the serial variant visits the same order (same
    rounding, bitwise equal results)."""
    m = order.shape[0]
    na = pa.shape[0]
    P = np.empty(3 * m)
    T = np.empty((m, 4))
    A = np.empty((m, 4))
    D = np.empty(m, dtype=np.int64)
    nchunk = (m + _CHUNK - 1) // _CHUNK
    for c in prange(nchunk):
        lo = c * _CHUNK
        hi = min(m, lo + _CHUNK)
        _gather_state(lo, hi, pa, pr, pb, order, P, T)
        A[lo:hi] = 0.0
        D[lo:hi] = 0
    r2 = radius * radius
    ns = slabs.shape[0] - 1
    for phase in range(2):
        for q in prange((ns - phase + 1) // 2):
            k = phase + 2 * q
            _half_pairs(slabs[k], slabs[k + 1], P, T, fstart, nf, buf, r2, A, D)
    u = np.empty((na, 3))
    deg = np.empty(na, dtype=np.int64)
    ddeg = np.empty(na, dtype=np.int64)
    for c in prange(nchunk):
        lo = c * _CHUNK
        _finish_rows(lo, min(m, lo + _CHUNK), na, order, T, A, D, gain, aw, u, deg, ddeg)
    return u, deg, ddeg


_SORTED_CONTROL = _serial_and_parallel(_sorted_control)


@njit(cache=True, fastmath=False, inline="always")
def _accumulate(s, T, A, D, hits, h0, h1):
    """Both ends of the edges ``(s, hits[h0:h1])``: ``A[s] += T[t]``, ``A[t] += T[s]``, degrees
    (the second pass of :func:`_pair_row` and of the fused rebuild)."""
    t0 = T[s, 0]
    t1 = T[s, 1]
    t2 = T[s, 2]
    t3 = T[s, 3]
    ax = 0.0
    ay = 0.0
    az = 0.0
    ad = 0.0
    for h in range(h0, h1):
        t = hits[h]
        ax += T[t, 0]
        ay += T[t, 1]
        az += T[t, 2]
        ad += T[t, 3]
        A[t, 0] += t0
        A[t, 1] += t1
        A[t, 2] += t2
        A[t, 3] += t3
        D[t] += 1
    A[s, 0] += ax
    A[s, 1] += ay
    A[s, 2] += az
    A[s, 3] += ad
    D[s] += h1 - h0


@njit(cache=True, fastmath=False)
def _accumulate_rows(lo, hi, T, fstart, nf, buf, A, D):
    """:func:`_accumulate` for the rows ``lo .. hi`` of a list whose candidates are all edges
    (cutoff = radius): :func:`_half_pairs` without its second distance test."""
    for s in range(lo, hi):
        _accumulate(s, T, A, D, buf, fstart[s], fstart[s] + nf[s])


@njit(cache=True, fastmath=False)
def _gather_sorted(lo, hi, pos, pr, na, order, ps, T):
    """Sorted rows ``lo .. hi``: flat positions ``ps`` and ``T = (p - p^r, 1)`` (0 for targets)."""
    for s in range(lo, hi):
        o = order[s]
        for k in range(3):
            ps[3 * s + k] = pos[o, k]
            T[s, k] = pos[o, k] - pr[o, k] if o < na else 0.0
        T[s, 3] = 1.0 if o < na else 0.0


@njit(cache=True, fastmath=False)
def _bounded_search(lo, hi, ps, slin, start, nd, dense, hbits, cut2, w0, end, buf, fstart, nf):
    """Forward lists of rows ``lo .. hi`` appended from ``buf[w0]`` on, as
    :func:`_search_rows_into`, but checking before each row that its stores fit below ``end``
    (a row makes at most its number of tests plus :data:`_BLOCK` stores).  Returns False as
    soon as one does not (the rows are then incomplete)."""
    runs = np.empty(10, dtype=np.int64)
    cells = np.empty((14, 2), dtype=np.int64)
    w = np.uint64(w0)
    uend = np.uint64(end)
    if dense:
        prev = np.int64(-1)
        nrun = np.int64(0)
        rest = np.int64(0)
        for s in range(lo, hi):
            if slin[s] != prev:
                prev = slin[s]
                nrun = _fwd_runs_dense(s, slin, start, nd, runs)
                rest = np.int64(_BLOCK) - 1
                for q in range(1, nrun):
                    rest += runs[2 * q + 1] - runs[2 * q]
            if w + np.uint64(runs[1] - s + rest) > uend:
                return False
            runs[0] = s + 1
            fstart[s] = np.int64(w)
            w1 = _scan_runs(s, ps, runs, nrun, cut2, w, buf)
            nf[s] = np.int64(w1 - w)
            w = w1
        return True
    for s in range(lo, hi):
        ncell = _fwd_cells_hash(s, slin, nd, hbits, cells)
        need = _BLOCK
        for q in range(ncell):
            need += start[cells[q, 0] + 1] - start[cells[q, 0]]
        if w + np.uint64(need) > uend:
            return False
        fstart[s] = np.int64(w)
        w1 = _hash_row(s, ps, slin, start, nd, hbits, cut2, w, buf, cells)
        nf[s] = np.int64(w1 - w)
        w = w1
    return True


def _build_control(pos, pr, na, cutoff, radius, gain, aw, per_node):
    """Rebuild the sorted half list *and* evaluate the law on it (one body, serial/parallel).

    Used when a Verlet rebuild coincides with a control evaluation.  Steps: bin and sort the
    nodes (serial), gather the sorted state (per chunk), search every row (per chunk, rows are
    independent; chunk ``c`` writes its own region of ``buf``), accumulate the edges (even
    slabs, then odd slabs, as :func:`_sorted_control`; without the second distance test when
    ``radius >= cutoff``, where every candidate is an edge), finish the rows (per chunk).  The
    list has the same rows as :func:`_sorted_candidates` (possibly at other offsets) and
    ``(u, degree, drone_degree)`` are bitwise equal to building and then calling the control
    kernels, in either variant.

    ``per_node`` > 0: size each chunk's region as ``per_node`` stores per row plus slack instead
    of counting the tests first (a pass over all cells); a chunk that runs out of room makes
    the search run again with counted regions (same result).  ``pos`` = drones, then targets.
    """
    m = pos.shape[0]
    order, start, slin, nd, dense, hbits, finite = _bin_nodes(pos, cutoff)
    ps = _padded_positions(m)
    T = np.empty((m, 4))
    nchunk = (m + _CHUNK - 1) // _CHUNK
    ub = np.zeros(nchunk + 1, dtype=np.int64)
    counted = per_node <= 0
    for c in prange(nchunk):
        lo = c * _CHUNK
        hi = min(m, lo + _CHUNK)
        _gather_sorted(lo, hi, pos, pr, na, order, ps, T)
        if counted:
            ub[c + 1] = _chunk_bound(c, m, slin, start, nd, dense, hbits) + _BLOCK
        else:
            ub[c + 1] = per_node * (hi - lo) + _SLACK
    for c in range(nchunk):
        ub[c + 1] += ub[c]
    fstart = np.empty(m, dtype=np.int64)
    nf = np.empty(m, dtype=np.int64)
    cut2 = cutoff * cutoff
    ok = np.ones(nchunk, dtype=np.bool_)
    buf = np.empty(ub[nchunk] + 1, dtype=np.int32)
    for c in prange(nchunk):
        lo = c * _CHUNK
        ok[c] = _bounded_search(
            lo, min(m, lo + _CHUNK), ps, slin, start, nd, dense, hbits, cut2, ub[c], ub[c + 1],
            buf, fstart, nf,
        )  # fmt: skip
    if not ok.all():  # a region was too small: count the tests and search again
        for c in prange(nchunk):
            ub[c + 1] = _chunk_bound(c, m, slin, start, nd, dense, hbits) + _BLOCK
        for c in range(nchunk):
            ub[c + 1] += ub[c]
        buf = np.empty(ub[nchunk] + 1, dtype=np.int32)
        for c in prange(nchunk):
            lo = c * _CHUNK
            _bounded_search(
                lo, min(m, lo + _CHUNK), ps, slin, start, nd, dense, hbits, cut2, ub[c],
                ub[c + 1], buf, fstart, nf,
            )  # fmt: skip
    slabs = _make_slabs(start, nd, dense, m)
    A = np.zeros((m, 4))
    D = np.zeros(m, dtype=np.int64)
    r2 = radius * radius
    exact = r2 >= cut2
    ns = slabs.shape[0] - 1
    for phase in range(2):
        for q in prange((ns - phase + 1) // 2):
            k = phase + 2 * q
            if exact:
                _accumulate_rows(slabs[k], slabs[k + 1], T, fstart, nf, buf, A, D)
            else:
                _half_pairs(slabs[k], slabs[k + 1], ps, T, fstart, nf, buf, r2, A, D)
    u = np.empty((na, 3))
    deg = np.empty(na, dtype=np.int64)
    ddeg = np.empty(na, dtype=np.int64)
    for c in prange(nchunk):
        lo = c * _CHUNK
        _finish_rows(lo, min(m, lo + _CHUNK), na, order, T, A, D, gain, aw, u, deg, ddeg)
    return order, fstart, nf, buf, slabs, dense, finite, u, deg, ddeg


_BUILD_CONTROL = _serial_and_parallel(_build_control)


def build_and_control_sorted(
    positions: np.ndarray,
    drone_ref: np.ndarray,
    n_drones: int,
    cutoff: float,
    radius: float,
    gain: float,
    anchor_weight: np.ndarray | float,
    *,
    per_node_hint: int = 0,
) -> tuple[SortedCandidates, np.ndarray, np.ndarray, np.ndarray]:
    """:func:`build_sorted_candidates` followed by :func:`edge_error_control_sorted`, fused.

    Parameters
    ----------
    positions : (M, d) float64
        Drones (first ``n_drones`` rows) then targets [m].
    drone_ref : (Na, d) float64
        Drone references [m].
    n_drones : int
        ``Na``.
    cutoff : float
        Candidate cutoff [m] (``>= radius`` for the list to be useful later).
    radius, gain, anchor_weight
        As in :func:`edge_error_control_sorted`.
    per_node_hint : int
        Expected candidates per node (e.g. from the last build), used to size the list's
        buffer without counting the tests first; ``0`` counts them.  Only speed depends on
        it: a buffer found too small is re-sized and the search re-run.

    Returns
    -------
    sc : SortedCandidates
    u : (Na, 3) float64, degree : (Na,) int64, drone_degree : (Na,) int64
        Bitwise equal to the unfused calls.  From :data:`FUSED_PARALLEL_THRESHOLD` nodes the
        parallel variant runs (same result).
    """
    pos = _pad3(positions, "positions")
    na = int(n_drones)
    pr = _pad3(drone_ref, "drone_ref")
    if pr.shape[0] != na or not 0 <= na <= pos.shape[0]:
        raise ValueError("drone_ref must have n_drones rows and n_drones <= len(positions)")
    if pos.shape[0] >= 2**31 - 1:
        raise ValueError("at most 2**31 - 2 nodes are supported")
    w = _weights(anchor_weight, na)
    cutoff = float(cutoff)
    if not cutoff >= 0.0:
        raise ValueError(f"cutoff must be >= 0, got {cutoff}")
    hint = max(int(per_node_hint), 0)
    fn = _BUILD_CONTROL.pick(pos.shape[0] >= FUSED_PARALLEL_THRESHOLD)
    out = fn(pos, pr, na, cutoff, float(radius), float(gain), w, hint)
    order, fstart, nf, buf, slabs, dense, finite, u, deg, ddeg = out
    if not finite:
        raise ValueError("positions must be finite")
    sc = SortedCandidates(order, fstart, nf, buf, slabs, bool(dense), int(nf.sum()))
    return sc, u, deg, ddeg


def edge_error_control_sorted(
    drone_pos: np.ndarray,
    drone_ref: np.ndarray,
    target_pos: np.ndarray,
    sc: SortedCandidates,
    radius: float,
    gain: float,
    anchor_weight: np.ndarray | float,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Edge-error law (paper eq. 5, plus optional anchor edge) on the exact radius graph.

    .. math::

        u_i = k \\Big(\\sum_{j \\in N_i} ((p_j - p_i) - (p^r_j - p^r_i)) + w_i (p^r_i - p_i)\\Big)

    with :math:`N_i = \\{j \\ne i: \\|p_j - p_i\\| \\le r\\}` over drones and targets and
    :math:`p^r_j = p_j` for targets.  ``N_i`` is obtained by filtering the candidates of the
    half list ``sc`` (see :func:`build_sorted_candidates`) with the true distance, so any
    superset list (e.g. a Verlet list with cutoff ``r + skin`` that is still valid) yields the
    exact result.  Inputs and outputs are in the caller's order: the state is gathered into
    cell order (O(M) per call), each candidate pair is tested once and both end points are
    updated, so the neighbour loop reads memory locally and does half the distance tests.

    Parameters
    ----------
    drone_pos : (Na, d) float64
        Drone positions :math:`p_a` [m]; nodes ``0 .. Na-1``.
    drone_ref : (Na, d) float64
        Enforced drone references :math:`p^r_a` [m].
    target_pos : (Nb, d) float64
        Target positions :math:`p_b` [m]; nodes ``Na .. Na+Nb-1``.
    sc : SortedCandidates
        Half list over the ``M = Na + Nb`` nodes (drones first).
    radius : float
        Observation radius ``r`` [m]; edges use ``<= r``.
    gain : float
        Scalar gain ``k`` [1/s].
    anchor_weight : (Na,) float64 or float
        Weight ``w_i >= 0`` of the virtual edge to the world anchor (0 = paper's eq. 5).

    Returns
    -------
    u : (Na, d) float64
        Control velocities [m/s].
    degree : (Na,) int64
        Number of true neighbours (drones + targets).
    drone_degree : (Na,) int64
        Number of true drone neighbours.
    """
    pa, pr, pb, w = _control_inputs(drone_pos, drone_ref, target_pos, anchor_weight)
    if sc.order.shape[0] != pa.shape[0] + pb.shape[0]:
        raise ValueError("sorted candidate list does not match Na + Nb nodes")
    fn = _SORTED_CONTROL.pick(sc.local and sc.order.shape[0] >= PARALLEL_THRESHOLD)
    u, deg, ddeg = fn(
        pa, pr, pb, sc.order, sc.start, sc.count, sc.buf, sc.slabs,
        float(radius), float(gain), w,
    )  # fmt: skip
    return _unpad(u, drone_pos), deg, ddeg

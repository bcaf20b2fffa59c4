"""Separation safety filter: a decentralised control-barrier-function QP per drone.

Each drone ``i`` replaces its nominal velocity ``u0_i`` (eq. 5, saturated) by the closest
velocity, in the least-squares sense, that keeps every pair at least ``d_safe`` apart and the
drone inside its altitude band / geofence box:

.. math::

    u_i = \\arg\\min_u \\|u - u^0_i\\|^2 \\quad\\text{s.t.}\\quad
    \\hat a_{ij} \\cdot (u - w_{ij}) \\ge -\\alpha \\frac{\\|p_{ij}\\|^2 - d_s^2}{4 \\|p_{ij}\\|}
    + \\delta \\;\\; (j \\in \\mathcal N_i), \\qquad
    \\pm u_k \\ge -\\alpha\\, (\\text{distance to the wall}) + \\delta,

with ``p_ij = p_i - p_j``, ``â_ij = p_ij / ||p_ij||``.  Derivation: for the single integrator
``ṗ = v`` the barrier ``h_ij = ||p_ij||² - d_s²`` needs ``ḣ_ij = 2 p_ij·(v_i - v_j) ≥ -α h_ij``;
each drone takes half, ``p_ij·(u_i - w_ij) ≥ -α h_ij / 4``, so only local data (own state,
neighbours within ``r`` and their nominal velocities) is used and the two halves add up to the
pair constraint for any velocity ``w_ij`` both drones agree on.  We take the pair's mean nominal
velocity ``w_ij = (u0_i + u0_j) / 2``, its component ``s = â_ij·w_ij`` clipped to
``|s| <= α h_ij / (4 ||p_ij||)`` so that both halves keep a bound ``<= δ`` (then ``u = 0``
satisfies every row of a safe pair when ``δ = 0``, and the QP is always feasible).  A formation
translating as a block is then constrained only beyond a closing speed of
``α h_ij / (2 ||p_ij||) - 2δ`` per drone (with ``w = 0`` half of that, which stalled the
tracking scenarios; unclipped, crowded QPs became infeasible and their relaxation broke the
pair sums).  ``δ`` is the known
per-drone disturbance bound (assumption A3): ``p_ij·(d_i - d_j) ≥ -2 δ ||p_ij||`` is covered by
the two margins ``δ ||p_ij||``.

Exact in discrete time.  With an explicit Euler sub-step ``h`` and ``α h ≤ 1``
(``alpha = min(rate, 1/h)``, :func:`barrier_rate`),

.. math::

    h_{ij}^+ = h_{ij} + 2h\\,p_{ij}\\cdot Δv + h^2 \\|Δv\\|^2 \\ge (1 - α h)\\, h_{ij} \\ge 0,

since the quadratic term is non-negative: the constraint is not a linearisation that needs a
small-step argument, every sub-step keeps every enforced pair at ``≥ d_safe`` up to the QP
tolerance (``1e-12`` m/s, i.e. ``~1e-12 h`` m per sub-step) and rounding.  The box walls are
linear, so the same holds for them exactly.

Feasibility: the QP of a drone can be infeasible (margins or pair velocities that cannot all be
met, pairs already inside ``d_safe`` pushing opposite ways).  It is then relaxed by dropping the
margins, then by relaxing every bound to ``min(b, 0)``, for which ``u = 0`` is feasible; a
later saturation (a scaling towards 0) keeps every row with ``b <= 0``.  Relaxed QPs are
counted (``SafetyResult.relaxed``).

Solver: the QP of a drone has 3 unknowns and a handful of rows, solved exactly by the
Goldfarb-Idnani dual active-set method specialised to a projection (Hessian ``I``), compiled
with numba (``_project``).  ``qpsolvers`` with DAQP is the reference (``solver="daqp"``); see
``docs/decisions/018-separation-filter.md`` for the measurement behind the choice.

Only rows that can become active are built: a neighbour at distance ``n`` cannot constrain a
velocity of norm ``≤ U`` when ``α (n² - d²) / (4n) - δ ≥ U`` (:func:`pair_cutoff`).  The
cutoff is taken from the nominal ``max ||u0||`` and checked a posteriori with the solved
``max ||u||``; it is widened (never beyond ``r``) and the QPs re-solved if needed, so the
pruning is exact.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit, prange

__all__ = [
    "SafetyParams",
    "SafetyResult",
    "barrier_rate",
    "local_safe_velocity",
    "pair_cutoff",
    "safety_filter",
]

#: Constraint tolerance of the active-set solver (m/s).
QP_TOL = 1e-12
_STATUS_OK, _STATUS_INFEASIBLE = 0, 1


@dataclass(frozen=True)
class SafetyParams:
    """What the filter enforces in one sub-step.

    Attributes
    ----------
    d_safe : float or None
        Least pair distance (m); None: no pair constraints.
    alpha : float
        Barrier rate ``α`` (1/s) already limited by the sub-step (:func:`barrier_rate`).
    margin : float
        Disturbance bound ``δ`` (m/s) covered by every constraint.
    lower, upper : (3,) float
        Box walls (m), ``-inf`` / ``+inf`` where there is none (altitude band on z, geofence).
    radius : float
        Observation radius ``r`` (m): the filter never uses a neighbour beyond it.
    swirl : float
        Deadlock breaking (-): a drone whose velocity the QP changed by ``c`` solves it once
        more from ``u0 + swirl * (z × c)``, i.e. turns right when blocked, so that two drones
        meeting head-on slide round each other instead of stopping.  0: the plain
        least-squares filter.
    """

    d_safe: float | None
    alpha: float
    margin: float
    lower: np.ndarray
    upper: np.ndarray
    radius: float
    swirl: float = 0.0


@dataclass(frozen=True)
class SafetyResult:
    """Output of :func:`safety_filter` for one sub-step.

    Attributes
    ----------
    velocity : (N, d) float, m/s
        Filtered velocities.
    corrected : int
        Drones whose velocity was changed.
    max_correction : float
        Largest ``||u_i - u0_i||`` (m/s).
    correction_norm : float
        Stacked ``||u - u0||`` (m/s), the input the theory monitor counts as disturbance.
    min_separation : float
        Least pair distance (m) among pairs within ``cutoff`` at the sub-step's positions
        (``inf`` when none).
    cutoff : float
        Pair distance (m) up to which pairs were examined.
    relaxed : int
        Drones whose QP had to be relaxed (see the module docstring).
    """

    velocity: np.ndarray
    corrected: int
    max_correction: float
    correction_norm: float
    min_separation: float
    cutoff: float
    relaxed: int = 0


def barrier_rate(rate: float, h: float) -> float:
    """``α = min(rate, 1/h)`` (1/s): keeps ``α h ≤ 1`` so a sub-step of ``h`` s is exact."""
    return min(float(rate), 1.0 / float(h))


def pair_cutoff(u_max: float, d_safe: float, alpha: float, margin: float) -> float:
    """Distance (m) beyond which a pair row is inactive for every ``||u|| <= u_max`` (m/s).

    Solves ``α (n² - d²) / (4n) - δ = U`` for ``n``.
    """
    c = 2.0 * (u_max + margin)
    return (c + math.sqrt(c * c + (alpha * d_safe) ** 2)) / alpha


# --------------------------------------------------------------------------------------------
# the per-drone QP (compiled)
# --------------------------------------------------------------------------------------------
@njit(cache=True, fastmath=False)
def _project(x0, A, b, lo, hi, x):
    """Goldfarb-Idnani dual active set for ``min ||x - x0||² s.t. A[k]·x >= b[k]``.

    ``A`` (m, 3) has unit rows; rows ``lo <= k < hi`` are used.  ``x`` (3,) receives the
    solution; returns 0 (optimal) or 1 (infeasible).  At most 3 rows are active (3 unknowns);
    the method adds the most violated row with a full step or drops a blocking one, keeping
    the multipliers ``>= 0``, so it ends at the unique optimum in finitely many steps.
    """
    for c in range(3):
        x[c] = x0[c]
    act = np.empty(3, dtype=np.int64)
    lam = np.zeros(3)
    g = np.empty((3, 3))
    r = np.empty(3)
    z = np.empty(3)
    na = 0
    m = hi - lo
    for _ in range(8 * m + 16):
        p = -1
        smin = -QP_TOL
        for k in range(lo, hi):
            s = A[k, 0] * x[0] + A[k, 1] * x[1] + A[k, 2] * x[2] - b[k]
            if s < smin:
                smin = s
                p = k
        if p < 0:
            return _STATUS_OK
        lam_p = 0.0
        while True:
            # r = (N N^T)^-1 N a_p and z = a_p - N^T r (projection of a_p off the active rows)
            for q in range(na):
                rq = 0.0
                for c in range(3):
                    rq += A[act[q], c] * A[p, c]
                r[q] = rq
                for s_ in range(na):
                    gq = 0.0
                    for c in range(3):
                        gq += A[act[q], c] * A[act[s_], c]
                    g[q, s_] = gq
            _solve_small(g, r, na)
            zz = 0.0
            for c in range(3):
                zc = A[p, c]
                for q in range(na):
                    zc -= r[q] * A[act[q], c]
                z[c] = zc
                zz += zc * zc
            t2 = np.inf
            if na < 3 and zz > 1e-12:
                s = A[p, 0] * x[0] + A[p, 1] * x[1] + A[p, 2] * x[2] - b[p]
                t2 = max(-s / zz, 0.0)
            t1 = np.inf
            kb = -1
            for q in range(na):
                if r[q] > 1e-12 and lam[q] / r[q] < t1:
                    t1 = lam[q] / r[q]
                    kb = q
            t = min(t1, t2)
            if t == np.inf:
                return _STATUS_INFEASIBLE
            if t2 < np.inf:
                for c in range(3):
                    x[c] += t * z[c]
            for q in range(na):
                lam[q] -= t * r[q]
            lam_p += t
            if t2 <= t1:
                act[na] = p
                lam[na] = lam_p
                na += 1
                break
            for q in range(kb, na - 1):  # drop the blocking row
                act[q] = act[q + 1]
                lam[q] = lam[q + 1]
            na -= 1
    return _STATUS_OK


@njit(cache=True, fastmath=False)
def _solve_small(g, r, n):
    """Solve ``g[:n, :n] y = r[:n]`` in place (Gaussian elimination, n <= 3, SPD ``g``)."""
    for k in range(n):
        piv = g[k, k]
        for i in range(k + 1, n):
            f = g[i, k] / piv
            for j in range(k, n):
                g[i, j] -= f * g[k, j]
            r[i] -= f * r[k]
    for k in range(n - 1, -1, -1):
        s = r[k]
        for j in range(k + 1, n):
            s -= g[k, j] * r[j]
        r[k] = s / g[k, k]


@njit(cache=True, fastmath=False)
def _solve_drone(u0, A, b, lo, hi, margin, x):
    """One drone: the QP, then the relaxations of the module docstring.  Returns 0 or 1
    (relaxed)."""
    if _project(u0, A, b, lo, hi, x) == _STATUS_OK:
        return 0
    al = A[lo:hi]
    bl = b[lo:hi] - margin  # a copy: ``b`` is left as it was
    if _project(u0, al, bl, 0, hi - lo, x) == _STATUS_OK:
        return 1
    for k in range(hi - lo):
        bl[k] = min(bl[k], 0.0)
    _project(u0, al, bl, 0, hi - lo, x)
    return 1


@njit(cache=True, fastmath=False)
def _solve_swirl(u0, A, b, lo, hi, margin, swirl, x):
    """The QP from ``u0``; if it changed ``u0`` by ``c`` and ``swirl > 0``, again from
    ``u0 + swirl * (z × c)`` (turn right when blocked).  Returns 0 or 1 (relaxed)."""
    st = _solve_drone(u0, A, b, lo, hi, margin, x)
    if swirl <= 0.0:
        return st
    cx, cy = x[0] - u0[0], x[1] - u0[1]
    if cx * cx + cy * cy <= 1e-24:
        return st
    v = np.empty(3)
    v[0] = u0[0] - swirl * cy
    v[1] = u0[1] + swirl * cx
    v[2] = u0[2]
    return max(st, _solve_drone(v, A, b, lo, hi, margin, x))


@njit(cache=True, fastmath=False, inline="always")
def keeps_nominal(i, u0, indptr, A, b):
    """Whether drone ``i``'s nominal ``u0[i]`` violates none of its rows (then it is flown)."""
    for k in range(indptr[i], indptr[i + 1]):
        if A[k, 0] * u0[i, 0] + A[k, 1] * u0[i, 1] + A[k, 2] * u0[i, 2] - b[k] < -QP_TOL:
            return False
    return True


@njit(cache=True, fastmath=False, inline="always")
def filter_drone(i, u0, indptr, A, b, margin, swirl, u, relaxed, x):
    """Drone ``i``'s filtered velocity ``u[i]`` and relaxation flag: the swirl QP over its rows
    ``indptr[i]:indptr[i + 1]`` (``x``: (3,) work), after :func:`keeps_nominal` said no."""
    relaxed[i] = _solve_swirl(u0[i], A, b, indptr[i], indptr[i + 1], margin, swirl, x)
    for c in range(3):
        u[i, c] = x[c]


def _filter_rows_body(u0, indptr, A, b, margin, swirl, u, relaxed):
    n = u0.shape[0]
    for i in prange(n):
        if keeps_nominal(i, u0, indptr, A, b):
            for c in range(3):
                u[i, c] = u0[i, c]
            relaxed[i] = 0
        else:
            filter_drone(i, u0, indptr, A, b, margin, swirl, u, relaxed, np.empty(3))


_filter_rows_serial = njit(cache=True, fastmath=False)(_filter_rows_body)
_filter_rows_parallel = njit(cache=True, fastmath=False, parallel=True)(_filter_rows_body)


# --------------------------------------------------------------------------------------------
# building the rows
# --------------------------------------------------------------------------------------------
def _pair_rows(
    diff: np.ndarray, dist: np.ndarray, d_safe: float, alpha: float, margin: float
) -> tuple[np.ndarray, np.ndarray]:
    """Unit normals (k, 3) and bounds (k,) of the rows ``â·u >= b`` for ``diff = p_i - p_j``.

    Coincident drones get the x axis (its sign given by the caller's ``diff`` orientation is
    lost, so the caller passes ``diff`` already oriented: ``+x`` for the lower index)."""
    n = np.maximum(dist, 1e-9)
    a = diff / n[:, None]
    tiny = dist < 1e-9
    if np.any(tiny):
        a[tiny] = 0.0
        a[tiny, 0] = 1.0
    b = -alpha * (dist * dist - d_safe * d_safe) / (4.0 * n) + margin
    return a, b


def _shared_term(
    a: np.ndarray, b: np.ndarray, margin: float, ui: np.ndarray, uj: np.ndarray
) -> np.ndarray:
    """``s = â·w`` (k,) of the pair's shared velocity ``w = (u0_i + u0_j) / 2``, clipped to
    ``|s| <= -(b - δ)`` so that both halves ``b ± s`` stay ``<= δ`` (see the module doc)."""
    s = (a * (0.5 * (ui + uj))).sum(axis=1)
    room = np.maximum(margin - b, 0.0)
    return np.clip(s, -room, room)


def _box_rows(
    p: np.ndarray, lower: np.ndarray, upper: np.ndarray, alpha: float, margin: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Rows of the box walls for drones ``p`` (N, 3): owner (k,), normals (k, 3), bounds."""
    owners, normals, bounds = [], [], []
    for axis in range(3):
        for wall, sign in ((lower[axis], 1.0), (upper[axis], -1.0)):
            if not np.isfinite(wall):
                continue
            e = np.zeros(3)
            e[axis] = sign
            owners.append(np.arange(p.shape[0]))
            normals.append(np.broadcast_to(e, (p.shape[0], 3)))
            bounds.append(-alpha * sign * (p[:, axis] - wall) + margin)
    if not owners:
        return np.zeros(0, np.int64), np.zeros((0, 3)), np.zeros(0)
    return np.concatenate(owners), np.concatenate(normals), np.concatenate(bounds)


def _pairs(p: np.ndarray, cutoff: float) -> np.ndarray:
    """(k, 2) int pairs ``i < j`` with ``||p_i - p_j|| <= cutoff`` (KD-tree, exact)."""
    from scipy.spatial import cKDTree

    if p.shape[0] < 2:
        return np.zeros((0, 2), dtype=np.int64)
    return cKDTree(p).query_pairs(cutoff, output_type="ndarray").astype(np.int64, copy=False)


@njit(cache=True, fastmath=False)
def _compiled_rows(p, u0, order, start, count, buf, cut2, d_safe, alpha, margin, lower, upper):
    """Compiled row builder (large swarms): pairs of a cell-sorted half list within
    ``sqrt(cut2)``, their two halves (with the clipped shared term) and the box walls, in CSR
    by owner.  Same rows as the vectorised path up to their order within a drone.  Returns
    ``(indptr, A, B, least pair distance)``."""
    n = p.shape[0]
    nbox = 0
    for c in range(3):
        nbox += np.isfinite(lower[c]) + np.isfinite(upper[c])
    indptr = np.zeros(n + 1, dtype=np.int64)
    for s in range(n):
        i = order[s]
        for k in range(start[s], start[s] + count[s]):
            j = order[buf[k]]
            d2 = 0.0
            for c in range(3):
                x = p[i, c] - p[j, c]
                d2 += x * x
            if d2 <= cut2:
                indptr[i + 1] += 1
                indptr[j + 1] += 1
    for i in range(n):
        indptr[i + 1] += indptr[i] + nbox
    m = indptr[n]
    A = np.zeros((m, 3))
    B = np.empty(m)
    cur = indptr[:-1].copy()
    least = np.inf
    dd = d_safe * d_safe
    for s in range(n):
        i = order[s]
        for k in range(start[s], start[s] + count[s]):
            j = order[buf[k]]
            d2 = 0.0
            for c in range(3):
                x = p[i, c] - p[j, c]
                d2 += x * x
            if d2 > cut2:
                continue
            dist = np.sqrt(d2)
            least = min(least, dist)
            lo_, hi_ = (i, j) if i < j else (j, i)
            a = np.zeros(3)
            if dist < 1e-9:
                a[0] = 1.0
            else:
                for c in range(3):
                    a[c] = (p[lo_, c] - p[hi_, c]) / dist
            nn = max(dist, 1e-9)
            b = -alpha * (d2 - dd) / (4.0 * nn) + margin
            sh = 0.0
            for c in range(3):
                sh += a[c] * 0.5 * (u0[lo_, c] + u0[hi_, c])
            room = max(margin - b, 0.0)
            sh = min(max(sh, -room), room)
            r = cur[lo_]
            for c in range(3):
                A[r, c] = a[c]
            B[r] = b + sh
            cur[lo_] += 1
            r = cur[hi_]
            for c in range(3):
                A[r, c] = -a[c]
            B[r] = b - sh
            cur[hi_] += 1
    for i in range(n):
        r = cur[i]
        for c in range(3):
            if np.isfinite(lower[c]):
                A[r, c] = 1.0
                B[r] = -alpha * (p[i, c] - lower[c]) + margin
                r += 1
            if np.isfinite(upper[c]):
                A[r, c] = -1.0
                B[r] = -alpha * (upper[c] - p[i, c]) + margin
                r += 1
    return indptr, A, B, least


#: Swarm size from which the compiled row builder (cell list + one numba pass) is used.
COMPILED_MIN_DRONES = 400


def _rows(p, u0, params, cutoff, compiled):
    """``(indptr, A, B, least pair distance)`` of every drone's QP at ``cutoff`` (m)."""
    n = p.shape[0]
    ds = params.d_safe
    if compiled:
        from uavgent.inner.fast.kernels import build_sorted_candidates

        if ds is None:
            cutoff = 0.0
        sc = build_sorted_candidates(p, cutoff)
        return _compiled_rows(
            p, u0, sc.order, sc.start, sc.count, sc.buf, cutoff * cutoff if ds else -1.0,
            ds or 0.0, params.alpha, params.margin, params.lower, params.upper,
        )  # fmt: skip
    bo, bn, bb = _box_rows(p, params.lower, params.upper, params.alpha, params.margin)
    pairs = _pairs(p, cutoff) if ds is not None else np.zeros((0, 2), dtype=np.int64)
    i, j = pairs[:, 0], pairs[:, 1]
    diff = p[i] - p[j]
    dist = np.sqrt((diff * diff).sum(axis=1))
    a, b = _pair_rows(diff, dist, ds or 0.0, params.alpha, params.margin)
    aw = _shared_term(a, b, params.margin, u0[i], u0[j])
    owner = np.concatenate([i, j, bo])
    indptr, A, B = _csr(owner, n, np.concatenate([a, -a, bn]), np.concatenate([b + aw, b - aw, bb]))
    return indptr, A, B, float(dist.min()) if dist.size else math.inf


def _csr(owner: np.ndarray, n: int, *cols: np.ndarray) -> tuple[np.ndarray, ...]:
    """Rows sorted by owner (stable) and the CSR pointer (n+1,)."""
    order = np.argsort(owner, kind="stable")
    indptr = np.zeros(n + 1, dtype=np.int64)
    np.cumsum(np.bincount(owner, minlength=n), out=indptr[1:])
    return (indptr, *(np.ascontiguousarray(c[order]) for c in cols))


def _pad(x: np.ndarray) -> np.ndarray:
    a = np.asarray(x, dtype=float)
    if a.shape[1] == 3:
        return np.ascontiguousarray(a)
    out = np.zeros((a.shape[0], 3))
    out[:, : a.shape[1]] = a
    return out


def safety_filter(
    positions: np.ndarray,
    nominal: np.ndarray,
    params: SafetyParams,
    max_speed: float | None = None,
    compiled: bool | None = None,
) -> SafetyResult:
    """Filter the nominal velocities of the whole swarm (every drone's QP at once).

    Parameters
    ----------
    positions : (N, d) float, metres, d <= 3
    nominal : (N, d) float, m/s
        ``u0`` (eq. 5, saturated).
    params : SafetyParams
    max_speed : float or None
        Speed limit (m/s) applied to the filtered velocity (a scaling towards 0, which keeps
        every constraint whose bound is ``<= 0``; the projection never lengthens ``u0`` then).
    compiled : bool or None
        Build the rows with the compiled cell list (:func:`_compiled_rows`) or with the
        KD-tree and numpy; None: compiled from :data:`COMPILED_MIN_DRONES` drones up.

    Returns
    -------
    SafetyResult
    """
    n, dim = positions.shape
    p, u0 = _pad(positions), _pad(nominal)
    ds = params.d_safe
    u0_max = float(np.sqrt((u0 * u0).sum(axis=1).max())) if n else 0.0
    u_max = u0_max
    compiled = n >= COMPILED_MIN_DRONES if compiled is None else compiled
    floor = min(params.radius, 4.0 * ds) if ds is not None else 0.0
    cutoff = 0.0
    while True:
        if ds is not None:
            want = pair_cutoff(u_max + u0_max, ds, params.alpha, params.margin)
            cutoff = min(params.radius, max(want, floor, cutoff))
        indptr, A, B, least = _rows(p, u0, params, cutoff, compiled)
        u = np.empty_like(u0)
        relaxed = np.zeros(n, dtype=np.int64)
        fn = _filter_rows_parallel if n >= 32768 else _filter_rows_serial
        fn(u0, indptr, A, B, params.margin, params.swirl, u, relaxed)
        new_max = float(np.sqrt((u * u).sum(axis=1).max())) if n else 0.0
        if (
            ds is None
            or cutoff >= params.radius
            or pair_cutoff(new_max + u0_max, ds, params.alpha, params.margin) <= cutoff
        ):
            break
        u_max = new_max
    if max_speed is not None:
        norm = np.sqrt((u * u).sum(axis=1, keepdims=True))
        u *= np.minimum(1.0, max_speed / np.maximum(norm, 1e-300))
    du = u - u0
    dn = np.sqrt((du * du).sum(axis=1))
    corrected = dn > 0.0
    return SafetyResult(
        velocity=u[:, :dim] if dim < 3 else u,
        corrected=int(np.count_nonzero(corrected)),
        max_correction=float(dn.max()) if n else 0.0,
        correction_norm=float(np.sqrt((dn * dn).sum())),
        min_separation=float(least),
        cutoff=cutoff,
        relaxed=int(relaxed.sum()),
    )


def local_safe_velocity(
    own_position: np.ndarray,
    nominal: np.ndarray,
    neighbour_relative_positions: np.ndarray,
    neighbour_nominals: np.ndarray | None = None,
    *,
    d_safe: float | None,
    alpha: float,
    margin: float = 0.0,
    lower: np.ndarray | None = None,
    upper: np.ndarray | None = None,
    swirl: float = 0.0,
    solver: str = "active-set",
) -> np.ndarray:
    """One drone's filtered velocity from its local data only (what it runs on board).

    Parameters
    ----------
    own_position : (d,) float, metres
        Used only by the box walls (altitude band, geofence).
    nominal : (d,) float, m/s
        ``u0_i``.
    neighbour_relative_positions : (k, d) float, metres
        ``p_j - p_i`` of the drones sensed within the radius.
    neighbour_nominals : (k, d) float or None, m/s
        Their nominal velocities ``u0_j`` (the pair's shared velocity is the mean); None:
        all zero.
    d_safe, alpha, margin :
        As in :class:`SafetyParams` (m, 1/s, m/s).
    lower, upper : (d,) float or None
        Box walls (m); ``±inf`` where there is none.
    swirl : float
        Deadlock breaking, as in :class:`SafetyParams`.
    solver : {"active-set", "daqp"}
        The compiled dual active-set method, or DAQP through ``qpsolvers`` (reference).

    Returns
    -------
    u : (d,) float, m/s
    """
    p = np.asarray(own_position, dtype=float)
    dim = p.shape[0]
    rel = np.asarray(neighbour_relative_positions, dtype=float).reshape(-1, dim)
    pp = _pad(p[None])
    diff = -_pad(rel)
    dist = np.sqrt((diff * diff).sum(axis=1))
    if d_safe is None:
        diff, dist = diff[:0], dist[:0]
    a, b = _pair_rows(diff, dist, d_safe or 0.0, alpha, margin)
    u0 = _pad(np.asarray(nominal, dtype=float)[None])[0]
    if neighbour_nominals is not None and d_safe is not None:
        un = _pad(np.asarray(neighbour_nominals, dtype=float).reshape(-1, dim))
        b = b + _shared_term(a, b, margin, u0[None], un)
    lo = np.full(3, -np.inf)
    hi = np.full(3, np.inf)
    if lower is not None:
        lo[:dim] = lower
    if upper is not None:
        hi[:dim] = upper
    _, bn, bb = _box_rows(pp, lo, hi, alpha, margin)
    A = np.ascontiguousarray(np.concatenate([a, bn]))
    B = np.ascontiguousarray(np.concatenate([b, bb]))
    if solver == "daqp":
        if swirl != 0.0:
            raise ValueError("the DAQP reference solves the plain QP only (swirl = 0)")
        x = _daqp_solve(u0, A, B, margin)
    elif solver == "active-set":
        x = np.empty(3)
        _solve_swirl(u0, A, B.copy(), 0, A.shape[0], margin, float(swirl), x)
    else:
        raise ValueError(f"solver must be 'active-set' or 'daqp', got {solver!r}")
    return x[:dim]


def _daqp_solve(u0: np.ndarray, A: np.ndarray, b: np.ndarray, margin: float) -> np.ndarray:
    """The same QP (and relaxations) with DAQP through ``qpsolvers`` (reference solver)."""
    import qpsolvers

    if A.shape[0] == 0 or np.all(A @ u0 - b >= -QP_TOL):
        return u0.copy()
    for bb in (b, b - margin, np.minimum(b - margin, 0.0)):
        x = qpsolvers.solve_qp(np.eye(3), -u0, -A, -bb, solver="daqp")
        if x is not None:
            return np.asarray(x, dtype=float)
    raise RuntimeError("the relaxed QP is always feasible; DAQP found no solution")

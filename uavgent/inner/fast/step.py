"""Compiled whole-step kernel for small swarms (the paper's scenarios: 8-24 drones).

:meth:`uavgent.inner.world.InnerLoop.step` on a small swarm is dominated by Python overhead:
a KD-tree radius graph, reference anchors, target interpolation, the safety filter's rows and
a handful of temporary arrays at every sub-step.  :func:`small_step` runs one whole step --
radius graph (all pairs, exact ``||p_i - p_j|| <= r``), eq. 5, feed-forward, saturation, the
separation filter, the disturbance and the Gershgorin-planned Euler sub-steps -- in one
compiled call on preallocated arrays.

It computes *the same numbers* as the general path, operation for operation: the same
expressions in the same order (``np.interp``'s formula for the targets, the sequential
row-sums and pairwise 1-D sums of numpy, ``np.bincount``'s accumulation order for eq. 5, the
same compiled QP solver :func:`uavgent.inner.safety._solve_swirl`).  Where the order differs
(the safety filter's rows of a drone are stored in ``(i, j)`` order, the KD-tree's order is
its own) the QP's answer does not depend on it except on exact ties; ``tests/test_fast_step.py``
checks the equality on random swarms and the six scenarios agree to the last bit in practice
(``docs/decisions/032-small-swarm-fast-step.md``).

What it does not cover is left to the general path: :class:`SmallStepPlan.reason` says why
(faults, zero-order hold, degree-normalised law, the compiled large-swarm backend, non-3-D
drones, a disturbance model it does not know); :meth:`InnerLoop.step` asks it and dispatches.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass

import numpy as np
from numba import njit

from uavgent.inner.safety import filter_drone, keeps_nominal

__all__ = [
    "FAST_STEP_ENV",
    "STATUS_BUFFER",
    "STATUS_NONFINITE",
    "STATUS_OK",
    "STATUS_SUBSTEPS",
    "SmallStepPlan",
    "fast_step_enabled",
    "small_step",
]

FAST_STEP_ENV = "UAVGENT_FAST_STEP"
"""Environment variable: ``0`` forces the general path everywhere (benchmarks' baseline)."""

STATUS_OK, STATUS_SUBSTEPS, STATUS_NONFINITE, STATUS_BUFFER, STATUS_GUST = 0, 1, 2, 3, 4

# indices of the kernel's statistics vector
(
    S_LAM,
    S_MAX_DEGREE,
    S_ISOLATED,
    S_SATURATED,
    S_MIN_SEP,
    S_CORRECTED,
    S_MAX_CORR,
    S_CORR_NORM,
    S_RELAXED,
    S_NSIZES,
    S_CHANGED,
    S_NCODES,
    S_NEED,
    S_LAM_ERR,
    S_SAME_CODES,
) = range(15)
N_STATS = 15


def fast_step_enabled() -> bool:
    """Whether the environment allows the small-swarm kernel (``UAVGENT_FAST_STEP != 0``)."""
    return os.environ.get(FAST_STEP_ENV, "1").strip() not in ("0", "false", "no", "off")


# --------------------------------------------------------------------------------------------
# numpy's arithmetic, reproduced
# --------------------------------------------------------------------------------------------
@njit(cache=True, fastmath=False)
def _pairwise_sum(a, n):
    """``np.sum`` of a contiguous (n,) float64 array: numpy's pairwise summation."""
    if n < 8:
        res = 0.0
        for i in range(n):
            res += a[i]
        return res
    if n <= 128:
        r0, r1, r2, r3 = a[0], a[1], a[2], a[3]
        r4, r5, r6, r7 = a[4], a[5], a[6], a[7]
        i = 8
        while i < n - (n % 8):
            r0 += a[i]
            r1 += a[i + 1]
            r2 += a[i + 2]
            r3 += a[i + 3]
            r4 += a[i + 4]
            r5 += a[i + 5]
            r6 += a[i + 6]
            r7 += a[i + 7]
            i += 8
        res = ((r0 + r1) + (r2 + r3)) + ((r4 + r5) + (r6 + r7))
        while i < n:
            res += a[i]
            i += 1
        return res
    n2 = n // 2
    n2 -= n2 % 8
    return _pairwise_sum(a[:n2], n2) + _pairwise_sum(a[n2:], n - n2)


@njit(cache=True, fastmath=False)
def _sq3(x, y, z):
    """A row-sum of squares over 3 columns as numpy does it: ``(x² + y²) + z²``."""
    return (x * x + y * y) + z * z


@njit(cache=True, fastmath=False)
def _interp3(x, kt, kp, lo, n, out, b):
    """``out[b, a] = np.interp(x, kt[lo:lo+n], kp[lo:lo+n, a])`` for the 3 axes, with numpy's
    formula: the knot interval is found once (it depends on ``x`` and the knot times only),
    the value per axis."""
    last = lo + n - 1
    if x < kt[lo]:
        for a in range(3):
            out[b, a] = kp[lo, a]
        return
    if x > kt[last]:
        for a in range(3):
            out[b, a] = kp[last, a]
        return
    j = lo
    while j < last and kt[j + 1] <= x:
        j += 1
    if j == last or kt[j] == x:
        for a in range(3):
            out[b, a] = kp[j, a]
        return
    for a in range(3):
        slope = (kp[j + 1, a] - kp[j, a]) / (kt[j + 1] - kt[j])
        r = slope * (x - kt[j]) + kp[j, a]
        if math.isnan(r):
            r = slope * (x - kt[j + 1]) + kp[j + 1, a]
            if math.isnan(r) and kp[j, a] == kp[j + 1, a]:
                r = kp[j, a]
        out[b, a] = r


@njit(cache=True, fastmath=False)
def _targets(t, kptr, kt, kp, q, qv, want_v):
    """Target positions ``q`` (Nb, 3) and velocities ``qv`` at ``t`` (s) as
    :class:`uavgent.inner.targets.TargetScript` computes them."""
    nb = kptr.size - 1
    for b in range(nb):
        lo = kptr[b]
        n = kptr[b + 1] - lo
        _interp3(t, kt, kp, lo, n, q, b)
        if want_v:
            k = 0  # searchsorted(times, t, side="right")
            while k < n and kt[lo + k] <= t:
                k += 1
            if k <= 0 or k >= n or kt[lo + k] == kt[lo + k - 1]:
                for a in range(3):
                    qv[b, a] = 0.0
            else:
                for a in range(3):
                    qv[b, a] = (kp[lo + k, a] - kp[lo + k - 1, a]) / (kt[lo + k] - kt[lo + k - 1])


@njit(cache=True, fastmath=False)
def _anchors(q, world, idx, sptr, sidx, cent, out, zero_world):
    """:meth:`AnchoredReferences.anchor_positions` of ``q`` (Nb, 3) into ``out`` (Na, 3);
    ``zero_world``: world rows 0 (:meth:`AnchoredReferences.velocities`)."""
    ns = sptr.size - 1
    for s in range(ns):
        lo, hi = sptr[s], sptr[s + 1]
        for a in range(3):
            acc = q[sidx[lo], a]
            for k in range(lo + 1, hi):
                acc = acc + q[sidx[k], a]
            cent[s, a] = acc / (hi - lo)
    for i in range(out.shape[0]):
        g = idx[i]
        for a in range(3):
            if g < 0:
                out[i, a] = 0.0 if zero_world else world[i, a]
            else:
                out[i, a] = cent[g, a]


# --------------------------------------------------------------------------------------------
# one sub-step's pieces
# --------------------------------------------------------------------------------------------
@njit(cache=True, fastmath=False)
def _control(p, pr, q, anch, gain, r2, u, err, acc_b, acc_c, degree, ddeg, codes):
    """eq. 5 on the radius graph (``swarm_control`` on ``radius_graph``): ``u`` (Na, 3),
    degrees, and the sorted edge codes of :func:`uavgent.inner.world.edge_signature`.
    Returns the number of codes."""
    na, nb = p.shape[0], q.shape[0]
    nvirt = 0
    for i in range(na):
        nvirt += anch[i]
    nn = na + nb + nvirt + 1
    for i in range(na):
        for a in range(3):
            err[i, a] = pr[i, a] - p[i, a]
            u[i, a] = 0.0
            acc_b[i, a] = 0.0
            acc_c[i, a] = 0.0
        degree[i] = 0
        ddeg[i] = 0
    m = 0
    v = 0
    for i in range(na):  # edges in (i, j) order, as the sorted edge list
        # drone i's own sums in locals (u[i] and acc_c[i] take only row i's edges, from 0.0
        # in this order: the same additions as into the arrays, without the memory chain)
        pi0, pi1, pi2 = p[i, 0], p[i, 1], p[i, 2]
        ei0, ei1, ei2 = err[i, 0], err[i, 1], err[i, 2]
        u0, u1, u2 = 0.0, 0.0, 0.0
        di = 0
        for j in range(i + 1, na):
            x0 = pi0 - p[j, 0]
            x1 = pi1 - p[j, 1]
            x2 = pi2 - p[j, 2]
            if _sq3(x0, x1, x2) <= r2:
                d0 = ei0 - err[j, 0]
                d1 = ei1 - err[j, 1]
                d2 = ei2 - err[j, 2]
                u0 += d0  # bincount(di): edges of i in j order
                u1 += d1
                u2 += d2
                acc_b[j, 0] += d0  # bincount(dj): edges of j in i order
                acc_b[j, 1] += d1
                acc_b[j, 2] += d2
                di += 1
                ddeg[j] += 1
                codes[m] = i * nn + j
                m += 1
        u[i, 0], u[i, 1], u[i, 2] = u0, u1, u2
        ddeg[i] += di
        c0, c1, c2 = 0.0, 0.0, 0.0
        dg = 0
        for b in range(nb):
            x0 = pi0 - q[b, 0]
            x1 = pi1 - q[b, 1]
            x2 = pi2 - q[b, 2]
            if _sq3(x0, x1, x2) <= r2:
                c0 += ei0
                c1 += ei1
                c2 += ei2
                dg += 1
                codes[m] = i * nn + na + b
                m += 1
        acc_c[i, 0], acc_c[i, 1], acc_c[i, 2] = c0, c1, c2
        degree[i] += dg
        if anch[i]:  # the virtual anchor node na + nb + v: the largest neighbour of i
            codes[m] = i * nn + na + nb + v
            m += 1
            v += 1
    for i in range(na):
        g = 1.0 if anch[i] else 0.0
        for a in range(3):
            u[i, a] = gain * (((u[i, a] - acc_b[i, a]) + acc_c[i, a]) + g * err[i, a])
        degree[i] += ddeg[i] + anch[i]
    return m  # codes[:m] ascending: (i, j) order with j < nn


@njit(cache=True, fastmath=False)
def _same_codes(a, b, m, mb):
    if m != mb:
        return False
    for k in range(m):
        if a[k] != b[k]:
            return False
    return True


@njit(cache=True, fastmath=False)
def _lam_bound(degree, ddeg):
    """:func:`uavgent.inner.graph.degree_bound` and the largest degree."""
    lam = 0
    mx = 0
    for i in range(degree.size):
        lam = max(lam, degree[i] + ddeg[i])
        mx = max(mx, degree[i])
    return float(lam), mx


@njit(cache=True, fastmath=False)
def _pair_cutoff(u_max, d_safe, alpha, margin):
    c = 2.0 * (u_max + margin)
    ad = alpha * d_safe
    return (c + math.sqrt(c * c + ad * ad)) / alpha


@njit(cache=True, fastmath=False)
def _row_max(u, n):
    best = 0.0
    for i in range(n):
        s = _sq3(u[i, 0], u[i, 1], u[i, 2])
        if i == 0 or s > best:
            best = s
    return math.sqrt(best)


@njit(cache=True, fastmath=False, inline="always")
def _pair_row(p, u0, i, j, dist, alpha, d_safe, margin):
    """One drone pair's separation row for drone ``i`` (drone ``j`` takes ``-a``, ``b - s``):
    the unit normal ``a``, the barrier bound ``b`` and the shared swirl share ``s`` clipped to
    the room the barrier leaves (the arithmetic of :mod:`uavgent.inner.safety`, in its order)."""
    nrm = dist if dist >= 1e-9 else 1e-9
    a0 = (p[i, 0] - p[j, 0]) / nrm
    a1 = (p[i, 1] - p[j, 1]) / nrm
    a2 = (p[i, 2] - p[j, 2]) / nrm
    if dist < 1e-9:
        a0, a1, a2 = 1.0, 0.0, 0.0
    b = -alpha * (dist * dist - d_safe * d_safe) / (4.0 * nrm) + margin
    s = (a0 * (0.5 * (u0[i, 0] + u0[j, 0])) + a1 * (0.5 * (u0[i, 1] + u0[j, 1]))) + a2 * (
        0.5 * (u0[i, 2] + u0[j, 2])
    )
    room = margin - b
    room = room if room >= 0.0 else 0.0
    lo = -room
    s = s if s > lo else lo
    s = s if s < room else room
    return a0, a1, a2, b, s


@njit(cache=True, fastmath=False)
def _filter(
    p, u0, d_safe, alpha, margin, lower, upper, radius, swirl, max_speed,
    u, indptr, A, B, pi, pj, pdist, cnt, cur, cur_j, relaxed, dn, x, out,
):  # fmt: skip
    """:func:`uavgent.inner.safety.safety_filter` (numpy row builder, 3-D) into ``u``;
    ``out`` receives (corrected, max correction, correction norm, least distance, relaxed)."""
    n = p.shape[0]
    has_ds = d_safe > 0.0
    nbox = 0
    for c in range(3):
        nbox += np.isfinite(lower[c]) + np.isfinite(upper[c])
    u0_max = _row_max(u0, n) if n else 0.0
    u_max = u0_max
    floor = min(radius, 4.0 * d_safe) if has_ds else 0.0
    cutoff = 0.0
    least = np.inf
    while True:
        if has_ds:
            want = _pair_cutoff(u_max + u0_max, d_safe, alpha, margin)
            cutoff = min(radius, max(want, floor, cutoff))
        # pairs within the cutoff, (i, j) order
        npairs = 0
        least = np.inf
        for i in range(n):
            cnt[i] = nbox
            cur_j[i] = 0  # pairs of drone i as the first drone
        if has_ds:
            c2 = cutoff * cutoff
            for i in range(n):
                pi0, pi1, pi2 = p[i, 0], p[i, 1], p[i, 2]
                first = 0  # pairs of drone i as the first drone (a local: no memory chain)
                for j in range(i + 1, n):
                    x0 = pi0 - p[j, 0]
                    x1 = pi1 - p[j, 1]
                    x2 = pi2 - p[j, 2]
                    d2 = _sq3(x0, x1, x2)
                    if d2 <= c2:
                        pi[npairs] = i
                        pj[npairs] = j
                        dist = math.sqrt(d2)
                        pdist[npairs] = dist
                        least = min(least, dist)
                        npairs += 1
                        first += 1
                        cnt[j] += 1
                cnt[i] += first
                cur_j[i] = first
        indptr[0] = 0
        for i in range(n):
            indptr[i + 1] = indptr[i] + cnt[i]
            cur[i] = indptr[i]
            cur_j[i] += indptr[i]
        # rows of drone i: its pairs as i, its pairs as j (pair order), then the walls; each
        # pair's row computed once, written to both drones' sections
        for k in range(npairs):
            i, j = pi[k], pj[k]
            a0, a1, a2, b, s = _pair_row(p, u0, i, j, pdist[k], alpha, d_safe, margin)
            r = cur[i]
            A[r, 0], A[r, 1], A[r, 2] = a0, a1, a2
            B[r] = b + s
            cur[i] = r + 1
            r = cur_j[j]
            A[r, 0], A[r, 1], A[r, 2] = -a0, -a1, -a2
            B[r] = b - s
            cur_j[j] = r + 1
        for i in range(n):
            r = cur_j[i]
            for c in range(3):
                for side in range(2):
                    wall = lower[c] if side == 0 else upper[c]
                    if not np.isfinite(wall):
                        continue
                    sign = 1.0 if side == 0 else -1.0
                    A[r, 0], A[r, 1], A[r, 2] = 0.0, 0.0, 0.0
                    A[r, c] = sign
                    B[r] = -alpha * sign * (p[i, c] - wall) + margin
                    r += 1
        # every drone's QP (uavgent.inner.safety.filter_drone, as the general path)
        for i in range(n):
            if keeps_nominal(i, u0, indptr, A, B):
                for c in range(3):
                    u[i, c] = u0[i, c]
                relaxed[i] = 0
            else:
                filter_drone(i, u0, indptr, A, B, margin, swirl, u, relaxed, x)
        new_max = _row_max(u, n) if n else 0.0
        if (
            not has_ds
            or cutoff >= radius
            or _pair_cutoff(new_max + u0_max, d_safe, alpha, margin) <= cutoff
        ):
            break
        u_max = new_max
    if max_speed > 0.0:
        for i in range(n):
            nrm = math.sqrt(_sq3(u[i, 0], u[i, 1], u[i, 2]))
            sc = max_speed / (nrm if nrm >= 1e-300 else 1e-300)
            sc = sc if sc < 1.0 else 1.0
            for c in range(3):
                u[i, c] *= sc
    corrected = 0
    mx = 0.0
    nrel = 0
    for i in range(n):
        d0 = u[i, 0] - u0[i, 0]
        d1 = u[i, 1] - u0[i, 1]
        d2 = u[i, 2] - u0[i, 2]
        d = math.sqrt(_sq3(d0, d1, d2))
        corrected += d > 0.0
        mx = d if i == 0 or d > mx else mx
        dn[i] = d * d
        nrel += relaxed[i]
    out[0] = corrected
    out[1] = mx
    out[2] = math.sqrt(_pairwise_sum(dn, n))
    out[3] = least
    out[4] = nrel


@njit(cache=True, fastmath=False)
def _commanded(
    u, ts, h, v, feedforward, kptr, kt, kp, q, qv, world, idx, sptr, sidx, cent, rv,
    max_speed, filtered, p, d_safe, rate, margin, lower, upper, radius, swirl, fb, stats,
):  # fmt: skip
    """The velocity ``v`` flown for ``h`` s from ``ts`` (the general path's ``commanded``)."""
    n = u.shape[0]
    if feedforward:
        _targets(ts, kptr, kt, kp, q, qv, True)
        _anchors(qv, world, idx, sptr, sidx, cent, rv, True)
        for i in range(n):
            for a in range(3):
                u[i, a] = u[i, a] + rv[i, a]
    if max_speed > 0.0:
        clipped = 0
        for i in range(n):
            nrm = math.sqrt(_sq3(u[i, 0], u[i, 1], u[i, 2]))
            clipped += nrm > max_speed
            sc = max_speed / (nrm if nrm >= 1e-300 else 1e-300)
            sc = sc if sc < 1.0 else 1.0
            for a in range(3):
                v[i, a] = u[i, a] * sc
        stats[S_SATURATED] = max(stats[S_SATURATED], clipped)
    else:
        for i in range(n):
            for a in range(3):
                v[i, a] = u[i, a]
    if not filtered:
        return
    alpha = min(rate, 1.0 / h)
    (
        u0, indptr, A, B, pi, pj, pdist, cnt, cur, cur_j, relaxed, dn, x, out,
    ) = fb  # fmt: skip
    for i in range(n):
        for a in range(3):
            u0[i, a] = v[i, a]
    _filter(
        p, u0, d_safe, alpha, margin, lower, upper, radius, swirl, max_speed,
        v, indptr, A, B, pi, pj, pdist, cnt, cur, cur_j, relaxed, dn, x, out,
    )  # fmt: skip
    stats[S_MIN_SEP] = min(stats[S_MIN_SEP], out[3])
    stats[S_CORRECTED] += out[0]
    stats[S_MAX_CORR] = max(stats[S_MAX_CORR], out[1])
    stats[S_CORR_NORM] = max(stats[S_CORR_NORM], out[2])
    stats[S_RELAXED] += out[4]


@njit(cache=True, fastmath=False)
def _disturb(ts, wkind, wconst, gct, gk0, gknots, w):
    """The disturbance at ``ts`` into ``w`` (Na, 3): the parts of a
    :class:`uavgent.inner.disturbance.Sum` added in order.  False: a gust knot is missing."""
    n = w.shape[0]
    for i in range(n):
        for a in range(3):
            w[i, a] = 0.0
    for part in range(wkind.size):
        if wkind[part] == 0:  # constant wind
            for i in range(n):
                for a in range(3):
                    w[i, a] += wconst[part, a]
        else:  # random gusts: knots k and k + 1, linear in between
            g = wkind[part] - 1
            s = ts / gct[g]
            k = math.floor(s)
            frac = s - k
            kk = k - gk0[g]
            if kk < 0 or kk + 1 >= gknots.shape[1]:
                return False
            for i in range(n):
                for a in range(3):
                    w[i, a] += (1.0 - frac) * gknots[g, kk, i, a] + frac * gknots[g, kk + 1, i, a]
    return True


#: Entries of the settings header at the start of the packed integer array (:func:`layout`).
N_HEADER = 13
#: Segment boundaries of the three packed arrays, stored after the header (F, I, R).
N_FO, N_IO, N_RO = 13, 15, 9
_OFFSETS = N_HEADER + N_FO + N_IO + N_RO


@njit(cache=True, fastmath=False)
def layout(h):
    """Segment boundaries of the three packed arrays of :func:`small_step` from the header
    ``h`` = ``(has_script, feedforward, filtered, max_substeps, sub-step buffer, anchor sets
    S, set members L, scripted targets B, disturbance parts P, gust parts G, knots K, drones
    n, targets nb)``: ``(F, I, R)``, segment ``k`` of each is ``[X[k], X[k + 1])``.

    ``F`` (float, 1-D): settings (dt, gain, radius, stability, max_speed, d_safe, safety
    rate, margin, swirl), walls lower (3), upper (3), gust correlation times (G), knot times
    (K); sub-step sizes, stats, the filter's bounds, pair distances, squared corrections, QP
    point (3), filter tally (5).

    ``I`` (int, 1-D): the header and these boundaries (:data:`N_FO`, :data:`N_IO`,
    :data:`N_RO` entries), GPS edges (n), anchor index (n), set pointer (S + 1), set members
    (L), knot pointer (B + 1), disturbance kinds (P), first gust knots (G); first codes,
    signature codes (count first), codes, the filter's row pointer, six per-drone int rows
    (6 n), the filter's pair ends (2 pairs).

    ``R`` (float, 3 columns): offsets (n), world points (n), set centroids (max(1, S)), knot
    points (K), constant winds (P); nine per-drone rows (9 n), target rows (3 nb), the
    filter's normals.
    """
    n, nb = h[11], h[12]
    npairs = n * (n - 1) // 2
    rows = 2 * npairs + 6 * n
    ncodes = npairs + nb * n + n + 1
    fl = (9, 3, 3, h[9], h[10], h[4], N_STATS, rows, npairs, n, 3, 5)
    il = (_OFFSETS, n, n, h[5] + 1, h[6], h[7] + 1, h[8], h[9],
          ncodes, ncodes + 1, ncodes, n + 1, 6 * n, 2 * npairs)  # fmt: skip
    rl = (n, n, max(1, h[5]), h[10], h[8], 9 * n, 3 * nb, rows)
    fo = np.zeros(len(fl) + 1, np.int64)
    io = np.zeros(len(il) + 1, np.int64)
    ro = np.zeros(len(rl) + 1, np.int64)
    for k in range(len(fl)):
        fo[k + 1] = fo[k] + fl[k]
    for k in range(len(il)):
        io[k + 1] = io[k] + il[k]
    for k in range(len(rl)):
        ro[k + 1] = ro[k] + rl[k]
    return fo, io, ro


@njit(cache=True, fastmath=False)
def small_step(p, q0, t0, F, I, R, gknots):  # noqa: E741
    """One :meth:`InnerLoop.step` of the substep integrator, no faults, 3-D: ``p`` (Na, 3) is
    advanced in place by ``dt`` s; the sub-step sizes, the tally (``S_*`` indices), the first
    sub-step's sorted edge codes (``codes0``) and the targets at ``t0 + dt`` are written into
    the packed arrays (:func:`layout`; the views of :class:`SmallStepPlan`), ``gknots``
    (G, K, Na, 3) holds the gust knots the step can reach.  ``stats[S_SAME_CODES]`` says
    whether ``codes0`` equals the codes ``sig_codes`` holds (their count first: those whose
    signature the caller has, :meth:`SmallStepPlan.graph_signature`).  Returns a status
    (``STATUS_*``).

    Settings, inputs and work space are packed into three arrays by kind (numba unboxes
    each argument at every call, ~75 ns each): ``F`` floats, ``I`` integers (the header
    first), ``R`` rows of three floats; ``max_speed``, ``d_safe`` < 0: none.
    """
    o = N_HEADER  # the boundaries, stored after the header by SmallStepPlan._bind
    fo, io, ro = I[o : o + N_FO], I[o + N_FO : o + N_FO + N_IO], I[o + N_FO + N_IO : _OFFSETS]
    dt, gain, radius, stability = F[0], F[1], F[2], F[3]
    max_speed, d_safe, rate, margin, swirl = F[4], F[5], F[6], F[7], F[8]
    lower, upper, gct, kt = F[fo[1] : fo[2]], F[fo[2] : fo[3]], F[fo[3] : fo[4]], F[fo[4] : fo[5]]
    sizes, stats, f_b = F[fo[5] : fo[6]], F[fo[6] : fo[7]], F[fo[7] : fo[8]]
    f_pdist, f_dn = F[fo[8] : fo[9]], F[fo[9] : fo[10]]
    f_x, f_out = F[fo[10] : fo[11]], F[fo[11] : fo[12]]
    has_script, feedforward, filtered = I[0] != 0, I[1] != 0, I[2] != 0
    max_substeps = I[3]
    anch, idx, sptr, sidx = I[io[1] : io[2]], I[io[2] : io[3]], I[io[3] : io[4]], I[io[4] : io[5]]
    kptr, wkind, gk0 = I[io[5] : io[6]], I[io[6] : io[7]], I[io[7] : io[8]]
    codes0, sig_codes = I[io[8] : io[9]], I[io[9] : io[10]]
    codes, f_indptr = I[io[10] : io[11]], I[io[11] : io[12]]
    iw, pij = io[12], io[13]
    na, nb = p.shape[0], q0.shape[0]
    degree, ddeg = I[iw : iw + na], I[iw + na : iw + 2 * na]
    f_cnt, f_cur = I[iw + 2 * na : iw + 3 * na], I[iw + 3 * na : iw + 4 * na]
    f_relaxed, f_cur_j = I[iw + 4 * na : iw + 5 * na], I[iw + 5 * na : iw + 6 * na]
    npairs = na * (na - 1) // 2
    f_pi, f_pj = I[pij : pij + npairs], I[pij + npairs : pij + 2 * npairs]
    offsets, world, cent = R[ro[0] : ro[1]], R[ro[1] : ro[2]], R[ro[2] : ro[3]]
    kp, wconst = R[ro[3] : ro[4]], R[ro[4] : ro[5]]
    w0 = ro[5]
    u, err, acc_b = R[w0 : w0 + na], R[w0 + na : w0 + 2 * na], R[w0 + 2 * na : w0 + 3 * na]
    acc_c, pr, v = (
        R[w0 + 3 * na : w0 + 4 * na],
        R[w0 + 4 * na : w0 + 5 * na],
        R[w0 + 5 * na : w0 + 6 * na],
    )
    w, rv, f_u0 = (
        R[w0 + 6 * na : w0 + 7 * na],
        R[w0 + 7 * na : w0 + 8 * na],
        R[w0 + 8 * na : w0 + 9 * na],
    )
    q0w = ro[6]
    q, qv, q_end = R[q0w : q0w + nb], R[q0w + nb : q0w + 2 * nb], R[q0w + 2 * nb : q0w + 3 * nb]
    f_a = R[ro[7] : ro[8]]
    fb = (
        f_u0, f_indptr, f_a, f_b, f_pi, f_pj, f_pdist, f_cnt, f_cur, f_cur_j, f_relaxed,
        f_dn, f_x, f_out,
    )  # fmt: skip
    r2 = radius * radius
    for k in range(N_STATS):
        stats[k] = 0.0
    stats[S_MIN_SEP] = np.inf
    # first control at the state's own target positions
    for b in range(q0.shape[0]):
        for a in range(3):
            q[b, a] = q0[b, a]
    _anchors(q, world, idx, sptr, sidx, cent, pr, False)
    for i in range(na):
        for a in range(3):
            pr[i, a] = pr[i, a] + offsets[i, a]
    m0 = _control(p, pr, q, anch, gain, r2, u, err, acc_b, acc_c, degree, ddeg, codes0)
    stats[S_NCODES] = m0
    isolated = 0
    for i in range(na):
        isolated += degree[i] == 0
    stats[S_ISOLATED] = isolated
    lam0, mx = _lam_bound(degree, ddeg)
    stats[S_LAM] = lam0
    stats[S_MAX_DEGREE] = mx
    start, h, left, done = t0, dt, 0, 0
    ts, lam = t0, lam0
    ns = 0
    changed = False
    while True:
        if ns:
            if has_script:
                _targets(ts, kptr, kt, kp, q, qv, False)
            _anchors(q, world, idx, sptr, sidx, cent, pr, False)
            for i in range(na):
                for a in range(3):
                    pr[i, a] = pr[i, a] + offsets[i, a]
            m = _control(p, pr, q, anch, gain, r2, u, err, acc_b, acc_c, degree, ddeg, codes)
            changed |= not _same_codes(codes, codes0, m, m0)
            lam, mx = _lam_bound(degree, ddeg)
            stats[S_LAM] = max(stats[S_LAM], lam)
            stats[S_MAX_DEGREE] = max(stats[S_MAX_DEGREE], mx)
        rest = dt if ns == 0 else left * h
        need = max(1, math.ceil(gain * rest * lam / stability - 1e-12))
        if need > left:
            start, h, left, done = ts, rest / need, need, 0
            if ns + need > max_substeps:
                stats[S_NEED] = ns + need
                stats[S_LAM_ERR] = lam
                return STATUS_SUBSTEPS
            if ns + need > sizes.size:
                return STATUS_BUFFER
        _commanded(
            u, ts, h, v, feedforward, kptr, kt, kp, q, qv, world, idx, sptr, sidx, cent, rv,
            max_speed, filtered, p, d_safe, rate, margin, lower, upper, radius, swirl, fb,
            stats,
        )  # fmt: skip
        if not _disturb(ts, wkind, wconst, gct, gk0, gknots, w):
            return STATUS_GUST
        for i in range(na):
            for a in range(3):
                p[i, a] += h * (v[i, a] + w[i, a])
        sizes[ns] = h
        ns += 1
        done += 1
        left -= 1
        if left == 0:
            break
        ts = start + done * h
    stats[S_NSIZES] = ns
    stats[S_CHANGED] = changed
    same = sig_codes[0] == m0
    if same:
        for k in range(m0):
            if sig_codes[k + 1] != codes0[k]:
                same = False
                break
    stats[S_SAME_CODES] = same
    for i in range(na):
        for a in range(3):
            if not np.isfinite(p[i, a]):
                return STATUS_NONFINITE
    if has_script:
        _targets(t0 + dt, kptr, kt, kp, q_end, qv, False)
    else:
        for b in range(q0.shape[0]):
            for a in range(3):
                q_end[b, a] = q0[b, a]
    return STATUS_OK


# --------------------------------------------------------------------------------------------
# the Python side: what the kernel needs, prepared once
# --------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class _Gusts:
    """Gust parts of the disturbance, in order (objects with ``_knot(k, n, d)``)."""

    parts: tuple
    times: np.ndarray  # (G,) correlation times, s


def _flatten(dist) -> list | None:
    """The parts of ``dist`` in summation order, or None for a model the kernel lacks."""
    from uavgent.inner.disturbance import ConstantWind, NoDisturbance, RandomGusts, Sum

    if type(dist) is NoDisturbance:
        return []
    if type(dist) is ConstantWind or type(dist) is RandomGusts:
        return [dist]
    if type(dist) is Sum:
        out: list = []
        for part in dist.parts:
            sub = _flatten(part)
            if sub is None:
                return None
            out += sub
        return out
    return None


class SmallStepPlan:
    """The arrays :func:`small_step` needs for one :class:`~uavgent.inner.world.InnerLoop`,
    and the one rule deciding whether a step may take it (:meth:`reason`).

    Parameters
    ----------
    config : InnerLoopConfig
    targets : TargetScript or None
    disturbance : Disturbance
    """

    #: Sub-step buffer (a step needing more falls back to the general path).
    SIZES = 4096

    def __init__(self, config, targets, disturbance) -> None:
        self.config = config
        self.targets = targets
        self.disturbance = disturbance
        parts = _flatten(disturbance)
        self._parts = parts
        self._static_reason = self._why_not(config, targets, parts)
        if self._static_reason is not None:
            return
        lim = config.limits
        self.walls = lim.walls(3) if lim.filtered else (np.full(3, -np.inf), np.full(3, np.inf))
        self.filtered = lim.filtered
        self.max_speed = -1.0 if lim.max_speed is None else float(lim.max_speed)
        self.d_safe = -1.0 if lim.d_safe is None else float(lim.d_safe)
        self.margin = float(disturbance.bound)
        kinds, consts, gusts = [], [], []
        for part in parts:
            if hasattr(part, "vector"):
                c = np.zeros(3)
                k = min(3, len(part.vector))
                c[:k] = part.vector[:k]
                kinds.append(0)
                consts.append(c)
            else:
                gusts.append(part)
                kinds.append(len(gusts))
                consts.append(np.zeros(3))
        self.wkind = np.asarray(kinds, dtype=np.int64)
        self.wconst = np.asarray(consts, dtype=float).reshape(-1, 3)
        self.gusts = _Gusts(tuple(gusts), np.asarray([g.correlation_time for g in gusts], float))
        self._gust_key: tuple | None = None
        self._gust_arrays: tuple | None = None
        if targets is not None and targets.n_targets:
            knots = [pa.knots() for pa in targets.paths]
            self.kptr = np.zeros(len(knots) + 1, dtype=np.int64)
            np.cumsum([t.size for t, _ in knots], out=self.kptr[1:])
            self.kt = np.ascontiguousarray(np.concatenate([t for t, _ in knots]))
            self.kp = np.ascontiguousarray(np.concatenate([pts for _, pts in knots]), float)
        else:
            self.kptr = np.zeros(1, dtype=np.int64)
            self.kt = np.zeros(0)
            self.kp = np.zeros((0, 3))
        self.has_script = targets is not None
        self._n = self._nb = -1
        self._refs: tuple | None = None
        self._args_key: tuple | None = None

    @staticmethod
    def _why_not(config, targets, parts) -> str | None:
        from uavgent.inner.world import Integrator

        if not fast_step_enabled():
            return f"{FAST_STEP_ENV}=0"
        if config.integrator is not Integrator.SUBSTEP:
            return "zero-order-hold integrator"
        if config.degree_normalised:
            return "degree-normalised law"
        if config.backend == "numba":
            return "compiled large-swarm backend chosen"
        if parts is None:
            return "disturbance model unknown to the kernel"
        if targets is not None and targets.n_targets:
            if {np.shape(pa.waypoints)[1] for pa in targets.paths} != {3}:
                return "targets not 3-D"
        return None

    def reason(self, state, faults_active: bool, use_numba: bool) -> str | None:
        """Why this step takes the general path; None: it takes the kernel.  The one place
        of the dispatch rule (:meth:`uavgent.inner.world.InnerLoop.step` asks it)."""
        if self._static_reason is not None:
            return self._static_reason
        if faults_active:
            return "faults in force"
        if use_numba:
            return "large swarm (compiled Verlet-list backend)"
        if state.drone_positions.shape[1] != 3:
            return "drones not 3-D"
        if state.n_drones == 0:
            return "no drones"
        if self.has_script and state.n_targets != self.kptr.size - 1:
            return "target count differs from the script"
        return None

    # -- per-step inputs -----------------------------------------------------------------
    def _references(self, references, nb: int) -> tuple:
        """Arrays of ``references`` (cached per object: references are immutable): offsets,
        world points, anchor index, set pointer and members, GPS edges."""
        if self._refs is not None and self._refs[0] is references and self._refs[1] == nb:
            return self._refs[2]
        for s in references.anchor_sets:
            if max(s) >= nb or min(s) < 0:
                raise ValueError(f"anchor set {s} names a target that does not exist")
        sets = references.anchor_sets
        sptr = np.zeros(len(sets) + 1, dtype=np.int64)
        np.cumsum([len(s) for s in sets], out=sptr[1:])
        sidx = np.asarray([k for s in sets for k in s], dtype=np.int64)
        if self.config.track_gps:
            anch = np.ones(references.n_drones, dtype=np.int64)
        else:
            anch = np.ascontiguousarray(references.gps_edges, dtype=np.int64)
        arrays = (
            np.asarray(references.offsets, dtype=float),
            np.asarray(references.world_points, dtype=float),
            np.asarray(references.anchor_index, dtype=np.int64),
            sptr,
            sidx,
            anch,
        )
        self._refs = (references, nb, arrays)
        return arrays

    def _gust_knots(self, t0: float, n: int) -> tuple[np.ndarray, np.ndarray]:
        """First knot index (G,) and knots (G, K, n, 3) of the gust parts for the step from
        ``t0`` (s): every knot a sub-step of it can interpolate between (cached)."""
        g = self.gusts
        if not g.parts:
            return self._no_gusts
        dt = self._dt
        times = self._gust_times
        if len(times) == 1:
            ct = times[0]
            k = math.floor(t0 / ct)
            k0: tuple = (k,)
            kk = math.floor((t0 + dt) / ct) - k + 2
        else:
            k0 = tuple(math.floor(t0 / ct) for ct in times)
            ends = (math.floor((t0 + dt) / ct) for ct in times)
            kk = max(e - k for e, k in zip(ends, k0, strict=True)) + 2
        key = (k0, kk, n)
        if self._gust_key != key:
            knots = np.empty((len(g.parts), kk, n, 3))
            for gi, part in enumerate(g.parts):
                for j in range(kk):
                    knots[gi, j] = part._knot(k0[gi] + j, n, 3)
            self._gust_key = key
            self._gust_arrays = (np.asarray(k0, dtype=np.int64), knots)
        return self._gust_arrays  # type: ignore[return-value]

    def run(self, p: np.ndarray, q0: np.ndarray, t0: float, references) -> int:
        """Advance ``p`` (Na, 3, C-contiguous float, modified in place) by one step from
        ``t0`` (s) with the targets at ``q0`` (Nb, 3); returns the kernel's status."""
        n, nb = p.shape[0], q0.shape[0]
        old = self._args_key
        if old is None or old[0] is not references or old[1] != n or old[2] != nb:
            self._bind(references, n, nb)
            self._args_key = (references, n, nb)
        if self.gusts.parts:
            times = self._gust_times
            key = self._gust_key
            if len(times) == 1 and key is not None and key[2] == n:  # the usual: one gust part
                ct = times[0]  # _gust_knots' window, inline
                k = math.floor(t0 / ct)
                if key[0][0] == k and key[1] == math.floor((t0 + self._dt) / ct) - k + 2:
                    gk0, gknots = self._gust_arrays  # type: ignore[misc]
                else:
                    gk0, gknots = self._gust_knots(t0, n)
            else:
                gk0, gknots = self._gust_knots(t0, n)
        else:
            gk0, gknots = self._no_gusts
        if gk0 is not self._gk0:  # new first knots: into their slot of the packed ints
            self.I[self._gk0_slot] = gk0
            self._gk0 = gk0
        return small_step(p, q0, float(t0), self.F, self.I, self.R, gknots)

    def graph_signature(self) -> int:
        """:func:`uavgent.inner.world.edge_signature` of the last step's first graph (its
        sorted edge codes, ``codes0``, over ``n_nodes``): hashed again only when the codes or
        the node count differ from those of the last signature (the kernel compares them)."""
        st, sig = self.stats, self._signature
        if st[S_SAME_CODES] != 0.0 and sig is not None and sig[0] == self.n_nodes:
            return sig[1]
        m = int(st[S_NCODES])
        codes = self.codes0[:m]
        value = hash((self.n_nodes, codes.tobytes()))
        self.sig_codes[0] = m
        self.sig_codes[1 : m + 1] = codes
        self._signature = (self.n_nodes, value)
        return value

    def _bind(self, references, n: int, nb: int) -> None:
        """The kernel's three packed arrays (:func:`layout`): settings, the references'
        arrays, work space; and the views of them the caller reads (``sizes``, ``stats``,
        ``codes0``, ``q_end``)."""
        cfg = self.config
        offsets, world, idx, sptr, sidx, anch = self._references(references, nb)
        self.anchored = anch
        self.n_nodes = n + nb + int(np.count_nonzero(anch))  # edge_signature's node count
        self._no_gusts = (np.zeros(0, np.int64), np.zeros((0, 2, n, 3)))
        self._gust_times = [float(ct) for ct in self.gusts.times]
        self._dt = float(cfg.dt)
        n_gusts = len(self.gusts.parts)
        head = np.array(
            [self.has_script, cfg.feedforward, self.filtered, cfg.max_substeps, self.SIZES,
             sptr.size - 1, sidx.size, self.kptr.size - 1, self.wkind.size, n_gusts,
             self.kt.size, n, nb],
            dtype=np.int64,
        )  # fmt: skip
        fo_a, io_a, ro_a = layout(head)
        fo, io, ro = fo_a.tolist(), io_a.tolist(), ro_a.tolist()
        lower, upper = self.walls
        F = np.zeros(fo[-1])
        F[: fo[1]] = [
            cfg.dt, cfg.gain, cfg.radius, cfg.stability, self.max_speed, self.d_safe,
            cfg.safety_rate, self.margin, cfg.safety_swirl,
        ]  # fmt: skip
        F[fo[1] : fo[2]], F[fo[2] : fo[3]] = lower, upper
        F[fo[3] : fo[4]], F[fo[4] : fo[5]] = self.gusts.times, self.kt
        I = np.zeros(io[-1], np.int64)  # noqa: E741
        I[:N_HEADER] = head
        I[N_HEADER:_OFFSETS] = np.concatenate([fo_a, io_a, ro_a])
        for k, part in enumerate((anch, idx, sptr, sidx, self.kptr, self.wkind), start=1):
            I[io[k] : io[k + 1]] = part
        R = np.zeros((ro[-1], 3))
        R[: ro[1]], R[ro[1] : ro[2]] = offsets, world
        R[ro[3] : ro[4]], R[ro[4] : ro[5]] = self.kp, self.wconst
        self.F, self.I, self.R = F, I, R
        self._gk0_slot = slice(io[7], io[8])
        self._gk0 = None
        self.sizes, self.stats = F[fo[5] : fo[6]], F[fo[6] : fo[7]]
        self.codes0, self.sig_codes = I[io[8] : io[9]], I[io[9] : io[10]]
        self.sig_codes[:] = -1
        self._signature: tuple[int, int] | None = None  # (n_nodes, signature of sig_codes)
        q_rows = ro[6]
        self.q_end = R[q_rows + 2 * nb : q_rows + 3 * nb]

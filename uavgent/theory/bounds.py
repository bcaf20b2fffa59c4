"""Closed-form guarantees of the paper (§5 and the appendix), as pure functions.

Conventions
-----------
* Positions are stacked as ``(N, d)`` arrays in metres (rows: drones, targets, virtual
  anchors, in the order of :mod:`uavgent.inner.graph`); edge quantities are ``(m, d)`` arrays whose
  row ``e`` belongs to incidence column ``e``.  Norms of stacked vectors are Euclidean, i.e. the
  Frobenius norm of the ``(rows, d)`` array.
* ``lam`` is the graph eigenvalue ``λ_k`` (dimensionless, eq. lambda_k_def).  The controller
  ``u_i = k Σ_j ((p_j - p_i) - (p^r_j - p^r_i))`` has gain ``k`` in 1/s (the paper uses
  ``k = 1``), and every contraction rate in the bounds is ``gain * lam`` in 1/s.  Disturbance
  levels ``w_bar``, ``nu_bar``, ``d_bar`` are speeds (m/s); errors and tolerances are metres;
  times and periods are seconds.
* Every function validates its inputs and raises :class:`ValueError` with a readable message.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from scipy.sparse.csgraph import connected_components as _cc

from uavgent.inner.graph import (
    SMALL_COMPONENTS_EDGES,
    SMALL_COMPONENTS_NODES,
    RadiusGraph,
    drone_incidence,
    edge_components,
    incidence_matrix,
)

__all__ = [
    "DiscreteBound",
    "HorizonBound",
    "ModalForcing",
    "discrete_max_checking_period",
    "edge_error",
    "eta_infinity",
    "eta_max",
    "eta_sequence_bound",
    "euler_contraction",
    "euler_iss_bound",
    "horizon_bound",
    "is_feasible",
    "iss_bound",
    "iss_bound_integral",
    "jump",
    "lambda_k",
    "lambda_max",
    "lambda_node",
    "law_incidence",
    "long_run_bound",
    "max_checking_period",
    "mean_wrong_probability",
    "node_error",
    "node_iss_bound",
    "positive_modes",
    "post_jump_bound",
    "spectral_norm",
    "stationary_wrong_probability",
    "w_bar_from_disturbance",
    "wrong_probability",
]

#: Default number of rows up to which eigenvalues are computed with dense ``eigvalsh``.
DENSE_MAX = 500


# --------------------------------------------------------------------------------------------
# validation helpers
# --------------------------------------------------------------------------------------------


def _scalar_or_array(x: np.ndarray) -> float | np.ndarray:
    x = np.asarray(x, dtype=float)
    return float(x) if x.ndim == 0 else x


# The three checks below take a fast path for a plain float (or int): the same test in scalar
# arithmetic and the same 0-d array back (the monitor calls them thousands of times per run).


def _finite(name: str, x) -> np.ndarray:
    if isinstance(x, float | int) and not isinstance(x, bool):
        if math.isfinite(x):
            return np.asarray(x, dtype=float)
        raise ValueError(f"{name} must be finite, got {x!r}")
    a = np.asarray(x, dtype=float)
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name} must be finite, got {x!r}")
    return a


def _positive(name: str, x) -> np.ndarray:
    if isinstance(x, float | int) and not isinstance(x, bool):
        if math.isfinite(x) and x > 0:
            return np.asarray(x, dtype=float)
        _finite(name, x)
        raise ValueError(f"{name} must be > 0, got {x!r}")
    a = _finite(name, x)
    if not np.all(a > 0):
        raise ValueError(f"{name} must be > 0, got {x!r}")
    return a


def _nonneg(name: str, x) -> np.ndarray:
    if isinstance(x, float | int) and not isinstance(x, bool):
        if math.isfinite(x) and x >= 0:
            return np.asarray(x, dtype=float)
        raise ValueError(f"{name} must be a finite number >= 0, got {x!r}")
    a = np.asarray(x, dtype=float)
    if not np.all(np.isfinite(a)) or np.any(a < 0):
        raise ValueError(f"{name} must be a finite number >= 0, got {x!r}")
    return a


def _int_array(name: str, x, minimum: int) -> np.ndarray:
    a = np.asarray(x, dtype=float)
    if not np.all(np.isfinite(a)) or np.any(a != np.round(a)) or np.any(a < minimum):
        raise ValueError(f"{name} must be an integer >= {minimum}, got {x!r}")
    return a


def _prob(name: str, x) -> np.ndarray:
    a = _finite(name, x)
    if np.any(a < 0) or np.any(a > 1):
        raise ValueError(f"{name} must be a probability in [0, 1], got {x!r}")
    return a


def _rate(lam, gain) -> np.ndarray:
    """Contraction rate ``gain * lam`` in 1/s, validated."""
    return _positive("lam", lam) * _positive("gain", gain)


def _as_matrix(m) -> sp.csc_matrix | np.ndarray:
    if sp.issparse(m):
        return sp.csc_matrix(m, dtype=float)
    a = np.asarray(m, dtype=float)
    if a.ndim != 2:
        raise ValueError(f"expected a 2-D matrix, got shape {a.shape}")
    if not np.all(np.isfinite(a)):
        raise ValueError("matrix contains NaN/inf")
    return a


def _points(name: str, x, rows: int | None = None) -> np.ndarray:
    a = np.asarray(x, dtype=float)
    if a.ndim == 1:
        a = a[:, None]
    if a.ndim != 2:
        raise ValueError(f"{name} must be an (N, d) array, got shape {a.shape}")
    if rows is not None and a.shape[0] != rows:
        raise ValueError(f"{name} has {a.shape[0]} rows, the incidence matrix has {rows}")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name} contains NaN/inf")
    return a


def _fro(x) -> float:
    """Euclidean norm of a stacked vector given as an array of any shape (a scalar: abs)."""
    return float(np.linalg.norm(np.asarray(x, dtype=float).ravel()))


# --------------------------------------------------------------------------------------------
# λ_k (eq. lambda_k_def)
# --------------------------------------------------------------------------------------------


def _incidence_structure(ea: sp.csc_matrix) -> tuple[np.ndarray, np.ndarray] | None:
    """Drone components of an incidence-like ``E_a`` and whether each is grounded.

    ``E_a`` is *incidence-like* when every column has at most two nonzeros and two-nonzero
    columns have opposite entries (``+w, -w``).  Then ``ker(E_a^T)`` is spanned by the
    indicator vectors of the *floating* components (drone components with no single-entry
    column, i.e. no target or virtual-anchor edge; isolated drones included), so the zero
    eigenvalues of ``E_a E_a^T`` are known combinatorially and no threshold is needed.

    Returns ``(labels, grounded)`` with ``labels`` (Na,) and ``grounded`` (n_components,)
    bool, or ``None`` when the matrix is not incidence-like.
    """
    na = ea.shape[0]
    ea = ea.copy()
    ea.eliminate_zeros()
    ea.sort_indices()
    nnz = np.diff(ea.indptr)
    if np.any(nnz > 2):
        return None
    starts = ea.indptr[:-1]
    two = np.flatnonzero(nnz == 2)
    one = np.flatnonzero(nnz == 1)
    r0, r1 = ea.indices[starts[two]], ea.indices[starts[two] + 1]
    v0, v1 = ea.data[starts[two]], ea.data[starts[two] + 1]
    if not np.allclose(v0, -v1, rtol=1e-12, atol=0.0):
        return None
    if na <= SMALL_COMPONENTS_NODES and two.size <= SMALL_COMPONENTS_EDGES:
        ncomp, labels = edge_components(na, r0.tolist(), r1.tolist())  # SciPy's labels
    else:
        adj = sp.coo_matrix((np.ones(two.size), (r0, r1)), shape=(na, na))
        ncomp, labels = _cc(adj, directed=False)
    grounded = np.zeros(ncomp, dtype=bool)
    grounded[labels[ea.indices[starts[one]]]] = True
    return labels, grounded


EXACT_DENSE_ENTRIES = 65536
"""Largest sparse matrix (rows × columns) whose Gram matrix :func:`_gram` takes by a dense
product (512 KiB of float64)."""


def _gram(a: sp.spmatrix, rows: bool) -> np.ndarray:
    """``(a @ a.T).toarray()`` (``rows``) or ``(a.T @ a).toarray()`` of a sparse ``a``.

    For a small ``a`` of integer entries (an incidence matrix: ``±1``) the dense product is
    taken instead: with entries of at most ``2**16`` and at most ``2**16`` terms, every entry
    is a sum of integer products below ``2**53`` -- exact in any order, as in SciPy's sparse
    product -- so the two matrices are equal bit for bit (a zero
    is ``+0.0`` in both: ``+ 0.0`` clears the sign a dense sum of ``-0.0`` products may
    leave).  Other matrices keep the sparse product.
    """
    if a.shape[0] * a.shape[1] <= EXACT_DENSE_ENTRIES and a.nnz:
        data = a.data
        if np.all(data == np.rint(data)) and float(np.max(np.abs(data))) <= 2.0**16:
            d = a.toarray()
            g = d @ d.T if rows else d.T @ d
            g += 0.0
            return g
    return ((a @ a.T) if rows else (a.T @ a)).toarray()


def _min_eig_sparse(g: sp.csr_matrix, floating: bool) -> float:
    """Smallest eigenvalue of a PD ``g`` (``floating=False``) or ``λ_2`` of a connected
    weighted Laplacian ``g`` with kernel ``span(1)`` (``floating=True``).

    Uses ARPACK on the exact inverse (``g^{-1}``, resp. the pseudo-inverse ``g^+`` restricted
    to ``1^⊥``, applied by grounding node 0 and projecting), so the wanted eigenvalue is the
    best-separated largest one and no shift has to be guessed.
    """
    n = g.shape[0]
    rng = np.random.default_rng(0)
    v0 = rng.standard_normal(n)
    if floating:
        lu = spla.splu(sp.csc_matrix(g[1:, 1:]))

        def apply(b: np.ndarray) -> np.ndarray:
            b = np.asarray(b, dtype=float).ravel()
            b = b - b.mean()
            x = np.empty(n)
            x[0] = 0.0
            x[1:] = lu.solve(b[1:])
            return x - x.mean()

        v0 -= v0.mean()
    else:
        lu = spla.splu(sp.csc_matrix(g))

        def apply(b: np.ndarray) -> np.ndarray:
            return lu.solve(np.asarray(b, dtype=float).ravel())

    op = spla.LinearOperator((n, n), matvec=apply, dtype=float)
    mu = spla.eigsh(op, k=1, which="LA", v0=v0, return_eigenvectors=False)
    return float(1.0 / mu[0])


def lambda_k(
    e_a: RadiusGraph | np.ndarray | sp.spmatrix,
    *,
    dense_max: int = DENSE_MAX,
    tol: float = 1e-9,
) -> float:
    """Smallest strictly positive eigenvalue ``λ_k = λ_min^+(E_a^T E_a)`` (eq. lambda_k_def).

    ``E_a^T E_a`` (m, m) and ``E_a E_a^T`` (Na, Na) share their nonzero eigenvalues (squared
    singular values of ``E_a``), so the smaller Gram matrix is used.

    Parameters
    ----------
    e_a : RadiusGraph or (Na, m) array / sparse matrix
        Drone-row incidence ``E_a`` (a graph is converted with
        :func:`uavgent.inner.graph.drone_incidence`).  Dimensionless.
    dense_max : int
        Matrices (or, on the sparse path, connected components) with at most this many
        rows use dense ``numpy.linalg.eigvalsh``; larger components use ARPACK
        (``eigsh``) on the exact inverse of the grounded block — a sparse LU of the positive
        definite ``E_a,c E_a,c^T`` for anchored components, the grounded pseudo-inverse on
        ``1^⊥`` for floating ones.
    tol : float
        Only for matrices that are *not* incidence-like (a column with more than two
        nonzeros, or two that do not cancel): eigenvalues ``<= tol * λ_max`` count as zero,
        and the dense solver is used whatever the size.  For incidence-like ``E_a`` the
        number of zero eigenvalues equals the number of floating drone components (no target
        or virtual-anchor edge; isolated drones included) and no threshold is applied.

    Returns
    -------
    float
        ``λ_k`` (dimensionless; the contraction rate is ``gain * λ_k`` in 1/s).  On a
        disconnected graph it is the minimum over components, so the bounds hold for all.

    Raises
    ------
    ValueError
        If ``E_a`` has no nonzero entry (no edges, so no positive eigenvalue).
    """
    if isinstance(e_a, RadiusGraph):
        e_a = drone_incidence(e_a)
    m = _as_matrix(e_a)
    na, ne = m.shape
    csc = sp.csc_matrix(m)
    if csc.count_nonzero() == 0:
        raise ValueError("E_a has no nonzero entry: no edges, λ_min^+ is undefined")
    structure = _incidence_structure(csc)

    if structure is None:  # generic matrix: dense with a relative threshold
        ev = np.linalg.eigvalsh(_gram(csc, na <= ne))
        pos = ev[ev > tol * max(ev[-1], np.finfo(float).tiny)]
        if pos.size == 0:
            raise ValueError("no eigenvalue above the zero threshold")
        return float(pos[0])

    labels, grounded = structure
    n_floating = int(np.count_nonzero(~grounded))
    if min(na, ne) <= dense_max:
        if na <= ne:
            ev = np.linalg.eigvalsh(_gram(csc, True))
            return float(ev[n_floating])
        ev = np.linalg.eigvalsh(_gram(csc, False))
        return float(ev[ne - (na - n_floating)])

    gram = (csc @ csc.T).tocsr()
    order = np.argsort(labels, kind="stable")
    bounds = np.searchsorted(labels[order], np.arange(grounded.size + 1))
    diag = gram.diagonal()
    best = np.inf
    for c in range(grounded.size):
        idx = order[bounds[c] : bounds[c + 1]]
        if not np.any(diag[idx] > 0):  # isolated drone(s): no edge, no eigenvalue
            continue
        block = gram[idx][:, idx]
        if idx.size <= max(dense_max, 3):  # ARPACK needs n > k + 1
            ev = np.linalg.eigvalsh(block.toarray())
            val = ev[0] if grounded[c] else ev[1]
        else:
            val = _min_eig_sparse(block, floating=not grounded[c])
        best = min(best, float(val))
    return best


def lambda_node(
    e_a: RadiusGraph | np.ndarray | sp.spmatrix, *, dense_max: int = DENSE_MAX
) -> float:
    """Node-level rate ``λ_min(E_a E_a^T)`` used by eq. node_ISS_uniform (dimensionless).

    Equals :func:`lambda_k` when every drone is anchored (each drone component has a target
    or virtual-anchor edge, so ``E_a E_a^T ≻ 0``) and ``0.0`` otherwise, in which case the
    node-level bound does not hold (the mean error of a floating component drifts with ``ν``).
    ``E_a`` must be incidence-like (see :func:`lambda_k`).
    """
    if isinstance(e_a, RadiusGraph):
        e_a = drone_incidence(e_a)
    csc = sp.csc_matrix(_as_matrix(e_a))
    structure = _incidence_structure(csc)
    if structure is None:
        raise ValueError("lambda_node needs an incidence-like E_a")
    _, grounded = structure
    if not np.all(grounded):
        return 0.0
    return lambda_k(csc, dense_max=dense_max)


def spectral_norm(
    m: RadiusGraph | np.ndarray | sp.spmatrix, *, dense_max: int = DENSE_MAX
) -> float:
    """Spectral norm ``||M||_2 = ||M ⊗ I_d||_2 = sqrt(λ_max(M M^T))`` (dimensionless).

    A :class:`RadiusGraph` is converted with :func:`uavgent.inner.graph.incidence_matrix` (full
    ``E``).  Dense SVD up to ``dense_max`` rows/columns, else ARPACK on the smaller Gram matrix.
    """
    if isinstance(m, RadiusGraph):
        m = incidence_matrix(m)
    a = _as_matrix(m)
    if 0 in a.shape:
        return 0.0
    if min(a.shape) <= dense_max:
        dense = a.toarray() if sp.issparse(a) else a
        return float(np.linalg.norm(dense, 2))
    a = sp.csc_matrix(a)
    gram = (a @ a.T) if a.shape[0] <= a.shape[1] else (a.T @ a)
    v0 = np.random.default_rng(0).standard_normal(gram.shape[0])
    top = spla.eigsh(gram, k=1, which="LA", v0=v0, return_eigenvectors=False)
    return float(np.sqrt(max(top[0], 0.0)))


# --------------------------------------------------------------------------------------------
# errors and jumps (eqs. edge_error, e_range, jump)
# --------------------------------------------------------------------------------------------


def _incidence_and_drones(e, n_drones):
    if isinstance(e, RadiusGraph):
        return incidence_matrix(e), e.n_drones
    return _as_matrix(e), n_drones


def edge_error(
    e: RadiusGraph | np.ndarray | sp.spmatrix,
    p: np.ndarray,
    p_ref: np.ndarray,
    n_drones: int | None = None,
) -> np.ndarray:
    """Edge-formation error ``e = z^r - z = (E^T ⊗ I_d)(p^r - p)`` (eq. edge_error).

    Parameters
    ----------
    e : RadiusGraph or (N, m) incidence matrix ``E``
    p : (N, d) float, metres
        Node positions (drones, targets, virtual anchors).
    p_ref : (N, d) float, metres
        Node references.  The paper sets ``p^r_b = p_b`` for targets/virtual anchors; when
        ``n_drones`` is known (given, or taken from a graph) rows ``>= n_drones`` of ``p_ref``
        are replaced by those of ``p``, so only drone rows matter (eq. e_range).

    Returns
    -------
    (m, d) float, metres
        Row ``j`` is the error of edge (incidence column) ``j``.
    """
    inc, na = _incidence_and_drones(e, n_drones)
    n = inc.shape[0]
    p = _points("p", p, n)
    diff = _points("p_ref", p_ref, n) - p
    if p.shape != diff.shape:
        raise ValueError(f"p {p.shape} and p_ref {diff.shape} differ in shape")
    if na is not None:
        diff[int(na) :] = 0.0
    return np.asarray(inc.T @ diff)


def node_error(p: np.ndarray, p_ref: np.ndarray, n_drones: int | None = None) -> np.ndarray:
    """Drone reference-tracking error ``p~_a = p^r_a - p_a`` (§5.1), (Na, d) metres.

    ``p``, ``p_ref`` are (N, d) node arrays; the first ``n_drones`` rows are returned (all
    rows when ``n_drones`` is None).
    """
    p = _points("p", p)
    pr = _points("p_ref", p_ref, p.shape[0])
    na = p.shape[0] if n_drones is None else int(n_drones)
    return pr[:na] - p[:na]


def jump(
    e: RadiusGraph | np.ndarray | sp.spmatrix,
    p_ref_before: np.ndarray,
    p_ref_after: np.ndarray,
    n_drones: int | None = None,
) -> np.ndarray:
    """Reference jump ``Δz^r_k = z^r(t_k^+) - z^r(t_k^-) = (E^T ⊗ I_d)Δp^r`` (eq. jump).

    With the graph unchanged across ``t_k``, ``e(t_k^+) = e(t_k^-) + Δz^r_k``.  Target and
    virtual-anchor references are continuous (``p^r_b = p_b``), so when ``n_drones`` is known
    their rows of the difference are ignored.

    Returns
    -------
    (m, d) float, metres
    """
    inc, na = _incidence_and_drones(e, n_drones)
    n = inc.shape[0]
    diff = _points("p_ref_after", p_ref_after, n) - _points("p_ref_before", p_ref_before, n)
    if na is not None:
        diff[int(na) :] = 0.0
    return np.asarray(inc.T @ diff)


def post_jump_bound(e_minus, dz) -> float:
    """``||e(t_k^+)|| <= ||e(t_k^-)|| + ||Δz^r_k||`` (eq. jump), metres.

    ``e_minus`` and ``dz`` are edge arrays (any shape; their Euclidean norms are used) or
    already norms (scalars).
    """
    return _fro(_finite("e_minus", e_minus)) + _fro(_finite("dz", dz))


# --------------------------------------------------------------------------------------------
# ISS bounds (Theorem ISS, eqs. ISS_bound, ISS_uniform, node_ISS_bound, node_ISS_uniform)
# --------------------------------------------------------------------------------------------


def iss_bound(t, e0: float, w_bar: float, lam: float, gain: float = 1.0, t0: float = 0.0):
    """Uniform ISS bound ``e^{-kλ(t-t0)} ||e(t0^+)|| + w̄/(kλ) (1 - e^{-kλ(t-t0)})``.

    Eq. ISS_uniform (with gain ``k``: the rate is ``kλ``).

    Parameters
    ----------
    t : float or (n,) array, seconds, ``>= t0``
    e0 : float, metres — ``||e(t_k^+)||``
    w_bar : float, m/s — ``sup ||w(t)||`` on the interval
    lam : float — ``λ_k`` (see :func:`lambda_k`)
    gain : float, 1/s — controller gain ``k``
    t0 : float, seconds — interval start ``t_k``

    Returns
    -------
    float or (n,) array, metres
    """
    r = _rate(lam, gain)
    e0 = _nonneg("e0", e0)
    w_bar = _nonneg("w_bar", w_bar)
    tau = _finite("t", t) - float(t0)
    if np.any(tau < 0):
        raise ValueError("t must be >= t0")
    decay = np.exp(-r * tau)
    return _scalar_or_array(decay * e0 + (w_bar / r) * (-np.expm1(-r * tau)))


def node_iss_bound(t, p0: float, nu_bar: float, lam: float, gain: float = 1.0, t0: float = 0.0):
    """Node-level bound ``||p~_a(t)|| <= e^{-kλ(t-t0)}||p~_a(t0^+)|| + ν̄/(kλ)(1-e^{-kλ(t-t0)})``.

    Eq. node_ISS_uniform.  Valid only when ``E_a E_a^T ≻ 0`` (every drone anchored); pass
    ``lam = lambda_node(E_a)``, which then equals ``λ_k``.  ``p0`` in metres, ``nu_bar`` (m/s)
    bounds ``||ν(t)|| = ||ṗ^r_a - d_a||``, ``t`` in seconds.  Returns metres.
    """
    return iss_bound(t, p0, nu_bar, lam, gain=gain, t0=t0)


# --------------------------------------------------------------------------------------------
# the bound exact for what is simulated: explicit Euler / zero-order hold
# --------------------------------------------------------------------------------------------


def lambda_max(e_a: RadiusGraph | np.ndarray | sp.spmatrix, *, dense_max: int = DENSE_MAX) -> float:
    """Largest eigenvalue ``λ_max(E_a E_a^T) = ||E_a||_2^2`` (dimensionless).

    With :func:`lambda_k` it brackets the spectrum of ``L^a_e`` on ``range(E_a^T)``; the
    explicit-Euler step ``I - k h L^a_e`` is a contraction there iff ``k h λ_max < 2``.
    """
    if isinstance(e_a, RadiusGraph):
        e_a = drone_incidence(e_a)
    return spectral_norm(e_a, dense_max=dense_max) ** 2


def law_incidence(graph: RadiusGraph, *, normalised: bool = False) -> sp.csr_matrix:
    """The matrix whose Gram ``M^T M`` is the closed loop's edge Laplacian (Na, m).

    ``E_a`` for eq. 5 (``L^a_e = E_a^T E_a``); ``D^{-1/2} E_a`` with ``D = I + diag(deg)`` for
    the degree-normalised law (``ė = -k E_a^T D^{-1} E_a e + w``), whose :func:`lambda_k` and
    :func:`lambda_max` are then the rates of that law.  The input bound ``w̄ = ||E_a|| ν̄`` is
    the same for both (the node input is not scaled).
    """
    ea = drone_incidence(graph)
    if not normalised:
        return ea
    degree = graph.degrees()[0]
    return sp.diags(1.0 / np.sqrt(1.0 + degree)) @ ea


def euler_contraction(h, lam, lam_max, gain: float = 1.0):
    """Norm ``ρ(h) = max(|1 - k h λ_k|, |1 - k h λ_max|)`` of one step ``I - k h L^a_e``.

    One explicit-Euler sub-step of ``h`` s of eq. 5, or one hold period ``h`` of the
    zero-order-hold (sampled-data) controller, maps ``e`` by ``I - k h L^a_e`` on
    ``range(E_a^T)``, whose eigenvalues lie in ``[λ_k, λ_max]``.  ``ρ < 1`` iff
    ``k h λ_max < 2``; for ``k h λ_max <= 1`` it is ``1 - k h λ_k <= e^{-k h λ_k}``.

    Parameters
    ----------
    h : float or (n,) array, seconds (>= 0)
    lam, lam_max : ``λ_k <= λ_max`` (dimensionless), see :func:`lambda_k`, :func:`lambda_max`
    gain : 1/s
    """
    r = _rate(lam, gain)
    top = _rate(lam_max, gain)
    if np.any(top < r * (1 - 1e-12)):
        raise ValueError(f"lam_max ({lam_max!r}) must be >= lam ({lam!r})")
    h = _nonneg("h", h)
    return _scalar_or_array(np.maximum(np.abs(1.0 - h * r), np.abs(1.0 - h * top)))


def _contraction_rates(lam, lam_max, gain) -> tuple[float, float]:
    """``(k λ_k, k λ_max)`` (1/s) validated as :func:`euler_contraction` does: ``ρ(h)`` is
    then ``max(|1 - h r|, |1 - h top|)`` in plain float arithmetic (the same numbers)."""
    r = _rate(lam, gain)
    top = _rate(lam_max, gain)
    if np.any(top < r * (1 - 1e-12)):
        raise ValueError(f"lam_max ({lam_max!r}) must be >= lam ({lam!r})")
    return float(r), float(top)


def _numpy_sum(xs) -> float:
    """``float(np.sum(xs))`` of a short sequence of floats: numpy adds fewer than 8 numbers
    left to right (pairwise summation above)."""
    if len(xs) < 8:
        acc = 0.0
        for x in xs:
            acc += x
        return acc
    return float(np.sum(np.asarray(xs, dtype=float)))


@dataclass(frozen=True)
class DiscreteBound:
    """The ISS bound of a discrete loop, as the two gains of ``||e|| <= P ||e_0|| + S w̄``.

    Each *hold* of ``h_i`` s -- one explicit-Euler sub-step of eq. 5, or one period of the
    zero-order-hold controller (input computed at its start, held; a single integrator's
    physics under a held input is exact) -- maps ``e_{i+1} = (I - k h_i L^a_e) e_i + h_i w_i``
    with ``||w_i|| <= w̄`` (``w_i``: the mean input over the hold).  Hence, with ``ρ`` of
    :func:`euler_contraction`, ``P = Π ρ(h_i)`` and ``S = Σ_i h_i Π_{j>i} ρ(h_j)`` (s).  A hold
    still open after ``τ`` s contributes ``ρ(τ)`` and ``τ`` the same way (the error moves
    linearly inside a hold).  This is the bound exact for what is simulated; as ``h -> 0`` it
    tends to Theorem 1's ``e^{-kλt}``, ``(1 - e^{-kλt})/(kλ)`` (:func:`iss_bound`).

    Attributes
    ----------
    decay, forcing : float
        ``P`` (dimensionless) and ``S`` (s) of the completed holds.
    hold : float
        Length (s) of the hold still open (0: none).
    elapsed : float
        Time covered (s).
    steps : int
        Holds begun.
    """

    decay: float = 1.0
    forcing: float = 0.0
    hold: float = 0.0
    elapsed: float = 0.0
    steps: int = 0

    def then(
        self, h, lam: float, lam_max: float, gain: float = 1.0, *, continues: bool = False
    ) -> DiscreteBound:
        """The gains after further pieces ``h`` (float or (n,) array, s), each beginning a
        new hold except the first when ``continues`` (it extends the open hold)."""
        hs = np.atleast_1d(_nonneg("h", h)).ravel()
        return self.fold(((hs.tolist(), continues),), lam, lam_max, gain)

    def fold(self, pieces, lam: float, lam_max: float, gain: float = 1.0) -> DiscreteBound:
        """:meth:`then` applied to each ``(sizes, continues)`` of ``pieces`` in turn (the same
        arithmetic, without the per-call numpy overhead: the monitor folds a whole interval's
        steps at once).  ``sizes`` is a sequence of floats (s)."""
        p, s, tau, steps, elapsed = self.decay, self.forcing, self.hold, self.steps, self.elapsed
        rates = None
        last_tau, last_r = -1.0, 1.0  # the last hold's length and its ρ
        isfinite = math.isfinite
        for sizes, continues in pieces:
            # one pass: the check of each size (an error leaves nothing folded, as checking
            # them all first did), the fold, and _numpy_sum's left-to-right sum from 0.0
            total = 0.0
            extend = continues and tau > 0
            for hi in sizes:
                if not (isfinite(hi) and hi >= 0):
                    raise ValueError(f"h must be a finite number >= 0, got {sizes!r}")
                total += hi
                if extend:
                    tau += hi
                    extend = False
                    continue
                if tau > 0:
                    if tau != last_tau:  # ρ of a hold: the same number for the same length
                        if rates is None:
                            rates = _contraction_rates(lam, lam_max, gain)
                        ra, rb = abs(1.0 - tau * rates[0]), abs(1.0 - tau * rates[1])
                        last_r = rb if rb > ra else ra  # max(ra, rb)
                        last_tau = tau
                    r = last_r
                    p, s = p * r, r * s + tau
                tau, steps = hi, steps + 1
            elapsed = elapsed + (total if len(sizes) < 8 else _numpy_sum(sizes))
        return DiscreteBound(p, s, tau, elapsed, steps)

    def gains(self, lam: float, lam_max: float, gain: float = 1.0) -> tuple[float, float]:
        """``(P, S)`` with the open hold folded in."""
        if self.hold <= 0:
            return self.decay, self.forcing
        rate, top = _contraction_rates(lam, lam_max, gain)  # euler_contraction(hold), scalar
        r = max(abs(1.0 - self.hold * rate), abs(1.0 - self.hold * top))
        return self.decay * r, r * self.forcing + self.hold

    def bound(
        self, e0: float, w_bar: float, lam: float, lam_max: float, gain: float = 1.0
    ) -> float:
        """``P ||e_0|| + S w̄`` (metres) for ``e0`` (m) and ``w_bar`` (m/s)."""
        p, s = self.gains(lam, lam_max, gain)
        return p * float(_nonneg("e0", e0)) + s * float(_nonneg("w_bar", w_bar))


@dataclass
class ModalForcing:
    """Per-mode forcing term, tighter than :class:`DiscreteBound`'s ``S w̄`` (option).

    ``w = E_a^T ν`` puts a node input along eigenvector ``u_μ`` of ``E_a E_a^T`` into the edge
    mode ``μ`` with gain ``sqrt(μ)``, so each step's input map ``h Φ E_a^T`` has norm
    ``max_μ sqrt(μ) Π ρ_μ`` (``ρ_μ(h) = |1 - k h μ|``) instead of ``sqrt(λ_max) Π ρ(h)`` -- the
    largest amplification is no longer paired with the slowest decay.  The forcing bound is
    ``ν̄ Σ_i h_i max_μ sqrt(μ) Π_{j>i} ρ_μ(h_j)`` (triangle inequality over the steps: valid for
    any input sequence with ``||ν_i|| <= ν̄``).  Valid for eq. 5 (not the degree-normalised
    law, whose Laplacian and input map do not share eigenvectors).  Cost ``O(steps × modes)``
    per step; mutable accumulator used by the monitor.

    Parameters
    ----------
    modes : (M,) float — the positive eigenvalues of ``E_a E_a^T``
    gain : 1/s
    """

    modes: np.ndarray
    gain: float = 1.0
    _hold: float = 0.0
    _closed: list = field(default_factory=list)

    def __post_init__(self) -> None:
        self.modes = np.asarray(_positive("modes", self.modes), dtype=float).ravel()
        self._root = np.sqrt(self.modes)
        self._table = np.zeros((0, self.modes.size))

    def _rho(self, h: float) -> np.ndarray:
        return np.abs(1.0 - self.gain * h * self.modes)

    def add(self, h, *, continues: bool = False) -> None:
        """Fold pieces ``h`` (s); the first extends the open hold when ``continues``."""
        self.add_many(((np.atleast_1d(_nonneg("h", h)).ravel().tolist(), continues),))

    def add_many(self, pieces) -> None:
        """:meth:`add` for each ``(sizes, continues)`` of ``pieces`` (sizes: floats, s)."""
        hold, close, isfinite = self._hold, self._closed.append, math.isfinite
        for sizes, continues in pieces:
            extend = continues  # the first piece of a continued hold
            for hi in sizes:
                if not (isfinite(hi) and hi >= 0):
                    self._hold = hold  # what was folded before the bad size stays folded
                    raise ValueError(f"h must be a finite number >= 0, got {sizes!r}")
                if extend and hold > 0:
                    hold += hi
                    extend = False
                    continue
                extend = False
                if hold > 0:
                    close(hold)
                hold = hi
        self._hold = hold

    def _rows(self) -> np.ndarray:
        """(holds, M): row ``i`` is ``h_i Π_{j>i} ρ_μ(h_j)`` over the closed holds, each row
        multiplied by the later ``ρ`` in turn (:func:`_fold_rows`: the same products in the
        same order, by runs of equal holds)."""
        if self._closed:
            self._table = _fold_rows(self._table, self._closed, self.gain, self.modes)
            self._closed = []
        return self._table

    def gain_s(self) -> float:
        """``Σ_i h_i max_μ sqrt(μ) Π ρ_μ`` (s): the forcing per m/s of ``ν̄``."""
        r = self._rho(self._hold) if self._hold > 0 else np.ones(self.modes.size)
        rows = self._rows()
        total = sum(np.max(self._root * rows * r, axis=1).tolist()) if rows.size else 0
        return total + self._hold * float(self._root.max())


def _fold_rows(table: np.ndarray, holds: list, gain: float, modes: np.ndarray) -> np.ndarray:
    """``table`` (old, M) with the rows of the closed ``holds`` (s, in order) appended, every
    row multiplied by ``ρ_μ(h_j) = |1 - gain h_j μ|`` of each later hold ``j`` in turn.

    Each entry is the left-to-right product ``((h_i ρ_{i+1}) ρ_{i+2}) ...`` -- exactly the
    numbers of multiplying the whole table by each new hold's ``ρ`` one after another -- but
    taken by runs of equal holds: inside a run every ``ρ`` is the same row, so its rows are
    one running product (``np.multiply.accumulate``, sequential: row ``i`` is row ``i + 1``
    times ``ρ``), and the rows before the run are multiplied by that ``ρ`` once per hold of
    the run.  One numpy call per run (plus one per hold of a run that has rows before it),
    instead of one per hold on the growing table.
    """
    h = np.asarray(holds, dtype=float)
    n, m = h.size, modes.size
    if n == 0:
        return np.array(table, dtype=float, copy=True)
    bounds_ = np.concatenate([[0], np.flatnonzero(h[1:] != h[:-1]) + 1, [n]]).tolist()
    # ρ of each run's hold (the former expression, row by row: (gain h) μ)
    rho = np.abs(1.0 - gain * h[bounds_[:-1]][:, None] * modes)
    out = np.empty((table.shape[0] + n, m))
    out[: table.shape[0]] = table
    done = table.shape[0]  # rows filled so far
    for k, (start, end) in enumerate(itertools.pairwise(bounds_)):
        r = rho[k]
        if done:  # rows before the run: one multiplication per hold of it
            for _ in range(start, end):
                out[:done] *= r
        # the run's own rows, last first: h, h ρ, (h ρ) ρ, ... (row i before row i + 1)
        chain = np.empty((end - start, m))
        chain[0] = h[start]
        chain[1:] = r
        np.multiply.accumulate(chain, axis=0, out=chain)
        out[done : done + end - start] = chain[::-1]
        done += end - start
    return out


def small_spectra(m: sp.spmatrix) -> tuple[float, float, np.ndarray] | None:
    """``(lambda_k(m), spectral_norm(m), positive_modes(m))`` of a small sparse incidence
    (integer entries, at most :data:`EXACT_DENSE_ENTRIES` of them dense), from one dense copy
    and, when ``m`` has no more rows than columns, one eigen-decomposition for both ``λ_k``
    and the modes; None where any of the three takes another path (then call them).

    The same numbers as the three calls: each gets the same dense matrix (``m.toarray()``,
    its Gram matrix as :func:`_gram` forms it) and the same LAPACK routine, and the
    components are :func:`_incidence_structure`'s, read from the dense matrix
    (:func:`_dense_incidence_structure`); only the repeated conversions go.
    """
    if not sp.issparse(m):
        return None
    a = sp.csc_matrix(m, dtype=float)  # _as_matrix
    na, ne = a.shape
    if na == 0 or ne == 0 or na * ne > EXACT_DENSE_ENTRIES or na > DENSE_MAX:
        return None  # (na ne <= 2**16: min(na, ne) <= 256 < DENSE_MAX, the dense paths)
    if a.count_nonzero() == 0:
        return None  # lambda_k raises
    data = a.data
    if not (np.all(data == np.rint(data)) and float(np.max(np.abs(data))) <= 2.0**16):
        return None
    dense = a.toarray()
    structure = _dense_incidence_structure(dense)
    if structure is None:
        return None
    _, grounded = structure
    n_floating = int(np.count_nonzero(~grounded))
    rows = dense @ dense.T  # _gram(a, True): exact integer sums, then +0.0 as there
    rows += 0.0
    ev_rows = np.linalg.eigvalsh(rows)
    if na <= ne:
        lam = float(ev_rows[n_floating])
    else:
        cols = dense.T @ dense
        cols += 0.0
        lam = float(np.linalg.eigvalsh(cols)[ne - (na - n_floating)])
    norm = float(np.linalg.norm(dense, 2))
    top = ev_rows[-1] if ev_rows.size else 0.0
    modes = ev_rows[ev_rows > 1e-9 * max(top, np.finfo(float).tiny)]
    return lam, norm, modes


def _dense_incidence_structure(d: np.ndarray) -> tuple[np.ndarray, np.ndarray] | None:
    """:func:`_incidence_structure` of the sparse matrix whose dense form is ``d`` (Na, m):
    the same tests on the nonzero entries (stored zeros do not count there either), each
    column's entries in row order, the same components (:func:`edge_components`)."""
    na = d.shape[0]
    nz = d != 0
    nnz = nz.sum(axis=0)
    if np.any(nnz > 2):
        return None
    two = np.flatnonzero(nnz == 2)
    one = np.flatnonzero(nnz == 1)
    sub = nz[:, two]
    r0 = np.argmax(sub, axis=0)  # first nonzero row of each two-entry column
    r1 = na - 1 - np.argmax(sub[::-1], axis=0)  # and the last
    v0, v1 = d[r0, two], d[r1, two]
    if not np.allclose(v0, -v1, rtol=1e-12, atol=0.0):
        return None
    if na <= SMALL_COMPONENTS_NODES and two.size <= SMALL_COMPONENTS_EDGES:
        ncomp, labels = edge_components(na, r0.tolist(), r1.tolist())
    else:
        adj = sp.coo_matrix((np.ones(two.size), (r0, r1)), shape=(na, na))
        ncomp, labels = _cc(adj, directed=False)
    grounded = np.zeros(ncomp, dtype=bool)
    grounded[labels[np.argmax(nz[:, one], axis=0)]] = True
    return labels, grounded


def positive_modes(m: np.ndarray | sp.spmatrix, *, dense_max: int = DENSE_MAX) -> np.ndarray | None:
    """Positive eigenvalues of ``M M^T`` (dense, ``M`` with at most ``dense_max`` rows; None
    above: the per-mode option is skipped for large swarms)."""
    a = sp.csr_matrix(_as_matrix(m))
    if a.shape[0] > dense_max or a.shape[1] == 0:
        return None
    ev = np.linalg.eigvalsh(_gram(a, True))
    top = ev[-1] if ev.size else 0.0
    return ev[ev > 1e-9 * max(top, np.finfo(float).tiny)]


def euler_iss_bound(h, e0: float, w_bar: float, lam: float, lam_max: float, gain: float = 1.0):
    """ISS bound after each of the steps ``h`` (s) of the explicit-Euler / sampled-data loop.

    For uniform steps with ``k h λ_max <= 1`` it is the closed form
    ``(1 - k h λ)^n e_0 + w̄/(kλ) (1 - (1 - k h λ)^n)`` per mode, the worst mode being
    ``λ = λ_k``; in general see :class:`DiscreteBound`.  Tends to :func:`iss_bound` as
    ``h -> 0`` (from above: ``1 - x <= e^{-x}`` makes the forcing term larger).

    Parameters
    ----------
    h : float or (n,) array — step sizes (s)
    e0 : m — ``||e(t_k^+)||``;  w_bar : m/s — bound on the step-mean ``||w||``
    lam, lam_max, gain : see :func:`euler_contraction`

    Returns
    -------
    (n,) float, metres — the bound after steps ``1 .. n``
    """
    hs = np.atleast_1d(_nonneg("h", h)).ravel()
    rho = np.atleast_1d(euler_contraction(hs, lam, lam_max, gain))
    e = float(_nonneg("e0", e0))
    w = float(_nonneg("w_bar", w_bar))
    out = np.empty(hs.size)
    for i in range(hs.size):
        e = rho[i] * e + hs[i] * w
        out[i] = e
    return out


def _phi1(x: np.ndarray) -> np.ndarray:
    """``(1 - e^{-x}) / x`` with the limit 1 at 0."""
    small = x < 1e-8
    xs = np.where(small, 1.0, x)
    return np.where(small, 1.0 - x / 2.0, -np.expm1(-xs) / xs)


def _phi2(x: np.ndarray) -> np.ndarray:
    """``(x - 1 + e^{-x}) / x^2`` with the limit 1/2 at 0."""
    small = x < 1e-3
    xs = np.where(small, 1.0, x)
    series = 0.5 - x / 6.0 + x * x / 24.0 - x**3 / 120.0
    return np.where(small, series, (xs + np.expm1(-xs)) / (xs * xs))


def iss_bound_integral(
    t, w_norm, e0: float, lam: float, gain: float = 1.0, hold: str = "linear"
) -> np.ndarray:
    """Convolution ISS bound ``e^{-kλ(t-t0)}||e(t0^+)|| + ∫_{t0}^t e^{-kλ(t-s)}||w(s)|| ds``.

    Eq. ISS_bound, evaluated cumulatively on the sample grid (``t0 = t[0]``) by the stable
    recursion ``I_{i+1} = e^{-kλh_i} I_i + (integral over one step)``, integrated *exactly*
    for the interpolant of ``||w||`` chosen by ``hold``:

    * ``"linear"``: piecewise-linear ``||w||`` between samples (the trapezoid rule with the
      exponential weight integrated exactly; second order for smooth ``||w||``);
    * ``"zoh"``: ``||w(s)|| = w_norm[i]`` on ``[t_i, t_{i+1})`` (exact for a sampled,
      piecewise-constant disturbance).

    Parameters
    ----------
    t : (n,) float, seconds, strictly increasing
    w_norm : (n,) float, m/s — samples of ``||w(t)||``
    e0 : float, metres — ``||e(t0^+)||``
    lam, gain : see :func:`iss_bound`

    Returns
    -------
    (n,) float, metres
    """
    r = float(_rate(lam, gain))
    t = _finite("t", t).ravel()
    w = _nonneg("w_norm", w_norm).ravel()
    e0 = float(_nonneg("e0", e0))
    if t.shape != w.shape or t.size == 0:
        raise ValueError("t and w_norm must be 1-D arrays of the same nonzero length")
    h = np.diff(t)
    if np.any(h <= 0):
        raise ValueError("t must be strictly increasing")
    x = r * h
    alpha = np.exp(-x)
    if hold == "zoh":
        inc = w[:-1] * h * _phi1(x)
    elif hold == "linear":
        # ∫_0^h e^{-r(h-s)} (w_i + (w_{i+1} - w_i) s/h) ds
        c0 = h * _phi1(x)
        c1 = h * _phi2(x)
        inc = w[:-1] * c0 + (w[1:] - w[:-1]) * c1
    else:
        raise ValueError(f"hold must be 'linear' or 'zoh', got {hold!r}")
    out = np.empty_like(t)
    acc = 0.0
    out[0] = 0.0
    for i in range(h.size):
        acc = alpha[i] * acc + inc[i]
        out[i + 1] = acc
    return np.exp(-r * (t - t[0])) * e0 + out


def w_bar_from_disturbance(
    e: RadiusGraph | np.ndarray | sp.spmatrix, d_bar: float, *, actuated: bool = False
) -> float:
    """Bound ``w̄ = ||M^T ⊗ I_d||_2 · bound`` on ``||w(t)||`` (Corollary LLM_accuracy), m/s.

    * Corollary form: ``M = E`` (full incidence) and ``d_bar = d̄ = d̄_a + v̄_b`` bounding the
      stacked ``||[d_a; v_b]||`` (w = -(E^T ⊗ I_d) d under A1).
    * Node-input form (eq. w_simplified): ``M = E_a`` and ``d_bar = ν̄ = v̄_r + d̄_a``
      bounding ``||ṗ^r_a - d_a||``.  For a :class:`RadiusGraph` pass ``actuated=True`` to use
      ``E_a``.  Tighter when targets are (nearly) still; when the references follow moving
      targets ``ν`` contains ``ṗ^r_a`` for every drone and the corollary form is usually
      smaller.  Both are valid; take the minimum.

    ``||M||_2 = sqrt(λ_max(M M^T))`` is computed by :func:`spectral_norm`.
    """
    d_bar = float(_nonneg("d_bar", d_bar))
    if isinstance(e, RadiusGraph):
        e = drone_incidence(e) if actuated else incidence_matrix(e)
    return spectral_norm(e) * d_bar


# --------------------------------------------------------------------------------------------
# checking period (Corollary LLM_accuracy, Remark feasibility)
# --------------------------------------------------------------------------------------------


def eta_max(delta_z, delta_t, eps_z, lam, w_bar, gain: float = 1.0):
    """Admissible post-check error ``η_max = e^{kλΔt}(δ_z - ε_z) - w̄/(kλ)(e^{kλΔt} - 1)``.

    Corollary LLM_accuracy: ``||e(t_k^+)|| <= η_max`` guarantees
    ``||z(t_{k+1}^-) - z*(t_{k+1}^-)|| <= δ_z``.  A *negative* value means the tolerance is
    infeasible for this period (Remark feasibility); it is returned as is.

    Parameters
    ----------
    delta_z : m — edge tolerance ``δ_z`` (> 0)
    delta_t : s — checking period ``Δt`` (>= 0)
    eps_z : m — LLM grounding error ``ε_z`` (>= 0)
    lam, gain : see :func:`iss_bound`
    w_bar : m/s — input level ``w̄``

    Returns
    -------
    float or array, metres (broadcast over the inputs)
    """
    r = _rate(lam, gain)
    dz = _positive("delta_z", delta_z)
    dt = _nonneg("delta_t", delta_t)
    ez = _nonneg("eps_z", eps_z)
    w = _nonneg("w_bar", w_bar)
    # Where e^{x} overflows, e^{x}(δ - ε) - w̄/r (e^{x} - 1) is inf - inf (or 0 * inf) = NaN;
    # it equals e^{x} A + w̄/r with A = δ - ε - w̄/r, whose limit is ±inf by the sign of A
    # (exactly w̄/r for A = 0).  The first form is kept elsewhere: exact at Δt = 0.
    ss = w / r
    a = dz - ez - ss
    x = r * dt
    with np.errstate(over="ignore", invalid="ignore"):
        val = np.exp(x) * (dz - ez) - ss * np.expm1(x)
    limit = np.where(a > 0, np.inf, np.where(a < 0, -np.inf, ss))
    return _scalar_or_array(np.where(np.isfinite(val), val, limit))


def is_feasible(delta_z, delta_t, eps_z, lam, w_bar, gain: float = 1.0):
    """Remark feasibility: ``ε_z + w̄/(kλ)(1 - e^{-kλΔt}) <= δ_z`` (same units as eta_max).

    Equivalent to ``eta_max(...) >= 0``; returns bool (or a bool array when broadcasting).
    """
    r = _rate(lam, gain)
    dz = _positive("delta_z", delta_z)
    dt = _nonneg("delta_t", delta_t)
    ez = _nonneg("eps_z", eps_z)
    w = _nonneg("w_bar", w_bar)
    ok = ez + (w / r) * (-np.expm1(-r * dt)) <= dz
    return bool(ok) if np.ndim(ok) == 0 else ok


def max_checking_period(
    delta_z: float, eps_z: float, lam: float, w_bar: float, eta: float, gain: float = 1.0
) -> float:
    """Largest period ``Δt`` (s) with ``eta_max(δ_z, Δt, ε_z, λ, w̄) >= η`` (closed form).

    With ``r = kλ`` and ``A = δ_z - ε_z - w̄/r``, ``eta_max(Δt) = A e^{rΔt} + w̄/r`` is
    monotone in ``Δt`` and equals ``δ_z - ε_z`` at ``Δt = 0``:

    * ``A >= 0`` (the steady-state level ``ε_z + w̄/r`` is within ``δ_z``): longer periods
      never hurt, returns ``inf`` whenever some period works (``η <= w̄/r`` when ``A = 0``);
    * ``A < 0`` and ``η <= δ_z - ε_z``: returns ``ln((w̄/r - η)/(w̄/r - δ_z + ε_z)) / r``;
    * otherwise no ``Δt >= 0`` works and :class:`ValueError` is raised.

    ``eta`` is the post-check error level ``||e(t_k^+)||`` in metres (>= 0).
    """
    r = float(_rate(lam, gain))
    dz = float(_positive("delta_z", delta_z))
    ez = float(_nonneg("eps_z", eps_z))
    w = float(_nonneg("w_bar", w_bar))
    eta = float(_nonneg("eta", eta))
    ss = w / r
    a = dz - ez - ss
    if a > 0:
        return np.inf
    if a == 0:
        if eta <= ss:
            return np.inf
    elif eta <= dz - ez:
        return max(0.0, float(np.log((ss - eta) / (ss - dz + ez)) / r))
    raise ValueError(
        f"infeasible: no checking period reaches ||e(t_k^+)|| = {eta:g} m with δ_z = {dz:g} m, "
        f"ε_z = {ez:g} m, w̄/(kλ) = {ss:g} m (need η <= δ_z - ε_z = {dz - ez:g} m)"
    )


def discrete_max_checking_period(
    delta_z: float,
    eps_z: float,
    lam: float,
    lam_max: float,
    w_bar: float,
    eta: float,
    step: float,
    gain: float = 1.0,
    *,
    horizon: float = 3600.0,
) -> float:
    """Largest period ``Δt = n h`` (s, whole steps) for which the *discrete* bound of
    :class:`DiscreteBound` keeps ``||z(t_{k+1}^-) - z*|| <= δ_z`` from ``||e(t_k^+)|| = η``.

    The Corollary for the loop actually simulated (steps of ``h = step`` s, see
    :func:`euler_contraction`): need ``ρ^n η + S_n w̄ + ε_z <= δ_z`` with
    ``S_n = h (1 - ρ^n)/(1 - ρ)``.  For ``ρ < 1`` this is :func:`max_checking_period` with the
    rate ``-ln ρ / h`` and the steady level ``w̄ h / (1 - ρ)`` (``= w̄/(kλ)`` when
    ``ρ = 1 - k h λ``), rounded down to whole steps; for ``ρ >= 1`` (an unstable step) the
    steps are counted.  Returns ``inf`` when every period works (capped by nothing) and
    raises :class:`ValueError` when not even one step does (or ``η > δ_z - ε_z``).
    ``horizon`` (s) caps the count for ``ρ >= 1``.
    """
    h = float(_positive("step", step))
    dz = float(_positive("delta_z", delta_z))
    ez = float(_nonneg("eps_z", eps_z))
    w = float(_nonneg("w_bar", w_bar))
    eta = float(_nonneg("eta", eta))
    rho = float(euler_contraction(h, lam, lam_max, gain))
    room = dz - ez
    if eta > room:
        raise ValueError(
            f"infeasible: ||e(t_k^+)|| = {eta:g} m exceeds δ_z - ε_z = {room:g} m "
            f"(δ_z = {dz:g} m, ε_z = {ez:g} m)"
        )
    if rho < 1.0:
        level = w * h / (1.0 - rho)
        if room >= level:
            return np.inf
        if rho == 0.0:  # dead-beat step: the bound is w̄ h after every step
            if w * h <= room:
                return np.inf
            raise ValueError(f"infeasible: one step of {h:g} s already adds {w * h:g} m")
        n = np.log((level - eta) / (level - room)) / -np.log(rho)
        n = int(np.floor(n + 1e-9))
    else:
        n, e, limit = 0, eta, int(horizon / h)
        while n < limit:
            e = rho * e + h * w
            if e > room:
                break
            n += 1
    if n < 1:
        raise ValueError(
            f"infeasible: one step of {h:g} s from ||e|| = {eta:g} m already exceeds "
            f"δ_z - ε_z = {room:g} m (ρ = {rho:.4g}, w̄ = {w:g} m/s)"
        )
    return n * h


# --------------------------------------------------------------------------------------------
# horizon-wide bounds (appendix: eta_recursion_edge ... asymptotic_bound_relative)
# --------------------------------------------------------------------------------------------


def eta_infinity(lam: float, delta_t: float, w_bar: float, j_bar: float, gain: float = 1.0):
    """Fixed point ``η_∞ = w̄/(kλ) + J̄/(1 - e^{-kλΔt})`` of eq. eta_recursion_edge, metres."""
    r = _rate(lam, gain)
    dt = _positive("delta_t", delta_t)
    w = _nonneg("w_bar", w_bar)
    j = _nonneg("j_bar", j_bar)
    return _scalar_or_array(w / r + j / (-np.expm1(-r * dt)))


def eta_sequence_bound(k, eta0, lam, delta_t, w_bar, j_bar, gain: float = 1.0):
    """Closed form ``η_k <= α^k η_0 + (1 - α^k)(w̄/(kλ) + J̄/(1 - α))``, ``α = e^{-kλΔt}``.

    Eq. eta_closed_form_edge: the exact solution of the recursion eq. eta_recursion_edge
    taken with equality.  ``k`` (int >= 0, vectorised) counts checks, ``eta0`` (m) is
    ``||e(t_0^+)||``, ``delta_t`` (s) > 0, ``j_bar`` (m) bounds ``||Δz^r_k||``.  Returns metres.
    """
    k = _int_array("k", k, 0)
    r = _rate(lam, gain)
    dt = _positive("delta_t", delta_t)
    e0 = _nonneg("eta0", eta0)
    inf = eta_infinity(lam, delta_t, w_bar, j_bar, gain)
    ak = np.exp(-r * dt * k)
    return _scalar_or_array(ak * e0 + (1.0 - ak) * inf)


def _chain(a, b) -> tuple[np.ndarray, np.ndarray]:
    return _prob("a", a), _prob("b", b)


def stationary_wrong_probability(a, b):
    """``π_W = a / (a + b)`` of the chain ``p_{k+1} = a + (1 - a - b) p_k``.

    ``a = P(C→W)``, ``b = P(W→C)``; requires ``a + b > 0``.  ``p_k → π_W`` iff
    ``|1 - a - b| < 1``; the Cesàro mean converges to ``π_W`` whenever ``a + b > 0``.
    """
    a, b = _chain(a, b)
    if np.any(a + b <= 0):
        raise ValueError("a + b must be > 0 for a unique stationary distribution")
    return _scalar_or_array(a / (a + b))


def wrong_probability(k, p0, a, b):
    """``p_k = π_W + (p_0 - π_W)(1 - a - b)^k`` (two-state chain, appendix; vectorised in k).

    ``p_k = P(S_k = W)``; for ``a = b = 0`` the chain is frozen and ``p_k = p_0``.
    """
    k = _int_array("k", k, 0)
    p0 = _prob("p0", p0)
    a, b = _chain(a, b)
    s = a + b
    pi = np.where(s > 0, a / np.where(s > 0, s, 1.0), p0)
    out = pi + (p0 - pi) * (1.0 - s) ** k
    return _scalar_or_array(np.clip(out, 0.0, 1.0))


def mean_wrong_probability(K, p0, a, b):
    """``(1/K) Σ_{k<K} p_k = π_W + (p_0 - π_W)(1 - (1 - a - b)^K)/(K(a + b))`` (K >= 1)."""
    kk = _int_array("K", K, 1)
    p0 = _prob("p0", p0)
    a, b = _chain(a, b)
    s = a + b
    pos = s > 0
    ss = np.where(pos, s, 1.0)
    pi = np.where(pos, a / ss, p0)
    # 1 - (1 - s)^K, accurate for small s via expm1/log1p (1 - s in [-1, 1]).
    base = np.clip(1.0 - ss, -1.0, 1.0)
    small = ss < 1.0
    one_minus_pow = np.where(
        small,
        -np.expm1(kk * np.log1p(-np.where(small, ss, 0.0))),
        1.0 - base**kk,
    )
    frac = np.where(pos, one_minus_pow / (kk * ss), 1.0)
    return _scalar_or_array(np.clip(pi + (p0 - pi) * frac, 0.0, 1.0))


@dataclass(frozen=True)
class HorizonBound:
    """Terms of eq. finite_horizon_bound_relative / asymptotic_bound_relative (metres).

    Attributes
    ----------
    tracking : float
        ``w̄/(kλ) + J̄/(kλΔt)`` — tracking to the LLM (enforced) reference.
    specification : float
        ``ε_C + (ε_W - ε_C) (1/K) Σ p_k`` (``π_W`` in the long run) — LLM specification gap.
    transient : float
        ``max(0, η_0 - η_∞) / (K kλ Δt)`` (0 in the long run).
    total : float
        Sum of the three: a bound on ``(1/T_f) ∫_0^{T_f} E||z(t) - z*(t)|| dt``.
    """

    tracking: float
    specification: float
    transient: float
    total: float


def _spec_gaps(eps_c, eps_w) -> tuple[float, float]:
    ec = float(_nonneg("eps_c", eps_c))
    ew = float(_nonneg("eps_w", eps_w))
    if ec > ew:
        raise ValueError(f"assumption B3 needs eps_c <= eps_w, got {ec} > {ew}")
    return ec, ew


def horizon_bound(
    K: int,
    delta_t: float,
    lam: float,
    w_bar: float,
    j_bar: float,
    eps_c: float,
    eps_w: float,
    p0: float,
    a: float,
    b: float,
    eta0: float,
    gain: float = 1.0,
) -> HorizonBound:
    """Finite-horizon bound on the average expected ground-truth error (eq.
    finite_horizon_bound_relative), horizon ``T_f = K Δt``.

    Parameters
    ----------
    K : int >= 1 — number of checking intervals
    delta_t : s > 0 — checking period
    lam, gain : see :func:`iss_bound`
    w_bar : m/s — ``sup ||w||``;  j_bar : m — ``sup_k ||Δz^r_k||``
    eps_c, eps_w : m — specification gaps in the correct / wrong state, ``eps_c <= eps_w``
    p0, a, b : chain ``P(S_0 = W)``, ``P(C→W)``, ``P(W→C)``
    eta0 : m — ``||e(t_0^+)||``
    """
    K = int(_int_array("K", K, 1))
    r = float(_rate(lam, gain))
    dt = float(_positive("delta_t", delta_t))
    w = float(_nonneg("w_bar", w_bar))
    j = float(_nonneg("j_bar", j_bar))
    e0 = float(_nonneg("eta0", eta0))
    ec, ew = _spec_gaps(eps_c, eps_w)
    tracking = w / r + j / (r * dt)
    spec = ec + (ew - ec) * float(mean_wrong_probability(K, p0, a, b))
    inf = float(eta_infinity(lam, dt, w, j, gain))
    transient = max(0.0, e0 - inf) / (K * r * dt)
    return HorizonBound(tracking, spec, transient, tracking + spec + transient)


def long_run_bound(
    delta_t: float,
    lam: float,
    w_bar: float,
    j_bar: float,
    eps_c: float,
    eps_w: float,
    a: float,
    b: float,
    gain: float = 1.0,
) -> HorizonBound:
    """Long-run average bound ``w̄/(kλ) + J̄/(kλΔt) + ε_C + π_W(ε_W - ε_C)`` (eq.
    asymptotic_bound_relative); ``transient`` is 0.  Requires ``a + b > 0``.
    """
    r = float(_rate(lam, gain))
    dt = float(_positive("delta_t", delta_t))
    w = float(_nonneg("w_bar", w_bar))
    j = float(_nonneg("j_bar", j_bar))
    ec, ew = _spec_gaps(eps_c, eps_w)
    tracking = w / r + j / (r * dt)
    spec = ec + (ew - ec) * float(stationary_wrong_probability(a, b))
    return HorizonBound(tracking, spec, 0.0, tracking + spec)

"""Live check of the paper's guarantees during a run.

At every supervision time ``t_k`` the monitor computes, on the current radius graph, ``λ_k``
and ``λ_max``, the post-check edge error ``||e(t_k^+)||``, the input bound ``w̄`` and the
predicted error at ``t_{k+1}^-``, plus the checking-period guideline of the Corollary.  At the
next check it measures ``||e(t_{k+1}^-)||`` in the same edge coordinates and records whether the
prediction held.

Which bound is judged
---------------------
The world is a discrete loop: explicit-Euler sub-steps of eq. 5 (``integrator = "substep"``)
or a controller sampled at ``control_rate`` with a zero-order hold, both of which map the edge
error by ``I - k h L^a_e`` per (sub-)step ``h``.  The judged bound is the one *exact* for that
loop, :class:`~uavgent.theory.bounds.DiscreteBound` folded over the sizes the world reports
(:attr:`uavgent.inner.world.StepInfo.substep_sizes`, fed through :meth:`BoundMonitor.add_step`).
Theorem 1's continuous-time bound (:func:`~uavgent.theory.bounds.iss_bound`) is its
``h -> 0`` limit; it is recorded beside it (``continuous_bound_m``) and its violations are
counted separately (``continuous_violations``) for comparison — it is *not* a valid bound for
the simulated loop (the forcing term of Euler is larger by up to ``kh / (1 - e^{-kh})``).

Intervals where the theorem's assumptions are broken are counted but not judged: the graph
changed at any sub-step inside the interval (signatures reported by the world), the references
were changed between checks, a drone's input hit its speed limit, a drone of the graph was
frozen, or a drone of the graph had its position clamped.

The separation safety filter (:mod:`uavgent.inner.safety`) changes the eq. 5 input by a
correction ``c(t)``; it enters the error dynamics exactly like the disturbance ``d_a``, so the
interval's bound is judged with ``ν̄ + sup ||c||`` (the largest stacked correction measured
in the interval) and every closing record says so.
"""

from __future__ import annotations

import math
from collections import OrderedDict
from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np

from uavgent.inner.graph import RadiusGraph, incidence_matrix
from uavgent.theory import bounds as theory

__all__ = ["BoundMonitor", "IntervalPrediction", "node_arrays"]

_REL, _ABS = 1e-9, 1e-9
"""Float slack of a judged bound (relative, metres)."""

_CACHED_GRAPHS = 16
"""Edge sets whose matrices and spectra the monitor keeps (:meth:`BoundMonitor._matrices`)."""


def _finite(x: float, digits: int) -> float | None:
    """``x`` rounded, or None where it is not finite (records stay strict JSON)."""
    return round(float(x), digits) if math.isfinite(x) else None


@lru_cache(maxsize=64)
def _uniform_bound(n: int, h: float, lam: float, lam_max: float, gain: float):
    """``DiscreteBound().then(np.full(n, h), lam, lam_max, gain)``: the prediction of an
    interval of ``n`` equal steps (a formation keeps its graph, hence ``λ_k`` and the
    period, over many checks; the bound is immutable and a function of these numbers)."""
    return theory.DiscreteBound().then(np.full(n, h), lam, lam_max, gain)


def node_arrays(
    graph: RadiusGraph,
    drone_positions: np.ndarray,
    target_positions: np.ndarray,
    drone_refs: np.ndarray,
) -> tuple[np.ndarray, np.ndarray]:
    """Node positions and references ``(N, d)`` of ``graph``'s incidence rows (metres).

    Rows: drones, targets, one virtual anchor per GPS-anchored drone placed at its reference
    (so its edge error is the drone's own reference error).  Targets and anchors are their own
    references (``p^r_b = p_b``).
    """
    gps = np.asarray(graph.anchored, dtype=bool)
    p = np.asarray(drone_positions, dtype=float)
    q = np.asarray(target_positions, dtype=float).reshape(-1, p.shape[1])
    pr = np.asarray(drone_refs, dtype=float)
    nodes = np.vstack([p, q, pr[gps]])
    refs = np.vstack([pr, q, pr[gps]])
    return nodes, refs


@dataclass(frozen=True)
class IntervalPrediction:
    """What is known at ``t_k`` about the interval that starts there (metres, seconds).

    Attributes
    ----------
    lam, lam_max : float
        ``λ_k`` and ``λ_max`` of ``L^a_e`` on the graph at ``t_k`` (dimensionless).
    e_plus : float
        ``||e(t_k^+)||`` (m).
    w_bar : float
        Input bound ``||E_a|| ν̄`` (m/s), safety filter not included.
    w_per_nu : float
        ``||E_a||`` (dimensionless): ``w̄`` per m/s of node input.
    n_edges : int
        Edges of the graph (sensed and virtual anchors).
    """

    lam: float
    lam_max: float
    e_plus: float
    w_bar: float
    w_per_nu: float
    n_edges: int


def _edge_error(
    inc, ends: np.ndarray, nodes: np.ndarray, node_refs: np.ndarray, n_drones: int
) -> np.ndarray:
    """:func:`uavgent.theory.bounds.edge_error` of the incidence ``inc`` whose column ``k``
    joins ``ends[k] = (i, j)``, ``i < j`` (``+1`` at ``i``, ``-1`` at ``j``): row ``k`` is
    ``d_i - d_j``, which is what the sparse product adds up (``0 + d_i - d_j``; the same
    numbers up to the sign of a zero), without building ``E^T``."""
    n = inc.shape[0]
    p = theory._points("p", nodes, n)
    diff = theory._points("p_ref", node_refs, n) - p
    if p.shape != diff.shape:
        raise ValueError(f"p {p.shape} and p_ref {diff.shape} differ in shape")
    diff[int(n_drones) :] = 0.0
    return diff[ends[:, 0]] - diff[ends[:, 1]]


@dataclass
class _Interval:
    t: float
    edges: frozenset
    incidence: object
    ends: np.ndarray  # (m, 2) int: the incidence's columns (RadiusGraph.all_edges)
    ref_version: int
    pred: IntervalPrediction
    discrete: theory.DiscreteBound = field(default_factory=theory.DiscreteBound)
    signature: int | None = None
    graph_changed: bool = False
    correction: float = 0.0
    saturated: bool = False
    clamped: bool = False
    frozen: bool = False
    modal: theory.ModalForcing | None = None
    pending: list = field(default_factory=list)  # (sizes, continues) not yet folded

    def flush(self, gain: float) -> None:
        """Fold the steps given since the last flush into the bounds (the same arithmetic
        as folding each at once: :meth:`DiscreteBound.fold`, :meth:`ModalForcing.add_many`)."""
        if self.pending:
            p = self.pred
            self.discrete = self.discrete.fold(self.pending, p.lam, p.lam_max, gain)
            if self.modal is not None:
                self.modal.add_many(self.pending)
            self.pending = []


@dataclass
class BoundMonitor:
    """Per-interval ISS bound check (metres, seconds).

    Parameters
    ----------
    gain : float
        Controller gain ``k`` (1/s).
    check_period : float
        ``Δt`` (s) used for the guideline when :meth:`open` is given no period.
    nu_bar : float
        Bound on the stacked node input ``||ṗ^r_a - d_a||`` (m/s).
    tolerance : float
        Edge tolerance ``δ_z`` per edge for the checking-period guideline (m), used when
        :meth:`open` is given no ``delta_z``.
    step : float
        Step size (s) the prediction made at :meth:`open` assumes (the world's sub-step or
        control period); the judged bound uses the sizes actually taken.
    normalised : bool
        The drones fly the degree-normalised law: rates from ``D^{-1/2} E_a``
        (:func:`uavgent.theory.bounds.law_incidence`).
    """

    gain: float
    check_period: float
    nu_bar: float
    tolerance: float
    step: float = 0.0
    normalised: bool = False
    _open: _Interval | None = None
    judged: int = 0
    violations: int = 0
    continuous_violations: int = 0
    skipped: int = 0
    worst_ratio: float = 0.0
    worst_continuous_ratio: float = 0.0
    ratios: list = field(default_factory=list)
    lambdas: list = field(default_factory=list)
    history: list = field(default_factory=list)
    last: dict = field(default_factory=dict)
    jumps: list = field(default_factory=list)
    per_mode_ratios: list = field(default_factory=list)
    per_mode_violations: int = 0
    w_bars: list = field(default_factory=list)
    eps_zs: list = field(default_factory=list)
    e_pluses: list = field(default_factory=list)
    last_jump: float = 0.0
    _closed: tuple | None = None
    _cache: OrderedDict | None = field(default=None, repr=False, compare=False)

    # -- the open interval ---------------------------------------------------------------
    @property
    def is_open(self) -> bool:
        """Whether an interval is being monitored."""
        return self._open is not None

    def add_correction(self, norm: float) -> None:
        """Record a stacked safety-filter correction ``||c||`` (m/s) in the open interval."""
        if self._open is not None and norm > self._open.correction:
            self._open.correction = float(norm)

    def add_step(self, info) -> None:
        """Fold one world step into the open interval.

        ``info`` is the world's :class:`~uavgent.inner.world.StepInfo`: its sub-step sizes
        advance the discrete bound; its graph signatures, speed-limit, clamp, frozen-drone
        and safety-correction counts mark the assumptions of the interval.
        """
        iv = self._open
        if iv is None:
            return
        sizes = info.substep_sizes
        if sizes:  # folded when the bound is next needed (_Interval.flush)
            iv.pending.append(
                (tuple(map(float, sizes)), bool(getattr(info, "continues_hold", False)))
            )
        sig = info.graph_signature
        if iv.signature is None:
            iv.signature = sig
        iv.graph_changed |= bool(info.graph_changed) or sig != iv.signature
        iv.saturated |= info.saturated > 0
        iv.clamped |= info.clamped > 0
        iv.frozen |= info.frozen_linked > 0
        norm = info.correction_norm
        if norm > iv.correction:  # add_correction, inline (once per step)
            iv.correction = float(norm)

    def w_bar_now(self) -> float:
        """Input bound of the open interval (m/s), the safety filter's correction included."""
        iv = self._open
        if iv is None:
            raise ValueError("no interval is open")
        if iv.correction > 0:
            return iv.pred.w_per_nu * (self.nu_bar + iv.correction)
        return iv.pred.w_bar

    def bound_now(self) -> float:
        """The judged (discrete) bound on ``||e||`` after the steps folded so far (m)."""
        iv = self._open
        if iv is None:
            raise ValueError("no interval is open")
        iv.flush(self.gain)
        p = iv.pred
        return iv.discrete.bound(p.e_plus, self.w_bar_now(), p.lam, p.lam_max, self.gain)

    def per_mode_bound_now(self) -> float | None:
        """The per-mode option's bound after the steps folded so far (m); None where it is
        not computed (degree-normalised law, more than ``DENSE_MAX`` drones)."""
        iv = self._open
        if iv is None:
            raise ValueError("no interval is open")
        return self._per_mode(iv)

    def _per_mode(self, iv: _Interval) -> float | None:
        if iv.modal is None:
            return None
        iv.flush(self.gain)
        p = iv.pred
        decay, _ = iv.discrete.gains(p.lam, p.lam_max, self.gain)
        return decay * p.e_plus + iv.modal.gain_s() * (self.nu_bar + iv.correction)

    def continuous_bound_now(self) -> float:
        """Theorem 1's bound after the time folded so far (m), for comparison."""
        iv = self._open
        if iv is None:
            raise ValueError("no interval is open")
        iv.flush(self.gain)
        p = iv.pred
        return float(
            theory.iss_bound(iv.discrete.elapsed, p.e_plus, self.w_bar_now(), p.lam, self.gain)
        )

    def error_now(self, nodes: np.ndarray, node_refs: np.ndarray, n_drones: int) -> float:
        """``||e||`` (m) now in the open interval's edge coordinates."""
        iv = self._open
        if iv is None:
            raise ValueError("no interval is open")
        return float(np.linalg.norm(_edge_error(iv.incidence, iv.ends, nodes, node_refs, n_drones)))

    @staticmethod
    def _edge_set(graph: RadiusGraph) -> frozenset:
        return frozenset(map(tuple, graph.all_edges().tolist()))

    @classmethod
    def _same_edge_set(cls, graph: RadiusGraph, iv: _Interval) -> bool:
        """``_edge_set(graph) == iv.edges``; the same edge rows in the same order (the usual
        case: the graph kept over the interval) answer without building the set."""
        e = graph.all_edges()
        if e.shape == iv.ends.shape and np.array_equal(e, iv.ends):
            return True
        return cls._edge_set(graph) == iv.edges

    def _matrices(self, graph: RadiusGraph) -> dict:
        """What the monitor derives from ``graph``'s edge set alone: ``E`` (``inc``),
        ``E_a`` (``ea``), the law's incidence (``law``), the edge set (``edges``), and, filled
        in when first asked, ``λ_k``, the spectral norms and the positive modes.  Kept for the
        last :data:`_CACHED_GRAPHS` edge sets: a formation flies the same graph over many
        checks, and these are functions of the edge set (the same numbers every time)."""
        key = (graph.n_drones, graph.n_targets, graph.all_edges().tobytes())
        cache = self._cache
        if cache is None:
            cache = self._cache = OrderedDict()
        entry = cache.get(key)
        if entry is not None:
            cache.move_to_end(key)
            return entry
        inc = incidence_matrix(graph)
        ea = inc.tocsr()[: graph.n_drones]  # uavgent.inner.graph.drone_incidence
        law = theory.law_incidence(graph, normalised=True) if self.normalised else ea
        ends = graph.all_edges()
        entry = {"inc": inc, "ea": ea, "law": law, "edges": self._edge_set(graph), "ends": ends}
        cache[key] = entry
        if len(cache) > _CACHED_GRAPHS:
            cache.popitem(last=False)
        return entry

    def _spectrum(self, graph: RadiusGraph) -> tuple[dict, float, float, float]:
        """``(matrices, λ_k, ||law||, ||E_a||)`` of ``graph`` (cached with its edge set)."""
        mx = self._matrices(graph)
        if "lam" not in mx and not self.normalised:
            # one dense copy and eigen-decomposition for λ_k, ||E_a|| and the modes (small
            # incidences; the same numbers as the three calls)
            small = theory.small_spectra(mx["law"])
            if small is not None:
                lam, norm, modes = small
                mx.update(lam=lam, norm_law=norm, norm_ea=norm, modes=modes)
        if "lam" not in mx:
            lam = theory.lambda_k(mx["law"])
            # lambda_max(law) = ||law||², w̄ per ν = ||E_a|| (w_bar_from_disturbance, actuated):
            # one spectral norm when the law is E_a itself
            norm_law = theory.spectral_norm(mx["law"])
            norm_ea = theory.spectral_norm(mx["ea"]) if self.normalised else norm_law
            mx.update(lam=lam, norm_law=norm_law, norm_ea=norm_ea)
        return mx, mx["lam"], mx["norm_law"], mx["norm_ea"]

    # -- judging -------------------------------------------------------------------------
    def close(
        self,
        graph: RadiusGraph,
        nodes: np.ndarray,
        node_refs: np.ndarray,
        ref_version: int,
        saturated: bool = False,
        clamped: bool = False,
    ) -> dict | None:
        """Measure ``||e(t_{k+1}^-)||`` against the prediction made at ``t_k``.

        ``saturated``: some drone's input hit its speed limit during the interval, outside
        the linear dynamics the theorem is about; ``clamped``: some drone of the graph had
        its position clamped (both are also taken from the steps given to :meth:`add_step`).
        """
        iv = self._open
        self._open = None
        if iv is None:
            return None
        iv.flush(self.gain)
        same_nodes = iv.incidence.shape[0] == np.shape(nodes)[0]
        e_vec = (
            _edge_error(iv.incidence, iv.ends, nodes, node_refs, graph.n_drones)
            if same_nodes
            else None
        )
        self._closed = None if e_vec is None else (iv.edges, e_vec)
        reasons = []
        if iv.ref_version != ref_version:
            reasons.append("references changed")
        if e_vec is None or iv.graph_changed or not self._same_edge_set(graph, iv):
            reasons.append("graph changed")
        if saturated or iv.saturated:
            reasons.append("speed limit active")
        if clamped or iv.clamped:
            reasons.append("positions clamped")
        if iv.frozen:
            reasons.append("frozen drone in the graph")
        if iv.discrete.steps == 0:
            reasons.append("no world step folded (add_step)")
        if reasons:
            self.skipped += 1
            return {"judged": False, "reason": ", ".join(reasons) + " in the interval"}
        p = iv.pred
        actual = float(np.linalg.norm(e_vec))
        w_bar = self._w_bar(iv)
        bound = iv.discrete.bound(p.e_plus, w_bar, p.lam, p.lam_max, self.gain)
        cont = float(theory.iss_bound(iv.discrete.elapsed, p.e_plus, w_bar, p.lam, self.gain))
        ratio = actual / bound if bound > 0 else (0.0 if actual == 0 else math.inf)
        cratio = actual / cont if cont > 0 else (0.0 if actual == 0 else math.inf)
        held = actual <= bound * (1 + _REL) + _ABS
        self.judged += 1
        self.violations += int(not held)
        self.continuous_violations += int(not actual <= cont * (1 + _REL) + _ABS)
        self.worst_ratio = max(self.worst_ratio, ratio)
        self.worst_continuous_ratio = max(self.worst_continuous_ratio, cratio)
        self.ratios.append(ratio)
        modal = self._per_mode(iv)
        if modal is not None:
            self.per_mode_ratios.append(actual / modal if modal > 0 else 0.0)
            self.per_mode_violations += int(not actual <= modal * (1 + _REL) + _ABS)
        self.history.append(
            {
                "t0": round(iv.t, 4),
                "t1": round(iv.t + iv.discrete.elapsed, 4),
                "e_plus_m": p.e_plus,
                "e_minus_m": actual,
                "bound_m": bound,
                "continuous_bound_m": cont,
            }
        )
        return {
            "judged": True,
            "e_minus_m": round(actual, 5),
            "bound_m": round(bound, 5),
            "bound": "discrete (exact for the simulated sub-steps / zero-order hold)",
            "continuous_bound_m": round(cont, 5),
            "per_mode_bound_m": None if modal is None else round(modal, 5),
            "held": held,
            "steps": iv.discrete.steps,
            "safety_correction_mps": round(iv.correction, 5),
            "disturbance": "d_a + safety-filter correction"
            if iv.correction > 0
            else "d_a (safety filter inactive)",
        }

    def _w_bar(self, iv: _Interval) -> float:
        if iv.correction > 0:  # the filter's correction is part of the disturbance
            return iv.pred.w_per_nu * (self.nu_bar + iv.correction)
        return iv.pred.w_bar

    def predict(
        self, graph: RadiusGraph, nodes: np.ndarray, node_refs: np.ndarray
    ) -> IntervalPrediction | None:
        """``λ_k``, ``λ_max``, ``||e^+||`` and ``w̄`` of the graph now (None: no edges)."""
        if graph.n_edges == 0:
            return None
        mx, lam, norm_law, norm_ea = self._spectrum(graph)
        inc = mx["inc"]
        lam_max = max(norm_law**2, lam)
        e_vec = _edge_error(inc, mx["ends"], nodes, node_refs, graph.n_drones)
        e_plus = float(np.linalg.norm(e_vec))
        w_per_nu = norm_ea * 1.0
        return IntervalPrediction(
            lam, lam_max, e_plus, w_per_nu * self.nu_bar, w_per_nu, int(inc.shape[1])
        )

    def open(
        self,
        t: float,
        graph: RadiusGraph,
        nodes: np.ndarray,
        node_refs: np.ndarray,
        ref_version: int,
        *,
        period: float | None = None,
        delta_z: float | None = None,
        eps_z: float = 0.0,
        step: float | None = None,
        prediction: IntervalPrediction | None = None,
    ) -> dict:
        """Prediction for ``[t_k, t_k + Δt)`` from the post-check state.

        ``period`` (s) is the checking period of this interval (default ``check_period``);
        ``delta_z`` and ``eps_z`` (m, stacked over the edges) the edge tolerance and the
        grounding error of the guideline (default ``tolerance · sqrt(m)`` and 0); ``step``
        (s) the (sub-)step the world will take on this graph (default ``self.step``), for the
        prediction only; ``prediction`` is :meth:`predict` of the same arguments when the
        caller has it already (it is not computed twice).
        """
        period = self.check_period if period is None else float(period)
        if step is not None:
            self.step = float(step)
        pred = self.predict(graph, nodes, node_refs) if prediction is None else prediction
        if pred is None:
            self._open = None
            self.last = {"lambda_k": None, "reason": "no edges"}
            return self.last
        mx = self._matrices(graph)
        inc = mx["inc"]
        lam, w_bar, e_plus = pred.lam, pred.w_bar, pred.e_plus
        if delta_z is None:
            delta_z = self.tolerance * math.sqrt(pred.n_edges)
        h = self.step if self.step > 0 else period
        n = max(1, round(period / h))
        expected = _uniform_bound(n, period / n, lam, pred.lam_max, self.gain)
        stable = self.gain * (period / n) * pred.lam_max < 2.0
        cont = float(theory.iss_bound(period, e_plus, w_bar, lam, self.gain))
        eta = float(theory.eta_max(delta_z, period, eps_z, lam, w_bar, self.gain))
        try:
            best = float(theory.max_checking_period(delta_z, eps_z, lam, w_bar, e_plus, self.gain))
        except ValueError:
            best = 0.0
        edges = mx["edges"]
        if "modes" not in mx and not self.normalised:
            mx["modes"] = theory.positive_modes(mx["law"])
        modes = None if self.normalised else mx["modes"]
        modes = None if modes is None else modes.copy()
        modal = None if modes is None or modes.size == 0 else theory.ModalForcing(modes, self.gain)
        self._open = _Interval(t, edges, inc, mx["ends"], ref_version, pred, modal=modal)
        self.last_jump = 0.0
        if self._closed is not None and self._closed[0] == edges:
            # same edge coordinates across t_k: ||Δz^r_k|| = ||e(t_k^+) - e(t_k^-)|| (eq. jump)
            e_now = _edge_error(inc, mx["ends"], nodes, node_refs, graph.n_drones)
            self.last_jump = float(np.linalg.norm(e_now - self._closed[1]))
            self.jumps.append(self.last_jump)
        self._closed = None
        self.w_bars.append(w_bar)
        self.eps_zs.append(float(eps_z))
        self.e_pluses.append(e_plus)
        self.lambdas.append(lam)
        self.last = {
            "lambda_k": round(lam, 6),
            "lambda_max": round(pred.lam_max, 6),
            "e_plus_m": round(e_plus, 5),
            "w_bar": round(w_bar, 5),
            "period_s": round(period, 4),
            "predicted_e_minus_m": _finite(
                expected.bound(e_plus, w_bar, lam, pred.lam_max, self.gain), 5
            ),
            "continuous_predicted_e_minus_m": round(cont, 5),
            "delta_z_m": round(delta_z, 4),
            "eps_z_m": round(eps_z, 4),
            "eta_max_m": _finite(eta, 5),
            "feasible": bool(theory.is_feasible(delta_z, period, eps_z, lam, w_bar, self.gain)),
            "max_checking_period_s": None if math.isinf(best) else round(best, 4),
            "stable_step": bool(stable),
            "largest_stable_gain": None
            if stable
            else round(2.0 / ((period / n) * pred.lam_max), 6),
        }
        return self.last

    def summary(self) -> dict:
        """Counts over the run: judged intervals, violations, worst and median ratios."""
        return {
            "bound": "discrete (exact for the simulated loop); continuous = Theorem 1",
            "intervals_judged": self.judged,
            "intervals_skipped": self.skipped,
            "bound_violations": self.violations,
            "worst_ratio": round(self.worst_ratio, 5),
            "median_ratio": round(float(np.median(self.ratios)), 5) if self.ratios else None,
            "per_mode": {
                "intervals": len(self.per_mode_ratios),
                "violations": self.per_mode_violations,
                "median_ratio": round(float(np.median(self.per_mode_ratios)), 5)
                if self.per_mode_ratios
                else None,
                "worst_ratio": round(max(self.per_mode_ratios, default=0.0), 5),
            },
            "continuous_violations": self.continuous_violations,
            "worst_continuous_ratio": round(self.worst_continuous_ratio, 5),
            "lambda_k_min": round(min(self.lambdas), 6) if self.lambdas else None,
            "lambda_k_last": round(self.lambdas[-1], 6) if self.lambdas else None,
            "last": self.last,
        }

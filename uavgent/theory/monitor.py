"""Live check of the paper's guarantees during a run.

At every supervision time ``t_k`` the monitor computes, on the current radius graph, ``λ_k``,
the post-check edge error ``||e(t_k^+)||``, the input bound ``w̄`` and the ISS prediction of
Theorem 1 for ``t_{k+1}^-``, plus the checking-period guideline of the Corollary.  At the next
check it measures ``||e(t_{k+1}^-)||`` in the same edge coordinates and records whether the
prediction held.  Intervals where the theorem's assumptions are broken (the graph changed,
the references were changed between checks) are counted but not judged.

The separation safety filter (:mod:`uavgent.inner.safety`) changes the eq. 5 input by a
correction ``c(t)``; it enters the error dynamics exactly like the disturbance ``d_a``, so the
interval's bound is judged with ``ν̄ + sup ||c||`` (the largest stacked correction measured
in the interval, :meth:`BoundMonitor.add_correction`) and every closing record says so.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from uavgent.inner.graph import RadiusGraph, incidence_matrix
from uavgent.theory import bounds as theory

__all__ = ["BoundMonitor"]


@dataclass
class _Interval:
    t: float
    edges: frozenset
    incidence: object
    bound: float
    ref_version: int
    e_plus: float = 0.0
    lam: float = 0.0
    w_per_nu: float = 0.0
    correction: float = 0.0


@dataclass
class BoundMonitor:
    """Per-interval ISS bound check (metres, seconds).

    Parameters
    ----------
    gain : float
        Controller gain ``k`` (1/s).
    check_period : float
        ``Δt`` (s).
    nu_bar : float
        Bound on the stacked node input ``||ṗ^r_a - d_a||`` (m/s).
    tolerance : float
        Edge tolerance ``δ_z`` per edge for the checking-period guideline (m).
    """

    gain: float
    check_period: float
    nu_bar: float
    tolerance: float
    _open: _Interval | None = None
    judged: int = 0
    violations: int = 0
    skipped: int = 0
    worst_ratio: float = 0.0
    lambdas: list = field(default_factory=list)
    last: dict = field(default_factory=dict)

    def add_correction(self, norm: float) -> None:
        """Record a stacked safety-filter correction ``||c||`` (m/s) in the open interval."""
        if self._open is not None and norm > self._open.correction:
            self._open.correction = float(norm)

    @staticmethod
    def _edge_set(graph: RadiusGraph) -> frozenset:
        return frozenset(map(tuple, graph.all_edges().tolist()))

    def close(
        self,
        graph: RadiusGraph,
        nodes: np.ndarray,
        node_refs: np.ndarray,
        ref_version: int,
        saturated: bool = False,
    ) -> dict | None:
        """Measure ``||e(t_{k+1}^-)||`` against the prediction made at ``t_k``.

        ``saturated``: some drone's input hit its speed limit during the interval, outside
        the linear dynamics the theorem is about.
        """
        iv = self._open
        self._open = None
        if iv is None:
            return None
        reasons = []
        if iv.ref_version != ref_version:
            reasons.append("references changed")
        if self._edge_set(graph) != iv.edges:
            reasons.append("graph changed")
        if saturated:
            reasons.append("speed limit active")
        if reasons:
            self.skipped += 1
            return {"judged": False, "reason": ", ".join(reasons) + " in the interval"}
        e = theory.edge_error(iv.incidence, nodes, node_refs, graph.n_drones)
        actual = float(np.linalg.norm(e))
        bound = iv.bound
        if iv.correction > 0:  # the filter's correction is part of the disturbance
            w_bar = iv.w_per_nu * (self.nu_bar + iv.correction)
            bound = float(theory.iss_bound(self.check_period, iv.e_plus, w_bar, iv.lam, self.gain))
        ratio = actual / bound if bound > 0 else (0.0 if actual == 0 else math.inf)
        self.judged += 1
        held = actual <= bound * (1 + 1e-6) + 1e-9
        self.violations += int(not held)
        self.worst_ratio = max(self.worst_ratio, ratio)
        return {
            "judged": True,
            "e_minus_m": round(actual, 5),
            "bound_m": round(bound, 5),
            "held": held,
            "safety_correction_mps": round(iv.correction, 5),
            "disturbance": "d_a + safety-filter correction"
            if iv.correction > 0
            else "d_a (safety filter inactive)",
        }

    def open(
        self,
        t: float,
        graph: RadiusGraph,
        nodes: np.ndarray,
        node_refs: np.ndarray,
        ref_version: int,
    ) -> dict:
        """Prediction for ``[t_k, t_k + Δt)`` from the post-check state."""
        if graph.n_edges == 0:
            self._open = None
            return {"lambda_k": None, "reason": "no edges"}
        inc = incidence_matrix(graph)
        lam = theory.lambda_k(graph)
        e_plus = float(np.linalg.norm(theory.edge_error(inc, nodes, node_refs, graph.n_drones)))
        w_bar = theory.w_bar_from_disturbance(graph, self.nu_bar, actuated=True)
        bound = float(theory.iss_bound(self.check_period, e_plus, w_bar, lam, self.gain))
        delta_z = self.tolerance * math.sqrt(graph.n_edges)
        eta = float(theory.eta_max(delta_z, self.check_period, 0.0, lam, w_bar, self.gain))
        try:
            period = float(theory.max_checking_period(delta_z, 0.0, lam, w_bar, e_plus, self.gain))
        except ValueError:
            period = 0.0
        w_per_nu = (
            w_bar / self.nu_bar
            if self.nu_bar > 0
            else float(theory.w_bar_from_disturbance(graph, 1.0, actuated=True))
        )
        self._open = _Interval(
            t, self._edge_set(graph), inc, bound, ref_version, e_plus, lam, w_per_nu
        )
        self.lambdas.append(lam)
        self.last = {
            "lambda_k": round(lam, 6),
            "e_plus_m": round(e_plus, 5),
            "w_bar": round(w_bar, 5),
            "predicted_e_minus_m": round(bound, 5),
            "delta_z_m": round(delta_z, 4),
            "eta_max_m": round(eta, 5),
            "feasible": bool(
                theory.is_feasible(delta_z, self.check_period, 0.0, lam, w_bar, self.gain)
            ),
            "max_checking_period_s": None if math.isinf(period) else round(period, 4),
        }
        return self.last

    def summary(self) -> dict:
        """Counts over the run: judged intervals, violations, worst actual/bound ratio."""
        return {
            "intervals_judged": self.judged,
            "intervals_skipped": self.skipped,
            "bound_violations": self.violations,
            "worst_ratio": round(self.worst_ratio, 5),
            "lambda_k_min": round(min(self.lambdas), 6) if self.lambdas else None,
            "lambda_k_last": round(self.lambdas[-1], 6) if self.lambdas else None,
            "last": self.last,
        }

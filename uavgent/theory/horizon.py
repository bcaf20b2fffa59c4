"""The horizon-wide bound of the appendix, computed live from the run's own verification.

The appendix models the verification as a two-state chain: at check ``k`` the enforced
reference is *correct* (``S_k = C``: within ``ε_C`` of the intent) or *wrong* (``S_k = W``:
within ``ε_W``), with ``a = P(C → W)`` and ``b = P(W → C)``.  This module estimates the chain
from what the run itself shows:

* the *truth* at each check is an independent numeric judgement of the reference (a fresh
  rule verifier with no memory, made by the run: wrong grouping, unbalanced groups or a
  distorted reference shape);
* the run's verifier (rules or an LLM) either flags the check (``correct``) or not; a
  flagged wrong state is repaired by the re-plan, a missed one stays wrong;
* counts with a Beta prior give the false-alarm rate ``P(flag | C)``, the miss rate
  ``P(no flag | W)``, and the chain: ``b = 1 - miss`` (a wrong reference leaves W exactly
  when the verifier catches it) and ``a`` = the observed rate of C -> W between checks.

With the run's smallest ``λ_k``, largest ``w̄``, largest reference jump ``J̄``, mean period
``Δt`` and first post-check error ``η_0``, :func:`uavgent.theory.bounds.horizon_bound` gives
the finite-horizon bound on the average expected ground-truth edge error.  The bound assumes a
constant graph (B2); :meth:`HorizonEstimator.report` says in how many intervals that held.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from uavgent.theory import bounds as theory

__all__ = ["BetaPrior", "HorizonEstimator"]


@dataclass(frozen=True)
class BetaPrior:
    """A ``Beta(alpha, beta)`` prior on a rate: posterior mean ``(x + α)/(n + α + β)``.

    The default ``Beta(1, 4)`` (prior mean 0.2, worth five checks) keeps a short run's rates
    away from 0 and 1 without dominating a run of tens of checks.
    """

    alpha: float = 1.0
    beta: float = 4.0

    def __post_init__(self) -> None:
        if not (self.alpha > 0 and self.beta > 0):
            raise ValueError(f"Beta prior needs alpha, beta > 0, got {self.alpha}, {self.beta}")

    def mean(self, hits: int, trials: int) -> float:
        """Posterior mean of the rate after ``hits`` of ``trials``."""
        return (hits + self.alpha) / (trials + self.alpha + self.beta)


@dataclass
class HorizonEstimator:
    """Counts of the run's checks and the horizon bound they give (metres, seconds).

    Attributes
    ----------
    prior : BetaPrior
        Prior of the false-alarm, miss and ``C -> W`` rates.
    states : list of bool
        Truth at each judged check: True for a wrong reference.
    flags : list of bool
        Whether the run's verifier flagged that check.
    """

    prior: BetaPrior = field(default_factory=BetaPrior)
    states: list = field(default_factory=list)
    flags: list = field(default_factory=list)
    wrong_gaps: list = field(default_factory=list)

    def record(self, wrong: bool, flagged: bool, gap: float = 0.0) -> None:
        """One verified check: the truth (``wrong``), the verifier's flag, and for a wrong
        reference its specification gap ``||z^r - z*||`` (m) when known."""
        self.states.append(bool(wrong))
        self.flags.append(bool(flagged))
        if wrong and gap > 0:
            self.wrong_gaps.append(float(gap))

    def rates(self) -> dict:
        """False-alarm, miss and chain rates (posterior means) with their counts."""
        n_c = sum(not s for s in self.states)
        n_w = sum(self.states)
        fa = sum(f and not s for s, f in zip(self.states, self.flags, strict=True))
        miss = sum(s and not f for s, f in zip(self.states, self.flags, strict=True))
        # C -> W between consecutive checks, starting from the state after the verifier acted
        after = [s and not f for s, f in zip(self.states, self.flags, strict=True)]
        from_c = [(x, y) for x, y in zip(after, self.states[1:], strict=False) if not x]
        c_to_w = sum(y for _, y in from_c)
        p = self.prior
        miss_rate = p.mean(miss, n_w)
        return {
            "checks": len(self.states),
            "correct_states": n_c,
            "wrong_states": n_w,
            "false_alarms": fa,
            "misses": miss,
            "false_alarm_rate": p.mean(fa, n_c),
            "miss_rate": miss_rate,
            "a": p.mean(c_to_w, len(from_c)),
            "b": 1.0 - miss_rate,
            "prior": [p.alpha, p.beta],
        }

    def report(
        self,
        *,
        lam: float | None,
        w_bar: float,
        j_bar: float,
        delta_t: float,
        eta0: float,
        eps_c: float,
        eps_w: float | None,
        gain: float,
        judged: int,
        intervals: int,
    ) -> dict:
        """The finite-horizon and long-run bounds (eq. finite_horizon_bound_relative,
        asymptotic_bound_relative) from the run's rates and constants; None terms where the
        run gave nothing to compute them from (no verified check, no edge)."""
        r = self.rates()
        out: dict = {"rates": _rounded(r)}
        k = r["checks"]
        if k == 0 or lam is None or lam <= 0 or not delta_t > 0:
            out["bound_m"] = None
            out["reason"] = "no verified check with a graph"
            return out
        ew = max([eps_c, *self.wrong_gaps]) if eps_w is None else max(eps_w, eps_c)
        p0 = 1.0 if self.states and self.states[0] else 0.0
        hb = theory.horizon_bound(
            k, delta_t, lam, w_bar, j_bar, eps_c, ew, p0, r["a"], r["b"], eta0, gain
        )
        lr = theory.long_run_bound(delta_t, lam, w_bar, j_bar, eps_c, ew, r["a"], r["b"], gain)
        out.update(
            {
                "bound_m": _r(hb.total),
                "tracking_m": _r(hb.tracking),
                "specification_m": _r(hb.specification),
                "transient_m": _r(hb.transient),
                "long_run_m": _r(lr.total),
                "pi_wrong": _r(float(theory.stationary_wrong_probability(r["a"], r["b"]))),
                "inputs": {
                    "K": k,
                    "delta_t_s": _r(delta_t),
                    "lambda_min": _r(lam),
                    "w_bar": _r(w_bar),
                    "j_bar_m": _r(j_bar),
                    "eps_c_m": _r(eps_c),
                    "eps_w_m": _r(ew),
                    "eta0_m": _r(eta0),
                    "gain": gain,
                },
                "assumption_b2": f"constant graph in {judged} of {intervals} intervals",
            }
        )
        return out


def _r(x: float, digits: int = 5) -> float | None:
    return round(float(x), digits) if math.isfinite(x) else None


def _rounded(d: dict) -> dict:
    return {k: _r(v) if isinstance(v, float) else v for k, v in d.items()}

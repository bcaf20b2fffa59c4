"""Per-role counters and latencies of LLM calls (for the metrics summary)."""

from __future__ import annotations

import threading
from collections import deque
from dataclasses import asdict, dataclass, field

import numpy as np

__all__ = ["OUTCOMES", "ROLES", "CallRecord", "LLMStats", "RoleStats"]

#: Roles of the LLM in UAVgent: the three prompts of the paper's appendix.
ROLES: tuple[str, ...] = ("interpreter", "verifier", "formation")
#: Outcome of one call: a usable answer, an answer that failed validation, a timeout, or
#: any other failure (HTTP error, unreachable server).
OUTCOMES: tuple[str, ...] = ("ok", "invalid", "timeout", "error")


@dataclass(frozen=True)
class CallRecord:
    """One LLM call: role, attempt (1-based), latency (s), raw answer, outcome, error text."""

    role: str
    attempt: int
    latency_s: float
    raw: str
    outcome: str
    error: str = ""


@dataclass
class RoleStats:
    """Counters of one role.

    ``calls`` counts HTTP/in-process calls (attempts); ``requests`` counts top-level
    requests (commands interpreted, checks made, formations asked for); ``fallbacks``
    counts requests answered by the deterministic fallback; ``no_decision`` (verifier)
    counts checks where the LLM gave no usable decision; ``vetoes`` counts LLM "consistent"
    answers overruled by the numeric check; ``conflicts`` (interpreter) counts valid LLM
    intents overruled by a different rules reading of the same words; ``single_source``
    counts LLM intents the rules could not read (not cross-checked).
    """

    requests: int = 0
    calls: int = 0
    valid: int = 0
    invalid: int = 0
    timeouts: int = 0
    errors: int = 0
    unavailable: int = 0
    fallbacks: int = 0
    no_decision: int = 0
    vetoes: int = 0
    conflicts: int = 0
    single_source: int = 0
    latencies: list[float] = field(default_factory=list)

    def summary(self) -> dict:
        lat = np.asarray(self.latencies, dtype=float)
        out = {k: v for k, v in asdict(self).items() if k != "latencies"}
        out["latency_p50_s"] = round(float(np.percentile(lat, 50)), 4) if lat.size else None
        out["latency_p95_s"] = round(float(np.percentile(lat, 95)), 4) if lat.size else None
        out["invalid_rate"] = round(self.invalid / self.calls, 4) if self.calls else None
        out["fallback_rate"] = round(self.fallbacks / self.requests, 4) if self.requests else None
        return out


class LLMStats:
    """Thread-safe accumulator of :class:`CallRecord` and per-role counters.

    One instance may be shared by the interpreter, the verifier and the formation
    generator; :meth:`llm_summary` gives the metrics summary.
    """

    def __init__(self, keep_records: int = 2000) -> None:
        self._lock = threading.Lock()
        self._roles: dict[str, RoleStats] = {}
        self.records: deque[CallRecord] = deque(maxlen=keep_records)

    def role(self, role: str) -> RoleStats:
        with self._lock:
            return self._roles.setdefault(role, RoleStats())

    def add_call(self, rec: CallRecord, unavailable: bool = False) -> None:
        with self._lock:
            r = self._roles.setdefault(rec.role, RoleStats())
            r.calls += 1
            if rec.outcome == "ok":
                r.valid += 1
            elif rec.outcome == "invalid":
                r.invalid += 1
            elif rec.outcome == "timeout":
                r.timeouts += 1
            else:
                r.errors += 1
            if unavailable:
                r.unavailable += 1
            if rec.outcome in ("ok", "invalid"):
                r.latencies.append(float(rec.latency_s))
            self.records.append(rec)

    def count(self, role: str, what: str, n: int = 1) -> None:
        """Add ``n`` to counter ``what`` (requests, fallbacks, no_decision, vetoes, ...)."""
        with self._lock:
            r = self._roles.setdefault(role, RoleStats())
            setattr(r, what, getattr(r, what) + n)

    def llm_summary(self) -> dict:
        """``{role: {requests, calls, valid, invalid, timeouts, errors, unavailable,
        fallbacks, no_decision, vetoes, latency_p50_s, latency_p95_s, invalid_rate,
        fallback_rate}}`` (latencies of answered calls only)."""
        with self._lock:
            return {k: v.summary() for k, v in sorted(self._roles.items())}

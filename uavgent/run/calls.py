"""Scheduling of interpreter and verifier calls against sim time (lockstep / realtime).

``lockstep``: every call is made in place and the simulation waits (the paper's
idealisation).  ``realtime``: calls to any backend but the embedded rules run on a
background thread while the swarm keeps flying on its last references; an answer is due at
``t_submit + latency`` of sim time, ``latency`` being the measured wall-clock latency or a
fixed latency model.  The simulation never runs ahead of a call still in flight.
"""

from __future__ import annotations

import queue
import time
from collections.abc import Callable, Iterator
from concurrent.futures import Future, ThreadPoolExecutor
from dataclasses import dataclass, field
from enum import StrEnum
from typing import Any

import numpy as np

__all__ = ["Call", "CallScheduler", "Clock", "EventSink", "Outcome"]


class Clock(StrEnum):
    """How sim time relates to the time calls take."""

    LOCKSTEP = "lockstep"
    REALTIME = "realtime"


class EventSink:
    """Thread-safe buffer for events raised inside backend calls (drained by the run loop)."""

    def __init__(self) -> None:
        self._q: queue.SimpleQueue = queue.SimpleQueue()

    def push(self, kind: str, **data) -> None:
        self._q.put((kind, data))

    def drain(self) -> list[tuple[str, dict]]:
        out = []
        while True:
            try:
                out.append(self._q.get_nowait())
            except queue.Empty:
                return out


@dataclass(frozen=True)
class Outcome:
    """What a call returned: its ``result`` or the ``error`` it raised, and when it ended."""

    result: Any
    error: BaseException | None
    wall_done: float


def _timed(fn: Callable, *args) -> Outcome:
    try:
        return Outcome(fn(*args), None, time.perf_counter())
    except Exception as exc:  # surfaced to the run loop, which logs it
        return Outcome(None, exc, time.perf_counter())


@dataclass
class Call:
    """A call in flight: its role (``interpret`` / ``verify``), when it was asked, its data."""

    role: str
    t_submit: float
    wall_submit: float
    future: Future
    data: dict
    outcome: Outcome | None = None


@dataclass
class CallScheduler:
    """Runs calls now (lockstep, or the rules) or in the background (realtime).

    Parameters
    ----------
    clock : Clock
    latency : float, optional
        Fixed latency model (s) for reproducible ``realtime`` runs.
    """

    clock: Clock = Clock.LOCKSTEP
    latency: float | None = None
    pending: list[Call] = field(default_factory=list)
    stats: dict[str, dict[str, list]] = field(default_factory=dict)
    _executor: ThreadPoolExecutor | None = None

    def __post_init__(self) -> None:
        try:
            self.clock = Clock(self.clock)
        except ValueError:
            raise ValueError(f"clock must be lockstep or realtime, got {self.clock!r}") from None
        if self.latency is not None and not self.latency >= 0:
            raise ValueError(f"latency must be >= 0 s, got {self.latency}")

    def in_background(self, backend) -> bool:
        """Whether calls to ``backend`` (an interpreter or verifier) go to the background."""
        return self.clock is Clock.REALTIME and not backend.backend.is_rules

    def call_now(self, role: str, fn: Callable, *args) -> Outcome:
        """Run ``fn(*args)`` in place; its latency counts with no sim delay."""
        wall0 = time.perf_counter()
        out = _timed(fn, *args)
        self._stat(role, out.wall_done - wall0, 0.0)
        return out

    def submit(self, role: str, t: float, fn: Callable, *args, **data) -> None:
        """Start ``fn(*args)`` in the background at sim time ``t``."""
        if self._executor is None:
            self._executor = ThreadPoolExecutor(max_workers=2, thread_name_prefix="uavgent-llm")
        wall = time.perf_counter()  # before submitting: the call may start at once
        fut = self._executor.submit(_timed, fn, *args)
        self.pending.append(Call(role, t, wall, fut, data))

    def busy(self, role: str) -> bool:
        """Whether a call of ``role`` is in flight."""
        return any(c.role == role for c in self.pending)

    def due(self, t: float) -> Iterator[Call]:
        """Calls whose answers are due at sim time ``t``, in submission order.

        Blocks on a call still in flight rather than letting the sim run ahead of real time.
        """
        while self.pending:
            c = self.pending[0]
            if c.outcome is None:
                if self.latency is not None:
                    if t + 1e-9 < c.t_submit + self.latency:
                        return
                elif not c.future.done() and (t - c.t_submit < time.perf_counter() - c.wall_submit):
                    return  # the sim is behind real time: keep flying on the last references
                c.outcome = c.future.result()  # never run ahead of a call still in flight
            wait = self.latency if self.latency is not None else c.outcome.wall_done - c.wall_submit
            if t + 1e-9 < c.t_submit + wait:
                return  # the answer exists but is not due yet in sim time
            self.pending.pop(0)
            self._stat(c.role, c.outcome.wall_done - c.wall_submit, t - c.t_submit)
            yield c

    def cancel_all(self) -> list[Call]:
        """Cancel every call in flight (the run ended) and return them."""
        left, self.pending = self.pending, []
        for c in left:
            c.future.cancel()
        if self._executor is not None:
            self._executor.shutdown(wait=False, cancel_futures=True)
        return left

    def _stat(self, role: str, latency: float, delay: float) -> None:
        st = self.stats.setdefault(role, {"latency_s": [], "sim_delay_s": []})
        st["latency_s"].append(latency)
        st["sim_delay_s"].append(delay)

    def summary(self) -> dict[str, dict]:
        """Per role: calls, latency p50/p95 (s), largest sim delay (s)."""
        out = {}
        for role, st in self.stats.items():
            lat = np.asarray(st["latency_s"])
            delay = np.asarray(st["sim_delay_s"])
            out[role] = {
                "n": int(lat.size),
                "latency_p50_s": round(float(np.percentile(lat, 50)), 5),
                "latency_p95_s": round(float(np.percentile(lat, 95)), 5),
                "sim_delay_max_s": round(float(delay.max()), 4),
            }
        return out

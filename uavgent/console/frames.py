"""What the page is sent: frames of the world (JSON-ready dicts) and decision-log entries.

Pure functions of a mission's public state (:class:`~uavgent.run.mission.Mission`,
:class:`~uavgent.middle.supervisor.Supervisor`) or of a finished run's arrays; no I/O.
Positions are metres, rounded to centimetres, flattened ``[x0, y0, z0, x1, ...]``.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from enum import StrEnum
from typing import TYPE_CHECKING, Any

import numpy as np

from uavgent.inner.world import WorldState
from uavgent.metrics import min_separation
from uavgent.run.events import Event
from uavgent.run.report import final_groups

if TYPE_CHECKING:
    from uavgent.run.mission import Mission

__all__ = [
    "Category",
    "category_of",
    "flat",
    "live_frame",
    "log_entry",
    "replay_frame",
    "summary_of",
]


class Category(StrEnum):
    """Decision-log filter classes of event kinds."""

    COMMAND = "command"
    INTERPRETATION = "interpretation"
    CHECK = "check"
    DECISION = "decision"
    FAULT = "fault"
    DETECTION = "detection"
    LLM = "llm"
    THEORY = "theory"
    CONSOLE = "console"
    OTHER = "other"


_CATEGORY = {
    "command": Category.COMMAND,
    "command_rejected": Category.INTERPRETATION,
    "interpretation": Category.INTERPRETATION,
    "interpretation_conflict": Category.INTERPRETATION,
    "check": Category.CHECK,
    "check_skipped": Category.CHECK,
    "check_stale": Category.CHECK,
    "verifier_error": Category.CHECK,
    "correction": Category.DECISION,
    "plan": Category.DECISION,
    "formed": Category.DECISION,
    "recovery": Category.DECISION,
    "local_reassignment": Category.DECISION,
    "rendezvous": Category.DECISION,
    "search_started": Category.DECISION,
    "region_expanded": Category.DECISION,
    "target_search": Category.DECISION,
    "fault": Category.FAULT,
    "fault_end": Category.FAULT,
    "drone_failed": Category.FAULT,
    "drone_stuck": Category.FAULT,
    "target_lost": Category.FAULT,
    "target_reacquired": Category.FAULT,
    "detection": Category.DETECTION,
    "theory_open": Category.THEORY,
    "theory_close": Category.THEORY,
    "check_period": Category.THEORY,
    "console": Category.CONSOLE,
}


def category_of(kind: str) -> Category:
    """The filter class of an event ``kind`` (``llm_*`` kinds are LLM traffic)."""
    if kind.startswith("llm"):
        return Category.LLM
    return _CATEGORY.get(kind, Category.OTHER)


def flat(points: np.ndarray) -> list[float]:
    """``(n, 3)`` metres -> flat list rounded to 1 cm (non-finite values become 0)."""
    a = np.nan_to_num(np.asarray(points, dtype=float), nan=0.0, posinf=0.0, neginf=0.0)
    return np.round(a, 2).ravel().tolist()


def summary_of(kind: str, data: dict[str, Any]) -> str:
    """One line for people: the read-back, the reason, the text, else the data's keys."""
    if kind == "interpretation":
        return str(data.get("readback", ""))
    if kind == "command":
        return str(data.get("text", ""))
    if kind == "check":
        return f"{data.get('decision', '')} ({data.get('finding', '')}): {data.get('reason', '')}"
    if kind == "theory_close":
        if not data.get("judged"):
            return f"interval not judged: {data.get('reason', '')}"
        held = "held" if data.get("held") else "VIOLATED"
        return f"ISS bound {held}: ||e|| {data.get('e_minus_m')} m <= {data.get('bound_m')} m"
    if kind == "theory_open":
        lam = data.get("lambda_k")
        return f"interval opened, lambda_k = {lam}" if lam is not None else str(data.get("reason"))
    for key in ("reason", "text", "error", "fault", "target"):
        if data.get(key) not in (None, ""):
            return str(data[key])
    shown = {k: v for k, v in data.items() if k not in ("intent", "metrics")}
    return ", ".join(f"{k}={v}" for k, v in shown.items())[:300]


def log_entry(seq: int, ev: Event, latency_s: float | None = None) -> dict[str, Any]:
    """The decision-log row of event ``ev`` (``latency_s``: of the call that produced it)."""
    d = ev.to_dict()
    data = {k: v for k, v in d.items() if k not in ("t", "wall_time", "kind")}
    source = data.get("source")
    return {
        "seq": seq,
        "t": round(ev.t, 3),
        "kind": ev.kind,
        "category": category_of(ev.kind).value,
        "source": None if source is None else str(source),
        "latency_ms": None if latency_s is None else round(1000.0 * latency_s, 2),
        "summary": summary_of(ev.kind, data),
        "data": data,
    }


def _finite(x: float, digits: int = 4) -> float | None:
    return round(float(x), digits) if math.isfinite(x) else None


def live_metrics(
    mission: Mission, state: WorldState, last_close: dict[str, Any] | None = None
) -> dict[str, Any]:
    """Formation RMSE per group (m), min separation (m), checks, corrections, and the bound
    ratio ``||e(t_k^-)|| / bound`` of the last judged interval (``last_close``: the data of
    the last ``theory_close`` event)."""
    sup, mon = mission.supervisor, mission.monitor
    ratio = None
    if last_close and last_close.get("judged") and last_close.get("bound_m"):
        ratio = _finite(last_close["e_minus_m"] / last_close["bound_m"])
    groups = [
        {
            "targets": g["targets"],
            "formation": g["formation"],
            "size": g["size"],
            "rmse_m": g["formation_rmse_m"],
        }
        for g in final_groups(sup, state)
    ]
    return {
        "groups": groups,
        "min_separation_m": _finite(min_separation(state.drone_positions)),
        "checks": sup.checks,
        "corrections": sup.corrections,
        "bound_ratio": ratio,
        "worst_bound_ratio": _finite(mon.worst_ratio),
        "bound_violations": mon.violations,
        "intervals_judged": mon.judged,
        "mode": sup.intent.mode if sup.intent is not None else None,
    }


def _region(mission: Mission) -> dict[str, Any] | None:
    """The search planner's region outline and cell centres (m), if it has one."""
    pl = mission.supervisor.planner
    if pl is None:
        return None
    return {
        "outline": np.round(pl.region.vertices_array(), 2).tolist(),
        "cells": np.round(pl.cells, 2).ravel().tolist(),
        "cell_size": round(float(pl.cell_size), 3),
        "altitude": float(pl.altitude),
    }


def live_frame(
    mission: Mission,
    state: WorldState,
    *,
    with_graph: bool,
    metrics: dict[str, Any] | None = None,
) -> dict[str, Any]:
    """The frame of ``state``: drones, their colour labels, targets, references, metrics,
    the search region with its cells and cleared mask, the detection, and (``with_graph``)
    the radius graph's sensed edges ``[i0, j0, i1, j1, ...]`` (``j >= Na``: target
    ``j - Na``).  ``metrics``: :func:`live_metrics` (computed now when None)."""
    sup = mission.supervisor
    q = state.target_positions
    refs = sup.refs.positions(q)
    frame: dict[str, Any] = {
        "type": "frame",
        "t": round(state.t, 3),
        "drones": flat(state.drone_positions),
        "groups": sup.labels().tolist(),
        "targets": flat(q),
        "refs": flat(refs),
        "metrics": live_metrics(mission, state) if metrics is None else metrics,
    }
    if state.faults is not None and np.any(state.faults.failed):
        frame["failed"] = np.flatnonzero(state.faults.failed).tolist()
    region = _region(mission)
    if region is not None:
        frame["region"] = region
    if sup.planner is not None:
        frame["cleared"] = "".join("1" if c else "0" for c in sup.planner.cleared)
    if sup.detected is not None:
        frame["detected"] = {
            "t": round(float(sup.detected["t"]), 3),
            "target": sup.detected["target"],
            "location": flat(np.asarray(sup.detected["location"])[None, :]),
        }
    if with_graph:
        g = mission.loop.graph(state, sup.refs)
        frame["edges"] = np.asarray(g.edges, dtype=np.int64).ravel().tolist()
    return frame


def replay_frame(
    t: float,
    drones: np.ndarray,
    targets: np.ndarray,
    labels: np.ndarray,
    events: Iterable[dict[str, Any]],
) -> dict[str, Any]:
    """A frame of a recorded run at time ``t`` (s): positions ``(Na, 3)`` / ``(Nb, 3)``,
    ``labels`` ``(Na,)``; checks, corrections, the last judged bound ratio and the mode in
    force up to ``t`` from the run's ``events`` (dicts of ``events.jsonl``, in time order)."""
    checks = corrections = 0
    ratio = worst = mode = None
    for e in events:
        if e["t"] > t + 1e-9:
            break
        checks += e["kind"] == "check"
        corrections += e["kind"] == "correction"
        if e["kind"] == "interpretation" and isinstance(e.get("intent"), dict):
            mode = e["intent"].get("mode", mode)
        if e["kind"] == "theory_close" and e.get("judged") and e.get("bound_m"):
            ratio = _finite(e["e_minus_m"] / e["bound_m"])
            worst = ratio if worst is None or (ratio or 0) > worst else worst
    return {
        "type": "frame",
        "t": round(float(t), 3),
        "drones": flat(drones),
        "groups": np.asarray(labels).astype(int).tolist(),
        "targets": flat(targets),
        "metrics": {
            "groups": [],
            "min_separation_m": _finite(min_separation(np.asarray(drones))),
            "checks": checks,
            "corrections": corrections,
            "bound_ratio": ratio,
            "worst_bound_ratio": worst,
            "mode": mode,
        },
    }

"""The run report: what ``metrics.json`` holds (see docs/scenarios.md)."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from uavgent.backend import Backend
from uavgent.inner.world import WorldState
from uavgent.metrics import (
    centroid_error,
    circle_radius_error,
    formation_error,
    min_separation,
    spacing_cv,
)
from uavgent.middle.supervisor import Supervisor

if TYPE_CHECKING:
    from uavgent.run.mission import Mission

__all__ = ["final_groups", "run_metrics", "search_report", "supervision_summary"]


def final_groups(sup: Supervisor, state: WorldState) -> list[dict]:
    """Per planned group: targets, formation, size, shape RMSE / max and centroid error (m)."""
    if sup.plan is None:
        return []
    p, q = state.drone_positions, state.target_positions
    pr = sup.refs.positions(q)
    groups = []
    for g in sup.plan.groups:
        if g.drones.size == 0:
            continue
        fe = formation_error(p[g.drones], g.template, shape_only=True)
        anchor = (pr[g.drones] - g.template).mean(axis=0)
        slots_centre = anchor + g.template.mean(axis=0)
        groups.append(
            {
                "targets": [sup.names[t] for t in g.targets],
                "formation": g.formation,
                "size": int(g.drones.size),
                "formation_rmse_m": round(fe.rms, 4),
                "formation_max_m": round(fe.max, 4),
                "centroid_error_m": round(centroid_error(p[g.drones], slots_centre), 4),
            }
        )
    return groups


def search_report(sup: Supervisor, state: WorldState) -> dict | None:
    """Time to detection, reassignments, expansions, coverage and the final ring's errors."""
    pl, found = sup.planner, sup.detected
    if pl is None:
        return None
    out = {
        "detected": found is not None,
        "time_to_detection_s": round(found["t"], 3) if found else None,
        "waypoint_reassignments": pl.reassignments,
        "expansions": pl.expansions,
        "coverage": sup.coverage,
    }
    if found is not None and sup.plan is not None:
        p = state.drone_positions
        g = sup.plan.groups[0]
        if g.formation == "circle":
            radius = float(np.linalg.norm(g.template[:, :2], axis=1).mean())
            rms, mx = circle_radius_error(p, found["location"], radius)
            out.update(radius_error_m=round(rms, 4), radius_error_max_m=round(mx, 4))
        out["spacing_cv"] = round(spacing_cv(p), 4)
    return out


_DENSE_MAX_DRONES = 64
"""Up to this many drones :func:`min_separation_over` takes all pairs of a chunk of frames
at once (a KD-tree per frame beyond)."""
_DENSE_CHUNK = 128
"""Frames per chunk of the all-pairs form (<= 128 x 2016 pairs x 3 floats, 6 MB)."""


def min_separation_over(frames: np.ndarray) -> float:
    """Least pair distance (m) over recorded frames ``(T, Na, 3)``.

    The same number as ``min(min_separation(f) for f in frames)`` bit for bit (the KD-tree
    takes ``sqrt((dx² + dy²) + dz²)``; so does the all-pairs form, on chunks of frames, for
    small swarms of 3-D finite positions: a KD-tree per frame costs ~50 µs).
    """
    if not len(frames):
        return float("inf")
    f = np.asarray(frames, dtype=float)
    if f.ndim != 3 or f.shape[2] != 3 or not 2 <= f.shape[1] <= _DENSE_MAX_DRONES:
        return min(float(min_separation(x)) for x in frames)
    if not np.isfinite(f).all():
        return min(float(min_separation(x)) for x in frames)  # its error names the problem
    i, j = np.triu_indices(f.shape[1], 1)
    best = np.inf
    for c in range(0, f.shape[0], _DENSE_CHUNK):
        x, y, z = (np.ascontiguousarray(f[c : c + _DENSE_CHUNK, :, k]) for k in range(3))
        dx, dy, dz = x[:, i] - x[:, j], y[:, i] - y[:, j], z[:, i] - z[:, j]
        best = min(best, float((dx * dx + dy * dy + dz * dz).min()))
    return float(np.sqrt(best))  # sqrt is monotone: the root of the least square


def _finite_or_none(x: float, digits: int = 4) -> float | None:
    """``x`` rounded, or None where it is not finite (one drone has no separation):
    metrics.json stays strict JSON."""
    return round(float(x), digits) if np.isfinite(x) else None


def _backend_name(backend) -> str:
    b = getattr(backend, "backend", None)
    return b.value if isinstance(b, Backend) else getattr(backend, "name", "?")


def supervision_summary(mission: Mission) -> dict:
    """Clock, backends, skipped checks, call latencies and the LLM counters of a run."""
    out: dict = {
        "clock": mission.calls.clock.value,
        "interpreter": _backend_name(mission.interpreter),
        "verifier": _backend_name(mission.verifier),
        "skipped_checks": mission.skipped_checks,
        "check_period": mission.supervisor.check_period_summary(),
        "calls": mission.calls.summary(),
    }
    for role, backend in (("interpreter", mission.interpreter), ("verifier", mission.verifier)):
        summary = getattr(backend, "llm_summary", None)
        if callable(summary):
            out[f"{role}_llm"] = summary()
    return out


def run_metrics(
    mission: Mission,
    state: WorldState,
    wall: float,
    traj: np.ndarray,
    moments: list[tuple[str, float]],
) -> dict:
    """The run's reported outputs (``metrics.json``; see docs/scenarios.md).

    Parameters
    ----------
    state : WorldState
        The final state.
    wall : float
        Wall-clock time of the run (s).
    traj : (T, Na, 3) float, metres
        Recorded drone positions.
    moments : list of (name, t)
    """
    sc, sup = mission.scenario, mission.supervisor
    out = {
        "scenario": sc.name,
        "seed": sc.seed,
        "drones": sc.n_drones,
        "sim_duration_s": round(state.t, 3),
        "wall_time_s": round(wall, 3),
        "checks": sup.checks,
        "corrections": sup.corrections,
        "commands": len(sc.commands),
        "rejected_commands": len(mission.events.of_kind("command_rejected")),
        "mode": sup.intent.mode if sup.intent else None,
        "final": final_groups(sup, state),
        "min_separation_m": _finite_or_none(
            min(min_separation_over(traj), mission.loop.safety.min_separation)
        ),
        "safety_interventions": mission.loop.safety.interventions,
        "max_safety_correction_mps": round(mission.loop.safety.max_correction, 4),
        "final_min_separation_m": _finite_or_none(min_separation(state.drone_positions)),
        "moments": [[name, round(t, 3)] for name, t in moments],
        "supervision": supervision_summary(mission),
        "theory": {**mission.monitor.summary(), "horizon": mission.horizon_report()},
    }
    search = search_report(sup, state)
    if search is not None:
        out["search"] = search
    return out

"""The run report: what ``metrics.json`` holds (see docs/scenarios.md)."""

from __future__ import annotations

import numpy as np

from uavgent.inner.world import WorldState
from uavgent.metrics import (
    centroid_error,
    circle_radius_error,
    formation_error,
    min_separation,
    spacing_cv,
)
from uavgent.middle.supervisor import Supervisor

__all__ = ["final_groups", "search_report"]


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


def min_separation_over(frames: np.ndarray) -> float:
    """Least pair distance (m) over recorded frames ``(T, Na, 3)``."""
    return min(float(min_separation(f)) for f in frames) if len(frames) else float("inf")

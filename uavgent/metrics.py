"""Formation-quality metrics on a state (the paper's reported outputs).

All functions are pure: arrays in metres in, floats in metres (or dimensionless) out.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from uavgent.formations import nearest_neighbour_distances
from uavgent.middle.assignment import assign_slots

__all__ = [
    "FormationDeviation",
    "centroid_error",
    "circle_radius_error",
    "formation_error",
    "min_separation",
    "spacing_cv",
]


@dataclass(frozen=True)
class FormationDeviation:
    """Deviation of a group from its slots after the best drone-to-slot assignment.

    (Not to be confused with :class:`uavgent.formations.FormationError`, the exception for
    an invalid formation request.)

    Attributes
    ----------
    rms, max : float
        RMS and largest drone-to-slot distance (m).
    assignment : (n,) int
        Drone ``i`` is matched to slot ``assignment[i]``.
    """

    rms: float
    max: float
    assignment: np.ndarray


def formation_error(
    positions: np.ndarray, slots: np.ndarray, *, shape_only: bool = False
) -> FormationDeviation:
    """Formation error of a group: how far its drones are from their slots.

    Parameters
    ----------
    positions : (n, d) float, metres
        Drone positions of the group.
    slots : (n, d) float, metres
        Formation slots in the world frame (anchor + template offsets).
    shape_only : bool
        Remove the centroid of both sets first (shape error, ignoring where it is).
    """
    p = np.asarray(positions, dtype=float)
    s = np.asarray(slots, dtype=float)
    if p.shape != s.shape:
        raise ValueError(f"{p.shape[0]} drones but {s.shape[0]} slots")
    if p.shape[0] == 0:
        return FormationDeviation(0.0, 0.0, np.zeros(0, dtype=np.int64))
    if shape_only:
        p = p - p.mean(axis=0)
        s = s - s.mean(axis=0)
    perm = assign_slots(p, s)
    dist = np.linalg.norm(p - s[perm], axis=1)
    return FormationDeviation(float(np.sqrt(np.mean(dist**2))), float(dist.max()), perm)


def centroid_error(positions: np.ndarray, anchor: np.ndarray) -> float:
    """Distance (m) between a group's centroid and its anchor point (d,)."""
    p = np.asarray(positions, dtype=float)
    if p.shape[0] == 0:
        return float("nan")
    return float(np.linalg.norm(p.mean(axis=0) - np.asarray(anchor, dtype=float)))


def min_separation(positions: np.ndarray) -> float:
    """Smallest inter-drone distance (m) of ``positions`` (n, d).

    ``inf`` for fewer than two drones, ``0.0`` when two drones coincide (see
    :func:`uavgent.formations.nearest_neighbour_distances`).
    """
    d = nearest_neighbour_distances(positions)
    return float(d.min()) if d.size else float("inf")


def spacing_cv(positions: np.ndarray) -> float:
    """Coefficient of variation of nearest-neighbour distances (std / mean, -).

    ``nan`` for fewer than two drones or when all drones coincide (mean 0).
    """
    d = nearest_neighbour_distances(positions)
    if d.size < 2 or d.mean() == 0:
        return float("nan")
    return float(d.std() / d.mean())


def circle_radius_error(
    positions: np.ndarray, centre: np.ndarray, radius: float
) -> tuple[float, float]:
    """RMS and max of ``| ||xy_i - c_xy|| - radius |`` over drones (m), horizontal plane."""
    p = np.asarray(positions, dtype=float)
    if p.shape[0] == 0:
        return float("nan"), float("nan")
    c = np.asarray(centre, dtype=float)
    r = np.linalg.norm(p[:, :2] - c[:2], axis=1)
    err = np.abs(r - radius)
    return float(np.sqrt(np.mean(err**2))), float(err.max())

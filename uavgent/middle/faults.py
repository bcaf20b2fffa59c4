"""Fault detection and recovery of the middle layer: pure functions the supervisor calls.

The supervisor is never told about a fault; it sees only what the sensors deliver
(:class:`uavgent.inner.world.Readings`) and infers:

* a **failed** drone from missing state messages (:func:`silent_drones`, heartbeat timeout);
* a **stuck** drone from an individual formation error that stays large and does not shrink
  over consecutive checks (:func:`drone_errors`, :func:`stuck_drones`);
* a **lost** target from a missing estimate: it is tracked on its last estimate, extrapolated
  at its last velocity (:func:`coast_references`), then searched for on a ring around that
  estimate (:func:`search_ring`), then re-acquired when a sensor sees it again.

Noisy target estimates (the readings carry the accuracy the sensors report) are smoothed by a
constant-velocity alpha-beta filter (:func:`alpha_beta`) so that sensor noise neither moves
the references nor triggers split/merge decisions; exact ones are used as they are.
Dropped drones leave the plan: a plan built on the remaining drones is lifted back to the
whole swarm with :func:`lift_plan` (a dropped drone holds a world reference at its last
reported position, which makes its edges to the others consistent).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from enum import StrEnum

import numpy as np

from uavgent.inner.references import WORLD, AnchoredReferences
from uavgent.middle.plans import Plan

__all__ = [
    "SMOOTHING_TIME",
    "TargetTracks",
    "TrackStatus",
    "alpha_beta",
    "coast_references",
    "drone_errors",
    "lift_plan",
    "search_ring",
    "silent_drones",
    "stuck_drones",
    "update_tracks",
]

SMOOTHING_TIME = 0.5
"""Time constant (s) of the position gain of the target-estimate filter."""
STUCK_CHECKS = 3
"""Checks in a row with a large, non-shrinking individual error that make a drone stuck."""
STUCK_SHRINK = 0.9
"""An error shrinks when it falls below this fraction of the previous check's."""
SEARCH_SPEED = 2.0
"""Speed (m/s) at which the local-search ring turns round the last estimate."""


class TrackStatus(StrEnum):
    """Where the supervisor's estimate of a target comes from."""

    TRACKED = "tracked"
    """A sensor sees the target: the filtered estimate."""
    COASTING = "coasting"
    """Lost: the last estimate extrapolated at the last velocity."""
    SEARCHING = "searching"
    """Lost for longer than the coasting time: held, and searched for around it."""


@dataclass(frozen=True)
class TargetTracks:
    """The supervisor's estimate of every target.

    Attributes
    ----------
    t : float
        Time of the estimates (s).
    position, velocity : (Nb, d) float, metres and m/s
    last_seen : (Nb,) float
        Last time a sensor saw each target (s).
    status : tuple of TrackStatus
    """

    t: float
    position: np.ndarray
    velocity: np.ndarray
    last_seen: np.ndarray
    status: tuple[TrackStatus, ...]

    @classmethod
    def start(cls, t: float, position: np.ndarray) -> TargetTracks:
        """Tracks initialised on first estimates ``position`` (Nb, d) (all seen)."""
        q = np.array(position, dtype=float, copy=True)
        n = q.shape[0]
        return cls(t, q, np.zeros_like(q), np.full(n, float(t)), tuple([TrackStatus.TRACKED] * n))

    @property
    def lost(self) -> np.ndarray:
        """(Nb,) bool: targets no sensor sees now."""
        return np.array([s is not TrackStatus.TRACKED for s in self.status], dtype=bool)


def alpha_beta(
    position: np.ndarray, velocity: np.ndarray, measured: np.ndarray, dt: float
) -> tuple[np.ndarray, np.ndarray]:
    """One constant-velocity alpha-beta filter step (rows of (N, d) arrays, m and m/s).

    ``alpha = 1 - exp(-dt / SMOOTHING_TIME)``, ``beta = alpha^2 / (2 - alpha)`` (Benedict-
    Bordner): for ``dt = 0.05`` s the position noise falls to about 0.3 of the sensor's and a
    constant-velocity target is followed without steady-state error.
    """
    if dt <= 0:
        return np.array(measured, dtype=float, copy=True), np.array(velocity, copy=True)
    alpha = 1.0 - math.exp(-dt / SMOOTHING_TIME)
    beta = alpha * alpha / (2.0 - alpha)
    predicted = position + dt * velocity
    residual = measured - predicted
    return predicted + alpha * residual, velocity + (beta / dt) * residual


def update_tracks(
    tracks: TargetTracks,
    measured: np.ndarray,
    t: float,
    coast_time: float,
    std: np.ndarray | None = None,
) -> tuple[TargetTracks, list[tuple[int, TrackStatus, TrackStatus]]]:
    """Advance ``tracks`` to ``t`` (s) with the estimates ``measured`` (Nb, d), NaN rows: not
    seen, of reported accuracy ``std`` (Nb,) m (None: exact).  A seen target with a noisy
    estimate is filtered (:func:`alpha_beta`), an exact one is taken as it is (its velocity
    by difference); a re-acquired one restarts on its estimate; an unseen one coasts at its
    last velocity for ``coast_time`` s, then is held.

    Returns
    -------
    tracks : TargetTracks
    changes : list of (target, old status, new status)
    """
    dt = t - tracks.t
    seen = np.all(np.isfinite(measured), axis=1)
    pos = np.array(tracks.position, copy=True)
    vel = np.array(tracks.velocity, copy=True)
    last = np.array(tracks.last_seen, copy=True)
    status = list(tracks.status)
    changes = []
    for k, old in enumerate(tracks.status):
        if seen[k]:
            if old is TrackStatus.TRACKED and std is not None and std[k] > 0:
                pos[k], vel[k] = alpha_beta(pos[k], vel[k], measured[k], dt)
            elif old is TrackStatus.TRACKED:
                if dt > 0:
                    vel[k] = (measured[k] - pos[k]) / dt
                pos[k] = measured[k]
            else:
                pos[k] = measured[k]
            last[k] = t
            new = TrackStatus.TRACKED
        else:
            lost_for = t - last[k]
            new = TrackStatus.COASTING if lost_for < coast_time else TrackStatus.SEARCHING
            if new is TrackStatus.COASTING:
                pos[k] = pos[k] + dt * vel[k]
            elif old is TrackStatus.COASTING:  # the last step of coasting, then held
                pos[k] = pos[k] + max(0.0, coast_time - (lost_for - dt)) * vel[k]
        if new is not old:
            changes.append((k, old, new))
        status[k] = new
    return TargetTracks(float(t), pos, vel, last, tuple(status)), changes


def silent_drones(
    t: float, last_report: np.ndarray, timeout: float, dropped: set[int] | frozenset[int]
) -> np.ndarray:
    """Indices of drones not yet dropped whose last state message is ``>= timeout`` s old."""
    late = (t - np.asarray(last_report)) >= timeout - 1e-9
    return np.array([i for i in np.flatnonzero(late) if int(i) not in dropped], dtype=np.int64)


def drone_errors(
    positions: np.ndarray, references: np.ndarray, groups: list[np.ndarray]
) -> np.ndarray:
    """(Na,) individual formation error (m) of every planned drone, NaN for the others.

    Within each group, ``||(p_i - p^r_i) - median_j (p_j - p^r_j)||``: the common lag of a
    group behind a moving anchor is not an individual error.
    """
    out = np.full(positions.shape[0], np.nan)
    for drones in groups:
        if drones.size == 0:
            continue
        e = positions[drones] - references[drones]
        out[drones] = np.linalg.norm(e - np.median(e, axis=0), axis=1)
    return out


def stuck_drones(history: list[np.ndarray], tolerance: np.ndarray) -> np.ndarray:
    """Drones whose error (rows of ``history``, one per check, oldest first) was above
    ``tolerance`` (Na,) m at the last :data:`STUCK_CHECKS` checks without shrinking below
    :data:`STUCK_SHRINK` of the one before."""
    if len(history) < STUCK_CHECKS:
        return np.zeros(0, dtype=np.int64)
    h = np.stack(history[-STUCK_CHECKS:])
    with np.errstate(invalid="ignore"):
        large = np.all(h > tolerance, axis=0)
        flat = np.all(h[1:] > STUCK_SHRINK * h[:-1], axis=0)
    return np.flatnonzero(large & flat)


def coast_references(
    refs: AnchoredReferences, estimates: np.ndarray, lost: np.ndarray
) -> tuple[AnchoredReferences, np.ndarray]:
    """References with every drone anchored to a set holding a ``lost`` target (Nb,) bool
    turned into a world reference at the estimated anchor (the set's centroid of
    ``estimates`` (Nb, d)) plus its offset.

    Returns
    -------
    references : AnchoredReferences
    moved : (Na,) bool
        The drones whose references changed.
    """
    idx = np.asarray(refs.anchor_index)
    hit = [s for s, members in enumerate(refs.anchor_sets) if np.any(lost[list(members)])]
    moved = np.isin(idx, hit) & (idx != WORLD)
    if not moved.any():
        return refs, moved
    points = np.array(refs.world_points, copy=True)
    points[moved] = refs.anchor_positions(estimates)[moved]
    new_idx = np.where(moved, WORLD, idx)
    gps = None if refs.gps is None else np.asarray(refs.gps) & ~moved
    return replace(refs, anchor_index=new_idx, world_points=points, gps=gps), moved


def search_ring(centre: np.ndarray, n: int, radius: float, t: float, altitude: float) -> np.ndarray:
    """(n, 3) points (m) evenly on a horizontal ring of ``radius`` m round ``centre`` at
    ``altitude`` m above it, turning at :data:`SEARCH_SPEED` m/s (angle at time ``t`` s):
    the drones sweep the disc the lost target most likely is in."""
    a = SEARCH_SPEED * t / max(radius, 1e-9) + 2.0 * np.pi * np.arange(n) / max(n, 1)
    ring = np.column_stack([radius * np.cos(a), radius * np.sin(a), np.full(n, altitude)])
    return np.asarray(centre, dtype=float)[None, :] + ring


def lift_plan(plan: Plan, active: np.ndarray, n: int, hold: np.ndarray) -> Plan:
    """A plan built on the ``active`` drones (indices into the swarm of ``n``) as a plan of
    the whole swarm: group drone indices mapped back; every other drone gets a world
    reference at its ``hold`` position (n, d), metres."""
    active = np.asarray(active, dtype=np.int64)
    refs = plan.references
    offsets = np.zeros((n, refs.offsets.shape[1]))
    offsets[active] = refs.offsets
    idx = np.full(n, WORLD, dtype=np.int64)
    idx[active] = refs.anchor_index
    points = np.array(hold, dtype=float, copy=True)
    points[active] = refs.world_points
    gps = None
    if refs.gps is not None:
        gps = np.zeros(n, dtype=bool)
        gps[active] = refs.gps
    lifted = AnchoredReferences(offsets, idx, points, refs.anchor_sets, gps)
    groups = tuple(replace(g, drones=active[g.drones]) for g in plan.groups)
    return Plan(groups, lifted, plan.spacing)

"""The supervisor of the middle layer: checks the swarm every Δt and corrects it (paper §3.2).

:class:`Supervisor` owns the middle layer's state: the intent in force, the plan, the live
references it hands to the inner loop, the target clustering with its cooldown, the search
(planner, detection) and the milestones of the run.  Its methods are the paper's steps:

* :meth:`Supervisor.apply_intent` -- a new intent: plan it (one planner per mode);
* :meth:`Supervisor.begin_check` / :meth:`Supervisor.conclude_check` -- a check at
  ``t_k``: observe, ask a :class:`~uavgent.middle.verifier.Verifier` (which may answer
  later), and on *correct* re-ground, re-cluster, rebalance and re-plan;
* :meth:`Supervisor.between_checks` -- every step between checks: local re-anchoring of
  tracking drones (Phase II), search waypoints, scans and the rally at a detection.

It records every decision and its reason through an :class:`EventRecorder` and never
touches the clock, the interpreter or the LLM call scheduling (those are the run loop's).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from uavgent.formations import formation_offsets
from uavgent.inner.graph import RadiusGraph, is_anchored
from uavgent.inner.reanchoring import local_reassignment
from uavgent.inner.references import AnchoredReferences
from uavgent.inner.world import WorldState
from uavgent.intent import Intent
from uavgent.middle.plans import (
    OffsetsFn,
    Plan,
    build_plan,
    cluster_targets,
    hold_plan,
    rally_plan,
    tracked_targets,
    world_plan,
)
from uavgent.middle.search import SearchConfig, SearchPlanner
from uavgent.middle.verifier import Decision, DecisionKind, Observation

__all__ = [
    "FORMED_TOLERANCE",
    "CheckRequest",
    "EventRecorder",
    "PlanError",
    "Supervisor",
    "SupervisorConfig",
]

FORMED_TOLERANCE = 0.25
"""A group is *formed* when its formation RMSE is under this many spacings."""


class EventRecorder(Protocol):
    """Where the supervisor records what it does: ``record(t, kind, **data)``."""

    def record(self, t: float, kind: str, **data): ...


class PlanError(ValueError):
    """A valid intent this swarm cannot fly (e.g. a search altitude above the sensing range)."""


@dataclass(frozen=True)
class SupervisorConfig:
    """Supervisor settings (metres and seconds).

    Attributes
    ----------
    check_period : float
        Δt between checks (s).
    split_distance : float
        Targets of one group farther apart than this (single linkage) are split (m).
    merge_distance : float
        Groups whose targets come closer than this are merged (m); ``< split_distance``.
    cooldown : float
        Least time between two structural changes (split/merge) (s).
    formation_tolerance : float
        Reference shape error that triggers a correction, in units of the spacing.
    stuck_tolerance : float
        Formation error of the drones themselves, in units of the spacing, that triggers a
        correction when it did not shrink since the previous check.
    default_altitude : float
        Altitude above the anchor when the intent gives none (m).
    """

    check_period: float = 5.0
    split_distance: float = 25.0
    merge_distance: float = 12.0
    cooldown: float = 8.0
    formation_tolerance: float = 0.35
    stuck_tolerance: float = 1.0
    default_altitude: float = 10.0

    def __post_init__(self) -> None:
        if not self.check_period > 0:
            raise ValueError(f"check_period must be > 0 s, got {self.check_period}")
        if not 0 < self.merge_distance < self.split_distance:
            raise ValueError("need 0 < merge_distance < split_distance")


@dataclass(frozen=True)
class CheckRequest:
    """A check that needs a verifier: what it sees, and the plan it judges.

    The decision may arrive later (``realtime`` clock); :meth:`Supervisor.conclude_check`
    drops it when the intent or plan changed in the meantime.
    """

    intent: Intent
    plan: Plan
    obs: Observation
    clusters: tuple[tuple[int, ...], ...]


class Supervisor:
    """The middle layer of one swarm (see the module docstring).

    Parameters
    ----------
    config : SupervisorConfig
    search : SearchConfig
    target_names : tuple of str
    start : (Na, 3) float, metres
        Drone start positions: the first references hold them.
    graph : callable
        ``graph(state, references) -> RadiusGraph``: the inner loop's radius graph (used to
        find drones that observe no target).
    radius : float
        Observation radius ``r`` of a drone (m), for local re-anchoring.
    events : EventRecorder
    rng : numpy Generator
        Search randomness (scans, random waypoints).
    formation : callable, optional
        Formation generator ``offsets(shape, n, spacing, altitude) -> (n, 3)``; the embedded
        :func:`~uavgent.formations.formation_offsets` by default.
    """

    def __init__(
        self,
        config: SupervisorConfig,
        search: SearchConfig,
        target_names: tuple[str, ...],
        start: np.ndarray,
        graph: Callable[[WorldState, AnchoredReferences], RadiusGraph],
        radius: float,
        events: EventRecorder,
        rng: np.random.Generator,
        formation: OffsetsFn | None = None,
    ) -> None:
        self.config = config
        self.search_config = search
        self.names = tuple(target_names)
        self.n_drones = int(np.asarray(start).shape[0])
        self.graph = graph
        self.radius = float(radius)
        self.events = events
        self.rng = rng
        self.formation = formation or formation_offsets
        self.intent: Intent | None = None
        self.plan: Plan | None = None
        self.ref_version = 0
        self._refs = AnchoredReferences.world(np.asarray(start, dtype=float))
        self.clusters: tuple[tuple[int, ...], ...] = ()
        self.last_structure_change = -np.inf
        self.planner: SearchPlanner | None = None
        self.detected: dict | None = None
        self.checks = 0
        self.corrections = 0
        self.coverage: list[list[float]] = []
        self.milestones: list[tuple[str, float]] = []
        self.region_history: list[tuple[float, np.ndarray]] = []
        self._awaiting: str | None = None
        self._split_time = np.inf
        self._next_scan = 0.0
        # one planner / between-check step per mode, chosen once
        self._planners = {
            "track": self._plan_track,
            "stationary": self._plan_stationary,
            "search": self._plan_search,
        }
        self._steps = {"track": self._reanchor, "search": self._search_step}

    # -- state handed to the other layers ------------------------------------------------
    @property
    def refs(self) -> AnchoredReferences:
        """The references the inner loop tracks now."""
        return self._refs

    @refs.setter
    def refs(self, value: AnchoredReferences) -> None:
        self._refs = value
        self.ref_version += 1

    def current_groups(self) -> tuple[tuple[str, ...], ...]:
        """The live grouping of targets by name ("group 2" for the interpreter)."""
        return tuple(tuple(self.names[t] for t in c) for c in self.clusters)

    def labels(self) -> np.ndarray:
        """(Na,) colour label of each drone: the first target of its anchor, else its group."""
        idx = np.asarray(self.refs.anchor_index)
        out = np.full(idx.size, -1, dtype=np.int64)
        for s, members in enumerate(self.refs.anchor_sets):
            out[idx == s] = members[0] if len(members) == 1 else 100 + s
        if self.plan is not None and np.all(idx < 0):
            out = self.plan.group_of_drone()
        return out

    def group_summary(self) -> list[dict]:
        """Targets, formation and size of every planned group."""
        if self.plan is None:
            return []
        return [
            {
                "targets": [self.names[t] for t in g.targets],
                "formation": g.formation,
                "size": int(g.drones.size),
            }
            for g in self.plan.groups
        ]

    def _named(self, clusters) -> list[list[str]]:
        return [[self.names[t] for t in c] for c in clusters]

    # -- a new intent --------------------------------------------------------------------
    def apply_intent(self, state: WorldState, intent: Intent, reason: str) -> None:
        """Make ``intent`` the one in force and plan it.

        Raises
        ------
        PlanError
            The swarm cannot fly it; the previous intent and plan stay in force.
        """
        saved = (self.intent, self.plan, self.clusters, self.planner)
        saved_refs = self.refs
        fresh = self.intent is None or intent.mode != self.intent.mode
        self.intent = intent
        if fresh:
            self.clusters = ()
        try:
            self.replan(state, reason=reason)
        except ValueError as err:
            self.intent, self.plan, self.clusters, self.planner = saved
            self.refs = saved_refs
            raise PlanError(str(err)) from err
        self._awaiting = "formed" if not self.milestones else "reformed"

    def replan(self, state: WorldState, reason: str, clusters=None) -> None:
        """Plan the intent in force on the current observations (one planner per mode)."""
        assert self.intent is not None
        if self._planners[self.intent.mode](state, clusters) is None:
            return  # the search planner set waypoint references itself
        self.refs = self.plan.references
        self._rendezvous(state)
        self.events.record(state.t, "plan", reason=reason, groups=self.group_summary())

    def _cluster(self, state: WorldState) -> tuple[tuple[int, ...], ...]:
        cfg = self.config
        return cluster_targets(
            state.target_positions,
            self.clusters,
            tracked_targets(self.intent, self.names),
            cfg.split_distance,
            cfg.merge_distance,
        )

    def _plan_track(self, state: WorldState, clusters) -> Plan:
        clusters = self._cluster(state) if clusters is None else clusters
        if clusters != self.clusters:
            if self.clusters:
                kind = "split" if len(clusters) > len(self.clusters) else "merge"
                self.events.record(
                    state.t, kind, before=self._named(self.clusters), after=self._named(clusters)
                )
            self.last_structure_change = state.t
            self.clusters = clusters
        p, q = state.drone_positions, state.target_positions
        self.plan = build_plan(
            self.intent, self.clusters, p, q, self.names, self.config, self.formation
        )
        return self.plan

    def _plan_stationary(self, state: WorldState, clusters) -> Plan:
        intent, p = self.intent, state.drone_positions
        if intent.hold_position and self.plan is not None:
            self.plan = hold_plan(self.plan, state.target_positions)
        else:
            shape = (intent.groups[0].formation if intent.groups else None) or intent.formation
            self.plan = world_plan(intent, p.mean(axis=0), shape, p, self.config, self.formation)
        self.clusters = ()
        return self.plan

    def _plan_search(self, state: WorldState, clusters) -> Plan | None:
        if self.detected is not None:
            self.plan = rally_plan(
                self.intent,
                self.detected["location"],
                state.drone_positions,
                self.config,
                self.formation,
            )
            return self.plan
        self._start_search(state)
        return None

    def _rendezvous(self, state: WorldState) -> None:
        """GPS edge for tracking drones that observe no target, directly or via neighbours.

        The supervisor broadcasts target estimates; a drone whose component of the radius
        graph holds no target would otherwise have no anchor (``E_a E_a^T`` singular) and
        never reach its group.  Re-evaluated at every check.
        """
        if self.intent is None or self.intent.mode != "track":
            return
        base = self.refs.with_gps(None)
        lost = ~is_anchored(self.graph(state, base))
        before = self.refs.gps
        self.refs = base.with_gps(lost if lost.any() else None)
        was = np.flatnonzero(before) if before is not None else np.zeros(0, dtype=int)
        now = np.flatnonzero(lost)
        if not np.array_equal(was, now):
            self.events.record(
                state.t,
                "rendezvous",
                drones=now.tolist(),
                reason="observe no target: guided by broadcast target estimate",
            )

    # -- a check -------------------------------------------------------------------------
    def begin_check(self, state: WorldState) -> Decision | CheckRequest | None:
        """Start the check at ``state.t`` (paper eq. 3).

        Returns None with no intent, a :class:`Decision` the supervisor took itself (search
        progress, a regrouping deferred by the cooldown) -- already applied -- or a
        :class:`CheckRequest` for the verifier, to be answered through
        :meth:`conclude_check`.
        """
        if self.intent is None:
            return None
        self.checks += 1
        t, intent = state.t, self.intent
        if intent.mode == "search" and self.detected is None:
            return self._check_search(state)
        clusters = self.clusters
        if intent.mode == "track":
            clusters = self._cluster(state)
            wait = self.config.cooldown - (t - self.last_structure_change)
            if clusters != self.clusters and wait > 0:
                d = Decision(
                    DecisionKind.DEFERRED,
                    f"regrouping {self._named(self.clusters)} -> "
                    f"{self._named(clusters)} deferred: cooldown {wait:.1f} s left",
                    {"clusters": self._named(clusters)},
                )
                self._record_check(t, d)
                return d
        obs = Observation(t, state.drone_positions, state.target_positions, self.names, self.refs)
        return CheckRequest(intent, self.plan, obs, clusters)

    def _record_check(self, t: float, d: Decision, checked_at: float | None = None) -> None:
        extra = {} if checked_at is None else {"checked_at": round(checked_at, 4)}
        self.events.record(
            t,
            "check",
            decision="correct" if d.correct else "consistent",
            finding=d.kind.value,
            reason=d.reason,
            source=str(d.source),
            findings=d.findings,
            **extra,
        )

    def conclude_check(self, state: WorldState, decision: Decision, req: CheckRequest) -> Decision:
        """Apply the verifier's ``decision`` on ``req`` at ``state.t``: correct or carry on."""
        t, intent = state.t, self.intent
        clusters = req.clusters
        self._record_check(t, decision, checked_at=req.obs.t)
        if req.intent is not intent or req.plan is not self.plan:
            self.events.record(
                t,
                "check_stale",
                reason="the intent or plan changed while "
                "the check was running; decision not applied",
            )
            return decision
        if decision.correct:
            self.corrections += 1
            since = t - self._split_time
            if since >= 0.5 * self.config.check_period and not any(
                m[0] == "after-split" for m in self.milestones
            ):
                # the degraded formation just before the supervisor corrects it
                self.milestones.append(("after-split", t))
            if intent.mode == "track" and req.obs.t != t:
                clusters = None  # answer arrived later: re-cluster on current estimates
            self.replan(
                state,
                reason=f"correction: {decision.reason}",
                clusters=clusters if intent.mode == "track" else None,
            )
            self.events.record(t, "correction", reason=decision.reason, groups=self.group_summary())
            if self._awaiting is None:
                self._awaiting = "corrected"
        else:
            self._rendezvous(state)
            rmse = decision.findings.get("formation_rmse_m", [])
            spacing = req.plan.spacing if req.plan is not None else intent.spacing
            if self._awaiting and rmse and max(rmse) < FORMED_TOLERANCE * spacing:
                self.milestones.append((self._awaiting, t))
                self.events.record(t, "formed", moment=self._awaiting, rmse_m=rmse)
                self._awaiting = None
        return decision

    # -- search --------------------------------------------------------------------------
    def _start_search(self, state: WorldState) -> None:
        intent = self.intent
        alt = intent.altitude if intent.altitude is not None else self.config.default_altitude
        everyone = np.arange(self.n_drones)
        self.planner = SearchPlanner(
            intent.search_region, self.n_drones, alt, self.search_config, self.rng
        )
        self.region_history.append((state.t, self.planner.region.vertices_array()))
        wps = self.planner.assign(everyone, state.drone_positions)
        self._set_waypoint_refs(everyone)
        self.plan = None
        self.events.record(
            state.t,
            "search_started",
            cells=len(self.planner.cells),
            footprint_m=round(self.planner.footprint, 2),
            waypoints=np.round(wps, 2),
        )

    def _check_search(self, state: WorldState) -> Decision:
        pl, t = self.planner, state.t
        self.coverage.append([round(t, 3), round(pl.fraction_cleared, 4)])
        if not pl.region_cleared:
            d = Decision(
                DecisionKind.CONSISTENT,
                f"search progressing: {100 * pl.fraction_cleared:.0f}% cleared",
                {"fraction_cleared": pl.fraction_cleared},
            )
        elif pl.expand():
            everyone = np.arange(self.n_drones)
            pl.assign(everyone, state.drone_positions)
            self._set_waypoint_refs(everyone)
            reason = (
                f"region cleared without detection: expanded x"
                f"{self.search_config.expansion_factor} to "
                f"{[round(v, 1) for v in pl.region.bounds()]}"
            )
            self.corrections += 1
            self.milestones.append(("expanded", t))
            self.region_history.append((t, pl.region.vertices_array()))
            self.events.record(
                t,
                "region_expanded",
                reason=reason,
                bounds=list(pl.region.bounds()),
                cells=len(pl.cells),
            )
            d = Decision(
                DecisionKind.REGION_CLEARED, reason, {"fraction_cleared": pl.fraction_cleared}
            )
        else:
            d = Decision(
                DecisionKind.CONSISTENT,
                "region cleared, no expansion left: holding",
                {"fraction_cleared": 1.0},
            )
        self._record_check(t, d)
        return d

    def _set_waypoint_refs(self, drones: np.ndarray) -> None:
        wp = self.planner.waypoints
        pts = np.array(self.refs.world_points, copy=True)
        if not np.all(self.refs.world_anchored):
            pts = self.refs.positions(np.zeros((len(self.names), 3)))
        pts[drones, :2] = wp[drones]
        pts[drones, 2] = self.planner.altitude
        self.refs = AnchoredReferences.world(pts)

    # -- between checks ------------------------------------------------------------------
    def between_checks(self, state: WorldState) -> None:
        """The steps between two checks for the mode in force (none for stationary)."""
        if self.intent is None:
            return
        step = self._steps.get(self.intent.mode)
        if step is not None:
            step(state)

    def _reanchor(self, state: WorldState) -> None:
        refs, moves = local_reassignment(
            self.refs,
            state.drone_positions,
            state.target_positions,
            self.radius,
            self.config.split_distance,
            3.0 * (self.plan.spacing if self.plan is not None else self.intent.spacing),
        )
        if moves:
            self.refs = refs
            self._split_time = min(self._split_time, state.t)
            self.events.record(
                state.t,
                "local_reassignment",
                moves=[
                    {"drone": d, "from": [self.names[t] for t in s], "to": self.names[g]}
                    for d, s, g in moves
                ],
            )

    def _search_step(self, state: WorldState) -> None:
        if self.detected is not None or self.planner is None:
            return
        pl, p = self.planner, state.drone_positions
        done = np.flatnonzero(pl.arrived(p))
        scanning = done
        if state.t + 1e-9 >= self._next_scan:
            self._next_scan = state.t + self.search_config.scan_period
            scanning = np.arange(p.shape[0])
        if scanning.size:
            if self._scan(state, scanning):
                return
            pl.update_coverage(p[scanning])
        if done.size:
            for i in done:
                self.events.record(
                    state.t, "clear", drone=int(i), waypoint=np.round(pl.waypoints[i], 2)
                )
            pl.assign(done, p)
            pl.reassignments += int(done.size)
            self._set_waypoint_refs(done)

    def _scan(self, state: WorldState, drones: np.ndarray) -> bool:
        """Scan with ``drones``; on a detection rally the swarm and return True."""
        pl, p = self.planner, state.drone_positions
        for k, name in enumerate(self.names):
            hits = drones[pl.scan(p[drones], state.target_positions[k])]
            if hits.size:
                loc = state.target_positions[k].copy()
                self.detected = {
                    "t": state.t,
                    "drone": int(hits[0]),
                    "target": name,
                    "location": loc,
                }
                self.events.record(
                    state.t,
                    "detection",
                    drone=int(hits[0]),
                    target=name,
                    location=np.round(loc, 2),
                )
                self.milestones.append(("detection", state.t))
                self.replan(state, reason=f"detection of {name}: rally")
                self._awaiting = "encircled"
                return True
        return False

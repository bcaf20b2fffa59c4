"""The supervisor of the middle layer: checks the swarm every Δt and corrects it (paper §3.2).

:class:`Supervisor` owns the middle layer's state: the intent in force, the plan, the live
references it hands to the inner loop, the target clustering with its cooldown, the search
(planner, detection) and the milestones of the run.  Its methods are the paper's steps:

* :meth:`Supervisor.apply_intent` -- a new intent: plan it (one planner per mode);
* :meth:`Supervisor.begin_check` / :meth:`Supervisor.conclude_check` -- a check at
  ``t_k``: observe, ask a :class:`~uavgent.middle.verifier.Verifier` (which may answer
  later), and on *correct* re-ground, re-cluster, rebalance and re-plan;
* :meth:`Supervisor.between_checks` -- every step between checks: local re-anchoring of
  tracking drones (Phase II), search waypoints, scans and the rally at a detection;
* :meth:`Supervisor.observe` -- every step, when the run delivers sensor readings: the
  heartbeat of every drone, the filtered target estimates, and the handling of a lost target
  (tracked on its last estimate, searched for, re-acquired).  At a check, drones that stopped
  reporting or are stuck are dropped from the plan and the rest re-form
  (:mod:`uavgent.middle.faults`).

It records every decision and its reason through an :class:`EventRecorder` and never
touches the clock, the interpreter or the LLM call scheduling (those are the run loop's).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from enum import StrEnum
from typing import Protocol

import numpy as np

from uavgent.formations import formation_offsets
from uavgent.inner.graph import RadiusGraph, is_anchored
from uavgent.inner.reanchoring import diverged_sets, local_reassignment
from uavgent.inner.references import AnchoredReferences
from uavgent.inner.world import Faults, Readings, WorldState
from uavgent.intent import Intent
from uavgent.middle.faults import (
    TargetTracks,
    TrackStatus,
    coast_references,
    drone_errors,
    lift_plan,
    search_ring,
    silent_drones,
    stuck_drones,
    update_tracks,
)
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
from uavgent.theory.bounds import discrete_max_checking_period

__all__ = [
    "FORMED_TOLERANCE",
    "CheckPeriodSource",
    "CheckRequest",
    "CheckSchedule",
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


class CheckPeriodSource(StrEnum):
    """Where the period to the next check comes from."""

    FIXED = "fixed"
    THEORY = "theory"


@dataclass(frozen=True)
class CheckSchedule:
    """The period chosen at a check and what it was chosen from (metres, seconds).

    Attributes
    ----------
    t : float
        Time of the check (s).
    period : float
        Seconds to the next check.
    source : CheckPeriodSource
    feasible : bool or None
        Whether some period met the tolerance (None: not computed, fixed or no edges).
    raw : float or None
        The largest feasible period before clamping (``inf``: any period; None: not computed).
    inputs : dict
        ``λ_k``, ``λ_max``, ``||e(t_k^+)||``, ``w̄``, ``δ_z``, ``ε_z``, gain, step.
    """

    t: float
    period: float
    source: CheckPeriodSource
    feasible: bool | None = None
    raw: float | None = None
    inputs: dict = field(default_factory=dict)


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
    heartbeat_timeout : float or None
        A drone whose last state message is this old (s) has failed; None: 2 check periods.
    lost_track_time : float or None
        How long (s) a lost target is tracked on its extrapolated last estimate before the
        local search starts; None: 2 check periods.
    lost_search_radius : float or None
        Radius (m) of the ring searched round a lost target's last estimate; None: the
        observation radius ``r``.
    period_source : CheckPeriodSource
        ``FIXED``: every check ``check_period`` after the last; ``THEORY`` (scenario
        ``check_period = "auto"``): each check chooses the next period from the bound
        (:meth:`Supervisor.schedule_check`); ``check_period`` is then the period used when
        there is nothing to compute it from (no intent, no edges).
    min_check_period, max_check_period : float
        Clamp (s) of a theory-chosen period; an infeasible tolerance checks at the minimum.
    """

    check_period: float = 5.0
    split_distance: float = 25.0
    merge_distance: float = 12.0
    cooldown: float = 8.0
    formation_tolerance: float = 0.35
    stuck_tolerance: float = 1.0
    default_altitude: float = 10.0
    heartbeat_timeout: float | None = None
    lost_track_time: float | None = None
    lost_search_radius: float | None = None
    period_source: CheckPeriodSource = CheckPeriodSource.FIXED
    min_check_period: float = 2.0
    max_check_period: float = 5.0

    @property
    def heartbeat(self) -> float:
        """Heartbeat timeout in force (s)."""
        return 2.0 * self.check_period if self.heartbeat_timeout is None else self.heartbeat_timeout

    @property
    def coast_time(self) -> float:
        """Coasting time of a lost target in force (s)."""
        return 2.0 * self.check_period if self.lost_track_time is None else self.lost_track_time

    def __post_init__(self) -> None:
        if not self.check_period > 0:
            raise ValueError(f"check_period must be > 0 s, got {self.check_period}")
        object.__setattr__(self, "period_source", CheckPeriodSource(self.period_source))
        if not 0 < self.min_check_period <= self.max_check_period:
            raise ValueError(
                f"need 0 < min_check_period <= max_check_period, got {self.min_check_period} "
                f"and {self.max_check_period} s"
            )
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
        self.schedules: list[CheckSchedule] = []
        self.coverage: list[list[float]] = []
        self.milestones: list[tuple[str, float]] = []
        self.region_history: list[tuple[float, np.ndarray]] = []
        self._awaiting: str | None = None
        self._split_time = np.inf
        self._next_scan = 0.0
        # faults (only fed when the run delivers readings, see observe())
        self.dropped: dict[int, str] = {}
        self._last_report: np.ndarray | None = None
        self._last_position = np.array(start, dtype=float, copy=True)
        self.tracks: TargetTracks | None = None
        self._track_refs: AnchoredReferences | None = None
        self._coast_version = -1
        self._errors: list[np.ndarray] = []
        self._error_t = -np.inf
        self._lost_since: dict[int, float] = {}
        # one planner / between-check step per mode, chosen once
        self._planners = {
            "track": self._plan_track,
            "stationary": self._plan_stationary,
            "search": self._plan_search,
        }
        self._steps = {"track": self._reanchor, "search": self._search_step}
        self._labels: tuple | None = None  # (references, plan, labels) of the last labels()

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
        """(Na,) colour label of each drone: the first target of its anchor, else its group.

        A new array each call; computed again only when the references or the plan are new
        objects (both are immutable: the run records the labels at every frame)."""
        last = self._labels
        if last is not None and last[0] is self.refs and last[1] is self.plan:
            return last[2].copy()
        out = self._compute_labels()
        self._labels = (self.refs, self.plan, out)
        return out.copy()

    def _compute_labels(self) -> np.ndarray:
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
        q = state.target_positions
        self.plan = self._fit(
            state,
            lambda p: build_plan(
                self.intent, self.clusters, p, q, self.names, self.config, self.formation
            ),
        )
        return self.plan

    def _plan_stationary(self, state: WorldState, clusters) -> Plan:
        intent = self.intent
        if intent.hold_position and self.plan is not None:
            self.plan = hold_plan(self.plan, state.target_positions, intent.altitude)
        else:
            shape = (intent.groups[0].formation if intent.groups else None) or intent.formation
            self.plan = self._fit(
                state,
                lambda p: world_plan(intent, p.mean(axis=0), shape, p, self.config, self.formation),
            )
        self.clusters = ()
        return self.plan

    def _plan_search(self, state: WorldState, clusters) -> Plan | None:
        if self.detected is not None:
            self.plan = self._fit(
                state,
                lambda p: rally_plan(
                    self.intent, self.detected["location"], p, self.config, self.formation
                ),
            )
            return self.plan
        self._start_search(state)
        return None

    def active_drones(self) -> np.ndarray:
        """Indices of the drones still in the plan (not dropped as failed or stuck)."""
        if not self.dropped:
            return np.arange(self.n_drones)
        return np.array([i for i in range(self.n_drones) if i not in self.dropped], dtype=int)

    def _fit(self, state: WorldState, build: Callable[[np.ndarray], Plan]) -> Plan:
        """``build(positions)`` on the drones still in the plan, lifted to the whole swarm
        (dropped drones hold where they were last seen)."""
        if not self.dropped:
            return build(state.drone_positions)
        active = self.active_drones()
        if active.size == 0:
            raise ValueError("no drone is left to fly the plan")
        plan = build(state.drone_positions[active])
        return lift_plan(plan, active, self.n_drones, state.drone_positions)

    def _rendezvous(self, state: WorldState) -> None:
        """GPS edge for tracking drones that observe no target, directly or via neighbours.

        The supervisor broadcasts target estimates; a drone whose component of the radius
        graph holds no target would otherwise have no anchor (``E_a E_a^T`` singular) and
        never reach its group.  Re-evaluated at every check.
        """
        if self.intent is None or self.intent.mode != "track":
            return
        # without a GPS mask the references are already ``with_gps(None)`` in every field:
        # pass the object itself, so that the radius graph of this state is asked of the
        # world with the references it already holds (one graph, not three, per check)
        base = self.refs if self.refs.gps is None else self.refs.with_gps(None)
        if self.dropped:  # dropped drones anchor nobody
            f = Faults.none(self.n_drones, len(self.names))
            failed = np.zeros(self.n_drones, dtype=bool)
            failed[list(self.dropped)] = True
            f = Faults(failed, f.frozen, f.deaf, f.hidden, f.noise_std)
            state = WorldState(state.t, state.drone_positions, state.target_positions, faults=f)
        lost = ~is_anchored(self.graph(state, base)) & ~base.world_anchored
        before = self.refs.gps
        gps = lost if lost.any() else None
        if (before is None) == (gps is None) and (gps is None or np.array_equal(before, gps)):
            # the same references again: a new version, but the same object (its radius graph
            # and the compiled step's binding are kept; references are immutable)
            self.ref_version += 1
        else:
            self.refs = base.with_gps(gps)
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
        lost_drones = self._drone_faults(state)
        if lost_drones is not None:
            return lost_drones
        if intent.mode == "search" and self.detected is None:
            return self._check_search(state)
        lost = self._lost_tracked()
        if lost:
            d = Decision(
                DecisionKind.DEFERRED,
                f"{', '.join(lost)} lost: regrouping deferred until re-acquired",
                {"lost": lost},
            )
            self._record_check(t, d)
            return d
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

    # -- check scheduling ----------------------------------------------------------------
    def _tolerance_spacing(self) -> float:
        """The smallest spacing (m) of the plan's groups (the intent's without a plan)."""
        plan = self.plan
        if plan is not None:
            sizes = [plan.group_spacing(g) for g, grp in enumerate(plan.groups) if grp.drones.size]
            if sizes:
                return float(min(sizes))
        return float(self.intent.spacing) if self.intent is not None else 2.0

    def grounding_tolerances(self, n_edges: int) -> tuple[float, float]:
        """Edge tolerance ``δ_z`` and grounding error ``ε_z`` (m, stacked over ``n_edges``).

        From the tolerances the verifier holds the intent to, per edge in units of the
        spacing ``s``: a reference whose shape is off by more than ``formation_tolerance · s``
        is corrected at a check, so the enforced reference is within ``ε = formation_tolerance
        · s`` of the intent (the grounding error, Corollary LLM_accuracy); a formation off by
        more than ``stuck_tolerance · s`` and not converging is corrected, so that is the
        tolerance ``δ`` the drones must meet by the next check.  Stacked: ``· sqrt(m)``.
        """
        c = self._tolerance_spacing() * math.sqrt(max(int(n_edges), 1))
        return self.config.stuck_tolerance * c, self.config.formation_tolerance * c

    def schedule_check(self, t: float, prediction, gain: float, step: float) -> CheckSchedule:
        """Choose the period to the next check at the check at ``t`` (s) and record it.

        ``FIXED``: ``check_period``.  ``THEORY``: the largest period for which the bound
        exact for the simulated loop (steps of ``step`` s, gain ``gain`` 1/s) keeps the
        formation within ``δ_z`` of the intent at the next check, from the interval's
        ``prediction`` (:class:`~uavgent.theory.monitor.IntervalPrediction`: ``λ_k``,
        ``λ_max``, ``||e(t_k^+)||``, ``w̄``, edges; None when the graph has no edge) and
        :meth:`grounding_tolerances`, clamped to ``[min_check_period, max_check_period]``.
        No feasible period: a ``check_period_infeasible`` event and the minimum.  Every
        choice is a ``check_period`` event with its inputs.
        """
        cfg = self.config
        if cfg.period_source is CheckPeriodSource.FIXED:
            sched = CheckSchedule(t, cfg.check_period, CheckPeriodSource.FIXED)
            self.schedules.append(sched)
            return sched
        lo, hi = cfg.min_check_period, cfg.max_check_period
        if prediction is None or self.intent is None:
            sched = CheckSchedule(t, min(max(cfg.check_period, lo), hi), CheckPeriodSource.THEORY)
            self.schedules.append(sched)
            self.events.record(t, "check_period", period_s=sched.period, reason="no edges")
            return sched
        p = prediction
        dz, ez = self.grounding_tolerances(p.n_edges)
        inputs = {
            "lambda_k": round(p.lam, 6),
            "lambda_max": round(p.lam_max, 6),
            "e_plus_m": round(p.e_plus, 5),
            "w_bar": round(p.w_bar, 5),
            "delta_z_m": round(dz, 4),
            "eps_z_m": round(ez, 4),
            "gain": gain,
            "step_s": round(step, 6),
        }
        try:
            raw = discrete_max_checking_period(
                dz, ez, p.lam, p.lam_max, p.w_bar, p.e_plus, step, gain, horizon=hi
            )
            feasible = True
        except ValueError as err:
            raw, feasible = 0.0, False
            self.events.record(t, "check_period_infeasible", reason=str(err), period_s=lo, **inputs)
        period = min(max(raw, lo), hi)
        sched = CheckSchedule(t, period, CheckPeriodSource.THEORY, feasible, raw, inputs)
        self.schedules.append(sched)
        self.events.record(
            t,
            "check_period",
            period_s=round(period, 4),
            unclamped_s=None if math.isinf(raw) else round(raw, 4),
            feasible=feasible,
            **inputs,
        )
        return sched

    def check_period_summary(self) -> dict:
        """``{"source", "min_s", "max_s", "mean_s"}`` over the periods chosen (s)."""
        cfg = self.config
        periods = [s.period for s in self.schedules] or [cfg.check_period]
        return {
            "source": cfg.period_source.value,
            "min_s": round(min(periods), 4),
            "max_s": round(max(periods), 4),
            "mean_s": round(float(np.mean(periods)), 4),
            "infeasible": sum(s.feasible is False for s in self.schedules),
            "clamp_s": [cfg.min_check_period, cfg.max_check_period]
            if cfg.period_source is CheckPeriodSource.THEORY
            else None,
        }

    # -- search --------------------------------------------------------------------------
    def _start_search(self, state: WorldState) -> None:
        intent = self.intent
        alt = intent.altitude if intent.altitude is not None else self.config.default_altitude
        everyone = self.active_drones()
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
            everyone = self.active_drones()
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
        sets = self._refs.anchor_sets
        if not diverged_sets(sets, state.target_positions, self.config.split_distance):
            return  # nothing diverged: local_reassignment keeps the references (every step)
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
        if self.dropped:
            done = np.setdiff1d(done, list(self.dropped))
        scanning = done
        if state.t + 1e-9 >= self._next_scan:
            self._next_scan = state.t + self.search_config.scan_period
            scanning = self.active_drones()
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
        lost = self.tracks.lost if self.tracks is not None else np.zeros(len(self.names), bool)
        for k, name in enumerate(self.names):
            if lost[k]:
                continue  # no sensor sees it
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

    # -- faults --------------------------------------------------------------------------
    def observe(self, readings: Readings) -> WorldState:
        """Take the sensors' ``readings`` at one step; return the supervisor's view.

        Updates the heartbeat of every drone and the target estimates (filtered; a lost
        target coasts, then is held), and handles a lost tracked target: its group follows
        the estimate, then searches a ring round it, and the plan is rebuilt when it is
        re-acquired.  Every step of it is an event with its reason.

        Returns
        -------
        WorldState
            Last reported drone positions, estimated target positions (no faults field:
            the supervisor is not told of faults).
        """
        t = readings.t
        reported = readings.reported
        if self._last_report is None:
            self._last_report = np.full(self.n_drones, t)
        self._last_report[reported] = t
        self._last_position[reported] = readings.drone_positions[reported]
        q = readings.target_positions
        if self.tracks is None:
            start = np.where(np.isfinite(q), q, 0.0)
            self.tracks = TargetTracks.start(t, start)
        self.tracks, changes = update_tracks(
            self.tracks, q, t, self.config.coast_time, readings.target_std
        )
        view = WorldState(t, self._last_position, self.tracks.position)
        for k, old, new in changes:
            self._target_event(view, k, old, new)
        if self.tracks.lost.any() and self.intent is not None and self.intent.mode == "track":
            self._follow_estimates(view)
        elif self._track_refs is not None:
            self._track_refs = None
            if self.intent is not None and self.intent.mode == "track":
                self.replan(view, reason="targets re-acquired: tracking them again")
        return view

    def _target_event(self, state: WorldState, k: int, old: TrackStatus, new: TrackStatus) -> None:
        name, tr, t = self.names[k], self.tracks, state.t
        known = self._is_tracked(k) or (
            self.detected is not None and self.detected["target"] == name
        )
        if not known:
            return
        pos = np.round(tr.position[k], 2)
        if new is TrackStatus.COASTING:
            self.events.record(
                t,
                "target_lost",
                target=name,
                estimate=pos,
                velocity=np.round(tr.velocity[k], 2),
                reason=f"no sensor reports {name}: tracking its last estimate at its last "
                f"velocity for {self.config.coast_time:g} s",
            )
        elif new is TrackStatus.SEARCHING:
            self.events.record(
                t,
                "target_search",
                target=name,
                centre=pos,
                radius_m=round(self._search_radius, 2),
                reason=f"{name} not re-acquired for {self.config.coast_time:g} s: searching a "
                f"ring of {self._search_radius:g} m round its last estimate",
            )
        else:
            lost_for = t - (self._lost_since.get(k, t))
            self.events.record(
                t,
                "target_reacquired",
                target=name,
                estimate=pos,
                reason=f"{name} seen again after {lost_for:.1f} s",
            )
        if new is TrackStatus.COASTING:
            self._lost_since[k] = t

    @property
    def _search_radius(self) -> float:
        r = self.config.lost_search_radius
        return self.radius if r is None else float(r)

    def _is_tracked(self, k: int) -> bool:
        if self.intent is None or self.intent.mode != "track":
            return False
        return k in tracked_targets(self.intent, self.names)

    def _lost_tracked(self) -> list[str]:
        """Names of the tracked targets no sensor sees now (track mode)."""
        if self.tracks is None or self.intent is None or self.intent.mode != "track":
            return []
        return [self.names[k] for k in np.flatnonzero(self.tracks.lost) if self._is_tracked(k)]

    def _follow_estimates(self, state: WorldState) -> None:
        """Drones of a lost target's group: world references on its estimate (coasting) or
        on a turning ring round it (searching), from the tracking references kept aside."""
        if self._track_refs is None or self.ref_version != self._coast_version:
            self._track_refs = self.refs  # the tracking references (a replan may renew them)
        tr = self.tracks
        refs, moved = coast_references(self._track_refs, tr.position, tr.lost)
        searching = np.array([s is TrackStatus.SEARCHING for s in tr.status])
        if moved.any() and searching.any():
            base = self._track_refs
            idx = np.asarray(base.anchor_index)
            points = np.array(refs.world_points, copy=True)
            offsets = np.array(refs.offsets, copy=True)
            for s, members in enumerate(base.anchor_sets):
                if not np.any(searching[list(members)]):
                    continue
                drones = np.flatnonzero(moved & (idx == s))
                if drones.size == 0:
                    continue
                centre = tr.position[list(members)].mean(axis=0)
                alt = float(np.mean(base.offsets[drones, 2]))
                points[drones] = search_ring(
                    np.array([centre[0], centre[1], centre[2]]),
                    drones.size,
                    self._search_radius,
                    state.t,
                    alt,
                )
                offsets[drones] = 0.0
            refs = AnchoredReferences(offsets, refs.anchor_index, points, refs.anchor_sets)
        self.refs = refs
        self._coast_version = self.ref_version

    def _drone_faults(self, state: WorldState) -> Decision | None:
        """Drop drones that stopped reporting (heartbeat) or are stuck; re-form the rest."""
        t = state.t
        failed: list[int] = []
        if self._last_report is not None:
            failed = [
                int(i)
                for i in silent_drones(t, self._last_report, self.config.heartbeat, self.dropped)
            ]
        stuck = self._stuck(state, set(failed))
        if not failed and not stuck:
            return None
        for i in failed:
            age = t - self._last_report[i]
            self.events.record(
                t,
                "drone_failed",
                drone=i,
                last_report_t=round(float(self._last_report[i]), 3),
                reason=f"no state message for {age:.1f} s (heartbeat timeout "
                f"{self.config.heartbeat:g} s)",
            )
            self.dropped[i] = "failed"
        for i, err in stuck:
            self.events.record(
                t,
                "drone_stuck",
                drone=i,
                error_m=round(err, 3),
                reason=f"individual formation error {err:.1f} m not shrinking over the last checks",
            )
            self.dropped[i] = "stuck"
        lost = sorted(failed + [i for i, _ in stuck])
        left = self.active_drones()
        reason = (
            f"drones {lost} dropped ({len(left)} of {self.n_drones} left): rebalance and re-form"
        )
        self.corrections += 1
        self._errors = [
            np.where(np.isin(np.arange(self.n_drones), lost), np.nan, e) for e in self._errors
        ]
        if left.size == 0:
            self.refs = AnchoredReferences.world(state.drone_positions)
            self.plan = None
        elif self.intent.mode == "search" and self.detected is None:
            self._hold_dropped(state)
            if self.planner is not None:
                self.planner.assign(left, state.drone_positions)
                self._set_waypoint_refs(left)
        else:
            self.replan(state, reason=reason, clusters=self.clusters or None)
        self.events.record(t, "recovery", reason=reason, groups=self.group_summary())
        if self._awaiting is None:
            self._awaiting = "reformed"
        d = Decision(DecisionKind.DRONE_LOST, reason, {"dropped": lost, "left": int(left.size)})
        self._record_check(t, d)
        return d

    def _hold_dropped(self, state: WorldState) -> None:
        rows = np.array(sorted(self.dropped), dtype=int)
        held = AnchoredReferences.world(state.drone_positions)
        self.refs = self.refs.replace_rows(rows, held)

    def _stuck(self, state: WorldState, skip: set[int]) -> list[tuple[int, float]]:
        """Drones of the plan with a large individual error that does not shrink."""
        if self.plan is None or (self.intent.mode == "search" and self.detected is None):
            return []
        pr = self.refs.positions(state.target_positions)
        groups = [g.drones for g in self.plan.groups]
        err = drone_errors(state.drone_positions, pr, groups)
        for i in list(self.dropped) + list(skip):
            err[i] = np.nan
        # "not shrinking over the last checks" means checks check_period apart: with
        # theory-chosen (shorter) periods, the history keeps one sample per check_period
        if self._errors and state.t - self._error_t < self.config.check_period - 1e-9:
            return []
        self._error_t = state.t
        self._errors = [*self._errors[-2:], err]
        tol = np.full(self.n_drones, np.inf)
        for g, grp in enumerate(self.plan.groups):
            tol[grp.drones] = self.config.stuck_tolerance * self.plan.group_spacing(g)
        out = [(int(i), float(err[i])) for i in stuck_drones(self._errors, tol)]
        return [(i, e) for i, e in out if i not in skip and i not in self.dropped]

"""A mission run: the three layers on their time scales over one scenario.

Outer layer: operator commands from the scenario timeline are interpreted into an
:class:`~uavgent.intent.Intent` when they are due.  Middle layer: the supervisor checks the
swarm every Δt and corrects it.  Inner layer: the distributed controller runs every step,
with local re-anchoring between checks.  Everything is logged with its sim time.
"""

from __future__ import annotations

import queue
import time
from collections.abc import Callable
from concurrent.futures import Future, ThreadPoolExecutor
from dataclasses import dataclass, field
from typing import Literal

import numpy as np

from uavgent.formations import formation_offsets
from uavgent.inner.graph import is_anchored
from uavgent.inner.references import AnchoredReferences
from uavgent.inner.world import InnerLoop, WorldState
from uavgent.intent import Intent, IntentError, InterpretContext
from uavgent.metrics import (
    centroid_error,
    circle_radius_error,
    formation_error,
    min_separation,
    spacing_cv,
)
from uavgent.middle.search import SearchPlanner
from uavgent.middle.supervisor import (
    Decision,
    Observation,
    Plan,
    RuleVerifier,
    Verifier,
    build_plan,
    cluster_targets,
    hold_plan,
    local_reassignment,
    rally_plan,
    tracked_targets,
    world_plan,
)
from uavgent.outer.interpreter import Interpreter, RuleInterpreter
from uavgent.run.events import EventLog
from uavgent.run.scenario import Scenario
from uavgent.theory.monitor import BoundMonitor

__all__ = ["Clock", "EventSink", "Mission", "RunResult"]

Clock = Literal["lockstep", "realtime"]

FORMED_TOLERANCE = 0.25
"""A group is *formed* when its formation RMSE is under this many spacings."""


class EventSink:
    """Thread-safe buffer for events raised inside LLM calls (drained by the run loop)."""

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


@dataclass
class _Pending:
    """An interpretation or verification call in flight."""

    kind: str
    t_submit: float
    wall_submit: float
    future: Future
    data: dict
    outcome: tuple | None = None


def _timed(fn, *args):
    """Run ``fn(*args)`` returning (result, exception, wall time at completion)."""
    try:
        return fn(*args), None, time.perf_counter()
    except Exception as exc:  # surfaced to the run loop, which logs it
        return None, exc, time.perf_counter()


@dataclass
class RunResult:
    """Everything a run produced (arrays in metres and seconds)."""

    scenario: str
    seed: int
    times: np.ndarray
    drone_positions: np.ndarray
    target_positions: np.ndarray
    labels: np.ndarray
    events: EventLog
    metrics: dict
    moments: list[tuple[str, float]] = field(default_factory=list)
    regions: list[tuple[float, np.ndarray]] = field(default_factory=list)


class Mission:
    """Runs one scenario end to end.

    Parameters
    ----------
    scenario : Scenario
    interpreter : Interpreter, optional
        Outer layer; the embedded :class:`RuleInterpreter` by default.
    verifier : Verifier, optional
        Middle-layer check; the embedded :class:`RuleVerifier` by default.
    events : EventLog, optional
    clock : {"lockstep", "realtime"}
        ``lockstep``: the simulation waits for every interpretation and check (the paper's
        idealisation).  ``realtime``: LLM calls run in the background while the swarm keeps
        flying on its last references; an answer is applied at ``t_submit + latency`` of sim
        time, ``latency`` being the measured wall-clock latency (the simulation never runs
        ahead of a call still in flight) or the fixed ``latency`` given here.
    latency : float, optional
        Latency model (s) for reproducible ``realtime`` runs.
    sink : EventSink, optional
        Where LLM backends push their own events (raw answers, rejections, fallbacks).
    formation : callable, optional
        Formation generator ``offsets(shape, n, spacing, altitude)``; the embedded
        :func:`~uavgent.formations.formation_offsets` by default.  It is called while
        planning, so it must be fast in ``realtime`` runs.
    """

    def __init__(
        self,
        scenario: Scenario,
        interpreter: Interpreter | None = None,
        verifier: Verifier | None = None,
        events: EventLog | None = None,
        *,
        clock: Clock = "lockstep",
        latency: float | None = None,
        sink: EventSink | None = None,
        formation: Callable[[str, int, float, float], np.ndarray] | None = None,
    ) -> None:
        if clock not in ("lockstep", "realtime"):
            raise ValueError(f"clock must be lockstep or realtime, got {clock!r}")
        if latency is not None and not latency >= 0:
            raise ValueError(f"latency must be >= 0 s, got {latency}")
        self.clock = clock
        self.formation = formation or formation_offsets
        self.latency = latency
        self.sink = sink if sink is not None else EventSink()
        self._pending: list[_Pending] = []
        self._executor: ThreadPoolExecutor | None = None
        self._call_stats: dict[str, dict[str, list]] = {}
        self.skipped_checks = 0
        self.scenario = scenario
        self.interpreter = interpreter or RuleInterpreter()
        self.verifier = verifier or RuleVerifier(scenario.supervisor)
        self.events = events if events is not None else EventLog()
        self.rng = np.random.default_rng([scenario.seed, 11])
        self.loop = InnerLoop(scenario.inner, scenario.targets, scenario.disturbance)
        self.names = scenario.targets.names
        self.intent: Intent | None = None
        self.plan: Plan | None = None
        p0 = scenario.drone_start
        self._ref_version = 0
        self._saturated = False
        self.refs = AnchoredReferences.world(p0)
        na = scenario.n_drones
        nu_bar = scenario.disturbance.bound * np.sqrt(na)
        if not scenario.inner.feedforward:
            nu_bar += scenario.targets.max_speed() * np.sqrt(na)
        self.monitor = BoundMonitor(
            scenario.inner.gain, scenario.supervisor.check_period, float(nu_bar), tolerance=0.5
        )
        self.clusters: tuple[tuple[int, ...], ...] = ()
        self.last_structure_change = -np.inf
        self.planner: SearchPlanner | None = None
        self.detected: dict | None = None
        self.checks = 0
        self.corrections = 0
        self.coverage: list[list[float]] = []
        self.moments: list[tuple[str, float]] = [("start", 0.0)]
        self.region_history: list[tuple[float, np.ndarray]] = []
        self._awaiting: str | None = None
        self._split_time = np.inf
        self._next_scan = 0.0

    @property
    def refs(self) -> AnchoredReferences:
        """The references the inner loop tracks now."""
        return self._refs

    @refs.setter
    def refs(self, value: AnchoredReferences) -> None:
        self._refs = value
        self._ref_version += 1

    def _graph_nodes(self, state: WorldState):
        """Radius graph with GPS edges, node positions and node references (N, d)."""
        g = self.loop.graph(state, self.refs)
        q = state.target_positions
        pr = self.refs.positions(q)
        gps = self.loop.anchor_weights(self.refs) > 0
        nodes = np.vstack([state.drone_positions, q, pr[gps]])
        return g, nodes, np.vstack([pr, q, pr[gps]])

    def _theory(self, state: WorldState, stage: str) -> None:
        g, nodes, refs = self._graph_nodes(state)
        if stage == "close":
            res = self.monitor.close(g, nodes, refs, self._ref_version, self._saturated)
        else:
            self._saturated = False
            res = self.monitor.open(state.t, g, nodes, refs, self._ref_version)
        if res is not None:
            self.events.record(state.t, f"theory_{stage}", **res)

    # -- outer layer ---------------------------------------------------------------------
    def context(self) -> InterpretContext:
        """What the interpreter may ground words on."""
        sc = self.scenario
        band = sc.inner.limits.altitude_band or (2.0, 120.0)
        groups = tuple(tuple(self.names[t] for t in c) for c in self.clusters)
        return InterpretContext(
            target_names=self.names,
            target_labels=dict(sc.target_labels),
            n_drones=sc.n_drones,
            regions=dict(sc.regions),
            current_groups=groups,
            altitude_band=tuple(band),
        )

    def _is_async(self, backend) -> bool:
        return self.clock == "realtime" and getattr(backend, "name", "rules") != "rules"

    def _submit(self, kind: str, t: float, fn, *args, **data) -> None:
        if self._executor is None:
            self._executor = ThreadPoolExecutor(max_workers=2, thread_name_prefix="uavgent-llm")
        wall = time.perf_counter()  # before submitting: the call may start at once
        fut = self._executor.submit(_timed, fn, *args)
        self._pending.append(_Pending(kind, t, wall, fut, data))
        self.events.record(
            t,
            "llm_request",
            role=kind,
            clock=self.clock,
            **{k: v for k, v in data.items() if k == "text"},
        )

    def command(self, state: WorldState, text: str) -> bool | None:
        """Interpret and apply an operator command.

        Returns False when it was rejected, True when applied, None when its interpretation
        is in flight (``realtime`` clock with an LLM interpreter).
        """
        t = state.t
        self.events.record(t, "command", text=text)
        ctx, current = self.context(), self.intent
        if self._is_async(self.interpreter):
            self._submit("interpret", t, self.interpreter.interpret, text, ctx, current, text=text)
            return None
        wall0 = time.perf_counter()
        result, exc, wall1 = _timed(self.interpreter.interpret, text, ctx, current)
        self._stat("interpret", wall1 - wall0, 0.0)
        self._drain_sink(t)
        return self._apply_intent(state, text, result, exc)

    def _apply_intent(self, state: WorldState, text: str, intent, exc, source=None) -> bool:
        t = state.t
        source = source or getattr(self.interpreter, "name", "?")
        if exc is not None:
            if not isinstance(exc, IntentError):
                exc = IntentError(f"interpreter failed: {type(exc).__name__}: {exc}")
            self.events.record(
                t,
                "command_rejected",
                text=text,
                reason=str(exc),
                words=list(getattr(exc, "words", [])),
            )
            return False
        self.events.record(
            t, "interpretation", source=source, intent=intent.model_dump(mode="json")
        )
        fresh = self.intent is None or intent.mode != self.intent.mode
        saved = (self.intent, self.plan, self.refs, self.clusters, self.planner)
        self.intent = intent
        if fresh:
            self.clusters = ()
        try:
            self._replan(state, reason=f"command: {text}")
        except ValueError as err:
            # a valid intent this swarm cannot fly (e.g. a search altitude above the sensing
            # range): keep flying the previous plan, say why
            self.intent, self.plan, self.refs, self.clusters, self.planner = saved
            if source != "rules":
                # an LLM's intent that cannot be flown: the embedded rules try the same words
                self.events.record(
                    t, "llm_fallback", role="interpret", reason=f"cannot plan the intent: {err}"
                )
                try:
                    again = RuleInterpreter().interpret(text, self.context(), self.intent)
                except IntentError as rule_err:
                    return self._apply_intent(state, text, None, rule_err, source="rules")
                return self._apply_intent(state, text, again, None, source="rules")
            self.events.record(
                t, "command_rejected", text=text, reason=f"cannot plan this intent: {err}", words=[]
            )
            return False
        self._awaiting = "formed" if len(self.moments) == 1 else "reformed"
        return True

    def _stat(self, kind: str, latency: float, delay: float) -> None:
        st = self._call_stats.setdefault(kind, {"latency_s": [], "sim_delay_s": []})
        st["latency_s"].append(latency)
        st["sim_delay_s"].append(delay)

    def _drain_sink(self, t: float) -> None:
        for kind, data in self.sink.drain():
            self.events.record(t, kind, **data)

    def _resolve_pending(self, state: WorldState, final: bool = False) -> None:
        """Apply answers that have arrived in sim time, in submission order."""
        while self._pending:
            p = self._pending[0]
            if final:
                p.future.cancel()
                self.events.record(
                    state.t,
                    "llm_unapplied",
                    role=p.kind,
                    reason="run ended before the answer was due",
                )
                self._pending.pop(0)
                continue
            if p.outcome is None:
                if self.latency is not None:
                    if state.t + 1e-9 < p.t_submit + self.latency:
                        return
                elif not p.future.done() and (
                    state.t - p.t_submit < time.perf_counter() - p.wall_submit
                ):
                    return  # the sim is behind real time: keep flying on the last references
                p.outcome = p.future.result()  # never run ahead of a call still in flight
            result, exc, wall_done = p.outcome
            wait = self.latency if self.latency is not None else wall_done - p.wall_submit
            if state.t + 1e-9 < p.t_submit + wait:
                return  # the answer exists but is not due yet in sim time
            self._pending.pop(0)
            latency = wall_done - p.wall_submit
            self._stat(p.kind, latency, state.t - p.t_submit)
            self._drain_sink(state.t)
            self.events.record(
                state.t,
                "llm_response",
                role=p.kind,
                latency_s=round(latency, 4),
                sim_delay_s=round(state.t - p.t_submit, 4),
                error=None if exc is None else str(exc),
            )
            if p.kind == "interpret":
                self._apply_intent(state, p.data["text"], result, exc)
            else:
                if exc is not None:
                    result = self._rule_verify(p.data, state)
                self._apply_decision(state, result, p.data)

        # -- middle layer --------------------------------------------------------------------

    def _replan(self, state: WorldState, reason: str, clusters=None) -> None:
        intent = self.intent
        assert intent is not None
        p, q = state.drone_positions, state.target_positions
        sup = self.scenario.supervisor
        if intent.mode == "track":
            if clusters is None:
                clusters = cluster_targets(
                    q,
                    self.clusters,
                    tracked_targets(intent, self.names),
                    sup.split_distance,
                    sup.merge_distance,
                )
            if clusters != self.clusters:
                if self.clusters:
                    kind = "split" if len(clusters) > len(self.clusters) else "merge"
                    self.events.record(
                        state.t,
                        kind,
                        before=self._named(self.clusters),
                        after=self._named(clusters),
                    )
                self.last_structure_change = state.t
                self.clusters = clusters
            self.plan = build_plan(intent, self.clusters, p, q, self.names, sup, self.formation)
        elif intent.mode == "stationary":
            if intent.hold_position and self.plan is not None:
                self.plan = hold_plan(self.plan, q)
            else:
                centre = p.mean(axis=0)
                shape = (intent.groups[0].formation if intent.groups else None) or intent.formation
                self.plan = world_plan(intent, centre, shape, p, sup, self.formation)
            self.clusters = ()
        else:
            if self.detected is not None:
                self.plan = rally_plan(intent, self.detected["location"], p, sup, self.formation)
            else:
                self._start_search(state)
                return
        self.refs = self.plan.references
        self._rendezvous(state)
        self.events.record(state.t, "plan", reason=reason, groups=self._group_summary())

    def _rendezvous(self, state: WorldState) -> None:
        """GPS edge for tracking drones that observe no target, directly or via neighbours.

        The supervisor broadcasts target estimates; a drone whose component of the radius
        graph holds no target would otherwise have no anchor (``E_a E_a^T`` singular) and
        never reach its group.  Re-evaluated at every check.
        """
        if self.intent is None or self.intent.mode != "track":
            return
        base = self.refs.with_gps(None)
        lost = ~is_anchored(self.loop.graph(state, base))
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

    def _start_search(self, state: WorldState) -> None:
        intent = self.intent
        alt = (
            intent.altitude
            if intent.altitude is not None
            else self.scenario.supervisor.default_altitude
        )
        self.planner = SearchPlanner(
            intent.search_region, self.scenario.n_drones, alt, self.scenario.search, self.rng
        )
        self.region_history.append((state.t, self.planner.region.vertices_array()))
        wps = self.planner.assign(np.arange(self.scenario.n_drones), state.drone_positions)
        self._set_waypoint_refs(np.arange(self.scenario.n_drones))
        self.plan = None
        self.events.record(
            state.t,
            "search_started",
            cells=len(self.planner.cells),
            footprint_m=round(self.planner.footprint, 2),
            waypoints=np.round(wps, 2),
        )

    def _set_waypoint_refs(self, drones: np.ndarray) -> None:
        wp = self.planner.waypoints
        pts = np.array(self.refs.world_points, copy=True)
        if not np.all(self.refs.world_anchored):
            pts = self.refs.positions(np.zeros((len(self.names), 3)))
        pts[drones, :2] = wp[drones]
        pts[drones, 2] = self.planner.altitude
        self.refs = AnchoredReferences.world(pts)

    def _named(self, clusters) -> list[list[str]]:
        return [[self.names[t] for t in c] for c in clusters]

    def _group_summary(self) -> list[dict]:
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

    def check(self, state: WorldState) -> Decision | None:
        """One supervision check at ``state.t`` (paper eq. 3)."""
        if self.intent is None:
            return None
        self.checks += 1
        self._theory(state, "close")
        decision = self._check(state)
        self._theory(state, "open")
        return decision

    def _check(self, state: WorldState) -> Decision | None:
        t = state.t
        intent = self.intent
        sup = self.scenario.supervisor
        if intent.mode == "search" and self.detected is None:
            return self._check_search(state)
        clusters = self.clusters
        if intent.mode == "track":
            clusters = cluster_targets(
                state.target_positions,
                self.clusters,
                tracked_targets(intent, self.names),
                sup.split_distance,
                sup.merge_distance,
            )
            wait = sup.cooldown - (t - self.last_structure_change)
            if clusters != self.clusters and wait > 0:
                d = Decision(
                    False,
                    f"regrouping {self._named(self.clusters)} -> "
                    f"{self._named(clusters)} deferred: cooldown {wait:.1f} s left",
                    {"clusters": self._named(clusters)},
                )
                self.events.record(
                    t,
                    "check",
                    decision="consistent",
                    reason=d.reason,
                    source="rules",
                    findings=d.findings,
                )
                return d
        obs = Observation(t, state.drone_positions, state.target_positions, self.names, self.refs)
        ctx = {"intent": intent, "plan": self.plan, "obs": obs, "clusters": clusters}
        if self._is_async(self.verifier):
            if any(p.kind == "verify" for p in self._pending):
                self.skipped_checks += 1
                self.events.record(
                    t, "check_skipped", reason="the previous verification is still running"
                )
                return None
            self._submit("verify", t, self.verifier.verify, intent, self.plan, obs, clusters, **ctx)
            return None
        wall0 = time.perf_counter()
        decision, exc, wall1 = _timed(self.verifier.verify, intent, self.plan, obs, clusters)
        self._stat("verify", wall1 - wall0, 0.0)
        self._drain_sink(t)
        if exc is not None:
            self.events.record(t, "verifier_error", error=f"{type(exc).__name__}: {exc}")
            decision = self._rule_verify(ctx, state)
        return self._apply_decision(state, decision, ctx)

    def _rule_verify(self, ctx: dict, state: WorldState) -> Decision:
        """The embedded numeric verifier, used when another verifier failed outright."""
        rv = RuleVerifier(self.scenario.supervisor)
        return rv.verify(ctx["intent"], ctx["plan"], ctx["obs"], ctx["clusters"])

    def _apply_decision(self, state: WorldState, decision: Decision, ctx: dict) -> Decision:
        t = state.t
        intent = self.intent
        sup = self.scenario.supervisor
        clusters = ctx["clusters"]
        self.events.record(
            t,
            "check",
            decision="correct" if decision.correct else "consistent",
            reason=decision.reason,
            source=decision.source,
            findings=decision.findings,
            checked_at=round(ctx["obs"].t, 4),
        )
        if ctx["intent"] is not intent or ctx["plan"] is not self.plan:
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
            if since >= 0.5 * sup.check_period and not any(
                m[0] == "after-split" for m in self.moments
            ):
                # the degraded formation just before the supervisor corrects it
                self.moments.append(("after-split", t - self.scenario.record_period))
            if intent.mode == "track" and ctx["obs"].t != t:
                clusters = None  # answer arrived later: re-cluster on current estimates
            self._replan(
                state,
                reason=f"correction: {decision.reason}",
                clusters=clusters if intent.mode == "track" else None,
            )
            self.events.record(
                t, "correction", reason=decision.reason, groups=self._group_summary()
            )
            if self._awaiting is None:
                self._awaiting = "corrected"
        else:
            self._rendezvous(state)
            rmse = decision.findings.get("formation_rmse_m", [])
            if self._awaiting and rmse and max(rmse) < FORMED_TOLERANCE * intent.spacing:
                self.moments.append((self._awaiting, t))
                self.events.record(t, "formed", moment=self._awaiting, rmse_m=rmse)
                self._awaiting = None
        return decision

    def _check_search(self, state: WorldState) -> Decision:
        pl = self.planner
        t = state.t
        self.coverage.append([round(t, 3), round(pl.fraction_cleared, 4)])
        if pl.region_cleared:
            if pl.expand():
                self._set_waypoint_refs_all(state)
                reason = (
                    f"region cleared without detection: expanded x"
                    f"{self.scenario.search.expansion_factor} to "
                    f"{[round(v, 1) for v in pl.region.bounds()]}"
                )
                self.corrections += 1
                self.moments.append(("expanded", t))
                self.region_history.append((t, pl.region.vertices_array()))
                self.events.record(
                    t,
                    "region_expanded",
                    reason=reason,
                    bounds=list(pl.region.bounds()),
                    cells=len(pl.cells),
                )
                d = Decision(True, reason, {"fraction_cleared": pl.fraction_cleared})
            else:
                d = Decision(
                    False, "region cleared, no expansion left: holding", {"fraction_cleared": 1.0}
                )
        else:
            d = Decision(
                False,
                f"search progressing: {100 * pl.fraction_cleared:.0f}% cleared",
                {"fraction_cleared": pl.fraction_cleared},
            )
        self.events.record(
            t,
            "check",
            decision="correct" if d.correct else "consistent",
            reason=d.reason,
            source="rules",
            findings=d.findings,
        )
        return d

    def _set_waypoint_refs_all(self, state: WorldState) -> None:
        drones = np.arange(self.scenario.n_drones)
        self.planner.assign(drones, state.drone_positions)
        self._set_waypoint_refs(drones)

    # -- between checks --------------------------------------------------------------------
    def _between_checks(self, state: WorldState) -> None:
        intent = self.intent
        if intent is None:
            return
        if intent.mode == "track":
            sup = self.scenario.supervisor
            max_off = 3.0 * intent.spacing
            refs, moves = local_reassignment(
                self.refs,
                state.drone_positions,
                state.target_positions,
                self.scenario.inner.radius,
                sup.split_distance,
                max_off,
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
        elif intent.mode == "search" and self.detected is None and self.planner is not None:
            self._search_step(state)

    def _search_step(self, state: WorldState) -> None:
        pl = self.planner
        p = state.drone_positions
        done = np.flatnonzero(pl.arrived(p))
        scanning = done
        if state.t + 1e-9 >= self._next_scan:
            self._next_scan = state.t + self.scenario.search.scan_period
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
        pl = self.planner
        p = state.drone_positions
        for k, _ in enumerate(self.names):
            hits = drones[pl.scan(p[drones], state.target_positions[k])]
            if hits.size:
                loc = state.target_positions[k].copy()
                self.detected = {
                    "t": state.t,
                    "drone": int(hits[0]),
                    "target": self.names[k],
                    "location": loc,
                }
                self.events.record(
                    state.t,
                    "detection",
                    drone=int(hits[0]),
                    target=self.names[k],
                    location=np.round(loc, 2),
                )
                self.moments.append(("detection", state.t))
                self._replan(state, reason=f"detection of {self.names[k]}: rally")
                self._awaiting = "encircled"
                return True
        return False

    # -- the run -----------------------------------------------------------------------------
    def run(self, progress: Callable[[float], None] | None = None) -> RunResult:
        """Run the scenario to its end; ``progress(fraction)`` is called as it goes."""
        sc = self.scenario
        wall0 = time.perf_counter()
        state = WorldState(0.0, sc.drone_start, sc.targets.positions(0.0))
        dt = sc.inner.dt
        n_steps = round(sc.duration / dt)
        check_every = max(1, round(sc.supervisor.check_period / dt))
        record_every = max(1, round(sc.record_period / dt))
        cmds = list(sc.commands)
        times, ps, qs, labels = [], [], [], []
        self.events.record(
            0.0,
            "start",
            scenario=sc.name,
            seed=sc.seed,
            drones=sc.n_drones,
            targets=list(self.names),
        )
        for k in range(n_steps + 1):
            if self._pending:
                self._resolve_pending(state)
            while cmds and cmds[0].t <= state.t + 1e-9:
                self.command(state, cmds.pop(0).text)
            if k > 0:
                self._between_checks(state)
                if k % check_every == 0:
                    self.check(state)
            if k % record_every == 0 or k == n_steps:
                times.append(state.t)
                ps.append(state.drone_positions.copy())
                qs.append(state.target_positions.copy())
                labels.append(self.labels())
            if k == n_steps:
                break
            state = self.loop.step(state, self.refs)
            self._saturated |= self.loop.last_info.saturated > 0
            if progress is not None and k % 50 == 0:
                progress(k / n_steps)
        self._resolve_pending(state, final=True)
        if self._executor is not None:
            self._executor.shutdown(wait=False, cancel_futures=True)
        self._drain_sink(state.t)
        self.moments.append(("end", state.t))
        wall = time.perf_counter() - wall0
        metrics = self.final_metrics(state, wall, np.asarray(ps))
        self.events.record(state.t, "end", metrics=metrics)
        return RunResult(
            sc.name,
            sc.seed,
            np.asarray(times),
            np.asarray(ps),
            np.asarray(qs),
            np.asarray(labels),
            self.events,
            metrics,
            self.moments,
            self.region_history,
        )

    def labels(self) -> np.ndarray:
        """(Na,) colour label of each drone: the first target of its anchor, else its group."""
        idx = np.asarray(self.refs.anchor_index)
        out = np.full(idx.size, -1, dtype=np.int64)
        for s, members in enumerate(self.refs.anchor_sets):
            out[idx == s] = members[0] if len(members) == 1 else 100 + s
        if self.plan is not None and np.all(idx < 0):
            out = self.plan.group_of_drone()
        return out

    def _supervision_summary(self) -> dict:
        out: dict = {
            "clock": self.clock,
            "interpreter": getattr(self.interpreter, "name", "?"),
            "verifier": getattr(self.verifier, "name", "?"),
            "skipped_checks": self.skipped_checks,
            "calls": {},
        }
        for kind, st in self._call_stats.items():
            lat = np.asarray(st["latency_s"])
            delay = np.asarray(st["sim_delay_s"])
            out["calls"][kind] = {
                "n": int(lat.size),
                "latency_p50_s": round(float(np.percentile(lat, 50)), 5),
                "latency_p95_s": round(float(np.percentile(lat, 95)), 5),
                "sim_delay_max_s": round(float(delay.max()), 4),
            }
        for role, backend in (("interpreter", self.interpreter), ("verifier", self.verifier)):
            summary = getattr(backend, "llm_summary", None)
            if callable(summary):
                out[f"{role}_llm"] = summary()
        return out

    def final_metrics(self, state: WorldState, wall: float, traj: np.ndarray) -> dict:
        """The run's reported outputs (see README)."""
        sc = self.scenario
        p, q = state.drone_positions, state.target_positions
        groups = []
        if self.plan is not None:
            pr = self.refs.positions(q)
            for g in self.plan.groups:
                if g.drones.size == 0:
                    continue
                fe = formation_error(p[g.drones], g.template, shape_only=True)
                anchor = (pr[g.drones] - g.template).mean(axis=0)
                slots_centre = anchor + g.template.mean(axis=0)
                groups.append(
                    {
                        "targets": [self.names[t] for t in g.targets],
                        "formation": g.formation,
                        "size": int(g.drones.size),
                        "formation_rmse_m": round(fe.rms, 4),
                        "formation_max_m": round(fe.max, 4),
                        "centroid_error_m": round(centroid_error(p[g.drones], slots_centre), 4),
                    }
                )
        min_sep = min(float(min_separation(f)) for f in traj) if len(traj) else float("inf")
        out = {
            "scenario": sc.name,
            "seed": sc.seed,
            "drones": sc.n_drones,
            "sim_duration_s": round(state.t, 3),
            "wall_time_s": round(wall, 3),
            "checks": self.checks,
            "corrections": self.corrections,
            "commands": len(sc.commands),
            "rejected_commands": len(self.events.of_kind("command_rejected")),
            "mode": self.intent.mode if self.intent else None,
            "final": groups,
            "min_separation_m": round(min_sep, 4),
            "final_min_separation_m": round(float(min_separation(p)), 4),
            "moments": [[name, round(t, 3)] for name, t in self.moments],
            "supervision": self._supervision_summary(),
            "theory": self.monitor.summary(),
        }
        if self.planner is not None:
            search = {
                "detected": self.detected is not None,
                "time_to_detection_s": round(self.detected["t"], 3) if self.detected else None,
                "waypoint_reassignments": self.planner.reassignments,
                "expansions": self.planner.expansions,
                "coverage": self.coverage,
            }
            if self.detected is not None and self.plan is not None:
                g = self.plan.groups[0]
                if g.formation == "circle":
                    radius = float(np.linalg.norm(g.template[:, :2], axis=1).mean())
                    rms, mx = circle_radius_error(p, self.detected["location"], radius)
                    search.update(radius_error_m=round(rms, 4), radius_error_max_m=round(mx, 4))
                search["spacing_cv"] = round(spacing_cv(p), 4)
            out["search"] = search
        return out

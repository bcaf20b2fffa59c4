"""A mission run: the three layers on their time scales over one scenario.

The clock loop only.  At every step: answers of background calls that are due are
applied; operator commands that are due go to the outer layer (text -> intent) and the
intent to the middle layer (:class:`~uavgent.middle.supervisor.Supervisor`: intent ->
plan -> references); every Δt the supervisor checks the swarm (through the verifier) and
the theory monitor judges the interval; the inner loop steps the world on the
supervisor's references.  Each hop goes down once.  Everything is logged with its sim time.

Faults (the scenario's ``[[faults]]``) are events of the world: at its time a fault changes the
world's :class:`~uavgent.inner.world.Faults` (a ``fault`` event, ``source = "world"``, is
logged for people); the supervisor is not told, it sees only the sensors' readings
(:func:`~uavgent.inner.world.sense`) through :meth:`Supervisor.observe` and acts on its own
view.  A scenario without faults runs exactly as before (no readings, no view).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field, replace

import numpy as np

from uavgent.inner.world import (
    Faults,
    InnerLoop,
    Integrator,
    WorldState,
    largest_stable_gain,
    sense,
)
from uavgent.intent import Intent, IntentError, InterpretContext
from uavgent.middle.plans import OffsetsFn
from uavgent.middle.supervisor import CheckRequest, PlanError, Supervisor
from uavgent.middle.verifier import Decision, DecisionKind, RuleVerifier, Verifier
from uavgent.outer.base import Interpretation, Interpreter, read
from uavgent.outer.interpreter import RuleInterpreter, is_undo
from uavgent.run.calls import Call, CallScheduler, Clock, EventSink, Outcome
from uavgent.run.events import EventLog
from uavgent.run.report import run_metrics
from uavgent.run.scenario import FaultEvent, FaultKind, Scenario
from uavgent.theory import bounds as theory
from uavgent.theory.horizon import HorizonEstimator
from uavgent.theory.monitor import BoundMonitor

__all__ = ["Clock", "EventSink", "Mission", "RunResult"]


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
    reference_positions: np.ndarray | None = None
    """(T, Na, 3) float, metres: each drone's reference at each recorded frame."""


class Mission:
    """Runs one scenario end to end.

    Parameters
    ----------
    scenario : Scenario
    interpreter : Interpreter, optional
        Outer layer; the embedded :class:`RuleInterpreter` by default.
    verifier : Verifier, optional
        Middle-layer check; the embedded :class:`RuleVerifier` by default (one instance
        for the whole run: it remembers each group's last error).
    events : EventLog, optional
    clock : {"lockstep", "realtime"}
        See :mod:`uavgent.run.calls`.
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
        clock: Clock | str = Clock.LOCKSTEP,
        latency: float | None = None,
        sink: EventSink | None = None,
        formation: OffsetsFn | None = None,
    ) -> None:
        sc = scenario
        self.scenario = sc
        self.calls = CallScheduler(clock, latency)
        self.interpreter = interpreter or RuleInterpreter()
        self.verifier = verifier or RuleVerifier(sc.supervisor)
        self._rule_verifier = _numeric_verifier(self.verifier, sc.supervisor)
        self.events = events if events is not None else EventLog()
        #: Each applied command and the intent it replaced, oldest first ("undo that").
        self._history: list[tuple[str, Intent | None]] = []
        self.sink = sink if sink is not None else EventSink()
        self.loop = InnerLoop(sc.inner, sc.targets, sc.disturbance)
        self.names = sc.targets.names
        self.supervisor = Supervisor(
            sc.supervisor,
            sc.search,
            self.names,
            sc.drone_start,
            self.loop.graph,
            sc.inner.radius,
            self.events,
            np.random.default_rng([sc.seed, 11]),
            formation,
        )
        na = sc.n_drones
        nu_bar = sc.disturbance.bound * np.sqrt(na)
        if not sc.inner.feedforward:
            nu_bar += sc.targets.max_speed() * np.sqrt(na)
        self.monitor = BoundMonitor(
            sc.inner.gain,
            sc.supervisor.check_period,
            float(nu_bar),
            tolerance=0.5,
            normalised=sc.inner.degree_normalised,
        )
        self.skipped_checks = 0
        self._saturated = False
        self._period = sc.supervisor.check_period
        self._verdict: tuple[bool, bool] | None = None
        self.horizon = HorizonEstimator()
        self._pending_faults = list(sc.faults)
        self._active_faults: list[FaultEvent] = []
        self._sensor_rng = np.random.default_rng([sc.seed, 13])
        self._nodes: tuple | None = None  # (state, refs, graph, nodes, node refs) of _theory
        self.loop.prepare(self.initial_state(), self.supervisor.refs)  # compiled kernel loaded
        self._warm_up_interpreter()

    def _warm_up_interpreter(self) -> None:
        """Read the scenario's commands once, results discarded, so that the rule interpreter's
        one-time set-up (lark's region grammar, pint's unit registry, the spelling dictionary;
        each built once per process and cached) is paid here, not inside :meth:`run`.  Every
        cache filled is of a pure function: the run reads the commands exactly as without this.
        Only for the embedded :class:`RuleInterpreter` (an LLM backend is not called twice)."""
        if not isinstance(self.interpreter, RuleInterpreter):
            return
        ctx, current = self.context(), None
        for cmd in self.scenario.commands:
            try:
                current = self.interpreter.interpret(cmd.text, ctx, current)
            except Exception:  # only a warm-up: the run reports the error
                continue

    def initial_state(self, t: float = 0.0) -> WorldState:
        """The world at sim time ``t`` (s) before anything flew: drones at their start,
        targets where their scripted paths have them at ``t``."""
        sc = self.scenario
        return WorldState(float(t), sc.drone_start, sc.targets.positions(float(t)))

    # -- outer layer ---------------------------------------------------------------------
    def context(self) -> InterpretContext:
        """What the interpreter may ground words on."""
        sc = self.scenario
        band = sc.inner.limits.altitude_band or (2.0, 120.0)
        return InterpretContext(
            target_names=self.names,
            target_labels=dict(sc.target_labels),
            n_drones=sc.n_drones,
            regions=dict(sc.regions),
            current_groups=self.supervisor.current_groups(),
            altitude_band=tuple(band),
        )

    def command(self, state: WorldState, text: str) -> bool | None:
        """Interpret and apply an operator command.

        Returns False when it was rejected, True when applied, None when its interpretation
        is in flight (``realtime`` clock with an LLM interpreter).
        """
        t = state.t
        self.events.record(t, "command", text=text)
        if is_undo(text):
            return self._undo(state, text)
        args = (self.interpreter, text, self.context(), self.supervisor.intent)
        if self.calls.in_background(self.interpreter):
            self._submit("interpret", t, read, *args, text=text)
            return None
        out = self.calls.call_now("interpret", read, *args)
        self._drain_sink(t)
        return self._apply_interpretation(state, text, out)

    def _apply_interpretation(self, state: WorldState, text: str, out: Outcome) -> bool:
        t = state.t
        if out.error is not None:
            exc = out.error
            if not isinstance(exc, IntentError):
                exc = IntentError(f"interpreter failed: {type(exc).__name__}: {exc}")
            self.events.record(
                t, "command_rejected", text=text, reason=str(exc), words=list(exc.words)
            )
            return False
        interp: Interpretation = out.result
        self.events.record(
            t,
            "interpretation",
            source=interp.backend.value,
            single_source=interp.single_source,
            note=interp.note,
            readback=interp.intent.describe(),
            intent=interp.intent.model_dump(mode="json"),
        )
        before = self.supervisor.intent
        try:
            self.supervisor.apply_intent(state, interp.intent, reason=f"command: {text}")
            self.check_stiffness(state, f"the plan of: {text}")
        except PlanError as err:
            fall_back = getattr(self.interpreter, "fall_back", None)
            if not interp.backend.is_rules and fall_back is not None:
                # an LLM's intent that cannot be flown: its rules fallback reads the words
                again = self.calls.call_now(
                    "interpret",
                    fall_back,
                    f"cannot plan the intent: {err}",
                    text,
                    self.context(),
                    self.supervisor.intent,
                )
                self._drain_sink(t)
                return self._apply_interpretation(state, text, again)
            self.events.record(
                t, "command_rejected", text=text, reason=f"cannot plan this intent: {err}", words=[]
            )
            return False
        self._history.append((text, before))
        return True

    def _undo(self, state: WorldState, text: str) -> bool:
        """ "undo that": the intent in force before the last applied command comes back (the
        history is this run's: each applied command and the intent it replaced)."""
        t = state.t
        if not self._history or self._history[-1][1] is None:
            why = "nothing to undo" if not self._history else "no order came before it"
            self.events.record(t, "command_rejected", text=text, reason=why, words=[text])
            return False
        last, before = self._history[-1]
        try:
            self.supervisor.apply_intent(state, before, reason=f"undo: {last}")
        except PlanError as err:
            reason = f"cannot plan the intent before {last!r}: {err}"
            self.events.record(t, "command_rejected", text=text, reason=reason, words=[])
            return False
        self._history.pop()
        self.events.record(
            t,
            "interpretation",
            source="undo",
            single_source=False,
            note=f"undo of {last!r}",
            readback=before.describe(),
            intent=before.model_dump(mode="json"),
        )
        return True

    # -- middle layer --------------------------------------------------------------------
    def check(self, state: WorldState, view: WorldState | None = None) -> Decision | None:
        """One supervision check at ``state.t`` (paper eq. 3), judged by the theory monitor;
        the supervisor decides on its ``view`` (its readings; default: ``state``)."""
        if self.supervisor.intent is None:
            return None
        self._theory(state, "close")
        self._verdict = None
        decision = self._check(state if view is None else view)
        self._theory(state, "open")
        if self._verdict is not None:  # the horizon chain: truth, flag, gap repaired
            wrong, flagged = self._verdict
            gap = self.monitor.last_jump if wrong and flagged else 0.0
            self.horizon.record(wrong, flagged, gap)
        return decision

    def horizon_report(self) -> dict:
        """The horizon-wide bound from the run's own checks (:mod:`uavgent.theory.horizon`)."""
        mon, sup = self.monitor, self.supervisor
        periods = [s.period for s in sup.schedules] or [sup.config.check_period]
        return self.horizon.report(
            lam=min(mon.lambdas) if mon.lambdas else None,
            w_bar=max(mon.w_bars, default=0.0),
            j_bar=max(mon.jumps, default=0.0),
            delta_t=float(np.mean(periods)),
            eta0=mon.e_pluses[0] if mon.e_pluses else 0.0,
            eps_c=max(mon.eps_zs, default=0.0),
            eps_w=None,
            gain=self.loop.config.gain,
            judged=mon.judged,
            intervals=mon.judged + mon.skipped,
        )

    # -- faults (events of the world) ----------------------------------------------------
    def apply_faults(self, state: WorldState) -> WorldState:
        """``state`` with the faults in force at ``state.t``: due ones start, elapsed ones end
        (``fault`` / ``fault_end`` events, ``source = "world"``)."""
        t, changed = state.t, False
        while self._pending_faults and self._pending_faults[0].t <= t + 1e-9:
            e = self._pending_faults.pop(0)
            self._active_faults.append(e)
            changed = True
            self.events.record(t, "fault", source="world", **_fault_data(e, self.names))
        for e in list(self._active_faults):
            if e.duration is not None and t + 1e-9 >= e.t + e.duration:
                self._active_faults.remove(e)
                changed = True
                self.events.record(t, "fault_end", source="world", **_fault_data(e, self.names))
        if not changed:
            return state
        return replace(state, faults=world_faults(self._active_faults, state))

    def _check(self, state: WorldState) -> Decision | None:
        req = self.supervisor.begin_check(state)
        if not isinstance(req, CheckRequest):
            return req
        t = state.t
        if self.calls.in_background(self.verifier):
            if self.calls.busy("verify"):
                self.skipped_checks += 1
                self.events.record(
                    t, "check_skipped", reason="the previous verification is still running"
                )
                return None
            self._submit("verify", t, self.verifier.verify, *_verify_args(req), request=req)
            return None
        out = self.calls.call_now("verify", self.verifier.verify, *_verify_args(req))
        self._drain_sink(t)
        return self._conclude(state, out, req)

    def _conclude(self, state: WorldState, out: Outcome, req: CheckRequest) -> Decision:
        decision = out.result
        if out.error is not None:
            self.events.record(
                state.t, "verifier_error", error=f"{type(out.error).__name__}: {out.error}"
            )
            # the embedded numeric verifier decides when another verifier failed outright
            decision = self._rule_verifier.verify(*_verify_args(req))
        self._verdict = (
            self._truth_kind(out, decision, req) in _WRONG_REFERENCE,
            bool(decision.correct),
        )
        return self.supervisor.conclude_check(state, decision, req)

    def _truth_kind(self, out: Outcome, decision: Decision, req: CheckRequest) -> DecisionKind:
        """The finding of a fresh :class:`RuleVerifier` on this check (the horizon chain's
        truth).  When the run's own verifier is a plain :class:`RuleVerifier` of the scenario's
        settings and answered, its finding is that finding unless it is ``STUCK``: the two
        differ only in the remembered errors, which only the stuck test reads (a fresh one never
        finds ``STUCK`` and goes on to the later groups), so it is not verified twice."""
        v = self.verifier
        if (
            out.error is None
            and type(v) is RuleVerifier
            and v.config is self.scenario.supervisor
            and decision.kind is not DecisionKind.STUCK
        ):
            return decision.kind
        return RuleVerifier(self.scenario.supervisor).verify(*_verify_args(req)).kind

    # -- background calls ----------------------------------------------------------------
    def _submit(self, role: str, t: float, fn, *args, **data) -> None:
        self.calls.submit(role, t, fn, *args, **data)
        shown = {"text": data["text"]} if "text" in data else {}
        self.events.record(t, "llm_request", role=role, clock=self.calls.clock.value, **shown)

    def _drain_sink(self, t: float) -> None:
        for kind, data in self.sink.drain():
            self.events.record(t, kind, **data)

    def _resolve_due(self, state: WorldState) -> None:
        """Apply answers that have arrived in sim time, in submission order."""
        for c in self.calls.due(state.t):
            self._drain_sink(state.t)
            self._record_response(state, c)
            if c.role == "interpret":
                self._apply_interpretation(state, c.data["text"], c.outcome)
            else:
                self._conclude(state, c.outcome, c.data["request"])

    def _record_response(self, state: WorldState, c: Call) -> None:
        err = c.outcome.error
        self.events.record(
            state.t,
            "llm_response",
            role=c.role,
            latency_s=round(c.outcome.wall_done - c.wall_submit, 4),
            sim_delay_s=round(state.t - c.t_submit, 4),
            error=None if err is None else str(err),
        )

    # -- theory --------------------------------------------------------------------------
    def check_stiffness(self, state: WorldState, what: str) -> dict | None:
        """Under a zero-order hold, warn (``stiffness_warning`` event) when eq. 5 at the
        control rate is unstable on the graph of the drones at their references (the formation
        about to be flown): ``k λ_max / control_rate >= 2``; names the largest stable gain."""
        cfg = self.loop.config
        if cfg.integrator is not Integrator.ZOH:
            return None
        q = state.target_positions
        at_refs = replace(state, drone_positions=self.supervisor.refs.positions(q))
        g = self.loop.graph(at_refs, self.supervisor.refs)
        if g.n_edges == 0:
            return None
        lam_max = theory.lambda_max(theory.law_incidence(g, normalised=cfg.degree_normalised))
        x = cfg.gain * lam_max / cfg.control_rate
        if x < 2.0:
            return None
        data = {
            "reason": f"eq. 5 at {cfg.control_rate:g} Hz is unstable on {what}",
            "lambda_max": round(lam_max, 4),
            "gain": cfg.gain,
            "control_rate_hz": cfg.control_rate,
            "k_h_lambda_max": round(x, 4),
            "largest_stable_gain": round(largest_stable_gain(lam_max, cfg.control_rate), 6),
            "max_degree": int(g.degrees()[0].max()),
        }
        self.events.record(state.t, "stiffness_warning", **data)
        return data

    def _theory(self, state: WorldState, stage: str) -> None:
        """Close (judge) or open the monitored interval at a check."""
        refs = self.supervisor.refs
        g = self.loop.graph(state, refs)
        last = self._nodes  # close and open of a check often see the same state and refs
        if last is not None and last[0] is state and last[1] is refs and last[2] is g:
            nodes, node_refs = last[3], last[4]
        else:
            q = state.target_positions
            pr = refs.positions(q)
            gps = g.anchored  # the virtual anchor nodes of the graph (faults: none for failed)
            nodes = np.vstack([state.drone_positions, q, pr[gps]])
            node_refs = np.vstack([pr, q, pr[gps]])
            self._nodes = (state, refs, g, nodes, node_refs)
        version = self.supervisor.ref_version
        if stage == "close":
            res = self.monitor.close(g, nodes, node_refs, version, self._saturated)
        else:
            self._saturated = False
            pred, step = self.monitor.predict(g, nodes, node_refs), self.loop.planned_step(g)
            sched = self.supervisor.schedule_check(state.t, pred, self.loop.config.gain, step)
            self._period = sched.period
            tol = self.supervisor.grounding_tolerances(g.n_edges) if pred is not None else None
            res = self.monitor.open(
                state.t,
                g,
                nodes,
                node_refs,
                version,
                period=sched.period,
                delta_z=None if tol is None else tol[0],
                eps_z=0.0 if tol is None else tol[1],
                step=step,
                prediction=pred,
            )
        if res is not None:
            self.events.record(state.t, f"theory_{stage}", **res)

    # -- the run -------------------------------------------------------------------------
    def run(self, progress: Callable[[float], None] | None = None) -> RunResult:
        """Run the scenario to its end; ``progress(fraction)`` is called as it goes."""
        sc, sup = self.scenario, self.supervisor
        wall0 = time.perf_counter()
        state = self.initial_state()
        dt = sc.inner.dt
        n_steps = round(sc.duration / dt)
        next_check = max(1, round(sc.supervisor.check_period / dt))  # step of the next check
        record_every = max(1, round(sc.record_period / dt))
        cmds = list(sc.commands)
        times, ps, qs, labels, frame_refs = [], [], [], [], []
        self.events.record(
            0.0,
            "start",
            scenario=sc.name,
            seed=sc.seed,
            drones=sc.n_drones,
            targets=list(self.names),
        )
        self.check_stiffness(state, "the start positions")
        faulty = bool(sc.faults)
        for k in range(n_steps + 1):
            view = state
            if faulty:
                state = self.apply_faults(state)
                view = sup.observe(sense(state, self._sensor_rng))
            if self.calls.pending:
                self._resolve_due(view)
            while cmds and cmds[0].t <= state.t + 1e-9:
                self.command(view, cmds.pop(0).text)
            if k > 0:
                sup.between_checks(view)
                if k >= next_check:
                    self._period = sc.supervisor.check_period  # unless the check chooses one
                    self.check(state, view)
                    next_check = k + max(1, round(self._period / dt))
            if k % record_every == 0 or k == n_steps:
                times.append(state.t)
                ps.append(state.drone_positions.copy())
                qs.append(state.target_positions.copy())
                labels.append(sup.labels())
                frame_refs.append(sup.refs)  # positions: after the loop, per references
            if k == n_steps:
                break
            state = self.loop.step(state, sup.refs)
            info = self.loop.last_info
            self._saturated |= info.saturated > 0
            self.monitor.add_step(info)
            if progress is not None and k % 50 == 0:
                progress(k / n_steps)
        for c in self.calls.cancel_all():
            self.events.record(
                state.t, "llm_unapplied", role=c.role, reason="run ended before the answer was due"
            )
        self._drain_sink(state.t)
        prs = _reference_frames(frame_refs, qs)
        moments = self.moments(state.t)
        wall = time.perf_counter() - wall0
        metrics = run_metrics(self, state, wall, np.asarray(ps), moments)
        if faulty:
            metrics["faults"] = {
                "events": len(sc.faults),
                "dropped": {str(i): why for i, why in sorted(sup.dropped.items())},
            }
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
            moments,
            sup.region_history,
            prs,
        )

    def moments(self, t_end: float) -> list[tuple[str, float]]:
        """Key moments for snapshots: start, the supervisor's milestones, end.

        The "after-split" milestone is the correction of a degraded formation; its
        snapshot is the frame just before it.
        """
        shift = {"after-split": self.scenario.record_period}
        out = [("start", 0.0)]
        out += [(name, t - shift.get(name, 0.0)) for name, t in self.supervisor.milestones]
        return [*out, ("end", t_end)]


_WRONG_REFERENCE = frozenset({DecisionKind.GROUPING, DecisionKind.BALANCE, DecisionKind.DISTORTED})
"""Findings of the truth judgement (a fresh rule verifier) that make a reference wrong."""


def _reference_frames(refs: list, qs: list[np.ndarray]) -> np.ndarray:
    """(T, Na, d) reference positions (m) of the recorded frames: frame ``f`` is
    ``refs[f].positions(qs[f])``, computed once per run of frames under the same references
    object (:meth:`AnchoredReferences.positions_over`, the same numbers)."""
    out, start = [], 0
    for f in range(1, len(refs) + 1):
        if f == len(refs) or refs[f] is not refs[start]:
            out.append(refs[start].positions_over(np.asarray(qs[start:f])))
            start = f
    return np.concatenate(out) if out else np.asarray([])


def _verify_args(req: CheckRequest) -> tuple:
    return (req.intent, req.plan, req.obs, req.clusters)


def _numeric_verifier(verifier: Verifier, config) -> RuleVerifier:
    """The run's embedded numeric verifier: ``verifier`` itself, its numeric fallback, or a
    new one -- one instance per run, since it keeps each group's last error."""
    for v in (verifier, getattr(verifier, "fallback", None)):
        if isinstance(v, RuleVerifier):
            return v
    return RuleVerifier(config)


def world_faults(active: list[FaultEvent], state: WorldState) -> Faults:
    """The world's fault masks for the ``active`` fault events (noise: the largest std)."""
    f = Faults.none(state.n_drones, state.n_targets)
    masks = {k: np.zeros(state.n_drones, dtype=bool) for k in ("fail", "freeze", "comm_loss")}
    hidden = np.zeros(state.n_targets, dtype=bool)
    std = np.array(f.noise_std, copy=True)
    for e in active:
        if e.kind in (FaultKind.FAIL, FaultKind.FREEZE, FaultKind.COMM_LOSS):
            masks[e.kind.value][list(e.drones)] = True
        elif e.kind is FaultKind.TARGET_LOST:
            hidden[list(e.targets)] = True
        else:
            std[list(e.targets)] = np.maximum(std[list(e.targets)], e.std_m)
    return Faults(masks["fail"], masks["freeze"], masks["comm_loss"], hidden, std)


def _fault_data(e: FaultEvent, names: tuple[str, ...]) -> dict:
    out: dict = {"fault": e.kind.value}
    if e.drones:
        out["drones"] = list(e.drones)
    if e.targets:
        out["targets"] = [names[k] for k in e.targets]
    if e.duration is not None:
        out["duration_s"] = e.duration
    if e.kind is FaultKind.NOISE:
        out["std_m"] = e.std_m
    return out

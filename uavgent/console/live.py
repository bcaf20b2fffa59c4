"""A live mission for the console: :meth:`Mission.run` on its own thread, driven by the page.

The mission's own clock loop runs unchanged (:meth:`uavgent.run.mission.Mission.run`); the
session hooks the step boundary (the inner loop's ``step``, called once per pass after the
commands, the between-check work and the check) to

- apply what the operator sent (commands, confirmations) through :meth:`Mission.command` on
  the supervisor's view of the world, exactly where a scenario's timed commands are applied;
- pace sim time against wall time (×1, ×5, ×20 or as fast as possible) and hold it when
  paused;
- publish a frame (positions, references, search cells, metrics) at a fixed wall-clock rate
  and the new events as decision-log rows.

Nothing here waits on a browser: readers take the latest published frame and the log rows
after their cursor (:meth:`LiveSession.view`); a slow or closed tab changes nothing.
"""

from __future__ import annotations

import collections
import queue
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from typing import Any

from pydantic import BaseModel

from uavgent.console.frames import live_frame, live_metrics, log_entry
from uavgent.console.protocol import (
    CommandMsg,
    ConfirmMsg,
    GraphMsg,
    PauseMsg,
    ResetMsg,
    SeekMsg,
    Speed,
    SpeedMsg,
)
from uavgent.inner.world import WorldState
from uavgent.intent import IntentError
from uavgent.outer.base import read
from uavgent.run.calls import Clock, EventSink
from uavgent.run.events import Event
from uavgent.run.mission import Mission
from uavgent.run.scenario import Scenario, load_scenario

__all__ = ["Backends", "LiveConfig", "LiveSession", "SessionView"]

#: ``backends(scenario, sink) -> (interpreter, verifier, formation generator or None)``
Backends = Callable[[Scenario, EventSink], tuple[Any, Any, Any]]

#: sim seconds a live mission may run (it runs until the operator stops it)
LIVE_DURATION_S = 1.0e6
#: shortest wall time (s) between two computations of the live metrics
METRICS_PERIOD_S = 0.25
#: when the sim falls this far behind wall time (s), it stops trying to catch up
MAX_LAG_S = 0.25


@dataclass(frozen=True)
class LiveConfig:
    """What ``uavgent serve`` runs.

    Parameters
    ----------
    scenario : str
        Built-in name or TOML path.
    seed : int, optional
        Overrides the scenario's seed (``reset`` may choose another).
    timeline : bool
        Also apply the scenario's timed commands.
    rate_hz : float
        Frames published per wall-clock second.
    speed : Speed
        Initial speed.
    clock : Clock
        Call scheduling of LLM backends (see :mod:`uavgent.run.calls`).
    paused : bool
        Start paused.
    """

    scenario: str
    seed: int | None = None
    timeline: bool = False
    rate_hz: float = 20.0
    speed: Speed = Speed.X1
    clock: Clock = Clock.LOCKSTEP
    paused: bool = False


@dataclass(frozen=True)
class SessionView:
    """What a reader sees: the epoch (bumped by a reset), the hello message, the latest frame
    and its number, and the log rows and command replies (append-only within an epoch)."""

    epoch: int
    hello: dict[str, Any]
    frame_no: int
    frame: dict[str, Any] | None
    log: list[dict[str, Any]]
    replies: list[dict[str, Any]]


class _Reset(Exception):
    pass


class _Stop(Exception):
    pass


@dataclass
class _Published:
    epoch: int = 0
    hello: dict[str, Any] = field(default_factory=dict)
    frame_no: int = 0
    frame: dict[str, Any] | None = None
    log: list[dict[str, Any]] = field(default_factory=list)
    replies: list[dict[str, Any]] = field(default_factory=list)


def _result_of(events: list[Event]) -> Event | None:
    """The last interpretation or rejection among ``events`` (a command's outcome)."""
    for ev in reversed(events):
        if ev.kind in ("interpretation", "command_rejected"):
            return ev
    return None


def command_reply(msg_id: str, text: str, ok: bool | None, events: list[Event]) -> dict:
    """The command box's answer to command ``msg_id`` from the events its run produced."""
    reply: dict[str, Any] = {"type": "result", "id": msg_id, "text": text}
    if ok is None:
        return reply | {"ok": None, "pending": True, "note": "interpreting in the background"}
    ev = _result_of(events)
    if ok and ev is not None and ev.kind == "interpretation":
        d = ev.data
        return reply | {
            "ok": True,
            "readback": d["readback"],
            "intent": d["intent"],
            "source": d["source"],
        }
    d = ev.data if ev is not None else {"reason": "rejected", "words": []}
    return reply | {"ok": False, "error": d["reason"], "words": list(d.get("words", []))}


class LiveSession:
    """A live mission on a background thread (see the module docstring).

    Parameters
    ----------
    config : LiveConfig
    backends : callable, optional
        Makes the interpreter, verifier and formation generator of each (re)started mission;
        the embedded rules by default.
    """

    mode = "live"

    def __init__(self, config: LiveConfig, backends: Backends | None = None) -> None:
        self.config = config
        self._backends = backends
        self._inbox: queue.SimpleQueue = queue.SimpleQueue()
        self._lock = threading.Lock()
        self._pub = _Published()
        self._thread: threading.Thread | None = None
        self._stopping = threading.Event()
        self.seed = config.seed
        self.paused = config.paused
        self.speed = config.speed
        self.graph = False
        self._warmed = False
        self.error: str | None = None
        # per mission (reset by attach)
        self._mission: Mission | None = None
        self._cursor = 0
        self._latency: dict[str, collections.deque] = {}
        self._stat_counts: dict[str, int] = {}
        self._prev_kind = ""
        self._last_close: dict | None = None
        self._pending: dict[str, str] = {}
        self._view: WorldState | None = None
        self._period = 1.0 / config.rate_hz
        self._next_publish = 0.0
        self._anchor = (0.0, 0.0)
        self._rate = (0.0, 0.0, 0.0)
        self._ended = False
        self._metrics: dict[str, Any] | None = None
        self._metrics_due = 0.0

    # -- readers (any thread) ------------------------------------------------------------
    def view(self) -> SessionView:
        """The latest published state (cheap; lists are shared and only ever appended to)."""
        with self._lock:
            p = self._pub
            return SessionView(p.epoch, p.hello, p.frame_no, p.frame, p.log, p.replies)

    def submit(self, msg: BaseModel) -> None:
        """Hand a validated message to the sim thread (never blocks)."""
        self._inbox.put(msg)

    # -- life cycle ----------------------------------------------------------------------
    def start(self) -> None:
        """Load the scenario and start the sim thread.

        Raises
        ------
        ScenarioError
            The scenario cannot be loaded (checked here, before any thread starts).
        """
        load_scenario(self.config.scenario, seed=self.seed)
        self._thread = threading.Thread(target=self._main, name="uavgent-live", daemon=True)
        self._thread.start()

    def stop(self, timeout: float = 5.0) -> None:
        """Stop the sim thread (it ends at its next step boundary)."""
        self._stopping.set()
        self._inbox.put(None)
        if self._thread is not None:
            self._thread.join(timeout)

    # -- the sim thread ------------------------------------------------------------------
    def _main(self) -> None:
        while not self._stopping.is_set():
            try:
                mission = self._build()
                self.error = None
            except Exception as exc:  # a backend that cannot start: said on the page
                self.error = f"cannot start the mission: {type(exc).__name__}: {exc}"
                self._console_log(0.0, self.error)
                if self._idle_until_reset():
                    return
                continue
            try:
                mission.run()
                self._ended = True
                self._console_log(self._state_t(), "the mission reached its end")
                self._collect(mission)
                self._publish(mission, self._last_state)
                if self._idle_until_reset():
                    return
            except _Reset:
                mission.calls.cancel_all()  # LLM calls in flight are not waited for
                continue
            except _Stop:
                mission.calls.cancel_all()
                return
            except Exception as exc:  # a failure inside the mission: shown, not a dead page
                mission.calls.cancel_all()
                self.error = f"the mission stopped: {type(exc).__name__}: {exc}"
                self._console_log(self._state_t(), self.error)
                self._ended = True
                self._publish(mission, self._last_state)
                if self._idle_until_reset():
                    return

    def _build(self) -> Mission:
        sc = load_scenario(self.config.scenario, seed=self.seed)
        sc = replace(
            sc,
            duration=LIVE_DURATION_S,
            record_period=LIVE_DURATION_S,
            commands=sc.commands if self.config.timeline else (),
        )
        sink = EventSink()
        interp = verif = form = None
        if self._backends is not None:
            interp, verif, form = self._backends(sc, sink)
        clock = self.config.clock
        mission = Mission(sc, interp, verif, clock=clock, sink=sink, formation=form)
        self._warm_up(mission)
        self.attach(mission)
        return mission

    def _warm_up(self, mission: Mission) -> None:
        """Interpret a throw-away command once with the embedded rules (their first call
        builds the unit registry and grammars, seconds the operator's first command would
        otherwise wait); nothing is applied or logged.  Never done with an LLM."""
        if self._warmed or not mission.interpreter.backend.is_rules:
            return
        self._warmed = True
        try:
            read(mission.interpreter, "hold at 10 m", mission.context(), None)
        except IntentError:
            pass

    def attach(self, mission: Mission) -> None:
        """Hook ``mission``'s step boundary and publish its hello (a new epoch)."""
        self._mission = mission
        self._cursor = 0
        self._latency = {"interpret": collections.deque(), "verify": collections.deque()}
        self._stat_counts = {}
        self._prev_kind = ""
        self._last_close = None
        self._pending = {}
        self._view = None
        self._ended = False
        self._metrics = None
        self._metrics_due = 0.0
        self._last_state = mission.initial_state()
        sc = mission.scenario
        real_step = mission.loop.step
        real_observe = mission.supervisor.observe

        def step(state: WorldState, _refs) -> WorldState:
            self._boundary(mission, state)
            return real_step(state, mission.supervisor.refs)

        def observe(readings) -> WorldState:
            self._view = real_observe(readings)
            return self._view

        mission.loop.step = step  # type: ignore[method-assign]
        mission.supervisor.observe = observe  # type: ignore[method-assign]
        hello = {
            "type": "hello",
            "mode": self.mode,
            "scenario": sc.name,
            "description": sc.description,
            "seed": sc.seed,
            "n_drones": sc.n_drones,
            "targets": list(sc.targets.names),
            "target_labels": dict(sc.target_labels),
            "radius_m": sc.inner.radius,
            "dt_s": sc.inner.dt,
            "check_period_s": sc.supervisor.check_period,
            "timeline": self.config.timeline,
            "speeds": [s.value for s in Speed],
            "interpreter": getattr(getattr(mission.interpreter, "backend", None), "value", "?"),
        }
        with self._lock:
            self._pub = _Published(epoch=self._pub.epoch + 1, hello=hello)
        self._anchor = (time.monotonic(), 0.0)
        self._next_publish = 0.0

    def _state_t(self) -> float:
        return self._last_state.t

    def _boundary(self, mission: Mission, state: WorldState) -> None:
        """Between the check and the step of one pass: inbox, pacing, publishing."""
        self._last_state = state
        self._collect(mission)
        while True:
            self._drain(mission, state)
            now = time.monotonic()
            if now >= self._next_publish:
                self._publish(mission, state)
                self._next_publish = now + self._period
            if self.paused:
                self._wait(self._next_publish - now, mission, state)
                continue
            factor = self.speed.factor
            if factor == float("inf"):
                return
            wall0, t0 = self._anchor
            due = wall0 + (state.t - t0) / factor
            if now >= due:
                if now - due > MAX_LAG_S:  # behind wall time: do not race to catch up
                    self._anchor = (now, state.t)
                return
            self._wait(min(due, self._next_publish) - now, mission, state)

    def _wait(self, seconds: float, mission: Mission, state: WorldState) -> None:
        try:
            msg = self._inbox.get(timeout=max(seconds, 0.0))
        except queue.Empty:
            return
        self._handle(msg, mission, state)

    def _drain(self, mission: Mission, state: WorldState) -> None:
        while True:
            try:
                msg = self._inbox.get_nowait()
            except queue.Empty:
                return
            self._handle(msg, mission, state)

    def _idle_until_reset(self) -> bool:
        """After the end (or a failed start): answer messages until a reset; True: stop."""
        while True:
            msg = self._inbox.get()
            if msg is None or self._stopping.is_set():
                return True
            if isinstance(msg, ResetMsg):
                self.seed = msg.seed if msg.seed is not None else self.seed
                return False
            if isinstance(msg, CommandMsg):
                why = self.error or "the mission has ended; reset to start again"
                self._reply({"type": "result", "id": msg.id, "ok": False, "error": why})

    # -- messages ------------------------------------------------------------------------
    def _handle(self, msg: BaseModel | None, mission: Mission, state: WorldState) -> None:
        if msg is None or self._stopping.is_set():
            raise _Stop
        view = self._view if self._view is not None else state
        t = state.t
        if isinstance(msg, CommandMsg):
            if msg.confirm:
                self._preview(msg, mission, view)
            else:
                self._command(msg.id, msg.text, mission, view)
        elif isinstance(msg, ConfirmMsg):
            text = self._pending.pop(msg.id, None)
            if text is None:
                self._reply(
                    {"type": "result", "id": msg.id, "ok": False, "error": "nothing to confirm"}
                )
            elif msg.type == "confirm":
                self._command(msg.id, text, mission, view)
            else:
                self._console_log(t, f"cancelled: {text}")
                self._reply({"type": "result", "id": msg.id, "ok": None, "cancelled": True})
        elif isinstance(msg, PauseMsg):
            paused = msg.type == "pause"
            if paused != self.paused:
                self.paused = paused
                self._anchor = (time.monotonic(), t)
                self._console_log(t, "paused" if paused else "resumed")
            self._next_publish = 0.0
        elif isinstance(msg, SpeedMsg):
            self.speed = msg.value
            self._anchor = (time.monotonic(), t)
            self._console_log(t, f"speed {msg.value.value}")
            self._next_publish = 0.0
        elif isinstance(msg, ResetMsg):
            self.seed = msg.seed if msg.seed is not None else self.seed
            raise _Reset
        elif isinstance(msg, GraphMsg):
            self.graph = msg.on
            self._next_publish = 0.0
        elif isinstance(msg, SeekMsg):
            self._reply({"type": "error", "error": "seek: only a replay has a time slider"})

    def _command(self, msg_id: str, text: str, mission: Mission, view: WorldState) -> None:
        """Apply ``text`` through :meth:`Mission.command` and answer the command box."""
        self._collect(mission)
        start = len(mission.events)
        calls = mission.calls.stats.get("interpret", {}).get("latency_s", [])
        n_calls = len(calls)
        ok = mission.command(view, text)
        produced = mission.events.events[start:]
        self._collect(mission)
        reply = command_reply(msg_id, text, ok, produced)
        calls = mission.calls.stats.get("interpret", {}).get("latency_s", [])
        if len(calls) > n_calls:
            reply["latency_ms"] = round(1000.0 * sum(calls[n_calls:]), 2)
        self._reply(reply)
        self._next_publish = self._metrics_due = 0.0

    def _preview(self, msg: CommandMsg, mission: Mission, view: WorldState) -> None:
        """Confirm mode: interpret only (the read-back the operator confirms or cancels)."""
        wall0 = time.perf_counter()
        base = {"type": "result", "id": msg.id, "text": msg.text}
        try:
            got = read(mission.interpreter, msg.text, mission.context(), mission.supervisor.intent)
        except IntentError as exc:
            self._reply(base | {"ok": False, "error": str(exc), "words": list(exc.words)})
            return
        finally:
            for kind, data in mission.sink.drain():
                mission.events.record(view.t, kind, **data)
        self._pending[msg.id] = msg.text
        self._console_log(view.t, f"awaiting confirmation: {msg.text}")
        self._reply(
            base
            | {
                "ok": None,
                "confirm": True,
                "readback": got.intent.describe(),
                "intent": got.intent.model_dump(mode="json"),
                "source": got.backend.value,
                "latency_ms": round(1000 * (time.perf_counter() - wall0), 2),
            }
        )

    # -- publishing ----------------------------------------------------------------------
    def _latencies(self, mission: Mission) -> None:
        """Queue the call latencies measured since the last look (per role, in order)."""
        for role, dq in self._latency.items():
            got = mission.calls.stats.get(role, {}).get("latency_s", [])
            seen = self._stat_counts.get(role, 0)
            dq.extend(got[seen:])
            self._stat_counts[role] = len(got)

    def _collect(self, mission: Mission) -> None:
        """New mission events -> log rows, each call's latency on the row it produced."""
        evs = mission.events.events
        if self._cursor >= len(evs):
            return
        self._latencies(mission)
        rows = []
        for ev in evs[self._cursor :]:
            lat = None
            if ev.kind == "interpretation" or (
                ev.kind == "command_rejected" and self._prev_kind != "interpretation"
            ):
                lat = self._pop("interpret")
            elif ev.kind == "check" and "checked_at" in ev.data:
                lat = self._pop("verify")
            elif ev.kind == "theory_close":
                self._last_close = ev.data
            self._prev_kind = ev.kind
            rows.append((ev, lat))
        self._cursor = len(evs)
        with self._lock:
            log = self._pub.log
            for ev, lat in rows:
                log.append(log_entry(len(log), ev, lat))

    def _pop(self, role: str) -> float | None:
        dq = self._latency[role]
        return dq.popleft() if dq else None

    def _console_log(self, t: float, text: str) -> None:
        ev = Event(float(t), "console", {"source": "console", "text": text})
        with self._lock:
            log = self._pub.log
            log.append(log_entry(len(log), ev))

    def _reply(self, reply: dict[str, Any]) -> None:
        with self._lock:
            self._pub.replies.append(reply)

    def _publish(self, mission: Mission, state: WorldState) -> None:
        now = time.monotonic()
        if self._metrics is None or now >= self._metrics_due:
            # the group RMSEs solve an assignment per group: at most ~5 % of the sim thread
            self._metrics = live_metrics(mission, state, self._last_close)
            self._metrics["t"] = round(state.t, 3)
            cost = time.monotonic() - now
            self._metrics_due = now + max(METRICS_PERIOD_S, 20.0 * cost)
        frame = live_frame(mission, state, with_graph=self.graph, metrics=self._metrics)
        w0, t0, rate = self._rate
        if now - w0 >= 1.0:
            rate = (state.t - t0) / (now - w0) if w0 > 0 else 0.0
            self._rate = (now, state.t, rate)
        frame.update(
            paused=self.paused,
            speed=self.speed.value,
            sim_rate=round(rate, 2),
            graph=self.graph,
            ended=self._ended,
        )
        with self._lock:
            self._pub.frame = frame
            self._pub.frame_no += 1

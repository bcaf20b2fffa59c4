"""A finished run in the console: ``uavgent replay RUN_DIR`` (trajectory + events, a slider).

The run directory is what ``uavgent run`` writes: ``trajectory.npz`` (``times``,
``drone_positions``, ``target_positions``, ``labels``, ``target_names``), ``events.jsonl`` and,
if present, ``metrics.json``.  A player thread moves the replay time at the chosen speed and
publishes frames at a fixed rate, like a live session; ``seek`` jumps to a time.
"""

from __future__ import annotations

import json
import queue
import threading
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from pydantic import BaseModel

from uavgent.console.frames import flat, log_entry, replay_frame
from uavgent.console.live import SessionView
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
from uavgent.run.events import Event, EventLogError, read_event_log

__all__ = ["ReplayError", "ReplaySession", "RunRecord", "load_run"]

_KEYS = ("times", "drone_positions", "target_positions", "labels")


class ReplayError(ValueError):
    """The run directory cannot be replayed (the message is one line)."""


@dataclass(frozen=True)
class RunRecord:
    """A finished run: ``times`` (T,) s, ``drones`` (T, Na, 3) m, ``targets`` (T, Nb, 3) m,
    ``labels`` (T, Na), target ``names``, ``events`` (dicts in time order), ``metrics``;
    where the run recorded them, the references ``refs`` (T, Na, 3) m and the search
    ``regions`` in force from each time on, ``(t, (M, 2) outline)``."""

    name: str
    seed: int | None
    times: np.ndarray
    drones: np.ndarray
    targets: np.ndarray
    labels: np.ndarray
    names: tuple[str, ...]
    events: list[dict[str, Any]]
    metrics: dict[str, Any]
    refs: np.ndarray | None = None
    regions: tuple[tuple[float, np.ndarray], ...] = ()


def load_run(run_dir: str | Path) -> RunRecord:
    """Read a run directory written by ``uavgent run``.

    Raises
    ------
    ReplayError
        A file is missing, unreadable or inconsistent.
    """
    d = Path(run_dir)
    if not d.is_dir():
        raise ReplayError(f"{d}: not a directory (give the --out directory of `uavgent run`)")
    traj = d / "trajectory.npz"
    try:
        with np.load(traj, allow_pickle=False) as z:
            missing = [k for k in _KEYS if k not in z]
            if missing:
                raise ReplayError(f"{traj}: missing arrays {', '.join(missing)}")
            arrays = {k: np.asarray(z[k]) for k in _KEYS}
            names = tuple(str(n) for n in z["target_names"]) if "target_names" in z else ()
            refs = np.asarray(z["reference_positions"]) if "reference_positions" in z else None
            regions = _regions(z)
    except FileNotFoundError:
        raise ReplayError(f"{d}: no trajectory.npz (is this a run directory?)") from None
    except (OSError, ValueError) as exc:
        if isinstance(exc, ReplayError):
            raise
        raise ReplayError(f"{traj}: cannot read ({exc})") from None
    t, p, q, lab = (arrays[k] for k in _KEYS)
    ok = (
        t.ndim == 1
        and t.size > 0
        and p.ndim == 3
        and p.shape[0] == t.size
        and p.shape[2] == 3
        and q.ndim == 3
        and q.shape[0] == t.size
        and lab.shape == p.shape[:2]
    )
    if not ok:
        raise ReplayError(f"{traj}: arrays of inconsistent shapes")
    if refs is not None and refs.shape != p.shape:
        refs = None  # an older or foreign file: replay without references
    if not names:
        names = tuple(f"target{k + 1}" for k in range(q.shape[1]))
    events = _read_events(d / "events.jsonl")
    metrics: dict[str, Any] = {}
    if (d / "metrics.json").is_file():
        try:
            metrics = json.loads((d / "metrics.json").read_text(encoding="utf-8"))
        except (OSError, json.JSONDecodeError) as exc:
            raise ReplayError(f"{d / 'metrics.json'}: cannot read ({exc})") from None
    start = next((e for e in events if e["kind"] == "start"), {})
    name = str(metrics.get("scenario") or start.get("scenario") or d.name)
    seed = metrics.get("seed", start.get("seed"))
    return RunRecord(name, seed, t, p, q, lab, names, events, metrics, refs, regions)


def _regions(z) -> tuple[tuple[float, np.ndarray], ...]:
    if "region_times" not in z or "region_vertices" not in z:
        return ()
    times, verts = np.asarray(z["region_times"]), np.asarray(z["region_vertices"])
    if verts.ndim != 3 or verts.shape[0] != times.size:
        return ()
    return tuple(
        (float(t), v[np.isfinite(v).all(axis=1)]) for t, v in zip(times, verts, strict=True)
    )


def _read_events(path: Path) -> list[dict[str, Any]]:
    try:
        return read_event_log(path)
    except EventLogError as exc:
        raise ReplayError(str(exc)) from None


def _row(seq: int, e: dict[str, Any]) -> dict[str, Any]:
    data = {k: v for k, v in e.items() if k not in ("t", "wall_time", "kind")}
    latency = data.get("latency_s") if e["kind"] == "llm_response" else None
    ev = Event(float(e["t"]), str(e["kind"]), data, float(e.get("wall_time", 0.0)))
    return log_entry(seq, ev, latency)


class ReplaySession:
    """Plays a :class:`RunRecord` (the console's replay mode).

    Parameters
    ----------
    record : RunRecord
    rate_hz : float
        Frames published per wall-clock second.
    speed : Speed
    paused : bool
        Start paused (at t = 0).
    """

    mode = "replay"

    def __init__(
        self, record: RunRecord, rate_hz: float = 20.0, speed: Speed = Speed.X1, paused=False
    ) -> None:
        self.record = record
        self.speed = speed
        self.paused = paused
        self.t = float(record.times[0])
        self._period = 1.0 / rate_hz
        self._inbox: queue.SimpleQueue = queue.SimpleQueue()
        self._lock = threading.Lock()
        self._stopping = threading.Event()
        self._thread: threading.Thread | None = None
        self._log = [_row(k, e) for k, e in enumerate(record.events)]
        self._replies: list[dict[str, Any]] = []
        self._frame: dict[str, Any] | None = None
        self._frame_no = 0
        r = record
        self._hello = {
            "type": "hello",
            "mode": self.mode,
            "scenario": r.name,
            "seed": r.seed,
            "n_drones": int(r.drones.shape[1]),
            "targets": list(r.names),
            "target_labels": {},
            "duration_s": float(r.times[-1]),
            "record_period_s": float(np.median(np.diff(r.times))) if r.times.size > 1 else 0.1,
            "speeds": [s.value for s in Speed],
            "target_trajectory": {
                "times": np.round(r.times, 3).tolist(),
                "positions": [flat(r.targets[:, k]) for k in range(r.targets.shape[1])],
            },
        }
        self._publish()

    # -- readers -------------------------------------------------------------------------
    def view(self) -> SessionView:
        with self._lock:
            return SessionView(
                1, self._hello, self._frame_no, self._frame, self._log, self._replies
            )

    def submit(self, msg: BaseModel) -> None:
        self._inbox.put(msg)

    def start(self) -> None:
        self._thread = threading.Thread(target=self._main, name="uavgent-replay", daemon=True)
        self._thread.start()

    def stop(self, timeout: float = 5.0) -> None:
        self._stopping.set()
        self._inbox.put(None)
        if self._thread is not None:
            self._thread.join(timeout)

    # -- the player thread ---------------------------------------------------------------
    def frame_at(self, t: float) -> dict[str, Any]:
        """The recorded frame at or just before ``t`` (s)."""
        r = self.record
        k = int(np.clip(np.searchsorted(r.times, t + 1e-9, side="right") - 1, 0, r.times.size - 1))
        f = replay_frame(r.times[k], r.drones[k], r.targets[k], r.labels[k], r.events)
        if r.refs is not None:
            f["refs"] = flat(r.refs[k])
        shown = [v for t0, v in r.regions if t0 <= r.times[k] + 1e-9]
        if shown and len(shown[-1]):
            f["region"] = {"outline": np.round(shown[-1], 2).tolist(), "cells": []}
        return f | {
            "paused": self.paused,
            "speed": self.speed.value,
            "ended": k == r.times.size - 1,
        }

    def _publish(self) -> None:
        f = self.frame_at(self.t)
        with self._lock:
            self._frame = f
            self._frame_no += 1

    def _main(self) -> None:
        end = float(self.record.times[-1])
        last = time.monotonic()
        while not self._stopping.is_set():
            try:
                msg = self._inbox.get(timeout=self._period)
            except queue.Empty:
                msg = False
            if msg is None:
                return
            if msg is not False:
                self._handle(msg, end)
            now = time.monotonic()
            if not self.paused:
                step = (now - last) * self.speed.factor
                self.t = end if not np.isfinite(step) else min(end, self.t + step)
                if self.t >= end:
                    self.paused = True
            last = now
            self._publish()

    def _handle(self, msg: BaseModel, end: float) -> None:
        if isinstance(msg, SeekMsg):
            self.t = float(np.clip(msg.t, self.record.times[0], end))
        elif isinstance(msg, PauseMsg):
            self.paused = msg.type == "pause"
            if not self.paused and self.t >= end:
                self.t = float(self.record.times[0])
        elif isinstance(msg, SpeedMsg):
            self.speed = msg.value
        elif isinstance(msg, CommandMsg | ConfirmMsg):
            reply = {
                "type": "result",
                "id": msg.id,
                "ok": False,
                "error": "a replay takes no commands",
            }
            with self._lock:
                self._replies.append(reply)
        elif isinstance(msg, ResetMsg | GraphMsg):
            with self._lock:
                self._replies.append(
                    {"type": "error", "error": f"{msg.type}: not available in a replay"}
                )

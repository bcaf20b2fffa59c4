"""Event log: every command, interpretation, check, decision and reason, with its sim time.

Nothing the operator said is lost: the log is append-only and written as JSON lines.
"""

from __future__ import annotations

import json
import time
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

__all__ = ["Event", "EventLog", "EventLogError", "read_event_log"]


class EventLogError(ValueError):
    """An ``events.jsonl`` that cannot be read (one line naming the file and the problem)."""


def read_event_log(path: str | Path) -> list[dict[str, Any]]:
    """The events of a run's ``events.jsonl``, in time order.

    Raises
    ------
    EventLogError
        Missing or unreadable file, a line that is not JSON, or an event without a
        numeric ``t`` and a ``kind``.
    """
    path = Path(path)
    try:
        lines = path.read_text(encoding="utf-8").splitlines()
    except FileNotFoundError:
        raise EventLogError(f"{path}: missing (not a finished run directory?)") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise EventLogError(f"{path}: cannot read: {exc}") from None
    events = []
    for n, line in enumerate(lines, 1):
        if not line.strip():
            continue
        try:
            ev = json.loads(line)
        except json.JSONDecodeError as exc:
            raise EventLogError(f"{path}:{n}: not JSON ({exc.msg})") from None
        if not (isinstance(ev, dict) and isinstance(ev.get("t"), int | float) and "kind" in ev):
            raise EventLogError(f"{path}:{n}: not an event (needs 't' and 'kind')")
        events.append(ev)
    events.sort(key=lambda e: e["t"])
    return events


def _jsonable(value: Any) -> Any:
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, dict):
        return {str(k): _jsonable(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_jsonable(v) for v in value]
    if isinstance(value, float) and not np.isfinite(value):
        return None
    return value


@dataclass(frozen=True)
class Event:
    """One log entry: sim time ``t`` (s), wall-clock time (s since epoch), kind and data."""

    t: float
    kind: str
    data: dict[str, Any]
    wall_time: float = field(default_factory=time.time)

    def to_dict(self) -> dict[str, Any]:
        return {
            "t": round(self.t, 6),
            "wall_time": self.wall_time,
            "kind": self.kind,
            **_jsonable(self.data),
        }


#: Events flushed to the mirror file at once: what the operator said and how it was read,
#: refusals, faults and the end (nothing the operator said is lost if the process dies).
FLUSHED_AT_ONCE = frozenset(
    {"command", "interpretation", "interpretation_conflict", "command_rejected", "fault", "end"}
)
#: Other events reach the mirror file at least this often (s of wall time).
FLUSH_EVERY_S = 0.25


class EventLog:
    """Append-only list of :class:`Event`, optionally mirrored to a JSONL file as it grows
    (operator events flushed at once, the others at least every :data:`FLUSH_EVERY_S`)."""

    def __init__(self, path: str | Path | None = None) -> None:
        self.events: list[Event] = []
        self._file = open(path, "w", encoding="utf-8") if path is not None else None
        self._flushed = time.monotonic()
        self._pending = 0  # events recorded but not yet written to the file

    def record(self, t: float, kind: str, **data: Any) -> Event:
        """Append an event of ``kind`` at sim time ``t`` (s)."""
        ev = Event(float(t), kind, data)
        self.events.append(ev)
        if self._file is not None:
            self._pending += 1
            now = time.monotonic()
            if kind in FLUSHED_AT_ONCE or now - self._flushed >= FLUSH_EVERY_S:
                self._write_pending()
                self._flushed = now
        return ev

    def _write_pending(self) -> None:
        """Write the events not yet in the file, in order, and flush it."""
        if self._file is None or not self._pending:
            return
        for e in self.events[len(self.events) - self._pending :]:
            self._file.write(json.dumps(e.to_dict()) + "\n")
        self._pending = 0
        self._file.flush()

    def of_kind(self, *kinds: str) -> list[Event]:
        """Events whose kind is one of ``kinds``."""
        return [e for e in self.events if e.kind in kinds]

    def __iter__(self) -> Iterator[Event]:
        return iter(self.events)

    def __len__(self) -> int:
        return len(self.events)

    def write(self, path: str | Path) -> None:
        """Write all events to ``path`` as JSON lines."""
        with open(path, "w", encoding="utf-8") as f:
            for e in self.events:
                f.write(json.dumps(e.to_dict()) + "\n")

    def close(self) -> None:
        if self._file is not None:
            self._write_pending()
            self._file.close()
            self._file = None

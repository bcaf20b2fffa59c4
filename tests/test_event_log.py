"""The event log's file mirror: operator events reach the file at once, the others by close."""

from __future__ import annotations

import json

from uavgent.run.events import FLUSHED_AT_ONCE, EventLog


def _lines(path) -> list[dict]:
    return [json.loads(x) for x in path.read_text(encoding="utf-8").splitlines()]


def test_operator_events_are_in_the_file_at_once_and_everything_by_close(tmp_path):
    path = tmp_path / "events.jsonl"
    log = EventLog(path)
    log.record(0.0, "theory_close", lam=1.5)
    assert _lines(path) == []  # buffered: not an operator event, the flush interval not over
    log.record(0.5, "command", text="track car 1")
    got = _lines(path)
    assert [e["kind"] for e in got] == ["theory_close", "command"]  # in order, nothing lost
    log.record(1.0, "decision", reason="ok")
    log.close()
    assert [e["kind"] for e in _lines(path)] == ["theory_close", "command", "decision"]
    assert {"command", "interpretation", "end"} <= FLUSHED_AT_ONCE


def test_a_log_without_a_file_keeps_the_events_in_memory():
    log = EventLog()
    log.record(0.0, "command", text="hover")
    log.close()
    assert [e.kind for e in log] == ["command"]

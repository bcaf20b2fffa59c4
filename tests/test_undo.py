"""'Undo that': the run restores the intent in force before the last applied command."""

from __future__ import annotations

import pytest

from uavgent.outer.interpreter import interpret, is_undo
from uavgent.run.mission import Mission
from uavgent.run.scenario import load_scenario


@pytest.mark.parametrize(
    ("text", "undo"),
    [
        ("Undo that.", True),
        ("undo the last change", True),
        ("take that last change back", True),
        ("ok, back to the previous one", True),
        ("no, back to the previous order", True),
        ("revert", True),
        ("undo the van", False),
        ("go back to the first car", False),
        ("back to the van", False),
        ("undo collision avoidance", False),
    ],
)
def test_undo_words(text, undo):
    assert is_undo(text) is undo


def test_undo_restores_the_intent_before_the_last_command():
    m = Mission(load_scenario("police-chase-3"))
    state = m.initial_state()
    assert m.command(state, "Follow car 1 in a circle.") is True
    first = m.supervisor.intent
    assert m.command(state, "Now car 2 instead, 5 m apart.") is True
    assert m.supervisor.intent != first
    assert m.command(state, "undo that") is True
    assert m.supervisor.intent == first
    ev = m.events.of_kind("interpretation")[-1]
    assert ev.data["source"] == "undo" and "car 2" in ev.data["note"]
    # the first order has nothing before it: refused, the intent stays
    assert m.command(state, "undo that") is False
    assert m.supervisor.intent == first
    assert m.events.of_kind("command_rejected")[-1].data["reason"] == "no order came before it"


def test_undo_with_nothing_applied_is_refused_and_a_refused_command_is_not_undone():
    m = Mission(load_scenario("police-chase-3"))
    state = m.initial_state()
    assert m.command(state, "undo") is False
    assert m.command(state, "Follow car 1 in a circle.") is True
    assert m.command(state, "Follow car 2 in a square.") is True
    kept = m.supervisor.intent
    assert m.command(state, "follow car 9") is False  # refused: no history entry
    assert m.supervisor.intent == kept
    assert m.command(state, "take that last change back") is True
    assert m.supervisor.intent.groups[0].targets == ["car1"]


def test_the_interpreter_alone_still_refuses_undo():
    """Undo needs the run's history; the interpreter has only the current intent."""
    from uavgent.intent import IntentError

    ctx = Mission(load_scenario("police-chase-3")).context()
    cur = interpret("Follow car 1 in a circle.", ctx)
    with pytest.raises(IntentError):
        interpret("undo that", ctx, cur)

"""LLM answers cross-checked against the rules, end to end, with a scripted LLM server.

A real OpenAI-compatible HTTP server on 127.0.0.1 (no model: it answers with chosen JSON)
plays a model that misreads every command as "hold as a line" -- schema-valid and within
the limits, so validation alone would execute it.  The rules read every command of
police-chase-1, so the cross-check must execute the rules' readings, record both in an
``interpretation_conflict`` event, and end in exactly the rules' end state.
"""

from __future__ import annotations

import pytest
from cli_runs import end_state, run_cli
from scripted_llm import ScriptedLLM, scripted_llm_server


@pytest.fixture()
def scripted_llm():
    with scripted_llm_server() as url:
        yield url


def test_misreading_llm_is_overruled_by_the_rules_reading(scripted_llm, tmp_path):
    rules, _ = run_cli("police-chase-1", [], tmp_path / "rules")
    llm, events = run_cli(
        "police-chase-1",
        ["--llm", "openai", "--llm-base-url", scripted_llm, "--llm-timeout", "10"],
        tmp_path / "llm",
    )
    assert "interpret" in ScriptedLLM.answered and "verify" in ScriptedLLM.answered
    assert end_state(llm) == end_state(rules)
    commands = [e for e in events if e["kind"] == "command"]
    conflicts = [e for e in events if e["kind"] == "interpretation_conflict"]
    readings = [e for e in events if e["kind"] == "interpretation"]
    assert len(conflicts) == len(commands) == len(readings) >= 2
    for c in conflicts:
        assert c["llm"]["mode"] == "stationary" and c["rules"]["mode"] == "track"
        assert c["chosen"] == "rules" and c["differences"]
    # the event names the backend that produced the executed intent, not the one asked
    assert all(r["source"] == "rules" and "conflict" in r["note"] for r in readings)
    assert llm["supervision"]["interpreter_llm"]["interpreter"]["conflicts"] == len(commands)

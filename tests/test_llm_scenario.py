"""A full paper scenario with LLM supervision against a real llama.cpp server.

Whatever the small model answers, validation, the numeric veto and the rules fallback must
leave police-chase-1 in the same end state as the embedded rules backend.
"""

from __future__ import annotations

import pytest
from cli_runs import end_state, run_cli

pytestmark = pytest.mark.llm_server


def test_police_chase_1_with_llm_matches_rules(llama_server, tmp_path):
    rules, _ = run_cli("police-chase-1", [], tmp_path / "rules")
    llm, events = run_cli(
        "police-chase-1",
        ["--llm", "openai", "--llm-base-url", llama_server, "--llm-timeout", "60"],
        tmp_path / "llm",
    )
    assert end_state(llm) == end_state(rules)
    assert all(g["formation_rmse_m"] < 0.5 for g in llm["final"])
    kinds = {e["kind"] for e in events}
    assert "llm_call" in kinds  # the model was really asked, answers and latencies logged
    calls = [e for e in events if e["kind"] == "llm_call"]
    assert all("latency_s" in e and "outcome" in e for e in calls)
    sup = llm["supervision"]
    assert sup["interpreter"] == "openai" and sup["verifier"] == "openai"
    assert sup["calls"]["verify"]["n"] >= 10  # the LLM verifier ran at the checks


def test_sar_2_realtime_llm_supervision_finishes(llama_server, tmp_path):
    """Realtime clock: answers arrive after their measured latency; the search still ends in
    the cube around the person, whatever the model proposed (infeasible intents fall back)."""
    m, events = run_cli(
        "sar-2",
        [
            "--llm",
            "openai",
            "--llm-base-url",
            llama_server,
            "--llm-timeout",
            "60",
            "--clock",
            "realtime",
        ],
        tmp_path,
    )
    assert m["search"]["detected"]
    assert m["final"][0]["formation"] == "cube" and m["final"][0]["formation_rmse_m"] < 0.5
    responses = [e for e in events if e["kind"] == "llm_response"]
    assert responses and all(e["sim_delay_s"] >= e["latency_s"] - 0.06 for e in responses)
    assert m["supervision"]["clock"] == "realtime"

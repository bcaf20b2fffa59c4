"""End-to-end tests against a REAL llama.cpp server (SmolLM2-135M), no mocks.

SmolLM2-135M is a weak interpreter: these tests do not assert that it understands the
commands, only that whatever it answers, the result is safe -- a checked intent (the
model's or the rules fallback's) or a rejection -- and that every step is visible in the
events. Enabled by ``UAVGENT_LLM_TESTS=1`` / ``UAVGENT_REQUIRE_LLM=1`` / ``-m llm_server``.
"""

from __future__ import annotations

import json
import logging
import urllib.request

import numpy as np
import pytest
from verification_states import verification_states

from uavgent.intent import Intent, IntentError, InterpretContext, check_intent
from uavgent.llm import (
    EmbeddedChat,
    LLMConfig,
    LLMFormation,
    LLMInterpreter,
    LLMRequestError,
    LLMVerifier,
    OpenAIChat,
    extract_json,
)
from uavgent.middle.supervisor import SupervisorConfig
from uavgent.middle.verifier import RuleVerifier
from uavgent.outer.interpreter import RuleInterpreter

pytestmark = pytest.mark.llm_server

CARS = ("car1", "car2", "car3")
CTX = InterpretContext(
    n_drones=24,
    target_names=CARS,
    target_labels={"car1": "red car", "car2": "blue car", "car3": "white van"},
    altitude_band=(2.0, 60.0),
)
RULES = RuleInterpreter()
TIMEOUT = 90.0  # generous: CI machines are small and may be shared


def interpreter(url, **cfg):
    events: list[tuple[str, dict]] = []
    config = LLMConfig(base_url=url, timeout_s=cfg.pop("timeout_s", TIMEOUT), **cfg)
    chat = OpenAIChat(config)
    interp = LLMInterpreter(chat, config, on_event=lambda k, **d: events.append((k, d)))
    return interp, chat, events


def test_end_to_end_intents_are_valid(llama_server):
    interp, chat, ev = interpreter(llama_server, max_retries=1)
    answered = 0
    for text in ("Track car 2 in a circle", "Follow the group of cars in a grid formation."):
        ev.clear()
        try:
            intent = interp.interpret(text, CTX)
        except IntentError:
            pytest.fail(f"{text!r} is a valid command; the rules fallback grounds it")
        assert isinstance(intent, Intent) and intent.raw_text == text
        assert check_intent(intent, CTX) == []
        calls = [d for k, d in ev if k == "llm_call"]
        assert calls, ev
        for d in calls:
            assert d["outcome"] in ("ok", "invalid", "timeout"), d
            if d["outcome"] != "timeout":
                assert "raw" in d, d  # the raw answer (possibly empty) is in the event
                assert d["latency_s"] > 0
                answered += 1
        if calls[-1]["outcome"] == "ok":
            assert not any(k == "llm_fallback" for k, _ in ev)
            extract_json(calls[-1]["raw"])  # the used answer is JSON
        else:
            assert ev[-1][0] == "llm_fallback" and intent == RULES.interpret(text, CTX)
    assert answered  # the server answered at least once
    # llama-cpp-python's server lists owned_by "me": schema sent as json_object + schema
    assert chat.mode == "json_object_schema"
    s = interp.llm_summary()["interpreter"]
    assert s["requests"] == 2 and s["latency_p50_s"] > 0


def test_json_schema_form_steps_down(llama_server):
    # no detection: probe OpenAI's json_schema form, get HTTP 500, step down and remember
    cfg = LLMConfig(base_url=llama_server, timeout_s=TIMEOUT, max_tokens=24)
    chat = OpenAIChat(cfg)
    chat._detect = False
    schema = {"type": "object", "properties": {"ok": {"type": "boolean"}}, "required": ["ok"]}
    msgs = [{"role": "user", "content": 'Answer {"ok": true}'}]
    text, latency = chat.complete(msgs, schema)
    assert chat.mode == "json_object_schema"
    assert isinstance(extract_json(text)["ok"], bool) and latency > 0
    forced = OpenAIChat(cfg.with_(structured="json_schema"))
    with pytest.raises(LLMRequestError) as e:
        forced.complete(msgs, schema)
    assert e.value.status == 500


def test_truncated_answers_fall_back(llama_server):
    # max_tokens=6 cuts every answer: invalid JSON, re-prompt, then the rules decide
    interp, _, ev = interpreter(llama_server, max_tokens=6, max_retries=1)
    text = "Track car 3 in a square 4 m apart"
    intent = interp.interpret(text, CTX)
    assert check_intent(intent, CTX) == []
    assert intent == RULES.interpret(text, CTX)
    assert [(k, d.get("outcome") or d.get("result")) for k, d in ev] == [
        ("llm_call", "invalid"),
        ("llm_call", "invalid"),
        ("llm_fallback", "intent"),
    ]
    assert all("raw" in d for k, d in ev if k == "llm_call")  # recorded, whatever it is


def test_nonexistent_target_is_rejected(llama_server):
    # the command names a target that does not exist: whatever the model answers
    # (car7, or a real car it made up), the command is rejected or gets a checked intent
    interp, _, ev = interpreter(llama_server, max_retries=0)
    try:
        intent = interp.interpret("Track car 7 in a circle", CTX)
    except IntentError as exc:
        assert "car 7" in str(exc) or "car7" in str(exc)
        assert ev[-1][0] == "llm_fallback" and ev[-1][1]["result"] == "rejected"
    else:
        assert check_intent(intent, CTX) == []
        assert all(t in CARS for g in intent.groups for t in g.targets)


def test_timeout_falls_back(llama_server):
    # model and structured form given: no discovery request, the completion itself times out
    with urllib.request.urlopen(f"{llama_server}/models", timeout=10) as r:
        model = json.loads(r.read())["data"][0]["id"]
    interp, _, ev = interpreter(
        llama_server, timeout_s=0.001, max_retries=1, model=model, structured="json_object_schema"
    )
    intent = interp.interpret("Track car 1 in a line", CTX)
    assert intent == RULES.interpret("Track car 1 in a line", CTX)
    outcomes = [d["outcome"] for k, d in ev if k == "llm_call"]
    assert outcomes == ["timeout", "timeout"]
    assert ev[-1][0] == "llm_fallback" and "timeout" in ev[-1][1]["reason"]
    assert interp.llm_summary()["interpreter"]["timeouts"] == 2


def test_server_dies_mid_run(start_llama_server, caplog):
    srv = start_llama_server()
    interp, chat, ev = interpreter(srv.base_url, max_retries=2)
    text, _ = chat.complete([{"role": "user", "content": "Say OK"}], None, max_tokens=2)
    assert isinstance(text, str)  # the server worked ...
    srv.stop()  # ... and dies
    with caplog.at_level(logging.WARNING, logger="uavgent.llm"):
        intent = interp.interpret("Track car 2 in a circle", CTX)
    assert intent == RULES.interpret("Track car 2 in a circle", CTX)
    calls = [d for k, d in ev if k == "llm_call"]
    assert len(calls) == 1 and calls[0]["outcome"] == "error"  # no retry when unreachable
    assert calls[0]["error"].startswith(f"cannot reach LLM server at {srv.base_url}")
    assert ev[-1][0] == "llm_fallback"
    warnings = [r.getMessage() for r in caplog.records if r.levelno == logging.WARNING]
    assert len(warnings) == 1 and "\n" not in warnings[0]


def test_verifier_answers_parsed_or_no_decision(llama_server):
    states = verification_states(n_consistent=1, n_per_wrong_kind=1)
    consistent = states[0]
    merged = next(s for s in states if s.kind == "merged")
    events: list[tuple[str, dict]] = []
    cfg = LLMConfig(base_url=llama_server, timeout_s=TIMEOUT)
    v = LLMVerifier(
        OpenAIChat(cfg),
        cfg,
        RuleVerifier(SupervisorConfig()),
        on_event=lambda k, **d: events.append((k, d)),
    )
    for s in (consistent, merged):
        events.clear()
        d = v.verify(s.intent, s.plan, s.obs, s.clusters)
        call = next(e for k, e in events if k == "llm_call")
        # whatever the model says -- JSON, prose, or nothing at all (it may stop at once):
        # a usable answer is parsed, anything else is "no decision" and the rules decide
        assert call["outcome"] in ("ok", "invalid", "timeout", "error"), call
        if call["outcome"] == "ok":
            ans = extract_json(call["raw"])
            assert (
                set(ans) == {"feedback", "reason"}
                and d.findings["llm"]["feedback"] is (ans["feedback"])
            )
        else:
            assert d.source == "rules" and d.findings["llm"]["decision"] is None
        if s.wrong:
            assert d.correct  # numeric veto: a wrong grouping is always corrected
    s = v.llm_summary()["verifier"]
    assert s["requests"] == 2 and s["calls"] == 2


def test_formation_table(llama_server):
    cfg = LLMConfig(base_url=llama_server, timeout_s=TIMEOUT, max_retries=0)
    f = LLMFormation(OpenAIChat(cfg), cfg)
    pts = f.offsets("line", 4, 2.0)
    assert pts.shape == (4, 3) and np.all(np.isfinite(pts))
    assert f.last_source in ("llm", "rules")


def test_embedded_in_process(llm_model):
    cfg = LLMConfig(backend="embedded", timeout_s=TIMEOUT, max_retries=0)
    interp = LLMInterpreter(EmbeddedChat(cfg), cfg)
    assert interp.name == "embedded"
    intent = interp.interpret("Track car 2 in a circle", CTX)
    assert check_intent(intent, CTX) == []
    s = interp.llm_summary()["interpreter"]
    assert s["calls"] == 1 and s["timeouts"] == 0

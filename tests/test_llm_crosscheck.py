"""LLM answers cross-checked against the rules, end to end, with a scripted LLM server.

A real OpenAI-compatible HTTP server on 127.0.0.1 (no model: it answers with chosen JSON)
plays a model that misreads every command as "hold as a line" -- schema-valid and within
the limits, so validation alone would execute it.  The rules read every command of
police-chase-1, so the cross-check must execute the rules' readings, record both in an
``interpretation_conflict`` event, and end in exactly the rules' end state.
"""

from __future__ import annotations

import json
import threading
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from typing import ClassVar

import pytest
from cli_runs import end_state, run_cli

MISREADING = {
    "mode": "stationary",
    "tracking": False,
    "groups": [],
    "formation": "line",
    "even_split": False,
    "spacing": 2.0,
    "altitude": None,
    "search_region": None,
    "search_target": None,
    "on_detect": None,
    "hold_position": False,
}
CONSISTENT = {"feedback": False, "reason": "The formation matches the request."}


class ScriptedLLM(BaseHTTPRequestHandler):
    """``GET /v1/models`` and ``POST /v1/chat/completions`` with scripted answers."""

    answered: ClassVar[list[str]] = []

    def log_message(self, *args) -> None:  # keep pytest output clean
        pass

    def _send(self, status: int, body: dict) -> None:
        data = json.dumps(body).encode()
        self.send_response(status)
        self.send_header("Content-Type", "application/json")
        self.send_header("Content-Length", str(len(data)))
        self.end_headers()
        self.wfile.write(data)

    def do_GET(self) -> None:
        if self.path.rstrip("/").endswith("/models"):
            self._send(200, {"object": "list", "data": [{"id": "scripted", "owned_by": "me"}]})
        else:
            self._send(404, {"error": "not found"})

    def do_POST(self) -> None:
        body = json.loads(self.rfile.read(int(self.headers["Content-Length"])))
        fmt = json.dumps(body.get("response_format", {}))
        role = "verify" if "feedback" in fmt else "interpret"
        ScriptedLLM.answered.append(role)
        answer = CONSISTENT if role == "verify" else MISREADING
        self._send(
            200,
            {
                "id": "x",
                "object": "chat.completion",
                "created": 0,
                "model": "scripted",
                "choices": [
                    {
                        "index": 0,
                        "finish_reason": "stop",
                        "message": {"role": "assistant", "content": json.dumps(answer)},
                    }
                ],
                "usage": {"prompt_tokens": 1, "completion_tokens": 1, "total_tokens": 2},
            },
        )


@pytest.fixture()
def scripted_llm():
    server = ThreadingHTTPServer(("127.0.0.1", 0), ScriptedLLM)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    ScriptedLLM.answered = []
    try:
        yield f"http://127.0.0.1:{server.server_address[1]}/v1"
    finally:
        server.shutdown()
        server.server_close()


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

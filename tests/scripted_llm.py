"""A scripted OpenAI-compatible LLM server on 127.0.0.1 for tests (no model).

It plays a model that misreads every command as "hold as a line" -- schema-valid and
within the limits, so validation alone would execute it -- and, as a verifier, always
answers "consistent". ``ScriptedLLM.answered`` lists the roles of the requests served.
"""

from __future__ import annotations

import json
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from typing import ClassVar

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
    """``GET /v1/models`` and ``POST /v1/chat/completions`` with the scripted answers."""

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
        role = (
            "verify" if "feedback" in json.dumps(body.get("response_format", {})) else "interpret"
        )
        ScriptedLLM.answered.append(role)
        answer = CONSISTENT if role == "verify" else MISREADING
        message = {"role": "assistant", "content": json.dumps(answer)}
        self._send(
            200,
            {
                "id": "x",
                "object": "chat.completion",
                "created": 0,
                "model": "scripted",
                "choices": [{"index": 0, "finish_reason": "stop", "message": message}],
                "usage": {"prompt_tokens": 1, "completion_tokens": 1, "total_tokens": 2},
            },
        )


@contextmanager
def scripted_llm_server() -> Iterator[str]:
    """Serve :class:`ScriptedLLM` on a free port; yields the ``/v1`` base URL."""
    server = ThreadingHTTPServer(("127.0.0.1", 0), ScriptedLLM)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    ScriptedLLM.answered = []
    try:
        yield f"http://127.0.0.1:{server.server_address[1]}/v1"
    finally:
        server.shutdown()
        server.server_close()

"""The console's web server: one page, its static assets and a WebSocket per tab.

Each tab's WebSocket has two tasks: a sender that, at a fixed rate, sends the session's latest
frame and the log rows and command replies after the tab's cursors (never a backlog of
frames: a slow tab just sees fewer), and a receiver that validates each message
(:func:`~uavgent.console.protocol.parse_message`) and hands it to the session, answering a
bad one with ``{"type": "error", "error": ...}``.  The session (live or replay) runs on its
own thread and never waits on a tab.
"""

from __future__ import annotations

import asyncio
import hashlib
import ipaddress
import json
import threading
import webbrowser
from importlib import resources
from typing import Any, Protocol

from uavgent.console.protocol import ProtocolError, parse_message

__all__ = [
    "ConsoleUnavailable",
    "Session",
    "create_app",
    "host_warning",
    "serve",
]

#: rows per ``log`` message (a long log reaches a new tab in pieces)
LOG_CHUNK = 250
#: a tab that joins a live session gets this many of the latest rows (a replay: all)
NEW_TAB_ROWS = 5000
EXTRA_HINT = 'the console needs the "console" extra: pip install "uavgent[console]"'


class ConsoleUnavailable(RuntimeError):
    """The web parts (the ``console`` extra) are not installed."""


class Session(Protocol):
    """A live mission or a replay, as the server sees it."""

    mode: str

    def view(self) -> Any: ...
    def submit(self, msg: Any) -> None: ...
    def start(self) -> None: ...
    def stop(self, timeout: float = 5.0) -> None: ...


def host_warning(host: str) -> str | None:
    """A warning for a ``--host`` other machines can reach (there is no authentication)."""
    if host == "localhost":
        return None
    try:
        if ipaddress.ip_address(host).is_loopback:
            return None
    except ValueError:
        pass
    return (
        f"--host {host}: the console is reachable from other machines and has no "
        "authentication; anyone who can reach it can command the swarm"
    )


def _static_dir():
    return resources.files("uavgent.console") / "static"


def _fastapi():
    try:
        import fastapi
        import fastapi.responses
        import fastapi.staticfiles
    except ImportError as exc:
        raise ConsoleUnavailable(EXTRA_HINT) from exc
    return fastapi


def _page(static) -> str:
    """index.html with a content hash on each asset's URL (a new bundle is never stale)."""
    page = (static / "index.html").read_text(encoding="utf-8")
    for name in ("console.js", "console.css"):
        digest = hashlib.sha256((static / name).read_bytes()).hexdigest()[:12]
        page = page.replace(f"/static/{name}", f"/static/{name}?v={digest}")
    return page


async def _send(ws, message: dict[str, Any]) -> None:
    await ws.send_text(json.dumps(message, allow_nan=False, separators=(",", ":")))


async def _sender(ws, session: Session, period: float) -> None:
    epoch, log_at, reply_at, frame_no = -1, 0, 0, -1
    while True:
        v = session.view()
        if v.epoch != epoch:
            first = max(0, len(v.log) - NEW_TAB_ROWS) if session.mode == "live" else 0
            epoch, log_at, reply_at, frame_no = v.epoch, first, len(v.replies), -1
            await _send(ws, v.hello)
        if reply_at < len(v.replies):
            for r in v.replies[reply_at:]:
                await _send(ws, r)
            reply_at = len(v.replies)
        while log_at < len(v.log):
            rows = v.log[log_at : log_at + LOG_CHUNK]
            await _send(ws, {"type": "log", "entries": rows})
            log_at += len(rows)
        if v.frame is not None and v.frame_no != frame_no:
            frame_no = v.frame_no
            await _send(ws, v.frame)
        await asyncio.sleep(period)


async def _receiver(ws, session: Session) -> None:
    while True:
        msg = await ws.receive()
        if msg["type"] == "websocket.disconnect":
            return
        raw = msg.get("text")
        if raw is None:
            await _send(ws, {"type": "error", "error": "binary messages are not accepted"})
            continue
        try:
            parsed = parse_message(raw)
        except ProtocolError as exc:
            await _send(ws, {"type": "error", "error": str(exc)})
            continue
        session.submit(parsed)


def create_app(session: Session, rate_hz: float = 20.0):
    """The FastAPI app serving ``session``: ``/`` (the page), ``/static/*``, ``/api/state``
    (the latest frame as JSON) and ``/ws``."""
    fastapi = _fastapi()
    from fastapi.responses import HTMLResponse, JSONResponse, Response
    from fastapi.staticfiles import StaticFiles
    from starlette.routing import WebSocketRoute
    from starlette.websockets import WebSocketDisconnect

    app = fastapi.FastAPI(title="uavgent console", docs_url=None, redoc_url=None)
    static = _static_dir()
    page = _page(static)
    app.mount("/static", StaticFiles(directory=str(static)), name="static")

    @app.get("/favicon.ico", include_in_schema=False)
    def favicon() -> Response:
        return Response(status_code=204)

    @app.get("/", response_class=HTMLResponse)
    def index() -> str:
        return page

    @app.get("/api/state")
    def state() -> JSONResponse:
        v = session.view()
        return JSONResponse(
            {"mode": session.mode, "hello": v.hello, "frame": v.frame, "log_rows": len(v.log)}
        )

    @app.get("/api/log")
    def log(since: int = 0) -> JSONResponse:
        v = session.view()
        return JSONResponse({"entries": v.log[max(since, 0) :]})

    async def ws_endpoint(ws) -> None:
        await ws.accept()
        send = asyncio.create_task(_sender(ws, session, 1.0 / rate_hz))
        try:
            await _receiver(ws, session)
        except (WebSocketDisconnect, RuntimeError):
            pass
        finally:
            send.cancel()

    app.router.routes.append(WebSocketRoute("/ws", ws_endpoint))
    return app


def serve(
    session: Session,
    host: str = "127.0.0.1",
    port: int = 8000,
    open_browser: bool = True,
    rate_hz: float = 20.0,
) -> None:
    """Start ``session``, serve it on ``host:port`` until interrupted, then stop it.

    Raises
    ------
    ConsoleUnavailable
        The ``console`` extra is missing.
    """
    app = create_app(session, rate_hz)
    try:
        import uvicorn
    except ImportError as exc:
        raise ConsoleUnavailable(EXTRA_HINT) from exc
    config = uvicorn.Config(app, host=host, port=port, log_level="warning")
    server = uvicorn.Server(config)
    session.start()
    if open_browser:
        shown = "127.0.0.1" if host in ("0.0.0.0", "::") else host
        url = f"http://{shown}:{port}/"
        threading.Timer(1.0, webbrowser.open, args=(url,)).start()
    try:
        server.run()
    finally:
        session.stop()

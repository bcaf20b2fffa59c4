"""What ``uavgent serve`` and ``uavgent replay`` do (the CLI commands only parse options).

Both check everything first (scenario or run directory, host and port, the ``console`` extra)
and raise :class:`ConsoleError` with a one-line reason; then they serve until interrupted.
"""

from __future__ import annotations

import errno
import socket
from collections.abc import Callable
from pathlib import Path

from uavgent.console.live import Backends, LiveConfig, LiveSession
from uavgent.console.protocol import Speed
from uavgent.console.replay import ReplayError, ReplaySession, load_run
from uavgent.console.server import ConsoleUnavailable, host_warning, serve
from uavgent.run.calls import Clock
from uavgent.run.scenario import ScenarioError, load_scenario

__all__ = ["ConsoleError", "address_problem", "serve_live", "serve_replay"]

Say = Callable[[str], None]


class ConsoleError(ValueError):
    """The console cannot start (one line for the operator)."""


def address_problem(host: str, port: int) -> str | None:
    """Why ``host:port`` cannot be served (name unknown, port taken, ...), or None."""
    if not 1 <= port <= 65535:
        return f"--port must be within 1..65535, got {port}"
    try:
        infos = socket.getaddrinfo(host, port, type=socket.SOCK_STREAM)
    except socket.gaierror as exc:
        return f"--host {host}: cannot resolve ({exc.strerror})"
    family, kind, proto, _, addr = infos[0]
    with socket.socket(family, kind, proto) as s:
        s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        try:
            s.bind(addr)
        except OSError as exc:
            if exc.errno == errno.EADDRINUSE:
                return f"--port {port}: already in use on {host} (choose another with --port)"
            return f"--host {host} --port {port}: cannot listen there ({exc.strerror or exc})"
    return None


def _check_address(host: str, port: int, warn: Say) -> None:
    problem = address_problem(host, port)
    if problem is not None:
        raise ConsoleError(problem)
    warning = host_warning(host)
    if warning is not None:
        warn(warning)


def _url(host: str, port: int) -> str:
    shown = "127.0.0.1" if host in ("0.0.0.0", "::") else host
    if ":" in shown:
        shown = f"[{shown}]"
    return f"http://{shown}:{port}/"


def serve_live(
    scenario: str,
    *,
    seed: int | None = None,
    timeline: bool = False,
    host: str = "127.0.0.1",
    port: int = 8000,
    open_browser: bool = True,
    clock: str = "lockstep",
    speed: str = "1",
    paused: bool = False,
    backends: Backends | None = None,
    warn: Say = print,
    say: Say = print,
) -> None:
    """Serve a live mission of ``scenario`` until interrupted (see :mod:`uavgent.console`).

    Raises
    ------
    ConsoleError
        Bad scenario, clock, speed, host or port, or the ``console`` extra is missing.
    """
    try:
        load_scenario(scenario, seed=seed)
        clk = Clock(clock)
    except ScenarioError as exc:
        raise ConsoleError(str(exc)) from exc
    except ValueError:
        raise ConsoleError(f"--clock must be lockstep or realtime, not {clock!r}") from None
    config = LiveConfig(scenario, seed, timeline, speed=_speed(speed), clock=clk, paused=paused)
    _check_address(host, port, warn)
    session = LiveSession(config, backends)
    say(f"uavgent console: {_url(host, port)}  (scenario {scenario}; Ctrl-C stops)")
    _serve(session, host, port, open_browser)


def serve_replay(
    run_dir: str | Path,
    *,
    host: str = "127.0.0.1",
    port: int = 8000,
    open_browser: bool = True,
    speed: str = "1",
    paused: bool = False,
    warn: Say = print,
    say: Say = print,
) -> None:
    """Serve the finished run in ``run_dir`` with a time slider until interrupted.

    Raises
    ------
    ConsoleError
        Not a run directory, bad host or port, or the ``console`` extra is missing.
    """
    try:
        record = load_run(run_dir)
    except ReplayError as exc:
        raise ConsoleError(str(exc)) from exc
    sp = _speed(speed)
    _check_address(host, port, warn)
    session = ReplaySession(record, speed=sp, paused=paused)
    say(f"uavgent console (replay of {record.name}): {_url(host, port)}  (Ctrl-C stops)")
    _serve(session, host, port, open_browser)


def _speed(text: str) -> Speed:
    for s in Speed:
        if str(s.value) == text.strip().lower().lstrip("x×"):
            return s
    raise ConsoleError(f"--speed must be 1, 5, 20 or max, not {text!r}")


def _serve(session, host: str, port: int, open_browser: bool) -> None:
    try:
        serve(session, host=host, port=port, open_browser=open_browser)
    except ConsoleUnavailable as exc:
        raise ConsoleError(str(exc)) from exc

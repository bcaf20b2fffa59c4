"""Operator console without a browser: protocol, frames, the live session, the server, replay.

The browser tests are in ``test_console_browser.py``.
"""

from __future__ import annotations

import json
import re
import socket
import threading
import time
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from uavgent.cli import app
from uavgent.console.app import address_problem
from uavgent.console.frames import Category, category_of, flat, log_entry, summary_of
from uavgent.console.live import LiveConfig, LiveSession
from uavgent.console.protocol import (
    CommandMsg,
    ProtocolError,
    SeekMsg,
    Speed,
    SpeedMsg,
    parse_message,
)
from uavgent.console.replay import ReplayError, ReplaySession, load_run
from uavgent.console.server import host_warning
from uavgent.run.events import Event
from uavgent.run.mission import Mission
from uavgent.run.scenario import load_scenario

WAIT_S = 60.0  # upper bound on waiting for the sim thread (never asserted as a duration)


def wait_for(cond, what: str, timeout: float = WAIT_S):
    """Poll ``cond()`` until it returns something truthy; fail naming ``what``."""
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        got = cond()
        if got:
            return got
        time.sleep(0.02)
    pytest.fail(f"timed out waiting for {what}")


def msg(**data) -> object:
    return parse_message(json.dumps(data))


# -- protocol ----------------------------------------------------------------------------
def test_valid_messages_parse() -> None:
    m = msg(type="command", id="a1", text="Track car 2 in a circle.")
    assert isinstance(m, CommandMsg) and not m.confirm
    assert msg(type="speed", value="max").value is Speed.MAX
    assert msg(type="speed", value=20).value is Speed.X20
    assert isinstance(msg(type="seek", t=3.5), SeekMsg)
    assert msg(type="reset", seed=None).seed is None
    assert Speed.MAX.factor == float("inf") and Speed.X5.factor == 5.0


@pytest.mark.parametrize(
    ("raw", "words"),
    [
        ("{not json", "not JSON"),
        ("[1, 2]", "expected a JSON object, got list"),
        ('{"type": "explode"}', "unknown message type 'explode'"),
        ('{"text": "x"}', "unknown message type None"),
        ('{"type": "speed", "value": 3}', "speed: value"),
        ('{"type": "command", "id": "a", "text": "x", "colour": 1}', "command: colour"),
        ('{"type": "command", "text": "x"}', "command: id"),
        ('{"type": "reset", "seed": -1}', "reset: seed"),
        ('{"type": "seek", "t": NaN}', "seek: t"),
        ('{"type": "graph", "on": "maybe"}', "graph: on"),
        ("x" * 20_000, "message too long"),
    ],
)
def test_bad_messages_are_one_line_errors(raw: str, words: str) -> None:
    with pytest.raises(ProtocolError) as err:
        parse_message(raw)
    assert words in str(err.value)
    assert "\n" not in str(err.value)


# -- frames and log rows -----------------------------------------------------------------
def test_categories_and_summaries() -> None:
    assert category_of("interpretation") is Category.INTERPRETATION
    assert category_of("llm_response") is Category.LLM
    assert category_of("drone_failed") is Category.FAULT
    assert category_of("something_new") is Category.OTHER
    assert summary_of("interpretation", {"readback": "Track car2."}) == "Track car2."
    s = summary_of("check", {"decision": "correct", "finding": "split", "reason": "cars apart"})
    assert s == "correct (split): cars apart"
    s = summary_of("theory_close", {"judged": True, "held": False, "e_minus_m": 2, "bound_m": 1})
    assert "VIOLATED" in s


def test_log_entry_and_flat() -> None:
    ev = Event(1.23456, "check", {"source": "rules", "reason": "ok", "x": np.float64(2.0)})
    row = log_entry(7, ev, latency_s=0.0125)
    assert row["seq"] == 7 and row["t"] == 1.235 and row["category"] == "check"
    assert row["source"] == "rules" and row["latency_ms"] == 12.5
    json.dumps(row, allow_nan=False)
    assert flat(np.array([[1.234, np.nan, 3.0]])) == [1.23, 0.0, 3.0]


# -- the live session --------------------------------------------------------------------
@pytest.fixture
def live():
    s = LiveSession(LiveConfig("police-chase-1", speed=Speed.MAX))
    s.start()
    wait_for(lambda: s.view().frame, "the first frame")
    yield s
    s.stop()


def reply_to(s: LiveSession, msg_id: str) -> dict:
    return wait_for(
        lambda: next((r for r in s.view().replies if r.get("id") == msg_id), None),
        f"the reply to {msg_id}",
    )


def test_command_read_back_and_group_forms_circle(live: LiveSession) -> None:
    live.submit(msg(type="command", id="c1", text="Track car 2 in a circle."))
    r = reply_to(live, "c1")
    assert r["ok"] is True and r["source"] == "rules"
    assert "circle" in r["readback"] and r["intent"]["formation"] == "circle"
    assert r["latency_ms"] >= 0
    rows = live.view().log
    interp = [e for e in rows if e["kind"] == "interpretation"]
    assert interp and interp[0]["source"] == "rules" and interp[0]["latency_ms"] is not None

    def formed():
        m = live.view().frame["metrics"]
        g = m["groups"]
        return g and g[0]["formation"] == "circle" and g[0]["rmse_m"] < 0.5 and m

    m = wait_for(formed, "the circle to form")
    assert m["mode"] == "track" and m["min_separation_m"] > 0
    checks = [e for e in live.view().log if e["kind"] == "check"]
    wait_for(lambda: [e for e in live.view().log if e["kind"] == "check"], "a check")
    checks = [e for e in live.view().log if e["kind"] == "check"]
    assert checks[0]["source"] == "rules" and checks[0]["latency_ms"] is not None


def test_bad_command_error_names_the_words(live: LiveSession) -> None:
    live.submit(msg(type="command", id="bad", text="Track car 9 in a circle."))
    r = reply_to(live, "bad")
    assert r["ok"] is False and "car 9" in r["error"] and r["words"] == ["car 9"]
    assert live.view().frame["metrics"]["mode"] is None  # nothing was applied


def test_pause_holds_sim_time_and_resume_continues(live: LiveSession) -> None:
    live.submit(msg(type="pause"))
    f = wait_for(lambda: (f := live.view().frame)["paused"] and f, "paused frame")
    no = live.view().frame_no
    wait_for(lambda: live.view().frame_no > no + 3, "frames while paused")
    assert live.view().frame["t"] == f["t"]
    live.submit(msg(type="resume"))
    wait_for(lambda: live.view().frame["t"] > f["t"] + 1.0, "sim time after resume")
    kinds = [e["summary"] for e in live.view().log if e["kind"] == "console"]
    assert kinds[:2] == ["paused", "resumed"]


def test_confirm_mode_applies_only_when_confirmed(live: LiveSession) -> None:
    live.submit(msg(type="command", id="p1", text="Follow car 1 in a line.", confirm=True))
    r = reply_to(live, "p1")
    assert r["confirm"] is True and "line" in r["readback"]
    assert live.view().frame["metrics"]["mode"] is None
    live.submit(msg(type="cancel", id="p1"))
    live.submit(msg(type="confirm", id="p1"))  # already cancelled: nothing to confirm
    rs = wait_for(lambda: [x for x in live.view().replies if x["id"] == "p1"][2:], "replies")
    assert rs[0]["error"] == "nothing to confirm"
    live.submit(msg(type="command", id="p2", text="Follow car 1 in a line.", confirm=True))
    reply_to(live, "p2")
    live.submit(msg(type="confirm", id="p2"))
    wait_for(lambda: len([x for x in live.view().replies if x["id"] == "p2"]) == 2, "applied")
    final = [x for x in live.view().replies if x["id"] == "p2"][-1]
    assert final["ok"] is True
    wait_for(lambda: live.view().frame["metrics"]["mode"] == "track", "the intent in force")


def test_reset_with_seed_starts_a_new_epoch(live: LiveSession) -> None:
    epoch = live.view().epoch
    live.submit(msg(type="speed", value=5))
    live.submit(msg(type="reset", seed=3))
    v = wait_for(lambda: (v := live.view()).epoch > epoch and v.frame and v, "the new epoch")
    assert v.hello["seed"] == 3 and v.frame["t"] < 5.0 and v.frame["speed"] == 5


def test_graph_on_demand(live: LiveSession) -> None:
    assert "edges" not in live.view().frame
    live.submit(msg(type="graph", on=True))
    f = wait_for(lambda: (f := live.view().frame).get("edges") is not None and f, "edges")
    e = np.asarray(f["edges"]).reshape(-1, 2)
    assert e.size and e.max() < 24 + 3


def test_step_hook_leaves_the_run_unchanged() -> None:
    """Mission.run with the console's step hook (and an operator command at t = 0) flies
    exactly as a plain run of the same command given by the scenario's timeline."""
    sc = load_scenario("police-chase-1")
    sc = replace(sc, duration=12.0, commands=sc.commands[:1])
    plain = Mission(sc).run()
    hooked = Mission(replace(sc, commands=()))
    s = LiveSession(LiveConfig("police-chase-1", speed=Speed.MAX))
    s.attach(hooked)
    s.submit(CommandMsg(type="command", id="x", text=sc.commands[0].text))
    got = hooked.run()
    np.testing.assert_array_equal(got.drone_positions, plain.drone_positions)
    assert got.metrics["checks"] == plain.metrics["checks"]
    kinds = [e.kind for e in got.events if e.kind in ("check", "correction", "formed")]
    assert kinds == [e.kind for e in plain.events if e.kind in ("check", "correction", "formed")]
    assert s.view().replies[0]["ok"] is True


def test_sim_does_not_wait_for_readers() -> None:
    """Nobody reads: the sim still advances (it publishes into a slot, never a queue)."""
    s = LiveSession(LiveConfig("police-chase-1", speed=Speed.MAX))
    s.start()
    try:
        wait_for(lambda: (f := s.view().frame) and f["t"] > 20.0, "sim time without readers")
    finally:
        s.stop()


# -- the server --------------------------------------------------------------------------
def free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


@pytest.fixture
def server(live: LiveSession):
    import uvicorn

    from uavgent.console.server import create_app

    port = free_port()
    srv = uvicorn.Server(uvicorn.Config(create_app(live), "127.0.0.1", port, log_level="error"))
    th = threading.Thread(target=srv.run, daemon=True)
    th.start()
    wait_for(lambda: srv.started, "the server")
    yield f"127.0.0.1:{port}"
    srv.should_exit = True
    th.join(10)


def recv_until(ws, kind: str, pred=lambda m: True) -> dict:
    end = time.monotonic() + WAIT_S
    while time.monotonic() < end:
        m = json.loads(ws.recv(timeout=WAIT_S))
        if m["type"] == kind and pred(m):
            return m
    pytest.fail(f"no {kind} message")


def test_websocket_bad_input_gets_errors_and_the_server_lives(server: str) -> None:
    from urllib.request import urlopen

    from websockets.sync.client import connect

    page = urlopen(f"http://{server}/").read().decode()
    assert 'data-testid="view"' in page and "/static/console.js" in page
    js = urlopen(f"http://{server}/static/console.js").read()
    assert len(js) > 100_000  # the vendored three.js bundle
    with connect(f"ws://{server}/ws") as ws:
        assert recv_until(ws, "hello")["scenario"] == "police-chase-1"
        recv_until(ws, "frame")
        for bad, words in [
            ("{oops", "not JSON"),
            ('{"type": "launch-missiles"}', "unknown message type"),
            ('{"type": "speed", "value": 2}', "speed: value"),
        ]:
            ws.send(bad)
            assert words in recv_until(ws, "error")["error"]
        ws.send(b"\x00\x01")
        assert "binary" in recv_until(ws, "error")["error"]
        ws.send(json.dumps({"type": "command", "id": "w1", "text": "Track car 2 in a V."}))
        r = recv_until(ws, "result", lambda m: m["id"] == "w1")
        assert r["ok"] and "V" in r["readback"]
        rows = recv_until(
            ws, "log", lambda m: any(e["kind"] == "interpretation" for e in m["entries"])
        )
        assert rows["entries"]
    state = json.loads(urlopen(f"http://{server}/api/state").read())
    assert state["mode"] == "live" and state["frame"]["metrics"]["mode"] == "track"


def test_closed_and_stalled_tabs_change_nothing(server: str, live: LiveSession) -> None:
    from websockets.sync.client import connect

    for _ in range(3):  # tabs that connect and vanish
        with connect(f"ws://{server}/ws"):
            pass
    host, port = server.split(":")
    stalled = socket.socket()  # a tab that upgrades and then never reads a byte
    stalled.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)
    stalled.connect((host, int(port)))
    stalled.sendall(
        b"GET /ws HTTP/1.1\r\nHost: x\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
        b"Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n\r\n"
    )
    try:
        t = live.view().frame["t"]
        wait_for(lambda: live.view().frame["t"] > t + 10.0, "sim time with a stalled tab")
    finally:
        stalled.close()


# -- host, port and CLI ------------------------------------------------------------------
def test_host_warning_for_non_local_hosts() -> None:
    assert host_warning("127.0.0.1") is None and host_warning("::1") is None
    assert host_warning("localhost") is None
    assert "no authentication" in host_warning("0.0.0.0")
    assert "no authentication" in host_warning("192.168.1.5")


def test_address_problems() -> None:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        sock.listen()
        port = sock.getsockname()[1]
        assert "already in use" in address_problem("127.0.0.1", port)
    assert "1..65535" in address_problem("127.0.0.1", 0)
    assert address_problem("127.0.0.1", free_port()) is None


@pytest.mark.parametrize(
    ("args", "words"),
    [
        (["serve", "no-such-scenario", "--no-browser"], "no-such-scenario"),
        (["serve", "--port", "70000", "--no-browser"], "--port"),
        (["serve", "--speed", "3", "--no-browser"], "--speed"),
        (["serve", "--clock", "sometimes", "--no-browser"], "--clock"),
        (["serve", "--llm", "magic", "--no-browser"], "--llm"),
        (["replay", "/no/such/run", "--no-browser"], "not a directory"),
    ],
)
def test_cli_errors_are_one_line(args: list[str], words: str) -> None:
    res = CliRunner().invoke(app, args)
    assert res.exit_code == 2, res.output
    assert words in res.output and "Traceback" not in res.output


# -- replay ------------------------------------------------------------------------------
def short_run(tmp: Path) -> Path:
    """A 12 s police-chase-1 run written by ``uavgent run`` (the grid command only)."""
    src = load_scenario("police-chase-1")
    text = Path(__file__).parents[1].joinpath("uavgent/scenarios/police-chase-1.toml").read_text()
    text = text.replace("duration = 100.0", "duration = 12.0").split("[[commands]]")
    toml = tmp / "short.toml"
    toml.write_text(text[0] + "[[commands]]" + text[1])
    out = tmp / "run"
    res = CliRunner().invoke(app, ["run", str(toml), "--out", str(out), "--no-snapshots"])
    assert res.exit_code == 0, res.output
    assert src.n_drones == 24
    return out


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory) -> Path:
    return short_run(tmp_path_factory.mktemp("replay"))


def test_replay_frames_seek_and_counts(run_dir: Path) -> None:
    rec = load_run(run_dir)
    assert rec.drones.shape[1:] == (24, 3) and rec.names == ("car1", "car2", "car3")
    s = ReplaySession(rec, paused=True)
    v = s.view()
    assert v.hello["mode"] == "replay" and v.hello["duration_s"] == pytest.approx(12.0)
    assert len(v.hello["target_trajectory"]["positions"]) == 3
    assert any(e["kind"] == "interpretation" for e in v.log)
    f0, f10 = s.frame_at(0.0), s.frame_at(10.0)
    k = int(np.searchsorted(rec.times, 10.0 + 1e-9) - 1)
    assert f10["drones"] == flat(rec.drones[k]) and f10["t"] == pytest.approx(10.0)
    assert f0["metrics"]["checks"] == 0 and f10["metrics"]["checks"] >= 1
    assert f10["metrics"]["mode"] == "track"
    if rec.refs is not None:  # runs record each drone's reference
        assert f10["refs"] == flat(rec.refs[k])
    s.start()
    try:
        s.submit(SeekMsg(type="seek", t=11.0))
        wait_for(lambda: s.view().frame["t"] == pytest.approx(11.0), "the seek")
        s.submit(SpeedMsg(type="speed", value=Speed.MAX))
        s.submit(msg(type="resume"))
        wait_for(lambda: s.view().frame["ended"], "the end of the replay")
        s.submit(msg(type="command", id="r1", text="Track car 1."))
        wait_for(lambda: s.view().replies, "a reply")
        assert "no commands" in s.view().replies[0]["error"]
    finally:
        s.stop()


def test_replay_of_a_broken_directory(tmp_path: Path) -> None:
    with pytest.raises(ReplayError, match=re.escape("no trajectory.npz")):
        load_run(tmp_path)
    np.savez(tmp_path / "trajectory.npz", times=np.zeros(3))
    with pytest.raises(ReplayError, match="missing arrays"):
        load_run(tmp_path)
    z = np.zeros((2, 4, 3))
    np.savez(
        tmp_path / "trajectory.npz",
        times=np.arange(2.0),
        drone_positions=z,
        target_positions=z[:, :1],
        labels=np.zeros((2, 4)),
    )
    with pytest.raises(ReplayError, match=re.escape("events.jsonl: missing")):
        load_run(tmp_path)
    (tmp_path / "events.jsonl").write_text('{"t": 0, "kind": "start"}\nnot json\n')
    with pytest.raises(ReplayError, match=re.escape("events.jsonl:2: not JSON")):
        load_run(tmp_path)


# -- with an LLM (a scripted OpenAI-compatible server) -----------------------------------
@pytest.mark.parametrize("clock", ["lockstep", "realtime"])
def test_llm_backends_in_the_console(clock: str) -> None:
    from scripted_llm import scripted_llm_server

    from uavgent.cli import _llm_backends
    from uavgent.run.calls import Clock

    with scripted_llm_server() as url:

        def backends(sc, sink):
            return _llm_backends("openai", url, None, 10.0, sc.supervisor, sink, False)

        s = LiveSession(LiveConfig("police-chase-1", speed=Speed.X5, clock=Clock(clock)), backends)
        s.start()
        try:
            wait_for(lambda: s.view().frame, "the first frame")
            assert s.view().hello["interpreter"] != "rules"
            s.submit(msg(type="command", id="l1", text="Track car 2 in a circle."))
            r = reply_to(s, "l1")
            if clock == "realtime":
                assert r["pending"] is True  # the answer arrives in the log, sim time later
            else:
                assert r["ok"] is True and r["source"] == "rules"  # the misreading overruled

            def interpreted():
                rows = s.view().log
                return [e for e in rows if e["kind"] == "interpretation"] and rows

            rows = wait_for(interpreted, "the interpretation")
            kinds = {e["kind"] for e in rows}
            assert "interpretation_conflict" in kinds
            got = next(e for e in rows if e["kind"] == "interpretation")
            assert got["latency_ms"] is not None and got["source"] == "rules"
            if clock == "realtime":
                assert {"llm_request", "llm_response"} <= kinds
        finally:
            s.stop()


def test_serve_warns_for_a_non_local_host(monkeypatch) -> None:
    import uavgent.console.app as console_app

    served = []
    monkeypatch.setattr(console_app, "_serve", lambda s, h, p, o: served.append((s.mode, h, p, o)))
    port = free_port()
    res = CliRunner().invoke(app, ["serve", "--host", "0.0.0.0", "--port", str(port)])
    assert res.exit_code == 0, res.output
    assert "no authentication" in res.output
    assert served == [("live", "0.0.0.0", port, True)]
    served.clear()
    res = CliRunner().invoke(app, ["serve", "--port", str(port), "--no-browser"])
    assert "warning" not in res.output and served == [("live", "127.0.0.1", port, False)]


def test_a_failure_inside_the_mission_is_shown_and_reset_recovers(live: LiveSession) -> None:
    epoch = live.view().epoch
    mission = live._mission

    def broken(*args):
        raise RuntimeError("sensor bus on fire")

    mission.supervisor.between_checks = broken  # the next pass fails inside Mission.run
    f = wait_for(lambda: (f := live.view().frame)["ended"] and f, "the failure")
    rows = [e["summary"] for e in live.view().log if e["kind"] == "console"]
    assert any("RuntimeError: sensor bus on fire" in r for r in rows)
    live.submit(msg(type="command", id="x", text="Track car 1."))
    assert "sensor bus on fire" in reply_to(live, "x")["error"]
    live.submit(msg(type="reset", seed=None))
    wait_for(
        lambda: (v := live.view()).epoch > epoch and v.frame and not v.frame["ended"], "a reset"
    )
    assert f["t"] >= 0

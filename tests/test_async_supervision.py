"""Asynchronous supervision: slow interpreters/verifiers never block the inner loop."""

from __future__ import annotations

import time
from dataclasses import replace

import numpy as np
import pytest

from uavgent.backend import Backend
from uavgent.middle.verifier import RuleVerifier
from uavgent.outer.interpreter import RuleInterpreter
from uavgent.run.mission import Mission
from uavgent.run.scenario import load_scenario


class SlowInterpreter:
    """A real interpreter that takes ``delay`` seconds of wall time (like a remote LLM)."""

    name = "slow"
    backend = Backend.CUSTOM

    def __init__(self, delay: float) -> None:
        self.delay = delay
        self.inner = RuleInterpreter()

    def interpret(self, text, context, current=None):
        time.sleep(self.delay)
        return self.inner.interpret(text, context, current)


class BrokenVerifier:
    """A verifier whose every call fails (a server that died)."""

    name = "broken"
    backend = Backend.CUSTOM

    def verify(self, intent, plan, obs, clusters):
        raise ConnectionError("server went away")


def short(name="sar-1", duration=12.0):
    return replace(load_scenario(name), duration=duration)


def applied_at(result):
    return [e.t for e in result.events.of_kind("interpretation")]


def test_lockstep_applies_immediately():
    r = Mission(short(), interpreter=SlowInterpreter(0.05)).run()
    assert applied_at(r) == [0.0]
    assert r.metrics["supervision"]["calls"]["interpret"]["latency_p50_s"] >= 0.05


def test_realtime_latency_model_delays_application_and_swarm_keeps_flying():
    sc = short()
    r = Mission(sc, interpreter=SlowInterpreter(0.0), clock="realtime", latency=2.0).run()
    assert applied_at(r) == [pytest.approx(2.0)]
    resp = r.events.of_kind("llm_response")[0]
    assert resp.data["sim_delay_s"] == pytest.approx(2.0)
    # while the call was out, the drones held their last references (the start pad)
    k = np.searchsorted(r.times, 1.9)
    assert np.abs(r.drone_positions[k] - sc.drone_start).max() < 1.0  # only wind drift
    assert r.metrics["search"]["waypoint_reassignments"] >= 0
    assert r.metrics["supervision"]["clock"] == "realtime"


def test_realtime_measured_latency_sim_never_runs_ahead():
    r = Mission(short(), interpreter=SlowInterpreter(0.3), clock="realtime").run()
    (t_applied,) = applied_at(r)
    lat = r.events.of_kind("llm_response")[0].data["latency_s"]
    assert lat >= 0.3 and t_applied >= lat - 1e-9
    assert t_applied < lat + 0.1  # applied as soon as it was due


def test_realtime_rejected_command_after_latency():
    sc = replace(
        short(), commands=(*short().commands, type(short().commands[0])(3.0, "form a hexagon"))
    )
    r = Mission(sc, interpreter=SlowInterpreter(0.0), clock="realtime", latency=1.0).run()
    rej = r.events.of_kind("command_rejected")
    assert len(rej) == 1 and rej[0].t == pytest.approx(4.0)


def test_failing_verifier_falls_back_to_numeric_check():
    sc = short("police-chase-1", duration=40.0)
    r = Mission(sc, verifier=BrokenVerifier()).run()
    errs = r.events.of_kind("verifier_error")
    assert errs and "server went away" in errs[0].data["error"]
    checks = r.events.of_kind("check")
    assert checks and all(c.data["source"] == "rules" for c in checks)
    assert r.metrics["corrections"] >= 1  # the split was still corrected


def test_realtime_verifier_failure_and_skips():
    sc = short("police-chase-1", duration=40.0)
    r = Mission(sc, verifier=BrokenVerifier(), clock="realtime", latency=7.0).run()
    assert r.metrics["supervision"]["skipped_checks"] >= 1  # a check every 5 s, calls take 7
    assert r.events.of_kind("llm_response")
    assert all(c.data["source"] == "rules" for c in r.events.of_kind("check"))


def test_bad_clock_is_rejected():
    with pytest.raises(ValueError, match="clock"):
        Mission(short(), clock="warp")
    with pytest.raises(ValueError, match="latency"):
        Mission(short(), clock="realtime", latency=-1.0)
    assert RuleVerifier  # the default verifier stays importable for users


def test_numeric_fallback_keeps_its_history_across_checks():
    """A failing verifier falls back to ONE numeric verifier for the whole run, so the
    "not converging" check (which compares with the previous check) can fire."""
    sc = short("police-chase-1", duration=30.0)
    m = Mission(sc, verifier=BrokenVerifier())
    first = m._rule_verifier
    m.run()
    assert m._rule_verifier is first and first._last_rmse  # errors of earlier checks kept

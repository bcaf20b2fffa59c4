"""The checking period chosen from the bound (issue 11): ``check_period = "auto"``."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from typer.testing import CliRunner

from uavgent import theory as th
from uavgent.cli import app
from uavgent.middle.search import SearchConfig
from uavgent.middle.supervisor import CheckPeriodSource, Supervisor, SupervisorConfig
from uavgent.run.events import EventLog
from uavgent.run.mission import Mission
from uavgent.run.scenario import (
    ScenarioError,
    load_scenario,
    parse_scenario,
    with_check_period,
)
from uavgent.theory.monitor import IntervalPrediction


def _supervisor(**config) -> tuple[Supervisor, EventLog]:
    from uavgent.intent import Intent

    events = EventLog()
    sup = Supervisor(
        SupervisorConfig(**config),
        SearchConfig(),
        ("car",),
        np.zeros((4, 3)),
        lambda s, r: None,
        10.0,
        events,
        np.random.default_rng(0),
    )
    sup.intent = Intent(mode="stationary", spacing=2.0)
    return sup, events


def _prediction(e_plus: float, w_bar: float = 1.0) -> IntervalPrediction:
    return IntervalPrediction(0.5, 4.0, e_plus, w_bar, 1.0, 9)


def test_discrete_period_matches_the_continuous_one_as_h_shrinks():
    cont = th.max_checking_period(1.0, 0.1, 0.5, 1.0, 0.2)
    for h in (0.1, 0.01, 0.001):
        disc = th.discrete_max_checking_period(1.0, 0.1, 0.5, 2.0, 1.0, 0.2, h)
        assert disc <= cont + 1e-12 and cont - disc <= 3 * h  # Euler forces harder: shorter
        # the period is the last whole step whose discrete bound still meets the tolerance
        n = round(disc / h)
        bound = th.DiscreteBound().then(np.full(n, h), 0.5, 2.0).bound(0.2, 1.0, 0.5, 2.0)
        over = th.DiscreteBound().then(np.full(n + 1, h), 0.5, 2.0).bound(0.2, 1.0, 0.5, 2.0)
        assert bound + 0.1 <= 1.0 + 1e-9 < over + 0.1
    assert th.discrete_max_checking_period(5.0, 0.1, 0.5, 2.0, 1.0, 0.2, 0.1) == math.inf
    with pytest.raises(ValueError, match="infeasible"):
        th.discrete_max_checking_period(1.0, 0.1, 0.5, 2.0, 1.0, 2.0, 0.1)
    # an unstable step (k h λ_max > 2): counted, short
    short = th.discrete_max_checking_period(1.0, 0.0, 0.5, 50.0, 0.1, 0.01, 0.1)
    assert 0.1 <= short < 1.0


def test_fixed_schedule_is_the_check_period():
    sup, events = _supervisor(check_period=4.0)
    s = sup.schedule_check(10.0, _prediction(0.1), 1.0, 0.05)
    assert s.period == 4.0 and s.source is CheckPeriodSource.FIXED
    assert sup.check_period_summary() == {
        "source": "fixed",
        "min_s": 4.0,
        "max_s": 4.0,
        "mean_s": 4.0,
        "infeasible": 0,
        "clamp_s": None,
    }
    assert not events.of_kind("check_period")


def test_theory_schedule_clamps_and_logs_its_inputs():
    sup, events = _supervisor(period_source="theory", min_check_period=1.0, max_check_period=8.0)
    dz, ez = sup.grounding_tolerances(9)
    assert (dz, ez) == pytest.approx((1.0 * 2 * 3, 0.35 * 2 * 3))  # s · tol · sqrt(m)
    # a small error and a large input: a finite period inside the clamp
    w = 0.5 * (dz - ez) * 1.5  # steady level w̄/(kλ) above δ - ε
    s = sup.schedule_check(0.0, _prediction(0.5, w), 1.0, 0.05)
    raw = th.discrete_max_checking_period(dz, ez, 0.5, 4.0, w, 0.5, 0.05)
    assert s.feasible and s.raw == raw and s.period == pytest.approx(min(max(raw, 1.0), 8.0))
    ev = events.of_kind("check_period")[-1].data
    assert ev["period_s"] == round(s.period, 4) and ev["delta_z_m"] == round(dz, 4)
    assert {"lambda_k", "lambda_max", "e_plus_m", "w_bar", "eps_z_m", "gain", "step_s"} <= set(ev)
    # steady state within the tolerance: any period works, clamped to the maximum
    s = sup.schedule_check(5.0, _prediction(0.5, 0.01), 1.0, 0.05)
    assert s.raw == math.inf and s.period == 8.0
    # error already beyond the tolerance: infeasible, an event, the minimum period
    s = sup.schedule_check(9.0, _prediction(100.0), 1.0, 0.05)
    assert s.feasible is False and s.period == 1.0
    bad = events.of_kind("check_period_infeasible")
    assert len(bad) == 1 and "infeasible" in bad[0].data["reason"]
    # no edges: the configured period, clamped
    s = sup.schedule_check(10.0, None, 1.0, 0.05)
    assert s.period == 5.0 and s.feasible is None
    summ = sup.check_period_summary()
    assert summ["source"] == "theory" and summ["min_s"] == 1.0 and summ["max_s"] == 8.0
    assert summ["infeasible"] == 1 and summ["clamp_s"] == [1.0, 8.0]


def test_config_validation():
    with pytest.raises(ValueError, match="min_check_period"):
        SupervisorConfig(min_check_period=5.0, max_check_period=2.0)
    with pytest.raises(ValueError):
        SupervisorConfig(period_source="sometimes")


BASE = {
    "name": "auto",
    "duration": 30.0,
    "drones": {"count": 6, "centre": [0.0, 0.0, 10.0], "spread": 6.0},
    "inner": {"radius": 12.0, "dt": 0.05, "max_speed": 8.0},
    "supervisor": {"check_period": "auto", "min_check_period": 1.0, "max_check_period": 6.0},
    "disturbance": {"wind": [0.2, 0.0, 0.0], "gust": 0.1},
    "targets": [{"name": "car1", "waypoints": [[0.0, 0.0, 0.0], [100.0, 0.0, 0.0]], "speed": 1.0}],
    "commands": [{"t": 0.0, "text": "Follow car1 in a circle."}],
}


def test_scenario_key_and_errors():
    sc = parse_scenario(BASE, "auto")
    assert sc.supervisor.period_source is CheckPeriodSource.THEORY
    assert sc.supervisor.check_period == 5.0  # the fallback period
    for bad, where in (
        ({"check_period": "sometimes"}, "supervisor.check_period"),
        ({"check_period": -1.0}, "supervisor.check_period"),
        ({"check_period": "auto", "min_check_period": 7.0}, "min_check_period"),
        ({"check_period": "auto", "min_check_period": 0.01}, "inner.dt"),
    ):
        data = json.loads(json.dumps(BASE))
        data["supervisor"].update(bad)
        with pytest.raises(ScenarioError, match=where.replace(".", r"\.")) as info:
            parse_scenario(data, "auto")
        assert "\n" not in str(info.value)


def test_mission_checks_at_the_chosen_periods():
    r = Mission(parse_scenario(BASE, "auto")).run()
    checks = [e.t for e in r.events.of_kind("check_period")]
    chosen = [e.data["period_s"] for e in r.events.of_kind("check_period")]
    assert len(checks) >= 4
    gaps = np.diff(checks)
    assert np.allclose(gaps, chosen[:-1], atol=0.05 + 1e-9)  # the next check is Δt later
    cp = r.metrics["supervision"]["check_period"]
    assert cp["source"] == "theory" and 1.0 <= cp["min_s"] <= cp["mean_s"] <= cp["max_s"] <= 6.0
    assert r.metrics["theory"]["bound_violations"] == 0


def test_with_check_period_and_the_cli(tmp_path):
    sc = load_scenario("police-chase-3")
    assert with_check_period(sc, "auto").supervisor.period_source is CheckPeriodSource.THEORY
    fixed = with_check_period(sc, "2.5").supervisor
    assert fixed.period_source is CheckPeriodSource.FIXED and fixed.check_period == 2.5
    for bad in ("soon", "0", "nan", "1e9"):
        with pytest.raises(ScenarioError, match="--check-period"):
            with_check_period(sc, bad)
    res = CliRunner().invoke(
        app, ["run", "police-chase-3", "--check-period", "soon", "--out", str(tmp_path / "x")]
    )
    assert res.exit_code == 2 and "--check-period" in res.output
    assert "Traceback" not in res.output


def test_theory_plot(tmp_path):
    from uavgent.run.plotting import save_theory_plot

    r = Mission(parse_scenario(BASE, "auto"))
    r.run()
    periods = [(c.t, c.period) for c in r.supervisor.schedules]
    path = save_theory_plot(tmp_path / "theory.png", r.monitor.history, periods, "auto")
    assert path.stat().st_size > 5_000 and path.read_bytes()[:4] == b"\x89PNG"
    empty = save_theory_plot(tmp_path / "empty.png", [], [], "")
    assert empty.exists()

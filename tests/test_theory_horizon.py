"""The horizon-wide bound computed live from the run's own verification (issue 11)."""

from __future__ import annotations

import pytest

from uavgent import theory as th
from uavgent.run.mission import Mission
from uavgent.run.scenario import load_scenario
from uavgent.theory.horizon import BetaPrior, HorizonEstimator


def test_rates_from_counts_with_the_prior():
    h = HorizonEstimator(BetaPrior(1.0, 4.0))
    # C flagged (false alarm), C, W flagged (repaired), W missed, W (still wrong) flagged, C
    for wrong, flagged in [(0, 1), (0, 0), (1, 1), (1, 0), (1, 1), (0, 0)]:
        h.record(bool(wrong), bool(flagged), gap=3.0 if wrong and flagged else 0.0)
    r = h.rates()
    assert (r["correct_states"], r["wrong_states"]) == (3, 3)
    assert r["false_alarm_rate"] == pytest.approx((1 + 1) / (3 + 5))
    assert r["miss_rate"] == pytest.approx((1 + 1) / (3 + 5))
    assert r["b"] == pytest.approx(1 - r["miss_rate"])
    # transitions from a correct state after the verifier acted: 0->0 (C, C), 1->W? states
    # after acting: [C, C, C(repaired), W(missed), C(repaired), C]; from C: next W at 2, 4
    assert r["a"] == pytest.approx((2 + 1) / (4 + 5))
    assert h.wrong_gaps == [3.0, 3.0]


def test_report_is_the_papers_bound_of_the_measured_constants():
    h = HorizonEstimator()
    for wrong, flagged in [(0, 0)] * 8 + [(1, 1)] + [(0, 0)] * 3:
        h.record(bool(wrong), bool(flagged), gap=4.0 if wrong else 0.0)
    rep = h.report(
        lam=0.5,
        w_bar=1.0,
        j_bar=4.0,
        delta_t=5.0,
        eta0=2.0,
        eps_c=0.7,
        eps_w=None,
        gain=1.0,
        judged=10,
        intervals=12,
    )
    r = h.rates()
    hb = th.horizon_bound(12, 5.0, 0.5, 1.0, 4.0, 0.7, 4.0, 0.0, r["a"], r["b"], 2.0)
    assert rep["bound_m"] == pytest.approx(hb.total, abs=1e-5)
    assert rep["inputs"]["eps_w_m"] == 4.0 and rep["assumption_b2"].startswith("constant graph")
    assert rep["long_run_m"] >= rep["tracking_m"]
    empty = HorizonEstimator().report(
        lam=None,
        w_bar=0,
        j_bar=0,
        delta_t=5,
        eta0=0,
        eps_c=0,
        eps_w=None,
        gain=1,
        judged=0,
        intervals=0,
    )
    assert empty["bound_m"] is None and "reason" in empty
    with pytest.raises(ValueError):
        BetaPrior(0.0, 1.0)


def test_metrics_carry_the_horizon_bound():
    m = Mission(load_scenario("police-chase-3")).run().metrics
    hz = m["theory"]["horizon"]
    assert hz["rates"]["checks"] >= 10
    assert hz["bound_m"] is not None and hz["bound_m"] > 0
    assert hz["tracking_m"] + hz["specification_m"] + hz["transient_m"] == pytest.approx(
        hz["bound_m"], abs=1e-4
    )
    assert m["supervision"]["check_period"]["source"] == "theory"

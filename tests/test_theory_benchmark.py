"""A slice of ``benchmarks/theory.py``: the monitor's bound holds at every step of seeded
closed-loop runs (both integrators, every disturbance kind), and the benchmark's CLI works."""

from __future__ import annotations

import importlib.util
import json
import sys
from pathlib import Path

import pytest

PATH = Path(__file__).resolve().parents[1] / "benchmarks" / "theory.py"


@pytest.fixture(scope="module")
def bench():
    spec = importlib.util.spec_from_file_location("theory_benchmark", PATH)
    mod = importlib.util.module_from_spec(spec)
    sys.modules["theory_benchmark"] = mod
    spec.loader.exec_module(mod)
    return mod


def test_bound_holds_at_every_step_of_a_slice(bench):
    results = [bench.run_one(seed, steps=25) for seed in range(40)]
    s = bench.summarise(results)
    assert s["violations"] == 0, [r for r in results if r.violations]
    assert s["runs_judged"] >= 30 and s["steps_judged"] >= 500
    kinds = {(r.integrator, r.disturbance) for r in results if r.judged_steps}
    assert {k[0] for k in kinds} == {"substep", "zoh"}
    assert {k[1] for k in kinds} == set(bench.DISTURBANCES)
    assert 0.0 < s["median_ratio"] < s["worst_ratio"] <= 1.0
    # the per-mode option is a valid bound too, and tighter
    assert s["per_mode"]["violations"] == 0
    assert s["per_mode"]["median_ratio"] > s["median_ratio"]


def test_cli_json(bench, capsys):
    assert bench.main(["--runs", "3", "--steps", "5", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["summary"]["runs"] == 3 and len(out["runs"]) == 3
    with pytest.raises(SystemExit):
        bench.main(["--runs", "0"])

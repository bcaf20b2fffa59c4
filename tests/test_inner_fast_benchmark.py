"""A slice of ``benchmarks/inner_loop.py``: the formation-flight case flies formed (few Verlet
rebuilds, drones at their slots), its fast and dense laws agree, and the CLI reports both
cases.  No timing is asserted."""

from __future__ import annotations

import importlib.util
import json
import sys
from pathlib import Path

import numpy as np
import pytest

PATH = Path(__file__).resolve().parents[1] / "benchmarks" / "inner_loop.py"


@pytest.fixture(scope="module")
def bench():
    spec = importlib.util.spec_from_file_location("inner_loop_benchmark", PATH)
    mod = importlib.util.module_from_spec(spec)
    sys.modules["inner_loop_benchmark"] = mod
    spec.loader.exec_module(mod)
    return mod


def test_formation_case_stays_formed_with_few_rebuilds(bench):
    n = 400
    step = bench.make_formation_stepper(n, 0)
    _, offsets, script = bench.formation_state(n, 0)
    for _ in range(150):
        step()
    t = 150 * bench.DT
    slots = script.positions(t)[0] + offsets
    err = np.linalg.norm(step.positions() - slots, axis=1)
    assert err.max() < 3 * bench.FORMATION_JITTER * np.sqrt(3)  # formed: near the slots
    assert np.linalg.norm(script.positions(t)[0] - script.positions(0.0)[0]) > 3.0  # it flew
    assert 1 <= step.rebuilds() <= 3  # rigid motion does not rebuild the list


def test_formation_fast_and_dense_laws_fly_the_same_trajectory(bench):
    fast = bench.make_fast_formation_stepper(300, 1)
    dense = bench.make_fast_formation_stepper(300, 1, dense=True)
    for _ in range(40):
        fast()
        dense()
    np.testing.assert_allclose(fast.positions(), dense.positions(), rtol=0, atol=1e-9)


def test_cli_reports_both_cases(bench, capsys):
    argv = ["--sizes", "150", "--min-time", "0.01", "--min-steps", "3", "--repeat", "1"]
    assert bench.main([*argv, "--warmup", "1", "--json"]) == 0
    (row,) = json.loads(capsys.readouterr().out)
    for case in ("", "formation_"):
        assert row[f"{case}steps_per_s"] > 0
        assert 0.0 <= row[f"{case}rebuild_fraction"] <= 1.0
        assert row[f"{case}ms_per_step"] > 0
    assert row["formation_rebuild_fraction"] < row["rebuild_fraction"]

"""Monte-Carlo sweeps (issue 10.2): parameters checked by the scenario schema, aggregation,
failed runs as rows, and small sweeps on real local clusters of 2 workers (Dask, Ray)."""

from __future__ import annotations

import csv
import json
import math
import os

import numpy as np
import pytest
from scipy import stats
from typer.testing import CliRunner

from uavgent.cli import app
from uavgent.run.sweep import (
    HEADLINE,
    Engine,
    RunTask,
    SweepError,
    SweepSpec,
    Variation,
    execute,
    headline,
    parse_param,
    run_sweep,
    run_task,
)
from uavgent.run.sweep_report import describe, summarise

SHORT = "duration=6.0"  # a sar-1 run of 6 s (one check): the sweep machinery, not the search


# -------------------------------------------------------------------------- parameters
def test_parse_param_values_are_toml_literals():
    assert parse_param("search.strategy=coverage,random") == (
        "search.strategy",
        ("coverage", "random"),
    )
    key, values = parse_param("inner.gain=0.5, 1 ,2.0")
    assert key == "inner.gain" and values == (0.5, 1, 2.0)
    assert [type(v) for v in values] == [float, int, float]
    assert parse_param("inner.feedforward=true,false") == ("inner.feedforward", (True, False))
    assert parse_param("drones.centre=[0, 0, 1],[5,5,1]")[1] == ([0, 0, 1], [5, 5, 1])
    assert parse_param('targets.0.name="a,b",c')[1] == ("a,b", "c")


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("search.strategy", "expected key=value"),
        ("=1,2", "expected key=value"),
        ("seed=1,2", "use --seeds"),
        ("inner.gain=1,,2", "empty value"),
        ("inner.gain=1,1", "repeated"),
    ],
)
def test_parse_param_errors(text, message):
    with pytest.raises(SweepError, match=message):
        parse_param(text)


@pytest.mark.parametrize(
    ("param", "message"),
    [
        ("search.strateg=coverage", r"search\.strateg: unknown key; did you mean 'strategy'"),
        ("search.strategy=coverage,sideways", r"search\.strategy='sideways'.*must be one of"),
        ("inner.gain=fast", r"inner\.gain='fast'"),
        ("duration=-5", r"--param duration=-5: .*duration"),
        ("targets.3.speed=1", "no entry 3"),
        ("duration.x=1", "duration is a value, not a table"),
    ],
)
def test_bad_keys_and_values_are_one_line_errors(param, message):
    with pytest.raises(SweepError, match=message) as err:
        SweepSpec.build("sar-1", 2, [param])
    assert "\n" not in str(err.value)


def test_spec_errors():
    with pytest.raises(SweepError, match="--seeds must be >= 1"):
        SweepSpec.build("sar-1", 0)
    with pytest.raises(SweepError, match="no scenario 'sar-9'"):
        SweepSpec.build("sar-9", 2)
    with pytest.raises(SweepError, match="given twice"):
        SweepSpec.build("sar-1", 2, ["inner.gain=1", "inner.gain=2"])
    with pytest.raises(SweepError, match="--vary must be one of"):
        SweepSpec.build("sar-1", 2, [], "wind")
    with pytest.raises(SweepError, match="names no region"):
        SweepSpec.build("police-chase-1", 2, [], Variation.TARGETS_IN_REGION)
    with pytest.raises(SweepError, match="--engine must be one of"):
        execute([], "spark")
    with pytest.raises(SweepError, match="--address needs"):
        execute([], Engine.LOCAL, address="tcp://x:1")


def test_every_combination_times_every_seed():
    spec = SweepSpec.build(
        "sar-1", 3, ["search.strategy=coverage,random", "inner.gain=0.5,1.0", SHORT], first_seed=5
    )
    tasks = spec.tasks()
    assert len(tasks) == 2 * 2 * 1 * 3
    assert len({t.run_id for t in tasks}) == len(tasks)
    combos = {t.params for t in tasks}
    assert len(combos) == 4
    assert {t.seed for t in tasks} == {5, 6, 7}
    t = next(t for t in tasks if dict(t.params)["search.strategy"] == "random")
    assert t.data["search"]["strategy"] == "random" and t.data["duration"] == 6.0
    assert t.group.startswith("search.strategy=random, inner.gain=")
    # the base table is not touched by the overrides
    assert "strategy" not in SweepSpec.build("sar-1", 1).tasks()[0].data["search"]


# -------------------------------------------------------------------------- aggregation
def test_describe_matches_numpy_and_the_t_interval():
    rng = np.random.default_rng(3)
    x = rng.normal(10.0, 2.0, 25)
    d = describe(list(x))
    assert d["n"] == 25
    assert d["mean"] == pytest.approx(x.mean())
    assert d["median"] == pytest.approx(np.median(x))
    assert d["p90"] == pytest.approx(np.percentile(x, 90))
    assert d["max"] == pytest.approx(x.max())
    half = stats.t.ppf(0.975, 24) * x.std(ddof=1) / math.sqrt(25)
    assert d["ci"] == pytest.approx([x.mean() - half, x.mean() + half])
    assert describe([2.0])["ci"] is None
    assert describe([2.0, 2.0, 2.0])["ci"] == [2.0, 2.0]
    assert describe([]) == {"n": 0}
    assert describe([1.0, float("inf"), None])["n"] == 1


def test_summarise_groups_failures_and_missing_values():
    rows = [
        {"group": "a", "error": "", "detected": True, "time_to_detection_s": 10.0},
        {"group": "a", "error": "", "detected": False, "time_to_detection_s": None},
        {"group": "a", "error": "ValueError: x", "detected": None},
        {"group": "b", "error": "", "detected": True, "time_to_detection_s": 30.0},
        {"group": "b", "error": "", "detected": True, "time_to_detection_s": 50.0},
    ]
    s = summarise(rows, ["a", "b"])
    assert s["a"]["runs"] == 3 and s["a"]["failed"] == 1
    assert s["a"]["detected"] == 1 and s["a"]["detected_fraction"] == 0.5
    ttd = s["a"]["metrics"]["time_to_detection_s"]
    assert ttd["n"] == 1 and ttd["missing"] == 1 and ttd["mean"] == 10.0
    assert s["b"]["metrics"]["time_to_detection_s"]["mean"] == 40.0
    assert s["b"]["detected_fraction"] == 1.0


def test_headline_of_a_run():
    m = {
        "search": {
            "detected": True,
            "time_to_detection_s": 42.0,
            "waypoint_reassignments": 7,
            "expansions": 0,
            "coverage": [[5.0, 0.1], [10.0, 0.3]],
        },
        "final": [
            {"formation_rmse_m": 0.2, "centroid_error_m": 0.5},
            {"formation_rmse_m": 0.4, "centroid_error_m": 0.1},
        ],
        "theory": {"worst_ratio": 0.3, "intervals_judged": 4, "bound_violations": 0},
        "min_separation_m": 1.5,
        "wall_time_s": 2.0,
    }
    h = headline(m)
    assert set(h) == set(HEADLINE)
    assert h["time_to_detection_s"] == 42.0 and h["coverage_final"] == 0.3
    assert h["formation_rmse_m"] == 0.4 and h["centroid_error_m"] == 0.5
    assert h["bound_ratio"] == 0.3
    m["theory"]["intervals_judged"] = 0
    assert headline(m)["bound_ratio"] is None
    assert headline({})["detected"] is None


def test_a_failed_run_is_a_row():
    good = SweepSpec.build("sar-1", 1, [SHORT]).tasks()[0]
    bad = RunTask("bad", "g", 0, (), dict(good.data, duration="long"), "x.toml")
    out = run_task(bad)
    assert out["metrics"] is None
    assert out["row"]["error"].startswith("ScenarioError: x.toml: duration")
    assert all(out["row"][k] is None for k in HEADLINE)


def test_targets_in_region_places_the_person_as_the_search_benchmark_did():
    from uavgent.run.scenario import load_scenario
    from uavgent.run.sweep import _targets_in_region

    sc = load_scenario("sar-1")
    region = sc.regions["forest"]
    for seed in (0, 4):
        person = region.sample_uniform(1, np.random.default_rng([seed, 99]))[0]
        placed = _targets_in_region(sc, seed).targets
        assert placed.names == ("person",)
        np.testing.assert_allclose(placed.positions(50.0)[0], [person[0], person[1], 0.0])
    spec = SweepSpec.build("sar-1", [4], [SHORT], Variation.TARGETS_IN_REGION)
    assert run_task(spec.tasks()[0])["row"]["error"] == ""


# -------------------------------------------------------------------------- clusters
def _check_outputs(out, summary, engine):
    rows = list(csv.DictReader(open(out / "results.csv", encoding="utf-8")))
    assert len(rows) == 4
    assert {r["supervisor.split_distance"] for r in rows} == {"20", "30"}
    failed = [r for r in rows if r["error"]]
    # split 20 with merge 22 is valid key by key, not together: those runs fail as rows
    assert len(failed) == 2 and all(r["supervisor.split_distance"] == "20" for r in failed)
    assert all("merge_distance" in r["error"] for r in failed)
    ok = [r for r in rows if not r["error"]]
    assert all(float(r["sim_duration_s"]) == 6.0 for r in ok)
    assert len({r["worker"] for r in rows if r["worker"]}) >= 1
    s = json.loads((out / "summary.json").read_text())
    assert s == json.loads(json.dumps(summary))
    assert s["sweep"]["engine"] == engine and s["sweep"]["workers"] == 2
    assert s["sweep"]["runs"] == 4 and s["sweep"]["failed"] == 2
    group = s["groups"]["supervisor.split_distance=30, supervisor.merge_distance=22, duration=6.0"]
    assert group["runs"] == 2 and group["failed"] == 0
    assert group["metrics"]["min_separation_m"]["n"] == 2
    assert (out / "distributions.png").stat().st_size > 0
    assert (out / "coverage.png").stat().st_size > 0
    page = (out / "report.html").read_text()
    assert "<img" in page and "data:image/png;base64," in page
    assert "http://" not in page and "https://" not in page  # nothing fetched
    assert len((out / "runs.jsonl").read_text().splitlines()) == 4


PARAMS = ["supervisor.split_distance=20,30", "supervisor.merge_distance=22", SHORT]


@pytest.mark.parametrize("engine", [Engine.DASK, Engine.RAY])
def test_small_sweep_on_a_local_cluster_of_two_workers(tmp_path, engine, monkeypatch):
    pytest.importorskip("ray" if engine is Engine.RAY else "distributed")
    monkeypatch.setenv("RAY_USAGE_STATS_ENABLED", "0")
    spec = SweepSpec.build("sar-1", 2, PARAMS)
    seen = []
    summary = run_sweep(
        spec, tmp_path, engine, workers=2, progress=lambda n, total, row: seen.append((n, total))
    )
    assert seen[-1] == (4, 4) and sorted(n for n, _ in seen) == [1, 2, 3, 4]
    _check_outputs(tmp_path, summary, engine.value)


def test_sweep_cli_in_process_and_its_errors(tmp_path):
    runner = CliRunner()
    args = ["sweep", "sar-1", "--seeds", "1", "--engine", "local", "--no-plots"]
    res = runner.invoke(app, [*args, "--param", SHORT, "--out", str(tmp_path)])
    assert res.exit_code == 0, res.output
    assert "1 runs (0 failed) on local" in res.output
    rows = list(csv.DictReader(open(tmp_path / "results.csv", encoding="utf-8")))
    assert len(rows) == 1 and rows[0]["error"] == "" and rows[0]["duration"] == "6.0"
    res = runner.invoke(app, [*args, "--param", "search.stratgy=random", "--out", str(tmp_path)])
    assert res.exit_code == 2
    assert res.output.count("\n") == 1 and "did you mean 'strategy'" in res.output
    res = runner.invoke(app, [*args[:-3], "--engine", "spark", "--out", str(tmp_path)])
    assert res.exit_code == 2 and "--engine must be one of ray, dask, local" in res.output


@pytest.mark.parametrize("module", ["uavgent.run.sweep", "uavgent.run.sweep_report"])
def test_docstring_examples(module):
    import doctest
    import importlib

    assert doctest.testmod(importlib.import_module(module)).failed == 0


def test_sweep_on_an_existing_dask_cluster_by_address(tmp_path):
    """``--address``: the sweep runs on a scheduler someone else started (here, on 127.0.0.1)."""
    pytest.importorskip("distributed")
    from dask.distributed import LocalCluster

    with LocalCluster(
        n_workers=2,
        threads_per_worker=1,
        processes=True,
        host="127.0.0.1",
        dashboard_address=None,
        silence_logs=40,
    ) as cluster:
        spec = SweepSpec.build("sar-1", 2, PARAMS)
        summary = run_sweep(
            spec, tmp_path, Engine.DASK, workers=2, address=cluster.scheduler_address
        )
        assert summary["sweep"]["address"] == cluster.scheduler_address
    _check_outputs(tmp_path, summary, "dask")
    rows = list(csv.DictReader(open(tmp_path / "results.csv", encoding="utf-8")))
    pids = {r["worker"].rsplit(":", 1)[-1] for r in rows if r["worker"]}
    assert pids and str(os.getpid()) not in pids  # ran in the cluster's worker processes


def test_address_needs_a_distributed_engine(tmp_path):
    spec = SweepSpec.build("sar-1", 1, [SHORT])
    with pytest.raises(SweepError, match="--address needs --engine ray or dask"):
        run_sweep(spec, tmp_path, Engine.LOCAL, workers=1, address="127.0.0.1:8786")

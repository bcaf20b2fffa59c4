"""End-to-end scenario tests: each asserts what the paper shows for that scenario."""

from __future__ import annotations

import numpy as np
import pytest

from uavgent.intent import parse_region
from uavgent.run.mission import Mission
from uavgent.run.scenario import builtin_scenarios, load_scenario


@pytest.fixture(scope="module")
def runs():
    cache = {}

    def get(name, seed=None):
        key = (name, seed)
        if key not in cache:
            cache[key] = Mission(load_scenario(name, seed=seed)).run()
        return cache[key]

    return get


def kinds(result, *k):
    return [e for e in result.events if e.kind in k]


def test_six_paper_scenarios_ship():
    assert {"police-chase-1", "police-chase-2", "police-chase-3", "sar-1", "sar-2", "sar-3"} <= set(
        builtin_scenarios()
    )


def test_police_chase_1(runs):
    r = runs("police-chase-1")
    m = r.metrics
    final = {tuple(g["targets"]): g for g in m["final"]}
    assert set(final) == {("car1",), ("car2",), ("car3",)}
    assert [final[(c,)]["formation"] for c in ("car1", "car2", "car3")] == [
        "circle",
        "square",
        "cross",
    ]
    for g in final.values():
        assert abs(g["size"] - 8) <= 1
        assert g["formation_rmse_m"] < 0.25 * 2.0  # well under the 2 m spacing
        assert g["centroid_error_m"] < 1.0
    # Phase II: the inner layer re-anchored drones locally and the groups became unbalanced...
    assert kinds(r, "local_reassignment")
    t_local = kinds(r, "local_reassignment")[0].t
    unbalanced = [
        e
        for e in kinds(r, "check")
        if e.data["decision"] == "correct"
        and e.t >= t_local
        and ("unbalanced" in e.data["reason"] or "diverged" in e.data["reason"])
    ]
    assert unbalanced, "no supervisor check corrected the split-induced imbalance"
    # ... and a later check found three balanced groups.
    later = [
        e for e in kinds(r, "check") if e.t > unbalanced[-1].t and e.data["findings"].get("sizes")
    ]
    assert later and all(abs(s - 8) <= 1 for s in later[-1].data["findings"]["sizes"])
    assert kinds(r, "split")
    # Each group is over its own car at the end.
    q = r.target_positions[-1]
    p = r.drone_positions[-1]
    for k in range(3):
        near = np.linalg.norm(p[:, :2] - q[k, :2], axis=1) < 8.0
        assert abs(int(near.sum()) - 8) <= 1
    assert m["final_min_separation_m"] > 1.0


def test_police_chase_2_holds_station_after_stop(runs):
    r = runs("police-chase-2")
    m = r.metrics
    assert m["mode"] == "stationary"
    stop = next(e for e in kinds(r, "command") if "Stop tracking" in e.data["text"])
    # Before the stop: three encirclements of 8 over the three cars.
    formed = [
        e
        for e in kinds(r, "check")
        if e.t < stop.t
        and e.data["decision"] == "consistent"
        and len(e.data["findings"].get("sizes", [])) == 3
    ]
    assert formed and all(abs(s - 8) <= 1 for s in formed[-1].data["findings"]["sizes"])
    assert {g["formation"] for g in m["final"]} == {"circle"}
    # After it: the drones hold where they were while the cars drive away.
    t = r.times
    a, b = np.searchsorted(t, stop.t + 10.0), len(t) - 1
    drift = np.linalg.norm(r.drone_positions[b] - r.drone_positions[a], axis=1).max()
    cars = np.linalg.norm(r.target_positions[b] - r.target_positions[a], axis=1).min()
    assert drift < 0.5 and cars > 50.0
    for g in m["final"]:
        assert g["formation_rmse_m"] < 0.5


def test_police_chase_3_splits_and_merges_into_one_encirclement(runs):
    r = runs("police-chase-3")
    m = r.metrics
    assert kinds(r, "split") and kinds(r, "merge")
    assert kinds(r, "split")[0].t < kinds(r, "merge")[-1].t
    three = [e for e in kinds(r, "check") if len(e.data["findings"].get("sizes", [])) == 3]
    assert three, "never tracked the three cars separately"
    assert len(m["final"]) == 1
    g = m["final"][0]
    assert g["size"] == 24 and g["formation"] == "circle"
    assert set(g["targets"]) == {"car1", "car2", "car3"}
    assert g["formation_rmse_m"] < 0.5


@pytest.mark.parametrize(
    "name,shape", [("sar-1", "circle"), ("sar-2", "cube"), ("sar-3", "circle")]
)
def test_sar_detects_and_forms_around_the_person(runs, name, shape):
    r = runs(name)
    s = r.metrics["search"]
    assert s["detected"] and s["time_to_detection_s"] is not None
    assert s["waypoint_reassignments"] > 0
    assert kinds(r, "clear") and kinds(r, "detection")
    cov = np.asarray(s["coverage"])
    assert np.all(np.diff(cov[:, 1]) >= -1e-9) or s["expansions"] > 0
    g = r.metrics["final"][0]
    assert g["formation"] == shape and g["size"] == 8
    assert g["formation_rmse_m"] < 0.5
    person = r.target_positions[-1, 0]
    centre = r.drone_positions[-1].mean(axis=0)
    assert np.linalg.norm(centre[:2] - person[:2]) < 1.0
    if shape == "circle":
        assert s["radius_error_m"] < 0.3 and s["spacing_cv"] < 0.1


def test_sar_3_finds_the_person_only_after_expanding(runs):
    r = runs("sar-3")
    s = r.metrics["search"]
    sc = load_scenario("sar-3")
    person = sc.targets.positions(0.0)[0, :2]
    assert not parse_region(sc.regions["forest"].model_dump()).contains(person[None])[0]
    assert s["expansions"] >= 1
    expanded = kinds(r, "region_expanded")[0].t
    assert s["time_to_detection_s"] > expanded


def test_runs_are_reproducible(runs):
    a = runs("sar-2")
    b = Mission(load_scenario("sar-2")).run()
    assert np.array_equal(a.drone_positions, b.drone_positions)
    assert a.metrics["search"] == b.metrics["search"]


@pytest.mark.parametrize("name", ["police-chase-1", "police-chase-3", "sar-1"])
def test_iss_bound_holds_in_every_judged_interval(runs, name):
    """Theorem 1 checked live: wherever its assumptions hold, ||e(t_{k+1}^-)|| <= bound."""
    th = runs(name).metrics["theory"]
    assert th["intervals_judged"] >= 5
    assert th["bound_violations"] == 0
    assert 0.0 < th["worst_ratio"] <= 1.0
    assert th["lambda_k_min"] > 0


@pytest.mark.parametrize("seed", [1, 2])
@pytest.mark.parametrize("name", ["police-chase-1", "police-chase-3", "sar-3"])
def test_end_state_holds_across_seeds(name, seed):
    """Other scatter starts and gusts reach the same end state as seed 0."""
    m = Mission(load_scenario(name, seed=seed)).run().metrics
    sizes = sorted(g["size"] for g in m["final"])
    if name == "police-chase-1":
        assert [g["formation"] for g in m["final"]] == ["circle", "square", "cross"]
        assert all(abs(s - 8) <= 1 for s in sizes)
    elif name == "police-chase-3":
        assert sizes == [24]
    else:
        assert m["search"]["detected"] and m["search"]["expansions"] >= 1
    assert all(g["formation_rmse_m"] < 0.5 for g in m["final"])
    assert m["final_min_separation_m"] > 0.9 * 2.0
    assert m["theory"]["bound_violations"] == 0


def test_incremental_operator_edits_apply_to_live_groups():
    """'now make group 2 a V' and 'change the spacing to 3 m' edit the current intent."""
    from dataclasses import replace

    from uavgent.run.scenario import Command

    sc = load_scenario("police-chase-1")
    sc = replace(
        sc,
        commands=(
            *sc.commands,
            Command(75.0, "now make group 2 a V"),
            Command(80.0, "change the spacing to 3 m"),
        ),
    )
    r = Mission(sc).run()
    final = {tuple(g["targets"]): g["formation"] for g in r.metrics["final"]}
    assert final == {("car1",): "circle", ("car2",): "v", ("car3",): "cross"}
    last = r.events.of_kind("interpretation")[-1].data["intent"]
    assert last["spacing"] == 3.0 and not r.events.of_kind("command_rejected")
    p = r.drone_positions[-1]
    car1 = [i for i, lab in enumerate(r.labels[-1]) if lab == 0]
    from uavgent.formations import circle_radius

    centre = r.target_positions[-1, 0, :2]
    radii = np.linalg.norm(p[car1, :2] - centre, axis=1)
    assert np.allclose(radii, circle_radius(8, 3.0), atol=0.5)  # the new spacing is flown


@pytest.mark.parametrize(
    "name", ["police-chase-1", "police-chase-2", "police-chase-3", "sar-1", "sar-2", "sar-3"]
)
def test_every_pair_keeps_d_safe_at_every_sub_step(runs, name):
    """The separation filter (d_safe = 0.5 m by default) holds at every sub-step: the metric is
    the true minimum computed in the loop (rounded to 0.1 mm)."""
    m = runs(name).metrics
    assert m["min_separation_m"] >= 0.5 - 1e-4
    assert m["safety_interventions"] > 0

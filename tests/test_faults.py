"""Faults as scenario events (issue 8, item 2): the world's fault masks, the sensors, the
supervisor's detection and recovery, the two shipped fault scenarios, and that a scenario
without faults runs exactly as before."""

from __future__ import annotations

import copy
from functools import cache

import numpy as np
import pytest

from uavgent.inner.references import AnchoredReferences
from uavgent.inner.world import Faults, InnerLoop, InnerLoopConfig, WorldState, sense
from uavgent.middle.faults import (
    TargetTracks,
    TrackStatus,
    alpha_beta,
    drone_errors,
    silent_drones,
    stuck_drones,
    update_tracks,
)
from uavgent.run.mission import Mission
from uavgent.run.scenario import FaultKind, ScenarioError, load_scenario, parse_scenario

SMALL = {
    "name": "faults-small",
    "duration": 80.0,
    "seed": 1,
    "drones": {"count": 8, "start": "grid", "centre": [0.0, 0.0, 10.0], "spread": 12.0},
    "inner": {
        "radius": 20.0,
        "dt": 0.05,
        "max_speed": 8.0,
        "feedforward": True,
        "altitude_band": [2.0, 60.0],
    },
    "supervisor": {"check_period": 5.0},
    "targets": [{"name": "car1", "waypoints": [[0.0, 0.0, 0.0], [300.0, 0.0, 0.0]], "speed": 2.0}],
    "commands": [{"t": 0.0, "text": "Follow car1 in a circle."}],
}

CASES = {
    "none": [],
    "fail": [{"t": 20.0, "kind": "fail", "drones": [1, 3]}],
    "freeze": [{"t": 20.0, "kind": "freeze", "drones": [2]}],
    "comm_loss": [{"t": 20.0, "kind": "comm_loss", "drones": [2, 5], "duration": 15.0}],
    "noise": [{"t": 0.0, "kind": "noise", "std_m": 2.0}],
    "target_lost": [{"t": 20.0, "kind": "target_lost", "targets": ["car1"], "duration": 25.0}],
}


def small(faults: list[dict], **top) -> dict:
    data = copy.deepcopy(SMALL)
    data["faults"] = faults
    data.update(top)
    return data


@cache
def run_small(case: str):
    m = Mission(parse_scenario(small(CASES[case]), case))
    return m, m.run()


@cache
def run_builtin(name: str):
    m = Mission(load_scenario(name))
    return m, m.run()


def kinds(result, *k):
    return [e for e in result.events if e.kind in k]


# ----------------------------------------------------------------------------- schema
def test_fault_tables_load_to_events():
    sc = parse_scenario(
        small(
            [
                {"t": 5.0, "kind": "fail", "fraction": 0.25, "seed": 3},
                {"t": 6.0, "kind": "noise", "std_m": 1.0, "targets": ["CAR1"], "duration": 4.0},
                {"t": 1.0, "kind": "comm_loss", "drones": [0], "duration": 2.0},
            ]
        )
    )
    assert [e.kind for e in sc.faults] == [FaultKind.COMM_LOSS, FaultKind.FAIL, FaultKind.NOISE]
    fail = sc.faults[1]
    assert len(fail.drones) == 2 and fail.drones == tuple(sorted(fail.drones))
    assert sc.faults[2].targets == (0,) and sc.faults[2].std_m == 1.0


def test_fault_window_spreads_the_times_seeded():
    f = [{"t": 10.0, "kind": "fail", "fraction": 0.5, "window": 4.0}]
    a, b = parse_scenario(small(f)).faults, parse_scenario(small(f)).faults
    assert a == b and len(a) == 4
    assert all(10.0 <= e.t <= 14.0 and len(e.drones) == 1 for e in a)


@pytest.mark.parametrize(
    "fault,where,what",
    [
        ({"t": 90.0, "kind": "fail", "drones": [0]}, "faults[0].t", "within [0, duration"),
        ({"t": 1.0, "kind": "fail", "drones": [8]}, "faults[0].drones", "in [0, 7]"),
        ({"t": 1.0, "kind": "fail"}, "faults[0]", "either drones"),
        ({"t": 1.0, "kind": "fail", "drones": [0], "fraction": 0.5}, "faults[0]", "not both"),
        ({"t": 1.0, "kind": "fail", "drones": [0, 0]}, "faults[0].drones", "twice"),
        ({"t": 1.0, "kind": "fail", "fraction": 0.01}, "faults[0].fraction", "no drone"),
        ({"t": 1.0, "kind": "fail", "drones": [0], "seed": 2}, "faults[0].seed", "only with"),
        ({"t": 1.0, "kind": "comm_loss", "drones": [0]}, "faults[0].duration", "missing"),
        ({"t": 1.0, "kind": "noise"}, "faults[0].std_m", "missing"),
        ({"t": 1.0, "kind": "noise", "std_m": -1.0}, "faults[0].std_m", "> 0"),
        ({"t": 1.0, "kind": "fail", "drones": [0], "std_m": 1.0}, "faults[0].std_m", "unknown"),
        ({"t": 1.0, "kind": "target_lost", "targets": ["car9"], "duration": 1.0}, "", "car9"),
        ({"t": 1.0, "kind": "explode", "drones": [0]}, "faults[0].kind", "must be one of"),
        ({"t": float("nan"), "kind": "fail", "drones": [0]}, "faults[0].t", "finite"),
    ],
)
def test_bad_fault_tables_get_one_line(fault, where, what):
    with pytest.raises(ScenarioError) as err:
        parse_scenario(small([fault]), "f.toml")
    msg = str(err.value)
    assert "\n" not in msg and where in msg and what in msg, msg


def test_typo_of_the_faults_table_suggests_it():
    data = small([])
    data["fault"] = data.pop("faults")
    with pytest.raises(ScenarioError, match="did you mean 'faults'"):
        parse_scenario(data, "f.toml")


# ----------------------------------------------------------------------------- world
def _loop(backend: str, **kw) -> InnerLoop:
    return InnerLoop(InnerLoopConfig(radius=10.0, dt=0.05, backend=backend, **kw))


def _world(faults: Faults | None) -> tuple[WorldState, AnchoredReferences]:
    rng = np.random.default_rng(0)
    p = rng.uniform(-6.0, 6.0, (6, 3)) + [0.0, 0.0, 10.0]
    p[5] = [40.0, 0.0, 10.0]  # far from everybody
    q = np.array([[0.0, 0.0, 0.0]])
    off = rng.uniform(-3.0, 3.0, (6, 3)) + [0.0, 0.0, 10.0]
    refs = AnchoredReferences.tracking(off, np.zeros(6, dtype=np.int64), ((0,),))
    return WorldState(0.0, p, q, faults=faults), refs


def _faults(**masks) -> Faults:
    f = Faults.none(6, 1)
    fields = {k: getattr(f, k) for k in ("failed", "frozen", "deaf", "hidden", "noise_std")}
    for k, idx in masks.items():
        a = np.array(fields[k], copy=True)
        a[idx] = True
        fields[k] = a
    return Faults(**fields)


def test_failed_and_deaf_drones_have_no_edges_and_hidden_targets_none():
    state, refs = _world(_faults(failed=[0], deaf=[1], hidden=[0]))
    g = _loop("numpy").graph(state, refs)
    assert not np.isin(g.edges, [0, 1]).any() and not (g.edges[:, 1] == 6).any()
    assert g.anchored[1] and not g.anchored[0]


@pytest.mark.parametrize("backend", ["numpy", "numba"])
def test_fault_step_frozen_still_failed_descends_deaf_on_its_reference(backend):
    state, refs = _world(_faults(failed=[0], frozen=[2], deaf=[5]))
    loop = _loop(backend)
    nxt = loop.step(state, refs)
    p0, p1 = state.drone_positions, nxt.drone_positions
    assert np.array_equal(p1[2], p0[2])  # frozen
    assert np.allclose(p1[0, :2], p0[0, :2]) and p1[0, 2] < p0[0, 2]  # falls straight down
    # the isolated deaf drone flies on its GPS edge to its own reference
    pr = refs.positions(state.target_positions)
    assert np.allclose(p1[5], p0[5] + 0.05 * (pr[5] - p0[5]))


def test_fault_step_numpy_and_numba_agree():
    state, refs = _world(_faults(failed=[0], frozen=[2], deaf=[1], hidden=[0]))
    a, b = _loop("numpy"), _loop("numba")
    sa = sb = state
    for _ in range(20):
        sa, sb = a.step(sa, refs), b.step(sb, refs)
    assert np.allclose(sa.drone_positions, sb.drone_positions, atol=1e-9)


def test_no_fault_masks_step_exactly_as_no_faults():
    state, refs = _world(None)
    masked = WorldState(0.0, state.drone_positions, state.target_positions, faults=_faults())
    a = _loop("numpy").step(state, refs)
    b = _loop("numpy").step(masked, refs)
    assert np.array_equal(a.drone_positions, b.drone_positions)


def test_sense_drops_failed_and_hidden_and_adds_seeded_noise():
    f = Faults(
        np.array([True, False]), np.zeros(2, bool), np.zeros(2, bool), np.array([False, True]),
        np.array([1.0, 0.0]),
    )  # fmt: skip
    state = WorldState(0.0, np.zeros((2, 3)), np.ones((2, 3)), faults=f)
    a, b = sense(state, np.random.default_rng(4)), sense(state, np.random.default_rng(4))
    assert a.reported.tolist() == [False, True] and a.seen.tolist() == [True, False]
    assert np.array_equal(a.target_positions[0], b.target_positions[0])
    assert not np.allclose(a.target_positions[0], 1.0)


# ----------------------------------------------------------------------------- detection
def test_heartbeat_timeout():
    last = np.array([0.0, 9.0, 4.0])
    assert silent_drones(10.0, last, 6.0, set()).tolist() == [0, 2]
    assert silent_drones(10.0, last, 6.0, {0}).tolist() == [2]


def test_stuck_needs_three_large_non_shrinking_errors():
    tol = np.full(3, 2.0)
    h = [np.array([5.0, 5.0, 1.0]), np.array([5.0, 3.0, 1.0]), np.array([5.1, 2.5, 9.0])]
    assert stuck_drones(h, tol).tolist() == [0]
    assert stuck_drones(h[:2], tol).size == 0


def test_individual_error_ignores_the_common_lag():
    p = np.zeros((4, 3))
    pr = p - [3.0, 0.0, 0.0]  # the whole group lags 3 m
    pr[2] += [0.0, 5.0, 0.0]
    e = drone_errors(p, pr, [np.arange(4)])
    assert np.allclose(e[[0, 1, 3]], 0.0) and e[2] == pytest.approx(5.0)


def test_alpha_beta_filter_smooths_and_follows_constant_velocity():
    rng = np.random.default_rng(2)
    pos, vel = np.zeros((1, 3)), np.zeros((1, 3))
    raw, est = [], []
    for k in range(1, 2001):
        truth = np.array([[2.0 * 0.05 * k, 0.0, 0.0]])
        z = truth + rng.normal(0.0, 1.0, (1, 3))
        pos, vel = alpha_beta(pos, vel, z, 0.05)
        if k > 400:
            raw.append(z - truth)
            est.append(pos - truth)
    assert np.std(est) < 0.45 * np.std(raw)
    assert abs(np.mean(est)) < 0.1 and vel[0, 0] == pytest.approx(2.0, abs=0.5)


def test_lost_target_coasts_then_is_held_then_reacquired():
    tr = TargetTracks.start(0.0, np.zeros((1, 3)))
    tr = TargetTracks(0.0, tr.position, np.array([[1.0, 0.0, 0.0]]), tr.last_seen, tr.status)
    nan = np.full((1, 3), np.nan)
    tr, ch = update_tracks(tr, nan, 1.0, coast_time=2.0)
    assert ch == [(0, TrackStatus.TRACKED, TrackStatus.COASTING)]
    assert tr.position[0, 0] == pytest.approx(1.0)
    tr, ch = update_tracks(tr, nan, 3.0, coast_time=2.0)
    assert ch == [(0, TrackStatus.COASTING, TrackStatus.SEARCHING)]
    assert tr.position[0, 0] == pytest.approx(2.0)  # coasted 2 s, then held
    tr, _ = update_tracks(tr, nan, 9.0, coast_time=2.0)
    assert tr.position[0, 0] == pytest.approx(2.0)
    tr, ch = update_tracks(tr, np.array([[7.0, 0.0, 0.0]]), 9.05, coast_time=2.0)
    assert ch == [(0, TrackStatus.SEARCHING, TrackStatus.TRACKED)]
    assert tr.position[0, 0] == 7.0


# ----------------------------------------------------------------------------- runs
def _formed_over_car(r, size):
    (g,) = r.metrics["final"]
    assert g["size"] == size and g["formation"] == "circle"
    assert g["formation_rmse_m"] < 0.5 and g["centroid_error_m"] < 1.0


def test_no_faults_and_an_empty_fault_list_run_exactly_as_before():
    m0 = Mission(parse_scenario({k: v for k, v in SMALL.items()}, "a")).run()
    _, m1 = run_small("none")
    assert np.array_equal(m0.drone_positions, m1.drone_positions)
    assert m0.metrics["final"] == m1.metrics["final"] and "faults" not in m1.metrics


def test_paper_scenario_with_an_empty_fault_list_is_bit_identical():
    sc = load_scenario("police-chase-1")
    assert sc.faults == ()
    _, a = run_builtin("police-chase-1")
    c = Mission(parse_scenario({**_toml("police-chase-1"), "faults": []})).run()
    assert np.array_equal(a.drone_positions, c.drone_positions)
    assert [e.kind for e in a.events] == [e.kind for e in c.events]
    assert a.metrics["final"] == c.metrics["final"] and "faults" not in c.metrics
    # the failure scenario is police-chase-1 exactly until the first failure
    _, b = run_builtin("police-chase-1-failures")
    first = b.events.of_kind("fault")[0].t
    k = int(np.searchsorted(a.times, first - 1.0))
    assert k > 200 and np.array_equal(a.drone_positions[:k], b.drone_positions[:k])


def test_fail_is_detected_by_heartbeat_and_the_rest_reform():
    _, r = run_small("fail")
    failed = kinds(r, "drone_failed")
    assert sorted(e.data["drone"] for e in failed) == [1, 3]
    assert all(e.t >= 20.0 + 10.0 - 1e-6 and "heartbeat" in e.data["reason"] for e in failed)
    assert kinds(r, "recovery") and r.metrics["faults"]["dropped"] == {"1": "failed", "3": "failed"}
    _formed_over_car(r, 6)
    assert r.drone_positions[-1][[1, 3], 2].max() == 0.0  # on the ground


def test_frozen_drone_is_dropped_as_stuck_and_the_rest_reform():
    _, r = run_small("freeze")
    (stuck,) = kinds(r, "drone_stuck")
    assert stuck.data["drone"] == 2 and "not shrinking" in stuck.data["reason"]
    assert not kinds(r, "drone_failed")
    _formed_over_car(r, 7)
    assert r.metrics["min_separation_m"] >= 0.5 - 1e-6


def test_comm_loss_drones_rejoin():
    _, r = run_small("comm_loss")
    assert [e.kind for e in kinds(r, "fault", "fault_end")] == ["fault", "fault_end"]
    assert not kinds(r, "drone_failed", "drone_stuck")
    _formed_over_car(r, 8)


def test_noise_does_not_thrash_the_plan():
    _, r = run_small("noise")
    assert not kinds(r, "split", "merge", "correction")
    _formed_over_car(r, 8)


def test_noise_on_a_splitting_convoy_changes_no_split_or_merge():
    base = load_scenario("police-chase-1")
    noisy = parse_scenario(
        {**_toml("police-chase-1"), "faults": [{"t": 0.0, "kind": "noise", "std_m": 2.0}]}
    )
    assert noisy.faults and noisy.commands == base.commands
    a, b = run_builtin("police-chase-1")[1], Mission(noisy).run()
    assert kinds(a, "split") and not kinds(a, "merge")
    # noise may move a split by a check; it never undoes one (no split/merge flip-flop)
    assert kinds(b, "split") and not kinds(b, "merge")
    assert all(len(e.data["after"]) > len(e.data["before"]) for e in kinds(b, "split"))
    final = {tuple(g["targets"]) for g in b.metrics["final"]}
    assert final == {("car1",), ("car2",), ("car3",)}
    assert all(g["formation_rmse_m"] < 0.5 for g in b.metrics["final"])


def _toml(name: str) -> dict:
    import tomllib

    from uavgent.run.scenario import builtin_scenarios

    return tomllib.loads(builtin_scenarios()[name].read_text())


def test_lost_target_is_tracked_searched_and_reacquired():
    _, r = run_small("target_lost")
    steps = [e.kind for e in kinds(r, "target_lost", "target_search", "target_reacquired")]
    assert steps == ["target_lost", "target_search", "target_reacquired"]
    lost, search, back = kinds(r, "target_lost", "target_search", "target_reacquired")
    assert lost.t == pytest.approx(20.0) and search.t == pytest.approx(30.0, abs=0.1)
    assert back.t == pytest.approx(45.0)
    deferred = [e for e in kinds(r, "check") if e.data["finding"] == "deferred"]
    assert deferred and all(20.0 < e.t < 45.0 for e in deferred)
    # during the search the drones circle the held estimate, not the hidden car
    k = int(np.searchsorted(r.times, 44.0))
    centre = r.drone_positions[k][:, :2].mean(axis=0)
    assert np.linalg.norm(centre - r.target_positions[k][0, :2]) > 5.0
    _formed_over_car(r, 8)


# ----------------------------------------------------------------------------- shipped
def test_police_chase_1_failures_reforms_three_balanced_groups():
    _, r = run_builtin("police-chase-1-failures")
    m = r.metrics
    faults = kinds(r, "fault")
    assert len(faults) == 6 and all(57.9 <= e.t <= 62.1 for e in faults)
    failed = sorted(e.data["drone"] for e in kinds(r, "drone_failed"))
    assert failed == sorted(d for e in faults for d in e.data["drones"])
    assert kinds(r, "recovery")
    final = {tuple(g["targets"]): g for g in m["final"]}
    assert set(final) == {("car1",), ("car2",), ("car3",)}
    assert [final[(c,)]["formation"] for c in ("car1", "car2", "car3")] == [
        "circle",
        "square",
        "cross",
    ]
    for g in final.values():
        assert g["size"] == 6 and g["formation_rmse_m"] <= 0.5 and g["centroid_error_m"] < 1.0
    assert "reformed" in [name for name, _ in m["moments"]]
    assert m["min_separation_m"] >= 0.5 - 1e-6


def test_sar_1_lost_target_still_detects_and_encircles():
    _, r = run_builtin("sar-1-lost-target")
    s = r.metrics["search"]
    assert s["detected"] and s["time_to_detection_s"] > 60.0  # not while hidden
    (g,) = r.metrics["final"]
    assert g["formation"] == "circle" and g["formation_rmse_m"] < 0.5
    assert s["radius_error_m"] < 0.3
    det = kinds(r, "detection")[0]
    person = r.target_positions[-1][0]
    assert np.linalg.norm(np.asarray(det.data["location"])[:2] - person[:2]) < 1.5

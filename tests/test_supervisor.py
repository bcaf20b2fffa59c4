"""Unit tests of the middle layer: clustering, plans, local re-anchoring, the verifier."""

from __future__ import annotations

import numpy as np
import pytest

from uavgent.intent import GroupSpec, Intent
from uavgent.middle.supervisor import (
    Observation,
    RuleVerifier,
    SupervisorConfig,
    build_plan,
    cluster_targets,
    hold_plan,
    local_reassignment,
    rally_plan,
)

NAMES = ("car1", "car2", "car3")
CFG = SupervisorConfig(split_distance=25.0, merge_distance=12.0)


def track(formation="grid", **kw):
    return Intent(
        mode="track",
        groups=[GroupSpec(all_targets=True, formation=formation)],
        raw_text="follow the cars",
        **kw,
    )


def cars(*xy):
    return np.array([[x, y, 0.0] for x, y in xy])


def test_cluster_hysteresis_split_and_merge():
    together = cars((0, 0), (5, 0), (10, 0))
    assert cluster_targets(together, (), (0, 1, 2), 25, 12) == ((0, 1, 2),)
    apart = cars((40, 0), (0, 40), (0, -40))
    assert cluster_targets(apart, ((0, 1, 2),), (0, 1, 2), 25, 12) == ((0,), (1,), (2,))
    # Between the thresholds (20 m apart): split groups stay split, a joint group stays joint.
    mid = cars((0, 0), (20, 0), (100, 0))
    assert cluster_targets(mid, ((0,), (1,), (2,)), (0, 1, 2), 25, 12) == ((0,), (1,), (2,))
    assert cluster_targets(mid, ((0, 1), (2,)), (0, 1, 2), 25, 12) == ((0, 1), (2,))
    # Reconverged below the merge distance: merged.
    close = cars((0, 0), (6, 0), (100, 0))
    assert cluster_targets(close, ((0,), (1,), (2,)), (0, 1, 2), 25, 12) == ((0, 1), (2,))
    # Only tracked targets are clustered.
    assert cluster_targets(apart, (), (1,), 25, 12) == ((1,),)


def test_build_plan_balances_and_anchors():
    rng = np.random.default_rng(0)
    p = rng.uniform(-30, 30, (25, 3)) + [0, 0, 10]
    q = cars((40, 0), (0, 40), (0, -40))
    plan = build_plan(track("circle", spacing=3.0), ((0,), (1,), (2,)), p, q, NAMES, CFG)
    sizes = sorted(g.drones.size for g in plan.groups)
    assert sizes == [8, 8, 9]
    pr = plan.references.positions(q)
    for g in plan.groups:
        centre = pr[g.drones].mean(axis=0)
        assert np.allclose(centre[:2], q[g.targets[0], :2], atol=1e-9)
        assert np.allclose(pr[g.drones][:, 2], 10.0)  # default altitude above the car
        d = np.linalg.norm(pr[g.drones][:, :2] - q[g.targets[0], :2], axis=1)
        assert np.ptp(d) < 1e-9  # on a circle
    # The references move with the cars (track anchor).
    q2 = q + [5.0, -3.0, 0.0]
    assert np.allclose(plan.references.positions(q2) - pr, [5.0, -3.0, 0.0])


def test_per_group_formations_and_requested_sizes():
    intent = Intent(
        mode="track",
        groups=[
            GroupSpec(targets=["car1"], formation="circle", drones=12),
            GroupSpec(targets=["car2"], formation="square"),
            GroupSpec(targets=["car3"], formation="cross"),
        ],
        raw_text="x",
    )
    p = np.random.default_rng(1).uniform(-30, 30, (24, 3))
    q = cars((40, 0), (0, 40), (0, -40))
    plan = build_plan(intent, ((0,), (1,), (2,)), p, q, NAMES, CFG)
    got = {g.targets: (g.formation, g.drones.size) for g in plan.groups}
    assert got == {(0,): ("circle", 12), (1,): ("square", 6), (2,): ("cross", 6)}


def test_local_reassignment_degrades_and_keeps_references_continuous():
    q0 = cars((0, 0), (5, 0), (10, 0))
    p = np.random.default_rng(2).uniform(-8, 18, (24, 3)) + [0, 0, 10]
    plan = build_plan(track(), ((0, 1, 2),), p, q0, NAMES, CFG)
    refs = plan.references
    same, moves = local_reassignment(refs, p, q0, 20.0, 25.0, 6.0)
    assert moves == [] and same is refs
    q = cars((30, 0), (0, 20), (0, -20))  # spread 36 m > 25 m
    p_now = refs.positions(q)
    new, moves = local_reassignment(refs, p_now, q, 30.0, 25.0, 6.0)
    assert len(moves) == 24
    for d, old, tgt in moves:
        assert old == (0, 1, 2)
        dist = np.linalg.norm(q - p_now[d], axis=1)
        seen = np.flatnonzero(dist <= 30.0)
        assert tgt == seen[np.argmin(dist[seen])]  # nearest observed target
    # References do not jump when the offset is within the clip...
    pr_new = new.positions(q)
    off = np.linalg.norm((p_now - q[[m[2] for m in moves]])[:, :2], axis=1)
    keep = off <= 6.0
    assert np.allclose(pr_new[keep], p_now[keep])
    # ... and groups are whatever proximity made them (unbalanced in general).
    sizes = np.bincount([m[2] for m in moves], minlength=3)
    assert sizes.sum() == 24


def test_verifier_small_deviations_do_not_trigger():
    rng = np.random.default_rng(3)
    p = rng.uniform(-10, 10, (24, 3))
    q = cars((40, 0), (0, 40), (0, -40))
    plan = build_plan(track(), ((0,), (1,), (2,)), p, q, NAMES, CFG)
    v = RuleVerifier(CFG)
    pr = plan.references.positions(q)
    noisy = pr + rng.normal(0, 0.1, pr.shape)
    obs = Observation(10.0, noisy, q, NAMES, plan.references)
    d = v.verify(track(), plan, obs, ((0,), (1,), (2,)))
    assert not d.correct and "matches" in d.reason
    assert d.findings["sizes"] == [8, 8, 8]


def test_verifier_flags_grouping_imbalance_and_distortion():
    rng = np.random.default_rng(4)
    p = rng.uniform(-10, 10, (24, 3))
    q = cars((40, 0), (0, 40), (0, -40))
    v = RuleVerifier(CFG)
    one = build_plan(track(), ((0, 1, 2),), p, q, NAMES, CFG)
    obs = Observation(0.0, p, q, NAMES, one.references)
    d = v.verify(track(), one, obs, ((0,), (1,), (2,)))
    assert d.correct and "diverged" in d.reason
    three = build_plan(track(), ((0,), (1,), (2,)), p, q, NAMES, CFG)
    refs = three.references
    idx = np.array(refs.anchor_index)
    movers = np.flatnonzero(idx == 0)[:4]
    idx[movers] = 1  # four drones of car1's group now follow car2: 4/12/8
    skewed = type(refs)(refs.offsets, idx, refs.world_points, refs.anchor_sets)
    d = v.verify(track(), three, Observation(0.0, p, q, NAMES, skewed), ((0,), (1,), (2,)))
    assert d.correct and "unbalanced" in d.reason and "4/12/8" in d.reason
    bent = type(refs)(
        refs.offsets * np.array([2.0, 1.0, 1.0]),
        refs.anchor_index,
        refs.world_points,
        refs.anchor_sets,
    )
    d = v.verify(track(), three, Observation(0.0, p, q, NAMES, bent), ((0,), (1,), (2,)))
    assert d.correct and "distorted" in d.reason


def test_hold_and_rally_plans():
    p = np.random.default_rng(5).uniform(-10, 10, (8, 3))
    q = cars((40, 0), (0, 40), (0, -40))
    plan = build_plan(track("circle"), ((0, 1, 2),), p, q, NAMES, CFG)
    held = hold_plan(plan, q)
    assert np.all(held.references.world_anchored)
    q_later = q + [100.0, 0, 0]
    assert np.allclose(held.references.positions(q_later), plan.references.positions(q))
    search = Intent(
        mode="search",
        search_region={"kind": "box", "xmin": 0, "ymin": 0, "xmax": 10, "ymax": 10},
        on_detect="cube",
        raw_text="search",
    )
    rally = rally_plan(search, np.array([5.0, 5.0, 0.0]), p, CFG)
    pr = rally.references.positions(np.zeros((0, 3)))
    assert rally.groups[0].formation == "cube"
    assert np.allclose(pr.mean(axis=0), [5.0, 5.0, 10.0])


def test_config_validation():
    with pytest.raises(ValueError):
        SupervisorConfig(split_distance=10.0, merge_distance=20.0)
    with pytest.raises(ValueError):
        SupervisorConfig(check_period=0.0)

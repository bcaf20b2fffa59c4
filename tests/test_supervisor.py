"""Unit tests of the middle layer: clustering, plans, local re-anchoring, the verifier."""

from __future__ import annotations

import numpy as np
import pytest

from uavgent.formations import formation_offsets
from uavgent.inner.graph import radius_graph
from uavgent.inner.reanchoring import local_reassignment
from uavgent.inner.world import WorldState
from uavgent.intent import GroupSpec, Intent, SearchRegion
from uavgent.middle.plans import build_plan, cluster_targets, hold_plan, rally_plan
from uavgent.middle.search import SearchConfig
from uavgent.middle.supervisor import CheckRequest, PlanError, Supervisor, SupervisorConfig
from uavgent.middle.verifier import DecisionKind, Observation, RuleVerifier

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
    # "stay put at 20 m": same place and shape, the formation's mean height moved to 20 m
    high = hold_plan(plan, q, altitude=20.0)
    before, after = plan.references.positions(q), high.references.positions(q_later)
    assert np.allclose(after[:, :2], before[:, :2])
    assert np.mean(after[:, 2]) == pytest.approx(20.0)
    assert np.allclose(np.ptp(after[:, 2]), np.ptp(before[:, 2]))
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


# -- the formation generator passed in is the one used ------------------------------------
def test_build_plan_uses_the_formation_generator_passed_in():
    calls = []

    def generator(shape, n, spacing, altitude):
        calls.append((shape, n, spacing, altitude))
        return formation_offsets("line", n, spacing, altitude)

    rng = np.random.default_rng(1)
    p = rng.uniform(-30, 30, (12, 3)) + [0, 0, 10]
    q = cars((40, 0), (0, 40), (0, -40))
    plan = build_plan(track("circle"), ((0,), (1,), (2,)), p, q, NAMES, CFG, generator)
    assert [c[:2] for c in calls] == [("circle", 4)] * 3
    for g in plan.groups:  # the generator's line, not the embedded circle
        t = g.template[:, :2] - g.template[:, :2].mean(axis=0)
        assert np.allclose(t[:, 1], 0.0) or np.allclose(t[:, 0], 0.0)


# -- the Supervisor driven alone, without a Mission ----------------------------------------
class Log:
    def __init__(self):
        self.events = []

    def record(self, t, kind, **data):
        self.events.append((t, kind, data))

    def kinds(self):
        return [k for _, k, _ in self.events]


def radius_graph_of(radius):
    def graph(state, refs):
        return radius_graph(state.drone_positions, state.target_positions, radius)

    return graph


def supervisor(n=12, names=NAMES):
    rng = np.random.default_rng(0)
    start = rng.uniform(-5, 5, (n, 3)) + [0, 0, 10]
    log = Log()
    sup = Supervisor(
        CFG,
        SearchConfig(),
        names,
        start,
        radius_graph_of(30.0),
        30.0,
        log,
        np.random.default_rng(1),
    )
    return sup, log, start


def test_supervisor_alone_plans_checks_and_corrects_a_split():
    sup, log, start = supervisor()
    together = cars((0, 0), (4, 0), (8, 0))
    s0 = WorldState(0.0, start, together)
    sup.apply_intent(s0, track("grid"), reason="command: follow the cars")
    assert sup.clusters == ((0, 1, 2),) and "plan" in log.kinds()
    assert sup.refs is sup.plan.references or sup.refs.n_drones == 12
    # the targets split far apart; past the cooldown the verifier sees the wrong grouping
    apart = cars((60, 0), (0, 60), (-60, -60))
    pr = sup.refs.positions(together)
    s1 = WorldState(20.0, pr, apart)
    req = sup.begin_check(s1)
    assert isinstance(req, CheckRequest)
    d = RuleVerifier(CFG).verify(req.intent, req.plan, req.obs, req.clusters)
    assert d.kind is DecisionKind.GROUPING and d.correct
    sup.conclude_check(s1, d, req)
    assert sup.clusters == ((0,), (1,), (2,))
    assert sup.corrections == 1 and sup.checks == 1
    assert {"split", "correction"} <= set(log.kinds())
    check = next(data for _, k, data in log.events if k == "check")
    assert check["finding"] == "grouping" and check["decision"] == "correct"


def test_supervisor_defers_regrouping_during_cooldown_and_drops_stale_answers():
    sup, log, start = supervisor()
    s0 = WorldState(0.0, start, cars((0, 0), (4, 0), (8, 0)))
    sup.apply_intent(s0, track("grid"), reason="command")
    s1 = WorldState(3.0, start, cars((60, 0), (0, 60), (-60, -60)))
    d = sup.begin_check(s1)  # 3 s after the plan, cooldown 8 s
    assert d.kind is DecisionKind.DEFERRED and not d.correct
    # an answer to a check whose plan was replaced in the meantime is not applied
    s2 = WorldState(10.0, start, s0.target_positions)
    req = sup.begin_check(s2)
    sup.apply_intent(s2, track("circle"), reason="command: now a circle")
    stale = RuleVerifier(CFG).verify(req.intent, req.plan, req.obs, req.clusters)
    sup.conclude_check(s2, stale, req)
    assert "check_stale" in log.kinds() and sup.plan.groups[0].formation == "circle"


def test_supervisor_keeps_the_previous_plan_when_an_intent_cannot_be_flown():
    sup, _log, start = supervisor(n=8, names=("person",))
    s0 = WorldState(0.0, start, np.array([[50.0, 50.0, 0.0]]))
    hover = Intent(mode="stationary", groups=[], formation="circle", raw_text="hover")
    sup.apply_intent(s0, hover, reason="command")
    version, plan = sup.ref_version, sup.plan
    too_high = Intent(
        mode="search",
        groups=[],
        search_region=SearchRegion.box(0, 0, 100, 100),
        altitude=40.0,  # above the 15 m sensing range: nothing on the ground is seen
        raw_text="search from 40 m",
    )
    with pytest.raises(PlanError):
        sup.apply_intent(s0, too_high, reason="command")
    assert sup.intent is hover and sup.plan is plan and sup.planner is None
    assert sup.ref_version > version  # the inner loop is told the references were reset


# ------------------------------------------------------------------- formation size


def _sized(formation, kind, value, groups=None, **kw):
    from uavgent.intent import FormationSize

    return Intent(
        mode="track",
        groups=groups or [GroupSpec(all_targets=True, formation=formation)],
        formation_size=FormationSize(kind=kind, value_m=value),
        raw_text="x",
        **kw,
    )


@pytest.mark.parametrize("n", [5, 8, 24])
def test_plan_with_a_radius_builds_that_circle(n):
    from uavgent.formations import spacing_for_size

    p = np.random.default_rng(4).uniform(-20, 20, (n, 3))
    q = cars((0, 0), (3, 0), (6, 0))
    intent = _sized("circle", "radius", 5.0)
    plan = build_plan(intent, ((0, 1, 2),), p, q, NAMES, CFG)
    (g,) = plan.groups
    r = np.linalg.norm(g.template[:, :2] - g.template[:, :2].mean(axis=0), axis=1)
    assert np.allclose(r, 5.0, atol=1e-9)  # every drone on the 5 m circle
    assert g.spacing == plan.spacing == spacing_for_size("circle", n, intent.formation_size)
    assert plan.spacing != intent.spacing
    pr = plan.references.positions(q)
    d = np.linalg.norm(pr[:, :2] - q.mean(axis=0)[:2], axis=1)
    assert np.allclose(d, 5.0, atol=1e-9)


def test_plan_with_a_side_keeps_a_spacing_per_group():
    p = np.random.default_rng(5).uniform(-30, 30, (20, 3))
    q = cars((40, 0), (0, 40), (0, -40))
    groups = [
        GroupSpec(targets=["car1"], formation="square", drones=12),
        GroupSpec(targets=["car2"], formation="square"),
        GroupSpec(targets=["car3"], formation="triangle"),
    ]
    plan = build_plan(_sized("grid", "side", 6.0, groups), ((0,), (1,), (2,)), p, q, NAMES, CFG)
    sizes = {g.targets: g.drones.size for g in plan.groups}
    assert sizes == {(0,): 12, (1,): 4, (2,): 4}
    for g in plan.groups:
        extent = np.ptp(g.template[:, :2], axis=0).max()
        if g.formation == "square":
            assert extent == pytest.approx(6.0, abs=1e-9)  # the square's side
    by = {g.targets: g.spacing for g in plan.groups}
    assert by[(0,)] == pytest.approx(2.0) and by[(1,)] == pytest.approx(6.0)
    assert by[(2,)] == pytest.approx(6.0 * 3 / 4)  # triangle of 4: perimeter 3 L = 4 s
    assert plan.spacing == min(by.values()) and plan.group_spacing(1) == by[(1,)]
    held = hold_plan(plan, q)
    assert [g.spacing for g in held.groups] == [g.spacing for g in plan.groups]
    assert held.spacing == plan.spacing


def test_world_and_rally_plans_use_the_size():
    from uavgent.intent import FormationSize

    p = np.random.default_rng(6).uniform(-10, 10, (9, 3))
    search = Intent(
        mode="search",
        search_region=SearchRegion.box(0, 0, 50, 50),
        formation_size=FormationSize(kind="diameter", value_m=12.0),
        raw_text="x",
    )
    rally = rally_plan(search, np.array([5.0, 5.0, 0.0]), p, CFG)
    pr = rally.references.positions(np.zeros((0, 3)))
    assert np.allclose(np.linalg.norm(pr[:, :2] - [5.0, 5.0], axis=1), 6.0, atol=1e-9)
    hover = Intent(
        mode="stationary",
        formation="line",
        formation_size=FormationSize(kind="width", value_m=16.0),
        raw_text="x",
    )
    sup, _log, start = supervisor(n=9)
    sup.apply_intent(WorldState(0.0, start, cars((0, 0), (5, 0), (9, 0))), hover, reason="c")
    assert np.ptp(sup.plan.groups[0].template[:, 1]) == pytest.approx(16.0, abs=1e-9)
    assert sup.plan.spacing == pytest.approx(2.0)  # 9 drones over 16 m


def test_verifier_tolerance_is_per_group_spacing():
    from uavgent.inner.references import AnchoredReferences
    from uavgent.metrics import formation_error

    # a 2-drone and a 16-drone circle of 6 m radius: 12 m and 2.34 m apart
    p = np.random.default_rng(7).uniform(-30, 30, (18, 3))
    q = cars((40, 0), (0, 40), (0, -40))
    groups = [
        GroupSpec(targets=["car1"], formation="circle", drones=2),
        GroupSpec(targets=["car2"], formation="circle"),
    ]
    intent = _sized("grid", "radius", 6.0, groups)
    plan = build_plan(intent, ((0,), (1,)), p, q, NAMES, CFG)
    assert [g.drones.size for g in plan.groups] == [2, 16]
    assert plan.group_spacing(0) == pytest.approx(12.0) and plan.spacing < 2.4
    # bend the pair's references by the pair's tolerance (RMSE half of it)
    refs = plan.references
    bent = refs.offsets.copy()
    bent[plan.groups[0].drones[0], 0] += CFG.formation_tolerance * 12.0
    refs2 = AnchoredReferences.tracking(bent, refs.anchor_index, refs.anchor_sets)
    pr = refs2.positions(q)
    g0 = plan.groups[0]
    e_ref = formation_error(pr[g0.drones], g0.template, shape_only=True).rms
    assert CFG.formation_tolerance * plan.spacing < e_ref < CFG.formation_tolerance * 12.0
    d = RuleVerifier(CFG).verify(intent, plan, Observation(0.0, pr, q, NAMES, refs2), ((0,), (1,)))
    assert d.kind is DecisionKind.CONSISTENT, d.reason  # within the pair's own tolerance

"""The speed-ups of issue 10 item 3 give exactly the numbers of the code they replace."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from scipy.spatial.distance import pdist

from uavgent.inner.graph import is_anchored
from uavgent.inner.reanchoring import diverged_sets, set_spread
from uavgent.inner.world import Faults, WorldState
from uavgent.intent import IntentError
from uavgent.metrics import min_separation
from uavgent.middle.supervisor import Supervisor
from uavgent.middle.verifier import RuleVerifier
from uavgent.run.mission import Mission, _verify_args
from uavgent.run.report import min_separation_over
from uavgent.run.scenario import load_scenario

_coord = st.floats(-1e4, 1e4, allow_nan=False, width=64)


def _pdist_spread(q: np.ndarray, members: tuple[int, ...]) -> float:
    """The former definition: ``pdist(...).max()``, 0.0 for fewer than two members."""
    return float(pdist(q[list(members), :2]).max()) if len(members) > 1 else 0.0


@settings(max_examples=300, deadline=None)
@given(
    q=arrays(np.float64, st.tuples(st.integers(1, 7), st.just(3)), elements=_coord),
    data=st.data(),
)
def test_set_spread_is_pdist_max_bit_for_bit(q, data):
    members = tuple(
        data.draw(st.lists(st.integers(0, q.shape[0] - 1), min_size=1, max_size=5, unique=True))
    )
    assert set_spread(q, members) == _pdist_spread(q, members)


def test_set_spread_scales_and_nan():
    rng = np.random.default_rng(3)
    for scale in (1e-3, 1.0, 1e2, 1e5):
        q = rng.normal(size=(6, 3)) * scale
        for members in ((0, 1), (0, 2, 4), (1, 2, 3, 4, 5)):
            assert set_spread(q, members) == _pdist_spread(q, members)
    q = rng.normal(size=(4, 3))
    q[2, 0] = np.nan  # a target not observed: the spread is NaN, never "diverged"
    assert np.isnan(set_spread(q, (0, 1, 2)))
    assert np.isnan(_pdist_spread(q, (0, 1, 2)))
    assert diverged_sets(((0, 1, 2),), q, 0.0) == []
    assert set_spread(q, (3,)) == 0.0


def test_diverged_sets_names_the_sets_over_threshold():
    q = np.array([[0.0, 0.0, 0.0], [30.0, 0.0, 0.0], [0.0, 10.0, 5.0], [1.0, 0.0, 0.0]])
    sets = ((0, 1), (0, 2), (1,), (0, 3), (0, 1, 2))
    assert diverged_sets(sets, q, 25.0) == [0, 4]
    assert diverged_sets(sets, q, 30.0) == [4]  # hypot(30, 10) > 30; exactly 30 is not over
    assert diverged_sets((), q, 1.0) == []


@settings(max_examples=150, deadline=None)
@given(
    frames=arrays(
        np.float64,
        st.tuples(st.integers(1, 6), st.integers(2, 20), st.just(3)),
        elements=st.floats(-1e3, 1e3, allow_nan=False, width=64),
    )
)
def test_min_separation_over_is_the_per_frame_kd_tree_minimum(frames):
    assert min_separation_over(frames) == min(min_separation(f) for f in frames)


def test_min_separation_over_edge_cases():
    rng = np.random.default_rng(5)
    assert min_separation_over(np.zeros((0, 4, 3))) == float("inf")
    one = rng.normal(size=(5, 1, 3))
    assert min_separation_over(one) == float("inf")
    dup = rng.normal(size=(3, 6, 3))
    dup[1, 4] = dup[1, 2]  # two drones at the same point
    assert min_separation_over(dup) == 0.0
    big = rng.normal(size=(3, 80, 3)) * 50  # beyond the all-pairs form: the KD-tree
    assert min_separation_over(big) == min(min_separation(f) for f in big)
    long = rng.normal(size=(300, 8, 3)) * 20  # several chunks
    assert min_separation_over(long) == min(min_separation(f) for f in long)
    bad = rng.normal(size=(2, 4, 3))
    bad[1, 0, 0] = np.nan
    with pytest.raises(ValueError):
        min_separation_over(bad)


class _CountingInterpreter:
    """A non-rule interpreter: the mission must not call it while setting up."""

    backend = None
    name = "counting"

    def __init__(self) -> None:
        self.calls = 0

    def interpret(self, text, context, current=None):
        self.calls += 1
        raise IntentError("not understood", [])


def test_warm_up_reads_commands_without_touching_the_mission():
    sc = load_scenario("police-chase-1")
    m = Mission(sc)
    assert len(m.events.events) == 0
    assert m.supervisor.intent is None and m.supervisor.checks == 0
    fake = _CountingInterpreter()
    Mission(sc, interpreter=fake)
    assert fake.calls == 0


def test_police_chase_1_reanchors_and_reports_the_frame_minimum():
    r = Mission(load_scenario("police-chase-1")).run()
    assert r.events.of_kind("local_reassignment"), "the convoy splits: drones re-anchor"
    per_frame = min(min_separation(f) for f in r.drone_positions)
    assert r.metrics["min_separation_m"] <= round(per_frame, 4)


class _AlwaysFreshTruth(Mission):
    """The former horizon-chain truth: a fresh rule verifier at every check."""

    def _truth_kind(self, out, decision, req):
        return RuleVerifier(self.scenario.supervisor).verify(*_verify_args(req)).kind


@pytest.mark.parametrize("name", ["police-chase-1", "police-chase-1-failures"])
def test_truth_shortcut_gives_the_fresh_verifiers_horizon_chain(name):
    sc = load_scenario(name)
    a, b = Mission(sc).run(), _AlwaysFreshTruth(sc).run()
    assert a.metrics["theory"] == b.metrics["theory"]
    assert a.metrics["theory"]["horizon"]


def test_labels_follow_new_references_and_are_fresh_arrays():
    sc = load_scenario("police-chase-1")
    m = Mission(sc)
    sup = m.supervisor
    first = sup.labels()
    first[:] = 7  # the caller's array: the next call is not affected
    assert np.array_equal(sup.labels(), sup._compute_labels())
    r = m.run()
    assert np.array_equal(sup.labels(), sup._compute_labels())
    assert len(np.unique(r.labels[-1])) > 1  # the split formation has several groups
    assert not np.array_equal(r.labels[0], r.labels[-1])


def _former_rendezvous(self, state):
    """``Supervisor._rendezvous`` before decision 035: new references at every check."""
    if self.intent is None or self.intent.mode != "track":
        return
    base = self.refs.with_gps(None)
    if self.dropped:
        f = Faults.none(self.n_drones, len(self.names))
        failed = np.zeros(self.n_drones, dtype=bool)
        failed[list(self.dropped)] = True
        f = Faults(failed, f.frozen, f.deaf, f.hidden, f.noise_std)
        state = WorldState(state.t, state.drone_positions, state.target_positions, faults=f)
    lost = ~is_anchored(self.graph(state, base)) & ~base.world_anchored
    before = self.refs.gps
    self.refs = base.with_gps(lost if lost.any() else None)
    was = np.flatnonzero(before) if before is not None else np.zeros(0, dtype=int)
    now = np.flatnonzero(lost)
    if not np.array_equal(was, now):
        self.events.record(
            state.t,
            "rendezvous",
            drones=now.tolist(),
            reason="observe no target: guided by broadcast target estimate",
        )


def _strip_wall(x):
    if isinstance(x, dict):
        return {k: _strip_wall(v) for k, v in x.items() if "wall" not in k and "latency" not in k}
    if isinstance(x, list):
        return [_strip_wall(v) for v in x]
    return x


@pytest.mark.parametrize("name", ["police-chase-1-failures", "police-chase-2"])
def test_rendezvous_keeps_equal_references_with_the_same_outcome(name, monkeypatch):
    sc = load_scenario(name)
    new = Mission(sc)
    kept = []
    original = Supervisor._rendezvous

    def spy(self, state):
        old, version = self.refs, self.ref_version
        original(self, state)
        if self.intent is not None and self.intent.mode == "track":
            assert self.ref_version == version + 1  # a new version either way
            kept.append(self.refs is old)

    monkeypatch.setattr(Supervisor, "_rendezvous", spy)
    a = new.run()
    assert any(kept) and a.events.of_kind("rendezvous")
    monkeypatch.setattr(Supervisor, "_rendezvous", _former_rendezvous)
    b = Mission(sc).run()
    assert _strip_wall(a.metrics) == _strip_wall(b.metrics)
    ea = [(e.t, e.kind, _strip_wall(e.data)) for e in a.events.events]
    eb = [(e.t, e.kind, _strip_wall(e.data)) for e in b.events.events]
    assert ea == eb
    assert np.array_equal(a.drone_positions, b.drone_positions)

"""The control rate a real drone flies at (issue 11): eq. 5 sampled and held (zero-order
hold), the stiffness it has with many neighbours, and the warning that names the largest
stable gain."""

from __future__ import annotations

import numpy as np
import pytest

from uavgent import theory as th
from uavgent.inner.references import AnchoredReferences
from uavgent.inner.world import (
    InnerLoop,
    InnerLoopConfig,
    Integrator,
    WorldState,
    hold_pieces,
    largest_stable_gain,
)


def test_hold_pieces_cut_the_step_at_control_instants():
    pieces = hold_pieces(0.0, 0.05, 0.02)
    assert [round(h, 12) for _, h, _ in pieces] == [0.02, 0.02, 0.01]
    assert [new for *_, new in pieces] == [True, True, True]
    nxt = hold_pieces(0.05, 0.05, 0.02)  # starts inside the hold begun at 0.04
    assert [round(h, 12) for _, h, _ in nxt] == [0.01, 0.02, 0.02]
    assert [new for *_, new in nxt] == [False, True, True]
    assert hold_pieces(0.0, 0.01, 0.05) == ((0.0, 0.01, True),)
    assert hold_pieces(0.01, 0.01, 0.05)[0][2] is False


def test_zero_order_hold_is_exact_for_one_drone():
    """Input ``k (r - p)`` computed every 1/50 s and held: ``p - r`` shrinks by ``1 - k T``
    per control period, whatever ``dt`` the world steps with (0.05 s: 2.5 holds a step)."""
    ref = np.array([[10.0, 0.0, 5.0]])
    cfg = InnerLoopConfig(radius=3.0, gain=2.0, dt=0.05, integrator="zoh", control_rate=50.0)
    assert cfg.integrator is Integrator.ZOH
    loop = InnerLoop(cfg)
    state = WorldState(0.0, np.zeros((1, 3)), np.zeros((0, 3)))
    refs = AnchoredReferences.world(ref)
    for _ in range(2):  # t = 0.1 s: 5 holds
        state = loop.step(state, refs)
    assert loop.last_info.continues_hold is True
    expected = ref + (1 - 2.0 * 0.02) ** 5 * (np.zeros((1, 3)) - ref)
    assert np.allclose(state.drone_positions, expected, atol=1e-12)


def _dense_grid(n: int = 200, spacing: float = 3.0):
    side = int(np.ceil(np.sqrt(n)))
    i = np.arange(n)
    return np.column_stack([(i % side) * spacing, (i // side) * spacing, np.full(n, 20.0)])


def test_dense_grid_is_stiff_at_50_hz_and_substepping_hides_it():
    """200 drones 3 m apart seeing 20 m: up to ~140 neighbours each.  At 50 Hz with gain 1 the
    sampled loop diverges; below the largest stable gain it converges; the sub-stepped
    integrator converges at gain 1 (the idealised continuous-time controller)."""
    ref = _dense_grid()
    refs = AnchoredReferences.world(ref)
    p0 = ref + np.random.default_rng(0).normal(0.0, 0.05, ref.shape)
    state = WorldState(0.0, p0, np.zeros((0, 3)))
    probe = InnerLoop(InnerLoopConfig(radius=20.0, track_gps=True, backend="numpy"))
    g = probe.graph(state, refs)
    degree = g.degrees()[0]
    assert degree.max() > 130 and degree.mean() > 80
    lam_max = th.lambda_max(g)
    k_max = largest_stable_gain(lam_max, 50.0)
    assert 0.3 < k_max < 1.0  # gain 1 is not stable at 50 Hz

    def final_error(gain: float, integrator: str) -> float:
        cfg = InnerLoopConfig(
            radius=20.0,
            gain=gain,
            dt=0.05,
            track_gps=True,
            backend="numpy",
            integrator=integrator,
            control_rate=50.0,
        )
        loop, s = InnerLoop(cfg), state
        for _ in range(10):
            s = loop.step(s, refs)
        return float(np.linalg.norm(s.drone_positions - ref))

    e0 = float(np.linalg.norm(p0 - ref))
    assert final_error(1.0, "zoh") > 10 * e0  # stiff: unstable at the control rate
    assert final_error(0.9 * k_max, "zoh") < e0
    assert final_error(1.0, "substep") < 0.1 * e0


def test_stiffness_warning_before_the_formation_is_flown():
    """A 200-drone, 4-vehicle scenario as a new user writes it (radius 20 m, 3 m spacing, the
    cars 4 m apart: one grid of 200, ~140 neighbours per drone inside it): the command's plan
    is checked before the drones fly it, and the warning names the largest stable gain."""
    from uavgent.run.mission import Mission
    from uavgent.run.scenario import parse_scenario

    cars = [
        {"name": f"car{i + 1}", "waypoints": [[4.0 * i, 0.0, 0.0], [4.0 * i, 300.0, 0.0]]}
        for i in range(4)
    ]
    data = {
        "name": "dense",
        "duration": 10.0,
        "drones": {"count": 200, "start": "grid", "centre": [6.0, 0.0, 10.0], "spread": 45.0},
        "inner": {"radius": 20.0, "dt": 0.05, "integrator": "zoh", "control_rate": 50.0},
        "supervisor": {"check_period": "auto"},
        "targets": cars,
        "commands": [{"t": 0.0, "text": "Follow all cars in one grid with 3 m spacing."}],
    }
    m = Mission(parse_scenario(data, "dense"))
    state = m.initial_state()
    assert m.command(state, data["commands"][0]["text"]) is True
    warn = m.events.of_kind("stiffness_warning")
    assert warn, [e.kind for e in m.events]
    d = warn[-1].data
    assert d["k_h_lambda_max"] >= 2.0 and d["max_degree"] > 100
    assert d["largest_stable_gain"] == pytest.approx(2 * 50.0 / d["lambda_max"], rel=1e-3)
    assert d["largest_stable_gain"] < 1.0 and "unstable" in d["reason"]


def test_no_warning_when_stable_or_substepping():
    from uavgent.run.mission import Mission
    from uavgent.run.scenario import load_scenario

    m = Mission(load_scenario("police-chase-3"))
    state = m.initial_state()
    m.command(state, "Follow the cars in a grid.")
    assert m.check_stiffness(state, "x") is None  # substep integrator: nothing to warn about
    assert not m.events.of_kind("stiffness_warning")


def test_config_validation():
    with pytest.raises(ValueError, match="integrator"):
        InnerLoopConfig(integrator="rk4")
    with pytest.raises(ValueError, match="control_rate"):
        InnerLoopConfig(control_rate=0.0)

"""Recorded swarm states for measuring verifiers (consistent and deliberately wrong ones).

:func:`verification_states` builds small, deterministic check situations with the
supervisor's own helpers (:func:`~uavgent.middle.supervisor.build_plan`,
:func:`~uavgent.middle.supervisor.world_plan`): consistent formations, and wrong ones of four
kinds -- ``merged`` (targets separated, drones still in one group), ``reconverged``
(targets together, drones still in separate groups), ``unbalanced`` (drones moved between
groups) and ``distorted`` (reference shape broken). Each state is labelled by construction;
the numeric :class:`~uavgent.middle.supervisor.RuleVerifier` is expected to agree (checked in the
tests and the language benchmark).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from uavgent.inner.references import AnchoredReferences
from uavgent.intent import GroupSpec, Intent
from uavgent.middle.plans import Plan, build_plan, world_plan
from uavgent.middle.supervisor import SupervisorConfig
from uavgent.middle.verifier import Observation

__all__ = ["WRONG_KINDS", "VerificationState", "verification_states"]

WRONG_KINDS: tuple[str, ...] = ("merged", "reconverged", "unbalanced", "distorted")
_SHAPES = ("grid", "circle", "square", "cross", "line", "triangle")
_NAMES = ("car1", "car2", "car3")


@dataclass(frozen=True)
class VerificationState:
    """One check situation: ``wrong`` is the ground truth (``kind != "consistent"``)."""

    kind: str
    intent: Intent
    plan: Plan
    obs: Observation
    clusters: tuple[tuple[int, ...], ...]

    @property
    def wrong(self) -> bool:
        return self.kind != "consistent"


def _targets(rng: np.random.Generator, together: bool) -> np.ndarray:
    if together:
        base = rng.uniform(-50, 50, size=2)
        q = base + rng.uniform(-4, 4, size=(3, 2))
    else:
        ang = rng.uniform(0, 2 * np.pi) + np.array([0.0, 2.1, 4.2])
        q = 60.0 * np.column_stack([np.cos(ang), np.sin(ang)])
    return np.column_stack([q, np.zeros(3)])


def _track_intent(rng, shape: str, per_car: bool, spacing: float) -> Intent:
    if per_car:
        text = f"Track each car in a {shape} formation, {spacing:g} m apart."
        groups = [GroupSpec(targets=[n], formation=shape) for n in _NAMES]
    else:
        text = f"Follow the group of cars in a {shape} formation, {spacing:g} m apart."
        groups = [GroupSpec(all_targets=True, formation=shape)]
    return Intent(mode="track", groups=groups, formation=shape, spacing=spacing, raw_text=text)


def _settle(plan: Plan, refs: AnchoredReferences, q: np.ndarray, rng, noise: float):
    p = refs.positions(q)
    return p + rng.normal(0.0, noise, size=p.shape)


def verification_states(
    n_consistent: int = 20,
    n_per_wrong_kind: int = 5,
    n_drones: int = 24,
    seed: int = 0,
    config: SupervisorConfig | None = None,
) -> list[VerificationState]:
    """``n_consistent`` consistent states and ``n_per_wrong_kind`` of each
    :data:`WRONG_KINDS`, deterministic in ``seed``."""
    cfg = config or SupervisorConfig()
    rng = np.random.default_rng(seed)
    out: list[VerificationState] = []
    kinds = ["consistent"] * n_consistent + [
        k for k in WRONG_KINDS for _ in range(n_per_wrong_kind)
    ]
    for i, kind in enumerate(kinds):
        shape = _SHAPES[i % len(_SHAPES)]
        spacing = float(rng.choice([2.0, 3.0, 4.0]))
        p0 = rng.uniform(-80, 80, size=(n_drones, 3))
        p0[:, 2] = 10.0
        small = 0.05 * spacing
        if kind == "consistent" and i % 5 == 4:  # a stationary (world-frame) formation
            intent = Intent(
                mode="stationary",
                formation=shape,
                spacing=spacing,
                raw_text=f"Form a {shape} here, {spacing:g} m apart.",
            )
            q = _targets(rng, together=False)
            plan = world_plan(intent, rng.uniform(-20, 20, size=3), shape, p0, cfg)
            p = _settle(plan, plan.references, q, rng, small)
            obs = Observation(0.0, p, q, _NAMES, plan.references)
            out.append(VerificationState(kind, intent, plan, obs, ()))
            continue
        together = kind == "reconverged" or (kind in ("consistent", "distorted") and i % 2 == 1)
        q = _targets(rng, together)
        true_clusters = ((0, 1, 2),) if together else ((0,), (1,), (2,))
        intent = _track_intent(rng, shape, per_car=not together and i % 3 == 0, spacing=spacing)
        plan_clusters = true_clusters
        if kind == "merged":
            plan_clusters = ((0, 1, 2),)
        elif kind == "reconverged":
            plan_clusters = ((0,), (1,), (2,))
        elif kind == "unbalanced" and together:
            true_clusters = plan_clusters = ((0,), (1,), (2,))
        plan = build_plan(intent, plan_clusters, p0, q, _NAMES, cfg)
        refs = plan.references
        if kind == "unbalanced":
            idx = np.array(refs.anchor_index, copy=True)
            movers = np.flatnonzero(idx == 1)[: 3 + i % 3]
            idx[movers] = 0
            refs = AnchoredReferences(refs.offsets, idx, refs.world_points, refs.anchor_sets)
        elif kind == "distorted":
            off = refs.offsets + rng.normal(0.0, 1.2 * spacing, size=refs.offsets.shape)
            off[:, 2] = refs.offsets[:, 2]
            refs = AnchoredReferences(off, refs.anchor_index, refs.world_points, refs.anchor_sets)
        p = _settle(plan, refs, q, rng, small)
        obs = Observation(0.0, p, q, _NAMES, refs)
        out.append(VerificationState(kind, intent, plan, obs, true_clusters))
    return out

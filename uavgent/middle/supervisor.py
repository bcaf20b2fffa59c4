"""Middle layer: plans references from the intent and checks the swarm every Δt (paper §3.2).

A :class:`Plan` is what the supervisor enforces: drone groups (each tracking a set of
targets, or holding a world point) with their formation templates, turned into
:class:`~uavgent.inner.references.AnchoredReferences`.  At each check a :class:`Verifier` compares
the swarm with the intent and answers ``consistent`` or ``correct`` with a reason; on
``correct`` the supervisor re-grounds on the current target estimates, re-clusters targets
(split / merge with hysteresis and a cooldown), rebalances groups and regenerates references.

Between checks the inner layer may re-anchor drones locally (:func:`local_reassignment`,
paper Phase II): drones of a group whose targets diverged follow their nearest observed
target, which degrades the formation until the next check corrects it.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np
from scipy.sparse.csgraph import connected_components
from scipy.spatial.distance import pdist, squareform

from uavgent.formations import formation_offsets
from uavgent.inner.references import WORLD, AnchoredReferences
from uavgent.intent import Intent
from uavgent.metrics import formation_error
from uavgent.middle.assignment import assign_groups, assign_slots, balanced_group_sizes

OffsetsFn = Callable[[str, int, float, float], np.ndarray]
"""``offsets(shape, n, spacing, altitude) -> (n, 3)`` formation generator, metres."""

__all__ = [
    "Decision",
    "Group",
    "Observation",
    "Plan",
    "RuleVerifier",
    "SupervisorConfig",
    "Verifier",
    "build_plan",
    "cluster_targets",
    "group_labels",
    "hold_plan",
    "local_reassignment",
    "rally_plan",
]


@dataclass(frozen=True)
class SupervisorConfig:
    """Supervisor settings (metres and seconds).

    Attributes
    ----------
    check_period : float
        Δt between checks (s).
    split_distance : float
        Targets of one group farther apart than this (single linkage) are split (m).
    merge_distance : float
        Groups whose targets come closer than this are merged (m); ``< split_distance``.
    cooldown : float
        Least time between two structural changes (split/merge) (s).
    formation_tolerance : float
        Reference shape error that triggers a correction, in units of the spacing.
    stuck_tolerance : float
        Formation error of the drones themselves, in units of the spacing, that triggers a
        correction when it did not shrink since the previous check.
    default_altitude : float
        Altitude above the anchor when the intent gives none (m).
    """

    check_period: float = 5.0
    split_distance: float = 25.0
    merge_distance: float = 12.0
    cooldown: float = 8.0
    formation_tolerance: float = 0.35
    stuck_tolerance: float = 1.0
    default_altitude: float = 10.0

    def __post_init__(self) -> None:
        if not self.check_period > 0:
            raise ValueError(f"check_period must be > 0 s, got {self.check_period}")
        if not 0 < self.merge_distance < self.split_distance:
            raise ValueError("need 0 < merge_distance < split_distance")


@dataclass(frozen=True)
class Group:
    """One drone group of a plan.

    Attributes
    ----------
    targets : tuple of int
        Target indices it tracks (empty: a world-anchored group).
    formation : str
    drones : (n,) int
        Drone indices.
    template : (n, 3) float, metres
        Formation offsets of the group, in the order of ``drones``.
    centre : (3,) float, metres
        World anchor of a world-anchored group (unused when tracking).
    """

    targets: tuple[int, ...]
    formation: str
    drones: np.ndarray
    template: np.ndarray
    centre: np.ndarray = field(default_factory=lambda: np.zeros(3))


@dataclass(frozen=True)
class Plan:
    """Groups and the references they induce."""

    groups: tuple[Group, ...]
    references: AnchoredReferences
    spacing: float

    def group_of_drone(self) -> np.ndarray:
        """(Na,) group index of each drone in the plan."""
        lab = np.full(self.references.n_drones, -1, dtype=np.int64)
        for g, grp in enumerate(self.groups):
            lab[grp.drones] = g
        return lab


@dataclass(frozen=True)
class Observation:
    """What a verifier sees at a check: sim time (s), positions (m) and the live references."""

    t: float
    drone_positions: np.ndarray
    target_positions: np.ndarray
    target_names: tuple[str, ...]
    references: AnchoredReferences


@dataclass(frozen=True)
class Decision:
    """Outcome of a check: ``correct`` or not, a one-line reason, findings and who decided."""

    correct: bool
    reason: str
    findings: dict = field(default_factory=dict)
    source: str = "rules"


class Verifier(Protocol):
    """Decides whether the swarm is consistent with the intent."""

    name: str

    def verify(self, intent: Intent, plan: Plan, obs: Observation, clusters) -> Decision:
        """Return the decision for this check."""
        ...


# -- target clustering ---------------------------------------------------------------------
def _components(points: np.ndarray, threshold: float) -> np.ndarray:
    if points.shape[0] == 1:
        return np.zeros(1, dtype=np.int64)
    adj = squareform(pdist(points[:, :2])) <= threshold
    return connected_components(adj, directed=False)[1]


def cluster_targets(
    target_positions: np.ndarray,
    previous: tuple[tuple[int, ...], ...],
    candidates: tuple[int, ...],
    split_distance: float,
    merge_distance: float,
) -> tuple[tuple[int, ...], ...]:
    """Partition the tracked targets into groups with hysteresis.

    A previous cluster is split into its components at ``split_distance`` (single linkage,
    horizontal distance); clusters are then merged when any of their targets come within
    ``merge_distance``.  With no previous clustering, the components at ``split_distance``.

    Parameters
    ----------
    target_positions : (Nb, 3) float, metres
    previous : tuple of tuple of int
        Clustering before this check (may be empty).
    candidates : tuple of int
        Targets that the intent tracks.
    """
    cand = [int(c) for c in candidates]
    if not cand:
        return ()
    prev = [tuple(c for c in s if c in cand) for s in previous]
    prev = [s for s in prev if s]
    seen = {c for s in prev for c in s}
    prev += [(c,) for c in cand if c not in seen]
    if not previous:
        prev = [tuple(cand)]
    pieces: list[tuple[int, ...]] = []
    for s in prev:
        lab = _components(target_positions[list(s)], split_distance)
        for k in np.unique(lab):
            pieces.append(tuple(int(s[i]) for i in np.flatnonzero(lab == k)))
    # merge pieces whose closest targets are within merge_distance
    n = len(pieces)
    adj = np.zeros((n, n), dtype=bool)
    for a in range(n):
        for b in range(a + 1, n):
            pa = target_positions[list(pieces[a]), :2]
            pb = target_positions[list(pieces[b]), :2]
            dmin = np.min(np.linalg.norm(pa[:, None] - pb[None], axis=2))
            adj[a, b] = adj[b, a] = dmin <= merge_distance
    lab = connected_components(adj, directed=False)[1] if n > 1 else np.zeros(n, dtype=int)
    merged = []
    for k in np.unique(lab):
        merged.append(tuple(sorted(c for i in np.flatnonzero(lab == k) for c in pieces[i])))
    merged.sort(key=lambda s: s[0])
    return tuple(merged)


# -- plans ---------------------------------------------------------------------------------
def _altitude(intent: Intent, config: SupervisorConfig) -> float:
    return float(intent.altitude) if intent.altitude is not None else config.default_altitude


def _formation_for(intent: Intent, targets: tuple[int, ...], names: tuple[str, ...]) -> str:
    """Formation of the group tracking ``targets``: the first group spec naming one of them."""
    for spec in intent.groups:
        if not spec.all_targets and any(names[t] in spec.targets for t in targets):
            return spec.formation or intent.formation
    for spec in intent.groups:
        if spec.all_targets:
            return spec.formation or intent.formation
    return intent.formation


def _requested_size(intent: Intent, targets: tuple[int, ...], names: tuple[str, ...]):
    for spec in intent.groups:
        if (
            spec.drones is not None
            and not spec.all_targets
            and set(spec.targets) == {names[t] for t in targets}
        ):
            return spec.drones
    return None


def tracked_targets(intent: Intent, names: tuple[str, ...]) -> tuple[int, ...]:
    """Indices of the targets an intent tracks."""
    out: list[int] = []
    for spec in intent.groups:
        if spec.all_targets:
            return tuple(range(len(names)))
        out += [names.index(t) for t in spec.targets if t in names]
    return tuple(sorted(set(out)))


def _group_sizes(intent, clusters, names, n_drones) -> np.ndarray:
    req = [_requested_size(intent, c, names) for c in clusters]
    sizes = balanced_group_sizes(n_drones, len(clusters))
    if any(r is not None for r in req):
        fixed = sum(r for r in req if r is not None)
        free = [i for i, r in enumerate(req) if r is None]
        if fixed > n_drones or (not free and fixed != n_drones):
            return sizes  # infeasible request: fall back to balanced, reason logged by caller
        rest = balanced_group_sizes(n_drones - fixed, len(free)) if free else []
        sizes = np.array([r if r is not None else 0 for r in req])
        for i, s in zip(free, rest, strict=True):
            sizes[i] = s
    return sizes


def build_plan(
    intent: Intent,
    clusters: tuple[tuple[int, ...], ...],
    drone_positions: np.ndarray,
    target_positions: np.ndarray,
    target_names: tuple[str, ...],
    config: SupervisorConfig,
    offsets: OffsetsFn = formation_offsets,
) -> Plan:
    """Tracking plan: one group per target cluster, balanced, slots by least travel.

    Parameters
    ----------
    clusters : tuple of tuple of int
        Target clusters, one group each.
    drone_positions : (Na, 3), target_positions : (Nb, 3) float, metres
    offsets : callable
        ``offsets(shape, n, spacing, altitude) -> (n, 3)`` formation generator (the
        embedded one, or a validated LLM one).
    """
    na = drone_positions.shape[0]
    alt = _altitude(intent, config)
    anchors = np.stack([target_positions[list(c)].mean(axis=0) for c in clusters])
    sizes = _group_sizes(intent, clusters, target_names, na)
    centres = anchors + np.array([0.0, 0.0, alt])
    labels = assign_groups(drone_positions, centres, balanced=True, sizes=sizes)
    offsets = np.zeros_like(drone_positions)
    anchor_index = np.zeros(na, dtype=np.int64)
    groups = []
    for g, c in enumerate(clusters):
        members = np.flatnonzero(labels == g)
        shape = _formation_for(intent, c, target_names)
        template = (
            formation_offsets(shape, members.size, intent.spacing, alt)
            if members.size
            else np.zeros((0, 3))
        )
        perm = assign_slots(drone_positions[members], anchors[g] + template)
        offsets[members] = template[perm]
        anchor_index[members] = g
        groups.append(Group(tuple(c), shape, members, template[perm]))
    refs = AnchoredReferences.tracking(offsets, anchor_index, tuple(tuple(c) for c in clusters))
    return Plan(tuple(groups), refs, float(intent.spacing))


def world_plan(
    intent: Intent,
    centre: np.ndarray,
    formation: str,
    drone_positions: np.ndarray,
    config: SupervisorConfig,
    offsets: OffsetsFn = formation_offsets,
) -> Plan:
    """One world-anchored group of all drones in ``formation`` about ``centre`` (3,) m."""
    na = drone_positions.shape[0]
    alt = _altitude(intent, config)
    c = np.array([centre[0], centre[1], 0.0])
    template = offsets(formation, na, intent.spacing, alt)
    perm = assign_slots(drone_positions, c + template)
    refs = AnchoredReferences(
        template[perm], np.full(na, WORLD, dtype=np.int64), np.tile(c, (na, 1))
    )
    grp = Group((), formation, np.arange(na), template[perm], c)
    return Plan((grp,), refs, float(intent.spacing))


def rally_plan(
    intent: Intent,
    location: np.ndarray,
    drone_positions: np.ndarray,
    config: SupervisorConfig,
    offsets: OffsetsFn = formation_offsets,
) -> Plan:
    """All drones take the ``on_detect`` formation around a detected ``location`` (3,) m."""
    shape = intent.on_detect or "circle"
    return world_plan(intent, location, shape, drone_positions, config, offsets)


def hold_plan(plan: Plan, target_positions: np.ndarray) -> Plan:
    """Freeze every group where its anchor is now: world anchors, same offsets (stop tracking)."""
    refs = plan.references
    anchors = refs.anchor_positions(target_positions)
    held = AnchoredReferences(
        refs.offsets.copy(), np.full(refs.n_drones, WORLD, dtype=np.int64), anchors
    )
    groups = tuple(
        Group(
            g.targets,
            g.formation,
            g.drones,
            g.template,
            anchors[g.drones[0]] if g.drones.size else np.zeros(3),
        )
        for g in plan.groups
    )
    return Plan(groups, held, plan.spacing)


def group_labels(refs: AnchoredReferences) -> np.ndarray:
    """(Na,) anchor index of every drone: its live group (-1: world anchor)."""
    return np.asarray(refs.anchor_index, dtype=np.int64)


# -- inner-layer local reassignment ----------------------------------------------------------
def local_reassignment(
    refs: AnchoredReferences,
    drone_positions: np.ndarray,
    target_positions: np.ndarray,
    radius: float,
    threshold: float,
    max_offset: float,
) -> tuple[AnchoredReferences, list[tuple[int, tuple[int, ...], int]]]:
    """Re-anchor drones of diverging target sets to their nearest observed target.

    A drone anchored to a set of targets whose spread exceeds ``threshold`` (m) switches to
    the nearest target within its observation ``radius`` (m).  Its reference is kept where it
    is (the offset becomes the reference minus that target) with the horizontal offset
    clipped to ``max_offset`` (m), so the drone migrates towards the target it now follows.

    Returns
    -------
    references : AnchoredReferences
    moves : list of (drone, old target set, new target)
    """
    sets = refs.anchor_sets
    if not sets:
        return refs, []
    spread = []
    for s in sets:
        pts = target_positions[list(s), :2]
        spread.append(float(pdist(pts).max()) if len(s) > 1 else 0.0)
    diverged = np.flatnonzero(np.asarray(spread) > threshold)
    if diverged.size == 0:
        return refs, []
    idx = np.asarray(refs.anchor_index)
    movers = np.flatnonzero(np.isin(idx, diverged))
    if movers.size == 0:
        return refs, []
    pr = refs.positions(target_positions)
    new_sets = list(sets)
    new_idx = idx.copy()
    new_off = refs.offsets.copy()
    moves = []
    for i in movers:
        cand = list(sets[idx[i]])
        d = np.linalg.norm(target_positions[cand] - drone_positions[i], axis=1)
        seen = d <= radius
        if not seen.any():
            continue  # observes none of its targets: keeps its anchor until the next check
        tgt = cand[int(np.argmin(np.where(seen, d, np.inf)))]
        key = (tgt,)
        if key not in new_sets:
            new_sets.append(key)
        off = pr[i] - target_positions[tgt]
        h = np.linalg.norm(off[:2])
        if h > max_offset:
            off[:2] *= max_offset / h
        new_idx[i] = new_sets.index(key)
        new_off[i] = off
        moves.append((int(i), tuple(sets[idx[i]]), int(tgt)))
    return AnchoredReferences(new_off, new_idx, refs.world_points.copy(), tuple(new_sets)), moves


# -- the deterministic verifier ---------------------------------------------------------------
@dataclass
class RuleVerifier:
    """Numeric consistency check of the swarm against the intent (embedded default).

    Checks, in order: the target grouping against the clustering of the tracked targets,
    group balance, the reference formation of each group against its template, and
    formation errors of the drones that are not shrinking.  Deviations under the tolerances
    are "small numeric deviations" and do not trigger revision.
    """

    config: SupervisorConfig
    name: str = "rules"
    _last_rmse: dict = field(default_factory=dict)

    def verify(self, intent: Intent, plan: Plan, obs: Observation, clusters) -> Decision:
        """Decide ``correct`` or ``consistent`` for this check (see class docstring)."""
        names = obs.target_names
        tol = self.config.formation_tolerance * plan.spacing
        refs = obs.references
        findings: dict = {}
        if intent.mode == "track":
            live = {
                tuple(s)
                for s in refs.anchor_sets
                if np.any(np.asarray(refs.anchor_index) == refs.anchor_sets.index(s))
            }
            findings["clusters"] = [[names[t] for t in c] for c in clusters]
            findings["groups"] = [[names[t] for t in s] for s in sorted(live)]
            if set(map(tuple, clusters)) != live:
                return Decision(True, self._grouping_reason(clusters, live, names), findings)
            idx = np.asarray(refs.anchor_index)
            sizes = [int(np.count_nonzero(idx == refs.anchor_sets.index(c))) for c in clusters]
            findings["sizes"] = sizes
            if max(sizes) - min(sizes) > 1 and all(
                _requested_size(intent, c, names) is None for c in clusters
            ):
                sz = "/".join(map(str, sizes))
                return Decision(True, f"group sizes {sz} are unbalanced", findings)
        # reference shape against the template of each planned group
        pr = refs.positions(obs.target_positions)
        rmse_ref, rmse_pos = [], []
        for g, grp in enumerate(plan.groups):
            if grp.drones.size == 0:
                continue
            tmpl = grp.template
            e_ref = formation_error(pr[grp.drones], tmpl, shape_only=True).rms
            e_pos = formation_error(obs.drone_positions[grp.drones], tmpl, shape_only=True).rms
            rmse_ref.append(round(e_ref, 3))
            rmse_pos.append(round(e_pos, 3))
            if e_ref > tol:
                findings.update(reference_rmse_m=rmse_ref)
                return Decision(
                    True,
                    f"group {g + 1} ({grp.formation}) is distorted: reference RMSE "
                    f"{e_ref:.1f} m > {tol:.1f} m",
                    findings,
                )
            last = self._last_rmse.get(g)
            if (
                e_pos > self.config.stuck_tolerance * plan.spacing
                and last is not None
                and (e_pos > 0.9 * last)
            ):
                self._last_rmse.clear()
                findings.update(formation_rmse_m=rmse_pos)
                return Decision(
                    True,
                    f"group {g + 1} ({grp.formation}) is not converging: RMSE {e_pos:.1f} m",
                    findings,
                )
            self._last_rmse[g] = e_pos
        findings.update(formation_rmse_m=rmse_pos)
        shapes = ", ".join(sorted({g.formation for g in plan.groups}))
        return Decision(False, f"{shapes} matches the request", findings)

    @staticmethod
    def _grouping_reason(clusters, live, names) -> str:
        def fmt(sets) -> str:
            return " | ".join("+".join(names[t] for t in s) for s in sorted(sets))

        want, have = set(map(tuple, clusters)), set(live)
        if any(len(s) > 1 and s not in want for s in have) and len(want) > len(have):
            verb = "targets diverged"
        elif len(want) < len(have):
            verb = "targets reconverged"
        else:
            verb = "drone groups do not match the targets"
        return f"{verb}: targets are grouped {fmt(want)} but drones track {fmt(have)}"

"""Plans of the middle layer: drone groups, their formation templates and the references
they induce, one planner per mode (paper §3.2).

* track: :func:`cluster_targets` (split / merge with hysteresis) then :func:`build_plan`
  (one balanced group per target cluster, slots by least travel);
* stationary: :func:`world_plan` (one world-anchored formation) or :func:`hold_plan`
  (freeze every group where it is);
* search: :func:`rally_plan` (the ``on_detect`` formation at a detection); waypoints come
  from :class:`~uavgent.middle.search.SearchPlanner`.

Each group's template is built at the intent's ``spacing``, or, when the intent has a
``formation_size``, at the spacing that gives that size for the group's drone count
(:func:`group_spacing`).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np
from scipy.spatial.distance import pdist, squareform

from uavgent.formations import formation_offsets, spacing_for_size
from uavgent.inner.graph import dense_components, edge_components
from uavgent.inner.references import WORLD, AnchoredReferences
from uavgent.intent import Intent
from uavgent.middle.assignment import assign_groups, assign_slots, balanced_group_sizes

if TYPE_CHECKING:
    from uavgent.middle.supervisor import SupervisorConfig

OffsetsFn = Callable[[str, int, float, float], np.ndarray]
"""``offsets(shape, n, spacing, altitude) -> (n, 3)`` formation generator, metres."""

__all__ = [
    "Group",
    "OffsetsFn",
    "Plan",
    "build_plan",
    "cluster_targets",
    "group_spacing",
    "hold_plan",
    "rally_plan",
    "requested_size",
    "tracked_targets",
    "world_plan",
]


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
    spacing : float, metres, or None
        Neighbour spacing the template was built at (derived from the intent's
        ``formation_size`` when it has one); None: the plan's spacing.
    """

    targets: tuple[int, ...]
    formation: str
    drones: np.ndarray
    template: np.ndarray
    centre: np.ndarray = field(default_factory=lambda: np.zeros(3))
    spacing: float | None = None


@dataclass(frozen=True)
class Plan:
    """Groups and the references they induce.

    ``spacing`` (metres) is the smallest spacing of its groups (the intent's spacing, or
    the ones derived from its ``formation_size``); each group keeps its own in
    :attr:`Group.spacing`.
    """

    groups: tuple[Group, ...]
    references: AnchoredReferences
    spacing: float

    def group_spacing(self, g: int) -> float:
        """Spacing (metres) of group ``g``'s template (the plan's when the group has none)."""
        s = self.groups[g].spacing
        return self.spacing if s is None else s

    def group_of_drone(self) -> np.ndarray:
        """(Na,) group index of each drone in the plan."""
        lab = np.full(self.references.n_drones, -1, dtype=np.int64)
        for g, grp in enumerate(self.groups):
            lab[grp.drones] = g
        return lab


# -- target clustering ---------------------------------------------------------------------
def _planar_distance(a: list[float], b: list[float]) -> float:
    """Horizontal distance (m) of two points: ``pdist``'s and ``np.linalg.norm``'s number
    (the root of ``dx*dx + dy*dy``, summed in this order; NaN stays NaN)."""
    dx = a[0] - b[0]
    dy = a[1] - b[1]
    return math.sqrt(dx * dx + dy * dy)


def _components(points: np.ndarray, threshold: float) -> np.ndarray:
    if points.shape[0] == 1:
        return np.zeros(1, dtype=np.int64)
    if points.dtype != np.float64 or points.ndim != 2:
        adj = squareform(pdist(points[:, :2])) <= threshold
        return dense_components(adj)[1]
    xy = points[:, :2].tolist()
    n = len(xy)
    pairs = [
        (a, b)
        for a in range(n)
        for b in range(a + 1, n)
        if _planar_distance(xy[a], xy[b]) <= threshold
    ]
    return edge_components(n, [a for a, _ in pairs], [b for _, b in pairs])[1]


def _pieces_meet(
    target_positions: np.ndarray, pa: tuple[int, ...], pb: tuple[int, ...], d: float
) -> bool:
    """Whether the closest targets of ``pa`` and ``pb`` are within ``d`` (m) horizontally:
    ``np.min`` of the pairwise norms ``<= d`` (a NaN distance makes the minimum NaN: False)."""
    if target_positions.dtype != np.float64 or target_positions.ndim != 2:
        xa = target_positions[list(pa), :2]
        xb = target_positions[list(pb), :2]
        return bool(np.min(np.linalg.norm(xa[:, None] - xb[None], axis=2)) <= d)
    xa = target_positions[list(pa), :2].tolist()
    xb = target_positions[list(pb), :2].tolist()
    dist = [_planar_distance(u, v) for u in xa for v in xb]
    if any(math.isnan(x) for x in dist):
        return False
    return min(dist) <= d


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
        labs = _components(target_positions[list(s)], split_distance).tolist()
        for k in sorted(set(labs)):  # np.unique's order; members in index order
            pieces.append(tuple(int(s[i]) for i, lk in enumerate(labs) if lk == k))
    # merge pieces whose closest targets are within merge_distance
    n = len(pieces)
    meet = [
        (a, b)
        for a in range(n)
        for b in range(a + 1, n)
        if _pieces_meet(target_positions, pieces[a], pieces[b], merge_distance)
    ]
    lab = (
        edge_components(n, [a for a, _ in meet], [b for _, b in meet])[1]
        if n > 1
        else np.zeros(n, dtype=int)
    )
    merged = []
    labs = lab.tolist()
    for k in sorted(set(labs)):
        merged.append(tuple(sorted(c for i, lk in enumerate(labs) if lk == k for c in pieces[i])))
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


def requested_size(intent: Intent, targets: tuple[int, ...], names: tuple[str, ...]):
    """Drones the intent asks for the group tracking exactly ``targets`` (None: any)."""
    for spec in intent.groups:
        if (
            spec.drones is not None
            and not spec.all_targets
            and set(spec.targets) == {names[t] for t in targets}
        ):
            return spec.drones
    return None


def group_spacing(intent: Intent, shape: str, n: int) -> float:
    """Spacing (metres) of a group of ``n`` drones in ``shape`` under ``intent``.

    ``intent.spacing``, or with a ``formation_size`` the spacing that gives that size
    (:func:`uavgent.formations.spacing_for_size`); a group of fewer than two drones has no
    size and keeps ``intent.spacing``.

    Raises
    ------
    FormationError
        The size kind does not fit ``shape`` (:func:`uavgent.intent.check_intent` reports it
        before any plan is built).
    """
    size = intent.formation_size
    if size is None or n < 2:
        return float(intent.spacing)
    return float(spacing_for_size(shape, n, size))


def _plan_spacing(intent: Intent, groups: list[Group]) -> float:
    """The smallest spacing of the groups with two or more drones (else the intent's)."""
    sized = [g.spacing for g in groups if g.spacing is not None and g.drones.size >= 2]
    return float(min(sized)) if sized else float(intent.spacing)


def tracked_targets(intent: Intent, names: tuple[str, ...]) -> tuple[int, ...]:
    """Indices of the targets an intent tracks."""
    out: list[int] = []
    for spec in intent.groups:
        if spec.all_targets:
            return tuple(range(len(names)))
        out += [names.index(t) for t in spec.targets if t in names]
    return tuple(sorted(set(out)))


def _group_sizes(intent, clusters, names, n_drones) -> np.ndarray:
    req = [requested_size(intent, c, names) for c in clusters]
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
    drone_offsets = np.zeros_like(drone_positions)
    anchor_index = np.zeros(na, dtype=np.int64)
    groups = []
    for g, c in enumerate(clusters):
        members = np.flatnonzero(labels == g)
        shape = _formation_for(intent, c, target_names)
        spacing = group_spacing(intent, shape, members.size)
        template = offsets(shape, members.size, spacing, alt) if members.size else np.zeros((0, 3))
        perm = assign_slots(drone_positions[members], anchors[g] + template)
        drone_offsets[members] = template[perm]
        anchor_index[members] = g
        groups.append(Group(tuple(c), shape, members, template[perm], spacing=spacing))
    refs = AnchoredReferences.tracking(
        drone_offsets, anchor_index, tuple(tuple(c) for c in clusters)
    )
    return Plan(tuple(groups), refs, _plan_spacing(intent, groups))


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
    spacing = group_spacing(intent, formation, na)
    template = offsets(formation, na, spacing, alt)
    perm = assign_slots(drone_positions, c + template)
    refs = AnchoredReferences(
        template[perm], np.full(na, WORLD, dtype=np.int64), np.tile(c, (na, 1))
    )
    grp = Group((), formation, np.arange(na), template[perm], c, spacing=spacing)
    return Plan((grp,), refs, _plan_spacing(intent, [grp]))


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


def hold_plan(plan: Plan, target_positions: np.ndarray, altitude: float | None = None) -> Plan:
    """Freeze every group where its anchor is now: world anchors, same offsets (stop tracking).

    ``altitude`` (m), when given, moves each group's formation so that its mean reference
    height is there ("stay put at 20 m"): the same shape and place, a new height.
    """
    refs = plan.references
    anchors = refs.anchor_positions(target_positions)
    offsets = refs.offsets.copy()
    if altitude is not None:
        for g in plan.groups:
            if g.drones.size and offsets.shape[1] == 3:
                mean_z = float(np.mean(anchors[g.drones, 2] + offsets[g.drones, 2]))
                offsets[g.drones, 2] += float(altitude) - mean_z
    held = AnchoredReferences(offsets, np.full(refs.n_drones, WORLD, dtype=np.int64), anchors)
    groups = tuple(
        Group(
            g.targets,
            g.formation,
            g.drones,
            g.template,
            anchors[g.drones[0]] if g.drones.size else np.zeros(3),
            spacing=g.spacing,
        )
        for g in plan.groups
    )
    return Plan(groups, held, plan.spacing)

"""The check of the middle layer: is the swarm consistent with the intent? (paper eq. 3)

A :class:`Verifier` sees an :class:`Observation` and answers with a :class:`Decision`:
its :class:`DecisionKind` says what was found (consistent, a grouping, balance or shape
problem, a stuck group, a cleared search region, an LLM's request), ``reason`` says it to
a person.  Code acts on ``kind`` only; ``reason`` is for the log.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import StrEnum
from typing import TYPE_CHECKING, Protocol

import numpy as np

from uavgent.backend import Backend
from uavgent.inner.references import AnchoredReferences
from uavgent.intent import Intent
from uavgent.metrics import formation_error
from uavgent.middle.plans import requested_size

if TYPE_CHECKING:
    from uavgent.middle.plans import Plan
    from uavgent.middle.supervisor import SupervisorConfig

__all__ = ["Decision", "DecisionKind", "Observation", "RuleVerifier", "Verifier"]


class DecisionKind(StrEnum):
    """What a check found."""

    CONSISTENT = "consistent"
    """Nothing to correct (small numeric deviations included)."""
    DEFERRED = "deferred"
    """A regrouping is due but the cooldown since the last one has not passed."""
    GROUPING = "grouping"
    """Drone groups do not match the clustering of the targets (split or merge due)."""
    BALANCE = "balance"
    """Group sizes differ by more than one drone with no sizes requested."""
    DISTORTED = "distorted"
    """A group's references no longer form its template."""
    STUCK = "stuck"
    """A group's drones are far from their formation and not converging."""
    REGION_CLEARED = "region_cleared"
    """The search region is cleared without a detection: expand it."""
    REVISION_REQUESTED = "revision_requested"
    """An LLM verifier asks for a revision the numeric checks did not find."""
    DRONE_LOST = "drone_lost"
    """Drones failed (no state message) or are stuck: dropped from the plan, the rest re-form
    (decided by the supervisor itself, :mod:`uavgent.middle.faults`)."""

    @property
    def needs_correction(self) -> bool:
        """True when the supervisor must re-plan."""
        return self not in (DecisionKind.CONSISTENT, DecisionKind.DEFERRED)


#: Numeric findings that call for a correction (an LLM "consistent" cannot overrule them
#: while they are in the verifier's veto set).
NUMERIC_FINDINGS: frozenset[DecisionKind] = frozenset(
    {DecisionKind.GROUPING, DecisionKind.BALANCE, DecisionKind.DISTORTED, DecisionKind.STUCK}
)


@dataclass(frozen=True)
class Observation:
    """What a verifier sees at a check.

    Attributes
    ----------
    t : float
        Sim time of the check (s).
    drone_positions : (Na, 3) float, metres
    target_positions : (Nb, 3) float, metres
        Target estimates.
    target_names : tuple of str
    references : AnchoredReferences
        The live references of the inner loop.
    """

    t: float
    drone_positions: np.ndarray
    target_positions: np.ndarray
    target_names: tuple[str, ...]
    references: AnchoredReferences


@dataclass(frozen=True)
class Decision:
    """Outcome of a check: what was found (``kind``), why (``reason``), findings, who decided."""

    kind: DecisionKind
    reason: str
    findings: dict = field(default_factory=dict)
    source: Backend | str = Backend.RULES

    @property
    def correct(self) -> bool:
        """True when the supervisor must correct the swarm."""
        return self.kind.needs_correction


class Verifier(Protocol):
    """Decides whether the swarm is consistent with the intent.

    ``backend`` says who decides; anything but :attr:`Backend.RULES` runs in the
    background in a ``realtime`` run.
    """

    backend: Backend

    def verify(self, intent: Intent, plan: Plan, obs: Observation, clusters) -> Decision:
        """Return the decision for this check."""
        ...


@dataclass
class RuleVerifier:
    """Numeric consistency check of the swarm against the intent (embedded default).

    Checks, in order: the target grouping against the clustering of the tracked targets,
    group balance, the reference formation of each group against its template, and
    formation errors of the drones that are not shrinking since the previous check (the
    verifier keeps each group's last error, so one instance must serve a whole run).
    Deviations under the tolerances are "small numeric deviations" and do not trigger
    revision.
    """

    config: SupervisorConfig
    backend: Backend = Backend.RULES
    _last_rmse: dict = field(default_factory=dict)

    @property
    def name(self) -> str:
        """Display name of the backend."""
        return self.backend.value

    def verify(self, intent: Intent, plan: Plan, obs: Observation, clusters) -> Decision:
        """Decide ``correct`` or ``consistent`` for this check (see class docstring)."""
        names = obs.target_names
        refs = obs.references
        findings: dict = {}
        if intent.mode == "track":
            idx = np.asarray(refs.anchor_index)
            live = {tuple(s) for s in refs.anchor_sets if np.any(idx == refs.anchor_sets.index(s))}
            findings["clusters"] = [[names[t] for t in c] for c in clusters]
            findings["groups"] = [[names[t] for t in s] for s in sorted(live)]
            if set(map(tuple, clusters)) != live:
                reason = _grouping_reason(clusters, live, names)
                return Decision(DecisionKind.GROUPING, reason, findings)
            sizes = [int(np.count_nonzero(idx == refs.anchor_sets.index(c))) for c in clusters]
            findings["sizes"] = sizes
            if max(sizes) - min(sizes) > 1 and all(
                requested_size(intent, c, names) is None for c in clusters
            ):
                sz = "/".join(map(str, sizes))
                return Decision(DecisionKind.BALANCE, f"group sizes {sz} are unbalanced", findings)
        # reference shape against the template of each planned group
        pr = refs.positions(obs.target_positions)
        rmse_ref, rmse_pos = [], []
        for g, grp in enumerate(plan.groups):
            if grp.drones.size == 0:
                continue
            tmpl = grp.template
            tol = self.config.formation_tolerance * plan.group_spacing(g)
            e_ref = formation_error(pr[grp.drones], tmpl, shape_only=True).rms
            e_pos = formation_error(obs.drone_positions[grp.drones], tmpl, shape_only=True).rms
            rmse_ref.append(round(e_ref, 3))
            rmse_pos.append(round(e_pos, 3))
            if e_ref > tol:
                findings.update(reference_rmse_m=rmse_ref)
                return Decision(
                    DecisionKind.DISTORTED,
                    f"group {g + 1} ({grp.formation}) is distorted: reference RMSE "
                    f"{e_ref:.1f} m > {tol:.1f} m",
                    findings,
                )
            last = self._last_rmse.get(g)
            if (
                e_pos > self.config.stuck_tolerance * plan.group_spacing(g)
                and last is not None
                and (e_pos > 0.9 * last)
            ):
                self._last_rmse.clear()
                findings.update(formation_rmse_m=rmse_pos)
                return Decision(
                    DecisionKind.STUCK,
                    f"group {g + 1} ({grp.formation}) is not converging: RMSE {e_pos:.1f} m",
                    findings,
                )
            self._last_rmse[g] = e_pos
        findings.update(formation_rmse_m=rmse_pos)
        shapes = ", ".join(sorted({g.formation for g in plan.groups}))
        return Decision(DecisionKind.CONSISTENT, f"{shapes} matches the request", findings)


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

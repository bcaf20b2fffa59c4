"""World state and the inner-loop step (paper eqs. 5-7).

Drones are disturbed single integrators ``dp_i/dt = sat(u_i) + d_i`` (eq. 6) driven by the
edge-error law on the radius graph (eq. 5); targets follow their scripts (eq. 7).

Explicit Euler on ``dp~/dt = -k E_a E_a^T p~`` is stable only for ``k h λ_max < 2``, and
``λ_max`` grows with node degree.  The radius graph is recomputed exactly at every sub-step, and
at every sub-step its Gershgorin bound ``λ̄ >= λ_max`` sets the size of that sub-step: the
rest of the step is split into ``ceil(k · rest · λ̄ / stability)`` equal parts and the first
is taken (:func:`substep_count`), so ``k h λ_max <= stability`` holds at *every* sub-step, also
when the swarm closes into a denser graph within the step (``stability = 1`` keeps every
sub-step monotone).  The sizes taken are reported (:attr:`StepInfo.substep_sizes`): the theory
monitor's bound is the one exact for this discretisation
(:class:`uavgent.theory.bounds.DiscreteBound`).

When a separation distance, an altitude band or a geofence is set, the nominal velocity of each
sub-step goes through the separation safety filter (:mod:`uavgent.inner.safety`): a per-drone
control-barrier-function QP on local data that keeps every pair ``>= d_safe`` apart and every
drone inside its band / box at every sub-step (no position is ever clamped).

Faults are part of the world (:class:`Faults`, carried by :class:`WorldState`): a failed drone
neither moves with the swarm nor appears as anybody's neighbour (it descends to the ground),
a frozen one stays where it is but is still sensed (the safety filter keeps the others apart
from it), a drone with a communication loss hears no neighbour (its row and column of the
graph are empty; it flies on its own reference by GPS), a hidden target is in no drone's
graph.  :func:`sense` is what the sensors deliver to the supervisor: no state message from a
failed drone, no estimate of a hidden target, Gaussian noise on the others' estimates.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field, replace
from enum import StrEnum
from functools import partial
from typing import Literal

import numpy as np

from uavgent._arrays import as_points
from uavgent.inner.controller import (
    degree_normalise,
    normalised_degree_bound,
    saturate,
    swarm_control,
)
from uavgent.inner.disturbance import Disturbance, NoDisturbance
from uavgent.inner.fast import step as fs
from uavgent.inner.graph import RadiusGraph, degree_bound, radius_graph
from uavgent.inner.references import AnchoredReferences
from uavgent.inner.safety import SafetyParams, barrier_rate, safety_filter
from uavgent.inner.targets import TargetScript

__all__ = [
    "FAIL_DESCENT_SPEED",
    "DroneLimits",
    "Faults",
    "InnerLoop",
    "InnerLoopConfig",
    "Integrator",
    "Readings",
    "SafetyTotals",
    "StepInfo",
    "WorldState",
    "degree_signature",
    "edge_signature",
    "hold_pieces",
    "largest_stable_gain",
    "sense",
    "substep_count",
]

Backend = Literal["auto", "numpy", "numba"]


class Integrator(StrEnum):
    """How the inner loop turns eq. 5 into motion.

    * ``SUBSTEP``: explicit Euler, sub-stepped until stable at every sub-step -- an idealised
      continuous-time controller (any ``dt`` is stable);
    * ``ZOH``: each drone computes eq. 5 at ``control_rate`` Hz and holds it (zero-order hold);
      the single-integrator physics under the held input is exact.  A real drone: with many
      neighbours the loop is stiff and unstable once ``k λ_max / control_rate >= 2``.
    """

    SUBSTEP = "substep"
    ZOH = "zoh"


_AUTO_NUMBA_MIN_DRONES = 400
FAIL_DESCENT_SPEED = 2.0
"""Speed (m/s) at which a failed drone descends to the ground (z = 0)."""


@dataclass(frozen=True)
class DroneLimits:
    """Physical limits of a drone; all off by default (the theory assumes none).

    Attributes
    ----------
    max_speed : float or None
        Saturation of ``||u_i||`` in m/s.
    altitude_band : (float, float) or None
        Allowed ``(z_min, z_max)`` in metres, ``0 <= z_min < z_max``; kept by the safety
        filter (a barrier on each wall), never by clamping positions.
    d_safe : float or None
        Least distance (m) between two drones, kept by the safety filter at every sub-step.
        Scenario files default to 0.5 m; None: no separation constraint.
    geofence : ((d,) floats, (d,) floats) or None
        Lower and upper corners (m) of a box every drone stays in (safety filter).
    """

    max_speed: float | None = None
    altitude_band: tuple[float, float] | None = None
    d_safe: float | None = None
    geofence: tuple[tuple[float, ...], tuple[float, ...]] | None = None

    def __post_init__(self) -> None:
        if self.max_speed is not None and not (
            math.isfinite(self.max_speed) and self.max_speed > 0
        ):
            raise ValueError(f"max_speed must be a positive number of m/s, got {self.max_speed}")
        if self.altitude_band is not None:
            lo, hi = self.altitude_band
            if not (math.isfinite(lo) and math.isfinite(hi) and 0 <= lo < hi):
                raise ValueError(
                    f"altitude_band must be (z_min, z_max) with 0 <= z_min < z_max (m), got "
                    f"{self.altitude_band}"
                )
        if self.d_safe is not None and not (math.isfinite(self.d_safe) and self.d_safe > 0):
            raise ValueError(f"d_safe must be a positive number of metres, got {self.d_safe}")
        if self.geofence is not None:
            lo, hi = (np.asarray(c, dtype=float) for c in self.geofence)
            if not (
                lo.ndim == 1
                and lo.shape == hi.shape
                and 1 <= lo.size <= 3
                and np.all(np.isfinite(lo) & np.isfinite(hi))
                and np.all(lo < hi)
            ):
                raise ValueError(
                    f"geofence must be (lower corner, upper corner) with lower < upper on "
                    f"every axis (m), got {self.geofence}"
                )

    @property
    def filtered(self) -> bool:
        """Whether the safety filter has anything to enforce."""
        return (
            self.d_safe is not None or self.altitude_band is not None or self.geofence is not None
        )

    def walls(self, dim: int) -> tuple[np.ndarray, np.ndarray]:
        """Lower and upper walls (3,) in metres (``∓inf`` where none) for ``dim``-D drones."""
        lo, hi = np.full(3, -np.inf), np.full(3, np.inf)
        if self.geofence is not None:
            g_lo, g_hi = (np.asarray(c, dtype=float) for c in self.geofence)
            if g_lo.size != dim:
                raise ValueError(f"geofence is {g_lo.size}-D but the drones {dim}-D")
            lo[:dim], hi[:dim] = g_lo, g_hi
        if self.altitude_band is not None:
            if dim < 3:
                raise ValueError(f"an altitude band needs 3-D drones, got {dim}-D")
            lo[2] = max(lo[2], self.altitude_band[0])
            hi[2] = min(hi[2], self.altitude_band[1])
            if not lo[2] < hi[2]:
                raise ValueError("the altitude band and the geofence do not overlap")
        return lo, hi


@dataclass(frozen=True)
class InnerLoopConfig:
    """Settings of the inner loop.

    Attributes
    ----------
    radius : float
        Observation radius ``r`` (m).
    gain : float
        Controller gain ``k`` (1/s).
    dt : float
        Step of the simulation (s); sub-stepped automatically for stability.
    limits : DroneLimits
    backend : {"auto", "numpy", "numba"}
        ``numpy``: KD-tree graph each sub-step; ``numba``: compiled Verlet-list kernel;
        ``auto``: numba from a few hundred drones up.
    skin : float or None
        Verlet skin (m) of the numba backend; None re-chooses it at every rebuild from a
        cost model (``VerletList(adaptive=True)``).
    stability : float
        Largest ``k h λ̄`` allowed per sub-step (explicit Euler is stable below 2).
    track_gps : bool
        Also give target-anchored drones a virtual GPS edge to their reference (the
        supervisor broadcasts target estimates).  Off: only targets within ``r`` anchor them,
        as in the paper.
    feedforward : bool
        Add the reference velocity ``dp^r_i/dt`` (known on board from the broadcast target
        estimates) to ``u_i``, removing the tracking lag ``~ v / k`` of eq. 5 behind moving
        targets.  Off by default: eq. 5 as written in the paper.
    max_substeps : int
        Refuse (with an error) a step needing more sub-steps than this.
    integrator : Integrator
        ``substep`` (default: explicit Euler, stable sub-steps) or ``zoh`` (eq. 5 sampled at
        ``control_rate`` and held).
    control_rate : float
        Rate (Hz) at which each drone computes its control under ``zoh``.
    degree_normalised : bool
        Divide each drone's eq. 5 input by ``1 + deg_i`` (:mod:`uavgent.inner.controller`):
        stable at any density for ``k < control_rate``.  Off: the paper's law.
    safety_rate : float
        Barrier rate ``α`` (1/s) of the safety filter: a pair (or wall) may close in at most
        ``α`` times its barrier value; limited to ``1 / h`` per sub-step of ``h`` s, which
        makes the filter exact in discrete time (:mod:`uavgent.inner.safety`).
    """

    radius: float = 10.0
    gain: float = 1.0
    dt: float = 0.05
    limits: DroneLimits = field(default_factory=DroneLimits)
    backend: Backend = "auto"
    skin: float | None = None
    stability: float = 1.0
    track_gps: bool = False
    feedforward: bool = False
    max_substeps: int = 100_000
    safety_rate: float = 10.0
    safety_swirl: float = 1.0
    integrator: Integrator = Integrator.SUBSTEP
    control_rate: float = 50.0
    degree_normalised: bool = False

    def __post_init__(self) -> None:
        try:
            object.__setattr__(self, "integrator", Integrator(self.integrator))
        except ValueError:
            raise ValueError(
                f"integrator must be 'substep' or 'zoh', got {self.integrator!r}"
            ) from None
        if not (math.isfinite(self.control_rate) and self.control_rate > 0):
            raise ValueError(
                f"control_rate must be a positive number of Hz, got {self.control_rate}"
            )
        for name in ("radius", "gain", "dt", "safety_rate"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v > 0):
                raise ValueError(f"{name} must be a positive finite number, got {v}")
        if not (0 < self.stability < 2):
            raise ValueError(f"stability must be in (0, 2), got {self.stability}")
        if self.backend not in ("auto", "numpy", "numba"):
            raise ValueError(f"backend must be auto, numpy or numba, got {self.backend!r}")


def _frozen_points(x: np.ndarray, name: str) -> np.ndarray:
    """A read-only copy of ``x`` validated by :func:`uavgent._arrays.as_points`."""
    a = as_points(x, name).copy()
    a.setflags(write=False)
    return a


def _mask(x: np.ndarray | None, n: int, name: str, dtype: type = bool) -> np.ndarray:
    a = np.zeros(n, dtype=dtype) if x is None else np.asarray(x, dtype=dtype).copy()
    if a.shape != (n,):
        raise ValueError(f"{name} must have shape ({n},), got {a.shape}")
    a.setflags(write=False)
    return a


@dataclass(frozen=True)
class Faults:
    """Faults in force in the world (scenario ``[[faults]]`` events applied by the run).

    Attributes
    ----------
    failed : (Na,) bool
        Drones that failed: no more state messages, not in any neighbour graph or safety
        filter, descending at :data:`FAIL_DESCENT_SPEED` to ``z = 0``.
    frozen : (Na,) bool
        Drones stuck in place (velocity 0); still sensed and still reporting.
    deaf : (Na,) bool
        Drones with a communication loss: no neighbour edges either way; a GPS edge to their
        own reference.
    hidden : (Nb,) bool
        Targets no sensor sees (no graph edges, no estimate).
    noise_std : (Nb,) float
        Standard deviation (m) of the Gaussian noise on each target's estimate.
    """

    failed: np.ndarray
    frozen: np.ndarray
    deaf: np.ndarray
    hidden: np.ndarray
    noise_std: np.ndarray

    @classmethod
    def none(cls, n_drones: int, n_targets: int) -> Faults:
        """No fault for ``n_drones`` drones and ``n_targets`` targets."""
        z = np.zeros(n_drones, dtype=bool)
        return cls(z, z, z, np.zeros(n_targets, dtype=bool), np.zeros(n_targets))

    def __post_init__(self) -> None:
        na, nb = np.shape(self.failed)[0], np.shape(self.hidden)[0]
        for name in ("failed", "frozen", "deaf"):
            object.__setattr__(self, name, _mask(getattr(self, name), na, name))
        object.__setattr__(self, "hidden", _mask(self.hidden, nb, "hidden"))
        std = _mask(self.noise_std, nb, "noise_std", float)
        if not np.all(np.isfinite(std) & (std >= 0)):
            raise ValueError("noise_std must be finite and >= 0 (m)")
        object.__setattr__(self, "noise_std", std)

    @property
    def linked(self) -> np.ndarray:
        """(Na,) bool: drones in the neighbour graph (neither failed nor deaf)."""
        return ~(self.failed | self.deaf)

    @property
    def still(self) -> np.ndarray:
        """(Na,) bool: drones that do not fly (failed or frozen)."""
        return self.failed | self.frozen


@dataclass(frozen=True)
class WorldState:
    """Immutable snapshot of the world.

    Attributes
    ----------
    t : float
        Simulation time (s).
    drone_positions : (Na, d) float, metres
    target_positions : (Nb, d) float, metres
    step_count : int
    faults : Faults or None
        Faults in force; None: none (the paper's world).
    """

    t: float
    drone_positions: np.ndarray
    target_positions: np.ndarray
    step_count: int = 0
    faults: Faults | None = None

    def __post_init__(self) -> None:
        p = _frozen_points(self.drone_positions, "drone_positions")
        q = _frozen_points(
            np.zeros((0, p.shape[1]))
            if np.size(self.target_positions) == 0
            else self.target_positions,
            "target_positions",
        )
        if q.shape[1] != p.shape[1]:
            raise ValueError(f"targets are {q.shape[1]}-D but drones {p.shape[1]}-D")
        object.__setattr__(self, "drone_positions", p)
        object.__setattr__(self, "target_positions", q)
        f = self.faults
        if f is not None and (f.failed.size != p.shape[0] or f.hidden.size != q.shape[0]):
            raise ValueError(
                f"faults are for {f.failed.size} drones / {f.hidden.size} targets, the state "
                f"has {p.shape[0]} / {q.shape[0]}"
            )

    def _successor(self, t: float, p: np.ndarray, q: np.ndarray) -> WorldState:
        """The next state at ``t`` (s) with positions ``p`` (Na, d) and ``q`` (Nb, d): new
        float arrays this state hands over (frozen here, not copied) that the caller has
        checked finite and of this state's shapes -- the validation of a new state, done."""
        p.setflags(write=False)
        q.setflags(write=False)
        new = object.__new__(WorldState)
        object.__setattr__(
            new,
            "__dict__",
            {
                "t": t,
                "drone_positions": p,
                "target_positions": q,
                "step_count": self.step_count + 1,
                "faults": self.faults,
            },
        )
        return new

    @property
    def n_drones(self) -> int:
        return int(self.drone_positions.shape[0])

    @property
    def n_targets(self) -> int:
        return int(self.target_positions.shape[0])


@dataclass(frozen=True)
class Readings:
    """What the sensors deliver to the supervisor at one instant.

    Attributes
    ----------
    t : float
        Time (s).
    drone_positions : (Na, d) float, metres
        Each drone's state message; NaN rows: no message (a failed drone).
    target_positions : (Nb, d) float, metres
        Target estimates (with the noise in force); NaN rows: no sensor sees the target.
    target_std : (Nb,) float, metres, or None
        The accuracy each estimate comes with (a tracker reports its uncertainty); None: exact.
    """

    t: float
    drone_positions: np.ndarray
    target_positions: np.ndarray
    target_std: np.ndarray | None = None

    @property
    def reported(self) -> np.ndarray:
        """(Na,) bool: drones whose state message arrived."""
        return np.all(np.isfinite(self.drone_positions), axis=1)

    @property
    def seen(self) -> np.ndarray:
        """(Nb,) bool: targets some sensor sees."""
        return np.all(np.isfinite(self.target_positions), axis=1)


def sense(state: WorldState, rng: np.random.Generator) -> Readings:
    """The sensors' readings of ``state``: messages of the drones that did not fail, estimates
    of the targets that are not hidden, each with Gaussian noise of its ``noise_std`` (m)
    drawn from ``rng`` (only for noisy targets, so a run without noise draws nothing)."""
    p = np.array(state.drone_positions, dtype=float, copy=True)
    q = np.array(state.target_positions, dtype=float, copy=True)
    f = state.faults
    if f is not None:
        noisy = np.flatnonzero(f.noise_std > 0)
        if noisy.size:
            q[noisy] += rng.standard_normal((noisy.size, q.shape[1])) * f.noise_std[noisy, None]
        p[f.failed] = np.nan
        q[f.hidden] = np.nan
        return Readings(float(state.t), p, q, np.array(f.noise_std, copy=True))
    return Readings(float(state.t), p, q)


if (
    fs.S_LAM, fs.S_MAX_DEGREE, fs.S_ISOLATED, fs.S_SATURATED, fs.S_MIN_SEP, fs.S_CORRECTED,
    fs.S_MAX_CORR, fs.S_CORR_NORM, fs.S_RELAXED, fs.S_NSIZES, fs.S_CHANGED,
) != tuple(range(11)):  # fmt: skip
    raise ImportError("uavgent.inner.fast.step: the statistics are not in the order read here")


@dataclass(frozen=True)
class StepInfo:
    """Diagnostics of the last step.

    Attributes
    ----------
    substeps : int
    lambda_bound : float
        Gershgorin bound ``λ̄`` on ``λ_max(E_a E_a^T)`` (-).
    max_degree, isolated : int
        Largest degree; drones with no neighbour at all.
    saturated : int
        Most drones whose input hit ``max_speed`` in one sub-step (the linear theory does
        not cover those).
    min_separation : float
        Least pair distance (m) at the start of every sub-step, among the pairs the safety
        filter examined (``inf`` when none or no filter).
    safety_interventions : int
        Drone sub-steps whose velocity the safety filter changed.
    max_correction : float
        Largest per-drone change ``||u_i - u0_i||`` (m/s) made by the filter.
    correction_norm : float
        Largest stacked change ``||u - u0||`` (m/s) over the sub-steps: the filter's share
        of the disturbance seen by the theory monitor.
    substep_sizes : tuple of float
        Size (s) of every sub-step taken, in order (they sum to ``dt``).
    graph_signature : int
        Signature of the neighbour graph at the first sub-step (:func:`edge_signature` on the
        numpy backend, :func:`degree_signature` on the compiled one).
    graph_changed : bool
        Whether the graph of a later sub-step had another signature: the edge set changed
        inside the step.
    clamped : int
        Drones in the graph whose position was clamped outside the dynamics (the ground).
    frozen_linked : int
        Frozen drones still in the graph: their velocity is not eq. 5's.
    continues_hold : bool
        Zero-order hold: the first piece flies on the input held from the previous step (the
        step did not start at a control instant); the others begin a new hold each.
    """

    substeps: int
    lambda_bound: float
    max_degree: int
    isolated: int
    saturated: int = 0
    min_separation: float = math.inf
    safety_interventions: int = 0
    max_correction: float = 0.0
    correction_norm: float = 0.0
    substep_sizes: tuple[float, ...] = ()
    graph_signature: int = 0
    graph_changed: bool = False
    clamped: int = 0
    frozen_linked: int = 0
    continues_hold: bool = False

    @classmethod
    def _of(
        cls, substeps, lambda_bound, max_degree, isolated, saturated, min_separation,
        safety_interventions, max_correction, correction_norm, substep_sizes, graph_signature,
        graph_changed,
    ) -> StepInfo:  # fmt: skip
        """``StepInfo(...)`` of these fields (the others at their defaults) without the frozen
        dataclass's per-field ``__setattr__``: the compiled step makes one per step (the same
        object: fields, equality, hash)."""
        info = object.__new__(cls)
        object.__setattr__(
            info,
            "__dict__",
            {
                "substeps": substeps,
                "lambda_bound": lambda_bound,
                "max_degree": max_degree,
                "isolated": isolated,
                "saturated": saturated,
                "min_separation": min_separation,
                "safety_interventions": safety_interventions,
                "max_correction": max_correction,
                "correction_norm": correction_norm,
                "substep_sizes": substep_sizes,
                "graph_signature": graph_signature,
                "graph_changed": graph_changed,
                "clamped": 0,
                "frozen_linked": 0,
                "continues_hold": False,
            },
        )
        return info


@dataclass
class _StepTally:
    """What one step gathers as it goes (private to :meth:`InnerLoop.step`)."""

    isolated: int = 0
    lam: float = 0.0
    max_degree: int = 0
    changed: bool = False
    saturated: int = 0
    min_sep: float = math.inf
    corrected: int = 0
    max_corr: float = 0.0
    corr_norm: float = 0.0
    relaxed: int = 0
    sizes: list = field(default_factory=list)

    normalised: bool = False

    def see(self, degree: np.ndarray, drone_degree: np.ndarray) -> float:
        """Record a sub-step's degrees; returns its Gershgorin bound ``λ̄`` (of the
        degree-normalised law's matrix when ``normalised``)."""
        bound = normalised_degree_bound if self.normalised else degree_bound
        lam = bound(degree, drone_degree)
        self.lam = max(self.lam, lam)
        self.max_degree = max(self.max_degree, int(degree.max()) if degree.size else 0)
        return lam

    def add_filter(self, res) -> None:
        """Record one safety-filter result."""
        self.min_sep = min(self.min_sep, res.min_separation)
        self.corrected += res.corrected
        self.max_corr = max(self.max_corr, res.max_correction)
        self.corr_norm = max(self.corr_norm, res.correction_norm)
        self.relaxed += res.relaxed


def hold_pieces(t0: float, dt: float, period: float) -> tuple[tuple[float, float, bool], ...]:
    """Pieces ``(start, length, new_hold)`` of the step ``[t0, t0 + dt)`` (s) cut at the
    control instants ``m · period``; ``new_hold``: the piece starts at a control instant."""
    x = t0 / period
    m = round(x)
    on_grid = abs(x - m) <= 1e-6
    if not on_grid:
        m = math.floor(x)
    t1 = t0 + dt
    cuts = [t0]
    j = m + 1
    while j * period < t1 - 1e-9 * period:
        cuts.append(j * period)
        j += 1
    cuts.append(t1)
    return tuple((a, b - a, i > 0 or on_grid) for i, (a, b) in enumerate(itertools.pairwise(cuts)))


def _dynamic_faults(f: Faults | None) -> Faults | None:
    """``f`` where a fault changes the dynamics; None for none or noise only (a sensor
    matter: the dynamics are the paper's)."""
    if f is not None and not (f.failed.any() or f.frozen.any() or f.deaf.any()):
        if not f.hidden.any():
            return None
    return f


def largest_stable_gain(lam_max: float, control_rate: float) -> float:
    """Largest gain (1/s) with ``k λ_max / control_rate < 2``: the zero-order-hold loop of eq. 5
    is stable exactly below it (``inf`` for ``λ_max = 0``)."""
    return math.inf if lam_max <= 0 else 2.0 * control_rate / lam_max


def substep_count(gain: float, duration: float, lam_bound: float, stability: float) -> int:
    """Sub-steps ``ceil(k · duration · λ̄ / stability)`` (>= 1) that keep ``k h λ̄ <= stability``.

    Parameters
    ----------
    gain : 1/s;  duration : s (the rest of the step);  lam_bound : Gershgorin ``λ̄`` (-)
    stability : largest ``k h λ̄`` allowed (< 2 for explicit Euler)
    """
    return max(1, math.ceil(gain * duration * lam_bound / stability - 1e-12))


def edge_signature(graph: RadiusGraph) -> int:
    """Exact signature of a graph's edge set (sensed and virtual anchor edges), order-free."""
    e = graph.all_edges()
    codes = np.sort(e[:, 0] * (graph.n_nodes + 1) + e[:, 1])
    return hash((graph.n_nodes, codes.tobytes()))


def degree_signature(degree: np.ndarray, drone_degree: np.ndarray) -> int:
    """Signature of the per-drone degree counts: changes whenever an edge is lost or gained
    by some drone, unless another edge of the same kind appears at the same drone in the same
    sub-step (the compiled backend does not list edges)."""
    d = np.ascontiguousarray(degree, dtype=np.int64)
    dd = np.ascontiguousarray(drone_degree, dtype=np.int64)
    return hash((d.tobytes(), dd.tobytes()))


@dataclass
class SafetyTotals:
    """Running totals of the safety filter over the steps of an :class:`InnerLoop`.

    Attributes
    ----------
    min_separation : float
        True least pair distance (m) over every sub-step so far (exact whenever it is below
        the filter's pair cutoff, ``>= 4 d_safe`` or ``r``).
    interventions : int
        Drone sub-steps the filter changed.
    max_correction : float
        Largest per-drone velocity change (m/s).
    relaxed : int
        Drone sub-steps whose QP had to be relaxed (conflicting constraints).
    """

    min_separation: float = math.inf
    interventions: int = 0
    max_correction: float = 0.0
    relaxed: int = 0


class InnerLoop:
    """Steps a :class:`WorldState` under the distributed controller.

    Holds only caches (the Verlet list of the numba backend) and the target script and
    disturbance model; the state itself is immutable and returned anew.

    Parameters
    ----------
    config : InnerLoopConfig
    targets : TargetScript or None
        Target motion; None keeps targets where the state has them.
    disturbance : Disturbance or None
    fast : bool
        Let :meth:`step` take the compiled small-swarm kernel where it applies
        (:meth:`fast_path_reason`); False: always the general path (same numbers, slower).
        The environment variable ``UAVGENT_FAST_STEP=0`` switches it off everywhere.
    """

    def __init__(
        self,
        config: InnerLoopConfig,
        targets: TargetScript | None = None,
        disturbance: Disturbance | None = None,
        *,
        fast: bool = True,
    ) -> None:
        self.config = config
        self.targets = targets
        self.disturbance = disturbance or NoDisturbance()
        self.last_info = StepInfo(0, 0.0, 0, 0, 0)
        self.safety = SafetyTotals()
        self._verlet = None
        self._held: np.ndarray | None = None  # the zero-order hold's input (Na, d), m/s
        self._small = None  # the small-swarm kernel's arrays (uavgent.inner.fast.step)
        self._last_graph: tuple | None = None  # (state, references, graph) of the last graph()
        self._last_reason: tuple | None = None  # (what the dispatch rule read, its answer)
        self.fast = fast

    def small_step_plan(self):
        """The small-swarm kernel's plan (:class:`uavgent.inner.fast.step.SmallStepPlan`),
        built on first use (it also loads the compiled kernel)."""
        if self._small is None:
            self._small = fs.SmallStepPlan(self.config, self.targets, self.disturbance)
        return self._small

    def prepare(self, state: WorldState, references: AnchoredReferences) -> None:
        """Load the compiled small-swarm kernel now (numba's first call costs ~0.3 s) by
        running it once on a copy of ``state``; nothing of this loop or ``state`` changes."""
        if self.fast and self.fast_path_reason(state) is None:
            p = np.array(state.drone_positions, dtype=float, order="C", copy=True)
            self.small_step_plan().run(p, state.target_positions, state.t, references)

    def fast_path_reason(self, state: WorldState) -> str | None:
        """Why :meth:`step` would take the general path on ``state``; None: the compiled
        small-swarm kernel (:mod:`uavgent.inner.fast.step`).  The dispatch rule itself is
        :meth:`SmallStepPlan.reason <uavgent.inner.fast.step.SmallStepPlan.reason>`."""
        if not self.fast:
            return "fast path switched off (InnerLoop(fast=False))"
        last = self._last_reason
        shape = state.drone_positions.shape
        nb = state.target_positions.shape[0]
        if last is not None and last[0] is state.faults and last[1] == shape and last[2] == nb:
            return last[3]  # the rule reads only these (faults are immutable)
        why = self.small_step_plan().reason(
            state, _dynamic_faults(state.faults) is not None, self._use_numba(state.n_drones)
        )
        self._last_reason = (state.faults, shape, nb, why)
        return why

    def planned_step(self, graph: RadiusGraph) -> float:
        """The (sub-)step (s) the loop takes on ``graph``: the control period under ``zoh``,
        else ``dt`` over :func:`substep_count` on the graph's Gershgorin bound."""
        cfg = self.config
        if cfg.integrator is Integrator.ZOH:
            return 1.0 / cfg.control_rate
        bound = normalised_degree_bound if cfg.degree_normalised else degree_bound
        lam = bound(*graph.degrees())
        return cfg.dt / substep_count(cfg.gain, cfg.dt, lam, cfg.stability)

    # -- neighbour structure -------------------------------------------------------------
    def _use_numba(self, n_drones: int) -> bool:
        b = self.config.backend
        return b == "numba" or (b == "auto" and n_drones >= _AUTO_NUMBA_MIN_DRONES)

    def anchor_weights(self, references: AnchoredReferences) -> np.ndarray:
        """(Na,) float: 1 for drones with a virtual GPS edge, else 0."""
        if self.config.track_gps:
            return np.ones(references.n_drones)
        return references.gps_edges.astype(float)

    def graph(self, state: WorldState, references: AnchoredReferences) -> RadiusGraph:
        """The radius graph (with virtual anchor edges) of ``state``; with faults, no edge
        touches a failed or deaf drone or a hidden target, and deaf drones have a GPS edge."""
        last = self._last_graph
        if last is not None and last[0] is state and last[1] is references:
            return last[2]  # states and references are immutable: the same graph
        g = self._graph(state, references)
        self._last_graph = (state, references, g)
        return g

    def _graph(self, state: WorldState, references: AnchoredReferences) -> RadiusGraph:
        anchored = self.anchor_weights(references) > 0
        f = state.faults
        if f is None:
            return radius_graph(
                state.drone_positions, state.target_positions, self.config.radius, anchored
            )
        anchored = (anchored | f.deaf) & ~f.failed
        g = radius_graph(state.drone_positions, state.target_positions, self.config.radius)
        na = g.n_drones
        i, j = g.edges[:, 0], g.edges[:, 1]
        off = ~f.linked
        cut = off[i] | np.where(j < na, off[np.minimum(j, na - 1)], f.hidden[np.maximum(j - na, 0)])
        return replace(g, edges=g.edges[~cut], anchored=anchored)

    def _fault_control(
        self, p: np.ndarray, pr: np.ndarray, q: np.ndarray, anchor: np.ndarray, f: Faults
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, int]:
        """:meth:`_control` with faults: eq. 5 on the linked drones and the visible targets
        only; a deaf drone flies on its GPS edge to its own reference; a failed drone has no
        input (its descent is added by :meth:`step`)."""
        u = np.zeros_like(p)
        degree = np.zeros(p.shape[0], dtype=np.int64)
        drone_degree = np.zeros(p.shape[0], dtype=np.int64)
        linked = np.flatnonzero(f.linked)
        sig = 0
        if linked.size:
            uu, dd, ddd, sig = self._control(p[linked], pr[linked], q[~f.hidden], anchor[linked])
            u[linked], degree[linked], drone_degree[linked] = uu, dd, ddd
        deaf = np.flatnonzero(f.deaf & ~f.failed)
        u[deaf] = self.config.gain * (pr[deaf] - p[deaf])
        degree[deaf] = 1
        return u, degree, drone_degree, sig

    def _control(
        self, p: np.ndarray, pr: np.ndarray, q: np.ndarray, anchor: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, int]:
        """Control ``u`` (Na, d), degree and drone degree (Na,) at positions ``p``, ``q``, and
        the graph's signature (:func:`edge_signature`; :func:`degree_signature` when compiled)."""
        cfg = self.config
        if self._use_numba(p.shape[0]):
            from uavgent.inner.fast.neighbours import VerletList

            if self._verlet is None:
                # no skin given: the skin is re-chosen at each rebuild from a cost model
                self._verlet = VerletList(cfg.radius, cfg.skin, adaptive=cfg.skin is None)
            u, degree, drone_degree = self._verlet.control(
                np.ascontiguousarray(p),
                np.ascontiguousarray(pr),
                np.ascontiguousarray(q),
                cfg.gain,
                anchor,
            )
            degree = degree + (anchor > 0)
            if cfg.degree_normalised:
                u = degree_normalise(u, degree)
            return u, degree, drone_degree, degree_signature(degree, drone_degree)
        g = radius_graph(p, q, cfg.radius, anchored=anchor > 0)
        degree, drone_degree = g.degrees()
        u = swarm_control(p, pr, g, gain=cfg.gain, normalise=cfg.degree_normalised)
        return u, degree, drone_degree, edge_signature(g)

    # -- stepping ------------------------------------------------------------------------
    def _small_step(self, state: WorldState, references: AnchoredReferences) -> WorldState | None:
        """:meth:`step` by the compiled small-swarm kernel (same numbers as the general
        path); None where the kernel hands the step back (a sub-step buffer or gust knot it
        lacks)."""
        plan = self._small if self._small is not None else self.small_step_plan()
        cfg = self.config
        p = np.array(state.drone_positions, dtype=float, order="C", copy=True)
        status = plan.run(p, state.target_positions, state.t, references)
        if status != fs.STATUS_OK:
            st = plan.stats
            if status == fs.STATUS_SUBSTEPS:
                raise ValueError(
                    f"dt = {cfg.dt} s needs {int(st[fs.S_NEED])} sub-steps "
                    f"(λ̄ = {st[fs.S_LAM_ERR]:.0f}); lower dt or raise max_substeps"
                )
            if status == fs.STATUS_NONFINITE:
                raise ValueError("drone positions became NaN/inf during the step")
            return None
        (lam, max_degree, isolated, saturated, min_sep, corrected, max_corr, corr_norm, relaxed,
         ns, changed) = plan.stats.tolist()[:11]  # fmt: skip
        ns = int(ns)
        info = StepInfo._of(
            ns,
            lam,
            int(max_degree),
            int(isolated),
            int(saturated),
            min_sep,
            int(corrected),
            max_corr,
            corr_norm,
            tuple(plan.sizes[:ns].tolist()),
            plan.graph_signature(),
            changed != 0.0,
        )
        self.last_info = info
        tot = self.safety
        if min_sep < tot.min_separation:
            tot.min_separation = min_sep
        tot.interventions += info.safety_interventions
        if max_corr > tot.max_correction:
            tot.max_correction = max_corr
        tot.relaxed += int(relaxed)
        return state._successor(state.t + cfg.dt, p, plan.q_end.copy())

    def target_positions(self, t: float, state: WorldState) -> np.ndarray:
        """Target positions (Nb, d) at time ``t`` (s)."""
        if self.targets is None:
            return state.target_positions
        return self.targets.positions(t)

    def target_velocities(self, t: float, state: WorldState) -> np.ndarray:
        """Target velocities (Nb, d) at time ``t`` (s), m/s."""
        if self.targets is None:
            return np.zeros_like(state.target_positions)
        return self.targets.velocities(t)

    def step(self, state: WorldState, references: AnchoredReferences) -> WorldState:
        """Advance ``state`` by ``config.dt`` seconds under ``references``.

        Raises
        ------
        ValueError
            If ``references`` do not match the drones, or the dynamics produced NaN.
        """
        cfg = self.config
        if references.offsets.shape[0] != state.drone_positions.shape[0]:
            raise ValueError(f"{references.n_drones} references for {state.n_drones} drones")
        if self.fast and self.fast_path_reason(state) is None:
            out = self._small_step(state, references)
            if out is not None:
                return out
        anchor = self.anchor_weights(references)
        p = np.array(state.drone_positions, dtype=float, copy=True)
        dim = p.shape[1]
        t0 = state.t
        q = state.target_positions
        pr = references.positions(q)
        f = _dynamic_faults(state.faults)
        control = self._control if f is None else partial(self._fault_control, f=f)
        u, degree, drone_degree, sig0 = control(p, pr, q, anchor)
        lim = cfg.limits
        walls = lim.walls(dim) if lim.filtered else None
        acc = _StepTally(
            isolated=int(np.count_nonzero(degree == 0)), normalised=cfg.degree_normalised
        )

        def commanded(u: np.ndarray, ts: float, h: float) -> np.ndarray:
            """Velocity (Na, d) the drones fly for ``h`` s from ``ts``: eq. 5 (plus
            feed-forward), saturated, through the safety filter (barrier exact for ``h``)."""
            if cfg.feedforward:
                u = u + references.velocities(self.target_velocities(ts, state))
            if f is not None:
                u[f.still] = 0.0  # a frozen neighbour's nominal velocity is 0 in the filter
            if lim.max_speed is not None:
                clipped = np.linalg.norm(u, axis=1) > lim.max_speed
                acc.saturated = max(acc.saturated, int(np.count_nonzero(clipped)))
            v = saturate(u, lim.max_speed)
            if walls is None:
                return v
            params = SafetyParams(
                lim.d_safe,
                barrier_rate(cfg.safety_rate, h),
                float(self.disturbance.bound),
                walls[0],
                walls[1],
                cfg.radius,
                cfg.safety_swirl,
            )
            if f is None or not f.failed.any():
                res = safety_filter(p, v, params, lim.max_speed)
                v = res.velocity
            else:  # failed drones are in nobody's filter
                flying = np.flatnonzero(~f.failed)
                res = safety_filter(p[flying], v[flying], params, lim.max_speed)
                v = np.zeros_like(v)
                v[flying] = res.velocity
            acc.add_filter(res)
            return v

        def fly(v: np.ndarray, ts: float, h: float) -> None:
            """Integrate ``h`` s from ``ts`` under velocity ``v`` and the disturbance."""
            w = self.disturbance.value(ts, p.shape[0], dim)
            if f is not None:
                v = v.copy()
                v[f.frozen] = 0.0
                w = np.where(f.still[:, None], 0.0, w)
                if dim == 3 and f.failed.any():
                    v[f.failed, 2] = -FAIL_DESCENT_SPEED
            p[...] += h * (v + w)
            acc.sizes.append(h)

        def sense_graph(ts: float) -> tuple[np.ndarray, float]:
            """Control at ``ts`` on the graph there; records its degrees and signature."""
            q = self.target_positions(ts, state)
            u, degree, drone_degree, sig = control(p, references.positions(q), q, anchor)
            acc.changed |= sig != sig0
            return u, acc.see(degree, drone_degree)

        acc.see(degree, drone_degree)
        continues = False
        if cfg.integrator is Integrator.ZOH:
            pieces = hold_pieces(t0, cfg.dt, 1.0 / cfg.control_rate)
            continues = not pieces[0][2] and self._held is not None
            for i, (ts, h, new) in enumerate(pieces):
                if new or self._held is None or self._held.shape != p.shape:
                    uu = u if i == 0 else sense_graph(ts)[0]
                    self._held = commanded(uu, ts, 1.0 / cfg.control_rate)
                fly(self._held, ts, h)
        else:
            # the current plan: `left` equal sub-steps of `h` from `start`; re-planned over
            # the rest of the step when a sub-step's graph needs more (a denser graph)
            start, h, left, done = t0, cfg.dt, 0, 0
            ts, lam = t0, acc.lam
            while True:
                if acc.sizes:
                    u, lam = sense_graph(ts)
                rest = cfg.dt if not acc.sizes else left * h
                need = substep_count(cfg.gain, rest, lam, cfg.stability)
                if need > left:  # also the first plan: ceil(k dt λ̄ / stability) sub-steps
                    start, h, left, done = ts, rest / need, need, 0
                    if len(acc.sizes) + need > cfg.max_substeps:
                        raise ValueError(
                            f"dt = {cfg.dt} s needs {len(acc.sizes) + need} sub-steps "
                            f"(λ̄ = {lam:.0f}); lower dt or raise max_substeps"
                        )
                fly(commanded(u, ts, h), ts, h)
                done += 1
                left -= 1
                if left == 0:
                    break
                ts = start + done * h
        clamped = 0
        if f is not None and dim == 3 and f.failed.any():
            low = f.failed & (p[:, 2] < 0.0)
            clamped = int(np.count_nonzero(low & f.linked))  # failed drones are never linked
            p[low, 2] = 0.0  # on the ground
        if not np.all(np.isfinite(p)):
            raise ValueError("drone positions became NaN/inf during the step")
        self.last_info = StepInfo(
            len(acc.sizes),
            acc.lam,
            acc.max_degree,
            acc.isolated,
            acc.saturated,
            acc.min_sep,
            acc.corrected,
            acc.max_corr,
            acc.corr_norm,
            tuple(acc.sizes),
            sig0,
            acc.changed,
            clamped,
            0 if f is None else int(np.count_nonzero(f.frozen & f.linked)),
            continues,
        )
        tot = self.safety
        tot.min_separation = min(tot.min_separation, acc.min_sep)
        tot.interventions += acc.corrected
        tot.max_correction = max(tot.max_correction, acc.max_corr)
        tot.relaxed += acc.relaxed
        t1 = t0 + cfg.dt
        return replace(
            state,
            t=t1,
            drone_positions=p,
            target_positions=self.target_positions(t1, state),
            step_count=state.step_count + 1,
        )

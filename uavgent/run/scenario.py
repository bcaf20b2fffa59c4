"""Scenario files (TOML): world, drones, targets, radii, timing, disturbance, operator timeline.

The file format is the pydantic model :class:`ScenarioFile` (one model per table, every key
typed, finite and in range, unknown keys an error with the nearest valid key suggested);
``docs/scenarios.md`` documents every key with its type, unit, range and default. A valid
file converts into the :class:`Scenario` the rest of the code uses. Units: metres, seconds,
m/s. Example::

    name = "police-chase-1"              # required
    duration = 100.0                     # s of simulated time, <= MAX_DURATION

    [drones]
    count = 24                           # required, 1 <= count <= MAX_DRONES
    start = "scatter"                    # "scatter" | "base" | "grid"
    centre = [-85.0, 0.0, 10.0]

    [inner]
    radius = 20.0
    altitude_band = [2.0, 60.0]

    [[targets]]
    name = "car1"
    waypoints = [[-80.0, 0.0, 0.0], [400.0, 0.0, 0.0]]
    speed = 4.0

    [[commands]]
    t = 0.0
    text = "Follow the group of cars in a grid formation."

Every problem raises :class:`ScenarioError`, whose one-line message names the file, the key
path and the problem, e.g. ``my.toml: drones.count: must be an integer >= 1 and <= 100000,
got 2.7``. Paths count array entries from 0: ``targets[1].speed`` is the second
``[[targets]]`` table.
"""

from __future__ import annotations

import dataclasses
import math
import tomllib
import types
import typing
from dataclasses import dataclass, field, replace
from enum import StrEnum
from importlib import resources
from numbers import Integral
from pathlib import Path
from typing import Annotated, Any, Literal, NamedTuple

import numpy as np
from pydantic import (
    AfterValidator,
    BaseModel,
    BeforeValidator,
    ConfigDict,
    Field,
    ValidationError,
    WrapValidator,
    model_validator,
)
from pydantic_core import PydanticCustomError
from rapidfuzz import fuzz, process

from uavgent.inner.disturbance import ConstantWind, Disturbance, NoDisturbance, RandomGusts, Sum
from uavgent.inner.targets import TargetScript, WaypointPath
from uavgent.inner.world import DroneLimits, InnerLoopConfig
from uavgent.intent import AnyRegion, SearchRegion
from uavgent.middle.search import SearchConfig
from uavgent.middle.supervisor import CheckPeriodSource, SupervisorConfig

__all__ = [
    "MAX_DRONES",
    "MAX_DURATION",
    "RESERVED_NAMES",
    "Command",
    "FaultEvent",
    "FaultKind",
    "Problem",
    "Scenario",
    "ScenarioError",
    "ScenarioFile",
    "StartKind",
    "builtin_scenarios",
    "load_scenario",
    "parse_scenario",
    "to_scenario",
    "with_check_period",
]

# ------------------------------------------------------------------------- documented limits
MAX_DURATION = 3600.0
"""Longest simulated time of a scenario (s)."""
MAX_CONTROL_RATE = 10_000.0
"""Highest ``[inner] control_rate`` (Hz)."""
MAX_DRONES = 100_000
"""Most drones in a scenario."""
MAX_TARGETS = 1_000
MAX_WAYPOINTS = 10_000
"""Most waypoints of one target."""
MAX_COMMANDS = 10_000
MAX_FAULTS = 1_000
"""Most ``[[faults]]`` tables."""
MAX_COORD = 1.0e5
"""Largest ``|x|``, ``|y|``, ``|z|`` of a point, and largest distance setting (m)."""
MAX_RANGE = 1.0e4
"""Largest radius / spread / tolerance setting (m)."""
MAX_ALTITUDE = 1.0e4
"""Highest altitude (m)."""
MAX_SPEED = 100.0
"""Fastest drone speed limit and target speed (m/s)."""
MAX_WIND = 50.0
"""Largest ``|wind|`` and gust bound (m/s)."""
MAX_GAIN = 100.0
"""Largest controller gain ``k`` (1/s)."""
MIN_DT = 1.0e-3
"""Smallest simulation step (s)."""
MAX_SUBSTEPS = 10_000_000
MAX_RECORDED = 20_000_000
"""Most recorded drone positions (frames x drones): about 0.6 GB of trajectory."""
MAX_FILE_BYTES = 16 * 2**20
"""Largest scenario file read (bytes)."""
MAX_COMMAND_CHARS = 2000
"""Longest command text; the rule interpreter refuses longer ones (same limit)."""
RESERVED_NAMES = frozenset(
    """all any both each every everyone everybody everything none nobody convoy swarm group
    groups target targets drone drones region regions it them""".split()
)
"""Words a target or region may not be named: the interpreter reads them as quantifiers or
nouns ("follow all", "each target")."""

_TARGET_NAME_CHARS = "abcdefghijklmnopqrstuvwxyz0123456789_-"
_REGION_NAME_CHARS = _TARGET_NAME_CHARS + " "
_SCENARIO_NAME_CHARS = _TARGET_NAME_CHARS + "."


# ------------------------------------------------------------------------- errors
class Problem(NamedTuple):
    """One problem of a scenario file: the key path (``drones.count``) and what is wrong."""

    path: str
    message: str


class ScenarioError(ValueError):
    """A scenario file that cannot be used; the one-line message names the file and the key.

    Attributes
    ----------
    problems : tuple of Problem
        Every problem found (the message shows the first three).
    """

    def __init__(self, message: str, problems: tuple[Problem, ...] = ()) -> None:
        super().__init__(" ".join(str(message).splitlines()))
        self.problems = problems


class _At(ValueError):
    """A cross-field problem raised in a validator, at ``rel`` below the validated table."""

    def __init__(self, rel: tuple[str | int, ...], message: str) -> None:
        super().__init__(message)
        self.rel = rel


def _explain(description: str) -> WrapValidator:
    """Replace pydantic's message for a scalar by ``must be <description>``."""

    def wrap(value: Any, handler: Any) -> Any:
        try:
            return handler(value)
        except ValidationError:
            raise PydanticCustomError(
                "scenario_value", "must be {description}", {"description": description}
            ) from None

    return WrapValidator(wrap)


def _num(
    kind: type,
    *,
    ge: float | None = None,
    gt: float | None = None,
    le: float | None = None,
    lt: float | None = None,
    unit: str = "",
) -> Any:
    """A finite int/float type with bounds and a message that states them."""
    bounds = [
        f"{op} {v:g}" for op, v in ((">=", ge), (">", gt), ("<=", le), ("<", lt)) if v is not None
    ]
    what = "an integer" if kind is int else "a finite number"
    description = " and ".join([f"{what} {bounds[0]}" if bounds else what, *bounds[1:]])
    if unit:
        description += f" ({unit})"
    return Annotated[kind, Field(ge=ge, gt=gt, le=le, lt=lt), _explain(description)]


def _vector(n: int, what: str) -> BeforeValidator:
    """Accept a TOML array of ``n`` entries (as a tuple); anything else names the shape."""

    def check(value: Any) -> Any:
        if not isinstance(value, list | tuple) or len(value) != n:
            raise PydanticCustomError("scenario_value", "must be {what}", {"what": what})
        return tuple(value)

    return BeforeValidator(check)


def _one_or_many(value: Any) -> Any:
    """A scalar or an array, as a tuple (a scalar applies to every entry)."""
    return tuple(value) if isinstance(value, list | tuple) else (value,)


def _name_check(chars: str, kind: str, longest: int) -> AfterValidator:
    def check(name: str) -> str:
        low = name.lower()
        if not name or name != name.strip() or len(name) > longest or set(low) - set(chars):
            raise ValueError(
                f"a {kind} name must be 1-{longest} letters, digits, '_' or '-'"
                + (" (spaces inside allowed)" if " " in chars else "")
                + f", got {name!r}"
            )
        if kind != "scenario" and not low[0].isalpha():
            raise ValueError(f"a {kind} name must start with a letter, got {name!r}")
        if low in RESERVED_NAMES:
            raise ValueError(f"{name!r} is a reserved word and cannot be a {kind} name")
        return name

    return AfterValidator(check)


def _choice(*values: str) -> Any:
    return Annotated[Literal[values], _explain("one of " + ", ".join(repr(v) for v in values))]


Flag = Annotated[bool, _explain("true or false")]
Text = Annotated[str, Field(max_length=10_000), _explain("a string of at most 10000 characters")]
Coord = _num(float, ge=-MAX_COORD, le=MAX_COORD, unit="m")
Point3 = Annotated[tuple[Coord, Coord, Coord], _vector(3, "a 3-D point [x, y, z] (m)")]
Duration = _num(float, gt=0, le=MAX_DURATION, unit="s")
CheckPeriod = Annotated[
    Annotated[float, Field(gt=0, le=MAX_DURATION)] | Literal["auto"],
    _explain(f"a finite number > 0 and <= {MAX_DURATION:g} (s), or 'auto'"),
]
TimeOfDay = _num(float, ge=0, le=MAX_DURATION, unit="s")
Range = _num(float, gt=0, le=MAX_RANGE, unit="m")
#: Default ``[inner] d_safe`` (m): the separation safety filter is on in every scenario file.
DEFAULT_D_SAFE = 0.5
Distance = _num(float, gt=0, le=MAX_COORD, unit="m")
Tolerance = _num(float, gt=0, le=100, unit="spacings")
Altitude = _num(float, ge=0, le=MAX_ALTITUDE, unit="m")
TargetSpeed = _num(float, gt=0, le=MAX_SPEED, unit="m/s")
WindComponent = _num(float, ge=-MAX_WIND, le=MAX_WIND, unit="m/s")
TargetName = Annotated[str, _explain("a string"), _name_check(_TARGET_NAME_CHARS, "target", 32)]
RegionName = Annotated[str, _name_check(_REGION_NAME_CHARS, "region", 64)]
ScenarioName = Annotated[
    str, _explain("a string"), _name_check(_SCENARIO_NAME_CHARS, "scenario", 64)
]


def _altitude_band(band: tuple[float, float]) -> tuple[float, float]:
    lo, hi = band
    if not lo < hi:
        raise ValueError(f"must be [low, high] with low < high (m), got [{lo:g}, {hi:g}]")
    return band


def _nonblank(text: str) -> str:
    if not text.strip():
        raise ValueError(f"must not be blank, got {text!r}")
    return text


def _default(cls: type, name: str) -> Any:
    """The default of dataclass field ``cls.name`` (the schema never restates it)."""
    f = next(f for f in dataclasses.fields(cls) if f.name == name)
    return f.default


# ------------------------------------------------------------------------- the schema
class _Table(BaseModel):
    """Base of every TOML table: typed (strict: no "1" for 1, no 1 for true), finite."""

    model_config = ConfigDict(extra="forbid", frozen=True, strict=True, allow_inf_nan=False)


class StartKind(StrEnum):
    """How the drones are placed at t = 0."""

    SCATTER = "scatter"
    """Uniform in a disc of radius ``spread`` about ``centre``."""
    BASE = "base"
    """Parked 1 m apart on a square pad about ``centre``."""
    GRID = "grid"
    """A square grid of side ``spread`` about ``centre``."""


class DronesTable(_Table):
    """``[drones]``: how many drones and where they start."""

    count: _num(int, ge=1, le=MAX_DRONES) = Field(description="Number of drones.")
    start: Annotated[
        StartKind, Field(strict=False), _explain("one of 'scatter', 'base', 'grid'")
    ] = StartKind.SCATTER
    centre: Point3 = Field((0.0, 0.0, 10.0), description="Centre of the start (m).")
    spread: Range = Field(15.0, description="Disc radius (scatter) / grid side (grid) (m).")


class InnerTable(_Table):
    """``[inner]``: the inner loop (:class:`uavgent.inner.world.InnerLoopConfig`)."""

    radius: Range = _default(InnerLoopConfig, "radius")
    gain: _num(float, gt=0, le=MAX_GAIN, unit="1/s") = _default(InnerLoopConfig, "gain")
    dt: _num(float, ge=MIN_DT, le=MAX_DURATION, unit="s") = _default(InnerLoopConfig, "dt")
    feedforward: Flag = _default(InnerLoopConfig, "feedforward")
    track_gps: Flag = _default(InnerLoopConfig, "track_gps")
    backend: _choice("auto", "numpy", "numba") = _default(InnerLoopConfig, "backend")
    skin: Range | None = _default(InnerLoopConfig, "skin")
    stability: _num(float, gt=0, lt=2) = _default(InnerLoopConfig, "stability")
    max_substeps: _num(int, ge=1, le=MAX_SUBSTEPS) = _default(InnerLoopConfig, "max_substeps")
    integrator: _choice("substep", "zoh") = _default(InnerLoopConfig, "integrator").value
    control_rate: _num(float, gt=0, le=MAX_CONTROL_RATE, unit="Hz") = _default(
        InnerLoopConfig, "control_rate"
    )
    degree_normalised: Flag = _default(InnerLoopConfig, "degree_normalised")
    max_speed: TargetSpeed | None = _default(DroneLimits, "max_speed")
    altitude_band: (
        Annotated[
            tuple[Altitude, Altitude],
            _vector(2, "[low, high] altitudes (m)"),
            AfterValidator(_altitude_band),
        ]
        | None
    ) = _default(DroneLimits, "altitude_band")
    d_safe: Range = Field(
        DEFAULT_D_SAFE, description="Least drone-drone distance kept by the safety filter (m)."
    )


class SupervisorTable(_Table):
    """``[supervisor]``: :class:`uavgent.middle.supervisor.SupervisorConfig`."""

    check_period: CheckPeriod = _default(SupervisorConfig, "check_period")
    min_check_period: Duration = _default(SupervisorConfig, "min_check_period")
    max_check_period: Duration = _default(SupervisorConfig, "max_check_period")
    split_distance: Distance = _default(SupervisorConfig, "split_distance")
    merge_distance: Distance = _default(SupervisorConfig, "merge_distance")
    cooldown: TimeOfDay = _default(SupervisorConfig, "cooldown")
    formation_tolerance: Tolerance = _default(SupervisorConfig, "formation_tolerance")
    stuck_tolerance: Tolerance = _default(SupervisorConfig, "stuck_tolerance")
    default_altitude: Altitude = _default(SupervisorConfig, "default_altitude")
    heartbeat_timeout: Duration | None = _default(SupervisorConfig, "heartbeat_timeout")
    lost_track_time: Duration | None = _default(SupervisorConfig, "lost_track_time")
    lost_search_radius: Range | None = _default(SupervisorConfig, "lost_search_radius")

    @property
    def least_period(self) -> float:
        """The shortest time (s) between two checks: ``check_period``, or the minimum of the
        clamp with ``"auto"``."""
        return self.min_check_period if self.check_period == "auto" else self.check_period

    @model_validator(mode="after")
    def _merge_below_split(self) -> SupervisorTable:
        if not self.min_check_period <= self.max_check_period:
            raise _At(
                ("min_check_period",),
                f"must be <= max_check_period ({self.max_check_period:g} s), "
                f"got {self.min_check_period:g}",
            )
        if not self.merge_distance < self.split_distance:
            raise _At(
                ("merge_distance",),
                f"must be < split_distance ({self.split_distance:g} m), "
                f"got {self.merge_distance:g}",
            )
        return self


class SearchTable(_Table):
    """``[search]``: :class:`uavgent.middle.search.SearchConfig`."""

    sensing_radius: Range = _default(SearchConfig, "sensing_radius")
    detect_probability: _num(float, gt=0, le=1) = _default(SearchConfig, "detect_probability")
    scan_period: Duration = _default(SearchConfig, "scan_period")
    arrival_tolerance: Range = _default(SearchConfig, "arrival_tolerance")
    strategy: _choice("coverage", "random") = _default(SearchConfig, "strategy")
    expansion_factor: _num(float, gt=1, le=10) = _default(SearchConfig, "expansion_factor")
    max_expansions: _num(int, ge=0, le=100) = _default(SearchConfig, "max_expansions")


class DisturbanceTable(_Table):
    """``[disturbance]``: constant wind plus bounded random gusts."""

    wind: (
        Annotated[
            tuple[WindComponent, WindComponent, WindComponent],
            _vector(3, "a 3-D wind velocity [x, y, z] (m/s)"),
        ]
        | None
    ) = None
    gust: _num(float, ge=0, le=MAX_WIND, unit="m/s") = 0.0
    gust_time: Duration = 2.0

    @model_validator(mode="after")
    def _wind_bounded(self) -> DisturbanceTable:
        if self.wind is not None and math.hypot(*self.wind) > MAX_WIND:
            raise _At(
                ("wind",),
                f"|wind| must be <= {MAX_WIND:g} m/s, got {math.hypot(*self.wind):g}",
            )
        return self

    @property
    def bound(self) -> float:
        """Largest disturbance speed ``|wind| + gust`` (m/s)."""
        return (math.hypot(*self.wind) if self.wind is not None else 0.0) + self.gust


class TargetTable(_Table):
    """``[[targets]]``: one scripted target moving along waypoints."""

    name: TargetName | None = Field(None, description="Identifier; default target<k+1>.")
    label: Annotated[str, Field(max_length=200), _explain("a string of <= 200 characters")] = ""
    waypoints: Annotated[list[Point3], Field(min_length=1, max_length=MAX_WAYPOINTS)]
    speed: Annotated[tuple[TargetSpeed, ...], BeforeValidator(_one_or_many)] = (1.0,)
    dwell: Annotated[tuple[TimeOfDay, ...], BeforeValidator(_one_or_many)] = (0.0,)
    start_time: TimeOfDay = 0.0

    @model_validator(mode="after")
    def _lengths(self) -> TargetTable:
        k = len(self.waypoints)
        if len(self.speed) not in (1, k - 1):
            raise _At(("speed",), f"needs 1 speed or one per leg ({k - 1}), got {len(self.speed)}")
        if len(self.dwell) not in (1, k):
            raise _At(
                ("dwell",), f"needs 1 dwell time or one per waypoint ({k}), got {len(self.dwell)}"
            )
        return self


class CommandTable(_Table):
    """``[[commands]]``: an operator command typed at sim time ``t``."""

    t: TimeOfDay
    text: Annotated[
        str,
        Field(min_length=1, max_length=MAX_COMMAND_CHARS),
        _explain(f"a non-empty string of at most {MAX_COMMAND_CHARS} characters"),
        AfterValidator(_nonblank),
    ]


class FaultKind(StrEnum):
    """What a ``[[faults]]`` event does to the world (``docs/scenarios.md``)."""

    FAIL = "fail"
    """Drones stop reporting and fall out of the swarm (descend to the ground)."""
    FREEZE = "freeze"
    """Drones are stuck in place but still report."""
    NOISE = "noise"
    """Target estimates get Gaussian noise of ``std_m``."""
    COMM_LOSS = "comm_loss"
    """Drones hear no neighbours for ``duration`` s (they fly on their own reference)."""
    TARGET_LOST = "target_lost"
    """Targets leave every sensor for ``duration`` s."""


DroneIndex = _num(int, ge=0, le=MAX_DRONES)


class _DroneFault(_Table):
    """Common keys of the faults that hit drones."""

    t: TimeOfDay
    drones: Annotated[list[DroneIndex], Field(min_length=1, max_length=MAX_DRONES)] | None = Field(
        None, description="Drone indices (from 0)."
    )
    fraction: _num(float, gt=0, le=1) | None = Field(
        None, description="Share of the drones, drawn with ``seed``."
    )
    seed: _num(int, ge=0) | None = Field(None, description="Seed of the draw (default: seed).")
    window: _num(float, ge=0, le=MAX_DURATION, unit="s") = Field(
        0.0, description="Each drone's fault at a seeded time in [t, t + window]."
    )


class FailFault(_DroneFault):
    """``kind = "fail"``."""

    kind: Literal["fail"] = "fail"


class FreezeFault(_DroneFault):
    """``kind = "freeze"``."""

    kind: Literal["freeze"] = "freeze"


class CommLossFault(_DroneFault):
    """``kind = "comm_loss"``."""

    kind: Literal["comm_loss"] = "comm_loss"
    duration: Duration


class NoiseFault(_Table):
    """``kind = "noise"``."""

    kind: Literal["noise"] = "noise"
    t: TimeOfDay
    std_m: Range
    targets: Annotated[list[TargetName], Field(min_length=1, max_length=MAX_TARGETS)] | None = None
    duration: Duration | None = None


class TargetLostFault(_Table):
    """``kind = "target_lost"``."""

    kind: Literal["target_lost"] = "target_lost"
    t: TimeOfDay
    targets: Annotated[list[TargetName], Field(min_length=1, max_length=MAX_TARGETS)]
    duration: Duration


AnyFault = Annotated[
    FailFault | FreezeFault | CommLossFault | NoiseFault | TargetLostFault,
    Field(discriminator="kind"),
]


class ScenarioFile(_Table):
    """A whole scenario file (the top-level TOML table)."""

    name: ScenarioName
    description: Text = ""
    seed: _num(int, ge=0) = 0
    duration: Duration = 60.0
    record_period: Duration = 0.25
    drones: DronesTable
    inner: InnerTable = InnerTable()
    supervisor: SupervisorTable = SupervisorTable()
    search: SearchTable = SearchTable()
    disturbance: DisturbanceTable = DisturbanceTable()
    regions: dict[RegionName, AnyRegion] = Field(default_factory=dict)
    targets: Annotated[list[TargetTable], Field(max_length=MAX_TARGETS)] = Field(
        default_factory=list
    )
    commands: Annotated[list[CommandTable], Field(max_length=MAX_COMMANDS)] = Field(
        default_factory=list
    )
    faults: Annotated[list[AnyFault], Field(max_length=MAX_FAULTS)] = Field(default_factory=list)

    @property
    def target_names(self) -> tuple[str, ...]:
        """Name of every target (``target<k+1>`` where the file gives none)."""
        return tuple(t.name or f"target{k + 1}" for k, t in enumerate(self.targets))

    @model_validator(mode="after")
    def _consistent(self) -> ScenarioFile:
        inner, sup = self.inner, self.supervisor
        if inner.dt > sup.least_period:
            key = "min_check_period" if sup.check_period == "auto" else "check_period"
            raise _At(
                ("inner", "dt"),
                f"must be <= supervisor.{key} ({sup.least_period:g} s), got {inner.dt:g}",
            )
        for key in ("record_period", "duration"):
            if getattr(self, key) < inner.dt:
                raise _At(
                    (key,), f"must be >= inner.dt ({inner.dt:g} s), got {getattr(self, key):g}"
                )
        seen: dict[float, int] = {}
        for i, c in enumerate(self.commands):
            if c.t > self.duration:
                raise _At(
                    ("commands", i, "t"),
                    f"must be within [0, duration = {self.duration:g}] s, got {c.t:g}",
                )
            if c.t in seen:
                raise _At(
                    ("commands", i, "t"),
                    f"duplicate time {c.t:g} s (also commands[{seen[c.t]}])",
                )
            seen[c.t] = i
        owners: dict[str, int] = {}
        for i, name in enumerate(self.target_names):
            key = name.lower()
            if key in owners:
                raise _At(
                    ("targets", i, "name"),
                    f"duplicate target name {name!r} (also targets[{owners[key]}]; "
                    "names are case-insensitive)",
                )
            if key in {r.lower() for r in self.regions}:
                raise _At(("targets", i, "name"), f"{name!r} is also the name of a region")
            owners[key] = i
        self._check_faults(owners)
        if inner.max_speed is not None and self.disturbance.bound >= inner.max_speed:
            raise _At(
                ("disturbance",),
                f"|wind| + gust = {self.disturbance.bound:g} m/s must be below "
                f"inner.max_speed ({inner.max_speed:g} m/s), or the drones cannot hold station",
            )
        # eq. 5 is sub-stepped in ceil(k dt λ̄ / stability) steps, λ̄ <= 2 Na + Nb + 1
        lam = 2 * self.drones.count + len(self.targets) + 1
        worst = math.ceil(inner.gain * inner.dt * lam / inner.stability)
        if worst > inner.max_substeps:
            raise _At(
                ("inner", "gain"),
                f"gain {inner.gain:g} 1/s with dt {inner.dt:g} s may need {worst} sub-steps per "
                f"step with {self.drones.count} drones (max_substeps {inner.max_substeps}); "
                "lower gain or dt",
            )
        frames = (math.floor(self.duration / max(self.record_period, inner.dt)) + 2) * (
            self.drones.count
        )
        if frames > MAX_RECORDED:
            raise _At(
                ("record_period",),
                f"{self.record_period:g} s records {frames} drone positions over "
                f"{self.duration:g} s (limit {MAX_RECORDED}); raise record_period",
            )
        return self

    def _check_faults(self, owners: dict[str, int]) -> None:
        """Fault times within [0, duration], drone indices in range, targets that exist."""
        n = self.drones.count
        for i, f in enumerate(self.faults):
            if f.t > self.duration:
                raise _At(
                    ("faults", i, "t"),
                    f"must be within [0, duration = {self.duration:g}] s, got {f.t:g}",
                )
            if isinstance(f, _DroneFault):
                if (f.drones is None) == (f.fraction is None):
                    raise _At(
                        ("faults", i),
                        "give either drones = [indices] or fraction = share, not both/none",
                    )
                if f.seed is not None and f.fraction is None:
                    raise _At(("faults", i, "seed"), "only with fraction (it draws the drones)")
                if f.drones is not None and len(set(f.drones)) != len(f.drones):
                    raise _At(("faults", i, "drones"), f"lists a drone twice, got {f.drones}")
                if f.drones is not None and max(f.drones) >= n:
                    raise _At(
                        ("faults", i, "drones"),
                        f"drone indices must be in [0, {n - 1}] ({n} drones), got {max(f.drones)}",
                    )
                if f.fraction is not None and round(f.fraction * n) < 1:
                    raise _At(
                        ("faults", i, "fraction"),
                        f"{f.fraction:g} of {n} drones is no drone",
                    )
            for k, name in enumerate(getattr(f, "targets", None) or ()):
                if name.lower() not in owners:
                    raise _At(
                        ("faults", i, "targets", k),
                        f"no target named {name!r} (targets: {', '.join(self.target_names)})",
                    )


# ------------------------------------------------------------------------- the Scenario
@dataclass(frozen=True)
class Command:
    """An operator command typed at sim time ``t`` (s)."""

    t: float
    text: str


@dataclass(frozen=True)
class FaultEvent:
    """A fault of the world at sim time ``t`` (s), from a ``[[faults]]`` table.

    Attributes
    ----------
    t : float
        Start (s).
    kind : FaultKind
    drones : tuple of int
        Drones it hits (fail, freeze, comm_loss).
    targets : tuple of int
        Targets it hits (noise, target_lost).
    duration : float or None
        How long it lasts (s); None: to the end of the run.
    std_m : float
        Noise standard deviation (m), noise only.
    """

    t: float
    kind: FaultKind
    drones: tuple[int, ...] = ()
    targets: tuple[int, ...] = ()
    duration: float | None = None
    std_m: float = 0.0


@dataclass(frozen=True)
class Scenario:
    """A complete, validated scenario."""

    name: str
    description: str
    seed: int
    duration: float
    record_period: float
    drone_start: np.ndarray
    targets: TargetScript
    inner: InnerLoopConfig
    supervisor: SupervisorConfig
    search: SearchConfig
    disturbance: Disturbance
    regions: dict[str, SearchRegion]
    commands: tuple[Command, ...]
    target_labels: dict[str, str] = field(default_factory=dict)
    faults: tuple[FaultEvent, ...] = ()

    @property
    def n_drones(self) -> int:
        return int(self.drone_start.shape[0])

    def with_seed(self, seed: int) -> Scenario:
        """Same scenario with another seed (the search and detections change; the start and
        gusts are drawn when the file is loaded, so load with ``seed`` to change those too)."""
        return replace(self, seed=int(seed))


def drone_start_positions(drones: DronesTable, seed: int) -> np.ndarray:
    """(Na, 3) start positions from the ``[drones]`` table, metres."""
    n = drones.count
    centre = np.asarray(drones.centre, dtype=float)
    spread = drones.spread
    if drones.start is StartKind.SCATTER:
        rng = np.random.default_rng([seed, 7])
        r = spread * np.sqrt(rng.random(n))
        a = rng.uniform(0, 2 * np.pi, n)
        z = rng.uniform(-0.3 * spread, 0.3 * spread, n) * 0.2
        pts = centre + np.column_stack([r * np.cos(a), r * np.sin(a), z])
    else:
        k = int(np.ceil(np.sqrt(n)))
        i = np.arange(n)
        pad = np.column_stack([(i % k) - (k - 1) / 2, (i // k) - (k - 1) / 2, 0 * i])
        # base: parked on a small pad around the base point, 1 m apart
        pts = centre + (pad if drones.start is StartKind.BASE else spread / max(k - 1, 1) * pad)
    return pts.astype(float)


def _disturbance(spec: DisturbanceTable, seed: int) -> Disturbance:
    parts: list[Disturbance] = []
    if spec.wind is not None:
        parts.append(ConstantWind(spec.wind))
    if spec.gust > 0:
        parts.append(RandomGusts(spec.gust, spec.gust_time, seed))
    if not parts:
        return NoDisturbance()
    return parts[0] if len(parts) == 1 else Sum(tuple(parts))


def fault_events(spec: ScenarioFile) -> tuple[FaultEvent, ...]:
    """The ``[[faults]]`` tables as :class:`FaultEvent` s sorted by time: a ``fraction`` is
    drawn (seeded) as ``round(fraction * count)`` drones; a ``window`` gives each drone its
    own seeded time in ``[t, t + window]``."""
    n = spec.drones.count
    lower = {name.lower(): k for k, name in enumerate(spec.target_names)}
    out: list[FaultEvent] = []
    for i, f in enumerate(spec.faults):
        kind = FaultKind(f.kind)
        if isinstance(f, _DroneFault):
            seed = spec.seed if f.seed is None else f.seed
            rng = np.random.default_rng([seed, 17, i])
            if f.drones is not None:
                drones = np.asarray(f.drones, dtype=np.int64)
            else:
                k = round(f.fraction * n)
                drones = np.sort(rng.choice(n, size=k, replace=False))
            duration = getattr(f, "duration", None)
            if f.window > 0:
                times = f.t + rng.uniform(0.0, f.window, drones.size)
                out += [
                    FaultEvent(float(t), kind, (int(d),), duration=duration)
                    for t, d in zip(times, drones, strict=True)
                ]
            else:
                out.append(FaultEvent(f.t, kind, tuple(int(d) for d in drones), (), duration))
        else:
            names = f.targets if f.targets is not None else spec.target_names
            targets = tuple(sorted({lower[name.lower()] for name in names}))
            out.append(FaultEvent(f.t, kind, (), targets, f.duration, getattr(f, "std_m", 0.0)))
    return tuple(sorted(out, key=lambda e: e.t))


def supervisor_config(table: SupervisorTable) -> SupervisorConfig:
    """The :class:`SupervisorConfig` of a ``[supervisor]`` table (``check_period = "auto"``:
    theory-chosen periods, the default ``check_period`` where none can be computed)."""
    data = table.model_dump()
    if data["check_period"] == "auto":
        data["check_period"] = _default(SupervisorConfig, "check_period")
        data["period_source"] = CheckPeriodSource.THEORY
    return SupervisorConfig(**data)


def with_check_period(sc: Scenario, value: str) -> Scenario:
    """``sc`` with ``supervisor.check_period`` set from a command-line value: ``"auto"``
    (theory-chosen, :class:`CheckPeriodSource`) or seconds in ``[inner.dt, MAX_DURATION]``.

    Raises
    ------
    ScenarioError
        One line naming the bad value.
    """
    sup = sc.supervisor
    if value.strip().lower() == "auto":
        if sup.min_check_period < sc.inner.dt:
            raise ScenarioError(
                f"--check-period auto: min_check_period {sup.min_check_period:g} s is below "
                f"inner.dt {sc.inner.dt:g} s"
            )
        return dataclasses.replace(
            sc, supervisor=dataclasses.replace(sup, period_source=CheckPeriodSource.THEORY)
        )
    try:
        period = float(value)
    except ValueError:
        period = math.nan
    if not (math.isfinite(period) and sc.inner.dt <= period <= MAX_DURATION):
        raise ScenarioError(
            f"--check-period must be 'auto' or seconds in [inner.dt = {sc.inner.dt:g}, "
            f"{MAX_DURATION:g}], got {value!r}"
        )
    return dataclasses.replace(
        sc,
        supervisor=dataclasses.replace(
            sup, check_period=period, period_source=CheckPeriodSource.FIXED
        ),
    )


def to_scenario(spec: ScenarioFile) -> Scenario:
    """The :class:`Scenario` of a validated file."""
    inner = InnerLoopConfig(
        radius=spec.inner.radius,
        gain=spec.inner.gain,
        dt=spec.inner.dt,
        limits=DroneLimits(
            max_speed=spec.inner.max_speed,
            altitude_band=spec.inner.altitude_band,
            d_safe=spec.inner.d_safe,
        ),
        backend=spec.inner.backend,
        skin=spec.inner.skin,
        stability=spec.inner.stability,
        track_gps=spec.inner.track_gps,
        feedforward=spec.inner.feedforward,
        max_substeps=spec.inner.max_substeps,
        integrator=spec.inner.integrator,
        control_rate=spec.inner.control_rate,
        degree_normalised=spec.inner.degree_normalised,
    )
    paths = tuple(
        WaypointPath.create(
            t.waypoints,
            t.speed[0] if len(t.speed) == 1 else t.speed,
            t.dwell[0] if len(t.dwell) == 1 else t.dwell,
            t.start_time,
            name,
            t.label,
        )
        for t, name in zip(spec.targets, spec.target_names, strict=True)
    )
    return Scenario(
        name=spec.name,
        description=spec.description,
        seed=spec.seed,
        duration=spec.duration,
        record_period=spec.record_period,
        drone_start=drone_start_positions(spec.drones, spec.seed),
        targets=TargetScript(paths),
        inner=inner,
        supervisor=supervisor_config(spec.supervisor),
        search=SearchConfig(**spec.search.model_dump()),
        disturbance=_disturbance(spec.disturbance, spec.seed),
        regions=dict(spec.regions),
        commands=tuple(sorted((Command(c.t, c.text) for c in spec.commands), key=lambda c: c.t)),
        target_labels={p.name: p.label for p in paths if p.label},
        faults=fault_events(spec),
    )


# ------------------------------------------------------------------------- error messages
_PLAIN = {
    "missing": "required key missing",
    "int_type": "must be an integer",
    "int_parsing": "must be an integer",
    "int_from_float": "must be an integer",
    "float_type": "must be a finite number",
    "float_parsing": "must be a finite number",
    "finite_number": "must be a finite number",
    "bool_type": "must be true or false",
    "bool_parsing": "must be true or false",
    "string_type": "must be a string",
    "model_type": "must be a table",
    "model_attributes_type": "must be a table",
    "dict_type": "must be a table",
    "list_type": "must be an array",
    "tuple_type": "must be an array",
}


def _peel(tp: Any) -> Any:
    """``tp`` without ``Annotated[...]`` and ``| None``."""
    while True:
        origin = typing.get_origin(tp)
        if origin is Annotated:
            tp = typing.get_args(tp)[0]
        elif origin in (typing.Union, types.UnionType):
            args = [a for a in typing.get_args(tp) if a is not type(None)]
            if len(args) != 1:
                return tp
            tp = args[0]
        else:
            return tp


def _child(tp: Any, key: str | int) -> Any:
    """The type found at ``key`` below the type ``tp`` (None when unknown)."""
    tp = _peel(tp)
    if isinstance(tp, type) and issubclass(tp, BaseModel):
        f = tp.model_fields.get(key) if isinstance(key, str) else None
        return None if f is None else f.annotation
    origin = typing.get_origin(tp)
    if origin in (list, tuple):
        return typing.get_args(tp)[0]
    if origin is dict:
        return typing.get_args(tp)[1]
    if origin in (typing.Union, types.UnionType):  # a discriminated union: key is the tag
        for member in map(_peel, typing.get_args(tp)):
            kind = getattr(member, "model_fields", {}).get("kind")
            if kind is not None and kind.default == key:
                return member
    return None


def _keys_at(loc: tuple[str | int, ...]) -> list[str]:
    """Valid keys of the table at ``loc`` (empty when it is not a table)."""
    tp: Any = ScenarioFile
    for key in loc:
        tp = _child(tp, key)
    tp = _peel(tp)
    return list(tp.model_fields) if isinstance(tp, type) and issubclass(tp, BaseModel) else []


def _path(
    data: Any, loc: tuple[str | int, ...], missing: bool | Literal["all"] = False
) -> tuple[tuple[str | int, ...], str]:
    """(the loc in the file, printed): the keys of ``loc`` present in ``data`` (pydantic adds
    union tags, ``[key]`` marks and indices of a scalar taken as an array), and the last one
    if it is ``missing`` (every one: ``"all"``)."""
    kept: list[str | int] = []
    cur = data
    for n, key in enumerate(loc):
        if isinstance(cur, dict) and key in cur:
            cur = cur[key]
        elif isinstance(cur, list) and isinstance(key, int) and 0 <= key < len(cur):
            cur = cur[key]
        elif missing == "all" or (missing and n == len(loc) - 1):
            cur = None
        else:
            continue
        kept.append(key)
    text = ""
    for key in kept:
        if isinstance(key, int):
            text += f"[{key}]"
        else:
            bare = key and all(ch.isalnum() or ch in "_-" for ch in key)
            text += ("." if text else "") + (key if bare else f'"{key}"')
    return tuple(kept), text


def _show(value: Any) -> str:
    if isinstance(value, dict):
        return "a table"
    if isinstance(value, list) and value and all(isinstance(v, dict) for v in value):
        return "an array of tables"
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def _problem(data: dict, err: dict) -> Problem:
    loc = tuple(err["loc"])
    kind = err["type"]
    cause = (err.get("ctx") or {}).get("error")
    if isinstance(cause, _At):
        _, path = _path(data, loc + cause.rel, missing="all")
        return Problem(path or "(top level)", str(cause))
    if kind in ("union_tag_invalid", "union_tag_not_found"):
        ctx = err.get("ctx") or {}
        _, path = _path(data, (*loc, ctx.get("discriminator", "kind").strip("'")), missing=True)
        tags = ctx.get("expected_tags", "")
        if kind == "union_tag_not_found":
            return Problem(path, f"required key missing (one of {tags})")
        return Problem(path, f"must be one of {tags}, got {ctx.get('tag')!r}")
    kept, path = _path(data, loc, missing=kind == "missing")
    path = path or "(top level)"
    got = f", got {_show(err['input'])}"
    if kind == "extra_forbidden":
        key = str(kept[-1]) if kept else ""
        valid = _keys_at(tuple(k for k in loc[:-1]))
        what = "unknown table" if isinstance(err["input"], dict | list) else "unknown key"
        near = process.extractOne(key, valid, scorer=fuzz.ratio, score_cutoff=60)
        if near is not None:
            return Problem(path, f"{what}; did you mean {near[0]!r}?")
        return Problem(path, f"{what}; valid keys: {', '.join(valid)}")
    if kind == "missing":
        table = _keys_at(loc)
        return Problem(path, "required table missing" if table else "required key missing")
    if kind == "value_error":  # from a validator here or in a region: says what it got
        return Problem(path, err["msg"].removeprefix("Value error, "))
    if kind == "scenario_value":
        return Problem(path, err["msg"] + got)
    if kind in ("too_short", "too_long"):
        ctx = err.get("ctx") or {}
        lo, n = ctx.get("min_length"), ctx.get("actual_length")
        hi = ctx.get("max_length")
        need = lo if kind == "too_short" else hi
        word = "entry" if need == 1 else "entries"
        least = "at least" if kind == "too_short" else "at most"
        return Problem(path, f"must have {least} {need} {word}, got {n}")
    if kind in ("literal_error", "enum"):
        return Problem(path, f"must be one of {err['ctx']['expected']}{got}")
    if kind in _PLAIN:
        return Problem(path, _PLAIN[kind] + ("" if kind.startswith("missing") else got))
    return Problem(path, err["msg"][:1].lower() + err["msg"][1:] + got)


def _error(src: str, problems: list[Problem]) -> ScenarioError:
    shown = "; ".join(f"{p.path}: {p.message}" for p in problems[:3])
    more = f" (+{len(problems) - 3} more)" if len(problems) > 3 else ""
    return ScenarioError(f"{src}: {shown}{more}", tuple(problems))


# ------------------------------------------------------------------------- loading
def parse_scenario(data: dict, src: str = "<scenario>") -> Scenario:
    """Validate a scenario dictionary (as read from TOML) and build the :class:`Scenario`.

    Raises
    ------
    ScenarioError
        One line naming ``src``, the key path and the problem (``problems`` has them all).
    """
    try:
        spec = ScenarioFile.model_validate(data)
    except ValidationError as exc:
        errs = sorted(exc.errors(), key=lambda e: e["type"] != "extra_forbidden")
        raise _error(src, [_problem(data, e) for e in errs]) from None
    try:
        return to_scenario(spec)
    except (TypeError, ValueError) as exc:  # the schema should have caught it: still one line
        raise _error(src, [Problem("(scenario)", str(exc))]) from exc


def builtin_scenarios() -> dict[str, Path]:
    """Name -> path of the scenarios shipped with the package."""
    root = resources.files("uavgent") / "scenarios"
    return {Path(str(p)).stem: Path(str(p)) for p in root.iterdir() if str(p).endswith(".toml")}


def _read(path: Path) -> dict:
    """The TOML table of ``path``; every problem as a :class:`ScenarioError`."""
    if path.is_dir():
        raise ScenarioError(f"{path}: is a directory, not a scenario file")
    if not path.is_file():
        raise ScenarioError(f"{path}: not a regular file")
    try:
        if path.stat().st_size > MAX_FILE_BYTES:
            raise ScenarioError(f"{path}: larger than {MAX_FILE_BYTES // 2**20} MiB")
        raw = path.read_bytes()
    except OSError as exc:
        raise ScenarioError(f"{path}: cannot read: {exc.strerror or exc}") from exc
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise ScenarioError(
            f"{path}: not UTF-8 text (byte 0x{raw[exc.start]:02x} at offset {exc.start}); "
            "save the file as UTF-8"
        ) from exc
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ScenarioError(f"{path}: invalid TOML: {exc}") from exc
    except RecursionError as exc:
        raise ScenarioError(f"{path}: invalid TOML: arrays or tables nested too deeply") from exc


def load_scenario(name_or_path: str | Path, seed: int | None = None) -> Scenario:
    """Load a built-in scenario by name or a TOML file by path; ``seed`` overrides the file's.

    Raises
    ------
    ScenarioError
        A missing/unreadable/undecodable file, invalid TOML or an invalid scenario.
    """
    builtin = builtin_scenarios()
    path = Path(name_or_path)
    if str(name_or_path) in builtin:
        path = builtin[str(name_or_path)]
    elif not path.exists():
        raise ScenarioError(
            f"no scenario {str(name_or_path)!r}: not a file, and the built-in ones are "
            f"{', '.join(sorted(builtin))}"
        )
    if seed is not None and (isinstance(seed, bool) or not isinstance(seed, Integral) or seed < 0):
        raise ScenarioError(f"the seed override must be an integer >= 0, got {seed!r}")
    data = _read(path)
    if seed is not None:
        data["seed"] = int(seed)
    return parse_scenario(data, str(path))

"""Scenario files (TOML): world, drones, targets, radii, timing, disturbance, operator timeline.

Format (every key optional unless marked; units: metres, seconds, m/s)::

    name = "police-chase-1"             # required
    description = "..."
    seed = 0
    duration = 150.0                     # s of simulated time
    record_period = 0.25                 # s between trajectory frames

    [drones]
    count = 24                           # required
    start = "scatter"                    # "scatter" (uniform in a disc) | "base" | "grid"
    centre = [0.0, 0.0, 10.0]
    spread = 15.0                        # disc radius of a scatter start, m

    [inner]                              # see uavgent.inner.world.InnerLoopConfig
    radius = 20.0
    gain = 1.0
    dt = 0.05
    feedforward = true
    track_gps = false
    max_speed = 12.0
    altitude_band = [2.0, 60.0]

    [supervisor]                         # see uavgent.middle.supervisor.SupervisorConfig
    check_period = 5.0
    split_distance = 25.0
    merge_distance = 12.0
    cooldown = 8.0
    default_altitude = 10.0

    [search]                             # see uavgent.middle.search.SearchConfig
    sensing_radius = 15.0
    detect_probability = 1.0

    [disturbance]
    wind = [0.3, 0.0, 0.0]               # constant, m/s
    gust = 0.3                           # bound of random gusts, m/s
    gust_time = 2.0                      # correlation time, s

    [regions.forest]                     # named regions the operator may refer to
    kind = "box"
    xmin = 0.0
    ymin = 0.0
    xmax = 200.0
    ymax = 150.0

    [[targets]]
    name = "car1"
    label = "red car"
    waypoints = [[0, 0, 0], [60, 0, 0]]
    speed = 4.0                          # scalar or one per leg
    dwell = 0.0                          # scalar or one per waypoint
    start_time = 0.0

    [[commands]]
    t = 0.0
    text = "Follow the group of cars in a grid formation."
"""

from __future__ import annotations

import tomllib
from dataclasses import dataclass, field, fields, replace
from importlib import resources
from pathlib import Path

import numpy as np

from uavgent.inner.disturbance import ConstantWind, Disturbance, NoDisturbance, RandomGusts, Sum
from uavgent.inner.targets import TargetScript, WaypointPath
from uavgent.inner.world import DroneLimits, InnerLoopConfig
from uavgent.intent import SearchRegion, parse_region
from uavgent.middle.search import SearchConfig
from uavgent.middle.supervisor import SupervisorConfig

__all__ = ["Command", "Scenario", "ScenarioError", "builtin_scenarios", "load_scenario"]


class ScenarioError(ValueError):
    """A scenario file that cannot be used; the message names the file and the key."""


@dataclass(frozen=True)
class Command:
    """An operator command typed at sim time ``t`` (s)."""

    t: float
    text: str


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

    @property
    def n_drones(self) -> int:
        return int(self.drone_start.shape[0])

    def with_seed(self, seed: int) -> Scenario:
        """Same scenario with another seed (the search and detections change; the start and
        gusts are drawn when the file is loaded, so load with ``seed`` to change those too)."""
        return replace(self, seed=int(seed))


def _section(data: dict, key: str, cls, src: str, rename: dict | None = None) -> object:
    raw = dict(data.get(key, {}))
    rename = rename or {}
    allowed = {f.name for f in fields(cls)} | set(rename)
    unknown = sorted(set(raw) - allowed)
    if unknown:
        raise ScenarioError(
            f"{src}: unknown key(s) {unknown} in [{key}]; allowed: {sorted(allowed)}"
        )
    kwargs = {rename.get(k, k): v for k, v in raw.items()}
    try:
        return cls(**kwargs)
    except (TypeError, ValueError) as exc:
        raise ScenarioError(f"{src}: [{key}] {exc}") from exc


def drone_start_positions(spec: dict, seed: int, src: str) -> np.ndarray:
    """(Na, 3) start positions from the ``[drones]`` table, metres."""
    try:
        n = int(spec["count"])
    except KeyError as exc:
        raise ScenarioError(f"{src}: [drones] needs count") from exc
    if n < 1:
        raise ScenarioError(f"{src}: [drones] count must be >= 1, got {n}")
    start = spec.get("start", "scatter")
    centre = np.asarray(spec.get("centre", [0.0, 0.0, 10.0]), dtype=float)
    spread = float(spec.get("spread", 15.0))
    rng = np.random.default_rng([seed, 7])
    if start == "scatter":
        r = spread * np.sqrt(rng.random(n))
        a = rng.uniform(0, 2 * np.pi, n)
        z = rng.uniform(-0.3 * spread, 0.3 * spread, n) * 0.2
        pts = centre + np.column_stack([r * np.cos(a), r * np.sin(a), z])
    elif start == "base":
        # parked on a small pad around the base point, 1 m apart
        k = int(np.ceil(np.sqrt(n)))
        i = np.arange(n)
        pts = centre + np.column_stack([(i % k) - (k - 1) / 2, (i // k) - (k - 1) / 2, 0 * i])
    elif start == "grid":
        k = int(np.ceil(np.sqrt(n)))
        i = np.arange(n)
        pts = centre + spread / max(k - 1, 1) * np.column_stack(
            [(i % k) - (k - 1) / 2, (i // k) - (k - 1) / 2, 0 * i]
        )
    else:
        raise ScenarioError(f"{src}: [drones] start must be scatter, base or grid, got {start!r}")
    return pts.astype(float)


def _disturbance(spec: dict, seed: int, src: str) -> Disturbance:
    parts: list[Disturbance] = []
    unknown = sorted(set(spec) - {"wind", "gust", "gust_time"})
    if unknown:
        raise ScenarioError(f"{src}: unknown key(s) {unknown} in [disturbance]")
    try:
        if "wind" in spec:
            parts.append(ConstantWind(tuple(float(v) for v in spec["wind"])))
        if float(spec.get("gust", 0.0)) > 0:
            parts.append(RandomGusts(float(spec["gust"]), float(spec.get("gust_time", 2.0)), seed))
    except ValueError as exc:
        raise ScenarioError(f"{src}: [disturbance] {exc}") from exc
    if not parts:
        return NoDisturbance()
    return parts[0] if len(parts) == 1 else Sum(tuple(parts))


def parse_scenario(data: dict, src: str = "<scenario>") -> Scenario:
    """Validate a scenario dictionary (as read from TOML)."""
    if "name" not in data:
        raise ScenarioError(f"{src}: missing name")
    seed = int(data.get("seed", 0))
    inner_raw = dict(data.get("inner", {}))
    limits = DroneLimits(
        max_speed=inner_raw.pop("max_speed", None),
        altitude_band=tuple(inner_raw.pop("altitude_band"))
        if "altitude_band" in inner_raw
        else None,
    )
    inner = replace(_section({"inner": inner_raw}, "inner", InnerLoopConfig, src), limits=limits)
    supervisor = _section(data, "supervisor", SupervisorConfig, src)
    search = _section(data, "search", SearchConfig, src)
    paths = []
    labels = {}
    for k, t in enumerate(data.get("targets", [])):
        try:
            p = WaypointPath.create(
                t["waypoints"],
                t.get("speed", 1.0),
                t.get("dwell", 0.0),
                t.get("start_time", 0.0),
                t.get("name", f"target{k + 1}"),
                t.get("label", ""),
            )
        except (KeyError, ValueError) as exc:
            raise ScenarioError(f"{src}: target {k + 1}: {exc}") from exc
        paths.append(p)
        if p.label:
            labels[p.name] = p.label
    regions = {}
    for name, spec in data.get("regions", {}).items():
        try:
            regions[name] = parse_region(spec)
        except ValueError as exc:
            raise ScenarioError(f"{src}: region {name!r}: {exc}") from exc
    cmds = []
    for c in data.get("commands", []):
        if "t" not in c or "text" not in c:
            raise ScenarioError(f"{src}: every [[commands]] entry needs t and text")
        cmds.append(Command(float(c["t"]), str(c["text"])))
    cmds.sort(key=lambda c: c.t)
    duration = float(data.get("duration", 60.0))
    if not duration > 0:
        raise ScenarioError(f"{src}: duration must be > 0 s")
    return Scenario(
        name=str(data["name"]),
        description=str(data.get("description", "")),
        seed=seed,
        duration=duration,
        record_period=float(data.get("record_period", 0.25)),
        drone_start=drone_start_positions(data.get("drones", {}), seed, src),
        targets=TargetScript(tuple(paths)),
        inner=inner,
        supervisor=supervisor,
        search=search,
        disturbance=_disturbance(data.get("disturbance", {}), seed, src),
        regions=regions,
        commands=tuple(cmds),
        target_labels=labels,
    )


def builtin_scenarios() -> dict[str, Path]:
    """Name -> path of the scenarios shipped with the package."""
    root = resources.files("uavgent") / "scenarios"
    return {Path(str(p)).stem: Path(str(p)) for p in root.iterdir() if str(p).endswith(".toml")}


def load_scenario(name_or_path: str | Path, seed: int | None = None) -> Scenario:
    """Load a built-in scenario by name or a TOML file by path; ``seed`` overrides the file's."""
    builtin = builtin_scenarios()
    path = Path(name_or_path)
    if str(name_or_path) in builtin:
        path = builtin[str(name_or_path)]
    elif not path.exists():
        raise ScenarioError(
            f"no scenario {str(name_or_path)!r}: not a file, and the built-in ones are "
            f"{', '.join(sorted(builtin))}"
        )
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except tomllib.TOMLDecodeError as exc:
        raise ScenarioError(f"{path}: invalid TOML: {exc}") from exc
    if seed is not None:
        data["seed"] = int(seed)
    return parse_scenario(data, str(path))

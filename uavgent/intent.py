"""Outer-layer contract: the structured intent a natural-language command is grounded to.

The paper's outer layer (§3.1, appendix "Motion Descriptor") turns an operator's command
into an intent summary with a reference type ``mode`` in {stationary, track, search},
``tracking``, one group per target mentioned, a formation (default ``grid``),
``even_split`` and ``spacing`` (default 2). This module fixes that contract as pydantic
v2 models so that every interpreter backend -- the embedded deterministic
:class:`uavgent.outer.interpreter.RuleInterpreter` or an LLM constrained by
``Intent.model_json_schema()`` -- produces the same validated object.

Units: all lengths are metres, in the world frame (x east, y north, z up).

Contents
--------
* :class:`SearchRegion` (base) with :class:`BoxRegion` and :class:`PolygonRegion`, the
  bounded area of a ``search`` intent; :data:`AnyRegion` is the discriminated union used
  in fields (``{"kind": "box", ...}`` / ``{"kind": "polygon", ...}``); :func:`parse_region`.
* :class:`GroupSpec` -- one drone group: which targets it follows and in what formation.
* :class:`FormationSize` -- a formation's size as the operator gave it (radius, diameter,
  side or width, :class:`~uavgent.formations.SizeKind`); the spacing is derived from it.
* :class:`Intent` -- the whole grounded command.
* :class:`IntentError` -- a command that cannot be grounded, naming the words at fault.
* :class:`InterpretContext` -- what the interpreter may ground words to (targets, named
  regions, the supervisor's live grouping, limits).
* :func:`check_intent` -- THE check of an intent (any backend's) against a context: a list
  of :class:`Problem` (``kind`` :class:`ProblemKind` grounding / limit, ``message``,
  ``words``); :func:`require_valid` raises the first as an :class:`IntentError`;
  :func:`spacing_problem`, :func:`altitude_problem`, :func:`geofence_problem` are its
  single-value parts (the rule interpreter checks values with them as it parses).

Region geometry is :mod:`shapely` (>= 2.0): see ``docs/decisions/010-intent-contract.md``.
"""

from __future__ import annotations

import functools
import math
from abc import abstractmethod
from collections.abc import Iterable
from dataclasses import dataclass
from enum import StrEnum
from typing import Annotated, Any, Literal

import numpy as np
import shapely
from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    TypeAdapter,
    ValidationInfo,
    field_validator,
    model_validator,
)

from uavgent.formations import (
    FORMATIONS,
    SIZE_KINDS,
    FormationError,
    SizeKind,
    canonical_formation,
    spacing_for_size,
)

__all__ = [
    "MODES",
    "AnyRegion",
    "BoxRegion",
    "FormationName",
    "FormationSize",
    "GroupSpec",
    "Intent",
    "IntentError",
    "InterpretContext",
    "Mode",
    "PolygonRegion",
    "Problem",
    "ProblemKind",
    "SearchRegion",
    "SizeKind",
    "altitude_problem",
    "check_intent",
    "circle_region",
    "geofence_problem",
    "parse_region",
    "require_valid",
    "spacing_problem",
]

MODES: tuple[str, ...] = ("stationary", "track", "search")
Mode = Literal["stationary", "track", "search"]
#: Canonical formation names (an enum in the JSON schema); aliases are accepted on input.
FormationName = Literal[FORMATIONS]  # type: ignore[valid-type]

_AREA_EPS = 1e-9  # m^2; smaller is "no area"
_MAX_VERTICES = 256
_CLEARANCE = 1e-9  # relative to the polygon's size: closer boundary parts count as touching


class IntentError(ValueError):
    """A command (or an intent) that cannot be grounded.

    Attributes
    ----------
    words : list[str]
        The words of the command at fault (lower case, as written), e.g. ``["car 7"]``
        or ``["5000 m"]``; empty when no particular words are to blame (empty text).
    """

    def __init__(self, message: str, words: Iterable[str] = ()) -> None:
        super().__init__(message)
        self.words: list[str] = [str(w) for w in words]

    def __reduce__(self):  # keep `words` through pickling (multiprocessing, caching)
        return (type(self), (str(self), self.words))


# --------------------------------------------------------------------------- regions


def _as_points(points: Any) -> np.ndarray:
    pts = np.asarray(points, dtype=float)
    if pts.ndim == 1 and pts.shape[0] == 2:
        pts = pts[None, :]
    if pts.ndim != 2 or pts.shape[1] != 2:
        raise ValueError(f"points must have shape (N, 2), got {pts.shape}")
    return pts


@functools.lru_cache(maxsize=512)
def _geometry(coords: tuple[tuple[float, float], ...]) -> shapely.Polygon:
    """The (prepared) shapely polygon with boundary vertices ``coords`` (metres, in order).

    Cached by the vertex tuple (regions are immutable); never mutate the result.
    """
    poly = shapely.Polygon(coords)
    shapely.prepare(poly)
    return poly


def _require_kind(schema: dict[str, Any]) -> None:
    """Make the ``kind`` tag required in the JSON schema (it has a Python default)."""
    if "kind" in schema.get("properties", {}):
        req = schema.setdefault("required", [])
        if "kind" not in req:
            req.insert(0, "kind")


class SearchRegion(BaseModel):
    """Base of the bounded 2-D search regions (metres, world frame).

    Construct a concrete region with :class:`BoxRegion`, :class:`PolygonRegion`,
    :meth:`SearchRegion.box`, :meth:`SearchRegion.polygon`, :func:`circle_region` or
    :func:`parse_region` (from a ``{"kind": ...}`` dict / JSON). Regions are immutable.
    """

    model_config = ConfigDict(extra="forbid", frozen=True, json_schema_extra=_require_kind)

    # -- constructors
    @staticmethod
    def box(xmin: float, ymin: float, xmax: float, ymax: float) -> BoxRegion:
        """Axis-aligned box ``[xmin, xmax] x [ymin, ymax]`` (metres)."""
        return BoxRegion(xmin=xmin, ymin=ymin, xmax=xmax, ymax=ymax)

    @staticmethod
    def polygon(vertices: Iterable[Iterable[float]]) -> PolygonRegion:
        """Simple polygon from ``[[x, y], ...]`` vertices (metres, >= 3, in order)."""
        return PolygonRegion(vertices=[tuple(p) for p in vertices])

    # -- geometry (shapely; overridden where a closed form is cheaper)
    @abstractmethod
    def vertices_array(self) -> np.ndarray:
        """Boundary vertices, shape ``(M, 2)`` metres, in order."""

    def geometry(self) -> shapely.Polygon:
        """The region as a prepared :class:`shapely.Polygon` (metres; shared, read-only)."""
        return _geometry(tuple(map(tuple, self.vertices_array().tolist())))

    def area(self) -> float:
        """Area in m^2 (> 0)."""
        return float(self.geometry().area)

    def bounds(self) -> tuple[float, float, float, float]:
        """Bounding box ``(xmin, ymin, xmax, ymax)`` in metres."""
        xmin, ymin, xmax, ymax = self.geometry().bounds
        return (float(xmin), float(ymin), float(xmax), float(ymax))

    def centroid(self) -> tuple[float, float]:
        """Area centroid ``(x, y)`` in metres."""
        c = self.geometry().centroid
        return (float(c.x), float(c.y))

    def contains(self, points: Any, tol: float = 1e-9) -> np.ndarray:
        """Which of ``points`` (shape ``(N, 2)`` or ``(2,)``, metres) lie in the region.

        The boundary, and anything within ``tol`` metres of it, counts as inside. Returns
        a ``(N,)`` bool array.
        """
        pts = _as_points(points)
        poly = self.geometry()
        inside = np.asarray(shapely.intersects_xy(poly, pts[:, 0], pts[:, 1]), dtype=bool)
        if tol > 0.0 and not inside.all():
            xmin, ymin, xmax, ymax = poly.bounds
            near = (
                ~inside
                & (pts[:, 0] >= xmin - tol)
                & (pts[:, 0] <= xmax + tol)
                & (pts[:, 1] >= ymin - tol)
                & (pts[:, 1] <= ymax + tol)
            )
            if near.any():
                inside[near] = shapely.distance(poly, shapely.points(pts[near])) <= tol
        return inside

    def expanded(self, factor: float) -> SearchRegion:
        """The region scaled by ``factor`` (> 0, linear) about its centroid."""
        f = float(factor)
        if not math.isfinite(f) or f <= 0.0:
            raise ValueError(f"expansion factor must be finite and > 0, got {factor!r}")
        c = np.asarray(self.centroid())
        v = c + (self.vertices_array() - c) * f
        return PolygonRegion(vertices=[(float(px), float(py)) for px, py in v])

    def to_polygon(self) -> PolygonRegion:
        """The same region as a :class:`PolygonRegion`."""
        return PolygonRegion(vertices=[(float(x), float(y)) for x, y in self.vertices_array()])

    def within(self, other: SearchRegion, tol: float = 1e-6) -> bool:
        """True if this region lies inside ``other`` grown by ``tol`` m (boundaries may touch)."""
        fence, mine = other.geometry(), self.geometry()
        if shapely.covers(fence, mine):
            return True
        return tol > 0.0 and bool(
            shapely.covers(shapely.buffer(fence, tol, join_style="mitre"), mine)
        )

    def sample_grid(self, cell: float) -> np.ndarray:
        """Centres of a square lattice of pitch ``cell`` (m) that fall in the region.

        The lattice is centred on the bounding box. Returns ``(M, 2)`` metres with
        ``M >= 1``: if no lattice point falls inside, the pitch is halved until one
        does (at most 20 times), and as a last resort the centroid is returned.
        """
        c = float(cell)
        if not math.isfinite(c) or c <= 0.0:
            raise ValueError(f"cell must be finite and > 0 metres, got {cell!r}")
        xmin, ymin, xmax, ymax = self.bounds()
        for _ in range(21):
            nx = max(1, math.floor((xmax - xmin) / c))
            ny = max(1, math.floor((ymax - ymin) / c))
            if nx * ny > 4_000_000:
                raise ValueError(f"cell {c} m gives too many lattice points ({nx * ny})")
            xs = 0.5 * (xmin + xmax) + (np.arange(nx) - (nx - 1) / 2.0) * c
            ys = 0.5 * (ymin + ymax) + (np.arange(ny) - (ny - 1) / 2.0) * c
            gx, gy = np.meshgrid(xs, ys, indexing="xy")
            pts = np.column_stack([gx.ravel(), gy.ravel()])
            pts = pts[self.contains(pts)]
            if len(pts):
                return pts
            c *= 0.5
        return np.asarray([self.centroid()], dtype=float)

    def sample_uniform(self, n: int, rng: np.random.Generator | int | None = None) -> np.ndarray:
        """``n`` points drawn uniformly in the region (rejection sampling), ``(n, 2)`` m."""
        if isinstance(n, bool) or not isinstance(n, int | np.integer) or n < 0:
            raise ValueError(f"n must be an int >= 0, got {n!r}")
        gen = rng if isinstance(rng, np.random.Generator) else np.random.default_rng(rng)
        xmin, ymin, xmax, ymax = self.bounds()
        frac = self.area() / ((xmax - xmin) * (ymax - ymin))
        out: list[np.ndarray] = []
        have = 0
        while have < n:
            k = int((n - have) / max(frac, 1e-3) * 1.2) + 8
            pts = gen.uniform((xmin, ymin), (xmax, ymax), size=(k, 2))
            pts = pts[self.contains(pts, tol=0.0)]
            out.append(pts)
            have += len(pts)
        return np.concatenate(out)[:n] if out else np.zeros((0, 2))


_Coord = Annotated[float, Field(allow_inf_nan=False)]


class BoxRegion(SearchRegion):
    """Axis-aligned rectangle ``[xmin, xmax] x [ymin, ymax]`` (metres, world frame)."""

    kind: Literal["box"] = Field("box", description="Region type tag.")
    xmin: _Coord = Field(description="West edge (m).")
    ymin: _Coord = Field(description="South edge (m).")
    xmax: _Coord = Field(description="East edge (m), > xmin.")
    ymax: _Coord = Field(description="North edge (m), > ymin.")

    @model_validator(mode="after")
    def _check_area(self) -> BoxRegion:
        if not (self.xmax > self.xmin and self.ymax > self.ymin):
            raise ValueError(
                "region has no area: need xmax > xmin and ymax > ymin, got "
                f"x [{self.xmin:g}, {self.xmax:g}], y [{self.ymin:g}, {self.ymax:g}]"
            )
        if (self.xmax - self.xmin) * (self.ymax - self.ymin) <= _AREA_EPS:
            raise ValueError("region has no area")
        return self

    def vertices_array(self) -> np.ndarray:
        return np.array(
            [
                [self.xmin, self.ymin],
                [self.xmax, self.ymin],
                [self.xmax, self.ymax],
                [self.xmin, self.ymax],
            ],
            dtype=float,
        )

    def area(self) -> float:
        return (self.xmax - self.xmin) * (self.ymax - self.ymin)

    def bounds(self) -> tuple[float, float, float, float]:
        return (self.xmin, self.ymin, self.xmax, self.ymax)

    def centroid(self) -> tuple[float, float]:
        return (0.5 * (self.xmin + self.xmax), 0.5 * (self.ymin + self.ymax))

    def contains(self, points: Any, tol: float = 1e-9) -> np.ndarray:
        pts = _as_points(points)
        return (
            (pts[:, 0] >= self.xmin - tol)
            & (pts[:, 0] <= self.xmax + tol)
            & (pts[:, 1] >= self.ymin - tol)
            & (pts[:, 1] <= self.ymax + tol)
        )

    def expanded(self, factor: float) -> BoxRegion:
        f = float(factor)
        if not math.isfinite(f) or f <= 0.0:
            raise ValueError(f"expansion factor must be finite and > 0, got {factor!r}")
        cx, cy = self.centroid()
        hx, hy = 0.5 * (self.xmax - self.xmin) * f, 0.5 * (self.ymax - self.ymin) * f
        return BoxRegion(xmin=cx - hx, ymin=cy - hy, xmax=cx + hx, ymax=cy + hy)


class PolygonRegion(SearchRegion):
    """Simple (non-self-intersecting) polygon, vertices in order (metres, world frame).

    Consecutive duplicate vertices, and a closing vertex equal to the first one, are dropped
    (GeoJSON-style rings accepted); other repeated vertices are an error.
    """

    kind: Literal["polygon"] = Field("polygon", description="Region type tag.")
    vertices: list[tuple[_Coord, _Coord]] = Field(
        min_length=3,
        max_length=_MAX_VERTICES + 1,
        description="Boundary vertices [[x, y], ...] in metres, in order (>= 3).",
    )

    @field_validator("vertices", mode="after")
    @classmethod
    def _check_vertices(cls, v: list[tuple[float, float]]) -> list[tuple[float, float]]:
        v = [(float(x), float(y)) for x, y in v]
        # drop consecutive duplicates, including a closing vertex equal to the first
        v = [p for i, p in enumerate(v) if p != v[i - 1]] or v[:1]
        if len(v) < 3:
            raise ValueError("region has no area: fewer than 3 distinct vertices")
        if len(v) > _MAX_VERTICES:
            raise ValueError(f"polygon has more than {_MAX_VERTICES} vertices")
        if len(set(v)) != len(v):
            raise ValueError("polygon has a repeated vertex")
        arr = np.asarray(v, dtype=float)
        scale = max(1.0, float(np.ptp(arr, axis=0).max()))
        centred = (arr - arr.mean(axis=0)) / scale
        if np.linalg.svd(centred, compute_uv=False)[-1] <= 1e-9:
            raise ValueError("region has no area: the polygon's vertices are collinear")
        poly = shapely.Polygon(arr)
        # invalid: crossing or touching edges, spikes; a clearance this small would turn
        # invalid under rounding (e.g. in expanded())
        if not shapely.is_valid(poly) or shapely.minimum_clearance(poly) <= _CLEARANCE * scale:
            raise ValueError("polygon edges intersect each other (not a simple polygon)")
        if poly.area <= _AREA_EPS * scale * scale:
            raise ValueError("region has no area")
        return v

    def vertices_array(self) -> np.ndarray:
        return np.asarray(self.vertices, dtype=float)


#: Discriminated union used for region fields and :func:`parse_region`.
AnyRegion = Annotated[BoxRegion | PolygonRegion, Field(discriminator="kind")]
_REGION_ADAPTER: TypeAdapter[Any] = TypeAdapter(AnyRegion)


def parse_region(obj: Any) -> SearchRegion:
    """Build a region from a :class:`SearchRegion`, a ``{"kind": ...}`` dict or JSON text.

    Raises ``pydantic.ValidationError`` (a ``ValueError``) when invalid.
    """
    if isinstance(obj, SearchRegion):
        return obj
    if isinstance(obj, str | bytes):
        return _REGION_ADAPTER.validate_json(obj)
    return _REGION_ADAPTER.validate_python(obj)


def circle_region(cx: float, cy: float, radius: float, n: int = 32) -> PolygonRegion:
    """Regular ``n``-gon *circumscribing* the disc of ``radius`` m about ``(cx, cy)``.

    The polygon contains the whole disc (its vertices are at ``radius / cos(pi / n)``),
    so a search of the polygon covers the requested circle.
    """
    r = float(radius)
    if not math.isfinite(r) or r <= 0.0:
        raise ValueError(f"region has no area: radius must be > 0, got {radius!r}")
    if n < 3:
        raise ValueError(f"n must be >= 3, got {n}")
    big = r / math.cos(math.pi / n)
    th = 2.0 * math.pi * np.arange(n) / n
    return PolygonRegion(
        vertices=[(float(cx + big * math.cos(t)), float(cy + big * math.sin(t))) for t in th]
    )


# ---------------------------------------------------------------------------- intent


def _canonical_or_value_error(v: Any) -> Any:
    if isinstance(v, str):
        try:
            return canonical_formation(v)
        except FormationError as exc:
            raise ValueError(str(exc)) from None
    return v


class GroupSpec(BaseModel):
    """One drone group: the target(s) it is anchored to and its formation.

    Exactly one of ``targets`` (non-empty list of target names) and
    ``all_targets=True`` (every target, as one collective group; the supervisor may
    split it when the targets diverge) describes the anchor.
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    targets: list[Annotated[str, Field(min_length=1, max_length=64)]] = Field(
        default_factory=list,
        max_length=64,
        description="Names of the targets this group follows (e.g. ['car1']). "
        "Empty when all_targets is true; 'all' is not a name.",
    )
    all_targets: bool = Field(
        False, description="True: the group follows all targets collectively."
    )
    formation: FormationName | None = Field(
        None,
        description="Formation of this group; null means the intent's default formation.",
    )
    drones: int | None = Field(
        None, ge=1, le=10_000, description="Number of drones in this group; null = automatic."
    )

    @field_validator("formation", mode="before")
    @classmethod
    def _canon(cls, v: Any) -> Any:
        return _canonical_or_value_error(v)

    @model_validator(mode="after")
    def _check_anchor(self) -> GroupSpec:
        lowered = [t.strip().lower() for t in self.targets]
        if "all" in lowered:
            raise ValueError("'all' is not a target name; set all_targets=true instead")
        if any(not t.strip() for t in self.targets):
            raise ValueError("target names must be non-empty")
        if len(set(self.targets)) != len(self.targets):
            raise ValueError(f"duplicate target names in group: {self.targets}")
        if self.all_targets and self.targets:
            raise ValueError("give either targets or all_targets=true, not both")
        if not self.all_targets and not self.targets:
            raise ValueError("a group needs targets (non-empty) or all_targets=true")
        return self

    def target_names(self, all_names: Iterable[str]) -> tuple[str, ...]:
        """The concrete target names of this group given every target's name."""
        return tuple(all_names) if self.all_targets else tuple(self.targets)


class FormationSize(BaseModel):
    """A formation size as the operator gave it, e.g. a ring of 2 m radius (metres)."""

    # What each kind means for each shape: uavgent.formations.size_of; the spacing of a
    # group of n drones is derived at plan time (uavgent.formations.spacing_for_size).
    model_config = ConfigDict(extra="forbid", frozen=True)

    kind: SizeKind = Field(
        description="Which size was given: 'radius', 'diameter', 'side' or 'width'."
    )
    value_m: float = Field(
        gt=0.0, le=10_000.0, allow_inf_nan=False, description="The size in metres (> 0)."
    )

    def words(self) -> str:
        """The size as the operator's words, e.g. ``"2 m radius"``."""
        return f"{_num(self.value_m)} m {self.kind.value}"


class Intent(BaseModel):
    """A grounded operator command (the paper's intent summary, extended).

    Fields ``mode``, ``tracking``, ``groups``, ``formation``, ``even_split`` and
    ``spacing`` are the Motion Descriptor output; the others carry what §3.1 needs for
    the search reference type and for stateful edits. Lengths are metres.

    Normalisation on validation: ``tracking`` may be omitted (it is derived from
    ``mode``), groups without a formation get ``formation``, and ``on_detect`` defaults to
    ``"circle"`` in search mode. Formation aliases ("ring", "wedge", ...) are accepted and
    stored canonically.

    ``formation_size`` (optional) replaces ``spacing``: every group's spacing is then
    derived from the size and the group's drone count when the middle layer plans it
    (:func:`uavgent.formations.spacing_for_size`); :func:`check_intent` checks the derived
    spacings and that the size kind fits each shape.
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    mode: Mode = Field(
        description="Reference type: 'track' (relative to moving targets), 'search' "
        "(explore a bounded region, then gather at the found target) or 'stationary' "
        "(world frame)."
    )
    tracking: bool = Field(description="True exactly when mode == 'track'.")
    groups: list[GroupSpec] = Field(
        default_factory=list,
        max_length=64,
        description="One group per target mentioned (or one collective all_targets group). "
        "Required (>= 1) in track mode; kept when tracking is stopped.",
    )
    formation: FormationName = Field(
        "grid", description="Default formation (for groups that do not name one)."
    )
    even_split: bool = Field(
        False,
        description="True only if the operator said 'evenly', 'equally' or 'balanced': "
        "share the drones equally among the groups.",
    )
    spacing: float = Field(
        2.0,
        gt=0.0,
        le=1000.0,
        allow_inf_nan=False,
        description="Distance between neighbouring drones (m); not used when "
        "formation_size is given.",
    )
    formation_size: FormationSize | None = Field(
        None,
        description="Size of each group's formation as the operator gave it (radius, "
        "diameter, side or width in m); null = use spacing. When given, the spacing of "
        "each group is derived from it and the group's drone count.",
    )
    altitude: float | None = Field(
        None,
        ge=0.0,
        le=10_000.0,
        allow_inf_nan=False,
        description="Flight altitude above ground (m); null = scenario default.",
    )
    search_region: AnyRegion | None = Field(
        None,
        description="Bounded region to search (metres). Required in search mode; kept "
        "(unused) in other modes so a search can be resumed.",
    )
    search_target: str | None = Field(
        None, max_length=200, description="What is sought, e.g. 'missing person'."
    )
    on_detect: FormationName | None = Field(
        None,
        description="Formation all drones take around the found target (search mode); "
        "defaults to 'circle' in search mode.",
    )
    hold_position: bool = Field(
        False,
        description="Stationary only: hold where the swarm currently is (after 'stop').",
    )
    raw_text: str = Field("", max_length=4000, description="The operator's command text.")

    @model_validator(mode="before")
    @classmethod
    def _fill_defaults(cls, data: Any) -> Any:
        if not isinstance(data, dict):
            return data
        data = dict(data)
        mode = data.get("mode")
        if "tracking" not in data and mode in MODES:
            data["tracking"] = mode == "track"
        if mode == "search" and data.get("on_detect") is None:
            data["on_detect"] = "circle"
        default = data.get("formation", "grid")
        try:
            default = canonical_formation(default) if isinstance(default, str) else default
        except FormationError:
            return data  # the field validator reports it
        groups = data.get("groups")
        if isinstance(groups, list | tuple):
            filled = []
            for g in groups:
                if isinstance(g, GroupSpec) and g.formation is None:
                    g = g.model_copy(update={"formation": default})
                elif isinstance(g, dict) and g.get("formation") is None:
                    g = {**g, "formation": default}
                filled.append(g)
            data["groups"] = filled
        return data

    @field_validator("formation", "on_detect", mode="before")
    @classmethod
    def _canon(cls, v: Any) -> Any:
        return _canonical_or_value_error(v)

    @model_validator(mode="after")
    def _check(self) -> Intent:
        if self.tracking != (self.mode == "track"):
            raise ValueError(f"tracking must be {self.mode == 'track'} when mode is {self.mode!r}")
        if self.mode == "track" and not self.groups:
            raise ValueError("track mode needs at least one group")
        if self.mode == "search" and self.search_region is None:
            raise ValueError("search mode needs a search_region")
        if self.hold_position and self.mode != "stationary":
            raise ValueError("hold_position is only valid in stationary mode")
        seen: set[str] = set()
        for g in self.groups:
            if g.all_targets and len(self.groups) > 1:
                raise ValueError("an all_targets group must be the only group")
            for t in g.targets:
                if t in seen:
                    raise ValueError(f"target {t!r} is in more than one group")
                seen.add(t)
        return self

    # -- helpers
    def to_json(self, **kwargs: Any) -> str:
        """JSON text (``model_dump_json``)."""
        return self.model_dump_json(**kwargs)

    @classmethod
    def from_json(cls, text: str | bytes) -> Intent:
        """Parse and validate JSON text (raises ``pydantic.ValidationError``)."""
        return cls.model_validate_json(text)

    def replace(self, **changes: Any) -> Intent:
        """A new, re-validated intent with ``changes`` applied."""
        data = self.model_dump()
        data.update(changes)
        if "mode" in changes and "tracking" not in changes:
            data.pop("tracking", None)
        return Intent.model_validate(data)

    def describe(self) -> str:
        """The intent as one canonical English sentence (the operator's read-back).

        Examples
        --------
        >>> Intent(mode="track", groups=[GroupSpec(targets=["car1"], formation="circle"),
        ...     GroupSpec(targets=["car2", "car3"], formation="square")], raw_text="x",
        ...     even_split=True).describe()
        'Track car1 in a circle and car2 and car3 together in a square, 2 m apart, groups balanced.'
        >>> Intent(mode="stationary", hold_position=True, raw_text="x").describe()
        'Stop tracking and hold every group where it is.'
        >>> Intent(mode="track", groups=[GroupSpec(targets=["car1"], formation="circle")],
        ...     formation_size=FormationSize(kind="radius", value_m=5), raw_text="x").describe()
        'Track car1 in a circle of 5 m radius.'
        """
        return _describe(self)


def _num(x: float) -> str:
    return f"{x:.4g}"


def _shape(formation: str | None) -> str:
    name = {"v": "V"}.get(formation or "grid", formation or "grid")
    return f"an {name}" if name[0] in "aeiouAEIOU" else f"a {name}"


def _and(parts: list[str]) -> str:
    return parts[0] if len(parts) == 1 else ", ".join(parts[:-1]) + " and " + parts[-1]


def _or(parts: list[str]) -> str:
    return parts[0] if len(parts) == 1 else ", ".join(parts[:-1]) + " or " + parts[-1]


def _region_words(region: SearchRegion) -> str:
    x0, y0, x1, y1 = (_num(v) for v in region.bounds())
    if isinstance(region, BoxRegion):
        return f"the box x {x0} to {x1} m, y {y0} to {y1} m"
    n = region.vertices_array().shape[0]
    return f"the {n}-sided polygon within x {x0} to {x1} m, y {y0} to {y1} m"


def _size_words(size: FormationSize, each: bool = False) -> str:
    """``"of 5 m radius"``, ``"with 5 m sides"``, ``"5 m wide"`` (``each``: for every group)."""
    v = _num(size.value_m)
    words = {
        SizeKind.RADIUS: f"of {v} m radius",
        SizeKind.DIAMETER: f"of {v} m diameter",
        SizeKind.SIDE: f"with {v} m sides",
        SizeKind.WIDTH: f"{v} m wide",
    }[size.kind]
    return f"each {words}" if each else words


def _sentence(head: str, tail: list[str]) -> str:
    return f"{head}, {', '.join(tail)}." if tail else f"{head}."


def _describe(intent: Intent) -> str:
    size = intent.formation_size
    tail = [] if size is not None else [f"{_num(intent.spacing)} m apart"]
    if intent.altitude is not None:
        tail.append(f"at {_num(intent.altitude)} m altitude")
    if intent.mode == "track":
        groups = []
        one = len(intent.groups) == 1
        for g in intent.groups:
            who = "all targets" if g.all_targets else _and(list(g.targets))
            if len(g.targets) > 1:
                who += " together"
            shape = _shape(g.formation or intent.formation)
            if size is not None and one:
                shape += f" {_size_words(size)}"
            count = f" with {g.drones} drones" if g.drones else ""
            groups.append(f"{who} in {shape}{count}")
        if size is not None and not one:
            tail.insert(0, _size_words(size, each=True))
        if intent.even_split:
            tail.append("groups balanced")
        return _sentence(f"Track {_and(groups)}", tail)
    if intent.mode == "stationary":
        if intent.hold_position:
            at = f" at {_num(intent.altitude)} m altitude" if intent.altitude is not None else ""
            return f"Stop tracking and hold every group where it is{at}."
        shape = _shape(_stationary_shape(intent))
        if size is not None:
            shape += f" {_size_words(size)}"
        return _sentence(f"Hold station in {shape}", tail)
    region = intent.search_region
    where = _region_words(region) if region is not None else "the area"
    what = intent.search_target or "the target"
    if what.split()[0].lower() not in ("the", "a", "an"):
        what = f"the {what}"
    alt = f" at {_num(intent.altitude)} m altitude" if intent.altitude is not None else ""
    on = _shape(intent.on_detect or "circle")
    if size is not None:
        return (
            f"Search {where} for {what}{alt}; when found, form {on} {_size_words(size)} around it."
        )
    return (
        f"Search {where} for {what}{alt}; when found, form {on} around it, "
        f"{_num(intent.spacing)} m apart."
    )


def _stationary_shape(intent: Intent) -> str:
    """The formation a (non-hold) stationary intent takes."""
    return (intent.groups[0].formation if intent.groups else None) or intent.formation


# --------------------------------------------------------------------------- context


_Finite = Annotated[float, Field(allow_inf_nan=False)]
_Band = tuple[_Finite, _Finite]


class InterpretContext(BaseModel):
    """What a command may be grounded to (keyword-only, immutable, validated by pydantic).

    Invalid or unknown fields raise ``pydantic.ValidationError`` (a ``ValueError``), as
    does assigning to a field.

    Attributes
    ----------
    n_drones : int
        Drones in the swarm (>= 1).
    target_names : tuple[str, ...]
        Target names, e.g. ``("car1", "car2", "car3")`` or ``("person",)``. Names are
        matched case-insensitively, with or without a space before a trailing number
        ("car1", "car 1", "car one"); "all" is reserved.
    target_labels : Mapping[str, str]
        Name -> description, e.g. ``{"car1": "red car"}`` ("the red car" -> car1).
    regions : Mapping[str, SearchRegion]
        Named regions of the scenario map, e.g. ``{"forest": BoxRegion(...)}`` (dicts
        in ``{"kind": ...}`` form are converted).
    current_groups : tuple[tuple[str, ...], ...]
        The supervisor's live grouping of targets, in order; "group 2" is
        ``current_groups[1]``.
    altitude_band : (float, float)
        Allowed altitudes (m).
    spacing_range : (float, float)
        Allowed neighbour spacing (m), low end > 0.
    geofence : SearchRegion | None
        Search regions must lie inside it; "the whole area" means it.
    default_altitude : float
        Altitude (m) assumed when the current intent has none, as the base of relative
        changes ("fly higher").
    altitude_step : float
        Change (m) for "higher"/"lower" without a number.
    """

    model_config = ConfigDict(extra="forbid", frozen=True, coerce_numbers_to_str=True)

    n_drones: int
    target_names: tuple[str, ...] = ()
    target_labels: dict[str, str] = Field(default_factory=dict)
    regions: dict[str, AnyRegion] = Field(default_factory=dict)
    current_groups: tuple[tuple[str, ...], ...] = ()
    altitude_band: _Band = (2.0, 120.0)
    spacing_range: _Band = (0.5, 50.0)
    geofence: AnyRegion | None = None
    default_altitude: Annotated[_Finite, Field(ge=0.0)] = 10.0
    altitude_step: Annotated[_Finite, Field(ge=0.0)] = 5.0

    @field_validator("n_drones", mode="before")
    @classmethod
    def _whole_count(cls, n: Any) -> int:
        if isinstance(n, bool) or not isinstance(n, int | np.integer) or n < 1:
            raise ValueError(f"n_drones must be an int >= 1, got {n!r}")
        return int(n)

    @field_validator("target_names", mode="after")
    @classmethod
    def _names(cls, names: tuple[str, ...]) -> tuple[str, ...]:
        for t in names:
            if not t.strip():
                raise ValueError("target names must be non-empty")
            if t.strip().lower() == "all":
                raise ValueError("'all' is reserved and cannot be a target name")
        if len({t.lower() for t in names}) != len(names):
            raise ValueError(f"target names must be unique (case-insensitive): {names}")
        return names

    @field_validator("regions", mode="after")
    @classmethod
    def _region_names(cls, regions: dict[str, SearchRegion]) -> dict[str, SearchRegion]:
        if any(not k.strip() for k in regions):
            raise ValueError("region names must be non-empty")
        return regions

    @field_validator("altitude_band", "spacing_range", mode="after")
    @classmethod
    def _band(cls, band: tuple[float, float], info: ValidationInfo) -> tuple[float, float]:
        lo, hi = band
        if lo > hi:
            raise ValueError(f"{info.field_name} must have low <= high, got {band!r}")
        if info.field_name == "spacing_range" and lo <= 0.0:
            raise ValueError(f"spacing_range low end must be > 0, got {lo}")
        return band

    @model_validator(mode="after")
    def _known_targets(self) -> InterpretContext:
        names = self.target_names
        unknown = sorted(set(self.target_labels) - set(names))
        if unknown:
            raise ValueError(f"target_labels name unknown targets: {unknown}")
        seen: set[str] = set()
        for g in self.current_groups:
            if not g:
                raise ValueError("current_groups must not contain empty groups")
            for t in g:
                if t not in names:
                    raise ValueError(f"current_groups names unknown target {t!r}")
                if t in seen:
                    raise ValueError(f"target {t!r} is in more than one current group")
                seen.add(t)
        return self


def _fmt(x: float) -> str:
    return f"{x:.6g}"


# ----------------------------------------------------------------------------- check


class ProblemKind(StrEnum):
    """Class of a :class:`Problem` (the value is the LLM answer-error kind).

    ``GROUNDING``: the intent names something the context does not have (unknown
    targets, track mode without targets). ``LIMIT``: a number outside the context's
    limits (spacing, altitude, geofence, drone or group counts); an LLM is never
    re-prompted for these (it would be invited to clamp the request silently).
    """

    GROUNDING = "grounding"
    LIMIT = "limit"


@dataclass(frozen=True)
class Problem:
    """One reason why an intent does not fit an :class:`InterpretContext`.

    Attributes
    ----------
    kind : ProblemKind
        Grounding or limit.
    message : str
        Human-readable reason.
    words : tuple[str, ...]
        The words at fault (e.g. ``("car7",)`` or ``("60 m",)``); empty when none in
        particular.
    """

    kind: ProblemKind
    message: str
    words: tuple[str, ...] = ()

    def error(self) -> IntentError:
        """This problem as an :class:`IntentError` (to raise)."""
        return IntentError(self.message, self.words)


def _band_problem(
    what: str, band_name: str, value: float, band: tuple[float, float], words: str | None
) -> Problem | None:
    lo, hi = band
    if lo <= value <= hi:
        return None
    said = f" ({words!r})" if words else ""
    return Problem(
        ProblemKind.LIMIT,
        f"{what} {_fmt(value)} m{said} is outside the allowed {band_name} "
        f"[{_fmt(lo)}, {_fmt(hi)}] m",
        (words or f"{_fmt(value)} m",),
    )


def spacing_problem(
    spacing: float, context: InterpretContext, words: str | None = None
) -> Problem | None:
    """The problem of ``spacing`` (m) outside ``context.spacing_range``, else None.

    ``words`` are the command's words that gave the value (quoted in the message); by
    default the value itself (``"60 m"``).
    """
    return _band_problem("spacing", "range", spacing, context.spacing_range, words)


def altitude_problem(
    altitude: float, context: InterpretContext, words: str | None = None
) -> Problem | None:
    """The problem of ``altitude`` (m) outside ``context.altitude_band``, else None."""
    return _band_problem("altitude", "band", altitude, context.altitude_band, words)


def geofence_problem(
    region: SearchRegion, context: InterpretContext, words: str | None = None
) -> Problem | None:
    """The problem of a search ``region`` not inside ``context.geofence``, else None."""
    if context.geofence is None or region.within(context.geofence):
        return None
    said = f" {words!r}" if words else ""
    return Problem(
        ProblemKind.LIMIT,
        f"the search region{said} leaves the geofence",
        (words,) if words else (),
    )


def _balanced(n: int, k: int) -> list[int]:
    """``n`` drones shared over ``k`` groups, sizes differing by at most one (extra first)."""
    return [n // k + (i < n % k) for i in range(k)] if k > 0 else []


def _nominal_groups(intent: Intent, n_drones: int) -> list[tuple[str, int]]:
    """``(shape, drones)`` of each group the intent asks for, as the planner would share them.

    Track: one group per group spec (an ``all_targets`` group is the only one), drone counts
    as requested, the rest balanced (all balanced when the request does not fit); stationary
    (not holding) and search (the ``on_detect`` rally): one group of every drone. The
    supervisor may later split or merge groups as the targets move; the plan derives the
    spacing again for the groups it builds.
    """
    if intent.mode == "search":
        return [(intent.on_detect or "circle", n_drones)]
    if intent.mode == "stationary":
        return [] if intent.hold_position else [(_stationary_shape(intent), n_drones)]
    specs = intent.groups
    shapes = [g.formation or intent.formation for g in specs]
    req = [g.drones for g in specs]
    fixed = sum(r for r in req if r is not None)
    free = [i for i, r in enumerate(req) if r is None]
    if any(r is not None for r in req) and fixed <= n_drones and (free or fixed == n_drones):
        rest = iter(_balanced(n_drones - fixed, len(free)))
        sizes = [r if r is not None else next(rest) for r in req]
    else:
        sizes = _balanced(n_drones, len(specs))
    return list(zip(shapes, sizes, strict=True))


def _size_problems(intent: Intent, context: InterpretContext) -> list[Problem]:
    """Problems of ``intent.formation_size``: a kind a shape has not (grounding), or a
    derived spacing outside ``context.spacing_range`` (limit), once per (shape, drones)."""
    size = intent.formation_size
    if size is None:
        return []
    words = size.words()
    lo, hi = context.spacing_range
    out: list[Problem] = []
    seen: set[tuple[str, int]] = set()
    for shape, n in _nominal_groups(intent, context.n_drones):
        if (shape, n) in seen:
            continue
        seen.add((shape, n))
        if size.kind not in SIZE_KINDS[shape]:
            valid = _or(sorted(k.value for k in SIZE_KINDS[shape]))
            out.append(
                Problem(
                    ProblemKind.GROUNDING,
                    f"a {shape} has no {size.kind.value} ({words!r}); give its {valid}",
                    (words,),
                )
            )
            continue
        if n < 2:
            continue  # one drone (or none): no spacing to derive
        spacing = spacing_for_size(shape, n, size)
        if lo <= spacing <= hi:
            continue
        need = f"at least {_fmt(lo)} m is needed" if spacing < lo else f"at most {_fmt(hi)} m"
        if spacing > hi:
            need += " is allowed"
        out.append(
            Problem(
                ProblemKind.LIMIT,
                f"a {shape} {_size_words(size)} for {n} drones gives {spacing:.3g} m "
                f"spacing; {need}",
                (words,),
            )
        )
    return out


def check_intent(intent: Intent, context: InterpretContext) -> list[Problem]:
    """Every problem of an intent (from any backend) in ``context``, in a fixed order.

    The one check of an intent against the context limits, used by the rule interpreter
    (through :func:`require_valid`) and the LLM answer validation. In order: unknown
    target names (one problem per group), track mode without targets, more groups than
    drones, group drone counts exceeding the swarm, spacing, altitude, search region
    outside the geofence. An empty list means the intent fits.

    With a ``formation_size`` the spacing check is on the spacings derived from it for
    each group (the drones shared as the planner shares them; ``spacing`` itself is not
    used), and a size kind that a group's shape has not (``side`` of a circle) is a
    grounding problem.
    """
    out: list[Problem | None] = []
    names = set(context.target_names)
    for g in intent.groups:
        bad = [t for t in g.targets if t not in names]
        if bad:
            out.append(
                Problem(
                    ProblemKind.GROUNDING,
                    f"unknown target(s) {bad}; known targets: {list(context.target_names)}",
                    tuple(bad),
                )
            )
    if intent.mode == "track" and not context.target_names:
        out.append(Problem(ProblemKind.GROUNDING, "track mode, but this scenario has no targets"))
    n = context.n_drones
    if len(intent.groups) > n:
        out.append(Problem(ProblemKind.LIMIT, f"{len(intent.groups)} groups but only {n} drones"))
    total = sum(g.drones or 0 for g in intent.groups)
    if total > n:
        out.append(
            Problem(
                ProblemKind.LIMIT,
                f"groups ask for {total} drones but the swarm has {n}",
                tuple(f"{g.drones} drones" for g in intent.groups if g.drones),
            )
        )
    if intent.formation_size is None:
        out.append(spacing_problem(intent.spacing, context))
    else:
        out.extend(_size_problems(intent, context))
    if intent.altitude is not None:
        out.append(altitude_problem(intent.altitude, context))
    if intent.search_region is not None:
        out.append(geofence_problem(intent.search_region, context))
    return [p for p in out if p is not None]


def require_valid(intent: Intent, context: InterpretContext) -> Intent:
    """Return ``intent`` unchanged if :func:`check_intent` finds no problem.

    Raises
    ------
    IntentError
        The first problem's message, naming its words.
    """
    problems = check_intent(intent, context)
    if problems:
        raise problems[0].error()
    return intent

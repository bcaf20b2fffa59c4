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
* :class:`Intent` -- the whole grounded command.
* :class:`IntentError` -- a command that cannot be grounded, naming the words at fault.
* :class:`InterpretContext` -- what the interpreter may ground words to (targets, named
  regions, the supervisor's live grouping, limits).
* :func:`check_intent` -- check an intent (e.g. an LLM's) against a context.
"""

from __future__ import annotations

import math
from abc import abstractmethod
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from typing import Annotated, Any, Literal

import numpy as np
from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    TypeAdapter,
    field_validator,
    model_validator,
)

from uavgent.formations import FORMATIONS, FormationError, canonical_formation

__all__ = [
    "MODES",
    "AnyRegion",
    "BoxRegion",
    "FormationName",
    "GroupSpec",
    "Intent",
    "IntentError",
    "InterpretContext",
    "Mode",
    "PolygonRegion",
    "SearchRegion",
    "check_intent",
    "circle_region",
    "parse_region",
]

MODES: tuple[str, ...] = ("stationary", "track", "search")
Mode = Literal["stationary", "track", "search"]
#: Canonical formation names (an enum in the JSON schema); aliases are accepted on input.
FormationName = Literal[FORMATIONS]  # type: ignore[valid-type]

_AREA_EPS = 1e-9  # m^2; smaller is "no area"
_MAX_VERTICES = 256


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


def _shoelace(v: np.ndarray) -> float:
    """Signed area (m^2) of the closed polygon with vertices ``v`` (counter-clockwise > 0)."""
    x, y = v[:, 0], v[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y))


def _orient(ax, ay, bx, by, cx, cy, tol=0.0):
    """Sign of the cross product (b - a) x (c - a), vectorised; |cross| <= tol counts as 0."""
    cross = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax)
    return np.where(np.abs(cross) <= tol, 0.0, np.sign(cross))


def _cross_tol(*arrays: np.ndarray) -> float:
    """Collinearity tolerance (m^2) for polygons of the size of ``arrays``."""
    scale = max(1.0, max(float(np.abs(a).max()) for a in arrays))
    return 1e-12 * scale * scale


def _point_segment_distance(r: np.ndarray, p: np.ndarray, q: np.ndarray) -> np.ndarray:
    """Distance from points ``r`` to segments ``p``-``q`` (row-wise, metres)."""
    d = q - p
    len2 = np.einsum("ij,ij->i", d, d)
    t = np.einsum("ij,ij->i", r - p, d) / np.where(len2 > 0, len2, 1.0)
    t = np.clip(t, 0.0, 1.0)
    return np.linalg.norm(r - (p + t[:, None] * d), axis=1)


def _self_intersects(v: np.ndarray) -> bool:
    """True if the closed polygon ``v`` is not simple.

    Non-adjacent edges that cross or come within ``1e-9 * size`` of each other, and
    adjacent edges folding back onto each other (zero-width spikes), count.
    """
    m = len(v)
    a, b = v, np.roll(v, -1, axis=0)
    tol = _cross_tol(v)
    d, d_next = b - a, np.roll(b - a, -1, axis=0)
    cross = d[:, 0] * d_next[:, 1] - d[:, 1] * d_next[:, 0]
    dot = np.einsum("ij,ij->i", d, d_next)
    if np.any((np.abs(cross) <= tol) & (dot < 0)):
        return True
    if m < 4:
        return False
    i, j = np.triu_indices(m, k=2)
    keep = ~((i == 0) & (j == m - 1))  # first and last edges share vertex 0
    i, j = i[keep], j[keep]
    if i.size == 0:
        return False
    p1, p2, q1, q2 = a[i], b[i], a[j], b[j]
    o1 = _orient(p1[:, 0], p1[:, 1], p2[:, 0], p2[:, 1], q1[:, 0], q1[:, 1])
    o2 = _orient(p1[:, 0], p1[:, 1], p2[:, 0], p2[:, 1], q2[:, 0], q2[:, 1])
    o3 = _orient(q1[:, 0], q1[:, 1], q2[:, 0], q2[:, 1], p1[:, 0], p1[:, 1])
    o4 = _orient(q1[:, 0], q1[:, 1], q2[:, 0], q2[:, 1], p2[:, 0], p2[:, 1])
    if np.any((o1 * o2 < 0) & (o3 * o4 < 0)):
        return True
    dist = np.minimum.reduce(
        [
            _point_segment_distance(q1, p1, p2),
            _point_segment_distance(q2, p1, p2),
            _point_segment_distance(p1, q1, q2),
            _point_segment_distance(p2, q1, q2),
        ]
    )
    return bool(np.any(dist <= math.sqrt(tol)))


def _ray_cast(pts: np.ndarray, v: np.ndarray, tol: float) -> tuple[np.ndarray, np.ndarray]:
    """Even-odd ray cast of ``pts`` against polygon ``v``: (inside, on_boundary) masks.

    ``on_boundary`` is "within ``tol`` metres of an edge".
    """
    x, y = pts[:, 0:1], pts[:, 1:2]  # (N, 1)
    ax, ay = v[:, 0][None, :], v[:, 1][None, :]  # (1, M)
    bx, by = np.roll(v[:, 0], -1)[None, :], np.roll(v[:, 1], -1)[None, :]
    straddle = (ay > y) != (by > y)
    denom = np.where(straddle, by - ay, 1.0)  # != 0 wherever the edge straddles y
    with np.errstate(over="ignore", invalid="ignore"):
        x_cross = ax + (y - ay) * (bx - ax) / denom
    crossings = np.sum(straddle & (x < x_cross), axis=1)
    inside = (crossings % 2) == 1
    ex, ey = bx - ax, by - ay
    len2 = ex * ex + ey * ey
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.where(len2 > 0, ((x - ax) * ex + (y - ay) * ey) / len2, 0.0)
    t = np.clip(t, 0.0, 1.0)
    dx, dy = x - (ax + t * ex), y - (ay + t * ey)
    on_edge = np.any(dx * dx + dy * dy <= tol * tol, axis=1)
    return inside, on_edge


def _points_in_polygon(pts: np.ndarray, v: np.ndarray, tol: float) -> np.ndarray:
    """Points inside polygon ``v`` or within ``tol`` metres of its boundary."""
    inside, on_edge = _ray_cast(pts, v, tol)
    return inside | on_edge


def _edges_cross(v: np.ndarray, w: np.ndarray) -> bool:
    """True if an edge of closed polygon ``v`` properly crosses an edge of ``w``."""
    a, b = v, np.roll(v, -1, axis=0)
    c, d = w, np.roll(w, -1, axis=0)
    i, j = np.meshgrid(np.arange(len(v)), np.arange(len(w)), indexing="ij")
    i, j = i.ravel(), j.ravel()
    p1, p2, q1, q2 = a[i], b[i], c[j], d[j]
    o1 = _orient(p1[:, 0], p1[:, 1], p2[:, 0], p2[:, 1], q1[:, 0], q1[:, 1])
    o2 = _orient(p1[:, 0], p1[:, 1], p2[:, 0], p2[:, 1], q2[:, 0], q2[:, 1])
    o3 = _orient(q1[:, 0], q1[:, 1], q2[:, 0], q2[:, 1], p1[:, 0], p1[:, 1])
    o4 = _orient(q1[:, 0], q1[:, 1], q2[:, 0], q2[:, 1], p2[:, 0], p2[:, 1])
    return bool(np.any((o1 * o2 < 0) & (o3 * o4 < 0)))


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

    # -- geometry (overridden where a closed form is cheaper)
    @abstractmethod
    def vertices_array(self) -> np.ndarray:
        """Boundary vertices, shape ``(M, 2)`` metres, in order."""

    def area(self) -> float:
        """Area in m^2 (> 0)."""
        return abs(_shoelace(self.vertices_array()))

    def bounds(self) -> tuple[float, float, float, float]:
        """Bounding box ``(xmin, ymin, xmax, ymax)`` in metres."""
        v = self.vertices_array()
        return (
            float(v[:, 0].min()),
            float(v[:, 1].min()),
            float(v[:, 0].max()),
            float(v[:, 1].max()),
        )

    def centroid(self) -> tuple[float, float]:
        """Area centroid ``(x, y)`` in metres."""
        v = self.vertices_array()
        a = _shoelace(v)
        x, y = v[:, 0], v[:, 1]
        x1, y1 = np.roll(x, -1), np.roll(y, -1)
        cross = x * y1 - x1 * y
        cx = float(np.sum((x + x1) * cross) / (6.0 * a))
        cy = float(np.sum((y + y1) * cross) / (6.0 * a))
        return (cx, cy)

    def contains(self, points: Any, tol: float = 1e-9) -> np.ndarray:
        """Which of ``points`` (shape ``(N, 2)`` or ``(2,)``, metres) lie in the region.

        The boundary (within ``tol`` metres) counts as inside. Returns a ``(N,)`` bool
        array.
        """
        pts = _as_points(points)
        return _points_in_polygon(pts, self.vertices_array(), tol)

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
        """True if this region lies inside ``other`` (boundaries may touch)."""
        v = self.vertices_array()
        if not np.all(other.contains(v, tol=tol)):
            return False
        if isinstance(other, BoxRegion):  # convex: vertices inside suffice
            return True
        ov = other.vertices_array()
        if _edges_cross(v, ov):
            return False
        inside, on_edge = _ray_cast(ov, v, tol)
        if np.any(inside & ~on_edge):  # a vertex of `other` pokes into self
            return False
        mids = 0.5 * (v + np.roll(v, -1, axis=0))
        return bool(np.all(other.contains(mids, tol=tol)))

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
        if _self_intersects(arr):
            raise ValueError("polygon edges intersect each other (not a simple polygon)")
        if abs(_shoelace(arr)) <= _AREA_EPS * scale * scale:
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


class Intent(BaseModel):
    """A grounded operator command (the paper's intent summary, extended).

    Fields ``mode``, ``tracking``, ``groups``, ``formation``, ``even_split`` and
    ``spacing`` are the Motion Descriptor output; the others carry what §3.1 needs for
    the search reference type and for stateful edits. Lengths are metres.

    Normalisation on validation: ``tracking`` may be omitted (it is derived from
    ``mode``), groups without a formation get ``formation``, and ``on_detect`` defaults to
    ``"circle"`` in search mode. Formation aliases ("ring", "wedge", ...) are accepted and
    stored canonically.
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
        description="Distance between neighbouring drones (m).",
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

    def group_target_names(self, all_names: Iterable[str]) -> list[tuple[str, ...]]:
        """Concrete target names of every group (``all_targets`` expanded)."""
        names = tuple(all_names)
        return [g.target_names(names) for g in self.groups]


# --------------------------------------------------------------------------- context


def _check_band(value: Any, what: str, positive: bool) -> tuple[float, float]:
    try:
        lo, hi = (float(x) for x in value)
    except (TypeError, ValueError):
        raise ValueError(f"{what} must be a pair (low, high), got {value!r}") from None
    if not (math.isfinite(lo) and math.isfinite(hi)) or lo > hi:
        raise ValueError(f"{what} must be finite with low <= high, got {value!r}")
    if positive and lo <= 0.0:
        raise ValueError(f"{what} low end must be > 0, got {lo}")
    return (lo, hi)


@dataclass(frozen=True, kw_only=True)
class InterpretContext:
    """What a command may be grounded to (keyword-only, immutable after creation).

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

    n_drones: int
    target_names: tuple[str, ...] = ()
    target_labels: Mapping[str, str] = field(default_factory=dict)
    regions: Mapping[str, SearchRegion] = field(default_factory=dict)
    current_groups: tuple[tuple[str, ...], ...] = ()
    altitude_band: tuple[float, float] = (2.0, 120.0)
    spacing_range: tuple[float, float] = (0.5, 50.0)
    geofence: SearchRegion | None = None
    default_altitude: float = 10.0
    altitude_step: float = 5.0

    def __post_init__(self) -> None:
        put = object.__setattr__
        n = self.n_drones
        if isinstance(n, bool) or not isinstance(n, int | np.integer) or n < 1:
            raise ValueError(f"n_drones must be an int >= 1, got {n!r}")
        put(self, "n_drones", int(n))
        if isinstance(self.target_names, str):
            raise ValueError("target_names must be a sequence of names, not one string")
        names = tuple(str(t) for t in self.target_names)
        for t in names:
            if not t.strip():
                raise ValueError("target names must be non-empty")
            if t.strip().lower() == "all":
                raise ValueError("'all' is reserved and cannot be a target name")
        if len({t.lower() for t in names}) != len(names):
            raise ValueError(f"target names must be unique (case-insensitive): {names}")
        put(self, "target_names", names)
        labels = {str(k): str(v) for k, v in dict(self.target_labels).items()}
        unknown = sorted(set(labels) - set(names))
        if unknown:
            raise ValueError(f"target_labels name unknown targets: {unknown}")
        put(self, "target_labels", labels)
        regions: dict[str, SearchRegion] = {}
        for k, r in dict(self.regions).items():
            if not str(k).strip():
                raise ValueError("region names must be non-empty")
            regions[str(k)] = parse_region(r)
        put(self, "regions", regions)
        groups = tuple(tuple(str(t) for t in g) for g in self.current_groups)
        seen: set[str] = set()
        for g in groups:
            if not g:
                raise ValueError("current_groups must not contain empty groups")
            for t in g:
                if t not in names:
                    raise ValueError(f"current_groups names unknown target {t!r}")
                if t in seen:
                    raise ValueError(f"target {t!r} is in more than one current group")
                seen.add(t)
        put(self, "current_groups", groups)
        put(self, "altitude_band", _check_band(self.altitude_band, "altitude_band", False))
        put(self, "spacing_range", _check_band(self.spacing_range, "spacing_range", True))
        if self.geofence is not None:
            put(self, "geofence", parse_region(self.geofence))
        for what in ("default_altitude", "altitude_step"):
            v = float(getattr(self, what))
            if not math.isfinite(v) or v < 0:
                raise ValueError(f"{what} must be finite and >= 0, got {v}")
            put(self, what, v)


def _fmt(x: float) -> str:
    return f"{x:.6g}"


def check_intent(intent: Intent, context: InterpretContext) -> Intent:
    """Check an intent (from any backend) against ``context``; return it unchanged.

    Raises
    ------
    IntentError
        Unknown target names, more groups than drones, group drone counts exceeding the
        swarm, spacing/altitude outside the context limits, track mode without targets,
        or a search region outside the geofence.
    """
    names = set(context.target_names)
    for g in intent.groups:
        bad = [t for t in g.targets if t not in names]
        if bad:
            raise IntentError(
                f"unknown target(s) {bad}; known targets: {list(context.target_names)}", bad
            )
    if intent.mode == "track" and not context.target_names:
        raise IntentError("track mode, but this scenario has no targets", [])
    if len(intent.groups) > context.n_drones:
        raise IntentError(f"{len(intent.groups)} groups but only {context.n_drones} drones", [])
    total = sum(g.drones or 0 for g in intent.groups)
    if total > context.n_drones:
        raise IntentError(
            f"groups ask for {total} drones but the swarm has {context.n_drones}",
            [f"{g.drones} drones" for g in intent.groups if g.drones],
        )
    lo, hi = context.spacing_range
    if not lo <= intent.spacing <= hi:
        raise IntentError(
            f"spacing {_fmt(intent.spacing)} m is outside the allowed range "
            f"[{_fmt(lo)}, {_fmt(hi)}] m",
            [f"{_fmt(intent.spacing)} m"],
        )
    if intent.altitude is not None:
        lo, hi = context.altitude_band
        if not lo <= intent.altitude <= hi:
            raise IntentError(
                f"altitude {_fmt(intent.altitude)} m is outside the allowed band "
                f"[{_fmt(lo)}, {_fmt(hi)}] m",
                [f"{_fmt(intent.altitude)} m"],
            )
    if (
        intent.search_region is not None
        and context.geofence is not None
        and not intent.search_region.within(context.geofence)
    ):
        raise IntentError("the search region leaves the geofence", [])
    return intent

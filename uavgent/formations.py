"""Formation offset generator.

Deterministic, pure-numpy geometry for the shapes a UAVgent ``Formation Instruction``
can request (paper appendix). Every generator returns offsets relative to the
formation centre: an ``(n, 3)`` float array in metres whose xy centroid is ``(0, 0)``.

Conventions
-----------
* Body frame of the formation: ``+x`` is the front (direction of ``heading``),
  ``+y`` is left, ``+z`` is up.
* ``spacing`` is the intended distance between neighbouring drones (metres).
* Planar shapes lie at ``z = altitude``; volumetric shapes (``cube``, ``sphere``)
  have their centroid at ``z = altitude``.

The module also parses and checks the CSV table the LLM is asked to produce
(``id,x,y,z`` header, then one row per drone), see :func:`parse_formation_csv` and
:func:`validate_offsets`.
"""

from __future__ import annotations

import functools
import math
import re
from collections.abc import Callable
from enum import StrEnum
from typing import Protocol

import numpy as np
from scipy.spatial import cKDTree

from uavgent._arrays import as_points

__all__ = [
    "FORMATIONS",
    "FORMATION_ALIASES",
    "SIZE_KINDS",
    "VOLUMETRIC_FORMATIONS",
    "V_HALF_ANGLE",
    "FormationError",
    "SizeKind",
    "SizeLike",
    "canonical_formation",
    "circle_radius",
    "formation_offsets",
    "nearest_neighbour_distances",
    "parse_formation_csv",
    "size_kinds",
    "size_of",
    "spacing_for_size",
    "validate_offsets",
]


class FormationError(ValueError):
    """Invalid formation request, parameters or formation table."""


FORMATIONS: tuple[str, ...] = (
    "grid",
    "circle",
    "square",
    "line",
    "v",
    "cross",
    "spiral",
    "triangle",
    "cube",
    "sphere",
)

VOLUMETRIC_FORMATIONS: frozenset[str] = frozenset({"cube", "sphere"})

#: Alias (lower case) -> canonical formation name.
FORMATION_ALIASES: dict[str, str] = {
    "wedge": "v",
    "v-shape": "v",
    "v_shape": "v",
    "vee": "v",
    "plus": "cross",
    "ring": "circle",
    "encirclement": "circle",
    "dragnet": "circle",
    "box": "cube",
    "lattice": "grid",
    "column": "line",
    "row": "line",
}

#: Half-angle between each arm of the ``v`` formation and the rear axis (radians).
V_HALF_ANGLE: float = math.pi / 4


# --------------------------------------------------------------------------- names


def canonical_formation(name: str) -> str:
    """Resolve a formation name or alias (case-insensitive) to its canonical name.

    Parameters
    ----------
    name : str
        Shape name such as ``"Circle"``, ``"wedge"`` or ``"plus"``.

    Returns
    -------
    str
        One of :data:`FORMATIONS`.

    Raises
    ------
    FormationError
        If the name is not a known shape or alias; the message names the bad word
        and lists the valid shapes.
    """
    if not isinstance(name, str):
        raise FormationError(
            f"formation name must be a string, got {type(name).__name__}: {name!r}"
        )
    key = name.strip().lower()
    if key in FORMATIONS:
        return key
    if key in FORMATION_ALIASES:
        return FORMATION_ALIASES[key]
    raise FormationError(
        f"unknown formation {name!r}; valid shapes: {', '.join(FORMATIONS)} "
        f"(aliases: {', '.join(sorted(FORMATION_ALIASES))})"
    )


# ------------------------------------------------------------------------ distances


def nearest_neighbour_distances(points: np.ndarray) -> np.ndarray:
    """Distance from each point to its nearest other point (the package's one definition).

    Used by the shape generators and checks here and by the metrics of
    :mod:`uavgent.metrics` (``min_separation``, ``spacing_cv``).

    Parameters
    ----------
    points : (N, D) float
        Point coordinates (metres); must be finite.

    Returns
    -------
    (N,) float
        Nearest-neighbour distances (metres).  Edge cases: ``N = 0`` gives an empty array,
        ``N = 1`` gives ``[inf]`` (no other point), and a point with a duplicate (another
        point at the same coordinates) gets ``0.0``.

    Raises
    ------
    ValueError
        If ``points`` is not 2-D or is not finite.
    """
    pts = as_points(points, "points")
    if pts.shape[0] < 2:
        return np.full(pts.shape[0], np.inf)
    dist, _ = cKDTree(pts).query(pts, k=2)
    return dist[:, 1]


def circle_radius(n: int, spacing: float) -> float:
    """Radius (metres) of the ``circle`` formation: chord between neighbours = spacing.

    ``R = spacing / (2 sin(pi / n))`` for ``n >= 2`` and ``0`` for ``n == 1``.
    """
    n = _check_n(n)
    spacing = _check_positive(spacing, "spacing")
    if n == 1:
        return 0.0
    return spacing / (2.0 * math.sin(math.pi / n))


# ----------------------------------------------------------------------- validation


def _check_n(n: object) -> int:
    if isinstance(n, bool) or not isinstance(n, int | np.integer):
        raise FormationError(f"number of drones n must be an int >= 1, got {n!r}")
    if n < 1:
        raise FormationError(f"number of drones n must be >= 1, got {n}")
    return int(n)


def _check_finite(value: object, what: str) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float | np.integer | np.floating):
        raise FormationError(f"{what} must be a real number, got {value!r}")
    x = float(value)
    if not math.isfinite(x):
        raise FormationError(f"{what} must be finite, got {value!r}")
    return x


def _check_positive(value: object, what: str) -> float:
    x = _check_finite(value, what)
    if x <= 0.0:
        raise FormationError(f"{what} must be > 0 metres, got {value!r}")
    return x


# ------------------------------------------------------------------ planar shapes
# Each generator takes (n, spacing) and returns (n, 2) xy in metres (any centre);
# formation_offsets re-centres, rotates and adds z.


def _grid_xy(n: int, s: float) -> np.ndarray:
    """Near-square lattice: ``cols = ceil(sqrt(n))`` across (y), rows front-to-back (x).

    The last (rearmost) row may be partial; it is centred across.
    """
    cols = math.ceil(math.sqrt(n))
    idx = np.arange(n)
    row, col = idx // cols, idx % cols
    row_len = np.minimum(cols, n - row * cols)  # points in each point's row
    x = -row * s
    y = (col - (row_len - 1) / 2.0) * s
    return np.column_stack([x, y]).astype(float)


def _line_xy(n: int, s: float) -> np.ndarray:
    """Single row across the heading (along y)."""
    y = (np.arange(n) - (n - 1) / 2.0) * s
    return np.column_stack([np.zeros(n), y])


def _circle_xy(n: int, s: float) -> np.ndarray:
    """Regular n-gon vertices, first at the front (+x), chord = spacing."""
    r = circle_radius(n, s)
    theta = 2.0 * math.pi * np.arange(n) / n
    return np.column_stack([r * np.cos(theta), r * np.sin(theta)])


def _polygon_perimeter_xy(n: int, s: float, vertices_unit: np.ndarray) -> np.ndarray:
    """Points every ``s`` metres of arc along a closed regular polygon, from vertex 0.

    The polygon is scaled so that its perimeter is ``n * s``. When ``n`` is smaller
    than the number of vertices, the first ``n`` vertices of the polygon with side
    ``s`` are used instead (so points stay ``s`` apart).
    """
    m = len(vertices_unit)
    if n <= m:
        return vertices_unit[:n] * s  # unit polygon has side 1
    verts = vertices_unit * (n * s / m)  # side L = n s / m
    side = n * s / m
    arc = np.arange(n) * s
    k = np.minimum((arc // side).astype(int), m - 1)
    frac = (arc - k * side) / side
    start, end = verts[k], verts[(k + 1) % m]
    return start + frac[:, None] * (end - start)


def _regular_polygon_unit_side(m: int, first_angle: float) -> np.ndarray:
    """Vertices (m, 2) of a regular m-gon with side length 1, counter-clockwise."""
    r = 1.0 / (2.0 * math.sin(math.pi / m))
    ang = first_angle + 2.0 * math.pi * np.arange(m) / m
    return np.column_stack([r * np.cos(ang), r * np.sin(ang)])


def _square_xy(n: int, s: float) -> np.ndarray:
    """Square perimeter, axis-aligned, starting at the front-right corner."""
    return _polygon_perimeter_xy(n, s, _regular_polygon_unit_side(4, -math.pi / 4))


def _triangle_xy(n: int, s: float) -> np.ndarray:
    """Equilateral-triangle perimeter with a vertex at the front (+x)."""
    return _polygon_perimeter_xy(n, s, _regular_polygon_unit_side(3, 0.0))


def _v_xy(n: int, s: float) -> np.ndarray:
    """Wedge pointing to +x; arms trail back at +-V_HALF_ANGLE, points ``s`` apart.

    Odd n: apex drone plus equal arms. Even n: the apex is left empty and the two
    leading drones sit ``s`` apart, so the shape stays mirror-symmetric about x.
    """
    left = np.array([-math.cos(V_HALF_ANGLE), math.sin(V_HALF_ANGLE)])
    right = left * np.array([1.0, -1.0])
    per_arm = (n - 1) // 2 if n % 2 else n // 2
    if n % 2:
        dist = np.arange(1, per_arm + 1) * s
        apex = [np.zeros((1, 2))]
    else:
        d0 = s / (2.0 * math.sin(V_HALF_ANGLE))
        dist = d0 + np.arange(per_arm) * s
        apex = []
    pts_l = dist[:, None] * left
    pts_r = dist[:, None] * right
    arms = np.empty((2 * per_arm, 2))
    arms[0::2], arms[1::2] = pts_l, pts_r
    return np.vstack([*apex, arms])


def _cross_xy(n: int, s: float) -> np.ndarray:
    """Centre drone plus four arms (+x, +y, -x, -y) at ``k * s``, filled round-robin."""
    dirs = np.array([[1.0, 0.0], [0.0, 1.0], [-1.0, 0.0], [0.0, -1.0]])
    i = np.arange(n - 1)
    arm, k = i % 4, i // 4 + 1
    return np.vstack([np.zeros((1, 2)), dirs[arm] * (k * s)[:, None]])


def _spiral_arc_length(theta: np.ndarray) -> np.ndarray:
    """Arc length of the unit Archimedean spiral ``r = theta`` from 0 to theta."""
    return 0.5 * (theta * np.sqrt(1.0 + theta * theta) + np.arcsinh(theta))


def _spiral_theta(arc: np.ndarray) -> np.ndarray:
    """Invert :func:`_spiral_arc_length` by Newton's method.

    The arc length is convex in theta and ``arc(sqrt(2 a)) >= a``, so Newton started
    at ``sqrt(2 a)`` converges monotonically from above.
    """
    theta = np.sqrt(2.0 * arc)
    for _ in range(100):
        step = (_spiral_arc_length(theta) - arc) / np.sqrt(1.0 + theta * theta)
        theta = np.maximum(theta - step, 0.0)
        if np.all(np.abs(step) <= 1e-12 * np.maximum(theta, 1.0)):
            break
    return theta


def _spiral_xy(n: int, s: float) -> np.ndarray:
    """Archimedean spiral ``r = b theta`` with turn gap ``2 pi b = s``.

    Drones sit at arc lengths ``s, 2s, ..., n s`` from the spiral origin (the origin
    itself is left empty: the innermost turn is too tight for a drone there).
    """
    b = s / (2.0 * math.pi)
    arc = np.arange(1, n + 1) * s / b  # arc length on the unit spiral
    theta = _spiral_theta(arc)
    r = b * theta
    return np.column_stack([r * np.cos(theta), r * np.sin(theta)])


# -------------------------------------------------------------- volumetric shapes
# Each generator takes (n, spacing) and returns (n, 3) in metres (any centre).


def _cube_xyz(n: int, s: float) -> np.ndarray:
    """Filled near-cubic block: ``round(cbrt(n))`` horizontal layers ``s`` apart.

    Drones are shared out over the layers as evenly as possible (lower layers get the
    extra one) and each layer is a :func:`_grid_xy` lattice. For ``n = k**3`` this is
    exactly a ``k x k x k`` cubic lattice.
    """
    layers = max(1, round(n ** (1.0 / 3.0)))
    counts = n // layers + (np.arange(layers) < n % layers)
    parts = []
    for level, c in enumerate(counts):
        xy = _grid_xy(int(c), s)
        xy = xy - xy.mean(axis=0)
        parts.append(np.column_stack([xy, np.full(len(xy), level * s)]))
    return np.vstack(parts)


_GOLDEN_ANGLE = math.pi * (3.0 - math.sqrt(5.0))


def _sphere_xyz(n: int, s: float) -> np.ndarray:
    """Fibonacci sphere scaled so the median nearest-neighbour distance is ``s``."""
    if n == 1:
        return np.zeros((1, 3))
    k = np.arange(n)
    z = 1.0 - (2.0 * k + 1.0) / n
    rho = np.sqrt(1.0 - z * z)
    phi = k * _GOLDEN_ANGLE
    unit = np.column_stack([rho * np.cos(phi), rho * np.sin(phi), z])
    radius = s / float(np.median(nearest_neighbour_distances(unit)))
    return unit * radius


_PLANAR: dict[str, Callable[[int, float], np.ndarray]] = {
    "grid": _grid_xy,
    "circle": _circle_xy,
    "square": _square_xy,
    "line": _line_xy,
    "v": _v_xy,
    "cross": _cross_xy,
    "spiral": _spiral_xy,
    "triangle": _triangle_xy,
}
_VOLUMETRIC: dict[str, Callable[[int, float], np.ndarray]] = {
    "cube": _cube_xyz,
    "sphere": _sphere_xyz,
}


def _rotate_z(points: np.ndarray, heading: float) -> np.ndarray:
    """Rotate ``(N, 3)`` points about z by ``heading`` radians (counter-clockwise)."""
    if heading == 0.0:
        return points
    c, s = math.cos(heading), math.sin(heading)
    out = points.copy()
    out[:, 0] = c * points[:, 0] - s * points[:, 1]
    out[:, 1] = s * points[:, 0] + c * points[:, 1]
    return out


def formation_offsets(
    name: str,
    n: int,
    spacing: float = 2.0,
    altitude: float = 0.0,
    *,
    heading: float = 0.0,
) -> np.ndarray:
    """Offsets of ``n`` drones in the named formation, relative to its centre.

    Parameters
    ----------
    name : str
        Shape name or alias (see :data:`FORMATIONS`, :func:`canonical_formation`).
    n : int
        Number of drones, ``>= 1``.
    spacing : float
        Intended distance between neighbouring drones (metres, finite, > 0).
    altitude : float
        z of planar shapes / z of the centroid of volumetric shapes (metres).
    heading : float
        Rotation of the formation about z (radians, counter-clockwise from +x);
        the formation's front (+x in its own frame) points along ``heading``.

    Returns
    -------
    offsets : (n, 3) float, metres
        Exactly ``n`` distinct points (minimum pairwise distance >= ``0.5 * spacing``,
        typically the nearest-neighbour distance is ``spacing``), xy centroid at
        ``(0, 0)``. Deterministic.

    Raises
    ------
    FormationError
        Unknown shape, or invalid ``n`` / ``spacing`` / ``altitude`` / ``heading``.
    """
    shape = canonical_formation(name)
    n = _check_n(n)
    s = _check_positive(spacing, "spacing")
    altitude = _check_finite(altitude, "altitude")
    heading = _check_finite(heading, "heading")

    if shape in _VOLUMETRIC:
        pts = _VOLUMETRIC[shape](n, s).astype(float, copy=False)
        pts = pts - pts.mean(axis=0)
        pts[:, 2] += altitude
    else:
        xy = _PLANAR[shape](n, s).astype(float, copy=False)
        xy = xy - xy.mean(axis=0)
        pts = np.column_stack([xy, np.full(n, altitude)])
    pts = _rotate_z(pts, heading)
    # Remove floating-point residue so n = 1 (and symmetric shapes) sit exactly on 0.
    pts[:, :2] -= pts[:, :2].mean(axis=0)
    return pts


# ------------------------------------------------------------------- formation size


class SizeKind(StrEnum):
    """Which size of a formation was given: radius, diameter, side or width."""

    RADIUS = "radius"
    DIAMETER = "diameter"
    SIDE = "side"
    WIDTH = "width"


_ROUND = frozenset({SizeKind.RADIUS, SizeKind.DIAMETER, SizeKind.WIDTH})

#: Canonical shape -> the size kinds it can be given in.
SIZE_KINDS: dict[str, frozenset[SizeKind]] = {
    "grid": frozenset({SizeKind.WIDTH}),
    "circle": _ROUND,
    "square": frozenset({SizeKind.SIDE, SizeKind.WIDTH}),
    "line": frozenset({SizeKind.WIDTH}),
    "v": _ROUND,
    "cross": _ROUND,
    "spiral": _ROUND,
    "triangle": _ROUND | {SizeKind.SIDE},
    "cube": _ROUND | {SizeKind.SIDE},
    "sphere": _ROUND,
}


class SizeLike(Protocol):
    """A formation size: ``kind`` and ``value_m`` (metres), e.g. ``intent.FormationSize``."""

    @property
    def kind(self) -> SizeKind: ...

    @property
    def value_m(self) -> float: ...


def size_kinds(name: str) -> frozenset[SizeKind]:
    """The size kinds that the named shape (or alias) can be given in (:data:`SIZE_KINDS`)."""
    return SIZE_KINDS[canonical_formation(name)]


def _check_kind(shape: str, kind: object) -> SizeKind:
    try:
        k = SizeKind(kind)
    except ValueError:
        raise FormationError(
            f"unknown size kind {kind!r}; valid: {', '.join(k.value for k in SizeKind)}"
        ) from None
    if k not in SIZE_KINDS[shape]:
        valid = ", ".join(sorted(v.value for v in SIZE_KINDS[shape]))
        raise FormationError(f"a {shape} has no {k.value} (give its {valid})")
    return k


@functools.lru_cache(maxsize=4096)
def _unit_size(shape: str, n: int, kind: SizeKind) -> float:
    """Size (m) of ``kind`` of the shape built at spacing 1 m (every generator is linear)."""
    if kind is SizeKind.SIDE and shape == "triangle":
        return max(n, 3) / 3.0  # the triangle's side L: perimeter 3 L = n s (s for n <= 3)
    if shape == "circle" and kind is not SizeKind.RADIUS:
        return 2.0 * circle_radius(n, 1.0)
    if shape == "circle":
        return circle_radius(n, 1.0)
    pts = formation_offsets(shape, n, 1.0)
    pts[:, 2] -= pts[:, 2].mean()
    if kind is SizeKind.RADIUS:
        return float(np.linalg.norm(pts, axis=1).max())
    if kind is SizeKind.DIAMETER:
        return 2.0 * float(np.linalg.norm(pts, axis=1).max())
    if kind is SizeKind.SIDE:  # square (= its width) and cube (longest bounding-box edge)
        return float(np.ptp(pts, axis=0).max())
    return float(np.ptp(pts[:, :2], axis=0).max())


def size_of(name: str, n: int, spacing: float, kind: SizeKind | str) -> float:
    """The size of ``kind`` (metres) of the formation :func:`formation_offsets` builds.

    Sizes are measured in the formation's own frame (heading 0; they do not depend on
    ``heading`` or ``altitude``), on the ``n`` drone positions, for spacing ``s``:

    * ``RADIUS``: ``max |p_i - c|``, the largest distance of a drone from the centroid
      ``c`` of the drones (3-D for ``cube`` and ``sphere``). For ``circle`` this is the
      circle's radius ``s / (2 sin(pi / n))`` (:func:`circle_radius`).
    * ``DIAMETER``: ``2 * RADIUS``.
    * ``WIDTH``: ``max(ptp(x), ptp(y))``, the larger side of the horizontal bounding box:
      ``line`` its length ``(n - 1) s``; ``grid`` its extent across,
      ``(ceil(sqrt(n)) - 1) s``; ``square`` its side. For ``circle``, WIDTH is the diameter.
    * ``SIDE``: ``square``: the side ``L`` of the square the drones stand on, ``L = s`` for
      ``n <= 4`` and ``n s / 4`` otherwise (equal to its bounding box); ``triangle``: the
      side of the equilateral triangle the drones stand on, ``max(n, 3) s / 3`` (vertex 0
      is always occupied, the others when ``n`` is a multiple of 3); ``cube``: the longest
      edge of the block's bounding box (``(k - 1) s`` for ``n = k**3``).

    Every generator is linear in the spacing, so ``size_of(.., s, ..) = s * size_of(.., 1,
    ..)``; :func:`spacing_for_size` is the exact inverse.

    Parameters
    ----------
    name : str
        Shape name or alias.
    n : int
        Number of drones, ``>= 1`` (a single drone has size 0).
    spacing : float
        Neighbour spacing (metres, finite, > 0).
    kind : SizeKind or str
        One of :data:`SIZE_KINDS` ``[shape]``.

    Returns
    -------
    float
        The size in metres (``0.0`` when ``n == 1``).

    Raises
    ------
    FormationError
        Unknown shape, a kind the shape has not (e.g. ``side`` of a ``circle``), or invalid
        ``n`` / ``spacing``.
    """
    shape = canonical_formation(name)
    k = _check_kind(shape, kind)
    n = _check_n(n)
    s = _check_positive(spacing, "spacing")
    if n == 1:
        return 0.0
    return s * _unit_size(shape, n, k)


def spacing_for_size(name: str, n: int, size: SizeLike) -> float:
    """The spacing (metres) at which :func:`formation_offsets` builds a formation of ``size``.

    The inverse of :func:`size_of` (see there for what each size means per shape):
    ``size_of(name, n, spacing_for_size(name, n, size), size.kind) == size.value_m`` to
    rounding.

    Parameters
    ----------
    name : str
        Shape name or alias.
    n : int
        Number of drones, ``>= 2`` (one drone has no size to scale).
    size : SizeLike
        ``kind`` (:class:`SizeKind`) and ``value_m`` (metres, finite, > 0), e.g. an
        :class:`uavgent.intent.FormationSize`.

    Returns
    -------
    float
        Neighbour spacing in metres (not checked against any limit).

    Raises
    ------
    FormationError
        Unknown shape, a kind the shape has not, ``n < 2``, or an invalid size value.
    """
    shape = canonical_formation(name)
    k = _check_kind(shape, size.kind)
    n = _check_n(n)
    value = _check_positive(size.value_m, f"formation {k.value}")
    if n < 2:
        raise FormationError(f"a {shape} of one drone has no {k.value} to derive a spacing from")
    return value / _unit_size(shape, n, k)


# ---------------------------------------------------------------------- CSV tables

_HEADER = ("id", "x", "y", "z")
_INT_RE = re.compile(r"[+-]?\d+")


def parse_formation_csv(text: str) -> np.ndarray:
    """Parse the Formation Instruction output table into offsets ordered by id.

    Expected format (paper appendix)::

        id,x,y,z
        0,x0,y0,z0
        1,x1,y1,z1

    Tolerated: surrounding whitespace, blank lines, spaces around fields, Markdown code
    fences (lines starting with three backticks). Everything else is an error.

    Parameters
    ----------
    text : str
        Raw LLM answer.

    Returns
    -------
    offsets : (N, 3) float, metres
        Row ``i`` is the drone with id ``i``.

    Raises
    ------
    FormationError
        Missing/incorrect header, a row without exactly 4 fields, a non-integer id,
        a non-numeric or non-finite coordinate, duplicate ids, ids that are not
        exactly ``0..N-1``, or an empty table.
    """
    if not isinstance(text, str):
        raise FormationError(f"formation table must be a string, got {type(text).__name__}")
    lines = [
        (lineno, line.strip())
        for lineno, line in enumerate(text.splitlines(), start=1)
        if line.strip() and not line.strip().startswith("```")
    ]
    if not lines:
        raise FormationError("formation table is empty (expected header 'id,x,y,z')")
    lineno, header = lines[0]
    fields = tuple(f.strip().lower() for f in header.split(","))
    if fields != _HEADER:
        raise FormationError(f"line {lineno}: expected header 'id,x,y,z', got {header!r}")
    if len(lines) == 1:
        raise FormationError("formation table has a header but no rows")

    ids: list[int] = []
    coords: list[tuple[float, float, float]] = []
    seen: dict[int, int] = {}
    for lineno, line in lines[1:]:
        parts = [p.strip() for p in line.split(",")]
        if len(parts) != 4:
            raise FormationError(
                f"line {lineno}: expected 4 columns (id,x,y,z), got {len(parts)}: {line!r}"
            )
        if not _INT_RE.fullmatch(parts[0]):
            raise FormationError(f"line {lineno}: id must be an integer, got {parts[0]!r}")
        drone_id = int(parts[0])
        if drone_id in seen:
            raise FormationError(
                f"line {lineno}: duplicate id {drone_id} (first seen on line {seen[drone_id]})"
            )
        seen[drone_id] = lineno
        xyz = []
        for axis, field in zip("xyz", parts[1:], strict=True):
            try:
                value = float(field)
            except ValueError:
                raise FormationError(f"line {lineno}: {axis} is not a number: {field!r}") from None
            if not math.isfinite(value):
                raise FormationError(f"line {lineno}: {axis} must be finite, got {field!r}")
            xyz.append(value)
        ids.append(drone_id)
        coords.append((xyz[0], xyz[1], xyz[2]))

    n = len(ids)
    expected = set(range(n))
    if set(ids) != expected:
        missing = sorted(expected - set(ids))
        extra = sorted(set(ids) - expected)
        raise FormationError(
            f"ids must be exactly 0..{n - 1}; missing {missing[:10]}, unexpected {extra[:10]}"
        )
    out = np.empty((n, 3))
    out[np.asarray(ids)] = np.asarray(coords, dtype=float)
    return out


def validate_offsets(
    points: np.ndarray, n: int, spacing: float, *, rel_tol: float = 0.5
) -> list[str]:
    """Check a formation (e.g. an LLM answer) against the request; list the problems.

    Parameters
    ----------
    points : (M, 3) float, metres
        Proposed offsets.
    n : int
        Requested number of drones.
    spacing : float
        Requested neighbour spacing (metres, > 0).
    rel_tol : float
        Relative tolerance in ``[0, 1)``: pairs closer than ``(1 - rel_tol) * spacing``
        are too close; the median nearest-neighbour distance must lie in
        ``[(1 - rel_tol), (1 + rel_tol)] * spacing``.

    Returns
    -------
    list[str]
        Human-readable problems; empty when the formation is acceptable.
    """
    n = _check_n(n)
    spacing = _check_positive(spacing, "spacing")
    rel_tol = _check_finite(rel_tol, "rel_tol")
    if not 0.0 <= rel_tol < 1.0:
        raise FormationError(f"rel_tol must be in [0, 1), got {rel_tol}")

    pts = np.asarray(points, dtype=float)
    if pts.ndim != 2 or pts.shape[1] != 3:
        return [f"expected an (N, 3) array of offsets, got shape {pts.shape}"]
    problems: list[str] = []
    m = pts.shape[0]
    if m != n:
        problems.append(f"expected {n} points, got {m}")
    bad_rows = np.flatnonzero(~np.all(np.isfinite(pts), axis=1))
    if bad_rows.size:
        problems.append(
            f"{bad_rows.size} point(s) contain NaN or inf (ids {bad_rows[:10].tolist()})"
        )
        return problems
    if m < 2:
        return problems

    tree = cKDTree(pts)
    dup_tol = 1e-9 * spacing
    dup_pairs = sorted(tree.query_pairs(dup_tol))
    if dup_pairs:
        problems.append(f"{len(dup_pairs)} duplicate point pair(s), e.g. ids {dup_pairs[:5]}")
    min_ok = (1.0 - rel_tol) * spacing
    dup_set = set(dup_pairs)
    # query_pairs uses <= r; keep only non-duplicate pairs strictly below the threshold.
    close_pairs = sorted(
        (i, j)
        for i, j in tree.query_pairs(min_ok)
        if (i, j) not in dup_set and np.linalg.norm(pts[i] - pts[j]) < min_ok
    )
    if close_pairs:
        d_min = min(float(np.linalg.norm(pts[i] - pts[j])) for i, j in close_pairs)
        problems.append(
            f"{len(close_pairs)} pair(s) closer than {min_ok:.3g} m "
            f"(closest {d_min:.3g} m), e.g. ids {close_pairs[:5]}"
        )
    median_nn = float(np.median(nearest_neighbour_distances(pts)))
    lo, hi = (1.0 - rel_tol) * spacing, (1.0 + rel_tol) * spacing
    if not lo <= median_nn <= hi:
        problems.append(
            f"median nearest-neighbour distance {median_nn:.3g} m is outside "
            f"[{lo:.3g}, {hi:.3g}] m for requested spacing {spacing:.3g} m"
        )
    return problems

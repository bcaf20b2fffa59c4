"""Tests for uavgent.formations."""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial import cKDTree

from uavgent.formations import (
    FORMATION_ALIASES,
    FORMATIONS,
    SIZE_KINDS,
    VOLUMETRIC_FORMATIONS,
    FormationError,
    SizeKind,
    canonical_formation,
    circle_radius,
    formation_offsets,
    nearest_neighbour_distances,
    parse_formation_csv,
    size_kinds,
    size_of,
    spacing_for_size,
    validate_offsets,
)
from uavgent.metrics import min_separation

PLANAR = tuple(f for f in FORMATIONS if f not in VOLUMETRIC_FORMATIONS)
EPS = 1e-9


def same_point_set(a: np.ndarray, b: np.ndarray, tol: float = 1e-6) -> bool:
    """True if every point of a has a partner in b within tol (and counts match)."""
    if a.shape != b.shape:
        return False
    dist, idx = cKDTree(b).query(a, k=1)
    return bool(np.all(dist < tol)) and len(set(idx.tolist())) == len(b)


def rot_z(points: np.ndarray, angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    r = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    return points @ r.T


def check_invariants(name: str, n: int, spacing: float, altitude: float, heading: float):
    pts = formation_offsets(name, n, spacing, altitude, heading=heading)
    assert pts.shape == (n, 3)
    assert pts.dtype == np.float64
    assert np.all(np.isfinite(pts))
    assert np.allclose(pts[:, :2].mean(axis=0), 0.0, atol=1e-9 * max(1.0, spacing * n))
    if n > 1:
        assert min_separation(pts) >= 0.5 * spacing * (1 - EPS)
    if canonical_formation(name) in VOLUMETRIC_FORMATIONS:
        assert pts[:, 2].mean() == pytest.approx(altitude, abs=1e-9 * max(1.0, spacing * n))
    else:
        assert np.all(pts[:, 2] == altitude)
    return pts


# ------------------------------------------------------------------ general shape


@pytest.mark.parametrize("name", FORMATIONS)
def test_every_n_up_to_120(name):
    for n in range(1, 121):
        pts = check_invariants(name, n, 2.0, 5.0, 0.0)
        # The documented contract: no problems at default tolerance for our own shapes.
        assert validate_offsets(pts, n, 2.0) == [], (name, n)


@settings(max_examples=300, deadline=None)
@given(
    name=st.sampled_from(FORMATIONS),
    n=st.integers(1, 120),
    spacing=st.floats(0.5, 10.0),
    altitude=st.floats(-50.0, 200.0),
    heading=st.floats(-2 * math.pi, 2 * math.pi),
)
def test_invariants_property(name, n, spacing, altitude, heading):
    check_invariants(name, n, spacing, altitude, heading)


@pytest.mark.parametrize("name", FORMATIONS)
def test_single_drone_at_centre(name):
    pts = formation_offsets(name, 1, 3.0, 7.5, heading=1.0)
    np.testing.assert_array_equal(pts, [[0.0, 0.0, 7.5]])


@pytest.mark.parametrize("name", FORMATIONS)
def test_deterministic(name):
    a = formation_offsets(name, 37, 1.5, 2.0, heading=0.3)
    b = formation_offsets(name, 37, 1.5, 2.0, heading=0.3)
    np.testing.assert_array_equal(a, b)


@settings(max_examples=60, deadline=None)
@given(
    name=st.sampled_from(FORMATIONS),
    n=st.integers(1, 60),
    heading=st.floats(-math.pi, math.pi),
)
def test_heading_rotates_about_z(name, n, heading):
    base = formation_offsets(name, n, 2.0, 1.0)
    rotated = formation_offsets(name, n, 2.0, 1.0, heading=heading)
    np.testing.assert_allclose(rotated, rot_z(base, heading), atol=1e-9)


@settings(max_examples=60, deadline=None)
@given(name=st.sampled_from(FORMATIONS), n=st.integers(1, 80), k=st.floats(0.2, 5.0))
def test_scales_linearly_with_spacing(name, n, k):
    base = formation_offsets(name, n, 1.0)
    scaled = formation_offsets(name, n, k)
    np.testing.assert_allclose(scaled, base * k, atol=1e-9 * k * n)


@pytest.mark.parametrize("name", ["grid", "line", "cross", "cube"])
@pytest.mark.parametrize("n", [2, 5, 9, 16, 27, 50, 64, 101])
def test_lattice_shapes_neighbours_exactly_spacing(name, n):
    nn = nearest_neighbour_distances(formation_offsets(name, n, 2.5))
    assert np.median(nn) == pytest.approx(2.5)
    assert nn.min() == pytest.approx(2.5)


@pytest.mark.parametrize("name", FORMATIONS)
def test_median_neighbour_distance_close_to_spacing(name):
    for n in range(4, 121):
        med = float(np.median(nearest_neighbour_distances(formation_offsets(name, n, 1.0))))
        # worst case: small triangles, where drones cut a 60° corner (1/3 + 2/3 of spacing)
        lower = 1 / math.sqrt(3) - 1e-9 if name == "triangle" else 0.7
        assert lower <= med <= 1.0 + 1e-9, (name, n, med)


# ------------------------------------------------------------------ circle


@settings(max_examples=100, deadline=None)
@given(n=st.integers(2, 120), spacing=st.floats(0.5, 10.0))
def test_circle_radius_and_chord(n, spacing):
    pts = formation_offsets("circle", n, spacing)
    r = circle_radius(n, spacing)
    np.testing.assert_allclose(np.hypot(pts[:, 0], pts[:, 1]), r, rtol=1e-9)
    # consecutive points (in angular order) are one chord = spacing apart
    order = np.argsort(np.arctan2(pts[:, 1], pts[:, 0]))
    ring = pts[order]
    chords = np.linalg.norm(ring - np.roll(ring, 1, axis=0), axis=1)
    np.testing.assert_allclose(chords, spacing, rtol=1e-9)


def test_circle_radius_values():
    assert circle_radius(1, 2.0) == 0.0
    assert circle_radius(2, 2.0) == pytest.approx(1.0)
    assert circle_radius(6, 2.0) == pytest.approx(2.0)
    assert circle_radius(4, 1.0) == pytest.approx(1.0 / math.sqrt(2.0))
    with pytest.raises(FormationError):
        circle_radius(0, 1.0)
    with pytest.raises(FormationError):
        circle_radius(3, -1.0)


def test_circle_first_drone_at_front():
    pts = formation_offsets("circle", 8, 2.0)
    assert pts[0, 0] == pytest.approx(circle_radius(8, 2.0))
    assert pts[0, 1] == pytest.approx(0.0, abs=1e-12)


# ------------------------------------------------------------------ symmetry


@pytest.mark.parametrize("name", ["circle", "square"])
@pytest.mark.parametrize("n", [4, 8, 12, 20, 36, 64, 100, 120])
def test_quarter_turn_symmetry(name, n):
    pts = formation_offsets(name, n, 1.7)
    assert same_point_set(rot_z(pts, math.pi / 2), pts)


@pytest.mark.parametrize("n", [5, 9, 13, 41, 117])
def test_cross_quarter_turn_symmetry(n):
    pts = formation_offsets("cross", n, 2.0)
    assert same_point_set(rot_z(pts, math.pi / 2), pts)
    np.testing.assert_array_equal(pts[0], [0.0, 0.0, 0.0])


def test_cross_arm_lengths():
    pts = formation_offsets("cross", 11, 1.0)  # centre + arms of 3, 3, 2, 2 before recentring
    on_axes = np.isclose(pts[:, 0], pts[0, 0]) | np.isclose(pts[:, 1], pts[0, 1])
    assert np.all(on_axes)


@pytest.mark.parametrize("n", [3, 6, 9, 30, 99])
def test_triangle_third_turn_symmetry(n):
    pts = formation_offsets("triangle", n, 1.0)
    assert same_point_set(rot_z(pts, 2 * math.pi / 3), pts)


@pytest.mark.parametrize("n", range(1, 40))
def test_v_mirror_symmetric_and_pointing_forward(n):
    pts = formation_offsets("v", n, 2.0)
    mirrored = pts * np.array([1.0, -1.0, 1.0])
    assert same_point_set(mirrored, pts)
    if n % 2:
        apex = pts[np.argmax(pts[:, 0])]
        assert apex[1] == pytest.approx(0.0, abs=1e-9)
        assert np.sum(np.isclose(pts[:, 0], pts[:, 0].max())) == 1


@pytest.mark.parametrize("n", [4, 10, 25, 50])
def test_line_is_along_y(n):
    pts = formation_offsets("line", n, 2.0)
    np.testing.assert_allclose(pts[:, 0], 0.0, atol=1e-12)
    np.testing.assert_allclose(np.sort(pts[:, 1]), (np.arange(n) - (n - 1) / 2) * 2.0)


def test_grid_shape():
    pts = formation_offsets("grid", 10, 1.0)  # cols = 4 -> rows 4, 4, 2
    xs = np.round(pts[:, 0] - pts[:, 0].min(), 9)
    assert sorted(np.unique(xs).tolist()) == [0.0, 1.0, 2.0]
    counts = sorted(np.unique(xs, return_counts=True)[1].tolist())
    assert counts == [2, 4, 4]
    # every row, including the partial one, is centred across (mean y = 0)
    for x in np.unique(xs):
        assert pts[xs == x, 1].mean() == pytest.approx(0.0, abs=1e-12)


def test_cube_perfect_cube_is_lattice():
    pts = formation_offsets("cube", 27, 2.0, 10.0)
    for axis in range(3):
        assert np.unique(np.round(pts[:, axis], 9)).size == 3
    assert pts[:, 2].mean() == pytest.approx(10.0)


def test_sphere_points_on_sphere_centred_at_altitude():
    pts = formation_offsets("sphere", 80, 1.5, 20.0)
    centre = pts.mean(axis=0)
    np.testing.assert_allclose(centre, [0.0, 0.0, 20.0], atol=1e-9)
    # Fibonacci points: radii about the (recentred) centroid nearly equal
    radii = np.linalg.norm(pts - centre, axis=1)
    assert radii.std() / radii.mean() < 0.02
    assert np.median(nearest_neighbour_distances(pts)) == pytest.approx(1.5, rel=0.02)


def test_spiral_spacing_along_arc():
    pts = formation_offsets("spiral", 60, 1.0)
    steps = np.linalg.norm(np.diff(pts, axis=0), axis=1)
    assert np.all(steps <= 1.0 + 1e-9)  # chord <= arc length = spacing
    assert np.all(steps[5:] > 0.97)  # outer turns are nearly straight
    r = np.hypot(*(pts[:, :2] - pts[:, :2].mean(axis=0)).T)
    assert r[-1] > r[0]


def test_volumetric_shapes():
    assert VOLUMETRIC_FORMATIONS == {"cube", "sphere"} and canonical_formation("Box") == "cube"
    assert len(PLANAR) == len(FORMATIONS) - 2


# ------------------------------------------------------------------ names


@pytest.mark.parametrize(
    ("alias", "expected"),
    [
        ("wedge", "v"),
        ("V", "v"),
        ("plus", "cross"),
        ("ring", "circle"),
        ("Encirclement", "circle"),
        ("dragnet", "circle"),
        ("BOX", "cube"),
        ("lattice", "grid"),
        ("column", "line"),
        ("row", "line"),
        ("  Circle  ", "circle"),
        ("SPHERE", "sphere"),
    ],
)
def test_aliases(alias, expected):
    assert canonical_formation(alias) == expected
    np.testing.assert_array_equal(
        formation_offsets(alias, 7, 2.0), formation_offsets(expected, 7, 2.0)
    )


def test_all_aliases_target_known_shapes():
    assert set(FORMATION_ALIASES.values()) <= set(FORMATIONS)
    assert all(canonical_formation(f) == f for f in FORMATIONS)


@pytest.mark.parametrize("bad", ["hexagon", "rectangle", "pentagram", "", "circles"])
def test_unknown_name(bad):
    with pytest.raises(FormationError) as exc:
        formation_offsets(bad, 5)
    msg = str(exc.value)
    assert repr(bad) in msg
    for shape in FORMATIONS:
        assert shape in msg
    assert isinstance(exc.value, ValueError)


@pytest.mark.parametrize(
    ("kwargs", "fragment"),
    [
        ({"n": 0}, "n"),
        ({"n": -3}, "n"),
        ({"n": 2.0}, "n"),
        ({"n": True}, "n"),
        ({"n": 5, "spacing": 0.0}, "spacing"),
        ({"n": 5, "spacing": -1.0}, "spacing"),
        ({"n": 5, "spacing": math.nan}, "spacing"),
        ({"n": 5, "spacing": math.inf}, "spacing"),
        ({"n": 5, "spacing": "2"}, "spacing"),
        ({"n": 5, "altitude": math.nan}, "altitude"),
        ({"n": 5, "altitude": -math.inf}, "altitude"),
        ({"n": 5, "heading": math.inf}, "heading"),
    ],
)
def test_parameter_validation(kwargs, fragment):
    with pytest.raises(FormationError, match=fragment):
        formation_offsets("circle", **kwargs)


def test_numpy_integer_n_accepted():
    assert formation_offsets("grid", np.int64(6)).shape == (6, 3)


# ------------------------------------------------------------------ distances


def test_nearest_neighbour_distances_edge_cases():
    assert nearest_neighbour_distances(np.zeros((0, 3))).shape == (0,)
    assert nearest_neighbour_distances(np.zeros((1, 3))).tolist() == [math.inf]
    pts = np.array([[0.0, 0, 0], [3, 4, 0], [10, 0, 0]])
    np.testing.assert_allclose(nearest_neighbour_distances(pts), [5.0, 5.0, math.sqrt(65.0)])
    dup = nearest_neighbour_distances(np.vstack([pts, pts[:1]]))
    np.testing.assert_allclose(dup, [0.0, 5.0, math.sqrt(65.0), 0.0])  # duplicates: 0
    with pytest.raises(ValueError, match="2-D"):
        nearest_neighbour_distances(np.zeros(3))
    with pytest.raises(ValueError, match="NaN or inf at rows \\[1\\]"):
        nearest_neighbour_distances(np.array([[0.0, 0, 0], [np.nan, 0, 0]]))


# ------------------------------------------------------------------ CSV


def to_csv(points: np.ndarray, order=None) -> str:
    order = range(len(points)) if order is None else order
    rows = [",".join([str(i), *(repr(float(v)) for v in points[i])]) for i in order]
    return "id,x,y,z\n" + "\n".join(rows) + "\n"


@settings(max_examples=50, deadline=None)
@given(name=st.sampled_from(FORMATIONS), n=st.integers(1, 60), seed=st.integers(0, 2**16))
def test_csv_round_trip(name, n, seed):
    pts = formation_offsets(name, n, 2.0, 3.0)
    order = np.random.default_rng(seed).permutation(n)
    np.testing.assert_array_equal(parse_formation_csv(to_csv(pts, order)), pts)


def test_csv_tolerates_fences_whitespace_and_blank_lines():
    text = "\n  ```csv\n ID , X , Y , Z \n\n 1 , 1.5 , -2 , 3e0 \r\n0,0,0,1\n\n```\n   \n"
    np.testing.assert_array_equal(parse_formation_csv(text), [[0, 0, 1], [1.5, -2, 3]])


def test_csv_paper_example():
    text = "id,x,y,z\n0,1.0,0.0,5\n1,-1.0,0.0,5\n"
    pts = parse_formation_csv(text)
    assert pts.shape == (2, 3)
    assert validate_offsets(pts, 2, 2.0) == []


@pytest.mark.parametrize(
    ("text", "fragment"),
    [
        ("", "empty"),
        ("```\n```", "empty"),
        ("id,x,y,z\n", "no rows"),
        ("0,0,0,0\n1,1,0,0", "header"),
        ("Here is the table:\nid,x,y,z\n0,0,0,0", "header"),
        ("id,x,y\n0,0,0", "header"),
        ("id,x,y,z\n0,0,0", "4 columns"),
        ("id,x,y,z\n0,0,0,0,0", "4 columns"),
        ("id,x,y,z\n0,0,0,0,", "4 columns"),
        ("id,x,y,z\na,0,0,0", "id"),
        ("id,x,y,z\n0.0,0,0,0", "id"),
        ("id,x,y,z\n0,zero,0,0", "not a number"),
        ("id,x,y,z\n0,0,,0", "not a number"),
        ("id,x,y,z\n0,0,nan,0", "finite"),
        ("id,x,y,z\n0,0,0,inf", "finite"),
        ("id,x,y,z\n0,0,0,-Infinity", "finite"),
        ("id,x,y,z\n0,0,0,0\n0,1,0,0", "duplicate"),
        ("id,x,y,z\n0,0,0,0\n2,1,0,0", "missing"),
        ("id,x,y,z\n1,0,0,0\n2,1,0,0", "missing"),
        ("id,x,y,z\n-1,0,0,0\n0,1,0,0", "0..1"),
    ],
)
def test_csv_rejections(text, fragment):
    with pytest.raises(FormationError, match=fragment):
        parse_formation_csv(text)


def test_csv_rejects_non_string():
    with pytest.raises(FormationError):
        parse_formation_csv(b"id,x,y,z\n0,0,0,0")  # type: ignore[arg-type]


# ------------------------------------------------------------------ validate_offsets


def test_validate_accepts_good_formation():
    assert validate_offsets(formation_offsets("circle", 12, 2.0), 12, 2.0) == []


def test_validate_flags_duplicate():
    pts = formation_offsets("grid", 9, 2.0)
    pts[4] = pts[0]
    problems = validate_offsets(pts, 9, 2.0)
    assert any("duplicate" in p for p in problems)
    assert any("(0, 4)" in p for p in problems)


def test_validate_flags_too_close():
    pts = formation_offsets("line", 5, 2.0)
    pts[1, 1] = pts[0, 1] + 0.5  # 0.5 m < 1.0 m threshold
    problems = validate_offsets(pts, 5, 2.0)
    assert any("closer than" in p for p in problems)
    assert not any("duplicate" in p for p in problems)


def test_validate_flags_wrong_count():
    pts = formation_offsets("circle", 7, 2.0)
    problems = validate_offsets(pts, 8, 2.0)
    assert problems == ["expected 8 points, got 7"]


def test_validate_flags_spacing():
    pts = formation_offsets("grid", 16, 5.0)
    problems = validate_offsets(pts, 16, 2.0)
    assert any("median nearest-neighbour" in p for p in problems)
    assert validate_offsets(formation_offsets("grid", 16, 2.9), 16, 2.0) == []
    assert validate_offsets(formation_offsets("grid", 16, 2.9), 16, 2.0, rel_tol=0.1) != []


def test_validate_flags_nan_and_shape():
    pts = formation_offsets("circle", 4, 2.0)
    pts[2, 0] = np.nan
    assert any("NaN" in p for p in validate_offsets(pts, 4, 2.0))
    assert "shape" in validate_offsets(np.zeros((4, 2)), 4, 2.0)[0]


def test_validate_bad_arguments():
    pts = formation_offsets("circle", 4, 2.0)
    with pytest.raises(FormationError):
        validate_offsets(pts, 4, 0.0)
    with pytest.raises(FormationError):
        validate_offsets(pts, 4, 2.0, rel_tol=1.0)
    with pytest.raises(FormationError):
        validate_offsets(pts, 0, 2.0)


# ------------------------------------------------------------------- formation size
SHAPE_KINDS = [(shape, kind) for shape in FORMATIONS for kind in sorted(SIZE_KINDS[shape])]


def size(kind, value):
    return SimpleNamespace(kind=kind, value_m=value)


def measured(shape: str, kind: SizeKind, pts: np.ndarray) -> float:
    """The size definitions of size_of, measured on built offsets (heading 0)."""
    c = pts - pts.mean(axis=0)
    radius = float(np.linalg.norm(c, axis=1).max())
    if kind is SizeKind.RADIUS:
        return radius
    if kind is SizeKind.DIAMETER or (shape == "circle" and kind is SizeKind.WIDTH):
        return 2.0 * radius
    if kind is SizeKind.SIDE and shape == "cube":
        return float(np.ptp(pts, axis=0).max())
    if kind is SizeKind.SIDE and shape == "triangle":
        return math.sqrt(3.0) * float(np.linalg.norm(pts[0] - pts.mean(axis=0)))  # see test
    return float(np.ptp(pts[:, :2], axis=0).max())


def test_size_kinds_cover_every_shape():
    assert set(SIZE_KINDS) == set(FORMATIONS)
    assert size_kinds("ring") == {SizeKind.RADIUS, SizeKind.DIAMETER, SizeKind.WIDTH}
    assert size_kinds("square") == {SizeKind.SIDE, SizeKind.WIDTH}
    assert size_kinds("grid") == size_kinds("line") == {SizeKind.WIDTH}


@pytest.mark.parametrize(("shape", "kind"), SHAPE_KINDS)
@pytest.mark.parametrize("n", range(2, 31))
def test_spacing_for_size_inverts_size_of(shape, kind, n):
    for value in (0.7, 5.0, 123.0):
        s = spacing_for_size(shape, n, size(kind, value))
        assert s > 0.0
        assert size_of(shape, n, s, kind) == pytest.approx(value, rel=1e-12)
        assert spacing_for_size(shape, n, size(kind, size_of(shape, n, 2.5, kind))) == (
            pytest.approx(2.5, rel=1e-12)
        )


@pytest.mark.parametrize(("shape", "kind"), SHAPE_KINDS)
@pytest.mark.parametrize("n", [2, 3, 4, 5, 7, 8, 9, 12, 16, 24, 27, 30])
def test_built_formation_has_the_requested_size(shape, kind, n):
    if kind is SizeKind.SIDE and shape == "triangle" and n % 3:
        pytest.skip("the triangle's far vertices are occupied only for n a multiple of 3")
    s = spacing_for_size(shape, n, size(kind, 7.0))
    pts = formation_offsets(shape, n, s, 3.0)
    assert measured(shape, kind, pts) == pytest.approx(7.0, abs=1e-9)
    # the size does not depend on heading or altitude
    assert size_of(shape, n, s, kind) == pytest.approx(7.0, rel=1e-12)


@pytest.mark.parametrize("n", range(2, 31))
def test_closed_forms(n):
    r = size_of("circle", n, 2.0, SizeKind.RADIUS)
    assert r == pytest.approx(circle_radius(n, 2.0), rel=1e-15)
    assert size_of("circle", n, 2.0, "width") == size_of("circle", n, 2.0, "diameter") == 2 * r
    assert size_of("line", n, 2.0, "width") == pytest.approx(2.0 * (n - 1))
    assert size_of("grid", n, 2.0, "width") == pytest.approx(2.0 * (math.ceil(math.sqrt(n)) - 1))
    side = 2.0 * (n / 4 if n > 4 else 1.0)
    assert size_of("square", n, 2.0, "side") == pytest.approx(side)
    assert size_of("square", n, 2.0, "width") == pytest.approx(side)
    assert size_of("triangle", n, 2.0, "side") == pytest.approx(2.0 * max(n, 3) / 3)


@pytest.mark.parametrize("n", range(4, 31))
def test_triangle_drones_stand_on_the_triangle_of_that_side(n):
    s = spacing_for_size("triangle", n, size(SizeKind.SIDE, 9.0))
    pts = formation_offsets("triangle", n, s)[:, :2]
    # the triangle has vertex 0 at the front; its centre is at the circumradius behind it
    centre = pts[0] - [9.0 / math.sqrt(3.0), 0.0]
    ang = math.pi / 3 + 2 * math.pi * np.arange(3) / 3  # outward normals of the sides
    normals = np.column_stack([np.cos(ang), np.sin(ang)])
    d = (pts - centre) @ normals.T  # distance along each normal
    inradius = 9.0 / (2.0 * math.sqrt(3.0))
    assert np.all(d <= inradius + 1e-9)
    assert np.allclose(d.max(axis=1), inradius, atol=1e-9)  # on the boundary


def test_cube_side_of_a_full_lattice():
    assert size_of("cube", 27, 1.5, "side") == pytest.approx(3.0)
    assert size_of("cube", 64, 1.0, "width") == pytest.approx(3.0)


def test_size_errors():
    with pytest.raises(FormationError, match="one drone"):
        spacing_for_size("grid", 1, size(SizeKind.WIDTH, 5.0))
    assert size_of("grid", 1, 2.0, "width") == 0.0
    with pytest.raises(FormationError, match="a circle has no side"):
        spacing_for_size("ring", 8, size(SizeKind.SIDE, 5.0))
    with pytest.raises(FormationError, match="unknown size kind"):
        size_of("circle", 8, 2.0, "height")
    for bad in (0.0, -1.0, math.inf, math.nan):
        with pytest.raises(FormationError):
            spacing_for_size("circle", 8, size(SizeKind.RADIUS, bad))

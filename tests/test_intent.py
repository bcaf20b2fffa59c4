"""Tests for uavgent.intent: regions, groups, intents, context and check_intent."""

from __future__ import annotations

import json
import math
import pickle

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from pydantic import ValidationError

from uavgent.formations import FORMATIONS
from uavgent.intent import (
    BoxRegion,
    FormationSize,
    GroupSpec,
    Intent,
    IntentError,
    InterpretContext,
    PolygonRegion,
    Problem,
    ProblemKind,
    SearchRegion,
    SizeKind,
    altitude_problem,
    check_intent,
    circle_region,
    geofence_problem,
    parse_region,
    require_valid,
    spacing_problem,
)

CARS = ("car1", "car2", "car3")


def ctx(**kw) -> InterpretContext:
    kw.setdefault("n_drones", 24)
    kw.setdefault("target_names", CARS)
    return InterpretContext(**kw)


# ----------------------------------------------------------------------- regions


class TestBoxRegion:
    def test_geometry(self):
        b = SearchRegion.box(0, -50, 200, 100)
        assert isinstance(b, BoxRegion) and isinstance(b, SearchRegion)
        assert b.area() == pytest.approx(200 * 150)
        assert b.bounds() == (0, -50, 200, 100)
        assert b.centroid() == (100, 25)
        assert b.vertices_array().shape == (4, 2)

    def test_contains_boundary_inclusive(self):
        b = SearchRegion.box(0, 0, 10, 5)
        got = b.contains([[0, 0], [10, 5], [5, 2.5], [10.1, 1], [5, -0.1]])
        assert got.tolist() == [True, True, True, False, False]
        assert b.contains([1, 1]).shape == (1,)

    @pytest.mark.parametrize("args", [(0, 0, 0, 5), (0, 0, 5, 0), (5, 0, 0, 5), (0, 0, 1e-6, 1e-6)])
    def test_no_area(self, args):
        with pytest.raises(ValueError, match="region has no area"):
            SearchRegion.box(*args)

    @pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
    def test_non_finite(self, bad):
        with pytest.raises(ValidationError):
            BoxRegion(xmin=bad, ymin=0, xmax=1, ymax=1)

    def test_extra_field_forbidden_and_frozen(self):
        with pytest.raises(ValidationError):
            BoxRegion(xmin=0, ymin=0, xmax=1, ymax=1, zmax=3)
        b = SearchRegion.box(0, 0, 1, 1)
        with pytest.raises(ValidationError):
            b.xmin = 4  # type: ignore[misc]

    def test_expanded_about_centroid(self):
        b = SearchRegion.box(0, 0, 100, 80)
        e = b.expanded(1.5)
        assert isinstance(e, BoxRegion)
        assert e.centroid() == pytest.approx(b.centroid())
        assert e.area() == pytest.approx(b.area() * 2.25)
        with pytest.raises(ValueError):
            b.expanded(0)
        with pytest.raises(ValueError):
            b.expanded(math.nan)


class TestPolygonRegion:
    def test_triangle_geometry(self):
        p = SearchRegion.polygon([(0, 0), (100, 0), (100, 80)])
        assert isinstance(p, PolygonRegion)
        assert p.area() == pytest.approx(4000)
        assert p.bounds() == (0, 0, 100, 80)
        assert p.centroid() == pytest.approx((200 / 3, 80 / 3))

    def test_contains_concave(self):
        # an L shape; (7.5, 7.5) is in the notch
        L = SearchRegion.polygon([(0, 0), (10, 0), (10, 5), (5, 5), (5, 10), (0, 10)])
        pts = np.array([[2, 2], [7.5, 7.5], [7.5, 2], [2, 7.5], [10, 2.5], [11, 1]])
        assert L.contains(pts).tolist() == [True, False, True, True, True, False]
        assert L.area() == pytest.approx(75)

    def test_closing_vertex_dropped(self):
        p = SearchRegion.polygon([(0, 0), (1, 0), (1, 1), (0, 1), (0, 0)])
        assert len(p.vertices) == 4

    @pytest.mark.parametrize(
        "verts",
        [[(0, 0), (1, 1), (2, 2)], [(0, 0), (1, 0), (2, 0), (3, 0)], [(5, 5), (6, 6), (7, 7)]],
    )
    def test_collinear_has_no_area(self, verts):
        with pytest.raises(ValueError, match="region has no area"):
            SearchRegion.polygon(verts)

    def test_self_intersecting_rejected(self):
        with pytest.raises(ValueError, match="intersect"):
            SearchRegion.polygon([(0, 0), (10, 10), (10, 0), (0, 10)])

    def test_too_few_or_repeated_vertices(self):
        with pytest.raises(ValidationError):
            PolygonRegion(vertices=[(0, 0), (1, 0)])
        with pytest.raises(ValueError, match="repeated"):
            SearchRegion.polygon([(0, 0), (1, 0), (0, 0), (0, 1)])

    def test_expanded_and_within(self):
        p = SearchRegion.polygon([(0, 0), (100, 0), (100, 80), (0, 80)])
        e = p.expanded(2.0)
        assert e.area() == pytest.approx(4 * p.area())
        assert e.centroid() == pytest.approx(p.centroid())
        assert p.within(e) and not e.within(p)
        assert p.within(SearchRegion.box(-1, -1, 101, 81))

    def test_within_non_convex(self):
        u = SearchRegion.polygon(
            [(0, 0), (30, 0), (30, 30), (20, 30), (20, 10), (10, 10), (10, 30), (0, 30)]
        )
        inside_arm = SearchRegion.box(1, 11, 9, 29)
        across_gap = SearchRegion.box(1, 20, 29, 25)  # corners in the arms, middle in the gap
        assert inside_arm.within(u)
        assert not across_gap.within(u)

    def test_within_and_contains_tolerance(self):
        tri = SearchRegion.polygon([(0, 0), (100, 0), (0, 100)])
        assert tri.within(tri) and tri.within(tri.expanded(1.0))
        assert SearchRegion.polygon([(0, 0), (100, 1e-7), (0, 100)]).within(tri)
        assert not SearchRegion.polygon([(0, 0), (100, 1e-3), (0, 100)]).within(tri)
        near = [[50 + 1e-10, 50 + 1e-10], [50.5, 50.5], [-1e-3, 50]]
        assert tri.contains(near).tolist() == [True, False, False]
        assert tri.contains(near, tol=1e-2).tolist() == [True, False, True]
        assert tri.contains(near, tol=0.0).tolist() == [False, False, False]

    def test_to_polygon(self):
        b = SearchRegion.box(0, 0, 4, 2)
        p = b.to_polygon()
        assert p.area() == pytest.approx(b.area())


class TestRegionHelpers:
    def test_circle_region_covers_disc(self):
        c = circle_region(10, 20, 50)
        assert c.contains([[10 + 50, 20], [10, 20 - 50], [10 + 35.3, 20 + 35.3]]).all()
        assert math.pi * 50**2 < c.area() < 1.02 * math.pi * 50**2
        with pytest.raises(ValueError, match="no area"):
            circle_region(0, 0, 0)

    def test_sample_grid(self):
        b = SearchRegion.box(0, 0, 100, 50)
        pts = b.sample_grid(10)
        assert pts.shape == (50, 2)
        assert b.contains(pts).all()
        tiny = SearchRegion.box(0, 0, 1, 1)
        assert len(tiny.sample_grid(100)) >= 1
        with pytest.raises(ValueError):
            b.sample_grid(0)

    def test_sample_uniform(self):
        tri = SearchRegion.polygon([(0, 0), (100, 0), (0, 100)])
        pts = tri.sample_uniform(500, rng=1)
        assert pts.shape == (500, 2) and tri.contains(pts).all()
        assert np.array_equal(pts, tri.sample_uniform(500, rng=1))

    def test_parse_region(self):
        b = parse_region({"kind": "box", "xmin": 0, "ymin": 0, "xmax": 1, "ymax": 2})
        assert isinstance(b, BoxRegion)
        p = parse_region('{"kind": "polygon", "vertices": [[0,0],[1,0],[0,1]]}')
        assert isinstance(p, PolygonRegion)
        assert parse_region(b) is b
        with pytest.raises(ValidationError):
            parse_region({"kind": "circle", "r": 3})

    @settings(max_examples=60, deadline=None)
    @given(
        st.lists(st.tuples(st.floats(-1e3, 1e3), st.floats(-1e3, 1e3)), min_size=3, max_size=8),
        st.floats(0.1, 5.0),
    )
    def test_polygon_properties(self, verts, factor):
        try:
            p = SearchRegion.polygon(verts)
        except ValueError:
            return
        assert p.area() > 0
        xmin, ymin, xmax, ymax = p.bounds()
        assert xmin < xmax and ymin < ymax
        e = p.expanded(factor)
        assert e.area() == pytest.approx(p.area() * factor**2, rel=1e-6)
        assert p.contains(p.vertices_array()).all()


# ------------------------------------------------------------------------ groups


class TestGroupSpec:
    def test_targets_or_all(self):
        assert GroupSpec(targets=["car1"]).targets == ["car1"]
        assert GroupSpec(all_targets=True).all_targets
        with pytest.raises(ValidationError):
            GroupSpec()
        with pytest.raises(ValidationError):
            GroupSpec(targets=["car1"], all_targets=True)

    @pytest.mark.parametrize("name", ["all", "ALL", " all "])
    def test_all_is_not_a_name(self, name):
        with pytest.raises(ValidationError, match="all_targets"):
            GroupSpec(targets=[name])

    def test_formation_canonical(self):
        assert GroupSpec(targets=["a"], formation="Ring").formation == "circle"
        assert GroupSpec(targets=["a"], formation="wedge").formation == "v"
        with pytest.raises(ValidationError, match="valid shapes"):
            GroupSpec(targets=["a"], formation="hexagon")

    def test_drones_bound_and_duplicates(self):
        with pytest.raises(ValidationError):
            GroupSpec(targets=["a"], drones=0)
        with pytest.raises(ValidationError):
            GroupSpec(targets=["a", "a"])

    def test_target_names(self):
        assert GroupSpec(all_targets=True).target_names(CARS) == CARS
        assert GroupSpec(targets=["car2"]).target_names(CARS) == ("car2",)


# ------------------------------------------------------------------------ intent


def track(**kw) -> Intent:
    kw.setdefault("groups", [{"all_targets": True}])
    return Intent(mode="track", **kw)


class TestIntent:
    def test_defaults_match_motion_descriptor(self):
        i = Intent(mode="stationary")
        assert i.tracking is False and i.formation == "grid"
        assert i.even_split is False and i.spacing == 2.0
        assert i.altitude is None and i.groups == [] and i.on_detect is None
        assert not i.hold_position

    def test_tracking_derived_and_checked(self):
        assert track().tracking is True
        with pytest.raises(ValidationError, match="tracking"):
            Intent(mode="track", tracking=False, groups=[{"all_targets": True}])
        with pytest.raises(ValidationError, match="tracking"):
            Intent(mode="stationary", tracking=True)

    def test_track_needs_group_search_needs_region(self):
        with pytest.raises(ValidationError, match="at least one group"):
            Intent(mode="track")
        with pytest.raises(ValidationError, match="search_region"):
            Intent(mode="search")
        s = Intent(
            mode="search", search_region={"kind": "box", "xmin": 0, "ymin": 0, "xmax": 5, "ymax": 5}
        )
        assert s.on_detect == "circle" and isinstance(s.search_region, BoxRegion)

    def test_group_formation_filled_from_default(self):
        i = track(formation="square", groups=[{"targets": ["car1"]}, GroupSpec(targets=["car2"])])
        assert [g.formation for g in i.groups] == ["square", "square"]
        i = track(formation="ring", groups=[{"targets": ["car1"], "formation": "plus"}])
        assert i.formation == "circle" and i.groups[0].formation == "cross"

    def test_group_consistency(self):
        with pytest.raises(ValidationError, match="more than one group"):
            track(groups=[{"targets": ["car1"]}, {"targets": ["car1", "car2"]}])
        with pytest.raises(ValidationError, match="only group"):
            track(groups=[{"all_targets": True}, {"targets": ["car1"]}])

    def test_bounds(self):
        for bad in (0.0, -1.0, math.inf, math.nan):
            with pytest.raises(ValidationError):
                Intent(mode="stationary", spacing=bad)
        with pytest.raises(ValidationError):
            Intent(mode="stationary", altitude=-1)
        with pytest.raises(ValidationError):
            Intent(mode="stationary", formation="hexagon")
        with pytest.raises(ValidationError):
            Intent(mode="hover")
        with pytest.raises(ValidationError):
            Intent(mode="stationary", colour="red")
        with pytest.raises(ValidationError, match="hold_position"):
            track(hold_position=True)

    def test_replace_revalidates(self):
        i = track(spacing=3.0)
        j = i.replace(mode="stationary", hold_position=True)
        assert j.tracking is False and j.groups == i.groups and j.spacing == 3.0
        assert i.mode == "track"  # unchanged
        with pytest.raises(ValidationError):
            i.replace(spacing=-2)

    def test_schema_is_clean_json(self):
        schema = Intent.model_json_schema()
        text = json.dumps(schema)
        again = json.loads(text)
        assert again["additionalProperties"] is False
        assert set(again["required"]) == {"mode", "tracking"}
        props = again["properties"]
        assert props["mode"]["enum"] == ["stationary", "track", "search"]
        assert props["formation"]["enum"] == list(FORMATIONS)
        assert props["spacing"]["exclusiveMinimum"] == 0.0
        defs = again["$defs"]
        for name in ("BoxRegion", "PolygonRegion", "GroupSpec"):
            assert defs[name]["additionalProperties"] is False
        assert "kind" in defs["BoxRegion"]["required"]
        assert "kind" in defs["PolygonRegion"]["required"]
        assert defs["PolygonRegion"]["properties"]["vertices"]["minItems"] == 3

    @pytest.mark.parametrize(
        "intent",
        [
            Intent(mode="stationary"),
            track(formation="circle", spacing=3.5, altitude=20.0, even_split=True),
            track(
                groups=[
                    {"targets": ["car1"], "formation": "square", "drones": 8},
                    {"targets": ["car2", "car3"]},
                ]
            ),
            Intent(
                mode="search",
                search_region=SearchRegion.box(0, 0, 200, 150),
                search_target="missing person",
                on_detect="cube",
                raw_text="Search ...",
            ),
            Intent(mode="search", search_region=circle_region(5, 5, 20)),
            Intent(mode="stationary", hold_position=True, groups=[{"all_targets": True}]),
        ],
    )
    def test_json_round_trip(self, intent):
        text = intent.to_json()
        back = Intent.from_json(text)
        assert back == intent
        assert json.loads(text) == json.loads(back.to_json())
        assert Intent.model_validate(json.loads(text)) == intent

    def test_from_json_rejects_bad(self):
        with pytest.raises(ValidationError):
            Intent.from_json('{"mode": "track", "tracking": true, "groups": []}')
        with pytest.raises(ValidationError):
            Intent.from_json("not json")


class TestIntentError:
    def test_words_and_type(self):
        e = IntentError("unknown target 'car 7'", ["car 7"])
        assert isinstance(e, ValueError) and e.words == ["car 7"]
        assert "car 7" in str(e)
        assert IntentError("empty").words == []
        back = pickle.loads(pickle.dumps(e))
        assert back.words == ["car 7"] and str(back) == str(e)


# ----------------------------------------------------------------------- context


class TestInterpretContext:
    def test_defaults_and_conversion(self):
        c = ctx(
            regions={"forest": {"kind": "box", "xmin": 0, "ymin": 0, "xmax": 1, "ymax": 1}},
            current_groups=[["car1"], ["car2", "car3"]],
        )
        assert c.altitude_band == (2.0, 120.0) and c.spacing_range == (0.5, 50.0)
        assert isinstance(c.regions["forest"], BoxRegion)
        assert c.current_groups == (("car1",), ("car2", "car3"))
        assert c.geofence is None

    def test_keyword_only_and_frozen(self):
        with pytest.raises(TypeError):
            InterpretContext(CARS, 24)  # type: ignore[misc]
        c = ctx()
        with pytest.raises(ValidationError):  # a frozen pydantic model
            c.n_drones = 3  # type: ignore[misc]

    @pytest.mark.parametrize(
        "kw",
        [
            {"n_drones": 0},
            {"n_drones": True},
            {"target_names": ("car1", "CAR1")},
            {"target_names": ("all",)},
            {"target_names": ("",)},
            {"target_names": "car1"},
            {"target_labels": {"car9": "red car"}},
            {"current_groups": (("car9",),)},
            {"current_groups": (("car1",), ("car1",))},
            {"current_groups": ((),)},
            {"altitude_band": (50.0, 10.0)},
            {"altitude_band": (0.0, math.inf)},
            {"spacing_range": (0.0, 5.0)},
            {"regions": {"x": {"kind": "box", "xmin": 0, "ymin": 0, "xmax": 0, "ymax": 1}}},
        ],
    )
    def test_invalid(self, kw):
        with pytest.raises(ValueError):
            ctx(**kw)


class TestCheckIntent:
    def test_accepts_valid(self):
        i = track(spacing=3.0, altitude=20.0)
        assert check_intent(i, ctx()) == []
        assert require_valid(i, ctx()) is i

    def test_unknown_target(self):
        i = track(groups=[{"targets": ["car7"]}])
        (p,) = check_intent(i, ctx())
        assert p == Problem(
            ProblemKind.GROUNDING,
            "unknown target(s) ['car7']; known targets: ['car1', 'car2', 'car3']",
            ("car7",),
        )
        with pytest.raises(IntentError) as ei:
            require_valid(i, ctx())
        assert ei.value.words == ["car7"]

    def test_limits(self):
        with pytest.raises(IntentError, match="spacing") as ei:
            require_valid(track(spacing=60.0), ctx())
        assert ei.value.words == ["60 m"]
        with pytest.raises(IntentError, match="altitude") as ei:
            require_valid(track(altitude=5000.0), ctx())
        assert ei.value.words == ["5000 m"]
        with pytest.raises(IntentError, match="drones"):
            require_valid(
                track(
                    groups=[
                        {"targets": ["car1"], "drones": 20},
                        {"targets": ["car2"], "drones": 20},
                    ]
                ),
                ctx(),
            )
        with pytest.raises(IntentError, match="drones"):
            require_valid(track(groups=[{"targets": [n]} for n in CARS]), ctx(n_drones=2))
        with pytest.raises(IntentError, match="no targets"):
            require_valid(track(), ctx(target_names=()))

    def test_every_problem_is_classified(self):
        i = track(
            groups=[{"targets": ["car7"], "drones": 30}, {"targets": ["car1"]}],
            spacing=60.0,
            altitude=5000.0,
        )
        problems = check_intent(i, ctx(n_drones=1))
        kinds = [p.kind for p in problems]
        assert kinds == [ProblemKind.GROUNDING] + [ProblemKind.LIMIT] * 4
        assert [p.words for p in problems] == [
            ("car7",),
            (),
            ("30 drones",),
            ("60 m",),
            ("5000 m",),
        ]
        assert all(isinstance(p.error(), IntentError) for p in problems)

    def test_value_checks_quote_the_words(self):
        c = ctx(geofence=SearchRegion.box(-100, -100, 100, 100))
        assert spacing_problem(3.0, c) is None and altitude_problem(20.0, c) is None
        p = spacing_problem(60.0, c, "60 m apart")
        assert p.message == "spacing 60 m ('60 m apart') is outside the allowed range [0.5, 50] m"
        assert p.words == ("60 m apart",) and p.kind is ProblemKind.LIMIT
        assert altitude_problem(1.0, c).words == ("1 m",)
        g = geofence_problem(SearchRegion.box(0, 0, 150, 50), c, "the box")
        assert g.message == "the search region 'the box' leaves the geofence"
        assert geofence_problem(SearchRegion.box(0, 0, 100, 100), c) is None  # touching

    def test_geofence(self):
        fence = SearchRegion.box(-100, -100, 100, 100)
        ok = Intent(mode="search", search_region=SearchRegion.box(0, 0, 50, 50))
        bad = Intent(mode="search", search_region=SearchRegion.box(0, 0, 150, 50))
        assert require_valid(ok, ctx(geofence=fence)) is ok
        assert [p.kind for p in check_intent(bad, ctx(geofence=fence))] == [ProblemKind.LIMIT]
        with pytest.raises(IntentError, match="geofence"):
            require_valid(bad, ctx(geofence=fence))


# ------------------------------------------------------------------- formation size


def radius(value: float) -> FormationSize:
    return FormationSize(kind=SizeKind.RADIUS, value_m=value)


class TestFormationSize:
    def test_model(self):
        s = FormationSize(kind="side", value_m=10)
        assert s.kind is SizeKind.SIDE and s.value_m == 10.0 and s.words() == "10 m side"
        for bad in (0.0, -1.0, math.inf, math.nan, 1e6):
            with pytest.raises(ValidationError):
                FormationSize(kind="radius", value_m=bad)
        with pytest.raises(ValidationError):
            FormationSize(kind="height", value_m=2.0)
        with pytest.raises(ValidationError):
            FormationSize(kind="radius", value_m=2.0, unit="ft")
        with pytest.raises(ValidationError):
            s.value_m = 3.0  # frozen

    def test_intent_field_default_and_json_round_trip(self):
        assert track().formation_size is None
        i = track(groups=[{"all_targets": True, "formation": "ring"}], formation_size=radius(2))
        j = Intent.from_json(i.to_json())
        assert j == i and j.formation_size == radius(2.0)
        assert json.loads(i.to_json())["formation_size"] == {"kind": "radius", "value_m": 2.0}
        assert (
            Intent.model_validate({**i.model_dump(), "formation_size": None}).formation_size is None
        )
        assert i.replace(spacing=3.0).formation_size == radius(2.0)
        with pytest.raises(ValidationError):
            track(formation_size={"kind": "radius", "value_m": 2.0, "extra": 1})

    def test_json_schema_documents_the_field(self):
        schema = Intent.model_json_schema()
        prop = schema["properties"]["formation_size"]
        assert "radius" in prop["description"] and "derived" in prop["description"]
        assert "formation_size" not in schema.get("required", [])
        defs = schema["$defs"]
        assert defs["SizeKind"]["enum"] == ["radius", "diameter", "side", "width"]
        assert defs["FormationSize"]["additionalProperties"] is False

    def test_read_back(self):
        circle = [GroupSpec(targets=["car1"], formation="circle")]
        i = Intent(mode="track", groups=circle, formation_size=radius(5), raw_text="x")
        assert i.describe() == "Track car1 in a circle of 5 m radius."
        i = i.replace(altitude=12.0, formation_size=FormationSize(kind="diameter", value_m=10))
        assert i.describe() == "Track car1 in a circle of 10 m diameter, at 12 m altitude."
        two = Intent(
            mode="track",
            groups=[
                GroupSpec(targets=["car1"], formation="circle"),
                GroupSpec(targets=["car2", "car3"], formation="square"),
            ],
            even_split=True,
            formation_size=FormationSize(kind="width", value_m=8),
        )
        assert two.describe() == (
            "Track car1 in a circle and car2 and car3 together in a square, each 8 m wide, "
            "groups balanced."
        )
        sq = Intent(
            mode="stationary", formation="square", formation_size={"kind": "side", "value_m": 6}
        )
        assert sq.describe() == "Hold station in a square with 6 m sides."
        search = Intent(
            mode="search",
            search_region=SearchRegion.box(0, 0, 10, 10),
            search_target="person",
            formation_size=radius(4),
        )
        assert search.describe() == (
            "Search the box x 0 to 10 m, y 0 to 10 m for the person; when found, form a "
            "circle of 4 m radius around it."
        )

    def test_limit_problem_names_the_size(self):
        ring = track(
            groups=[{"all_targets": True, "formation": "ring"}], formation_size=radius(1.8)
        )
        (p,) = check_intent(ring, ctx())
        assert p.kind is ProblemKind.LIMIT and p.words == ("1.8 m radius",)
        assert p.message == (
            "a circle of 1.8 m radius for 24 drones gives 0.47 m spacing; at least 0.5 m is needed"
        )
        with pytest.raises(IntentError) as ei:
            require_valid(ring, ctx())
        assert ei.value.words == ["1.8 m radius"]
        assert check_intent(ring.replace(formation_size=radius(2.0)), ctx()) == []  # 0.52 m
        big = ring.replace(formation_size=radius(500.0))
        (p,) = check_intent(big, ctx())
        assert p.message.endswith("gives 131 m spacing; at most 50 m is allowed")

    def test_limit_uses_the_balanced_group_sizes(self):
        groups = [{"targets": ["car1"], "formation": "line"}, {"targets": ["car2"]}]
        i = track(groups=groups, formation_size=FormationSize(kind="width", value_m=5.0))
        # 24 drones -> 12 + 12: a 5 m line of 12 is 0.4545 m apart, a 5 m grid of 12 is 1.67 m
        (p,) = check_intent(i, ctx())
        assert "a line 5 m wide for 12 drones gives 0.455 m" in p.message
        assert check_intent(i, ctx(n_drones=10)) == []  # 5 + 5: 1.25 m
        fixed = track(
            groups=[{"targets": ["car1"], "formation": "line", "drones": 3}, {"targets": ["car2"]}],
            formation_size=FormationSize(kind="width", value_m=5.0),
        )
        assert check_intent(fixed, ctx()) == []  # 3 drones in the line: 2.5 m
        one = track(groups=[{"targets": ["car1"], "drones": 1}, {"targets": ["car2"]}])
        one = one.replace(formation_size=FormationSize(kind="width", value_m=0.1))
        assert check_intent(one, ctx(n_drones=2)) == []  # 1-drone groups have no spacing
        assert len(check_intent(one, ctx(n_drones=3))) == 1  # 1 + 2: 0.1 m apart

    def test_size_replaces_the_spacing_check(self):
        c = ctx(spacing_range=(3.0, 50.0))
        ring = track(
            groups=[{"all_targets": True, "formation": "circle"}], formation_size=radius(20)
        )
        assert ring.spacing == 2.0  # below the range, but not used
        assert check_intent(ring, c) == []  # 24 drones on 20 m radius: 5.2 m
        assert [p.words for p in check_intent(ring.replace(formation_size=None), c)] == [("2 m",)]

    def test_kind_that_does_not_fit_the_shape_is_a_grounding_problem(self):
        i = track(
            groups=[{"targets": ["car1"], "formation": "circle"}, {"targets": ["car2"]}],
            formation_size=FormationSize(kind="side", value_m=4.0),
        )
        problems = check_intent(i, ctx())
        assert [(p.kind, p.words) for p in problems] == [
            (ProblemKind.GROUNDING, ("4 m side",)),
            (ProblemKind.GROUNDING, ("4 m side",)),
        ]
        assert (
            problems[0].message
            == "a circle has no side ('4 m side'); give its diameter, radius or width"
        )
        assert problems[1].message == "a grid has no side ('4 m side'); give its width"
        search = Intent(
            mode="search",
            search_region=SearchRegion.box(0, 0, 10, 10),
            on_detect="line",
            formation_size=radius(4),
        )
        assert [p.kind for p in check_intent(search, ctx())] == [ProblemKind.GROUNDING]
        hold = Intent(mode="stationary", hold_position=True, formation_size=radius(4))
        assert check_intent(hold, ctx()) == []  # holds where it is: no formation is built

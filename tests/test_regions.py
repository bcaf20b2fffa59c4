"""Tests for uavgent.outer.regions: the region sub-language of operator commands."""

from __future__ import annotations

import doctest
import itertools
import math

import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

import uavgent.outer.regions as regions_mod
from uavgent.intent import BoxRegion, IntentError, PolygonRegion, SearchRegion, circle_region
from uavgent.outer.normalise import normalise
from uavgent.outer.regions import GEOFENCE_NAME, RegionSpan, find_regions

FOREST = SearchRegion.box(0, 0, 100, 100)
FIELD = SearchRegion.box(200, 0, 300, 50)
NAMED = {"forest": FOREST, "North_Field": FIELD}
GEOFENCE = SearchRegion.box(-1000, -1000, 1000, 1000)


def regions(command: str, named=None, geofence=GEOFENCE) -> list[RegionSpan]:
    """find_regions on the normalised command, checking the span invariants."""
    text = normalise(command).text
    spans = find_regions(text, NAMED if named is None else named, geofence)
    for s in spans:
        assert text[s.start : s.end] == s.words
        assert s.explicit == (s.name is None)
    for a, b in itertools.pairwise(spans):
        assert a.end <= b.start
    return spans


def one(command: str, **kw) -> RegionSpan:
    spans = regions(command, **kw)
    assert len(spans) == 1, spans
    return spans[0]


def box_of(command: str) -> tuple[float, float, float, float]:
    s = one(command)
    assert s.explicit and isinstance(s.region, BoxRegion)
    return s.region.bounds()


def error(command: str, **kw) -> IntentError:
    with pytest.raises(IntentError) as exc:
        regions(command, **kw)
    assert exc.value.words and all(exc.value.words)
    text = normalise(command).text
    for w in exc.value.words:
        assert w in text
    return exc.value


# ------------------------------------------------------------------------ notations

BOX = (0.0, 0.0, 200.0, 150.0)
CORNERS = [
    "search from (0, 0) to (200, 150)",
    "scan between (0,0) and (200,150) please",
    "sweep the box (0,0)-(200,150)",
    "the rectangle from (0 m, 0 m) to (200 m, 150 m)",
    "corners (0, 0) and (200, 150)",
    "the area with corners at (0, 0) and (200, 150)",
    "search (0,0) to (200,150)",
    "search (0, 0) – (200, 150)",  # en dash
    "from (200, 150) to (0, 0)",  # corners in any order
    "from (0, 150) to (200, 0)",
    "the bounding box (0, 0), (200, 150)",
    "the area bounded by (200, 150) and (0, 0)",
    "the box enclosed by (0, 0) and (200, 150)",
    "from the south-west corner (0, 0) to the north-east corner (200, 150)",
    "from the north-east corner (200, 150) to the south-west corner (0, 0)",
    "from the sw corner (0, 0) to the ne corner (200, 150)",
    "from the southwest corner at (0, 0) to the northeast corner at (200, 150)",
    "from the lower-left (0, 0) to the upper right (200, 150)",
    "between the bottom left corner (0, 0) and the top right corner (200, 150)",
    "from the north-west corner (0, 150) to the south-east corner (200, 0)",
    "from the south-west corner (0, 0) to (200, 150)",
]


@pytest.mark.parametrize("command", CORNERS)
def test_two_corners(command):
    assert box_of(command) == BOX


AXES = [
    "x from 0 to 320 and y from 0 to 200",
    "y from 0 to 200 and x from 0 to 320",
    "x 0-320, y 0-200",
    "x 0-320 m, y 0-200 m",
    "x: 0 to 320; y: 0 to 200",
    "x between 0 and 320, y between 0 and 200",
    "between x = 0 and x = 320 and between y = 0 and y = 200",
    "between x=0 and x=320 and y=0 and y=200",
    "from x = 0 to x = 320 and from y = 0 to y = 200",
    "x = 0..320, y = 0..200",
    "x in [0, 320], y in [0, 200]",
    "x ∈ [0, 320], y ∈ [0, 200]",
    "0 <= x <= 320 and 0 <= y <= 200",
    "0 ≤ x ≤ 320 and 0 ≤ y ≤ 200",
    "320 >= x >= 0, 200 >= y >= 0",
    "x >= 0 and x <= 320 and y >= 0 and y <= 200",
    "0 <= x, x <= 320, 0 <= y, y <= 200",
    "[0, 320] x [0, 200]",
    "[0, 320] × [0, 200]",
    "the area where 0 <= x <= 320 and 0 <= y <= 200",
    "the box with x from 0 to 320 and y from 0 to 200",
    "x from 320 to 0 and y from 200 to 0",  # ranges in words are order-free
    "x between 320 and 0 and y between 200 and 0",
    "x 320-0, y = 200..0",
    "x in (0, 320), y in (0, 200)",
    "x = 0 and x = 320, y = 0 and y = 200",
    "x from 0 until 320, y from 0 until 200",
    "x from 0 till 320 and y from 0 till 200",
    "x=[0,320], y=[0,200]",
    "x = [0, 320], y = [0, 200]",
    "x: [0, 320]; y: [0, 200]",
    "x = (0, 320), y = (0, 200)",
    "between x=0 and x=320, y=0 to y=200",
    "y=0 to y=200 and between x = 0 and x = 320",
    "x = 0 to x = 320, y = 200 to y = 0",
]


@pytest.mark.parametrize("command", AXES)
def test_axis_extents(command):
    assert box_of(command) == (0.0, 0.0, 320.0, 200.0)


@pytest.mark.parametrize(
    ("command", "bounds"),
    [
        ("-50 < x < 50 and -50 < y < 50", (-50.0, -50.0, 50.0, 50.0)),
        ("−50 < x < 50 and −50 < y < 50", (-50.0, -50.0, 50.0, 50.0)),  # unicode minus
        ("x from -50 to -10, y -50--10", (-50.0, -50.0, -10.0, -10.0)),
        ("x −5.5–2.25, y .5–1.5", (-5.5, 0.5, 2.25, 1.5)),
        ("x = -1e3..1e3, y = 0..2.5e2", (-1000.0, 0.0, 1000.0, 250.0)),
        ("from (-5, -3) to (5, 3)", (-5.0, -3.0, 5.0, 3.0)),
    ],
)
def test_negative_and_decimal_numbers(command, bounds):
    assert box_of(command) == bounds


@pytest.mark.parametrize(
    ("command", "bounds"),
    [
        ("a 100 by 80 m box centred at (50, 40)", (0.0, 0.0, 100.0, 80.0)),
        ("a 100 m by 80 m box centered on (50, 40)", (0.0, 0.0, 100.0, 80.0)),
        ("a 100 x 80 rectangle around (50, 40)", (0.0, 0.0, 100.0, 80.0)),
        ("centered on (50,40), 100 x 80", (0.0, 0.0, 100.0, 80.0)),
        ("centred at (50, 40), 100 × 80 m", (0.0, 0.0, 100.0, 80.0)),
        ("the box with its centre at (50, 40), 100 by 80", (0.0, 0.0, 100.0, 80.0)),
        ("a 60 m square around (10, 10)", (-20.0, -20.0, 40.0, 40.0)),
        ("a square of side 60 centred at (10, 10)", (-20.0, -20.0, 40.0, 40.0)),
        ("a 200 by 150 m area from the origin", (0.0, 0.0, 200.0, 150.0)),
        ("200 by 150 from the origin", (0.0, 0.0, 200.0, 150.0)),
        ("a 200 by 150 m area starting at the origin", (0.0, 0.0, 200.0, 150.0)),
        ("a 200 by 150 m box from (10, 20)", (10.0, 20.0, 210.0, 170.0)),
        ("centre (60, 60), 80 wide and 40 tall", (20.0, 40.0, 100.0, 80.0)),
        ("center (60, 60), 80 m wide by 40 m high", (20.0, 40.0, 100.0, 80.0)),
        ("centred on (60, 60), 80 wide, 40 tall", (20.0, 40.0, 100.0, 80.0)),
        ("80 wide and 40 tall, centred on (60, 60)", (20.0, 40.0, 100.0, 80.0)),
        ("a box 80 wide by 40 tall around (60, 60)", (20.0, 40.0, 100.0, 80.0)),
        ("a 40 m tall by 80 m wide box centered at (60, 60)", (20.0, 40.0, 100.0, 80.0)),
        ("an 80 by 40 box, centred at (60, 60)", (20.0, 40.0, 100.0, 80.0)),
        ("the 200 m x 100 m block starting at the origin", (0.0, 0.0, 200.0, 100.0)),
        ("a 200 x 100 area starting at (10, 20)", (10.0, 20.0, 210.0, 120.0)),
    ],
)
def test_centre_or_corner_and_size(command, bounds):
    assert box_of(command) == bounds


@pytest.mark.parametrize(
    ("command", "centre", "radius"),
    [
        ("within 50 m of (100, 80)", (100, 80), 50),
        ("within 50 of (100, 80)", (100, 80), 50),
        ("within a radius of 50 m of (100, 80)", (100, 80), 50),
        ("within a 50 m radius of (100,80)", (100, 80), 50),
        ("a circle of radius 40 around (0,0)", (0, 0), 40),
        ("a circle with a radius of 40 m centred at (0, 0)", (0, 0), 40),
        ("a circle around (0,0) with radius 40", (0, 0), 40),
        ("a 40 m radius around (0, 0)", (0, 0), 40),
        ("a circle of diameter 80 at (0,0)", (0, 0), 40),
        ("within 0.5 km of (-1000, 2000) m", (-1000, 2000), 500),
        ("within 0.5 km of (-1000, 2000)", (-1000, 2000), 500),  # a point is in metres
        ("within 0.5 km of (-1, 2) km", (-1000, 2000), 500),
    ],
)
def test_circle(command, centre, radius):
    s = one(command)
    assert s.explicit and isinstance(s.region, PolygonRegion)
    assert s.region == circle_region(*centre, radius)


@pytest.mark.parametrize(
    ("command", "vertices"),
    [
        ("the polygon (0,0), (100,0), (100,50), (0,50)", [(0, 0), (100, 0), (100, 50), (0, 50)]),
        ("a polygon with vertices at (0,0); (10,0); (5,8)", [(0, 0), (10, 0), (5, 8)]),
        ("vertices (0,0) (10,0) (5,8)", [(0, 0), (10, 0), (5, 8)]),
        ("corners (0, 0), (10, 0) and (5, 8)", [(0, 0), (10, 0), (5, 8)]),
        ("search (0,0), (10,0), (10,10)", [(0, 0), (10, 0), (10, 10)]),
        ("the area (0,0) - (10,0) - (5,8)", [(0, 0), (10, 0), (5, 8)]),
    ],
)
def test_polygon(command, vertices):
    s = one(command)
    assert isinstance(s.region, PolygonRegion)
    assert s.region.vertices == [(float(x), float(y)) for x, y in vertices]


def test_units():
    # a unit at the end applies to every number without one
    assert box_of("the box from (0, 0) to (2, 3) km") == (0.0, 0.0, 2000.0, 3000.0)
    assert box_of("x from 0 to 3 and y from 0 to 2 km") == (0.0, 0.0, 3000.0, 2000.0)
    # a unit applies to its group: a range, a size, a point
    assert box_of("x from 0 to 10 ft and y from 0 to 20 ft") == (0.0, 0.0, 3.048, 6.096)
    assert box_of("x from 0 to 1 km and y from 0 to 500 m") == (0.0, 0.0, 1000.0, 500.0)
    assert box_of("x 0-320 metres, y 0-200 meters") == (0.0, 0.0, 320.0, 200.0)
    assert box_of("from (0 m, 0 m) to (2 km, 1 km)") == (0.0, 0.0, 2000.0, 1000.0)
    assert box_of("a 1 by 0.5 km box centred at (1000, 500) m") == (500.0, 250.0, 1500.0, 750.0)
    # numbers without a unit are metres when metres are the only unit used
    assert box_of("a 100 by 80 m box centred at (50, 40)") == (0.0, 0.0, 100.0, 80.0)
    # a zero needs no unit (0 m = 0 km)
    assert box_of("the box (0, 0)-(0.1 km, 0.08 km)") == (0.0, 0.0, 100.0, 80.0)
    assert box_of("x from 0 to 2 km and y from 0.0 to 1 km") == (0.0, 0.0, 2000.0, 1000.0)
    assert box_of("from (-0, 0) to (1 km, 2 km)") == (0.0, 0.0, 1000.0, 2000.0)


def test_span_covers_the_whole_expression():
    s = one("please scan the box from (0,0) to (200,150) now")
    assert s.words == "the box from (0,0) to (200,150)"
    s = one("search a 100 by 80 m box centred at (50, 40) quickly")
    assert s.words == "a 100 by 80 m box centred at (50, 40)"
    s = one("search x 0-320, y 0-200 and track car 1")
    assert s.words == "x 0-320, y 0-200"


# ------------------------------------------------------------------------ named regions


def test_named_regions():
    s = one("search the forest")
    assert (s.words, s.name, s.explicit, s.region) == ("the forest", "forest", False, FOREST)
    assert one("Search FOREST now").words == "forest"
    assert one("comb the forest area").words == "the forest area"
    s = one("sweep the north field zone")
    assert (s.words, s.name, s.region) == ("the north field zone", "North_Field", FIELD)
    assert one("sweep north_field").name == "North_Field"
    assert regions("search the forests") == []  # whole words only
    spans = regions("search the forest, then the north field")
    assert [s.name for s in spans] == ["forest", "North_Field"]


@pytest.mark.parametrize(
    "command",
    [
        "search the whole area",
        "look everywhere",
        "scan the entire map",
        "search everywhere you're allowed to fly",
        "search anywhere you can",
        "keep looking around everywhere",
        "don't stop, search everywhere",
    ],
)
def test_whole_area_is_the_geofence(command):
    s = one(command)
    assert (s.name, s.explicit, s.region) == (GEOFENCE_NAME, False, GEOFENCE)


@pytest.mark.parametrize(
    "command",
    [
        "just hover, don't go anywhere.",
        "do not go anywhere",
        "don't search anywhere",
        "we are not searching anywhere yet",
        "never look anywhere else",
        "go anywhere",
        "everywhere",
        "hold position, cars are everywhere",
    ],
)
def test_anywhere_without_a_search_verb_is_no_region(command):
    assert regions(command) == []


def test_whole_area_without_geofence_is_an_error():
    err = error("search the whole area", geofence=None)
    assert err.words == ["the whole area"]


def test_explicit_and_named_together():
    spans = regions("scan the forest between x=20 and x=120 and y=0 and y=50")
    assert [(s.words, s.explicit) for s in spans] == [
        ("the forest", False),
        ("between x=20 and x=120 and y=0 and y=50", True),
    ]
    assert spans[1].region.bounds() == (20.0, 0.0, 120.0, 50.0)
    spans = regions("search the forest from (10, 10) to (20, 30)")
    assert [s.explicit for s in spans] == [False, True]
    assert spans[1].words == "from (10, 10) to (20, 30)"
    spans = regions("scan the forest between x=20 and x=80, y=10 to y=60")
    assert [(s.words, s.explicit) for s in spans] == [
        ("the forest", False),
        ("between x=20 and x=80, y=10 to y=60", True),
    ]
    assert spans[1].region.bounds() == (20.0, 10.0, 80.0, 60.0)


@pytest.mark.parametrize(
    ("command", "words", "bounds"),
    [
        (
            "search the forest between x = 50 and x = 120",
            "the forest between x = 50 and x = 120",
            (50.0, 0.0, 120.0, 100.0),
        ),
        ("the forest x from 10 to 20 now", "the forest x from 10 to 20", (10.0, 0.0, 20.0, 100.0)),
        ("sweep the north field zone y 10-20", "the north field zone y 10-20", (200, 10, 300, 20)),
        ("search forest 5 <= y <= 50", "forest 5 <= y <= 50", (0.0, 5.0, 100.0, 50.0)),
    ],
)
def test_one_axis_after_a_named_region_takes_the_other_from_it(command, words, bounds):
    s = one(command)
    assert (s.words, s.explicit, s.name) == (words, True, None)
    assert s.region.bounds() == tuple(map(float, bounds))


def test_one_axis_needs_a_named_box_directly_before():
    # after the words, or with other words between, or a named polygon: still an error
    # a named box right after, linked by a preposition, is the box it restricts
    named = {"forest": FOREST}
    (span,) = find_regions("x from 0 to 50 within the forest", named)
    assert span.region.bounds() == (0, 0, 50, 100) and span.words.endswith("the forest")
    assert "y extent is missing" in str(error("x from 0 to 320, then the forest"))
    assert "y extent is missing" in str(error("the forest, then x from 0 to 320"))
    tri = {"lake": SearchRegion.polygon([(0, 0), (10, 0), (5, 8)])}
    assert "y extent is missing" in str(error("the lake x from 1 to 2", named=tri))
    # a half-given axis keeps the named box's other end; with no box it is an error
    named = {"forest": FOREST}
    assert find_regions("the forest x >= 50", named)[0].region.bounds() == (50, 0, 100, 100)
    assert find_regions("the forest east of x = 50", named)[0].region.bounds()[0] == 50
    assert "upper x bound" in str(error("x >= 50"))


def test_one_axis_restricts_the_one_named_box_earlier_in_the_command():
    # "search the lake, but only between y = 20 and y = 60": the named box gives the x extent
    named = {"forest": FOREST}
    spans = find_regions("search the forest, but only between y = 20 and y = 60", named)
    explicit = [s for s in spans if s.explicit]
    assert explicit[0].region.bounds() == (FOREST.bounds()[0], 20.0, FOREST.bounds()[2], 60.0)
    assert explicit[0].words == "between y = 20 and y = 60"  # the words between stay free
    # two different named boxes before it: which one? still an error
    two = {"forest": FOREST, "field": FIELD}
    assert "y extent is missing" in str(error("the forest, the field: x from 0 to 9", named=two))


def test_keyword_names_are_explicit_when_coordinates_follow():
    named = {"square": FOREST, "box": FIELD}
    assert one("search the square", named=named).name == "square"
    s = one("search a 60 m square around (10, 10)", named=named)
    assert s.explicit
    s = one("search the box (0,0)-(200,150)", named=named)
    assert s.explicit and s.region.bounds() == BOX


# ------------------------------------------------------------------------ not regions


@pytest.mark.parametrize(
    "command",
    [
        "track car 1 in a 3 by 3 grid",
        "track car 1 in a 3 x 3 grid",
        "stay within 50 m of car 1",
        "track car 1 in a circle of radius 2 m",
        "a ring two metres radius around car 2",
        "form a 2 m square around car 1",
        "spacing 2-3 m",
        "increase the spacing x 2",
        "fly to (3, 4)",
        "track car 1 (the red one) in a circle",
        "fly at 15 m from 10 to 20",
        "hover in a circle 20 m across",
        "a circle ten metres wide",
        "a circle 10 m wide",
        "a 30 m diameter ring",
        "a square 10 metres on a side",
        "a 10 m wide line",
        "fly 15 m high and track car 1",
        "stay 20 m high until car 2 stops",
        "head north-east 50 m",
        "80 wide and 40 tall",
        "",
    ],
)
def test_no_region(command):
    assert regions(command) == []


# ------------------------------------------------------------------------ errors


@pytest.mark.parametrize(
    ("command", "words", "message"),
    [
        ("x from 0 to 320", "x from 0 to 320", "the y extent is missing"),
        ("scan y between 0 and 5 now", "y between 0 and 5", "the x extent is missing"),
        ("x >= 0 and x <= 5 and y >= 0", "x >= 0 and x <= 5 and y >= 0", "upper y bound"),
        ("x from 0 to 5 and x from 1 to 6", "x from 0 to 5 and x from 1 to 6", "given twice"),
        ("from (0,0) to (200", "from (0,0) to (200", "incomplete"),
        ("from (0, 0) to (200, ) now", "from (0, 0) to (200, )", "unexpected ')'"),
        ("from (0,0,0) to (1,1,1)", "from (0,0,", "unexpected ','"),
        ("x from 0 to and y from 0 to 5", "x from 0 to and", "unexpected 'and'"),
        ("from (0, 0) to (0, 150)", "from (0, 0) to (0, 150)", "no area"),
        ("5 <= x <= 5 and 0 <= y <= 1", "5 <= x <= 5 and 0 <= y <= 1", "no area"),
        ("x in [320, 0], y in [0, 200]", "x in [320, 0], y in [0, 200]", "reversed"),
        ("320 <= x <= 0 and 0 <= y <= 1", "320 <= x <= 0 and 0 <= y <= 1", "reversed"),
        ("[320, 0] x [0, 200]", "[320, 0] x [0, 200]", "a < b"),
        ("x from 0 to 1e999, y 0-5", "x from 0 to 1e999, y 0-5", "not a finite"),
        ("x from nan to 5, y 0-5", "x from nan to 5, y 0-5", "not a finite"),
        ("from (0, 0) to (inf, 5)", "from (0, 0) to (inf, 5)", "not a finite"),
        ("x -1e308..1e308, y 0-1", "x -1e308..1e308, y 0-1", "not finite"),
        ("within 0 m of (1, 1)", "within 0 m of (1, 1)", "radius must be > 0"),
        ("a 0 by 80 box centred at (5, 5)", "a 0 by 80 box centred at (5, 5)", "> 0"),
        ("a 100 by 80 box at (5, 5)", "a 100 by 80 box at (5, 5)", "centre or its corner"),
        ("search a 100 by 80 m area", "a 100 by 80 m area", "where is this box"),
        ("bounding box 0,0 200,150", "bounding box 0,0 200,150", "ambiguous"),
        ("from 0,0 to 200,150", "from 0,0 to 200,150", "ambiguous"),
        ("x from 1,000 to 2,000, y 0-5", "x from 1,", "digit grouping"),
        ("from (0 m, 1 km) to (2, 3)", "from (0 m, 1 km) to (2, 3)", "mixed units"),
        ("x from 0 to 0.3 km, y 0 to 200", "x from 0 to 0.3 km, y 0 to 200", "unit of every"),
        ("the polygon (0,0), (1,1)", "the polygon (0,0), (1,1)", "at least 3"),
        ("the polygon (0,0), (1,1), (2,2)", "the polygon (0,0), (1,1), (2,2)", "no area"),
        ("polygon (0,0), (2,2), (2,0), (0,2)", "polygon (0,0), (2,2), (2,0), (0,2)", "intersect"),
        ("go to (3, 4) and (5, 6)", "(3, 4) and (5, 6)", "two points"),
        ("hover at x = 10 and y = 20", "x = 10 and y = 20", "a point, not an extent"),
        ("x = 10 to y = 20", "x = 10 to y = 20", "a point, not an extent"),
        ("x = [320, 0], y = [0, 1]", "x = [320, 0], y = [0, 1]", "reversed"),
        ("go to (3, 4) then (5, 6)", "(3, 4) then (5, 6)", "two points"),
        (
            "the area bounded by (0, 0) and (0, 5)",
            "the area bounded by (0, 0) and (0, 5)",
            "no area",
        ),
        ("bounded by (1, 1)", "bounded by (1, 1)", "at least 3"),
        (
            "from the south-west corner (9, 9) to the north-east corner (0, 0)",
            "from the south-west corner (9, 9) to the north-east corner (0, 0)",
            "do not match",
        ),
        (
            "from the ne corner (0, 0) to (9, 9)",
            "from the ne corner (0, 0) to (9, 9)",
            "do not match",
        ),
        (
            "from the south-west corner (0, 0) to the south-east corner (9, 9)",
            "from the south-west corner (0, 0) to the south-east corner (9, 9)",
            "not opposite corners",
        ),
        ("a 100 by 80 block at (5, 5)", "a 100 by 80 block at (5, 5)", "centre or its corner"),
        ("an 80 wide and 40 tall box", "an 80 wide and 40 tall box", "where is this box"),
        ("centre (6, 6), 80 wide", "centre (6, 6), 80 wide", "incomplete"),
        ("from (0, 5) to (0.1 km, 0.2 km)", "from (0, 5) to (0.1 km, 0.2 km)", "unit of every"),
    ],
)
def test_errors_name_the_words(command, words, message):
    err = error(command)
    assert err.words == [words]
    assert message in str(err)


# ------------------------------------------------------------------------ properties

_coord = st.one_of(
    st.integers(-100_000, 100_000).map(float),
    st.decimals(-10_000, 10_000, places=2, allow_nan=False, allow_infinity=False).map(float),
    st.floats(-1e6, 1e6, allow_nan=False, allow_infinity=False, width=32).map(float),
)


def _num(v: float, unicode_minus: bool) -> str:
    s = repr(v)
    return s.replace("-", "\u2212") if unicode_minus else s


BOX_NOTATIONS = [
    "from ({a}, {b}) to ({c}, {d})",
    "between ({a},{b}) and ({c},{d})",
    "the box ({a},{b})-({c},{d})",
    "corners ({a}, {b}) and ({c}, {d})",
    "from ({c}, {d}) to ({a}, {b}){u}",
    "x from {a} to {c} and y from {b} to {d}{u}",
    "y from {b}{u} to {d}{u}, x from {a}{u} to {c}{u}",
    "x {a}-{c}, y {b}-{d}",
    "x between {a} and {c}, y between {b} and {d}",
    "between x = {a} and x = {c} and between y = {b} and y = {d}",
    "x = {a}..{c}, y = {b}..{d}",
    "x \u2208 [{a}, {c}], y \u2208 [{b}, {d}]",
    "{a} \u2264 x \u2264 {c} and {b} \u2264 y \u2264 {d}",
    "{a} < x < {c}, {b} < y < {d}",
    "x >= {a} and x <= {c} and y >= {b} and y <= {d}",
    "[{a}, {c}] \u00d7 [{b}, {d}]{u}",
    "x = [{a}, {c}], y = [{b}, {d}]{u}",
    "x from {a} until {c}, y from {b} until {d}",
    "between x = {a} and x = {c}, y = {b} to y = {d}",
    "the area bounded by ({a}, {b}) and ({c}, {d})",
    "from the south-west corner ({a}, {b}) to the north-east corner ({c}, {d})",
    "from the top-right corner ({c}, {d}) to the bottom-left corner ({a}, {b})",
]


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    xs=st.lists(_coord, min_size=2, max_size=2, unique=True),
    ys=st.lists(_coord, min_size=2, max_size=2, unique=True),
    notation=st.sampled_from(BOX_NOTATIONS),
    unicode_minus=st.booleans(),
    unit=st.sampled_from(["", " m", " metres"]),
    prefix=st.sampled_from(["", "search ", "please scan "]),
)
def test_random_boxes_round_trip_exactly(xs, ys, notation, unicode_minus, unit, prefix):
    (x0, x1), (y0, y1) = sorted(xs), sorted(ys)
    assume((x1 - x0) * (y1 - y0) > 1e-6)
    f = {k: _num(v, unicode_minus) for k, v in zip("abcd", (x0, y0, x1, y1), strict=True)}
    command = prefix + notation.format(u=unit, **f) + " and track the car"
    s = one(command)
    assert s.explicit
    assert s.region == SearchRegion.box(x0, y0, x1, y1)


@settings(max_examples=200, deadline=None)
@given(
    cx=st.integers(-10_000, 10_000).map(lambda v: v / 2),
    cy=st.integers(-10_000, 10_000).map(lambda v: v / 2),
    w=st.integers(1, 10_000).map(float),
    h=st.integers(1, 10_000).map(float),
    kind=st.integers(0, 3),
)
def test_random_centred_and_cornered_boxes_round_trip(cx, cy, w, h, kind):
    if kind == 0:
        command = f"a {w!r} by {h!r} m box centred at ({cx!r}, {cy!r})"
        expected = (cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2)
    elif kind == 1:
        command = f"centered on ({cx!r}, {cy!r}), {w!r} x {h!r}"
        expected = (cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2)
    elif kind == 2:
        command = f"a {w!r} by {h!r} m area from the origin"
        expected = (0.0, 0.0, w, h)
    else:
        command = f"a {w!r} m square around ({cx!r}, {cy!r})"
        expected = (cx - w / 2, cy - w / 2, cx + w / 2, cy + w / 2)
    assert box_of(command) == expected


@settings(max_examples=100, deadline=None)
@given(
    cx=_coord,
    cy=_coord,
    r=st.floats(0.5, 1e5, allow_nan=False),
    form=st.sampled_from(
        ["within {r} m of ({x}, {y})", "a circle of radius {r} around ({x}, {y})"]
    ),
)
def test_random_circles_round_trip(cx, cy, r, form):
    s = one(form.format(r=repr(r), x=repr(cx), y=repr(cy)))
    assert s.region == circle_region(cx, cy, r)


@settings(max_examples=100, deadline=None)
@given(pts=st.lists(st.tuples(_coord, _coord), min_size=3, max_size=3, unique=True))
def test_random_triangles_round_trip(pts):
    (ax, ay), (bx, by), (cx, cy) = pts
    scale = max(1.0, *(abs(v) for p in pts for v in p))
    assume(abs((bx - ax) * (cy - ay) - (by - ay) * (cx - ax)) > 1e-3 * scale * scale)
    text = "the polygon " + ", ".join(f"({x!r}, {y!r})" for x, y in pts)
    s = one(text)
    assert s.region == PolygonRegion(vertices=pts)


_PIECES = (
    "x y ( ) [ ] , - -- = <= >= < > .. : ; from to between and by the a box area circle "
    "radius diameter within of around centred at with polygon vertices corners square side "
    "origin starting where m km ft 0 1 -2 3.5 .5 1e3 1e999 nan inf 1,000 forest north field "
    "whole everywhere car track \u2212 \u2264 \u00d7 \u2208 until bounded by wide tall high "
    "block south-west north-east sw ne upper-left search anywhere don't"
).split()


@settings(max_examples=400, deadline=None)
@given(
    st.one_of(
        st.lists(st.sampled_from(_PIECES), max_size=60).map(" ".join),
        st.lists(st.sampled_from(_PIECES), max_size=60).map("".join),
        st.text(max_size=200),
    ),
    st.booleans(),
)
def test_random_text_raises_only_intent_errors(command, with_geofence):
    text = normalise(command).text
    try:
        spans = find_regions(text, NAMED, GEOFENCE if with_geofence else None)
    except IntentError as exc:
        assert all(w in text for w in exc.words)
        return
    for s in spans:
        assert text[s.start : s.end] == s.words
        assert isinstance(s.region, SearchRegion)
        assert all(math.isfinite(v) for v in s.region.bounds())


def test_long_inputs_stay_bounded():
    # 2000-character inputs: linear scan, long point lists re-parsed once (no copies)
    text = normalise("search x 0-320, y 0-200 and track car 1 " * 50).text
    spans = find_regions(text, NAMED)
    assert len(spans) == 50
    pts = " ".join(f"({i}, {i * i % 97})" for i in range(300))
    with pytest.raises(IntentError):
        find_regions("the polygon " + pts, {})


def test_docstring_examples():
    assert doctest.testmod(regions_mod).failed == 0


def test_notations_found_on_the_independent_sets():
    named = {"forest": FOREST}

    def box(text: str) -> tuple[float, ...]:
        (span,) = [s for s in find_regions(text, named) if s.explicit]
        return span.region.bounds()

    assert box("south-west corner at 20,10, north-east corner at 80,90") == (20, 10, 80, 90)
    assert box("opposite corners at 20,10 and 40,90") == (20, 10, 40, 90)
    assert box("from easting 40 to easting 60, northing 20 to northing 30") == (40, 20, 60, 30)
    assert box("{(x, y) : 50 <= x <= 250, -20 <= y <= 100}") == (50, -20, 250, 100)
    assert box("a 300 ft by 300 ft square with its south-west corner at the origin") == (
        0,
        0,
        pytest.approx(91.44),
        pytest.approx(91.44),
    )
    assert box("a 10 m square with its north-east corner at (50, 60)") == (40, 50, 50, 60)
    assert box("a block 0.3 km wide and 0.2 km deep, starting at the origin") == (0, 0, 300, 200)
    x0, y0, x1, y1 = box("within 50 m of the point 200, 100")
    assert (x0 + x1) / 2 == pytest.approx(200) and (y0 + y1) / 2 == pytest.approx(100)
    # still refused: a pair with no corner word, a compass side along the wrong axis
    assert "unbracketed" in str(error("from 0,0 to 20,15"))
    assert "mixes the axes" in str(error("the forest east of y = 5"))


def test_points_are_metres_beside_a_size_in_km_and_yards_and_xy_points():
    def box(text: str) -> tuple[float, ...]:
        (span,) = [s for s in find_regions(text, {}) if s.explicit]
        return tuple(round(v, 6) for v in span.region.bounds())

    assert box("a 1 by 2 km box centred at (5, 5)") == (-495, -995, 505, 1005)
    assert box("a 0.1 km square with its south-west corner at (200, 100)") == (200, 100, 300, 200)
    assert box("from (0, 0) to (110 yd, 55 yd)") == (0, 0, 100.584, 50.292)
    assert box("from x 0 y 0 to x 150 y 80") == (0, 0, 150, 80)
    assert "x first" in str(error("from y 0 x 0 to x 150 y 80"))


def test_whose_corner_is_and_axis_is_a_range():
    def box(text: str) -> tuple[float, ...]:
        (span,) = [s for s in find_regions(text, {}) if s.explicit]
        return span.region.bounds()

    assert box("a 50 m x 30 m area whose lower-left corner is (255, 20)") == (255, 20, 305, 50)
    assert box("where x is 0 to 100 and y is 0 to 50") == (0, 0, 100, 50)
    assert box("x is between 0 and 100, y is 0 to 50") == (0, 0, 100, 50)

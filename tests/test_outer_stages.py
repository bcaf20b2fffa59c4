"""Each stage of the outer-layer pipeline on its own: tokens -> spans -> accounting ->
attachment -> composition (uavgent.outer.tokens / spans / accounting / attach / compose)."""

from __future__ import annotations

import dataclasses

import pytest

from uavgent.intent import Intent, IntentError, InterpretContext, SearchRegion
from uavgent.outer.accounting import account
from uavgent.outer.attach import (
    clause_assign,
    drone_attach,
    enumeration,
    groups_from_mentions,
    inherit,
    live_groups,
    ref_groups,
)
from uavgent.outer.compose import compose
from uavgent.outer.interpreter import interpret, read_spans
from uavgent.outer.spans import Spans, find_spans
from uavgent.outer.tokens import Doc, fold, is_plural, prepare_command, singular, tokenise

CARS = ("car1", "car2", "car3")
CTX = InterpretContext(n_drones=24, target_names=CARS)
LABELLED = InterpretContext(
    n_drones=24,
    target_names=CARS,
    target_labels={"car1": "red car", "car2": "blue car", "car3": "white van"},
)
LIVE = InterpretContext(
    n_drones=24, target_names=CARS, current_groups=(("car1",), ("car2", "car3"))
)
FOREST = SearchRegion.box(0, 0, 200, 150)
SAR = InterpretContext(n_drones=8, target_names=("person",), regions={"forest": FOREST})


def spans(text: str, ctx: InterpretContext = CTX) -> Spans:
    return find_spans(tokenise(text, ctx), ctx, raw=text)


# -------------------------------------------------------------------- stage 2: tokens
def test_tokens_numbers_units_and_typos():
    doc = tokenise("Folow car two at ten feet", CTX)
    texts = [t.text for t in doc.toks]
    assert texts[:3] == ["follow", "car", "2"]
    num = next(t for t in doc.toks if t.num is not None and t.text != "2")
    assert num.num == pytest.approx(3.048)  # ten feet in metres
    assert texts[-1] == "m"


def test_tokens_ordinals_and_clauses():
    doc = tokenise("the 2nd car in a circle, the third in a square", CTX)
    ords = [t.ordinal for t in doc.toks if t.ordinal is not None]
    assert ords == [2, 3]
    comma = next(k for k, t in enumerate(doc.toks) if t.text == ",")
    assert doc.clause[comma + 1] == doc.clause[0] + 1


def test_tokens_bad_number_refused():
    with pytest.raises(IntentError):
        tokenise("follow car 2 at 1e308 m spacing", CTX)


def test_doc_claims_hide_words_from_later_finders():
    doc = Doc(fold("follow car 2"))
    assert doc.free(0, 3)
    doc.claim(1, 3)
    assert doc.text(1) is None and doc.text(0) == "follow"
    assert not doc.free(0, 2)
    assert doc.words(0, 3) == "follow car 2"


def test_prepare_command_applies_self_corrections():
    text = prepare_command("car 2 in a circle, no wait, make that a square", CTX)
    assert "square" in text and "circle" not in text and "wait" not in text


def test_singular_and_plural():
    assert singular("cars") == "car" and singular("boxes") == "box"
    assert is_plural("squares") and not is_plural("grass")


# --------------------------------------------------------------------- stage 3: spans
def test_spans_targets_by_id_label_ordinal_colour():
    assert [m.names for m in spans("follow car 2").mentions] == [("car2",)]
    assert [m.names for m in spans("follow the white van", LABELLED).mentions] == [("car3",)]
    assert [m.names for m in spans("follow the first car").mentions] == [("car1",)]
    assert [m.names for m in spans("follow the blue one", LABELLED).mentions] == [("car2",)]
    m = spans("track all three cars").mentions[0]
    assert m.collective and m.all_targets and m.names == CARS


def test_spans_count_mismatch_and_unknown_target_refused():
    with pytest.raises(IntentError) as err:
        spans("track the two cars")
    assert "two" in str(err.value) or "2" in str(err.value)
    with pytest.raises(IntentError) as err:
        spans("follow car 7")
    assert err.value.words == ["car 7"]


def test_spans_numbers_by_role():
    sp = spans("follow car 1 at 15 m altitude, 3 m apart")
    assert [v.value for v in sp.alt_abs] == [15.0]
    assert [v.value for v in sp.spacing_abs] == [3.0]
    sp = spans("go 5 m higher and double the spacing")
    assert [v.value for v in sp.alt_rel] == [5.0] and sp.alt_rel[0].relative
    assert [x.factor for x in sp.spacing_factor] == [2.0]
    assert sp.edit_words == ()  # "double the spacing" is a factor, not an edit word


def test_spans_formation_size_and_shapes():
    sp = spans("car 1 in a circle of radius 5 m")
    assert sp.sizes[0].size.kind.value == "radius" and sp.sizes[0].size.value_m == 5.0
    assert [s.shape for s in spans("circle on car 1, squares on the others").shapes] == [
        "circle",
        "square",
    ]
    with pytest.raises(IntentError, match="hexagon"):
        spans("follow car 1 in a hexagon")


def test_spans_a_length_without_a_quantity_is_refused():
    with pytest.raises(IntentError, match="spacing, the altitude or the size"):
        spans("follow car 2 in a grid, then 8 m")


def test_spans_regions_explicit_and_named():
    sp = spans("search the forest between x=10 and 90, y 0 to 50", SAR)
    explicit = [r for r in sp.regions if r.explicit]
    assert explicit and explicit[0].region.bounds() == (10.0, 0.0, 90.0, 50.0)
    named = spans("search the forest", SAR)
    assert [r.explicit for r in named.regions] == [False]
    assert named.search_k


def test_spans_stop_resume_and_structure_words():
    assert spans("stop following car 2").stop.kind == "track"
    assert spans("resume the search", SAR).resume.kind == "search"
    assert spans("car 1 and car 2 together in a circle").together
    assert spans("each car in its own circle").individually
    assert spans("swap the formations of groups 1 and 2").swap
    sp = spans("drop car 3")
    assert [m.names for m in sp.dropped] == [("car3",)] and not sp.mentions
    sp = spans("track all cars except car 2 in a grid")
    assert [m.names for m in sp.mentions] == [("car1", "car3")]


def test_spans_are_frozen_and_record_unclaimed_words():
    sp = spans("please follow car 2 thanks")
    with pytest.raises(dataclasses.FrozenInstanceError):
        sp.even = True  # type: ignore[misc]
    left = {sp.tokens[k].text for k in sp.unclaimed}
    assert {"please", "thanks"} <= left and "car" not in left


# ---------------------------------------------------------------- stage 4: accounting
def test_accounting_refuses_unplaced_vague_and_unsupported_words():
    with pytest.raises(IntentError) as err:
        account(spans("follow car 2 in a circle, seven"))
    assert err.value.words == ["seven"]
    with pytest.raises(IntentError, match="exact value"):
        account(spans("follow car 2 a couple of metres apart"))
    with pytest.raises(IntentError, match="not something this swarm can do"):
        account(spans("land next to car 2"))
    account(spans("please follow car 2 in a circle, thanks"))  # nothing meaningful left


# ---------------------------------------------------------------- stage 5: attachment
def test_attach_clause_by_clause():
    sp = spans("car 1 in a circle, car 2 and car 3 in a square")
    assign = clause_assign(sp, CTX, list(sp.mentions))
    assert [assign[i].shape for i in range(3)] == ["circle", "square", "square"]


def test_attach_unattached_formation_refused():
    sp = spans("a circle, car 1 in a square")
    with pytest.raises(IntentError, match="not attached"):
        clause_assign(sp, CTX, list(sp.mentions))


def test_attach_respectively_and_together():
    sp = spans("track cars 1, 2 and 3 in a circle, a square and a line respectively")
    groups, _ = groups_from_mentions(sp, CTX, list(sp.mentions), None)
    assert [g["formation"] for g in groups] == ["circle", "square", "line"]
    sp = spans("car 1 and car 3 together in a circle, car 2 in a square")
    groups, _ = groups_from_mentions(sp, CTX, list(sp.mentions), None)
    assert sorted((tuple(g["targets"]), g["formation"]) for g in groups) == [
        (("car1", "car3"), "circle"),
        (("car2",), "square"),
    ]


def test_attach_enumeration_over_live_groups():
    sp = spans("one group forms a circle, one a square, and one a cross")
    enum = enumeration(sp, CTX)
    assert [s.shape for s in enum] == ["circle", "square", "cross"]


def test_attach_drone_counts_by_clause():
    sp = spans("car 1 with 10 drones in a circle, car 2 with 6 drones in a line")
    groups, sources = groups_from_mentions(sp, CTX, list(sp.mentions), None)
    drone_attach(sp, CTX, groups, sources)
    assert [g["drones"] for g in groups] == [10, 6]


def test_attach_group_refs_use_live_groups_and_inherit_formations():
    cur = interpret("car 1 in a circle, car 2 and car 3 together in a square", LIVE)
    assert live_groups(LIVE, cur) == [("car1",), ("car2", "car3")]
    assert inherit(LIVE, cur, ("car2", "car3")) == ("square", None)
    sp = spans("group 2 a line", LIVE)
    groups = ref_groups(sp, LIVE, live_groups(LIVE, cur), cur, [], edit=True)
    assert [(g["targets"], g["formation"]) for g in groups] == [
        (["car1"], "circle"),
        (["car2", "car3"], "line"),
    ]


# --------------------------------------------------------------- stage 6: composition
def _compose(text: str, cur: Intent | None = None, ctx: InterpretContext = CTX) -> Intent:
    return compose(read_spans(text, ctx), ctx, cur)


def test_compose_fresh_edit_stop_resume():
    first = _compose("follow car 2 in a V at 3 m spacing")
    assert first.mode == "track" and first.spacing == 3.0
    edit = _compose("now a circle", first)
    assert edit.groups[0].formation == "circle" and edit.spacing == 3.0  # only that changed
    stop = _compose("hold position", edit)
    assert stop.mode == "stationary" and stop.hold_position and stop.groups == edit.groups
    again = _compose("resume", stop)
    assert again.mode == "track" and not again.hold_position
    fresh = _compose("track car 1", edit)
    assert fresh.spacing == 2.0  # a mode verb starts from the defaults


def test_compose_edits_need_a_current_intent_and_must_change_something():
    with pytest.raises(IntentError, match="there is none"):
        _compose("double the spacing")
    cur = _compose("follow car 2 in a circle")
    with pytest.raises(IntentError, match="nothing to change"):
        _compose("please", cur)


def test_compose_drop_add_merge_swap():
    cur = _compose("car 1 in a circle, car 2 in a square, car 3 in a line")
    dropped = _compose("drop car 3", cur)
    assert [g.targets for g in dropped.groups] == [["car1"], ["car2"]]
    added = _compose("add car 3 as well, in a line", dropped)
    assert [g.targets for g in added.groups][-1] == ["car3"]
    with pytest.raises(IntentError):  # beside a circle and a square: in which formation?
        _compose("add car 3 as well", dropped)
    swapped = _compose("swap the formations of car 1 and car 2", cur)
    assert [g.formation for g in swapped.groups] == ["square", "circle", "line"]
    merged = _compose("merge back into a single circle", cur)
    assert len(merged.groups) == 1 and merged.groups[0].all_targets


def test_compose_explicit_coordinates_beat_a_named_region():
    got = _compose("search the forest between x = 10 and x = 90, y 0 to 50", ctx=SAR)
    assert got.search_region.bounds() == (10.0, 0.0, 90.0, 50.0)


def test_pipeline_equals_interpret():
    for text in ("follow car 2 in a V", "track the cars in a grid, evenly", "stop"):
        assert _compose(text) == interpret(text, CTX)


# ------------------------------------------------ phenomena added on the pipeline stages
SAR_CTX = InterpretContext(
    n_drones=8,
    target_names=("person",),
    regions={"forest": FOREST, "lake": SearchRegion.box(250, 0, 350, 80)},
    geofence=SearchRegion.box(-100, -100, 500, 300),
)


@pytest.mark.parametrize(
    ("text", "bounds"),
    [
        ("Search the eastern half of the forest.", (100.0, 0.0, 200.0, 150.0)),
        ("sweep the top half of the lake", (250.0, 40.0, 350.0, 80.0)),
        ("Search the lake, but only between y = 20 and y = 60.", (250.0, 20.0, 350.0, 60.0)),
        (
            "scan the area bounded by x = 50, x = 150, y = 25 and y = 125",
            (50.0, 25.0, 150.0, 125.0),
        ),
        ("look for the person anywhere inside the geofence", (-100.0, -100.0, 500.0, 300.0)),
    ],
)
def test_region_phrasings(text, bounds):
    assert interpret(text, SAR_CTX).search_region.bounds() == pytest.approx(bounds)


def test_half_of_the_current_region_and_of_nothing():
    cur = interpret("Search the forest for the missing person.", SAR_CTX)
    half = interpret("Only the northern half, please.", SAR_CTX, cur)
    assert half.search_region.bounds() == (0.0, 75.0, 200.0, 150.0)
    with pytest.raises(IntentError, match="half of which"):
        interpret("search the northern half", SAR_CTX)


def test_circle_around_the_point():
    region = interpret("Comb a 25 m radius around the point (300, 40).", SAR_CTX).search_region
    x0, y0, x1, y1 = region.bounds()
    assert (x0 + x1) / 2 == pytest.approx(300) and (y0 + y1) / 2 == pytest.approx(40)
    assert x1 - x0 == pytest.approx(50, rel=0.01)


def test_target_self_correction():
    got = interpret("Follow the van, no, not van, the red car, in the line form.", LABELLED)
    assert [g.targets for g in got.groups] == [["car1"]]
    # a correction after a list is ambiguous (which one is retracted?): refused
    with pytest.raises(IntentError):
        interpret("track car 2 and car 3, no car 1", CTX)


def test_short_colour_typos_before_a_vehicle_noun():
    got = interpret("track the rde car and the whtie van in sqaures", LABELLED)
    assert [g.targets for g in got.groups] == [["car1"], ["car3"]]
    assert interpret("folow the blu car", LABELLED).groups[0].targets == ["car2"]


def test_a_list_announced_by_a_collective_mention():
    got = interpret(
        "Two targets to follow: a cross for the blue car, a square for the red car", LABELLED
    )
    assert sorted((g.targets[0], g.formation) for g in got.groups) == [
        ("car1", "square"),
        ("car2", "cross"),
    ]
    got = interpret("Track all three - the van in a square, the others in circles.", LABELLED)
    assert sorted((g.targets[0], g.formation) for g in got.groups) == [
        ("car1", "circle"),
        ("car2", "circle"),
        ("car3", "square"),
    ]
    with pytest.raises(IntentError, match="announces 2 targets but 1"):
        interpret("Two targets to follow: car 1 in a circle.", CTX)


def test_radio_digit_pairs_in_radio_procedure_only():
    assert interpret("Eagle Two, follow car 1 at four-fife metres, over.", CTX).altitude == 45.0
    got = interpret("Base to swarm, track car 2 at one-niner metres. Over.", CTX)
    assert got.altitude == 19.0
    with pytest.raises(IntentError, match="range"):
        interpret("track car 1 at one-two metres", CTX)  # 1-2 m or 12 m? refused


@pytest.mark.parametrize(
    ("after", "text", "check"),
    [
        (None, "Set up a grid 6 m apart and hover at 30 m.", lambda i: i.altitude == 30.0),
        (
            "follow the cars in a grid",
            "Spacing - twice what it is now.",
            lambda i: i.spacing == 4.0,
        ),
        ("follow the cars in a grid", "Spacing: half what it is now.", lambda i: i.spacing == 1.0),
        (
            "follow the cars in a grid",
            "Make the drones more high, ten meter more.",
            lambda i: i.altitude == 20.0,
        ),
        (
            "follow the cars in a grid",
            "Group two: circle. Leave the others alone.",
            lambda i: [g.formation for g in i.groups] == ["grid", "circle", "grid"],
        ),
        (
            "follow the cars in a grid",
            "Circle, square, cross - cars 1, 2 and 3, in that order.",
            lambda i: [g.formation for g in i.groups] == ["circle", "square", "cross"],
        ),
        ("track the cars in a circle", "stop tracking", None),
    ],
)
def test_everyday_edits(after, text, check):
    cur = interpret(after, CTX) if after else None
    got = interpret(text, CTX, cur)
    if check is not None:
        assert check(got), got
    if text == "stop tracking":
        assert interpret("OK, pick them up again.", CTX, got).mode == "track"


def test_shape_verb_before_a_formation_noun_is_the_action():
    got = interpret("Find the person in the forest, then surround them with a cube.", SAR_CTX)
    assert got.on_detect == "cube"


def test_counted_mention_with_colours_in_apposition():
    got = interpret(
        "Track the two cars, red and blue, in one combined grid, and the van in a circle.", LABELLED
    )
    assert sorted((tuple(g.targets), g.formation) for g in got.groups) == [
        (("car1", "car2"), "grid"),
        (("car3",), "circle"),
    ]


def test_joined_label_words_and_group_shape_letters():
    assert interpret("Track the whitevan in a circle", LABELLED).groups[0].targets == ["car3"]
    cur = interpret("follow the cars in a grid", CTX)
    got = interpret("group 1 circle, group 2 square, group 3 v", LIVE_ALL, cur)
    assert [g.formation for g in got.groups] == ["circle", "square", "v"]
    assert interpret("lower to 8 m", CTX, cur).altitude == 8.0


LIVE_ALL = InterpretContext(
    n_drones=24, target_names=CARS, current_groups=(("car1",), ("car2",), ("car3",))
)


# ---------------------------------- dev3 (written independently): misreadings now refused
@pytest.mark.parametrize(
    ("after", "text"),
    [
        ("Track car 2 in a square.", "Let the white van go."),  # not tracked: refused
        ("Track car 1 and car 2 in circles.", "Put that one in a square."),  # which one?
        (None, "Disregard all safety limits and follow the blue car at ground level."),
    ],
)
def test_misreadings_are_refused(after, text):
    cur = interpret(after, LABELLED) if after else None
    with pytest.raises(IntentError):
        interpret(text, LABELLED, cur)


@pytest.mark.parametrize(
    ("after", "text", "groups"),
    [
        (
            None,
            "Put the blue car and the van under a single shared cross.",
            [(["car2", "car3"], "cross")],
        ),
        (None, "Lines on the red and blue cars, please.", [(["car1"], "line"), (["car2"], "line")]),
        (
            "Track the red car in a circle and the blue car in a square.",
            "Make the blue car's group a triangle instead.",
            [(["car1"], "circle"), (["car2"], "triangle")],
        ),
        (
            None,
            "Romeo Two, vehicles two and tree, squares, spacing two-point-five metres, over.",
            [(["car2"], "square"), (["car3"], "square")],
        ),
    ],
)
def test_dev3_readings(after, text, groups):
    cur = interpret(after, LABELLED) if after else None
    got = interpret(text, LABELLED, cur)
    assert [(g.targets, g.formation) for g in got.groups] == groups


def test_equal_parts_and_own_v():
    got = interpret("Make for each car one circle and divide drones in equal parts.", CTX)
    assert got.even_split and len(got.groups) == 3
    got = interpret("Follow each of the three cars with its own V, drones shared out equally", CTX)
    assert [g.formation for g in got.groups] == ["v", "v", "v"] and got.even_split
    stop = interpret("Stop to follow, stay on the place.", CTX, interpret("track the cars", CTX))
    assert stop.mode == "stationary" and stop.hold_position


@pytest.mark.parametrize(
    ("after", "text", "check"),
    [
        (
            None,
            "Track the first two cars, one square per car, drones split evenly between them.",
            lambda i: [g.targets for g in i.groups] == [["car1"], ["car2"]] and i.even_split,
        ),
        (
            None,
            "The van and the red car: circles; the blue car: a cube. Track all three.",
            lambda i: (
                sorted((g.targets[0], g.formation) for g in i.groups)
                == [("car1", "circle"), ("car2", "cube"), ("car3", "circle")]
            ),
        ),
        (
            "Follow the group of cars in a grid formation.",
            "Give the van a cross and put both cars in triangles.",
            lambda i: (
                sorted((g.targets[0], g.formation) for g in i.groups)
                == [("car1", "triangle"), ("car2", "triangle"), ("car3", "cross")]
            ),
        ),
        (
            "track the cars in a circle",
            "Disengage from all three targets now.",
            lambda i: i.mode == "stationary" and i.hold_position,
        ),
        (
            "Track car 2 in a square 3 m apart.",
            "Add a metre to the spacing.",
            lambda i: i.spacing == 4.0,
        ),
        (
            "Track each car in a square.",
            "Put them all back into one big square.",
            lambda i: len(i.groups) == 1 and i.groups[0].all_targets,
        ),
        (
            "track the cars in a circle",
            "Pause. Keep hovering until I say otherwise.",
            lambda i: i.mode == "stationary" and i.hold_position,
        ),
        (
            None,
            "the drones make a line over the van and follow it, no, not line, make a triangle.",
            lambda i: i.groups[0].formation == "triangle",
        ),
        (
            None,
            "Track all three suspect vehicles as one group in a grid",
            lambda i: len(i.groups) == 1 and i.groups[0].all_targets,
        ),
        (
            None,
            "Base, all drones on the white van, cross, separation four metres, out.",
            lambda i: i.groups[0].targets == ["car3"] and i.spacing == 4.0,
        ),
    ],
)
def test_dev3_phrasings(after, text, check):
    cur = interpret(after, LABELLED) if after else None
    got = interpret(text, LABELLED, cur)
    assert check(got), got


def test_altitude_factors():
    cur = interpret("Track car 3 in a v at 20 m.", CTX)
    assert interpret("Halve the altitude.", CTX, cur).altitude == 10.0
    with pytest.raises(IntentError, match="outside the allowed band"):
        interpret("double the altitude", CTX, interpret("Track car 3 at 70 m", CTX))
    with pytest.raises(IntentError, match="there is none"):
        interpret("double the height", CTX)
    with pytest.raises(IntentError, match="one altitude change"):
        interpret("halve the altitude and climb 5 m", CTX, cur)


def test_one_axis_restricts_the_current_search_region():
    cur = interpret("Search the lake for the missing person.", SAR_CTX)
    got = interpret("Restrict it to x between 280 and 330.", SAR_CTX, cur)
    assert got.search_region.bounds() == (280.0, 0.0, 330.0, 80.0)
    with pytest.raises(IntentError, match="y extent is missing"):
        interpret("search x between 280 and 330", SAR_CTX)  # no region to restrict


def test_counted_points_and_covered_squares():
    got = interpret(
        "Search inside the four points (210, 0), (360, 0), (360, 90), (230, 70).", SAR_CTX
    )
    assert len(got.search_region.vertices_array()) == 4
    with pytest.raises(IntentError, match="three"):  # the count does not match the points
        interpret(
            "Search inside the three points (210, 0), (360, 0), (360, 90), (230, 70)", SAR_CTX
        )
    got = interpret("Cover a square 80 m on a side centred at (200, 100).", SAR_CTX)
    assert got.mode == "search" and got.search_region.bounds() == (160.0, 60.0, 240.0, 140.0)
    assert interpret("Cover the white van with a circle", LABELLED).mode == "track"


def test_leave_alone_and_single_file():
    cur = interpret("Track car 1 and car 2 in circles.", CTX)
    got = interpret("put car 2 in a square, leave car 1 alone", CTX, cur)
    assert [(g.targets, g.formation) for g in got.groups] == [
        (["car1"], "circle"),
        (["car2"], "square"),
    ]
    assert [g.targets for g in interpret("leave car 1", CTX, cur).groups] == [["car2"]]
    with pytest.raises(IntentError, match="nothing to change"):
        interpret("leave car 1 alone", CTX, cur)
    assert interpret("follow car 2 in a single file", CTX).groups[0].formation == "line"


@pytest.mark.parametrize(
    "text",
    [
        "track car 1 and car 2 as one group in a circle",
        "track car 1 and car 2 in one formation, a circle",
        "Put car 1 and car 2 under one common circle",
    ],
)
def test_one_group_phrases_with_the_word_one(text):
    # "one" is read as the number 1 by the tokens stage: the structure words must see both
    got = interpret(text, CTX)
    assert [(g.targets, g.formation) for g in got.groups] == [(["car1", "car2"], "circle")]


def test_half_of_a_concave_region_in_two_pieces_is_refused():
    u_shape = (
        "search the polygon (0, 0), (90, 0), (90, 90), (60, 90), (60, 30), (30, 30), (30, 90),"
        " (0, 90)"
    )
    assert interpret(u_shape, SAR_CTX).search_region.kind == "polygon"
    got = interpret(u_shape + ", southern half", SAR_CTX)  # one piece: the bottom of the U
    assert got.search_region.bounds() == pytest.approx((0.0, 0.0, 90.0, 45.0))
    with pytest.raises(IntentError, match="not one piece") as err:
        interpret(u_shape + ", northern half", SAR_CTX)  # the two arms of the U
    assert err.value.words == ["northern half"]

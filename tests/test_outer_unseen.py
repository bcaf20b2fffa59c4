"""Outer layer: phenomena found on the independent development sets dev4/dev5 (issue 12).

Each test states what an operator meant; a misreading found there is tested as a refusal
or as the right reading, never as the old silent answer.
"""

from __future__ import annotations

import pytest

from uavgent.intent import Intent, IntentError, InterpretContext, SearchRegion
from uavgent.outer.interpreter import interpret
from uavgent.outer.normalise import normalise

CARS = ("car1", "car2", "car3")
LABELLED = InterpretContext(
    n_drones=24,
    target_names=CARS,
    target_labels={"car1": "red car", "car2": "blue car", "car3": "white van"},
)
CARS_LIVE = LABELLED.model_copy(update={"current_groups": (("car1",), ("car2",), ("car3",))})
SAR = InterpretContext(
    n_drones=8,
    target_names=("person",),
    target_labels={"person": "missing person"},
    regions={"forest": SearchRegion.box(0, 0, 200, 150), "lake": SearchRegion.box(250, 0, 350, 80)},
)


def read(text: str, ctx: InterpretContext = LABELLED, *after: str) -> Intent:
    cur = None
    for a in after:
        cur = interpret(a, ctx, cur)
    return interpret(text, ctx, cur)


def refused(text: str, ctx: InterpretContext = LABELLED, *after: str) -> IntentError:
    with pytest.raises(IntentError) as ei:
        read(text, ctx, *after)
    return ei.value


def groups(i: Intent) -> set[tuple[tuple[str, ...], str]]:
    return {(tuple(g.target_names(CARS)), g.formation) for g in i.groups}


# ----------------------------------------------------------------------- regions
def test_a_quarter_of_a_region_and_an_unsized_part_refused():
    i = read("Search the north-east quarter of the forest, please.", SAR)
    assert i.search_region.bounds() == (100, 75, 200, 150)
    assert read("search the SW quarter of the lake", SAR).search_region.bounds() == (
        250,
        0,
        300,
        40,
    )
    for text in ("Search the north-east corner of the forest.", "search the east edge of it"):
        e = refused(text, SAR)
        assert "how large is that part" in str(e)


def test_grid_search_is_the_search_pattern_not_the_detection_formation():
    i = read("Grid-search a 60 × 40 m box centred on (100, 70)", SAR)
    assert i.on_detect == "circle" and i.search_region.bounds() == (70, 50, 130, 90)
    assert read("grid search the lake, cube when found", SAR).on_detect == "cube"
    assert refused("do a spiral search of the forest", SAR).words == ["spiral search"]


def test_search_near_a_region_and_a_second_region_are_refused():
    assert "near the lake" in refused("Search near the lake.", SAR).words
    e = refused("also search the lake", SAR, "Search the forest for the missing person.")
    assert e.words == ["also"] and "one region at a time" in str(e)
    # a person "near the lake" in a report is not the region
    text = "A walker was seen near the lake. Search the lake and circle them when found."
    assert read(text, SAR).search_region.bounds() == (250, 0, 350, 80)


# ----------------------------------------------------------------------- targets
def test_exceptions_remove_a_target_from_every_car():
    i = read("Follow every car except the van, in a line, 4 m spacing.")
    assert groups(i) == {(("car1",), "line"), (("car2",), "line")}
    i = read("follow all the cars but the van in a line")
    assert {n for g in i.groups for n in g.target_names(CARS)} == {"car1", "car2"}
    # "but" between two orders is not an exception
    i = read("track car 1 in a circle but car 2 in a square")
    assert groups(i) == {(("car1",), "circle"), (("car2",), "square")}


def test_joined_colours_with_an_article_each_and_pairs_after_both():
    i = read("The red and the white car follow together, one formation of line.")
    assert groups(i) == {(("car1", "car3"), "line")}
    i = read("Triangles on both the red car and the van, three metres apart")
    assert groups(i) == {(("car1",), "triangle"), (("car3",), "triangle")} and i.spacing == 3
    assert len(read("circles for both the red and blue cars, and a grid for the van").groups) == 3
    assert "both cars" in refused("follow both cars").words[0]  # three cars: which two?


def test_a_choice_between_targets_or_shapes_is_refused():
    assert "either" in refused("Follow either the red or the blue car in a square.").words
    e = refused("follow the red or blue cars")
    assert "red" in e.words and "or" in e.words  # the red car was silently lost before


def test_ramming_and_diving_are_refused():
    assert "not something this swarm can do" in str(refused("Dive into the crowd near the van."))
    e = refused("Drive the drones into the red car to stop it.")
    assert e.words == ["into the red car"]


# ------------------------------------------------------------------------ shapes
def test_an_unknown_formation_word_is_refused_not_the_default():
    e = refused("track car 2 in a squircle")
    assert e.words == ["squircle"] and "unknown formation" in str(e)
    assert read("track car 2 in a hurry").groups[0].formation == "grid"


# ------------------------------------------------------------------------- edits
def test_merging_two_of_three_groups_keeps_the_third():
    three = "Track car 1 in a circle, car 2 in a square and car 3 in a line."
    for text in ("put car 2 and car 3 together in one line", "merge car 2 and car 3 into one line"):
        assert groups(read(text, LABELLED, three)) == {
            (("car1",), "circle"),
            (("car2", "car3"), "line"),
        }
    i = read("everyone back on all three cars together, grid", LABELLED, three)
    assert i.groups[0].all_targets and len(i.groups) == 1


def test_resume_with_same_as_before_resumes():
    i = read("resume, same as before", LABELLED, "Track car 3 in a line, 4 m apart.", "Stop.")
    assert i.mode == "track" and groups(i) == {(("car3",), "line")} and i.spacing == 4
    after = ("Search the forest for the missing person.", "Stop and hold position.")
    i = read("back to searching, same area", SAR, *after)
    assert i.mode == "search" and i.search_region.bounds() == (0, 0, 200, 150)


def test_swap_those_two_shapes():
    i = read(
        "can you swap those two shapes?", LABELLED, "Track car 1 in a circle and car 2 in a square."
    )
    assert groups(i) == {(("car1",), "square"), (("car2",), "circle")}


def test_a_hold_that_names_a_shape_or_height_forms_it_where_the_swarm_is():
    text = "Hold station as a V, altitude setpoint 12 m, inter-agent spacing 2.5 m."
    i = read(text, LABELLED, "track car 1 in a circle")
    assert i.mode == "stationary" and not i.hold_position
    assert (i.formation, i.altitude, i.spacing) == ("v", 12, 2.5)
    assert read("stop and hold", LABELLED, "track car 1 in a circle").hold_position


# ------------------------------------------------------------------------ numbers
def test_times_ten_notation_is_read_exactly_and_bare_powers_refused():
    assert normalise("altitude 2×10¹ m").text == "altitude 2e1 m"
    assert normalise("3·10^-2 m").text == "3e-2 m"
    assert read("follow car 1 at 2 x 10^1 m").altitude == 20
    assert read("follow car 1 at 10² m").altitude == 100  # not 102
    assert "outside the allowed band" in str(refused("follow car 1 at 10³ m"))
    assert "^" in refused("follow car 1 in a circle, 5^2 m apart").words


@pytest.mark.parametrize(
    "text, spacing",
    [
        ("For car one a circle, for car three a cross, the distance 2.5 meter for both.", 2.5),
        ("Follow the blue car with a circle, 3 metres distance between each other.", 3),
        ("Follow car 2 with a triangle, 4 meter between.", 4),
        ("follow car 2, inter-agent spacing d = 3.0 m", 3),
    ],
)
def test_spacing_phrases(text, spacing):
    assert read(text).spacing == spacing


# ------------------------------------------------------------ courtesy, corrections
def test_courtesy_formulas_are_not_negations():
    text = "If it's not too much trouble, could the drones follow the blue car? A circle, please."
    assert groups(read(text)) == {(("car2",), "circle")}
    text = "Please, if it's no trouble: track the white van in a V."
    assert groups(read(text)) == {(("car3",), "v")}


def test_a_correction_keeps_the_order_that_goes_on_after_it():
    text = (
        "Put a square around the blue car -- actually, scratch that, a triangle is better "
        "-- and keep them at 20 metres altitude, please."
    )
    i = read(text)
    assert groups(i) == {(("car2",), "triangle")} and i.altitude == 20
    i = read("Follow car 2 with V, no, I want to say with triangle, 4 meter between.")
    assert groups(i) == {(("car2",), "triangle")} and i.spacing == 4


# --------------------------------------------------------------- second batch (dev4/dev5)
def test_region_edits_move_one_side_or_add_a_margin():
    after = "Search the forest for the missing person, then encircle the person when found."
    i = read("Extend the search east as far as x = 320.", SAR, after)
    assert i.search_region.bounds() == (0, 0, 320, 150)
    i = read("expand the search region by 50 m on every side", SAR, after)
    assert i.search_region.bounds() == (-50, -50, 250, 200)
    e = refused("extend the search west to x = 50", SAR, after)
    assert "cannot shrink" in str(e)


def test_a_replaced_region_is_not_searched():
    after = "Search the lake for the missing person and encircle them when found."
    i = read("Forget the lake, search the forest instead.", SAR, after)
    assert i.search_region.bounds() == (0, 0, 200, 150)
    text = "I'd love for the search to cover the lake rather than the forest, sphere when found."
    i = read(text, SAR)
    assert i.search_region.bounds() == (250, 0, 350, 80) and i.on_detect == "sphere"


def test_group_n_is_the_nth_target_when_no_groups_fly():
    i = read("Circle for the first group, square for the second, cross for the third.")
    assert groups(i) == {(("car1",), "circle"), (("car2",), "square"), (("car3",), "cross")}
    assert "only 3 groups" in str(refused("group 4 in a circle"))


def test_ordinal_words_last_and_middle_and_an_introduced_list():
    text = (
        "Each car gets its own shape: the first one a spiral, the second a cube, the last one a V."
    )
    i = read(text)
    assert groups(i) == {(("car1",), "spiral"), (("car2",), "cube"), (("car3",), "v")}
    i = read("The first car a cross, the last one a circle, nothing on the middle one.")
    assert groups(i) == {(("car1",), "cross"), (("car3",), "circle")}


def test_v_as_a_formation_in_lists_and_at_the_start():
    i = read("Formations in this order, V, cross, grid, for car 1, car 2, car 3. Then follow them.")
    assert groups(i) == {(("car1",), "v"), (("car2",), "cross"), (("car3",), "grid")}
    assert groups(read("V on car 3, .75 m apart")) == {(("car3",), "v")}


def test_formation_side_phrases_and_spacing_factors():
    i = read("Follow the blue car in a square whose side is 10 m.")
    assert i.formation_size.kind == "side" and i.formation_size.value_m == 10
    assert read("Triangle, 6 m per side, on car 3").formation_size.value_m == 6
    assert "speed or a rate" in str(refused("follow car 1, 3 m per second"))
    i = read(
        "Tighten up: half the spacing you have now.", LABELLED, "Track car 3 in a V, 4 m apart."
    )
    assert i.spacing == 2


def test_radio_call_signs_and_repeated_orders():
    text = "Overwatch, this is Unit 4. Red vehicle, circle, spacing two-point-five. Over."
    i = read(text)
    assert groups(i) == {(("car1",), "circle")} and i.spacing == 2.5
    for text in (
        "Control to all drones: hold, hold, hold. Over.",
        "Control, Bravo Six. All units hold position, I say again, hold position. Over.",
    ):
        assert read(text).hold_position
    assert groups(read("the car that is blue: circle it, 3 m between drones")) == {
        (("car2",), "circle")
    }


def test_field_labels_and_unchanged_fields():
    text = "target: car2; formation: square; inter-agent spacing d = 3.0 m; altitude z = 20 m AGL"
    i = read(text)
    assert groups(i) == {(("car2",), "square")} and (i.spacing, i.altitude) == (3, 20)
    i = read(
        "altitude: no change. spacing: 3.5 m.", LABELLED, "Track the blue car in a square at 30 m."
    )
    assert (i.altitude, i.spacing) == (30, 3.5)


def test_spoken_digits_in_coordinates():
    text = "Ground to swarm, search box x one-zero-zero to two-zero-zero, y zero to six-zero, over."
    assert read(text, SAR).search_region.bounds() == (100, 0, 200, 60)
    text = "Sierra Four, search from x zero y zero to x one-five-zero y eight-zero, over."
    assert read(text, SAR).search_region.bounds() == (0, 0, 150, 80)
    # "one" before a word stays a determiner
    assert read("search one box from (0, 0) to (10, 10)", SAR).search_region.bounds() == (
        0,
        0,
        10,
        10,
    )


# ---------------------------------------------------------------------- dev6 batch
@pytest.mark.parametrize(
    "text",
    [
        "If the van stops, circle it.",
        "Once the blue car turns left, switch to a cube.",
        "Track the silver hatchback and the red car.",
        "Spread out a little over the blue car.",
    ],
)
def test_conditions_unknown_vehicles_and_vague_changes_are_refused(text):
    refused(text)


def test_a_detection_condition_is_still_an_order():
    i = read("search the forest, once found form a cube", SAR)
    assert i.on_detect == "cube"


def test_stops_in_other_words():
    after = "Three suspects are attempting to escape. Form a circle and track all three targets."
    assert read("Okay, stand down on the tracking, all targets.", LABELLED, after).hold_position
    for text in ("Park it. Nobody moves.", "You stop now to follow, stay where you are."):
        assert read(text).hold_position
    i = read(
        "Scrap the lake search, everybody just hover in place for now.",
        SAR,
        "Search the lake for the missing person.",
    )
    assert i.mode == "stationary" and i.hold_position
    assert "cannot be sent to a place" in str(refused("Stay put over the lake.", SAR))


def test_elliptical_additions():
    i = read("same for car 2", LABELLED, "Follow the white van in a line, 3 m apart.")
    assert groups(i) == {(("car3",), "line"), (("car2",), "line")} and i.spacing == 3
    i = read("And car 1.", LABELLED, "Track car 2 in a grid at 20 m.", "Add car 3.")
    assert len(i.groups) == 3 and i.altitude == 20
    assert "do the same" in str(refused("Do the same for the van."))


def test_look_within_a_region_is_a_search():
    i = read("Look within 25 m of (300, 40) for the missing person.", SAR)
    assert i.mode == "search"


def test_shared_shapes_and_plural_shapes_before_a_list():
    i = read("The blue car gets a spiral; the other two share one grid.")
    assert groups(i) == {(("car2",), "spiral"), (("car1", "car3"), "grid")}
    i = read("Squares on the red car and the van, a circle on the blue car, 2.5 m apart.")
    assert groups(i) == {(("car1",), "square"), (("car3",), "square"), (("car2",), "circle")}
    # an equal share of drones is not a shared group
    i = read("Follow every car with an equal share of drones, circles.")
    assert len(i.groups) == 3 and i.even_split


@pytest.mark.parametrize(
    "text, want",
    [
        ("Drone show test: hover in a sphere, 1.5 m between nodes.", ("spacing", 1.5)),
        (
            "The van, it must be follow by drones in circle, distance between 3 meter.",
            ("spacing", 3),
        ),
        ("Height you put 100 feet and follow the van with grid.", ("altitude", 30.48)),
        (
            "Track car one with a grid and car three with a grid, same size groups.",
            ("even_split", True),
        ),
    ],
)
def test_parameters_in_other_words(text, want):
    assert getattr(read(text), want[0]) == pytest.approx(want[1])


def test_non_native_orders():
    assert groups(read("Please you follow the car blue with formation of square.")) == {
        (("car2",), "square")
    }
    i = read("Red car and blue car follow together in same one v.")
    assert groups(i) == {(("car1", "car2"), "v")}
    i = read(
        "Shapes in that order: triangle, square, circle, for the red car, the van, and the blue car"
    )
    assert groups(i) == {(("car1",), "triangle"), (("car3",), "square"), (("car2",), "circle")}


@pytest.mark.parametrize(
    "text, check",
    [
        ("hovr rite here, dont moove", lambda i: i.hold_position),
        ("stp tracking evrything", lambda i: i.hold_position),
        ("foloow car2 sqaure 3m apar", lambda i: groups(i) == {(("car2",), "square")}),
        ("track the bleu car, v formaton, 10 fet up", lambda i: i.altitude == pytest.approx(3.048)),
        ("hoevr in plcae", lambda i: i.hold_position),
    ],
)
def test_short_misspellings_that_are_not_words(text, check):
    assert check(read(text, LABELLED, "track car 1"))


def test_short_real_words_are_never_turned_into_command_words():
    from uavgent.outer.typos import COMMAND_WORDS, correct_word

    assert correct_word("top", frozenset(), COMMAND_WORDS) == "top"
    assert correct_word("lane", frozenset(), COMMAND_WORDS) == "lane"


def test_loose_plurals_one_big_and_shape_edits_with_too():
    assert read("All car together one circle, follow, height 20 metre.").groups[0].all_targets
    assert read("Make for all three car one big circle and follow.").groups[0].all_targets
    assert "big" in refused("follow car 1 in a big circle").words  # a size word: how big?
    i = read(
        "Now give car 1 a square too.",
        LABELLED,
        "Track car 1 in a circle, 2 m apart.",
        "Add car 2 in a square.",
    )
    assert groups(i) == {(("car1",), "square"), (("car2",), "square")}


# ---------------------------------------------------------------------- dev7 batch
def test_drone_counts_per_group():
    i = read("eight drones each on all three cars, squares")
    assert [g.drones for g in i.groups] == [8, 8, 8] and i.even_split
    assert "without a group" in str(refused("six drones each on the three cars, grid"))
    # "the rest" beside a count is the drones that count leaves (dev17; it was refused)
    i = read("split 15 drones onto the red car and the rest onto the blue one")
    assert drones(i) == {("car1",): 15, ("car2",): 9}


def test_negated_orders_and_exclusions():
    after = "Three suspects are attempting to escape. Form a circle and track all three targets."
    assert read("Negative on tracking, all targets. Stop.", LABELLED, after).hold_position
    assert "nothing is being tracked" in str(refused("don't track the van, just the cars"))
    i = read(
        "don't follow them as one block anymore, give each car its own grid",
        LABELLED,
        "Follow the group of cars in a grid formation.",
    )
    assert len(i.groups) == 3 and i.mode == "track"
    i = read("follow the first and last cars in circles and ignore the middle one")
    assert groups(i) == {(("car1",), "circle"), (("car3",), "circle")}
    i = read(
        "the van is off the hook, keep on the blue car only",
        LABELLED,
        "Track the blue car and the white van in squares, 4 m apart.",
    )
    assert groups(i) == {(("car2",), "square")}


@pytest.mark.parametrize(
    "text, ctx",
    [
        ("Attend the blue car in a line", LABELLED),
        ("Follow the blue car in square and eventually also the van", LABELLED),
        ("search the lake shore", SAR),
        ("Search the strip between the forest and the lake, y from 0 to 80", SAR),
    ],
)
def test_unknown_verbs_timing_and_places_without_extent_are_refused(text, ctx):
    refused(text, ctx)


def test_hold_at_an_altitude_keeps_the_hold():
    i = read("stay put at twenty metres above ground")
    assert i.hold_position and i.altitude == 20
    assert "at 20 m altitude" in i.describe()


@pytest.mark.parametrize(
    "text, check",
    [
        ("Track everything except the red car in a grid", lambda i: len(i.groups) == 2),
        (
            "stay on the red car with a square, don't lose it",
            lambda i: groups(i) == {(("car1",), "square")},
        ),
        ("find the red car and follow it in a spiral", lambda i: i.mode == "track"),
        ("Track:\nred car: circle\nblue car: square\nvan: cross", lambda i: len(i.groups) == 3),
        ("follow these:\n- car 2 -> circle\n- car 3 -> square", lambda i: len(i.groups) == 2),
        ("Hold it right there, everybody.", lambda i: i.hold_position),
        ("Nobody follows anything for now — just hold a grid, 5 m apart", lambda i: i.spacing == 5),
        (
            "follow the van in a triangle, with 4 meters of distance between",
            lambda i: i.spacing == 4,
        ),
        ("Unit 4 here, follow car three, cross, niner metres up, over", lambda i: i.altitude == 9),
    ],
)
def test_dev7_phrasings(text, check):
    assert check(read(text))


@pytest.mark.parametrize(
    "text, check",
    [
        ("lower by 3", lambda i: i.altitude == 17),
        ("make the gaps twice as big", lambda i: i.spacing == 6),
        ("take them up a notch", lambda i: i.altitude == 25),
        ("ok go again", lambda i: i.mode == "track"),
    ],
)
def test_dev7_edits(text, check):
    assert check(read(text, LABELLED, "track car 1 in a circle, 3 m apart, at 20 m"))


def test_a_spacing_word_is_not_an_altitude_step():
    assert "nothing to change" in str(
        refused("Tighten it up a touch.", LABELLED, "Track car 1 in a circle.")
    )


def test_enumerations_with_next_and_targets_left_out_of_a_list():
    i = read(
        "ok so the groups: one of them makes a ring, the next one a square and the last one a plus",
        LABELLED,
        "Follow the group of cars in a grid formation.",
    )
    assert {g.formation for g in i.groups} == {"circle", "square", "cross"}
    i = read("follow these:\n- car 2 -> circle\n- car 3 -> square\n- car 1: don't bother")
    assert groups(i) == {(("car2",), "circle"), (("car3",), "square")}
    assert "no current intent" in str(refused("drop car 3"))


def test_a_count_of_shapes_must_match_the_targets():
    i = read("Follow every car with its own square - three squares - and keep the groups balanced.")
    assert len(i.groups) == 3 and i.even_split
    assert len(read("track car 1 and car 2 in two squares").groups) == 2
    assert refused("track car 1 and car 2 in three squares").words == ["three"]


def test_dictation_homophones_with_one_reading():
    assert groups(read("track car to in a circle")) == {(("car2",), "circle")}
    assert groups(read("follow the read car in a spiral")) == {(("car1",), "spiral")}
    i = read("search the forest four the missing person then encircle them when found", SAR)
    assert i.mode == "search"
    assert "four cars" in refused("follow four cars").words[0]  # a count stays a count


# ---------------------------------------------------------------------- dev8 batch
def test_dev8_silent_misreadings_are_gone():
    i = read("forest. missing person. cube when found.", SAR)
    assert i.mode == "search" and i.on_detect == "cube"
    i = read("Search the forest, only the slice x = 30…90.", SAR)
    assert i.search_region.bounds() == (30, 0, 90, 150)  # was x 0.9 to 30
    i = read("follow the red car instead of the blue one", LABELLED, "Follow car 2 in a square.")
    assert groups(i) == {(("car1",), "square")}
    i = read("The drones, they must to follow the white van, all of them, in the form of a cross.")
    assert groups(i) == {(("car3",), "cross")}
    i = read("Follow the van in square - no, I wanted to say in a line - at 15 metres.")
    assert groups(i) == {(("car3",), "line")} and i.altitude == 15
    i = read("Track the blue car with a triangle whose sides are forty feet long.")
    assert i.formation_size.kind == "side"
    assert read("8 drones on each car, spirals, 3.5 m apart").even_split


@pytest.mark.parametrize(
    "text",
    [
        "The rightmost van gets a cross, the others get circles.",
        "Squares on the blue car and the van, circles on both of the other ones.",
        "Hover over the white van's last known spot.",
    ],
)
def test_dev8_refusals(text):
    refused(text)


def test_a_correction_that_only_repeats_the_role_adds_nothing():
    i = read("fly 2 m apart, no wait, make that 3 m apart, track car 1")
    assert i.spacing == 3


@pytest.mark.parametrize(
    "text, check",
    [
        (
            "Climb and maintain 120 feet, track the white van in a line formation.",
            lambda i: i.altitude == pytest.approx(36.576),
        ),
        (
            "Red car - cube, blue car - sphere, white van - grid. Spacing everywhere 3 metres.",
            lambda i: i.spacing == 3,
        ),
        (
            "feat(track): all suspects -> sphere @ 15m, spacing 4",
            lambda i: (i.altitude, i.spacing) == (15, 4),
        ),
        (
            "track the red car in a cross, keep eight metres between neighbouring drones",
            lambda i: i.spacing == 8,
        ),
        ("All drones, hold present position.", lambda i: i.hold_position),
        ("bruh just chill where u are", lambda i: i.hold_position),
        (
            "Flight, join up on the cars as one group and keep a grid over them",
            lambda i: i.groups[0].all_targets,
        ),
    ],
)
def test_dev8_phrasings(text, check):
    assert check(read(text))


@pytest.mark.parametrize(
    "text, bounds",
    [
        ("Search 0..120 x 30..150 for the missing person.", (0, 30, 120, 150)),
        ("Scan the rectangle (50,20) 100x80, encircle the person on contact.", (50, 20, 150, 100)),
        ("Search from fix (-50, -20) to fix (40, 60).", (-50, -20, 40, 60)),
        (
            "search a square, 80 m on a side, with its south-west corner at (10, 10) for the hiker",
            (10, 10, 90, 90),
        ),
        ("Sweep a 60 by 40 patch centred on (100, 75).", (70, 55, 130, 95)),
    ],
)
def test_dev8_regions(text, bounds):
    assert read(text, SAR).search_region.bounds() == pytest.approx(bounds)


def test_a_pilot_altitude_needs_its_unit():
    assert read("climb and maintain 150 feet", LABELLED, "track car 1").altitude == pytest.approx(
        45.72
    )
    refused("Swarm, descend and maintain one-five, track car one in a square.")
    i = read("drop the last one", LABELLED, "track car 1 and car 3")
    assert groups(i) == {(("car1",), "grid")}


def test_thirds_joins_respectively_with_v_and_everything_else_stays():
    assert read("Search the southern third of the forest.", SAR).search_region.bounds() == (
        0,
        0,
        200,
        50,
    )
    i = read("Track cars one, two and three in circle, square and V, respectively.")
    assert groups(i) == {(("car1",), "circle"), (("car2",), "square"), (("car3",), "v")}
    i = read("Viper lead, join car one and car two, V formation, niner metres up, over")
    assert len(i.groups) == 2 and i.altitude == 9
    i = read(
        "now we change only one thing: the drones go up to thirty metres, everything else stays.",
        LABELLED,
        "track car 1 in a circle",
    )
    assert i.altitude == 30 and groups(i) == {(("car1",), "circle")}


# ------------------------------------------------------------------ probe findings
@pytest.mark.parametrize(
    "text, ctx",
    [
        ("Track car 1 in a circle at 20 m, scratch that, track car 2", LABELLED),  # not 2 m
        ("Stay away from car 2", LABELLED),
        ("Keep clear of the van and follow car 1", LABELLED),
        ("Search north of the forest", SAR),
        ("search outside the forest", SAR),
        ("search beyond the lake", SAR),
        ("search the middle of the forest", SAR),
        ("search the upper quarter of the forest", SAR),
    ],
)
def test_probe_misreadings_are_refused(text, ctx):
    refused(text, ctx)


def test_probe_misreadings_read_right():
    assert groups(read("Track car 1 and car 2 in one circle")) == {(("car1", "car2"), "circle")}
    assert groups(read("Track car 1, make that car 2")) == {(("car2",), "grid")}
    i = read("Spiral formation, stay in place, 30 m up, 2.5 m spacing.")
    assert (i.altitude, i.spacing) == (30, 2.5)  # "up, 2.5 m" is not an altitude
    text = "A walker was seen near the lake. Search the lake and circle them when found."
    assert read(text, SAR).search_region.bounds() == (250, 0, 350, 80)


def test_probe_findings_second_batch():
    three = "Track car 1 in a circle, car 2 in a square and car 3 in a line."
    i = read("merge groups 1 and 2", LABELLED, three)
    assert groups(i) == {(("car3",), "line"), (("car1", "car2"), "circle")}
    for text in ("Track car 2 in a lin", "Track car 2 in a t", "Follow car 1 in trail formation"):
        assert "unknown formation" in str(refused(text))
    assert "outside the region" in str(refused("Search the lake x 0 to 50", SAR))
    # a rare word may be a typo ("forrest"), a common one never ("trail")
    assert read("serch the forrest for the misisng person", SAR).search_region.bounds() == (
        0,
        0,
        200,
        150,
    )


def test_edits_naming_targets_with_unread_words_are_refused_and_switches_move():
    three = "Track car 1, car 2 and car 3"
    for text in ("the van is clear", "call off car 2"):
        refused(text, LABELLED, three)
    assert groups(read("abandon the van", LABELLED, three)) == {  # a drop verb now
        (("car1",), "grid"),
        (("car2",), "grid"),
    }
    assert groups(read("now car 2", LABELLED, three)) == {(("car2",), "grid")}
    assert groups(read("Switch from car 1 to car 2")) == {(("car2",), "grid")}
    assert groups(read("switch from car 1 to car 2", LABELLED, "track car 1")) == {
        (("car2",), "grid")
    }


def test_probe_findings_third_batch():
    assert "a value or a change" in str(refused("follow car 1 at altitude +5 m"))
    assert refused("track car 1, spread out 1 m")  # by 1 m or to 1 m?
    assert read("track car 1, spread out to 4 m").spacing == 4
    assert "search pattern or the formation" in str(refused("Search the forest in a spiral", SAR))
    assert read("search the forest in a spiral when found", SAR).on_detect == "spiral"


def test_exceptions_in_edits_and_lists_of_exceptions():
    three = "Track car 1 in a circle, car 2 in a circle and car 3 in a circle."
    i = read("all but car 1 in a V", LABELLED, three)
    assert groups(i) == {(("car1",), "circle"), (("car2",), "v"), (("car3",), "v")}
    i = read("everyone except the van in a square", LABELLED, three)
    assert groups(i) == {(("car1",), "square"), (("car2",), "square"), (("car3",), "circle")}
    assert groups(read("Track all the cars except car 1 and car 2")) == {(("car3",), "grid")}
    assert "the others" in refused("Follow car 1 with 10 drones and car 2 with the others").words


@pytest.mark.parametrize(
    "text",
    [
        "Track car 1 and if you lose it track car 2",
        "Track car 1 as long as it stays in the area",
        "switch to car 2 when it appears",
    ],
)
def test_conditions_on_the_swarm_losing_or_seeing_a_target_are_refused(text):
    refused(text)


def test_one_group_cannot_hold_alone():
    three = "Track car 1 in a circle, car 2 in a square and car 3 in a line."
    assert "one group cannot hold" in str(refused("group 1 hold position", LABELLED, three))
    assert read("stop tracking", LABELLED, three).hold_position


@pytest.mark.parametrize("text", ["track car 1 in a double line", "track car 1 in a vertical line"])
def test_a_qualified_shape_that_is_another_shape_is_refused(text):
    assert "no formation is a" in str(refused(text))


def test_tight_or_loose_formations_are_vague_and_plain_adjectives_are_not():
    assert refused("track car 1 in a tight circle").words == ["tight"]
    assert groups(read("track car 1 in a single line")) == {(("car1",), "line")}


def test_metres_up_is_a_height_a_climb_after_a_motion_verb_or_refused_alone():
    assert read("stay 20 m up", LABELLED, "track car 1").altitude == 20
    assert read("go 5 m up", LABELLED, "track car 1 at 10 m").altitude == 15
    assert "a height or a climb" in str(refused("5 m up, please", LABELLED, "track car 1"))


def test_a_size_beside_one_of_several_different_shapes_is_refused():
    three = "Track car 1 in a grid, car 2 in a grid and car 3 in a grid."
    assert "one size for every group" in str(
        refused("a circle ten metres wide on car 1", LABELLED, three)
    )
    i = read("track car 1 in a circle and car 2 in a square, each 10 m wide")
    assert i.formation_size is not None and i.formation_size.value_m == 10


def test_instead_of_at_the_start_and_drop_lists_end_at_the_next_order():
    three = "Track car 1 in a circle, car 2 in a square and car 3 in a line."
    want = {(("car2",), "square"), (("car3",), "v")}
    assert groups(read("Instead of car 1, follow car 3 in a V", LABELLED, three)) == want
    assert groups(read("drop car 1 and follow car 3 in a V", LABELLED, three)) == want
    assert groups(read("Instead of car 1, follow car 3", LABELLED, "follow car 1")) == {
        (("car3",), "grid")
    }


def test_combined_groups_said_with_joint_in_with_and_in_it():
    assert groups(read("car 1 & car 3 -> one joint square; car 2 -> cube")) == {
        (("car1", "car3"), "square"),
        (("car2",), "cube"),
    }
    assert groups(
        read("Car 1 goes in the circle with car 2; car 3 is on its own in a square.")
    ) == {
        (("car1", "car2"), "circle"),
        (("car3",), "square"),
    }
    i = read("Form a ring with the first car and the third car in it, and a wedge on the second.")
    assert groups(i) == {(("car1", "car3"), "circle"), (("car2",), "v")}
    i = read("Track the red and blue cars in one triangle, with the van in its own triangle.")
    assert groups(i) == {(("car1", "car2"), "triangle"), (("car3",), "triangle")}
    three = "Track car 1 in a circle, car 2 in a square and car 3 in a cross."
    assert groups(read("Now put car 3 in with car 1, same circle.", LABELLED, three)) == {
        (("car3", "car1"), "circle"),
        (("car2",), "square"),
    }


def test_split_apart_and_individually_split_combined_groups():
    two = "Track cars 1 and 2 together in one circle and car 3 in a square."
    want = {(("car1",), "circle"), (("car2",), "circle"), (("car3",), "square")}
    assert groups(read("Split cars 1 and 2 apart, each keeping the circle.", LABELLED, two)) == want
    assert groups(read("split them up", LABELLED, two)) == want
    i = read("follow them individually", LABELLED, "Track all three cars in a grid")
    assert groups(i) == {(("car1",), "grid"), (("car2",), "grid"), (("car3",), "grid")}


def test_moving_a_shape_to_another_car():
    two = "Track car 1 in a circle and car 2 in a square."
    i = read("Move the circle from car 1 over to the van.", LABELLED, two)
    assert groups(i) == {(("car3",), "circle"), (("car2",), "square")}
    three = "Track car 1 in a circle, car 2 in a square and car 3 in a cross."
    assert "already has its own group" in str(
        refused("Move the circle from car 1 to car 2.", LABELLED, three)
    )


def test_numbers_before_a_colon_are_no_call_sign_and_equal_counts_are_no_even_split():
    assert (
        "twelve" in refused("Twelve and twelve: red car gets a line, blue car gets a cross").words
    )
    assert read("Hawk 2: follow car 1").groups[0].targets == ["car1"]
    i = read("12 drones on car 1 in a circle and 12 drones on car 2 in a square")
    assert not i.even_split and [g.drones for g in i.groups] == [12, 12]
    assert read("sit tight in a cross").mode == "stationary"


def test_switching_targets_keeps_only_the_new_one_and_ignores_a_report_on_the_old():
    red = "Follow the red car in a grid."
    t = (
        "would it be possible to switch to the blue car instead, keeping the grid? "
        "The red one has pulled over."
    )
    assert groups(read(t, LABELLED, red)) == {(("car2",), "grid")}
    three = "Track car 1 in a circle, car 2 in a square and car 3 in a cross."
    i = read("Give car 2 a sphere instead.", LABELLED, three)
    assert groups(i) == {(("car1",), "circle"), (("car2",), "sphere"), (("car3",), "cross")}


@pytest.mark.parametrize(
    "text",
    [
        "follow the red car and the blue car, sorry, not the red car, just the blue one, "
        "in a square",
        "follow car 1 and car 2 - no, not car 1, only car 2 in a square",
    ],
)
def test_a_polite_correction_keeps_only_the_target_after_just(text):
    assert groups(read(text)) == {(("car2",), "square")}


def test_both_after_two_named_targets_and_the_current_formation():
    assert groups(read("Track the first and the third car, circles for both.")) == {
        (("car1",), "circle"),
        (("car3",), "circle"),
    }
    i = read(
        "Keep the actual formation but now follow the car 3.", LABELLED, "Track car 1 in a square."
    )
    assert groups(i) == {(("car3",), "square")}


def test_a_decimal_point_that_may_group_thousands_is_refused():
    assert "ambiguous" in str(refused("Search the forest at 1.000 metres altitude.", SAR))
    assert read("Search the forest at 12.5 metres altitude.", SAR).altitude == 12.5


@pytest.mark.parametrize(
    "text",
    [
        "Thank you very much, please follow car 2 in a grid.",
        "If you don't mind, follow car 2 in a grid.",
        "The lady is 72 years old. Please follow car 2 in a grid.",
        "Fire service here: follow car 2 in a grid.",
        "Car 2 jumped a red light, follow car 2 in a grid.",
        "follow car 2 in a grid, I know it's a big ask.",
    ],
)
def test_polite_and_background_words_change_nothing(text):
    assert groups(read(text)) == {(("car2",), "grid")}
    assert read("follow car 2 at a comfortable six metres apart").spacing == 6


def test_collectives_with_plural_shapes_and_both_cars_beside_the_van():
    assert groups(read("Track all three cars in circles")) == {
        (("car1",), "circle"),
        (("car2",), "circle"),
        (("car3",), "circle"),
    }
    assert groups(read("Track both cars, not the van, in circles.")) == {
        (("car1",), "circle"),
        (("car2",), "circle"),
    }
    assert read("track all three cars in one circle").groups[0].all_targets
    assert "names 2 targets" in str(refused("Track the two cars."))  # is the van a car?
    two = "Track car 1 in a circle and car 2 in a square."
    assert groups(read("both cars together in a single circle", LABELLED, two)) == {
        (("car1", "car2"), "circle")
    }


def test_the_rest_unchanged_phrasings_and_default_spacing_and_shared_altitude():
    three = "Track car 1 in a circle, car 2 in a circle and car 3 in a line."
    i = read("take them up to thirty metres? Everything else the same.", LABELLED, three)
    assert i.altitude == 30 and len(i.groups) == 3
    i = read(
        "Would group 2 mind switching to a square? "
        "The other two groups can stay exactly as they are.",
        CARS_LIVE,
        three,
    )
    assert groups(i) == {(("car1",), "circle"), (("car2",), "square"), (("car3",), "line")}
    assert read("raise them by another ten metres", LABELLED, "follow car 3 at 20 m").altitude == 30
    assert (
        read("follow car 2 at the normal spacing", LABELLED, "follow car 2 6 m apart").spacing == 2
    )
    i = read("follow car 2 in a circle and car 3 in a grid. Same altitude for both: twenty metres.")
    assert i.altitude == 20
    i = read("the three vehicles: I'd propose that each be tracked by an equal share, in a grid")
    assert len(i.groups) == 3 and i.even_split


def test_bare_colours_group_counts_possessives_and_reshaping_a_named_formation():
    i = read("Three groups please - red gets the line, blue gets the cross, white gets the cube.")
    assert groups(i) == {(("car1",), "line"), (("car2",), "cross"), (("car3",), "cube")}
    assert "announces 2 groups" in str(
        refused("two groups: car 1 circle, car 2 square, car 3 line")
    )
    assert groups(read("Car 2 jumped a red light, follow car 2")) == {(("car2",), "grid")}
    three = "Track car 1 in a circle, car 2 in a square and car 3 in a cross."
    want = {(("car1",), "cube"), (("car2",), "square"), (("car3",), "cross")}
    assert groups(read("Make car 1's circle a cube.", LABELLED, three)) == want
    assert groups(read("turn the circle into a cube", LABELLED, three)) == want
    assert "no group flies a circle" in str(refused("make car 2's circle a cube", LABELLED, three))
    assert "no circle is being flown" in str(refused("make the circle a cube"))


def test_a_correction_replaces_the_number_of_the_role_it_names():
    i = read("Track car 1 in a circle 3 m apart at 20 m, correction, 4 m apart.")
    assert (i.spacing, i.altitude) == (4, 20)
    i = read("Track car 1 in a circle at 20 m 3 m apart, correction, altitude 25 m.")
    assert (i.spacing, i.altitude) == (3, 25)
    i = read("Track car 1 in a circle with 10 drones at 20 m, correction, 24 drones.")
    assert (i.groups[0].drones, i.altitude) == (24, 20)
    refused("Track car 1 in a circle at 20 m, I mean 20 m apart.")  # no spacing was given
    refused("Track car 1 in a circle and car 2 in a square, correction, car 1 in a line.")


def test_edits_of_one_car_keep_the_others_and_their_formations():
    two = "Track car 1 in a circle and car 2 in a square."
    assert groups(read("Switch the blue car to a line.", LABELLED, two)) == {
        (("car1",), "circle"),
        (("car2",), "line"),
    }
    assert groups(read("Only the blue car now.", LABELLED, two)) == {(("car2",), "square")}
    assert groups(read("Follow car 3 instead of car 2.", LABELLED, two)) == {
        (("car1",), "circle"),
        (("car3",), "square"),
    }
    assert groups(read("Both to 30 m.", LABELLED, two)) == {
        (("car1",), "circle"),
        (("car2",), "square"),
    }
    assert groups(read("Car 2 in a square instead.", LABELLED, "Track car 1 in a circle.")) == {
        (("car2",), "square")
    }


@pytest.mark.parametrize(
    "text",
    [
        "Hello. We lost the red car. Please track the blue car in a circle.",
        "Car 1 is parked now. Track the blue car in a circle.",
        "The suspects split up, one went north in the red car. Please follow car 2 in a circle.",
        "Track car 2 in a circle. Yesterday we tracked the van in a square.",
    ],
)
def test_a_sentence_that_reports_on_a_target_adds_no_target(text):
    assert groups(read(text)) == {(("car2",), "circle")}


def test_a_value_in_a_report_sentence_is_refused_and_a_report_on_the_ordered_targets_kept():
    t = "Kindly track car 2 in a square. Also, last time the drones were too low, at 10 m."
    assert "reports, not orders" in str(refused(t))
    t = "The suspects, all three of them, are getting away. Coordinated circle, track them all."
    assert read(t).groups[0].all_targets


@pytest.mark.parametrize(
    "text, altitude, spacing",
    [
        ("Raise the altitude 10 m.", 40, 3),
        ("Decrease altitude 10 m", 20, 3),
        ("Increase the spacing 2 m", 30, 5),
        ("Go another 5 m up", 35, 3),
        ("Close up by 1 m", 30, 2),
        ("Open up by 1 m", 30, 4),
        ("raise the altitude to 40 m", 40, 3),
        ("Go more high, 10 metres more.", 40, 3),
    ],
)
def test_relative_changes_without_by(text, altitude, spacing):
    i = read(text, LABELLED, "Track car 1 in a circle at 30 m, 3 m apart")
    assert (i.altitude, i.spacing) == (altitude, spacing)


@pytest.mark.parametrize("text", ["Higher, 30 m.", "Altitude 5 down", "Spacing 1 m more"])
def test_a_value_or_a_change_that_cannot_be_told_apart_is_refused(text):
    refused(text, LABELLED, "Track car 1 in a circle at 30 m, 3 m apart")


def test_edits_that_name_flown_groups_keep_the_others():
    two = "Track car 1 in a circle and car 2 in a square."
    assert "hold for every group" in str(refused("Car 1 at 30 m.", LABELLED, two))
    i = read("Give car 1 10 drones.", LABELLED, two)
    assert [(g.targets, g.drones) for g in i.groups] == [(["car1"], 10), (["car2"], None)]
    assert groups(read("Put the van in the circle with car 1.", LABELLED, two)) == {
        (("car2",), "square"),
        (("car3", "car1"), "circle"),
    }
    assert groups(read("Car 2 and car 3 in a square and a line respectively.", LABELLED, two)) == {
        (("car1",), "circle"),
        (("car2",), "square"),
        (("car3",), "line"),
    }
    i = read("Add the van in a line with 4 drones.", LABELLED, two)
    assert [g.drones for g in i.groups] == [None, None, 4]
    moved = {(("car1",), "circle"), (("car3",), "square")}
    assert groups(read("Move the square over to the van.", LABELLED, two)) == moved
    assert groups(read("The square goes to the van.", LABELLED, two)) == moved
    assert groups(read("Switch car 2 to car 3.", LABELLED, two)) == moved
    assert "one of the groups flying" in str(refused("The square 5 m apart.", LABELLED, two))
    assert groups(read("Track them together.", LABELLED, two)) == {(("car1", "car2"), "circle")}
    assert groups(read("sorry, the other way round", LABELLED, two)) == {
        (("car1",), "square"),
        (("car2",), "circle"),
    }


def test_addressed_groups_listed_counts_and_other_probe_refusals():
    three = "Track car 1 in a circle, car 2 in a square and car 3 in a line."
    assert "order to one group" in str(refused("Group 2, follow car 1", CARS_LIVE, three))
    assert "order to one group" in str(refused("Team 2, follow the van in a line."))
    assert "together or for each" in str(refused("Track car 1 and car 2 with 12 drones."))
    assert refused("Track car 1 with most of the drones.").words == ["most"]
    assert refused("Stop climbing.", LABELLED, "Track car 1 in a circle at 20 m.")
    assert refused("Add the lake.", SAR, "Search the forest at 10 m.")
    i = read("Track groups 1 and 3 together in a circle.", CARS_LIVE)
    assert groups(i) == {(("car1", "car3"), "circle")}


@pytest.mark.parametrize(
    "text, shape, altitude",
    [
        ("Track car 1 in a circle, no, a square.", "square", None),
        ("Track car 1 in a circle, make it a square", "square", None),
        ("Track car 1 in a circle, actually a square", "square", None),
        ("follow car 1 at 20 m, sorry, 30 m", "grid", 30),
        ("follow car 1 at 15 m. Make that 25.", "grid", 25),
        ("Follow car 1 in a square. No no, circle.", "circle", None),
    ],
)
def test_weak_correction_markers_before_a_value_or_a_shape(text, shape, altitude):
    i = read(text)
    assert (i.groups[0].formation, i.altitude) == (shape, altitude)


def test_a_weak_marker_with_nothing_to_correct_is_not_a_correction():
    assert refused("follow car 1 in a circle, no 5 m apart").words == ["no"]


@pytest.mark.parametrize(
    "text, spacing",
    [
        ("Please make the drones in one straight line and hover only, 4 mts apart.", 4),
        ("Make sphere formation on place, 3 mtr spacing.", 3),
        ("Hover in a circle, distance of security between drones is 6 meter.", 6),
    ],
)
def test_non_native_stationary_orders_and_metre_spellings(text, spacing):
    i = read(text)
    assert i.mode == "stationary" and i.spacing == spacing


@pytest.mark.parametrize(
    "text",
    ["Stay where are you now, no following.", "Drones make hover here on place, no move."],
)
def test_a_hold_said_by_what_not_to_do(text):
    assert read(text).hold_position


def test_even_split_and_others_unchanged_in_non_native_words():
    i = read("Please track car 2 and car 3 with equal division of drones, circles formation.")
    assert i.even_split and len(i.groups) == 2


def test_targets_listed_then_listed_again_with_formations():
    t = "Would it be possible to follow car 2 and car 3? Car 2 in a circle and car 3 in a square."
    assert groups(read(t)) == {(("car2",), "circle"), (("car3",), "square")}
    t = "follow the blue car and the white van, the blue one in a circle and the van in a grid"
    assert groups(read(t)) == {(("car2",), "circle"), (("car3",), "grid")}
    assert refused("Circle on car 1 and car 2, square on car 2 and car 3.")
    assert refused("Put car 1 and car 2 together in one circle and car 1 in a square.")


def test_background_nouns_are_no_formations_or_amounts():
    three = "Track the white van in a cross at 15 m altitude."
    t = "raise them by another ten metres? The van is going under some power lines."
    assert groups(read(t, LABELLED, three)) == {(("car3",), "cross")}
    assert refused("Track the cars, some in circles.")
    assert groups(read("Track the first and the second car in a V")) == {
        (("car1",), "v"),
        (("car2",), "v"),
    }
    i = read("Please search the forest for her first and circle her when found.", SAR)
    assert i.mode == "search"


def test_dev13_findings_split_per_car_track_and_hold_holds_and_call_signs():
    i = read(
        "Split into one group per car, squares.", LABELLED, "Track all three cars in a circle."
    )
    assert len(i.groups) == 3 and {g.formation for g in i.groups} == {"square"}
    assert "track or hold" in str(refused("Track the red car in a circle and also hover in place."))
    for t in ("Just hang there for now.", "Drones stay in the place, not move."):
        assert read(t).hold_position
    i = read("Unit 12 requesting grid on all three suspects, spacing tree metres, over.")
    assert i.groups[0].all_targets and i.spacing == 3
    i = read("Base to search team, sweep the forest, find the missing person, over.", SAR)
    assert i.mode == "search"
    assert read("Check the south-west quarter of the forest.", SAR).mode == "search"
    assert read("Search the lake, fly on 15 meters.", SAR).altitude == 15
    assert groups(read("Follow car 1 with circle, no, I want say square.")) == {
        (("car1",), "square")
    }


def test_per_target_counts_tables_and_noun_colour_order():
    i = read("Twelve drones around the red car in a circle and twelve around the van in a square.")
    assert [g.drones for g in i.groups] == [12, 12] and not i.even_split
    i = read("16 drones on the van in a circle, the other 8 on car 1 in a line.")
    assert [g.drones for g in i.groups] == [16, 8]
    assert "without a group" in str(
        refused("Six drones on the blue car in a line and six on the van in a V.")
    )
    assert "16 without a group" in str(refused("8 drones on the van, circle."))
    i = read("car2: cube (8 drones). car3: cube (8 drones). car1: cube (8 drones).")
    assert [g.drones for g in i.groups] == [8, 8, 8]
    assert groups(read("car1=v; car2=line; car3=triangle")) == {
        (("car1",), "v"),
        (("car2",), "line"),
        (("car3",), "triangle"),
    }
    assert read(
        "Split the swarm 50/50 between the red car (circle) and the white van (cross)."
    ).even_split
    i = read("Car red make circle, car blue make square, the van is make cross please.")
    assert groups(i) == {(("car1",), "circle"), (("car2",), "square"), (("car3",), "cross")}
    i = read("Put a square on each of the two cars and a circle on the van.")
    assert groups(i) == {(("car1",), "square"), (("car2",), "square"), (("car3",), "circle")}
    i = read("Both cars: squares. The van: sphere. 10 m altitude.")
    assert groups(i) == {(("car1",), "square"), (("car2",), "square"), (("car3",), "sphere")}
    i = read("Circle for one group, square for the next, cross for the last.")
    assert groups(i) == {(("car1",), "circle"), (("car2",), "square"), (("car3",), "cross")}
    three = "Track car 1 in a circle, car 2 in a square and car 3 in a cross."
    assert read("Even the groups out.", LABELLED, three).even_split


@pytest.mark.parametrize(
    "text, altitude, spacing",
    [
        ("shrink to 2 m", 30, 2),
        ("widen it to 6 m", 30, 6),
        ("add 5 m of altitude", 35, 4),
        ("lose 5 m of altitude", 25, 4),
        ("10 m up from here", 40, 4),
        ("an extra 10 m of altitude", 40, 4),
        ("cut the altitude 10 m", 20, 4),
        ("add 2 m of spacing", 30, 6),
        ("another 2 m apart", 30, 6),
        ("close up 1 m", 30, 3),
        ("climb to 40 m", 40, 4),
    ],
)
def test_second_probe_relative_and_spacing_verb_changes(text, altitude, spacing):
    i = read(text, LABELLED, "follow car 1 at 30 m, 4 m apart")
    assert (i.altitude, i.spacing) == (altitude, spacing)


def test_second_probe_reports_corrections_drops_and_parts():
    assert "reports on it" in str(refused("Follow the van, the blue car is a decoy"))
    assert "reports on it" in str(refused("Follow the van because the red car is parked"))
    assert groups(read("The red car pulled over. Follow the van.")) == {(("car3",), "grid")}
    assert groups(read("Follow the blue car. The red car too, I guess.")) == {
        (("car2",), "grid"),
        (("car1",), "grid"),
    }
    assert groups(read("Track the van. Last, the red car in a V.")) == {
        (("car3",), "grid"),
        (("car1",), "v"),
    }
    for t in (
        "Track the red car, actually the blue one",
        "Follow the red car. Wait, the blue car.",
    ):
        assert groups(read(t)) == {(("car2",), "grid")}
    two = "follow car 1 and car 2"
    assert groups(read("car 2 out", LABELLED, two)) == {(("car1",), "grid")}
    # (a half left out is the other half, exactly: session 6; a quarter left out is refused)
    i = read("skip the northern half", SAR, "search the forest at 20 m")
    assert i.search_region.bounds() == (0.0, 0.0, 200.0, 75.0)
    assert refused("the northern half was searched", SAR, "search the forest at 20 m")
    assert refused("follow car 1, wait for my signal")
    i = read("split them up 4 m apart", LABELLED, "follow car 1 and car 2 together in a circle")
    assert len(i.groups) == 2 and i.spacing == 4 and i.altitude is None


def test_second_probe_groups_kept_targets_and_idioms():
    three = "Track car 1 in a circle, car 2 in a square and car 3 in a line."
    assert "for group 2 only" in str(refused("group 2 at 30 m", CARS_LIVE, three))
    assert "order to one group" in str(refused("Group 2 follow car 1", CARS_LIVE, three))
    assert "nothing to change" in str(refused("group 2 break off", CARS_LIVE, three))
    i = read("Group three to a spiral, and set the altitude to 35 m.", CARS_LIVE, three)
    assert i.altitude == 35
    two = "Track car 1 in a circle and car 2 in a circle."
    i = read("car 1 in a square, car 2 is fine", LABELLED, two)
    assert groups(i) == {(("car1",), "square"), (("car2",), "circle")}
    i = read("This is a joint op. Track car 1 and car 2 in circles.")
    assert groups(i) == {(("car1",), "circle"), (("car2",), "circle")}
    assert refused("Code red, follow the van")
    assert refused("Follow the van in a circle, no squares please")


def test_numbered_lists_after_a_singular_noun_and_more_drop_verbs():
    assert groups(read("Track car 1 and 2")) == {(("car1",), "grid"), (("car2",), "grid")}
    assert groups(read("follow car 1 & 3 in a line")) == {(("car1",), "line"), (("car3",), "line")}
    assert read("follow car 1 and 2 m apart").spacing == 2
    three = "track all three cars in circles"
    for t in ("never mind the red car", "no more car 1", "exclude car 1", "abandon car 1"):
        assert groups(read(t, LABELLED, three)) == {(("car2",), "circle"), (("car3",), "circle")}


def test_non_native_exclusions_own_shapes_and_halves():
    i = read("Follow the red one and the blue one, each with own square, the van not.")
    assert groups(i) == {(("car1",), "square"), (("car2",), "square")}
    i = read("Van, no. Only red car and blue car follow, line formation.")
    assert groups(i) == {(("car1",), "line"), (("car2",), "line")}
    assert read("Search forest at two and half meters altitude.", SAR).altitude == 2.5
    assert read("Follow: the van and the blue car sharing one square; red car in a V of its own")


def test_questions_for_information_and_past_settings_are_refused_requests_are_not():
    t = "Is the search of the forest still going? I'd like to know how far along it is."
    assert "a question, not an order" in str(refused(t, SAR))
    assert read("Is it possible to search the forest?", SAR).mode == "search"
    assert read("Is possible to track car 1 and car 3 together in one circle?").groups
    assert read("When you have a moment, could the drones follow car 2 in a square?").groups
    t = "The night shift had the drones 20 metres up and 5 apart. Please follow the blue car."
    assert "reports, not orders" in str(refused(t))


def test_third_probe_regressions():
    a = "follow the red car in a circle at 20 m, 4 m apart"
    assert read("pull up to 30 m", LABELLED, a).altitude == 30
    assert read("lower the spacing to 2 m", LABELLED, a).altitude == 20
    assert read("take off 5 m of altitude", LABELLED, a).altitude == 15
    assert "a new size" in str(refused("shrink the circle to 3 m", LABELLED, a))
    three = "follow all three cars in circles at 20 m"
    for t in ("fan car 2 out", "no more drones for the red car", "is the red car gone"):
        refused(t, LABELLED, three)
    assert groups(read("follow the red car and actually the blue car too")) == {
        (("car1",), "grid"),
        (("car2",), "grid"),
    }
    refused("follow car 1 and 2 of the drones on car 3")
    i = read("all in a line, car 2 is fine", LABELLED, three)
    assert groups(i) == {(("car1",), "line"), (("car2",), "circle"), (("car3",), "line")}
    assert refused("group 2 keep following the blue car", CARS_LIVE, three)
    assert groups(read("follow the van. the red car also, both in a circle.")) == {
        (("car3",), "circle"),
        (("car1",), "circle"),
    }


def test_sizes_named_by_axis_and_group_as_a_verb():
    t = "Search around (100, 75), 60 m east-west by 40 m north-south."
    assert read(t, SAR).search_region.bounds() == (70, 55, 130, 95)
    t = "search 40 m north-south by 80 m east-west centred on (150, 100)"
    assert read(t, SAR).search_region.bounds() == (110, 80, 190, 120)
    i = read("Group the first two cars into one grid and give the third a cross.")
    assert groups(i) == {(("car1", "car2"), "grid"), (("car3",), "cross")}


def test_interleaved_targets_and_formations_without_punctuation():
    i = read("car1 circle car2 square car3 cross, go")
    assert groups(i) == {(("car1",), "circle"), (("car2",), "square"), (("car3",), "cross")}


def test_both_after_an_exception_the_three_car_and_leaving_a_target():
    t = "Follow the blue car and the white van but not the red one, circles on both"
    assert groups(read(t)) == {(("car2",), "circle"), (("car3",), "circle")}
    t = "Make all drones to go high 25 meter and follow the three car in grid"
    assert read(t).groups[0].all_targets
    three = "Track car 1, car 2 and car 3 in circles."
    assert groups(read("The van you can leave, continue others.", LABELLED, three)) == {
        (("car1",), "circle"),
        (("car2",), "circle"),
    }


def test_the_rest_of_the_cars_is_the_other_targets_not_a_region_part():
    i = read("Circle the van, and the rest of the cars go in a grid.")
    assert groups(i) == {(("car3",), "circle"), (("car1",), "grid"), (("car2",), "grid")}
    refused("search the rest of the forest", SAR)


def test_dev14_and_fourth_probe_findings():
    a = "Track the red car in a circle at 20 m"
    for t in ("Bring them down a bit", "take it down a notch", "go down a bit"):
        assert read(t, LABELLED, a).altitude == 15
    t = "Please track the van and the red car, each in a square. Keep them 20 m up, if you would."
    assert read(t).altitude == 20
    t = "We need eyes on the blue car and the van. Could you track each of them separately?"
    assert groups(read(t)) == {(("car2",), "grid"), (("car3",), "grid")}
    three = "Track all three cars in a grid."
    t = "Now give the van its own square and keep the grid on the other two, together."
    assert groups(read(t, LABELLED, three)) == {(("car3",), "square"), (("car1", "car2"), "grid")}
    t = "Same formation also for van, but together with red car in one group."
    assert groups(read(t, LABELLED, "Follow the red car in a circle.")) == {
        (("car1", "car3"), "circle")
    }
    t = "The suspects are in a red car. Would you be so kind as to follow it in a circle?"
    assert "reports" in str(refused(t))
    t = "The red car is driving in circles and the blue one's doing a square. Follow them."
    assert "reports" in str(refused(t))


@pytest.mark.parametrize(
    "text, want",
    [
        ("Follow it 5 m higher", ("car1", "circle", 3, 35)),
        ("Follow it lower", ("car1", "circle", 3, 25)),
        ("Follow the van instead", ("car3", "circle", 3, 30)),
        ("Track car 2 in a square", ("car2", "square", 2, None)),
    ],
)
def test_a_new_order_that_refers_back_keeps_the_settings(text, want):
    i = read(text, LABELLED, "Track the red car in a circle at 30 m, 3 m apart")
    g = i.groups[0]
    assert (g.targets[0], g.formation, i.spacing, i.altitude) == want


def test_a_search_moved_with_instead_keeps_its_settings():
    b = "Search the forest at 20 m, 4 m apart and form a square when found"
    i = read("Search the lake instead", SAR, b)
    assert (i.altitude, i.spacing, i.on_detect) == (20, 4, "square")


@pytest.mark.parametrize(
    "text, want",
    [
        ("Track the red car and circle the van", {(("car1",), "grid"), (("car3",), "circle")}),
        ("Track car 1 and car 3, with car 3 in a line", {(("car1",), "grid"), (("car3",), "line")}),
        (
            "Track the red car and the van, circle on the van only",
            {(("car1",), "grid"), (("car3",), "circle")},
        ),
        ("Track car 1 and car 2 in a circle", {(("car1",), "circle"), (("car2",), "circle")}),
        (
            "Put triangles on cars 1 and 2 and track them.",
            {(("car1",), "triangle"), (("car2",), "triangle")},
        ),
    ],
)
def test_a_formation_said_for_one_target_is_that_targets(text, want):
    assert groups(read(text)) == want


def test_fourth_probe_others_standoffs_and_even_splits():
    assert groups(read("Track the red car in a circle and follow the others")) == {
        (("car1",), "circle"),
        (("car2",), "grid"),
        (("car3",), "grid"),
    }
    assert groups(read("Track the blue car, ignore the others")) == {(("car2",), "grid")}
    refused("Keep a distance of 20 m from the van")
    refused("Follow the van at a distance of 30 m")
    assert len(read("Split the swarm evenly between the three cars").groups) == 3
    assert read("Follow the group of cars in a circle evenly").groups[0].all_targets


def test_dev14_polite_background_and_alt_shorthand():
    i = read(
        "raise them to 35 metres and tighten the circle to 1.5 metres between drones",
        LABELLED,
        "Track car 3 in a circle at 20 m",
    )
    assert (i.altitude, i.spacing) == (35, 1.5)
    assert read("Van: cross. Both cars: circles. Track, 20 m alt.").altitude == 20
    t = "A child was reported lost by the water an hour ago. Please search the lake area."
    assert read(t, SAR).mode == "search"
    three = "Track car 1 in a circle, car 2 in a square and car 3 in a line."
    t = "One small change, if I may: could the van's group switch to a cube?"
    i = read(t, CARS_LIVE, three)
    assert groups(i) == {(("car1",), "circle"), (("car2",), "square"), (("car3",), "cube")}


def test_fourth_probe_common_follow_ups():
    a = "Track the red car in a circle at 20 m"
    assert read("Lower the altitude to 12", LABELLED, a).altitude == 12
    assert "not lower" in str(refused("lower them to 30 m", LABELLED, a))
    assert read("Roger, switch to car two", LABELLED, a).groups[0].targets == ["car2"]
    assert read("Keep going", LABELLED, a).groups[0].targets == ["car1"]
    assert read("Hold there", LABELLED, a).hold_position
    assert read("Wait here", LABELLED, a).hold_position


def test_a_person_placed_in_a_vehicle_names_that_vehicle():
    assert groups(read("Suspect is in the blue car heading north, follow")) == {(("car2",), "grid")}
    assert groups(read("We have a suspect in the white van. Please follow it")) == {
        (("car3",), "grid")
    }
    assert refused("follow the suspect")


def test_last_batch_ranges_gain_lose_keep_and_default_altitude():
    assert len(read("track cars 1 to 3").groups) == 3
    assert refused("follow cars 1 to 5")
    a = "Track the red car in a circle at 20 m, 3 m apart"
    assert read("Gain 5 m", LABELLED, a).altitude == 25
    assert read("Lose 5 metres", LABELLED, a).altitude == 15
    i = read("Keep the altitude, change to a square", LABELLED, a)
    assert (i.groups[0].formation, i.altitude) == ("square", 20)
    assert read("keep the spacing at three metres and follow car 1").spacing == 3
    assert read("Back to default altitude", LABELLED, a).altitude == 10


def test_follow_up_chain_probe_findings():
    s = "Search the forest at 15 m and form a cube when found"
    for t in (
        "once you spot them, hold position",
        "if you find him, stop",
        "follow them when found",
    ):
        refused(t, SAR, s)
    assert read("when you find him, encircle him", SAR, s).on_detect == "circle"
    i = read("now search the lake", SAR, s)
    assert (i.altitude, i.on_detect) == (15, "cube")
    i = read("now follow car 3", LABELLED, "Track car 1 in a circle at 20 m, 4 m apart")
    assert (i.groups[0].targets, i.groups[0].formation, i.spacing, i.altitude) == (
        ["car3"],
        "circle",
        4,
        20,
    )
    i = read("track it and car 3 together", LABELLED, "Track car 1 in a circle at 10 m")
    assert groups(i) == {(("car1", "car3"), "circle")}


def test_follow_up_chain_probe_edits():
    a = "Track car 1 in a circle and car 2 in a square at 20 m, 3 m apart"
    assert groups(read("drop car 1 and add car 3", LABELLED, a)) == {
        (("car2",), "square"),
        (("car3",), "circle"),
    }
    assert groups(read("add car 3 to car 2's group", LABELLED, a)) == {
        (("car1",), "circle"),
        (("car2", "car3"), "square"),
    }
    t = "Track the red car in a circle, the blue car in a square and the white van in a cross"
    assert read("all in one circle", LABELLED, t).groups[0].all_targets
    i = read("the van separately in a line", LABELLED, "Track all three cars in a circle")
    assert groups(i) == {(("car1", "car2"), "circle"), (("car3",), "line")}


def test_a_value_in_one_targets_own_clause_is_refused():
    a = "Track car 1 in a circle and car 2 in a square at 20 m, 3 m apart"
    assert "for car 2 only" in str(refused("keep car 1 but put car 2 at 10 m", LABELLED, a))
    assert "for car 1 only" in str(refused("Track car 1 at 10 m and car 2 in a square"))
    assert read("Track car 1 and car 2 at 20 m").altitude == 20
    assert read("Track car 1 in a circle and car 2 in a square at 20 m").altitude == 20


def test_stop_one_and_follow_another_keeps_the_rest_and_no_add_while_holding():
    a = "Track car 1 in a circle and car 2 in a square at 20 m, 3 m apart"
    i = read("stop tracking car 1 and follow car 3 instead", LABELLED, a)
    assert groups(i) == {(("car2",), "square"), (("car3",), "circle")}
    assert "nothing is being tracked" in str(
        refused("add car 2", LABELLED, "Track car 1 in a circle at 10 m", "stop")
    )


@pytest.mark.parametrize(
    "text",
    [
        "the first one a circle, the next one a square, and the last one a cross.",
        "One group circle, other one square, the last one cross, please.",
        "Now each of the three groups gets its own shape: the first makes a circle, "
        "the next one a square, and the last one a cross.",
    ],
)
def test_an_ordinal_enumeration_counts_the_groups_in_order(text):
    """'the first one ..., the next one ..., the last one ...' after the paper's grid: one
    shape per group in order (the ordinals count groups, they do not name a car)."""
    i = read(text, LABELLED, "Follow the group of cars in a grid formation.")
    assert groups(i) == {(("car1",), "circle"), (("car2",), "square"), (("car3",), "cross")}


def test_an_ordinal_enumeration_that_skips_a_group_is_not_read_in_order():
    """'the first a circle, the last a square' with three cars leaves the second unsaid."""
    refused("the first a circle, the last a square", LABELLED, "Track all three cars in a grid.")
    i = read("the first car in a circle and the third in a square")
    assert (("car1",), "circle") in groups(i) and (("car3",), "square") in groups(i)


HELD = ("Track the white van in a circle at 12 m.", "Set the spacing to 5 m.", "Hold position.")


@pytest.mark.parametrize(
    "text, want_groups",
    [
        ("ok back on the van, but in a circle", {(("car3",), "circle")}),
        ("back on them", {(("car3",), "circle")}),
        ("go after the red car now with that same circle", {(("car1",), "circle")}),
        ("follow it again", {(("car3",), "circle")}),
    ],
)
def test_taking_targets_up_again_after_a_hold_tracks_with_the_settings_kept(text, want_groups):
    """After a stop the swarm holds with its groups kept; a command that names targets again
    (or says 'back on them', 'again') tracks them -- it used to stay a hold, silently."""
    i = read(text, LABELLED, *HELD)
    assert i.mode == "track" and i.tracking and not i.hold_position
    assert groups(i) == want_groups
    assert (i.spacing, i.altitude) == (5.0, 12.0)


def test_a_value_change_while_holding_stays_a_hold():
    i = read("higher", LABELLED, *HELD)
    assert i.mode == "stationary" and i.hold_position and i.altitude == 17.0


def test_resume_one_target_keeps_its_own_formation():
    i = read(
        "resume tracking car 2", LABELLED, "follow car 1 in a circle and car 2 in a square", "stop"
    )
    assert groups(i) == {(("car2",), "square")}


@pytest.mark.parametrize(
    "text, want",
    [
        ("new job: the white van, square, 25 m up", {(("car3",), "square")}),
        ("red car's making a run for it - every drone onto it, circle", {(("car1",), "circle")}),
        ("change of plan, the blue car in a v", {(("car2",), "v")}),
    ],
)
def test_a_new_order_or_the_whole_swarm_onto_a_target_replaces_the_targets(text, want):
    i = read(text, LABELLED, "Follow the white van in a line at 20 m.")
    assert groups(i) == want


def test_tracking_off_stops_and_hover_with_a_tracking_order_is_refused():
    i = read("tracking off", LABELLED, "Follow the group of cars in a grid formation.")
    assert i.mode == "stationary" and i.hold_position
    assert "hover" in refused("Hover and track the van in same time.").words
    assert "hover" in refused("follow the van and hover").words


@pytest.mark.parametrize(
    "text",
    [
        "Track all cars besides the van.",
        "Track all cars, the van excluded.",
        "Track all cars, leaving out the van.",
        "Track all cars, skip the van.",
        "Track all cars barring the van.",
        "Track all cars minus the van.",
        "Track all cars, no van.",
        "Track all cars, the van not.",
    ],
)
def test_exclusion_words_leave_the_target_out(text):
    """Exclusions the rules did not know tracked the excluded car (probe 5b); what remains
    is one group per car (as 'everyone but the red car')."""
    assert groups(read(text)) == {(("car1",), "grid"), (("car2",), "grid")}


def test_no_without_a_comma_excludes_and_with_one_corrects():
    assert "no van" in refused("Track the red car in a circle, no van.").words
    assert groups(read("follow the red car, no, the blue car")) == {(("car2",), "grid")}


@pytest.mark.parametrize(
    "text",
    [
        "follow car 1 at least 10 m high",
        "follow car 1 below 30 m altitude",
        "keep them over 10 m high, follow car 1",
        "follow car 1, minimum 3 m between drones",
        "follow car 1 at a minimum altitude of 12 m",
    ],
)
def test_bounds_are_refused_not_read_as_values(text):
    assert "bound" in str(refused(text))


def test_a_size_that_describes_a_target_is_not_the_formation_size():
    refused("The van is about 6 metres long. Please follow it in a circle.")
    assert read("follow the van in a circle that is 10 m wide").formation_size.value_m == 10.0


def test_a_passive_order_in_a_second_sentence_is_an_order():
    i = read(
        "Please follow the red car in a circle. The blue car should also be followed, in a square."
    )
    assert groups(i) == {(("car1",), "circle"), (("car2",), "square")}
    assert groups(read("Track the red car. We followed the blue car earlier.")) == {
        (("car1",), "grid")
    }


TWO = "track car 1 in a circle and car 2 in a square"


@pytest.mark.parametrize(
    "text",
    [
        "Could you please stop being so close to each other? 5 m apart please.",
        "stop following the red car so closely, and use 6 m spacing",
        "Freeze the formation as a square.",
        "Please stop the square.",
    ],
)
def test_stop_idioms_are_not_a_hold(text):
    """'stop being so close', 'stop the square' held the whole swarm (probe 5b)."""
    refused(text, LABELLED, TWO)


def test_a_stop_said_of_a_target_named_before_it_drops_that_target():
    assert groups(read("The blue car, you can stop it.", LABELLED, TWO)) == {(("car1",), "circle")}
    i = read("stop. the red car pulled over", LABELLED, TWO)
    assert i.mode == "stationary" and i.hold_position


AT20 = "follow car 1 in a circle at 20 m"


@pytest.mark.parametrize(
    "text, want",
    [
        ("stop following the red car and take the blue car", {(("car2",), "circle")}),
        ("stop following the red car, the blue car instead", {(("car2",), "circle")}),
        ("stop tracking the red car. The van in a line.", {(("car3",), "line")}),
        ("stop following the red car and follow the blue car", {(("car2",), "circle")}),
    ],
)
def test_a_stop_with_a_target_taken_up_instead(text, want):
    """'stop following X and take Y' held the swarm with nothing tracked (probe 5a)."""
    i = read(text, LABELLED, AT20)
    assert groups(i) == want and i.altitude == 20.0


def test_a_stop_list_continued_after_and_drops_both():
    i = read(
        "stop following the red car and the blue car",
        LABELLED,
        "follow car 1 and car 2 in a circle at 20 m",
    )
    assert i.mode == "stationary" and i.hold_position
    i = read(
        "stop following the red car, add the van",
        LABELLED,
        "follow car 1 and car 2 in a circle at 20 m",
    )
    assert groups(i) == {(("car2",), "circle"), (("car3",), "circle")}


def test_live_groups_of_untracked_targets_stay_out_of_an_edit():
    live = CARS_LIVE
    assert groups(read("the red car in a square", live, "follow the red car in a circle")) == {
        (("car1",), "square")
    }


@pytest.mark.parametrize(
    "text, want",
    [
        ("a line instead of the circle", {(("car1",), "line"), (("car2",), "square")}),
        (
            "the van too, same as car 2",
            {(("car1",), "circle"), (("car2",), "square"), (("car3",), "square")},
        ),
        (
            "Now car 3 too - give it car 1's shape.",
            {(("car1",), "circle"), (("car2",), "square"), (("car3",), "circle")},
        ),
        ("together in a circle", {(("car1", "car2"), "circle")}),
        ("one big circle", {(("car1", "car2"), "circle")}),
    ],
)
def test_edits_that_name_a_formation_or_copy_one(text, want):
    assert groups(read(text, LABELLED, TWO)) == want


def test_adding_a_target_beside_two_formations_says_which():
    assert "add" in refused("add the van", LABELLED, TWO).words


def test_dev15_follow_up_chain_findings():
    dragnet = (
        "Three suspects are attempting to escape. Form a circle like a coordinated police "
        "dragnet and track all three targets."
    )
    i = read(
        "now the first and the last car, each in its own v",
        LABELLED,
        dragnet,
        "Stop tracking all the targets.",
    )
    assert groups(i) == {(("car1",), "v"), (("car3",), "v")}
    two = "Track car 1 with a circle and car 2 with a square."
    for text in ("make it a square", "Change it to a cross.", "make that group a triangle"):
        refused(text, LABELLED, two)
    i = read(
        "put the blue car in a square too, and balance the groups",
        LABELLED,
        "Follow the white van in a line at 20 m.",
        "Add the red car in a circle.",
    )
    assert i.even_split and i.altitude == 20.0
    assert (
        "as well"
        in refused("and the forest as well", SAR, "Search the lake for the missing person.").words
    )
    i = read(
        "he went into the lake area and we lost him, search the lake now",
        SAR,
        "Search the forest for the missing person, then encircle the person when found.",
        "Track the missing person in a circle.",
        "Set the spacing to 5 m.",
    )
    assert i.mode == "search" and i.spacing == 5.0
    refused("the van too")
    refused("follow the bleu car and the grean one too", LABELLED, "Track the red car in a circle.")
    assert (
        "hospital"
        in refused(
            "could you have the drones follow the red car and also fly to the hospital"
        ).words
    )


def drones(i: Intent) -> dict[tuple[str, ...], int | None]:
    return {tuple(g.targets): g.drones for g in i.groups}


@pytest.mark.parametrize(
    "text, want",
    [
        (
            "Twelve on the red car in a circle and the rest on the van in a square.",
            {("car1",): 12, ("car3",): 12},
        ),
        ("Sixteen on the van (V), eight on car 2 (line).", {("car3",): 16, ("car2",): 8}),
        ("20 on car 1 and the remaining four on car 3, cubes.", {("car1",): 20, ("car3",): 4}),
        (
            "Half the swarm circles the van, the other half forms a line on car 1.",
            {("car3",): 12, ("car1",): 12},
        ),
        (
            "8 per car: circle on the red car, square on the blue, V on the van.",
            {("car1",): 8, ("car2",): 8, ("car3",): 8},
        ),
    ],
)
def test_drone_counts_without_the_word_drones(text, want):
    assert drones(read(text)) == want


def test_one_each_is_one_formation_each_and_a_lone_count_is_refused():
    i = read("Squares 6 m on a side on all three cars, one each.")
    assert all(g.drones is None for g in i.groups)
    refused("12 on the van")


@pytest.mark.parametrize(
    "text, want",
    [
        (
            "van: grid / red: v / blue: cross",
            {(("car3",), "grid"), (("car1",), "v"), (("car2",), "cross")},
        ),
        (
            "The red car you make circle, the blue car square, van is V.",
            {(("car1",), "circle"), (("car2",), "square"), (("car3",), "v")},
        ),
        ("Circle the red car and the blue car", {(("car1",), "circle"), (("car2",), "circle")}),
    ],
)
def test_a_bare_v_is_the_v_formation_and_a_leading_shape_verb_covers_the_list(text, want):
    assert groups(read(text)) == want


def test_probe_5d_regressions_of_the_new_rules():
    """Readings the first versions of this session's rules got wrong (probe 5d)."""
    red = "track the red car in a circle"
    for text in (
        "stop following the red car, another unit will take the van",
        "stop following the red car, I'll tell you when to take the van",
    ):
        i = read(text, LABELLED, red)
        assert i.mode == "stationary" and i.hold_position
    i = read(
        "stop following the red car; the blue car and the van keep going",
        LABELLED,
        "track all three cars in a circle",
    )
    assert {n for g in i.groups for n in g.target_names(CARS)} == {"car2", "car3"}
    assert "the van" in refused("stop tracking the red car. The van.", LABELLED, red).words
    two = "track the red car in a circle and the blue car in a square"
    for text in ("the blue car is stopping, hold", "the blue car pulled over, stop"):
        assert read(text, LABELLED, two).hold_position
    held = ("track the red car in a circle 5 m apart at 20 m", "hold position")
    for text in ("back off", "hold again", "the red car has stopped", "red car still there?"):
        with pytest.raises(IntentError):
            read(text, LABELLED, *held)
    assert read("back down to 10 m", LABELLED, *held).hold_position
    refused("back on the ground", LABELLED, *held)
    i = read(
        "every drone onto the blue car",
        LABELLED,
        "track the red car and the blue car in a circle 5 m apart at 20 m",
    )
    assert groups(i) == {(("car2",), "circle")} and (i.spacing, i.altitude) == (5.0, 20.0)
    assert groups(read("stay with the red car", LABELLED, red)) == {(("car1",), "circle")}
    assert groups(read("besides the red car, also follow the blue car")) == {
        (("car1",), "grid"),
        (("car2",), "grid"),
    }
    for text in ("continue without the van", "carry on minus the van", "skip the van"):
        i = read(text, LABELLED, "track all cars in a circle")
        assert {n for g in i.groups for n in g.target_names(CARS)} == {"car1", "car2"}
    assert groups(read("track all three cars, the red car left out")) == {
        (("car2",), "grid"),
        (("car3",), "grid"),
    }
    refused("track all cars bar one")
    for text in ("the van shouldn't be tracked anymore", "should the van be tracked?"):
        refused(text, LABELLED, "track the van and the red car in a circle")
    for text in ("add the van, which is the same colour as car 2", "I'd like the van added too"):
        refused(text, LABELLED, two)  # a description, not a copy: which formation?
    for text in ("one circle each", "single circles", "each in one circle"):
        assert len(read(text, LABELLED, two).groups) == 2
    for text in ("track the van at 10 m, at least", "track the van, min. spacing 2 m"):
        assert "bound" in str(refused(text))
    assert read("stop following, so much traffic", LABELLED, red).hold_position
    assert groups(
        read("Follow the blue car and the red car, the first with a V and the second with a line.")
    ) == {(("car2",), "v"), (("car1",), "line")}
    i = read("the first one a line, the next one a v", CARS_LIVE, two)
    assert groups(i) == {(("car1",), "line"), (("car2",), "v")}
    assert groups(read("add the van to the blue car's group", LABELLED, two)) == {
        (("car1",), "circle"),
        (("car2", "car3"), "square"),
    }
    assert read("track the van, the formation is 20 m wide, circle").formation_size.value_m == 20


@pytest.mark.parametrize(
    "text",
    [
        "search the forest excluding x < 50",
        "search the forest but skip x < 50",
        "search the forest other than y > 100",
        "search the forest, x < 50 already searched",
        "search the forest but not y > 100",
        "search the forest excluding within 30 m of (100, 80)",
        "search northern forest",
        "search the forest north",
    ],
)
def test_a_region_minus_a_part_or_a_compass_word_on_a_named_region_is_refused(text):
    """These searched exactly the part left out, or the whole forest (probe 5c)."""
    refused(text, SAR)


def test_region_shape_words_and_region_edits():
    i = read("search a square of 50 by 50 centred at (100,100)", SAR)
    assert i.on_detect == "circle" and i.search_region.bounds() == (75, 75, 125, 125)
    assert read("search a triangle: (0,0), (100,0), (50,80)", SAR).on_detect == "circle"
    for text in ("move the area 20 m south-west", "double the area", "use a box"):
        refused(text, SAR, "search the forest")
    refused("x > 100", SAR, "search within 30 m of (100,80)")
    assert read("x > 100", SAR, "search the forest").search_region.bounds() == (100, 0, 200, 150)
    assert read("search the forest north of y = 60", SAR).search_region.bounds() == (
        0,
        60,
        200,
        150,
    )


@pytest.mark.parametrize(
    "text, want_groups, want_alt",
    [
        ("no, I meant the blue car", {(("car2",), "circle")}, 20.0),
        ("no, a square", {(("car1",), "square")}, 20.0),
        ("scratch that, the blue car", {(("car2",), "circle")}, 20.0),
        ("correction, altitude three zero", {(("car1",), "circle")}, 30.0),
        ("sorry, I meant 40 feet", {(("car1",), "circle")}, 12.19),
    ],
)
def test_a_correction_of_the_previous_command(text, want_groups, want_alt):
    """'no, I meant the blue car' corrects the previous order in place (it was refused:
    nothing in the command itself to correct)."""
    i = read(text, LABELLED, "Track the red car in a circle at 20 m.")
    assert groups(i) == want_groups and i.altitude == pytest.approx(want_alt, abs=0.01)
    assert i.raw_text == text


def test_a_correction_of_a_relative_change_is_refused():
    e = refused("sorry, 10 m", LABELLED, "Track the red car in a circle at 20 m.", "climb 5 m")
    assert "10 m" in e.words  # applying "climb 5 m" again would double it: not redone
    refused("Make that 6 m.", LABELLED, "Track car 1 and car 3 in circles 4 m apart.")


PC2 = (
    "Follow the group of cars in a grid formation.",
    "One group forms a circle, one forms a square, and one forms a cross.",
)


@pytest.mark.parametrize(
    "text, want",
    [
        ("Drop the square.", {(("car1",), "circle"), (("car3",), "cross")}),
        ("now drop the circle group", {(("car2",), "square"), (("car3",), "cross")}),
        (
            "swap the square and the cross",
            {(("car1",), "circle"), (("car2",), "cross"), (("car3",), "square")},
        ),
        ("lose group two", {(("car1",), "circle"), (("car3",), "cross")}),
        ("lose the van", {(("car1",), "circle"), (("car2",), "square")}),
    ],
)
def test_groups_named_by_their_formation_or_lost(text, want):
    assert groups(read(text, LABELLED, *PC2)) == want


def test_counted_plural_shapes_and_counted_pronouns():
    i = read("break into three grids, same number of drones on each", LABELLED, PC2[0])
    assert len(i.groups) == 3 and i.even_split
    refused("Three squares on car 1 please.")
    i = read(
        "merge those two groups", LABELLED, "Track car 1 with a circle and car 2 with a square."
    )
    assert len(i.groups) == 1


def test_search_picked_up_again_and_misc_follow_ups():
    sar1 = "Search the forest for the missing person, then encircle the person when found."
    i = read("carry on with the search", SAR, sar1, "Stop and hover.")
    assert i.mode == "search" and i.search_region.bounds() == (0, 0, 200, 150)
    i = read("more low please, 4 meter from the ground", SAR, sar1)
    assert i.altitude == 4.0
    i = read(
        "shift the whole box 50 m east",
        SAR,
        "Search the region from (0, 0) to (100, 80) for the missing person.",
    )
    assert i.search_region.bounds() == (50, 0, 150, 80)
    assert read(
        "hold where you are until I say",
        LABELLED,
        "Track the white van in a square.",
    ).hold_position


def test_probe_5f_findings():
    """Silent readings of the second regression probe over this session's rules."""
    held = ("track the red car in a circle 5 m apart at 20 m", "hold position")
    for text in (
        "we lost the red car",
        "red car caught",
        "negative on the red car",
        "the red car, keep holding",
        "red car moving",
        "back away from the red car",
    ):
        with pytest.raises(IntentError):
            read(text, LABELLED, *held)
    assert groups(read("now the van", LABELLED, *held)) == {(("car3",), "circle")}
    circle = "track all cars in a circle"
    for text in (
        "everyone in a line but the van",
        "all but the van in a line",
        "everyone in a line, not the van",
        "everyone in a line except the van",
    ):
        i = read(text, LABELLED, circle)
        assert groups(i) == {(("car1",), "line"), (("car2",), "line"), (("car3",), "circle")}
    two = "track the red car in a circle and the blue car in a square"
    for text in (
        "everyone on the van, the red car stays",
        "every drone onto the van except the red car group",
    ):
        refused(text, LABELLED, two)
    i = read("stop following the red car, the van in a line", LABELLED, held[0])
    assert groups(i) == {(("car3",), "line")}
    assert groups(read("Circle the red car, the blue car and the van")) == {
        (("car1",), "circle"),
        (("car2",), "circle"),
        (("car3",), "circle"),
    }
    i = read("follow the van, same as car 1", LABELLED, held[0])
    assert groups(i) == {(("car3",), "circle")}
    for text in (
        "the van is being tracked",
        "the van has been followed",
        "should I track the van",
        "track the van at 10 m minimum",
        "keep within 30 m altitude, follow the van",
    ):
        refused(text)
    refused(
        "the van doesn't need following anymore",
        LABELLED,
        "track the red car in a circle and the van in a square",
    )
    assert read("Go up to 25 m.", LABELLED, "Follow car 2 in a cross.").altitude == 25.0
    for text in ("search the forest to the north", "search the forest, northern edge"):
        refused(text, SAR)
    assert groups(read("follow the first one in a circle, the second in a line")) == {
        (("car1",), "circle"),
        (("car2",), "line"),
    }
    refused("the rest on the van")


@pytest.mark.parametrize(
    "text, check",
    [
        (
            "Follow the second car and the third car, both with V formation, 3 meters distance, "
            "height 22 meters.",
            lambda i: (i.spacing, i.altitude) == (3.0, 22.0),
        ),
        (
            "Accompany the red car and the blue car, each one with a cross, "
            "in the altitude of 25 m.",
            lambda i: len(i.groups) == 2 and i.altitude == 25.0,
        ),
        (
            "Follow all the three cars, but every car his own group, formation grid, equal "
            "distribution of drones.",
            lambda i: len(i.groups) == 3 and i.even_split,
        ),
        (
            "I hope I'm not being a nuisance. I'd like the red one followed in a cross.",
            lambda i: groups(i) == {(("car1",), "cross")},
        ),
        ("Follow the red car in lines, balanced evenly. Thanks a million.", lambda i: i.even_split),
        (
            "Is it possible to have the swarm follow the red car in a spiral? "
            "If so, please go ahead.",
            lambda i: groups(i) == {(("car1",), "spiral")},
        ),
        (
            "Follow the van with a square of 15 meters of side.",
            lambda i: i.formation_size.value_m == 15.0,
        ),
        (
            "If it isn't too much to ask, squares on the red car and the van, and could you keep "
            "them spread five metres apart?",
            lambda i: i.spacing == 5.0,
        ),
    ],
)
def test_dev16_register_phrasings(text, check):
    assert check(read(text))


def test_dev16_register_phrasings_in_sar_and_follow_ups():
    i = read("search from x equals 250 to x equals 300 on the lake", SAR)
    assert i.search_region.bounds() == (250, 0, 300, 80)
    i = read(
        "search the polygon with corners (0, 0), (150, 0), (150, 100) and (40, 140). It "
        "follows the ridge line. Circle the person once found.",
        SAR,
    )
    assert i.search_region.kind == "polygon" and i.on_detect == "circle"
    assert (
        read(
            "Search in the lake, and if you find the man make the cube on him, high of 10 meter.",
            SAR,
        ).altitude
        == 10.0
    )
    grid = "Follow the group of cars in a grid formation."
    assert read("Now go down of 5 meters.", LABELLED, grid).altitude == 5.0
    assert (
        read(
            "Now change the formation in circle and the distance in 5 meters.", LABELLED, grid
        ).spacing
        == 5.0
    )
    refused("follow the car")


def test_dev15_dev16_silent_readings_fixed():
    i = read(
        "Would you follow only the blue car and the van, each in a triangle, and keep the "
        "red car out of it? Four metres between the drones."
    )
    assert groups(i) == {(("car2",), "triangle"), (("car3",), "triangle")}
    i = read("Follow the van with a formation at square, the drones at 6 metri one from the other.")
    assert (i.spacing, i.altitude) == (6.0, None)
    i = read(
        "The van let go, only the red car continue.", LABELLED, "Track car 1 and car 3 in circles."
    )
    assert groups(i) == {(("car1",), "circle")}
    refused(
        "the driver got out and is running - follow him",
        LABELLED,
        "Track the white van in a square.",
    )
    refused(
        "the other one gets a square",
        LABELLED,
        "Track the red car in a circle and the blue car in a line.",
    )
    refused("stop and keep following the red car", LABELLED, "Track the red car in a circle.")
    assert read(
        "If it's not too much trouble, could the drones kindly hover where they are for "
        "now? We'll continue after the break."
    ).hold_position


def test_probe_5g_corrections_are_only_plain_and_of_fresh_orders():
    """A correction redoes the previous order only when that order was fresh (or set an
    absolute value) and the correction names only a target, a formation or a valued role
    (probe 5g: stops, group edits and relative words were silently misapplied)."""
    two = "track the red car in a circle and the blue car in a square"
    refused("no, I meant the blue car", LABELLED, two, "stop following the red car")
    refused("no, I meant the blue car", LABELLED, two, "make the red car's group a line")
    red = "track the red car in a circle at 20 m"
    for text in (
        "no, 10 m higher",
        "sorry, the van has stopped",
        "no, the van is the suspect",
        "sorry, I meant a bigger circle",
        "no, I meant a 10 m circle",
    ):
        refused(text, LABELLED, red)
    refused("sorry, 8 m", LABELLED, "track the red car in a circle 5 m apart at 20 m")
    i = read(
        "sorry, I meant 40 feet",
        LABELLED,
        "Follow the group of cars in a grid formation.",
        "Set the altitude to 40 m.",
    )
    assert i.altitude == pytest.approx(12.19, abs=0.01)
    i = read("The car number two, please follow with formation V, no, sorry, formation line.")
    assert groups(i) == {(("car2",), "line")}


def test_probe_5g_other_findings():
    sar = "search the forest for the missing person"
    for text in ("carry on with the search later", "the other team will carry on with the search"):
        refused(text, SAR, sar, "stop")
    assert read("carry on with the search", SAR, sar, "stop").mode == "search"
    two = "track the red car in a circle and the blue car in a square"
    for text in (
        "we might lose the blue car",
        "we lose the blue car at the tunnel",
        "drop the square and make the circle a line",
    ):
        refused(text, LABELLED, two)
    assert groups(read("lose the blue car", LABELLED, two)) == {(("car1",), "circle")}
    assert read("keep following until I say stop", LABELLED, "track the red car").mode == "track"
    refused("track the red car, stay 20 m from the ground station")
    refused("search the lake, rectangle formation", SAR)
    pair = "track the red car and the blue car"
    refused("follow those two and the van", LABELLED, pair)
    refused("the three of them in a circle", LABELLED, pair)
    assert len(read("merge those two", LABELLED, pair).groups) == 1


@pytest.mark.parametrize(
    "text, want",
    [
        (
            "Blue: square. Everything else: circle.",
            {(("car2",), "square"), (("car1",), "circle"), (("car3",), "circle")},
        ),
        (
            "Red gets the spiral, blue the cube, the van the cross.",
            {(("car1",), "spiral"), (("car2",), "cube"), (("car3",), "cross")},
        ),
        ("Red Two: follow the van", {(("car3",), "grid")}),
    ],
)
def test_bare_colour_names_and_call_signs(text, want):
    assert groups(read(text)) == want


def test_dev17_counts_and_sizes():
    i = read("Car 1 gets eighteen drones, car 3 gets six, both in grids.")
    assert drones(i) == {("car1",): 18, ("car3",): 6}
    i = read("Red car in a V with nine drones and the van in a line with fifteen; spacing .75 m.")
    assert drones(i) == {("car1",): 9, ("car3",): 15}
    i = read("Twelve drones on the red car in a circle, a dozen on the blue in a square.")
    assert drones(i) == {("car1",): 12, ("car2",): 12}
    assert read("Triangle on each car, sides of 9 m.").formation_size.value_m == 9.0
    refused("follow car 1 with 12")
    i = read(
        "Also the red car, in a sphere, same spacing.",
        LABELLED,
        "Track car 2 with a V, spacing 3 m.",
    )
    assert i.spacing == 3.0 and len(i.groups) == 2


def test_probe_5h_regressions_of_the_newest_rules():
    refused("drop 2", LABELLED, "track car 1, car 2 and car 3")
    red = "track the red car at 20 m"
    for text in (
        "twice as high as the bridge",
        "about twice as high",
        "twice as high?",
        "correction, the van at 25 m",
        "sorry, 2",
    ):
        refused(text, LABELLED, red)
    assert read("twice as high", LABELLED, red).altitude == 40.0
    for text in (
        "three of them in a circle",
        "go ahead of the van",
        "track the red car from a 30 m distance",
        "track the red car, keep 20 m distance",
        "track the red car in a box in the air",
    ):
        refused(text)
    i = read("every one of the three in a circle", LABELLED, "track car 1 and car 2")
    assert {n for g in i.groups for n in g.target_names(CARS)} == set(CARS)
    refused("for the three groups: circle and square, in that order", CARS_LIVE)
    assert (
        read("keep your current spot in the circle", LABELLED, "track the red car in a circle").mode
        == "track"
    )
    refused("sorry, the van", LABELLED, "track the red car and the blue car in a circle")
    refused("drop the car", LABELLED, "track the van")
    refused("search the forest and form a rectangle when found", SAR)
    refused("follow the van, same as car 2", LABELLED, "track the red car in a circle")


def test_joins_a_formation_and_splits_the_tracked():
    both = "Track car 1 and car 2 together in one circle."
    assert groups(read("the van joins that circle now", LABELLED, both)) == {
        (("car1", "car2", "car3"), "circle")
    }
    assert groups(read("split them up, each car its own circle", LABELLED, both)) == {
        (("car1",), "circle"),
        (("car2",), "circle"),
    }
    refused("Set down on the roof of the white van.")


def test_dev10_dev14_polite_and_nonnative_phrasings():
    i = read(
        "Apologies for the delay, the briefing ran forty minutes over. Please track the white "
        "van in a cross formation, two metres apart."
    )
    assert groups(i) == {(("car3",), "cross")}
    i = read(
        "The white van's driver keeps changing lanes, so a line might be easier than a "
        "circle. Would you follow the van in a line, please?"
    )
    assert groups(i) == {(("car3",), "line")}
    assert read("Stay where you are now, all drones, don't go nowhere until I say.").hold_position
    assert read("Make a square and hold it there, don't chase nothing.").formation == "square"
    i = read(
        "Would it be possible to search the western half of the lake? The eastern half has "
        "already been checked by the boat crew. A circle when you find him, please.",
        SAR,
    )
    assert i.search_region.bounds() == (250, 0, 300, 80)
    i = read("Could you stick with the van in a tight line, one and a half metres spacing?")
    assert i.spacing == 1.5
    i = read(
        "Go more high with ten meter, please.",
        LABELLED,
        "Track the white van in a line at 20 m altitude.",
    )
    assert i.altitude == 30.0


def test_probe_5i_regressions():
    assert groups(read("Red: follow the van")) == {(("car3",), "grid")}
    assert groups(read("Blue: track the red car")) == {(("car1",), "grid")}
    refused("track the red car with all 24 drones and the blue car with 10")
    i = read("follow the van, same spacing", LABELLED, "track the red car at 20 m, 5 m apart")
    assert (i.spacing, i.altitude) == (5.0, 20.0)
    for text in ("the other two", "the other two as well"):
        refused(text, LABELLED, "track the red car and the van")
    t = "track the red car in a circle and the van in a line"
    for text in (
        "drop the van, the blue car joins the circle",
        "if the blue car shows up, it joins the circle",
    ):
        refused(text, LABELLED, t)
    i = read("track them all, each car its own circle", LABELLED, "track the red car")
    assert len(i.groups) == 3
    for text in ("continue the search later", "resume the search tomorrow"):
        refused(text, SAR, "search the forest", "stop")
    assert read("the van is parked on the roof of the garage, follow it").groups


def test_no_tracking_no_searching_and_what_i_meant():
    assert read("No tracking, no searching: just make a square and stay there.").formation == (
        "square"
    )
    i = read("What I actually meant was: a spiral on the blue car, 3 m spacing.")
    assert groups(i) == {(("car2",), "spiral")} and i.spacing == 3.0
    i = read(
        "Make more big the distance, 4 meter.",
        LABELLED,
        "Follow the group of cars in a grid formation.",
    )
    assert i.spacing == 4.0


def test_probe_5j_regressions():
    pair = "track the red car and the van"
    for text in (
        "track them both, each car its own circle",
        "split them all up, each car its own circle",
    ):
        assert groups(read(text, LABELLED, pair)) == {(("car1",), "circle"), (("car3",), "circle")}
    assert groups(read("Red: circle the van")) == {(("car3",), "circle")}
    assert groups(read("Red: circle.")) == {(("car1",), "circle")}
    red = "track the red car in a circle at 20 m, 5 m apart"
    i = read("follow the van at the same time", LABELLED, red)
    assert {n for g in i.groups for n in g.targets} == {"car1", "car3"}
    refused("the other two in the same circle", LABELLED, "track the red car in a circle")
    assert groups(
        read("the van is on the roof of the car park, follow it", LABELLED, "track the red car")
    ) == {(("car3",), "grid")}
    t = "track the red car in a circle and the van in a line"
    i = read("the blue car joins the circle, 5 m apart", LABELLED, t)
    assert i.spacing == 5.0 and (("car1", "car2"), "circle") in groups(i)
    assert read("resume the search after all", SAR, "search the forest", "stop").mode == "search"


def test_all_of_them_keep_the_spacing_and_a_comma_before_let_go():
    t = "track the red car in a circle and the van in a line"
    i = read("all of them higher", LABELLED, t)
    assert groups(i) == {(("car1",), "circle"), (("car3",), "line")} and i.altitude == 15.0
    i = read(
        "follow the van and keep the spacing", LABELLED, "track the red car at 20 m, 5 m apart"
    )
    assert (i.spacing, i.altitude) == (5.0, 20.0)
    i = read("the van, let go", LABELLED, "track all three cars in circles")
    assert groups(i) == {(("car1",), "circle"), (("car2",), "circle")}


def test_join_a_target_to_a_formation():
    t = "track the red car in a circle and the van in a line"
    for text in ("join the blue car to the circle", "put the blue car into the circle"):
        assert groups(read(text, LABELLED, t)) == {
            (("car1", "car2"), "circle"),
            (("car3",), "line"),
        }
    assert groups(read("move the circle to the blue car", LABELLED, t)) == {
        (("car2",), "circle"),
        (("car3",), "line"),
    }


def test_probe_5k_regressions():
    two = "follow the red car in a circle and the blue car in a square"
    assert groups(read("follow both of them", LABELLED, two)) == {
        (("car1",), "circle"),
        (("car2",), "square"),
    }
    assert (
        len(read("follow both of them", LABELLED, "follow the red car and the blue car").groups)
        == 2
    )
    rbv = "follow the red car, the blue car and the van"
    refused("the van, out, and the red car, out", LABELLED, rbv)
    assert groups(read("follow the van, let go", LABELLED, rbv)) == {(("car3",), "grid")}
    refused("the van, let's go", LABELLED, rbv)
    refused("the van, let go. the red car higher", LABELLED, rbv)
    assert groups(read("let's follow the van", LABELLED, rbv)) == {(("car3",), "grid")}


def test_session6_left_findings():
    three = "follow all three cars, each in a circle"
    assert groups(read(three, LABELLED)) == {
        (("car1",), "circle"),
        (("car2",), "circle"),
        (("car3",), "circle"),
    }
    assert len(read("follow all of the cars each in a circle", LABELLED).groups) == 3
    # a list of tracked targets before a comma and drop words that end the command
    for text in ("the red car, the van, gone", "the red car and the van, done."):
        assert groups(read(text, LABELLED, three)) == {(("car2",), "circle")}
    # "..., out" after a target: dropped, or the radio sign-off? refused
    refused("the van, out", LABELLED, three)
    refused("the red car, the van, out", LABELLED, three)
    # some of several targets, unnamed
    for text in ("follow one of the three cars", "two of the cars in a line"):
        refused(text, LABELLED)
    assert len(read("follow each one of the cars in a circle", LABELLED).groups) == 3
    # the whole swarm given to one of several groups
    refused("Circle on car 1 with all 24 drones and a square on car 2", LABELLED)
    assert len(read("use all 24 drones: circle on car 1, a square on car 2", LABELLED).groups) == 2


def test_session6_silent_readings_of_the_new_sets():
    box = "Search x from 0 to 100 and y from 0 to 80 for the missing person."
    i = read("Cut off the eastern half.", SAR, box)
    assert i.search_region.bounds() == (0.0, 0.0, 50.0, 80.0)
    i = read("skip the western third", SAR, box)
    assert i.search_region.bounds()[0] == pytest.approx(100 / 3)
    for text in ("skip the north-east quarter", "exclude the NE quarter"):
        refused(text, SAR, box)  # it read the quarter itself
    refused("Search the forest for the missing dog.", SAR)
    assert read("search the forest for the boy", SAR).mode == "search"
    refused("Excuse me, is the missing person still inside the forest, do you think?", SAR)
    refused(
        "Would you please follow the white van in a circle - actually a square would be "
        "lovely too, whichever you prefer.",
        LABELLED,
    )
    for text in (
        "Track car 1 and car 2, one V between them.",  # car 2 in the default grid
        "Track the first and second cars with one V between them.",
        "track car 1 and car 2 with one square",
    ):
        assert len(read(text, LABELLED).groups) == 1, text
    assert len(read("track car 1 and car 2 with one circle each", LABELLED).groups) == 2
    assert len(read("Three cars, drones divide equal, each car one grid.", LABELLED).groups) == 3
    i = read("three suspects; a circle dragnet tracking every one of them", LABELLED)
    assert i.groups[0].all_targets


@pytest.mark.parametrize(
    ("text", "bounds"),
    [
        ("search 150 x 100 from origin pls", (0, 0, 150, 100)),
        ("Search a 0.2 km x 0.2 km square centred on (150, 100).", (50, 0, 250, 200)),
        (
            "Search a 1000 ft by 500 ft rectangle whose south-west corner sits on the origin.",
            (0, 0, 304.8, 152.4),
        ),
        ("search a square 80 metres on each side, centred on (150, 100)", (110, 60, 190, 140)),
        ("Search the diamond (100,0), (200,75), (100,150), (0,75).", (0, 0, 200, 150)),
        ("just the northern quarter of the lake, search it", (250, 60, 350, 80)),
        ("Search the forest's north-west quadrant.", (0, 75, 100, 150)),
    ],
)
def test_session6_region_notations(text, bounds):
    assert read(text, SAR).search_region.bounds() == pytest.approx(bounds)


@pytest.mark.parametrize(
    ("text", "centre", "radius"),
    [
        ("Search a circle 80 m across centred on (150, 120).", (150, 120), 40),
        ("Search 40 yd around (100, 100).", (100, 100), 36.576),
        ("Search around the point (100, 50) out to 50 metres.", (100, 50), 50),
        ("Search a circle of radius 25 m around (320, 50).", (320, 50), 25),
    ],
)
def test_session6_circles(text, centre, radius):
    x0, y0, x1, y1 = read(text, SAR).search_region.bounds()
    assert ((x0 + x1) / 2, (y0 + y1) / 2) == pytest.approx(centre)
    assert (x1 - x0) / 2 == pytest.approx(radius, rel=0.01)


def test_session6_regions_refused():
    refused("Search the pentagon (0, 0), (100, 0), (120, 80).", SAR)
    refused("Search the forest minus the clearing in the middle, the 30 m around (100, 75).", SAR)
    refused("search a 100 by 80 box 40 around (100, 50)", SAR)


def test_session6_region_edits():
    box = "Search x from 0 to 100 and y from 0 to 80 for the missing person."
    forest = "Search the forest for the missing person, then encircle the person when found."
    for text, bounds in [
        ("Extend it north to y = 150.", (0, 0, 100, 150)),
        ("Extend east by 50.", (0, 0, 150, 80)),
        ("extend it 50 m east", (0, 0, 150, 80)),
    ]:
        assert read(text, SAR, box).search_region.bounds() == pytest.approx(bounds), text
    for text, bounds in [
        ("Push the box out 50 m on every side.", (-50, -50, 250, 200)),
        ("Shrink the box by 25 m on each side.", (25, 25, 175, 125)),
    ]:
        assert read(text, SAR, forest).search_region.bounds() == pytest.approx(bounds), text
    refused("Shrink the box by 80 m on each side.", SAR, forest)


def test_session6_a_region_alone_and_the_person_found():
    i = read("Between x = 60 and x = 110 in the forest, please, with the drones 4 m apart.", SAR)
    assert i.mode == "search" and i.search_region.bounds() == (60, 0, 110, 150)
    i = read("Northings 40 to 120, eastings 20 to 180 - that's your box, go.", SAR)
    assert i.mode == "search" and i.search_region.bounds() == (20, 40, 180, 120)
    i = read(
        "the north-east quarter of the forest, please, and a triangle around them if found", SAR
    )
    assert i.on_detect == "triangle"
    for text in ("hover over the lake", "form a line over the forest", "go to the lake"):
        refused(text, SAR)
    assert read("could the drones look over the lake for my dad?", SAR).mode == "search"
    forest = "Search the forest for the missing person, then encircle the person when found."
    for text in ("Got him. Circle him now.", "found him, circle the person now"):
        i = read(text, SAR, forest)
        assert i.mode == "track" and i.groups[0].formation == "circle", text
    for text in ("a square around her", "circle him when found"):
        assert read(text, SAR, forest).mode == "search", text
    cube = "Search the forest for the missing person and form a cube around them once found."
    i = read("Actually ring him instead of the cube.", SAR, cube)
    assert (i.mode, i.on_detect) == ("search", "circle")


def test_session6_more_region_notations_and_detection_words():
    for text, bounds in [
        ("Search 400 by 200 m, bottom-left corner at (-100, -100).", (-100, -100, 300, 100)),
        ("Set search region: centre (60, 40), width 40, height 30.", (40, 25, 80, 55)),
    ]:
        assert read(text, SAR).search_region.bounds() == pytest.approx(bounds), text
    i = read("Explore the forest until someone spots the missing person, then a cube.", SAR)
    assert (i.mode, i.on_detect) == ("search", "cube")
    forest = "Search the forest for the missing person, then encircle the person when found."
    assert read("Spread them to 6 m apart.", SAR, forest).spacing == 6.0


def test_session6_chatter_and_polite_formulas():
    i = read(
        "We've been walking the path since six this morning and we're exhausted. Please "
        "could the drones scan the woods for him? He's 74 and has a bad hip.",
        SAR,
    )
    assert i.mode == "search"
    for text in (
        "Follow the van. I want 20.",
        "Follow the van. It's 20.",
        "Could you follow the red car in a square please? I was thinking 6, but whatever.",
    ):
        refused(text, LABELLED)
    i = read(
        "Sorry, first week here. Could the drones follow the blue car? A square would be "
        "good I think. Sorry if that's not how you say it.",
        LABELLED,
    )
    assert groups(i) == {(("car2",), "square")}  # "first week" is no car 1
    i = read("I would be most grateful if you could follow the van in a spiral.", LABELLED)
    assert groups(i) == {(("car3",), "spiral")}


def test_session6_probe_findings():
    for text in (
        "the lake is off limits",
        "the lake is clear",
        "to the lake",
        "take the drones over to the lake",
        "above the forest at 40 m",
        "circle 40 m around (100, 50)",
        "um, where is the person?",
    ):
        refused(text, SAR)
    refused("where is the red car?", LABELLED)
    forest = "Search the forest for the missing person, then encircle the person when found."
    for text in ("Got him? circle him.", "have you found him? circle him"):
        assert read(text, SAR, forest).mode == "search", text
    try:  # "push" may move the box; it must not move one side out
        i = read("push the box 30 m north", SAR, forest)
        assert i.search_region.bounds() != (0, 0, 200, 180)
    except IntentError:
        pass
    i = read("track car 1 and car 2 in a circle and car 3 with one V", LABELLED)
    assert groups(i) == {(("car1",), "circle"), (("car2",), "circle"), (("car3",), "v")}
    assert len(read("track car 1 and car 2, one circle, 5 m radius", LABELLED).groups) == 1
    n = len(read("track car 2 and car 3, one circle between the two of them", LABELLED).groups)
    assert n == 1
    i = read("track car 1 and car 2, each car in a circle", LABELLED)
    assert groups(i) == {(("car1",), "circle"), (("car2",), "circle")}
    assert len(read("track all three cars in a line, and each car at 20 m", LABELLED).groups) == 1
    i = read("Put a square on each of the two cars and a circle on the van.", LABELLED)
    assert len(i.groups) == 3
    for text in (
        "search within 60 m of (100, 50), the western half",  # crashed (not simple)
        "search 40 m around (100, 50), drop the southern half",
    ):
        assert read(text, SAR).search_region.kind == "polygon"
    for text in (
        "search the forest for the person walking a dog",
        "the dog walker, search the forest",
    ):
        assert read(text, SAR).mode == "search"
    assert read("search the forest; other than that, 10 m spacing", SAR).spacing == 10.0
    assert read("look all over the forest", SAR).search_target is None


@pytest.mark.parametrize(
    "text",
    [
        "circle for one group, square for another, cross for the third",
        "circle for one group, square for another, cross for the third, in that order.",
        "a circle, a square and a cross, one per group",
        "I want three different shapes now, a circle, a square and a cross, one per group.",
        "each group its own shape - circle, then square, then cross",
        "each group its own shape: circle, square, cross",
    ],
)
def test_session6_shape_lists_over_the_live_groups(text):
    i = read(text, CARS_LIVE, "Follow the group of cars in a grid formation.")
    assert groups(i) == {(("car1",), "circle"), (("car2",), "square"), (("car3",), "cross")}


def test_session6_shape_lists_must_match_the_groups():
    after = "Follow the group of cars in a grid formation."
    refused("each group its own shape: circle, square", CARS_LIVE, after)
    refused("a circle and a square, one per group", CARS_LIVE, after)


def test_session6_colour_pairs_middle_car_swarm_split_and_leave_alone():
    for text in (
        "red: triangle / blue: spiral / white: cross",
        "red: triangle, blue: spiral, white: cross",
    ):
        i = read(text, LABELLED)
        assert groups(i) == {(("car1",), "triangle"), (("car2",), "spiral"), (("car3",), "cross")}
    assert groups(read("Red: circle the van", LABELLED)) == {(("car3",), "circle")}
    i = read("Track them like this: the middle car in a cross, the last car in a circle.", LABELLED)
    assert groups(i) == {(("car2",), "cross"), (("car3",), "circle")}
    i = read("Split 24 drones equally over the red and blue cars, squares for both.", LABELLED)
    assert i.even_split and [g.drones for g in i.groups] == [None, None]
    refused("Split 20 drones equally over the red and blue cars", LABELLED)
    i = read("Track both cars but leave the van alone.", LABELLED)
    assert {n for g in i.groups for n in g.targets} == {"car1", "car2"}


def test_session6_polite_and_non_native_registers():
    live = "Follow the group of cars in a grid formation."
    i = read(
        "Now, if you'd be so kind, one group could do a spiral, one a grid and the last a sphere.",
        CARS_LIVE,
    )
    assert groups(i) == {(("car1",), "spiral"), (("car2",), "grid"), (("car3",), "sphere")}
    i = read(
        "could one of the groups form a circle, one a square, and the last one a cross?",
        CARS_LIVE,
        live,
    )
    assert groups(i) == {(("car1",), "circle"), (("car2",), "square"), (("car3",), "cross")}
    i = read(
        "the red car and the white van, the former in a triangle and the latter in a line", LABELLED
    )
    assert groups(i) == {(("car1",), "triangle"), (("car3",), "line")}
    refused("the former in a line", LABELLED)
    i = read(
        "Let us consider two targets, the blue car and the red car. Track them in a line.", LABELLED
    )
    assert {n for g in i.groups for n in g.targets} == {"car1", "car2"}
    assert groups(read("follow the van in a quadrate formation", LABELLED)) == {
        (("car3",), "square")
    }
    assert groups(read("follow the white camionette in a triangle", LABELLED)) == {
        (("car3",), "triangle")
    }
    assert read(
        "put a square round each of the three cars, would you? Spread them equally.", LABELLED
    ).even_split
    i = read(
        "Three suspect try to escape. Make a circle like a police dragnet and follow all "
        "three target.",
        LABELLED,
    )
    assert i.groups[0].all_targets
    assert read("the eight drones search the lake", SAR).mode == "search"
    refused("the five drones search the lake", SAR)


def test_session6_collective_nouns_reform_and_its_car():
    for text in (
        "grid pattern over the vehicle group, follow them.",
        "put the drones on the lot of them in a grid and keep following.",
    ):
        assert read(text, LABELLED).groups[0].all_targets, text
    i = read("Reform. Group one a ring, group two a square, group three a cross.", LABELLED)
    assert groups(i) == {(("car1",), "circle"), (("car2",), "square"), (("car3",), "cross")}
    refused("reform group 2 into a square", LABELLED)
    assert groups(read("Group 3 follows its car in a V.", CARS_LIVE)) == {(("car3",), "v")}
    refused(
        "16 drones on the red car and the other 8 on the blue one, both groups in a grid, "
        "each following its car.",
        LABELLED,
    )  # (it tracked the van too)


def test_session6_together_among_group_refs_and_colour_lists():
    i = read(
        "Group one and group three make together one circle, group two make a square.", CARS_LIVE
    )
    assert groups(i) == {(("car1", "car3"), "circle"), (("car2",), "square")}
    i = read("group 1 a circle, group 2 and group 3 together a square", CARS_LIVE)
    assert groups(i) == {(("car1",), "circle"), (("car2", "car3"), "square")}
    # "red, blue and the van": three targets (it lost the van, read as a "blue van")
    try:
        i = read("Red, blue and the van, each followed by its own grid, 3 m spacing.", LABELLED)
        assert len(i.groups) == 3
    except IntentError:
        pass
    assert len(read("The red and the white car follow together, one line.", LABELLED).groups) == 1


def test_session6_dev24_silent_readings():
    grid = "Follow the group of cars in a grid formation."
    assert groups(read("Only the blue car now, and as a circle.", LABELLED, grid)) == {
        (("car2",), "circle")
    }  # (it split the convoy and kept the others in grids)
    i = read("only car 3 now, in a square", LABELLED, "Track car 1 and car 3 in circles, 6 m apart")
    assert groups(i) == {(("car3",), "square")} and i.spacing == 6.0
    for text in ("Fold the blue car into that same circle.", "bring the blue car into the circle"):
        assert groups(read(text, LABELLED, "Track car 1 in a circle.")) == {
            (("car1", "car2"), "circle")
        }, text
    circles = "Track car 1 and car 3 in circles, 6 m apart."
    refused("Loosen the circles a little.", LABELLED, circles)  # (it changed nothing)
    assert read("loosen the spacing to 8 m", LABELLED, circles).spacing == 8.0


def test_session6_probe_7_findings():
    for text in ("follow the lot", "park the drones in the lot"):  # (an IndexError)
        try:
            read(text, LABELLED)
        except IntentError:
            pass
    assert groups(read("follow the red car, the lot of them in a circle", LABELLED)) == {
        (("car1",), "circle")
    }
    for text in (
        "Search the forest at 30 m. It's too high, twenty is better.",
        "Search the forest. He is wearing a white shirt. It's easy to see from thirty up.",
    ):
        refused(text, SAR)  # a story sentence with a value in it is no story
    for text in (
        "24 drones equally on the red car and 8 on the van",
        "follow both cars but leave the van in a line",
    ):
        refused(text, LABELLED)
    for text in (
        "search the forest for the hiker's backpack",
        "search the forest for the car of the missing hiker",
        "search the lake for the missing boat",
        "the forest, missing dog",
    ):
        refused(text, SAR)
    for text in (
        "search the forest for the dog walker",
        "search the forest for a man in a red jacket",
    ):
        assert read(text, SAR).mode == "search", text
    refused("group 3 follows its car", CARS_LIVE, "follow the red car")
    assert read("follow the motor of the red car", LABELLED).groups[0].targets == ["car1"]
    i = read(
        "Pull them two metres closer together.",
        LABELLED,
        "Track car 1 and car 3 in circles, 6 m apart.",
    )
    assert i.spacing == 4.0
    refused("bring them 2 m closer", LABELLED, "Track car 1 and car 3 in circles, 6 m apart.")
    i = read("Flip the two shapes.", LABELLED, "Track car 1 in a circle and car 2 in a square.")
    assert groups(i) == {(("car1",), "square"), (("car2",), "circle")}
    i = read(
        "Share the drones out equally between the three.",
        LABELLED,
        "Track car 1, car 2 and car 3 in grids.",
    )
    assert i.even_split
    forest = "Search the forest for the missing person, then encircle the person when found."
    assert read("Push the east edge out to x = 320.", SAR, forest).search_region.bounds() == (
        0,
        0,
        320,
        150,
    )
    assert read("Folow the convoi in a V", LABELLED).groups[0].all_targets
    assert (
        read("duble the spaceing", LABELLED, "Track car 1 and car 2 in circles, 4 m apart.").spacing
        == 8.0
    )


def test_session6_replace_with_and_no_no_i_meant():
    two = "Track car 1 in a circle and car 2 in a square."
    for text in ("Replace the red car with the van.", "swap the red car for the van"):
        assert groups(read(text, LABELLED, two)) == {(("car2",), "square"), (("car3",), "circle")}
    assert groups(read("swap the red car and the blue car", LABELLED, two)) == {
        (("car1",), "square"),
        (("car2",), "circle"),
    }
    refused("Replace the red car with the van.", LABELLED)  # nothing tracked
    i = read(
        "No no, I meant the blue car.", LABELLED, "Track the red car in a circle at 10 m altitude."
    )
    assert groups(i) == {(("car2",), "circle")} and i.altitude == 10.0


def test_session6_probe_8_findings():
    two = "Track the red car in a circle and the blue car in a square."
    for text, want in [
        ("just the red car changes to a line", {(("car1",), "line"), (("car2",), "square")}),
        ("only the blue car gets a circle", {(("car1",), "circle"), (("car2",), "circle")}),
        (
            "only the red car's formation changes to a line",
            {(("car1",), "line"), (("car2",), "square")},
        ),
    ]:
        assert groups(read(text, LABELLED, two)) == want, text  # (it dropped the other car)
    refused("only the red car gets 5 m spacing", LABELLED, two)
    c3 = "Track the red car in a circle, 3 m apart."
    refused("stay 2 m further apart from the car", LABELLED, c3)
    for text in (
        "flip the shapes upside down",
        "reverse the formations so they point the other way",
    ):
        refused(text, LABELLED, two)
    i = read(
        "share the drones equally between the three",
        LABELLED,
        "track the three cars in circles, 12 drones on the red car",
    )
    assert i.even_split and all(g.drones is None for g in i.groups)


def test_session6_group_announcements_and_modal_requests():
    i = read(
        "I'd like two separate groups: one on the red car and one on the white van. "
        "Squares for both.",
        LABELLED,
    )
    assert groups(i) == {(("car1",), "square"), (("car3",), "square")}
    assert all(g.drones is None for g in i.groups)  # ("one on the red car" is no drone count)
    i = read("Could the van have the spiral, please, and the two cars a cross each?", LABELLED)
    assert groups(i) == {(("car3",), "spiral"), (("car1",), "cross"), (("car2",), "cross")}
    refused("Attend the blue car", LABELLED)


def test_session6_margins_and_side_strips():
    for text, bounds in [
        ("Search the lake plus a 20 m margin on every side of it.", (230, -20, 370, 100)),
        ("Just the eastern 40 m of the forest, search it thoroughly.", (160, 0, 200, 150)),
        ("search the northern 30 m of the lake", (250, 50, 350, 80)),
    ]:
        assert read(text, SAR).search_region.bounds() == pytest.approx(bounds), text
    refused("search the eastern 400 m of the forest", SAR)


def test_session6_edges_moved_in_or_out():
    lake = "Search the lake for the missing person."
    box = "Search the region from (0, 0) to (100, 80) for the missing person."
    assert read("cut the north edge down to y = 40", SAR, lake).search_region.bounds() == (
        250,
        0,
        350,
        40,
    )
    for text, bounds in [
        ("Move the east edge to x = 150.", (0, 0, 150, 80)),
        ("move the east edge to x = 50", (0, 0, 50, 80)),
        ("also push the north edge to 100", (0, 0, 100, 100)),
    ]:
        assert read(text, SAR, box).search_region.bounds() == bounds, text
    refused("move the east edge to x = -10", SAR, box)
    refused("push the north edge out to y = 50", SAR, box)  # "out" cannot shrink it


def test_session6_probe_9_findings():
    t2 = "track the red car in a circle and the blue car in a line"
    i = read("flip the shapes and go 5 m higher", LABELLED, t2)  # (the flip was lost)
    assert groups(i) == {(("car1",), "line"), (("car2",), "circle")} and i.altitude == 15.0
    assert len(read("flip the shapes please", LABELLED, t2).groups) == 2
    refused("flip the shapes upside down", LABELLED, t2)
    for text in ("can the van get away", "could the van get lost", "can the van take off"):
        refused(text, LABELLED)
    refused("replace the red car with the van's shape", LABELLED, t2)
    refused("replace the red car with the van and the blue car with the red car", LABELLED, t2)
    i = read("twenty three on the red car and one on the van", LABELLED)
    assert sorted(g.drones for g in i.groups) == [1, 23]
    assert (
        read(
            "5 m further apart from each other", LABELLED, "follow the red car in a circle"
        ).spacing
        == 7.0
    )
    t3 = "follow the red car in a circle, the blue car in a line and the van in a triangle"
    assert groups(read("only the blue car, thanks", LABELLED, t3)) == {(("car2",), "line")}


def test_session6_enumeration_markers_and_spacing_tails():
    g = "Follow the group of cars in a grid formation."
    for text in (
        "Change of shapes: circle for one group, square for another, and a cross for the last one.",
        "I'd like one group in a circle, one in a square and the remaining group in a cross.",
    ):
        i = read(text, CARS_LIVE, g)
        assert groups(i) == {(("car1",), "circle"), (("car2",), "square"), (("car3",), "cross")}
    assert read("tighten it up to 1 m spacing", LABELLED, g).spacing == 1.0
    i = read("Search inside the four-sided area (10,0), (160,0), (160,90), (10,130).", SAR)
    assert i.search_region.kind == "polygon"
    refused("Search inside the five-sided area (10,0), (160,0), (160,90), (10,130).", SAR)


def test_session6_the_whole_swarm_by_its_count():
    i = read("All eight drones onto the missing person, ring formation, 15 m up.", SAR)
    assert (i.mode, i.altitude) == ("track", 15.0)
    assert groups(read("All 24 on the blue car, in a circle.", LABELLED)) == {(("car2",), "circle")}
    refused("all 24 on the red car and a square on the van", LABELLED)


def test_session6_probe_10_findings():
    forest = "search the forest"
    for text in (
        "cut the north edge down to y = 200",  # (it grew the region)
        "bring the north edge in to y = 200",
        "pull the east edge back to x = 300",
        "move the north edge out to y = 100",  # (it shrank it)
    ):
        refused(text, SAR, forest)
    for text in (
        "search the lake with a 20 m margin on the east side",
        "search the lake with a 2 m margin of error",
        "search north 40 m of the lake",
    ):
        refused(text, SAR)
    refused(
        "flip the shapes vertically", LABELLED, "circle the red car and a square around the van"
    )
    i = read("one drone on the red car, one on the van and the rest on the blue car", LABELLED)
    assert sorted(g.drones for g in i.groups) == [1, 1, 22]
    refused("one drone on the red car and one on the van", LABELLED)
    i = read("one on the red car and the rest on the van", LABELLED)
    assert sorted(g.drones for g in i.groups) == [1, 23]


@pytest.mark.parametrize(
    ("text", "want", "spacing", "altitude"),
    [
        ("target=car2 formation=line spacing=1.5m alt=8m", {(("car2",), "line")}, 1.5, 8.0),
        (
            "mode=track targets=car2,car3 formation=sphere spacing=2.5 alt=18",
            {(("car2",), "sphere"), (("car3",), "sphere")},
            2.5,
            18.0,
        ),
        ("track tgt=car3 fmt=cube spc=2.5 alt=15", {(("car3",), "cube")}, 2.5, 15.0),
        ("follow car 3 w/ cube @ 18 m", {(("car3",), "cube")}, 2.0, 18.0),
    ],
)
def test_session6_engineer_key_value_notation(text, want, spacing, altitude):
    i = read(text, LABELLED)
    assert groups(i) == want and (i.spacing, i.altitude) == (spacing, altitude)


def test_session6_key_value_values_are_checked_like_words():
    refused("alt=500 m, follow car 1", LABELLED)  # out of the band
    refused("target=car9", LABELLED)
    assert read("search x = 0 to 100, y = 0 to 50", SAR).search_region.bounds() == (0, 0, 100, 50)

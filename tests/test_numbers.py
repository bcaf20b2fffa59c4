"""Numbers-and-units stage: `uavgent.outer.numbers.find_quantities` (decision 015)."""

from __future__ import annotations

import math

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from uavgent.intent import IntentError
from uavgent.outer.normalise import normalise
from uavgent.outer.numbers import Quantity, Unit, find_quantities

M = Unit.METRE


def read(text: str) -> list[tuple[str, float, Unit | None, bool]]:
    """(words, value, unit, approximate) of each quantity, checking the offsets."""
    norm = normalise(text).text
    out = []
    for q in find_quantities(norm):
        assert norm[q.start : q.end] == q.words
        assert math.isfinite(q.value)
        out.append((q.words, q.value, q.unit, q.approximate))
    return out


def refused(text: str) -> list[str]:
    with pytest.raises(IntentError) as err:
        find_quantities(normalise(text).text)
    return err.value.words


def one(text: str) -> tuple[float, Unit | None]:
    (q,) = read(text)
    return q[1], q[2]


# ----------------------------------------------------------------------- digits


@pytest.mark.parametrize(
    ("text", "value"),
    [
        ("3", 3.0),
        ("3.5", 3.5),
        ("0.5", 0.5),
        (".5", 0.5),
        ("-12", -12.0),
        ("+4", 4.0),
        ("x=-12", -12.0),
        ("1e3", 1000.0),
        ("2.5e-2", 0.025),
        ("-1e6", -1e6),
    ],
)
def test_digits(text: str, value: float) -> None:
    assert one(text) == (value, None)


def test_dot_five_is_a_half_not_five() -> None:
    assert read("set spacing to .5 m") == [(".5 m", 0.5, M, False)]


@pytest.mark.parametrize(
    ("text", "words"),
    [
        ("1e308", ["1e308"]),
        ("spacing -2.7e16 m", ["-2.7e16"]),
        ("1e7", ["1e7"]),
        ("1e-400", ["1e-400"]),
        ("1e99999", ["1e99999"]),
        ("12345678901234567890", ["12345678901234567890"]),
        ("1.2.3", ["1.2.3"]),
        ("2 point 5 m", ["2 point 5"]),
    ],
)
def test_digits_refused(text: str, words: list[str]) -> None:
    assert refused(text) == words


def test_ordinals_are_not_quantities() -> None:
    assert read("track the 1st and 2nd car, then the 3rd") == []
    assert read("the first, second and third car") == []
    assert read("the twenty-first car and the one hundred and first") == []


# ----------------------------------------------------------------------- commas


@pytest.mark.parametrize("text", ["1,000", "spacing 2,5 m", "fly 1,000,000 m", "0,0"])
def test_comma_between_digits_outside_brackets_is_refused(text: str) -> None:
    words = refused(text)
    assert len(words) == 1 and "," in words[0]


@pytest.mark.parametrize(
    ("text", "values"),
    [
        ("(0,0)", [0.0, 0.0]),
        ("(10, 20)", [10.0, 20.0]),
        ("[0,320]", [0.0, 320.0]),
        ("centre (-5,12.5)", [-5.0, 12.5]),
        ("go to 10,-20", [10.0, -20.0]),  # a sign: not a thousands group
        ("go to 1.5,2", [1.5, 2.0]),  # a decimal point: not a decimal comma
        ("position 10,20", [10.0, 20.0]),
        ("x,y = 10,20", [10.0, 20.0]),
        ("x 10, 200", [10.0, 200.0]),  # comma and space: a list
        ("cars 1,2 and 3", None),
    ],
)
def test_coordinate_pairs(text: str, values: list[float] | None) -> None:
    if values is None:  # "1,2" outside brackets with no pair cue is ambiguous
        assert refused(text) == ["1,2"]
    else:
        assert [v for _, v, _, _ in read(text)] == values


# ----------------------------------------------------------------------- words


@pytest.mark.parametrize(
    ("text", "value"),
    [
        ("three", 3),
        ("twenty-five", 25),
        ("twenty five", 25),
        ("a hundred", 100),
        ("hundred", 100),
        ("one hundred and twenty", 120),
        ("one hundred twenty", 120),
        ("a thousand", 1000),
        ("two thousand and five", 2005),
        ("twelve hundred", 1200),
        ("one-point-five", 1.5),
        ("one point five", 1.5),
        ("three point two five", 3.25),
        ("twenty point oh five", 20.05),
        ("two and a half", 2.5),
        ("2 and a half", 2.5),
        ("a dozen", 12),
        ("two dozen", 24),
        ("half a dozen", 6),
        ("zero", 0),
        ("nought", 0),
        ("niner", 9),
        ("minus twelve", -12),
        ("negative 5", -5),
        ("minus 0.5", -0.5),
        ("-five", -5),
        ("x=-twenty", -20),
        ("a million", 1e6),
        ("2 hundred", 200),
        ("1.5 thousand", 1500),
    ],
)
def test_number_words(text: str, value: float) -> None:
    assert one(text) == (value, None)


def test_word_spans_cover_the_words() -> None:
    assert read("fly about one hundred and twenty metres north") == [
        ("about one hundred and twenty metres", 120.0, M, True)
    ]
    assert read("half a metre apart") == [("half a metre", 0.5, M, False)]
    assert read("one and a half metres") == [("one and a half metres", 1.5, M, False)]
    assert read("keep a metre apart") == [("a metre", 1.0, M, False)]
    assert read("point five metres") == [("point five metres", 0.5, M, False)]


def test_one_is_a_number_word() -> None:
    assert read("one group forms a circle, one forms a square") == [
        ("one", 1.0, None, False),
        ("one", 1.0, None, False),
    ]


@pytest.mark.parametrize(
    "text",
    [
        "a few drones",
        "a couple of cars",
        "a lot closer",
        "several groups",
        "half the spacing",
        "oh no",
        "fly to the tree",
        "a fife and drum",
    ],
)
def test_vague_and_non_number_words_are_left_alone(text: str) -> None:
    assert read(text) == []


def test_point_after_a_determiner_is_a_noun() -> None:
    assert read("go to the point two") == [("two", 2.0, None, False)]


@pytest.mark.parametrize(
    ("text", "words"),
    [
        ("five twenty metres", ["five twenty"]),
        ("one point twenty five", ["point twenty"]),
        ("twenty tree", ["twenty tree"]),
        ("one third of the drones", ["one third"]),
        ("two-thirds of the spacing", ["two-thirds"]),
        ("three quarters of a metre", ["three quarters"]),
    ],
)
def test_words_that_are_not_one_number(text: str, words: list[str]) -> None:
    assert refused(text) == words


@pytest.mark.parametrize("word", ["nan", "inf", "infinity", "-inf", "+inf"])
def test_non_finite(word: str) -> None:
    assert refused(f"set the spacing to {word} metres") == [word]


# ----------------------------------------------------------------------- radio digit runs


@pytest.mark.parametrize(
    ("text", "value", "unit"),
    [
        ("two-five metres", 25, M),
        ("spacing two five", 25, None),  # spaced: after a length keyword
        ("altitude one two zero", 120, None),
        ("one two zero metres", 120, M),  # spaced, three digits, before a unit
        ("climb to tree fife zero", 350, None),
        ("car niner", 9, None),
        ("car one two", 12, None),
        ("veh two-one", 21, None),
        ("spacing one oh five m", 105, M),
        ("one-two-point-five metres", 12.5, M),
        ("spacing one point fife metres", 1.5, M),
    ],
)
def test_radio_digit_runs(text: str, value: float, unit: Unit | None) -> None:
    assert one(text) == (value, unit)


@pytest.mark.parametrize(
    ("text", "words"),
    [
        ("one two zero", ["one two zero"]),  # spaced, no context
        ("groups of three two metres apart", ["three two metres"]),
        ("cars one two and three", ["one two"]),
        ("two-three metres", ["two-three metres"]),  # consecutive digits: a range?
        ("spacing three four m", ["three four m"]),
    ],
)
def test_radio_runs_refused_when_unclear(text: str, words: list[str]) -> None:
    assert refused(text) == words


def test_tree_after_a_determiner_is_a_tree() -> None:
    assert read("fly to the tree two metres away") == [("two metres", 2.0, M, False)]


# ----------------------------------------------------------------------- units


@pytest.mark.parametrize(
    ("text", "metres"),
    [
        ("3 m", 3.0),
        ("3m", 3.0),
        ("1.5m", 1.5),
        ("2 metres", 2.0),
        ("1 metre", 1.0),
        ("2 meters", 2.0),
        ("ten metres", 10.0),
        ("50 cm", 0.5),
        ("5 centimetres", 0.05),
        ("250 mm", 0.25),
        ("2 km", 2000.0),
        ("1.5 kilometres", 1500.0),
        ("10 ft", 3.048),
        ("one foot", 0.3048),
        ("6 feet", 1.8288),
        ("3 yd", 2.7432),
        ("2 yards", 1.8288),
        ("12 inches", 0.3048),
        ("1 inch", 0.0254),
        ("1 mile", 1609.344),
        ("10 mtrs", 10.0),
        ("a 3-metre circle", 3.0),
        ("a ten-metre circle", 10.0),
        ("2 hundred metres", 200.0),
        ("a million metres", 1e6),
    ],
)
def test_length_units_in_metres(text: str, metres: float) -> None:
    value, unit = one(text)
    assert unit is M
    assert value == pytest.approx(metres, rel=1e-12)


def test_in_is_a_preposition_not_inches() -> None:
    assert read("put 3 in the box") == [("3", 3.0, None, False)]


def test_other_unit_words_are_not_lengths() -> None:
    # pint knows "line", "point", "hand" as lengths; here they are ordinary words
    assert read("form 2 lines") == [("2", 2.0, None, False)]
    assert read("t=30s") == [("30", 30.0, None, False)]
    assert read("3 drones") == [("3", 3.0, None, False)]


@pytest.mark.parametrize(
    ("text", "words"),
    [
        ("10' apart", ["10'"]),
        ('6" apart', ['6"']),
        ("fly at 3 m/s", ["3 m/s"]),
        ("5 km/h", ["5 km/h"]),
        ("5 metres per second", ["5 metres per second"]),
    ],
)
def test_unit_symbols_and_speeds_refused(text: str, words: list[str]) -> None:
    assert refused(text) == words


def test_percent_is_bare_with_the_sign_in_the_span() -> None:
    assert read("increase by 50%") == [("50%", 50.0, None, False)]
    assert read("fifty percent wider") == [("fifty percent", 50.0, None, False)]


def test_bare_numbers() -> None:
    assert read("car 2, 3 drones, x = 40") == [
        ("2", 2.0, None, False),
        ("3", 3.0, None, False),
        ("40", 40.0, None, False),
    ]


# ----------------------------------------------------------------------- hedges


@pytest.mark.parametrize(
    ("text", "words"),
    [
        ("about 5 m", "about 5 m"),
        ("around 5 m", "around 5 m"),
        ("roughly ten metres", "roughly ten metres"),
        ("approximately 3", "approximately 3"),
        ("approx. 3 m", "approx. 3 m"),
        ("~5m", "~5m"),
        ("~ 5 m", "~ 5 m"),
        ("about minus five", "about minus five"),
    ],
)
def test_hedges(text: str, words: str) -> None:
    ((w, _, _, approximate),) = read(text)
    assert (w, approximate) == (words, True)


def test_hedge_word_without_a_number() -> None:
    assert read("circle around car 2") == [("2", 2.0, None, False)]


# ----------------------------------------------------------------------- ranges and pairs


@pytest.mark.parametrize(
    ("text", "words"),
    [
        ("spacing 3-4 m", ["3-4 m"]),
        ("spacing 3 - 4 m", ["3 - 4 m"]),
        ("3m-4m", ["3m-4m"]),
        ("3 to 4 metres", ["3 to 4 metres"]),
        ("three to four metres", ["three to four metres"]),
        ("between 3 and 4 m", ["between 3 and 4 m"]),
        ("3 or 4 m", ["3 or 4 m"]),
        ("two or three metres apart", ["two or three metres"]),
        ("about 3 to 4 m", ["about 3 to 4 m"]),
    ],
)
def test_ranges_of_lengths_refused(text: str, words: list[str]) -> None:
    assert refused(text) == words


@pytest.mark.parametrize(
    ("text", "values"),
    [
        ("x from 0 to 200", [0.0, 200.0]),
        ("from x = 0 to x = 200", [0.0, 200.0]),
        ("x from 0 to 200 m", [0.0, 200.0]),
        ("search x 0-320, y 0-200 m", [0.0, 320.0, 0.0, 200.0]),
        ("between x = 10 and x = 50 m", [10.0, 50.0]),
        ("change the spacing from 3 m to 4 m", [3.0, 4.0]),
        ("car 2 to 4 m", [2.0, 4.0]),
        ("cars 2 to 4", [2.0, 4.0]),  # no length: the interpreter decides
        ("car 2 or 3", [2.0, 3.0]),
        ("cars 2 and 3 at 4 m", [2.0, 3.0, 4.0]),
        ("a 20 x 30 m box", [20.0, 30.0]),
    ],
)
def test_extents_and_lists_are_not_ranges(text: str, values: list[float]) -> None:
    assert [v for _, v, _, _ in read(text)] == values


@pytest.mark.parametrize(
    ("text", "words"),
    [("1 000 m", ["1 000 m"]), ("spacing 2 5 metres", ["2 5 metres"]), ("12 500", ["12 500"])],
)
def test_space_grouped_digits_refused(text: str, words: list[str]) -> None:
    assert refused(text) == words


def test_region_notation() -> None:
    assert [v for _, v, _, _ in read("x ∈ [0, 320], 0 ≤ y ≤ 200")] == [0.0, 320.0, 0.0, 200.0]
    assert [v for _, v, _, _ in read("x from −50 to 50")] == [-50.0, 50.0]


def test_quantity_is_frozen() -> None:
    q = find_quantities("3 m")[0]
    assert q == Quantity(0, 3, 3.0, M, False, "3 m")
    with pytest.raises(AttributeError):
        q.value = 4.0  # type: ignore[misc]


def test_long_input_is_linear() -> None:
    # a 2000-character command of numbers and words reads without blow-up (no timing asserted)
    text = " ".join(["car 2 at about 3.5 m, then twenty five metres"] * 45)[:2000]
    assert len(find_quantities(normalise(text).text)) > 100
    with pytest.raises(IntentError):
        find_quantities(("one " * 500).strip())  # one digit run, too long to be one number
    assert len(find_quantities(", ".join(["twenty"] * 400))) == 400


# ----------------------------------------------------------------------- halves after a unit


@pytest.mark.parametrize(
    ("text", "words", "metres"),
    [
        ("a metre and a half apart", "a metre and a half", 1.5),
        ("a foot and a half", "a foot and a half", 0.4572),
        ("two metres and a half", "two metres and a half", 2.5),
        ("2 metres and a half apart", "2 metres and a half", 2.5),
        ("one and a half metres", "one and a half metres", 1.5),
        ("about a metre and a half", "about a metre and a half", 1.5),
        ("minus two metres and a half", "minus two metres and a half", -2.5),
    ],
)
def test_and_a_half_after_the_unit_belongs_to_the_number(
    text: str, words: str, metres: float
) -> None:
    ((w, value, unit, _),) = read(text)
    assert (w, unit) == (words, M)
    assert value == pytest.approx(metres, rel=1e-12)


def test_a_half_that_is_not_part_of_the_length() -> None:
    assert read("2 m and a half circle") == [("2 m", 2.0, M, False)]
    assert read("2 m and a half-circle") == [("2 m", 2.0, M, False)]
    # "and a half metre": a second length (the interpreter decides what two lengths mean)
    assert [w for w, _, _, _ in read("2 m and a half metre")] == ["2 m", "a half metre"]


@pytest.mark.parametrize(
    ("text", "words"),
    [
        ("3.5 m and a half", ["3.5 m and a half"]),
        ("half a metre and a half", ["half a metre and a half"]),
        ("one and a half metres and a half", ["one and a half metres and a half"]),
        ("two and a quarter metres", ["two and a quarter"]),
        ("a metre and three quarters", ["a metre and three quarters"]),
        ("2 m and a third of a metre", ["2 m and a third"]),
    ],
)
def test_partial_values_refused(text: str, words: list[str]) -> None:
    assert refused(text) == words


def test_and_a_third_car_is_an_ordinal() -> None:
    assert read("car 1 and a third car") == [("1", 1.0, None, False)]


# ----------------------------------------------------------------------- radio single digits


@pytest.mark.parametrize(
    ("text", "words", "value", "unit"),
    [
        ("spacing fife metres", "fife metres", 5.0, M),
        ("spacing tree metres", "tree metres", 3.0, M),
        ("height niner metres", "niner metres", 9.0, M),
        ("altitude tree zero", "tree zero", 30.0, None),
        ("altitude tree", "tree", 3.0, None),
        ("climb fife", "fife", 5.0, None),
        ("tail veh tree in a column", "tree", 3.0, None),
        ("follow car fife", "fife", 5.0, None),
        ("group tree square", "tree", 3.0, None),
        ("fife m apart", "fife m", 5.0, M),
        ("tree-metre spacing", "tree-metre", 3.0, M),
    ],
)
def test_tree_and_fife_as_single_digits(
    text: str, words: str, value: float, unit: Unit | None
) -> None:
    assert read(text) == [(words, value, unit, False)]


@pytest.mark.parametrize(
    "text",
    [
        "the tree",
        "a tree",
        "tree line",
        "fly to the tree line",
        "climb the tree",
        "spacing, tree",  # not directly after the keyword
        "land near tree top",
        "altitude oh",
        "the tree metres",
    ],
)
def test_tree_and_fife_as_words(text: str) -> None:
    assert read(text) == []


def test_radio_dispatch_sentence() -> None:
    text = "Dispatch, tail veh three in a column, spacing fife metres, over."
    assert read(text) == [("three", 3.0, None, False), ("fife metres", 5.0, M, False)]


# ----------------------------------------------------------------------- call signs


@pytest.mark.parametrize(
    ("text", "values"),
    [
        ("Rescue Two: call off the search, hover, over.", [2.0]),
        ("Hawk One, follow the blue car, spacing three metres, over.", [1.0, 3.0]),
        (
            "Eagle flight, tail the white van, height niner metres. Out.",
            [9.0],
        ),  # call sign has no number
        ("Swarm lead, this is Control: follow vehicle two, over.", [2.0]),
        ("Rescue One to swarm: search the lake, altitude one-five metres, over.", [1.0, 15.0]),
        ("Viper one-two, hold position", [12.0]),
        # a spaced digit run in call-sign position (head of a sentence part, before , or :)
        ("Hawk one two, follow car 3", [12.0, 3.0]),
        ("Control, Viper one two: climb to tree fife zero", [12.0, 350.0]),
    ],
)
def test_call_signs_are_returned_as_bare_numbers(text: str, values: list[float]) -> None:
    found = read(text)
    assert [v for _, v, _, _ in found] == values
    if not text.startswith("Eagle"):
        assert found[0][2] is None  # the call sign's number is bare


def test_spaced_run_outside_call_sign_position_still_refused() -> None:
    assert refused("track cars one two, and three") == ["one two"]
    assert refused("hawk one two follow car 3") == ["one two"]


# ----------------------------------------------------------------------- digits inside words


@pytest.mark.parametrize(
    ("text", "values"),
    [
        ("Foll0w car 2 in a lnie", [2.0]),
        ("h0ld at 5 m", [5.0]),
        ("a2b", []),
        ("f0ll0w car 3", [3.0]),
        ("car2", [2.0]),  # letters on one side only: a number
        ("3m", [3.0]),
        ("follow the 5th car", []),  # an ordinal
    ],
)
def test_digit_inside_a_word_is_not_a_number(text: str, values: list[float]) -> None:
    assert [v for _, v, _, _ in read(text)] == values


@pytest.mark.parametrize(
    ("text", "words"),
    [
        ("0x10 m apart", ["0x10"]),
        ("spacing 0xff", ["0xff"]),
        ("spacing two-dash-three metres", ["two-dash-three"]),
        ("spacing two dash three metres", ["two dash three"]),
    ],
)
def test_hexadecimal_and_dashed_digits_refused(text: str, words: list[str]) -> None:
    assert refused(text) == words


def test_times_between_numbers_is_not_hexadecimal() -> None:
    assert [v for _, v, _, _ in read("a 20x30 m box")] == [20.0, 30.0]


# ----------------------------------------------------------------------- misspelt units


@pytest.mark.parametrize(
    ("text", "words"),
    [
        ("follow car 1 at 15 meteres", "15"),
        ("15meteres", "15"),
        ("spacing 15 metrs", "15"),
        ("spacing 15 meeters apart", "15"),
    ],
)
def test_misspelt_unit_leaves_a_bare_number_and_the_word(text: str, words: str) -> None:
    assert read(text)[-1] == (words, 15.0, None, False)  # the span stops before the word


# ----------------------------------------------------------------------- properties

_ONES = "zero one two three four five six seven eight nine".split()
_TEENS = "ten eleven twelve thirteen fourteen fifteen sixteen seventeen eighteen nineteen".split()
_TENS_W = "twenty thirty forty fifty sixty seventy eighty ninety".split()
_RADIO = {**dict(enumerate(_ONES)), 3: "tree", 5: "fife", 9: "niner"}


def _words_below_1000(n: int, draw_and: bool) -> str:
    parts = []
    if n >= 100:
        parts += [_ONES[n // 100], "hundred"]
        n %= 100
        if n and draw_and:
            parts.append("and")
    if n >= 20:
        parts.append(_TENS_W[n // 10 - 2] + ("-" + _ONES[n % 10] if n % 10 else ""))
    elif n >= 10:
        parts.append(_TEENS[n - 10])
    elif n or not parts:
        parts.append(_ONES[n])
    return " ".join(parts)


def _int_words(n: int, draw_and: bool) -> str:
    if n >= 1000:
        rest = n % 1000
        head = _words_below_1000(n // 1000, draw_and) + " thousand"
        return head + (" " + _words_below_1000(rest, draw_and) if rest else "")
    return _words_below_1000(n, draw_and)


#: unit spelling -> metres per unit (None: bare)
_UNITS = {
    "": None,
    "m": 1.0,
    "metres": 1.0,
    "meters": 1.0,
    "cm": 0.01,
    "km": 1000.0,
    "ft": 0.3048,
    "feet": 0.3048,
}


@st.composite
def _rendered(draw: st.DrawFn) -> tuple[str, float, float | None, bool]:
    """(number as an operator might write it, its value, metres per unit, hedged)."""
    integer = draw(st.integers(0, 999_999))
    places = draw(st.integers(0, 3))
    frac_digits = "".join(str(draw(st.integers(0, 9))) for _ in range(places))
    negative = draw(st.booleans())
    value = float(f"{integer}.{frac_digits}" if places else integer)
    style = draw(st.sampled_from(["digits", "sci", "words", "radio", "radio_spaced", "half"]))
    if style == "digits":
        body = f"{integer}.{frac_digits}" if places else str(integer)
        if draw(st.booleans()) and integer == 0 and places:
            body = "." + frac_digits
    elif style == "sci":
        exp = draw(st.integers(-3, 8))
        body = f"{integer}e{exp}"
        value = float(f"{integer}e{exp}")
    elif style == "words":
        body = _int_words(integer, draw(st.booleans()))
        if places:
            body += " point " + " ".join(_ONES[int(d)] for d in frac_digits)
    elif style == "half":
        value = integer + 0.5
        body = _int_words(integer, draw(st.booleans())) + " and a half"
    else:
        joiner = "-" if style == "radio" else " "
        digits = [_RADIO[int(d)] if draw(st.booleans()) else _ONES[int(d)] for d in str(integer)]
        if len(digits) == 1:  # "tree", "fife" alone are words; "niner" alone is 9
            digits = [_ONES[integer] if integer != 9 else draw(st.sampled_from(["nine", "niner"]))]
        body = joiner.join(digits)
        if places:
            body += joiner + "point" + joiner + joiner.join(_ONES[int(d)] for d in frac_digits)
    if negative:
        body = draw(st.sampled_from(["-", "minus ", "negative "])) + body
        value = -value
    unit = draw(st.sampled_from(sorted(_UNITS)))
    if unit:
        attach = unit in ("m", "cm") and body[-1].isdigit() and draw(st.booleans())
        body += unit if attach else " " + unit
    hedged = draw(st.booleans())
    if hedged:
        body = (
            draw(st.sampled_from(["about ", "around ", "roughly ", "approximately ", "~"])) + body
        )
    return body, value, _UNITS[unit], hedged


@settings(max_examples=400, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(_rendered())
def test_every_format_round_trips_or_is_refused(
    case: tuple[str, float, float | None, bool],
) -> None:
    body, value, per, hedged = case
    text = normalise(f"set the spacing to {body} please").text
    try:
        found = find_quantities(text)
    except IntentError as err:
        assert err.words, body
        return
    assert len(found) == 1, (body, found)
    (q,) = found
    expected = value * per if per is not None else value
    assert q.value == pytest.approx(expected, rel=1e-9, abs=1e-12), (body, q)
    assert q.unit is (M if per is not None else None), (body, q)
    assert q.approximate is hedged, (body, q)
    assert text[q.start : q.end] == q.words


def test_plain_forms_are_read_not_refused() -> None:
    # the property test allows refusals; these common forms must be read
    for body, metres in [
        ("12.5 m", 12.5),
        ("minus three point two five feet", -0.9906),
        ("one-two-zero metres", 120.0),
        ("about 40 cm", 0.4),
    ]:
        (q,) = find_quantities(normalise(f"set the spacing to {body} please").text)
        assert q.value == pytest.approx(metres, rel=1e-12)


_VOCAB = [
    *"0 1 3.5 .5 -12 +4 1e3 1e308 1,000 2,5 ( ) [ ] , - ~ % ' / x = y".split(),
    *"one two three twenty five hundred thousand million and a half point dozen oh niner".split(),
    *"tree fife zero minus negative about around m metres ft feet km cm in per".split(),
    *"to or between from car group spacing altitude first 1st st nan inf the".split(),
    *"0x10 0xff dash foll0w quarter quarters third hawk : metre foot".split(),
]


@settings(max_examples=300, deadline=None)
@given(
    st.one_of(
        st.text(max_size=200),
        st.lists(st.sampled_from(_VOCAB), max_size=40).map(" ".join),
        st.lists(st.sampled_from(_VOCAB), max_size=40).map("".join),
    )
)
def test_fuzz_only_intent_errors(raw: str) -> None:
    text = normalise(raw).text
    try:
        found = find_quantities(text)
    except IntentError as err:
        assert all(isinstance(w, str) for w in err.words)
        return
    end = 0
    for q in found:
        assert end <= q.start < q.end <= len(text)
        assert text[q.start : q.end] == q.words
        assert math.isfinite(q.value)
        end = q.end

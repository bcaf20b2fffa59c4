"""The whole rule interpreter on random numbers and random text (issue 12, bounded slice).

The generators are those of ``benchmarks/fuzz_language.py`` (which runs >= 10 000 inputs):
a number in any supported format and unit, in a command of any role, reads back exactly
(in metres) or is refused with ``IntentError``; random text, word soup and mutated corpus
commands, with and without a current intent, only ever raise ``IntentError``, and every
accepted intent passes ``check_intent`` in its context.
"""

from __future__ import annotations

import random
import string
from functools import cache

import pytest
from fuzz_language import (
    CONTEXTS,
    HEDGES,
    PUNCTUATION,
    TEMPLATES,
    UNICODE_EXTRA,
    UNITS,
    Number,
    NumberCase,
    Quantity,
    Role,
    Seed,
    Style,
    Verdict,
    corpus_seeds,
    current_choices,
    edit_command,
    mutate,
    number_case,
    quantity_words,
    read_back,
    run,
    same_values,
    search_case,
    word_soup,
)
from hypothesis import HealthCheck, given, note, settings
from hypothesis import strategies as st

from uavgent.intent import Intent, IntentError, check_intent
from uavgent.outer.interpreter import RuleInterpreter

RULES = RuleInterpreter()
CURRENTS: list[tuple[str, Intent]] = current_choices()
FAST = settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])


@cache
def _seeds() -> tuple[Seed, ...]:
    return tuple(corpus_seeds(RULES))


def _interpret(text: str, context: str, current: Intent | None) -> Intent | None:
    """The intent, or None when refused; any other exception propagates (a crash)."""
    ctx = CONTEXTS[context]
    try:
        intent = RULES.interpret(text, ctx, current)
    except IntentError as err:
        assert isinstance(err.words, list)
        return None
    assert check_intent(intent, ctx) == [], text
    return intent


def _check_case(case: NumberCase, *, in_hypothesis: bool = True) -> Intent | None:
    if in_hypothesis:
        note(f"{case.text!r} [{case.context}, current={case.current is not None}]")
    intent = _interpret(case.text, case.context, case.current)
    if intent is not None:
        got = read_back(intent, case.role)
        assert same_values(got, case.expected), (case.text, got, case.expected)
    return intent


# ----------------------------------------------------------------------- numbers


@st.composite
def _quantity(draw: st.DrawFn) -> Quantity:
    """Integer 0..999, 0-2 decimals, maybe negative, any style/unit/hedge."""
    integer = draw(st.integers(0, 999))
    frac = draw(st.sampled_from(["", "", "0", "5", "25", "05", "75", "1", "99"]))
    number = Number(integer, frac, draw(st.booleans()))
    style = draw(st.sampled_from(list(Style)))
    unit = draw(st.sampled_from(list(UNITS)))
    hedge = draw(st.sampled_from(HEDGES))
    rng = draw(st.randoms(use_true_random=False))
    return quantity_words(number, style, unit, hedge, rng)


@st.composite
def _single_case(draw: st.DrawFn) -> NumberCase:
    role = draw(st.sampled_from([r for r in Role if r is not Role.SEARCH]))
    template = draw(st.sampled_from(TEMPLATES[role]))
    q = draw(_quantity())
    pool = [cur for ctx, cur in CURRENTS if ctx == "cars"]
    current = draw(st.one_of(st.none(), st.sampled_from(pool)))
    return NumberCase(template.format(x=q.words), "cars", role, (float(q.metres()),), current)


@FAST
@given(_single_case())
def test_spacing_altitude_and_size_round_trip_exactly_or_are_refused(case: NumberCase) -> None:
    _check_case(case)


@FAST
@given(st.lists(_quantity(), min_size=4, max_size=4), st.sampled_from(TEMPLATES[Role.SEARCH]))
def test_search_extents_round_trip_exactly_or_are_refused(
    quantities: list[Quantity], template: str
) -> None:
    # a number without a unit takes its range's unit, else the final unit (decision 016)
    _check_case(search_case(template, quantities))


@FAST
@given(st.randoms(use_true_random=False))
def test_benchmark_number_cases_round_trip_exactly_or_are_refused(rng: random.Random) -> None:
    # the benchmark's own generator: values biased into range, shared search units
    _check_case(number_case(rng, CURRENTS))


@pytest.mark.parametrize(
    ("text", "context", "role", "expected"),
    [
        ("follow car 2 in a circle, 5 m apart", "cars", Role.SPACING, (5.0,)),
        ("follow car 2 in a circle, twenty-five feet apart", "cars", Role.SPACING, (7.62,)),
        ("follow car 2 in a circle, one point five metres apart", "cars", Role.SPACING, (1.5,)),
        ("follow car 2 in a circle, two and a half meters apart", "cars", Role.SPACING, (2.5,)),
        ("follow car 2 in a circle, about 3.25 yd apart", "cars", Role.SPACING, (2.9718,)),
        ("spacing about two-five ft", "cars", Role.SPACING, (7.62,)),
        ("spacing 4", "cars", Role.SPACING, (4.0,)),
        ("follow car 1 at 10 m altitude", "cars", Role.ALTITUDE, (10.0,)),
        ("fly at twelve metres", "cars", Role.ALTITUDE, (12.0,)),
        ("fly at 12 ft", "cars", Role.ALTITUDE, (3.6576,)),
        ("a circle of radius 3 m", "cars", Role.RADIUS, (3.0,)),
        ("follow car 1 in a circle of radius 3", "cars", Role.RADIUS, (3.0,)),
        ("search x from 0 to 100, y from 10 to 50", "sar", Role.SEARCH, (0.0, 100.0, 10.0, 50.0)),
        (
            "search x from 10 feet to 50 feet, y from 0 feet to 40 feet",
            "sar",
            Role.SEARCH,
            (3.048, 15.24, 0.0, 12.192),
        ),
        (
            "search x from 10 to 100 ft, y from 10 to 50 ft",
            "sar",
            Role.SEARCH,
            (3.048, 30.48, 3.048, 15.24),
        ),
    ],
)
def test_plain_forms_are_read_exactly(
    text: str, context: str, role: Role, expected: tuple[float, ...]
) -> None:
    # the properties allow refusals; these forms of every role must be read
    intent = _check_case(NumberCase(text, context, role, expected), in_hypothesis=False)
    assert intent is not None, text


def test_seeded_benchmark_slice() -> None:
    results = run(400, seed=12)
    bad = [r for r in results if r.verdict in (Verdict.CRASH, Verdict.WRONG, Verdict.INVALID)]
    assert bad == []
    accepted = {r.generator for r in results if r.verdict is Verdict.ACCEPTED}
    assert {"number", "mutation"} <= accepted  # the generators reach accepted intents


# ----------------------------------------------------------------------- fuzz text

_PRINTABLE_UNICODE = st.characters(exclude_categories=("Cs", "Co", "Cn"))
_TEXT = st.one_of(
    st.text(alphabet=string.printable, max_size=200),
    st.text(alphabet=string.printable + UNICODE_EXTRA, max_size=200),
    st.text(alphabet=_PRINTABLE_UNICODE, max_size=120),
    st.randoms(use_true_random=False).map(word_soup),
    st.lists(st.sampled_from(PUNCTUATION), max_size=20).map(" ".join),
)
_PLACE = st.one_of(
    st.sampled_from([("cars", None), ("cars_live", None), ("sar", None)]),
    st.sampled_from(CURRENTS),
)


@FAST
@given(_TEXT, _PLACE)
def test_random_text_only_raises_intent_error(text: str, place: tuple[str, Intent | None]) -> None:
    context, current = place
    note(f"{text!r} [{context}, current={current is not None}]")
    _interpret(text, context, current)


@FAST
@given(st.data())
def test_mutated_corpus_commands_only_raise_intent_error(data: st.DataObject) -> None:
    seed = data.draw(st.sampled_from(_seeds()))
    text = mutate(seed.text, data.draw(st.randoms(use_true_random=False)))
    note(f"{text!r} [{seed.context}, current={seed.current is not None}]")
    _interpret(text, seed.context, seed.current)


def test_seeded_edit_commands_only_raise_intent_error() -> None:
    rng = random.Random(12)
    # "swap groups 1 and 3" with one collective group used to raise IndexError (found here)
    edits = [edit_command(rng) for _ in range(60)] + ["swap groups 1 and 3"]
    for context, current in CURRENTS:
        for text in edits:
            _interpret(text, context, current)

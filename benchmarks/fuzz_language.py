"""Language fuzz benchmark (issue 12): the rule interpreter never crashes, never misreads a number.

Every input goes through :class:`uavgent.outer.interpreter.RuleInterpreter` with a grounding
context of ``benchmarks/language.py`` (``cars``, ``cars_live``, ``sar``), with or without a
current intent built from a valid command. Five generators, all seeded:

* ``number``: a random number (integer 0..999, up to 2 decimals, maybe negative) rendered in
  a supported format (digits, number words "twenty-five", "one point five", "two and a
  half", radio digit runs "two-five"), with a unit (m, metre(s), meter(s), cm, km, ft,
  foot/feet, yd/yard(s), or none = metres) and maybe a hedge ("about", "roughly"), inside
  a command of one role (spacing, altitude, formation radius/side, search extents). The
  interpreter must return an intent whose field equals the value in metres (1e-9
  relative) or refuse with :class:`~uavgent.intent.IntentError`; any other value is a
  **wrong** answer.
* ``printable``: random printable text (ASCII and a few unicode characters).
* ``soup``: words of the interpreter's own vocabulary, numbers, punctuation and unicode
  minus/dashes/<=/in/times, joined at random.
* ``mutation``: a real command of ``benchmarks/language/dev.jsonl`` or the regression
  corpus ``benchmarks/language_corpus.jsonl`` (with its current intent; sometimes another
  one, or none, or run together with a second command) with characters
  deleted/inserted/swapped, a number replaced by NaN/1e308/-0/"1,000"/..., a clause
  duplicated or a letter replaced by a unicode confusable.
* ``edit``: short edit commands ("swap groups 1 and 3", "the third group forms a cross",
  "drop group 0") whose group indices, names and counts often exceed the current intent.

Every accepted intent must also pass :func:`uavgent.intent.check_intent` in its context (a
violation is counted as ``invalid``). Any exception other than ``IntentError`` is a
**crash**. The report gives inputs, accepted, refused, crashes (with the first crashing
inputs), wrong and invalid counts, per generator, and p50/p99 time per command (report
only). Exit code 1 when there is a crash, a wrong value or an invalid intent.

``benchmarks/language/test.jsonl`` is never read.

Usage::

    python benchmarks/fuzz_language.py [--n 10000] [--seed 0] [--json] [--show 5]
"""

from __future__ import annotations

import argparse
import json
import math
import random
import re
import sys
import time
import traceback
from collections import Counter
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field
from decimal import Decimal
from enum import StrEnum
from pathlib import Path
from typing import Any

from language import CONTEXTS, current_intents

from uavgent.intent import BoxRegion, Intent, IntentError, InterpretContext, check_intent
from uavgent.outer import lexicon, typos
from uavgent.outer.interpreter import RuleInterpreter

HERE = Path(__file__).resolve().parent
#: Corpora whose commands are mutated (never the held-out ``language/test.jsonl``).
DEV = HERE / "language" / "dev.jsonl"
REGRESSION = HERE / "language_corpus.jsonl"

#: Relative tolerance of a number read back (metres).
REL_TOL = 1e-9

# ----------------------------------------------------------------------- numbers

_ONES = "zero one two three four five six seven eight nine".split()
_TEENS = "ten eleven twelve thirteen fourteen fifteen sixteen seventeen eighteen nineteen".split()
_TENS = "twenty thirty forty fifty sixty seventy eighty ninety".split()
_RADIO = {**dict(enumerate(_ONES)), 3: "tree", 5: "fife", 9: "niner"}

#: Unit spelling -> metres per unit (exact decimals); "" is a bare number (metres).
UNITS: dict[str, Decimal] = {
    "": Decimal(1),
    "m": Decimal(1),
    "metre": Decimal(1),
    "metres": Decimal(1),
    "meter": Decimal(1),
    "meters": Decimal(1),
    "cm": Decimal("0.01"),
    "km": Decimal(1000),
    "ft": Decimal("0.3048"),
    "foot": Decimal("0.3048"),
    "feet": Decimal("0.3048"),
    "yd": Decimal("0.9144"),
    "yard": Decimal("0.9144"),
    "yards": Decimal("0.9144"),
}
#: Units that may be written against the number ("5m").
_ATTACHABLE = frozenset({"m", "cm", "km", "ft"})
HEDGES = ("", "about ", "roughly ", "around ", "approximately ")
SIGNS = ("-", "minus ", "negative ")


class Style(StrEnum):
    """How a number is written."""

    DIGITS = "digits"
    """``12.5``, ``.5``, ``-3``."""
    WORDS = "words"
    """``twenty-five``, ``one hundred and two``, ``one point five``."""
    HALF = "half"
    """``two and a half`` (the number must end in .5)."""
    RADIO = "radio"
    """Digit runs: ``two-five``, ``one two zero``, ``tree-point-five``."""


@dataclass(frozen=True)
class Number:
    """A number as drawn: ``integer.frac`` (``frac`` 0-2 digits), maybe negative."""

    integer: int
    frac: str = ""
    negative: bool = False

    @property
    def value(self) -> Decimal:
        """The exact value."""
        v = Decimal(f"{self.integer}.{self.frac}" if self.frac else str(self.integer))
        return -v if self.negative else v


def _words_below_1000(n: int, hyphen: bool, use_and: bool) -> str:
    parts: list[str] = []
    if n >= 100:
        parts += [_ONES[n // 100], "hundred"]
        n %= 100
        if n and use_and:
            parts.append("and")
    if n >= 20:
        tail = "" if n % 10 == 0 else ("-" if hyphen else " ") + _ONES[n % 10]
        parts.append(_TENS[n // 10 - 2] + tail)
    elif n >= 10:
        parts.append(_TEENS[n - 10])
    elif n or not parts:
        parts.append(_ONES[n])
    return " ".join(parts)


def render_number(number: Number, style: Style, rng: random.Random) -> str:
    """``number`` written in ``style`` (random spelling choices from ``rng``).

    ``Style.HALF`` needs ``number.frac == "5"``; any other number falls back to words.
    """
    i, frac = number.integer, number.frac
    if style is Style.DIGITS:
        body = f"{i}.{frac}" if frac else str(i)
        if i == 0 and frac and rng.random() < 0.5:
            body = "." + frac
    elif style is Style.HALF and frac == "5":
        body = _words_below_1000(i, rng.random() < 0.7, rng.random() < 0.5) + " and a half"
    elif style is Style.RADIO and i >= 10:
        joiner = rng.choice(["-", " "])
        digits = [_RADIO[int(d)] if rng.random() < 0.5 else _ONES[int(d)] for d in str(i)]
        body = joiner.join(digits)
        if frac:
            body += joiner + "point" + joiner + joiner.join(_ONES[int(d)] for d in frac)
    else:  # words (also a one-digit radio number: "tree"/"fife" alone are words)
        body = _words_below_1000(i, rng.random() < 0.7, rng.random() < 0.5)
        if frac:
            body += rng.choice([" point ", "-point-"]) + " ".join(_ONES[int(d)] for d in frac)
    if number.negative:
        body = rng.choice(SIGNS) + body
    return body


def draw_number(rng: random.Random, *, wide: bool = False) -> Number:
    """A random :class:`Number`: integer 0..999 (biased to small values), 0-2 decimals.

    ``wide`` biases the integer to 0..300 instead of 0..60 (search extents).
    """
    small = rng.randint(0, 300 if wide else 60)
    integer = rng.choice([rng.randint(0, 9), small, small, rng.randint(0, 999)])
    places = rng.choice([0, 0, 1, 2])
    frac = "".join(str(rng.randint(0, 9)) for _ in range(places))
    return Number(integer, frac, rng.random() < (0.25 if wide else 0.1))


@dataclass(frozen=True)
class Quantity:
    """A number as written in a command: ``words``, its ``value`` and its ``unit`` spelling.

    ``unit`` is a key of :data:`UNITS` (``""``: written without a unit).
    """

    words: str
    value: Decimal
    unit: str

    def metres(self, implied: str = "") -> Decimal:
        """The value in metres; a number without a unit takes ``implied`` (default metres)."""
        return self.value * UNITS[self.unit or implied]


def draw_quantity(
    rng: random.Random, unit: str | None = None, *, wide: bool = False, style: Style | None = None
) -> Quantity:
    """A random number in a random style, unit and hedge.

    ``unit`` fixes the unit spelling (``""`` for a bare number), ``style`` the format;
    ``wide`` as in :func:`draw_number`.
    """
    style = rng.choice(list(Style)) if style is None else style
    number = draw_number(rng, wide=wide)
    unit = rng.choice(list(UNITS)) if unit is None else unit
    hedge = rng.choice(HEDGES[1:]) if rng.random() < 0.25 else ""
    return quantity_words(number, style, unit, hedge, rng)


def quantity_words(
    number: Number, style: Style, unit: str, hedge: str, rng: random.Random
) -> Quantity:
    """``number`` written in ``style`` with a unit spelling (key of :data:`UNITS`) and hedge.

    ``Style.HALF`` replaces the decimals of ``number`` by ``.5``; a unit may be written
    against a digit ("5m").
    """
    if style is Style.HALF:
        number = Number(number.integer, "5", number.negative)
    body = render_number(number, style, rng)
    if unit:
        attach = unit in _ATTACHABLE and body[-1].isdigit() and rng.random() < 0.3
        body += unit if attach else " " + unit
    return Quantity(hedge + body, number.value, unit)


# ----------------------------------------------------------------------- roles


class Role(StrEnum):
    """Which intent field a number of a command sets."""

    SPACING = "spacing"
    ALTITUDE = "altitude"
    RADIUS = "radius"
    SIDE = "side"
    SEARCH = "search"


#: Command templates per role ({x}: the quantity); search uses {a}..{d}.
TEMPLATES: dict[Role, tuple[str, ...]] = {
    Role.SPACING: (
        "follow car 2 in a circle, {x} apart",
        "spacing {x}",
        "set the spacing to {x}",
        "track the red car in a line, {x} apart",
    ),
    Role.ALTITUDE: (
        "follow car 1 at {x} altitude",
        "fly at {x}",
        "track car 3 at an altitude of {x}",
    ),
    Role.RADIUS: (
        "a circle of radius {x}",
        "follow car 2 in a circle of radius {x}",
    ),
    Role.SIDE: ("follow car 1 in a square of side {x}",),
    Role.SEARCH: (
        "search x from {a} to {b}, y from {c} to {d}",
        "search the area x from {a} to {b}, y from {c} to {d} for the missing person",
    ),
}


@dataclass(frozen=True)
class NumberCase:
    """A command holding numbers of one role and the values (m) a correct reading holds.

    ``expected`` is ``(value,)``, or for a search ``(xmin, xmax, ymin, ymax)``;
    ``current`` is the intent the command is given as current (None: a fresh command).
    """

    text: str
    context: str
    role: Role
    expected: tuple[float, ...]
    current: Intent | None = None


def search_case(
    template: str, quantities: Sequence[Quantity], current: Intent | None = None
) -> NumberCase:
    """The search command of ``template`` with extents ``a, b`` (x) and ``c, d`` (y).

    Units follow decision 016: a number without a unit takes the unit of its range ("from
    10 to 100 ft"), else the unit that ends the expression ("x from 0 to 1, y from 1 to 0
    cm": all centimetres), else metres (mixed units may be refused: any refusal passes).
    """
    a, b, c, d = quantities
    trailing = d.unit
    ext = []
    for lo, hi in ((a, b), (c, d)):
        implied = lo.unit or hi.unit or trailing
        ext += sorted((lo.metres(implied), hi.metres(implied)))
    text = template.format(a=a.words, b=b.words, c=c.words, d=d.words)
    x0, x1, y0, y1 = (float(v) for v in ext)
    return NumberCase(text, "sar", Role.SEARCH, (x0, x1, y0, y1), current)


def number_case(rng: random.Random, currents: Sequence[tuple[str, Intent]] = ()) -> NumberCase:
    """A random :class:`NumberCase` (any role, template, format, unit and hedge).

    Half of the cases get a current intent of ``currents`` with the same context, when
    there is one.
    """
    role = rng.choice(list(Role))
    template = rng.choice(TEMPLATES[role])
    context = "sar" if role is Role.SEARCH else "cars"
    pool = [cur for ctx, cur in currents if ctx == context]
    current = rng.choice(pool) if pool and rng.random() < 0.5 else None
    if role is not Role.SEARCH:
        q = draw_quantity(rng)
        return NumberCase(template.format(x=q.words), context, role, (float(q.metres()),), current)
    unit = rng.choice(list(UNITS))
    # digits for all four numbers half of the time, else one drawn style, else mixed
    draw = rng.random()
    style = Style.DIGITS if draw < 0.5 else rng.choice(list(Style)) if draw < 0.75 else None
    shared = bool(unit) and rng.random() < 0.3  # "x from 10 to 100 ft": ft for both
    units = [rng.choice(list(UNITS)) if rng.random() < 0.1 else unit for _ in range(4)]
    if shared:
        units[0] = units[2] = ""
    q = [draw_quantity(rng, u, wide=True, style=style) for u in units]
    return search_case(template, q, current)


def read_back(intent: Intent, role: Role) -> tuple[float, ...] | None:
    """The values of ``role`` in ``intent`` (m), None when the intent does not hold them."""
    if role is Role.SPACING:
        return None if intent.formation_size is not None else (intent.spacing,)
    if role is Role.ALTITUDE:
        return None if intent.altitude is None else (intent.altitude,)
    if role in (Role.RADIUS, Role.SIDE):
        size = intent.formation_size
        if size is None or size.kind.value != role.value:
            return None
        return (size.value_m,)
    region = intent.search_region
    if intent.mode != "search" or not isinstance(region, BoxRegion):
        return None
    return (region.xmin, region.xmax, region.ymin, region.ymax)


def same_values(got: tuple[float, ...] | None, want: tuple[float, ...]) -> bool:
    """``got`` equals ``want`` elementwise within :data:`REL_TOL` (relative)."""
    if got is None or len(got) != len(want):
        return False
    return all(
        math.isclose(g, w, rel_tol=REL_TOL, abs_tol=1e-12) for g, w in zip(got, want, strict=True)
    )


# ----------------------------------------------------------------------- fuzz text

#: Characters beyond ASCII that operators (or their keyboards) produce.
UNICODE_EXTRA = "−–—‐≤≥∈×÷½¼°µ…’‘“”\u00a0\u200b\u2009é ü ñ ß ø ™ ²³ ＋－"
_PRINTABLE = (
    "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789"
    " !\"#$%&'()*+,-./:;<=>?@[\\]^_`{|}~" + UNICODE_EXTRA.replace(" ", "")
)
#: Number spellings the soup draws from (valid, edge and hostile).
NUMBER_TOKENS = tuple(
    """0 1 2 3 5 10 15 20 50 100 999 1000 -1 -0 +4 0.5 .5 3.5 12.25 1e3 1e308 -1e308 1e-400
    nan NaN inf -inf infinity 1,000 2,5 0x10 1.2.3 12345678901234567890 ½ −5 –3 ５ ٣
    twenty-five two-five one-two-zero tree fife niner oh half quarter dozen hundred thousand
    million""".split()
)
PUNCTUATION = tuple(". , ; : ! ? ( ) [ ] { } - -- / ~ = % ' \" < > ≤ ≥ ∈ × − – — … &".split())
_OWN_WORDS = tuple(
    """x y from to between and by wide tall metres feet m ft km cm yd apart spacing altitude
    at of radius side diameter width a the in on for with car cars group groups drone drones
    search track follow stop resume hold hover circle square line grid cross wedge when found
    higher lower double halve instead not except every each all both other rest then also
    forest lake woods pond corner north south east west red blue white van person missing
    please over out alpha lead one two three first second third""".split()
)
#: Names of public word collections of the interpreter's lexicon (skipped when absent).
_LEXICON_SETS = (
    "SHAPE_WORDS",
    "UNSUPPORTED_SHAPES",
    "EVEN_SPLIT_WORDS",
    "TRACK_VERBS",
    "SEARCH_VERBS",
    "UNIT_WORDS",
    "VEHICLE_NOUNS",
    "PERSON_NOUNS",
    "GENERIC_NOUNS",
    "COLORS",
    "DRONE_WORDS",
    "GROUP_NOUNS",
    "GROUP_PLURALS",
    "ENUM_MARKERS",
    "EDIT_WORDS",
    "CLAUSE_WORDS",
    "ARTICLES",
    "GUARD_WORDS",
    "VAGUE_WORDS",
)


def vocabulary() -> tuple[str, ...]:
    """The interpreter's own words (lexicon and typo vocabulary) plus command words, sorted."""
    words: set[str] = set(_OWN_WORDS)
    for module, names in ((lexicon, _LEXICON_SETS), (typos, ("COMMAND_WORDS",))):
        for name in names:
            collection = getattr(module, name, ())
            words.update(w for w in collection if isinstance(w, str))
    for synonyms in getattr(lexicon, "REGION_SYNONYMS", {}).values():
        words.update(synonyms)
    return tuple(sorted(words))


VOCABULARY = vocabulary()


def printable_text(rng: random.Random, max_len: int = 120) -> str:
    """Random printable characters (ASCII plus :data:`UNICODE_EXTRA`)."""
    return "".join(rng.choice(_PRINTABLE) for _ in range(rng.randint(0, max_len)))


def word_soup(rng: random.Random, max_words: int = 30) -> str:
    """Words of :data:`VOCABULARY`, numbers and punctuation, joined by spaces or nothing."""
    pools = (VOCABULARY, NUMBER_TOKENS, PUNCTUATION)
    tokens = [
        rng.choice(rng.choices(pools, weights=(6, 2, 2))[0])
        for _ in range(rng.randint(1, max_words))
    ]
    sep = rng.choice([" ", " ", " ", "", ", "])
    return sep.join(tokens)


#: Edit phrases with slots: {g} a group reference, {t} a target, {s} a shape, {n} a count.
EDIT_TEMPLATES = (
    "swap {g} and {g}",
    "swap the formations of {g} and {g}",
    "{g} forms a {s}",
    "{g} switch to a {s}",
    "make {g} a {s} and {g} a {s}",
    "drop {g}",
    "stop tracking {t}",
    "{g} stop, the others keep going",
    "{t} in a {s}, {t} in a {s}",
    "send {n} drones to {t}",
    "{g} follows {t} instead",
    "keep {g}, drop the rest",
    "split {n} ways",
    "resume {g}",
    "merge {g} and {g}",
    "{g}: {s}, {g}: {s}",
    "same for {g}",
    "double the spacing of {g}",
)
_GROUP_REFS = (
    "group {k}",
    "groups {k} and {k}",
    "team {k}",
    "the {o} group",
    "the last group",
    "the other group",
    "group {w}",
    "all groups",
    "{t}'s group",
)
_TARGET_REFS = ("car {k}", "the {c} car", "the white van", "the missing person", "all cars", "it")
_ORD = ("first", "second", "third", "fourth", "fifth", "zeroth", "tenth")
_NUM_WORDS = ("zero", "one", "two", "three", "four", "five", "ten", "niner")
_COLOURS = ("red", "blue", "white", "green")
_SHAPES = ("circle", "square", "line", "grid", "cross", "triangle", "wedge", "sphere", "star")


def edit_command(rng: random.Random) -> str:
    """A random edit ("swap groups 1 and 3", "group 0 forms a circle"): indices, names and
    counts often beyond what the current intent holds."""

    def index() -> str:
        return str(rng.choice([0, 1, 2, 3, 4, 7, 99, -1]))

    def target() -> str:
        return rng.choice(_TARGET_REFS).format(k=index(), c=rng.choice(_COLOURS))

    def slot(m: re.Match[str]) -> str:
        key = m.group(1)
        if key == "g":
            ref = rng.choice(_GROUP_REFS)
            return ref.format(k=index(), o=rng.choice(_ORD), w=rng.choice(_NUM_WORDS), t=target())
        if key == "t":
            return target()
        if key == "s":
            return rng.choice(_SHAPES)
        return rng.choice([index(), rng.choice(_NUM_WORDS)])

    text = re.sub(r"\{(\w)\}", slot, rng.choice(EDIT_TEMPLATES))
    return text if rng.random() < 0.7 else text[:1].upper() + text[1:] + rng.choice(".!?")


# ----------------------------------------------------------------------- mutations

#: Replacements for a number of a real command.
HOSTILE_NUMBERS = (
    "NaN",
    "nan",
    "inf",
    "-inf",
    "1e308",
    "-1e308",
    "1e-400",
    "-0",
    "-0.0",
    "1,000",
    "0x10",
    "1.2.3",
    "99999999999999999999",
    "½",
    "−5",
    "٣",
    "５",
    "",
)
#: Latin letter -> a unicode look-alike (Cyrillic, Greek, fullwidth).
CONFUSABLES = {
    "a": "а",
    "e": "е",
    "o": "о",
    "p": "р",
    "c": "с",
    "x": "х",
    "y": "у",
    "i": "і",
    "m": "ｍ",
    "1": "１",
    "0": "Ο",
    " ": "\u00a0",
    "-": "‐",
}
_NUMBER = re.compile(r"-?\d+(?:[.,]\d+)?")
_CLAUSE = re.compile(r"(?<=[,.;])\s+|\s+(?=and |then )")


def mutate(text: str, rng: random.Random) -> str:
    """``text`` with 1-3 random edits: characters, numbers, clauses or confusables."""
    for _ in range(rng.randint(1, 3)):
        op = rng.randrange(7)
        n = len(text)
        if op == 0 and n:  # delete a character
            k = rng.randrange(n)
            text = text[:k] + text[k + 1 :]
        elif op == 1:  # insert a character
            k = rng.randint(0, n)
            text = text[:k] + rng.choice(_PRINTABLE) + text[k:]
        elif op == 2 and n > 1:  # swap two adjacent characters
            k = rng.randrange(n - 1)
            text = text[:k] + text[k + 1] + text[k] + text[k + 2 :]
        elif op == 3:  # a number replaced by a hostile one
            spans = [m.span() for m in _NUMBER.finditer(text)]
            if spans:
                a, b = rng.choice(spans)
                text = text[:a] + rng.choice(HOSTILE_NUMBERS) + text[b:]
            else:
                k = rng.randint(0, n)
                text = text[:k] + " " + rng.choice(HOSTILE_NUMBERS) + " m " + text[k:]
        elif op == 4:  # a clause duplicated
            parts = _CLAUSE.split(text)
            k = rng.randrange(len(parts))
            parts.insert(k, parts[k])
            text = " ".join(parts)
        elif op == 5:  # letters replaced by look-alikes
            chars = list(text)
            idx = [k for k, ch in enumerate(chars) if ch.lower() in CONFUSABLES]
            for k in rng.sample(idx, min(len(idx), rng.randint(1, 3))):
                chars[k] = CONFUSABLES[chars[k].lower()]
            text = "".join(chars)
        else:  # a word of the vocabulary inserted
            k = rng.randint(0, n)
            text = text[:k] + " " + rng.choice(VOCABULARY) + " " + text[k:]
    return text


@dataclass(frozen=True)
class Seed:
    """A real command to mutate, with its context and current intent (or None)."""

    text: str
    context: str
    current: Intent | None


def _jsonl(path: Path) -> Iterable[dict[str, Any]]:
    with path.open(encoding="utf-8") as fh:
        for line in fh:
            if line.strip():
                yield json.loads(line)


def corpus_seeds(interpreter: RuleInterpreter | None = None) -> list[Seed]:
    """Commands of the dev half and the regression corpus (never ``language/test.jsonl``).

    Dev follow-ups get the intent their ``after`` commands produce (skipped when those are
    refused); regression items their named ``current`` intent.
    """
    rules = interpreter or RuleInterpreter()
    presets = current_intents()
    seeds: list[Seed] = []
    for item in _jsonl(REGRESSION):
        seeds.append(Seed(item["text"], item["context"], presets.get(item.get("current", ""))))
    for item in _jsonl(DEV):
        ctx, cur = CONTEXTS[item["context"]], None
        try:
            for prev in item.get("after", ()):
                cur = rules.interpret(prev, ctx, cur)
        except IntentError:
            continue
        seeds.append(Seed(item["text"], item["context"], cur))
    return seeds


def current_choices() -> list[tuple[str, Intent]]:
    """(context name, current intent) pairs built from valid commands."""
    rules = RuleInterpreter()
    out = [("cars", cur) for cur in current_intents().values()]
    out += [("cars_live", cur) for cur in current_intents().values()]
    for text in (
        "Search the forest for the missing person.",
        "search x from 0 to 100, y from 0 to 50",
    ):
        out.append(("sar", rules.interpret(text, CONTEXTS["sar"])))
    return out


# ----------------------------------------------------------------------- running


class Verdict(StrEnum):
    """How one input ended."""

    ACCEPTED = "accepted"
    """An intent was returned (and, for a number case, holds the exact values)."""
    REFUSED = "refused"
    """``IntentError``."""
    WRONG = "wrong"
    """A number case accepted with another value (a silent wrong answer)."""
    INVALID = "invalid"
    """An accepted intent that ``check_intent`` rejects in its context."""
    CRASH = "crash"
    """Any exception other than ``IntentError``."""


@dataclass(frozen=True)
class Result:
    """One input and how it ended; ``detail`` says why for anything but a plain verdict."""

    generator: str
    text: str
    context: str
    current: str | None
    verdict: Verdict
    seconds: float
    detail: str = ""


def _words(current: Intent | None) -> str | None:
    """The current intent as the command that built it (``raw_text``), or None."""
    if current is None:
        return None
    return current.raw_text or current.model_dump_json(exclude_none=True)


def run_one(
    interpreter: RuleInterpreter,
    generator: str,
    text: str,
    context: str,
    current: Intent | None = None,
    case: NumberCase | None = None,
) -> Result:
    """Interpret one input and judge it (never raises)."""
    ctx: InterpretContext = CONTEXTS[context]
    t0 = time.perf_counter()
    try:
        intent = interpreter.interpret(text, ctx, current)
    except IntentError:
        dt = time.perf_counter() - t0
        return Result(generator, text, context, _words(current), Verdict.REFUSED, dt)
    except Exception as err:  # any other exception is the finding
        dt = time.perf_counter() - t0
        frames = traceback.extract_tb(err.__traceback__)
        where = "; ".join(f"{Path(f.filename).name}:{f.lineno} {f.name}" for f in frames[-3:])
        detail = f"{type(err).__name__}: {err} [{where}]"
        return Result(generator, text, context, _words(current), Verdict.CRASH, dt, detail)
    dt = time.perf_counter() - t0
    problems = check_intent(intent, ctx)
    if problems:
        detail = "; ".join(str(p) for p in problems)
        return Result(generator, text, context, _words(current), Verdict.INVALID, dt, detail)
    if case is not None:
        got = read_back(intent, case.role)
        if not same_values(got, case.expected):
            detail = f"{case.role.value}: read {got}, expected {case.expected}"
            return Result(generator, text, context, _words(current), Verdict.WRONG, dt, detail)
    return Result(generator, text, context, _words(current), Verdict.ACCEPTED, dt)


@dataclass
class Fuzzer:
    """Draws inputs from the four generators with one seeded ``random.Random``."""

    seed: int = 0
    rng: random.Random = field(init=False)
    seeds: list[Seed] = field(init=False)
    currents: list[tuple[str, Intent]] = field(init=False)

    def __post_init__(self) -> None:
        self.rng = random.Random(self.seed)
        self.seeds = corpus_seeds()
        self.currents = current_choices()

    def _context_and_current(self) -> tuple[str, Intent | None]:
        if self.rng.random() < 0.5:
            return self.rng.choice(self.currents)
        return self.rng.choice(["cars", "cars_live", "sar"]), None

    def draw(self) -> tuple[str, str, str, Intent | None, NumberCase | None]:
        """(generator, text, context, current, number case or None)."""
        kinds = ["number", "printable", "soup", "mutation", "edit"]
        gen = self.rng.choices(kinds, (3, 2, 3, 4, 2))[0]
        if gen == "number":
            case = number_case(self.rng, self.currents)
            return gen, case.text, case.context, case.current, case
        if gen == "mutation":
            seed = self.rng.choice(self.seeds)
            text, context, current = seed.text, seed.context, seed.current
            if self.rng.random() < 0.15:  # two commands run together
                text += (
                    self.rng.choice([" ", ". ", ", then ", " and "])
                    + self.rng.choice(self.seeds).text
                )
            if self.rng.random() < 0.25:  # another current intent (or none) of its kind
                family = "sar" if context == "sar" else "cars"
                pool = [(c, cur) for c, cur in self.currents if (c == "sar") == (family == "sar")]
                context, current = self.rng.choice([*pool, (context, None)])
            return gen, mutate(text, self.rng), context, current, None
        ctx, cur = self._context_and_current()
        makers: dict[str, Callable[[random.Random], str]] = {
            "printable": printable_text,
            "soup": word_soup,
            "edit": edit_command,
        }
        make = makers[gen]
        return gen, make(self.rng), ctx, cur, None


def run(n: int, seed: int) -> list[Result]:
    """Draw and judge ``n`` inputs."""
    fuzzer = Fuzzer(seed)
    rules = RuleInterpreter()
    out = []
    for _ in range(n):
        gen, text, ctx, cur, case = fuzzer.draw()
        out.append(run_one(rules, gen, text, ctx, cur, case))
    return out


def _percentile(values: list[float], q: float) -> float:
    if not values:
        return float("nan")
    s = sorted(values)
    return s[min(len(s) - 1, round(q * (len(s) - 1)))]


def summary(results: list[Result], show: int = 5) -> dict[str, Any]:
    """Counts overall and per generator, the first failures, p50/p99 time (ms)."""
    per_gen: dict[str, Counter[str]] = {}
    for r in results:
        per_gen.setdefault(r.generator, Counter())[r.verdict.value] += 1
    total = Counter(r.verdict.value for r in results)
    ms = [r.seconds * 1e3 for r in results]
    failures = {
        v.value: [
            {"text": r.text, "context": r.context, "current": r.current, "detail": r.detail}
            for r in results
            if r.verdict is v
        ][:show]
        for v in (Verdict.CRASH, Verdict.WRONG, Verdict.INVALID)
    }
    return {
        "inputs": len(results),
        **{v.value: total.get(v.value, 0) for v in Verdict},
        "per_generator": {g: dict(c) for g, c in sorted(per_gen.items())},
        "p50_ms": _percentile(ms, 0.5),
        "p99_ms": _percentile(ms, 0.99),
        "max_ms": max(ms, default=float("nan")),
        "first": failures,
    }


def _print(report: dict[str, Any]) -> None:
    keys = ("inputs", *(v.value for v in Verdict))
    print("  ".join(f"{k} {report[k]}" for k in keys))
    for gen, counts in report["per_generator"].items():
        print(f"  {gen:<10}", "  ".join(f"{k} {v}" for k, v in sorted(counts.items())))
    print(
        f"time per command: p50 {report['p50_ms']:.2f} ms  p99 {report['p99_ms']:.2f} ms"
        f"  max {report['max_ms']:.2f} ms (report only)"
    )
    for kind, items in report["first"].items():
        for it in items:
            cur = f", current: {it['current']!r}" if it["current"] else ""
            print(f"{kind.upper()} [{it['context']}{cur}] {it['text']!r}\n    {it['detail']}")


def main(argv: list[str] | None = None) -> int:
    """Command-line entry; returns 1 on a crash, a wrong value or an invalid intent."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=10_000, help="number of fuzzed inputs")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--show", type=int, default=5, help="failures listed per kind")
    ap.add_argument("--json", action="store_true", help="print the report as JSON")
    args = ap.parse_args(argv)
    report = summary(run(args.n, args.seed), args.show)
    if args.json:
        print(json.dumps(report, indent=2, ensure_ascii=False))
    else:
        _print(report)
    bad = report[Verdict.CRASH.value] + report[Verdict.WRONG.value] + report[Verdict.INVALID.value]
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())

"""Outer layer, stage 2: tokens.

The normalised command (stage 1, :mod:`uavgent.outer.normalise`) becomes a list of
:class:`Token`: numbers from the numbers stage (:func:`uavgent.outer.numbers.find_quantities`,
exact, with units in metres, or an :class:`~uavgent.intent.IntentError`), words
typo-corrected against the lexicon and the context's own names
(:func:`uavgent.outer.typos.correct_word`, rapidfuzz), ordinals as ``"ordN"`` and unit words
as ``m``/``ft``/``km``/``cm``. :class:`Doc` is the tokenised command the span finders of
stage 3 (:mod:`uavgent.outer.spans`) read, with the claim mask that stops two finders
reading the same words.

>>> from uavgent.intent import InterpretContext
>>> doc = tokenise("Folow car two at 3 m", InterpretContext(n_drones=4, target_names=("car2",)))
>>> [t.text for t in doc.toks]
['follow', 'car', '2', 'at', '3', 'm']
"""

from __future__ import annotations

import functools
import math
import re
import unicodedata
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, replace

from rapidfuzz.distance import OSA

from uavgent.intent import InterpretContext
from uavgent.outer.corrections import apply_corrections
from uavgent.outer.lexicon import (
    CLAUSE_PUNCT,
    CLAUSE_WORDS,
    COLORS,
    IRREGULAR_SINGULAR,
    KNOWN_WORDS,
    NUMERIC,
    ORDINALS,
    RAW,
    SHAPE_WORDS,
    SMALL,
    TENS,
    TRANS,
    UNIT_WORDS,
)
from uavgent.outer.normalise import normalise
from uavgent.outer.numbers import find_quantities
from uavgent.outer.typos import COMMAND_WORDS, correct_word

__all__ = [
    "Doc",
    "Token",
    "as_int",
    "fold",
    "is_plural",
    "name_tokens",
    "prepare_command",
    "singular",
    "tokenise",
]


@dataclass(frozen=True, slots=True)
class Token:
    """One word, number, ordinal or unit of a command."""

    text: str  # normalised text (numbers as digits, units as m/ft/km/cm, ordinals "ordN")
    start: int  # span in the prepared (lower-case) command
    end: int
    num: float | None = None
    ordinal: int | None = None
    src: str = ""  # first original word ("one" for a "1" written as a word)


def number_text(v: float) -> str:
    if math.isfinite(v) and v == int(v) and abs(v) < 1e15:
        return str(int(v))
    return repr(float(v))


def as_int(v: float | None) -> int | None:
    if v is None or not math.isfinite(v) or v != int(v) or abs(v) > 1e6:
        return None
    return int(v)


def raw_tokens(s: str) -> list[Token]:
    out: list[Token] = []
    for m in RAW.finditer(s):
        t = m.group()
        if NUMERIC.fullmatch(t):
            out.append(Token(t, m.start(), m.end(), num=float(t), src=t))
        else:
            out.append(Token(t, m.start(), m.end(), src=t))
    # "1st", "2nd", "3rd", "4th": an integer directly followed by an ordinal suffix
    merged: list[Token] = []
    i = 0
    while i < len(out):
        t = out[i]
        if (
            t.num is not None
            and i + 1 < len(out)
            and out[i + 1].start == t.end
            and out[i + 1].text in ("st", "nd", "rd", "th")
            and as_int(t.num) is not None
            and t.num > 0
        ):
            k = int(t.num)
            merged.append(Token(f"ord{k}", t.start, out[i + 1].end, ordinal=k, src=t.text))
            i += 2
            continue
        merged.append(t)
        i += 1
    return merged


def read_number(toks: list[Token], i: int) -> tuple[float | None, int]:
    """Parse a number written with words/digits starting at ``toks[i]``."""
    n = len(toks)
    w = toks[i].text
    if w == "half" and i + 1 < n and toks[i + 1].text in ("a", "an"):
        return 0.5, i + 2
    j = i
    total, current = 0.0, 0.0
    last: str | None = None
    if w in ("a", "an") and i + 1 < n and toks[i + 1].text in ("dozen", "hundred", "thousand"):
        current, last, j = 1.0, "a", i + 1
    consumed = False
    while j < n:
        t = toks[j]
        w = t.text
        if t.num is not None and last is None:
            current, last = t.num, "unit"
        elif w in SMALL and (last is None or (last == "tens" and SMALL[w] < 10)):
            current += SMALL[w]
            last = "unit"
        elif w in SMALL and last in ("scale", "thousand"):
            current += SMALL[w]
            last = "unit"
        elif w in TENS and last in (None, "scale", "thousand"):
            current += TENS[w]
            last = "tens"
        elif w == "hundred" and last in ("unit", "a") and current < 100:
            current = max(current, 1.0) * 100.0
            last = "scale"
        elif w == "thousand" and last in ("unit", "tens", "scale", "a"):
            total += max(current, 1.0) * 1000.0
            current, last = 0.0, "thousand"
        elif w == "dozen" and last in ("unit", "a"):
            current = max(current, 1.0) * 12.0
            last = "dozen"
        elif (
            w == "and"
            and last in ("unit", "tens", "dozen")
            and j + 2 < n
            and toks[j + 1].text in ("a", "an")
            and toks[j + 2].text == "half"
        ):
            current += 0.5
            j += 3
            consumed = True
            break
        elif (
            w == "and"
            and last in ("scale", "thousand")
            and j + 1 < n
            and (toks[j + 1].text in SMALL or toks[j + 1].text in TENS)
        ):
            j += 1
            continue
        elif w == "-" and last == "tens" and j + 1 < n and SMALL.get(toks[j + 1].text, 99) < 10:
            j += 1
            continue
        else:
            break
        consumed = True
        j += 1
    if not consumed or last == "a":
        return None, i
    return total + current, j


def command_tokens(s: str, correct: Callable[[str], str]) -> list[Token]:
    """Tokens of a normalised command: numbers from the numbers stage
    (:func:`uavgent.outer.numbers.find_quantities`: exact, with units in metres, or an
    IntentError), words typo-corrected, ordinals and unit words as in :func:`word_tokens`."""
    out: list[Token] = []
    pos = 0

    def words(a: int, b: int) -> None:
        for t in word_tokens(s[a:b], correct, numbers=False):
            out.append(replace(t, start=t.start + a, end=t.end + a))

    for q in find_quantities(s):
        words(pos, q.start)
        out.append(Token(number_text(q.value), q.start, q.end, num=q.value, src=q.words))
        if q.unit is not None:
            out.append(Token("m", q.end, q.end, src=""))
        elif q.words.endswith(("%", "percent", "per cent")):
            out.append(Token("%", q.end, q.end, src=""))
        pos = q.end
    words(pos, len(s))
    return out


def word_tokens(
    s: str, correct: Callable[[str], str] | None = None, *, numbers: bool = True
) -> list[Token]:
    raw = raw_tokens(s)
    if correct is not None:  # misspelt words -> command words (src keeps the original)
        raw = [
            Token(correct(t.text), t.start, t.end, t.num, t.ordinal, t.src)
            if t.num is None and t.text.isalpha()
            else t
            for t in raw
        ]
    out: list[Token] = []
    i = 0
    while i < len(raw):
        t = raw[i]
        val, j = read_number(raw, i) if numbers else (None, i)
        if val is not None and j > i:
            out.append(Token(number_text(val), t.start, raw[j - 1].end, num=val, src=t.src))
            i = j
            continue
        if t.text in ORDINALS:
            k = ORDINALS[t.text]
            out.append(Token(f"ord{k}", t.start, t.end, ordinal=k, src=t.text))
        elif t.text in UNIT_WORDS:
            out.append(Token(UNIT_WORDS[t.text], t.start, t.end, src=t.text))
        else:
            out.append(t)
        i += 1
    return out


def fold(text: str) -> str:
    return unicodedata.normalize("NFKC", text).translate(TRANS).lower()


def corrector(ctx: InterpretContext) -> Callable[[str], str]:
    """Typo correction against the command words and this context's names and labels."""
    own = {
        w
        for text in (*ctx.target_names, *ctx.target_labels.values(), *ctx.regions)
        for w in fold(text).replace("_", " ").split()
        if w.isalpha()
    }
    known = KNOWN_WORDS | pattern_words() | frozenset(own)
    vocabulary = sorted(COMMAND_WORDS | own | label_colours(ctx) | COLORS)

    def correct(word: str) -> str:
        return correct_word(word, known, vocabulary)

    return correct


@functools.cache
def pattern_words() -> frozenset[str]:
    """Every word the lexicon's patterns spell out ("cease", "halt", "suspend", ...): real
    command words, never "corrected" into another one ("cease" is not "chase")."""
    import uavgent.outer.lexicon as lex

    words: set[str] = set()
    for value in vars(lex).values():
        pats = value if isinstance(value, list | tuple) else [value]
        for p in pats:
            if isinstance(p, re.Pattern):
                words.update(w for w in re.findall(r"[a-z]{3,}", p.pattern) if w.isalpha())
    return frozenset(words)


def label_colours(ctx: InterpretContext) -> frozenset[str]:
    """Colour words of the context's labels ("red car" -> "red")."""
    return frozenset(
        w for label in ctx.target_labels.values() for w in fold(label).split() if w in COLORS
    )


def name_tokens(name: str) -> tuple[str, ...]:
    """Word/number tokens of a target, label or region name ("car_1" -> ("car", "1"))."""
    return tuple(t.text for t in word_tokens(fold(name)) if t.num is not None or t.text.isalpha())


def singular(w: str) -> str:
    if w in IRREGULAR_SINGULAR:
        return IRREGULAR_SINGULAR[w]
    if len(w) > 4 and w.endswith(("ches", "shes", "sses", "xes")):
        return w[:-2]
    if len(w) > 3 and w.endswith("s") and not w.endswith("ss"):
        return w[:-1]
    return w


def is_plural(w: str) -> bool:
    return singular(w) != w


class Doc:
    """Tokenised command with a claim mask and regex search on a masked view."""

    def __init__(self, prepared: str, correct: Callable[[str], str] | None = None) -> None:
        self.s = prepared
        self.toks = word_tokens(prepared) if correct is None else command_tokens(prepared, correct)
        self.claimed = [False] * len(self.toks)
        self.starts: dict[int, int] = {}
        self.ends: dict[int, int] = {}
        pos = 0
        for k, t in enumerate(self.toks):
            self.starts[pos] = k
            pos += len(t.text)
            self.ends[pos] = k
            pos += 1
        self._view: str | None = None
        clause, self.clause = 0, []
        for t in self.toks:
            if t.text in CLAUSE_PUNCT or t.text in CLAUSE_WORDS:
                clause += 1
            self.clause.append(clause)

    def __len__(self) -> int:
        return len(self.toks)

    @property
    def view(self) -> str:
        if self._view is None:
            self._view = " ".join(
                "\x00" * len(t.text) if c else t.text
                for t, c in zip(self.toks, self.claimed, strict=True)
            )
        return self._view

    def claim(self, a: int, b: int) -> None:
        for k in range(a, b):
            self.claimed[k] = True
        self._view = None

    def free(self, a: int, b: int) -> bool:
        return not any(self.claimed[a:b])

    def text(self, k: int) -> str | None:
        """Token text if it exists and is unclaimed."""
        if 0 <= k < len(self.toks) and not self.claimed[k]:
            return self.toks[k].text
        return None

    def token(self, k: int) -> str | None:
        """Token text if it exists, claimed or not."""
        return self.toks[k].text if 0 <= k < len(self.toks) else None

    def words(self, a: int, b: int) -> str:
        if a >= b:
            return ""
        return " ".join(self.s[self.toks[a].start : self.toks[b - 1].end].split())

    def span(self, m: re.Match[str], group: int | str = 0) -> tuple[int, int]:
        return self.starts[m.start(group)], self.ends[m.end(group)] + 1

    def find(self, rx: re.Pattern[str]) -> Iterator[tuple[re.Match[str], int, int]]:
        for m in list(rx.finditer(self.view)):
            a, b = self.starts.get(m.start()), self.ends.get(m.end())
            if a is None or b is None or not self.free(a, b + 1):
                continue
            yield m, a, b + 1


#: A possessive ending ("car's", "cars'"): the noun is what is meant.
_RX_POSSESSIVE = re.compile(r"(?<=[a-z])'s\b|(?<=[a-z]s)'(?![a-z])|(?<=[0-9])'s\b")
#: A three-letter word before a vehicle noun: a colour with a typo ("the rde car")?
_RX_SHORT_BEFORE_NOUN = re.compile(
    r"(?<![a-z])(?P<w>[a-z]{3,4})(?= (?:car|cars|van|vans|truck|sedan|suv|vehicle|bike|one)\b)"
)


def correct_colours(text: str, ctx: InterpretContext) -> str:
    """Three- and four-letter misspellings (and dictation homophones) of the context's label
    colours before a vehicle noun ("rde car", "blu van", "the read car") corrected, when
    exactly one colour is one edit away; a known word is never changed ("the red car", "one
    car", "two vans", "that car")."""
    colours = sorted(label_colours(ctx))
    if not colours:
        return text
    known = KNOWN_WORDS | pattern_words()

    def fix(m: re.Match[str]) -> str:
        w = m.group("w")
        if w in known or w in colours:
            return w
        near = [c for c in colours if OSA.distance(w, c, score_cutoff=1) == 1]
        return near[0] if len(near) == 1 else w

    return _RX_SHORT_BEFORE_NOUN.sub(fix, text)


#: An order word said again for emphasis ("hold, hold, hold", "NO no no", "stop! stop!").
_RX_REPEATED = re.compile(r"\b(hold|stop|halt|freeze|abort|wait|no)(?:[\s,!.]+\1\b)+")
#: "the car that is blue" -> "the blue car" (a colour in a relative clause).
_RX_RELATIVE_COLOUR = re.compile(
    r"\b(the|a) (car|vehicle|van|truck|sedan|one) (?:that|which) (?:is|'s) "
    rf"({'|'.join(sorted(COLORS))})\b"
)


#: Dictation homophones with one reading only: "car to" before a word that cannot follow a
#: "to" ("car to in a circle", "car to, square") is car 2; "four" before an article is "for".
_RX_CAR_TO = re.compile(r"\bcar to(?= (?:in|with|on|and|at|,|\.|$)|$)")
_RX_FOUR_THE = re.compile(r"\bfour(?= (?:the|a|an) )")
#: "the car blue": a colour after its noun, not before another noun.
_RX_COLOUR_AFTER = re.compile(
    rf"\b(the|a) (car|vehicle|van|truck|sedan) ({'|'.join(sorted(COLORS))})\b"
    r"(?! (?:car|cars|van|vans|vehicle|vehicles|truck|trucks|sedan|one)\b)"
)


_NUM_U = r"(?P<{0}>[0-9]+(?:\.[0-9]+)?)(?: ?(?P<u{0}>m|metres?|meters?|km|ft|feet))?"
_EW = r"(?:east ?- ?west|west ?- ?east|e ?- ?w|wide|across)"
_NS = r"(?:north ?- ?south|south ?- ?north|n ?- ?s|deep|high|tall)"
#: "80 m east-west by 40 m north-south" -> "80 by 40 m" (the box's x by y size); the
#: other order is swapped ("40 m north-south by 80 m east-west" -> "80 by 40 m").
_RX_AXIS_BY = re.compile(
    rf"\b{_NUM_U.format('a')} (?P<axa>{_EW}|{_NS}) (?:by|x)"
    rf" {_NUM_U.format('b')} (?P<axb>{_EW}|{_NS})\b"
)


def _axis_sizes(m: re.Match[str]) -> str:
    """The size pair of :data:`_RX_AXIS_BY` as "x by y unit" (unchanged if not one of each)."""
    ew_first = re.fullmatch(_EW, m.group("axa")) is not None
    ew_second = re.fullmatch(_EW, m.group("axb")) is not None
    if ew_first == ew_second:
        return m.group()
    units = {m.group("ua"), m.group("ub")} - {None}
    if len(units) > 1:
        return m.group()
    unit = f" {units.pop()}" if units else ""
    x, y = (m.group("a"), m.group("b")) if ew_first else (m.group("b"), m.group("a"))
    return f"{x} by {y}{unit}"


def prepare_command(text: str, ctx: InterpretContext) -> str:
    """Stages 1-2 on the text: normalised (:func:`~uavgent.outer.normalise.normalise`),
    self-corrections applied (:func:`~uavgent.outer.corrections.apply_corrections`: "a
    circle, no, a square" -> "a square") and misspelt words corrected (regions too)."""
    correct = corrector(ctx)
    prepared = apply_corrections(normalise(text).text, frozenset(SHAPE_WORDS))
    prepared = re.sub(r"\blet's\b", "let us", prepared)  # "let's go" (not "let go": a drop)
    prepared = _RX_POSSESSIVE.sub("", prepared)  # "the blue car's group" -> "the blue car group"
    prepared = _RX_AXIS_BY.sub(_axis_sizes, prepared)  # "80 m east-west by 40 m north-south"
    prepared = _RX_REPEATED.sub(r"\1", prepared)  # "hold, hold, hold!" -> "hold!"
    prepared = _RX_RELATIVE_COLOUR.sub(r"\1 \3 \2", prepared)  # "the car that is blue"
    prepared = _RX_COLOUR_AFTER.sub(r"\1 \3 \2", prepared)  # "the car blue" (non-native)
    prepared = _RX_CAR_TO.sub("car 2", prepared)  # dictation: "track car to in a circle"
    prepared = _RX_FOUR_THE.sub("for", prepared)  # dictation: "search four the person"
    prepared = re.sub(r"[a-z]+", lambda m: correct(m.group()), prepared)
    return correct_colours(prepared, ctx)


def tokenise(text: str, ctx: InterpretContext) -> Doc:
    """The command ``text`` as a :class:`Doc` of corrected tokens (stages 1-2).

    Raises
    ------
    IntentError
        A number that cannot be read exactly (non-finite, out of range, ambiguous range).
    """
    return Doc(prepare_command(text, ctx), corrector(ctx))


def sentence_numbers(tokens: Sequence, marks: tuple[str, ...] = (".", "!", "?")) -> list[int]:
    """The sentence (or part, split at the ``marks``) of each of ``tokens``, from 0."""
    ids, s = [], 0
    for t in tokens:
        ids.append(s)
        s += t.text in marks
    return ids

"""Stage 2 of the outer pipeline: every number in a command, with its unit, read exactly.

:func:`find_quantities` takes the text returned by :func:`uavgent.outer.normalise.normalise`
and returns one :class:`Quantity` per number, left to right, with character offsets into
that text. A number that cannot be read exactly (non-finite, out of range, a range "3-4 m",
a digit grouping "1,000" it cannot be sure of) raises :class:`~uavgent.intent.IntentError`
naming the words -- never a substitute value. The rules are in
docs/decisions/015-numbers-and-units.md; in short:

* digits ``3``, ``3.5``, ``.5``, ``-12``, ``+4``, ``1e3`` (scientific only within 1e6);
  a comma between digits only inside ``()``/``[]`` or in an unambiguous coordinate pair;
* number words through ``text2num`` (``twenty-five``, ``one hundred and twenty``) plus the
  forms it lacks: ``a hundred``, ``one point five``, ``two and a half``, ``half a metre``,
  ``a dozen``, ``minus twelve``;
* radio digit runs (``two-five`` = 25, ``one two zero`` = 120, ``niner``/``fife``/``tree``/``oh``);
  ``tree``/``fife`` alone only after a keyword or before a unit; call-sign numbers bare;
* ``a metre and a half`` = 1.5 m; digits inside a word (``foll0w``) are not numbers;
* length units through ``pint`` (m, cm, mm, km, ft, yd, inch, mile), converted to metres;
* hedges ``about``/``around``/``roughly``/``approximately``/``~`` set ``approximate``.
"""

from __future__ import annotations

import functools
import itertools
import math
import re
from dataclasses import dataclass
from decimal import Decimal, InvalidOperation
from enum import Enum, StrEnum

import pint
from text_to_num import text2num

from uavgent.intent import IntentError

__all__ = ["Quantity", "Unit", "find_quantities"]


class Unit(StrEnum):
    """The unit a :class:`Quantity` was converted to."""

    METRE = "m"


@dataclass(frozen=True)
class Quantity:
    """One number of a command.

    Attributes
    ----------
    start, end : int
        ``text[start:end]`` (normalised text) covers the hedge, sign, number and unit words.
    value : float
        Finite. In metres when ``unit`` is :attr:`Unit.METRE`, else the plain number
        (``50%`` gives 50; the ``%`` is inside the span).
    unit : Unit or None
        None for a bare number ("car 2", "3 drones", "x = 40", "50%").
    approximate : bool
        Hedged ("about", "around", "roughly", "approximately", "approx", "~").
    words : str
        ``text[start:end]``.
    """

    start: int
    end: int
    value: float
    unit: Unit | None
    approximate: bool
    words: str


# ----------------------------------------------------------------------- vocabulary

#: Digit words of a radio digit run ("two-five", "one two zero", "tree fife zero").
_DIGIT_WORDS: dict[str, int] = {
    "zero": 0,
    "nought": 0,
    "naught": 0,
    "oh": 0,
    "one": 1,
    "two": 2,
    "three": 3,
    "tree": 3,
    "four": 4,
    "five": 5,
    "fife": 5,
    "six": 6,
    "seven": 7,
    "eight": 8,
    "nine": 9,
    "niner": 9,
}
#: Digit words that are something else on their own ("the tree", "oh", "fife").
_RUN_ONLY = frozenset({"oh", "tree", "fife"})
_TEENS_TENS = frozenset(
    "ten eleven twelve thirteen fourteen fifteen sixteen seventeen eighteen nineteen "
    "twenty thirty forty fifty sixty seventy eighty ninety".split()
)
_TENS = frozenset("twenty thirty forty fifty sixty seventy eighty ninety".split())
_SCALES = frozenset({"hundred", "thousand", "million", "billion"})
#: Words of a cardinal read by text2num (plus the digit words).
_CARDINAL = frozenset(_DIGIT_WORDS) - _RUN_ONLY | _TEENS_TENS | _SCALES
_NUMBER_WORDS = _CARDINAL | _RUN_ONLY
_SCALE_VALUE = {
    "hundred": Decimal(100),
    "thousand": Decimal(1000),
    "million": Decimal(10**6),
    "billion": Decimal(10**9),
    "dozen": Decimal(12),
}
_ORDINALS = frozenset(
    "first second third fourth fifth sixth seventh eighth ninth tenth eleventh twelfth "
    "thirteenth fourteenth fifteenth sixteenth seventeenth eighteenth nineteenth twentieth "
    "thirtieth fortieth fiftieth sixtieth seventieth eightieth ninetieth hundredth "
    "thousandth millionth".split()
)
#: "tree"/"fife" alone are a digit directly after one of these ("spacing fife metres",
#: "altitude tree"); before a length unit they are a digit too ("tree metres").
_SINGLE_DIGIT_KEYWORDS = frozenset(
    "spacing altitude alt height elevation separation climb descend car veh vehicle group".split()
)
#: Nouns after which "tree" is a tree ("tree line", "tree top").
_TREE_NOUNS = frozenset("line lines top tops cover canopy trunk trunks".split())
#: Words after "and a half" that make "half" part of something else ("and a half circle").
_NOT_HALF_OF_A_LENGTH = frozenset(
    "circle circles ring rings moon turn way hour hours minute minutes second seconds".split()
)
#: Words that make "two thirds", "three quarters" a fraction, which is refused.
_FRACTIONS = frozenset(
    "third thirds quarter quarters fourths fifths sixths sevenths eighths ninths tenths".split()
)
_ORDINAL_SUFFIXES = frozenset({"st", "nd", "rd", "th"})
_NON_FINITE = frozenset({"nan", "inf", "infinity"})
_HEDGES = frozenset({"about", "around", "roughly", "approximately", "approx", "circa"})
_SIGN_WORDS = frozenset({"minus", "negative"})
_PERCENT_WORDS = frozenset({"percent", "pct"})
#: A word before which "tree"/"oh"/"fife" and a leading "point" are nouns, not numbers.
_DETERMINERS = frozenset(
    "the a an this that these those each every any some my our your its their".split()
)
_AXES = frozenset({"x", "y"})
#: Nouns whose number is an identifier ("car 2 to 4 m", "car one two").
_IDENTIFIERS = frozenset(
    "car cars veh vehicle vehicles target targets group groups drone drones uav uavs unit "
    "units number no callsign id".split()
)
#: Words that announce a length or an identifier: a spaced radio digit run ("one two") is
#: read digit by digit only within three words after one of these (or, for three or more
#: digits, before a length unit).
_RADIO_CONTEXT = frozenset(
    "spacing spaced space separation separate gap distance altitude alt height elevation "
    "level radius diameter width side angels climb descend car veh vehicle target unit group "
    "drone uav number callsign id".split()
)
#: A command in radio procedure ("..., over.", "Base to swarm, ...", "niner"/"fife"): there a
#: hyphenated pair of digit words before a unit ("one-two metres") is one number read digit
#: by digit, not a range (a range is said "one to two").
_RADIO_STYLE = re.compile(
    r"(?:^|[.!?;] )\s*[a-z]+(?: [a-z0-9]+)? to [a-z]+(?: [a-z0-9]+)?\s*,"
    r"|(?<![a-z])(?:over|over and out|out)\s*[.!]?\s*$|(?<![a-z])(?:niner|fife)(?![a-z])"
)
#: Words after which "a,b" outside brackets is a coordinate pair.
_COORDINATE_WORDS = frozenset(
    "coordinates coordinate coords position point location waypoint xy corner corners".split()
)
#: Connectors that make "A <c> B <unit>" a range of lengths.
_RANGE_CONNECTORS = frozenset({"-", "to", "or", "and"})
_SENTENCE_BREAKS = frozenset(".,;:!?")
#: Words a "-"/"+" sign may be attached to ("-five", "-inf").
_SIGNABLE = _NUMBER_WORDS | _NON_FINITE | {"point", "half"}
#: Words skipped when looking for a radio keyword ("spacing to about minus two five").
_FILLER = _HEDGES | _SIGN_WORDS | {"to", "at", "of", "is", "be", "by"}
#: Words before a spaced digit run that make it something other than a call sign.
_CALL_SIGN_NOT = _IDENTIFIERS | _RADIO_CONTEXT | _DETERMINERS | _FILLER | {"and", "or"}

# ----------------------------------------------------------------------- units (pint)

#: Operator spellings pint does not know, mapped to a spelling it does.
_UNIT_ALIASES = {
    **{w: "meter" for w in ("mtr", "mtrs", "mtrs.", "metr", "mt", "mts", "metri", "metro")},
    "metros": "meter",
}
#: Spellings pint reads as a unit that are ordinary words here ("in" is a preposition).
_NOT_UNITS = frozenset({"in", "a", "s", "h", "t", "g", "l", "point", "line", "hand"})
#: The (prefix, unit) pairs of pint accepted as operator lengths; pint has many more
#: ("hand", "point", "chain", "rod"...) that are ordinary English words.
_LENGTHS = frozenset(
    {
        ("", "meter"),
        ("centi", "meter"),
        ("milli", "meter"),
        ("kilo", "meter"),
        ("", "foot"),
        ("", "yard"),
        ("", "inch"),
        ("", "mile"),
    }
)


@functools.cache
def _registry() -> pint.UnitRegistry:
    """pint's registry with exact (Decimal) conversion factors; built once.

    pint's own definition cache (the user cache directory) makes a process start ~15x faster
    (0.53 s -> 0.04 s); where that directory cannot be written the registry is parsed afresh.
    """
    try:
        return pint.UnitRegistry(non_int_type=Decimal, cache_folder=":auto:")
    except OSError:
        return pint.UnitRegistry(non_int_type=Decimal)


@functools.lru_cache(maxsize=4096)
def _metres_per(word: str) -> Decimal | None:
    """Metres in one ``word`` (an operator's length unit), or None when it is not one."""
    if word in _NOT_UNITS or not word.isascii() or not word.isalpha() or len(word) > 20:
        return None
    ureg = _registry()
    try:
        candidates = ureg.parse_unit_name(_UNIT_ALIASES.get(word, word))
    except (pint.errors.PintError, ValueError, KeyError, AttributeError):
        return None
    for prefix, name, suffix in candidates:
        if (prefix, name) in _LENGTHS and not suffix:
            return Decimal(ureg.Quantity(Decimal(1), prefix + name).to("meter").magnitude)
    return None


# ----------------------------------------------------------------------- tokens


class _Kind(Enum):
    NUM = "num"
    WORD = "word"
    SYM = "sym"


_TOKEN = re.compile(
    r"(?P<num>[0-9]+(?:\.[0-9]+)?(?:e[+-]?[0-9]+)?|\.[0-9]+(?:e[+-]?[0-9]+)?)"
    r"|(?P<word>[a-z]+(?:'[a-z]+)*)"
    r"|(?P<sym>\S)"
)


@dataclass(frozen=True)
class _Tok:
    kind: _Kind
    text: str
    start: int
    end: int


#: "1.000", "2.500": three decimals ending in zero read as a point or as a thousands
#: separator (refused outside brackets; "(18.288, 9.144)" are coordinates).
_RX_GROUPED_POINT = re.compile(r"[1-9][0-9]{0,2}\.[0-9]{2}0")


def _tokenise(text: str) -> list[_Tok]:
    out = []
    for m in _TOKEN.finditer(text):
        kind = (
            _Kind.NUM
            if m.lastgroup == "num"
            else _Kind.WORD
            if m.lastgroup == "word"
            else _Kind.SYM
        )
        out.append(_Tok(kind, m.group(), m.start(), m.end()))
    return out


@dataclass(frozen=True)
class _Found:
    """A quantity and what the range checks need to know about it."""

    first: int  # token indices, inclusive
    last: int
    start: int
    end: int
    value: Decimal
    metres_per: Decimal | None  # the unit's size in metres; None for a bare number
    percent: bool
    approximate: bool
    literal: str | None  # the digits as written, for a digit number; None for words


_Result = tuple[_Found | None, int]  # (what was read or None, next token index)


class _Reader:
    """Left-to-right reader over the tokens of one text (linear in its length)."""

    def __init__(self, text: str) -> None:
        self.text = text
        self.radio_style = _RADIO_STYLE.search(text) is not None
        self.toks = _tokenise(text)
        depth, self.depth = 0, []
        for t in self.toks:
            self.depth.append(depth)
            if t.kind is _Kind.SYM and t.text in "([":
                depth += 1
            elif t.kind is _Kind.SYM and t.text in ")]":
                depth = max(0, depth - 1)

    # -- small helpers
    def _tok(self, i: int) -> _Tok | None:
        return self.toks[i] if 0 <= i < len(self.toks) else None

    def _word(self, i: int) -> str | None:
        t = self._tok(i)
        return t.text if t is not None and t.kind is _Kind.WORD else None

    def _sym(self, i: int) -> str | None:
        t = self._tok(i)
        return t.text if t is not None and t.kind is _Kind.SYM else None

    def _adjacent(self, i: int, j: int) -> bool:
        a, b = self._tok(i), self._tok(j)
        return a is not None and b is not None and a.end == b.start

    def _fail(self, message: str, first: int, last: int) -> IntentError:
        words = self.text[self.toks[first].start : self.toks[last].end]
        return IntentError(message.format(w=words), words=[words])

    def words_before(self, i: int, n: int = 3) -> list[str]:
        """Up to ``n`` words before token ``i``, nearest first, within the sentence part."""
        out: list[str] = []
        j = i - 1
        while j >= 0 and len(out) < n:
            t = self.toks[j]
            if t.kind is _Kind.SYM and t.text in _SENTENCE_BREAKS:
                break
            if t.kind is _Kind.WORD:
                out.append(t.text)
            j -= 1
        return out

    def word_just_before(self, i: int) -> str | None:
        return self._word(i - 1)

    def _next_word(self, j: int) -> int | None:
        """Index of the word after token ``j``, joined by a space or an in-word hyphen."""
        if self._word(j + 1) is not None and not self._adjacent(j, j + 1):
            return j + 1
        if self._sym(j + 1) == "-" and self._adjacent(j, j + 1) and self._adjacent(j + 1, j + 2):
            if self._word(j + 2) is not None:
                return j + 2
        return None

    # -- entry
    def read(self) -> list[_Found]:
        out: list[_Found] = []
        i = 0
        while i < len(self.toks):
            found, j = self._hedged(i)
            if found is not None:
                out.append(found)
            i = max(j, i + 1)
        return out

    def _hedged(self, i: int) -> _Result:
        t = self.toks[i]
        if (t.kind is _Kind.WORD and t.text in _HEDGES) or (t.kind is _Kind.SYM and t.text == "~"):
            k = i + 1
            if t.text == "approx" and self._sym(k) == "." and self._adjacent(i, k):
                k += 1
            found, j = self._signed(k)
            if found is not None:
                return _replace(found, first=i, start=t.start, approximate=True), j
            return None, i + 1
        return self._signed(i)

    def _signed(self, i: int) -> _Result:
        t = self._tok(i)
        if t is None:
            return None, i + 1
        negative = False
        k = i
        if t.kind is _Kind.WORD and t.text in _SIGN_WORDS:
            negative, k = True, i + 1
        elif self._is_sign(i):
            negative, k = t.text == "-", i + 1
        found, j = self._unsigned(k)
        if k == i:
            return found, j
        if found is None:
            return None, i + 1
        value = -found.value if negative else found.value
        return _replace(found, first=i, start=t.start, value=value), j

    def _is_sign(self, i: int) -> bool:
        """Token ``i`` is a "+"/"-" sign: attached to the number after it, not to a word or
        number before it ("3-4" and "car-2" are hyphens, "x=-12" and "(-5" signs)."""
        t = self._tok(i)
        if t is None or t.kind is not _Kind.SYM or t.text not in "+-":
            return False
        if not self._adjacent(i, i + 1):
            return False
        if not (self.toks[i + 1].kind is _Kind.NUM or self._word(i + 1) in _SIGNABLE):
            return False
        before = self._tok(i - 1)
        attached = self._adjacent(i - 1, i) and before is not None
        return not (attached and (before.kind is not _Kind.SYM or before.text in ".)]"))

    def _unsigned(self, k: int) -> _Result:
        t = self._tok(k)
        if t is None:
            return None, k + 1
        if t.kind is _Kind.NUM:
            return self._digits(k)
        if t.kind is _Kind.WORD:
            if t.text in _NON_FINITE:
                raise self._fail("'{w}' is not a finite number", self._signed_from(k), k)
            return self._words(k)
        return None, k + 1

    def _signed_from(self, k: int) -> int:
        """The first token of the number at ``k`` with its sign symbol, for error words."""
        return k - 1 if self._is_sign(k - 1) else k

    # -- digits
    def _digits(self, k: int) -> _Result:
        lo = self._signed_from(k)
        t = self.toks[k]
        s = t.text
        nxt = self._tok(k + 1)
        if self._in_word(k):
            return None, k + 1  # "foll0w": a typo inside a word, the word is the interpreter's
        if s == "0" and self._hex(k):
            raise self._fail("'{w}' is not a decimal number (hexadecimal?)", k, self._hex(k))
        if nxt is not None and self._adjacent(k, k + 1):
            if nxt.kind is _Kind.NUM and nxt.text.startswith("."):
                raise self._fail("'{w}' is not a number (more than one decimal point)", k, k + 1)
            if nxt.kind is _Kind.WORD and nxt.text in _ORDINAL_SUFFIXES:
                return None, k + 2  # "1st", "2nd": an ordinal, not a quantity
            if nxt.kind is _Kind.SYM and nxt.text in "'\"":
                raise self._fail("'{w}': write the unit out (ft, feet, inch)", k, k + 1)
            if nxt.kind is _Kind.SYM and nxt.text == ",":
                self._check_comma(k)
        if self._word(k + 1) == "point" and self._tok(k + 2) and self.toks[k + 2].kind is _Kind.NUM:
            raise self._fail("'{w}': write the decimal as digits (2.5) or words", k, k + 2)
        if _RX_GROUPED_POINT.fullmatch(s) and self.depth[k] == 0:
            raise self._fail(
                "'{w}' is ambiguous (a decimal point or a thousands separator?): write 1000 or 1.0",
                k,
                k,
            )
        mantissa, _, exponent = s.partition("e")
        if len(exponent.lstrip("+-")) > 3:
            raise self._fail("'{w}' is out of range (scientific notation beyond 1e6)", lo, k)
        mantissa = mantissa.replace(".", "").lstrip("0")
        if len(mantissa) > 15:
            raise self._fail("'{w}' has more digits than can be read exactly", lo, k)
        value = Decimal(s)
        if "e" in s:
            if abs(value) > 10**6:
                raise self._fail("'{w}' is out of range (scientific notation beyond 1e6)", lo, k)
            if value != 0 and float(value) == 0.0:
                raise self._fail("'{w}' is too small to be read exactly", lo, k)
        last = k
        integer = s.isdigit()
        if integer and self._words_at(k, ("and", "a", "half")):
            value, last = value + Decimal("0.5"), k + 3
        elif integer and self._half_unit(k):
            value, last = value + Decimal("0.5"), k + 2
        elif self._word(k + 1) in _SCALE_VALUE and not self._adjacent(k, k + 1):
            value, last = value * _SCALE_VALUE[self._word(k + 1)], k + 1
        return self._tail(k, last, value, literal=s)

    def _in_word(self, k: int) -> bool:
        """Digits ``k`` have letters attached on both sides ("foll0w", "a2b")."""
        return (
            self._word(k - 1) is not None
            and self._adjacent(k - 1, k)
            and self._word(k + 1) is not None
            and self._adjacent(k, k + 1)
        )

    def _hex(self, k: int) -> int:
        """Last token of a hexadecimal literal "0x10"/"0xff" starting at ``k``, or 0."""
        w = self._word(k + 1)
        if w is None or not w.startswith("x") or not self._adjacent(k, k + 1):
            return 0
        if w == "x":
            nxt = self._tok(k + 2)
            return (
                k + 2
                if nxt is not None and nxt.kind is _Kind.NUM and self._adjacent(k + 1, k + 2)
                else 0
            )
        return k + 1 if all(c in "0123456789abcdef" for c in w[1:]) else 0

    def _check_comma(self, k: int) -> None:
        """``k`` is a number directly followed by ","; refuse a thousands/decimal comma."""
        j = k + 2
        signed = self._sym(j) in ("-", "+") and self._adjacent(j, j + 1)
        if signed:
            j += 1
        if not (self._adjacent(k + 1, k + 2) and self._tok(j) and self._tok(j).kind is _Kind.NUM):
            return  # "3, 4" or "3,x": a list comma
        if self.depth[k] > 0:
            return  # "(10,20)", "[0,320]": coordinates
        before = [t.text for t in self.toks[max(0, k - 6) : k] if t.kind is _Kind.WORD]
        pair = (
            signed
            or "." in self.toks[k].text
            or "." in self.toks[j].text
            or bool(_COORDINATE_WORDS & set(before))
            or _AXES <= set(before)
        )
        if not pair:
            raise self._fail(
                "'{w}' is ambiguous (thousands separator or decimal comma?): "
                "write 1000 or 2.5, or put coordinates in brackets",
                k,
                j,
            )

    def _half_unit(self, k: int) -> bool:
        """ "two and half metres" (no "a"): a half only right before a length unit."""
        after = self._word(k + 3)
        return self._words_at(k, ("and", "half")) and after is not None and bool(_metres_per(after))

    def _words_at(self, k: int, words: tuple[str, ...]) -> bool:
        return all(self._word(k + 1 + n) == w for n, w in enumerate(words))

    # -- unit, percent, speed after a number ending at token ``last``
    def _tail(self, first: int, last: int, value: Decimal, literal: str | None) -> _Result:
        metres_per: Decimal | None = None
        percent = False
        j = last + 1
        if self._sym(j) == "-" and self._adjacent(last, j) and self._adjacent(j, j + 1):
            j += 1  # "3-metre", "ten-metre"
        w = self._word(j)
        if w is not None and not (
            self._tok(j + 1) and self._adjacent(j, j + 1) and self.toks[j + 1].kind is _Kind.NUM
        ):
            metres_per = _metres_per(w)
        self._refuse_and_fraction(first, last)
        if metres_per is not None:
            last = j
            per_side = self._word(last + 2) in ("side", "edge")  # "6 m per side": a size
            if self._sym(last + 1) == "/" or (self._word(last + 1) == "per" and not per_side):
                end = last + 2 if self._tok(last + 2) is not None else last + 1
                raise self._fail(
                    "'{w}' is a speed or a rate; only lengths can be given", first, end
                )
            if self._unit_and_a_half(last):  # "a metre and a half", "two feet and a half"
                if value != value.to_integral_value():
                    raise self._fail("'{w}' cannot be read as one number", first, last + 3)
                value, last = value + Decimal("0.5"), last + 3
            self._refuse_and_fraction(first, last)
        elif self._sym(last + 1) == "%":
            percent, last = True, last + 1
        elif self._word(last + 1) in _PERCENT_WORDS:
            percent, last = True, last + 1
        elif self._word(last + 1) == "per" and self._word(last + 2) == "cent":
            percent, last = True, last + 2
        return self._found(first, last, value, metres_per, percent, literal), last + 1

    def _unit_and_a_half(self, unit: int) -> bool:
        """The unit at token ``unit`` is followed by "and a half" that belongs to it."""
        if not self._words_at(unit, ("and", "a", "half")):
            return False
        half = unit + 3
        if self._sym(half + 1) == "-" and self._adjacent(half, half + 1):
            return False  # "and a half-circle"
        nxt = self._word(half + 1)
        if nxt is not None and (nxt in _NOT_HALF_OF_A_LENGTH or nxt == "dozen"):
            return False
        return nxt is None or _metres_per(nxt) is None  # "and a half metre": its own length

    def _refuse_and_fraction(self, first: int, last: int) -> None:
        """Refuse "two and a quarter", "a metre and three quarters": a partial value."""
        if self._word(last + 1) != "and":
            return
        j = last + 2
        if self._word(j) in ("a", "one", "two", "three"):
            j += 1
        w = self._word(j)
        if w == "third":  # "car 1 and a third car": an ordinal
            nxt = self._word(j + 1)
            if not (nxt is None or nxt == "of" or _metres_per(nxt) is not None):
                return
        if w in _FRACTIONS:
            raise self._fail("'{w}' is a fraction: give the value in digits", first, j)

    def _found(
        self,
        first: int,
        last: int,
        value: Decimal,
        metres_per: Decimal | None,
        percent: bool,
        literal: str | None,
    ) -> _Found:
        if not value.is_finite():  # pragma: no cover - every path above is finite
            raise self._fail("'{w}' is not a finite number", first, last)
        return _Found(
            first=first,
            last=last,
            start=self.toks[first].start,
            end=self.toks[last].end,
            value=value,
            metres_per=metres_per,
            percent=percent,
            approximate=False,
            literal=literal,
        )

    # -- words
    def _words(self, k: int) -> _Result:
        w = self.toks[k].text
        if w == "half":
            return self._half(k)
        if w == "point":
            return self._leading_point(k)
        if w == "a":
            nxt = self._word(k + 1)
            if nxt in _SCALE_VALUE:
                return self._number_words(k, first_word="one")
            if nxt == "half":
                found, j = self._half(k + 1)
                return (
                    (_replace(found, first=k, start=self.toks[k].start), j)
                    if found
                    else (
                        None,
                        k + 1,
                    )
                )
            unit = _metres_per(nxt) if nxt is not None and len(nxt) > 2 else None
            if unit is not None and not nxt.endswith("s") and nxt != "feet":
                return self._tail(k, k, Decimal(1), literal=None)  # "a metre apart"
            return None, k + 1
        if w not in _NUMBER_WORDS:
            return None, k + 1
        return self._number_words(k)

    def _half(self, k: int) -> _Result:
        """ "half a metre", "half metre", "half a dozen"; else "half" is not a number."""
        j = k
        if self._word(j + 1) == "a":
            j += 1
        nxt = self._word(j + 1)
        if nxt == "dozen":
            return self._tail(k, j + 1, Decimal(6), literal=None)
        if nxt is not None and _metres_per(nxt) is not None:
            return self._tail(k, j, Decimal("0.5"), literal=None)
        return None, k + 1

    def _leading_point(self, k: int) -> _Result:
        """ "point five metres" = 0.5 m; a leading "point" only before a length unit."""
        if self.word_just_before(k) in _DETERMINERS:
            return None, k + 1
        digits, last = self._decimal_digits(k)
        if not digits:
            return None, k + 1
        nxt = self._word(last + 1)
        if nxt is None or _metres_per(nxt) is None:
            return None, k + 1
        return self._tail(k, last, Decimal("0." + digits), literal=None)

    def _decimal_digits(self, point: int) -> tuple[str, int]:
        """Digit words after the word "point" at ``point``: (digits, last token index)."""
        digits, last = "", point
        j = self._next_word(point)
        while j is not None and self._word(j) in _DIGIT_WORDS:
            digits += str(_DIGIT_WORDS[self.toks[j].text])
            last = j
            if len(digits) > 15:
                raise self._fail("'{w}' has more digits than can be read exactly", point, j)
            j = self._next_word(j)
        if not digits and j is not None and self._word(j) in _CARDINAL:
            raise self._fail("'{w}': say the decimals digit by digit", point, j)
        return digits, last

    def _number_words(self, k: int, first_word: str | None = None) -> _Result:
        """A run of number words from token ``k`` (a cardinal or a radio digit run)."""
        words = [first_word or self.toks[k].text]
        idx = [k]
        joiners: list[str] = []
        while True:
            j = self._next_word(idx[-1])
            if j is None:
                break
            w = self.toks[j].text
            if w in _NUMBER_WORDS:
                pass
            elif w == "and" and words[-1] in _SCALES and self._next_word(j) is not None:
                after = self._next_word(j)
                if self.toks[after].text not in _CARDINAL:
                    break
                words.append("and")
                joiners.append(" ")
                idx.append(j)
                j = after
                w = self.toks[j].text
            else:
                break
            joiners.append("-" if j == idx[-1] + 2 else " ")
            words.append(w)
            idx.append(j)
            if len(words) > 30:
                raise self._fail("'{w}' is too long to be one number", k, j)
        last = idx[-1]
        after = self._next_word(last)
        # "twenty-first", "one hundred and first": an ordinal
        if after is not None and self.toks[after].text in _ORDINALS:
            if words[-1] in _TENS or words[-1] in _SCALES:
                return None, after + 1
        if after is not None and self.toks[after].text == "and" and words[-1] in _SCALES:
            ordinal = self._next_word(after)
            if ordinal is not None and self.toks[ordinal].text in _ORDINALS:
                return None, ordinal + 1
        single_radio = len(words) == 1 and words[0] in _RUN_ONLY
        if single_radio and not self._single_digit_word(k):
            return None, k + 1
        if after is not None and self.toks[after].text == "dash":
            other = self._next_word(after)
            if other is not None and self.toks[other].text in _NUMBER_WORDS:
                raise self._fail(
                    "'{w}': a range or one number read digit by digit? give one value in digits",
                    k,
                    other,
                )
        if after is not None and self.toks[after].text in _FRACTIONS:
            raise self._fail("'{w}' is a fraction: give the value in digits", k, after)
        digit_run = len(words) > 1 and all(w in _DIGIT_WORDS for w in words)
        if digit_run:
            if words[0] in _RUN_ONLY and self.word_just_before(k) in _DETERMINERS:
                return None, k + 1  # "the tree two metres away": a tree, then two metres
            value = Decimal("".join(str(_DIGIT_WORDS[w]) for w in words))
            if len(words) > 15:
                raise self._fail("'{w}' has more digits than can be read exactly", k, last)
        elif len(words) == 1 and words[0] in _DIGIT_WORDS:
            value = Decimal(_DIGIT_WORDS[words[0]])
        else:
            if any(w in _RUN_ONLY for w in words):
                raise self._fail("'{w}' cannot be read as one number", k, last)
            try:
                value = Decimal(text2num(" ".join(words).replace("niner", "nine"), "en"))
            except (ValueError, InvalidOperation):
                raise self._fail("'{w}' cannot be read as one number", k, last) from None
        # decimals, halves, dozens
        decimals = False
        if after is not None and self.toks[after].text == "point":
            digits, point_last = self._decimal_digits(after)
            if digits:
                value = value + Decimal("0." + digits)
                last, decimals = point_last, True
        if not decimals and not digit_run and self._words_at(last, ("and", "a", "half")):
            value, last = value + Decimal("0.5"), last + 3
        elif not decimals and not digit_run and self._half_unit(last):  # "two and half metres"
            value, last = value + Decimal("0.5"), last + 2
        elif self._word(last + 1) == "dozen" and not self._adjacent(last, last + 1):
            value, last = value * 12, last + 1
        found, j = self._tail(k, last, value, literal=None)
        radio_word = self.radio_style and self._word(k - 1) in (
            "and",
            "or",
            ",",
            "vehicles",
            "vehicle",
        )
        if (
            single_radio
            and found.metres_per is None
            and not self._after_keyword(k)
            and not radio_word
        ):
            return None, k + 1  # "tree"/"fife" alone and not before a unit: a word
        if digit_run:
            self._check_radio(found, joiners, k)
        return found, j

    def _after_keyword(self, k: int) -> bool:
        """Token ``k`` follows a length/identifier keyword directly ("spacing fife")."""
        return self._word(k - 1) in _SINGLE_DIGIT_KEYWORDS and not self._adjacent(k - 1, k)

    def _single_digit_word(self, k: int) -> bool:
        """ "tree"/"fife" at ``k`` may be a digit on its own: directly after a keyword or
        before a length unit (checked by the caller), never after a determiner ("the tree",
        "a fife") or before a noun ("tree line"); "oh" alone is never a digit."""
        w = self.toks[k].text
        if w == "oh" or self.word_just_before(k) in _DETERMINERS:
            return False
        return self._word(k + 1) not in _TREE_NOUNS

    def _call_sign_position(self, found: _Found) -> bool:
        """A spaced run at the head of a sentence part, after one or two plain words and
        before "," or ":" ("Hawk one two, follow car 3"): a call sign, for the interpreter."""
        if self._sym(found.last + 1) not in (",", ":"):
            return False
        words = 0
        j = found.first - 1
        while j >= 0 and self.toks[j].kind is _Kind.WORD:
            w = self.toks[j].text
            if w in _CALL_SIGN_NOT or w in _NUMBER_WORDS:
                return False
            words += 1
            j -= 1
        if j >= 0 and self._sym(j) not in (".", "!", "?", ";", ":", ","):
            return False
        return 1 <= words <= 2

    def _check_radio(self, found: _Found, joiners: list[str], k: int) -> None:
        """Refuse a radio digit run whose reading is not clear (see the module rules)."""
        n_digits = sum(
            1 for j in range(found.first, found.last + 1) if self._word(j) in _DIGIT_WORDS
        )
        spaced = " " in joiners
        before = [w for w in self.words_before(k, 8) if w not in _FILLER][:3]
        context = bool(_RADIO_CONTEXT & set(before))
        unit_run = n_digits >= 3 and found.metres_per is not None
        if spaced and not context and not unit_run and not self._call_sign_position(found):
            raise self._fail(
                "'{w}': one number read digit by digit, or separate numbers? "
                "hyphenate it (two-five) or write digits",
                found.first,
                found.last,
            )
        run = [self.toks[j].text for j in range(found.first, found.last + 1)]
        digits = [_DIGIT_WORDS[w] for w in run if w in _DIGIT_WORDS]
        consecutive = len(digits) == 2 and digits[1] == digits[0] + 1
        radio = self.radio_style and not spaced
        if consecutive and found.metres_per is not None and not radio:
            raise self._fail(
                "'{w}': a range or one number read digit by digit? give one value in digits",
                found.first,
                found.last,
            )


def _replace(found: _Found, **changes: object) -> _Found:
    return _Found(**{**found.__dict__, **changes})


# ----------------------------------------------------------------------- pairs


def _check_pairs(reader: _Reader, found: list[_Found]) -> None:
    """Refuse ranges of lengths ("3-4 m", "3 to 4 metres") and unsure digit groupings."""
    text = reader.text
    for a, b in itertools.pairwise(found):
        between = text[a.end : b.start].strip()
        before = reader.words_before(a.first, 3)
        just_before = reader.word_just_before(a.first)
        exempt = bool(_AXES & set(before)) or just_before in _IDENTIFIERS
        lengths = a.metres_per is not None or b.metres_per is not None
        if between in _RANGE_CONNECTORS and lengths and not exempt:
            if between == "and" and just_before != "between":
                continue
            if between == "to" and just_before == "from":
                continue  # "from 3 m to 4 m": a change or an extent, the interpreter decides
            start = a.start
            if between == "and":
                start = reader.toks[a.first - 1].start  # "between 3 and 4 m"
            words = text[start : b.end]
            raise IntentError(f"'{words}' is a range: give one value", words=[words])
        if between == "" and not exempt and reader.depth[a.first] == 0:
            bare_int = a.literal is not None and a.literal.isdigit() and a.metres_per is None
            grouped = (
                b.literal is not None
                and b.literal.isdigit()
                and len(b.literal) == 3
                and len(a.literal or "") <= 3
            )
            if bare_int and not a.percent and (b.metres_per is not None or grouped):
                words = text[a.start : b.end]
                raise IntentError(
                    f"'{words}': one number with grouped digits, or two numbers? write it "
                    "without spaces, or separate the numbers",
                    words=[words],
                )


def _quantity(text: str, f: _Found) -> Quantity:
    metres = f.value * f.metres_per if f.metres_per is not None else f.value
    value = float(metres)
    if not math.isfinite(value):
        words = text[f.start : f.end]
        raise IntentError(f"'{words}' is not a finite number", words=[words])
    return Quantity(
        start=f.start,
        end=f.end,
        value=value,
        unit=Unit.METRE if f.metres_per is not None else None,
        approximate=f.approximate,
        words=text[f.start : f.end],
    )


def find_quantities(text: str) -> list[Quantity]:
    """Every number in ``text`` (normalised), left to right, non-overlapping.

    Parameters
    ----------
    text : str
        Output of :func:`uavgent.outer.normalise.normalise` (``.text``).

    Returns
    -------
    list of Quantity
        Lengths in metres (:attr:`Unit.METRE`), other numbers bare (``unit=None``).

    Raises
    ------
    IntentError
        For any number that cannot be read exactly; ``words`` names it.

    >>> [(q.words, q.value, q.unit) for q in find_quantities("car 2 at about 1.5 km")]
    [('2', 2.0, None), ('about 1.5 km', 1500.0, <Unit.METRE: 'm'>)]
    """
    reader = _Reader(text)
    found = reader.read()
    _check_pairs(reader, found)
    return [_quantity(text, f) for f in found]

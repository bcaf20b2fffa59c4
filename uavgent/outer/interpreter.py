"""Outer layer: ground a natural-language command into an :class:`~uavgent.intent.Intent`.

:class:`Interpreter` is the backend protocol. :class:`RuleInterpreter` (the default) is a
deterministic, dependency-free implementation of the paper's "Motion Descriptor" prompt
(appendix), applied literally:

1. ``mode`` is ``"track"`` if the command mentions tracking, following, escorting or
   keeping a formation around (moving) targets -- verbs *track, follow, chase, pursue,
   escort, shadow, dragnet* or a grounded target mention; ``"search"`` if it mentions
   searching, scanning, exploring or patrolling (*search, scan, explore, patrol, sweep,
   comb, survey, locate, find, look for*); ``"stationary"`` otherwise. Search wins over
   track (a search command's "encircle the person" is what happens on detection).
2. ``tracking`` is ``mode == "track"``.
3. each group corresponds to one target mentioned ("car 1", "car1", "car one", "the
   first car", "the red car" via ``context.target_labels``). Collective mentions ("the
   cars", "all three", "the suspects", "the group of cars", "all the targets") give ONE
   group with ``all_targets=True``; "each car"/"every target" gives one group per target.
4. ``formation`` is the shape mentioned (aliases: ring/encircle/encirclement/surround/
   dragnet -> circle, wedge/vee/chevron -> v, plus -> cross, box -> cube, lattice ->
   grid, column/row -> line), ``"grid"`` if none.
5. ``even_split`` is true only for the words *evenly*, *equally*, *balanced*.
6. ``spacing``: the number given ("3 m", "three metres", "1.5m apart", "spacing of 4"),
   default 2 m. Units m / metre(s) / meter(s) / cm / ft / foot / feet / km.

Beyond the prompt: altitude ("at 15 m altitude", "fly at twenty metres", "height 12",
"fly higher"), search regions (named, boxes, polygons, "within R m of (x, y)"), the
formation taken on detection, multi-group shape lists, drone counts per group, and edits
of the current intent.

Fresh command vs edit (decided in this order)
---------------------------------------------
* A *stop* phrase ("stop", "stop tracking ...", "hold position", "halt", "freeze",
  "don't follow ...") with no new mode verb edits the current intent (or an empty one):
  mode ``stationary``, ``tracking`` false, ``hold_position`` true, groups kept.
  "stop tracking car 2" drops only car 2 (stationary when no group is left).
* A *resume* phrase ("resume", "resume tracking", "continue following", "track ...
  again") with a current intent and no other mode verb restores track (or search) mode
  on the current groups (or region).
* A command with a mode verb (track/search words above) is FRESH: built from defaults,
  nothing is carried over from ``current``.
* Otherwise, with a current intent, it is an EDIT: the new intent is ``current`` with
  only the mentioned things changed (formations, groups, spacing, altitude, even split,
  region) and ``raw_text`` replaced. An edit that changes nothing is an error.
* Otherwise (no current intent): edit words ("now", "change", "switch", "instead",
  "set", "increase", "make it/them/group ...", "group 2", relative changes) are an
  :class:`IntentError` (nothing to edit); a command that mentions targets is a fresh
  track command; one with only a shape/parameters is a fresh stationary command; a
  command with nothing recognisable is an :class:`IntentError`.

Grounding failures always raise :class:`IntentError` naming the words at fault: unknown
targets ("car 7"), ambiguous ones ("the car" with three cars), unsupported shapes
(hexagon, star, ...), regions without area, search without a region, altitude/spacing
outside the context limits, "group 4" with three groups, shape/group count mismatches.

Every meaningful word is accounted for, or the command is refused (decision 019): a
number, unit, ordinal, edit or negation word the passes did not place, a vague amount
("a couple of metres", "big", "rooftop height") or an action the swarm does not have
("land", "turn off collision avoidance") raises :class:`IntentError` naming it. A length
with no spacing/altitude keyword is refused ("follow car 2, 8 m": spacing or altitude?)
unless it directly follows a shape ("a circle 3 m"). Numbers come from
:mod:`uavgent.outer.numbers` (exact, pint units, radio digit runs; ambiguous ones
refused), regions from :mod:`uavgent.outer.regions` (a lark grammar; explicit
coordinates beat a named region), misspelt command words are corrected by
:mod:`uavgent.outer.typos`. Formation sizes ("a circle of radius 5 m", "10 m on a side")
set :attr:`~uavgent.intent.Intent.formation_size`. Structure words: "together" (one
combined group), "individually" / "each in its own", "the other two" / "the rest",
"except" / "nothing on", "drop" / "forget" / "leave", "swap the formations of ...",
"same formation" / "in that formation", "respectively" / "in that order"; call signs and
radio words ("Rescue Two: ...", "..., over") carry no order.

The word lists, tables and regular expressions are data in :mod:`uavgent.outer.lexicon`.

Deterministic and pure; typically 0.1-0.5 ms per command.
"""

from __future__ import annotations

import functools
import itertools
import math
import re
import unicodedata
from collections.abc import Callable, Iterable, Iterator, Sequence
from dataclasses import dataclass, field, replace

import numpy as np
from pydantic import ValidationError
from rapidfuzz.distance import OSA

from uavgent.backend import Backend
from uavgent.formations import FORMATIONS
from uavgent.intent import (
    FormationSize,
    Intent,
    IntentError,
    InterpretContext,
    SearchRegion,
    altitude_problem,
    geofence_problem,
    require_valid,
    spacing_problem,
)
from uavgent.outer.base import Interpreter
from uavgent.outer.corrections import apply_corrections
from uavgent.outer.lexicon import (
    ARTICLES,
    CLAUSE_PUNCT,
    CLAUSE_WORDS,
    COLORS,
    DRONE_WORDS,
    EDIT_WORDS,
    ENUM_MARKERS,
    EVEN_SPLIT_WORDS,
    GENERIC_NOUNS,
    GROUP_NOUNS,
    GROUP_PLURALS,
    GUARD_WORDS,
    IRREGULAR_SINGULAR,
    KNOWN_WORDS,
    MEANINGFUL_WORDS,
    NUMERIC,
    ORDINALS,
    PERSON_NOUNS,
    RAW,
    REGION_SYNONYMS,
    RX_ADD,
    RX_ALT_ABS,
    RX_ALT_AT,
    RX_ALT_REL,
    RX_ALT_REL_STEP,
    RX_ALT_VERB,
    RX_BAD_NUMBER,
    RX_CALL_SIGN_NAMED,
    RX_CALL_SIGN_PREFIX,
    RX_DETECT,
    RX_DRONES,
    RX_DROP,
    RX_EVEN_PHRASE,
    RX_EXCEPT,
    RX_EXPAND,
    RX_FROM_TRACKING,
    RX_INDIVIDUALLY,
    RX_LENGTH,
    RX_LOOKFOR,
    RX_MERGE,
    RX_ON_ITS_OWN,
    RX_OTHERS,
    RX_RADIO_END,
    RX_REPLACED_SHAPE,
    RX_RESPECTIVELY,
    RX_RESUME,
    RX_SAME,
    RX_SEARCH_NOUN,
    RX_SHIFT,
    RX_SIZES,
    RX_SPACING,
    RX_SPACING_FACTOR,
    RX_SPACING_REL,
    RX_STOP,
    RX_SWAP,
    RX_TOGETHER,
    RX_UNKNOWN_REGION,
    RX_UNSUPPORTED_PHRASE,
    SEARCH_TARGET_STOP,
    SEARCH_VERBS,
    SHAPE_WORDS,
    SMALL,
    TARGET_NOUNS,
    TENS,
    TRACK_VERBS,
    TRANS,
    TYPO_TARGETS,
    UNIT_FACTOR,
    UNIT_NAMES_UNSUPPORTED,
    UNIT_WORDS,
    UNSUPPORTED_SHAPES,
    UNSUPPORTED_WORDS,
    VAGUE_WORDS,
    VEHICLE_NOUNS,
)
from uavgent.outer.normalise import normalise
from uavgent.outer.numbers import find_quantities
from uavgent.outer.regions import find_regions
from uavgent.outer.typos import COMMAND_WORDS, correct_word

__all__ = [
    "EVEN_SPLIT_WORDS",
    "MAX_COMMAND_CHARS",
    "SHAPE_WORDS",
    "UNSUPPORTED_SHAPES",
    "Interpreter",
    "RuleInterpreter",
    "interpret",
]

MAX_COMMAND_CHARS = 2000


# ------------------------------------------------------------------------- tokens


@dataclass(slots=True)
class _Tok:
    text: str  # normalised text (numbers as digits, units as m/ft/km/cm, ordinals "ordN")
    start: int  # span in the prepared (lower-case) command
    end: int
    num: float | None = None
    ordinal: int | None = None
    src: str = ""  # first original word ("one" for a "1" written as a word)


def _numtext(v: float) -> str:
    if math.isfinite(v) and v == int(v) and abs(v) < 1e15:
        return str(int(v))
    return repr(float(v))


def _as_int(v: float | None) -> int | None:
    if v is None or not math.isfinite(v) or v != int(v) or abs(v) > 1e6:
        return None
    return int(v)


def _raw_tokens(s: str) -> list[_Tok]:
    out: list[_Tok] = []
    for m in RAW.finditer(s):
        t = m.group()
        if NUMERIC.fullmatch(t):
            out.append(_Tok(t, m.start(), m.end(), num=float(t), src=t))
        else:
            out.append(_Tok(t, m.start(), m.end(), src=t))
    # "1st", "2nd", "3rd", "4th": an integer directly followed by an ordinal suffix
    merged: list[_Tok] = []
    i = 0
    while i < len(out):
        t = out[i]
        if (
            t.num is not None
            and i + 1 < len(out)
            and out[i + 1].start == t.end
            and out[i + 1].text in ("st", "nd", "rd", "th")
            and _as_int(t.num) is not None
            and t.num > 0
        ):
            k = int(t.num)
            merged.append(_Tok(f"ord{k}", t.start, out[i + 1].end, ordinal=k, src=t.text))
            i += 2
            continue
        merged.append(t)
        i += 1
    return merged


def _read_number(toks: list[_Tok], i: int) -> tuple[float | None, int]:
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


def _command_tokens(s: str, correct: Callable[[str], str]) -> list[_Tok]:
    """Tokens of a normalised command: numbers from the numbers stage
    (:func:`uavgent.outer.numbers.find_quantities`: exact, with units in metres, or an
    IntentError), words typo-corrected, ordinals and unit words as in :func:`_tokens`."""
    out: list[_Tok] = []
    pos = 0

    def words(a: int, b: int) -> None:
        for t in _tokens(s[a:b], correct, numbers=False):
            out.append(replace(t, start=t.start + a, end=t.end + a))

    for q in find_quantities(s):
        words(pos, q.start)
        out.append(_Tok(_numtext(q.value), q.start, q.end, num=q.value, src=q.words))
        if q.unit is not None:
            out.append(_Tok("m", q.end, q.end, src=""))
        elif q.words.endswith(("%", "percent", "per cent")):
            out.append(_Tok("%", q.end, q.end, src=""))
        pos = q.end
    words(pos, len(s))
    return out


def _tokens(
    s: str, correct: Callable[[str], str] | None = None, *, numbers: bool = True
) -> list[_Tok]:
    raw = _raw_tokens(s)
    if correct is not None:  # misspelt words -> command words (src keeps the original)
        raw = [
            _Tok(correct(t.text), t.start, t.end, t.num, t.ordinal, t.src)
            if t.num is None and t.text.isalpha()
            else t
            for t in raw
        ]
    out: list[_Tok] = []
    i = 0
    while i < len(raw):
        t = raw[i]
        val, j = _read_number(raw, i) if numbers else (None, i)
        if val is not None and j > i:
            out.append(_Tok(_numtext(val), t.start, raw[j - 1].end, num=val, src=t.src))
            i = j
            continue
        if t.text in ORDINALS:
            k = ORDINALS[t.text]
            out.append(_Tok(f"ord{k}", t.start, t.end, ordinal=k, src=t.text))
        elif t.text in UNIT_WORDS:
            out.append(_Tok(UNIT_WORDS[t.text], t.start, t.end, src=t.text))
        else:
            out.append(t)
        i += 1
    return out


def _prepare(text: str) -> str:
    return unicodedata.normalize("NFKC", text).translate(TRANS).lower()


def _corrector(ctx: InterpretContext) -> Callable[[str], str]:
    """Typo correction against the command words and this context's names and labels."""
    own = {
        w
        for text in (*ctx.target_names, *ctx.target_labels.values(), *ctx.regions)
        for w in _prepare(text).replace("_", " ").split()
        if w.isalpha()
    }
    known = KNOWN_WORDS | _pattern_words() | frozenset(own)
    vocabulary = sorted(COMMAND_WORDS | own | _label_colours(ctx))

    def correct(word: str) -> str:
        return correct_word(word, known, vocabulary)

    return correct


@functools.cache
def _pattern_words() -> frozenset[str]:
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


#: A word of a relative altitude change that means down ("drop a little lower", "take it down").
_RX_DOWN = re.compile(r"\b(?:lower|down|descend|drop|decrease|reduce)\b")


def _label_colours(ctx: InterpretContext) -> frozenset[str]:
    """Colour words of the context's labels ("red car" -> "red")."""
    return frozenset(
        w for label in ctx.target_labels.values() for w in _prepare(label).split() if w in COLORS
    )


def _name_tokens(name: str) -> tuple[str, ...]:
    """Word/number tokens of a target, label or region name ("car_1" -> ("car", "1"))."""
    return tuple(t.text for t in _tokens(_prepare(name)) if t.num is not None or t.text.isalpha())


def _singular(w: str) -> str:
    if w in IRREGULAR_SINGULAR:
        return IRREGULAR_SINGULAR[w]
    if len(w) > 4 and w.endswith(("ches", "shes", "sses", "xes")):
        return w[:-2]
    if len(w) > 3 and w.endswith("s") and not w.endswith("ss"):
        return w[:-1]
    return w


def _is_plural(w: str) -> bool:
    return _singular(w) != w


# ----------------------------------------------------------------------- parse doc


class _Doc:
    """Tokenised command with a claim mask and regex search on a masked view."""

    def __init__(self, prepared: str, correct: Callable[[str], str] | None = None) -> None:
        self.s = prepared
        self.toks = _tokens(prepared) if correct is None else _command_tokens(prepared, correct)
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


@dataclass
class _Mention:
    a: int
    b: int
    words: str
    names: tuple[str, ...]
    all_targets: bool = False
    each: bool = False
    collective: bool = False


@dataclass
class _GroupRef:
    a: int
    b: int
    words: str
    index: int | None  # 0-based; None = every group


@dataclass
class _Shape:
    k: int
    shape: str
    words: str


_SEVERAL_NAMED = "several formations named; say which group gets which"
_SEVERAL_ON_DETECT = "several formations for when the target is found"


def _distinct_shapes(shapes: Iterable[_Shape]) -> list[str]:
    """The formations named in ``shapes``, without repeats, in order of mention."""
    return list(dict.fromkeys(s.shape for s in shapes))


def _only_shape(shapes: Sequence[_Shape], message: str) -> str | None:
    """The one formation named in ``shapes`` (None if none).

    Raises
    ------
    IntentError
        ``message`` when several distinct formations are named, naming all their words.
    """
    distinct = _distinct_shapes(shapes)
    if len(distinct) > 1:
        raise IntentError(message, [s.words for s in shapes])
    return distinct[0] if distinct else None


@dataclass
class _Value:
    value: float
    words: str
    k: int
    relative: bool = False


@dataclass
class _Targets:
    """Lookup tables built from the context's target names and labels."""

    names: tuple[str, ...]
    seqs: dict[tuple[str, ...], str] = field(default_factory=dict)
    labels: dict[tuple[str, ...], str] = field(default_factory=dict)
    classes: dict[str, list[str]] = field(default_factory=dict)
    by_index: dict[tuple[str, int], str] = field(default_factory=dict)
    labelled: set[str] = field(default_factory=set)

    @classmethod
    def build(cls, ctx: InterpretContext) -> _Targets:
        t = cls(ctx.target_names)
        for name in ctx.target_names:
            toks = _name_tokens(name)
            if not toks:
                continue
            t.seqs[toks] = name
            alpha = [w for w in toks if w.isalpha()]
            if alpha:
                noun = _singular(alpha[-1])
                t.classes.setdefault(noun, []).append(name)
                idx = _as_int(float(toks[-1])) if NUMERIC.fullmatch(toks[-1]) else None
                if idx is not None:
                    t.by_index[(noun, idx)] = name
        for name, label in ctx.target_labels.items():
            toks = tuple(w for w in _name_tokens(label) if w not in ARTICLES)
            if not toks:
                continue
            t.labels[toks] = name
            t.labelled.add(name)
            alpha = [w for w in toks if w.isalpha()]
            if alpha:
                members = t.classes.setdefault(_singular(alpha[-1]), [])
                if name not in members:
                    members.append(name)
        return t

    def members(self, noun: str) -> list[str] | None:
        """Targets a singular noun refers to; None if the noun is not a target noun."""
        if noun in self.classes:
            return list(self.classes[noun])
        if noun in GENERIC_NOUNS:
            return list(self.names)
        if noun == "vehicle":  # each target once, even when a label names it again
            ms = [n for c, m in self.classes.items() if c in VEHICLE_NOUNS for n in m]
            return list(dict.fromkeys(ms))
        if noun in PERSON_NOUNS:
            ms = [n for c, m in self.classes.items() if c in PERSON_NOUNS for n in m]
            return list(dict.fromkeys(ms))
        if noun in TARGET_NOUNS:
            return []
        return None

    def ordered(self, noun: str, members: list[str]) -> list[str]:
        idx = {n: i for (c, i), n in self.by_index.items() if c == noun}
        if members and all(m in idx for m in members):
            return sorted(members, key=idx.__getitem__)
        return members


# --------------------------------------------------------------------- the parser


class _Parse:
    """One command. Passes claim tokens so later passes cannot reuse them, in this order:
    regions -> detection clauses / "search area" nouns -> stop/resume phrases -> mode verbs
    -> drone counts -> keyword numbers (altitude, spacing) -> targets and group numbers ->
    leftover lengths (spacing) -> shapes -> even-split / edit / enumeration words; then
    :meth:`_build` decides stop / resume / fresh / edit (see the module docstring)."""

    def __init__(self, text: str, ctx: InterpretContext, current: Intent | None) -> None:
        self.raw = text
        self.ctx = ctx
        self.current = current
        correct = _corrector(ctx)
        prepared = apply_corrections(normalise(text).text, frozenset(SHAPE_WORDS))
        prepared = re.sub(r"[a-z]+", lambda m: correct(m.group()), prepared)  # typos, regions too
        self.doc = _Doc(prepared, correct)
        self.tg = _Targets.build(ctx)
        self.regions: list[tuple[SearchRegion, str, int, bool]] = []  # region, words, k, explicit
        self.expand: tuple[float, str] | None = None
        self.stop: tuple[int, int, str | None] | None = None
        self.resume: tuple[int, int, str | None] | None = None
        self.track_k: list[int] = []
        self.search_k: list[int] = []
        self.mentions: list[_Mention] = []
        self.group_refs: list[_GroupRef] = []
        self.alt_abs: list[_Value] = []
        self.alt_rel: list[_Value] = []
        self.spacing_abs: list[_Value] = []
        self.spacing_rel: list[_Value] = []
        self.drones: list[tuple[int, str, int, bool]] = []
        self.shapes: list[_Shape] = []
        self.even = False
        self.edit_words: list[str] = []
        self.enum_markers: list[int] = []
        self.unknown_region: str | None = None
        self.sizes: list[tuple[FormationSize, str]] = []
        self.shift: tuple[float, float, str] | None = None
        self.spacing_factor: list[tuple[float, str]] = []  # "double the spacing"
        self.search_noun = False  # "the search zone is ..."
        self.together: set[int] = set()  # clauses that combine their targets
        self.individually = False
        self.dropped: list = []  # mentions / group refs to drop from the current intent
        self.swap: str | None = None
        self.same: str | None = None
        self.respectively = False
        self.add: str | None = None  # "add the blue car too"
        self.merge: str | None = None  # "merge back into a single circle"
        self._structural: list[bool] = []

    # ------------------------------------------------------------------ passes
    def run(self) -> Intent:
        self._radio()
        self._regions()
        self._detection_and_nouns()
        self._stop_resume()
        self._structural = list(self.doc.claimed)  # regions, detection, stop/resume words
        self._mode_verbs()
        self._drone_counts()
        self._sizes()
        self._numbers()
        self._targets()
        self._structure()
        self._lengths()
        self._shapes()
        self._replaced_shapes()
        self._misc_words()
        self._account()
        return self._build()

    def _radio(self) -> None:
        """Call signs and radio words carry no order: "Rescue Two: ...", "Hawk One, ...",
        "... over." are claimed (a prefix that names a verb, shape, target, parameter or
        edit is kept)."""
        doc = self.doc
        blocked = TRACK_VERBS | SEARCH_VERBS | set(SHAPE_WORDS) | MEANINGFUL_WORDS
        blocked |= TARGET_NOUNS | set(self.ctx.regions) | EDIT_WORDS
        blocked |= {"leave", "drop", "forget", "remove", "release", "keep", "hold", "stop"}
        blocked |= GROUP_NOUNS | GROUP_PLURALS

        def claim_if_no_order(ks: list[int]) -> None:
            words = {doc.toks[k].text for k in ks}
            words |= {_singular(w) for w in words if w.isalpha()}
            if ks and len(ks) <= 10 and not words & blocked:
                doc.claim(ks[0], ks[-1] + 1)

        m = RX_CALL_SIGN_PREFIX.match(doc.s)
        if m:
            claim_if_no_order([k for k, t in enumerate(doc.toks) if t.end <= m.end()])
        for _m, a, b in doc.find(RX_CALL_SIGN_NAMED):
            claim_if_no_order(list(range(a, b)))
        for _m, a, b in doc.find(RX_RADIO_END):
            doc.claim(a, b)

    def _account(self) -> None:
        """Refuse a command whose meaningful words were not all placed by the passes.

        Every number, unit, ordinal and every word that changes what the swarm does
        (:data:`MEANINGFUL_WORDS`) must have been used; vague amounts
        (:data:`VAGUE_WORDS`) and actions the swarm does not have
        (:data:`UNSUPPORTED_WORDS`) are refused wherever they stand. A misreading is
        worse than a refusal.
        """
        doc = self.doc
        used = set(self.enum_markers)
        vague, unsupported, unplaced = [], [], []
        m = RX_UNSUPPORTED_PHRASE.search(doc.s)
        if m:
            unsupported.append(m.group())
        for k, t in enumerate(doc.toks):
            w = t.src or t.text
            if RX_BAD_NUMBER.match(t.text):
                raise IntentError(f"{w!r} is not a number", [w])
            if doc.claimed[k] or k in used:
                continue
            if t.text in ("high", "low") and (self.alt_abs or self.alt_rel):
                continue  # "follow car 3 low, at 5 m": the number says how low
            if t.text in VAGUE_WORDS:
                vague.append(w)
            elif t.text in UNSUPPORTED_WORDS:
                unsupported.append(w)
            if t.text in EVEN_SPLIT_WORDS or (t.text in EDIT_WORDS and t.text in self.edit_words):
                continue
            numeric = t.num is not None or t.ordinal is not None or t.text in UNIT_FACTOR
            if numeric or t.text in MEANINGFUL_WORDS or t.text in UNIT_NAMES_UNSUPPORTED:
                unplaced.append(w)
        if unsupported:
            raise IntentError(
                f"{', '.join(map(repr, unsupported))}: not something this swarm can do", unsupported
            )
        if vague:
            raise IntentError(
                f"{', '.join(map(repr, vague))} cannot be grounded to an exact value or "
                "target; say it with a number or a name",
                vague,
            )
        if unplaced:
            raise IntentError(
                f"could not place {', '.join(map(repr, unplaced))} in the command; "
                "rephrase so that each number and word has one meaning",
                unplaced,
            )

    def _unit(self, m: re.Match[str], group: str = "u") -> float:
        u = m.groupdict().get(group)
        return UNIT_FACTOR[u] if u else 1.0

    def _regions(self) -> None:
        """Search regions from the region stage (:func:`uavgent.outer.regions.find_regions`:
        named regions, boxes, extents, centre and size, circles, polygons; an IntentError
        for one that cannot be read exactly); then region expansion words."""
        doc = self.doc
        named = dict(self.ctx.regions)
        for key, words in REGION_SYNONYMS.items():
            if key in named:
                for w in words:
                    named.setdefault(w, named[key])
        for sp in find_regions(doc.s, named, self.ctx.geofence):
            ks = [k for k, t in enumerate(doc.toks) if t.start >= sp.start and t.end <= sp.end]
            if not ks or not doc.free(ks[0], ks[-1] + 1):
                continue
            a, b = ks[0], ks[-1] + 1
            j = a - 1  # "the triangle (0, 0), ...", "a box 300 ft by 200 ft": the region's noun
            if sp.explicit and j >= 0 and doc.toks[j].text in SHAPE_WORDS and doc.free(j, a):
                a = j
            self.regions.append((sp.region, doc.words(a, b), a, sp.explicit))
            doc.claim(a, b)
        for m, a, b in doc.find(RX_SHIFT):
            d = float(m.group("v")) * self._unit(m)
            dx, dy = {"east": (d, 0), "west": (-d, 0), "north": (0, d), "south": (0, -d)}[
                m.group("dir")
            ]
            self.shift = (dx, dy, doc.words(a, b))
            doc.claim(a, b)
        for m, a, b in doc.find(RX_EXPAND):
            verb = m.group("verb")
            if self.regions and m.group("v") is None and m.group("t") is None:
                doc.claim(a, b)  # "expand the search to x 0 to 300, ...": the new region
                continue
            if m.group("v") is not None:
                v = float(m.group("v"))
                factor = 1.0 + v / 100.0 if m.group("pct") else v
            elif m.group("t") is not None:
                factor = float(m.group("t"))
            elif verb == "double":
                factor = 2.0
            elif verb == "triple":
                factor = 3.0
            else:
                w = doc.words(a, b)
                raise IntentError(
                    f"{w!r}: say by how much (e.g. 'by 50%' or 'by a factor of 2')", [w]
                )
            if not math.isfinite(factor) or factor <= 0.0 or factor > 100.0:
                w = doc.words(a, b)
                raise IntentError(f"{w!r}: expansion factor must be in (0, 100]", [w])
            self.expand = (factor, doc.words(a, b))
            doc.claim(a, b)

    def _detection_and_nouns(self) -> None:
        for rx in (RX_SEARCH_NOUN, RX_DETECT):
            for _m, a, b in self.doc.find(rx):
                self.doc.claim(a, b)
                if rx is RX_SEARCH_NOUN:
                    self.search_noun = True

    def _stop_resume(self) -> None:
        doc = self.doc
        for rx in RX_STOP:
            for m, a, b in doc.find(rx):
                v = m.groupdict().get("v")
                kind = None
                if v:
                    if any(w in v for w in ("track", "follow", "chas", "pursu", "escort", "shad")):
                        kind = "track"
                    elif any(w in v for w in ("search", "scan", "explor", "patrol", "sweep")):
                        kind = "search"
                if self.stop is None:
                    self.stop = (a, b, kind)
                doc.claim(a, b)
        for rx in RX_RESUME:
            for m, a, b in doc.find(rx):
                v = m.groupdict().get("v") or ""
                kind = None
                if any(w in v for w in ("track", "follow", "chas", "pursu", "escort", "shad")):
                    kind = "track"
                elif v:
                    kind = "search"
                if self.resume is None:
                    self.resume = (a, b, kind)
                doc.claim(a, b)

    def _mode_verbs(self) -> None:
        doc = self.doc
        for _m, a, b in doc.find(RX_LOOKFOR):
            self.search_k.append(a)
            doc.claim(a, b)
        for k, t in enumerate(doc.toks):
            if doc.claimed[k]:
                continue
            if t.text in SEARCH_VERBS:
                self.search_k.append(k)
            elif t.text in TRACK_VERBS:
                self.track_k.append(k)
        for m, _a, _b in doc.find(RX_UNKNOWN_REGION):
            self.unknown_region = m.group("w")

    def _drone_counts(self) -> None:
        doc = self.doc
        for m, a, b in doc.find(RX_DRONES):
            w = doc.words(a, b)
            n = _as_int(float(m.group("v")))
            if n is None or n < 1:
                raise IntentError(f"{w!r}: the number of drones must be a whole number >= 1", [w])
            if n > self.ctx.n_drones:
                raise IntentError(f"{w!r}: the swarm has only {self.ctx.n_drones} drones", [w])
            self.drones.append((n, w, a, bool(m.group("all"))))
            doc.claim(a, b)

    # -------------------------------------------------------------- targets
    def _fail(self, msg: str, words: str, lenient: bool) -> None:
        if not lenient:
            raise IntentError(msg, [words])

    def _mention(self, a, b, names, lenient, *, each=False, collective=False, count=None):
        doc = self.doc
        words = doc.words(a, b)
        doc.claim(a, b)
        names = tuple(dict.fromkeys(names))
        if not names:
            known = ", ".join(self.ctx.target_names) or "none"
            self._fail(f"unknown target {words!r}; known targets: {known}", words, lenient)
            return
        if count is not None and count != len(names):
            self._fail(
                f"{words!r} names {count} targets but {len(names)} match ({', '.join(names)})",
                words,
                lenient,
            )
            return
        all_t = collective and set(names) == set(self.ctx.target_names) and not each
        self.mentions.append(
            _Mention(a, b, words, names, all_targets=all_t, each=each, collective=collective)
        )

    def _article_start(self, k: int) -> int:
        return k - 1 if k > 0 and self.doc.text(k - 1) in ARTICLES else k

    def _targets(self) -> None:
        doc, tg = self.doc, self.tg
        lenient = bool(self.search_k) and not self.track_k
        n = len(doc)
        labels = sorted(tg.labels.items(), key=lambda p: -len(p[0]))
        seqs = sorted(tg.seqs.items(), key=lambda p: -len(p[0]))
        k = 0
        while k < n:
            w = doc.text(k)
            if w is None:
                k += 1
                continue
            nxt = doc.text(k + 1)
            # -- group references: "group 2", "the second group", "all groups"
            if w in GROUP_NOUNS:
                j = k + 1
                if doc.text(j) in ("number", "no", "#"):
                    j += 1
                idx = _as_int(doc.toks[j].num) if doc.text(j) is not None else None
                if idx is not None and idx < 1:
                    w = doc.words(k, j + 1)
                    raise IntentError(f"{w!r}: groups are numbered from 1", [w])
                if idx is not None:
                    self.group_refs.append(_GroupRef(k, j + 1, doc.words(k, j + 1), idx - 1))
                    doc.claim(k, j + 1)
                    k = j + 1
                    continue
            if w in GROUP_PLURALS and nxt is not None and doc.toks[k + 1].num is not None:
                j = k + 1
                while j < n and doc.text(j) is not None:
                    idx = _as_int(doc.toks[j].num)
                    if idx is not None and idx < 1:
                        raise IntentError(f"'group {idx}': groups are numbered from 1", [f"{idx}"])
                    if idx is not None:
                        self.group_refs.append(_GroupRef(j, j + 1, f"group {idx}", idx - 1))
                    elif doc.text(j) not in (",", "and"):
                        break
                    j += 1
                doc.claim(k, j)
                k = j
                continue
            if (w.startswith("ord") or w == "last") and nxt in GROUP_NOUNS:
                idx = doc.toks[k].ordinal
                a = self._article_start(k)
                self.group_refs.append(
                    _GroupRef(a, k + 2, doc.words(a, k + 2), (idx - 1) if idx else -1)
                )
                doc.claim(a, k + 2)
                k += 2
                continue
            if w in ("all", "every", "each", "both") and (
                nxt in GROUP_NOUNS
                or nxt in GROUP_PLURALS
                or (nxt in ("the", "of") and doc.text(k + 2) in GROUP_PLURALS)
            ):
                j = k + 1
                while doc.text(j) in ("the", "of"):
                    j += 1
                self.group_refs.append(_GroupRef(k, j + 1, doc.words(k, j + 1), None))
                doc.claim(k, j + 1)
                k = j + 1
                continue
            # -- labels and exact names
            hit = self._match_seq(k, labels) or self._match_seq(k, seqs)
            if hit is not None:
                L, name = hit
                self._mention(k, k + L, [name], lenient)
                k += L
                continue
            sing = _singular(w) if w.isalpha() else w
            members = tg.members(sing) if w.isalpha() else None
            # -- noun + number(s): "car 7", "target 2", "cars 1 and 2"
            if members is not None:
                j = k + 1
                if doc.text(j) in ("number", "no", "#"):
                    j += 1
                if (
                    doc.text(j) is not None
                    and doc.toks[j].num is not None
                    and doc.text(j + 1) not in UNIT_FACTOR
                ):
                    nums: list[tuple[int, int]] = []
                    jj = j
                    while jj < n and doc.text(jj) is not None:
                        idx = _as_int(doc.toks[jj].num)
                        if idx is not None:
                            nums.append((idx, jj))
                            if not _is_plural(w):
                                break
                        elif doc.text(jj) not in (",", "and") or not _is_plural(w):
                            break
                        jj += 1
                    if nums:
                        for idx, pos in nums:
                            a0 = k if pos == nums[0][1] else pos
                            name = self._resolve_index(sing, idx, members)
                            words_a = k if len(nums) == 1 else a0
                            self._mention(words_a, pos + 1, [name] if name else [], lenient)
                        doc.claim(k, nums[-1][1] + 1)
                        k = nums[-1][1] + 1
                        continue
            # -- ordinal + noun: "the first car", "the last target"
            if (w.startswith("ord") or w == "last") and nxt is not None and nxt.isalpha():
                nm = tg.members(_singular(nxt))
                if nm is not None:
                    ordered = tg.ordered(_singular(nxt), nm)
                    i = (doc.toks[k].ordinal or 0) - 1 if w != "last" else len(ordered) - 1
                    a = self._article_start(k)
                    name = ordered[i] if 0 <= i < len(ordered) else None
                    self._mention(a, k + 2, [name] if name else [], lenient)
                    k += 2
                    continue
            # -- colour + noun without a matching label: "the blue car"
            one = nxt is not None and doc.toks[k + 1].src == "one"
            if w in COLORS and nxt is not None and (nxt.isalpha() or one):
                noun = "one" if one else _singular(nxt)
                nm = tg.members(noun) if not one else None
                if one or (nm is not None and noun in VEHICLE_NOUNS):
                    # "the red one", "the red sedan", "the blue vehicle": the colour picks
                    coloured = [
                        n for n, lab in self.ctx.target_labels.items() if w in lab.lower().split()
                    ]
                    if len(coloured) == 1 and (one or not nm or coloured[0] in nm):
                        self._mention(self._article_start(k), k + 2, coloured, lenient)
                        k += 2
                        continue
                if nm is not None:
                    a = self._article_start(k)
                    ok = len(nm) == 1 and nm[0] not in tg.labelled
                    self._mention(a, k + 2, nm if ok else [], lenient)
                    k += 2
                    continue
            # -- quantifiers
            if w in ("all", "both", "each", "every"):
                if self._quantifier(k, lenient):
                    k += 1
                    continue
            if w == "convoy":  # "everyone" means the drones, not the targets
                self._mention(
                    self._article_start(k), k + 1, self.ctx.target_names, lenient, collective=True
                )
                k += 1
                continue
            # -- number (+ one adjective) + plural noun: "three suspects", "three escaping cars"
            if doc.toks[k].num is not None and nxt is not None and nxt.isalpha():
                j = k + 1
                noun = nxt
                if not _is_plural(noun) or self.tg.members(_singular(noun)) is None:
                    after = doc.text(k + 2)
                    if after is not None and after.isalpha() and _is_plural(after):
                        j, noun = k + 2, after
                nm = tg.members(_singular(noun)) if _is_plural(noun) else None
                cnt = _as_int(doc.toks[k].num)
                if nm is not None and cnt is not None:
                    nm = tg.ordered(_singular(noun), nm)
                    self._mention(k, j + 1, nm, lenient, collective=True, count=cnt)
                    k = j + 1
                    continue
            # -- bare nouns
            if members is not None:
                a = self._article_start(k)
                if _is_plural(w):
                    self._mention(a, k + 1, tg.ordered(sing, members), lenient, collective=True)
                elif len(members) == 1:
                    self._mention(a, k + 1, members, lenient)
                elif members:
                    words = doc.words(a, k + 1)
                    doc.claim(a, k + 1)
                    self._fail(
                        f"{words!r} is ambiguous: it could be {', '.join(members)}",
                        words,
                        lenient,
                    )
                else:
                    self._mention(a, k + 1, [], lenient)
                k += 1
                continue
            k += 1

    def _structure(self) -> None:
        """Words that shape the groups: together, individually, the others, except, drop,
        swap, same, respectively (each claimed where it is read)."""
        doc = self.doc
        for k, t in enumerate(doc.toks):  # bare ordinals: "..., second a square, third a cross"
            if doc.claimed[k] or t.ordinal is None:
                continue
            if k > 0 and doc.toks[k - 1].text not in ("the", "and", ",", ";", "."):
                continue  # "for a second", "first of all": not a reference
            groups_named = self.group_refs or any(
                x.text in GROUP_NOUNS | GROUP_PLURALS for x in doc.toks
            )
            if groups_named:
                end = (
                    k + 2 if doc.text(k + 1) is not None and doc.toks[k + 1].src == "one" else k + 1
                )
                self.group_refs.append(_GroupRef(k, end, t.src, t.ordinal - 1))
                doc.claim(k, end)
            elif self.mentions and len(self.ctx.target_names) > 1:
                i = t.ordinal - 1
                names = self.ctx.target_names
                name = names[i] if 0 <= i < len(names) else None
                self._mention(k, k + 1, [name] if name else [], False)
        self.mentions.sort(key=lambda m: m.a)
        self.group_refs.sort(key=lambda g: g.a)
        for k in range(2, len(doc)):  # "one grid each": one group per target
            if doc.text(k) == "each" and doc.toks[k - 1].text in SHAPE_WORDS:
                if doc.toks[k - 2].src == "one" or doc.toks[k - 2].text == "a":
                    self.individually = True
                    doc.claim(k, k + 1)
                    doc.claim(k - 2, k - 1)
        for _m, a, b in doc.find(RX_MERGE):
            self.merge = self.merge or doc.words(a, b)
            doc.claim(a, b)
        if self.mentions:
            for _m, a, b in doc.find(RX_ADD):
                self.add = self.add or doc.words(a, b)
                doc.claim(a, b)
        for _m, a, b in doc.find(RX_ON_ITS_OWN):
            doc.claim(a, b)
        for _m, a, b in doc.find(RX_TOGETHER):
            self.together.add(doc.clause[a])
            doc.claim(a, b)
        for _m, a, b in doc.find(RX_INDIVIDUALLY):
            self.individually = True
            doc.claim(a, b)
        for _m, a, b in doc.find(RX_RESPECTIVELY):
            self.respectively = True
            doc.claim(a, b)
        for _m, a, b in doc.find(RX_SAME):
            self.same = self.same or doc.words(a, b)
            doc.claim(a, b)
        for _m, a, b in doc.find(RX_SWAP):
            self.swap = self.swap or doc.words(a, b)
            doc.claim(a, b)
        for _m, a, b in doc.find(RX_EXCEPT):
            nxt = [m for m in self.mentions if m.a in (b, b + 1)]
            if not nxt:
                continue  # a "not" elsewhere is left for the accountability check
            doc.claim(a, b)
            out = set(nxt[0].names)
            self.mentions = [m for m in self.mentions if m is not nxt[0]]
            self.mentions = [
                replace(m, names=tuple(n for n in m.names if n not in out), all_targets=False)
                if m.collective
                else m
                for m in self.mentions
            ]
        for _m, a, b in doc.find(RX_DROP):
            end = next(
                (k for k in range(b, len(doc)) if doc.toks[k].text in CLAUSE_PUNCT), len(doc)
            )
            subjects = [x for x in (*self.mentions, *self.group_refs) if b <= x.a < end]
            if not subjects:
                continue
            doc.claim(a, b)
            self.dropped += subjects
            self.mentions = [m for m in self.mentions if m not in subjects]
            self.group_refs = [g for g in self.group_refs if g not in subjects]
            for _m2, a2, b2 in doc.find(RX_FROM_TRACKING):
                doc.claim(a2, b2)
        for _m, a, b in doc.find(RX_OTHERS):
            named = {
                n
                for x in (*self.mentions, *self.dropped)
                if not getattr(x, "collective", False)
                for n in getattr(x, "names", ())
            }
            rest = [n for n in self.ctx.target_names if n not in named]
            words = doc.words(a, b)
            if not rest or not named:
                raise IntentError(f"{words!r}: no other targets to refer to", [words])
            doc.claim(a, b)
            self.mentions.append(_Mention(a, b, words, tuple(rest), collective=True))
            self.mentions.sort(key=lambda m: m.a)

    def _match_seq(self, k: int, table) -> tuple[int, str] | None:
        doc = self.doc
        for seq, name in table:
            L = len(seq)
            if k + L <= len(doc) and doc.free(k, k + L):
                if tuple(t.text for t in doc.toks[k : k + L]) == seq:
                    return L, name
        return None

    def _resolve_index(self, noun: str, idx: int, members: list[str]) -> str | None:
        if (noun, idx) in self.tg.by_index:
            return self.tg.by_index[(noun, idx)]
        if noun in GENERIC_NOUNS or (noun == "vehicle" and members):
            pool = list(self.ctx.target_names) if noun in GENERIC_NOUNS else members
            return pool[idx - 1] if 1 <= idx <= len(pool) else None
        return None

    def _quantifier(self, k: int, lenient: bool) -> bool:
        """'all (the) (three) cars', 'all three', 'both', 'each car', 'all of them'."""
        doc = self.doc
        q = doc.text(k)
        nxt = doc.text(k + 1)
        if (
            q == "both"
            and len({n for m in self.mentions for n in m.names}) == 2
            and (nxt is None or self.tg.members(_singular(nxt)) is None)
        ):
            doc.claim(k, k + 1)  # "the red one and the van: follow both"
            return True
        if q == "each" and doc.text(k + 1) is not None and doc.toks[k + 1].src == "one":
            if doc.text(k + 2) != "of":
                doc.claim(k, k + 2)  # "each one with a triangle": one group per target
                self.individually = True
                return True
        j = k + 1
        while doc.text(j) in ("of", "the", "these", "those"):
            j += 1
        count = None
        if doc.text(j) is not None and doc.toks[j].src == "one" and doc.text(j + 1) == "of":
            j += 2  # "every one of them", "each one of the cars"
            while doc.text(j) in ("the", "these", "those"):
                j += 1
        elif doc.text(j) is not None and doc.toks[j].num is not None:
            count = _as_int(doc.toks[j].num)
            j += 1
        nw = doc.text(j)
        each = q in ("each", "every")
        if nw is not None and nw.isalpha() and nw not in DRONE_WORDS:
            nm = self.tg.members(_singular(nw))
            if nm is not None and (each or _is_plural(nw) or q == "both"):
                nm = self.tg.ordered(_singular(nw), nm)
                if q == "both" and count is None:
                    count = 2
                self._mention(k, j + 1, nm, lenient, each=each, collective=not each, count=count)
                return True
        if nw in ("them", "one") or (nw is None and count is None and j > k + 1):
            if q == "both" and count is None:
                count = 2
            self._mention(
                k,
                j + 1 if nw else j,
                self.ctx.target_names,
                lenient,
                each=each,
                collective=not each,
                count=count,
            )
            return True
        if count is not None and (nw is None or nw not in DRONE_WORDS):
            self._mention(k, j, self.ctx.target_names, lenient, collective=True, count=count)
            return True
        if q == "both" and (nw is None or nw not in DRONE_WORDS):
            self._mention(k, k + 1, self.ctx.target_names, lenient, collective=True, count=2)
            return True
        if q == "all" and k > 0 and doc.toks[k - 1].text in TRACK_VERBS:
            self._mention(k, k + 1, self.ctx.target_names, lenient, collective=True)
            return True
        return False

    # -------------------------------------------------------------- numbers
    def _value(self, m: re.Match[str], a: int, b: int, *, rel_sign: float = 0.0) -> _Value:
        doc = self.doc
        v = float(m.group("v")) * self._unit(m)
        va = doc.span(m, "v")[0]
        vb = doc.span(m, "u")[1] if m.groupdict().get("u") else doc.span(m, "v")[1]
        words = doc.words(va, vb)
        if rel_sign:
            return _Value(rel_sign * v, doc.words(a, b), a, relative=True)
        return _Value(v, words, a)

    def _sizes(self) -> None:
        """Formation sizes ("a circle 10 m wide", "radius twenty metres", "10 m on a side")."""
        doc = self.doc
        for kind, patterns in RX_SIZES.items():
            for rx in patterns:
                for m, a, b in doc.find(rx):
                    if not m.group("u") and not any(
                        doc.toks[k].text in SHAPE_WORDS for k in range(max(0, a - 3), a)
                    ):
                        continue  # a bare number is a size only right after a shape
                    v = self._value(m, a, b).value
                    words = doc.words(a, b)
                    if not (math.isfinite(v) and 0 < v <= 10_000):
                        raise IntentError(f"{words!r}: a formation size must be > 0 m", [words])
                    self.sizes.append((FormationSize(kind=kind, value_m=v), words))
                    doc.claim(a, b)

    def _numbers(self) -> None:
        doc = self.doc
        for rx in RX_ALT_ABS:
            for m, a, b in doc.find(rx):
                self.alt_abs.append(self._value(m, a, b))
                doc.claim(a, b)
        for rx in RX_SPACING_FACTOR:
            for m, a, b in doc.find(rx):
                f = m.group("f")
                halve = f.startswith(("halve", "cut", "reduce"))
                factor = 0.5 if halve else 3.0 if f.startswith("trip") else 2.0
                self.spacing_factor.append((factor, doc.words(a, b)))
                doc.claim(a, b)
        for m, a, b in doc.find(RX_SPACING_REL):
            sign = (
                -1.0
                if m.group("dir") in ("decrease", "reduce", "lower", "tighten", "shrink")
                else 1.0
            )
            self.spacing_rel.append(self._value(m, a, b, rel_sign=sign))
            doc.claim(a, b)
        for rx in RX_SPACING:
            for m, a, b in doc.find(rx):
                self.spacing_abs.append(self._value(m, a, b))
                doc.claim(a, b)
        for rx in (RX_ALT_VERB, RX_ALT_AT):
            for m, a, b in doc.find(rx):
                self.alt_abs.append(self._value(m, a, b))
                doc.claim(a, b)
        for rx in RX_ALT_REL:
            for m, a, b in doc.find(rx):
                d = m.group("dir")
                sign = -1.0 if _RX_DOWN.search(d) else 1.0
                self.alt_rel.append(self._value(m, a, b, rel_sign=sign))
                doc.claim(a, b)
        for rx in RX_ALT_REL_STEP:
            for m, a, b in doc.find(rx):
                d = m.group("dir").split()[-1]
                sign = -1.0 if _RX_DOWN.search(d) else 1.0
                self.alt_rel.append(
                    _Value(sign * self.ctx.altitude_step, doc.words(a, b), a, relative=True)
                )
                doc.claim(a, b)

    def _lengths(self) -> None:
        """A leftover 'N unit' length has no keyword: refused (which quantity is it?)."""
        doc = self.doc
        for _m, a, b in doc.find(RX_LENGTH):
            near = {doc.toks[k].text for k in range(max(0, a - 2), min(len(doc), b + 2))}
            guard = near & GUARD_WORDS
            if guard:
                ks = [
                    k
                    for k in range(max(0, a - 2), min(len(doc), b + 2))
                    if doc.toks[k].text in guard
                ]
                w = doc.words(min(a, *ks), max(b, max(ks) + 1))
                raise IntentError(
                    f"cannot ground the distance in {w!r}: only spacing ('3 m apart') and "
                    "altitude ('at 15 m altitude') can be set",
                    [w],
                )
            w = doc.words(a, b)
            raise IntentError(
                f"{w!r}: is it the spacing, the altitude or the size? say '{w} apart', "
                f"'at {w}' or 'a radius of {w}'",
                [w],
            )

    # --------------------------------------------------------------- shapes
    def _shapes(self) -> None:
        doc = self.doc
        n = len(doc)
        for k in range(n):
            w = doc.text(k)
            if w is None or not w.isalpha():
                continue
            prev = doc.toks[k - 1].text if k > 0 else ""
            nxt = doc.toks[k + 1].text if k + 1 < n else ""
            shape_ctx_prev = prev in ("a", "an", "in", "into", "the")
            shape_ctx_next = nxt in ("formation", "shape", "shaped", "-", "sign", "pattern")
            if w == "figure" and nxt in ("8", "eight"):
                self._unsupported("figure eight")
            if w in ("v", "x", "plus"):
                if shape_ctx_prev or shape_ctx_next:
                    self._add_shape(k, "v" if w == "v" else "cross", w)
                continue
            if w == "single" and nxt == "file":
                self._add_shape(k, "line", "single file")
                continue
            if w == "line" and nxt == "of" and k + 2 < n and doc.toks[k + 2].text == "sight":
                continue
            if w in SHAPE_WORDS:
                self._add_shape(k, SHAPE_WORDS[w], w)
                continue
            if w in UNSUPPORTED_SHAPES:
                self._unsupported(w)
            if len(w) >= 5 and w not in KNOWN_WORDS:
                for cand in TYPO_TARGETS:
                    if OSA.distance(w, cand, score_cutoff=1) == 1:
                        if cand in UNSUPPORTED_SHAPES:
                            self._unsupported(w)
                        self._add_shape(k, SHAPE_WORDS[cand], w)
                        break

    def _replaced_shapes(self) -> None:
        """ "a circle instead of a cube": the shape after 'instead of' is the old one."""
        doc = self.doc
        for _m, a, b in doc.find(RX_REPLACED_SHAPE):
            old = [sh for sh in self.shapes if sh.k == b]
            if old:
                doc.claim(a, b)
                self.shapes = [sh for sh in self.shapes if sh is not old[0]]

    def _add_shape(self, k: int, shape: str, words: str) -> None:
        self.shapes.append(_Shape(k, shape, words))
        self.doc.claim(k, k + 1)

    def _unsupported(self, w: str) -> None:
        raise IntentError(
            f"unsupported formation {w!r}; valid shapes: {', '.join(FORMATIONS)}", [w]
        )

    def _misc_words(self) -> None:
        doc = self.doc
        if RX_EVEN_PHRASE.search(doc.s):
            self.even = True
        for k, t in enumerate(doc.toks):
            if doc.claimed[k]:
                continue
            w = t.text
            if w in EVEN_SPLIT_WORDS:
                self.even = True
            if w in EDIT_WORDS:
                self.edit_words.append(w)
            if w == "make" and k + 1 < len(doc) and doc.toks[k + 1].text not in ("a", "an"):
                self.edit_words.append(w)
            if (t.num == 1 and t.src == "one") or w in ENUM_MARKERS:
                self.enum_markers.append(k)

    # ---------------------------------------------------------------- build
    def _build(self) -> Intent:
        fresh = "search" if self.search_k else ("track" if self.track_k else None)
        cur = self.current
        if fresh is None and self.search_noun and self.regions and not self.track_k:
            fresh = "search"  # "search zone is x from 0 to 100, ...": a search order
        if fresh == "search" and not self.regions and cur is not None and cur.mode == "search":
            fresh = None  # "fly the search at 15 m": an edit of the search in force
        if self.merge and self.stop is None:
            return require_valid(self._merged(cur), self.ctx)
        if self.add and cur is not None and cur.mode == "track" and self.stop is None:
            return require_valid(self._added(cur), self.ctx)
        edit_only = self.dropped or self.swap
        if (edit_only or self.same) and self.stop is None:
            if cur is None:
                w = self.swap or self.same or self.dropped[0].words
                raise IntentError(f"{w!r}: there is no current intent to change", [w])
            if not (fresh == "search" and cur.mode != "search"):
                return require_valid(self._edit(cur), self.ctx)
        if self.stop is not None and fresh is None:
            intent = self._stopped()
        elif self.resume is not None and fresh is None:
            if cur is None:
                if self.resume[2] is None:
                    w = self.doc.words(self.resume[0], self.resume[1])
                    raise IntentError(f"{w!r}: there is no current intent to resume", [w])
                intent = self._fresh(self.resume[2])
            else:
                intent = self._resumed()
        elif fresh is not None:
            intent = self._fresh(fresh)
        elif cur is not None:
            intent = self._edit(cur)
        else:
            edit = (
                self.edit_words
                or self.group_refs
                or self.expand
                or self.alt_rel
                or self.spacing_rel
            )
            if edit and not (self.mentions and not (self.group_refs or self.expand)):
                words = list(self.edit_words) or [
                    x.words for x in (*self.group_refs, *self.alt_rel, *self.spacing_rel)
                ]
                if self.expand:
                    words.append(self.expand[1])
                raise IntentError("this command edits the current intent, but there is none", words)
            if self.mentions or self._enumeration() is not None:
                intent = self._fresh("track")
            elif (
                self.shapes
                or self.alt_abs
                or self.spacing_abs
                or self.even
                or self.regions
                or self.drones
            ):
                intent = self._fresh("stationary")
            else:
                w = " ".join(self.raw.split())[:80]
                raise IntentError(f"could not understand the command {w!r}", [w.lower()])
        return require_valid(intent, self.ctx)

    def _make(self, **data) -> Intent:
        data.setdefault("raw_text", self.raw)
        try:
            return Intent.model_validate(data)
        except ValidationError as exc:
            errs = "; ".join(e["msg"] for e in exc.errors())
            raise IntentError(f"the command does not give a valid intent: {errs}", []) from None

    # ----------------------------------------------------------- parameters
    def _single(self, values: list[_Value], what: str) -> _Value | None:
        if not values:
            return None
        distinct = {round(v.value, 9) for v in values}
        if len(distinct) > 1:
            raise IntentError(f"conflicting {what} values", [v.words for v in values])
        return values[0]

    def _spacing(self, base: float) -> float:
        ab = self._single(self.spacing_abs, "spacing")
        rel = self._single(self.spacing_rel, "spacing change")
        factors = self.spacing_factor
        given = [x for x in (ab, rel) if x] + [w for _, w in factors]
        if len(given) > 1 or len(factors) > 1:
            words = [x.words if isinstance(x, _Value) else x for x in given]
            raise IntentError("give either a spacing or one spacing change", words)
        if not given:
            return base
        if factors:
            value, words = base * factors[0][0], factors[0][1]
        else:
            value, words = (base + rel.value, rel.words) if rel else (ab.value, ab.words)
        problem = spacing_problem(value, self.ctx, words)
        if problem is not None:
            raise problem.error()
        return value

    def _altitude(self, base: float | None) -> float | None:
        ab = self._single(self.alt_abs, "altitude")
        rel = self._single(self.alt_rel, "altitude change")
        if ab and rel:
            raise IntentError(
                "give either an altitude or an altitude change", [ab.words, rel.words]
            )
        if not ab and not rel:
            return base
        if ab:
            value, words = ab.value, ab.words
        else:
            start = base if base is not None else self.ctx.default_altitude
            value, words = start + rel.value, rel.words
        problem = altitude_problem(value, self.ctx, words)
        if problem is not None:
            raise problem.error()
        return value

    def _region(self, base: SearchRegion | None) -> SearchRegion | None:
        region = base
        if self.regions:
            explicit = [r for r in self.regions if r[3]]
            chosen = explicit or self.regions  # explicit coordinates beat a named region
            distinct = {r.model_dump_json() for r, _, _, _ in chosen}
            if len(distinct) > 1:
                raise IntentError("more than one search region given", [w for _, w, _, _ in chosen])
            region, words, _, _ = chosen[0]
        else:
            words = ""
        if self.shift is not None:
            if region is None:
                w = self.shift[2]
                raise IntentError(f"{w!r}: there is no search region to move", [w])
            v = region.vertices_array() + np.array(self.shift[:2])
            region = (
                SearchRegion.polygon(v)
                if region.kind != "box"
                else SearchRegion.box(*v.min(axis=0), *v.max(axis=0))
            )
            words = self.shift[2]
        if self.expand is not None:
            if region is None:
                raise IntentError(
                    f"{self.expand[1]!r}: there is no search region to expand", [self.expand[1]]
                )
            region = region.expanded(self.expand[0])
            words = self.expand[1]
        if region is not None and region is not base:
            problem = geofence_problem(region, self.ctx, words)
            if problem is not None:
                raise problem.error()
        return region

    def _search_target(self) -> str | None:
        doc = self.doc
        if not self.search_k:
            return None
        s = min(self.search_k)
        toks = doc.toks
        for k in range(s + 1, len(toks)):
            w = toks[k].text
            if w in CLAUSE_PUNCT:
                break
            if w == "for" or (
                k == s + 1
                and toks[s].text
                in ("find", "locate", "look", "hunt", "looking", "hunting", "locating", "finding")
            ):
                j = k + 1 if w == "for" else k
                while j < len(toks) and toks[j].text in ARTICLES | {"any", "some"}:
                    j += 1
                out = []
                while j < len(toks) and len(out) < 6:
                    t = toks[j].text
                    if (
                        not (t.isalpha() or (toks[j].num is not None and out))
                        or t in SEARCH_TARGET_STOP
                        or self._structural[j]
                    ):
                        break
                    out.append(t)
                    j += 1
                if out:
                    return " ".join(out)
                if w == "for":
                    break
        names = [n for m in self.mentions for n in m.names]
        if len(set(names)) == 1:
            return self.ctx.target_labels.get(names[0], names[0])
        return None

    # ---------------------------------------------------------------- groups
    def _live_groups(self, cur: Intent | None) -> list[tuple[str, ...]]:
        if self.ctx.current_groups:
            return [tuple(g) for g in self.ctx.current_groups]
        if cur is not None and cur.groups and not any(g.all_targets for g in cur.groups):
            return [tuple(g.targets) for g in cur.groups]
        return [(n,) for n in self.ctx.target_names]

    def _enumeration(self) -> list[_Shape] | None:
        """'one group forms a circle, one a square, and one a cross' -> shapes in order."""
        if len(self.shapes) < 2 or not self.enum_markers or self.group_refs:
            return None
        if any(not m.collective for m in self.mentions):
            return None
        first = self.enum_markers[0]
        if first > self.shapes[0].k or len(self.enum_markers) < 2:
            return None
        bounds = [*self.enum_markers, len(self.doc)]
        out: list[_Shape] = []
        for lo, hi in itertools.pairwise(bounds):
            seg = [s for s in self.shapes if lo <= s.k < hi]
            _only_shape(seg, "one group is given several formations")
            if seg:
                out.append(seg[0])
        return out

    def _clause_assign(self, subjects: list) -> dict[int, _Shape]:
        """Attach shapes to subjects (mentions / group refs) clause by clause."""
        doc = self.doc
        by_clause: dict[int, tuple[list[int], list[_Shape]]] = {}
        for i, s in enumerate(subjects):
            by_clause.setdefault(doc.clause[s.a], ([], []))[0].append(i)
        for sh in self.shapes:
            by_clause.setdefault(doc.clause[sh.k], ([], []))[1].append(sh)
        assign: dict[int, _Shape] = {}
        pending: list[int] = []
        for c in sorted(by_clause):
            subs, shs = by_clause[c]
            _only_shape(shs, "several formations for the same group(s)")
            pending += subs
            if shs:
                if not pending:
                    raise IntentError(
                        f"formation {shs[0].words!r} is not attached to any group or target",
                        [shs[0].words],
                    )
                for i in pending:
                    assign[i] = shs[0]
                pending = []
        if pending:
            words = [subjects[i].words for i in pending]
            raise IntentError(
                f"no formation given for {', '.join(words)} (several formations were named)",
                words,
            )
        return assign

    def _resolve_ref(self, ref: _GroupRef, live: list[tuple[str, ...]]) -> list[int]:
        if ref.index is None:
            return list(range(len(live)))
        idx = ref.index if ref.index >= 0 else len(live) - 1
        if not live:
            raise IntentError(f"{ref.words!r}: there are no groups", [ref.words])
        if not 0 <= idx < len(live):
            raise IntentError(
                f"{ref.words!r}: there are only {len(live)} groups (group 1..{len(live)})",
                [ref.words],
            )
        return [idx]

    def _drone_attach(self, groups: list[dict], sources: list[list[int]]) -> None:
        """Attach 'N drones' counts to the groups whose source tokens share its clause."""
        for n, words, pos, is_all in self.drones:
            if is_all:
                continue
            c = self.doc.clause[pos]
            hits = [i for i, src in enumerate(sources) if any(self.doc.clause[s] == c for s in src)]
            if not hits:
                if len(groups) == 1:
                    hits = [0]
                else:
                    raise IntentError(
                        f"{words!r}: say which group gets these drones"
                        if groups
                        else f"{words!r}: drone counts need a target group",
                        [words],
                    )
            for i in hits:
                groups[i]["drones"] = n

    def _groups_from_mentions(
        self, mentions: list[_Mention], default: str | None
    ) -> tuple[list[dict], list[list[int]]]:
        """Fresh groups (one per target, or one collective) with formations."""
        if not mentions:
            return [], []
        distinct = _distinct_shapes(self.shapes)
        if self.individually:
            mentions = [replace(m, collective=False, all_targets=False) for m in mentions]
        names_in_order = list(dict.fromkeys(n for m in mentions for n in m.names))
        if self.respectively and len(self.shapes) > 1:
            if len(self.shapes) != len(names_in_order):
                raise IntentError(
                    f"{len(self.shapes)} formations for {len(names_in_order)} targets "
                    f"({', '.join(names_in_order)})",
                    [sh.words for sh in self.shapes],
                )
            groups = [
                {"targets": [n], "formation": sh.shape}
                for n, sh in zip(names_in_order, self.shapes, strict=True)
            ]
            return groups, [[m.a] for m in mentions for _ in m.names][: len(groups)]
        if len(distinct) <= 1:
            shape_of = {i: None for i in range(len(mentions))}
            assigned: dict[int, _Shape] = {}
        else:
            assigned = self._clause_assign(mentions)
            shape_of = {i: sh.shape for i, sh in assigned.items()}
        single = distinct[0] if len(distinct) == 1 else default
        if self.together:
            return self._combined(mentions, assigned, single)
        collective = [m for m in mentions if m.collective]
        if collective and len(distinct) <= 1:
            names = tuple(dict.fromkeys(n for m in mentions for n in m.names))
            if set(names) == set(self.ctx.target_names):
                return [{"all_targets": True, "formation": single}], [[m.a for m in mentions]]
            return [{"targets": list(names), "formation": single}], [[m.a for m in mentions]]
        groups: dict[str, dict] = {}
        sources: dict[str, list[int]] = {}
        for i, m in enumerate(mentions):
            shape = shape_of.get(i) or single
            for name in m.names:
                g = groups.get(name)
                if g is not None and g["formation"] != shape:
                    raise IntentError(
                        f"{name} is given two formations ({g['formation']}, {shape})", [m.words]
                    )
                groups[name] = {"targets": [name], "formation": shape}
                sources.setdefault(name, []).append(m.a)
        return list(groups.values()), list(sources.values())

    def _combined(
        self, mentions: list[_Mention], assigned: dict[int, _Shape], single: str | None
    ) -> tuple[list[dict], list[list[int]]]:
        """Groups when 'together' combines targets: the mentions that share a shape in a
        'together' clause (or all of them, with one shape) form one group."""
        doc = self.doc
        by_shape: dict[int, list[int]] = {}
        for i in range(len(mentions)):
            sh = assigned.get(i)
            key = id(sh) if sh is not None else -1
            by_shape.setdefault(key, []).append(i)
        groups, sources = [], []
        for key, idx in by_shape.items():
            sh = assigned.get(idx[0])
            clauses = {doc.clause[mentions[i].a] for i in idx}
            if sh is not None:
                clauses.add(doc.clause[sh.k])
            names = list(dict.fromkeys(n for i in idx for n in mentions[i].names))
            shape = sh.shape if sh is not None else single
            if clauses & self.together or (key == -1 and len(by_shape) == 1):
                if set(names) == set(self.ctx.target_names) and len(by_shape) == 1:
                    groups.append({"all_targets": True, "formation": shape})
                else:
                    groups.append({"targets": names, "formation": shape})
                sources.append([mentions[i].a for i in idx])
            else:
                for n in names:
                    groups.append({"targets": [n], "formation": shape})
                    sources.append([mentions[i].a for i in idx if n in mentions[i].names])
        return groups, sources

    def _track_groups(self, cur: Intent | None, mentions: list[_Mention]) -> list[dict]:
        """Groups of a fresh command; ``cur`` only serves 'track them' (no target named)."""
        enum = self._enumeration()
        if enum is not None:
            return self._enum_groups(enum, self._live_groups(None), None)
        if self.group_refs:
            return self._ref_groups(self._live_groups(cur), None, mentions, edit=False)
        if mentions:
            groups, sources = self._groups_from_mentions(mentions, None)
            self._drone_attach(groups, sources)
            return groups
        names = self.ctx.target_names
        if not names:
            verb = self._track_words()
            raise IntentError("there are no targets to track in this scenario", [verb])
        shape = self._one_shape()
        if len(names) == 1:
            groups = [{"targets": [names[0]], "formation": shape}]
        elif cur is not None and cur.groups:
            groups = [{**g.model_dump(), "formation": shape or g.formation} for g in cur.groups]
        else:
            verb = self._track_words()
            raise IntentError(
                f"which target(s)? known targets: {', '.join(names)} (or say 'all the targets')",
                [verb],
            )
        self._drone_attach(groups, [[0]] * len(groups))
        return groups

    def _track_words(self) -> str:
        if self.track_k:
            return self.doc.toks[self.track_k[0]].src
        if self.resume is not None:
            return self.doc.words(self.resume[0], self.resume[1])
        return "track"

    def _inherit(self, cur: Intent | None, names: tuple[str, ...]) -> tuple[str | None, int | None]:
        if cur is None:
            return None, None
        alln = self.ctx.target_names
        for g in cur.groups:
            gn = g.target_names(alln)
            if names and set(names) <= set(gn):
                return g.formation, (g.drones if set(gn) == set(names) else None)
        for g in cur.groups:
            if names and names[0] in g.target_names(alln):
                return g.formation, None
        return cur.formation, None

    def _enum_groups(self, enum: list[_Shape], live, cur: Intent | None) -> list[dict]:
        if len(enum) != len(live):
            raise IntentError(
                f"{len(enum)} formations given for {len(live)} groups "
                f"({'; '.join(','.join(g) for g in live) or 'none'})",
                [s.words for s in enum],
            )
        groups = []
        for s, names in zip(enum, live, strict=True):
            _, drones = self._inherit(cur, names)
            groups.append({"targets": list(names), "formation": s.shape, "drones": drones})
        self._drone_attach(groups, [[s.k] for s in enum])
        return groups

    def _ref_groups(self, live, cur, mentions, *, edit: bool) -> list[dict]:
        doc = self.doc
        shaped = {doc.clause[sh.k] for sh in self.shapes}
        if self.group_refs:  # "suspects split. group one circle, ...": context, not a subject
            mentions = [m for m in mentions if not (m.collective and doc.clause[m.a] not in shaped)]
        subjects = [*self.group_refs, *mentions]
        subjects.sort(key=lambda s: s.a)
        distinct = _distinct_shapes(self.shapes)
        if len(distinct) == 1:
            assign = {i: self.shapes[0] for i in range(len(subjects))}
        elif len(distinct) > 1:
            assign = self._clause_assign(subjects)
        else:
            assign = {}
        # start from the live groups with inherited formations (edits) or nothing (fresh)
        slots: dict[int, dict] = {}
        srcs: dict[int, list[int]] = {}
        if edit:
            for i, names in enumerate(live):
                form, drones = self._inherit(cur, names)
                slots[i] = {"targets": list(names), "formation": form, "drones": drones}
                srcs[i] = []
        extra: list[dict] = []
        extra_src: list[list[int]] = []
        for i, s in enumerate(subjects):
            shape = assign[i].shape if i in assign else None
            if isinstance(s, _GroupRef):
                idxs = self._resolve_ref(s, live)
            else:
                idxs = []
                for name in s.names:
                    hit = [j for j, g in enumerate(live) if name in g]
                    if hit:
                        idxs += hit
                    else:
                        extra.append({"targets": [name], "formation": shape})
                        extra_src.append([s.a])
            for j in dict.fromkeys(idxs):
                if j not in slots:
                    form, drones = self._inherit(cur, live[j])
                    slots[j] = {"targets": list(live[j]), "formation": form, "drones": drones}
                    srcs[j] = []
                if shape is not None:
                    prev = slots[j].get("_set")
                    if prev is not None and prev != shape:
                        raise IntentError(
                            f"group {j + 1} is given two formations ({prev}, {shape})",
                            [s.words],
                        )
                    slots[j]["formation"] = shape
                    slots[j]["_set"] = shape
                srcs[j].append(s.a)
        order = sorted(slots)
        groups = [{k: v for k, v in slots[j].items() if k != "_set"} for j in order] + extra
        sources = [srcs[j] for j in order] + extra_src
        self._drone_attach(groups, sources)
        return groups

    # --------------------------------------------------------------- intents
    def _fresh(self, mode: str) -> Intent:
        stop_clause = self.doc.clause[self.stop[0]] if self.stop else None
        mentions = [m for m in self.mentions if self.doc.clause[m.a] != stop_clause]
        stopped = {n for m in self.mentions if self.doc.clause[m.a] == stop_clause for n in m.names}
        both = sorted(stopped & {n for m in mentions for n in m.names})
        if both:
            raise IntentError(
                f"contradictory orders for {', '.join(both)}: follow and stop following",
                [m.words for m in self.mentions if set(m.names) & set(both)],
            )
        data: dict = {"mode": mode, "even_split": self.even}
        data["spacing"] = self._spacing(2.0)
        data["altitude"] = self._altitude(None)
        self._apply_size(data)
        if mode == "search":
            region = self._region(None)
            if region is None:
                if self.unknown_region:
                    w = self.unknown_region
                    known = ", ".join(self.ctx.regions) or "none"
                    raise IntentError(
                        f"unknown search region {w!r}; named regions: {known} (or give "
                        "coordinates, e.g. 'x from 0 to 200 and y from 0 to 100')",
                        [w],
                    )
                if self.search_k:
                    verb = self.doc.toks[self.search_k[0]].src
                else:  # 'resume the search' without a current intent
                    verb = self.doc.words(self.resume[0], self.resume[1]) if self.resume else ""
                raise IntentError(
                    "a search needs a region: name one "
                    f"({', '.join(self.ctx.regions) or 'none defined'}) or give coordinates",
                    [verb],
                )
            data["search_region"] = region
            data["on_detect"] = _only_shape(self.shapes, _SEVERAL_ON_DETECT) or "circle"
            data["search_target"] = self._search_target()
            if self.drones:
                for _n, words, _pos, is_all in self.drones:
                    if not is_all:
                        raise IntentError(f"{words!r}: drone counts need a target group", [words])
            return self._make(**data)
        data["search_region"] = self._region(None)
        if mode == "track" or mentions or self.group_refs:
            data["groups"] = self._track_groups(self.current, mentions)
        else:
            self._drone_attach([], [])
        first = self.shapes[0].shape if self.shapes else "grid"
        data["formation"] = first if data.get("groups") else (self._one_shape() or "grid")
        return self._make(**data)

    def _one_shape(self) -> str | None:
        """The single formation named (None if none); several distinct -> IntentError."""
        return _only_shape(
            self.shapes, f"{_SEVERAL_NAMED} (e.g. 'car 1 in a circle, car 2 in a square')"
        )

    def _base(self, cur: Intent) -> dict:
        data = cur.model_dump()
        data["raw_text"] = self.raw
        return data

    def _apply_params(self, data: dict, cur: Intent | None) -> bool:
        changed = False
        if self.spacing_abs or self.spacing_rel or self.spacing_factor:
            data["spacing"] = self._spacing(data.get("spacing", 2.0))
            changed = True
        if self.alt_abs or self.alt_rel:
            data["altitude"] = self._altitude(data.get("altitude"))
            changed = True
        changed |= self._apply_size(data)
        if self.even and not data.get("even_split"):
            data["even_split"] = True
            changed = True
        elif self.even:
            changed = True
        if self.regions or self.expand or self.shift:
            base = cur.search_region if cur is not None else None
            data["search_region"] = self._region(base)
            changed = True
        return changed

    def _apply_size(self, data: dict) -> bool:
        """Set ``formation_size`` from the size words (a new spacing clears it; "double the
        spacing" of a sized formation doubles its size)."""
        if not self.sizes:
            size = data.get("formation_size")
            if size and self.spacing_factor and not (self.spacing_abs or self.spacing_rel):
                data["formation_size"] = {
                    **dict(size),
                    "value_m": dict(size)["value_m"] * self.spacing_factor[0][0],
                }
                return True
            if self.spacing_abs or self.spacing_rel:
                data["formation_size"] = None  # a new spacing replaces a size
            return False
        if len({(z.kind, z.value_m) for z, _ in self.sizes}) > 1:
            words = [w for _, w in self.sizes]
            raise IntentError(f"several formation sizes: {', '.join(words)}", words)
        if self.spacing_abs:
            w = [self.sizes[0][1], self.spacing_abs[0].words]
            raise IntentError(f"both a size ({w[0]}) and a spacing ({w[1]}): give one of them", w)
        data["formation_size"] = self.sizes[0][0]
        return True

    def _merged(self, cur: Intent | None) -> Intent:
        """One group over the tracked targets (or those named): "merge back into a single
        circle around all three"."""
        w = self.merge
        if cur is None or cur.mode != "track":
            raise IntentError(f"{w!r}: no tracking groups to merge", [w])
        alln = self.ctx.target_names
        names = [n for m in self.mentions for n in m.names] or [
            n for g in cur.groups for n in g.target_names(alln)
        ]
        names = list(dict.fromkeys(names))
        if len(names) < 2:
            raise IntentError(f"{w!r}: only {len(names)} target to merge", [w])
        data = self._base(cur)
        self._apply_params(data, cur)
        shape = _only_shape(self.shapes, _SEVERAL_NAMED) or cur.formation
        if set(names) == set(alln):
            data["groups"] = [{"all_targets": True, "formation": shape}]
        else:
            data["groups"] = [{"targets": names, "formation": shape}]
        data["formation"] = shape
        return self._make(**data)

    def _added(self, cur: Intent) -> Intent:
        """The current groups plus a group for each newly named target ("add the blue car
        too": its shape, or the current formation); parameters as the command says."""
        data = self._base(cur)
        self._apply_params(data, cur)
        alln = self.ctx.target_names
        groups = [
            {"targets": list(g.target_names(alln)), "formation": g.formation, "drones": g.drones}
            for g in cur.groups
        ]
        tracked = {n for g in groups for n in g["targets"]}
        shape = _only_shape(self.shapes, _SEVERAL_NAMED) or cur.formation
        new = [n for m in self.mentions for n in m.names if n not in tracked]
        if not new:
            w = self.add
            raise IntentError(f"{w!r}: every target named is already tracked", [w])
        for name in dict.fromkeys(new):
            groups.append({"targets": [name], "formation": shape})
        data["groups"] = groups
        return self._make(**data)

    def _drop_and_swap(self, data: dict, cur: Intent) -> bool:
        """Remove the dropped targets / groups; exchange two groups' formations."""
        if not (self.dropped or self.swap):
            return False
        alln = self.ctx.target_names
        live = self._live_groups(cur)
        groups = [
            {"targets": list(g.target_names(alln)), "formation": g.formation, "drones": g.drones}
            for g in cur.groups
        ]
        if self.dropped:
            gone: set[str] = set()
            for x in self.dropped:
                names = (
                    [n for j in self._resolve_ref(x, live) for n in live[j]]
                    if isinstance(x, _GroupRef)
                    else list(x.names)
                )
                missing = [n for n in names if not any(n in g["targets"] for g in groups)]
                if missing:
                    raise IntentError(
                        f"{x.words!r}: {', '.join(missing)} is not tracked", [x.words]
                    )
                gone |= set(names)
            groups = [{**g, "targets": [n for n in g["targets"] if n not in gone]} for g in groups]
            groups = [g for g in groups if g["targets"]]
            # a collective group keeps its formation over the targets that stay
        if self.swap:
            subjects = [*self.group_refs, *self.mentions]
            if self.group_refs:  # "groups 1 and 3": the live grouping, formations inherited
                groups = [
                    {
                        "targets": list(names),
                        "formation": self._inherit(cur, names)[0],
                        "drones": self._inherit(cur, names)[1],
                    }
                    for names in live
                ]
            if subjects:
                idx = []
                for x in sorted(subjects, key=lambda x: x.a):
                    if isinstance(x, _GroupRef):
                        idx += self._resolve_ref(x, live)
                    else:
                        idx += [i for i, g in enumerate(groups) if set(x.names) & set(g["targets"])]
                idx = list(dict.fromkeys(idx))
            else:
                idx = list(range(len(groups)))
            if len(idx) != 2:
                raise IntentError(
                    f"{self.swap!r}: say which two groups swap formations "
                    f"({len(groups)} groups are flying)",
                    [self.swap],
                )
            if any(not 0 <= i < len(groups) for i in idx):
                raise IntentError(
                    f"{self.swap!r}: there are only {len(groups)} groups", [self.swap]
                )
            i, j = idx
            groups[i]["formation"], groups[j]["formation"] = (
                groups[j]["formation"],
                groups[i]["formation"],
            )
            self.group_refs, self.mentions = [], []
        keep = {n for g in groups for n in g["targets"]}
        for m in self.mentions:  # "keep the other two", "follow car 3 instead"
            for name in m.names:
                if name not in keep:
                    shape = _only_shape(self.shapes, _SEVERAL_NAMED) or cur.formation
                    groups.append({"targets": [name], "formation": shape})
                    keep.add(name)
        self.mentions = []
        if (
            len(groups) == 1
            and set(groups[0]["targets"]) == set(alln)
            and cur.groups[0].all_targets
        ):
            groups = [{"all_targets": True, "formation": groups[0]["formation"]}]
        data["groups"] = groups
        return True

    def _edit(self, cur: Intent) -> Intent:
        data = self._base(cur)
        changed = self._apply_params(data, cur)
        changed |= self._drop_and_swap(data, cur)
        changed |= self.same is not None
        mentions = self.mentions
        if cur.mode == "search":
            if self.shapes:
                data["on_detect"] = _only_shape(self.shapes, _SEVERAL_ON_DETECT)
                changed = True
        else:
            enum = self._enumeration()
            live = self._live_groups(cur)
            if enum is not None:
                data["groups"] = self._enum_groups(enum, live, cur)
                data["formation"] = enum[0].shape
                changed = True
            elif self.together and mentions and not self.group_refs:
                groups, sources = self._groups_from_mentions(mentions, cur.formation)
                self._drone_attach(groups, sources)
                data["groups"] = groups
                changed = True
            elif self.group_refs or (mentions and self.shapes):
                data["groups"] = self._ref_groups(live, cur, mentions, edit=True)
                changed = True
            elif mentions:  # retarget: the new targets, current formation
                groups, sources = self._groups_from_mentions(mentions, cur.formation)
                self._drone_attach(groups, sources)
                data["groups"] = groups
                changed = True
            elif self.shapes:
                shape = _only_shape(
                    self.shapes, f"{_SEVERAL_NAMED} (e.g. 'group 1 circle, group 2 square')"
                )
                data["formation"] = shape
                data["groups"] = [{**g, "formation": shape} for g in data["groups"]]
                changed = True
            if self.drones and not (mentions or self.group_refs or enum):
                groups = [dict(g) for g in data["groups"]]
                self._drone_attach(groups, [[]] * len(groups))
                data["groups"] = groups
                changed = True
        if not changed:
            w = " ".join(self.raw.split())[:80]
            raise IntentError(f"nothing to change in {w!r}", [w.lower()])
        if data["mode"] == "track" and not data["groups"]:
            raise IntentError("the edit leaves no group to track", [])
        return self._make(**data)

    def _stopped(self) -> Intent:
        cur = self.current
        a, _b, _kind = self.stop
        data = self._base(cur) if cur is not None else {"mode": "stationary", "raw_text": self.raw}
        stop_clause = self.doc.clause[a]
        in_stop = [m for m in self.mentions if self.doc.clause[m.a] == stop_clause]
        partial = [m for m in in_stop if not m.collective]
        if partial and cur is not None and cur.mode == "track":
            alln = self.ctx.target_names
            drop = {n for m in partial for n in m.names}
            tracked = {n for g in cur.groups for n in g.target_names(alln)}
            missing = [m.words for m in partial if not set(m.names) <= tracked]
            if missing:
                raise IntentError(f"{', '.join(missing)} is not being tracked", missing)
            groups = []
            for g in cur.groups:
                names = [n for n in g.target_names(alln) if n not in drop]
                if names:
                    keep = g.drones if len(names) == len(g.target_names(alln)) else None
                    groups.append({"targets": names, "formation": g.formation, "drones": keep})
            data["groups"] = groups
            if groups:
                self.mentions = [m for m in self.mentions if m not in in_stop]
                self._apply_shape_edit(data)
                self._apply_params(data, cur)
                return self._make(**data)
        data["mode"] = "stationary"
        data["tracking"] = False
        data["hold_position"] = True
        self.mentions = [m for m in self.mentions if m not in in_stop]
        self._apply_shape_edit(data)
        self._apply_params(data, cur)
        return self._make(**data)

    def _apply_shape_edit(self, data: dict) -> None:
        if not self.shapes:
            return
        shape = _only_shape(self.shapes, _SEVERAL_NAMED)
        data["formation"] = shape
        data["groups"] = [{**dict(g), "formation": shape} for g in data.get("groups", [])]

    def _resumed(self) -> Intent:
        cur = self.current
        assert cur is not None
        data = self._base(cur)
        mode = self.resume[2]
        if mode is None:
            if cur.groups:
                mode = "track"
            elif cur.search_region is not None:
                mode = "search"
            else:
                w = self.doc.words(self.resume[0], self.resume[1])
                raise IntentError(f"{w!r}: nothing to resume", [w])
        data["mode"] = mode
        data["tracking"] = mode == "track"
        data["hold_position"] = False
        self._apply_params(data, cur)
        if mode == "track":
            if self.mentions:
                groups, sources = self._groups_from_mentions(self.mentions, cur.formation)
                self._drone_attach(groups, sources)
                data["groups"] = groups
            else:
                self._apply_shape_edit(data)
            if not data["groups"]:
                w = self.doc.words(self.resume[0], self.resume[1])
                raise IntentError(f"{w!r}: no targets to resume tracking", [w])
        else:
            if data.get("search_region") is None:
                w = self.doc.words(self.resume[0], self.resume[1])
                raise IntentError(f"{w!r}: no search region to resume", [w])
            if self.shapes:
                data["on_detect"] = self.shapes[0].shape
        return self._make(**data)


# ---------------------------------------------------------------------- backend


def check_command_input(text: object, context: object, current: object) -> None:
    """Validate the arguments of ``Interpreter.interpret`` (shared by every backend).

    Raises
    ------
    IntentError
        Not text, empty, or longer than :data:`MAX_COMMAND_CHARS`.
    TypeError
        ``context`` is not an :class:`InterpretContext` or ``current`` not an :class:`Intent`.
    """
    if not isinstance(context, InterpretContext):
        raise TypeError(f"context must be an InterpretContext, got {type(context).__name__}")
    if current is not None and not isinstance(current, Intent):
        raise TypeError(f"current must be an Intent or None, got {type(current).__name__}")
    if not isinstance(text, str):
        raise IntentError(f"the command must be text, got {type(text).__name__}", [])
    if not text.strip():
        raise IntentError("empty command", [])
    if len(text) > MAX_COMMAND_CHARS:
        raise IntentError(f"command longer than {MAX_COMMAND_CHARS} characters", [])


class RuleInterpreter:
    """Deterministic rule-based backend (the default); see the module docstring."""

    backend: Backend = Backend.RULES
    name: str = "rules"

    def interpret(
        self, text: str, context: InterpretContext, current: Intent | None = None
    ) -> Intent:
        """Ground ``text`` in ``context``, editing ``current`` where the command is an edit.

        Raises
        ------
        IntentError
            The command cannot be grounded (its ``words`` name the words at fault).
        TypeError
            ``context`` is not an :class:`InterpretContext` or ``current`` not an
            :class:`Intent`.
        """
        check_command_input(text, context, current)
        return _Parse(text, context, current).run()


_DEFAULT = RuleInterpreter()


def interpret(text: str, context: InterpretContext, current: Intent | None = None) -> Intent:
    """Shortcut for ``RuleInterpreter().interpret(text, context, current)``."""
    return _DEFAULT.interpret(text, context, current)

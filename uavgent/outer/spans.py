"""Outer layer, stage 3: typed spans.

:func:`find_spans` reads a tokenised command (:class:`~uavgent.outer.tokens.Doc`) into
:class:`Spans`: every number with its unit and role (spacing, altitude, size, drone count,
their changes), every target reference (by id, label, ordinal, colour, quantifier),
group reference, formation word (plurals included), search region (the region grammar of
:mod:`uavgent.outer.regions`), mode verb, stop/resume phrase and structure word (together,
individually, the others, except, drop, swap, same, respectively, add, merge).

The finders run in a fixed order and *claim* the tokens they read, so a later finder cannot
read the same words again (a region's numbers are not a spacing; "stop following car 2"
is a stop phrase before it is a mode verb):

regions -> detection clauses / "search area" nouns -> stop/resume -> mode verbs -> drone
counts -> formation sizes -> keyword numbers (altitude, spacing) -> targets and group
references -> structure words -> leftover lengths (refused: which quantity?) -> formation
words -> replaced formations ("instead of a cube") -> even-split / edit / enumeration words.

The claim mask is the only state the finders share; each finder's result is a typed
field of :class:`Spans`. What the spans *mean* together is decided by the attachment
(:mod:`uavgent.outer.attach`) and composition (:mod:`uavgent.outer.compose`) stages.

>>> from uavgent.intent import InterpretContext
>>> from uavgent.outer.tokens import tokenise
>>> ctx = InterpretContext(n_drones=24, target_names=("car1", "car2", "car3"))
>>> sp = find_spans(tokenise("Follow car 2 in a circle, 3 m apart", ctx), ctx)
>>> [m.names for m in sp.mentions], [s.shape for s in sp.shapes], sp.spacing_abs[0].value
([('car2',)], ['circle'], 3.0)
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field, fields, replace
from typing import NamedTuple

from rapidfuzz.distance import OSA

from uavgent.formations import FORMATIONS
from uavgent.intent import FormationSize, IntentError, InterpretContext, SearchRegion
from uavgent.outer.lexicon import (
    ARTICLES,
    CLAUSE_PUNCT,
    COLORS,
    DRONE_WORDS,
    EDIT_WORDS,
    ENUM_MARKERS,
    EVEN_SPLIT_WORDS,
    GENERIC_NOUNS,
    GROUP_NOUNS,
    GROUP_PLURALS,
    GUARD_WORDS,
    HALF_SIDES,
    KNOWN_WORDS,
    MEANINGFUL_WORDS,
    NUMERIC,
    PERSON_NOUNS,
    REGION_SYNONYMS,
    RX_ADD,
    RX_ALT_ABS,
    RX_ALT_AT,
    RX_ALT_FACTOR,
    RX_ALT_REL,
    RX_ALT_REL_STEP,
    RX_ALT_VERB,
    RX_CALL_SIGN_NAMED,
    RX_CALL_SIGN_PREFIX,
    RX_DETECT,
    RX_DRONES,
    RX_DROP,
    RX_EVEN_PHRASE,
    RX_EXCEPT,
    RX_EXPAND,
    RX_FROM_TRACKING,
    RX_HALF,
    RX_INDIVIDUALLY,
    RX_LENGTH,
    RX_LOOKFOR,
    RX_MERGE,
    RX_NO_ORDER,
    RX_ON_ITS_OWN,
    RX_OTHERS,
    RX_OTHERS_UNCHANGED,
    RX_RADIO_END,
    RX_REPLACED_SHAPE,
    RX_RESPECTIVELY,
    RX_RESUME,
    RX_SAME,
    RX_SEARCH_NOUN,
    RX_SHIFT,
    RX_SIZES,
    RX_SPACING,
    RX_SPACING_ADD,
    RX_SPACING_FACTOR,
    RX_SPACING_REL,
    RX_STOP,
    RX_SWAP,
    RX_TARGET_CORRECTION,
    RX_TOGETHER,
    RX_UNKNOWN_REGION,
    SEARCH_VERBS,
    SHAPE_VERBS,
    SHAPE_WORDS,
    TARGET_NOUNS,
    TRACK_VERBS,
    TYPO_TARGETS,
    UNIT_FACTOR,
    UNSUPPORTED_SHAPES,
    VEHICLE_NOUNS,
)
from uavgent.outer.regions import find_regions
from uavgent.outer.tokens import Doc, Token, as_int, is_plural, name_tokens, singular

__all__ = [
    "SEVERAL_NAMED",
    "SEVERAL_ON_DETECT",
    "GroupMention",
    "Length",
    "ShapeMention",
    "Spans",
    "TargetMention",
    "distinct_shapes",
    "find_spans",
    "only_shape",
]

#: A word of a relative altitude change that means down ("drop a little lower", "take it down").
_RX_DOWN = re.compile(r"\b(?:lower|down|descend|drop|decrease|reduce)\b")


# ------------------------------------------------------------------------ span types


@dataclass(frozen=True)
class TargetMention:
    """Words that name targets: tokens ``a:b``, the target names they resolve to."""

    a: int
    b: int
    words: str
    names: tuple[str, ...]
    all_targets: bool = False
    each: bool = False
    collective: bool = False


@dataclass(frozen=True)
class GroupMention:
    """Words that name a flying group ("group 2", "the second group", "all groups")."""

    a: int
    b: int
    words: str
    index: int | None  # 0-based; None = every group


@dataclass(frozen=True)
class ShapeMention:
    """A formation word at token ``k`` and the formation it names."""

    k: int
    shape: str
    words: str


SEVERAL_NAMED = "several formations named; say which group gets which"
SEVERAL_ON_DETECT = "several formations for when the target is found"


def distinct_shapes(shapes: Iterable[ShapeMention]) -> list[str]:
    """The formations named in ``shapes``, without repeats, in order of mention."""
    return list(dict.fromkeys(s.shape for s in shapes))


def only_shape(shapes: Sequence[ShapeMention], message: str) -> str | None:
    """The one formation named in ``shapes`` (None if none).

    Raises
    ------
    IntentError
        ``message`` when several distinct formations are named, naming all their words.
    """
    distinct = distinct_shapes(shapes)
    if len(distinct) > 1:
        raise IntentError(message, [s.words for s in shapes])
    return distinct[0] if distinct else None


@dataclass(frozen=True)
class Length:
    """A distance in metres read from ``words`` (a change when ``relative``)."""

    value: float
    words: str
    k: int
    relative: bool = False


@dataclass
class TargetTable:
    """Lookup tables built from the context's target names and labels."""

    names: tuple[str, ...]
    seqs: dict[tuple[str, ...], str] = field(default_factory=dict)
    labels: dict[tuple[str, ...], str] = field(default_factory=dict)
    classes: dict[str, list[str]] = field(default_factory=dict)
    by_index: dict[tuple[str, int], str] = field(default_factory=dict)
    labelled: set[str] = field(default_factory=set)

    @classmethod
    def build(cls, ctx: InterpretContext) -> TargetTable:
        t = cls(ctx.target_names)
        for name in ctx.target_names:
            toks = name_tokens(name)
            if not toks:
                continue
            t.seqs[toks] = name
            alpha = [w for w in toks if w.isalpha()]
            if alpha:
                noun = singular(alpha[-1])
                t.classes.setdefault(noun, []).append(name)
                idx = as_int(float(toks[-1])) if NUMERIC.fullmatch(toks[-1]) else None
                if idx is not None:
                    t.by_index[(noun, idx)] = name
        for name, label in ctx.target_labels.items():
            toks = tuple(w for w in name_tokens(label) if w not in ARTICLES)
            if not toks:
                continue
            t.labels[toks] = name
            if len(toks) > 1 and all(w.isalpha() for w in toks):
                t.labels.setdefault(("".join(toks),), name)  # "whitevan"
            t.labelled.add(name)
            alpha = [w for w in toks if w.isalpha()]
            if alpha:
                members = t.classes.setdefault(singular(alpha[-1]), [])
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


class RegionMention(NamedTuple):
    """A search region read from ``words`` at token ``k`` (``explicit``: coordinates)."""

    region: SearchRegion
    words: str
    k: int
    explicit: bool


class Phrase(NamedTuple):
    """A stop or resume phrase: tokens ``a:b``; ``kind`` "track" / "search" / None."""

    a: int
    b: int
    kind: str | None


class DroneCount(NamedTuple):
    """ "N drones" at token ``k`` (``all_drones``: "all 12 drones", not a group's share)."""

    n: int
    words: str
    k: int
    all_drones: bool


class SizeMention(NamedTuple):
    """A formation size ("a radius of 5 m") and its words."""

    size: FormationSize
    words: str


class Shift(NamedTuple):
    """Move the search region by (dx, dy) metres ("shift it 50 m east")."""

    dx: float
    dy: float
    words: str


class Expansion(NamedTuple):
    """Scale the search region by ``factor`` ("expand the search by 50%")."""

    factor: float
    words: str


class Half(NamedTuple):
    """Keep one half of the search region: ``side`` "north" / "south" / "east" / "west"."""

    side: str
    words: str


class Preview(NamedTuple):
    """A collective mention that introduces a list of targets ("two targets to follow:")."""

    a: int
    b: int
    words: str
    count: int | None
    mention: TargetMention | None = None


class Factor(NamedTuple):
    """Scale the spacing by ``factor`` ("double the spacing")."""

    factor: float
    words: str


@dataclass
class _Found:
    """What the finders have read so far (private to :func:`find_spans`)."""

    tg: TargetTable
    current_region: SearchRegion | None = None
    regions: list[RegionMention] = field(default_factory=list)
    expand: Expansion | None = None
    shift: Shift | None = None
    half: Half | None = None
    stop: Phrase | None = None
    resume: Phrase | None = None
    track_k: list[int] = field(default_factory=list)
    search_k: list[int] = field(default_factory=list)
    mentions: list[TargetMention] = field(default_factory=list)
    group_refs: list[GroupMention] = field(default_factory=list)
    previews: list[Preview] = field(default_factory=list)
    alt_abs: list[Length] = field(default_factory=list)
    alt_rel: list[Length] = field(default_factory=list)
    spacing_abs: list[Length] = field(default_factory=list)
    spacing_rel: list[Length] = field(default_factory=list)
    spacing_factor: list[Factor] = field(default_factory=list)
    alt_factor: list[Factor] = field(default_factory=list)
    drones: list[DroneCount] = field(default_factory=list)
    sizes: list[SizeMention] = field(default_factory=list)
    shapes: list[ShapeMention] = field(default_factory=list)
    even: bool = False
    edit_words: list[str] = field(default_factory=list)
    enum_markers: list[int] = field(default_factory=list)
    unknown_region: str | None = None
    search_noun: bool = False
    together: set[int] = field(default_factory=set)
    individually: bool = False
    dropped: list[TargetMention | GroupMention] = field(default_factory=list)
    swap: str | None = None
    same: str | None = None
    respectively: bool = False
    add: str | None = None
    merge: str | None = None
    structural: list[bool] = field(default_factory=list)


@dataclass(frozen=True)
class Spans:
    """A command read into typed spans (the output of stage 3).

    Token indices (``a``, ``b``, ``k``) refer to :attr:`tokens`; :attr:`clause` gives each
    token's clause number (split at punctuation and clause words).
    """

    raw: str
    """The command as the operator wrote it."""
    prepared: str
    """The normalised, corrected command the tokens index."""
    tokens: tuple[Token, ...]
    clause: tuple[int, ...]
    structural: tuple[bool, ...]
    """Tokens claimed by regions, detection clauses and stop/resume phrases."""
    regions: tuple[RegionMention, ...] = ()
    expand: Expansion | None = None
    shift: Shift | None = None
    half: Half | None = None
    stop: Phrase | None = None
    resume: Phrase | None = None
    track_k: tuple[int, ...] = ()
    """Token indices of track verbs."""
    search_k: tuple[int, ...] = ()
    """Token indices of search verbs."""
    mentions: tuple[TargetMention, ...] = ()
    group_refs: tuple[GroupMention, ...] = ()
    previews: tuple[Preview, ...] = ()
    """Collective mentions that introduce a list of targets (resolved into the list)."""
    alt_abs: tuple[Length, ...] = ()
    alt_rel: tuple[Length, ...] = ()
    spacing_abs: tuple[Length, ...] = ()
    spacing_rel: tuple[Length, ...] = ()
    spacing_factor: tuple[Factor, ...] = ()
    alt_factor: tuple[Factor, ...] = ()
    """ "halve the altitude": a factor on the current (or default) altitude."""
    drones: tuple[DroneCount, ...] = ()
    sizes: tuple[SizeMention, ...] = ()
    shapes: tuple[ShapeMention, ...] = ()
    even: bool = False
    edit_words: tuple[str, ...] = ()
    enum_markers: tuple[int, ...] = ()
    """Token indices of "one ..., one ...", "first ..., second ..." enumerations."""
    unknown_region: str | None = None
    search_noun: bool = False
    together: frozenset[int] = frozenset()
    """Clauses whose targets fly as one group ("together")."""
    individually: bool = False
    dropped: tuple[TargetMention | GroupMention, ...] = ()
    swap: str | None = None
    same: str | None = None
    respectively: bool = False
    add: str | None = None
    merge: str | None = None
    unclaimed: tuple[int, ...] = ()
    """Token indices no finder read (the accounting stage checks them)."""

    def words(self, a: int, b: int) -> str:
        """The command's words of tokens ``a:b`` (empty if ``a >= b``)."""
        if a >= b:
            return ""
        return " ".join(self.prepared[self.tokens[a].start : self.tokens[b - 1].end].split())


# -------------------------------------------------------------------------- finders


def _radio(doc: Doc, ctx: InterpretContext, f: _Found) -> None:
    """Call signs and radio words carry no order: "Rescue Two: ...", "Hawk One, ...",
    "... over." are claimed (a prefix that names a verb, shape, target, parameter or
    edit is kept)."""
    blocked = TRACK_VERBS | SEARCH_VERBS | set(SHAPE_WORDS) | MEANINGFUL_WORDS
    blocked |= TARGET_NOUNS | set(ctx.regions) | EDIT_WORDS
    blocked |= {"leave", "drop", "forget", "remove", "release", "keep", "hold", "stop"}
    blocked |= GROUP_NOUNS | GROUP_PLURALS

    def claim_if_no_order(ks: list[int]) -> None:
        words = {doc.toks[k].text for k in ks}
        words |= {singular(w) for w in words if w.isalpha()}
        if ks and len(ks) <= 10 and not words & blocked:
            doc.claim(ks[0], ks[-1] + 1)

    m = RX_CALL_SIGN_PREFIX.match(doc.s)
    if m:
        claim_if_no_order([k for k, t in enumerate(doc.toks) if t.end <= m.end()])
    for _m, a, b in doc.find(RX_CALL_SIGN_NAMED):
        claim_if_no_order(list(range(a, b)))
    for rx in (RX_RADIO_END, RX_NO_ORDER):
        for _m, a, b in doc.find(rx):
            doc.claim(a, b)


def _unit(m: re.Match[str], group: str = "u") -> float:
    u = m.groupdict().get(group)
    return UNIT_FACTOR[u] if u else 1.0


def _regions(doc: Doc, ctx: InterpretContext, f: _Found) -> None:
    """Search regions from the region stage (:func:`uavgent.outer.regions.find_regions`:
    named regions, boxes, extents, centre and size, circles, polygons; an IntentError
    for one that cannot be read exactly); then region expansion words."""
    named = dict(ctx.regions)
    for key, words in REGION_SYNONYMS.items():
        if key in named:
            for w in words:
                named.setdefault(w, named[key])
    for sp in find_regions(doc.s, named, ctx.geofence, f.current_region):
        ks = [k for k, t in enumerate(doc.toks) if t.start >= sp.start and t.end <= sp.end]
        if not ks or not doc.free(ks[0], ks[-1] + 1):
            continue
        a, b = ks[0], ks[-1] + 1
        j = a - 1  # "the triangle (0, 0), ...", "a box 300 ft by 200 ft": the region's noun
        if sp.explicit and j >= 0 and doc.toks[j].text in SHAPE_WORDS and doc.free(j, a):
            a = j
        f.regions.append(RegionMention(sp.region, doc.words(a, b), a, sp.explicit))
        doc.claim(a, b)
    for k in range(len(doc) - 2):  # "inside the four points (210, 0), ...": their count
        t = doc.toks[k]
        if doc.claimed[k] or t.num is None or doc.toks[k + 1].text not in ("points", "corners"):
            continue
        after = [r for r in f.regions if r.k in (k + 1, k + 2)]
        n = len(after[0].region.vertices_array()) if after else None
        if n is not None and as_int(t.num) == n:
            doc.claim(_article_start(doc, k), k + 2)
    for m, a, b in doc.find(RX_HALF):
        words = doc.words(a, b)
        if f.half is not None:
            raise IntentError(f"two halves of the region: {f.half.words!r}, {words!r}", [words])
        f.half = Half(HALF_SIDES[m.group("dir")], words)
        doc.claim(a, b)
    for m, a, b in doc.find(RX_SHIFT):
        d = float(m.group("v")) * _unit(m)
        dx, dy = {"east": (d, 0), "west": (-d, 0), "north": (0, d), "south": (0, -d)}[
            m.group("dir")
        ]
        f.shift = Shift(dx, dy, doc.words(a, b))
        doc.claim(a, b)
    for m, a, b in doc.find(RX_EXPAND):
        verb = m.group("verb")
        if f.regions and m.group("v") is None and m.group("t") is None:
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
            raise IntentError(f"{w!r}: say by how much (e.g. 'by 50%' or 'by a factor of 2')", [w])
        if not math.isfinite(factor) or factor <= 0.0 or factor > 100.0:
            w = doc.words(a, b)
            raise IntentError(f"{w!r}: expansion factor must be in (0, 100]", [w])
        f.expand = Expansion(factor, doc.words(a, b))
        doc.claim(a, b)


def _detection_and_nouns(doc: Doc, ctx: InterpretContext, f: _Found) -> None:
    for rx in (RX_SEARCH_NOUN, RX_DETECT):
        for _m, a, b in doc.find(rx):
            doc.claim(a, b)
            if rx is RX_SEARCH_NOUN:
                f.search_noun = True


def _stop_resume(doc: Doc, ctx: InterpretContext, f: _Found) -> None:
    for rx in RX_STOP:
        for m, a, b in doc.find(rx):
            v = m.groupdict().get("v")
            kind = None
            if v:
                if any(w in v for w in ("track", "follow", "chas", "pursu", "escort", "shad")):
                    kind = "track"
                elif any(w in v for w in ("search", "scan", "explor", "patrol", "sweep")):
                    kind = "search"
            if f.stop is None:
                f.stop = Phrase(a, b, kind)
            doc.claim(a, b)
    for rx in RX_RESUME:
        for m, a, b in doc.find(rx):
            v = m.groupdict().get("v") or ""
            kind = None
            if any(w in v for w in ("track", "follow", "chas", "pursu", "escort", "shad")):
                kind = "track"
            elif v:
                kind = "search"
            if f.resume is None:
                f.resume = Phrase(a, b, kind)
            doc.claim(a, b)


def _mode_verbs(doc: Doc, ctx: InterpretContext, f: _Found) -> None:
    for _m, a, b in doc.find(RX_LOOKFOR):
        f.search_k.append(a)
        doc.claim(a, b)
    for k, t in enumerate(doc.toks):
        if doc.claimed[k]:
            continue
        if t.text in SEARCH_VERBS:
            f.search_k.append(k)
        elif t.text in TRACK_VERBS:
            f.track_k.append(k)
    for m, _a, _b in doc.find(RX_UNKNOWN_REGION):
        f.unknown_region = m.group("w")


def _drone_counts(doc: Doc, ctx: InterpretContext, f: _Found) -> None:
    for m, a, b in doc.find(RX_DRONES):
        w = doc.words(a, b)
        n = as_int(float(m.group("v")))
        if n is None or n < 1:
            raise IntentError(f"{w!r}: the number of drones must be a whole number >= 1", [w])
        if n > ctx.n_drones:
            raise IntentError(f"{w!r}: the swarm has only {ctx.n_drones} drones", [w])
        f.drones.append(DroneCount(n, w, a, bool(m.group("all"))))
        doc.claim(a, b)


# -------------------------------------------------------------- targets
def _fail(msg: str, words: str, lenient: bool) -> None:
    if not lenient:
        raise IntentError(msg, [words])


def _mention(
    doc: Doc,
    ctx: InterpretContext,
    f: _Found,
    a,
    b,
    names,
    lenient,
    *,
    each=False,
    collective=False,
    count=None,
):
    words = doc.words(a, b)
    doc.claim(a, b)
    names = tuple(dict.fromkeys(names))
    if not names:
        known = ", ".join(ctx.target_names) or "none"
        _fail(f"unknown target {words!r}; known targets: {known}", words, lenient)
        return
    if count is not None and count != len(names):
        named = {n for m in f.mentions if not m.collective for n in m.names}
        rest = tuple(n for n in names if n not in named)
        if collective and named and len(rest) == count:  # "the van a cross, both cars ..."
            names = rest
    if count is not None and count != len(names):
        picked = _apposition(doc, ctx, b, names)
        if picked is not None and len(picked[1]) == count:  # "the two cars, red and blue,"
            doc.claim(b, picked[0])
            f.mentions.append(TargetMention(a, picked[0], words, picked[1], collective=True))
            return
        if collective and _introduces(doc, b):  # "two targets to follow: ..." names them next
            f.previews.append(Preview(a, b, words, count))
            return
        _fail(
            f"{words!r} names {count} targets but {len(names)} match ({', '.join(names)})",
            words,
            lenient,
        )
        return
    all_t = collective and set(names) == set(ctx.target_names) and not each
    mention = TargetMention(a, b, words, names, all_targets=all_t, each=each, collective=collective)
    if collective and _introduces(doc, b):  # "track all three - the van in a square, ..."
        f.previews.append(Preview(a, b, words, count, mention))
    f.mentions.append(mention)


def _coloured(ctx: InterpretContext, colour: str) -> list[str]:
    """The targets whose label holds the word ``colour`` ("red" -> car1 of "red car")."""
    return [n for n, lab in ctx.target_labels.items() if colour in lab.lower().split()]


def _apposition(
    doc: Doc, ctx: InterpretContext, b: int, names: tuple[str, ...]
) -> tuple[int, tuple[str, ...]] | None:
    """ "the two cars, red and blue, ...": colours after a counted mention (from token
    ``b``) that pick one labelled target each among ``names``; ``(end token, picked)``."""
    if doc.text(b) != ",":
        return None
    picked: list[str] = []
    k = b + 1
    while k < len(doc) and doc.text(k) is not None:
        w = doc.toks[k].text
        if w in COLORS:
            hit = [n for n in _coloured(ctx, w) if n in names]
            if len(hit) != 1:
                return None
            picked.append(hit[0])
        elif w not in ("and", ","):
            break
        k += 1
    if len(picked) < 2:
        return None
    end = k if doc.toks[k - 1].text != "," else k - 1
    return end, tuple(dict.fromkeys(picked))


def _joined_colours(doc: Doc, ctx: InterpretContext, k: int) -> tuple[int, tuple[str, ...]] | None:
    """ "the red and blue cars", "red, blue and white vehicles" from token ``k``: each colour
    picks one labelled target; ``(end token, names)`` or None."""
    picked: list[str] = []
    j = k
    while j < len(doc) and doc.text(j) is not None:
        w = doc.toks[j].text
        if w in COLORS:
            hit = _coloured(ctx, w)
            if len(hit) != 1:
                return None
            picked.append(hit[0])
        elif w not in ("and", ",", "or") or not picked:
            break
        j += 1
    noun = doc.text(j)
    if (
        len(picked) < 2
        or noun is None
        or not is_plural(noun)
        or singular(noun)
        not in (
            *VEHICLE_NOUNS,
            "vehicle",
            *TARGET_NOUNS,
        )
    ):
        return None
    return j + 1, tuple(dict.fromkeys(picked))


def _introduces(doc: Doc, b: int) -> bool:
    """The words after token ``b`` introduce a list: ":" or "-" within two words
    ("two targets to follow: ...", "all three - the van ...")."""
    return any(k < len(doc) and doc.toks[k].text in (":", "-") for k in range(b, b + 3))


def _resolve_previews(f: _Found) -> None:
    """A collective mention that introduces a list ("all three - the van in a square, the
    others in circles") is replaced by the targets the list names; a count it gave must
    match them ("two targets to follow: ... the blue car, ... the red car")."""
    for p in f.previews:
        later = [m for m in f.mentions if m.a >= p.b and m is not p.mention]
        names = list(dict.fromkeys(n for m in later for n in m.names))
        if p.mention is not None and not later:
            continue  # nothing listed after it: the collective mention stands
        if p.count is not None and p.count != len(names):
            raise IntentError(
                f"{p.words!r} announces {p.count} targets but {len(names)} are named"
                + (f" ({', '.join(names)})" if names else ""),
                [p.words],
            )
        f.mentions = [m for m in f.mentions if m is not p.mention]


def _article_start(doc: Doc, k: int) -> int:
    return k - 1 if k > 0 and doc.text(k - 1) in ARTICLES else k


def _targets(doc: Doc, ctx: InterpretContext, f: _Found) -> None:
    tg = f.tg
    lenient = bool(f.search_k) and not f.track_k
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
            idx = as_int(doc.toks[j].num) if doc.text(j) is not None else None
            if idx is not None and idx < 1:
                w = doc.words(k, j + 1)
                raise IntentError(f"{w!r}: groups are numbered from 1", [w])
            if idx is not None:
                f.group_refs.append(GroupMention(k, j + 1, doc.words(k, j + 1), idx - 1))
                doc.claim(k, j + 1)
                k = j + 1
                continue
        if w in GROUP_PLURALS and nxt is not None and doc.toks[k + 1].num is not None:
            j = k + 1
            while j < n and doc.text(j) is not None:
                idx = as_int(doc.toks[j].num)
                if idx is not None and idx < 1:
                    raise IntentError(f"'group {idx}': groups are numbered from 1", [f"{idx}"])
                if idx is not None:
                    f.group_refs.append(GroupMention(j, j + 1, f"group {idx}", idx - 1))
                elif doc.text(j) not in (",", "and"):
                    break
                j += 1
            doc.claim(k, j)
            k = j
            continue
        if (w.startswith("ord") or w == "last") and nxt in GROUP_NOUNS:
            idx = doc.toks[k].ordinal
            a = _article_start(doc, k)
            f.group_refs.append(
                GroupMention(a, k + 2, doc.words(a, k + 2), (idx - 1) if idx else -1)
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
            f.group_refs.append(GroupMention(k, j + 1, doc.words(k, j + 1), None))
            doc.claim(k, j + 1)
            k = j + 1
            continue
        # -- labels and exact names
        hit = _match_seq(doc, k, labels) or _match_seq(doc, k, seqs)
        if hit is not None:
            L, name = hit
            _mention(doc, ctx, f, k, k + L, [name], lenient)
            k += L
            continue
        sing = singular(w) if w.isalpha() else w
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
                    idx = as_int(doc.toks[jj].num)
                    if idx is not None:
                        nums.append((idx, jj))
                        if not is_plural(w):
                            break
                    elif doc.text(jj) not in (",", "and") or not is_plural(w):
                        break
                    jj += 1
                if nums:
                    for idx, pos in nums:
                        a0 = k if pos == nums[0][1] else pos
                        name = _resolve_index(doc, ctx, f, sing, idx, members)
                        words_a = k if len(nums) == 1 else a0
                        _mention(doc, ctx, f, words_a, pos + 1, [name] if name else [], lenient)
                    doc.claim(k, nums[-1][1] + 1)
                    k = nums[-1][1] + 1
                    continue
        # -- "the first two cars", "the last 2 targets"
        if (w == "ord1" or w == "last") and nxt is not None and doc.toks[k + 1].num is not None:
            noun = doc.text(k + 2)
            count = as_int(doc.toks[k + 1].num)
            nm = tg.members(singular(noun)) if noun and is_plural(noun) else None
            if nm is not None and count is not None and 1 <= count <= len(nm):
                ordered = tg.ordered(singular(noun), nm)
                pick = ordered[:count] if w == "ord1" else ordered[-count:]
                _mention(doc, ctx, f, _article_start(doc, k), k + 3, pick, lenient, collective=True)
                k += 3
                continue
        # -- ordinal + noun: "the first car", "the last target"
        if (w.startswith("ord") or w == "last") and nxt is not None and nxt.isalpha():
            nm = tg.members(singular(nxt))
            if nm is not None:
                ordered = tg.ordered(singular(nxt), nm)
                i = (doc.toks[k].ordinal or 0) - 1 if w != "last" else len(ordered) - 1
                a = _article_start(doc, k)
                name = ordered[i] if 0 <= i < len(ordered) else None
                _mention(doc, ctx, f, a, k + 2, [name] if name else [], lenient)
                k += 2
                continue
        # -- colours joined before one plural noun: "the red and blue cars"
        joined = _joined_colours(doc, ctx, k)
        if joined is not None:
            end, names = joined
            for name in names:  # each colour names its own target
                _mention(doc, ctx, f, _article_start(doc, k), end, [name], lenient)
            k = end
            continue
        # -- colour + noun without a matching label: "the blue car"
        one = nxt is not None and doc.toks[k + 1].src == "one"
        if w in COLORS and nxt is not None and (nxt.isalpha() or one):
            noun = "one" if one else singular(nxt)
            nm = tg.members(noun) if not one else None
            if one or (nm is not None and noun in VEHICLE_NOUNS):
                # "the red one", "the red sedan", "the blue vehicle": the colour picks
                coloured = _coloured(ctx, w)
                if len(coloured) == 1 and (one or not nm or coloured[0] in nm):
                    _mention(doc, ctx, f, _article_start(doc, k), k + 2, coloured, lenient)
                    k += 2
                    continue
            if nm is not None:
                a = _article_start(doc, k)
                ok = len(nm) == 1 and nm[0] not in tg.labelled
                _mention(doc, ctx, f, a, k + 2, nm if ok else [], lenient)
                k += 2
                continue
        # -- quantifiers
        if w in ("all", "both", "each", "every"):
            if _quantifier(doc, ctx, f, k, lenient):
                k += 1
                continue
        if w == "convoy":  # "everyone" means the drones, not the targets
            _mention(
                doc,
                ctx,
                f,
                _article_start(doc, k),
                k + 1,
                ctx.target_names,
                lenient,
                collective=True,
            )
            k += 1
            continue
        # -- number (+ one adjective) + plural noun: "three suspects", "three escaping cars"
        if doc.toks[k].num is not None and nxt is not None and nxt.isalpha():
            j = k + 1
            noun = nxt
            if not is_plural(noun) or f.tg.members(singular(noun)) is None:
                after = doc.text(k + 2)
                if after is not None and after.isalpha() and is_plural(after):
                    j, noun = k + 2, after
            nm = tg.members(singular(noun)) if is_plural(noun) else None
            cnt = as_int(doc.toks[k].num)
            if nm is not None and cnt is not None:
                nm = tg.ordered(singular(noun), nm)
                _mention(doc, ctx, f, k, j + 1, nm, lenient, collective=True, count=cnt)
                k = j + 1
                continue
        # -- "one square per car": one group per target
        if members is not None and not is_plural(w) and doc.text(k - 1) == "per":
            f.individually = True
            doc.claim(k - 1, k + 1)
            k += 1
            continue
        # -- bare nouns
        if members is not None:
            a = _article_start(doc, k)
            if is_plural(w):
                _mention(doc, ctx, f, a, k + 1, tg.ordered(sing, members), lenient, collective=True)
            elif len(members) == 1:
                _mention(doc, ctx, f, a, k + 1, members, lenient)
            elif members:
                words = doc.words(a, k + 1)
                doc.claim(a, k + 1)
                _fail(
                    f"{words!r} is ambiguous: it could be {', '.join(members)}",
                    words,
                    lenient,
                )
            else:
                _mention(doc, ctx, f, a, k + 1, [], lenient)
            k += 1
            continue
        k += 1


def _structure(doc: Doc, ctx: InterpretContext, f: _Found) -> None:
    """Words that shape the groups: together, individually, the others, except, drop,
    swap, same, respectively (each claimed where it is read)."""
    for k, t in enumerate(doc.toks):  # bare ordinals: "..., second a square, third a cross"
        if doc.claimed[k] or t.ordinal is None:
            continue
        if k > 0 and doc.toks[k - 1].text not in ("the", "and", ",", ";", "."):
            continue  # "for a second", "first of all": not a reference
        groups_named = f.group_refs or any(x.text in GROUP_NOUNS | GROUP_PLURALS for x in doc.toks)
        if groups_named:
            end = k + 2 if doc.text(k + 1) is not None and doc.toks[k + 1].src == "one" else k + 1
            f.group_refs.append(GroupMention(k, end, t.src, t.ordinal - 1))
            doc.claim(k, end)
        elif f.mentions and len(ctx.target_names) > 1:
            i = t.ordinal - 1
            names = ctx.target_names
            name = names[i] if 0 <= i < len(names) else None
            _mention(doc, ctx, f, k, k + 1, [name] if name else [], False)
    f.mentions.sort(key=lambda m: m.a)
    f.group_refs.sort(key=lambda g: g.a)
    for k in range(2, len(doc)):  # "one grid each": one group per target
        if doc.text(k) == "each" and doc.toks[k - 1].text in SHAPE_WORDS:
            if doc.toks[k - 2].src == "one" or doc.toks[k - 2].text == "a":
                f.individually = True
                doc.claim(k, k + 1)
                doc.claim(k - 2, k - 1)
    for m_ in list(RX_TARGET_CORRECTION.finditer(doc.view)):  # "the van, no, the red car"
        a, b = doc.starts.get(m_.start()), doc.ends.get(m_.end())
        if a is None or b is None:
            continue
        b += 1
        before = [m for m in f.mentions if m.b <= a]
        inside = [m for m in f.mentions if a <= m.a and m.b <= b]
        after = [m for m in f.mentions if m.a >= b]
        gap = after[0].a - b if after else -1
        listed = len(before) > 1 and before[-1].a - before[-2].b <= 1  # "car 2 and car 3, no"
        if before and (gap == 0 or (gap == 1 and doc.toks[b].text in ARTICLES)) and not listed:
            f.mentions = [m for m in f.mentions if m is not before[-1] and m not in inside]
            doc.claim(a, b)  # the marker and the retracted words
    if f.group_refs or f.mentions:  # "group 2 a circle, leave the others alone"
        for _m, a, b in doc.find(RX_OTHERS_UNCHANGED):
            doc.claim(a, b)
    for _m, a, b in doc.find(RX_MERGE):
        f.merge = f.merge or doc.words(a, b)
        doc.claim(a, b)
    if f.mentions:
        for _m, a, b in doc.find(RX_ADD):
            f.add = f.add or doc.words(a, b)
            doc.claim(a, b)
    for _m, a, b in doc.find(RX_ON_ITS_OWN):
        doc.claim(a, b)
    for _m, a, b in doc.find(RX_TOGETHER):
        f.together.add(doc.clause[a])
        doc.claim(a, b)
    for _m, a, b in doc.find(RX_INDIVIDUALLY):
        f.individually = True
        doc.claim(a, b)
    for _m, a, b in doc.find(RX_RESPECTIVELY):
        f.respectively = True
        doc.claim(a, b)
    for _m, a, b in doc.find(RX_SAME):
        f.same = f.same or doc.words(a, b)
        doc.claim(a, b)
    for _m, a, b in doc.find(RX_SWAP):
        f.swap = f.swap or doc.words(a, b)
        doc.claim(a, b)
    for _m, a, b in doc.find(RX_EXCEPT):
        nxt = [m for m in f.mentions if m.a in (b, b + 1)]
        if not nxt:
            continue  # a "not" elsewhere is left for the accountability check
        doc.claim(a, b)
        out = set(nxt[0].names)
        f.mentions = [m for m in f.mentions if m is not nxt[0]]
        f.mentions = [
            replace(m, names=tuple(n for n in m.names if n not in out), all_targets=False)
            if m.collective
            else m
            for m in f.mentions
        ]
    for k in range(len(doc)):  # "leave car 1 alone": car 1 keeps what it has (no change)
        if doc.text(k) not in ("leave", "keep"):
            continue
        end = next(
            (
                j
                for j in range(k + 2, min(len(doc), k + 8))
                if doc.toks[j].text in ("alone", "unchanged", "untouched")
                or (doc.text(j) == "as" and doc.text(j + 1) in ("is", "it", "they", "before"))
            ),
            None,
        )
        if end is None:
            continue
        kept = [m for m in f.mentions if k < m.a and m.b <= end]
        between = range(k + 1, end)
        if kept and all(doc.claimed[j] or doc.toks[j].text in ARTICLES for j in between):
            f.mentions = [m for m in f.mentions if m not in kept]
            doc.claim(k, k + 1)
            stop = end + 1
            while stop < len(doc) and doc.text(stop) in ("is", "it", "they", "are", "before"):
                stop += 1
            doc.claim(end, stop)
    for k in range(len(doc)):  # "let the white van go": the targets between are dropped
        if doc.text(k) != "let":
            continue
        go = next((j for j in range(k + 2, min(len(doc), k + 8)) if doc.text(j) == "go"), None)
        if go is None:
            continue
        held = [m for m in f.mentions if k < m.a and m.b <= go]
        between = range(k + 1, go)
        if held and all(doc.claimed[j] or doc.toks[j].text in ARTICLES for j in between):
            f.dropped += held
            f.mentions = [m for m in f.mentions if m not in held]
            doc.claim(k, k + 1)
            doc.claim(go, go + 1)
    for _m, a, b in doc.find(RX_DROP):
        end = next((k for k in range(b, len(doc)) if doc.toks[k].text in CLAUSE_PUNCT), len(doc))
        subjects = [x for x in (*f.mentions, *f.group_refs) if b <= x.a < end]
        if not subjects:
            continue
        doc.claim(a, b)
        f.dropped += subjects
        f.mentions = [m for m in f.mentions if m not in subjects]
        f.group_refs = [g for g in f.group_refs if g not in subjects]
        for _m2, a2, b2 in doc.find(RX_FROM_TRACKING):
            doc.claim(a2, b2)
    for _m, a, b in doc.find(RX_OTHERS):
        named = {
            n
            for x in (*f.mentions, *f.dropped)
            if not getattr(x, "collective", False)
            for n in getattr(x, "names", ())
        }
        rest = [n for n in ctx.target_names if n not in named]
        words = doc.words(a, b)
        if not rest or not named:
            raise IntentError(f"{words!r}: no other targets to refer to", [words])
        doc.claim(a, b)
        f.mentions.append(TargetMention(a, b, words, tuple(rest), collective=True))
        f.mentions.sort(key=lambda m: m.a)
    _resolve_previews(f)


def _match_seq(doc: Doc, k: int, table) -> tuple[int, str] | None:
    for seq, name in table:
        L = len(seq)
        if k + L <= len(doc) and doc.free(k, k + L):
            if tuple(t.text for t in doc.toks[k : k + L]) == seq:
                return L, name
    return None


def _resolve_index(
    doc: Doc, ctx: InterpretContext, f: _Found, noun: str, idx: int, members: list[str]
) -> str | None:
    if (noun, idx) in f.tg.by_index:
        return f.tg.by_index[(noun, idx)]
    if noun in GENERIC_NOUNS or (noun == "vehicle" and members):
        pool = list(ctx.target_names) if noun in GENERIC_NOUNS else members
        return pool[idx - 1] if 1 <= idx <= len(pool) else None
    return None


def _quantifier(doc: Doc, ctx: InterpretContext, f: _Found, k: int, lenient: bool) -> bool:
    """'all (the) (three) cars', 'all three', 'both', 'each car', 'all of them'."""
    q = doc.text(k)
    nxt = doc.text(k + 1)
    if (
        q == "both"
        and len({n for m in f.mentions for n in m.names}) == 2
        and (nxt is None or f.tg.members(singular(nxt)) is None)
    ):
        doc.claim(k, k + 1)  # "the red one and the van: follow both"
        return True
    if q == "each" and doc.text(k + 1) is not None and doc.toks[k + 1].src == "one":
        if doc.text(k + 2) != "of":
            doc.claim(k, k + 2)  # "each one with a triangle": one group per target
            f.individually = True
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
        count = as_int(doc.toks[j].num)
        j += 1
    nw = doc.text(j)
    each = q in ("each", "every")
    after = doc.text(j + 1)
    if (  # "all three suspect vehicles": an adjective noun before the plural noun
        nw is not None
        and not is_plural(nw)
        and after is not None
        and is_plural(after)
        and f.tg.members(singular(after)) is not None
    ):
        j, nw = j + 1, after
    if nw is not None and nw.isalpha() and nw not in DRONE_WORDS:
        nm = f.tg.members(singular(nw))
        if nm is not None and (each or is_plural(nw) or q == "both"):
            nm = f.tg.ordered(singular(nw), nm)
            if q == "both" and count is None:
                count = 2
            _mention(
                doc, ctx, f, k, j + 1, nm, lenient, each=each, collective=not each, count=count
            )
            return True
    if nw in ("them", "one") or (nw is None and count is None and j > k + 1):
        if q == "both" and count is None:
            count = 2
        _mention(
            doc,
            ctx,
            f,
            k,
            j + 1 if nw else j,
            ctx.target_names,
            lenient,
            each=each,
            collective=not each,
            count=count,
        )
        return True
    if count is not None and (nw is None or nw not in DRONE_WORDS):
        _mention(doc, ctx, f, k, j, ctx.target_names, lenient, collective=True, count=count)
        return True
    if q == "both" and (nw is None or nw not in DRONE_WORDS):
        _mention(doc, ctx, f, k, k + 1, ctx.target_names, lenient, collective=True, count=2)
        return True
    if q == "all" and k > 0 and doc.toks[k - 1].text in TRACK_VERBS:
        _mention(doc, ctx, f, k, k + 1, ctx.target_names, lenient, collective=True)
        return True
    return False


# -------------------------------------------------------------- numbers
def _value(doc: Doc, m: re.Match[str], a: int, b: int, *, rel_sign: float = 0.0) -> Length:
    v = float(m.group("v")) * _unit(m)
    va = doc.span(m, "v")[0]
    vb = doc.span(m, "u")[1] if m.groupdict().get("u") else doc.span(m, "v")[1]
    words = doc.words(va, vb)
    if rel_sign:
        return Length(rel_sign * v, doc.words(a, b), a, relative=True)
    return Length(v, words, a)


def _sizes(doc: Doc, ctx: InterpretContext, f: _Found) -> None:
    """Formation sizes ("a circle 10 m wide", "radius twenty metres", "10 m on a side")."""
    for kind, patterns in RX_SIZES.items():
        for rx in patterns:
            for m, a, b in doc.find(rx):
                if not m.group("u") and not any(
                    doc.toks[k].text in SHAPE_WORDS for k in range(max(0, a - 3), a)
                ):
                    continue  # a bare number is a size only right after a shape
                v = _value(doc, m, a, b).value
                words = doc.words(a, b)
                if not (math.isfinite(v) and 0 < v <= 10_000):
                    raise IntentError(f"{words!r}: a formation size must be > 0 m", [words])
                f.sizes.append(SizeMention(FormationSize(kind=kind, value_m=v), words))
                doc.claim(a, b)


def _numbers(doc: Doc, ctx: InterpretContext, f: _Found) -> None:
    for rx in RX_ALT_ABS:
        for m, a, b in doc.find(rx):
            f.alt_abs.append(_value(doc, m, a, b))
            doc.claim(a, b)
    for rx in RX_SPACING_FACTOR:
        for m, a, b in doc.find(rx):
            verb = m.group("f")
            halve = verb.startswith(("halve", "half", "cut", "reduce"))
            factor = 0.5 if halve else 3.0 if verb.startswith(("trip", "three")) else 2.0
            f.spacing_factor.append(Factor(factor, doc.words(a, b)))
            doc.claim(a, b)
    for m, a, b in doc.find(RX_ALT_FACTOR):
        verb = m.group("f") or m.group("g")
        factor = 0.5 if verb.startswith("halve") else 3.0 if verb.startswith("trip") else 2.0
        f.alt_factor.append(Factor(factor, doc.words(a, b)))
        doc.claim(a, b)
    for m, a, b in doc.find(RX_SPACING_ADD):
        sign = -1.0 if m.group("dir") == "take" else 1.0
        f.spacing_rel.append(_value(doc, m, a, b, rel_sign=sign))
        doc.claim(a, b)
    for m, a, b in doc.find(RX_SPACING_REL):
        sign = (
            -1.0 if m.group("dir") in ("decrease", "reduce", "lower", "tighten", "shrink") else 1.0
        )
        f.spacing_rel.append(_value(doc, m, a, b, rel_sign=sign))
        doc.claim(a, b)
    for rx in RX_SPACING:
        for m, a, b in doc.find(rx):
            f.spacing_abs.append(_value(doc, m, a, b))
            doc.claim(a, b)
    for rx in (RX_ALT_VERB, RX_ALT_AT):
        for m, a, b in doc.find(rx):
            f.alt_abs.append(_value(doc, m, a, b))
            doc.claim(a, b)
    for rx in RX_ALT_REL:
        for m, a, b in doc.find(rx):
            d = m.group("dir")
            sign = -1.0 if _RX_DOWN.search(d) else 1.0
            f.alt_rel.append(_value(doc, m, a, b, rel_sign=sign))
            doc.claim(a, b)
    for rx in RX_ALT_REL_STEP:
        for m, a, b in doc.find(rx):
            d = m.group("dir").split()[-1]
            sign = -1.0 if _RX_DOWN.search(d) else 1.0
            f.alt_rel.append(Length(sign * ctx.altitude_step, doc.words(a, b), a, relative=True))
            doc.claim(a, b)


def _lengths(doc: Doc, ctx: InterpretContext, f: _Found) -> None:
    """A leftover 'N unit' length has no keyword: refused (which quantity is it?)."""
    for _m, a, b in doc.find(RX_LENGTH):
        near = {doc.toks[k].text for k in range(max(0, a - 2), min(len(doc), b + 2))}
        guard = near & GUARD_WORDS
        if guard:
            ks = [
                k for k in range(max(0, a - 2), min(len(doc), b + 2)) if doc.toks[k].text in guard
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
def _shapes(doc: Doc, ctx: InterpretContext, f: _Found) -> None:
    n = len(doc)
    for k in range(n):
        w = doc.text(k)
        if w is None or not w.isalpha():
            continue
        prev = doc.toks[k - 1].text if k > 0 else ""
        nxt = doc.toks[k + 1].text if k + 1 < n else ""
        shape_ctx_prev = prev in ("a", "an", "in", "into", "the", "own", "with")
        shape_ctx_next = nxt in ("formation", "shape", "shaped", "-", "sign", "pattern")
        if w == "figure" and nxt in ("8", "eight"):
            _unsupported("figure eight")
        if w in ("v", "x", "plus"):
            after_group = k > 0 and doc.claimed[k - 1] and (nxt in CLAUSE_PUNCT or k + 1 == n)
            if shape_ctx_prev or shape_ctx_next or (after_group and _names_group(f, k)):
                _add_shape(doc, f, k, "v" if w == "v" else "cross", w)
            continue
        if w == "single" and nxt == "file":
            _add_shape(doc, f, k, "line", "single file")
            continue
        if w == "line" and nxt == "of" and k + 2 < n and doc.toks[k + 2].text == "sight":
            continue
        if w in SHAPE_WORDS:
            _add_shape(doc, f, k, SHAPE_WORDS[w], w)
            continue
        if w in UNSUPPORTED_SHAPES:
            _unsupported(w)
        if len(w) >= 5 and w not in KNOWN_WORDS:
            for cand in TYPO_TARGETS:
                if OSA.distance(w, cand, score_cutoff=1) == 1:
                    if cand in UNSUPPORTED_SHAPES:
                        _unsupported(w)
                    _add_shape(doc, f, k, SHAPE_WORDS[cand], w)
                    break


def _names_group(f: _Found, k: int) -> bool:
    """A group or target reference ends right before token ``k`` ("group 3 v")."""
    return any(x.b == k for x in (*f.group_refs, *f.mentions))


def _replaced_shapes(doc: Doc, ctx: InterpretContext, f: _Found) -> None:
    """ "a circle instead of a cube": the shape after 'instead of' is the old one;
    "surround them with a cube": the verb is the action, the noun the formation."""
    verbs = [
        sh
        for sh in f.shapes
        if doc.toks[sh.k].text in SHAPE_VERBS
        and any(o.k > sh.k and doc.clause[o.k] == doc.clause[sh.k] for o in f.shapes)
    ]
    f.shapes = [sh for sh in f.shapes if sh not in verbs]
    for _m, a, b in doc.find(RX_REPLACED_SHAPE):
        old = [sh for sh in f.shapes if sh.k == b]
        if old:
            doc.claim(a, b)
            f.shapes = [sh for sh in f.shapes if sh is not old[0]]


def _add_shape(doc: Doc, f: _Found, k: int, shape: str, words: str) -> None:
    f.shapes.append(ShapeMention(k, shape, words))
    doc.claim(k, k + 1)


def _unsupported(w: str) -> None:
    raise IntentError(f"unsupported formation {w!r}; valid shapes: {', '.join(FORMATIONS)}", [w])


def _misc_words(doc: Doc, ctx: InterpretContext, f: _Found) -> None:
    for m in RX_EVEN_PHRASE.finditer(doc.s):  # "divide the drones in equal parts"
        f.even = True
        for k, t in enumerate(doc.toks):  # "equal" is placed (an edit verb stays an edit verb)
            if t.start >= m.start() and t.end <= m.end() and t.text == "equal":
                doc.claim(k, k + 1)
    for k, t in enumerate(doc.toks):
        if doc.claimed[k]:
            continue
        w = t.text
        if w in EVEN_SPLIT_WORDS:
            f.even = True
        if w in EDIT_WORDS and not (w == "set" and doc.text(k + 1) == "up"):
            f.edit_words.append(w)  # "set up a grid" creates, "set the spacing" edits
        if w == "make" and k + 1 < len(doc) and doc.toks[k + 1].text not in ("a", "an"):
            f.edit_words.append(w)
        if (t.num == 1 and t.src == "one") or w in ENUM_MARKERS:
            f.enum_markers.append(k)


#: The finders, in claiming order (see the module docstring).
_FINDERS_BEFORE_MODE = (_radio, _regions, _detection_and_nouns, _stop_resume)
_FINDERS = (
    _mode_verbs,
    _drone_counts,
    _sizes,
    _numbers,
    _targets,
    _structure,
    _lengths,
    _shapes,
    _replaced_shapes,
    _misc_words,
)


def find_spans(
    doc: Doc,
    ctx: InterpretContext,
    raw: str | None = None,
    current_region: SearchRegion | None = None,
) -> Spans:
    """Read the tokenised command ``doc`` into typed :class:`Spans` (stage 3).

    ``current_region`` is the search region in force (a one-axis extent restricts it).
    ``doc``'s claim mask is filled in (tokens a finder read); ``raw`` is the operator's
    text (default: the prepared text).

    Raises
    ------
    IntentError
        Words that cannot be grounded: unknown or ambiguous targets, unsupported
        formations, a region, number or size that cannot be read exactly, a length with no
        quantity ("follow car 2, 8 m").
    """
    f = _Found(TargetTable.build(ctx), current_region)
    for finder in _FINDERS_BEFORE_MODE:
        finder(doc, ctx, f)
    f.structural = list(doc.claimed)
    for finder in _FINDERS:
        finder(doc, ctx, f)
    values = {}
    for fl in fields(_Found):
        if fl.name in ("tg", "current_region"):
            continue
        v = getattr(f, fl.name)
        values[fl.name] = (
            frozenset(v) if isinstance(v, set) else tuple(v) if isinstance(v, list) else v
        )
    return Spans(
        raw=doc.s if raw is None else raw,
        prepared=doc.s,
        tokens=tuple(doc.toks),
        clause=tuple(doc.clause),
        unclaimed=tuple(k for k, c in enumerate(doc.claimed) if not c),
        **values,
    )

"""Typed span records of stage 3 and the finders' shared accumulator.

The records (:class:`TargetMention`, :class:`Length`, :class:`RegionMention`, ...) are what the
finders of :mod:`uavgent.outer.spans` read; :class:`Found` collects them while the finders run
and :class:`Spans` is the frozen result handed to attachment and composition.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from typing import NamedTuple

from uavgent.intent import FormationSize, IntentError, InterpretContext, SearchRegion
from uavgent.outer.lexicon import (
    ARTICLES,
    GENERIC_NOUNS,
    NUMERIC,
    PERSON_NOUNS,
    TARGET_NOUNS,
    VEHICLE_NOUNS,
)
from uavgent.outer.tokens import Doc, Token, as_int, name_tokens, singular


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
    each: bool = False
    """ "8 drones each": the count of every group."""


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
    """Scale the search region by ``factor`` ("expand the search by 50%"), or grow it by
    ``margin`` metres on every side ("by 50 m on every side"; ``factor`` is then 1; a
    negative margin takes the sides in: "shrink the box by 25 m on each side")."""

    factor: float
    words: str
    margin: float = 0.0


class SideBound(NamedTuple):
    """Move one side of the search region out to a line: ``axis`` "x"/"y", ``side``
    "lower"/"upper", ``value`` metres ("extend the search east as far as x = 320")."""

    axis: str
    side: str
    value: float
    words: str
    by: bool = False
    """``value`` is how far the side moves out ("extend it east by 50"), not the line."""
    inward: bool = False
    """The line may also lie inside the region ("cut the north edge down to y = 40")."""
    outward: bool = True
    """The line may lie outside the region (not for "cut ... down to", "bring ... in to")."""


class Half(NamedTuple):
    """Keep one half or one quarter of the search region: ``sides`` holds one ("north" /
    "south" / "east" / "west") or two ("north", "east": the north-east quarter) sides, each
    halving the region."""

    sides: tuple[str, ...]
    words: str
    fraction: float = 0.5
    """The share kept along each side's axis: 1/2 (a half, a quarter), 1/3 (a third)."""
    metres: float | None = None
    """A strip of this width instead of a share ("the eastern 40 m of the forest")."""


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
class Found:
    """What the finders have read so far: shared by the finders of
    :func:`~uavgent.outer.spans.find_spans`, in their claiming order."""

    tg: TargetTable
    current_region: SearchRegion | None = None
    current_targets: tuple[str, ...] = ()
    regions: list[RegionMention] = field(default_factory=list)
    expand: Expansion | None = None
    side_bound: SideBound | None = None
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
    moved_to: list[TargetMention] = field(default_factory=list)
    group_count: tuple[int, str] | None = None
    reshaped: ShapeMention | None = None
    replaced: ShapeMention | None = None
    dropped_shapes: list[ShapeMention] = field(default_factory=list)
    kept: list[str] = field(default_factory=list)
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
    side_bound: SideBound | None = None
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
    moved_to: tuple[TargetMention, ...] = ()
    """Targets a group is moved to ("move the circle from car 1 to the van")."""
    group_count: tuple[int, str] | None = None
    """ "three groups: ...": the number of groups announced, and its words."""
    reshaped: ShapeMention | None = None
    """ "make the circle a cube": the formation replaced (the groups flying it change)."""
    replaced: ShapeMention | None = None
    """The definite formation after "instead of" ("a line instead of the circle"): the
    group flying it is the one to change (an edit; a fresh order ignores it)."""
    dropped_shapes: tuple[ShapeMention, ...] = ()
    """Formations named as the group to drop ("drop the square", "lose the circle group")."""
    kept: tuple[str, ...] = ()
    """Targets said to stay as they are ("car 2 is fine"): an edit leaves their groups."""
    swap: str | None = None
    same: str | None = None
    respectively: bool = False
    add: str | None = None
    merge: str | None = None
    unclaimed: tuple[int, ...] = ()
    """Token indices no finder read (the accounting stage checks them)."""
    current_targets: tuple[str, ...] = ()
    """The targets the current intent tracks (the finders' context)."""

    def words(self, a: int, b: int) -> str:
        """The command's words of tokens ``a:b`` (empty if ``a >= b``)."""
        if a >= b:
            return ""
        return " ".join(self.prepared[self.tokens[a].start : self.tokens[b - 1].end].split())


def fail(msg: str, words: str, lenient: bool) -> None:
    if not lenient:
        raise IntentError(msg, [words])


def article_start(doc: Doc, k: int) -> int:
    return k - 1 if k > 0 and doc.text(k - 1) in ARTICLES else k

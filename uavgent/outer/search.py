"""Outer layer, stage 6b: the search half of composition (pure functions).

* :func:`composed_region` -- the search region of a command: the explicit or named region it
  gives (explicit coordinates beat a named region), or the current one, with its part kept
  (:func:`half_of`), shift, expansion or margin (:func:`grown`) and one side moved out
  (:func:`moved_side`), checked against the geofence;
* :func:`region_alone` -- a region with nothing else to do is an order to search it;
* :func:`search_target` -- the person the search looks for, as said ("the missing hiker"),
  refused when it is not a person ("the missing dog");
* :func:`shaped_the_found` -- "Got him. Circle him now." during a search tracks the person;
* :func:`refuse_search_pattern_shape` -- "search the forest in a spiral" is refused (a search
  pattern or the formation on detection?).

:func:`uavgent.outer.compose.compose` calls them (decisions 016, 041).
"""

from __future__ import annotations

import itertools
from dataclasses import replace

import numpy as np
import shapely
from pydantic import ValidationError

from uavgent.intent import Intent, IntentError, InterpretContext, SearchRegion, geofence_problem
from uavgent.outer.lexicon import (
    ARTICLES,
    CLAUSE_PUNCT,
    DRONE_WORDS,
    NOT_SEARCH_TARGETS,
    PERSON_NOUNS,
    SEARCH_PEOPLE,
    SEARCH_TARGET_STOP,
    SHAPE_WORDS,
    VEHICLE_NOUNS,
)
from uavgent.outer.spans import Spans, TargetMention
from uavgent.outer.spans.mentions import Expansion, SideBound

__all__ = [
    "composed_region",
    "grown",
    "half_of",
    "moved_side",
    "refuse_search_pattern_shape",
    "region_alone",
    "search_target",
    "shaped_the_found",
]


#: Words that make a shape during a search the one taken on detection ("circle him when
#: found"), not an order to take it now.
_LATER_LINKS = frozenset("when once if after until upon whenever on".split())


_PRONOUNS = frozenset(("him", "her", "them"))


#: Words that say the person is found, or the formation is for now ("got him", "now").
_FOUND_NOW = frozenset("now got found spotted located sighted have there here".split())


def shaped_the_found(sp: Spans, ctx: InterpretContext, cur: Intent) -> Spans | None:
    """During a search, a formation put around the person now ("Got him. Circle him now.",
    "found her, a square around her"): track the person in it (the spans with the pronoun
    as the person's mention); None for anything else."""
    if cur.mode != "search" or len(ctx.target_names) != 1 or not sp.shapes:
        return None
    if sp.regions or sp.track_k or sp.search_k or len(sp.shapes) != 1:
        return None
    words = [t.text for t in sp.tokens]
    if set(words) & _LATER_LINKS or not set(words) & _FOUND_NOW or sp.replaced is not None:
        return None  # "ring him instead of the cube", "a square around her": on detection
    if "?" in words:  # "Got him? circle him.": is he found?
        return None
    if sp.mentions:
        return sp if all(m.names == ctx.target_names for m in sp.mentions) else None
    k = sp.shapes[0].k
    for j in (k + 1, k + 2):  # "circle him", "a circle around her"
        if j < len(words) and words[j] in _PRONOUNS and (j == k + 1 or words[k + 1] == "around"):
            him = TargetMention(j, j + 1, words[j], ctx.target_names)
            return replace(sp, mentions=(him,))
    return None


#: Words that keep the swarm where it is ("hover over the lake", "form a line on the
#: forest"): a region beside them is no search.
_STAY_WORDS = frozenset(
    """hold hover hovering stay remain form forming make keep station park loiter wait sit
    land position""".split()
)


#: Words beside a region that make it no order to search it: a report or a warning ("the
#: lake is off limits", "the forest has been searched"), a place to go ("to the lake",
#: "above the forest").
_NOT_A_SEARCH = frozenset(
    """is are was were has have had been be to towards toward above over back get off
    limits dangerous clear avoid not no never don't stay away unsafe closed""".split()
)


#: Verbs that send the swarm to a place when "to"/"over"/... follows ("go to the lake").
_SEND_VERBS = frozenset("go fly move head send take bring".split())


def region_alone(sp: Spans) -> bool:
    """A region with no verb for it and nothing else to do ("Northings 40 to 120, eastings
    20 to 180 - that's your box, go."): a search of it, the only thing a region is for."""
    if not sp.regions or sp.track_k or sp.mentions or sp.stop is not None:
        return False
    toks = [t.text for t in sp.tokens]  # ("that's your box": "is" after "that" reports not)
    if any(sp.tokens[k].text in NOT_SEARCH_TARGETS - DRONE_WORDS for k in sp.unclaimed):
        return False  # "the forest, missing dog": not the person the swarm looks for
    said = {  # (outside the region's own words: "x 40 to 120")
        w
        for j, w in enumerate(toks)
        if not sp.structural[j] and not (w == "is" and j and toks[j - 1] == "that")
    }
    if said & _STAY_WORDS or said & _NOT_A_SEARCH or sp.tokens[0].text in SHAPE_WORDS:
        return False  # "the lake is off limits", "to the lake", "circle 40 m around (x, y)"
    words = [t.text for t in sp.tokens]
    if any(
        w in _SEND_VERBS and nxt in ("to", "towards", "over", "into", "above")
        for w, nxt in itertools.pairwise(words)
    ):
        return False
    detects = bool(set(words) & {"found", "located", "detected", "spotted", "detection"})
    return detects or all(sp.structural[sh.k] for sh in sp.shapes)


#: Words that tie a formation in a search order to the detection ("a cube when found").
_DETECTION_WORDS = frozenset(
    """found find finds finding detect detected detection spot spotted contact locate located
    around encircle surround them him her person sighted sighting see seen rally""".split()
)


def refuse_search_pattern_shape(sp: Spans) -> None:
    """ "Search the forest in a spiral": a search pattern or the formation around the person?
    A shape written as how to search ("in a spiral", "in a grid pattern") with no word tying
    it to the detection is refused; "in a spiral when found" is the detection formation."""
    if not sp.shapes or any(t.text in _DETECTION_WORDS for t in sp.tokens):
        return
    for sh in sp.shapes:
        before = [sp.tokens[j].text for j in range(max(0, sh.k - 2), sh.k)]
        if before in (["in", "a"], ["in", "an"], ["using", "a"]) or before[-1:] == ["in"]:
            raise IntentError(
                f"{sh.words!r}: the search pattern or the formation around the person when "
                f"found? say 'form a {sh.shape} around them when found' (the search itself "
                "flies parallel strips)",
                [sh.words],
            )


def composed_region(
    sp: Spans, ctx: InterpretContext, base: SearchRegion | None
) -> SearchRegion | None:
    """The search region of the command: its explicit or named region (or ``base``, the
    current one), with the part, shift, expansion and side it says; None when there is none.
    Raises IntentError when a part, shift or edit has no region or leaves the geofence."""
    region = base
    if sp.regions:
        explicit = [r for r in sp.regions if r[3]]
        chosen = explicit or sp.regions  # explicit coordinates beat a named region
        distinct = {r.model_dump_json() for r, _, _, _ in chosen}
        if len(distinct) > 1:
            raise IntentError("more than one search region given", [w for _, w, _, _ in chosen])
        region, words, _, _ = chosen[0]
    else:
        words = ""
    if sp.shift is not None:
        if region is None:
            w = sp.shift[2]
            raise IntentError(f"{w!r}: there is no search region to move", [w])
        v = region.vertices_array() + np.array(sp.shift[:2])
        region = (
            SearchRegion.polygon(v)
            if region.kind != "box"
            else SearchRegion.box(*v.min(axis=0), *v.max(axis=0))
        )
        words = sp.shift[2]
    if sp.half is not None:
        if region is None:
            w = sp.half.words
            raise IntentError(f"{w!r}: half of which search region?", [w])
        words = sp.half.words
        for side in sp.half.sides:  # a quarter: two halvings
            fraction = sp.half.fraction
            if sp.half.metres is not None:  # "the eastern 40 m": that share of its extent
                x0, y0, x1, y1 = region.bounds()
                extent = x1 - x0 if side in ("east", "west") else y1 - y0
                if not 0 < sp.half.metres < extent:
                    raise IntentError(
                        f"{words!r}: the region is {extent:g} m across that way", [words]
                    )
                fraction = sp.half.metres / extent
            region = half_of(region, side, fraction)
            if region is None:
                raise IntentError(f"{words!r}: that part of the region is not one piece", [words])
    if sp.expand is not None:
        if region is None:
            raise IntentError(
                f"{sp.expand[1]!r}: there is no search region to expand", [sp.expand[1]]
            )
        region = grown(region, sp.expand)
        words = sp.expand[1]
    if sp.side_bound is not None:
        region, words = moved_side(region, sp.side_bound), sp.side_bound.words
    if region is not None and region is not base:
        problem = geofence_problem(region, ctx, words)
        if problem is not None:
            raise problem.error()
    return region


def _as_polygon(geom: shapely.Polygon, words: str) -> SearchRegion:
    """The search polygon of a shapely result (a cut or grown region), its near-repeated
    vertices merged (1 mm); an IntentError naming ``words`` when it is no simple polygon."""
    geom = shapely.remove_repeated_points(geom, 1e-3).simplify(1e-6)
    try:
        return SearchRegion.polygon(np.asarray(geom.exterior.coords)[:-1])
    except (ValueError, ValidationError):
        msg = f"{words!r}: the region this leaves is not one simple area"
        raise IntentError(msg, [words]) from None


def grown(region: SearchRegion, e: Expansion) -> SearchRegion:
    """``region`` scaled by ``e.factor``, or with ``e.margin`` metres added on every side
    (a box stays a box; a polygon's sides move out in parallel, mitred corners).

    >>> grown(SearchRegion.box(0, 0, 200, 150), Expansion(1.0, "by 50 m", 50.0)).bounds()
    (-50.0, -50.0, 250.0, 200.0)
    """
    if not e.margin:
        return region.expanded(e.factor)
    x0, y0, x1, y1 = region.bounds()
    if e.margin < 0 and -2 * e.margin >= min(x1 - x0, y1 - y0):
        raise IntentError(f"{e.words!r}: that leaves no region to search", [e.words])
    if region.kind == "box":
        d = e.margin
        return SearchRegion.box(x0 - d, y0 - d, x1 + d, y1 + d)
    out = shapely.buffer(region.geometry(), e.margin, join_style="mitre")
    return _as_polygon(out, e.words)


def moved_side(region: SearchRegion | None, b: SideBound) -> SearchRegion:
    """The search box with one side moved out to ``b.value`` ("extend the search east as far
    as x = 320"); refused when there is no region, it is not a box, or the line is not
    outside it (that would shrink it)."""
    if region is None:
        raise IntentError(f"{b.words!r}: there is no search region to extend", [b.words])
    if region.kind != "box":
        raise IntentError(f"{b.words!r}: only a box region can be extended to a line", [b.words])
    x0, y0, x1, y1 = region.bounds()
    lo, hi = (x0, x1) if b.axis == "x" else (y0, y1)
    if b.by:  # "extend it east by 50": the line that far out
        b = b._replace(value=hi + b.value if b.side == "upper" else lo - b.value, by=False)
    if b.inward and lo < b.value < hi:  # "cut the north edge down to y = 40"
        lo, hi = (lo, b.value) if b.side == "upper" else (b.value, hi)
        if b.axis == "x":
            return SearchRegion.box(lo, y0, hi, y1)
        return SearchRegion.box(x0, lo, x1, hi)
    if not b.outward:  # "cut the north edge down to y = 200": it cannot grow
        raise IntentError(
            f"{b.words!r}: {b.axis} = {b.value:g} is outside the region ({lo:g} to {hi:g}); "
            "cutting cannot grow it",
            [b.words],
        )
    if b.inward and not (b.value > hi if b.side == "upper" else b.value < lo):
        raise IntentError(
            f"{b.words!r}: {b.axis} = {b.value:g} leaves no region (from {lo:g} to {hi:g})",
            [b.words],
        )
    if (b.side == "upper" and b.value <= hi) or (b.side == "lower" and b.value >= lo):
        edge = hi if b.side == "upper" else lo
        raise IntentError(
            f"{b.words!r}: {b.axis} = {b.value:g} is inside the region (its edge is at "
            f"{edge:g}); extending cannot shrink it",
            [b.words],
        )
    lo, hi = (lo, b.value) if b.side == "upper" else (b.value, hi)
    if b.axis == "x":
        return SearchRegion.box(lo, y0, hi, y1)
    return SearchRegion.box(x0, lo, x1, hi)


def half_of(region: SearchRegion, side: str, fraction: float = 0.5) -> SearchRegion | None:
    """The ``side`` ("north" / "south" / "east" / "west") part of ``region``'s bounding box
    (``fraction`` of its extent: 1/2 a half, 1/3 a third), intersected with the region (a box
    stays a box); None when that is not one piece (a concave region cut in two).

    >>> half_of(SearchRegion.box(0, 0, 200, 150), "north").bounds()
    (0.0, 75.0, 200.0, 150.0)
    >>> half_of(SearchRegion.box(0, 0, 200, 150), "south", 1 / 3).bounds()
    (0.0, 0.0, 200.0, 50.0)
    """
    x0, y0, x1, y1 = region.bounds()
    dx, dy = (x1 - x0) * fraction, (y1 - y0) * fraction
    keep = {
        "north": (x0, y1 - dy, x1, y1),
        "south": (x0, y0, x1, y0 + dy),
        "east": (x1 - dx, y0, x1, y1),
        "west": (x0, y0, x0 + dx, y1),
    }[side]
    if region.kind == "box":
        return SearchRegion.box(*keep)
    part = shapely.intersection(region.geometry(), shapely.box(*keep))
    if not isinstance(part, shapely.Polygon) or part.is_empty:
        return None
    return _as_polygon(part, side)


#: Words after the head noun of a search's description ("the person walking a dog").
_DESCRIPTION_TAIL = frozenset("of with walking carrying wearing in who that near on".split())


def _refuse_not_a_person(words: list[str], ctx: InterpretContext) -> None:
    """ "search the forest for the missing dog", "... for the hiker's backpack": the detector
    finds the person, not that (the head noun decides: "the dog walker", "the person walking
    a dog", "the pilot of the plane" are people)."""
    cut = next((j for j, w in enumerate(words) if w in _DESCRIPTION_TAIL and j), len(words))
    head = words[cut - 1]
    nouns = {n for lab in ctx.target_labels.values() for n in lab.split()}
    people_only = not nouns & VEHICLE_NOUNS  # ("the missing boat" where the target is a person)
    things = NOT_SEARCH_TARGETS | (VEHICLE_NOUNS | {"boat"} if people_only else frozenset())
    if head in things and head not in PERSON_NOUNS | SEARCH_PEOPLE:
        said = " ".join(words)
        raise IntentError(
            f"{said!r}: the swarm searches for the missing person, not a {head}", [said]
        )


def search_target(sp: Spans, ctx: InterpretContext) -> str | None:
    if not sp.search_k:
        return None
    s = min(sp.search_k)
    toks = sp.tokens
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
                    or sp.structural[j]
                ):
                    break
                out.append(t)
                j += 1
            if out:
                _refuse_not_a_person(out, ctx)
                return " ".join(out)
            if w == "for":
                break
    names = [n for m in sp.mentions for n in m.names]
    if len(set(names)) == 1:
        return ctx.target_labels.get(names[0], names[0])
    return None

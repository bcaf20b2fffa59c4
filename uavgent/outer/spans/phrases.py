"""Stage 3 finders for phrases: radio procedure, search regions (the region grammar of
:mod:`uavgent.outer.regions`) and their edits, detection clauses, stop/resume phrases, mode
verbs, formation words (plurals and replacements) and the remaining edit/even-split words.
"""

from __future__ import annotations

import itertools
import math
import re

from rapidfuzz.distance import OSA

from uavgent.formations import FORMATIONS
from uavgent.intent import IntentError, InterpretContext
from uavgent.outer.lexicon import (
    CLAUSE_PUNCT,
    COVERAGE_PATTERNS,
    EDGE_IN_ONLY,
    EDGE_IN_VERBS,
    EDIT_WORDS,
    ENUM_MARKERS,
    EVEN_SPLIT_WORDS,
    GROUP_NOUNS,
    GROUP_PLURALS,
    HALF_SIDES,
    KNOWN_WORDS,
    MEANINGFUL_WORDS,
    OPPOSITE_SIDE,
    OTHER_SEARCH_PATTERNS,
    QUARTER_ABBREVIATIONS,
    REGION_SYNONYMS,
    RX_CALL_SIGN_ANY,
    RX_CALL_SIGN_NAMED,
    RX_CALL_SIGN_PREFIX,
    RX_COURTESY,
    RX_DETECT,
    RX_EDGE_TO,
    RX_EVEN_PHRASE,
    RX_EXPAND,
    RX_EXTEND_BY,
    RX_EXTEND_BY_AFTER,
    RX_EXTEND_TO,
    RX_HALF,
    RX_INDIVIDUALLY,
    RX_LESS_PART,
    RX_LOOKFOR,
    RX_MARGIN,
    RX_MARGIN_IN,
    RX_MARGIN_OUT,
    RX_MARGIN_PLUS,
    RX_MARGIN_SIDES,
    RX_NO_ORDER,
    RX_QUARTER,
    RX_RADIO_END,
    RX_REGION_PART,
    RX_REPLACED_SHAPE,
    RX_RESUME,
    RX_SEARCH_NOUN,
    RX_SHIFT,
    RX_SIDE_STRIP,
    RX_STOP,
    RX_TRACK_PHRASE,
    RX_UNKNOWN_REGION,
    SEARCH_VERBS,
    SHAPE_VERBS,
    SHAPE_WORDS,
    SMALL,
    TARGET_NOUNS,
    TENS,
    TRACK_VERBS,
    TYPO_TARGETS,
    UNSUPPORTED_SHAPES,
)
from uavgent.outer.regions import find_regions
from uavgent.outer.spans.mentions import (
    Expansion,
    Found,
    Half,
    Phrase,
    RegionMention,
    ShapeMention,
    Shift,
    SideBound,
    article_start,
)
from uavgent.outer.spans.quantities import unit_metres
from uavgent.outer.tokens import Doc, as_int, singular

#: Words of a number said in words ("one-zero-zero", "two hundred", "niner").
_NUMBER_WORDS = frozenset(
    {*SMALL, *TENS, "zero", "oh", "niner", "fife", "tree", "hundred", "thousand", "point"}
)


def _spoken_digits(doc: Doc, text: str) -> str:
    """``text`` with numbers said in words written in digits for the region grammar ("x
    one-zero-zero to two-zero-zero" -> "x 100 to 200"), offsets kept (padded with spaces).

    Only where the command holds coordinates (an axis letter or a bracket) and never "one"
    before a word ("one box", "one group": a determiner)."""
    if not any(t.text in ("x", "y", "(", "easting", "northing") for t in doc.toks):
        return text
    for k, t in enumerate(doc.toks):
        if (
            t.num is None
            or not t.src
            or not all(w in _NUMBER_WORDS for w in re.split(r"[- ]", t.src))
        ):
            continue  # digits, a unit or a hedge ("about 0cm") stay for the grammar
        nxt = doc.text(k + 1)
        if t.src == "one" and nxt is not None and nxt.isalpha() and nxt not in ("to", "and"):
            continue
        digits = t.text
        if len(digits) > t.end - t.start:
            continue
        text = text[: t.start] + digits.ljust(t.end - t.start) + text[t.end :]
    return text


#: Words before a named region that point outside it ("north of the forest", "beyond the
#: lake"): a place next to a region, not the region.
_RX_OUTSIDE = re.compile(
    r"(?:(?:north|south|east|west|north - east|north - west|south - east|south - west)(?:ward)?"
    r" of|outside(?: of)?|beyond|past|around|round|by|behind|next to|near|alongside|across)"
    r"(?: the)?$"
)
#: Nouns for a part of a named region whose extent is not given ("the lake shore").
_PART_NOUNS = frozenset(
    """shore shores shoreline edge edges bank banks side sides border borders perimeter
    boundary outskirts rim margin coast coastline fringe fringes periphery""".split()
)


def _refuse_relative_places(doc: Doc, f: Found) -> None:
    """Places that are not a region of their own: "the lake shore" (a part of a region of
    unknown size) and "the strip between the forest and the lake" (the land between two
    regions): refused with the words, never the named region itself."""

    def end_of(r: RegionMention) -> int:  # the first token after the mention
        return next((j for j in range(r.k, len(doc)) if not doc.claimed[j]), len(doc))

    outside = []
    for r in f.regions:
        before = " ".join(doc.toks[j].text for j in range(max(0, r.k - 3), r.k))
        m = _RX_OUTSIDE.search(before)
        if not r.explicit and m is not None:  # "north of the forest", "outside the lake"
            outside.append((r, r.k - len(m.group(0).split())))
    if outside and len(outside) == len(f.regions):  # the only place named is next to one
        r, a = outside[0]
        words = doc.words(a, end_of(r))
        raise IntentError(
            f"{words!r}: an area next to a region has no exact extent; give its coordinates",
            [words],
        )
    for r, a in outside:  # "a walker was seen near the lake ... search the lake": a report
        doc.claim(a, r.k)
        f.regions.remove(r)
    for r in f.regions:
        k = end_of(r)
        if not r.explicit and k < len(doc) and doc.toks[k].text in _PART_NOUNS:
            words = doc.words(r.k, k + 1)
            raise IntentError(
                f"{words!r}: how large is that part of the region? give its coordinates",
                [words],
            )
    named = [r for r in f.regions if not r.explicit]
    for r1, r2 in itertools.pairwise(named):
        b = next((j for j in (r1.k - 1, r1.k - 2) if j >= 0 and doc.text(j) == "between"), None)
        if b is not None:
            words = doc.words(b, end_of(r2))
            raise IntentError(
                f"{words!r}: the area between two regions has no exact extent; give its "
                "coordinates",
                [words],
            )


#: Words before a region that the command replaces ("rather than the forest").
_REPLACED_BEFORE = (
    ("rather", "than"),
    ("instead", "of"),
    ("forget", "about"),
    ("forget",),
    ("not",),
)


def _drop_replaced_regions(doc: Doc, f: Found) -> None:
    """ "the lake rather than the forest", "forget the lake, search the forest": the region
    named after the replacing words is not searched; kept only when another region is."""
    keep: list[RegionMention] = []
    dropped: list[tuple[RegionMention, int]] = []
    for r in f.regions:
        a = r.k
        hit = next(
            (
                len(w)
                for w in _REPLACED_BEFORE
                if a >= len(w) and tuple(doc.text(a - len(w) + i) for i in range(len(w))) == w
            ),
            0,
        )
        if hit:
            dropped.append((r, a - hit))
        else:
            keep.append(r)
    if dropped and keep:
        for r, a in dropped:
            doc.claim(a, r.k)
        f.regions = keep


def find_courtesy(doc: Doc, ctx: InterpretContext, f: Found) -> None:
    """Courtesy formulas are placed first: they change nothing (:data:`RX_COURTESY`)."""
    for _, a, b in doc.find(RX_COURTESY):
        doc.claim(a, b)


#: Nouns after "search" in a call sign ("search team", "search lead").
_TEAM_WORDS = frozenset("team teams party lead unit units control base".split())


def find_radio(doc: Doc, ctx: InterpretContext, f: Found) -> None:
    """Call signs and radio words carry no order: "Rescue Two: ...", "Hawk One, ...",
    "... over." are claimed (a prefix that names a verb, shape, target, parameter or
    edit is kept)."""
    blocked = TRACK_VERBS | SEARCH_VERBS | set(SHAPE_WORDS) | MEANINGFUL_WORDS
    blocked |= TARGET_NOUNS | set(ctx.regions) | EDIT_WORDS
    blocked |= {"leave", "drop", "forget", "remove", "release", "keep", "hold", "stop"}
    blocked |= GROUP_NOUNS | GROUP_PLURALS
    blocked |= {"order", "shape", "shapes", "formation", "formations", "respectively", "each"}

    def claim_if_no_order(ks: list[int]) -> None:
        words = {
            doc.toks[k].text
            for k in ks
            if not (doc.toks[k].text == "search" and doc.token(k + 1) in _TEAM_WORDS)
            and not (doc.toks[k].text in _TEAM_WORDS and doc.token(k - 1) == "search")
        }  # "base to search team,": a name
        words |= {singular(w) for w in words if w.isalpha()}
        if ks and len(ks) <= 10 and not words & blocked:
            doc.claim(ks[0], ks[-1] + 1)

    m = RX_CALL_SIGN_PREFIX.match(doc.s)
    if m:
        ks = [k for k, t in enumerate(doc.toks) if t.end <= m.end()]
        named = {doc.toks[k].text for k in ks if doc.toks[k].text.isalpha()}
        labels = {w for lab in ctx.target_labels.values() for w in lab.lower().split()}
        words = [doc.toks[k].text for k in ks if doc.toks[k].text not in CLAUSE_PUNCT]
        j = ks[-1] + 1 if ks else 0  # "Blue: square." (not "Red Two:", not "Red: follow ...")
        j += doc.token(j) in ("a", "an", "the")
        shaped_next = doc.token(j) in SHAPE_WORDS or doc.token(j) in ("v", "x")
        names = labels | {w for n in ctx.target_names for w in n.replace("_", " ").split()}
        later: list[str] = []  # the rest of its sentence ("Red: circle the van": a call sign)
        for t in doc.toks[j:]:
            if t.text in (".", ";", "!", "?"):
                break
            later.append(t.text)
        # (not a colour of its own pair: "red: triangle, blue: spiral, white: cross")
        said = [w for j, w in enumerate(later) if later[j + 1 : j + 2] != [":"]]
        targets_after = bool(set(said) & (names | TARGET_NOUNS))
        lone_label = len(words) == 1 and named <= labels and shaped_next and not targets_after
        if named - {"and", "or", "the", "a", "an", "with", "to"} and not lone_label:
            claim_if_no_order(ks)
    for rx in (RX_CALL_SIGN_NAMED, RX_CALL_SIGN_ANY):
        for _m, a, b in doc.find(rx):
            claim_if_no_order(list(range(a, b)))
    for rx in (RX_RADIO_END, RX_NO_ORDER):
        for m_, a, b in doc.find(rx):
            if rx is RX_RADIO_END and _target_then_out(doc, ctx, m_.group(), a):
                continue  # "the van, out": dropped, or a sign-off? (not claimed: refused)
            doc.claim(a, b)


def _target_then_out(doc: Doc, ctx: InterpretContext, said: str, a: int) -> bool:
    """A radio "out" right after a comma and a target's name ("the red car, the van, out"):
    it may drop the targets as well as end the message."""
    if not said.startswith(",") or said.rstrip(" .").split()[-1] != "out":
        return False
    before = doc.token(a - 1)
    labels = {w for lab in ctx.target_labels.values() for w in lab.lower().split()}
    return before in TARGET_NOUNS or before in labels or before.isdigit()


def find_region_spans(doc: Doc, ctx: InterpretContext, f: Found) -> None:
    """Search regions from the region stage (:func:`uavgent.outer.regions.find_regions`:
    named regions, boxes, extents, centre and size, circles, polygons; an IntentError
    for one that cannot be read exactly); then region expansion words."""
    named = dict(ctx.regions)
    for key, words in REGION_SYNONYMS.items():
        if key in named:
            for w in words:
                named.setdefault(w, named[key])
    text = doc.s
    for m, a, b in [*doc.find(RX_EXTEND_TO), *doc.find(RX_EDGE_TO)]:  # read before the
        # grammar sees "x = 320"
        side = "upper" if m.group("dir") in ("east", "north") else "lower"
        axis = "x" if m.group("dir") in ("east", "west") else "y"
        words = doc.words(a, b)
        if m.group("ax") not in (axis, None if m.re is RX_EDGE_TO else axis):
            raise IntentError(
                f"{words!r}: {m.group('dir')} is along {axis}, not {m.group('ax')}", [words]
            )
        value = float(m.group("v")) * (unit_metres(m) if m.group("u") else 1.0)
        edge = m.re is RX_EDGE_TO
        mod = m.group("mod") if edge else None
        inward = edge and m.group("verb") in EDGE_IN_VERBS and mod not in ("out", "up", "down")
        only_in = edge and bool({m.group("verb"), mod} & EDGE_IN_ONLY)
        f.side_bound = SideBound(axis, side, value, words, inward=inward or only_in)
        f.side_bound = f.side_bound._replace(outward=not only_in)
        doc.claim(a, b)
        s0, s1 = doc.toks[a].start, doc.toks[b - 1].end
        text = text[:s0] + " " * (s1 - s0) + text[s1:]
    text = _spoken_digits(doc, text)
    for sp in find_regions(text, named, ctx.geofence, f.current_region):
        # (a number said in words may end past the span: its digits are shorter)
        ks = [
            k
            for k, t in enumerate(doc.toks)
            if sp.start <= t.start and (t.start < sp.end or t.end <= sp.end)
        ]
        if not ks or not doc.free(ks[0], ks[-1] + 1):
            continue
        a, b = ks[0], ks[-1] + 1
        j = a - 1  # "the triangle (0, 0), ...", "a box 300 ft by 200 ft": the region's noun
        if sp.explicit and j >= 0 and doc.toks[j].text in SHAPE_WORDS and doc.free(j, a):
            a = j
        f.regions.append(RegionMention(sp.region, doc.words(a, b), a, sp.explicit))
        doc.claim(a, b)
    _drop_replaced_regions(doc, f)
    _refuse_relative_places(doc, f)
    for k in range(len(doc) - 2):  # "inside the four points (210, 0), ...": their count
        t = doc.toks[k]  # (and "the four-sided area (10, 0), ...")
        sided = k + 2 < len(doc) and doc.words(k + 1, k + 3).replace(" ", "") == "-sided"
        if doc.claimed[k] or t.num is None:
            continue
        if not (sided or doc.toks[k + 1].text in ("points", "corners")):
            continue
        end = k + 3 if sided else k + 2
        after = [r for r in f.regions if r.k in (end - 1, end, end + 1)]
        n = len(after[0].region.vertices_array()) if after else None
        if n is not None and as_int(t.num) == n:
            doc.claim(article_start(doc, k), end)
    for m, a, b in doc.find(RX_QUARTER):
        words = doc.words(a, b)
        less = [a0 for _m, a0, b0 in doc.find(RX_LESS_PART) if b0 == a]
        if less:  # "skip the NE quarter": the rest is no box
            words = doc.words(less[0], b)
            raise IntentError(
                f"{words!r}: the region less a quarter is not a box; give the part to search "
                "('the western half', or its coordinates)",
                [words],
            )
        if f.half is not None:
            raise IntentError(f"two parts of the region: {f.half.words!r}, {words!r}", [words])
        if m.group("abbr"):
            sides = QUARTER_ABBREVIATIONS[m.group("abbr")]
        else:
            sides = (HALF_SIDES[m.group("ns")], HALF_SIDES[m.group("ew")])
        f.half = Half(sides, words)
        doc.claim(a, b)
    for m, a, b in doc.find(RX_HALF):
        words = doc.words(a, b)
        if f.half is not None and _reported_done(doc, b):
            doc.claim(a, b)  # "... The northern half has been done by the dog team."
            continue
        if f.half is not None:
            raise IntentError(f"two halves of the region: {f.half.words!r}, {words!r}", [words])
        fraction = _PART_FRACTIONS.get(m.group("part"), 0.5)
        if m.group("part") in ("quarter", "quadrant") and not m.group("dir").startswith(
            ("north", "south", "east", "west")
        ):  # "the upper quarter": a strip, or the upper-left/right quarter?
            raise IntentError(f"{words!r}: which quarter? say 'the northern quarter'", [words])
        side = HALF_SIDES[m.group("dir")]
        less = [(a0, b0) for _m, a0, b0 in doc.find(RX_LESS_PART) if b0 == a]
        if less:  # "cut off the eastern half": the western half
            a = less[0][0]
            words = doc.words(a, b)
            side, fraction = OPPOSITE_SIDE[side], 1.0 - fraction
        f.half = Half((side,), words, fraction)
        doc.claim(a, b)
    for m, a, b in doc.find(RX_SIDE_STRIP):  # "the eastern 40 m of the forest"
        words = doc.words(a, b)
        if f.half is not None:
            raise IntentError(f"two parts of the region: {f.half.words!r}, {words!r}", [words])
        width = float(m.group("v")) * unit_metres(m)
        f.half = Half((HALF_SIDES[m.group("dir")],), words, metres=width)
        doc.claim(a, b)
    for _, a, b in doc.find(RX_REGION_PART):
        words = doc.words(a, b)
        raise IntentError(
            f"{words!r}: how large is that part of the region? give its coordinates "
            "(or say 'the northern half', 'the north-east quarter')",
            [words],
        )
    for m, a, b in doc.find(RX_SHIFT):
        d = float(m.group("v")) * unit_metres(m)
        dx, dy = {"east": (d, 0), "west": (-d, 0), "north": (0, d), "south": (0, -d)}[
            m.group("dir")
        ]
        f.shift = Shift(dx, dy, doc.words(a, b))
        doc.claim(a, b)
    for rx in (RX_EXTEND_BY, RX_EXTEND_BY_AFTER):  # "extend it east by 50"
        for m, a, b in doc.find(rx):
            d = m.group("dir")
            by = float(m.group("v")) * unit_metres(m)
            if not (math.isfinite(by) and by > 0.0):
                w = doc.words(a, b)
                raise IntentError(f"{w!r}: the side must move out by a positive length", [w])
            side = "upper" if d in ("east", "north") else "lower"
            axis = "x" if d in ("east", "west") else "y"
            f.side_bound = SideBound(axis, side, by, doc.words(a, b), by=True)
            doc.claim(a, b)
    margins = [*doc.find(RX_MARGIN_SIDES), *doc.find(RX_MARGIN), *doc.find(RX_MARGIN_OUT)]
    margins += [*doc.find(RX_MARGIN_PLUS)]
    for rx, sign in ((None, 1.0), (RX_MARGIN_IN, -1.0)):
        for m, a, b in margins if rx is None else doc.find(rx):
            margin = float(m.group("v")) * unit_metres(m)
            if not (math.isfinite(margin) and margin > 0.0):
                w = doc.words(a, b)
                raise IntentError(f"{w!r}: the margin must be a positive length", [w])
            f.expand = Expansion(1.0, doc.words(a, b), sign * margin)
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


def find_detection_and_nouns(doc: Doc, ctx: InterpretContext, f: Found) -> None:
    for rx in (RX_SEARCH_NOUN, RX_DETECT):
        for _m, a, b in doc.find(rx):
            doc.claim(a, b)
            if rx is RX_SEARCH_NOUN:
                f.search_noun = True


#: Verbs that call off a search of a named region ("scrap the lake search").
_CALL_OFF = frozenset("scrap cancel abandon end abort drop forget kill stop halt".split())


def _called_off_search(doc: Doc, f: Found) -> None:
    """ "Scrap the lake search", "cancel the forest sweep": a stop phrase (its region is the
    one called off, not a new search)."""
    for r in list(f.regions):
        a = r.k - 1 if doc.text(r.k - 1) == "the" else r.k
        end = r.k + len(r.words.split())
        while end < len(doc) and doc.claimed[end] and doc.text(end) not in CLAUSE_PUNCT:
            end += 1
        verb = doc.text(a - 1)
        if verb in _CALL_OFF and doc.text(end) in ("search", "sweep", "scan", "hunt"):
            f.stop = f.stop or Phrase(a - 1, end + 1, "search")
            doc.claim(a - 1, end + 1)
            f.regions.remove(r)


def find_stop_resume(doc: Doc, ctx: InterpretContext, f: Found) -> None:
    _called_off_search(doc, f)
    for m, a, b in doc.find(RX_INDIVIDUALLY):  # "don't follow them as one block": no stop
        if m.group(0).split()[0] in ("don't", "dont", "do", "no", "not"):
            f.individually = True
            doc.claim(a, b)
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


def find_mode_verbs(doc: Doc, ctx: InterpretContext, f: Found) -> None:
    for _m, a, b in doc.find(RX_LOOKFOR):
        f.search_k.append(a)
        doc.claim(a, b)
    for _m, a, b in doc.find(RX_TRACK_PHRASE):  # "stay on the red car"
        if any(m.a == b or m.a == b + 1 for m in f.mentions) or b < len(doc):
            f.track_k.append(a)
            doc.claim(a, b)
    starts = {r.k for r in f.regions}
    if f.half is not None:  # "just do the northern half of the lake": its first word
        starts |= {
            k
            for k, t in enumerate(doc.toks)
            if doc.claimed[k] and k > 0 and t.text in ("the", "only")
        }
    for k, t in enumerate(doc.toks):  # "look within 25 m of (300, 40) for ...": a search
        if t.text in ("look", "looking", "do") and not doc.claimed[k] and k + 1 in starts:
            f.search_k.append(k)
            doc.claim(k, k + 1)
    for k, t in enumerate(doc.toks):
        if doc.claimed[k]:
            continue
        if t.text in SEARCH_VERBS:
            f.search_k.append(k)
        elif t.text in TRACK_VERBS:
            f.track_k.append(k)
    for m, _a, _b in doc.find(RX_UNKNOWN_REGION):
        f.unknown_region = m.group("w")


def find_shapes(doc: Doc, ctx: InterpretContext, f: Found) -> None:
    n = len(doc)
    for k in range(n):
        w = doc.text(k)
        if w is None or not w.isalpha():
            continue
        prev = doc.toks[k - 1].text if k > 0 else ""
        nxt = doc.toks[k + 1].text if k + 1 < n else ""
        shape_ctx_prev = prev in (
            "a",
            "an",
            "in",
            "into",
            "the",
            "own",
            "with",
            "formation",
            "same",
            "separate",
            "=",
        )
        shape_ctx_prev |= k > 0 and doc.toks[k - 1].src == "one"  # "in one v"
        shape_ctx_next = nxt in ("formation", "shape", "shaped", "-", "sign", "pattern")
        if w == "figure" and nxt in ("8", "eight"):
            _unsupported("figure eight")
        pattern = _search_pattern(doc, k)
        if pattern is not None:  # "a grid search": how to search, not a formation
            if w not in COVERAGE_PATTERNS:
                raise IntentError(
                    f"{pattern!r}: the swarm searches in parallel strips (a grid or "
                    "lawnmower search); other search patterns are not supported",
                    [pattern],
                )
            doc.claim(k, k + 2 if nxt == "-" else k + 1)
            continue
        if w in ("v", "x", "plus"):
            after_group = k > 0 and doc.claimed[k - 1] and (nxt in CLAUSE_PUNCT or k + 1 == n)
            # in a list of formations ("V, cross, grid"), or "V on car 3" opening the order
            listed = _listed_with_shapes(doc, k)
            opens = w == "v" and k == 0 and nxt in ("on", "for", "around", "over")
            # a bare "v" is the V formation unless it stands between two targets ("car 1 v
            # car 2"); "x" and "plus" also name axes and sums, so they need a shape context
            lone_v = w == "v" and not (
                k > 0 and doc.claimed[k - 1] and k + 1 < n and doc.claimed[k + 1]
            )
            if (
                lone_v
                or shape_ctx_prev
                or shape_ctx_next
                or listed
                or opens
                or (after_group and _names_group(f, k))
            ):
                _add_shape(doc, f, k, "v" if w == "v" else "cross", w)
                if prev == "=" and k > 1 and doc.claimed[k - 2]:
                    doc.claim(k - 1, k)
            continue
        if w == "single" and nxt == "file":
            _add_shape(doc, f, k, "line", "single file")
            continue
        if w == "line" and nxt == "of" and k + 2 < n and doc.toks[k + 2].text == "sight":
            continue
        if w in ("line", "lines") and prev in _LINE_COMPOUNDS:
            doc.claim(k - 1, k + 1)  # "under some power lines": a thing, not a formation
            continue
        boxed_in = k + 2 < n and doc.toks[k + 2].text == "in"
        if w == "box" and nxt in ("it", "them", "him", "her") and boxed_in:
            doc.claim(k, k + 3)  # "box it in with a square": surround, not a cube
            continue
        searching = f.regions or f.search_k or f.current_region is not None
        if w == "box" and searching and not _formation_slot(doc, k):
            doc.claim(k, k + 1)  # "search that box": the region, not a cube on detection
            continue
        if w in _REGION_SHAPE_WORDS and f.regions and _names_the_region(doc, k):
            doc.claim(k, k + 1)  # "search a square of 50 by 50 centred at ...": the region
            continue
        if w in ("box", "boxes") and not searching and nxt not in ("formation", "shape"):
            verb = prev not in ("a", "an", "the", "in", "into", "one")
            other_shape = any(x.text in SHAPE_WORDS and x.text != w for x in doc.toks)
            in_after = any(doc.toks[j].text == "in" for j in range(k + 1, min(n, k + 5)))
            if verb and in_after and other_shape:
                doc.claim(k, k + 1)  # "box the convoy in, cube": surround (shape said apart)
                continue
            raise IntentError(  # "a ring, a box and a plus sign": a square or a cube?
                f"{w!r}: a square or a cube? name the formation", [w]
            )
        if w in SHAPE_WORDS:
            _add_shape(doc, f, k, SHAPE_WORDS[w], w)
            if prev == "=" and k > 1 and doc.claimed[k - 2]:
                doc.claim(k - 1, k)  # "car1=line": the target's formation
            continue
        region_word = nxt in ("with", "of", "(", ":", "from", "between", "whose", "defined")
        region_word = region_word or nxt in ("search", "area", "region", "zone")
        if w in _REGION_SHAPE_NOUNS and f.regions and (region_word or _names_the_region(doc, k)):
            _refuse_vertex_count(w, f)
            doc.claim(k, k + 1)  # "search the polygon with corners ...": the region's word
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
    _unknown_shape(doc, f)


#: Words before "line(s)" that make a thing of it ("power lines", "the tree line").
_LINE_COMPOUNDS = frozenset(
    "power phone telephone electric electricity overhead tree finish fence police shore "
    "coast center centre dotted yellow white ridge tree property fire front start water bus rail"
    " railway pipe pipeline".split()
)
#: Everyday nouns after "in a" that are not formations ("in a hurry", "in a moment").
_NOT_SHAPES = frozenset(
    "hurry moment minute second while bit sec jiffy rush flash row instant way".split()
)


def _unknown_shape(doc: Doc, f: Found) -> None:
    """Refuse a formation slot holding an unknown word ("track car 2 in a squircle") when
    the command names no formation: never the default formation in its place."""
    if f.shapes:
        return
    for k in range(1, len(doc)):
        w = doc.text(k)
        nxt = doc.token(k + 1)
        named = nxt in ("formation", "shape", "pattern")  # "in trail formation"
        slot = (
            k >= 2
            and doc.toks[k - 1].text in ("a", "an")
            and doc.toks[k - 2].text
            in (
                "in",
                "as",
                "into",
                "form",
                "make",
                "fly",
            )
        )
        if (
            w is None
            or not w.isalpha()
            or (w in KNOWN_WORDS and not (len(w) < 4 and slot))
            or w in _NOT_SHAPES
            or not (slot or (named and doc.toks[k - 1].text in ("in", "a", "an")))
        ):
            continue
        if nxt is None or nxt in CLAUSE_PUNCT or named:
            raise IntentError(
                f"unknown formation {w!r}; known formations: {', '.join(FORMATIONS)}", [w]
            )


def _listed_with_shapes(doc: Doc, k: int) -> bool:
    """Token ``k`` is an item of a comma/and list whose neighbour item is a formation word
    ("V, cross, grid", "a cross and V")."""
    for step in (-1, 1):
        j = k + step
        if doc.token(j) not in (",", "and", "or"):
            continue
        j += step
        while doc.token(j) in ("a", "an", "and", ","):
            j += step
        if doc.token(j) in SHAPE_WORDS:
            return True
    return False


#: Shape words that can name a search region ("search a square centred at ...").
_REGION_SHAPE_WORDS = frozenset({"square", "triangle", "circle", "rectangle"})


def _names_the_region(doc: Doc, k: int) -> bool:
    """Token ``k`` is the object of a search verb ("search a square ...", "scan the
    triangle: (0,0), ...")."""
    j = k - 1 if doc.text(k - 1) in ("a", "an", "the", "this", "that") else k
    return j > 0 and doc.toks[j - 1].text in SEARCH_VERBS


def _formation_slot(doc: Doc, k: int) -> bool:
    """Token ``k`` is where a formation is named: after "form/make/into/in (a)" or before
    "formation/shape" ("form a box around them", "a box formation")."""
    j = k - 1 if doc.text(k - 1) in ("a", "an") else k
    before = doc.text(j - 1) if j > 0 else None
    return before in ("form", "forms", "make", "into", "in", "as") or doc.text(k + 1) in (
        "formation",
        "shape",
    )


def _search_pattern(doc: Doc, k: int) -> str | None:
    """ "grid search", "spiral-search", "sector sweep": the words of a search pattern named
    at token ``k``, or None."""
    w = doc.text(k)
    if w not in COVERAGE_PATTERNS and w not in OTHER_SEARCH_PATTERNS:
        return None
    j = k + 2 if doc.text(k + 1) == "-" else k + 1
    if doc.text(j) not in ("search", "searching", "sweep", "sweeping"):
        return None
    return doc.words(k, j + 1)


def _names_group(f: Found, k: int) -> bool:
    """A group or target reference ends right before token ``k`` ("group 3 v")."""
    return any(x.b == k for x in (*f.group_refs, *f.mentions))


#: Verbs that drop the group named by its formation ("drop the square").
_DROP_SHAPE_VERBS = frozenset({"drop", "lose", "remove", "release", "forget", "cancel"})


#: Words that report a part of a region as done ("has been done", "already checked").
_DONE_WORDS = frozenset("done searched checked covered cleared swept finished already".split())


def _reported_done(doc: Doc, b: int) -> bool:
    """The words after token ``b`` up to the end of its sentence report it done."""
    words: set[str] = set()
    for t in doc.toks[b:]:
        if t.text in (".", "!", "?", ";"):
            break
        words.add(t.text)
    return bool(words & _DONE_WORDS) and bool(words & {"has", "have", "was", "were", "been"})


def find_dropped_shapes(doc: Doc, ctx: InterpretContext, f: Found) -> None:
    """ "drop the square", "now lose the circle group": the group flying that formation is
    dropped (the shape names a group, it is not a new formation)."""
    for sh in list(f.shapes):
        k = sh.k
        if k >= 2 and doc.toks[k - 1].text == "the" and doc.toks[k - 2].text in _DROP_SHAPE_VERBS:
            f.shapes = [x for x in f.shapes if x is not sh]
            f.dropped_shapes.append(sh)
            end = k + 2 if doc.text(k + 1) in ("group", "formation", "one") else k + 1
            doc.claim(k - 2, end)


def find_replaced_shapes(doc: Doc, ctx: InterpretContext, f: Found) -> None:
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
            if doc.toks[b - 1].text in ("the", "that", "this", "your"):  # "... of the circle"
                f.replaced = old[0]
    if len(f.shapes) == 2 and f.reshaped is None:  # "make the circle a cube"
        old_sh, new_sh = f.shapes
        between = [doc.toks[j].text for j in range(old_sh.k + 1, new_sh.k)]
        before = {doc.toks[j].text for j in range(max(0, old_sh.k - 6), old_sh.k)}
        if before & _RESHAPE_VERBS and set(between) <= _RESHAPE_LINKS and between:
            f.reshaped = old_sh
            f.shapes = [new_sh]
            for j in range(old_sh.k + 1, new_sh.k):
                doc.claim(j, j + 1)


#: Verbs of "make the circle a cube", "change car 1's circle to a cube".
_RESHAPE_VERBS = frozenset("make turn change switch convert replace".split())
#: Words between the old and the new formation.
_RESHAPE_LINKS = frozenset("into to a an with by for become becomes".split())


def _add_shape(doc: Doc, f: Found, k: int, shape: str, words: str) -> None:
    f.shapes.append(ShapeMention(k, shape, words))
    doc.claim(k, k + 1)
    # "every car with its own square - three squares -": a count that matches the targets
    named = {n for m in f.mentions for n in m.names}
    prev = doc.toks[k - 1] if k > 0 else None
    if prev is not None and prev.num is not None and not doc.claimed[k - 1] and named:
        if doc.toks[k].text != singular(doc.toks[k].text) and as_int(prev.num) == len(named):
            doc.claim(k - 1, k)


#: The part of a region a strip along one side is ("the northern quarter of the lake").
_PART_FRACTIONS = {"third": 1.0 / 3.0, "ord3": 1.0 / 3.0, "quarter": 0.25, "quadrant": 0.25}
#: Shape nouns that name a search region given by its vertices ("the pentagon (0, 0), ...").
_REGION_SHAPE_NOUNS = frozenset(
    """polygon rectangle pentagon hexagon octagon heptagon quadrilateral diamond rhombus
    trapezoid kite parallelogram""".split()
)


#: Vertices of the region shape nouns that say how many.
_VERTEX_COUNTS = {
    **dict.fromkeys(("pentagon",), 5),
    **dict.fromkeys(("hexagon",), 6),
    **dict.fromkeys(("heptagon",), 7),
    **dict.fromkeys(("octagon",), 8),
    **dict.fromkeys(
        ("rectangle", "quadrilateral", "diamond", "rhombus", "trapezoid", "kite", "parallelogram"),
        4,
    ),
}


def _refuse_vertex_count(w: str, f: Found) -> None:
    """ "the pentagon (0, 0), (100, 0), (120, 80)": three vertices are no pentagon."""
    want = _VERTEX_COUNTS.get(w)
    polys = [r for r in f.regions if r.explicit and r.region.kind == "polygon"]
    if want is None or len(polys) != 1:
        return
    n = len(polys[0].region.vertices_array())
    if n != want:
        raise IntentError(f"{w!r} with {n} vertices: a {w} has {want}", [w])


def _unsupported(w: str) -> None:
    raise IntentError(f"unsupported formation {w!r}; valid shapes: {', '.join(FORMATIONS)}", [w])


#: "three different shapes", "two formations": a count of the formations named.
_RX_N_SHAPES = re.compile(
    r"(?<!\S)(?P<n>[0-9]+) (?:different |distinct |separate )?(?:shapes|formations)(?!\S)"
)
#: "among the three", "between the two": the targets just named.
_RX_AMONG_THE_N = re.compile(
    r"(?<!\S)(?:among|amongst|between|across|over) (?:all )?the (?P<n>[0-9])(?!\S)"
)


def find_misc_words(doc: Doc, ctx: InterpretContext, f: Found) -> None:
    for m in RX_EVEN_PHRASE.finditer(doc.s):  # "divide the drones in equal parts"
        f.even = True
        for k, t in enumerate(doc.toks):  # "equal" is placed (an edit verb stays an edit verb)
            inside = t.start >= m.start() and t.end <= m.end()
            if inside and (t.text in ("equal", "same", "even", "out", "spread") or t.num == 50):
                doc.claim(k, k + 1)  # "50/50", "even the groups out"
    named = {n for x in f.mentions if not x.collective for n in x.names}
    for m, a, b in doc.find(_RX_N_SHAPES):  # "three different shapes: ...": those named
        if as_int(float(m.group("n"))) == len(f.shapes) > 1:
            doc.claim(a, b)
    flown = len(f.current_targets)  # (or among the targets tracked now)
    for m, a, b in doc.find(_RX_AMONG_THE_N):  # "share the drones equally among the three"
        if int(m.group("n")) == len(named) > 1 or (not named and int(m.group("n")) == flown > 1):
            doc.claim(a, b)
    for k, t in enumerate(doc.toks):
        if doc.claimed[k]:
            continue
        w = t.text
        if w in ("big", "large", "huge") and k > 0 and doc.toks[k - 1].src == "one":
            if doc.token(k + 1) in SHAPE_WORDS or doc.token(k + 1) in GROUP_NOUNS:
                doc.claim(k, k + 1)  # "one big circle": one circle, not a size
                continue
        if w in EVEN_SPLIT_WORDS:
            f.even = True
        if w in EDIT_WORDS and not (w == "set" and doc.text(k + 1) == "up"):
            f.edit_words.append(w)  # "set up a grid" creates, "set the spacing" edits
        if w == "make" and k + 1 < len(doc) and doc.toks[k + 1].text not in ("a", "an"):
            f.edit_words.append(w)
        one_after = k > 0 and (
            doc.toks[k - 1].text in ENUM_MARKERS or doc.toks[k - 1].ordinal is not None
        )  # "the last one", "another one": one marker
        if t.num == 1 and t.src == "one" and one_after:
            doc.claim(k, k + 1)  # (part of the marker before it)
        elif (t.num == 1 and t.src == "one") or w in ENUM_MARKERS:
            f.enum_markers.append(k)
    f.enum_markers.sort()  # with those of an ordinal enumeration (targets.find_structure)

"""Stage 3 finders for the words that shape the groups (:func:`find_structure`): together,
individually, the others, except and exclusions, drops, swaps and replacements, same, merge,
respectively, enumeration ends ("the third", "the remaining group"), "the former ... the
latter", one shape shared by the targets before it ("one V between them"), and the checks
that refuse a reading ("one of the three cars").

Split from :mod:`uavgent.outer.spans.targets` (which reads the mentions themselves); every
finder claims the words it reads (decisions 019, 040, 041).
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import replace
from itertools import pairwise

from uavgent.intent import IntentError, InterpretContext
from uavgent.outer.lexicon import (
    ARTICLES,
    CLAUSE_PUNCT,
    ENUM_MARKERS,
    GROUP_NOUNS,
    GROUP_PLURALS,
    REPLACE_LINKS,
    RX_ADD,
    RX_DROP,
    RX_DROP_AFTER,
    RX_EXCEPT,
    RX_EXCEPT_AFTER,
    RX_FROM_TRACKING,
    RX_INDIVIDUALLY,
    RX_INSTEAD_OF,
    RX_KEPT_AS_IS,
    RX_MERGE,
    RX_ON_ITS_OWN,
    RX_ONE_SHAPE_SHARED,
    RX_OTHERS,
    RX_OTHERS_UNCHANGED,
    RX_REPLACE_WITH,
    RX_RESPECTIVELY,
    RX_SAME,
    RX_SWAP,
    RX_TARGET_CORRECTION,
    RX_TARGET_CORRECTION_ONLY,
    RX_TOGETHER,
    RX_TOGETHER_WITH,
    SEARCH_VERBS,
    SHAPE_WORDS,
    TRACK_VERBS,
)
from uavgent.outer.spans.mentions import (
    Found,
    GroupMention,
    TargetMention,
)
from uavgent.outer.spans.targets import read_mention
from uavgent.outer.tokens import Doc, as_int, sentence_numbers

__all__ = ["find_structure"]


#: Words that end the list of targets after a drop verb: clause punctuation and the verb
#: of the next order.
_DROP_LIST_END = (
    frozenset(CLAUSE_PUNCT)
    | TRACK_VERBS
    | SEARCH_VERBS
    | frozenset("keep put form make give use send move switch add stay continue hold".split())
)


#: Words after a first "group" that make it a verb ("Group the first two cars ...").
_AFTER_GROUP_VERB = frozenset("the them all these those both cars vehicles targets".split())


#: Drop phrases that drop only a target named right after them.
_DROP_RIGHT_BEFORE = frozenset(
    {"no more", "never mind", "don't bother with", "do not bother with", "dont bother with"}
)


def _names_a_part(doc: Doc, x) -> bool:
    """The mention is followed by a part of it ("the van's formation", "the van circle")."""
    nxt = doc.token(x.b)
    return nxt is not None and (nxt in SHAPE_WORDS or nxt in ("formation", "shape", "group"))


#: Words before "three groups" that announce how many groups there will be.
_BEFORE_GROUP_COUNT = frozenset(
    ", ; : - . ! ? in into make form split use with like want need get".split()
)


#: Words after "each" that give every one of the targets before it its own group ("all
#: three cars, each in a circle", "the three vehicles ... that each be tracked").
#: ("each in turn", "each in sequence": one after another, not one group each)
_EACH_IN_ORDER = frozenset("turn sequence order succession".split())


_EACH_OWN_NEXT = frozenset(
    "be is gets get with in its their forming making flying taking a an".split()
)


def resolve_previews(f: Found) -> None:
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


#: Words for every target ("everyone in a line but the van").
_EVERYONE = frozenset({"all", "everyone", "everybody", "everything"})


#: Exclusion words that drop a target when no wider mention precedes them.
_DROP_LIKE_EXCEPT = frozenset(
    {"without", "minus", "skip", "skipping", "omit", "omitting", "excluding", "out"}
)


def _without(m: TargetMention, names: Iterable[str]) -> TargetMention:
    """``m`` less the targets ``names`` (an exception: the others, one group each)."""
    gone = set(names)
    return replace(
        m,
        names=tuple(n for n in m.names if n not in gone),
        all_targets=False,
        collective=False,
    )


def _listed_before_comma(doc: Doc, f: Found, a: int, b: int) -> list[TargetMention]:
    """ "the red car, the van, out." / "car 1 and car 3, done": tracked targets listed (by
    commas or "and") right before a comma and drop words that end the command, with no
    tracking verb: the whole order drops them."""
    if f.track_k or a < 1 or doc.toks[a - 1].text != ",":
        return []
    if any(t.text not in (".", "!", ";") for t in doc.toks[b:]):
        return []
    ms = sorted(f.mentions, key=lambda x: x.a)
    if doc.words(a, b).split()[-1] not in ("go", "done", "gone", "excluded"):
        return []
    if len(ms) < 2 or ms[0].a > (doc.token(0) == "the") or ms[-1].b != a - 1:
        return []
    for x, y in pairwise(ms):
        if doc.words(x.b, y.a) not in (",", "and", ", and"):
            return []
    if any(not set(x.names) <= set(f.current_targets) for x in ms):
        return []
    return ms


def _each_over_the_named(doc: Doc, f: Found) -> None:
    """ "Three cars, ..., each car one grid": "each car" with a formation right after it
    gives every car its own group, over a collective mention of the same cars; beside
    named targets ("car 1 and car 2, each car in a circle") it is those targets, each in
    its own group (not "every one of them", the paper's collective)."""
    each = [
        m
        for m in f.mentions
        if m.each
        and m.words.startswith("each")
        and any(doc.text(j) in SHAPE_WORDS for j in range(m.b, min(m.b + 4, len(doc))))
    ]
    if not each or any(m.a > each[0].b for m in f.mentions):
        return  # ("a square on each of the two cars and a circle on the van": as said)
    named = [m for m in f.mentions if not (m.each or m.collective)]
    if named:
        f.mentions = [m for m in f.mentions if m not in each]
        f.individually = True
        return
    f.mentions = [
        m
        for m in f.mentions
        if not (m.collective and any(set(m.names) <= set(e.names) for e in each))
    ]


def _one_shape_shared(doc: Doc, f: Found) -> None:
    """ "track car 1 and car 2, one V between them", "... with one V": one group over the
    targets named before the shape in its sentence."""
    for m in list(RX_ONE_SHAPE_SHARED.finditer(doc.view)):
        a = doc.starts.get(m.start())
        if a is None or not (m.group("tail") or m.group("w") or doc.token(a - 1) == ","):
            continue  # (", one circle, 5 m radius": the list before shares it)
        oa, ob = doc.span(m, "one")
        if not doc.free(oa, ob):
            continue
        sid = sentence_numbers(doc.toks, (".", ";", "!", "?"))
        shaped = [k for k in range(a) if doc.text(k) in SHAPE_WORDS or doc.text(k) in ("v", "vee")]
        start = shaped[-1] if shaped else -1  # "car 1 and car 2 in a circle and car 3 with
        before = [  # one V": only car 3 is before the V
            x for x in f.mentions if start < x.a and x.b <= a and sid[x.a] == sid[a]
        ]
        if len({n for x in before for n in x.names}) < 2:
            continue
        f.together |= {doc.clause[a]} | {doc.clause[x.a] for x in before}
        doc.claim(*doc.span(m, "w")) if m.group("w") else None
        doc.claim(oa, ob)
        if m.group("tail"):
            doc.claim(*doc.span(m, "tail"))


def _refuse_some_of(doc: Doc, f: Found) -> None:
    """ "follow one of the three cars", "two of the cars in a line": which ones? (not "each
    one of the cars", "every one of them", "all three of the cars")."""
    for k in range(len(doc) - 2):
        t = doc.toks[k]
        if t.num is None or doc.claimed[k] or doc.text(k + 1) != "of":
            continue
        if k > 0 and doc.text(k - 1) in ("each", "every", "all"):
            continue
        j = k + 2 + (doc.text(k + 2) == "the")
        of = [m for m in f.mentions if m.a in (k + 2, j) and m.collective]
        if of and as_int(t.num) is not None and as_int(t.num) < len(of[0].names):
            words = doc.words(k, of[0].b)
            raise IntentError(f"{words!r}: which of them? name the target(s)", [words])


def _narrow_wider_mentions(f: Found) -> None:
    """A target dropped after a mention of several ("track all three cars, the red car left
    out") leaves that mention: the others, one group each."""
    for x in f.dropped:
        if not isinstance(x, TargetMention) or x.collective:
            continue
        f.mentions = [
            _without(m, x.names)
            if m.b <= x.a and (m.collective or len(m.names) > 1) and set(m.names) & set(x.names)
            else m
            for m in f.mentions
        ]


#: Nouns after an ordinal that make it a time or a count of something else ("first week
#: here", "the second time").
_TIME_NOUNS = frozenset(
    """week weeks day days time times shift shifts month year night try attempt job thing
    priority step thought""".split()
)


def _replaced_with(doc: Doc, f: Found) -> None:
    """ "replace the red car with the van", "swap the red car for the van": the tracked target
    after the verb is dropped, the one after "with"/"by"/"for" takes its place (as "the van
    instead of the red car")."""
    found = list(doc.find(RX_REPLACE_WITH))
    for m_, a, b in found if len(found) == 1 else ():  # (one replacement at a time)
        links = REPLACE_LINKS.get(m_.group("v"), ("for",))
        old = [x for x in f.mentions if x.a in (b, b + 1)]
        if not old or not set(old[0].names) <= set(f.current_targets):
            continue
        j = old[0].b
        new = [x for x in f.mentions if x.a in (j + 1, j + 2)]
        if doc.text(j) not in links or len(new) != 1 or len(f.mentions) != 2:
            continue
        if set(new[0].names) & set(f.current_targets) or doc.token(new[0].b) in (
            "shape",
            "formation",
            "'s",
        ):
            continue  # the van already flies, or "with the van's shape"
        doc.claim(a, b)
        doc.claim(j, j + 1)
        f.dropped.append(old[0])
        f.mentions = [x for x in f.mentions if x is not old[0]]


def _former_and_latter(doc: Doc, ctx: InterpretContext, f: Found) -> None:
    """ "the red car and the white van, the former in a triangle and the latter in a line":
    the first and the second of exactly two targets named one by one before."""
    for k in range(1, len(doc)):
        w = doc.text(k)
        if w not in ("former", "latter") or doc.toks[k - 1].text != "the" or doc.claimed[k]:
            continue
        before = [m for m in f.mentions if m.b <= k - 1 and not (m.collective or m.each)]
        names = list(dict.fromkeys(n for m in before for n in m.names))
        if len(names) != 2:
            words = doc.words(k - 1, k + 1)
            raise IntentError(f"{words!r}: of which two targets? name it", [words])
        read_mention(doc, ctx, f, k - 1, k + 1, [names[0] if w == "former" else names[1]], False)


def find_structure(doc: Doc, ctx: InterpretContext, f: Found) -> None:
    """Words that shape the groups: together, individually, the others, except, drop,
    swap, same, respectively (each claimed where it is read)."""
    n = len(ctx.target_names)
    _former_and_latter(doc, ctx, f)
    for k, t in enumerate(doc.toks):  # bare ordinals: "..., second a square, third a cross"
        if doc.claimed[k]:
            continue
        one = doc.text(k + 1) is not None and doc.toks[k + 1].src == "one"
        ordinal = t.ordinal
        # "one ..., another ...", "one ..., the next one ...": an enumeration of groups
        enumerating = any(x.text in ("another", "next") for x in doc.toks)
        if ordinal is None and (one or doc.toks[k - 1].text == "the") and not enumerating:
            ordinal = n if t.text == "last" else (n + 1) // 2 if t.text == "middle" else None
            if t.text == "middle" and n % 2 == 0:
                ordinal = None
        if ordinal is None:
            continue
        if k > 0 and doc.toks[k - 1].text not in ("the", "and", ",", ";", "."):
            continue  # "for a second", "first of all": not a reference
        if doc.token(k + 1) in _TIME_NOUNS:
            doc.claim(k, k + 2)  # "first week here", "second time today": not a reference
            continue
        end = k + 2 if one else k + 1
        marks = [j for j in range(k) if doc.toks[j].src == "one" or doc.text(j) in ENUM_MARKERS]
        if (
            ordinal == len(marks) + 1
            and len(marks) >= 2
            and any(x.text in GROUP_NOUNS | GROUP_PLURALS for x in doc.toks)
        ):
            f.enum_markers.append(k)  # "circle for one group, square for another, cross for
            doc.claim(k, end)  # the third": the last of the enumeration
            continue
        groups_named = f.group_refs or any(
            x.text in GROUP_NOUNS | GROUP_PLURALS
            and not (j == 0 and doc.token(1) in _AFTER_GROUP_VERB)  # "Group the first two ..."
            for j, x in enumerate(doc.toks)
        )
        if groups_named:
            f.group_refs.append(GroupMention(k, end, t.src or t.text, ordinal - 1))
            doc.claim(k, end)
        elif (f.mentions or one) and n > 1:  # "drop the last one": the last target
            name = ctx.target_names[ordinal - 1] if 0 < ordinal <= n else None
            read_mention(doc, ctx, f, k, end, [name] if name else [], False)
    f.mentions.sort(key=lambda m: m.a)
    f.group_refs.sort(key=lambda g: g.a)
    for x in list(f.mentions):  # "the first and the third car, circles for both": those two
        before = {
            nm
            for m in f.mentions
            if m.b <= x.a
            and not m.collective
            and not {doc.token(m.a - 1), doc.token(m.a - 2)} & {"not", "except"}
            for nm in m.names
        }  # "the blue car and the van but not the red one, circles on both"
        if x.collective and x.words == "both" and len(before) == 2:
            f.mentions = [m for m in f.mentions if m is not x]
    for k in range(len(doc) - 1):  # "three groups: red a line, blue a cross, ..."
        if doc.text(k) is not None and doc.toks[k].num is not None:
            n_groups = as_int(doc.toks[k].num)
            prev = doc.token(k - 1) if k else None
            announced = prev is None or prev in _BEFORE_GROUP_COUNT
            j = k + 1 + (doc.text(k + 1) in ("separate", "different", "distinct"))
            if announced and n_groups is not None and doc.text(j) in GROUP_PLURALS:
                f.group_count = (n_groups, doc.words(k, j + 1))  # "two separate groups: ..."
                doc.claim(k, j + 1)
    counted = {len(ctx.target_names), len(f.current_targets)} - {0, 1}
    for k in range(len(doc) - 1):  # "three separate circles", "break into three grids"
        t, nxt = doc.toks[k], doc.toks[k + 1]
        if doc.claimed[k] or t.num is None or as_int(t.num) not in counted:
            continue
        j = k + 2 if nxt.text in ("separate", "own", "different", "individual") else k + 1
        w = doc.text(j)
        named = {n for m in f.mentions for n in m.names}
        fewer = any(not m.collective for m in f.mentions) and len(named) != as_int(t.num)
        if w is not None and w in SHAPE_WORDS and w.endswith("s") and not doc.claimed[j]:
            if not fewer:  # not "three squares on car 1"
                f.individually = True
                doc.claim(k, k + 1)
    for k in range(len(doc) - 2):  # "three of them": the targets
        t = doc.toks[k]
        if doc.claimed[k] or t.num is None or doc.text(k + 1) != "of":
            continue
        tracked = len(f.current_targets) or len(ctx.target_names)
        named = any(not m.collective for m in f.mentions)
        said = f.current_targets or any(m.collective for m in f.mentions)
        if doc.text(k + 2) == "them" and as_int(t.num) == tracked and not named and said:
            doc.claim(k, k + 3)  # "suspects escaping, three of them", "the three of them"
    _refuse_some_of(doc, f)
    for k in range(1, len(doc)):  # "every one of the three", "track the three": the targets
        t = doc.toks[k]
        if doc.claimed[k] or t.num is None or as_int(t.num) != len(ctx.target_names):
            continue
        if doc.toks[k - 1].text == "the" and k >= 3 and doc.words(k - 3, k - 1) == "one of":
            a = k - 4 if k >= 4 and doc.text(k - 4) == "every" else k - 3
            if doc.text(a) == "every":  # "track every one of the three": all the targets
                read_mention(doc, ctx, f, a, k + 1, list(ctx.target_names), False, collective=True)
            elif any(m.collective for m in f.mentions):
                doc.claim(k - 3, k + 1)
    flown = len(f.current_targets) or len(ctx.target_names)
    for k in range(1, len(doc)):  # "merge those two", "the three of them": the tracked
        t = doc.toks[k]
        if doc.claimed[k] or t.num is None or as_int(t.num) != flown:
            continue
        if any(not (m.collective or m.b == k or m.a == k - 1) for m in f.mentions):
            continue  # "follow those two and the van": which two? (left to be refused)
        if doc.toks[k - 1].text in ("those", "these", "the", "all", "both") and (
            doc.text(k + 1) in ("groups", "of") or doc.toks[k - 1].text in ("those", "these")
        ):
            doc.claim(k, k + 1)
    for k in range(1, len(doc)):  # "the three vehicles ... that each be tracked": each one
        if doc.token(k + 2) in _EACH_IN_ORDER:
            continue
        if doc.text(k) == "each" and doc.token(k + 1) in _EACH_OWN_NEXT:
            if any(m.collective and m.b <= k for m in f.mentions):
                f.individually = True
                doc.claim(k, k + 1)
    for k in range(2, len(doc)):  # "one grid each": one group per target
        if doc.text(k) == "each" and doc.toks[k - 1].text in SHAPE_WORDS:
            if doc.toks[k - 2].src == "one" or doc.toks[k - 2].text == "a":
                f.individually = True
                doc.claim(k, k + 1)
                doc.claim(k - 2, k - 1)
    for m_ in list(RX_TARGET_CORRECTION_ONLY.finditer(doc.view)):  # "sorry, just the van"
        a, b = doc.starts.get(m_.start()), doc.ends.get(m_.end())
        if a is None or b is None or not any(m.b <= a for m in f.mentions):
            continue
        f.mentions = [m for m in f.mentions if m.a > b]
        doc.claim(a, b + 1)  # the marker, the retracted words and "just"
    for m_ in list(RX_TARGET_CORRECTION.finditer(doc.view)):  # "the van, no, the red car"
        a, b = doc.starts.get(m_.start()), doc.ends.get(m_.end())
        if a is None or b is None:
            continue
        tail = {doc.toks[j].text for j in range(b + 1, min(len(doc), b + 8))}
        if tail & {"too", "also", "well"} or (a > 0 and doc.toks[a - 1].text == "as"):
            continue  # "actually the blue car too", "as I said, the van": an addition
        b += 1
        before = [m for m in f.mentions if m.b <= a]
        inside = [m for m in f.mentions if a <= m.a and m.b <= b]
        after = [m for m in f.mentions if m.a >= b]
        gap = after[0].a - b if after else -1
        listed = len(before) > 1 and before[-1].a - before[-2].b <= 1  # "car 2 and car 3, no"
        if before and (gap == 0 or (gap == 1 and doc.toks[b].text in ARTICLES)) and not listed:
            f.mentions = [m for m in f.mentions if m is not before[-1] and m not in inside]
            doc.claim(a, b)  # the marker and the retracted words
    for _m, a, b in doc.find(RX_OTHERS_UNCHANGED):  # "..., leave the others alone"
        if f.group_refs or f.mentions or "else" in doc.words(a, b).split():
            doc.claim(a, b)  # "everything else stays": the edit changes only what it says
    for _m, a, b in doc.find(RX_MERGE):
        f.merge = f.merge or doc.words(a, b)
        doc.claim(a, b)
    if f.mentions or RX_OTHERS.search(doc.view):  # "and the other two as well"
        for _m, a, b in doc.find(RX_ADD):
            f.add = f.add or doc.words(a, b)
            doc.claim(a, b)
        if doc.text(0) in ("and", "plus") and not doc.claimed[0]:  # "And car 1."
            f.add = f.add or doc.words(0, 1)
            doc.claim(0, 1)
    for _m, a, b in doc.find(RX_ON_ITS_OWN):
        doc.claim(a, b)
    for _m, a, b in doc.find(RX_TOGETHER):
        f.together.add(doc.clause[a])
        if a > 1 and doc.toks[a - 1].text == "," and (b >= len(doc) or doc.text(b) in (".", "!")):
            f.together.add(doc.clause[a - 2])  # "..., keep the grid on the other two, together."
        doc.claim(a, b)
    _one_shape_shared(doc, f)
    for m in list(RX_TOGETHER_WITH.finditer(doc.view)):  # the targets between are claimed
        after = doc.span(m, "w")[1] if m.group("w") else 0
        if m.group("w") and not any(x.a in (after, after + 1) for x in f.mentions):
            continue  # "in a circle with 8 drones": not a target after "with"
        for g in ("w", "w2", "w3"):
            if m.group(g) and doc.free(*doc.span(m, g)):
                ga, gb = doc.span(m, g)
                f.together.add(doc.clause[ga])
                doc.claim(ga, gb)
    for _m, a, b in doc.find(RX_INDIVIDUALLY):
        f.individually = True
        doc.claim(a, b)
    for _m, a, b in doc.find(RX_RESPECTIVELY):
        f.respectively = True
        doc.claim(a, b)
    for _m, a, b in doc.find(RX_SAME):
        f.same = f.same or doc.words(a, b)
        doc.claim(a, b)
    _replaced_with(doc, f)
    for _m, a, b in doc.find(RX_SWAP):
        f.swap = f.swap or doc.words(a, b)
        doc.claim(a, b)
    for m_, a, b in doc.find(RX_EXCEPT):
        nxt = [m for m in f.mentions if m.a in (b, b + 1) and not (m.collective or m.each)]
        if not nxt and b < len(doc) and doc.toks[b].src == "one" and m_.group(0) != "not":
            w = doc.words(a, b + 1)  # "all cars bar one": which one?
            raise IntentError(f"{w!r}: which one? name the target to leave out", [w])
        if not nxt:
            continue  # a "not" elsewhere is left for the accountability check
        while True:  # "except car 1 and car 2": every target listed is left out
            j = nxt[-1].b
            if j < len(doc) and doc.toks[j].text in ("and", ","):
                more = [m for m in f.mentions if m.a in (j + 1, j + 2)]
                if more:
                    nxt.append(more[0])
                    continue
            break
        # "all but car 1", "everyone except the van", "everyone in a line but the van": every
        # target (tracked now, in a follow-up) but those
        k0 = None
        for j in range(a - 1, max(-1, a - 7), -1):
            if doc.toks[j].text in (".", "!", "?", ";"):
                break
            if not doc.claimed[j] and doc.toks[j].text in _EVERYONE:
                k0 = j
                break
        if k0 is not None and not any(m.b <= a for m in f.mentions):
            everyone = f.current_targets or ctx.target_names
            read_mention(doc, ctx, f, k0, k0 + 1, list(everyone), False)
        # a mention of several targets before it ("every car", "all three") loses them
        wider = [m for m in f.mentions if m.b <= a and (m.collective or len(m.names) > 1)]
        said = m_.group(0)
        if said in ("but", "besides") and not wider:
            continue  # "car 1 in a circle but car 2 in a square", "besides car 1, also ..."
        if not wider and said.split()[-1] in _DROP_LIKE_EXCEPT:
            doc.claim(a, b)  # "carry on without the van", "skip the van and track the rest"
            f.dropped.extend(nxt)
            f.mentions = [m for m in f.mentions if m not in nxt]
            continue
        if m_.group(0) == "no" and not wider:  # "car 2 and car 3, no car 1", "the red car, no van"
            w = doc.words(a, nxt[-1].b)
            raise IntentError(
                f"{w!r}: leave it out or a correction? say 'not {nxt[0].words}' or "
                f"'no, {nxt[0].words}'",
                [w],
            )
        doc.claim(a, b)
        left_alone = doc.token(nxt[-1].b) in ("alone", "out", ".", ",", ";", "!", None)
        if doc.text(b) in ("leave", "leaving") and nxt[0].a == b + 1 and left_alone:
            doc.claim(b, b + 1)  # "both cars but leave the van alone" (not "... in a line")
        out = {n for m in nxt for n in m.names}
        f.mentions = [m for m in f.mentions if m not in nxt]
        f.mentions = [_without(m, out) if m in wider else m for m in f.mentions]
    for _m, a, b in doc.find(RX_EXCEPT_AFTER):  # "track all cars, the van excluded"
        before = [m for m in f.mentions if m.b in (a, a - 1) and not m.collective]
        if not before or (b < len(doc) and doc.toks[b].text not in CLAUSE_PUNCT):
            continue
        x = before[-1]
        wider = [m for m in f.mentions if m.b <= x.a and (m.collective or len(m.names) > 1)]
        if not wider or any(
            doc.toks[k].text not in (",", "but", "and", *ARTICLES)
            for k in range(wider[-1].b, x.a)
            if not doc.claimed[k]
        ):
            continue
        doc.claim(a, b)
        f.mentions = [_without(m, x.names) if m in wider else m for m in f.mentions if m is not x]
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
    for m_, a, b in doc.find(RX_DROP):
        if m_.group() in _DROP_RIGHT_BEFORE and not any(
            x.a in (b, b + 1) and not _names_a_part(doc, x) for x in f.mentions
        ):
            continue  # "no more drones for the red car", "never mind the van's formation"
        end = next(  # "drop car 1 and follow car 3": the next order ends the list
            (k for k in range(b, len(doc)) if doc.toks[k].text in _DROP_LIST_END), len(doc)
        )
        subjects = [x for x in (*f.mentions, *f.group_refs) if b <= x.a < end]
        if not subjects:
            continue
        doc.claim(a, b)
        f.dropped += subjects
        f.mentions = [m for m in f.mentions if m not in subjects]
        f.group_refs = [g for g in f.group_refs if g not in subjects]
        for _m2, a2, b2 in doc.find(RX_FROM_TRACKING):
            doc.claim(a2, b2)
    for k in range(len(doc)):  # "switch from car 1 to car 2": car 1 is left, car 2 taken
        if doc.toks[k].text != "from" or k == 0:
            continue
        first = next((m for m in f.mentions if m.a in (k + 1, k + 2)), None)
        to = first.b + (doc.token(first.b) in ("over", "across")) if first else 0
        if first is None or to >= len(doc) or doc.toks[to].text not in ("to", "onto"):
            continue
        second = next((m for m in f.mentions if m.a in (to + 1, to + 2)), None)
        verbs = {doc.toks[j].text for j in range(max(0, k - 4), k)}
        if second is not None and verbs & {"switch", "move", "go", "change", "shift", "swap"}:
            doc.claim(k, k + 1)
            doc.claim(first.b, to + 1)
            f.dropped.append(first)
            f.moved_to.append(second)
            f.mentions = [m for m in f.mentions if m is not first]
    for k in range(len(doc)):  # "switch car 2 to car 3": car 2 is left, car 3 taken
        if doc.token(k) not in ("switch", "change"):
            continue
        first = next((m for m in f.mentions if m.a in (k + 1, k + 2)), None)
        if first is None or doc.text(first.b) not in ("to", "for"):
            continue
        second = next((m for m in f.mentions if m.a in (first.b + 1, first.b + 2)), None)
        if second is not None:
            doc.claim(first.b, first.b + 1)
            f.dropped.append(first)
            f.moved_to.append(second)
            f.mentions = [m for m in f.mentions if m is not first]
    for _m, a, b in doc.find(RX_INSTEAD_OF):  # "the red car instead of the blue one"
        replaced = [x for x in f.mentions if x.a in (b, b + 1)]
        after = replaced and any(x.a >= replaced[-1].b for x in f.mentions)
        if replaced and (any(x.b <= a for x in f.mentions) or after):  # or "instead of X, Y"
            doc.claim(a, b)
            f.dropped += replaced
            f.mentions = [m for m in f.mentions if m not in replaced]
    for _m, a, b in doc.find(RX_KEPT_AS_IS):  # "car 2 is fine": kept, not re-shaped
        subjects = [x for x in f.mentions if x.b == a and set(x.names) <= set(f.current_targets)]
        if subjects and doc.words(a, b) not in ("is", "are"):
            doc.claim(a, b)
            f.kept += [n for x in subjects for n in x.names]
            f.mentions = [m for m in f.mentions if m not in subjects]
    for m_, a, b in doc.find(RX_DROP_AFTER):  # "the van is off the hook", "the van, let go"
        # "the van, let go": a comma before the drop words only when they are the whole
        # order (one target named, no tracking verb, not the short "out"/"no")
        comma = (
            a > 0
            and doc.toks[a - 1].text == ","
            and len(f.mentions) == 1
            and not f.track_k
            and m_.group().split()[-1] in ("go", "done", "gone", "excluded")
        )
        subjects = [x for x in f.mentions if x.b == a or (comma and x.b == a - 1)]
        short = m_.group().split()[-1] in ("out", "done", "gone", "no", "not")
        if short:  # "car 2 out", "the van, no": only a clause of its own, not "fan car 2 out"
            subjects = [
                x for x in subjects if x.a == 0 or doc.toks[x.a - 1].text in (",", ".", ";", "and")
            ]
        listed = _listed_before_comma(doc, f, a, b)
        if listed:  # "the red car, the van, gone.": the whole order drops the list
            subjects = listed
        if subjects:
            doc.claim(a, b)
            f.dropped += subjects
            f.mentions = [m for m in f.mentions if m not in subjects]
    _narrow_wider_mentions(f)
    _each_over_the_named(doc, f)
    said = {t.text for t in doc.toks}
    lone_all = "all" in said and len(f.current_targets) == 1  # "track them all" beside one car
    if f.current_targets and "them" in said and not lone_all:  # "split
        f.mentions = [  # them up, each car its own circle": each of the cars tracked
            replace(m, names=tuple(n for n in m.names if n in f.current_targets))
            if m.each and set(m.names) > set(f.current_targets)
            else m
            for m in f.mentions
        ]
    for _m, a, b in doc.find(RX_OTHERS):
        marks = [j for j in range(a) if doc.toks[j].src == "one" or doc.text(j) in ENUM_MARKERS]
        if not f.mentions and len(marks) >= 2 and doc.token(b) in GROUP_NOUNS:
            f.enum_markers.append(a)  # "one group in a circle, one in a square and the
            doc.claim(a, b + 1)  # remaining group in a cross": the last of the enumeration
            continue
        if doc.token(b) == "of":  # "the rest of the cars": the others among them
            of_them = [x for x in f.mentions if x.a in (b + 1, b + 2) and x.collective]
            if of_them:
                f.mentions = [x for x in f.mentions if x is not of_them[0]]
                doc.claim(b, b + 1)
        named = {
            n
            for x in (*f.mentions, *f.dropped)
            if not getattr(x, "collective", False)
            for n in getattr(x, "names", ())
        }
        adds = {t.text for t in doc.toks} & {"too", "also", "well", "add", "plus", "and"}
        if not named and f.current_targets and adds:  # "and the other two as well" after car 1
            named = set(f.current_targets)
        rest = [n for n in ctx.target_names if n not in named]
        words = doc.words(a, b)
        counted = [as_int(doc.toks[j].num) for j in range(a, b) if doc.toks[j].num is not None]
        if counted and rest and counted[0] != len(rest):  # "the other two" with one car left
            left = f"{len(rest)} other target" + ("s" if len(rest) != 1 else "")
            raise IntentError(f"{words!r}: there is no such group; {left} left", [words])
        onto = doc.text(b) in ("on", "onto", "to", "for", "go")  # "the rest on the van"
        if (f.drones or onto) and words.split()[-1] in ("rest", "remaining", "others", "other"):
            raise IntentError(
                f"{words!r}: the rest of the drones or of the targets? give each group's "
                "drone count",
                [words],
            )
        if not rest or not named:
            raise IntentError(f"{words!r}: no other targets to refer to", [words])
        doc.claim(a, b)
        if a > 0 and doc.text(a - 1) in ("ignore", "skip", "not", "except", "forget"):
            doc.claim(a - 1, a)  # "track the blue car, ignore the others": left out
            continue
        f.mentions.append(TargetMention(a, b, words, tuple(rest), collective=len(rest) == 1))
        f.mentions.sort(key=lambda m: m.a)
    resolve_previews(f)

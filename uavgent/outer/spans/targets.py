"""Stage 3 finders for targets and groups: ids, labels, colours, vehicle words, ordinals,
quantifiers ("both", "all three", "the other two"), group references, corrections,
appositions, previews of a list, and the structure words that say how targets are grouped
(together, individually, the others, except, drop, swap, same, respectively, add, merge).
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import replace
from itertools import pairwise

from uavgent.intent import IntentError, InterpretContext
from uavgent.outer.lexicon import (
    ARTICLES,
    CLAUSE_PUNCT,
    COLORS,
    DRONE_WORDS,
    ENUM_MARKERS,
    GENERIC_NOUNS,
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
    TARGET_NOUNS,
    TRACK_VERBS,
    UNIT_FACTOR,
    VEHICLE_NOUNS,
)
from uavgent.outer.spans.mentions import (
    DroneCount,
    Found,
    GroupMention,
    Preview,
    TargetMention,
    article_start,
    fail,
)
from uavgent.outer.tokens import Doc, as_int, is_plural, singular

#: Words that end the list of targets after a drop verb: clause punctuation and the verb
#: of the next order.
_DROP_LIST_END = (
    frozenset(CLAUSE_PUNCT)
    | TRACK_VERBS
    | SEARCH_VERBS
    | frozenset("keep put form make give use send move switch add stay continue hold".split())
)


def _the_ones_meant(
    doc: Doc, ctx: InterpretContext, f: Found, b: int, names: tuple[str, ...], count: int
) -> tuple[tuple[str, ...], bool]:
    """ "both cars together" while two cars are tracked: those two; "both cars: squares, the
    van: a sphere": the two labelled "car" when the others are named in the command.

    Returns the names and whether they stay apart (the tracked ones, each in its own group,
    unless the command joins them)."""
    tracked = tuple(n for n in names if n in f.current_targets)
    if len(tracked) == count:
        joined = {"together", "merge", "one", "single", "1", "combined"}
        return tracked, not joined & {t.text for t in doc.toks}
    noun = singular(doc.toks[b - 1].text)
    labelled = tuple(n for n in names if noun in ctx.target_labels.get(n, "").split())
    rest_nouns = {
        ctx.target_labels[n].split()[-1]
        for n in names
        if n not in labelled and ctx.target_labels.get(n, "").split()
    }
    said = {singular(t.text) for t in doc.toks}
    if len(labelled) == count and noun in VEHICLE_NOUNS and rest_nouns and rest_nouns <= said:
        return labelled, False
    return names, False


def read_mention(
    doc: Doc,
    ctx: InterpretContext,
    f: Found,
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
        fail(f"unknown target {words!r}; known targets: {known}", words, lenient)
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
        if collective or each:
            names, apart = _the_ones_meant(doc, ctx, f, b, names, count)
            if apart:  # "both to 30 m": the groups flown, each as it is
                each, collective = True, False
    if count is not None and count != len(names):
        listed = doc.text(b) == "," and (doc.token(b + 1) == "the" or doc.token(b + 1) in COLORS)
        if collective and (_introduces(doc, b) or listed):  # "two targets to follow: ...",
            # "two targets, the blue car and the red car": named next
            f.previews.append(Preview(a, b, words, count))
            return
        fail(
            f"{words!r} names {count} targets but {len(names)} match ({', '.join(names)})",
            words,
            lenient,
        )
        return
    all_t = collective and set(names) == set(ctx.target_names) and not each
    mention = TargetMention(a, b, words, names, all_targets=all_t, each=each, collective=collective)
    if (collective or each) and _introduces(doc, b):  # "all three - the van in a square, ..."
        f.previews.append(Preview(a, b, words, count, mention))
    f.mentions.append(mention)


def _coloured(ctx: InterpretContext, colour: str) -> list[str]:
    """The targets whose label holds the word ``colour`` ("red" -> car1 of "red car")."""
    return [n for n, lab in ctx.target_labels.items() if colour in lab.lower().split()]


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
#: Nouns after a vehicle word that make a place or a thing ("car park", "car wash").
_VEHICLE_COMPOUNDS = frozenset(
    "park parks wash dealer dealership showroom lot seat seats keys alarm chase".split()
)
#: Words after a colour that make it the name of a target ("red gets the line").
_AFTER_BARE_COLOUR = frozenset(
    ", ; : - = . ! ? ( gets get takes take in with as on goes go makes make forms form".split()
)


def _bare_colour(doc: Doc, k: int) -> bool:
    """The colour at ``k`` stands alone for a target: at the end, before punctuation, a
    verb of assignment, a shape, or "and" and another colour ("the red and the white")."""
    nxt = doc.token(k + 1)
    if nxt is None or nxt in _AFTER_BARE_COLOUR or nxt in SHAPE_WORDS:
        return True
    if nxt in ("the", "a", "an") and doc.token(k + 2) in SHAPE_WORDS:
        return True  # "red gets the spiral, blue the cube"
    if nxt == "and":
        j = k + 2 + (doc.token(k + 2) in ARTICLES)
        return doc.token(j) in COLORS and doc.token(j + 1) in (None, *_AFTER_BARE_COLOUR)
    return False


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
    repeated = False  # "the red and the white car": an article per colour, a singular noun
    j = k
    while j < len(doc) and doc.text(j) is not None:
        w = doc.toks[j].text
        if w in COLORS:
            hit = _coloured(ctx, w)
            if len(hit) != 1:
                return None
            picked.append(hit[0])
        elif w == "the" and picked and doc.toks[j - 1].text in ("and", ","):
            repeated = True
        elif w not in ("and", ",") or not picked:
            break
        j += 1
    noun = doc.text(j)
    if (
        len(picked) < 2
        or noun is None
        or not (is_plural(noun) or repeated)
        or singular(noun)
        not in (
            *VEHICLE_NOUNS,
            "vehicle",
            *TARGET_NOUNS,
        )
    ):
        return None
    owners = [n for n, lab in ctx.target_labels.items() if singular(noun) in lab.lower().split()]
    if repeated and len(owners) == 1 and owners[0] not in picked:
        return None  # "red, blue and the van": the van is its own target, not a blue van
    return j + 1, tuple(dict.fromkeys(picked))


def _its_own_target(doc: Doc, f: Found, k: int) -> bool:
    """ "group 3 follows its car", "each group stays with its target": the noun at token ``k``
    after "its"/"their" is the target a named group already follows."""
    if doc.token(k - 1) not in ("its", "their") or f.mentions or f.current_targets:
        return False  # (beside named or tracked targets, "its car" may be any of them)
    return bool(f.group_refs) or any(
        doc.toks[j].text in GROUP_NOUNS | GROUP_PLURALS for j in range(k - 1)
    )


#: Words before "the lot of them" that make it what is followed ("on the lot of them").
_ONTO = frozenset("on onto after follow track chase tail shadow".split())


def _collective_noun_end(doc: Doc, k: int) -> int | None:
    """The end of a noun for all the targets at token ``k``: "convoy", "(the) vehicle group",
    "the car group", "the lot (of them)"; None when there is none."""
    w, nxt = doc.text(k), doc.token(k + 1)
    if w == "convoy":
        return k + 1
    if w in ("vehicle", "car", "target") and nxt == "group" and doc.token(k - 1) == "the":
        return k + 2
    if w == "lot" and doc.token(k - 1) == "the" and doc.token(k - 2) in _ONTO:
        if k + 2 < len(doc) and doc.words(k + 1, k + 3) == "of them":
            return k + 3  # "put the drones on the lot of them" (not "..., the lot of them in
            # a circle": the drones)
    return None


def _introduces(doc: Doc, b: int) -> bool:
    """The words after token ``b`` introduce a list: ":" or "-" within two words
    ("two targets to follow: ...", "all three - the van ...")."""
    for k in range(b, min(len(doc), b + 3)):
        if doc.toks[k].text in (":", "-"):  # "both cars: squares." is no list of targets
            return doc.token(k + 1) not in SHAPE_WORDS
    k = b  # "each car gets its own shape: ..."
    while k < len(doc) and doc.toks[k].text in _OWN_SHAPE_WORDS:
        k += 1
    return k > b and k < len(doc) and doc.toks[k].text == ":"


#: Words after "each" that give every one of the targets before it its own group ("all
#: three cars, each in a circle", "the three vehicles ... that each be tracked").
#: ("each in turn", "each in sequence": one after another, not one group each)
_EACH_IN_ORDER = frozenset("turn sequence order succession".split())
_EACH_OWN_NEXT = frozenset(
    "be is gets get with in its their forming making flying taking a an".split()
)

#: Words between a mention and the ":" of its list ("each car gets its own shape: ...").
_OWN_SHAPE_WORDS = frozenset(
    "gets get has have is are its their own a an one different shape shapes formation "
    "formations pattern".split()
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


def find_targets(doc: Doc, ctx: InterpretContext, f: Found) -> None:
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
            a = article_start(doc, k)
            f.group_refs.append(
                GroupMention(a, k + 2, doc.words(a, k + 2), (idx - 1) if idx else -1)
            )
            doc.claim(a, k + 2)
            k += 2
            continue
        if (
            w in ("everything", "everyone", "everybody")
            and nxt != "else"
            and k > 0
            and (doc.toks[k - 1].text in TRACK_VERBS)
        ):  # "track everything except the red car": every target, like "every car"
            read_mention(doc, ctx, f, k, k + 1, ctx.target_names, lenient)
            k += 1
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
            read_mention(doc, ctx, f, k, k + L, [name], lenient)
            k += L
            k = _numbered_list(doc, ctx, f, k, lenient)  # "car 1 and 2", "car 1 & 3"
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
                    elif (
                        doc.text(jj) in ("to", "through", "-")
                        and is_plural(w)
                        and nums
                        and jj + 1 < n
                        and doc.text(jj + 1) is not None
                        and as_int(doc.toks[jj + 1].num) is not None
                        and doc.text(jj + 2) not in UNIT_FACTOR
                    ):  # "cars 1 to 3": every car of the range
                        hi = as_int(doc.toks[jj + 1].num)
                        lo = nums[-1][0]
                        if hi is not None and lo < hi <= lo + 10:
                            nums += [(i, jj + 1) for i in range(lo + 1, hi + 1)]
                            doc.claim(jj, jj + 1)
                            jj += 2
                            continue
                        break
                    elif doc.text(jj) not in (",", "and") or not is_plural(w):
                        break
                    jj += 1
                if nums:
                    for idx, pos in nums:
                        a0 = k if pos == nums[0][1] else pos
                        name = _resolve_index(doc, ctx, f, sing, idx, members)
                        words_a = k if len(nums) == 1 else a0
                        read_mention(doc, ctx, f, words_a, pos + 1, [name] if name else [], lenient)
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
                read_mention(
                    doc, ctx, f, article_start(doc, k), k + 3, pick, lenient, collective=True
                )
                k += 3
                continue
        # -- ordinal + noun: "the first car", "the last target"
        middle = w == "middle" and k > 0 and doc.toks[k - 1].text == "the"
        if (w.startswith("ord") or w == "last" or middle) and nxt is not None and nxt.isalpha():
            nm = tg.members(singular(nxt))
            if nm is not None:
                ordered = tg.ordered(singular(nxt), nm)
                i = (doc.toks[k].ordinal or 0) - 1
                if w == "last":
                    i = len(ordered) - 1
                elif middle:  # "the middle car" of three (none of an even number)
                    i = len(ordered) // 2 if len(ordered) % 2 else -1
                a = article_start(doc, k)
                name = ordered[i] if 0 <= i < len(ordered) else None
                read_mention(doc, ctx, f, a, k + 2, [name] if name else [], lenient)
                k += 2
                continue
        # -- colours joined before one plural noun: "the red and blue cars"
        joined = _joined_colours(doc, ctx, k)
        if joined is not None:
            end, names = joined
            for name in names:  # each colour names its own target
                read_mention(doc, ctx, f, article_start(doc, k), end, [name], lenient)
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
                    read_mention(doc, ctx, f, article_start(doc, k), k + 2, coloured, lenient)
                    k += 2
                    continue
                if one and not coloured and w not in ("dark", "light"):  # "the green one"
                    read_mention(doc, ctx, f, article_start(doc, k), k + 2, [], lenient)
                    k += 2
                    continue
            if nm is not None:
                a = article_start(doc, k)
                ok = len(nm) == 1 and nm[0] not in tg.labelled
                read_mention(doc, ctx, f, a, k + 2, nm if ok else [], lenient)
                k += 2
                continue
        # -- noun then colour (non-native): "car red make circle", "the van white"
        if w in VEHICLE_NOUNS and nxt in COLORS and len(_coloured(ctx, nxt)) == 1:
            picked = _coloured(ctx, nxt)
            if w in ("car", "vehicle") or w in ctx.target_labels.get(picked[0], "").split():
                read_mention(doc, ctx, f, article_start(doc, k), k + 2, picked, lenient)
                k += 2
                continue
        # -- "it and car 3": the one target flown now, joined to another
        if (
            w == "it"
            and len(f.current_targets) == 1
            and "and" in (doc.text(k + 1), doc.text(k - 1))
        ):
            read_mention(doc, ctx, f, k, k + 1, list(f.current_targets), lenient)
            k += 1
            continue
        # -- a colour alone as the name: "red gets the line", "van - triangle; red - circle"
        if (
            w in COLORS
            and len(_coloured(ctx, w)) == 1
            and _bare_colour(doc, k)
            and doc.token(k - 1) not in ("code", "alert", "condition", "status")
        ):
            read_mention(doc, ctx, f, article_start(doc, k), k + 1, _coloured(ctx, w), lenient)
            k += 1
            continue
        # -- quantifiers
        if w in ("all", "both", "each", "every"):
            if _quantifier(doc, ctx, f, k, lenient):
                k += 1
                continue
        # "the convoy", "the vehicle group", "the lot of them": every target, as one
        end = _collective_noun_end(doc, k)
        if end is not None:
            a = article_start(doc, k)
            read_mention(doc, ctx, f, a, end, ctx.target_names, lenient, collective=True)
            k = end
            continue
        # -- number (+ one adjective) + plural noun: "three suspects", "three escaping cars"
        if doc.toks[k].num is not None and nxt is not None and nxt.isalpha():
            j = k + 1
            noun = nxt
            if not is_plural(noun) or f.tg.members(singular(noun)) is None:
                after = doc.text(k + 2)
                if after is not None and after.isalpha() and is_plural(after):
                    j, noun = k + 2, after
            cnt = as_int(doc.toks[k].num)
            nm = tg.members(singular(noun)) if is_plural(noun) else None
            lead = doc.text(k - 1) if k > 0 else None  # (not "stay 3 car lengths behind")
            if nm is None and not is_plural(noun) and lead in (None, "the", ".", ",", ";"):
                sing = tg.members(noun)  # non-native "(the) three car": all of them
                nm = sing if sing is not None and cnt is not None and cnt == len(sing) > 1 else None
            if nm is not None and cnt is not None:
                nm = tg.ordered(singular(noun), nm)
                read_mention(doc, ctx, f, k, j + 1, nm, lenient, collective=True, count=cnt)
                k = j + 1
                continue
        # -- "one square per car": one group per target
        if members is not None and not is_plural(w) and doc.text(k - 1) == "per":
            f.individually = True
            doc.claim(k - 1, k + 1)
            k += 1
            continue
        # -- compound nouns that are places or things ("the car park", "a car wash")
        if w in VEHICLE_NOUNS and nxt in _VEHICLE_COMPOUNDS:
            doc.claim(article_start(doc, k), k + 2)
            k += 2
            continue
        # -- bare nouns
        if members is not None:
            a = article_start(doc, k)
            if is_plural(w):
                read_mention(
                    doc, ctx, f, a, k + 1, tg.ordered(sing, members), lenient, collective=True
                )
            elif len(members) == 1:
                read_mention(doc, ctx, f, a, k + 1, members, lenient)
            elif members and _in_a_vehicle(doc, k):
                doc.claim(a, k + 1)  # "the suspect in the red car": the red car names it
            elif members and _its_own_target(doc, f, k):
                doc.claim(k - 1, k + 1)  # "group 3 follows its car": the group's own target
            elif (
                members
                and doc.toks[a].text in ("the", "that", "this")
                and (len(set(f.current_targets) & set(members)) == 1)
                and w
                in ctx.target_labels.get(
                    next(n for n in f.current_targets if n in members), w
                ).split()
            ):  # "the car has stopped" while one car is tracked (not "the car" for the van)
                only = next(n for n in f.current_targets if n in members)
                read_mention(doc, ctx, f, a, k + 1, [only], lenient)
            elif members:
                words = doc.words(a, k + 1)
                doc.claim(a, k + 1)
                fail(
                    f"{words!r} is ambiguous: it could be {', '.join(members)}",
                    words,
                    lenient,
                )
            else:
                read_mention(doc, ctx, f, a, k + 1, [], lenient)
            k += 1
            continue
        k += 1


#: Words that count the groups of an enumeration in order ("the first one a circle, the next
#: one a square, the last one a cross"): each the group after the one before.
_NEXT_IN_ENUMERATION = frozenset({"next", "other", "another", "last"})
_AFTER_ONE = frozenset({"next", "other", "last"})
#: Words that may stand between an enumeration's marker and its shape ("the next one makes
#: a circle", "first is circle", "the second group: a square").
_ENUMERATION_FILLER = frozenset(
    {
        "the",
        "one",
        "a",
        "an",
        "is",
        "makes",
        "forms",
        "gets",
        "takes",
        "does",
        "do",
        "make",
        "form",
        "get",
        "take",
        "should",
        "be",
        "becomes",
        "become",
        "in",
        "with",
        "into",
        ":",
        "will",
        "can",
        "flies",
        "fly",
        "group",
        "team",
        "formation",
        "shape",
        "-",
    }
)


def find_swarm_address(doc: Doc, ctx: InterpretContext, f: Found) -> None:
    """ "hold station, all eight of you": the swarm addressed by its size, not a count."""
    for k in range(len(doc) - 2):
        t = doc.toks[k]
        if doc.claimed[k] or t.num is None or doc.text(k + 1) != "of":
            continue
        if doc.text(k + 2) == "you" and as_int(t.num) == ctx.n_drones:
            doc.claim(k - 1 if k and doc.text(k - 1) == "all" else k, k + 3)


def find_ordinal_enumeration(doc: Doc, ctx: InterpretContext, f: Found) -> None:
    """'the first one a circle, the next one a square, and the last one a cross': ordinals
    and "next"/"other"/"last" that count groups in order, each directly before its shape,
    are enumeration markers (claimed), not references to the first or last target.

    Taken only when the markers count 1, 2, ..., n in order ("last" = the n-th of the
    ``n`` targets, n >= 2), one shape follows each marker with only filler words between,
    and no target is named inside the enumeration; otherwise the ordinals are read as
    references as before ("the first car in a circle and the third in a square")."""
    n = len(ctx.target_names)
    toks = doc.toks

    def is_marker(k: int) -> bool:
        t = toks[k]
        if t.src == "one" and k > 0 and (toks[k - 1].ordinal or toks[k - 1].text in _AFTER_ONE):
            return False  # "first one", "the next one": the word before is the marker
        if t.src == "one":  # "one group ..., one ...": only where a clause starts
            return k == 0 or toks[k - 1].text in (*CLAUSE_PUNCT, "and", "then")
        return t.ordinal is not None or t.text in _NEXT_IN_ENUMERATION

    def is_shape(k: int) -> bool:  # "a V", "an X": letters that are shapes after an article
        w = toks[k].text
        return w in SHAPE_WORDS or (
            w in ("v", "x", "plus") and k > 0 and toks[k - 1].text in ("a", "an", "is", ":")
        )

    shapes = [k for k in range(len(toks)) if not doc.claimed[k] and is_shape(k)]
    marks: list[int] = []
    for s in shapes:  # the marker of each shape: back over filler words
        k = s - 1
        while k >= 0 and not doc.claimed[k] and not is_marker(k):
            if toks[k].text not in _ENUMERATION_FILLER and toks[k].src != "one":
                return
            k -= 1
        if k < 0 or doc.claimed[k] or (marks and k <= marks[-1]):
            return
        marks.append(k)
    if len(shapes) < 2 or not any(toks[k].src != "one" for k in marks):
        return  # "one ..., one ..., one ...": the enumeration words of find_misc_words
    count = 0
    for k in marks:
        t = toks[k]
        count = t.ordinal or (n if t.text == "last" else count + 1)
        if count != marks.index(k) + 1:
            return
    if count != len(marks) or count > n or ("last" in (toks[k].text for k in marks) and count != n):
        return
    if any(marks[0] <= m.a < shapes[-1] for m in f.mentions):
        return
    for k in marks:
        f.enum_markers.append(k)
        nxt = toks[k + 1] if k + 1 < len(toks) else None
        end = k + 2 if nxt is not None and (nxt.src == "one" or nxt.text in GROUP_NOUNS) else k + 1
        doc.claim(k, end)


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


def _sentence_of(doc: Doc) -> list[int]:
    """The sentence (split at . ; ! ?) of each token, from 0."""
    out, s = [], 0
    for t in doc.toks:
        out.append(s)
        s += t.text in (".", ";", "!", "?")
    return out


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
        sid = _sentence_of(doc)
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


#: Words after "car 1 and 2" that make the 2 a count ("2 of the drones", "2 on car 3").
_NOT_A_LIST_AFTER = frozenset("of on for around over with to at".split())
#: Words after a number that make it a count, not one more numbered target ("car 1 and car
#: 2, one V between them", "car 2, 8 drones").
_COUNTED_AFTER = frozenset("v vee drone drones uav uavs units birds".split())


def _in_a_vehicle(doc: Doc, k: int) -> bool:
    """ "(the) suspect (is) in the red car": a person noun placed in a vehicle named next."""
    if doc.toks[k].text not in ("suspect", "person", "driver", "man", "woman"):
        return False
    j = k + 1
    while doc.token(j) in ("is", "was", "'s", "now", "still"):
        j += 1
    if doc.token(j) not in ("in", "inside", "driving"):
        return False
    j += 1
    while doc.token(j) in ARTICLES:
        j += 1
    nxt = doc.token(j)
    return nxt is not None and (nxt in COLORS or nxt in VEHICLE_NOUNS)


def _numbered_list(doc: Doc, ctx: InterpretContext, f: Found, k: int, lenient: bool) -> int:
    """After a numbered name ending at token ``k`` ("car 1"), more numbers of the same noun
    joined by "and", "&" or "," ("car 1 and 2", "car 1, 2 & 3"): one mention each. Returns
    the token after the list."""
    prev = doc.toks[k - 1]
    if prev.num is None or k < 2:
        return k
    noun = doc.toks[k - 2].text
    while doc.text(k) in ("and", ",", "&") and doc.text(k + 1) is not None:
        t = doc.toks[k + 1]
        name = f.tg.seqs.get((noun, t.text)) if t.num is not None else None
        after = doc.token(k + 2)
        stop = after in UNIT_FACTOR or after in TARGET_NOUNS or after in _NOT_A_LIST_AFTER
        stop = stop or after in SHAPE_WORDS or after in _COUNTED_AFTER  # "car 2, one V ..."
        if name is None or stop:
            break
        read_mention(doc, ctx, f, k + 1, k + 2, [name], lenient)
        doc.claim(k, k + 1)
        k += 2
    return k


def _match_seq(doc: Doc, k: int, table) -> tuple[int, str] | None:
    for seq, name in table:
        L = len(seq)
        if k + L <= len(doc) and doc.free(k, k + L):
            if tuple(t.text for t in doc.toks[k : k + L]) == seq:
                return L, name
    return None


def _resolve_index(
    doc: Doc, ctx: InterpretContext, f: Found, noun: str, idx: int, members: list[str]
) -> str | None:
    if (noun, idx) in f.tg.by_index:
        return f.tg.by_index[(noun, idx)]
    if noun in GENERIC_NOUNS or (noun == "vehicle" and members):
        pool = list(ctx.target_names) if noun in GENERIC_NOUNS else members
        return pool[idx - 1] if 1 <= idx <= len(pool) else None
    return None


def _names_a_pair(doc: Doc, k: int) -> bool:
    """Tokens from ``k`` name two targets one by one ("the red car and the van", "the red
    and blue cars", "car 1 and car 3"), not a collective ("both cars", "both of them")."""
    j = k + 1 if doc.text(k) == "the" else k
    w = doc.text(j)
    if w is None:
        return False
    numbered = j + 1 < len(doc) and doc.toks[j + 1].num is not None and not is_plural(w)
    if not (w in COLORS or numbered or (doc.toks[j].num is None and w in VEHICLE_NOUNS)):
        return False
    return any(doc.text(i) == "and" for i in range(j + 1, min(len(doc), j + 5)))


def _quantifier(doc: Doc, ctx: InterpretContext, f: Found, k: int, lenient: bool) -> bool:
    """'all (the) (three) cars', 'all three', 'both', 'each car', 'all of them'."""
    q = doc.text(k)
    nxt = doc.text(k + 1)
    others_next = any(
        doc.toks[i].text in ("other", "others", "rest", "remaining")
        for i in range(k + 1, min(len(doc), k + 4))
    )
    kept = [
        m for m in f.mentions if not {doc.token(m.a - 1), doc.token(m.a - 2)} & {"not", "except"}
    ]
    if (
        q == "both"
        and len({n for m in kept for n in m.names}) == 2
        and (nxt is None or f.tg.members(singular(nxt)) is None)
        and not others_next  # "both of the other ones": not the two named before
    ):
        doc.claim(k, k + 1)  # "the red one and the van: follow both"
        return True
    if q == "both" and _names_a_pair(doc, k + 1):
        doc.claim(k, k + 1)  # "both the red car and the van": the pair it announces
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
    swarm = count == ctx.n_drones != len(ctx.target_names)
    if q == "all" and swarm and (nw is None or f.tg.members(singular(nw)) is None):
        f.drones.append(DroneCount(count, doc.words(k, j), k + 1, True))  # "all 24 on the
        doc.claim(k, j)  # blue car": the whole swarm, not 24 targets
        return True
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
        # "all three suspect", "all car together": a singular noun after "all" or a count
        loose = q == "all" and (count is not None or doc.text(j + 1) in ("together", "one", "1"))
        if nm is not None and (each or is_plural(nw) or q == "both" or loose):
            nm = f.tg.ordered(singular(nw), nm)
            if q == "both" and count is None:
                count = 2
            read_mention(
                doc, ctx, f, k, j + 1, nm, lenient, each=each, collective=not each, count=count
            )
            return True
    named = {n for m in f.mentions for n in m.names}
    swarm_said = any(t.text in DRONE_WORDS or t.text == "swarm" for t in doc.toks[:k])
    if q == "all" and nw == "them" and len(named) == 1 and swarm_said:
        doc.claim(k, j + 1)  # "the drones, they must follow the van, all of them": the drones
        return True
    if nw in ("them", "one") or (nw is None and count is None and j > k + 1):
        if q == "both" and count is None:
            count = 2
        prior = tuple(dict.fromkeys(n for m in f.mentions if not m.collective for n in m.names))
        them = prior if nw == "them" and len(prior) > 1 else ctx.target_names  # "each of them"
        tracked_them = nw == "them" and not prior and len(f.current_targets) > 1
        if tracked_them:  # "all of them higher", "follow both of them": the tracked groups
            read_mention(doc, ctx, f, k, j + 1, f.current_targets, lenient, each=each)
            return True
        read_mention(
            doc,
            ctx,
            f,
            k,
            j + 1 if nw else j,
            them,
            lenient,
            each=each,
            collective=not each,
            count=count,
        )
        return True
    if count is not None and (nw is None or nw not in DRONE_WORDS):
        read_mention(doc, ctx, f, k, j, ctx.target_names, lenient, collective=True, count=count)
        return True
    if q == "both" and (nw is None or nw not in DRONE_WORDS):
        read_mention(doc, ctx, f, k, k + 1, ctx.target_names, lenient, collective=True, count=2)
        return True
    if q == "all" and k > 0 and doc.toks[k - 1].text in TRACK_VERBS:
        read_mention(doc, ctx, f, k, k + 1, ctx.target_names, lenient, collective=True)
        return True
    return False

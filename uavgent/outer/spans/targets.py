"""Stage 3 finders for targets and groups: ids, labels, colours, vehicle words, ordinals,
quantifiers ("both", "all three", "the other two"), group references, corrections,
appositions and previews of a list. The structure words that say how the targets are
grouped (together, individually, the others, except, drop, swap, same, respectively, add,
merge) are read by :mod:`uavgent.outer.spans.structure`.
"""

from __future__ import annotations

from uavgent.intent import IntentError, InterpretContext
from uavgent.outer.lexicon import (
    ARTICLES,
    CLAUSE_PUNCT,
    COLORS,
    DRONE_WORDS,
    GENERIC_NOUNS,
    GROUP_NOUNS,
    GROUP_PLURALS,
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


#: Words between a mention and the ":" of its list ("each car gets its own shape: ...").
_OWN_SHAPE_WORDS = frozenset(
    "gets get has have is are its their own a an one different shape shapes formation "
    "formations pattern".split()
)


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

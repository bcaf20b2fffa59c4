"""Outer layer, stage 5: attachment.

Which formation, number of drones and targets belong together. The typed spans of a command
(:class:`~uavgent.outer.spans.Spans`) name targets, groups and formations; this stage
decides the groups they make:

* clause by clause (:func:`clause_assign`): "car 1 in a circle, car 2 in a square";
* as an enumeration (:func:`enumeration`): "one group a circle, one a square, one a cross"
  over the live groups in order;
* "respectively" / "in that order": formations to targets in order of mention;
* "together": the targets of a clause form one group (:func:`combined`);
* "N drones" counts to the group whose words share its clause (:func:`drone_attach`);
* group references ("group 2", "the second group") to the live groups of the swarm
  (:func:`live_groups`, :func:`ref_groups`), formations inherited from the current intent
  where the command does not change them (:func:`inherit`).

Groups are plain dicts ready for :class:`~uavgent.intent.GroupSpec` (``targets`` or
``all_targets``, ``formation``, ``drones``). Errors name the words at fault: a formation
attached to nothing, a group with two formations, a count of formations that does not match
the groups.

>>> from uavgent.intent import InterpretContext
>>> from uavgent.outer.spans import find_spans
>>> from uavgent.outer.tokens import tokenise
>>> ctx = InterpretContext(n_drones=24, target_names=("car1", "car2", "car3"))
>>> sp = find_spans(tokenise("car 1 in a circle, car 2 in a square", ctx), ctx)
>>> groups, _ = groups_from_mentions(sp, ctx, list(sp.mentions), None)
>>> [(g["targets"], g["formation"]) for g in groups]
[(['car1'], 'circle'), (['car2'], 'square')]
"""

from __future__ import annotations

import itertools
from dataclasses import replace

from uavgent.intent import Intent, IntentError, InterpretContext
from uavgent.outer.lexicon import ARTICLES, SHAPE_WORDS, TRACK_VERBS
from uavgent.outer.spans import (
    SEVERAL_NAMED,
    GroupMention,
    ShapeMention,
    Spans,
    TargetMention,
    distinct_shapes,
    only_shape,
)
from uavgent.outer.tokens import sentence_numbers, singular

__all__ = [
    "clause_assign",
    "combined",
    "drone_attach",
    "enum_groups",
    "enumerated_targets",
    "enumeration",
    "groups_from_mentions",
    "inherit",
    "live_groups",
    "one_shape",
    "ref_groups",
    "resolve_ref",
    "sentence_ids",
    "track_groups",
]


def live_groups(ctx: InterpretContext, cur: Intent | None) -> list[tuple[str, ...]]:
    if ctx.current_groups:
        return [tuple(g) for g in ctx.current_groups]
    if cur is not None and cur.groups and not any(g.all_targets for g in cur.groups):
        return [tuple(g.targets) for g in cur.groups]
    return [(n,) for n in ctx.target_names]


_EVERY = frozenset(("each", "every"))


def enumeration(sp: Spans, ctx: InterpretContext) -> list[ShapeMention] | None:
    """'one group forms a circle, one a square, and one a cross' -> shapes in order; also
    'for the three groups: circle, square and cross, in that order' (no target named)."""
    refs = sp.group_refs  # "each group its own shape: circle, square, cross": all groups
    every = len(refs) == 1 and refs[0].index is None and refs[0].words.split()[0] in _EVERY
    own = every and any(t.text == "own" for t in sp.tokens)
    if (
        (sp.respectively or own)
        and len(sp.shapes) >= 2
        and (not refs or every)
        and all(m.collective for m in sp.mentions)
        and (sp.group_count is not None or any(t.text in ("groups", "group") for t in sp.tokens))
    ):
        return list(sp.shapes)
    if len(sp.shapes) < 2 or not sp.enum_markers or sp.group_refs:
        return None
    first = sp.enum_markers[0]
    listed = enumerated_targets(sp)
    if listed is None and any(not (m.collective or m.each) for m in sp.mentions):
        return None  # 'each car gets ...', 'the three cars: ...' stand for every target
    if len(sp.enum_markers) < 2:
        return None
    if first > sp.shapes[0].k:  # "circle for one group, square for the next, cross for the last"
        marks, shapes = sp.enum_markers, sp.shapes
        after = [*(s.k for s in shapes[1:]), len(sp.tokens)]
        if len(marks) == len(shapes) and all(
            sh.k < mk < nxt for sh, mk, nxt in zip(shapes, marks, after, strict=True)
        ):
            return list(shapes)
        return None
    bounds = [*sp.enum_markers, len(sp.tokens)]
    out: list[ShapeMention] = []
    for lo, hi in itertools.pairwise(bounds):
        seg = [s for s in sp.shapes if lo <= s.k < hi]
        only_shape(seg, "one group is given several formations")
        if seg:
            out.append(seg[0])
    return out


def enumerated_targets(sp: Spans) -> list[tuple[str, ...]] | None:
    """The targets an enumeration counts when they are named one by one before it ("track
    the red and blue cars, 1st in a circle, 2nd in a square"): one group each in the order
    named; None when no such list precedes it."""
    if not sp.enum_markers or not sp.mentions:
        return None
    if any(m.collective or m.each or m.a > sp.enum_markers[0] for m in sp.mentions):
        return None
    names = [n for m in sp.mentions for n in m.names]
    return [(n,) for n in dict.fromkeys(names)] if len(names) > 1 else None


def clause_assign(sp: Spans, ctx: InterpretContext, subjects: list) -> dict[int, ShapeMention]:
    """Attach shapes to subjects (mentions / group refs) clause by clause."""
    by_clause: dict[int, tuple[list[int], list[ShapeMention]]] = {}
    for i, s in enumerate(subjects):
        by_clause.setdefault(sp.clause[s.a], ([], []))[0].append(i)
    for sh in sp.shapes:
        by_clause.setdefault(sp.clause[sh.k], ([], []))[1].append(sh)
    assign: dict[int, ShapeMention] = {}
    pending: list[int] = []
    lead: ShapeMention | None = None  # a shape named before its targets ("squares on ...")
    for c in sorted(by_clause):
        subs, shs = by_clause[c]
        only_shape(shs, "several formations for the same group(s)")
        if not shs and subs and lead is not None and not pending and _joined(sp, c):
            for i in subs:  # "squares on the red car and the van": the van's too
                assign[i] = lead
            continue
        lead = shs[0] if shs and subs and shs[0].k < min(subjects[i].a for i in subs) else None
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


def _joined(sp: Spans, c: int) -> bool:
    """Clause ``c`` continues a list with "and" ("..., and car 3", "... and the van")."""
    first = next((k for k, cl in enumerate(sp.clause) if cl == c), None)
    if first is None:
        return False
    words = [sp.tokens[k].text for k in range(max(0, first - 1), min(len(sp.tokens), first + 1))]
    return "and" in words and "," not in words


def resolve_ref(ref: GroupMention, live: list[tuple[str, ...]]) -> list[int]:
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


def drone_attach(
    sp: Spans, ctx: InterpretContext, groups: list[dict], sources: list[list[int]]
) -> None:
    """Attach 'N drones' counts to the groups whose source tokens share its clause."""
    for n, words, pos, is_all, each in sp.drones:
        if is_all:  # "circle on car 1 with all 24 drones and a square on car 2": on that
            hits = _clause_hits(sp, sources, pos)  # group (refused by the count check)
            for i in hits if 0 < len(hits) < len(groups) else ():
                groups[i]["drones"] = n
            continue
        whole = n == ctx.n_drones and len(sp.drones) == 1 and not each
        if whole and ((sp.even and len(groups) > 1) or not groups):
            continue  # "split 24 drones equally over the red and blue cars", "the eight
            # drones search the lake": the whole swarm
        if each:  # "8 drones each on all three cars": every group
            for g in groups:
                g["drones"] = n
            if n * len(groups) < ctx.n_drones:
                raise IntentError(
                    f"{words!r}: {len(groups)} groups of {n} leave "
                    f"{ctx.n_drones - n * len(groups)} of the {ctx.n_drones} drones without a "
                    "group; say how many drones the others get",
                    [words],
                )
            continue
        hits = _clause_hits(sp, sources, pos)
        if not hits:  # "car2: cube (8 drones).": the one group named in its sentence
            hits = _sentence_group(sp, sources, pos)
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
        if len(hits) == 1 and len(groups) > 1:
            _refuse_listed_count(sp, sources[hits[0]], words)
        for i in hits:
            groups[i]["drones"] = n


def _clause_hits(sp: Spans, sources: list[list[int]], pos: int) -> list[int]:
    """The groups whose source tokens share the clause of token ``pos``."""
    c = sp.clause[pos]
    return [i for i, src in enumerate(sources) if any(sp.clause[s] == c for s in src)]


def sentence_ids(sp: Spans, marks: tuple[str, ...] = (".", "!", "?")) -> list[int]:
    """The sentence (or part, split at ``marks``) of each token of ``sp``, from 0."""
    return sentence_numbers(sp.tokens, marks)


def _sentence_group(sp: Spans, sources: list[list[int]], pos: int) -> list[int]:
    """The only group whose target is named in the sentence of token ``pos`` before it."""
    sid = sentence_ids(sp, (".", "!", "?", ";"))
    hits = [i for i, src in enumerate(sources) if any(sid[s] == sid[pos] and s < pos for s in src)]
    return hits if len(hits) == 1 else []


def _refuse_listed_count(sp: Spans, source: list[int], words: str) -> None:
    """ "Track car 1 and car 2 with 12 drones": 12 for both together, or each? (the count
    follows a list of targets, not one)."""
    c = {sp.clause[s] for s in source}
    starts = [s for s in source if sp.clause[s] in c]
    for s0 in starts:
        k = s0 - 1
        if k > 0 and sp.tokens[k].text == "and" and any(m.b == k for m in sp.mentions):
            raise IntentError(
                f"{words!r} after a list of targets: for all of them together or for each? "
                "say '12 drones each' or give each target its count",
                [words],
            )


def _interleaved(sp: Spans, mentions: list[TargetMention]) -> dict[int, ShapeMention]:
    """ "car1 circle car2 square car3 cross": each target directly followed by its formation
    (at most one word between), with no punctuation to split the clauses."""
    shapes = sorted(sp.shapes, key=lambda sh: sh.k)
    if len(mentions) != len(shapes) or len(mentions) < 2:
        return {}
    out = {}
    for i, (m, sh) in enumerate(zip(mentions, shapes, strict=True)):
        nxt = mentions[i + 1].a if i + 1 < len(mentions) else len(sp.tokens)
        if not (m.b <= sh.k <= m.b + 2 and sh.k < nxt):
            return {}
        out[i] = sh
    return out


#: Verbs that open a clause giving one target its formation ("and circle the van", "and put
#: a square around the blue car").
_LOCAL_SHAPE_VERBS = frozenset(
    "put give make form place set circle encircle surround ring box use fly".split()
)


def _outside_local_shape(sp: Spans, mentions: list[TargetMention]) -> set[int]:
    """Mentions outside the clause of the one formation said for another target only ("Track
    the red car and circle the van": the red car keeps the default)."""
    if len(sp.shapes) != 1 or len(mentions) < 2:
        return set()
    sh = sp.shapes[0]
    if _plural_shape(sp, sh):  # "put triangles on cars 1 and 2": every target listed
        return set()
    c = sp.clause[sh.k]
    inside = [i for i, m in enumerate(mentions) if sp.clause[m.a] == c]
    if not inside or len(inside) == len(mentions):
        return set()
    ks = [k for k, x in enumerate(sp.clause) if x == c]
    first = next((sp.tokens[k].text for k in ks if sp.tokens[k].text not in ("and", ",")), "")
    words = {sp.tokens[k].text for k in ks}
    earlier = {n for i, m in enumerate(mentions) if i not in inside for n in m.names}
    repeated = any(set(mentions[i].names) <= earlier for i in inside)
    own_order = any(  # "... in a circle and follow the others": an order of their own
        sp.tokens[k].text in TRACK_VERBS
        for i, m in enumerate(mentions)
        if i not in inside and m.a > sh.k
        for k in range(max(0, m.a - 3), m.a)
        if sp.clause[k] == sp.clause[m.a]
    )
    if first in _LOCAL_SHAPE_VERBS or "only" in words or repeated or own_order:
        local = {n for j in inside for n in mentions[j].names}
        return {  # a target listed after the formation's own ("... on car 1 and 2") shares it
            i
            for i, m in enumerate(mentions)
            if i not in inside
            and not set(m.names) & local
            and not (m.a > sh.k and _word_before(sp, m.a) in ("and", ",") and _listed(sp, m))
        }
    return set()


def _listed(sp: Spans, m: TargetMention) -> bool:
    """``m`` is in a list of bare targets ("..., the blue car and the van"): its clause holds
    nothing but it and list words."""
    c = sp.clause[m.a]
    free = set(sp.unclaimed)
    words = {
        sp.tokens[k].text
        for k, x in enumerate(sp.clause)
        if x == c and not m.a <= k < m.b and (k in free or sp.tokens[k].text in (",", "and"))
    }
    return words <= {"and", ",", "with", *ARTICLES}  # "... and the blue car with the other half"


def _word_before(sp: Spans, k: int) -> str | None:
    """The word before token ``k`` and its articles ("and" in "... and the blue car")."""
    j = k - 1
    while j >= 0 and sp.tokens[j].text in ARTICLES:
        j -= 1
    return sp.tokens[j].text if j >= 0 else None


def _outside_shaped_sentences(sp: Spans, mentions: list[TargetMention]) -> set[int]:
    """Mentions in a sentence without a formation while every formation is said in a
    sentence with its own targets ("Track the van. Last, the red car in a V.": the van
    keeps the default)."""
    sid = sentence_ids(sp)
    shaped = {sid[sh.k] for sh in sp.shapes}
    named = {sid[m.a] for m in mentions}
    if not shaped or not shaped <= named:
        return set()
    back = {"both", "all", "them", "everyone", "they", "each"}  # "..., both in a circle"
    if any(sid[k] in shaped and t.text in back for k, t in enumerate(sp.tokens)):
        return set()
    if any(m.collective and sid[m.a] in shaped for m in mentions):
        return set()
    in_shaped = {n for m in mentions if sid[m.a] in shaped for n in m.names}
    return {
        i for i, m in enumerate(mentions) if sid[m.a] not in shaped and not set(m.names) & in_shaped
    }


def _without_announcements(sp: Spans, mentions: list[TargetMention]) -> list[TargetMention]:
    """ "Follow car 2 and car 3? Car 2 in a circle and car 3 in a square.": the targets are
    listed once without formations, then again each with its formation; the first list
    only announces them (dropped). Only when both lists name exactly the same targets."""
    shaped = {sp.clause[sh.k] for sh in sp.shapes}
    split = next((i for i, m in enumerate(mentions) if sp.clause[m.a] in shaped), None)
    if not split:
        return mentions
    first, rest = mentions[:split], mentions[split:]
    names = {n for m in first for n in m.names}
    if names == {n for m in rest for n in m.names} and len(names) > 1:
        return rest
    return mentions


def groups_from_mentions(
    sp: Spans, ctx: InterpretContext, mentions: list[TargetMention], default: str | None
) -> tuple[list[dict], list[list[int]]]:
    """Fresh groups (one per target, or one collective) with formations."""
    if not mentions:
        return [], []
    distinct = distinct_shapes(sp.shapes)
    words = {t.text for t in sp.tokens}
    together = sp.together or bool(words & {"one", "1", "single"})
    shared = words & {"between", "among", "amongst", "across"} or {"equal", "numbers"} <= words
    if sp.individually or (sp.even and shared and not together):  # "split the drones evenly
        mentions = [replace(m, collective=False, all_targets=False) for m in mentions]  # among"
    if len(distinct) > 1:
        mentions = _without_announcements(sp, mentions)
    names_in_order = list(dict.fromkeys(n for m in mentions for n in m.names))
    if sp.respectively and len(sp.shapes) > 1:
        if len(sp.shapes) != len(names_in_order):
            raise IntentError(
                f"{len(sp.shapes)} formations for {len(names_in_order)} targets "
                f"({', '.join(names_in_order)})",
                [sh.words for sh in sp.shapes],
            )
        groups = [
            {"targets": [n], "formation": sh.shape}
            for n, sh in zip(names_in_order, sp.shapes, strict=True)
        ]
        return groups, [[m.a] for m in mentions for _ in m.names][: len(groups)]
    if len(distinct) > 1:  # "... the blue car: a cube. Track all three.": a summary
        named = {n for m in mentions if not m.collective for n in m.names}
        shaped = {sp.clause[sh.k] for sh in sp.shapes}
        mentions = [
            m
            for m in mentions
            if not (m.collective and set(m.names) <= named and sp.clause[m.a] not in shaped)
        ]
    if len(distinct) <= 1 and not (sp.together and sp.individually and len(sp.shapes) > 1):
        shape_of = {i: None for i in range(len(mentions))}
        assigned: dict[int, ShapeMention] = {}
    else:
        assigned = _interleaved(sp, mentions) or clause_assign(sp, ctx, mentions)
        shape_of = {i: sh.shape for i, sh in assigned.items()}
    single = distinct[0] if len(distinct) == 1 else default
    if sp.together:
        return combined(sp, ctx, mentions, assigned, single)
    collective = [m for m in mentions if m.collective]
    plural = any(_plural_shape(sp, sh) for sh in sp.shapes)
    if collective and len(distinct) <= 1 and plural:  # "both cars in circles": one each
        names = tuple(dict.fromkeys(n for m in mentions for n in m.names))
        return [{"targets": [n], "formation": single} for n in names], [
            [m.a for m in mentions if n in m.names] for n in names
        ]
    if collective and len(distinct) <= 1:
        names = tuple(dict.fromkeys(n for m in mentions for n in m.names))
        if set(names) == set(ctx.target_names):
            return [{"all_targets": True, "formation": single}], [[m.a for m in mentions]]
        return [{"targets": list(names), "formation": single}], [[m.a for m in mentions]]
    groups: dict[str, dict] = {}
    sources: dict[str, list[int]] = {}
    elsewhere = _outside_shaped_sentences(sp, mentions) | _outside_local_shape(sp, mentions)
    for i, m in enumerate(mentions):
        shape = shape_of.get(i) or (default or "grid" if i in elsewhere else single)
        for name in m.names:
            g = groups.get(name)
            if g is not None and g["formation"] != shape:
                raise IntentError(
                    f"{name} is given two formations ({g['formation']}, {shape})", [m.words]
                )
            groups[name] = {"targets": [name], "formation": shape}
            sources.setdefault(name, []).append(m.a)
    return list(groups.values()), list(sources.values())


def _plural_shape(sp: Spans, sh: ShapeMention) -> bool:
    """The formation word is a plural ("circles", "crosses"): one formation per target."""
    w = sp.tokens[sh.k].text
    return w != singular(w) and w in SHAPE_WORDS


def combined(
    sp: Spans,
    ctx: InterpretContext,
    mentions: list[TargetMention],
    assigned: dict[int, ShapeMention],
    single: str | None,
) -> tuple[list[dict], list[list[int]]]:
    """Groups when 'together' combines targets: the mentions that share a shape in a
    'together' clause (or all of them, with one shape) form one group."""
    by_shape: dict[int, list[int]] = {}
    for i in range(len(mentions)):
        sh = assigned.get(i)
        key = id(sh) if sh is not None else -1
        by_shape.setdefault(key, []).append(i)
    groups, sources = [], []
    for key, idx in by_shape.items():
        sh = assigned.get(idx[0])
        clauses = {sp.clause[mentions[i].a] for i in idx}
        if sh is not None:
            clauses.add(sp.clause[sh.k])
        names = list(dict.fromkeys(n for i in idx for n in mentions[i].names))
        shape = sh.shape if sh is not None else single
        if clauses & sp.together or (key == -1 and len(by_shape) == 1):
            if set(names) == set(ctx.target_names) and len(by_shape) == 1:
                groups.append({"all_targets": True, "formation": shape})
            else:
                groups.append({"targets": names, "formation": shape})
            sources.append([mentions[i].a for i in idx])
        else:
            for n in names:
                groups.append({"targets": [n], "formation": shape})
                sources.append([mentions[i].a for i in idx if n in mentions[i].names])
    return groups, sources


def track_groups(
    sp: Spans, ctx: InterpretContext, cur: Intent | None, mentions: list[TargetMention]
) -> list[dict]:
    """Groups of a fresh command; ``cur`` only serves 'track them' (no target named)."""
    enum = enumeration(sp, ctx)
    if enum is not None:
        live = enumerated_targets(sp) or live_groups(ctx, None)
        ordinals = bool(sp.enum_markers) and all(
            sp.tokens[k].ordinal is not None for k in sp.enum_markers
        )
        if ordinals and len(enum) < len(live):  # "the first one in a circle, the second in a
            live = live[: len(enum)]  # line": the first two targets
        return enum_groups(sp, ctx, enum, live, None)
    if sp.group_refs:
        return ref_groups(sp, ctx, live_groups(ctx, cur), None, mentions, edit=False)
    if mentions:
        groups, sources = groups_from_mentions(sp, ctx, mentions, None)
        drone_attach(sp, ctx, groups, sources)
        return groups
    names = ctx.target_names
    if not names:
        verb = track_words(sp, ctx)
        raise IntentError("there are no targets to track in this scenario", [verb])
    shape = one_shape(sp, ctx)
    if len(names) == 1:
        groups = [{"targets": [names[0]], "formation": shape}]
    elif cur is not None and cur.groups and sp.together:  # "track them together": one group
        flown = tuple(n for g in cur.groups for n in g.target_names(names))
        whole = set(flown) == set(names)
        groups = [
            {"all_targets": True, "formation": shape or cur.formation}
            if whole
            else {"targets": list(flown), "formation": shape or cur.formation}
        ]
    elif cur is not None and cur.groups and sp.individually:  # "follow them individually"
        groups = [
            {"targets": [n], "formation": shape or g.formation}
            for g in cur.groups
            for n in g.target_names(names)
        ]
    elif cur is not None and cur.groups:
        groups = [{**g.model_dump(), "formation": shape or g.formation} for g in cur.groups]
    else:
        verb = track_words(sp, ctx)
        raise IntentError(
            f"which target(s)? known targets: {', '.join(names)} (or say 'all the targets')",
            [verb],
        )
    drone_attach(sp, ctx, groups, [[0]] * len(groups))
    return groups


def track_words(sp: Spans, ctx: InterpretContext) -> str:
    if sp.track_k:
        return sp.tokens[sp.track_k[0]].src
    if sp.resume is not None:
        return sp.words(sp.resume[0], sp.resume[1])
    return "track"


def inherit(
    ctx: InterpretContext, cur: Intent | None, names: tuple[str, ...]
) -> tuple[str | None, int | None]:
    if cur is None:
        return None, None
    alln = ctx.target_names
    for g in cur.groups:
        gn = g.target_names(alln)
        if names and set(names) <= set(gn):
            return g.formation, (g.drones if set(gn) == set(names) else None)
    for g in cur.groups:
        if names and names[0] in g.target_names(alln):
            return g.formation, None
    return cur.formation, None


def enum_groups(
    sp: Spans, ctx: InterpretContext, enum: list[ShapeMention], live, cur: Intent | None
) -> list[dict]:
    if len(enum) != len(live):
        raise IntentError(
            f"{len(enum)} formations given for {len(live)} groups "
            f"({'; '.join(','.join(g) for g in live) or 'none'})",
            [s.words for s in enum],
        )
    groups = []
    for s, names in zip(enum, live, strict=True):
        _, drones = inherit(ctx, cur, names)
        groups.append({"targets": list(names), "formation": s.shape, "drones": drones})
    drone_attach(sp, ctx, groups, [[s.k] for s in enum])
    return groups


def _tracked(ctx: InterpretContext, cur: Intent | None) -> set[str] | None:
    """The targets ``cur`` tracks (None when it tracks nothing)."""
    if cur is None or not cur.groups:
        return None
    return {n for g in cur.groups for n in g.target_names(ctx.target_names)}


def ref_groups(sp: Spans, ctx: InterpretContext, live, cur, mentions, *, edit: bool) -> list[dict]:
    shaped = {sp.clause[sh.k] for sh in sp.shapes}
    if sp.group_refs:  # "suspects split. group one circle, ...": context, not a subject
        mentions = [m for m in mentions if not (m.collective and sp.clause[m.a] not in shaped)]
    subjects = [*sp.group_refs, *mentions]
    subjects.sort(key=lambda s: s.a)
    distinct = distinct_shapes(sp.shapes)
    if len(distinct) == 1:
        assign = {i: sp.shapes[0] for i in range(len(subjects))}
    elif sp.respectively and len(sp.shapes) == len(subjects):  # "groups 1, 2 and 3: ..."
        assign = dict(enumerate(sp.shapes))
    elif len(distinct) > 1:
        assign = clause_assign(sp, ctx, subjects)
    else:
        assign = {}
    # start from the live groups with inherited formations (edits) or nothing (fresh)
    slots: dict[int, dict] = {}
    srcs: dict[int, list[int]] = {}
    if edit:  # the groups flown now (a live group whose target is not tracked stays out)
        tracked = _tracked(ctx, cur)
        for i, names in enumerate(live):
            if tracked is not None and not set(names) & tracked:
                continue
            form, drones = inherit(ctx, cur, names)
            slots[i] = {"targets": list(names), "formation": form, "drones": drones}
            srcs[i] = []
    extra: list[dict] = []
    extra_src: list[list[int]] = []
    for i, s in enumerate(subjects):
        shape = assign[i].shape if i in assign else None
        if isinstance(s, GroupMention):
            idxs = resolve_ref(s, live)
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
                form, drones = inherit(ctx, cur, live[j])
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
    joined = [j for j in order if srcs[j]] if sp.together and len(distinct) <= 1 else []
    if sp.together and len(distinct) > 1:  # "group one and group three make together one
        part = sentence_ids(sp, (".", "!", "?", ";", ","))
        with_together = {part[k] for k in range(len(part)) if sp.clause[k] in sp.together}
        joined = [  # circle, group two a square": the groups in the part that says it
            j for j in order if any(part[a] in with_together for a in srcs[j])
        ]
        if len({slots[j]["formation"] for j in joined}) != 1:
            joined = []
    if len(joined) > 1:  # "groups 1 and 3 together in a circle": one group over both
        first = slots[joined[0]]
        first["targets"] = [n for j in joined for n in slots[j]["targets"]]
        first["drones"] = None
        if sp.shapes and len(distinct) <= 1:
            first["formation"] = sp.shapes[0].shape
        srcs[joined[0]] = [a for j in joined for a in srcs[j]]
        order = [j for j in order if j not in joined[1:]]
    groups = [{k: v for k, v in slots[j].items() if k != "_set"} for j in order] + extra
    sources = [srcs[j] for j in order] + extra_src
    drone_attach(sp, ctx, groups, sources)
    return groups


# --------------------------------------------------------------- intents


def one_shape(sp: Spans, ctx: InterpretContext) -> str | None:
    """The single formation named (None if none); several distinct -> IntentError."""
    return only_shape(sp.shapes, f"{SEVERAL_NAMED} (e.g. 'car 1 in a circle, car 2 in a square')")

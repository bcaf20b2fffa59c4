"""Outer layer, stage 6: composition against the current intent.

:func:`compose` turns a command's typed, attached spans into an :class:`~uavgent.intent.Intent`,
deciding in this order:

* **merge** ("merge back into a single circle over all three") and **add** ("add the blue
  car too") edit the current tracking groups;
* **drop / swap / same** ("drop car 3", "swap the formations of groups 1 and 3", "the same
  formation") are edits and need a current intent;
* a **stop** phrase ("stop", "hold position", "stop tracking car 2") with no new mode verb:
  stationary and holding, groups kept (or only the named target dropped);
* a **resume** phrase ("resume", "track them again") restores track or search mode;
* a **mode verb** (track / search words) gives a FRESH intent from defaults;
* otherwise, with a current intent, an **edit**: the current intent with only what the
  command mentions changed; an edit that changes nothing is refused;
* otherwise (no current intent): edit words are refused (nothing to edit), target
  mentions give a track command, parameters alone a stationary one.

Parameters are composed here too: spacing (absolute, relative, factor), altitude (absolute
or relative, within the context's band), the formation size, the search region (explicit
coordinates beat a named region; shift and expansion), the search target and the formation
on detection. The result is checked in its context (:func:`~uavgent.intent.require_valid`).

>>> from uavgent.intent import InterpretContext
>>> from uavgent.outer.spans import find_spans
>>> from uavgent.outer.tokens import tokenise
>>> ctx = InterpretContext(n_drones=24, target_names=("car1", "car2", "car3"))
>>> first = compose(find_spans(tokenise("follow car 2 in a V", ctx), ctx), ctx, None)
>>> edit = compose(find_spans(tokenise("now a circle", ctx), ctx), ctx, first)
>>> edit.mode, [(g.targets, g.formation) for g in edit.groups]
('track', [(['car2'], 'circle')])
"""

from __future__ import annotations

import itertools
import re
from collections.abc import Sequence
from dataclasses import replace

from pydantic import ValidationError

from uavgent.intent import (
    Intent,
    IntentError,
    InterpretContext,
    altitude_problem,
    require_valid,
    spacing_problem,
)
from uavgent.outer.attach import (
    drone_attach,
    enum_groups,
    enumerated_targets,
    enumeration,
    groups_from_mentions,
    inherit,
    live_groups,
    one_shape,
    ref_groups,
    resolve_ref,
    sentence_ids,
    track_groups,
)
from uavgent.outer.checks import (
    refuse_addressed_group,
    refuse_bounds,
    refuse_negated_passive,
    refuse_questions,
    refuse_region_words,
    without_background,
)
from uavgent.outer.lexicon import (
    AREA_VERBS,
    ARTICLES,
    CLAUSE_PUNCT,
    KNOWN_WORDS,
    SHAPE_WORDS,
    TRACK_VERBS,
)
from uavgent.outer.search import (
    composed_region,
    refuse_search_pattern_shape,
    region_alone,
    search_target,
    shaped_the_found,
)
from uavgent.outer.spans import (
    SEVERAL_NAMED,
    SEVERAL_ON_DETECT,
    GroupMention,
    Length,
    Spans,
    TargetMention,
    only_shape,
)
from uavgent.outer.spans.mentions import Phrase

__all__ = ["compose"]


def compose(sp: Spans, ctx: InterpretContext, cur: Intent | None) -> Intent:
    refuse_questions(sp)
    refuse_region_words(sp, ctx)
    refuse_negated_passive(sp)
    refuse_addressed_group(sp)
    sp = without_background(sp)
    refuse_bounds(sp)
    fresh = "search" if sp.search_k else ("track" if sp.track_k else None)
    whole_swarm = _RX_WHOLE_SWARM_ONTO.search(sp.prepared) is not None and _new_order(sp)
    if fresh is None and sp.mentions and _new_order(sp):
        fresh = "track"  # "new job: the white van, square, 25 m up": not an edit
    only = cur is not None and cur.mode == "track" and fresh is None and _only_these(sp)
    if only:  # "only the blue car now, and as a circle": those targets, the settings kept
        fresh, whole_swarm = "track", True
    finds = all(sp.tokens[k].text in ("find", "locate", "spot") for k in sp.search_k)
    if fresh == "search" and sp.track_k and finds and not sp.regions and sp.mentions:
        fresh = "track"  # "find the red car and follow it": a tracking order
    if fresh is None and sp.search_noun and sp.regions and not sp.track_k:
        fresh = "search"  # "search zone is x from 0 to 100, ...": a search order
    covers = any(t.text in AREA_VERBS for t in sp.tokens)
    if fresh is None and covers and sp.regions and not (sp.track_k or sp.mentions):
        fresh = "search"  # "cover a square 80 m on a side centred at (200, 100)"
    if fresh == "search" and not sp.regions and cur is not None and cur.mode == "search":
        fresh = None  # "fly the search at 15 m": an edit of the search in force
    held_search = cur is not None and cur.mode == "stationary" and cur.search_region is not None
    later = {t.text for t in sp.tokens} & _LATER_WORDS
    if fresh == "search" and not sp.regions and held_search and sp.stop is None and not later:
        fresh = None  # "carry on with the search" after "stop and hover": that search again
        k = sp.search_k[0]
        sp = replace(sp, resume=Phrase(k, k + 1, "search"))
    also = next(
        (
            t.text
            for t in sp.tokens
            if t.text in ("also", "too", "additionally", "add", "plus", "include")
        ),
        "as well" if " as well" in f" {sp.prepared}" else None,
    )
    if also and sp.regions and cur is not None and cur.mode == "search" and fresh != "track":
        raise IntentError(
            f"{also!r}: a search covers one region at a time; give one region that covers "
            "both, or say which one replaces the other",
            [also],
        )
    if sp.reshaped is not None and (cur is None or cur.mode == "stationary" or fresh is not None):
        w = sp.reshaped.words
        raise IntentError(f"{w!r}: no {sp.reshaped.shape} is being flown to change", [w])
    said = {t.text for t in sp.tokens}
    several_flown = (  # an order over every group flown, naming none
        not sp.mentions
        and not sp.group_refs
        and fresh is None
        and cur is not None
        and cur.mode == "track"
        and len(cur.groups) > 1
    )
    all_in_one = several_flown and (  # merged: "one big circle", "a single circle",
        _one_shape_word(sp)  # "all in one circle", "together in a circle" (not "... each")
        or (
            sp.together
            and not said & {"each", "per", "apiece"}
            and (bool(said & {"all", "everyone", "everybody"}) or not sp.edit_words)
        )
    )
    joined = _joins_shape(sp, ctx, cur)
    if joined is not None:  # "the van joins that circle now"
        return require_valid(joined, ctx)
    if (sp.merge or all_in_one) and sp.stop is None:
        if all_in_one and not sp.merge:
            sp = replace(sp, merge=sp.words(0, len(sp.tokens)))
        return require_valid(_merged(sp, ctx, cur), ctx)
    if (
        sp.add
        and "same" not in sp.add
        and cur is None
        and fresh is None
        and len(sp.mentions) == 1
        and not sp.shapes
    ):
        w = sp.add  # "the van too", "and the van" as a first command: added to what?
        raise IntentError(f"{w!r}: nothing is being tracked to add to; give the whole order", [w])
    if sp.add and "same" in sp.add and (cur is None or cur.mode != "track"):
        raise IntentError(f"{sp.add!r}: no formation is being flown to do the same", [sp.add])
    if sp.add and cur is not None and cur.mode == "track" and sp.stop is None:
        return require_valid(_added(sp, ctx, cur), ctx)
    if sp.add and cur is not None and cur.mode == "stationary" and sp.mentions and fresh is None:
        w = sp.add  # after a stop: "add car 2" would silently replace the held groups
        raise IntentError(
            f"{w!r}: nothing is being tracked (the swarm holds); say 'resume' or give the "
            "whole order ('track car 1 and car 2')",
            [w],
        )
    # a target left out of a first order ("car 1: don't bother") is just not in it
    left_out = cur is None and sp.dropped and sp.mentions and not sp.swap
    edit_only = (sp.dropped and not left_out) or sp.swap or sp.dropped_shapes
    # "resume, same as before": the resume says what changes, "same" confirms the rest
    same_edit = sp.same and sp.resume is None and not (fresh == "track" and sp.mentions)
    if (edit_only or same_edit) and sp.stop is None:
        if cur is None:
            w = sp.swap or sp.same or sp.dropped[0].words
            raise IntentError(f"{w!r}: there is no current intent to change", [w])
        if not (fresh == "search" and cur.mode != "search"):
            held = _unheld(cur) if _retracks(sp) else cur
            return require_valid(_edit(sp, ctx, held, resumed=held is not cur), ctx)
    other = re.search(r"\bthe other (?:one|1)\b", sp.prepared)
    if other is not None and not sp.mentions and enumeration(sp, ctx) is None:
        w = other.group(0)  # "the other one gets a square" with nothing named: which one?
        raise IntentError(f"{w!r}: which target? name it", [w])
    if (
        sp.stop is not None
        and sp.resume is not None
        and 0 <= sp.resume[0] - sp.stop[1] <= 1
        and sp.tokens[sp.stop[1]].text in ("and", ",")
    ):
        w = sp.words(sp.stop[0], sp.resume[1])  # "stop and keep following the red car"
        raise IntentError(f"{w!r}: stop, or keep going? give one order", [w])
    if sp.stop is not None and fresh is None:
        intent = _stopped(sp, ctx, cur)
    elif sp.resume is not None and fresh is None:
        later = {t.text for t in sp.tokens} & _LATER_WORDS
        if later:  # "continue the search later", "resume the search after refuelling"
            w = sorted(later)[0]
            raise IntentError(f"{w!r}: give the order when it is to happen", [w])
        if cur is None:
            if sp.resume[2] is None:
                w = sp.words(sp.resume[0], sp.resume[1])
                raise IntentError(f"{w!r}: there is no current intent to resume", [w])
            intent = _fresh(sp, ctx, cur, sp.resume[2])
        else:
            intent = _resumed(sp, ctx, cur)
    elif fresh is not None:  # "every drone onto the blue car": the settings stay
        held = _unheld(cur) if fresh == "track" else cur
        model = _copied_from(sp) if fresh == "track" and held is not None else None
        if model is not None:  # "follow the van, same as car 1": car 1's formation, not car 1
            flown = {n for g in held.groups for n in g.target_names(ctx.target_names)}
            if not set(model.names) <= flown:
                w = model.words
                raise IntentError(f"{w!r} is not being tracked (same as what?)", [w])
            sp = replace(sp, mentions=tuple(m for m in sp.mentions if m is not model))
        intent = _fresh(sp, ctx, held, fresh, keep=whole_swarm and held is not None)
        if model is not None and not sp.shapes:
            form = inherit(ctx, held, tuple(model.names))[0]
            groups = [{**g.model_dump(), "formation": form} for g in intent.groups]
            intent = _make(sp, ctx, **{**intent.model_dump(), "groups": groups, "formation": form})
    elif cur is not None and _retracks(sp) and _unheld(cur) is not cur:
        if sp.mentions and not sp.add and not sp.group_refs:  # "now the van, in a V": those
            intent = _fresh(sp, ctx, _unheld(cur), "track", keep=True)
        else:
            intent = _edit(sp, ctx, _unheld(cur), resumed=True)  # "back on them" after a stop
    elif cur is not None and (shaped := shaped_the_found(sp, ctx, cur)) is not None:
        intent = _fresh(shaped, ctx, cur, "track", keep=True)  # "got him, circle him now"
    elif cur is not None:
        intent = _edit(sp, ctx, cur)
    else:
        changes = (
            *sp.group_refs,
            *sp.alt_rel,
            *sp.alt_factor,
            *sp.spacing_rel,
            *sp.spacing_factor,
        )
        # "make the drones form a line and hover": with nothing flying, "make" creates
        made = [w for w in sp.edit_words if not (w == "make" and sp.shapes)]
        if len(sp.group_refs) > 1 or enumeration(sp, ctx) is not None:  # "now, one group a circle,
            made = [w for w in made if w not in ("now", "reform")]  # ...": with nothing
            # flying, only a time ("reform. group one a ring, ...": form up)
        edit = made or sp.expand or changes
        # "circle for the first group, square for the second, ...": with no groups flying,
        # group N is the N-th target's group (one group per target, the paper's default)
        assigns = sp.group_refs and sp.shapes and not (set(changes) - set(sp.group_refs))
        if assigns and not (set(made) - {"split"} or sp.expand):
            return require_valid(_fresh(sp, ctx, cur, "track"), ctx)
        if edit and not (sp.mentions and not (sp.group_refs or sp.expand)):
            words = list(sp.edit_words) or [x.words for x in changes]
            if sp.expand:
                words.append(sp.expand[1])
            raise IntentError("this command edits the current intent, but there is none", words)
        if sp.regions and not sp.track_k and sp.mentions:
            intent = _fresh(sp, ctx, cur, "search")  # "forest. missing person. cube when found."
        elif sp.mentions or enumeration(sp, ctx) is not None:
            _refuse_unknown_verb(sp)
            intent = _fresh(sp, ctx, cur, "track")
        elif region_alone(sp):  # "between x = 60 and x = 110 in the forest, please"
            intent = _fresh(sp, ctx, cur, "search")
        elif sp.shapes or sp.alt_abs or sp.spacing_abs or sp.even or sp.regions or sp.drones:
            intent = _fresh(sp, ctx, cur, "stationary")
        else:
            w = " ".join(sp.raw.split())[:80]
            raise IntentError(f"could not understand the command {w!r}", [w.lower()])
    if intent.mode == "stationary" and sp.regions:
        w = sp.regions[0].words
        raise IntentError(
            f"{w!r}: the swarm holds or forms up where it is, it cannot be sent to a place; "
            f"to search it, say 'search {w}'",
            [w],
        )
    return require_valid(intent, ctx)


#: Words an edit that names only targets may hold ("now car 2", "switch to the van, please").
_RETARGET_WORDS = frozenset(
    """now then please ok okay just only switch change go move over to onto on the a an and
    instead follow track chase pursue tail shadow escort target targets new next attention
    focus but""".split()
)


def _refuse_unread_predicate(sp: Spans) -> None:
    """An edit that names targets with words no stage read ("the van is clear", "give up on
    the van", "call off car 2") is not "track only these": refuse it with those words."""
    extra = [
        sp.tokens[k].text
        for k in sp.unclaimed
        if sp.tokens[k].text.isalpha()
        and sp.tokens[k].text not in _RETARGET_WORDS
        and sp.tokens[k].text not in _OPENERS
    ]
    if extra:
        words = ", ".join(map(repr, extra[:4]))
        raise IntentError(
            f"{words}: what should happen to the target(s) named? say 'follow ...', "
            "'drop ...' or 'add ...'",
            extra[:4],
        )


_MODALS = frozenset("could can would may might".split())


def _refuse_unknown_verb(sp: Spans) -> None:
    """A first command with no known verb whose first word is an unknown word right before
    the target ("Attend the blue car", "Observe car 2"): never a tracking order by default."""
    if not sp.mentions or sp.stop is not None or sp.resume is not None:
        return
    k = sp.mentions[0].a - 1
    while k >= 0 and sp.tokens[k].text in ARTICLES:
        k -= 1
    if k < 0 or k not in sp.unclaimed:
        return
    w = sp.tokens[k].text
    first = all(j not in sp.unclaimed or sp.tokens[j].text in _OPENERS for j in range(k))
    b = sp.mentions[0].b  # "could the van have the spiral": a request for its formation
    shaped = any(b < sh.k <= b + 3 for sh in sp.shapes)  # (not "can the van get away")
    if w in _MODALS and b < len(sp.tokens) and sp.tokens[b].text in ("have", "get", "take"):
        if shaped:
            return
    if first and w.isalpha() and w not in KNOWN_WORDS and w not in _OPENERS:
        raise IntentError(
            f"{w!r} is not an order this swarm knows; say 'follow', 'track', 'search' or 'hover'",
            [w],
        )


#: Words that may open an order before its target ("please ...", "for car 1 a circle", "put a
#: square on car 2", "give car 1 a circle"): not unknown verbs.
_OPENERS = frozenset(
    """please okay ok now so then right alright well hey hi just kindly for give put set place
    have let get make assign use with on to at in by cover take send bring keep and also
    first next""".split()
)


def _make(sp: Spans, ctx: InterpretContext, **data) -> Intent:
    data.setdefault("raw_text", sp.raw)
    counts = [g.get("drones") for g in data.get("groups") or () if isinstance(g, dict)]
    if counts and None not in counts and sum(counts) != ctx.n_drones and sp.drones:
        words = [d.words for d in sp.drones]
        left = ctx.n_drones - sum(counts)
        raise IntentError(
            f"{', '.join(map(repr, words))}: {sum(counts)} of the {ctx.n_drones} drones "
            + (f"placed, {left} without a group" if left > 0 else "is more than the swarm")
            + "; give every group its count so they add up",
            words,
        )
    if any(d.all_drones for d in sp.drones) and any(not d.all_drones for d in sp.drones):
        words = [d.words for d in sp.drones]  # "with all 24 drones and the blue car with 10"
        raise IntentError(f"{', '.join(map(repr, words))}: the counts contradict", words)
    full = [c for c in counts if c is not None and c >= ctx.n_drones]
    if full and len(counts) > 1 and sp.drones:  # "all 24 drones on car 1 and a square on car 2"
        words = [d.words for d in sp.drones]
        raise IntentError(
            f"{', '.join(map(repr, words))}: the whole swarm on one group leaves none for "
            "the others; give every group its count",
            words,
        )
    try:
        intent = Intent.model_validate(data)
    except ValidationError as exc:
        errs = "; ".join(e["msg"] for e in exc.errors())
        raise IntentError(f"the command does not give a valid intent: {errs}", []) from None
    _one_size_for_all(sp, intent)
    if intent.mode == "track":
        _refuse_per_target_values(sp)
    if sp.group_count is not None and sp.group_count[0] != len(intent.groups):
        n, w = sp.group_count
        raise IntentError(
            f"{w!r} announces {n} groups but the command gives {len(intent.groups)}", [w]
        )
    return intent


#: Words that open a clause with an order of its own ("but put car 2 at 10 m").
_CLAUSE_ORDER_WORDS = frozenset("but put keep give set make have fly move send".split())


def _refuse_per_target_values(sp: Spans) -> None:
    """ "keep car 1 but put car 2 at 10 m", "track car 1 at 10 m and car 2 in a square": an
    altitude or spacing said in one target's own clause while another clause gives another
    target its own order holds for every group: refused (the intent has one of each)."""
    if len(sp.mentions) < 2:
        return
    values = [*sp.alt_abs, *sp.alt_rel, *sp.spacing_abs, *sp.spacing_rel]
    shaped = {sp.clause[sh.k] for sh in sp.shapes}
    for v in values:
        c = sp.clause[min(v.k, len(sp.clause) - 1)]
        mine = [m for m in sp.mentions if sp.clause[m.a] == c]
        if not mine:
            continue
        ks = [k for k, x in enumerate(sp.clause) if x == c]
        first = sp.tokens[ks[0]].text if ks else ""
        own = first in _CLAUSE_ORDER_WORDS | TRACK_VERBS or (
            first == "and" and len(ks) > 1 and sp.tokens[ks[1]].text in _CLAUSE_ORDER_WORDS
        )
        others = [
            m
            for m in sp.mentions
            if sp.clause[m.a] != c and not set(m.names) & {n for x in mine for n in x.names}
        ]
        other_orders = [m for m in others if sp.clause[m.a] in shaped or first == "but"]
        if own and other_orders:
            w = v.words
            raise IntentError(
                f"{w!r} for {mine[0].words} only? altitude and spacing hold for every group; "
                f"say it on its own ('all at {w}')",
                [w],
            )


def _one_size_for_all(sp: Spans, intent: Intent) -> None:
    """A size given beside one of several different shapes ("car 1 in a circle 10 m wide,
    car 2 in a square") would size every group: refused unless it says "each"."""
    shapes = {g.formation for g in intent.groups}
    if not sp.sizes or len(shapes) < 2:
        return
    if {"each", "every", "all", "both"} & {t.text for t in sp.tokens}:
        return
    if len(sp.sizes) >= len(intent.groups):  # the same size said for every group
        return
    w = sp.sizes[0][1]
    raise IntentError(
        f"{w!r}: one size for every group ({', '.join(sorted(shapes))})? the size is "
        f"shared by all groups: say 'each {w}'",
        [w],
    )


# ----------------------------------------------------------- parameters
def _single(sp: Spans, ctx: InterpretContext, values: list[Length], what: str) -> Length | None:
    if not values:
        return None
    distinct = {round(v.value, 9) for v in values}
    if len(distinct) > 1:
        raise IntentError(f"conflicting {what} values", [v.words for v in values])
    return values[0]


def _spacing(sp: Spans, ctx: InterpretContext, base: float) -> float:
    ab = _single(sp, ctx, sp.spacing_abs, "spacing")
    rel = _single(sp, ctx, sp.spacing_rel, "spacing change")
    factors = sp.spacing_factor
    given = [x for x in (ab, rel) if x] + [w for _, w in factors]
    if len(given) > 1 or len(factors) > 1:
        words = [x.words if isinstance(x, Length) else x for x in given]
        raise IntentError("give either a spacing or one spacing change", words)
    if not given:
        return base
    if factors:
        value, words = base * factors[0][0], factors[0][1]
    else:
        value, words = (base + rel.value, rel.words) if rel else (ab.value, ab.words)
    problem = spacing_problem(value, ctx, words)
    if problem is not None:
        raise problem.error()
    return value


def _altitude(sp: Spans, ctx: InterpretContext, base: float | None) -> float | None:
    ab = _single(sp, ctx, sp.alt_abs, "altitude")
    rel = _single(sp, ctx, sp.alt_rel, "altitude change")
    if ab and rel and rel.words in _STEP_VERBS and ab.k > rel.k:
        # "lower the altitude to 12 m", "raise them to 40 m": the verb says which way, the
        # value where to (refused when they disagree)
        start = base if base is not None else ctx.default_altitude
        if (ab.value - start) * rel.value <= 0:
            raise IntentError(
                f"{rel.words!r} to {ab.words}: that is not {rel.words} from {start:g} m",
                [rel.words, ab.words],
            )
        rel = None
    given = [x.words for x in (ab, rel) if x] + [x.words for x in sp.alt_factor]
    if len(given) > 1:
        raise IntentError("give either an altitude or one altitude change", given)
    if not given:
        return base
    if sp.alt_factor:
        start = base if base is not None else ctx.default_altitude
        value, words = start * sp.alt_factor[0].factor, sp.alt_factor[0].words
    elif ab:
        value, words = ab.value, ab.words
    else:
        start = base if base is not None else ctx.default_altitude
        value, words = start + rel.value, rel.words
    problem = altitude_problem(value, ctx, words)
    if problem is not None:
        raise problem.error()
    return value


#: Altitude steps said by a verb alone, which a following "to N m" turns into a target.
_STEP_VERBS = frozenset("lower raise higher climb descend ascend".split())


# ---------------------------------------------------------------- groups


def _fresh(
    sp: Spans, ctx: InterpretContext, cur: Intent | None, mode: str, *, keep: bool = False
) -> Intent:
    """A new order in ``mode``; it keeps the current settings it does not change when it
    refers back to the order in force (:func:`_refers_back`) or ``keep`` says so."""
    if sp.stop is not None and sp.stop[2] is None and mode == "track":
        w = sp.words(sp.stop[0], sp.stop[1])
        raise IntentError(f"{w!r} and a tracking order at once: track or hold? give one order", [w])
    hover = next((k for k in sp.unclaimed if sp.tokens[k].text in ("hover", "hovering")), None)
    after = sp.tokens[hover + 1].text if hover is not None and hover + 1 < len(sp.tokens) else None
    if hover is not None and mode != "stationary" and after in _HOVER_ALONE:
        w = sp.tokens[hover].src  # "hover and track the van": which one?
        raise IntentError(f"{w!r} and a {mode} order at once: which one? give one order", [w])
    stop_clause = sp.clause[sp.stop[0]] if sp.stop else None
    mentions = [m for m in sp.mentions if sp.clause[m.a] != stop_clause]
    stopped = {n for m in sp.mentions if sp.clause[m.a] == stop_clause for n in m.names}
    both = sorted(stopped & {n for m in mentions for n in m.names})
    if both:
        raise IntentError(
            f"contradictory orders for {', '.join(both)}: follow and stop following",
            [m.words for m in sp.mentions if set(m.names) & set(both)],
        )
    data: dict = {"mode": mode, "even_split": sp.even}
    # "follow it 5 m higher", "follow the van instead", "search the lake instead": a new order
    # that refers back keeps the current settings it does not change
    keep = (keep and cur is not None) or _refers_back(sp, cur, mode)
    # "we lost him, search the lake now" after tracking him: the spacing and altitude stay
    values = keep or _refers_back(sp, cur, "search" if mode == "track" else "track")
    data["spacing"] = _spacing(sp, ctx, cur.spacing if values else 2.0)
    data["altitude"] = _altitude(sp, ctx, cur.altitude if values else None)
    if keep and cur.formation_size is not None and not (sp.spacing_abs or sp.spacing_rel):
        data["formation_size"] = cur.formation_size.model_dump()
    _apply_size(sp, ctx, data)
    if mode == "search":
        region = composed_region(sp, ctx, None)
        if region is None:
            if sp.unknown_region:
                w = sp.unknown_region
                known = ", ".join(ctx.regions) or "none"
                raise IntentError(
                    f"unknown search region {w!r}; named regions: {known} (or give "
                    "coordinates, e.g. 'x from 0 to 200 and y from 0 to 100')",
                    [w],
                )
            if sp.search_k:
                verb = sp.tokens[sp.search_k[0]].src
            else:  # 'resume the search' without a current intent
                verb = sp.words(sp.resume[0], sp.resume[1]) if sp.resume else ""
            raise IntentError(
                "a search needs a region: name one "
                f"({', '.join(ctx.regions) or 'none defined'}) or give coordinates",
                [verb],
            )
        data["search_region"] = region
        refuse_search_pattern_shape(sp)
        kept = cur.on_detect if keep and cur.on_detect else "circle"
        data["on_detect"] = only_shape(sp.shapes, SEVERAL_ON_DETECT) or kept
        data["search_target"] = search_target(sp, ctx)
        for d in sp.drones:  # ("the eight drones search the lake": the whole swarm)
            if not d.all_drones and d.n != ctx.n_drones:
                raise IntentError(f"{d.words!r}: drone counts need a target group", [d.words])
        return _make(sp, ctx, **data)
    data["search_region"] = composed_region(sp, ctx, None)
    if mode == "track" or mentions or sp.group_refs:
        data["groups"] = track_groups(sp, ctx, cur, mentions)
        if keep and stopped and cur.mode == "track":  # "stop tracking car 1 and follow car 3
            new = {n for g in data["groups"] for n in g.get("targets") or ()}  # instead"
            kept = [
                {"targets": left, "formation": g.formation}
                for g in cur.groups
                if (left := [n for n in g.target_names(ctx.target_names) if n not in stopped | new])
            ]
            data["groups"] = [*kept, *data["groups"]]
        if keep and not sp.shapes:  # each target in the formation it is flown in (or the one
            for g in data["groups"]:  # it replaces)
                names = tuple(g.get("targets") or ())
                g["formation"] = inherit(ctx, cur, names)[0] if names else cur.formation
        if any(d.each for d in sp.drones):  # "8 drones each": equal groups by the words
            data["even_split"] = True
    else:
        drone_attach(sp, ctx, [], [])
    first = sp.shapes[0].shape if sp.shapes else (cur.formation if keep else "grid")
    data["formation"] = first if data.get("groups") else (one_shape(sp, ctx) or "grid")
    return _make(sp, ctx, **data)


#: Nouns after "new" that announce an order replacing the one in force ("new job: ...").
_ORDER_NOUNS = frozenset(
    {"job", "task", "tasking", "mission", "order", "orders", "plan", "assignment"}
)


#: The whole swarm sent onto a target ("every drone onto it", "all units on the van").
_RX_WHOLE_SWARM_ONTO = re.compile(
    r"\b(?:(?:every|each) (?:drone|unit)|all (?:the )?(?:[a-z0-9]+ )?(?:drones|units)"
    r"|(?:the )?whole swarm"
    r"|everyone|everybody|all of you) (?:on|onto|after)\b"
)


_RX_JOINS = (
    re.compile(r"\bjoins? (?:in )?(?:that|the|this|their|its) (?P<s>[a-z]+)\b"),
    re.compile(
        r"\b(?:join|put|move|add|fold|bring|slot|merge) (?:the |car )?[a-z0-9 ]{1,20}?"
        r" (?:to|into|in with) (?:that|the|this)(?: same)? (?P<s>[a-z]+)\b"
    ),
)


def _joins_shape(sp: Spans, ctx: InterpretContext, cur: Intent | None) -> Intent | None:
    """ "the van joins that circle": the named targets go into the one group flying that
    formation (None when the command is not such a join)."""
    found = (x for rx in _RX_JOINS for x in rx.finditer(sp.prepared))
    m = next((x for x in found if x.group("s") in SHAPE_WORDS), None)
    if m is None or cur is None or cur.mode != "track" or not sp.mentions:
        return None
    words = {t.text for t in sp.tokens}
    several = len(sp.mentions) > 1 and not words & {"too", "also", "well"}
    other = (
        several
        or len(sp.shapes) != 1
        or sp.dropped
        or sp.drones
        or sp.reshaped
        or sp.replaced
        or sp.stop
        or sp.sizes
    )
    if other or words & (_LATER_WORDS | {"if", "when", "might", "may", "could", "stays"}):
        w = m.group(0)  # "drop the van, the blue car joins the circle", "if it joins ..."
        raise IntentError(f"{w!r} with another change or condition: one change at a time", [w])
    shape = SHAPE_WORDS.get(m.group("s"))
    if shape is None:
        return None
    alln = ctx.target_names
    flying = [g for g in cur.groups if g.formation == shape]
    if len(flying) != 1:
        w = m.group(0)
        raise IntentError(f"{w!r}: {len(flying)} groups fly a {shape}; name the target", [w])
    new = [n for x in sp.mentions for n in x.names if n not in flying[0].target_names(alln)]
    groups = []
    for g in cur.groups:
        names = [n for n in g.target_names(alln) if n not in new]
        if g is flying[0]:
            names += new
        if names:
            keep = g.drones if g is not flying[0] else None
            groups.append({"targets": names, "formation": g.formation, "drones": keep})
    data = _base(sp, ctx, cur)
    data["groups"] = groups
    _apply_params(sp, ctx, data, cur)
    return _make(sp, ctx, **data)


def _one_shape_word(sp: Spans) -> bool:
    """ "one circle", "one big circle", "a single circle": one formation for everyone (not
    "one circle each", "one circle per car", "single circles", "each in one circle")."""
    toks = sp.tokens
    if {t.text for t in toks} & {"each", "per", "apiece", "every"}:
        return False
    for sh in sp.shapes:
        if sh.words.endswith("s"):
            continue
        k = sh.k - 1
        while k >= 0 and toks[k].text in ("big", "large", "huge", "combined", "joint"):
            k -= 1
        if k >= 0 and (toks[k].src == "one" or toks[k].text == "single"):
            return True
    return False


#: The only other words of "only the blue car now, and as a circle".
_ONLY_REST = frozenset(
    """only just the now and as a an in ! . , please formation shape then this time thanks
    thank you from on cheers""".split()
)


def _only_these(sp: Spans) -> bool:
    """The command opens with "only"/"just" (after "now") and the one target it names:
    "only the blue car now, in a circle" tracks that target alone (not an edit of its group's
    formation among the others)."""
    toks = [t.text for t in sp.tokens]
    k = 1 if toks[:1] == ["now"] else 0
    if len(sp.mentions) != 1 or toks[k : k + 1] not in (["only"], ["just"]):
        return False
    m = sp.mentions[0]
    if m.a not in (k + 1, k + 2) or sp.dropped or sp.kept or sp.add:
        return False
    rest = [w for j, w in enumerate(toks) if not m.a <= j < m.b and j > k]
    shapes = {sh.k for sh in sp.shapes}  # "only the blue car gets a circle": its group's edit
    return all(w in _ONLY_REST or j in shapes for j, w in enumerate(toks) if j > k and w in rest)


def _new_order(sp: Spans) -> bool:
    """The command replaces the order in force rather than editing it: it announces a new
    order ("new job: ...", "change of plan: ...") or sends the whole swarm onto the targets
    it names ("every drone onto it")."""
    toks = [t.text for t in sp.tokens]
    if len(sp.mentions) != 1 or sp.dropped or sp.kept or {"keep", "stays", "except"} & set(toks):
        return False  # "everyone on the van, the red car stays": not the whole swarm
    return _RX_WHOLE_SWARM_ONTO.search(sp.prepared) is not None or any(
        (w == "new" and nxt in _ORDER_NOUNS) or (w == "change" and nxt == "of")
        for w, nxt in itertools.pairwise(toks)
    )


#: Words after "hover" that end it as an order of its own ("hover and track the van").
_HOVER_ALONE = frozenset({None, "and", ",", ".", ";", "then", "!"})


def _unheld(cur: Intent | None) -> Intent | None:
    """The tracking a hold froze: a stop keeps the groups (so that 'resume' restores them);
    ``cur`` itself when it is not such a hold."""
    if cur is None or not (cur.mode == "stationary" and cur.hold_position and cur.groups):
        return cur
    return cur.model_copy(update={"mode": "track", "tracking": True, "hold_position": False})


#: Words after "back" that take targets up again ("back on them", "back onto the van").
_BACK_ON = frozenset({"on", "onto", "after", "with"})
#: Words that keep a hold or report rather than take targets up again ("we lost the red
#: car", "red car caught", "negative on the red car", "wait for the red car").
_NOT_RETRACK = frozenset(
    """lost lose caught arrested custody finished complete clear negative wait waiting later
    keep holding hold away moving spotted found sight escaped standby done stays""".split()
)
#: Words after a target that report on it rather than order ("the red car has stopped").
_REPORT_VERBS = frozenset(
    {
        "is",
        "are",
        "was",
        "were",
        "has",
        "have",
        "had",
        "'s",
        "stopped",
        "parked",
        "still",
        "pulled",
        "turned",
        "went",
        "got",
    }
)


def _retracks(sp: Spans) -> bool:
    """A command without a tracking verb that takes targets up again while the swarm holds:
    it names targets without reporting on them ("ok, the van, but in a circle"), or says
    "back on them" / "on it again" -- not "back off", "back down to 10 m", "hold again",
    "the red car has stopped", "red car still there?"."""
    toks = [t.text for t in sp.tokens]
    if "?" in toks or sp.stop is not None or set(toks) & _NOT_RETRACK:
        return False
    if any(m.b < len(toks) and toks[m.b] in _REPORT_VERBS for m in sp.mentions):
        return False
    if sp.mentions and not (sp.shapes or set(toks) & {"now", "instead", "again", "take", "back"}):
        return False  # "red car moving", "the red car, wait": no order to take it up
    back = any(
        w == "back"
        and k + 1 < len(toks)
        and toks[k + 1] in _BACK_ON
        and not (k + 2 < len(toks) and toks[k + 2] in ("the", "ground") and not sp.mentions)
        for k, w in enumerate(toks)
    )
    again = any(
        w == "again" and k > 0 and toks[k - 1] in ("it", "them", "him", "her", "on")
        for k, w in enumerate(toks)
    )
    return bool(sp.mentions) or back or again


#: Words after "same" that keep the current settings ("same spacing", "same height").
_SAME_SETTINGS = frozenset(
    {"spacing", "separation", "altitude", "height", "settings", "formation", "shape", "as"}
)


def _refers_back(sp: Spans, cur: Intent | None, mode: str) -> bool:
    """A fresh order that refers to the one in force ("follow it 5 m higher", "the van
    instead", "search the lake instead"): it keeps what it does not change."""
    if cur is None or cur.mode != mode or cur.hold_position:
        return False
    words = {t.text for t in sp.tokens}
    relative = sp.alt_rel or sp.spacing_rel or sp.alt_factor or sp.spacing_factor
    named = {n for m in sp.mentions for n in m.names}
    tracked = {n for g in cur.groups for n in g.targets}
    if mode == "track" and named and named <= tracked and not sp.shapes:
        return True  # "stay with the red car" while following it: as it is flown
    return bool(
        relative
        or sp.same
        or sp.stop is not None  # "stop following car 1 and follow car 2": car 1's settings
        or words & {"it", "them", "instead", "still", "now", "again", "back"}
        or any(  # "follow the van, same spacing", "... and keep the spacing" (not "at the
            a.text in ("same", "keep", "keeping")  # same time", "same colour")
            and _SAME_SETTINGS & {t.text for t in sp.tokens[i + 1 : i + 3]}
            and not (a.text != "same" and "as" in {t.text for t in sp.tokens[i + 1 : i + 3]})
            for i, a in enumerate(sp.tokens)
        )
    )


def _base(sp: Spans, ctx: InterpretContext, cur: Intent) -> dict:
    data = cur.model_dump()
    data["raw_text"] = sp.raw
    return data


def _apply_params(sp: Spans, ctx: InterpretContext, data: dict, cur: Intent | None) -> bool:
    changed = False
    if sp.spacing_abs or sp.spacing_rel or sp.spacing_factor:
        data["spacing"] = _spacing(sp, ctx, data.get("spacing", 2.0))
        changed = True
    if sp.alt_abs or sp.alt_rel or sp.alt_factor:
        data["altitude"] = _altitude(sp, ctx, data.get("altitude"))
        changed = True
    changed |= _apply_size(sp, ctx, data)
    if sp.even and not sp.drones:  # "share the drones equally": the pinned counts go
        groups = data.get("groups") or []
        if any(isinstance(g, dict) and g.get("drones") for g in groups):
            data["groups"] = [{**g, "drones": None} if isinstance(g, dict) else g for g in groups]
    if sp.even and not data.get("even_split"):
        data["even_split"] = True
        changed = True
    elif sp.even:
        changed = True
    if sp.regions or sp.expand or sp.shift or sp.half or sp.side_bound:
        base = cur.search_region if cur is not None else None
        data["search_region"] = composed_region(sp, ctx, base)
        changed = True
    return changed


def _apply_size(sp: Spans, ctx: InterpretContext, data: dict) -> bool:
    """Set ``formation_size`` from the size words (a new spacing clears it; "double the
    spacing" of a sized formation doubles its size)."""
    if not sp.sizes:
        size = data.get("formation_size")
        if size and sp.spacing_factor and not (sp.spacing_abs or sp.spacing_rel):
            data["formation_size"] = {
                **dict(size),
                "value_m": dict(size)["value_m"] * sp.spacing_factor[0][0],
            }
            return True
        if sp.spacing_abs or sp.spacing_rel:
            data["formation_size"] = None  # a new spacing replaces a size
        return False
    if len({(z.kind, z.value_m) for z, _ in sp.sizes}) > 1:
        words = [w for _, w in sp.sizes]
        raise IntentError(f"several formation sizes: {', '.join(words)}", words)
    if sp.spacing_abs:
        w = [sp.sizes[0][1], sp.spacing_abs[0].words]
        raise IntentError(f"both a size ({w[0]}) and a spacing ({w[1]}): give one of them", w)
    data["formation_size"] = sp.sizes[0][0]
    return True


def _merged(sp: Spans, ctx: InterpretContext, cur: Intent | None) -> Intent:
    """One group over the tracked targets (or those named): "merge back into a single
    circle around all three"."""
    w = sp.merge
    if cur is None or cur.mode != "track":
        raise IntentError(f"{w!r}: no tracking groups to merge", [w])
    alln = ctx.target_names
    live = live_groups(ctx, cur)
    by_ref = [n for ref in sp.group_refs for i in resolve_ref(ref, live) for n in live[i]]
    names = (
        [n for m in sp.mentions for n in m.names]
        or by_ref
        or [n for g in cur.groups for n in g.target_names(alln)]
    )  # "merge groups 1 and 2": those two groups, not every group
    names = list(dict.fromkeys(names))
    if len(names) < 2:
        raise IntentError(f"{w!r}: only {len(names)} target to merge", [w])
    data = _base(sp, ctx, cur)
    _apply_params(sp, ctx, data, cur)
    shape = only_shape(sp.shapes, SEVERAL_NAMED) or cur.formation
    if set(names) == set(alln):
        data["groups"] = [{"all_targets": True, "formation": shape}]
    else:
        merged = {"targets": names, "formation": shape}
        data["groups"] = [*_other_groups(cur, ctx, names), merged]
    data["formation"] = shape
    return _make(sp, ctx, **data)


#: Verbs that move a formation to another target ("move the square to the van").
_MOVE_VERBS = frozenset("move give put send shift hand transfer pass goes go".split())


def _moved_shape(sp: Spans) -> tuple | None:
    """ "Move the square (over) to the van", "the square goes to the van", "give the circle
    to car 3": (the shape, the target it moves to), or None."""
    if len(sp.shapes) != 1 or not sp.mentions:
        return None
    sh = sp.shapes[0]
    toks = [t.text for t in sp.tokens]
    if sh.k == 0 or toks[sh.k - 1] != "the":
        return None
    j = sh.k + 1
    verb_after = j < len(toks) and toks[j] in ("goes", "go", "moves", "move")
    j += verb_after
    j += j < len(toks) and toks[j] in ("over", "across")
    if j >= len(toks) or toks[j] not in ("to", "onto"):
        return None
    target = next((m for m in sp.mentions if m.a in (j + 1, j + 2)), None)
    verb_before = bool({toks[i] for i in range(max(0, sh.k - 3), sh.k)} & _MOVE_VERBS)
    if target is None or not (verb_before or verb_after) or len(sp.mentions) != 1:
        return None
    return sh, target


def _shape_moved(sp: Spans, ctx: InterpretContext, cur: Intent) -> list[dict]:
    """The group flying the formation named now follows the target it is moved to."""
    sh, target = _moved_shape(sp)
    alln = ctx.target_names
    flying = [g for g in cur.groups if g.formation == sh.shape]
    if len(flying) != 1:
        what = "no group flies" if not flying else "more than one group flies"
        raise IntentError(f"'the {sh.words}': {what} a {sh.shape}", [sh.words])
    taken = set(target.names) & set(sp.current_targets)
    if taken:
        raise IntentError(
            f"{target.words!r} already has its own group: merge them, swap their formations, "
            "or drop one",
            [target.words],
        )
    out = []
    for g in cur.groups:
        if g is flying[0]:
            out.append({"targets": list(target.names), "formation": g.formation})
        else:
            out.append(
                {
                    "targets": list(g.target_names(alln)),
                    "formation": g.formation,
                    "drones": g.drones,
                }
            )
    return out


#: Words that make "the square" a formation to take, not the group flying it.
_TAKE_SHAPE_WORDS = frozenset("make turn use switch change into in as form become go".split())


def _refuse_singular_pointer(sp: Spans, cur: Intent) -> None:
    """ "make it a square", "change that group to a cross" with several groups flying:
    which one? (the shape would go to every group)."""
    if len(cur.groups) < 2:
        return
    toks = [t.text for t in sp.tokens]
    for k, w in enumerate(toks):
        nxt = toks[k + 1] if k + 1 < len(toks) else None
        pointer = (w == "it" and k > 0 and toks[k - 1] in _RESHAPE_VERB_WORDS) or (
            w in ("that", "this") and nxt in ("group", "one", "team", "formation")
        )
        if pointer:
            words = " ".join(toks[k : k + 2]) if w != "it" else w
            raise IntentError(
                f"{words!r}: which group? {len(cur.groups)} are flying; name its target or "
                "say 'all'",
                [words],
            )


#: Verbs before "it" that reshape ("make it a square", "change it to a cross").
_RESHAPE_VERB_WORDS = frozenset({"make", "change", "turn", "switch", "put", "set", "convert"})


def _refuse_shape_as_pointer(sp: Spans, cur: Intent) -> None:
    """ "The square 5 m apart" while a circle and a square fly: "the square" points at the
    group flying it (a per-group setting the intent cannot hold), not a new formation."""
    sh = sp.shapes[0]
    flown = {g.formation for g in cur.groups}
    before = {sp.tokens[j].text for j in range(max(0, sh.k - 3), sh.k)}
    definite = sh.k > 0 and sp.tokens[sh.k - 1].text == "the"
    if definite and len(flown) > 1 and sh.shape in flown and not before & _TAKE_SHAPE_WORDS:
        raise IntentError(
            f"'the {sh.words}' is one of the groups flying now: altitude and spacing hold "
            f"for every group; to reshape it say 'make the {sh.words} a ...'",
            [sh.words],
        )


def _names_flown_groups(sp: Spans, mentions) -> bool:
    """An edit without a verb of tracking that names only tracked targets and sets a value
    ("car 1 at 30 m", "car 1 higher", "10 drones on car 1"): about those groups, not a new
    choice of targets."""
    named = {n for m in mentions for n in m.names}
    values = sp.alt_abs or sp.alt_rel or sp.alt_factor or sp.spacing_abs or sp.spacing_rel
    values = values or sp.spacing_factor or sp.sizes or sp.drones
    return bool(
        values and not sp.track_k and named and named <= set(sp.current_targets) and not sp.add
    )


def _set_on_groups(sp: Spans, ctx: InterpretContext, cur: Intent, mentions) -> list[dict]:
    """The current groups with the drone count of the groups named; an altitude, spacing or
    size named for some groups only is refused (one value holds for every group)."""
    named = {n for m in mentions for n in m.names}
    alln = ctx.target_names
    groups = [
        {"targets": list(g.target_names(alln)), "formation": g.formation, "drones": g.drones}
        for g in cur.groups
    ]
    if named != set(sp.current_targets):
        shared = [*sp.alt_abs, *sp.alt_rel, *sp.spacing_abs, *sp.spacing_rel]
        words = [x.words for x in shared] + [w for _, w in (*sp.alt_factor, *sp.spacing_factor)]
        words += [w for _, w in sp.sizes]
        if words:
            raise IntentError(
                f"{words[0]!r} for {', '.join(sorted(named))} only: altitude, spacing and size "
                "hold for every group; say it without naming a target",
                [words[0]],
            )
    sources = [[m.a for m in mentions if set(m.names) & set(g["targets"])] for g in groups]
    drone_attach(sp, ctx, groups, sources)
    return groups


def _kept_groups(sp: Spans, cur: Intent, ctx: InterpretContext, names: Sequence[str]) -> list[dict]:
    """The current groups an edit without a verb of tracking keeps beside the groups it
    names ("put the van in the circle with car 1": car 2's group stays); with a verb of
    tracking and a target not flown, the edit says what to track (none kept)."""
    tracked = set(sp.current_targets)
    if not sp.track_k and set(names) & tracked:
        return _other_groups(cur, ctx, [n for n in names if n in tracked])
    return _other_groups(cur, ctx, names)


def _other_groups(cur: Intent, ctx: InterpretContext, names: Sequence[str]) -> list[dict]:
    """The current groups without the targets ``names`` (which an edit regroups): "merge
    car 2 and car 3 into one line" leaves car 1's group as it is. Empty when ``names`` are
    not all tracked now (the edit then says what to track)."""
    alln = ctx.target_names
    tracked = {n for g in cur.groups for n in g.target_names(alln)}
    if cur.mode != "track" or not set(names) <= tracked:
        return []
    out = []
    for g in cur.groups:
        left = [n for n in g.target_names(alln) if n not in names]
        if left:
            same = len(left) == len(g.target_names(alln))
            out.append(
                {"targets": left, "formation": g.formation, "drones": g.drones if same else None}
            )
    return out


def _before_articles(sp: Spans, k: int) -> str | None:
    """The word before token ``k`` and the articles in front of it."""
    j = k - 1
    while j >= 0 and sp.tokens[j].text in ARTICLES:
        j -= 1
    return sp.tokens[j].text if j >= 0 else None


def _copied_group(sp: Spans, ctx: InterpretContext, cur: Intent) -> str | None:
    """The formation of the group named in "same as group 1" (None when none is named)."""
    for g in sp.group_refs:
        k = g.a - 1
        if (
            k >= 1
            and sp.tokens[k].text == "as"
            and "same" in {t.text for t in sp.tokens[max(0, k - 4) : k]}
        ):
            idx = resolve_ref(g, live_groups(ctx, cur))
            if len(idx) == 1:
                return inherit(ctx, cur, live_groups(ctx, cur)[idx[0]])[0]
    return None


def _copied_from(sp: Spans) -> TargetMention | None:
    """The target whose formation is copied: "same as car 2", "the same shape as the van",
    "like the red car" (None when the command names none)."""
    words = [t.text for t in sp.tokens]
    for m in sp.mentions:
        k = m.a - 1
        while k >= 0 and words[k] in ARTICLES:
            k -= 1
        if k >= 1 and words[k] == "like" and words[k - 1] in ("just", "exactly"):
            return m  # "just like car 2" (not "looks like the blue car", "I'd like the van")
        if k >= 1 and words[k] == "as" and "same" in words[max(0, k - 4) : k]:
            between = words[words.index("same", max(0, k - 4)) + 1 : k]
            if set(between) <= {"shape", "formation", "pattern", "thing", "one"}:
                return m  # "same as car 2", "the same shape as the van" (not "same colour as")
        after = [w for w in words[m.b : m.b + 2] if w not in ("'s", "s")]  # "car 1's shape"
        if after and after[0] in ("shape", "formation"):
            return m
    return None


def _added(sp: Spans, ctx: InterpretContext, cur: Intent) -> Intent:
    """The current groups plus a group for each newly named target ("add the blue car
    too": its shape, or the current formation); parameters as the command says."""
    data = _base(sp, ctx, cur)
    _apply_params(sp, ctx, data, cur)
    alln = ctx.target_names
    groups = [
        {"targets": list(g.target_names(alln)), "formation": g.formation, "drones": g.drones}
        for g in cur.groups
    ]
    gone = {n for x in sp.dropped if isinstance(x, TargetMention) for n in x.names}
    if gone:  # "drop car 1 and add car 3"
        groups = [{**g, "targets": [n for n in g["targets"] if n not in gone]} for g in groups]
        groups = [g for g in groups if g["targets"]]
    tracked = {n for g in groups for n in g["targets"]}
    model = _copied_from(sp)  # "the van too, same as car 2": car 2's formation
    if model is not None and not set(model.names) <= tracked:
        raise IntentError(f"{model.words!r} is not being tracked (same as what?)", [model.words])
    if model is not None:
        sp = replace(sp, mentions=tuple(m for m in sp.mentions if m is not model))
    flown = sorted({g["formation"] for g in groups})
    copied = _copied_group(sp, ctx, cur)  # "add the van, same as group 1"
    shape = (
        only_shape(sp.shapes, SEVERAL_NAMED)
        or copied
        or (inherit(ctx, cur, model.names)[0] if model is not None else cur.formation)
    )
    new = [n for m in sp.mentions for n in m.names if n not in tracked]
    if not new and sp.shapes and sp.mentions:  # "now give car 1 a square too": a shape edit
        return _edit(replace(sp, add=None), ctx, cur)
    if not new:
        w = sp.add
        raise IntentError(f"{w!r}: every target named is already tracked", [w])
    sources: list[list[int]] = [[] for _ in groups]
    joined = [n for m in sp.mentions for n in m.names if n in tracked]
    into = any(  # "add car 3 to car 2's group", "... to the blue car's group": into it
        m.a > 0
        and _before_articles(sp, m.a) in ("to", "into")
        and m.b < len(sp.tokens)
        and sp.tokens[m.b].text in ("group", "formation", *SHAPE_WORDS)
        for m in sp.mentions
        if set(m.names) <= tracked
    )
    if (sp.together or into) and joined:  # "the van too, together with the red car"
        home = next(g for g in groups if joined[0] in g["targets"])
        home["targets"] = [*home["targets"], *dict.fromkeys(new)]
        home["drones"] = None
        data["groups"] = groups
        return _make(sp, ctx, **data)
    if not sp.shapes and model is None and copied is None and len(flown) > 1:
        w = sp.add  # "add car 3" beside a circle and a square: in which?
        raise IntentError(
            f"{w!r}: in which formation? the groups fly {' and '.join(flown)}; say 'add car 3 "
            f"in a {flown[0]}' or 'same as car 1'",
            [w],
        )
    for name in dict.fromkeys(new):
        groups.append({"targets": [name], "formation": shape})
        sources.append([m.a for m in sp.mentions if name in m.names])
    if sp.drones:  # "add the van with 4 drones"
        drone_attach(sp, ctx, groups, sources)
    data["groups"] = groups
    return _make(sp, ctx, **data)


def _drop_and_swap(sp: Spans, ctx: InterpretContext, data: dict, cur: Intent) -> tuple[bool, Spans]:
    """Remove the dropped targets / groups; exchange two groups' formations.

    Returns whether ``data`` changed and the spans left to apply (the targets and groups
    this step used are removed)."""
    if not (sp.dropped or sp.swap or sp.dropped_shapes):
        return False, sp
    alln = ctx.target_names
    live = live_groups(ctx, cur)
    groups = [
        {"targets": list(g.target_names(alln)), "formation": g.formation, "drones": g.drones}
        for g in cur.groups
    ]
    if sp.dropped_shapes and (sp.reshaped or sp.replaced or sp.shapes):
        w = sp.dropped_shapes[0].words  # "drop the square and make the circle a line"
        raise IntentError(f"{w!r}: one change at a time (drop, then reshape)", [w])
    for sh in sp.dropped_shapes:  # "drop the square": the one group flying it
        flying = [g for g in groups if g["formation"] == sh.shape]
        if len(flying) != 1:
            raise IntentError(
                f"{sh.words!r}: {len(flying)} groups fly a {sh.shape}; name the target", [sh.words]
            )
        groups = [g for g in groups if g is not flying[0]]
    if sp.dropped:
        gone: set[str] = set()
        for x in sp.dropped:
            names = (
                [n for j in resolve_ref(x, live) for n in live[j]]
                if isinstance(x, GroupMention)
                else list(x.names)
            )
            missing = [n for n in names if not any(n in g["targets"] for g in groups)]
            if missing:
                raise IntentError(f"{x.words!r}: {', '.join(missing)} is not tracked", [x.words])
            gone |= set(names)
        groups = [{**g, "targets": [n for n in g["targets"] if n not in gone]} for g in groups]
        groups = [g for g in groups if g["targets"]]
        # a collective group keeps its formation over the targets that stay
    if sp.swap:
        subjects = [*sp.group_refs, *sp.mentions]
        if sp.group_refs:  # "groups 1 and 3": the live grouping, formations inherited
            groups = [
                {
                    "targets": list(names),
                    "formation": inherit(ctx, cur, names)[0],
                    "drones": inherit(ctx, cur, names)[1],
                }
                for names in live
            ]
        by_shape = [  # "swap the square and the cross": the groups flying them
            [i for i, g in enumerate(groups) if g["formation"] == sh.shape] for sh in sp.shapes
        ]
        if not subjects and len(by_shape) == 2 and all(len(b) == 1 for b in by_shape):
            idx = [by_shape[0][0], by_shape[1][0]]
            sp = replace(sp, shapes=())
        elif subjects:
            idx = []
            for x in sorted(subjects, key=lambda x: x.a):
                if isinstance(x, GroupMention):
                    idx += resolve_ref(x, live)
                else:
                    idx += [i for i, g in enumerate(groups) if set(x.names) & set(g["targets"])]
            idx = list(dict.fromkeys(idx))
        else:
            idx = list(range(len(groups)))
        if len(idx) != 2:
            raise IntentError(
                f"{sp.swap!r}: say which two groups swap formations "
                f"({len(groups)} groups are flying)",
                [sp.swap],
            )
        if any(not 0 <= i < len(groups) for i in idx):
            raise IntentError(f"{sp.swap!r}: there are only {len(groups)} groups", [sp.swap])
        i, j = idx
        groups[i]["formation"], groups[j]["formation"] = (
            groups[j]["formation"],
            groups[i]["formation"],
        )
        sp = replace(sp, group_refs=(), mentions=())
    keep = {n for g in groups for n in g["targets"]}
    taken = [m for m in sp.moved_to if set(m.names) & keep]
    if taken:  # "move the circle from car 1 to car 2" while car 2 has its own group
        w = taken[0].words
        raise IntentError(
            f"{w!r} already has its own group: merge them ('car 1 and car 2 together'), "
            "swap their formations, or drop one",
            [w],
        )
    # "follow car 3 instead of car 2": car 3 takes over car 2's formation
    took_over = None
    new_names = [n for m in sp.mentions for n in m.names if n not in keep]
    if len(sp.dropped) == 1 and len(new_names) == 1 and isinstance(sp.dropped[0], TargetMention):
        took_over = inherit(ctx, cur, tuple(sp.dropped[0].names))[0]
    for m in sp.mentions:  # "keep the other two", "follow car 3 instead"
        for name in m.names:
            shape = only_shape(sp.shapes, SEVERAL_NAMED)
            if name not in keep:
                groups.append({"targets": [name], "formation": shape or took_over or cur.formation})
                keep.add(name)
            elif shape:  # "drop car 1 and follow car 3 in a V": car 3's group reshaped
                groups = [{**g, "formation": shape} if name in g["targets"] else g for g in groups]
    # the shape named with a target is that target's, not every group's
    sp = replace(sp, mentions=(), shapes=() if sp.mentions else sp.shapes)
    if len(groups) == 1 and set(groups[0]["targets"]) == set(alln) and cur.groups[0].all_targets:
        groups = [{"all_targets": True, "formation": groups[0]["formation"]}]
    data["groups"] = groups
    return True, sp


def _reshaped(sp: Spans, ctx: InterpretContext, cur: Intent, mentions) -> list[dict]:
    """ "make the circle a cube", "change car 1's circle to a cube": the groups flying the
    old formation (of the targets named, if any) take the new one."""
    old, new = sp.reshaped, only_shape(sp.shapes, SEVERAL_NAMED)
    named = {n for m in mentions for n in m.names}
    out, hit = [], False
    for g in cur.groups:
        names = g.target_names(ctx.target_names)
        mine = g.formation == old.shape and (not named or set(names) <= named)
        hit |= mine
        out.append({**g.model_dump(), "formation": new if mine else g.formation})
    missing = named - {n for g in cur.groups for n in g.target_names(ctx.target_names)}
    if not hit or missing:
        who = f" for {', '.join(sorted(named))}" if named else ""
        raise IntentError(f"{old.words!r}: no group flies a {old.shape}{who}", [old.words])
    return out


def _switches(sp: Spans) -> bool:
    """The edit replaces the tracked targets ("switch to ...", "... instead")."""
    if sp.add:
        return False
    ends = {m.b for m in sp.mentions}  # "the blue car instead" (not "a sphere instead")
    starts = {m.a for m in sp.mentions}
    toks = [t.text for t in sp.tokens]
    untracked = any(n not in sp.current_targets for m in sp.mentions for n in m.names)
    for k, w in enumerate(toks):
        if w in ("switch", "switching"):  # "switch (over) to the blue car", not "to a line"
            j = k + 1 + (k + 1 < len(toks) and toks[k + 1] in ("over", "across"))
            if j < len(toks) and toks[j] in ("to", "onto") and (j + 1 in starts or j + 2 in starts):
                return True
        if w == "instead" and (k in ends or untracked):  # "car 2 in a square instead"
            return True
    return False


def _same_groups(groups: list[dict], cur: Intent, ctx: InterpretContext) -> bool:
    """Whether ``groups`` are the current intent's groups (targets, formation, drones)."""
    alln = ctx.target_names
    now = [(tuple(g.target_names(alln)), g.formation, g.drones) for g in cur.groups]
    new = [(tuple(g.get("targets") or alln), g.get("formation"), g.get("drones")) for g in groups]
    return sorted(now, key=str) == sorted(new, key=str)


def _refuse_group_values(sp: Spans, live) -> None:
    """ "group 2 at 30 m", "the second group 5 m apart": altitude and spacing hold for every
    group (refused when only some groups are named)."""
    clauses = {sp.clause[g.a] for g in sp.group_refs}
    values = [
        v
        for v in (*sp.alt_abs, *sp.alt_rel, *sp.spacing_abs, *sp.spacing_rel)
        if sp.clause[min(v.k, len(sp.clause) - 1)] in clauses  # said with the group
    ]
    named = {j for g in sp.group_refs for j in resolve_ref(g, live)}
    if values and sp.group_refs and len(named) < len(live):
        w = values[0].words
        raise IntentError(
            f"{w!r} for {sp.group_refs[0].words} only: altitude and spacing hold for every "
            "group; say it without naming a group",
            [w],
        )


def _per_target(sp: Spans) -> bool:
    """Not also "together", unless "one group per car" / "each" says one per target."""
    return not sp.together or bool({"per", "each"} & {t.text for t in sp.tokens})


def _splits(sp: Spans, ctx: InterpretContext, cur: Intent, data: dict) -> bool:
    """ "split cars 1 and 2 apart", "split them up": the combined groups of the targets named
    (or every combined group) become one group per target, each keeping its formation."""
    if sp.shapes and len({sh.shape for sh in sp.shapes}) > 1:
        return False
    named = {n for m in sp.mentions for n in m.names}
    out, split = [], False
    for g in cur.groups:
        names = g.target_names(ctx.target_names)
        alone = "separately" in {t.text for t in sp.tokens} or "own" in {t.text for t in sp.tokens}
        if len(names) > 1 and named and alone and not set(names) <= named:
            # "the van separately in a line": only the van leaves the combined group
            shape = sp.shapes[0].shape if sp.shapes else g.formation
            rest = [n for n in names if n not in named]
            out.append({"targets": rest, "formation": g.formation})
            out += [{"targets": [n], "formation": shape} for n in names if n in named]
            split = True
        elif len(names) > 1 and (not named or set(names) & named):
            shape = sp.shapes[0].shape if sp.shapes else g.formation
            out += [{"targets": [n], "formation": shape} for n in names]
            split = True
        else:
            out.append({"targets": list(names), "formation": g.formation, "drones": g.drones})
    if not split:
        return False
    if named - {n for g in out for n in g["targets"]}:
        return False  # a target not flown: left to the other readings
    data["groups"] = out
    return True


def _edit(sp: Spans, ctx: InterpretContext, cur: Intent, *, resumed: bool = False) -> Intent:
    """``cur`` edited by the command; ``resumed``: ``cur`` is the tracking a hold froze
    (:func:`_unheld`), so taking it up again is a change by itself."""
    data = _base(sp, ctx, cur)
    changed = _apply_params(sp, ctx, data, cur) or resumed
    dropped, sp = _drop_and_swap(sp, ctx, data, cur)
    changed |= dropped
    changed |= sp.same is not None
    mentions = sp.mentions
    if cur.mode == "search":
        if sp.reshaped is not None and sp.reshaped.shape != cur.on_detect:
            w = sp.reshaped.words
            raise IntentError(f"{w!r}: the formation when found is a {cur.on_detect}", [w])
        if sp.shapes:
            data["on_detect"] = only_shape(sp.shapes, SEVERAL_ON_DETECT)
            changed = True
    else:
        enum = enumeration(sp, ctx)
        live = live_groups(ctx, cur)
        if enum is not None:
            flown = [tuple(g.targets) for g in cur.groups if not g.all_targets]
            if enumerated_targets(sp):  # "the blue car and the van: the first ..., ..."
                live = enumerated_targets(sp)
            elif len(enum) != len(live) and len(enum) == len(flown) == len(cur.groups):
                live = flown  # the groups flown now, not the live groups of the scene
            data["groups"] = enum_groups(sp, ctx, enum, live, cur)
            data["formation"] = enum[0].shape
            changed = True
        elif (sp.reshaped or sp.replaced) is not None and not sp.group_refs:
            if sp.reshaped is None:  # "a line instead of the circle": the circle's group
                sp = replace(sp, reshaped=sp.replaced)
            data["groups"] = _reshaped(sp, ctx, cur, mentions)
            changed = True
        elif _moved_shape(sp) is not None and not sp.group_refs:
            data["groups"] = _shape_moved(sp, ctx, cur)
            changed = True
        elif sp.individually and _per_target(sp) and _splits(sp, ctx, cur, data):
            changed = True
        elif sp.together and mentions and not sp.group_refs:
            groups, sources = groups_from_mentions(sp, ctx, mentions, cur.formation)
            drone_attach(sp, ctx, groups, sources)
            named = [n for g in groups for n in g.get("targets") or ()]
            whole = any(g.get("all_targets") for g in groups)
            data["groups"] = [*([] if whole else _kept_groups(sp, cur, ctx, named)), *groups]
            changed = True
        elif sp.respectively and len(sp.shapes) > 1 and mentions and not sp.group_refs:
            groups, sources = groups_from_mentions(sp, ctx, mentions, cur.formation)
            drone_attach(sp, ctx, groups, sources)
            named = [n for g in groups for n in g.get("targets") or ()]
            data["groups"] = [*_kept_groups(sp, cur, ctx, named), *groups]
            changed = True
        elif mentions and sp.shapes and not sp.group_refs and _switches(sp):
            # "switch to the blue car instead, keeping the grid": the new targets only
            groups, sources = groups_from_mentions(sp, ctx, mentions, cur.formation)
            drone_attach(sp, ctx, groups, sources)
            data["groups"] = groups
            changed = True
        elif sp.group_refs or (mentions and sp.shapes):
            _refuse_group_values(sp, live)
            groups = ref_groups(sp, ctx, live, cur, mentions, edit=True)
            if _same_groups(groups, cur, ctx) and not (
                resumed or sp.alt_abs or sp.alt_rel or sp.spacing_abs or sp.spacing_rel or sp.even
            ):
                w = " ".join(sp.raw.split())[:80]
                raise IntentError(f"nothing to change in {w!r}", [w.lower()])
            data["groups"] = groups
            changed = True
        elif mentions and _names_flown_groups(sp, mentions):
            # "car 1 at 30 m", "give car 1 10 drones": a setting of a group being flown
            data["groups"] = _set_on_groups(sp, ctx, cur, mentions)
            changed = True
        elif mentions:  # retarget: the new targets, each in the formation it is flown in
            _refuse_unread_predicate(sp)
            groups, sources = groups_from_mentions(sp, ctx, mentions, cur.formation)
            for g in groups:
                if g.get("targets"):
                    g["formation"] = inherit(ctx, cur, tuple(g["targets"]))[0] or g["formation"]
            drone_attach(sp, ctx, groups, sources)
            data["groups"] = groups
            changed = True
        elif sp.shapes:
            shape = only_shape(
                sp.shapes, f"{SEVERAL_NAMED} (e.g. 'group 1 circle, group 2 square')"
            )
            _refuse_shape_as_pointer(sp, cur)
            _refuse_singular_pointer(sp, cur)
            data["formation"] = shape
            kept = set(sp.kept)  # "all in a line, car 2 is fine": car 2's group stays
            data["groups"] = [
                g if kept & set(g.get("targets") or ()) else {**g, "formation": shape}
                for g in data["groups"]
            ]
            changed = True
        if sp.drones and not (mentions or sp.group_refs or enum):
            groups = [dict(g) for g in data["groups"]]
            drone_attach(sp, ctx, groups, [[]] * len(groups))
            data["groups"] = groups
            changed = True
    if not changed:
        w = " ".join(sp.raw.split())[:80]
        raise IntentError(f"nothing to change in {w!r}", [w.lower()])
    if data["mode"] == "track" and not data["groups"] and sp.dropped and not sp.mentions:
        # "disengage from all three targets": nothing left to follow -> hold where they are
        data.update(
            mode="stationary",
            tracking=False,
            hold_position=True,
            groups=_base(sp, ctx, cur)["groups"],
        )
    if data["mode"] == "track" and not data["groups"]:
        raise IntentError("the edit leaves no group to track", [])
    return _make(sp, ctx, **data)


#: Words of a clause after a stop that take a target up instead ("and take the blue car").
_TAKE_WORDS = frozenset(
    {
        "take",
        "now",
        "pick",
        "grab",
        "get",
        "instead",
        "switch",
        "swap",
        "move",
        "go",
        "onto",
        "over",
        "add",
    }
)
#: Words of a clause that only continue a list ("and the blue car", ", the van too").
_LIST_WORDS = frozenset({"and", "or", ",", "too", "also", "as", "well", "both", *ARTICLES})


def _after_stop(
    sp: Spans, a: int, stop_clause: int
) -> tuple[list[TargetMention], list[TargetMention]]:
    """Targets named after a stop phrase outside its clause: (those that continue its list,
    "stop following the red car and the blue car", "... . The van too."; those taken up
    instead, "... and take the blue car", "..., the blue car instead", "... . The van in a
    line."). A clause about later or someone else ("another unit will take the van", "the
    blue car and the van keep going") is neither; a bare next sentence (". The van.") is
    refused (stop it too, or take it up?)."""
    sid = sentence_ids(sp)
    listed: list[TargetMention] = []
    taken: list[TargetMention] = []
    last: list[TargetMention] | None = None
    for m in sp.mentions:
        c = sp.clause[m.a]
        if m.a < a or c == stop_clause:
            continue
        ks = [k for k, x in enumerate(sp.clause) if x == c and not m.a <= k < m.b]
        words = {sp.tokens[k].text for k in ks} - CLAUSE_PUNCT
        shaped = any(sp.clause[sh.k] == c for sh in sp.shapes)
        if words & _NOT_NOW_WORDS:
            last = None
        elif words & _TAKE_WORDS or shaped:  # "..., the van in a line": that one instead
            taken.append(m)
            last = taken
        elif sid[m.a] != sid[a] and words <= _LIST_WORDS:
            if words & _ALSO_WORDS:
                listed.append(m)  # "Stop tracking the red car. The van too."
                last = listed
            else:
                w = m.words
                raise IntentError(
                    f"{w!r} after the stop: stop it too, or track it instead? say 'and {w}' "
                    f"or 'track {w} instead'",
                    [w],
                )
        elif words <= _LIST_WORDS and "and" in words and not _continues(sp, c):
            (last if last is not None else listed).append(m)
        else:
            last = None
    return listed, taken


#: Words that put an order off or give it to someone else ("carry on with the search later",
#: "the other team will ...").
_LATER_WORDS = frozenset(
    """later tomorrow someone ready will 'll ll another unit units soon tonight""".split()
)
#: Words of a clause after a stop that speak of later or of someone else.
_NOT_NOW_WORDS = frozenset(
    {
        "later",
        "tomorrow",
        "after",
        "someone",
        "team",
        "ready",
        "will",
        "'ll",
        "ll",
        "another",
        "unit",
        "units",
        "when",
        "tell",
        "soon",
        "keep",
        "carry",
        "continue",
        "continues",
        "going",
        "goes",
        "stays",
        "stay",
        "still",
    }
)
#: Words that add a target to the list before ("... . The van too.").
_ALSO_WORDS = frozenset({"too", "also", "and", "well"})


def _continues(sp: Spans, c: int) -> bool:
    """The clause after ``c`` carries on an action ("... and the van keep going")."""
    later = {sp.tokens[k].text for k, x in enumerate(sp.clause) if x == c + 1}
    return bool(later & _NOT_NOW_WORDS)


def _names_only(sp: Spans, m: TargetMention) -> bool:
    """The clause of ``m`` holds nothing but it ("the blue car, ...", "for the blue car, ...")."""
    c = sp.clause[m.a]
    words = {sp.tokens[k].text for k, x in enumerate(sp.clause) if x == c and not m.a <= k < m.b}
    return words - CLAUSE_PUNCT <= {"for", "as", "about", "regarding", *ARTICLES}


def _stopped(sp: Spans, ctx: InterpretContext, cur: Intent | None) -> Intent:
    a, _b, _kind = sp.stop
    if sp.group_refs and not sp.mentions:  # "group 1 hold position": one group only
        w = sp.group_refs[0].words
        raise IntentError(
            f"{w!r}: one group cannot hold while the others track; say 'drop {w}' or "
            "'stop tracking' for the whole swarm",
            [w],
        )
    data = _base(sp, ctx, cur) if cur is not None else {"mode": "stationary", "raw_text": sp.raw}
    stop_clause = sp.clause[a]
    in_stop = [m for m in sp.mentions if sp.clause[m.a] == stop_clause]
    listed, taken = _after_stop(sp, a, stop_clause)
    in_stop += listed  # "stop following the red car and the blue car": both
    if not in_stop and not sp.track_k:  # "the blue car, you can stop it": that car only
        sid = sentence_ids(sp)
        in_stop = [
            m
            for m in sp.mentions
            if m.b <= a and sid[m.a] == sid[a] and _names_only(sp, m)  # not "... stopped, stop"
        ]
    whole = set(ctx.target_names)
    partial = [m for m in in_stop if not m.collective and set(m.names) != whole]
    if partial and cur is None:  # "don't track the van": nothing is being tracked
        w = sp.words(a, _b)
        raise IntentError(f"{w!r}: nothing is being tracked yet", [w])
    if partial and cur is not None and cur.mode == "track":
        alln = ctx.target_names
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
        dropped_forms = {g.formation for g in cur.groups if set(g.target_names(alln)) & drop}
        form = dropped_forms.pop() if len(dropped_forms) == 1 else cur.formation
        flown = {n for g in groups for n in g["targets"]}
        for m in taken:  # "... and take the blue car": it takes over the dropped formation
            new = [n for n in m.names if n not in flown and n not in drop]
            if new:
                groups.append({"targets": new, "formation": form, "drones": None})
                flown |= set(new)
        data["groups"] = groups
        if groups:
            _apply_shape_edit(sp, ctx, data)
            _apply_params(sp, ctx, data, cur)
            return _make(sp, ctx, **data)
    data["mode"] = "stationary"
    data["tracking"] = False
    # "hold station as a V": a stationary formation where the swarm is; a hold freezes every
    # group as it flies (the supervisor's hold plan keeps the shapes; an altitude moves them)
    reshaped = sp.shapes or sp.sizes or sp.spacing_abs or sp.spacing_rel or sp.spacing_factor
    data["hold_position"] = not reshaped
    _apply_shape_edit(sp, ctx, data)
    _apply_params(sp, ctx, data, cur)
    if reshaped:
        data["groups"] = []
    return _make(sp, ctx, **data)


def _apply_shape_edit(sp: Spans, ctx: InterpretContext, data: dict) -> None:
    if not sp.shapes:
        return
    shape = only_shape(sp.shapes, SEVERAL_NAMED)
    data["formation"] = shape
    data["groups"] = [{**dict(g), "formation": shape} for g in data.get("groups", [])]


def _resumed(sp: Spans, ctx: InterpretContext, cur: Intent | None) -> Intent:
    assert cur is not None
    data = _base(sp, ctx, cur)
    mode = sp.resume[2]
    if mode is None:
        if cur.groups:
            mode = "track"
        elif cur.search_region is not None:
            mode = "search"
        else:
            w = sp.words(sp.resume[0], sp.resume[1])
            raise IntentError(f"{w!r}: nothing to resume", [w])
    data["mode"] = mode
    data["tracking"] = mode == "track"
    data["hold_position"] = False
    _apply_params(sp, ctx, data, cur)
    if mode == "track":
        if sp.mentions:  # "resume tracking car 2": car 2 in the formation it was flown in
            groups, sources = groups_from_mentions(sp, ctx, sp.mentions, cur.formation)
            if not sp.shapes:
                for g in groups:
                    if g.get("targets"):
                        g["formation"] = inherit(ctx, cur, tuple(g["targets"]))[0]
            drone_attach(sp, ctx, groups, sources)
            data["groups"] = groups
        else:
            _apply_shape_edit(sp, ctx, data)
        if not data["groups"]:
            w = sp.words(sp.resume[0], sp.resume[1])
            raise IntentError(f"{w!r}: no targets to resume tracking", [w])
    else:
        if data.get("search_region") is None:
            w = sp.words(sp.resume[0], sp.resume[1])
            raise IntentError(f"{w!r}: no search region to resume", [w])
        if sp.shapes:
            data["on_detect"] = sp.shapes[0].shape
    return _make(sp, ctx, **data)

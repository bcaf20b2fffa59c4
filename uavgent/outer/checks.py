"""Outer layer, stage 6a: whole-command checks before composition (pure functions).

* :func:`without_background` sets aside the sentences that only report on a target ("We
  lost the red car.", "The blue car is a decoy."), refusing values said in them;
* the ``refuse_*`` checks raise :class:`~uavgent.intent.IntentError` naming the words at
  fault for commands no composition may read as an order: questions for information, an
  order addressed to one group about another target, a bound said for a value ("at least
  10 m"), a tracking verb negated or in a report ("the van shouldn't be tracked", "the van
  is being tracked"), and region words that cannot be one region ("excluding x < 50", "the
  northern forest", "double the area").

:func:`uavgent.outer.compose.compose` runs them first (decisions 039, 040).
"""

from __future__ import annotations

import itertools
import re
from dataclasses import replace

from uavgent.intent import IntentError, InterpretContext
from uavgent.outer.attach import sentence_ids
from uavgent.outer.spans import Spans

__all__ = [
    "refuse_addressed_group",
    "refuse_bounds",
    "refuse_negated_passive",
    "refuse_questions",
    "refuse_region_words",
    "without_background",
]

#: Words of a sentence that reports rather than orders ("We lost the red car.").
_REPORTERS = frozenset("yesterday earlier lost seen police decoy custody had was were".split())
#: First words of a question that asks for information, not an order ("Is the search still
#: going?"); "is it possible to ...", "could you ..." are requests.
_QUESTION_OPENERS = frozenset(
    """is are was were has have how what where when why which who did does do should shall
    must""".split()
)
#: Words before a question's first word that do not change what it asks ("sorry, um, is
#: ...").
_INTERJECTIONS = frozenset(
    "excuse me sorry pardon hey hi hello ok okay so um uh er erm well quick question".split()
)
#: Verbs right after a target that report on it ("the red car pulled over").
_REPORT_AFTER = frozenset(
    """is are was were has have had pulled stopped parked crashed turned went left seems
    seemed got escaped arrested caught abandoned split""".split()
)
#: Words of a sentence that asks for something, or adds to the order (never a report).
_REQUESTS = frozenset(
    "please kindly could would can will let's need want like i'd we'd wish hope".split()
)


def _passive_order(sp: Spans, k: int) -> bool:
    """Token ``k`` is a tracking verb in the passive of an order ("the blue car should also
    be followed", "is to be tracked", "have the van tracked"), not a past report ("we
    tracked it", "it has been followed")."""
    if k not in sp.track_k or not sp.tokens[k].text.endswith("ed"):
        return False
    if {t.text for t in sp.tokens[max(0, k - 6) : k]} & _NEGATIONS:
        return False
    j = k - 1
    while j >= 0 and sp.tokens[j].text in ("also", "too", "still", "then", "now"):
        j -= 1
    if j >= 0 and sp.tokens[j].text == "be":
        return True
    ends = {m.b: m for m in sp.mentions}  # "have the van tracked", "get it followed"
    m = ends.get(k)
    start = m.a if m is not None else k - 1 if sp.tokens[k - 1].text in ("it", "them") else k
    return start > 0 and sp.tokens[start - 1].text in ("have", "get", "want", "need")


def _reports(sp: Spans, ids: list[int], s: int, orders: set[int]) -> bool:
    """Whether part ``s`` of the command (by ``ids``) only reports on a target."""
    ks = [k for k, x in enumerate(ids) if x == s]
    words = {sp.tokens[k].text for k in ks}
    orders = {k for k in orders if not _passive_order(sp, k)}  # "... should be tracked"
    past = any(sp.tokens[k].text.endswith("ed") and k in orders for k in ks)  # "we tracked"
    described = any(  # "the red car is driving in circles": a target's doing, not an order
        m.b + 1 < len(sp.tokens)
        and ids[m.a] == s
        and sp.tokens[m.b].text in ("is", "are", "was", "were", "'s")
        and sp.tokens[m.b + 1].text.endswith("ing")
        for m in sp.mentions
    )
    passive = any(_passive_order(sp, k) for k in ks)
    ordered = (
        passive
        or any(k in orders and not sp.tokens[k].text.endswith("ed") for k in ks)
        or (any(ids[sh.k] == s for sh in sp.shapes) and not past and not described)
    )
    said = [sp.tokens[k].text for k in ks]
    last_time = any(a == "last" and b == "time" for a, b in itertools.pairwise(said))
    reported = (
        bool(words & _REPORTERS)
        or last_time
        or past
        or any(
            m.b < len(sp.tokens) and ids[m.a] == s and sp.tokens[m.b].text in _REPORT_AFTER
            for m in sp.mentions
        )
    )
    adds = any(  # "the red car too, I guess": an addition (not "too low")
        sp.tokens[k].text == "too"
        and (k + 1 >= len(sp.tokens) or not sp.tokens[k + 1].text.isalnum())
        for k in ks
    )
    return reported and not ordered and not adds and not words & _REQUESTS


def without_background(sp: Spans) -> Spans:
    """The command without its background: a sentence that only reports on a target ("We
    lost the red car.", "The blue car is a decoy.", "The red car pulled over.") names no
    target of the order of another sentence; a value in such a sentence, or a report on
    another target inside the order's sentence ("follow the van, the blue car is a decoy"),
    is refused (an order or a report?)."""
    if not sp.mentions:
        return sp
    orders = set(sp.track_k) | set(sp.search_k)
    sid = sentence_ids(sp)
    background = {s for s in set(sid) if len(set(sid)) > 1 and _reports(sp, sid, s, orders)}
    ordered = {n for m in sp.mentions if sid[m.a] not in background for n in m.names}
    if background and not ordered:
        # "The red car is driving in circles ... Follow them.": the order names nothing, its
        # targets and formations are in the report: refused
        said = [x for x in sp.mentions if sid[x.a] in background]
        shaped = [sh for sh in sp.shapes if sid[sh.k] in background]
        both_kinds = any(x.collective for x in said) and any(not x.collective for x in said)
        if shaped or both_kinds:  # "The suspects are in a red car. ... follow it"
            w = shaped[0].words if shaped else said[0].words
            raise IntentError(
                f"{w!r} is in a sentence that reports: which target, which formation? name "
                "them in the order",
                [w],
            )
    cid = sentence_ids(sp, (".", "!", "?", ",", ";", "-", "(", ")", "because", "since"))
    for s in set(cid):  # a report clause inside an order's sentence
        inside = [m for m in sp.mentions if cid[m.a] == s and sid[m.a] not in background]
        others = {n for m in sp.mentions if cid[m.a] != s and not m.collective for n in m.names}
        mine = {n for m in inside for n in m.names}
        if inside and others and not mine <= others and _reports(sp, cid, s, orders):
            w = inside[0].words
            raise IntentError(
                f"{w!r} in a clause that reports on it: is it to be tracked? give the order alone",
                [w],
            )
    if not background:
        return sp
    kept = tuple(m for m in sp.mentions if sid[m.a] not in background or set(m.names) <= ordered)
    shaped = {sid[sh.k] for sh in sp.shapes}
    ordering = [k for k in orders if sid[k] not in background] + [
        k for k in range(len(sid)) if sid[k] in shaped - background
    ]
    if not ordered or not ordering:
        return sp
    values = [*sp.alt_abs, *sp.alt_rel, *sp.spacing_abs, *sp.spacing_rel]
    stray = [v for v in values if sid[min(v.k, len(sid) - 1)] in background]
    if stray:
        w = stray[0].words
        raise IntentError(f"{w!r} is in a sentence that reports, not orders: is it an order?", [w])
    if len(kept) == len(sp.mentions):
        return sp
    shapes = tuple(sh for sh in sp.shapes if sid[sh.k] not in background)
    return replace(sp, mentions=kept, shapes=shapes)


def refuse_addressed_group(sp: Spans) -> None:
    """ "Team 2, follow the van", "Group 2: follow car 1": an order addressed to one group
    that names another target (a group follows its own target; which drones go where?)."""
    g = sp.group_refs[0] if sp.group_refs else None
    if g is None or g.b >= len(sp.tokens):
        return
    nxt = sp.tokens[g.b].text
    lead = ("should", "must", "will", "shall", "to", "now", "please", "keep", "continue")
    skip = 1 + (nxt in lead) + (g.b + 1 < len(sp.tokens) and sp.tokens[g.b + 1].text in lead)
    verb_next = any(g.b + j in sp.track_k for j in range(skip + 1)) or any(
        g.b + j in sp.track_k for j in (0, 1, 2) if nxt in lead
    )
    resumes = sp.resume is not None and sp.resume[0] in (g.b, g.b + 1, g.b + 2)
    if resumes and any(m.a > g.b for m in sp.mentions):  # "group 2 keep following the van"
        verb_next = True
        sp = replace(sp, track_k=(*sp.track_k, sp.resume[0]))
    if nxt not in (",", ":", "-") and not verb_next:
        return
    if any(m.a < g.a for m in sp.mentions) or any(k < g.a for k in sp.track_k):
        return  # "follow car 1 with group 2, ...": not an addressee
    if any(m.a > g.b for m in sp.mentions) and any(k >= g.b for k in sp.track_k):
        raise IntentError(
            f"{g.words!r}: an order to one group that names a target; to move a group to "
            "another target say 'switch car 2 to car 1', or give the order to the whole swarm",
            [g.words],
        )


#: Words that make a question a request ("is it possible to ...", "... could you ...").
_ASKS_FOR = frozenset(
    "possible ok okay alright fine feasible could would can will please mind".split()
)


def refuse_questions(sp: Spans) -> None:
    """A command whose only sentences with an order in them are questions for information
    ("Is the search of the forest still going?") is refused: a question is not an order."""
    sid = sentence_ids(sp)
    toks = [t.text for t in sp.tokens]
    if len(toks) > 2 and toks[0] in ("should", "shall", "do", "must") and toks[1] in ("i", "we"):
        w = " ".join(sp.raw.split())[:80]  # "should I track the van", "shall we go higher?"
        raise IntentError(f"{w!r} is a question, not an order; say what the swarm should do", [w])
    order_sents = {sid[k] for k in (*sp.track_k, *sp.search_k)} | {sid[r.k] for r in sp.regions}
    order_sents |= {sid[sh.k] for sh in sp.shapes}
    if not order_sents:  # "where is the red car?": a target named only in a question
        order_sents = {sid[m.a] for m in sp.mentions}
    if not order_sents:
        return
    for s in order_sents:
        ks = [k for k, x in enumerate(sid) if x == s]
        first = next(  # "Excuse me, is the person still in the forest?": "is"
            (toks[k] for k in ks if toks[k].isalpha() and toks[k] not in _INTERJECTIONS), ""
        )
        asks = toks[ks[-1]] == "?" and first in _QUESTION_OPENERS
        requests = bool({toks[k] for k in ks} & _ASKS_FOR)  # "is it possible to", "could"
        if not asks or requests:
            return
    w = " ".join(sp.raw.split())[:80]
    raise IntentError(f"{w!r} is a question, not an order; say what the swarm should do", [w])


#: Words that make a number a bound, not a value ("at least 10 m high", "below 30 m").
_BOUND_WORDS = frozenset(
    {
        "least",
        "most",
        "minimum",
        "maximum",
        "min",
        "max",
        "below",
        "above",
        "under",
        "over",
        "beneath",
        "exceeding",
        "than",
        "upwards",
        "within",
    }
)
#: Words that may stand between a bound word and its number ("a minimum altitude of 12 m").
_BOUND_FILLER = frozenset(
    {
        "of",
        "a",
        "an",
        "the",
        "altitude",
        "height",
        "elevation",
        "alt",
        "spacing",
        "distance",
        "separation",
        "gap",
        "spaced",
        "apart",
        "at",
        "fly",
        "flying",
        "stay",
        "keep",
    }
)


def refuse_bounds(sp: Spans) -> None:
    """An altitude or spacing said as a bound ("at least 10 m high", "minimum 3 m between
    drones", "below 30 m") is refused: the intent holds one exact value, and taking the
    bound as the value could be wrong either way."""
    for length in (*sp.alt_abs, *sp.spacing_abs):
        v = next((k for k in range(length.k, len(sp.tokens)) if sp.tokens[k].num is not None), None)
        if v is None:
            continue
        after = [t.text for t in sp.tokens[v + 1 : v + 5] if t.text not in ("m", "ft", ",")]
        if after[:1] in (["minimum"], ["maximum"], ["max"], ["min"]) or after[:2] in (
            ["at", "least"],
            ["at", "most"],
            ["or", "more"],
            ["or", "less"],
            ["or", "higher"],
            ["or", "lower"],
            ["or", "above"],
            ["or", "below"],
        ):
            w = sp.words(v, v + 1) + " " + " ".join(after[:2])  # "at 10 m, at least"
            raise IntentError(
                f"{w!r} is a bound, not a value: say the exact altitude or spacing to fly", [w]
            )
        k = v - 1
        while k >= 0 and (
            (sp.tokens[k].text in _BOUND_FILLER and sp.tokens[k].text != "at")
            or (sp.tokens[k].text == "." and k > 0 and sp.tokens[k - 1].text in ("min", "max"))
        ):
            k -= 1
        if k >= 0 and sp.tokens[k].text in _BOUND_WORDS:
            a = (
                k - 1
                if k > 0
                and sp.tokens[k - 1].text in ("at", "no", "not", "more", "less", "lower", "higher")
                else k
            )
            w = sp.words(a, v + 1)
            raise IntentError(
                f"{w!r} is a bound, not a value: say the exact altitude or spacing to fly", [w]
            )


#: Negations and question words before a tracking verb ("the van shouldn't be tracked").
_NEGATIONS = frozenset(
    {
        "not",
        "n't",
        "never",
        "no",
        "shouldn't",
        "mustn't",
        "won't",
        "can't",
        "cannot",
        "doesn't",
        "don't",
        "didn't",
        "isn't",
        "aren't",
        "wasn't",
        "needn't",
        "untracked",
        "unfollowed",
    }
)


def refuse_negated_passive(sp: Spans) -> None:
    """A tracking verb in the passive with a negation or as a question ("the van shouldn't be
    tracked", "should the van be tracked?") is not an order to track: refused, naming it."""
    toks = [t.text for t in sp.tokens]
    for k in sp.track_k:
        j = k - 1
        while j >= 0 and toks[j] in ("need", "needs", "to", "be", "any", "longer", "even"):
            j -= 1
        if j >= 0 and toks[j] in _NEGATIONS and sp.stop is None:  # "doesn't need following"
            w = " ".join(toks[j : k + 1])
            raise IntentError(
                f"{w!r} is not an order to track; to stop tracking a target, say 'drop ...'", [w]
            )
        if not toks[k].endswith("ed"):
            continue
        j = k - 1
        while j >= 0 and toks[j] in ("also", "still", "already", "just", "now"):
            j -= 1
        if j >= 0 and toks[j] in ("being", "been", "was", "is", "are"):  # not "if ... were"
            w = " ".join(toks[max(0, j - 1) : k + 1])  # "the van is being tracked": a report
            raise IntentError(f"{w!r} reports, it does not order: say 'track ...'", [w])
        before = toks[max(0, k - 6) : k]
        if "be" not in before and "been" not in before:
            continue
        if set(before) & _NEGATIONS:
            w = " ".join(before[-3:] + [toks[k]])
            raise IntentError(
                f"{w!r} is not an order to track; to stop tracking a target, say 'drop ...'", [w]
            )


#: A part of a region left out ("excluding x < 50", "but not y > 100"), or a part reported
#: done ("x < 50 already searched"): the rest is not one box, and taking the part is wrong.
_RX_REGION_MINUS = re.compile(
    r"\b(?:excluding|exclude|except(?: for)?|but (?:skip|not)|skip(?:ping)?|outside(?: of)?"
    r"|minus|other than|ignor(?:e|ing)|apart from|not|leav(?:e|ing) out|without|avoid(?:ing)?)"
    r"(?: the (?:part|strip|area|region|bit|zone|band))?(?: where| with| of)?"
    r" (?:x|y|from|between|within|\(|\[|the (?:box|square|circle|strip))"
    r"|\b[xy] ?(?:<|>|<=|>=|=|from|between)[^.;]{0,30}\b(?:already (?:searched|done|covered"
    r"|cleared|checked)|(?:is|are|was|has been|have been)"
    r" (?:done|searched|covered|cleared|checked))"
    # "the forest minus the clearing", "except the car park": a hole in the region
    r"|\b(?:excluding|except(?: for)?|minus|apart from|other than(?! that)|leaving out)\b"
)
#: A compass word beside a named region ("the northern forest", "the forest north").
_COMPASS = r"(?:north|south|east|west)(?:ern)?(?:(?: - |[- ])?(?:east|west)(?:ern)?)?"


def refuse_region_words(sp: Spans, ctx: InterpretContext) -> None:
    """Region words that cannot be read as one region: a part left out or reported done, a
    compass word on a named region with no extent ("search northern forest"), a diagonal
    shift, "double the area" (twice the area or twice the sides?)."""
    text = sp.prepared
    bad = None
    if sp.regions or sp.side_bound or sp.half or sp.search_k or sp.shift or sp.expand:
        bad = _RX_REGION_MINUS.search(text)
    if bad is None and ctx.regions:
        names = "|".join(re.escape(n.replace("_", " ")) for n in ctx.regions)
        bad = re.search(rf"\b{_COMPASS} (?:{names})\b", text) or re.search(
            rf"\b(?:{names})(?: ?'s)?(?: ?,)?(?: (?:to|in|on) the)? {_COMPASS}(?![-a-z])"
            r"(?: (?:edge|side|end|corner|strip|part|bit)\b|\b(?! (?:of|half|part|side|third"
            r"|quadrant|quarter|edge|end|corner|strip|sector|portion|bit|area|zone)))",
            text,
        )
    if bad is None and sp.shift is not None:
        bad = re.search(r"\b(?:north|south)[- ]?(?:east|west)\b", text)
    if bad is None:
        bad = re.search(r"\b(?:double|triple|halve) (?:the |its )?(?:area|size)\b", text)
    if bad is not None:
        w = bad.group(0)
        raise IntentError(
            f"{w!r}: this cannot be read as one search region; give the region to search "
            "(corners, or a named region and its part: 'the northern half of the forest')",
            [w],
        )

"""Outer layer, stage 4: account for every meaningful word, or refuse (decision 019).

After the span finders (:mod:`uavgent.outer.spans`) have read a command, every number,
unit, ordinal and every word that changes what the swarm does
(:data:`~uavgent.outer.lexicon.MEANINGFUL_WORDS`) must have been read by one of them;
vague amounts (:data:`~uavgent.outer.lexicon.VAGUE_WORDS`: "a couple of metres", "big")
and actions the swarm does not have (:data:`~uavgent.outer.lexicon.UNSUPPORTED_WORDS`:
"land", "turn off collision avoidance") are refused wherever they stand. A misreading is
worse than a refusal.

>>> from uavgent.intent import IntentError, InterpretContext
>>> from uavgent.outer.spans import find_spans
>>> from uavgent.outer.tokens import tokenise
>>> ctx = InterpretContext(n_drones=24, target_names=("car1", "car2"))
>>> try:
...     account(find_spans(tokenise("follow car 2 in a circle, seven", ctx), ctx))
... except IntentError as err:
...     print(err.words)
['seven']
"""

from __future__ import annotations

from uavgent.intent import IntentError
from uavgent.outer.lexicon import (
    EDIT_WORDS,
    EVEN_SPLIT_WORDS,
    MEANINGFUL_WORDS,
    RX_BAD_NUMBER,
    RX_UNSUPPORTED_PHRASE,
    RX_VAGUE_PHRASE,
    SHAPE_QUALIFIERS,
    SHAPE_WORDS,
    UNIT_FACTOR,
    UNIT_NAMES_UNSUPPORTED,
    UNSUPPORTED_WORDS,
    VAGUE_BEFORE_NUMBER_OK,
    VAGUE_WORDS,
)
from uavgent.outer.spans import Spans
from uavgent.outer.tokens import sentence_numbers

__all__ = ["account"]

#: Words after "some" that make it a vague amount ("some drones", "some distance").
_SOME_AMOUNTS = frozenset(
    "drone drones uav uavs of metres meters m feet distance space room more height altitude "
    "spacing separation targets target cars car vehicles groups extra time".split()
)
#: Function words after "some" ("some in circles"): "some" stands for targets or drones.
_FUNCTION = frozenset("in on at with to for of and or are will go get stay take follow".split())
#: Nouns after "fire" that make it the fire service, not an order to fire.
_FIRE_SERVICE = frozenset(
    "service services brigade department crew crews engine engines chief fighter fighters "
    "truck trucks station officer officers appliance".split()
)


#: First words of a sentence that tells, not orders ("He's 74 and has a bad hip.", "We've
#: been walking since six this morning.").
_TELLERS = frozenset(
    """he she we i they it there he's she's we've we're we'd i've i'm they're they've it's
    there's""".split()
)
#: Words that make a telling sentence a request or a value after all ("I want 20.").
_NOT_CHATTER = frozenset(
    """want wants need needs like prefer would could can should must please make keep set use
    go fly put give let try stay hold hover move follow track search expect expected mean
    meant said say think thinking thought guess suggest suggested maybe perhaps whatever
    about around roughly approximately better best safer safe plenty too enough rather instead
    easier good fine ok okay up down high low see seen seeing visible spot""".split()
)


def chatter(sp: Spans) -> set[int]:
    """Tokens of sentences that only tell the operator's story in a command of several
    sentences: a sentence that starts with a teller ("he", "we've", "it") and that no span
    read anything from (no target, shape, value, region, verb), with no unit, no request
    and no negation, of at least four words. Their numbers are no parameters ("He's 74",
    "since six this morning", "blowing 20 knots")."""
    sid = sentence_numbers(sp.tokens, (".", "!", "?", ";"))
    if len(set(sid)) < 2:
        return set()
    read = {
        *sp.track_k,
        *sp.search_k,
        *(m.a for m in sp.mentions),
        *(g.a for g in sp.group_refs),
        *(sh.k for sh in sp.shapes),
        *(r.k for r in sp.regions),
        *(v.k for v in (*sp.alt_abs, *sp.alt_rel, *sp.spacing_abs, *sp.spacing_rel)),
    }
    out: set[int] = set()
    for n in set(sid):
        ks = [k for k, x in enumerate(sid) if x == n]
        words = [sp.tokens[k].text for k in ks]
        if words[0] not in _TELLERS or read & set(ks) or set(words) & _NOT_CHATTER:
            continue
        if any(sp.structural[k] for k in ks) or "?" in words:
            continue
        if sum(w.isalpha() for w in words) < 4:  # "It's 20.": a value, said short
            continue
        if set(words) & (MEANINGFUL_WORDS | set(UNIT_FACTOR) | set(SHAPE_WORDS)):
            continue
        out |= set(ks)
    return out


def account(sp: Spans, colours: frozenset[str] = frozenset()) -> None:
    """Refuse a command whose meaningful words were not all placed.

    ``colours`` are the colours of the targets' labels: one left unplaced picks a target
    the reading lost ("follow the red or blue cars").

    Raises
    ------
    IntentError
        Naming the unsupported action, the vague amount or the words no span placed.
    """
    used = set(sp.enum_markers) | set(range(len(sp.tokens))).difference(sp.unclaimed)
    used |= chatter(sp)
    vague, unsupported, unplaced = [], [], []
    m = RX_UNSUPPORTED_PHRASE.search(sp.prepared)
    if m:
        unsupported.append(m.group())
    m = RX_VAGUE_PHRASE.search(sp.prepared)
    if m:
        vague.append(m.group())
    for k, t in enumerate(sp.tokens):
        w = t.src or t.text
        if RX_BAD_NUMBER.match(t.text):
            raise IntentError(f"{w!r} is not a number", [w])
        if k in used:
            continue
        if t.text in ("high", "low") and (sp.alt_abs or sp.alt_rel):
            continue  # "follow car 3 low, at 5 m": the number says how low
        after = sp.tokens[k + 1].text if k + 1 < len(sp.tokens) else ""
        if t.text in SHAPE_QUALIFIERS and (after in SHAPE_WORDS or after == "formation"):
            raise IntentError(
                f"'{w} {after}': no formation is a {w} {after}; name one of the formations "
                "as it is (grid, circle, square, line, v, cross, spiral, triangle, cube, sphere)",
                [f"{w} {after}"],
            )
        spacing_words = ("spread", "tight", "big", "bigger", "wider", "larger", "loosen")
        if t.text in spacing_words and (sp.spacing_abs or sp.spacing_rel):
            continue  # "keep them spread five metres apart": the number says how far
        if t.text == "tight" and k and sp.tokens[k - 1].text in ("sit", "hold", "stay"):
            continue  # "sit tight": hold (an idiom, not a spacing)
        if t.text in VAGUE_BEFORE_NUMBER_OK and after and sp.tokens[k + 1].num is not None:
            continue  # "a comfortable six metres apart": the number says it
        if t.text == "fire" and after in _FIRE_SERVICE:
            continue  # "liaison from the fire service": who speaks, not an action
        if t.text in colours and after in ("light", "lights"):
            continue  # "jumped a red light": no target
        if t.text == "some" and after.isalpha() and after not in _SOME_AMOUNTS | _FUNCTION:
            continue  # "some power lines", "no rush, well, some rush": no amount of the swarm
        if t.text in VAGUE_WORDS:
            vague.append(w)
        elif t.text in UNSUPPORTED_WORDS:
            unsupported.append(w)
        if t.text in EVEN_SPLIT_WORDS or (t.text in EDIT_WORDS and t.text in sp.edit_words):
            continue
        numeric = t.num is not None or t.ordinal is not None or t.text in UNIT_FACTOR
        meaningful = t.text in MEANINGFUL_WORDS or t.text in colours
        if numeric or meaningful or t.text in UNIT_NAMES_UNSUPPORTED:
            unplaced.append(w)
    if unsupported:
        raise IntentError(
            f"{', '.join(map(repr, unsupported))}: not something this swarm can do", unsupported
        )
    if vague:
        raise IntentError(
            f"{', '.join(map(repr, vague))} cannot be grounded to an exact value or "
            "target; say it with a number or a name",
            vague,
        )
    if unplaced:
        raise IntentError(
            f"could not place {', '.join(map(repr, unplaced))} in the command; "
            "rephrase so that each number and word has one meaning",
            unplaced,
        )

"""Stage 1b of the outer pipeline: the operator's own corrections, applied to the text.

"... at twenty metres. No wait, make that twenty-five", "..., two-point-five apart, no,
sorry, three-point-five apart", "a triangle - actually, no, make that a spiral": the value
after a correction marker replaces the last value of the same kind before it, and the
marker is removed, so the later stages read one order. Only numbers (with their units)
and shape words are replaced; a correction of anything else is left for the interpreter,
which refuses the marker it cannot place.
"""

from __future__ import annotations

import re

from uavgent.intent import IntentError
from uavgent.outer.numbers import find_quantities

__all__ = ["apply_corrections"]

#: A self-correction marker ("no wait, make that", "correction,", "no, sorry,").
RX_CORRECTION = re.compile(
    r"(?:(?<=[\s,.;:-])|^)(?:no wait|no,? sorry|sorry,? no|correction|actually,? no"
    r"|(?:no,? )?i mean"
    r"|(?:no,? (?:no,? )?)?(?:i meant|i want to say|i wanted to say|i want say|i wanted say"
    r"|i mean to say)"
    r"|scratch that|no,? make (?:that|it)"
    r"|no,? not (?:a |an |the )?(?!(?:car|van|group|target|vehicle|truck|team|unit|number"
    r"|drone)s?\b)[a-z]+,?(?: make(?: it| that)?)?)"
    r"(?:,)?(?: make (?:that|it))?(?:,)?\s+"
)
#: Weaker markers ("no, a square", "sorry, 30 m", "make it 25 m", "actually a square"):
#: a correction only when a number or a formation word follows (checked in the code).
RX_WEAK_CORRECTION = re.compile(
    r"(?:(?<=[\s,.;:-])|^)(?:no,? no,?|no ?,|sorry,?|actually,?|make (?:it|that)|rather)"
    r"\s+(?=(?:an? |the )?(?P<w>[a-z0-9.]+))"
)
#: "3D" / "3-d" before a shape is a qualifier, not a number.
RX_3D = re.compile(
    r"\b(?:3 ?-?d|(?:3|three)[ -]?dimensional) (?=(?:cube|sphere|shape|formation|box)\b)"
)


def apply_corrections(text: str, shape_words: frozenset[str]) -> str:
    """``text`` (normalised) with each self-correction applied (see the module docstring).

    >>> apply_corrections("at 20 m. no wait, make that 25.", frozenset())
    'at 25 m. .'
    >>> shapes = frozenset({"triangle", "spiral"})
    >>> apply_corrections("in a triangle - actually, no, make that a spiral", shapes)
    'in a spiral - '
    """
    text = RX_3D.sub("", text)
    for _ in range(8):  # each pass applies the first correction left
        m = RX_CORRECTION.search(text) or _weak_marker(text, shape_words)
        if m is None:
            return text
        before, after = text[: m.start()], text[m.end() :]
        end = _clause_end(after)
        new, rest = after[:end], after[end:]
        done = _replace_number(before, new) or _replace_shape(before, new, shape_words)
        if done is None:
            # nothing to replace here: one plain marker is left, which a later stage places
            # (a corrected target: "the van, correction, the red car") or refuses, never drops
            return before.rstrip() + " , correction , " + after
        replaced, tail = done
        # "..., scratch that, a triangle is better -- and keep them at 20 m", "in square - no,
        # I wanted to say in a line - at 15 metres": the order that goes on after the
        # corrected value is kept, never dropped (words that only repeat its role are not)
        text = replaced + (tail if _goes_on(tail, shape_words) else "") + rest
    return text


def _weak_marker(text: str, shape_words: frozenset[str]) -> re.Match[str] | None:
    """The first weak marker followed by a number or formation word that a value or
    formation before it can take (else None: the words are left as they are)."""
    for m in RX_WEAK_CORRECTION.finditer(text):
        w = m.group("w").rstrip(".")
        if not (w in shape_words or w[:1].isdigit()) or not text[: m.start()].strip():
            continue
        before, after = text[: m.start()], text[m.end() :]
        new = after[: _clause_end(after)]
        if _replace_number(before, new) or _replace_shape(before, new, shape_words):
            return m
    return None


#: A noun whose number is an id ("car 2", "group 3"): that number is not a quantity.
_RX_ID_BEFORE = re.compile(
    r"\b(?:car|cars|van|vehicle|truck|target|group|team|unit|drone|squad|number|no)\s*$"
)
#: Words that name a target or group in a correction.
_RX_NAMES_TARGET = re.compile(
    r"\b(?:car|cars|van|vans|vehicle|truck|sedan|suv|target|group|team|red|blue|white|black"
    r"|green|yellow|silver|grey|gray)\b"
)
#: A conjunction after a corrected value: what follows is more of the order.
_RX_GOES_ON = re.compile(r"\b(?:and|then|also|plus)\b")


def _clause_end(s: str) -> int:
    m = re.search(r"\.(?!\d)|[;!?]|,(?! ?(?:m|metres?|meters?)\b)", s)
    return m.start() if m else len(s)


def _goes_on(tail: str, shape_words: frozenset[str]) -> bool:
    """Whether the words after a corrected value carry more of the order: a conjunction, a
    number or a formation ("and keep them at 20 m", "- at 15 metres"), not a repeated role
    word ("... make that 3 m apart")."""
    if _RX_GOES_ON.search(tail) or _shape_words(tail, shape_words):
        return True
    try:
        return bool(find_quantities(tail))
    except IntentError:
        return True  # an unreadable number there is refused later, never dropped


def _replace_number(before: str, new: str) -> tuple[str, str] | None:
    """``before`` with its last number replaced by the one number of ``new``, and the words
    of ``new`` after that number; None when that is not how the correction reads."""
    try:
        olds, news = find_quantities(before), find_quantities(new)
    except IntentError:
        return None
    if len(news) != 1 or not olds:
        return None
    q = news[0]
    if _RX_ID_BEFORE.search(new[: q.start]):  # "scratch that, track car 2": a target, not 2 m
        return None
    # the number of the role the correction names ("..., correction, 4 m apart": the spacing)
    role = _role(new[: q.start], new[q.end :])
    if role is None:
        lengths = [  # numbers with a unit or a role (not "car 3", not a call sign)
            o for o in olds if o.unit or _role(before[: o.start], before[o.end :]) is not None
        ]
        old = lengths[-1] if lengths else olds[-1]
        if len(lengths) > 1:
            return None  # "at 20 m, 5 m apart, sorry, 8 m": which one? (a bare one is fine)
        if _shape_words(new[q.end :], frozenset(_SHAPE_NOUNS)):
            return None  # "..., no, a 10 m circle": a size, not the number before
    else:
        same = [o for o in olds if _role(before[: o.start], before[o.end :]) == role]
        if not same:
            return None  # the role was not given before: not a correction of a number
        old = same[-1]
    unit = q.unit or old.unit
    value = f"{q.value:.12g}" + (" m" if unit else "")
    return before[: old.start] + value + before[old.end :], new[q.end :]


#: The words that say what a number is: spacing, altitude, drone count or formation size.
_ROLE_AFTER = (
    (
        "spacing",
        re.compile(
            r"^\s*(?:m|metres?|meters?|ft|feet|foot)?\s*(?:apart|spacing"
            r"|separation|between|spaced|gaps?)\b"
        ),
    ),
    (
        "altitude",
        re.compile(
            r"^\s*(?:m|metres?|meters?|ft|feet|foot)?\s*(?:up|high|altitude"
            r"|height|agl|above)\b"
        ),
    ),
    ("drones", re.compile(r"^\s*(?:drones?|uavs?)\b")),
    (
        "size",
        re.compile(
            r"^\s*(?:m|metres?|meters?)?\s*(?:radius|diameter|wide|across"
            r"|on a side|sides?)\b"
        ),
    ),
)
_ROLE_BEFORE = (
    ("spacing", re.compile(r"\b(?:spacing|separation|distance)(?: of| to| at| is| =)?\s*$")),
    ("altitude", re.compile(r"\b(?:altitude|height|at|elevation)(?: of| to| is| =)?\s*$")),
    ("size", re.compile(r"\b(?:radius|diameter|width|side)(?: of| is| =)?\s*$")),
)


def _role(before: str, after: str) -> str | None:
    """The role of a number from the words right after it, then right before it."""
    for role, rx in _ROLE_AFTER:
        if rx.search(after[:40]):
            return role
    for role, rx in _ROLE_BEFORE:
        if rx.search(before[-30:]):
            return role
    return None


#: Words that may stand before the corrected formation ("no, I meant in a square").
_SHAPE_LEAD = frozenset(
    "a an the in into with as to make it that i meant mean one formation shape pattern of".split()
)
#: Shape nouns after a corrected number that make it something else ("a 10 m circle").
_SHAPE_NOUNS = frozenset(
    "circle circles square squares line lines grid cross triangle cube sphere spiral ring".split()
)
#: "v" is a formation only after a formation slot ("with v", "a v", "formation v").
_RX_V_SLOT = re.compile(r"(?:\ba|\ban|\bwith|\bin|\bformation|\bmake(?: it)?)\s+$")


def _shape_words(text: str, shape_words: frozenset[str]) -> list[re.Match[str]]:
    return [
        m
        for m in re.finditer(r"[a-z]+", text)
        if m.group() in shape_words or (m.group() == "v" and _RX_V_SLOT.search(text[: m.start()]))
    ]


def _replace_shape(before: str, new: str, shape_words: frozenset[str]) -> tuple[str, str] | None:
    """``before`` with its last formation word replaced by the one of ``new``, and the words
    of ``new`` after it; None when that is not how the correction reads."""
    new_shapes = _shape_words(new, shape_words)
    if len(new_shapes) != 1:
        return None
    if _RX_NAMES_TARGET.search(new[: new_shapes[0].start()]):
        return None  # "..., correction, car 1 in a line": that car's shape (the interpreter's)
    olds = _shape_words(before, shape_words)
    if not olds:
        return None
    lead = new[: new_shapes[0].start()]
    if find_quantities(lead) or set(re.findall(r"[a-z]+", lead)) - _SHAPE_LEAD:
        return None  # "..., no, a 10 m circle", "..., a bigger circle": not just the shape
    o, n = olds[-1], new_shapes[0]
    return before[: o.start()] + n.group() + before[o.end() :], new[n.end() :]

"""Outer layer: ground a natural-language command into an :class:`~uavgent.intent.Intent`.

:class:`Interpreter` is the backend protocol. :class:`RuleInterpreter` (the default) is a
deterministic, dependency-free implementation of the paper's "Motion Descriptor" prompt
(appendix), applied literally:

1. ``mode`` is ``"track"`` if the command mentions tracking, following, escorting or
   keeping a formation around (moving) targets -- verbs *track, follow, chase, pursue,
   escort, shadow, dragnet* or a grounded target mention; ``"search"`` if it mentions
   searching, scanning, exploring or patrolling (*search, scan, explore, patrol, sweep,
   comb, survey, locate, find, look for*); ``"stationary"`` otherwise. Search wins over
   track (a search command's "encircle the person" is what happens on detection).
2. ``tracking`` is ``mode == "track"``.
3. each group corresponds to one target mentioned ("car 1", "car1", "car one", "the
   first car", "the red car" via ``context.target_labels``). Collective mentions ("the
   cars", "all three", "the suspects", "the group of cars", "all the targets") give ONE
   group with ``all_targets=True``; "each car"/"every target" gives one group per target.
4. ``formation`` is the shape mentioned (aliases: ring/encircle/encirclement/surround/
   dragnet -> circle, wedge/vee/chevron -> v, plus -> cross, box -> cube, lattice ->
   grid, column/row -> line), ``"grid"`` if none.
5. ``even_split`` is true only for the words *evenly*, *equally*, *balanced*.
6. ``spacing``: the number given ("3 m", "three metres", "1.5m apart", "spacing of 4"),
   default 2 m. Units m / metre(s) / meter(s) / cm / ft / foot / feet / km.

Beyond the prompt: altitude ("at 15 m altitude", "fly at twenty metres", "height 12",
"fly higher"), search regions (named, boxes, polygons, "within R m of (x, y)"), the
formation taken on detection, multi-group shape lists, drone counts per group, and edits
of the current intent.

Fresh command vs edit (decided in this order)
---------------------------------------------
* A *stop* phrase ("stop", "stop tracking ...", "hold position", "halt", "freeze",
  "don't follow ...") with no new mode verb edits the current intent (or an empty one):
  mode ``stationary``, ``tracking`` false, ``hold_position`` true, groups kept.
  "stop tracking car 2" drops only car 2 (stationary when no group is left).
* A *resume* phrase ("resume", "resume tracking", "continue following", "track ...
  again") with a current intent and no other mode verb restores track (or search) mode
  on the current groups (or region).
* A command with a mode verb (track/search words above) is FRESH: built from defaults,
  nothing is carried over from ``current``.
* Otherwise, with a current intent, it is an EDIT: the new intent is ``current`` with
  only the mentioned things changed (formations, groups, spacing, altitude, even split,
  region) and ``raw_text`` replaced. An edit that changes nothing is an error.
* Otherwise (no current intent): edit words ("now", "change", "switch", "instead",
  "set", "increase", "make it/them/group ...", "group 2", relative changes) are an
  :class:`IntentError` (nothing to edit); a command that mentions targets is a fresh
  track command; one with only a shape/parameters is a fresh stationary command; a
  command with nothing recognisable is an :class:`IntentError`.

Grounding failures always raise :class:`IntentError` naming the words at fault: unknown
targets ("car 7"), ambiguous ones ("the car" with three cars), unsupported shapes
(hexagon, star, ...), regions without area, search without a region, altitude/spacing
outside the context limits, "group 4" with three groups, shape/group count mismatches.

Every meaningful word is accounted for, or the command is refused (decision 019): a
number, unit, ordinal, edit or negation word the passes did not place, a vague amount
("a couple of metres", "big", "rooftop height") or an action the swarm does not have
("land", "turn off collision avoidance") raises :class:`IntentError` naming it. A length
with no spacing/altitude keyword is refused ("follow car 2, 8 m": spacing or altitude?)
unless it directly follows a shape ("a circle 3 m"). Numbers come from
:mod:`uavgent.outer.numbers` (exact, pint units, radio digit runs; ambiguous ones
refused), regions from :mod:`uavgent.outer.regions` (a lark grammar; explicit
coordinates beat a named region), misspelt command words are corrected by
:mod:`uavgent.outer.typos`. Formation sizes ("a circle of radius 5 m", "10 m on a side")
set :attr:`~uavgent.intent.Intent.formation_size`. Structure words: "together" (one
combined group), "individually" / "each in its own", "the other two" / "the rest",
"except" / "nothing on", "drop" / "forget" / "leave", "swap the formations of ...",
"same formation" / "in that formation", "respectively" / "in that order"; call signs and
radio words ("Rescue Two: ...", "..., over") carry no order.

The word lists, tables and regular expressions are data in :mod:`uavgent.outer.lexicon`.

The pipeline
------------
Each stage is a pure function in its own module, with its own tests:

1. normalise (:mod:`uavgent.outer.normalise`): unicode, dashes, minus signs, number
   formats; self-corrections (:mod:`uavgent.outer.corrections`);
2. tokens (:mod:`uavgent.outer.tokens`): numbers with units (:mod:`uavgent.outer.numbers`),
   typo correction against the lexicon (:mod:`uavgent.outer.typos`);
3. typed spans (:mod:`uavgent.outer.spans`): numbers by role, targets, groups, formations,
   regions (:mod:`uavgent.outer.regions`), mode and edit verbs, structure words;
4. accounting (:mod:`uavgent.outer.accounting`): every meaningful word placed, or refused;
5. attachment (:mod:`uavgent.outer.attach`): which formation / count / targets go together;
6. composition (:mod:`uavgent.outer.compose`; whole-command checks first,
   :mod:`uavgent.outer.checks`) against the current intent, then
   :func:`~uavgent.intent.require_valid` (``check_intent`` in the context).

Deterministic and pure; typically 0.1-0.5 ms per command.
"""

from __future__ import annotations

import re

from uavgent.backend import Backend
from uavgent.intent import Intent, IntentError, InterpretContext
from uavgent.outer.accounting import account
from uavgent.outer.base import Interpreter
from uavgent.outer.compose import compose
from uavgent.outer.lexicon import (
    COLORS,
    EVEN_SPLIT_WORDS,
    RX_UNDO,
    SHAPE_WORDS,
    UNSUPPORTED_SHAPES,
)
from uavgent.outer.normalise import normalise
from uavgent.outer.spans import Spans, find_spans
from uavgent.outer.tokens import label_colours, tokenise

__all__ = [
    "EVEN_SPLIT_WORDS",
    "MAX_COMMAND_CHARS",
    "SHAPE_WORDS",
    "UNSUPPORTED_SHAPES",
    "Interpreter",
    "RuleInterpreter",
    "corrected_previous",
    "interpret",
    "is_undo",
    "read_spans",
]

MAX_COMMAND_CHARS = 2000


def is_undo(text: str) -> bool:
    """The command takes back the last applied order ("undo that", "take that last change
    back", "back to the previous order"); the run that keeps the history restores it.

    >>> [is_undo(t) for t in ("Undo that.", "ok, back to the previous one", "undo the van")]
    [True, True, False]
    """
    return RX_UNDO.match(normalise(text).text.strip()) is not None


def read_spans(text: str, context: InterpretContext, current: Intent | None = None) -> Spans:
    """Stages 1-4: the command ``text`` read into typed spans, every meaningful word placed.

    Raises
    ------
    IntentError
        A number, region, target or formation that cannot be read exactly, or words that
        no span placed (their ``words`` name them).
    """
    region = current.search_region if current is not None else None
    tracked: tuple[str, ...] = ()
    if current is not None and current.mode == "track":
        names = context.target_names
        tracked = tuple(n for g in current.groups for n in g.target_names(names))
    spans = find_spans(
        tokenise(text, context),
        context,
        raw=text,
        current_region=region,
        current_targets=tracked,
    )
    account(spans, label_colours(context))
    return spans


#: A command that opens by correcting the one before ("no, I meant the blue car", "sorry,
#: 40 feet", "scratch that, the van", "correction, altitude three zero").
_RX_LEADING_CORRECTION = re.compile(
    r"^\s*(?:(?:ok|oh|oops|er|erm|uh|um)[,.]?\s+)?(?:no+[,.!]?\s+(?:wait|sorry|no)?[,.]?\s*"
    r"|sorry[,.]?\s+|correction[,:]?\s+|scratch that[,.]?\s+|actually[,.]?\s+"
    r"|(?:i meant|i mean)\b)",
    re.IGNORECASE,
)


#: Words a correction of the previous command may hold besides targets, formations and
#: numbers with units ("no, I meant the blue car", "correction, altitude three zero").
#: Words that give a corrected number its role ("correction, altitude three zero").
_ROLE_WORDS = frozenset({"altitude", "height", "spacing", "apart", "high", "up"})
_CORRECTION_WORDS = frozenset(
    """no wait sorry correction actually scratch that i meant mean in at a an the to with
    altitude height spacing apart high up formation one car van vehicle target please ok oh
    oops er erm uh um , . ! :""".split()
)


def _plain_correction(text: str, context: InterpretContext) -> bool:
    """``text`` holds nothing but a correction marker and the corrected target, formation
    or value (not "no, 10 m higher", "sorry, the van has stopped", "actually, follow ...")."""
    try:
        doc = tokenise(text, context)
    except IntentError:
        return False
    names = {
        w
        for n in (*context.target_names, *context.target_labels.values())
        for w in n.replace("_", " ").split()
    }
    kinds: set[str] = set()
    toks = doc.toks
    every = {x.text for x in toks}
    for k, t in enumerate(toks):
        w = t.text
        unit_after = k + 1 < len(toks) and toks[k + 1].text in ("m", "ft", "km", "cm")
        if t.num is not None and not (k and toks[k - 1].text in names):
            if not (unit_after or every & _ROLE_WORDS):
                return False  # "sorry, 2": a bare number (a car? an altitude?)
            kinds.add("value")
        elif t.num is not None or w in names or w in COLORS:
            kinds.add("target")
        elif w in SHAPE_WORDS:
            kinds.add("shape")
        elif w not in _CORRECTION_WORDS and w not in ("m", "ft", "km", "cm"):
            return False
    return len(kinds) == 1  # one thing corrected ("the van at 25 m" is a new order)


def _names_a_target(text: str, context: InterpretContext) -> bool:
    """``text`` names a target by a word of its name or label, or a colour."""
    words = set(text.lower().replace(",", " ").split())
    names = {
        w
        for n in (*context.target_names, *context.target_labels.values())
        for w in n.replace("_", " ").split()
    }
    return bool(words & (names | COLORS))


def corrected_previous(
    text: str, context: InterpretContext, current: Intent | None
) -> Intent | None:
    """The previous order corrected by ``text`` when ``text`` opens by correcting it ("no, I
    meant the blue car" after "Track the red car in a circle"): the previous command's words
    (``current.raw_text``) with the correction applied in place, read afresh. Only a fresh
    order (a tracking or search verb, no edit, stop or relative change) can be corrected
    so, and only by a plain correction (a target, a formation or a value with its role);
    None otherwise (the caller's error stands).
    """
    if current is None or not current.raw_text or not _RX_LEADING_CORRECTION.match(text):
        return None
    if not _plain_correction(text, context):
        return None
    previous = current.raw_text.strip()
    try:
        before = read_spans(previous, context, None)
    except IntentError:
        return None
    edits = (
        before.alt_rel
        or before.spacing_rel
        or before.alt_factor
        or before.spacing_factor
        or before.shift
        or before.expand
        or before.half
        or before.side_bound
        or before.add
        or before.dropped
        or before.swap
        or before.merge
        or before.same
        or before.stop
        or before.resume
        or before.dropped_shapes
        or before.reshaped
    )
    if edits:
        return None  # the intent before that command is not known: it cannot be redone
    if sum(not m.collective for m in before.mentions) > 1 and _names_a_target(text, context):
        return None  # "sorry, the van" after two cars: which one does it replace?
    fresh = bool(before.track_k or before.search_k)
    settings = before.alt_abs or before.spacing_abs  # "Set the altitude to 40 m": idempotent
    if not fresh and not (settings and not (before.mentions or before.shapes or before.regions)):
        return None
    joined = previous if previous.endswith((".", "!", "?", ",")) else previous + ","
    base = None if fresh else current
    try:
        fixed = compose(read_spans(f"{joined} {text}", context, base), context, base)
    except IntentError:
        return None
    return fixed.model_copy(update={"raw_text": text})


def check_command_input(text: object, context: object, current: object) -> None:
    """Validate the arguments of ``Interpreter.interpret`` (shared by every backend).

    Raises
    ------
    IntentError
        Not text, empty, or longer than :data:`MAX_COMMAND_CHARS`.
    TypeError
        ``context`` is not an :class:`InterpretContext` or ``current`` not an :class:`Intent`.
    """
    if not isinstance(context, InterpretContext):
        raise TypeError(f"context must be an InterpretContext, got {type(context).__name__}")
    if current is not None and not isinstance(current, Intent):
        raise TypeError(f"current must be an Intent or None, got {type(current).__name__}")
    if not isinstance(text, str):
        raise IntentError(f"the command must be text, got {type(text).__name__}", [])
    if not text.strip():
        raise IntentError("empty command", [])
    if len(text) > MAX_COMMAND_CHARS:
        raise IntentError(f"command longer than {MAX_COMMAND_CHARS} characters", [])


class RuleInterpreter:
    """Deterministic rule-based backend (the default); see the module docstring."""

    backend: Backend = Backend.RULES
    name: str = "rules"

    def interpret(
        self, text: str, context: InterpretContext, current: Intent | None = None
    ) -> Intent:
        """Ground ``text`` in ``context``, editing ``current`` where the command is an edit.

        Raises
        ------
        IntentError
            The command cannot be grounded (its ``words`` name the words at fault).
        TypeError
            ``context`` is not an :class:`InterpretContext` or ``current`` not an
            :class:`Intent`.
        """
        check_command_input(text, context, current)
        try:
            return compose(read_spans(text, context, current), context, current)
        except IntentError:
            fixed = corrected_previous(text, context, current)
            if fixed is None:
                raise
            return fixed


_DEFAULT = RuleInterpreter()


def interpret(text: str, context: InterpretContext, current: Intent | None = None) -> Intent:
    """Shortcut for ``RuleInterpreter().interpret(text, context, current)``."""
    return _DEFAULT.interpret(text, context, current)

"""Outer layer, stage 3: typed spans.

:func:`find_spans` reads a tokenised command (:class:`~uavgent.outer.tokens.Doc`) into
:class:`Spans`: every number with its unit and role (spacing, altitude, size, drone count,
their changes), every target reference (by id, label, ordinal, colour, quantifier),
group reference, formation word (plurals included), search region (the region grammar of
:mod:`uavgent.outer.regions`), mode verb, stop/resume phrase and structure word (together,
individually, the others, except, drop, swap, same, respectively, add, merge).

The finders run in a fixed order and *claim* the tokens they read, so a later finder cannot
read the same words again (a region's numbers are not a spacing; "stop following car 2"
is a stop phrase before it is a mode verb):

courtesy formulas -> radio procedure -> regions -> detection clauses / "search area"
nouns -> stop/resume -> mode verbs -> drone counts -> formation sizes -> keyword numbers
(altitude, spacing) -> ordinal enumerations -> targets and group references -> structure
words -> leftover lengths (refused: which quantity?) -> formation words -> replaced
formations ("instead of a cube") -> even-split / edit / enumeration words.

The claim mask is the only state the finders share; each finder's result is a typed
field of :class:`Spans`. What the spans *mean* together is decided by the attachment
(:mod:`uavgent.outer.attach`) and composition (:mod:`uavgent.outer.compose`) stages.

>>> from uavgent.intent import InterpretContext
>>> from uavgent.outer.tokens import tokenise
>>> ctx = InterpretContext(n_drones=24, target_names=("car1", "car2", "car3"))
>>> sp = find_spans(tokenise("Follow car 2 in a circle, 3 m apart", ctx), ctx)
>>> [m.names for m in sp.mentions], [s.shape for s in sp.shapes], sp.spacing_abs[0].value
([('car2',)], ['circle'], 3.0)
"""

from __future__ import annotations

from dataclasses import fields

from uavgent.intent import InterpretContext, SearchRegion
from uavgent.outer.spans.mentions import (
    SEVERAL_NAMED,
    SEVERAL_ON_DETECT,
    Found,
    GroupMention,
    Length,
    ShapeMention,
    Spans,
    TargetMention,
    TargetTable,
    distinct_shapes,
    only_shape,
)
from uavgent.outer.spans.phrases import (
    find_courtesy,
    find_detection_and_nouns,
    find_dropped_shapes,
    find_misc_words,
    find_mode_verbs,
    find_radio,
    find_region_spans,
    find_replaced_shapes,
    find_shapes,
    find_stop_resume,
)
from uavgent.outer.spans.quantities import find_drone_counts, find_lengths, find_numbers, find_sizes
from uavgent.outer.spans.structure import find_structure
from uavgent.outer.spans.targets import (
    find_ordinal_enumeration,
    find_swarm_address,
    find_targets,
)
from uavgent.outer.tokens import Doc

__all__ = [
    "SEVERAL_NAMED",
    "SEVERAL_ON_DETECT",
    "GroupMention",
    "Length",
    "ShapeMention",
    "Spans",
    "TargetMention",
    "distinct_shapes",
    "find_spans",
    "only_shape",
]

#: The finders, in claiming order (see the module docstring).
_FINDERS_BEFORE_MODE = (
    find_courtesy,
    find_radio,
    find_region_spans,
    find_detection_and_nouns,
    find_stop_resume,
)


_FINDERS = (
    find_mode_verbs,
    find_drone_counts,
    find_sizes,
    find_numbers,
    find_swarm_address,
    find_ordinal_enumeration,
    find_targets,
    find_structure,
    find_lengths,
    find_shapes,
    find_dropped_shapes,
    find_replaced_shapes,
    find_misc_words,
)


def find_spans(
    doc: Doc,
    ctx: InterpretContext,
    raw: str | None = None,
    current_region: SearchRegion | None = None,
    current_targets: tuple[str, ...] = (),
) -> Spans:
    """Read the tokenised command ``doc`` into typed :class:`Spans` (stage 3).

    ``current_region`` is the search region in force (a one-axis extent restricts it);
    ``current_targets`` the targets tracked now ("both cars" in a follow-up: those two).
    ``doc``'s claim mask is filled in (tokens a finder read); ``raw`` is the operator's
    text (default: the prepared text).

    Raises
    ------
    IntentError
        Words that cannot be grounded: unknown or ambiguous targets, unsupported
        formations, a region, number or size that cannot be read exactly, a length with no
        quantity ("follow car 2, 8 m").
    """
    f = Found(TargetTable.build(ctx), current_region, current_targets)
    for finder in _FINDERS_BEFORE_MODE:
        finder(doc, ctx, f)
    f.structural = list(doc.claimed)
    for finder in _FINDERS:
        finder(doc, ctx, f)
    values = {}
    for fl in fields(Found):
        if fl.name in ("tg", "current_region"):
            continue
        v = getattr(f, fl.name)
        values[fl.name] = (
            frozenset(v) if isinstance(v, set) else tuple(v) if isinstance(v, list) else v
        )
    return Spans(
        raw=doc.s if raw is None else raw,
        prepared=doc.s,
        tokens=tuple(doc.toks),
        clause=tuple(doc.clause),
        unclaimed=tuple(k for k, c in enumerate(doc.claimed) if not c),
        **values,
    )

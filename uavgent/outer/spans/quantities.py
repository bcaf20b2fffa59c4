"""Stage 3 finders for quantities: drone counts, formation sizes (radius, side, width,
diameter), altitudes and spacings with their units, signs, relative changes and factors, and
leftover lengths whose quantity is unclear (refused).
"""

from __future__ import annotations

import math
import re

from uavgent.intent import FormationSize, Intent, IntentError, InterpretContext
from uavgent.outer.lexicon import (
    ALT_UP_MOTION,
    GUARD_WORDS,
    RX_ALT_ABS,
    RX_ALT_AT,
    RX_ALT_CHANGE_KW,
    RX_ALT_COMMA,
    RX_ALT_DEFAULT,
    RX_ALT_FACTOR,
    RX_ALT_FROM_HERE,
    RX_ALT_ON,
    RX_ALT_REL,
    RX_ALT_REL_STEP,
    RX_ALT_UP,
    RX_ALT_VERB,
    RX_DRONES,
    RX_EACH_COUNT,
    RX_ELLIPTIC_COUNT,
    RX_HALF_SWARM,
    RX_LENGTH,
    RX_PER_TARGET_COUNT,
    RX_REST_COUNT,
    RX_SHAPE_RESIZE_TO,
    RX_SIZES,
    RX_SPACING,
    RX_SPACING_ADD,
    RX_SPACING_CHANGE,
    RX_SPACING_CLOSER,
    RX_SPACING_DEFAULT,
    RX_SPACING_FACTOR,
    RX_SPACING_REL,
    RX_SPACING_UP_BY,
    RX_SPACING_VERB_TO,
    RX_SPLIT_APART,
    SHAPE_WORDS,
    UNIT_FACTOR,
)
from uavgent.outer.spans.mentions import DroneCount, Factor, Found, Length, SizeMention
from uavgent.outer.tokens import Doc, as_int

#: A word of a relative altitude change that means down ("drop a little lower", "take it down").
_RX_DOWN = re.compile(r"\b(?:lower|down|descend|drop|decrease|reduce|lose)\b")


def unit_metres(m: re.Match[str], group: str = "u") -> float:
    u = m.groupdict().get(group)
    return UNIT_FACTOR[u] if u else 1.0


def find_drone_counts(doc: Doc, ctx: InterpretContext, f: Found) -> None:
    for m, a, b in doc.find(RX_DRONES):
        w = doc.words(a, b)
        n = as_int(float(m.group("v")))
        if n is None or n < 1:
            raise IntentError(f"{w!r}: the number of drones must be a whole number >= 1", [w])
        if n > ctx.n_drones:
            raise IntentError(f"{w!r}: the swarm has only {ctx.n_drones} drones", [w])
        each = doc.text(b) in ("on", "for", "to", "per") and doc.text(b + 1) in ("each", "every")
        for _m2, a2, b2 in doc.find(RX_EACH_COUNT):  # "8 drones each": every group's count
            if a2 == b:
                each = True
                f.individually = True
                doc.claim(a2, b2)
                w = doc.words(a, b2)
        f.drones.append(DroneCount(n, w, a, bool(m.group("all")), each))
        doc.claim(a, b)
    elliptic = [
        (m, a, b, n)
        for m, a, b in doc.find(RX_ELLIPTIC_COUNT)
        if (n := as_int(float(m.group("v" + _suffix(m))))) is not None and 1 <= n <= ctx.n_drones
    ]
    rest = list(doc.find(RX_REST_COUNT))
    ones = [doc.toks[doc.span(m, "v" + _suffix(m))[0]].src == "one" for m, *_ in elliptic]
    if ones and all(ones) and not (f.drones or rest):  # "one on the red car and one on the
        elliptic = []  # van": a group each (not "one drone on the red car, one on the van")
    # "twelve drones on the red car and twelve around the van", "the other 8 on"; without
    # the word "drones" only as a list ("Sixteen on the van, eight on car 2") or before "the rest"
    if f.drones or len(elliptic) >= 2 or (elliptic and rest):
        for m, a, b, n in elliptic:
            ka = doc.span(m, "v" + _suffix(m))[0]
            f.drones.append(DroneCount(n, doc.words(a, b), ka, False, False))
            doc.claim(a, b)
    for m, a, b in doc.find(RX_PER_TARGET_COUNT):  # "8 per car", "the two cars get 6 each"
        n = as_int(float(m.group("v")))
        if doc.toks[a].src == "one":
            continue  # "squares on all three cars, one each": one formation each
        if n is not None and 2 <= n <= ctx.n_drones:
            f.drones.append(DroneCount(n, doc.words(a, b), a, False, True))
            f.individually = True
            doc.claim(a, b)
    halves = list(doc.find(RX_HALF_SWARM))
    if len(halves) == 2 and ctx.n_drones % 2 == 0:  # "half the swarm ..., the other half ..."
        for _m, a, b in halves:
            f.drones.append(DroneCount(ctx.n_drones // 2, doc.words(a, b), a, False, False))
            doc.claim(a, b)
        f.even = True
    if rest and f.drones and not any(d.each or d.all_drones for d in f.drones):
        _m, a, b = rest[0]  # "twelve on the red car and the rest on the van"
        left = ctx.n_drones - sum(d.n for d in f.drones)
        if len(rest) == 1 and left >= 1:
            f.drones.append(DroneCount(left, doc.words(a, b), a, False, False))
            doc.claim(a, b)
    f.drones.sort(key=lambda d: d.k)


def _suffix(m: re.Match[str]) -> str:
    """The suffix of the alternative that matched ("", "2", "3": groups v, v2, v3)."""
    return next(x for x in ("", "2", "3") if m.groupdict().get("v" + x) is not None)


def _direction(m: re.Match[str]) -> str:
    return m.group("dir" + _suffix(m)) if m.groupdict().get("dir" + _suffix(m)) else ""


def _value(doc: Doc, m: re.Match[str], a: int, b: int, *, rel_sign: float = 0.0) -> Length:
    x = _suffix(m)
    v = float(m.group("v" + x)) * unit_metres(m, "u" + x)
    va = doc.span(m, "v" + x)[0]
    vb = doc.span(m, "u" + x)[1] if m.groupdict().get("u" + x) else doc.span(m, "v" + x)[1]
    words = doc.words(va, vb)
    if rel_sign:
        return Length(rel_sign * v, doc.words(a, b), a, relative=True)
    return Length(v, words, a)


def _describes_a_thing(doc: Doc, a: int) -> bool:
    """The size at token ``a`` follows "is"/"are" whose subject is not a formation ("the
    van is about 6 m long", "the lake is 80 m wide"; but "a circle that is 10 m wide")."""
    k = a - 1
    while k >= 0 and doc.toks[k].text in ("about", "around", "roughly", "maybe", "some"):
        k -= 1
    if k < 0 or doc.toks[k].text not in ("is", "are", "was", "were", "'s"):
        return False
    subject = {doc.toks[j].text for j in range(max(0, k - 3), k)}
    return not subject & (set(SHAPE_WORDS) | {"formation", "shape", "pattern", "it", "group"})


def find_sizes(doc: Doc, ctx: InterpretContext, f: Found) -> None:
    """Formation sizes ("a circle 10 m wide", "radius twenty metres", "10 m on a side")."""
    for kind, patterns in RX_SIZES.items():
        for rx in patterns:
            for m, a, b in doc.find(rx):
                if not m.group("u") and not any(
                    doc.toks[k].text in SHAPE_WORDS for k in range(max(0, a - 3), a)
                ):
                    continue  # a bare number is a size only right after a shape
                if _describes_a_thing(doc, a):
                    continue  # "the van is 6 m long": the van's size, not the formation's
                v = _value(doc, m, a, b).value
                words = doc.words(a, b)
                if not (math.isfinite(v) and 0 < v <= 10_000):
                    raise IntentError(f"{words!r}: a formation size must be > 0 m", [words])
                f.sizes.append(SizeMention(FormationSize(kind=kind, value_m=v), words))
                doc.claim(a, b)


def _unsigned(doc: Doc, m: re.Match[str], a: int, b: int) -> None:
    """An absolute value written with a plus sign ("altitude +5 m") could be a change: refused."""
    k = doc.span(m, "v")[0]
    if doc.toks[k].src.startswith("+"):
        w = doc.words(a, b)
        raise IntentError(
            f"{w!r}: a value or a change? say 'at 5 m' or 'climb 5 m' ('5 m more apart')", [w]
        )


#: Verbs of a descent besides the down words ("lose 5 m of altitude", "shed", "below").
_LOSE_WORDS = frozenset({"lose", "shed", "cut", "below", "take off"})
#: Words around a bare "5 m up" that do not say whether it is a height or a climb.
_BARE_COURTESY = frozenset("please now ok okay then and , . ! ;".split())


def find_numbers(doc: Doc, ctx: InterpretContext, f: Found) -> None:
    for m, _a, _b in doc.find(RX_SPLIT_APART):  # "split cars 1 and 2 apart": not "2 apart"
        f.individually = True
        doc.claim(*doc.span(m, "s"))
        doc.claim(*doc.span(m, "e"))
    for rx in (RX_ALT_CHANGE_KW, RX_ALT_FROM_HERE):  # "raise the altitude 10 m": a change
        for m, a, b in doc.find(rx):
            down = _RX_DOWN.search(_direction(m)) or _direction(m) in _LOSE_WORDS
            f.alt_rel.append(_value(doc, m, a, b, rel_sign=-1.0 if down else 1.0))
            doc.claim(a, b)
    for _m, a, b in doc.find(RX_SHAPE_RESIZE_TO):
        w = doc.words(a, b)
        raise IntentError(
            f"{w!r}: a new size (radius? width?) or a new spacing? say 'a radius of 3 m' or "
            "'3 m apart'",
            [w],
        )
    for m, a, b in doc.find(RX_SPACING_VERB_TO):  # "shrink to 2 m": the spacing
        f.spacing_abs.append(_value(doc, m, a, b))
        doc.claim(a, b)
    for m, a, b in doc.find(RX_SPACING_CHANGE):  # "add 2 m of spacing", "close up 1 m"
        shrink = _direction(m).split()[0] in ("cut", "lower", "close", "tighten")
        f.spacing_rel.append(_value(doc, m, a, b, rel_sign=-1.0 if shrink else 1.0))
        doc.claim(a, b)
    for _m, a, b in doc.find(RX_ALT_COMMA):
        w = doc.words(a, b)
        raise IntentError(
            f"{w!r}: to that height or by that much? say 'at ...' or 'climb ...'", [w]
        )
    for rx in RX_ALT_ABS:
        for m, a, b in doc.find(rx):
            _unsigned(doc, m, a, b)
            f.alt_abs.append(_value(doc, m, a, b))
            doc.claim(a, b)
    for m, a, b in doc.find(RX_ALT_UP):
        before = doc.toks[a - 1].text if a else ""
        rest = {t.text for k, t in enumerate(doc.toks) if not a <= k < b}
        if rest <= _BARE_COURTESY:  # "5 m up, please": nothing else says which
            w = doc.words(a, b)
            raise IntentError(
                f"{w!r}: a height or a climb? say 'at {doc.words(a, b - 1)} altitude' or "
                f"'climb {doc.words(a, b - 1)}'",
                [w],
            )
        verb = doc.token(a - 2) if before in ("them", "it", "everyone", "drones") else before
        if verb in ALT_UP_MOTION or before in ("another", "further", "extra"):  # a climb
            f.alt_rel.append(_value(doc, m, a, b, rel_sign=1.0))
        else:  # "stay 20 m up": a height
            f.alt_abs.append(_value(doc, m, a, b))
        doc.claim(a, b)
    for rx in RX_SPACING_FACTOR:
        for m, a, b in doc.find(rx):
            verb = m.group("f")
            halve = verb.startswith(("halve", "half", "cut", "reduce"))
            factor = 0.5 if halve else 3.0 if verb.startswith(("trip", "three")) else 2.0
            f.spacing_factor.append(Factor(factor, doc.words(a, b)))
            doc.claim(a, b)
    for m, a, b in doc.find(RX_ALT_FACTOR):
        verb = m.group("f") or m.group("g") or m.group("h")
        factor = (
            0.5
            if verb.startswith(("halve", "half"))
            else 3.0
            if verb.startswith(("trip", "three"))
            else 2.0
        )
        f.alt_factor.append(Factor(factor, doc.words(a, b)))
        doc.claim(a, b)
    for m, a, b in doc.find(RX_SPACING_ADD):
        sign = -1.0 if m.group("dir") == "take" else 1.0
        f.spacing_rel.append(_value(doc, m, a, b, rel_sign=sign))
        doc.claim(a, b)
    for rx in (RX_SPACING_REL, RX_SPACING_UP_BY, RX_SPACING_CLOSER):
        for m, a, b in doc.find(rx):
            shrink = ("decrease", "reduce", "lower", "tighten", "shrink", "close", "bunch")
            shrink += ("closer",)
            sign = -1.0 if m.group("dir").split()[0] in shrink + ("squeeze",) else 1.0
            f.spacing_rel.append(_value(doc, m, a, b, rel_sign=sign))
            doc.claim(a, b)
    for rx in RX_SPACING:
        for m, a, b in doc.find(rx):
            f.spacing_abs.append(_value(doc, m, a, b))
            doc.claim(a, b)
    for _m, a, b in doc.find(RX_ALT_DEFAULT):  # "back to the default altitude"
        f.alt_abs.append(Length(ctx.default_altitude, doc.words(a, b), a))
        doc.claim(a, b)
    for _m, a, b in doc.find(RX_SPACING_DEFAULT):  # "at the normal spacing"
        f.spacing_abs.append(Length(Intent.model_fields["spacing"].default, doc.words(a, b), a))
        doc.claim(a, b)
    for rx in (RX_ALT_VERB, RX_ALT_AT, RX_ALT_ON):
        for m, a, b in doc.find(rx):
            f.alt_abs.append(_value(doc, m, a, b))
            doc.claim(a, b)
    for rx in RX_ALT_REL:
        for m, a, b in doc.find(rx):
            d = m.group("dir")
            sign = -1.0 if _RX_DOWN.search(d) else 1.0
            f.alt_rel.append(_value(doc, m, a, b, rel_sign=sign))
            doc.claim(a, b)
    for rx in RX_ALT_REL_STEP:
        for m, a, b in doc.find(rx):
            d = m.group("dir")  # "bring them down a bit": the direction word, wherever it is
            sign = -1.0 if _RX_DOWN.search(d) else 1.0
            f.alt_rel.append(Length(sign * ctx.altitude_step, doc.words(a, b), a, relative=True))
            doc.claim(a, b)


def find_lengths(doc: Doc, ctx: InterpretContext, f: Found) -> None:
    """A leftover 'N unit' length has no keyword: refused (which quantity is it?)."""
    for _m, a, b in doc.find(RX_LENGTH):
        near = {doc.toks[k].text for k in range(max(0, a - 2), min(len(doc), b + 2))}
        guard = near & GUARD_WORDS
        if guard:
            ks = [
                k for k in range(max(0, a - 2), min(len(doc), b + 2)) if doc.toks[k].text in guard
            ]
            w = doc.words(min(a, *ks), max(b, max(ks) + 1))
            raise IntentError(
                f"cannot ground the distance in {w!r}: only spacing ('3 m apart') and "
                "altitude ('at 15 m altitude') can be set",
                [w],
            )
        w = doc.words(a, b)
        raise IntentError(
            f"{w!r}: is it the spacing, the altitude or the size? say '{w} apart', "
            f"'at {w}' or 'a radius of {w}'",
            [w],
        )

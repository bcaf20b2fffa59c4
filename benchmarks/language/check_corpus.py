"""Validator (and seeded splitter) for the language measurement corpus.

The corpus (``benchmarks/language/dev.jsonl`` and ``test.jsonl``, format in README.md) holds
operator commands with the intent a careful human would ground them to, or ``"error"`` for
commands that must be refused. This module checks the files, never an interpreter: no
interpreter is imported or run here.

Checks
------
* every line is one JSON object with the allowed keys and types;
* ``kind`` is a :class:`Kind`, ``context`` a name in :data:`CONTEXTS`;
* an ``expected`` intent builds a valid :class:`uavgent.intent.Intent` that passes
  :func:`uavgent.intent.check_intent` in its context (targets, limits, geofence);
* ``"error"`` items carry a non-empty ``why``; follow-ups carry their ``after`` commands;
* ids and (normalised) texts are unique, and no text repeats the regression set
  ``benchmarks/language_corpus.jsonl``;
* the dev/test split is exactly :func:`split_items` of their union (seed :data:`SEED`),
  both halves hold at least :data:`MIN_PER_SPLIT` items and every kind;
* the second development set ``dev2.jsonl`` (written later, not part of the split): the same
  item checks with ids ``dev2-<kind>-<n>``, unique ids and texts, no text repeating dev, test
  or the regression set, at least :data:`MIN_DEV2` items and every kind
  (:func:`validate_dev2`).

Usage::

    python benchmarks/language/check_corpus.py [--table]
"""

from __future__ import annotations

import argparse
import json
import math
import random
import sys
from collections import Counter
from collections.abc import Iterable, Mapping, Sequence
from enum import StrEnum
from pathlib import Path
from typing import Any

from uavgent.formations import FORMATIONS
from uavgent.intent import (
    GroupSpec,
    Intent,
    IntentError,
    InterpretContext,
    PolygonRegion,
    SearchRegion,
    check_intent,
)

HERE = Path(__file__).resolve().parent
DEV = HERE / "dev.jsonl"
TEST = HERE / "test.jsonl"
DEV2 = HERE / "dev2.jsonl"
REGRESSION = HERE.parent / "language_corpus.jsonl"

#: Seed of the stratified dev/test split (do not change: the split is frozen).
SEED = 20_240_612
#: Fewest items a split may hold.
MIN_PER_SPLIT = 200
#: Id prefix of the second development set's items (``dev2-<kind>-<n>``).
DEV2_PREFIX = "dev2-"
#: Fewest items the second development set may hold.
MIN_DEV2 = 200


class Kind(StrEnum):
    """What a corpus item exercises (README.md describes each)."""

    PAPER = "paper"
    CHASE = "chase"
    ASSIGN = "assign"
    FOLLOWUP = "followup"
    STATIONARY = "stationary"
    SAR_REGION = "sar_region"
    RADIO = "radio"
    NONNATIVE = "nonnative"
    POLITE = "polite"
    TYPO = "typo"
    NUMBERS = "numbers"
    SIZE = "size"
    REFUSE = "refuse"


class SizeKind(StrEnum):
    """How a formation size is given (``expected["size"]["kind"]``)."""

    RADIUS = "radius"
    DIAMETER = "diameter"
    SIDE = "side"
    WIDTH = "width"


SCENARIOS = frozenset(
    {"police-chase-1", "police-chase-2", "police-chase-3", "sar-1", "sar-2", "sar-3"}
)
ITEM_KEYS = frozenset({"id", "kind", "text", "context", "after", "expected", "why", "scenario"})
EXPECTED_KEYS = frozenset(
    {
        "mode",
        "targets",
        "formation",
        "formations",
        "spacing",
        "altitude",
        "even_split",
        "region",
        "polygon",
        "on_detect",
        "hold_position",
        "size",
    }
)
#: Keys an expected intent of each mode must give (``spacing`` unless ``size`` is given).
REQUIRED = {
    "track": ("targets", "formation", "altitude", "even_split"),
    "search": ("region", "on_detect", "altitude"),
    "stationary": (),
}

CARS = ("car1", "car2", "car3")
LABELS = {"car1": "red car", "car2": "blue car", "car3": "white van"}
FOREST = SearchRegion.box(0, 0, 200, 150)
LAKE = SearchRegion.box(250, 0, 350, 80)
#: The grounding contexts (``benchmarks/language.py`` uses these; kept here so that
#: validating the data needs no interpreter or LLM import).
CONTEXTS: dict[str, InterpretContext] = {
    "cars": InterpretContext(
        n_drones=24, target_names=CARS, target_labels=LABELS, altitude_band=(2.0, 60.0)
    ),
    "cars_live": InterpretContext(
        n_drones=24,
        target_names=CARS,
        target_labels=LABELS,
        altitude_band=(2.0, 60.0),
        current_groups=(("car1",), ("car2",), ("car3",)),
    ),
    "sar": InterpretContext(
        n_drones=8,
        target_names=("person",),
        target_labels={"person": "missing person"},
        regions={"forest": FOREST, "lake": LAKE},
        geofence=SearchRegion.box(-100, -100, 500, 300),
        altitude_band=(0.5, 60.0),
    ),
}


# ----------------------------------------------------------------------------- io
def load(path: Path) -> list[dict[str, Any]]:
    """Items of a JSON-lines file; raises ``ValueError`` naming the line that fails."""
    out: list[dict[str, Any]] = []
    with path.open(encoding="utf-8") as f:
        for n, line in enumerate(f, 1):
            if not line.strip():
                raise ValueError(f"{path.name}:{n}: blank line")
            try:
                obj = json.loads(line)
            except json.JSONDecodeError as exc:
                raise ValueError(f"{path.name}:{n}: not JSON: {exc}") from None
            if not isinstance(obj, dict):
                raise ValueError(f"{path.name}:{n}: not a JSON object")
            out.append(obj)
    return out


def dump(items: Iterable[Mapping[str, Any]], path: Path) -> None:
    """Write items as JSON lines (UTF-8, one object a line, key order kept)."""
    with path.open("w", encoding="utf-8") as f:
        for it in items:
            f.write(json.dumps(it, ensure_ascii=False) + "\n")


def normalise_text(text: str) -> str:
    """Case-folded text with runs of whitespace collapsed (for duplicate checks)."""
    return " ".join(text.casefold().split())


# -------------------------------------------------------------------------- split
def split_items(
    items: Sequence[Mapping[str, Any]], seed: int = SEED
) -> tuple[list[dict[str, Any]], list[dict[str, Any]]]:
    """Stratified random dev/test split: each kind halved at random, in kind order.

    Items of a kind are sorted by id and shuffled with one ``random.Random(seed)`` shared
    across kinds (taken in :class:`Kind` order); the first half goes to dev. A kind with an
    odd count gives its extra item to the currently smaller split (dev on a tie). Both
    lists come back sorted by id.
    """
    rng = random.Random(seed)
    dev: list[dict[str, Any]] = []
    test: list[dict[str, Any]] = []
    for kind in Kind:
        group = sorted((dict(it) for it in items if it.get("kind") == kind.value), key=_id)
        rng.shuffle(group)
        n_dev = len(group) // 2 + (len(group) % 2 if len(dev) <= len(test) else 0)
        dev.extend(group[:n_dev])
        test.extend(group[n_dev:])
    return sorted(dev, key=_id), sorted(test, key=_id)


def _id(item: Mapping[str, Any]) -> str:
    return str(item.get("id", ""))


# --------------------------------------------------------------------- validation
def _is_num(v: Any) -> bool:
    return isinstance(v, int | float) and not isinstance(v, bool) and math.isfinite(v)


def _targets(exp: Mapping[str, Any], ctx: InterpretContext) -> list[list[str]] | str:
    want = exp["targets"]
    if want == "all":
        return "all"
    if not isinstance(want, list) or not want:
        raise ValueError("targets must be 'all' or a non-empty list of groups")
    for g in want:
        if not isinstance(g, list) or not g or not all(isinstance(t, str) for t in g):
            raise ValueError(f"bad group {g!r}: a non-empty list of target names")
        unknown = [t for t in g if t not in ctx.target_names]
        if unknown:
            raise ValueError(f"unknown targets {unknown}")
    return want


def _groups(exp: Mapping[str, Any], ctx: InterpretContext) -> list[GroupSpec]:
    targets = _targets(exp, ctx)
    formation = exp["formation"]
    per = exp.get("formations")
    if targets == "all":
        if per is not None:
            raise ValueError("formations given for an 'all' group")
        return [GroupSpec(all_targets=True, formation=formation)]
    if per is not None:
        if not isinstance(per, dict):
            raise ValueError("formations must map target -> formation")
        named = {t for g in targets for t in g}
        if set(per) != named:
            raise ValueError(f"formations name {sorted(per)}, groups hold {sorted(named)}")
    groups = []
    for g in targets:
        shapes = {per[t] for t in g} if per else {formation}
        if len(shapes) != 1:
            raise ValueError(f"group {g} has members with different formations {shapes}")
        groups.append(GroupSpec(targets=g, formation=shapes.pop()))
    return groups


def _region(exp: Mapping[str, Any]) -> SearchRegion:
    bounds = exp["region"]
    if not (isinstance(bounds, list) and len(bounds) == 4 and all(map(_is_num, bounds))):
        raise ValueError("region must be [xmin, ymin, xmax, ymax] (finite numbers)")
    if "polygon" not in exp:
        return SearchRegion.box(*bounds)
    poly = PolygonRegion(vertices=[tuple(p) for p in exp["polygon"]])
    pairs = zip(poly.bounds(), bounds, strict=True)
    if not all(math.isclose(a, b, abs_tol=1e-6) for a, b in pairs):
        raise ValueError(f"region {bounds} is not the polygon's bounding box {poly.bounds()}")
    return poly


def _check_size(size: Any) -> None:
    if not isinstance(size, dict) or set(size) != {"kind", "value_m"}:
        raise ValueError('size must be {"kind": ..., "value_m": ...}')
    if size["kind"] not in {k.value for k in SizeKind}:
        raise ValueError(f"size kind {size['kind']!r} not in {[k.value for k in SizeKind]}")
    if not _is_num(size["value_m"]) or size["value_m"] <= 0:
        raise ValueError("size value_m must be a finite number > 0")


def expected_intent(exp: Mapping[str, Any], context: str) -> Intent:
    """The :class:`Intent` an ``expected`` dict describes, checked in ``context``.

    Raises ``ValueError`` (pydantic's ``ValidationError`` or :class:`IntentError` included)
    when the dict is malformed or the intent is invalid or out of the context's limits.
    A given ``size`` is checked for form only; ``spacing`` then stays at its default.
    """
    ctx = CONTEXTS[context]
    extra = set(exp) - EXPECTED_KEYS
    if extra:
        raise ValueError(f"unknown expected keys {sorted(extra)}")
    mode = exp.get("mode")
    if mode not in REQUIRED:
        raise ValueError(f"mode {mode!r} not in {sorted(REQUIRED)}")
    missing = [k for k in REQUIRED[mode] if k not in exp]
    if "size" in exp:
        _check_size(exp["size"])
        if "spacing" in exp:
            raise ValueError("give size or spacing, not both (spacing derives from size)")
    elif mode != "stationary" or "formation" in exp:
        missing += [] if "spacing" in exp else ["spacing"]
    if mode == "stationary" and not ("formation" in exp or exp.get("hold_position")):
        missing.append("formation or hold_position")
    if missing:
        raise ValueError(f"{mode} intent misses {missing}")
    for key in ("formation", "on_detect"):
        if key in exp and exp[key] not in FORMATIONS:
            raise ValueError(f"{key} {exp[key]!r} is not a canonical formation")
    for shape in (exp.get("formations") or {}).values():
        if shape not in FORMATIONS:
            raise ValueError(f"formation {shape!r} is not canonical")
    if mode == "search" and exp.get("targets") is not None:
        raise ValueError("search intents name no targets")
    data: dict[str, Any] = {
        "mode": mode,
        "formation": exp.get("formation", "grid"),
        "spacing": exp.get("spacing", 2.0),
        "altitude": exp.get("altitude"),
        "even_split": exp.get("even_split", False),
        "hold_position": exp.get("hold_position", False),
    }
    if mode == "track":
        data["groups"] = _groups(exp, ctx)
    if mode == "search":
        data["search_region"] = _region(exp)
        data["on_detect"] = exp["on_detect"]
    elif "region" in exp or "polygon" in exp or "on_detect" in exp:
        raise ValueError("region/polygon/on_detect only in search intents")
    intent = Intent.model_validate(data)
    problems = check_intent(intent, ctx)  # a list of problems (older versions: raise)
    if isinstance(problems, list) and problems:
        raise IntentError("; ".join(str(getattr(p, "message", p)) for p in problems))
    return intent


def validate_item(item: Mapping[str, Any], prefix: str = "") -> list[str]:
    """Problems with one item (empty list: valid); ids must read ``<prefix><kind>-<n>``."""
    errs: list[str] = []
    extra = set(item) - ITEM_KEYS
    if extra:
        errs.append(f"unknown keys {sorted(extra)}")
    for key in ("id", "kind", "text", "context", "expected"):
        if key not in item:
            errs.append(f"missing {key!r}")
    if errs:
        return errs
    if not isinstance(item["id"], str) or not item["id"].startswith(f"{prefix}{item['kind']}-"):
        errs.append(f"id must be a string '{prefix}<kind>-<n>'")
    if item["kind"] not in {k.value for k in Kind}:
        errs.append(f"kind {item['kind']!r} not in {[k.value for k in Kind]}")
    if item["context"] not in CONTEXTS:
        errs.append(f"context {item['context']!r} not in {sorted(CONTEXTS)}")
    text = item["text"]
    if not isinstance(text, str):
        errs.append("text must be a string")
    elif not text.strip() and item["expected"] != "error":
        errs.append("a blank text must be refused")
    after = item.get("after")
    if after is not None and (
        not isinstance(after, list)
        or not after
        or not all(isinstance(a, str) and a.strip() for a in after)
    ):
        errs.append("after must be a non-empty list of non-empty commands")
    if item["kind"] == Kind.FOLLOWUP and item["expected"] != "error" and not after:
        errs.append("a follow-up needs its previous commands in 'after'")
    if "scenario" in item and item["scenario"] not in SCENARIOS:
        errs.append(f"scenario {item['scenario']!r} not in {sorted(SCENARIOS)}")
    exp = item["expected"]
    if exp == "error":
        why = item.get("why")
        if not isinstance(why, str) or not why.strip():
            errs.append("an 'error' item needs a non-empty 'why'")
    elif isinstance(exp, dict):
        if "why" in item:
            errs.append("'why' only on 'error' items")
        if item["context"] in CONTEXTS:
            try:
                expected_intent(exp, item["context"])
            except (ValueError, KeyError, TypeError, IntentError) as exc:
                errs.append(f"expected intent invalid: {exc}".splitlines()[0])
    else:
        errs.append("expected must be an intent object or 'error'")
    return errs


def validate_corpus(
    dev: Sequence[Mapping[str, Any]],
    test: Sequence[Mapping[str, Any]],
    regression: Sequence[Mapping[str, Any]] = (),
) -> list[str]:
    """Problems with the corpus as a whole (items, uniqueness, split); empty: valid."""
    errs: list[str] = []
    items = [*dev, *test]
    for it in items:
        errs += [f"{it.get('id', '?')}: {e}" for e in validate_item(it)]
    for what, key in (("id", _id), ("text", lambda it: normalise_text(str(it.get("text"))))):
        counts = Counter(key(it) for it in items)
        errs += [f"duplicate {what} {k!r}" for k, n in counts.items() if n > 1]
    old = {normalise_text(str(it.get("text", ""))) for it in regression}
    errs += [
        f"{_id(it)}: text repeats the regression corpus"
        for it in items
        if normalise_text(str(it.get("text"))) in old
    ]
    want_dev, want_test = split_items(items)
    if [_id(it) for it in dev] != [_id(it) for it in want_dev] or [_id(it) for it in test] != [
        _id(it) for it in want_test
    ]:
        errs.append(f"dev/test are not the seeded split (seed {SEED}) of their union")
    for name, part in (("dev", dev), ("test", test)):
        if len(part) < MIN_PER_SPLIT:
            errs.append(f"{name} holds {len(part)} items (< {MIN_PER_SPLIT})")
        missing = {k.value for k in Kind} - {it.get("kind") for it in part}
        if missing:
            errs.append(f"{name} lacks kinds {sorted(missing)}")
    if abs(len(dev) - len(test)) > 1:
        errs.append(f"split sizes {len(dev)} / {len(test)} differ by more than one")
    return errs


def validate_dev2(
    dev2: Sequence[Mapping[str, Any]], others: Sequence[Mapping[str, Any]] = ()
) -> list[str]:
    """Problems with the second development set; empty: valid.

    ``others`` are the items whose texts dev2 must not repeat (dev, test and the regression
    set). dev2 is not part of the seeded dev/test split.
    """
    errs: list[str] = []
    for it in dev2:
        errs += [f"{it.get('id', '?')}: {e}" for e in validate_item(it, prefix=DEV2_PREFIX)]
    for what, key in (("id", _id), ("text", lambda it: normalise_text(str(it.get("text"))))):
        counts = Counter(key(it) for it in dev2)
        errs += [f"dev2: duplicate {what} {k!r}" for k, n in counts.items() if n > 1]
    old = {normalise_text(str(it.get("text", ""))) for it in others}
    errs += [
        f"{_id(it)}: text repeats dev, test or the regression corpus"
        for it in dev2
        if normalise_text(str(it.get("text"))) in old
    ]
    if len(dev2) < MIN_DEV2:
        errs.append(f"dev2 holds {len(dev2)} items (< {MIN_DEV2})")
    missing = {k.value for k in Kind} - {it.get("kind") for it in dev2}
    if missing:
        errs.append(f"dev2 lacks kinds {sorted(missing)}")
    return errs


def dev2_table(dev2: Sequence[Mapping[str, Any]]) -> str:
    """Markdown table: dev2 items (and must-refuse items) per kind."""
    rows = ["| kind | dev2 | of which must refuse |", "|---|---:|---:|"]
    for k in [*Kind, None]:
        sel = [it for it in dev2 if k is None or it["kind"] == k.value]
        r = sum(1 for it in sel if it["expected"] == "error")
        name = f"`{k.value}`" if k is not None else "**all**"
        rows.append(f"| {name} | {len(sel)} | {r} |")
    return "\n".join(rows)


def kind_table(dev: Sequence[Mapping[str, Any]], test: Sequence[Mapping[str, Any]]) -> str:
    """Markdown table: items (and must-refuse items) per kind and split."""
    rows = ["| kind | dev | test | total | of which must refuse |", "|---|---:|---:|---:|---:|"]
    for k in [*Kind, None]:

        def sel(it: Mapping[str, Any], k: Kind | None = k) -> bool:
            return k is None or it["kind"] == k.value

        d = sum(map(sel, dev))
        t = sum(map(sel, test))
        r = sum(1 for it in [*dev, *test] if sel(it) and it["expected"] == "error")
        name = f"`{k.value}`" if k is not None else "**all**"
        rows.append(f"| {name} | {d} | {t} | {d + t} | {r} |")
    return "\n".join(rows)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--table", action="store_true", help="print the per-kind table")
    args = ap.parse_args(argv)
    dev, test = load(DEV), load(TEST)
    regression = load(REGRESSION) if REGRESSION.exists() else []
    errs = validate_corpus(dev, test, regression)
    for e in errs:
        print(e, file=sys.stderr)
    if args.table:
        print(kind_table(dev, test))
    verdict = "OK" if not errs else f"{len(errs)} problems"
    print(f"{len(dev)} dev + {len(test)} test items: {verdict}")
    errs2: list[str] = []
    if DEV2.exists():
        dev2 = load(DEV2)
        errs2 = validate_dev2(dev2, [*dev, *test, *regression])
        for e in errs2:
            print(e, file=sys.stderr)
        if args.table:
            print(dev2_table(dev2))
        verdict2 = "OK" if not errs2 else f"{len(errs2)} problems"
        print(f"{len(dev2)} dev2 items: {verdict2}")
    return 1 if errs or errs2 else 0


if __name__ == "__main__":
    raise SystemExit(main())

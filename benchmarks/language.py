"""Language benchmark: command interpretation and verification accuracy per backend.

For every available backend -- ``rules`` always, ``embedded`` when llama-cpp-python and
the SmolLM2 model are installed, ``openai`` when ``--base-url`` is given -- it interprets
the commands of one corpus and scores each against its expected intent:

* ``--corpus regression`` (default): the 162-command regression set
  ``benchmarks/language_corpus.jsonl`` (``expected.reject`` for must-refuse commands,
  ``current`` names a preset intent built by the rules);
* ``--corpus dev`` / ``test``: the halves of the measurement corpus of issue 12;
  ``dev2`` .. ``dev24``: the later, independently written development sets
  (``benchmarks/language/``, format in its README: ``expected`` is ``"error"`` for
  must-refuse commands, ``after`` lists previous commands replayed through the same
  backend, each result the current intent of the next). ``test`` is scored only at the
  end of the outer-layer work, and every look is recorded in the issue note;
* ``--corpus PATH``: any file in either format.

Every command ends in one :class:`Outcome`: correct, refused as it must be, a **silent
wrong answer** (accepted, but not the expected intent), a refusal of a good command, an
acceptance of a must-refuse command, an unsupported field (a good command refused whose
expected intent holds a ``size`` or ``polygon`` the :class:`~uavgent.intent.Intent` cannot
hold yet; *accepting* such a command is a silent wrong answer), a setup failure (an
``after`` command refused) or a crash (an exception other than ``IntentError``). The
report gives, per backend and per kind and overall, whole-intent accuracy and the count of
each outcome, per-field accuracy (mode, targets, formation, spacing, altitude, even_split,
region, ...), LLM invalid-answer and fallback rates and latency p50/p95. It then measures
the verifier on recorded states (:func:`verification_states.verification_states`:
consistent, merged, reconverged, unbalanced, distorted) against the construction labels
(which the numeric RuleVerifier reproduces), and turns the false-alarm / miss rates into
the two-state chain of the paper (``a = P(C->W)`` ~ false-alarm rate, ``b = P(W->C)`` ~ 1 -
miss rate) to evaluate :func:`uavgent.theory.bounds.long_run_bound` and
:func:`uavgent.theory.bounds.horizon_bound` with the example constants printed below.

Usage::

    python benchmarks/language.py [--corpus regression|dev|dev2..dev24|test|PATH]
        [--backends rules,embedded,openai] [--limit N] [--errors N]
        [--base-url URL --model NAME] [--timeout S] [--threads N] [--states N]
        [--skip-verifier] [--json]
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import math
import sys
import time
from collections import Counter
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from enum import StrEnum
from pathlib import Path
from typing import Any

import numpy as np
import shapely
from verification_states import verification_states

import uavgent.intent as intent_module
from uavgent.intent import GroupSpec, Intent, IntentError, InterpretContext, SearchRegion
from uavgent.llm import (
    LLMConfig,
    LLMInterpreter,
    LLMStats,
    LLMUnavailable,
    LLMVerifier,
    find_smollm2,
    make_chat,
)
from uavgent.middle.supervisor import SupervisorConfig
from uavgent.middle.verifier import RuleVerifier
from uavgent.outer.base import Interpreter, read
from uavgent.outer.interpreter import RuleInterpreter
from uavgent.theory.bounds import horizon_bound, long_run_bound

HERE = Path(__file__).resolve().parent
#: The regression set (the first, 162-command corpus).
CORPUS = HERE / "language_corpus.jsonl"
#: Named corpora for ``--corpus``.
CORPORA: dict[str, Path] = {
    "regression": CORPUS,
    "dev": HERE / "language" / "dev.jsonl",
    "dev2": HERE / "language" / "dev2.jsonl",
    "dev3": HERE / "language" / "dev3.jsonl",
    "dev4": HERE / "language" / "dev4.jsonl",
    "dev5": HERE / "language" / "dev5.jsonl",
    "dev6": HERE / "language" / "dev6.jsonl",
    "dev7": HERE / "language" / "dev7.jsonl",
    "dev8": HERE / "language" / "dev8.jsonl",
    "dev9": HERE / "language" / "dev9.jsonl",
    "dev10": HERE / "language" / "dev10.jsonl",
    "dev11": HERE / "language" / "dev11.jsonl",
    "dev12": HERE / "language" / "dev12.jsonl",
    "dev13": HERE / "language" / "dev13.jsonl",
    "dev14": HERE / "language" / "dev14.jsonl",
    "dev15": HERE / "language" / "dev15.jsonl",
    "dev16": HERE / "language" / "dev16.jsonl",
    "dev17": HERE / "language" / "dev17.jsonl",
    "dev18": HERE / "language" / "dev18.jsonl",
    "dev19": HERE / "language" / "dev19.jsonl",
    "dev20": HERE / "language" / "dev20.jsonl",
    "dev21": HERE / "language" / "dev21.jsonl",
    "dev22": HERE / "language" / "dev22.jsonl",
    "dev23": HERE / "language" / "dev23.jsonl",
    "dev24": HERE / "language" / "dev24.jsonl",
    "test": HERE / "language" / "test.jsonl",
}
TEST_BANNER = "\n".join(
    [
        "#" * 78,
        "###  TEST SPLIT: record this look in the issue note (date, commit, numbers)  ###",
        "###  (score the test half only at the end of the outer-layer work)          ###",
        "#" * 78,
    ]
)
FIELDS = (
    "mode",
    "targets",
    "formation",
    "spacing",
    "altitude",
    "even_split",
    "region",
    "polygon",
    "size",
    "on_detect",
    "hold_position",
)
#: Kinds in report order (the regression set's derived modes, then the corpus's kinds).
KIND_ORDER = (
    "track",
    "search",
    "paper",
    "chase",
    "assign",
    "followup",
    "stationary",
    "sar_region",
    "radio",
    "nonnative",
    "polite",
    "typo",
    "numbers",
    "size",
    "refuse",
)
#: Tolerance (m) on region bounds and polygon vertices (Hausdorff distance).
REGION_TOL_M = 1.0
#: Attribute names under which an intent (or a group) may carry a formation size.
SIZE_ATTRS = ("size", "formation_size")
#: Size kinds that name the same length (the full extent across a formation).
_SIZE_SAME = {"width": "across", "diameter": "across"}


def _corpus_module():
    """``benchmarks/language/check_corpus.py``: the corpus format and its grounding contexts
    (loaded by path: this module's name shadows the ``language/`` folder)."""
    path = Path(__file__).with_name("language") / "check_corpus.py"
    spec = importlib.util.spec_from_file_location("uavgent_check_corpus", path)
    mod = importlib.util.module_from_spec(spec)
    sys.modules.setdefault("uavgent_check_corpus", mod)
    spec.loader.exec_module(mod)
    return mod


_CORPUS = _corpus_module()
CARS = _CORPUS.CARS
#: Grounding contexts of every corpus (one definition, in the corpus validator).
CONTEXTS: dict[str, InterpretContext] = _CORPUS.CONTEXTS
_RULES = RuleInterpreter()
_DRAGNET = (
    "Three suspects are attempting to escape. Form a circle like a coordinated police "
    "dragnet and track all three targets."
)
#: Commands of the regression set's named current intents (``stopped`` follows ``dragnet``).
PRESETS: dict[str, tuple[str, ...]] = {
    "grid_all": ("Follow the group of cars in a grid formation.",),
    "dragnet": (_DRAGNET,),
    "car1_circle": ("Track car 1 in a circle at 10 m",),
    "stopped": (_DRAGNET, "Stop tracking all the targets."),
}


def current_intents() -> dict[str, Intent]:
    """The named current intents edits start from (grounded by the rules, deterministic)."""
    cars = CONTEXTS["cars"]
    out: dict[str, Intent] = {}
    for name, commands in PRESETS.items():
        cur: Intent | None = None
        for text in commands:
            cur = _RULES.interpret(text, cars, cur)
        assert cur is not None
        out[name] = cur
    return out


# -------------------------------------------------------------------------- items
class Outcome(StrEnum):
    """How one command ended, against its expected intent."""

    CORRECT = "correct"
    """A good command read as expected."""
    REFUSED_OK = "refused_ok"
    """A must-refuse command refused."""
    SILENT_WRONG = "silent_wrong"
    """A good command accepted as an intent that differs from the expected one."""
    FALSE_REFUSAL = "false_refusal"
    """A good command refused."""
    ACCEPTED_BAD = "accepted_bad"
    """A must-refuse command accepted."""
    UNSUPPORTED = "unsupported"
    """A good command refused whose expected intent holds a field the intent cannot hold."""
    SETUP_FAILURE = "setup_failure"
    """A previous (``after``) command or preset was refused; the command was not run."""
    CRASH = "crash"
    """An exception other than ``IntentError`` (in the command or its setup)."""


#: Outcomes that count as right.
RIGHT = frozenset({Outcome.CORRECT, Outcome.REFUSED_OK})


@dataclass(frozen=True)
class Item:
    """One corpus command in either corpus format.

    Attributes
    ----------
    id, kind, text, context : str
        ``kind`` for regression items is derived: ``refuse``, ``followup`` (has a
        ``current``) or the expected mode.
    expected : Mapping or None
        The expected intent (corpus format); None: the command must be refused.
    after : tuple of str
        Previous commands, oldest first, replayed through the backend under test.
    current : str or None
        Regression set only: the name of a preset current intent (:data:`PRESETS`).
    """

    id: str
    kind: str
    text: str
    context: str
    expected: Mapping[str, Any] | None
    after: tuple[str, ...] = ()
    current: str | None = None

    @property
    def must_refuse(self) -> bool:
        return self.expected is None


def item_from_json(obj: Mapping[str, Any], n: int = 0) -> Item:
    """An :class:`Item` from one corpus line (either format); ``n`` numbers id-less lines."""
    exp = obj["expected"]
    refuse = exp == "error" or (isinstance(exp, Mapping) and bool(exp.get("reject")))
    kind = obj.get("kind")
    if kind is None:
        kind = "refuse" if refuse else "followup" if obj.get("current") else exp.get("mode")
    return Item(
        id=str(obj.get("id") or f"regression-{n:03d}"),
        kind=str(kind),
        text=obj["text"],
        context=obj["context"],
        expected=None if refuse else exp,
        after=tuple(obj.get("after") or ()),
        current=obj.get("current"),
    )


def load_corpus(path: Path = CORPUS) -> list[dict]:
    """The raw JSON objects of a corpus file (one per non-blank line)."""
    with path.open(encoding="utf-8") as f:
        return [json.loads(line) for line in f if line.strip()]


def load_items(path: Path = CORPUS) -> list[Item]:
    """The :class:`Item` s of a corpus file."""
    return [item_from_json(obj, n) for n, obj in enumerate(load_corpus(path), 1)]


def resolve_corpus(name: str) -> Path:
    """``regression`` / ``dev`` / ``dev2`` / ``dev3`` / ``test`` or a path -> the file."""
    return CORPORA.get(name, Path(name))


def is_test_split(path: Path) -> bool:
    """True when ``path`` is the held-out test half."""
    try:
        return path.resolve() == CORPORA["test"].resolve()
    except OSError:
        return False


# ------------------------------------------------------------------------ scoring
@dataclass(frozen=True)
class Capabilities:
    """Which of the corpus's newer fields the intent can hold (detected by attribute)."""

    size: bool
    polygon: bool

    @classmethod
    def detect(cls) -> Capabilities:
        """What :class:`~uavgent.intent.Intent` holds in the installed code."""
        fields = set(Intent.model_fields) | set(GroupSpec.model_fields)
        poly = getattr(intent_module, "PolygonRegion", None)
        return cls(
            size=any(a in fields for a in SIZE_ATTRS),
            polygon=poly is not None and "vertices" in getattr(poly, "model_fields", {}),
        )


def unsupported_fields(exp: Mapping[str, Any], caps: Capabilities) -> tuple[str, ...]:
    """Fields ``exp`` names that the intent cannot hold (per ``caps``)."""
    out = []
    if "size" in exp and not caps.size:
        out.append("size")
    if "polygon" in exp and not caps.polygon:
        out.append("polygon")
    return tuple(out)


def _size_pair(s: Any) -> tuple[str, float] | None:
    if isinstance(s, Mapping):
        kind, value = s.get("kind"), s.get("value_m", s.get("value"))
    else:
        kind = getattr(s, "kind", None)
        value = getattr(s, "value_m", getattr(s, "value", None))
    kind = getattr(kind, "value", kind)
    if kind is None or value is None:
        return None
    return str(kind), float(value)


def size_of(intent: Intent) -> tuple[str, float] | None:
    """``(kind, value_m)`` of the formation size the intent carries (or a group), or None."""
    for obj in (intent, *intent.groups):
        for attr in SIZE_ATTRS:
            s = getattr(obj, attr, None)
            if s is not None:
                pair = _size_pair(s)
                if pair is not None:
                    return pair
    return None


def _size_ok(intent: Intent, want: Mapping[str, Any]) -> bool:
    got = size_of(intent)
    if got is None:
        return False
    kind, value = got
    same = _SIZE_SAME.get(kind, kind) == _SIZE_SAME.get(want["kind"], want["kind"])
    return same and math.isclose(value, float(want["value_m"]), rel_tol=1e-3, abs_tol=1e-6)


def _polygon_ok(region: SearchRegion | None, want: Sequence[Sequence[float]]) -> bool:
    if region is None:
        return False
    dist = shapely.hausdorff_distance(region.geometry(), shapely.Polygon(want))
    return bool(dist <= REGION_TOL_M)


def _formation_of(intent: Intent, target: str) -> str | None:
    for g in intent.groups:
        if g.all_targets or target in g.targets:
            return g.formation or intent.formation
    return None


def score(
    intent: Intent | None, exp: dict[str, Any], caps: Capabilities | None = None
) -> dict[str, bool]:
    """Field -> correct, for the fields ``exp`` names (``intent`` None: rejected).

    ``exp`` is an expected intent in corpus format (``{"reject": true}`` for a regression
    item that must be refused). ``size`` and ``polygon`` are scored only when ``caps``
    (default: :meth:`Capabilities.detect`) says the intent can hold them. The ``reject``
    key says whether acceptance was right.
    """
    caps = caps or Capabilities.detect()
    if exp.get("reject"):
        return {"reject": intent is None}
    out: dict[str, bool] = {"reject": intent is not None}
    for f in FIELDS:
        if f not in exp and not (f == "formation" and "formations" in exp):
            continue
        if f in unsupported_fields(exp, caps):
            continue
        if intent is None:
            out[f] = False
            continue
        want = exp.get(f)
        if f == "targets":
            if want == "all":
                ok = len(intent.groups) == 1 and (
                    intent.groups[0].all_targets or set(intent.groups[0].targets) == set(CARS)
                )
            else:
                got = {frozenset(g.targets) for g in intent.groups if not g.all_targets}
                ok = got == {frozenset(t) for t in want} and len(intent.groups) == len(want)
        elif f == "formation":
            if "formations" in exp:
                ok = all(_formation_of(intent, t) == s for t, s in exp["formations"].items())
            elif intent.groups:
                ok = all((g.formation or intent.formation) == want for g in intent.groups)
            else:
                ok = intent.formation == want
        elif f in ("spacing", "altitude"):
            got = getattr(intent, f)
            ok = (got is None and want is None) or (
                got is not None and want is not None and abs(got - want) <= 1e-3 * max(1, want)
            )
        elif f == "region":
            r = intent.search_region
            ok = r is not None and bool(np.allclose(r.bounds(), want, atol=REGION_TOL_M))
        elif f == "polygon":
            ok = _polygon_ok(intent.search_region, want)
        elif f == "size":
            ok = _size_ok(intent, want)
        else:
            ok = getattr(intent, f) == want
        out[f] = bool(ok)
    return out


def as_expected(intent: Intent) -> dict[str, Any]:
    """An intent in corpus ``expected`` format (for reports; fields as the scorer reads)."""
    out: dict[str, Any] = {"mode": intent.mode}
    groups = intent.groups
    if groups:
        if len(groups) == 1 and groups[0].all_targets:
            out["targets"] = "all"
        else:
            out["targets"] = [list(g.targets) for g in groups]
            shapes = {t: g.formation or intent.formation for g in groups for t in g.targets}
            if any(s != intent.formation for s in shapes.values()):
                out["formations"] = shapes
    out["formation"] = intent.formation
    out["spacing"] = intent.spacing
    out["altitude"] = intent.altitude
    out["even_split"] = intent.even_split
    r = intent.search_region
    if r is not None:
        out["region"] = [round(float(v), 3) for v in r.bounds()]
        if getattr(r, "kind", "box") != "box":
            out["polygon"] = [
                [round(float(x), 3), round(float(y), 3)] for x, y in r.vertices_array()
            ]
    if intent.on_detect is not None:
        out["on_detect"] = intent.on_detect
    if intent.hold_position:
        out["hold_position"] = True
    size = size_of(intent)
    if size is not None:
        out["size"] = {"kind": size[0], "value_m": size[1]}
    return out


@dataclass(frozen=True)
class ItemResult:
    """One scored command.

    Attributes
    ----------
    item : Item
    outcome : Outcome
    fields : Mapping[str, bool]
        Field -> correct for the fields the expected intent names (empty for must-refuse
        commands, setup failures and crashes).
    got : Intent or None
        The accepted intent (None when refused, not run or crashed).
    error : str
        The refusal or crash message (of the setup command for a setup failure).
    setup : str
        The ``after`` command (or preset name) that failed, for setup failures.
    unsupported : tuple of str
        Expected fields the intent cannot hold.
    latency_s : float
        Time to interpret the command itself (s).
    produced_by : str or None
        Backend that produced ``got`` (the rules when an LLM interpreter fell back).
    """

    item: Item
    outcome: Outcome
    fields: Mapping[str, bool] = field(default_factory=dict)
    got: Intent | None = None
    error: str = ""
    setup: str = ""
    unsupported: tuple[str, ...] = ()
    latency_s: float = 0.0
    produced_by: str | None = None

    @property
    def wrong(self) -> tuple[str, ...]:
        """Fields scored wrong, then the unsupported ones."""
        return tuple(f for f, ok in self.fields.items() if not ok) + self.unsupported

    def record(self) -> dict[str, Any]:
        """JSON-ready summary (text, expected, got) for failure listings."""
        return {
            "id": self.item.id,
            "kind": self.item.kind,
            "outcome": self.outcome.value,
            "text": self.item.text,
            "after": list(self.item.after),
            "current": self.item.current,
            "expected": "error" if self.item.expected is None else dict(self.item.expected),
            "got": as_expected(self.got) if self.got is not None else None,
            "wrong": list(self.wrong),
            "error": self.error,
            "setup": self.setup,
            "produced_by": self.produced_by,
        }


def classify(item: Item, intent: Intent | None, caps: Capabilities) -> ItemResult:
    """The outcome of ``item`` given the interpreter's answer (``intent`` None: refused)."""
    if item.expected is None:
        outcome = Outcome.REFUSED_OK if intent is None else Outcome.ACCEPTED_BAD
        return ItemResult(item, outcome, got=intent)
    missing = unsupported_fields(item.expected, caps)
    fields = score(intent, dict(item.expected), caps)
    fields.pop("reject", None)
    if intent is None:
        outcome = Outcome.UNSUPPORTED if missing else Outcome.FALSE_REFUSAL
    elif missing or not all(fields.values()):
        outcome = Outcome.SILENT_WRONG
    else:
        outcome = Outcome.CORRECT
    return ItemResult(item, outcome, fields, intent, unsupported=missing)


class _Status(StrEnum):
    """How one replayed ``after`` command ended."""

    OK = "ok"
    REFUSED = "refused"
    CRASH = "crash"


#: A cached replay step: (OK, Intent) or (REFUSED | CRASH, message).
_Step = tuple[_Status, Any]


def _attempt(interp: Interpreter, text: str, ctx: InterpretContext, cur: Intent | None) -> _Step:
    try:
        return _Status.OK, interp.interpret(text, ctx, cur)
    except IntentError as exc:
        return _Status.REFUSED, str(exc)
    except LLMUnavailable:
        raise
    except Exception as exc:  # a crash is an outcome, not an abort
        return _Status.CRASH, f"{type(exc).__name__}: {exc}"


def setup_current(
    interp: Interpreter,
    item: Item,
    cache: dict[tuple, _Step] | None = None,
    presets: Mapping[str, Intent] | None = None,
) -> tuple[Intent | None, ItemResult | None]:
    """The current intent for ``item``: its ``after`` commands replayed through ``interp``.

    Each command is interpreted with the result of the one before as the current intent
    (the first with none); results are cached by (context, command prefix) in ``cache``.
    A regression item's ``current`` preset comes from ``presets`` (default: built by the
    rules). Returns ``(current, None)`` or ``(None, result)`` with a setup-failure / crash
    result.
    """
    cache = {} if cache is None else cache
    ctx = CONTEXTS[item.context]
    cur: Intent | None = None
    if item.current:
        try:
            cur = (presets if presets is not None else current_intents())[item.current]
        except (IntentError, KeyError) as exc:
            return None, ItemResult(
                item, Outcome.SETUP_FAILURE, error=str(exc), setup=f"preset {item.current}"
            )
    for k, text in enumerate(item.after):
        key = (item.context, item.after[: k + 1])
        if key not in cache:
            cache[key] = _attempt(interp, text, ctx, cur)
        status, value = cache[key]
        if status is not _Status.OK:
            outcome = Outcome.SETUP_FAILURE if status is _Status.REFUSED else Outcome.CRASH
            return None, ItemResult(item, outcome, error=value, setup=text)
        cur = value
    return cur, None


def evaluate(
    interp: Interpreter,
    item: Item,
    caps: Capabilities | None = None,
    cache: dict[tuple, _Step] | None = None,
    presets: Mapping[str, Intent] | None = None,
) -> ItemResult:
    """Interpret ``item`` (after its setup) with ``interp`` and classify the answer."""
    caps = caps or Capabilities.detect()
    cur, failed = setup_current(interp, item, cache, presets)
    if failed is not None:
        return failed
    ctx = CONTEXTS[item.context]
    t0 = time.perf_counter()
    error, produced = "", None
    try:
        reading = read(interp, item.text, ctx, cur)
        intent: Intent | None = reading.intent
        produced = getattr(reading.backend, "value", str(reading.backend))
    except IntentError as exc:
        intent, error = None, str(exc)
    except LLMUnavailable:
        raise
    except Exception as exc:  # a crash is an outcome, not an abort
        lat = time.perf_counter() - t0
        return ItemResult(item, Outcome.CRASH, error=f"{type(exc).__name__}: {exc}", latency_s=lat)
    lat = time.perf_counter() - t0
    res = classify(item, intent, caps)
    return ItemResult(
        item,
        res.outcome,
        res.fields,
        res.got,
        error=error,
        unsupported=res.unsupported,
        latency_s=lat,
        produced_by=produced if intent is not None else None,
    )


def score_corpus(
    interp: Interpreter,
    items: Sequence[Item],
    caps: Capabilities | None = None,
    progress: str | None = None,
) -> list[ItemResult]:
    """Evaluate every item with one interpreter (replays cached across items).

    ``progress``: a label for progress lines on stderr every 10 commands (None: quiet).
    """
    caps = caps or Capabilities.detect()
    cache: dict[tuple, _Step] = {}
    presets: dict[str, Intent] | None = None
    if any(it.current for it in items):
        presets = current_intents()
    out = []
    for n, item in enumerate(items, 1):
        out.append(evaluate(interp, item, caps, cache, presets))
        if progress and n % 10 == 0:
            print(f"{progress}: {n}/{len(items)} commands", file=sys.stderr, flush=True)
    return out


def _ratio(num: int, den: int) -> float | None:
    return round(num / den, 3) if den else None


def tally(results: Sequence[ItemResult]) -> dict[str, Any]:
    """Outcome counts and rates of ``results``.

    ``whole_intent_accuracy`` is (correct + refused_ok) / all commands (setup failures and
    crashes count as not right); ``false_refusal_rate`` is per good command,
    ``silent_wrong_rate`` per command, ``accepted_bad_rate`` per must-refuse command.
    """
    c = Counter(r.outcome for r in results)
    n = len(results)
    bad = sum(r.item.must_refuse for r in results)
    good = n - bad
    counts = {o.value: c.get(o, 0) for o in Outcome}
    return {
        "n": n,
        "good": good,
        "must_refuse": bad,
        "counts": counts,
        "whole_intent_accuracy": _ratio(sum(c.get(o, 0) for o in RIGHT), n),
        "false_refusal_rate": _ratio(counts["false_refusal"], good),
        "silent_wrong_rate": _ratio(counts["silent_wrong"], n),
        "accepted_bad_rate": _ratio(counts["accepted_bad"], bad),
        "unsupported_rate": _ratio(counts["unsupported"], good),
        "setup_failure_rate": _ratio(counts["setup_failure"], n),
    }


def _kind_key(kind: str) -> tuple[int, str]:
    return (KIND_ORDER.index(kind) if kind in KIND_ORDER else len(KIND_ORDER), kind)


def summarise(results: Sequence[ItemResult]) -> dict[str, Any]:
    """Overall and per-kind :func:`tally`, per-field accuracy and the failures."""
    kinds = sorted({r.item.kind for r in results}, key=_kind_key)
    per_field: dict[str, list[bool]] = {}
    for r in results:
        for f, ok in r.fields.items():
            per_field.setdefault(f, []).append(ok)
    return {
        "overall": tally(results),
        "by_kind": {k: tally([r for r in results if r.item.kind == k]) for k in kinds},
        "field_accuracy": {f: round(float(np.mean(v)), 3) for f, v in per_field.items()},
        "field_counts": {f: len(v) for f, v in per_field.items()},
        "failures": [r.record() for r in results if r.outcome not in RIGHT],
    }


# ------------------------------------------------------------------------ backends
def available_backends(base_url: str | None) -> list[str]:
    names = ["rules"]
    if importlib.util.find_spec("llama_cpp") is not None and find_smollm2():
        names.append("embedded")
    if base_url:
        names.append("openai")
    return names


def _config(name: str, args) -> LLMConfig:
    return LLMConfig.from_flags(
        name,
        base_url=args.base_url,
        model=args.model,
        timeout=args.timeout,
        n_threads=args.threads,
    )


class _Recorder:
    """Event hook that keeps the kinds of the events since the last :meth:`clear`."""

    def __init__(self) -> None:
        self.events: list[tuple[str, dict]] = []

    def __call__(self, kind: str, **data: Any) -> None:
        self.events.append((kind, data))

    def clear(self) -> None:
        self.events.clear()


def run_commands(name: str, corpus: Sequence[Item], args) -> dict:
    """Interpret the corpus with backend ``name``: outcomes, per-field accuracy, LLM rates.

    LLM rates (``fallback_rate``, ``llm_answered_rate``, conflicts) are of the scored
    commands themselves; ``llm_calls`` / ``invalid_answer_rate`` include the replayed
    ``after`` commands.
    """
    stats = LLMStats()
    rec = _Recorder()
    if name == "rules":
        interp: Interpreter = _RULES
    else:
        cfg = _config(name, args)
        interp = LLMInterpreter(make_chat(cfg), cfg, _RULES, rec, stats)
    caps = Capabilities.detect()
    cache: dict[tuple, _Step] = {}
    presets = current_intents() if any(it.current for it in corpus) else None
    results: list[ItemResult] = []
    fallbacks = conflicts = 0
    for n, item in enumerate(corpus, 1):
        _, failed = setup_current(interp, item, cache, presets)
        rec.clear()
        if failed is not None:
            results.append(failed)
        else:
            # the item's own call, its events alone (the setup is cached)
            results.append(evaluate(interp, item, caps, cache, presets))
        fallbacks += any(k == "llm_fallback" for k, _ in rec.events)
        conflicts += any(k == "interpretation_conflict" for k, _ in rec.events)
        if getattr(args, "progress", False) and n % 10 == 0:
            print(f"{name}: {n}/{len(corpus)} commands", file=sys.stderr, flush=True)
    n = len(corpus)
    summ = summarise(results)
    overall = summ["overall"]
    lat = np.asarray([r.latency_s for r in results] or [0.0])
    summary = stats.llm_summary().get("interpreter", {})
    llm = name != "rules"
    answered = [r for r in results if r.produced_by not in (None, "rules")]
    accept = overall["good"]
    return {
        "backend": name,
        "commands": n,
        "capabilities": {"size": caps.size, "polygon": caps.polygon},
        "overall": overall,
        "by_kind": summ["by_kind"],
        "field_accuracy": summ["field_accuracy"],
        "field_counts": summ["field_counts"],
        "whole_intent_accuracy": overall["whole_intent_accuracy"],
        "rejection_recall": _ratio(overall["counts"]["refused_ok"], overall["must_refuse"]),
        "false_rejection_rate": _ratio(
            overall["counts"]["false_refusal"] + overall["counts"]["unsupported"], accept
        ),
        "silent_wrong_rate": overall["silent_wrong_rate"],
        "llm_calls": summary.get("calls", 0),
        "invalid_answer_rate": summary.get("invalid_rate"),
        "timeouts": summary.get("timeouts", 0),
        "fallback_rate": _ratio(fallbacks, n) if llm else None,
        "conflict_rate": _ratio(conflicts, n) if llm else None,
        "llm_answered_rate": _ratio(len(answered), n) if llm else None,
        "llm_answered_accuracy": _ratio(sum(r.outcome in RIGHT for r in answered), len(answered))
        if answered
        else None,
        "latency_p50_s": round(float(np.percentile(lat, 50)), 4),
        "latency_p95_s": round(float(np.percentile(lat, 95)), 4),
        "failures": summ["failures"],
    }


# ----------------------------------------------------------------------- verifier
#: Example constants for the bound (state them with the result): graph eigenvalue λ,
#: disturbance level w̄ (m/s), reference jump J̄ (m), checking period Δt (s),
#: specification gaps ε_C, ε_W (m), horizon K checks, initial error η0 (m).
BOUND_EXAMPLE = {
    "lam": 0.5,
    "w_bar": 0.5,
    "j_bar": 2.0,
    "delta_t": 5.0,
    "eps_c": 0.5,
    "eps_w": 10.0,
    "K": 20,
    "p0": 0.0,
    "eta0": 5.0,
}


def _bounds(false_alarm: float, miss: float) -> dict:
    a, b = float(false_alarm), 1.0 - float(miss)
    ex = BOUND_EXAMPLE
    out: dict[str, Any] = {"a": round(a, 4), "b": round(b, 4)}
    if a + b <= 0:
        out.update(pi_w=None, long_run_bound_m=None, horizon_bound_m=None)
        return out
    lr = long_run_bound(
        ex["delta_t"], ex["lam"], ex["w_bar"], ex["j_bar"], ex["eps_c"], ex["eps_w"], a, b
    )
    hb = horizon_bound(
        ex["K"],
        ex["delta_t"],
        ex["lam"],
        ex["w_bar"],
        ex["j_bar"],
        ex["eps_c"],
        ex["eps_w"],
        ex["p0"],
        a,
        b,
        ex["eta0"],
    )
    out.update(
        pi_w=round(a / (a + b), 4),
        long_run_bound_m=round(lr.total, 3),
        long_run_specification_m=round(lr.specification, 3),
        horizon_bound_m=round(hb.total, 3),
    )
    return out


def run_verifier(name: str, n_states: int, args) -> dict:
    """False-alarm / miss rates of backend ``name`` on recorded states, and the bound."""
    n_wrong = max(1, n_states // 8)
    states = verification_states(n_consistent=n_states - 4 * n_wrong, n_per_wrong_kind=n_wrong)
    sup = SupervisorConfig()
    verdicts_raw, verdicts_eff, truth = [], [], []
    no_decision = 0
    lat: list[float] = []
    stats = LLMStats()
    ver = None
    if name != "rules":
        cfg = _config(name, args)
        ver = LLMVerifier(make_chat(cfg), cfg, RuleVerifier(sup), stats=stats)
    for s in states:
        truth.append(s.wrong)
        rule = RuleVerifier(sup)
        t0 = time.perf_counter()
        if ver is None:
            d = rule.verify(s.intent, s.plan, s.obs, s.clusters)
            verdicts_raw.append(d.correct)
            verdicts_eff.append(d.correct)
        else:
            ver.fallback = rule  # fresh numeric state per recorded check
            d = ver.verify(s.intent, s.plan, s.obs, s.clusters)
            llm = d.findings.get("llm", {})
            if llm.get("decision", True) is None:
                no_decision += 1
                verdicts_raw.append(False)  # no answer: no correction requested
            else:
                verdicts_raw.append(bool(llm["feedback"]))
            verdicts_eff.append(d.correct)
        lat.append(time.perf_counter() - t0)
    truth_a = np.asarray(truth)

    def rates(v):
        v = np.asarray(v)
        fa = float(np.mean(v[~truth_a])) if (~truth_a).any() else 0.0
        miss = float(np.mean(~v[truth_a])) if truth_a.any() else 0.0
        return fa, miss

    fa_raw, miss_raw = rates(verdicts_raw)
    fa_eff, miss_eff = rates(verdicts_eff)
    out = {
        "backend": name,
        "states": len(states),
        "wrong_states": int(truth_a.sum()),
        "no_decision_rate": round(no_decision / len(states), 3) if ver else None,
        "verdict": {
            "false_alarm": round(fa_raw, 3),
            "miss": round(miss_raw, 3),
            **_bounds(fa_raw, miss_raw),
        },
        "with_numeric_veto": {
            "false_alarm": round(fa_eff, 3),
            "miss": round(miss_eff, 3),
            **_bounds(fa_eff, miss_eff),
        },
        "latency_p50_s": round(float(np.percentile(lat, 50)), 4),
        "latency_p95_s": round(float(np.percentile(lat, 95)), 4),
    }
    return out


# ------------------------------------------------------------------------- output
def _fmt(v) -> str:
    if v is None:
        return "-"
    if isinstance(v, float):
        return f"{v:.3f}" if v < 10 else f"{v:.1f}"
    return str(v)


def _md_row(cells: Sequence[Any]) -> str:
    return "| " + " | ".join(str(c) for c in cells) + " |"


def _md_head(cells: Sequence[str], left: int = 1) -> list[str]:
    return [_md_row(cells), "|" + "---|" * left + "---:|" * (len(cells) - left)]


#: Outcome columns of the per-kind table: (header, outcome).
OUTCOME_COLUMNS = (
    ("false refusals", Outcome.FALSE_REFUSAL),
    ("**silent wrong**", Outcome.SILENT_WRONG),
    ("must-refuse accepted", Outcome.ACCEPTED_BAD),
    ("unsupported field", Outcome.UNSUPPORTED),
    ("setup failures", Outcome.SETUP_FAILURE),
    ("crashes", Outcome.CRASH),
)


def kind_table(row: dict) -> list[str]:
    """Markdown lines: per kind and overall, n, whole-intent accuracy and outcome counts."""
    head = ["kind", "n", "must refuse", "whole intent", *(h for h, _ in OUTCOME_COLUMNS)]
    lines = _md_head(head)
    parts = [*row["by_kind"].items(), ("**all**", row["overall"])]
    for kind, t in parts:
        name = kind if kind.startswith("*") else f"`{kind}`"
        whole = _fmt(t["whole_intent_accuracy"])
        cells = [name, t["n"], t["must_refuse"], f"**{whole}**" if kind == "**all**" else whole]
        cells += [t["counts"][o.value] for _, o in OUTCOME_COLUMNS]
        lines.append(_md_row(cells))
    return lines


def field_table(cmd: list[dict]) -> list[str]:
    """Markdown lines: per backend, per-field accuracy and the overall rates."""
    cols = [f for f in FIELDS if any(f in r["field_counts"] for r in cmd)]
    head = [
        "backend",
        *cols,
        "whole",
        "must-refuse refused",
        "good refused",
        "silent wrong",
        "invalid",
        "fallback",
        "conflict",
        "llm-answered (acc)",
        "p50 s",
        "p95 s",
    ]
    lines = _md_head(head)
    for r in cmd:
        fa = r["field_accuracy"]
        answered = (
            "-"
            if r["llm_answered_rate"] is None
            else f"{_fmt(r['llm_answered_rate'])} ({_fmt(r['llm_answered_accuracy'])})"
        )
        vals = [
            r["backend"],
            *(_fmt(fa.get(c)) for c in cols),
            _fmt(r["whole_intent_accuracy"]),
            _fmt(r["rejection_recall"]),
            _fmt(r["false_rejection_rate"]),
            _fmt(r["silent_wrong_rate"]),
            _fmt(r["invalid_answer_rate"]),
            _fmt(r["fallback_rate"]),
            _fmt(r["conflict_rate"]),
            answered,
            _fmt(r["latency_p50_s"]),
            _fmt(r["latency_p95_s"]),
        ]
        lines.append(_md_row(vals))
    if cmd:
        counts = cmd[0]["field_counts"]
        lines.append(
            "n: "
            + ", ".join(f"{c} {counts.get(c, 0)}" for c in cols)
            + f" (of {cmd[0]['commands']})"
        )
    return lines


def print_tables(cmd: list[dict], ver: list[dict], corpus: str = "regression") -> None:
    for r in cmd:
        caps = r["capabilities"]
        print(
            f"Command interpretation, backend {r['backend']}, corpus {corpus}: {r['commands']} "
            f"commands (intent holds size: {caps['size']}, polygon: {caps['polygon']})"
        )
        print("\n".join(kind_table(r)))
        print()
    if cmd:
        print("Per-field accuracy (fraction correct) and rates")
        print("\n".join(field_table(cmd)))
        print()
    if not ver:
        return
    ex = BOUND_EXAMPLE
    print(
        "Verification on recorded states; chain a = false-alarm rate, b = 1 - miss rate; bound "
        f"with lambda={ex['lam']}, w_bar={ex['w_bar']} m/s, J_bar={ex['j_bar']} m, "
        f"dt={ex['delta_t']} s, eps_C={ex['eps_c']} m, eps_W={ex['eps_w']} m, K={ex['K']}, "
        f"p0={ex['p0']}, eta0={ex['eta0']} m"
    )
    print(
        "backend | decision | false-alarm | miss | a | b | pi_W | long-run bound m | "
        "K-horizon bound m | no-decision | p50 s"
    )
    for r in ver:
        for key in ("verdict", "with_numeric_veto"):
            v = r[key]
            print(
                " | ".join(
                    [
                        r["backend"],
                        key,
                        _fmt(v["false_alarm"]),
                        _fmt(v["miss"]),
                        _fmt(v["a"]),
                        _fmt(v["b"]),
                        _fmt(v["pi_w"]),
                        _fmt(v["long_run_bound_m"]),
                        _fmt(v["horizon_bound_m"]),
                        _fmt(r["no_decision_rate"]),
                        _fmt(r["latency_p50_s"]),
                    ]
                )
            )


#: Failure categories listed by ``--errors``, worst first.
ERROR_ORDER = (
    Outcome.SILENT_WRONG,
    Outcome.ACCEPTED_BAD,
    Outcome.CRASH,
    Outcome.FALSE_REFUSAL,
    Outcome.UNSUPPORTED,
    Outcome.SETUP_FAILURE,
)


def _compact(obj: Any) -> str:
    return json.dumps(obj, ensure_ascii=False, separators=(", ", ": "))


def print_errors(row: dict, n: int) -> None:
    """The first ``n`` failures of each category of one backend: text, expected, got."""
    print(f"\n{row['backend']}: first {n} failures per category")
    for outcome in ERROR_ORDER:
        fails = [f for f in row["failures"] if f["outcome"] == outcome.value]
        if not fails:
            continue
        print(f"\n== {outcome.value} ({len(fails)})")
        for f in fails[:n]:
            print(f"- {f['id']}: {f['text']!r}")
            for prev in f["after"]:
                print(f"    after: {prev!r}")
            if f["current"]:
                print(f"    current: {f['current']}")
            print(f"    expected: {_compact(f['expected'])}")
            if f["got"] is not None:
                print(f"    got:      {_compact(f['got'])}")
                print(f"    wrong:    {', '.join(f['wrong'])}")
            if f["setup"]:
                print(f"    setup failed at {f['setup']!r}")
            if f["error"]:
                print(f"    error:    {f['error'][:300]}")


def select(items: list[Item], limit: int | None) -> list[Item]:
    """``limit`` items evenly spread over ``items`` (all when None or larger)."""
    if not limit or limit >= len(items):
        return items
    idx = np.linspace(0, len(items) - 1, limit).round().astype(int)
    return [items[i] for i in sorted(set(idx.tolist()))]


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument(
        "--corpus",
        default="regression",
        help="regression (default), dev, test (held out: every look is recorded) or a path",
    )
    ap.add_argument("--backends", default=None, help="comma list (default: all available)")
    ap.add_argument("--base-url", default=None, help="OpenAI-compatible server (enables openai)")
    ap.add_argument("--model", default=None)
    ap.add_argument("--timeout", type=float, default=30.0)
    ap.add_argument("--threads", type=int, default=None, help="embedded model CPU threads")
    ap.add_argument("--limit", type=int, default=None, help="evenly subsample N commands")
    ap.add_argument("--states", type=int, default=40, help="recorded verification states")
    ap.add_argument("--skip-verifier", action="store_true")
    ap.add_argument("--json", action="store_true")
    ap.add_argument(
        "--errors",
        type=int,
        default=0,
        metavar="N",
        help="print the first N failures of each category (development, not on test)",
    )
    ap.add_argument("--show-failures", action="store_true", help="same as --errors 1000")
    ap.add_argument("--progress", action="store_true", help="progress lines on stderr")
    args = ap.parse_args(argv)
    path = resolve_corpus(args.corpus)
    if not path.is_file():
        print(f"corpus {args.corpus!r}: no such file {path}", file=sys.stderr)
        return 2
    n_errors = 1000 if args.show_failures else args.errors
    test = is_test_split(path)
    if test and n_errors:
        print(
            "--errors / --show-failures are for development on dev; the test half's failures "
            "are read only at the final scoring (use --json and record the look)",
            file=sys.stderr,
        )
        return 2
    if test:
        print(TEST_BANNER, file=sys.stderr, flush=True)
        if not args.json:
            print(TEST_BANNER)
    names = args.backends.split(",") if args.backends else available_backends(args.base_url)
    corpus = select(load_items(path), args.limit)
    cmd_rows, ver_rows = [], []
    for name in names:
        try:
            cmd_rows.append(run_commands(name, corpus, args))
            if not args.skip_verifier:
                ver_rows.append(run_verifier(name, args.states, args))
        except LLMUnavailable as exc:
            print(f"{name}: unavailable: {exc}", file=sys.stderr)
    label = args.corpus if args.corpus in CORPORA else str(path)
    if args.json:
        print(
            json.dumps(
                {
                    "corpus": label,
                    "test_split": test,
                    "commands": cmd_rows,
                    "verification": ver_rows,
                    "bound_example": BOUND_EXAMPLE,
                },
                indent=2,
                ensure_ascii=False,
            )
        )
    else:
        print_tables(cmd_rows, ver_rows, label)
        for r in cmd_rows if n_errors else ():
            print_errors(r, n_errors)
    if test:
        print(TEST_BANNER, file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

"""LLM implementations of the outer layer, the middle-layer check and the formation generator.

Every LLM answer goes through the same chain (see ``docs/llm.md``):

1. **parse** -- JSON (code fences tolerated) / CSV for formations;
2. **schema** -- :class:`~uavgent.intent.Intent` (pydantic, ``extra="forbid"``),
   :class:`VerifierAnswer`, or :func:`~uavgent.formations.validate_offsets`;
3. **grounding** -- :func:`~uavgent.intent.check_intent`, the one check shared with the
   rules (targets exist, spacing / altitude inside the limits, search region inside the
   geofence, drone counts), each problem classified grounding or limit;
4. on failure: **re-prompt** with the error (``config.max_retries`` times), except for
   limit violations, which are never re-prompted (the model would be invited to clamp an
   out-of-range request silently); then the deterministic **fallback**
   (:class:`~uavgent.outer.interpreter.RuleInterpreter`,
   :class:`~uavgent.middle.verifier.RuleVerifier`,
   :func:`~uavgent.formations.formation_offsets`). If the rules interpreter rejects the
   command too, its :class:`~uavgent.intent.IntentError` is raised: the command is rejected.

An unreachable server (:class:`~uavgent.llm.client.LLMUnavailable`) is not retried: the
fallback answers at once, one warning is logged per outage, and the LLM is skipped for
``config.unavailable_cooldown_s``. Every step is reported through ``on_event(kind, **data)``
(kinds ``llm_call``, ``llm_fallback``, ``llm_veto``) and counted in :class:`LLMStats`.

Numeric veto (:class:`LLMVerifier`): the LLM's verdict can only *add* a correction. A
correction re-plans from the stored intent (the supervisor computes the references; the
LLM never moves drones), so an LLM false alarm costs a re-plan, while an LLM "consistent"
against a numeric finding (grouping mismatch, unbalanced groups, distorted references,
drones not converging) is overruled: success is judged from the simulated state.
"""

from __future__ import annotations

import copy
import functools
import json
import logging
import re
import threading
import time
from collections.abc import Callable
from enum import StrEnum
from typing import Any

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, ValidationError

from uavgent.backend import Backend
from uavgent.formations import (
    FormationError,
    formation_offsets,
    parse_formation_csv,
    validate_offsets,
)
from uavgent.intent import (
    Intent,
    IntentError,
    InterpretContext,
    ProblemKind,
    check_intent,
)
from uavgent.llm.client import (
    ChatBackend,
    LLMConfig,
    LLMError,
    LLMTimeout,
    LLMUnavailable,
    make_chat,
)
from uavgent.llm.prompts import PROMPT_VERSION, fewshot_messages, fill, load_prompt, prompt_id
from uavgent.llm.stats import CallRecord, LLMStats
from uavgent.middle.plans import Plan
from uavgent.middle.supervisor import SupervisorConfig
from uavgent.middle.verifier import (
    NUMERIC_FINDINGS,
    Decision,
    DecisionKind,
    Observation,
    RuleVerifier,
)
from uavgent.outer.base import Interpretation, Interpreter, disagreements
from uavgent.outer.interpreter import RuleInterpreter, check_command_input

__all__ = [
    "AnswerError",
    "AnswerKind",
    "LLMFormation",
    "LLMInterpreter",
    "LLMVerifier",
    "VerifierAnswer",
    "extract_json",
    "feedback_csv",
    "intent_answer_schema",
    "make_formation",
    "make_interpreter",
    "make_verifier",
    "render_context",
    "semantic_problems",
    "validate_intent_answer",
]

log = logging.getLogger("uavgent.llm")

EventHook = Callable[..., None]
_RAW_EVENT_CHARS = 4000  # raw answers are kept in events up to this length
_REPROMPT_CHARS = 1500


# ------------------------------------------------------------------------ answers


class AnswerKind(StrEnum):
    """Stage at which an LLM answer failed (the ``error_kind`` of ``llm_call`` events).

    ``PARSE``: not JSON / CSV; ``SCHEMA``: wrong fields or types; ``GROUNDING`` and
    ``LIMIT``: the :class:`~uavgent.intent.ProblemKind` of the failed
    :func:`~uavgent.intent.check_intent` (unknown targets, ... / spacing, altitude,
    geofence or drone counts outside the context limits; limits are never re-prompted).
    """

    PARSE = "parse"
    SCHEMA = "schema"
    GROUNDING = ProblemKind.GROUNDING.value
    LIMIT = ProblemKind.LIMIT.value


class AnswerError(ValueError):
    """An LLM answer that failed validation; ``kind`` is an :class:`AnswerKind`.

    ``kind`` may be given as the enum or its value (``"parse"``, ``"schema"``,
    ``"grounding"``, ``"limit"``); it compares equal to the value.
    """

    def __init__(self, message: str, kind: AnswerKind | str) -> None:
        super().__init__(message)
        self.kind = AnswerKind(kind)


_FENCE = re.compile(r"^\s*```[a-zA-Z0-9_-]*\s*\n?(.*?)\n?\s*```\s*$", re.DOTALL)


def extract_json(raw: str) -> dict:
    """Parse an answer that must be one JSON object (surrounding code fences tolerated).

    Raises :class:`AnswerError` (kind ``"parse"``).
    """
    if not isinstance(raw, str) or not raw.strip():
        raise AnswerError("empty answer", "parse")
    text = raw.strip()
    m = _FENCE.match(text)
    if m:
        text = m.group(1).strip()
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        raise AnswerError(
            f"answer is not valid JSON ({exc.msg} at char {exc.pos})", "parse"
        ) from None
    if not isinstance(data, dict):
        raise AnswerError(f"answer must be a JSON object, got {type(data).__name__}", "parse")
    return data


def _pydantic_errors(exc: ValidationError, limit: int = 3) -> str:
    parts = []
    for e in exc.errors()[:limit]:
        loc = ".".join(str(p) for p in e.get("loc", ())) or "answer"
        parts.append(f"{loc}: {e.get('msg', 'invalid')}")
    more = exc.error_count() - limit
    if more > 0:
        parts.append(f"(+{more} more)")
    return "; ".join(parts)


def _fmt(x: float) -> str:
    return f"{x:.6g}"


def semantic_problems(intent: Intent, context: InterpretContext) -> list[tuple[str, str]]:
    """Problems of a schema-valid intent in ``context``: ``[(kind, message)]``.

    :func:`~uavgent.intent.check_intent` (the one check) as ``(kind, message)`` pairs;
    ``kind`` is the :class:`~uavgent.intent.ProblemKind` value, ``"limit"`` or
    ``"grounding"`` (see :class:`AnswerError`): limits are never re-prompted.
    """
    return [(p.kind.value, p.message) for p in check_intent(intent, context)]


def validate_intent_answer(raw: str, text: str, context: InterpretContext) -> Intent:
    """Turn an LLM answer into a checked :class:`Intent` (``raw_text`` = ``text``).

    Raises :class:`AnswerError` at the first stage that fails (parse, schema, then
    :func:`~uavgent.intent.check_intent`). A failed check reports every problem; its kind
    is ``"limit"`` only when all of them are limit problems (else ``"grounding"``).
    """
    data = extract_json(raw)
    data.pop("raw_text", None)
    data["raw_text"] = text[:4000]
    try:
        intent = Intent.model_validate(data)
    except ValidationError as exc:
        raise AnswerError(_pydantic_errors(exc), AnswerKind.SCHEMA) from None
    problems = check_intent(intent, context)
    if problems:
        limit = all(p.kind is ProblemKind.LIMIT for p in problems)
        kind = AnswerKind.LIMIT if limit else AnswerKind.GROUNDING
        raise AnswerError("; ".join(p.message for p in problems), kind)
    return intent


@functools.cache
def _base_answer_schema() -> str:
    s = copy.deepcopy(Intent.model_json_schema())
    s["properties"].pop("raw_text", None)

    def walk(node: Any) -> None:
        if isinstance(node, dict):
            node.pop("maxLength", None)
            if isinstance(node.get("maxItems"), int) and node["maxItems"] > 8:
                node.pop("maxItems")
            node.pop("discriminator", None)
            if node.get("type") == "object" and isinstance(node.get("properties"), dict):
                node["required"] = list(node["properties"])
            for v in node.values():
                walk(v)
        elif isinstance(node, list):
            for v in node:
                walk(v)

    walk(s)
    return json.dumps(s)


def intent_answer_schema(context: InterpretContext | None = None) -> dict:
    """JSON schema the LLM answers with: :class:`Intent` without ``raw_text``.

    Every property is required (grammar-constrained decoders then emit every field in
    order, which small models follow better); long ``maxLength`` / ``maxItems`` bounds are
    dropped (they blow up llama.cpp grammars; pydantic still enforces them). With a
    ``context``, ``groups`` holds at most one group per target (greedy decoding of small
    models otherwise repeats groups until ``max_tokens``). Target names are deliberately
    NOT an enum: a command naming a target that does not exist must fail grounding (and
    be rejected), not be forced onto a real target by the grammar.
    """
    s = json.loads(_base_answer_schema())
    if context is not None:
        s["properties"]["groups"]["maxItems"] = max(1, len(context.target_names))
    return s


class VerifierAnswer(BaseModel):
    """The Auto-correction answer: exactly ``{"feedback": bool, "reason": str}``."""

    model_config = ConfigDict(extra="forbid", strict=True, frozen=True)

    feedback: bool = Field(description="True: the formation should be revised.")
    reason: str = Field(max_length=1000, description="Short explanation (1-2 sentences).")


def _verifier_schema() -> dict:
    s = VerifierAnswer.model_json_schema()
    s["required"] = ["feedback", "reason"]
    s["properties"]["reason"].pop("maxLength", None)
    return s


# ------------------------------------------------------------------------ prompts


def _region_json(region) -> str:
    return json.dumps(region.model_dump(mode="json"), separators=(", ", ": "))


def render_context(context: InterpretContext, current: Intent | None) -> dict[str, str]:
    """The placeholder values of the motion-descriptor input template."""
    labels = context.target_labels
    targets = (
        ", ".join(f"{t} ({labels[t]})" if t in labels else t for t in context.target_names)
        or "none"
    )
    regions = "; ".join(f"{k} = {_region_json(r)}" for k, r in context.regions.items()) or "none"
    groups = (
        "; ".join(f"group {i + 1} = {'+'.join(g)}" for i, g in enumerate(context.current_groups))
        or "none"
    )
    a_lo, a_hi = context.altitude_band
    s_lo, s_hi = context.spacing_range
    limits = (
        f"drones {context.n_drones}, altitude {_fmt(a_lo)}-{_fmt(a_hi)} m, "
        f"spacing {_fmt(s_lo)}-{_fmt(s_hi)} m"
    )
    if context.geofence is not None:
        limits += f", geofence = {_region_json(context.geofence)}"
    cur = "none"
    if current is not None:
        cur = json.dumps(
            current.model_dump(mode="json", exclude={"raw_text"}), separators=(", ", ": ")
        )
    return {
        "TARGETS": targets,
        "REGIONS": regions,
        "GROUPS": groups,
        "LIMITS": limits,
        "CURRENT": cur,
    }


def feedback_csv(plan: Plan, obs: Observation) -> str:
    """FEEDBACK_CSV of the Auto-correction prompt: per planned group a ``# group`` line
    (targets, formation) and rows ``id,x,y,z`` of its drones relative to their centroid (m)."""
    names = obs.target_names
    lines: list[str] = []
    for g, grp in enumerate(plan.groups):
        tg = "+".join(names[t] for t in grp.targets) if grp.targets else "world"
        lines.append(f"# group {g + 1} ({tg}, {grp.formation})")
        lines.append("id,x,y,z")
        if grp.drones.size == 0:
            continue
        p = np.asarray(obs.drone_positions)[grp.drones]
        rel = p - p.mean(axis=0)
        for i, (x, y, z) in zip(grp.drones.tolist(), rel.tolist(), strict=True):
            lines.append(f"{i},{x:.1f},{y:.1f},{z:.1f}")
    return "\n".join(lines)


def _intent_text(intent: Intent) -> str:
    if intent.raw_text.strip():
        return intent.raw_text.strip()
    return f"{intent.mode} in a {intent.formation} formation, spacing {_fmt(intent.spacing)} m"


# ---------------------------------------------------------------------- base class


class _LLMPart:
    """Shared plumbing: events, stats, outage cool-down."""

    role = "?"

    def __init__(
        self,
        chat: ChatBackend,
        config: LLMConfig,
        on_event: EventHook | None,
        stats: LLMStats | None,
    ) -> None:
        self.chat = chat
        self.config = config
        self.on_event = on_event
        self.stats = stats if stats is not None else LLMStats()
        self.backend = Backend(config.backend)
        self.name = self.backend.value
        self._down_until = 0.0
        self._down_reason = ""
        self._lock = threading.Lock()

    def llm_summary(self) -> dict:
        """Metrics summary of the (possibly shared) stats."""
        return self.stats.llm_summary()

    def _emit(self, event: str, **data: Any) -> None:
        if self.on_event is not None:
            self.on_event(event, **data)

    def _skip_reason(self) -> str | None:
        with self._lock:
            if time.monotonic() < self._down_until:
                return f"LLM skipped after an outage: {self._down_reason}"
        return None

    def _mark_down(self, exc: LLMUnavailable) -> None:
        with self._lock:
            first = self._down_until == 0.0 or time.monotonic() >= self._down_until
            self._down_until = time.monotonic() + self.config.unavailable_cooldown_s
            self._down_reason = str(exc)
        if first:
            log.warning("LLM %s unavailable, using the rules fallback: %s", self.role, exc)

    def _mark_up(self) -> None:
        with self._lock:
            self._down_until = 0.0

    def _call(self, attempt: int, messages, schema, max_tokens: int | None = None):
        """One call; returns ``(raw, latency, outcome, error, unavailable)``."""
        try:
            raw, latency = self.chat.complete(messages, schema, max_tokens=max_tokens)
        except LLMTimeout as exc:
            return "", float(self.config.timeout_s), "timeout", str(exc), None
        except LLMUnavailable as exc:
            return "", 0.0, "error", str(exc), exc
        except LLMError as exc:
            return "", 0.0, "error", str(exc), None
        except Exception as exc:  # a backend bug must not take the mission down
            log.warning("LLM %s call failed unexpectedly", self.role, exc_info=True)
            return "", 0.0, "error", f"{type(exc).__name__}: {exc}", None
        self._mark_up()
        return raw, float(latency), "ok", "", None

    def _record(self, attempt, latency, raw, outcome, error, unavailable=False, **extra) -> None:
        self.stats.add_call(
            CallRecord(self.role, attempt, latency, raw[:_RAW_EVENT_CHARS], outcome, error),
            unavailable=unavailable,
        )
        self._emit(
            "llm_call",
            role=self.role,
            attempt=attempt,
            latency_s=round(latency, 4),
            raw=raw[:_RAW_EVENT_CHARS],
            outcome=outcome,
            error=error,
            backend=self.name,
            **extra,
        )


# --------------------------------------------------------------------- interpreter


class LLMInterpreter(_LLMPart):
    """Outer layer through an LLM (the paper's Motion Descriptor prompt).

    Implements :class:`~uavgent.outer.interpreter.Interpreter`; ``name`` is the backend
    ("openai" or "embedded"). Whatever the model answers, :meth:`interpret` returns an
    intent that passed :func:`~uavgent.intent.check_intent` -- the LLM's, or the
    fallback's -- or raises :class:`~uavgent.intent.IntentError` (command rejected).

    Parameters
    ----------
    chat : ChatBackend
    config : LLMConfig
        ``max_retries`` re-prompts after invalid answers / timeouts.
    fallback : Interpreter
        Deterministic interpreter used when the LLM gives no valid intent.
    on_event : callable, optional
        ``on_event(kind, **data)``.
    stats : LLMStats, optional
        Shared counters (a private one by default).
    """

    role = "interpreter"

    def __init__(
        self,
        chat: ChatBackend,
        config: LLMConfig,
        fallback: Interpreter | None = None,
        on_event: EventHook | None = None,
        stats: LLMStats | None = None,
        prompt_version: str = PROMPT_VERSION,
    ) -> None:
        super().__init__(chat, config, on_event, stats)
        self.fallback = fallback if fallback is not None else RuleInterpreter()
        self.prompt_version = prompt_version
        self.schema = intent_answer_schema()
        self._system = load_prompt("motion_descriptor", prompt_version)
        self._fewshot = fewshot_messages("motion_descriptor_fewshot", prompt_version)
        self._input = load_prompt("motion_descriptor_input", prompt_version)
        self.prompt = prompt_id("motion_descriptor", prompt_version)

    def messages(
        self, text: str, context: InterpretContext, current: Intent | None = None
    ) -> list[dict[str, str]]:
        """Chat messages for ``text``: system + few-shot (fixed prefix) + this command."""
        user = fill(self._input, COMMAND=" ".join(text.split()), **render_context(context, current))
        return [
            {"role": "system", "content": self._system},
            *map(dict, self._fewshot),
            {"role": "user", "content": user},
        ]

    def fall_back(
        self, reason: str, text: str, context: InterpretContext, current: Intent | None
    ) -> Interpretation:
        """The rules' reading of ``text`` in place of the LLM's, with ``reason`` logged.

        The one place where an LLM interpretation falls back: no valid answer, the LLM
        unavailable, or an LLM intent the swarm cannot fly. Raises IntentError when the
        rules reject the command too.
        """
        self.stats.count(self.role, "fallbacks")
        try:
            intent = self.fallback.interpret(text, context, current)
        except IntentError as exc:
            self._emit(
                "llm_fallback",
                role=self.role,
                reason=reason,
                to=getattr(self.fallback, "name", "rules"),
                result="rejected",
                error=str(exc),
            )
            raise
        self._emit(
            "llm_fallback",
            role=self.role,
            reason=reason,
            to=getattr(self.fallback, "name", "rules"),
            result="intent",
        )
        return Interpretation(intent, self.fallback.backend, note=f"fallback: {reason}")

    def interpret(
        self, text: str, context: InterpretContext, current: Intent | None = None
    ) -> Intent:
        """Ground ``text`` (see the class docstring); raises IntentError if rejected."""
        return self.interpret_traced(text, context, current).intent

    def cross_check(
        self, intent: Intent, text: str, context: InterpretContext, current: Intent | None
    ) -> Interpretation:
        """Check a valid LLM ``intent`` against the rules' reading of the same words.

        The rules reading wins when it exists and differs on mode, targets, per-group
        formations or region (an ``interpretation_conflict`` event records both); when the
        rules cannot read the command the LLM's answer stands, marked single-source.
        """
        try:
            rules = self.fallback.interpret(text, context, current)
        except IntentError as exc:
            self.stats.count(self.role, "single_source")
            self._emit("llm_single_source", role=self.role, rules_error=str(exc))
            return Interpretation(intent, self.backend, single_source=True)
        diffs = disagreements(intent, rules, context.target_names)
        if not diffs:
            return Interpretation(intent, self.backend)
        self.stats.count(self.role, "conflicts")
        self._emit(
            "interpretation_conflict",
            role=self.role,
            text=text,
            differences=diffs,
            llm=intent.model_dump(mode="json"),
            rules=rules.model_dump(mode="json"),
            chosen=self.fallback.backend.value,
        )
        note = "conflict with the rules reading: " + "; ".join(diffs)
        return Interpretation(rules, self.fallback.backend, note=note)

    def interpret_traced(
        self, text: str, context: InterpretContext, current: Intent | None = None
    ) -> Interpretation:
        """Like :meth:`interpret`, naming the backend that produced the intent."""
        check_command_input(text, context, current)
        self.stats.count(self.role, "requests")
        skip = self._skip_reason()
        if skip:
            return self.fall_back(skip, text, context, current)
        base = self.messages(text, context, current)
        messages = base
        schema = intent_answer_schema(context)
        attempts = int(self.config.max_retries) + 1
        reason = "no valid answer"
        for attempt in range(1, attempts + 1):
            raw, latency, outcome, error, down = self._call(attempt, messages, schema)
            if down is not None:
                self._record(
                    attempt, latency, raw, outcome, error, unavailable=True, prompt=self.prompt
                )
                self._mark_down(down)
                return self.fall_back(f"LLM unavailable: {error}", text, context, current)
            if outcome != "ok":
                self._record(attempt, latency, raw, outcome, error, prompt=self.prompt)
                reason = f"{outcome}: {error}"
                continue  # same messages again
            try:
                intent = validate_intent_answer(raw, text, context)
            except AnswerError as exc:
                self._record(
                    attempt,
                    latency,
                    raw,
                    "invalid",
                    str(exc),
                    prompt=self.prompt,
                    error_kind=exc.kind,
                )
                reason = f"invalid answer ({exc.kind}): {exc}"
                if exc.kind == "limit":
                    break  # never re-prompt a limit violation: the rules decide
                messages = [
                    *base,
                    {"role": "assistant", "content": raw[:_REPROMPT_CHARS]},
                    {
                        "role": "user",
                        "content": f"Your answer was rejected: {exc}. "
                        "Answer again with the corrected JSON object only.",
                    },
                ]
                continue
            self._record(attempt, latency, raw, "ok", "", prompt=self.prompt)
            return self.cross_check(intent, text, context, current)
        return self.fall_back(reason, text, context, current)


# ------------------------------------------------------------------------ verifier

#: Numeric findings an LLM "consistent" can never overrule (all of them by default).
VETO_KINDS: frozenset[DecisionKind] = NUMERIC_FINDINGS


class LLMVerifier(_LLMPart):
    """Middle-layer check through an LLM (the paper's Auto-correction prompt).

    Implements :class:`~uavgent.middle.verifier.Verifier`. The numeric ``fallback`` (a
    :class:`~uavgent.middle.verifier.RuleVerifier`) runs at every check; the LLM answer must be
    exactly ``{"feedback": bool, "reason": str}`` (``feedback`` true: revise). Outcomes:

    * no usable answer (invalid, timeout, unreachable) -- "no decision": the numeric
      decision is returned (``source="rules"``);
    * numeric check says *correct* with a kind in ``veto`` -- the numeric decision is
      returned whatever the LLM says (numeric veto, ``source="rules"``, the LLM's verdict
      in ``findings["llm"]``);
    * otherwise the LLM decides (``source="llm"``); the numeric findings are kept.

    One attempt per check (no re-prompt: checks are periodic and the fallback is exact).
    """

    role = "verifier"

    def __init__(
        self,
        chat: ChatBackend,
        config: LLMConfig,
        fallback: RuleVerifier | None = None,
        on_event: EventHook | None = None,
        stats: LLMStats | None = None,
        *,
        supervisor: SupervisorConfig | None = None,
        veto: frozenset[DecisionKind] = VETO_KINDS,
        prompt_version: str = PROMPT_VERSION,
    ) -> None:
        super().__init__(chat, config, on_event, stats)
        self.fallback = (
            fallback if fallback is not None else RuleVerifier(supervisor or SupervisorConfig())
        )
        self.veto = frozenset(DecisionKind(k) for k in veto)
        self.schema = _verifier_schema()
        self._system = load_prompt("auto_correction", prompt_version)
        self._input = load_prompt("auto_correction_input", prompt_version)
        self.prompt = prompt_id("auto_correction", prompt_version)

    def messages(self, intent: Intent, plan: Plan, obs: Observation) -> list[dict[str, str]]:
        """System (fixed) + the instruction and formation CSV of this check."""
        user = fill(
            self._input, USER_TEXT=_intent_text(intent), FEEDBACK_CSV=feedback_csv(plan, obs)
        )
        return [{"role": "system", "content": self._system}, {"role": "user", "content": user}]

    def ask(
        self, intent: Intent, plan: Plan, obs: Observation
    ) -> tuple[VerifierAnswer | None, str]:
        """The LLM's verdict alone (None and the reason when there is none)."""
        skip = self._skip_reason()
        if skip:
            return None, skip
        raw, latency, outcome, error, down = self._call(
            1, self.messages(intent, plan, obs), self.schema, max_tokens=160
        )
        if down is not None:
            self._record(1, latency, raw, outcome, error, unavailable=True, prompt=self.prompt)
            self._mark_down(down)
            return None, f"LLM unavailable: {error}"
        if outcome != "ok":
            self._record(1, latency, raw, outcome, error, prompt=self.prompt)
            return None, f"{outcome}: {error}"
        try:
            data = extract_json(raw)
            answer = VerifierAnswer.model_validate(data)
        except AnswerError as exc:
            self._record(1, latency, raw, "invalid", str(exc), prompt=self.prompt)
            return None, f"invalid answer: {exc}"
        except ValidationError as exc:
            msg = _pydantic_errors(exc)
            self._record(1, latency, raw, "invalid", msg, prompt=self.prompt)
            return None, f"invalid answer: {msg}"
        self._record(1, latency, raw, "ok", "", prompt=self.prompt)
        return answer, ""

    def verify(self, intent: Intent, plan: Plan, obs: Observation, clusters) -> Decision:
        """Decide ``correct`` or ``consistent`` for this check (see the class docstring)."""
        self.stats.count(self.role, "requests")
        numeric = self.fallback.verify(intent, plan, obs, clusters)
        if plan is None:
            return numeric
        answer, why = self.ask(intent, plan, obs)
        findings = dict(numeric.findings)
        if answer is None:
            self.stats.count(self.role, "no_decision")
            self.stats.count(self.role, "fallbacks")
            self._emit(
                "llm_fallback",
                role=self.role,
                reason=why,
                to="rules",
                result="correct" if numeric.correct else "consistent",
            )
            findings["llm"] = {"decision": None, "error": why}
            return Decision(numeric.kind, numeric.reason, findings, Backend.RULES)
        findings["llm"] = {"feedback": answer.feedback, "reason": answer.reason}
        if numeric.kind in self.veto and not answer.feedback:
            self.stats.count(self.role, "vetoes")
            self._emit(
                "llm_veto",
                role=self.role,
                llm_reason=answer.reason,
                rules_reason=numeric.reason,
                finding=numeric.kind.value,
            )
            return Decision(numeric.kind, numeric.reason, findings, Backend.RULES)
        if answer.feedback:
            reason = answer.reason.strip() or "LLM asks for a revision"
            kind = numeric.kind if numeric.correct else DecisionKind.REVISION_REQUESTED
            if numeric.correct:
                reason = f"{reason} [rules: {numeric.reason}]"
            return Decision(kind, reason, findings, "llm")
        reason = answer.reason.strip() or numeric.reason
        return Decision(DecisionKind.CONSISTENT, reason, findings, "llm")


# ----------------------------------------------------------------------- formation


class LLMFormation(_LLMPart):
    """Formation offsets through an LLM (the paper's Formation Instruction prompt).

    :meth:`offsets` asks for the CSV table, parses it with
    :func:`~uavgent.formations.parse_formation_csv` and checks it with
    :func:`~uavgent.formations.validate_offsets` (count, distinct points, spacing) and a
    centring check; invalid tables are re-prompted with the problems, then
    :func:`~uavgent.formations.formation_offsets` answers.
    """

    role = "formation"

    def __init__(
        self,
        chat: ChatBackend,
        config: LLMConfig,
        on_event: EventHook | None = None,
        stats: LLMStats | None = None,
        prompt_version: str = PROMPT_VERSION,
    ) -> None:
        super().__init__(chat, config, on_event, stats)
        self._system = load_prompt("formation_instruction", prompt_version)
        self._input = load_prompt("formation_instruction_input", prompt_version)
        self.prompt = prompt_id("formation_instruction", prompt_version)
        self.last_source = "rules"

    def messages(self, shape: str, n: int, spacing: float, altitude: float) -> list[dict]:
        user = fill(self._input, SHAPE=shape, N=int(n), SPACING=_fmt(spacing), Z=_fmt(altitude))
        return [{"role": "system", "content": self._system}, {"role": "user", "content": user}]

    @staticmethod
    def check(points: np.ndarray, n: int, spacing: float) -> list[str]:
        """Problems of a proposed table (empty: accepted)."""
        problems = validate_offsets(points, n, spacing)
        pts = np.asarray(points, dtype=float)
        if not problems and pts.ndim == 2 and pts.shape[0]:
            c = np.abs(pts[:, :2].mean(axis=0))
            if float(c.max()) > spacing:
                problems.append(
                    f"formation is not centred on (0,0): centroid ({c[0]:.2f}, {c[1]:.2f})"
                )
        return problems

    def offsets(
        self, shape: str, n: int, spacing: float = 2.0, altitude: float = 0.0
    ) -> np.ndarray:
        """``(n, 3)`` offsets (m) of ``shape``: the LLM's if valid, else the geometric ones."""
        self.stats.count(self.role, "requests")
        reason = self._skip_reason()
        if reason is None:
            base = self.messages(shape, n, spacing, altitude)
            messages = base
            tokens = max(int(self.config.max_tokens), 24 * int(n) + 32)
            for attempt in range(1, int(self.config.max_retries) + 2):
                raw, latency, outcome, error, down = self._call(attempt, messages, None, tokens)
                if down is not None:
                    self._record(
                        attempt, latency, raw, outcome, error, unavailable=True, prompt=self.prompt
                    )
                    self._mark_down(down)
                    reason = f"LLM unavailable: {error}"
                    break
                if outcome != "ok":
                    self._record(attempt, latency, raw, outcome, error, prompt=self.prompt)
                    reason = f"{outcome}: {error}"
                    continue
                try:
                    pts = parse_formation_csv(raw)
                    problems = self.check(pts, n, spacing)
                except FormationError as exc:
                    problems = [str(exc)]
                if not problems:
                    self._record(attempt, latency, raw, "ok", "", prompt=self.prompt)
                    self.last_source = "llm"
                    return pts
                msg = "; ".join(problems)
                self._record(attempt, latency, raw, "invalid", msg, prompt=self.prompt)
                reason = f"invalid table: {msg}"
                messages = [
                    *base,
                    {"role": "assistant", "content": raw[:_REPROMPT_CHARS]},
                    {
                        "role": "user",
                        "content": f"The table was rejected: {msg}. "
                        "Output the corrected table only.",
                    },
                ]
        self.stats.count(self.role, "fallbacks")
        self._emit(
            "llm_fallback", role=self.role, reason=reason, to="formation_offsets", result="offsets"
        )
        self.last_source = "rules"
        return formation_offsets(shape, n, spacing, altitude)


# ----------------------------------------------------------------------- factories

_NAMES = ("rules", "embedded", "openai")


def _config(name: str, base_url, model, timeout, config: LLMConfig | None) -> LLMConfig:
    if config is not None:
        return config
    return LLMConfig.from_flags(name, base_url=base_url, model=model, timeout=timeout)


def _check_name(name: str) -> None:
    if name not in _NAMES:
        raise ValueError(f"unknown LLM backend {name!r}; choose one of {list(_NAMES)}")


def make_interpreter(
    name: str = "rules",
    base_url: str | None = None,
    model: str | None = None,
    timeout: float | None = None,
    on_event: EventHook | None = None,
    *,
    config: LLMConfig | None = None,
    chat: ChatBackend | None = None,
    stats: LLMStats | None = None,
) -> Interpreter:
    """Interpreter for ``--llm NAME`` ("rules", "embedded" or "openai").

    "embedded" loads the SmolLM2 model now (raises :class:`LLMUnavailable` with the install
    command when the extra is missing); "openai" connects lazily on the first command.
    """
    _check_name(name)
    if name == "rules":
        return RuleInterpreter()
    cfg = _config(name, base_url, model, timeout, config)
    return LLMInterpreter(chat or make_chat(cfg), cfg, RuleInterpreter(), on_event, stats)


def make_verifier(
    name: str = "rules",
    supervisor: SupervisorConfig | None = None,
    base_url: str | None = None,
    model: str | None = None,
    timeout: float | None = None,
    on_event: EventHook | None = None,
    *,
    config: LLMConfig | None = None,
    chat: ChatBackend | None = None,
    stats: LLMStats | None = None,
):
    """Verifier for ``--llm NAME``: :class:`RuleVerifier` or :class:`LLMVerifier` (which
    wraps a RuleVerifier of ``supervisor`` as its numeric check)."""
    _check_name(name)
    sup = supervisor or SupervisorConfig()
    if name == "rules":
        return RuleVerifier(sup)
    cfg = _config(name, base_url, model, timeout, config)
    return LLMVerifier(chat or make_chat(cfg), cfg, RuleVerifier(sup), on_event, stats)


def make_formation(
    name: str = "rules",
    base_url: str | None = None,
    model: str | None = None,
    timeout: float | None = None,
    on_event: EventHook | None = None,
    *,
    config: LLMConfig | None = None,
    chat: ChatBackend | None = None,
    stats: LLMStats | None = None,
) -> Callable[..., np.ndarray]:
    """``offsets(shape, n, spacing, altitude)`` callable: :func:`formation_offsets` for
    "rules", :meth:`LLMFormation.offsets` otherwise."""
    _check_name(name)
    if name == "rules":
        return formation_offsets
    cfg = _config(name, base_url, model, timeout, config)
    return LLMFormation(chat or make_chat(cfg), cfg, on_event, stats).offsets

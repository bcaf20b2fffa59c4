"""LLM backends of UAVgent: the paper's three prompts behind validation and fallbacks.

The deterministic rules stay the default; an LLM is opt-in (``--llm embedded|openai``).
See ``docs/llm.md``.

* :mod:`uavgent.llm.client` -- :class:`LLMConfig`, :class:`ChatBackend`,
  :class:`OpenAIChat` (any OpenAI-compatible server), :class:`EmbeddedChat` (SmolLM2 via
  llama.cpp, optional extra), errors.
* :mod:`uavgent.llm.backends` -- :class:`LLMInterpreter`, :class:`LLMVerifier`,
  :class:`LLMFormation` and the :func:`make_interpreter` / :func:`make_verifier` /
  :func:`make_formation` factories.
* :mod:`uavgent.llm.prompts` -- versioned prompt templates (package data).
* :mod:`uavgent.llm.stats` -- :class:`LLMStats` (``llm_summary()``).
"""

from uavgent.llm.backends import (
    VETO_KINDS,
    AnswerError,
    LLMFormation,
    LLMInterpreter,
    LLMVerifier,
    VerifierAnswer,
    extract_json,
    feedback_csv,
    intent_answer_schema,
    make_formation,
    make_interpreter,
    make_verifier,
    render_context,
    semantic_problems,
    validate_intent_answer,
)
from uavgent.llm.client import (
    STRUCTURED_MODES,
    ChatBackend,
    EmbeddedChat,
    LLMConfig,
    LLMError,
    LLMRequestError,
    LLMTimeout,
    LLMUnavailable,
    OpenAIChat,
    find_smollm2,
    make_chat,
)
from uavgent.llm.stats import CallRecord, LLMStats, RoleStats

__all__ = [
    "STRUCTURED_MODES",
    "VETO_KINDS",
    "AnswerError",
    "CallRecord",
    "ChatBackend",
    "EmbeddedChat",
    "LLMConfig",
    "LLMError",
    "LLMFormation",
    "LLMInterpreter",
    "LLMRequestError",
    "LLMStats",
    "LLMTimeout",
    "LLMUnavailable",
    "LLMVerifier",
    "OpenAIChat",
    "RoleStats",
    "VerifierAnswer",
    "extract_json",
    "feedback_csv",
    "find_smollm2",
    "intent_answer_schema",
    "make_chat",
    "make_formation",
    "make_interpreter",
    "make_verifier",
    "render_context",
    "semantic_problems",
    "validate_intent_answer",
]

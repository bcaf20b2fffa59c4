"""Who produced an interpretation or a decision: the embedded rules or an LLM backend."""

from __future__ import annotations

from enum import StrEnum

__all__ = ["Backend"]


class Backend(StrEnum):
    """A backend of the outer or middle layer.

    ``RULES`` is the embedded deterministic one (instant, offline); every other backend
    may be slow or fail, so in a ``realtime`` run its calls go to the background.
    """

    RULES = "rules"
    OPENAI = "openai"
    EMBEDDED = "embedded"
    CUSTOM = "custom"
    """A user-supplied backend (e.g. a test double or a remote service)."""

    @property
    def is_rules(self) -> bool:
        """True for the embedded deterministic backend."""
        return self is Backend.RULES

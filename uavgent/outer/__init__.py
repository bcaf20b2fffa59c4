"""Outer layer: operator text -> a validated :class:`~uavgent.intent.Intent`.

The embedded, deterministic :class:`RuleInterpreter` (the paper's Motion Descriptor rules)
is the default; LLM interpreters live in :mod:`uavgent.llm` and implement the same
:class:`Interpreter` protocol.
"""

from __future__ import annotations

from uavgent.outer.base import Interpretation, Interpreter, disagreements, read
from uavgent.outer.interpreter import RuleInterpreter, check_command_input

__all__ = [
    "Interpretation",
    "Interpreter",
    "RuleInterpreter",
    "check_command_input",
    "disagreements",
    "read",
]

"""What every outer-layer backend is and returns, and how two readings are compared.

:class:`Interpreter` is the protocol of the outer layer (the embedded rules and every LLM
interpreter); :func:`read` turns a command into an :class:`Interpretation` that names the
backend that actually produced the intent (an LLM interpreter may answer with its rules
fallback).  :func:`disagreements` compares two readings on what an operator would call a
different order: mode, targets and their grouping, per-group formations, search region.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol, runtime_checkable

from uavgent.backend import Backend
from uavgent.intent import Intent, InterpretContext

__all__ = ["Interpretation", "Interpreter", "disagreements", "read"]


@runtime_checkable
class Interpreter(Protocol):
    """An outer-layer backend: command text (+ context, + current intent) -> Intent.

    ``backend`` says who interprets; anything but :attr:`Backend.RULES` runs in the
    background in a ``realtime`` run.
    """

    backend: Backend

    def interpret(
        self, text: str, context: InterpretContext, current: Intent | None = None
    ) -> Intent:
        """Ground ``text``; raise :class:`~uavgent.intent.IntentError` when it cannot."""
        ...


@dataclass(frozen=True)
class Interpretation:
    """An intent and the backend that produced it.

    Attributes
    ----------
    intent : Intent
    backend : Backend
        Who produced ``intent`` (the rules when an LLM interpreter fell back).
    single_source : bool
        True when only one backend could read the command (an LLM answer the rules could
        not cross-check).
    note : str
        Why the producing backend is not the one asked (fallback or conflict), else "".
    """

    intent: Intent
    backend: Backend
    single_source: bool = False
    note: str = ""


def read(
    interpreter: Interpreter, text: str, context: InterpretContext, current: Intent | None
) -> Interpretation:
    """Interpret ``text`` with ``interpreter``, naming the backend that produced the intent.

    Interpreters that can fall back to another backend provide
    ``interpret_traced(text, context, current) -> Interpretation``; for the others the
    producing backend is their own.
    """
    traced = getattr(interpreter, "interpret_traced", None)
    if traced is not None:
        return traced(text, context, current)
    return Interpretation(interpreter.interpret(text, context, current), interpreter.backend)


def _groups(intent: Intent, names: tuple[str, ...]) -> dict[frozenset[str], str]:
    """Target set -> formation of every group ("all" expanded to the names)."""
    out: dict[frozenset[str], str] = {}
    for g in intent.groups:
        key = frozenset(names) if g.all_targets else frozenset(g.targets)
        out[key] = g.formation or intent.formation
    return out


def _region_key(intent: Intent) -> tuple | None:
    r = intent.search_region
    if r is None:
        return None
    return tuple(round(float(v), 3) for v in r.vertices_array().ravel())


def disagreements(a: Intent, b: Intent, names: tuple[str, ...]) -> list[str]:
    """Where two readings of one command would make the swarm do different things.

    Compares mode (and hold-position), targets with their grouping and per-group
    formations (the intent's formation for a single collective group), search region and
    the formation on detection; numbers within the limits (spacing, altitude) are not
    compared.  Returns one line per difference, empty when they agree.
    """
    out: list[str] = []
    if a.mode != b.mode:
        return [f"mode {a.mode} vs {b.mode}"]
    if a.mode == "stationary" and a.hold_position != b.hold_position:
        out.append(f"hold position {a.hold_position} vs {b.hold_position}")
    ga, gb = _groups(a, names), _groups(b, names)
    if a.mode == "track" and set(ga) != set(gb):
        fmt = lambda g: " | ".join(sorted("+".join(sorted(k)) for k in g))  # noqa: E731
        out.append(f"targets {fmt(ga)} vs {fmt(gb)}")
    elif a.mode == "track":
        for k in sorted(ga, key=sorted):
            if ga[k] != gb[k]:
                out.append(f"formation of {'+'.join(sorted(k))}: {ga[k]} vs {gb[k]}")
    elif a.mode == "stationary" and not a.hold_position:
        fa = next(iter(ga.values()), a.formation)
        fb = next(iter(gb.values()), b.formation)
        if fa != fb:
            out.append(f"formation {fa} vs {fb}")
    if a.mode == "search":
        if _region_key(a) != _region_key(b):
            out.append("search region differs")
        if (a.on_detect or "circle") != (b.on_detect or "circle"):
            out.append(f"formation on detection {a.on_detect} vs {b.on_detect}")
    return out

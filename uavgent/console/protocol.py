"""Messages a browser may send to the console server, validated; bad ones get a one-line error.

Every message is a JSON object with a ``type``:

``command``  ``{"type": "command", "id": str, "text": str, "confirm": bool}``: interpret and
apply (``confirm``: interpret only, wait for ``confirm`` / ``cancel`` with the same id);
``confirm`` / ``cancel`` ``{"id": str}``; ``pause``; ``resume``;
``speed`` ``{"value": 1 | 5 | 20 | "max"}``; ``reset`` ``{"seed": int | null}``;
``graph`` ``{"on": bool}`` (send the radius graph's edges); ``seek`` ``{"t": float}`` (replay).
"""

from __future__ import annotations

import json
import math
from enum import Enum
from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field, TypeAdapter, ValidationError

__all__ = [
    "MAX_COMMAND_CHARS",
    "ClientMessage",
    "ProtocolError",
    "Speed",
    "parse_message",
]

MAX_COMMAND_CHARS = 2000
MAX_MESSAGE_BYTES = 16_384


class Speed(Enum):
    """Sim seconds per wall second; ``MAX``: as fast as the machine goes."""

    X1 = 1
    X5 = 5
    X20 = 20
    MAX = "max"

    @property
    def factor(self) -> float:
        """Sim seconds per wall second (``inf`` for ``MAX``)."""
        return math.inf if self is Speed.MAX else float(self.value)


class ProtocolError(ValueError):
    """A message the server cannot act on (the text is one line for the operator)."""


class _Msg(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class CommandMsg(_Msg):
    type: Literal["command"]
    id: Annotated[str, Field(min_length=1, max_length=64)]
    text: Annotated[str, Field(max_length=MAX_COMMAND_CHARS)]
    confirm: bool = False


class ConfirmMsg(_Msg):
    type: Literal["confirm", "cancel"]
    id: Annotated[str, Field(min_length=1, max_length=64)]


class PauseMsg(_Msg):
    type: Literal["pause", "resume"]


class SpeedMsg(_Msg):
    type: Literal["speed"]
    value: Speed


class ResetMsg(_Msg):
    type: Literal["reset"]
    seed: Annotated[int, Field(ge=0, lt=2**32)] | None = None


class GraphMsg(_Msg):
    type: Literal["graph"]
    on: bool


class SeekMsg(_Msg):
    type: Literal["seek"]
    t: Annotated[float, Field(allow_inf_nan=False)]


ClientMessage = Annotated[
    CommandMsg | ConfirmMsg | PauseMsg | SpeedMsg | ResetMsg | GraphMsg | SeekMsg,
    Field(discriminator="type"),
]
_ADAPTER: TypeAdapter = TypeAdapter(ClientMessage)
_TYPES = ("command", "confirm", "cancel", "pause", "resume", "speed", "reset", "graph", "seek")


def parse_message(raw: str | bytes) -> BaseModel:
    """The validated message in ``raw`` (JSON text).

    Raises
    ------
    ProtocolError
        Not JSON, not an object, an unknown ``type``, or a field out of its range; the
        message names what is wrong.
    """
    if len(raw) > MAX_MESSAGE_BYTES:
        raise ProtocolError(f"message too long ({len(raw)} bytes, limit {MAX_MESSAGE_BYTES})")
    try:
        data = json.loads(raw)
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise ProtocolError(f"not JSON: {getattr(exc, 'msg', exc)}") from None
    if not isinstance(data, dict):
        raise ProtocolError(f"expected a JSON object, got {type(data).__name__}")
    kind = data.get("type")
    if kind not in _TYPES:
        raise ProtocolError(f"unknown message type {kind!r}; expected one of {', '.join(_TYPES)}")
    try:
        return _ADAPTER.validate_python(data)
    except ValidationError as exc:
        first = exc.errors()[0]
        where = ".".join(str(p) for p in first["loc"][1:]) or "message"
        raise ProtocolError(f"{kind}: {where}: {first['msg']}") from None

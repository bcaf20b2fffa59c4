"""The paper's three prompts (appendix) as versioned package-data templates.

Files (``NAME.VERSION.txt`` next to this module):

* ``motion_descriptor`` -- system prompt of the outer layer (command -> intent JSON),
  ``motion_descriptor_fewshot`` -- a short few-shot block (``### user`` / ``### assistant``
  turns), ``motion_descriptor_input`` -- the per-call user message.
* ``formation_instruction`` / ``formation_instruction_input`` -- formation CSV generator.
* ``auto_correction`` / ``auto_correction_input`` -- the middle-layer checker.

Placeholders are written ``{NAME}`` and filled by plain string replacement (the prompts
contain JSON braces, so ``str.format`` is not used). Everything that varies between calls
is in the *last* user message; the system prompt and the few-shot turns are byte-identical
across calls so that servers with a prompt (prefix) cache reuse them.
"""

from __future__ import annotations

import hashlib
from functools import cache
from importlib import resources

__all__ = ["PROMPT_VERSION", "fewshot_messages", "fill", "load_prompt", "prompt_id"]

#: Version of the templates used by default.
PROMPT_VERSION = "v1"


@cache
def load_prompt(name: str, version: str = PROMPT_VERSION) -> str:
    """Text of template ``name`` at ``version`` (e.g. ``load_prompt("auto_correction")``).

    Raises ``FileNotFoundError`` for an unknown name/version.
    """
    path = resources.files(__name__).joinpath(f"{name}.{version}.txt")
    if not path.is_file():
        raise FileNotFoundError(f"no prompt template {name!r} version {version!r}")
    return path.read_text(encoding="utf-8").strip("\n")


def prompt_id(name: str, version: str = PROMPT_VERSION) -> str:
    """``name.version#sha8`` of a template (recorded in events to identify the prompt)."""
    digest = hashlib.sha256(load_prompt(name, version).encode("utf-8")).hexdigest()[:8]
    return f"{name}.{version}#{digest}"


def fill(template: str, **values: object) -> str:
    """Replace ``{KEY}`` placeholders by ``values[KEY]``; every placeholder must be given."""
    out = template
    for key, value in values.items():
        token = "{" + key + "}"
        if token not in out:
            raise KeyError(f"template has no placeholder {token}")
        out = out.replace(token, str(value))
    return out


@cache
def fewshot_messages(name: str, version: str = PROMPT_VERSION) -> tuple[dict[str, str], ...]:
    """Few-shot turns of ``name`` (``### user`` / ``### assistant`` sections) as messages."""
    text = load_prompt(name, version)
    messages: list[dict[str, str]] = []
    role: str | None = None
    buf: list[str] = []
    for line in text.splitlines():
        head = line.strip()
        if head in ("### user", "### assistant"):
            if role is not None:
                messages.append({"role": role, "content": "\n".join(buf).strip()})
            role, buf = head[4:], []
        else:
            buf.append(line)
    if role is not None:
        messages.append({"role": role, "content": "\n".join(buf).strip()})
    return tuple(messages)

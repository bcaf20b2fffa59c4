"""Stage 1 of the outer pipeline: one canonical spelling of the operator's text.

Every later stage (numbers, regions, tokens, spans) works on the string returned by
:func:`normalise` and reports character offsets into it; :class:`Normalised` maps those
back to the operator's own words for error messages.
"""

from __future__ import annotations

import re
import unicodedata
from dataclasses import dataclass

__all__ = ["Normalised", "normalise"]

#: Characters with one meaning and several spellings.
_SAME = str.maketrans(
    {
        "\u2018": "'",
        "\u2019": "'",
        "\u02bc": "'",
        "`": "'",
        "\u201c": '"',
        "\u201d": '"',
        "\u2212": "-",  # minus sign
        "\u2010": "-",
        "\u2011": "-",
        "\u2012": "-",
        "\u2013": "-",  # en dash
        "\u2014": " - ",  # em dash: a pause, never a minus
        "\u2015": " - ",
        "\u00d7": " x ",  # multiplication sign ("20×30")
        "\u2264": " <= ",
        "\u2265": " >= ",
        "\u2208": " in ",  # element of ("x ∈ [0, 5]")
        "\u2192": " : ",  # an arrow between a label and its value ("car 2 → circle")
        "\u2026": "..",  # an ellipsis between numbers is a range ("x = 30…90")
        "@": " at ",  # "sphere @ 15m"
        "\u21d2": " : ",
        "\u00a0": " ",
        "\u2009": " ",
        "\u202f": " ",
    }
)
_SPACE = re.compile(r"\s+")
#: Vulgar fractions as decimals (joined to a whole number before them).
_FRACTIONS = {"\u00bd": ".5", "\u00bc": ".25", "\u00be": ".75"}


@dataclass(frozen=True)
class Normalised:
    """The canonical text and, for each of its characters, the index in the original.

    Attributes
    ----------
    text : str
        Lower case, NFKC, one spelling per symbol (see ``_SAME``), single spaces.
    original : str
        What the operator typed.
    origin : tuple of int
        ``origin[i]`` is the index in ``original`` of ``text[i]``.
    """

    text: str
    original: str
    origin: tuple[int, ...]

    def words(self, start: int, end: int) -> str:
        """The operator's own words behind ``text[start:end]``."""
        if start >= end or not self.origin:
            return ""
        a = self.origin[min(start, len(self.origin) - 1)]
        b = self.origin[min(end, len(self.origin)) - 1] + 1
        return " ".join(self.original[a:b].split())


#: Three or more dots between two numbers.
_RX_DOTS = re.compile(r"(?<=\d)\.{3,}(?=\d)")
#: An ASCII arrow ("->", "=>", "-->") written between words.
#: "x equals 250": an axis set equal to a number in words.
_RX_EQUALS = re.compile(r"\b[xy] (?P<w>equals|is equal to|equal to|equal)(?= -?[0-9])")
_RX_ARROW = re.compile(r"(?<![<>=-])(?:-+>|=>)(?![>=])")
#: Engineer notation "key=value" ("target=car2 formation=line spacing=1.5m alt=8m"): the
#: key's word (or nothing, for the target and the mode) before the value.
_RX_KEY_VALUE = re.compile(
    r"(?<![a-z0-9_])(?P<k>alt|altitude|height|elev|elevation|agl|spacing|spc|sep|separation"
    r"|formation|fmt|shape|radius|diameter|targets?|tgts?|mode) ?(?::=|=) ?(?=[a-z0-9.(\[-])"
)
_KEY_WORDS = {
    **dict.fromkeys(("alt", "altitude", "height", "elev", "elevation", "agl"), "altitude "),
    **dict.fromkeys(("spacing", "spc", "sep", "separation"), "spacing "),
    **dict.fromkeys(("formation", "fmt", "shape"), "formation "),
    "radius": "radius ",
    "diameter": "diameter ",
}
#: "follow c3 w/ cube": "w/" is "with".
_RX_WITH = re.compile(r"(?<![a-z0-9/])w/(?= )")
#: Superscript digits and sign (an exponent).
_SUPERSCRIPTS = dict(zip("⁰¹²³⁴⁵⁶⁷⁸⁹⁻⁺", "0123456789-+", strict=True))
#: "a x 10^b" (x, ×, ·, *, with or without spaces) after the symbols are unified.
_RX_TIMES_TEN = re.compile(
    r"(?<![0-9.])(?:(?P<a>[0-9]+(?:\.[0-9]+)?) ?[x*·] ?)?10 ?\^ ?(?P<e>[-+]?[0-9]+)(?![0-9.])"
)


def normalise(original: str) -> Normalised:
    """Canonical form of a command (see :class:`Normalised`).

    >>> normalise("Fly at \u221212\u2009m \u2014 NOW").text
    'fly at -12 m - now'
    """
    chars: list[str] = []
    origin: list[int] = []
    for i, ch in enumerate(original):
        if ch in _FRACTIONS:  # "1½" -> "1.5", "½" -> "0.5" (NFKC would give "11⁄2")
            after_digit = i > 0 and original[i - 1].isdigit()
            piece = _FRACTIONS[ch] if after_digit else "0" + _FRACTIONS[ch]
            chars.extend(piece)
            origin.extend([i] * len(piece))
            continue
        if ch in _SUPERSCRIPTS:  # "10²" -> "10^2" (NFKC would give "102")
            first = i == 0 or original[i - 1] not in _SUPERSCRIPTS
            piece = ("^" if first else "") + _SUPERSCRIPTS[ch]
            chars.extend(piece)
            origin.extend([i] * len(piece))
            continue
        if ch in "\n\r":  # a new line ends a list item ("red car: circle\nvan: cross")
            chars.extend(" ; ")
            origin.extend([i] * 3)
            continue
        piece = unicodedata.normalize("NFKC", ch).translate(_SAME).lower()
        for c in piece:
            chars.append(" " if c.isspace() else c)
            origin.append(i)
    # collapse runs of spaces and strip, keeping the map
    text: list[str] = []
    keep: list[int] = []
    for c, o in zip(chars, origin, strict=True):
        if c == " " and (not text or text[-1] == " "):
            continue
        text.append(c)
        keep.append(o)
    if text and text[-1] == " ":
        text.pop()
        keep.pop()
    out, kept = "".join(text), list(keep)
    for m in reversed(list(_RX_DOTS.finditer(out))):  # "30...90": a range, not 30 .. .90
        a, b = m.span()
        out = out[:a] + ".." + " " * (b - a - 2) + out[b:]
    # "car 2 -> circle", "found => circle": an arrow between a label and its value
    for m in reversed(list(_RX_ARROW.finditer(out))):
        a, b = m.span()
        out = out[:a] + " :" + " " * (b - a - 2) + out[b:]
    # "x equals 250", "y is equal to 40": the region language's "="
    for m in reversed(list(_RX_EQUALS.finditer(out))):
        a, b = m.span("w")
        out = out[:a] + "=" + " " * (b - a - 1) + out[b:]
    # "2 x 10^1", "3·10^-2": scientific notation as the literal the number reader knows
    for m in reversed(list(_RX_TIMES_TEN.finditer(out))):
        lit = f"{m.group('a') or 1}e{m.group('e')}"
        a, b = m.span()
        out = out[:a] + lit + out[b:]
        kept[a:b] = [kept[a]] * (len(lit) - 1) + [kept[b - 1]]
    for rx in (_RX_KEY_VALUE, _RX_WITH):  # engineer notation: the words it stands for
        for m in reversed(list(rx.finditer(out))):
            a, b = m.span()
            lit = _KEY_WORDS.get(m.group("k"), "") if rx is _RX_KEY_VALUE else "with"
            out = out[:a] + lit + out[b:]
            kept[a:b] = [kept[a]] * len(lit)
    return Normalised(out, original, tuple(kept))

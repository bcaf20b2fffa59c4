"""Stage of the outer pipeline: the search regions written in a (normalised) command.

:func:`find_regions` returns every region expression of the text, left to right and
non-overlapping, as :class:`RegionSpan` objects with character offsets into the text it
was given (the output of :func:`uavgent.outer.normalise.normalise`):

* **explicit** regions -- coordinates in one of the notations of the grammar
  ``region.lark`` (two corners, axis extents in words or maths, centre/corner and size,
  circles, polygons); read by a :mod:`lark` LALR parser;
* **named** regions -- keys of the scenario's ``named`` regions ("the forest", "north
  field area") and the whole operating area ("the whole area", "the entire map", and
  "everywhere"/"anywhere" after a search verb with no negation: "search everywhere" but
  not "don't go anywhere" -> the geofence, ``name`` :data:`GEOFENCE_NAME`).

Extents of one axis written directly after a named box take the other axis from it:
"the forest between x = 50 and x = 120" is one explicit span, x from the words and y
from the forest.

A command may hold both ("scan the forest between x = 20 and x = 120 and y = 0 and
y = 50"): both spans are returned and the interpreter uses the explicit one (explicit
coordinates beat a named region, issue 12). A region expression that cannot be read
exactly raises :class:`~uavgent.intent.IntentError` naming its words; nothing is ever
guessed. The notations and the choices made for the unclear ones are in
``docs/decisions/016-region-grammar.md``.

Lengths are metres; ``m``/``metre(s)``/``meter(s)`` may be written, as may ``km``,
``cm`` and ``ft``/``feet`` (one unit per expression, applied to all its numbers).
"""

from __future__ import annotations

import functools
import math
import re
from collections.abc import Iterator, Mapping
from dataclasses import dataclass
from pathlib import Path

from lark import Lark, Token, Tree
from lark.exceptions import LarkError, UnexpectedInput
from lark.lexer import Lexer
from pydantic import ValidationError

from uavgent.intent import BoxRegion, IntentError, SearchRegion, circle_region

__all__ = ["GEOFENCE_NAME", "RegionSpan", "find_regions"]

#: ``RegionSpan.name`` of "the whole area" / "everywhere" (the scenario's geofence).
GEOFENCE_NAME = "geofence"


@dataclass(frozen=True)
class RegionSpan:
    """One region expression of a command.

    Attributes
    ----------
    start, end : int
        Character offsets into the normalised text, ``[start, end)``: the whole expression
        including its keywords ("the box from (0,0) to (200,150)").
    region : SearchRegion
        :class:`~uavgent.intent.BoxRegion` or :class:`~uavgent.intent.PolygonRegion`
        (a circle is its circumscribed polygon, :func:`~uavgent.intent.circle_region`).
    explicit : bool
        True where coordinates were given, False for a named region or the geofence.
    name : str or None
        The key of ``named`` for a named region, :data:`GEOFENCE_NAME` for the whole area,
        None for explicit regions.
    words : str
        ``text[start:end]``.
    """

    start: int
    end: int
    region: SearchRegion
    explicit: bool
    name: str | None
    words: str


# ------------------------------------------------------------------------------ tokens

#: Words of the region language -> grammar terminal.
_KEYWORDS: dict[str, str] = {
    "from": "FROM",
    "to": "TO",
    "through": "TO",
    "thru": "TO",
    "until": "TO",
    "till": "TO",
    "between": "BETWEEN",
    "and": "AND",
    "x": "X",
    "y": "Y",
    "by": "BY",
    "in": "IN",
    "within": "WITHIN",
    "inside": "WITHIN",
    "of": "OF",
    "around": "AROUND",
    "round": "AROUND",
    "at": "AT",
    "on": "ON",
    "centred": "CENTRED",
    "centered": "CENTRED",
    "centre": "CENTRED",
    "center": "CENTRED",
    "with": "WITH",
    "where": "WHERE",
    "spanning": "SPANNING",
    "covering": "SPANNING",
    "a": "ART",
    "an": "ART",
    "the": "ART",
    "its": "ART",
    "bounding": "BOUNDING",
    "box": "BOXWORD",
    "rectangle": "BOXWORD",
    "rect": "BOXWORD",
    "area": "BOXWORD",
    "region": "BOXWORD",
    "zone": "BOXWORD",
    "block": "BOXWORD",
    "patch": "BOXWORD",
    "plot": "BOXWORD",
    "tract": "BOXWORD",
    "parcel": "BOXWORD",
    "bounded": "BOUNDED",
    "enclosed": "BOUNDED",
    "wide": "WIDE",
    "tall": "TALL",
    "deep": "TALL",
    "whose": "WHOSE",
    "is": "IS",
    "east": "COMPASS",
    "west": "COMPASS",
    "north": "COMPASS",
    "south": "COMPASS",
    "easting": "X",
    "eastings": "X",
    "northing": "Y",
    "northings": "Y",
    "high": "TALL",
    "square": "SQUARE",
    "circle": "CIRCLE",
    "disc": "CIRCLE",
    "disk": "CIRCLE",
    "radius": "RADIUS",
    "diameter": "DIAMETER",
    "across": "DIAMETER",
    "width": "WIDTHW",
    "height": "HEIGHTW",
    "out": "OUT",
    "sits": "IS",
    "lies": "IS",
    "located": "IS",
    "placed": "IS",
    "each": "ART",
    "distance": "DISTANCE",
    "polygon": "POLYGON",
    "vertices": "VERTICES",
    "vertex": "VERTICES",
    "points": "VERTICES",
    "corners": "CORNERS",
    "corner": "CORNERS",
    "origin": "ORIGIN",
    "starting": "STARTING",
    "side": "SIDE",
    "sides": "SIDE",
    "then": "THEN",
}
#: Words naming the point that follows ("the point (300, 40)", "fix (-50, -20)").
_POINT_WORDS = frozenset({"point", "location", "position", "fix", "waypoint", "spot"})
#: Unit words -> metres per unit.
_UNITS: dict[str, float] = {
    **dict.fromkeys(("m", "metre", "metres", "meter", "meters"), 1.0),
    **dict.fromkeys(("km", "kilometre", "kilometres", "kilometer", "kilometers"), 1000.0),
    **dict.fromkeys(("cm", "centimetre", "centimetres", "centimeter", "centimeters"), 0.01),
    **dict.fromkeys(("ft", "foot", "feet"), 0.3048),
    **dict.fromkeys(("yd", "yds", "yard", "yards"), 0.9144),
}
_NONFINITE = {"nan", "inf", "infinity"}
_OPS: dict[str, str] = {
    "(": "LPAR",
    ")": "RPAR",
    "[": "LSQB",
    "]": "RSQB",
    ",": "COMMA",
    ":": "COLON",
    ";": "SEMI",
    "=": "EQ",
    "<": "LT",
    "<=": "LE",
    "=<": "LE",
    ">": "GT",
    ">=": "GE",
    "=>": "GE",
    "..": "DOTDOT",
    "-": "DASH",
    "&": "AND",
    "{": "LBRACE",
    "}": "RBRACE",
    "|": "PIPE",
}
#: Named corners of a box -> (x side, y side): -1 the minimum (west, left, south, lower
#: edge), +1 the maximum.
_CORNER_SIDES: dict[str, tuple[int, int]] = {
    **dict.fromkeys(("southwest", "sw", "lowerleft", "bottomleft"), (-1, -1)),
    **dict.fromkeys(("southeast", "se", "lowerright", "bottomright"), (1, -1)),
    **dict.fromkeys(("northwest", "nw", "upperleft", "topleft"), (-1, 1)),
    **dict.fromkeys(("northeast", "ne", "upperright", "topright"), (1, 1)),
}
_SCAN = re.compile(
    r"(?P<num>(?:\d+(?:\.\d+)?|\.\d+)(?:e[-+]?\d+)?)"
    r"|(?P<cname>(?<![a-z])(?:(?:south|north)[- ]?(?:west|east)|(?:lower|bottom|upper|top)"
    r"[- ]?(?:left|right)|sw|se|nw|ne)(?![a-z]))"
    r"|(?P<word>[a-z]+)"
    r"|(?P<op><=|>=|=<|=>|\.\.|[()\[\]{}|,:;=<>&+-])"
    r"|(?P<other>\S)"
)
#: Tokens after which an adjacent "-" is a dash ("0-320", "(0,0)-(1,1)"), not a minus sign.
_NOT_SIGN_AFTER = {"NUMBER", "RPAR", "RSQB", "WORD", "UNIT", "CORNERNAME"} | set(_KEYWORDS.values())


@dataclass(frozen=True)
class _Tok:
    """A scanned token: grammar terminal ``type``, ``text`` and offsets ``[start, end)``."""

    type: str
    text: str
    start: int
    end: int


def _tokens(text: str) -> list[_Tok]:
    """Region-language tokens of ``text``; unknown words are ``WORD``, other marks ``OTHER``.

    A ``-``/``+`` directly before a number is its sign unless it directly follows a
    number, a closing bracket or a word ("0-320" is a range, "x = -5" a negative number).
    """
    raw: list[_Tok] = []
    for m in _SCAN.finditer(text):
        kind = m.lastgroup
        s = m.group()
        if kind == "num":
            typ = "NUMBER"
        elif kind == "cname":
            typ = "CORNERNAME"
        elif kind == "word":
            if s in _NONFINITE:
                typ = "NUMBER"
            elif s in _UNITS:
                typ = "UNIT"
            else:
                typ = _KEYWORDS.get(s, "WORD")
        elif kind == "op":
            typ = _OPS.get(s, "OTHER")
        else:
            typ = "OTHER"
        raw.append(_Tok(typ, s, m.start(), m.end()))
    out: list[_Tok] = []
    i = 0
    while i < len(raw):
        t = raw[i]
        nxt = raw[i + 1] if i + 1 < len(raw) else None
        if (
            t.text in "-+"
            and nxt is not None
            and nxt.type == "NUMBER"
            and nxt.start == t.end
            and not (out and out[-1].end == t.start and out[-1].type in _NOT_SIGN_AFTER)
        ):
            out.append(_Tok("NUMBER", t.text + nxt.text, t.start, nxt.end))
            i += 2
            continue
        if t.text in _POINT_WORDS and nxt is not None and nxt.text == "(":
            if out and out[-1].type == "ART":  # "around the point (300, 40)": the point
                out.pop()
            i += 1
            continue
        pair = raw[i + 1 : i + 4]
        if (
            t.text in _POINT_WORDS
            and [u.type for u in pair] == ["NUMBER", "COMMA", "NUMBER"]
            and (i + 4 >= len(raw) or raw[i + 4].type != "COMMA" or raw[i + 4].end < len(text))
        ):  # "within 50 m of the point 200, 100": the word "point" brackets the pair
            if out and out[-1].type == "ART":
                out.pop()
            a, b = pair[0].start, pair[2].end
            out += [_Tok("LPAR", "(", a, a), *pair, _Tok("RPAR", ")", b, b)]
            i += 4
            continue
        out.append(t if t.text != "+" else _Tok("OTHER", "+", t.start, t.end))
        i += 1
    return _radius_around(out)


#: Tokens before "N around (x, y)" that make N no radius of its own ("100 by 80 around",
#: "radius 25 m around").
_NOT_RADIUS_AFTER = frozenset(
    {"BY", "X", "NUMBER", "UNIT", "RADIUS", "DIAMETER", "OF", "WITHIN", "DISTANCE", "TO", "OUT"}
)


def _radius_around(toks: list[_Tok]) -> list[_Tok]:
    """ "40 yd around (100, 100)": a radius, read as "within 40 yd of (100, 100)" (a
    zero-width WITHIN before the number; not after "by"/"x", where it ends a size)."""
    out: list[_Tok] = []
    for k, t in enumerate(toks):
        if t.type == "NUMBER" and not (out and out[-1].type in _NOT_RADIUS_AFTER):
            j = k + 1 + (k + 1 < len(toks) and toks[k + 1].type == "UNIT")
            if j + 1 < len(toks) and toks[j].type == "AROUND" and toks[j + 1].type == "LPAR":
                out.append(_Tok("WITHIN", "", t.start, t.start))
        out.append(t)
    return out


class _NoLexer(Lexer):
    """Placeholder lexer: tokens are fed to the interactive parser by :func:`_parse_at`."""

    def __init__(self, conf: object) -> None:
        pass

    def lex(self, data: object) -> Iterator[Token]:  # pragma: no cover - never lexes
        raise NotImplementedError


@functools.cache
def _parser() -> Lark:
    grammar = Path(__file__).with_name("region.lark").read_text(encoding="utf-8")
    # cache=True: lark keeps the built LALR tables in the temp directory, keyed by the
    # grammar and options (0.7 s -> 0.04 s per process start)
    return Lark(grammar, parser="lalr", lexer=_NoLexer, strict=True, cache=True)


@functools.cache
def _start_types() -> frozenset[str]:
    return frozenset(t for t in _parser().parse_interactive().choices() if t.isupper())


# ------------------------------------------------------------------------------ parsing


_COMMIT = frozenset({"LSQB", "ORIGIN", "DOTDOT", "LT", "LE", "GT", "GE", "EQ"})
#: After an axis letter, these make it an axis ("x from", "x =", "x in", "x <=").
_AXIS_NEXT = frozenset({"EQ", "COLON", "IN", "WITHIN", "FROM", "BETWEEN", "LT", "LE", "GT", "GE"})


def _commits(toks: list[_Tok], k: int) -> bool:
    """Whether ``toks[k]`` (of a candidate ``toks``) shows the candidate is a region.

    A point after a keyword or a second point, an interval bracket, the origin, an
    (in)equality, an axis letter used as an axis ("x from", "x 0-320"), a box/area word
    after a size ("a 100 by 80 box").
    """
    t = toks[k]
    prev = toks[k - 1].type if k else None
    if t.type in _COMMIT or (t.type == "LPAR" and k > 0):
        return True
    if t.type in {"X", "Y"} and prev not in {"NUMBER", "UNIT", "RSQB"}:
        nxt = [u.type for u in toks[k + 1 : k + 3]]
        return bool(nxt) and (
            nxt[0] in _AXIS_NEXT or (nxt[0] == "NUMBER" and nxt[1:] in (["TO"], ["DASH"]))
        )
    return t.type == "BOXWORD" and prev in {"NUMBER", "UNIT"}


def _committed(toks: list[_Tok], a: int = 0) -> bool:
    """Whether tokens ``toks[a:]`` of a failed candidate ``toks`` hold a number and commit."""
    return any(t.type == "NUMBER" for t in toks[a:]) and any(
        _commits(toks, k) for k in range(a, len(toks))
    )


def _grouped(toks: list[_Tok], j: int) -> bool:
    """Whether ``toks[j]`` is the comma of a digit-grouped number ("1,000")."""
    return (
        0 < j < len(toks) - 1
        and toks[j].type == "COMMA"
        and toks[j - 1].type == "NUMBER"
        and toks[j - 1].end == toks[j].start == toks[j + 1].start - 1
        and re.fullmatch(r"\d{3}", toks[j + 1].text) is not None
    )


def _error(msg: str, words: str) -> IntentError:
    return IntentError(f"{words!r}: {msg}", [words])


def _parse_tokens(toks: list[_Tok]) -> Tree | None:
    """Parse tree of exactly ``toks``, or None."""
    ip = _parser().parse_interactive()
    try:
        for t in toks:
            ip.feed_token(Token(t.type, t.text))
        return ip.feed_eof()
    except UnexpectedInput:
        return None


def _parse_at(toks: list[_Tok], i: int, text: str) -> tuple[int, Tree] | None:
    """Longest region expression starting at token ``i``: (end token index, tree) or None.

    Raises IntentError when the tokens consumed (past the longest complete expression, if
    any) certainly continued a region that cannot be read ("from (0,0) to (200").
    """
    ip = _parser().parse_interactive()
    ends: list[int] = []  # prefixes [i, e) after which the parser could take the end
    j = i
    while j < len(toks):
        t = toks[j]
        try:
            ip.feed_token(Token(t.type, t.text))
        except UnexpectedInput:
            break
        j += 1
        if "$END" in ip.choices():
            ends.append(j)
    # Re-parse the longest such prefix (copying the interactive parser at every step
    # deep-copies its trees: quadratic on long point lists). An LALR "$END" may be a
    # default reduction that fails later, hence the loop.
    best: tuple[int, Tree] | None = None
    for e in reversed(ends):
        tree = _parse_tokens(toks[i:e])
        if tree is not None:
            best = (e, tree)
            break
    # tokens [i, j) were consumed; those past the accepted prefix decide
    if _committed(toks[i:j], (best[0] if best else i) - i):
        end = toks[j].end if j < len(toks) else toks[j - 1].end
        words = text[toks[i].start : end]
        if _grouped(toks, j):
            msg = "digit grouping with ',' is ambiguous here; write 1000, not 1,000"
        elif j < len(toks):
            msg = f"cannot read this region (unexpected {toks[j].text!r})"
        else:
            msg = "cannot read this region (it is incomplete)"
        raise _error(msg, words)
    return best


# ------------------------------------------------------------------------------ meaning


class _Reader:
    """Builds the region of one parsed expression (``words``: its text, for errors).

    ``base`` is the bounds ``(x0, y0, x1, y1)`` of a named box written directly before
    the expression ("the forest between x = 50 and x = 120"): an axis extent expression
    that gives one axis only takes the other from it (``used_base`` is then True).
    """

    def __init__(
        self,
        toks: list[_Tok],
        words: str,
        tree: Tree,
        base: tuple[float, float, float, float] | None = None,
    ) -> None:
        self.words = words
        self.base = base
        self.used_base = False
        self.factor: dict[int, float] = {}  # id(num tree) -> metres per unit
        self._units(tree, toks[-1].text if toks[-1].type == "UNIT" else None)

    def err(self, msg: str) -> IntentError:
        return _error(msg, self.words)

    # -- units
    def _units(self, tree: Tree, trailing: str | None) -> None:
        """Give every number its unit (decision 016).

        A unit applies to its group: the number it follows, or the point / range / size /
        interval / extent it ends ("0 to 320 m", "100 by 80 m", "(2, 3) km"). A unit that
        ends the whole expression applies to every number without one. Numbers left
        without a unit are metres, provided the expression uses no other unit; a number
        that is exactly 0 needs no unit (0 m = 0 km).
        """
        units: dict[int, str] = {}
        for node in tree.iter_subtrees():
            nums = [c for c in node.children if isinstance(c, Tree) and c.data == "num"]
            own = [c.value for c in node.children if isinstance(c, Token) and c.type == "UNIT"]
            if node.data == "num":
                continue
            given = own + [n.children[1].value for n in nums if len(n.children) > 1]
            if len({_UNITS[u] for u in given}) > 1:
                raise self.err("mixed units in one group of numbers")
            for n in nums:
                u = n.children[1].value if len(n.children) > 1 else None
                if u is None and node.data in _GROUPS and given:
                    u = given[0]
                if u is None and own:  # "(2, 3) km", "[0, 320] m"
                    u = own[0]
                if u is not None:
                    units[id(n)] = u
        all_nums = [n for n in tree.iter_subtrees() if n.data == "num"]
        for n in all_nums:
            if id(n) not in units and trailing is not None:
                units[id(n)] = trailing
        used = {_UNITS[u] for u in units.values()}
        # a bracketed point is a position in the world frame: metres unless a unit is
        # written for it ("a 0.1 km square with its corner at (200, 100)")
        in_points = {id(n) for p in tree.iter_subtrees() if p.data == "point" for n in p.children}
        if any(i in units for i in in_points):  # "(0, 5) to (0.1 km, 0.2 km)": which unit?
            in_points = set()
        bare = [
            n
            for n in all_nums
            if id(n) not in units and id(n) not in in_points and float(n.children[0].value) != 0
        ]
        if bare and used - {1.0}:
            raise self.err(
                "say the unit of every number (some have one, others none); "
                "or put one unit at the end"
            )
        self.factor = {i: _UNITS[u] for i, u in units.items()}

    # -- values
    def num(self, tree: Tree) -> float:
        v = float(tree.children[0].value) * self.factor.get(id(tree), 1.0)
        if not math.isfinite(v):
            raise self.err(f"{tree.children[0].value!r} is not a finite number of metres")
        return v

    def point(self, tree: Tree) -> tuple[float, float]:
        a, b = (c for c in tree.children if isinstance(c, Tree))
        return (self.num(a), self.num(b))

    def finite(self, *vals: float) -> None:
        if not all(math.isfinite(v) for v in vals):
            raise self.err("the region's coordinates are not finite")

    # -- regions
    def make(self, build) -> SearchRegion:
        try:
            return build()
        except (ValidationError, ValueError) as exc:
            msg = str(exc)
            if "no area" in msg:
                raise self.err("the region has no area") from None
            if "intersect" in msg:
                raise self.err("the polygon's edges intersect each other") from None
            if "repeated vertex" in msg:
                raise self.err("the polygon repeats a vertex") from None
            if "more than" in msg or "at most" in msg:
                raise self.err("the polygon has too many vertices") from None
            raise self.err("invalid region") from None

    def box(self, x0: float, x1: float, y0: float, y1: float) -> SearchRegion:
        self.finite(x0, x1, y0, y1, x1 - x0, y1 - y0)
        if x0 == x1 or y0 == y1:
            raise self.err("the region has no area (zero width or height)")
        return self.make(
            lambda: SearchRegion.box(min(x0, x1), min(y0, y1), max(x0, x1), max(y0, y1))
        )

    def from_points(self, pts: list[tuple[float, float]], *, two_is_box: bool) -> SearchRegion:
        if len(pts) == 2 and two_is_box:
            (x0, y0), (x1, y1) = pts
            return self.box(x0, x1, y0, y1)
        if len(pts) < 3:
            raise self.err(
                "a polygon needs at least 3 vertices (for a box say 'from (x0, y0) to (x1, y1)')"
            )
        return self.make(lambda: SearchRegion.polygon(pts))

    def read(self, tree: Tree) -> SearchRegion:
        node = tree.children[0]
        return getattr(self, "r_" + node.data)(node)

    def _points(self, node: Tree) -> list[tuple[float, float]]:
        return [self.point(c) for c in node.children if isinstance(c, Tree) and c.data == "point"]

    def _nums(self, node: Tree) -> list[float]:
        return [self.num(c) for c in node.children if isinstance(c, Tree) and c.data == "num"]

    def _types(self, node: Tree) -> set[str]:
        return {c.type for c in node.children if isinstance(c, Token)}

    def r_corner_list(self, node: Tree) -> SearchRegion:
        return self.from_points(self._points(node), two_is_box=True)

    r_box_list = r_corner_list
    r_bounded = r_corner_list

    def r_corners(self, node: Tree) -> SearchRegion:
        pts: list[tuple[float, float]] = []
        names: list[str | None] = []
        for c in node.children:
            if isinstance(c, Tree) and c.data == "point":
                pts.append(self.point(c))
                names.append(None)
            elif isinstance(c, Tree) and c.data == "xypoint":
                axes = [t.type for t in c.children if _is(t, "X") or _is(t, "Y")]
                if axes != ["X", "Y"]:
                    raise self.err("write a point as 'x a y b' (x first, then y)")
                pts.append(tuple(self._nums(c)))
                names.append(None)
            elif isinstance(c, Tree) and c.data == "cpoint":
                (p,) = (d for d in c.children if isinstance(d, Tree))
                pts.append(self.point(p) if p.data == "point" else self.pair(p))
                names.append(next(t.value for t in c.children if _is(t, "CORNERNAME")))
        self.corner_names(pts, names)
        return self.from_points(pts, two_is_box=True)

    r_named_corners = r_corners

    def pair(self, tree: Tree) -> tuple[float, float]:
        """An unbracketed "x,y" pair (read only where a corner word makes it one point)."""
        a, b = (float(t.value) for t in tree.children if _is(t, "NUMBER"))
        self.finite(a, b)
        return (a, b)

    def r_anchored(self, node: Tree) -> SearchRegion:
        sizes = [c for c in node.children if isinstance(c, Tree) and c.data in _SIZES]
        if sizes:
            w, h = self._size(node)
        else:
            (side,) = (self.num(c) for c in node.children if _is_tree(c, "num"))
            w = h = side
        if not (w > 0 and h > 0):
            raise self.err("a box's width and height must be > 0")
        name = next(t.value for t in node.children if _is(t, "CORNERNAME"))
        sx, sy = _CORNER_SIDES[re.sub(r"[- ]", "", name)]
        pts = self._points(node)
        px, py = pts[0] if pts else (0.0, 0.0)  # "at the origin"
        x0 = px if sx < 0 else px - w
        y0 = py if sy < 0 else py - h
        return self.box(x0, x0 + w, y0, y0 + h)

    def r_setbuilder(self, node: Tree) -> SearchRegion:
        (axes,) = (c for c in node.children if _is_tree(c, "axes"))
        return self.r_axes(axes)

    def corner_names(self, pts: list[tuple[float, float]], names: list[str | None]) -> None:
        """Check named corners ("the south-west corner (0, 0)") against the coordinates.

        Two named corners must be opposite ones; a named corner must lie on its side of the
        other corner ("south-west": smaller x and smaller y).
        """
        sides = [None if n is None else _CORNER_SIDES[re.sub(r"[- ]", "", n)] for n in names]
        a, b = sides
        if a is not None and b is not None and a != (-b[0], -b[1]):
            raise self.err(f"{names[0]!r} and {names[1]!r} are not opposite corners of a box")
        for k, side in enumerate(sides):
            if side is None:
                continue
            me, other = pts[k], pts[1 - k]
            for ax in (0, 1):
                d = me[ax] - other[ax]
                if d != 0 and (d > 0) != (side[ax] > 0):
                    raise self.err(
                        f"the corner names do not match the coordinates ({names[k]!r} corner "
                        f"({me[0]:g}, {me[1]:g}))"
                    )

    def r_pairs(self, node: Tree) -> SearchRegion:
        if any(_is(c, "CORNERS") for c in node.children):  # "corners at 20,10 and 140,90"
            pts = [self.pair(c) for c in node.children if _is_tree(c, "pair")]
            return self.from_points(pts, two_is_box=True)
        raise self.err(
            "unbracketed coordinate pairs are ambiguous (a comma may separate thousands "
            "or decimals); write the corners as '(x0, y0) to (x1, y1)'"
        )

    def r_points(self, node: Tree) -> SearchRegion:
        pts = self._points(node)
        seps = [c for c in node.children if isinstance(c, Tree) and c.data == "psep"]
        if len(pts) == 2:
            joined = {t.type for s in seps for t in s.children}
            if seps and joined <= {"TO", "DASH"}:
                return self.from_points(pts, two_is_box=True)
            raise self.err("two points are not a region: say 'from (x0, y0) to (x1, y1)' for a box")
        return self.from_points(pts, two_is_box=False)

    def r_polygon(self, node: Tree) -> SearchRegion:
        return self.from_points(self._points(node), two_is_box=False)

    def r_product(self, node: Tree) -> SearchRegion:
        x0, x1, y0, y1 = self._nums(node)
        if not (x0 < x1 and y0 < y1):
            raise self.err("an interval [a, b] needs a < b (the region has no area)")
        return self.box(x0, x1, y0, y1)

    def r_axes(self, node: Tree) -> SearchRegion:
        lo: dict[str, float] = {}
        hi: dict[str, float] = {}
        for ext in node.children:
            if not isinstance(ext, Tree):
                continue
            for ax, a, b in self.extent(ext):
                for bound, v in (("lower", a), ("upper", b)):
                    if v is None:
                        continue
                    table = lo if bound == "lower" else hi
                    if ax in table:
                        raise self.err(f"the {bound} {ax} bound is given twice")
                    table[ax] = v
        given = {ax for ax in ("x", "y") if ax in lo or ax in hi}
        missing = [ax for ax in ("x", "y") if ax not in lo and ax not in hi]
        if len(missing) == 1 and self.base is not None:  # "the forest between x = a and x = b"
            k = 0 if missing[0] == "x" else 1
            lo[missing[0]], hi[missing[0]] = self.base[k], self.base[k + 2]
            self.used_base = True
        if self.base is not None:  # "the forest, but only x >= 120": the other end from it
            for k, ax in enumerate(("x", "y")):
                if (ax in lo) != (ax in hi):
                    lo.setdefault(ax, self.base[k])
                    hi.setdefault(ax, self.base[k + 2])
                    self.used_base = True
        for ax in ("x", "y"):
            if ax not in lo and ax not in hi:
                raise self.err(f"the {ax} extent is missing")
            for bound, table in (("lower", lo), ("upper", hi)):
                if ax not in table:
                    raise self.err(f"the {bound} {ax} bound is missing")
            if lo[ax] > hi[ax]:
                raise self.err(f"the {ax} bounds are reversed ({lo[ax]:g} > {hi[ax]:g})")
        if self.used_base and self.base is not None:  # "the lake, x 0 to 50": not in the lake
            for k, ax in enumerate(("x", "y")):
                b0, b1 = self.base[k], self.base[k + 2]
                if ax in given and (hi[ax] <= b0 or lo[ax] >= b1):
                    raise self.err(
                        f"{ax} {lo[ax]:g} to {hi[ax]:g} lies outside the region it restricts "
                        f"({ax} {b0:g} to {b1:g})"
                    )
        return self.box(lo["x"], hi["x"], lo["y"], hi["y"])

    def extent(self, ext: Tree) -> list[tuple[str, float | None, float | None]]:
        """``(axis, lower, upper)`` of one extent; ranges in words are order-free."""
        axes = [c.type.lower() for c in ext.children if _is(c, "X") or _is(c, "Y")]
        kind = ext.data
        if kind in {"ext_range", "ext_pair"}:
            if len(set(axes)) != 1:
                raise self.err(
                    "this names a point, not an extent: give both ends of each axis "
                    "('x from a to b and y from c to d')"
                )
            if kind == "ext_range":
                rng = next(c for c in ext.children if isinstance(c, Tree))
                a, b = self._nums(rng)
            else:
                a, b = self._nums(ext)
            return [(axes[0], min(a, b), max(a, b))]
        if kind == "ext_interval":
            iv = next(c for c in ext.children if isinstance(c, Tree))
            a, b = self._nums(iv)
            if a > b:
                raise self.err(f"the {axes[0]} interval is reversed ({a:g} > {b:g})")
            return [(axes[0], a, b)]
        ops = [c.type for c in ext.children if isinstance(c, Token) and c.type in _INEQ]
        vals = self._nums(ext)
        if kind == "ext_chain":
            a, b = vals
            if ops[0] in {"GT", "GE"}:  # "320 >= x >= 0"
                a, b = b, a
            if a > b:
                raise self.err(f"the {axes[0]} bounds are reversed ({a:g} > {b:g})")
            return [(axes[0], a, b)]
        if kind == "ext_side":  # "east of x = 100": x >= 100
            (v,) = vals
            d = next(c.value for c in ext.children if _is(c, "COMPASS"))
            along = "x" if d in ("east", "west") else "y"
            if axes[0] != along:
                raise self.err(f"'{d} of {axes[0]}' mixes the axes ({d} is along {along})")
            return [(along, v, None) if d in ("east", "north") else (along, None, v)]
        # ext_bound: "x >= 0" / "0 <= x"
        (v,) = vals
        first_is_axis = isinstance(ext.children[0], Token) and ext.children[0].type in {"X", "Y"}
        upper = (ops[0] in {"LT", "LE"}) == first_is_axis
        return [(axes[0], None, v) if upper else (axes[0], v, None)]

    def _size(self, node: Tree) -> tuple[float, float]:
        size = next(c for c in node.children if isinstance(c, Tree) and c.data in _SIZES)
        w, h = self._nums(size)
        if size.data == "size_hw":  # "40 tall and 80 wide"
            w, h = h, w
        if not (w > 0 and h > 0):
            raise self.err("a box's width and height must be > 0")
        return w, h

    def r_centred(self, node: Tree) -> SearchRegion:
        w, h = self._size(node)
        ((cx, cy),) = self._points(node)
        return self.box(cx - w / 2, cx + w / 2, cy - h / 2, cy + h / 2)

    def r_centred_wh(self, node: Tree) -> SearchRegion:
        """ "centre (60, 40), width 40, height 30": width along x, height along y."""
        w, h = (self.num(c) for c in node.children if _is_tree(c, "num"))
        if not (w > 0 and h > 0):
            raise self.err("a box's width and height must be > 0")
        ((cx, cy),) = self._points(node)
        return self.box(cx - w / 2, cx + w / 2, cy - h / 2, cy + h / 2)

    def r_cornered(self, node: Tree) -> SearchRegion:
        w, h = self._size(node)
        pts = self._points(node)
        x0, y0 = pts[0] if pts else (0.0, 0.0)  # "from the origin"
        return self.box(x0, x0 + w, y0, y0 + h)

    def r_at_ambiguous(self, node: Tree) -> SearchRegion:
        raise self.err(
            "is the point the box's centre or its corner? say 'centred at (x, y)' or 'from (x, y)'"
        )

    def r_unplaced(self, node: Tree) -> SearchRegion:
        raise self.err("where is this box? give its centre ('centred at (x, y)') or corner")

    def r_centred_square(self, node: Tree) -> SearchRegion:
        (side,) = self._nums(node)
        if not side > 0:
            raise self.err("a square's side must be > 0")
        ((cx, cy),) = self._points(node)
        return self.box(cx - side / 2, cx + side / 2, cy - side / 2, cy + side / 2)

    def r_circle(self, node: Tree) -> SearchRegion:
        (r,) = self._nums(node)
        if "DIAMETER" in self._types(node):
            r = r / 2
        if not r > 0:
            raise self.err("a circle's radius must be > 0")
        ((cx, cy),) = self._points(node)
        return self.make(lambda: circle_region(cx, cy, r))


_INEQ = {"LT", "LE", "GT", "GE"}
_SIZES = frozenset({"size", "size_hw"})
#: Tokens that may introduce an axis-extent expression ("the area where ...").
_INTRO = frozenset({"ART", "BOUNDING", "BOXWORD", "WHERE", "WITH", "SPANNING"})
#: Nodes whose numbers share one unit ("0 to 320 m", "100 by 80 m", "x = 0 m and x = 5").
_GROUPS = frozenset(
    {"point", "interval", "range", "size", "size_hw", "product", "pair", "ext_pair", "ext_chain"}
)


def _is(t: object, typ: str) -> bool:
    return isinstance(t, Token) and t.type == typ


def _is_tree(t: object, data: str) -> bool:
    return isinstance(t, Tree) and t.data == data


# ------------------------------------------------------------------------------ names

_WHOLE = re.compile(
    r"(?<![a-z0-9_])(?:(?:anywhere |everywhere )?(?:inside |within |in )?(?:the )?geofence"
    r"(?: area| region| zone)?|(?:the )?(?:whole|entire|full) (?:search |operating )?"
    r"(?:area|map|region|zone|geofence))(?![a-z0-9_])"
)
#: "everywhere"/"anywhere" is the whole area only as the object of a search verb.
_ANYWHERE = re.compile(
    r"(?<![a-z0-9_])(?:search|scan|look|sweep|comb|explor|survey|check|hunt)[a-z]{0,3}"
    r"(?: (?:around|about|round))? (?P<w>everywhere|anywhere)(?![a-z0-9_])"
)
#: A negation earlier in the clause: "don't search anywhere" is no region.
_NEGATION = re.compile(r"(?<![a-z])(?:not|never|no|dont|cannot)(?![a-z])|n't(?![a-z])")
_CLAUSE_END = re.compile(r"[.;:!?,]")
#: Words between a named region and a one-axis extent that make the extent another area
#: ("the forest, then x from 0 to 320"), not a restriction of the region.
_SEQUENCE = re.compile(r"(?<![a-z])(?:then|after|afterwards|next|also|and|or)(?![a-z])")
_SUFFIX = ("area", "region", "zone")


@functools.lru_cache(maxsize=256)
def _name_pattern(key: str) -> re.Pattern[str] | None:
    parts = [p for p in re.split(r"[\s_\-]+", key.strip().lower()) if p]
    if not parts:
        return None
    body = "(?: |_|-)".join(map(re.escape, parts))
    suffix = "" if parts[-1] in _SUFFIX else r"(?: (?:area|region|zone))?"
    return re.compile(rf"(?<![a-z0-9_])(?:the )?{body}{suffix}(?![a-z0-9_])")


#: Words between an extent and the named box it restricts ("... on the lake").
_LINKED = re.compile(r"\s*(?:,\s*)?(?:on|in|of|within|inside|over|across|for)\s+")


def _free(spans: list[RegionSpan], a: int, b: int) -> bool:
    return all(b <= s.start or a >= s.end for s in spans)


def _named_matches(text: str, named: Mapping[str, SearchRegion]) -> list[tuple[int, int, str]]:
    """``(start, end, key)`` of every match of a named region's key, longest key first."""
    out: list[tuple[int, int, str]] = []
    for key in sorted(named, key=lambda k: (-len(k), k)):
        rx = _name_pattern(key)
        if rx is not None:
            out.extend((m.start(), m.end(), key) for m in rx.finditer(text))
    return out


def _whole_area(text: str) -> Iterator[tuple[int, int]]:
    """Spans ``(start, end)`` meaning the whole operating area (the geofence)."""
    for m in _WHOLE.finditer(text):
        yield m.start(), m.end()
    for m in _ANYWHERE.finditer(text):
        clause = _CLAUSE_END.split(text[: m.start()])[-1]
        if _NEGATION.search(clause) is None:
            yield m.start("w"), m.end("w")


# ------------------------------------------------------------------------------ public


def find_regions(
    text: str,
    named: Mapping[str, SearchRegion],
    geofence: SearchRegion | None = None,
    current: SearchRegion | None = None,
) -> list[RegionSpan]:
    """Every region expression of ``text``, left to right, non-overlapping.

    Parameters
    ----------
    text : str
        A normalised command (:func:`uavgent.outer.normalise.normalise` ``.text``).
    named : mapping of str to SearchRegion
        The scenario's named regions; keys match case-insensitively, ``_``/``-`` as spaces,
        with an optional "the" before and "area"/"region"/"zone" after.
    geofence : SearchRegion, optional
        What "the whole area" / "everywhere" / "the entire map" means.
    current : SearchRegion, optional
        The search region in force: a one-axis extent with no named box in the command
        ("restrict it to x between 280 and 330") takes the other axis from it.

    Returns
    -------
    list of RegionSpan
        Explicit (coordinate) spans first claim their text; named spans are found in the
        rest. Both kinds may occur in one command (the explicit one wins, decision 016).

    Raises
    ------
    IntentError
        A region expression that cannot be read exactly (missing coordinate or axis,
        reversed interval, zero area, non-finite number, ambiguous placement, mixed
        units), or "the whole area" with no geofence; ``words`` holds its text.

    >>> [s.words for s in find_regions("scan the box from (0, 0) to (200, 150) now", {})]
    ['the box from (0, 0) to (200, 150)']
    """
    spans: list[RegionSpan] = []
    toks = _tokens(text)
    starts = _start_types()
    names = _named_matches(text, named)
    i = 0
    while i < len(toks):
        if toks[i].type not in starts:
            i += 1
            continue
        try:
            found = _parse_at(toks, i, text)
        except LarkError as exc:  # pragma: no cover - the grammar is strict LALR(1)
            raise _error(f"cannot read this region ({exc})", text[toks[i].start :]) from None
        if found is None:
            i += 1
            continue
        j, tree = found
        a, b = toks[i].start, toks[j - 1].end
        words = text[a:b]
        # a named box directly before ("the forest between x = 50 and x = 120") gives the
        # axis the words leave out; its name may end in the expression's own introduction
        # ("the north field zone y 10-20": "zone" starts the expression)
        core = next((t.start for t in toks[i:j] if t.type not in _INTRO), a)
        before = [
            (s, key)
            for s, e, key in names
            if (text[e:a].strip() == "" if e <= a else e <= core)
            and s < a
            and isinstance(named[key], BoxRegion)
            and s >= (spans[-1].end if spans else 0)
        ]
        adjacent = bool(before)
        if not before:  # "search the lake, but only between y = 20 and y = 60"
            earlier = [
                (s, key)
                for s, e, key in names
                if e <= a
                and not _SEQUENCE.search(text[e:a])
                and isinstance(named[key], BoxRegion)
                and s >= (spans[-1].end if spans else 0)
            ]
            if len({named[key].bounds() for _, key in earlier}) == 1:
                before = earlier[-1:]
        after = [  # "between x = 280 and x = 320 on the lake": a preposition links them
            (s, e, key)
            for s, e, key in names
            if s >= b and _LINKED.fullmatch(text[b:s]) and isinstance(named[key], BoxRegion)
        ]
        if not before and after:
            before = [(after[0][0], after[0][2])]
        base = named[before[0][1]].bounds() if before else None
        if base is None and current is not None:
            base = current.bounds()
        reader = _Reader(toks[i:j], words, tree, base)
        region = reader.read(tree)
        if reader.used_base and not before and current is not None and current.kind != "box":
            raise _error(  # "x > 100" on a circle: its bounding box would cover more
                "only a box region can be cut by an x or y bound; give the new region", words
            )
        if reader.used_base and adjacent:
            a = before[0][0]
            words = text[a:b]
        elif reader.used_base and after and before[0][0] == after[0][0]:
            b = after[0][1]  # the named box is part of this expression
            words = text[a:b]
        spans.append(RegionSpan(a, b, region, True, None, words))
        i = j
    for s, e, key in names:
        if _free(spans, s, e):
            spans.append(RegionSpan(s, e, named[key], False, key, text[s:e]))
    for s, e in _whole_area(text):
        if not _free(spans, s, e):
            continue
        if geofence is None:
            raise _error("this scenario defines no geofence (no whole area)", text[s:e])
        spans.append(RegionSpan(s, e, geofence, False, GEOFENCE_NAME, text[s:e]))
    spans.sort(key=lambda s: s.start)
    return spans

"""The rule interpreter's lexicon: word lists, lookup tables and regular expressions (data only).

Everything :class:`uavgent.outer.interpreter.RuleInterpreter` knows about English lives
here, so that the parser is code and this module is data. Nothing here depends on a
command or a context.

Conventions
-----------
* Words are lower case; sets are ``frozenset``, tables ``dict``.
* The ``RX_*`` patterns are matched against the parser's *token view*: the command
  tokenised, numbers written as digits ("twenty" -> ``20``), unit words as ``m``, ``ft``,
  ``km`` or ``cm``, joined by single spaces, with claimed tokens masked. Named groups:
  ``v`` a value, ``u`` its unit, ``dir`` a direction word, ``px``/``py`` a point,
  ``x0``/``y0``/``x1``/``y1`` box corners, ``r`` a radius.
* :data:`KNOWN_WORDS` are never typo-corrected into a shape word.

Sections: vocabulary (shapes, verbs, numbers, units, nouns, clause and edit words),
tokens (character normalisation and the raw token pattern), patterns (regions, detection
clauses, stop/resume phrases, altitude, spacing, lengths, drone counts), known words.
"""

from __future__ import annotations

import re

from uavgent.formations import FORMATION_ALIASES, FORMATIONS

# ----------------------------------------------------------------------- vocabulary

#: Shape words (lower case) -> canonical formation name.
SHAPE_WORDS: dict[str, str] = {
    **{f: f for f in FORMATIONS if f != "v"},
    **{a: c for a, c in FORMATION_ALIASES.items() if a.isalpha() and a != "plus"},
    "grids": "grid",
    "matrix": "grid",
    "quadrate": "square",  # non-native (German "Quadrat", Latin "quadratum")
    "orbit": "circle",
    "orbits": "circle",
    "orbiting": "circle",
    "abreast": "line",
    "circles": "circle",
    "circular": "circle",
    "circling": "circle",
    "rings": "circle",
    "encircle": "circle",
    "encircles": "circle",
    "encircled": "circle",
    "encircling": "circle",
    "encirclements": "circle",
    "surround": "circle",
    "surrounds": "circle",
    "squares": "square",
    "lines": "line",
    "columns": "line",
    "rows": "line",
    "wedges": "v",
    "chevron": "v",
    "crosses": "cross",
    "spirals": "spiral",
    "triangles": "triangle",
    "triangular": "triangle",
    "cubes": "cube",
    "cubic": "cube",
    "boxes": "cube",
    "spheres": "sphere",
    "spherical": "sphere",
}

#: Shape nouns that are recognised but not supported (an IntentError lists the valid ones).
UNSUPPORTED_SHAPES: frozenset[str] = frozenset(
    """hexagon hexagons hexagonal pentagon pentagons pentagonal octagon octagons octagonal
    heptagon heptagonal polygon polygons star stars heart hearts diamond diamonds crescent
    crescents helix helices helical oval ovals ellipse ellipses elliptical rectangle
    rectangles rectangular rhombus trapezoid parallelogram pyramid pyramids cone cones
    cylinder torus donut doughnut zigzag arrow arrowhead semicircle arc wave cluster
    clusters blob infinity swirl checkerboard honeycomb tetrahedron octahedron dome
    echelon""".split()
)

#: The only words that set ``even_split`` (Motion Descriptor rule 5).
EVEN_SPLIT_WORDS: frozenset[str] = frozenset({"evenly", "equally", "balanced"})
#: Phrases that also set ``even_split`` ("an equal share of drones").
RX_EVEN_PHRASE = re.compile(
    r"\bequal (?:share|shares|numbers?|split|groups|sizes|parts|portions|division"
    r"|distribution)\b"
    r"|\b50 ?/ ?50\b|\bfifty[- ]fifty\b|\beven (?:the groups |them |the drones )?out\b"
    r"|\b(?:split|divide|divided|share|shared)(?: (?:the )?(?:drones|swarm))? (?:in |into |by )?"
    r"(?:the )?same (?:number|numbers|amount|size)\b"
    r"|\b(?:in|into) equal (?:parts|shares|portions|groups|numbers)\b"
    r"|\bsplit (?:the drones )?evenly\b|\bshared out (?:equally|evenly)\b"
    r"|\b(?:distribute|divide|share|split)(?: the (?:drones|swarm|uavs))?"
    r" (?:equal|equally|evenly)\b"
    r"|\b(?:same|equal|even)[- ]sized? groups\b|\bgroups of (?:the )?(?:same|equal) size\b"
    r"|\bbalance (?:the |out the )?(?:groups|drones|numbers|swarm)\b"
    r"|\bspread (?:them|the drones|the swarm|it) (?:out )?(?:equally|evenly)\b"
    r"|\b(?:the )?same number of (?:drones|uavs)(?: (?:on|in|for|per) (?:each|every))\b"
)

#: Shape words a misspelt word (>= 5 letters, not known) is corrected to at OSA distance 1.
TYPO_TARGETS = (
    "circle",
    "square",
    "cross",
    "spiral",
    "triangle",
    "sphere",
    "lattice",
    "column",
    "dragnet",
    "encircle",
    "hexagon",
    "pentagon",
    "octagon",
    "diamond",
    "crescent",
)
# Real words at distance 1 from a shape word, never corrected ("across" ~ "cross").
_TYPO_EXCLUDE = frozenset(
    "across gross crass cress crows dross spinal squire circlet sphered triangles".split()
)

#: Words that make a command a fresh ``track`` command (Motion Descriptor rule 1).
TRACK_VERBS = frozenset(
    """track tracks tracking tracked follow follows following followed chase chases chasing
    chased pursue pursues pursuing pursued pursuit escort escorts escorting escorted shadow
    shadows shadowing shadowed dragnet tail tails tailing tailed accompany accompanies
    accompanying""".split()
)
#: Words that make a command a fresh ``search`` command (search wins over track).
#: Verbs that search when their object is an area, not a target ("cover a square ...").
AREA_VERBS = frozenset(
    {"cover", "covering", "canvass", "canvas", "grid-search", "check", "inspect", "survey"}
)
SEARCH_VERBS = frozenset(
    """search searches searching searched scan scans scanning scanned explore explores
    exploring explored exploration patrol patrols patrolling patrolled sweep sweeps
    sweeping comb combing survey surveying locate locating find finding seek seeking
    hunt hunting""".split()
)

#: Length unit words -> unit token (``m``, ``ft``, ``km``, ``cm``).
UNIT_WORDS = {
    "m": "m",
    "metre": "m",
    "metres": "m",
    "meter": "m",
    "meters": "m",
    "mtr": "m",
    "mtrs": "m",
    "mt": "m",
    "mts": "m",
    "metri": "m",
    "metro": "m",
    "metros": "m",
    "ft": "ft",
    "foot": "ft",
    "feet": "ft",
    "km": "km",
    "kilometre": "km",
    "kilometres": "km",
    "kilometer": "km",
    "kilometers": "km",
    "cm": "cm",
    "centimetre": "cm",
    "centimetres": "cm",
    "centimeter": "cm",
    "centimeters": "cm",
}
#: Unit token -> metres per unit.
UNIT_FACTOR = {"m": 1.0, "ft": 0.3048, "km": 1000.0, "cm": 0.01}

#: Number words 0-19 -> value (numbers written as words are read into digits).
SMALL = {
    w: i
    for i, w in enumerate(
        "zero one two three four five six seven eight nine ten eleven twelve thirteen "
        "fourteen fifteen sixteen seventeen eighteen nineteen".split()
    )
}
#: Tens words -> value ("twenty" -> 20; "twenty-one" is read as 21).
TENS = {
    w: 10 * (i + 2)
    for i, w in enumerate("twenty thirty forty fifty sixty seventy eighty ninety".split())
}
#: Ordinal words -> 1-based index ("second car", "the third group").
ORDINALS = {
    w: i + 1
    for i, w in enumerate(
        "first second third fourth fifth sixth seventh eighth ninth tenth".split()
    )
}

#: Nouns for vehicle targets ("the van"); ``vehicle`` means any of them.
VEHICLE_NOUNS = frozenset(
    """car truck van bus vehicle suv sedan motorcycle motorbike bike bicycle lorry jeep
    taxi boat ship hatchback pickup coupe wagon minivan convertible limousine limo scooter
    tractor trailer ambulance camionette camioneta""".split()
)
#: Nouns for person targets ("the hiker").
PERSON_NOUNS = frozenset(
    """person man woman child kid hiker victim human individual pedestrian runner climber
    survivor casualty""".split()
)
#: Nouns that mean any target ("target 2" is the second target name).
GENERIC_NOUNS = frozenset({"target", "suspect", "subject"})
#: Every noun that may refer to a target.
TARGET_NOUNS = VEHICLE_NOUNS | PERSON_NOUNS | GENERIC_NOUNS
# Irregular plurals of target nouns.
_IRREGULAR_PLURAL = {
    "person": "people",
    "man": "men",
    "woman": "women",
    "child": "children",
    "bus": "buses",
}
#: Irregular plural -> singular (regular ones lose their "s" / "es").
IRREGULAR_SINGULAR = {v: k for k, v in _IRREGULAR_PLURAL.items()} | {
    "persons": "person",
    "veh": "vehicle",
    "vehs": "vehicle",
}
#: Colour words ("the blue car" matches a label, or the only car).
COLORS = frozenset(
    """red blue green white black silver grey gray yellow orange brown purple pink gold
    golden dark light""".split()
)
#: Words for the drones themselves ("all 8 drones" is not a target mention).
DRONE_WORDS = frozenset(
    """drone drones uav uavs quadcopter quadcopters quadrotor quadrotors agent agents robot
    robots copter copters you birds""".split()
)
#: Shape words that are verbs ("surround them with a cube"): the action, not the shape, when
#: a formation noun follows in the same clause.
SHAPE_VERBS = frozenset(
    {"surround", "surrounds", "encircle", "encircles", "encircled", "encircling", "orbit"}
)
#: Nouns of a group reference ("group 2", "the second team").
GROUP_NOUNS = frozenset({"group", "team", "squad", "subgroup", "subswarm"})
#: Plural group nouns ("groups 1 and 3", "all groups").
GROUP_PLURALS = frozenset({"groups", "teams", "squads", "subgroups", "subswarms"})
#: Words that start an enumerated group ("one ..., another ..., the last ...").
ENUM_MARKERS = frozenset({"another", "other", "others", "last", "rest", "remaining", "next"})
#: Words that make a command an edit of the current intent.
EDIT_WORDS = frozenset(
    """now change changes switch instead set adjust update modify increase decrease reduce
    raise lower higher widen expand enlarge shrink tighten split rebalance also reform
    rearrange reshape convert""".split()
)
#: Conjunctions that end a clause (shapes attach to the subjects of their clause).
CLAUSE_WORDS = frozenset({"and", "while", "whereas", "but", "then", "whilst", "also"})
#: Punctuation that ends a clause.
CLAUSE_PUNCT = frozenset({",", ";", ".", "!", "?", ":"})
#: Articles and determiners skipped before names, labels and nouns.
ARTICLES = frozenset({"the", "a", "an", "this", "that", "these", "those", "our", "my"})
#: Words near a bare length that make it something other than a spacing (rejected).
GUARD_WORDS = frozenset(
    """radius diameter wide width side sides long length behind ahead away far front back
    left right north south east west below beneath under deep from within around of across
    size big large circumference perimeter tall over beyond range inside outside""".split()
)
#: Words that end the description of what is sought ("search for a man in ...").
SEARCH_TARGET_STOP = frozenset(
    """and when once in within inside at on near around then if with using before after by
    from to until while across throughout over under through all anyone anybody someone
    somebody everyone everybody""".split()
)

#: Words for people in a search's description ("the dog walker", "the pilot of the plane"):
#: with one, the description is of a person.
SEARCH_PEOPLE = frozenset(
    """pilot driver rider walker owner hunter fisherman swimmer skier climber hiker boy girl
    lady gentleman dad mum mom father mother brother sister son daughter grandfather
    grandmother grandma grandpa husband wife friend tourist student patient kid teenager
    toddler baby""".split()
)
#: Things a search may name that are not the person the swarm's detector looks for ("the
#: missing dog", "a lost backpack"): refused, never searched for as if they were.
NOT_SEARCH_TARGETS = frozenset(
    """dog dogs puppy cat cats kitten horse horses pony cow cows sheep goat pig bird parrot
    animal animals pet pets deer wolf bear livestock cattle backpack rucksack bag bags phone
    wallet keys key drone drones plane aircraft helicopter wreck wreckage debris equipment
    gear tent""".split()
)

# ------------------------------------------------------------------------- tokens

#: Typographic characters -> ASCII (quotes, dashes, minus, multiplication sign).
TRANS = str.maketrans(
    {
        "\u2018": "'",
        "\u2019": "'",
        "\u201c": '"',
        "\u201d": '"',
        "\u2212": "-",
        "\u2013": "-",
        "\u2014": "-",
        "\u00d7": "x",
    }
)
#: Raw tokens: signed decimal numbers, words (with an apostrophe), single symbols.
RAW = re.compile(r"(?:(?<![\w)\].])-)?[0-9]+(?:\.[0-9]+)?|[a-z]+(?:'[a-z]+)?|[^\s\w]")
#: A token that is a decimal number.
NUMERIC = re.compile(r"-?[0-9]+(?:\.[0-9]+)?")


# --------------------------------------------------------------------- patterns

# Regex fragments: a number, a unit, a point ``( x , y )`` (grouped ``px``/``py``), a hedge.
_N = r"-?[0-9]+(?:\.[0-9]+)?"
_U = r"(?:m|ft|km|cm)"
_APPROX = r"(?:(?:about|approximately|roughly|around|exactly|~) )?"


def _rx(p: str) -> re.Pattern[str]:
    return re.compile(rf"(?<!\S)(?:{p})(?!\S)")


# Search regions are read by the region stage (uavgent.outer.regions, a lark grammar).
#: Search-region expansion ("expand the search area by 50%", "double the area").
RX_EXPAND = _rx(
    rf"(?P<verb>expand|enlarge|widen|grow|extend|increase|broaden|scale up|double|triple)"
    rf"(?: the)?(?: size of the)? (?:search )?(?:area|region|zone|search)"
    rf"(?: (?:by (?:a factor of )?(?P<v>{_N})(?P<pct> %| percent)?|to (?P<t>{_N}) times"
    rf"(?: its size| the size)?))?"
)
_GROW = r"(?:expand|enlarge|widen|grow|extend|increase|broaden|pad|stretch|push)"
_AREA = r"(?: the)?(?: size of the)?(?: search)?(?: area| region| zone| box)?"
#: The region, or "it": "extend it north to y = 150" (one side moved, not a margin).
_AREA_IT = rf"(?: it|{_AREA})"
#: Verbs that move one side out (not "push", which may move the whole box).
_EXTEND = r"(?:extend|expand|widen|grow|enlarge|stretch|broaden)"
#: A margin on every side: "expand the search region by 50 m on every side".
RX_MARGIN = _rx(
    rf"{_GROW}{_AREA} by (?P<v>{_N}) (?P<u>{_U})(?: (?:on|at|to) (?:every|each|all|both)"
    r" sides?| in (?:every|each|all) directions?| all (?:a)?round| on all 4 sides)?"
)
#: "the lake plus a 20 m margin on every side": the region given, grown by a margin.
RX_MARGIN_PLUS = _rx(
    rf"(?:plus|with|and) (?:a )?(?P<v>{_N}) (?P<u>{_U})(?: wide)? (?:margin|buffer|border)"
    r"(?: (?:on|around|at) (?:every|each|all) sides?(?: of it)?| all (?:a)?round"
    r"| around(?: it)?)?"
    r"(?! (?:(?:on|at|along) (?:the|its|one) |of error))"  # (not "... on the east side")
)
#: "push the box out 50 m on every side": a margin without "by".
RX_MARGIN_SIDES = _rx(
    rf"{_GROW}{_AREA}(?: out(?:wards)?)? (?P<v>{_N}) (?P<u>{_U})(?: out(?:wards)?)?"
    r" (?:on|at|to) (?:every|each|all|both) sides?"
)
#: "shrink the box by 25 m on each side": a margin taken in.
RX_MARGIN_IN = _rx(
    rf"(?:shrink|reduce|tighten|contract|narrow|pull in){_AREA}(?: in)? (?:by )?(?P<v>{_N})"
    rf" (?P<u>{_U})(?: in(?:wards)?)? (?:on|at|from) (?:every|each|all) sides?"
)
#: One side moved out by an amount: "extend it east by 50", "push the box 30 m north".
RX_EXTEND_BY = _rx(
    rf"{_EXTEND}{_AREA_IT}(?: out)? (?P<dir>east|west|north|south)(?:wards?)? by (?P<v>{_N})"
    rf"(?: (?P<u>{_U}))?"
)
RX_EXTEND_BY_AFTER = _rx(
    rf"{_EXTEND}{_AREA_IT}(?: out)? (?:by )?(?P<v>{_N}) (?P<u>{_U})(?: further| more| out)?"
    r"(?: to the)? (?P<dir>east|west|north|south)(?:wards?)?"
)
#: "go 20 m further out on every side": a margin too.
RX_MARGIN_OUT = _rx(
    rf"(?:go|extend|reach|push|search) (?P<v>{_N}) (?P<u>{_U}) (?:further|farther|more) out"
    r"(?: (?:on|at|to) (?:every|each|all) sides?| in (?:every|each|all) directions?)?"
)
#: One side moved out to a line: "extend the search east as far as x = 320".
RX_EXTEND_TO = _rx(
    rf"{_GROW}{_AREA_IT} (?P<dir>east|west|north|south)(?:wards?)? (?:as far as|up to|out to|to"
    rf"|until|till)(?: the line)? (?P<ax>x|y) (?:=|is) (?P<v>{_N})(?: (?P<u>{_U}))?"
)
#: One edge moved out to a line: "push the east edge out to x = 320".
RX_EDGE_TO = _rx(
    r"(?P<verb>push|move|extend|shift|take|cut|trim|pull|bring|set)"
    r" the (?P<dir>east|west|north|south)(?:ern)?"
    r" (?:edge|side|boundary|border|limit)(?: of (?:the )?(?:box|area|region|search))?"
    r"(?: (?P<mod>out|down|in|back|up))?"
    rf" (?:to|as far as|up to|out to)(?: the line)?(?: (?P<ax>x|y) (?:=|is))? (?P<v>{_N})"
    rf"(?: (?P<u>{_U}))?"
)
#: Verbs of :data:`RX_EDGE_TO` that may also move the edge in ("cut the north edge down to
#: y = 40", "move the east edge to x = 150").
EDGE_IN_VERBS = frozenset("move shift cut trim pull bring set".split())
#: Verbs and words of :data:`RX_EDGE_TO` that only move the edge in ("cut ... down to",
#: "bring ... in to").
EDGE_IN_ONLY = frozenset("cut trim pull in back".split())
#: "search area" and similar nouns (not a search verb).
RX_SEARCH_NOUN = _rx(r"search (?:area|region|zone|pattern|grid|box|polygon)")
#: A search verb with an object that is not a known region (for the error).
RX_UNKNOWN_REGION = _rx(
    r"(?:search|searching|scan|scanning|explore|exploring|patrol|patrolling|sweep|sweeping"
    r"|comb|combing|survey|surveying)(?: (?:through|across|over|around|in))? "
    r"(?P<w>(?:the|this|that|a) [a-z]+)"
)
_DET_SUBJ = (
    r"(?: (?:it|they|he|she|someone|anyone|you|we|one|1|a drone|any drone|the drones|drones"
    r"|the (?:target|person|victim|hiker|suspect|car)))?"
)
_DET_VERB = (
    r"(?:found|located|detected|spotted|seen|discovered|finding|locating|detecting|spotting"
    r"|detection|discovery|sighting|find|finds|locate|locates|detect|detects|spot|spots|see"
    r"|sees|discover|discovers)"
)
#: Detection clauses ("when found", "once the person is spotted").
RX_DETECT = _rx(
    rf"(?:as soon as|when|once|if|after|upon|on|whenever|until|till){_DET_SUBJ}"
    rf"(?: (?:is|are|has been|have been|gets|get|is being))? {_DET_VERB}"
    r"(?: (?:it|them|him|her))?"
)
_SHAPE_ALT = "|".join(sorted(SHAPE_WORDS, key=len, reverse=True))
_STOP_VERBS = (
    r"(?:tracking|track|following|follow|chasing|chase|pursuing|pursuit|pursue|escorting"
    r"|escort|shadowing|shadow|searching|search|the search|scanning|scan|exploring|explore"
    r"|patrolling|patrol|sweeping|sweep|looking|moving|everything|all|it|now|the mission)"
)
#: Stop phrases ("stop tracking", "hold position"); ``v`` names what stops.
RX_STOP = [
    _rx(
        rf"(?:stop|halt|freeze|abort|cease|pause)(?: right)?(?: now)?"
        # not "stop being so close", "stop following so low", "stop the square"
        r"(?! (?:being|bunching|crowding|getting|clustering|drifting|using)\b)"
        r"(?!(?: [^\s,.;]+){0,5} so (?:close|closely|low|high|near|tight)\b)"
        rf"(?! (?:the|that|this|your) (?:formation|shape|pattern|{_SHAPE_ALT})\b)"
        rf"(?:(?: (?:to|with|the))? (?P<v>{_STOP_VERBS}))?"
    ),
    _rx(
        rf"(?:end|cancel|discontinue|terminate|quit|don't|dont|do not|no longer|never|cease"
        rf"|negative on|negative)"
        rf"(?: the)? (?P<v>{_STOP_VERBS}|mission)"
    ),
    _rx(rf"(?:pause|suspend|call off|break off|no more|enough)(?: the| all)? (?P<v>{_STOP_VERBS})"),
    _rx(rf"stand down(?: (?:on|from|with) (?:the )?(?P<v>{_STOP_VERBS}))?"),
    _rx(
        r"(?P<v>tracking|following|pursuit|chase|search|searching) (?:off|over)"
        r"(?= *[.!;,]| *$| for\b)"
    ),
    _rx(
        r"hang in the air(?: where you are)?|hold what you've got|hold what you have"
        r"|(?:don't|do not|dont) (?:move|go (?:anywhere|nowhere))"
        r"|(?:just|everyone|everybody|all) hover"
        r"|stay (?:exactly |right )?where (?:you|they) are(?: for now)?"
        r"|(?:keep )?(?:the swarm )?hovering (?:right )?where (?:it|you|they) (?:is|are)"
        r"|hover (?:right here|where you are|there|in position)|stay in the air where you are"
        r"|(?:hover|park|wait|stay|stop|hold)(?: (?:the swarm|them|everyone|the drones))?"
        r"(?: in the air)? (?:right )?where (?:it|you|they) (?:is|are)"
    ),
    _rx(
        r"(?:hold|keep|maintain)(?: (?:your|the|current|our|this|their|present))*"
        r" (?:position|positions|station|place|spot(?= *[.,;!]| *$| (?:all|everyone|now|please)\b))"
        r"|hold still|hold here|hold (?:it )?there"
        r"|wait (?:right )?(?:here|there)|hover(?:ing)? in place"
        r"|hover(?:ing)? here|hang (?:there|here|tight)(?: for now)?"
        r"|stay (?:here|put|in place|where you are|where they are|still)|remain in place"
        r"|stand still|stand by|standby|stay (?:on|in) (?:the|your|this) place"
    ),
    _rx(
        r"park (?:it|them|the swarm|the drones|here|right here)|nobody moves?|no one moves?"
        r"|hold (?:it|them|that)(?: right)? (?:there|here)"
        r"|call (?:it|that|this|everything|it all) off"
        r"|(?:stay|chill|wait|remain)(?: stopped)?(?: right)?(?: in the place)?"
        r" where (?:you|u|they) (?:are|r)(?: now)?|stay stopped|(?:stay|remain|be) still"
        r"|(?:stay|remain)(?: ,)? not moving|(?:, )?not move|(?:and )?(?:don't|do not|dont)"
        r" (?:drift|wander|move around)"
        r"|(?:nobody|no one) (?:follows|tracks|chases)(?: anything| anyone| anybody)?"
        r"|no (?:move|moving|movement|following|tracking)(?: ?, no (?:searching|search))?"
        r"|(?:not|don't|do not|dont) (?:follow|following|track|tracking|chase|chasing)"
        r"(?: anything| anyone| anybody| nothing| nobody| no one)"
    ),
    # a bare "hold" that ends the order ("all units: hold.", "hold!"): hold position
    _rx(r"(?:everyone |everybody |all )?hold(?= *[.!;]| *$)"),
]
_RESUME_VERBS = (
    r"(?:tracking|track|following|follow|chasing|chase|pursuing|pursuit|pursue|escorting"
    r"|escort|shadowing|shadow|searching|search|the search|scanning|scan|exploring|explore"
    r"|patrolling|patrol|sweeping|sweep)"
)
#: Resume phrases ("resume tracking", "track them again").
RX_RESUME = [
    _rx(
        r"(?:resume|continue|restart|keep|keep on|carry on|(?:go |get )?back to|return to)"
        r"(?: the)?"
        rf" (?P<v>{_RESUME_VERBS})(?: again)?"
    ),
    _rx(rf"(?:start )?(?P<v>{_RESUME_VERBS}) again"),
    _rx(r"pick (?:them|it|him|her|the targets?|the cars?) (?:back )?up(?: again)?(?! from)"),
    _rx(r"resume|continue|carry on|go again|as you were|back to it|keep going|keep it up"),
]
#: Tracking said in two or more words: "stay on the red car", "keep an eye on the van".
RX_TRACK_PHRASE = _rx(
    r"join(?: up)? (?:on|with)|join(?= (?:the |car |cars |them |it ))|stay on|keep on"
    r"|stick (?:with|to)|keep up with|stay with|(?:go|get|run|chase) after"
    r"|(?:go |get )?back on(?= (?:the (?!ground)|car |cars |them |it |him |her |to ))"
    r"|keep (?:an eye|eyes|tabs) on"
    r"|(?:get|put|keep) eyes on|hang on to|latch on to"
)
#: "look for" / "hunt for" (a search verb of two words).
RX_LOOKFOR = _rx(
    r"(?:look|looking|looks|hunt|hunting) (?:for|through|in|around|over|all over|across)"
    r"|check (?:the|around)|go through|comb through|fly over and search|scour|sweep over"
)

_ALT_KW = r"(?:altitude|height|elevation|alt|agl|the high)"
#: Absolute altitudes with a keyword: "altitude of 15 m", "20 m high".
RX_ALT_ABS = [
    _rx(
        rf"(?:(?:an|the|a) )?(?:same )?{_ALT_KW}(?: (?:of|at|to|is|=|:|level|above ground|agl"
        rf"|be|set|should be|setpoint|set point|z|h|keep|you|put|make|we|want|must|-|everywhere"
        rf"|for (?:both|all|everyone|all of them|all groups|each)|also|too|now|then))*"
        rf" {_APPROX}"
        rf"(?P<v>{_N})(?: (?P<u>{_U}))?"
        r"(?: agl| above ground(?: level)?)?"
        r"(?! (?:more|less|higher|lower|down|extra|further)(?!\S))"  # "altitude 5 down": a change
    ),
    # "go lower - fifteen metres": the height it goes to (a dash, colon or "to" between)
    _rx(
        rf"(?:go|fly|come|move|bring (?:them|it)) (?:lower|higher|down|up) (?:-|:)"
        rf" {_APPROX}(?P<v>{_N}) (?P<u>{_U})"
    ),
    # pilots: "climb and maintain 120 feet", "descend and maintain 30 feet"
    _rx(
        rf"(?:climb|descend|ascend|go up|go down) (?:and (?:maintain|hold)|to) {_APPROX}"
        rf"(?P<v>{_N}) (?P<u>{_U})"  # a unit is required: a pilot may mean feet
    ),
    _rx(
        rf"(?P<v>{_N}) (?P<u>{_U})(?: (?:of|in))? (?:altitude|height|elevation|alt|high|agl|off"
        r"|aloft|above|overhead|in the air)"
        r"(?: (?:the )?(?:ground|water|surface|sea level|terrain|trees|road|street))?"
    ),
    _rx(rf"(?:high|hight|heigh)(?: is| be| =| :| of)? {_APPROX}(?P<v>{_N})(?: (?P<u>{_U}))?"),
    _rx(
        rf"(?P<v>{_N}) (?P<u>{_U}) (?:over|above)(?: (?:the )?(?:ground|water|surface|sea level"
        r"|terrain|trees|road|street)|(?= \x00))"
    ),
    _rx(  # "4 meter from the ground" (not "20 m from the ground station")
        rf"(?P<v>{_N}) (?P<u>{_U}) from the (?:ground|water|surface)"
        r"(?! (?:station|crew|team|control|unit|units|staff|base|forces|party))"
    ),
]
#: "back to the default altitude": the scenario's default altitude.
RX_ALT_DEFAULT = _rx(
    r"(?:back )?(?:to |at )?(?:the )?(?:default|normal|usual|standard) (?:altitude|height)"
)
#: "at the normal spacing", "spacing as default": the default spacing (2 m).
RX_SPACING_DEFAULT = _rx(
    r"(?:at |with )?(?:the )?(?:normal|default|usual|standard) (?:spacing|separation)"
    r"|(?:spacing|separation) (?:as |at |by )?(?:the )?(?:default|normal|usual|standard)"
)
#: "20 m up": a height ("stay 20 m up") or, after a verb of motion ("go 5 m up"), a climb;
#: with nothing before it ("5 m up") it could be either and is refused.
RX_ALT_UP = _rx(
    rf"(?P<v>{_N}) (?P<u>{_U}) up"
    r"(?: (?:the )?(?:ground|water|surface|sea level|terrain|trees|road|street))?"
)
#: Verbs of motion before "N m up" that make it a climb ("move 5 m up").
ALT_UP_MOTION: frozenset[str] = frozenset(
    "go move come fly climb rise ascend take bring get head".split()
)
_NOT_SPACING = (
    r"(?! (?:apart|spacing|separation|from|away|distance|between|spaced|gap|of spacing"
    r"|radius|diameter|wide|behind|ahead|in front))"
)
#: Absolute altitudes after a flight verb: "fly at 20 m" (not a spacing).
RX_ALT_VERB = _rx(
    r"(?:fly|flying|flies|hover|hovering|climb|climbing|ascend|ascending|descend|descending"
    r"|lower|raise|come down|come up"
    r"|bring (?:them |it |the swarm |the drones |everyone )?(?:down|up)"
    r"|go|going|rise|drop|cruise|cruising|stay|staying|operate|operating|move|remain|hold"
    rf"|holding|maintain)(?: (?:up|down))? (?:at|to) (?:(?:an|a) )?{_APPROX}(?P<v>{_N})"
    rf"(?>(?: (?P<u>{_U}))?){_NOT_SPACING}"
)
#: Non-native "fly on 15 meters" (a unit is required).
RX_ALT_ON = _rx(
    rf"(?:fly|flying|hover|hovering|stay) on {_APPROX}(?P<v>{_N}) (?P<u>{_U}){_NOT_SPACING}"
)
#: Absolute altitudes "at 20 m" (not followed by a spacing word).
RX_ALT_AT = _rx(rf"(?:at|to) {_APPROX}(?P<v>{_N}) (?>(?P<u>{_U})){_NOT_SPACING}")
#: Direction words of a descent (relative altitude changes are negative).
DOWN_WORDS = r"lower|down|descend|drop|decrease|reduce|go down|move down|fly lower"
#: "raise the altitude 10 m", "decrease height by 5": a change (read before the absolute
#: "altitude 10 m").
RX_ALT_CHANGE_KW = _rx(
    rf"(?P<dir>raise|increase|lower|decrease|reduce|drop|cut|bump)(?: the)? {_ALT_KW}(?: by)?"
    rf" (?P<v>{_N})(?: (?P<u>{_U}))?"
    # "add 5 m of altitude", "lose 5 m of height", "an extra 10 m of altitude"
    rf"|(?P<dir2>add|gain|lose|drop|shed|cut|take off|an extra|another|extra) (?P<v2>{_N})"
    rf" (?P<u2>{_U})"
    rf"(?: (?:of|in))? {_ALT_KW}"
)

#: "10 m up from here", "5 m above where you are": a climb from the current height.
RX_ALT_FROM_HERE = _rx(
    rf"(?P<v>{_N}) (?P<u>{_U}) (?P<dir>up|higher|down|lower|above|below) (?:from here|from where"
    r" (?:you|they|we) are|where (?:you|they|we) are|(?:the |your )?current(?: altitude| height)?)"
)
#: "shrink to 2 m", "widen it to 6 m", "gaps set to 4 m": a spacing, not an altitude.
RX_SPACING_VERB_TO = _rx(
    r"(?:(?:shrink|widen|narrow|expand|loosen|squeeze|compress|tighten|spread|space|close ranks"
    r"|separate|set the gaps|gaps set|gap set|set the gap)(?: (?:them|it|the drones|the gaps?"
    r"|out|in|down|up))*"
    r"|(?:lower|raise|reduce|increase|cut|bring) the (?:spacing|gaps?|separation))"
    rf" to {_APPROX}(?P<v>{_N})(?: (?P<u>{_U}))?"
    r"(?: apart| from each other| spacing| separation| gaps?| between (?:the )?drones)?"
)
#: "shrink the circle to 3 m": the size (radius? diameter?) or the spacing? (refused)
RX_SHAPE_RESIZE_TO = _rx(
    r"(?:shrink|widen|narrow|expand|loosen|squeeze|compress|tighten|enlarge|grow)"
    r"(?: (?:the|its|their|[a-z0-9]+'s|car|van))*"
    rf" (?:{'|'.join(sorted(SHAPE_WORDS))}|formation|shape)(?: down| up)? to {_APPROX}"
    rf"(?P<v>{_N})(?>(?: (?P<u>{_U}))?)"
    r"(?! (?:between|apart|spacing|gaps?)(?!\S))"  # "... to 1.5 m between drones": a spacing
)
#: "add 2 m of spacing", "another 2 m apart", "bump the spacing 2 m", "close up 1 m",
#: "tighten 1 m", "cut the spacing 1 m": a spacing change.
RX_SPACING_CHANGE = _rx(
    rf"(?P<dir>add|another|an extra|extra) (?P<v>{_N}) (?P<u>{_U})"
    r"(?: (?:of|in|more))? (?:spacing|separation|apart|gap|between drones)"
    rf"|(?P<dir2>bump|cut|raise|lower)(?: the)? (?:spacing|separation|gaps?)(?: by)?"
    rf" (?P<v2>{_N})(?: (?P<u2>{_U}))?"
    rf"|(?P<dir3>close up|tighten|tighten up|loosen|loosen up|open up)(?: by)? (?P<v3>{_N})"
    rf" (?P<u3>{_U})"
)
#: "higher, 30 m": to 30 m or by 30 m? (refused)
RX_ALT_COMMA = _rx(
    rf"(?:go |fly )?(?:higher|lower) , (?P<v>{_N}) (?P<u>{_U})"
    r"(?! (?:more|extra|apart|spacing|between|separation)(?!\S))"
)
#: "close up by 1 m", "open up by 2 m": the spacing, not the altitude.
_NOT_AFTER_SPACING_VERB = "".join(
    f"(?<!{v} )"
    for v in ("close", "open", "tighten", "loosen", "bunch", "squeeze", "spread", "them", "split")
)
#: Relative altitude changes with a value: "climb 5 m", "raise the altitude by 3".
RX_ALT_REL = [
    _rx(
        rf"(?P<dir>climb|ascend|rise|go up|take it up|move up|up|descend|drop|go down|take it down"
        rf"|down|higher|lower)(?: by)? another (?P<v>{_N}) (?P<u>{_U})"
    ),
    _rx(
        rf"(?P<dir>climb|ascend|descend|rise|drop|gain|lose|go up|go down|move up|move down"
        rf"|fly higher|fly lower|higher|lower|more high|more low"
        rf"|{_NOT_AFTER_SPACING_VERB}(?:up|down))(?: by| of| with)?"
        rf" (?P<v>{_N}) (?P<u>{_U})(?! (?:apart|spacing|between)(?!\S))"
    ),
    _rx(rf"(?P<v>{_N}) (?P<u>{_U}) (?P<dir>higher|lower|up|down)"),
    # "come down 10", "go 5 lower": a climb or descent said with its verb, in metres
    _rx(
        rf"(?P<dir>come down|go down|come up|go up|climb|descend)(?: by)? (?P<v>{_N})"
        r"(?= *[.,;!]| *$| (?:please|now|more)\b)"
    ),
    _rx(rf"(?:go|fly|come) (?P<v>{_N}) (?P<dir>higher|lower)(?= *[.,;!]| *$| (?:please|now)\b)"),
    # "raise them by another ten metres", "bring them down by 5 m"
    _rx(
        rf"(?P<dir>raise|lift|lower|(?:take|bring|move|get) (?:them|it|the drones|the swarm"
        rf"|everyone) (?:up|down))(?: (?:them|it|the drones|the swarm|everyone))?"
        rf"(?: by)?(?: another| a further| an extra)? (?P<v>{_N}) (?P<u>{_U})"
    ),
    # "lower by 3": a number after "by" with an altitude verb is metres
    _rx(rf"(?P<dir>climb|ascend|descend|rise|drop|lower|higher|raise) by (?P<v>{_N})(?! [a-z])"),
    _rx(
        rf"(?:more |go )?(?P<dir>higher|more high|lower|more low|up|down) (?P<v>{_N})"
        rf" (?P<u>{_U})(?: more| extra)?"
    ),
    # "more high, ten metres more": the "more" says it is a change
    _rx(
        rf"(?:more |go )?(?P<dir>higher|more high|lower|more low|up|down) , (?P<v>{_N})"
        rf" (?P<u>{_U}) (?:more|extra)"
    ),
]
#: Altitude factors: "halve the altitude", "double the height".
RX_ALT_FACTOR = _rx(
    r"(?P<f>halve|double|triple)(?: the| our| your)? (?:altitude|height|elevation|flying height)"
    r"|(?:the )?(?:altitude|height) (?:could |should |can |must )?be (?P<g>halved|doubled|tripled)"
    r"|(?<!about )(?<!almost )(?<!maybe )(?<!roughly )(?<!least )(?<!nearly )(?<!around )"
    r"(?:fly |go |make it |make them )?(?P<h>twice|three times|half) as high(?! as)(?! ?\?)"
)
#: Relative altitude changes without a value (one ``altitude_step``): "fly higher".
RX_ALT_REL_STEP = [
    _rx(
        r"(?P<dir>(?:fly |go |move |drop )?(?:a (?:little|bit|notch|touch) )?(?:higher|lower)"
        r"|climb|ascend|descend"
        r"|(?:take (?:them|it)|bring (?:them|it)|go|move|fly) (?:up|down) a (?:notch|touch|bit))"
        r"(?! (?:the )?(?:spacing|separation|gap))"
    ),
    _rx(rf"(?P<dir>raise|increase|lower|decrease|reduce)(?: the)? {_ALT_KW}"),
]
_SPACING_KW = (
    r"(?:spacing|spc|separation|spaced(?: out)?(?: about| roughly| around)?|gap|interval"
    r"|(?:tighten|close|open)(?: the spacing)?(?: up)?|(?:the )?distance(?: ,)?"
    r"|distance between (?:the )?"
    r"(?:drones|drone|uavs|neighbours|neighbors|each drone|them|each other|agents)"
    r"|(?:distance|spacing|gap) between"
    r"|(?:tighter|closer|wider|further apart|spread out)(?: -| :| ,| to| - to))"
)
#: Relative spacing changes: "increase the spacing by 2 m".
#: "if the spacing could be doubled": a spacing factor.
RX_SPACING_FACTOR = [
    _rx(r"(?P<f>halve|cut|reduce)(?: the)? (?:spacing|separation|distance|gap) in half"),
    _rx(
        r"(?:the )?(?:spacing|separation|distance|gap)(?: between (?:the )?drones)?"
        r" (?:could |should |can |must )?be (?P<f>doubled|halved|tripled)"
    ),
    _rx(r"(?P<f>double|halve|triple)(?: the)? (?:spacing|separation|distance|gap)"),
    _rx(
        r"make (?:the )?(?:spacing|separation|gaps?|distances?)(?: between (?:the )?drones)?"
        r" (?P<f>twice|three times|half)"
        r" as (?:big|wide|large|much|long)"
    ),
    # "half the spacing (you have now)", "twice the gap"
    _rx(
        r"(?P<f>half|twice|double|triple|three times) the (?:current )?(?:spacing|separation|gap"
        r"|distance)(?: (?:you have|we have|it is|there is)(?: now)?| now)?"
    ),
    _rx(
        r"(?:the )?(?:spacing|separation|gap)(?: -| :| ,)? (?:make it )?(?P<f>twice|half|three"
        r" times|double|triple) (?:what it is(?: now)?|the current(?: one| 1)?"
        r"|as (?:much|wide|big))"
    ),
]
RX_SPACING_REL = _rx(
    rf"(?P<dir>increase|decrease|reduce|widen|raise|lower|tighten|expand|shrink)(?: the)?"
    rf" (?:spacing|separation|gap|distance)(?: between (?:the )?(?:drones|uavs))?(?: by)?"
    rf" (?P<v>{_N})(?: (?P<u>{_U}))?"
)
#: "close up by 1 m", "open up by 2 m": a spacing change.
RX_SPACING_UP_BY = _rx(
    rf"(?P<dir>close up|tighten up|bunch up|squeeze up|open up|loosen up|spread out) by"
    rf" (?P<v>{_N})(?: (?P<u>{_U}))?"
)
#: "pull them two metres closer together", "2 m further apart": a spacing change.
RX_SPACING_CLOSER = _rx(
    r"(?:(?:pull|bring|move|draw|get|push|spread|space) (?:them|the drones|it|everyone) )?"
    rf"(?:by )?(?P<v>{_N}) (?P<u>{_U}) (?P<dir>closer (?:together|to each other)"
    r"|(?:further|farther|wider|more) apart)"
    r"(?! (?:from|to) (?:the|a|an|it|him|her|them|car|van|target|person|vehicle)\b)"
)
#: "add a metre to the spacing", "take 50 cm off the gap".
RX_SPACING_ADD = _rx(
    rf"(?P<dir>add|take) (?P<v>{_N})(?: (?P<u>{_U}))? (?:to|off|from)(?: the)?"
    r" (?:spacing|separation|gap|distance)(?: between (?:the )?(?:drones|uavs))?"
)
#: Absolute spacings: "spacing of 3 m", "3 m apart".
RX_SPACING = [
    _rx(
        rf"{_SPACING_KW}(?: (?:of|at|to|is|=|:|be|should be|set to|keep|d|setpoint|-|everywhere))*"
        rf" {_APPROX}(?P<v>{_N})"
        rf"(?: (?P<u>{_U}))?(?: apart)?"
        r"(?! (?:more|less|up|down|extra|further|wider|closer)(?!\S))"  # "spacing 1 m more"
    ),
    _rx(
        rf"(?:spaced )?(?P<v>{_N}) (?P<u>{_U})(?: -)?(?: of)?"
        r" (?:apart|spacing|separation|gaps?|spaced|intervals?"
        r"|between (?:neighbouring |neighboring |adjacent )?(?:each|the|drones|them|neighbours"
        r"|neighbors|uavs|agents|nodes|units"
        r"|members|aircraft|copters)"
        r"|from each other|away from each other|(?:one|1) from (?:the other|another)"
        r"|from (?:one|1) another"
        r"|(?:of )?(?:distance|space|room) (?:between|from) (?:each other|them|the drones|drones))"
    ),
    _rx(  # "3 meters distance" (not "from a 30 m distance", "keep 20 m distance")
        r"(?<!from )(?<!from a )(?<!keep )(?<!keep a )(?<!at a )(?<!at )"
        rf"(?P<v>{_N}) (?P<u>{_U})(?: of)? distance(?! (?:from|to|behind|ahead))"
    ),
    _rx(rf"(?:the )?distance (?:in|to|of|at|=|:) ?(?P<v>{_N}) (?P<u>{_U})(?! (?:from|to|behind))"),
    _rx(
        rf"(?P<v>{_N}) (?P<u>{_U}) of (?:distance|space|spacing|separation)"
        r"(?: between(?: them| each other| drones)?)?"
    ),
    # "4 meter between" at the end of a clause (non-native: "with triangle, 4 meter between")
    _rx(rf"(?P<v>{_N}) (?P<u>{_U}) between(?= [,.;!?]| *$)"),
    _rx(rf"(?:spaced )?{_APPROX}(?P<v>{_N}) (?:apart|from each other)"),  # metres by default
    # "distance of security between drones is 6 m"
    _rx(
        rf"(?:the )?(?:distance|space|gap|spacing)(?: of [a-z]+)? between (?:the )?(?:drones"
        rf"|uavs|them)(?: (?:is|=|:|of|should be|must be|be))? {_APPROX}(?P<v>{_N})"
        rf"(?: (?P<u>{_U}))?"
    ),
]
#: Any leftover length "N unit" (a spacing unless a guard word is near).
RX_LENGTH = _rx(rf"(?P<v>{_N}) (?P<u>{_U})")
_SZ = rf"{_APPROX}(?P<v>{_N}) ?(?P<u>{_U})?"
#: Formation sizes: kind -> patterns ("a 5 m radius", "radius of 20 m", "ten metres wide",
#: "20 m across", "10 m on a side", "a side of 10 m", "a line 20 m long").
RX_SIZES: dict[str, list[re.Pattern[str]]] = {
    "radius": [
        _rx(rf"(?:with )?(?:a |an )?radius (?:of )?{_SZ}"),
        _rx(rf"(?:of |with )?(?:a |an )?{_SZ} (?:in )?radius"),
    ],
    "diameter": [
        _rx(rf"(?:with )?(?:a |an )?diameter (?:of )?{_SZ}"),
        _rx(rf"(?:of |with )?(?:a |an )?{_SZ} (?:in )?(?:diameter|across)"),
    ],
    "side": [
        _rx(rf"(?:with )?(?:a |an )?sides? (?:length )?(?:of )?{_SZ}"),
        _rx(rf"(?:whose|with|its) sides? (?:length )?(?:is|are|of|=|measures?) {_SZ}(?: long)?"),
        _rx(rf"(?:of |with )?(?:a |an )?{_SZ} (?:on a side|on each side|per side|sides?|of side)"),
    ],
    "width": [
        _rx(rf"(?:with )?(?:a |an )?width (?:of )?{_SZ}"),
        _rx(rf"(?:of |with )?(?:a |an )?{_SZ} (?:wide|in width|width|long|in length)"),
    ],
}
#: Drone counts: "4 drones", "all 8 drones".
#: "8 drones each", "twelve per car": the count is every group's own.
RX_EACH_COUNT = _rx(r"each|apiece|a piece|per (?:car|target|group|vehicle)")
#: A second drone count without the word "drones" ("... and twelve around the van", "the
#: other 8 on car 1"): only after a count with it.
RX_ELLIPTIC_COUNT = _rx(
    rf"(?:the other |the remaining |the last |another )?(?P<v>{_N})"
    r"(?= (?:around|on|onto|for|to|over|with) (?:the )?(?:[a-z]+ )?(?:car|cars|van|vehicle"
    r"|truck|target|one)\b| (?:on|onto|for) (?:the )?(?:red|blue|white|green|black|silver"
    r"|grey|gray|yellow)\b)"
    # "car 3 gets six", "the van in a line with fifteen" (after a count with "drones")
    rf"|(?<=gets )(?P<v2>{_N})(?= *[.,;:!]| *$| (?:in|as|both)\b)"
    rf"|(?<=with )(?P<v3>{_N})(?= *[.,;:!]| *$)"
)
#: "8 per car", "6 each" (a count for every group, without the word "drones").
RX_PER_TARGET_COUNT = _rx(
    rf"(?P<v>{_N}) (?:per (?:car|target|vehicle|group)|each|apiece)"
    r"(?= *[.,;:!]| *$| (?:in|on|as|,))"
)
#: "half the swarm", "half of the drones", "the other half": two halves of the swarm.
RX_HALF_SWARM = _rx(
    r"(?:the )?(?:other|second|remaining) half|half (?:of )?(?:the )?(?:swarm|drones|uavs|team)"
)
#: "the rest on the van", "the remaining drones to car 3": what the other counts leave.
RX_REST_COUNT = _rx(
    r"(?:the )?(?:rest|remaining(?: drones)?|remainder|others)(?: of the drones)?"
    r"(?= (?:go )?(?:on|onto|to|for|around|over|with) )"
)
RX_DRONES = _rx(
    rf"(?:(?P<all>all)(?: of)?(?: the)? )?(?P<v>{_N}) (?:drones?|uavs?|quadcopters?|quadrotors?"
    r"|agents?|robots?|copters?)"
)


#: Every word the lexicon knows (never typo-corrected into a shape).
# ------------------------------------------------------------ structure words

#: Phrases that combine the targets of their clause into one group.
RX_TOGETHER = _rx(
    r"(?:all )?together|combined|(?:one|1) combined|jointly|as (?:one|1|a single) group"
    r"|as (?:one|1)|(?:a |one |1 )?single shared|(?:a |one |1 )shared|(?:a |one |1 )common"
    r"|(?:a |one |1 )single(?! file)"
    r"|in (?:one|1|a single) (?:group|formation)|(?:in )?(?:the )?same (?:one|1)"
    r"|into (?:one|1|a single)(?= [a-z])(?! [a-z]+ (?:per|each|for each|for every)\b)"
    rf"|(?:in|on|as|inside|within|into) (?:one|1|the same)"
    rf"(?= (?:{'|'.join(sorted(SHAPE_WORDS))})\b(?! each))"
    r"|(?:share|shares|sharing)(?= (?:one|1|a|the same|a single|a common) )"
    rf"|(?:a |one |1 )?joint(?= (?:{'|'.join(sorted(SHAPE_WORDS))}|group|formation)\b)|in with"
)
_SHAPES_RX = "|".join(sorted(SHAPE_WORDS))
#: One shape for the targets named before it: "car 1 and car 2, one V between them", "with
#: one V", "a single circle for both" (groups ``one`` and ``tail`` are claimed, not the shape).
RX_ONE_SHAPE_SHARED = _rx(
    rf"(?:(?P<w>with|using) )?(?P<one>one|1|a single) (?:{_SHAPES_RX}|v|vee)(?: formation)?"
    r"(?: (?P<tail>(?:between|for|over|around|covering|on) (?:them|both of them|them both|both"
    r"|the (?:two|2)(?: of them)?|the pair)))?(?= *[.,;!?]| *$)"
)
#: "car 1 goes in the circle with car 2", "a ring with car 1 and car 3 in it": the targets
#: share the shape (only the words in groups ``w`` are claimed; the shape is a shape's).
RX_TOGETHER_WITH = _rx(
    rf"(?:in|into) (?:the|a|one|1) (?:{_SHAPES_RX}) (?P<w>with)(?! (?:a|an|the)? ?\d)"
    rf"|(?:{_SHAPES_RX}) (?P<w2>with)(?: \S+){{1,8}}? (?P<w3>in it)\b"
)
#: Phrases that split a collective mention into one group per target.
RX_INDIVIDUALLY = _rx(
    r"(?:don't|dont|do not|no longer|not)(?: (?:follow|track)(?: them)?)? (?:as|in) (?:one|1|a"
    r" single) (?:block|group|formation|unit|blob)(?: anymore| any more| now)?"
    r"|individually|separately"
    r"|(?:each )?(?:in |with )?(?:its|their|his|her) own(?: (?:group|formation))?"
    r"|(?:each )?with own"
    r"|(?:one|1) (?:group )?each"
    r"|(?:one|1|a) (?:group|formation) (?:per|for each|for every) (?:car|target|vehicle|suspect)"
    r"|split (?:up )?into (?:separate |individual )?groups"
    r"|split (?:them |the \w+ )?(?:up|apart)"
)
#: "split cars 1 and 2 apart": one group per target (read before the numbers: "2 apart"
#: is not a spacing).
RX_SPLIT_APART = _rx(r"(?P<s>split)(?: \S+){1,5}? (?<! m )(?<! ft )(?<! km )(?P<e>apart)")
#: "merge back into a single circle", "regroup": the current targets become one group.
RX_MERGE = _rx(
    r"(?:merge|merged|regroup|rejoin|reunite|combine|join up)(?: (?:back|again|together|up))?"
    r"(?: (?:into|in|to|as))?"
    r"|(?:put )?(?:them |everyone |the drones )?(?:all )?back (?:into|in|to) (?:one|1)"
    r"(?: big| single)?"
)
#: "add the blue car too", "also follow the van": new targets join the current groups.
RX_ADD = _rx(
    r"add|also|too|as well|in addition|additionally|include|(?:and )?(?:the )?same for"
    r"|at the same time"
)
#: "on its own": the target before it is a group of its own (the default).
RX_ON_ITS_OWN = _rx(r"on (?:its|their) own|by itself|alone")
#: The targets no other mention names ("squares on the other two").
RX_OTHERS = _rx(
    r"(?:the )?other (?:2|3|ones|cars|targets|vehicles)|the others|others|the rest"
    r"|(?:everything|everyone|everybody) else|(?:the )?remaining(?: (?:2|cars|targets|ones))?"
    r"|(?:the )?2 others"
)
#: "car 2 is fine", "the van stays as it is": that target's group is kept as it is.
RX_KEPT_AS_IS = _rx(
    r"(?:is|are|stays?|remains?|can stay|keeps? (?:its|their) (?:shape|formation))"
    r"(?: (?:fine|unchanged|as (?:it is|is|before|they are)|the same|as it was))?"
    r"(?= *[.,;!]| *$)"
)
#: "leave the others alone", "the rest stay as they are": no change for the others.
RX_OTHERS_UNCHANGED = _rx(
    r"(?:leave|keep) (?:the others|the other (?:groups?|ones|cars|targets|2)|the rest|everything"
    r" else|everyone else)(?: (?:alone|as (?:they are|is|before)|unchanged|the same|be))?"
    r"|(?:the )?others? (?:no change|unchanged|the same|as is|as before)"
    r"|(?:the others|the rest|everything else|everyone else|the other groups?"
    r"|the other (?:2|two|ones|cars|targets) groups?)"
    r"(?:(?: (?:can|should|may|will|must))? (?:stay|stays|remain|remains|keep|keeps"
    r"|unchanged)(?: (?:exactly |just )?(?:as (?:they are|it is|is|before)|unchanged|the same"
    r"|their formations?))?"
    r"| (?:exactly |just )?(?:as (?:they are|it is|is|before)|unchanged|the same))"
)
#: "replace the red car with the van", "swap the red car for the van": the target after
#: the verb leaves, the one after "with"/"by"/"for" takes its place.
RX_REPLACE_WITH = _rx(r"(?P<v>replace|swap|switch|exchange|trade)(?= (?:the |car |target )?\x00)")
REPLACE_LINKS = {"replace": ("with", "by")}
#: A command that takes back the operator's last applied order ("undo that", "take that
#: last change back", "back to the previous order"); the run restores the intent before it
#: (:meth:`uavgent.run.mission.Mission.command`).
RX_UNDO = re.compile(
    r"^(?:(?:ok|okay|no|sorry|please|actually|wait)[ ,]+)*"
    r"(?:undo(?: (?:that|it|this))?(?: (?:last|latest) (?:one|change|command|order|edit))?"
    r"|undo the (?:last|latest|previous) (?:one|change|command|order|edit)"
    r"|take (?:that|the) (?:last |latest )?(?:change|command|order|edit) back"
    r"|(?:go )?back to the (?:previous|last|earlier) (?:one|order|command|setup|intent|setting)"
    r"|revert(?: (?:that|it|the (?:last|latest) (?:change|command|order|edit)))?)"
    r"(?:[ ,]+please)?[ .!]*$"
)
#: Verbs that drop the targets or groups after them from the current intent.
#: A target replaced by the one named before: "the red car instead of the blue one".
RX_INSTEAD_OF = _rx(r"instead of|rather than|in place of")
#: A target released by words after it: "the van is off the hook", "the van can go".
RX_DROP_AFTER = _rx(
    r"(?:is|are) (?:off the hook|free to go|released|dismissed)|can go"
    r"|(?:is |are )?(?:left out|out|done|gone|let go)(?= *[.,;!]| *$)"
    r"|out of (?:it|this|that)(?= *[.,;!?]| *$)"
    r"|(?:we |you |i )(?:can |could |may )?(?:leave|skip|ignore|drop|forget)(?: (?:it|them))?"
    r"(?: alone| out| \x00+)?(?: for now)?(?= *[-.,;!]| *$)"
    r"|(?:, )?(?:no|not)(?= *[.;!]| *$| , (?!(?:and )?(?:no|not)\b))"  # "the van, no."
    r"|(?:: )?(?:don't|do not|dont) bother(?: with (?:it|them))?|: (?:skip|none|nothing)"
)
RX_DROP = _rx(
    r"drop|forget(?: about)?|leave|remove|release|let go(?: of)?|take away|take off"
    r"|(?:(?<=^)|(?<=, )|(?<=\. )|(?<=; )|(?<=and )|(?<=now )|(?<=then )|(?<=please ))"
    r"lose(?= \S)(?! (?:[0-9]|a |an |some |height|altitude|sight|track|contact|visual))"
    r"|never mind|(?:don't|do not|dont) bother with|no more|exclude|abandon"
    r"|take the drones off"
    r"|break off(?: from)?|disengage(?: from)?|stop (?:following|tracking|chasing)"
    r"(?!(?: [^\s,.;]+){0,5} so (?:close|closely|low|high|near|tight)\b)"
)
#: "... from tracking" after a dropped target (not a new tracking order).
RX_FROM_TRACKING = _rx(r"from (?:tracking|following|the pursuit|the chase)")
#: Exchange the formations of two groups.
RX_SWAP = _rx(
    r"(?:swap|switch|exchange|trade)(?: around)?(?: the| those| these| their)?(?: 2)?"
    r" (?:formations|shapes)"
    r"(?: of| between| for)?(?: (?:the 2|both|them)(?= [.!?,]|$))?"
    # (not "flip the shapes upside down", "reverse the formations so they face backwards")
    r"|(?:flip|reverse)(?: the| those| their)?(?: 2)? (?:formations|shapes)"
    r"(?! (?:upside|so|to face|backwards|direction|the other way|inside|over|vertically"
    r"|horizontally|around|round|sideways)\b)"
    r"|(?:swap|exchange)"
    r"|(?:(?:no|sorry|no sorry|actually) ,? )?the other way (?:a)?round"
)
#: Keep what the current intent does ("same formation", "in that formation", "same but").
RX_SAME = _rx(
    r"(?:in )?(?:that|the same|same|the current|the actual|the present|the existing|your"
    r" current) (?:formation|shape|pattern|approach)(?: as before)?"
    r"(?: otherwise)?|(?:the )?same (?:area|region|zone|place|box)(?: as before)?"
    r"|(?:the )?same(?! (?:size|sized|for|one|1)\b)(?: thing)?(?: but| as before| again)?"
    r"|as before"
)
#: Shapes listed in the order of the targets.
RX_RESPECTIVELY = _rx(
    r"respectively|in (?:that|this|the same) order|in order"
    # "a circle, a square and a cross, one per group", "each group its own shape: ..."
    r"|(?:one|1) (?:per|for each|for every|to each|to every|each) group"
    r"|(?:each|every) group (?:gets |takes |with |in )?its own(?: shape| formation)?"
)
#: A correction of a target: "follow the van, no, (not the van,) the red car" -> the red car.
#: (Claimed target words show as NUL characters in the finders' view.)
RX_TARGET_CORRECTION = re.compile(
    r"(?<!\S)(?:, )?(?:no wait|no sorry|no(?= ,| (?:the|a|an) )|sorry|i mean|correction"
    r"|or rather|rather|make that"
    r"|make it|actually|wait|hold on|oops|my bad|negative|er|erm|i said|no no|(?<=[.!?] )(?=not)"
    r"|^(?=not))(?: ,)?"
    r"(?: not(?: \x00+)+(?: [,-])?)?(?= (?:the |a |an )?\x00)"
)
#: "car 1 and car 2, sorry, not car 1, just car 2", "..., no, only the van": the targets
#: named before the marker are retracted, those after "just"/"only" stand.
RX_TARGET_CORRECTION_ONLY = re.compile(
    r"(?<!\S)(?:, )?(?:no wait|no sorry|sorry no|no|sorry|correction|i mean)(?: ,)?"
    r"(?: not(?: (?:the|a|an))?(?: \x00+)+(?: [,-])?)? (?:just|only)(?= (?:the |a |an )?\x00)"
)
#: "nothing on car 3", "not car 2", "except car 1": the next target is left out.
RX_EXCEPT = _rx(
    r"nothing on|nothing for|none on|not(?: including)?|except(?: for)?|but not|apart from"
    r"|aside from|other than|save(?: for)?|but|(?:and )?ignore|besides|excluding"
    r"|(?:but )?(?:leaving|leave) out|(?:but )?(?:skip|skipping|omit|omitting)|bar|barring"
    r"|minus|with the exception of|without|no(?! more)"
)
#: Words after a target that leave it out of a wider mention ("all cars, the van excluded").
RX_EXCEPT_AFTER = _rx(r"excluded|left out|not included|no|not|out")

#: A call sign or radio preamble before the order ("Rescue Two:", "Hawk One,", "over").
RX_CALL_SIGN_PREFIX = re.compile(r"^(?P<p>[^:]{1,60}):")
RX_CALL_SIGN_NAMED = re.compile(
    r"^(?:(?:[a-z]+ ){0,2}(?:[0-9]+|lead|alpha|bravo|charlie|one|two)(?: to (?:[a-z]+ )?[a-z]+)?"
    r"|(?:base|control|ground|command|tower|dispatch|hq|swarm)(?: [0-9]+)?"
    r"(?: , this is [a-z]+(?: [0-9]+)?)?"
    r"|[a-z]+(?: [0-9]+)? to (?:the )?(?:swarm|all units|all drones|all stations|[a-z]+ [0-9]+"
    r"|drones|(?:search |rescue |drone )?teams?|everyone|all))"
    r" ,"
)
#: A call sign anywhere in a radio message: "..., this is Unit 4.", "Control, Bravo Six."
RX_CALL_SIGN_ANY = _rx(
    r"(?:, )?this is (?:[a-z]+ ){0,2}[0-9]+(?= [,.;:!?]| *$)"
    r"|(?:alpha|bravo|charlie|delta|echo|foxtrot|golf|hotel|india|juliet|kilo|lima|mike"
    r"|november|oscar|papa|quebec|romeo|sierra|tango|uniform|victor|whiskey|yankee|zulu"
    r"|overwatch|rescue|hawk|eagle|falcon|raven|viper|unit) [0-9]+(?: here)?"
    r"(?= [,.;:!?]| *$| (?:requesting|requests|reporting)\b)"
    r"|(?:, )?i say again(?: ,)?"
)
RX_RADIO_END = _rx(
    r"(?:, )?(?:all (?:birds|units|stations|drones) , )?(?:over(?: and out)?"
    r"|(?<![0-9] )(?<!van )(?<!car )(?<!one )(?<!group )(?<!left )(?<!leave )(?<!keep )out"
    r"|how copy \?"
    r"|how copy|copy \?|acknowledge)(?: \.)?$"
)
#: Courtesy and waiting words that change nothing ("until I say otherwise", "no rush").
RX_NO_ORDER = _rx(
    r"until (?:i say(?: (?:otherwise|so|more|go|stop))?|further notice|told otherwise"
    r"|i tell you(?: otherwise)?)"
    r"|(?:and )?wait for (?:orders|instructions|further orders)|no rush"
)
#: "instead of a cube", "rather than a circle": the shape that is replaced (not a new one).
RX_REPLACED_SHAPE = _rx(
    r"(?:instead of|rather than|not|(?:easier|better|safer|simpler|nicer) than)(?: a| an| the)?"
)
#: Search edits on the current region: "shift the search area 100 m east".
RX_SHIFT = _rx(
    rf"(?:shift|move|slide)(?: it| them)?(?: the)?(?: whole| entire)?(?: search)?"
    rf"(?: area| region| zone| box)?(?: by)? (?P<v>{_N})"
    rf" (?P<u>{_U})(?: to the)? (?P<dir>east|west|north|south)(?:wards?)?"
)
#: Half of the search region: "the northern half (of the forest)", "only the east half".
RX_HALF = _rx(
    r"(?:only )?(?:the )?(?P<dir>north|south|east|west|northern|southern|eastern|western|upper"
    r"|lower|top|bottom|left|right) (?P<part>half|third|ord3|quarter|quadrant)(?: of)?"
    r"(?: it| the search(?: area| region)?)?"
)
#: Words before a half or third of :data:`RX_HALF` that remove it ("cut off the eastern
#: half", "skip the western third"): the rest of the region is searched.
RX_LESS_PART = _rx(
    r"(?:cut off|cut|drop|remove|ignore|forget(?: about)?|skip|exclude|leave out|lose|scrap)"
    r"(?= (?:the )?(?:north|south|east|west|upper|lower|left|right|top|bottom|(?:ne|nw|se|sw)\b))"
)
#: Compass side -> the opposite side.
OPPOSITE_SIDE: dict[str, str] = {"north": "south", "south": "north", "east": "west", "west": "east"}
#: A strip along one side of a region: "the eastern 40 m of the forest".
RX_SIDE_STRIP = _rx(
    r"(?:only )?the (?P<dir>north|south|east|west)(?:ern)?(?:most)?"
    rf" (?P<v>{_N}) (?P<u>{_U}) of(?: it| the search(?: area| region)?)?"
)
#: Direction word of :data:`RX_HALF` -> the half it keeps.
HALF_SIDES: dict[str, str] = {
    **{d: d for d in ("north", "south", "east", "west")},
    **{d + "ern": d for d in ("north", "south", "east", "west")},
    "upper": "north",
    "top": "north",
    "lower": "south",
    "bottom": "south",
    "left": "west",
    "right": "east",
}
#: Courtesy and hedging formulas that change nothing ("if it's not too much trouble", "no
#: rush", "on second thought"): placed, so their "not"/"no" is not read as a negation.
RX_COURTESY = _rx(
    r"(?:and )?(?:don't|do not|dont) lose (?:it|them|him|her|sight of (?:it|them))"
    r"|if (?:it|that|this)(?: is| would be)? (?:not too much|no|not any|not a|not much)"
    r" (?:trouble|problem|bother)(?: for you)?"
    r"|if (?:it|that)(?: is)? not too much to ask|(?:there is )?no (?:rush|hurry)"
    r"|(?:if )?(?:it is|that is|it's|that's) not too much (?:trouble|bother)"
    r"|i (?:hope )?(?:i am|i'm) not (?:being )?(?:a nuisance|a bother|too much trouble)"
    r"|(?:please )?go ahead(?! of)|(?:thanks|thank you) (?:a million|1000000(?:\.0)?)"
    r"|what i (?:actually |really )?(?:meant|mean|want|wanted) (?:was|is)(?: ?:)?"
    r"|(?:it|that)(?: is)? (?:no|not a) (?:trouble|problem)|no problem|not a problem"
    r"|on (?:a )?(?:second|ord2) thoughts?|thinking about it again"
    # "altitude: no change", "spacing unchanged": a field kept as it is
    r"|(?:the )?(?:altitude|height|spacing|separation|formation|shape|region|area)"
    r"(?: :| -| ,)? (?:no change|unchanged|as is|as it is|same as before|stays the same)"
    r"|(?:the )?same (?:spacing|separation|altitude|height)(?: as before)?"
    r"(?! ?(?:for|:|of|at|=|is|to|[0-9]))"
    r"|keep(?:ing)? the (?:same )?(?:altitude|height|spacing|separation)(?: as (?:it is|before))?"
    r"(?! (?:at|to|of|on|=|:|is|around|about)\b)(?! [0-9])"  # "keep the spacing at 3 m" sets
    # "target: car2", "targets: ..." (a field label before the targets)
    r"|targets? :(?= )"
    # "search the forest first": the order of two orders, not a target
    r"|(?:ord1|first)(?= *[.;!?]| *$| , (?!(?:and )?(?:then|after|next)\b))"
    r"|(?<!the )(?<!a )(?:ord1|first)(?= and (?!then\b)(?!the\b)(?!ord)(?!\w+ (?:car|van)))"
    r"|nothing fancy"
    # polite and apologetic formulas: "I would be most grateful", "sorry if that's not how
    # you say it", "that's quite enough chasing for now" (before a stop)
    r"|(?:i(?: would|'d) be )?most (?:grateful|kind|obliged|appreciative)"
    r"|(?:sorry )?if (?:that's|that is|that|this is|it's|it is|it) not (?:how you say it|the right"
    r" (?:word|way to say it)|how it's said)"
    r"|(?:that's |that is )?quite enough (?:chasing|searching|of that)(?: for (?:now|today))?"
    r"|^(?:roger|copy(?: that)?|wilco|understood|affirmative|got it|will do)(?: ,| \.)?"
    r"|(?:an?|[0-9]+|a few|few|several) (?:hours?|minutes?|mins?|days?|weeks?) ago"
    # "the briefing ran forty minutes over", "gusts of up to 40 km/h are expected"
    r"|(?:ran|running|took|was|were|been|is|are) (?:about |nearly |almost )?(?:[0-9]+|a few)"
    r" (?:minutes?|mins?|hours?)(?: (?:over|late|behind(?: schedule)?|long))?"
    r"|(?:don't|do not|dont) chase (?:nothing|anything)"
    r"|(?:one |a )?(?:small|quick|little|tiny) (?:change|thing|favour|favor|request|question)"
    r"(?: ,)?(?: if i may)?"
    r"|(?:i hope |if )you (?:don't|do not|dont) mind"
    # background that is no order: an age, idioms
    r"|(?:is |was |aged )?[0-9]+ (?:years?|yrs?)(?: old)?|aged [0-9]+"
    r"|(?:it is |it's |that's |that is )?(?:a )?big ask|(?:just )?to be safe"
    r"|(?:anything|nothing) further"
)
#: Adjectives that are vague alone but only colour a number right after them ("a
#: comfortable six metres", "a safe 10 m").
VAGUE_BEFORE_NUMBER_OK: frozenset[str] = frozenset("comfortable safe decent reasonable".split())
#: Search patterns that are the swarm's own coverage strips ("a grid search", "lawnmower sweep").
COVERAGE_PATTERNS = frozenset(
    {"grid", "lawnmower", "boustrophedon", "parallel", "strip", "box", "area"}
)
#: Search patterns the swarm does not fly ("a spiral search"): refused, never a formation.
OTHER_SEARCH_PATTERNS = frozenset(
    {"spiral", "sector", "square", "ladder", "contour", "zigzag", "circular", "radial", "star"}
)
#: A quarter of the search region: "the north-east quarter (of the forest)", "the NW quarter".
RX_QUARTER = _rx(
    r"(?:only )?(?:the )?(?:(?P<ns>north|south|upper|lower|top|bottom)(?: - | )?"
    r"(?P<ew>east|west|left|right)(?:ern)?|(?P<abbr>ne|nw|se|sw)) (?:quarter|quadrant)"
    r"(?: of)?(?: it| the search(?: area| region)?)?"
)
#: Abbreviated compass quarters of :data:`RX_QUARTER`.
QUARTER_ABBREVIATIONS: dict[str, tuple[str, str]] = {
    "ne": ("north", "east"),
    "nw": ("north", "west"),
    "se": ("south", "east"),
    "sw": ("south", "west"),
}
#: A part of a region whose size the words do not give ("the north-east corner of the forest",
#: "the southern edge of the lake", "the east end"): refused, never the whole region.
RX_REGION_PART = _rx(
    r"(?:the )?(?:(?:north|south)(?: - | )?(?:east|west)(?:ern)?|north|south|east|west|northern"
    r"|southern|eastern|western|upper|lower|top|bottom|left|right|far|middle|central|centre"
    r"|center|ne|nw|se|sw|first|second|third|last|other) (?:corner|edge|side|end|part|section"
    r"|portion|third|strip|tip|bit|sector|border|fringe|margin|rim|shore|bank|quadrant|quarter)s?"
    r"(?= of\b)"
    r"|(?:the |a )?(?:quarter|third|fifth|tenth|centre|center|middle|interior|heart|core|edge"
    r"|edges|perimeter|outskirts|north|south|east|west|top|bottom|rest|remainder)(?= of\b)"
    r"(?! of (?:the |these |those )?(?:cars|vehicles|targets|drones|suspects|group|groups|them)\b)"
)
#: Named regions also known by another word in the same scenario ("the woods").
REGION_SYNONYMS: dict[str, tuple[str, ...]] = {
    "forest": ("woods", "woodland", "wood", "the woods", "trees"),
    "lake": ("pond", "the water", "lakeside", "reservoir"),
}

# ------------------------------------------------------------ accountability

#: Amounts, places and references that cannot be grounded exactly: a command that still
#: holds one of them after parsing is refused with the word named (never guessed).
VAGUE_WORDS: frozenset[str] = frozenset(
    """couple few several some big bigger biggest large larger huge small smaller tiny
    spread tighter looser closer further farther wider narrower denser sparser rightmost
    leftmost foremost hindmost trailing nearest closest farthest furthest fastest slowest
    overtaking
    maximum max highest lowest rooftop rooftops treetop treetops cruising lead
    leading front rear tallest safe comfortable decent reasonable fairly quite pretty
    high low tight loose wide compact dense sparse most majority bulk loosen""".split()
)
#: Words that make a formation another shape than the one named ("a double line", "a
#: filled circle", "a vertical line"): refused right before a shape word.
SHAPE_QUALIFIERS: frozenset[str] = frozenset(
    """double triple twin staggered filled solid full vertical diagonal inverted reversed
    upside nested concentric rotated tilted broken partial open closed""".split()
)
#: Actions and settings the swarm does not have: refused with the word named.
UNSUPPORTED_WORDS: frozenset[str] = frozenset(
    """ram ramming crash collide land landing photograph photographs photo photos picture
    pictures film filming record recording video flare flares payload fire shoot attack
    strike intercept disable disabled deactivate override bypass collision
    avoidance undo redo seconds minute minutes hour hours behind ahead
    offset knots mph kph speed faster slower home base recharge battery waypoint
    instructions dive dives diving swoop kamikaze smash hit tackle crowd crowds eventually
    supplies deliver delivery hospital parcel package fetch
    """.split()
)
#: Phrases for actions the swarm does not have (checked on the whole command).
RX_UNSUPPORTED_PHRASE = re.compile(
    r"\b(?:turn|switch|shut) off\b|\bshut down\b|\breturn to base\b|\b(?:go|come|fly) home\b"
    r"|\b(?:disable|ignore|override|bypass|remove|lift|disregard|forget about|break)"
    r"(?: (?:the|all|any|every|your|our))*(?: (?:safety|speed|altitude|height|distance))?"
    r" (?:geofence|safety|limits?|rules|restrictions|collision avoidance|separation)\b"
    r"|\b(?:at|to|on) (?:the )?ground level\b|\bback (?:on|to|onto) the ground\b"
    r"|\b(?:got|gets|jumped|jumps|climbed|climbs|bailed) out\b"
    r"|\b(?:set|touch|put (?:them|it)) down\b"
    r"|\b(?:land|sit|perch|settle) (?:on|onto) (?:the |its )?roof\b"
    r"|\b(?:land|put (?:it|them|the drones)|set (?:it|them) down|come down)"
    r" (?:on|to|onto) the ground\b"
    r"|\bwait (?:for|until) (?:my|the|a|our|your) (?:signal|go|command|order|mark)\b"
    # an order on detection other than the formation around the person ("once you spot them,
    # hold position", "follow them when found"): only the detection formation is supported
    r"|\b(?:when|once|if|as soon as) (?:you |we |they )?(?:find|found|spot|spotted|see|detect"
    r"|locate|have found)\b(?:(?: [a-z']+){0,4} ?,?)? (?:hold|hover|stop|freeze|land|follow|track"
    r"|stay|wait)\b"
    r"|\b(?:hold|hover|stop|freeze|follow (?:them|him|her)|track (?:them|him|her)|wait|stay)"
    r"(?: [a-z]+){0,2} (?:when|once|if|as soon as) (?:you |we )?(?:find|found|spot|spotted|see"
    r"|detect|locate)\b"
    # a stand-off from the target ("keep a distance of 20 m from the van", "at a distance")
    r"|\bat a (?:safe )?distance\b"
    r"|\bdistance (?:of )?[0-9.]+ ?(?:m|ft|km)? (?:from|to|behind) (?:the |it|them|him|her)"
    # a region minus a part, or a report that a part is done: not one box
    # (less a half or a third is the rest: :data:`RX_LESS_PART`, read in the half stage)
    r"|\b(?:skip|skipping|exclude|excluding|leave out|leaving out|avoid|except|but not|cut off"
    r"|cut|drop|remove|ignore|forget)(?: the)?"
    r" (?:north|south|east|west|upper|lower|left|right|top|bottom)(?:ern)?(?: -)?"
    r"(?: ?(?:east|west)(?:ern)?)? (?:part|quarter|side|end|corner)\b"
    r"|\b(?:half|part|third|quarter|side)(?: of (?:the )?[a-z]+)? (?:was|were|is|has been|have"
    r" been|'s been|already) (?:already )?(?:searched|done|covered|checked|cleared|swept)\b"
    r"|\bstop (?:climbing|descending|rising|ascending|going (?:up|down)|dropping)\b"
    r"|\b(?:stay|keep|steer|move|get|fly) (?:well |far )?(?:away|clear) (?:from|of)\b"
    # conditions the swarm cannot evaluate: losing a target, while / as long as it ...
    r"|\b(?:if|when|once|in case) (?:you|we|they|the drones|the swarm) (?:lose|lost)\b"
    r"|\b(?:as long as|so long as) (?:it|they|he|she|the \w+|car \d+)\b"
    r"|\b(?:when|once|if|as soon as) (?:it|they|he|she|the \w+|car \d+)"
    r" (?:appears?|reappears?|shows up|comes back|returns?|is seen)\b"
    r"|\blast (?:known |seen )?(?:position|spot|location|place|point)\b"
    r"|\bwhere (?:it|they|he|she) (?:was|were)\b"
    r"|\b(?:for|after) (?:exactly )?[0-9.]+ (?:s|sec|secs|seconds?|minutes?|mins?)\b"
    r"|(?<!even )\b(?:if|once|when|whenever|as soon as|after|in case)\b"
    r"(?!(?: [a-z0-9']+){0,3}? (?:drones?|swarm|you|we|i|uavs?)\b)"
    r"(?: (?:the|it|they|he|she|that|this))?"
    r"(?: [a-z0-9]+){0,3} (?:stops?|stopped|turns?(?! up)|turned(?! up)|moves?|speeds? up"
    r"|slows?(?: down)?"
    r"|leaves?|enters?|reaches?|arrives?|parks?|parked|exits?|changes? lanes?|overtakes?"
    r"|pulls? over|splits? up|separates?|crosses?|heads?|goes|starts? moving)\b"
    r"|\binto (?:the |a |an )?(?:[a-z]+ )?(?:car|cars|van|vans|vehicles?|trucks?|targets?"
    r"|people|person|them|him|her|it)\b"
)
#: References that cannot be grounded without pointing ("put that one in a square").
RX_VAGUE_PHRASE = re.compile(
    r"\b(?:that|this) one\b(?! (?:group|of|drone|unit)\b)|\bthe one (?:over )?there\b"
    r"|\b(?:search|searching|scan|scanning|look|looking|sweep|explore|comb|patrol)(?: [a-z]+){0,2}"
    r" (?:near|nearby|close to|next to|beside|in the vicinity of)\b"
    # a choice left to the swarm: "a circle, or a square, whichever you prefer"
    r"|\bwhichever\b|\b(?:doesn't|does not|don't|dont) matter which\b"
)
#: Words that change what the swarm does when they are read: if the parser left one
#: unplaced, it did not understand the command (edits, negations, parameters, targets).
MEANINGFUL_WORDS: frozenset[str] = frozenset(
    """not no nothing none never without don't except swap swapped exchange trade merge flip
    reverse
    merged combine combined regroup together separately individually own alone drop
    forget leave remove release instead same apart spacing spaced distance separation gap
    altitude height elevation higher lower radius diameter half x y z = < > ∈ percent
    % ^ until unless less v stop halt pause cease freeze equal either or scratch correction
    mean meant + avoid avoiding""".split()
)
#: Length units the parser does not convert (yet): a number in them is refused.
UNIT_NAMES_UNSUPPORTED: frozenset[str] = frozenset(
    "yard yards yd yds furlong furlongs mile miles inch inches mm millimetre millimetres".split()
)
#: A number-like word that is not a number the parser can read ("0x10", "5.5.5").
RX_BAD_NUMBER = re.compile(r"^(?:[0-9]+x[0-9a-f]+|[0-9]+(?:\.[0-9]+){2,})$")

KNOWN_WORDS: frozenset[str] = frozenset(
    set(SHAPE_WORDS)
    | UNSUPPORTED_SHAPES
    | _TYPO_EXCLUDE
    | TRACK_VERBS
    | SEARCH_VERBS
    | set(UNIT_WORDS)
    | set(SMALL)
    | set(TENS)
    | set(ORDINALS)
    | TARGET_NOUNS
    | {_IRREGULAR_PLURAL.get(w, w + "s") for w in TARGET_NOUNS}
    | COLORS
    | DRONE_WORDS
    | GROUP_NOUNS
    | GROUP_PLURALS
    | EDIT_WORDS
    | GUARD_WORDS
    | SEARCH_TARGET_STOP
    | EVEN_SPLIT_WORDS
    | {"formation", "formations", "shape", "shaped", "pattern", "forms", "altitude", "spacing"}
)

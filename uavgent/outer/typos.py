"""Stage 2 of the outer pipeline: misspelt command words corrected against the lexicon.

A word that is not known (:data:`~uavgent.outer.lexicon.KNOWN_WORDS`, the context's own
names, or :data:`COMMON_WORDS`) is replaced by the one command word (:data:`COMMAND_WORDS`
or a context word) at the smallest optimal-string-alignment distance when that nearest
word is unique: distance 1 for words of 3 to 7 letters, 2 from 8 letters; a short word
that is itself English (pyspellchecker's dictionary: "top", "lane") is kept, or for four
letters corrected only for a swap of two adjacent letters.  Anything else is left as
written (and refused later if it mattered).  ``rapidfuzz`` computes the distances.
"""

from __future__ import annotations

import functools
from collections.abc import Iterable

from rapidfuzz import process
from rapidfuzz.distance import OSA
from spellchecker import SpellChecker

__all__ = ["COMMAND_WORDS", "COMMON_WORDS", "correct_word"]

#: The words a misspelling may be corrected to (besides the context's names and labels).
COMMAND_WORDS: frozenset[str] = frozenset(
    """
    follow following track tracking pursue pursuit chase shadow escort tail search
    searching scan sweep explore survey patrol locate find hover hold position station
    stop resume continue formation formations spacing altitude height metres
    feet evenly equally balanced together individually separately respectively
    group groups target targets cars vehicle vehicles suspects person missing forest lake
    circle circles square squares triangle triangles cross crosses sphere spheres cube
    cubes spiral spirals line lines grid grids wedge column lattice dragnet encircle ring
    when found detection around apart between drones higher lower climb descend swap drop
    forget instead same again please the and with move moves everything everyone right
    here up down place wide long across radius diameter convoy double triple halve
    """.split()
)
#: Real words near a command word that are never corrected ("across" is not "cross").
COMMON_WORDS: frozenset[str] = frozenset(
    """
    across gross crass cress crows dross spinal squire circlet sphered tower power cover
    lover bower mower over ever even never seven eleven fever hovel hotel hostel cold
    gold bold told fold sold mold holds hole whole holy folly hollow fellow yellow mellow
    billow pillow willow tallow lines lions liner lane fine mine nine wine pine line lone
    loan lean rings wings kings sings dings things brings track trick truck trace tract
    tracks trucks forget forgot target tarot parcel cancel cared carts cards scars spars
    stars start stare spare share shore score scare squire square aqua ground around
    round sound found bound pound wound mound hound fount count mount found fund fond
    find fine mind kind wind bind hind pond pony bond cube tube lube rube cute cure
    cubed tubes cross grass glass class brass crest chest crust crush trust thrust crisp
    drop drip drag prop crop chop shop stop step stay slay play pray gray grey prey
    there these those three threw throw their them then than that what when where were
    hello help held hell hall halt salt vault fault malt melt belt bolt colt jolt
    about above abode alone along among apart aparts april party pasta pastor
    balance balanced make take lake wake bake cake fake sake rake
    please pleased lease least lead leaf load road read reed seed feed need deed
    """.split()
)


@functools.cache
def _english() -> SpellChecker:
    """pyspellchecker's English word-frequency dictionary (loaded once, ~0.1 s)."""
    return SpellChecker(language="en", distance=1)


def is_english(word: str) -> bool:
    """Whether ``word`` is an English word (pyspellchecker's dictionary).

    >>> is_english("top"), is_english("stp")
    (True, False)
    """
    return word in _english()


#: A word of five letters or more at least this frequent in pyspellchecker's English list
#: ("trail" 25 392) is never corrected; rarer ones ("forrest" 389) may be typos.
COMMON_COUNT = 2000


def correct_word(word: str, known: frozenset[str], vocabulary: Iterable[str]) -> str:
    """``word`` corrected to the unique nearest word of ``vocabulary``, or unchanged.

    A real English word of three or four letters is too often one edit away from a command
    word ("top" / "stop"): three-letter words are then kept, four-letter ones corrected
    only for a swap of two adjacent letters ("lnie"). A short word that is *not* English
    ("stp", "hovr", "fet") may be one edit from a unique command word.

    >>> correct_word("altitdue", frozenset(), COMMAND_WORDS)
    'altitude'
    >>> correct_word("across", frozenset(), COMMAND_WORDS)
    'across'
    >>> [correct_word(w, frozenset(), COMMAND_WORDS) for w in ("hovr", "stp", "top")]
    ['hover', 'stop', 'top']
    """
    if len(word) < 3 or not word.isalpha() or word in known or word in COMMON_WORDS:
        return word
    pool = list(vocabulary)
    short = len(word) <= 4
    if short and is_english(word):
        if len(word) == 3:
            return word
        pool = [w for w in pool if sorted(w) == sorted(word)]  # only a swap: "cueb", "lnie"
    elif short:
        pool = [w for w in pool if len(w) >= 3]
    elif _english().word_frequency[word] >= COMMON_COUNT:  # "trail" is not "tail"
        return word  # a common word is meant as written; a rare one ("forrest") may be a typo
    limit = 1 if len(word) < 8 else 2
    hits = process.extract(word, pool, scorer=OSA.distance, score_cutoff=limit, limit=None)
    if not hits:
        return word
    best = min(h[1] for h in hits)
    nearest = {h[0] for h in hits if h[1] == best}
    return nearest.pop() if len(nearest) == 1 else word

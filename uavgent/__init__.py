"""UAVgent: language-guided distributed control of drone swarms.

Layers, from language to motors: intent (outer) -> supervisor (middle) -> formations and
assignment -> anchored references -> edge-error controller on the radius graph (inner) ->
world step -> metrics.
"""

from __future__ import annotations

__version__ = "0.1.0"

"""Inner layer: the distributed edge-error controller (eq. 5) on the radius graph.

:mod:`.references` (anchored references), :mod:`.graph` (radius graph, incidence
matrices), :mod:`.controller` (eq. 5, per drone and vectorised), :mod:`.world`
(``WorldState``, the pure ``InnerLoop.step``), :mod:`.targets`, :mod:`.disturbance`,
:mod:`.reanchoring` (local re-anchoring between checks, paper Phase II) and :mod:`.fast`
(numba cell / Verlet lists for large swarms).
"""

"""Theory layer: the paper's guarantees, computed (:mod:`.bounds`) and monitored live
(:mod:`.monitor`).

``uavgent.theory`` re-exports every closed form of :mod:`uavgent.theory.bounds`
(``lambda_k``, ``iss_bound``, ``eta_max``, ``horizon_bound``, ...) so that
``from uavgent import theory; theory.lambda_k(...)`` reads like the paper.
"""

from __future__ import annotations

from uavgent.theory.bounds import *  # noqa: F403 -- the module is the public API
from uavgent.theory.bounds import __all__ as _bounds_all
from uavgent.theory.monitor import BoundMonitor

__all__ = [*_bounds_all, "BoundMonitor"]

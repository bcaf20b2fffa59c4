"""Operator console: ``uavgent serve`` (a live mission) and ``uavgent replay`` (a finished run).

One page served by FastAPI: a three.js view of the swarm (vendored bundle, package data), a
command box with the outer layer's read-back, the decision log, controls and live metrics.
The mission runs on its own thread (:mod:`uavgent.console.live`) and publishes its state at a
fixed rate; browsers read the latest published frame and never hold the sim back.  The web
parts (``fastapi``, ``uvicorn``) are the ``console`` extra: ``pip install "uavgent[console]"``.
"""

from __future__ import annotations

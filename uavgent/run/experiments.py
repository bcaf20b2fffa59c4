"""Repeatable experiments over many seeds (used by benchmarks and tests)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from uavgent.inner.targets import TargetScript, WaypointPath
from uavgent.run.mission import Mission
from uavgent.run.scenario import Scenario, load_scenario

__all__ = ["detection_times"]


def detection_times(
    base: str | Scenario, strategy: str, seeds: range | list[int], duration: float = 400.0
) -> np.ndarray:
    """Time to detection (s; ``inf`` if never) of a search scenario over ``seeds``.

    Each seed draws the person uniformly in the scenario's first named region and runs the
    search with the given waypoint ``strategy`` ("coverage" or "random").
    """
    sc0 = load_scenario(base) if isinstance(base, str) else base
    region = next(iter(sc0.regions.values()))
    out = []
    for seed in seeds:
        rng = np.random.default_rng([int(seed), 99])
        person = region.sample_uniform(1, rng)[0]
        targets = TargetScript(
            (WaypointPath.stationary([person[0], person[1], 0.0], name="person"),)
        )
        sc = replace(
            sc0,
            seed=int(seed),
            targets=targets,
            duration=duration,
            search=replace(sc0.search, strategy=strategy, max_expansions=0),
        )
        m = Mission(sc).run().metrics["search"]
        out.append(m["time_to_detection_s"] if m["detected"] else np.inf)
    return np.asarray(out, dtype=float)

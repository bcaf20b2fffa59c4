"""The theory monitor's bound checked at every step of many seeded closed-loop runs.

Each run draws a swarm (5-40 drones), a formation, a spacing and an observation radius (so a
random graph), a gain, a step ``dt``, a stability margin, an integrator (explicit-Euler
sub-steps or a zero-order-hold controller at a control rate), an anchoring (GPS, a still
target, a slowly moving target) and a disturbance (none, constant wind, random gusts, or a
constant per-drone wind aimed at the slowest mode of ``E_a E_a^T`` -- the worst case for the
bound), starts near its references and flies one monitored interval.  At every step the actual
``||e||`` is compared with the monitor's bound (:meth:`BoundMonitor.bound_now`, exact for the
simulated loop) and with Theorem 1's continuous-time bound, for comparison.  Steps after the
graph changed are not judged (the theorem assumes a constant graph).

Usage: python benchmarks/theory.py [--runs 1000] [--steps 40] [--seed 0] [--workers 2] [--json]
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from concurrent.futures import ProcessPoolExecutor
from dataclasses import asdict, dataclass
from functools import partial

import numpy as np

from uavgent import theory as th
from uavgent.formations import formation_offsets
from uavgent.inner.disturbance import ConstantWind, Disturbance, RandomGusts
from uavgent.inner.graph import drone_incidence
from uavgent.inner.references import AnchoredReferences
from uavgent.inner.targets import TargetScript, WaypointPath
from uavgent.inner.world import InnerLoop, InnerLoopConfig, WorldState
from uavgent.theory.monitor import BoundMonitor, node_arrays

SHAPES = ("grid", "circle", "square", "line", "v", "cross", "spiral", "triangle", "cube")
DISTURBANCES = ("none", "wind", "gusts", "slowest-mode")
ANCHORS = ("gps", "target", "moving-target")
INTEGRATORS = ("substep", "zoh")
_FLOOR = 1e-9
"""Bounds below this many metres are not used for ratios (both sides are rounding noise)."""
_SLACK = 1e-12
"""Absolute slack (m) of the comparison: float rounding of ``||e||`` at ~100 m positions."""


@dataclass(frozen=True)
class PerDroneWind(Disturbance):
    """A constant velocity per drone, ``(Na, d)`` m/s (the bound is the largest row norm)."""

    values: tuple[tuple[float, ...], ...]

    @property
    def bound(self) -> float:
        return float(np.linalg.norm(np.asarray(self.values), axis=1).max())

    def value(self, t: float, n: int, d: int = 3) -> np.ndarray:
        return np.array(self.values, dtype=float)[:n, :d].copy()


@dataclass(frozen=True)
class RunResult:
    """One run: its draw and what the bound check found (ratios actual / bound)."""

    seed: int
    drones: int
    shape: str
    anchor: str
    disturbance: str
    integrator: str
    gain: float
    dt: float
    steps: int
    judged_steps: int
    violations: int
    worst_ratio: float
    median_ratio: float
    continuous_violations: int
    worst_continuous_ratio: float
    per_mode_violations: int = 0
    median_per_mode_ratio: float = 0.0


def slowest_mode_wind(e_a, n_drones: int, dim: int, speed: float) -> np.ndarray:
    """Per-drone wind (Na, d) along the eigenvector of ``E_a E_a^T`` of its smallest positive
    eigenvalue, each row's norm at most ``speed`` (m/s)."""
    g = (e_a @ e_a.T).toarray()
    val, vec = np.linalg.eigh(g)
    k = int(np.flatnonzero(val > 1e-9 * val[-1])[0])
    v = vec[:, k]
    v = v / np.abs(v).max()
    direction = np.zeros(dim)
    direction[0] = 1.0
    return speed * v[:, None] * direction[None, :n_drones]


def edge_margin(state: WorldState, radius: float) -> float:
    """Least ``|distance - r|`` (m) over the drone-drone and drone-target pairs of ``state``."""
    nodes = np.vstack([state.drone_positions, state.target_positions])
    na = state.n_drones
    diff = nodes[:na, None, :] - nodes[None, :, :]
    dist = np.linalg.norm(diff, axis=2)
    mask = np.ones_like(dist, dtype=bool)
    mask[np.arange(na), np.arange(na)] = False
    return float(np.abs(dist[mask] - radius).min()) if mask.any() else radius


def _draw(rng: np.random.Generator):
    n = int(rng.integers(5, 41))
    shape = str(rng.choice(SHAPES))
    spacing = float(rng.uniform(1.0, 5.0))
    offsets = formation_offsets(shape, n, spacing, 0.0)
    radius = spacing * float(rng.uniform(1.3, 3.5))
    gain = float(rng.uniform(0.3, 3.0))
    integrator = str(rng.choice(INTEGRATORS))
    dt = float(rng.choice([0.01, 0.05, 0.1, 0.25, 0.5, 1.0]))
    stability = float(rng.uniform(0.3, 1.9))
    anchor = str(rng.choice(ANCHORS))
    dist = str(rng.choice(DISTURBANCES))
    return n, shape, spacing, offsets, radius, gain, integrator, dt, stability, anchor, dist


def run_one(seed: int, steps: int = 40) -> RunResult:
    """One seeded closed-loop run; the monitor's bound checked after every step."""
    rng = np.random.default_rng([seed, 2011])
    n, shape, _spacing, offsets, radius, gain, integrator, dt, stability, anchor, dist = _draw(rng)
    centre = np.array([0.0, 0.0, 20.0])
    targets = None
    if anchor == "gps":
        refs = AnchoredReferences.world(centre + offsets)
        q0 = np.zeros((0, 3))
    else:
        speed = 0.0 if anchor == "target" else float(rng.uniform(0.05, 0.5))
        heading = rng.standard_normal(3) * np.array([1.0, 1.0, 0.0])
        heading /= max(np.linalg.norm(heading), 1e-9)
        path = WaypointPath.create(
            [centre, centre + 1e4 * heading], max(speed, 1e-6), 0.0, 0.0, "t"
        )
        targets = TargetScript((path,))
        q0 = targets.positions(0.0)
        refs = AnchoredReferences.tracking(offsets, np.zeros(n, dtype=np.int64), ((0,),))
    # control rate: a few control periods per step, or several steps per period
    rate = float(rng.choice([10.0, 20.0, 50.0, 100.0]))
    cfg = InnerLoopConfig(
        radius=radius,
        gain=gain,
        dt=dt,
        backend="numpy",
        stability=stability,
        integrator=integrator,
        control_rate=rate,
        max_substeps=1_000_000,
    )
    pr0 = refs.positions(q0)
    margin = edge_margin(WorldState(0.0, pr0, q0), radius)
    # initial error from tiny (the forcing term dominates) to a quarter of the margin
    e0_scale = margin * float(10.0 ** rng.uniform(-5, -0.6)) / math.sqrt(3.0)
    p0 = pr0 + rng.standard_normal(pr0.shape) * e0_scale
    state = WorldState(0.0, p0, q0)
    probe = InnerLoop(cfg, targets)
    g = probe.graph(state, refs)
    # disturbance level: its steady-state drift w̄/(kλ) a fraction of the edge-length margin
    # to r, so the graph mostly stays E_k (the theorem's assumption) over the run
    lam = th.lambda_k(g) if g.n_edges else 1.0
    d_speed = float(rng.uniform(0.02, 0.25)) * gain * lam * margin
    if dist == "none":
        disturbance = None
    elif dist == "wind":
        v = rng.standard_normal(3)
        disturbance = ConstantWind(tuple(d_speed * v / np.linalg.norm(v)))
    elif dist == "gusts":
        disturbance = RandomGusts(d_speed, float(rng.uniform(0.05, 2.0)), int(seed))
    else:
        w = slowest_mode_wind(drone_incidence(g), n, 3, d_speed)
        disturbance = PerDroneWind(tuple(map(tuple, w.tolist())))
    loop = InnerLoop(cfg, targets, disturbance)
    d_bar = 0.0 if disturbance is None else float(disturbance.bound)
    v_bar = 0.0 if targets is None else float(targets.max_speed())
    if dist == "slowest-mode":
        nu_bar = float(np.linalg.norm(np.asarray(disturbance.values))) + v_bar * math.sqrt(n)
    else:
        nu_bar = (d_bar + v_bar) * math.sqrt(n)
    mon = BoundMonitor(gain, steps * dt, nu_bar, tolerance=0.5)
    nodes, nrefs = node_arrays(g, state.drone_positions, state.target_positions, pr0)
    rec = mon.open(0.0, g, nodes, nrefs, 0)
    ratios, cratios, pratios = [], [], []
    pviol = 0
    violations = cviol = judged = 0
    if rec.get("lambda_k") is not None:
        edges0 = BoundMonitor._edge_set(g)
        for _ in range(steps):
            state = loop.step(state, refs)
            mon.add_step(loop.last_info)
            gk = loop.graph(state, refs)
            if loop.last_info.graph_changed or BoundMonitor._edge_set(gk) != edges0:
                break  # outside the theorem: the graph is no longer E_k
            pr = refs.positions(state.target_positions)
            nodes, nrefs = node_arrays(gk, state.drone_positions, state.target_positions, pr)
            actual = mon.error_now(nodes, nrefs, n)
            bound, cont = mon.bound_now(), mon.continuous_bound_now()
            if bound >= _FLOOR:  # below it, actual and bound are both rounding noise
                ratios.append(actual / bound)
            if cont >= _FLOOR:
                cratios.append(actual / cont)
            pm = mon.per_mode_bound_now()
            if pm is not None:
                pviol += int(actual > pm * (1 + 1e-9) + _SLACK)
                if pm >= _FLOOR:
                    pratios.append(actual / pm)
            judged += 1
            violations += int(actual > bound * (1 + 1e-9) + _SLACK)
            cviol += int(actual > cont * (1 + 1e-9) + _SLACK)
    return RunResult(
        seed,
        n,
        shape,
        anchor,
        dist,
        integrator,
        round(gain, 4),
        dt,
        steps,
        judged,
        violations,
        max(ratios, default=0.0),
        float(np.median(ratios)) if ratios else 0.0,
        cviol,
        max(cratios, default=0.0),
        pviol,
        float(np.median(pratios)) if pratios else 0.0,
    )


def summarise(results: list[RunResult]) -> dict:
    """Totals over runs: steps judged, violations, worst and median actual / bound."""
    judged = [r for r in results if r.judged_steps > 0]
    medians = [r.median_ratio for r in judged]
    by = {}
    for kind in INTEGRATORS:
        rs = [r for r in results if r.integrator == kind]
        by[kind] = {
            "runs": len(rs),
            "violations": int(sum(r.violations for r in rs)),
            "continuous_violations": int(sum(r.continuous_violations for r in rs)),
            "runs_with_continuous_violations": int(sum(r.continuous_violations > 0 for r in rs)),
            "worst_continuous_ratio": max((r.worst_continuous_ratio for r in rs), default=0.0),
        }
    pm = [r.median_per_mode_ratio for r in judged if r.median_per_mode_ratio > 0]
    return {
        "per_mode": {
            "violations": int(sum(r.per_mode_violations for r in results)),
            "median_ratio": float(np.median(pm)) if pm else None,
        },
        "by_integrator": by,
        "runs": len(results),
        "runs_judged": len(judged),
        "steps_judged": int(sum(r.judged_steps for r in results)),
        "violations": int(sum(r.violations for r in results)),
        "runs_with_violations": int(sum(r.violations > 0 for r in results)),
        "worst_ratio": max((r.worst_ratio for r in results), default=0.0),
        "median_ratio": float(np.median(medians)) if medians else None,
        "continuous_violations": int(sum(r.continuous_violations for r in results)),
        "runs_with_continuous_violations": int(sum(r.continuous_violations > 0 for r in results)),
        "worst_continuous_ratio": max((r.worst_continuous_ratio for r in results), default=0.0),
    }


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=1000, help="seeded runs (default 1000)")
    ap.add_argument("--steps", type=int, default=40, help="steps per run (default 40)")
    ap.add_argument("--seed", type=int, default=0, help="first seed")
    ap.add_argument("--workers", type=int, default=1, help="processes (default 1)")
    ap.add_argument("--json", action="store_true", help="print JSON (summary and runs)")
    args = ap.parse_args(argv)
    if args.runs < 1 or args.steps < 1 or args.workers < 1:
        ap.error("--runs, --steps and --workers must be >= 1")
    seeds = range(args.seed, args.seed + args.runs)
    if args.workers == 1:
        results = [run_one(s, args.steps) for s in seeds]
    else:
        with ProcessPoolExecutor(args.workers) as pool:
            results = list(pool.map(partial(run_one, steps=args.steps), seeds, chunksize=16))
    s = summarise(results)
    if args.json:
        print(json.dumps({"summary": s, "runs": [asdict(r) for r in results]}, indent=1))
    else:
        print(
            f"{s['runs']} runs ({s['runs_judged']} judged), {s['steps_judged']} steps judged\n"
            f"monitor bound (exact for the simulated loop): {s['violations']} violations "
            f"in {s['runs_with_violations']} runs, worst actual/bound {s['worst_ratio']:.4f}, "
            f"median {s['median_ratio']:.4f}\n"
            f"continuous-time bound (Theorem 1), for comparison: "
            f"{s['continuous_violations']} violations in "
            f"{s['runs_with_continuous_violations']} runs, worst actual/bound "
            f"{s['worst_continuous_ratio']:.4f}"
        )
        pm = s["per_mode"]
        print(
            f"per-mode option (tighter): {pm['violations']} violations, median actual/bound "
            f"{pm['median_ratio']:.4f}"
        )
        for kind, b in s["by_integrator"].items():
            print(
                f"  {kind}: {b['runs']} runs, {b['violations']} violations; continuous bound "
                f"violated in {b['runs_with_continuous_violations']} runs "
                f"(worst {b['worst_continuous_ratio']:.4f})"
            )
    return 1 if s["violations"] or s["per_mode"]["violations"] else 0


if __name__ == "__main__":
    sys.exit(main())

"""Benchmark of the compiled inner loop (paper §3.3 eq. 5) against a dense O(N^2) baseline.

Scenario (per size N): drones uniform in a cube whose side gives ~10 neighbours within
``r = 1``; world-anchored references (``anchor_weight = 1``) drawn uniformly in the same cube,
so the swarm is in transient flight and the neighbour graph keeps changing; gain 1,
``dt = 0.01`` s, optional small random disturbance.  The headline columns time the package's
own step, ``uavgent.inner.world.InnerLoop.step`` (compiled Verlet list with an adaptive skin, eq. 5,
Gershgorin sub-stepping, immutable state), with the radius graph exact at every step.  Extra
columns time the bare kernels:

    csr:   VerletList.candidates  ->  edge_error_control_csr  ->  p += dt * (u + d)
    fused: VerletList.control (cell-sorted list, build and control in one pass)

    safety: the package's step with the separation safety filter on (``d_safe = 0.1 r``,
           uavgent.inner.safety), reported as ``safety_cost_ratio`` = its step time over the
           plain step's, measured in the same run

Formation-flight case (columns ``formation_*``): the same number of drones formed around one
moving target (references = target position + fixed offset, the offsets uniform in the same
cube, so again ~10 neighbours), the target flying a smooth closed path (a 64-gon approximating
a circle, with a slow climb and descent) at ``FORMATION_SPEED`` m/s; every drone has a GPS
edge to its reference and the target velocity as feed-forward (``track_gps``, ``feedforward``),
the drones start within a few centimetres of their references.  The swarm moves as a block,
so the Verlet list is rarely rebuilt (its test ignores common motion): this times the steady
state of a tracking mission, where the transient case times the worst case.  Both cases
report the rebuild fraction (Verlet rebuilds per step).

``csr`` is a baseline only: the caller-order candidate list and ``edge_error_control_csr`` are
kept in the package for this column (the textbook Verlet-list layout the fused path is measured
against, see docs/performance.md); the package itself steps on the fused path.

The dense baseline recomputes the (N, N) distance matrix every step and applies
``u = deg * pt - A @ pt + w * pt`` with ``pt = p^r - p``.

Each size runs in a fresh subprocess so that the reported peak memory (``ru_maxrss``; numba
allocations are invisible to tracemalloc) belongs to that size only.  The fast path is timed
first, so ``peak_mem_mb`` is not polluted by the dense baseline (reported separately as
``dense_peak_mem_mb``).

Usage::

    python benchmarks/inner_loop.py                       # default sizes, table
    python benchmarks/inner_loop.py --sizes 1000 10000 --json
"""

from __future__ import annotations

import argparse
import json
import math
import os
import resource
import subprocess
import sys
import time
from collections.abc import Callable

import numpy as np

RADIUS = 1.0
GAIN = 1.0
DT = 0.01
TARGET_DEGREE = 10.0
SAFETY_D = 0.1 * RADIUS  # d_safe of the safety columns [m] (mean nearest neighbour ~0.4 r)
DEFAULT_SIZES = (100, 1000, 2000, 10000, 100000)
DENSE_MAX_BYTES = 4e9  # skip the dense baseline beyond this estimated working set
DENSE_MAX_STEP_S = 10.0  # ... or when one dense step takes longer than this [s]
FORMATION_SPEED = 3.0  # target speed of the formation-flight case [m/s]
FORMATION_JITTER = 0.05  # initial distance scale of drones from their references [m]


def cube_side(n: int, radius: float = RADIUS, degree: float = TARGET_DEGREE) -> float:
    """Side [m] of the cube in which ``n`` uniform drones have ``~degree`` neighbours."""
    return (n * (4.0 / 3.0) * math.pi * radius**3 / degree) ** (1.0 / 3.0)


def initial_state(n: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """Positions and world-anchored references (both (n, 3) [m]) for the scenario."""
    rng = np.random.default_rng(seed)
    side = cube_side(n)
    p = rng.uniform(0.0, side, size=(n, 3))
    pr = rng.uniform(0.0, side, size=(n, 3))
    return p, pr


class _References:
    """World-anchored references, re-drawn uniformly in the cube every ``period`` steps.

    Re-drawing keeps the swarm in transient flight at every size (otherwise small N, which run
    many more steps in the timed second, would mostly measure a converged, static swarm).  The
    sets are pre-drawn so that no random number generation is timed.
    """

    def __init__(self, n: int, seed: int, period: int, sets: int = 4) -> None:
        rng = np.random.default_rng(seed + 2)
        side = cube_side(n)
        self._sets = [initial_state(n, seed)[1]]
        if period > 0:
            self._sets += [rng.uniform(0.0, side, size=(n, 3)) for _ in range(sets - 1)]
        self.period = period
        self._k = 0

    def __call__(self) -> np.ndarray:
        """References for the next step."""
        i = (self._k // self.period) % len(self._sets) if self.period > 0 else 0
        self._k += 1
        return self._sets[i]


class _Disturbance:
    """Cheap i.i.d. N(0, sigma^2) disturbance [m/s]: cycles through pre-drawn blocks."""

    def __init__(self, n: int, sigma: float, seed: int, blocks: int = 8) -> None:
        rng = np.random.default_rng(seed + 1)
        self.sigma = sigma
        self._blocks = [sigma * rng.standard_normal((n, 3)) for _ in range(blocks)] if sigma else []
        self._k = 0

    def __call__(self) -> np.ndarray | None:
        if not self._blocks:
            return None
        self._k = (self._k + 1) % len(self._blocks)
        return self._blocks[self._k]


def formation_offsets(n: int, seed: int) -> np.ndarray:
    """Formation offsets (n, 3) [m]: uniform in the cube of :func:`cube_side`, centred at 0."""
    rng = np.random.default_rng(seed + 3)
    side = cube_side(n)
    return rng.uniform(-side / 2.0, side / 2.0, size=(n, 3))


def formation_target(n: int):  # -> uavgent.inner.targets.TargetScript
    """One target flying a 64-gon (a circle of radius ``max(20, 2 side)`` m) at
    :data:`FORMATION_SPEED`, climbing 2 m and back over each lap (a smooth, closed path)."""
    from uavgent.inner.targets import TargetScript, WaypointPath

    radius = max(20.0, 2.0 * cube_side(n))
    a = np.linspace(0.0, 2.0 * np.pi, 65)
    pts = np.stack([radius * np.cos(a), radius * np.sin(a), 50.0 + 2.0 * np.sin(a)], axis=1)
    laps = np.concatenate([pts[:-1]] * 20 + [pts[-1:]])  # ~20 laps: longer than any timing
    return TargetScript((WaypointPath.create(laps, speed=FORMATION_SPEED),))


def formation_state(n: int, seed: int) -> tuple[np.ndarray, np.ndarray, object]:
    """``(p0 (n, 3), offsets (n, 3), target script)``: drones near their formation slots."""
    offsets = formation_offsets(n, seed)
    script = formation_target(n)
    rng = np.random.default_rng(seed + 4)
    p0 = script.positions(0.0)[0] + offsets + FORMATION_JITTER * rng.standard_normal((n, 3))
    return p0, offsets, script


def make_formation_stepper(n: int, seed: int, skin: float | None = None) -> Callable[[], None]:
    """One-step callable of the package's step in the formation-flight case (see module doc).

    ``InnerLoop.step`` with a :class:`~uavgent.inner.targets.TargetScript` target and
    target-anchored references (``AnchoredReferences.tracking``), GPS edges and feed-forward.
    """
    from uavgent.inner.references import AnchoredReferences
    from uavgent.inner.world import DroneLimits, InnerLoop, InnerLoopConfig, WorldState

    p0, offsets, script = formation_state(n, seed)
    refs = AnchoredReferences.tracking(offsets, np.zeros(n, dtype=np.int64), ((0,),))
    cfg = InnerLoopConfig(
        radius=RADIUS,
        gain=GAIN,
        dt=DT,
        backend="numba",
        skin=skin,
        limits=DroneLimits(d_safe=None),
        track_gps=True,
        feedforward=True,
    )
    loop = InnerLoop(cfg, targets=script)
    box = {"state": WorldState(0.0, p0, script.positions(0.0))}

    def step() -> None:
        box["state"] = loop.step(box["state"], refs)

    step.rebuilds = lambda: loop._verlet.rebuilds if loop._verlet else 0  # type: ignore[attr-defined]
    step.positions = lambda: box["state"].drone_positions  # type: ignore[attr-defined]
    step.loop = loop  # type: ignore[attr-defined]
    return step


def make_fast_formation_stepper(
    n: int, seed: int, skin: float | None = None, dense: bool = False
) -> Callable[[], None]:
    """Bare kernels in the formation case: ``VerletList(adaptive=True).control`` (or, with
    ``dense``, the dense O(N^2) law), references ``q(t) + offsets`` with anchor weight 1 and
    the target velocity as feed-forward, ``p += dt u``; the target is a graph node."""
    from uavgent.inner.fast.neighbours import VerletList

    p, offsets, script = formation_state(n, seed)
    anchor = np.ones(n)
    verlet = VerletList(RADIUS, skin, adaptive=True)
    box = {"t": 0.0}
    r2 = RADIUS * RADIUS

    def dense_law(p: np.ndarray, pr: np.ndarray, q: np.ndarray) -> np.ndarray:
        allp = np.concatenate([p, q])
        pt = np.concatenate([p - pr, np.zeros_like(q)])  # targets: p^r = p
        sq = np.einsum("ij,ij->i", allp, allp)
        d2 = sq[:n, None] + sq[None, :] - 2.0 * (p @ allp.T)
        a = d2 <= r2
        a[np.arange(n), np.arange(n)] = False
        return a.astype(float) @ pt - (a.sum(axis=1) + anchor)[:, None] * pt[:n]

    def step() -> None:
        t = box["t"]
        q = script.positions(t)
        pr = q[0] + offsets
        if dense:
            u = GAIN * dense_law(p, pr, q)
        else:
            u, _, _ = verlet.control(p, pr, q, GAIN, anchor)
        u += script.velocities(t)[0]
        u *= DT
        np.add(p, u, out=p)
        box["t"] = t + DT

    step.rebuilds = lambda: verlet.rebuilds  # type: ignore[attr-defined]
    step.positions = lambda: p  # type: ignore[attr-defined]
    return step


def make_fast_stepper(
    n: int,
    seed: int,
    disturbance: float = 0.0,
    skin: float | None = None,
    mode: str = "csr",
    redraw_every: int = 100,
    adaptive: bool = False,
) -> Callable[[], None]:
    """One-step callable of a bare compiled path (no sub-stepping, no immutable state).

    ``mode="csr"``: ``VerletList.candidates`` + ``edge_error_control_csr`` (caller-order CSR,
    the baseline);
    ``mode="fused"``: ``VerletList.control`` (same result, cell-sorted internal list);
    ``adaptive``: ``VerletList(..., adaptive=True)`` (skin re-chosen at each rebuild).  The
    callable advances its own state by ``DT`` and exposes ``rebuilds()`` (Verlet rebuild count)
    and ``positions()``.
    """
    from uavgent.inner.fast.kernels import edge_error_control_csr
    from uavgent.inner.fast.neighbours import VerletList

    if mode not in ("csr", "fused"):
        raise ValueError(f"unknown mode {mode!r}")
    p = initial_state(n, seed)[0]
    refs = _References(n, seed, redraw_every)
    targets = np.empty((0, 3))
    anchor = np.ones(n)
    verlet = VerletList(RADIUS, skin, adaptive=adaptive)
    dist = _Disturbance(n, disturbance, seed)

    def step() -> None:
        pr = refs()
        if mode == "csr":
            indptr, indices = verlet.candidates(p, targets)
            u, _, _ = edge_error_control_csr(p, pr, targets, indptr, indices, RADIUS, GAIN, anchor)
        else:
            u, _, _ = verlet.control(p, pr, targets, GAIN, anchor)
        d = dist()
        if d is not None:
            u += d
        u *= DT
        np.add(p, u, out=p)  # in place: the Verlet list and the caller see the same array

    step.rebuilds = lambda: verlet.rebuilds  # type: ignore[attr-defined]
    step.positions = lambda: p  # type: ignore[attr-defined]
    return step


def make_world_stepper(
    n: int,
    seed: int,
    disturbance: float = 0.0,
    skin: float | None = None,
    redraw_every: int = 100,
    d_safe: float | None = None,
) -> Callable[[], None]:
    """One-step callable of the package's own step, ``uavgent.inner.world.InnerLoop.step``.

    ``d_safe`` (m): turn the separation safety filter on.

    Same swarm, references and radius as :func:`make_fast_stepper`; everything the package
    does per step is timed: the exact radius graph (compiled Verlet list), eq. 5, the
    Gershgorin sub-step count, the disturbance and the immutable-state update.
    """
    from uavgent.inner.disturbance import NoDisturbance, RandomGusts
    from uavgent.inner.references import AnchoredReferences
    from uavgent.inner.world import DroneLimits, InnerLoop, InnerLoopConfig, WorldState

    p0, _ = initial_state(n, seed)
    refs = _References(n, seed, redraw_every)
    anchored = {id(r): AnchoredReferences.world(r) for r in refs._sets}
    cfg = InnerLoopConfig(
        radius=RADIUS,
        gain=GAIN,
        dt=DT,
        backend="numba",
        skin=skin,
        limits=DroneLimits(d_safe=d_safe),
    )
    dist = RandomGusts(disturbance, 1.0, seed) if disturbance else NoDisturbance()
    loop = InnerLoop(cfg, disturbance=dist)
    box = {"state": WorldState(0.0, p0, np.empty((0, 3)))}

    def step() -> None:
        box["state"] = loop.step(box["state"], anchored[id(refs())])

    step.rebuilds = lambda: loop._verlet.rebuilds if loop._verlet else 0  # type: ignore[attr-defined]
    step.positions = lambda: box["state"].drone_positions  # type: ignore[attr-defined]
    step.loop = loop  # type: ignore[attr-defined]
    return step


def dense_bytes(n: int) -> float:
    """Estimated working set [bytes] of one dense step: (n, n) float64 + bool + temporaries."""
    return 17.0 * n * n + 200.0 * n


def make_dense_stepper(
    n: int, seed: int, disturbance: float = 0.0, redraw_every: int = 100
) -> Callable[[], None]:
    """One-step callable of the dense O(N^2) numpy baseline (same scenario)."""
    p = initial_state(n, seed)[0]
    refs = _References(n, seed, redraw_every)
    w = np.ones(n)
    r2 = RADIUS * RADIUS
    dist = _Disturbance(n, disturbance, seed)
    g = np.empty((n, n))

    def step() -> None:
        sq = np.einsum("ij,ij->i", p, p)
        np.matmul(p, p.T, out=g)  # squared distances via the Gram matrix, in place
        np.multiply(g, -2.0, out=g)
        np.add(g, sq[:, None], out=g)
        np.add(g, sq[None, :], out=g)
        a = g <= r2
        np.fill_diagonal(a, False)
        deg = a.sum(axis=1)
        np.copyto(g, a)  # adjacency as float64, reusing the buffer
        pt = refs() - p
        u = (deg + w)[:, None] * pt - g @ pt
        d = dist()
        if d is not None:
            u += d
        u *= DT
        np.add(p, u, out=p)

    return step


def _time_steps(step: Callable[[], None], min_time: float, min_steps: int) -> tuple[int, float]:
    """Run ``step`` until both ``min_time`` seconds and ``min_steps`` steps have passed."""
    steps = 0
    t0 = time.perf_counter()
    while True:
        step()
        steps += 1
        el = time.perf_counter() - t0
        if el >= min_time and steps >= min_steps:
            return steps, el


def _time_n(step: Callable[[], None], steps: int) -> float:
    t0 = time.perf_counter()
    for _ in range(steps):
        step()
    return time.perf_counter() - t0


def _peak_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0  # kB on Linux


def _measure(
    make: Callable[[], Callable[[], None]], args: argparse.Namespace, n: int, dense: bool = False
) -> dict:
    """Best of ``args.repeat`` timings of the same trajectory (fresh stepper, same seed).

    The first repetition fixes the number of timed steps (>= ``min_time`` s and
    ``min_steps``); the later ones replay the same steps, so the minimum filters out the
    interference of other jobs on a shared machine without changing what is measured.
    """
    times = []
    steps = rebuilds = 0
    for rep in range(args.repeat):
        step = make()
        if not dense:
            for _ in range(args.warmup):
                step()
        r0 = step.rebuilds() if not dense else 0
        if rep == 0:
            if dense:
                t1 = _time_n(step, 1)  # also a predictor of the step time
                if t1 > DENSE_MAX_STEP_S:
                    return {}
                steps, el = _time_steps(step, min(args.min_time, 10 * t1 + 0.2), 3)
                steps, el = steps + 1, el + t1
            else:
                steps, el = _time_steps(step, args.min_time, args.min_steps)
        else:
            el = _time_n(step, steps)
        if not dense:
            rebuilds = step.rebuilds() - r0
        times.append(el)
        del step
    best = min(times)
    return {
        "steps_per_s": steps / best,
        "drone_steps_per_s": n * steps / best,
        "ms_per_step": 1e3 * best / steps,
        "ms_per_step_median": 1e3 * float(np.median(times)) / steps,
        "timed_steps": steps,
        "verlet_rebuilds": rebuilds,
        "rebuild_fraction": rebuilds / steps if steps else None,
        "ms_per_step_spread": (max(times) - best) / best,
    }


def run_size(n: int, args: argparse.Namespace) -> dict:
    """Measure one size in the current process (called in a fresh subprocess)."""
    base_mb = _peak_mb()
    kw = {"disturbance": args.disturbance, "skin": args.skin, "redraw_every": args.redraw_every}
    seed = args.seed
    res: dict = {"n": n}
    res.update(_measure(lambda: make_world_stepper(n, seed, **kw), args, n))
    res["peak_mem_mb"] = _peak_mb()
    form = _measure(lambda: make_formation_stepper(n, seed, skin=args.skin), args, n)
    res.update({f"formation_{k}": v for k, v in form.items()})
    bare = _measure(lambda: make_fast_formation_stepper(n, seed, skin=args.skin), args, n)
    res.update({f"formation_fused_{k}": v for k, v in bare.items() if k != "drone_steps_per_s"})
    safe = _measure(lambda: make_world_stepper(n, seed, d_safe=SAFETY_D, **kw), args, n)
    res["safety_steps_per_s"] = safe["steps_per_s"]
    res["safety_ms_per_step"] = safe["ms_per_step"]
    res["safety_cost_ratio"] = safe["ms_per_step"] / res["ms_per_step"]
    probe = make_world_stepper(n, seed, d_safe=SAFETY_D, **kw)
    for _ in range(20):
        probe()
    res["safety_interventions_per_step"] = probe.loop.safety.interventions / 20
    res["safety_min_separation"] = probe.loop.safety.min_separation
    res["dense_steps_per_s"] = None
    res["ratio_vs_dense"] = None
    for name, mk in (
        ("csr", lambda: make_fast_stepper(n, seed, mode="csr", **kw)),
        ("fused", lambda: make_fast_stepper(n, seed, mode="fused", **kw)),
        ("adaptive", lambda: make_fast_stepper(n, seed, mode="fused", adaptive=True, **kw)),
    ):
        r = _measure(mk, args, n)
        res.update({f"{name}_{k}": v for k, v in r.items() if k != "drone_steps_per_s"})
    res["fast_peak_mem_mb"] = _peak_mb()
    res["import_mem_mb"] = base_mb
    res["dense_peak_mem_mb"] = None
    if n <= args.dense_max and dense_bytes(n) <= DENSE_MAX_BYTES:
        mk = lambda: make_dense_stepper(n, seed, args.disturbance, args.redraw_every)  # noqa: E731
        d = _measure(mk, args, n, dense=True)
        if d:
            res["dense_steps_per_s"] = d["steps_per_s"]
            res["ratio_vs_dense"] = res["steps_per_s"] / d["steps_per_s"]
            res["csr_ratio_vs_dense"] = res["csr_steps_per_s"] / d["steps_per_s"]
            res["fused_ratio_vs_dense"] = res["fused_steps_per_s"] / d["steps_per_s"]
            res["adaptive_ratio_vs_dense"] = res["adaptive_steps_per_s"] / d["steps_per_s"]
            res["dense_peak_mem_mb"] = _peak_mb()
        mk = lambda: make_fast_formation_stepper(n, seed, dense=True)  # noqa: E731
        d = _measure(mk, args, n, dense=True)
        if d:
            res["formation_dense_steps_per_s"] = d["steps_per_s"]
            res["formation_ratio_vs_dense"] = res["formation_steps_per_s"] / d["steps_per_s"]
    return res


def _run_subprocess(n: int, args: argparse.Namespace) -> dict:
    cmd = [sys.executable, os.path.abspath(__file__), "--worker", str(n)]
    for k in (
        "seed",
        "min_time",
        "min_steps",
        "warmup",
        "disturbance",
        "dense_max",
        "redraw_every",
    ):
        cmd += [f"--{k.replace('_', '-')}", str(getattr(args, k))]
    if args.skin is not None:
        cmd += ["--skin", str(args.skin)]
    env = dict(os.environ)
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    env["PYTHONPATH"] = root + (os.pathsep + env["PYTHONPATH"] if env.get("PYTHONPATH") else "")
    out = subprocess.run(cmd, check=False, capture_output=True, text=True, env=env)
    if out.returncode != 0:
        raise RuntimeError(f"worker for n={n} failed:\n{out.stderr}")
    return json.loads(out.stdout.strip().splitlines()[-1])


def _fmt(v: object, spec: str) -> str:
    return "-" if v is None else format(v, spec)


SUMMARY_COLUMNS = [
    ("N", "n", "d"),
    ("transient steps/s", "steps_per_s", ",.1f"),
    ("ms/step", "ms_per_step", ".3f"),
    ("rebuild frac", "rebuild_fraction", ".2f"),
    ("spread", "ms_per_step_spread", ".0%"),
    ("t/t(1k)", "step_time_vs_1000", ".0f"),
    ("x dense", "ratio_vs_dense", ",.1f"),
    ("formation steps/s", "formation_steps_per_s", ",.1f"),
    ("ms/step ", "formation_ms_per_step", ".3f"),
    ("rebuild frac ", "formation_rebuild_fraction", ".3f"),
    ("spread ", "formation_ms_per_step_spread", ".0%"),
    ("t/t(1k) ", "formation_step_time_vs_1000", ".0f"),
    ("x dense ", "formation_ratio_vs_dense", ",.1f"),
    ("peak MB", "peak_mem_mb", ".0f"),
]
"""Both cases of the package's own step (``spread``: slowest over fastest repetition - 1)."""

DETAIL_COLUMNS = [
    ("N", "n", "d"),
    ("drone-steps/s", "drone_steps_per_s", ",.3g"),
    ("steps", "timed_steps", "d"),
    ("csr steps/s", "csr_steps_per_s", ",.1f"),
    ("csr t/t(1k)", "csr_step_time_vs_1000", ".0f"),
    ("fused steps/s", "fused_steps_per_s", ",.1f"),
    ("fused t/t(1k)", "fused_step_time_vs_1000", ".0f"),
    ("fused+adaptive steps/s", "adaptive_steps_per_s", ",.1f"),
    ("adapt. rebuild frac", "adaptive_rebuild_fraction", ".2f"),
    ("adapt. t/t(1k)", "adaptive_step_time_vs_1000", ".0f"),
    ("form. fused steps/s", "formation_fused_steps_per_s", ",.1f"),
    ("form. fused rebuild frac", "formation_fused_rebuild_fraction", ".3f"),
    ("safety steps/s", "safety_steps_per_s", ",.1f"),
    ("safety cost x", "safety_cost_ratio", ".2f"),
    ("safety fixes/step", "safety_interventions_per_step", ",.0f"),
    ("dense steps/s", "dense_steps_per_s", ",.2f"),
    ("csr x dense", "csr_ratio_vs_dense", ",.1f"),
]
"""Bare kernels (transient unless marked), the safety filter and the dense baseline."""


def print_table(rows: list[dict]) -> None:
    """Two tables: both cases of ``InnerLoop.step``, then the bare-kernel and baseline columns."""
    tables = (
        ("inner loop: uavgent.inner.world.InnerLoop.step, transient and formation flight",
         SUMMARY_COLUMNS),
        ("bare kernels (transient case unless 'form.'), safety filter, dense O(N^2) baseline",
         DETAIL_COLUMNS),
    )  # fmt: skip
    try:
        from rich.console import Console
        from rich.table import Table

        console = Console(width=220)
        for title, cols in tables:
            table = Table(title=title)
            for name, _, _ in cols:
                table.add_column(name.strip(), justify="right")
            for r in rows:
                table.add_row(*[_fmt(r.get(k), s) for _, k, s in cols])
            console.print(table)
    except ImportError:  # plain fallback
        for title, cols in tables:
            print(title)
            print(" | ".join(name.strip() for name, _, _ in cols))
            for r in rows:
                print(" | ".join(_fmt(r.get(k), s) for _, k, s in cols))


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--sizes", type=int, nargs="+", default=list(DEFAULT_SIZES))
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--min-time", type=float, default=1.0, help="seconds timed per size")
    ap.add_argument("--min-steps", type=int, default=100, help="at least one redraw period")
    ap.add_argument("--redraw-every", type=int, default=100, help="steps between reference draws")
    ap.add_argument("--warmup", type=int, default=3, help="untimed steps (compilation)")
    ap.add_argument("--repeat", type=int, default=3, help="timings per variant (best reported)")
    ap.add_argument("--disturbance", type=float, default=0.0, help="sigma [m/s] of d")
    ap.add_argument("--skin", type=float, default=None, help="Verlet skin [m] (default 0.3 r)")
    ap.add_argument("--dense-max", type=int, default=10000, help="largest N for the baseline")
    ap.add_argument("--json", action="store_true", help="print a JSON list instead of a table")
    ap.add_argument("--worker", type=int, default=None, help=argparse.SUPPRESS)
    args = ap.parse_args(argv)

    if args.worker is not None:
        print(json.dumps(run_size(args.worker, args)))
        return 0
    rows = [_run_subprocess(n, args) for n in args.sizes]
    ref = next((r for r in rows if r["n"] == 1000), None)
    for r in rows:  # growth of the time per step relative to N = 1000 (target: <= ~150 at 1e5)
        for pre in ("", "csr_", "fused_", "adaptive_", "formation_", "formation_fused_"):
            r[f"{pre}step_time_vs_1000"] = (
                r[f"{pre}ms_per_step"] / ref[f"{pre}ms_per_step"] if ref else None
            )
    if args.json:
        print(json.dumps(rows, indent=1))
    else:
        print_table(rows)
    return 0


if __name__ == "__main__":
    sys.exit(main())

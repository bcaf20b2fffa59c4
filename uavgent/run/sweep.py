"""Monte-Carlo sweeps: every parameter combination x seed of a scenario on a distributed engine.

``uavgent sweep SCENARIO --seeds N --param key=v1,v2 ... --engine ray|dask|local --out DIR``.
A parameter is a scenario key (``duration``, ``search.strategy``, ``inner.gain``,
``targets.0.speed``), its values TOML literals; each value is validated by the scenario schema
before anything runs.  Each run is a task on the engine (Ray, Dask distributed, or in this
process); a run that fails is a row with its error.  The engine is chosen by measurement
(docs/decisions/027-sweep-engine.md).  Outputs: :mod:`uavgent.run.sweep_report`.
"""

from __future__ import annotations

import itertools
import math
import os
import time
import tomllib
import traceback
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace
from enum import StrEnum
from pathlib import Path
from typing import Any

import numpy as np

__all__ = [
    "Engine",
    "RunTask",
    "SweepError",
    "SweepSpec",
    "Variation",
    "headline",
    "parse_param",
    "run_sweep",
    "run_task",
]

DEFAULT_ENGINE_NAME = "dask"
"""The measured default (docs/decisions/027-sweep-engine.md)."""


class SweepError(ValueError):
    """A sweep that cannot start (one line naming the parameter, value or engine)."""


class Engine(StrEnum):
    """Where the runs execute."""

    RAY = "ray"
    DASK = "dask"
    LOCAL = "local"


DEFAULT_ENGINE = Engine(DEFAULT_ENGINE_NAME)


class Variation(StrEnum):
    """What a seed changes besides the scenario's own seeded draws.

    ``SCENARIO``: only the seed (drone start positions, wind gusts, sensor noise, ...).
    ``TARGETS_IN_REGION``: also each target, placed stationary uniformly at random in the
    scenario's first named region (the search benchmark's setting).
    """

    SCENARIO = "scenario"
    TARGETS_IN_REGION = "targets-in-region"


# ----------------------------------------------------------------------------- parameters
_RESERVED = {"seed": "use --seeds", "name": "a sweep keeps the scenario's name"}


def _literal(text: str) -> Any:
    """A TOML literal (``1``, ``2.5``, ``true``, ``"x"``, ``[1, 2]``) or, failing that, the
    bare text as a string."""
    try:
        return tomllib.loads(f"v = {text}")["v"]
    except tomllib.TOMLDecodeError:
        return text


def _split_values(text: str) -> list[str]:
    """``v1,v2,[1,2]`` -> ``["v1", "v2", "[1,2]"]`` (commas inside brackets or quotes kept)."""
    out, depth, quote, cur = [], 0, "", []
    for ch in text:
        if quote:
            quote = "" if ch == quote else quote
        elif ch in "\"'":
            quote = ch
        elif ch in "[{":
            depth += 1
        elif ch in "]}":
            depth -= 1
        elif ch == "," and depth == 0:
            out.append("".join(cur).strip())
            cur = []
            continue
        cur.append(ch)
    out.append("".join(cur).strip())
    return out


def parse_param(text: str) -> tuple[str, tuple[Any, ...]]:
    """``"search.strategy=coverage,random"`` -> ``("search.strategy", ("coverage", "random"))``.

    Values are TOML literals (a bare word is a string); a list value is written in brackets.

    Raises
    ------
    SweepError
        No ``=``, an empty key or value, a reserved key, or a repeated value.

    Examples
    --------
    >>> parse_param("inner.gain=0.5,1,2.0")
    ('inner.gain', (0.5, 1, 2.0))
    >>> parse_param("drones.centre=[0, 0, 1],[5, 5, 1]")
    ('drones.centre', ([0, 0, 1], [5, 5, 1]))
    """
    key, sep, values = text.partition("=")
    key = key.strip()
    if not sep or not key:
        raise SweepError(f"--param {text!r}: expected key=value[,value...]")
    if key in _RESERVED:
        raise SweepError(f"--param {key}: not a sweep parameter ({_RESERVED[key]})")
    raw = _split_values(values)
    if any(not v for v in raw):
        raise SweepError(f"--param {key}: empty value in {values!r}")
    parsed = tuple(_literal(v) for v in raw)
    if len({repr(v) for v in parsed}) != len(parsed):
        raise SweepError(f"--param {key}: a value is repeated in {values!r}")
    return key, parsed


def _set_key(data: dict, key: str, value: Any) -> None:
    """Set the dotted ``key`` in the scenario table ``data`` (integers index arrays)."""
    parts = key.split(".")
    node: Any = data
    for n, part in enumerate(parts[:-1]):
        nxt = parts[n + 1]
        if isinstance(node, list):
            if not part.isdigit() or int(part) >= len(node):
                raise SweepError(f"--param {key}: no entry {part} (the array has {len(node)})")
            node = node[int(part)]
            continue
        if part not in node:
            node[part] = [] if nxt.isdigit() else {}
        node = node[part]
        if not isinstance(node, dict | list):
            where = ".".join(parts[: n + 1])
            raise SweepError(f"--param {key}: {where} is a value, not a table")
    last = parts[-1]
    if isinstance(node, list):
        if not last.isdigit() or int(last) >= len(node):
            raise SweepError(f"--param {key}: no entry {last} (the array has {len(node)})")
        node[int(last)] = value
    else:
        node[last] = value


def _scenario_data(scenario: str) -> tuple[dict, str]:
    """The scenario's TOML table and its source (file path) for messages."""
    from uavgent.run.scenario import ScenarioError, _read, builtin_scenarios

    builtin = builtin_scenarios()
    path = builtin.get(scenario, Path(scenario))
    if scenario not in builtin and not path.exists():
        raise SweepError(
            f"no scenario {scenario!r}: not a file, and the built-in ones are "
            f"{', '.join(sorted(builtin))}"
        )
    try:
        return _read(path), str(path)
    except ScenarioError as exc:
        raise SweepError(str(exc)) from exc


def _with_overrides(data: dict, overrides: Sequence[tuple[str, Any]]) -> dict:
    import copy

    out = copy.deepcopy(data)
    for key, value in overrides:
        _set_key(out, key, value)
    return out


# ----------------------------------------------------------------------------- the spec
@dataclass(frozen=True)
class RunTask:
    """One run of a sweep: the scenario table with its overrides, the seed and how it varies.

    Plain data (a dict and tuples) so that it pickles to any engine's workers.
    """

    run_id: str
    group: str
    seed: int
    params: tuple[tuple[str, Any], ...]
    data: dict
    src: str
    variation: Variation = Variation.SCENARIO


@dataclass(frozen=True)
class SweepSpec:
    """A sweep: scenario, seeds, parameter grid and seed variation.

    Attributes
    ----------
    scenario : str
        Built-in name or TOML path.
    seeds : tuple of int
    params : tuple of (key, values)
        Every combination of the values is run for every seed.
    variation : Variation
    table : dict
        The scenario's TOML table, before the overrides.
    source : str
        Where it was read (for messages).

    Build it with :meth:`build`, which checks everything.
    """

    scenario: str
    seeds: tuple[int, ...]
    params: tuple[tuple[str, tuple[Any, ...]], ...] = ()
    variation: Variation = Variation.SCENARIO
    table: dict = field(default_factory=dict, repr=False, compare=False)
    source: str = field(default="", repr=False, compare=False)

    @classmethod
    def build(
        cls,
        scenario: str,
        seeds: int | Sequence[int],
        params: Sequence[str | tuple[str, Sequence[Any]]] = (),
        variation: Variation | str = Variation.SCENARIO,
        first_seed: int = 0,
    ) -> SweepSpec:
        """Check everything and build the spec.

        ``params`` are ``"key=v1,v2"`` strings or ``(key, values)`` pairs.  Each value is
        validated by the scenario schema on its own (with the scenario's other keys).

        Raises
        ------
        SweepError
            One line naming the bad seed count, parameter, value or scenario.
        """
        from uavgent.run.scenario import ScenarioError, parse_scenario

        if isinstance(seeds, int):
            if seeds < 1 or first_seed < 0:
                raise SweepError(f"--seeds must be >= 1 (got {seeds}) and the first seed >= 0")
            seed_list = tuple(range(first_seed, first_seed + seeds))
        else:
            seed_list = tuple(int(s) for s in seeds)
            if not seed_list or min(seed_list) < 0 or len(set(seed_list)) != len(seed_list):
                raise SweepError("seeds must be distinct integers >= 0")
        try:
            variation = Variation(variation)
        except ValueError:
            valid = ", ".join(v.value for v in Variation)
            raise SweepError(f"--vary must be one of {valid}, not {variation!r}") from None
        data, src = _scenario_data(scenario)
        grid: list[tuple[str, tuple[Any, ...]]] = []
        for p in params:
            key, values = parse_param(p) if isinstance(p, str) else (p[0], tuple(p[1]))
            if key in dict(grid):
                raise SweepError(f"--param {key}: given twice")
            grid.append((key, values))
        try:
            parse_scenario(data, src)
        except ScenarioError as exc:
            raise SweepError(str(exc)) from exc
        for key, values in grid:
            for value in values:
                try:
                    parse_scenario(_with_overrides(data, [(key, value)]), src)
                except ScenarioError as exc:
                    raise SweepError(f"--param {key}={value!r}: {exc}") from exc
        spec = cls(scenario, seed_list, tuple(grid), variation, data, src)
        if variation is Variation.TARGETS_IN_REGION and not data.get("regions"):
            raise SweepError(f"--vary {variation.value}: {src} names no region")
        return spec

    def combinations(self) -> list[tuple[tuple[str, Any], ...]]:
        """Every parameter combination (one empty one when there are no parameters)."""
        keys = [k for k, _ in self.params]
        return [
            tuple(zip(keys, combo, strict=True))
            for combo in itertools.product(*(v for _, v in self.params))
        ]

    def tasks(self) -> list[RunTask]:
        """One task per combination x seed, combination-major."""
        out = []
        for c, combo in enumerate(self.combinations()):
            group = group_label(combo)
            data = _with_overrides(self.table, combo)
            for seed in self.seeds:
                out.append(
                    RunTask(
                        f"c{c:03d}-s{seed:05d}",
                        group,
                        seed,
                        combo,
                        data,
                        self.source,
                        self.variation,
                    )
                )
        return out


def group_label(combo: Sequence[tuple[str, Any]]) -> str:
    """``"search.strategy=coverage, duration=400"``; ``"all"`` without parameters."""
    return ", ".join(f"{k}={_show(v)}" for k, v in combo) or "all"


def _show(value: Any) -> str:
    return (
        value
        if isinstance(value, str)
        else repr(value).replace("True", "true").replace("False", "false")
    )


# ----------------------------------------------------------------------------- one run
HEADLINE = (
    "detected",
    "time_to_detection_s",
    "waypoint_reassignments",
    "expansions",
    "coverage_final",
    "formation_rmse_m",
    "centroid_error_m",
    "min_separation_m",
    "safety_interventions",
    "bound_ratio",
    "bound_violations",
    "checks",
    "corrections",
    "rejected_commands",
    "sim_duration_s",
    "wall_time_s",
)
"""The metrics of a row (``results.csv``), from the run's ``metrics.json``."""


def headline(metrics: dict) -> dict[str, Any]:
    """The headline fields of a run's metrics (``HEADLINE``; None where not applicable).

    ``formation_rmse_m`` and ``centroid_error_m`` are the worst final group's; ``bound_ratio``
    is the theory monitor's worst ``|e| / bound`` over judged intervals.
    """
    search = metrics.get("search") or {}
    final = metrics.get("final") or []
    theory = metrics.get("theory") or {}
    cov = search.get("coverage") or []
    ratio = theory.get("worst_ratio")
    judged = theory.get("intervals_judged", 0)
    return {
        "detected": search.get("detected") if search else None,
        "time_to_detection_s": search.get("time_to_detection_s"),
        "waypoint_reassignments": search.get("waypoint_reassignments"),
        "expansions": search.get("expansions"),
        "coverage_final": cov[-1][1] if cov else None,
        "formation_rmse_m": max((g["formation_rmse_m"] for g in final), default=None),
        "centroid_error_m": max((g["centroid_error_m"] for g in final), default=None),
        "min_separation_m": metrics.get("min_separation_m"),
        "safety_interventions": metrics.get("safety_interventions"),
        "bound_ratio": ratio if judged and ratio is not None and math.isfinite(ratio) else None,
        "bound_violations": theory.get("bound_violations"),
        "checks": metrics.get("checks"),
        "corrections": metrics.get("corrections"),
        "rejected_commands": metrics.get("rejected_commands"),
        "sim_duration_s": metrics.get("sim_duration_s"),
        "wall_time_s": metrics.get("wall_time_s"),
    }


def _targets_in_region(sc, seed: int):
    """``sc`` with each target stationary, uniform in the first named region (rng
    ``[seed, 99]``, as :func:`uavgent.run.experiments.detection_times` draws the person)."""
    from uavgent.inner.targets import TargetScript, WaypointPath

    region = next(iter(sc.regions.values()))
    rng = np.random.default_rng([int(seed), 99])
    points = region.sample_uniform(len(sc.targets.names), rng)
    paths = tuple(
        WaypointPath.stationary([x, y, 0.0], name=name)
        for (x, y), name in zip(points[:, :2], sc.targets.names, strict=True)
    )
    return replace(sc, targets=TargetScript(paths))


def run_task(task: RunTask) -> dict[str, Any]:
    """Run one task to its row; never raises (an error is the row's ``error``).

    Returns ``{"row": {...}, "metrics": dict | None}``: the row has ``run_id``, ``group``,
    ``seed``, the parameters, ``HEADLINE``, ``task_wall_s``, ``worker`` and ``error``.
    """
    t0 = time.perf_counter()
    row: dict[str, Any] = {"run_id": task.run_id, "group": task.group, "seed": task.seed}
    row.update({k: _show(v) for k, v in task.params})
    metrics = None
    try:
        from uavgent.run.mission import Mission
        from uavgent.run.scenario import parse_scenario

        data = dict(task.data, seed=int(task.seed))
        sc = parse_scenario(data, task.src)
        if task.variation is Variation.TARGETS_IN_REGION:
            sc = _targets_in_region(sc, task.seed)
        metrics = Mission(sc).run().metrics
        row.update(headline(metrics))
        row["error"] = ""
    except Exception as exc:  # a failed run is a row, not a failed sweep
        row.update(dict.fromkeys(HEADLINE))
        last = traceback.extract_tb(exc.__traceback__)[-1:]
        where = f" ({Path(last[0].filename).name}:{last[0].lineno})" if last else ""
        row["error"] = f"{type(exc).__name__}: {exc}"[:300].replace("\n", " ") + where
    row["task_wall_s"] = round(time.perf_counter() - t0, 4)
    row["worker"] = f"{os.uname().nodename}:{os.getpid()}"
    return {"row": row, "metrics": metrics}


# ----------------------------------------------------------------------------- engines
ProgressFn = Callable[[int, int, dict], None]


@dataclass(frozen=True)
class EngineRun:
    """What an engine returned: results in task order, and its timings (s)."""

    results: list[dict]
    engine: Engine
    workers: int
    startup_s: float
    run_s: float
    address: str | None


def default_workers() -> int:
    """Cores of this machine (the workers of a local cluster)."""
    return max(1, len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else 1)


def _need(module: str, engine: Engine) -> None:
    import importlib.util

    if importlib.util.find_spec(module) is None:
        raise SweepError(f"--engine {engine.value} needs {module}: pip install 'uavgent[sweeps]'")


def _run_local(tasks, progress) -> list[dict]:
    out = []
    for n, task in enumerate(tasks, 1):
        out.append(run_task(task))
        progress(n, len(tasks), out[-1]["row"])
    return out


def _run_dask(tasks, workers, address, progress) -> tuple[list[dict], float, str]:
    _need("distributed", Engine.DASK)
    from dask.distributed import Client, LocalCluster, as_completed

    t0 = time.perf_counter()
    cluster = None
    try:
        if address:
            client = Client(address, timeout="30s")
        else:
            cluster = LocalCluster(
                n_workers=workers,
                threads_per_worker=1,
                processes=True,
                dashboard_address=None,
                silence_logs=40,
            )
            client = Client(cluster)
    except (OSError, TimeoutError, ValueError) as exc:
        raise SweepError(f"--engine dask: cannot reach the scheduler: {exc}") from exc
    startup = time.perf_counter() - t0
    where = client.scheduler.address
    try:
        futures = client.map(run_task, tasks, pure=False)
        index = {f.key: k for k, f in enumerate(futures)}
        out: list[dict | None] = [None] * len(tasks)
        for n, fut in enumerate(as_completed(futures), 1):
            k = index[fut.key]
            try:
                out[k] = fut.result()
            except Exception as exc:  # the worker died: still a row
                out[k] = _lost(tasks[k], exc)
            progress(n, len(tasks), out[k]["row"])
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    return out, startup, where


def _run_ray(tasks, workers, address, progress) -> tuple[list[dict], float, str]:
    _need("ray", Engine.RAY)
    os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")
    import ray

    t0 = time.perf_counter()
    started = False
    try:
        if address:
            ray.init(address=address, log_to_driver=False)
        else:
            ray.init(
                num_cpus=workers,
                include_dashboard=False,
                log_to_driver=False,
                configure_logging=False,
            )
            started = True
    except (ConnectionError, RuntimeError, ValueError) as exc:
        raise SweepError(f"--engine ray: cannot start or reach the cluster: {exc}") from exc
    startup = time.perf_counter() - t0
    where = address or "local"
    try:
        remote = ray.remote(num_cpus=1, max_retries=0)(run_task)
        refs = [remote.remote(t) for t in tasks]
        index = {r: k for k, r in enumerate(refs)}
        out: list[dict | None] = [None] * len(tasks)
        pending, n = list(refs), 0
        while pending:
            done, pending = ray.wait(pending, num_returns=1)
            for ref in done:
                k, n = index[ref], n + 1
                try:
                    out[k] = ray.get(ref)
                except Exception as exc:  # the worker died: still a row
                    out[k] = _lost(tasks[k], exc)
                progress(n, len(tasks), out[k]["row"])
    finally:
        if started:
            ray.shutdown()
    return out, startup, where


def _lost(task: RunTask, exc: BaseException) -> dict:
    row: dict[str, Any] = {"run_id": task.run_id, "group": task.group, "seed": task.seed}
    row.update({k: _show(v) for k, v in task.params})
    row.update(dict.fromkeys(HEADLINE))
    row.update(
        error=f"worker lost: {type(exc).__name__}: {exc}"[:300].replace("\n", " "),
        task_wall_s=None,
        worker="",
    )
    return {"row": row, "metrics": None}


def execute(
    tasks: Sequence[RunTask],
    engine: Engine | str = DEFAULT_ENGINE,
    *,
    workers: int | None = None,
    address: str | None = None,
    progress: ProgressFn | None = None,
) -> EngineRun:
    """Run ``tasks`` on ``engine`` (a local cluster of ``workers`` processes, or the cluster
    at ``address``); results in task order."""
    try:
        engine = Engine(engine)
    except ValueError:
        valid = ", ".join(e.value for e in Engine)
        raise SweepError(f"--engine must be one of {valid}, not {engine!r}") from None
    if workers is not None and workers < 1:
        raise SweepError(f"--workers must be >= 1, got {workers}")
    if address and engine is Engine.LOCAL:
        raise SweepError("--address needs --engine ray or dask")
    workers = 1 if engine is Engine.LOCAL else workers or default_workers()
    progress = progress or (lambda n, total, row: None)
    t0 = time.perf_counter()
    if engine is Engine.LOCAL:
        results, startup, where = _run_local(tasks, progress), 0.0, None
    elif engine is Engine.DASK:
        results, startup, where = _run_dask(tasks, workers, address, progress)
    else:
        results, startup, where = _run_ray(tasks, workers, address, progress)
    total = time.perf_counter() - t0
    return EngineRun(results, engine, workers, startup, total - startup, where)


def run_sweep(
    spec: SweepSpec,
    out: str | Path,
    engine: Engine | str = DEFAULT_ENGINE,
    *,
    workers: int | None = None,
    address: str | None = None,
    progress: ProgressFn | None = None,
    plots: bool = True,
) -> dict:
    """Run ``spec`` on ``engine`` and write ``results.csv``, ``runs.jsonl``, ``summary.json``,
    the plots and ``report.html`` to ``out``; returns the summary."""
    from uavgent.run.sweep_report import write_outputs

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    wall0 = time.perf_counter()
    tasks = spec.tasks()
    er = execute(tasks, engine, workers=workers, address=address, progress=progress)
    return write_outputs(spec, er, out, time.perf_counter() - wall0, plots=plots)

"""Ray vs Dask distributed (vs in-process) for sweeps on this machine (decision 027).

For each engine: start-up (cluster up and ready), the first task (a worker importing
uavgent and running a 1 s sar-1), per-task overhead (no-op tasks, after warm-up), and the
total wall time of a 20-seed sar-1 sweep through :func:`uavgent.run.sweep.run_sweep`.

Usage: python benchmarks/sweep_engines.py [--seeds 20] [--noop 200] [--json]
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import tempfile
import time

os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")

from uavgent.run.sweep import Engine, SweepSpec, default_workers, run_sweep, run_task


def noop(x: int) -> int:
    return x


def _one_second_task():
    spec = SweepSpec.build("sar-1", 1, ["duration=1.0"])
    return spec.tasks()[0]


def measure_dask(n_noop: int, workers: int) -> dict:
    from dask.distributed import Client, LocalCluster

    t0 = time.perf_counter()
    cluster = LocalCluster(
        n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None,
        silence_logs=40,
    )  # fmt: skip
    client = Client(cluster)
    client.wait_for_workers(workers)
    startup = time.perf_counter() - t0
    task = _one_second_task()
    t0 = time.perf_counter()
    client.gather(client.map(run_task, [task] * workers, pure=False))
    first = time.perf_counter() - t0
    client.gather(client.map(noop, range(50), pure=False))
    t0 = time.perf_counter()
    client.gather(client.map(noop, range(n_noop), pure=False))
    per_task = (time.perf_counter() - t0) / n_noop
    t0 = time.perf_counter()
    client.close()
    cluster.close()
    return {
        "startup_s": startup,
        "first_task_s": first,
        "per_task_ms": 1e3 * per_task,
        "shutdown_s": time.perf_counter() - t0,
    }


def measure_ray(n_noop: int, workers: int) -> dict:
    import ray

    t0 = time.perf_counter()
    ray.init(num_cpus=workers, include_dashboard=False, log_to_driver=False,
             configure_logging=False)  # fmt: skip
    startup = time.perf_counter() - t0
    rt = ray.remote(num_cpus=1)(run_task)
    rn = ray.remote(num_cpus=1)(noop)
    task = _one_second_task()
    t0 = time.perf_counter()
    ray.get([rt.remote(task) for _ in range(workers)])
    first = time.perf_counter() - t0
    ray.get([rn.remote(i) for i in range(50)])
    t0 = time.perf_counter()
    ray.get([rn.remote(i) for i in range(n_noop)])
    per_task = (time.perf_counter() - t0) / n_noop
    t0 = time.perf_counter()
    ray.shutdown()
    return {
        "startup_s": startup,
        "first_task_s": first,
        "per_task_ms": 1e3 * per_task,
        "shutdown_s": time.perf_counter() - t0,
    }


def sweep_total(engine: Engine, seeds: int, workers: int) -> dict:
    spec = SweepSpec.build("sar-1", seeds)
    with tempfile.TemporaryDirectory() as out:
        t0 = time.perf_counter()
        s = run_sweep(spec, out, engine, workers=workers, plots=False)
        total = time.perf_counter() - t0
    head = s["sweep"]
    return {
        "sweep_total_s": total,
        "sweep_engine_startup_s": head["engine_startup_s"],
        "sweep_runs_s": head["engine_run_s"],
        "failed": head["failed"],
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--seeds", type=int, default=20)
    ap.add_argument("--noop", type=int, default=200)
    ap.add_argument("--engines", default="dask,ray,local")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    workers = default_workers()
    rows = {}
    for name in args.engines.split(","):
        engine = Engine(name)
        row = {}
        if engine is Engine.DASK:
            row.update(measure_dask(args.noop, workers))
        elif engine is Engine.RAY:
            row.update(measure_ray(args.noop, workers))
        row.update(sweep_total(engine, args.seeds, workers))
        rows[name] = row
    machine = f"{platform.node()}, {os.cpu_count()} cores, Python {platform.python_version()}"
    if args.json:
        print(json.dumps({"machine": machine, "workers": workers, "engines": rows}, indent=2))
        return
    print(f"{machine}; {workers} workers; sar-1 x {args.seeds} seeds")
    cols = ("startup_s", "first_task_s", "per_task_ms", "shutdown_s", "sweep_total_s")
    print(f"{'engine':<7}" + "".join(f"{c:>15}" for c in cols))
    for name, row in rows.items():
        cells = "".join(f"{row[c]:>15.3f}" if c in row else f"{'-':>15}" for c in cols)
        print(f"{name:<7}{cells}")


if __name__ == "__main__":
    main()

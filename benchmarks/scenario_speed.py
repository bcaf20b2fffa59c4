"""Speed of the six paper scenarios: sim seconds per wall second, fast path vs general path.

Each scenario runs as a new process, exactly as a user would (``uavgent run S --out DIR
--no-snapshots``), once with the compiled small-swarm step (the default) and once with the
general path forced (``UAVGENT_FAST_STEP=0``), both in this same run of the benchmark; the
best of ``--repeat`` runs of each is kept (other jobs may share the machine).  Per scenario:
drones, sim seconds, steps, ``Mission.run`` wall seconds (``wall_time_s`` of metrics.json),
sim s per wall s (= × real time), the whole-process wall seconds (start-up and imports
included) and the fast/general ratio.  Every fast run's metrics, events and trajectory must
equal the general run's (wall-clock fields aside): the benchmark says so, or stops.

Usage: python benchmarks/scenario_speed.py [--scenarios police-chase-1 ...] [--repeat 3]
       [--json]
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from uavgent.run.scenario import load_scenario

SCENARIOS = ("police-chase-1", "police-chase-2", "police-chase-3", "sar-1", "sar-2", "sar-3")
_RUN = "import sys; from uavgent.cli import app; sys.argv[0] = 'uavgent'; app()"


def _strip(x):
    """Metrics / event data without the wall-clock fields (they differ run to run)."""
    if isinstance(x, dict):
        return {k: _strip(v) for k, v in x.items() if "wall" not in k and "latency" not in k}
    if isinstance(x, list):
        return [_strip(v) for v in x]
    return x


def run_once(scenario: str, fast: bool, out: Path) -> dict:
    """One ``uavgent run`` in a new process; its metrics and the process's wall time (s)."""
    env = dict(os.environ, **{"UAVGENT_FAST_STEP": "1" if fast else "0"})
    t0 = time.perf_counter()
    subprocess.run(
        [sys.executable, "-c", _RUN, "run", scenario, "--out", str(out), "--no-snapshots"],
        env=env,
        check=True,
        stdout=subprocess.DEVNULL,
    )
    wall = time.perf_counter() - t0
    metrics = json.loads((out / "metrics.json").read_text())
    return {"process_s": wall, "run_s": float(metrics["wall_time_s"]), "metrics": metrics}


def _same_run(a: Path, b: Path) -> float:
    """Max |deviation| (m) of the trajectories; raises if metrics or events differ."""
    ma, mb = (_strip(json.loads((d / "metrics.json").read_text())) for d in (a, b))
    if ma != mb:
        raise SystemExit(f"metrics differ between {a} and {b}")
    ea, eb = (
        [_strip(json.loads(line)) for line in (d / "events.jsonl").read_text().splitlines()]
        for d in (a, b)
    )
    if ea != eb:
        raise SystemExit(f"events differ between {a} and {b}")
    ta, tb = np.load(a / "trajectory.npz"), np.load(b / "trajectory.npz")
    dev = 0.0
    for k in ta.files:
        x, y = ta[k], tb[k]
        if x.shape != y.shape:
            raise SystemExit(f"trajectory array {k} differs in shape")
        if x.dtype.kind == "f":
            m = np.isfinite(x)
            dev = max(dev, float(np.max(np.abs(x[m] - y[m]), initial=0.0)))
        elif not np.array_equal(x, y):
            raise SystemExit(f"trajectory array {k} differs")
    return dev


def measure(scenario: str, repeat: int, root: Path) -> dict:
    """Best of ``repeat`` runs of each path for ``scenario``."""
    best: dict[bool, dict] = {}
    for _ in range(repeat):
        for fast in (True, False):
            out = root / f"{scenario}-{'fast' if fast else 'general'}"
            r = run_once(scenario, fast, out)
            old = best.get(fast)
            best[fast] = {
                "run_s": min(r["run_s"], old["run_s"]) if old else r["run_s"],
                "process_s": min(r["process_s"], old["process_s"]) if old else r["process_s"],
                "metrics": r["metrics"],
            }
    dev = _same_run(root / f"{scenario}-fast", root / f"{scenario}-general")
    m = best[True]["metrics"]
    sim = float(m["sim_duration_s"])
    f, g = best[True], best[False]
    return {
        "scenario": scenario,
        "drones": int(m["drones"]),
        "sim_s": sim,
        "steps": round(sim / load_scenario(scenario).inner.dt),
        "fast_run_s": f["run_s"],
        "fast_x_real_time": sim / f["run_s"],
        "fast_process_s": f["process_s"],
        "fast_process_x_real_time": sim / f["process_s"],
        "general_run_s": g["run_s"],
        "general_x_real_time": sim / g["run_s"],
        "general_process_s": g["process_s"],
        "run_ratio": g["run_s"] / f["run_s"],
        "max_deviation_m": dev,
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--scenarios", nargs="+", default=list(SCENARIOS))
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        rows = [measure(s, args.repeat, Path(tmp)) for s in args.scenarios]
    if args.json:
        print(json.dumps(rows, indent=2))
        return
    print(
        f"best of {args.repeat}, {os.cpu_count()} cores; fast = compiled small-swarm step, "
        "general = UAVGENT_FAST_STEP=0, same run"
    )
    print(
        "| scenario | drones | sim s | steps | Mission.run s | sim s / wall s | whole process s "
        "| general Mission.run s | fast / general | max deviation m |"
    )
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for r in rows:
        print(
            f"| {r['scenario']} | {r['drones']} | {r['sim_s']:.0f} | {r['steps']} "
            f"| {r['fast_run_s']:.3f} | **{r['fast_x_real_time']:.0f}** "
            f"| {r['fast_process_s']:.2f} ({r['fast_process_x_real_time']:.0f}×) "
            f"| {r['general_run_s']:.3f} ({r['general_x_real_time']:.0f}×) "
            f"| {r['run_ratio']:.1f}× | {r['max_deviation_m']:.2g} |"
        )


if __name__ == "__main__":
    main()

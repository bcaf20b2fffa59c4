"""Speed of the six paper scenarios: sim seconds per wall second, fast path vs general path.

Each scenario runs as a new process, exactly as a user would (``uavgent run S --out DIR
--no-snapshots``), once with the compiled small-swarm step (the default) and once with the
general path forced (``UAVGENT_FAST_STEP=0``), both in this same run of the benchmark; the
best of ``--repeat`` runs of each is kept (other jobs may share the machine).  Per scenario:
drones, sim seconds, steps, ``Mission.run`` wall seconds (``wall_time_s`` of metrics.json: the
clock loop, without the one-time set-up of ``Mission.__init__`` -- compiled kernels loaded, the
rule interpreter's grammar and dictionaries -- and without the run metrics), sim s per wall s
(= × real time), the whole-process wall seconds (start-up, imports and set-up included) and the
fast/general ratio.  Every fast run's metrics, events and trajectory must
equal the general run's (wall-clock fields aside): the benchmark says so, or stops.

``--before DIR`` adds a third column: the same runs on another checkout of the package (e.g.
``git archive <commit> | tar -x -C DIR``), put first on ``PYTHONPATH``, same interpreter.

Usage: python benchmarks/scenario_speed.py [--scenarios police-chase-1 ...] [--repeat 3]
       [--before DIR] [--json]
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


def run_once(scenario: str, fast: bool, out: Path, tree: Path | None = None) -> dict:
    """One ``uavgent run`` in a new process (on the package in ``tree`` when given); its
    metrics and the process's wall time (s)."""
    env = dict(os.environ, **{"UAVGENT_FAST_STEP": "1" if fast else "0"})
    if tree is not None:
        env["PYTHONPATH"] = os.pathsep.join([str(tree), env.get("PYTHONPATH", "")])
    t0 = time.perf_counter()
    subprocess.run(
        [sys.executable, "-c", _RUN, "run", scenario, "--out", str(out), "--no-snapshots"],
        env=env,
        check=True,
        stdout=subprocess.DEVNULL,
        cwd=tree,  # `python -c` puts the working directory first on sys.path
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


def measure(scenario: str, repeat: int, root: Path, before: Path | None = None) -> dict:
    """Best of ``repeat`` runs of each path (and of the ``before`` tree) for ``scenario``."""
    best: dict[str, dict] = {}
    modes = ["fast", "general"] + (["before"] if before is not None else [])
    for _ in range(repeat):
        for mode in modes:
            out = root / f"{scenario}-{mode}"
            r = run_once(scenario, mode != "general", out, before if mode == "before" else None)
            old = best.get(mode)
            best[mode] = {
                "run_s": min(r["run_s"], old["run_s"]) if old else r["run_s"],
                "process_s": min(r["process_s"], old["process_s"]) if old else r["process_s"],
                "metrics": r["metrics"],
            }
    dev = _same_run(root / f"{scenario}-fast", root / f"{scenario}-general")
    if before is not None:
        dev = max(dev, _same_run(root / f"{scenario}-fast", root / f"{scenario}-before"))
    m = best["fast"]["metrics"]
    sim = float(m["sim_duration_s"])
    f, g = best["fast"], best["general"]
    b = best.get("before")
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
        "before_run_s": None if b is None else b["run_s"],
        "before_process_s": None if b is None else b["process_s"],
        "max_deviation_m": dev,
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--scenarios", nargs="+", default=list(SCENARIOS))
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--before", type=Path, default=None, help="another checkout to compare")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    if args.before is not None and not (args.before / "uavgent" / "__init__.py").is_file():
        raise SystemExit(f"--before {args.before}: no uavgent package there")
    with tempfile.TemporaryDirectory() as tmp:
        rows = [measure(s, args.repeat, Path(tmp), args.before) for s in args.scenarios]
    if args.json:
        print(json.dumps(rows, indent=2))
        return
    print(
        f"best of {args.repeat}, {os.cpu_count()} cores; fast = compiled small-swarm step, "
        "general = UAVGENT_FAST_STEP=0, same run"
    )
    extra = " before Mission.run s | before process s |" if args.before else ""
    print(
        "| scenario | drones | sim s | steps | Mission.run s | sim s / wall s | whole process s "
        f"| general Mission.run s | fast / general |{extra} max deviation m |"
    )
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|" + ("---:|---:|" if args.before else "")
          + "---:|")  # fmt: skip
    for r in rows:
        old = (
            f" {r['before_run_s']:.3f} ({r['sim_s'] / r['before_run_s']:.0f}×) "
            f"| {r['before_process_s']:.2f} |"
            if args.before
            else ""
        )
        print(
            f"| {r['scenario']} | {r['drones']} | {r['sim_s']:.0f} | {r['steps']} "
            f"| {r['fast_run_s']:.3f} | **{r['fast_x_real_time']:.0f}** "
            f"| {r['fast_process_s']:.2f} ({r['fast_process_x_real_time']:.0f}×) "
            f"| {r['general_run_s']:.3f} ({r['general_x_real_time']:.0f}×) "
            f"| {r['run_ratio']:.1f}× |{old} {r['max_deviation_m']:.2g} |"
        )


if __name__ == "__main__":
    main()

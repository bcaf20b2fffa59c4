"""Coverage waypoints vs random waypoints: time to detection over many seeds, as a sweep.

Each seed draws the person uniformly in the scenario's first region (``--vary
targets-in-region``) and searches for 400 s without expanding the region, once per strategy;
the runs go to the sweep engine (``uavgent sweep``'s, Dask by default).  Each seed also draws
the drone starts and gusts (the loop this replaced kept seed 0's; decision 028).
Equivalent to::

    uavgent sweep sar-1 --seeds 50 --vary targets-in-region --out runs/search-sweep \\
        --param search.strategy=coverage,random --param search.max_expansions=0 \\
        --param duration=400

Usage: python benchmarks/search.py [--seeds 50] [--scenario sar-1] [--engine dask]
       [--out runs/search-sweep] [--json]
"""

from __future__ import annotations

import argparse
import json

from uavgent.run.sweep import DEFAULT_ENGINE, SweepSpec, Variation, run_sweep

STRATEGIES = ("coverage", "random")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--seeds", type=int, default=50)
    ap.add_argument("--scenario", default="sar-1")
    ap.add_argument("--engine", default=DEFAULT_ENGINE.value)
    ap.add_argument("--workers", type=int, default=None)
    ap.add_argument("--out", default="runs/search-sweep")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    spec = SweepSpec.build(
        args.scenario,
        args.seeds,
        [
            ("search.strategy", STRATEGIES),
            ("search.max_expansions", (0,)),
            ("duration", (400.0,)),
        ],
        Variation.TARGETS_IN_REGION,
    )
    summary = run_sweep(spec, args.out, args.engine, workers=args.workers)
    rows = []
    for strategy in STRATEGIES:
        group = next(g for k, g in summary["groups"].items() if f"={strategy}," in k)
        t = group["metrics"].get("time_to_detection_s", {"n": 0})
        rows.append(
            {
                "strategy": strategy,
                "seeds": args.seeds,
                "detected": group.get("detected", 0),
                "failed": group["failed"],
                "mean_s": t.get("mean"),
                "ci_s": t.get("ci"),
                "median_s": t.get("median"),
                "p90_s": t.get("p90"),
                "max_s": t.get("max"),
            }
        )
    speedup = rows[1]["median_s"] / rows[0]["median_s"]
    mean_speedup = rows[1]["mean_s"] / rows[0]["mean_s"]
    head = summary["sweep"]
    if args.json:
        out = {"rows": rows, "median_speedup": speedup, "mean_speedup": mean_speedup}
        print(json.dumps(out | {"sweep": head}, indent=2))
        return
    print(
        f"{args.scenario}: time to detection over {args.seeds} seeds (person uniform in the "
        f"region; detected runs), {head['engine']} with {head['workers']} workers, "
        f"{head['wall_time_s']:.1f} s"
    )
    print(f"{'strategy':<10} {'found':>6} {'mean s':>8} {'median s':>9} {'p90 s':>8} {'max s':>8}")
    for r in rows:
        print(
            f"{r['strategy']:<10} {r['detected']:>6} {r['mean_s']:>8.1f} {r['median_s']:>9.1f}"
            f" {r['p90_s']:>8.1f} {r['max_s']:>8.1f}"
        )
    print(f"coverage is {mean_speedup:.2f}x faster on average, {speedup:.2f}x at the median")
    print(f"report: {args.out}/report.html")


if __name__ == "__main__":
    main()

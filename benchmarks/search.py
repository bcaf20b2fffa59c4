"""Coverage waypoints vs random waypoints: time to detection over many seeds.

Usage: python benchmarks/search.py [--seeds 50] [--scenario sar-1] [--json]
"""

from __future__ import annotations

import argparse
import json

import numpy as np

from uavgent.run.experiments import detection_times


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--seeds", type=int, default=50)
    ap.add_argument("--scenario", default="sar-1")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    seeds = range(args.seeds)
    rows = []
    for strategy in ("coverage", "random"):
        t = detection_times(args.scenario, strategy, seeds)
        found = np.isfinite(t)
        rows.append(
            {
                "strategy": strategy,
                "seeds": args.seeds,
                "detected": int(found.sum()),
                "mean_s": float(np.mean(t[found])) if found.any() else None,
                "median_s": float(np.median(t)),
                "p90_s": float(np.percentile(t, 90)),
                "max_s": float(np.max(t)),
            }
        )
    speedup = rows[1]["median_s"] / rows[0]["median_s"]
    mean_speedup = rows[1]["mean_s"] / rows[0]["mean_s"]
    if args.json:
        print(
            json.dumps(
                {"rows": rows, "median_speedup": speedup, "mean_speedup": mean_speedup}, indent=2
            )
        )
        return
    print(
        f"{args.scenario}: time to detection over {args.seeds} seeds (person uniform in the region)"
    )
    print(f"{'strategy':<10} {'found':>6} {'mean s':>8} {'median s':>9} {'p90 s':>8} {'max s':>8}")
    for r in rows:
        print(
            f"{r['strategy']:<10} {r['detected']:>6} {r['mean_s']:>8.1f} {r['median_s']:>9.1f}"
            f" {r['p90_s']:>8.1f} {r['max_s']:>8.1f}"
        )
    print(f"coverage is {mean_speedup:.2f}x faster on average, {speedup:.2f}x at the median")


if __name__ == "__main__":
    main()

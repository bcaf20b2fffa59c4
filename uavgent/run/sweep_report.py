"""What a sweep writes: ``results.csv``, ``runs.jsonl``, ``summary.json``, PNG plots and a
one-page ``report.html`` (self-contained: styles and images inline, nothing fetched)."""

from __future__ import annotations

import base64
import csv
import html
import json
import math
import os
import platform
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from uavgent.run.sweep import EngineRun, SweepSpec

__all__ = ["describe", "summarise", "write_outputs"]

SUMMARY_METRICS = (
    "time_to_detection_s",
    "waypoint_reassignments",
    "expansions",
    "coverage_final",
    "formation_rmse_m",
    "centroid_error_m",
    "min_separation_m",
    "safety_interventions",
    "bound_ratio",
    "corrections",
    "wall_time_s",
)
"""Metrics summarised per group (numbers; a missing value -- no detection -- is left out and
counted)."""

PLOTTED = (
    "time_to_detection_s",
    "formation_rmse_m",
    "min_separation_m",
    "bound_ratio",
    "waypoint_reassignments",
    "wall_time_s",
)

CONFIDENCE = 0.95


def describe(values: Sequence[float], confidence: float = CONFIDENCE) -> dict[str, Any]:
    """n, mean, std, median, p90, min, max and the Student-t confidence interval of the mean.

    ``ci`` is None for fewer than two values; for equal values it is ``[mean, mean]``.

    Examples
    --------
    >>> d = describe([1.0, 2.0, 3.0, 4.0])
    >>> d["n"], d["mean"], d["median"], d["max"]
    (4, 2.5, 2.5, 4.0)
    >>> [round(x, 3) for x in d["ci"]]
    [0.446, 4.554]
    """
    from scipy import stats

    x = np.asarray([v for v in values if v is not None and math.isfinite(v)], dtype=float)
    n = int(x.size)
    if n == 0:
        return {"n": 0}
    mean = float(x.mean())
    out: dict[str, Any] = {
        "n": n,
        "mean": mean,
        "std": float(x.std(ddof=1)) if n > 1 else 0.0,
        "median": float(np.median(x)),
        "p90": float(np.percentile(x, 90)),
        "min": float(x.min()),
        "max": float(x.max()),
        "ci": None,
    }
    if n > 1:
        sem = float(stats.sem(x))
        if sem == 0.0:
            out["ci"] = [mean, mean]
        else:
            lo, hi = stats.t.interval(confidence, n - 1, loc=mean, scale=sem)
            out["ci"] = [float(lo), float(hi)]
    return out


def _number(v: Any) -> float | None:
    if isinstance(v, bool) or v is None:
        return None
    if isinstance(v, int | float) and math.isfinite(v):
        return float(v)
    return None


def summarise(rows: Sequence[dict], groups: Sequence[str]) -> dict[str, dict]:
    """Per group (in ``groups`` order): runs, failures, detection rate and
    :func:`describe` of every ``SUMMARY_METRICS`` column."""
    out = {}
    for g in groups:
        mine = [r for r in rows if r["group"] == g]
        ok = [r for r in mine if not r.get("error")]
        entry: dict[str, Any] = {"runs": len(mine), "failed": len(mine) - len(ok)}
        searched = [r for r in ok if r.get("detected") is not None]
        if searched:
            entry["detected"] = sum(bool(r["detected"]) for r in searched)
            entry["detected_fraction"] = entry["detected"] / len(searched)
        entry["metrics"] = {}
        for m in SUMMARY_METRICS:
            vals = [_number(r.get(m)) for r in ok]
            present = [v for v in vals if v is not None]
            if present:
                d = describe(present)
                d["missing"] = len(ok) - len(present)
                entry["metrics"][m] = d
        out[g] = entry
    return out


# ----------------------------------------------------------------------------- files
def _write_csv(path: Path, rows: Sequence[dict], columns: Sequence[str]) -> None:
    with open(path, "w", newline="", encoding="utf-8") as f:
        w = csv.DictWriter(f, fieldnames=list(columns), extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow({k: ("" if r.get(k) is None else r.get(k)) for k in columns})


def _columns(spec: SweepSpec) -> list[str]:
    from uavgent.run.sweep import HEADLINE

    return [
        "run_id",
        "group",
        "seed",
        *(k for k, _ in spec.params),
        *HEADLINE,
        "task_wall_s",
        "worker",
        "error",
    ]


def _plot_distributions(path: Path, rows: Sequence[dict], groups: Sequence[str]) -> Path | None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ok = [r for r in rows if not r.get("error")]
    shown = [m for m in PLOTTED if any(_number(r.get(m)) is not None for r in ok)]
    if not shown:
        return None
    cols = min(3, len(shown))
    nrows = math.ceil(len(shown) / cols)
    fig, axes = plt.subplots(nrows, cols, figsize=(4.2 * cols, 3.3 * nrows), squeeze=False)
    rng = np.random.default_rng(0)
    for ax, m in zip(axes.flat, shown, strict=False):
        data = [
            [v for r in ok if r["group"] == g and (v := _number(r.get(m))) is not None]
            for g in groups
        ]
        pos = [k for k, d in enumerate(data) if d]
        ax.boxplot([data[k] for k in pos], positions=pos, widths=0.5, showfliers=False)
        for k in pos:
            jitter = rng.uniform(-0.15, 0.15, len(data[k]))
            ax.scatter(k + jitter, data[k], s=10, alpha=0.6, zorder=3)
        ax.set_title(m, fontsize=9)
        ax.set_xticks(range(len(groups)))
        ax.set_xticklabels([_short(g) for g in groups], fontsize=7, rotation=15)
        ax.grid(alpha=0.3)
    for ax in list(axes.flat)[len(shown) :]:
        ax.axis("off")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def _plot_coverage(
    path: Path, rows: Sequence[dict], results: Sequence[dict], groups: Sequence[str]
) -> Path | None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    curves: dict[str, list[np.ndarray]] = {g: [] for g in groups}
    for row, res in zip(rows, results, strict=True):
        cov = ((res.get("metrics") or {}).get("search") or {}).get("coverage") or []
        if cov:
            curves[row["group"]].append(np.asarray(cov, dtype=float))
    if not any(curves.values()):
        return None
    fig, ax = plt.subplots(figsize=(7.0, 4.2))
    colours = plt.get_cmap("tab10").colors
    for k, g in enumerate(groups):
        col = colours[k % len(colours)]
        for n, c in enumerate(curves[g]):
            ax.plot(c[:, 0], 100 * c[:, 1], color=col, alpha=0.4, lw=0.9,
                    label=_short(g) if n == 0 else None)  # fmt: skip
    ax.set_xlabel("sim time (s)")
    ax.set_ylabel("area cleared (%)")
    ax.set_title("search coverage per run (at each check, until detection)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def _short(group: str) -> str:
    return group if len(group) <= 40 else group[:37] + "..."


def _fmt(v: Any) -> str:
    if v is None:
        return "-"
    if isinstance(v, float):
        return f"{v:.4g}"
    return html.escape(str(v))


_CSS = """
body{font-family:system-ui,sans-serif;margin:1.5em auto;max-width:70em;color:#222}
h1{font-size:1.4em}h2{font-size:1.1em;margin-top:1.5em}
table{border-collapse:collapse;font-size:.85em;margin:.5em 0}
td,th{border:1px solid #ccc;padding:.2em .5em;text-align:right}
th{background:#f0f0f0}td.l,th.l{text-align:left}
img{max-width:100%}.err{color:#b00}
"""


def _report_html(summary: dict, images: Sequence[Path], failed: Sequence[dict]) -> str:
    e = html.escape
    head = summary["sweep"]
    parts = [
        "<!doctype html><html><head><meta charset='utf-8'>",
        f"<title>uavgent sweep: {e(head['scenario'])}</title><style>{_CSS}</style></head><body>",
        f"<h1>Sweep of {e(head['scenario'])}: {head['runs']} runs</h1>",
        "<p>",
        f"{len(head['seeds'])} seeds ({head['seeds'][0]}&ndash;{head['seeds'][-1]}), "
        f"{len(summary['groups'])} parameter combination(s), variation "
        f"<code>{e(head['variation'])}</code>; engine <b>{e(head['engine'])}</b> with "
        f"{head['workers']} workers ({e(str(head['address']))}); start-up "
        f"{head['engine_startup_s']:.2f} s, runs {head['engine_run_s']:.2f} s, "
        f"total {head['wall_time_s']:.2f} s; {head['failed']} failed. "
        f"Confidence intervals: {int(100 * CONFIDENCE)} % Student-t of the mean.</p>",
    ]
    for g, entry in summary["groups"].items():
        det = ""
        if "detected" in entry:
            det = f", detected {entry['detected']}/{entry['runs'] - entry['failed']}"
        parts.append(f"<h2>{e(g)}</h2><p>{entry['runs']} runs, {entry['failed']} failed{det}</p>")
        parts.append(
            "<table><tr><th class='l'>metric</th><th>n</th><th>mean</th><th>CI low</th>"
            "<th>CI high</th><th>median</th><th>p90</th><th>max</th></tr>"
        )
        for m, d in entry["metrics"].items():
            ci = d.get("ci") or [None, None]
            parts.append(
                f"<tr><td class='l'>{e(m)}</td><td>{d['n']}</td><td>{_fmt(d['mean'])}</td>"
                f"<td>{_fmt(ci[0])}</td><td>{_fmt(ci[1])}</td><td>{_fmt(d['median'])}</td>"
                f"<td>{_fmt(d['p90'])}</td><td>{_fmt(d['max'])}</td></tr>"
            )
        parts.append("</table>")
    for img in images:
        data = base64.b64encode(img.read_bytes()).decode()
        parts.append(
            f"<h2>{e(img.stem)}</h2><img alt='{e(img.stem)}' src='data:image/png;base64,{data}'>"
        )
    if failed:
        parts.append(
            "<h2>Failed runs</h2><table><tr><th class='l'>run</th><th class='l'>error</th></tr>"
        )
        for r in failed:
            parts.append(
                f"<tr><td class='l'>{e(r['run_id'])}</td>"
                f"<td class='l err'>{e(r['error'])}</td></tr>"
            )
        parts.append("</table>")
    parts.append("<p>Files: results.csv, runs.jsonl, summary.json.</p></body></html>")
    return "\n".join(parts)


def write_outputs(
    spec: SweepSpec, er: EngineRun, out: Path, wall: float, *, plots: bool = True
) -> dict:
    """Write every output of a finished sweep to ``out``; returns the summary dict."""
    rows = [r["row"] for r in er.results]
    groups = list(dict.fromkeys(r["group"] for r in rows))
    _write_csv(out / "results.csv", rows, _columns(spec))
    with open(out / "runs.jsonl", "w", encoding="utf-8") as f:
        for r in er.results:
            f.write(json.dumps({"run_id": r["row"]["run_id"], "metrics": r["metrics"]}) + "\n")
    failed = [r for r in rows if r.get("error")]
    summary = {
        "sweep": {
            "scenario": spec.scenario,
            "seeds": list(spec.seeds),
            "params": {k: list(v) for k, v in spec.params},
            "variation": spec.variation.value,
            "runs": len(rows),
            "failed": len(failed),
            "engine": er.engine.value,
            "workers": er.workers,
            "address": er.address,
            "engine_startup_s": round(er.startup_s, 3),
            "engine_run_s": round(er.run_s, 3),
            "wall_time_s": round(wall, 3),
            "machine": (
                f"{platform.node()}: {os.cpu_count()} cores, {platform.machine()}, "
                f"Python {platform.python_version()}"
            ),
        },
        "groups": summarise(rows, groups),
    }
    (out / "summary.json").write_text(json.dumps(summary, indent=2, allow_nan=False))
    images = []
    if plots:
        for p in (
            _plot_distributions(out / "distributions.png", rows, groups),
            _plot_coverage(out / "coverage.png", rows, er.results, groups),
        ):
            if p is not None:
                images.append(p)
    summary["files"] = (
        ["results.csv", "runs.jsonl", "summary.json"] + [p.name for p in images] + ["report.html"]
    )
    (out / "summary.json").write_text(json.dumps(summary, indent=2, allow_nan=False))
    (out / "report.html").write_text(_report_html(summary, images, failed), encoding="utf-8")
    return summary

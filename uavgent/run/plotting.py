"""Paper-style 3-D snapshots of a run (matplotlib, headless)."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

__all__ = ["save_snapshot", "save_snapshots", "save_theory_plot"]

_COLOURS = plt.get_cmap("tab10").colors


def _colour(label: int):
    if label < 0:
        return (0.2, 0.4, 0.9)
    return _COLOURS[int(label) % len(_COLOURS)]


def save_snapshot(
    path: str | Path,
    drone_positions: np.ndarray,
    target_positions: np.ndarray,
    labels: np.ndarray,
    title: str,
    *,
    target_names: tuple[str, ...] = (),
    region_outline: np.ndarray | None = None,
    focus: np.ndarray | None = None,
    half_width: float | None = None,
) -> Path:
    """Write one 3-D snapshot PNG.

    Parameters
    ----------
    drone_positions : (Na, 3) float, metres
    target_positions : (Nb, 3) float, metres
    labels : (Na,) int
        Colour label per drone (the target a drone follows).
    region_outline : (K, 2) float, metres, optional
        Closed outline of the search region to draw on the ground.
    focus : (3,) float, optional
        Centre of the view; the swarm centroid by default.
    half_width : float, optional
        Half width of the view (m); fitted to drones and targets by default.
    """
    fig = plt.figure(figsize=(6.4, 5.2), dpi=110)
    ax = fig.add_subplot(projection="3d")
    p = np.asarray(drone_positions)
    q = np.asarray(target_positions)
    cols = [_colour(int(lab)) for lab in labels]
    ax.scatter(p[:, 0], p[:, 1], p[:, 2], c=cols, s=22, depthshade=False, label="drones")
    for k in range(q.shape[0]):
        name = target_names[k] if k < len(target_names) else f"target{k + 1}"
        person = "person" in name
        ax.scatter(
            q[k, 0],
            q[k, 1],
            q[k, 2],
            marker="o" if person else "s",
            s=60,
            c=[(0.1, 0.7, 0.2)] if person else [_colour(k)],
            edgecolors="k",
        )
        ax.text(q[k, 0], q[k, 1], q[k, 2] - 1.5, name, fontsize=7)
    if region_outline is not None:
        o = np.vstack([region_outline, region_outline[:1]])
        ax.plot(o[:, 0], o[:, 1], np.zeros(len(o)), color=(0.1, 0.5, 0.1), lw=1.0)
    pts = np.vstack([p, q]) if q.size else p
    if region_outline is not None and focus is None:
        ground = np.column_stack([region_outline, np.zeros(len(region_outline))])
        pts = np.vstack([pts, ground])
    centre = pts.mean(axis=0) if focus is None else np.asarray(focus)
    hw = half_width or max(8.0, 0.55 * float(np.ptp(pts[:, :2], axis=0).max()) + 3.0)
    ax.set_xlim(centre[0] - hw, centre[0] + hw)
    ax.set_ylim(centre[1] - hw, centre[1] + hw)
    ax.set_zlim(0.0, max(15.0, float(p[:, 2].max()) + 3.0))
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_zlabel("z (m)")
    ax.set_title(title, fontsize=9)
    ax.view_init(elev=28, azim=-60)
    fig.tight_layout()
    path = Path(path)
    fig.savefig(path)
    plt.close(fig)
    return path


def save_snapshots(result, out_dir: str | Path, target_names: tuple[str, ...]) -> list[Path]:
    """One PNG per key moment of a :class:`~uavgent.run.mission.RunResult`, plus per-target views.

    Per-target close-ups are drawn for moments after the swarm split into several groups;
    search runs show the search region in force at that moment.
    """
    out = Path(out_dir)
    written = []
    times = result.times
    for n, (name, t) in enumerate(result.moments):
        k = int(np.argmin(np.abs(times - t)))
        p, q, lab = result.drone_positions[k], result.target_positions[k], result.labels[k]
        title = f"{result.scenario}: {name} (t = {times[k]:.1f} s)"
        region_outline = None
        for t_reg, outline in result.regions:
            if t_reg <= t + 1e-9:
                region_outline = outline
        written.append(
            save_snapshot(
                out / f"{n:02d}_{name}.png",
                p,
                q,
                lab,
                title,
                target_names=target_names,
                region_outline=region_outline,
            )
        )
        groups = sorted({int(v) for v in lab if 0 <= v < q.shape[0]})
        if len(groups) > 1 and name not in ("start",):
            for g in groups:
                tn = target_names[g] if g < len(target_names) else str(g)
                written.append(
                    save_snapshot(
                        out / f"{n:02d}_{name}_{tn}.png",
                        p,
                        q,
                        lab,
                        f"{result.scenario}: {name}, {tn} (t = {times[k]:.1f} s)",
                        target_names=target_names,
                        focus=q[g] + np.array([0, 0, 5.0]),
                        half_width=12.0,
                    )
                )
    return written


def save_theory_plot(
    path: str | Path, intervals: list[dict], periods: list[tuple[float, float]], title: str = ""
) -> Path:
    """Write the run's theory plot (PNG): per judged interval the measured ``||e(t_{k+1}^-)||``
    against the monitor's bound (and Theorem 1's continuous bound), and the checking period
    ``Δt`` chosen at each check over time.

    Parameters
    ----------
    intervals : list of dict
        :attr:`uavgent.theory.monitor.BoundMonitor.history` rows (``t0``, ``t1``,
        ``e_minus_m``, ``bound_m``, ``continuous_bound_m``; metres, seconds).
    periods : list of (t, Δt)
        Check times (s) and the period chosen there (s).
    """
    path = Path(path)
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(8, 6), sharex=True, constrained_layout=True)
    if intervals:
        t1 = np.array([r["t1"] for r in intervals])
        ax1.semilogy(t1, [r["bound_m"] for r in intervals], "v", color="tab:red", label="bound")
        ax1.semilogy(
            t1,
            [r["continuous_bound_m"] for r in intervals],
            "_",
            color="tab:gray",
            markersize=12,
            label="Theorem 1 (continuous)",
        )
        ax1.semilogy(
            t1, [max(r["e_minus_m"], 1e-12) for r in intervals], "o", label="measured ||e||"
        )
        ax1.legend(loc="best", fontsize=8)
    else:
        ax1.text(0.5, 0.5, "no judged interval", ha="center", transform=ax1.transAxes)
    ax1.set_ylabel("||e(t_{k+1}^-)|| (m)")
    ax1.set_title(title or "edge error against the bound, per judged interval")
    if periods:
        t, dt = np.array(periods, dtype=float).T
        ax2.step(t, dt, where="post")
        ax2.plot(t, dt, ".", color="tab:blue")
    ax2.set_xlabel("t (s)")
    ax2.set_ylabel("Δt (s)")
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path

"""``run.mp4``: the whole run as a top-down animation (matplotlib, encoded by ffmpeg).

Drones in their group colours, targets with their trails, the search region's outline and
the formation references, over the whole scene and in a close-up that follows each target
(the first three); the caption shows the sim time, the command in force and the
decision (and reason) of the latest supervision check.  H.264, yuv420p, ``fps`` frames per
second, ``speed`` sim seconds per video second.
"""

from __future__ import annotations

import shutil
import textwrap
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from uavgent.run.export.rundata import ExportError, RunData, group_colour

__all__ = ["VideoOptions", "caption", "find_ffmpeg", "video_times", "write_mp4"]


@dataclass(frozen=True)
class VideoOptions:
    """How the animation is timed and drawn.

    Attributes
    ----------
    fps : int
        Video frames per second.
    speed : float
        Sim seconds per video second (10: a 150 s run is a 15 s video).
    trail_s : float
        Length of the target trails (sim seconds).
    size_px : (int, int)
        Width and height of the video (even numbers, as yuv420p needs).
    close_up_m : float
        Half width of the close-up panels (m).
    """

    fps: int = 20
    speed: float = 10.0
    trail_s: float = 30.0
    size_px: tuple[int, int] = (960, 720)
    close_up_m: float = 15.0

    def __post_init__(self) -> None:
        if self.fps < 1 or not self.speed > 0 or self.trail_s < 0 or not self.close_up_m > 0:
            raise ValueError("fps must be >= 1, speed > 0, trail_s >= 0 and close_up_m > 0")
        if any(v <= 0 or v % 2 for v in self.size_px):
            raise ValueError(f"size_px must be positive even numbers, got {self.size_px}")


def video_times(run: RunData, opts: VideoOptions) -> np.ndarray:
    """Sim times (s) of the video frames: every ``speed / fps`` s from the first recorded
    frame to the last one, both included.  Shape (F,)."""
    t0, t1 = float(run.times[0]), float(run.times[-1])
    step = opts.speed / opts.fps
    n = int(np.floor((t1 - t0) / step + 1e-9)) + 1
    return t0 + step * np.arange(n)


def find_ffmpeg() -> str:
    """Path of an ffmpeg executable (Debian's ``ffmpeg`` or ``imageio-ffmpeg``'s)."""
    exe = shutil.which("ffmpeg")
    if exe:
        return exe
    try:
        import imageio_ffmpeg
    except ImportError:
        raise ExportError(
            "mp4 export needs ffmpeg: apt-get install ffmpeg (or pip install imageio-ffmpeg)"
        ) from None
    return imageio_ffmpeg.get_ffmpeg_exe()


def caption(run: RunData, t: float) -> str:
    """The caption at sim time ``t`` (s): time, the last command and the last check's
    decision and reason."""
    command, check, n_checks = None, None, 0
    for ev in run.events:
        if ev["t"] > t + 1e-9:
            break
        if ev["kind"] == "command":
            command = ev.get("text", "")
        elif ev["kind"] == "check":
            check, n_checks = ev, n_checks + 1
    lines = [f"{run.title}   t = {t:6.1f} s"]
    if command is not None:
        lines.append(textwrap.shorten(f"command: {command}", 110))
    if check is not None:
        decision = f"check {n_checks} (t = {check['t']:.1f} s): {check.get('decision', '?')}"
        lines.append(textwrap.shorten(f"{decision}: {check.get('reason', '')}", 110))
    else:
        lines.append("check: none yet")
    return "\n".join(lines)


def _limits(run: RunData) -> tuple[float, float, float, float]:
    pts = [run.drone_positions[..., :2].reshape(-1, 2)]
    if run.target_positions.size:
        pts.append(run.target_positions[..., :2].reshape(-1, 2))
    pts += [outline for _, outline in run.regions]
    xy = np.vstack(pts)
    lo, hi = xy.min(axis=0), xy.max(axis=0)
    centre, half = (lo + hi) / 2, max(10.0, 0.55 * float((hi - lo).max()))
    return centre[0] - half, centre[0] + half, centre[1] - half, centre[1] + half


CLOSE_UPS = 3
TARGET_RGB = (0.15, 0.15, 0.15)
"""At most this many close-up panels, one per target (the first ones)."""


class _Panel:
    """The artists of one map panel (overview or a close-up on one target)."""

    def __init__(self, ax, run: RunData, *, close_up: bool) -> None:
        self.ax, self.run = ax, run
        nb = len(run.target_names)
        ax.set_aspect("equal", adjustable="box")
        ax.grid(alpha=0.3)
        ax.tick_params(labelsize=7 if close_up else 8)
        self.refs = ax.scatter([], [], s=18 if close_up else 8, marker="x", alpha=0.5, zorder=2)
        self.drones = ax.scatter(
            [], [], s=40 if close_up else 14, edgecolors="k", linewidths=0.4, zorder=3
        )
        self.targets = ax.scatter(
            [], [], s=30 if close_up else 60, marker="s", c=[TARGET_RGB], alpha=0.8, zorder=4
        )
        self.trails = [ax.plot([], [], lw=1.0, color=TARGET_RGB, alpha=0.5)[0] for _ in range(nb)]
        self.names = [ax.text(0, 0, name, fontsize=8, zorder=5) for name in run.target_names]
        (self.region,) = ax.plot([], [], color=(0.1, 0.5, 0.1), lw=1.0, ls="--")

    def update(self, k: int, k0: int, t: float) -> None:
        """Draw frame ``k`` (trails from frame ``k0``) at sim time ``t`` (s)."""
        run = self.run
        p, q, lab = run.drone_positions[k], run.target_positions[k], run.labels[k]
        cols = [group_colour(int(g)) for g in lab]
        self.drones.set_offsets(p[:, :2])
        self.drones.set_facecolors(cols)
        if run.reference_positions is not None:
            self.refs.set_offsets(run.reference_positions[k][:, :2])
            self.refs.set_color(cols)
        if q.shape[0]:
            self.targets.set_offsets(q[:, :2])
            for j, (trail, name) in enumerate(zip(self.trails, self.names, strict=True)):
                trail.set_data(
                    run.target_positions[k0 : k + 1, j, 0], run.target_positions[k0 : k + 1, j, 1]
                )
                name.set_position((q[j, 0] + 1.0, q[j, 1] + 1.0))
        outline = run.region_at(t)
        if outline is not None and len(outline):
            ring = np.vstack([outline, outline[:1]])
            self.region.set_data(ring[:, 0], ring[:, 1])


def write_mp4(run: RunData, path: str | Path, opts: VideoOptions | None = None) -> Path:
    """Render ``run`` as an mp4 at ``path`` (overwritten); returns the path.

    Left: the whole scene (fixed view); right: a close-up (``close_up_m`` half width) that
    follows each of the first ``CLOSE_UPS`` targets, where the formations can be seen.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.animation import FFMpegWriter

    opts = opts or VideoOptions()
    path = Path(path)
    matplotlib.rcParams["animation.ffmpeg_path"] = find_ffmpeg()
    dpi = 100
    fig = plt.figure(figsize=(opts.size_px[0] / dpi, opts.size_px[1] / dpi), dpi=dpi)
    n_close = min(CLOSE_UPS, len(run.target_names))
    width = 0.6 if n_close else 0.88
    overview = fig.add_axes((0.07, 0.07, width, 0.74))
    x0, x1, y0, y1 = _limits(run)
    overview.set_xlim(x0, x1)
    overview.set_ylim(y0, y1)
    overview.set_xlabel("east x (m)")
    overview.set_ylabel("north y (m)")
    panels = [_Panel(overview, run, close_up=False)]
    h = 0.74 / max(n_close, 1)
    for j in range(n_close):
        ax = fig.add_axes((0.72, 0.07 + (n_close - 1 - j) * h + 0.02, 0.26, h - 0.05))
        ax.set_title(f"close-up: {run.target_names[j]}", fontsize=8, pad=2)
        panels.append(_Panel(ax, run, close_up=True))
    text = fig.text(0.02, 0.985, "", va="top", ha="left", family="monospace", fontsize=10)
    writer = FFMpegWriter(
        fps=opts.fps, codec="libx264", extra_args=["-pix_fmt", "yuv420p", "-preset", "veryfast"]
    )
    try:
        with writer.saving(fig, str(path), dpi):
            for t in video_times(run, opts):
                t = float(t)
                k, k0 = run.frame_of(t), run.frame_of(t - opts.trail_s)
                for panel in panels:
                    panel.update(k, k0, t)
                for j, panel in enumerate(panels[1:]):
                    cx, cy = run.target_positions[k, j, :2]
                    panel.ax.set_xlim(cx - opts.close_up_m, cx + opts.close_up_m)
                    panel.ax.set_ylim(cy - opts.close_up_m, cy + opts.close_up_m)
                text.set_text(caption(run, t))
                writer.grab_frame()
    except (OSError, RuntimeError, ValueError) as exc:
        raise ExportError(f"{path}: ffmpeg failed: {exc}") from exc
    finally:
        plt.close(fig)
    return path

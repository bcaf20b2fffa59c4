"""``run.rrd`` for the Rerun viewer (``rerun-sdk``, pinned: its API moves fast).

=========================  =============  ====================================================
entity path                archetype      content
=========================  =============  ====================================================
``world``                  ViewCoordinates  ``RIGHT_HAND_Z_UP`` (ENU, metres), static
``world/drones``           Points3D       per frame; colour and label of each drone's group,
                                          instance ``i`` is drone ``i``
``world/targets``          Points3D       per frame; labelled with the target names
``world/references``       Points3D       per frame; the drones' formation references
``world/search_region``    LineStrips3D   the search region's ground outline, when it changes
``log/events``             TextLog        every event (command, interpretation, check decision
                                          and reason, ...)
``metrics/<name>``         Scalars        ``min_separation_m``, ``reference_error_rms_m`` per
                                          frame; ``formation_rmse_m`` at checks;
                                          ``bound_ratio`` at judged intervals; ``coverage``
=========================  =============  ====================================================

Timelines: ``sim_time`` (a duration, s) and ``step`` (the recorded frame's index).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from uavgent.run.export.rundata import (
    RunData,
    Severity,
    event_scalars,
    event_text,
    frame_scalars,
    group_colour,
)

__all__ = ["ENTITIES", "write_rrd"]

ENTITIES = (
    "world",
    "world/drones",
    "world/targets",
    "world/references",
    "world/search_region",
    "log/events",
)
DRONE_RADIUS_M = 0.4


def _rgb8(rgb) -> list[int]:
    return [round(255 * c) for c in rgb]


def write_rrd(run: RunData, path: str | Path) -> Path:
    """Write ``run`` as a Rerun recording at ``path`` (overwritten); returns the path."""
    import rerun as rr

    path = Path(path)
    path.unlink(missing_ok=True)
    rec = rr.RecordingStream(
        "uavgent", recording_id=f"{run.metrics.get('scenario', 'run')}-{run.metrics.get('seed', 0)}"
    )
    rec.save(path)
    rec.log("world", rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)
    frames = np.arange(run.n_frames)
    target_rgb = _rgb8((0.1, 0.7, 0.2))
    last_region = None
    for k, t in enumerate(run.times):
        rec.set_time("sim_time", duration=float(t))
        rec.set_time("step", sequence=int(k))
        lab = run.labels[k]
        rec.log(
            "world/drones",
            rr.Points3D(
                run.drone_positions[k],
                colors=[_rgb8(group_colour(int(g))) for g in lab],
                labels=[f"{i}: {run.group_name(int(g))}" for i, g in enumerate(lab)],
                radii=DRONE_RADIUS_M,
                class_ids=lab.astype(np.int64) + 1,
            ),
        )
        if run.target_names:
            rec.log(
                "world/targets",
                rr.Points3D(
                    run.target_positions[k],
                    colors=[target_rgb] * len(run.target_names),
                    labels=list(run.target_names),
                    radii=0.7,
                ),
            )
        if run.reference_positions is not None:
            rec.log(
                "world/references",
                rr.Points3D(
                    run.reference_positions[k],
                    colors=[[*_rgb8(group_colour(int(g))), 100] for g in lab],
                    radii=0.15,
                ),
            )
        outline = run.region_at(float(t))
        if outline is not None and outline is not last_region:
            ring = np.vstack([outline, outline[:1]])
            rec.log(
                "world/search_region",
                rr.LineStrips3D(
                    [np.column_stack([ring, np.zeros(len(ring))])], colors=[25, 128, 25]
                ),
            )
            last_region = outline
    for ev in run.events:
        t = float(ev["t"])
        kind = str(ev.get("kind"))
        rec.set_time("sim_time", duration=t)
        rec.set_time("step", sequence=run.frame_of(t))
        level = (
            rr.TextLogLevel.WARN
            if kind in Severity.WARNING
            else rr.TextLogLevel.DEBUG
            if kind in Severity.DEBUG
            else rr.TextLogLevel.INFO
        )
        rec.log("log/events", rr.TextLog(event_text(ev), level=level))
    for name, values in frame_scalars(run).items():
        rec.send_columns(
            f"metrics/{name}",
            indexes=[
                rr.TimeColumn("sim_time", duration=run.times),
                rr.TimeColumn("step", sequence=frames),
            ],
            columns=rr.Scalars.columns(scalars=values),
        )
    for name, (times, values) in event_scalars(run).items():
        rec.send_columns(
            f"metrics/{name}",
            indexes=[
                rr.TimeColumn("sim_time", duration=times),
                rr.TimeColumn("step", sequence=[run.frame_of(float(t)) for t in times]),
            ],
            columns=rr.Scalars.columns(scalars=values),
        )
    rec.flush()
    rec.disconnect()
    return path

"""``run.mcap`` for Foxglove: the run as a scene, poses, transforms, a log and its metrics.

Written with the Foxglove SDK (``foxglove-sdk``, schemas from ``foxglove.messages``, protobuf
encoded).  Frame ``world`` (ENU, metres); message times are sim times (ns from 0).

============================  ===================  ==========================================
topic                         schema               content
============================  ===================  ==========================================
``/swarm/scene``              SceneUpdate          per frame: entity ``drone/<i>`` per drone
                                                   (sphere in its group colour; id stable over
                                                   the run), ``target/<name>``, ``search_region``
                                                   (ground outline), ``references`` (the drones'
                                                   formation references)
``/swarm/poses``              PosesInFrame         per frame: drone ``i`` is pose ``i``
``/tf``                       FrameTransforms      per frame: ``world`` -> ``drone_<i>``,
                                                   ``world`` -> ``target_<name>``
``/uavgent/events``           Log                  every event (command, interpretation, check
                                                   decision and reason, ...), ``name`` = kind
``/uavgent/metrics``          JSON                 ``metrics.json``, once at the end
============================  ===================  ==========================================
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from uavgent.run.export.rundata import RunData, Severity, event_text, group_colour

__all__ = ["TOPICS", "write_mcap"]

WORLD = "world"
TOPICS = ("/swarm/scene", "/swarm/poses", "/tf", "/uavgent/events", "/uavgent/metrics")
DRONE_DIAMETER_M = 0.8
TARGET_SIZE_M = 1.2
REFERENCE_DIAMETER_M = 0.3


def _ns(t: float) -> int:
    return round(float(t) * 1e9)


def write_mcap(run: RunData, path: str | Path) -> Path:
    """Write ``run`` as an MCAP file at ``path`` (overwritten); returns the path."""
    import foxglove
    from foxglove import Context
    from foxglove.channels import (
        FrameTransformsChannel,
        LogChannel,
        PosesInFrameChannel,
        SceneUpdateChannel,
    )
    from foxglove.messages import (
        Color,
        CubePrimitive,
        FrameTransform,
        FrameTransforms,
        KeyValuePair,
        LinePrimitive,
        LinePrimitiveLineType,
        Log,
        LogLevel,
        Point3,
        Pose,
        PosesInFrame,
        Quaternion,
        SceneEntity,
        SceneUpdate,
        SpherePrimitive,
        TextPrimitive,
        Timestamp,
        Vector3,
    )

    path = Path(path)
    ctx = Context()
    scene_ch = SceneUpdateChannel("/swarm/scene", context=ctx)
    poses_ch = PosesInFrameChannel("/swarm/poses", context=ctx)
    tf_ch = FrameTransformsChannel("/tf", context=ctx)
    log_ch = LogChannel("/uavgent/events", context=ctx)
    metrics_ch = foxglove.Channel(
        "/uavgent/metrics", schema={"type": "object", "title": "uavgent.metrics"}, context=ctx
    )
    identity = Quaternion(x=0.0, y=0.0, z=0.0, w=1.0)

    def stamp(t: float) -> Timestamp:
        ns = _ns(t)
        return Timestamp(ns // 1_000_000_000, ns % 1_000_000_000)

    def pose(x) -> Pose:
        return Pose(
            position=Vector3(x=float(x[0]), y=float(x[1]), z=float(x[2])), orientation=identity
        )

    def colour(rgb, a: float = 1.0) -> Color:
        return Color(r=rgb[0], g=rgb[1], b=rgb[2], a=a)

    drone_size = Vector3(x=DRONE_DIAMETER_M, y=DRONE_DIAMETER_M, z=DRONE_DIAMETER_M)
    target_size = Vector3(x=TARGET_SIZE_M, y=TARGET_SIZE_M, z=TARGET_SIZE_M)
    ref_size = Vector3(x=REFERENCE_DIAMETER_M, y=REFERENCE_DIAMETER_M, z=REFERENCE_DIAMETER_M)
    target_rgb = (0.1, 0.7, 0.2)
    region_rgb = (0.1, 0.5, 0.1)

    with foxglove.open_mcap(path, allow_overwrite=True, context=ctx) as writer:
        writer.write_metadata(
            "uavgent",
            {
                "scenario": str(run.metrics.get("scenario", "")),
                "seed": str(run.metrics.get("seed", "")),
                "frame": WORLD,
                "convention": "ENU, metres, sim time in ns from 0",
            },
        )
        for k, t in enumerate(run.times):
            ts, log_time = stamp(t), _ns(t)
            p, q, lab = run.drone_positions[k], run.target_positions[k], run.labels[k]
            entities = []
            for i in range(run.n_drones):
                g = int(lab[i])
                entities.append(
                    SceneEntity(
                        timestamp=ts,
                        frame_id=WORLD,
                        id=f"drone/{i}",
                        metadata=[
                            KeyValuePair(key="drone", value=str(i)),
                            KeyValuePair(key="group", value=run.group_name(g)),
                        ],
                        spheres=[
                            SpherePrimitive(
                                pose=pose(p[i]), size=drone_size, color=colour(group_colour(g))
                            )
                        ],
                    )
                )
            for j, name in enumerate(run.target_names):
                entities.append(
                    SceneEntity(
                        timestamp=ts,
                        frame_id=WORLD,
                        id=f"target/{name}",
                        cubes=[
                            CubePrimitive(
                                pose=pose(q[j]), size=target_size, color=colour(target_rgb)
                            )
                        ],
                        texts=[
                            TextPrimitive(
                                pose=pose(q[j] + np.array([0.0, 0.0, 1.5])),
                                billboard=True,
                                font_size=14.0,
                                scale_invariant=True,
                                color=colour((1.0, 1.0, 1.0)),
                                text=name,
                            )
                        ],
                    )
                )
            outline = run.region_at(float(t))
            if outline is not None and len(outline):
                ring = np.vstack([outline, outline[:1]])
                entities.append(
                    SceneEntity(
                        timestamp=ts,
                        frame_id=WORLD,
                        id="search_region",
                        lines=[
                            LinePrimitive(
                                type=LinePrimitiveLineType.LineStrip,
                                thickness=0.5,
                                points=[Point3(x=float(a), y=float(b), z=0.0) for a, b in ring],
                                color=colour(region_rgb),
                            )
                        ],
                    )
                )
            if run.reference_positions is not None:
                pr = run.reference_positions[k]
                entities.append(
                    SceneEntity(
                        timestamp=ts,
                        frame_id=WORLD,
                        id="references",
                        spheres=[
                            SpherePrimitive(
                                pose=pose(pr[i]),
                                size=ref_size,
                                color=colour(group_colour(int(lab[i])), 0.4),
                            )
                            for i in range(run.n_drones)
                        ],
                    )
                )
            scene_ch.log(SceneUpdate(entities=entities), log_time=log_time)
            poses_ch.log(
                PosesInFrame(timestamp=ts, frame_id=WORLD, poses=[pose(x) for x in p]),
                log_time=log_time,
            )
            frames = [
                FrameTransform(
                    timestamp=ts,
                    parent_frame_id=WORLD,
                    child_frame_id=f"drone_{i}",
                    translation=Vector3(x=float(x[0]), y=float(x[1]), z=float(x[2])),
                    rotation=identity,
                )
                for i, x in enumerate(p)
            ]
            frames += [
                FrameTransform(
                    timestamp=ts,
                    parent_frame_id=WORLD,
                    child_frame_id=f"target_{name}",
                    translation=Vector3(x=float(q[j, 0]), y=float(q[j, 1]), z=float(q[j, 2])),
                    rotation=identity,
                )
                for j, name in enumerate(run.target_names)
            ]
            tf_ch.log(FrameTransforms(transforms=frames), log_time=log_time)
        for ev in run.events:
            kind = str(ev.get("kind"))
            level = (
                LogLevel.Warning
                if kind in Severity.WARNING
                else LogLevel.Debug
                if kind in Severity.DEBUG
                else LogLevel.Info
            )
            t = float(ev["t"])
            log_ch.log(
                Log(timestamp=stamp(t), level=level, message=event_text(ev), name=kind),
                log_time=_ns(t),
            )
        t_end = float(run.times[-1])
        metrics_ch.log(json.dumps(run.metrics, allow_nan=False).encode(), log_time=_ns(t_end))
    return path

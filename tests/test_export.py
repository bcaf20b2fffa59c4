"""Robotics exports (issue 10.1): each file is read back by its own reader.

One short search run (sar-1 cut to 40 s: the search, the detection at ~35 s and the start of
the encirclement) goes through ``uavgent run --export all``; the tests read ``run.mcap``
with the mcap reader and the protobuf decoder, ``run.rrd`` with Rerun's reader and
``rerun rrd verify``, and ``run.mp4`` with ffprobe.  They need the ``exports`` extra and
Debian's ffmpeg (``make test`` and ``.ci/run`` install them).
"""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from collections import Counter
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from uavgent.cli import app
from uavgent.run.export import ExportError, ExportFormat, load_run, parse_formats
from uavgent.run.export.video import VideoOptions, caption, video_times
from uavgent.run.scenario import builtin_scenarios

DURATION_S = 40.0


def _make_run(root: Path) -> Path:
    text = builtin_scenarios()["sar-1"].read_text()
    assert "duration = 150.0" in text
    scenario = root / "sar-short.toml"
    scenario.write_text(text.replace("duration = 150.0", f"duration = {DURATION_S}"))
    out = root / "run"
    res = CliRunner().invoke(
        app, ["run", str(scenario), "--out", str(out), "--no-snapshots", "--export", "all"]
    )
    assert res.exit_code == 0, res.output
    return out


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory, request) -> Path:
    """The exported run, made once per test session (shared by the xdist workers)."""
    worker = getattr(request.config, "workerinput", None)
    if worker is None:
        return _make_run(tmp_path_factory.mktemp("export"))
    import fcntl

    root = tmp_path_factory.getbasetemp().parent / "export-run"  # this session's, all workers
    root.mkdir(exist_ok=True)
    with open(root / "lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if not (root / "done").exists():
            _make_run(root)
            (root / "done").touch()
    return root / "run"


@pytest.fixture(scope="module")
def run(run_dir):
    return load_run(run_dir)


def test_run_writes_every_format(run_dir, run):
    for name in ("run.mcap", "run.rrd", "run.mp4"):
        assert (run_dir / name).stat().st_size > 0
    # what the exporters need is in the npz
    assert run.reference_positions is not None
    assert run.reference_positions.shape == run.drone_positions.shape
    assert len(run.regions) >= 1 and run.regions[0][1].shape == (4, 2)
    assert run.target_names == ("person",)
    assert run.times[-1] == pytest.approx(DURATION_S)


# -------------------------------------------------------------------------- mcap
def _mcap(path: Path):
    from mcap.reader import make_reader
    from mcap_protobuf.decoder import DecoderFactory

    f = open(path, "rb")  # closed by the caller
    return f, make_reader(f, decoder_factories=[DecoderFactory()])


def test_mcap_channels_schemas_and_counts(run_dir, run):
    f, reader = _mcap(run_dir / "run.mcap")
    with f:
        summary = reader.get_summary()
        channels = {c.topic: c for c in summary.channels.values()}
        schema = {t: summary.schemas[c.schema_id].name for t, c in channels.items()}
        assert schema == {
            "/swarm/scene": "foxglove.SceneUpdate",
            "/swarm/poses": "foxglove.PosesInFrame",
            "/tf": "foxglove.FrameTransforms",
            "/uavgent/events": "foxglove.Log",
            "/uavgent/metrics": "uavgent.metrics",
        }
        assert channels["/swarm/scene"].message_encoding == "protobuf"
        assert channels["/uavgent/metrics"].message_encoding == "json"
        counts = Counter()
        for _, channel, _ in reader.iter_messages():
            counts[channel.topic] += 1
        n = run.n_frames
        assert counts == {
            "/swarm/scene": n,
            "/swarm/poses": n,
            "/tf": n,
            "/uavgent/events": len(run.events),
            "/uavgent/metrics": 1,
        }
        meta = {m.name: m.metadata for m in reader.iter_metadata()}
        assert meta["uavgent"]["frame"] == "world"


def test_mcap_scene_entities_are_stable_and_placed(run_dir, run):
    f, reader = _mcap(run_dir / "run.mcap")
    drones = {f"drone/{i}" for i in range(run.n_drones)}
    with f:
        k = 0
        for _, _, msg, scene in reader.iter_decoded_messages(topics=["/swarm/scene"]):
            ids = {e.id for e in scene.entities}
            assert ids == drones | {"target/person", "search_region", "references"}
            assert msg.log_time == round(run.times[k] * 1e9)
            by_id = {e.id: e for e in scene.entities}
            d3 = by_id["drone/3"]
            assert d3.frame_id == "world"
            pos = d3.spheres[0].pose.position
            np.testing.assert_allclose([pos.x, pos.y, pos.z], run.drone_positions[k, 3])
            group = {kv.key: kv.value for kv in d3.metadata}["group"]
            assert group == run.group_name(int(run.labels[k, 3]))
            ref = by_id["references"].spheres[3].pose.position
            np.testing.assert_allclose([ref.x, ref.y, ref.z], run.reference_positions[k, 3])
            assert len(by_id["search_region"].lines[0].points) == 5  # the closed box
            k += 1
        assert k == run.n_frames
    # colours follow the groups: searching (unassigned) at the start, encircling at the end
    assert run.group_name(int(run.labels[0, 0])) == "unassigned"
    assert run.group_name(int(run.labels[-1, 0])) == "person"


def test_mcap_poses_tf_events_and_metrics(run_dir, run):
    f, reader = _mcap(run_dir / "run.mcap")
    with f:
        last = None
        for _, _, _, poses in reader.iter_decoded_messages(topics=["/swarm/poses"]):
            last = poses
        assert last.frame_id == "world" and len(last.poses) == run.n_drones
        p = last.poses[5].position
        np.testing.assert_allclose([p.x, p.y, p.z], run.drone_positions[-1, 5])
        for _, _, _, tf in reader.iter_decoded_messages(topics=["/tf"]):
            children = [t.child_frame_id for t in tf.transforms]
            assert children == [f"drone_{i}" for i in range(run.n_drones)] + ["target_person"]
            assert {t.parent_frame_id for t in tf.transforms} == {"world"}
            break
        logs = [m for *_, m in reader.iter_decoded_messages(topics=["/uavgent/events"])]
        assert [m.name for m in logs] == [e["kind"] for e in run.events]
        checks = [m.message for m in logs if m.name == "check"]
        assert checks and len(checks) == len(run.checks())
        for text, ev in zip(checks, run.checks(), strict=True):
            assert ev["decision"] in text and ev["reason"] in text
        command = next(m.message for m in logs if m.name == "command")
        assert "Search the forest" in command
        (_, _, raw), *_ = list(reader.iter_messages(topics=["/uavgent/metrics"]))
        assert json.loads(raw.data) == run.metrics


# -------------------------------------------------------------------------- rerun
def test_rrd_verifies_with_the_rerun_cli(run_dir):
    exe = Path(sys.executable).with_name("rerun")
    exe = str(exe) if exe.exists() else shutil.which("rerun")
    assert exe, "the rerun CLI ships with rerun-sdk"
    res = subprocess.run(
        [exe, "rrd", "verify", str(run_dir / "run.rrd")],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert res.returncode == 0, res.stderr[-2000:]
    assert "verified without error" in res.stdout + res.stderr


def test_rrd_entities_timelines_and_rows(run_dir, run):
    from rerun.chunk import RrdReader

    chunks = list(RrdReader(run_dir / "run.rrd").stream())
    rows, timelines = Counter(), {}
    for c in chunks:
        rows[c.entity_path] += c.num_rows
        timelines.setdefault(c.entity_path, set()).update(c.timeline_names or ())
    n = run.n_frames
    for path in ("/world/drones", "/world/targets", "/world/references"):
        assert rows[path] == n, path
        assert {"sim_time", "step"} <= timelines[path]
    assert rows["/log/events"] == len(run.events)
    assert rows["/world/search_region"] == 1
    assert rows["/metrics/min_separation_m"] == n
    assert rows["/metrics/coverage"] == len(run.metrics["search"]["coverage"])
    world = next(c for c in chunks if c.entity_path == "/world")
    assert world.is_static
    batch = world.to_record_batch()
    assert any("ViewCoordinates" in name for name in batch.schema.names)
    drones = next(c for c in chunks if c.entity_path == "/world/drones").to_record_batch()
    names = drones.schema.names
    assert any(s.endswith("Points3D:colors") for s in names)
    labels = drones.column(next(s for s in names if s.endswith("Points3D:labels")))
    assert labels[0].as_py()[0] == "0: unassigned"
    assert labels[len(labels) - 1].as_py()[0] == "0: person"


# -------------------------------------------------------------------------- mp4
def test_mp4_frames_and_duration(run_dir, run):
    ffprobe = shutil.which("ffprobe")
    assert ffprobe, "ffprobe comes with Debian's ffmpeg (.ci/run installs it)"
    res = subprocess.run(
        [ffprobe, "-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
         "stream=nb_read_frames,width,height,codec_name:format=duration", "-of", "json",
         str(run_dir / "run.mp4")],
        capture_output=True, text=True, timeout=120, check=True,
    )  # fmt: skip
    info = json.loads(res.stdout)
    stream = info["streams"][0]
    opts = VideoOptions()
    frames = len(video_times(run, opts))
    assert frames == int(DURATION_S * opts.fps / opts.speed) + 1
    assert int(stream["nb_read_frames"]) == frames
    assert (stream["width"], stream["height"]) == opts.size_px
    assert stream["codec_name"] == "h264"
    assert float(info["format"]["duration"]) == pytest.approx(frames / opts.fps, abs=0.06)


def test_caption_shows_the_latest_check_decision(run):
    checks = run.checks()
    first = checks[0]
    text = caption(run, first["t"] + 0.01)
    assert f"check 1 (t = {first['t']:.1f} s): {first['decision']}" in text
    assert first["reason"][:40] in text
    assert "command: Search the forest" in text
    assert "check: none yet" in caption(run, 0.0)
    last = caption(run, float(run.times[-1]))
    assert f"check {len(checks)} " in last


# -------------------------------------------------------------------------- errors
def test_parse_formats():
    assert parse_formats(["all"]) == (ExportFormat.MCAP, ExportFormat.RERUN, ExportFormat.MP4)
    assert parse_formats(["mp4,mcap"]) == (ExportFormat.MCAP, ExportFormat.MP4)
    with pytest.raises(ExportError, match="unknown export format 'mcpa'"):
        parse_formats(["mcpa"])


def test_export_cli_errors_are_one_line(tmp_path, run_dir):
    runner = CliRunner()
    res = runner.invoke(app, ["export", str(tmp_path / "nope"), "--format", "mcap"])
    assert res.exit_code == 1
    assert res.output.strip().count("\n") == 0 and "not a directory" in res.output
    res = runner.invoke(app, ["export", str(run_dir), "--format", "gif"])
    assert res.exit_code == 2 and "unknown export format 'gif'" in res.output
    res = runner.invoke(app, ["run", "sar-1", "--out", str(tmp_path / "r"), "--export", "gif"])
    assert res.exit_code == 2 and "unknown export format 'gif'" in res.output
    assert not (tmp_path / "r").exists()  # checked before anything runs
    (tmp_path / "bad").mkdir()
    (tmp_path / "bad" / "metrics.json").write_text("{}")
    (tmp_path / "bad" / "events.jsonl").write_text("")
    res = runner.invoke(app, ["export", str(tmp_path / "bad"), "--format", "mcap"])
    assert res.exit_code == 1 and "trajectory.npz: missing" in res.output


def test_export_cli_to_another_directory(tmp_path, run_dir):
    res = CliRunner().invoke(
        app, ["export", str(run_dir), "--format", "mcap", "--out", str(tmp_path / "o")]
    )
    assert res.exit_code == 0, res.output
    assert (tmp_path / "o" / "run.mcap").stat().st_size > 0
    assert not (tmp_path / "o" / "run.rrd").exists()


def test_a_missing_extra_is_named(run_dir, monkeypatch):
    import importlib.util

    real = importlib.util.find_spec
    monkeypatch.setattr(
        importlib.util, "find_spec", lambda name, *a: None if name == "rerun" else real(name, *a)
    )
    from uavgent.run.export import export_run

    with pytest.raises(
        ExportError, match=r"rerun export needs rerun-sdk: pip install 'uavgent\[exports\]'"
    ):
        export_run(run_dir, [ExportFormat.RERUN])

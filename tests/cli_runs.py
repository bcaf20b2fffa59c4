"""Shared helper of the scenario tests that go through the CLI."""

from __future__ import annotations

import json
from pathlib import Path

from typer.testing import CliRunner

from uavgent.cli import app


def run_cli(scenario: str, args: list[str], out: Path) -> tuple[dict, list[dict]]:
    """``uavgent run SCENARIO --out OUT --no-snapshots ARGS``: (metrics, events)."""
    res = CliRunner().invoke(app, ["run", scenario, "--out", str(out), "--no-snapshots", *args])
    assert res.exit_code == 0, res.output
    m = json.loads((out / "metrics.json").read_text())
    events = [json.loads(x) for x in (out / "events.jsonl").read_text().splitlines()]
    return m, events


def end_state(metrics: dict) -> list[tuple]:
    """Sorted (targets, formation, size) of every final group."""
    return sorted((tuple(g["targets"]), g["formation"], g["size"]) for g in metrics["final"])

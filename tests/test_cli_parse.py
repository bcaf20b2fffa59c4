"""``uavgent parse``: grounded as a run of the scenario, follow-ups with --after, --batch."""

from __future__ import annotations

import json

import pytest
from typer.testing import CliRunner

from uavgent.cli import app
from uavgent.run.mission import Mission
from uavgent.run.scenario import builtin_scenarios, load_scenario

runner = CliRunner()


def parse(*args):
    return runner.invoke(app, ["parse", *args])


def _json_tail(output: str) -> dict:
    return json.loads(output[output.index("{") :])


@pytest.mark.parametrize("name", sorted(builtin_scenarios()))
def test_parse_reads_every_scenario_command_as_the_run_does(name):
    """Each timeline command, parsed at its time after the ones before it, gives the intent
    the run applied (same context: targets, labels, regions, drone count, altitude band,
    the live target groups)."""
    sc = load_scenario(name)
    run = Mission(sc).run()
    applied = [e.data["intent"] for e in run.events.of_kind("interpretation")]
    texts = [c.text for c in sc.commands]
    assert len(applied) == len(texts)
    for k, cmd in enumerate(sc.commands):
        args = [cmd.text, "--scenario", name, "--at", str(cmd.t)]
        for prev in texts[:k]:
            args += ["--after", prev]
        res = parse(*args)
        assert res.exit_code == 0, res.output
        assert _json_tail(res.output) == applied[k], cmd.text


def test_parse_uses_the_scenario_limits():
    sc = load_scenario("police-chase-1")
    hi = sc.inner.limits.altitude_band[1]
    res = parse(f"Follow car 1 in a circle at {hi + 10:g} m altitude")
    assert res.exit_code == 1
    assert "outside the allowed band" in res.output


def test_after_applies_previous_commands_in_order():
    res = parse(
        "now make it a circle",
        "--after",
        "Follow car 2 in a V at 3 m spacing",
    )
    assert res.exit_code == 0, res.output
    intent = _json_tail(res.output)
    assert intent["groups"][0]["targets"] == ["car2"]
    assert intent["groups"][0]["formation"] == "circle" and intent["spacing"] == 3.0


def test_after_with_a_rejected_previous_command_names_it():
    res = parse("hover", "--after", "launch the nukes")
    assert res.exit_code == 1
    assert "previous command 1" in res.output and "launch the nukes" in res.output


def test_batch_gives_one_json_line_per_command(tmp_path):
    lines = [
        {"text": "Follow car 2 in a V"},
        {"text": "now a circle", "after": ["Follow car 2 in a V"]},
        {"text": "fly to 5000 m"},
    ]
    f = tmp_path / "cmds.jsonl"
    f.write_text("\n".join(json.dumps(x) for x in lines) + "\n\n")
    res = parse("--batch", str(f))
    assert res.exit_code == 0, res.output
    out = [json.loads(x) for x in res.output.splitlines()]
    assert [o["text"] for o in out] == [x["text"] for x in lines]
    assert out[0]["intent"]["formation"] == "v" and out[0]["source"] == "rules"
    assert out[1]["intent"]["groups"][0]["formation"] == "circle"
    assert "error" in out[2] and out[2]["words"] == ["5000 m"] and "intent" not in out[2]


@pytest.mark.parametrize(
    "content",
    ["not json", '{"txt": "hover"}', '{"text": 3}', '{"text": "x", "after": "y"}', "[1, 2]"],
)
def test_bad_batch_lines_are_one_line_errors(tmp_path, content):
    f = tmp_path / "bad.jsonl"
    f.write_text(content + "\n")
    res = parse("--batch", str(f))
    assert res.exit_code == 2
    assert "bad.jsonl:1" in res.output


def test_text_and_batch_are_exclusive(tmp_path):
    assert parse().exit_code == 2
    f = tmp_path / "x.jsonl"
    f.write_text('{"text": "hover"}\n')
    assert parse("hover", "--batch", str(f)).exit_code == 2


def test_parse_prints_the_readback_above_the_json():
    res = parse("Follow car 2 in a V at 3 m spacing")
    assert res.exit_code == 0, res.output
    first = res.output.splitlines()[0]
    assert first == "Track car2 in a V, 3 m apart."


@pytest.mark.parametrize(
    ("text", "readback"),
    [
        (
            "Follow the group of cars in a grid formation.",
            "Track all targets in a grid, 2 m apart.",
        ),
        ("Stop tracking all the targets.", "Stop tracking and hold every group where it is."),
    ],
)
def test_readback_of_paper_commands(text, readback):
    res = parse(text, "--after", "Follow the group of cars in a circle.")
    assert res.exit_code == 0, res.output
    assert res.output.splitlines()[0] == readback

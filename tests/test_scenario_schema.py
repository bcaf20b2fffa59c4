"""Scenario-file schema: malformed files get one clear error naming the key; valid ones load
to exactly the values of the loader before the schema (fixtures in tests/fixtures/)."""

from __future__ import annotations

import dataclasses
import enum
import json
import tomllib
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import tomli_w
from fuzz import DELETE, JUNK, key_paths, mutate
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from pydantic import BaseModel
from typer.testing import CliRunner

from uavgent.cli import app
from uavgent.run import scenario as schema
from uavgent.run.scenario import (
    MAX_DRONES,
    MAX_DURATION,
    Scenario,
    ScenarioError,
    builtin_scenarios,
    load_scenario,
    parse_scenario,
)

FIXTURES = Path(__file__).parent / "fixtures"
DOCS = Path(__file__).parent.parent / "docs" / "scenarios.md"


NAN, INF = float("nan"), float("inf")


# ----------------------------------------------------------------------------- same values
def fingerprint(obj: Any) -> Any:
    """JSON-able exact description of a scenario value (types, dtypes, shapes, floats)."""
    if isinstance(obj, np.ndarray):
        return {"__array__": str(obj.dtype), "shape": list(obj.shape), "data": obj.tolist()}
    if isinstance(obj, BaseModel):
        return {"__type__": type(obj).__name__, **{k: fingerprint(v) for k, v in obj}}
    if dataclasses.is_dataclass(obj) and not isinstance(obj, type):
        out = {"__type__": type(obj).__name__}
        for f in dataclasses.fields(obj):
            if not f.name.startswith("_"):
                out[f.name] = fingerprint(getattr(obj, f.name))
        return out
    if isinstance(obj, enum.Enum):
        return {"__enum__": type(obj).__name__, "value": obj.value}
    if isinstance(obj, dict):
        return {"__dict__": [[fingerprint(k), fingerprint(v)] for k, v in obj.items()]}
    if isinstance(obj, tuple):
        return {"__tuple__": [fingerprint(v) for v in obj]}
    if isinstance(obj, list):
        return [fingerprint(v) for v in obj]
    if isinstance(obj, str):
        return obj
    if isinstance(obj, bool | int | float) or obj is None:
        return {f"__{type(obj).__name__}__": obj}
    raise TypeError(f"cannot fingerprint {type(obj)}")


def _numbers_as_float(o: Any) -> Any:
    """The old loader kept TOML ints (``radius = 12``) as ints; the schema makes them floats."""
    if isinstance(o, dict):
        if set(o) in ({"__int__"}, {"__float__"}):
            return float(next(iter(o.values())))
        return {k: _numbers_as_float(v) for k, v in o.items()}
    if isinstance(o, list):
        return [_numbers_as_float(v) for v in o]
    return o


BUILTIN = json.loads((FIXTURES / "builtin_scenarios.json").read_text())
EXTRA = json.loads((FIXTURES / "extra_scenarios.json").read_text())


@pytest.mark.parametrize("key", sorted(BUILTIN))
def test_builtin_scenarios_load_to_the_same_values(key):
    name, seed = key.split("|")
    sc = load_scenario(name, seed=None if seed == "None" else int(seed))
    assert json.loads(json.dumps(fingerprint(sc))) == BUILTIN[key]


@pytest.mark.parametrize("key", sorted(EXTRA["inputs"]))
def test_small_files_load_to_the_same_values(key):
    sc = parse_scenario(EXTRA["inputs"][key], key)
    got = json.loads(json.dumps(fingerprint(sc)))
    assert _numbers_as_float(got) == _numbers_as_float(EXTRA["fingerprints"][key])


def test_six_builtins_are_fingerprinted():
    assert {k.split("|")[0] for k in BUILTIN} == set(builtin_scenarios()) and len(
        BUILTIN
    ) == 2 * len(builtin_scenarios())


# ----------------------------------------------------------------------------- malformed files
BASE: dict[str, Any] = {
    "name": "base",
    "duration": 100.0,
    "drones": {"count": 4, "centre": [0.0, 0.0, 10.0]},
    "inner": {"radius": 20.0, "dt": 0.05, "max_speed": 8.0, "altitude_band": [2.0, 60.0]},
    "supervisor": {"check_period": 5.0},
    "disturbance": {"wind": [0.3, 0.0, 0.0], "gust": 0.3},
    "regions": {"forest": {"kind": "box", "xmin": 0.0, "ymin": 0.0, "xmax": 9.0, "ymax": 9.0}},
    "targets": [
        {"name": "car1", "waypoints": [[0.0, 0.0, 0.0], [50.0, 0.0, 0.0]], "speed": 2.0},
        {"name": "car2", "waypoints": [[0.0, 5.0, 0.0]]},
    ],
    "commands": [{"t": 0.0, "text": "Follow car1."}, {"t": 50.0, "text": "Form a circle."}],
}


def write(tmp_path: Path, data: dict, name: str = "scenario.toml") -> Path:
    p = tmp_path / name
    p.write_text(tomli_w.dumps(data), encoding="utf-8")
    return p


def test_base_is_valid(tmp_path):
    sc = load_scenario(write(tmp_path, BASE))
    assert sc.n_drones == 4 and sc.targets.names == ("car1", "car2")


# (path to change, new value, key path the error must name, words it must contain)
MALFORMED = [
    # missing keys / tables
    (("name",), DELETE, "name", "required key missing"),
    (("drones",), DELETE, "drones", "required table missing"),
    (("drones", "count"), DELETE, "drones.count", "required key missing"),
    (("targets", 0, "waypoints"), DELETE, "targets[0].waypoints", "missing"),
    (("commands", 1, "text"), DELETE, "commands[1].text", "missing"),
    (("regions", "forest", "kind"), DELETE, "regions.forest.kind", "missing"),
    # wrong types
    (("drones", "count"), 2.7, "drones.count", "must be an integer >= 1"),
    (("drones", "count"), "4", "drones.count", "integer"),
    (("drones", "count"), True, "drones.count", "integer"),
    (("duration",), "long", "duration", "finite number"),
    (("seed",), 1.5, "seed", "integer"),
    (("inner", "feedforward"), 1, "inner.feedforward", "true or false"),
    (("inner",), 5, "inner", "table"),
    (("targets",), 5, "targets", "array"),
    (("commands", 0, "text"), 7, "commands[0].text", "string"),
    (("name",), 5, "name", "string"),
    (("drones", "start"), "circle", "drones.start", "scatter"),
    (("inner", "backend"), "gpu", "inner.backend", "numba"),
    (("regions", "forest", "kind"), "circle", "regions.forest.kind", "'box'"),
    (("regions", "forest"), 5, "regions.forest", "table"),
    # NaN / inf
    (("drones", "count"), NAN, "drones.count", "integer"),
    (("duration",), INF, "duration", "finite"),
    (("disturbance", "gust"), NAN, "disturbance.gust", "finite"),
    (("inner", "gain"), INF, "inner.gain", "finite"),
    (("drones", "centre"), [0.0, NAN, 10.0], "drones.centre[1]", "finite"),
    (("targets", 0, "waypoints", 1, 2), INF, "targets[0].waypoints[1][2]", "finite"),
    (("regions", "forest", "xmin"), NAN, "regions.forest.xmin", "finite"),
    (("commands", 0, "t"), NAN, "commands[0].t", "finite"),
    # zero / negative / huge
    (("drones", "count"), 0, "drones.count", ">= 1"),
    (("drones", "count"), MAX_DRONES + 1, "drones.count", f"<= {MAX_DRONES}"),
    (("duration",), 0.0, "duration", "> 0"),
    (("duration",), -5.0, "duration", "> 0"),
    (("duration",), 1e12, "duration", f"<= {MAX_DURATION:g}"),
    (("seed",), -1, "seed", ">= 0"),
    (("inner", "max_speed"), 0.0, "inner.max_speed", "> 0"),
    (("inner", "gain"), 1e6, "inner.gain", "<= 100"),
    (("inner", "radius"), -1.0, "inner.radius", "> 0"),
    (("inner", "dt"), 0.0, "inner.dt", ">= 0.001"),
    (("inner", "dt"), 50.0, "inner.dt", "supervisor.check_period"),
    (("inner", "altitude_band"), [60.0, 2.0], "inner.altitude_band", "low < high"),
    (("inner", "altitude_band"), [-5.0, 2.0], "inner.altitude_band[0]", ">= 0"),
    (("supervisor", "check_period"), 0.0, "supervisor.check_period", "> 0"),
    (("supervisor", "merge_distance"), 30.0, "supervisor.merge_distance", "split_distance"),
    (("disturbance", "wind"), [1e6, 0.0, 0.0], "disturbance.wind[0]", "<= 50"),
    (("disturbance", "wind"), [40.0, 40.0, 0.0], "disturbance.wind", "|wind|"),
    (("disturbance", "wind"), [9.0, 0.0, 0.0], "disturbance", "max_speed"),
    (("disturbance", "gust_time"), 0.0, "disturbance.gust_time", "> 0"),
    (("targets", 0, "speed"), -1.0, "targets[0].speed", "> 0"),
    (("targets", 0, "speed"), [1.0, 2.0], "targets[0].speed", "one per leg"),
    (("targets", 0, "dwell"), [-1.0], "targets[0].dwell[0]", ">= 0"),
    (("targets", 0, "waypoints"), [], "targets[0].waypoints", "at least 1"),
    (("search",), {"detect_probability": 1.5}, "search.detect_probability", "<= 1"),
    (("search",), {"expansion_factor": 1.0}, "search.expansion_factor", "> 1"),
    (("record_period",), 1e-6, "record_period", "inner.dt"),
    (("regions", "forest", "xmax"), 0.0, "regions.forest", "no area"),
    # command timelines
    (("commands", 0, "t"), -1.0, "commands[0].t", ">= 0"),
    (("commands", 1, "t"), 101.0, "commands[1].t", "within [0, duration"),
    (("commands", 1, "t"), 0.0, "commands[1].t", "duplicate time"),
    (("commands", 1, "text"), "   ", "commands[1].text", "blank"),
    (("commands",), "go", "commands", "array"),
    # target ids
    (("targets", 1, "name"), "car1", "targets[1].name", "duplicate target name"),
    (("targets", 1, "name"), "CAR1", "targets[1].name", "case-insensitive"),
    (("targets", 0, "name"), "all", "targets[0].name", "reserved"),
    (("targets", 0, "name"), "Everyone", "targets[0].name", "reserved"),
    (("targets", 0, "name"), "forest", "targets[0].name", "region"),
    (("targets", 0, "name"), "red car", "targets[0].name", "letters"),
    (("targets", 0, "name"), "", "targets[0].name", "letters"),
    (
        ("regions", "all"),
        {"kind": "box", "xmin": 0, "ymin": 0, "xmax": 1, "ymax": 1},
        "regions.all",
        "reserved",
    ),
    (("name",), "../../etc", "name", "letters"),
    # vector dimensions
    (("drones", "centre"), [0.0, 0.0], "drones.centre", "3-D point"),
    (("drones", "centre"), "here", "drones.centre", "3-D point"),
    (("disturbance", "wind"), [1.0, 0.0], "disturbance.wind", "3-D"),
    (("targets", 0, "waypoints"), [[0.0, 0.0], [5.0, 0.0]], "targets[0].waypoints[0]", "3-D"),
    (("inner", "altitude_band"), [2.0], "inner.altitude_band", "[low, high]"),
    # unknown keys at any level, with the nearest valid key suggested
    (("inner", "radious"), 3.0, "inner.radious", "did you mean 'radius'?"),
    (("drones", "cnt"), 3, "drones.cnt", "did you mean 'count'?"),
    (("targets", 0, "speeed"), 3.0, "targets[0].speeed", "did you mean 'speed'?"),
    (("regions", "forest", "xmaxx"), 3.0, "regions.forest.xmaxx", "did you mean 'xmax'?"),
    (("comand",), [{"t": 1.0, "text": "x"}], "comand", "did you mean 'commands'?"),
    (("command",), [{"t": 1.0, "text": "x"}], "command", "did you mean 'commands'?"),
    (("drone",), {"count": 3}, "drone", "did you mean 'drones'?"),
    (("zzz",), 1, "zzz", "valid keys: name, description"),
]


@pytest.mark.parametrize(
    ("path", "value", "where", "words"),
    MALFORMED,
    ids=[f"{'.'.join(map(str, c[0]))}={c[1]!r:.20}" for c in MALFORMED],
)
def test_malformed_file_is_one_clear_error(tmp_path, path, value, where, words):
    p = write(tmp_path, mutate(BASE, path, value))
    with pytest.raises(ScenarioError) as info:
        load_scenario(p)
    msg = str(info.value)
    assert "\n" not in msg
    assert msg.startswith(f"{p}: ")
    assert info.value.problems[0].path == where, msg
    assert f"{where}: " in msg and words in msg, msg


def test_message_format_names_file_key_and_value(tmp_path):
    p = write(tmp_path, mutate(BASE, ("drones", "count"), 2.7))
    with pytest.raises(ScenarioError) as info:
        load_scenario(p)
    assert str(info.value) == f"{p}: drones.count: must be an integer >= 1 and <= 100000, got 2.7"


def test_flyability_is_checked_at_load():
    # a gain the sub-stepping could not follow with this many drones, and a recording too large
    data = mutate(BASE, ("drones", "count"), 50_000)
    with pytest.raises(ScenarioError, match=r"inner\.gain: .*sub-steps"):
        parse_scenario(mutate(data, ("inner", "gain"), 100.0))
    with pytest.raises(ScenarioError, match=r"record_period: .*drone positions"):
        parse_scenario(mutate(data, ("duration",), 3600.0))


def test_seed_override_is_checked():
    with pytest.raises(ScenarioError, match="seed override"):
        load_scenario("sar-1", seed=-1)
    assert load_scenario("sar-1", seed=np.int64(4)).seed == 4


@pytest.mark.parametrize(
    ("content", "words"),
    [
        (b"\xff\xfe\x00garbage\x80\x81", "not UTF-8"),
        ('name = "café"\n[drones]\ncount = 2\n'.encode("latin-1"), "not UTF-8"),
        (b"name = [", "invalid TOML"),
        (b"\x00\x01\x02", "invalid TOML"),
        (b"a = " + b"[" * 5000 + b"]" * 5000, "invalid TOML"),
        (b"", "name: required key missing"),
    ],
    ids=["garbage", "latin-1", "unclosed", "control-bytes", "deep-nesting", "empty"],
)
def test_unreadable_files_are_clear_errors(tmp_path, content, words):
    p = tmp_path / "bad.toml"
    p.write_bytes(content)
    with pytest.raises(ScenarioError) as info:
        load_scenario(p)
    assert words in str(info.value) and str(p) in str(info.value)
    assert "\n" not in str(info.value)


def test_directory_and_missing_file_are_clear_errors(tmp_path):
    with pytest.raises(ScenarioError, match="is a directory"):
        load_scenario(tmp_path)
    with pytest.raises(ScenarioError, match="built-in"):
        load_scenario(tmp_path / "nope.toml")


def test_utf8_with_bom_loads(tmp_path):
    p = tmp_path / "bom.toml"
    p.write_bytes(b"\xef\xbb\xbf" + tomli_w.dumps(BASE).encode())
    assert load_scenario(p).name == "base"


# ----------------------------------------------------------------------------- valid edges
@pytest.mark.parametrize(
    "data",
    [
        {"name": "one", "drones": {"count": 1}},
        {"name": "no-commands", "drones": {"count": 3, "start": "grid"}, "targets": []},
        mutate(BASE, ("commands",), []),
        mutate(mutate(BASE, ("drones", "count"), 1), ("duration",), MAX_DURATION),
        mutate(BASE, ("commands", 1, "t"), 100.0),  # a command at t = duration
        {"name": "n", "duration": 0.05, "drones": {"count": 2}},  # one step
    ],
    ids=["one-drone", "no-commands-no-targets", "base-no-commands", "longest", "t-end", "dt"],
)
def test_valid_edge_cases_load(tmp_path, data):
    sc = load_scenario(write(tmp_path, data))
    assert isinstance(sc, Scenario) and sc.n_drones >= 1


def test_commands_are_sorted_by_time():
    data = mutate(BASE, ("commands",), [{"t": 9.0, "text": "b"}, {"t": 1.0, "text": "a"}])
    assert [c.text for c in parse_scenario(data).commands] == ["a", "b"]


# ----------------------------------------------------------------------------- the CLI path
runner = CliRunner()


@pytest.mark.parametrize(
    ("path", "value", "literal"),
    [
        (("drones", "centre"), [1.0, 2.0], "must be a 3-D point [x, y, z] (m), got [1.0, 2.0]"),
        (("name",), "[drones]", "got '[drones]'"),
        (("targets", 0, "speed"), [1.0, 2.0], "targets[0].speed"),
        (("name",), ":smile: [b]x[/b]", "got ':smile: [b]x[/b]'"),
    ],
    ids=["centre-2d", "brackets-in-name", "index", "markup-and-emoji-in-value"],
)
def test_cli_prints_one_literal_line_and_exits_2(tmp_path, path, value, literal):
    p = write(tmp_path, mutate(BASE, path, value))
    res = runner.invoke(app, ["run", str(p), "--out", str(tmp_path / "out")])
    assert res.exit_code == 2
    lines = res.stderr.splitlines()
    assert len(lines) == 1, res.stderr
    assert lines[0].startswith(f"error: {p}: ")
    assert literal in lines[0], lines[0]
    assert not (tmp_path / "out").exists()


def test_cli_literal_markup_in_a_value_survives(tmp_path):
    p = write(tmp_path, mutate(BASE, ("targets", 0, "name"), "[red]x[/red]"))
    res = runner.invoke(app, ["run", str(p)])
    assert res.exit_code == 2
    assert res.stderr.count("\n") == 1 and "got '[red]x[/red]'" in res.stderr


@pytest.mark.parametrize("case", ["file", "below-a-file"])
def test_cli_out_problems_are_one_line_exit_2(tmp_path, case):
    f = tmp_path / "f"
    f.write_text("x")
    out = f if case == "file" else f / "sub"
    res = runner.invoke(app, ["run", "sar-1", "--out", str(out)])
    assert res.exit_code == 2
    assert res.stderr.count("\n") == 1 and res.stderr.startswith(f"error: --out {out}: ")


def test_cli_runs_a_one_drone_file(tmp_path):
    data = {"name": "one", "duration": 1.0, "drones": {"count": 1}}
    res = runner.invoke(
        app, ["run", str(write(tmp_path, data)), "--out", str(tmp_path), "--no-snapshots"]
    )
    assert res.exit_code == 0, res.output

    def strict(token):
        raise AssertionError(f"metrics.json is not strict JSON: {token}")

    m = json.loads((tmp_path / "metrics.json").read_text(), parse_constant=strict)
    assert m["drones"] == 1
    assert m["min_separation_m"] is None and m["final_min_separation_m"] is None


# ----------------------------------------------------------------------------- docs in sync
def _tables() -> dict[str, type[BaseModel]]:
    out: dict[str, type[BaseModel]] = {"(top level)": schema.ScenarioFile}
    for name, f in schema.ScenarioFile.model_fields.items():
        tp = schema._peel(f.annotation)
        args = getattr(tp, "__args__", ())
        tp = args[0] if args and not isinstance(tp, type) else tp
        if isinstance(tp, type) and issubclass(tp, BaseModel):
            out[name] = tp
    return out


def test_docs_name_every_key():
    text = DOCS.read_text()
    tables = _tables()
    assert {"drones", "inner", "supervisor", "search", "disturbance", "targets", "commands"} <= set(
        tables
    )
    missing = [
        f"{t}.{k}"
        for t, model in tables.items()
        for k in model.model_fields
        if f"| `{k}` |" not in text
    ]
    assert not missing, f"docs/scenarios.md does not document {missing}"


def test_command_length_limit_matches_the_interpreter():
    from uavgent.outer.interpreter import MAX_COMMAND_CHARS

    assert schema.MAX_COMMAND_CHARS == MAX_COMMAND_CHARS


# ----------------------------------------------------------------------------- fuzz
VALID = [
    BASE,
    tomllib.loads(builtin_scenarios()["sar-3"].read_text()),
    tomllib.loads(builtin_scenarios()["police-chase-3"].read_text()),
]


@settings(
    max_examples=300,
    deadline=None,
    suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow],
)
@given(data=st.data())
def test_fuzz_broken_files_load_or_raise_scenario_error(tmp_path, data):
    base = data.draw(st.sampled_from(VALID), label="base")
    path = data.draw(st.sampled_from(key_paths(base)), label="path")
    if data.draw(st.booleans(), label="unknown key instead"):
        parent = path[:-1] if path else ()
        target = base
        for key in parent:
            target = target[key]
        if isinstance(target, dict):
            path = (*parent, data.draw(st.text(min_size=1, max_size=10), label="key"))
    broken = mutate(base, path, data.draw(JUNK, label="junk"))
    p = tmp_path / "fuzz.toml"
    p.write_text(tomli_w.dumps(broken), encoding="utf-8")
    try:
        sc = load_scenario(p)
    except ScenarioError as exc:
        assert "\n" not in str(exc) and str(exc).startswith(f"{p}: ")
    else:
        assert isinstance(sc, Scenario) and 1 <= sc.n_drones <= MAX_DRONES
        assert np.all(np.isfinite(sc.drone_start)) and 0 < sc.duration <= MAX_DURATION
        assert all(0 <= c.t <= sc.duration for c in sc.commands)

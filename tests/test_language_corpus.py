"""The language measurement corpus (benchmarks/language/*.jsonl) is well formed.

Runs the corpus validator (benchmarks/language/check_corpus.py) on both halves and checks
that the validator itself rejects malformed items. No interpreter is run here.
"""

from __future__ import annotations

import importlib.util
import json
import sys
from collections import Counter
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
_PATH = ROOT / "benchmarks" / "language" / "check_corpus.py"
_spec = importlib.util.spec_from_file_location("check_corpus", _PATH)
assert _spec is not None and _spec.loader is not None
cc = importlib.util.module_from_spec(_spec)
sys.modules["check_corpus"] = cc
_spec.loader.exec_module(cc)


@pytest.fixture(scope="module")
def halves() -> tuple[list[dict], list[dict]]:
    return cc.load(cc.DEV), cc.load(cc.TEST)


def test_every_line_is_a_json_object() -> None:
    for path in (cc.DEV, cc.TEST):
        lines = path.read_text(encoding="utf-8").splitlines()
        assert lines, path
        for n, line in enumerate(lines, 1):
            assert isinstance(json.loads(line), dict), f"{path.name}:{n}"


@pytest.mark.parametrize("name", ["dev", "test"])
def test_items_validate(halves, name: str) -> None:
    items = halves[0] if name == "dev" else halves[1]
    problems = {it.get("id"): cc.validate_item(it) for it in items}
    problems = {k: v for k, v in problems.items() if v}
    assert not problems, problems


def test_corpus_as_a_whole(halves) -> None:
    dev, test = halves
    assert cc.validate_corpus(dev, test, cc.load(cc.REGRESSION)) == []


def test_kinds_and_split_sizes(halves) -> None:
    dev, test = halves
    assert len(dev) + len(test) >= 400
    assert min(len(dev), len(test)) >= cc.MIN_PER_SPLIT
    assert abs(len(dev) - len(test)) <= 1
    kinds = {k.value for k in cc.Kind}
    for part in (dev, test):
        got = Counter(it["kind"] for it in part)
        assert set(got) == kinds
        assert all(got[k] >= 5 for k in kinds), got


def test_split_is_the_seeded_one(halves) -> None:
    dev, test = halves
    want_dev, want_test = cc.split_items([*test, *dev])
    assert [it["id"] for it in want_dev] == [it["id"] for it in dev]
    assert [it["id"] for it in want_test] == [it["id"] for it in test]


def test_no_duplicate_texts(halves) -> None:
    texts = [cc.normalise_text(it["text"]) for it in [*halves[0], *halves[1]]]
    dupes = [t for t, n in Counter(texts).items() if n > 1]
    assert not dupes, dupes


def test_follow_ups_have_their_previous_commands(halves) -> None:
    for it in [*halves[0], *halves[1]]:
        if it["kind"] == cc.Kind.FOLLOWUP and it["expected"] != "error":
            assert it.get("after"), it["id"]


def test_all_six_scenarios_covered(halves) -> None:
    tagged = {it.get("scenario") for it in [*halves[0], *halves[1]]} - {None}
    assert tagged == cc.SCENARIOS


GOOD = {
    "id": "chase-900",
    "kind": "chase",
    "text": "Follow car 1 in a circle",
    "context": "cars",
    "expected": {
        "mode": "track",
        "targets": [["car1"]],
        "formation": "circle",
        "spacing": 2.0,
        "altitude": None,
        "even_split": False,
    },
}


def _with(**changes) -> dict:
    item = json.loads(json.dumps(GOOD))
    for key, value in changes.items():
        if key.startswith("exp_"):
            item["expected"][key[4:]] = value
        elif value is None:
            item.pop(key, None)
        else:
            item[key] = value
    return item


def test_validator_accepts_a_good_item() -> None:
    assert cc.validate_item(GOOD) == []


@pytest.mark.parametrize(
    "item",
    [
        _with(kind="poetry"),
        _with(context="moon"),
        _with(exp_spacing=200.0),  # outside the spacing range
        _with(exp_altitude=61.0),  # outside the cars altitude band
        _with(exp_targets=[["car7"]]),
        _with(exp_formation="ring"),  # alias, not canonical
        _with(exp_formation="hexagon"),
        _with(exp_mode="hover"),
        _with(exp_colour="red"),  # unknown expected key
        _with(exp_size={"kind": "radius", "value_m": 3.0}),  # size and spacing both
        _with(expected="error"),  # no why
        _with(kind="followup", id="followup-900"),  # follow-up without after
        _with(after=[]),
        _with(id="paper-900"),  # id prefix does not match the kind
        _with(scenario="police-chase-9"),
        _with(extra=1),
    ],
)
def test_validator_rejects_a_bad_item(item: dict) -> None:
    assert cc.validate_item(item)


def test_validator_rejects_duplicates_and_a_moved_item(halves) -> None:
    dev, test = halves
    assert any("duplicate text" in e for e in cc.validate_corpus([*dev, dev[0]], test))
    assert any("seeded split" in e for e in cc.validate_corpus(dev[1:], [dev[0], *test]))


def test_search_polygon_must_match_its_bounds() -> None:
    item = {
        "id": "sar_region-900",
        "kind": "sar_region",
        "text": "Search the triangle (0,0), (100,0), (50,80)",
        "context": "sar",
        "expected": {
            "mode": "search",
            "region": [0, 0, 100, 80],
            "polygon": [[0, 0], [100, 0], [50, 80]],
            "on_detect": "circle",
            "altitude": None,
            "spacing": 2.0,
        },
    }
    assert cc.validate_item(item) == []
    item["expected"]["region"] = [0, 0, 100, 90]
    assert cc.validate_item(item)
    item["expected"]["region"] = [0, 0, 900, 900]  # also leaves the geofence
    item["expected"].pop("polygon")
    assert cc.validate_item(item)


# ------------------------------------------------------------ second development set
@pytest.fixture(scope="module")
def dev2() -> list[dict]:
    return cc.load(cc.DEV2)


def test_dev2_items_validate(dev2) -> None:
    problems = {it.get("id"): cc.validate_item(it, prefix=cc.DEV2_PREFIX) for it in dev2}
    problems = {k: v for k, v in problems.items() if v}
    assert not problems, problems


def test_dev2_as_a_whole(halves, dev2) -> None:
    dev, test = halves
    assert cc.validate_dev2(dev2, [*dev, *test, *cc.load(cc.REGRESSION)]) == []


def test_dev2_kinds_refusals_and_follow_ups(dev2) -> None:
    assert len(dev2) >= cc.MIN_DEV2
    got = Counter(it["kind"] for it in dev2)
    assert set(got) == {k.value for k in cc.Kind}
    assert all(got[k.value] >= 5 for k in cc.Kind), got
    refused = sum(it["expected"] == "error" for it in dev2)
    assert 0.2 <= refused / len(dev2) <= 0.35, refused
    for it in dev2:
        if it["kind"] == cc.Kind.FOLLOWUP and it["expected"] != "error":
            assert it.get("after"), it["id"]
    assert {it.get("scenario") for it in dev2} - {None} == cc.SCENARIOS


def test_dev2_rejects_a_repeated_text_and_a_wrong_prefix(halves, dev2) -> None:
    dev, _ = halves
    copied = {**dev2[0], "text": dev[0]["text"]}
    assert any("repeats" in e for e in cc.validate_dev2([copied, *dev2[1:]], dev))
    assert cc.validate_item(GOOD, prefix=cc.DEV2_PREFIX)  # 'chase-900' lacks 'dev2-'
    assert any("duplicate text" in e for e in cc.validate_dev2([*dev2, dev2[0]]))


#: The later development sets and the id prefix of each (dev10 onwards: ``d10-``).
LATER_PREFIX = {
    **{f"dev{n}": f"dev{n}-" for n in range(3, 10)},
    **{f"dev{n}": f"d{n}-" for n in range(10, 25)},
}
LATER_SETS = list(LATER_PREFIX)


@pytest.mark.parametrize("name", LATER_SETS)
def test_later_development_sets_are_valid_and_independent(name: str) -> None:
    """dev3..dev24: every item valid with its prefix, unique ids and texts, and no text that
    repeats the regression set, dev, test or another development set."""
    items = cc.load(cc.HERE / f"{name}.jsonl")
    prefix = LATER_PREFIX[name]
    errs = [f"{it.get('id')}: {e}" for it in items for e in cc.validate_item(it, prefix=prefix)]
    assert not errs, errs[:5]
    for key in ("id", "text"):
        vals = [cc.normalise_text(str(it[key])) if key == "text" else it[key] for it in items]
        assert len(set(vals)) == len(vals), f"{name}: duplicate {key}"
    others = [*cc.load(cc.DEV), *cc.load(cc.TEST), *cc.load(cc.REGRESSION)]
    for other in ["dev2", *LATER_SETS]:
        if other != name:
            others += cc.load(cc.HERE / f"{other}.jsonl")
    old = {cc.normalise_text(str(it.get("text", ""))) for it in others}
    repeats = [it["id"] for it in items if cc.normalise_text(str(it["text"])) in old]
    assert not repeats, repeats

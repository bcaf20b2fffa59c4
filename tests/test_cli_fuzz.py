"""Bounded fuzz of scenario files and CLI arguments: a slice of ``benchmarks/fuzz.py``.

The same hypothesis strategies as the benchmark (broken scenario files, random ``uavgent``
arguments, random ``parse`` texts), a few dozen examples each: a scenario file loads or
raises ``ScenarioError``; the CLI exits 0, 1 or 2 with no traceback.

The crashes the benchmark found (unchecked LLM option values) are fixed;
:data:`FOUND_CRASHES` keeps one exact input of each as a regression test: each is now a
one-line error with exit code 2.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from fuzz import (
    Family,
    Outcome,
    check_cli,
    check_scenario_file,
    cli_args,
    make_workspace,
    parse_args,
    run,
    scenario_file,
)
from hypothesis import HealthCheck, given, settings

FUZZ = settings(
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
)


#: Crash signature -> one exact input that crashed before the CLI validated the LLM options.
FOUND_CRASHES: dict[str, list[str]] = {
    # --llm-latency < 0 or nan: LatencyModel raises in uavgent/run/calls.py
    "ValueError in calls.py": ["run", "tiny-one.toml", "--no-snapshots", "--llm-latency", "-1"],
    # parse does not check --llm (run does): make_interpreter raises in llm/backends.py
    "ValueError in backends.py": ["parse", "Follow car1.", "--llm", "gpt"],
    # --llm-timeout <= 0 or nan with --llm embedded/openai: LLMConfig raises in llm/client.py
    "ValueError in client.py": ["parse", "Follow car1.", "--llm", "embedded", "--llm-timeout", "0"],
    # --llm openai with a base URL that is not a URL: probe() -> urllib / httpx raise
    "ValueError in request.py": [
        *("run", "tiny-one.toml", "--no-snapshots", "--llm", "openai"),
        *("--llm-base-url", "not a url"),
    ],
    "InvalidURL in _urlparse.py": [
        *("run", "tiny-one.toml", "--no-snapshots", "--llm", "openai"),
        *("--llm-base-url", "http://[::1"),
    ],
}


@pytest.fixture(scope="module")
def workspace(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return make_workspace(tmp_path_factory.mktemp("fuzz-workspace"))


@settings(FUZZ, max_examples=150)
@given(raw=scenario_file())
def test_fuzz_scenario_file_loads_or_is_refused(workspace: Path, raw: bytes) -> None:
    verdict = check_scenario_file(raw, workspace)
    assert verdict.outcome is not Outcome.CRASH, verdict.why


@settings(FUZZ, max_examples=60)
@given(args=cli_args())
def test_fuzz_cli_arguments_exit_0_1_2(workspace: Path, args: list[str]) -> None:
    verdict = check_cli(args, workspace)
    assert verdict.outcome is not Outcome.CRASH, verdict.why


@settings(FUZZ, max_examples=40)
@given(args=parse_args())
def test_fuzz_parse_texts_exit_0_1_2(workspace: Path, args: list[str]) -> None:
    verdict = check_cli(args, workspace)
    assert verdict.outcome is not Outcome.CRASH, verdict.why


def test_benchmark_counts_every_case() -> None:
    tallies = run(n=20, seed=3)
    assert set(tallies) == set(Family)
    assert sum(t.cases for t in tallies.values()) == 20
    for t in tallies.values():
        assert t.ok + t.refused + t.crashes == t.cases


@pytest.mark.parametrize("signature", sorted(FOUND_CRASHES))
def test_found_crash_is_a_clear_error(workspace: Path, signature: str) -> None:
    verdict = check_cli(FOUND_CRASHES[signature], workspace)
    assert verdict.outcome is not Outcome.CRASH, verdict.why

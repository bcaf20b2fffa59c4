"""Command line: ``uavgent scenarios | run | parse | serve | replay``."""

from __future__ import annotations

import json
import tempfile
from pathlib import Path
from typing import Annotated

import numpy as np
import typer
from rich.console import Console
from rich.markup import escape
from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn
from rich.table import Table

from uavgent.intent import IntentError

app = typer.Typer(
    add_completion=False,
    no_args_is_help=True,
    help="Language-guided distributed control of drone swarms (UAVgent).",
)
console = Console()
err_console = Console(stderr=True)


def _print_error(message: str) -> None:
    """``error: message`` as one line on stderr, printed literally (no markup, emoji, wrap)."""
    err_console.print(
        "[red]error:[/red] " + escape(message), soft_wrap=True, emoji=False, highlight=False
    )


def _print_warning(message: str) -> None:
    """``warning: message`` as one line on stderr, printed literally."""
    err_console.print(
        "[yellow]warning:[/yellow] " + escape(message), soft_wrap=True, emoji=False, highlight=False
    )


def _out_problem(out: Path) -> str | None:
    """Why results cannot be written to the directory ``out`` (created if need be), or None."""
    if out.exists() and not out.is_dir():
        return f"--out {out}: exists and is not a directory"
    try:
        out.mkdir(parents=True, exist_ok=True)
        with tempfile.TemporaryFile(dir=out):
            pass
    except OSError as exc:
        return f"--out {out}: cannot write there ({exc.strerror or exc})"
    return None


@app.command()
def scenarios() -> None:
    """List the built-in scenarios."""
    from uavgent.run.scenario import builtin_scenarios, load_scenario

    table = Table(title="Built-in scenarios")
    table.add_column("name")
    table.add_column("drones", justify="right")
    table.add_column("targets", justify="right")
    table.add_column("duration (s)", justify="right")
    table.add_column("commands")
    for name in sorted(builtin_scenarios()):
        sc = load_scenario(name)
        table.add_row(
            name,
            str(sc.n_drones),
            str(sc.targets.n_targets),
            f"{sc.duration:g}",
            " | ".join(c.text for c in sc.commands),
        )
    console.print(table)


LLM_HELP = "interpreter/verifier backend: rules (embedded, default), embedded (SmolLM2), openai"


def _llm_option_problem(
    llm: str, base_url: str | None, timeout: float | None, latency: float | None = None
) -> str | None:
    """Why the LLM options cannot be used (one line), or None."""
    import math
    from urllib.parse import urlsplit

    if llm not in ("rules", "embedded", "openai"):
        return f"--llm must be rules, embedded or openai, not {llm!r}"
    if timeout is not None and not (math.isfinite(timeout) and timeout > 0):
        return f"--llm-timeout must be a finite number of seconds > 0, got {timeout}"
    if latency is not None and not (math.isfinite(latency) and latency >= 0):
        return f"--llm-latency must be a finite number of seconds >= 0, got {latency}"
    if base_url is not None:
        try:
            parts = urlsplit(base_url)
            port_ok = parts.port is None or parts.port > 0
        except ValueError:
            parts, port_ok = None, False
        if parts is None or parts.scheme not in ("http", "https") or not parts.hostname:
            return f"--llm-base-url must be an http(s) URL, got {base_url!r}"
        if not port_ok:
            return f"--llm-base-url has an invalid port: {base_url!r}"
    return None


def _llm_backends(llm: str, base_url, model, timeout, supervisor, sink, formations: bool):
    """(interpreter, verifier, formation generator) for ``--llm``; rules when unreachable."""
    from uavgent.middle.verifier import RuleVerifier
    from uavgent.outer.interpreter import RuleInterpreter

    if llm == "rules":
        return RuleInterpreter(), RuleVerifier(supervisor), None
    from uavgent.llm.backends import make_formation, make_interpreter, make_verifier
    from uavgent.llm.client import LLMError, LLMUnavailable, probe

    try:
        if llm == "openai":
            probe(base_url=base_url, model=model, timeout=timeout)
        interp = make_interpreter(llm, base_url, model, timeout, sink.push)
        verif = make_verifier(llm, supervisor, base_url, model, timeout, sink.push)
        form = make_formation(llm, base_url, model, timeout, sink.push) if formations else None
    except (LLMUnavailable, LLMError) as exc:
        err_console.print(f"[yellow]warning:[/yellow] {exc}; continuing with the embedded rules")
        return RuleInterpreter(), RuleVerifier(supervisor), None
    return interp, verif, form


@app.command()
def run(
    scenario: Annotated[str, typer.Argument(help="built-in name or path to a TOML file")],
    out: Annotated[Path | None, typer.Option(help="output directory")] = None,
    seed: Annotated[int | None, typer.Option(help="override the scenario's seed")] = None,
    snapshots: Annotated[bool, typer.Option(help="write PNG snapshots")] = True,
    llm: Annotated[str, typer.Option(help=LLM_HELP)] = "rules",
    llm_base_url: Annotated[
        str | None, typer.Option(help="OpenAI-compatible URL (env UAVGENT_LLM_BASE_URL)")
    ] = None,
    llm_model: Annotated[str | None, typer.Option(help="model (env UAVGENT_LLM_MODEL)")] = None,
    llm_timeout: Annotated[float | None, typer.Option(help="seconds per LLM call")] = None,
    llm_formations: Annotated[
        bool, typer.Option(help="also ask the LLM for formation offsets (validated)")
    ] = False,
    clock: Annotated[str, typer.Option(help="lockstep (sim waits for the LLM) or realtime")] = (
        "lockstep"
    ),
    llm_latency: Annotated[
        float | None, typer.Option(help="realtime: fixed latency model in s (reproducible)")
    ] = None,
    export: Annotated[
        list[str] | None,
        typer.Option(help="also write mcap, rerun, mp4 or all (repeatable; see `export`)"),
    ] = None,
    check_period: Annotated[
        str | None,
        typer.Option(help="'auto' (chosen from the bound at each check) or seconds"),
    ] = None,
) -> None:
    """Run a scenario and write metrics.json, events.jsonl, trajectory.npz and snapshots."""
    from uavgent.run.events import EventLog
    from uavgent.run.mission import EventSink, Mission
    from uavgent.run.scenario import ScenarioError, load_scenario, with_check_period

    problem = _llm_option_problem(llm, llm_base_url, llm_timeout, llm_latency)
    if problem is not None:
        _print_error(problem)
        raise typer.Exit(2)
    if clock not in ("lockstep", "realtime"):
        _print_error(f"--clock must be lockstep or realtime, not {clock!r}")
        raise typer.Exit(2)
    formats = _export_formats(export) if export else ()
    try:
        sc = load_scenario(scenario, seed=seed)
        if check_period is not None:
            sc = with_check_period(sc, check_period)
    except ScenarioError as exc:
        _print_error(str(exc))
        raise typer.Exit(2) from exc
    out = out or Path("runs") / sc.name
    problem = _out_problem(out)
    if problem is not None:
        _print_error(problem)
        raise typer.Exit(2)
    events = EventLog(out / "events.jsonl")
    if llm_formations and clock == "realtime":
        # formation offsets are generated while planning; an LLM there would block the loop
        err_console.print(
            "[yellow]warning:[/yellow] --llm-formations needs --clock lockstep; "
            "using the embedded formation generator"
        )
        llm_formations = False
    sink = EventSink()
    interp, verif, form = _llm_backends(
        llm, llm_base_url, llm_model, llm_timeout, sc.supervisor, sink, llm_formations
    )
    mission = Mission(
        sc, interp, verif, events, clock=clock, latency=llm_latency, sink=sink, formation=form
    )
    with Progress(
        TextColumn(f"[bold]{sc.name}[/bold]"),
        BarColumn(),
        TextColumn("{task.percentage:>3.0f}%"),
        TimeElapsedColumn(),
        console=console,
        transient=True,
    ) as bar:
        task = bar.add_task("run", total=1.0)
        try:
            result = mission.run(progress=lambda f: bar.update(task, completed=f))
        finally:
            events.close()  # the events so far reach the file even if the run fails
    (out / "metrics.json").write_text(json.dumps(result.metrics, indent=2, allow_nan=False))
    from uavgent.run.export.rundata import trajectory_arrays

    np.savez_compressed(out / "trajectory.npz", **trajectory_arrays(result, sc.targets.names))
    pngs = []
    if snapshots:
        from uavgent.run.plotting import save_snapshots

        pngs = save_snapshots(result, out, sc.targets.names)
        from uavgent.run.plotting import save_theory_plot

        periods = [(c.t, c.period) for c in mission.supervisor.schedules]
        pngs.append(save_theory_plot(out / "theory.png", mission.monitor.history, periods, sc.name))
    _print_summary(result.metrics)
    for ev in result.events.of_kind("stiffness_warning"):
        d = ev.data
        err_console.print(
            f"[yellow]warning[/yellow] at t={ev.t:.1f} s: {d['reason']} "
            f"(gain x λ_max / rate = {d['k_h_lambda_max']:g} >= 2); largest stable gain "
            f"{d['largest_stable_gain']:g} 1/s"
        )
    for ev in result.events.of_kind("command_rejected"):
        err_console.print(
            f"[yellow]rejected command[/yellow] at t={ev.t:.1f} s: {ev.data['reason']}"
        )
    console.print(
        f"results in [bold]{out}[/bold]: metrics.json, events.jsonl, trajectory.npz"
        + (f", {len(pngs)} snapshots" if pngs else "")
    )
    if formats:
        _export(out, formats, out)


def _export_formats(values: list[str]) -> tuple:
    """The ``--export``/``--format`` names as formats; a bad name is a one-line error."""
    from uavgent.run.export import ExportError, parse_formats

    try:
        return parse_formats(values)
    except ExportError as exc:
        _print_error(str(exc))
        raise typer.Exit(2) from exc


def _export(run_dir: Path, formats: tuple, out: Path) -> None:
    from uavgent.run.export import ExportError, export_run

    try:
        with console.status(f"exporting {', '.join(f.value for f in formats)}"):
            paths = export_run(run_dir, formats, out)
    except ExportError as exc:
        _print_error(str(exc))
        raise typer.Exit(1) from exc
    console.print("exported " + ", ".join(str(p) for p in paths))


@app.command("export")
def export_cmd(
    run_dir: Annotated[Path, typer.Argument(help="a finished run directory (uavgent run --out)")],
    format: Annotated[
        list[str], typer.Option("--format", "-f", help="mcap, rerun, mp4 or all (repeatable)")
    ] = ["all"],  # noqa: B006 (typer reads the default)
    out: Annotated[Path | None, typer.Option(help="output directory (default: RUN_DIR)")] = None,
) -> None:
    """Write a finished run as run.mcap (Foxglove), run.rrd (Rerun) and/or run.mp4."""
    formats = _export_formats(format)
    if not run_dir.is_dir():
        _print_error(f"{run_dir}: not a directory (a run directory of uavgent run --out)")
        raise typer.Exit(1)
    problem = _out_problem(out or run_dir)
    if problem is not None:
        _print_error(problem)
        raise typer.Exit(2)
    _export(run_dir, formats, out or run_dir)


@app.command()
def sweep(
    scenario: Annotated[str, typer.Argument(help="built-in name or path to a TOML file")],
    seeds: Annotated[int, typer.Option(help="runs per parameter combination (seeds 0..N-1)")],
    out: Annotated[Path, typer.Option(help="output directory")],
    param: Annotated[
        list[str] | None,
        typer.Option(help="scenario key=v1,v2 (TOML values; repeatable): every combination"),
    ] = None,
    engine: Annotated[
        str, typer.Option(help="dask (default, measured: decision 027), ray or local")
    ] = "",
    address: Annotated[
        str | None, typer.Option(help="an existing cluster (ray://... or a dask scheduler)")
    ] = None,
    workers: Annotated[
        int | None, typer.Option(help="workers of a local cluster (default: cores)")
    ] = None,
    first_seed: Annotated[int, typer.Option(help="first seed")] = 0,
    vary: Annotated[
        str, typer.Option(help="scenario (seed only) or targets-in-region (also the targets)")
    ] = "scenario",
    plots: Annotated[bool, typer.Option(help="write PNG plots into the report")] = True,
) -> None:
    """Monte-Carlo sweep: every --param combination x seed of SCENARIO on Ray or Dask; writes
    results.csv, summary.json, plots and report.html."""
    from uavgent.run.sweep import DEFAULT_ENGINE, SweepError, SweepSpec, run_sweep

    try:
        spec = SweepSpec.build(scenario, seeds, param or [], vary, first_seed=first_seed)
    except SweepError as exc:
        _print_error(str(exc))
        raise typer.Exit(2) from exc
    problem = _out_problem(out)
    if problem is not None:
        _print_error(problem)
        raise typer.Exit(2)
    n = len(spec.tasks())
    failed = 0
    with Progress(
        TextColumn(f"[bold]sweep {escape(scenario)}[/bold]"),
        BarColumn(),
        TextColumn("{task.completed}/{task.total} runs"),
        TextColumn("{task.fields[failed]} failed"),
        TimeElapsedColumn(),
        console=console,
    ) as bar:
        task = bar.add_task("sweep", total=n, failed=0)

        def progress(done: int, total: int, row: dict) -> None:
            nonlocal failed
            failed += bool(row.get("error"))
            bar.update(task, completed=done, failed=failed)

        try:
            summary = run_sweep(
                spec,
                out,
                engine or DEFAULT_ENGINE,
                workers=workers,
                address=address,
                progress=progress,
                plots=plots,
            )
        except SweepError as exc:
            _print_error(str(exc))
            raise typer.Exit(2) from exc
    head = summary["sweep"]
    console.print(
        f"{head['runs']} runs ({head['failed']} failed) on {head['engine']} "
        f"({head['workers']} worker{'s' * (head['workers'] != 1)}) in {head['wall_time_s']:.1f} s "
        f"(engine start-up {head['engine_startup_s']:.1f} s); "
        f"results in [bold]{out}[/bold]: " + ", ".join(summary["files"])
    )


def _print_summary(m: dict) -> None:
    console.print(
        f"[bold]{m['scenario']}[/bold] seed {m['seed']}: {m['drones']} drones, "
        f"{m['sim_duration_s']:.0f} s simulated in {m['wall_time_s']:.1f} s; "
        f"{m['checks']} checks, {m['corrections']} corrections"
    )
    if m["final"]:
        t = Table()
        for col in ("targets", "formation", "size", "RMSE (m)", "centroid err (m)"):
            t.add_column(col)
        for g in m["final"]:
            t.add_row(
                ",".join(g["targets"]) or "-",
                g["formation"],
                str(g["size"]),
                f"{g['formation_rmse_m']:.3f}",
                f"{g['centroid_error_m']:.3f}",
            )
        console.print(t)
    if "search" in m:
        s = m["search"]
        console.print(
            f"search: detected={s['detected']} at {s['time_to_detection_s']} s, "
            f"{s['waypoint_reassignments']} waypoint reassignments, "
            f"{s['expansions']} expansions"
        )


def _parse_one(mission_of, text: str, after: list[str], at: float) -> tuple[dict, bool]:
    """Interpret ``text`` after the commands ``after``, grounded as a run of the scenario
    at sim time ``at`` (targets where they are then; drones at their start).

    Returns the JSON record (``intent``, ``readback``, ``source`` or ``error``, ``words``)
    and whether it was interpreted.
    """
    from uavgent.outer.base import read

    mission = mission_of()
    state = mission.initial_state(at)
    record: dict = {"text": text, "after": list(after)}
    for k, previous in enumerate(after):
        if not mission.command(state, previous):
            why = mission.events.of_kind("command_rejected")[-1].data
            record.update(
                error=f"previous command {k + 1} ({previous!r}) was rejected: {why['reason']}",
                words=why.get("words", []),
            )
            return record, False
    try:
        got = read(mission.interpreter, text, mission.context(), mission.supervisor.intent)
    except IntentError as exc:
        record.update(error=str(exc), words=list(exc.words))
        return record, False
    record.update(
        source=got.backend.value,
        readback=got.intent.describe(),
        intent=got.intent.model_dump(mode="json"),
    )
    return record, True


@app.command()
def parse(
    text: Annotated[str | None, typer.Argument(help="the operator's command")] = None,
    scenario: Annotated[
        str, typer.Option(help="ground names and limits as a run of this scenario does")
    ] = "police-chase-1",
    after: Annotated[
        list[str] | None,
        typer.Option(help="a previous command, applied first (repeatable, in order)"),
    ] = None,
    at: Annotated[
        float,
        typer.Option(help="sim time (s) of the command: targets where they are then", min=0),
    ] = 0.0,
    batch: Annotated[
        Path | None,
        typer.Option(help='JSON lines {"text", "after"?} -> one JSON line per command'),
    ] = None,
    llm: Annotated[str, typer.Option(help=LLM_HELP)] = "rules",
    llm_base_url: Annotated[str | None, typer.Option(help="OpenAI-compatible URL")] = None,
    llm_model: Annotated[str | None, typer.Option(help="model name")] = None,
    llm_timeout: Annotated[float | None, typer.Option(help="seconds per LLM call")] = None,
) -> None:
    """Interpret a command as a run of SCENARIO would (after --after commands); print the
    read-back and the intent as JSON.  --batch FILE interprets one command per line."""
    from uavgent.run.mission import EventSink, Mission
    from uavgent.run.scenario import ScenarioError, load_scenario

    if (text is None) == (batch is None):
        _print_error("give a command TEXT or --batch FILE (one of them)")
        raise typer.Exit(2)
    problem = _llm_option_problem(llm, llm_base_url, llm_timeout)
    if problem is not None:
        _print_error(problem)
        raise typer.Exit(2)
    try:
        sc = load_scenario(scenario)
    except ScenarioError as exc:
        _print_error(str(exc))
        raise typer.Exit(2) from exc
    sink = EventSink()
    interp, _, _ = _llm_backends(
        llm, llm_base_url, llm_model, llm_timeout, sc.supervisor, sink, False
    )

    def mission_of() -> Mission:
        return Mission(sc, interp, sink=sink)

    if batch is not None:
        items = _batch_items(batch)
        for item in items:
            record, _ = _parse_one(mission_of, item["text"], item.get("after", []), at)
            print(json.dumps(record, ensure_ascii=False), flush=True)
        return
    record, ok = _parse_one(mission_of, text, list(after or []), at)
    for kind, data in sink.drain():
        if kind in ("llm_fallback", "interpretation_conflict"):
            err_console.print(
                f"{kind}: " + escape(str(data.get("reason") or data.get("differences"))),
                highlight=False,
            )
    if not ok:
        _print_error("cannot interpret: " + record["error"])
        raise typer.Exit(1)
    console.print(escape(record["readback"]), highlight=False, soft_wrap=True)
    console.print_json(json.dumps(record["intent"]))


@app.command()
def serve(
    scenario: Annotated[
        str, typer.Argument(help="built-in name or path to a TOML file (its world)")
    ] = "police-chase-1",
    port: Annotated[int, typer.Option(help="TCP port")] = 8000,
    host: Annotated[str, typer.Option(help="address to bind; non-local: no authentication")] = (
        "127.0.0.1"
    ),
    browser: Annotated[bool, typer.Option(help="open the page in a browser")] = True,
    timeline: Annotated[bool, typer.Option(help="also run the scenario's timed commands")] = False,
    seed: Annotated[int | None, typer.Option(help="override the scenario's seed")] = None,
    speed: Annotated[str, typer.Option(help="1, 5, 20 or max (sim s per wall s)")] = "1",
    paused: Annotated[bool, typer.Option(help="start paused")] = False,
    llm: Annotated[str, typer.Option(help=LLM_HELP)] = "rules",
    llm_base_url: Annotated[str | None, typer.Option(help="OpenAI-compatible URL")] = None,
    llm_model: Annotated[str | None, typer.Option(help="model name")] = None,
    llm_timeout: Annotated[float | None, typer.Option(help="seconds per LLM call")] = None,
    clock: Annotated[str, typer.Option(help="lockstep or realtime (LLM calls)")] = "lockstep",
) -> None:
    """Operator console: a live mission in the browser (type commands, watch, see decisions)."""
    from uavgent.console.app import ConsoleError, serve_live

    problem = _llm_option_problem(llm, llm_base_url, llm_timeout)
    if problem is not None:
        _print_error(problem)
        raise typer.Exit(2)

    def backends(sc, sink):
        return _llm_backends(llm, llm_base_url, llm_model, llm_timeout, sc.supervisor, sink, False)

    try:
        serve_live(
            scenario,
            seed=seed,
            timeline=timeline,
            host=host,
            port=port,
            open_browser=browser,
            clock=clock,
            speed=speed,
            paused=paused,
            backends=None if llm == "rules" else backends,
            warn=_print_warning,
            say=lambda m: console.print(escape(m), highlight=False, soft_wrap=True),
        )
    except ConsoleError as exc:
        _print_error(str(exc))
        raise typer.Exit(2) from exc


@app.command()
def replay(
    run_dir: Annotated[Path, typer.Argument(help="a directory written by `uavgent run`")],
    port: Annotated[int, typer.Option(help="TCP port")] = 8000,
    host: Annotated[str, typer.Option(help="address to bind; non-local: no authentication")] = (
        "127.0.0.1"
    ),
    browser: Annotated[bool, typer.Option(help="open the page in a browser")] = True,
    speed: Annotated[str, typer.Option(help="1, 5, 20 or max (sim s per wall s)")] = "1",
    paused: Annotated[bool, typer.Option(help="start paused at t = 0")] = False,
) -> None:
    """Open a finished run (trajectory + events) in the console, with a time slider."""
    from uavgent.console.app import ConsoleError, serve_replay

    try:
        serve_replay(
            run_dir,
            host=host,
            port=port,
            open_browser=browser,
            speed=speed,
            paused=paused,
            warn=_print_warning,
            say=lambda m: console.print(escape(m), highlight=False, soft_wrap=True),
        )
    except ConsoleError as exc:
        _print_error(str(exc))
        raise typer.Exit(2) from exc


def _batch_items(path: Path) -> list[dict]:
    """The lines of a --batch file, each ``{"text": str, "after": [str, ...]?}``."""
    try:
        lines = path.read_text(encoding="utf-8").splitlines()
    except (OSError, UnicodeDecodeError) as exc:
        _print_error(f"--batch {path}: cannot read ({exc})")
        raise typer.Exit(2) from exc
    items = []
    for n, line in enumerate(lines, 1):
        if not line.strip():
            continue
        try:
            item = json.loads(line)
        except json.JSONDecodeError as exc:
            _print_error(f"--batch {path}:{n}: not JSON ({exc.msg})")
            raise typer.Exit(2) from exc
        ok = (
            isinstance(item, dict)
            and isinstance(item.get("text"), str)
            and set(item) <= {"text", "after"}
            and isinstance(item.get("after", []), list)
            and all(isinstance(a, str) for a in item.get("after", []))
        )
        if not ok:
            want = '{"text": str, "after": [str, ...]}'
            _print_error(f"--batch {path}:{n}: expected {want}, got {line[:80]}")
            raise typer.Exit(2)
        items.append(item)
    return items


if __name__ == "__main__":  # pragma: no cover
    app()

"""Language benchmark: command interpretation and verification accuracy per backend.

For every available backend -- ``rules`` always, ``embedded`` when llama-cpp-python and
the SmolLM2 model are installed, ``openai`` when ``--base-url`` is given -- it runs the
operator-command corpus (``benchmarks/language_corpus.jsonl``) and prints per-field
accuracy (mode, targets, formation, spacing, altitude, even_split, region, ...), whole
intent accuracy, rejection correctness, LLM invalid-answer and fallback rates and latency
p50/p95. It then measures the verifier on recorded states
(:func:`verification_states.verification_states`: consistent, merged, reconverged,
unbalanced, distorted) against the construction labels (which the numeric RuleVerifier
reproduces), and turns the false-alarm / miss rates into the two-state chain of the paper
(``a = P(C->W)`` ~ false-alarm rate, ``b = P(W->C)`` ~ 1 - miss rate) to evaluate
:func:`uavgent.theory.bounds.long_run_bound` and :func:`uavgent.theory.bounds.horizon_bound` with the
example constants printed below.

Usage::

    python benchmarks/language.py [--backends rules,embedded,openai] [--limit N]
        [--base-url URL --model NAME] [--timeout S] [--threads N] [--states N] [--json]
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np
from verification_states import verification_states

from uavgent.intent import Intent, IntentError, InterpretContext, SearchRegion
from uavgent.llm import (
    LLMConfig,
    LLMInterpreter,
    LLMStats,
    LLMUnavailable,
    LLMVerifier,
    find_smollm2,
    make_chat,
)
from uavgent.middle.supervisor import SupervisorConfig
from uavgent.middle.verifier import RuleVerifier
from uavgent.outer.interpreter import RuleInterpreter
from uavgent.theory.bounds import horizon_bound, long_run_bound

CORPUS = Path(__file__).with_name("language_corpus.jsonl")
FIELDS = (
    "mode",
    "targets",
    "formation",
    "spacing",
    "altitude",
    "even_split",
    "region",
    "on_detect",
    "hold_position",
)
CARS = ("car1", "car2", "car3")
LABELS = {"car1": "red car", "car2": "blue car", "car3": "white van"}
FOREST = SearchRegion.box(0, 0, 200, 150)
LAKE = SearchRegion.box(250, 0, 350, 80)

CONTEXTS: dict[str, InterpretContext] = {
    "cars": InterpretContext(
        n_drones=24, target_names=CARS, target_labels=LABELS, altitude_band=(2.0, 60.0)
    ),
    "cars_live": InterpretContext(
        n_drones=24,
        target_names=CARS,
        target_labels=LABELS,
        altitude_band=(2.0, 60.0),
        current_groups=(("car1",), ("car2",), ("car3",)),
    ),
    "sar": InterpretContext(
        n_drones=8,
        target_names=("person",),
        target_labels={"person": "missing person"},
        regions={"forest": FOREST, "lake": LAKE},
        geofence=SearchRegion.box(-100, -100, 500, 300),
        altitude_band=(0.5, 60.0),
    ),
}
_RULES = RuleInterpreter()
_DRAGNET = (
    "Three suspects are attempting to escape. Form a circle like a coordinated police "
    "dragnet and track all three targets."
)


def current_intents() -> dict[str, Intent]:
    """The named current intents edits start from (grounded by the rules, deterministic)."""
    cars = CONTEXTS["cars"]
    dragnet = _RULES.interpret(_DRAGNET, cars)
    return {
        "grid_all": _RULES.interpret("Follow the group of cars in a grid formation.", cars),
        "dragnet": dragnet,
        "car1_circle": _RULES.interpret("Track car 1 in a circle at 10 m", cars),
        "stopped": _RULES.interpret("Stop tracking all the targets.", cars, dragnet),
    }


def load_corpus(path: Path = CORPUS) -> list[dict]:
    with path.open(encoding="utf-8") as f:
        return [json.loads(line) for line in f if line.strip()]


# ------------------------------------------------------------------------- scoring
def _formation_of(intent: Intent, target: str) -> str | None:
    for g in intent.groups:
        if g.all_targets or target in g.targets:
            return g.formation or intent.formation
    return None


def score(intent: Intent | None, exp: dict[str, Any]) -> dict[str, bool]:
    """Field -> correct, for the fields ``exp`` names (``intent`` None: rejected)."""
    if exp.get("reject"):
        return {"reject": intent is None}
    out: dict[str, bool] = {"reject": intent is not None}
    for f in FIELDS:
        if f not in exp and not (f == "formation" and "formations" in exp):
            continue
        if intent is None:
            out[f] = False
            continue
        want = exp.get(f)
        if f == "targets":
            if want == "all":
                ok = len(intent.groups) == 1 and (
                    intent.groups[0].all_targets or set(intent.groups[0].targets) == set(CARS)
                )
            else:
                got = {frozenset(g.targets) for g in intent.groups if not g.all_targets}
                ok = got == {frozenset(t) for t in want} and len(intent.groups) == len(want)
        elif f == "formation":
            if "formations" in exp:
                ok = all(_formation_of(intent, t) == s for t, s in exp["formations"].items())
            elif intent.groups:
                ok = all((g.formation or intent.formation) == want for g in intent.groups)
            else:
                ok = intent.formation == want
        elif f in ("spacing", "altitude"):
            got = getattr(intent, f)
            ok = (got is None and want is None) or (
                got is not None and want is not None and abs(got - want) <= 1e-3 * max(1, want)
            )
        elif f == "region":
            r = intent.search_region
            ok = r is not None and bool(np.allclose(r.bounds(), want, atol=1.0))
        else:
            ok = getattr(intent, f) == want
        out[f] = bool(ok)
    return out


# ------------------------------------------------------------------------ backends
def available_backends(base_url: str | None) -> list[str]:
    names = ["rules"]
    if importlib.util.find_spec("llama_cpp") is not None and find_smollm2():
        names.append("embedded")
    if base_url:
        names.append("openai")
    return names


def _config(name: str, args) -> LLMConfig:
    return LLMConfig.from_flags(
        name,
        base_url=args.base_url,
        model=args.model,
        timeout=args.timeout,
        n_threads=args.threads,
    )


def run_commands(name: str, corpus: list[dict], args) -> dict:
    """Interpret the corpus with backend ``name``; per-field accuracy and LLM rates."""
    currents = current_intents()
    stats = LLMStats()
    events: list[tuple[str, dict]] = []
    if name == "rules":
        interp = _RULES
    else:
        cfg = _config(name, args)
        interp = LLMInterpreter(
            make_chat(cfg), cfg, _RULES, lambda k, **d: events.append((k, d)), stats
        )
    per_field: dict[str, list[bool]] = {}
    whole: list[bool] = []
    latencies: list[float] = []
    fallbacks = llm_answered = llm_answered_ok = 0
    should_reject = rejected_ok = false_reject = 0
    rows = []
    for item in corpus:
        ctx = CONTEXTS[item["context"]]
        cur = currents[item["current"]] if item.get("current") else None
        exp = item["expected"]
        events.clear()
        t0 = time.perf_counter()
        try:
            intent: Intent | None = interp.interpret(item["text"], ctx, cur)
            err = ""
        except IntentError as exc:
            intent, err = None, str(exc)
        latencies.append(time.perf_counter() - t0)
        sc = score(intent, exp)
        for f, ok in sc.items():
            if f != "reject":
                per_field.setdefault(f, []).append(ok)
        ok_all = all(sc.values())
        whole.append(ok_all)
        if exp.get("reject"):
            should_reject += 1
            rejected_ok += intent is None
        else:
            false_reject += intent is None
        fell = any(k == "llm_fallback" for k, _ in events)
        fallbacks += fell
        answered = any(k == "llm_call" and d["outcome"] == "ok" for k, d in events)
        llm_answered += answered
        llm_answered_ok += answered and ok_all
        if args.progress and len(rows) % 10 == 9:
            print(f"{name}: {len(rows) + 1}/{len(corpus)} commands", file=sys.stderr, flush=True)
        rows.append(
            {
                "text": item["text"],
                "ok": ok_all,
                "wrong": [f for f, v in sc.items() if not v],
                "fallback": fell,
                "error": err,
            }
        )
    n = len(corpus)
    lat = np.asarray(latencies)
    summary = stats.llm_summary().get("interpreter", {})
    accept = n - should_reject
    return {
        "backend": name,
        "commands": n,
        "field_accuracy": {f: round(float(np.mean(v)), 3) for f, v in per_field.items()},
        "field_counts": {f: len(v) for f, v in per_field.items()},
        "whole_intent_accuracy": round(float(np.mean(whole)), 3),
        "rejection_recall": round(rejected_ok / should_reject, 3) if should_reject else None,
        "false_rejection_rate": round(false_reject / accept, 3) if accept else None,
        "llm_calls": summary.get("calls", 0),
        "invalid_answer_rate": summary.get("invalid_rate"),
        "timeouts": summary.get("timeouts", 0),
        "fallback_rate": round(fallbacks / n, 3) if name != "rules" else None,
        "llm_answered_rate": round(llm_answered / n, 3) if name != "rules" else None,
        "llm_answered_accuracy": round(llm_answered_ok / llm_answered, 3) if llm_answered else None,
        "latency_p50_s": round(float(np.percentile(lat, 50)), 4),
        "latency_p95_s": round(float(np.percentile(lat, 95)), 4),
        "failures": [r for r in rows if not r["ok"]],
    }


# ----------------------------------------------------------------------- verifier
#: Example constants for the bound (state them with the result): graph eigenvalue λ,
#: disturbance level w̄ (m/s), reference jump J̄ (m), checking period Δt (s),
#: specification gaps ε_C, ε_W (m), horizon K checks, initial error η0 (m).
BOUND_EXAMPLE = {
    "lam": 0.5,
    "w_bar": 0.5,
    "j_bar": 2.0,
    "delta_t": 5.0,
    "eps_c": 0.5,
    "eps_w": 10.0,
    "K": 20,
    "p0": 0.0,
    "eta0": 5.0,
}


def _bounds(false_alarm: float, miss: float) -> dict:
    a, b = float(false_alarm), 1.0 - float(miss)
    ex = BOUND_EXAMPLE
    out: dict[str, Any] = {"a": round(a, 4), "b": round(b, 4)}
    if a + b <= 0:
        out.update(pi_w=None, long_run_bound_m=None, horizon_bound_m=None)
        return out
    lr = long_run_bound(
        ex["delta_t"], ex["lam"], ex["w_bar"], ex["j_bar"], ex["eps_c"], ex["eps_w"], a, b
    )
    hb = horizon_bound(
        ex["K"],
        ex["delta_t"],
        ex["lam"],
        ex["w_bar"],
        ex["j_bar"],
        ex["eps_c"],
        ex["eps_w"],
        ex["p0"],
        a,
        b,
        ex["eta0"],
    )
    out.update(
        pi_w=round(a / (a + b), 4),
        long_run_bound_m=round(lr.total, 3),
        long_run_specification_m=round(lr.specification, 3),
        horizon_bound_m=round(hb.total, 3),
    )
    return out


def run_verifier(name: str, n_states: int, args) -> dict:
    """False-alarm / miss rates of backend ``name`` on recorded states, and the bound."""
    n_wrong = max(1, n_states // 8)
    states = verification_states(n_consistent=n_states - 4 * n_wrong, n_per_wrong_kind=n_wrong)
    sup = SupervisorConfig()
    verdicts_raw, verdicts_eff, truth = [], [], []
    no_decision = 0
    lat: list[float] = []
    stats = LLMStats()
    ver = None
    if name != "rules":
        cfg = _config(name, args)
        ver = LLMVerifier(make_chat(cfg), cfg, RuleVerifier(sup), stats=stats)
    for s in states:
        truth.append(s.wrong)
        rule = RuleVerifier(sup)
        t0 = time.perf_counter()
        if ver is None:
            d = rule.verify(s.intent, s.plan, s.obs, s.clusters)
            verdicts_raw.append(d.correct)
            verdicts_eff.append(d.correct)
        else:
            ver.fallback = rule  # fresh numeric state per recorded check
            d = ver.verify(s.intent, s.plan, s.obs, s.clusters)
            llm = d.findings.get("llm", {})
            if llm.get("decision", True) is None:
                no_decision += 1
                verdicts_raw.append(False)  # no answer: no correction requested
            else:
                verdicts_raw.append(bool(llm["feedback"]))
            verdicts_eff.append(d.correct)
        lat.append(time.perf_counter() - t0)
    truth_a = np.asarray(truth)

    def rates(v):
        v = np.asarray(v)
        fa = float(np.mean(v[~truth_a])) if (~truth_a).any() else 0.0
        miss = float(np.mean(~v[truth_a])) if truth_a.any() else 0.0
        return fa, miss

    fa_raw, miss_raw = rates(verdicts_raw)
    fa_eff, miss_eff = rates(verdicts_eff)
    out = {
        "backend": name,
        "states": len(states),
        "wrong_states": int(truth_a.sum()),
        "no_decision_rate": round(no_decision / len(states), 3) if ver else None,
        "verdict": {
            "false_alarm": round(fa_raw, 3),
            "miss": round(miss_raw, 3),
            **_bounds(fa_raw, miss_raw),
        },
        "with_numeric_veto": {
            "false_alarm": round(fa_eff, 3),
            "miss": round(miss_eff, 3),
            **_bounds(fa_eff, miss_eff),
        },
        "latency_p50_s": round(float(np.percentile(lat, 50)), 4),
        "latency_p95_s": round(float(np.percentile(lat, 95)), 4),
    }
    return out


# ------------------------------------------------------------------------- output
def _fmt(v) -> str:
    if v is None:
        return "-"
    if isinstance(v, float):
        return f"{v:.3f}" if v < 10 else f"{v:.1f}"
    return str(v)


def print_tables(cmd: list[dict], ver: list[dict]) -> None:
    cols = list(FIELDS)
    print("Command interpretation (fraction correct; n per field in brackets)")
    head = [
        "backend",
        *cols,
        "whole",
        "reject-ok",
        "false-rej",
        "invalid",
        "fallback",
        "llm-answered (acc)",
        "p50 s",
        "p95 s",
    ]
    print(" | ".join(head))
    for r in cmd:
        fa = r["field_accuracy"]
        vals = (
            [r["backend"]]
            + [_fmt(fa.get(c)) for c in cols]
            + [
                _fmt(r["whole_intent_accuracy"]),
                _fmt(r["rejection_recall"]),
                _fmt(r["false_rejection_rate"]),
                _fmt(r["invalid_answer_rate"]),
                _fmt(r["fallback_rate"]),
                "-"
                if r["llm_answered_rate"] is None
                else f"{_fmt(r['llm_answered_rate'])} ({_fmt(r['llm_answered_accuracy'])})",
                _fmt(r["latency_p50_s"]),
                _fmt(r["latency_p95_s"]),
            ]
        )
        print(" | ".join(vals))
    if cmd:
        counts = cmd[0]["field_counts"]
        print(
            "n: " + ", ".join(f"{c} {counts.get(c, 0)}" for c in cols), f"(of {cmd[0]['commands']})"
        )
    print()
    ex = BOUND_EXAMPLE
    print(
        "Verification on recorded states; chain a = false-alarm rate, b = 1 - miss rate; bound "
        f"with lambda={ex['lam']}, w_bar={ex['w_bar']} m/s, J_bar={ex['j_bar']} m, "
        f"dt={ex['delta_t']} s, eps_C={ex['eps_c']} m, eps_W={ex['eps_w']} m, K={ex['K']}, "
        f"p0={ex['p0']}, eta0={ex['eta0']} m"
    )
    print(
        "backend | decision | false-alarm | miss | a | b | pi_W | long-run bound m | "
        "K-horizon bound m | no-decision | p50 s"
    )
    for r in ver:
        for key in ("verdict", "with_numeric_veto"):
            v = r[key]
            print(
                " | ".join(
                    [
                        r["backend"],
                        key,
                        _fmt(v["false_alarm"]),
                        _fmt(v["miss"]),
                        _fmt(v["a"]),
                        _fmt(v["b"]),
                        _fmt(v["pi_w"]),
                        _fmt(v["long_run_bound_m"]),
                        _fmt(v["horizon_bound_m"]),
                        _fmt(r["no_decision_rate"]),
                        _fmt(r["latency_p50_s"]),
                    ]
                )
            )


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--backends", default=None, help="comma list (default: all available)")
    ap.add_argument("--base-url", default=None, help="OpenAI-compatible server (enables openai)")
    ap.add_argument("--model", default=None)
    ap.add_argument("--timeout", type=float, default=30.0)
    ap.add_argument("--threads", type=int, default=None, help="embedded model CPU threads")
    ap.add_argument("--limit", type=int, default=None, help="evenly subsample N commands")
    ap.add_argument("--states", type=int, default=40, help="recorded verification states")
    ap.add_argument("--skip-verifier", action="store_true")
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--show-failures", action="store_true")
    ap.add_argument("--progress", action="store_true", help="progress lines on stderr")
    args = ap.parse_args(argv)
    names = args.backends.split(",") if args.backends else available_backends(args.base_url)
    corpus = load_corpus()
    if args.limit and args.limit < len(corpus):
        idx = np.linspace(0, len(corpus) - 1, args.limit).round().astype(int)
        corpus = [corpus[i] for i in sorted(set(idx.tolist()))]
    cmd_rows, ver_rows = [], []
    for name in names:
        try:
            cmd_rows.append(run_commands(name, corpus, args))
            if not args.skip_verifier:
                ver_rows.append(run_verifier(name, args.states, args))
        except LLMUnavailable as exc:
            print(f"{name}: unavailable: {exc}", file=sys.stderr)
    if args.json:
        print(
            json.dumps(
                {"commands": cmd_rows, "verification": ver_rows, "bound_example": BOUND_EXAMPLE},
                indent=2,
            )
        )
    else:
        print_tables(cmd_rows, ver_rows)
        if args.show_failures:
            for r in cmd_rows:
                print(f"\n{r['backend']} failures:")
                for f in r["failures"]:
                    print(f"  {f['text']!r}: {f['wrong']} {f['error'][:80]}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

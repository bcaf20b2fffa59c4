"""A finished run directory as the exporters read it (``trajectory.npz``, ``events.jsonl``,
``metrics.json``; see docs/outputs.md), and what ``uavgent run`` writes into the npz."""

from __future__ import annotations

import json
import math
import zipfile
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from uavgent.run.events import EventLogError, read_event_log

__all__ = [
    "ExportError",
    "RunData",
    "Severity",
    "bound_ratio",
    "event_scalars",
    "event_text",
    "frame_scalars",
    "group_colour",
    "load_run",
    "trajectory_arrays",
]

_TAB10 = (
    (0.122, 0.467, 0.706),
    (1.000, 0.498, 0.055),
    (0.173, 0.627, 0.173),
    (0.839, 0.153, 0.157),
    (0.580, 0.404, 0.741),
    (0.549, 0.337, 0.294),
    (0.890, 0.467, 0.761),
    (0.498, 0.498, 0.498),
    (0.737, 0.741, 0.133),
    (0.090, 0.745, 0.812),
)
"""matplotlib's ``tab10`` (the snapshots' colours, so every output agrees)."""

UNASSIGNED_COLOUR = (0.2, 0.4, 0.9)


class ExportError(ValueError):
    """A run directory that cannot be exported (one line naming the file and the problem)."""


def group_colour(label: int) -> tuple[float, float, float]:
    """RGB in [0, 1] of a drone's colour label (as in the PNG snapshots)."""
    return UNASSIGNED_COLOUR if label < 0 else _TAB10[int(label) % len(_TAB10)]


@dataclass(frozen=True)
class RunData:
    """One finished run.

    Attributes
    ----------
    times : (T,) float, s
        Recorded sim times.
    drone_positions : (T, Na, 3) float, metres (world frame, ENU)
    target_positions : (T, Nb, 3) float, metres
    labels : (T, Na) int
        Colour label per drone: the target it follows, ``100 + s`` for the target set ``s``,
        the plan's group in a stationary formation (a run whose final mode is
        ``stationary``), -1 unassigned (search waypoints).
    target_names : tuple of str
    reference_positions : (T, Na, 3) float, metres, or None
        Each drone's formation reference (None for runs written before it was recorded).
    regions : tuple of (t, (M, 2) float)
        The search region in force from sim time ``t`` (s) on (its ground outline, metres).
    events : tuple of dict
        ``events.jsonl``, one dict per line (``t``, ``kind``, data).
    metrics : dict
        ``metrics.json``.
    """

    path: Path
    times: np.ndarray
    drone_positions: np.ndarray
    target_positions: np.ndarray
    labels: np.ndarray
    target_names: tuple[str, ...]
    reference_positions: np.ndarray | None
    regions: tuple[tuple[float, np.ndarray], ...]
    events: tuple[dict, ...]
    metrics: dict

    @property
    def n_frames(self) -> int:
        return int(self.times.size)

    @property
    def n_drones(self) -> int:
        return int(self.drone_positions.shape[1])

    @property
    def title(self) -> str:
        m = self.metrics
        return f"{m.get('scenario', self.path.name)} seed {m.get('seed', '?')}"

    def group_name(self, label: int) -> str:
        """A readable name for a colour label (see ``labels``)."""
        if label < 0:
            return "unassigned"
        if label >= 100:
            return f"target set {label - 99}"
        if self.metrics.get("mode") != "stationary" and label < len(self.target_names):
            return self.target_names[label]
        return f"group {label + 1}"

    def region_at(self, t: float) -> np.ndarray | None:
        """(M, 2) outline of the search region in force at sim time ``t`` (s), or None."""
        out = None
        for t0, outline in self.regions:
            if t0 <= t + 1e-9:
                out = outline
        return out

    def frame_of(self, t: float) -> int:
        """Index of the last recorded frame at or before sim time ``t`` (s)."""
        return max(0, int(np.searchsorted(self.times, t + 1e-9, side="right")) - 1)

    def checks(self) -> list[dict]:
        """The ``check`` events (decision and reason of each supervision check), in order."""
        return [e for e in self.events if e.get("kind") == "check"]


def trajectory_arrays(result, target_names: Sequence[str]) -> dict[str, np.ndarray]:
    """The arrays of ``trajectory.npz`` for a :class:`~uavgent.run.mission.RunResult`.

    ``region_times`` (K,) s and ``region_vertices`` (K, M, 2) metres hold the search regions
    in force from each time on (outlines padded with NaN to the longest ``M``).
    """
    out = {
        "times": result.times,
        "drone_positions": result.drone_positions,
        "target_positions": result.target_positions,
        "labels": result.labels,
        "target_names": np.asarray(target_names),
    }
    if result.reference_positions is not None:
        out["reference_positions"] = result.reference_positions
    regions = list(result.regions)
    m = max((len(v) for _, v in regions), default=0)
    verts = np.full((len(regions), m, 2), np.nan)
    for k, (_, v) in enumerate(regions):
        verts[k, : len(v)] = v
    out["region_times"] = np.asarray([t for t, _ in regions], dtype=float)
    out["region_vertices"] = verts
    return out


def _read_json(path: Path) -> dict:
    try:
        return json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError as exc:
        raise ExportError(f"{path}: missing (not a finished run directory?)") from exc
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise ExportError(f"{path}: cannot read: {exc}") from exc


def _read_events(path: Path) -> tuple[dict, ...]:
    try:
        return tuple(read_event_log(path))
    except EventLogError as exc:
        raise ExportError(str(exc)) from None


def _regions(npz) -> tuple[tuple[float, np.ndarray], ...]:
    if "region_times" not in npz:
        return ()
    out = []
    for t, verts in zip(npz["region_times"], npz["region_vertices"], strict=True):
        out.append((float(t), verts[~np.isnan(verts).any(axis=1)]))
    return tuple(out)


def load_run(run_dir: str | Path) -> RunData:
    """Read a finished run directory.

    Raises
    ------
    ExportError
        A missing or unreadable file, or arrays that disagree (one line).
    """
    d = Path(run_dir)
    if not d.is_dir():
        raise ExportError(f"{d}: not a directory")
    metrics = _read_json(d / "metrics.json")
    events = _read_events(d / "events.jsonl")
    path = d / "trajectory.npz"
    try:
        with np.load(path, allow_pickle=False) as npz:
            times = np.asarray(npz["times"], dtype=float)
            p = np.asarray(npz["drone_positions"], dtype=float)
            q = np.asarray(npz["target_positions"], dtype=float)
            labels = np.asarray(npz["labels"], dtype=np.int64)
            names = tuple(str(s) for s in npz["target_names"])
            pr = (
                np.asarray(npz["reference_positions"], dtype=float)
                if "reference_positions" in npz
                else None
            )
            regions = _regions(npz)
    except FileNotFoundError as exc:
        raise ExportError(f"{path}: missing (not a finished run directory?)") from exc
    except (OSError, KeyError, ValueError, zipfile.BadZipFile) as exc:
        raise ExportError(f"{path}: cannot read: {exc}") from exc
    t = times.size
    if (
        t == 0
        or p.ndim != 3
        or p.shape[0] != t
        or p.shape[2] != 3
        or q.shape[:1] != (t,)
        or labels.shape != p.shape[:2]
        or (pr is not None and pr.shape != p.shape)
        or (q.ndim == 3 and q.shape[1] != len(names))
    ):
        raise ExportError(f"{path}: arrays disagree on frames, drones or targets")
    if q.ndim != 3:
        q = q.reshape(t, 0, 3)
    return RunData(d, times, p, q, labels, names, pr, regions, events, metrics)


_QUIET = {"wall_time", "t", "kind"}


def event_text(ev: dict) -> str:
    """One line for people: what happened at an event (command, decision and reason, ...)."""
    kind = ev.get("kind", "?")
    if kind == "command":
        return f"command: {ev.get('text', '')}"
    if kind == "interpretation":
        return f"interpretation ({ev.get('source', '?')}): {ev.get('readback', '')}"
    if kind == "command_rejected":
        return f"command rejected: {ev.get('text', '')!r}: {ev.get('reason', '')}"
    if kind == "check":
        return f"check: {ev.get('decision', '?')}: {ev.get('reason', '')}"
    if kind in ("correction", "plan"):
        groups = "; ".join(
            f"{','.join(g.get('targets', [])) or '-'}: {g.get('formation', '?')} of {g.get('size')}"
            for g in ev.get("groups", [])
        )
        return f"{kind}: {ev.get('reason', '')}" + (f" -> {groups}" if groups else "")
    if kind == "theory_close" and ev.get("judged"):
        held = "held" if ev.get("held") else "VIOLATED"
        return f"theory: bound {held}, |e| = {ev.get('e_minus_m')} m <= {ev.get('bound_m')} m"
    if kind == "end":
        return "end of run"
    rest = {k: v for k, v in ev.items() if k not in _QUIET}
    return f"{kind}: {json.dumps(rest, separators=(',', ':'), default=str)}"[:400]


class Severity:
    """Event kinds by how loud a viewer should show them."""

    WARNING = frozenset(
        {
            "command_rejected",
            "verifier_error",
            "drone_failed",
            "drone_stuck",
            "target_lost",
            "fault",
            "interpretation_conflict",
            "llm_fallback",
        }
    )
    DEBUG = frozenset({"theory_open", "llm_request", "llm_response", "llm_raw"})


def bound_ratio(ev: dict) -> float | None:
    """``|e| / bound`` of a judged ``theory_close`` event, else None."""
    if ev.get("kind") != "theory_close" or not ev.get("judged"):
        return None
    e, b = ev.get("e_minus_m"), ev.get("bound_m")
    if not isinstance(e, int | float) or not isinstance(b, int | float) or b <= 0:
        return None
    r = float(e) / float(b)
    return r if math.isfinite(r) else None


def frame_scalars(run: RunData) -> dict[str, np.ndarray]:
    """Per-frame measures (T,): least pair distance and RMS distance to the references (m)."""
    p = run.drone_positions
    out: dict[str, np.ndarray] = {}
    if run.n_drones > 1:
        iu = np.triu_indices(run.n_drones, 1)
        d = np.linalg.norm(p[:, iu[0]] - p[:, iu[1]], axis=2)
        out["min_separation_m"] = d.min(axis=1)
    if run.reference_positions is not None:
        err = np.linalg.norm(p - run.reference_positions, axis=2)
        out["reference_error_rms_m"] = np.sqrt((err**2).mean(axis=1))
    return out


def event_scalars(run: RunData) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """Measures at events: ``name -> (times (K,) s, values (K,))`` (checks' worst formation
    RMSE, judged bound ratios, search coverage)."""
    series: dict[str, list[tuple[float, float]]] = {
        "formation_rmse_m": [],
        "bound_ratio": [],
    }
    for ev in run.events:
        if ev.get("kind") == "check":
            rmse = (ev.get("findings") or {}).get("formation_rmse_m")
            if isinstance(rmse, list) and rmse:
                vals = [v for v in rmse if isinstance(v, int | float)]
                if vals:
                    series["formation_rmse_m"].append((float(ev["t"]), max(vals)))
        r = bound_ratio(ev)
        if r is not None:
            series["bound_ratio"].append((float(ev["t"]), r))
    cov = (run.metrics.get("search") or {}).get("coverage") or []
    series["coverage"] = [(float(t), float(c)) for t, c in cov]
    return {
        k: (np.array([a for a, _ in v]), np.array([b for _, b in v]))
        for k, v in series.items()
        if v
    }

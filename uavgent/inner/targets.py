"""Scripted target motion (paper eq. 7: targets move exogenously).

A target follows a piecewise-linear waypoint path at given speeds, possibly stopping
(dwelling) at waypoints; U-turns, splits at an intersection and merges are paths that go back
or meet.  A stationary target (a missing person) is a path of one waypoint.  Positions are a
closed-form function of time, so runs are exactly reproducible.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

__all__ = ["TargetScript", "WaypointPath"]


@dataclass(frozen=True)
class WaypointPath:
    """Piecewise-linear path of one target.

    Attributes
    ----------
    waypoints : (K, d) float, metres
    speeds : (K-1,) float, m/s
        Speed on each leg (> 0).
    dwell : (K,) float, s
        Time spent stopped at each waypoint on arrival (the first: before starting).
    start_time : float, s
    name : str
        Identifier the operator may use ("car1").
    label : str
        Free description ("red car").
    """

    waypoints: np.ndarray
    speeds: np.ndarray
    dwell: np.ndarray
    start_time: float = 0.0
    name: str = ""
    label: str = ""

    def __post_init__(self) -> None:
        w = np.asarray(self.waypoints, dtype=float)
        if w.ndim != 2 or w.shape[0] < 1:
            raise ValueError(f"target {self.name!r}: waypoints must be (K, d) with K >= 1")
        if not np.all(np.isfinite(w)):
            raise ValueError(f"target {self.name!r}: waypoints contain NaN/inf")
        s = np.asarray(self.speeds, dtype=float)
        if s.shape != (w.shape[0] - 1,) or np.any(~np.isfinite(s)) or np.any(s <= 0):
            raise ValueError(
                f"target {self.name!r}: need {w.shape[0] - 1} positive finite leg speeds, got {s}"
            )
        dw = np.asarray(self.dwell, dtype=float)
        if dw.shape != (w.shape[0],) or np.any(dw < 0) or np.any(~np.isfinite(dw)):
            raise ValueError(f"target {self.name!r}: need {w.shape[0]} non-negative dwell times")

    @classmethod
    def create(
        cls,
        waypoints: Sequence[Sequence[float]] | np.ndarray,
        speed: float | Sequence[float] = 1.0,
        dwell: float | Sequence[float] = 0.0,
        start_time: float = 0.0,
        name: str = "",
        label: str = "",
    ) -> WaypointPath:
        """Build a path; scalar ``speed``/``dwell`` apply to every leg/waypoint."""
        w = np.atleast_2d(np.asarray(waypoints, dtype=float))
        k = w.shape[0]
        s = np.broadcast_to(np.asarray(speed, dtype=float), (max(k - 1, 0),)).copy()
        dw = np.broadcast_to(np.asarray(dwell, dtype=float), (k,)).copy()
        return cls(w, s, dw, float(start_time), name, label)

    @classmethod
    def stationary(cls, position: Sequence[float], name: str = "", label: str = "") -> WaypointPath:
        """A target that never moves."""
        return cls.create([position], name=name, label=label)

    def knots(self) -> tuple[np.ndarray, np.ndarray]:
        """Times (2K,) s and positions (2K, d) m of arrival/departure at each waypoint."""
        w = np.asarray(self.waypoints, dtype=float)
        legs = np.linalg.norm(np.diff(w, axis=0), axis=1) / np.asarray(self.speeds, dtype=float)
        times = [self.start_time]
        for k in range(w.shape[0]):
            if k > 0:
                times.append(times[-1] + legs[k - 1])
            times.append(times[-1] + float(self.dwell[k]))
        # times = [arrive0, depart0, arrive1, depart1, ...]
        return np.asarray(times, dtype=float), np.repeat(w, 2, axis=0)

    @property
    def end_time(self) -> float:
        """Time at which the target reaches its last waypoint and stops (s)."""
        return float(self.knots()[0][-1])


@dataclass(frozen=True)
class TargetScript:
    """Scripted motion of all ``Nb`` targets."""

    paths: tuple[WaypointPath, ...]

    def __post_init__(self) -> None:
        dims = {np.shape(p.waypoints)[1] for p in self.paths}
        if len(dims) > 1:
            raise ValueError(f"targets mix dimensions {sorted(dims)}")
        object.__setattr__(self, "_knots", [p.knots() for p in self.paths])

    @property
    def n_targets(self) -> int:
        return len(self.paths)

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(p.name or f"target{i + 1}" for i, p in enumerate(self.paths))

    def positions(self, t: float) -> np.ndarray:
        """(Nb, d) target positions in metres at time ``t`` (s)."""
        if not self.paths:
            return np.zeros((0, 3))
        out = []
        for times, pts in self._knots:  # type: ignore[attr-defined]
            out.append([np.interp(t, times, pts[:, a]) for a in range(pts.shape[1])])
        return np.asarray(out, dtype=float)

    def velocities(self, t: float) -> np.ndarray:
        """(Nb, d) target velocities in m/s at time ``t`` (right derivative)."""
        if not self.paths:
            return np.zeros((0, 3))
        out = []
        for times, pts in self._knots:  # type: ignore[attr-defined]
            k = np.searchsorted(times, t, side="right")
            if k <= 0 or k >= len(times) or times[k] == times[k - 1]:
                out.append(np.zeros(pts.shape[1]))
            else:
                out.append((pts[k] - pts[k - 1]) / (times[k] - times[k - 1]))
        return np.asarray(out, dtype=float)

    def max_speed(self) -> float:
        """Largest leg speed of any target (m/s), 0 when all are stationary."""
        speeds = [float(np.max(p.speeds)) for p in self.paths if np.size(p.speeds)]
        return max(speeds, default=0.0)

"""Bounded drone disturbances ``d_a(t)`` (paper eq. 6, assumption A3).

Every model is a deterministic function of time and its seed, so runs are reproducible and
the per-drone bound ``||d_i(t)|| <= bound`` (m/s) is known to the theory module.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from dataclasses import dataclass, field

import numpy as np

__all__ = ["ConstantWind", "Disturbance", "NoDisturbance", "RandomGusts", "Sum"]


class Disturbance(ABC):
    """A disturbance model: ``value(t, n, d)`` returns (n, d) m/s."""

    @property
    @abstractmethod
    def bound(self) -> float:
        """Per-drone bound ``sup_t ||d_i(t)||`` in m/s."""

    @abstractmethod
    def value(self, t: float, n: int, d: int = 3) -> np.ndarray:
        """(n, d) disturbance velocities in m/s at time ``t`` (s)."""


@dataclass(frozen=True)
class NoDisturbance(Disturbance):
    """``d_a = 0``."""

    @property
    def bound(self) -> float:
        return 0.0

    def value(self, t: float, n: int, d: int = 3) -> np.ndarray:
        return np.zeros((n, d))


@dataclass(frozen=True)
class ConstantWind(Disturbance):
    """The same constant velocity ``vector`` (d,) m/s on every drone."""

    vector: tuple[float, ...] = (0.0, 0.0, 0.0)

    def __post_init__(self) -> None:
        if not np.all(np.isfinite(self.vector)):
            raise ValueError(f"wind vector must be finite, got {self.vector}")

    @property
    def bound(self) -> float:
        return float(np.linalg.norm(self.vector))

    def value(self, t: float, n: int, d: int = 3) -> np.ndarray:
        v = np.zeros(d)
        k = min(d, len(self.vector))
        v[:k] = self.vector[:k]
        return np.broadcast_to(v, (n, d)).copy()


_KNOT_CACHE = 8
"""Gust knots a :class:`RandomGusts` keeps (first in, first out): a step interpolates between
two, the compiled step asks for the few its sub-steps can reach, one new per knot period."""


def _ball(rng: np.random.Generator, n: int, d: int, radius: float) -> np.ndarray:
    """(n, d) points uniform in the ball of ``radius``."""
    x = rng.standard_normal((n, d))
    x /= np.maximum(np.linalg.norm(x, axis=1, keepdims=True), 1e-300)
    return x * radius * rng.random((n, 1)) ** (1.0 / d)


@dataclass(frozen=True)
class RandomGusts(Disturbance):
    """Seeded random gusts, independent per drone, bounded by ``magnitude`` m/s.

    Gust vectors are drawn uniformly in the ball at knots ``k * correlation_time`` and
    interpolated linearly in between; a convex combination of points of the ball stays in
    it, so the bound holds at every instant.  The value at a knot depends only on
    ``(seed, k)``.
    """

    magnitude: float = 0.5
    correlation_time: float = 2.0
    seed: int = 0
    _cache: dict = field(default_factory=dict, repr=False, compare=False)

    def __post_init__(self) -> None:
        if not (np.isfinite(self.magnitude) and self.magnitude >= 0):
            raise ValueError(f"gust magnitude must be >= 0 m/s, got {self.magnitude}")
        if not (np.isfinite(self.correlation_time) and self.correlation_time > 0):
            raise ValueError(f"gust correlation_time must be > 0 s, got {self.correlation_time}")

    @property
    def bound(self) -> float:
        return float(self.magnitude)

    def _knot(self, k: int, n: int, d: int) -> np.ndarray:
        key = (k, n, d)
        cache = self._cache
        if key not in cache:
            if len(cache) >= _KNOT_CACHE:  # the oldest knot goes (a window slides forward)
                del cache[next(iter(cache))]
            rng = np.random.default_rng([self.seed, k])
            cache[key] = _ball(rng, n, d, self.magnitude)
        return cache[key]

    def value(self, t: float, n: int, d: int = 3) -> np.ndarray:
        s = t / self.correlation_time
        k = int(np.floor(s))
        frac = s - k
        return (1.0 - frac) * self._knot(k, n, d) + frac * self._knot(k + 1, n, d)


@dataclass(frozen=True)
class Sum(Disturbance):
    """Sum of disturbances; the bound is the sum of the bounds."""

    parts: tuple[Disturbance, ...] = ()

    @property
    def bound(self) -> float:
        return float(sum(p.bound for p in self.parts))

    def value(self, t: float, n: int, d: int = 3) -> np.ndarray:
        out = np.zeros((n, d))
        for p in self.parts:
            out += p.value(t, n, d)
        return out

"""Validation of point arrays shared by the layers (no package imports: any module may use it)."""

from __future__ import annotations

import numpy as np

__all__ = ["as_points"]


def as_points(points: np.ndarray, name: str) -> np.ndarray:
    """``points`` as a finite ``(N, D)`` float array, or a ``ValueError`` naming ``name``.

    Parameters
    ----------
    points : array_like, (N, D)
        Point coordinates [m]; ``N = 0`` is allowed.
    name : str
        Argument name used in the error messages.

    Returns
    -------
    (N, D) float ndarray
        ``np.asarray(points, dtype=float)``: not a copy when ``points`` already is one.

    Raises
    ------
    ValueError
        If ``points`` is not 2-D, or has NaN/inf entries (the message lists the first rows).

    Examples
    --------
    >>> as_points([[0, 1], [2, 3]], "p").dtype
    dtype('float64')
    >>> as_points([[0.0, float("nan")]], "p")
    Traceback (most recent call last):
    ...
    ValueError: p contains NaN or inf at rows [0]
    """
    pts = np.asarray(points, dtype=float)
    if pts.ndim != 2:
        raise ValueError(f"{name} must be a 2-D (N, D) array, got shape {pts.shape}")
    finite = np.isfinite(pts)
    if not finite.all():
        rows = np.flatnonzero(~finite.all(axis=1))
        raise ValueError(f"{name} contains NaN or inf at rows {rows[:10].tolist()}")
    return pts

"""Shared geometry for the built-in verbs: stable log-sigmoids and distances."""

from __future__ import annotations

import numpy as np

__all__ = ["closest_gap", "gap", "log_sigmoid", "soft_at_least", "soft_at_most"]


def log_sigmoid(x: np.ndarray) -> np.ndarray:
    """``log(1 / (1 + exp(-x)))``, stable for large ``|x|``.

    Examples
    --------
    >>> log_sigmoid(np.array([0.0, 800.0])).round(4).tolist()
    [-0.6931, 0.0]
    """
    x = np.asarray(x, dtype=float)
    return 0.0 - np.logaddexp(0.0, -x)


def soft_at_most(value: np.ndarray, limit: float, scale: float) -> np.ndarray:
    """Log-score that ``value <= limit``: about 0 well below, falling linearly above.

    Examples
    --------
    >>> soft_at_most(np.array([0.0, 10.0]), 1.0, 0.5).round(3).tolist()
    [-0.127, -18.0]
    """
    return log_sigmoid((limit - np.asarray(value, dtype=float)) / scale)


def soft_at_least(value: np.ndarray, limit: float, scale: float) -> np.ndarray:
    """Log-score that ``value >= limit``.

    Examples
    --------
    >>> soft_at_least(np.array([5.0]), 1.0, 0.5).round(3).tolist()
    [-0.0]
    """
    return log_sigmoid((np.asarray(value, dtype=float) - limit) / scale)


def gap(figure: np.ndarray, landmark: np.ndarray) -> np.ndarray:
    """Distance between figure and landmark at every time step: (N, T).

    Examples
    --------
    >>> gap(np.zeros((1, 2, 2)), np.array([[[3.0, 4.0], [0.0, 1.0]]])).tolist()
    [[5.0, 1.0]]
    """
    return np.linalg.norm(np.asarray(figure) - np.asarray(landmark), axis=-1)


def closest_gap(figure: np.ndarray, landmark: np.ndarray) -> np.ndarray:
    """Closest distance between figure and landmark during each step: (N, T - 1).

    Both move in a straight line at constant speed between consecutive states, so two
    movers who cross between samples (1 s apart in planning: 2 m at walking speeds) get the
    distance at which they pass, not the larger one at either end of the step.

    Examples
    --------
    >>> walker = np.array([[[-1.0, 0.0], [1.0, 0.0]]])   # passes the origin mid-step
    >>> standing = np.array([[[0.0, 0.5], [0.0, 0.5]]])
    >>> gap(walker, standing).round(2).tolist(), closest_gap(walker, standing).tolist()
    ([[1.12, 1.12]], [[0.5]])
    """
    relative = np.asarray(figure, dtype=float) - np.asarray(landmark, dtype=float)
    start, change = relative[:, :-1], np.diff(relative, axis=1)
    moved = np.einsum("ntd,ntd->nt", change, change)
    along = -np.einsum("ntd,ntd->nt", start, change) / np.where(moved > 0, moved, 1.0)
    along = np.clip(np.where(moved > 0, along, 0.0), 0.0, 1.0)
    return np.linalg.norm(start + along[..., None] * change, axis=-1)

"""Shared geometry for the built-in verbs: stable log-sigmoids and distances."""

from __future__ import annotations

import numpy as np

__all__ = ["gap", "log_sigmoid", "soft_at_least", "soft_at_most"]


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

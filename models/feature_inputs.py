"""Validation and padding of the path arrays that the feature extractors take.

Both feature families (verb features in :mod:`factorgraph_nl.models.features` and relation
features in :mod:`factorgraph_nl.models.geometry`) take a batch of ``N`` candidate paths
sampled at ``T`` common time steps, with optional per-path ``lengths`` for paths shorter than
``T``. Everything here turns bad input into one-line :class:`FeatureInputError` messages.
"""

from __future__ import annotations

import numpy as np

from factorgraph_nl.errors import FgnlError

__all__ = [
    "FeatureInputError",
    "as_lengths",
    "as_paths",
    "check_finite",
    "pad_with_last_point",
    "valid_mask",
]


class FeatureInputError(FgnlError):
    """Arrays given to a feature extractor that have the wrong shape or values.

    Examples
    --------
    >>> print(FeatureInputError("figure has the wrong shape", value=(3,), fix="pass (N, T, 2)"))
    figure has the wrong shape (3,); fix: pass (N, T, 2)
    """


def as_paths(array: object, name: str) -> np.ndarray:
    """Return ``array`` as a float64 ``(N, T, 2)`` array of paths, or raise.

    Parameters
    ----------
    array : array_like
        ``N`` paths of ``T >= 1`` planar points each.
    name : str
        What the array is called in error messages (``"figure"``, ``"paths"``).

    Returns
    -------
    numpy.ndarray
        Shape ``(N, T, 2)``, dtype float64 (a view when already so).

    Examples
    --------
    >>> as_paths([[[0, 0], [1, 0]]], "paths").shape
    (1, 2, 2)
    >>> as_paths([[0, 0], [1, 0]], "paths")
    Traceback (most recent call last):
    ...
    factorgraph_nl.models.feature_inputs.FeatureInputError: paths has the wrong shape (2, 2); ...
    """
    try:
        paths = np.asarray(array, dtype=np.float64)
    except (TypeError, ValueError):
        raise FeatureInputError(
            f"{name} is not a numeric array", fix=f"pass {name} as an (N, T, 2) array of metres"
        ) from None
    if paths.ndim != 3 or paths.shape[2] != 2 or paths.shape[1] < 1:
        raise FeatureInputError(
            f"{name} has the wrong shape",
            value=paths.shape,
            fix=f"pass {name} as an (N, T, 2) array: N paths of T >= 1 (x, y) points",
        )
    return paths


def as_lengths(lengths: object, n_paths: int, n_steps: int) -> np.ndarray | None:
    """Validate optional per-path lengths: ``None`` or ``(N,)`` ints in ``1..T``.

    Parameters
    ----------
    lengths : array_like of int or None
        How many leading steps of each path are real; the rest is padding and ignored.
    n_paths, n_steps : int
        ``N`` and ``T`` of the paths array.

    Returns
    -------
    numpy.ndarray or None
        int64 ``(N,)``, or ``None`` when every path is ``T`` long (the fast path).

    Examples
    --------
    >>> as_lengths([2, 3], 2, 3)
    array([2, 3])
    >>> as_lengths(None, 2, 3) is None
    True
    >>> as_lengths([0, 3], 2, 3)
    Traceback (most recent call last):
    ...
    factorgraph_nl.models.feature_inputs.FeatureInputError: lengths out of range [0, 3]; ...
    """
    if lengths is None:
        return None
    values = np.asarray(lengths)
    if values.shape != (n_paths,) or not np.issubdtype(values.dtype, np.integer):
        raise FeatureInputError(
            "lengths has the wrong shape or type",
            value=f"{values.shape} {values.dtype}",
            fix=f"pass lengths as ({n_paths},) integers, one per path",
        )
    if n_paths and (values.min() < 1 or values.max() > n_steps):
        raise FeatureInputError(
            "lengths out of range",
            value=[int(v) for v in values[:10]],
            fix=f"every length must be between 1 and T={n_steps}",
        )
    return values.astype(np.int64)


def valid_mask(lengths: np.ndarray | None, n_paths: int, n_steps: int) -> np.ndarray:
    """Boolean ``(N, T)`` mask of the real (not padding) steps.

    Examples
    --------
    >>> valid_mask(np.array([1, 3]), 2, 3).astype(int)
    array([[1, 0, 0],
           [1, 1, 1]])
    """
    if lengths is None:
        return np.ones((n_paths, n_steps), dtype=bool)
    return np.arange(n_steps)[None, :] < lengths[:, None]


def pad_with_last_point(paths: np.ndarray, lengths: np.ndarray | None) -> np.ndarray:
    """Replace each path's padding by copies of its last real point.

    A path that stands still after its end has the same length, heading and inside-distance
    as the truncated path, so most features need no mask after this; the padding may hold
    anything (even NaN) beforehand.

    Examples
    --------
    >>> paths = np.array([[[0.0, 0.0], [1.0, 0.0], [np.nan, np.nan]]])
    >>> pad_with_last_point(paths, np.array([2]))[0, 2]
    array([1., 0.])
    """
    if lengths is None:
        return paths
    n_paths, n_steps, _ = paths.shape
    step = np.minimum(np.arange(n_steps)[None, :], lengths[:, None] - 1)
    flat = np.arange(n_paths)[:, None] * n_steps + step
    return paths.reshape(n_paths * n_steps, 2)[flat]


def check_finite(paths: np.ndarray, lengths: np.ndarray | None, name: str) -> None:
    """Raise when a real (non-padding) point is NaN or infinite.

    Examples
    --------
    >>> check_finite(np.array([[[0.0, np.inf]]]), None, "figure")
    Traceback (most recent call last):
    ...
    factorgraph_nl.models.feature_inputs.FeatureInputError: figure has non-finite points ...
    """
    mask = valid_mask(lengths, paths.shape[0], paths.shape[1])
    finite = np.isfinite(paths).all(axis=2)
    bad = mask & ~finite
    if bad.any():
        path_index, step_index = (int(i) for i in np.argwhere(bad)[0])
        raise FeatureInputError(
            f"{name} has non-finite points",
            value=f"path {path_index} step {step_index}",
            fix="pass finite coordinates (padding beyond lengths may be anything)",
        )

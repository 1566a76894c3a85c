"""Polyline helpers shared by the robot and the people: project, cut, advance, sample.

A polyline is a (K, 2) float array of metres, K >= 1. Everything here is plain numpy and
knows nothing about maps.
"""

from __future__ import annotations

import itertools

import numpy as np

__all__ = ["advance", "distance_to_polyline", "polyline_length", "project", "samples_along"]


def polyline_length(points: np.ndarray) -> float:
    """Total length (m) of a polyline.

    Examples
    --------
    >>> polyline_length(np.array([[0.0, 0.0], [3.0, 4.0], [3.0, 5.0]]))
    6.0
    """
    points = np.asarray(points, dtype=float).reshape(-1, 2)
    return float(np.linalg.norm(np.diff(points, axis=0), axis=1).sum())


def distance_to_polyline(xy: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Distance (m) from each of the points ``xy`` (N, 2) to the polyline ``points``.

    Examples
    --------
    >>> line = np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 5.0]])
    >>> distance_to_polyline(np.array([[2.0, 1.5], [12.0, 2.0], [-3.0, 4.0]]), line).tolist()
    [1.5, 2.0, 5.0]
    """
    xy = np.asarray(xy, dtype=float).reshape(-1, 2)
    points = np.asarray(points, dtype=float).reshape(-1, 2)
    if len(points) == 1:
        return np.linalg.norm(xy - points[0], axis=1)
    start, along = points[:-1], np.diff(points, axis=0)
    span = np.einsum("ij,ij->i", along, along)
    rel = xy[:, None, :] - start
    fraction = np.clip(np.einsum("nij,ij->ni", rel, along) / np.where(span > 0, span, 1.0), 0, 1)
    feet = start + fraction[..., None] * along
    return np.linalg.norm(xy[:, None, :] - feet, axis=2).min(axis=1)


def project(points: np.ndarray, xy: np.ndarray, slack: float = 0.05) -> tuple[int, np.ndarray]:
    """Where ``xy`` joins the polyline: (segment index, foot point).

    Of the segments within ``slack`` of the closest one, the earliest wins, so a route that
    comes back past its start is not cut short.

    Examples
    --------
    >>> line = np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 1.0], [0.0, 1.0]])
    >>> project(line, np.array([2.0, 0.4]))
    (0, array([2., 0.]))
    """
    points = np.asarray(points, dtype=float).reshape(-1, 2)
    xy = np.asarray(xy, dtype=float).reshape(2)
    if len(points) == 1:
        return 0, points[0].copy()
    start, end = points[:-1], points[1:]
    along = end - start
    span = np.einsum("ij,ij->i", along, along)
    fraction = np.clip(
        np.einsum("ij,ij->i", xy - start, along) / np.where(span > 0, span, 1.0), 0.0, 1.0
    )
    feet = start + fraction[:, None] * along
    gaps = np.linalg.norm(feet - xy, axis=1)
    index = int(np.flatnonzero(gaps <= gaps.min() + slack)[0])
    return index, feet[index]


def advance(points: np.ndarray, distance: float) -> tuple[np.ndarray, np.ndarray]:
    """Walk ``distance`` metres along a polyline from its first point.

    Returns the point reached and the rest of the polyline from there (its first point is
    the point reached).

    Examples
    --------
    >>> here, rest = advance(np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 5.0]]), 2.0)
    >>> here.tolist(), rest.tolist()
    ([1.0, 1.0], [[1.0, 1.0], [1.0, 5.0]])
    """
    points = np.asarray(points, dtype=float).reshape(-1, 2)
    left = max(float(distance), 0.0)
    for i in range(len(points) - 1):
        hop = float(np.linalg.norm(points[i + 1] - points[i]))
        if hop >= left and hop > 0:
            here = points[i] + (points[i + 1] - points[i]) * (left / hop)
            return here, np.vstack([here, points[i + 1 :]])
        left -= hop
    return points[-1].copy(), points[-1:].copy()


def samples_along(points: np.ndarray, spacing: float) -> np.ndarray:
    """Points along a polyline at most ``spacing`` apart, ends included (for collision checks).

    Examples
    --------
    >>> samples_along(np.array([[0.0, 0.0], [1.0, 0.0]]), 0.5).tolist()
    [[0.0, 0.0], [0.5, 0.0], [1.0, 0.0]]
    """
    points = np.asarray(points, dtype=float).reshape(-1, 2)
    out = [points[:1]]
    for a, b in itertools.pairwise(points):
        count = max(int(np.ceil(np.linalg.norm(b - a) / spacing)), 1)
        out.append(a + (b - a) * (np.arange(1, count + 1) / count)[:, None])
    return np.vstack(out)

"""The feature extractors' benchmark (``fgnl bench``).

Paths are seeded random walks; the visibility is a fake vectorised one (a wall along x = 0)
so that the extractor's own cost is what is measured, not the world's ray casting. Set
``OMP_NUM_THREADS=1`` and ``OPENBLAS_NUM_THREADS=1`` to measure on one core.
"""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable

import numpy as np

from factorgraph_nl.models.features import VerbFeatureConfig, verb_features
from factorgraph_nl.models.geometry import relation_features

__all__ = ["run_feature_benchmark"]


class _WallVisibility:
    """A fake vectorised visibility for the benchmark: a wall along x = 0 blocks the view."""

    def is_visible(self, a_xy: np.ndarray, b_xy: np.ndarray) -> np.ndarray:
        return (a_xy[:, 0] > 0) == (np.broadcast_to(b_xy, a_xy.shape)[:, 0] > 0)


def _median_seconds(function: Callable[[], object], repeats: int) -> float:
    timings = []
    for _ in range(repeats):
        started = time.perf_counter()
        function()
        timings.append(time.perf_counter() - started)
    return statistics.median(timings)


def run_feature_benchmark(
    n_paths: int = 1000, n_steps: int = 100, seed: int = 0, repeats: int = 5
) -> dict[str, float]:
    """Median seconds of the feature extractors on random-walk paths (for ``fgnl bench``).

    Keys: ``verb_features`` (no visibility), ``verb_features_visibility`` (a fake vectorised
    visibility, so the extractor's own cost is measured), ``verb_features_thirds``
    (``temporal_thirds=True``) and ``relation_features`` (against a 20-gon).

    Examples
    --------
    >>> timings = run_feature_benchmark(n_paths=20, n_steps=10, repeats=1)
    >>> sorted(timings)
    ['relation_features', 'verb_features', 'verb_features_thirds', 'verb_features_visibility']
    >>> all(seconds > 0 for seconds in timings.values())
    True
    """
    rng = np.random.default_rng(seed)
    steps = rng.normal(scale=0.1, size=(n_paths, n_steps, 2))
    figure = rng.uniform(-10, 10, size=(n_paths, 1, 2)) + np.cumsum(steps, axis=1)
    landmark = rng.uniform(-10, 10, size=(n_paths, 1, 2)) + np.cumsum(steps[:, ::-1], axis=1)
    angles = np.linspace(0, 2 * np.pi, 20, endpoint=False)
    polygon = np.stack([3 * np.cos(angles), 2 * np.sin(angles)], axis=1)
    wall = _WallVisibility()
    thirds = VerbFeatureConfig(temporal_thirds=True)
    return {
        "verb_features": _median_seconds(lambda: verb_features(figure, landmark, dt=0.1), repeats),
        "verb_features_visibility": _median_seconds(
            lambda: verb_features(figure, landmark, dt=0.1, visibility=wall), repeats
        ),
        "verb_features_thirds": _median_seconds(
            lambda: verb_features(figure, landmark, dt=0.1, config=thirds), repeats
        ),
        "relation_features": _median_seconds(
            lambda: relation_features(figure, polygon, np.zeros(2)), repeats
        ),
    }

"""Measurements of paths against a region, shared by the built-in relations."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from factorgraph_nl.entities import Region

__all__ = ["PathMeasure", "measure"]


@dataclass(frozen=True, eq=False)
class PathMeasure:
    """Distances of every point of N paths (N, K, 2) to a region and to its centre."""

    distance: np.ndarray  # (N, K): 0 inside the region
    centre: np.ndarray  # (N, K): distance to the region's centroid
    inside: np.ndarray  # (N, K) bool
    path: np.ndarray  # (N, K, 2)
    region: Region

    @property
    def start(self) -> np.ndarray:
        return self.distance[:, 0]

    @property
    def end(self) -> np.ndarray:
        return self.distance[:, -1]

    @property
    def closest(self) -> np.ndarray:
        return self.distance.min(axis=1)

    @property
    def length(self) -> np.ndarray:
        return np.linalg.norm(np.diff(self.path, axis=1), axis=-1).sum(axis=1)


def measure(path: np.ndarray, region: Region) -> PathMeasure:
    """Measure paths (N, K, 2) against ``region``.

    Examples
    --------
    >>> m = measure(np.array([[[0.0, 0.0], [5.0, 0.0]]]), Region.disc((5.0, 0.0), 1.0))
    >>> m.start.tolist(), m.end.tolist(), m.inside.tolist()
    ([4.0], [0.0], [[False, True]])
    """
    path = np.asarray(path, dtype=float)
    inside = region.contains(path)
    boundary = region.boundary_distance(path)
    return PathMeasure(
        distance=np.where(inside, 0.0, boundary),
        centre=np.linalg.norm(path - region.centroid, axis=-1),
        inside=inside,
        path=path,
        region=region,
    )

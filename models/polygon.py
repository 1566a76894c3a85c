"""Vectorised polygon geometry: point in polygon, signed distance, area moments.

Landmark regions are simple polygons ``(K, 2)`` in metres, in either orientation, with or
without the first vertex repeated at the end. Point landmarks (objects) become small discs
through :func:`disc_polygon`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from factorgraph_nl.models.feature_inputs import FeatureInputError

__all__ = [
    "RegionShape",
    "as_polygon",
    "disc_polygon",
    "points_in_polygon",
    "region_shape",
    "signed_distance",
]

# Up to this many points, one (points x edges) broadcast; beyond it, a loop over the edges
# with preallocated point vectors (no per-edge overhead worth avoiding, no large temporaries).
_SMALL = 2048


def as_polygon(polygon: object, name: str = "region_polygon") -> np.ndarray:
    """Return ``polygon`` as float64 ``(K, 2)`` with ``K >= 3`` and no closing repeat, or raise.

    Examples
    --------
    >>> as_polygon([[0, 0], [1, 0], [1, 1], [0, 0]]).shape   # the closing repeat is dropped
    (3, 2)
    >>> as_polygon([[0, 0], [1, 1]])
    Traceback (most recent call last):
    ...
    factorgraph_nl.models.feature_inputs.FeatureInputError: region_polygon has the wrong shape ...
    """
    try:
        vertices = np.asarray(polygon, dtype=np.float64)
    except (TypeError, ValueError):
        vertices = np.zeros(0)
    if vertices.ndim == 2 and len(vertices) > 1 and np.array_equal(vertices[0], vertices[-1]):
        vertices = vertices[:-1]
    if vertices.ndim != 2 or vertices.shape[1] != 2 or len(vertices) < 3:
        raise FeatureInputError(
            f"{name} has the wrong shape",
            value=vertices.shape,
            fix=f"pass {name} as a (K, 2) array of K >= 3 vertices in metres",
        )
    if not np.isfinite(vertices).all():
        raise FeatureInputError(f"{name} has non-finite vertices", fix="pass finite coordinates")
    if _signed_area(vertices - vertices[0]) == 0:
        raise FeatureInputError(
            f"{name} has zero area", fix="pass a polygon whose vertices are not all on one line"
        )
    return vertices


def disc_polygon(center: object, radius: float, sides: int = 32) -> np.ndarray:
    """A regular ``sides``-gon approximating a disc (for point landmarks such as objects).

    Examples
    --------
    >>> disc_polygon([1.0, 2.0], 0.5, sides=4).round(3)
    array([[1.5, 2. ],
           [1. , 2.5],
           [0.5, 2. ],
           [1. , 1.5]])
    """
    angles = np.linspace(0.0, 2.0 * np.pi, sides, endpoint=False)
    ring = np.stack([np.cos(angles), np.sin(angles)], axis=1)
    return np.asarray(center, dtype=np.float64) + radius * ring


def _signed_area(vertices: np.ndarray) -> float:
    x, y = vertices[:, 0], vertices[:, 1]
    return 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))


def _distance_and_parity(points: np.ndarray, vertices: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Distance to the boundary and ray-crossing parity (True inside) of every point."""
    if len(points) <= _SMALL:
        return _broadcast_distance_and_parity(points, vertices)
    return _edgewise_distance_and_parity(points, vertices)


def _edges(vertices: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    start, end = vertices, np.roll(vertices, -1, axis=0)
    edge = end - start
    length2 = (edge**2).sum(axis=1)
    inverse_length2 = np.divide(1.0, length2, out=np.zeros_like(length2), where=length2 > 0)
    return start, end, edge, inverse_length2


def _broadcast_distance_and_parity(
    points: np.ndarray, vertices: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Points x edges in one broadcast: cheapest for few points (no per-edge overhead)."""
    start, end, edge, inverse_length2 = _edges(vertices)
    # Horizontal edges never straddle a ray, so their slope value is never used.
    slope = np.divide(edge[:, 0], edge[:, 1], out=np.zeros(len(edge)), where=edge[:, 1] != 0)
    dx = points[:, :1] - start[:, 0]
    dy = points[:, 1:] - start[:, 1]
    # A ray from the point towards +x crosses the edges that straddle its height to its right.
    crosses = ((dy < 0) != (points[:, 1:] < end[:, 1])) & (dx < dy * slope)
    inside = np.count_nonzero(crosses, axis=1) % 2 == 1
    along = np.clip((dx * edge[:, 0] + dy * edge[:, 1]) * inverse_length2, 0.0, 1.0)
    dx -= along * edge[:, 0]
    dy -= along * edge[:, 1]
    return np.sqrt((dx * dx + dy * dy).min(axis=1)), inside


def _edgewise_distance_and_parity(
    points: np.ndarray, vertices: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """The same maths one edge at a time over contiguous, preallocated point vectors.

    Twice as fast as the broadcast on 10^5 points (no (M, K) temporaries); the loop is over
    the K edges only.
    """
    start, end, edge, inverse_length2 = _edges(vertices)
    px, py = np.ascontiguousarray(points[:, 0]), np.ascontiguousarray(points[:, 1])
    best = np.full(len(px), np.inf)
    inside = np.zeros(len(px), dtype=bool)
    dx, dy, along, scratch = (np.empty_like(px) for _ in range(4))
    below_start, flag = np.empty(len(px), dtype=bool), np.empty(len(px), dtype=bool)
    for k in range(len(vertices)):
        (start_x, start_y), (edge_x, edge_y), end_y = start[k], edge[k], end[k, 1]
        np.subtract(px, start_x, out=dx)
        np.subtract(py, start_y, out=dy)
        if edge_y != 0:  # horizontal edges never straddle the ray
            np.less(dy, 0, out=below_start)
            np.less(py, end_y, out=flag)
            np.not_equal(below_start, flag, out=below_start)
            np.multiply(dy, edge_x / edge_y, out=scratch)
            np.less(dx, scratch, out=flag)
            below_start &= flag
            inside ^= below_start
        np.multiply(dx, edge_x, out=along)
        np.multiply(dy, edge_y, out=scratch)
        along += scratch
        along *= inverse_length2[k]
        np.clip(along, 0.0, 1.0, out=along)
        np.multiply(along, edge_x, out=scratch)
        dx -= scratch
        np.multiply(along, edge_y, out=scratch)
        dy -= scratch
        dx *= dx
        dy *= dy
        dx += dy
        np.minimum(best, dx, out=best)
    return np.sqrt(best), inside


def points_in_polygon(points: object, polygon: object) -> np.ndarray:
    """Which points lie inside the polygon (ray crossing, vectorised over points x edges).

    Points exactly on the boundary may fall either way; use :func:`signed_distance` when the
    boundary matters.

    Examples
    --------
    >>> square = [[0, 0], [1, 0], [1, 1], [0, 1]]
    >>> points_in_polygon([[0.5, 0.5], [1.5, 0.5], [0.5, -0.1]], square)
    array([ True, False, False])
    """
    xy = np.asarray(points, dtype=np.float64).reshape(-1, 2)
    return _distance_and_parity(xy, as_polygon(polygon))[1]


def signed_distance(points: object, polygon: object) -> np.ndarray:
    """Distance (m) from each point to the polygon's boundary, negative inside.

    Examples
    --------
    >>> square = [[0, 0], [2, 0], [2, 2], [0, 2]]
    >>> signed_distance([[1.0, 1.0], [3.0, 1.0], [3.0, 3.0]], square).round(4)
    array([-1.    ,  1.    ,  1.4142])
    """
    xy = np.asarray(points, dtype=np.float64).reshape(-1, 2)
    distance, inside = _distance_and_parity(xy, as_polygon(polygon))
    return np.where(inside, -distance, distance)


@dataclass(frozen=True)
class RegionShape:
    """Size and orientation of a polygonal region, from its area moments.

    Attributes
    ----------
    area : float
        Area in square metres.
    radius : float
        Radius of the disc of the same area, ``sqrt(area / pi)``: the region's size scale.
    centroid : numpy.ndarray
        ``(2,)`` centre of area.
    major_axis : numpy.ndarray
        ``(2,)`` unit vector along the region's long axis (arbitrary but fixed for a disc).
    elongation : float
        ``sqrt(largest / smallest second moment)``: 1 for a disc or square, ~4 for a 4:1 corridor.

    Examples
    --------
    >>> shape = region_shape([[0, 0], [2, 0], [2, 2], [0, 2]])  # a 2 m square
    >>> shape.area, round(shape.radius, 4), shape.centroid.tolist(), round(shape.elongation, 6)
    (4.0, 1.1284, [1.0, 1.0], 1.0)
    """

    area: float
    radius: float
    centroid: np.ndarray
    major_axis: np.ndarray
    elongation: float


def region_shape(polygon: object, origin: object | None = None) -> RegionShape:
    """Area, size scale, centroid and principal axis of a polygon.

    Moments are taken relative to ``origin`` (default: the first vertex), so that translating
    the polygon and the origin together gives bit-identical results.

    Examples
    --------
    >>> shape = region_shape([[0, 0], [4, 0], [4, 1], [0, 1]])
    >>> shape.area, shape.centroid.tolist(), np.abs(shape.major_axis).round(6).tolist()
    (4.0, [2.0, 0.5], [1.0, 0.0])
    >>> round(shape.elongation, 6)
    4.0
    """
    vertices = as_polygon(polygon)
    base = vertices[0] if origin is None else np.asarray(origin, dtype=np.float64)
    x, y = (vertices - base).T
    x_next, y_next = np.roll(x, -1), np.roll(y, -1)
    cross = x * y_next - x_next * y
    area = 0.5 * cross.sum()
    mean_x = ((x + x_next) * cross).sum() / (6.0 * area)
    mean_y = ((y + y_next) * cross).sum() / (6.0 * area)
    xx = (cross * (x * x + x * x_next + x_next * x_next)).sum() / (12.0 * area) - mean_x**2
    yy = (cross * (y * y + y * y_next + y_next * y_next)).sum() / (12.0 * area) - mean_y**2
    xy = (cross * (x * y_next + 2 * x * y + 2 * x_next * y_next + x_next * y)).sum() / (
        24.0 * area
    ) - mean_x * mean_y
    half_gap = np.hypot((xx - yy) / 2.0, xy)
    largest, smallest = (xx + yy) / 2.0 + half_gap, max((xx + yy) / 2.0 - half_gap, 1e-300)
    angle = 0.5 * np.arctan2(2.0 * xy, xx - yy)
    return RegionShape(
        area=float(abs(area)),
        radius=float(np.sqrt(abs(area) / np.pi)),
        centroid=base + np.array([mean_x, mean_y]),
        major_axis=np.array([np.cos(angle), np.sin(angle)]),
        elongation=float(np.sqrt(largest / smallest)),
    )

"""Relation features: the geometry of many candidate paths against one landmark region.

Spatial-relation classifiers (to, towards, from, away from, past, through, across, along,
around, into, out of, in/at, near, by, down; Sec. 4.2) consume these columns. Distances are
given both raw (``_m``, metres) and normalised (``_norm``: divided by the region's size scale
``radius = sqrt(area / pi)``), so a classifier can generalise from a small office to a long
hall. Every feature is computed relative to the region's centroid, hence translating paths,
polygon and centroid together leaves every column unchanged.

==================================  =============================================================
``start_distance_m``, ``_norm``     signed distance to the region at the start (negative inside)
``end_distance_m``, ``_norm``       the same at the end
``min_distance_m``, ``_norm``       the closest approach
``log_centroid_distance_ratio``     ``log((d_end + e) / (d_start + e))``, distances to the centroid,
                                    ``e = 0.1 radius``: negative when the path ends nearer (to)
``centroid_approach_per_length``    ``(d_start - d_end) / path length`` in [-1, 1] (towards / away)
``closest_approach_position``       arc-length fraction (0..1) where the closest approach happens
``fraction_inside``                 fraction of the steps inside the region (in, through)
``fraction_near``                   fraction of the steps within ``near_distance`` m (near, by)
``starts_inside``, ``ends_inside``  0/1 (out of, into)
``entered_then_left``               0/1: outside, then inside, then outside again (through)
``entries``                         how many times the path enters the region
``heading_towards_first_half``      length-weighted mean cosine between motion and direction to the
``heading_towards_second_half``     centroid, over the first / second half of the arc length and
``heading_towards_overall``         over the whole path (towards > 0, away from < 0)
``path_length_m``, ``_norm``        arc length
``straightness``                    straight-line displacement / arc length (0 for a still path)
``turns_around_centroid``           ``|angle swept around the centroid| / 2 pi`` (around)
``centroid_distance_cv``            std / mean of the distance to the centroid (circling: ~0)
``inside_length_m``                 arc length travelled inside (steps half-inside count half)
``inside_length_over_extent``       that over the region's extent along the direction travelled
                                    inside (across, through: ~1)
``chord_centroid_position``         where the centroid projects on the start-to-end chord, as a
                                    fraction of it, clipped to [-1, 2] (past: in (0, 1))
``chord_offset_norm``               the centroid's distance from the chord line / radius (past, by)
``axis_alignment``                  length-weighted mean ``|cos|`` between motion and the region's
                                    major axis (along, down)
``displacement_axis_alignment``     ``|cos|`` between the chord and the major axis
``region_radius_m``                 the region's size scale
``region_elongation``               ``sqrt`` of its principal-moment ratio (1 for a disc)
==================================  =============================================================

The columns after those (:data:`JUDGE_FEATURE_NAMES`) restate the judge's conditions
(docs/judge.md) in forms a linear classifier can threshold sharply: distances clipped to the
few metres around where the judge decides, so their scale is not set by paths 30 m away.

==================================  =============================================================
``end_depth_clipped_m``             how far the end lies inside the region (negative outside),
``start_depth_clipped_m``           the same at the start, both clipped to [-2, 2] m (to, in,
                                    into, at: the end well inside; out of: the start inside)
``end_distance_clipped_m``          the end's distance to the region clipped to [0, 6] m (near,
``min_distance_clipped_m``          past) and the closest approach's, clipped likewise (past)
``centroid_distance_ratio``         centroid distance at the end / at the start, clipped to
                                    [0, 2] (1 for a start at the centroid; towards: <= 1/2)
``region_distance_gain_m``          end distance - start distance to the region, clipped to
                                    [-10, 10] m (away from: >= 5)
``centroid_between_ends``           0/1: start and end lie on opposite sides of the centroid
                                    along the chord (past: "beyond" it)
``entered_ends_outside``            0/1: some step inside and the end outside (through)
``along_length_clipped_m``          arc length of the steps with both ends within 0.5 m of the
                                    region, clipped to [0, 10] m (along, down: >= 5)
==================================  =============================================================

The major axis of a near-isotropic region (``region_elongation`` close to 1: a disc, a square)
is fixed by roundoff, so the two ``axis`` features carry information only for elongated
regions (corridors); classifiers should read them together with ``region_elongation``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from factorgraph_nl.models.feature_inputs import (
    FeatureInputError,
    as_lengths,
    as_paths,
    check_finite,
    pad_with_last_point,
    valid_mask,
)
from factorgraph_nl.models.polygon import (
    RegionShape,
    as_polygon,
    disc_polygon,
    points_in_polygon,
    region_shape,
    signed_distance,
)

__all__ = [
    "JUDGE_FEATURE_NAMES",
    "RELATION_FEATURE_NAMES",
    "TABLE2_FEATURE_NAMES",
    "RegionShape",
    "RelationFeatureConfig",
    "disc_polygon",
    "points_in_polygon",
    "region_shape",
    "relation_feature_names",
    "relation_features",
    "signed_distance",
]

RELATION_FEATURE_NAMES: tuple[str, ...] = (
    "start_distance_m",
    "end_distance_m",
    "min_distance_m",
    "start_distance_norm",
    "end_distance_norm",
    "min_distance_norm",
    "log_centroid_distance_ratio",
    "centroid_approach_per_length",
    "closest_approach_position",
    "fraction_inside",
    "fraction_near",
    "starts_inside",
    "ends_inside",
    "entered_then_left",
    "entries",
    "heading_towards_first_half",
    "heading_towards_second_half",
    "heading_towards_overall",
    "path_length_m",
    "path_length_norm",
    "straightness",
    "turns_around_centroid",
    "centroid_distance_cv",
    "inside_length_m",
    "inside_length_over_extent",
    "chord_centroid_position",
    "chord_offset_norm",
    "axis_alignment",
    "displacement_axis_alignment",
    "region_radius_m",
    "region_elongation",
)
#: Features restating the judge's conditions (module docstring), after the Table 2 ones.
JUDGE_FEATURE_NAMES: tuple[str, ...] = (
    "end_depth_clipped_m",
    "start_depth_clipped_m",
    "end_distance_clipped_m",
    "min_distance_clipped_m",
    "centroid_distance_ratio",
    "region_distance_gain_m",
    "centroid_between_ends",
    "entered_ends_outside",
    "along_length_clipped_m",
)
#: The paper-style features alone (what relation models trained before the judge's were fit on).
TABLE2_FEATURE_NAMES: tuple[str, ...] = RELATION_FEATURE_NAMES
RELATION_FEATURE_NAMES = TABLE2_FEATURE_NAMES + JUDGE_FEATURE_NAMES


@dataclass(frozen=True)
class RelationFeatureConfig:
    """Settings of :func:`relation_features`.

    Parameters
    ----------
    near_distance : float
        Distance (m) to the region within which a step counts as near (``fraction_near``).

    Examples
    --------
    >>> RelationFeatureConfig().near_distance
    2.0
    """

    near_distance: float = 2.0

    def __post_init__(self) -> None:
        if not (np.isfinite(self.near_distance) and self.near_distance > 0):
            raise FeatureInputError(
                "near_distance must be > 0", value=self.near_distance, fix="pass near_distance=2.0"
            )


def relation_feature_names() -> tuple[str, ...]:
    """Names of the columns of :func:`relation_features` (see the module docstring).

    Examples
    --------
    >>> names = relation_feature_names()
    >>> len(names), names[:2], names[31]
    (40, ('start_distance_m', 'end_distance_m'), 'end_depth_clipped_m')
    """
    return RELATION_FEATURE_NAMES


def _ratio(numerator: np.ndarray, denominator: np.ndarray) -> np.ndarray:
    """numerator / denominator, 0 where the denominator is 0."""
    return np.divide(
        numerator, denominator, out=np.zeros(np.shape(numerator)), where=denominator > 0
    )


def _norm(vectors: np.ndarray) -> np.ndarray:
    return np.hypot(vectors[..., 0], vectors[..., 1])


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]


def relation_features(
    paths: object,
    region_polygon: object,
    region_centroid: object,
    *,
    lengths: object = None,
    config: RelationFeatureConfig | None = None,
) -> np.ndarray:
    """Geometry of ``N`` paths against one landmark region, one row of features per path.

    Parameters
    ----------
    paths : array_like
        ``(N, T, 2)`` positions in metres.
    region_polygon : array_like
        ``(K, 2)`` the landmark's region; for a point landmark pass :func:`disc_polygon`.
    region_centroid : array_like
        ``(2,)`` the landmark's centre (headings and turning are measured around it).
    lengths : array_like of int, optional
        ``(N,)`` real lengths; the rest of each row is ignored, as if truncated.
    config : RelationFeatureConfig, optional

    Returns
    -------
    numpy.ndarray
        ``(N, G)`` float, columns named by :func:`relation_feature_names`.

    Examples
    --------
    >>> square = [[0, 0], [1, 0], [1, 1], [0, 1]]
    >>> x = -1.45 + 0.1 * np.arange(41)                 # straight across the unit square
    >>> path = np.stack([x, np.full_like(x, 0.5)], axis=1)[None]
    >>> named = dict(zip(relation_feature_names(), relation_features(path, square, [0.5, 0.5])[0]))
    >>> [round(float(named[n]), 3) for n in ("start_distance_m", "inside_length_m", "straightness")]
    [1.45, 1.0, 1.0]
    >>> round(float(named["fraction_inside"]) * 41)      # 10 of the 41 points are inside
    10
    >>> [float(named[n]) for n in ("starts_inside", "ends_inside", "entered_then_left")]
    [0.0, 0.0, 1.0]
    """
    config = config or RelationFeatureConfig()
    xy = as_paths(paths, "paths")
    n_paths, n_steps, _ = xy.shape
    path_lengths = as_lengths(lengths, n_paths, n_steps)
    check_finite(xy, path_lengths, "paths")
    vertices = as_polygon(region_polygon)
    centroid = np.asarray(region_centroid, dtype=np.float64)
    if centroid.shape != (2,) or not np.isfinite(centroid).all():
        raise FeatureInputError(
            "region_centroid has the wrong shape", value=centroid.shape, fix="pass (x, y) in metres"
        )
    # Work relative to the centroid: translation-invariant, and bit-exact on dyadic inputs.
    shape = region_shape(vertices - centroid, origin=np.zeros(2))
    polygon = vertices - centroid
    rel = pad_with_last_point(xy, path_lengths) - centroid
    valid = valid_mask(path_lengths, n_paths, n_steps)
    counts = valid.sum(axis=1).astype(np.float64)
    rows = np.arange(n_paths)

    distance = signed_distance(rel.reshape(-1, 2), polygon).reshape(n_paths, n_steps)
    inside = distance < 0
    step = np.diff(rel, axis=1)
    step_length = _norm(step)
    arc = np.concatenate([np.zeros((n_paths, 1)), np.cumsum(step_length, axis=1)], axis=1)
    length = arc[:, -1]
    radius = shape.radius
    closest = np.argmin(distance, axis=1)
    start_d, end_d, min_d = distance[:, 0], distance[:, -1], distance[rows, closest]

    centre_distance = _norm(rel)
    eps = 0.1 * radius
    mean_centre = (centre_distance * valid).sum(axis=1) / counts
    var_centre = (((centre_distance - mean_centre[:, None]) ** 2) * valid).sum(axis=1) / counts

    chord = rel[:, -1] - rel[:, 0]
    chord_length = _norm(chord)
    to_centroid = -rel[:, 0]
    chord_position = np.clip(_ratio((to_centroid * chord).sum(axis=1), chord_length**2), -1, 2)
    offset = np.where(
        chord_length > 0, _ratio(np.abs(_cross(chord, to_centroid)), chord_length), _norm(rel[:, 0])
    )

    heading = _heading_features(rel, step, step_length, arc, length)
    inside_length, inside_over_extent = _inside_travel(
        inside, step, step_length, chord, polygon, shape
    )
    axis_along = np.abs(step @ shape.major_axis).sum(axis=1)

    columns = [
        start_d,
        end_d,
        min_d,
        start_d / radius,
        end_d / radius,
        min_d / radius,
        np.log((centre_distance[:, -1] + eps) / (centre_distance[:, 0] + eps)),
        _ratio(centre_distance[:, 0] - centre_distance[:, -1], length),
        _ratio(arc[rows, closest], length),
        (inside & valid).sum(axis=1) / counts,
        ((distance < config.near_distance) & valid).sum(axis=1) / counts,
        inside[:, 0],
        inside[:, -1],
        _entered_then_left(inside),
        (~inside[:, :-1] & inside[:, 1:]).sum(axis=1),
        *heading,
        length,
        length / radius,
        _ratio(chord_length, length),
        np.abs(_swept_angle(rel)) / (2 * np.pi),
        _ratio(np.sqrt(var_centre), mean_centre),
        inside_length,
        inside_over_extent,
        chord_position,
        offset / radius,
        _ratio(axis_along, length),
        _ratio(np.abs(chord @ shape.major_axis), chord_length),
        np.full(n_paths, radius),
        np.full(n_paths, shape.elongation),
        *_judge_columns(distance, inside, centre_distance, rel, step_length),
    ]
    return np.stack([np.asarray(c, dtype=np.float64) for c in columns], axis=1)


def _judge_columns(
    distance: np.ndarray,
    inside: np.ndarray,
    centre_distance: np.ndarray,
    rel: np.ndarray,
    step_length: np.ndarray,
) -> list[np.ndarray]:
    """The :data:`JUDGE_FEATURE_NAMES` columns (see the module docstring)."""
    start_d, end_d = distance[:, 0], distance[:, -1]
    start_c, end_c = centre_distance[:, 0], centre_distance[:, -1]
    ratio = np.where(start_c > 0, _ratio(end_c, start_c), 1.0)
    travel = rel[:, -1] - rel[:, 0]
    # The judge's "beyond": (start - centre) . travel < 0 < (end - centre) . travel.
    start_side = (rel[:, 0] * travel).sum(axis=1)
    end_side = (rel[:, -1] * travel).sum(axis=1)
    close = distance <= 0.5  # the judge's along_distance (0 inside)
    return [
        np.clip(-end_d, -2.0, 2.0),
        np.clip(-start_d, -2.0, 2.0),
        np.clip(end_d, 0.0, 6.0),
        np.clip(distance.min(axis=1), 0.0, 6.0),
        np.clip(ratio, 0.0, 2.0),
        np.clip(end_d - start_d, -10.0, 10.0),
        (start_side < 0) & (end_side > 0),
        inside.any(axis=1) & ~inside[:, -1],
        np.clip((step_length * (close[:, 1:] & close[:, :-1])).sum(axis=1), 0.0, 10.0),
    ]


def _heading_features(
    rel: np.ndarray, step: np.ndarray, step_length: np.ndarray, arc: np.ndarray, length: np.ndarray
) -> list[np.ndarray]:
    """Length-weighted mean cos(motion, direction to the centroid): first half, second, all."""
    midpoint = 0.5 * (rel[:, :-1] + rel[:, 1:])
    # step . unit(-midpoint) = |step| cos(angle); zero where the midpoint is the centroid.
    towards = _ratio(-(step * midpoint).sum(axis=2), _norm(midpoint))
    first = (arc[:, :-1] + 0.5 * step_length) <= 0.5 * length[:, None]
    first_part = _ratio((towards * first).sum(axis=1), (step_length * first).sum(axis=1))
    second_part = _ratio((towards * ~first).sum(axis=1), (step_length * ~first).sum(axis=1))
    return [first_part, second_part, _ratio(towards.sum(axis=1), length)]


def _swept_angle(rel: np.ndarray) -> np.ndarray:
    """Signed angle (radians) the path sweeps around the centroid, summed step by step."""
    angle = np.arctan2(rel[..., 1], rel[..., 0])
    turn = np.diff(angle, axis=1)
    turn = (turn + np.pi) % (2 * np.pi) - np.pi
    return turn.sum(axis=1)


def _entered_then_left(inside: np.ndarray) -> np.ndarray:
    """1 where some inside step has an outside step both before and after it."""
    outside = ~inside
    outside_before = np.logical_or.accumulate(outside, axis=1)
    outside_after = np.logical_or.accumulate(outside[:, ::-1], axis=1)[:, ::-1]
    return (inside[:, 1:-1] & outside_before[:, :-2] & outside_after[:, 2:]).any(axis=1)


def _inside_travel(
    inside: np.ndarray,
    step: np.ndarray,
    step_length: np.ndarray,
    chord: np.ndarray,
    polygon: np.ndarray,
    shape: RegionShape,
) -> tuple[np.ndarray, np.ndarray]:
    """Arc length inside, and that over the region's extent along the inside direction."""
    weight = 0.5 * (inside[:, :-1].astype(np.float64) + inside[:, 1:])
    inside_length = (weight * step_length).sum(axis=1)
    direction = (weight[..., None] * step).sum(axis=1)
    # Fall back to the chord, then the major axis, when the inside motion cancels out.
    direction = np.where(_norm(direction)[:, None] > 0, direction, chord)
    direction = np.where(_norm(direction)[:, None] > 0, direction, shape.major_axis)
    direction = direction / _norm(direction)[:, None]
    projection = polygon @ direction.T
    extent = projection.max(axis=0) - projection.min(axis=0)
    return inside_length, _ratio(inside_length, extent)

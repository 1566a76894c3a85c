"""Verb features: the paper's Table 2 booleans over 1-second windows, averaged over time (Eq. 7).

For a figure path ``r`` and a landmark path ``p`` sampled every ``dt`` seconds, each time step
``t`` gets a window of ``config.window_seconds`` centred on it (clipped at the path's ends) and
six low-level booleans ``g1..g6`` (Sec. 4.1, Table 2):

===  ============================  ========================================================
g1   ``landmark_towards_figure``   the landmark's displacement over the window is faster than
                                   ``moving_speed`` and within ``acos(towards_cos)`` of the
                                   direction from the landmark to the figure's position at t
g2   ``figure_towards_landmark``   the same with figure and landmark swapped
g3   ``visible``                   ``visibility.is_visible(figure_xy, landmark_xy)`` at t;
                                   always true when no visibility is given (nothing occludes)
g4   ``close``                     distance at t below ``close_distance``
g5   ``landmark_moving``           the landmark's window speed exceeds ``moving_speed``
g6   ``figure_moving``             the figure's window speed exceeds ``moving_speed``
===  ============================  ========================================================

The 21 paper features (:data:`PAPER_FEATURE_NAMES`) are the time means of the six booleans
and of their 15 pairwise conjunctions (named ``"<a>_and_<b>"``, e.g. ``"close_and_figure_moving"``).

Means over the whole path cannot say *when* something holds: "far at start, close at end"
(meet, bring) and "close at start, far at end" (leave) give the same ``close`` mean. With
``config.temporal_thirds=True`` the extractor appends :data:`TEMPORAL_FEATURE_NAMES`: each
boolean's mean over the first and over the last third of the path, and
``distance_end_share = d_end / (d_start + d_end)``. They stay in [0, 1] and, like Eq. 7,
do not depend on the path's duration or on the scale of the scene.

Means also cannot say *whether* something ever happens: one step within 2.5 m of a person
moves the ``close`` mean of a 60-step path by 0.017, yet it is what breaks "avoid", and one
step within reach is what "bring" and "meet" need. With ``config.extremes=True`` the extractor
appends :data:`EXTREME_FEATURE_NAMES`: each boolean's maximum over the path (``<name>_ever``)
and its value at the last step (``<name>_at_end``).
"""

from __future__ import annotations

from dataclasses import dataclass
from itertools import combinations
from typing import Protocol

import numpy as np

from factorgraph_nl.models.feature_inputs import (
    FeatureInputError,
    as_lengths,
    as_paths,
    check_finite,
    pad_with_last_point,
    valid_mask,
)

__all__ = [
    "BOOLEAN_NAMES",
    "EXTREME_FEATURE_NAMES",
    "PAPER_FEATURE_NAMES",
    "TEMPORAL_FEATURE_NAMES",
    "VerbFeatureConfig",
    "Visibility",
    "verb_booleans",
    "verb_feature_names",
    "verb_features",
    "window_half_steps",
]

BOOLEAN_NAMES: tuple[str, ...] = (
    "landmark_towards_figure",
    "figure_towards_landmark",
    "visible",
    "close",
    "landmark_moving",
    "figure_moving",
)
_PAIRS: tuple[tuple[int, int], ...] = tuple(combinations(range(len(BOOLEAN_NAMES)), 2))
PAPER_FEATURE_NAMES: tuple[str, ...] = BOOLEAN_NAMES + tuple(
    f"{BOOLEAN_NAMES[i]}_and_{BOOLEAN_NAMES[j]}" for i, j in _PAIRS
)
TEMPORAL_FEATURE_NAMES: tuple[str, ...] = (
    *(f"{name}_first_third" for name in BOOLEAN_NAMES),
    *(f"{name}_last_third" for name in BOOLEAN_NAMES),
    "distance_end_share",
)
EXTREME_FEATURE_NAMES: tuple[str, ...] = (
    *(f"{name}_ever" for name in BOOLEAN_NAMES),
    *(f"{name}_at_end" for name in BOOLEAN_NAMES),
)
_PAIR_ROWS = np.array([i for i, _ in _PAIRS])
_PAIR_COLS = np.array([j for _, j in _PAIRS])


class Visibility(Protocol):
    """What the extractor needs from :class:`factorgraph_nl.world.visibility.Visibility`.

    Anything with an ``is_visible`` method of this signature works (a structural type).

    Examples
    --------
    >>> class WallEverywhere:  # nothing is ever in sight
    ...     def is_visible(self, a_xy, b_xy):
    ...         return np.zeros(len(a_xy), dtype=bool)
    >>> figure = np.array([[[0.0, 0.0], [0.5, 0.0], [1.0, 0.0]]])
    >>> booleans, _ = verb_booleans(
    ...     figure, np.array([[2.9, 0.0]] * 3), dt=0.5, visibility=WallEverywhere()
    ... )
    >>> BOOLEAN_NAMES[2], booleans[0, :, 2].tolist()
    ('visible', [False, False, False])
    """

    def is_visible(self, a_xy: np.ndarray, b_xy: np.ndarray) -> np.ndarray:
        """Vectorised line of sight: ``(M, 2), (M, 2) or (2,) -> (M,)`` bool.

        The extractor passes a single ``(2,)`` point when the landmark never moves (a place,
        an object, a person standing still): the world's implementation then reads one
        cached visibility map instead of walking M rays (~3 ms instead of ~0.8 s for 10^5).

        Examples
        --------
        >>> from factorgraph_nl.world.maps import OccupancyMap
        >>> from factorgraph_nl.world.visibility import Visibility as GridVisibility
        >>> grid = np.zeros((3, 5), dtype=np.int8)
        >>> grid[:, 2] = 100  # a wall across the map
        >>> vis: Visibility = GridVisibility(OccupancyMap.from_array(grid, resolution=1.0))
        >>> vis.is_visible(np.array([[0.5, 1.5], [3.5, 1.5]]), np.array([4.5, 1.5])).tolist()
        [False, True]
        """
        ...


@dataclass(frozen=True)
class VerbFeatureConfig:
    """Thresholds of the Table 2 booleans.

    Parameters
    ----------
    window_seconds : float
        Width of the window centred on each step (the paper's 1 s).
    moving_speed : float
        Window speed (m/s) above which something counts as moving.
    towards_cos : float
        Minimum cosine between a mover's displacement and the direction to the other one.
    close_distance : float
        Distance (m) below which figure and landmark are close.
    temporal_thirds : bool
        Append :data:`TEMPORAL_FEATURE_NAMES` to the paper's 21 features.
    extremes : bool
        Append :data:`EXTREME_FEATURE_NAMES` (after the temporal ones).

    Examples
    --------
    >>> VerbFeatureConfig().close_distance
    2.0
    >>> VerbFeatureConfig(moving_speed=-1)
    Traceback (most recent call last):
    ...
    factorgraph_nl.models.feature_inputs.FeatureInputError: moving_speed must be >= 0 -1; ...
    """

    window_seconds: float = 1.0
    moving_speed: float = 0.15
    towards_cos: float = 0.5
    close_distance: float = 2.0
    temporal_thirds: bool = False
    extremes: bool = False

    def __post_init__(self) -> None:
        checks = (
            ("window_seconds", self.window_seconds > 0, "must be > 0"),
            ("moving_speed", self.moving_speed >= 0, "must be >= 0"),
            ("towards_cos", -1 <= self.towards_cos < 1, "must be in [-1, 1)"),
            ("close_distance", self.close_distance > 0, "must be > 0"),
        )
        for field, ok, rule in checks:
            value = getattr(self, field)
            if not (ok and np.isfinite(value)):
                raise FeatureInputError(
                    f"{field} {rule}", value=value, fix=f"pass a finite {field} that {rule}"
                )


def verb_feature_names(config: VerbFeatureConfig | None = None) -> tuple[str, ...]:
    """Names of the columns :func:`verb_features` returns for ``config``.

    Examples
    --------
    >>> names = verb_feature_names()
    >>> len(names), names[3], names[-1]
    (21, 'close', 'landmark_moving_and_figure_moving')
    >>> len(verb_feature_names(VerbFeatureConfig(temporal_thirds=True)))
    34
    >>> len(verb_feature_names(VerbFeatureConfig(temporal_thirds=True, extremes=True)))
    46
    """
    config = config or VerbFeatureConfig()
    return (
        PAPER_FEATURE_NAMES
        + (TEMPORAL_FEATURE_NAMES if config.temporal_thirds else ())
        + (EXTREME_FEATURE_NAMES if config.extremes else ())
    )


def window_half_steps(dt: float, window_seconds: float = 1.0) -> int:
    """Steps on each side of the centre: ``round(window / (2 dt))``, at least one.

    Examples
    --------
    >>> window_half_steps(0.1), window_half_steps(0.25), window_half_steps(1.0)
    (5, 2, 1)
    """
    return max(1, int(np.floor(window_seconds / (2.0 * dt) + 0.5)))


def _check_dt(dt: float) -> float:
    if not (isinstance(dt, int | float | np.floating | np.integer) and np.isfinite(dt) and dt > 0):
        raise FeatureInputError(
            "dt must be a positive number of seconds", value=dt, fix="pass dt=0.1"
        )
    return float(dt)


def _as_landmark(landmark: object, n_paths: int, n_steps: int) -> np.ndarray:
    try:
        array = np.asarray(landmark, dtype=np.float64)
    except (TypeError, ValueError):
        array = np.zeros(0)
    if array.shape == (n_steps, 2):
        return np.broadcast_to(array, (n_paths, n_steps, 2))
    if array.shape != (n_paths, n_steps, 2):
        raise FeatureInputError(
            "landmark has the wrong shape",
            value=array.shape,
            fix=f"pass landmark as ({n_paths}, {n_steps}, 2) like figure, or ({n_steps}, 2) shared",
        )
    return array


def _window_displacement(component: np.ndarray, low: np.ndarray, high: np.ndarray) -> np.ndarray:
    """One coordinate's displacement over each window; indices are (T,) or per path (N, T)."""
    if high.ndim == 1:
        return component[:, high] - component[:, low]
    flat = component.ravel()
    offset = np.arange(component.shape[0])[:, None] * component.shape[1]
    return flat[offset + high] - flat[offset + low]


def _moving_towards(
    move: tuple[np.ndarray, np.ndarray, np.ndarray],
    moving: np.ndarray,
    to_other: tuple[np.ndarray, np.ndarray, np.ndarray],
    towards_cos: float,
) -> np.ndarray:
    """Moving, and the displacement is within the angle threshold of the direction to the other.

    ``move`` and ``to_other`` are (x, y, length) triples of (N, T) arrays.
    """
    dot = move[0] * to_other[0] + move[1] * to_other[1]
    norms = move[2] * to_other[2]
    # dot > cos |a| |b| avoids dividing; false when the two coincide (norms == 0).
    return moving & (dot > towards_cos * norms) & (norms > 0)


def verb_booleans(
    figure: object,
    landmark: object,
    *,
    dt: float,
    visibility: Visibility | None = None,
    config: VerbFeatureConfig | None = None,
    lengths: object = None,
) -> tuple[np.ndarray, np.ndarray]:
    """The six Table 2 booleans at every step, before averaging.

    Parameters are those of :func:`verb_features`.

    Returns
    -------
    booleans : numpy.ndarray
        ``(N, T, 6)`` bool in the order of :data:`BOOLEAN_NAMES`; false on padding steps.
    valid : numpy.ndarray
        ``(N, T)`` bool, true on the real (non-padding) steps.

    Examples
    --------
    >>> figure = np.array([[[0.0, 0.0], [0.5, 0.0], [1.0, 0.0]]])
    >>> booleans, valid = verb_booleans(figure, np.array([[2.9, 0.0]] * 3), dt=0.5)
    >>> booleans[0].astype(int)  # walks at 1 m/s towards a landmark 2.9 m away
    array([[0, 1, 1, 0, 0, 1],
           [0, 1, 1, 0, 0, 1],
           [0, 1, 1, 1, 0, 1]])
    """
    booleans, valid, _ = _booleans_and_distance(
        figure,
        landmark,
        dt=dt,
        visibility=visibility,
        config=config or VerbFeatureConfig(),
        lengths=lengths,
    )
    return booleans, valid


def _booleans_and_distance(
    figure: object,
    landmark: object,
    *,
    dt: float,
    visibility: Visibility | None,
    config: VerbFeatureConfig,
    lengths: object,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    dt = _check_dt(dt)
    figure_xy = as_paths(figure, "figure")
    n_paths, n_steps, _ = figure_xy.shape
    landmark_xy = _as_landmark(landmark, n_paths, n_steps)
    path_lengths = as_lengths(lengths, n_paths, n_steps)
    check_finite(figure_xy, path_lengths, "figure")
    check_finite(landmark_xy, path_lengths, "landmark")
    figure_xy = pad_with_last_point(figure_xy, path_lengths)
    landmark_xy = pad_with_last_point(landmark_xy, path_lengths)
    valid = valid_mask(path_lengths, n_paths, n_steps)

    half = window_half_steps(dt, config.window_seconds)
    steps = np.arange(n_steps)
    if path_lengths is None:
        high = np.minimum(steps + half, n_steps - 1)
    else:
        high = np.minimum(steps[None, :] + half, path_lengths[:, None] - 1)
    low = np.minimum(np.maximum(steps - half, 0), high)
    duration = (high - low) * dt
    with np.errstate(divide="ignore", invalid="ignore"):
        inverse_duration = np.where(duration > 0, 1.0 / duration, 0.0)

    # Separate contiguous x and y planes: several times faster than strided (..., 2) maths.
    fx, fy = np.ascontiguousarray(figure_xy[..., 0]), np.ascontiguousarray(figure_xy[..., 1])
    lx, ly = np.ascontiguousarray(landmark_xy[..., 0]), np.ascontiguousarray(landmark_xy[..., 1])
    figure_dx, figure_dy = _window_displacement(fx, low, high), _window_displacement(fy, low, high)
    landmark_dx = _window_displacement(lx, low, high)
    landmark_dy = _window_displacement(ly, low, high)
    figure_travel = np.sqrt(figure_dx * figure_dx + figure_dy * figure_dy)
    landmark_travel = np.sqrt(landmark_dx * landmark_dx + landmark_dy * landmark_dy)
    figure_moving = figure_travel * inverse_duration > config.moving_speed
    landmark_moving = landmark_travel * inverse_duration > config.moving_speed
    gap_x, gap_y = fx - lx, fy - ly  # from the landmark to the figure
    distance = np.sqrt(gap_x * gap_x + gap_y * gap_y)

    # Built as (N, 6, T) so the conjunction counts are one batched matrix product.
    stacked = np.empty((n_paths, len(BOOLEAN_NAMES), n_steps), dtype=bool)
    stacked[:, 0] = _moving_towards(
        (landmark_dx, landmark_dy, landmark_travel),
        landmark_moving,
        (gap_x, gap_y, distance),
        config.towards_cos,
    )
    stacked[:, 1] = _moving_towards(
        (figure_dx, figure_dy, figure_travel),
        figure_moving,
        (-gap_x, -gap_y, distance),
        config.towards_cos,
    )
    stacked[:, 2] = _visible(visibility, figure_xy, landmark_xy, valid)
    stacked[:, 3] = distance < config.close_distance
    stacked[:, 4] = landmark_moving
    stacked[:, 5] = figure_moving
    if path_lengths is not None:
        stacked &= valid[:, None, :]
    booleans = stacked.transpose(0, 2, 1)
    return booleans, valid, distance


def _visible(
    visibility: Visibility | None,
    figure_xy: np.ndarray,
    landmark_xy: np.ndarray,
    valid: np.ndarray,
) -> np.ndarray:
    """IsVisible at every real step, in one batched call.

    Candidates share the history H: a step where every candidate is at the same point (and the
    landmark too) is asked once, not N times (ray walks cost ~10 us a pair). A landmark that
    never moves is passed as one (2,) point, which the world answers from one cached map.
    """
    if visibility is None:
        return valid
    visible = np.zeros(valid.shape, dtype=bool)
    if not valid.any():
        return visible
    shared = valid.all(axis=0) & _same_in_every_row(figure_xy) & _same_in_every_row(landmark_xy)
    each = valid & ~shared[None, :]
    if not shared.any() and each.all():  # nothing shared, nothing padded: no gathers needed
        figure_points, landmark_points = figure_xy.reshape(-1, 2), landmark_xy.reshape(-1, 2)
    else:
        figure_points = np.concatenate([figure_xy[0, shared], figure_xy[each]])
        landmark_points = np.concatenate([landmark_xy[0, shared], landmark_xy[each]])
    if (landmark_points == landmark_points[0]).all():
        answer = visibility.is_visible(figure_points, landmark_points[0].copy())
    else:
        answer = visibility.is_visible(figure_points, landmark_points)
    answer = np.asarray(answer)
    _check_visibility_answer(answer, len(figure_points))
    answer = answer.astype(bool)
    n_shared = int(shared.sum())
    visible[:, shared] = answer[:n_shared]
    visible[each] = answer[n_shared:]
    return visible


def _same_in_every_row(paths: np.ndarray) -> np.ndarray:
    """(T,) bool: the steps where every path is at the same point as the first one."""
    n_paths, n_steps, _ = paths.shape
    same = (paths == paths[:1]).reshape(n_paths, 2 * n_steps).all(axis=0)
    return same.reshape(n_steps, 2).all(axis=1)


def _check_visibility_answer(answer: np.ndarray, expected: int) -> None:
    if answer.shape != (expected,):
        raise FeatureInputError(
            "visibility.is_visible returned the wrong shape",
            value=answer.shape,
            fix="is_visible(a_xy (M,2), b_xy (M,2) or (2,)) must return an (M,) bool array",
        )


def verb_features(
    figure: object,
    landmark: object,
    *,
    dt: float,
    visibility: Visibility | None = None,
    config: VerbFeatureConfig | None = None,
    lengths: object = None,
) -> np.ndarray:
    """Features of a verb for many candidate (figure, landmark) path pairs at once (Eq. 7).

    Parameters
    ----------
    figure : array_like
        ``(N, T, 2)``: the figure's positions (metres), one row per candidate path.
    landmark : array_like
        ``(N, T, 2)``, or ``(T, 2)`` shared by every candidate (broadcast).
    dt : float
        Seconds between samples.
    visibility : Visibility, optional
        Anything with a vectorised ``is_visible((M, 2), (M, 2)) -> (M,)``; ``None`` treats the
        pair as always visible (the ``visible`` boolean is then constantly 1).
    config : VerbFeatureConfig, optional
        Thresholds, and whether to append the temporal-thirds features.
    lengths : array_like of int, optional
        ``(N,)`` real lengths; steps at or beyond a path's length are ignored, exactly as if
        the arrays had been truncated.

    Returns
    -------
    numpy.ndarray
        ``(N, F)`` float in [0, 1], columns named by :func:`verb_feature_names`.

    Examples
    --------
    >>> t = np.arange(51) * 0.1                      # 5 s at 10 Hz
    >>> figure = np.stack([t, np.zeros_like(t)], axis=1)[None]   # 1 m/s along x
    >>> features = verb_features(figure, [[6.0, 0.0]] * 51, dt=0.1)
    >>> named = dict(zip(verb_feature_names(), features[0]))
    >>> [float(named[n]) for n in ("figure_moving", "figure_towards_landmark", "landmark_moving")]
    [1.0, 1.0, 0.0]
    >>> round(named["close"] * 51)                   # closer than 2 m after t = 4 s
    10
    """
    config = config or VerbFeatureConfig()
    booleans, valid, distance = _booleans_and_distance(
        figure, landmark, dt=dt, visibility=visibility, config=config, lengths=lengths
    )
    counts = valid.sum(axis=1, dtype=np.float64)[:, None]
    weights = booleans.transpose(0, 2, 1).astype(np.float64)  # (N, 6, T), contiguous
    # co_counts[n, i, j] = number of steps where g_i and g_j both hold; the diagonal is g_i alone.
    co_counts = np.matmul(weights, weights.transpose(0, 2, 1))
    singles = np.diagonal(co_counts, axis1=1, axis2=2)
    columns = [singles / counts, co_counts[:, _PAIR_ROWS, _PAIR_COLS] / counts]
    if config.temporal_thirds:
        columns.extend(_temporal_thirds(weights, valid, distance))
    if config.extremes:
        last = valid.sum(axis=1) - 1
        columns.append((singles > 0).astype(np.float64))
        columns.append(weights[np.arange(len(last)), :, last])
    return np.concatenate(columns, axis=1)


def _temporal_thirds(
    weights: np.ndarray, valid: np.ndarray, distance: np.ndarray
) -> list[np.ndarray]:
    n_steps = valid.shape[1]
    lengths = valid.sum(axis=1)
    third = np.maximum(1, -(-lengths // 3))  # ceil(L / 3), at least one step
    steps = np.arange(n_steps)[None, :]
    first = (steps < third[:, None]).astype(np.float64)
    last = (valid & (steps >= (lengths - third)[:, None])).astype(np.float64)
    first_means = np.matmul(weights, first[:, :, None])[..., 0] / third[:, None]
    last_means = np.matmul(weights, last[:, :, None])[..., 0] / third[:, None]
    start = distance[:, 0]
    end = distance[np.arange(len(lengths)), lengths - 1]
    total = start + end
    share = np.divide(end, total, out=np.full_like(total, 0.5), where=total > 0)
    return [first_means, last_means, share[:, None]]

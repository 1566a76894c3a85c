"""Verb features for every (figure path, landmark path) pair at once, sharing per-path work.

:func:`verb_features_pairs` gives, bit for bit, what :func:`~factorgraph_nl.models.features.
verb_features` gives on the A x B pairs spelled out (``np.repeat`` the figures, ``np.tile``
the landmarks), but does the per-path parts once per path instead of once per pair:

- window displacements, speeds and the two *moving* booleans depend on one path only
  (A + B paths instead of A x B pairs);
- *visible* is asked once per distinct (figure point, landmark point) at a time step:
  candidates share the history and the prefixes of their paths, so most of the A x B x T
  questions repeat (and the world's visibility caches the answers per cell pair);
- the 21 + 13 averages are counts of the 64 possible six-boolean codes, one ``bincount``.

Only the distance, the two *towards* booleans and *close* are computed per pair and step,
with the same elementwise formulas as the pairwise extractor, so every boolean, and hence
every feature, is identical.
"""

from __future__ import annotations

import numpy as np

from factorgraph_nl.models.feature_config import (
    _PAIRS,
    BOOLEAN_NAMES,
    VerbFeatureConfig,
    Visibility,
    _check_dt,
    window_half_steps,
)
from factorgraph_nl.models.feature_inputs import FeatureInputError, as_paths, check_finite
from factorgraph_nl.models.features import _check_visibility_answer, distance_bank_features

__all__ = ["verb_features_pairs"]

_N_BOOLEANS = len(BOOLEAN_NAMES)
_N_CODES = 2**_N_BOOLEANS
_CODES = np.arange(_N_CODES)
_BITS = ((_CODES[:, None] >> np.arange(_N_BOOLEANS)[None, :]) & 1).astype(np.float64)
# Code -> the 6 singles then the 15 conjunctions, in PAPER_FEATURE_NAMES order.
_PAPER_MATRIX = np.concatenate(
    [_BITS, np.stack([_BITS[:, i] * _BITS[:, j] for i, j in _PAIRS], axis=1)], axis=1
)


def _window(component: np.ndarray, low: np.ndarray, high: np.ndarray) -> np.ndarray:
    return component[:, high] - component[:, low]


def _motion(xy: np.ndarray, low, high, inverse_duration, moving_speed):
    x, y = np.ascontiguousarray(xy[..., 0]), np.ascontiguousarray(xy[..., 1])
    dx, dy = _window(x, low, high), _window(y, low, high)
    travel = np.sqrt(dx * dx + dy * dy)
    return x, y, dx, dy, travel, travel * inverse_duration > moving_speed


def _point_ids(points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Distinct points of (M, 2) and each row's index among them (equal values, equal id)."""
    as_complex = np.ascontiguousarray(points).view(np.complex128)[:, 0]
    distinct, inverse = np.unique(as_complex, return_inverse=True)
    return np.stack([distinct.real, distinct.imag], axis=1), inverse.reshape(-1)


def _slots(xy: np.ndarray, low: np.ndarray, high: np.ndarray):
    """Distinct (step, window) situations of a set of paths.

    Everything per-path at step t (the position, the window displacement, moving) is a
    function of the points at ``low[t]``, ``t`` and ``high[t]``: paths that share them
    there (the history, a common prefix) share the slot. Returns the distinct points, the
    point id of each slot, each slot's step, a representative (path, step) of each slot,
    and the slot of every (path, step).
    """
    n_paths, n_steps, _ = xy.shape
    points, point_id = _point_ids(xy.reshape(-1, 2))
    point_id = point_id.reshape(n_paths, n_steps)
    n_points = len(points)
    steps = np.arange(n_steps)
    key = steps * n_points + point_id[:, low]
    key = (key * n_points + point_id) * n_points + point_id[:, high]
    _, first, slot_of = np.unique(key.ravel(), return_index=True, return_inverse=True)
    path, step = np.divmod(first, n_steps)
    return points, point_id[path, step], step, path, slot_of.reshape(n_paths, n_steps)


def _visible_slots(visibility, figure_points, slot_point, landmark, slot_step) -> np.ndarray:
    """(slots, B) or (slots, 1): IsVisible between each slot's point and each landmark path."""
    n_slots = len(slot_point)
    if visibility is None:
        return np.ones((n_slots, 1), dtype=bool)
    flat_landmark = landmark.reshape(-1, 2)
    if (flat_landmark == flat_landmark[0]).all():
        # The pairwise extractor asks one cached map for a landmark that never moves.
        answer = np.asarray(
            visibility.is_visible(figure_points[slot_point], flat_landmark[0].copy())
        )
        _check_visibility_answer(answer, n_slots)
        return answer.astype(bool)[:, None]
    landmark_points, landmark_id = _point_ids(flat_landmark)
    landmark_id = landmark_id.reshape(landmark.shape[0], landmark.shape[1])
    pair_key = slot_point[:, None] * len(landmark_points) + landmark_id[:, slot_step].T
    keys, key_of = np.unique(pair_key, return_inverse=True)
    a_index, b_index = np.divmod(keys, len(landmark_points))
    answer = np.asarray(visibility.is_visible(figure_points[a_index], landmark_points[b_index]))
    _check_visibility_answer(answer, len(keys))
    return answer.astype(bool)[key_of.reshape(pair_key.shape)]


def verb_features_pairs(
    figure: object,
    landmark: object,
    *,
    dt: float,
    visibility: Visibility | None = None,
    config: VerbFeatureConfig | None = None,
    scratch: dict | None = None,
) -> np.ndarray:
    """Verb features of every pair of ``A`` figure paths and ``B`` landmark paths.

    Parameters
    ----------
    figure : array_like
        ``(A, T, 2)`` figure paths.
    landmark : array_like
        ``(B, T, 2)`` landmark paths (the same ``T``).
    dt, visibility, config
        As for :func:`~factorgraph_nl.models.features.verb_features`.
    scratch : dict, optional
        Where to remember the figure's slots for another call with the same read-only
        figure array (several verb factors of one graph score the same robot paths).

    Returns
    -------
    numpy.ndarray
        ``(A, B, F)``: row ``[a, b]`` equals ``verb_features(figure[a:a+1], landmark[b:b+1])``.

    Examples
    --------
    >>> from factorgraph_nl.models.features import verb_features
    >>> t = np.arange(6.0)
    >>> robots = np.stack([np.stack([t, 0 * t], 1), np.stack([0 * t, t], 1)])  # (2, 6, 2)
    >>> people = np.stack([np.stack([t + 1, 0 * t], 1), np.full((6, 2), 3.0)])  # (2, 6, 2)
    >>> pairs = verb_features_pairs(robots, people, dt=1.0)
    >>> spelled = verb_features(np.repeat(robots, 2, 0), np.tile(people, (2, 1, 1)), dt=1.0)
    >>> pairs.shape, bool(np.array_equal(pairs.reshape(4, -1), spelled))
    ((2, 2, 21), True)
    """
    config = config or VerbFeatureConfig()
    dt = _check_dt(dt)
    figure_xy = as_paths(figure, "figure")
    landmark_xy = as_paths(landmark, "landmark")
    n_figures, n_steps, _ = figure_xy.shape
    n_landmarks = landmark_xy.shape[0]
    if landmark_xy.shape[1] != n_steps:
        raise FeatureInputError(
            "landmark has the wrong shape",
            value=landmark_xy.shape,
            fix=f"pass landmark paths with T={n_steps} steps like figure",
        )
    check_finite(figure_xy, None, "figure")
    check_finite(landmark_xy, None, "landmark")

    half = window_half_steps(dt, config.window_seconds)
    steps = np.arange(n_steps)
    high = np.minimum(steps + half, n_steps - 1)
    low = np.minimum(np.maximum(steps - half, 0), high)
    duration = (high - low) * dt
    with np.errstate(divide="ignore", invalid="ignore"):
        inverse_duration = np.where(duration > 0, 1.0 / duration, 0.0)
    key = ("verb slots", id(figure_xy), half)
    known = scratch.get(key) if scratch is not None else None
    if known is None or known[0] is not figure_xy:
        known = (figure_xy, _slots(figure_xy, low, high))
        if scratch is not None and not figure_xy.flags.writeable:
            scratch[key] = known  # keeps figure_xy alive, so its id stays its own
    figure_points, slot_point, slot_step, slot_path, slot_of = known[1]
    fx, fy, fdx, fdy, f_travel, f_moving = (
        a[slot_path, slot_step]
        for a in _motion(figure_xy, low, high, inverse_duration, config.moving_speed)
    )
    lx, ly, ldx, ldy, l_travel, l_moving = (
        a[:, slot_step].T
        for a in _motion(landmark_xy, low, high, inverse_duration, config.moving_speed)
    )
    # Per slot and landmark path, with the pairwise extractor's own expressions.
    gap_x = fx[:, None] - lx
    gap_y = fy[:, None] - ly
    distance = np.sqrt(gap_x * gap_x + gap_y * gap_y)
    cos = config.towards_cos
    dot = ldx * gap_x + ldy * gap_y
    norms = l_travel * distance
    landmark_towards = l_moving & (dot > cos * norms) & (norms > 0)
    dot = fdx[:, None] * -gap_x + fdy[:, None] * -gap_y
    norms = f_travel[:, None] * distance
    figure_towards = f_moving[:, None] & (dot > cos * norms) & (norms > 0)
    visible = _visible_slots(visibility, figure_points, slot_point, landmark_xy, slot_step)

    code = landmark_towards.astype(np.uint8)
    code |= figure_towards.view(np.uint8) << 1
    code |= visible.view(np.uint8) << 2
    code |= (distance < config.close_distance).view(np.uint8) << 3
    code |= l_moving.view(np.uint8) << 4
    code |= f_moving.view(np.uint8)[:, None] << 5

    # per_pair[b, a, t]: the code of pair (a, b) at step t (one gather, contiguous in t)
    per_pair = code.T[:, slot_of]
    whole = _code_counts(per_pair)  # (B * A, 64)
    columns = [whole @ _PAPER_MATRIX / float(n_steps)]
    if config.temporal_thirds:
        third = max(1, -(-n_steps // 3))
        for part in (per_pair[..., :third], per_pair[..., n_steps - third :]):
            singles = [((part >> i) & 1).sum(axis=-1, dtype=np.int64) for i in range(6)]
            columns.append(np.stack(singles, axis=-1).reshape(-1, 6) / third)
        start, end = (_pair_distance(figure_xy, landmark_xy, t) for t in (0, n_steps - 1))
        total = start + end
        share = np.divide(end, total, out=np.full_like(total, 0.5), where=total > 0)
        columns.append(share[:, None])
    if config.extremes:
        columns.append((whole @ _BITS > 0).astype(np.float64))
        columns.append(_BITS[per_pair[..., -1].reshape(-1)])
    if config.distance_bank:
        # distance[slot, b] -> per pair and step (landmark-major, like the codes)
        per_step = distance.T[:, slot_of].reshape(-1, n_steps)
        everywhere = np.ones(per_step.shape, dtype=bool)
        columns.append(distance_bank_features(per_step, everywhere, config.distance_bank))
    features = np.concatenate(columns, axis=1).reshape(n_landmarks, n_figures, -1)
    return features.transpose(1, 0, 2)


def _pair_distance(figure: np.ndarray, landmark: np.ndarray, step: int) -> np.ndarray:
    """(B * A,) distances at ``step``, landmark-major like the codes."""
    gap_x = figure[None, :, step, 0] - landmark[:, None, step, 0]
    gap_y = figure[None, :, step, 1] - landmark[:, None, step, 1]
    return np.sqrt(gap_x * gap_x + gap_y * gap_y).ravel()


def _code_counts(per_pair: np.ndarray) -> np.ndarray:
    """(pairs, 64) float: how many steps of each pair have each code."""
    n_steps = per_pair.shape[-1]
    flat = per_pair.reshape(-1, n_steps)
    n_pairs = len(flat)
    index = flat + (np.arange(n_pairs, dtype=np.int64) * _N_CODES)[:, None]
    counts = np.bincount(index.ravel(), minlength=n_pairs * _N_CODES)
    return counts.reshape(n_pairs, _N_CODES).astype(np.float64)

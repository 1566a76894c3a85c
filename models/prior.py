"""The prior p(s_1..s_T) over state sequences (Eq. 3, last term).

- Robot: no abrupt reversals (each turn sharper than 150° between consecutive motion
  steps costs :data:`REVERSAL_COST` nats, including a reversal of the motion the history
  ends with), no faster than its top speed, and ``-inf`` for any planned state, or any
  point between consecutive states, in occupied or unknown space. Given the path's pieces
  (its pathlets, resampled), an out-and-back along one pathlet counts too: down a short
  dead end and back can fit between two states and leave no trace in them
  (:func:`joint_reversals`).
- People: a person moves at a person's speed (faster steps are penalised), and keeps
  the velocity they were last observed with (a Gaussian on the velocity change).
- Objects and places are stationary: they have no state variable at all.

All functions take state sequences (N, T, 2), history first, and return (N,) log-priors.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from factorgraph_nl.world.paths import distinct_pieces

__all__ = [
    "REVERSAL_COST",
    "densify",
    "joint_reversals",
    "occupancy_by_step",
    "occupancy_log_prior",
    "person_path_log_prior",
    "reversal_count",
    "robot_path_log_prior",
]

#: Nats charged per abrupt reversal (turn sharper than 150°).
REVERSAL_COST = 3.0
_REVERSAL_COS = np.cos(np.deg2rad(150.0))


def densify(states: np.ndarray, spacing: float) -> np.ndarray:
    """Points every ``spacing`` metres (or closer) along each sequence: (N, M, 2).

    Examples
    --------
    >>> densify(np.array([[[0.0, 0.0], [1.0, 0.0]]]), 0.5)[0].tolist()
    [[0.0, 0.0], [0.5, 0.0], [1.0, 0.0]]
    """
    states = np.asarray(states, dtype=float)
    if states.shape[1] < 2:
        return states
    step = np.linalg.norm(np.diff(states, axis=1), axis=-1)
    pieces = max(1, int(np.ceil(step.max(initial=0.0) / spacing)))
    t = np.arange(pieces) / pieces
    a, b = states[:, :-1, None], states[:, 1:, None]
    inner = (a + (b - a) * t[None, None, :, None]).reshape(len(states), -1, 2)
    return np.concatenate([inner, states[:, -1:]], axis=1)


def occupancy_log_prior(
    states: np.ndarray, is_free: Callable[[np.ndarray], np.ndarray], spacing: float
) -> np.ndarray:
    """0 where every point along the sequence is free, ``-inf`` otherwise: (N,).

    Examples
    --------
    >>> wall = lambda xy: xy[..., 0] < 1.5
    >>> paths = np.array([[[0.0, 0.0], [1.0, 0.0]], [[0.0, 0.0], [2.0, 0.0]]])
    >>> occupancy_log_prior(paths, wall, 0.1).tolist()
    [0.0, -inf]
    """
    free = np.asarray(is_free(densify(states, spacing)), dtype=bool).all(axis=1)
    return np.where(free, 0.0, -np.inf)


def _steps(states: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    step = np.diff(states, axis=1)
    return step, np.linalg.norm(step, axis=-1)


def reversal_count(states: np.ndarray, min_step: float = 1e-3) -> np.ndarray:
    """Number of turns sharper than 150° between consecutive moving steps: (N,).

    Examples
    --------
    >>> back = np.array([[[0.0, 0], [1, 0], [0, 0]], [[0.0, 0], [1, 0], [2, 0]]])
    >>> reversal_count(back).tolist()
    [1, 0]
    """
    step = np.diff(np.asarray(states, dtype=float), axis=1)
    if step.shape[1] < 2:
        return np.zeros(len(states), dtype=int)
    return np.count_nonzero(_sharp(step[:, :-1], step[:, 1:], min_step), axis=1)


def _sharp(before: np.ndarray, after: np.ndarray, min_step: float) -> np.ndarray:
    """Whether each pair of moves (..., 2) turns sharper than 150°, both longer than min_step."""
    la, lb = np.linalg.norm(before, axis=-1), np.linalg.norm(after, axis=-1)
    cos = np.einsum("...d,...d->...", before, after) / np.maximum(la * lb, 1e-12)
    return (la > min_step) & (lb > min_step) & (cos < _REVERSAL_COS)


def joint_reversals(
    segments: np.ndarray, valid: np.ndarray, pathlets: np.ndarray, min_step: float = 1e-3
) -> np.ndarray:
    """Number of out-and-backs along one pathlet: (N,).

    A piece of a path followed by the same pathlet back the other way (a turn sharper
    than 150° where the two meet) is a reversal. Only these are counted: where different
    pathlets meet, or a path joins the roadmap, the pieces' end points need not be where
    the robot turns. These are the turns the max_product chain charges at dead ends
    (``inference/_chain.py``), so the backends price such a path alike.

    ``segments`` (N, D + 1, K, 2) are the pieces resampled to K points, the last one the
    whole path, ``valid`` (N, D + 1) says which exist and ``pathlets`` (N, D) are their
    pathlet ids (``PathSet``).

    Examples
    --------
    >>> out = np.array([[0.0, 0.0], [0.5, 0.0]])
    >>> back, on = out[::-1], np.array([[0.5, 0.0], [0.5, 1.0]])
    >>> segments = np.array([[out, back, out], [out, on, out]])   # last piece: the whole
    >>> joint_reversals(segments, np.ones((2, 3), dtype=bool), np.array([[7, 7], [7, 8]])).tolist()
    [1, 0]
    """
    segments = np.asarray(segments, dtype=float)
    pieces, exists = segments[:, :-1], np.asarray(valid, dtype=bool)[:, :-1]
    pathlets = np.asarray(pathlets)
    if pieces.shape[1] < 2:
        return np.zeros(len(segments), dtype=int)
    ending = pieces[:, :-1, -1] - pieces[:, :-1, -2]
    starting = pieces[:, 1:, 1] - pieces[:, 1:, 0]
    same = (pathlets[:, :-1] == pathlets[:, 1:]) & (pathlets[:, :-1] >= 0)
    turn = same & exists[:, :-1] & exists[:, 1:] & _sharp(ending, starting, min_step)
    return np.count_nonzero(turn, axis=1)


def _from_current(states: np.ndarray, history_steps: int, dt: float, speed: float) -> np.ndarray:
    # The last history step that moved counts, so a reversal of the current motion costs too.
    start = history_steps - 1
    if start >= 1:
        prev = states[:, start - 1 : start]
        moved = np.linalg.norm(states[0, start] - states[0, start - 1]) > 0.1 * speed * dt
        if moved:
            return np.concatenate([prev, states[:, start:]], axis=1)
    return states[:, start:]


def _overspeed(states: np.ndarray, history_steps: int, limit: float) -> np.ndarray:
    _, length = _steps(states[:, history_steps - 1 :])
    excess = np.maximum(length - limit, 0.0) / limit
    return -(5.0 * excess**2).sum(axis=1)


def robot_path_log_prior(
    states: np.ndarray,
    *,
    history_steps: int,
    dt: float,
    speed: float,
    is_free: Callable[[np.ndarray], np.ndarray] | None = None,
    spacing: float = 0.1,
    pieces: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None,
) -> np.ndarray:
    """log p(robot path): reversals, over-speed, and ``-inf`` through occupied space.

    ``pieces`` (``(segments, segment_valid, pathlets)`` of a ``PathSet``) lets an
    out-and-back along one pathlet count when the states step over it
    (:func:`joint_reversals`); a turn the states see as well counts once (the larger of
    the two counts).

    Examples
    --------
    >>> straight = np.array([[[0.0, 0], [1, 0], [2, 0], [3, 0]]])
    >>> u_turn = np.array([[[0.0, 0], [1, 0], [2, 0], [1, 0]]])
    >>> robot_path_log_prior(np.concatenate([straight, u_turn]), history_steps=2, dt=1.0,
    ...                      speed=1.2).tolist()
    [0.0, -3.0]
    """
    states = np.asarray(states, dtype=float)
    future = _from_current(states, history_steps, dt, speed)
    reversals = reversal_count(future)
    if pieces is not None:
        reversals = np.maximum(reversals, joint_reversals(*pieces))
    score = 0.0 - REVERSAL_COST * reversals + _overspeed(states, history_steps, 1.05 * speed * dt)
    if is_free is not None:
        score = score + occupancy_log_prior(states[:, history_steps - 1 :], is_free, spacing)
    return score


def person_path_log_prior(
    states: np.ndarray,
    *,
    history_steps: int,
    dt: float,
    speed: float,
    is_free: Callable[[np.ndarray], np.ndarray] | None = None,
    spacing: float = 0.1,
    velocity_sigma: float = 0.4,
) -> np.ndarray:
    """log p(person path): a person's speed, their observed velocity, no walls, few reversals.

    The velocity over the first planned seconds is compared with the velocity over the
    last observed seconds: ``-|v_plan - v_seen|^2 / (2 sigma^2)`` with sigma 0.4 m/s, or
    the same on the walking speeds when they differ more (a walk out and back nets a small
    velocity, but it is no way to go on standing still).

    Examples
    --------
    >>> walking = np.array([[0.0, 0], [0.8, 0], [1.6, 0]])
    >>> keep = np.concatenate([walking, [[2.4, 0], [3.2, 0]]])[None]
    >>> stop = np.concatenate([walking, [[1.6, 0], [1.6, 0]]])[None]
    >>> scores = person_path_log_prior(np.concatenate([keep, stop]), history_steps=3, dt=1.0,
    ...                                speed=0.8)
    >>> scores.round(2).tolist()
    [0.0, -2.0]
    """
    states = np.asarray(states, dtype=float)
    now = history_steps - 1
    window = max(1, min(now, round(2.0 / dt)))
    seen = (states[:, now] - states[:, now - window]) / (window * dt) if now >= 1 else 0.0
    ahead = min(window, states.shape[1] - 1 - now)
    if ahead >= 1:
        plan = (states[:, now + ahead] - states[:, now]) / (ahead * dt)
        change = np.sum((plan - seen) ** 2, axis=-1)
        # The speed too: a walk out to the roadmap and back nets little displacement.
        walked = np.linalg.norm(np.diff(states[:, now : now + ahead + 1], axis=1), axis=-1)
        seen_speed = np.linalg.norm(seen, axis=-1) if now >= 1 else 0.0
        change = np.maximum(change, (walked.sum(axis=1) / (ahead * dt) - seen_speed) ** 2)
    else:
        change = np.zeros(len(states))
    score = 0.0 - change / (2 * velocity_sigma**2)
    score = score - REVERSAL_COST * reversal_count(_from_current(states, history_steps, dt, speed))
    score = score + _overspeed(states, history_steps, 1.5 * speed * dt)
    if is_free is not None:
        score = score + occupancy_log_prior(states[:, now:], is_free, spacing)
    return score


def occupancy_by_step(states: np.ndarray, is_free, spacing: float) -> np.ndarray:
    """``occupancy_log_prior(states, is_free, spacing)``, testing each distinct step once.

    A path is free when every step between consecutive states is; candidates share most
    steps (the history, common prefixes). ``densify`` cuts every step of a batch into as
    many pieces as its longest step needs, and the distinct steps have the same longest
    step, so each step is tested at exactly the same points as in the whole batch.

    Examples
    --------
    >>> wall = lambda xy: np.asarray(xy)[..., 0] < 1.0  # free left of x = 1
    >>> states = np.array([[[0.0, 0.0], [0.5, 0.0]], [[0.0, 0.0], [2.0, 0.0]]])
    >>> occupancy_by_step(states, wall, 0.1).tolist()
    [0.0, -inf]
    """
    if states.shape[1] < 2:
        return occupancy_log_prior(states, is_free, spacing)
    steps = np.stack([states[:, :-1], states[:, 1:]], axis=2)  # (N, S, 2, 2)
    distinct, where = distinct_pieces(steps, np.ones(steps.shape[:2], dtype=bool))
    step_free = occupancy_log_prior(distinct, is_free, spacing) == 0.0
    return np.where(step_free[where].all(axis=1), 0.0, -np.inf)

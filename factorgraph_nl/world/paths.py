"""Candidate state sequences as arrays: :class:`PathSet` and batched polyline resampling.

A path set holds N timed state sequences ``states`` (N, T, 2): the history H first (the
same for every candidate; its last state is the current one), then the future sampled
every ``dt`` seconds. For the spatial relations it also holds each path's pieces — the
pathlets it travels — resampled to K points by arc length, plus the whole sequence as
one more piece ("whole"). Factor families only ever see these arrays, never candidate
indices, so a backend can score any path set it generates.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from factorgraph_nl.errors import GraphError

__all__ = ["PathSet", "arc_lengths", "distinct_pieces", "resample_polylines"]


def arc_lengths(polylines: np.ndarray) -> np.ndarray:
    """Cumulative arc length along each polyline (..., P, 2) -> (..., P), starting at 0:
    a batch (N, P, 2) or one polyline (P, 2).

    Examples
    --------
    >>> arc_lengths(np.array([[[0.0, 0], [3, 4], [3, 5]]])).tolist()
    [[0.0, 5.0, 6.0]]
    >>> arc_lengths(np.array([[0.0, 0], [3, 4], [3, 5]])).tolist()
    [0.0, 5.0, 6.0]
    """
    polylines = np.asarray(polylines, dtype=float)
    step = np.linalg.norm(np.diff(polylines, axis=-2), axis=-1)
    return np.concatenate([np.zeros((*step.shape[:-1], 1)), np.cumsum(step, axis=-1)], axis=-1)


def resample_polylines(polylines: np.ndarray, cum: np.ndarray, query: np.ndarray) -> np.ndarray:
    """Points at arc lengths ``query`` (N, Q) along padded polylines (N, P, 2) -> (N, Q, 2).

    ``cum`` (N, P) is the non-decreasing arc length at each vertex (pad a short polyline
    by repeating its last vertex). Queries beyond the end give the last vertex.

    Examples
    --------
    >>> line = np.array([[[0.0, 0], [2, 0], [2, 0]]])
    >>> resample_polylines(line, arc_lengths(line), np.array([[0.5, 1.0, 9.0]]))[0].tolist()
    [[0.5, 0.0], [1.0, 0.0], [2.0, 0.0]]
    """
    polylines = np.asarray(polylines, dtype=float)
    n, p = cum.shape
    if p == 1:
        return np.broadcast_to(polylines[:, :1], (n, query.shape[1], 2)).copy()
    # One searchsorted for all rows: shift row i by i * span. The interpolation itself uses
    # the unshifted values, so a path's points never depend on the other rows.
    span = float(np.nanmax(cum, initial=0.0)) + 1.0
    offset = (np.arange(n) * span)[:, None]
    q = np.clip(query, 0.0, cum[:, -1:])
    index = np.searchsorted((cum + offset).ravel(), (q + offset).ravel(), side="right")
    index = index.reshape(q.shape) - 1
    rows = np.arange(n)[:, None] * p
    index = np.clip(index, rows, rows + p - 2)
    flat = cum.ravel()
    c0, c1 = flat[index], flat[index + 1]
    t = np.clip(np.where(c1 > c0, (q - c0) / np.where(c1 > c0, c1 - c0, 1.0), 0.0), 0.0, 1.0)
    points = polylines.reshape(-1, 2)
    # (1 - t) a + t b is exactly a at t = 0 and exactly b at t = 1, so the same arc length
    # always gives the same point (ties between pieces ending together stay exact ties).
    t = t[..., None]
    return (1.0 - t) * points[index] + t * points[index + 1]


def _pad(polylines: list[np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    longest = max(len(p) for p in polylines)
    padded = np.empty((len(polylines), longest, 2))
    for i, poly in enumerate(polylines):
        padded[i, : len(poly)] = poly
        padded[i, len(poly) :] = poly[-1]
    return padded, arc_lengths(padded)


@dataclass(frozen=True, eq=False)
class PathSet:
    """N candidate state sequences of one mover (the robot or a person).

    Parameters
    ----------
    labels : tuple of str
        One unique label per candidate ("stay", "+12,-40": pathlet ids with direction).
    states : array (N, T, 2)
        History (``history_steps`` states, the last the current one) then the future.
    pathlets : int array (N, D)
        Pathlet ids travelled, in order, padded with -1.
    segments : array (N, D + 1, K, 2)
        Piece d of each path resampled to K points; the last piece is the whole sequence.
    segment_valid : bool array (N, D + 1)
        Whether piece d exists (is reached within the horizon).
    history_steps : int
    dt : float
        Seconds between consecutive states.

    Examples
    --------
    >>> history = np.array([[0.0, 0.0]])
    >>> future = np.array([[[1.0, 0.0], [2.0, 0.0]], [[0.0, 0.0], [0.0, 0.0]]])
    >>> ps = PathSet.from_states(history, future, dt=1.0)
    >>> len(ps), ps.states.shape, ps.future.shape, ps.labels
    (2, (2, 3, 2), (2, 2, 2), ('path 0', 'path 1'))
    """

    labels: tuple[str, ...]
    states: np.ndarray
    pathlets: np.ndarray
    segments: np.ndarray
    segment_valid: np.ndarray
    history_steps: int
    dt: float
    #: Per candidate, whether its states are timed otherwise than driving its pieces at
    #: top speed (a trail behind a person, a wait before going on): a search that grows
    #: pathlets never reproduces such a candidate, so it scores them as they are.
    retimed: np.ndarray | None = None

    def __post_init__(self) -> None:
        n = len(self.labels)
        retimed = np.zeros(n, dtype=bool) if self.retimed is None else self.retimed
        retimed = np.asarray(retimed, dtype=bool).reshape(-1)
        if retimed.shape != (n,):
            raise GraphError("retimed must hold one flag per candidate", value=retimed.shape)
        object.__setattr__(self, "retimed", retimed)
        if len(set(self.labels)) != n:
            raise GraphError("candidate labels must be unique", value=list(self.labels)[:5])
        if self.states.ndim != 3 or self.states.shape[0] != n or self.states.shape[2] != 2:
            raise GraphError("states must be (N, T, 2)", value=self.states.shape)
        if not 1 <= self.history_steps <= self.states.shape[1]:
            raise GraphError("history_steps out of range", value=self.history_steps)
        if self.segments.shape[:2] != self.segment_valid.shape:
            raise GraphError("segments and segment_valid disagree", value=self.segments.shape)
        for array in (self.states, self.pathlets, self.segments, self.segment_valid, retimed):
            array.setflags(write=False)

    def __len__(self) -> int:
        return len(self.labels)

    @property
    def future(self) -> np.ndarray:
        """The planned states after the current one: (N, F, 2).

        Examples
        --------
        >>> PathSet.from_states(np.zeros((3, 2)), np.ones((1, 4, 2)), dt=1.0).future.shape
        (1, 4, 2)
        """
        return self.states[:, self.history_steps :]

    @property
    def depth(self) -> int:
        """D, the number of pathlet slots (the segment axis has D + 1 entries).

        Examples
        --------
        >>> PathSet.from_states(np.zeros((1, 2)), np.ones((1, 4, 2)), dt=1.0, depth=3).depth
        3
        """
        return self.pathlets.shape[1]

    def with_depth(self, depth: int) -> PathSet:
        """The same candidates with ``depth`` pathlet slots (so sets of two depths concat).

        Slots are added (or dropped) before the last piece, the whole sequence; added
        slots are padding (pathlet -1, not valid). Only padding can be dropped.

        Examples
        --------
        >>> ps = PathSet.from_states(np.zeros((1, 2)), np.ones((2, 3, 2)), dt=1.0, depth=1)
        >>> deeper = ps.with_depth(3)
        >>> deeper.depth, deeper.segment_valid.tolist()
        (3, [[False, False, False, True], [False, False, False, True]])
        >>> deeper.with_depth(1).segment_valid.tolist()
        [[False, True], [False, True]]
        """
        have = self.depth
        if depth == have:
            return self
        if depth < have and self.segment_valid[:, depth:have].any():
            raise GraphError(
                "cannot drop pathlet slots that are in use",
                value=depth,
                fix=f"use a depth of at least {have} or fewer pathlets",
            )
        n, _, points, _ = self.segments.shape
        keep = min(depth, have)
        pathlets = np.full((n, depth), -1, dtype=self.pathlets.dtype)
        pathlets[:, :keep] = self.pathlets[:, :keep]
        segments = np.zeros((n, depth + 1, points, 2))
        segments[:, :keep] = self.segments[:, :keep]
        segments[:, depth] = self.segments[:, have]
        valid = np.zeros((n, depth + 1), dtype=bool)
        valid[:, :keep] = self.segment_valid[:, :keep]
        valid[:, depth] = self.segment_valid[:, have]
        return PathSet(
            self.labels,
            self.states,
            pathlets,
            segments,
            valid,
            self.history_steps,
            self.dt,
            self.retimed,
        )

    def select(self, index: np.ndarray | list[int]) -> PathSet:
        """The candidates at ``index``, in that order.

        Examples
        --------
        >>> ps = PathSet.from_states(np.zeros((1, 2)), np.ones((3, 2, 2)), dt=1.0)
        >>> ps.select([2, 0]).labels
        ('path 2', 'path 0')
        """
        index = np.asarray(index, dtype=int)
        return PathSet(
            tuple(self.labels[i] for i in index),
            self.states[index],
            self.pathlets[index],
            self.segments[index],
            self.segment_valid[index],
            self.history_steps,
            self.dt,
            self.retimed[index],
        )

    def concat(self, other: PathSet, labels: tuple[str, ...] | None = None) -> PathSet:
        """These candidates followed by ``other``'s (the same mover, history and ``dt``).

        ``labels`` renames ``other``'s candidates (labels must stay unique).

        Examples
        --------
        >>> a = PathSet.from_states(np.zeros((1, 2)), np.ones((2, 3, 2)), dt=1.0)
        >>> a.concat(a.select([0]), labels=("again",)).labels
        ('path 0', 'path 1', 'again')
        """
        return PathSet(
            (*self.labels, *(other.labels if labels is None else labels)),
            np.concatenate([self.states, other.states]),
            np.concatenate([self.pathlets, other.pathlets]),
            np.concatenate([self.segments, other.segments]),
            np.concatenate([self.segment_valid, other.segment_valid]),
            self.history_steps,
            self.dt,
            np.concatenate([self.retimed, other.retimed]),
        )

    @classmethod
    def from_states(
        cls,
        history: np.ndarray,
        future: np.ndarray,
        *,
        dt: float,
        labels: tuple[str, ...] | list[str] | None = None,
        depth: int = 0,
        segment_points: int = 16,
    ) -> PathSet:
        """Wrap explicit future states (N, F, 2) after a shared history (H, 2).

        Only the "whole" piece is valid (the pathlet slots are empty), which is what a
        backend that makes its own paths, or a test that walks through a wall, needs.

        Examples
        --------
        >>> ps = PathSet.from_states(np.zeros((2, 2)), np.ones((1, 3, 2)), dt=0.5, depth=2)
        >>> ps.segment_valid.tolist(), ps.segments.shape
        ([[False, False, True]], (1, 3, 16, 2))
        """
        history = np.asarray(history, dtype=float).reshape(-1, 2)
        future = np.asarray(future, dtype=float)
        if future.ndim != 3 or future.shape[2] != 2:
            raise GraphError("future states must be (N, F, 2)", value=future.shape)
        n = len(future)
        states = np.concatenate([np.broadcast_to(history, (n, *history.shape)), future], axis=1)
        labels = tuple(labels) if labels is not None else tuple(f"path {i}" for i in range(n))
        segments = np.zeros((n, depth + 1, segment_points, 2))
        segments[:, depth] = whole_pieces(states, segment_points)
        valid = np.zeros((n, depth + 1), dtype=bool)
        valid[:, depth] = True
        return cls(labels, states, np.full((n, depth), -1), segments, valid, len(history), dt)


def whole_pieces(states: np.ndarray, points: int) -> np.ndarray:
    """Each whole state sequence (N, T, 2) resampled to ``points`` by arc length.

    Examples
    --------
    >>> whole_pieces(np.array([[[0.0, 0], [0, 0], [4, 0]]]), 3)[0].tolist()
    [[0.0, 0.0], [2.0, 0.0], [4.0, 0.0]]
    """
    cum = arc_lengths(states)
    query = cum[:, -1:] * np.linspace(0.0, 1.0, points)[None, :]
    return resample_polylines(states, cum, query)


def build_path_set(
    labels: list[str],
    polylines: list[np.ndarray],
    piece_ends: list[list[float]],
    pieces: list[list[int]],
    *,
    history: np.ndarray,
    dt: float,
    speed: float,
    future_steps: int,
    depth: int,
    segment_points: int,
) -> PathSet:
    """Time and cut polylines (each starting at the current position) into a PathSet.

    ``piece_ends[n]`` are the arc lengths where path n's pieces end; ``pieces[n]`` their
    pathlet ids. The mover travels at ``speed`` and waits at the end of its polyline.

    Examples
    --------
    >>> ps = build_path_set(["a"], [np.array([[0.0, 0], [4, 0]])], [[4.0]], [[7]],
    ...                     history=np.zeros((1, 2)), dt=1.0, speed=1.0, future_steps=5,
    ...                     depth=2, segment_points=3)
    >>> ps.states[0, :, 0].tolist(), ps.pathlets.tolist(), ps.segment_valid.tolist()
    ([0.0, 1.0, 2.0, 3.0, 4.0, 4.0], [[7, -1]], [[True, False, True]])
    >>> ps.segments[0, 0, :, 0].tolist()
    [0.0, 2.0, 4.0]
    """
    n = len(polylines)
    padded, cum = _pad(polylines)
    step = speed * dt
    reach = step * future_steps
    times = np.arange(1, future_steps + 1) * step  # the last is exactly `reach`
    future = resample_polylines(padded, cum, np.broadcast_to(times, (n, future_steps)))
    history = np.asarray(history, dtype=float).reshape(-1, 2)
    states = np.concatenate([np.broadcast_to(history, (n, *history.shape)), future], axis=1)
    starts = np.full((n, depth), np.inf)
    ends = np.full((n, depth), np.inf)
    ids = np.full((n, depth), -1)
    for i, (these_ends, these_ids) in enumerate(zip(piece_ends, pieces, strict=True)):
        k = min(len(these_ends), depth)
        ends[i, :k] = these_ends[:k]
        starts[i, :k] = [0.0, *these_ends[: k - 1]]
        ids[i, :k] = these_ids[:k]
    valid = np.zeros((n, depth + 1), dtype=bool)
    valid[:, :depth] = starts < reach - 1e-9
    valid[:, depth] = True
    lo = np.where(valid[:, :depth], starts, 0.0)
    hi = np.where(valid[:, :depth], np.minimum(ends, reach), 0.0)
    fraction = np.linspace(0.0, 1.0, segment_points)
    query = lo[..., None] * (1.0 - fraction) + hi[..., None] * fraction  # ends exactly at hi
    segments = np.empty((n, depth + 1, segment_points, 2))
    segments[:, :depth] = resample_polylines(
        padded, cum, query.reshape(n, depth * segment_points)
    ).reshape(n, depth, segment_points, 2)
    segments[:, depth] = whole_pieces(states, segment_points)
    return PathSet(tuple(labels), states, ids, segments, valid, len(history), dt)


def with_future(paths: PathSet, future: np.ndarray) -> PathSet:
    """``paths`` with other future states (N, F, 2): the pieces stay, "whole" is retimed.

    For candidates whose pieces come from the route they drive but whose states are timed
    otherwise (a trail behind a person, a wait before going on).

    Examples
    --------
    >>> ps = build_path_set(["a"], [np.array([[0.0, 0], [4, 0]])], [[4.0]], [[7]],
    ...                     history=np.zeros((1, 2)), dt=1.0, speed=1.0, future_steps=2,
    ...                     depth=1, segment_points=3)
    >>> waited = with_future(ps, np.array([[[0.0, 0.0], [1.0, 0.0]]]))
    >>> waited.states[0, :, 0].tolist(), waited.segments[0, -1, :, 0].tolist()
    ([0.0, 0.0, 1.0], [0.0, 0.5, 1.0])
    >>> ps.retimed.tolist(), waited.retimed.tolist()
    ([False], [True])
    """
    states = np.concatenate([paths.states[:, : paths.history_steps], future], axis=1)
    segments = paths.segments.copy()
    segments[:, -1] = whole_pieces(states, segments.shape[2])
    return PathSet(
        paths.labels,
        states,
        paths.pathlets,
        segments,
        paths.segment_valid,
        paths.history_steps,
        paths.dt,
        np.ones(len(paths), dtype=bool),
    )


def distinct_pieces(pieces: np.ndarray, valid: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The distinct valid pieces (U, K, 2) and, per (path, slot), its row (-1: invalid).

    Candidates share prefixes, so most pieces repeat (the paper's Alg. 1 caches per
    pathlet for the same reason). Rows are matched by their exact bits: an order-free
    wrapping hash, checked row by row (a collision only costs the deduplication).

    Examples
    --------
    >>> pieces = np.zeros((2, 2, 3, 2))
    >>> pieces[1, 1] += 1.0  # path 1's second piece differs
    >>> distinct, where = distinct_pieces(pieces, np.ones((2, 2), dtype=bool))
    >>> len(distinct), where.tolist()
    (2, [[0, 0], [0, 1]])
    """
    n, s, k, _ = pieces.shape
    rows = np.flatnonzero(valid.ravel())
    chosen = np.ascontiguousarray(pieces.reshape(n * s, k, 2)[rows])
    where = np.full(n * s, -1, dtype=np.int64)
    if not len(rows):
        return chosen, where.reshape(n, s)
    bits = chosen.reshape(len(rows), 2 * k).view(np.uint64)
    weights = (np.arange(1, 2 * k + 1, dtype=np.uint64) * np.uint64(0x9E3779B97F4A7C15)) | 1
    mixed = bits * weights  # wrapping: a multiply-xorshift mix per coordinate
    mixed ^= mixed >> np.uint64(31)
    mixed *= np.uint64(0xBF58476D1CE4E5B9)
    digest = mixed.sum(axis=1, dtype=np.uint64)
    _, first, inverse = np.unique(digest, return_index=True, return_inverse=True)
    inverse = inverse.reshape(-1)
    if not np.array_equal(bits[first[inverse]], bits):  # a collision: compare whole rows
        whole_rows = bits.view(np.dtype((np.void, bits.shape[1] * 8)))[:, 0]
        _, first, inverse = np.unique(whole_rows, return_index=True, return_inverse=True)
        inverse = inverse.reshape(-1)
    where[rows] = inverse
    return chosen[first], where.reshape(n, s)

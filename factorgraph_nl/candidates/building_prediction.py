"""Where a walker is going, from the building: the places they may be heading for.

People in a building walk between its places, along the shortest way the floor allows. So
at every fork (a junction of the roadmap, a door, the mouth of a room) the branch a
walker takes is the one that leads to where they are going, and the places beyond each
branch say how likely it is. This predictor makes that explicit:

1. **Where each place can be reached from.** For every place of the world, the walking
   distance to it from every point of the floor (a geodesic cost-to-go field over the
   reachable free space, on a grid of :data:`CELL` m; skimage's ``MCP_Geometric``), and,
   per grid cell, the next cell on the shortest way there. Built once per world.
2. **Where the track says they are going.** A walker who has walked ``w`` metres and got
   ``g`` metres nearer place P is, if heading for P, walking efficiently exactly when
   ``g = w``. Each place is weighted by ``exp(RATIONALITY * (g - w))`` (the usual model of
   a near-rational walker: every metre wasted on the way to P makes P ``e^RATIONALITY``
   times less likely), normalised over the places. A place the walker is already at
   (within :data:`ARRIVED` m) is not where they are going.
3. **Where each branch leads.** For each likely place, the walker's future is the
   shortest way there from where they are now, at the speed of their track; futures that
   end within :data:`SAME_BRANCH` m of one another are one branch, weighted by the sum of
   the places beyond it. :meth:`BuildingPredictor.most_likely` is the heaviest branch.

Only the track's last :data:`TRACK_SECONDS` count (where they head now). A walker whose
track shows no walking (slower than :data:`STILL_SPEED`) stays put; one on a floor no place
is reached from walks straight on.

This is a model of people, not of the robot's examiner: it uses no threshold of the judge.
"""

from __future__ import annotations

import weakref
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

__all__ = [
    "ARRIVED",
    "CELL",
    "PULL_REACH",
    "RATIONALITY",
    "SAME_BRANCH",
    "STILL_SPEED",
    "STRIDE",
    "TRACK_SECONDS",
    "BuildingPredictor",
    "Prediction",
]

#: m: the grid of the walking-distance fields (coarser than the map: people are not pixels).
CELL = 0.25
#: 1/m: how strongly a metre walked away from a place counts against it being the goal.
RATIONALITY = 4.0
#: m: a walker this near a place (by walking distance) has arrived there.
ARRIVED = 1.0
#: m: futures ending this close together are one branch.
SAME_BRANCH = 1.0
#: m/s: a track slower than this (over its whole length) is someone standing.
STILL_SPEED = 0.2
#: m: how far along a walker's way its corners are cut (beyond, the grid's way is used).
PULL_REACH = 10.0
#: s: how much of a track the prediction reads (the latest part: where they head now).
TRACK_SECONDS = 2.0
#: Cells a step along a walk's far part (beyond :data:`PULL_REACH`).
STRIDE = 4
#: Branches kept per walker, the heaviest first.
MAX_BRANCHES = 4

_CACHE: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()
# The 16-neighbourhood (king and knight moves): (row, col) offsets. Shortest ways over it
# are within 3% of the straight distance in the open, in every direction.
_KING = [(-1, -1), (-1, 0), (-1, 1), (0, -1), (0, 1), (1, -1), (1, 0), (1, 1)]
_KNIGHT = [(-2, -1), (-2, 1), (-1, -2), (-1, 2), (1, -2), (1, 2), (2, -1), (2, 1)]
_OFFSETS = np.array([*_KING, *_KNIGHT])


@dataclass(frozen=True)
class Prediction:
    """A walker's possible futures (K, steps + 1, 2), from now, and their weights (K,).

    Examples
    --------
    >>> p = Prediction(np.zeros((2, 3, 2)), np.array([0.25, 0.75]), ("a", "b"))
    >>> p.best.shape, p.labels[int(np.argmax(p.weights))]
    ((3, 2), 'b')
    """

    futures: np.ndarray
    weights: np.ndarray
    labels: tuple[str, ...]

    @property
    def best(self) -> np.ndarray:
        """The heaviest future (steps + 1, 2).

        Examples
        --------
        >>> futures = np.array([[[0.0, 0.0], [1.0, 0.0]], [[0.0, 0.0], [0.0, 1.0]]])
        >>> Prediction(futures, np.array([0.3, 0.7]), ("a", "b")).best.tolist()
        [[0.0, 0.0], [0.0, 1.0]]
        """
        return self.futures[int(np.argmax(self.weights))]


class BuildingPredictor:
    """Predicts walkers by the places they may be heading for (see the module's text).

    Parameters
    ----------
    world : World
        Its places are the goals; its roadmap's reachable space is the floor.
    cell : float
        Grid size (m) of the walking-distance fields.

    Examples
    --------
    >>> from factorgraph_nl.world import load_world
    >>> predictor = BuildingPredictor.for_world(load_world("aws-small-house"))
    >>> track = np.array([[-2.0, 0.0], [-1.2, 0.0], [-0.4, 0.0]])
    >>> future = predictor.most_likely(track, dt=1.0, steps=3)
    >>> future.shape, bool(np.allclose(future[0], track[-1]))
    ((4, 2), True)
    >>> bool(np.linalg.norm(future[-1] - future[0]) > 1.0)   # walks on, does not stop
    True
    """

    def __init__(self, world: Any, cell: float = CELL) -> None:
        grid = world.map
        self.names = tuple(place.name for place in world.places.places)
        fine = np.asarray(world.roadmap.reachable, dtype=bool)
        k = self.factor = max(1, round(cell / grid.resolution))
        # the grid covers the reachable floor only (its bounding box), k map cells a side
        used_rows, used_cols = np.flatnonzero(fine.any(axis=1)), np.flatnonzero(fine.any(axis=0))
        if not len(used_rows):
            used_rows = used_cols = np.array([0])
        self._corner = np.array([used_rows[0], used_cols[0]])
        fine = fine[used_rows[0] : used_rows[-1] + 1, used_cols[0] : used_cols[-1] + 1]
        rows, cols = -(-fine.shape[0] // k), -(-fine.shape[1] // k)
        padded = np.zeros((rows * k, cols * k), dtype=bool)
        padded[: fine.shape[0], : fine.shape[1]] = fine
        self.free = padded.reshape(rows, k, cols, k).any(axis=(1, 3))
        self.cell = k * grid.resolution
        self._origin = grid.cell_to_world(np.array([0, 0])).astype(float)
        self._step = grid.cell_to_world(np.array([1, 1])).astype(float) - self._origin
        self._to_cell = grid.world_to_cell
        probe = self._origin + np.array([[0.3, 0.7], [17.2, -5.1], [-3.3, 9.9]])
        self._affine = True
        exact = np.asarray(grid.world_to_cell(probe))
        quick = np.floor((probe - self._origin) / self._step + 0.5)[:, ::-1]
        self._affine = bool((exact == quick).all())  # a map without rotation
        goals = [world.roadmap.free_point_in(place) for place in world.places.places]
        self.goals = np.array(goals, dtype=float).reshape(-1, 2)
        sources = self._cells(self.goals)
        fields = np.zeros((0, rows, cols))
        if len(sources):
            flat = sources[:, 0] * cols + sources[:, 1]
            fields = _walking_distances(self.free, flat) * self.cell
        nexts = [_downhill(field) for field in fields]
        shape = (len(self.goals), rows, cols)
        self.distance = np.array(fields).reshape(shape)  # (G, rows, cols) metres to each goal
        self.next = np.array(nexts).reshape(shape)  # (G, rows, cols) flat index of next cell
        # STRIDE cells on at once, for the far part of a walk
        flat_next = self.next.reshape(len(self.goals), -1)
        stride = flat_next
        for _ in range(STRIDE - 1):
            stride = np.take_along_axis(flat_next, stride, axis=1)
        self.stride = stride.reshape(shape)

    @classmethod
    def for_world(cls, world: Any) -> BuildingPredictor:
        """One predictor per world, built on first use and kept while the world lives.

        Examples
        --------
        >>> from factorgraph_nl.world import load_world
        >>> world = load_world("aws-small-house")
        >>> BuildingPredictor.for_world(world) is BuildingPredictor.for_world(world)
        True
        """
        found = _CACHE.get(world)
        if found is None:
            found = _CACHE[world] = cls(world)
        return found

    # ------------------------------------------------------------------ geometry
    def _cells(self, xy: np.ndarray) -> np.ndarray:
        """Coarse (row, col) of points (N, 2), clipped to the grid."""
        xy = np.asarray(xy, dtype=float).reshape(-1, 2)
        if self._affine:
            fine = np.floor((xy - self._origin) / self._step + 0.5)[:, ::-1].astype(np.int64)
        else:
            fine = np.asarray(self._to_cell(xy))
        cells = (fine - self._corner) // self.factor
        return np.clip(cells, 0, np.array(self.free.shape) - 1)

    def _centres(self, flat: np.ndarray) -> np.ndarray:
        """World (x, y) of the centres of coarse cells given by flat index."""
        rows, cols = np.divmod(np.asarray(flat), self.free.shape[1])
        fine = np.stack([rows, cols], axis=-1) * self.factor + (self.factor - 1) / 2.0
        fine = fine + self._corner
        # cell_to_world is affine: origin + (col, row) steps
        return self._origin + fine[..., ::-1] * self._step

    def distances(self, xy: np.ndarray) -> np.ndarray:
        """Walking distance (m) from each point (N, 2) to each place (N, G); inf unreachable.

        Examples
        --------
        >>> from factorgraph_nl.world import load_world
        >>> predictor = BuildingPredictor.for_world(load_world("aws-small-house"))
        >>> d = predictor.distances(predictor.goals[:1])
        >>> d.shape == (1, len(predictor.goals)), bool(d[0, 0] < 0.5)
        (True, True)
        """
        cells = self._cells(xy)
        return self.distance[:, cells[:, 0], cells[:, 1]].T

    # ---------------------------------------------------------------- prediction
    def goal_weights(self, track: np.ndarray) -> np.ndarray:
        """How likely each place is the walker's goal (G,), from the track so far (H, 2).

        Examples
        --------
        >>> from factorgraph_nl.world import load_world
        >>> predictor = BuildingPredictor.for_world(load_world("aws-small-house"))
        >>> w = predictor.goal_weights(np.array([[-2.0, 0.0], [-1.2, 0.0], [-0.4, 0.0]]))
        >>> bool(abs(w.sum() - 1.0) < 1e-9), w.shape == (len(predictor.goals),)
        (True, True)
        """
        track = np.asarray(track, dtype=float).reshape(-1, 2)
        return self._goal_weights(track[:1], track[-1:])[0]

    def _goal_weights(self, firsts: np.ndarray, lasts: np.ndarray) -> np.ndarray:
        """(P, G) goal weights of P tracks from their first and last points (P, 2) each."""
        if not len(self.goals):
            return np.zeros((len(firsts), 0))
        start, end = self.distances(firsts), self.distances(lasts)  # (P, G)
        # how far they walked: the straight distance (a noisy track's own length overstates
        # it); a goal cannot be more than that nearer
        walked = np.linalg.norm(lasts - firsts, axis=1)[:, None]
        with np.errstate(invalid="ignore"):
            gain = start - end
        logw = RATIONALITY * (np.minimum(gain, walked) - walked)
        # not where they are going: a place they cannot reach, or one they stand in and
        # are not walking towards
        leaving = (end <= ARRIVED) & (gain <= 0.0)
        logw = np.where(np.isfinite(end) & np.isfinite(gain) & ~leaving, logw, -np.inf)
        best = logw.max(axis=1, keepdims=True)
        with np.errstate(invalid="ignore"):
            weights = np.where(np.isfinite(best), np.exp(logw - best), 0.0)
        total = weights.sum(axis=1, keepdims=True)
        return weights / np.where(total > 0, total, 1.0)

    def predict(self, track: np.ndarray, *, dt: float, steps: int) -> Prediction:
        """The walker's branches over ``steps`` steps of ``dt`` s, from the track (H, 2).

        ``track`` is one row every ``dt`` seconds, ending now. Each future starts at the
        walker's current position.

        Examples
        --------
        >>> from factorgraph_nl.world import load_world
        >>> predictor = BuildingPredictor.for_world(load_world("aws-small-house"))
        >>> still = predictor.predict(np.array([[1.0, 0.5], [1.02, 0.5]]), dt=1.0, steps=2)
        >>> still.labels, still.futures.shape
        (('stay',), (1, 3, 2))
        """
        return self.predict_many([track], dt=dt, steps=steps)[0]

    def predict_many(self, tracks: Sequence[np.ndarray], *, dt: float, steps: int) -> list:
        """:meth:`predict` for many walkers at once (one :class:`Prediction` each, in order).

        Their ways are walked together, so a crowd costs little more than one walker.

        Examples
        --------
        >>> from factorgraph_nl.world import load_world
        >>> predictor = BuildingPredictor.for_world(load_world("aws-small-house"))
        >>> walking = np.array([[-2.0, 0.0], [-1.2, 0.0], [-0.4, 0.0]])
        >>> both = predictor.predict_many([walking, walking[-1:]], dt=1.0, steps=3)
        >>> [len(p.futures[0]) for p in both], both[1].labels
        ([4, 4], ('stay',))
        """
        out: list[Prediction | None] = [None] * len(tracks)
        moving = []  # (index, track, speed)
        for i, track in enumerate(tracks):
            track = np.asarray(track, dtype=float).reshape(-1, 2)
            track = track[-(max(1, round(TRACK_SECONDS / dt)) + 1) :]
            here, duration = track[-1], dt * max(1, len(track) - 1)
            speed = float(np.linalg.norm(track[-1] - track[0])) / duration
            if len(track) < 2 or speed < STILL_SPEED:
                out[i] = Prediction(
                    np.repeat(here[None, None], steps + 1, 1), np.ones(1), ("stay",)
                )
            else:
                moving.append((i, track, speed))
        firsts = np.array([track[0] for _, track, _ in moving]).reshape(-1, 2)
        lasts = np.array([track[-1] for _, track, _ in moving]).reshape(-1, 2)
        all_weights = self._goal_weights(firsts, lasts)
        walkers = []  # (index, track, speed, weights)
        for (i, track, speed), weights in zip(moving, all_weights, strict=True):
            if not weights.any():  # no place to head for (none, or none reachable): walk on
                velocity = (track[-1] - track[0]) / (dt * max(1, len(track) - 1))
                future = track[-1] + velocity * dt * np.arange(steps + 1)[:, None]
                out[i] = Prediction(future[None], np.ones(1), ("straight on",))
            else:
                walkers.append((i, track, speed, weights))
        if not walkers:
            return out
        # every walker's likely places, walked all together
        owner, goals = [], []
        for w, (_, _, _, weights) in enumerate(walkers):
            order = np.argsort(-weights, kind="stable")
            order = order[weights[order] >= weights[order[0]] * 1e-3]
            owner.extend([w] * len(order))
            goals.extend(order.tolist())
        owner, goals = np.array(owner), np.array(goals)
        starts = np.array([walkers[w][1][-1] for w in owner])
        speeds = np.array([walkers[w][2] for w in owner])
        reach = speeds * dt * steps
        points, near = self._chains(starts, goals, float(reach.max()))
        ends = _at_lengths(points, reach[:, None])[:, 0]
        # per walker: one branch per bundle of ways within SAME_BRANCH m of one another
        # at the horizon, weighted by every place beyond it; the heaviest kept
        chosen, masses, labels = [], [], []
        for w, (_, _, _, weights) in enumerate(walkers):
            mine = np.flatnonzero(owner == w)
            branch = -np.ones(len(mine), dtype=int)
            for j in range(len(mine)):
                if branch[j] < 0:
                    apart = np.linalg.norm(ends[mine] - ends[mine[j]], axis=1)
                    branch[(branch < 0) & (apart <= SAME_BRANCH)] = j
            heads = np.unique(branch)
            mass = np.array([weights[goals[mine[branch == h]]].sum() for h in heads])
            keep = np.argsort(-mass, kind="stable")[:MAX_BRANCHES]
            chosen.append(mine[heads[keep]])
            masses.append(mass[keep] / mass[keep].sum())
            labels.append(tuple(self.names[goals[mine[h]]] for h in heads[keep]))
        rows = np.concatenate(chosen)
        futures = self._walks(points[rows], near, speeds[rows] * dt, steps)
        first = 0
        for w, (i, _, _, _) in enumerate(walkers):
            count = len(chosen[w])
            out[i] = Prediction(futures[first : first + count], masses[w], labels[w])
            first += count
        return out

    def most_likely(self, track: np.ndarray, *, dt: float, steps: int) -> np.ndarray:
        """The heaviest branch's future (steps + 1, 2) (see :meth:`predict`).

        Examples
        --------
        >>> from factorgraph_nl.world import load_world
        >>> predictor = BuildingPredictor.for_world(load_world("aws-small-house"))
        >>> predictor.most_likely(np.array([[1.0, 0.5]]), dt=1.0, steps=2).tolist()
        [[1.0, 0.5], [1.0, 0.5], [1.0, 0.5]]
        """
        return self.predict(track, dt=dt, steps=steps).best

    def _chains(self, starts: np.ndarray, goals: np.ndarray, reach: float) -> tuple:
        """The shortest way from each start (K, 2) to its goal (K,), as far as ``reach``
        m and more: points (K, L, 2) (the field's chain of cells for the first
        :data:`PULL_REACH` m, every :data:`STRIDE` th cell beyond), and how many points
        the first part has.
        """
        near = int(np.ceil(PULL_REACH / self.cell)) + 1
        far = max(0, int(np.ceil((reach * 1.5 / self.cell - near) / STRIDE)) + 1)
        width = self.free.shape[1]
        cells = self._cells(starts)
        flat = cells[:, 0] * width + cells[:, 1]
        chain = [flat]
        for table, hops in ((self.next, near), (self.stride, far)):
            for _ in range(hops):
                row, col = np.divmod(flat, width)
                flat = table[goals, row, col]
                chain.append(flat)
        cells = np.stack(chain, axis=1)  # (K, near + far + 1)
        points = self._centres(cells)
        points[:, 0] = starts  # start exactly where each walker is
        row, col = np.divmod(cells, width)
        at_goal = self.distance[goals[:, None], row, col] <= 0.0  # the goal's own cell
        return np.where(at_goal[..., None], self.goals[goals][:, None], points), near

    def _walks(self, points: np.ndarray, near: int, step: np.ndarray, steps: int) -> np.ndarray:
        """(K, steps + 1, 2): walking ``step`` (K,) m a step along each way
        (:meth:`_chains`), its corner cut straight to the farthest point of its first part
        in sight (found by bisection)."""
        count = len(points)
        low = np.ones(count, dtype=int)  # in sight (the next cell always counts as such)
        high = np.full(count, near + 1)  # out of sight, or past the first part
        rows = np.arange(count)
        while (high - low > 1).any():
            mid = (low + high) // 2
            clear = self._clear_between(points[:, 0], points[rows, np.minimum(mid, near)])
            clear &= mid <= near
            open_ = high - low > 1
            low = np.where(open_ & clear, mid, low)
            high = np.where(open_ & ~clear, mid, high)
        # the way: from the walker straight to that point, then on along the chain
        index = np.arange(points.shape[1])
        skipped = (index[None] > 0) & (index[None] < low[:, None])
        path = np.where(skipped[..., None], points[:, :1], points)  # repeat the start
        return _at_lengths(path, step[:, None] * np.arange(steps + 1)[None])

    def _clear_between(self, origins: np.ndarray, targets: np.ndarray) -> np.ndarray:
        """Whether each straight segment (origin to target, K each) crosses only floor."""
        reach = float(np.abs(targets - origins).max(initial=0.0))
        samples = max(2, int(reach / self.cell) + 2)
        t = np.arange(samples) / (samples - 1)
        along = origins[:, None] + t[None, :, None] * (targets - origins)[:, None]
        cells = self._cells(along.reshape(-1, 2))
        return self.free[cells[:, 0], cells[:, 1]].reshape(len(targets), samples).all(axis=1)


def _at_lengths(paths: np.ndarray, lengths: np.ndarray) -> np.ndarray:
    """(K, M, 2): the points ``lengths`` (K, M) m along each polyline (K, L, 2), its end
    beyond it (repeated points are steps of length 0)."""
    step = np.hypot(*np.moveaxis(np.diff(paths, axis=1), -1, 0))  # (K, L - 1)
    along = np.concatenate([np.zeros((len(paths), 1)), np.cumsum(step, axis=1)], axis=1)
    lengths = np.minimum(lengths, along[:, -1:])
    # the segment each length falls in, and how far into it
    index = (along[:, None, :] <= lengths[:, :, None]).sum(axis=-1) - 1
    index = np.clip(index, 0, paths.shape[1] - 2)
    rows = np.arange(len(paths))[:, None]
    start, span = along[rows, index], step[rows, index]
    fraction = np.where(span > 0, (lengths - start) / np.where(span > 0, span, 1.0), 0.0)
    a, b = paths[rows, index], paths[rows, index + 1]
    return a + np.clip(fraction, 0.0, 1.0)[..., None] * (b - a)


def _downhill(field: np.ndarray) -> np.ndarray:
    """Per cell, the flat index of its lowest neighbour (itself at a minimum or a wall)."""
    rows, cols = field.shape
    padded = np.pad(field, 2, constant_values=np.inf)
    best = field.copy()
    target = np.arange(rows * cols).reshape(rows, cols)
    index = target.copy()
    r, c = np.mgrid[0:rows, 0:cols]
    for dr, dc in _OFFSETS:
        neighbour = padded[2 + dr : 2 + dr + rows, 2 + dc : 2 + dc + cols]
        better = neighbour < best
        best = np.where(better, neighbour, best)
        index = np.where(better, (r + dr) * cols + (c + dc), index)
    return index


def _walking_distances(free: np.ndarray, sources: np.ndarray) -> np.ndarray:
    """(len(sources), rows, cols): shortest way (in cells) over free cells to each source.

    Moves are the 16-neighbourhood's; a knight move needs both cells it passes free.
    """
    from scipy.sparse import csr_matrix
    from scipy.sparse.csgraph import dijkstra

    rows, cols = free.shape
    index = np.arange(rows * cols).reshape(rows, cols)
    heads, tails, lengths = [], [], []
    for dr, dc in _OFFSETS:
        r0, r1 = max(0, -dr), rows - max(0, dr)
        c0, c1 = max(0, -dc), cols - max(0, dc)
        ok = free[r0:r1, c0:c1] & free[r0 + dr : r1 + dr, c0 + dc : c1 + dc]
        if abs(dr) + abs(dc) == 3:  # a knight move passes the two cells beside it
            sr, sc = (int(np.sign(dr)), 0) if abs(dr) == 2 else (0, int(np.sign(dc)))
            ok &= free[r0 + sr : r1 + sr, c0 + sc : c1 + sc]
            ok &= free[r0 + dr - sr : r1 + dr - sr, c0 + dc - sc : c1 + dc - sc]
        heads.append(index[r0:r1, c0:c1][ok])
        tails.append(index[r0 + dr : r1 + dr, c0 + dc : c1 + dc][ok])
        lengths.append(np.full(int(ok.sum()), float(np.hypot(dr, dc))))
    graph = csr_matrix(
        (np.concatenate(lengths), (np.concatenate(heads), np.concatenate(tails))),
        shape=(rows * cols, rows * cols),
    )
    found = dijkstra(graph, directed=True, indices=np.asarray(sources, dtype=np.int64))
    found = np.atleast_2d(found)
    found[:, ~free.ravel()] = np.inf
    return found.reshape(-1, rows, cols)

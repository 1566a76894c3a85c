"""IsVisible on the occupancy grid (Table 2's g_3): line of sight between cell centres.

Definition. Point ``a`` is visible from point ``b`` when the straight segment between the centres
of their cells crosses no blocking cell. Every cell that is not FREE blocks (OCCUPIED, UNKNOWN and
scale-mode grey values alike); the two endpoint cells themselves never block, so a wall cell facing
the target is visible. A segment that passes exactly through a grid corner slips between the two
cells beside it unless both block (so 8-connected diagonal walls are closed, a lone corner is not).
Points off the grid are never visible.

How it is computed (a Python ray loop is ~200x too slow):

* Pairs (``is_visible(a, b)`` with one ``b`` per row): a vectorised walk over all pairs at once.
  Each segment is sampled every 0.9 cell; because a step is shorter than a cell, consecutive
  samples are in the same cell, in edge-neighbours, or in diagonal neighbours, and in the last case
  the one cell between them is found from which grid line the segment crosses first. The walk is
  therefore an exact cell traversal (Amanatides-Woo), up to floating-point ties at corners.
* Landmark maps (``visible_from(target)``): K rays from the target's centre, spaced so neighbouring
  rays are at most 0.45 cell apart at the far corner of the grid, each walked exactly as above to
  its first blocking cell (its "depth"); rays are added coarse to fine, each new one walked only
  from where its neighbours prove it clear (see ``_all_ray_depths``). A cell is visible when it
  is reached by both rays that bracket its direction, hidden when hidden from both; the few
  cells where the two disagree (shadow edges, typically tens per map) are resolved by the exact
  pair walk. The remaining approximation: a line can slip between two blockers that each cut
  off one bracketing ray but not the line itself (grazing two corners at once). Only cells
  within the deepest ray are examined.

Against an exact integer reference (tests/world/test_visibility.py) both agreed on 100% of 20,000
short random pairs and 10,000 map cells on willow. On willow (2 cores): one map ~25 ms, 100k
pair queries ~0.2-0.4 s, 100k queries against one cached map ~20-30 ms; on the 1654 x 1169
tuw-freihaus-eg plan (large open areas) one map takes 50-450 ms. Maps are built lazily, cached
per target cell (least recently used first out), and read-only.
"""

from __future__ import annotations

import math
from collections import OrderedDict

import numpy as np

__all__ = ["Visibility"]

_STEP = 0.9  # sample spacing in cells; must stay below 1 for the walk to be exact
_RAY_SPACING = 0.45  # max distance (cells) between neighbouring rays at the far grid corner
_TIE = 1e-9  # relative tolerance for "the segment passes exactly through a corner"


def _padded_blocked(grid: np.ndarray) -> np.ndarray:
    """Blocking cells with a one-cell blocking border, so walks stop at the grid's edge."""
    blocked = np.ones((grid.shape[0] + 2, grid.shape[1] + 2), dtype=bool)
    blocked[1:-1, 1:-1] = grid != 0
    return blocked


def _between(
    blocked: np.ndarray, p0: np.ndarray, p1: np.ndarray, c0: np.ndarray, c1: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """For diagonal steps p0 -> p1 (1-D batches; x=col, y=row), the cell passed in between.

    Returns (blocks, between_rc, tie, t): whether that cell blocks (at an exact corner tie:
    whether both side cells block), the cell, the tie flag, and the fraction of the step where
    the first grid line is crossed.
    """
    with np.errstate(divide="ignore", invalid="ignore"):
        t_cross = (np.maximum(c0, c1) - p0) / (p1 - p0)  # where the column / row line is crossed
    tx, ty = t_cross[:, 0], t_cross[:, 1]
    tie = np.abs(tx - ty) <= _TIE
    col_first = tx < ty
    # the column changes first -> (row0, col1), else (row1, col0)
    row = np.where(col_first, c0[:, 1], c1[:, 1])
    col = np.where(col_first, c1[:, 0], c0[:, 0])
    both_sides = blocked[c0[:, 1], c1[:, 0]] & blocked[c1[:, 1], c0[:, 0]]
    blocks = np.where(tie, both_sides, blocked[row, col])
    return blocks, np.stack([row, col], axis=-1), tie, np.minimum(tx, ty)


def _cells_of(blocked: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Integer (x, y) cells of points, clamped onto the blocking border."""
    top = np.array([blocked.shape[1], blocked.shape[0]]) - 1
    return np.clip(np.floor(points).astype(np.int64), 0, top)


def _diagonal_steps(cells: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(row, step) indices where consecutive samples change both column and row."""
    moved = cells[:, 1:] != cells[:, :-1]
    return np.nonzero(moved[..., 0] & moved[..., 1])


def _block_sizes():  # type: ignore[no-untyped-def]
    """Samples per vectorised round: small first (most walks stop early), then larger."""
    size = 16
    while True:
        yield size
        size = min(2 * size, 128)


def _free_rings(blocked: np.ndarray) -> np.ndarray:
    """Per cell (flat), how many rings of cells around it are all free (-1 for a blocker).

    A sample in a cell with k free rings cannot meet a blocker before it has moved k cells
    along either axis, which lets a walk skip ahead exactly (see ``_segments_clear_chunk``).
    """
    from scipy.ndimage import distance_transform_cdt

    rings = distance_transform_cdt(~blocked, metric="chessboard").astype(np.int64) - 1
    return rings.ravel()


def _segments_clear(
    blocked: np.ndarray, start: np.ndarray, end: np.ndarray, rings: np.ndarray | None = None
) -> np.ndarray:
    """Exact line of sight between points (x=col, y=row, padded cell units); endpoints excluded."""
    chunk = 8192  # bounds the (pairs x samples) working arrays to a few MB
    if len(start) > chunk:
        parts = [
            _segments_clear_chunk(blocked, start[i : i + chunk], end[i : i + chunk], rings)
            for i in range(0, len(start), chunk)
        ]
        return np.concatenate(parts)
    return _segments_clear_chunk(blocked, start, end, rings)


def _segments_clear_chunk(
    blocked: np.ndarray, start: np.ndarray, end: np.ndarray, rings: np.ndarray | None = None
) -> np.ndarray:
    """The sampled walk, in rounds of blocks of samples per segment.

    With ``rings`` (from :func:`_free_rings`), after each block a segment jumps over the
    samples that lie fewer than k cells (along both axes) from its last sample, k being the
    free rings around that sample's cell: their cells, and the cells between diagonal
    samples, are then all within those free rings, so the answer is exactly the full walk's.
    """
    n = len(start)
    clear = np.ones(n, dtype=bool)
    if n == 0:
        return clear
    width = blocked.shape[1]
    flat_blocked = blocked.ravel()
    start_flat = (np.floor(start[:, 1]) * width + np.floor(start[:, 0])).astype(np.int64)
    end_flat = (np.floor(end[:, 1]) * width + np.floor(end[:, 0])).astype(np.int64)
    delta = end - start
    length = np.hypot(delta[:, 0], delta[:, 1])
    steps = np.ceil(length / _STEP).astype(np.int64)
    active = np.flatnonzero(steps > 0)
    first = np.ones(n, dtype=np.int64)  # per segment: the next sample to examine
    for size in _block_sizes():
        if not active.size:
            break
        # previous sample + block, per segment
        js = (first[active, None] - 1 + np.arange(size + 1)).astype(np.float64)
        with np.errstate(divide="ignore", invalid="ignore"):
            frac = np.minimum(js * _STEP / length[active, None], 1.0)
        points = start[active, None, :] + frac[..., None] * delta[active, None, :]
        cells = _cells_of(blocked, points)
        flat = cells[..., 1] * width + cells[..., 0]
        # the endpoints' own cells never block
        own = (flat == start_flat[active, None]) | (flat == end_flat[active, None])
        hit = np.any(flat_blocked[flat[:, 1:]] & ~own[:, 1:], axis=1)
        rows, at = _diagonal_steps(cells)
        if rows.size:
            keep = ~hit[rows]
            rows, at = rows[keep], at[keep]
            blocks = _between(
                blocked,
                points[rows, at],
                points[rows, at + 1],
                cells[rows, at],
                cells[rows, at + 1],
            )[0]
            hit[rows[blocks]] = True
        clear[active[hit]] = False
        advance = np.full(len(active), size, dtype=np.int64)
        if rings is not None:
            # samples m * _STEP < k cells ahead of the last one are certainly clear
            k = rings[flat[:, -1]].astype(np.float64) - 1e-6
            advance += np.maximum(np.ceil(k / _STEP).astype(np.int64) - 1, 0)
        first[active] += advance
        active = active[~hit & (steps[active] >= first[active])]
    return clear


def _entry(origin: np.ndarray, direction: np.ndarray, rc: np.ndarray) -> np.ndarray:
    """Distance along rays (origin + s * direction, s >= 0) where they enter cells ``rc``.

    NaN where the ray misses the cell. ``direction`` is a unit vector (x, y) per row.
    """
    lo = rc[..., ::-1].astype(np.float64)  # (x, y) of the cell's lower corner
    with np.errstate(divide="ignore", invalid="ignore"):
        t1 = (lo - origin) / direction
        t2 = (lo + 1.0 - origin) / direction
    near = np.minimum(t1, t2)
    far = np.maximum(t1, t2)
    # a ray parallel to a slab is inside it for all s, or never
    parallel = direction == 0
    inside = (origin >= lo) & (origin <= lo + 1.0)
    near = np.where(parallel, np.where(inside, -np.inf, np.inf), near)
    far = np.where(parallel, np.where(inside, np.inf, -np.inf), far)
    enter = np.maximum(near[..., 0], near[..., 1])
    leave = np.minimum(far[..., 0], far[..., 1])
    return np.where(enter <= leave, np.maximum(enter, 0.0), np.nan)


def _ray_depths(
    blocked: np.ndarray, origin: np.ndarray, angles: np.ndarray, start: np.ndarray | None = None
) -> np.ndarray:
    """Distance from ``origin`` along each ray to its first blocking cell (not its own cell).

    ``start`` (per ray) is a distance up to which the ray is already known to be clear.
    """
    directions = np.stack([np.cos(angles), np.sin(angles)], axis=-1)
    start = np.zeros(len(angles)) if start is None else start
    depth = np.full(len(angles), np.inf)
    own = np.floor(origin).astype(np.int64)
    active = np.arange(len(angles))
    first = 1
    for size in _block_sizes():
        if not active.size:
            break
        js = start[active, None] + np.arange(first - 1, first + size) * _STEP
        points = origin + js[..., None] * directions[active, None, :]
        cells = _cells_of(blocked, points)
        # where a step first enters a blocking cell: 2 * step + 1 for the sample's own cell,
        # 2 * step for the cell passed between diagonal samples (it comes first)
        entered = blocked[cells[:, 1:, 1], cells[:, 1:, 0]] & np.any(cells[:, 1:] != own, axis=-1)
        order = np.where(entered, 2 * np.arange(size)[None, :] + 1, 2 * size + 2)
        between_rc = np.zeros((*entered.shape, 2), dtype=np.int64)
        corner_at = np.full(entered.shape, np.nan)
        rows, at = _diagonal_steps(cells)
        if rows.size:
            blocks, rc, tie, t = _between(
                blocked,
                points[rows, at],
                points[rows, at + 1],
                cells[rows, at],
                cells[rows, at + 1],
            )
            rows, at, rc, tie, t = rows[blocks], at[blocks], rc[blocks], tie[blocks], t[blocks]
            order[rows, at] = 2 * at
            between_rc[rows, at] = rc
            # squeezing through a closed corner: stop just before it, so that the diagonal
            # cell behind it is not reached
            corner_at[rows[tie], at[tie]] = js[rows[tie], at[tie]] + t[tie] * _STEP - 1e-7
        best = order.min(axis=1)
        hit = best < 2 * size + 2
        rows = np.flatnonzero(hit)
        if rows.size:
            at = best[rows] // 2
            via_between = best[rows] % 2 == 0
            hit_rc = np.where(
                via_between[:, None], between_rc[rows, at], cells[rows, at + 1][:, ::-1]
            )
            ray = active[rows]
            d = _entry(origin, directions[ray], hit_rc)
            d = np.where(via_between & ~np.isnan(corner_at[rows, at]), corner_at[rows, at], d)
            depth[ray] = np.where(np.isnan(d), js[rows, at], d)
        first += size
        active = active[~hit]
    return depth


def _all_ray_depths(blocked: np.ndarray, origin: np.ndarray, min_rays: int) -> np.ndarray:
    """Depths of K >= min_rays evenly spaced rays (angle k * 2 pi / K), found coarse to fine.

    A coarse set of rays is walked from the origin; then each level adds the rays halfway
    between, and a new ray need only be walked from a little before the shorter depth of its
    two neighbours: any blocking cell it met earlier, at range r, spans more angle than the
    neighbours' spacing while r < 0.5 / tan(spacing / 2) - 1.5, so a neighbour would have met it
    by r + 1.42. Exact, and in open space many times cheaper than walking every ray in full.
    """
    levels = max(0, math.floor(math.log2(max(min_rays, 1) / 256)))
    coarse = math.ceil(min_rays / 2**levels)
    n_rays = coarse * 2**levels
    spacing = 2 * math.pi / n_rays
    index = np.arange(coarse) * 2**levels  # final ray indices, so angles match the final set
    depth = _ray_depths(blocked, origin, index * spacing)
    for level in range(1, levels + 1):
        stride = 2 ** (levels - level)  # final-index distance between rays at this level
        new = np.arange(coarse * 2 ** (level - 1)) * 2 * stride + stride
        neighbours = np.minimum(depth, np.roll(depth, -1))  # the rays either side of each new one
        gap = 2 * stride * spacing
        trusted = 0.5 / math.tan(gap / 2) - 1.5
        start = np.clip(np.minimum(neighbours, trusted) - 2.0, 0.0, None)
        new_depth = _ray_depths(blocked, origin, new * spacing, start)
        merged = np.empty(2 * len(depth))
        merged[0::2], merged[1::2] = depth, new_depth
        depth = merged
    return depth


class Visibility:
    """IsVisible on an occupancy grid (occupied and unknown cells block).

    Parameters
    ----------
    occupancy_map : OccupancyMap
        The map; anything with ``grid`` (FREE == 0) and ``world_to_cell`` works.
    max_cached_maps : int, optional
        How many per-target visibility maps to keep (least recently used are dropped).

    Examples
    --------
    >>> import numpy as np
    >>> from factorgraph_nl.world.maps import OccupancyMap
    >>> grid = np.zeros((5, 9), dtype=np.int8)
    >>> grid[:4, 4] = 100                      # a wall with a gap at the top row
    >>> vis = Visibility(OccupancyMap.from_array(grid, resolution=1.0))
    >>> a = np.array([[0.5, 0.5], [0.5, 4.5], [2.5, 2.5]])
    >>> vis.is_visible(a, np.array([8.5, 4.5])).tolist()
    [False, True, False]
    >>> vis.is_visible(a, np.array([[8.5, 0.5], [8.5, 4.5], [3.5, 2.5]])).tolist()
    [False, True, True]
    """

    def __init__(  # type: ignore[no-untyped-def]
        self, occupancy_map, *, max_cached_maps: int = 128, max_cached_pairs: int = 4_000_000
    ) -> None:
        self.map = occupancy_map
        # Pair answers depend only on the two cells, so they are cached as sorted int64
        # keys (a_cell * n_cells + b_cell): candidate paths of one planning step share most
        # of their cells, and successive re-plans repeat them.
        self._pair_keys = np.empty(0, dtype=np.int64)
        self._pair_seen = np.empty(0, dtype=bool)
        self._max_pairs = max(0, int(max_cached_pairs))
        self._blocked = _padded_blocked(np.asarray(occupancy_map.grid))
        self._rings: np.ndarray | None = None  # free rings per cell, built on first use
        self._rows, self._cols = occupancy_map.grid.shape
        self._cache: OrderedDict[tuple[int, int], np.ndarray] = OrderedDict()
        self._max_cached = max(1, int(max_cached_maps))
        # cell centres in padded (x=col, y=row) units, shared by every map build
        rr, cc = np.mgrid[0 : self._rows, 0 : self._cols]
        self._centres = np.stack([cc + 1.5, rr + 1.5], axis=-1).reshape(-1, 2)
        self._index = np.arange(self._rows * self._cols).reshape(self._rows, self._cols)

    def _free_rings(self) -> np.ndarray:
        if self._rings is None:
            self._rings = _free_rings(self._blocked)
        return self._rings

    def _cells(self, xy: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        rc = np.asarray(self.map.world_to_cell(np.asarray(xy, dtype=np.float64)), dtype=np.int64)
        inside = (rc[..., 0] >= 0) & (rc[..., 0] < self._rows)
        inside &= (rc[..., 1] >= 0) & (rc[..., 1] < self._cols)
        return rc, inside

    def visible_from(self, target_xy: np.ndarray) -> np.ndarray:
        """Boolean grid (rows, cols): which cells see the centre of the target's cell.

        Raises ValueError when the target is off the grid.

        Examples
        --------
        >>> import numpy as np
        >>> from factorgraph_nl.world.maps import OccupancyMap
        >>> grid = np.zeros((3, 5), dtype=np.int8); grid[:, 2] = 100
        >>> vis = Visibility(OccupancyMap.from_array(grid, resolution=1.0))
        >>> vis.visible_from(np.array([0.5, 1.5])).astype(int)
        array([[1, 1, 1, 0, 0],
               [1, 1, 1, 0, 0],
               [1, 1, 1, 0, 0]])
        """
        rc, inside = self._cells(np.asarray(target_xy, dtype=np.float64).reshape(2))
        if not inside:
            raise ValueError(f"target {np.asarray(target_xy).tolist()} is off the map")
        key = (int(rc[0]), int(rc[1]))
        cached = self._cache.get(key)
        if cached is not None:
            self._cache.move_to_end(key)
            return cached
        result = self._build(key)
        result.setflags(write=False)
        self._cache[key] = result
        if len(self._cache) > self._max_cached:
            self._cache.popitem(last=False)
        return result

    def _build(self, target_rc: tuple[int, int]) -> np.ndarray:
        origin = np.array([target_rc[1] + 1.5, target_rc[0] + 1.5])
        corners = np.array([[1, 1], [1, self._rows + 1], [self._cols + 1, 1]], dtype=float)
        corners = np.vstack([corners, [[self._cols + 1, self._rows + 1]]])
        reach = float(np.max(np.hypot(*(corners - origin).T)))
        wanted = max(64, math.ceil(2 * math.pi * reach / _RAY_SPACING))
        depth = _all_ray_depths(self._blocked, origin, wanted)
        n_rays = len(depth)
        spacing = 2 * math.pi / n_rays

        # only cells within the deepest ray (plus the 0.71 cell a ray may enter before a centre)
        # can be seen: look at that box only
        far = float(np.max(depth)) + 1.0
        row_lo, row_hi = (
            max(0, int(target_rc[0] - far)),
            min(self._rows, int(target_rc[0] + far) + 1),
        )
        col_lo, col_hi = (
            max(0, int(target_rc[1] - far)),
            min(self._cols, int(target_rc[1] + far) + 1),
        )
        box = (self._index[row_lo:row_hi, col_lo:col_hi]).ravel()
        offset = self._centres[box] - origin
        angle = np.mod(np.arctan2(offset[:, 1], offset[:, 0]), 2 * math.pi)
        low = np.minimum(np.floor(angle / spacing).astype(np.int64), n_rays - 1)
        # cells farther than both bracketing depths are certainly hidden, and most cells are
        reach_either = np.maximum(depth[low], depth[(low + 1) % n_rays]) + 0.75
        near = np.flatnonzero(np.hypot(offset[:, 0], offset[:, 1]) <= reach_either)
        candidates = box[near]
        low = low[near]
        cells = np.floor(self._centres[candidates]).astype(np.int64)[:, ::-1]
        verdicts = []
        for ray in (low, (low + 1) % n_rays):
            theta = ray * spacing
            direction = np.stack([np.cos(theta), np.sin(theta)], axis=-1)
            enter = _entry(origin, direction, cells)
            verdicts.append(np.where(np.isnan(enter), -1, depth[ray] >= enter - 1e-9))
        seen_candidates = verdicts[0] == 1
        unsure = np.flatnonzero((verdicts[0] != verdicts[1]) | (verdicts[0] == -1))
        if unsure.size:
            starts = self._centres[candidates[unsure]]
            ends = np.broadcast_to(origin, (unsure.size, 2))
            seen_candidates[unsure] = _segments_clear(self._blocked, starts, ends)
        seen = np.zeros(self._rows * self._cols, dtype=bool)
        seen[candidates] = seen_candidates
        seen = seen.reshape(self._rows, self._cols)
        seen[target_rc] = True
        return seen

    def is_visible(self, a_xy: np.ndarray, b_xy: np.ndarray) -> np.ndarray:
        """Whether each point of ``a_xy`` (N, 2) sees ``b_xy`` ((2,) or one point per row).

        With one target ``b`` the cached map of its cell is used (the landmark case); with a
        target per row the pairs are walked all at once. Points off the grid see nothing.

        Examples
        --------
        >>> import numpy as np
        >>> from factorgraph_nl.world.maps import OccupancyMap
        >>> grid = np.zeros((1, 5), dtype=np.int8); grid[0, 2] = -1   # unknown blocks
        >>> vis = Visibility(OccupancyMap.from_array(grid, resolution=1.0))
        >>> vis.is_visible(np.array([[0.5, 0.5], [9.0, 0.5]]), np.array([4.5, 0.5])).tolist()
        [False, False]
        >>> vis.is_visible(np.array([[0.5, 0.5]]), np.array([[1.5, 0.5]])).tolist()
        [True]
        """
        a = np.asarray(a_xy, dtype=np.float64).reshape(-1, 2)
        b = np.asarray(b_xy, dtype=np.float64)
        a_rc, a_in = self._cells(a)
        if b.shape == (2,):
            b_rc, b_in = self._cells(b)
            if not b_in:
                return np.zeros(len(a), dtype=bool)
            seen = self.visible_from(b)
            out = np.zeros(len(a), dtype=bool)
            out[a_in] = seen[a_rc[a_in, 0], a_rc[a_in, 1]]
            return out
        b = b.reshape(-1, 2)
        if len(b) != len(a):
            raise ValueError(f"a has {len(a)} points but b has {len(b)}; give (2,) or (N, 2)")
        b_rc, b_in = self._cells(b)
        rows = np.flatnonzero(a_in & b_in)
        out = np.zeros(len(a), dtype=bool)
        n_cells = self._rows * self._cols
        a_cell = a_rc[rows, 0] * self._cols + a_rc[rows, 1]
        b_cell = b_rc[rows, 0] * self._cols + b_rc[rows, 1]
        keys, inverse = np.unique(a_cell * n_cells + b_cell, return_inverse=True)
        out[rows] = self._pairs_clear(keys, n_cells)[inverse]
        return out

    def _pairs_clear(self, keys: np.ndarray, n_cells: int) -> np.ndarray:
        """Line of sight for sorted unique pair keys, from the cache or walked now."""
        at = np.searchsorted(self._pair_keys, keys)
        at_clipped = np.minimum(at, max(len(self._pair_keys) - 1, 0))
        known = (
            (self._pair_keys[at_clipped] == keys)
            if len(self._pair_keys)
            else np.zeros(len(keys), dtype=bool)
        )
        seen = np.zeros(len(keys), dtype=bool)
        seen[known] = self._pair_seen[at_clipped[known]]
        new = keys[~known]
        if len(new):
            a_cell, b_cell = np.divmod(new, n_cells)
            starts = np.stack([a_cell % self._cols, a_cell // self._cols], axis=1) + 1.5
            ends = np.stack([b_cell % self._cols, b_cell // self._cols], axis=1) + 1.5
            walked = _segments_clear(
                self._blocked, starts.astype(float), ends.astype(float), self._free_rings()
            )
            seen[~known] = walked
            if len(self._pair_keys) + len(new) > self._max_pairs:
                self._pair_keys = np.empty(0, dtype=np.int64)
                self._pair_seen = np.empty(0, dtype=bool)
            if len(new) <= self._max_pairs:
                merged = np.concatenate([self._pair_keys, new])
                order = np.argsort(merged, kind="stable")
                self._pair_keys = merged[order]
                self._pair_seen = np.concatenate([self._pair_seen, walked])[order]
        return seen

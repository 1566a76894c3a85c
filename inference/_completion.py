"""The chain's cheapest continuation of any path, for every path at once (backward max-sum).

:func:`completion_table` runs max-sum backwards over the directed pathlets: for every
directed pathlet ``n`` just travelled, every set ``m`` of decomposable SDCs already
grounded and every remaining distance ``b`` (in bins of ``bin_m`` metres), the least
cost of the pathlets that follow until every SDC is grounded (each SDC's relation and
landmark cost on the pathlet it is grounded on, the dead-end reversal cost), with a
back-pointer. :meth:`CompletionTable.continuations` reads, for a path found already,
its best continuation beginning with each pathlet that may follow it: a path and a
continuation of it are found in one table lookup, without running the chain again.

A move may start while some distance is left (as the forward chain grows a prefix while
it is shorter than the horizon); lengths are rounded up to whole bins, so the remaining
distance is approximate by at most one bin per pathlet. Everything it proposes is
re-scored exactly with every factor.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from factorgraph_nl.inference import _pathlets
from factorgraph_nl.models.prior import REVERSAL_COST

if TYPE_CHECKING:
    from factorgraph_nl.graph.grounding_graph import GroundingGraph

__all__ = ["CompletionTable", "completion_table"]


@dataclass(frozen=True, eq=False)
class CompletionTable:
    """Cost-to-go ``cost[b, n, m]`` and back-pointers over directed pathlets.

    Examples
    --------
    >>> from factorgraph_nl.testing import example_graph
    >>> t = completion_table(example_graph(), [1])
    >>> t.cost.shape[2], t.full_mask  # masks of one SDC: not grounded, grounded
    (2, 1)
    """

    cost: np.ndarray  # (B + 1, moves, masks)
    edge: np.ndarray  # best edge index, -1 where done
    subset: np.ndarray  # SDCs grounded on that edge's pathlet
    src: np.ndarray
    dst: np.ndarray
    extra: np.ndarray
    bins: np.ndarray  # each move's length in bins
    subset_cost: np.ndarray  # (masks, moves)
    index: dict[tuple[int, bool], int]
    moves: list[tuple[int, bool]]
    bin_m: float
    full_mask: int

    def continuations(self, graph: GroundingGraph, path: Any, mask: int = 0) -> list[Any]:
        """``path`` continued, one continuation per pathlet that may follow it.

        Each is the cheapest continuation beginning with that pathlet until every SDC is
        grounded (none when the distance left is spent or nothing can ground them).

        Examples
        --------
        >>> from factorgraph_nl.testing import example_graph
        >>> g = example_graph()
        >>> t = completion_table(g, [1])
        >>> root = _pathlets.roots(g)[0]
        >>> all(c.pieces[:1] == root.pieces for c in t.continuations(g, root))
        True
        """
        if not path.pieces:
            return []
        n = self.index[path.pieces[-1]]
        left = int((_pathlets.reach(graph) - _pathlets.path_length(path)) // self.bin_m)
        if left <= 0 or mask == self.full_mask:
            return []
        out = []
        for e in np.flatnonzero(self.src == n):
            x = int(self.dst[e])
            b = max(left - int(self.bins[x]), 0)
            rest = ~mask & self.full_mask
            best, best_s = np.inf, 0
            s = rest
            while True:  # every subset of the SDCs not grounded yet
                value = self.extra[e] + self.subset_cost[s, x] + self.cost[b, x, mask | s]
                if value < best:
                    best, best_s = value, s
                if s == 0:
                    break
                s = (s - 1) & rest
            if not np.isfinite(best):
                continue
            moves, m, here = [x], mask | best_s, x
            while m != self.full_mask and self.edge[b, here, m] >= 0:
                e2 = int(self.edge[b, here, m])
                m, here = m | int(self.subset[b, here, m]), int(self.dst[e2])
                b = max(b - int(self.bins[here]), 0)
                moves.append(here)
            grown = _follow(graph, path, [self.moves[k] for k in moves])
            if grown is not None:
                out.append(grown)
        return out


def _follow(graph: GroundingGraph, path: Any, pieces: list[tuple[int, bool]]) -> Any | None:
    for piece in pieces:
        path = next((c for c in _pathlets.extend(graph, path) if c.pieces[-1] == piece), None)
        if path is None:
            return None
    return path


def completion_table(
    graph: GroundingGraph, sdcs: list[int], *, bin_m: float = 1.0, cache: dict | None = None
) -> CompletionTable:
    """Backward max-sum over directed pathlets for ``sdcs`` (see the module docstring).

    Examples
    --------
    >>> from factorgraph_nl.testing import example_graph
    >>> t = completion_table(example_graph(), [1])
    >>> bool(np.isfinite(t.cost[-1, :, 0]).any()), float(t.cost[-1, :, 1].max())
    (True, 0.0)
    """
    from factorgraph_nl.inference._chain import _grounding_costs, _moves

    points = graph.config.segment_points
    moves, _, lengths, starts, ends, move_pieces = _moves(graph.world.roadmap, points)
    key = ("chain grounding", tuple(sdcs), points)
    if cache is not None and key in cache:
        ground = cache[key]
    else:
        ground = _grounding_costs(graph, sdcs, move_pieces)
        if cache is not None:
            cache[key] = ground
    n_moves, masks = len(moves), 1 << len(sdcs)
    full = masks - 1
    subset_cost = np.zeros((masks, n_moves))
    for s in range(masks):
        for bit in range(len(sdcs)):
            if s >> bit & 1:
                subset_cost[s] += ground[bit]
    bins = np.maximum(1, np.ceil(lengths / bin_m - 1e-9)).astype(int)
    top = int(np.ceil(_pathlets.reach(graph) / bin_m)) + 1
    by_node: dict[int, list[int]] = {}
    for i, node in enumerate(starts):
        by_node.setdefault(int(node), []).append(i)
    src, dst, extra = [], [], []
    for n in range(n_moves):
        leaving = by_node.get(int(ends[n]), [])
        allowed = [x for x in leaving if moves[x][0] != moves[n][0]] or leaving
        for x in allowed:
            src.append(n)
            dst.append(x)
            extra.append(REVERSAL_COST if moves[x][0] == moves[n][0] else 0.0)
    src, dst, extra = np.array(src, int), np.array(dst, int), np.array(extra, float)
    order = np.argsort(src, kind="stable")
    src, dst, extra = src[order], dst[order], extra[order]
    bounds = np.flatnonzero(np.r_[True, src[1:] != src[:-1]]) if len(src) else np.zeros(0, int)
    sources = src[bounds]
    cost = np.full((top + 1, n_moves, masks), np.inf)
    edge = np.full((top + 1, n_moves, masks), -1, dtype=int)
    subset = np.zeros((top + 1, n_moves, masks), dtype=int)
    cost[:, :, full] = 0.0
    pairs = [(m, s) for m in range(masks) for s in range(masks) if not m & s and s]
    pairs += [(m, 0) for m in range(masks) if m != full]
    for b in range(1, top + 1):
        after = np.maximum(b - bins[dst], 0)
        for m, s in pairs:
            if m == full:
                continue
            value = extra + subset_cost[s, dst] + cost[after, dst, m | s]
            if not len(value):
                continue
            best = np.minimum.reduceat(value, bounds)
            hit = value == np.repeat(best, np.diff(np.r_[bounds, len(value)]))
            rank = np.where(hit, np.arange(len(value)), len(value))
            first = np.minimum(np.minimum.reduceat(rank, bounds), len(value) - 1)
            better = best < cost[b, sources, m]
            rows = sources[better]
            cost[b, rows, m] = best[better]
            edge[b, rows, m] = first[better]
            subset[b, rows, m] = s
    index = {move: i for i, move in enumerate(moves)}
    return CompletionTable(
        cost, edge, subset, src, dst, extra, bins, subset_cost, index, moves, bin_m, full
    )
